"""Dispersion files: validation, distributions, correlations, reproducibility."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from booster_sym.inputs.dispersion import (
    CHUNK,
    DispersionError,
    dispersion_from_dict,
    load_dispersion,
    vehicle_keys,
)

GOOD = {
    "seed": 11,
    "parameters": {
        "omega_1": {"dist": "normal", "sigma": 0.05},
        "lambda_rg_1": {"dist": "uniform", "low": -0.2, "high": 0.3,
                        "relative": False},
        "zeta_1": {"dist": "lognormal", "sigma": 0.4},
    },
    "correlations": [{"between": ["omega_1", "zeta_1"], "rho": -0.6}],
}


def test_distributions_and_correlation() -> None:
    d = dispersion_from_dict(GOOD, "good.toml")
    x = d.draws(0)
    assert x.shape == (CHUNK, 3)
    # normal: sigma 0.05, mean 0 (Kolmogorov-Smirnov against scipy's normal)
    assert stats.kstest(x[:, 0], stats.norm(0, 0.05).cdf).pvalue > 1e-3
    # uniform on [-0.2, 0.3]
    assert x[:, 1].min() >= -0.2 and x[:, 1].max() <= 0.3
    assert stats.kstest(x[:, 1], stats.uniform(-0.2, 0.5).cdf).pvalue > 1e-3
    # lognormal: 1 + X = exp(0.4 Z)
    assert stats.kstest(np.log1p(x[:, 2]), stats.norm(0, 0.4).cdf).pvalue > 1e-3
    # the normals carry the stated correlation
    z = d.normals(0)
    assert np.corrcoef(z[:, 0], z[:, 2])[0, 1] == pytest.approx(-0.6, abs=0.02)
    assert abs(np.corrcoef(z[:, 0], z[:, 1])[0, 1]) < 0.03


def test_same_seed_same_samples_and_chunks_differ() -> None:
    a = dispersion_from_dict(GOOD, "a.toml")
    b = dispersion_from_dict(dict(GOOD), "b.toml")
    assert np.array_equal(a.draws(3), b.draws(3))
    assert np.array_equal(a.draws(3, 100), a.draws(3)[:100])
    assert not np.array_equal(a.draws(3), a.draws(4))
    c = dispersion_from_dict({**GOOD, "seed": 12}, "c.toml")
    assert not np.array_equal(a.draws(0), c.draws(0))


def test_apply_relative_and_absolute() -> None:
    d = dispersion_from_dict(GOOD, "good.toml")
    x = d.draws(0, 5)
    nominal = {"omega_1": 10.0, "lambda_rg_1": 0.5, "zeta_1": 0.01, "T": 3.0}
    v = d.apply(nominal, x)
    assert np.allclose(v["omega_1"], 10.0 * (1 + x[:, 0]))
    assert np.allclose(v["lambda_rg_1"], 0.5 + x[:, 1])
    assert np.allclose(v["zeta_1"], 0.01 * (1 + x[:, 2]))
    assert np.all(v["T"] == 3.0)
    prof = d.apply({"omega_1": np.array([10.0, 20.0]), "lambda_rg_1": np.zeros(2),
                    "zeta_1": np.ones(2)}, x)
    assert prof["omega_1"].shape == (5, 2)
    assert np.allclose(prof["omega_1"][:, 1], 20.0 * (1 + x[:, 0]))


BAD = [
    ({"parameters": GOOD["parameters"]}, "seed", "missing"),
    ({**GOOD, "seed": -1}, "seed", "integer"),
    ({**GOOD, "seed": 1.5}, "seed", "integer"),
    ({**GOOD, "sede": 1}, "sede", "unknown key"),
    ({"seed": 1}, "parameters", "missing or empty"),
    ({"seed": 1, "parameters": {"omega_1": {"sigma": 0.1}}}, "parameters.omega_1.dist",
     "missing"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "gauss", "sigma": 0.1}}},
     "parameters.omega_1.dist", "unknown distribution"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "normal"}}},
     "parameters.omega_1.sigma", "missing"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "normal", "sigma": -0.1}}},
     "parameters.omega_1.sigma", ">= 0"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "normal", "sigma": float("inf")}}},
     "parameters.omega_1.sigma", "finite"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "normal", "sigma": 0.1,
                                            "low": 1}}},
     "parameters.omega_1.low", "not a key"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "uniform", "low": 0.1,
                                            "high": 0.1}}},
     "parameters.omega_1.high", "must exceed"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "uniform", "low": -1.5,
                                            "high": 0.1}}},
     "parameters.omega_1.low", "above -1"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "lognormal", "sigma": 0.1,
                                            "relative": False}}},
     "parameters.omega_1.relative", "relative only"),
    ({"seed": 1, "parameters": {"omega_1": {"dist": "normal", "sigma": 0.1,
                                            "relative": "yes"}}},
     "parameters.omega_1.relative", "true or false"),
    ({**GOOD, "correlations": [{"between": ["omega_1", "T"], "rho": 0.1}]},
     "correlations[1].between", "not a dispersed"),
    ({**GOOD, "correlations": [{"between": ["omega_1", "zeta_1"], "rho": 1.0}]},
     "correlations[1].rho", "(-1, 1)"),
    ({**GOOD, "correlations": [{"between": ["omega_1", "omega_1"], "rho": 0.1}]},
     "correlations[1].between", "itself"),
    ({**GOOD, "correlations": [
        {"between": ["omega_1", "zeta_1"], "rho": 0.9},
        {"between": ["omega_1", "lambda_rg_1"], "rho": 0.9},
        {"between": ["zeta_1", "lambda_rg_1"], "rho": -0.9}]},
     "correlations", "positive definite"),
]


@pytest.mark.parametrize("data,field,words", BAD)
def test_bad_files_name_the_field(data, field, words) -> None:
    with pytest.raises(DispersionError) as e:
        dispersion_from_dict(data, "d.toml")
    msg = str(e.value)
    assert "\n" not in msg
    assert msg.startswith(f"d.toml: {field}: "), msg
    assert words in msg


def test_load_and_unknown_vehicle_key(tmp_path) -> None:
    p = tmp_path / "d.toml"
    p.write_text('seed = 3\n[parameters.omega_9]\ndist = "normal"\nsigma = 0.1\n')
    d = load_dispersion(p)
    with pytest.raises(DispersionError, match="omega_9: not a key of the vehicle"):
        d.check_keys(vehicle_keys(3))
    p.write_text("seed = ")
    with pytest.raises(DispersionError, match="<toml>"):
        load_dispersion(p)
    with pytest.raises(DispersionError, match="file not found"):
        load_dispersion(tmp_path / "missing.toml")
