"""The effective-slope shortcut against Appendix B: a sweep of compensation corners.

Hofmann & Kezer (1962), footnote to Equation Summary 1: the compensation
units' dynamics "may be accurately represented by simpler means ... effective
values of the local bending mode slopes 'sensed' by the rate and integrating
gyros". :mod:`booster_sym.feedback.shortcut` builds that shortcut (derivation in its
docstring and in ``derivations/effective_slopes.md``); this script measures it
against the exact Eq. B-1 (:class:`booster_sym.feedback.loop.Loop`) over

* compensation families: a rate-path lead or lag ``c1``, an attitude-path
  second-order low pass (two dampings) or notch ``c3``, a lead and a low pass
  together, and ``c1 = c3`` (where the shortcut is exact);
* corner frequencies from ``0.1 w_1`` to ``10 w_n`` (``w_i`` the mode
  resonances ``omega_i sqrt(a_bar_i)``);
* the built-in example vehicle and random vehicles of
  ``tests/helpers.py::random_values`` (seeds below);

and prints the tables of the write-up (markdown) and draws
``derivations/effective_slopes.png``.

Run from the repository root::

    python -m derivations.effective_slopes [--corners N] [--plot FILE] [--no-plot]

(about a minute with the default 25 corners; BLAS is kept to one thread, the
matrices are small).
"""

from __future__ import annotations

import os

for _k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_k, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import warnings  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from booster_sym import BoosterModel  # noqa: E402
from booster_sym.feedback.loop import Loop  # noqa: E402
from booster_sym.feedback.shortcut import (  # noqa: E402
    ShortcutError,
    match_points,
    shortcut_error,
)
from booster_sym.inputs.controller import Controller, Rational  # noqa: E402
from booster_sym.inputs.vehicle import builtin_vehicle  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
UNIT = Rational()

HOLDS = 0.01
"""The "holds" threshold: relative error of the closed-loop roots and vehicle zeros."""

EXAMPLE_S_OC = -0.5
"""The built-in vehicle's loop gain; every loop has its ``S_oc S_theta``."""

SEEDS = (3, 11, 2024, 7)
"""Seeds (with 2, 3, 2, 3 modes) of the random vehicles."""


# ----------------------------------------------------------------------
# compensation families (unit gain at p = 0, coefficients highest power first)


def lead(w: float, ratio: float = 4.0) -> Rational:
    """Lead centred on ``w``: zero at ``w/sqrt(ratio)``, pole at ``w sqrt(ratio)``."""
    a = math.sqrt(ratio)
    return Rational((a / w, 1.0), (1 / (a * w), 1.0))


def lag(w: float, ratio: float = 4.0) -> Rational:
    """Lag centred on ``w``: pole at ``w/sqrt(ratio)``, zero at ``w sqrt(ratio)``."""
    a = math.sqrt(ratio)
    return Rational((1 / (a * w), 1.0), (a / w, 1.0))


def lowpass(w: float, zeta: float) -> Rational:
    """``1/(1 + 2 zeta p/w + p^2/w^2)``."""
    return Rational((1.0,), (1 / w**2, 2 * zeta / w, 1.0))


def notch(w: float, zeta_z: float = 0.02, zeta_p: float = 0.5) -> Rational:
    """``(1 + 2 zeta_z p/w + p^2/w^2)/(1 + 2 zeta_p p/w + p^2/w^2)``."""
    return Rational((1 / w**2, 2 * zeta_z / w, 1.0), (1 / w**2, 2 * zeta_p / w, 1.0))


FAMILIES: dict[str, Callable[[float], tuple[Rational, Rational]]] = {
    "c1 lead x4": lambda w: (lead(w), UNIT),
    "c1 lag x4": lambda w: (lag(w), UNIT),
    "c3 low pass z=0.7": lambda w: (UNIT, lowpass(w, 0.7)),
    "c3 low pass z=0.3": lambda w: (UNIT, lowpass(w, 0.3)),
    "c3 notch": lambda w: (UNIT, notch(w)),
    "c1 lead + c3 low pass": lambda w: (lead(w), lowpass(w, 0.7)),
    "c1 = c3 low pass z=0.5": lambda w: (lowpass(w, 0.5), lowpass(w, 0.5)),
}
"""Name -> (c1, c3) as functions of the corner frequency (rad/s)."""


# ----------------------------------------------------------------------
# vehicles


def _random_values():
    """``random_values`` of ``tests/helpers.py`` (the tests' random vehicles)."""
    from derivations._steps import random_values

    return random_values()


