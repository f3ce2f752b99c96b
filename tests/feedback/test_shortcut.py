"""The effective-slope shortcut (feedback.shortcut) against the exact Eq. B-1.

* the identities of the derivation: ``c_r``, the bracket, the effective slopes
  at each mode's matching point, a one-mode ``(RF)_b`` exact at its resonance;
* the exact cases, zeros and closed-loop roots to 1e-9 against B-1
  (:class:`booster_sym.feedback.loop.Loop`): ``c1 = c3``, gyros sensing equal slopes,
  ``SR_rd = 0``, with the leftover roots explained;
* the claims of ``derivations/effective_slopes.md``: where the shortcut holds
  (corners above the modes) and where it fails (a lag near 1/SR_rd and the
  rigid-body band, a low first mode, a low pass at a mode).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from helpers import random_values

from booster_sym import BoosterModel
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.shortcut import (
    effective_slopes,
    loop_errors,
    match_points,
    rate_ratio,
    rigid_compensation,
    shortcut_error,
    shortcut_loop,
    slope_bracket,
)
from booster_sym.inputs.controller import Controller, Rational
from booster_sym.inputs.vehicle import builtin_vehicle
from derivations.effective_slopes import (
    FAMILIES,
    corners,
    lag,
    lead,
    lowpass,
    notch,
    random_vehicle,
    s_oc,
)

EXAMPLE = BoosterModel(builtin_vehicle())
UNIT = Rational()
LEAD = lead(30.0)
NOTCH = notch(48.0)
LP = lowpass(25.0, 0.5)
POINTS = np.array([0.3j, 2.0 + 7j, 19j, 60j, -3 + 1j, 150j])


def _loop(model: BoosterModel, c1: Rational, c3: Rational, **kw) -> Loop:
    return Loop(model, Controller(S_oc=s_oc(model), c1=c1, c3=c3, **kw))


def _same_set(a, b, rtol: float) -> bool:
    a, b = np.sort_complex(np.asarray(a)), np.sort_complex(np.asarray(b))
    return len(a) == len(b) and bool(np.all(np.abs(a - b) <= rtol * np.maximum(
        np.abs(b), 1.0)))


# ----------------------------------------------------------------------
# the derivation's identities


@pytest.mark.parametrize("c1, c3", [(LEAD, UNIT), (UNIT, NOTCH), (LEAD, LP)])
def test_rigid_compensation(c1, c3) -> None:
    SR = 0.28
    c_r = rigid_compensation(c1, c3, SR)
    assert math.isclose(c_r.dc_gain(), 1.0, rel_tol=1e-14)
    assert c_r.order == c1.order + c3.order + 1
    want = (c3(POINTS) + SR * POINTS * c1(POINTS)) / (1 + SR * POINTS)
    assert np.allclose(c_r(POINTS), want, rtol=1e-12, atol=0)
    assert rigid_compensation(c1, c3, 0.0) is c3
    # the same function written twice: c_r is c3 itself, nothing cancelled
    twice = Rational(tuple(2 * np.asarray(LP.num)), tuple(2 * np.asarray(LP.den)))
    assert rigid_compensation(LP, twice, SR) is twice


def test_bracket_and_rate_ratio() -> None:
    SR, lig, lrg = 0.28, -0.12, 0.08
    c_r = rigid_compensation(LEAD, NOTCH, SR)
    direct = (NOTCH(POINTS) * lig + SR * POINTS * LEAD(POINTS) * lrg) / c_r(POINTS)
    b = slope_bracket(LEAD, NOTCH, SR, lig, lrg, POINTS)
    assert np.allclose(b, direct, rtol=1e-12, atol=0)
    assert np.allclose(rate_ratio(LEAD, NOTCH, SR, POINTS), LEAD(POINTS) / c_r(POINTS),
                       rtol=1e-12)
    # the Eq. 1-1 bracket plus (lrg - lig)(1 - r) SR p/(SR p + r), r = c3/c1
    r = NOTCH(POINTS) / LEAD(POINTS)
    extra = (lrg - lig) * (1 - r) * SR * POINTS / (SR * POINTS + r)
    assert np.allclose(b, lig + SR * POINTS * lrg + extra, rtol=1e-12, atol=0)
    # c1 = c3: the Eq. 1-1 bracket itself, rho = 1
    assert np.all(rate_ratio(LP, LP, SR, POINTS) == 1)
    assert np.allclose(slope_bracket(LP, LP, SR, lig, lrg, POINTS),
                       lig + SR * POINTS * lrg, rtol=1e-15)


@pytest.mark.parametrize("at", ["resonance", "pole"])
@pytest.mark.parametrize("c1, c3", [(LEAD, UNIT), (UNIT, NOTCH), (LEAD, LP)])
def test_effective_slopes_match_the_bracket_at_each_mode(at, c1, c3, rng) -> None:
    for model in (EXAMPLE, BoosterModel.from_values(random_values(rng, 3))):
        SR = float(model.constant("SR_rd"))
        s = match_points(model, at)
        lig_e, lrg_e = effective_slopes(model, c1, c3, at=at)
        lig, lrg = model.mode_array("lambda_ig"), model.mode_array("lambda_rg")
        for i in range(model.n_modes):
            b = slope_bracket(c1, c3, SR, lig[i], lrg[i], s[i])
            assert abs(lig_e[i] + SR * s[i] * lrg_e[i] - b) <= 1e-12 * abs(b)
        if at == "resonance":
            f = model.fig2(warn=False)
            assert np.allclose(s.imag, [M.resonance for M in f.modes], rtol=1e-14)
            assert np.all(s.real == 0)
            # the brief's form: Re and Im/(SR w) of the bracket
            b = np.array([slope_bracket(c1, c3, SR, lig[i], lrg[i], s[i])
                          for i in range(model.n_modes)])
            assert np.allclose(lig_e, b.real, rtol=1e-12)
            assert np.allclose(lrg_e, b.imag / (SR * s.imag), rtol=1e-12)
        else:
            assert np.allclose(s, model.poles()[2::2].real
                               + 1j * np.abs(model.poles()[2::2].imag), rtol=1e-14)


def test_one_mode_relating_function_is_exact_at_the_resonance(rng) -> None:
    values = random_values(rng, 1)
    values["lambda_rg_1"] = values["lambda_ig_1"] + 0.3    # gyros far apart
    model = BoosterModel.from_values(values)
    loop = _loop(model, LEAD, NOTCH)
    sl = shortcut_loop(loop)
    c_r = rigid_compensation(LEAD, NOTCH, loop.SR_rd)
    w1 = float(match_points(model)[0].imag)
    exact, short = loop.rf(1j * w1), c_r(1j * w1) * sl.rf(1j * w1)
    assert abs(short - exact) <= 1e-10 * abs(exact)
    # and only there: a tenth below the resonance the two differ
    p = 0.9j * w1
    assert abs(c_r(p) * sl.rf(p) - loop.rf(p)) > 1e-4 * abs(loop.rf(p))


def test_shortcut_loop_is_the_effective_slope_vehicle_with_c_r_in_c2() -> None:
    ctrl = Controller(S_oc=-0.5, c1=LEAD, c2=LP, c3=NOTCH, delay=0.01, pade_order=2)
    loop = Loop(EXAMPLE, ctrl)
    sl = shortcut_loop(loop)
    assert sl.c1.is_unity and sl.c3.is_unity
    assert sl.S_oc == loop.S_oc and sl.model.level == loop.model.level
    assert sl.controller.delay == ctrl.delay and loop.controller is ctrl
    c_r = rigid_compensation(LEAD, NOTCH, loop.SR_rd)
    assert np.allclose(sl.controller.c2(POINTS), LP(POINTS) * c_r(POINTS), rtol=1e-12)
    lig, lrg = effective_slopes(EXAMPLE, LEAD, NOTCH)
    assert np.array_equal(sl.model.mode_array("lambda_ig"), lig)
    assert np.array_equal(sl.model.mode_array("lambda_rg"), lrg)
    untouched = ("omega", "zeta", "phi_g", "lambda_g")
    for k in untouched:
        assert np.array_equal(sl.model.mode_array(k), EXAMPLE.mode_array(k))
    # the open loop of the shortcut is that of Eq. 1-1 with c_r in series
    want = loop.S_oc * ctrl.forward()(POINTS) * c_r(POINTS) * loop.actuator(POINTS) \
        * BoosterModel.from_values(sl.model.values())(POINTS)
    assert np.allclose(sl.open_loop(POINTS), want, rtol=1e-10)


# ----------------------------------------------------------------------
# the exact cases


def _assert_exact(e, tol: float = 1e-9) -> None:
    assert e.max_zero_error <= tol, e.max_zero_error
    assert e.max_root_error <= tol, e.max_root_error
    assert len(e.zero_errors) > 0 and len(e.root_errors) > 0


@pytest.mark.parametrize("c", [LEAD, NOTCH, LP])
def test_exact_when_c1_equals_c3(c, rng) -> None:
    for model in (EXAMPLE, BoosterModel.from_values(random_values(rng, 2))):
        e = shortcut_error(_loop(model, c, c), verdicts=False)
        _assert_exact(e)
        assert np.array_equal(e.lambda_ig_eff, model.mode_array("lambda_ig"))
        assert np.array_equal(e.lambda_rg_eff, model.mode_array("lambda_rg"))
        # B-1 realizes c twice: the poles of c are decoupling zeros of B-1 and
        # fixed roots of the exact closed loop; the shortcut has neither
        assert _same_set(e.zeros_unmatched_exact, c.poles(), 1e-9)
        assert _same_set(e.roots_unmatched_exact, c.poles(), 1e-9)
        assert len(e.zeros_unmatched_shortcut) == len(e.roots_unmatched_shortcut) == 0


def test_exact_when_c1_equals_c3_at_the_full_level() -> None:
    e = shortcut_error(_loop(EXAMPLE.with_level("full"), LP, LP), verdicts=False)
    _assert_exact(e)


def test_exact_when_the_gyros_sense_equal_slopes(rng) -> None:
    values = random_values(rng, 3)
    for i in range(1, 4):
        values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
    model = BoosterModel.from_values(values)
    e = shortcut_error(_loop(model, LEAD, NOTCH), verdicts=False)
    _assert_exact(e)
    # the rate-gyro factor (1 + SR p) of the vehicle cancels c_r's pole exactly
    pole = -1 / float(model.constant("SR_rd"))
    assert _same_set(e.zeros_unmatched_shortcut, [pole], 1e-9)
    assert _same_set(e.roots_unmatched_shortcut, [pole], 1e-9)


def test_exact_without_rate_damping(rng) -> None:
    model = BoosterModel.from_values(random_values(rng, 2))
    loop = _loop(model, LEAD, NOTCH, SR_rd=0.0)
    assert loop.SR_rd == 0.0
    e = shortcut_error(loop, verdicts=False)
    _assert_exact(e)
    assert np.array_equal(e.lambda_ig_eff, model.mode_array("lambda_ig"))
    assert rigid_compensation(LEAD, NOTCH, 0.0) is NOTCH
    # c1 is unobservable in B-1 (SR_rd c1 = 0): its poles are left over
    assert _same_set(e.zeros_unmatched_exact, LEAD.poles(), 1e-9)
    # lambda_rg_eff is the limit SR_rd -> 0 (it does not enter the loop)
    _, lrg0 = effective_slopes(model, LEAD, NOTCH, SR_rd=0.0)
    _, lrg_small = effective_slopes(model, LEAD, NOTCH, SR_rd=1e-10)
    assert np.allclose(lrg0, lrg_small, rtol=1e-6)


def test_no_shortcut_where_c_r_vanishes_at_a_resonance() -> None:
    """``c3(j w_2) = -j SR w_2``: a low pass at w_2 with zeta = 1/(2 SR w_2)."""
    SR = float(EXAMPLE.constant("SR_rd"))
    w2 = float(match_points(EXAMPLE)[1].imag)
    c3 = lowpass(w2, 1 / (2 * SR * w2))
    assert abs(rigid_compensation(UNIT, c3, SR)(1j * w2)) <= 1e-12
    lig, lrg = effective_slopes(EXAMPLE, UNIT, c3)
    assert np.isnan(lig[1]) and np.isnan(lrg[1])
    assert np.all(np.isfinite(lig[[0, 2]])) and np.all(np.isfinite(lrg[[0, 2]]))
    with pytest.raises(ValueError, match="mode\\(s\\) \\[2\\]"):
        shortcut_loop(_loop(EXAMPLE, UNIT, c3))
    # mode 1's gyros sense the same slope: c_r = 0 at its resonance is harmless
    w1 = float(match_points(EXAMPLE)[0].imag)
    c3 = lowpass(w1, 1 / (2 * SR * w1))
    lig, lrg = effective_slopes(EXAMPLE, UNIT, c3)
    assert lig[0] == lrg[0] == EXAMPLE.mode_array("lambda_ig")[0]


def test_pole_matching_gives_exact_departure_angles() -> None:
    loop = _loop(EXAMPLE, *FAMILIES["c3 low pass z=0.3"](40.0))
    at_pole = shortcut_error(loop, at="pole")
    at_res = shortcut_error(loop, at="resonance")
    dep_pole = [abs(d["departure_deg"]) for d in at_pole.verdict_differences()]
    dep_res = [abs(d["departure_deg"]) for d in at_res.verdict_differences()]
    assert max(dep_pole) <= 1e-9
    assert 1e-3 <= max(dep_res) <= 1.0      # the resonance rule: close, not exact
    assert at_pole.same_verdicts and at_res.same_verdicts


# ----------------------------------------------------------------------
# the write-up's claims


@pytest.fixture(scope="module")
def hard_vehicles() -> list[BoosterModel]:
    """The write-up's random vehicles of seeds 3 (two modes) and 7 (three)."""
    return [random_vehicle(3, 2), random_vehicle(7, 3)]


