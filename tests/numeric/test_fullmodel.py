"""The unsimplified A-1 model: against the independent numeric solve, the
assumptions reproduce A-2, and zeros checked by mpmath determinants."""

import itertools

import mpmath
import numpy as np
import pytest
from helpers import random_values, reference_params, worst_relative
from reference_a1 import a1_response

from booster_sym.numeric.fig2 import numeric_model, quadratic_roots
from booster_sym.numeric.fullmodel import full_model, full_zeros_poles
from booster_sym.numeric.roots import zeros

NAMES = ("aero", "thrust-coupling", "nozzle-coupling")
FLAGS = {"aero": "aero", "thrust-coupling": "thrust_coupling",
         "nozzle-coupling": "nozzle_coupling"}
ALL = tuple(sorted(NAMES))


@pytest.mark.parametrize("n", [1, 3])
@pytest.mark.parametrize("inp", ["delta", "delta_a"])
def test_transfer_matches_reference_for_every_assumption_subset(n, inp, rng):
    values = random_values(rng, n, aero=True)
    for k in range(4):
        for subset in itertools.combinations(NAMES, k):
            fm = full_model(n, inp, tuple(sorted(subset)))
            flags = {FLAGS[a]: a not in subset for a in NAMES}
            for pv in (1.5 + 20j, -0.7 + 63j):
                ref = a1_response(reference_params(values), pv, input=inp,
                                  **flags)["delta_c2"]
                assert fm.transfer(values, pv) == pytest.approx(ref, rel=1e-9)


@pytest.mark.parametrize("n", [1, 2, 4])
def test_all_three_assumptions_reproduce_the_simplified_model(n, rng):
    values = random_values(rng, n, aero=True)
    z, P = full_zeros_poles(values, "delta", ALL)
    assert worst_relative(z.values, list(zeros(values).values)) <= 1e-9
    f = numeric_model(n).evaluate(values)
    expected_poles = [0j, 0j] + [q for M in f.modes for q in M.poles]
    assert len(P.values) == len(expected_poles)
    nz = [x for x in P.values if abs(x) > 1e-6]
    assert worst_relative(nz, [x for x in expected_poles if x != 0]) <= 1e-9
    assert sum(1 for x in P.values if abs(x) <= 1e-6) == 2


def test_actuator_input_adds_the_loaded_nozzle(rng):
    values = random_values(rng, 2, aero=True)
    z, P = full_zeros_poles(values, "delta_a", ALL)
    z0, P0 = full_zeros_poles(values, "delta", ALL)
    assert worst_relative(z.values, list(z0.values)) <= 1e-9
    model = numeric_model(2)
    c0, c1, c2 = model.nozzle_denominator(values)
    nozzle = list(quadratic_roots(c1 / c2, c0 / c2))
    nz = [x for x in P0.values if abs(x) > 1e-6] + nozzle
    assert worst_relative([x for x in P.values if abs(x) > 1e-6], nz) <= 1e-9


def test_each_assumption_changes_the_result(rng):
    """Switching the assumptions on one by one walks from A-1 to A-2; each
    step changes the poles or zeros (the terms exist) and the last lands on
    A-2. (The nozzle coupling moves poles only: the zeros of y/delta_a are
    those of y/delta, A1-9 being the only equation the input enters.)"""
    values = random_values(rng, 2, aero=True)
    chain = [(), ("aero",), ("aero", "thrust-coupling"), ALL]
    prev = None
    for names in chain:
        z, P = full_zeros_poles(values, "delta_a", names)
        if prev is not None:
            changed = []
            for new, old in ((z.values, prev[0]), (P.values, prev[1])):
                changed.append(len(new) != len(old)
                               or worst_relative(new, list(old)) > 1e-9)
            assert any(changed), names
        prev = (z.values, P.values)
    assert worst_relative(prev[0], list(zeros(values).values)) <= 1e-9


def test_zeros_against_mpmath_determinants(rng):
    """Each zero of the pencil is a root of det R(p) evaluated in mpmath."""
    values = random_values(rng, 2, aero=True)
    fm = full_model(2, "delta", ())
    R = fm.system_matrix(values)
    z, _ = fm.zeros_poles(values)
    with mpmath.workdps(40):
        Rm = [mpmath.matrix(R[k].tolist()) for k in range(3)]

        def det(pv):
            return mpmath.det(Rm[0] + pv * Rm[1] + pv**2 * Rm[2])

        for x in z.values:
            root = mpmath.findroot(det, mpmath.mpc(x), solver="muller",
                                   tol=mpmath.mpf(10) ** -24, verify=False)
            assert abs(det(root)) <= mpmath.mpf(10) ** -20 * abs(det(2 * root))
            assert abs(complex(root) - x) <= 1e-10 * abs(x)


def test_alpha_drops_out_without_aerodynamics(rng):
    values = random_values(rng, 1)  # no aero, V = a_x = 0
    fm = full_model(1, "delta", ())
    assert fm.system_matrix(values).shape[1] == len(fm.states)  # alpha removed
    z, _ = fm.zeros_poles(values)
    assert len(z.values) >= 5 and np.all(np.isfinite(z.values))


@pytest.mark.parametrize("output", ["theta_dot_rg", "theta_dot_ig"])
def test_gyro_outputs_match_reference(output, rng):
    values = random_values(rng, 2, aero=True)
    for inp in ("delta", "delta_a"):
        fm = full_model(2, inp, (), output)
        for pv in (0.8 + 11j, 3.0 + 90j):
            ref = a1_response(reference_params(values), pv, input=inp)[output]
            assert fm.transfer(values, pv) == pytest.approx(ref, rel=1e-9)
        z, _ = fm.zeros_poles(values)
        for x in z.values:  # each zero really nulls the output
            assert abs(fm.transfer(values, x * (1 + 1e-7))) < 1e-4 * abs(
                fm.transfer(values, 2 * x + 1j))
