"""Fig. 6(a-f) of Hofmann & Kezer: the root locus versus ``S_oc`` of one bending mode.

The paper's closing example (section *Relation of control system analysis to
control system design*) closes the loop around the rigid booster and one
bending mode, with the nozzle and actuator "represented as a single first
order lag", both gyros at one station (``lambda_G1 = lambda_rg1 =
lambda_ig1``), ``(PF)_c1 = (PF)_c3 = 1`` and ``(PF)_c2`` the forward-path
compensation, and sketches the locus versus ``S_oc`` at a fixed ``(SR)_rd``
"for three cases of the possible locations of the zeros of
``(RF)_b[delta; delta_c'']`` with and without second order low pass
compensation". It states: (a), (d), (e) are correctly compensated, (b), (c),
(f) are not; and in flight (d) becomes (f) when ``omega_1 sqrt(a_bar_1) /
omega_z1`` rises through 1, (a) becomes (c) when ``lambda_rg1/phi_g1`` turns
from negative to positive.

The mapping of (a)-(f) (:data:`SITUATIONS`), from the text alone (the
figure itself is not in the machine-read copy):

* the footnote on "a case without compensation, ``(PF)_c2 = 1``" reads
  "see Fig. 6(a), (c), and (e)": (a), (c), (e) are uncompensated, so (b),
  (d), (f) are the same three zero configurations with the low pass;
* (a) -> (c) is a change of the sign of ``lambda_rg1/phi_g1`` alone, from
  negative to positive: (a) and (c) share the resonance ratio and have
  ``lambda_G/phi_g < 0`` and ``> 0``;
* (d) -> (f) is a rise of the resonance ratio through 1 alone: (c, d) have
  ratio < 1 and (e, f) ratio > 1, both with ``lambda_G/phi_g > 0``.

Hence (a, b) is Fig. 5 case 1, (c, d) case 2 and (e, f) case 4, and the
statement agrees with Table 1: cases 1 and 4 have 90 deg of lag at the
bending pole (the uncompensated loop phase-stabilizes the mode), case 2 has
270 deg (it needs the low pass's lag, about 180 deg at the bending frequency).
Case 3 (also 270 deg) is not in Fig. 6; :func:`fig6_vehicle` builds it too.

The vehicles are the built-in example's first mode (:func:`fig6_vehicle`);
the actuator is the first-order lag ``1/(1 + tau p)`` with ``tau = 2 zeta_n /
omega_n`` of the example's nozzle (1/70 s, the same low-frequency phase as
its quadratic; :func:`fig6_actuator`); the low pass is designed as the paper
says, to give the phase shift the uncompensated locus asks for at the bending
frequency (:func:`fig6_c2`).

"Correctly compensated" is made precise in :func:`compensation_verdict`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import departure, gain_locus, mode_poles
from booster_sym.inputs.controller import Actuator, Controller, Rational
from booster_sym.inputs.vehicle import Mode, Vehicle, builtin_vehicle
from booster_sym.numeric.cases import mode_case
from booster_sym.numeric.model import BoosterModel

__all__ = ["Situation", "SITUATIONS", "PAPER_CORRECT", "CompensationVerdict",
           "HIGH_RATIO", "S_OC_RANGE", "S_OC_NOMINAL", "LOW_PASS_ZETA",
           "one_mode_vehicle", "fig6_vehicle", "fig6_actuator", "low_pass",
           "low_pass_for_phase", "fig6_c2", "case_loop", "situation_loop",
           "compensation_verdict", "reproduce_fig6", "departure_flip",
           "departure_swap", "rigid_stability_limit", "verdict_grid"]

HIGH_RATIO = 1.4
"""Resonance ratio ``omega_1 sqrt(a_bar_1)/omega_z1`` of the cases above 1."""

S_OC_RANGE = (-4.0, 0.0)
"""Gain range of the loci (eight times the nominal gain)."""

S_OC_NOMINAL = -0.5
"""The built-in example's nominal gain; the useful range must contain it."""

