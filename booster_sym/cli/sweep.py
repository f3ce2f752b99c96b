"""The ``sweep`` sub-command: frozen-time analysis along a flight profile.

``booster-sym sweep PROFILE [--controller CTRL] [--step S] [--out DIR] [--json]``
sweeps a profile file (:mod:`booster_sym.inputs.profile`; ``greensite`` names the
shipped one) with :func:`booster_sym.studies.sweep.sweep`: per time the cases and
zeros, with a controller the closed-loop stability and per-mode verdicts, and
the events (case, verdict and stability changes, bisected to
``--tolerance``). ``--controller greensite`` is Greensite's autopilot with
its gains *and* its bending filter varying in time
(:func:`booster_sym.studies.sweep.greensite_schedule`); any other controller (a file
or a shipped name) is used as given, its ``S_oc``/``SR_rd`` replaced by a
scheduled profile's. With ``--out``: ``sweep.csv`` (one row per time),
``sweep_tracks.png`` (pole-zero tracks), ``sweep_margins.png`` (margins
versus time, events marked) and ``sweep_summary.md``.
"""

from __future__ import annotations

import argparse
import csv
import io
import math
from pathlib import Path

import numpy as np

from booster_sym.cli import options
from booster_sym.inputs.validate import OptionError

__all__ = ["add_parser", "run", "sweep_text", "sweep_csv", "sweep_table",
           "summary_markdown",
           "write_outputs"]


def add_parser(sub) -> argparse.ArgumentParser:
    """Add ``sweep`` to the sub-command parsers.

    Parameters
    ----------
    sub : argparse._SubParsersAction

    Returns
    -------
    argparse.ArgumentParser
    """
    sp = sub.add_parser("sweep", help="frozen-time sweep along a flight profile, "
                                      "with events")
    sp.add_argument("profile", metavar="PROFILE",
                    help="profile file (.csv or .toml) or a shipped name "
                         "('greensite')")
    sp.add_argument("--controller", default=None, metavar="CTRL",
                    help="controller file, shipped name, or 'greensite' (the "
                         "autopilot varying in time)")
    sp.add_argument("--step", type=options.positive_seconds, default=None, metavar="S",
                    help="time step in s (default: the profile's rows)")
    sp.add_argument("--level", "--model", dest="level",
                    choices=("simplified", "approximate"), default="simplified")
    sp.add_argument("--tolerance", type=options.positive_seconds,
                    default=None, metavar="S",
                    help="bracket width of the bisected event times (default "
                         "0.001 s)")
    sp.add_argument("--no-verdicts", action="store_true",
                    help="closed-loop roots and stability only (faster)")
    sp.add_argument("--gain-margin", type=options.gain_margin,
                    default=6.0, metavar="DB")
    sp.add_argument("--phase-margin", type=options.phase_margin,
                    default=30.0, metavar="DEG")
    par = sp.add_mutually_exclusive_group()
    par.add_argument("--workers", type=options.workers, default=None, metavar="K",
                     help="evaluate chunks of times on a local Dask cluster of K "
                          "processes")
    par.add_argument("--scheduler", default=None, metavar="ADDRESS",
                     help="evaluate chunks of times on the Dask cluster at ADDRESS")
    sp.add_argument("--json", action="store_true", help="print one JSON object")
    sp.add_argument("--out", default=None, metavar="DIR",
                    help="write sweep.csv (and sweep.parquet where pyarrow is "
                         "installed), the plots and sweep_summary.md into DIR")
    return sp


def profile_and_controller(source: str, controller: str | None,
                           step: float | None, with_warnings):
    """The profile and its controller of ``sweep`` and ``montecarlo``, validated.

    Parameters
    ----------
    source : str
        A profile file or shipped name.
    controller : str or None
        A controller file or shipped name, or ``"greensite"`` (the scheduled
        autopilot, defined for 0 ... 150 s).
    step : float or None
        ``--step``: > 0 and finite (:data:`booster_sym.cli.options.positive_seconds`).
    with_warnings : callable
        The CLI's warning printer.

    Returns
    -------
    tuple
        ``(Profile, Controller or callable or None)``.

    Raises
    ------
    booster_sym.inputs.profile.ProfileError
        A bad profile or step, or the Greensite schedule outside its times.
    """
    from booster_sym.inputs.profile import ProfileError, find_profile


    profile = with_warnings(lambda: find_profile(source))
    span = float(profile.times[-1] - profile.times[0])
    if step is not None and span / step >= options.MAX_TIMES:
        raise OptionError("--step", f"{step:g} s gives {span / step:.3g} "
                           f"times over the profile's {span:g} s; at most "
                           f"{options.MAX_TIMES}")
    ctrl = with_warnings(lambda: _controller(controller))
    if controller == "greensite" and (profile.times[0] < 0
                                      or profile.times[-1] > 150):
        raise ProfileError(profile.path, "t", "the controller 'greensite' is "
                           "defined for 0 ... 150 s")
    return profile, ctrl


