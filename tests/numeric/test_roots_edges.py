"""The float zero finder at the edges of its domain (issue 9).

Three defects of :func:`booster_sym.numeric.roots.zeros`, each once a ``known_bug`` of
the hostile suite (``tests/data/hostile``), and the corners of the numeric
box (``test_domain.box_vehicle``) where finite zeros were lost. Every number
is checked against a route that does not touch the code under test: the
60-digit reference of ``tests/reference_zeros.py`` (mpmath, from the float
inputs) or exact rational arithmetic (:class:`fractions.Fraction`).

* ``sensed_tiny.toml`` (a mode sensed at ``|lambda| = 1e-100``): the
  Curtis-Reid scaling shared the defect of the 1e-100 coupling out over a
  cycle of six entries of the Rosenbrock matrix, leaving them ``2^+-55``
  from 1, and the pencil put the rigid-body pair ``+-j omega_z0`` at
  infinity, unflagged.
* ``abar_one_ulp_negative.toml`` (``a_bar_1`` one ulp below 0): the bound took
  each entry as uncertain by ``gamma`` of its rounded value; ``a_bar_1
  omega_1^2`` is formed by cancellation, its error is ``eps`` of the terms,
  1e15 times more. Each entry's error is now bounded by running the Fig. 2
  arithmetic with its roundings found exactly; an exact cancellation stays
  exact. Where ``S_theta`` rounds to about 0 as well, the zeros near the
  origin form a cluster, bounded from the Taylor coefficients.
* ``S_theta_I_E_zero_rigid.toml``: ``(RF)_b`` vanishes identically; the
  singular pencil gave a zero at 0 and two at infinity.
* The box corners: zeros beyond ``INFINITE * omega_ref`` counted as infinite;
  the numerator's resolved degree now says they exist, and the vehicle goes
  to the mpmath route with a named warning.
"""

from __future__ import annotations

import math
import random
import warnings
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from helpers import box_vehicle, random_values, strict_loads
from mpmath import mp, mpc
from reference_zeros import reference_zeros

from booster_sym.cli.app import main
from booster_sym.inputs.vehicle import VehicleWarning, load_vehicle, vehicle_from_dict
from booster_sym.numeric import roots
from booster_sym.numeric.fig2 import ModelWarning
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.roots import zeros, zeros_mpmath

HOSTILE_DIR = Path(__file__).resolve().parents[1] / "data" / "hostile"


def load_values(name: str) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        return load_vehicle(HOSTILE_DIR / name).values()


def quiet_zeros(values: dict) -> roots.Zeros:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return zeros(values)


def assert_reference_inside(zs: roots.Zeros, values: dict) -> list[complex]:
    """Every zero of the 60-digit reference within the bound of one of ours."""
    ref = reference_zeros(values, dps=60)
    assert len(zs.values) == len(ref), (zs.values, [complex(r) for r in ref])
    free = list(range(len(ref)))
    for k, z in enumerate(zs.values):
        j = min(free, key=lambda i: abs(complex(ref[i]) - z))
        free.remove(j)
        with mp.workdps(60):
            err = abs(mpc(z) - ref[j])
        assert err <= zs.error_bounds[k], (z, complex(ref[j]), float(err),
                                           zs.error_bounds[k])
    return [complex(r) for r in ref]


# --------------------------------------------------------------------------
# 1. a mode sensed at 1e-100: the rigid-body pair is found


def test_sensed_tiny_keeps_the_rigid_body_pair() -> None:
    values = load_values("sensed_tiny.toml")
    zs = quiet_zeros(values)
    ref = assert_reference_inside(zs, values)
    assert zs.infinite == 0 and zs.method == "rosenbrock-pencil"
    # +-j omega_z0 (omega_z0^2 = -S_theta I/I_E, from the vehicle's numbers)
    v = {k: Fraction(x) for k, x in values.items()}
    I_E = v["I_n"] + v["m_n"] * v["l_n"] * v["l_g"]
    S_theta = -(v["T"] * v["l_g"] / v["I"]) * (1 + v["m_n"] * v["l_n"]
                                                / (v["m"] * v["l_g"]))
    omega_z0 = math.sqrt(float(-S_theta * v["I"] / I_E))
    assert omega_z0 == pytest.approx(71.745, abs=1e-3)
    top = zs.values[np.argmax(zs.values.imag)]
    assert top == complex(0.0, top.imag)  # on the axis, exactly
    assert abs(top.imag - omega_z0) <= 1e-12 * omega_z0
    assert sum(abs(abs(r) - omega_z0) < 1e-9 for r in ref) == 2
    assert not zs.ill_conditioned


