"""Table 1 of Hofmann & Kezer: the phase of ``(RF)_b/(1 + (SR)_rd p)`` at singularities.

The report's Table 1 (the table that follows Fig. 5(e-g), before Table 2; the
machine-read text carries no page numbers) lists, for each Fig. 5 case of one
bending mode with ``lambda_G = lambda_rg = lambda_ig``, "the phase (or range
of phase) of ``(RF)_b[delta; delta_c'']/[1 + p(SR)_rd]`` evaluated at its
singularities in the upper half of the complex plane ... in degrees of lag".
:func:`singularity_phases` computes that phase for any vehicle at the
simplified or approximate level, and :data:`PRINTED_TABLE_1` is the printed
table, transcribed by hand, with :func:`matches_row` to compare.

What "the phase at a singularity" is
------------------------------------
Write ``F(p) = (RF)_b[delta; delta_c''](p)/(1 + (SR)_rd p)`` and let ``s`` be a
singularity of ``F`` of order ``m`` (``m > 0`` a pole of multiplicity ``m``,
``m < 0`` a zero of multiplicity ``-m``; coincident singularities are merged
and their orders added). The phase at ``s`` is the root-locus angle criterion
at ``s``: the phase of ``F`` with that singularity's own factor removed,
evaluated at it, relative to the sign of ``S_theta = S_b[delta; theta'']``::

    phase(s) = arg lim_{p -> s} F(p) (p - s)^m / S_theta
    lag(s)   = -phase(s)  (mod 360, in [0, 360))

The own factor removed is the *vector* ``(p - s)^m`` (the direction in which
a locus leaves or reaches ``s`` stays free); every other factor is kept as the
paper writes it, normalized to 1 at ``p = 0`` (``1 + p^2/omega^2``,
``1 - p^2/r^2``), and the gain is divided by ``S_theta`` (negative), so that
the low-frequency asymptote ``F ~ S_theta/p^2`` counts as 0 deg. With the
factorization ``F(p) = S_theta p^-2 prod_t (1 - p/t)^(-m_t)`` over the
non-zero singularities ``t`` the phase is a sum of angles (route 1,
:func:`factorization_phase`)::

    phase(s) = sum_{t != s, t != 0} -m_t arg(1 - s/t) - m_0 arg(s) - m arg(-1/s)

and ``0`` at ``s = 0``. Route 2 (:func:`evaluated_phase`) evaluates ``F``
itself on a small circle around ``s``: ``G(p) = F(p) (p - s)^m`` is analytic
inside, so its value at the centre is its mean over the circle (the residue
for a simple pole, ``F'(s)`` for a simple zero); the two routes agree to
rounding (``discrepancy_deg``).

Use: for the closed loop ``1 + S_oc (PF)_c2 (PF)_n (RF)_b = 0`` with
``S_oc S_theta > 0`` (the stabilizing sign) and ``C(p) = (PF)_c2 (PF)_n (1 +
(SR)_rd p)``, a locus leaves a pole ``s`` of multiplicity ``m`` at the
angle ``(arg C(s) - lag(s) - 180 deg)/m`` and arrives at a zero of
multiplicity ``m`` at ``(180 deg + lag(s) - arg C(s))/m``. Where ``C(s)`` is
real and positive a bending pole of lag 90 deg (cases 1, 4) leaves up the
imaginary axis and one of lag 270 deg (cases 2, 3) down it; the phase ``C``
adds at the bending frequency turns them into the left or right half plane.

Why this definition: the printed single values decide it. With no damping
and ``lambda_rg = lambda_ig`` (the table's situation) the cases 1, 2 and 4
have every singularity on the axes, and the table prints

* rigid-body poles: 0 deg in every case, also where the tail-wags-dog zeros
  are a real pair ``+-r`` (cases 2 and 4);
* bending poles: 90 deg (cases 1, 4) and 270 deg (cases 2, 3), one value each
  whether the tail-wags-dog zeros are imaginary or real;
* zeros on the imaginary axis 90 or 270 deg, the real pair "0 deg and
  180 deg" (``-r``: 0, ``+r``: 180).

The alternatives fail them:

* removing the normalized own factor ``(1 - p/s)^m`` instead of ``(p - s)^m``
  adds ``m arg(-1/s)``, i.e. +-90 deg on the imaginary axis: every bending pole
  and imaginary zero would come out 0 or 180 deg (the phase of ``F(j omega)``
  just beside it), not 90/270;
* the plain Evans sum of angles (all factors monic ``(p - t)``, the gain
  ignored) differs by 180 deg at *every* singularity
  whenever ``F`` has an odd number of real right-half-plane singularities:
  with the real tail-wags-dog pair of cases 2 and 4 the rigid poles would be
  180 deg and case 2's bending pole 90 deg, where the table prints 0 and
  270 deg in both sub-cases;
* without dividing by ``S_theta`` (``S_theta < 0``) every value moves by
  180 deg (rigid poles 180 deg);
* "phase" instead of "lag" changes the sign: case 1's pole would be -90 deg.

Observation 5 follows from the definition: at a bending pole only the mode's
own term of ``F`` is singular, so the phase there is fixed by the residue,
``sign(K_i (1 - omega_i^2 a_bar_i/omega_zi^2))`` -> 90 deg (``> 0``: cases 1,
4) or 270 deg (``< 0``: cases 2, 3), ``K_i = -lambda_G_i S_qi/S_theta``, for
any number of modes. With damping, ``lambda_rg != lambda_ig`` (then ``F``
keeps the pole ``-1/(SR)_rd``, kind ``"rate pole"``) or complex zeros the
phases are no longer multiples of 90 deg; the definition is the same.

Which mode a zero belongs to comes from the successive root locus
(:meth:`booster_sym.numeric.model.BoosterModel.locus`): a zero is the end of the
branch that left mode ``j``'s pole (``"mode j"``), the rigid body's
tail-wags-dog pair ``+-j omega_z0`` (``"tail-wags-dog"``), ``-1/(SR)_rd``
(``"rate gyro"``) or infinity. Where two branches of different origin meet
(a break-away from an axis, as in case 3), which continues where is not
defined: the zero then carries both origins.
"""

