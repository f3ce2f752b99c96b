"""Figures in the style of the paper: Fig. 4 root-locus steps, Bode plots of levels.

Plotting is kept apart from computing: every function takes results of
:mod:`booster_sym.locus` or :class:`booster_sym.model.BoosterModel` objects
and writes files. matplotlib is an optional dependency (``pip install
booster-sym[plot]``), imported only when a figure is drawn; the Agg backend is
used, so no display is needed.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from booster_sym._io import atomic_write
from booster_sym.locus import LocusStep

__all__ = ["plot_locus_step", "write_locus_plots", "require_matplotlib",
           "write_bode_levels", "PLOT_FORMATS", "plot_format", "save_figure"]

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

    Control characters are made visible (:func:`booster_sym.latex.printable`)
    and a character the figure font has no glyph for is written ``[U+XXXX]``,
    so a title neither shows empty boxes nor makes matplotlib warn (with the
    raw character in the message).
    """
    from matplotlib import font_manager, rcParams
    from matplotlib.ft2font import FT2Font

    from booster_sym.latex import printable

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

    from booster_sym._io import atomic_write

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
        One step of :meth:`booster_sym.model.BoosterModel.locus`.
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
    (:func:`booster_sym._io.atomic_write`), so a failure leaves no
    half-written file.

    Parameters
    ----------
    steps : sequence of LocusStep
        The steps of :meth:`booster_sym.model.BoosterModel.locus`, in order.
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
    from booster_sym.compare import _as_model

    base = _as_model(source, stacklevel=4)
    models = []
    for lev in levels:
        if not isinstance(lev, str):
            models.append(_as_model(lev))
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
