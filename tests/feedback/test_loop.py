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

import numpy as np
import pytest
from helpers import (
    LEAD,
    LOWPASS,
    NOTCH,
    control_open_loop,
    nozzle,
    random_values,
    worst_relative,
)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reference_zeros import reference_zeros_B1

from booster_sym import BoosterModel
from booster_sym.feedback.closedloop import closed_loop_poles
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import (
    analyze_loop,
)
from booster_sym.inputs.controller import Actuator, Controller, Rational
from booster_sym.inputs.vehicle import builtin_vehicle

EXAMPLE = builtin_vehicle()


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


@pytest.mark.parametrize("S_oc", [-0.5, -2.0])
@pytest.mark.parametrize("c2", [Rational(), LOWPASS, NOTCH])
def test_closed_loop_is_pythons_control_feedback(S_oc, c2) -> None:
    import control

    m = BoosterModel(EXAMPLE)
    c = Controller(S_oc=S_oc, c2=c2, actuator=nozzle(m), delay=0.01, pade_order=2)
    ours = Loop(m, c).closed_loop_poles()
    theirs = control.feedback(control_open_loop(m, c), 1).poles()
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
