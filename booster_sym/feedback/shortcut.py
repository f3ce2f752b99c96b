"""The effective-slope shortcut for the gyro-path compensation (Appendix B).

Hofmann & Kezer's footnote to Equation Summary 1 calls Appendix B (the
relating function with rate-path and attitude-path compensation ``c1``,
``c3``) "mainly of academic interest", because the compensation "may be
accurately represented by simpler means": effective values of the bending
slopes sensed by the gyros. This module builds that shortcut and measures it
against the exact Eq. B-1 of :class:`booster_sym.feedback.loop.Loop`.

**Derivation.** With ``theta/delta = S_theta (1 + p^2/omega_z0^2)/p^2`` and
``q_i/delta = S_qi (1 + p^2/omega_zi^2)/D_i(p)`` (Fig. 2),
``delta_c'' = c3 theta_ig + SR p c1 theta_rg`` gives

    (RF)_b = (c3 + SR p c1) theta/delta
             - sum_i (c3 lambda_ig_i + SR p c1 lambda_rg_i) q_i/delta.

Factor out the *rigid-body compensation*

    c_r(p) = (c3 + SR p c1)/(1 + SR p)
           = (N3 D1 + SR p N1 D3) / ((1 + SR p) D1 D3),

(``c_r(0) = 1``; its numerator is the polynomial B-1 must factor at every
step):

    (RF)_b = c_r(p) [ (1 + SR p) theta/delta - sum_i b_i(p) q_i/delta ],
    b_i(p) = (c3 lambda_ig_i + SR p c1 lambda_rg_i)/c_r(p)
           = lambda_ig_i + SR p [lambda_ig_i + (lambda_rg_i - lambda_ig_i) rho(p)],
    rho(p) = c1(p)/c_r(p) = c1 (1 + SR p)/(c3 + SR p c1).

With ``r = c3/c1`` the bracket is the Eq. 1-1 bracket plus one term,

    b_i(p) = lambda_ig_i + SR p lambda_rg_i
             + (lambda_rg_i - lambda_ig_i) (1 - r(p)) SR p/(SR p + r(p)),

which is ``(lambda_rg_i - lambda_ig_i)(1 - r(p))`` well above ``1/SR`` and
vanishes at ``p = 0``.

The rigid term is exact at every ``p``. The shortcut replaces each mode's
bracket ``b_i(p)`` by the Eq. 1-1 form ``lambda_ig_eff + SR p lambda_rg_eff``
with two *real* slopes chosen so that the two agree at one point ``s_i`` of
the mode (:func:`slope_bracket`, :func:`effective_slopes`); with
``d = lambda_rg - lambda_ig``, ``rho = rho(s_i)`` and
``s_i = sigma_i + j omega_i``:

    lambda_rg_eff = lambda_rg + d [Re rho - 1 + (sigma_i/omega_i) Im rho],
    lambda_ig_eff = lambda_ig - SR d Im(rho) |s_i|^2/omega_i,

which at ``s_i = j w_i`` is ``lambda_ig_eff = Re b_i(j w_i)``,
``lambda_rg_eff = Im b_i(j w_i)/(SR w_i)``, i.e.

    lambda_rg_eff = lambda_ig + (lambda_rg - lambda_ig) Re rho(j w_i),
    lambda_ig_eff = lambda_ig - SR w_i (lambda_rg - lambda_ig) Im rho(j w_i).

Then ``(RF)_b ~ c_r(p) (RF)_b^{Eq. 1-1}[lambda_eff](p)``: Equation Summary 1
applies unchanged to the effective-slope vehicle and ``c_r`` goes in series
with ``(PF)_c2`` (:func:`shortcut_loop`). The shortcut is

* exact at every ``p`` when ``c1 = c3`` (``rho = 1``), when the gyros sense
  equal slopes ``lambda_rg_i = lambda_ig_i`` (the term in ``rho`` vanishes:
  the whole signal is ``(c3 + SR p c1) theta_ig``), when ``SR_rd = 0``
  (``b_i = lambda_ig_i``; ``c_r = c3``) and with no bending mode;
* exact for mode ``i``'s term at its own matching point ``s_i``; with
  ``at="pole"`` (``s_i`` the open-loop mode pole) the residue of the loop at
  each bending pole, hence the departure angle of its closed-loop root, is
  exact.

``SR_rd = 0``: the rate path is absent, ``c1`` drops out, ``c_r = c3`` and the
shortcut is exact with ``lambda_ig_eff = lambda_ig``; no complex phase has to
be represented. ``lambda_rg_eff`` does not enter the loop then; it is
returned as its limit ``SR_rd -> 0`` (the formula above with ``rho = c1/c3``),
which is continuous in ``SR_rd``.

The shortcut's ``(RF)_b`` carries one pole more than B-1's, ``-1/SR_rd`` of
``c_r``, nearly cancelled by the effective-slope vehicle's rate-gyro zero
(exactly where all ``lambda_rg_eff_i = lambda_ig_eff_i``): its zeros are B-1's
plus that one, and its closed loop has one root more, near ``-1/SR_rd``
(``ShortcutError.zeros_unmatched_shortcut``, ``roots_unmatched_shortcut``).
Where ``c1`` and ``c3`` are the same function, ``c_r = c3`` is used as it
stands; B-1 then has ``u`` decoupling zeros and the exact closed loop ``u``
fixed roots at the poles of ``c1`` (its two copies of the same unit), which
the shortcut does not have (``*_unmatched_exact``).

**Measured error** (``derivations/effective_slopes.md``, a sweep of lead, lag,
low-pass and notch corners from ``0.1 w_1`` to ``10 w_n`` on five vehicles):
the closed-loop stability and every mode's stabilization kind were kept in all
cases; with every corner above about ``1.5 w_n`` the closed-loop roots were
within 1 % and the margins within 0.1 dB / 0.1 deg; corners in the rigid-body
band or near a mode can cost up to 26 % on a compensation root and several dB
or degrees on a margin, on vehicles whose low modes weigh heavily in the
rigid-body band with gyros sensing different slopes. The zeros of ``(RF)_b``
are reproduced less well than the closed loop (those of ``c_r`` are forced).
:func:`loop_errors` is the check that needs no factoring.

Functions are pure: they read a :class:`~booster_sym.numeric.model.BoosterModel` or a
:class:`~booster_sym.feedback.loop.Loop` and return new objects.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from booster_sym._base.assign import pair_up
from booster_sym.feedback.loop import Loop
from booster_sym.inputs.controller import UNITY, Controller, Rational
from booster_sym.numeric.model import BoosterModel

__all__ = ["MATCH_RULES", "ShortcutError", "effective_slopes", "loop_errors",
           "match_points", "rate_ratio", "rigid_compensation", "shortcut_error",
           "shortcut_loop", "slope_bracket"]

MATCH_RULES = ("resonance", "pole")
"""Where each mode's bracket is matched: ``j omega_i sqrt(a_bar_i)`` or the pole."""