from __future__ import annotations

import math
import warnings as _warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym._base.assign import pair_up
from booster_sym._base.jsondoc import finite_or_none as _finite
from booster_sym.numeric.fig2 import ModelWarning
from booster_sym.numeric.model import BoosterModel, as_model

__all__ = [
    "DEFINITION",
    "SingularityPhase",
    "Table1",
    "singularity_phases",
    "factorization_phase",
    "evaluated_phase",
    "lag_degrees",
    "zero_origins",
    "paper_columns",
    "matches_alternative",
    "matches_row",
    "PRINTED_TABLE_1",
    "CORRECTED_TABLE_1",
    "TABLE_1_SOURCE",
    "TABLE_1_ERRATA",
]

DEFINITION = ("lag(s) = -arg lim_{p->s} F(p) (p - s)^m / S_theta (mod 360), "
              "F = (RF)_b[delta; delta_c'']/(1 + (SR)_rd p), m the order of "
              "the singularity s (> 0 pole, < 0 zero)")
"""The definition in one line (the ``definition`` of :meth:`Table1.to_json`)."""

MERGE_RTOL = 1e-8
"""Singularities closer than this (relative) are one, with their orders added."""

AXIS_RTOL = 1e-12
"""A singularity this close (relative) to an axis is on it."""

MEET_RTOL = 1e-2
"""Two locus branches that come this close (relative) have met."""


# ---------------------------------------------------------------------------
# the printed table (hand transcription)

TABLE_1_SOURCE = (
    "Hofmann & Kezer (1962), Table 1 'Tabulation of the phase (or range of phase) "
    "of (RF)_b[delta; delta_c'']/[1 + p(SR)_rd] evaluated at its singularities "
    "in the upper half of the complex plane', the table after Fig. 5(e-g) and "
    "before Table 2 (/work/shared/paper/hofmann_kezer_1962.md; the machine-read "
    "text has no page numbers); transcribed by hand")
"""Where :data:`PRINTED_TABLE_1` is from."""


def _value(x: float) -> tuple:
    return ("value", float(x))


def _pair(a: float, b: float) -> tuple:
    return ("pair", float(a), float(b))


def _range(a: float, b: float) -> tuple:
    return ("range", float(a), float(b))


PRINTED_TABLE_1: dict[int, dict[str, Any]] = {
    1: {"frequency_ratio": "< 1", "slope_ratio": "< 0",
        "printed": ("0°", "90°", "90°", "90°"),
        "rigid": 0.0, "pole": 90.0,
        "zeros": ((_value(90), _value(90)),)},
    2: {"frequency_ratio": "< 1", "slope_ratio": "> 0",
        "printed": ("0°", "270°", "90° or 0° and 180°", "270°"),
        "rigid": 0.0, "pole": 270.0,
        "zeros": ((_value(90), _value(270)), (_pair(0, 180), _value(270)))},
    3: {"frequency_ratio": "> 1", "slope_ratio": "< 0",
        "printed": ("0°", "270°", "90°, or 180° to 0°, or 270°",
                    "270°, or 0° to -180°, or 90°"),
        "rigid": 0.0, "pole": 270.0,
        "zeros": ((_value(90), _value(270)), (_range(180, 0), _range(0, -180)),
                  (_value(270), _value(90)))},
    4: {"frequency_ratio": "> 1", "slope_ratio": "> 0",
        "printed": ("0°", "90°", "90° or 0° and 180°", "90°"),
        "rigid": 0.0, "pole": 90.0,
        "zeros": ((_value(90), _value(90)), (_pair(0, 180), _value(90)))},
}
"""Table 1 as printed, one row per Fig. 5 case (degrees of lag).

``printed`` holds the four phase cells verbatim (rigid-body poles, poles of
the mode, "higher frequency or RHP zeros, or zeros on real axis", "lower
frequency or LHP zeros"). ``zeros`` is the machine form of the last two
cells: the alternatives ("or"), each a pair ``(higher, lower)`` read in the
order printed, each cell ``("value", v)``, ``("pair", a, b)`` (the two zeros
on the real axis, "a and b") or ``("range", a, b)`` (a phase from a to b as
the gain grows). The conditions columns read ``omega_1 sqrt(a_1)/omega_z1``
and ``lambda_G1/phi_g1`` (``phi_z1`` of the scan is ``phi_g1``, erratum
``fig5-gyro-labels``)."""

