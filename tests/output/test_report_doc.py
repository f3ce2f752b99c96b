"""booster-sym report: one standalone HTML page with every section."""

import re
import shutil

import pytest

pytest.importorskip("matplotlib")

from booster_sym.cli.app import main  # noqa: E402


def test_report_has_every_section_and_embedded_plots(tmp_path, capsys):
    assert main(["report", "--out", str(tmp_path)]) == 0
    text = (tmp_path / "report.html").read_text()
    for heading in ("1. Vehicle", "2. Fig. 2", "3. Poles and zeros",
                    "4. Successive root locus", "5. Do the simplifications hold",
                    "6. Errata"):
        assert heading in text
    imgs = re.findall(r"src='data:image/png;base64,", text)
    assert len(imgs) == 3 + 1  # three locus steps and the Bode plot
    assert "fig2-S_theta-n" in text  # an erratum record
    names = sorted(p.name for p in tmp_path.iterdir())
    if shutil.which("pdflatex") or shutil.which("lualatex"):
        assert names == ["report.html", "report.pdf"]
        assert (tmp_path / "report.pdf").read_bytes()[:5] == b"%PDF-"
    else:
        assert names == ["report.html"]


def test_report_html_only(tmp_path, capsys):
    assert main(["report", "--out", str(tmp_path), "--no-pdf"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.html"]


def test_report_of_a_rigid_vehicle(tmp_path, capsys):
    from importlib import resources

    rigid = resources.files("booster_sym") / "data/vehicles/rigid.toml"
    assert main(["report", str(rigid), "--out", str(tmp_path), "--no-pdf"]) == 0
    assert "No bending modes" in (tmp_path / "report.html").read_text()


def test_sections_read_the_models_of_the_context(tmp_path):
    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.numeric.compare import compare_text
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.html import (
        ReportContext,
        section_fig2,
        section_levels,
        section_zeros,
    )
    from booster_sym.output.report import evaluate_vehicle

    v = builtin_vehicle()
    ctx = ReportContext.of(BoosterModel(v, "full"), tmp_path)
    assert list(ctx.models) == ["full", "simplified", "approximate", "aero alone",
                                "thrust-coupling alone", "nozzle-coupling alone"]
    assert all(m.name == v.name for m in ctx.models.values())
    model = ctx["simplified"]
    # Fig. 2: the numbers of the independent evaluate_vehicle route
    table = next(b for b in section_fig2(model, ctx) if b[0] == "table")
    ex, ap = evaluate_vehicle(v, "simplified"), evaluate_vehicle(v, "approximate")
    assert table[2][0][1:] == [f"{ex.S_theta:.6g}", f"{ap.S_theta:.6g}"]
    a_bar = {r[0]: r[1:] for r in table[2] if r[0].startswith("a_bar_")}
    assert a_bar == {f"a_bar_{M.i}": [f"{M.a_bar:.6g}", f"{N.a_bar:.6g}"]
                     for M, N in zip(ex.modes, ap.modes, strict=True)}
    # poles and zeros: the simplified model's
    tables = [b for b in section_zeros(model, ctx) if b[0] == "table"]
    assert len(tables[0][2]) == len(model.zeros())
    assert len(tables[1][2]) == 2 * v.n_modes + 2
    # the levels table: the same numbers as `booster-sym compare`
    rows = next(b for b in section_levels(model, ctx) if b[0] == "table")[2]
    text = compare_text(v)
    for r in rows:
        assert any(line.split() == " ".join(r).split() for line in text.splitlines()
                   ), r


def test_report_of_a_model_is_the_report_of_its_vehicle(tmp_path):
    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.output.html import report_html

    v = builtin_vehicle("tail_wags_dog")
    a = report_html(v, tmp_path)
    b = report_html(BoosterModel(v, "approximate"), tmp_path)
    assert a == b


# --------------------------------------------------------------------------
# any vehicle name: non-Latin, emoji, control characters; with and without TeX

_NAMES = ["Фобос", "🚀 rocket", "a\x07b"]
_TEX = shutil.which("pdflatex") or shutil.which("lualatex")


def _controls(text: str) -> list[str]:
    return [c for c in text if c != "\n" and (ord(c) < 32 or 127 <= ord(c) < 160)]


def _named(name):
    from booster_sym.inputs.vehicle import builtin_vehicle

    return builtin_vehicle().replace(name=name)


def _capture_latex(monkeypatch):
    """Record every .tex source write_report builds."""
    from booster_sym.output import html as report_doc

    seen = []
    real = report_doc.report_latex

    def spy(*args, **kw):
        seen.append(real(*args, **kw))
        return seen[-1]

    monkeypatch.setattr(report_doc, "report_latex", spy)
    return seen


@pytest.mark.skipif(not _TEX, reason="no TeX engine on PATH")
@pytest.mark.parametrize("name", _NAMES)
def test_report_of_any_name_with_tex(tmp_path, monkeypatch, name):
    import warnings

    from booster_sym.output.html import write_report
    from booster_sym.output.latex import printable

    seen = _capture_latex(monkeypatch)
    with warnings.catch_warnings():
        warnings.filterwarnings("error", message=".*Glyph")  # from matplotlib
        html_path, pdf_path = write_report(_named(name), tmp_path)
    assert pdf_path is not None and pdf_path.read_bytes()[:5] == b"%PDF-"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.html",
                                                         "report.pdf"]
    page = html_path.read_text("utf-8")
    assert f"<h1>booster-sym report: {printable(name)}</h1>" in page
    assert not _controls(page)
    (tex,) = seen
    assert not _controls(tex)
    if name == "a\x07b":
        assert r"\section*{booster-sym report: a\textbackslash{}x07b}" in tex
    elif r"\usepackage{fontspec}" not in tex:  # pdflatex: ASCII, and says so
        assert tex.isascii() and "report.html shows them as written" in tex


@pytest.mark.parametrize("name", _NAMES)
def test_report_of_any_name_without_tex(tmp_path, monkeypatch, name):
    from booster_sym.output.html import write_report
    from booster_sym.output.latex import pdf as latex_pdf

    monkeypatch.setattr(latex_pdf.shutil, "which", lambda cmd: None)
    html_path, pdf_path = write_report(_named(name), tmp_path)
    assert pdf_path is None
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]
    page = html_path.read_text("utf-8")
    assert not _controls(page)
    assert ("a\\x07b" if name == "a\x07b" else name) in page


