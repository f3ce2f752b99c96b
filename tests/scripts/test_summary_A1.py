"""Issue 13: A-1 against a multibody model, the drag term, a_x = dV/dt.

The expected forms are typed in by hand from the physics (the axial force
along a centre line turned by ``w``; the along-track balance of the reference
flight), never taken from the code under test; the numeric ones are checked
against the independent hand-written A-1 solve of ``tests/reference_a1.py``.
"""

import math
import warnings

import numpy as np
import pytest
import sympy as sp
from helpers import FULL_SYMBOLIC, reference_params
from reference_a1 import a1_response

from booster_sym.inputs.vehicle import (
    VehicleWarning,
    builtin_vehicle,
    vehicle_from_dict,
)
from booster_sym.numeric import fullmodel
from booster_sym.paper import check as paper_check
from booster_sym.symbolic.eliminate import eliminate
from booster_sym.symbolic.equations import DRAG_FORMS, equation_summary_A1
from booster_sym.symbolic.symbols import modes, p, symbol
from derivations import summary_A1

S = {k: symbol(k) for k in ("T", "m", "I", "l_g", "m_n", "l_n", "I_n", "CNa_qS",
                            "CD_qS", "g_cos_beta", "a_x", "V", "alpha", "theta",
                            "delta", "w", "a_z")}
I_E = S["I_n"] + S["m_n"] * S["l_n"] * S["l_g"]


# --------------------------------------------------------------------------
# the engine's A1-1


def test_drag_term_of_A1_1_follows_the_physics_by_default():
    w = S["w"]
    for n in (0, 2):
        phys = equation_summary_A1(n)["A1-1"]
        printed = equation_summary_A1(n, drag="printed")["A1-1"]
        # residual lhs - rhs: the w term moves to the left with a minus
        assert sp.expand(phys.coefficient(w) + S["CNa_qS"] - S["CD_qS"]) == 0
        assert sp.expand(printed.coefficient(w) + S["CNa_qS"] + S["CD_qS"]) == 0
        # nothing else differs
        others = [v for v in phys.variables if v != w]
        assert all(sp.expand(phys.coefficient(v) - printed.coefficient(v)) == 0
                   for v in others)
    assert fullmodel.DRAG_FORMS == DRAG_FORMS == ("physics", "printed")
    with pytest.raises(ValueError, match="drag must be one of"):
        equation_summary_A1(1, drag="sign")
    with pytest.raises(ValueError, match="drag must be one of"):
        fullmodel.full_model(1, drag="sign")


def test_printed_row_is_the_physics_row_with_CD_negated():
    """The premise of FullModel's printed option, symbolically: C_D qS enters the
    eliminated A1-1 only through the drag term, and the other rows keep it."""
    for n in (1, 3):
        phys, printed = (eliminate(equation_summary_A1(n, d)) for d in DRAG_FORMS)
        a, b = phys["A1-1"].coefficients(), printed["A1-1"].coefficients()
        assert set(a) == set(b)
        flip = {S["CD_qS"]: -S["CD_qS"]}
        assert all(sp.cancel(a[v].xreplace(flip) - b[v]) == 0 for v in a)
        assert any(sp.cancel(a[v] - b[v]) != 0 for v in a)
        assert phys["A1-3"].coefficient(symbol("delta")).has(S["CD_qS"])
        for lab in ("A1-3", "A1-8_1", "A1-9"):
            ca, cb = phys[lab].coefficients(), printed[lab].coefficients()
            assert all(sp.cancel(ca[v] - cb.get(v, 0)) == 0 for v in ca)


@pytest.mark.parametrize("name", ["example", "paper_example"])
@pytest.mark.parametrize("inp", ["delta", "delta_a"])
def test_full_model_both_drag_forms_against_the_reference_solve(name, inp):
    v = builtin_vehicle(name)
    values = v.values()
    values["CNa_qS"] *= 3.0  # make the aerodynamics count
    values["CD_qS"] *= 3.0
    params = reference_params(values)
    for drag in DRAG_FORMS:
        fm = fullmodel.full_model(v.n_modes, inp, drag=drag)
        for pv in (0.3 + 2.0j, -1.0 + 19.0j, 5.0 + 60.0j):
            ref = a1_response(params, pv, input=inp, drag=drag)["delta_c2"]
            got = fm.transfer(values, pv)
            assert abs(got - ref) <= 1e-10 * abs(ref), (drag, pv)
    # and the two forms differ, by more than rounding
    pv = 0.3 + 2.0j
    a, b = (a1_response(params, pv, input=inp, drag=d)["delta_c2"]
            for d in DRAG_FORMS)
    assert abs(a - b) > 1e-8 * abs(a)


