"""Exports of the relating functions against the engine (booster_sym.export).

The models are built from a :class:`~booster_sym.numeric.model.BoosterModel`.
References are the engine's own routes, called on the value dicts: the
structured zeros (:func:`booster_sym.numeric.roots.zeros`) and the independent
companion route, the Fig. 2 poles of :meth:`NumericModel.evaluate`, the
Rosenbrock linear solve :func:`booster_sym.numeric.roots.transfer` and the lambdified
symbolic relating functions (sum form of ``RF_delta_c2``), evaluated on the
imaginary axis near each mode.

python-control's polynomial ``poles()``/``zeros()`` are compared with the
engine's only for one and two modes: with more modes the expanded
coefficients of ``RF_delta_c2`` span too many decades (about ``1e-6`` at
twelve modes, see the module docstring), so there the frequency responses, and
the state-space realization, are compared instead.
"""

from __future__ import annotations

import json
import os
import runpy
import subprocess
import sys
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from helpers import random_values, vehicle_values, worst_relative
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_symbolic import symbolic_function
from scipy import signal

from booster_sym.export import (
    FORMATS,
    ZPK,
    load_export,
    relating_models,
    symbolic_transfer_function,
    to_control,
    to_scipy,
    to_statespace,
    to_sympy,
    write_export,
)
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.fig2 import ModelWarning, numeric_model
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.roots import transfer, zeros, zeros_companion
from booster_sym.symbolic.symbols import p

RTOL = 1e-9
RTOL_SS = 1e-8
LEVELS = {"exact": "simplified", "approx": "approximate"}
"""The model level whose Fig. 2 form is the key."""


def model_of(values: Mapping[str, float], form: str = "exact") -> BoosterModel:
    """The BoosterModel of a value dict at the level of ``form``."""
    return BoosterModel.from_values(values, LEVELS[form], name="<values>")


def models_of(values: Mapping[str, float], form: str = "exact") -> dict[str, ZPK]:
    """``relating_models`` of the BoosterModel of a value dict."""
    return relating_models(model_of(values, form))


def n_modes(values: Mapping[str, float]) -> int:
    return sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())


def probe_points(values: Mapping[str, float]) -> list[complex]:
    """Points j w near each mode (below, at the damped frequency, above) and
    at a low and a high frequency."""
    fig2 = numeric_model(n_modes(values)).evaluate(values)
    ws = [0.7, 250.0]
    for M in fig2.modes:
        w = float(values[f"omega_{M.i}"])
        ws += [0.97 * w, 1.03 * w]
        if M.poles[0].imag > 0 and M.poles[0].real != 0:  # not on a pole
            ws.append(M.poles[0].imag)
    return [1j * w for w in ws]


def relerr(a: complex, b: complex) -> float:
    return abs(complex(a) - complex(b)) / abs(complex(b))


def random_vehicle(seed: int, n: int, aero: bool = False) -> dict[str, float]:
    return random_values(np.random.default_rng(seed), n, aero)


EXAMPLE = builtin_vehicle("example")
VEHICLES = [
    pytest.param(EXAMPLE.values(), id="example"),
    pytest.param(builtin_vehicle("tail_wags_dog").values(), id="tail_wags_dog"),
    pytest.param(builtin_vehicle("paper_example").values(), id="paper_example"),
    pytest.param(builtin_vehicle("rigid").values(), id="rigid"),
    pytest.param(random_vehicle(11, 1), id="random-n1"),
    pytest.param(random_vehicle(12, 2, aero=True), id="random-n2-aero"),
    pytest.param(random_vehicle(13, 3), id="random-n3"),
    pytest.param(random_vehicle(15, 5, aero=True), id="random-n5-aero"),
]
FORMS = ("exact", "approx")


@pytest.fixture(scope="module")
def example_models() -> dict[str, ZPK]:
    return relating_models(BoosterModel(EXAMPLE))


# --------------------------------------------------------------------------
# the models