@pytest.mark.parametrize("family", ["c1 lead x4", "c1 lag x4", "c3 low pass z=0.3",
                                    "c3 notch", "c1 lead + c3 low pass"])
def test_holds_with_every_corner_above_the_modes(family, hard_vehicles) -> None:
    """Corners at 2 and 6 times the top resonance: roots within 1 %, verdicts kept."""
    for model in (EXAMPLE, *hard_vehicles):
        top = float(np.max(np.abs(match_points(model))))
        for k in (2.0, 6.0):
            e = shortcut_error(_loop(model, *FAMILIES[family](k * top)))
            assert e.max_root_error < 1e-2
            assert e.max_bending_root_error < 1e-3
            assert e.same_verdicts
            db, deg = e.max_margin_error()
            assert db < 0.2 and deg < 0.2


def test_c1_close_to_c3_stays_close() -> None:
    """Both low passes, c1's corner 5 % above c3's, at the first mode."""
    w1 = float(match_points(EXAMPLE)[0].imag)
    e = shortcut_error(_loop(EXAMPLE, lowpass(1.05 * w1, 0.7), lowpass(w1, 0.7)))
    assert e.max_root_error < 5e-3 and e.max_vehicle_zero_error < 5e-3


def test_fails_for_a_lag_near_one_over_SR(hard_vehicles) -> None:
    """A rate-path lag whose pole is near 1/SR_rd: the compensation root errs."""
    e = shortcut_error(_loop(EXAMPLE, lag(8.85), UNIT))
    assert e.max_root_error > 0.02
    assert e.max_bending_root_error < 1e-3            # the bending roots do not
    # the low first mode of seed 7 (10.6 rad/s): a quarter off
    e7 = shortcut_error(_loop(hard_vehicles[1], lag(8.7), UNIT))
    assert e7.max_root_error > 0.15
    # and it is the gyros' different slopes that do it
    values = hard_vehicles[1].values()
    for i in range(1, 4):
        values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
    same = BoosterModel.from_values(values)
    assert shortcut_error(_loop(same, lag(8.7), UNIT), verdicts=False
                          ).max_root_error <= 1e-9


