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
:mod:`booster_sym.numeric.roots` and the branches are traced by continuation in ``t``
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

from booster_sym._base.assign import pair_up
from booster_sym._base.progress import progress
from booster_sym.numeric.fig2 import quadratic_roots, warn_case
from booster_sym.numeric.model import Model, as_model
from booster_sym.numeric.roots import INFINITE, zeros

__all__ = ["Branch", "LocusStep", "successive_locus", "open_loop_zeros",
           "monic_gain"]


@dataclass(frozen=True)
class Branch:
    """One branch of a locus step.

    Attributes
    ----------
    start : complex
        The open-loop pole it leaves (a root of ``A_j``), or ``inf`` for a
        branch that comes from infinity (``B_j`` of higher degree than
        ``A_j``, as where ``I_E = 0``).
    start_kind : str
        ``"mode j pole"``, ``"previous zero"`` or ``"infinity"``.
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
        The monic (Evans) gain ``k_j = K_j c_B/c_A``; where the normalized
        form does not exist (``K_j`` not finite or 0, a root of ``A_j`` at
        ``p = 0``) it is taken from the monic polynomials themselves
        (:func:`monic_gain`): it exists in every degenerate case.
    criterion : int or None
        180 (the "180 deg criterion") if ``K > 0``, 0 if ``K < 0``, for the
        normalized form; None where ``K`` is 0 or does not exist (not finite:
        ``a_bar_j = 0``, ``S_theta = 0``).
    criterion_monic : int or None
        The same for the monic form and the sign of ``k`` (None where ``k`` is
        0 or not finite).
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
    notes : tuple of str
        The degenerate cases of the step (``"modes[j]: ..."``; also issued as
        :class:`~booster_sym.numeric.fig2.ModelWarning`).
    """

    mode: int
    included: tuple[int, ...]
    K: float
    k: float
    criterion: int | None
    criterion_monic: int | None
    poles: np.ndarray
    open_loop_zeros: np.ndarray
    common: np.ndarray
    branches: tuple[Branch, ...]
    t: np.ndarray = field(repr=False)
    rejected_steps: int = 0
    notes: tuple[str, ...] = ()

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
                    form: str | None = None, compensation=None
                    ) -> tuple[np.ndarray, float, str]:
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
    compensation : (Rational, Rational), optional
        ``(c1, c3)`` of Appendix B (:mod:`booster_sym.inputs.controller`): the
        rate-gyro zero becomes the roots of ``N3 D1 + (SR)_rd
        (lambda_rgj/lambda_igj) p N1 D3`` (Eq. B1-2b); ``K_j`` is unchanged
        (B1-2c).

    Returns
    -------
    roots : numpy.ndarray
        ``0, 0``, the tail-wags-dog pair (omitted where ``l_j = 0``), the
        rate-gyro zero (omitted where ``(SR)_rd lambda_rgj = 0``; with
        compensation the roots of the rate path) and the poles of the included
        modes.
    K : float
        ``-lambda_igj S_qj/S_theta``; where ``lambda_igj = 0`` the gyro factor
        is ``(SR)_rd p`` and ``K = -lambda_rgj S_qj/S_theta`` instead. Not
        finite where it does not exist: ``inf`` where ``a_bar_j = 0``
        (``S_qj`` infinite), ``nan`` where ``S_theta = 0``.
    note : str
        Which form was used.
    """
    m = as_model(model, form=form)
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

    def over_S_theta(x: float) -> float:  # K does not exist where S_theta = 0
        return x / f.S_theta if f.S_theta != 0 else float("nan")

    if compensation is not None:
        c1, c3 = compensation
        a_path = np.polymul(c3.num, c1.den)             # N3 D1
        r_path = np.polymul([SR, 0.0], np.polymul(c1.num, c3.den))  # SR p N1 D3
        if lam_ig != 0:
            K = over_S_theta(-lam_ig * S_q)
            path = np.polyadd(a_path, (lam_rg / lam_ig) * r_path)
        else:
            K = over_S_theta(-lam_rg * S_q)
            path = r_path
            note = ("lambda_ig = 0: gyro factor (SR)_rd p N1 D3, "
                    "K = -lambda_rg S_q/S_theta")
        path = np.trim_zeros(path, "f")
        if len(path) > 1:
            roots += list(np.roots(path).astype(complex))
    elif lam_ig != 0:
        K = over_S_theta(-lam_ig * S_q)
        if SR * lam_rg != 0:
            roots.append(complex(-lam_ig / (SR * lam_rg)))
    else:
        K = over_S_theta(-lam_rg * S_q)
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


def _relating(model, modes: Sequence[int], pv: complex, comp=None) -> complex:
    """``(RF)_b[delta; delta_c'']`` of the rigid body and ``modes`` at ``pv``.

    The sum form from the Fig. 2 paths: ``(c3 + SR p c1) theta_bar/delta -
    sum_i (c3 lambda_ig_i + SR c1 lambda_rg_i p) q_i/delta`` (``c = 1``
    without compensation).
    """
    paths = model.path_coefficients()
    SR = float(model.constant("SR_rd"))
    num, den = paths["rigid"]
    g1, g3 = (1.0, 1.0) if comp is None else (complex(comp[0](pv)),
                                              complex(comp[1](pv)))
    out = (g3 + SR * pv * g1) * _poly(num, pv) / (float(den[0]) * pv * pv)
    for i in modes:
        out += _mode_term(model, i, pv, comp)
    return complex(out)


def _poly(c, pv: complex) -> complex:
    """The polynomial with coefficients ``c`` (constant first) at ``pv``."""
    return complex(sum(complex(x) * pv**k for k, x in enumerate(c)))


def _mode_term(model, i: int, pv: complex, comp=None) -> complex:
    """Mode ``i``'s term ``-(c3 lambda_ig + SR c1 lambda_rg p) q_i/delta`` at ``pv``."""
    num, den = model.path_coefficients()[f"mode_{i}"]
    SR = float(model.constant("SR_rd"))
    lam_ig = float(model.mode_array("lambda_ig")[i - 1])
    lam_rg = float(model.mode_array("lambda_rg")[i - 1])
    g1, g3 = (1.0, 1.0) if comp is None else (complex(comp[0](pv)),
                                              complex(comp[1](pv)))
    return -(g3 * lam_ig + SR * g1 * lam_rg * pv) * _poly(num, pv) / _poly(den, pv)


