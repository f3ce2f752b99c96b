"""Greensite's closed loop (derivations/greensite_loop.py, greensite_loop.md).

The independent python-control model of Greensite's vehicle agrees with
booster-sym's closed loop on the same assumptions, and the stated conclusion
holds: the shipped filter form (a minimum-phase notch) leaves the first
bending mode unstable; the source model's form (zeros in the right half
plane) makes the baseline stable at all five times, with or without the
tail-wags-dog terms and the delay. The independent model reads the project's
transcription here (the script checks it against the raw tables).
"""

import os
from pathlib import Path

import numpy as np
import pytest

from derivations import greensite_loop as gl

TIMES = gl.SHIPPED_TIMES
SAME = gl.NozzleTerms.from_assumptions(gl.GREENSITE_EQUIVALENT)
SHIPPED = gl.NozzleTerms.from_assumptions(gl.SHIPPED)


def _pair(roots, t):
    return gl.bending_pair(roots, gl.greensite_point(t, None).omega)


@pytest.mark.parametrize("t", TIMES)
@pytest.mark.parametrize("form", ["notch", "nmp"])
def test_independent_model_agrees_with_closed_loop_poles(t, form):
    loop = gl.Loop(filter=form, delay=False)
    # the same equations (vanishing nozzle, no gimbal slope): every root
    a = gl.independent_roots(t, loop, SAME, None)
    b = gl.shipped_closed_loop_poles(t, loop, gl.GREENSITE_EQUIVALENT)
    assert len(a) == len(b) == 8
    assert gl.match(a, b) < 1e-6
    # the shipped nozzle assumptions: free-body tail-wags-dog terms against A-2
    a = gl.independent_roots(t, loop, SHIPPED, None)
    b = gl.shipped_closed_loop_poles(t, loop)
    assert gl.match(a, b) < 2e-3


@pytest.mark.parametrize("t", TIMES)
def test_independent_model_agrees_with_the_delayed_loop(t):
    loop = gl.Loop(filter="nmp")            # 20 ms as a 2nd-order Pade
    a = gl.independent_roots(t, loop, SAME, None)
    b = gl.booster_roots(t, loop, gl.GREENSITE_EQUIVALENT)
    assert len(a) == len(b) == 10
    assert gl.match(a, b) < 1e-6
    assert gl.match(gl.independent_roots(t, loop, SHIPPED, None),
                    gl.booster_roots(t, loop)) < 2e-3


def test_booster_roots_is_closed_loop_poles_without_delay():
    loop = gl.Loop(delay=False)
    assert gl.match(gl.booster_roots(72, loop),
                    gl.shipped_closed_loop_poles(72, loop)) < 1e-9


@pytest.mark.parametrize("actuator", ["nozzle", "vehicle"])
def test_the_finding_the_notch_form_is_unstable(actuator):
    re = [_pair(gl.shipped_closed_loop_poles(t, actuator=actuator), t).real
          for t in TIMES]
    assert all(0.15 < x < 1.1 for x in re), re


@pytest.mark.parametrize("actuator", ["nozzle", "vehicle"])
def test_the_source_filter_form_stabilizes_the_shipped_vehicles(actuator):
    loop = gl.Loop(filter="nmp", delay=False)
    for t in TIMES:
        assert gl.max_real(gl.shipped_closed_loop_poles(t, loop,
                                                        actuator=actuator)) < -0.4


def test_the_verdicts_with_delay_and_tail_wags_dog_terms():
    for t in TIMES:
        notch = [gl.max_real(gl.booster_roots(t, gl.Loop(), a))
                 for a in (gl.SHIPPED, gl.NO_NOZZLE)]
        src = [gl.max_real(gl.booster_roots(t, gl.Loop(filter="nmp"), a))
               for a in (gl.SHIPPED, gl.NO_NOZZLE)]
        src.append(gl.max_real(gl.independent_roots(t, gl.Loop(filter="nmp"),
                                                    SHIPPED, None)))
        assert all(x < -0.4 for x in src), (t, src)
        if t <= 72:  # the delay's lag does not rescue the notch form
            assert all(x > 0.1 for x in notch), (t, notch)
        assert abs(notch[0] - notch[1]) < 0.15  # tail-wags-dog: not the cause


def test_the_other_candidates():
    # flipping the sensor slope would stabilize, but the shipped sign is the
    # one that reproduces theta_ins = theta + sigma_ins*eta (first test)
    flip = gl.Loop(sensor_sign=-1.0, delay=False)
    assert all(gl.max_real(gl.shipped_closed_loop_poles(t, flip)) < 0
               for t in TIMES)
    for bad in (gl.Loop(gain_sign=-1.0, delay=False),
                gl.Loop(rate_ratio_is_gain=True, delay=False),
                gl.Loop(filter="none", delay=False),
                gl.Loop(filter="swapped", delay=False)):
        assert gl.max_real(gl.shipped_closed_loop_poles(72, bad)) > 0


def test_the_source_filter_reading_is_unique():
    W = 23.11
    readings = gl.filter_assignments((W * W, W * W, -0.4 * W, W, 1.0))
    assert all(num[1] < 0 for _, num, _ in readings)
    monic = [r for r in readings if r[0] == "monic"]
    assert len(monic) == 1
    assert np.allclose(monic[0][1], gl.bending_filter(W, "nmp")[0])
    assert np.allclose(monic[0][2], gl.bending_filter(W, "nmp")[1])
    # same magnitude as the notch on the imaginary axis, more phase lag
    jw = 1j * (W - 4)
    f = {k: np.polyval(gl.bending_filter(W, k)[0], jw)
         / np.polyval(gl.bending_filter(W, k)[1], jw) for k in ("notch", "nmp")}
    assert abs(f["notch"]) == pytest.approx(abs(f["nmp"]), rel=1e-12)
    assert np.angle(f["nmp"], deg=True) < np.angle(f["notch"], deg=True) - 80


@pytest.mark.skipif(not Path(os.environ.get("GREENSITE_SLX", "/nonexistent")
                             ).is_file(),
                    reason="set GREENSITE_SLX to the source's LV_Greensite.slx")
def test_the_source_model_wiring():
    wiring = gl.source_filter_wiring(Path(os.environ["GREENSITE_SLX"]))
    lp = [e for b, e in wiring.items() if b.startswith("low-pass filter")][0]
    assert lp[1:] == ["(omega + 4)*(omega + 4)", "(omega + 4)*(omega + 4)",
                      "(omega + 4)*K.LP.zita_z*-2", "(omega + 4)*K.LP.zita_p*2",
                      "1"]
