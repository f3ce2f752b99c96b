r"""``booster-sym report``: the whole analysis of a vehicle, as HTML and PDF.

Sections (each a function returning a list of blocks, so later analyses slot
in): parameters, Fig. 2 values, poles and zeros, the successive root-locus
steps with their Fig. 4-style plots, model levels against the unsimplified
A-1 with a Bode plot, and the recorded errata the numbers rely on. The blocks
(``("h2", text)``, ``("p", text)``, ``("table", head, rows)``,
``("figure", png_bytes)``) are rendered to one standalone HTML page (plots
embedded as base64 PNG) and, where a TeX engine exists, to a PDF.

Text from the vehicle file (its name, source and path) reaches neither page
raw: control characters are shown as escapes (``\x07``) in both, and the PDF
spells characters its TeX engine cannot set in ASCII
(:func:`booster_sym.output.latex.text_plan`) while the HTML keeps them as written.
"""

from __future__ import annotations

import base64
import contextlib
import html
import io
import math
from collections.abc import Callable
from dataclasses import dataclass
from datetime import date
from pathlib import Path
from typing import Any

import numpy as np

from booster_sym import __version__
from booster_sym._base.io import atomic_write, atomic_write_text
from booster_sym.numeric.model import (
    AERO_KEYS,
    BOOSTER_KEYS,
    MODE_KEYS,
    BoosterModel,
    as_model,
)

__all__ = ["report_html", "report_latex", "write_report", "blocks", "SECTIONS",
           "ReportContext", "section_loop"]


Block = tuple


def _png(fig) -> Block:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    return ("figure", buf.getvalue())


def _table(head: list[str], rows: list[list[object]]) -> Block:
    return ("table", [str(h) for h in head], [[str(c) for c in r] for r in rows])


def _g(x, digits=6) -> str:
    if x is None:
        return "-"
    if isinstance(x, complex):
        if not (math.isfinite(x.real) and math.isfinite(x.imag)):
            return "-"
        return f"{x.real:+.{digits}g} {x.imag:+.{digits}g}j"
    if isinstance(x, float) and not math.isfinite(x):
        return "-"
    return f"{x:.{digits}g}"


def _sqrt(x) -> float | None:
    """``sqrt(x)`` where it is a real frequency, else None (shown as '-')."""
    return math.sqrt(x) if x is not None and math.isfinite(x) and x > 0 else None


@dataclass
class ReportContext:
    """What every section shares: the vehicle's models, built once.

    Attributes
    ----------
    tmpdir : Path
        A scratch directory for figures.
    models : dict of str to BoosterModel
        By label: ``full``, then :func:`booster_sym.numeric.compare.default_levels`
        (``simplified``, ``approximate``, each assumption alone); their poles,
        zeros and responses are computed once and shared by the sections.
    controller : Controller or None
        A :class:`booster_sym.inputs.controller.Controller`: the report gains its
        closed loop (:func:`section_loop`).
    """

    tmpdir: Path
    models: dict[str, BoosterModel]
    controller: Any = None

    @classmethod
    def of(cls, model: BoosterModel, tmpdir: Path) -> ReportContext:
        """The context of one vehicle.

        Parameters
        ----------
        model : BoosterModel
            The vehicle, at any level.
        tmpdir : Path
            Scratch directory for figures.

        Returns
        -------
        ReportContext
            The full model and the default levels of the same vehicle.
        """
        from booster_sym.numeric.compare import default_levels

        full = model.with_level("full")
        return cls(tmpdir, {m.label: m for m in [full, *default_levels(full)]})

    def __getitem__(self, label: str) -> BoosterModel:
        """The model of ``label`` (``"full"``, ``"simplified"``, ...)."""
        return self.models[label]


