"""The c2 design helper: proposals verified from scratch, failures reported.

Every claim about a proposal is recomputed here on a new Loop built from the
proposed Rational alone (closed-loop roots, analyze_loop, the rigid-body phase
margin against c2 = 1), not read from the design's own record.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from booster_sym import BoosterModel
from booster_sym.feedback.c2design import (
    HF_GAIN_DB,
    check_design,
    design_c2,
    family_rational,
    requirements,
)
from booster_sym.feedback.compensation import fig6_c2, situation_loop
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop, mode_poles
from booster_sym.inputs.controller import Controller, Rational
from booster_sym.inputs.vehicle import builtin_vehicle

EXAMPLE = builtin_vehicle()


def _example_loop(c2: Rational | None = None) -> Loop:
    return Loop(BoosterModel(EXAMPLE),
                Controller(S_oc=-0.5, c2=Rational() if c2 is None else c2))


def _independent_check(loop: Loop, c2: Rational, pm=30.0, gm=6.0, limit=5.0):
    """Rebuild the loop with c2 and test every requirement directly."""
    import dataclasses

    new = Loop(loop.model, dataclasses.replace(loop.controller, c2=c2,
                                               SR_rd=None))
    base = Loop(loop.model, dataclasses.replace(loop.controller, c2=Rational(),
                                                SR_rd=None))
    roots = new.closed_loop_poles()
    assert np.all(roots.real < 0), roots[roots.real >= 0]
    # 1 + L = 0 at the roots: they are the loop's own
    for r in roots[np.argsort(-roots.real)][:4]:
        L = new.open_loop(r)
        assert abs(1 + L) <= 1e-6 * (1 + abs(L))
    a, a0 = analyze_loop(new, gm, pm), analyze_loop(base, gm, pm)
    assert a["stable"]
    poles = mode_poles(new)
    for v in a["modes"]:
        if v.stabilization == "gain":
            assert v.attenuation_db >= gm
        else:
            assert v.phase_margin_deg >= pm
            # the closed-loop bending root nearest the pole, from the roots
            near = roots[np.argmin(np.abs(roots - poles[v.mode - 1]))]
            assert near.real < poles[v.mode - 1].real
    change = a["rigid"].phase_margin_deg - a0["rigid"].phase_margin_deg
    assert abs(change) <= limit
    assert c2.dc_gain() == pytest.approx(1.0, abs=1e-12)
    w = np.geomspace(a["modes"][-1].band[1], 1e4 * a["modes"][-1].band[1], 400)
    assert 20 * np.log10(np.max(np.abs(c2(1j * w)))) <= HF_GAIN_DB + 1e-9
    return change


@pytest.fixture(scope="module")
def example_design():
    return design_c2(_example_loop())


def test_example_design_meets_the_requirements(example_design) -> None:
    d = example_design
    assert d.met, d.summary()
    assert d.reasons == ()
    change = _independent_check(_example_loop(), d.c2)
    assert change == pytest.approx(d.rigid_phase_margin_change_deg, abs=1e-9)
    # the recorded analysis is the recomputed one
    a = analyze_loop(_example_loop(d.c2))
    assert [v.stabilization for v in a["modes"]] == \
        [v.stabilization for v in d.analysis["modes"]]
    assert "MET" in d.summary()


def test_example_design_improves_the_weakest_mode(example_design) -> None:
    """c2 = 1 meets the requirements barely (mode 2: 6.7 dB); the proposal
    raises the worst mode's margin relative to its requirement."""
    base = analyze_loop(_example_loop())
    new = example_design.analysis

    def worst(a):
        rel = []
        for v in a["modes"]:
            rel.append(v.attenuation_db / 6.0 if v.stabilization == "gain"
                       else v.phase_margin_deg / 30.0)
        return min(rel)

    assert worst(new) > worst(base) + 0.5


def test_fig6_c_is_stabilized() -> None:
    """Fig. 6(c): case 2 without compensation, unstable; the helper finds c2."""
    loop = situation_loop("c")
    assert not analyze_loop(loop)["stable"]
    d = design_c2(loop)
    assert d.met, d.summary()
    _independent_check(loop, d.c2)
    # the paper's procedure: the mode asked for about -154 deg of c2 phase
    (r,) = d.requirements
    assert r.stabilization == "phase" and -180 < r.required_c2_phase_deg < -90


def test_the_papers_low_pass_is_not_trusted() -> None:
    """Fig. 6(d)'s low pass supplies the phase but costs the rigid body 12 deg:
    the check says so rather than reporting success."""
    met, reasons, a, change = check_design(situation_loop("c"), fig6_c2())
    assert not met and change < -5
    assert any("rigid-body phase margin changes" in r for r in reasons)


def test_impossible_margins_are_reported_not_met() -> None:
    d = design_c2(_example_loop(), phase_margin_deg=179.0, gain_margin_db=60.0,
                  families=("none", "notch", "notch*notch"))
    assert not d.met
    assert d.reasons
    text = " ".join(d.reasons)
    assert "179 deg required" in text or "60 dB required" in text
    # the reasons are the recomputed verdicts'
    a = analyze_loop(_example_loop(d.c2), 60.0, 179.0)
    failing = [v.mode for v in a["modes"] if not v.meets]
    assert failing and all(f"mode {m} " in text for m in failing)
    assert "NOT met" in d.summary()


def test_impossible_rigid_limit_is_reported_not_met() -> None:
    d = design_c2(situation_loop("c"), rigid_pm_change_deg=0.0,
                  families=("none", "low_pass", "notch"))
    assert not d.met and d.reasons
    text = " ".join(d.reasons)
    assert "rigid-body phase margin" in text or "unstable" in text


def test_requirements_from_the_uncompensated_loop() -> None:
    loop = _example_loop(Rational((1.0,), (1 / 900, 0.02, 1.0)))   # c2 ignored
    reqs = requirements(loop)
    base = analyze_loop(_example_loop())
    for r, v in zip(reqs, base["modes"], strict=True):
        assert r.stabilization == v.stabilization
        assert r.required_c2_phase_deg == pytest.approx(v.required_c2_phase_deg)
        assert r.max_c2_gain_db == pytest.approx(-(6.0 + v.peak_gain_db))
        assert r.attenuation_needed_db == max(0.0, -r.max_c2_gain_db)
        assert r.describe().startswith(f"mode {r.mode} ")


def test_family_rational() -> None:
    n = family_rational("notch", [{"omega": 40.0, "zeta_z": 0.02, "zeta_p": 0.4}])
    assert n.dc_gain() == 1.0
    assert abs(n(40j)) == pytest.approx(0.05)
    ll = family_rational("lead_lag", [{"omega_z": 10.0, "omega_p": 40.0}])
    assert math.degrees(np.angle(ll(20j))) > 0       # a lead
    prod = family_rational("low_pass*notch", [{"omega": 30.0, "zeta": 0.5},
                                              {"omega": 40.0, "zeta_z": 0.02,
                                               "zeta_p": 0.4}])
    p = np.array([3j, 40j, 1 + 70j])
    lp = family_rational("low_pass", [{"omega": 30.0, "zeta": 0.5}])
    assert np.allclose(prod(p), lp(p) * n(p), rtol=1e-12)
    assert family_rational("none", []).is_unity
    with pytest.raises(ValueError):
        family_rational("notch", [])
    with pytest.raises(ValueError):
        design_c2(_example_loop(), families=("bandpass",))
