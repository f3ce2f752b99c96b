"""Loci versus any parameter: crossings checked by independent routes."""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import run

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import Rational, find_controller
from booster_sym.inputs.profile import find_profile
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.model import BoosterModel
from booster_sym.output.plots import write_locus_plot
from booster_sym.studies.paramlocus import (
    controller_parameters,
    parameter_locus,
    scaled_unit,
)


@pytest.fixture(scope="module")
def example():
    return builtin_vehicle("example")


def test_gain_crossing_is_the_gain_margin(example) -> None:
    """Second route: the S_oc where a root crosses = S_oc x the band gain margin."""
    c = find_controller("example")
    locus = parameter_locus(example, "S_oc", -2.0, 0.0, controller=c,
                            what="closed-loop")
    a = analyze_loop(Loop(BoosterModel(example), c))
    gms = [m.gain_margin_db for m in a["modes"] if m.gain_margin_db is not None]
    predicted = sorted(c.S_oc * 10 ** (g / 20) for g in gms)
    predicted = [x for x in predicted if -2.0 <= x <= 0.0]
    got = sorted(x.value for x in locus.crossings)
    assert len(got) == len(predicted) >= 1
    assert np.allclose(got, predicted, rtol=1e-7)
    for x in locus.crossings:
        roots = Loop(BoosterModel(example), c).closed_loop_poles(x.value)
        k = np.argmin(np.abs(roots - x.root))
        assert abs(roots[k].real) <= 1e-6 * abs(roots[k])
        assert abs(roots[k] - x.root) <= 1e-6 * abs(x.root)


def test_vehicle_parameter_crossings_are_zeros_on_the_axis(example) -> None:
    locus = parameter_locus(example, "lambda_rg_2", -0.5, 0.5)
    assert locus.nominal == pytest.approx(example.modes[1].lambda_rg)
    assert locus.crossings
    for x in locus.crossings:
        values = BoosterModel(example).values()
        for shift, side in ((-1e-6, -1), (1e-6, 1)):
            values["lambda_rg_2"] = x.value + shift
            z = BoosterModel.from_values(values).zeros()
            near = z[np.argmin(np.abs(z - x.root))]
            sign = np.sign(near.real)
            want = -1 if (x.direction == "into LHP") == (side > 0) else 1
            assert sign == want, (x, shift, near)
        values["lambda_rg_2"] = x.value
        z = BoosterModel.from_values(values).zeros()
        near = z[np.argmin(np.abs(z - x.root))]
        assert abs(near.real) <= 1e-6 * abs(near)


