"""The Derivation object and the compiled generic-mode model.

The compiled Fig. 2 model is derived from ONE mode and vectorized over modes;
the check is the full n-mode derivation (symbolically, mode by mode, and
numerically through an independent lambdify of the n-mode expressions).
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from helpers import random_values

from booster_sym.numeric.compiled import fig2, full
from booster_sym.numeric.fig2 import numeric_model
from booster_sym.symbolic.derivation import ALL_ASSUMPTIONS, Derivation, fig2_source
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import mode


def test_derivation_stages_are_cached_attributes():
    d = Derivation(2)
    assert d.complete and d.assumptions == ALL_ASSUMPTIONS
    assert d.A1 is d.A1 and d.A2 is d.A2
    assert {"A2-4_1", "A2-4_2"} <= set(d.A2.labels)
    assert d.relating.n_modes == 2 and d.relating.form == "exact"
    assert d.relating_form("approx").form == "approx"
    assert len(d.summary1) == 2
    assert "Derivation(2" in repr(d)


def test_derivation_without_all_assumptions_has_no_fig2():
    d = Derivation(1, assumptions=("aero",))
    assert not d.complete
    with pytest.raises(ValueError, match="three"):
        _ = d.relating
    assert "ARGUMENTS" in d.full_source()


@pytest.mark.parametrize("bad", [{"n": -1}, {"n": 1, "form": "nope"},
                                 {"n": 1, "assumptions": ("no-such",)}])
def test_derivation_rejects_bad_arguments(bad):
    with pytest.raises(ValueError):
        Derivation(**bad)


@pytest.mark.parametrize("n", [2, 3, 10])
@pytest.mark.parametrize("form", ["exact", "approx"])
def test_generic_mode_equals_the_n_mode_derivation(n, form):
    """Mode i of the n-mode derivation is mode 1's expressions in mode i's symbols."""
    one = relating_functions(1, form)
    many = relating_functions(n, form)
    assert sp.simplify(many.S_theta - one.S_theta) == 0
    assert sp.simplify(many.omega_z0_sq - one.omega_z0_sq) == 0
    for i in (1, n // 2 + 1, n):
        sub = dict(zip(mode(1).parameters, mode(i).parameters, strict=True))
        M1, Mi = one.modes[0], many.modes[i - 1]
        for attr in ("a_bar", "l", "omega_z_sq", "S_q"):
            assert sp.cancel(getattr(M1, attr).xreplace(sub) - getattr(Mi, attr)) == 0
        assert sp.cancel(M1.RF.xreplace(sub) - Mi.RF) == 0


@pytest.mark.parametrize("n", [1, 4])
def test_compiled_parameters_match_an_independent_lambdify(n, rng):
    """The compiled model against sympy's own lambdify of the n-mode forms."""
    rf = relating_functions(n, "exact")
    params = rf.parameters()
    args = sorted(set().union(*(e.free_symbols for e in params.values())),
                  key=lambda s: s.name)
    fn = sp.lambdify(args, list(params.values()), modules="mpmath")
    for _ in range(5):
        v = random_values(rng, n)
        ours = numeric_model(n).parameters(v)
        ref = fn(*[v[a.name] for a in args])
        for (k, r) in zip(params, ref, strict=True):
            assert float(ours[k]) == pytest.approx(float(r), rel=1e-13), k


def test_compiled_model_evaluates_arrays_and_mpmath(rng):
    import mpmath

    vs = [random_values(rng, 2) for _ in range(4)]
    arrays = {k: np.array([v[k] for v in vs]) for k in vs[0]}
    batch = numeric_model(2).parameters(arrays)
    for j, v in enumerate(vs):
        single = numeric_model(2).parameters(v)
        for k in single:
            assert batch[k][j] == pytest.approx(single[k], rel=1e-15)
    hp = numeric_model(2, backend="mpmath").parameters(vs[0], dps=40)
    assert isinstance(hp["a_bar_1"], mpmath.mpf)
    assert float(hp["a_bar_1"]) == pytest.approx(float(batch["a_bar_1"][0]), rel=1e-14)


def test_generated_source_is_plain_arithmetic():
    src = fig2_source("exact")
    assert "import" not in src and "sqrt" not in src and "numpy" not in src
    c = fig2("exact")
    assert c.mode_arguments == ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg",
                                "lambda_ig")
    assert "SR_rd" not in c.booster_arguments


def test_full_model_compiled_once_per_key():
    a = full(1, "delta", (), "delta_c2")
    assert full(1, "delta", (), "delta_c2") is a
    assert a.size == len(a.rows) + 1 and "theta" in a.states


def test_the_numeric_side_knows_the_same_assumptions():
    """levels.ALL_ASSUMPTIONS: a sympy-free copy of the assumption names."""
    from booster_sym._base.levels import ALL_ASSUMPTIONS as numeric_names
    from booster_sym._base.levels import check_assumptions
    from booster_sym.symbolic.assumptions import ASSUMPTIONS

    assert numeric_names == tuple(sorted(a.name for a in ASSUMPTIONS))
    assert check_assumptions(["aero", "aero"]) == ("aero",)
    with pytest.raises(ValueError, match="unknown assumption 'x'"):
        check_assumptions(["x"])
