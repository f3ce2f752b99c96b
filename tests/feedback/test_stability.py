"""Stability verdicts name their model and count the open-loop RHP poles.

Second routes, none of them the code under test:

* the open-loop right half-plane poles of the full model are counted with the
  argument principle on ``det A(p)`` of the hand-written A-1 of
  ``tests/reference_a1.py`` (which does not import booster_sym), and the real
  ones located by sign changes of ``det A(sigma)``;
* the closed-loop right half-plane roots are counted with the argument
  principle on the characteristic polynomial
  ``det A(p) (act(p) D_c(p) + S_oc N_c(p) G(p))``, ``G = delta_c''/delta`` of
  the same reference solve: a polynomial, so no indentation is needed;
* the pencil's closed-loop roots (``closed_loop_poles``) against the Nyquist
  count of ``nyquist``/``margins``: ``N = P - Z``, ``N`` counter-clockwise
  encirclements of -1 on the clockwise D-contour.
"""

import math

import numpy as np
import pytest
from helpers import printed_nozzle, random_values, reference_params
from reference_a1 import _collect, a1_response, a1_system
from scipy.optimize import brentq

from booster_sym import BoosterModel
from booster_sym.feedback.closedloop import (
    closed_loop_poles,
    margins,
    nyquist,
    open_loop,
    second_order_low_pass,
)
from booster_sym.inputs.vehicle import builtin_vehicle

closed_loop_poles = printed_nozzle(closed_loop_poles)
margins = printed_nozzle(margins)
nyquist = printed_nozzle(nyquist)
open_loop = printed_nozzle(open_loop)

ALL_DROPPED = {"aero": False, "thrust_coupling": False, "nozzle_coupling": False}


# ----------------------------------------------------------------------
# the independent reference: A-1 written out by hand, argument principle


class ReferenceLoop:
    """A-1 of tests/reference_a1.py as ``A(p) = A0 + p A1 + p^2 A2``."""

    def __init__(self, values, **kw):
        self.params = reference_params(values)
        self.kw = kw
        self.values = values
        s = 30.0  # entries are quadratics in p: three points give them
        M = [np.array(a1_system(self.params, complex(x), **kw)[0], dtype=complex)
             for x in (0.0, s, -s)]
        self.A = (M[0], (M[1] - M[2]) / (2 * s), (M[1] + M[2] - 2 * M[0]) / (2 * s * s))
        _, b, self.names = a1_system(self.params, 1.0, **kw)
        self.b = np.array(b, dtype=complex)
        for p in (0.3 + 2j, -1.0 + 40j):  # the interpolation is the reference
            direct = np.linalg.det(np.array(a1_system(self.params, p, **kw)[0],
                                            dtype=complex))
            assert abs(self.det(np.array([p]))[0] - direct) <= 1e-9 * abs(direct)
            G = a1_response(self.params, p, **kw)["delta_c2"]
            assert abs(self.G(np.array([p]))[0] - G) <= 1e-9 * abs(G)

    def matrix(self, p):
        A0, A1, A2 = self.A
        return A0 + p[:, None, None] * A1 + (p * p)[:, None, None] * A2

    def det(self, p):
        return np.linalg.det(self.matrix(p))

    def G(self, p):
        x = np.linalg.solve(self.matrix(p),
                            np.broadcast_to(self.b, (len(p), len(self.b)))[..., None])
        out = _collect(self.params, p, [x[:, k, 0] for k in range(x.shape[1])],
                       self.names, float)
        return out["delta_c2"]

    def char(self, S, act, num=(1.0,), den=(1.0,)):
        """The closed-loop characteristic polynomial as a function of p."""
        def f(p):
            poly = np.polynomial.polynomial.polyval
            return self.det(p) * (poly(p, act) * poly(p, den)
                                  + S * poly(p, num) * self.G(p))
        return f


