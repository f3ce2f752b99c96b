"""Equation Summary 1: A_j + K_j B_j is the numerator after mode j is added."""

import random

import numpy as np
import pytest
import sympy as sp
from helpers import random_values, reference_params
from reference_a1 import a1_response

from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.successive import (
    Compensation,
    fig2_symbols,
    in_primary_symbols,
    mode_denominator,
    numerator,
    rf_delta_c2,
    successive,
)
from booster_sym.symbolic.symbols import mode, p, symbol


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_successive_equals_sum_form_exactly(n):
    steps = successive(n)
    assert sp.expand(steps[-1].N - numerator(n)) == 0
    for k, st in enumerate(steps, start=1):  # every intermediate step too
        assert sp.expand(st.N - numerator(k)) == 0
    assert sp.degree(numerator(n), p) == 2 * n + 3
    assert numerator(n).subs(p, 0) == 1


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_prefactor_times_numerator_is_the_sum_of_paths(n):
    """(RF)_b = S_theta N/(p^2 prod D_i), exactly, at random rational points."""
    rng = random.Random(n)
    rf, st = rf_delta_c2(n), successive(n)[-1]
    free = sorted((rf.free_symbols | st.RF.free_symbols), key=lambda s: s.name)
    for _ in range(3):
        point = {s: sp.Rational(rng.randint(1, 400), rng.randint(1, 40)) *
                 rng.choice([1, -1] if not s.is_positive else [1]) for s in free}
        assert sp.nsimplify(rf.xreplace(point) - st.RF.xreplace(point)) == 0


def test_summary1_matches_fig2_and_the_numeric_A1_solve(rng):
    """In the vehicle constants, Eq. 1-1 equals the A-2 relating function and
    the independent numeric A-1 solve."""
    n = 2
    ours = in_primary_symbols(rf_delta_c2(n), n)
    from_a2 = relating_functions(n).RF_delta_c2()
    values = random_values(rng, n, aero=True)
    subs = {symbol(k): v for k, v in values.items()}
    for pv in (2.0 + 30j, -1.0 + 7j):
        a = complex(ours.subs(subs).subs(p, pv).evalf())
        b = complex(from_a2.subs(subs).subs(p, pv).evalf())
        ref = a1_response(reference_params(values), pv, aero=False,
                          thrust_coupling=False, nozzle_coupling=False)["delta_c2"]
        assert a == pytest.approx(b, rel=1e-12)
        assert a == pytest.approx(ref, rel=1e-9)


@pytest.mark.parametrize("n", [6, 12])
def test_larger_order_numerically(n, rng):
    """For larger j: the successive N_j, evaluated numerically, equals the
    numeric A-1 solve times p^2 prod D_i / S_theta."""
    steps = successive(n)
    values = random_values(rng, n, aero=True)
    subs = {symbol(k): v for k, v in values.items()}
    rf = relating_functions(n)
    S = float(rf.S_theta.subs(subs))
    for pv in (3.0 + 25j, 0.5 + 80j):
        N = complex(in_primary_symbols(steps[-1].N, n).subs(subs).subs(p, pv).evalf())
        den = pv**2
        for i in range(1, n + 1):
            den *= complex(in_primary_symbols(mode_denominator(i, n), n)
                           .subs(subs).subs(p, pv).evalf())
        ref = a1_response(reference_params(values), pv, aero=False,
                          thrust_coupling=False, nozzle_coupling=False)["delta_c2"]
        assert S * N / den == pytest.approx(ref, rel=1e-8)


def test_common_factor_when_gyro_slopes_are_equal():
    """Observation 4 / Example step 1: (1 + SR p) divides A_1 and B_1."""
    M = mode(1)
    st = successive(1)[0]
    SR = symbol("SR_rd")
    B = st.B.subs(M.lambda_rg, M.lambda_ig)
    assert sp.rem(sp.expand(st.A), 1 + SR * p, p) == 0
    assert sp.rem(sp.expand(B), 1 + SR * p, p) == 0
    assert sp.rem(sp.expand(st.B), 1 + SR * p, p) != 0


def test_modes_may_be_added_in_any_order():
    a = successive(3, order=[1, 2, 3])[-1].N
    b = successive(3, order=[3, 1, 2])[-1].N
    assert sp.expand(a - b) == 0
    with pytest.raises(ValueError, match="permutation"):
        successive(2, order=[1, 1])


def test_compensation_of_appendix_B():
    """B-1: with (PF)_c1 = N1/D1 and (PF)_c3 = N3/D3 the same identity holds."""
    N1, D1, N3, D3 = (sp.Function(k)(p) for k in ("N1", "D1", "N3", "D3"))
    comp = Compensation(N1, D1, N3, D3)
    st = successive(2, comp=comp)[-1]
    assert sp.expand(st.N - numerator(2, comp)) == 0
    # with unit compensation it is Summary 1
    assert sp.expand(successive(2, comp=Compensation())[-1].N - numerator(2)) == 0
    f = fig2_symbols(1)
    one = successive(1, comp=comp)[0]
    assert sp.simplify(one.K + mode(1).lambda_ig * f.S_q[0] / f.S_theta) == 0


def test_sign_of_K_follows_the_slope_ratio(rng):
    """K_1 = -lambda_ig1 S_q1/S_theta; with the approximate forms its sign is
    that of -lambda_ig1/phi_g1 (the paper's case split)."""
    K = in_primary_symbols(successive(1)[0].K, 1, "approx")
    M = mode(1)
    for _ in range(5):
        v = random_values(rng, 1)
        val = float(K.subs({symbol(k): x for k, x in v.items()}))
        assert np.sign(val) == -np.sign(v["lambda_ig_1"] / v["phi_g_1"])
    assert M.lambda_ig in K.free_symbols
