"""The closed loop with compensation (Loop) and its verdicts, each by a second route.

* B-1 zeros against an independent mpmath expansion of the numerator
  (``tests/reference_zeros.py``);
* ``(RF)_b`` with c1, c3 against the Fig. 2 relating functions combined by hand;
* closed-loop roots against python-control's ``feedback`` of the loop built
  from the exported ``(RF)_b`` and ``control.tf`` units, and against
  ``1 + L = 0`` by linear solves;
* margins against the roots (a gain scaled by the gain margin puts a root on
  the axis) and against a direct search of python-control's frequency
  response; the departure angle against the roots at a tiny gain.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import random_values, worst_relative
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reference_zeros import reference_zeros_B1

from booster_sym import BoosterModel
from booster_sym.feedback.closedloop import closed_loop_poles
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import (
    analyze_loop,
    departure,
    gain_locus,
    mode_poles,
)
from booster_sym.inputs.controller import Actuator, Controller, Rational
from booster_sym.inputs.vehicle import builtin_vehicle

EXAMPLE = builtin_vehicle()
LEAD = Rational((1 / 25.0, 1.0), (1 / 60.0, 1.0))           # c1: unit DC gain
NOTCH = Rational((1 / 900.0, 2 * 0.1 / 30.0, 1.0), (1 / 400.0, 2 * 0.7 / 20.0, 1.0))
LOWPASS = Rational((1.0,), (1 / 625.0, 2 * 0.5 / 25.0, 1.0))


def nozzle(m: BoosterModel) -> Actuator:
    return Actuator("second_order", omega=float(m.constant("omega_n")),
                    zeta=float(m.constant("zeta_n")))


@pytest.mark.parametrize("level", ["simplified", "approximate", "full"])
def test_unit_compensation_gives_the_models_own_zeros(level) -> None:
    m = BoosterModel(EXAMPLE, level)
    z = Loop(m, Controller(S_oc=-0.5)).zeros()
    assert worst_relative(z.values, m.zeros()) <= 1e-10
    if level != "full":
        assert z.expected == 2 * m.n_modes + 3 and z.at_infinity == 0


@settings(max_examples=8, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000), n=st.integers(1, 3),
       w1=st.floats(5.0, 200.0), w3=st.floats(5.0, 200.0))
def test_B1_zeros_against_mpmath(seed, n, w1, w3) -> None:
    """Zeros of B-1 (pencil with realized c1, c3) vs the expanded numerator."""
    values = random_values(np.random.default_rng(seed), n)
    c1 = Rational((1 / (2 * w1), 1.0), (1 / w1, 1.0))
    c3 = Rational((1 / w3**2, 0.4 / w3, 1.0), (1 / (0.7 * w3) ** 2, 1.0 / w3, 1.0))
    m = BoosterModel.from_values(values)
    z = Loop(m, Controller(S_oc=-1.0, c1=c1, c3=c3)).zeros()
    ref = [complex(x) for x in reference_zeros_B1(values, (c1.num, c1.den),
                                                   (c3.num, c3.den))]
    assert len(z.values) == len(ref) == 2 * n + 3 + 1 + 2 == z.expected
    assert worst_relative(z.values, ref) <= 1e-7
    # each zero within its stated error bound of the reference (or 1e-7 rel)
    for v, b in zip(z.values, z.error_bounds, strict=True):
        d = min(abs(v - r) for r in ref)
        assert d <= max(5 * b, 1e-7 * abs(v))


def test_rf_with_compensation_is_the_fig2_sum() -> None:
    m = BoosterModel(EXAMPLE)
    loop = Loop(m, Controller(S_oc=-1.0, c1=LEAD, c3=NOTCH))
    p = np.array([0.3j, 2.0 + 7j, 19j, 60j, -3 + 1j])
    theta = m.relating_function("RF_theta_bar")(p)
    q = [m.relating_function(f"RF_q_{i}")(p) for i in range(1, 4)]
    lig, lrg = m.mode_array("lambda_ig"), m.mode_array("lambda_rg")
    SR = EXAMPLE.SR_rd
    att = theta - sum(li * qi for li, qi in zip(lig, q, strict=True))
    rate = p * (theta - sum(lr * qi for lr, qi in zip(lrg, q, strict=True)))
    want = NOTCH(p) * att + SR * LEAD(p) * rate
    assert np.max(np.abs(loop.rf(p) - want) / np.abs(want)) <= 1e-12


def _control_loop(m: BoosterModel, c: Controller):
    """The open loop from the exported (RF)_b and python-control units."""
    import control

    rf = m.to_control()
    units = [control.tf(list(u.num), list(u.den)) for u in
             (c.c2, c.delay_rational(), c.actuator.rational())]
    return c.S_oc * units[0] * units[1] * units[2] * rf


@pytest.mark.parametrize("S_oc", [-0.5, -2.0])
@pytest.mark.parametrize("c2", [Rational(), LOWPASS, NOTCH])
def test_closed_loop_is_pythons_control_feedback(S_oc, c2) -> None:
    import control

    m = BoosterModel(EXAMPLE)
    c = Controller(S_oc=S_oc, c2=c2, actuator=nozzle(m), delay=0.01, pade_order=2)
    ours = Loop(m, c).closed_loop_poles()
    theirs = control.feedback(_control_loop(m, c), 1).poles()
    assert len(ours) == len(theirs)
    assert worst_relative(ours, theirs) <= 1e-6


def test_closed_loop_roots_solve_one_plus_L(rng) -> None:
    values = random_values(rng, 2)
    m = BoosterModel.from_values(values, "full")
    for act in (Actuator(), Actuator("lag", tau=0.03)):
        loop = Loop(m, Controller(S_oc=-0.8, c1=LEAD, c2=LOWPASS, c3=NOTCH,
                                  actuator=act))
        for r in loop.closed_loop_poles():
            L = loop.open_loop(r)
            assert abs(1 + L) <= 1e-7 * (1 + abs(L))


def test_the_old_closedloop_api_is_the_same_pencil() -> None:
    m = BoosterModel(EXAMPLE)
    ours = Loop(m, Controller(S_oc=-0.5, actuator=nozzle(m))).closed_loop_poles()
    assert worst_relative(ours, closed_loop_poles(m, -0.5, actuator="nozzle")) <= 1e-10
    default = Loop(m, Controller(S_oc=-0.5)).closed_loop_poles()
    assert worst_relative(default, closed_loop_poles(m, -0.5)) <= 1e-10


def test_vehicle_actuator_is_the_levels_PF_n() -> None:
    """(PF)_n per level: Fig. 2's loaded nozzle, the printed quadratic, A1-9."""
    p = np.array([5j, 40j, 1 + 70j])
    for level in ("simplified", "approximate"):
        m = BoosterModel(EXAMPLE, level)
        loop = Loop(m, Controller(S_oc=-1.0))
        assert np.allclose(loop.actuator(p), m.relating_function("PF_n")(p),
                           rtol=1e-12)
    approx = Loop(BoosterModel(EXAMPLE, "approximate"), Controller(S_oc=-1.0))
    wn, zn = EXAMPLE.omega_n, EXAMPLE.zeta_n
    assert np.allclose(approx.actuator(p), 1 / (1 + 2 * zn * p / wn + p**2 / wn**2))
    full = Loop(BoosterModel(EXAMPLE, "full"), Controller(S_oc=-1.0))
    direct = BoosterModel(EXAMPLE, "full", input="delta_a")(p)
    assert np.allclose(full.open_loop(p), -1.0 * direct, rtol=1e-12)


