"""The ``placement`` sub-command: where to put the rate and integrating gyros.

``booster-sym placement VEHICLE --controller CTRL [--rate-stations=A:B[:N]]
[--integrating-stations=A:B[:N]] [--blend XA,XB] [--shift DX] [--out DIR]
[--json]``: the vehicle file carries each mode's shape table (``stations``,
``phi``, ``lambda``: :mod:`booster_sym.inputs.modeshape`); every pair of stations of
the grid is evaluated (:func:`booster_sym.studies.placement.placement`).
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from booster_sym.cli import options
from booster_sym.inputs.validate import OptionError

__all__ = ["add_parser", "placement_text", "run"]


def add_parser(sub, vehicle_help: str) -> argparse.ArgumentParser:
    """Add ``placement`` to the sub-command parsers.

    Parameters
    ----------
    sub : argparse._SubParsersAction
    vehicle_help : str

    Returns
    -------
    argparse.ArgumentParser
    """
    pp = sub.add_parser("placement", help="gyro stations: verdicts and margins over "
                        "a grid of rate and integrating gyro stations")
    pp.add_argument("vehicle", help="vehicle TOML file with mode-shape tables "
                    "(stations, phi, lambda in each [[modes]]), or a shipped one "
                    "('example_shapes')")
    pp.add_argument("--controller", required=True, metavar="CTRL",
                    help="controller file or shipped name; with --profile also "
                         "'greensite' (the autopilot scheduled in time)")
    pp.add_argument("--rate-stations", default=None, metavar="A:B[:N]",
                    help="rate-gyro stations, m from the c.m. toward the nose "
                         "(default: the tables' span, 41 points); with --blend "
                         "the blend ratios (default 0:1:41)")
    pp.add_argument("--integrating-stations", default=None, metavar="A:B[:N]")
    pp.add_argument("--blend", default=None, metavar="XA,XB",
                    help="two rate gyros at XA and XB blended: the first axis is "
                         "the blend ratio")
    pp.add_argument("--shift", type=options.number(), default=0.0, metavar="DX",
                    help="robustness: the mode shapes moved by -DX and +DX (m)")
    pp.add_argument("--profile", default=None, metavar="PROFILE",
                    help="along a flight: the profile's vehicle at --times (the "
                         "shapes drifting by --shift over the flight); the worst "
                         "time counts")
    pp.add_argument("--times", default=None, metavar="T1,T2,...",
                    help="with --profile (default: 5 times over the profile)")
    pp.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate"), default="simplified")
    pp.add_argument("--gain-margin", type=options.gain_margin,
                    default=6.0, metavar="DB")
    pp.add_argument("--phase-margin", type=options.phase_margin,
                    default=30.0, metavar="DEG")
    pp.add_argument("--json", action="store_true", help="print one JSON object")
    pp.add_argument("--out", default=None, metavar="DIR",
                    help="write placement.json and placement_map.png into DIR")
    return pp


def _range(text: str | None, option: str, default: tuple[float, float]
           ) -> np.ndarray:

    if text is None:
        return np.linspace(default[0], default[1], 41)
    parts = text.split(":")
    try:
        nums = [float(x) for x in parts]
    except ValueError:
        raise OptionError(option, f"expected A:B or A:B:N, got {text!r}"
                           ) from None
    if len(nums) not in (2, 3) or not all(math.isfinite(x) for x in nums):
        raise OptionError(option, f"expected A:B or A:B:N, got {text!r}")
    n = 41 if len(nums) == 2 else nums[2]
    if n != int(n) or not 2 <= n <= 401:
        raise OptionError(option, f"N must be an integer 2 ... 401, got "
                           f"{parts[2]!r}")
    if not nums[0] < nums[1]:
        raise OptionError(option, "needs A < B")
    return np.linspace(nums[0], nums[1], int(n))


def placement_text(doc: dict) -> str:
    """The human-readable summary of :func:`~.studies.placement.placement_json`.

    Parameters
    ----------
    doc : dict

    Returns
    -------
    str
    """
    m = doc["map"]
    axis = "blend_ratios" if doc["blend"] else "rate_stations"
    stable = np.array(m["stable"])
    lines = [f"{len(m[axis])} x {len(m['integrating_stations'])} pairs: stable at "
             f"{int(stable.sum())}"]
    worst = np.array([[np.nan if x is None else x for x in row]
                      for row in m["worst_normalized_margin"]])
    meets = np.nan_to_num(worst, nan=-np.inf) >= 1
    lines.append(f"every mode meets its requirement at {int((meets & stable).sum())}")
    r = doc["recommended"]
    if r is None:
        lines.append("no stable pair: nothing to recommend")
        return "\n".join(lines)
    first = (f"blend ratio {r['blend_ratio']:.4g} of the rate gyros at "
             f"{r['rate_stations'][0]:g} and {r['rate_stations'][1]:g} m"
             if doc["blend"] else f"rate gyro at {r['rate_station']:.4g} m")
    lines.append(f"recommended: {first}, integrating gyro at "
                 f"{r['integrating_station']:.4g} m (worst-mode margin / "
                 f"requirement {r['worst_normalized_margin']:.3g}"
                 + (f"; {r['worst_normalized_margin_shifted']:.3g} at the worst "
                    "time of the flight" if doc.get("profile") else
                    f"; {r['worst_normalized_margin_shifted']:.3g} with the shapes "
                    f"moved by +-{doc['shift']:g} m" if doc["shift"] else "") + ")")
    for a in r["margins"]:
        label = (f"t = {a['t']:g} s" if "t" in a else f"shift {a['shift']:+g} m")
        parts = []
        for x in a["modes"]:
            value = float("nan") if x["margin"] is None else x["margin"]
            unit = " dB" if x["stabilization"] == "gain" else " deg"
            parts.append(f"mode {x['mode']} {x['stabilization']} {value:.3g}{unit}")
        verdict = "stable" if a["stable"] else "UNSTABLE"
        lines.append(f"  {label}: {verdict}; {', '.join(parts)}")
    return "\n".join(lines)


def run(args: argparse.Namespace, with_warnings, emit, to_json) -> int:
    """Run ``placement`` (called by :func:`booster_sym.cli.app.main`).

    Parameters
    ----------
    args : argparse.Namespace
    with_warnings, emit, to_json : callable

    Returns
    -------
    int
        0.

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        A bad vehicle, shape table, controller or range (exit 2).
    """
    from pathlib import Path

    from booster_sym.inputs.controller import check_with, find_controller
    from booster_sym.inputs.vehicle import VehicleError, find_vehicle
    from booster_sym.output.plots import write_placement_plot
    from booster_sym.studies.placement import (
        placement,
        placement_json,
    )

    vehicle = with_warnings(lambda: find_vehicle(args.vehicle))
    shapes = list(vehicle.shapes)
    if args.controller == "greensite" and args.profile is not None:
        from booster_sym.studies.sweep import greensite_schedule

        controller = greensite_schedule  # the autopilot scheduled in time
    else:
        controller = with_warnings(lambda: find_controller(args.controller))
        check_with(controller, vehicle)
    n = len(vehicle.modes)
    if n == 0:
        raise VehicleError(vehicle.path, "modes", "no bending modes to place gyros for")
    for i in range(1, n + 1):
        if i > len(shapes) or shapes[i - 1] is None:
            raise VehicleError(vehicle.path, f"modes[{i}].stations", "missing: "
                               "placement needs every mode's shape table")
    lo = max(s.span()[0] for s in shapes[:n]) + abs(args.shift)
    hi = min(s.span()[1] for s in shapes[:n]) - abs(args.shift)
    if not lo < hi:
        raise OptionError("--shift", "leaves no station inside every "
                           "shape table")
    blend = None
    if args.blend is not None:
        try:
            blend = tuple(float(x) for x in args.blend.split(","))
        except ValueError:
            blend = ()
        if len(blend) != 2 or not all(lo <= x <= hi for x in blend):
            raise OptionError("--blend", f"two stations XA,XB within "
                               f"{lo:g} ... {hi:g} m, got {args.blend!r}")
    rs = _range(args.rate_stations, "--rate-stations",
                (0.0, 1.0) if blend else (lo, hi))
    xs = _range(args.integrating_stations, "--integrating-stations", (lo, hi))
    for option, arr in (("--integrating-stations", xs),) + (
            () if blend else (("--rate-stations", rs),)):
        if arr[0] < lo - 1e-12 or arr[-1] > hi + 1e-12:
            raise OptionError(option, f"outside the shape tables ({lo:g} ... "
                               f"{hi:g} m with the shift)")
    if blend and (rs[0] < 0 or rs[-1] > 1):
        raise OptionError("--rate-stations", "blend ratios must "
                           "be in [0, 1]")
    profile = times = None
    if args.profile is not None:
        from booster_sym.inputs.profile import ProfileError, find_profile

        profile = with_warnings(lambda: find_profile(args.profile))
        if profile.n_modes != n:
            raise ProfileError(profile.path, "modes", f"{profile.n_modes} modes, the "
                               f"vehicle's shape tables {n}")
        if args.times is not None:
            try:
                times = [float(x) for x in args.times.split(",")]
            except ValueError:
                raise OptionError("--times", f"expected numbers T1,T2,..."
                                   f", got {args.times!r}") from None
            lo_t, hi_t = float(profile.times[0]), float(profile.times[-1])
            if not all(math.isfinite(x) and lo_t <= x <= hi_t for x in times):
                raise OptionError("--times", f"within the profile "
                                   f"({lo_t:g} ... {hi_t:g} s)")
    elif args.times is not None:
        raise OptionError("--times", "only with --profile")
    result = with_warnings(lambda: placement(
        vehicle, shapes, controller, rs, xs, blend=blend, shift=args.shift,
        level=args.level, gain_margin_db=args.gain_margin,
        phase_margin_deg=args.phase_margin, profile=profile, times=times),
        vehicle.path)
    doc = placement_json(result)
    doc["profile"] = None if profile is None else profile.name
    files = []
    if args.out:
        from booster_sym._base.io import atomic_write_text

        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        files.append(atomic_write_text(out / "placement.json", to_json(doc) + "\n"))
        try:
            files.append(write_placement_plot(result, out / "placement_map.png"))
        except ImportError:
            pass
    emit(to_json(doc) if args.json else placement_text(doc))
    for f in files:
        print(f"booster-sym: wrote {f}", file=sys.stderr)
    return 0