@pytest.mark.parametrize("values", VEHICLES)
@pytest.mark.parametrize("form", FORMS)
def test_structure(values, form):
    n = n_modes(values)
    models = models_of(values, form)
    assert list(models) == (["RF_theta_bar"] + [f"RF_q_{i}" for i in range(1, n + 1)]
                            + ["PF_n", "RF_delta_c2"])
    assert all(z.name == key for key, z in models.items())
    assert (len(models["RF_theta_bar"].zeros), len(models["RF_theta_bar"].poles)) \
        == (2, 2)
    assert len(models["PF_n"].zeros) == 0 and len(models["PF_n"].poles) == 2
    c2 = models["RF_delta_c2"]
    assert (len(c2.zeros), len(c2.poles)) == (2 * n + 3, 2 * n + 2)
    assert c2.relative_degree == -1 and not c2.is_proper
    for z in models.values():  # conjugate-closed: real coefficients
        for roots in (z.zeros, z.poles):
            assert worst_relative(roots, np.conj(roots)) == 0.0


@pytest.mark.parametrize("values", VEHICLES)
@pytest.mark.parametrize("form", FORMS)
def test_roots_match_engine(values, form):
    n = n_modes(values)
    models = models_of(values, form)
    fig2 = numeric_model(n, form).evaluate(values)
    c2 = models["RF_delta_c2"]
    assert worst_relative(c2.zeros, zeros(values, form=form).values) <= 1e-12
    assert worst_relative(c2.poles, fig2.poles) <= 1e-14
    assert worst_relative(models["PF_n"].poles, fig2.nozzle_poles) <= 1e-14
    assert worst_relative(models["RF_theta_bar"].poles, [0, 0]) == 0.0
    wz0 = np.sqrt(complex(-fig2.omega_z0_sq))
    assert worst_relative(models["RF_theta_bar"].zeros, [wz0, -wz0]) <= 1e-14
    for M in fig2.modes:
        q = models[f"RF_q_{M.i}"]
        assert worst_relative(q.poles, M.poles) <= 1e-14
        wz = np.sqrt(complex(-M.omega_z_sq))
        assert worst_relative(q.zeros, [wz, -wz]) <= 1e-14


@pytest.mark.parametrize("values", VEHICLES[:6])
def test_zeros_match_independent_route(values):
    """RF_delta_c2 zeros against the companion + Newton route."""
    got = models_of(values)["RF_delta_c2"].zeros
    assert worst_relative(got, zeros_companion(values).values) <= RTOL


@pytest.mark.parametrize("values", VEHICLES)
@pytest.mark.parametrize("form", FORMS)
def test_frequency_response_matches_engine(values, form):
    n = n_modes(values)
    models = models_of(values, form)
    for pv in probe_points(values):
        for key, z in models.items():
            ref = complex(symbolic_function(key, n, form)(pv, values))
            assert relerr(z(pv), ref) <= RTOL, (key, pv)
        assert relerr(models["RF_delta_c2"](pv), transfer(values, pv, form)) \
            <= RTOL, pv


@settings(max_examples=25, deadline=None)
@given(values=vehicle_values(aero=True), form=st.sampled_from(FORMS))
def test_random_vehicles_match_engine(values, form):
    """Hypothesis: zeros, poles and response against the engine, n = 0 .. 4."""
    n = n_modes(values)
    models = models_of(values, form)
    c2 = models["RF_delta_c2"]
    assert worst_relative(c2.zeros, zeros(values, form=form).values) <= 1e-12
    fig2 = numeric_model(n, form).evaluate(values)
    assert worst_relative(c2.poles, fig2.poles) <= 1e-14
    for pv in probe_points(values):
        assert relerr(c2(pv), transfer(values, pv, form)) <= RTOL, pv
        ss = to_statespace(c2, rolloff=1e-3)
        assert relerr(ss(pv), c2(pv) / (1 + 1e-3 * pv)) <= RTOL_SS, pv


def test_zpk_evaluates_arrays(example_models):
    z = example_models["RF_q_1"]
    pts = np.array([1j, 10j, 100j])
    assert np.allclose(z(pts), [z(x) for x in pts], rtol=1e-15)