def random_vehicle(seed: int, n: int) -> BoosterModel:
    """The random vehicle of ``seed``: the first draw whose modes resonate.

    Draws ``random_values(default_rng(seed), n)`` until every ``a_bar_i``
    exceeds 0.2 and neighbouring resonances are 1.3 apart (no coincident or
    divergent modes: the shortcut needs a resonance per mode).
    """
    rv = _random_values()
    rng = np.random.default_rng(seed)
    for _ in range(200):
        m = BoosterModel.from_values(rv(rng, n), name=f"random seed {seed}")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            a = np.array([M.a_bar for M in m.fig2(warn=False).modes])
        if np.all(a > 0.2):
            w = np.sort(np.abs(match_points(m)))
            if np.all(w[1:] / w[:-1] > 1.3):
                return m
    raise RuntimeError(f"no resonating vehicle for seed {seed}")


def vehicles() -> list[BoosterModel]:
    """The built-in example and the random vehicles of :data:`SEEDS`."""
    out = [BoosterModel(builtin_vehicle())]
    out += [random_vehicle(s, n) for s, n in zip(SEEDS, (2, 3, 2, 3), strict=True)]
    return out


def _s_theta(model: BoosterModel) -> float:
    simple = model.with_level("simplified") if model.level == "full" else model
    return float(simple.fig2(warn=False).S_theta)


def s_oc(model: BoosterModel) -> float:
    """The loop gain with the built-in vehicle's ``S_oc S_theta`` (``S_oc = -0.5``)."""
    return EXAMPLE_S_OC * _s_theta(BoosterModel(builtin_vehicle())) / _s_theta(model)


# ----------------------------------------------------------------------
# one measurement


def measure(model: BoosterModel, c1: Rational, c3: Rational, at: str = "resonance"
            ) -> dict:
    """The shortcut's errors for one vehicle and one (c1, c3).

    Returns
    -------
    dict
        ``root``, ``root_zeta`` (closed-loop roots: max relative error, max
        damping-ratio error), ``zero_vehicle``, ``zero_comp`` (zeros of the
        effective-slope vehicle / of ``c_r``: max relative error), ``loop``,
        ``rd`` (max ``|dL|/|L|``, ``|dL|/|1+L|``), ``same`` (same stability and
        stabilization kinds), ``db``, ``deg`` (verdict differences), ``stable``,
        ``error`` (the :class:`ShortcutError`), or ``failed`` with the reason.
    """
    loop = Loop(model, Controller(S_oc=s_oc(model), c1=c1, c3=c3))
    try:
        e: ShortcutError = shortcut_error(loop, at=at)
    except ValueError as exc:          # c_r vanishes at a matching point
        return {"failed": str(exc)}
    db, deg = e.max_margin_error()
    veh = ~e.zero_from_c_r
    top = 1.25 * float(np.max(np.abs(match_points(model)), initial=0.0))
    inband = veh & (np.abs(e.zeros_exact) <= top)
    above = veh & ~inband
    flips = int(np.sum(veh & (e.zeros_exact.real * e.zeros_shortcut.real < 0)))
    return {"zero_inband": float(np.max(e.zero_errors[inband], initial=0.0)),
            "zero_above": float(np.max(e.zero_errors[above], initial=0.0)),
            "flips": flips,
            "root": e.max_root_error, "root_zeta": e.max_root_damping_error,
            "bending": e.max_bending_root_error,
            "bending_zeta": e.max_bending_root_damping_error,
            "zero_zeta": e.max_vehicle_zero_damping_error,
            "zero_vehicle": e.max_vehicle_zero_error,
            "zero_comp": e.max_compensation_zero_error,
            "loop": e.max_loop_error, "rd": e.max_return_difference_error,
            "same": e.same_verdicts, "db": db, "deg": deg,
            "stable": e.stable_exact, "error": e}


def holds(r: dict, tol: float = HOLDS, zeros: bool = False) -> bool:
    """Closed-loop roots within ``tol`` and the same verdicts (and vehicle zeros)."""
    if "failed" in r or not r["same"] or r["root"] >= tol:
        return False
    return r["zero_vehicle"] < tol if zeros else True


def corners(model: BoosterModel, count: int) -> np.ndarray:
    """``count`` corners, geometric from ``0.1 w_1`` to ``10 w_n``."""
    w = np.sort(np.abs(match_points(model)))
    return np.geomspace(0.1 * w[0], 10 * w[-1], count)


