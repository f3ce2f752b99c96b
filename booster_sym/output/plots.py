"""Figures in the style of the paper: Fig. 4 root-locus steps, Bode plots of levels.

Plotting is kept apart from computing: every function takes results of
:mod:`booster_sym.numeric.locus` or :class:`booster_sym.numeric.model.BoosterModel`
objects
and writes files. matplotlib is an optional dependency (``pip install
booster-sym[plot]``), imported only when a figure is drawn; the Agg backend is
used, so no display is needed.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from booster_sym._base.io import atomic_write
from booster_sym.numeric.locus import LocusStep

__all__ = ["plot_locus_step", "write_locus_plots", "require_matplotlib",
           "write_bode_levels", "PLOT_FORMATS", "plot_format", "save_figure",
           "write_flight_errors", "plot_fig6", "write_locus_plot",
           "write_placement_plot"]

PLOT_FORMATS: tuple[str, ...] = ("png", "pdf", "svg")
"""File formats of the figures, named by the file suffix."""

_NO_DATES = {"pdf": {"CreationDate": None}, "svg": {"Date": None}}
"""savefig metadata per format: no time stamp, so equal figures are equal files."""


def plot_format(path: str | os.PathLike) -> str:
    """The figure format of ``path``, from its suffix (``.png``, ``.pdf``, ``.svg``).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.

    Returns
    -------
    str
        ``"png"``, ``"pdf"`` or ``"svg"`` (the suffix in lower case).

    Raises
    ------
    ValueError
        One line naming ``path`` if its suffix is none of these.
    """
    suffix = Path(path).suffix
    fmt = suffix[1:].lower()
    if fmt not in PLOT_FORMATS:
        what = f"unknown plot format {suffix!r}" if suffix else "no file suffix"
        raise ValueError(f"{os.fspath(path)}: {what}; use "
                         + ", ".join("." + f for f in PLOT_FORMATS))
    return fmt


def _save(fig, path: str | os.PathLike, dpi: int) -> Path:
    """Write ``fig`` to ``path`` atomically, in the format of its suffix.

    No time stamp, and for SVG fixed element ids: the same figure gives the
    same file.
    """
    import matplotlib

    fmt = plot_format(path)

    def write(tmp: str) -> None:
        with matplotlib.rc_context({"svg.hashsalt": "booster-sym"}):
            fig.savefig(tmp, dpi=dpi, format=fmt, metadata=_NO_DATES.get(fmt))

    return atomic_write(path, write)


def _plot_text(text: str) -> str:
    """``text`` as a figure can show it.

    Control characters are made visible (:func:`booster_sym.output.latex.printable`)
    and a character the figure font has no glyph for is written ``[U+XXXX]``,
    so a title neither shows empty boxes nor makes matplotlib warn (with the
    raw character in the message).
    """
    from matplotlib import font_manager, rcParams
    from matplotlib.ft2font import FT2Font

    from booster_sym._base.text import printable

    text = printable(text)
    if text.isascii():
        return text
    try:
        font = font_manager.findfont(font_manager.FontProperties(
            family=rcParams["font.family"]))
        have = set(FT2Font(font).get_charmap())
    except Exception:  # pragma: no cover - no usable font: keep the text
        return text
    return "".join(c if c.isascii() or ord(c) in have else f"[U+{ord(c):04X}]"
                   for c in text)


def save_figure(fig, path: str | os.PathLike, fmt: str = "png", dpi: int = 100):
    """Write a figure atomically and close it (also on failure).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or os.PathLike
    fmt : {"png", "pdf", "svg"}
    dpi : int

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    import matplotlib.pyplot as plt

    from booster_sym._base.io import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=fmt))
    finally:
        plt.close(fig)
    return Path(path)