TABLE_1_ERRATA: dict[str, str] = {
    "table1-phase-definition": (
        "the heading's 'phase ... evaluated at its singularities (in degrees of "
        "lag)' read as lag(s) = -arg lim F(p) (p - s)^m/S_theta (this module's "
        "docstring)"),
    "table1-case3-lhp-sign": (
        "case 3, lower frequency or LHP zeros, complex pair of Fig. 5(c, e): "
        "printed '0° to -180°', derived '0° to 180°' (the lag at the LHP zero "
        "-conj(z) is 180° minus the lag at the RHP zero z)"),
    "table1-case3-fig5f-complex-pair": (
        "case 3, complex pair of the variation Fig. 5(f) (omega_1 sqrt(a_1) > "
        "omega_z0): the RHP zero's lag stays within (-90°, 90°), leaving and "
        "returning to 0°, and the LHP zero's within (90°, 270°), not the "
        "printed ranges"),
}
"""The errata of ``booster_sym/paper/errata.toml`` about Table 1; the last two
are applied by :data:`CORRECTED_TABLE_1`."""

CORRECTED_TABLE_1: dict[int, dict[str, Any]] = {
    case: dict(row) for case, row in PRINTED_TABLE_1.items()}
CORRECTED_TABLE_1[3] = dict(
    PRINTED_TABLE_1[3],
    printed=("0°", "270°",
             "90°, or 180° to 0°, or 270° (Fig. 5(f): -90° to 90°)",
             "270°, or 0° to 180°, or 90° (Fig. 5(f): 90° to 270°)"),
    zeros=((_value(90), _value(270)), (_range(180, 0), _range(0, 180)),
           (_value(270), _value(90)), (_range(-90, 90), _range(90, 270))))
"""Table 1 with the errata of :data:`TABLE_1_ERRATA` applied."""


# ---------------------------------------------------------------------------
# result types

@dataclass(frozen=True)
class SingularityPhase:
    """The phase of ``F = (RF)_b/(1 + (SR)_rd p)`` at one of its singularities.

    Attributes
    ----------
    kind : str
        ``"rigid"`` (the rigid-body poles at 0), ``"pole"`` (a bending mode's
        pole), ``"zero"`` or ``"rate pole"`` (``-1/(SR)_rd``, where the factor
        ``1 + (SR)_rd p`` does not cancel: ``lambda_rg != lambda_ig``).
    location : complex
        The singularity, rad/s.
    order : int
        ``m``: the multiplicity of a pole, minus that of a zero (merged
        coincident singularities: the sum).
    mode : int or None
        The mode of a pole; of a zero, the mode whose pole its locus branch
        left (None for the rigid body's, for several or unknown origins).
    origin : tuple of str
        Where the singularity comes from: ``"rigid body"``, ``"mode j"``;
        for a zero the origin(s) of its locus branch, ``"mode j"``,
        ``"tail-wags-dog"``, ``"rate gyro"``, ``"infinity"`` (two or more
        where branches met); empty where unknown (``labels=False``).
    position : str
        ``"origin"``, ``"imaginary"`` (positive imaginary axis), ``"real lhp"``,
        ``"real rhp"`` (real axis), ``"lhp"``, ``"rhp"`` (off the axes).
    lag_deg : float or None
        The phase in degrees of lag, in ``[0, 360)``, from the factorization
        (route 1, :func:`factorization_phase`); None where it does not exist
        (``S_theta`` zero or not finite).
    lag_check_deg : float or None
        The same from evaluating ``F`` around the singularity (route 2,
        :func:`evaluated_phase`).
    case : int or None
        The Fig. 5 case of :attr:`mode` (:meth:`BoosterModel.cases`).
    note : str
        Caveats (merged singularities, a cancelled factor, ...).
    """

    kind: str
    location: complex
    order: int
    mode: int | None
    origin: tuple[str, ...]
    position: str
    lag_deg: float | None
    lag_check_deg: float | None
    case: int | None = None
    note: str = ""

    @property
    def multiplicity(self) -> int:
        """Number of coincident poles or zeros (``abs(order)``)."""
        return abs(self.order)

    @property
    def phase_deg(self) -> float | None:
        """The phase itself (``-lag``), in ``(-180, 180]`` degrees."""
        if self.lag_deg is None:
            return None
        ph = -self.lag_deg
        return ph + 360.0 if ph <= -180.0 else ph

    @property
    def discrepancy_deg(self) -> float | None:
        """Difference of the two routes, degrees in ``[0, 180]`` (or None)."""
        if self.lag_deg is None or self.lag_check_deg is None:
            return None
        d = abs(self.lag_deg - self.lag_check_deg) % 360.0
        return min(d, 360.0 - d)

    def to_json(self) -> dict[str, Any]:
        """The entry as plain JSON values (``null`` for what does not exist).

        Returns
        -------
        dict
            ``kind``, ``location`` (``[re, im]``), ``order``, ``multiplicity``,
            ``mode``, ``origin`` (list), ``position``, ``lag_deg``,
            ``phase_deg``, ``lag_check_deg``, ``discrepancy_deg``, ``case``,
            ``note``.
        """
        return {
            "kind": self.kind,
            "location": [_finite(self.location.real), _finite(self.location.imag)],
            "order": int(self.order),
            "multiplicity": int(self.multiplicity),
            "mode": self.mode,
            "origin": list(self.origin),
            "position": self.position,
            "lag_deg": _finite(self.lag_deg),
            "phase_deg": _finite(self.phase_deg),
            "lag_check_deg": _finite(self.lag_check_deg),
            "discrepancy_deg": _finite(self.discrepancy_deg),
            "case": self.case,
            "note": self.note,
        }