def sweep(models: list[BoosterModel], count: int) -> list[dict]:
    """Every family at every corner of every vehicle: one row each."""
    rows = []
    for k, m in enumerate(models):
        w_modes = np.sort(np.abs(match_points(m)))
        for name, fam in FAMILIES.items():
            for wc in corners(m, count):
                r = measure(m, *fam(wc))
                r.update(vehicle=k, family=name, corner=float(wc),
                         position=position(wc, w_modes))
                r.pop("error", None)
                rows.append(r)
    return rows


def position(wc: float, w_modes: np.ndarray) -> str:
    """Where a corner sits: below, near a mode (within a factor 1.5), between, above."""
    if np.any(np.abs(np.log(wc / w_modes)) <= math.log(1.5)):
        return "near a mode (w_i/1.5 .. 1.5 w_i)"
    if wc < w_modes[0]:
        return "below the first mode"
    if wc > w_modes[-1]:
        return "above the last mode"
    return "between modes"


# ----------------------------------------------------------------------
# tables


def _fmt(x: float) -> str:
    return f"{x:.1e}" if x < 0.1 else f"{x:.2f}"


LOOP_COLUMNS = (("closed-loop roots", "root"), ("bending roots", "bending"),
                ("bending-root zeta (abs.)", "bending_zeta"),
                ("eps = abs(dL)/abs(1+L)", "rd"))
ZERO_COLUMNS = (("vehicle zeros up to 1.25 w_n", "zero_inband"),
                ("vehicle zeros above", "zero_above"),
                ("vehicle-zero zeta (abs.)", "zero_zeta"), ("c_r zeros", "zero_comp"))


def _summary(rows: list[dict], kind: str) -> list[str]:
    ok = [r for r in rows if "failed" not in r]
    n = max(len(rows), 1)

    def worst(k: str) -> str:
        return _fmt(max(r[k] for r in ok)) if ok else "-"

    if kind == "loop":
        return [f"{len(rows)}", f"{100.0 * sum(holds(r) for r in rows) / n:.0f} %",
                *(worst(k) for _, k in LOOP_COLUMNS),
                f"{sum(r['same'] for r in ok)}/{len(ok)}",
                f"{max(r['db'] for r in ok):.2f}" if ok else "-",
                f"{max(r['deg'] for r in ok):.2f}" if ok else "-",
                f"{len(rows) - len(ok)}"]
    return [f"{len(rows)}",
            f"{100.0 * sum(holds(r, zeros=True) for r in rows) / n:.0f} %",
            *(worst(k) for _, k in ZERO_COLUMNS),
            f"{sum(r['flips'] > 0 for r in ok)}"]


def table(rows: list[dict], key: str, title: str, kind: str = "loop") -> str:
    """A markdown table of the worst errors grouped by ``key``.

    ``kind="loop"``: closed-loop roots, verdicts, margins; ``"zeros"``: the
    zeros of ``(RF)_b``.
    """
    if kind == "loop":
        cols = ["cases", "loop holds", *(c for c, _ in LOOP_COLUMNS),
                "same verdicts", "margins dB", "margins deg", "no shortcut"]
    else:
        cols = ["cases", "loop and zeros hold", *(c for c, _ in ZERO_COLUMNS),
                "cases with a vehicle zero changing half plane"]
    lines = ["| " + " | ".join([title, *cols]) + " |",
             "|" + "---|" * (len(cols) + 1)]
    groups: dict[str, list[dict]] = {}
    for r in rows:
        groups.setdefault(r[key], []).append(r)
    for g, rs in groups.items():
        lines.append("| " + " | ".join([g, *_summary(rs, kind)]) + " |")
    lines.append("| **all** | " + " | ".join(_summary(rows, kind)) + " |")
    return "\n".join(lines)


