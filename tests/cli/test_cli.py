"""The command-line contract: keys, exit codes, one-line errors."""

import json
import subprocess
import sys

import pytest
import sympy as sp
from helpers import run, worst_relative

from booster_sym.cli.app import main
from booster_sym.symbolic.parsing import parse_expression
from booster_sym.symbolic.relating import relating_functions


def test_derive_json_contract(capsys):
    code, out, _ = run(capsys, "derive", "--modes", "2", "--json")
    assert code == 0
    data = json.loads(out)
    fig2 = data["fig2"]
    for k in ["S_theta", "omega_z0_sq", "I_E"] + [
            f"{b}_{i}" for i in (1, 2) for b in ("a_bar", "l", "omega_z_sq", "S_q")]:
        assert k in fig2
    rf = relating_functions(2)
    for k, v in rf.parameters().items():  # str forms read back equal the engine's
        assert sp.simplify(parse_expression(fig2[k]) - v) == 0
    assert {"A2-1", "A2-2", "A2-3", "A2-4_1", "A2-4_2", "A2-5"} <= set(data["A2"])
    eq = parse_expression(data["A2"]["A2-3"])
    assert isinstance(eq, sp.Eq)


def test_analyze_json_contract(capsys):
    code, out, _ = run(capsys, "analyze", "--json")
    assert code == 0
    data = json.loads(out)
    assert {"vehicle", "model", "I_E", "S_theta", "omega_z0_sq", "modes",
            "poles"} <= set(data)
    assert data["level"] == data["model"] == "simplified"
    for m in data["modes"]:
        assert {"a_bar", "l_i", "omega_z_sq", "S_q", "resonance"} <= set(m)
    assert len(data["poles"]) == 2 + 2 * len(data["modes"])
    assert all(len(z) == 2 for z in data["poles"])


def test_analyze_approximate_differs_but_close(capsys):
    _, a, _ = run(capsys, "analyze", "--json", "--level", "approximate")
    _, s, _ = run(capsys, "analyze", "--json")
    a, s = json.loads(a), json.loads(s)
    assert a["level"] == "approximate" and a["modes"][0]["a_bar"] == 1.0
    assert a["S_theta"] != s["S_theta"]
    assert a["S_theta"] == pytest.approx(s["S_theta"], rel=0.05)


def test_analyze_text_table(capsys):
    code, out, _ = run(capsys, "analyze")
    assert code == 0 and "omega_z0" in out and "resonance" in out


@pytest.mark.parametrize("content,field", [
    ("name='x'\n", "T"),
    ("this is = not toml [", "<toml>"),
])
def test_bad_vehicle_one_line_exit_2(tmp_path, capsys, content, field):
    f = tmp_path / "bad.toml"
    f.write_text(content)
    code, out, err = run(capsys, "analyze", str(f), "--json")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert str(f) in err and field in err


def test_missing_file_exit_2(tmp_path, capsys):
    code, out, err = run(capsys, "analyze", str(tmp_path / "nope.toml"))
    assert code == 2 and out == "" and "nope.toml" in err
    assert len(err.strip().splitlines()) == 1


def test_bad_option_exit_2(capsys):
    with pytest.raises(SystemExit) as e:
        main(["analyze", "--model", "nonsense"])
    assert e.value.code == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_console_entry_points_agree():
    a = subprocess.run([sys.executable, "-m", "booster_sym", "analyze", "--json"],
                       capture_output=True, text=True, check=True)
    assert json.loads(a.stdout)["vehicle"] == "example"


def test_analyze_json_zeros_and_steps(capsys):
    code, out, _ = run(capsys, "analyze", "--json")
    data = json.loads(out)
    n = len(data["modes"])
    assert len(data["zeros"]) == 2 * n + 3
    assert [s["mode"] for s in data["steps"]] == list(range(1, n + 1))
    for k, s in enumerate(data["steps"], start=1):
        assert {"mode", "K", "criterion", "zeros"} <= set(s)
        assert s["criterion"] == (180 if s["K"] > 0 else 0)
        assert len(s["zeros"]) == 2 * k + 3
    last = [complex(*z) for z in data["steps"][-1]["zeros"]]
    direct = [complex(*z) for z in data["zeros"]]
    assert worst_relative(last, direct) <= 1e-12


