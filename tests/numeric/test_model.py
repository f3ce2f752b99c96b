"""BoosterModel: the system object, one vehicle or a batch.

Second routes: the per-vehicle functions it wraps (roots, locus, cases,
fullmodel), the independent hand-written A-1 solve of ``tests/reference_a1.py``
and row-by-row evaluation of a batch.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from helpers import random_values, reference_params
from reference_a1 import a1_response

from booster_sym.inputs.vehicle import builtin_vehicle, vehicle_from_dict
from booster_sym.numeric.fig2 import numeric_model, quadratic_roots
from booster_sym.numeric.model import BoosterModel, quadratic_roots_array
from booster_sym.numeric.roots import transfer, zeros


def _vehicle(values: dict):
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())
    doc = {k: x for k, x in values.items() if not k[-1].isdigit()}
    doc["name"] = "random"
    doc["modes"] = [{k: values[f"{k}_{i}"] for k in
                     ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")}
                    for i in range(1, n + 1)]
    return vehicle_from_dict(doc, "<test>")


def test_single_vehicle_model_matches_the_functions_it_wraps():
    v = builtin_vehicle()
    m = BoosterModel(v)
    assert m.n_modes == v.n_modes and not m.batch and len(m) == 1
    z = zeros(v.values())
    np.testing.assert_array_equal(m.zeros(), z.values)
    np.testing.assert_array_equal(m.residuals(), z.residuals)
    f = numeric_model(v.n_modes).evaluate(v.values())
    np.testing.assert_allclose(m.poles(), f.poles, rtol=1e-15)
    assert m.fig2().S_theta == f.S_theta
    assert [s.mode for s in m.locus()] == [1, 2, 3]
    assert [c.i for c in m.cases()] == [1, 2, 3]


def test_transfer_against_the_independent_a1_solve(rng):
    for _ in range(5):
        values = random_values(rng, 2, aero=True)  # A1-2 needs V and a_x
        m = BoosterModel(_vehicle(values))
        for pv in (0.7 + 3j, -2 + 40j):
            ref = a1_response(reference_params(values), pv, aero=False,
                              thrust_coupling=False, nozzle_coupling=False)
            assert m(pv) == pytest.approx(complex(ref["delta_c2"]), rel=1e-9)
        full = BoosterModel(_vehicle(values), "full")
        ref = a1_response(reference_params(values), 3j)
        assert full(3j) == pytest.approx(complex(ref["delta_c2"]), rel=1e-9)
        h = m.frequency_response(np.array([1.0, 10.0]))
        assert h[1] == pytest.approx(transfer(values, 10j), rel=1e-12)


def test_full_level_matches_fullmodel():
    from booster_sym.numeric.fullmodel import full_zeros_poles

    v = builtin_vehicle()
    m = BoosterModel(v, "full")
    z, P = full_zeros_poles(v.values())
    np.testing.assert_array_equal(m.zeros(), z.values)
    np.testing.assert_array_equal(m.poles(), P.values)
    with pytest.raises(ValueError, match="simplified"):
        m.locus()
    ma = BoosterModel(v, "full", input="delta_a")
    assert len(ma.poles()) == len(m.poles()) + 2  # the nozzle pair


@pytest.mark.parametrize("bad, match", [({"level": "exact"}, "level"),
                                        ({"input": "u"}, "input"),
                                        ({"input": "delta_a"}, "full")])
def test_bad_levels_and_inputs(bad, match):
    with pytest.raises(ValueError, match=match):
        BoosterModel(builtin_vehicle(), **bad)


def test_poles_are_the_mode_quadratics_at_every_level():
    v = builtin_vehicle()
    for level in ("simplified", "approximate"):
        m = BoosterModel(v, level)
        p = m.poles()
        assert p[0] == 0 and p[1] == 0 and len(p) == 2 * v.n_modes + 2
        for i, M in enumerate(m.fig2().modes):
            np.testing.assert_allclose(p[2 + 2 * i: 4 + 2 * i], M.poles, rtol=1e-15)


def test_quadratic_roots_array_matches_the_scalar_formula(rng):
    b = np.concatenate([rng.normal(size=200) * 10, [0.0, 0.0, 2.0, -3.0]])
    c = np.concatenate([rng.normal(size=200) * 100, [4.0, -4.0, 1.0, 0.0]])
    out = quadratic_roots_array(b, c)
    for k in range(len(b)):
        ref = quadratic_roots(float(b[k]), float(c[k]))
        np.testing.assert_allclose(out[k], ref, rtol=1e-15, atol=1e-300)


def test_batch_fig2_and_poles_equal_the_rows(rng):
    vs = [random_values(rng, 3) for _ in range(50)]
    arrays = {k: np.array([v[k] for v in vs]) for k in vs[0]}
    b = BoosterModel.from_arrays(arrays, 3)
    assert b.batch and len(b) == 50 and "50 vehicles" in repr(b)
    f = b.fig2()
    P = b.poles()
    assert P.shape == (50, 8)
    for k in (0, 17, 49):
        single = BoosterModel.from_arrays(vs[k], 3).row(0)
        ref = numeric_model(3).evaluate(vs[k])
        assert f.S_theta[k] == pytest.approx(ref.S_theta, rel=1e-15)
        np.testing.assert_allclose(f.a_bar[k], [M.a_bar for M in ref.modes], rtol=1e-15)
        np.testing.assert_allclose(P[k], ref.poles, rtol=1e-15)
        assert single.values() == pytest.approx(vs[k])


def test_batch_scalars_broadcast_and_aero_is_optional(rng):
    v = random_values(rng, 1)
    arrays = {k: x for k, x in v.items() if k not in
              ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta")}
    arrays["T"] = np.array([1e6, 2e6, 3e6])
    b = BoosterModel.from_arrays(arrays, 1)
    assert len(b) == 3
    S = b.fig2().S_theta
    assert S[2] == pytest.approx(3 * S[0], rel=1e-14)


@pytest.mark.parametrize("change, match", [
    ({"omega_9": 1.0}, "unknown key 'omega_9'"),
    ({"T": None}, "missing key 'T'"),
    ({"m": np.nan}, "'m' has a non-finite"),
    ({"I": np.ones((2, 2))}, "1-D"),
    ({"T": np.ones(3), "m": np.ones(4)}, "unequal"),
])
def test_batch_validation_names_the_key(rng, change, match):
    v = random_values(rng, 1)
    for k, x in change.items():
        if x is None:
            v.pop(k)
        else:
            v[k] = x
    with pytest.raises(ValueError, match=match):
        BoosterModel.from_arrays(v, 1)


def _equilibrated_svd_ratio(R):
    for _ in range(3):
        R = R / np.abs(R).max(axis=1, keepdims=True)
        R = R / np.abs(R).max(axis=0, keepdims=True)
    sv = np.linalg.svd(R, compute_uv=False)
    return sv[-1] / sv[0]


@pytest.mark.parametrize("level", ["simplified", "full"])
def test_rosenbrock_matrix_is_singular_at_a_zero(level):
    m = BoosterModel(builtin_vehicle(), level)
    for z in m.zeros()[:3]:
        assert _equilibrated_svd_ratio(m.rosenbrock(z)) < 1e-12
        assert _equilibrated_svd_ratio(m.rosenbrock(z * 1.01 + 0.1)) > 1e-6
        assert abs(m(z)) < 1e-9 * abs(m(z * 1.01 + 0.1))


def test_exports_from_the_model():
    m = BoosterModel(builtin_vehicle())
    tf = m.to_control()
    assert complex(tf(10j)) == pytest.approx(m(10j), rel=1e-9)
    zpk = m.to_scipy("RF_theta_bar")
    assert len(zpk.poles) == 2
    assert m.to_sympy("PF_n") is not None
    with pytest.raises(ValueError, match="unknown relating function"):
        m.to_control("RF_nope")


@pytest.mark.parametrize("level, form", [("simplified", "exact"),
                                         ("approximate", "approx")])
def test_relating_functions_equal_the_symbolic_ones(level, form, rng):
    """The compiled paths against sympy's own evaluation of the n-mode forms."""
    import sympy as sp

    from booster_sym.symbolic.relating import relating_functions
    from booster_sym.symbolic.symbols import p as p_symbol

    values = random_values(rng, 2)
    m = BoosterModel.from_values(values, level)
    funcs = relating_functions(2, form).functions()
    funcs["RF_delta_c2"] = relating_functions(2, form).RF_delta_c2()
    for name, expr in funcs.items():
        subs = {s: values[s.name] for s in expr.free_symbols if s != p_symbol}
        for pv in (0.3 + 2j, -1.5 + 35j):
            ref = complex(sp.N(expr.subs(subs).subs(p_symbol, pv), 30))
            assert complex(m.relating_function(name)(pv)) == pytest.approx(
                ref, rel=1e-11), name
    with pytest.raises(ValueError, match="unknown relating function"):
        m.relating_function("RF_q_3")