_SAME_RTOL = 1e-12
"""Relative tolerance of ``N1 D3 == N3 D1`` (c1 and c3 the same function)."""

_VANISH = 1e-9
"""``|c3 + SR s c1| <= _VANISH (|c3| + SR |s c1|)``: ``c_r`` vanishes at ``s``."""


# ----------------------------------------------------------------------
# the rigid-body compensation and the bracket


def _poly(c: Sequence[float]) -> np.ndarray:
    return np.asarray(c, dtype=float)


def _same_function(c1: Rational, c3: Rational) -> bool:
    """``c1`` and ``c3`` equal as rational functions (``N1 D3 = N3 D1``)."""
    a = np.polymul(_poly(c1.num), _poly(c3.den))
    b = np.polymul(_poly(c3.num), _poly(c1.den))
    n = max(len(a), len(b))
    a = np.concatenate([np.zeros(n - len(a)), a])
    b = np.concatenate([np.zeros(n - len(b)), b])
    scale = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))), 1e-300)
    return bool(np.max(np.abs(a - b)) <= _SAME_RTOL * scale)


def rigid_compensation(c1: Rational, c3: Rational, SR_rd: float) -> Rational:
    """The rigid-body compensation ``c_r = (c3 + SR p c1)/(1 + SR p)``.

    Parameters
    ----------
    c1, c3 : Rational
        Rate-path and attitude-path compensation (unit gain at ``p = 0``).
    SR_rd : float
        Rate-damping sensitivity ratio (s), ``>= 0``.

    Returns
    -------
    Rational
        ``(N3 D1 + SR p N1 D3) / ((1 + SR p) D1 D3)``, coefficients highest
        power first, ``c_r(0) = 1``; ``c3`` itself where ``SR_rd = 0`` or
        where ``c1`` and ``c3`` are the same function (then ``c_r = c3``
        exactly, with no cancelled factors).
    """
    SR = float(SR_rd)
    if SR < 0 or not math.isfinite(SR):
        raise ValueError(f"SR_rd must be finite and >= 0, got {SR_rd!r}")
    if SR == 0.0 or _same_function(c1, c3):
        return c3
    N1, D1, N3, D3 = (_poly(x) for x in (c1.num, c1.den, c3.num, c3.den))
    num = np.polyadd(np.polymul(N3, D1),
                     SR * np.polymul([1.0, 0.0], np.polymul(N1, D3)))
    den = np.polymul([SR, 1.0], np.polymul(D1, D3))
    return Rational(tuple(num), tuple(den))