def test_analyze_precision_path_agrees(capsys):
    _, a, _ = run(capsys, "analyze", "--json")
    _, b, _ = run(capsys, "analyze", "--json", "--precision", "40")
    za = [complex(*z) for z in json.loads(a)["zeros"]]
    zb = [complex(*z) for z in json.loads(b)["zeros"]]
    assert json.loads(b)["zeros_method"].startswith("mpmath")
    assert worst_relative(za, zb) <= 1e-12


def test_analyze_bad_precision_exit_2(capsys):
    code, out, err = run(capsys, "analyze", "--precision", "3")
    assert code == 2 and out == "" and "--precision" in err


def test_analyze_full_model_json(capsys):
    code, out, _ = run(capsys, "analyze", "--model", "full", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["level"] == "full" and data["input"] == "delta"
    assert {"poles", "zeros"} <= set(data)
    code, out, _ = run(capsys, "analyze", "--model", "full", "--input", "delta_a",
                       "--json")
    data_a = json.loads(out)
    assert len(data_a["poles"]) == len(data["poles"]) + 2  # the nozzle pair
    assert worst_relative([complex(*z) for z in data_a["zeros"]],
                          [complex(*z) for z in data["zeros"]]) <= 1e-9


def test_input_delta_a_needs_full_model(capsys):
    code, out, err = run(capsys, "analyze", "--input", "delta_a")
    assert code == 2 and out == "" and "--input" in err


def test_export_cli(tmp_path, capsys):
    from booster_sym.export import load_export

    out = tmp_path / "ex.json"
    assert main(["export", "--format", "json", "--out", str(out)]) == 0
    data = load_export(out)
    assert "RF_delta_c2" in data.models
    code, o, err = run(capsys, "export", "--format", "json", "--out",
                       str(tmp_path / "nodir" / "x.json"))
    assert code == 2 and "nodir" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "nodir").exists()


def test_latex_cli(tmp_path, capsys):
    code = main(["latex", "--modes", "1", "--out", str(tmp_path), "--no-pdf"])
    assert code == 0
    tex = (tmp_path / "booster_sym_n1.tex").read_text()
    assert "\\begin{document}" in tex and "A1-1" in tex
    code, out, err = run(capsys, "latex", "--modes", "0", "--out", str(tmp_path),
                         "--no-pdf")
    assert code == 0 and (tmp_path / "booster_sym_n0.tex").exists()  # rigid
    code, out, err = run(capsys, "latex", "--modes", "-1", "--out", str(tmp_path))
    assert code == 2 and "--modes" in err


def test_degenerate_vehicle_warns_once_per_case(tmp_path, capsys):
    from importlib import resources

    text = (resources.files("booster_sym") / "data/vehicles/example.toml").read_text()
    text = text.replace("lambda_g = -0.34", "lambda_g = 1.728", 1)  # l_2 = 0
    f = tmp_path / "degenerate.toml"
    f.write_text(text)
    code, out, err = run(capsys, "analyze", str(f), "--json")
    assert code == 0
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "no tail-wags-dog zero for mode 2" in lines[0]
    assert str(f) in lines[0] and "modes[2]" in lines[0]
    assert json.loads(out)["modes"][1]["omega_z_sq"] is None


def test_piped_into_head_is_quiet():
    cmd = f"{sys.executable} -m booster_sym analyze --json | head -1"
    res = subprocess.run(["bash", "-c", "set -o pipefail; " + cmd],
                         capture_output=True, text=True)
    assert res.stdout.strip() == "{" and "error" not in res.stderr


def _example_text(**changes):
    from importlib import resources

    text = (resources.files("booster_sym") / "data/vehicles/example.toml").read_text()
    for old, new in changes.items():
        text = text.replace(old, new, 1)
    return text


def test_bom_vehicle_file(tmp_path, capsys):
    f = tmp_path / "bom.toml"
    f.write_bytes(b"\xef\xbb\xbf" + _example_text().encode())
    code, out, err = run(capsys, "analyze", str(f), "--json")
    assert code == 0 and err == ""
    assert json.loads(out)["vehicle"] == "example"


CONTROL = "\x1b[31m\x07\u202e\x9b"
RAW = "\x1b\x07\u202e\x9b\n\u2028"  # the control characters in it (and a newline)


