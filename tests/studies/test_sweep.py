"""Frozen-time sweeps: batched points against the per-time route, events, JSON, CLI."""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from helpers import assert_roots_close, run, strict_loads

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.greensite import (
    autopilot_controller,
    greensite_vehicle,
    tail_wags_dog_vehicle,
)
from booster_sym.inputs.profile import find_profile, profile_from_rows
from booster_sym.numeric.cases import mode_cases
from booster_sym.numeric.model import BoosterModel
from booster_sym.studies.sweep import (
    closed_loop_eigenvalues,
    controller_at,
    greensite_schedule,
    sweep,
    sweep_json,
    sweep_times,
)

pytestmark = pytest.mark.filterwarnings("ignore")


@pytest.fixture(scope="module")
def greensite():
    return find_profile("greensite")


@pytest.fixture(scope="module")
def closed(greensite):
    return sweep(greensite, greensite_schedule, step=25.0)


@pytest.fixture(scope="module")
def eventful():
    """Greensite at 150 s turning into the tail-wags-dog vehicle over 10 s,
    the loop gain raised 8-fold: a case change, verdict flips, instability."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a = greensite_vehicle(150.0).values()
        b = tail_wags_dog_vehicle().values()
    c = autopilot_controller(150.0)
    rows = [dict(t=0.0, **a, S_oc=c.S_oc), dict(t=10.0, **b, S_oc=8 * c.S_oc)]
    profile = profile_from_rows(rows, ["t", *a, "S_oc"], "<eventful>")
    return profile, c, sweep(profile, c, step=1.0)


def _model(profile, t):
    return BoosterModel.from_values(profile.vehicle_values(profile.at(t)))


def test_sweep_times(greensite) -> None:
    assert np.array_equal(sweep_times(greensite), greensite.times)
    t = sweep_times(greensite, 40.0)
    assert list(t) == [0.0, 40.0, 80.0, 120.0, 150.0]


def test_batched_points_are_the_per_time_models(greensite) -> None:
    times = [0.0, 12.5, 72.0, 133.3, 150.0]
    r = sweep(greensite, times=times)
    assert not r.controlled and r.events == []
    for k, t in enumerate(times):
        m = _model(greensite, t)
        f = m.fig2(warn=False)
        assert r.fig2.S_theta[k] == pytest.approx(f.S_theta, rel=1e-12)
        assert r.fig2.a_bar[k, 0] == pytest.approx(f.modes[0].a_bar, rel=1e-12)
        assert np.allclose(r.poles[k], m.poles(), rtol=1e-12, atol=0)
        z = r.zeros[k]
        assert_roots_close(m.zeros(), z[np.isfinite(z)], 1e-7)
        want = mode_cases(m)
        assert [int(c) or None for c in r.cases[k]] == [c.case for c in want]
        assert r.frequency_ratio[k, 0] == pytest.approx(want[0].frequency_ratio,
                                                        rel=1e-12)


def test_batched_closed_loop_roots_are_the_loops(greensite, closed) -> None:
    assert closed.controlled and closed.stable.all()
    for k, t in enumerate(closed.times):
        c = controller_at(greensite_schedule, greensite, float(t))
        loop = Loop(_model(greensite, float(t)), c)
        want = loop.closed_loop_poles()
        got = closed.closed_loop_poles[k]
        assert_roots_close(want, got[np.isfinite(got)], 1e-7)
        a = analyze_loop(loop)
        _same_verdict(closed.modes[k][0], a["modes"][0])
        assert bool(closed.stable[k]) == a["stable"]


def _same_verdict(got, want) -> None:
    """The batched verdict (its own grid) agrees with analyze_loop's."""
    assert got.stabilization == want.stabilization
    assert got.closed_loop_stable == want.closed_loop_stable
    assert got.meets == want.meets
    for name, tol in (("attenuation_db", 0.01), ("phase_margin_deg", 0.01),
                      ("gain_margin_db", 1e-6), ("peak_gain_db", 0.01),
                      ("required_c2_phase_deg", 1e-6), ("departure_deg", 1e-6),
                      ("frequency", 1e-9)):
        g, w = getattr(got, name), getattr(want, name)
        assert (g is None) == (w is None), name
        if g is not None:
            assert g == pytest.approx(w, abs=tol), name
    assert len(got.unit_crossings) == len(want.unit_crossings)
    assert np.allclose(got.unit_crossings, want.unit_crossings, rtol=1e-9)


def test_schedule_replaces_the_controllers_gains(greensite) -> None:
    c = controller_at(autopilot_controller(72.0), greensite, 10.0)
    v = greensite.at(10.0)
    assert c.S_oc == v["S_oc"] and c.SR_rd == v["SR_rd"]
    assert c.c2 == autopilot_controller(72.0).c2  # the filter stays fixed
    assert greensite_schedule(10.0).c2 == autopilot_controller(10.0).c2


def test_eigenvalues_of_a_stack() -> None:
    rng = np.random.default_rng(3)
    M = rng.normal(size=(4, 3, 5, 5))
    M[:, 2, 3:, :] = 0  # singular leading matrix: infinite eigenvalues
    from booster_sym.numeric.roots import matrix_polynomial_roots

    got = closed_loop_eigenvalues(M, np.ones(4))
    for k in range(4):
        want = matrix_polynomial_roots(M[k], 1.0)[0]
        assert_roots_close(want, got[k][np.isfinite(got[k])], 1e-7)


