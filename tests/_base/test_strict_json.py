"""Strict JSON everywhere, and the defined answer of every degenerate case.

Each degenerate but legal vehicle (``a_bar = 0``, ``l_i = 0``, ``lambda_ig =
0``, ``S_q = 0``, a mode not sensed, ``I_E = 0``, ``S_theta = 0``, coincident
modes) goes through every ``--json`` command and the JSON export: the output
has no ``NaN``/``Infinity``, a quantity that does not exist is ``null`` and
named in ``warnings``, and what does exist agrees with a second route: for one
mode, the closed form below (hand-written with mpmath from the paper's
formulas, no ``booster_sym``), for two modes ``tests/reference_zeros.py``.
"""

from __future__ import annotations

import ast
import copy
import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from helpers import (
    EXAMPLE,
    MODE1,
    one_mode_truth,
    run,
    strict_loads,
    to_toml,
    worst_relative,
)
from helpers import STRICT_CASES as CASES
from helpers import example1 as vehicle
from reference_zeros import reference_zeros

from booster_sym.cli.app import main
from booster_sym.inputs.vehicle import (
    VehicleWarning,
    builtin_vehicle,
    vehicle_from_dict,
)
from booster_sym.output.report import finite_or_none, strict_json

# --------------------------------------------------------------------------
# the second route: one mode in closed form (the paper's Fig. 2 formulas)


def _write(tmp_path: Path, data: dict) -> Path:
    path = tmp_path / "v.toml"
    path.write_text(to_toml(data), encoding="utf-8")
    return path


def _close(a: float | None, b: float | None, rel: float = 1e-9) -> bool:
    if a is None or b is None:
        return a is b
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-300


@pytest.mark.parametrize("name", list(CASES))
def test_degenerate_one_mode_analyze_json(tmp_path, capsys, name) -> None:
    data, field, text = CASES[name]
    path = _write(tmp_path, data)
    truth = one_mode_truth(data)
    code, out, err = run(capsys, "analyze", path, "--json")
    assert code == 0, err
    doc = strict_loads(out)
    # what exists agrees with the closed form; what does not is null, named
    assert _close(doc["S_theta"], truth["S_theta"], 1e-12) or (
        truth["S_theta"] == 0 and doc["S_theta"] == 0)
    assert _close(doc["omega_z0_sq"], truth["omega_z0_sq"])
    M = doc["modes"][0]
    assert _close(M["S_q"], truth["S_q"]) or (truth["S_q"] == 0 == M["S_q"])
    assert _close(M["omega_z_sq"], truth["omega_z_sq"]) or (
        truth["omega_z_sq"] == 0 == M["omega_z_sq"])
    assert abs(M["a_bar"] - truth["a_bar"]) <= 1e-12
    if truth["a_bar"] <= 0:
        assert M["resonance"] is None and M["case"] is None
    step = doc["steps"][0]
    assert _close(step["K"], truth["K"]) or (truth["K"] == 0 == step["K"])
    assert step["criterion"] == (None if not truth["K"] else
                                 180 if truth["K"] > 0 else 0)
    assert step["k"] == pytest.approx(truth["k"], rel=1e-9, abs=1e-300)
    assert step["criterion_monic"] == (None if truth["k"] == 0 else
                                       180 if truth["k"] > 0 else 0)
    zeros = [complex(*z) for z in doc["zeros"]]
    assert worst_relative(zeros, truth["zeros"]) <= 1e-8
    assert worst_relative([complex(*z) for z in step["zeros"]], truth["zeros"]) <= 1e-8
    if field is not None:
        hits = [w for w in doc["warnings"] if w.startswith(f"{field}: ") and text in w]
        assert hits, doc["warnings"]
    # each case is printed once on stderr, and only warnings are printed
    lines = err.strip().splitlines()
    assert all(line.startswith("booster-sym: warning: ") for line in lines)
    assert len(lines) == len(set(lines))
    if field is not None:
        assert sum(f": {field}: " in line for line in lines) >= 1


def test_a_bar_zero_k_is_the_limit_from_both_sides(tmp_path, capsys) -> None:
    """At a_bar = 0, K runs to +inf and -inf from the two sides and is null;
    k is the common limit (the closed form on either side)."""
    data = CASES["a_bar=0"][0]
    code, out, _ = run(capsys, "analyze", _write(tmp_path, data), "--json")
    k0 = strict_loads(out)["steps"][0]["k"]
    sides = []
    for eps in (1e-7, -1e-7):
        near = copy.deepcopy(data)
        near["modes"][0]["lambda_g"] = 10.0 * (1 + eps)
        sides.append(one_mode_truth(near))
    assert sides[0]["K"] * sides[1]["K"] < 0 and abs(sides[0]["K"]) > 1e4
    for side in sides:
        assert k0 == pytest.approx(side["k"], rel=1e-6)


