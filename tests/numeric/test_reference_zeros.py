"""Tests of the high-precision zero reference (tests/reference_zeros.py).

The reference numerator ``N(p)`` of ``(RF)_b[delta; delta_c'']`` (Hofmann &
Kezer 1962, Equation Summary 1) and its zeros are checked by routes that share
no code with it: the successive form of Eqs. 1-7, the numeric A-1 solve of
``tests/reference_a1.py``, conjugate symmetry, the paper's Observation 4 and
``numpy.roots``.  The twenty-mode test prints (outside pytest's capture) how
far ``numpy.roots`` is off.
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from mpmath import mp, mpf
from reference_a1 import a1_response
from reference_zeros import (
    numerator_coefficients,
    reference_zeros,
    successive_numerators,
    verify_zeros,
)

FLAGS_OFF = {"aero": False, "thrust_coupling": False, "nozzle_coupling": False}
MODE_KEYS = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")


def make_values(seed: int, n: int, **fixed: float) -> dict[str, float]:
    """A random plausible vehicle as a flat float dict.

    Parameters
    ----------
    seed : int
        Seed of :func:`numpy.random.default_rng`.
    n : int
        Number of bending modes.
    **fixed : float
        Entries overriding the random draw.

    Returns
    -------
    dict
        ``T, m, I, l_g, m_n, l_n, I_n, SR_rd`` and ``omega_i, zeta_i, phi_g_i,
        lambda_g_i, lambda_rg_i, lambda_ig_i`` for ``i = 1..n``.
    """
    rng = np.random.default_rng(seed)
    u = rng.uniform

    def sgn() -> float:
        return float(rng.choice([-1.0, 1.0]))

    v = {
        "T": u(3e5, 3e6),
        "m": u(2e4, 2e5),
        "I": u(5e5, 2e7),
        "l_g": u(4, 20),
        "m_n": u(100, 1500),
        "l_n": u(0.2, 1.5),
        "SR_rd": u(0.05, 1.0),
    }
    v["I_n"] = v["m_n"] * v["l_n"] ** 2 * u(1.0, 3.0)
    for i, om in enumerate(np.sort(u(10, 150, n)), start=1):
        v[f"omega_{i}"] = om
        v[f"zeta_{i}"] = u(0, 0.03)
        v[f"phi_g_{i}"] = sgn() * u(0.5, 2.5)
        for k in ("lambda_g", "lambda_rg", "lambda_ig"):
            v[f"{k}_{i}"] = sgn() * u(0.02, 0.4)
    v.update(fixed)
    return {k: float(x) for k, x in v.items()}


def n_of(values: dict) -> int:
    """Number of modes of a value dict."""
    return sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())


def a1_params(values: dict) -> dict:
    """The ``tests/reference_a1.py`` parameter layout of a value dict."""
    p = {k: values[k] for k in ("T", "m", "I", "l_g", "m_n", "l_n", "I_n", "SR_rd")}
    p.update(omega_n=60.0, zeta_n=0.5, V=900.0, a_x=20.0)
    p["modes"] = [
        {k: values[f"{k}_{i}"] for k in MODE_KEYS} for i in range(1, n_of(values) + 1)
    ]
    return p


def rigid_term(values: dict, p: complex) -> complex:
    """``S_theta (1 + p^2/omega_z0^2)(1 + SR_rd p) / p^2`` in double precision."""
    T, m, I, l_g = (values[k] for k in ("T", "m", "I", "l_g"))
    m_n, l_n, I_n, sr = (values[k] for k in ("m_n", "l_n", "I_n", "SR_rd"))
    s_theta = -(T * l_g / I) * (1 + m_n * l_n / (m * l_g))
    wz0_sq = -s_theta * I / (I_n + m_n * l_n * l_g)
    return s_theta * (1 + p**2 / wz0_sq) * (1 + sr * p) / p**2


def rel_coeff_diff(a: list, b: list) -> mpf:
    """Largest coefficient-wise relative difference of two polynomials."""
    assert len(a) == len(b)
    with mp.workdps(60):
        return max(abs(x - y) / max(abs(x), abs(y)) for x, y in zip(a, b, strict=True))


def match(zs: list, ws: list) -> float:
    """Largest relative distance after nearest-neighbour one-to-one matching."""
    assert len(zs) == len(ws)
    rest = [complex(w) for w in ws]
    worst = 0.0
    for z in (complex(z) for z in zs):
        k = min(range(len(rest)), key=lambda j: abs(rest[j] - z))
        worst = max(worst, abs(rest.pop(k) - z) / abs(z))
    return worst


def mp_match(zs: list, ws: list) -> mpf:
    """:func:`match` at mpmath precision (no rounding to double)."""
    assert len(zs) == len(ws)
    with mp.workdps(60):
        rest = list(ws)
        worst = mpf(0)
        for z in zs:
            k = min(range(len(rest)), key=lambda j: abs(rest[j] - z))
            worst = max(worst, abs(rest.pop(k) - z) / abs(z))
        return worst


# ---------------------------------------------------------------- (a) two forms
@pytest.mark.parametrize("n", [1, 2, 3, 5])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sum_and_successive_forms_agree(n: int, seed: int) -> None:
    v = make_values(100 * n + seed, n)
    c = numerator_coefficients(v)
    succ = successive_numerators(v)
    assert len(succ) == n + 1
    assert [len(q) for q in succ] == [2 * j + 4 for j in range(n + 1)]
    assert c[0] == 1 and len(c) == 2 * n + 4
    assert rel_coeff_diff(c, succ[-1]) < 1e-40


@pytest.mark.parametrize("seed", [0, 1])
def test_successive_partial_numerators_are_fewer_mode_numerators(seed: int) -> None:
    """``N_j`` is the sum-form numerator of the vehicle keeping modes 1..j."""
    n = 4
    v = make_values(7 + seed, n)
    succ = successive_numerators(v)
    for j in range(n + 1):
        vj = {k: x for k, x in v.items() if not k[-1].isdigit() or int(k[-1]) <= j}
        assert rel_coeff_diff(numerator_coefficients(vj), succ[j]) < 1e-40


# ------------------------------------------------------------ (b) A-1 solve
@pytest.mark.parametrize("n", [1, 2, 3, 5])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_zeros_null_the_a1_relating_function(n: int, seed: int) -> None:
    v = make_values(200 * n + seed, n)
    params = a1_params(v)
    zs = reference_zeros(v)
    for z in zs:
        zc = complex(z)
        rf = a1_response(params, zc, **FLAGS_OFF)["delta_c2"]
        assert abs(rf) <= 1e-7 * abs(rigid_term(v, zc)), zc
    # away from the zeros the same quantity is not small
    p0 = complex(0.3, 1.0) * abs(complex(zs[0]))
    rf0 = a1_response(params, p0, **FLAGS_OFF)["delta_c2"]
    assert abs(rf0) > 1e-3 * abs(rigid_term(v, p0))


def test_zeros_null_the_a1_relating_function_in_mpmath() -> None:
    """The A-1 solve at 50 digits confirms the zeros far beyond double."""
    v = make_values(11, 2)
    params = a1_params(v)
    for z in reference_zeros(v):
        r = a1_response(params, z, dps=50, **FLAGS_OFF)
        with mp.workdps(50):
            p = mpmath.mpc(z)
            rigid = r["theta_bar"] * (1 + mpf(v["SR_rd"]) * p)
            assert abs(r["delta_c2"]) <= mpf(10) ** -40 * abs(rigid)


# --------------------------------------------------- (c) count and symmetry
@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_zero_count_and_conjugate_symmetry(n: int) -> None:
    v = make_values(300 + n, n)
    zs = reference_zeros(v)
    assert len(zs) == 2 * n + 3
    with mp.workdps(60):
        assert mp_match(zs, [mpmath.conj(z) for z in zs]) < 1e-40
        keys = [(z.imag, z.real) for z in zs]
    assert keys == sorted(keys)
    res = verify_zeros(v, zs)
    assert all(r < 1e-40 and e < 1e-40 for r, e in res)


# --------------------------------------------------- (d) Observation 4
@pytest.mark.parametrize("n", [1, 2, 3])
def test_observation_4(n: int) -> None:
    base = make_values(400 + n, n)
    same = {f"lambda_rg_{i}": base[f"lambda_ig_{i}"] for i in range(1, n + 1)}
    v = {**base, **same}
    sr = v["SR_rd"]
    with mp.workdps(60):
        target = mpf(-1) / mpf(sr)
        zs = reference_zeros(v)
        assert min(abs(z - target) for z in zs) < 1e-45 * abs(target)
        # also undamped: the rest are symmetric about the imaginary axis
        v0 = {**v, **{f"zeta_{i}": 0.0 for i in range(1, n + 1)}}
        zs0 = reference_zeros(v0)
        k = min(range(len(zs0)), key=lambda j: abs(zs0[j] - target))
        assert abs(zs0[k] - target) < 1e-45 * abs(target)
        rest = zs0[:k] + zs0[k + 1 :]
        assert mp_match(rest, [-mpmath.conj(z) for z in rest]) < 1e-40
        # and N = (1 + SR p) E(p) with E even in p (synthetic division)
        c = numerator_coefficients(v0)
        q = [c[0]]
        for ck in c[1:]:
            q.append(ck - mpf(sr) * q[-1])
        assert abs(q.pop()) < 1e-45 * abs(c[-1])  # zero remainder
        rho = abs(q[0] / q[-1]) ** (mpf(1) / (len(q) - 1))
        scaled = [abs(x) * rho**k for k, x in enumerate(q)]
        assert all(s < 1e-45 * max(scaled) for s in scaled[1::2])


# --------------------------------------------------- (e) numpy.roots
def test_numpy_roots_agree_for_two_modes() -> None:
    for seed in range(5):
        v = make_values(500 + seed, 2)
        c = numerator_coefficients(v)
        zs = reference_zeros(v)
        nz = np.roots([float(x) for x in reversed(c)])
        assert match(zs, list(nz)) < 1e-8


def test_twenty_modes_and_numpy_roots_report(capsys: pytest.CaptureFixture) -> None:
    v = make_values(2020, 20)
    zs = reference_zeros(v)  # verified inside at 120 digits
    assert len(zs) == 43
    c = numerator_coefficients(v)
    nz = np.roots([float(x) for x in reversed(c)])
    rel = []
    for z in zs:
        zc = complex(z)
        rel.append(min(abs(w - zc) for w in nz) / abs(zc))
    res = verify_zeros(v, zs)
    with capsys.disabled():
        print(
            f"\n[n=20] {len(zs)} zeros, |z| in [{min(abs(complex(z)) for z in zs):.3g},"
            f" {max(abs(complex(z)) for z in zs):.3g}] rad/s;"
            f" reference forward error <= {float(max(e for _, e in res)):.2e};"
            f" numpy.roots relative error: max {max(rel):.2e},"
            f" median {float(np.median(rel)):.2e}"
        )


# --------------------------------------------------- edge cases
def test_zero_tail_wags_dog_term() -> None:
    """``l_i = 0`` exactly: ``1/omega_zi^2 = 0``."""
    v = make_values(600, 2, m_n=1000.0, l_n=0.5, I_n=500.0)
    v["lambda_g_1"] = v["phi_g_1"]  # l_1 = 0.5 phi - 0.5 lambda = 0 exactly
    assert (
        rel_coeff_diff(numerator_coefficients(v), successive_numerators(v)[-1]) < 1e-40
    )
    zs = reference_zeros(v)
    assert len(zs) == 7
    params = a1_params(v)
    for z in zs:
        rf = a1_response(params, complex(z), **FLAGS_OFF)["delta_c2"]
        assert abs(rf) <= 1e-7 * abs(rigid_term(v, complex(z)))


def test_zero_integrating_gyro_slope() -> None:
    """``lambda_ig_j = 0``: the successive form's fallback for ``K_j B_j``."""
    v = make_values(601, 3, lambda_ig_2=0.0)
    assert (
        rel_coeff_diff(numerator_coefficients(v), successive_numerators(v)[-1]) < 1e-40
    )
    zs = reference_zeros(v)
    assert len(zs) == 9
    params = a1_params(v)
    for z in zs:
        rf = a1_response(params, complex(z), **FLAGS_OFF)["delta_c2"]
        assert abs(rf) <= 1e-7 * abs(rigid_term(v, complex(z)))