def _state(profile, c, t, kind):
    m = _model(profile, t)
    if kind == "case":
        return m.cases()[0].case
    loop = Loop(m, controller_at(c, profile, t))
    if kind == "stability":
        roots = loop.closed_loop_poles()
        w = float(loop.model.reference_frequency())
        ok = np.all(roots.real < -1e-9 * np.maximum(w, np.abs(roots)))
        return "stable" if ok else "unstable"
    return analyze_loop(loop)["modes"][0].stabilization


def test_events_are_bisected_within_the_tolerance(eventful) -> None:
    profile, c, r = eventful
    kinds = {e.kind for e in r.events}
    assert kinds == {"case", "verdict", "stability"}
    for e in r.events:
        assert e.hi - e.lo <= r.tolerance and e.lo < e.t < e.hi
        assert e.before != e.after
        assert _state(profile, c, e.lo, e.kind) == e.before
        assert _state(profile, c, e.hi, e.kind) == e.after
    case = next(e for e in r.events if e.kind == "case")
    assert (case.before, case.after, case.mode) == (2, 4, 1)
    stab = next(e for e in r.events if e.kind == "stability")
    assert stab.mode is None and (stab.before, stab.after) == ("stable", "unstable")


def test_json_keys_are_strict(eventful) -> None:
    _, _, r = eventful
    doc = sweep_json(r)
    text = json.dumps(doc, allow_nan=False)
    doc = strict_loads(text)
    assert list(doc) == ["times", "points", "events"]
    assert len(doc["points"]) == len(doc["times"]) == len(r.times)
    for p in doc["points"]:
        assert list(p) == ["t", "cases", "zeros", "stable", "modes"]
        assert p["modes"][0]["mode"] == 1 and "stabilization" in p["modes"][0]
    for e in doc["events"]:
        assert list(e) == ["t", "mode", "kind", "from", "to"]
        assert e["kind"] in ("case", "verdict", "stability")
        assert (e["mode"] is None) == (e["kind"] == "stability")


def test_cli_sweep_json_and_out(tmp_path, capsys, greensite) -> None:
    code, out, _ = run(capsys, "sweep", "greensite", "--step", "50", "--json")
    assert code == 0
    doc = strict_loads(out)
    assert doc["times"] == [0.0, 50.0, 100.0, 150.0]
    assert list(doc["points"][0]) == ["t", "cases", "zeros"]
    code, out, err = run(capsys, "sweep", "greensite", "--controller", "greensite",
                         "--step", "75", "--out", tmp_path / "o")
    assert code == 0 and "closed loop stable at 3 of 3 times" in out
    names = sorted(p.name for p in (tmp_path / "o").iterdir())
    from booster_sym._base.io import have_pyarrow

    want = ["sweep.csv", "sweep_margins.png", "sweep_summary.md", "sweep_tracks.png"]
    if have_pyarrow():
        want.insert(1, "sweep.parquet")
    assert names == want
    lines = (tmp_path / "o" / "sweep.csv").read_text().splitlines()
    assert len(lines) == 4 and lines[0].startswith("t,S_theta")
    if have_pyarrow():  # the same table as the CSV
        import csv

        import pyarrow.parquet as pq

        table = pq.read_table(tmp_path / "o" / "sweep.parquet").to_pydict()
        rows = list(csv.reader(lines))
        assert list(table) == rows[0]
        for j, name in enumerate(rows[0]):
            for k in range(3):
                cell, value = rows[k + 1][j], table[name][k]
                if name.startswith("stabilization_"):
                    assert cell == value
                elif cell in ("", "nan", "-"):
                    assert value is None or value != value
                else:
                    assert float(cell) == pytest.approx(value, rel=1e-5)  # 6 digits


def test_sweep_on_dask_is_the_single_process_sweep(greensite) -> None:
    pytest.importorskip("dask.distributed")
    times = np.linspace(0.0, 150.0, 70)  # two chunks of times
    here = sweep_json(sweep(greensite, greensite_schedule, times=times,
                            events=False))
    there = sweep_json(sweep(greensite, greensite_schedule, times=times,
                             events=False, workers=2))
    assert there == here


@pytest.mark.parametrize("argv, field", [
    (("--step", "0"), "--step"),
    (("--tolerance", "-1"), "--tolerance"),
])
def test_cli_bad_options_exit_2(capsys, argv, field) -> None:
    with pytest.raises(SystemExit) as e:  # refused by the option's own type
        run(capsys, "sweep", "greensite", *argv)
    err = capsys.readouterr().err
    assert e.value.code == 2
    assert len(err.strip().splitlines()) == 1 and f" {field}: " in err


def test_cli_bad_profile_exit_2(tmp_path, capsys) -> None:
    path = tmp_path / "bad.csv"
    path.write_text("t,T\n0,1\n", encoding="utf-8")
    code, out, err = run(capsys, "sweep", str(path))
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0]
    assert ": m: missing column" in lines[0]
    code, out, err = run(capsys, "sweep", str(tmp_path / "none.csv"))
    assert code == 2 and len(err.strip().splitlines()) == 1 and "<file>" in err
