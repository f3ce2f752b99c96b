"""Batched zeros (:mod:`booster_sym.numeric.batch`) against the per-vehicle route and
the independent 60-digit reference."""

import numpy as np
import pytest
from helpers import random_values, vehicle_values
from hypothesis import HealthCheck, given, settings
from mpmath import mp, mpc
from reference_zeros import numerator_coefficients, reference_zeros

from booster_sym.numeric import roots
from booster_sym.numeric.batch import (
    STATUS_NAMES,
    BatchZeros,
    batched_zeros,
    structured_arrays,
)

EPS = np.finfo(float).eps


def solve(values_list):
    arrays = structured_arrays(values_list)
    return batched_zeros(*arrays), arrays[5]


def matched_errors(ours, ref, scale):
    """Greedy match of each reference zero to the nearest of ours; returns
    (index into ours, |ours - ref| / max(|ref|, scale)) per reference zero."""
    ours = np.asarray(ours, dtype=complex)
    free = list(range(len(ours)))
    out = []
    for r in np.asarray(ref, dtype=complex):
        k = min(free, key=lambda j: abs(ours[j] - r))
        free.remove(k)
        out.append((k, abs(ours[k] - r) / max(abs(r), scale)))
    return out


def assert_matches_zeros(batch: BatchZeros, row: int, values: dict, w: float):
    """Row ``row`` equals ``roots.zeros(values)`` root by root: to 1e-12 of
    max(|z|, w), or, for an ill-conditioned zero, to 32 eps times its
    condition number (the two routes round their inputs differently)."""
    ref = roots.zeros(values)
    finite = ~np.isnan(batch.values[row])
    ours = batch.values[row][finite]
    assert len(ours) == len(ref.values)
    assert batch.infinite[row] == ref.infinite
    for k, err in matched_errors(ours, ref.values, w):
        cond = batch.conditions[row][finite][k]
        cond = 1.0 if np.isnan(cond) else cond   # a zero exactly on a pole
        assert cond < 1e8
        assert err <= max(1e-12, 32 * EPS * cond), (row, ours[k], err, cond)
    return max((e for _, e in matched_errors(ours, ref.values, w)), default=0.0)


def tweaked_vehicles(rng, n, count):
    """Random plausible vehicles, some with aero terms and degenerate modes
    (undamped, unsensed by the integrating gyro, equal slopes, l_i = 0)."""
    out = []
    for _ in range(count):
        v = random_values(rng, n, aero=bool(rng.integers(2)))
        for i in range(1, n + 1):
            u = rng.random()
            if u < 0.1:
                v[f"zeta_{i}"] = 0.0
            elif u < 0.15:
                v[f"lambda_ig_{i}"] = 0.0
            elif u < 0.2:
                v[f"lambda_rg_{i}"] = v[f"lambda_ig_{i}"]
            elif u < 0.25:
                v[f"lambda_g_{i}"] = v["l_n"] * v[f"phi_g_{i}"] * v["m_n"] / v["I_n"]
        out.append(v)
    return out


# --------------------------------------------------------------------------
# against the per-vehicle route
# --------------------------------------------------------------------------
@pytest.mark.parametrize("n", range(7))
def test_matches_per_vehicle_zeros(n):
    vehicles = tweaked_vehicles(np.random.default_rng(100 + n), n, 300)
    batch, w = solve(vehicles)
    assert batch.values.shape == (300, 2 * n + 3)
    assert not batch.fallback.any()
    worst = max(assert_matches_zeros(batch, v, values, w[v])
                for v, values in enumerate(vehicles))
    assert worst <= 1e-11


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(values=vehicle_values(aero=True))
def test_matches_per_vehicle_zeros_hypothesis(values):
    batch, w = solve([values])
    assert_matches_zeros(batch, 0, values, w[0])
    assert np.nanmax(batch.residuals, initial=0.0) < 1e-12


def test_twenty_modes_match_per_vehicle_zeros():
    vehicles = [random_values(np.random.default_rng(2000 + k), 20) for k in range(100)]
    batch, w = solve(vehicles)
    for v, values in enumerate(vehicles):
        assert_matches_zeros(batch, v, values, w[v])


