"""The closed loop as a reviewer reads it: strict JSON and figures.

:func:`loop_json` is the ``--json`` output of ``booster-sym loop``;
:func:`write_loop_plots` writes the locus versus ``S_oc``, the loop's Bode
plot with the margins marked and a Nichols chart.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from booster_sym._base.jsondoc import finite_or_none as _f
from booster_sym._base.jsondoc import finite_pair as _pair
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop, gain_locus
from booster_sym.output.plots import _plot_text, _save, plot_format, require_matplotlib
from booster_sym.output.report import steps_json

__all__ = ["compensated_json", "compensated_text", "loop_json", "locus_range",
           "write_loop_plots"]


def _zeros_json(z) -> dict:
    """The ``zeros_B1`` object of a :class:`~booster_sym.feedback.loop.Zeros_B1`."""
    return {"zeros": [_pair(x) for x in z.values],
            "zeros_error_bound": [_f(b) for b in z.error_bounds],
            "at_infinity": int(z.at_infinity), "expected": int(z.expected)}


def loop_json(loop: Loop, analysis: dict | None = None,
              table1: list | None = None) -> dict:
    """The loop's verdict as strict-JSON data (the ``loop --json`` keys).

    Parameters
    ----------
    loop : Loop
    analysis : dict, optional
        :func:`booster_sym.feedback.verdicts.analyze_loop` of ``loop`` (computed if
        not given).
    table1 : list, optional
        Table 1 entries (strict-JSON dicts), when computed.

    Returns
    -------
    dict
        ``vehicle``, ``level``, ``controller``, ``closed_loop_poles``
        (``[re, im]``), ``stable``, ``rhp_open_loop_poles``,
        ``nyquist_encirclements``, ``nyquist_converged``, ``rigid``
        (``gain_margin_db``, ``gain_margin_lower_db``, ``phase_margin_deg``,
        ``crossover``, ``phase_crossover``, ``band``), ``modes`` (one per
        mode: ``mode``, ``stabilization`` ``"phase"`` or ``"gain"``,
        ``gain_margin_db``, ``phase_margin_deg``, ``attenuation_db``,
        ``frequency``, ``required_c2_phase_deg`` and the rest of
        :meth:`~booster_sym.feedback.verdicts.ModeVerdict.to_json`), ``zeros_B1``
        (the zeros of ``(RF)_b`` with c1 and c3: ``zeros``,
        ``zeros_error_bound``, ``at_infinity``, ``expected``), ``table1``,
        ``notes``.
    """
    a = analyze_loop(loop) if analysis is None else analysis
    z = loop.zeros()
    ny = a["nyquist"]
    return {
        "vehicle": loop.model.name,
        "level": loop.model.level,
        "controller": loop.controller.to_dict(),
        "SR_rd": _f(loop.SR_rd),
        "closed_loop_poles": [_pair(r) for r in a["closed_loop_poles"]],
        "stable": bool(a["stable"]),
        "rhp_open_loop_poles": int(a["rhp_open_loop_poles"]),
        "nyquist_encirclements": int(ny.encirclements),
        "nyquist_converged": bool(ny.converged),
        "rigid": a["rigid"].to_json(),
        "modes": [m.to_json() for m in a["modes"]],
        "high_frequency": {k: (_f(v) if not isinstance(v, list) else
                               [_f(x) for x in v])
                           for k, v in a["high_frequency"].items()},
        "arrivals": [{"zero": _pair(x["zero"]), "arrival_deg": _f(x["arrival_deg"])}
                     for x in a["arrivals"]],
        "zeros_B1": _zeros_json(z),
        "table1": table1,
        "notes": list(a["notes"]),
    }


def compensated_json(model, controller) -> dict:
    """``analyze --controller``: the zeros of B-1 and its successive steps.

    Parameters
    ----------
    model : BoosterModel
        One vehicle (the steps exist at the simplified levels).
    controller : Controller
        Its c1 and c3 (and ``SR_rd``) enter B-1.

    Returns
    -------
    dict
        ``controller`` (its tables), ``zeros_B1`` (``zeros``,
        ``zeros_error_bound``, ``at_infinity``, ``expected`` = 2n + u + v + 3),
        ``steps_B1`` (as ``steps``: ``mode``, ``K``, ``criterion``, ``k``,
        ``criterion_monic``, ``cancelled``, ``zeros``; ``[]`` at the full level).
    """
    from booster_sym.numeric.locus import successive_locus

    loop = Loop(model, controller)
    z = loop.zeros()
    steps = []
    if loop.model.level != "full" and loop.model.n_modes:
        steps = successive_locus(loop.model, compensation=(loop.c1, loop.c3))
    return {
        "controller": controller.to_dict(),
        "zeros_B1": _zeros_json(z),
        "steps_B1": steps_json(steps),
    }


def compensated_text(doc: dict) -> str:
    """The text of :func:`compensated_json` (appended to ``analyze``).

    Parameters
    ----------
    doc : dict

    Returns
    -------
    str
    """
    z = doc["zeros_B1"]
    lines = ["", f"  with the controller {doc['controller']['name']}'s c1 and c3 "
             f"(Appendix B): {len(z['zeros'])} finite zeros, {z['at_infinity']} at "
             f"infinity (2n + u + v + 3 = {z['expected']}):"]
    for (re_, im), b in zip(z["zeros"], z["zeros_error_bound"], strict=True):
        lines.append(f"    {re_:+.6g} {im:+.6g}j" + ("" if b is None else
                                                      f"   (+- {b:.1e})"))
    for s in doc["steps_B1"]:
        lines.append(f"  step (B-1): mode {s['mode']}  K = "
                     + ("-" if s["K"] is None else f"{s['K']:+.4g}"))
    return "\n".join(lines)


def locus_range(loop: Loop) -> tuple[float, float]:
    """The ``S_oc`` range of the locus: the controller's, else 0 to 3 ``S_oc``.

    Parameters
    ----------
    loop : Loop

    Returns
    -------
    lo, hi : float
    """
    rng = loop.controller.S_oc_range
    if rng is not None:
        return float(rng[0]), float(rng[1])
    k = 3.0 * loop.S_oc
    return (min(k, 0.0), max(k, 0.0))


def write_loop_plots(loop: Loop, out_dir: str | os.PathLike, analysis: dict | None
                     = None, fmt: str = "png") -> list[Path]:
    """Write ``loop_locus``, ``loop_bode`` and ``loop_nichols`` into ``out_dir``.

    Parameters
    ----------
    loop : Loop
    out_dir : str or os.PathLike
        Created if missing.
    analysis : dict, optional
        :func:`booster_sym.feedback.verdicts.analyze_loop` of ``loop``.
    fmt : {"png", "pdf", "svg"}

    Returns
    -------
    list of Path
        The files written (atomically).
    """
    out = Path(out_dir)
    plot_format(out / f"x.{fmt}")
    plt = require_matplotlib()
    a = analyze_loop(loop) if analysis is None else analysis
    out.mkdir(parents=True, exist_ok=True)
    title = _plot_text(f"{loop.model.name or 'vehicle'} ({loop.model.level}), "
                       f"S_oc = {loop.S_oc:g}")
    written = []

    # locus versus S_oc: the whole plane, then a zoom on each bending pole
    lo, hi = locus_range(loop)
    gains, branches = gain_locus(loop, lo, hi)
    modes = a["modes"]
    fig, axes = plt.subplots(1, 1 + len(modes), figsize=(4.2 * (1 + len(modes)), 5.0),
                             squeeze=False)
    p0 = loop.open_loop_poles()
    zs = loop.open_loop_zeros()
    r = a["closed_loop_poles"]
    start = branches[np.argmin(np.abs(gains)), :]  # the gain nearest 0
    for k, ax in enumerate(axes[0]):
        for j in range(branches.shape[1]):
            b = branches[:, j]
            ax.plot(b.real, b.imag, lw=1.0)
        ax.plot(p0.real, p0.imag, "x", color="k", label="open-loop poles")
        ax.plot(zs.real, zs.imag, "o", mfc="none", color="k",
                label="open-loop zeros")
        ax.plot(r.real, r.imag, "s", ms=4, color="tab:red",
                label=f"S_oc = {loop.S_oc:g}")
        ax.axvline(0.0, color="k", lw=0.5)
        ax.grid(True, lw=0.3, alpha=0.5)
        ax.set_xlabel("Re p (1/s)")
        if k == 0:
            rig = a["rigid"]
            top = 3 * max(rig.crossover or 1.0, 1.0)
            ax.set_xlim(-1.5 * top, 0.75 * top)
            ax.set_ylim(-0.1 * top, 1.5 * top)
            ax.set_ylabel("Im p (1/s)")
            ax.set_title("rigid body", fontsize=9)
            ax.legend(fontsize=7, loc="lower left")
            continue
        m = modes[k - 1]
        pole = complex(np.asarray(p0)[np.argmin(np.abs(p0 - m.closed_loop_pole))])
        j = int(np.nanargmin(np.abs(start - pole)))
        b = branches[:, j]
        b = b[np.isfinite(b) & (np.abs(b - pole) < 0.3 * abs(pole))]
        span = max(float(np.max(np.abs(b - pole))) if len(b) else 0.0,
                   abs(m.closed_loop_pole - pole), 0.01 * abs(pole))
        ax.set_xlim(pole.real - 1.5 * span, pole.real + 1.5 * span)
        ax.set_ylim(pole.imag - 1.5 * span, pole.imag + 1.5 * span)
        ax.set_title(f"mode {m.mode}: {m.stabilization}-stabilized", fontsize=9)
    fig.suptitle(f"{title}; locus for S_oc from {lo:g} to {hi:g}", fontsize=9)
    written.append(_finish(plt, fig, out / f"loop_locus.{fmt}"))

    # Bode with margins
    w, h = a["grid"], a["response"]
    mag = 20 * np.log10(np.abs(h))
    ph = np.degrees(np.unwrap(np.angle(h)))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    ax1.semilogx(w, mag, lw=1.0)
    ax1.axhline(0.0, color="k", lw=0.5)
    ax2.semilogx(w, ph, lw=1.0)
    for k in range(-6, 6):
        if ph.min() <= -180.0 + 360 * k <= ph.max():
            ax2.axhline(-180.0 + 360 * k, color="k", lw=0.3, ls=":")
    rig = a["rigid"]
    if rig.crossover is not None:
        ax1.axvline(rig.crossover, color="tab:green", lw=0.8,
                    label=f"rigid PM {rig.phase_margin_deg:.1f} deg")
    if rig.phase_crossover is not None:
        ax1.axvline(rig.phase_crossover, color="tab:purple", lw=0.8,
                    label=f"rigid GM {rig.gain_margin_db:.1f} dB")
    for m in a["modes"]:
        text = (f"mode {m.mode}: gain-stab., {m.attenuation_db:.1f} dB"
                if m.stabilization == "gain" else
                f"mode {m.mode}: phase-stab., PM "
                + ("n/a" if m.phase_margin_deg is None
                   else f"{m.phase_margin_deg:.1f} deg"))
        ax1.axvspan(*m.band, alpha=0.08, color="tab:orange" if
                    m.stabilization == "phase" else "tab:blue")
        ax1.annotate(text, (m.frequency, m.peak_gain_db), fontsize=7,
                     xytext=(3, 3), textcoords="offset points")
    ax1.set_ylabel("|(PF)_bcs| (dB)")
    ax2.set_ylabel("phase (deg)")
    ax2.set_xlabel("omega (rad/s)")
    ax1.set_title(title, fontsize=9)
    ax1.legend(fontsize=7, loc="lower left")
    for ax_ in (ax1, ax2):
        ax_.grid(True, which="both", lw=0.3, alpha=0.5)
    written.append(_finish(plt, fig, out / f"loop_bode.{fmt}"))

    # Nichols
    fig, ax = plt.subplots(figsize=(6.5, 6.0))
    ax.plot(np.remainder(ph, 360.0) - 360.0, mag, lw=0.8)
    ax.plot([-180.0], [0.0], "r+", ms=12, label="-1")
    ax.set_xlabel("phase (deg)")
    ax.set_ylabel("gain (dB)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, lw=0.3, alpha=0.5)
    written.append(_finish(plt, fig, out / f"loop_nichols.{fmt}"))
    return written


def _finish(plt, fig, target: Path) -> Path:
    try:
        fig.tight_layout()
        return _save(fig, target, dpi=110)
    finally:
        plt.close(fig)