def test_exports_import_no_sympy(tmp_path):
    import os
    import subprocess
    import sys

    env = dict(os.environ, BOOSTER_SYM_CACHE=str(tmp_path))
    code = ("import sys; from booster_sym.export import relating_models; "
            "from booster_sym.numeric.model import BoosterModel; "
            "from booster_sym.inputs.vehicle import builtin_vehicle; "
            "relating_models(BoosterModel(builtin_vehicle())); "
            "print('sympy' in sys.modules)")
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True,
                           text=True, check=True, env=env) for _ in range(2)]
    assert runs[0].stdout.strip() == "True"   # cold cache: derived once
    assert runs[1].stdout.strip() == "False"  # warm: numbers only


# ----------------------------------------------------------------------
# as_model: the one coercer


def test_as_model_returns_a_model_itself_and_builds_the_others() -> None:
    from booster_sym.numeric.model import as_model

    v = builtin_vehicle()
    m = BoosterModel(v, "approximate")
    assert as_model(m) is m
    assert as_model(m, form="approx") is m
    assert as_model(v).level == "simplified"
    assert as_model(v, "full").level == "full"
    assert as_model(v, form="approx").level == "approximate"
    from_dict = as_model(v.values(), form="approx")
    assert from_dict.level == "approximate" and from_dict.values() == m.values()