@pytest.mark.parametrize("exponent", [-20, -45, -60, -100, -160, -230, -300])
@pytest.mark.parametrize("which", ["both", "opposite", "rg", "ig"])
def test_tiny_sensing_any_size(exponent: int, which: str) -> None:
    """From 1e-20 to 1e-300, by either gyro or both: all five zeros."""
    values = load_values("sensed_tiny.toml")
    x = 10.0 ** exponent
    values["lambda_rg_1"] = 0.0 if which == "ig" else x
    values["lambda_ig_1"] = {"both": x, "opposite": -x, "rg": 0.0, "ig": x}[which]
    zs = quiet_zeros(values)
    assert_reference_inside(zs, values)
    assert zs.infinite == 0 and not zs.ill_conditioned


def test_a_negligible_coupling_is_left_out_of_the_scaling() -> None:
    """The scaled Rosenbrock matrix of sensed_tiny: every entry but the two
    1e-100 couplings within 2^SPREAD of 1 (it was 2^+-55), the couplings
    below 2^-NEGLIGIBLE."""
    system = roots.rosenbrock(BoosterModel.from_values(load_values(
        "sensed_tiny.toml"), "simplified"))
    M = np.abs(np.stack([system.R0, system.R1, system.R2])).max(axis=0)
    raw = np.abs(roots.rosenbrock_raw(BoosterModel.from_values(load_values(
        "sensed_tiny.toml"), "simplified"))).max(axis=0)
    tiny = (raw > 0) & (raw < 1e-90)
    assert tiny.sum() == 1   # the gyro row's entry of the mode's column
    logs = np.log2(M[(M > 0) & ~tiny])
    assert np.abs(logs).max() <= roots.SPREAD
    assert np.log2(M[tiny]).max() < -roots.NEGLIGIBLE


# --------------------------------------------------------------------------
# 2. a_bar one ulp below 0: the bound holds the reference


def test_abar_one_ulp_negative_bound_holds_the_reference() -> None:
    values = load_values("abar_one_ulp_negative.toml")
    # exactly: a_bar_1 = 1 - T phi lambda/(m omega^2) = -1.776e-16, rounded -2.2e-16
    v = {k: Fraction(x) for k, x in values.items()}
    exact = 1 - v["T"] * v["phi_g_1"] * v["lambda_g_1"] / (v["m"] * v["omega_1"] ** 2)
    rounded = 1 - values["T"] * values["phi_g_1"] * values["lambda_g_1"] / (
        values["m"] * values["omega_1"] ** 2)
    assert exact < 0 and abs(rounded - float(exact)) > 0.2 * abs(float(exact))
    zs = quiet_zeros(values)
    ref = assert_reference_inside(zs, values)
    small = min(ref, key=abs)
    assert 1.7e-13 < small.real < 1.8e-13 and small.imag == 0
    k = int(np.argmin(np.abs(zs.values)))
    assert zs.error_bounds[k] >= abs(small - zs.values[k])
    # the bound is honest, not vacuous: far below the next zero (0.067)
    assert zs.error_bounds[k] < 1e-9


@pytest.mark.parametrize("ulps", [-3, -2, -1, 1, 2, 3, 40])
def test_abar_near_zero_every_ulp(ulps: int) -> None:
    """lambda_g a few ulps either side of a_bar = 0 (lambda_g = 10)."""
    values = load_values("abar_zero.toml")
    lam = values["lambda_g_1"]
    for _ in range(abs(ulps)):
        lam = math.nextafter(lam, math.copysign(math.inf, ulps))
    values["lambda_g_1"] = lam
    assert_reference_inside(quiet_zeros(values), values)