def family_by_position(rows: list[dict]) -> str:
    """Fraction of cases that hold, per family and corner position."""
    pos = ["below the first mode", "near a mode (w_i/1.5 .. 1.5 w_i)",
           "between modes", "above the last mode"]
    lines = ["| family | " + " | ".join(pos) + " |", "|---|" + "---|" * len(pos)]
    for fam in FAMILIES:
        cells = []
        for p in pos:
            rs = [r for r in rows if r["family"] == fam and r["position"] == p]
            if not rs:
                cells.append("-")
                continue
            ok = [r for r in rs if "failed" not in r]
            worst = max((r["root"] for r in ok), default=0)
            cells.append(f"{sum(holds(r) for r in rs)}/{len(rs)} "
                         f"(roots {_fmt(worst)})")
        lines.append(f"| {fam} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def susceptibility(model: BoosterModel) -> np.ndarray:
    """``chi_i = |S_qi (lambda_rg_i - lambda_ig_i)| w_i / (|S_theta| SR_rd)``.

    The weight, relative to the rigid body's, of the change the shortcut makes
    to mode ``i``'s static slope, ``lambda_ig_eff - lambda_ig = -SR w_i
    (lambda_rg - lambda_ig) Im rho(j w_i)``, at ``omega = 1/SR_rd``
    (``derivations/effective_slopes.md``).
    """
    f = model.fig2(warn=False)
    d = model.mode_array("lambda_rg") - model.mode_array("lambda_ig")
    S_q = np.array([M.S_q for M in f.modes], dtype=float)
    w = np.abs(match_points(model))
    return np.abs(S_q * d) * w / (abs(float(f.S_theta))
                                  * float(model.constant("SR_rd")))


def eps_table(rows: list[dict]) -> str:
    """Worst errors among the cases whose ``eps = max |dL|/|1+L|`` is below a bound."""
    ok = [r for r in rows if "failed" not in r and not r["family"].startswith("c1 =")]
    lines = ["| eps below | cases | closed-loop roots | bending roots | margins dB "
             "| margins deg | same verdicts |", "|---|---|---|---|---|---|---|"]
    for t in (1e-3, 3e-3, 1e-2, 3e-2, 0.1, 1.0, math.inf):
        rs = [r for r in ok if r["rd"] < t]
        if not rs:
            continue
        lines.append(f"| {t:g} | {len(rs)} | {_fmt(max(r['root'] for r in rs))} | "
                     f"{_fmt(max(r['bending'] for r in rs))} | "
                     f"{max(r['db'] for r in rs):.2f} | "
                     f"{max(r['deg'] for r in rs):.2f} | "
                     f"{sum(r['same'] for r in rs)}/{len(rs)} |")
    ratio = max(r["root"] / r["rd"] for r in ok if r["rd"] > 0)
    lines.append(f"\nLargest closed-loop root error / eps: {ratio:.1f}.")
    return "\n".join(lines)


def difference_table(model: BoosterModel, ks=(1.0, 1.05, 1.2, 1.5, 2.0, 4.0, 10.0)
                     ) -> str:
    """c3 a low pass at ``w``, c1 the same at ``k w``: error against ``k``."""
    w_modes = np.sort(np.abs(match_points(model)))
    wcs = {"w_1/2": w_modes[0] / 2, "w_1": w_modes[0], "2 w_n": 2 * w_modes[-1]}
    lines = ["| c1 corner / c3 corner | " + " | ".join(
        f"roots, vehicle zeros (c3 corner {k})" for k in wcs) + " |",
        "|---|" + "---|" * len(wcs)]
    for k in (*ks, math.inf):
        cells = []
        for wc in wcs.values():
            c1 = UNIT if math.isinf(k) else lowpass(k * wc, 0.7)
            r = measure(model, c1, lowpass(wc, 0.7))
            cells.append("no shortcut" if "failed" in r else
                         f"{_fmt(r['root'])}, {_fmt(r['zero_vehicle'])}")
        label = "inf (c1 = 1)" if math.isinf(k) else f"{k:g}"
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def rule_table(model: BoosterModel, count: int) -> str:
    """Matching at the resonance against matching at the pole (built-in vehicle)."""
    lines = ["| family | rule | closed-loop roots | vehicle zeros | departure angles "
             "(deg) |", "|---|---|---|---|---|"]
    for fam in ("c1 lead x4", "c3 low pass z=0.3", "c3 notch"):
        for at in ("resonance", "pole"):
            worst = [0.0, 0.0, 0.0]
            for wc in corners(model, count):
                r = measure(model, *FAMILIES[fam](wc), at=at)
                if "failed" in r:
                    continue
                dep = max(abs(d["departure_deg"])
                          for d in r["error"].verdict_differences())
                worst = [max(worst[0], r["root"]), max(worst[1], r["zero_vehicle"]),
                         max(worst[2], dep)]
            lines.append(f"| {fam} | {at} | {_fmt(worst[0])} | {_fmt(worst[1])} | "
                         f"{worst[2]:.1e} |")
    return "\n".join(lines)


# ----------------------------------------------------------------------
# the plot


def plot(rows: list[dict], models: list[BoosterModel], path: Path) -> None:
    """Errors against the corner frequency, per family (the sweep's rows).

    The built-in vehicle in full (closed-loop roots, vehicle zeros, c_r zeros,
    ``max |dL|/|1+L|``), the random vehicles' closed-loop root errors as thin
    grey lines; corners in units of each vehicle's first resonance.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fams = [f for f in FAMILIES if not f.startswith("c1 = c3")]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), sharex=True, sharey=True)
    for ax, fam in zip(axes.flat, fams, strict=True):
        for k, m in enumerate(models):
            w1 = float(np.min(np.abs(match_points(m))))
            rs = sorted((r for r in rows if r["family"] == fam and r["vehicle"] == k),
                        key=lambda r: r["corner"])
            x = np.array([r["corner"] for r in rs]) / w1
            get = {key: np.array([r.get(key, np.nan) for r in rs], dtype=float)
                   for key in ("root", "zero_vehicle", "zero_comp", "rd")}
            if k:
                ax.loglog(x, get["root"], "-", color="0.6", lw=0.8,
                          label="closed-loop roots, random vehicles" if k == 1
                          else None)
                continue
            ax.loglog(x, get["root"], "o-", ms=3, label="closed-loop roots")
            ax.loglog(x, get["zero_vehicle"], "s-", ms=3, label="vehicle zeros")
            ax.loglog(x, get["zero_comp"], "^--", ms=3, label="c_r zeros")
            ax.loglog(x, get["rd"], ":", label="max |dL|/|1+L|")
            for wm in np.sort(np.abs(match_points(m))):
                ax.axvline(wm / w1, color="grey", lw=0.8, ls="--")
        ax.axhline(HOLDS, color="k", lw=0.8)
        ax.set_title(fam)
        ax.grid(True, which="major", alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("corner / w_1  (dashed: the example's resonances)")
    for ax in axes[:, 0]:
        ax.set_ylabel("relative error")
    axes.flat[0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Effective-slope shortcut vs Eq. B-1 (coloured: the built-in "
                 "example, S_oc = -0.5; grey: random vehicles; line: 1 %)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    """Run the sweep, print the tables, draw the plot."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--corners", type=int, default=25)
    ap.add_argument("--plot",
                    default=str(ROOT / "derivations" / "effective_slopes.png"))
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args(argv)

    models = vehicles()
    print("## Vehicles\n")
    print("| # | vehicle | modes | resonances w_i (rad/s) | lambda_rg - lambda_ig "
          "| chi_i | 1/SR_rd (rad/s) | S_oc |\n|---|---|---|---|---|---|---|---|")
    for k, m in enumerate(models):
        w = np.abs(match_points(m))
        d = m.mode_array("lambda_rg") - m.mode_array("lambda_ig")
        print(f"| {k} | {m.name} | {m.n_modes} | "
              + ", ".join(f"{x:.1f}" for x in w) + " | "
              + ", ".join(f"{x:+.2f}" for x in d) + " | "
              + ", ".join(f"{x:.3f}" for x in susceptibility(m))
              + f" | {1 / float(m.constant('SR_rd')):.2f} | {s_oc(m):.3f} |")

    rows = sweep(models, args.corners)
    general = [r for r in rows if not r["family"].startswith("c1 = c3")]
    for kind in ("loop", "zeros"):
        print(f"\n## By family, {kind} (all vehicles, all corners)\n")
        print(table(rows, "family", "family", kind))
        print(f"\n## By corner position, {kind} (all families but c1 = c3)\n")
        print(table(general, "position", "corner", kind))
        print(f"\n## By vehicle, {kind} (all families but c1 = c3)\n")
        for r in general:
            r["vehicle_name"] = f"{r['vehicle']}: {models[r['vehicle']].name}"
        print(table(general, "vehicle_name", "vehicle", kind))
    print("\n## The check eps = max |dL|/|1+L| against the errors\n")
    print(eps_table(rows))
    print("\n## Cases that hold, by family and corner position\n")
    print(family_by_position(rows))
    print("\n## c1 and c3 both low passes (z = 0.7), c1's corner k times c3's "
          "(built-in vehicle)\n")
    print(difference_table(models[0]))
    print("\n## Matching rule (built-in vehicle)\n")
    print(rule_table(models[0], args.corners))
    bad = [r for r in rows if r["family"].startswith("c1 = c3")
           and "failed" not in r and max(r["root"], r["zero_vehicle"]) > 1e-9]
    if bad:
        print("\nc1 = c3 is not exact:", bad[:3])
        return 1
    if not args.no_plot:
        plot(rows, models, Path(args.plot))
        print(f"\nwrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