# --------------------------------------------------------------------------
# against the independent 60-digit reference (tests/reference_zeros.py)
# --------------------------------------------------------------------------
def test_twenty_modes_against_60_digit_numerator():
    """Each batch zero is refined by two Newton steps at 60 digits on the
    reference numerator (built by ``reference_zeros.numerator_coefficients``,
    independent of booster_sym); the limits are distinct zeros of that
    degree-43 polynomial, hence all of them, and the batch zeros are within
    1e-10 of them."""
    vehicles = [random_values(np.random.default_rng(3000 + k), 20) for k in range(100)]
    batch, _ = solve(vehicles)
    assert not batch.fallback.any()
    worst = 0.0
    for v, values in enumerate(vehicles):
        coeffs = numerator_coefficients(values, dps=60)
        assert len(coeffs) == 44
        with mp.workdps(60):
            rev = coeffs[::-1]
            limits = []
            for z0 in batch.values[v]:
                z = mpc(z0)
                for _ in range(2):
                    p, dp = mp.polyval(rev, z, derivative=True)
                    step = p / dp
                    z -= step
                assert abs(step) <= 1e-25 * abs(z)   # quadratic convergence
                limits.append(z)
                worst = max(worst, float(abs(mpc(z0) - z) / abs(z)))
            for i in range(len(limits)):
                for j in range(i):
                    assert abs(limits[i] - limits[j]) > 1e-20 * abs(limits[i])
    assert worst <= 1e-10


def test_twenty_modes_against_reference_zeros():
    values = random_values(np.random.default_rng(2020), 20)
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    batch, _ = solve([values])
    errs = [e for _, e in matched_errors(batch.values[0], ref, 0.0)]
    assert len(ref) == 43 and max(errs) <= 1e-10


# --------------------------------------------------------------------------
# the fallback
# --------------------------------------------------------------------------
@pytest.mark.parametrize("n", [0, 1, 3])
def test_degree_deficit_goes_to_the_fallback(n):
    vehicles = [random_values(np.random.default_rng(40 + k), n) for k in range(5)]
    for v in vehicles:
        v["SR_rd"] = 0.0          # no rate gyro: one zero at infinity
    batch, w = solve(vehicles)
    assert batch.fallback.all()
    assert {STATUS_NAMES[int(s)] for s in batch.status} == {"degree deficit"}
    assert (batch.infinite == 1).all()
    assert np.isnan(batch.values[:, -1]).all()
    assert np.isnan(batch.residuals[:, -1]).all()
    assert not np.isnan(batch.values[:, :-1]).any()
    for v, values in enumerate(vehicles):
        assert_matches_zeros(batch, v, values, w[v])


def test_repeated_zeros_go_to_the_fallback():
    """Two identical modes that no gyro senses: N = r (1 + c s) d^2 has double
    zeros at the mode's poles."""
    values = random_values(np.random.default_rng(7), 3)
    for key in ("omega", "zeta", "phi_g", "lambda_g"):
        values[f"{key}_2"] = values[f"{key}_1"]
    for i in (1, 2):
        values[f"lambda_ig_{i}"] = values[f"lambda_rg_{i}"] = 0.0
    batch, w = solve([values, random_values(np.random.default_rng(8), 3)])
    assert batch.fallback.tolist() == [True, False]
    assert STATUS_NAMES[int(batch.status[0])] == "near-duplicate roots"
    assert_matches_zeros(batch, 0, values, w[0])
    _, _, _, den, _, _ = structured_arrays([values])
    poles = np.roots(den[0, 0][::-1]) * w[0]
    for p in poles:                  # each pole is a zero twice
        assert np.sum(np.abs(batch.values[0] - p) <= 1e-6 * abs(p)) == 2
    assert np.nanmax(batch.residuals[0]) < 1e-12


def test_cancelled_pole_stays_on_the_fast_path():
    """Two identical sensed modes: N has the factor d, a zero exactly at the
    poles (residual 0); found without the fallback."""
    values = random_values(np.random.default_rng(9), 2)
    for key in ("omega", "zeta", "phi_g", "lambda_g", "lambda_ig", "lambda_rg"):
        values[f"{key}_2"] = values[f"{key}_1"]
    batch, w = solve([values])
    assert not batch.fallback[0]
    assert_matches_zeros(batch, 0, values, w[0])


# --------------------------------------------------------------------------
# layout: sorting, padding, symmetry, independence of rows
# --------------------------------------------------------------------------
def test_sorting_identical_to_per_vehicle():
    vehicles = tweaked_vehicles(np.random.default_rng(55), 4, 200)
    vehicles[3]["SR_rd"] = 0.0                       # one padded fallback row
    batch, _ = solve(vehicles)
    for row in batch.values:
        z = row[~np.isnan(row)]
        assert (np.lexsort((z.real, np.round(z.imag, 12))) == np.arange(len(z))).all()
        np.testing.assert_array_equal(roots._sorted(z), z)
        assert np.isnan(row[len(z):]).all()