def test_SR_rd_of_the_controller_replaces_the_vehicles() -> None:
    m = BoosterModel(EXAMPLE)
    loop = Loop(m, Controller(S_oc=-1.0, SR_rd=0.1))
    values = m.values()
    values["SR_rd"] = 0.1
    other = BoosterModel.from_values(values)
    assert worst_relative(loop.zeros().values, other.zeros()) <= 1e-12


# ----------------------------------------------------------------------
# verdicts


def _loop(level="simplified", S_oc=-0.5, **kw) -> Loop:
    m = BoosterModel(EXAMPLE, level)
    kw.setdefault("actuator", nozzle(m))
    return Loop(m, Controller(S_oc=S_oc, **kw))


@pytest.mark.parametrize("S_oc", [-0.5, -2.0])
@pytest.mark.parametrize("level", ["simplified", "full"])
def test_gain_margins_put_a_root_on_the_axis(S_oc, level) -> None:
    loop = _loop(level, S_oc)
    a = analyze_loop(loop)
    checks = [(v.gain_margin_db, v.phase_crossover) for v in a["modes"]]
    checks.append((a["rigid"].gain_margin_db, a["rigid"].phase_crossover))
    checks = [(g, w) for g, w in checks if g is not None]
    assert checks
    for g, w in checks:
        roots = loop.closed_loop_poles(S_oc * 10 ** (g / 20))
        assert np.min(np.abs(roots - 1j * w)) <= 1e-6 * w