def rate_ratio(c1: Rational, c3: Rational, SR_rd: float,
               p: complex | np.ndarray) -> complex | np.ndarray:
    """``rho(p) = c1/c_r = c1 (1 + SR p)/(c3 + SR p c1)``.

    Parameters
    ----------
    c1, c3 : Rational
    SR_rd : float
    p : complex or array_like

    Returns
    -------
    complex or numpy.ndarray
        1 at ``p = 0``, and everywhere when ``c1 = c3``; ``c1/c3`` when
        ``SR_rd = 0``; non-finite where ``c_r(p) = 0``.
    """
    pv = np.asarray(p, dtype=complex)
    if _same_function(c1, c3):
        return complex(1.0) if pv.ndim == 0 else np.ones_like(pv)
    a, b = c1(pv), c3(pv)
    with np.errstate(all="ignore"):
        out = a * (1 + SR_rd * pv) / (b + SR_rd * pv * a)
    return complex(out) if np.ndim(out) == 0 else out


def slope_bracket(c1: Rational, c3: Rational, SR_rd: float, lambda_ig: float,
                  lambda_rg: float, p: complex | np.ndarray
                  ) -> complex | np.ndarray:
    """One mode's bracket ``b(p) = (c3 lambda_ig + SR p c1 lambda_rg)/c_r(p)``.

    Evaluated as ``lambda_ig + SR p [lambda_ig + (lambda_rg - lambda_ig)
    rho(p)]`` (:func:`rate_ratio`), which is the same function and stays
    exact where ``c1 = c3`` or ``lambda_rg = lambda_ig``.

    Parameters
    ----------
    c1, c3 : Rational
    SR_rd : float
    lambda_ig, lambda_rg : float
        The mode's slopes at the integrating and the rate gyro.
    p : complex or array_like

    Returns
    -------
    complex or numpy.ndarray
        Equal to ``lambda_ig + SR p lambda_rg`` (Eq. 1-1) when ``c1 = c3``.
    """
    pv = np.asarray(p, dtype=complex)
    d = lambda_rg - lambda_ig
    rho = rate_ratio(c1, c3, SR_rd, pv) if d else np.zeros_like(pv)
    out = lambda_ig + SR_rd * pv * (lambda_ig + d * rho)
    return complex(out) if np.ndim(out) == 0 else out


# ----------------------------------------------------------------------
# effective slopes


def _simple(model: BoosterModel) -> BoosterModel:
    return model.with_level("simplified") if model.level == "full" else model


def match_points(model: BoosterModel, at: str = "resonance") -> np.ndarray:
    """The point ``s_i`` of each mode at which its bracket is matched.

    Parameters
    ----------
    model : BoosterModel
        One vehicle (any level; the full level uses its simplified Fig. 2).
    at : {"resonance", "pole"}
        ``"resonance"``: ``j omega_i sqrt(a_bar_i)`` (the ``resonance`` of
        Fig. 2); ``"pole"``: the mode's open-loop pole in the upper half plane
        (``-zeta_i omega_i + j omega_i sqrt(a_bar_i - zeta_i^2)``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(n,)``. A mode with ``a_bar_i <= 0`` (no resonance)
        is matched at ``j omega_i``; with ``"pole"``, a mode whose poles are
        real is matched at its resonance.
    """
    if at not in MATCH_RULES:
        raise ValueError(f"at must be one of {MATCH_RULES}, got {at!r}")
    model._single_only("match_points")
    m = _simple(model)
    n = m.n_modes
    om = m.mode_array("omega")
    a_bar = np.array([M.a_bar for M in m.fig2(warn=False).modes], dtype=float)
    res = 1j * om * np.sqrt(np.where(a_bar > 0, a_bar, 1.0))
    if at == "resonance" or n == 0:
        return res.astype(complex)
    pairs = np.asarray(m.poles(), dtype=complex)[2:].reshape(n, 2)
    top = np.where(pairs[:, 0].imag >= pairs[:, 1].imag, pairs[:, 0], pairs[:, 1])
    return np.where(top.imag > 0, top, res).astype(complex)