def require_matplotlib():
    """Import matplotlib with the Agg backend, or raise a clear ImportError.

    Returns
    -------
    module
        ``matplotlib.pyplot``.
    """
    try:
        import matplotlib
    except ImportError as err:  # pragma: no cover - depends on the install
        raise ImportError("plots need matplotlib: pip install 'booster-sym[plot]'"
                          ) from err
    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _arrow(ax, path: np.ndarray, color: str) -> None:
    fin = path[np.isfinite(path)]
    if len(fin) < 3:
        return
    steps = np.abs(np.diff(fin))
    if steps.sum() == 0:
        return
    cum = np.concatenate([[0], np.cumsum(steps)])
    k = int(np.searchsorted(cum, cum[-1] / 2))
    k = min(max(k, 1), len(fin) - 1)
    a, b = fin[k - 1], fin[k]
    if a == b:
        return
    ax.annotate("", xy=(b.real, b.imag), xytext=(a.real, a.imag),
                arrowprops=dict(arrowstyle="-|>", color=color, lw=1.2))


def plot_locus_step(step: LocusStep, ax=None, title: str | None = None):
    """Draw one locus step: poles x, open-loop zeros o, branches, final zeros.

    The real axis is drawn on a symmetric-log scale so that lightly damped
    roots near the imaginary axis and real roots far from it are both visible.

    Parameters
    ----------
    step : LocusStep
        One step of :meth:`booster_sym.numeric.model.BoosterModel.locus`.
    ax : matplotlib.axes.Axes, optional
        Where to draw (default a new figure).
    title : str, optional
        Axes title (default: the mode added, the modes already included and
        the criterion with ``K_j``).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    plt = require_matplotlib()
    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 7.0))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, br in enumerate(step.branches):
        if br.fixed:
            continue
        c = colors[k % len(colors)]
        fin = br.path[np.isfinite(br.path)]
        ax.plot(fin.real, fin.imag, "-", color=c, lw=1.3)
        _arrow(ax, br.path, c)
    P, Z = step.poles, step.open_loop_zeros
    ax.plot(P.real, P.imag, "x", color="k", ms=9, mew=2, label="open-loop poles (A)")
    ax.plot(Z.real, Z.imag, "o", mfc="none", color="k", ms=9, mew=1.5,
            label="open-loop zeros (B)")
    doubles = Z[np.abs(Z) == 0]
    if len(doubles) >= 2:
        ax.annotate(f"{len(doubles)}", (0, 0), textcoords="offset points",
                    xytext=(6, 6), fontsize=9)
    zf = step.zeros
    ax.plot(zf.real, zf.imag, "s", color="tab:red", ms=6,
            label=f"zeros after step ({len(zf)})")
    for c in step.common:
        ax.plot(c.real, c.imag, "D", mfc="none", color="tab:green", ms=11,
                label="cancelled factor")
    allpts = np.concatenate([P, Z, zf])
    allpts = allpts[np.isfinite(allpts)]
    lin = max(1e-3, 0.02 * float(np.abs(allpts).max(initial=1.0)))
    ax.set_xscale("symlog", linthresh=lin)
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(0, color="0.6", lw=0.6)
    ax.set_xlabel("real part (1/s), symmetric-log scale")
    ax.set_ylabel("imaginary part (rad/s)")
    crit = ("no criterion (K does not exist)" if step.criterion is None
            or step.K is None or not np.isfinite(step.K) else
            f"{step.criterion}° criterion (K = {step.K:.4g})")
    ax.set_title(_plot_text(title) if title else f"Mode {step.mode} added to "
                 f"{list(step.included) or 'rigid body'}: {crit}", fontsize=10)
    handles, labels = ax.get_legend_handles_labels()
    seen: dict[str, object] = {}
    for h, lab in zip(handles, labels, strict=True):
        seen.setdefault(lab, h)
    ax.legend(seen.values(), seen.keys(), fontsize=8, loc="lower left")
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    return ax


def write_locus_plots(steps: Sequence[LocusStep], out_dir: str | os.PathLike,
                      stem: str = "locus_step", fmt: str = "png") -> list[Path]:
    """Write one figure per step (``locus_step_1.png`` ...) into ``out_dir``.

    Files are written to a temporary name and renamed
    (:func:`booster_sym._base.io.atomic_write`), so a failure leaves no
    half-written file.

    Parameters
    ----------
    steps : sequence of LocusStep
        The steps of :meth:`booster_sym.numeric.model.BoosterModel.locus`, in order.
    out_dir : str or os.PathLike
        Directory of the PNG files (created if missing).
    stem : str
        File name stem.
    fmt : {"png", "pdf", "svg"}
        File format, and suffix of the file names.

    Returns
    -------
    list of Path
        The files written, ``<stem>_1.<fmt>`` ... one per step.

    Raises
    ------
    ValueError
        For a format other than :data:`PLOT_FORMATS`.
    OSError
        If ``out_dir`` cannot be made or written (naming it or the file).
    """
    out = Path(out_dir)
    plot_format(out / f"{stem}_1.{fmt}")
    plt = require_matplotlib()
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for k, step in enumerate(steps, start=1):
        fig, ax = plt.subplots(figsize=(6.0, 7.0))
        plot_locus_step(step, ax)
        fig.tight_layout()
        target = out / f"{stem}_{k}.{fmt}"
        try:
            _save(fig, target, dpi=110)
        finally:
            plt.close(fig)
        written.append(target)
    return written


def _bode_models(source, levels) -> tuple[object, list]:
    """The base model of ``source`` and the models named or given by ``levels``."""
    from booster_sym.numeric.compare import _ONE
    from booster_sym.numeric.model import as_model

    base = as_model(source, "full", stacklevel=5, **_ONE)
    models = []
    for lev in levels:
        if not isinstance(lev, str):
            models.append(as_model(lev, "full", stacklevel=5, **_ONE))
        elif lev in ("full", "simplified", "approximate"):
            models.append(base.with_level(lev))
        else:  # an assumption's name: the full model with it alone
            models.append(base.with_level("full", assumptions=(lev,)))
    return base, models


def write_bode_levels(source, path: str | os.PathLike,
                      levels: Sequence = ("full", "simplified", "approximate"),
                      title: str = "") -> Path:
    """Bode magnitude and phase of ``delta_c''/delta`` for several models.

    The frequency grid is dense around every bending resonance and
    tail-wags-dog frequency.

    Parameters
    ----------
    source : BoosterModel or Vehicle
        The vehicle (a model of any level stands for its vehicle). A values
        dict is still accepted for one release, with a DeprecationWarning.
    path : str or os.PathLike
        The file to write (atomically), in the format of its suffix:
        ``.png``, ``.pdf`` or ``.svg``.
    levels : sequence of BoosterModel or str
        The curves: models of the vehicle (legend: ``model.label``), or level
        names (``"full"``, ``"simplified"``, ``"approximate"``, or an
        assumption's name for the full model with it alone) taken from
        ``source``.
    title : str
        Figure title (default: a generic one).

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    ValueError
        If the suffix of ``path`` is not one of :data:`PLOT_FORMATS` (checked
        before anything is computed).
    OSError
        If ``path`` cannot be written (naming ``path``).
    """
    plot_format(path)
    plt = require_matplotlib()
    base, models = _bode_models(source, levels)
    w = base.frequency_grid(points=600, dense=120, width=0.03, lo=0.1,
                            hi_factor=5.0)
    fig, (am, ap) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for model, style in zip(models, ("-", "--", ":", "-.", "-"), strict=False):
        h = model.frequency_response(w)
        am.semilogx(w, 20 * np.log10(np.abs(h)), style, label=model.label, lw=1.2)
        ap.semilogx(w, np.degrees(np.unwrap(np.angle(h))), style, label=model.label,
                    lw=1.2)
    am.set_ylabel("|delta_c''/delta| (dB)")
    ap.set_ylabel("phase (deg)")
    ap.set_xlabel("frequency (rad/s)")
    for ax in (am, ap):
        ax.grid(True, which="both", lw=0.3)
        for x in base.mode_array("omega"):
            ax.axvline(x, color="0.8", lw=0.6)
    am.legend(fontsize=8)
    am.set_title(_plot_text(title) if title else
                 "Model levels: (RF)_b[delta; delta_c''] on p = j omega", fontsize=10)
    fig.tight_layout()
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        _save(fig, target, dpi=100)
    finally:
        plt.close(fig)
    return target


def write_flight_errors(rows: Sequence, path: str | os.PathLike) -> Path | None:
    """The model levels' errors along the flight, with the dynamic pressure.

    Parameters
    ----------
    rows : sequence of booster_sym.studies.flight.FlightRow
        The sweep, at least one row.
    path : str or os.PathLike
        The PNG to write.

    Returns
    -------
    Path or None
        The file written, or None where matplotlib is not installed.
    """
    from booster_sym.studies.flight import METRICS

    try:
        plt = require_matplotlib()
    except ImportError:
        return None
    t = np.array([r.t for r in rows])
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for ax, (key, label) in zip(axes, METRICS[1:4], strict=True):  # hf, gain, lf
        for level, style in (("simplified", "-"), ("approximate", "--")):
            ax.semilogy(t, [max(getattr(r, f"{key}_{level}"), 1e-17)
                            for r in rows], style, label=level)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, which="both", lw=0.3)
        ax2 = ax.twinx()
        ax2.plot(t, [r.Q / 1e3 for r in rows], color="0.6", lw=0.8)
        ax2.set_ylabel("Q (kPa)", color="0.5", fontsize=8)
    axes[0].legend(fontsize=8)
    axes[0].set_title("Simplified and approximate models against the full A-1, "
                      "Greensite's vehicle", fontsize=10)
    axes[-1].set_xlabel("flight time (s)")
    fig.tight_layout()
    png = Path(path)
    try:
        atomic_write(png, lambda tmp: fig.savefig(tmp, dpi=100, format="png"))
    finally:
        plt.close(fig)
    return png


def plot_fig6(results: Mapping[str, tuple], path,
              dpi: int = 110):
    """Draw the six loci (full view and a zoom on the bending pole) to a file.

    Parameters
    ----------
    results : mapping
        :func:`booster_sym.feedback.compensation.reproduce_fig6`'s output:
        per panel label the loop and its
        :class:`~booster_sym.feedback.compensation.CompensationVerdict`.
    path : str or os.PathLike
        ``.png``, ``.pdf`` or ``.svg``.
    dpi : int, default 110

    Returns
    -------
    pathlib.Path
        The file written.
    """
    plt = require_matplotlib()
    rows = [("a", "b"), ("c", "d"), ("e", "f")]
    fig, axes = plt.subplots(3, 4, figsize=(18, 12.5))
    for r, pair in enumerate(rows):
        for c, label in enumerate(pair):
            if label not in results:
                axes[r, 2 * c].set_visible(False)
                axes[r, 2 * c + 1].set_visible(False)
                continue
            loop, v = results[label]
            _fig6_panel(axes[r, 2 * c], axes[r, 2 * c + 1], label, loop, v)
    fig.suptitle("Fig. 6(a-f) regenerated: closed-loop roots versus S_oc "
                 f"(S_oc from {results[next(iter(results))][1].gains[0]:g} to 0), "
                 "one bending mode, first-order actuator lag, fixed (SR)_rd",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    out = _save(fig, path, dpi)
    plt.close(fig)
    return out


def _fig6_panel(ax, zoom, label: str, loop, v) -> None:
    from booster_sym.feedback.compensation import SITUATIONS

    s = SITUATIONS[label]
    pb = v.bending_pole
    wb = abs(pb)
    poles = loop.open_loop_poles()
    zeros = loop.open_loop_zeros()
    g, B = v.gains, v.branches
    useful = np.zeros(len(g), bool) if v.useful_range is None else \
        (g > v.useful_range[0]) & (g < 0)
    colour = "tab:green" if v.correct else "tab:red"
    for a, full in ((ax, True), (zoom, False)):
        for j in range(B.shape[1]):
            br = B[:, j]
            if j == v.bending:
                a.plot(br.real, br.imag, color="0.75", lw=1.2)
                a.plot(np.where(useful, br.real, np.nan), np.where(useful, br.imag,
                                                                   np.nan),
                       color=colour, lw=2.4)
            else:
                a.plot(br.real, br.imag, color="tab:blue", lw=0.9)
        a.plot(poles.real, poles.imag, "kx", ms=8, mew=1.6)
        a.plot(zeros.real, zeros.imag, "o", mfc="none", mec="k", ms=7)
        a.axvline(0.0, color="0.4", lw=0.6)
        a.axhline(0.0, color="0.4", lw=0.6)
        if v.useful_range is not None:
            k = int(np.argmin(np.abs(g - max(v.useful_range[0], g[0]))))
            end = B[k, v.bending]
            a.plot([end.real], [end.imag], "s", color=colour, ms=5)
        if full:
            a.set_xlim(-0.8 * wb, 0.35 * wb)
            a.set_ylim(-0.05 * wb, 1.3 * wb)
        else:
            br = B[:, v.bending]
            sel = useful if useful.any() else np.isfinite(br)
            pts = np.concatenate([br[sel], [pb]])
            if abs(pb.real) < 2 * np.ptp(pts.real):     # show the imaginary axis
                pts = np.append(pts, complex(0.0, pb.imag))
            span = max(np.ptp(pts.real), np.ptp(pts.imag), 2e-4 * wb)
            cx = 0.5 * (pts.real.min() + pts.real.max())
            cy = 0.5 * (pts.imag.min() + pts.imag.max())
            a.set_xlim(cx - 0.75 * span, cx + 0.75 * span)
            a.set_ylim(cy - 0.75 * span, cy + 0.75 * span)
            d = 0.3 * span * np.exp(1j * math.radians(v.departure_deg))
            a.annotate("", xy=(pb.real + d.real, pb.imag + d.imag),
                       xytext=(pb.real, pb.imag),
                       arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.5})
        a.set_xlabel("Re p (1/s)")
        a.set_ylabel("Im p (rad/s)")
        a.grid(True, lw=0.3)
    comp = "with 2nd-order low pass c2" if s.compensated else "c2 = 1"
    verdict = "correctly compensated" if v.correct else "NOT correctly compensated"
    ax.set_title(f"({label}) Fig. 5 case {s.case}, {comp}", fontsize=10)
    rng = "none" if v.useful_range is None else f"({v.useful_range[0]:.2f}, 0)"
    if not math.isfinite(v.max_shift):
        shift = ""
    elif v.correct:
        shift = f", Re down to {v.min_real:.2g}"
    else:
        shift = f", Re shift up to {v.max_shift:+.2g}"
    zoom.set_title(f"({label}) {verdict}\n"
                   f"departs {v.departure_deg:.0f} deg; S_oc in {rng}{shift}",
                   fontsize=9, color=colour)


def write_locus_plot(locus, path: Any, fmt: str = "png") -> Any:
    """The branches coloured by the parameter, crossings and meetings marked.

    Parameters
    ----------
    locus : booster_sym.studies.paramlocus.ParameterLocus
    path : str or Path
        The file (its suffix should match ``fmt``).
    fmt : {"png", "pdf", "svg"}

    Returns
    -------
    pathlib.Path
    """
    from matplotlib.collections import LineCollection

    plt = require_matplotlib()

    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5))
    v = locus.values
    norm = plt.Normalize(float(np.min(v)), float(np.max(v)))
    z_all = locus.branches[np.isfinite(locus.branches)]
    # robust limits: a root passing through infinity must not flatten the rest
    big = float(np.percentile(np.abs(z_all), 90)) if len(z_all) else 1.0
    lim = 1.3 * max(big, 1e-12)
    for ax, zoom in zip(axes, (False, True), strict=True):
        for j in range(locus.branches.shape[1]):
            z = locus.branches[:, j]
            ok = np.isfinite(z)
            if ok.sum() < 2:
                continue
            pts = np.stack([z[ok].real, z[ok].imag], axis=1)
            seg = np.stack([pts[:-1], pts[1:]], axis=1)
            lc = LineCollection(seg, cmap="viridis", norm=norm, lw=1.6)
            lc.set_array(0.5 * (v[ok][:-1] + v[ok][1:]))
            ax.add_collection(lc)
            ax.plot(z[ok][0].real, z[ok][0].imag, "kx", ms=5)
            ax.plot(z[ok][-1].real, z[ok][-1].imag, "ko", ms=4, mfc="none")
        for c in locus.crossings:
            ax.plot(c.root.real, c.root.imag, "r*", ms=10)
            ax.annotate(f"{locus.parameter} = {c.value:.4g}",
                        (c.root.real, c.root.imag), fontsize=7, xytext=(4, 4),
                        textcoords="offset points")
        for c in locus.meetings:
            ax.plot(c.root.real, c.root.imag, "bD", ms=5)
        ax.axvline(0, color="0.6", lw=0.6)
        ax.axhline(0, color="0.8", lw=0.4)
        ax.set_xlabel("Re p (1/s)")
        ax.set_ylabel("Im p (1/s)")
        if zoom:  # the upper half-plane near the imaginary axis
            top = max((abs(c.root.imag) for c in locus.crossings), default=0.0)
            near = z_all[np.abs(z_all.real) <= 0.1 * np.maximum(np.abs(z_all), 1e-300)]
            top = max(top, float(np.max(np.abs(near.imag))) if len(near) else 0.0)
            top = 1.15 * (top or lim)
            ax.set_ylim(0, top)
            ax.set_xlim(-0.08 * top, 0.08 * top)
            ax.set_title("near the imaginary axis", fontsize=8)
        else:
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
            title = "zeros of (RF)_b" if locus.what == "zeros" else "closed-loop roots"
            ax.set_title(f"{title} versus {locus.parameter} (x: start, o: end, *: "
                         "imaginary-axis crossing, diamond: real-axis meeting)",
                         fontsize=8)
    sm = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
    fig.colorbar(sm, ax=axes, label=locus.parameter)
    return save_figure(fig, path, fmt, dpi=110)


def write_placement_plot(p, path: Any) -> Any:
    """The worst normalized margin over the station plane.

    Unstable pairs grey, the contour where every mode meets its requirement
    (worst normalized margin 1), the recommended stations starred.

    Parameters
    ----------
    p : booster_sym.studies.placement.Placement
    path : str or Path

    Returns
    -------
    pathlib.Path
    """
    plt = require_matplotlib()
    fig, ax = plt.subplots(figsize=(7.5, 6))
    z = np.where(p.stable, np.clip(p.worst, -1.0, 3.0), np.nan)
    X, Y = np.meshgrid(p.integrating_stations, p.rate_stations)
    mesh = ax.pcolormesh(X, Y, z, cmap="RdYlGn", vmin=-1.0, vmax=3.0,
                         shading="nearest")
    ax.pcolormesh(X, Y, np.where(p.stable, np.nan, 0.0), cmap="Greys", vmin=-1,
                  vmax=1, shading="nearest")
    fig.colorbar(mesh, ax=ax, label="worst-mode margin / requirement "
                 "(grey: unstable)")
    finite = np.where(np.isfinite(z), z, -1.0)
    if np.nanmax(finite) > 1 > np.nanmin(finite):
        ax.contour(X, Y, finite, levels=[1.0], colors="k", linewidths=1.2)
    if p.recommended is not None:
        r, i = p.recommended
        ax.plot(p.integrating_stations[i], p.rate_stations[r], "k*", ms=14,
                label="recommended")
        ax.legend(fontsize=8)
    ax.set_xlabel("integrating-gyro station (m from the c.m., + toward the nose)")
    ax.set_ylabel("blend ratio beta" if p.blend is not None
                  else "rate-gyro station (m)")
    ax.set_title("gyro placement: every mode meets its requirement inside the "
                 "black contour", fontsize=9)
    fig.tight_layout()
    return save_figure(fig, path, dpi=110)
