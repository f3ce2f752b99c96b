"""The ``loop`` sub-command: a vehicle in its flight control loop.

``booster-sym loop [VEHICLE] --controller CTRL [--level L] [--json] [--out DIR]``
prints the closed-loop roots, the stability verdict (checked by the Nyquist
count), the rigid-body margins, each bending mode's stabilization with its
margin and the c2 phase it needs; with ``--out`` it writes the locus versus
``S_oc``, the Bode plot with the margins and a Nichols chart.
"""

from __future__ import annotations

import argparse
import math

from booster_sym.cli import options

__all__ = ["add_parser", "loop_text", "run"]


def add_parser(sub, vehicle_help: str) -> argparse.ArgumentParser:
    """Add ``loop`` to the sub-command parsers.

    Parameters
    ----------
    sub : argparse._SubParsersAction
    vehicle_help : str

    Returns
    -------
    argparse.ArgumentParser
    """
    lp = sub.add_parser("loop", help="the closed loop: stability, margins, "
                                     "per-mode verdicts")
    lp.add_argument("vehicle", nargs="?", default=None, help=vehicle_help)
    lp.add_argument("--controller", required=True, metavar="CTRL",
                    help="controller TOML file (S_oc, actuator, c1/c2/c3, delay)")
    lp.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate", "full"),
                    default="simplified",
                    help="the booster model the loop is closed around")
    lp.add_argument("--json", action="store_true", help="print one JSON object")
    lp.add_argument("--out", default=None, metavar="DIR",
                    help="also write loop_locus, loop_bode and loop_nichols "
                         "figures into DIR")
    lp.add_argument("--format", default="png", choices=("png", "pdf", "svg"),
                    help="figure format with --out (default png)")
    lp.add_argument("--gain-margin", type=options.gain_margin,
                    default=6.0, metavar="DB",
                    help="required attenuation / gain margin (default 6 dB)")
    lp.add_argument("--phase-margin", type=options.phase_margin,
                    default=30.0, metavar="DEG",
                    help="required phase margin (default 30 deg)")
    return lp


def _fmt(x: float | None, unit: str = "", digits: int = 4) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    return f"{x:.{digits}g}{unit}"


def loop_text(doc: dict) -> str:
    """The human-readable summary of :func:`booster_sym.output.loop_report.loop_json`.

    Parameters
    ----------
    doc : dict

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    c = doc["controller"]
    lines = [f"vehicle {_one_line(doc['vehicle'])} at level {doc['level']}, "
             f"controller {_one_line(c['name'])}: S_oc = {c['S_oc']:g}, "
             f"SR_rd = {doc['SR_rd']:g}, actuator {c['actuator']['model']}"]
    verdict = "STABLE" if doc["stable"] else "UNSTABLE"
    rhp = sum(1 for r in doc["closed_loop_poles"] if r[0] is not None and r[0] > 0)
    lines.append(f"closed loop {verdict}: {rhp} root(s) in the right half-plane; "
                 f"open-loop RHP poles P = {doc['rhp_open_loop_poles']}, Nyquist "
                 f"N = {doc['nyquist_encirclements']}"
                 + ("" if doc["nyquist_converged"] else " (not converged)"))
    r = doc["rigid"]
    lines.append(f"rigid body: crossover {_fmt(r['crossover'], ' rad/s')}, "
                 f"phase margin {_fmt(r['phase_margin_deg'], ' deg')}, gain margin "
                 f"{_fmt(r['gain_margin_db'], ' dB')}"
                 + (f" (lower {_fmt(r['gain_margin_lower_db'], ' dB')})"
                    if r["gain_margin_lower_db"] is not None else ""))
    hf = doc["high_frequency"]
    if hf["gain_margin_db"] is not None:
        lines.append(f"above the modes: gain margin {_fmt(hf['gain_margin_db'], ' dB')}"
                     f" at {_fmt(hf['phase_crossover'], ' rad/s')}")
    lines.append("")
    head = (f"{'mode':>4}  {'omega':>9}  {'stabilized':>10}  {'peak dB':>8}  "
            f"{'margin':>12}  {'GM dB':>7}  {'c2 needs':>9}  {'c2 has':>7}  "
            f"{'closed-loop pole':>22}  ok")
    lines.append(head)
    for m in doc["modes"]:
        margin = (_fmt(m["attenuation_db"], " dB") if m["stabilization"] == "gain"
                  else _fmt(m["phase_margin_deg"], " deg"))
        pole = m["closed_loop_pole"]
        lines.append(
            f"{m['mode']:>4}  {_fmt(m['frequency']):>9}  {m['stabilization']:>10}  "
            f"{_fmt(m['peak_gain_db']):>8}  {margin:>12}  "
            f"{_fmt(m['gain_margin_db']):>7}  "
            f"{_fmt(m['required_c2_phase_deg'], '', 3):>9}  "
            f"{_fmt(m['c2_phase_deg'], '', 3):>7}  "
            f"{_fmt(pole[0]):>10} {_fmt(pole[1]):>10}j  "
            f"{'yes' if m['meets'] else 'NO'}")
    z = doc["zeros_B1"]
    lines.append("")
    lines.append(f"zeros of (RF)_b[delta; delta_c''] with c1, c3 (B-1): "
                 f"{len(z['zeros'])} finite, {z['at_infinity']} at infinity")
    for note in doc["notes"]:
        lines.append(f"note: {note}")
    return "\n".join(lines)


def _controller(arg: str):
    from booster_sym.inputs.controller import find_controller

    return find_controller(arg)


def run(args: argparse.Namespace, vehicle, with_warnings, emit, to_json) -> int:
    """Run ``loop`` (called by :func:`booster_sym.cli.app.main`).

    Parameters
    ----------
    args : argparse.Namespace
    vehicle : booster_sym.inputs.vehicle.Vehicle
    with_warnings, emit, to_json : callable
        The CLI's warning printer, stdout writer and strict-JSON encoder.

    Returns
    -------
    int
        0.
    """
    import sys

    from booster_sym.feedback.loop import Loop
    from booster_sym.feedback.verdicts import analyze_loop
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.loop_report import loop_json, write_loop_plots

    controller = _controller(args.controller)
    if args.out:
        from booster_sym.output.plots import plot_format

        plot_format(f"x.{args.format}")

    def work():
        loop = Loop(BoosterModel(vehicle, args.level), controller)
        analysis = analyze_loop(loop, args.gain_margin, args.phase_margin)
        doc = loop_json(loop, analysis, _table1(loop))
        files = write_loop_plots(loop, args.out, analysis, args.format) \
            if args.out else []
        return doc, files

    doc, files = with_warnings(work, vehicle.path)
    emit(to_json(doc) if args.json else loop_text(doc))
    for f in files:
        print(f"booster-sym: wrote {f}", file=sys.stderr)
    return 0


def _table1(loop) -> dict | None:
    """Table 1 phases of the loop's vehicle (the simplified levels; else None)."""
    from booster_sym.numeric.phases import singularity_phases

    if loop.model.level == "full":
        return None
    return singularity_phases(loop.model).to_json()
