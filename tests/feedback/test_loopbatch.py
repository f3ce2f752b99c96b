"""The batched loop against the per-vehicle Loop and analyze_loop, row by row."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import assert_roots_close

from booster_sym.feedback.loop import Loop
from booster_sym.feedback.loop_batch import (
    LoopBatch,
    RationalBatch,
    _bisect_rows,
    batch_verdicts,
)
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import (
    Actuator,
    Controller,
    Rational,
    find_controller,
)
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.model import BoosterModel


def _dispersed(name: str, K: int, seed: int, spread: float = 0.08) -> BoosterModel:
    m = BoosterModel(builtin_vehicle(name))
    rng = np.random.default_rng(seed)
    vals = {}
    for k, v in m.values().items():
        v = float(v)
        if k.startswith(("omega", "zeta", "lambda", "phi", "T", "I")):
            vals[k] = v * (1 + spread * rng.standard_normal(K))
        else:
            vals[k] = np.full(K, v)
    for k in list(vals):
        if k.startswith(("omega", "zeta_")) or k in ("T", "I", "I_n"):
            vals[k] = np.abs(vals[k])
    return BoosterModel.from_arrays(vals, m.n_modes)


COMPENSATED = Controller(
    name="compensated", S_oc=-0.4,
    actuator=Actuator(model="lag", tau=0.02),
    c1=Rational((0.05, 1.0), (0.02, 1.0)),
    c3=Rational((1.0,), (0.1, 1.0)),
    c2=Rational((1.0, 2 * 0.1 * 40, 1600.0), (1.0, 2 * 0.5 * 40, 1600.0)),
    delay=0.01, pade_order=2)

CASES = [("example", find_controller("example")),
         ("greensite_t072", find_controller("greensite_t072")),
         ("example", COMPENSATED)]


@pytest.mark.parametrize("name,ctrl", CASES)
def test_matrices_and_responses_are_the_loops(name, ctrl) -> None:
    b = _dispersed(name, 12, 1)
    lb = LoopBatch(b, ctrl)
    M = lb.closed_loop_matrices()
    B1 = lb.rosenbrock_B1()
    p = np.array([0.3 + 1.1j, -0.2 + 5j, 2j, 0.01 + 40j])
    for k in range(len(lb)):
        loop = lb.row(k)
        assert np.array_equal(M[k], loop.closed_loop_matrix())
        assert np.array_equal(B1[k], loop.rosenbrock_B1())
        want = loop.open_loop(p)
        got = lb.open_loop(p[None, :], np.array([k]))[0]
        assert np.allclose(got, want, rtol=1e-12, atol=0)
        assert np.allclose(lb.rf(p[None, :], np.array([k]))[0], loop.rf(p),
                           rtol=1e-12, atol=0)


@pytest.mark.parametrize("name,ctrl", CASES)
def test_roots_and_zeros_are_the_loops(name, ctrl) -> None:
    b = _dispersed(name, 8, 2)
    lb = LoopBatch(b, ctrl)
    roots = lb.closed_loop_poles()
    zeros = lb.zeros_B1()
    for k in range(len(lb)):
        loop = lb.row(k)
        assert_roots_close(roots[k], loop.closed_loop_poles(), 1e-8)
        assert_roots_close(zeros[k], loop.zeros().values, 1e-8)


@pytest.mark.parametrize("name,ctrl", CASES)
def test_verdicts_agree_with_analyze_loop(name, ctrl) -> None:
    b = _dispersed(name, 16, 3, spread=0.15)
    lb = LoopBatch(b, ctrl)
    bv = batch_verdicts(lb)
    for k in range(len(lb)):
        a = analyze_loop(lb.row(k))
        assert bool(bv.stable[k]) == a["stable"]
        for got, want in zip(bv.mode_verdicts(k), a["modes"], strict=True):
            assert got.stabilization == want.stabilization
            assert got.closed_loop_stable == want.closed_loop_stable
            assert got.meets == want.meets
            # the grids differ: peaks to a few thousandths of a dB
            for attr, tol in (("peak_gain_db", 0.02), ("attenuation_db", 0.02),
                              ("phase_margin_deg", 1e-6), ("gain_margin_db", 1e-6),
                              ("required_c2_phase_deg", 1e-6), ("departure_deg", 1e-6),
                              ("c2_phase_deg", 1e-9)):
                g, w = getattr(got, attr), getattr(want, attr)
                assert (g is None) == (w is None), attr
                if g is not None:
                    assert g == pytest.approx(w, abs=tol), attr
            assert np.allclose(got.unit_crossings, want.unit_crossings, rtol=1e-9)
            assert abs(got.closed_loop_pole - want.closed_loop_pole) <= 1e-7 * abs(
                want.closed_loop_pole)
        r, w = bv.rigid_margins(k), a["rigid"]
        for attr in ("gain_margin_db", "gain_margin_lower_db", "phase_margin_deg",
                     "crossover", "phase_crossover"):
            g, x = getattr(r, attr), getattr(w, attr)
            assert (g is None) == (x is None), attr
            if g is not None:
                assert g == pytest.approx(x, rel=1e-9, abs=1e-9), attr
        hf = a["high_frequency"]["gain_margin_db"]
        if hf is None:
            assert np.isnan(bv.high_gain_margin_db[k])
        else:
            assert bv.high_gain_margin_db[k] == pytest.approx(hf, abs=1e-6)


def test_margins_put_a_root_on_the_axis() -> None:
    """A second route: scaling S_oc by a mode's gain margin closes onto j omega_pc."""
    b = _dispersed("example", 6, 4)
    lb = LoopBatch(b, find_controller("example"))
    bv = batch_verdicts(lb)
    hits = 0
    for k in range(len(lb)):
        for i in range(lb.n_modes):
            gm, wpc = bv.gain_margin_db[k, i], bv.phase_crossover[k, i]
            if not np.isfinite(gm):
                continue
            loop = lb.row(k)
            roots = loop.closed_loop_poles(loop.S_oc * 10 ** (gm / 20))
            assert np.min(np.abs(roots - 1j * wpc)) <= 1e-6 * wpc
            hits += 1
    assert hits