def test_a_bar_zero_warning_printed_once(tmp_path, capsys) -> None:
    path = _write(tmp_path, CASES["a_bar=0"][0])
    for argv in (["analyze", path], ["analyze", path, "--json"],
                 ["export", path, "--format", "json", "--out", tmp_path / "e.json"],
                 ["compare", path, "--json"]):
        code, out, err = run(capsys, *argv)
        assert code == 0
        lines = err.strip().splitlines()
        assert len(lines) == 1, lines
        assert "modes[1]" in lines[0] and "a_bar" in lines[0] and str(path) in lines[0]
        assert "note:" not in out  # not repeated in the text output
    code, out, _ = run(capsys, "analyze", path)
    row = next(line for line in out.splitlines() if line.strip().startswith("1 "))
    assert row.split()[3] == "-" and row.split()[7] == "-"  # resonance, S_q


@pytest.mark.parametrize("name", list(CASES))
def test_degenerate_one_mode_export_is_the_closed_form(tmp_path, capsys,
                                                       name) -> None:
    data, _, _ = CASES[name]
    truth = one_mode_truth(data)
    out = tmp_path / "e.json"
    code, _, err = run(capsys, "export", _write(tmp_path, data), "--format", "json",
                       "--out", out)
    assert code == 0, err
    doc = strict_loads(out.read_text())
    assert isinstance(doc["warnings"], list)
    f = doc["functions"]["RF_delta_c2"]
    assert worst_relative([complex(*z) for z in f["zeros"]],
                          truth["RF_delta_c2"]["zeros"]) <= 1e-8
    assert worst_relative([complex(*z) for z in f["poles"]], truth["poles"]) <= 1e-12
    assert f["gain"] == pytest.approx(truth["RF_delta_c2"]["gain"], rel=1e-8)
    q = doc["functions"]["RF_q_1"]
    assert worst_relative([complex(*z) for z in q["zeros"]],
                          truth["RF_q_1"]["zeros"]) <= 1e-10
    assert worst_relative([complex(*z) for z in q["poles"]],
                          truth["mode_poles"]) <= 1e-10
    assert q["gain"] == pytest.approx(truth["RF_q_1"]["gain"], rel=1e-10)


ALL_JSON = [
    ["analyze", "{f}", "--json"],
    ["analyze", "{f}", "--json", "--level", "approximate"],
    ["analyze", "{f}", "--json", "--level", "full"],
    ["analyze", "{f}", "--json", "--level", "full", "--input", "delta_a"],
    ["analyze", "{f}", "--json", "--level", "full", "--output", "theta_dot_rg"],
    ["compare", "{f}", "--json"],
]


def _two_modes(same_shape: bool) -> dict:
    second = dict(MODE1) if same_shape else dict(EXAMPLE["modes"][1], omega=18.9)
    return vehicle(modes=[dict(MODE1), second])


@pytest.mark.parametrize("name", [*CASES, "coincident", "equal-omega"])
def test_every_json_command_is_strict(tmp_path, capsys, name) -> None:
    data = (CASES[name][0] if name in CASES
            else _two_modes(name == "coincident"))
    path = _write(tmp_path, data)
    for argv in ALL_JSON:
        code, out, err = run(capsys, *[a.format(f=path) for a in argv])
        assert code == 0, (argv, err)
        doc = strict_loads(out)
        assert isinstance(doc["warnings"], list)


def test_coincident_modes_cancel_and_match_the_reference(tmp_path, capsys) -> None:
    """Identical modes: the mode pair is a zero and the common factor of step 2."""
    data = _two_modes(True)
    code, out, err = run(capsys, "analyze", _write(tmp_path, data), "--json")
    doc = strict_loads(out)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        values = vehicle_from_dict(data, "c.toml").values()
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative([complex(*z) for z in doc["zeros"]], ref) <= 1e-8
    pair = one_mode_truth(vehicle(modes=[dict(MODE1)]))["mode_poles"]
    cancelled = [complex(*z) for z in doc["steps"][1]["cancelled"]]
    for p in pair:
        assert min(abs(c - p) for c in cancelled) <= 1e-9 * abs(p)
    assert any(w.startswith("modes[2].omega: ") for w in doc["warnings"])
    assert err.count("modes[2].omega") == 1  # validation and locus: printed once


def test_equal_omega_different_shapes_match_the_reference(tmp_path, capsys) -> None:
    data = _two_modes(False)
    code, out, _ = run(capsys, "analyze", _write(tmp_path, data), "--json")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        values = vehicle_from_dict(data, "c.toml").values()
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative([complex(*z) for z in strict_loads(out)["zeros"]],
                          ref) <= 1e-8


def test_derive_json_is_strict(capsys) -> None:
    code, out, _ = run(capsys, "derive", "--modes", "1", "--json", "--check")
    assert code == 0
    strict_loads(out)


@pytest.mark.parametrize("name", list(CASES))
def test_precision_on_a_degenerate_vehicle_answers(tmp_path, capsys, name) -> None:
    """The mpmath route works on the unnormalized paths: --precision answers
    every degenerate case, with the same nulls and warnings (its zeros against
    the closed form: tests/cli/test_hostile.py)."""
    path = _write(tmp_path, CASES[name][0])
    code, out, err = run(capsys, "analyze", path, "--json", "--precision", "30")
    assert code == 0, err
    doc = strict_loads(out)
    assert doc["zeros_method"] == "mpmath-polyroots-30"
    code, out, _ = run(capsys, "analyze", path, "--json")
    assert code == 0
    plain = strict_loads(out)
    assert doc["warnings"] == plain["warnings"] and doc["steps"] == plain["steps"]