def test_rolloff():
    z = ZPK([1j, -1j, -2], [-1, 0], 3.0, "h")
    r = z.with_rolloff(0.01)
    assert r.is_proper and r.relative_degree == 0
    for pv in (0.5j, 3 + 4j):
        assert relerr(r(pv), z(pv) / (1 + 0.01 * pv)) <= 1e-15
    with pytest.raises(ValueError, match="> 0"):
        z.with_rolloff(0.0)


def test_degenerate_modes():
    values = random_vehicle(21, 2)
    values["lambda_g_1"] = (values["l_n"] * values["phi_g_1"] * values["m_n"]
                            / values["I_n"])  # l_1 = 0: no tail-wags-dog zero
    values["lambda_g_2"] = 1.5 * values["m"] * values["omega_2"] ** 2 / (
        values["T"] * values["phi_g_2"])  # a_bar_2 < 0: divergent mode
    with pytest.warns(ModelWarning):
        models = models_of(values)
    assert models["RF_q_1"].zeros == ()
    assert all(q.imag == 0 for q in models["RF_q_2"].poles)
    assert max(q.real for q in models["RF_q_2"].poles) > 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelWarning)
        for pv in probe_points(values):
            for key, z in models.items():
                ref = complex(symbolic_function(key, 2)(pv, values))
                assert relerr(z(pv), ref) <= RTOL, (key, pv)


def test_bad_form():
    with pytest.raises(ValueError, match="exact, approx"):
        relating_models(EXAMPLE, "rough")
    with pytest.raises(ValueError, match="conflicts"):
        relating_models(BoosterModel(EXAMPLE, "approximate"), "exact")
    with pytest.raises(ValueError, match="'full'"):
        relating_models(BoosterModel(EXAMPLE, "full"))
    with pytest.raises(TypeError, match="BoosterModel"):
        relating_models(3.0)


@pytest.mark.parametrize("name", ["example", "tail_wags_dog", "paper_example",
                                  "rigid"])
@pytest.mark.parametrize("form", FORMS)
def test_model_equals_vehicle(name, form):
    """relating_models(BoosterModel) equals the deprecated Vehicle and mapping
    calls, exactly, and the form of the model's level is used."""
    vehicle = builtin_vehicle(name)
    model = BoosterModel(vehicle, LEVELS[form])
    assert model.form == form
    ours = relating_models(model)
    with pytest.warns(DeprecationWarning, match="BoosterModel"):
        old = relating_models(vehicle, form)
    with pytest.warns(DeprecationWarning, match="BoosterModel"):
        from_dict = relating_models(vehicle.values(), form)
    assert ours == old == from_dict  # ZPK values: zeros, poles, gain, name
    assert relating_models(model, form) == ours
    assert relating_models(BoosterModel.from_values(vehicle.values(),
                                                    LEVELS[form])) == ours
    # the model's own numbers: Fig. 2 poles, zeros and value at a point
    c2 = ours["RF_delta_c2"]
    assert worst_relative(c2.zeros, model.zeros()) <= 1e-14
    assert worst_relative(c2.poles, model.poles()) <= 1e-14
    for pv in probe_points(vehicle.values()):
        assert relerr(c2(pv), model(pv)) <= RTOL, pv


def test_batch_model_is_rejected():
    batch = BoosterModel.from_arrays(
        {k: [x, x] for k, x in EXAMPLE.values().items()}, EXAMPLE.n_modes)
    with pytest.raises(ValueError, match="per vehicle"):
        relating_models(batch)
    assert relating_models(batch.row(1)) == relating_models(BoosterModel(EXAMPLE))