LOW_PASS_ZETA = 0.5
"""Damping ratio of the second-order low pass ``(PF)_c2``."""


@dataclass(frozen=True)
class Situation:
    """One panel of Fig. 6.

    Attributes
    ----------
    label : str
        ``"a"`` .. ``"f"``.
    case : int
        Fig. 5 case of the zero configuration (1, 2 or 4).
    compensated : bool
        With the second-order low pass ``(PF)_c2``.
    paper_correct : bool
        The paper's verdict: correctly compensated.
    why : str
        Which words of the paper place it.
    """

    label: str
    case: int
    compensated: bool
    paper_correct: bool
    why: str


SITUATIONS: dict[str, Situation] = {
    "a": Situation("a", 1, False, True,
                   "uncompensated (footnote: 'see Fig. 6(a), (c), and (e)'); "
                   "lambda_rg1/phi_g1 < 0 before the change (a) -> (c)"),
    "b": Situation("b", 1, True, False, "(a)'s configuration with the low pass"),
    "c": Situation("c", 2, False, False,
                   "uncompensated; lambda_rg1/phi_g1 > 0 after (a) -> (c); "
                   "ratio < 1 as (d) before (d) -> (f)"),
    "d": Situation("d", 2, True, True,
                   "(c)'s configuration with the low pass; ratio < 1 before "
                   "(d) -> (f)"),
    "e": Situation("e", 4, False, True,
                   "uncompensated; (f)'s configuration"),
    "f": Situation("f", 4, True, False,
                   "ratio > 1 after (d) -> (f), lambda_rg1/phi_g1 > 0 as (d)"),
}
"""The six panels of Fig. 6, mapped onto Fig. 5 cases (module docstring)."""

PAPER_CORRECT = {k: s.paper_correct for k, s in SITUATIONS.items()}
"""The paper's statement: (a), (d), (e) correctly compensated."""


# ----------------------------------------------------------------------
# the vehicles, the actuator and the low pass


def one_mode_vehicle(lambda_G: float | None = None, ratio: float | None = None,
                     base: Vehicle | None = None) -> Vehicle:
    """The base vehicle's first mode alone, with a chosen sensed slope and ratio.

    Parameters
    ----------
    lambda_G : float, optional
        ``lambda_rg_1 = lambda_ig_1`` (1/m; both gyros at one station);
        default the base's ``lambda_rg_1``.
    ratio : float, optional
        The resonance ratio ``omega_1 sqrt(a_bar_1)/omega_z1`` (> 0); default
        the base's own. ``omega_1`` is solved from it: ``omega_1^2 a_bar_1 =
        omega_1^2 - T phi_g1 lambda_g1/m`` and ``omega_z1`` does not depend
        on ``omega_1``.
    base : Vehicle, optional
        Default the built-in example.

    Returns
    -------
    Vehicle
        One mode; the gimbal slope ``lambda_g``, ``phi_g``, the damping and
        every booster constant are the base's.

    Raises
    ------
    ValueError
        A ratio that is not positive.
    """
    base = builtin_vehicle() if base is None else base
    m1 = base.modes[0]
    lam = m1.lambda_rg if lambda_G is None else float(lambda_G)
    omega = m1.omega
    if ratio is not None:
        if not ratio > 0:
            raise ValueError(f"the resonance ratio must be > 0, got {ratio}")
        probe = BoosterModel(base.with_modes([m1]))
        wz_sq = probe.fig2(warn=False).modes[0].omega_z_sq
        shift = base.T * m1.phi_g * m1.lambda_g / base.m
        omega = math.sqrt(ratio * ratio * wz_sq + shift)
    mode = Mode(omega, m1.zeta, m1.phi_g, m1.lambda_g, lam, lam)
    return base.with_modes([mode])