def test_control_characters_escaped_for_the_terminal(tmp_path, capsys):
    """Control characters in the name reach neither stdout nor stderr raw; the
    JSON keeps the name exactly (escaped by JSON itself)."""
    name = f"red{CONTROL}\nname"
    f = tmp_path / "ctl.toml"
    f.write_text(_example_text(**{'name = "example"': f"name = {json.dumps(name)}"}),
                 encoding="utf-8")
    for argv in (["analyze", str(f)], ["analyze", str(f), "--level", "full"],
                 ["compare", str(f)]):
        code, out, err = run(capsys, *argv)
        assert code == 0
        first = out.splitlines()[0]
        assert all(c not in first + err for c in RAW), argv
        assert "red\\x1b[31m\\x07\\u202e\\x9b name" in out.splitlines()[0]
    code, out, _ = run(capsys, "analyze", str(f), "--json")
    assert json.loads(out)["vehicle"] == name
    assert all(c not in out for c in RAW[:-2])


def test_control_characters_in_the_path_stay_on_one_line(tmp_path, capsys):
    f = tmp_path / f"no{CONTROL}\nfile.toml"
    code, out, err = run(capsys, "analyze", str(f))
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert all(c not in err.strip() for c in RAW)


def test_each_warning_printed_once(tmp_path, capsys):
    """A degenerate case named by the validation and again by the analyses is
    printed once; the text output does not repeat it."""
    text = _example_text(**{"lambda_g = -0.34": "lambda_g = 1.728",  # l_2 = 0
                            "lambda_ig = -0.15": "lambda_ig = 0.0"})
    f = tmp_path / "two.toml"
    f.write_text(text)
    for argv in (["analyze", str(f)], ["analyze", str(f), "--json"],
                 ["report", str(f), "--no-pdf", "--out", str(tmp_path / "r")],
                 ["export", str(f), "--format", "json", "--out",
                  str(tmp_path / "e.json")]):
        code, out, err = run(capsys, *argv)
        assert code == 0
        lines = err.strip().splitlines()
        assert len(lines) == len(set(lines)) == 2, (argv, lines)
        assert any("modes[2]: no tail-wags-dog zero" in x for x in lines)
        assert any("modes[1].lambda_ig" in x for x in lines)
        assert "note:" not in out


def test_a_float64_failure_is_one_line_not_a_traceback(monkeypatch, capsys):
    from booster_sym.numeric.model import BoosterModel

    def boom(self, warn=True):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(BoosterModel, "fig2", boom)
    code, out, err = run(capsys, "analyze", "--json")
    assert code == 1 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert "float64 route failed" in err and "<built-in:example>" in err


def test_compare_plot_with_an_unknown_suffix_is_one_line(capsys, tmp_path):
    code, out, err = run(capsys, "compare", "--plot", str(tmp_path / "cmp.xyz"))
    assert code == 2 and err.count("\n") == 1 and "--plot" in err and ".xyz" in err
    assert not (tmp_path / "cmp.xyz").exists()


@pytest.mark.parametrize("command", ["derive", "latex"])
def test_one_mode_limit_for_every_command(capsys, tmp_path, command):
    from booster_sym._base.levels import MAX_MODES

    extra = ["--out", str(tmp_path), "--no-pdf"] if command == "latex" else []
    code, _, err = run(capsys, command, "--modes", str(MAX_MODES + 1), *extra)
    assert code == 2 and f"between 0 and {MAX_MODES}" in err


def test_vehicle_files_share_the_mode_limit(capsys, tmp_path):
    from booster_sym._base.levels import MAX_MODES

    mode = ("[[modes]]\nomega = 20.0\nzeta = 0.01\nphi_g = 1.0\nlambda_g = -0.2\n"
            "lambda_rg = -0.1\nlambda_ig = -0.1\n")
    from importlib import resources

    example = resources.files("booster_sym") / "data/vehicles/example.toml"
    text = example.read_text().split("[[modes]]")[0] + mode * (MAX_MODES + 1)
    path = tmp_path / "many.toml"
    path.write_text(text)
    code, _, err = run(capsys, "analyze", str(path))
    assert code == 2 and "modes" in err and str(MAX_MODES) in err
    assert err.count("\n") == 1
