# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Table 1 regenerated
#
# Hofmann & Kezer (1962), Table 1: "the phase (or range of phase) of
# `(RF)_b[delta; delta_c'']/[1 + p(SR)_rd]` evaluated at its singularities in
# the upper half of the complex plane", in degrees of lag, for the cases of
# Fig. 5(a-g) (one bending mode, `lambda_G = lambda_rg = lambda_ig`).
#
# This script samples each case's region of parameter space with random
# vehicles built from the built-in example (`builtin_vehicle()`, one mode, no
# damping; the mode shape, the gimbal slope, the sensed slope `lambda_G`,
# the resonance `omega_1 sqrt(a_bar_1)` against `omega_z1` and `omega_z0`, and
# `(SR)_rd` drawn at random), computes the phases with
# `booster_sym.numeric.phases.singularity_phases` (two routes, which must agree),
# puts them in the printed table's columns and compares them with the hand
# transcription `PRINTED_TABLE_1`; then the same with two modes. It writes
# `derivations/table1.md`.
#
# Run from the repository root: `python -m derivations.table1 [--samples N]
# [--two-mode-samples M] [--seed S] [--out PATH]` or `python
# derivations/table1.py`. Every claim is checked; a failed check exits
# non-zero.

# %%
"""Regenerate Table 1 of Hofmann & Kezer by sampling the Fig. 5 regions.

Run ``python -m derivations.table1 [--samples N] [--out PATH]``.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a file: the repository root on the path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from booster_sym.inputs.vehicle import builtin_vehicle  # noqa: E402
from booster_sym.numeric.model import BoosterModel  # noqa: E402
from booster_sym.numeric.phases import (  # noqa: E402
    CORRECTED_TABLE_1,
    PRINTED_TABLE_1,
    TABLE_1_ERRATA,
    TABLE_1_SOURCE,
    Table1,
    matches_row,
    paper_columns,
    singularity_phases,
)
from booster_sym.paper.check import load_errata  # noqa: E402

__all__ = ["Region", "REGIONS", "base_values", "draw_shape", "band_interval",
           "set_resonance", "sample_mode", "sample_vehicle",
           "sample_two_modes", "Sample", "MODE_ZERO_LAG",
           "mode_zeros_as_one_mode", "regenerate", "regenerate_two_modes",
           "gain_sweep", "render", "main"]

OUT = Path(__file__).resolve().parent / "table1.md"
"""Where the page goes by default."""

TOL = 1e-6
"""Degrees: the two routes must agree to this; a value this close is printed."""


@dataclass(frozen=True)
class Region:
    """One region of parameter space of Fig. 5 (one mode).

    Attributes
    ----------
    name : str
        Key (``"1"``, ``"3f"`` ...).
    case : int
        The Fig. 5 case (Table 1 row).
    sign : int
        Sign of ``lambda_G/phi_g``.
    band : str
        Where the resonance ``omega sqrt(a_bar)`` lies: ``"below"``
        ``omega_zi``, ``"between"`` ``omega_zi`` and ``omega_z0``, or
        ``"above"`` ``omega_z0`` (always ``omega_zi < omega_z0``, the paper's
        inequality).
    figure : str
        The panel of Fig. 5.
    """

    name: str
    case: int
    sign: int
    band: str
    figure: str


REGIONS: dict[str, Region] = {r.name: r for r in (
    Region("1", 1, -1, "below", "5(a)"),
    Region("2", 2, +1, "below", "5(b)"),
    Region("3", 3, -1, "between", "5(c), 5(e)"),
    Region("3f", 3, -1, "above", "5(f): omega_1 sqrt(a_1) > omega_z0"),
    Region("4", 4, +1, "above", "5(d)"),
    Region("4g", 4, +1, "between", "5(g): omega_1 sqrt(a_1) < omega_z0"),
)}
"""The regions swept: the four cases of Fig. 5(a-d) and the variations (f), (g)
((e) is case 3's three zero configurations, met along the gain)."""


def base_values(n_modes: int = 1) -> dict[str, float]:
    """The built-in example's values with its first ``n_modes`` modes.

    Parameters
    ----------
    n_modes : int

    Returns
    -------
    dict of str to float
    """
    v = builtin_vehicle().values()
    keep = {f"_{i}" for i in range(1, n_modes + 1)}
    out = {}
    for k, x in v.items():
        tail = "_" + k.rsplit("_", 1)[-1] if k.rsplit("_", 1)[-1].isdigit() else ""
        if not tail or tail in keep:
            out[k] = float(x)
    return out


def _log_uniform(rng: np.random.Generator, lo: float, hi: float) -> float:
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def draw_shape(rng: np.random.Generator, values: dict[str, float], i: int,
               sign: int, lam: tuple[float, float] = (1e-4, 10.0),
               tries: int = 200) -> tuple[float, float] | None:
    """Draw mode ``i``'s shape and sensed slope (in place); its ``omega_zi``.

    ``phi_g`` in [0.8, 3] with a random overall sign of the mode shape,
    ``lambda_g/phi_g`` in -[0.12, 1.5] (the tail of a free-free beam; below
    0.1 ``omega_zi`` exceeds ``omega_z0``), ``lambda_rg = lambda_ig =
    lambda_G`` of the given sign relative to ``phi_g``, log-uniform in
    magnitude over ``lam`` (1/m), no damping. A draw is kept where
    ``omega_zi`` is real and at least 3 % below ``omega_z0`` (the paper's
    inequality).

    Parameters
    ----------
    rng : numpy.random.Generator
    values : dict
        Vehicle values (changed in place).
    i : int
        Mode number.
    sign : int
        Sign of ``lambda_G/phi_g``.
    lam : tuple of float
        Range of ``|lambda_G|``.
    tries : int

    Returns
    -------
    tuple of float or None
        ``(omega_zi, omega_z0)``, rad/s; None if no draw met the constraints.
    """
    for _ in range(tries):
        shape = rng.choice([-1.0, 1.0])
        phi = shape * rng.uniform(0.8, 3.0)
        lam_g = -phi * _log_uniform(rng, 0.12, 1.5)
        lam_G = sign * np.sign(phi) * _log_uniform(rng, *lam)
        values.update({f"phi_g_{i}": phi, f"lambda_g_{i}": lam_g,
                       f"lambda_rg_{i}": lam_G, f"lambda_ig_{i}": lam_G,
                       f"zeta_{i}": 0.0, f"omega_{i}": 100.0})
        f = BoosterModel.from_values(values).fig2(warn=False)
        wz_sq = f.modes[i - 1].omega_z_sq
        if wz_sq is None or not math.isfinite(wz_sq) or wz_sq <= 0:
            continue
        wz, wz0 = math.sqrt(wz_sq), math.sqrt(f.omega_z0_sq)
        if wz0 >= 1.03 * wz:
            return wz, wz0
    return None


def band_interval(band: str, wz: float, wz0: float) -> tuple[float, float]:
    """The resonances ``omega sqrt(a_bar)`` of a band, rad/s.

    Parameters
    ----------
    band : {"below", "between", "above"}
        Below ``omega_zi``, between ``omega_zi`` and ``omega_z0``, above
        ``omega_z0`` (1-3 % margins).
    wz, wz0 : float
        ``omega_zi`` and ``omega_z0``.

    Returns
    -------
    tuple of float
        ``(lo, hi)``.
    """
    if band == "below":
        return 0.05 * wz, 0.97 * wz
    if band == "between":
        return 1.01 * wz, wz0 / 1.01
    return 1.03 * wz0, 4.0 * wz0


def set_resonance(values: dict[str, float], i: int, wp: float) -> bool:
    """Set ``omega_i`` so that mode ``i``'s resonance is ``wp`` (in place).

    ``omega_i^2 a_bar_i = omega_i^2 - T phi_gi lambda_gi/m``.

    Parameters
    ----------
    values : dict
    i : int
    wp : float
        ``omega_i sqrt(a_bar_i)``, rad/s.

    Returns
    -------
    bool
        False where no real ``omega_i`` gives it.
    """
    T, m = values["T"], values["m"]
    omega_sq = wp * wp + T * values[f"phi_g_{i}"] * values[f"lambda_g_{i}"] / m
    if omega_sq <= 0:
        return False
    values[f"omega_{i}"] = math.sqrt(omega_sq)
    return True


def sample_mode(rng: np.random.Generator, values: dict[str, float], i: int,
                sign: int, band: str, lam: tuple[float, float] = (1e-4, 10.0),
                tries: int = 200) -> bool:
    """Draw mode ``i`` of ``values`` (in place) in one Fig. 5 region.

    The shape as :func:`draw_shape`, the resonance ``omega_i sqrt(a_bar_i)``
    log-uniform in the band (:func:`band_interval`).

    Parameters
    ----------
    rng : numpy.random.Generator
    values : dict
        Vehicle values (changed in place).
    i : int
        Mode number.
    sign : int
        Sign of ``lambda_G/phi_g``.
    band : {"below", "between", "above"}
    lam : tuple of float
        Range of ``|lambda_G|``.
    tries : int

    Returns
    -------
    bool
        False if no draw met the constraints.
    """
    for _ in range(tries):
        got = draw_shape(rng, values, i, sign, lam)
        if got is None:
            return False
        lo, hi = band_interval(band, *got)
        if set_resonance(values, i, _log_uniform(rng, lo, hi)):
            return True
    return False


def sample_vehicle(rng: np.random.Generator, region: Region) -> dict[str, float]:
    """A random one-mode vehicle of one region (and a random ``(SR)_rd``).

    Parameters
    ----------
    rng : numpy.random.Generator
    region : Region

    Returns
    -------
    dict of str to float
    """
    v = base_values(1)
    v["SR_rd"] = _log_uniform(rng, 0.05, 2.0)
    if not sample_mode(rng, v, 1, region.sign, region.band):
        raise RuntimeError(f"no vehicle found in region {region.name}")
    return v


@dataclass(frozen=True)
class Sample:
    """One vehicle's phases.

    Attributes
    ----------
    values : dict
        The vehicle.
    table : Table1
        Its phases.
    columns : dict
        In the printed table's columns (:func:`paper_columns`; one mode).
    """

    values: dict
    table: Table1
    columns: dict


def _sample(values: dict[str, float], labels: bool = False) -> Sample:
    t = singularity_phases(BoosterModel.from_values(values), labels=labels)
    return Sample(values, t, paper_columns(t) if t.n_modes == 1 else {})


def regenerate(samples: int = 150, seed: int = 1962,
               regions: Iterable[str] | None = None) -> dict[str, list[Sample]]:
    """The one-mode sweep: ``samples`` random vehicles per region.

    Parameters
    ----------
    samples : int
    seed : int
    regions : iterable of str, optional
        Keys of :data:`REGIONS` (default all).

    Returns
    -------
    dict of str to list of Sample
    """
    rng = np.random.default_rng(seed)
    out: dict[str, list[Sample]] = {}
    for name in (regions or REGIONS):
        region = REGIONS[name]
        out[name] = [_sample(sample_vehicle(rng, region)) for _ in range(samples)]
    return out


def gain_sweep(region: Region, gains: Sequence[float], seed: int = 5) -> list[Sample]:
    """One vehicle of a region with ``|lambda_G|`` swept over ``gains``.

    Parameters
    ----------
    region : Region
    gains : sequence of float
        ``|lambda_G|``, 1/m.
    seed : int

    Returns
    -------
    list of Sample
        With zero origins from the successive locus.
    """
    rng = np.random.default_rng(seed)
    v = base_values(1)
    if not sample_mode(rng, v, 1, region.sign, region.band, lam=(0.01, 0.011)):
        raise RuntimeError(region.name)
    out = []
    for g in gains:
        lam = math.copysign(g, v["lambda_rg_1"])
        out.append(_sample(dict(v, lambda_rg_1=lam, lambda_ig_1=lam), labels=True))
    return out


def sample_two_modes(rng: np.random.Generator, cases: tuple[int, int],
                     tries: int = 2000) -> dict[str, float]:
    """A random two-mode vehicle whose modes fall in the given Fig. 5 cases.

    Each mode's shape is drawn as :func:`draw_shape`, its band at random among
    its case's regions (cases 3 and 4: between ``omega_zi`` and ``omega_z0``
    or above ``omega_z0``), and the two resonances in those bands with mode 1
    at least 5 % below mode 2.

    Parameters
    ----------
    rng : numpy.random.Generator
    cases : tuple of int
        Cases of modes 1 and 2.
    tries : int

    Returns
    -------
    dict of str to float
    """
    bands = {1: ["below"], 2: ["below"], 3: ["between", "above"],
             4: ["between", "above"]}
    signs = {1: -1, 2: +1, 3: -1, 4: +1}
    for _ in range(tries):
        v = base_values(2)
        v["SR_rd"] = _log_uniform(rng, 0.05, 2.0)
        got = [draw_shape(rng, v, i, signs[c]) for i, c in enumerate(cases, 1)]
        if None in got:
            continue
        (lo1, hi1), (lo2, hi2) = (band_interval(str(rng.choice(bands[c])), *g)
                                  for c, g in zip(cases, got, strict=True))
        hi1 = min(hi1, hi2 / 1.05)
        if hi1 <= lo1:
            continue
        w1 = _log_uniform(rng, lo1, hi1)
        lo2 = max(lo2, 1.05 * w1)
        if hi2 <= lo2:
            continue
        w2 = _log_uniform(rng, lo2, hi2)
        if not (set_resonance(v, 1, w1) and set_resonance(v, 2, w2)):
            continue
        if tuple(c.case for c in BoosterModel.from_values(v).cases()) == tuple(cases):
            return v
    raise RuntimeError(f"no two-mode vehicle for cases {cases}")


def regenerate_two_modes(samples: int = 25, seed: int = 2) -> dict[tuple, list[Sample]]:
    """The two-mode sweep: ``samples`` vehicles per pair of cases.

    Parameters
    ----------
    samples : int
    seed : int

    Returns
    -------
    dict of tuple to list of Sample
        Keyed by ``(case of mode 1, case of mode 2)``; zero origins from the
        successive locus.
    """
    rng = np.random.default_rng(seed)
    out = {}
    for c1 in (1, 2, 3, 4):
        for c2 in (1, 2, 3, 4):
            out[(c1, c2)] = [_sample(sample_two_modes(rng, (c1, c2)), labels=True)
                             for _ in range(samples)]
    return out


# %% [markdown]
# ## Summaries and the page

# %%
def _deg(x: float) -> str:
    r = round(x)
    return f"{r:d}°" if abs(x - r) <= TOL else f"{x:.1f}°"


def _summary(values: Sequence[float]) -> str:
    vals = [float(x) for x in values]
    if not vals:
        return "—"
    distinct: list[float] = []
    for x in sorted(vals):
        if not distinct or abs(x - distinct[-1]) > TOL:
            distinct.append(x)
    if len(distinct) <= 3 and all(abs(x - round(x)) <= TOL for x in distinct):
        return " / ".join(_deg(x) for x in distinct)
    signed = [(x + 180.0) % 360.0 - 180.0 for x in vals]  # a range across 0°
    if max(signed) - min(signed) < max(vals) - min(vals):
        vals = signed
    return f"{_deg(min(vals))} to {_deg(max(vals))}"


_CONFIG = {"imaginary": "imaginary axis", "complex": "complex pair",
           "real": "real pair + imaginary", "other": "other"}


def _cells(group: Sequence[Sample]) -> dict[str, str]:
    by: dict[str, list[Sample]] = defaultdict(list)
    for s in group:
        by[s.columns["configuration"]].append(s)
    higher, lower = [], []
    for conf in ("imaginary", "real", "complex", "other"):
        ss = by.get(conf, [])
        if not ss:
            continue
        tag = f"({_CONFIG[conf]}, {len(ss)})"
        if conf == "real":
            neg = _summary([s.columns["higher"][0] for s in ss])
            pos = _summary([s.columns["higher"][1] for s in ss])
            higher.append(f"{neg} at -r and {pos} at +r {tag}")
        elif conf == "other":
            higher.append(f"? {tag}")
        else:
            higher.append(f"{_summary([s.columns['higher'] for s in ss])} {tag}")
        if conf != "other":
            lower.append(f"{_summary([s.columns['lower'] for s in ss])} {tag}")
    return {"rigid": _summary([x for s in group for x in s.columns["rigid"]]),
            "pole": _summary([x for s in group for x in s.columns["pole"]]),
            "higher": "; ".join(higher), "lower": "; ".join(lower)}


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def render(one: dict[str, list[Sample]], two: dict[tuple, list[Sample]],
           sweeps: dict[str, list[Sample]], samples: int, two_samples: int,
           seed: int) -> str:
    """The page ``derivations/table1.md``.

    Parameters
    ----------
    one : dict
        From :func:`regenerate`.
    two : dict
        From :func:`regenerate_two_modes`.
    sweeps : dict
        Region name -> :func:`gain_sweep`.
    samples, two_samples, seed : int
        As run (named on the page).

    Returns
    -------
    str
    """
    errata = {e.id: e for e in load_errata()}
    L: list[str] = [
        "# Table 1 regenerated",
        "",
        "Generated by `python -m derivations.table1` "
        f"(`--samples {samples} --two-mode-samples {two_samples} --seed {seed}`); "
        "do not edit by hand.",
        "",
        f"Source of the printed values: {TABLE_1_SOURCE}.",
        "",
        "**The phase at a singularity** `s` of order `m` (pole `m > 0`, zero "
        "`m < 0`) of `F = (RF)_b[delta; delta_c'']/(1 + (SR)_rd p)` is "
        "`arg lim F(p) (p - s)^m / S_theta`, the root-locus angle criterion at "
        "`s` relative to the sign of `S_theta`; the table gives "
        "`lag = -phase` in `[0, 360)` "
        "(`booster_sym.numeric.phases`, whose docstring says why this reading and "
        "what the others would give). Every value is computed twice, from the "
        "factorization (sum of angles) and from `F` itself on a small circle "
        "around `s`; the largest disagreement over every vehicle below is "
        f"{_max_discrepancy(one, two):.1e} deg.",
        "",
        "## One mode",
        "",
        f"{samples} random vehicles per region, built from the built-in example "
        "with one mode and no damping: mode shape `phi_g` in [0.8, 3] (random "
        "sign), `lambda_g/phi_g` in -[0.12, 1.5], `lambda_rg = lambda_ig = "
        "lambda_G` of the case's sign against `phi_g` and log-uniform magnitude "
        "in [1e-4, 10] 1/m, the resonance `omega_1 sqrt(a_1)` log-uniform in "
        "the region's band against `omega_z1 < omega_z0` (the paper's "
        "inequality), `(SR)_rd` log-uniform in [0.05, 2] s. A regenerated cell "
        "lists each zero configuration met, with the number of vehicles: two "
        "zeros on the imaginary axis (higher, lower frequency), a complex pair "
        "(RHP, LHP) or a real pair `+-r` with one imaginary zero (the real pair, "
        "the imaginary one). Printed ranges run as the gain grows.",
        "",
        "| case | region (Fig. 5) | | rigid-body poles | poles of the mode "
        "| higher frequency or RHP zeros, or zeros on real axis "
        "| lower frequency or LHP zeros | vehicles fitting the row |",
        "|---|---|---|---|---|---|---|---|",
    ]
    verdicts = {}
    for name, group in one.items():
        region = REGIONS[name]
        row = PRINTED_TABLE_1[region.case]
        cells = _cells(group)
        fit = sum(all(matches_row(s.columns, region.case).values()) for s in group)
        fit_c = sum(all(matches_row(s.columns, region.case, CORRECTED_TABLE_1).values())
                    for s in group)
        verdicts[name] = (fit, fit_c, len(group))
        band = {"below": "< omega_z1", "between": "omega_z1 .. omega_z0",
                "above": "> omega_z0"}[region.band]
        cond = (f"lambda_G/phi_g {row['slope_ratio']}, omega sqrt(a) {band}")
        L.append(f"| {region.case} | {_md(region.figure)}; {_md(cond)} | printed | "
                 + " | ".join(_md(c) for c in row["printed"]) + " | |")
        L.append(f"| | | regenerated | {_md(cells['rigid'])} | {_md(cells['pole'])} | "
                 f"{_md(cells['higher'])} | {_md(cells['lower'])} | "
                 f"print {fit}/{len(group)}, corrected {fit_c}/{len(group)} |")
    L += ["", "### Disagreements with the print", ""]
    for eid, what in TABLE_1_ERRATA.items():
        e = errata[eid]
        L.append(f"- `{eid}` ({e.kind}): {what}. Check: {e.check}.")
    L += ["", "Every vehicle fits the corrected table (`CORRECTED_TABLE_1`); those "
          "that miss the printed one are exactly the case-3 vehicles with a "
          "complex pair of zeros: in Fig. 5(c, e) at the LHP zero, in Fig. 5(f) "
          "at the LHP or the RHP zero. With damping or `lambda_rg != "
          "lambda_ig` (not the table's situation) the values move off these "
          "multiples of 90°; `singularity_phases` gives them for any vehicle."]
    L += ["", "### Along the gain (Fig. 5(e) and the variations)", "",
          "One vehicle per region, `|lambda_G|` swept (1/m); `origin` is the "
          "locus branch each upper zero ends (`mode 1`: from the mode's pole, "
          "`twd`: from the rigid body's tail-wags-dog pair `+-j omega_z0`; "
          "`met`: the two branches met, so which is which is not defined).", ""]
    for name, rows in sweeps.items():
        region = REGIONS[name]
        t0 = rows[0].table
        f = BoosterModel.from_values(rows[0].values).fig2(warn=False)
        L.append(f"**Region {name}** ({_md(region.figure)}): "
                 f"omega_z0 = {math.sqrt(f.omega_z0_sq):.2f}, omega_z1 = "
                 f"{math.sqrt(f.modes[0].omega_z_sq):.2f}, omega_1 sqrt(a_1) = "
                 f"{f.modes[0].resonance:.2f} rad/s; pole lag "
                 f"{_summary([e.lag_deg for e in t0.of_kind('pole')])}.")
        L += ["", "| abs(lambda_G) | configuration | upper zeros: location (rad/s), "
              "lag, origin |", "|---|---|---|"]
        for s in rows:
            zs = "; ".join(
                f"{_loc(e.location)}: {_deg(e.lag_deg)}, {_origin(e.origin)}"
                for e in s.table.of_kind("zero"))
            L.append(f"| {abs(s.values['lambda_rg_1']):.3g} | "
                     f"{_CONFIG[s.columns['configuration']]} | {_md(zs)} |")
        L.append("")
    L += _two_mode_section(two)
    return "\n".join(L).rstrip() + "\n"


def _loc(z: complex) -> str:
    if z.real == 0:
        return f"{z.imag:.2f}j"
    if z.imag == 0:
        return f"{z.real:.2f}"
    return f"{z.real:.2f}{z.imag:+.2f}j"


def _origin(origin: Sequence[str]) -> str:
    short = ["twd" if o == "tail-wags-dog" else o for o in origin]
    return "met: " + " / ".join(short) if len(short) > 1 else (short[0] if short
                                                               else "?")


def _max_discrepancy(one, two) -> float:
    return max((s.table.max_discrepancy_deg() for g in [*one.values(), *two.values()]
                for s in g), default=0.0)


MODE_ZERO_LAG: dict[int, tuple[float, ...]] = {1: (90.0,), 2: (270.0,),
                                               3: (90.0, 270.0), 4: (90.0,)}
"""The lag of the zero of the mode itself on the imaginary axis, one mode
(Table 1: case 1 and 4 'lower' = the mode's zero, case 2 'lower', case 3
either)."""


def mode_zeros_as_one_mode(table: Table1) -> tuple[int, int]:
    """How many of the mode zeros on the imaginary axis keep their one-mode lag.

    Parameters
    ----------
    table : Table1
        With zero origins (``labels=True``).

    Returns
    -------
    tuple of int
        ``(as in one mode, all)``: zeros with one origin ``"mode i"`` on the
        positive imaginary axis, and those whose lag is in
        ``MODE_ZERO_LAG[case of mode i]``.
    """
    ok = total = 0
    for e in table.of_kind("zero"):
        if e.mode is None or e.position != "imaginary" or e.case is None:
            continue
        total += 1
        ok += any(abs(e.lag_deg - v) <= TOL for v in MODE_ZERO_LAG[e.case])
    return ok, total


def _two_mode_section(two: dict[tuple, list[Sample]]) -> list[str]:
    if not two:
        return []
    n = len(next(iter(two.values())))
    L = ["## Two modes", "",
         f"{n} random vehicles per pair of cases, mode 1 the lower resonance, each "
         "mode drawn as above in one of its case's regions (cases 3 and 4: "
         "between omega_zi and omega_z0 or above omega_z0), no damping, "
         "`lambda_rg = lambda_ig` for both. Zeros are grouped by the locus "
         "branch they end (`met`: branches of different origin met); each "
         "cell lists the lags met with the zeros' position (`im` imaginary "
         "axis, `re` real axis, `cx` off the axes) and the number of zeros.",
         "",
         "The paper prints no two-mode table; it says tables like Table 1 can "
         "be built for more modes. What carries over: the lag at each mode's "
         "poles is that case's one-mode value in every vehicle "
         "(Observation 5: the residue of a mode's pole is its own term's), "
         "and the rigid-body poles stay at 0°. And every zero on the imaginary "
         "axis whose locus branch left mode i's pole has the lag of the mode's "
         "zero in the one-mode table (`MODE_ZERO_LAG`: case 1 and 4 90°, case 2 "
         "270°, case 3 90° or 270°); the last column counts those zeros.",
         "",
         "| cases (mode 1, mode 2) | rigid | poles, mode 1 | poles, mode 2 "
         "| zeros, mode 1 | zeros, mode 2 | zeros, tail-wags-dog | zeros, met "
         "| poles as one mode | mode zeros as one mode |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for key, group in two.items():
        cols: dict[str, list] = defaultdict(list)
        rule = 0
        zeros_ok = zeros_all = 0
        for s in group:
            ok_z, n_z = mode_zeros_as_one_mode(s.table)
            zeros_ok += ok_z
            zeros_all += n_z
            t = s.table
            ok = True
            for e in t.entries:
                if e.kind == "rigid":
                    cols["rigid"].append((e.lag_deg, "origin"))
                elif e.kind == "pole":
                    cols[f"pole {e.mode}"].append((e.lag_deg, "im"))
                    want = PRINTED_TABLE_1[key[e.mode - 1]]["pole"]
                    ok &= abs(e.lag_deg - want) <= TOL
                elif e.kind == "zero":
                    pos = ("im" if e.position == "imaginary" else
                           "re" if e.position.startswith("real") else "cx")
                    if len(e.origin) > 1:
                        cols["met"].append((e.lag_deg, pos))
                    elif e.origin == ("tail-wags-dog",):
                        cols["twd"].append((e.lag_deg, pos))
                    elif e.mode is not None:
                        cols[f"zero {e.mode}"].append((e.lag_deg, pos))
            rule += ok
        cells = []
        for c in ("rigid", "pole 1", "pole 2", "zero 1", "zero 2", "twd", "met"):
            items = cols.get(c, [])
            if not items:
                cells.append("—")
                continue
            parts = []
            for pos in ("origin", "im", "re", "cx"):
                vals = [x for x, p in items if p == pos]
                if vals:
                    parts.append(f"{_summary(vals)} ({pos}, {len(vals)})"
                                 if pos != "origin" else _summary(vals))
            cells.append("; ".join(parts))
        L.append(f"| {key[0]}, {key[1]} | " + " | ".join(_md(c) for c in cells)
                 + f" | {rule}/{len(group)} | {zeros_ok}/{zeros_all} |")
    return L


# %% [markdown]
# ## Run: sweep, check, write

# %%
def main(argv: Sequence[str] | None = None) -> int:
    """Sweep the regions, check the claims, write the page.

    Parameters
    ----------
    argv : sequence of str, optional
        Defaults to ``sys.argv[1:]``.

    Returns
    -------
    int
        0; a failed check raises :class:`AssertionError`.
    """
    parser = argparse.ArgumentParser(prog="python -m derivations.table1",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=150,
                        help="vehicles per one-mode region (default 150)")
    parser.add_argument("--two-mode-samples", type=int, default=25,
                        help="vehicles per pair of cases (default 25)")
    parser.add_argument("--seed", type=int, default=1962)
    parser.add_argument("--out", type=Path, default=OUT,
                        help=f"the page (default {OUT.name} beside this script)")
    args, unknown = parser.parse_known_args(argv)
    if unknown and "ipykernel" not in sys.modules:
        parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    from derivations._steps import Checks, heading

    check = Checks("table1")
    heading("One mode: the Fig. 5 regions")
    one = regenerate(args.samples, args.seed)
    for name, group in one.items():
        region = REGIONS[name]
        check(all(s.table.cases == (region.case,) for s in group),
              f"region {name}: every vehicle is case {region.case}")
        check(max(s.table.max_discrepancy_deg() for s in group) <= TOL,
              f"region {name}: the two routes agree within {TOL} deg")
        fits = [matches_row(s.columns, region.case) for s in group]
        check(all(f["rigid"] and f["pole"] for f in fits),
              f"region {name}: rigid-body and bending poles as printed "
              f"({PRINTED_TABLE_1[region.case]['printed'][0]}, "
              f"{PRINTED_TABLE_1[region.case]['printed'][1]})")
        check(all(all(matches_row(s.columns, region.case, CORRECTED_TABLE_1).values())
                  for s in group),
              f"region {name}: every vehicle fits the corrected row")
        miss = [s for s, f in zip(group, fits, strict=True) if not f["zeros"]]
        cplx = [s for s in group if s.columns["configuration"] == "complex"]
        check(region.case == 3 or not cplx,
              f"region {name}: no complex pair outside case 3")
        check([id(s) for s in miss] == [id(s) for s in cplx],
              f"region {name}: the {len(miss)} vehicle(s) that miss the printed "
              "zeros are exactly those with a complex pair")
        if region.case in (1, 2, 4):
            check(not miss, f"region {name}: case {region.case} reproduces the "
                  "printed values")
    heading("Along the gain")
    sweeps = {name: gain_sweep(REGIONS[name], np.geomspace(1e-3, 3.0, 17))
              for name in ("2", "3", "3f", "4g")}
    for name in ("3", "3f"):
        confs = [s.columns["configuration"] for s in sweeps[name]]
        check(confs[0] == "imaginary" and confs[-1] == "imaginary"
              and "complex" in confs,
              f"region {name} along the gain: imaginary, complex pair, imaginary "
              "again (Fig. 5(e)'s three alternatives)")
        lags = [s.columns["higher"] for s in sweeps[name]
                if s.columns["configuration"] == "complex"]
        if name == "3":
            check(all(0 < x < 180 for x in lags),
                  "region 3: the RHP zero's lag is inside (0°, 180°)")
        else:
            check(all(x < 90 or x > 270 for x in lags),
                  "region 3f: the RHP zero's lag is inside (-90°, 90°)")
        check(all(abs((s.columns["lower"] + s.columns["higher"]) % 360 - 180) <= TOL
                  for s in sweeps[name]
                  if s.columns["configuration"] == "complex"),
              f"region {name}: LHP lag = 180° - RHP lag")
    heading("Two modes")
    two = regenerate_two_modes(args.two_mode_samples, args.seed + 1)
    for key, group in two.items():
        check(all(abs(e.lag_deg - PRINTED_TABLE_1[key[e.mode - 1]]["pole"]) <= TOL
                  for s in group for e in s.table.of_kind("pole")),
              f"cases {key}: each mode's poles have its one-mode lag")
        check(all(e.lag_deg == 0.0 for s in group for e in s.table.of_kind("rigid")),
              f"cases {key}: rigid-body poles 0 deg")
        check(max(s.table.max_discrepancy_deg() for s in group) <= TOL,
              f"cases {key}: the two routes agree")
        counts = [mode_zeros_as_one_mode(s.table) for s in group]
        check(all(a == b for a, b in counts),
              f"cases {key}: the {sum(b for _, b in counts)} mode zeros on the "
              "imaginary axis keep their one-mode lag")
    text = render(one, two, sweeps, args.samples, args.two_mode_samples, args.seed)
    args.out.write_text(text, encoding="utf-8")
    print(f"\ntable1: all {len(check)} checks passed; wrote {args.out}")
    return 0


# %%
if __name__ == "__main__":
    raise SystemExit(main())
