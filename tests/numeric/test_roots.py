"""Zeros of (RF)_b[delta; delta_c''] against an independent 60-digit reference."""

import numpy as np
import pytest
from helpers import random_values, worst_relative
from reference_zeros import reference_zeros

from booster_sym.numeric.roots import zeros, zeros_companion, zeros_mpmath

CASES = [(n, damped, equal) for n in (1, 2, 3, 5, 10, 20)
         for damped, equal in ((True, False), (False, False), (True, True))]


@pytest.mark.parametrize("n,damped,equal", CASES)
def test_zeros_match_high_precision(n, damped, equal):
    rng = np.random.default_rng(1000 * n + 10 * damped + equal)
    values = random_values(rng, n)
    for i in range(1, n + 1):
        if not damped:
            values[f"zeta_{i}"] = 0.0
        if equal:
            values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    z = zeros(values)
    assert worst_relative(z.values, ref) <= 1e-9
    assert z.residuals.max() <= 1e-12
    assert len(z.values) == 2 * n + 3 and z.infinite == 0
    if n <= 10:  # the second, coefficient-based route
        assert worst_relative(zeros_companion(values).values, ref) <= 1e-9


def test_mpmath_path_matches(rng):
    values = random_values(rng, 4)
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative(zeros_mpmath(values, 40).values, ref) <= 1e-13


def test_rigid_booster_zeros_are_exact(rng):
    values = random_values(rng, 0)
    z = zeros(values).values
    from booster_sym.numeric.fig2 import numeric_model

    wz0 = float(np.sqrt(numeric_model(0).parameters(values)["omega_z0_sq"]))
    expected = [-1 / values["SR_rd"], 1j * wz0, -1j * wz0]
    assert worst_relative(z, expected) <= 1e-12


def test_equal_slopes_give_the_rate_gyro_zero(rng):
    values = random_values(rng, 3)
    for i in (1, 2, 3):
        values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
    z = zeros(values).values
    assert np.min(np.abs(z + 1 / values["SR_rd"])) <= 1e-12 / values["SR_rd"]


def test_degenerate_modes_do_not_lose_zeros(rng):
    values = random_values(rng, 2)
    values["lambda_g_1"] = values["l_n"] * values["phi_g_1"] * values["m_n"] / values[
        "I_n"]                    # l_1 = 0: no tail-wags-dog zero for mode 1
    values["lambda_ig_2"] = 0.0  # mode 2 not seen by the integrating gyro
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative(zeros(values).values, ref) <= 1e-9