def _log_monic(roots: np.ndarray, pv: complex) -> complex:
    """``log prod(pv - r)`` (a sum of logarithms: no overflow)."""
    return complex(np.sum(np.log(pv - np.asarray(roots, dtype=complex))))


def monic_gain(model: Model, j: int, included: Sequence[int], poles: np.ndarray,
               zeros_: np.ndarray, compensation=None) -> float:
    """The monic (Evans) gain ``k_j`` of a step, from the monic polynomials.

    The step's locus is ``1 + K_j B_j/A_j = T_j/RF_prev`` (mode ``j``'s term of
    the relating function over that of the rigid body and the included
    modes), and ``K_j B_j/A_j = k_j B~_j/A~_j`` with ``A~_j``, ``B~_j`` monic
    with roots ``poles`` and ``zeros_``. So ``k_j = (T_j/RF_prev) A~_j/B~_j``
    at any point off the roots; this needs no normalization at ``p = 0`` and
    gives ``k_j`` where ``K_j`` does not exist (``a_bar_j = 0``) or vanishes
    while the zeros move (``S_q_j = 0``, ``l_j != 0``). A second route to
    ``K_j c_B/c_A`` elsewhere.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level).
    j : int
        The mode added.
    included : sequence of int
        The modes already included.
    poles, zeros_ : numpy.ndarray
        The roots of ``A_j`` (the zeros so far and mode ``j``'s poles) and of
        ``B_j`` (:func:`open_loop_zeros`).
    compensation : (Rational, Rational), optional
        ``(c1, c3)`` of Appendix B.

    Returns
    -------
    float
        ``k_j`` (real; ``nan`` where ``RF_prev`` vanishes identically).
    """
    m = as_model(model)
    roots = np.concatenate([np.asarray(poles, complex), np.asarray(zeros_, complex)])
    roots = roots[np.isfinite(roots)]
    scale = float(max(np.abs(roots).max(initial=0.0), m.reference_frequency()))
    best, score = complex(scale, scale), -1.0
    for k in (0, 1, -1, 2, -2, 3, -3):
        for angle in (0.3, 0.7, 0.4, 0.6):
            pt = scale * 2.0**k * np.exp(1j * np.pi * angle)
            d = float(np.min(np.abs(pt - roots), initial=abs(pt))) / abs(pt)
            if d > score:
                best, score = complex(pt), d
        if score >= 0.25:
            break
    prev = _relating(m, included, best, compensation)
    if prev == 0 or not np.isfinite(prev):  # RF_prev vanishes identically
        return float("nan")               # (S_theta = I_E = 0, no mode before)
    with np.errstate(all="ignore"):
        ratio = _mode_term(m, j, best, compensation) / prev
        k = ratio * np.exp(_log_monic(poles, best) - _log_monic(zeros_, best))
    return float(k.real) if np.isfinite(k) else float("nan")