def _direct_search(loop: Loop, lo: float, hi: float):
    """|L| = 1 crossings and the peak on a fine uniform grid (python-control)."""

    G = _control_loop(loop.model, loop.controller)
    w = np.linspace(lo, hi, 200_001)[1:]
    h = np.asarray(G(1j * w))
    peak = float(np.max(np.abs(h)))
    i = np.nonzero(np.diff(np.sign(np.abs(h) - 1)))[0]
    pms = [abs(math.remainder(180 + math.degrees(np.angle(h[k])), 360)) for k in i]
    return peak, pms


@pytest.mark.parametrize("S_oc", [-0.5, -2.0])
def test_mode_verdicts_against_a_direct_search(S_oc) -> None:
    loop = _loop("simplified", S_oc)
    a = analyze_loop(loop)
    for v in a["modes"]:
        peak, pms = _direct_search(loop, *v.band)
        assert math.isclose(20 * math.log10(peak), v.peak_gain_db, abs_tol=0.05)
        assert v.stabilization == ("gain" if peak < 1 else "phase")
        if v.stabilization == "phase":
            assert len(pms) == len(v.unit_crossings)
            assert abs(min(pms) - abs(v.phase_margin_deg)) <= 0.5
            # negative exactly where the mode's closed-loop pole is unstable
            assert (v.phase_margin_deg < 0) == (v.closed_loop_pole.real > 0)
    rigid = a["rigid"]
    _, pms = _direct_search(loop, 1e-3, rigid.band[1])
    assert abs(pms[-1] - abs(rigid.phase_margin_deg)) <= 0.5


def test_stability_agrees_with_the_nyquist_count() -> None:
    for level in ("simplified", "full"):
        for S in (-0.3, -0.5, -2.0, 0.5):
            a = analyze_loop(_loop(level, S))
            ny = a["nyquist"]
            Z = int(np.sum(a["closed_loop_poles"].real > 0))
            assert ny.converged and ny.closed_loop_rhp_roots == Z
            assert a["stable"] == (Z == 0)


def test_departure_angle_against_the_roots_at_a_tiny_gain() -> None:
    loop = _loop("simplified", -0.5, c2=LOWPASS)
    eps = 1e-6
    roots = loop.closed_loop_poles(-0.5 * eps)
    for p in mode_poles(loop):
        r, req, dep = departure(loop, complex(p))
        moved = roots[np.argmin(np.abs(roots - p))] - p
        assert abs(math.remainder(math.degrees(np.angle(moved)) - dep, 360)) <= 0.5
        # moved ~ -eps r c2(p): the residue is that of the whole loop
        want = -eps * r * complex(LOWPASS(p))
        assert abs(moved - want) <= 1e-3 * abs(want)
        # a c2 with exactly the required phase sends the root straight left
        assert abs(math.remainder(dep - (180.0 - req + math.degrees(
            np.angle(complex(LOWPASS(p))))), 360)) <= 1e-6


