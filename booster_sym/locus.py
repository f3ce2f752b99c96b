"""The successive root-locus factorization of Equation Summary 1, numerically.

Adding mode ``j`` to the modes already included is one root-locus operation
(Eqs. 1-4, 1-8): the zeros of ``A_j + k B_j`` as the gain ``k`` runs from 0 to
``K_j``. ``A_j = D_j N_prev`` has as roots the "open-loop poles" (the zeros
found so far and the poles of mode ``j``); ``B_j`` has the "open-loop zeros"
(a double zero at the origin, the tail-wags-dog pair ``+-j omega_zj``, the
rate-gyro zero ``-lambda_igj/((SR)_rd lambda_rgj)`` and the poles of the
included modes).

Since ``K_j`` multiplies mode ``j``'s forcing ``S_qj``, the point of the locus
at gain ``k = t K_j`` is the set of zeros of the system with mode ``j``'s
forcing scaled by ``t``; each point is found from the Rosenbrock pencil of
:mod:`booster_sym.roots` and the branches are traced by continuation in ``t``
with step control: a step is accepted only if every root moves less than a
third of its distance to the nearest other root (so no branch jumps to
another), otherwise it is halved.

Sign convention. The root locus is of ``1 + K_j G_j(p) = 0`` with
``G_j = B_j/A_j`` written, as in the paper, with every factor normalized to 1
at ``p = 0`` (``(1 + tau p)``, ``(1 + 2 zeta p/omega + p^2/omega^2)``). A point
is on the locus where ``arg G_j = 180 deg`` if ``K_j > 0`` (the "180 deg
criterion") and ``arg G_j = 0 deg`` if ``K_j < 0`` (the "0 deg criterion").
In the monic (Evans) form ``1 + k_j G~_j = 0`` the dimensional gain is
``k_j = K_j c_B/c_A`` (the glossary's ``k_i``); its sign differs from that of
``K_j`` by one factor -1 per real open-loop singularity in the right half
plane, and ``criterion_monic`` gives the criterion for the angles measured
from the singularities in the usual way.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from booster_sym._assign import linear_assignment
from booster_sym.numeric import quadratic_roots
from booster_sym.roots import INFINITE, Model, as_model, zeros

__all__ = ["Branch", "LocusStep", "successive_locus", "open_loop_zeros"]


@dataclass(frozen=True)
class Branch:
    """One branch of a locus step.

    Attributes
    ----------
    start : complex
        The open-loop pole it leaves (a root of ``A_j``).
    start_kind : str
        ``"mode j pole"`` or ``"previous zero"``.
    end : complex or None
        The zero it reaches at ``k = K_j`` (None: at infinity).
    path : numpy.ndarray
        Points of the branch at the accepted ``t`` values.
    fixed : bool
        A root common to ``A_j`` and ``B_j`` (a cancelled factor): it does not
        move.
    """

    start: complex
    start_kind: str
    end: complex | None
    path: np.ndarray
    fixed: bool = False


@dataclass(frozen=True)
class LocusStep:
    """One root-locus operation of the successive factorization.

    Attributes
    ----------
    mode : int
        The mode added (the paper's ``j``).
    included : tuple of int
        The modes already included before the step.
    K : float
        The paper's gain ``K_j`` (every factor normalized to 1 at ``p = 0``).
    k : float
        The monic (Evans) gain ``k_j = K_j c_B/c_A``.
    criterion : int
        180 (the "180 deg criterion") if ``K > 0``, else 0, for the normalized
        form.
    criterion_monic : int
        The same for the monic form and the sign of ``k``.
    poles : numpy.ndarray
        The open-loop poles, the roots of ``A_j``: the zeros found so far,
        then the two poles of mode ``j`` (rad/s).
    open_loop_zeros : numpy.ndarray
        The roots of ``B_j`` (:func:`open_loop_zeros`), rad/s.
    common : numpy.ndarray
        Roots common to ``A_j`` and ``B_j`` (cancelled factors), which do not
        move.
    branches : tuple of Branch
        One branch per open-loop pole, in the order of ``poles``.
    t : numpy.ndarray
        The accepted continuation parameters ``t = k/K_j``, from 0 to 1.
    rejected_steps : int
        Continuation steps that were halved because a root moved too far.
    """

    mode: int
    included: tuple[int, ...]
    K: float
    k: float
    criterion: int
    criterion_monic: int
    poles: np.ndarray
    open_loop_zeros: np.ndarray
    common: np.ndarray
    branches: tuple[Branch, ...]
    t: np.ndarray = field(repr=False)
    rejected_steps: int = 0

    @property
    def zeros(self) -> np.ndarray:
        """Finite zeros after the step (branch end points), sorted.

        Sorted by (imag, real), in rad/s.
        """
        z = np.array([b.end for b in self.branches if b.end is not None],
                     dtype=complex)
        return z[np.lexsort((z.real, np.round(z.imag, 12)))] if len(z) else z

    @property
    def at_infinity(self) -> int:
        """Branches that end at infinity."""
        return sum(1 for b in self.branches if b.end is None)


def open_loop_zeros(model: Model, j: int, included: Sequence[int],
                    form: str | None = None) -> tuple[np.ndarray, float, str]:
    """Roots of ``B_j`` and the gain ``K_j``.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    j : int
        The mode added.
    included : sequence of int
        The modes already included.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    roots : numpy.ndarray
        ``0, 0``, the tail-wags-dog pair (omitted where ``l_j = 0``), the
        rate-gyro zero (omitted where ``(SR)_rd lambda_rgj = 0``) and the poles
        of the included modes.
    K : float
        ``-lambda_igj S_qj/S_theta``; where ``lambda_igj = 0`` the gyro factor
        is ``(SR)_rd p`` and ``K = -lambda_rgj S_qj/S_theta`` instead.
    note : str
        Which form was used.
    """
    m = as_model(model, form)
    f = m.fig2(warn=False)
    lam_ig = float(m.mode_array("lambda_ig")[j - 1])
    lam_rg = float(m.mode_array("lambda_rg")[j - 1])
    SR = m.constant("SR_rd")
    roots: list[complex] = [0j, 0j]
    num = m.path_coefficients()[f"mode_{j}"][0]
    if num[2] != 0:  # N_j = num0 + num2 p^2 -> roots of 1 + p^2/omega_zj^2
        roots += list(quadratic_roots(0.0, num[0] / num[2]))
    note = "normalized"
    S_q = f.modes[j - 1].S_q
    if lam_ig != 0:
        K = -lam_ig * S_q / f.S_theta
        if SR * lam_rg != 0:
            roots.append(complex(-lam_ig / (SR * lam_rg)))
    else:
        K = -lam_rg * S_q / f.S_theta
        roots.append(0j)
        note = "lambda_ig = 0: gyro factor (SR)_rd p, K = -lambda_rg S_q/S_theta"
    for i in included:
        roots += list(f.modes[i - 1].poles)
    return np.array(roots, dtype=complex), float(K), note


def _monic_ratio(poles: np.ndarray, zeros_: np.ndarray) -> float:
    """``c_B/c_A`` for factors normalized to 1 at p = 0: ``c = prod(-1/r)``.

    A normalized factor ``(1 - p/r)`` is ``(-1/r)(p - r)``; the zeros at the
    origin (``p^2``) are monic already. Conjugate pairs give ``1/|r|^2 > 0``.
    """
    def log_c(roots):
        mag, sign = 0.0, 1.0
        for r in roots:
            if r == 0:
                continue
            mag -= np.log(abs(r))
            if abs(r.imag) <= 1e-12 * abs(r):
                sign *= -np.sign(r.real)
        return mag, sign

    mb, sb = log_c(zeros_)
    ma, sa = log_c(poles)
    return float(sb * sa * np.exp(mb - ma))


def _match(prev: np.ndarray, new: np.ndarray, big: float) -> np.ndarray:
    """Assign new roots to previous ones (infinite entries as ``inf``)."""
    def key(z):
        return np.where(np.isfinite(z), z, big * 10)
    cost = np.abs(key(prev)[:, None] - key(new)[None, :])
    both_inf = ~np.isfinite(prev)[:, None] & ~np.isfinite(new)[None, :]
    cost[both_inf] = 0.0
    cols = np.argmin(cost, axis=1)
    if len(np.unique(cols)) != len(cols):  # row minima not a permutation
        _, cols = linear_assignment(cost)
    # else: every row at its minimum, a lower bound of any assignment: optimal
    return new[cols]


def _points(model, modes_, j, t, size, big, refine_all=False):
    # only the end point of a step is reported: refine there alone
    z = zeros(model, modes_, {j: t}, refine=refine_all or t >= 1.0).values
    z = z[np.abs(z) < big]
    out = np.full(size, np.inf + 0j)
    out[:len(z)] = z[:size]
    return out


def successive_locus(model: Model, order: Sequence[int] | None = None,
                     max_steps: int = 20000, form: str | None = None,
                     refine_path: bool = False) -> list[LocusStep]:
    """Trace the successive root loci of Equation Summary 1 for a vehicle.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    order : sequence of int, optional
        Order in which the modes are added (default 1, 2, ..., n).
    max_steps : int
        Bound on continuation steps per locus.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.
    refine_path : bool
        Refine every continuation point by Newton (default: only each step's
        end points, which are the reported zeros; the path points are bare
        pencil eigenvalues, accurate to plotting precision).

    Returns
    -------
    list of LocusStep
        One per added mode; the end points of the last are the zeros of
        ``(RF)_b[delta; delta_c'']``.
    """
    m = as_model(model, form)
    n = m.n_modes
    order = list(order) if order is not None else list(range(1, n + 1))
    if sorted(order) != list(range(1, n + 1)):
        raise ValueError(f"order must be a permutation of 1..{n}, got {order}")
    w = m.reference_frequency()
    big = INFINITE * w
    fig2 = m.fig2(warn=False)
    included: list[int] = []
    prev = zeros(m, [], {}).values  # rigid body: -1/SR, +-j omega_z0
    steps = []
    for j in order:
        pole_j = np.array(fig2.modes[j - 1].poles, dtype=complex)
        start = np.concatenate([prev, pole_j])
        kinds = ["previous zero"] * len(prev) + [f"mode {j} pole"] * 2
        bz, K, _ = open_loop_zeros(m, j, included)
        scale = max(float(np.abs(start[np.isfinite(start)]).max(initial=w)), w)
        common = np.array([a for a in start if np.isfinite(a) and
                           np.min(np.abs(bz - a), initial=np.inf) <= 1e-9 * scale],
                          dtype=complex)
        modes_ = included + [j]
        size = len(start)
        current = start.copy()
        history = [current.copy()]
        ts = [0.0]
        t, dt, rejected = 0.0, 0.02, 0
        for _ in range(max_steps):
            if t >= 1.0:
                break
            t_new = min(1.0, t + dt)
            cand = _match(current, _points(m, modes_, j, t_new, size, big,
                                           refine_path), big)
            fin = np.isfinite(current)
            ok = True
            if fin.sum() > 1:
                c = current[fin]
                d = np.abs(c[:, None] - c[None, :])
                np.fill_diagonal(d, np.inf)
                sep = d.min(axis=1)
                move = np.abs(np.where(np.isfinite(cand[fin]), cand[fin], big) - c)
                ok = bool(np.all((move <= sep / 3) | (move <= 1e-10 * scale)))
            if ok or dt <= 1e-6:
                current, t = cand, t_new
                history.append(current.copy())
                ts.append(t)
                dt = min(dt * 1.5, 0.1)
            else:
                dt /= 2
                rejected += 1
        paths = np.array(history)
        branches = []
        for b in range(size):
            end = paths[-1, b]
            fixed = bool(np.any(np.abs(common - start[b]) <= 1e-9 * scale))
            branches.append(Branch(complex(start[b]), kinds[b],
                                   complex(end) if np.isfinite(end) else None,
                                   paths[:, b], fixed))
        sign = _monic_ratio(start, bz)
        steps.append(LocusStep(j, tuple(included), K, K * sign,
                               180 if K > 0 else 0, 180 if K * sign > 0 else 0,
                               start, bz, common, tuple(branches), np.array(ts),
                               rejected))
        included.append(j)
        prev = np.array([b.end for b in branches if b.end is not None],
                        dtype=complex)
    return steps
