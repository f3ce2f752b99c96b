"""Mode-shape tables and gyro placement, each grid point against its own loop."""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest
import tomli_w
from helpers import run, text_difference

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import find_controller
from booster_sym.inputs.modeshape import (
    ModeShape,
    beam_shapes,
    load_vehicle_with_shapes,
    split_shapes,
)
from booster_sym.inputs.vehicle import VehicleError, VehicleWarning, builtin_vehicle
from booster_sym.numeric.model import AERO_KEYS, BOOSTER_KEYS, BoosterModel
from booster_sym.studies.placement import placement, placement_json
from derivations.claims import beam_ratios

STATIONS = np.linspace(-9.84, 30.16, 41)


def shaped_document(rate: float = 5.0, integ: float = 12.0) -> dict:
    """The example vehicle with free-free beam shapes (L = 40 m) tabulated."""
    v = builtin_vehicle("example")
    vals = v.values()
    doc = {"name": "example_shapes"}
    for k in list(BOOSTER_KEYS) + list(AERO_KEYS):
        doc[k] = float(vals[k])
    modes = []
    for m, s in zip(v.modes, beam_shapes(40.0, 9.84, 3, STATIONS), strict=True):
        c = m.phi_g / s.phi[0]
        sh = ModeShape(STATIONS, c * s.phi, c * s.slope)
        modes.append({"omega": m.omega, "zeta": m.zeta, "phi_g": float(sh.phi[0]),
                      "lambda_g": float(sh.slope[0]),
                      "lambda_rg": float(sh.slope_at(rate)),
                      "lambda_ig": float(sh.slope_at(integ)),
                      "stations": [float(x) for x in STATIONS],
                      "phi": [float(x) for x in sh.phi],
                      "lambda": [float(x) for x in sh.slope]})
    doc["modes"] = modes
    return doc


@pytest.fixture(scope="module")
def shaped(tmp_path_factory):
    path = tmp_path_factory.mktemp("shapes") / "example_shapes.toml"
    path.write_text(tomli_w.dumps(shaped_document()))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a consistent table warns about nothing
        vehicle, shapes = load_vehicle_with_shapes(path)
    return path, vehicle, shapes


def test_hermite_shape_reproduces_an_analytic_mode() -> None:
    x = np.linspace(-10.0, 30.0, 41)
    k = 2 * math.pi / 37.0
    s = ModeShape(x, np.cos(k * x), -k * np.sin(k * x))
    t = np.linspace(-9.7, 29.9, 137)
    assert np.allclose(s.deflection(t), np.cos(k * t), atol=2e-6)
    assert np.allclose(s.slope_at(t), -k * np.sin(k * t), atol=2e-5)
    assert s.slope_inconsistency() < 1e-3
    bad = ModeShape(x, np.cos(k * x), k * np.sin(k * x))  # wrong sign convention
    assert bad.slope_inconsistency() > 1.0


def test_beam_shapes_are_the_free_free_beam() -> None:
    """Second route: the aft-end lambda/phi of derivations/claims.beam_ratios."""
    shapes = beam_shapes(20.0, 10.0, 3, np.linspace(-10.0, 10.0, 201))
    want = beam_ratios(3, 20.0)
    for s, r in zip(shapes, want, strict=True):
        assert s.slope[0] / s.phi[0] == pytest.approx(r, rel=1e-9)
        # free ends: zero bending moment, the second derivative vanishes
        d2 = np.gradient(np.gradient(s.phi, s.stations), s.stations)
        assert abs(d2[1]) < 0.05 * np.max(np.abs(d2))


