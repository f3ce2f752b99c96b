"""The ``montecarlo`` sub-command: the closed loop under dispersed vehicle data.

``booster-sym montecarlo VEHICLE|PROFILE --controller CTRL --dispersions FILE
--samples N [--workers K | --scheduler ADDRESS] [--out DIR] [--json]``

prints the probability that the loop is unstable and that each mode misses
its margin, with 95 % intervals, the margins' percentiles and the worst
samples; with ``--out`` it writes ``montecarlo.json``, the per-sample table
(``samples.parquet`` where pyarrow is installed, else ``samples.csv``),
``montecarlo.md`` and the histograms and convergence plot.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from booster_sym.cli import options
from booster_sym.inputs.validate import OptionError

__all__ = ["add_parser", "montecarlo_text", "run", "summary_markdown",
           "write_outputs"]


def add_parser(sub, vehicle_help: str) -> argparse.ArgumentParser:
    """Add ``montecarlo`` to the sub-command parsers.

    Parameters
    ----------
    sub : argparse._SubParsersAction
    vehicle_help : str

    Returns
    -------
    argparse.ArgumentParser
    """
    mp = sub.add_parser("montecarlo", help="the closed loop under dispersions: "
                        "probabilities of instability and of lost margins")
    mp.add_argument("source", metavar="VEHICLE|PROFILE",
                    help="a vehicle TOML file or shipped vehicle ('example'), or a "
                         "flight profile (.csv, a TOML with [[rows]], or a shipped "
                         "profile such as 'greensite')")
    mp.add_argument("--controller", required=True, metavar="CTRL",
                    help="controller file or shipped name; with a profile also "
                         "'greensite' (Greensite's autopilot along the flight)")
    mp.add_argument("--dispersions", required=True, metavar="FILE",
                    help="dispersion TOML file (seed, [parameters.NAME], "
                         "[[correlations]]) or a shipped name ('example')")
    mp.add_argument("--samples", required=True, type=options.samples, metavar="N")
    mp.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate"), default="simplified")
    mp.add_argument("--step", type=options.positive_seconds, default=None, metavar="S",
                    help="with a profile: every S seconds instead of its rows")
    mp.add_argument("--gain-margin", type=options.gain_margin,
                    default=6.0, metavar="DB",
                    help="required attenuation of a gain-stabilized mode (6 dB)")
    mp.add_argument("--phase-margin", type=options.phase_margin,
                    default=30.0, metavar="DEG",
                    help="required phase margin of a phase-stabilized mode (30 deg)")
    par = mp.add_mutually_exclusive_group()
    par.add_argument("--workers", type=options.workers, default=None, metavar="K",
                     help="run the chunks on a local Dask cluster of K processes")
    par.add_argument("--scheduler", default=None, metavar="ADDRESS",
                     help="run the chunks on the Dask cluster at ADDRESS")
    mp.add_argument("--json", action="store_true", help="print one JSON object")
    mp.add_argument("--out", default=None, metavar="DIR",
                    help="write montecarlo.json, the samples table, montecarlo.md "
                         "and the plots into DIR")
    return mp


def _is_profile(arg: str) -> bool:
    from booster_sym.inputs.profile import builtin_profile_names

    if arg.lower().endswith(".csv") or arg in builtin_profile_names():
        return True
    if arg.lower().endswith(".toml"):
        try:
            with open(arg, "rb") as f:
                return b"[[rows]]" in f.read()
        except OSError:
            return False
    return False


def _fmt(x, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    return f"{x:.{digits}g}"


def montecarlo_text(doc: dict) -> str:
    """The human-readable summary of :func:`~.studies.montecarlo.montecarlo_json`.

    Parameters
    ----------
    doc : dict

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    lo, hi = doc["probability_unstable_ci"]
    lines = [f"Monte Carlo of {_one_line(doc['vehicle'])} with controller "
             f"{_one_line(doc['controller'])} at level {doc['level']}: "
             f"{doc['samples']} samples (seed {doc['seed']}), {doc['valid']} "
             f"analysed, {doc['rejected']} rejected (a value broke its sign rule)"]
    if doc["times"] is not None:
        lines.append(f"along the flight: {len(doc['times'])} times from "
                     f"{doc['times'][0]:g} to {doc['times'][-1]:g} s (a sample is "
                     "unstable if it is at any time; a mode's margin is its worst)")
    lines.append(f"P(unstable) = {_fmt(doc['probability_unstable'])} "
                 f"(95 % interval {_fmt(lo)} ... {_fmt(hi)})")
    req = doc["requirements"]
    lines.append(f"margin lost: attenuation < {req['gain_margin_db']:g} dB "
                 f"(gain-stabilized) or phase margin < {req['phase_margin_deg']:g} "
                 "deg (phase-stabilized), or the loop unstable")
    lines.append("mode  P(margin lost)  95 % interval        phase-stab.  "
                 "attenuation dB p1/p50       phase margin deg p1/p50")
    for m in doc["modes"]:
        a, p = m["attenuation_db"], m["phase_margin_deg"]
        ci = m["probability_margin_lost_ci"]
        lines.append(f"{m['mode']:>4}  {_fmt(m['probability_margin_lost']):>14}  "
                     f"{_fmt(ci[0])} ... {_fmt(ci[1]):<10}  "
                     f"{_fmt(m['probability_phase_stabilized']):>11}  "
                     f"{_fmt(a['p1']):>9} / {_fmt(a['p50']):<14}  "
                     f"{_fmt(p['p1']):>9} / {_fmt(p['p50'])}")
    r = doc["rigid"]["phase_margin_deg"]
    lines.append(f"rigid-body phase margin (deg): p1 {_fmt(r['p1'])}, p50 "
                 f"{_fmt(r['p50'])}, p99 {_fmt(r['p99'])}")
    if doc["worst"]:
        w = doc["worst"][0]
        draws = ", ".join(f"{k} = {v:.4g}" for k, v in w["parameters"].items())
        lines.append(f"worst sample #{w['sample']} ("
                     f"{'stable' if w['stable'] else 'UNSTABLE'}): {draws}")
    return "\n".join(lines)