def test_conjugate_symmetry_is_exact():
    vehicles = tweaked_vehicles(np.random.default_rng(56), 5, 200)
    batch, _ = solve(vehicles)
    for row in batch.values:
        z = row[~np.isnan(row)]
        complex_ = z[z.imag != 0]
        assert sorted(complex_.tolist(), key=lambda x: (x.real, x.imag)) == sorted(
            np.conj(complex_).tolist(), key=lambda x: (x.real, x.imag))
        # real zeros come out with imag exactly 0 (no 1e-17 noise left over)
        assert (np.abs(z.imag) > 1e-9 * np.abs(z)).sum() == len(complex_)


def test_shapes_dtypes_and_padding():
    for n in (0, 2):
        vehicles = [random_values(np.random.default_rng(k), n) for k in range(4)]
        vehicles[1]["SR_rd"] = 0.0
        batch, _ = solve(vehicles)
        m = 2 * n + 3
        assert batch.values.shape == batch.residuals.shape == (4, m)
        assert batch.conditions.shape == (4, m)
        assert batch.infinite.shape == batch.fallback.shape == (4,)
        assert batch.values.dtype == complex and batch.residuals.dtype == float
        assert batch.fallback.dtype == bool and batch.infinite.dtype.kind == "i"
        assert batch.infinite.tolist() == [0, 1, 0, 0]
        assert batch.fallback.tolist() == [False, True, False, False]
        assert np.isnan(batch.values[1, -1]) and np.isnan(batch.residuals[1, -1])
        assert np.isnan(batch.conditions[1, -1])
        assert not np.isnan(batch.values[[0, 2, 3]]).any()
    with pytest.raises(AttributeError):
        batch.values = None                     # frozen


def test_empty_batch_and_bad_input():
    arrays = structured_arrays([])
    assert [a.shape for a in arrays] == [(0, 3), (0, 2), (0, 0, 3), (0, 0, 3),
                                         (0, 0, 2), (0,)]
    batch = batched_zeros(*arrays)
    assert batch.values.shape == (0, 3) and batch.infinite.shape == (0,)
    rigid, rate, num, den, sensed, w = structured_arrays(
        [random_values(np.random.default_rng(1), 2)])
    with pytest.raises(ValueError, match="sensed"):
        batched_zeros(rigid, rate, num, den, sensed[:, :, :1], w)
    with pytest.raises(ValueError, match="w"):
        batched_zeros(rigid, rate, num, den, sensed, np.ones(2))
    bad = den.copy()
    bad[0, 1, 2] = np.nan
    with pytest.raises(ValueError, match="finite"):
        batched_zeros(rigid, rate, num, bad, sensed, w)
    with pytest.raises(ValueError, match="modes"):
        structured_arrays([random_values(np.random.default_rng(1), 1),
                           random_values(np.random.default_rng(1), 2)])


def test_residuals_small_on_plausible_vehicles():
    vehicles = [random_values(np.random.default_rng(900 + k), 6, aero=k % 2 == 1)
                for k in range(500)]
    batch, _ = solve(vehicles)
    assert not batch.fallback.any()
    assert np.nanmax(batch.residuals) < 1e-12
    assert (batch.residuals >= 0).all()
    assert (batch.iterations > 0).all() and (batch.iterations < 40).all()


def test_perturbing_one_vehicle_changes_only_its_row():
    vehicles = [random_values(np.random.default_rng(60 + k), 3) for k in range(50)]
    base, _ = solve(vehicles)
    vehicles[17] = dict(vehicles[17], omega_2=vehicles[17]["omega_2"] * 1.05)
    moved, w = solve(vehicles)
    same = np.arange(50) != 17
    np.testing.assert_array_equal(moved.values[same], base.values[same])
    np.testing.assert_array_equal(moved.residuals[same], base.residuals[same])
    assert np.max(np.abs(moved.values[17] - base.values[17])) > 1e-2
    assert_matches_zeros(moved, 17, vehicles[17], w[17])
    # a row does not depend on the rest of the batch
    alone, _ = solve(vehicles[17:18])
    np.testing.assert_array_equal(alone.values[0], moved.values[17])


def test_rows_do_not_depend_on_threads_or_batch_size():
    import numba

    vehicles = tweaked_vehicles(np.random.default_rng(61), 3, 300)
    arrays = structured_arrays(vehicles)
    base = batched_zeros(*arrays)
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        one = batched_zeros(*arrays)
    finally:
        numba.set_num_threads(threads)
    np.testing.assert_array_equal(one.values, base.values)
    np.testing.assert_array_equal(one.iterations, base.iterations)
    part = batched_zeros(*(a[101:140] for a in arrays))
    np.testing.assert_array_equal(part.values, base.values[101:140])
    np.testing.assert_array_equal(part.residuals, base.residuals[101:140])