def _controller(arg: str | None):
    if arg is None:
        return None
    if arg == "greensite":
        from booster_sym.studies.sweep import greensite_schedule

        return greensite_schedule
    from booster_sym.inputs.controller import find_controller

    return find_controller(arg)


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.6g}" if math.isfinite(x) else "-"
    return str(x)


def sweep_text(result) -> str:
    """A human-readable summary of a :class:`~booster_sym.studies.sweep.SweepResult`.

    Parameters
    ----------
    result : SweepResult

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    t = result.times
    lines = [f"profile {_one_line(result.profile.name)}: {len(t)} times, "
             f"{t[0]:g} ... {t[-1]:g} s, {result.profile.n_modes} mode(s), level "
             f"{result.level}"]
    for i in range(result.profile.n_modes):
        seen = sorted({int(c) for c in result.cases[:, i]})
        lines.append(f"mode {i + 1}: cases {_cases(seen)}")
    if result.controlled:
        ns = int(np.sum(result.stable))
        lines.append(f"closed loop stable at {ns} of {len(t)} times")
    lines.append(f"events (bisected to {result.tolerance:g} s): {len(result.events)}")
    for e in result.events:
        mode = "" if e.mode is None else f" mode {e.mode}"
        lines.append(f"  t = {e.t:.6g} s: {e.kind}{mode}: {_fmt(e.before)} -> "
                     f"{_fmt(e.after)}")
    return "\n".join(lines)


def _num(x) -> float:
    return math.nan if x is None else float(x)


def _cases(seen) -> str:
    return ", ".join(str(c) if c else "undefined" for c in seen)


def _margin(m) -> float:
    x = m.attenuation_db if m.stabilization == "gain" else m.phase_margin_deg
    return math.nan if x is None else float(x)


def sweep_csv(result) -> str:
    """One CSV row per time: Fig. 2, cases, poles, zeros, closed-loop verdicts.

    Parameters
    ----------
    result : SweepResult

    Returns
    -------
    str
    """
    head, rows = _sweep_rows(result)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    for row in rows:
        w.writerow([_fmt(float(x)) if isinstance(x, (float, np.floating)) else x
                    for x in row])
    return buf.getvalue()


def sweep_table(result) -> dict[str, np.ndarray]:
    """The columns of :func:`sweep_csv` as arrays (for Parquet).

    Parameters
    ----------
    result : SweepResult

    Returns
    -------
    dict of str to numpy.ndarray
        Floats (``nan`` where none), integers, and the stabilization strings.
    """
    head, rows = _sweep_rows(result)
    out = {}
    for j, name in enumerate(head):
        col = [r[j] for r in rows]
        if name.startswith("stabilization_"):
            out[name] = np.array(col, dtype=str)
        elif name.startswith(("case_", "meets_")) or name == "stable":
            out[name] = np.array(col, dtype=np.int64)
        else:
            out[name] = np.array([math.nan if x is None else float(x) for x in col])
    return out


def _sweep_rows(result) -> tuple[list[str], list[list]]:
    n = result.profile.n_modes
    f = result.fig2
    head = ["t", "S_theta", "omega_z0_sq", "I_E"]
    for i in range(1, n + 1):
        head += [f"a_bar_{i}", f"omega_z_sq_{i}", f"S_q_{i}", f"case_{i}",
                 f"slope_ratio_{i}", f"frequency_ratio_{i}", f"pole_{i}_re",
                 f"pole_{i}_im"]
    nz = result.zeros.shape[1]
    head += [f"zero_{j}_{part}" for j in range(1, nz + 1) for part in ("re", "im")]
    if result.controlled:
        head += ["stable", "max_real_closed_loop"]
        if result.modes is not None:
            head += ["rigid_phase_margin_deg", "rigid_gain_margin_db"]
            for i in range(1, n + 1):
                head += [f"stabilization_{i}", f"margin_{i}", f"gain_margin_db_{i}",
                         f"peak_gain_db_{i}", f"meets_{i}"]
    rows = []
    for k, t in enumerate(result.times):
        row = [t, f.S_theta[k], f.omega_z0_sq[k], f.I_E[k]]
        for i in range(n):
            pole = result.poles[k, 2 + 2 * i]
            row += [f.a_bar[k, i], f.omega_z_sq[k, i], f.S_q[k, i],
                    int(result.cases[k, i]), result.slope_ratio[k, i],
                    result.frequency_ratio[k, i], pole.real, pole.imag]
        for z in result.zeros[k]:
            row += [z.real, z.imag]
        if result.controlled:
            r = result.closed_loop_poles[k]
            row += [int(bool(result.stable[k])), float(np.nanmax(r.real))]
            if result.modes is not None:
                rg = result.rigid[k]
                row += [_num(rg.phase_margin_deg), _num(rg.gain_margin_db)]
                for m in result.modes[k]:
                    row += [m.stabilization, _margin(m),
                            math.nan if m.gain_margin_db is None else m.gain_margin_db,
                            m.peak_gain_db, int(m.meets)]
        rows.append(row)
    return head, rows


def summary_markdown(result) -> str:
    """The Markdown summary of a sweep (every number from ``result``).

    Parameters
    ----------
    result : SweepResult

    Returns
    -------
    str
    """
    from booster_sym._base.text import one_line as _one_line

    t = result.times
    lines = [f"# Sweep of {_one_line(result.profile.name)}", "",
             f"Generated by `booster-sym sweep`. {len(t)} frozen times from "
             f"{t[0]:g} to {t[-1]:g} s, level `{result.level}`; the profile is "
             "interpolated linearly between its rows.", ""]
    if result.profile.source:
        lines += [f"Source: {_one_line(result.profile.source)}", ""]
    lines += ["| mode | cases seen | frequency ratio (min ... max) |", "|---|---|---|"]
    for i in range(result.profile.n_modes):
        seen = sorted({int(c) for c in result.cases[:, i]})
        fr = result.frequency_ratio[:, i]
        rng = (f"{np.nanmin(fr):.4g} ... {np.nanmax(fr):.4g}"
               if np.isfinite(fr).any() else "-")
        lines.append(f"| {i + 1} | {_cases(seen)} | {rng} |")
    lines.append("")
    if result.controlled:
        lines.append(f"Closed loop stable at {int(np.sum(result.stable))} of "
                     f"{len(t)} times.")
        if result.modes is not None:
            for i in range(result.profile.n_modes):
                ms = [m[i] for m in result.modes]
                kinds = sorted({m.stabilization for m in ms})
                worst = min(ms, key=lambda m: (_margin(m) if math.isfinite(_margin(m))
                                               else math.inf))
                lines.append(f"Mode {i + 1}: {'/'.join(kinds)}-stabilized; smallest "
                             f"margin {_fmt(_margin(worst))} "
                             f"({'dB' if worst.stabilization == 'gain' else 'deg'}) "
                             f"at t = {worst_t(result, i, worst):g} s.")
        lines.append("")
    lines += [f"## Events (bisected to {result.tolerance:g} s)", ""]
    if not result.events:
        lines.append("None: no case, verdict or stability change between the "
                     "sweep times.")
    else:
        lines += ["| t (s) | kind | mode | from | to |", "|---|---|---|---|---|"]
        for e in result.events:
            lines.append(f"| {e.t:.6g} | {e.kind} | {_fmt(e.mode)} | "
                         f"{_fmt(e.before)} | {_fmt(e.after)} |")
    lines += ["", "Figures: `sweep_tracks.png` (pole-zero tracks), "
              "`sweep_margins.png` (margins versus time, events marked)."]
    return "\n".join(lines) + "\n"


def worst_t(result, i: int, worst) -> float:
    """The time of a mode's verdict ``worst`` in ``result``.

    Parameters
    ----------
    result : SweepResult
    i : int
        0-based mode.
    worst : ModeVerdict

    Returns
    -------
    float
    """
    for k, m in enumerate(result.modes):
        if m[i] is worst:
            return float(result.times[k])
    return math.nan


def write_outputs(result, out: str | Path) -> list[Path]:
    """Write the CSV, the plots (where matplotlib exists) and the summary.

    Parameters
    ----------
    result : SweepResult
    out : str or Path
        Directory.

    Returns
    -------
    list of Path
    """
    from booster_sym._base.io import atomic_write_text

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    files = [atomic_write_text(out / "sweep.csv", sweep_csv(result))]
    from booster_sym._base.io import atomic_write_table, have_pyarrow

    if have_pyarrow():
        files.append(atomic_write_table(out / "sweep", sweep_table(result),
                                        parquet=True))
    try:
        from booster_sym.output.plots import require_matplotlib, save_figure

        plt = require_matplotlib()
    except ImportError:
        plt = None
    if plt is not None:
        t = result.times
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
        z = result.zeros
        ok = np.isfinite(z)
        zt = np.broadcast_to(t[:, None], z.shape)[ok]
        sc = ax1.scatter(z[ok].real, z[ok].imag, c=zt, s=6, marker="o", cmap="viridis",
                         label="zeros")
        p = result.poles
        pt = np.broadcast_to(t[:, None], p.shape)
        ax1.scatter(p.real.ravel(), p.imag.ravel(), c=pt.ravel(), s=10, marker="x",
                    cmap="viridis", label="poles")
        if result.controlled:
            r = result.closed_loop_poles
            okr = np.isfinite(r)
            rt = np.broadcast_to(t[:, None], r.shape)[okr]
            ax1.scatter(r[okr].real, r[okr].imag, c=rt, s=6, marker="s",
                        cmap="plasma", label="closed-loop roots")
        ax1.axvline(0, color="0.6", lw=0.6)
        ax1.set_xlabel("Re p (1/s)")
        ax1.set_ylabel("Im p (1/s)")
        ax1.legend(fontsize=7)
        fig.colorbar(sc, ax=ax1, label="t (s)")
        ax2.scatter(zt, np.abs(z[ok]), s=4, label="|zero|")
        ax2.scatter(pt.ravel(), np.abs(p.ravel()), s=4, marker="x", label="|pole|")
        ax2.legend(fontsize=7)
        ax2.set_yscale("log")
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("magnitude (rad/s)")
        ax1.set_title("pole-zero tracks", fontsize=9)
        ax2.set_title("zero and pole magnitudes versus time", fontsize=9)
        fig.tight_layout()
        files.append(save_figure(fig, out / "sweep_tracks.png"))
        fig, ax = plt.subplots(figsize=(8, 4.5))
        if result.controlled and result.modes is not None:
            ax.plot(t, [_num(r.phase_margin_deg) for r in result.rigid], "k-", lw=0.8,
                    label="rigid-body phase margin (deg)")
            for i in range(result.profile.n_modes):
                ax.plot(t, [_margin(m[i]) for m in result.modes], label=f"mode {i + 1} "
                        "margin (deg phase / dB attenuation)")
        for i in range(result.profile.n_modes):
            ax.plot(t, result.frequency_ratio[:, i] * 10, "--", lw=0.8,
                    label=f"mode {i + 1}: 10 x omega sqrt(a_bar)/omega_z")
        for e in result.events:
            ax.axvline(e.t, color={"case": "C3", "verdict": "C4",
                                   "stability": "k"}[e.kind], ls=":", lw=1)
            ax.annotate(f"{e.kind}", (e.t, 1), xycoords=("data", "axes fraction"),
                        rotation=90, fontsize=7, va="top")
        ax.set_xlabel("t (s)")
        ax.set_title("margins versus time (events dotted)", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(True, lw=0.3)
        fig.tight_layout()
        files.append(save_figure(fig, out / "sweep_margins.png"))
    files.append(atomic_write_text(out / "sweep_summary.md", summary_markdown(result)))
    return files


def run(args: argparse.Namespace, with_warnings, emit, to_json) -> int:
    """Run ``sweep`` (called by :func:`booster_sym.cli.app.main`).

    Parameters
    ----------
    args : argparse.Namespace
    with_warnings, emit, to_json : callable
        The CLI's warning printer, stdout writer and strict-JSON encoder.

    Returns
    -------
    int
        0.

    Raises
    ------
    booster_sym.inputs.profile.ProfileError
        A bad profile, step or tolerance (exit 2 from the command line).
    """
    import sys

    from booster_sym.studies.sweep import TOLERANCE, sweep, sweep_json

    profile, controller = profile_and_controller(args.profile, args.controller,
                                                 args.step, with_warnings)
    tol = TOLERANCE if args.tolerance is None else args.tolerance  # > 0: the parser's
    scale = max(abs(float(profile.times[0])), abs(float(profile.times[-1])), 1.0)
    if tol < 1e-12 * scale:
        raise OptionError("--tolerance", f"{tol:g} s is below the "
                           f"resolution of the profile's times (at least "
                           f"{1e-12 * scale:g} s)")
    result = with_warnings(lambda: sweep(
        profile, controller, step=args.step, level=args.level,
        gain_margin_db=args.gain_margin, phase_margin_deg=args.phase_margin,
        verdicts=not args.no_verdicts, tolerance=tol, progress=True,
        workers=args.workers, scheduler=args.scheduler),
        profile.path)
    files = write_outputs(result, args.out) if args.out else []
    emit(to_json(sweep_json(result)) if args.json else sweep_text(result))
    for f in files:
        print(f"booster-sym: wrote {f}", file=sys.stderr)
    return 0
