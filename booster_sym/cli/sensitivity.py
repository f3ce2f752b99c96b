"""The ``sensitivity`` sub-command: what the zeros and the margins depend on.

``booster-sym sensitivity [VEHICLE] [--controller CTRL] [--level L]
[--parameters a,b,...] [--top K] [--json]`` prints the derivatives of the zeros
of ``(RF)_b[delta; delta_c'']`` and, with a controller, of the loop's margins
with respect to the vehicle parameters (from the symbolic Fig. 2 expressions,
:mod:`booster_sym.feedback.sensitivity`), ranked by their relative size.
"""

from __future__ import annotations

import argparse
import math

from booster_sym.cli import options
from booster_sym.inputs.validate import OptionError

__all__ = ["add_parser", "parse_parameters", "sensitivity_text", "run"]

DEFAULT_TOP = 10
"""Rows per table in the text output without ``--top``."""


def add_parser(sub, vehicle_help: str) -> argparse.ArgumentParser:
    """Add ``sensitivity`` to the sub-command parsers.

    Parameters
    ----------
    sub : argparse._SubParsersAction
    vehicle_help : str

    Returns
    -------
    argparse.ArgumentParser
    """
    sp = sub.add_parser("sensitivity",
                        help="derivatives of the zeros and margins with respect "
                             "to the vehicle parameters, ranked")
    sp.add_argument("vehicle", nargs="?", default=None, help=vehicle_help)
    sp.add_argument("--controller", default=None, metavar="CTRL",
                    help="controller TOML file or shipped name: the margins too")
    sp.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate"), default="simplified",
                    help="the model level (the symbolic Fig. 2 derivatives)")
    sp.add_argument("--parameters", default=None, metavar="a,b,...",
                    help="comma-separated vehicle keys (T, m, ..., omega_1, "
                         "lambda_rg_2, ...; default every booster and mode "
                         "constant)")
    sp.add_argument("--top", type=options.top, default=None, metavar="K",
                    help=f"rows per ranked table (default {DEFAULT_TOP} in the "
                         "text, all in --json)")
    sp.add_argument("--json", action="store_true", help="print one JSON object")
    return sp


def parse_parameters(text: str | None) -> list[str] | None:
    """The ``--parameters`` list: names split on commas, blanks dropped.

    Parameters
    ----------
    text : str or None

    Returns
    -------
    list of str or None
        None where the option was not given (every parameter).

    Raises
    ------
    booster_sym.inputs.validate.OptionError
        The option given with no name in it.
    """
    if text is None:
        return None
    names = [s.strip() for s in text.split(",") if s.strip()]
    if not names:
        raise OptionError("--parameters", f"no parameter given in {text!r}")
    return names


def _g(x: float | None, digits: int = 4) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    return f"{x:.{digits}g}"


def _z(pair) -> str:
    re_, im = pair
    if re_ is None or im is None:
        return "-"
    return f"{re_:.5g}{'+' if im >= 0 else '-'}{abs(im):.5g}j"


def sensitivity_text(doc: dict, top: int | None = None) -> str:
    """The ranked tables of a sensitivity document, as text.

    The document is :func:`booster_sym.feedback.sensitivity.sensitivity_document`'s.

    Parameters
    ----------
    doc : dict
        The document.
    top : int, optional
        Rows per table (default :data:`DEFAULT_TOP`).

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    k = DEFAULT_TOP if top is None else max(int(top), 0)
    ctrl = doc["controller"]
    lines = [f"vehicle {_one_line(doc['vehicle'])} at level {doc['level']}"
             + (f", controller {_one_line(ctrl)}" if ctrl is not None else "")
             + f": {len(doc['parameters'])} parameter(s)"]
    zrows = [r for r in doc["ranked"] if r["kind"] == "zero"][:k]
    lines.append("")
    lines.append(f"zeros of (RF)_b[delta; delta_c'']: {len(doc['zeros'])}; most "
                 "sensitive (|theta/|z| dz/dtheta|, one of each conjugate pair)")
    lines.append(f"{'zero':>10}  {'value':>22}  {'parameter':>12}  "
                 f"{'dz/dtheta':>24}  {'relative':>10}")
    for r in zrows:
        lines.append(f"{r['margin']:>10}  {_z(r['value']):>22}  "
                     f"{r['parameter']:>12}  {_z(r['derivative']):>24}  "
                     f"{_g(r['relative']):>10}")
    if ctrl is not None:
        mrows = [r for r in doc["ranked"] if r["kind"] == "margin"][:k]
        lines.append("")
        lines.append("margins: most sensitive (theta/|M| dM/dtheta; theta dM/dtheta "
                     "is the change for a 100 % change of theta, to first order)")
        lines.append(f"{'margin':>30}  {'value':>9}  {'parameter':>12}  "
                     f"{'dM/dtheta':>11}  {'relative':>10}  {'theta dM/dth':>12}")
        values = doc["values"]
        for r in mrows:
            theta = values.get(r["parameter"])
            scaled = None if theta is None or r["derivative"] is None else \
                theta * r["derivative"]
            lines.append(f"{r['margin']:>30}  {_g(r['value']):>9}  "
                         f"{r['parameter']:>12}  {_g(r['derivative']):>11}  "
                         f"{_g(r['relative']):>10}  {_g(scaled):>12}")
        missing = [m["margin"] for m in doc["margins"] if m["value"] is None]
        if missing:
            lines.append(f"not in this loop: {', '.join(missing)}")
    for note in doc["warnings"]:
        if not note.split(": ", 1)[1].startswith("null"):
            lines.append(f"note: {note}")
    return "\n".join(lines)


def run(args: argparse.Namespace, vehicle, with_warnings, emit, to_json) -> int:
    """Run ``sensitivity`` (called by :func:`booster_sym.cli.app.main`).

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

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        An unknown parameter name (one line naming it) or a bad controller:
        the command line's exit code 2.
    """
    from booster_sym.feedback.sensitivity import parameter_names, sensitivity_document
    from booster_sym.numeric.model import BoosterModel

    model = BoosterModel(vehicle, args.level)
    names = parameter_names(model, parse_parameters(args.parameters))
    controller = None
    if args.controller is not None:
        from booster_sym.inputs.controller import find_controller

        controller = find_controller(args.controller)

    def work():
        loop = None
        if controller is not None:
            from booster_sym.feedback.loop import Loop

            loop = Loop(model, controller)
        return sensitivity_document(model, loop, names,
                                    args.top if args.json else None)

    doc = with_warnings(work, vehicle.path)
    emit(to_json(doc) if args.json else sensitivity_text(doc, args.top))
    return 0