def fig6_vehicle(case: int, ratio: float | None = None,
                 base: Vehicle | None = None) -> Vehicle:
    """A one-mode vehicle in a Fig. 5 case, from the built-in example's first mode.

    Parameters
    ----------
    case : {1, 2, 3, 4}
        Cases 1, 3: ``lambda_G/phi_g < 0``; 2, 4: ``> 0`` (``lambda_G =
        lambda_rg = lambda_ig`` of the magnitude of the example's
        ``lambda_rg_1``). Cases 1, 2: resonance ratio below 1; 3, 4: above.
    ratio : float, optional
        The resonance ratio; default the example's own (0.27) for cases 1, 2
        and :data:`HIGH_RATIO` for 3, 4 (:func:`one_mode_vehicle`).
    base : Vehicle, optional
        The vehicle whose first mode is used; default the built-in example.

    Returns
    -------
    Vehicle

    Raises
    ------
    ValueError
        An unknown case, a ratio on the wrong side of 1, or a vehicle that
        does not classify as asked (:func:`booster_sym.numeric.cases.mode_case`).
    """
    if case not in (1, 2, 3, 4):
        raise ValueError(f"case must be 1..4, got {case!r}")
    base = builtin_vehicle() if base is None else base
    m1 = base.modes[0]
    sign = -1.0 if case in (1, 3) else 1.0
    lam = sign * abs(m1.lambda_rg) * math.copysign(1.0, m1.phi_g)
    if ratio is None and case in (3, 4):
        ratio = HIGH_RATIO
    if ratio is not None and (ratio < 1) != (case in (1, 2)):
        raise ValueError(f"case {case} needs a ratio "
                         f"{'below' if case in (1, 2) else 'above'} 1, got {ratio}")
    v = one_mode_vehicle(lam, ratio, base).replace(name=f"Fig. 6 case {case}",
                                                   path=f"<fig6:case{case}>")
    got = mode_case(BoosterModel(v), 1)
    if got.case != case:
        raise ValueError(f"the vehicle classifies as case {got.case}, not {case}: "
                         f"{got.note}")
    return v


def fig6_actuator(tau: float | None = None, base: Vehicle | None = None) -> Actuator:
    """The paper's single first-order lag ``1/(1 + tau p)``.

    Parameters
    ----------
    tau : float, optional
        Time constant (s); default ``2 zeta_n/omega_n`` of ``base``'s nozzle
        (the quadratic's low-frequency phase: 1/70 s for the example).
    base : Vehicle, optional
        Default the built-in example.

    Returns
    -------
    Actuator
    """
    if tau is None:
        base = builtin_vehicle() if base is None else base
        tau = 2 * base.zeta_n / base.omega_n
    return Actuator("lag", tau=float(tau))


def low_pass(omega: float, zeta: float = LOW_PASS_ZETA) -> Rational:
    """The second-order low pass ``1/(1 + 2 zeta p/omega + p^2/omega^2)``.

    Parameters
    ----------
    omega : float
        Corner frequency (rad/s).
    zeta : float, default 0.5

    Returns
    -------
    Rational
    """
    return Rational((1.0,), (1.0 / omega**2, 2.0 * zeta / omega, 1.0))


def low_pass_for_phase(phase_deg: float, frequency: float,
                       zeta: float = LOW_PASS_ZETA) -> Rational:
    """The second-order low pass with a given phase at ``j frequency``.

    Parameters
    ----------
    phase_deg : float
        In ``(-180, 0)`` (a low pass only lags).
    frequency : float
        rad/s.
    zeta : float, default 0.5

    Returns
    -------
    Rational
        :func:`low_pass` with the corner ``omega`` solving ``arg = phase_deg``
        at ``p = j frequency`` (checked by evaluating it).

    Raises
    ------
    ValueError
        A phase outside ``(-180, 0)``.
    """
    lag = -float(phase_deg)
    if not 0.0 < lag < 180.0:
        raise ValueError(f"a low pass lags by 0..180 deg, asked {phase_deg}")
    # tan(lag) = 2 zeta r / (1 - r^2), r = frequency/omega
    if abs(lag - 90.0) < 1e-12:
        r = 1.0
    else:
        t = math.tan(math.radians(lag))
        r = (math.sqrt(zeta**2 + t * t) - zeta) / t if t > 0 else \
            (zeta + math.sqrt(zeta**2 + t * t)) / -t
    unit = low_pass(frequency / r, zeta)
    got = math.degrees(np.angle(unit(1j * frequency)))
    if abs(got - phase_deg) > 1e-6:
        raise AssertionError(f"low pass phase {got} != {phase_deg}")
    return unit


