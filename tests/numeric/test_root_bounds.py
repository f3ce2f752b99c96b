"""Error bounds of the zeros and their snapping onto the symmetry lines.

Every zero of :mod:`booster_sym.numeric.roots` carries an absolute error bound
(``Zeros.error_bounds``); the zeros of the real numerator are exact conjugate
pairs or real, and a zero within its bound of the real or imaginary axis lies
on it exactly. Checked against independent routes that never touch the code
under test:

* the simplified level against ``tests/reference_zeros.py`` (mpmath, 60
  digits, from the float inputs);
* the full A-1 level (``matrix_polynomial_roots(..., with_bounds=True)`` on
  ``FullModel.system_matrix``) against :func:`det_roots` below: ``det R(p)``
  of the same float matrices evaluated by mpmath at 60 digits on a circle,
  interpolated by a discrete Fourier transform and solved by
  ``mpmath.polyroots``.

Undamped vehicles whose rate and integrating gyros see every mode alike
(``zeta_i = 0``, ``lambda_rg_i = lambda_ig_i``) have the numerator
``(1 + SR p) A(p^2)``, so zeros on the imaginary axis exactly (and real
pairs ``+-a``): where the reference says the real part is 0 to 1e-40, ours
must be exactly 0.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import random_values
from mpmath import mp, mpc, mpf
from reference_zeros import reference_zeros

from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.fullmodel import full_model
from booster_sym.numeric.roots import (
    ILL_CONDITIONED,
    Zeros,
    count_modes,
    matrix_polynomial_roots,
    reference_frequency,
    snap_zeros,
    zeros,
    zeros_companion,
    zeros_mpmath,
)

AXIS = mpf(10) ** -40   # reference real part below this (relative): on the axis


# --------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------
def undamped_equal(rng, n, aero=False):
    v = random_values(rng, n, aero=aero)
    for i in range(1, n + 1):
        v[f"zeta_{i}"] = 0.0
        v[f"lambda_rg_{i}"] = v[f"lambda_ig_{i}"]
    return v


def tweaked(rng, n):
    """Random plausible vehicles: damped, undamped, equal slopes, degenerate."""
    v = random_values(rng, n, aero=bool(rng.integers(2)))
    kind = int(rng.integers(4))
    for i in range(1, n + 1):
        if kind in (1, 3):
            v[f"zeta_{i}"] = 0.0
        if kind in (2, 3):
            v[f"lambda_rg_{i}"] = v[f"lambda_ig_{i}"]
        u = rng.random()
        if u < 0.05:
            v[f"lambda_ig_{i}"] = 0.0
        elif u < 0.1:   # l_i = 0
            v[f"lambda_g_{i}"] = v["l_n"] * v[f"phi_g_{i}"] * v["m_n"] / v["I_n"]
        elif u < 0.15:
            v[f"lambda_rg_{i}"] = 0.0
    return v


def match(ours, ref):
    """Pair each reference zero with the nearest unused one of ours."""
    ours = np.asarray(ours, dtype=complex)
    assert len(ours) == len(ref)
    free = list(range(len(ours)))
    out = []
    for r in ref:
        k = min(free, key=lambda j: abs(ours[j] - complex(r)))
        free.remove(k)
        out.append((k, r))
    return out


def on_axis(r) -> bool:
    return abs(r.real) <= AXIS * abs(r)


def rhp(r) -> bool:
    return r.real > AXIS * abs(r)


def bits(x: float) -> bytes:
    return np.float64(x).tobytes()


def assert_symmetric(z):
    """Complex zeros in bitwise exact conjugate pairs; real zeros with +0.0
    imaginary part; no -0.0 real part."""
    z = np.asarray(z, dtype=complex)
    used = set()
    for k, x in enumerate(z):
        assert bits(x.real) != bits(-0.0)
        if x.imag == 0:
            assert bits(x.imag) == bits(0.0)
            continue
        if x.imag < 0:
            continue
        mates = [j for j, y in enumerate(z) if j not in used and j != k
                 and bits(y.real) == bits(x.real) and bits(y.imag) == bits(-x.imag)]
        assert mates, f"no exact conjugate of {x!r} in {z}"
        used.add(mates[0])
    assert len(used) == int(np.sum(z.imag < 0))


def assert_contains(zs: Zeros, ref, what=""):
    """|z - z_ref| <= bound for every zero; returns the largest ratio."""
    assert zs.error_bounds is not None
    worst = 0.0
    for k, r in match(zs.values, ref):
        err = abs(complex(mpc(zs.values[k]) - r))
        b = zs.error_bounds[k]
        assert err <= b, (what, zs.values[k], complex(r), err, b)
        worst = max(worst, err / b if b else 0.0)
    return worst


def assert_sides(z, bounds, ref):
    """Each zero on the side of the imaginary axis the reference puts it, where
    that is decided: a reference zero on the axis (to 1e-40) is on it exactly;
    one farther from it than the bound is on the same side. Where every zero
    is decided, the right-half-plane counts agree.

    (The full level's float matrices can put a zero that is on the axis in
    exact arithmetic 1e-19 off it; reported on the axis, within its bound.)
    """
    decided = True
    for k, r in match(z, ref):
        if on_axis(r):
            assert bits(z[k].real) == bits(0.0), (z[k], complex(r))
        elif abs(r.real) > bounds[k]:
            assert np.sign(z[k].real) == np.sign(float(r.real)), (z[k], complex(r))
        else:
            decided = False
    if decided:
        assert int(np.sum(z.real > 0)) == sum(rhp(r) for r in ref)
    return decided


def det_roots(R, rho, dps=60):
    """Roots of ``det(R[0] + R[1] p + R[2] p^2)`` for the float matrices ``R``.

    ``det`` at ``M = 2N + 1`` points ``rho e^(2 pi i k/M)`` (mpmath, ``dps``
    digits), coefficients of ``(p/rho)^j`` by the inverse DFT, coefficients
    below ``10^(15 - dps)`` of the largest dropped (at the top: roots at
    infinity; at the bottom: exact roots at 0), then ``mpmath.polyroots``.
    """
    N = R.shape[1]
    M = 2 * N + 1
    with mp.workdps(dps):
        A = [mp.matrix([[mpf(float(R[k, i, j])) for j in range(N)]
                        for i in range(N)]) for k in range(3)]
        rho = mpf(rho)
        pts = [rho * mp.expjpi(mpf(2 * k) / M) for k in range(M)]
        vals = [mp.det(A[0] + p * A[1] + p * p * A[2]) for p in pts]
        c = [sum(vals[k] * mp.expjpi(mpf(-2 * j * k) / M) for k in range(M)) / M
             for j in range(M)]
        big = max(abs(x) for x in c)
        tiny = mpf(10) ** (15 - dps) * big
        assert all(abs(x.imag) <= tiny for x in c)   # a real polynomial
        c = [x.real for x in c]
        while abs(c[-1]) <= tiny:
            c.pop()
        at_zero = 0
        while abs(c[0]) <= tiny:
            c.pop(0)
            at_zero += 1
        roots = []
        if len(c) > 1:
            roots = mp.polyroots(c[::-1], maxsteps=400, extraprec=16 * dps)
        return [mpc(r) * rho for r in roots] + [mpc(0)] * at_zero


# --------------------------------------------------------------------------
# undamped vehicles: zeros on the imaginary axis exactly
# --------------------------------------------------------------------------
@pytest.mark.parametrize("n", range(9))
def test_undamped_zeros_on_the_axis_exactly(n):
    rng = np.random.default_rng(900 + n)
    axis_count = 0
    for trial in range(7):
        v = undamped_equal(rng, n, aero=bool(trial % 2))
        ref = reference_zeros(v, dps=60)
        for zs in (zeros(v), zeros_mpmath(v, 40)):
            assert_symmetric(zs.values)
            assert_contains(zs, ref, zs.method)
            for k, r in match(zs.values, ref):
                x = zs.values[k]
                if on_axis(r):
                    assert bits(x.real) == bits(0.0), (zs.method, x, complex(r))
                else:   # off the axis by far more than the bound: not moved
                    assert x.real != 0 and abs(r.real) > zs.error_bounds[k]
            assert int(np.sum(zs.values.real > 0)) == sum(rhp(r) for r in ref)
            assert not zs.ill_conditioned
        axis_count += sum(on_axis(r) for r in ref)
    # the rigid-body pair +-j omega_z0 and one pair per mode, as a rule
    assert axis_count >= 7 * 2


def test_paper_example_is_undamped_and_counted_right():
    vehicle = builtin_vehicle("paper_example")
    assert all(m.zeta == 0.0 for m in vehicle.modes)
    v = vehicle.values()
    ref = reference_zeros(v, dps=60)
    zs = zeros(v)
    assert_symmetric(zs.values)
    assert_contains(zs, ref)
    # lambda_rg_2 != lambda_ig_2: no zero on the axis here, two in the RHP
    assert not any(on_axis(r) for r in ref)
    assert int(np.sum(zs.values.real > 0)) == sum(rhp(r) for r in ref) == 2
    assert np.all(zs.values.real != 0)


def test_paper_example_full_level_poles_on_the_axis():
    """The full A-1 poles of the undamped example: two bending pairs on the
    imaginary axis (before snapping they came out as -1.5e-37 -+ 90.06j and a
    pair that was not conjugate)."""
    v = builtin_vehicle("paper_example").values()
    fm = full_model(count_modes(v))
    w = reference_frequency(v, count_modes(v))
    R = fm.system_matrix(v)
    for M in (R, R[:, :-1, :-1]):
        ref = det_roots(M, w)
        z, res, _, b = matrix_polynomial_roots(M, w, with_bounds=True)
        zs = Zeros(z, res, "full", 0, b)
        assert_symmetric(z)
        assert_contains(zs, ref)
        assert_sides(z, b, ref)
    poles = matrix_polynomial_roots(R[:, :-1, :-1], w, with_bounds=True)[0]
    assert int(np.sum(poles.real == 0)) == 4
    assert sum(on_axis(r) for r in det_roots(R[:, :-1, :-1], w)) == 4


# --------------------------------------------------------------------------
# random vehicles: the bounds contain the error
# --------------------------------------------------------------------------
@pytest.mark.parametrize("chunk", range(6))
def test_bounds_contain_the_reference_error(chunk):
    rng = np.random.default_rng(7000 + chunk)
    worst = 0.0
    for _ in range(40):
        n = int(rng.integers(0, 7))
        v = tweaked(rng, n)
        ref = reference_zeros(v, dps=60)
        zs = zeros(v)
        worst = max(worst, assert_contains(zs, ref))
        assert_symmetric(zs.values)
        assert zs.residuals.max(initial=0.0) <= 1e-12
        assert not zs.ill_conditioned
        assert np.all(zs.relative_error_bounds < 1e-10)
        # the sign of every real part is decided where the bound decides it
        for k, r in match(zs.values, ref):
            if abs(r.real) > zs.error_bounds[k]:
                assert np.sign(zs.values[k].real) == np.sign(float(r.real))
            if on_axis(r):
                assert zs.values[k].real == 0
        assert int(np.sum(zs.values.real > 0)) == sum(rhp(r) for r in ref)
        comp = zeros_companion(v)
        assert_contains(comp, ref, "companion")
        assert_symmetric(comp.values)
    # an estimate, not a proof: it should not be met with nothing to spare
    assert worst <= 0.5


@pytest.mark.parametrize("seed", range(4))
def test_full_level_bounds_contain_the_error(seed):
    rng = np.random.default_rng(8000 + seed)
    for _ in range(6):
        n = int(rng.integers(0, 4))
        v = random_values(rng, n, aero=bool(rng.integers(2)))
        if rng.integers(2):
            for i in range(1, n + 1):
                v[f"zeta_{i}"] = 0.0
        fm = full_model(n)
        w = reference_frequency(v, count_modes(v))
        R = fm.system_matrix(v)
        for M in (R, R[:, :-1, :-1]):
            ref = det_roots(M, w)
            z, res, _, b = matrix_polynomial_roots(M, w, with_bounds=True)
            zs = Zeros(z, res, "full", 0, b)
            assert_contains(zs, ref)
            assert_symmetric(z)
            assert_sides(z, b, ref)
            # the rigid-body double pole of A-1 without aerodynamics is exact
            if M.shape[1] < R.shape[1] and v["CNa_qS"] == 0:
                assert int(np.sum(z == 0)) == 2 and np.all(b[z == 0] == 0)


# --------------------------------------------------------------------------
# a near-double zero (ill-conditioned): the bound still holds
# --------------------------------------------------------------------------
def double_zero_vehicle(seed):
    """One undamped mode with lambda_rg = lambda_ig = lambda chosen (at 60
    digits, from the reference module's formulas) so that A(x) of
    N = (1 + SR p) A(p^2) has a double root x < 0: a double pair on the
    imaginary axis, split by the rounding of lambda to a float."""
    rng = np.random.default_rng(seed)
    while True:
        v = random_values(rng, 1)
        v["zeta_1"] = 0.0
        with mp.workdps(60):
            g = {k: mpf(x) for k, x in v.items()}
            I_E = g["I_n"] + g["m_n"] * g["l_n"] * g["l_g"]
            S_theta = -(g["T"] * g["l_g"] / g["I"]) * (
                1 + g["m_n"] * g["l_n"] / (g["m"] * g["l_g"]))
            iz0 = -I_E / (S_theta * g["I"])
            om, phi, lam_g = g["omega_1"], g["phi_g_1"], g["lambda_g_1"]
            l1 = g["l_n"] * phi - (g["I_n"] / g["m_n"]) * lam_g
            a_bar = 1 - g["T"] * phi * lam_g / (g["m"] * om**2)
            X = g["T"] * phi * (1 - I_E / g["I"]) - (g["T"] / g["m"]) * lam_g * \
                g["m_n"] * g["l_n"]
            den = g["m"] * om**2 * a_bar * S_theta
            r0, r2, d2 = -X / den, -g["m_n"] * l1 / den, 1 / (a_bar * om**2)
            # A(x) = 1 + (iz0 + d2 - lam r0) x + (iz0 d2 - lam r2) x^2
            qa, qb = r0**2, 4 * r2 - 2 * r0 * (iz0 + d2)
            qc = (iz0 - d2) ** 2
            disc = qb * qb - 4 * qa * qc
            if disc < 0:
                continue
            for lam in ((-qb + mp.sqrt(disc)) / (2 * qa),
                        (-qb - mp.sqrt(disc)) / (2 * qa)):
                x = -(iz0 + d2 - lam * r0) / (2 * (iz0 * d2 - lam * r2))
                if x < 0 and 0.01 < abs(lam) < 1:
                    v["lambda_ig_1"] = v["lambda_rg_1"] = float(lam)
                    return v


@pytest.mark.parametrize("seed", range(6))
def test_near_double_zero(seed):
    v = double_zero_vehicle(seed)
    ref = reference_zeros(v, dps=60)
    a, b = sorted((r for r in ref if r.imag > 0), key=abs)[-2:]   # the double pair
    assert abs(a - b) < 1e-5 * abs(a)
    for zs in (zeros(v), zeros_companion(v)):
        assert_contains(zs, ref, zs.method)
        assert_symmetric(zs.values)
        rel = zs.relative_error_bounds
        big = np.argsort(-np.abs(zs.values))[:4]
        # the cluster is recognized: bounds far above the ~1e-14 of a simple zero
        assert np.all(rel[big] > 1e-9)
        assert zs.ill_conditioned == bool(np.any(rel > ILL_CONDITIONED))
        # within their bounds of the axis, the four are on it
        assert np.all(zs.values[big].real == 0)


# --------------------------------------------------------------------------
# snap_zeros itself and the API
# --------------------------------------------------------------------------
def test_snap_zeros_moves_nothing_farther_than_its_bound():
    rng = np.random.default_rng(5)
    for _ in range(200):
        exact, bounds = [], []
        for _ in range(int(rng.integers(1, 6))):
            kind = rng.integers(3)
            a, b = rng.uniform(-10, 10), rng.uniform(0.1, 100)
            new = ([complex(a, b), complex(a, -b)] if kind == 0 else
                   [complex(0, b), complex(0, -b)] if kind == 1 else [complex(a)])
            exact += new
            bounds += [abs(new[0]) * 10.0 ** rng.uniform(-15, -9)] * len(new)
        exact, bounds = np.array(exact), np.array(bounds)
        noisy = exact + bounds * rng.uniform(0, 0.5, len(exact)) * np.exp(
            2j * np.pi * rng.random(len(exact)))
        perm = rng.permutation(len(exact))
        out = snap_zeros(noisy[perm], bounds[perm])
        assert np.all(np.abs(out - noisy[perm]) <= bounds[perm])
        assert_symmetric(out)
        # what was on an axis is on it again
        np.testing.assert_array_equal(out.real == 0, exact[perm].real == 0)
        np.testing.assert_array_equal(out.imag == 0, exact[perm].imag == 0)


def test_snap_zeros_is_honest():
    # real part beyond the bound: stays off the axis; imaginary part within
    out = snap_zeros([complex(3e-9, 1e-12), complex(1e-12, 5.0)], [1e-10, 1e-10])
    assert bits(out[0].imag) == bits(0.0) and out[0].real == 3e-9
    assert bits(out[1].real) == bits(0.0) and out[1].imag == 5.0
    # a "pair" too far apart for its bounds is not averaged
    z = np.array([complex(1, 2), complex(1 + 1e-9, -2)])
    np.testing.assert_array_equal(snap_zeros(z, [1e-12, 1e-12]), z)
    # averaged where it is honest: exact conjugates
    out = snap_zeros(z, [1e-8, 1e-8])
    assert out[0] == out[1].conjugate() and abs(out[0] - z[0]) <= 1e-8
    # no bound: nothing moves
    z = np.array([complex(1e-300, 1.0), complex(1e-300, -1.0)])
    np.testing.assert_array_equal(snap_zeros(z, [np.inf, np.nan]), z)
    # both parts within, but the origin is farther than the bound: one axis only
    out = snap_zeros([complex(0.8e-10, 0.8e-10)], [1e-10])
    assert abs(out[0] - complex(0.8e-10, 0.8e-10)) <= 1e-10
    assert (out[0].real == 0) != (out[0].imag == 0)


def test_api_is_default_compatible(rng):
    v = random_values(rng, 3)
    old = Zeros(np.array([1j, -1j]), np.zeros(2), "by hand")
    assert old.error_bounds is None and old.relative_error_bounds is None
    assert not old.ill_conditioned
    assert zeros(v, refine=False).error_bounds is None
    z = zeros(v)
    assert z.error_bounds.shape == z.values.shape and np.all(z.error_bounds > 0)
    R = full_model(3).system_matrix(v)
    w = reference_frequency(v, 3)
    three = matrix_polynomial_roots(R, w)
    four = matrix_polynomial_roots(R, w, with_bounds=True)
    assert len(three) == 3 and len(four) == 4
    assert three[2] == four[2]
    for (k, r) in match(four[0], three[0]):
        assert abs(four[0][k] - r) <= four[3][k]
    ill = Zeros(np.array([10.0 + 0j]), np.zeros(1), "x", 0, np.array([1e-4]))
    assert ill.ill_conditioned
    at_origin = Zeros(np.array([0j, 10.0 + 0j]), np.zeros(2), "x", 0,
                      np.array([1e-12, 1e-12]))
    assert not at_origin.ill_conditioned
    assert math.isclose(at_origin.relative_error_bounds[0], 1e-13)


def test_mpmath_zeros_are_the_rounded_reference(rng):
    """At 40 digits the zeros are the reference rounded to doubles, then
    snapped: errors below the bound of eps |z|."""
    v = random_values(rng, 4)
    ref = reference_zeros(v, dps=60)
    zs = zeros_mpmath(v, 40)
    assert_contains(zs, ref)
    assert np.all(zs.relative_error_bounds <= 2 * np.finfo(float).eps)
    with mp.workdps(60):
        for k, r in match(zs.values, ref):
            assert abs(mpc(zs.values[k]) - r) <= np.finfo(float).eps * abs(r)