def test_rounding_scale_covers_the_cancellation() -> None:
    """The mode's constant denominator coefficient (a_bar omega^2, up to the
    factor of its p^2 coefficient) is formed by cancellation: its rounding
    error, from exact arithmetic, is far beyond gamma of the result (the old
    uncertainty) and within gamma of its rounding scale."""
    values = load_values("abar_one_ulp_negative.toml")
    model = BoosterModel.from_values(values, "simplified")
    R = roots.rosenbrock_raw(model)
    S = roots.rosenbrock_scale(model)
    den0, scale = R[0, 1, 1], S[0, 1, 1]
    den2 = R[2, 1, 1]   # the same factor times 1: the p^2 coefficient
    v = {k: Fraction(x) for k, x in values.items()}
    exact_ratio = v["omega_1"] ** 2 - v["T"] * v["phi_g_1"] * v["lambda_g_1"] / v["m"]
    err = abs(Fraction(den0) - exact_ratio * Fraction(den2))
    assert err > 1e3 * roots.COEFFICIENT_RTOL * abs(den0)
    assert err <= roots.COEFFICIENT_RTOL * scale
    assert np.all(S >= np.abs(R)) and np.all(S[R != 0] > 0)


@pytest.mark.parametrize("name", ["S_theta_zero.toml", "S_theta_I_E_zero.toml",
                                  "abar_zero.toml"])
def test_an_exact_cancellation_stays_exact(name: str) -> None:
    """Where the data cancel exactly (binary: l_g m + l_n m_n = 0, T phi_g
    lambda_g = m omega^2, checked in rationals), the zeros at the origin are
    exact (value 0, bound 0) on both routes; a rounding that only happens to
    give 0 is not (next test)."""
    values = load_values(name)
    v = {k: Fraction(x) for k, x in values.items()}
    exact = (v["l_g"] * v["m"] + v["l_n"] * v["m_n"] == 0 if name.startswith(
        "S_theta") else v["T"] * v["phi_g_1"] * v["lambda_g_1"]
        == v["m"] * v["omega_1"] ** 2)
    assert exact
    origin = 2 if name.startswith("S_theta") else 1
    for zs in (quiet_zeros(values), zeros_mpmath(values, 30)):
        at0 = zs.values == 0
        assert at0.sum() == origin and np.all(zs.error_bounds[at0] == 0), zs.method
        assert not zs.ill_conditioned


def _near_degenerate(rng: np.random.Generator, t: int) -> dict:
    n = int(rng.integers(1, 4))
    v = random_values(rng, n, aero=bool(rng.integers(2)))
    i = int(rng.integers(1, n + 1))
    lam = v["m"] * v[f"omega_{i}"] ** 2 / (v["T"] * v[f"phi_g_{i}"])
    for _ in range(int(rng.integers(0, 4))):   # a_bar_i a few ulps from 0
        lam = math.nextafter(lam, float(rng.choice([-math.inf, math.inf])))
    v[f"lambda_g_{i}"] = lam
    if t % 2:   # S_theta rounded to about 0 as well: a cluster at the origin
        v["l_n"] = -v["l_g"] * v["m"] / v["m_n"] * (1 + (t % 4 == 1) * 1e-15)
        v["I_n"] = 2 * v["m_n"] * v["l_n"] ** 2
    return v


@pytest.mark.parametrize("chunk", range(3))
def test_near_degenerate_vehicles_are_bounded(chunk: int) -> None:
    """a_bar_i a few ulps from 0, alone or with S_theta rounded to about 0
    (a double or triple zero near the origin, which the pencil put at 1e-20
    with a bound of 3e-20 where the reference has 8e-17): every reference
    zero within its bound (the old bounds failed 650 of 2124 such zeros)."""
    rng = np.random.default_rng(3100 + chunk)
    for t in range(40):
        values = _near_degenerate(rng, t)
        assert_reference_inside(quiet_zeros(values), values)