def fig6_c2(actuator: Actuator | None = None, zeta: float = LOW_PASS_ZETA,
            base: Vehicle | None = None) -> Rational:
    """The low pass of Fig. 6(b), (d), (f): the phase (c)'s locus asks for.

    The paper: compute the departure angle for ``(PF)_c2 = 1``, read off "the
    approximate phase angle required of ``(PF)_c2`` at the bending frequency to
    maximize the negative real coordinate of the closed loop bending poles",
    and choose a compensation that gives it. The configuration that needs it
    is (c) (case 2, 270 deg of lag at the pole); the low pass with exactly
    that phase at the bending pole sends the pole of (d) straight left. One
    filter serves all three compensated panels, as in flight ((d) -> (f)).

    Parameters
    ----------
    actuator : Actuator, optional
        Default :func:`fig6_actuator`.
    zeta : float, default 0.5
    base : Vehicle, optional
        Default the built-in example.

    Returns
    -------
    Rational
    """
    actuator = fig6_actuator(base=base) if actuator is None else actuator
    loop = Loop(BoosterModel(fig6_vehicle(2, base=base)),
                Controller(S_oc=S_OC_NOMINAL, actuator=actuator))
    p = complex(mode_poles(loop)[0])
    _, req, _ = departure(loop, p)
    if not -180.0 < req < 0.0:
        raise ValueError(f"case 2 asks for {req:.1f} deg: not a low pass's lag "
                         "(the actuator lag has swapped the verdict)")
    return low_pass_for_phase(req, abs(p), zeta)


def case_loop(case: int, c2: Rational | None = None,
              actuator: Actuator | None = None, ratio: float | None = None,
              base: Vehicle | None = None, S_oc: float = S_OC_NOMINAL) -> Loop:
    """The loop around a one-mode vehicle of a Fig. 5 case.

    Parameters
    ----------
    case : {1, 2, 3, 4}
    c2 : Rational, optional
        ``(PF)_c2``; default 1.
    actuator : Actuator, optional
        Default :func:`fig6_actuator`.
    ratio : float, optional
        Resonance ratio (:func:`fig6_vehicle`).
    base : Vehicle, optional
    S_oc : float, default -0.5
        The controller's gain.

    Returns
    -------
    Loop
    """
    actuator = fig6_actuator(base=base) if actuator is None else actuator
    return Loop(BoosterModel(fig6_vehicle(case, ratio, base)),
                Controller(name=f"case {case}", S_oc=S_oc, actuator=actuator,
                           c2=Rational() if c2 is None else c2))


def situation_loop(label: str, actuator: Actuator | None = None,
                   c2: Rational | None = None, ratio: float | None = None,
                   base: Vehicle | None = None, S_oc: float = S_OC_NOMINAL) -> Loop:
    """The loop of one Fig. 6 panel.

    Parameters
    ----------
    label : {"a", "b", "c", "d", "e", "f"}
    actuator : Actuator, optional
        Default :func:`fig6_actuator`.
    c2 : Rational, optional
        The compensated panels' ``(PF)_c2``; default :func:`fig6_c2` (with the
        same actuator). Ignored for (a), (c), (e).
    ratio : float, optional
        Resonance ratio (:func:`fig6_vehicle`).
    base : Vehicle, optional
    S_oc : float, default -0.5
        The controller's gain.

    Returns
    -------
    Loop
    """
    s = SITUATIONS[label]
    actuator = fig6_actuator(base=base) if actuator is None else actuator
    unit = None
    if s.compensated:
        unit = fig6_c2(actuator, base=base) if c2 is None else c2
    return case_loop(s.case, unit, actuator, ratio, base, S_oc)