def test_branches_move_in_small_steps(example) -> None:
    """The step control: no root jumps by more than a third of its gap."""
    locus = parameter_locus(example, "omega_2", 30.0, 70.0)
    b = locus.branches
    v = locus.values
    assert np.all(np.diff(v) > 0) and v[0] == 30.0 and v[-1] == 70.0
    for k in range(len(v) - 1):
        a, c = b[k], b[k + 1]
        ok = np.isfinite(a) & np.isfinite(c)
        f = a[ok]
        gap = np.min(np.abs(f[:, None] - f[None, :]) + np.diag(np.full(len(f), np.inf)),
                     axis=1)
        moved = np.abs(c[ok] - f)
        assert np.all((moved <= gap / 3 + 1e-12) | (moved <= np.abs(f) + 1e-12)
                      | (v[k + 1] - v[k] <= 1e-9 * 40))
    # each row's set is the model's zeros at that value
    values = BoosterModel(example).values()
    for k in (0, len(v) // 2, len(v) - 1):
        values["omega_2"] = v[k]
        z = np.sort_complex(BoosterModel.from_values(values).zeros())
        got = np.sort_complex(b[k][np.isfinite(b[k])])
        assert np.allclose(got, z, rtol=1e-9)


def test_meeting_is_a_double_root() -> None:
    """A break-away point: two real closed-loop roots meet where reported."""
    v = builtin_vehicle("rigid")
    c = find_controller("example")
    locus = parameter_locus(v, "S_oc", -50.0, -3.0, controller=c, what="closed-loop")
    assert locus.meetings
    for m in locus.meetings:
        roots = Loop(BoosterModel(v), c).closed_loop_poles(m.value)
        d = np.sort(np.abs(roots - m.root))
        assert d[1] <= 1e-3 * max(abs(m.root), 1.0)  # two roots there


def test_profile_time_crossing_is_the_sweep_event() -> None:
    from booster_sym.studies.sweep import sweep

    profile = find_profile("greensite")
    c = find_controller("greensite_t072")
    locus = parameter_locus(None, "t", 60.0, 140.0, controller=c, what="closed-loop",
                            profile=profile)
    r = sweep(profile, c, times=np.linspace(60.0, 140.0, 17), verdicts=False,
              tolerance=1e-4)
    events = [e.t for e in r.events if e.kind == "stability"]
    assert len(locus.crossings) == len(events) == 1
    assert locus.crossings[0].value == pytest.approx(events[0], abs=2e-4)
    assert locus.crossings[0].direction == "into RHP"


def test_controller_unit_corner() -> None:
    notch = Rational((1.0, 2 * 0.05 * 40.0, 1600.0), (1.0, 2 * 0.5 * 40.0, 1600.0))
    moved = scaled_unit(notch, "zero", 1, 50.0)
    z = moved.zeros()
    assert np.allclose(np.abs(z), 50.0)
    # the angle (damping) kept, the gain at p = 0 kept
    assert np.allclose(np.sort(np.angle(z)), np.sort(np.angle(notch.zeros())))
    assert moved.dc_gain() == pytest.approx(notch.dc_gain())
    assert np.allclose(moved.poles(), notch.poles())
    lag = Rational((1.0,), (0.1, 1.0))
    m2 = scaled_unit(lag, "pole", 1, 20.0)
    assert np.allclose(m2.poles(), [-20.0]) and m2.dc_gain() == pytest.approx(1.0)
    c = find_controller("greensite_t072")
    names = controller_parameters(c)
    assert {"S_oc", "SR_rd", "delay", "actuator.omega", "actuator.zeta",
            "c2.pole_1", "c2.zero_1"} <= set(names)
    assert names["c2.pole_1"] == pytest.approx(np.sqrt(c.c2.den[-1]))


def test_c2_corner_locus_runs(tmp_path) -> None:
    v = builtin_vehicle("greensite_t072")
    c = find_controller("greensite_t072")
    w0 = controller_parameters(c)["c2.pole_1"]
    locus = parameter_locus(v, "c2.pole_1", 0.5 * w0, 2 * w0, controller=c,
                            what="closed-loop")
    doc = json.loads(json.dumps(locus.to_json(), allow_nan=False))
    assert doc["parameter"] == "c2.pole_1" and doc["nominal"] == pytest.approx(w0)
    assert len(doc["branches"][0]) == len(doc["values"])
    path = write_locus_plot(locus, tmp_path / "l.png")
    assert path.stat().st_size > 1000


def test_cli(tmp_path, capsys) -> None:
    code, out, err = run(capsys, "locus", "--vary", "lambda_rg_2", "--from", "-0.5",
                         "--to", "0.5", "--json", "--out", tmp_path)
    assert code == 0
    doc = json.loads(out)
    assert list(doc)[:2] == ["parameter", "what"]
    for key in ("values", "branches", "crossings"):
        assert key in doc
    assert (tmp_path / "locus_lambda_rg_2.png").exists()
    for argv, field in ((("--vary", "lambda_rg_9", "--from", "0", "--to", "1"),
                         "--vary"),
                        (("--vary", "omega_1", "--to", "1"), "--from"),
                        (("--vary", "omega_1", "--from", "1", "--to", "1"), "--to"),
                        (("--vary", "S_oc", "--from", "-1", "--to", "0",
                          "--what", "closed-loop"), "--what"),
                        (("--json",), "--json"),
                        (("--vary", "t", "--from", "0", "--to", "1"), "--vary")):
        code, out, err = run(capsys, "locus", *argv, "--out", tmp_path / "x")
        assert code == 2, argv
        assert field in err and len(err.strip().splitlines()) == 1, err
