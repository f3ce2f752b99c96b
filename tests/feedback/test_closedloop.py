"""Closing the loop: the pencil's roots against the open-loop function and the
margins against the roots."""

import numpy as np
import pytest
from helpers import printed_nozzle, random_values, reference_params, worst_relative
from reference_a1 import a1_response

from booster_sym import BoosterModel
from booster_sym.feedback.closedloop import (
    Compensator,
    NyquistCount,
    closed_loop_poles,
    margins,
    nyquist,
    open_loop,
    open_loop_poles,
    second_order_low_pass,
)
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.fig2 import numeric_model, quadratic_roots

closed_loop_poles = printed_nozzle(closed_loop_poles)
margins = printed_nozzle(margins)
nyquist = printed_nozzle(nyquist)
open_loop = printed_nozzle(open_loop)
open_loop_poles = printed_nozzle(open_loop_poles)


@pytest.mark.parametrize("c2", [None, second_order_low_pass(25.0, 0.5)])
@pytest.mark.parametrize("actuator", ["nozzle", "lag"])
def test_roots_satisfy_the_characteristic_equation(c2, actuator, rng):
    values = random_values(rng, 2)
    for S in (-0.3, -2.0, 0.7):
        P = closed_loop_poles(values, S, c2, actuator)
        extra = (2 if actuator == "nozzle" else 1) + (2 if c2 else 0)
        assert len(P) == 2 + 2 * 2 + extra
        for z in P:  # open_loop is a linear solve: an independent route
            G = open_loop(values, z, S, c2, actuator)
            assert abs(1 + G) <= 1e-8 * (1 + abs(G))


def test_zero_gain_gives_the_open_loop_poles(rng):
    values = random_values(rng, 1)
    c2 = second_order_low_pass(30.0, 0.4)
    P = closed_loop_poles(values, 1e-12, c2)
    f = numeric_model(1).evaluate(values)
    wn, zn = values["omega_n"], values["zeta_n"]
    expected = ([0j, 0j] + list(f.modes[0].poles)
                + list(quadratic_roots(2 * zn * wn, wn * wn))
                + list(quadratic_roots(2 * 0.4 * 30.0, 900.0)))
    nonzero = [x for x in P if abs(x) > 1e-3]
    assert sum(1 for x in P if abs(x) <= 1e-3) == 2
    assert worst_relative(nonzero, [x for x in expected if x != 0]) <= 1e-6


def test_gain_margin_agrees_with_the_roots():
    values = builtin_vehicle().values()
    S = -0.5
    m = margins(values, S)
    assert m["stable"] and m["gain_margin"] > 1
    below = closed_loop_poles(values, S * m["gain_margin"] * 0.98)
    above = closed_loop_poles(values, S * m["gain_margin"] * 1.02)
    assert np.all(below.real < 0) and np.any(above.real > 0)
    # the unstable pair crosses near the phase-crossover frequency
    z = above[np.argmax(above.real)]
    assert abs(abs(z.imag) - m["omega_phase_crossover"]) < 0.05 * m[
        "omega_phase_crossover"]


def test_positive_feedback_is_unstable():
    values = builtin_vehicle().values()
    assert not margins(values, +0.5)["stable"]


def test_bad_compensator():
    with pytest.raises(ValueError):
        Compensator((1.0,), (1.0, 0.0, 0.0, 1.0))
    with pytest.raises(ValueError):
        second_order_low_pass(-1.0)


def _poly(c, z):
    return np.polynomial.polynomial.polyval(z, c)


@pytest.mark.parametrize("c2", [None, second_order_low_pass(25.0, 0.5)])
@pytest.mark.parametrize("actuator", ["nozzle", "lag"])
def test_full_level_roots_satisfy_the_reference_characteristic_equation(
        c2, actuator, rng):
    values = random_values(rng, 2, aero=True)
    model = BoosterModel.from_values(values, "full")
    params = reference_params(values)
    wn, zn = values["omega_n"], values["zeta_n"]
    act = (1.0, 2 * zn / wn, 1 / wn**2) if actuator == "nozzle" else (1.0, 2 * zn / wn)
    num, den = (c2.num, c2.den) if c2 else ((1.0,), (1.0,))
    for S in (-0.3, -2.0, 0.7):
        P = closed_loop_poles(model, S, c2, actuator)
        assert len(P) == len(model.poles()) + len(act) - 1 + len(den) - 1
        for z in P:  # the hand-written A-1 of tests/reference_a1.py
            G = a1_response(params, z)["delta_c2"]
            # act constant first; c2 a Rational, highest power first
            lhs, rhs = _poly(act, z) * np.polyval(den, z), S * np.polyval(num, z) * G
            assert abs(lhs + rhs) <= 1e-7 * (abs(lhs) + abs(rhs))


def test_full_level_zero_gain_gives_the_open_loop_poles(rng):
    values = random_values(rng, 2, aero=True)
    model = BoosterModel.from_values(values, "full")
    c2 = second_order_low_pass(30.0, 0.4)
    P = closed_loop_poles(model, 1e-12, c2)
    wn, zn = values["omega_n"], values["zeta_n"]
    expected = (list(model.poles()) + list(quadratic_roots(2 * zn * wn, wn * wn))
                + list(quadratic_roots(2 * 0.4 * 30.0, 900.0)))
    assert worst_relative(P, expected) <= 1e-6
    assert worst_relative(open_loop_poles(model, c2), expected) <= 1e-12


def test_margins_name_the_level_and_keep_the_old_keys():
    r = margins(builtin_vehicle().values(), -0.5)
    for key in ("gain_margin", "phase_margin", "omega_gain_crossover",
                "omega_phase_crossover", "stable", "level", "assumptions",
                "open_loop_rhp_poles", "nyquist_encirclements", "nyquist_stable",
                "closed_loop_rhp_roots", "gain_margin_upper", "gain_margin_lower",
                "notes"):
        assert key in r
    assert r["level"] == "simplified" and r["stable"] and r["nyquist_stable"]
    ny = nyquist(builtin_vehicle().values(), -0.5)
    assert isinstance(ny, NyquistCount) and ny.converged
    assert ny.closed_loop_rhp_roots == 0 and len(ny.axis_poles) == 2
    assert ny.gain_range()[1] == pytest.approx(r["gain_margin"], rel=1e-5)