# ----------------------------------------------------------------------
# the verdict


@dataclass(frozen=True)
class CompensationVerdict:
    """Whether the loop compensates its bending mode correctly (Fig. 6).

    Attributes
    ----------
    correct : bool
        The three conditions of :func:`compensation_verdict` hold.
    departs_left : bool
        The first-order departure from the bending pole points into the left
        half (``cos(departure) < 0``).
    moves_left : bool
        ``Re`` of the bending branch is below the open-loop pole's at every
        gain of the useful range.
    useful_range : tuple of float or None
        ``(S_u, 0)``: the gains from 0 down to the first one where a root
        other than the bending pair reaches the right half plane (rigid body,
        actuator, filter), within the locus range; ``None`` if empty.
    contains_nominal : bool
        The useful range contains the nominal gain.
    departure_deg : float
        Departure direction (:func:`booster_sym.feedback.verdicts.departure`).
    required_c2_phase_deg : float
        The ``(PF)_c2`` phase that sends the pole straight left.
    c2_phase_deg : float
        The present ``(PF)_c2``'s phase at the pole.
    bending_pole : complex
        The open-loop pole (``Im > 0``).
    max_shift : float
        Largest ``Re(branch) - Re(pole)`` over the useful range (1/s;
        negative: moved left everywhere).
    min_real : float
        Most negative real part of the branch over the useful range.
    max_real : float
        Largest real part of the branch over the useful range (``< 0``: the
        mode stays stable).
    at_nominal : complex
        The bending branch at the nominal gain.
    reason : str
        Why it is or is not correct, in words.
    gains : numpy.ndarray
        The locus gains (increasing, ending at 0).
    branches : numpy.ndarray
        The locus (:func:`booster_sym.feedback.verdicts.gain_locus`).
    bending : int
        Column of the bending branch in ``branches``.
    """

    correct: bool
    departs_left: bool
    moves_left: bool
    useful_range: tuple[float, float] | None
    contains_nominal: bool
    departure_deg: float
    required_c2_phase_deg: float
    c2_phase_deg: float
    bending_pole: complex
    max_shift: float
    min_real: float
    max_real: float
    at_nominal: complex
    reason: str
    gains: np.ndarray = field(repr=False)
    branches: np.ndarray = field(repr=False)
    bending: int = -1


def _rest_unstable(loop: Loop, S: float, guess: complex, tol: float) -> bool:
    """A root other than the bending pair near ``guess`` in the right half plane."""
    roots = loop.closed_loop_poles(S)
    i = int(np.argmin(np.abs(roots - guess)))
    d = np.abs(roots - np.conj(guess))
    d[i] = np.inf
    j = int(np.argmin(d))
    rest = np.delete(roots, [i, j])
    return bool(len(rest) and np.max(rest.real) > tol)


