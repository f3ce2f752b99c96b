"""Tests of booster_sym.inputs.greensite: data files, mapping, shipped vehicles."""

from __future__ import annotations

import math
import subprocess
import sys
import tomllib
import warnings
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from booster_sym.inputs import greensite
from booster_sym.inputs.greensite import (
    AUTOPILOT_COLUMNS,
    PROFILE_COLUMNS,
    SHIPPED_TIMES,
    GreensiteAssumptions,
    greensite_vehicle,
    load_autopilot,
    load_profile,
    tail_wags_dog_vehicle,
    vehicle_toml_text,
    write_vehicle_toml,
)
from booster_sym.inputs.vehicle import load_vehicle

DATA = Path(greensite.__file__).resolve().parents[1] / "data"
VEHICLES = DATA / "vehicles"
SHIPPED = [f"greensite_t{t:03d}" for t in SHIPPED_TIMES] + ["tail_wags_dog"]


def _close(a: float, b: float, rel: float = 1e-12) -> bool:
    return math.isclose(a, b, rel_tol=rel, abs_tol=0.0) or a == b


def _load_quietly(path: Path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return load_vehicle(path)


# --------------------------------------------------------------------------
# data files


@pytest.mark.parametrize("name", ["greensite_profile.csv", "greensite_autopilot.csv"])
def test_data_header_names_the_source(name: str) -> None:
    text = resources.files("booster_sym").joinpath("data", name).read_text("utf-8")
    header = "\n".join(line for line in text.splitlines() if line.startswith("#"))
    for needle in (
        "A. L. Greensite",
        "Analysis and Design of Space Vehicle Flight Control",
        "Spartan Books, 1970",
        "AlessandroZavoli/Rocket-Attitude-Dynamics",
        "Controller.txt",
    ):
        assert needle in header, needle


def test_profile_header_documents_columns_and_suspect_v0() -> None:
    text = (DATA / "greensite_profile.csv").read_text("utf-8")
    header = "\n".join(line for line in text.splitlines() if line.startswith("#"))
    for column in PROFILE_COLUMNS:
        assert f"#   {column} " in header, column
    assert "m = Tc/a3" in header and "I = Tc*l_c/K1" in header
    assert "l_c = 9.84 m" in header
    assert "SUSPECT" in header and "V(1)" in header


def test_profile_shape_and_columns() -> None:
    prof = load_profile()
    assert tuple(prof) == PROFILE_COLUMNS
    assert all(a.shape == (151,) for a in prof.values())
    np.testing.assert_array_equal(prof["t"], np.arange(151.0))
    assert prof["V"][0] == 0.0 and prof["V"][1] == pytest.approx(412.31975)
    # fresh copies: modifying one does not change the next
    prof["Tc"][:] = 0.0
    assert load_profile()["Tc"][0] == pytest.approx(1368994.9008)


def test_profile_spot_values() -> None:
    prof = load_profile()
    row = {k: float(a[72]) for k, a in prof.items()}
    assert row["Tc"] == 1521292.0841
    assert row["omega1"] == 18.9 and row["sigma_ins"] == 0.178
    assert row["phi_tvc"] == 4.310e-05 and row["phi_ins"] == 0.8
    assert row["Q"] == pytest.approx(42416.2518)
    assert prof["Mach"][150] == pytest.approx(9.41694433)


def test_autopilot() -> None:
    ap = load_autopilot()
    assert tuple(k for k in ap if k in AUTOPILOT_COLUMNS) == AUTOPILOT_COLUMNS
    np.testing.assert_array_equal(ap["t"], np.arange(0.0, 151.0, 10.0))
    assert ap["LP_zeta_zero"] == 0.2 and ap["LP_zeta_pole"] == 0.5
    assert ap["K_theta"][7] == 1.8 and ap["K_theta_dot"][7] == 0.5
    # the source's bending filter sits 4 rad/s above the bending frequency
    omega1 = load_profile()["omega1"][::10]
    np.testing.assert_allclose(ap["LP_omega"] - omega1, 4.0, atol=1e-7)


def test_derived_mass_and_inertia_match_max_q_study() -> None:
    # README: a max-q study quotes m = 7.38e4 kg, I = 3.28e6 kg m^2 at 72 s.
    prof = load_profile()
    m = prof["Tc"][72] / prof["a3"][72]
    inertia = prof["Tc"][72] * 9.84 / prof["K1"][72]
    assert m == pytest.approx(7.38e4, rel=0.01)
    assert inertia == pytest.approx(3.28e6, rel=0.01)
    v = greensite_vehicle(72)
    assert v.m == pytest.approx(m, rel=1e-15)
    assert v.I == pytest.approx(inertia, rel=1e-15)
    assert v.T == prof["Tc"][72] and v.l_g == 9.84


# --------------------------------------------------------------------------
# the mapping


@pytest.mark.parametrize("t", [0, 1, 17, 40, 72, 99, 110, 150])
def test_integer_time_uses_the_row(t: int) -> None:
    prof = load_profile()
    row = {k: float(a[t]) for k, a in prof.items()}
    v = greensite_vehicle(t)
    mode = v.modes[0]
    m = row["Tc"] / row["a3"]
    inertia = row["Tc"] * 9.84 / row["K1"]
    assert v.name == f"greensite_t{t:03d}"
    assert v.T == row["Tc"]
    assert _close(v.m, m) and _close(v.I, inertia)
    assert mode.omega == row["omega1"]
    assert _close(mode.phi_g, math.sqrt(m * row["phi_tvc"]))
    assert _close(mode.lambda_ig, row["sigma_ins"] * math.sqrt(m * row["phi_tvc"]))
    assert mode.lambda_rg == mode.lambda_ig
    assert _close(mode.lambda_g, -4.65 / 23.0 * mode.phi_g)
    assert _close(v.aero["CNa_qS"], -row["A6"] * inertia / 10.39)
    # issue 13: a_x is dV/dt = (Tc + CD_qS)/m - g cos(beta) (the data's a3 =
    # Tc/m is the sensed acceleration; CD_qS = 0, beta = 0 assumed), no longer
    # Tc/m
    assert _close(v.aero["a_x"], row["Tc"] / m - 9.81)
    assert _close(v.aero["a_x"], row["a3"] - 9.81)
    v_expected = prof["V"][1] if t == 0 else row["V"]
    assert v.aero["V"] == v_expected


def test_normalization_free_products() -> None:
    # lambda_ig*phi_g/m = sigma_ins*phi_tvc whatever Y_g; phi_g scales as sqrt(Y_g)
    prof = load_profile()
    base = greensite_vehicle(72)
    other = greensite_vehicle(72, GreensiteAssumptions(gimbal_displacement=2.0))
    for v in (base, other):
        mode = v.modes[0]
        product = mode.lambda_ig * mode.phi_g / v.m
        assert _close(product, prof["sigma_ins"][72] * prof["phi_tvc"][72])
        assert mode.lambda_ig * mode.phi_g > 0.0  # forward sensor: cases 2/4
        assert mode.lambda_g / mode.phi_g < 0.0
    assert _close(other.modes[0].phi_g, math.sqrt(2.0) * base.modes[0].phi_g)


def test_sr_rd_from_autopilot_gains() -> None:
    ap = load_autopilot()
    assert greensite_vehicle(70).SR_rd == pytest.approx(0.5 / 1.8, rel=1e-15)
    k = np.interp(72.0, ap["t"], ap["K_theta"])
    kd = np.interp(72.0, ap["t"], ap["K_theta_dot"])
    assert greensite_vehicle(72).SR_rd == pytest.approx(kd / k, rel=1e-15)
    fixed = greensite_vehicle(72, GreensiteAssumptions(sr_rd=0.3))
    assert fixed.SR_rd == 0.3


def test_fractional_time_interpolates_linearly() -> None:
    prof = load_profile()
    v = greensite_vehicle(72.25)
    tc = 0.75 * prof["Tc"][72] + 0.25 * prof["Tc"][73]
    a3 = 0.75 * prof["a3"][72] + 0.25 * prof["a3"][73]
    assert v.T == pytest.approx(tc, rel=1e-14)
    assert v.m == pytest.approx(tc / a3, rel=1e-14)
    assert v.modes[0].omega == pytest.approx(
        0.75 * prof["omega1"][72] + 0.25 * prof["omega1"][73], rel=1e-14
    )
    assert v.name == "greensite_t72.25"
    # V(0) = 0 is replaced by V(1) before interpolating
    assert greensite_vehicle(0.5).aero["V"] == pytest.approx(prof["V"][1])


@pytest.mark.parametrize("t", [-1e-9, -1.0, 150.000001, 151.0, math.inf, math.nan])
def test_out_of_range_time_raises(t: float) -> None:
    with pytest.raises(ValueError, match="outside the data"):
        greensite_vehicle(t)


@pytest.mark.parametrize("t", ["72", None, True])
def test_non_number_time_raises(t: object) -> None:
    with pytest.raises(TypeError):
        greensite_vehicle(t)  # type: ignore[arg-type]


def test_assumptions_validation() -> None:
    with pytest.raises(ValueError, match="length"):
        GreensiteAssumptions(length=0.0)
    with pytest.raises(ValueError, match="gimbal_displacement"):
        GreensiteAssumptions(gimbal_displacement=-1.0)
    with pytest.raises(ValueError, match="finite"):
        GreensiteAssumptions(m_n=math.nan)


def test_defaults_and_source_text() -> None:
    a = GreensiteAssumptions()
    v = greensite_vehicle(72)
    assert (v.m_n, v.l_n, v.I_n, v.omega_n, v.zeta_n) == (450.0, 0.6, 250.0, 70.0, 0.7)
    assert v.modes[0].zeta == 0.005
    assert v.aero["CD_qS"] == 0.0 and v.aero["g_cos_beta"] == 9.81
    assert v.aero["l_p"] == 10.39
    assert "A. L. Greensite" in v.source and "Assumed:" in v.source
    assert a.describe() in v.source
    assert "V(1) used" in greensite_vehicle(0).source
    assert "V(1) used" not in v.source


# --------------------------------------------------------------------------
# shipped vehicle files


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_vehicle_loads_without_warnings(name: str) -> None:
    v = _load_quietly(VEHICLES / f"{name}.toml")
    assert v.name == name and v.n_modes == 1


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_vehicle_header(name: str) -> None:
    text = (VEHICLES / f"{name}.toml").read_text("utf-8")
    comments = [line[1:].strip() for line in text.splitlines() if line.startswith("#")]
    header = " ".join(comments)  # wrapped lines joined
    assert "Generated by booster_sym.inputs.greensite" in header
    assert "A. L. Greensite" in header and "Rocket-Attitude-Dynamics" in header
    assert "Assumed:" in header


@pytest.mark.parametrize("t", SHIPPED_TIMES)
def test_shipped_greensite_files_equal_regenerated(t: int) -> None:
    shipped = _load_quietly(VEHICLES / f"greensite_t{t:03d}.toml")
    fresh = greensite_vehicle(t)
    assert shipped.name == fresh.name and shipped.source == fresh.source
    a, b = shipped.values(), fresh.values()
    assert a.keys() == b.keys()
    for key in a:
        assert _close(a[key], b[key]), key


def test_shipped_tail_wags_dog_equals_regenerated() -> None:
    shipped = _load_quietly(VEHICLES / "tail_wags_dog.toml")
    fresh = tail_wags_dog_vehicle()
    assert shipped.name == fresh.name and shipped.source == fresh.source
    a, b = shipped.values(), fresh.values()
    for key in a:
        assert _close(a[key], b[key]), key


def test_tail_wags_dog_dominates() -> None:
    """omega_1*sqrt(a_bar_1) > omega_z1, by hand from the raw TOML numbers."""
    raw = tomllib.loads((VEHICLES / "tail_wags_dog.toml").read_text("utf-8"))
    T, m, inertia, l_g = raw["T"], raw["m"], raw["I"], raw["l_g"]
    m_n, l_n, I_n = raw["m_n"], raw["l_n"], raw["I_n"]
    mode = raw["modes"][0]
    omega, phi_g, lambda_g = mode["omega"], mode["phi_g"], mode["lambda_g"]
    l_1 = l_n * phi_g - (I_n / m_n) * lambda_g
    a_bar_1 = 1.0 - T * phi_g * lambda_g / (m * omega**2)
    omega_z1 = math.sqrt(T * phi_g / (m_n * l_1))
    resonance = omega * math.sqrt(a_bar_1)
    assert a_bar_1 > 0.0 and l_1 > 0.0
    assert resonance > 1.2 * omega_z1
    # the fuller Fig. 2 expression agrees on the ordering
    I_E = I_n + m_n * l_n * l_g
    omega_z1_full = math.sqrt(
        (T * phi_g * (1.0 - I_E / inertia) - (T / m) * lambda_g * m_n * l_n)
        / (m_n * l_1)
    )
    assert resonance > 1.2 * omega_z1_full
    # whereas the shipped Greensite vehicles are not tail-wags-dog dominated
    for t in SHIPPED_TIMES:
        v = greensite_vehicle(t)
        md = v.modes[0]
        l_i = v.l_n * md.phi_g - (v.I_n / v.m_n) * md.lambda_g
        a_bar = 1.0 - v.T * md.phi_g * md.lambda_g / (v.m * md.omega**2)
        omega_zi = math.sqrt(v.T * md.phi_g / (v.m_n * l_i))
        omega_z0 = math.sqrt(v.T * v.l_g / (v.I_n + v.m_n * v.l_n * v.l_g))
        assert md.omega * math.sqrt(a_bar) < omega_zi < omega_z0


def test_write_vehicle_toml_round_trip(tmp_path: Path) -> None:
    v = greensite_vehicle(33.3, GreensiteAssumptions(m_n=500.0, beta_deg=30.0))
    path = write_vehicle_toml(v, tmp_path / "v.toml", comment="line one\nline two")
    text = path.read_text("utf-8")
    assert text.startswith("# line one\n# line two\n")
    assert text == vehicle_toml_text(v, comment="line one\nline two")
    back = _load_quietly(path)
    assert back.name == v.name and back.source == v.source
    assert back.values() == v.values()  # repr floats: exact round trip
    assert back.aero["g_cos_beta"] == pytest.approx(9.81 * math.cos(math.pi / 6))


def test_write_vehicle_toml_escapes_strings(tmp_path: Path) -> None:
    v = greensite_vehicle(10).replace(name='odd "name" \\', source='a\tb "c"\nd')
    back = _load_quietly(write_vehicle_toml(v, tmp_path / "odd.toml"))
    assert back.name == v.name and back.source == v.source


def test_toml_round_trips_through_tomllib() -> None:
    """tomllib reads back exactly the vehicle's dictionary, and tomli_w wrote it."""
    import tomli_w

    vehicles = [greensite_vehicle(t) for t in (0, 72.5, 150)]
    vehicles += [tail_wags_dog_vehicle(),
                 greensite_vehicle(10).replace(name='odd "name" \\',
                                               source='a\tb "c"\nd \u00e9')]
    for v in vehicles:
        text = vehicle_toml_text(v, comment="title\nsecond line")
        assert tomllib.loads(text) == v.to_dict(), v.name
        body = text[text.index("\n\n") + 2:]  # after the comment header
        assert body == tomli_w.dumps(v.to_dict())
        header = text[:text.index("\n\n")].splitlines()
        assert header[:2] == ["# title", "# second line"]
        assert all(line.startswith("#") for line in header)
        assert "# Units (SI):" in header
        assert any(line.split()[1:] == ["modes.lambda_g", "1/m"] for line in header)
    assert tomllib.loads(vehicle_toml_text(vehicles[0])) == vehicles[0].to_dict()


def test_toml_rejects_non_finite() -> None:
    v = greensite_vehicle(40).replace(T=float("nan"))
    with pytest.raises(ValueError, match="non-finite"):
        vehicle_toml_text(v)


def test_module_command_regenerates_shipped_files(tmp_path: Path) -> None:
    """``python -m booster_sym.inputs.greensite DIR`` writes the shipped files byte for
    byte (the shipped ones are up to date), and their values equal the code's."""
    res = subprocess.run([sys.executable, "-m", "booster_sym.inputs.greensite",
                          str(tmp_path)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written == sorted(f"{name}.toml" for name in SHIPPED)
    assert res.stdout.split() == [str(tmp_path / f"{name}.toml") for name in SHIPPED]
    for name in SHIPPED:
        fresh = (tmp_path / f"{name}.toml").read_text("utf-8")
        shipped = (VEHICLES / f"{name}.toml").read_text("utf-8")
        assert fresh == shipped, f"{name}.toml is stale: regenerate it"
        assert tomllib.loads(shipped) == tomllib.loads(fresh)
    for t in SHIPPED_TIMES:
        raw = tomllib.loads((VEHICLES / f"greensite_t{t:03d}.toml").read_text("utf-8"))
        assert raw == greensite_vehicle(t).to_dict()
    raw = tomllib.loads((VEHICLES / "tail_wags_dog.toml").read_text("utf-8"))
    assert raw == tail_wags_dog_vehicle().to_dict()