def effective_slopes(model: BoosterModel, c1: Rational, c3: Rational,
                     SR_rd: float | None = None, at: str = "resonance"
                     ) -> tuple[np.ndarray, np.ndarray]:
    """The effective sensed slopes that stand in for ``c1`` and ``c3``.

    Real ``lambda_ig_eff_i``, ``lambda_rg_eff_i`` with
    ``lambda_ig_eff_i + SR s_i lambda_rg_eff_i = b_i(s_i)`` at each mode's
    matching point ``s_i`` (:func:`match_points`, :func:`slope_bracket`;
    module docstring).

    Parameters
    ----------
    model : BoosterModel
        One vehicle.
    c1, c3 : Rational
        Rate-path and attitude-path compensation.
    SR_rd : float, optional
        Default the vehicle's.
    at : {"resonance", "pole"}, default "resonance"

    Returns
    -------
    lambda_ig_eff, lambda_rg_eff : numpy.ndarray
        Shape ``(n,)``. With ``SR_rd = 0``: ``lambda_ig`` itself and the
        ``SR_rd -> 0`` limit of ``lambda_rg_eff`` (which then does not enter
        the loop). ``nan`` where ``c_r(s_i) = 0`` (to ``1e-9`` of its two
        terms) and the mode's gyros sense different slopes: the bracket has a
        pole there and no shortcut exists. A mode with ``lambda_rg_i =
        lambda_ig_i`` keeps its slopes whatever ``c_r`` does.
    """
    SR = float(model.constant("SR_rd")) if SR_rd is None else float(SR_rd)
    lig = np.asarray(model.mode_array("lambda_ig"), dtype=float)
    lrg = np.asarray(model.mode_array("lambda_rg"), dtype=float)
    s = match_points(model, at)
    d = lrg - lig
    a, b = c1(s), c3(s)
    vanishes = np.abs(b + SR * s * a) <= _VANISH * (np.abs(b) + SR * np.abs(s * a))
    with np.errstate(all="ignore"):
        rho = np.where(d != 0, rate_ratio(c1, c3, SR, s), 1.0)
        rho = np.where((d != 0) & vanishes, complex(np.nan, np.nan), rho)
        # lambda_ig_eff + SR s lambda_rg_eff = lambda_ig + SR s (lambda_ig + d rho)
        # solved for two reals at s = sigma + j omega (module docstring)
        lrg_eff = lrg + d * ((rho.real - 1) + s.real / s.imag * rho.imag)
        lig_eff = lig - SR * d * rho.imag * np.abs(s) ** 2 / s.imag
    return np.asarray(lig_eff, dtype=float), np.asarray(lrg_eff, dtype=float)


# ----------------------------------------------------------------------
# the shortcut loop


def _times(a: Rational, b: Rational) -> Rational:
    return Rational(tuple(np.polymul(_poly(a.num), _poly(b.num))),
                    tuple(np.polymul(_poly(a.den), _poly(b.den))))


def shortcut_loop(loop: Loop, at: str = "resonance") -> Loop:
    """The loop of the effective-slope vehicle, with ``c_r`` in the forward path.

    Parameters
    ----------
    loop : Loop
        The exact loop (vehicle, its level, controller with ``c1``, ``c3``).
    at : {"resonance", "pole"}, default "resonance"
        Matching rule of :func:`effective_slopes`.

    Returns
    -------
    Loop
        ``BoosterModel.from_values`` of the vehicle with each
        ``lambda_ig_i``, ``lambda_rg_i`` replaced by the effective slopes (same
        level, input and assumptions), in a controller equal to the loop's
        but ``c1 = c3 = 1`` and ``c2`` replaced by ``c2 c_r``
        (:func:`rigid_compensation`).

    Raises
    ------
    ValueError
        An effective slope is not finite (``c_r`` vanishes at a matching
        point).
    """
    model = loop.model
    SR = float(loop.SR_rd)
    lig, lrg = effective_slopes(model, loop.c1, loop.c3, SR, at)
    if not (np.all(np.isfinite(lig)) and np.all(np.isfinite(lrg))):
        bad = [i + 1 for i in range(len(lig))
               if not (math.isfinite(lig[i]) and math.isfinite(lrg[i]))]
        raise ValueError(f"no effective slopes for mode(s) {bad}: the rigid-body "
                         "compensation c_r vanishes at the matching point")
    slopes = {}
    for i in range(model.n_modes):
        slopes[f"lambda_ig_{i + 1}"] = float(lig[i])
        slopes[f"lambda_rg_{i + 1}"] = float(lrg[i])
    eff = model.with_values(slopes, name=f"{model.name} (effective slopes)")
    c_r = rigid_compensation(loop.c1, loop.c3, SR)
    ctrl: Controller = dataclasses.replace(loop.controller, c1=UNITY, c3=UNITY,
                                           c2=_times(loop.controller.c2, c_r))
    return Loop(eff, ctrl)