def compensation_verdict(loop: Loop, S_range: Sequence[float] = S_OC_RANGE,
                         nominal: float = S_OC_NOMINAL, mode: int = 1
                         ) -> CompensationVerdict:
    """Is the bending mode correctly compensated? (Fig. 6's criterion, made precise).

    The paper's words: the compensation is correct when it moves the closed
    loop bending poles left ("to maximize the negative real coordinate of the
    closed loop bending poles") without spoiling the rigid body. Here, with
    ``beta(S)`` the bending branch of the locus versus ``S_oc`` (the branch
    leaving the open-loop pole ``p_b``, ``Im p_b > 0``) over ``S_range``:

    1. the *useful range* ``U = (S_u, 0)`` -- the gains from 0 down to the
       first at which a root other than the bending pair (the rigid body,
       the actuator, the filter) reaches the right half plane -- contains the
       nominal gain (the rigid body is stabilized; ``S_u`` by bisection);
    2. the branch *departs* into the left half: ``cos(departure) < 0``, the
       first-order direction (:func:`booster_sym.feedback.verdicts.departure`);
    3. the branch *stays left of the open-loop pole*: ``Re beta(S) < Re
       p_b`` at every gain of the locus in ``U`` (where the root has moved by
       more than rounding). The closed-loop bending mode then has more damping
       than the structure's own, and the whole loop is stable over ``U``.

    Correctly compensated = 1 and 2 and 3. (The structural damping, 0.005 in
    the example, keeps an incorrectly compensated pole in the left half plane
    at small gains, so "moved left" rather than "stable" is the test; the
    paper's sketches have no damping, where the two coincide.)

    Parameters
    ----------
    loop : Loop
    S_range : (float, float), default (-4, 0)
        The locus gains; ``hi`` must be 0 (the locus starts at the open loop).
    nominal : float, default -0.5
        A gain the useful range must contain.
    mode : int, default 1
        The bending mode (1-based).

    Returns
    -------
    CompensationVerdict
    """
    lo, hi = float(S_range[0]), float(S_range[1])
    if hi != 0.0 or not lo < 0.0:
        raise ValueError(f"S_range must be (lo < 0, 0), got {tuple(S_range)}")
    pb = complex(mode_poles(loop)[mode - 1])
    _, req, dep = departure(loop, pb)
    c2p = math.degrees(np.angle(complex(loop.forward(pb))))
    gains, branches = gain_locus(loop, lo, hi)
    last = branches[-1]
    col = int(np.argmin(np.abs(last - pb)))
    d = np.abs(last - np.conj(pb))
    d[col] = np.inf
    conj = int(np.argmin(d))
    beta = branches[:, col]
    rest = np.delete(branches, [col, conj], axis=1)
    w_ref = float(loop.model.reference_frequency())
    tol = 1e-9 * w_ref
    neg = gains < 0
    # the useful range: from 0 downwards while the rest stays stable
    unstable = neg & (np.nanmax(rest.real, axis=1) > tol)
    idx = np.nonzero(unstable)[0]
    S_u: float | None = lo
    if len(idx):
        k = int(idx[-1])               # the unstable gain nearest 0
        a, b = float(gains[k]), float(gains[k + 1])   # a unstable, b stable
        if b >= 0.0:
            S_u = None
        else:
            for _ in range(40):
                mid = 0.5 * (a + b)
                guess = complex(np.interp(mid, gains, beta.real)
                                + 1j * np.interp(mid, gains, beta.imag))
                if _rest_unstable(loop, mid, guess, tol):
                    a = mid
                else:
                    b = mid
                if b - a <= 1e-10 * (hi - lo):
                    break
            S_u = b
    useful = None if S_u is None else (float(S_u), 0.0)
    inside = neg & (gains > S_u) if S_u is not None else np.zeros_like(neg)
    contains = S_u is not None and S_u < nominal < 0
    moved = np.abs(beta - pb) > 1e-9 * abs(pb)
    sel = inside & moved
    shift = beta.real - pb.real
    max_shift = float(np.max(shift[sel])) if sel.any() else math.nan
    min_real = float(np.min(beta.real[sel])) if sel.any() else math.nan
    max_real = float(np.max(beta.real[sel])) if sel.any() else math.nan
    departs_left = math.cos(math.radians(dep)) < 0
    moves_left = bool(sel.any() and max_shift < 0)
    correct = bool(contains and departs_left and moves_left)
    at_nom = complex(np.interp(nominal, gains, beta.real)
                     + 1j * np.interp(nominal, gains, beta.imag))
    if correct:
        reason = (f"departs at {dep:.1f} deg and stays left of the open-loop pole "
                  f"over S_oc in ({S_u:.3g}, 0): damping added, "
                  f"Re down to {min_real:.3g} 1/s")
    else:
        parts = []
        if not contains:
            parts.append("no useful range: a root other than the bending pair "
                         "(rigid body, actuator, filter) is unstable next to "
                         "S_oc = 0" if S_u is None else
                         f"the useful range ({S_u:.3g}, 0) misses the nominal gain")
        if not departs_left:
            parts.append(f"departs at {dep:.1f} deg, into the right half "
                         f"(needs c2 phase {req:.1f} deg, has {c2p:.1f})")
        if sel.any() and not moves_left:
            parts.append(f"moves right of the open-loop pole by up to "
                         f"{max_shift:.3g} 1/s" + (
                             f", into the right half plane (Re up to "
                             f"{max_real:.3g} 1/s)" if max_real > 0 else
                             ", kept stable only by the structural damping"))
        reason = "; ".join(parts) or "not resolved"
    return CompensationVerdict(
        correct=correct, departs_left=departs_left, moves_left=moves_left,
        useful_range=useful, contains_nominal=contains, departure_deg=dep,
        required_c2_phase_deg=req, c2_phase_deg=c2p, bending_pole=pb,
        max_shift=max_shift, min_real=min_real, max_real=max_real,
        at_nominal=at_nom, reason=reason, gains=gains, branches=branches,
        bending=col)