def roots_right_of(f, shift=0.0, top=1e5):
    """(degree, number of roots with Re p > shift) of the real polynomial f.

    The argument principle on the line ``p = shift + j omega``: as omega runs
    from -inf to inf, arg f changes by ``pi (n_left - n_right)``; by symmetry
    that is twice the change over ``omega >= 0``.
    """
    w0 = 1e-4 * shift if shift > 0 else 1e-9
    w = np.unique(np.concatenate([np.geomspace(w0, 1.0, 300),
                                  np.arange(1.0, 160.0, 0.01),
                                  np.geomspace(160.0, top, 600)]))
    vals = f(shift + 1j * w)
    # at omega -> 0 the value is real: its phase a multiple of pi
    assert abs(vals[0].imag) <= 1e-3 * abs(vals[0])
    phase = np.unwrap(np.angle(vals))
    assert np.max(np.abs(np.diff(phase))) < 0.5  # sampled finely enough
    n = math.log(abs(f(np.array([shift + 2j * top]))[0]) / abs(vals[-1])) / math.log(2)
    assert abs(n - round(n)) < 0.02
    n = round(n)
    change = 2 * (phase[-1] - math.pi * round(phase[0] / math.pi))
    right = (n - change / math.pi) / 2
    assert abs(right - round(right)) < 0.02
    return n, round(right)


def actuator_coeffs(values):
    wn, zn = values["omega_n"], values["zeta_n"]
    return (1.0, 2 * zn / wn, 1 / wn**2)


@pytest.fixture(scope="module")
def builtin():
    v = builtin_vehicle()
    return v.values(), BoosterModel(v), BoosterModel(v, "full")


# ----------------------------------------------------------------------
# (1) the built-in vehicle at both levels


def test_builtin_levels_have_different_open_loop_rhp_counts(builtin):
    values, simp, full = builtin
    # simplified: closed-form poles, the double pole at 0 on the axis
    ps = simp.poles()
    assert np.sum(ps.real > 0) == 0 and np.sum(ps == 0) == 2
    # full: the reference det A, right of the imaginary axis
    ref = ReferenceLoop(values)
    n, right = roots_right_of(ref.det)
    assert (n, right) == (len(full.poles()), 2)
    sig = np.geomspace(1e-4, 50.0, 400)
    d = ref.det(sig.astype(complex)).real
    brackets = [(sig[i], sig[i + 1]) for i in range(len(sig) - 1)
                if d[i] * d[i + 1] < 0]
    real_rhp = sorted(brentq(lambda s: ref.det(np.array([s + 0j]))[0].real, a, b,
                             xtol=1e-15, rtol=1e-14) for a, b in brackets)
    assert len(real_rhp) == 2
    ours = sorted(x.real for x in full.poles() if x.real > 0)
    assert np.allclose(ours, real_rhp, rtol=1e-8)
    assert abs(real_rhp[0] - 0.0053) < 1e-4 and abs(real_rhp[1] - 1.82) < 5e-3
    # the three assumptions dropped in the reference: no root right of the axis
    # (the shift keeps the rigid-body double root at 0 out)
    n0, right0 = roots_right_of(ReferenceLoop(values, **ALL_DROPPED).det, shift=1e-6)
    assert right0 == 0
    for level in ("simplified", "approximate"):
        r = margins(simp.with_level(level), -0.5)
        assert r["level"] == level and r["open_loop_rhp_poles"] == 0
        assert r["open_loop_axis_poles"] == 2 and not r["aerodynamics"]
        assert sorted(r["assumptions"]) == ["aero", "nozzle-coupling",
                                            "thrust-coupling"]
        assert any("aerodynamics are not in this verdict" in x for x in r["notes"])
    r = margins(full, -0.5)
    assert r["level"] == "full" and r["assumptions"] == [] and r["aerodynamics"]
    assert r["open_loop_rhp_poles"] == 2 and r["open_loop_axis_poles"] == 0