def test_drag_moves_the_zeros_little():
    """The issue's size: up to about 1.5e-4 relative at twice the dynamic pressure."""
    v = builtin_vehicle("example")
    values = v.values()
    values["CNa_qS"] *= 2.0
    values["CD_qS"] *= 2.0
    za, _ = fullmodel.full_zeros_poles(values, drag="physics")
    zb, _ = fullmodel.full_zeros_poles(values, drag="printed")
    a, b = np.sort_complex(za.values), np.sort_complex(zb.values)
    rel = np.max(np.abs(a - b) / np.abs(b))
    assert 1e-5 < rel < 3e-4


# --------------------------------------------------------------------------
# a_x = dV/dt


def test_shipped_vehicles_have_a_x_equal_dV_dt():
    for name in ("example", "paper_example", "rigid", "greensite_t000",
                 "greensite_t072", "greensite_t150", "tail_wags_dog"):
        v = builtin_vehicle(name)
        a = v.aero
        dvdt = (v.T + a["CD_qS"]) / v.m - a["g_cos_beta"]
        tol = 0.01 if name in ("example", "paper_example", "rigid") else 1e-9
        assert a["g_cos_beta"] > 0.0
        assert abs(a["a_x"] - dvdt) <= tol * abs(dvdt), name


def test_built_in_lowest_zero_moves_with_a_x():
    """-0.0519 with the sensed acceleration, -0.0464 with dV/dt (issue 13); the
    zero is checked as a zero of the independent reference solve."""
    v = builtin_vehicle("example")
    values = v.values()
    sensed = dict(values, a_x=(v.T + v.aero["CD_qS"]) / v.m)
    for vals, expected in ((values, -0.0464), (sensed, -0.0519)):
        z, _ = fullmodel.full_zeros_poles(vals)
        low = z.values[np.argmin(np.abs(z.values))]
        assert abs(low.imag) < 1e-12 and abs(low.real - expected) < 1e-4
        params = reference_params(vals)
        at = abs(a1_response(params, complex(low))["delta_c2"])
        near = abs(a1_response(params, complex(low) * 1.01)["delta_c2"])
        assert at < 1e-6 * near


def _vehicle(**aero):
    data = builtin_vehicle("example").to_dict()
    data.update(aero)
    return data


def test_a_x_equal_to_the_sensed_acceleration_warns():
    v = builtin_vehicle("example")
    sensed = (v.T + v.aero["CD_qS"]) / v.m
    with pytest.warns(VehicleWarning, match="a_x.*sensed") as rec:
        vehicle_from_dict(_vehicle(a_x=sensed), "v.toml")
    assert [w.message.code for w in rec if w.message.field == "a_x"] == [
        "a_x-sensed"]
    for quiet in (_vehicle(a_x=sensed - v.aero["g_cos_beta"]),
                  _vehicle(a_x=sensed, g_cos_beta=0.0),
                  _vehicle(a_x=sensed - 0.2 * v.aero["g_cos_beta"])):
        with warnings.catch_warnings():
            warnings.simplefilter("error", VehicleWarning)
            vehicle_from_dict(quiet, "v.toml")


# --------------------------------------------------------------------------
# the erratum records