def test_numeric_side_does_not_import_sympy():
    """ZPK, conversions and files need no sympy; the symbolic names are lazy."""
    code = ("import sys\n"
            "from booster_sym.export import ZPK, load_export, to_control, "
            "to_scipy, to_statespace, write_export\n"
            "assert 'sympy' not in sys.modules, 'sympy imported'\n"
            "from booster_sym.export import to_sympy\n"
            "assert 'sympy' in sys.modules\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr


# --------------------------------------------------------------------------
# python-control


@pytest.mark.parametrize("seed,n", [(31, 1), (32, 1), (33, 2), (34, 2)])
@pytest.mark.parametrize("form", FORMS)
def test_control_poles_zeros_small_n(seed, n, form):
    values = random_vehicle(seed, n, aero=seed % 2 == 0)
    for key, z in models_of(values, form).items():
        tf = to_control(z)
        assert worst_relative(tf.poles(), z.poles) <= RTOL, key
        assert worst_relative(tf.zeros(), z.zeros) <= RTOL, key


@pytest.mark.parametrize("values", VEHICLES)
def test_control_frequency_response(values):
    """All n: the TransferFunction evaluated near each mode (not its roots)."""
    models = models_of(values)
    for pv in probe_points(values):
        for key, z in models.items():
            assert relerr(to_control(z)(pv), z(pv)) <= RTOL_SS, (key, pv)


def test_control_signal_names(example_models):
    tf = to_control(example_models["RF_q_2"])
    assert tf.input_labels == ["delta"] and tf.output_labels == ["q_2"]
    assert to_control(example_models["PF_n"]).input_labels == ["delta_a"]
    assert to_control(example_models["RF_delta_c2"]).output_labels == ["delta_c2"]


@pytest.mark.parametrize("values", VEHICLES + [
    pytest.param(random_vehicle(41, 12, aero=True), id="random-n12")])
def test_statespace(values):
    models = models_of(values)
    for key, z in models.items():
        if key == "RF_delta_c2":
            z = z.with_rolloff(1e-3)
        ss = to_statespace(z)
        assert ss.nstates == len(z.poles), key  # minimal
        assert worst_relative(np.linalg.eigvals(ss.A), z.poles) <= RTOL, key
        assert worst_relative(ss.zeros(), z.zeros) <= RTOL_SS, key
        for pv in probe_points(values):
            assert relerr(ss(pv), z(pv)) <= RTOL_SS, (key, pv)


def test_statespace_improper_rf_delta_c2(example_models):
    c2 = example_models["RF_delta_c2"]
    with pytest.raises(ValueError, match="improper.*rolloff"):
        to_statespace(c2)
    tau = 2e-3
    ss = to_statespace(c2, rolloff=tau)
    for pv in probe_points(EXAMPLE.values()):
        assert relerr(ss(pv), c2(pv) / (1 + tau * pv)) <= RTOL_SS


def test_statespace_without_rate_gyro_is_proper():
    values = random_vehicle(51, 2)
    values["SR_rd"] = 0.0
    c2 = models_of(values)["RF_delta_c2"]
    assert c2.relative_degree == 0
    ss = to_statespace(c2)
    assert ss.nstates == 6
    for pv in probe_points(values):
        assert relerr(ss(pv), transfer(values, pv)) <= RTOL_SS


def test_statespace_cancels_unsensed_mode():
    values = random_vehicle(52, 3)
    values["lambda_ig_2"] = values["lambda_rg_2"] = 0.0  # mode 2 not sensed
    c2 = models_of(values)["RF_delta_c2"]
    ss = to_statespace(c2, rolloff=1e-3)
    assert ss.nstates == len(c2.poles) + 1 - 2
    for pv in probe_points(values):
        assert relerr(ss(pv), c2(pv) / (1 + 1e-3 * pv)) <= RTOL_SS


# --------------------------------------------------------------------------
# scipy and sympy


@pytest.mark.parametrize("values", VEHICLES)
def test_scipy(values):
    for key, z in models_of(values).items():
        s = to_scipy(z)
        assert isinstance(s, signal.ZerosPolesGain)
        assert worst_relative(s.zeros, z.zeros) == 0.0
        assert worst_relative(s.poles, z.poles) == 0.0
        pts = probe_points(values)
        w = np.array([x.imag for x in pts])
        _, h = signal.freqresp(s, w=w)
        for hv, pv in zip(h, pts, strict=True):
            assert relerr(hv, z(pv)) <= RTOL, (key, pv)


@pytest.mark.parametrize("n", [1, 2])
def test_scipy_to_tf_small_n(n):
    values = random_vehicle(60 + n, n)
    for key, z in models_of(values).items():
        tf = to_scipy(z).to_tf()
        for pv in probe_points(values):
            h = np.polyval(tf.num, pv) / np.polyval(tf.den, pv)
            assert relerr(h, z(pv)) <= RTOL, key


@pytest.mark.parametrize("values", VEHICLES[:5])
def test_sympy_numeric(values):
    for key, z in models_of(values).items():
        tf = to_sympy(z)
        assert tf.var == p
        f = sp.lambdify(p, tf.to_expr(), modules="numpy")
        for pv in probe_points(values)[:4]:
            assert relerr(complex(f(pv)), z(pv)) <= RTOL, key


@pytest.mark.parametrize("n", [1, 2])
@pytest.mark.parametrize("form", FORMS)
def test_symbolic_transfer_function(n, form):
    values = random_vehicle(70 + n, n, aero=True)
    models = models_of(values, form)
    for key, z in models.items():
        tf = symbolic_transfer_function(key, n, form)
        assert tf.var == p
        expr = tf.to_expr()
        params = sorted(expr.free_symbols - {p}, key=lambda s: s.name)
        f = sp.lambdify([p, *params], expr, modules="numpy")
        args = [values[s.name] for s in params]
        for pv in probe_points(values):
            assert relerr(complex(f(pv, *args)), z(pv)) <= RTOL, (key, pv)
        # the numeric sympy object equals the symbolic one at a point
        pv = probe_points(values)[1]
        numeric = complex(to_sympy(z).to_expr().subs(p, pv).evalf(30))
        assert relerr(numeric, complex(f(pv, *args))) <= RTOL, key


def test_symbolic_transfer_function_from_expression():
    from booster_sym.symbolic.relating import relating_functions

    rf = relating_functions(1)
    tf = symbolic_transfer_function(rf.RF_delta_c2())
    assert sp.simplify(tf.to_expr() - rf.RF_delta_c2()) == 0
    with pytest.raises(ValueError, match="RF_q_1"):
        symbolic_transfer_function("RF_q_7", 1)


# --------------------------------------------------------------------------
# files


def same_models(a: Mapping[str, ZPK], b: Mapping[str, ZPK]) -> None:
    assert list(a) == list(b)
    for key in a:
        assert a[key].gain == b[key].gain, key
        assert np.array_equal(a[key].zeros, b[key].zeros), key
        assert np.array_equal(a[key].poles, b[key].poles), key
        assert b[key].name == key


@pytest.mark.parametrize("form", FORMS)
def test_json_round_trip(tmp_path, form):
    out = write_export(BoosterModel(EXAMPLE, LEVELS[form]), "json",
                       tmp_path / "ex.json")
    assert out == tmp_path / "ex.json"
    # the CLI's call (a Vehicle and a form) writes the same file, quietly
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cli = write_export(EXAMPLE, "json", tmp_path / "cli.json", form)
    assert cli.read_bytes() == out.read_bytes()
    doc = json.loads(out.read_text())
    assert doc["vehicle"] == "example" and doc["form"] == form
    assert "rad/s" in doc["units"] and doc["variable"] == "p"
    f = doc["functions"]["RF_delta_c2"]
    assert f["relative_degree"] == -1 and f["input"] == "delta"
    assert all(len(pair) == 2 for pair in f["zeros"])
    data = load_export(out)
    assert (data.fmt, data.vehicle, data.form) == ("json", "example", form)
    same_models(relating_models(BoosterModel(EXAMPLE, LEVELS[form])), data.models)


def test_mat_round_trip(tmp_path):
    from scipy.io import loadmat

    out = write_export(EXAMPLE, "mat", tmp_path / "ex.mat")
    mat = loadmat(out)
    assert mat["RF_delta_c2_z"].shape == (9, 1)
    assert mat["RF_delta_c2_p"].shape == (8, 1)
    assert mat["PF_n_k"].shape == (1, 1)
    data = load_export(out)
    assert (data.fmt, data.vehicle, data.form) == ("mat", "example", "exact")
    same_models(relating_models(BoosterModel(EXAMPLE)), data.models)


def test_mat_rigid_vehicle(tmp_path):
    rigid = builtin_vehicle("rigid")
    data = load_export(write_export(BoosterModel(rigid), "mat", tmp_path / "r.mat"))
    same_models(relating_models(BoosterModel(rigid)), data.models)
    assert data.models["PF_n"].zeros == ()


@pytest.mark.parametrize("fmt", ["control", "scipy", "sympy"])
def test_python_module_round_trip(tmp_path, fmt):
    path = tmp_path / f"ex_{fmt}.py"
    write_export(EXAMPLE, fmt, path)
    data = load_export(path)
    assert (data.fmt, data.vehicle) == (fmt, "example")
    models = relating_models(BoosterModel(EXAMPLE))
    same_models(models, data.models)
    rebuilt = data.objects()
    module = runpy.run_path(str(path))  # the standalone module
    pv = 19.0j
    for key, z in models.items():
        obj, own = rebuilt[key], module["SYSTEMS"][key]
        if fmt == "control":
            assert relerr(obj(pv), z(pv)) <= RTOL
            assert np.array_equal(own.num[0][0], obj.num[0][0])
            assert np.array_equal(own.den[0][0], obj.den[0][0])
        elif fmt == "scipy":
            assert isinstance(obj, signal.ZerosPolesGain)
            assert np.array_equal(own.zeros, obj.zeros)
            assert np.array_equal(own.poles, obj.poles) and own.gain == obj.gain
        else:
            assert sp.srepr(own.to_expr()) == sp.srepr(obj.to_expr())
            assert relerr(complex(own.to_expr().subs(sp.Symbol("p"), pv)),
                          z(pv)) <= RTOL


def test_objects_kinds(tmp_path):
    data = load_export(write_export(EXAMPLE, "json", tmp_path / "e.json"))
    assert data.objects()["PF_n"] == data.models["PF_n"]
    with pytest.raises(ValueError, match="improper"):
        data.objects("statespace")
    with pytest.raises(ValueError, match="unknown kind"):
        data.objects("matlab")


def test_unknown_format_is_rejected(tmp_path):
    target = tmp_path / "x.out"
    with pytest.raises(ValueError) as info:
        write_export(EXAMPLE, "csv", target)
    msg = str(info.value)
    assert "\n" not in msg and all(f in msg for f in FORMATS)
    assert not target.exists() and list(tmp_path.iterdir()) == []
    with pytest.raises(ValueError, match="form"):
        write_export(EXAMPLE, "json", target, form="rough")
    with pytest.raises(ValueError, match="conflicts"):
        write_export(BoosterModel(EXAMPLE), "json", target, form="approx")
    assert list(tmp_path.iterdir()) == []


def test_write_is_atomic(tmp_path, monkeypatch):
    import scipy.io

    target = tmp_path / "ex.mat"
    target.write_bytes(b"old content")

    def broken(handle, *args, **kwargs):
        handle.write(b"MATLAB partial")
        raise OSError("disk full")

    monkeypatch.setattr(scipy.io, "savemat", broken)
    with pytest.raises(OSError, match="disk full"):
        write_export(EXAMPLE, "mat", target)
    assert target.read_bytes() == b"old content"
    assert sorted(os.listdir(tmp_path)) == ["ex.mat"]


def test_overwrite_and_permissions(tmp_path):
    target = tmp_path / "ex.json"
    target.write_text("stale")
    write_export(EXAMPLE, "json", target)
    assert json.loads(target.read_text())["format"] == "booster-sym-export"
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_load_rejects_foreign_files(tmp_path):
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"format": "something"}))
    with pytest.raises(ValueError, match="not a booster-sym-export"):
        load_export(other)
    script = tmp_path / "script.py"
    script.write_text("x = 1\n")
    with pytest.raises(ValueError, match="no DATA"):
        load_export(script)


