"""A design helper for the forward-path compensation ``(PF)_c2``.

The paper's design procedure (section *Relation of control system analysis to
control system design*): compute, for ``(PF)_c2 = 1``, what each bending mode
needs -- for a mode to be phase-stabilized, the phase ``(PF)_c2`` must have at
its frequency; for one to be gain-stabilized ("amplitude stabilized"), "the
maximum allowable gain of ``(PF)_c2``" there -- then choose a compensation
that supplies it "without causing the rigid body response to change by any
substantial amount". :func:`design_c2` does this numerically:

1. **Requirements** (:class:`Requirement`), from
   :func:`booster_sym.feedback.verdicts.analyze_loop` of the loop with ``(PF)_c2 = 1``:
   a phase-stabilized mode asks for its ``required_c2_phase_deg`` (the phase
   that sends the closed-loop pole straight left) and a phase margin; a
   gain-stabilized one for the attenuation that brings its peak loop gain to
   the required gain margin (``max(0, gain_margin_db + peak_gain_db)``, dB).
   A mode may meet its requirement either way in the compensated loop (a
   phase-stabilized mode notched below 1 is gain-stabilized).
2. **Families**: products of a second-order low pass ``1/(1 + 2 zeta p/w +
   p^2/w^2)``, a lead/lag ``(1 + p/w_z)/(1 + p/w_p)`` and a notch ``(1 + 2
   zeta_z p/w + p^2/w^2)/(1 + 2 zeta_p p/w + p^2/w^2)`` (:data:`FAMILIES`),
   every factor of unit gain at ``p = 0`` (the rigid-body loop gain is kept).
3. **Search**: for each family, a random sample of its parameters (log
   frequencies, dampings, notch depth) plus seeds from the design equations
   (the low pass whose phase is the required one, the notch deep enough for
   the attenuation), ranked by a surrogate -- the loop's frequency response
   without ``(PF)_c2`` times the candidate, on :func:`booster_sym.feedback.verdicts.
   frequency_grid` refined around the candidate's own singularities, with the
   verdicts' margin definitions -- then Nelder-Mead
   (:func:`scipy.optimize.minimize`) from the best few, with the closed-loop
   roots in the objective wherever the margins are met. The objective is the
   worst mode's margin relative to its requirement (capped at twice the
   requirement), penalized when the rigid-body phase margin changes by more
   than the limit or the loop is unstable.
4. **Verification**: the candidates, best first, are recomputed from scratch
   -- :func:`~booster_sym.feedback.verdicts.analyze_loop` on a new
   :class:`~booster_sym.feedback.loop.Loop` with the proposed ``(PF)_c2`` (closed-loop
   roots, each mode's margin, the rigid-body margin) -- and the first that
   meets every requirement is proposed. Nothing of the surrogate or the
   design equations is trusted: ``met`` and ``reasons`` are the recomputed
   verdicts'. When none meets them, the best is returned with ``met = False``
   and the reasons.

The rigid-body phase-margin change is measured against the loop with
``(PF)_c2 = 1`` (the rigid-body design the compensation must not disturb).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import (
    GAIN_MARGIN_DB,
    PHASE_MARGIN_DEG,
    analyze_loop,
    mode_poles,
)
from booster_sym.inputs.controller import UNITY, Rational

__all__ = ["FAMILIES", "RIGID_PM_CHANGE_DEG", "HF_GAIN_DB", "Requirement", "Candidate",
           "C2Design", "requirements", "family_rational", "design_c2",
           "with_c2", "check_design"]

RIGID_PM_CHANGE_DEG = 5.0
"""Default limit on the change of the rigid-body phase margin (deg)."""

HF_GAIN_DB = 6.0
"""Default limit on the gain of ``(PF)_c2`` above the highest mode's band (dB):
a compensation must not amplify the unmodelled higher modes."""

FAMILIES: tuple[str, ...] = ("none", "lead_lag", "low_pass", "notch",
                             "lead_lag*notch", "low_pass*notch", "notch*notch",
                             "lead_lag*notch*notch", "low_pass*notch*notch")
"""The compensation families searched, by order (``*``: a product)."""

_CAP = 1.0
"""Margins count up to (1 + _CAP) times their requirement."""

_COMPLEXITY = 0.02
"""Ranking penalty per order of the compensation (prefers simpler filters)."""


# ----------------------------------------------------------------------
# requirements


@dataclass(frozen=True)
class Requirement:
    """What one bending mode asks of ``(PF)_c2`` (from the loop with ``c2 = 1``).

    Attributes
    ----------
    mode : int
        1-based.
    stabilization : {"phase", "gain"}
        The mode's kind with ``(PF)_c2 = 1``.
    frequency : float
        The mode pole's ``|p_i|`` (rad/s).
    band : tuple of float
        The mode's frequency band (rad/s).
    required_c2_phase_deg : float
        The ``(PF)_c2`` phase at the pole that sends it straight left; any
        phase within 90 deg of it moves it left (to first order).
    peak_gain_db : float
        Peak loop gain in the band with ``(PF)_c2 = 1``.
    max_c2_gain_db : float
        The largest allowable gain of ``(PF)_c2`` over the band for a gain
        margin of the required size: ``-(gain_margin_db + peak_gain_db)``
        (the paper's "maximum allowable gain of ``(PF)_c2``").
    attenuation_needed_db : float
        ``max(0, -max_c2_gain_db)``.
    phase_margin_deg : float
        The phase margin asked for (phase-stabilized).
    gain_margin_db : float
        The attenuation asked for (gain-stabilized).
    """

    mode: int
    stabilization: str
    frequency: float
    band: tuple[float, float]
    required_c2_phase_deg: float
    peak_gain_db: float
    max_c2_gain_db: float
    attenuation_needed_db: float
    phase_margin_deg: float
    gain_margin_db: float

    def describe(self) -> str:
        """The requirement in one line.

        Returns
        -------
        str
        """
        if self.stabilization == "phase":
            return (f"mode {self.mode} ({self.frequency:.2f} rad/s) phase-"
                    f"stabilized: c2 phase near {self.required_c2_phase_deg:.1f} "
                    f"deg (within 90 deg), phase margin >= {self.phase_margin_deg:g}"
                    f" deg; or {self.attenuation_needed_db:.1f} dB of attenuation "
                    "to gain-stabilize it")
        return (f"mode {self.mode} ({self.frequency:.2f} rad/s) gain-stabilized: "
                f"|c2| <= {self.max_c2_gain_db:+.1f} dB over "
                f"{self.band[0]:.1f}-{self.band[1]:.1f} rad/s (peak "
                f"{self.peak_gain_db:.1f} dB with c2 = 1, margin >= "
                f"{self.gain_margin_db:g} dB)")


def with_c2(loop: Loop, c2: Rational) -> Loop:
    """The same loop with another ``(PF)_c2`` (the delay, actuator, c1, c3 kept).

    Parameters
    ----------
    loop : Loop
    c2 : Rational

    Returns
    -------
    Loop
    """
    # loop.model already carries the controller's SR_rd
    return Loop(loop.model, dataclasses.replace(loop.controller, c2=c2, SR_rd=None))


def requirements(loop: Loop, phase_margin_deg: float = PHASE_MARGIN_DEG,
                 gain_margin_db: float = GAIN_MARGIN_DB,
                 baseline: dict | None = None) -> tuple[Requirement, ...]:
    """Each mode's requirement on ``(PF)_c2``, from the loop with ``c2 = 1``.

    Parameters
    ----------
    loop : Loop
        Its own ``(PF)_c2`` is ignored.
    phase_margin_deg : float, default 30
    gain_margin_db : float, default 6
    baseline : dict, optional
        :func:`~booster_sym.feedback.verdicts.analyze_loop` of the loop with ``c2 = 1``
        (computed when not given).

    Returns
    -------
    tuple of Requirement
    """
    if baseline is None:
        baseline = analyze_loop(with_c2(loop, UNITY), gain_margin_db,
                                phase_margin_deg)
    out = []
    for v in baseline["modes"]:
        out.append(Requirement(
            mode=v.mode, stabilization=v.stabilization, frequency=v.frequency,
            band=v.band, required_c2_phase_deg=v.required_c2_phase_deg,
            peak_gain_db=v.peak_gain_db,
            max_c2_gain_db=-(gain_margin_db + v.peak_gain_db),
            attenuation_needed_db=max(0.0, gain_margin_db + v.peak_gain_db),
            phase_margin_deg=phase_margin_deg, gain_margin_db=gain_margin_db))
    return tuple(out)


# ----------------------------------------------------------------------
# the families


@dataclass(frozen=True)
class _Factor:
    kind: str
    lo: tuple[float, ...]
    hi: tuple[float, ...]

    @property
    def dim(self) -> int:
        return len(self.lo)

    def rational(self, x: Sequence[float]) -> Rational:
        return _factor_rational(self.kind, self.values(x))

    def values(self, x: Sequence[float]) -> dict[str, float]:
        if self.kind == "low_pass":
            return {"omega": 10 ** x[0], "zeta": float(x[1])}
        if self.kind == "lead_lag":
            return {"omega_z": 10 ** x[0], "omega_p": 10 ** x[1]}
        return {"omega": 10 ** x[0], "zeta_p": float(x[1]),
                "zeta_z": float(x[1]) * 10 ** x[2]}


def _factor_rational(kind: str, v: dict[str, float]) -> Rational:
    if kind == "low_pass":
        w, z = v["omega"], v["zeta"]
        return Rational((1.0,), (1 / w**2, 2 * z / w, 1.0))
    if kind == "lead_lag":
        return Rational((1 / v["omega_z"], 1.0), (1 / v["omega_p"], 1.0))
    if kind == "notch":
        w = v["omega"]
        return Rational((1 / w**2, 2 * v["zeta_z"] / w, 1.0),
                        (1 / w**2, 2 * v["zeta_p"] / w, 1.0))
    raise ValueError(f"unknown factor {kind!r}")


def _product(units: Sequence[Rational]) -> Rational:
    num, den = np.ones(1), np.ones(1)
    for u in units:
        num, den = np.polymul(num, u.num), np.polymul(den, u.den)
    return Rational(tuple(num), tuple(den))


def family_rational(family: str, parameters: Sequence[dict[str, float]]
                    ) -> Rational:
    """The ``(PF)_c2`` of a family with given parameters.

    Parameters
    ----------
    family : str
        One of :data:`FAMILIES` (``"none"``: 1).
    parameters : sequence of dict
        One dict per factor: ``low_pass`` ``{omega, zeta}``, ``lead_lag``
        ``{omega_z, omega_p}`` (a lead when ``omega_z < omega_p``), ``notch``
        ``{omega, zeta_z, zeta_p}`` (depth ``zeta_z/zeta_p`` at ``omega``).

    Returns
    -------
    Rational
        Unit gain at ``p = 0``.
    """
    kinds = [] if family == "none" else family.split("*")
    if len(kinds) != len(parameters):
        raise ValueError(f"{family}: {len(kinds)} factors, {len(parameters)} "
                         "parameter sets")
    return _product([_factor_rational(k, p) for k, p in zip(kinds, parameters,
                                                              strict=True)])


# ----------------------------------------------------------------------
# the surrogate


def _wrap(deg: np.ndarray | float) -> np.ndarray:
    out = np.remainder(np.asarray(deg, dtype=float) + 180.0, 360.0) - 180.0
    return np.where(out == -180.0, 180.0, out)


def _hf_grid(bands: Sequence[tuple[float, float]]) -> np.ndarray:
    """Frequencies above the highest mode's band (to 1000 times its edge)."""
    top = max((b[1] for b in bands), default=1.0)
    return np.geomspace(top, 1e3 * top, 60)


def _hf_gain_db(c2: Rational, grid: np.ndarray) -> float:
    """``max 20 log10 |c2(j omega)|`` over ``grid`` and at infinity."""
    g = np.abs(c2(1j * grid))
    inf = abs(c2.num[0] / c2.den[0]) if len(c2.num) == len(c2.den) else 0.0
    top = max(float(np.max(g)), inf)
    return 20 * math.log10(top) if top > 0 else -math.inf


def _phase_error(c2: Rational, pole: complex, required: float) -> float:
    """``|arg c2(pole) - required|`` wrapped to [0, 180] (deg)."""
    got = math.degrees(np.angle(complex(c2(pole))))
    return abs(float(_wrap(got - required)))


class _Surrogate:
    """Margins of ``c2 * L0`` from the frequency response of ``L0`` (c2 = 1)."""

    def __init__(self, loop0: Loop, baseline: dict, pm_req: float, gm_req: float,
                 rigid_limit: float, hf_limit: float) -> None:
        self.loop0 = loop0
        self.w = np.asarray(baseline["grid"], dtype=float)
        self.h = np.asarray(baseline["response"], dtype=complex)
        self.bands = [v.band for v in baseline["modes"]]
        self.poles = mode_poles(loop0)
        self.required = [v.required_c2_phase_deg for v in baseline["modes"]]
        self.top_rigid = min((b[0] for b in self.bands), default=math.inf)
        self.pm0 = baseline["rigid"].phase_margin_deg
        self.pm_req, self.gm_req, self.rigid_limit = pm_req, gm_req, rigid_limit
        self.hf_limit = hf_limit
        self.hf_grid = _hf_grid(self.bands)
        self.w_ref = float(loop0.model.reference_frequency())
        self.evaluations = 0
        self.root_evaluations = 0

    def response(self, c2: Rational) -> tuple[np.ndarray, np.ndarray]:
        extra = []
        t = np.concatenate([[0.0], np.geomspace(1e-2, 30, 16)])
        for s in np.concatenate([c2.poles(), c2.zeros()]):
            if s.imag > 0 and abs(s.real) < s.imag:
                sig = max(abs(s.real), 1e-9 * abs(s))
                extra.append(s.imag + sig * np.concatenate([t, -t[1:]]))
        w, h = self.w, self.h
        if extra:
            we = np.concatenate(extra)
            we = we[we > 0]
            he = np.asarray(self.loop0.open_loop(1j * we), dtype=complex)
            w = np.concatenate([w, we])
            h = np.concatenate([h, he])
            order = np.argsort(w)
            w, h = w[order], h[order]
        return w, h * c2(1j * w)

    def margins(self, c2: Rational) -> dict:
        self.evaluations += 1
        w, L = self.response(c2)
        mag = np.abs(L)
        sgn = np.sign(mag - 1.0)
        i = np.nonzero(sgn[:-1] * sgn[1:] < 0)[0]
        t = (1.0 - mag[i]) / (mag[i + 1] - mag[i])
        wc = w[i] + t * (w[i + 1] - w[i])
        ph = np.angle(L[i]) + t * np.angle(L[i + 1] / L[i])
        pm = _wrap(180.0 + np.degrees(ph))
        rig = wc < self.top_rigid
        rigid_pm = float(pm[rig][np.argmax(wc[rig])]) if rig.any() else None
        scores, kinds, values = [], [], []
        for lo, hi in self.bands:
            inside = (w >= lo) & (w <= hi)
            peak = float(np.max(mag[inside])) if inside.any() else 0.0
            if peak < 1.0:
                att = -20 * math.log10(peak) if peak > 0 else math.inf
                kinds.append("gain")
                values.append(att)
                scores.append(min((att - self.gm_req) / self.gm_req, _CAP))
            else:
                m = (wc >= lo) & (wc <= hi)
                p = float(np.min(np.abs(pm[m]))) if m.any() else 0.0
                kinds.append("phase")
                values.append(p)
                err = _phase_error(c2, self.poles[len(scores)],
                                   self.required[len(scores)])
                # the departure within pm_req of straight left scores full
                scores.append(min((p - self.pm_req) / self.pm_req,
                                  (90.0 - err) / max(90.0 - self.pm_req, 1.0) * _CAP,
                                  _CAP))
        score = min(scores) if scores else _CAP
        if rigid_pm is None or self.pm0 is None:
            change = math.inf if (rigid_pm is None) != (self.pm0 is None) else 0.0
        else:
            change = rigid_pm - self.pm0
        return {"score": score, "scores": scores, "kinds": kinds,
                "values": values, "rigid_pm": rigid_pm, "change": change,
                "hf_gain_db": _hf_gain_db(c2, self.hf_grid)}

    def objective(self, c2: Rational, roots: bool = True) -> float:
        m = self.margins(c2)
        change = abs(m["change"])
        excess = (change - self.rigid_limit) / max(self.rigid_limit, 1e-3)
        f = -m["score"] + 0.01 * min(change, 10 * self.rigid_limit) / max(
            self.rigid_limit, 1e-3)
        hf = (m["hf_gain_db"] - self.hf_limit) / 6.0
        if hf > 0:
            f += 0.5 + 3.0 * math.log1p(hf)
        if excess > 0:
            f += 0.5 + 3.0 * math.log1p(excess)
        elif roots and m["score"] >= 0 and hf <= 0:
            self.root_evaluations += 1
            r = with_c2(self.loop0, c2).closed_loop_poles()
            worst = float(np.max(r.real)) if len(r) else -1.0
            if worst >= -1e-9 * self.w_ref:
                f += 2.0 + min(worst / self.w_ref, 1.0)
        return f


# ----------------------------------------------------------------------
# the search


@dataclass(frozen=True)
class Candidate:
    """The best of one family, as verified.

    Attributes
    ----------
    family : str
    c2 : Rational
    parameters : tuple of dict
        One dict per factor (:func:`family_rational`).
    surrogate_score : float
        The surrogate's worst relative margin (``>= 0``: requirements met).
    objective : float
        The search objective (lower is better).
    met : bool or None
        Recomputed verdict (``None``: not verified).
    reasons : tuple of str
        Why it does not meet the requirements (recomputed).
    """

    family: str
    c2: Rational
    parameters: tuple[dict[str, float], ...]
    surrogate_score: float
    objective: float
    met: bool | None = None
    reasons: tuple[str, ...] = ()


@dataclass(frozen=True)
class C2Design:
    """A proposed ``(PF)_c2`` with its recomputed verdicts.

    Attributes
    ----------
    c2 : Rational
        The proposal (unit gain at ``p = 0``).
    family : str
        Its family (:data:`FAMILIES`).
    parameters : tuple of dict
        One dict per factor.
    met : bool
        Every requirement holds in the recomputed loop: the closed-loop roots
        are in the left half plane, every mode meets its phase margin
        (phase-stabilized) or attenuation (gain-stabilized), and the
        rigid-body phase margin changes by no more than the limit.
    reasons : tuple of str
        What is not met (empty when ``met``).
    requirements : tuple of Requirement
    analysis : dict
        :func:`~booster_sym.feedback.verdicts.analyze_loop` of the loop with the
        proposal.
    baseline : dict
        The same with ``(PF)_c2 = 1``.
    rigid_phase_margin_change_deg : float or None
        Rigid-body phase margin with the proposal minus that with ``c2 = 1``.
    loop : Loop
        The loop with the proposal.
    candidates : tuple of Candidate
        Every family's best, in the order tried (the search stops at the
        first family whose verified candidate has every margin at twice its
        requirement: no family of higher order can rank better).
    limits : dict
        ``phase_margin_deg``, ``gain_margin_db``, ``rigid_pm_change_deg``,
        ``hf_gain_db``.
    """

    c2: Rational
    family: str
    parameters: tuple[dict[str, float], ...]
    met: bool
    reasons: tuple[str, ...]
    requirements: tuple[Requirement, ...]
    analysis: dict = field(repr=False)
    baseline: dict = field(repr=False)
    rigid_phase_margin_change_deg: float | None
    loop: Loop = field(repr=False)
    candidates: tuple[Candidate, ...] = field(repr=False)
    limits: dict = field(default_factory=dict)

    def summary(self) -> str:
        """The proposal, each mode's verdict and what is not met, as text.

        Returns
        -------
        str
        """
        lines = [f"c2 = {self.family}: " + "; ".join(
            ", ".join(f"{k} = {v:.4g}" for k, v in p.items())
            for p in self.parameters) if self.parameters else "c2 = 1",
            f"  num = {list(self.c2.num)}", f"  den = {list(self.c2.den)}",
            f"requirements {'MET' if self.met else 'NOT met'}"]
        a = self.analysis
        lines.append(f"  closed loop {'stable' if a['stable'] else 'UNSTABLE'}")
        for v in a["modes"]:
            m = (f"attenuation {v.attenuation_db:.1f} dB" if v.stabilization ==
                 "gain" else f"phase margin {v.phase_margin_deg:.1f} deg")
            lines.append(f"  mode {v.mode}: {v.stabilization}-stabilized, {m}, "
                         f"closed-loop pole {v.closed_loop_pole:.4g}")
        r0 = self.baseline["rigid"].phase_margin_deg
        r1 = a["rigid"].phase_margin_deg
        if r0 is not None and r1 is not None:
            lines.append(f"  rigid-body phase margin {r1:.2f} deg (c2 = 1: "
                         f"{r0:.2f}, change {r1 - r0:+.2f})")
        lines += [f"  not met: {r}" for r in self.reasons]
        return "\n".join(lines)


def _factors(kinds: Sequence[str], lo_w: float, hi_w: float, f_lo: float,
             f_hi: float) -> list[_Factor]:
    out = []
    for k in kinds:
        if k == "low_pass":
            out.append(_Factor(k, (math.log10(lo_w), 0.15),
                               (math.log10(hi_w), 1.2)))
        elif k == "lead_lag":
            out.append(_Factor(k, (math.log10(lo_w),) * 2, (math.log10(hi_w),) * 2))
        elif k == "notch":
            out.append(_Factor(k, (math.log10(f_lo / 1.6), 0.15, -2.5),
                               (math.log10(f_hi * 1.6), 1.0, 0.0)))
        else:
            raise ValueError(f"unknown factor {k!r}")
    return out


def _seeds(kind: str, reqs: Sequence[Requirement]) -> list[list[float]]:
    """Design-equation starting points of one factor (never trusted)."""
    out: list[list[float]] = []
    for r in reqs:
        f = r.frequency
        phi = float(_wrap(r.required_c2_phase_deg))
        A = r.attenuation_needed_db if r.stabilization == "gain" else \
            max(r.attenuation_needed_db, 0.0)
        if kind == "low_pass":
            if -180.0 < phi < 0.0:
                for z in (0.3, 0.5):
                    t = math.tan(math.radians(-phi))
                    if abs(-phi - 90.0) < 1e-9:
                        ratio = 1.0
                    elif t > 0:
                        ratio = (math.sqrt(z * z + t * t) - z) / t
                    else:
                        ratio = (z + math.sqrt(z * z + t * t)) / -t
                    out.append([math.log10(f / ratio), z])
            if A > 0:
                out.append([math.log10(f * 10 ** (-A / 40)), 0.5])
        elif kind == "lead_lag":
            if 0.0 < abs(phi) < 80.0:
                s = math.sin(math.radians(abs(phi)))
                a = (1 + s) / (1 - s)
                wz, wp = f / math.sqrt(a), f * math.sqrt(a)
                out.append([math.log10(wz), math.log10(wp)] if phi > 0 else
                           [math.log10(wp), math.log10(wz)])
            if A > 0:
                wz = f / 3
                out.append([math.log10(wz), math.log10(wz / 10 ** (A / 20))])
        else:   # notch
            depth = -(A + 3.0) / 20 if A > 0 else -0.5
            out.append([math.log10(f), 0.5, max(depth, -2.5)])
            out.append([math.log10(f), 0.25, max(depth, -2.5)])
    return out


def _clip(x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    return np.minimum(np.maximum(x, lo), hi)


def _search_family(family: str, sur: _Surrogate, reqs: Sequence[Requirement],
                   lo_w: float, hi_w: float, rng: np.random.Generator,
                   samples: int, starts: int, maxfev: int) -> Candidate:
    from scipy.optimize import minimize

    if family == "none":
        f = sur.objective(UNITY)
        return Candidate("none", UNITY, (), sur.margins(UNITY)["score"], f)
    kinds = family.split("*")
    freqs = [r.frequency for r in reqs]
    factors = _factors(kinds, lo_w, hi_w, min(freqs), max(freqs))
    lo = np.concatenate([np.asarray(fa.lo) for fa in factors])
    hi = np.concatenate([np.asarray(fa.hi) for fa in factors])
    dims = [fa.dim for fa in factors]
    cuts = np.cumsum([0, *dims])

    def unit(x: np.ndarray) -> Rational:
        return _product([fa.rational(x[cuts[k]:cuts[k + 1]])
                         for k, fa in enumerate(factors)])

    # starting points: design-equation seeds (combined across factors) + Sobol
    per = [_seeds(k, reqs) or [list(0.5 * (np.asarray(fa.lo) + np.asarray(fa.hi)))]
           for k, fa in zip(kinds, factors, strict=True)]
    pts = []
    for j in range(max(len(s) for s in per) * 2):
        pts.append(np.concatenate([np.asarray(s[(j + 7 * k) % len(s)])
                                   for k, s in enumerate(per)]))
    n = max(samples * len(lo), 8)
    pts += list(lo + rng.random((n, len(lo))) * (hi - lo))
    pts = [_clip(np.asarray(p, dtype=float), lo, hi) for p in pts]
    cheap = [sur.objective(unit(p), roots=False) for p in pts]
    order = np.argsort(cheap)
    best_x, best_f = pts[int(order[0])], math.inf
    used: list[np.ndarray] = []
    for k in order:
        if len(used) >= starts:
            break
        x0 = pts[int(k)]
        if any(np.max(np.abs(x0 - u) / (hi - lo)) < 0.05 for u in used):
            continue
        used.append(x0)
        simplex = [x0]
        for d in range(len(x0)):
            step = 0.08 * (hi[d] - lo[d])
            x = x0.copy()
            x[d] += step if x0[d] + step <= hi[d] else -step
            simplex.append(x)
        res = minimize(lambda x: sur.objective(unit(_clip(x, lo, hi))), x0,
                       method="Nelder-Mead", bounds=list(zip(lo, hi, strict=True)),
                       options={"maxfev": maxfev, "xatol": 1e-3, "fatol": 1e-4,
                                "initial_simplex": np.asarray(simplex)})
        x = _clip(res.x, lo, hi)
        fx = sur.objective(unit(x))
        if fx < best_f:
            best_x, best_f = x, fx
    c2 = unit(best_x)
    params = tuple(fa.values(best_x[cuts[k]:cuts[k + 1]])
                   for k, fa in enumerate(factors))
    return Candidate(family, c2, params, sur.margins(c2)["score"], best_f)


def check_design(loop: Loop, c2: Rational, phase_margin_deg: float =
                 PHASE_MARGIN_DEG, gain_margin_db: float = GAIN_MARGIN_DB,
                 rigid_pm_change_deg: float = RIGID_PM_CHANGE_DEG,
                 baseline: dict | None = None, hf_gain_db: float = HF_GAIN_DB
                 ) -> tuple[bool, tuple[str, ...], dict, float | None]:
    """Recompute the verdicts of the loop with ``c2`` and test every requirement.

    Parameters
    ----------
    loop : Loop
    c2 : Rational
        Replaces the loop's ``(PF)_c2``.
    phase_margin_deg, gain_margin_db, rigid_pm_change_deg : float
        The requirements (defaults 30 deg, 6 dB, 5 deg).
    baseline : dict, optional
        :func:`~booster_sym.feedback.verdicts.analyze_loop` with ``c2 = 1``.
    hf_gain_db : float, default 6
        Largest allowed gain of ``c2`` above the highest mode's band.

    Returns
    -------
    met : bool
    reasons : tuple of str
        What is not met, in words.
    analysis : dict
        :func:`~booster_sym.feedback.verdicts.analyze_loop` of the new loop.
    change : float or None
        Rigid-body phase-margin change against ``c2 = 1`` (deg).
    """
    if baseline is None:
        baseline = analyze_loop(with_c2(loop, UNITY), gain_margin_db,
                                phase_margin_deg)
    new = with_c2(loop, c2)
    a = analyze_loop(new, gain_margin_db, phase_margin_deg)
    reasons = []
    poles = mode_poles(new)
    roots = new.closed_loop_poles()
    bad = roots[roots.real >= 0]
    if not a["stable"] or len(bad):
        reasons.append("the closed loop is unstable: roots "
                       + ", ".join(f"{z:.4g}" for z in bad[bad.imag >= 0])
                       + " in the right half plane")
    for v in a["modes"]:
        if v.stabilization == "gain" and v.attenuation_db < gain_margin_db:
            reasons.append(f"mode {v.mode} ({v.frequency:.2f} rad/s) is gain-"
                           f"stabilized with {v.attenuation_db:.2f} dB of "
                           f"attenuation, below the {gain_margin_db:g} dB required")
        elif v.stabilization == "phase" and v.phase_margin_deg is not None \
                and v.phase_margin_deg >= phase_margin_deg:
            p = poles[v.mode - 1]
            if not v.closed_loop_pole.real < p.real:
                err = _phase_error(c2, p, v.required_c2_phase_deg)
                reasons.append(
                    f"mode {v.mode} ({v.frequency:.2f} rad/s) is phase-stabilized "
                    f"but its closed-loop pole {v.closed_loop_pole:.4g} lies right "
                    f"of the open-loop pole {p:.4g} (damping taken away): c2 has "
                    f"{v.c2_phase_deg:.1f} deg there, {err:.1f} deg off the "
                    f"{v.required_c2_phase_deg:.1f} deg that sends the pole "
                    "straight left (it must be within 90 deg of it)")
        elif v.stabilization == "phase":
            pm = "no" if v.phase_margin_deg is None else \
                f"{v.phase_margin_deg:.2f} deg of"
            reasons.append(f"mode {v.mode} ({v.frequency:.2f} rad/s) is phase-"
                           f"stabilized with {pm} phase margin, below the "
                           f"{phase_margin_deg:g} deg required (and its peak gain "
                           f"{v.peak_gain_db:.1f} dB is above the -{gain_margin_db:g}"
                           " dB that would gain-stabilize it)")
    hf = _hf_gain_db(c2, _hf_grid([v.band for v in a["modes"]]))
    if hf > hf_gain_db:
        reasons.append(f"c2 amplifies the frequencies above the highest mode's "
                       f"band by {hf:.1f} dB, more than the {hf_gain_db:g} dB "
                       "allowed")
    r0 = baseline["rigid"].phase_margin_deg
    r1 = a["rigid"].phase_margin_deg
    change = None
    if r1 is None and r0 is not None:
        reasons.append("the rigid body has no gain crossover with this c2")
    elif r0 is not None:
        change = r1 - r0
        if abs(change) > rigid_pm_change_deg:
            reasons.append(f"the rigid-body phase margin changes by {change:+.2f} "
                           f"deg ({r0:.2f} -> {r1:.2f}), more than the "
                           f"{rigid_pm_change_deg:g} deg allowed")
    return not reasons, tuple(reasons), a, change


def design_c2(loop: Loop, phase_margin_deg: float = PHASE_MARGIN_DEG,
              gain_margin_db: float = GAIN_MARGIN_DB,
              rigid_pm_change_deg: float = RIGID_PM_CHANGE_DEG,
              hf_gain_db: float = HF_GAIN_DB,
              families: Sequence[str] = FAMILIES, seed: int = 0,
              samples: int = 24, starts: int = 2, maxfev: int = 120,
              verify: int = 4) -> C2Design:
    """Propose a ``(PF)_c2`` that gives every bending mode its margin.

    Parameters
    ----------
    loop : Loop
        The vehicle, actuator, gain, c1, c3 and delay; its own ``(PF)_c2``
        is replaced.
    phase_margin_deg : float, default 30
        Phase margin required of a phase-stabilized mode.
    gain_margin_db : float, default 6
        Attenuation required of a gain-stabilized mode.
    rigid_pm_change_deg : float, default 5
        Largest allowed change of the rigid-body phase margin against
        ``(PF)_c2 = 1``.
    hf_gain_db : float, default 6
        Largest allowed gain of ``(PF)_c2`` above the highest mode's band
        (to 1000 times its edge, and at infinity): the unmodelled higher
        modes must not be amplified.
    families : sequence of str, default FAMILIES
        The families searched (:data:`FAMILIES`).
    seed : int, default 0
        Of the quasi-random samples (the search is deterministic for a seed).
    samples : int, default 24
        Random samples per parameter of a family (uniform in the bounds).
    starts : int, default 2
        Nelder-Mead runs per family.
    maxfev : int, default 120
        Objective evaluations per run.
    verify : int, default 4
        Candidates recomputed (best first) before giving up.

    Returns
    -------
    C2Design
        The first verified candidate meeting every requirement, or the best
        verified one with ``met = False`` and its reasons.

    Notes
    -----
    The ranking prefers, among candidates the surrogate scores alike, the
    simpler filter (a penalty of 0.02 per order on the relative margin).
    """
    for f in families:
        if f != "none" and any(k not in ("low_pass", "lead_lag", "notch")
                               for k in f.split("*")):
            raise ValueError(f"unknown family {f!r}; use products of low_pass, "
                             "lead_lag, notch")
    if loop.model.n_modes == 0:
        raise ValueError("the vehicle has no bending mode to compensate")
    loop0 = with_c2(loop, UNITY)
    baseline = analyze_loop(loop0, gain_margin_db, phase_margin_deg)
    reqs = requirements(loop0, phase_margin_deg, gain_margin_db, baseline)
    sur = _Surrogate(loop0, baseline, phase_margin_deg, gain_margin_db,
                     rigid_pm_change_deg, hf_gain_db)
    freqs = [float(abs(p)) for p in mode_poles(loop0)]
    wc = baseline["rigid"].crossover
    lo_w = max(2.0 * wc, min(freqs) / 30) if wc else min(freqs) / 30
    hi_w = 30.0 * max(freqs)
    rng = np.random.default_rng(seed)

    def rank(c: Candidate) -> float:
        return c.objective + _COMPLEXITY * c.c2.order

    cands: list[Candidate] = []
    verified: dict[int, tuple] = {}

    def check(k: int) -> bool:
        if k not in verified:
            verified[k] = check_design(loop0, cands[k].c2, phase_margin_deg,
                                       gain_margin_db, rigid_pm_change_deg,
                                       baseline, hf_gain_db)
            cands[k] = dataclasses.replace(cands[k], met=verified[k][0],
                                           reasons=verified[k][1])
        return bool(verified[k][0])

    chosen = None
    for f in families:
        cands.append(_search_family(f, sur, reqs, lo_w, hi_w, rng, samples,
                                    starts, maxfev))
        # every margin at twice its requirement: no family of higher order
        # can rank better
        if cands[-1].objective <= -_CAP + 0.01 and check(len(cands) - 1):
            break
    order = sorted(range(len(cands)), key=lambda k: rank(cands[k]))
    for k in order[:max(verify, 1)]:
        if check(k):
            chosen = k
            break
    if chosen is None:       # none met: the best verified, by its real margins
        chosen = min(verified, key=lambda k: (len(verified[k][1]), rank(cands[k])))
    met, reasons, analysis, change = verified[chosen]
    c = cands[chosen]
    return C2Design(c2=c.c2, family=c.family, parameters=c.parameters, met=met,
                    reasons=reasons, requirements=reqs, analysis=analysis,
                    baseline=baseline, rigid_phase_margin_change_deg=change,
                    loop=with_c2(loop0, c.c2), candidates=tuple(cands),
                    limits={"phase_margin_deg": phase_margin_deg,
                            "gain_margin_db": gain_margin_db,
                            "rigid_pm_change_deg": rigid_pm_change_deg,
                            "hf_gain_db": hf_gain_db})