def test_gain_locus_starts_at_the_open_loop_poles() -> None:
    loop = _loop("simplified", -0.5)
    gains, branches = gain_locus(loop, -1.0, 0.0, points=21)
    assert gains[0] == -1.0 and gains[-1] == 0.0 and np.all(np.diff(gains) > 0)
    end = branches[-1][np.isfinite(branches[-1])]
    assert worst_relative(end[np.abs(end) > 1e-3],
                          [x for x in loop.open_loop_poles() if abs(x) > 1e-3]) <= 1e-6
    for j, g in enumerate(gains[::7]):
        k = list(gains).index(g)
        assert worst_relative(branches[k], loop.closed_loop_poles(g)) <= 1e-9
        del j


def test_successive_factorization_with_compensation() -> None:
    """Equation Summary B-1, one mode at a time, with the locus machinery.

    The rigid body starts from the u + v + 3 roots of (1 + p^2/omega_z0^2)
    (N3 D1 + SR p N1 D3) (numpy on the product, a second route); each step's
    B_j has the roots of its own rate path N3 D1 + SR (lambda_rg/lambda_ig) p
    N1 D3 (B1-2b); the last step ends on the B-1 zeros of the mpmath
    expansion; K_j is that of Summary 1 (B1-2c).
    """
    from booster_sym.numeric.locus import successive_locus

    m = BoosterModel(EXAMPLE)
    c1, c3 = LEAD, NOTCH
    steps = successive_locus(m, compensation=(c1, c3))
    plain = successive_locus(m)
    SR = EXAMPLE.SR_rd
    f = m.fig2()
    rigid = np.polymul([1 / f.omega_z0_sq, 0.0, 1.0],
                       np.polyadd(np.polymul(c3.num, c1.den),
                                  np.polymul([SR, 0.0], np.polymul(c1.num, c3.den))))
    first = steps[0].poles[:-2]
    assert worst_relative(first, np.roots(rigid)) <= 1e-9
    for s, s0 in zip(steps, plain, strict=True):
        assert s.K == pytest.approx(s0.K, rel=1e-12)
        j = s.mode
        lam_rg = float(m.mode_array("lambda_rg")[j - 1])
        lam_ig = float(m.mode_array("lambda_ig")[j - 1])
        path = np.polyadd(np.polymul(c3.num, c1.den), (lam_rg / lam_ig) * np.polymul(
            [SR, 0.0], np.polymul(c1.num, c3.den)))
        bz = s.open_loop_zeros
        for r in np.roots(path):
            assert np.min(np.abs(bz - r)) <= 1e-9 * abs(r)
    ref = [complex(x) for x in reference_zeros_B1(m.values(), (c1.num, c1.den),
                                                  (c3.num, c3.den))]
    assert worst_relative(steps[-1].zeros, ref) <= 1e-9


@pytest.mark.parametrize("what", ["loop", "closed_loop", "rf"])
@pytest.mark.parametrize("level", ["simplified", "full"])
def test_zpk_exports_evaluate_as_the_loop(what, level) -> None:
    """The exported zero-pole-gain models equal the linear-solve responses."""
    m = BoosterModel(EXAMPLE, level)
    loop = Loop(m, Controller(S_oc=-0.5, c2=LOWPASS, c1=LEAD))
    z = loop.zpk(what)
    p = 1j * np.array([0.7, 5.0, 19.0, 47.0, 130.0])
    if what == "loop":
        want = loop.open_loop(p)
    elif what == "rf":
        want = loop.rf(p)
    else:
        want = -0.5 * LOWPASS(p) * loop.actuator(p) / (1 + loop.open_loop(p))
    got = z(p)
    assert np.max(np.abs(got - want) / np.abs(want)) <= 1e-7
    if what == "rf" and level == "simplified":  # 2n + 4 zeros, 2n + 3 poles
        assert not z.is_proper
        with pytest.raises(ValueError, match="improper"):
            loop.to_state_space("rf")
    else:
        ss = loop.to_state_space(what)
        h = np.array([complex(ss(x)) for x in p])  # python-control's evaluation
        assert np.max(np.abs(h - want) / np.abs(want)) <= 1e-5