def test_fails_for_the_margins_of_a_low_first_mode(hard_vehicles) -> None:
    """Seed 7 (w_1 = 10.6 rad/s), a c3 low pass (zeta 0.3) just above w_1."""
    model = hard_vehicles[1]
    wc = corners(model, 25)[8]                       # the sweep's 11.68 rad/s
    e = shortcut_error(_loop(model, UNIT, lowpass(wc, 0.3)))
    db, deg = e.max_margin_error()
    assert deg > 5.0 and db > 3.0 and e.max_root_error > 0.05
    assert e.same_verdicts           # the kinds and the stability survive
    assert e.max_return_difference_error > 0.1      # and the check says so


def test_a_bending_zero_changes_half_plane_for_a_low_pass_at_a_mode() -> None:
    """The example, c3 low pass (zeta 0.3) at 50 rad/s, by mode 2 (48 rad/s)."""
    e = shortcut_error(_loop(EXAMPLE, UNIT, lowpass(50.0, 0.3)))
    veh = ~e.zero_from_c_r
    flips = veh & (e.zeros_exact.real * e.zeros_shortcut.real < 0)
    assert np.any(flips)
    z = e.zeros_exact[flips]
    assert np.all(np.abs(np.abs(z.imag) - 55.0) < 2.0) and np.all(z.real > 0)
    assert e.max_vehicle_zero_error > 0.05       # the tail-wags-dog zero, 130 rad/s
    assert e.max_root_error < 1e-2 and e.same_verdicts


def test_loop_errors_agree_with_shortcut_error() -> None:
    loop = _loop(EXAMPLE, LEAD, NOTCH)
    e = shortcut_error(loop)
    rel, rd, w = loop_errors(loop)     # on the shortcut's grid: a subset
    assert rel <= e.max_loop_error * (1 + 1e-12)
    assert rd <= e.max_return_difference_error * (1 + 1e-12)
    assert rd >= 0.9 * e.max_return_difference_error and w > 0
    assert e.max_root_error <= 5.5 * rd
    grid = np.geomspace(0.1, 1000.0, 50)
    rel50, rd50, w50 = loop_errors(loop, omega=grid)
    assert 0 <= rd50 and w50 in grid


def test_the_input_loop_is_left_alone() -> None:
    ctrl = Controller(S_oc=-0.5, c1=LEAD, c3=NOTCH)
    loop = Loop(EXAMPLE, ctrl)
    before = loop.zeros().values.copy()
    shortcut_error(loop, verdicts=False)
    assert "zeros" not in vars(loop)
    assert loop.controller is ctrl and np.array_equal(loop.zeros().values, before)
    assert dataclasses.replace(ctrl) == ctrl