# --------------------------------------------------------------------------
# 3. (RF)_b identically zero: no zero set


def _rigid_zero() -> dict:
    values = load_values("S_theta_I_E_zero_rigid.toml")
    v = {k: Fraction(x) for k, x in values.items()}
    assert v["l_g"] * v["m"] + v["l_n"] * v["m_n"] == 0          # S_theta = 0
    assert v["I_n"] + v["m_n"] * v["l_n"] * v["l_g"] == 0        # I_E = 0
    return values


def _with_mode(values: dict, **mode: float) -> dict:
    out = dict(values)
    base = {"omega": 18.9, "zeta": 0.005, "phi_g": 1.8, "lambda_g": -0.22,
            "lambda_rg": -0.15, "lambda_ig": -0.15}
    base.update(mode)
    out.update({f"{k}_1": x for k, x in base.items()})
    return out


@pytest.mark.parametrize("case", ["rigid", "not-sensed", "not-forced"])
def test_identically_zero_has_no_zero_set(case: str) -> None:
    values = _rigid_zero()
    if case == "not-sensed":
        values = _with_mode(values, lambda_rg=0.0, lambda_ig=0.0)
    elif case == "not-forced":
        values = _with_mode(values, phi_g=0.0, lambda_g=0.0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        zs = zeros(values)
    assert zs.identically_zero and zs.pairs() is None
    assert len(zs.values) == 0 and zs.infinite is None and zs.error_bounds is None
    named = [w.message for w in caught if isinstance(w.message, ModelWarning)
             and w.message.code == "no-rigid-response"]
    assert len(named) == 1 and named[0].field == "l_n"
    assert "vanishes identically" in str(named[0]) and zs.notes == (str(named[0]),)
    with pytest.raises(ArithmeticError, match="vanishes identically"):
        zeros_mpmath(values, 30)   # the second route says so too


def test_a_sensed_mode_gives_a_zero_set_again() -> None:
    """S_theta = I_E = 0 with a mode forced and sensed: (RF)_b != 0."""
    values = _with_mode(_rigid_zero())
    zs = quiet_zeros(values)
    assert not zs.identically_zero and len(zs.values) > 0
    mp_zs = zeros_mpmath(values, 40)
    assert len(mp_zs.values) == len(zs.values)
    for z, b in zip(zs.values, zs.error_bounds, strict=True):
        k = int(np.argmin(np.abs(mp_zs.values - z)))
        assert abs(mp_zs.values[k] - z) <= b + mp_zs.error_bounds[k]


@pytest.mark.parametrize("ulps", [-1, 1, 3])
def test_nearly_identically_zero_is_bounded_honestly(ulps: int) -> None:
    """l_n a few ulps off S_theta = I_E = 0: (RF)_b != 0, but S_theta and I_E
    are formed by cancellation with rounding errors of their own size: the
    pair +-j omega_z0 is not resolved in float64, and says so (its bound
    holds the 60-digit reference; ill-conditioned)."""
    values = _rigid_zero()
    for _ in range(abs(ulps)):
        values["l_n"] = math.nextafter(values["l_n"], math.copysign(math.inf, ulps))
    zs = quiet_zeros(values)
    assert not zs.identically_zero
    assert_reference_inside(zs, values)
    assert zs.ill_conditioned


@pytest.mark.parametrize("l_g", [2.1, 3.3, 0.7])
def test_vanishing_to_float_precision_is_handed_to_mpmath(l_g: float) -> None:
    """S_theta = 0 exactly but I_E = I_n + m_n l_n l_g a rounding residue, not
    0 (rationals): N(p) = -m I_E p^2 (1 + SR p), zeros 0, 0 and -1/SR; every
    coefficient vanishes against its float64 rounding scale, so the zeros are
    taken from mpmath, with a named warning."""
    values = _rigid_zero()
    values["l_g"] = l_g
    values["l_n"] = -l_g * values["m"] / values["m_n"]
    values["I_n"] = -values["m_n"] * values["l_n"] * l_g
    v = {k: Fraction(x) for k, x in values.items()}
    assert v["l_g"] * v["m"] + v["l_n"] * v["m_n"] == 0
    assert v["I_n"] + v["m_n"] * v["l_n"] * v["l_g"] != 0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        zs = zeros(values)
    assert zs.method == f"mpmath-polyroots-{roots.MPMATH_DPS}"
    codes = [w.message.code for w in caught if isinstance(w.message, ModelWarning)]
    assert codes == ["zeros-by-mpmath"] and len(zs.notes) == 1
    truth = sorted([0.0, 0.0, float(-1 / v["SR_rd"])])
    got = sorted(zip(zs.values.real, zs.error_bounds, strict=True))
    assert np.all(zs.values.imag == 0) and len(got) == 3
    for (z, b), t in zip(got, truth, strict=True):
        assert abs(z - t) <= b + 1e-15 * abs(t)


def test_analyze_json_says_null(capsys) -> None:
    path = HOSTILE_DIR / "S_theta_I_E_zero_rigid.toml"
    code = main(["analyze", str(path), "--json"])
    out = capsys.readouterr()
    assert code == 0
    doc = strict_loads(out.out)
    assert doc["zeros"] is None and doc["zeros_error_bound"] is None
    assert doc["zeros_at_infinity"] is None and doc["zeros_ill_conditioned"] is None
    lines = [x for x in out.err.splitlines() if "vanishes identically" in x]
    assert len(lines) == 1 and f"{path}: l_n: " in lines[0]


# --------------------------------------------------------------------------
# 4. the corners of the box: zeros beyond the pencil's reach


@pytest.mark.parametrize("seed", [1008, 1013, 1044, 1048, 1049])
def test_box_corners_keep_every_finite_zero(seed: int) -> None:
    """Zeros up to 1e11 times omega_ref, which the pencil counts as infinite:
    the numerator's resolved degree says they exist, and the vehicle is
    handed over to mpmath (with a named warning), or the pencil has them."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        values = vehicle_from_dict(box_vehicle(random.Random(seed)), "b.toml").values()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        zs = zeros(values)
    ref = assert_reference_inside(zs, values)
    system = roots.rosenbrock(BoosterModel.from_values(values, "simplified"))
    assert roots._numerator_degree(system) == len(ref)
    codes = [w.message.code for w in caught if isinstance(w.message, ModelWarning)]
    if zs.method.startswith("mpmath"):
        assert codes == ["zeros-by-mpmath"] and len(zs.notes) == 1
        assert max(abs(r) for r in ref) > roots.INFINITE * system.omega_ref
    else:
        assert codes == [] and zs.notes == ()


def test_ordinary_vehicles_stay_on_the_float_route(rng) -> None:
    """The hand-over is not taken where the pencil resolves the zeros: the
    resolved degree is the reference's count, no warning."""
    for _ in range(40):
        values = random_values(rng, int(rng.integers(0, 6)),
                               aero=bool(rng.integers(2)))
        with warnings.catch_warnings():
            warnings.simplefilter("error", ModelWarning)
            zs = zeros(values)
        assert zs.method == "rosenbrock-pencil" and zs.notes == ()
        system = roots.rosenbrock(BoosterModel.from_values(values, "simplified"))
        assert roots._numerator_degree(system) == len(reference_zeros(values, 60))


def test_analyze_json_names_the_missing_zero_set(capsys) -> None:
    """analyze --json: zeros, their residual and bounds null, the warning listed."""
    import json

    from booster_sym.cli.app import main

    path = HOSTILE_DIR / "S_theta_I_E_zero_rigid.toml"
    code = main(["analyze", str(path), "--json"])
    out = capsys.readouterr().out
    assert code == 0
    doc = json.loads(out)
    assert doc["zeros"] is None and doc["zeros_max_residual"] is None
    assert any("vanish" in w or "no-rigid-response" in w or "identically" in w
               for w in doc["warnings"]), doc["warnings"]