def reproduce_fig6(actuator: Actuator | None = None, c2: Rational | None = None,
                   base: Vehicle | None = None,
                   S_range: Sequence[float] = S_OC_RANGE,
                   labels: Sequence[str] = tuple(SITUATIONS)
                   ) -> dict[str, tuple[Loop, CompensationVerdict]]:
    """The six panels' loops and verdicts.

    Parameters
    ----------
    actuator : Actuator, optional
        Default :func:`fig6_actuator`.
    c2 : Rational, optional
        Default :func:`fig6_c2` with that actuator.
    base : Vehicle, optional
        Default the built-in example.
    S_range : (float, float), default (-4, 0)
    labels : sequence of str, default all six

    Returns
    -------
    dict
        label -> ``(Loop, CompensationVerdict)``.
    """
    actuator = fig6_actuator(base=base) if actuator is None else actuator
    if c2 is None and any(SITUATIONS[k].compensated for k in labels):
        c2 = fig6_c2(actuator, base=base)
    out = {}
    for k in labels:
        loop = situation_loop(k, actuator, c2, base=base)
        out[k] = (loop, compensation_verdict(loop, S_range))
    return out


# ----------------------------------------------------------------------
# where an actuator lag swaps the verdict


def departure_flip(make_loop: Callable[[float], Loop], lo: float, hi: float,
                   geometric: bool = True, mode: int = 1) -> float | None:
    """Where the bending pole's departure turns over as one parameter changes.

    The departure's horizontal component ``cos(departure)``
    (:func:`booster_sym.feedback.verdicts.departure`) changes sign: the first-order
    verdict of the mode (left or right) swaps. Found by bisection.

    Parameters
    ----------
    make_loop : callable
        Parameter -> :class:`~booster_sym.feedback.loop.Loop`.
    lo, hi : float
        The bracket.
    geometric : bool, default True
        Bisect in ``log`` (positive bracket) or linearly.
    mode : int, default 1

    Returns
    -------
    float or None
        The parameter, or ``None`` if ``cos(departure)`` has one sign at the
        bracket's ends.
    """
    def g(x: float) -> float:
        loop = make_loop(x)
        _, _, dep = departure(loop, complex(mode_poles(loop)[mode - 1]))
        return math.cos(math.radians(dep))

    a, b = float(lo), float(hi)
    ga, gb = g(a), g(b)
    if ga * gb > 0:
        return None
    for _ in range(80):
        m = math.sqrt(a * b) if geometric else 0.5 * (a + b)
        gm = g(m)
        if gm * ga > 0:
            a, ga = m, gm
        else:
            b = m
        if abs(b - a) <= 1e-10 * max(abs(a), abs(b), 1e-300):
            break
    return math.sqrt(a * b) if geometric else 0.5 * (a + b)