@dataclass(frozen=True)
class Table1:
    """The phases at the singularities of one vehicle (its Table 1).

    Attributes
    ----------
    entries : tuple of SingularityPhase
        The singularities in the closed upper half plane (or all of them,
        ``upper_only=False``), sorted by (imag, real).
    S_theta : float
        ``S_b[delta; theta'']``, the reference of the phase's sign.
    SR_rd : float
        ``(SR)_rd``, s.
    n_modes : int
    level : str
        ``"simplified"`` or ``"approximate"``.
    cases : tuple of (int or None)
        The Fig. 5 case of each mode.
    warnings : tuple of str
        Why a value is null, and other caveats (``"S_theta: ..."``).
    """

    entries: tuple[SingularityPhase, ...]
    S_theta: float
    SR_rd: float
    n_modes: int
    level: str
    cases: tuple[int | None, ...] = ()
    warnings: tuple[str, ...] = field(default=())

    def __iter__(self):
        """Iterate over the entries."""
        return iter(self.entries)

    def __len__(self) -> int:
        """Number of entries."""
        return len(self.entries)

    def of_kind(self, kind: str) -> list[SingularityPhase]:
        """The entries of one kind.

        Parameters
        ----------
        kind : str
            ``"rigid"``, ``"pole"``, ``"zero"`` or ``"rate pole"``.

        Returns
        -------
        list of SingularityPhase
        """
        return [e for e in self.entries if e.kind == kind]

    def max_discrepancy_deg(self) -> float:
        """Largest difference between the two routes, degrees (0 if none).

        Returns
        -------
        float
        """
        d = [e.discrepancy_deg for e in self.entries if e.discrepancy_deg is not None]
        return float(max(d, default=0.0))

    def to_json(self) -> dict[str, Any]:
        """Strict-JSON form: plain dicts, lists, floats; ``null`` for non-finite.

        Returns
        -------
        dict
            ``definition``, ``unit`` (``"degrees of lag"``), ``reference``,
            ``S_theta``, ``SR_rd``, ``n_modes``, ``level``, ``cases``,
            ``entries`` (:meth:`SingularityPhase.to_json` each) and
            ``warnings``.
        """
        return {
            "definition": DEFINITION,
            "unit": "degrees of lag",
            "reference": "sign of S_theta",
            "S_theta": _finite(self.S_theta),
            "SR_rd": _finite(self.SR_rd),
            "n_modes": int(self.n_modes),
            "level": self.level,
            "cases": list(self.cases),
            "entries": [e.to_json() for e in self.entries],
            "warnings": list(self.warnings),
        }


# ---------------------------------------------------------------------------
# the two routes

def lag_degrees(phase_rad: float) -> float:
    """Degrees of lag in ``[0, 360)`` of a phase in radians.

    Parameters
    ----------
    phase_rad : float

    Returns
    -------
    float
        ``-phase`` in degrees modulo 360; values within 1e-9 deg of 360 are 0.
    """
    lag = (-math.degrees(phase_rad)) % 360.0
    return 0.0 if lag >= 360.0 - 1e-9 else lag