def section_parameters(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """The vehicle file's numbers and where they come from.

    Parameters
    ----------
    model : BoosterModel
        The vehicle (at the simplified level).
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text and tables.
    """
    rows = [[k, _g(model.constant(k))] for k in BOOSTER_KEYS + AERO_KEYS]
    cols = np.stack([model.mode_array(k) for k in MODE_KEYS], axis=-1)
    modes = [[i, *(_g(x) for x in row)] for i, row in enumerate(cols, 1)]
    v = model.vehicle
    where = f"{model.name} ({v.path})" if v is not None else model.name
    return [("h2", "1. Vehicle"), ("p", where),
            ("small", v.source if v is not None else ""),
            _table(["key", "value (SI)"], rows),
            _table(["mode", *MODE_KEYS], modes)]


_FIG2_MODE_ROWS = ("a_bar_{i}", "omega_{i} sqrt(a_bar_{i}) (rad/s)",
                   "omega_z{i} (rad/s)", "S_b[delta; q_{i}]", "l_{i} (m)",
                   "Fig. 5 case of mode {i}")
"""Row labels of one mode in the Fig. 2 table (display text)."""


def section_fig2(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """Fig. 2 relating parameters, exact (A-2) and approximate.

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text, tables and figures.
    """
    simplified = ctx["simplified"]
    ex = simplified.fig2()
    ap = ctx["approximate"].fig2()
    cases = simplified.cases()
    rows = [["S_theta = S_b[delta; theta''] (1/s^2)", _g(ex.S_theta), _g(ap.S_theta)],
            ["omega_z0 (rad/s)", _g(_sqrt(ex.omega_z0_sq)),
             _g(_sqrt(ap.omega_z0_sq))],
            ["I_E (kg m^2)", _g(ex.I_E), _g(ap.I_E)]]
    for a, b in zip(ex.modes, ap.modes, strict=True):
        i = a.i
        wz = [math.sqrt(m.omega_z_sq) if m.omega_z_sq and m.omega_z_sq > 0 else None
              for m in (a, b)]
        cells = [(_g(a.a_bar), _g(b.a_bar)), (_g(a.resonance), _g(b.resonance)),
                 (_g(wz[0]), _g(wz[1])), (_g(a.S_q), _g(b.S_q)),
                 (_g(a.l), _g(b.l)),
                 (cases[i - 1].case or "-", cases[i - 1].note or "")]
        rows += [[label.format(i=i), *c]
                 for label, c in zip(_FIG2_MODE_ROWS, cells, strict=True)]
    return [("h2", "2. Fig. 2 relating parameters"),
            ("p", "Exact: read off Equation Summary A-2 regenerated from A-1. "
                  "Approximate: the paper's approximate forms (leading term for a "
                  "booster whose mass and inertia dominate)."),
            _table(["parameter", "exact (A-2)", "approximate"], rows),
            *(("warn", w) for w in ex.warnings)]


def section_zeros(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """Poles and zeros of (RF)_b[delta; delta_c''].

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text, tables and figures.
    """
    simplified = ctx["simplified"]
    z = simplified.zero_set()
    rows = [[_g(x), _g(abs(x), 5)] for x in z.values]
    prow = [[_g(x), _g(abs(x), 5)] for x in simplified.poles()]
    return [("h2", "3. Poles and zeros of (RF)_b[delta; delta_c'']"),
            ("p", "Zeros from the Rosenbrock pencil, refined; largest relative "
                  f"backward error {z.residuals.max(initial=0):.1e}."),
            _table(["zero (1/s)", "|z|"], rows), _table(["pole (1/s)", "|p|"], prow)]


def section_locus(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """The successive root-locus factorization, one plot per step.

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text, tables and figures.
    """
    if model.n_modes == 0:
        return [("h2", "4. Successive root locus"), ("p", "No bending modes.")]
    from booster_sym.output.plots import plot_locus_step, require_matplotlib

    plt = require_matplotlib()
    steps = ctx["simplified"].locus()
    parts: list[Block] = [
        ("h2", "4. Successive root locus (Equation Summary 1, Fig. 4)"),
        ("p", "Step j: the zeros of A_j + k B_j as k runs from 0 to K_j; 180 deg "
              "criterion when K_j > 0, 0 deg when K_j < 0 (factors normalized to 1 "
              "at p = 0).")]
    rows = [[s.mode, list(s.included) or "rigid body", _g(s.K, 4), s.criterion,
             ", ".join(_g(c, 4) for c in s.common) or "-", len(s.zeros)]
            for s in steps]
    parts.append(_table(["mode added", "to", "K_j", "criterion (deg)",
                         "cancelled factor", "zeros after"], rows))
    for s in steps:
        fig, ax = plt.subplots(figsize=(5.5, 6.2))
        plot_locus_step(s, ax)
        fig.tight_layout()
        parts.append(_png(fig))
        plt.close(fig)
    return parts


def section_levels(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """Model levels against the unsimplified A-1.

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text, tables and figures.
    """
    if model.n_modes == 0:
        return []
    from booster_sym.numeric.compare import compare_levels
    from booster_sym.output.plots import require_matplotlib, write_bode_levels

    full = ctx["full"]
    others = [m for label, m in ctx.models.items() if label != "full"]
    rows = []
    for label, res in compare_levels(full, others).items():
        if label == "full":
            continue
        lev = res.as_dict()
        rows.append([label, f"{lev['max_zero_error']:.2e}",
                     " ".join(f"{x:.1e}" for x in lev["mode_pole_errors"]),
                     " ".join(f"{x:.2f}" for x in lev["band_gain_db"]),
                     " ".join(f"{x:.1f}" for x in lev["band_phase_deg"])])
    require_matplotlib()
    tmp = ctx.tmpdir / "bode.png"
    write_bode_levels(full, tmp, [full, ctx["simplified"], ctx["approximate"]],
                      title=f"{model.name}: model levels")
    return [("h2", "5. Do the simplifications hold? Levels against the full A-1"),
            _table(["level", "max zero error", "mode pole errors",
                    "band gain error (dB)", "band phase error (deg)"], rows),
            ("p", "Band: 0.8 to 1.25 times each mode's resonance. An assumption "
                  "'alone' is applied to the full model."),
            ("figure", tmp.read_bytes())]


def section_errata(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """The recorded errata of the paper (the derivation decides).

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models, shared by the sections.

    Returns
    -------
    list of Block
        The section's heading, text, tables and figures.
    """
    from booster_sym.paper.check import load_errata

    rows = [[e.id, e.where, e.kind, e.printed, e.derived] for e in load_errata()]
    return [("h2", "6. Errata of the printed paper used here"),
            ("p", "Every disagreement between the printed report and the derivation "
                  "from Equation Summary A-1; see derivations/ERRATA.md."),
            _table(["id", "where", "kind", "printed", "derived"], rows)]


def section_loop(model: BoosterModel, ctx: ReportContext) -> list[Block]:
    """The closed loop with the report's controller (when one is given).

    Parameters
    ----------
    model : BoosterModel
        The vehicle at the simplified level.
    ctx : ReportContext
        The vehicle's models and the controller.

    Returns
    -------
    list of Block
        Stability, the rigid-body margins, each mode's verdict, the locus
        versus ``S_oc`` and the Bode plot with the margins, at the simplified
        and the full level; nothing without a controller.
    """
    if ctx.controller is None:
        return []
    from booster_sym.feedback.loop import Loop
    from booster_sym.feedback.verdicts import analyze_loop
    from booster_sym.output.loop_report import loop_json, write_loop_plots

    c = ctx.controller
    parts: list[Block] = [
        ("h2", f"7. The closed loop with controller {c.name}"),
        ("p", f"1 + S_oc (PF)_c2 (PF)_n (RF)_b[delta; delta_c''] = 0 with S_oc = "
              f"{c.S_oc:g}, actuator {c.actuator.model}"
              + (f", delay {c.delay:g} s (Pade {c.pade_order})" if c.delay else "")
              + ". Gain-stabilized: the loop gain stays below 0 dB over the mode's "
              "band (margin: the attenuation); phase-stabilized otherwise (margin: "
              "the angle to -1 at the unit crossings). Stability is the "
              "closed-loop roots', checked by the Nyquist count.")]
    for label in ("simplified", "full"):
        loop = Loop(ctx[label], c)
        a = analyze_loop(loop)
        doc = loop_json(loop, a)
        r = doc["rigid"]
        parts.append(("p", f"Level {label}: closed loop "
                      + ("STABLE" if doc["stable"] else "UNSTABLE")
                      + f"; open-loop RHP poles P = {doc['rhp_open_loop_poles']}, "
                      f"Nyquist N = {doc['nyquist_encirclements']}; rigid body "
                      f"crossover {_g(r['crossover'], 4)} rad/s, phase margin "
                      f"{_g(r['phase_margin_deg'], 3)} deg, gain margin "
                      f"{_g(r['gain_margin_db'], 3)} dB."))
        rows = [[m["mode"], _g(m["frequency"], 4), m["stabilization"],
                 _g(m["peak_gain_db"], 3),
                 (_g(m["attenuation_db"], 3) + " dB") if m["stabilization"] == "gain"
                 else (_g(m["phase_margin_deg"], 3) + " deg"),
                 _g(m["gain_margin_db"], 3), _g(m["required_c2_phase_deg"], 3),
                 _g(m["c2_phase_deg"], 3),
                 _g(complex(*m["closed_loop_pole"]), 4),
                 "yes" if m["meets"] else "no"] for m in doc["modes"]]
        if rows:
            parts.append(_table(["mode", "omega (rad/s)", "stabilized", "peak (dB)",
                                 "margin", "gain margin (dB)", "c2 phase needed",
                                 "c2 phase", "closed-loop pole", "meets"], rows))
        for note in doc["notes"]:
            parts.append(("p", f"Note: {note}"))
        if label == "simplified":
            out = ctx.tmpdir / "loop"
            files = write_loop_plots(loop, out, a)
            parts += [("figure", f.read_bytes()) for f in files[:2]]
    return parts


SECTIONS: list[Callable[[BoosterModel, ReportContext], list[Block]]] = [
    section_parameters, section_fig2, section_zeros, section_locus, section_levels,
    section_errata, section_loop]
"""The report's sections in order; each is ``f(model, ctx) -> [blocks]`` with
``model`` the vehicle at the simplified level and ``ctx`` a :class:`ReportContext`."""

_CSS = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;
line-height:1.4}table{border-collapse:collapse;margin:0.6em 0}td,th{border:1px
solid #bbb;padding:2px 8px;font-size:0.9em;text-align:left}th{background:#eee}
.src{color:#555;font-size:0.85em}.cols{display:flex;gap:2em}.warn{color:#a40}
img{max-width:100%}h2{border-bottom:1px solid #ccc;margin-top:1.6em}"""


def blocks(vehicle: Any, tmpdir: Path, controller: Any = None) -> list[Block]:
    """Every section's blocks, in order.

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
        The vehicle (a model of any level stands for its vehicle).
    tmpdir : Path
        Scratch directory for figures.
    controller : Controller, optional
        Adds the closed-loop section.

    Returns
    -------
    list of Block
        The blocks of every function of :data:`SECTIONS`, concatenated.
    """
    ctx = ReportContext.of(as_model(vehicle, "simplified"), tmpdir)
    ctx.controller = controller
    model = ctx["simplified"]
    return [b for section in SECTIONS for b in section(model, ctx)]


def _h(text: str) -> str:
    """HTML of plain text: control characters shown as escapes, then quoted."""
    from booster_sym._base.text import printable

    return html.escape(printable(text))


def _html_block(b: Block) -> str:
    kind = b[0]
    if kind == "h2":
        return f"<h2>{_h(b[1])}</h2>"
    if kind in ("p", "small", "warn"):
        cls = {"p": "", "small": " class='src'", "warn": " class='warn'"}[kind]
        return f"<p{cls}>{_h(b[1])}</p>"
    if kind == "table":
        th = "".join(f"<th>{_h(h)}</th>" for h in b[1])
        body = "".join("<tr>" + "".join(f"<td>{_h(c)}</td>" for c in r)
                       + "</tr>" for r in b[2])
        return f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"
    if kind == "figure":
        return ("<img alt='figure' src='data:image/png;base64,"
                + base64.b64encode(b[1]).decode() + "'/>")
    raise ValueError(f"unknown block {kind!r}")


def _header(vehicle) -> tuple[str, str]:
    title = f"booster-sym report: {vehicle.name}"
    sub = (f"booster-sym {__version__}, {date.today().isoformat()}. After L. G. "
           "Hofmann and A. Kezer, Simplified Analysis of Flexible Booster Flight "
           "Control Systems, MIT Instrumentation Laboratory, 1962.")
    return title, sub


def report_html(vehicle: Any, tmpdir: Path, content: list[Block] | None = None
                ) -> str:
    """The report of ``vehicle`` as one standalone HTML document.

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
        The vehicle (a model of any level stands for its vehicle).
    tmpdir : Path
        Scratch directory for figures.
    content : list of Block, optional
        The blocks (default :func:`blocks`).

    Returns
    -------
    str
        The HTML page, plots embedded as base64 PNG.
    """
    content = blocks(vehicle, tmpdir) if content is None else content
    title, sub = _header(vehicle)
    body = "".join(_html_block(b) for b in content)
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>"
            f"{_h(title)}</title><style>{_CSS}</style></head><body>"
            f"<h1>{_h(title)}</h1><p>{_h(sub)}</p>{body}"
            "</body></html>\n")


def _texts(vehicle: Any, content: list[Block]) -> list[str]:
    """Every piece of plain text of the report (for the TeX text plan)."""
    out = list(_header(vehicle))
    for b in content:
        if b[0] == "table":
            out += b[1]
            out += [c for r in b[2] for c in r]
        elif b[0] != "figure":
            out.append(b[1])
    return out


def _lossy_note(plan: Any) -> str:
    """The PDF's note that some characters are spelled in ASCII."""
    codes = sorted(plan.lossy)
    shown = ", ".join(f"U+{ord(c):04X}" for c in codes[:8])
    more = ", ..." if len(codes) > 8 else ""
    note = (f"This text has characters the TeX engine cannot set ({shown}{more}): "
            "they are spelled in ASCII here; report.html shows them as written.")
    return r"{\small\emph{" + plan.escape(note) + r"}}\par\medskip"


def report_latex(vehicle: Any, content: list[Block], figdir: Path,
                 plan: Any = None) -> str:
    """The same report as a LaTeX document; figures are written to ``figdir``.

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
        For the title (its ``name``).
    content : list of Block
        The report's blocks (:func:`blocks`).
    figdir : Path
        Existing directory where each figure block is written as
        ``figure_<k>.png``, next to the ``.tex`` file that includes it.
    plan : booster_sym.output.latex.TextPlan, optional
        How plain text is typeset (default: ASCII for pdflatex, every
        character :func:`booster_sym.output.latex.escape_text` cannot set exactly
        spelled in ASCII); :func:`booster_sym.output.latex.text_plan` makes one.
        Where characters are spelled in ASCII, a note under the title says
        so.

    Returns
    -------
    str
        The LaTeX source of a standalone ``article``, with no control
        character.
    """
    from booster_sym.output.latex import TextPlan, lossy_chars

    if plan is None:
        plan = TextPlan(lossy=frozenset().union(
            *map(lossy_chars, _texts(vehicle, content))))
    escape_text = plan.escape
    title, sub = _header(vehicle)
    out = [r"\documentclass[10pt]{article}", *plan.preamble,
           r"\usepackage[margin=2cm]{geometry}",
           r"\usepackage{graphicx,longtable}", r"\setlength{\parindent}{0pt}",
           r"\begin{document}", rf"\section*{{{escape_text(title)}}}",
           rf"{{\small {escape_text(sub)}}}\par\medskip"]
    if plan.lossy:
        out.append(_lossy_note(plan))
    nfig = 0
    for b in content:
        kind = b[0]
        if kind == "h2":
            out.append(rf"\section*{{{escape_text(b[1])}}}")
        elif kind in ("p", "warn"):
            out.append(escape_text(b[1]) + r"\par\smallskip")
        elif kind == "small":
            out.append(rf"{{\footnotesize {escape_text(b[1])}}}\par\smallskip")
        elif kind == "table":
            cols = len(b[1])
            spec = "|" + "|".join([r"p{%.2f\linewidth}" % (0.9 / cols)] * cols) + "|"
            out.append(r"{\footnotesize\begin{longtable}{" + spec + r"}\hline")
            out.append(" & ".join(rf"\textbf{{{escape_text(h)}}}" for h in b[1])
                       + r" \\ \hline")
            for r in b[2]:
                out.append(" & ".join(escape_text(c) for c in r) + r" \\ \hline")
            out.append(r"\end{longtable}}")
        elif kind == "figure":
            nfig += 1
            name = f"figure_{nfig}.png"
            (figdir / name).write_bytes(b[1])
            out.append(r"\begin{center}\includegraphics[width=0.62\linewidth]{"
                       + name + r"}\end{center}")
    out.append(r"\end{document}")
    return "\n".join(out) + "\n"


def write_report(vehicle: Any, out_dir: str | Path, pdf: bool = True,
                 controller: Any = None) -> tuple[Path, Path | None]:
    """Write ``report.html`` (and, where a TeX engine exists, ``report.pdf``).

    The PDF is built in a temporary folder and copied into ``out_dir``
    atomically. The engine and the spelling of non-ASCII text follow
    :func:`booster_sym.output.latex.text_plan`. If TeX fails, its log is kept as
    ``out_dir / "report.log"`` (a stale one is removed after a successful
    run) and an earlier run's ``report.pdf`` is removed: it would not match
    the new ``report.html``.

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
        The vehicle (a model of any level stands for its vehicle).
    out_dir : str or Path
        Directory of the report (created if missing, once the analysis has
        answered: a failure before leaves nothing behind).
    pdf : bool
        Also try the PDF.
    controller : Controller, optional
        Adds the closed-loop section (:func:`section_loop`).

    Returns
    -------
    html_path : Path
        ``out_dir / "report.html"``.
    pdf_path : Path or None
        None without TeX or with ``pdf=False``.

    Raises
    ------
    booster_sym.output.latex.TexError
        If TeX fails (a :class:`RuntimeError`): one line with TeX's first
        error and its ``l.NN`` context, naming ``out_dir / "report.log"``.
    OSError
        If ``out_dir`` or a file in it cannot be written (naming that path).
    """
    import shutil
    import tempfile

    from booster_sym.output.latex import TexError, compile_pdf, text_plan

    out = Path(out_dir)
    with tempfile.TemporaryDirectory() as tmp:
        tmpdir = Path(tmp)
        content = blocks(vehicle, tmpdir, controller)
        html = report_html(vehicle, tmpdir, content)
        # made only once the analysis has answered: a failure leaves nothing
        out.mkdir(parents=True, exist_ok=True)
        html_path = atomic_write_text(out / "report.html", html)
        pdf_path = None
        if pdf:
            build = tmpdir / "pdf"
            build.mkdir()
            plan = text_plan(_texts(vehicle, content))
            (build / "report.tex").write_text(
                report_latex(vehicle, content, build, plan), "utf-8")
            log = out / "report.log"
            try:
                made = compile_pdf(build / "report.tex", engines=plan.engines)
            except TexError as err:
                src, kept = err.log, None
                if src is not None and src.exists():
                    with contextlib.suppress(OSError):  # the TeX error matters more
                        kept = atomic_write(log, lambda t: shutil.copyfile(src, t))
                stale = out / "report.pdf"  # an earlier run's, now out of date
                with contextlib.suppress(OSError):
                    stale.unlink(missing_ok=True)
                raise err.moved(kept) from None
            if made is not None:
                pdf_path = atomic_write(out / "report.pdf",
                                        lambda t: shutil.copyfile(made, t))
                if log.is_file():  # the log of an earlier failed run
                    with contextlib.suppress(OSError):
                        log.unlink()
    return html_path, pdf_path