def rigid_stability_limit(make_loop: Callable[[float], Loop], lo: float,
                          hi: float, S_oc: float = S_OC_NOMINAL,
                          mode: int = 1) -> float | None:
    """Where a root other than the bending pair crosses the axis at a fixed gain.

    Parameters
    ----------
    make_loop : callable
        Parameter -> :class:`~booster_sym.feedback.loop.Loop` (e.g. the actuator's
        time constant).
    lo, hi : float
        The bracket (positive; bisection in ``log``).
    S_oc : float, default -0.5
        The gain.
    mode : int, default 1
        The bending mode whose pair is left out.

    Returns
    -------
    float or None
        The parameter at which the rest of the loop (rigid body, actuator,
        filter) turns unstable, or ``None`` if it does not on the bracket.
    """
    def unstable(x: float) -> bool:
        loop = make_loop(x)
        pb = complex(mode_poles(loop)[mode - 1])
        roots = loop.closed_loop_poles(S_oc)
        guess = roots[np.argmin(np.abs(roots - pb))]
        tol = 1e-9 * float(loop.model.reference_frequency())
        return _rest_unstable(loop, S_oc, complex(guess), tol)

    a, b = float(lo), float(hi)
    ua = unstable(a)
    if ua == unstable(b):
        return None
    for _ in range(80):
        m = math.sqrt(a * b)
        if unstable(m) == ua:
            a = m
        else:
            b = m
        if b / a - 1 <= 1e-10:
            break
    return math.sqrt(a * b)


def departure_swap(case: int, model: str, lo: float, hi: float,
                   zeta: float = 0.5, c2: Rational | None = None,
                   ratio: float | None = None, base: Vehicle | None = None
                   ) -> float | None:
    """The actuator parameter at which a case's departure turns over.

    Parameters
    ----------
    case : {1, 2, 3, 4}
        The vehicle (:func:`fig6_vehicle`).
    model : {"lag", "second_order"}
        The parameter is ``tau`` (s) of ``1/(1 + tau p)``, or ``omega`` (rad/s)
        of ``1/(1 + 2 zeta p/omega + p^2/omega^2)``.
    lo, hi : float
        The bracket (positive).
    zeta : float, default 0.5
        Damping of the second-order actuator.
    c2 : Rational, optional
        Default 1.
    ratio : float, optional
    base : Vehicle, optional

    Returns
    -------
    float or None
        :func:`departure_flip` of the actuator parameter.
    """
    if model not in ("lag", "second_order"):
        raise ValueError(f"model must be 'lag' or 'second_order', got {model!r}")
    vehicle = BoosterModel(fig6_vehicle(case, ratio, base))
    unit = Rational() if c2 is None else c2

    def make(x: float) -> Loop:
        act = Actuator("lag", tau=x) if model == "lag" else \
            Actuator("second_order", omega=x, zeta=zeta)
        return Loop(vehicle, Controller(S_oc=S_OC_NOMINAL, actuator=act, c2=unit))

    return departure_flip(make, lo, hi)


def verdict_grid(actuators: Mapping[str, Actuator], c2: Rational,
                 base: Vehicle | None = None,
                 S_range: Sequence[float] = S_OC_RANGE
                 ) -> dict[str, dict[str, CompensationVerdict]]:
    """The six verdicts with other actuators (the same ``(PF)_c2``).

    Parameters
    ----------
    actuators : mapping of str to Actuator
        Label -> actuator.
    c2 : Rational
        The compensated panels' low pass (kept fixed, as a designed filter
        is when the actuator is not what was assumed).
    base : Vehicle, optional
    S_range : (float, float), default (-4, 0)

    Returns
    -------
    dict
        actuator label -> panel -> verdict.
    """
    return {name: {k: v for k, (_, v) in reproduce_fig6(act, c2, base,
                                                         S_range).items()}
            for name, act in actuators.items()}


# ----------------------------------------------------------------------
# the figure