def test_every_grid_point_is_its_own_loop(shaped) -> None:
    _, vehicle, shapes = shaped
    c = find_controller("example")
    rs = np.linspace(-9.0, 25.0, 7)
    xs = np.linspace(-5.0, 28.0, 5)
    p = placement(vehicle, shapes, c, rs, xs)
    rng = np.random.default_rng(0)
    for _ in range(8):
        r, i = int(rng.integers(len(rs))), int(rng.integers(len(xs)))
        values = BoosterModel(vehicle).values()
        for k, s in enumerate(shapes, start=1):
            values[f"lambda_rg_{k}"] = float(s.slope_at(rs[r]))
            values[f"lambda_ig_{k}"] = float(s.slope_at(xs[i]))
        a = analyze_loop(Loop(BoosterModel.from_values(values), c))
        assert bool(p.stable[r, i]) == a["stable"]
        norm = []
        for k, m in enumerate(a["modes"]):
            gain = m.stabilization == "gain"
            margin = m.attenuation_db if gain else m.phase_margin_deg
            req = 6.0 if m.stabilization == "gain" else 30.0
            norm.append(-math.inf if margin is None else margin / req)
            assert bool(p.meets[r, i, k]) == m.meets
        assert p.worst[r, i] == pytest.approx(min(norm), abs=1e-3)


def test_recommended_is_best_and_blend_ends_are_single_gyros(shaped) -> None:
    _, vehicle, shapes = shaped
    c = find_controller("example")
    rs = np.linspace(-9.0, 25.0, 9)
    xs = np.linspace(-5.0, 28.0, 7)
    p = placement(vehicle, shapes, c, rs, xs, shift=0.5)
    r, i = p.recommended
    ok = p.stable & np.isfinite(p.worst_shifted)
    assert p.worst_shifted[r, i] == np.max(np.where(ok, p.worst_shifted, -np.inf))
    assert [a["shift"] for a in p.at_recommended] == [0.0, -0.5, 0.5]
    b = placement(vehicle, shapes, c, [0.0, 1.0], xs, blend=(rs[2], rs[6]))
    single = placement(vehicle, shapes, c, [rs[2], rs[6]], xs)
    assert np.allclose(b.worst, single.worst, equal_nan=True)
    assert np.array_equal(b.stable, single.stable)
    doc = json.loads(json.dumps(placement_json(b), allow_nan=False))
    assert "blend_ratios" in doc["map"] and doc["blend"] == [rs[2], rs[6]]


def test_shape_table_errors_and_warnings(tmp_path) -> None:
    doc = shaped_document()
    del doc["modes"][1]["phi"]
    with pytest.raises(VehicleError, match=r"modes\[2\]\.phi: missing"):
        split_shapes(doc, "s.toml")
    doc = shaped_document()
    doc["modes"][0]["lambda"] = doc["modes"][0]["lambda"][:-1]
    with pytest.raises(VehicleError, match=r"modes\[1\]\.lambda: has 40 entries"):
        split_shapes(doc, "s.toml")
    doc = shaped_document()
    doc["modes"][0]["stations"][3] = doc["modes"][0]["stations"][2]
    with pytest.raises(VehicleError, match="strictly increasing"):
        split_shapes(doc, "s.toml")
    doc = shaped_document()
    doc["modes"][2]["lambda"] = [-x for x in doc["modes"][2]["lambda"]]
    path = tmp_path / "flipped.toml"
    path.write_text(tomli_w.dumps(doc))
    with pytest.warns(VehicleWarning, match="slope-inconsistent|tabulated slopes"):
        load_vehicle_with_shapes(path)