def test_load_does_not_execute(tmp_path):
    """A module whose code would fail still loads: only DATA is read."""
    path = tmp_path / "e.py"
    write_export(EXAMPLE, "control", path)
    text = path.read_text() + "\nraise SystemExit('executed')\n"
    path.write_text(text)
    same_models(relating_models(BoosterModel(EXAMPLE)), load_export(path).models)


def test_odd_vehicle_name_gives_valid_module(tmp_path):
    values = builtin_vehicle("rigid").replace(name='odd """ name \\ \u00e9')
    path = tmp_path / "odd.py"
    write_export(values, "sympy", path)
    assert load_export(path).vehicle == 'odd """ name \\ \u00e9'
    assert "SYSTEMS" in runpy.run_path(str(path))


def test_approx_form_differs(tmp_path):
    exact = relating_models(BoosterModel(EXAMPLE, "simplified"))["RF_delta_c2"]
    approx = relating_models(BoosterModel(EXAMPLE, "approximate"))["RF_delta_c2"]
    assert worst_relative(approx.zeros, exact.zeros) > 1e-4
    data = load_export(write_export(EXAMPLE, "json", Path(tmp_path) / "a.json",
                                    form="approx"))
    assert data.models["RF_delta_c2"] == approx
    data = load_export(write_export(BoosterModel(EXAMPLE, "approximate"), "json",
                                    Path(tmp_path) / "b.json"))
    assert data.form == "approx" and data.models["RF_delta_c2"] == approx