def _criterion(gain: float) -> int | None:
    """180 for a positive gain, 0 for a negative one, None for 0 or not finite."""
    if not np.isfinite(gain) or gain == 0:
        return None
    return 180 if gain > 0 else 0


def _match(prev: np.ndarray, new: np.ndarray, big: float) -> np.ndarray:
    """Assign new roots to previous ones (infinite entries as ``inf``)."""
    def key(z):
        return np.where(np.isfinite(z), z, big * 10)
    cost = np.abs(key(prev)[:, None] - key(new)[None, :])
    both_inf = ~np.isfinite(prev)[:, None] & ~np.isfinite(new)[None, :]
    cost[both_inf] = 0.0
    cols = np.argmin(cost, axis=1)
    if len(np.unique(cols)) != len(cols):  # row minima not a permutation
        _, cols = pair_up(cost)
    # else: every row at its minimum, a lower bound of any assignment: optimal
    return new[cols]


def _zeros(model, modes_, gains, refine=True, compensation=None) -> np.ndarray:
    """Zeros with ``modes_`` included (``gains`` on their forcing); B-1 with comp."""
    if compensation is None:
        return zeros(model, modes_, gains, refine=refine).values
    from booster_sym.numeric.pencil import b1_rosenbrock
    from booster_sym.numeric.roots import _pencil_roots, scaled_system, snap_zeros

    M = b1_rosenbrock(model, compensation[0], compensation[1], list(modes_), gains)
    system = scaled_system(M, float(model.reference_frequency()))
    s, _, _, bounds = _pencil_roots(system, refine, refine)
    z = s * system.omega_ref
    if refine:
        z = snap_zeros(z, bounds * system.omega_ref)
    return z[np.lexsort((z.real, np.round(z.imag, 12)))]


def _points(model, modes_, j, t, size, big, refine_all=False, compensation=None):
    # only the end point of a step is reported: refine there alone
    z = _zeros(model, modes_, {j: t}, refine_all or t >= 1.0, compensation)
    z = z[np.abs(z) < big]
    out = np.full(size, np.inf + 0j)
    out[:len(z)] = z[:size]
    return out