def factorization_phase(s: complex, order: int,
                        others: Sequence[tuple[complex, int]]) -> float:
    """Route 1: the phase at ``s`` as a sum of angles from the other singularities.

    ``F(p)/S_theta = p^-m0 prod_t (1 - p/t)^(-m_t)`` (every factor normalized
    to 1 at ``p = 0``, as the paper writes them); the phase of
    ``F(p) (p - s)^m/S_theta`` at ``p = s``.

    Parameters
    ----------
    s : complex
        The singularity.
    order : int
        Its order ``m`` (pole multiplicity, or minus the zero multiplicity).
    others : sequence of (complex, int)
        Every other singularity of ``F`` with its order (both half planes;
        the one at 0, if any, included).

    Returns
    -------
    float
        Radians (not reduced).
    """
    s = complex(s)
    if s == 0:
        return 0.0
    total = 0.0
    for t, m_t in others:
        t = complex(t)
        if t == 0:
            total -= m_t * math.atan2(s.imag, s.real)
        else:
            w = 1 - s / t
            total -= m_t * math.atan2(w.imag, w.real)
    own = -1 / s
    return total - order * math.atan2(own.imag, own.real)


def evaluated_phase(F: Callable[[np.ndarray], np.ndarray], s: complex, order: int,
                    radius: float,
                    points: int = 64, reference: float = 1.0) -> float:
    """Route 2: the phase at ``s`` from values of ``F`` on a circle around it.

    ``G(p) = F(p) (p - s)^m`` is analytic in the disc of radius ``radius``
    (no other singularity inside), so ``G(s)`` is its mean over the circle
    (the trapezoidal rule, exact to ``(radius/d)^points`` with ``d`` the
    distance to the nearest other singularity).

    Parameters
    ----------
    F : callable
        ``F(p)`` for an array of complex points.
    s : complex
        The singularity.
    order : int
        Its order ``m``.
    radius : float
        Radius of the circle (well inside the distance to the others).
    points : int
        Points on the circle.
    reference : float
        The phase is that of ``G(s)/reference`` (``S_theta``).

    Returns
    -------
    float
        Radians, in ``(-pi, pi]``.
    """
    theta = np.exp(2j * np.pi * (np.arange(points) + 0.5) / points)
    h = radius * theta
    G = np.mean(np.asarray(F(s + h), dtype=complex) * h**order) / reference
    return float(np.angle(G))


# ---------------------------------------------------------------------------
# which mode a zero belongs to

def _collect_origins(model: BoosterModel) -> tuple[np.ndarray, list[frozenset]]:
    """Zeros of (RF)_b at the end of the successive locus, with their origins."""
    steps = model.locus()
    SR = float(model.constant("SR_rd"))
    rate = -1 / SR if SR > 0 else None
    labels: list[frozenset] | None = None
    ends: np.ndarray = np.zeros(0, complex)
    for st in steps:
        branches = st.branches
        if labels is None:  # first step: the rigid body's zeros
            prev_labels = []
            for b in branches:
                if b.start_kind != "previous zero":
                    continue
                near_rate = (rate is not None and
                             abs(b.start - rate) <= 1e-9 * abs(rate))
                prev_labels.append(frozenset(
                    {"rate gyro" if near_rate else "tail-wags-dog"}))
        else:
            prev_labels = labels
        lab: list[frozenset] = []
        k = 0
        for b in branches:
            if b.start_kind == "previous zero":
                lab.append(prev_labels[k] if k < len(prev_labels)
                           else frozenset())
                k += 1
            elif b.start_kind.startswith("mode"):
                lab.append(frozenset({f"mode {st.mode}"}))
            else:
                lab.append(frozenset({"infinity"}))
        lab = _merge_met(branches, lab)
        keep = [i for i, b in enumerate(branches) if b.end is not None]
        labels = [lab[i] for i in keep]
        ends = np.array([branches[i].end for i in keep], dtype=complex)
    return ends, labels or []


def _merge_met(branches, labels: list[frozenset]) -> list[frozenset]:
    """Unite the origins of branches of different origin that met."""
    labels = list(labels)
    idx = [i for i, b in enumerate(branches) if not b.fixed]
    paths = {i: np.asarray(branches[i].path, dtype=complex) for i in idx}
    changed = True
    while changed:
        changed = False
        for a in idx:
            for b in idx:
                if b <= a or labels[a] == labels[b]:
                    continue
                pa, pb = paths[a], paths[b]
                ok = np.isfinite(pa) & np.isfinite(pb)
                if not ok.any():
                    continue
                scale = np.maximum(np.abs(pa[ok]), np.abs(pb[ok]))
                scale = np.where(scale > 0, scale, 1.0)
                if np.min(np.abs(pa[ok] - pb[ok]) / scale) < MEET_RTOL:
                    union = labels[a] | labels[b]
                    labels[a] = labels[b] = union
                    changed = True
    return labels