def test_per_row_controllers_and_index() -> None:
    b = _dispersed("greensite_t072", 6, 5)
    c0, c1 = find_controller("greensite_t040"), find_controller("greensite_t110")
    index = np.array([0, 1, 1, 0, 1, 0])
    lb = LoopBatch(b, [c0, c1], index=index)
    M = lb.closed_loop_matrices()
    for k in range(6):
        c = (c0, c1)[index[k]]
        assert lb.controller(k).c2 == c.c2
        assert np.array_equal(M[k], Loop(lb.model.row(k), c).closed_loop_matrix())
    with pytest.raises(ValueError, match="index"):
        LoopBatch(b, [c0, c1], index=np.array([0, 2, 0, 0, 0, 0]))
    with pytest.raises(ValueError, match="controllers for"):
        LoopBatch(b, [c0, c1, c0])


def test_refusals() -> None:
    full = BoosterModel(builtin_vehicle("example"), level="full")
    with pytest.raises(ValueError, match="level"):
        LoopBatch(full, find_controller("example"))
    b = _dispersed("example", 2, 6)
    lag = Controller(actuator=Actuator(model="lag", tau=0.02))
    so = Controller(actuator=Actuator(model="second_order", omega=50.0, zeta=0.7))
    with pytest.raises(ValueError, match="changes order"):
        LoopBatch(b, [lag, so])


def test_rational_batch_is_rational() -> None:
    units = [Rational((2.0, 3.0), (1.0, 0.5, 4.0)), Rational((1.0, -1.0, 2.0),
                                                          (2.0, 1.0, 3.0))]
    rb = RationalBatch.from_rationals(units)
    A, B, C, D = rb.state_space()
    p = np.array([0.3 + 2j, -1.0 + 0.1j])
    for k, u in enumerate(units):
        a, b_, c, d = u.state_space()
        assert np.array_equal(A[k], a) and np.array_equal(B[k], b_)
        assert np.allclose(C[k], c) and D[k] == pytest.approx(d)
        assert np.allclose(rb(np.tile(p, (2, 1)))[k], u(p), rtol=1e-14)
        assert_roots_close(rb.poles()[k], u.poles(), 1e-12)
    with pytest.raises(ValueError, match="order"):
        RationalBatch.from_rationals([units[0], Rational((1.0,), (1.0, 1.0))])


def test_bisection_converges_on_known_roots() -> None:
    a = np.array([1.0, 0.5, 2.0])
    b = np.array([2.0, 3.0, 10.0])
    roots = np.array([2**0.5, 2.0, np.e**1.5])
    funcs = [lambda x: x * x - 2, lambda x: np.tanh(50 * (x - 2.0)),
             lambda x: np.log(x) - 1.5]

    def g(rows, x):
        return np.array([funcs[r](v) for r, v in zip(rows, x, strict=True)])

    got = _bisect_rows(g, np.arange(3), a, b)
    assert np.allclose(got, roots, rtol=4e-15)
