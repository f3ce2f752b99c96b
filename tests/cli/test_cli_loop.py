"""The ``loop`` command and ``analyze --controller`` through the CLI."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import assert_refused, run, strict_loads

from booster_sym import BoosterModel
from booster_sym.feedback.loop import Loop
from booster_sym.inputs.controller import find_controller
from booster_sym.inputs.vehicle import builtin_vehicle


def test_loop_text_names_the_verdicts(capsys) -> None:
    code, out, err = run(capsys, "loop", "--controller", "example")
    assert code == 0 and err == ""
    assert "closed loop STABLE" in out
    assert "phase" in out and "gain" in out and "rigid body" in out


def test_loop_json_is_the_loops(capsys) -> None:
    code, out, _ = run(capsys, "loop", "--controller", "greensite_t072",
                       "--json", "--level", "full",
                       "booster_sym/data/vehicles/greensite_t072.toml")
    assert code == 0
    doc = strict_loads(out)
    loop = Loop(BoosterModel(builtin_vehicle("greensite_t072"), "full"),
                find_controller("greensite_t072"))
    roots = np.array([complex(*r) for r in doc["closed_loop_poles"]])
    want = loop.closed_loop_poles()
    assert np.allclose(np.sort_complex(roots), np.sort_complex(want), rtol=1e-9)
    assert doc["stable"] and doc["rhp_open_loop_poles"] == 2
    assert doc["modes"][0]["stabilization"] == "phase"
    assert doc["table1"] is None  # Table 1 is a simplified-level quantity


def test_loop_out_writes_the_figures(tmp_path, capsys) -> None:
    code, _, err = run(capsys, "loop", "--controller", "example", "--out",
                       tmp_path / "figs", "--format", "svg")
    assert code == 0
    names = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert names == ["loop_bode.svg", "loop_locus.svg", "loop_nichols.svg"]
    assert err.count("booster-sym: wrote") == 3


@pytest.mark.parametrize("text,field", [
    ("S_oc = 0", "S_oc"),
    ("S_oc = -1\n[c1]\nnum = [1, 2]\nden = [1, 1]", "c1"),
    ("S_oc = -1\n[actuator]\nmodel = 'lagg'", "actuator.model"),
])
def test_a_bad_controller_is_refused_before_anything_is_written(
        tmp_path, capsys, text, field) -> None:
    ctrl = tmp_path / "bad.toml"
    ctrl.write_text(text)
    out_dir = tmp_path / "out"
    code, out, err = run(capsys, "loop", "--controller", ctrl, "--out", out_dir)
    assert_refused(code, out, err, ctrl, field)
    assert not out_dir.exists()


def test_an_unknown_controller_name_lists_the_shipped_ones(capsys) -> None:
    code, out, err = run(capsys, "loop", "--controller", "nonesuch")
    assert code == 2 and out == "" and "built-in controllers" in err
    assert len(err.strip().splitlines()) == 1


def test_analyze_with_a_controller_gives_B1(tmp_path, capsys) -> None:
    ctrl = tmp_path / "c.toml"
    ctrl.write_text("S_oc = -0.5\n[c1]\nnum = [0.04, 1.0]\nden = [0.02, 1.0]\n"
                    "[c3]\nzeros = [[-5.0, 30.0]]\npoles = [[-20.0, 20.0]]\n")
    code, out, _ = run(capsys, "analyze", "--controller", ctrl, "--json")
    assert code == 0
    doc = strict_loads(out)
    z = doc["zeros_B1"]
    assert z["expected"] == 2 * 3 + 3 + 1 + 2 == len(z["zeros"]) + z["at_infinity"]
    assert len(doc["steps_B1"]) == 3
    assert doc["steps_B1"][-1]["zeros"] == z["zeros"]
    assert len(doc["zeros"]) == 9  # the uncompensated zeros are still there
    code, out, _ = run(capsys, "analyze", "--controller", ctrl)
    assert code == 0 and "Appendix B" in out
    code, out, err = run(capsys, "analyze", "--controller", ctrl, "--level", "full",
                         "--input", "delta_a")
    assert code == 2 and "--controller" in err


def test_report_gains_the_closed_loop_section(tmp_path, capsys) -> None:
    code, out, _ = run(capsys, "report", "--controller", "example", "--no-pdf",
                       "--out", tmp_path / "rep")
    assert code == 0
    html = (tmp_path / "rep" / "report.html").read_text(encoding="utf-8")
    assert "7. The closed loop with controller example" in html
    assert "phase-stabilized" in html or "stabilized" in html
    assert html.count("Level simplified: closed loop STABLE") == 1
    code, out, err = run(capsys, "report", "--controller", "nonesuch", "--no-pdf",
                         "--out", tmp_path / "none")
    assert code == 2 and not (tmp_path / "none").exists()


@pytest.mark.parametrize("fmt,suffix", [("json", "json"), ("control", "py"),
                                        ("mat", "mat")])
def test_export_with_a_controller_holds_the_loop(tmp_path, capsys, fmt,
                                                 suffix) -> None:
    """The exported loop rebuilt by python-control: its feedback has the
    closed-loop roots of the pencil (the issue's 'done when')."""
    import control

    from booster_sym.export import load_export

    target = tmp_path / f"e.{suffix}"
    code, out, err = run(capsys, "export", "--controller", "example", "--format",
                         fmt, "--out", target)
    assert code == 0, err
    data = load_export(target)
    L = data.models["PF_bcs"]
    assert L.is_proper and data.models["PF_bcs_theta_c_delta"].is_proper
    sys_ = control.zpk(np.asarray(L.zeros), np.asarray(L.poles), L.gain)
    roots = control.feedback(sys_, 1).poles()
    want = Loop(BoosterModel(builtin_vehicle()),
                find_controller("example")).closed_loop_poles()
    assert len(roots) == len(want)
    from helpers import worst_relative
    assert worst_relative(roots, want) <= 1e-6


@pytest.mark.parametrize("fmt,name", [("mat", "m.json"), ("json", "e.mat"),
                                      ("control", "e.json"), ("json", "noext")])
def test_export_suffix_must_match_the_format(tmp_path, capsys, fmt, name) -> None:
    code, out, err = run(capsys, "export", "--format", fmt, "--out", tmp_path / name)
    assert code == 2 and out == "" and "does not match --format" in err
    assert len(err.strip().splitlines()) == 1 and list(tmp_path.iterdir()) == []