@pytest.mark.parametrize("t", [0, 40, 72, 110, 150])
def test_greensite_autopilot_stabilizes_the_shipped_vehicles(t) -> None:
    """With the source's (non-minimum-phase) bending filter the published
    baseline stabilizes Greensite's vehicle at every shipped time, the first
    mode phase-stabilized (derivations/greensite_loop.md), at the simplified
    and the full level; the verdict is the roots' and Nyquist agrees."""
    from booster_sym.inputs.greensite import autopilot_controller, bending_filter

    f = bending_filter(t)
    assert np.all(f.zeros().real > 0) and np.all(f.poles().real < 0)
    assert f.dc_gain() == pytest.approx(1.0)
    v = builtin_vehicle(f"greensite_t{t:03d}")
    for level in ("simplified", "full"):
        a = analyze_loop(Loop(BoosterModel(v, level), autopilot_controller(t)))
        assert a["stable"] and a["nyquist"].stable
        (mode,) = a["modes"]
        assert mode.stabilization == "phase" and mode.phase_margin_deg > 30


def test_nozzle_coupling_destabilizes_the_examples_second_mode() -> None:
    """The built-in example's full A-1 closed through its own (PF)_n (A1-9,
    nozzle-bending coupling included) is unstable at every S_oc tried: the
    aerodynamic rigid-body divergence at low gain, mode 2 from S_oc = -0.6 on,
    while the printed quadratic (PF)_n, or A-1 with the nozzle-coupling
    assumption, is stable at S_oc = -1: the third assumption hides it
    (README, "Closing the loop")."""
    full = BoosterModel(EXAMPLE, "full")
    for S in np.linspace(-2.0, -0.2, 10):
        a = analyze_loop(Loop(full, Controller(S_oc=S)))
        assert not a["stable"]
        assert (a["modes"][1].closed_loop_pole.real > 0) == (S <= -0.59)
    assert np.all(Loop(full, Controller(S_oc=-1.0, actuator=nozzle(full)))
                  .closed_loop_poles().real < 0)
    assumed = full.with_level("full", assumptions=("nozzle-coupling",))
    assert np.all(Loop(assumed, Controller(S_oc=-1.0)).closed_loop_poles().real < 0)


def test_arrival_angles_against_the_roots_at_a_large_gain() -> None:
    """At a gain 1e7 times S_oc the roots near each simple upper zero lie in
    the direction of its arrival angle (the roots themselves: a second route)."""
    from booster_sym.feedback.verdicts import arrival

    loop = _loop("simplified", -0.5, c2=LOWPASS)
    roots = loop.closed_loop_poles(-0.5 * 1e7)
    for z in loop.open_loop_zeros():
        if z.imag <= 0:
            continue
        near = roots[np.argmin(np.abs(roots - z))]
        seen = math.degrees(np.angle(near - z))
        assert abs(math.remainder(seen - arrival(loop, complex(z)), 360)) <= 1.0


EDGE_FILES = ["S_theta_I_E_zero", "S_theta_zero", "abar_zero", "abar_zero_two_modes",
              "nozzle_c2_zero", "zeta_zero", "rigid_no_modes", "SR_rd_zero",
              "I_E_zero", "coincident_modes", "S_q_zero"]


@pytest.mark.parametrize("name", EDGE_FILES)
def test_the_loop_answers_at_the_boundaries(name) -> None:
    """Exact boundaries of tests/data/hostile: strict JSON, and the verdict is
    the closed-loop roots' (checked against them independently)."""
    import json
    import warnings
    from pathlib import Path

    from booster_sym.inputs.vehicle import load_vehicle
    from booster_sym.output.loop_report import loop_json

    path = Path(__file__).resolve().parents[1] / "data" / "hostile" / f"{name}.toml"
    if not path.exists():
        pytest.skip(f"{path} not present")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        v = load_vehicle(path)
        for level in ("simplified", "full"):
            loop = Loop(BoosterModel(v, level), Controller(S_oc=-0.5))
            doc = loop_json(loop)
            json.dumps(doc, allow_nan=False)
            roots = loop.closed_loop_poles()
            assert doc["stable"] == bool(np.all(roots.real < -1e-9 * max(
                1.0, float(np.max(np.abs(roots), initial=1.0)))))