@pytest.mark.parametrize("S", [-0.5, -1.0, -2.0, 0.5])
def test_builtin_verdicts_agree_with_the_closed_loop_roots(builtin, S):
    values, simp, full = builtin
    act = actuator_coeffs(values)
    for model, kw in ((simp, ALL_DROPPED), (full, {})):
        r = margins(model, S)
        roots = closed_loop_poles(model, S)
        Z = int(np.sum(roots.real > 0))
        n, Z_ref = roots_right_of(ReferenceLoop(values, **kw).char(S, act))
        assert Z_ref == Z == r["closed_loop_rhp_roots"]
        # the reference's three-assumption A-1 keeps the decoupled alpha root
        assert n == len(roots) + (1 if kw else 0)
        assert r["stable"] == (Z == 0) == r["nyquist_stable"]
        assert r["nyquist_encirclements"] == r["open_loop_rhp_poles"] - Z
        assert r["nyquist_converged"]
        if not r["stable"]:
            assert r["gain_margin"] is None and r["phase_margin"] is None
            assert any("unstable at the" in x for x in r["notes"])
    # the README's gain: the simplified loop is stable, the full A-1 is not
    if S == -0.5:
        assert margins(simp, S)["stable"] and not margins(full, S)["stable"]


def test_one_assumption_alone_keeps_the_level_and_its_poles(builtin):
    values, simp, full = builtin
    no_aero = full.with_level("full", assumptions=("aero",))
    r = margins(no_aero, -0.5)
    assert r["level"] == "full" and r["label"] == "aero alone"
    assert r["assumptions"] == ["aero"] and not r["aerodynamics"]
    assert r["open_loop_rhp_poles"] == 0 and r["open_loop_axis_poles"] == 2
    roots = closed_loop_poles(no_aero, -0.5)
    assert r["stable"] == bool(np.all(roots.real < 0)) == r["nyquist_stable"]
    for z in roots:  # the reference A-1 with the aerodynamic terms dropped
        G = a1_response(reference_params(values), z, aero=False)["delta_c2"]
        act = np.polynomial.polynomial.polyval(z, actuator_coeffs(values))
        assert abs(act - 0.5 * G) <= 1e-7 * (abs(act) + abs(0.5 * G))


def test_the_loop_is_closed_around_delta_to_delta_c2(builtin):
    values, simp, full = builtin
    with pytest.raises(ValueError):
        margins(full.with_level("full", output="theta_dot_rg"), -0.5)
    with pytest.raises(ValueError):
        closed_loop_poles(full.with_level("full", input="delta_a"), -0.5)


# ----------------------------------------------------------------------
# (2) N = P - Z on random vehicles and gains; the gain sweep


def independent_P(model, values, c2, actuator):
    """Open-loop RHP poles: the booster's (model.poles()), actuator, filter."""
    wn, zn = values["omega_n"], values["zeta_n"]
    act = [1 / wn**2, 2 * zn / wn, 1.0] if actuator == "nozzle" else [2 * zn / wn, 1.0]
    poles = list(model.poles()) + list(np.roots(act))
    if c2 is not None:
        poles += list(np.roots(np.trim_zeros(np.array(c2.den), "b")[::-1]))
    return sum(1 for x in poles if x.real > 1e-9 * max(1.0, abs(x)))


