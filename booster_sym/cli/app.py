"""Command line: ``booster-sym`` and ``python -m booster_sym``.

Sub-commands
------------
``derive --modes N [--check] [--json]``
    Regenerate Equation Summary A-2 and the Fig. 2 relating functions from
    A-1; ``--check`` compares them with the printed paper and fails on any
    disagreement not recorded in ``booster_sym/paper/errata.toml``.
``analyze [VEHICLE] [--level simplified|approximate|full] [--json] [--precision N]``
    Evaluate the Fig. 2 parameters, poles and zeros of a vehicle (default: the
    built-in example) and the successive root-locus steps of Summary 1.
``compare [VEHICLE] [--json]``
    Poles, zeros and frequency-response errors of the simplified and
    approximate models, and of each assumption alone, against the full A-1.
``latex --modes N --out DIR``
    Typeset Equation Summaries A-1, A-2, Fig. 2 and Summary 1 with the errata
    as footnotes (and compile them where a TeX engine exists).
``report [VEHICLE] [--out DIR]``
    The whole analysis of a vehicle as one standalone HTML page.
``export [VEHICLE] --format control|scipy|sympy|json|mat --out FILE``
    Write the relating functions (zeros, poles, gain) for other tools.
``locus [VEHICLE] --out DIR``
    Write the Fig. 4-style plot of every locus step.
``locus VEHICLE --vary NAME --from A --to B [--controller CTRL] [--what W]``
    The zeros (or closed-loop roots) traced versus any parameter, crossings
    of the imaginary axis bisected (:mod:`booster_sym.studies.paramlocus`).
``loop [VEHICLE] --controller CTRL [--level L] [--json] [--out DIR]``
    The closed loop: roots, stability, margins, per-mode verdicts
    (:mod:`booster_sym.cli.loop`).
``sweep PROFILE [--controller CTRL] [--step S] [--json] [--out DIR]``
    Frozen-time sweep along a flight, events bisected
    (:mod:`booster_sym.cli.sweep`).
``sensitivity [VEHICLE] [--controller CTRL] [--parameters a,b] [--json]``
    Derivatives of every zero and margin with respect to the vehicle's
    parameters, from the symbolic expressions, ranked
    (:mod:`booster_sym.cli.sensitivity`).
``placement VEHICLE --controller CTRL [--rate-stations A:B] [--blend XA,XB]``
    Verdicts and margins over a grid of gyro stations from the mode-shape
    tables (:mod:`booster_sym.cli.placement`).
``montecarlo VEHICLE|PROFILE --controller CTRL --dispersions FILE --samples N``
    The closed loop under dispersions, here or on Dask (``--workers K`` /
    ``--scheduler ADDRESS``) (:mod:`booster_sym.cli.montecarlo`).
``cache info|clear``
    Where the compiled models are cached, what is there; empty the cache.

Bad input gives one line on stderr and exit code 2: a vehicle file outside the
numeric domain too (:data:`booster_sym.inputs.vehicle.DOMAIN`). Every ``--json``
document is strict JSON (``null`` where a quantity does not exist, named in its
``warnings`` list). Every warning is printed once, on stderr.
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from collections.abc import Sequence

from booster_sym import __version__
from booster_sym.cli import options
from booster_sym.inputs.validate import InputError, OptionError

__all__ = ["main", "build_parser"]

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2
_VEHICLE_HELP = ("vehicle TOML file or shipped vehicle name (default: the built-in "
                 "example)")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit 2
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for documentation and tests).

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = _Parser(prog="booster-sym", description=(
        "Derive, check and evaluate the bending-mode coupling of a flexible "
        "booster after Hofmann & Kezer (MIT, 1962)."))
    parser.add_argument("--version", action="version", version=__version__)
    sub = parser.add_subparsers(dest="command", required=True,
                                parser_class=_Parser)

    d = sub.add_parser("derive", help="regenerate A-2 and Fig. 2 from A-1")
    d.add_argument("--modes", type=int, default=2, metavar="N",
                   help="number of bending modes (default 2)")
    d.add_argument("--check", action="store_true",
                   help="compare with the printed paper; exit 1 on an "
                        "unrecorded disagreement")
    d.add_argument("--json", action="store_true", help="print one JSON object")

    a = sub.add_parser("analyze", help="evaluate a vehicle")
    a.add_argument("vehicle", nargs="?", default=None,
                   help=_VEHICLE_HELP)
    a.add_argument("--level", "--model", dest="level",
                   choices=("simplified", "approximate", "full"),
                   default="simplified",
                   help="simplified = exact A-2 (default); approximate = the "
                        "paper's ≈ forms; full = the unsimplified A-1 (--model "
                        "is the old spelling)")
    a.add_argument("--input", choices=("delta", "delta_a"), default="delta",
                   help="full model only: nozzle angle (default) or actuator "
                        "output with the nozzle equation A1-9")
    a.add_argument("--output", choices=("delta_c2", "theta_dot_rg", "theta_dot_ig"),
                   default="delta_c2",
                   help="full model only: the loop signal delta_c'' (default) or "
                        "a gyro output")
    a.add_argument("--json", action="store_true", help="print one JSON object")
    a.add_argument("--controller", default=None, metavar="CTRL",
                   help="also the zeros of (RF)_b with the controller's c1 and c3 "
                        "(Appendix B) and their successive steps")
    a.add_argument("--precision", type=int, default=None, metavar="N",
                   help="find the zeros with mpmath at N decimal digits")

    c = sub.add_parser("compare", help="model levels against the unsimplified A-1")
    c.add_argument("vehicle", nargs="?", default=None,
                   help=_VEHICLE_HELP)
    c.add_argument("--json", action="store_true", help="print one JSON object")
    c.add_argument("--plot", default=None, metavar="FILE",
                   help="also write a Bode plot of the levels to FILE (PNG)")

    e = sub.add_parser("export", help="relating functions for numeric tools")
    e.add_argument("vehicle", nargs="?", default=None,
                   help=_VEHICLE_HELP)
    e.add_argument("--format", required=True,
                   choices=("control", "scipy", "sympy", "json", "mat"),
                   help="python-control / scipy.signal / sympy.physics.control "
                        "module, JSON, or MATLAB .mat")
    e.add_argument("--out", required=True, metavar="FILE", help="file to write")
    e.add_argument("--controller", default=None, metavar="CTRL",
                   help="also the loop PF_bcs and the closed loop "
                        "PF_bcs_theta_c_delta (proper) of this controller")
    e.add_argument("--level", "--model", dest="level",
                   choices=("simplified", "approximate"),
                   default="simplified",
                   help="simplified = exact A-2 (default); approximate = the "
                        "paper's ≈ forms (--model is the old spelling)")

    r = sub.add_parser("report", help="the whole analysis of a vehicle as HTML")
    r.add_argument("vehicle", nargs="?", default=None,
                   help=_VEHICLE_HELP)
    r.add_argument("--out", default="report", metavar="DIR",
                   help="directory for report.html and report.pdf (default ./report)")
    r.add_argument("--no-pdf", action="store_true",
                   help="HTML only, even where a TeX engine exists")
    r.add_argument("--controller", default=None, metavar="CTRL",
                   help="add the closed loop with this controller (file or "
                        "shipped name)")

    la = sub.add_parser("latex", help="typeset the equation summaries")
    la.add_argument("--modes", type=int, default=2, metavar="N",
                    help="number of bending modes (default 2)")
    la.add_argument("--out", default="latex", metavar="DIR",
                    help="directory for the .tex (and .pdf) files")
    la.add_argument("--no-pdf", action="store_true",
                    help="do not run pdflatex/lualatex even where one exists")

    lo = sub.add_parser("locus", help="Fig. 4-style plots of the successive loci")
    lo.add_argument("vehicle", nargs="?", default=None,
                    help=_VEHICLE_HELP)
    lo.add_argument("--out", default="locus", metavar="DIR",
                    help="directory for the PNG files (default ./locus)")
    lo.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate"),
                    default="simplified")
    lo.add_argument("--vary", default=None, metavar="NAME",
                    help="trace versus this parameter instead: a vehicle key "
                         "(lambda_rg_2, omega_1, SR_rd ...), a controller's (S_oc, "
                         "c2.pole_1, actuator.tau ...) or t over a profile")
    lo.add_argument("--from", dest="lo", type=options.number(),
                    default=None, metavar="A")
    lo.add_argument("--to", dest="hi", type=options.number(), default=None, metavar="B")
    lo.add_argument("--controller", default=None, metavar="CTRL",
                    help="with --vary: the loop (needed for --what closed-loop; its "
                         "c1/c3 enter the zeros)")
    lo.add_argument("--what", choices=("zeros", "closed-loop"), default="zeros",
                    help="with --vary: the zeros of (RF)_b or the closed-loop roots")
    lo.add_argument("--points", type=options.points, default=41, metavar="N",
                    help="with --vary: initial uniform values (refined)")
    lo.add_argument("--json", action="store_true",
                    help="with --vary: print one JSON object")
    from booster_sym.cli import loop as cli_loop

    cli_loop.add_parser(sub, _VEHICLE_HELP)
    from booster_sym.cli import sweep as cli_sweep

    cli_sweep.add_parser(sub)
    from booster_sym.cli import montecarlo as cli_montecarlo

    cli_montecarlo.add_parser(sub, _VEHICLE_HELP)
    from booster_sym.cli import sensitivity as cli_sensitivity

    cli_sensitivity.add_parser(sub, _VEHICLE_HELP)
    from booster_sym.cli import placement as cli_placement

    cli_placement.add_parser(sub, _VEHICLE_HELP)
    ca = sub.add_parser("cache", help="the disk cache of compiled models")
    ca.add_argument("action", choices=("info", "clear"),
                    help="info: directory and entries; clear: remove every entry")
    return parser


def _cache(args: argparse.Namespace) -> int:
    from booster_sym.numeric import cache

    if args.action == "clear":
        removed = cache.clear()
        print(f"removed {removed} cache file(s) from {cache.cache_dir()}")
    else:
        print(cache.info().as_text())
    return EXIT_OK


def _shown(path) -> str:
    """A path (or message) as printed: control characters escaped, one line."""
    from booster_sym._base.text import one_line as _one_line

    return _one_line(str(path))


def _emit(text: str) -> None:
    sys.stdout.write(text if text.endswith("\n") else text + "\n")


def _derive(args: argparse.Namespace) -> int:
    from booster_sym._base.levels import MAX_MODES
    from booster_sym.output.report import derive_json, derive_text

    if not 0 <= args.modes <= MAX_MODES:
        raise OptionError("--modes", f"must be between 0 and {MAX_MODES}")
    status = EXIT_OK
    check = None
    if args.check:
        from booster_sym.paper.check import check_against_paper

        check = check_against_paper(args.modes)
        if not check.ok:
            status = EXIT_FAIL
    if args.json:
        out = derive_json(args.modes)
        if check is not None:
            out["check"] = check.as_dict()
        _emit(_json(out))
    else:
        text = derive_text(args.modes)
        if check is not None:
            text += "\n" + check.as_text()
        _emit(text)
    return status


def _json(doc: dict) -> str:
    """The document as strict JSON: no NaN or Infinity (null, named in warnings)."""
    from booster_sym._base.jsondoc import strict_json

    return json.dumps(strict_json(doc), indent=2, allow_nan=False)


def _vehicle(path):
    """Load the vehicle; its validation warnings go to stderr, one line each.

    ``None`` is the built-in example; a name of a shipped vehicle that is not
    a file (``greensite_t072``, ``example_shapes``) is that vehicle.
    """
    from booster_sym.inputs.vehicle import find_vehicle

    return _with_warnings(lambda: find_vehicle(path))


_PRINTED: set = set()
"""The warnings printed in this run (by case where a warning names one)."""


def _with_warnings(fn, where: str = ""):
    """Run ``fn()``; print each warning it raised once, one line, on stderr.

    A warning that names a degenerate case (a
    :class:`~booster_sym.inputs.vehicle.VehicleWarning` or
    :class:`~booster_sym.numeric.fig2.ModelWarning` with a ``code``) is printed once
    per run and case (field and code): the vehicle's validation and the
    analyses name the same case once. Others are printed once per text.
    ``where`` (the vehicle file) prefixes a model warning's message.
    """
    from booster_sym._base.text import one_line as _one_line
    from booster_sym.numeric.fig2 import ModelWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = fn()
    for w in caught:
        msg = _one_line(str(w.message))
        code = getattr(w.message, "code", "")
        key = (getattr(w.message, "field", ""), code) if code else msg
        if key in _PRINTED:
            continue
        _PRINTED.add(key)
        if issubclass(w.category, ModelWarning) and where:
            msg = f"{_one_line(where)}: {msg}"
        print(f"booster-sym: warning: {msg}", file=sys.stderr)
    return out


def _analyze(args: argparse.Namespace) -> int:
    from booster_sym.output.report import analyze_json, analyze_text

    if args.precision is not None and not 16 <= args.precision <= 1000:
        raise OptionError("--precision", "must be between 16 and 1000 digits")
    controller = None
    if args.controller is not None:
        from booster_sym.inputs.controller import find_controller

        controller = find_controller(args.controller)
    vehicle = _vehicle(args.vehicle)
    if controller is not None:
        return _analyze_compensated(args, vehicle, controller)
    if args.level == "full":
        from booster_sym.output.report import full_json, full_text

        if args.precision is not None:
            raise OptionError("--precision", "is for the simplified and "
                              "approximate models")
        if args.json:
            text = _with_warnings(lambda: _json(
                full_json(vehicle, args.input, args.output)), vehicle.path)
        else:
            text = _with_warnings(lambda: full_text(vehicle, args.input, args.output),
                                  vehicle.path)
        _emit(text)
        return EXIT_OK
    if args.input != "delta":
        raise OptionError("--input", "delta_a needs --level full")
    if args.output != "delta_c2":
        raise OptionError("--output", "gyro outputs need --level full")
    try:
        if args.json:
            text = _with_warnings(lambda: _json(
                analyze_json(vehicle, args.level, args.precision)), vehicle.path)
        else:
            text = _with_warnings(lambda: analyze_text(vehicle, args.level,
                                                       args.precision), vehicle.path)
    except ArithmeticError as err:
        if args.precision is None or isinstance(err, ZeroDivisionError):
            raise  # not the mpmath route's own failure
        raise OptionError("--precision", f"the mpmath route cannot evaluate "
                          f"{_shown(vehicle.path)} ({_shown(err)}); the default "
                          "route answers without --precision") from None
    _emit(text)
    return EXIT_OK


def _analyze_compensated(args: argparse.Namespace, vehicle, controller) -> int:
    """``analyze --controller``: the usual document plus B-1 (its zeros, steps)."""
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.loop_report import compensated_json, compensated_text
    from booster_sym.output.report import (
        analyze_json,
        analyze_text,
        full_json,
        full_text,
    )

    if args.precision is not None:
        raise OptionError("--precision", "is not available with --controller")
    if args.level == "full" and (args.input != "delta" or args.output != "delta_c2"):
        raise OptionError("--controller", "B-1 is the delta -> delta_c'' transfer: "
                          "use --input delta --output delta_c2")

    def work():
        if args.level == "full":
            base = full_json(vehicle) if args.json else full_text(vehicle)
        else:
            base = (analyze_json(vehicle, args.level) if args.json
                    else analyze_text(vehicle, args.level))
        extra = compensated_json(BoosterModel(vehicle, args.level), controller)
        if args.json:
            return _json({**base, **extra})
        return base + "\n" + compensated_text(extra)

    _emit(_with_warnings(work, vehicle.path))
    return EXIT_OK


def _compare(args: argparse.Namespace) -> int:
    from booster_sym.numeric.compare import compare_json, compare_text

    if args.plot:
        from booster_sym.output.plots import plot_format

        try:
            plot_format(args.plot)
        except ValueError as err:
            raise OptionError("--plot", str(err)) from None
    vehicle = _vehicle(args.vehicle)
    if args.json:
        text = _with_warnings(lambda: _json(compare_json(vehicle)), vehicle.path)
    else:
        text = _with_warnings(lambda: compare_text(vehicle), vehicle.path)
    if args.plot:
        from booster_sym.output.plots import write_bode_levels

        path = _with_warnings(lambda: write_bode_levels(
            vehicle, args.plot, title=f"{vehicle.name}: model levels"), vehicle.path)
        print(f"booster-sym: wrote {_shown(path)}", file=sys.stderr)
    _emit(text)
    return EXIT_OK


def _export(args: argparse.Namespace) -> int:
    from pathlib import Path

    from booster_sym.export import write_export
    from booster_sym.numeric.model import BoosterModel

    suffix = {"json": ".json", "mat": ".mat"}.get(args.format, ".py")
    given = Path(args.out).suffix.lower() if args.out else ""
    if args.out and given != suffix:
        raise OptionError("--out", f"{_shown(args.out)}: the suffix "
                          f"{given or '(none)'!r} does not match --format "
                          f"{args.format} (write {suffix})")
    controller = None
    if args.controller is not None:
        from booster_sym.inputs.controller import find_controller

        controller = find_controller(args.controller)
    vehicle = _vehicle(args.vehicle)
    path = _with_warnings(lambda: write_export(BoosterModel(vehicle, args.level),
                                               args.format, args.out,
                                               controller=controller), vehicle.path)
    print(_shown(path))
    return EXIT_OK


def _report(args: argparse.Namespace) -> int:
    from booster_sym.output.html import write_report

    controller = None
    if args.controller is not None:
        from booster_sym.inputs.controller import find_controller

        controller = find_controller(args.controller)
    vehicle = _vehicle(args.vehicle)
    try:
        html_path, pdf_path = _with_warnings(
            lambda: write_report(vehicle, args.out, pdf=not args.no_pdf,
                                 controller=controller),
            vehicle.path)
    except RuntimeError as err:  # LaTeX failed: say so on one line
        print(f"booster-sym: error: report.pdf: {str(err).splitlines()[0]}",
              file=sys.stderr)
        return EXIT_FAIL
    print(_shown(html_path))
    if pdf_path is not None:
        print(_shown(pdf_path))
    elif not args.no_pdf:
        print("booster-sym: note: no pdflatex/lualatex found; wrote the HTML only",
              file=sys.stderr)
    return EXIT_OK


def _latex(args: argparse.Namespace) -> int:
    from booster_sym._base.levels import MAX_MODES
    from booster_sym.output.latex import compile_pdf, write_latex

    if not 0 <= args.modes <= MAX_MODES:
        raise OptionError("--modes", f"must be between 0 and {MAX_MODES}")
    tex = write_latex(args.modes, args.out)
    print(_shown(tex))
    if not args.no_pdf:
        try:
            pdf = compile_pdf(tex)
        except RuntimeError as err:
            print(f"booster-sym: error: {_shown(tex)}: LaTeX failed: "
                  f"{str(err).splitlines()[0]}", file=sys.stderr)
            return EXIT_FAIL
        if pdf is None:
            print("booster-sym: note: no pdflatex/lualatex found; wrote the .tex only",
                  file=sys.stderr)
        else:
            print(_shown(pdf))
    return EXIT_OK


def _locus(args: argparse.Namespace) -> int:
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.plots import write_locus_plots

    if args.vary is not None:
        return _parameter_locus(args)
    for flag, value in (("--from", args.lo), ("--to", args.hi), ("--json", args.json),
                        ("--controller", args.controller)):
        if value not in (None, False):
            raise OptionError(flag, "only with --vary")
    vehicle = _vehicle(args.vehicle)
    if vehicle.n_modes == 0:
        raise OptionError("modes", f"{vehicle.path} has no bending modes to add")
    steps = _with_warnings(lambda: BoosterModel(vehicle, args.level).locus(),
                           vehicle.path)
    for path in _with_warnings(lambda: write_locus_plots(steps, args.out),
                               vehicle.path):
        print(_shown(path))
    return EXIT_OK


def _parameter_locus(args: argparse.Namespace) -> int:
    """``locus --vary NAME --from A --to B``: a locus versus any parameter."""
    import math

    from booster_sym.output.plots import write_locus_plot
    from booster_sym.studies.paramlocus import (
        controller_parameters,
        parameter_locus,
    )

    for flag, value in (("--from", args.lo), ("--to", args.hi)):
        if value is None:
            raise OptionError(flag, "needed with --vary")
        if not math.isfinite(value):
            raise OptionError(flag, f"must be finite, got {value!r}")
    if args.lo == args.hi:
        raise OptionError("--to", "must differ from --from")
    controller = None
    if args.controller is not None:
        from booster_sym.inputs.controller import find_controller

        controller = _with_warnings(lambda: find_controller(args.controller))
    if args.what == "closed-loop" and controller is None:
        raise OptionError("--what", "closed-loop needs --controller")
    profile, vehicle = None, None
    from booster_sym.cli.montecarlo import _is_profile

    if args.vary == "t":
        if args.vehicle is None or not _is_profile(args.vehicle):
            raise OptionError("--vary", "t needs a flight profile (a .csv, a TOML "
                              "with [[rows]] or a shipped profile) as the source")
        from booster_sym.inputs.profile import find_profile

        profile = _with_warnings(lambda: find_profile(args.vehicle))
        lo_t, hi_t = float(profile.times[0]), float(profile.times[-1])
        for flag, value in (("--from", args.lo), ("--to", args.hi)):
            if not lo_t <= value <= hi_t:
                raise OptionError(flag, f"t = {value:g} is outside the profile "
                                  f"({lo_t:g} ... {hi_t:g} s)")
        where = profile.path
    else:
        vehicle = _vehicle(args.vehicle)
        where = vehicle.path
        if controller is not None:
            from booster_sym.inputs.controller import check_with

            check_with(controller, vehicle)
        valid = list(vehicle.values()) + (list(controller_parameters(controller))
                                          if controller is not None else [])
        if args.vary not in valid and not (controller is not None
                                           and args.vary.startswith("c")):
            from booster_sym._base.text import suggestion as _suggestion

            raise OptionError("--vary", f"unknown parameter {args.vary!r}"
                              + _suggestion(args.vary, valid, "parameters"))
    try:
        locus = _with_warnings(lambda: parameter_locus(
            vehicle, args.vary, args.lo, args.hi, controller=controller,
            what=args.what, level=args.level, points=args.points, profile=profile),
            where)
    except (KeyError, IndexError):
        raise OptionError("--vary", f"unknown parameter {args.vary!r}") from None
    from pathlib import Path

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    safe = "".join(ch if ch.isalnum() or ch in "_-" else "_" for ch in args.vary)
    files = []
    try:
        files.append(write_locus_plot(locus, out / f"locus_{safe}.png"))
    except ImportError:
        pass
    if args.json:
        _emit(_json(locus.to_json()))
    else:
        _emit(_parameter_locus_text(locus))
    for f in files:
        print(f"booster-sym: wrote {_shown(f)}", file=sys.stderr)
    return EXIT_OK


def _parameter_locus_text(locus) -> str:
    what = "zeros of (RF)_b[delta; delta_c'']" if locus.what == "zeros" else \
        "closed-loop roots"
    nominal = "" if locus.nominal is None else f" (nominal {locus.nominal:.6g})"
    lines = [f"{what} versus {locus.parameter}{nominal}: {len(locus.values)} values "
             f"from {locus.values[0]:.6g} to {locus.values[-1]:.6g}, "
             f"{locus.branches.shape[1]} branches"]
    if not locus.crossings:
        lines.append("no branch crosses the imaginary axis in this range")
    for c in locus.crossings:
        lines.append(f"  crosses the imaginary axis {c.direction} at "
                     f"{locus.parameter} = {c.value:.8g}: p = {c.root.imag:+.6g}j")
    for c in locus.meetings:
        lines.append(f"  a pair {'leaves' if c.direction == 'leaves' else 'arrives on'}"
                     f" the real axis at {locus.parameter} = {c.value:.8g}: "
                     f"p = {c.root.real:.6g}")
    return "\n".join(lines)


_OUTPUTS = {"export": ("out", "--out"), "report": ("out", "--out"),
            "locus": ("out", "--out"), "latex": ("out", "--out"),
            "compare": ("plot", "--plot"), "loop": ("out", "--out"),
            "sweep": ("out", "--out"), "montecarlo": ("out", "--out"),
            "placement": ("out", "--out")}
"""The output-path argument of each command: (attribute, option)."""


def _check_output_path(args: argparse.Namespace) -> None:
    """Refuse an output path no file can have (empty, or with a NUL byte).

    Checked before anything is computed or written, so that the refusal is
    one line naming the option (exit 2), not an exception from ``open``.
    """
    attr, option = _OUTPUTS.get(args.command, (None, None))
    value = getattr(args, attr, None) if attr else None
    if value is None:
        return
    if value == "":
        raise OptionError(option, "empty path")
    if "\0" in value:
        raise OptionError(option, f"{_shown(value)}: a path cannot contain a "
                          "NUL byte")


def _robust_streams() -> None:
    """Never fail on printing: unencodable characters are backslash-escaped.

    A vehicle name the terminal's encoding cannot show (a Cyrillic name on an
    ASCII or cp1252 console) or a path with undecodable bytes (argv's
    surrogate escapes on a strict UTF-8 stdout) would otherwise raise
    ``UnicodeEncodeError`` after the work is done.
    """
    for stream in (sys.stdout, sys.stderr):
        if getattr(stream, "errors", None) == "strict" and hasattr(stream,
                                                                   "reconfigure"):
            try:
                stream.reconfigure(errors="backslashreplace")
            except (AttributeError, ValueError, OSError):  # pragma: no cover
                pass


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit code: 0 success, 1 a failed check or tool, 2 bad input.
    """
    _robust_streams()
    args = build_parser().parse_args(argv)
    _PRINTED.clear()
    try:
        _check_output_path(args)
        if args.command == "derive":
            return _derive(args)
        if args.command == "locus":
            return _locus(args)
        if args.command == "compare":
            return _compare(args)
        if args.command == "export":
            return _export(args)
        if args.command == "report":
            return _report(args)
        if args.command == "latex":
            return _latex(args)
        if args.command == "loop":
            from booster_sym.cli import loop as cli_loop

            vehicle = _vehicle(args.vehicle)
            return cli_loop.run(args, vehicle, _with_warnings, _emit, _json)
        if args.command == "sweep":
            from booster_sym.cli import sweep as cli_sweep

            return cli_sweep.run(args, _with_warnings, _emit, _json)
        if args.command == "sensitivity":
            from booster_sym.cli import sensitivity as cli_sensitivity

            vehicle = _vehicle(args.vehicle)
            return cli_sensitivity.run(args, vehicle, _with_warnings, _emit, _json)
        if args.command == "placement":
            from booster_sym.cli import placement as cli_placement

            return cli_placement.run(args, _with_warnings, _emit, _json)
        if args.command == "montecarlo":
            from booster_sym.cli import montecarlo as cli_montecarlo

            return cli_montecarlo.run(args, _with_warnings, _emit, _json)
        if args.command == "cache":
            return _cache(args)
        return _analyze(args)
    except InputError as err:  # a file's field, or an option (OptionError)
        print(f"booster-sym: error: {_shown(err)}", file=sys.stderr)
        return EXIT_USAGE
    except (ArithmeticError, ValueError) as err:  # inside the numeric domain
        # (bad input is an InputError, above): a bug of the float64 route,
        # e.g. scipy's "array must not contain infs or NaNs", said on one line
        from booster_sym._base.text import one_line as _one_line

        where = (getattr(args, "vehicle", None) or getattr(args, "source", None)
                 or getattr(args, "profile", None) or "<built-in:example>")
        print(f"booster-sym: error: {_one_line(where)}: the float64 route failed "
              f"({type(err).__name__}: {_one_line(str(err))}); please report it",
              file=sys.stderr)
        return EXIT_FAIL
    except BrokenPipeError:  # e.g. piped into head: stop quietly
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except OSError as err:  # an output path that cannot be written
        where = err.filename or "output"
        print(f"booster-sym: error: {_shown(where)}: {_shown(err.strerror or err)}",
              file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
