"""The Monte Carlo: each sample against its own Loop, intervals, Dask, the CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy import stats

from booster_sym.cli.app import main
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import find_controller
from booster_sym.inputs.dispersion import CHUNK, dispersion_from_dict
from booster_sym.inputs.profile import find_profile
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.model import BoosterModel
from booster_sym.studies.montecarlo import (
    MonteCarlo,
    montecarlo_json,
    run,
    wilson_interval,
)

SPEC = {
    "seed": 5,
    "parameters": {
        "omega_1": {"dist": "normal", "sigma": 0.1},
        "omega_2": {"dist": "normal", "sigma": 0.1},
        "lambda_rg_1": {"dist": "uniform", "low": -0.3, "high": 0.3},
        "zeta_2": {"dist": "lognormal", "sigma": 0.3},
    },
    "correlations": [{"between": ["omega_1", "omega_2"], "rho": 0.7}],
}

DISP_TOML = """seed = 5
[parameters.omega_1]
dist = "normal"
sigma = 0.1
[parameters.omega_2]
dist = "normal"
sigma = 0.1
[parameters.lambda_rg_1]
dist = "uniform"
low = -0.3
high = 0.3
[parameters.zeta_2]
dist = "lognormal"
sigma = 0.3
[[correlations]]
between = ["omega_1", "omega_2"]
rho = 0.7
"""


@pytest.fixture(scope="module")
def task() -> MonteCarlo:
    return MonteCarlo.from_vehicle(builtin_vehicle("example"),
                                   find_controller("example"),
                                   dispersion_from_dict(SPEC, "spec.toml"))


@pytest.fixture(scope="module")
def small(task):
    return run(task, 40)


def test_each_sample_is_its_own_loop(task, small) -> None:
    """Second route: rebuild every sample's vehicle by hand and analyze its loop."""
    nominal = BoosterModel(builtin_vehicle("example")).values()
    x = task.dispersion.draws(0, 40)
    names = task.dispersion.names
    a = small.arrays
    assert small.valid == 40 and list(a["sample"]) == list(range(40))
    unstable = 0
    for k in range(40):
        values = dict(nominal)
        for j, name in enumerate(names):
            values[name] = nominal[name] * (1 + x[k, j])
        loop = Loop(BoosterModel.from_values(values), task.controllers[0])
        want = analyze_loop(loop)
        assert bool(a["stable"][k]) == want["stable"]
        unstable += not want["stable"]
        for i, m in enumerate(want["modes"]):
            assert bool(a["meets"][k, i]) == m.meets
            assert bool(a["gain_stabilized"][k, i]) == (m.stabilization == "gain")
            if m.stabilization == "gain":
                assert a["attenuation_db"][k, i] == pytest.approx(m.attenuation_db,
                                                                  abs=0.02)
            elif m.phase_margin_deg is not None:
                assert a["phase_margin_deg"][k, i] == pytest.approx(
                    m.phase_margin_deg, abs=1e-3)
        rpm = want["rigid"].phase_margin_deg
        if rpm is not None:
            assert a["rigid_phase_margin_deg"][k] == pytest.approx(rpm, abs=1e-3)
    p, _ = small.probability_unstable()
    assert p == unstable / 40


def test_wilson_interval_is_scipys() -> None:
    for k, n in ((0, 10), (3, 40), (40, 40), (17, 1000), (1, 10**6)):
        lo, hi = wilson_interval(k, n)
        ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95,
                                                 method="wilson")
        assert lo == pytest.approx(ci.low, abs=1e-12)
        assert hi == pytest.approx(ci.high, abs=1e-12)