def test_as_model_refusals_name_the_caller() -> None:
    from booster_sym.numeric.model import as_model

    v = builtin_vehicle()
    with pytest.raises(ValueError, match="f: form 'exact' conflicts"):
        as_model(BoosterModel(v, "approximate"), form="exact", what="f")
    with pytest.raises(ValueError, match="f: form must be one of"):
        as_model(v, form="nope", what="f")
    batch = BoosterModel.from_arrays(v.values(), v.n_modes)
    assert as_model(batch) is batch
    with pytest.raises(ValueError, match=r"f is per vehicle: take model.row\(k\)"):
        as_model(batch, what="f", single=True)
    with pytest.raises(ValueError, match="works at the simplified or approximate"):
        as_model(v, "full", what="f", levels=("simplified", "approximate"))
    with pytest.raises(TypeError, match="f needs a BoosterModel, got Vehicle"):
        as_model(v, what="f", accept=("model",))
    with pytest.raises(TypeError, match="got int"):
        as_model(3)
    full_other = BoosterModel(v, "full", "delta_a")
    with pytest.raises(ValueError, match="delta -> delta_c2"):
        as_model(full_other, what="f", full_io=("delta", "delta_c2"))
    assert as_model(BoosterModel(v, "full"), full_io=("delta", "delta_c2")).level \
        == "full"


def test_as_model_deprecations_point_at_the_caller() -> None:
    from booster_sym.numeric.model import as_model

    v = builtin_vehicle()

    def api(source):
        return as_model(source, what="api", deprecated=("mapping",))

    with pytest.warns(DeprecationWarning, match="api: passing a values dict") as rec:
        api(v.values())
    assert rec[0].filename == __file__
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        api(v)  # a Vehicle is not deprecated here


def test_model_values_of_every_kind() -> None:
    from booster_sym.numeric.model import model_values

    v = builtin_vehicle()
    want = {k: float(x) for k, x in v.values().items()}
    assert model_values(v) == want
    assert model_values(BoosterModel(v)) == want
    assert model_values(dict(v.values())) == want


def test_with_values_changes_only_what_it_is_given() -> None:
    v = builtin_vehicle()
    m = BoosterModel(v, "full", "delta_a", assumptions=("aero",))
    w = m.with_values({"SR_rd": 0.5})
    assert (w.level, w.input, w.assumptions, w.output) == \
        (m.level, m.input, m.assumptions, m.output)
    assert w.vehicle is None and w.name == m.name
    want = dict(m.values(), SR_rd=0.5)
    assert w.values() == want and m.values()["SR_rd"] == v.SR_rd
    # the same model as built from the changed values
    ref = BoosterModel.from_values(want, "full", "delta_a", ("aero",))
    p = np.array([0.3 + 2j, 11j])
    assert np.array_equal(w(p), ref(p))
    batch = BoosterModel.from_arrays(v.values(), v.n_modes)
    wb = batch.with_values({"SR_rd": [0.1]}, name="b")
    assert wb.batch and wb.name == "b" and wb.values()["SR_rd"].tolist() == [0.1]
    with pytest.raises(KeyError, match="SR_RD"):
        m.with_values({"SR_RD": 1.0})