def summary_markdown(doc: dict) -> str:
    """``montecarlo.md``: the probabilities, percentiles and worst samples.

    Parameters
    ----------
    doc : dict
        :func:`booster_sym.studies.montecarlo.montecarlo_json`.

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    lo, hi = doc["probability_unstable_ci"]
    lines = [f"# Monte Carlo: {_one_line(doc['vehicle'])}", "",
             f"Generated by `booster-sym montecarlo`. Controller "
             f"`{_one_line(doc['controller'])}`, level `{doc['level']}`, "
             f"{doc['samples']} samples, seed {doc['seed']} "
             f"({doc['valid']} analysed, {doc['rejected']} rejected).", "",
             f"**P(unstable) = {_fmt(doc['probability_unstable'])}** "
             f"(95 % Wilson interval {_fmt(lo)} ... {_fmt(hi)}).", "",
             "| mode | P(margin lost) | 95 % interval | P(phase-stabilized) | "
             "attenuation dB p1 / p5 / p50 | phase margin deg p1 / p5 / p50 | "
             "gain margin dB p1 / p50 |", "|---|---|---|---|---|---|---|"]
    for m in doc["modes"]:
        a, p, g = m["attenuation_db"], m["phase_margin_deg"], m["gain_margin_db"]
        ci = m["probability_margin_lost_ci"]
        lines.append(f"| {m['mode']} | {_fmt(m['probability_margin_lost'])} | "
                     f"{_fmt(ci[0])} ... {_fmt(ci[1])} | "
                     f"{_fmt(m['probability_phase_stabilized'])} | "
                     f"{_fmt(a['p1'])} / {_fmt(a['p5'])} / {_fmt(a['p50'])} | "
                     f"{_fmt(p['p1'])} / {_fmt(p['p5'])} / {_fmt(p['p50'])} | "
                     f"{_fmt(g['p1'])} / {_fmt(g['p50'])} |")
    lines += ["", "## Dispersions", "", "| parameter | distribution | relative |",
              "|---|---|---|"]
    for name, spec in doc["dispersions"]["parameters"].items():
        args = ", ".join(f"{k} = {v:g}" for k, v in spec.items()
                         if k not in ("dist", "relative"))
        lines.append(f"| `{name}` | {spec['dist']} ({args}) | {spec['relative']} |")
    for c in doc["dispersions"]["correlations"]:
        lines.append(f"\nCorrelation {c['between'][0]} / {c['between'][1]}: "
                     f"rho = {c['rho']:g}.")
    lines += ["", "## Worst samples", "",
              "| sample | stable | worst normalized margin | parameters |",
              "|---|---|---|---|"]
    for w in doc["worst"]:
        pars = ", ".join(f"{k} = {v:.5g}" for k, v in w["parameters"].items())
        lines.append(f"| {w['sample']} | {w['stable']} | {_fmt(w['score'])} | "
                     f"{pars} |")
    lines += ["", "Figures: `montecarlo_histograms.png` (each mode's margin, the "
              "rigid-body phase margin), `montecarlo_convergence.png` (the running "
              "estimate of P(unstable) with its interval)."]
    return "\n".join(lines) + "\n"


def write_outputs(result, doc: dict, out: str | Path, to_json) -> list[Path]:
    """Write the JSON, the samples table, the summary and the plots into ``out``.

    Parameters
    ----------
    result : MonteCarloResult
    doc : dict
        Its :func:`~booster_sym.studies.montecarlo.montecarlo_json`.
    out : str or Path
    to_json : callable
        The strict-JSON encoder.

    Returns
    -------
    list of Path
    """
    from booster_sym._base.io import atomic_write_table, atomic_write_text

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    a, n = result.arrays, result.task.n_modes
    cols = {"sample": a["sample"], "stable": a["stable"],
            "max_real_over_w_ref": a["max_real"], "score": a["score"],
            "rigid_phase_margin_deg": a["rigid_phase_margin_deg"].astype(float),
            "rigid_gain_margin_db": a["rigid_gain_margin_db"].astype(float)}
    for i in range(n):
        cols[f"mode_{i + 1}_meets"] = a["meets"][:, i]
        cols[f"mode_{i + 1}_gain_stabilized"] = a["gain_stabilized"][:, i]
        for k in ("attenuation_db", "phase_margin_deg", "gain_margin_db"):
            cols[f"mode_{i + 1}_{k}"] = a[k][:, i].astype(float)
    files = [atomic_write_text(out / "montecarlo.json", to_json(doc) + "\n"),
             atomic_write_table(out / "samples", cols),
             atomic_write_text(out / "montecarlo.md", summary_markdown(doc))]
    try:
        from booster_sym.output.plots import require_matplotlib, save_figure

        plt = require_matplotlib()
    except ImportError:
        return files
    fig, axes = plt.subplots(1, n + 1, figsize=(4 * (n + 1), 3.6), squeeze=False)
    for i in range(n):
        ax = axes[0, i]
        gain = a["gain_stabilized"][:, i]
        att = a["attenuation_db"][gain, i]
        pm = a["phase_margin_deg"][~gain, i]
        if np.isfinite(att).any():
            ax.hist(att[np.isfinite(att)], bins=60, color="C0",
                    label=f"attenuation dB ({len(att)})")
            ax.axvline(result.task.gain_margin_db, color="C0", ls="--", lw=0.8)
        if np.isfinite(pm).any():
            ax.hist(pm[np.isfinite(pm)], bins=60, color="C1", alpha=0.7,
                    label=f"phase margin deg ({len(pm)})")
            ax.axvline(result.task.phase_margin_deg, color="C1", ls="--", lw=0.8)
        ax.set_title(f"mode {i + 1}", fontsize=9)
        ax.legend(fontsize=7)
    r = a["rigid_phase_margin_deg"]
    ax = axes[0, n]
    if np.isfinite(r).any():
        ax.hist(r[np.isfinite(r)], bins=60, color="k")
    ax.set_title("rigid-body phase margin (deg)", fontsize=9)
    fig.tight_layout()
    files.append(save_figure(fig, out / "montecarlo_histograms.png"))
    conv = result.convergence()
    fig, ax = plt.subplots(figsize=(6, 4))
    if len(conv["n"]):
        ax.fill_between(conv["n"], conv["lo"], conv["hi"], color="C0", alpha=0.3,
                        label="95 % Wilson interval")
        ax.plot(conv["n"], conv["p"], "C0-", label="P(unstable)")
        ax.set_xscale("log")
    ax.set_xlabel("samples")
    ax.set_ylabel("probability")
    ax.legend(fontsize=8)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    files.append(save_figure(fig, out / "montecarlo_convergence.png"))
    return files


def run(args: argparse.Namespace, with_warnings, emit, to_json) -> int:
    """Run ``montecarlo`` (called by :func:`booster_sym.cli.app.main`).

    Parameters
    ----------
    args : argparse.Namespace
    with_warnings, emit, to_json : callable
        The CLI's warning printer, stdout writer and strict-JSON encoder.

    Returns
    -------
    int
        0, or 1 where Dask was asked for and is not installed.

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        A bad vehicle, profile, controller or dispersion file (exit 2).
    """
    from booster_sym.inputs.dispersion import find_dispersion
    from booster_sym.studies.montecarlo import MonteCarlo, montecarlo_json
    from booster_sym.studies.montecarlo import run as run_mc

    dispersion = with_warnings(lambda: find_dispersion(args.dispersions))
    kw = {"level": args.level, "gain_margin_db": args.gain_margin,
          "phase_margin_deg": args.phase_margin}
    if _is_profile(args.source):
        from booster_sym.cli.sweep import profile_and_controller

        profile, controller = profile_and_controller(args.source, args.controller,
                                                     args.step, with_warnings)
        task = with_warnings(lambda: MonteCarlo.from_profile(
            profile, controller, dispersion, step=args.step, **kw))
    else:
        from booster_sym.inputs.controller import check_with, find_controller
        from booster_sym.inputs.vehicle import find_vehicle

        if args.step is not None:
            raise OptionError("--step", "only with a flight profile")
        vehicle = with_warnings(lambda: find_vehicle(args.source))
        controller = with_warnings(lambda: find_controller(args.controller))
        check_with(controller, vehicle)
        task = MonteCarlo.from_vehicle(vehicle, controller, dispersion, **kw)
    try:
        result = run_mc(task, args.samples, workers=args.workers,
                        scheduler=args.scheduler, progress=True)
    except ImportError as err:
        print(f"booster-sym: error: {err}", file=sys.stderr)
        return 1
    doc = montecarlo_json(result)
    files = write_outputs(result, doc, args.out, to_json) if args.out else []
    emit(to_json(doc) if args.json else montecarlo_text(doc))
    for f in files:
        print(f"booster-sym: wrote {f}", file=sys.stderr)
    return 0