def successive_locus(model: Model, order: Sequence[int] | None = None,
                     max_steps: int = 20000, form: str | None = None,
                     refine_path: bool = False, compensation=None
                     ) -> list[LocusStep]:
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
    compensation : (Rational, Rational), optional
        ``(c1, c3)``: the successive factorization of Equation Summary B-1
        (:class:`booster_sym.inputs.controller.Rational`, unit gain at ``p = 0``).
        The rigid body then starts from the ``u + v + 3`` zeros of
        ``(1 + p^2/omega_z0^2)(N3 D1 + (SR)_rd p N1 D3)``.

    Returns
    -------
    list of LocusStep
        One per added mode; the end points of the last are the zeros of
        ``(RF)_b[delta; delta_c'']``.
    """
    m = as_model(model, form=form)
    n = m.n_modes
    order = list(order) if order is not None else list(range(1, n + 1))
    if sorted(order) != list(range(1, n + 1)):
        raise ValueError(f"order must be a permutation of 1..{n}, got {order}")
    w = m.reference_frequency()
    big = INFINITE * w
    fig2 = m.fig2(warn=False)
    included: list[int] = []
    comp = compensation
    if comp is not None and all(c.is_unity for c in comp):
        comp = None
    prev = _zeros(m, [], {}, True, comp)  # rigid body: -1/SR, +-j omega_z0
    steps = []
    bar = progress(len(order), f"successive locus, {n} modes")
    for j in order:
        pole_j = np.array(fig2.modes[j - 1].poles, dtype=complex)
        start = np.concatenate([prev, pole_j])
        kinds = ["previous zero"] * len(prev) + [f"mode {j} pole"] * 2
        bz, K, form_note = open_loop_zeros(m, j, included, compensation=comp)
        scale = max(float(np.abs(start[np.isfinite(start)]).max(initial=w)), w)
        common = np.array([a for a in start if np.isfinite(a) and
                           np.min(np.abs(bz - a), initial=np.inf) <= 1e-9 * scale],
                          dtype=complex)
        modes_ = included + [j]
        # branches from infinity where B_j has the higher degree (I_E = 0:
        # the rigid body's tail-wags-dog pair is at infinity, not in A_j)
        end = _zeros(m, modes_, {j: 1.0}, True, comp)
        extra = max(0, int(np.sum(np.abs(end) < big)) - len(start))
        kinds += ["infinity"] * extra
        tracked = np.concatenate([start, np.full(extra, np.inf + 0j)])
        size = len(tracked)
        current = tracked.copy()
        history = [current.copy()]
        ts = [0.0]
        t, dt, rejected = 0.0, 0.02, 0
        for _ in range(max_steps):
            if t >= 1.0:
                break
            t_new = min(1.0, t + dt)
            cand = _match(current, _points(m, modes_, j, t_new, size, big,
                                           refine_path, comp), big)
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
            fixed = bool(np.isfinite(tracked[b]) and np.any(
                np.abs(common - tracked[b]) <= 1e-9 * scale))
            branches.append(Branch(complex(tracked[b]), kinds[b],
                                   complex(end) if np.isfinite(end) else None,
                                   paths[:, b], fixed))
        notes: list[str] = []
        finite_start = start[np.isfinite(start)]
        if (np.isfinite(K) and K != 0 and np.all(finite_start != 0)
                and form_note == "normalized"):
            k = K * _monic_ratio(start, bz)
        else:  # no normalized form (or the gyro factor SR p, lambda_igj = 0):
            k = monic_gain(m, j, included, finite_start, bz, comp)  # the monic one
        where = f"modes[{j}]"
        if not np.isfinite(k):  # S_theta = I_E = 0: theta_bar/delta = 0
            warn_case(notes, where, "no-rigid-response",
                      f"the relating function before step {j} vanishes "
                      "identically (S_theta = 0 and I_E = 0: theta_bar/delta = 0, "
                      f"no mode before): the monic gain k_{j} and its criterion "
                      "do not exist (null)")
        for i in included:  # identical mode poles: a factor common to A_j, B_j
            if np.allclose(fig2.modes[i - 1].poles, pole_j, rtol=1e-12, atol=0):
                warn_case(notes, f"{where}.omega", "equal-frequencies",
                          f"the poles of mode {j} are those of mode {i}: their "
                          "factor cancels (cancelled) and stays a zero")
                break
        if K == 0 and k == 0:
            warn_case(notes, where, "not-excited",
                      f"mode {j} is not forced or not sensed: its step moves no "
                      f"root (K_{j} = k_{j} = 0, criteria null); its poles are zeros")
        elif K == 0:
            warn_case(notes, where, "no-forcing-constant",
                      f"S_q_{j} = 0 with l_{j} != 0 (omega_z{j} = 0): K_{j} = 0 and "
                      f"the normalized criterion is undefined (null); the monic "
                      f"gain k_{j} = {k:.6g}")
        steps.append(LocusStep(j, tuple(included), K, k, _criterion(K),
                               _criterion(k), start, bz, common, tuple(branches),
                               np.array(ts), rejected, tuple(notes)))
        included.append(j)
        prev = np.array([b.end for b in branches if b.end is not None],
                        dtype=complex)
        bar.update()
    bar.close()
    return steps