def test_physics_erratum_recorded_and_kinds_checked(monkeypatch):
    rec = {e.id: e for e in paper_check.load_errata()}
    assert rec["A1-1-drag-sign"].kind == "physics"
    assert "(C_n_alpha + C_D) qS] w" in rec["A1-1-drag-sign"].printed
    assert "(C_n_alpha - C_D) qS] w" in rec["A1-1-drag-sign"].derived
    assert rec["A1-2-a_x"].kind == rec["A1-8-mode-axis"].kind == "interpretation"
    assert set(paper_check.KINDS) == {"ocr", "typo", "garbled", "interpretation",
                                      "physics", "claim"}  # claim: issue 12
    text = ('[[erratum]]\nid = "x"\nwhere = "w"\nkind = "physic"\nprinted = "p"\n'
            'derived = "d"\ncheck = "c"\n')

    class _Files:
        def joinpath(self, name):
            return self

        def read_text(self, encoding):
            return text

    monkeypatch.setattr(paper_check.resources, "files", lambda pkg: _Files())
    paper_check.load_errata.cache_clear()
    try:
        with pytest.raises(ValueError, match="kind 'physic' is not one of"):
            paper_check.load_errata()
    finally:
        monkeypatch.undo()
        paper_check.load_errata.cache_clear()


# --------------------------------------------------------------------------
# the multibody model


@pytest.fixture(scope="module", params=[1, pytest.param(2, marks=FULL_SYMBOLIC)])
def n(request):
    return request.param


@pytest.mark.slow
def test_multibody_reproduces_A1_physics_form(n):
    assert summary_A1.compare(n, "physics") == []
    assert summary_A1.compare(n, "physics", by_source=True) == []


@pytest.mark.slow
def test_printed_drag_is_the_only_difference(n):
    (d,) = summary_A1.compare(n, "printed")
    assert (d.label, d.variable) == ("A1-1", S["delta"])
    # w = -(I_E/I) delta: printed minus physics residual is -2 CD qS w
    assert sp.cancel(d.engine - d.physics - 2 * S["CD_qS"] * I_E / S["I"]) == 0


@pytest.mark.slow
def test_a_x_is_dV_dt(n):
    mb = summary_A1.multibody_equations(n)
    T, m, CD, gcb, a_x = S["T"], S["m"], S["CD_qS"], S["g_cos_beta"], S["a_x"]
    assert sp.expand(mb.axial - (T + CD - m * gcb - m * a_x)) == 0
    V, alpha, theta = S["V"], S["alpha"], S["theta"]
    assert sp.expand(mb.kinematics["a_z"]
                     - ((V * p + a_x) * alpha - V * p * theta)) == 0
    # A1-9 alone: the nozzle's pendulum is m_n l_n (a_x + g cos(beta)); it is the
    # printed (m_n l_n/m)(T + C_D qS) only with a_x = dV/dt
    eng = summary_A1.engine_equations(n)["A1-9"]
    total = sp.expand(sum(mb.equations["A1-9"].values()))
    diff = sp.expand(total - sum(eng.values()))
    assert diff != 0
    assert sp.expand(diff.xreplace({a_x: (T + CD) / m - gcb})) == 0
    # with the sensed acceleration in its place the nozzle equation is wrong
    assert sp.expand(diff.xreplace({a_x: (T + CD) / m})) != 0


@pytest.mark.slow
def test_mode_axis_interpretation(n):
    diffs = summary_A1.compare(n, "physics", mode_axis="centre-line")
    assert [(d.label, d.variable) for d in diffs] == [
        (f"A1-8_{i}", S["delta"]) for i in range(1, n + 1)]
    for d, M in zip(diffs, modes(n), strict=True):
        assert sp.cancel(d.engine - d.physics + S["T"] * M.phi_g * I_E / S["I"]) == 0


def test_mode_axis_size_on_the_shipped_vehicles():
    """I_E/I, the relative size of interpretation A1-8-mode-axis, is about 1e-3."""
    for name in ("example", "greensite_t072", "greensite_t150"):
        v = builtin_vehicle(name)
        ratio = (v.I_n + v.m_n * v.l_n * v.l_g) / v.I
        assert 1e-4 < ratio < 5e-3, name
        assert math.isfinite(ratio)


@pytest.mark.slow
@FULL_SYMBOLIC
def test_the_script_runs_and_checks(capsys, tmp_path):
    out = tmp_path / "a1.md"
    assert summary_A1.main(["--modes", "1", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "summary_A1: all " in text and "checks passed for 1 bending mode" in text
    assert "greensite_t072: a_x = 10.799" in text  # 20.609 - 9.81
    assert out.read_text(encoding="utf-8").startswith(
        "# Equation Summary A-1 checked against physics")


def test_the_script_rejects_zero_modes():
    with pytest.raises(SystemExit):
        summary_A1.main(["--modes", "0"])