# ----------------------------------------------------------------------
# the error of the shortcut


def loop_errors(loop: Loop, at: str = "resonance",
                omega: np.ndarray | None = None) -> tuple[float, float, float]:
    """The shortcut's open-loop error along ``p = j omega``, without factoring.

    The check a designer can run before trusting the shortcut: two frequency
    responses, B-1's (the Fig. 3 paths summed) and the shortcut's.

    Parameters
    ----------
    loop : Loop
        The exact loop.
    at : {"resonance", "pole"}, default "resonance"
    omega : array_like, optional
        Frequencies (rad/s); default
        :func:`booster_sym.feedback.verdicts.frequency_grid`
        of the *shortcut* loop (dense near its poles, which are B-1's plus
        ``-1/SR_rd``, and near its zeros: nothing of B-1 is factored).

    Returns
    -------
    loop_error : float
        ``max |L_shortcut - L|/|L|``.
    return_difference_error : float
        ``eps = max |L_shortcut - L|/|1 + L|``. Below 1 along the whole axis
        the closed loops have the same number of right half-plane roots; in
        the sweep of ``derivations/effective_slopes.md`` the closed-loop
        roots' relative error stayed below ``5.5 eps``, and below 0.8 % where
        ``eps < 0.003``.
    frequency : float
        Where ``eps`` is largest (rad/s).
    """
    from booster_sym.feedback.verdicts import frequency_grid

    sl = shortcut_loop(loop, at)
    w = frequency_grid(sl) if omega is None else np.asarray(omega, dtype=float)
    with np.errstate(all="ignore"):
        h = np.asarray(loop.open_loop(1j * w))
        dh = np.abs(np.asarray(sl.open_loop(1j * w)) - h)
        rel = dh / np.abs(h)
        rd = dh / np.abs(1 + h)
    k = int(np.nanargmax(rd))
    return float(np.nanmax(rel)), float(rd[k]), float(w[k])