# --------------------------------------------------------------------------
# strict_json and the package's json.dumps calls


def test_strict_json_replaces_and_names() -> None:
    doc = {"a": 1.0, "b": [float("nan"), 2, {"c": float("inf")}], "d": None,
           "e": np.float64("-inf"), "f": np.int64(3), "g": True, "h": "x",
           "warnings": ["given"]}
    out = strict_json(doc)
    assert out == {"a": 1.0, "b": [None, 2, {"c": None}], "d": None, "e": None,
                   "f": 3, "g": True, "h": "x",
                   "warnings": ["given", "b[0]: not a finite number (nan): null",
                                "b[2].c: not a finite number (inf): null",
                                "e: not a finite number (-inf): null"]}
    json.dumps(out, allow_nan=False)
    assert doc["b"][0] != doc["b"][0]  # the input is not modified
    assert strict_json({"x": 1.0}) == {"x": 1.0}  # no warnings key added
    assert finite_or_none(float("nan")) is None and finite_or_none(2) == 2.0
    assert finite_or_none(None) is None and finite_or_none(-math.inf) is None


def test_every_json_dump_in_the_package_refuses_nan() -> None:
    """Every json.dumps/json.dump call of booster_sym passes allow_nan=False."""
    root = Path(__file__).resolve().parents[2] / "booster_sym"
    calls = 0
    for path in root.rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr in ("dumps", "dump")
                    and isinstance(node.func.value, ast.Name)
                    and node.func.value.id == "json"):
                calls += 1
                kw = {k.arg: k.value for k in node.keywords}
                assert "allow_nan" in kw, f"{path}:{node.lineno}"
                assert isinstance(kw["allow_nan"], ast.Constant) and (
                    kw["allow_nan"].value is False), f"{path}:{node.lineno}"
    assert calls >= 3


# --------------------------------------------------------------------------
# compare: errors that do not exist


def test_mode_pole_error_where_a_pole_is_at_the_origin() -> None:
    from booster_sym.numeric.compare import _mode_pole_error

    full = np.array([0j, 0j, -1 + 5j])
    assert _mode_pole_error(np.array([0j, -1 + 5j]), full, 0j) == 0.0  # both 0
    assert _mode_pole_error(np.array([0.5 + 0j]), full, 0.4) == 1.0  # |0.5 - 0|/0.5
    assert _mode_pole_error(np.array([-1 + 5.1j]), full, -1 + 5j) == pytest.approx(
        0.1 / abs(-1 + 5j))
    assert math.isnan(_mode_pole_error(np.array([], complex), full, 0j))


def test_band_errors_where_a_response_vanishes() -> None:
    from booster_sym.numeric.compare import band_errors, band_response
    from booster_sym.numeric.model import BoosterModel

    model = BoosterModel(builtin_vehicle())
    centres = [19.11, 48.1, 88.1]
    own = band_response(model, resonances=centres)
    same = band_errors(model, model, full_band=own, resonances=centres)
    assert np.allclose(same, 0.0, atol=1e-9)  # the same responses, to rounding
    gains, _ = band_errors(model, model, full_band=[np.zeros_like(own[0]), *own[1:]],
                           resonances=centres)
    assert gains[0] == math.inf and gains[1] <= 1e-9


def test_compare_json_nulls_a_missing_error_and_names_it() -> None:
    from booster_sym.numeric.compare import LevelResult, _json

    none = np.array([], complex)
    res = {"full": {"poles": np.array([0j]), "zeros": none},
           "simplified": LevelResult("simplified", np.array([0j]), none,
                                     np.array([0.0]), np.array([], float),
                                     np.array([0j]), none, [math.inf], [math.nan],
                                     [0.0])}
    doc = _json("v", res, ["modes[1]: a degenerate case"])
    text = json.dumps(doc, allow_nan=False)
    assert strict_loads(text)["levels"]["simplified"]["band_gain_db"] == [None]
    assert doc["warnings"] == [
        "modes[1]: a degenerate case",
        "levels.simplified.band_gain_db[0]: not a finite number (inf): null",
        "levels.simplified.band_phase_deg[0]: not a finite number (nan): null"]


def test_analyze_json_carries_the_zeros_error_bounds(capsys):
    """Every zero has a bound; a zero on the axis has real part exactly 0."""
    import json


    assert main(["analyze", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["zeros_error_bound"]) == len(d["zeros"])
    assert all(b is not None and b >= 0 for b in d["zeros_error_bound"])
    assert d["zeros_ill_conditioned"] is False
    assert 0 <= d["zeros_max_relative_error_bound"] < 1e-6
    assert main(["analyze", "--level", "full", "--json"]) == 0
    f = json.loads(capsys.readouterr().out)
    assert len(f["poles_error_bound"]) == len(f["poles"])