def test_json_is_strict_and_complete(small) -> None:
    doc = montecarlo_json(small)
    text = json.dumps(doc, allow_nan=False)
    back = json.loads(text)
    for key in ("samples", "seed", "probability_unstable", "probability_unstable_ci",
                "modes", "worst"):
        assert key in back
    assert back["samples"] == 40 and back["seed"] == 5
    lo, hi = back["probability_unstable_ci"]
    assert lo <= back["probability_unstable"] <= hi
    for m in back["modes"]:
        for key in ("mode", "probability_margin_lost", "attenuation_db",
                    "phase_margin_deg"):
            assert key in m
        pct = [m["phase_margin_deg"][f"p{q:g}"] for q in (1, 5, 50, 95, 99)]
        if m["phase_margin_deg"]["count"]:
            assert pct == sorted(pct)
    # the worst samples come first: unstable ones, then by the smallest margin
    w = back["worst"]
    assert w and all(not a["stable"] or b["stable"]
                     for a, b in zip(w, w[1:], strict=False))
    stable_scores = [x["score"] for x in w if x["stable"]]
    assert stable_scores == sorted(stable_scores)
    assert set(w[0]["parameters"]) == set(SPEC["parameters"])


def test_same_seed_same_numbers_whatever_the_chunking(task, small) -> None:
    again = run(task, 40)
    assert montecarlo_json(again) == montecarlo_json(small)
    # the first 40 samples of a longer run are the same samples
    longer = run(task, 60)
    for key in ("stable", "meets", "score"):
        assert np.array_equal(longer.arrays[key][:40], small.arrays[key])


def test_rejected_samples_are_counted() -> None:
    spec = {"seed": 2, "parameters": {"omega_1": {"dist": "normal", "sigma": 0.9}}}
    t = MonteCarlo.from_vehicle(builtin_vehicle("example"), find_controller("example"),
                                dispersion_from_dict(spec, "wide.toml"))
    r = run(t, 200)
    x = t.dispersion.draws(0, 200)[:, 0]
    assert r.rejected == int(np.sum(1 + x <= 0)) > 0
    assert r.valid + r.rejected == 200
    assert montecarlo_json(r)["rejected"] == r.rejected


def test_profile_samples_are_unstable_at_any_time() -> None:
    profile = find_profile("greensite")
    spec = {"seed": 9, "parameters": {"omega_1": {"dist": "normal", "sigma": 0.15},
                                      "lambda_rg_1": {"dist": "normal", "sigma": 0.3}}}
    from booster_sym.studies.sweep import greensite_schedule

    times = [20.0, 72.0, 120.0]
    t = MonteCarlo.from_profile(profile, greensite_schedule,
                                dispersion_from_dict(spec, "p.toml"), times=times)
    r = run(t, 12)
    x = t.dispersion.draws(0, 12)
    from booster_sym.studies.sweep import controller_at

    for k in range(12):
        stable_all, meets = True, np.ones(1, bool)
        for tt in times:
            v = profile.vehicle_values(profile.at(tt))
            v["omega_1"] *= 1 + x[k, 0]
            v["lambda_rg_1"] *= 1 + x[k, 1]
            a = analyze_loop(Loop(BoosterModel.from_values(v),
                                  controller_at(greensite_schedule, profile, tt)))
            stable_all &= a["stable"]
            meets &= np.array([m.meets for m in a["modes"]])
        assert bool(r.arrays["stable"][k]) == stable_all
        assert np.array_equal(r.arrays["meets"][k], meets)
    doc = montecarlo_json(r)
    assert doc["times"] == times
    assert all("worst_time" in w for w in doc["worst"])


def test_dask_gives_the_same_numbers(task) -> None:
    distributed = pytest.importorskip("dask.distributed")
    samples = CHUNK + 30  # two chunks
    here = montecarlo_json(run(task, samples))
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1,
                                       processes=True, dashboard_address=None)
    try:
        there = montecarlo_json(run(task, samples, scheduler=cluster.scheduler_address))
    finally:
        cluster.close()
    local = montecarlo_json(run(task, samples, workers=2))
    assert there.pop("workers") is None and local.pop("workers") == 2
    assert here.pop("workers") is None
    assert there == here
    assert local == here