def test_report_tex_is_unchanged_for_ascii_names(tmp_path):
    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.output.html import _texts, blocks, report_latex
    from booster_sym.output.latex import TextPlan, text_plan

    v = builtin_vehicle()
    content = blocks(v, tmp_path)
    assert text_plan(_texts(v, content)) == TextPlan()
    tex = report_latex(v, content, tmp_path)
    assert tex.isascii() and "fontspec" not in tex and "ASCII" not in tex
    assert tex.splitlines()[:2] == [r"\documentclass[10pt]{article}",
                                    r"\usepackage[margin=2cm]{geometry}"]


def _toml_named(tmp_path, name):
    from importlib import resources

    src = (resources.files("booster_sym") / "data/vehicles/example.toml").read_text()
    lines = [f'name = "{name}"' if line.startswith("name =") else line
             for line in src.splitlines()]
    path = tmp_path / "vehicle.toml"
    path.write_text("\n".join(lines) + "\n", "utf-8")
    return path


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="no pdflatex")
def test_tex_failure_is_one_line_with_the_tex_error_and_the_log_kept(
        tmp_path, monkeypatch, capsys):
    """A TeX run that fails: TeX's error, l.NN, and report.log beside the PDF."""
    import booster_sym.output.latex as L

    # what happened before: the Cyrillic passed to pdflatex as it is
    monkeypatch.setattr(L, "text_plan", lambda texts, **kw: L.TextPlan(
        engines=("pdflatex",), keep=frozenset("Фобс")))
    out = tmp_path / "out"
    assert main(["report", str(_toml_named(tmp_path, "Фобос")), "--out",
                 str(out)]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and not _controls(err)
    assert err.startswith("booster-sym: error: report.pdf: pdflatex failed (exit 1):"
                          " ! LaTeX Error: Unicode character Ф (U+0424) not set "
                          "up for use with LaTeX. at l.6 \\section*{booster-sym "
                          "report: Фобос}")
    assert err.rstrip().endswith(f"(log: {out / 'report.log'})")
    assert "/tmp" not in err.replace(str(tmp_path), "")  # no temporary folder
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "report.log"]
    assert "Unicode character" in (out / "report.log").read_text("utf-8")
    monkeypatch.undo()  # the next good run removes the stale log
    assert main(["report", str(_toml_named(tmp_path, "Фобос")), "--out",
                 str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "report.pdf"]


@pytest.mark.parametrize("name", ["Фобос", "🚀 rocket"])
def test_cli_report_of_a_non_latin_name(tmp_path, capsys, name):
    out = tmp_path / "out"
    assert main(["report", str(_toml_named(tmp_path, name)), "--out",
                 str(out)]) == 0
    captured = capsys.readouterr()
    assert not _controls(captured.out + captured.err)
    assert "warning" not in captured.err  # no "Glyph ... missing" from the plots
    assert name in (out / "report.html").read_text("utf-8")


def test_report_files_have_the_umask_permissions(tmp_path):
    import os
    import stat

    from booster_sym.output.html import write_report

    old = os.umask(0o027)
    try:
        html_path, pdf_path = write_report(_named("Фобос"), tmp_path)
    finally:
        os.umask(old)
    for path in [html_path] + ([pdf_path] if pdf_path else []):
        assert stat.S_IMODE(path.stat().st_mode) == 0o640, path


def test_report_into_a_path_under_a_file_names_it(tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    bad = tmp_path / "afile" / "rep"
    assert main(["report", "--out", str(bad), "--no-pdf"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(bad) in err
    assert "Not a directory" in err or "File exists" in err


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="no pdflatex")
def test_a_failed_pdf_removes_the_earlier_runs_pdf(tmp_path, monkeypatch, capsys):
    """A report.pdf left by a good run is removed when the next run's TeX
    fails: it would no longer match report.html."""
    import booster_sym.output.latex as L

    out = tmp_path / "out"
    assert main(["report", str(_toml_named(tmp_path, "Фобос")), "--out",
                 str(out)]) == 0
    assert (out / "report.pdf").is_file()
    monkeypatch.setattr(L, "text_plan", lambda texts, **kw: L.TextPlan(
        engines=("pdflatex",), keep=frozenset("Фобс")))
    assert main(["report", str(_toml_named(tmp_path, "Фобос")), "--out",
                 str(out)]) == 1
    capsys.readouterr()
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "report.log"]