def _match(exact: np.ndarray, approx: np.ndarray, floor: float
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Pair two root sets by a minimum-cost assignment (relative distance).

    Returns the indices of the pairs in ``exact`` and in ``approx`` and the
    indices of each set's leftovers.
    """
    e = np.asarray(exact, dtype=complex)
    a = np.asarray(approx, dtype=complex)
    none = np.zeros(0, dtype=int)
    if len(e) == 0 or len(a) == 0:
        return none, none, np.arange(len(e)), np.arange(len(a))
    cost = np.abs(e[:, None] - a[None, :]) / np.maximum(np.abs(e[:, None]), floor)
    rows, cols = pair_up(cost)
    return (rows, cols, np.setdiff1d(np.arange(len(e)), rows),
            np.setdiff1d(np.arange(len(a)), cols))


def _cached_copy(loop: Loop) -> Loop:
    """A private copy of ``loop`` whose :meth:`Loop.zeros` is computed once.

    ``Loop.zeros`` is not cached and :func:`booster_sym.feedback.verdicts.analyze_loop`
    asks for it once per mode (through ``open_loop_zeros``); the copy keeps
    the caller's loop untouched.
    """
    out = Loop(loop.model, loop.controller)
    zeros = functools.lru_cache(maxsize=1)(out.zeros)
    out.zeros = zeros  # type: ignore[method-assign]
    return out


def _max_damping_error(e: np.ndarray, a: np.ndarray) -> float:
    keep = (np.abs(e) > 0) & (np.abs(a) > 0)
    if not np.any(keep):
        return 0.0
    ze = -e[keep].real / np.abs(e[keep])
    za = -a[keep].real / np.abs(a[keep])
    return float(np.max(np.abs(za - ze)))


def _rel(e: np.ndarray, a: np.ndarray, floor: float) -> np.ndarray:
    return np.abs(a - e) / np.maximum(np.abs(e), floor)


def _dfinite(a: float | None, b: float | None) -> float | None:
    if a is None or b is None:
        return None
    return float(b - a)


def _wrap(deg: float) -> float:
    return math.remainder(deg, 360.0)


@dataclass(frozen=True)
class ShortcutError:
    """The errors of the effective-slope shortcut against the exact B-1 loop.

    Attributes
    ----------
    at : str
        The matching rule used.
    lambda_ig_eff, lambda_rg_eff : numpy.ndarray
        The effective slopes.
    c_r : Rational
        The rigid-body compensation put in series with ``c2``.
    zeros_exact, zeros_shortcut : numpy.ndarray
        Matched finite zeros of ``(RF)_b[delta; delta_c'']``: B-1's and the
        shortcut's (the effective-slope vehicle's and ``c_r``'s), pair by pair.
    zero_errors : numpy.ndarray
        ``|z_shortcut - z_exact|/|z_exact|`` of each pair.
    zero_from_c_r : numpy.ndarray
        Boolean, per pair: the shortcut's zero is one of ``c_r`` (a
        *compensation zero*, exact in the shortcut by construction) rather than
        one of the effective-slope vehicle (a *vehicle zero*).
    zeros_unmatched_exact, zeros_unmatched_shortcut : numpy.ndarray
        Zeros left over (module docstring: the near-cancelled rate-gyro zero
        of the shortcut; B-1's decoupling zeros where ``c1 = c3``).
    roots_exact, roots_shortcut : numpy.ndarray
        Matched closed-loop roots.
    root_errors : numpy.ndarray
        Relative error of each pair.
    roots_unmatched_exact, roots_unmatched_shortcut : numpy.ndarray
        Closed-loop roots left over.
    max_loop_error : float
        ``max |L_shortcut - L| / |L|`` of the open loops ``L = (PF)_bcs`` along
        ``p = j omega`` (the union of both loops'
        :func:`booster_sym.feedback.verdicts.frequency_grid`).
    max_return_difference_error : float
        ``max |L_shortcut - L| / |1 + L|`` on the same grid. Below 1 the two
        closed loops have the same number of right half-plane roots (the
        Nyquist count cannot change: ``L`` and ``L_shortcut`` have the same
        right half-plane poles), and closed-loop roots near the axis move by
        about that fraction of their distance to the neighbouring open-loop
        singularities.
    stable_exact, stable_shortcut : bool
        Closed-loop stability of each
        (:func:`booster_sym.feedback.verdicts.analyze_loop`).
    modes_exact, modes_shortcut : tuple of ModeVerdict
        Per-mode verdicts of each loop.
    rigid_exact, rigid_shortcut : RigidMargins
        Rigid-body margins of each loop.
    """

    at: str
    lambda_ig_eff: np.ndarray
    lambda_rg_eff: np.ndarray
    c_r: Rational
    zeros_exact: np.ndarray
    zeros_shortcut: np.ndarray
    zero_errors: np.ndarray
    zero_from_c_r: np.ndarray
    zeros_unmatched_exact: np.ndarray
    zeros_unmatched_shortcut: np.ndarray
    roots_exact: np.ndarray
    roots_shortcut: np.ndarray
    root_errors: np.ndarray
    roots_unmatched_exact: np.ndarray
    roots_unmatched_shortcut: np.ndarray
    max_loop_error: float
    max_return_difference_error: float
    stable_exact: bool
    stable_shortcut: bool
    modes_exact: tuple
    modes_shortcut: tuple
    rigid_exact: object
    rigid_shortcut: object

    @property
    def max_zero_error(self) -> float:
        """Largest relative error of a matched zero (0 for none)."""
        return float(np.max(self.zero_errors)) if len(self.zero_errors) else 0.0

    @property
    def max_vehicle_zero_error(self) -> float:
        """Largest relative error of a matched vehicle zero (not ``c_r``'s)."""
        e = self.zero_errors[~self.zero_from_c_r]
        return float(np.max(e)) if len(e) else 0.0

    @property
    def max_compensation_zero_error(self) -> float:
        """Largest relative error of a matched zero of ``c_r``."""
        e = self.zero_errors[self.zero_from_c_r]
        return float(np.max(e)) if len(e) else 0.0

    @property
    def max_root_damping_error(self) -> float:
        """Largest ``|zeta_shortcut - zeta_exact|`` of the matched closed-loop roots.

        ``zeta = -Re(r)/|r|``: what a relative root error means for a lightly
        damped bending root.
        """
        return _max_damping_error(self.roots_exact, self.roots_shortcut)

    @property
    def max_vehicle_zero_damping_error(self) -> float:
        """Largest ``|zeta_shortcut - zeta_exact|`` of the matched vehicle zeros."""
        keep = ~self.zero_from_c_r
        return _max_damping_error(self.zeros_exact[keep], self.zeros_shortcut[keep])

    @property
    def max_bending_root_error(self) -> float:
        """Largest relative error of a closed-loop bending root.

        The root nearest each mode's open-loop pole
        (``ModeVerdict.closed_loop_pole``) in each loop; 0 without verdicts.
        """
        out = [abs(b.closed_loop_pole - a.closed_loop_pole) / abs(a.closed_loop_pole)
               for a, b in zip(self.modes_exact, self.modes_shortcut, strict=True)]
        return float(max(out, default=0.0))

    @property
    def max_bending_root_damping_error(self) -> float:
        """Largest ``|zeta_shortcut - zeta_exact|`` of the closed-loop bending roots."""
        e = np.array([a.closed_loop_pole for a in self.modes_exact], dtype=complex)
        a = np.array([b.closed_loop_pole for b in self.modes_shortcut], dtype=complex)
        return _max_damping_error(e, a)

    @property
    def max_root_error(self) -> float:
        """Largest relative error of a matched closed-loop root (0 for none)."""
        return float(np.max(self.root_errors)) if len(self.root_errors) else 0.0

    @property
    def same_verdicts(self) -> bool:
        """Same stability and the same stabilization kind for every mode."""
        return self.stable_exact == self.stable_shortcut and all(
            a.stabilization == b.stabilization
            for a, b in zip(self.modes_exact, self.modes_shortcut, strict=True))

    def verdict_differences(self) -> list[dict]:
        """Per-mode differences, shortcut minus exact.

        Returns
        -------
        list of dict
            One per mode: ``mode``, ``same_kind``, ``peak_gain_db``,
            ``phase_margin_deg``, ``gain_margin_db`` (``None`` where either
            loop has none), ``departure_deg`` (wrapped to ``(-180, 180]``).
        """
        out = []
        for a, b in zip(self.modes_exact, self.modes_shortcut, strict=True):
            out.append({
                "mode": a.mode, "same_kind": a.stabilization == b.stabilization,
                "peak_gain_db": float(b.peak_gain_db - a.peak_gain_db),
                "phase_margin_deg": _dfinite(a.phase_margin_deg, b.phase_margin_deg),
                "gain_margin_db": _dfinite(a.gain_margin_db, b.gain_margin_db),
                "departure_deg": _wrap(b.departure_deg - a.departure_deg)})
        return out

    def rigid_differences(self) -> dict:
        """Rigid-body margin differences, shortcut minus exact.

        Returns
        -------
        dict
            ``phase_margin_deg``, ``crossover`` (relative), ``gain_margin_db``,
            ``gain_margin_lower_db``; ``None`` where either loop has none.
        """
        a, b = self.rigid_exact, self.rigid_shortcut
        cross = None if a.crossover is None or b.crossover is None else \
            float(b.crossover / a.crossover - 1)
        return {"phase_margin_deg": _dfinite(a.phase_margin_deg, b.phase_margin_deg),
                "crossover": cross,
                "gain_margin_db": _dfinite(a.gain_margin_db, b.gain_margin_db),
                "gain_margin_lower_db": _dfinite(a.gain_margin_lower_db,
                                                 b.gain_margin_lower_db)}

    def max_margin_error(self, within_db: float = 20.0) -> tuple[float, float]:
        """Largest gain-type (dB) and phase-type (deg) verdict differences.

        Parameters
        ----------
        within_db : float, default 20.0
            A gain quantity (peak gain, gain margin) is compared only where
            the exact loop's value lies within ``within_db`` of 0 dB: a
            40 dB gain margin off by 2 dB changes no verdict.

        Returns
        -------
        db : float
            Max ``|difference|`` of the per-mode peak gains and gain margins
            and the rigid-body gain margins (dB).
        deg : float
            Max ``|difference|`` of the per-mode and rigid phase margins and
            the departure angles (deg).
        """
        db, deg = [0.0], [0.0]
        for d, a in zip(self.verdict_differences(), self.modes_exact, strict=True):
            if abs(a.peak_gain_db) <= within_db:
                db.append(abs(d["peak_gain_db"]))
            if d["gain_margin_db"] is not None and abs(a.gain_margin_db) <= within_db:
                db.append(abs(d["gain_margin_db"]))
            if d["phase_margin_deg"] is not None:
                deg.append(abs(d["phase_margin_deg"]))
            deg.append(abs(d["departure_deg"]))
        r = self.rigid_differences()
        for k in ("gain_margin_db", "gain_margin_lower_db"):
            v = getattr(self.rigid_exact, k)
            if r[k] is not None and abs(v) <= within_db:
                db.append(abs(r[k]))
        if r["phase_margin_deg"] is not None:
            deg.append(abs(r["phase_margin_deg"]))
        return max(db), max(deg)


def shortcut_error(loop: Loop, at: str = "resonance", verdicts: bool = True
                   ) -> ShortcutError:
    """The shortcut's errors against the exact B-1 loop.

    Parameters
    ----------
    loop : Loop
        The exact loop with its ``c1`` and ``c3``.
    at : {"resonance", "pole"}, default "resonance"
        Matching rule of :func:`effective_slopes`.
    verdicts : bool, default True
        Also run :func:`booster_sym.feedback.verdicts.analyze_loop` on both loops
        (otherwise the verdict fields are empty and stability is the roots').

    Returns
    -------
    ShortcutError
        Zeros and closed-loop roots matched by a minimum-cost assignment,
        relative errors, leftovers, and the verdicts of both loops.
    """
    from booster_sym.feedback.verdicts import analyze_loop, frequency_grid

    sl = _cached_copy(shortcut_loop(loop, at))
    loop = _cached_copy(loop)
    c_r = rigid_compensation(loop.c1, loop.c3, loop.SR_rd)
    floor = 1e-9 * float(loop.model.reference_frequency())
    lig, lrg = (np.asarray(sl.model.mode_array(k)) for k in ("lambda_ig", "lambda_rg"))

    z_exact = loop.zeros().values
    z_veh, z_cr = sl.zeros().values, c_r.zeros()
    z_short = np.concatenate([z_veh, z_cr])
    i, j, li, lj = _match(z_exact, z_short, floor)
    ze, zs, zle, zls = z_exact[i], z_short[j], z_exact[li], z_short[lj]
    from_cr = j >= len(z_veh)

    if verdicts:
        a_e, a_s = analyze_loop(loop), analyze_loop(sl)
        r_exact, r_short = a_e["closed_loop_poles"], a_s["closed_loop_poles"]
        st_e, st_s = a_e["stable"], a_s["stable"]
        modes = (tuple(a_e["modes"]), tuple(a_s["modes"]))
        rigid = (a_e["rigid"], a_s["rigid"])
    else:
        r_exact, r_short = loop.closed_loop_poles(), sl.closed_loop_poles()
        st_e = bool(np.all(r_exact.real < 0))
        st_s = bool(np.all(r_short.real < 0))
        modes, rigid = ((), ()), (None, None)
    w = np.union1d(frequency_grid(loop), frequency_grid(sl))
    with np.errstate(all="ignore"):
        h_e = np.asarray(loop.open_loop(1j * w))
        dh = np.abs(np.asarray(sl.open_loop(1j * w)) - h_e)
        loop_err = float(np.nanmax(dh / np.abs(h_e)))
        rd_err = float(np.nanmax(dh / np.abs(1 + h_e)))
    i, j, li, lj = _match(r_exact, r_short, floor)
    re_, rs, rle, rls = r_exact[i], r_short[j], r_exact[li], r_short[lj]
    return ShortcutError(
        at=at, lambda_ig_eff=lig, lambda_rg_eff=lrg, c_r=c_r,
        zeros_exact=ze, zeros_shortcut=zs, zero_errors=_rel(ze, zs, floor),
        zero_from_c_r=from_cr,
        zeros_unmatched_exact=zle, zeros_unmatched_shortcut=zls,
        roots_exact=re_, roots_shortcut=rs, root_errors=_rel(re_, rs, floor),
        roots_unmatched_exact=rle, roots_unmatched_shortcut=rls,
        max_loop_error=loop_err, max_return_difference_error=rd_err,
        stable_exact=bool(st_e), stable_shortcut=bool(st_s),
        modes_exact=modes[0], modes_shortcut=modes[1],
        rigid_exact=rigid[0], rigid_shortcut=rigid[1])