@pytest.mark.parametrize("level", ["simplified", "approximate", "full"])
def test_nyquist_count_is_P_minus_Z_on_random_vehicles(level):
    rng = np.random.default_rng({"simplified": 1, "approximate": 2, "full": 3}[level])
    checked, unstable_open = 0, 0
    for _ in range(40):
        n = int(rng.integers(0, 4))
        values = random_values(rng, n, aero=(level == "full"))
        model = BoosterModel.from_values(values, level)
        c2 = (second_order_low_pass(rng.uniform(15, 60), rng.uniform(0.3, 0.8))
              if rng.random() < 0.3 else None)
        actuator = "lag" if rng.random() < 0.2 else "nozzle"
        S = -math.exp(rng.uniform(math.log(0.01), math.log(10.0)))
        S *= 1 if rng.random() < 0.8 else -1
        roots = closed_loop_poles(model, S, c2, actuator)
        if np.any(np.abs(roots.real) <= 1e-7 * np.maximum(1, np.abs(roots))):
            continue  # a root on the axis to rounding: no count to check
        Z = int(np.sum(roots.real > 0))
        P = independent_P(model, values, c2, actuator)
        ny = nyquist(model, S, c2, actuator)
        assert ny.converged, ny.notes
        assert ny.open_loop_rhp_poles == P
        assert ny.encirclements == P - Z
        assert ny.stable == (Z == 0)
        checked += 1
        unstable_open += P > 0
    assert checked >= 35
    if level == "full":
        assert unstable_open >= 5  # the aerodynamics make some open loops unstable


def sweep_case(name):
    v = builtin_vehicle()
    if name == "builtin-simplified":
        return BoosterModel(v), -0.5
    if name == "builtin-full":
        return BoosterModel(v, "full"), -1.0
    rng = np.random.default_rng(44)
    aero = name == "random-full"
    for _ in range(200):  # the first random vehicle that is stable at some gain
        values = random_values(rng, int(rng.integers(1, 4)), aero=aero)
        model = BoosterModel.from_values(values, "full" if aero else "simplified")
        for S in -np.geomspace(0.02, 5.0, 12):
            ny = nyquist(model, S)
            if ny.stable and (not aero or ny.open_loop_rhp_poles > 0):
                lower, upper = ny.gain_range()
                if upper < 50 and (not aero or lower > 0):
                    return model, S
    raise AssertionError("no stable random loop found")


@pytest.mark.parametrize("case", ["builtin-simplified", "builtin-full",
                                  "random-simplified", "random-full"])
def test_gain_sweep_changes_the_rhp_count_where_nyquist_says(case):
    model, S = sweep_case(case)
    base = nyquist(model, S)
    assert base.stable
    lower, upper = base.gain_range()
    assert upper < math.inf
    crossings = sorted(-1 / v for _, v in base.real_crossings if v < 0)
    lo_k = 0.5 * lower if lower > 0 else 0.2
    ks = np.geomspace(lo_k, 3 * upper, 40)
    ks = np.unique(np.concatenate([ks, [upper * (1 - 1e-3), upper * (1 + 1e-3)]]
                                  + ([[lower * (1 - 1e-3), lower * (1 + 1e-3)]]
                                     if lower > 0 else [])))
    Zs = []
    for k in ks:
        roots = closed_loop_poles(model, S * k)
        Z = int(np.sum(roots.real > 0))
        assert nyquist(model, S * k).encirclements == base.open_loop_rhp_poles - Z
        Zs.append(Z)
        assert (Z == 0) == (lower < k < upper)
    for (ka, Za), (kb, Zb) in zip(zip(ks, Zs, strict=True),
                                  zip(ks[1:], Zs[1:], strict=True), strict=False):
        between = [c for c in crossings if ka < c < kb]
        if not between:
            assert Za == Zb, (ka, kb)
        elif len(between) == 1:
            assert Za != Zb, (ka, kb, between)


def test_builtin_gain_margin_against_python_control_polynomial_route(builtin):
    import control

    values, simp, full = builtin
    r = margins(simp, -0.5)
    wn, zn = values["omega_n"], values["zeta_n"]
    loop = -0.5 * simp.to_control() * control.tf([1.0], [1 / wn**2, 2 * zn / wn, 1.0])
    gm, pm, _, wpc, wgc, _ = control.stability_margins(loop)  # the 'poly' method
    assert r["gain_margin_upper"] == pytest.approx(gm, rel=1e-6)
    assert r["gain_margin"] == pytest.approx(gm, rel=1e-5)
    assert r["phase_margin"] == pytest.approx(pm, abs=1e-3)
    assert r["omega_gain_crossover"] == pytest.approx(wgc, rel=1e-4)
    assert r["gain_margin_lower"] == 0.0
    # stable down to tiny gains: the rigid body with rate damping
    assert np.all(closed_loop_poles(simp, -0.5 * 1e-3).real < 0)