def zero_origins(model: BoosterModel, zeros: Sequence[complex]
                 ) -> list[tuple[str, ...]]:
    """The origin of each zero of ``(RF)_b`` along the successive root locus.

    Parameters
    ----------
    model : BoosterModel
        One vehicle, simplified or approximate level.
    zeros : sequence of complex
        Its zeros (:meth:`BoosterModel.zeros`).

    Returns
    -------
    list of tuple of str
        Per zero, sorted origins: ``"mode j"``, ``"tail-wags-dog"``,
        ``"rate gyro"``, ``"infinity"``; two or more where branches of
        different origin met on the way (the continuation cannot tell which
        is which); empty where no branch end matches the zero.
    """
    z = np.asarray(zeros, dtype=complex)
    if len(z) == 0:
        return []
    if model.n_modes == 0:
        SR = float(model.constant("SR_rd"))
        return [("rate gyro",) if SR > 0 and abs(x + 1 / SR) <= 1e-9 / SR
                else ("tail-wags-dog",) for x in z]
    ends, labels = _collect_origins(model)
    out: list[tuple[str, ...]] = [() for _ in z]
    if len(ends) == 0:
        return out
    cost = np.abs(z[:, None] - ends[None, :])
    rows, cols = pair_up(cost)
    for r, c in zip(rows, cols, strict=True):
        if cost[r, c] <= 1e-6 * max(abs(z[r]), 1.0):
            out[r] = tuple(sorted(labels[c], key=_origin_key))
    return out


def _origin_key(name: str) -> tuple[int, int, str]:
    if name.startswith("mode "):
        return (0, int(name[5:]), name)
    return (1, 0, name)


# ---------------------------------------------------------------------------
# the table of one vehicle

@dataclass
class _Sing:
    location: complex
    order: int
    origin: set
    kinds: set


def _position(s: complex) -> str:
    if s == 0:
        return "origin"
    scale = abs(s)
    if abs(s.imag) <= AXIS_RTOL * scale:
        return "real rhp" if s.real > 0 else "real lhp"
    if abs(s.real) <= AXIS_RTOL * scale:
        return "imaginary" if s.imag > 0 else "negative imaginary"
    return "rhp" if s.real > 0 else "lhp"


def _merge(items: list[_Sing], rtol: float, scale: float
           ) -> tuple[list[_Sing], list[str]]:
    """Merge coincident singularities (orders added; net order 0 dropped).

    Two are one where closer than ``rtol`` times the larger modulus, or than
    ``rtol * scale`` (the reference frequency: near the origin).
    """
    out: list[_Sing] = []
    notes: list[str] = []
    for it in items:
        for o in out:
            d = abs(o.location - it.location)
            if d <= rtol * max(abs(o.location), abs(it.location), scale):
                o.order += it.order
                o.origin |= it.origin
                o.kinds |= it.kinds
                break
        else:
            out.append(_Sing(it.location, it.order, set(it.origin), set(it.kinds)))
    kept = []
    for o in out:
        if o.order == 0:
            notes.append(f"a pole and a zero coincide at {_fmt(o.location)} "
                         f"({', '.join(sorted(o.origin))}): they cancel")
        else:
            kept.append(o)
    return kept, notes


def _fmt(z: complex) -> str:
    return f"{z.real:.6g}{z.imag:+.6g}j"