def test_no_rate_gyro_drops_one_zero_to_infinity() -> None:
    """``SR_rd = 0``: the leading coefficient vanishes exactly."""
    n = 2
    v = make_values(602, n, SR_rd=0.0)
    c = numerator_coefficients(v)
    assert len(c) == 2 * n + 3
    assert len(successive_numerators(v)[-1]) == 2 * n + 4
    assert successive_numerators(v)[-1][-1] == 0
    zs = reference_zeros(v)
    assert len(zs) == 2 * n + 2
    params = a1_params(v)
    for z in zs:
        rf = a1_response(params, complex(z), **FLAGS_OFF)["delta_c2"]
        assert abs(rf) <= 1e-7 * abs(rigid_term(v, complex(z)))


def test_float_level_cancellation_of_leading_coefficient() -> None:
    """A leading coefficient cancelled only to float level is kept by default
    (a genuine, huge zero) and stripped with a looser ``lead_rtol``."""
    v = make_values(603, 1)
    # top coefficient of N, n = 1: SR [iz0 d2 - r2 lam_rg] = 0 for this lam_rg
    T, m, I, l_g = (v[k] for k in ("T", "m", "I", "l_g"))
    m_n, l_n, I_n = (v[k] for k in ("m_n", "l_n", "I_n"))
    om, phi, lam = v["omega_1"], v["phi_g_1"], v["lambda_g_1"]
    I_E = I_n + m_n * l_n * l_g
    s_theta = -(T * l_g / I) * (1 + m_n * l_n / (m * l_g))
    a_bar = 1 - T * phi * lam / (m * om**2)
    l_1 = l_n * phi - (I_n / m_n) * lam
    iz0 = -I_E / (s_theta * I)
    d2 = 1 / (a_bar * om**2)
    r2 = -m_n * l_1 / (m * om**2 * a_bar * s_theta)
    v["lambda_rg_1"] = iz0 * d2 / r2
    c = numerator_coefficients(v)
    assert len(c) == 6
    with mp.workdps(60):
        assert abs(c[-1]) < 1e-12 * abs(c[-2])  # cancelled to ~float level
    zs = reference_zeros(v)
    assert len(zs) == 5
    assert max(abs(complex(z)) for z in zs) > 1e8
    assert len(numerator_coefficients(v, lead_rtol=1e-10)) == 5
    assert len(reference_zeros(v, rtol=1e-6, lead_rtol=1e-10)) == 4


def test_verification_rejects_a_wrong_zero() -> None:
    v = make_values(604, 2)
    zs = reference_zeros(v)
    with mp.workdps(60):
        bad = list(zs)
        bad[0] = bad[0] * (1 + mpf(10) ** -20)
    res = verify_zeros(v, bad)
    assert res[0][0] > 1e-25 and res[0][1] > 1e-25
    assert all(r < 1e-40 and e < 1e-40 for r, e in res[1:])
