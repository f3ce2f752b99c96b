"""Fig. 6(a-f): the six verdicts, the two flight changes, the actuator swap.

The verdicts come from the loci
(:func:`booster_sym.feedback.compensation.compensation_verdict`);
each is checked a second way against the closed-loop roots at the nominal
gain (the bending root left or right of the open-loop pole, the loop stable).
"""

from __future__ import annotations

import importlib.util
import math

import numpy as np
import pytest

from booster_sym.feedback.compensation import (
    HIGH_RATIO,
    PAPER_CORRECT,
    S_OC_NOMINAL,
    SITUATIONS,
    case_loop,
    compensation_verdict,
    departure_flip,
    departure_swap,
    fig6_actuator,
    fig6_c2,
    fig6_vehicle,
    low_pass_for_phase,
    one_mode_vehicle,
    reproduce_fig6,
    rigid_stability_limit,
)
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import departure, mode_poles
from booster_sym.inputs.controller import Actuator, Controller
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.cases import mode_case
from booster_sym.numeric.model import BoosterModel
from booster_sym.output.plots import plot_fig6

BASE = builtin_vehicle()
LAM = abs(BASE.modes[0].lambda_rg) * math.copysign(1.0, BASE.modes[0].phi_g)


@pytest.fixture(scope="module")
def fig6():
    return reproduce_fig6()


def test_mapping_onto_the_fig5_cases() -> None:
    # the footnote: (a), (c), (e) are the uncompensated ones
    assert [k for k, s in SITUATIONS.items() if not s.compensated] == ["a", "c", "e"]
    # (a) -> (c) changes only the slope sign; (d) -> (f) only the ratio
    for k, case in {"a": 1, "b": 1, "c": 2, "d": 2, "e": 4, "f": 4}.items():
        assert SITUATIONS[k].case == case
        mc = mode_case(BoosterModel(fig6_vehicle(case)), 1)
        assert mc.case == case
    a, c = (mode_case(BoosterModel(fig6_vehicle(k)), 1) for k in (1, 2))
    assert a.slope_ratio == -c.slope_ratio < 0 and a.frequency_ratio == \
        c.frequency_ratio < 1
    e = mode_case(BoosterModel(fig6_vehicle(4)), 1)
    assert e.slope_ratio == c.slope_ratio > 0
    assert math.isclose(e.frequency_ratio, HIGH_RATIO, rel_tol=1e-12)
    assert PAPER_CORRECT == {"a": True, "b": False, "c": False, "d": True,
                             "e": True, "f": False}


def test_one_mode_vehicle_keeps_the_example() -> None:
    v = fig6_vehicle(1)
    m0, m1 = BASE.modes[0], v.modes[0]
    assert v.n_modes == 1 and m1 == m0                # case 1 is the example's mode
    assert fig6_actuator().tau == pytest.approx(1 / 70)
    with pytest.raises(ValueError):
        fig6_vehicle(3, ratio=0.5)


def test_low_pass_for_phase() -> None:
    for phase in (-10.0, -90.0, -154.4, -179.0):
        for zeta in (0.2, 0.5, 1.0):
            unit = low_pass_for_phase(phase, 19.1, zeta)
            assert math.degrees(np.angle(unit(19.1j))) == pytest.approx(phase, abs=1e-9)
            assert unit.dc_gain() == 1.0
    with pytest.raises(ValueError):
        low_pass_for_phase(10.0, 19.1)


def test_the_c2_supplies_the_phase_case_2_asks_for() -> None:
    c2 = fig6_c2()
    loop = case_loop(2)
    p = complex(mode_poles(loop)[0])
    _, req, _ = departure(loop, p)
    # at the bending frequency (the paper's words), and so nearly at the pole
    assert math.degrees(np.angle(c2(1j * abs(p)))) == pytest.approx(req, abs=1e-9)
    assert math.degrees(np.angle(c2(p))) == pytest.approx(req, abs=1.0)
    # with it, (d) leaves nearly straight left
    _, _, dep = departure(case_loop(2, c2), p)
    assert abs(math.remainder(dep - 180.0, 360.0)) < 2.0