def test_cli_json_out_and_errors(tmp_path, capsys, monkeypatch) -> None:
    disp = tmp_path / "d.toml"
    disp.write_text(DISP_TOML)
    out = tmp_path / "mc"
    rc = main(["montecarlo", "example", "--controller", "example", "--dispersions",
               str(disp), "--samples", "30", "--json", "--out", str(out)])
    assert rc == 0
    doc = json.loads(capsys.readouterr().out, parse_constant=_no_constant)
    assert doc["samples"] == 30 and len(doc["modes"]) == 3
    names = {p.name for p in out.iterdir()}
    assert {"montecarlo.json", "montecarlo.md"} <= names
    assert ("samples.parquet" in names) or ("samples.csv" in names)
    assert json.loads((out / "montecarlo.json").read_text()) == doc
    # without pyarrow: CSV
    import booster_sym._base.io as io

    monkeypatch.setattr(io, "have_pyarrow", lambda: False)
    rc = main(["montecarlo", "example", "--controller", "example", "--dispersions",
               str(disp), "--samples", "30", "--out", str(tmp_path / "csv")])
    assert rc == 0
    text = capsys.readouterr().out
    assert "P(unstable)" in text
    rows = (tmp_path / "csv" / "samples.csv").read_text().splitlines()
    assert len(rows) == 31 and rows[0].startswith("sample,stable")
    # bad input: one line, exit 2, nothing written
    disp.write_text(DISP_TOML.replace("sigma = 0.1", "sigma = -0.1", 1))
    rc = main(["montecarlo", "example", "--controller", "example", "--dispersions",
               str(disp), "--samples", "30", "--out", str(tmp_path / "bad")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and "\n" not in err and "parameters.omega_1.sigma" in err
    assert not (tmp_path / "bad").exists()
    disp.write_text(DISP_TOML.replace("omega_2", "omega_7"))
    rc = main(["montecarlo", "example", "--controller", "example", "--dispersions",
               str(disp), "--samples", "30"])
    assert rc == 2 and "omega_7" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["montecarlo", "example", "--controller", "example", "--dispersions",
              str(disp), "--samples", "0"])
    assert e.value.code == 2


def _no_constant(name: str):
    raise ValueError(f"non-strict JSON constant {name}")


def test_probability_estimates_converge(task) -> None:
    r = run(task, 400)
    conv = r.convergence(10)
    p, (lo, hi) = r.probability_unstable()
    assert conv["n"][-1] == 400 and conv["p"][-1] == pytest.approx(p)
    widths = conv["hi"] - conv["lo"]
    assert widths[-1] < widths[0]
    assert hi - lo == pytest.approx(widths[-1])
    assert not math.isnan(p)


def test_single_process_run_imports_no_dask() -> None:
    import subprocess
    import sys

    code = ("import sys\n"
            "from booster_sym.cli.app import main\n"
            "rc = main(['montecarlo', 'example', '--controller', 'example',\n"
            "           '--dispersions', 'example', '--samples', '20', '--json'])\n"
            "assert rc == 0, rc\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in "
            "('dask', 'distributed')]\n"
            "assert not bad, bad\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["workers"] is None and doc["samples"] == 20


def test_dispersing_an_overridden_key_is_refused() -> None:
    from booster_sym.inputs.dispersion import DispersionError

    spec = {"seed": 1, "parameters": {"SR_rd": {"dist": "normal", "sigma": 0.1}}}
    with pytest.raises(DispersionError, match="parameters.SR_rd: the controller sets"):
        MonteCarlo.from_vehicle(builtin_vehicle("greensite_t072"),
                                find_controller("greensite_t072"),
                                dispersion_from_dict(spec, "sr.toml"))
    # without an SR_rd in the controller it is the vehicle's, and it moves
    t = MonteCarlo.from_vehicle(builtin_vehicle("example"), find_controller("example"),
                                dispersion_from_dict(spec, "sr.toml"))
    r = run(t, 20)
    assert len(np.unique(r.arrays["rigid_phase_margin_deg"])) > 10