DEGENERATE_EXPORTS = {
    "l_n=0, all slopes 0": lambda v: v.replace(l_n=0.0).with_modes(
        [type(m)(m.omega, m.zeta, m.phi_g, 0.0, 0.0, 0.0) for m in v.modes]),
    "a_bar_1 = 0": lambda v: v.replace(T=1e6, m=1e5).with_modes(
        [type(v.modes[0])(10.0, 0.005, 1.0, 10.0, -0.15, -0.15), *v.modes[1:]]),
    "S_q_1 = 0": lambda v: v.replace(l_n=0.0).with_modes(
        [type(m)(m.omega, m.zeta, 0.0, m.lambda_g, m.lambda_rg, m.lambda_ig)
         for m in v.modes]),
}


@pytest.mark.parametrize("label", list(DEGENERATE_EXPORTS))
@pytest.mark.parametrize("fmt", FORMATS)
def test_degenerate_vehicles_export_and_read_back(tmp_path, label, fmt):
    """Every format writes the degenerate vehicles of issue 9 (no "inconsistent
    gain"), the JSON strictly, and reads back to the same models."""
    from helpers import closed_form

    v = DEGENERATE_EXPORTS[label](EXAMPLE)
    model = BoosterModel(v)
    truth = closed_form(v.values())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelWarning)
        path = write_export(model, fmt, tmp_path / f"x.{fmt}")
        ours = relating_models(model)
    if fmt == "json":
        def bad(token):
            raise ValueError(token)

        doc = json.loads(path.read_text(), parse_constant=bad)
        named = any(w.startswith("modes[1]: ") for w in doc["warnings"])
        assert named == (label != "S_q_1 = 0")  # l_1 = 0, a_bar_1 = 0: named
    back = load_export(path).models
    assert list(back) == list(ours)
    for key, zpk in ours.items():
        assert worst_relative(back[key].zeros, zpk.zeros) <= 1e-15
        assert worst_relative(back[key].poles, zpk.poles) <= 1e-15
        assert back[key].gain == zpk.gain
        # the model is the relating function (a closed form, unnormalized)
        if key in truth:
            for pv in probe_points(v.values()):
                assert relerr(zpk(pv), truth[key](pv)) <= RTOL, (key, pv)