def test_cli(shaped, tmp_path, capsys) -> None:
    path, _, _ = shaped
    code, out, err = run(capsys, "placement", path, "--controller", "example",
                         "--rate-stations=-9:25:9", "--integrating-stations=-5:28:5",
                         "--json", "--out", tmp_path / "o")
    assert code == 0
    doc = json.loads(out)
    assert set(doc["recommended"]) >= {"rate_station", "integrating_station",
                                       "margins"}
    m = doc["map"]
    assert len(m["rate_stations"]) == 9 and len(m["integrating_stations"]) == 5
    assert len(m["stable"]) == 9 and len(m["stable"][0]) == 5
    assert (tmp_path / "o" / "placement_map.png").exists()
    plain = tmp_path / "plain.toml"
    d = shaped_document()
    for mode in d["modes"]:
        for k in ("stations", "phi", "lambda"):
            del mode[k]
    plain.write_text(tomli_w.dumps(d))
    for argv, field in (((plain,), "modes[1].stations"),
                        ((path, "--rate-stations=-20:0"), "--rate-stations"),
                        ((path, "--rate-stations=1:0"), "--rate-stations"),
                        ((path, "--blend", "0,99"), "--blend")):
        code, out, err = run(capsys, "placement", *argv, "--controller", "example")
        assert code == 2, argv
        assert field in err and len(err.strip().splitlines()) == 1, err


def test_shipped_shapes_vehicle_is_its_generator() -> None:
    from booster_sym._base.shipped import shipped_bytes
    from booster_sym.inputs.modeshape import example_shapes_toml

    _, raw = shipped_bytes("vehicles", "example_shapes")
    # the generator, to the last digits another CPU may move (issue 20)
    problem = text_difference(raw, example_shapes_toml())
    assert problem is None, problem
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # consistent tables: no warning
        v = builtin_vehicle("example_shapes")
    assert len(v.shapes) == 3
    for m, s in zip(v.modes, v.shapes, strict=True):
        assert s.deflection(-v.l_g) == pytest.approx(m.phi_g, rel=1e-12)
        assert s.slope_at(5.0) == pytest.approx(m.lambda_rg, rel=1e-12)
        assert s.slope_at(12.0) == pytest.approx(m.lambda_ig, rel=1e-12)


def test_every_command_reads_a_vehicle_with_shapes(capsys) -> None:
    code, out, err = run(capsys, "analyze", "example_shapes", "--json")
    assert code == 0 and json.loads(out)["vehicle"] == "example_shapes"
    code, out, err = run(capsys, "placement", "example_shapes", "--controller",
                         "example", "--rate-stations=-9:20:5",
                         "--integrating-stations=-9:20:3", "--json")
    assert code == 0 and json.loads(out)["recommended"] is not None


def test_along_a_flight_the_worst_time_counts(tmp_path) -> None:
    """Greensite's flight, one beam-shaped mode drifting 1 m: each time by hand."""
    from booster_sym.inputs.profile import find_profile
    from booster_sym.studies.sweep import controller_at, greensite_schedule

    profile = find_profile("greensite")
    v = builtin_vehicle("greensite_t072")
    st = np.linspace(-v.l_g, 40.0 - v.l_g, 41)
    (b,) = beam_shapes(40.0, v.l_g, 1, st)
    shape = ModeShape(st, b.phi, b.slope)
    rs, xs = np.linspace(-8.0, 20.0, 5), np.linspace(-8.0, 20.0, 4)
    times = [20.0, 72.0, 130.0]
    p = placement(v, [shape], greensite_schedule, rs, xs, shift=1.0,
                  profile=profile, times=times)
    r, i = p.recommended
    assert [a["t"] for a in p.at_recommended] == times
    worst = []
    for t in times:
        dx = 1.0 * (t - times[0]) / (times[-1] - times[0])
        values = profile.vehicle_values(profile.at(t))
        values["lambda_rg_1"] = float(shape.slope_at(rs[r] - dx))
        values["lambda_ig_1"] = float(shape.slope_at(xs[i] - dx))
        a = analyze_loop(Loop(BoosterModel.from_values(values),
                              controller_at(greensite_schedule, profile, t)))
        m = a["modes"][0]
        gain = m.stabilization == "gain"
        margin = m.attenuation_db if gain else m.phase_margin_deg
        worst.append(margin / (6.0 if gain else 30.0))
    assert p.worst_shifted[r, i] == pytest.approx(min(worst), abs=1e-3)
