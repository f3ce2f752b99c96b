"""Lambdified numeric models against mpmath and direct eigenvalues."""

import math

import mpmath
import numpy as np
import pytest
from helpers import random_values, vehicle_values
from hypothesis import HealthCheck, given, settings

from booster_sym.numeric.fig2 import numeric_model, quadratic_roots
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import symbol


def _mp_exact(expr, values, dps=60):
    """Evaluate a symbolic expression with mpmath at ``dps`` digits (evalf)."""
    subs = {symbol(k): mpmath.mpf(v) for k, v in values.items()}
    return expr.evalf(dps, subs=subs)


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(vehicle_values())
def test_numpy_model_matches_high_precision(values):
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())
    model = numeric_model(n, "exact")
    par = model.parameters(values)
    exprs = relating_functions(n).parameters()
    for name, expr in exprs.items():
        ref = float(_mp_exact(expr, values))
        assert par[name] == pytest.approx(ref, rel=1e-12, abs=1e-300), name


def test_mpmath_backend_agrees_at_high_precision(rng):
    values = random_values(rng, 3)
    mp_model = numeric_model(3, "exact", backend="mpmath")
    par = mp_model.parameters(values, dps=40)
    for name, expr in relating_functions(3).parameters().items():
        ref = _mp_exact(expr, values, 50)
        assert abs(par[name] - ref) <= mpmath.mpf(10) ** -35 * abs(ref), name


@pytest.mark.parametrize("b,c", [(0.2, 400.0), (0.0, 9.0), (0.0, -9.0), (3.0, -4.0),
                                 (1e4, 1.0), (-2.0, 1.0)])
def test_quadratic_roots_against_eigenvalues(b, c):
    ours = sorted(quadratic_roots(b, c), key=lambda z: (z.real, z.imag))
    eig = sorted(np.linalg.eigvals(np.array([[-b, -c], [1.0, 0.0]])),
                 key=lambda z: (z.real, z.imag))
    for z, e in zip(ours, eig, strict=True):
        assert abs(z - e) <= 1e-9 * max(1.0, abs(e))
        assert abs(z * z + b * z + c) <= 1e-9 * max(1.0, abs(c), abs(z) ** 2)


def test_mode_poles_solve_the_A2_denominator(rng):
    values = random_values(rng, 2)
    f = numeric_model(2).evaluate(values)
    m = values["m"]
    for M in f.modes:
        om, ze = values[f"omega_{M.i}"], values[f"zeta_{M.i}"]
        T, phi, lam = values["T"], values[f"phi_g_{M.i}"], values[f"lambda_g_{M.i}"]
        # A2-4 left side: m(p^2 + 2 zeta omega p + omega^2) - T phi lambda
        for z in M.poles:
            res = m * (z * z + 2 * ze * om * z + om * om) - T * phi * lam
            assert abs(res) <= 1e-10 * m * om * om


def test_degenerate_mode_gives_none_and_warning(rng):
    values = random_values(rng, 1)
    values["lambda_g_1"] = values["l_n"] * values["phi_g_1"] * values["m_n"] / values[
        "I_n"]  # l_1 = 0
    with pytest.warns(UserWarning, match="no tail-wags-dog zero"):
        f = numeric_model(1).evaluate(values)
    assert f.modes[0].omega_z_sq is None
    values = random_values(rng, 1)
    values["lambda_g_1"] = 2 * values["m"] * values["omega_1"] ** 2 / (
        values["T"] * values["phi_g_1"])  # a_bar = -1
    with pytest.warns(UserWarning, match="divergent"):
        f = numeric_model(1).evaluate(values)
    assert f.modes[0].resonance is None
    assert f.modes[0].a_bar == pytest.approx(-1.0)
    assert all(math.isfinite(z.real) for z in f.modes[0].poles)
