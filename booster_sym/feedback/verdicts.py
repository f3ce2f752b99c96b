"""Verdicts of a closed loop: rigid-body margins and each bending mode's stabilization.

The loop is a :class:`booster_sym.feedback.loop.Loop`; its open-loop function
``L(p) = (PF)_bcs`` is evaluated along ``p = j omega`` by linear solves. The
frequency axis is divided into bands: the *rigid-body band* below the first
mode's, and one band per bending mode, from the geometric mean of its
frequency and the next lower mode's (half its frequency for the lowest) to the
geometric mean with the next higher one (twice its frequency for the
highest). The mode frequency is that of the booster's open-loop pole of the
mode (``|p_i|``).

Definitions (after NASA SP-8036, *Effects of Structural Flexibility on Launch
Vehicle Control Systems*, 1970, which distinguishes gain- and phase-stabilized
modes; the thresholds are parameters, with the commonly used 6 dB and 30 deg
as defaults):

* A mode is **gain-stabilized** when ``|L(j omega)| < 1`` over its whole
  band: it cannot encircle ``-1`` whatever its phase. Its margin is the
  *attenuation* ``-20 log10 max |L|`` (dB) over the band (the maximum of
  the grid and the band edges, refined by golden-section search:
  :func:`booster_sym.feedback.bands.peak_in_band`).
* Otherwise it is **phase-stabilized**: the loop gain exceeds 1 near the
  resonance and stability rests on the phase there. Its margin is the
  *phase margin*: at each crossing of ``|L| = 1`` in the band, the angle
  between ``L`` and ``-1``, ``180 + arg L`` wrapped to ``(-180, 180]``; the
  smallest magnitude is reported, **negative where the mode's closed-loop
  pole is unstable** (the loop then needs that much phase the other way: an
  angle to -1 alone does not say on which side of it the plot passes).
* For every band the *gain margin* is the gain factor ``k`` nearest 1 (in
  dB, ``20 log10 k``; negative where the gain must be *lowered*) at which the
  plot meets ``-1``: ``k = -1/L(j omega_pc)`` at each crossing of the
  negative real axis in the band. Scaling ``S_oc`` by ``k`` puts a
  closed-loop root on ``j omega_pc`` (checked by the tests).
* The rigid-body gain and phase margins are the same quantities in the
  rigid-body band, with the (highest) unit crossing there as the crossover.
* ``required_c2_phase_deg``: the phase ``(PF)_c2`` must have at the mode's
  pole so that the closed-loop bending pole leaves it straight to the left
  as the gain rises from 0 (the root-locus departure rule: near the pole
  ``L ~ r/(p - p_i)``, so the root moves by ``-r`` times the gain). Any phase
  within 90 deg of it moves the pole left, to first order. The departure
  angle with the present ``c2`` is ``arg(-r)``.

Stability is always the closed-loop roots', checked against the Nyquist count
(:func:`booster_sym.feedback.closedloop.nyquist_count`); per-mode verdicts describe a
stable loop's margins and are reported for an unstable one too (they say
which mode lacks phase or gain).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from booster_sym._base.assign import follow_roots, pair_up
from booster_sym._base.jsondoc import finite_or_none as _f
from booster_sym.feedback.bands import band_edges, peak_in_band
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.nyquist import _bisect, nyquist_count

__all__ = ["ModeVerdict", "RigidMargins", "analyze_loop", "arrival", "departure",
           "frequency_grid", "mode_poles", "gain_locus"]

GAIN_MARGIN_DB = 6.0
"""Default gain-margin / attenuation requirement (dB)."""

PHASE_MARGIN_DEG = 30.0
"""Default phase-margin requirement (deg)."""


@dataclass(frozen=True)
class ModeVerdict:
    """One bending mode's stabilization in the loop.

    Attributes
    ----------
    mode : int
        1-based.
    stabilization : {"gain", "phase"}
    frequency : float
        ``|p_i|`` of the open-loop mode pole (rad/s).
    band : tuple of float
        The mode's frequency band (rad/s).
    peak_gain_db : float
        ``20 log10 max |L|`` over the band.
    attenuation_db : float or None
        ``-peak_gain_db`` for a gain-stabilized mode.
    phase_margin_deg : float or None
        Smallest ``|180 + arg L|`` at the unit crossings in the band.
    gain_margin_db : float or None
        Signed ``20 log10 k`` of the nearest ``-1`` crossing in the band.
    phase_crossover : float or None
        Frequency of that crossing (rad/s).
    unit_crossings : tuple of float
        Frequencies of ``|L| = 1`` in the band (rad/s).
    required_c2_phase_deg : float
        Phase of ``(PF)_c2`` that sends the pole straight left.
    c2_phase_deg : float
        Phase of the present ``(PF)_c2`` (with the delay) at the pole.
    departure_deg : float
        Direction in which the closed-loop pole leaves the open-loop pole as
        ``|S_oc|`` rises from 0 (deg from the positive real axis).
    closed_loop_pole : complex
        The closed-loop root nearest the mode pole.
    closed_loop_stable : bool
        That root has ``Re < 0``.
    meets : bool
        Attenuation (gain-stabilized) or phase margin (phase-stabilized)
        meets its requirement, and the loop is stable.
    """

    mode: int
    stabilization: str
    frequency: float
    band: tuple[float, float]
    peak_gain_db: float
    attenuation_db: float | None
    phase_margin_deg: float | None
    gain_margin_db: float | None
    phase_crossover: float | None
    unit_crossings: tuple[float, ...]
    required_c2_phase_deg: float
    c2_phase_deg: float
    departure_deg: float
    closed_loop_pole: complex
    closed_loop_stable: bool
    meets: bool

    def to_json(self) -> dict:
        """Strict-JSON dict (``None`` for what does not exist).

        Returns
        -------
        dict
        """
        return {
            "mode": self.mode, "stabilization": self.stabilization,
            "frequency": _f(self.frequency), "band": [_f(x) for x in self.band],
            "peak_gain_db": _f(self.peak_gain_db),
            "attenuation_db": _f(self.attenuation_db),
            "gain_margin_db": _f(self.gain_margin_db),
            "phase_margin_deg": _f(self.phase_margin_deg),
            "phase_crossover": _f(self.phase_crossover),
            "unit_crossings": [_f(x) for x in self.unit_crossings],
            "required_c2_phase_deg": _f(self.required_c2_phase_deg),
            "c2_phase_deg": _f(self.c2_phase_deg),
            "departure_deg": _f(self.departure_deg),
            "closed_loop_pole": [_f(self.closed_loop_pole.real),
                                 _f(self.closed_loop_pole.imag)],
            "closed_loop_stable": bool(self.closed_loop_stable),
            "meets": bool(self.meets),
        }


@dataclass(frozen=True)
class RigidMargins:
    """The rigid-body margins of the loop.

    Attributes
    ----------
    gain_margin_db : float or None
        ``20 log10 k`` of the nearest ``-1`` crossing above the present gain
        in the rigid-body band (``None``: none).
    gain_margin_lower_db : float or None
        The same below the present gain (negative dB), e.g. the aerodynamic
        instability of a full model.
    phase_margin_deg : float or None
        ``180 + arg L`` at the crossover, wrapped to ``(-180, 180]``.
    crossover : float or None
        The highest unit crossing in the rigid-body band (rad/s).
    phase_crossover : float or None
        Frequency of the upper gain-margin crossing (rad/s).
    band : tuple of float
    """

    gain_margin_db: float | None
    gain_margin_lower_db: float | None
    phase_margin_deg: float | None
    crossover: float | None
    phase_crossover: float | None
    band: tuple[float, float]

    def to_json(self) -> dict:
        """Strict-JSON dict.

        Returns
        -------
        dict
        """
        return {"gain_margin_db": _f(self.gain_margin_db),
                "gain_margin_lower_db": _f(self.gain_margin_lower_db),
                "phase_margin_deg": _f(self.phase_margin_deg),
                "crossover": _f(self.crossover),
                "phase_crossover": _f(self.phase_crossover),
                "band": [_f(x) for x in self.band]}


def _wrap(deg: float) -> float:
    """Wrap to ``(-180, 180]``."""
    out = math.remainder(deg, 360.0)
    return 180.0 if out == -180.0 else out


# ----------------------------------------------------------------------
# the mode poles and the frequency grid


def mode_poles(loop: Loop) -> np.ndarray:
    """The open-loop pole of each bending mode (``Im >= 0``), in mode order.

    Simplified levels: each mode's pair of Fig. 2. Full level: the roots of
    the A-1 determinant nearest those (an assignment, so each root serves one
    mode).

    Parameters
    ----------
    loop : Loop

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(n,)``.
    """
    n = loop.model.n_modes
    if n == 0:
        return np.zeros(0, dtype=complex)
    simple = loop.model.with_level("simplified") if loop.model.level == "full" \
        else loop.model
    p = np.asarray(simple.poles(), dtype=complex)[2:].reshape(n, 2)
    nominal = np.where(p[:, 0].imag >= p[:, 1].imag, p[:, 0], p[:, 1])
    if loop.booster.level != "full":
        return nominal
    cand = np.asarray(loop.booster.poles(), dtype=complex)
    cand = cand[cand.imag >= 0]
    cost = np.abs(nominal[:, None] - cand[None, :]) / np.maximum(
        np.abs(nominal[:, None]), 1e-300)
    _, cols = pair_up(cost)
    return cand[cols]


def frequency_grid(loop: Loop, points: int = 1500) -> np.ndarray:
    """A grid of ``omega`` (rad/s) dense near every open-loop pole and zero.

    Geometric from ``1e-3`` to ``1e3`` times the span of the singularities,
    plus, around each singularity ``-sigma + j omega_d`` near the axis,
    ``omega_d + sigma t`` for ``|t|`` from 0.01 to 1000 (the resonance is
    resolved whatever its damping).

    Parameters
    ----------
    loop : Loop
    points : int, default 1500

    Returns
    -------
    numpy.ndarray
        Sorted, unique, positive.
    """
    sing = np.concatenate([loop.open_loop_poles(), loop.open_loop_zeros()])
    sing = sing[np.isfinite(sing)]
    w_ref = float(loop.model.reference_frequency())
    mags = np.abs(sing[np.abs(sing) > 0])
    lo = 1e-3 * min([w_ref, *mags]) if len(mags) else 1e-3 * w_ref
    hi = 1e3 * max([w_ref, *mags]) if len(mags) else 1e3 * w_ref
    parts = [np.geomspace(lo, hi, points)]
    t = np.geomspace(1e-2, 1e3, 40)
    for s in sing:
        if s.imag <= 0 or abs(s.real) > s.imag:
            continue
        sig = max(abs(s.real), 1e-9 * abs(s))
        parts.append(s.imag + sig * np.concatenate([[0.0], t, -t]))
    w = np.unique(np.concatenate(parts))
    return w[w > 0]


# ----------------------------------------------------------------------
# crossings


def _crossings(loop: Loop, w: np.ndarray, h: np.ndarray
               ) -> tuple[list[tuple[float, complex]], list[tuple[float, complex]]]:
    """Negative-real-axis and unit-circle crossings of ``L(j omega)`` on a grid."""
    L = loop.open_loop
    real: list[tuple[float, complex]] = []
    unit: list[tuple[float, complex]] = []
    im = h.imag
    i = np.nonzero(np.sign(im[:-1]) * np.sign(im[1:]) < 0)[0]
    if len(i):
        wc = _bisect(lambda x: np.asarray(L(1j * x)).imag, w[i], w[i + 1])
        for x, v in zip(wc, np.atleast_1d(L(1j * wc)), strict=True):
            if v.real < 0 and abs(v.imag) <= 1e-6 * abs(v):
                real.append((float(x), complex(v)))
    mag = np.abs(h) - 1
    i = np.nonzero(np.sign(mag[:-1]) * np.sign(mag[1:]) < 0)[0]
    if len(i):
        wc = _bisect(lambda x: np.abs(L(1j * x)) - 1, w[i], w[i + 1])
        unit += [(float(x), complex(v)) for x, v in
                 zip(wc, np.atleast_1d(L(1j * wc)), strict=True)]
    return real, unit


def _gain_db(v: complex) -> float:
    """``20 log10 k`` with ``k = 1/|v|`` (v on the negative real axis)."""
    return -20.0 * math.log10(abs(v))


def _phase_margin(v: complex) -> float:
    return _wrap(180.0 + math.degrees(math.atan2(v.imag, v.real)))


# ----------------------------------------------------------------------
# departure from a pole


def _residue(f, p0: complex, radius: float, points: int = 32) -> complex:
    """The mean of ``e f(p0 + e)`` on a small circle: the residue at a simple pole."""
    e = radius * np.exp(2j * np.pi * (np.arange(points) + 0.5) / points)
    return complex(np.mean(e * np.asarray(f(p0 + e))))


def _isolating_radius(loop: Loop, point: complex) -> float:
    """The radius of a circle about a singularity that holds no other one.

    A fifth of the distance to the nearest other open-loop pole or zero (for
    :func:`_residue`).
    """
    others = np.concatenate([loop.open_loop_poles(), loop.open_loop_zeros()])
    d = np.abs(others - point)
    d = d[d > 1e-9 * max(abs(point), 1.0)]
    return 0.2 * float(np.min(d)) if len(d) else 1e-3 * max(abs(point), 1.0)


def departure(loop: Loop, pole: complex) -> tuple[complex, float, float]:
    """The residue of ``(PF)_bcs / (PF)_c2`` at a simple open-loop pole.

    Parameters
    ----------
    loop : Loop
    pole : complex
        An open-loop pole of the booster (a bending mode's).

    Returns
    -------
    residue : complex
        ``r`` of ``S_oc delay (PF)_n (RF)_b`` (without ``(PF)_c2``).
    required_c2_phase_deg : float
        ``-arg r``: the c2 phase that sends the root straight left.
    departure_deg : float
        ``arg(-r c2(pole))``: the direction the root leaves with the present
        c2 as the gain rises from 0.
    """
    radius = _isolating_radius(loop, pole)
    c2 = loop.controller.c2

    def f(p):
        return loop.open_loop(p) / c2(p)

    r = _residue(f, pole, radius)
    req = _wrap(-math.degrees(math.atan2(r.imag, r.real)))
    dep = -r * complex(c2(pole))
    return r, req, math.degrees(math.atan2(dep.imag, dep.real))


def arrival(loop: Loop, zero: complex) -> float:
    """The angle at which the locus versus ``|S_oc|`` arrives at a simple zero.

    Near the zero ``L ~ c (p - z)``, so ``1 + k L = 0`` puts a root at
    ``z - 1/(k c)``: as the gain factor ``k`` grows from 1 the root comes
    into ``z`` along the direction ``arg(-1/c)`` (deg from the positive real
    axis), the classical angle of arrival.

    Parameters
    ----------
    loop : Loop
    zero : complex
        A finite open-loop zero (of B-1 or of the forward path).

    Returns
    -------
    float
        Degrees in ``(-180, 180]``.
    """
    radius = _isolating_radius(loop, zero)

    def f(p):
        return loop.open_loop(p) / (p - zero) ** 2

    c = _residue(f, zero, radius)  # the residue of L/(p - z)^2 is L'(z)
    a = -1.0 / c
    return _wrap(math.degrees(math.atan2(a.imag, a.real)))


# ----------------------------------------------------------------------
# the analysis


def _bands(freqs: Sequence[float]) -> list[tuple[float, float]]:
    """Each mode's band (:func:`booster_sym.feedback.bands.band_edges`, one row)."""
    lo, hi = band_edges(np.asarray(freqs, dtype=float).reshape(1, -1))
    return [(float(a), float(b)) for a, b in zip(lo[0], hi[0], strict=True)]


def _peak(loop: Loop, w: np.ndarray, h: np.ndarray, lo: float, hi: float) -> float:
    """``max |L(j omega)|`` over ``[lo, hi]``: the grid's, the edges', refined.

    :func:`booster_sym.feedback.bands.peak_in_band` with one row.
    """
    def f(rows, x):
        return np.abs(np.asarray(loop.open_loop(1j * x)))

    with np.errstate(all="ignore"):
        peak, _ = peak_in_band(f, np.zeros(1, dtype=int), w[None, :],
                               np.abs(h)[None, :], np.array([lo]), np.array([hi]))
    return max(float(peak[0]), 0.0)


def analyze_loop(loop: Loop, gain_margin_db: float = GAIN_MARGIN_DB,
                 phase_margin_deg: float = PHASE_MARGIN_DEG) -> dict:
    """Closed-loop roots, stability, rigid-body margins and per-mode verdicts.

    Parameters
    ----------
    loop : Loop
    gain_margin_db : float, default 6.0
        Required attenuation of a gain-stabilized mode and rigid-body gain
        margin (dB).
    phase_margin_deg : float, default 30.0
        Required phase margin of a phase-stabilized mode and of the rigid
        body (deg).

    Returns
    -------
    dict
        ``closed_loop_poles`` (complex array), ``stable``,
        ``rhp_open_loop_poles`` (``P``), ``nyquist`` (the
        :class:`~booster_sym.feedback.closedloop.NyquistCount`), ``rigid``
        (:class:`RigidMargins`), ``modes`` (list of :class:`ModeVerdict`),
        ``high_frequency`` (``gain_margin_db``, ``phase_crossover``, ``band``:
        the nearest ``-1`` crossing above the highest mode band, e.g. the
        actuator's and the delay's), ``arrivals`` (per open-loop zero with
        ``Im > 0``: ``zero``, ``arrival_deg``, :func:`arrival`), ``grid`` and
        ``response`` (the frequency
        response used), ``notes``.
    """
    roots = loop.closed_loop_poles()
    w_ref = float(loop.model.reference_frequency())
    tol = 1e-9 * np.maximum(w_ref, np.abs(roots))
    stable = bool(np.all(roots.real < -tol))
    notes: list[str] = []
    if np.any(np.abs(roots.real) <= tol):
        notes.append("a closed-loop root on the imaginary axis to rounding: marginal")
    act = loop.actuator.poles()
    ny = nyquist_count(loop.loop_function(), loop.open_loop_poles(),
                       loop.open_loop_zeros(), w_ref,
                       float(np.max(np.abs(act))) if len(act) else 1.0)
    Z = int(np.sum(roots.real > tol))
    if not ny.converged or ny.closed_loop_rhp_roots != Z:
        notes.append(f"Nyquist count N = {ny.encirclements}, P = "
                     f"{ny.open_loop_rhp_poles} gives Z = {ny.closed_loop_rhp_roots}; "
                     f"the roots give Z = {Z}"
                     + ("" if ny.converged else " (the count did not converge)")
                     + ": the verdict is the roots'")
    if ny.open_loop_rhp_poles:
        notes.append(f"the open loop has {ny.open_loop_rhp_poles} right half-plane "
                     "pole(s): the margins are distances to -1, the verdict is the "
                     "closed-loop roots' (checked by the Nyquist count)")
    if loop.model.level != "full" and any(
            float(loop.model.constant(k)) for k in ("CNa_qS", "CD_qS")):
        notes.append(f"level {loop.model.level!r}: the vehicle's aerodynamics are "
                     "not in this verdict (see level 'full')")

    w = frequency_grid(loop)
    h = np.asarray(loop.open_loop(1j * w))
    real, unit = _crossings(loop, w, h)
    poles_m = mode_poles(loop)
    freqs = [float(abs(p)) for p in poles_m]
    bands = _bands(freqs)
    top_rigid = min((b[0] for b in bands), default=math.inf)

    # rigid body
    r_real = [(x, v) for x, v in real if x < top_rigid]
    ups = [(x, _gain_db(v)) for x, v in r_real if _gain_db(v) > 0]
    downs = [(x, _gain_db(v)) for x, v in r_real if _gain_db(v) < 0]
    up = min(ups, key=lambda t: t[1], default=(None, None))
    down = max(downs, key=lambda t: t[1], default=(None, None))
    r_unit = [(x, v) for x, v in unit if x < top_rigid]
    cross = max(r_unit, key=lambda t: t[0], default=(None, None))
    rigid = RigidMargins(
        gain_margin_db=up[1], gain_margin_lower_db=down[1],
        phase_margin_deg=None if cross[1] is None else _phase_margin(cross[1]),
        crossover=cross[0], phase_crossover=up[0],
        band=(0.0, float(top_rigid) if math.isfinite(top_rigid) else math.inf))
    if cross[0] is None:
        notes.append("no gain crossover in the rigid-body band")

    modes = []
    for i, (p, (lo, hi)) in enumerate(zip(poles_m, bands, strict=True), start=1):
        peak = _peak(loop, w, h, lo, hi)
        peak_db = 20 * math.log10(peak) if peak > 0 else -math.inf
        m_unit = [(x, v) for x, v in unit if lo <= x <= hi]
        m_real = [(x, v) for x, v in real if lo <= x <= hi]
        gm = min(m_real, key=lambda t: abs(_gain_db(t[1])), default=None)
        pms = [_phase_margin(v) for _, v in m_unit]
        kind = "gain" if peak < 1 else "phase"
        pm = min((abs(x) for x in pms), default=None)
        r, req, dep = departure(loop, complex(p))
        c2v = complex(loop.forward(p))
        near = roots[np.argmin(np.abs(roots - p))] if len(roots) else complex("nan")
        mode_stable = bool(near.real < 0)
        if pm is not None and not mode_stable:
            pm = -pm
        meets = stable and ((kind == "gain" and -peak_db >= gain_margin_db)
                            or (kind == "phase" and pm is not None
                                and pm >= phase_margin_deg))
        modes.append(ModeVerdict(
            mode=i, stabilization=kind, frequency=float(abs(p)), band=(lo, hi),
            peak_gain_db=peak_db,
            attenuation_db=-peak_db if kind == "gain" else None,
            phase_margin_deg=pm if kind == "phase" else None,
            gain_margin_db=None if gm is None else _gain_db(gm[1]),
            phase_crossover=None if gm is None else gm[0],
            unit_crossings=tuple(x for x, _ in m_unit),
            required_c2_phase_deg=req,
            c2_phase_deg=math.degrees(math.atan2(c2v.imag, c2v.real)),
            departure_deg=dep, closed_loop_pole=complex(near),
            closed_loop_stable=mode_stable, meets=bool(meets)))
    upper = [z for z in loop.open_loop_zeros() if z.imag > 0 and np.isfinite(z)]
    arrivals = [{"zero": complex(z), "arrival_deg": arrival(loop, complex(z))}
                for z in upper]
    top = max((b[1] for b in bands), default=top_rigid)
    hf = [(x, _gain_db(v)) for x, v in real if x > top]
    near_hf = min(hf, key=lambda t: abs(t[1]), default=(None, None))
    high = {"gain_margin_db": near_hf[1], "phase_crossover": near_hf[0],
            "band": [float(top) if math.isfinite(top) else None, None]}
    return {"closed_loop_poles": roots, "stable": stable,
            "rhp_open_loop_poles": ny.open_loop_rhp_poles, "nyquist": ny,
            "rigid": rigid, "modes": modes, "high_frequency": high,
            "arrivals": arrivals, "grid": w,
            "response": h, "notes": notes}


# ----------------------------------------------------------------------
# the locus versus the loop gain


def gain_locus(loop: Loop, lo: float, hi: float, points: int = 60,
               max_points: int = 2000) -> tuple[np.ndarray, np.ndarray]:
    """Closed-loop roots as ``S_oc`` runs from ``lo`` to ``hi``, branch by branch.

    The roots at each gain are the closed-loop pencil's; consecutive sets are
    matched by a minimum-cost assignment, and an interval is halved while a
    root moves by more than a third of its distance to the nearest other root
    (so branches keep their identity through near-collisions).

    Parameters
    ----------
    loop : Loop
    lo, hi : float
        The gain range (``lo < hi``).
    points : int, default 60
        Initial number of gains (uniform).
    max_points : int, default 2000
        Refinement stops there.

    Returns
    -------
    gains : numpy.ndarray
        Shape ``(K,)``, increasing.
    branches : numpy.ndarray
        Complex, shape ``(K, N)``: column ``j`` is one branch.
    """
    if not lo < hi:
        raise ValueError(f"need lo < hi, got {lo}, {hi}")
    gains = list(np.linspace(lo, hi, points))
    roots = {g: loop.closed_loop_poles(g) for g in gains}
    width = max(len(r) for r in roots.values())

    k = 0
    while k < len(gains) - 1 and len(gains) < max_points:
        a, b = gains[k], gains[k + 1]
        ra, rb = roots[a], roots[b]
        if len(ra) != len(rb):
            k += 1
            continue
        rb = follow_roots(ra, rb)
        sep = np.abs(ra[:, None] - ra[None, :]) + np.diag(np.full(len(ra), np.inf))
        gap = np.min(sep, axis=1) if len(ra) > 1 else np.full(len(ra), np.inf)
        scale = np.maximum(np.abs(ra), 1e-6 * loop.model.reference_frequency())
        moved = np.abs(rb - ra)
        if np.any(moved > np.minimum(gap / 3, scale)) and b - a > 1e-9 * (hi - lo):
            mid = 0.5 * (a + b)
            roots[mid] = loop.closed_loop_poles(mid)
            gains.insert(k + 1, mid)
            continue
        k += 1
    out = np.full((len(gains), width), np.nan + 1j * np.nan)
    prev = None
    for j, g in enumerate(gains):
        r = roots[g]
        if prev is not None and len(r) == len(prev):
            r = follow_roots(prev, r)
        out[j, :len(r)] = r
        prev = r
    return np.asarray(gains), out
