"""Models held against the full A-1."""

import json
import warnings

import numpy as np
import pytest
from helpers import random_values, worst_relative

from booster_sym.cli.app import main
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.compare import (
    LEVELS,
    band_errors,
    band_response,
    compare_json,
    compare_levels,
    compare_text,
    default_levels,
    match,
)
from booster_sym.numeric.fullmodel import full_model
from booster_sym.numeric.model import BoosterModel


def test_match_pairs_nearest():
    a, b = match(np.array([1, 10j, -10j]), np.array([-9.9j, 1.1]))
    assert sorted(zip(a.tolist(), b.tolist(), strict=True), key=str) == sorted(
        [(1, 1.1), (-10j, -9.9j)], key=str)


def test_default_levels_labels():
    models = default_levels(builtin_vehicle())
    assert [m.label for m in models] == ["simplified", "approximate", "aero alone",
                                         "thrust-coupling alone",
                                         "nozzle-coupling alone"]
    assert all(m.input == "delta" for m in models)


def test_levels_where_an_assumption_has_nothing_to_remove(rng):
    values = random_values(rng, 2)  # no aerodynamics
    values.update(V=900.0, a_x=20.0)
    full = BoosterModel.from_values(values, "full")
    res = compare_levels(full, default_levels(full))
    aero = res["aero alone"]
    assert aero.zero_errors.max() <= 1e-12 and max(aero.band_gain_db) <= 1e-9
    # with delta as input the nozzle equation is not in the loop
    assert res["nozzle-coupling alone"].zero_errors.max() <= 1e-12
    # the simplified model differs from the full one only by the thrust couplings
    s, t = res["simplified"], res["thrust-coupling alone"]
    assert worst_relative(s.zeros, list(t.zeros)) <= 1e-9


