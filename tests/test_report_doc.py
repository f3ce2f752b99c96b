"""booster-sym report: one standalone HTML page with every section."""

import re
import shutil

import pytest

pytest.importorskip("matplotlib")

from booster_sym.cli import main  # noqa: E402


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
    from booster_sym.compare import compare_text
    from booster_sym.model import BoosterModel
    from booster_sym.report import evaluate_vehicle
    from booster_sym.report_doc import (
        ReportContext,
        section_fig2,
        section_levels,
        section_zeros,
    )
    from booster_sym.vehicle import builtin_vehicle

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
    from booster_sym.model import BoosterModel
    from booster_sym.report_doc import report_html
    from booster_sym.vehicle import builtin_vehicle

    v = builtin_vehicle("tail_wags_dog")
    a = report_html(v, tmp_path)
    b = report_html(BoosterModel(v, "approximate"), tmp_path)
    assert a == b