def singularity_phases(model: BoosterModel | Mapping[str, float], *,
                       labels: bool = True, upper_only: bool = True,
                       merge_rtol: float = MERGE_RTOL, points: int = 64
                       ) -> Table1:
    """The phase of ``(RF)_b[delta; delta_c'']/(1 + (SR)_rd p)`` at each singularity.

    Table 1 of the report, for any vehicle: the rigid-body poles at 0, each
    bending mode's poles, each zero, and (``lambda_rg != lambda_ig``) the pole
    ``-1/(SR)_rd`` of the divisor, each with its phase in degrees of lag as
    the module docstring defines it (the root-locus angle criterion: the phase
    of the function with the singularity's own factor ``(p - s)^m`` removed,
    evaluated at it, relative to the sign of ``S_theta``), computed by two
    routes (the factorization and the function's values around it).

    Parameters
    ----------
    model : BoosterModel or mapping
        One vehicle at the simplified or approximate level (a value dict is
        taken at the simplified level).
    labels : bool
        Find which mode each zero belongs to from the successive root locus
        (default); False skips the locus (``origin`` of a zero empty).
    upper_only : bool
        Only the closed upper half plane, as Table 1 (default); False gives
        every singularity.
    merge_rtol : float
        Singularities closer than this (relative to the larger modulus, or
        to the reference frequency near the origin) are merged into one of the
        summed order; a pole and a zero that merge to order 0 cancel (named
        in ``warnings``). ``1 + (SR)_rd p`` cancels the zero at ``-1/(SR)_rd``
        within the same tolerance.
    points : int
        Points on the circle of route 2.

    Returns
    -------
    Table1
        Entries sorted by (imag, real); :meth:`Table1.to_json` is strict JSON.
        The degenerate cases the locus meets (:class:`ModelWarning`) are in its
        ``warnings``, not issued.

    Raises
    ------
    ValueError
        For the full level or a batch.

    Examples
    --------
    >>> from booster_sym.inputs.vehicle import builtin_vehicle
    >>> t = singularity_phases(BoosterModel(builtin_vehicle()))
    >>> [round(e.lag_deg) for e in t.of_kind("rigid")]
    [0]
    """
    model = as_model(model, what="singularity_phases", single=True,
                     levels=("simplified", "approximate"))
    fig2 = model.fig2(warn=False)
    S_theta = float(fig2.S_theta)
    SR = float(model.constant("SR_rd"))
    n = model.n_modes
    warnings: list[str] = []
    try:
        cases = tuple(c.case for c in model.cases()) if n else ()
    except (TypeError, ValueError, ZeroDivisionError) as exc:
        cases = (None,) * n
        warnings.append(f"cases: the Fig. 5 cases could not be classified ({exc})")

    poles = np.asarray(model.poles(), dtype=complex)
    zeros = np.asarray(model.zeros(), dtype=complex)
    zeros = zeros[np.isfinite(zeros)]
    origins: list[tuple[str, ...]] = [() for _ in zeros]
    if labels:
        with _warnings.catch_warnings(record=True) as caught:
            _warnings.simplefilter("always")
            origins = zero_origins(model, zeros)
        for w in caught:  # the locus's degenerate cases go to the warnings list
            if issubclass(w.category, ModelWarning):
                if str(w.message) not in warnings:
                    warnings.append(str(w.message))
            else:
                _warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)

    items: list[_Sing] = [_Sing(0j, 2, {"rigid body"}, {"rigid"})]
    for i in range(1, n + 1):
        pair = poles[2 * i:2 * i + 2]
        if not np.all(np.isfinite(pair)):
            warnings.append(f"modes[{i}]: its poles are not finite (a_bar_{i} = 0?): "
                            "left out, and the other phases miss their factor")
            continue
        for p in pair:
            items.append(_Sing(complex(p), 1, {f"mode {i}"}, {"pole"}))
    zero_items = [_Sing(complex(z), -1, set(o), {"zero"})
                  for z, o in zip(zeros, origins, strict=True)]
    removed: list[complex] = []
    if SR > 0:
        rate = -1 / SR
        k = (int(np.argmin(np.abs(zeros - rate))) if len(zeros) else -1)
        if k >= 0 and abs(zeros[k] - rate) <= merge_rtol * abs(rate):
            zero_items.pop(k)
            removed.append(rate)
        else:
            items.append(_Sing(complex(rate), 1, {"rate gyro"}, {"rate pole"}))
    sings, notes = _merge(items + zero_items, merge_rtol,
                          float(model.reference_frequency()))
    warnings += notes

    reference_ok = math.isfinite(S_theta) and S_theta != 0
    if not reference_ok:
        warnings.append("S_theta: S_b[delta; theta''] is 0 or not finite: the "
                        "phase relative to its sign does not exist (lag_deg null)")
    origin_cluster = [o for o in sings if o.location == 0]
    if origin_cluster and origin_cluster[0].kinds != {"rigid"}:
        warnings.append("p = 0: more than the rigid-body double pole is there; "
                        "route 1 takes the low-frequency gain as S_theta")

    def F(p):
        p = np.asarray(p, dtype=complex)
        return model(p) / (1 + SR * p)

    entries = []
    for k, s in enumerate(sings):
        loc = s.location
        if upper_only and loc.imag < 0:
            continue
        others = [(o.location, o.order) for j, o in enumerate(sings) if j != k]
        dist = [abs(loc - t) for t, _ in others] + [abs(loc - r) for r in removed]
        d = min(dist, default=max(abs(loc), model.reference_frequency()))
        lag = check = None
        if reference_ok:
            lag = lag_degrees(factorization_phase(loc, s.order, others))
            check = lag_degrees(evaluated_phase(F, loc, s.order, 0.25 * d,
                                                points, S_theta))
        kind = ("rigid" if "rigid" in s.kinds else "pole" if "pole" in s.kinds
                else "rate pole" if s.order > 0 else "zero")
        modes = sorted(int(x[5:]) for x in s.origin if x.startswith("mode "))
        other = [x for x in s.origin if not x.startswith("mode ")]
        mode = modes[0] if len(modes) == 1 and not other else None
        note = []
        if len(s.kinds) > 1 or abs(s.order) > (2 if kind == "rigid" else 1):
            note.append(f"merged: order {s.order} from {', '.join(sorted(s.kinds))}")
        if kind == "zero" and len(s.origin) > 1:
            note.append("locus branches of different origin met: "
                        + " or ".join(sorted(s.origin, key=_origin_key)))
        entries.append(SingularityPhase(
            kind, complex(loc), int(s.order), mode,
            tuple(sorted(s.origin, key=_origin_key)), _position(complex(loc)),
            lag, check, cases[mode - 1] if mode is not None and cases else None,
            "; ".join(note)))
    entries.sort(key=lambda e: (round(e.location.imag, 12), e.location.real))
    return Table1(tuple(entries), S_theta, SR, n, model.level, cases,
                  tuple(warnings))