@pytest.mark.parametrize("label", list(SITUATIONS))
def test_the_six_verdicts_are_the_papers(fig6, label) -> None:
    loop, v = fig6[label]
    assert v.correct == PAPER_CORRECT[label], v.reason
    assert v.departs_left == v.moves_left == v.correct
    assert v.contains_nominal          # the rigid body is stabilized in all six
    # second route: the closed-loop roots at the nominal gain
    roots = loop.closed_loop_poles(S_OC_NOMINAL)
    near = roots[np.argmin(np.abs(roots - v.bending_pole))]
    assert abs(near - v.at_nominal) < 1e-3 * abs(near)
    assert (near.real < v.bending_pole.real) == v.correct
    if v.correct:
        assert np.all(roots.real < 0)
    # the incorrect ones with more than the structural damping lost go unstable
    if label in ("b", "c"):
        assert v.max_real > 0


def test_flight_change_d_to_f(fig6) -> None:
    """(d) -> (f): the resonance ratio rises through 1, the low pass kept."""
    loop_d, d = fig6["d"]
    c2 = loop_d.controller.c2
    f_loop = Loop(BoosterModel(fig6_vehicle(4)),
                  Controller(S_oc=S_OC_NOMINAL, actuator=fig6_actuator(), c2=c2))
    f = compensation_verdict(f_loop)
    assert d.correct and not f.correct
    assert f.departure_deg == pytest.approx(fig6["f"][1].departure_deg)
    flip = departure_flip(
        lambda r: Loop(BoosterModel(one_mode_vehicle(LAM, r)),
                       Controller(S_oc=S_OC_NOMINAL, actuator=fig6_actuator(),
                                  c2=c2)), 0.5, HIGH_RATIO)
    assert flip is not None and abs(flip - 1.0) < 0.01


def test_flight_change_a_to_c(fig6) -> None:
    """(a) -> (c): lambda_rg1/phi_g1 turns from negative to positive."""
    assert fig6["a"][1].correct and not fig6["c"][1].correct
    flip = departure_flip(
        lambda lam: Loop(BoosterModel(one_mode_vehicle(lam)),
                         Controller(S_oc=S_OC_NOMINAL, actuator=fig6_actuator())),
        -abs(LAM), abs(LAM), geometric=False)
    assert flip is not None and abs(flip) < 1e-9


def test_a_55_rad_s_nozzle_swaps_cases_3_and_4() -> None:
    act = Actuator("second_order", omega=55.0, zeta=0.5)
    assert not compensation_verdict(case_loop(3)).correct
    assert compensation_verdict(case_loop(4)).correct
    assert compensation_verdict(case_loop(3, None, act)).correct
    assert not compensation_verdict(case_loop(4, None, act)).correct
    # the swap sits where the actuator's lag at the mode passes the gyro's lead
    w = departure_swap(4, "second_order", 5.0, 1000.0)
    assert departure_swap(3, "second_order", 5.0, 1000.0) == pytest.approx(w)
    wb = abs(mode_poles(case_loop(4))[0])
    assert 55.0 < w and abs(w / wb - 1) < 0.05


def test_a_first_order_lag_swaps_only_at_the_rigid_limit() -> None:
    SR = BASE.SR_rd
    tau = departure_swap(1, "lag", 1e-3, 3.0)
    assert abs(tau - SR) < 0.01 * SR
    limit = rigid_stability_limit(
        lambda t: case_loop(1, None, Actuator("lag", tau=t)), 1e-3, 3.0)
    assert abs(limit - SR) < 1e-3 * SR and tau < limit
    assert departure_swap(4, "lag", 1e-3, 3.0) > limit


@pytest.mark.skipif(importlib.util.find_spec("matplotlib") is None,
                    reason="matplotlib not installed")
def test_plot(fig6, tmp_path) -> None:
    out = plot_fig6(fig6, tmp_path / "fig6.png")
    assert out.stat().st_size > 10_000
