"""Verdicts of the closed loop (booster_sym.feedback.verdicts), each by a second route.

* margins: a gain scaled by each gain margin puts a closed-loop root on the
  imaginary axis at the phase crossover (the roots, not the frequency response);
* per-mode peaks, stabilization and phase margins against a 200,000-point
  search of python-control's response of the exported loop;
* stability against the Nyquist count, departure and arrival angles against
  the roots at tiny and large gains, the gain locus against the roots;
* the helpers: the band edges against their definition, the band peak against
  a dense search, the wrap of angles, the Nyquist count of rational functions
  whose encirclements are known from their poles and zeros.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import LOWPASS, control_open_loop, nozzle, worst_relative

from booster_sym import BoosterModel
from booster_sym.feedback.bands import band_edges, bisect_rows, peak_in_band
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.nyquist import nyquist_count
from booster_sym.feedback.verdicts import (
    _bands,
    _wrap,
    analyze_loop,
    arrival,
    departure,
    frequency_grid,
    gain_locus,
    mode_poles,
)
from booster_sym.inputs.controller import Controller
from booster_sym.inputs.vehicle import builtin_vehicle

EXAMPLE = builtin_vehicle()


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

    G = control_open_loop(loop.model, loop.controller)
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


def test_arrival_angles_against_the_roots_at_a_large_gain() -> None:
    """At a gain 1e7 times S_oc the roots near each simple upper zero lie in
    the direction of its arrival angle (the roots themselves: a second route)."""
    loop = _loop("simplified", -0.5, c2=LOWPASS)
    roots = loop.closed_loop_poles(-0.5 * 1e7)
    for z in loop.open_loop_zeros():
        if z.imag <= 0:
            continue
        near = roots[np.argmin(np.abs(roots - z))]
        seen = math.degrees(np.angle(near - z))
        assert abs(math.remainder(seen - arrival(loop, complex(z)), 360)) <= 1.0


# ----------------------------------------------------------------------
# the helpers


def test_wrap_is_into_minus_180_to_180() -> None:
    for deg in (-540.0, -180.0, -179.5, 0.0, 180.0, 359.0, 540.0, 1e6 + 0.25):
        w = _wrap(deg)
        assert -180.0 < w <= 180.0
        assert math.isclose(math.cos(math.radians(w)), math.cos(math.radians(deg)),
                            abs_tol=1e-9)
        assert math.isclose(math.sin(math.radians(w)), math.sin(math.radians(deg)),
                            abs_tol=1e-9)
    assert _wrap(-180.0) == 180.0


def test_bands_reach_halfway_to_the_neighbours() -> None:
    freqs = [40.0, 10.0, 90.0]
    bands = _bands(freqs)
    assert bands[1] == (5.0, math.sqrt(10.0 * 40.0))
    assert bands[0] == (math.sqrt(10.0 * 40.0), math.sqrt(40.0 * 90.0))
    assert bands[2] == (math.sqrt(40.0 * 90.0), 180.0)
    lo, hi = band_edges(np.array([freqs, [1.0, 2.0, 4.0]]))
    assert [tuple(x) for x in zip(lo[0], hi[0], strict=True)] == bands
    assert list(lo[1]) == [0.5, math.sqrt(2.0), math.sqrt(8.0)]
    assert _bands([]) == []


def test_peak_in_band_against_a_dense_search() -> None:
    wr, zeta = 7.3, 0.004  # a lightly damped resonance between grid points

    def mag(rows, x):
        return np.abs(1.0 / (1 - (x / wr) ** 2 + 2j * zeta * x / wr))

    grid = np.geomspace(1.0, 50.0, 40)
    peak, at = peak_in_band(mag, np.zeros(1, dtype=int), grid[None, :],
                            mag(0, grid)[None, :], np.array([5.0]), np.array([10.0]))
    dense = np.linspace(5.0, 10.0, 2_000_001)
    assert peak[0] >= mag(0, dense).max() * (1 - 1e-9)
    assert abs(at[0] - wr * math.sqrt(1 - 2 * zeta**2)) <= 1e-6 * wr
    # a band without the resonance: the peak is at an edge
    peak, at = peak_in_band(mag, np.zeros(1, dtype=int), grid[None, :],
                            mag(0, grid)[None, :], np.array([8.0]), np.array([20.0]))
    assert at[0] == 8.0 and peak[0] == mag(0, np.array([8.0]))[0]


def test_bisect_rows_finds_the_sign_changes() -> None:
    roots = np.array([0.3, 1.7, 2.9])
    got = bisect_rows(lambda rows, x: np.tanh(x - roots[rows]), np.arange(3),
                      np.zeros(3), np.full(3, 4.0))
    assert np.allclose(got, roots, rtol=0, atol=4e-15)


@pytest.mark.parametrize(("poles", "zeros", "k", "rhp"), [
    ([-1.0, -2.0], [], 10.0, 0),              # stable for any positive gain
    ([1.0, -3.0], [], 10.0, 0),               # one RHP pole, stabilized: N = P = 1
    ([1.0, -3.0], [], 1.0, 1),                # the same loop with too little gain
    ([-1.0, -1.0, -1.0], [], 20.0, 2),        # 1/(s+1)^3: unstable for k > 8
])
def test_nyquist_count_of_known_rational_loops(poles, zeros, k, rhp) -> None:
    """Z = P - N against the roots of the closed-loop polynomial (numpy)."""
    poles = np.array(poles, dtype=complex)

    def L(p):
        p = np.asarray(p, dtype=complex)
        num = k * np.prod([p - z for z in zeros], axis=0) if zeros else k
        return num / np.prod([p - x for x in poles], axis=0)

    den = np.poly(poles)
    num = np.atleast_1d(k * np.poly(zeros)) if zeros else np.array([k])
    char = np.polyadd(den, num)
    want = int(np.sum(np.roots(char).real > 0))
    assert want == rhp
    ny = nyquist_count(L, poles, np.array(zeros, dtype=complex), 1.0)
    assert ny.converged
    assert ny.closed_loop_rhp_roots == rhp


def test_frequency_grid_is_dense_at_the_mode_poles() -> None:
    loop = _loop()
    w = frequency_grid(loop)
    assert np.all(np.diff(w) > 0)
    for p in mode_poles(loop):
        d = np.sort(np.abs(w - abs(p)))[:5]
        assert d[-1] <= 0.05 * abs(p.real) + 1e-9 * abs(p)
