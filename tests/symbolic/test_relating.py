"""Fig. 2 relating functions against an independent numeric solve of A-1.

The reference (tests/reference_a1.py) writes A-1 out by hand as a numeric
linear system and solves it at complex p with the assumptions' terms zeroed;
it shares no code with the symbolic engine.
"""

import pytest
import sympy as sp
from helpers import random_values, reference_params
from reference_a1 import a1_response

from booster_sym.symbolic.relating import approximate, relating_functions
from booster_sym.symbolic.symbols import epsilon, p, symbol

SIMPLIFIED = dict(aero=False, thrust_coupling=False, nozzle_coupling=False)


def _subs(values):
    return {symbol(k): v for k, v in values.items()}


def _num(expr, values, pv):
    return complex(expr.subs(_subs(values)).subs(p, pv).evalf(30))


@pytest.mark.parametrize("n", [1, 2, 3])
def test_relating_functions_match_numeric_A1(n, rng):
    rf = relating_functions(n)
    fn = {k: sp.lambdify([p] + [symbol(s) for s in sorted(
        random_values(rng, n))], e) for k, e in rf.functions().items()}
    fn["dc2"] = sp.lambdify([p] + [symbol(s) for s in sorted(random_values(rng, n))],
                            rf.RF_delta_c2())
    for _ in range(4):
        values = random_values(rng, n, aero=True)  # aero values must not matter
        args = [values[s] for s in sorted(values)]
        for _ in range(3):
            pv = complex(rng.normal(0, 30), rng.normal(0, 60))
            ref = a1_response(reference_params(values), pv, **SIMPLIFIED)
            assert fn["RF_theta_bar"](pv, *args) == pytest.approx(ref["theta_bar"],
                                                                  rel=1e-9)
            for i in range(1, n + 1):
                assert fn[f"RF_q_{i}"](pv, *args) == pytest.approx(ref["q"][i - 1],
                                                                   rel=1e-9)
            assert fn["dc2"](pv, *args) == pytest.approx(ref["delta_c2"], rel=1e-9)
            ref_a = a1_response(reference_params(values), pv, input="delta_a",
                                **SIMPLIFIED)
            assert fn["PF_n"](pv, *args) == pytest.approx(ref_a["delta"], rel=1e-9)


def test_n10_relating_functions_at_one_point(rng):
    n = 10
    rf = relating_functions(n)
    values = random_values(rng, n, aero=True)  # V > 0 keeps alpha determined
    pv = 3.0 + 41.0j
    ref = a1_response(reference_params(values), pv, **SIMPLIFIED)
    assert _num(rf.RF_delta_c2(), values, pv) == pytest.approx(ref["delta_c2"],
                                                               rel=1e-9)
    assert _num(rf.modes[9].RF, values, pv) == pytest.approx(ref["q"][9], rel=1e-9)


def test_approximate_forms_are_the_nozzle_small_limit(rng):
    """approx/exact -> 1 linearly as the booster outweighs the nozzle."""
    ex, ap = relating_functions(2, "exact"), relating_functions(2, "approx")
    values = random_values(rng, 2)
    m, I = symbol("m"), symbol("I")
    for name, e in ex.parameters().items():
        a = ap.parameters()[name]
        errs = []
        for scale in (1e2, 1e4):
            v = dict(values, m=values["m"] * scale, I=values["I"] * scale)
            ev, av = (float(x.subs(_subs(v))) for x in (e, a))
            errs.append(abs(av / ev - 1))
        # order-epsilon error: shrinks ~100x when the ratio shrinks 100x
        assert errs[1] <= max(errs[0] / 50, 1e-13), name
    assert ap.parameters()["a_bar_1"] == 1
    assert sp.simplify(ap.S_theta + symbol("T") * symbol("l_g") / I) == 0
    assert epsilon not in ap.S_theta.free_symbols
    assert m not in ap.omega_z0_sq.free_symbols


def test_approx_of_whole_function_equals_assembled_form():
    """Leading order of the whole RF_q equals the form built from ≈ parameters."""
    ex, ap = relating_functions(1, "exact"), relating_functions(1, "approx")
    lead = approximate(sp.cancel(ex.modes[0].RF))
    assert sp.cancel(lead - ap.modes[0].RF) == 0


def test_rigid_booster_has_no_modes():
    rf = relating_functions(0)
    assert rf.modes == () and rf.parameters().keys() == {"S_theta", "omega_z0_sq",
                                                         "I_E"}