# ---------------------------------------------------------------------------
# one mode in the paper's columns

def paper_columns(table: Table1) -> dict[str, Any]:
    """One vehicle's entries in the columns of the printed Table 1.

    The zeros (upper half plane) are put in the paper's two zero columns by
    where they lie: two on the imaginary axis -> higher and lower frequency;
    a complex pair -> RHP and LHP; a real pair ``+-r`` with one imaginary
    zero -> the real pair ("zeros on real axis", lags of ``-r`` then ``+r``)
    and the lower one.

    Parameters
    ----------
    table : Table1
        From :func:`singularity_phases`.

    Returns
    -------
    dict
        ``rigid`` and ``pole`` (lists of lags), ``configuration``
        (``"imaginary"``, ``"complex"``, ``"real"`` or ``"other"``),
        ``higher`` and ``lower`` (a lag, or for ``higher`` of a real pair a
        ``(lag at -r, lag at +r)`` tuple; None for ``"other"``), and
        ``zeros`` (the zero entries).
    """
    zs = [e for e in table.entries if e.kind == "zero"]
    out: dict[str, Any] = {
        "rigid": [e.lag_deg for e in table.entries if e.kind == "rigid"],
        "pole": [e.lag_deg for e in table.entries if e.kind == "pole"],
        "zeros": zs, "configuration": "other", "higher": None, "lower": None}
    pos = sorted(e.position for e in zs)
    if pos == ["imaginary", "imaginary"]:
        lo, hi = sorted(zs, key=lambda e: e.location.imag)
        out.update(configuration="imaginary", higher=hi.lag_deg, lower=lo.lag_deg)
    elif pos == ["lhp", "rhp"]:
        r = next(e for e in zs if e.position == "rhp")
        L = next(e for e in zs if e.position == "lhp")
        out.update(configuration="complex", higher=r.lag_deg, lower=L.lag_deg)
    elif pos == ["imaginary", "real lhp", "real rhp"]:
        neg = next(e for e in zs if e.position == "real lhp")
        posr = next(e for e in zs if e.position == "real rhp")
        im = next(e for e in zs if e.position == "imaginary")
        out.update(configuration="real", higher=(neg.lag_deg, posr.lag_deg),
                   lower=im.lag_deg)
    return out


def matches_alternative(observed: Any, cell: tuple, tol: float = 1e-6) -> bool:
    """Whether an observed lag (or real pair of lags) fits one printed cell.

    Parameters
    ----------
    observed : float or tuple of float
        A lag in ``[0, 360)``, or the two lags of a real pair.
    cell : tuple
        ``("value", v)``, ``("pair", a, b)`` or ``("range", a, b)`` (as in
        :data:`PRINTED_TABLE_1`); a range is closed, compared modulo 360.
    tol : float
        Degrees.

    Returns
    -------
    bool
    """
    def close(a: float, b: float) -> bool:
        d = abs(a - b) % 360.0
        return min(d, 360.0 - d) <= tol

    if observed is None:
        return False
    if cell[0] == "pair":
        if not isinstance(observed, tuple) or len(observed) != 2:
            return False
        a, b = observed
        return ((close(a, cell[1]) and close(b, cell[2]))
                or (close(a, cell[2]) and close(b, cell[1])))
    if isinstance(observed, tuple):
        return False
    if cell[0] == "value":
        return close(observed, cell[1])
    lo, hi = min(cell[1], cell[2]), max(cell[1], cell[2])
    return any(lo - tol <= observed + k * 360.0 <= hi + tol for k in (-1, 0, 1))


def matches_row(columns: Mapping[str, Any], case: int,
                table: Mapping[int, Mapping[str, Any]] | None = None,
                tol: float = 1e-6) -> dict[str, bool]:
    """Compare one vehicle's columns (:func:`paper_columns`) with a Table 1 row.

    Parameters
    ----------
    columns : mapping
        From :func:`paper_columns` (one bending mode).
    case : int
        The Fig. 5 case of the mode (1-4).
    table : mapping, optional
        :data:`PRINTED_TABLE_1` (default) or :data:`CORRECTED_TABLE_1`.
    tol : float
        Degrees.

    Returns
    -------
    dict of str to bool
        ``rigid``, ``pole`` and ``zeros`` (the higher and lower zeros fit one
        printed alternative together).
    """
    row = (PRINTED_TABLE_1 if table is None else table)[case]

    def close(a: float, b: float) -> bool:
        d = abs(a - b) % 360.0
        return min(d, 360.0 - d) <= tol

    return {
        "rigid": bool(columns["rigid"]) and all(
            close(x, row["rigid"]) for x in columns["rigid"]),
        "pole": bool(columns["pole"]) and all(
            close(x, row["pole"]) for x in columns["pole"]),
        "zeros": any(matches_alternative(columns["higher"], hi, tol)
                     and matches_alternative(columns["lower"], lo, tol)
                     for hi, lo in row["zeros"]),
    }