def test_a_custom_level_is_compared_like_any_other(rng):
    """``full`` with aero + thrust-coupling is A-2 (the nozzle coupling is not in
    the loop with ``delta`` as input): its results must agree with the
    simplified level's, which come from the other route (Fig. 2 relating
    functions), and with a direct evaluation of the partly simplified A-1."""
    values = random_values(rng, 2, aero=True)
    full = BoosterModel.from_values(values, "full")
    custom = full.with_level("full", assumptions=("aero", "thrust-coupling"))
    models = [full.with_level("simplified"), custom]
    res = compare_levels(full, models)
    assert list(res) == ["full", "simplified", "aero + thrust-coupling"]
    c, s = res["aero + thrust-coupling"], res["simplified"]
    assert c.level == "aero + thrust-coupling" and c.model is custom
    # the same model by two routes
    assert worst_relative(c.zeros, list(s.zeros)) <= 1e-9
    assert worst_relative(c.poles, list(s.poles)) <= 1e-9
    np.testing.assert_allclose(c.band_gain_db, s.band_gain_db, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(c.band_phase_deg, s.band_phase_deg, rtol=1e-6,
                               atol=1e-9)
    np.testing.assert_allclose(c.mode_pole_errors, s.mode_pole_errors, rtol=1e-6,
                               atol=1e-12)
    # against a direct evaluation of the compiled A-1 (point by point)
    fm = full_model(2, "delta", ("aero", "thrust-coupling"))
    zz, pp = fm.zeros_poles(values)
    assert worst_relative(c.zeros, list(zz.values)) <= 1e-12
    f0 = full_model(2, "delta", ())
    z0, p0 = f0.zeros_poles(values)
    a, b = match(z0.values, zz.values)
    np.testing.assert_allclose(c.zero_errors, np.abs(a - b) / np.abs(a), rtol=1e-9,
                               atol=1e-15)
    bands = band_response(custom, points=40)
    assert len(bands) == full.n_modes
    for k, band in enumerate(bands):  # the band: 0.8..1.25 x omega_k sqrt(a_bar_k)
        a_bar = full.with_level("simplified").fig2().modes[k].a_bar
        res_k = full.mode_array("omega")[k] * np.sqrt(max(a_bar, 1e-12))
        w = np.geomspace(0.8 * res_k, 1.25 * res_k, 40)
        direct = np.array([fm.transfer(values, 1j * x) for x in w])
        ref = np.array([f0.transfer(values, 1j * x) for x in w])
        np.testing.assert_allclose(band, direct, rtol=1e-12)
        gain = np.max(np.abs(20 * np.log10(np.abs(direct / ref))))
        assert c.band_gain_db[k] == pytest.approx(gain, rel=1e-9, abs=1e-12)
    g, ph = band_errors(full, custom)
    assert g == pytest.approx(c.band_gain_db, rel=1e-12, abs=1e-15)
    # the JSON and the text name the custom level by its label
    d = compare_json(full, models)
    assert list(d["levels"]) == ["simplified", "aero + thrust-coupling"]
    assert d["levels"]["aero + thrust-coupling"] == c.as_dict()
    assert "aero + thrust-coupling" in compare_text(full, models)


def test_labels_must_be_unique():
    full = BoosterModel(builtin_vehicle(), "full")
    with pytest.raises(ValueError, match="unique"):
        compare_levels(full, [full.with_level("simplified")] * 2)
    with pytest.raises(ValueError, match="unique"):
        compare_levels(full, [full])


def test_a_vehicle_a_model_and_a_dict_give_the_same_comparison():
    v = builtin_vehicle()
    ref = compare_json(v)
    assert list(ref["levels"]) == list(LEVELS)
    assert compare_json(BoosterModel(v)) == ref  # any level stands for its vehicle
    assert compare_text(BoosterModel(v, "full")) == compare_text(v)
    with pytest.warns(DeprecationWarning, match="values dict"):
        res = compare_levels(v.values())
    assert res["simplified"].as_dict() == ref["levels"]["simplified"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        compare_levels(BoosterModel(v, "full"))


def test_compare_cli(capsys):
    assert main(["compare", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data["levels"]) == {"simplified", "approximate", "aero",
                                   "thrust-coupling", "nozzle-coupling"}
    lev = data["levels"]["simplified"]
    assert len(lev["band_gain_db"]) == 3 and len(lev["mode_pole_errors"]) == 3
    assert lev["max_zero_error"] < 0.05  # the paper's claim on this vehicle
    assert main(["compare"]) == 0
    assert "approximate" in capsys.readouterr().out


def test_compare_runs_on_every_shipped_vehicle(tmp_path):
    from booster_sym.inputs.vehicle import builtin_names

    names = builtin_names()
    assert {"example", "paper_example", "tail_wags_dog", "greensite_t072"} <= set(
        names)
    for name in names:
        full = BoosterModel(builtin_vehicle(name), "full")
        if full.n_modes == 0 or full.constant("V") == 0 and full.constant("a_x") == 0:
            continue
        res = compare_levels(full, default_levels(full))
        # the paper's high-frequency claim: each mode's pole nearly unchanged
        assert max(res["simplified"].mode_pole_errors) < 1e-2, name


def test_compare_plot(tmp_path, capsys):
    out = tmp_path / "bode.png"
    assert main(["compare", "--plot", str(out)]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_the_actuator_input_shows_the_nozzle_coupling_assumption(capsys) -> None:
    """On delta (the nozzle angle) the nozzle-coupling row is exactly 0 (A1-9
    is not in the transfer); on delta_a it is not, and the simplified level
    seen from the actuator, (PF)_n (RF)_b, is the full A-1 with input delta_a
    and all three assumptions (a second route: the A-1 pencil)."""
    import json

    from booster_sym._base.levels import ALL_ASSUMPTIONS
    from booster_sym.cli.app import main
    from booster_sym.numeric.compare import ActuatorInput, compare_json

    v = builtin_vehicle()
    doc = compare_json(v)
    json.dumps(doc, allow_nan=False)
    assert doc["input"] == "delta"
    assert max(doc["levels"]["nozzle-coupling"]["band_gain_db"]) <= 1e-12
    act = doc["actuator_input"]
    assert act["input"] == "delta_a"
    assert max(act["levels"]["nozzle-coupling"]["band_gain_db"]) > 1.0
    simple = BoosterModel(v)
    w = np.geomspace(0.5, 200.0, 57)
    ours = ActuatorInput(simple).frequency_response(w)
    a1 = simple.with_level("full", input="delta_a",
                           assumptions=ALL_ASSUMPTIONS).frequency_response(w)
    assert np.max(np.abs(ours - a1) / np.abs(a1)) <= 1e-8
    assert main(["compare"]) == 0
    assert "input delta_a" in capsys.readouterr().out