# ----------------------------------------------------------------------
# (4) conditionally stable: the built-in vehicle's full model


def stable_at(model, S):
    return bool(np.all(closed_loop_poles(model, S).real < 0))


def edge(model, a, b):
    """Bisect the stability boundary between gains a (stable) and b."""
    sa = stable_at(model, a)
    for _ in range(60):
        c = 0.5 * (a + b)
        if stable_at(model, c) == sa:
            a = c
        else:
            b = c
    return 0.5 * (a + b)


def test_builtin_full_model_is_conditionally_stable(builtin):
    values, simp, full = builtin
    S_grid = -np.geomspace(0.05, 5.0, 61)
    stable = np.array([stable_at(full, S) for S in S_grid])
    idx = np.nonzero(stable)[0]
    assert len(idx) >= 3 and np.all(np.diff(idx) == 1)  # one stable interval
    lo_S = edge(full, S_grid[idx[0]], S_grid[idx[0] - 1])
    hi_S = edge(full, S_grid[idx[-1]], S_grid[idx[-1] + 1])
    S = 1.2 * lo_S  # nearer the lower edge: the nearest crossing is below 1
    r = margins(full, S)
    assert r["level"] == "full" and r["assumptions"] == [] and r["aerodynamics"]
    assert r["stable"] and r["nyquist_stable"] and r["nyquist_converged"]
    assert r["open_loop_rhp_poles"] == 2 and r["nyquist_encirclements"] == 2
    assert r["closed_loop_rhp_roots"] == 0
    n, Z_ref = roots_right_of(ReferenceLoop(values).char(S, actuator_coeffs(values)))
    assert Z_ref == 0
    # the stable interval from the roots is the Nyquist one
    assert r["gain_margin_lower"] * S == pytest.approx(lo_S, rel=1e-6)
    assert r["gain_margin_upper"] * S == pytest.approx(hi_S, rel=1e-6)
    assert r["gain_margin_lower"] < 1 < r["gain_margin_upper"]
    # classical fields: consistent or None with a note
    gm = r["gain_margin"]
    if gm is None:
        assert any("classical gain margin" in x for x in r["notes"])
    else:
        assert stable_at(full, S * gm * 0.99) != stable_at(full, S * gm * 1.01)
        sides = (r["gain_margin_lower"], r["gain_margin_upper"])
        assert any(gm == pytest.approx(k, rel=1e-3) for k in sides)
        assert abs(math.log(gm)) <= min(abs(math.log(k)) for k in sides) + 1e-3
        assert gm < 1  # here the nearest crossing is a downward margin
        assert any("conditionally stable" in x for x in r["notes"])
    pm = r["phase_margin"]
    if pm is None:
        assert any("classical phase margin" in x for x in r["notes"])
    else:
        L = open_loop(full, 1j * r["omega_gain_crossover"], S)
        assert abs(L) == pytest.approx(1.0, rel=1e-3)
        assert ((np.angle(L, deg=True) + 180 - pm + 180) % 360 - 180) == pytest.approx(
            0.0, abs=0.05)
    assert any("right half-plane pole" in x for x in r["notes"])
    # the simplified model at the same gain: open-loop stable, another count
    rs = margins(simp, S)
    assert rs["open_loop_rhp_poles"] == 0 and rs["nyquist_encirclements"] == 0
    # below the interval the full loop is unstable where the simplified is not
    r_low = margins(full, 0.9 * lo_S)
    assert not r_low["stable"] and r_low["closed_loop_rhp_roots"] > 0
    assert r_low["gain_margin"] is None and r_low["gain_margin_upper"] is None
