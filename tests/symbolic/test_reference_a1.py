"""Tests of the independent A-1 reference (tests/reference_a1.py).

The reference is checked against hand-derived closed forms (Eq. A2-1 .. A2-6,
Fig. 2 and Eq. 1-1 of Hofmann & Kezer 1962), against its own mpmath variant,
against the printed A-1 equations written as scalar residuals, and for the
presence / absence of bending cross coupling.
"""

from __future__ import annotations

import numpy as np
import pytest
from reference_a1 import a1_response, a1_system

FLAGS_OFF = {"aero": False, "thrust_coupling": False, "nozzle_coupling": False}


def make_params(seed: int, n_modes: int = 3) -> dict:
    """Plausible random booster constants."""
    rng = np.random.default_rng(seed)
    u = rng.uniform
    sgn = rng.choice([-1.0, 1.0], size=(n_modes, 4))
    omegas = np.sort(u(15.0, 90.0, n_modes))
    modes = [
        {
            "omega": omegas[k],
            "zeta": u(0.005, 0.02),
            "phi_g": sgn[k, 0] * u(1.0, 2.0),
            "lambda_g": sgn[k, 1] * u(0.02, 0.3),
            "lambda_rg": sgn[k, 2] * u(0.02, 0.3),
            "lambda_ig": sgn[k, 3] * u(0.02, 0.3),
        }
        for k in range(n_modes)
    ]
    return {
        "T": u(0.8e6, 1.2e6),
        "m": u(6e4, 8e4),
        "I": u(2.5e6, 3.5e6),
        "l_g": u(8, 12),
        "m_n": u(350, 450),
        "l_n": u(0.5, 0.7),
        "I_n": u(300, 400),
        "omega_n": u(60, 80),
        "zeta_n": u(0.4, 0.6),
        "SR_rd": u(0.2, 0.4),
        "CNa_qS": -u(0.8e6, 1.2e6),
        "CD_qS": -u(1.5e5, 2.5e5),
        "l_p": u(4, 6),
        "V": u(800, 1000),
        "a_x": u(15, 25),
        "g_cos_beta": u(3, 7),
        "modes": modes,
    }


def random_p(seed: int, k: int = 5) -> list[complex]:
    """Random complex Laplace values with moduli between 1 and 120 rad/s."""
    rng = np.random.default_rng(seed)
    r, ph = rng.uniform(1, 120, k), rng.uniform(-np.pi, np.pi, k)
    return list(r * np.exp(1j * ph))


def derived(P: dict) -> dict:
    """Constants of A-2 / Fig. 2 derived by hand from A-1 with all flags False."""
    I_E = P["I_n"] + P["m_n"] * P["l_n"] * P["l_g"]
    S = -(P["T"] * P["l_g"] / P["I"]) * (1 + P["m_n"] * P["l_n"] / (P["m"] * P["l_g"]))
    li = [
        P["l_n"] * md["phi_g"] - P["I_n"] / P["m_n"] * md["lambda_g"]
        for md in P["modes"]
    ]
    return {"I_E": I_E, "S": S, "wz0sq": -S * P["I"] / I_E, "l_i": li}


def close(a: complex, b: complex, rtol: float = 1e-9) -> bool:
    """Relative closeness of two complex numbers."""
    return abs(a - b) <= rtol * max(abs(a), abs(b))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_closed_forms_all_flags_off(seed: int) -> None:
    """(a) Flags off, input delta: A2-1..A2-4, A2-6, Fig. 2 and Eq. 1-1."""
    P = make_params(seed)
    d = derived(P)
    T, m, I, I_E, S = P["T"], P["m"], P["I"], d["I_E"], d["S"]
    m_n, l_n, g = P["m_n"], P["l_n"], P["g_cos_beta"]
    for p in random_p(seed + 100):
        r = a1_response(P, p, input="delta", **FLAGS_OFF)
        assert close(r["delta"], 1.0)
        assert close(r["w"], -I_E / I) and close(r["v"], -l_n * m_n / m)
        assert close(r["theta"], S / p**2)  # A2-3
        assert close(r["theta_bar"], S * (1 + p**2 / d["wz0sq"]) / p**2)  # Fig. 2
        az = -g * r["theta"] - T / m * (1 - I_E / I)  # A2-1
        assert close(r["a_z"], az)
        assert close(
            r["alpha"], (az + P["V"] * p * r["theta"]) / (P["V"] * p + P["a_x"])
        )
        dc2 = S * (1 + p**2 / d["wz0sq"]) / p**2 * (1 + p * P["SR_rd"])
        for i, md in enumerate(P["modes"]):
            ph, la, wi, zi = md["phi_g"], md["lambda_g"], md["omega"], md["zeta"]
            num = (
                T * la * m_n * l_n / m
                - T * ph * (1 - I_E / I)
                - p**2 * m_n * d["l_i"][i]
            )
            den = m * (p**2 + 2 * zi * wi * p + wi**2) - T * ph * la
            assert close(r["q"][i], num / den)  # A2-4
            # Fig. 2 form: S_q (1 + p^2/wz_i^2) / (1 + 2 z p/(a w) + p^2/(a w^2))
            n0 = T * ph * (1 - I_E / I) - T / m * la * m_n * l_n
            wzi2 = n0 / (m_n * d["l_i"][i])
            abar = 1 - T * ph * la / (m * wi**2)
            Sq = -n0 / (m * wi**2 * abar)
            fig2 = (
                Sq
                * (1 + p**2 / wzi2)
                / (1 + 2 * zi / (abar * wi) * p + p**2 / (abar * wi**2))
            )
            assert close(r["q"][i], fig2)
            # Eq. 1-1 (sign of the mode term as in 1-2, 1-3c, 1-5: minus)
            dc2 -= (
                md["lambda_ig"]
                * fig2
                * (1 + p * P["SR_rd"] * md["lambda_rg"] / md["lambda_ig"])
            )
        td = (
            p * r["theta"]
            - p * I_E / I
            - sum(  # A2-6
                p * md["lambda_rg"] * q
                for md, q in zip(P["modes"], r["q"], strict=True)
            )
        )
        assert close(r["theta_dot_rg"], td)
        assert close(r["delta_c2"], dc2)


@pytest.mark.parametrize("inp", ["delta", "delta_a"])
def test_numpy_vs_mpmath(inp: str) -> None:
    """(b) Full case (all couplings, aero on): double vs 50-digit solve."""
    P = make_params(7)
    for p in random_p(8, 4):
        rn = a1_response(P, p, input=inp)
        rm = a1_response(P, p, input=inp, dps=50)
        for key, val in rn.items():
            vals = val if isinstance(val, list) else [val]
            refs = rm[key] if isinstance(val, list) else [rm[key]]
            for a, b in zip(vals, refs, strict=True):
                assert close(a, complex(b), 1e-10), key


@pytest.mark.parametrize("seed", [4, 5])
def test_nozzle_equation_a2_5(seed: int) -> None:
    """(c) Input delta_a, all flags off: delta/delta_a is A2-5; g cancels."""
    P = make_params(seed)
    d = derived(P)
    I_n, w_n, z_n, I_E = P["I_n"], P["omega_n"], P["zeta_n"], d["I_E"]
    m_n, l_n = P["m_n"], P["l_n"]
    for p in random_p(seed + 200):
        den = (
            I_n * (p**2 + 2 * z_n * w_n * p + w_n**2)
            + d["S"] * I_E
            - p**2 * (m_n**2 * l_n**2 / P["m"] + I_E**2 / P["I"])
        )
        ref = I_n * w_n**2 / den
        for gcb in (0.0, 5.0, 9.81):
            r = a1_response({**P, "g_cos_beta": gcb}, p, input="delta_a", **FLAGS_OFF)
            assert close(r["delta"], ref)
        # nozzle coupled to bending: g still cancels, q_i/delta is still A2-4
        flags = dict(FLAGS_OFF, nozzle_coupling=True)
        r0 = a1_response({**P, "g_cos_beta": 0.0}, p, input="delta_a", **flags)
        r1 = a1_response({**P, "g_cos_beta": 9.81}, p, input="delta_a", **flags)
        q_per_d = [q / r1["delta"] for q in r1["q"]]
        rd = a1_response(P, p, input="delta", **FLAGS_OFF)
        assert all(close(a, b) for a, b in zip(q_per_d, rd["q"], strict=True))
        assert close(r0["delta"], r1["delta"])


@pytest.mark.parametrize("inp", ["delta", "delta_a"])
@pytest.mark.parametrize("flags", [{}, FLAGS_OFF, {"thrust_coupling": False}])
def test_residual(inp: str, flags: dict) -> None:
    """(d) Matrix residual, and the printed A-1 as scalar residuals (full case)."""
    P = make_params(9)
    for p in random_p(10, 3):
        A, b, names = a1_system(P, p, input=inp, **flags)
        A, b = np.array(A, dtype=complex), np.array(b, dtype=complex)
        r = a1_response(P, p, input=inp, **flags)
        x = np.array([r[k] for k in names[:7]] + r["q"] + [r["delta"]])
        scale = np.abs(A) @ np.abs(x) + np.abs(b)
        # issue 13: with the physics drag sign in A1-1 these random data round
        # to 1.08e-12 in the A1-2 row (1e-12 before, with the printed sign):
        # a backward error of a few ulps of an 11 x 11 solve either way
        assert np.all(np.abs(A @ x - b) <= 1e-11 * scale)
    if flags:
        return
    T, m, I, l_g, m_n, l_n, I_n = (
        P[k] for k in ("T", "m", "I", "l_g", "m_n", "l_n", "I_n")
    )
    CN, CD, l_p, gc = P["CNa_qS"], P["CD_qS"], P["l_p"], P["g_cos_beta"]
    I_E, md = I_n + m_n * l_n * l_g, P["modes"]
    for p in random_p(11, 3):
        # the scalar residuals below are the printed A-1 (with A1-1's printed
        # (CNa + CD) w, erratum A1-1-drag-sign): solve the printed form (issue 13)
        r = a1_response(P, p, input=inp, drag="printed")
        az, al, th, v, w, d = (
            r[k] for k in ("a_z", "alpha", "theta", "v", "w", "delta")
        )
        q = r["q"]
        ug = v + l_g * w + sum(mo["phi_g"] * qi for mo, qi in zip(md, q, strict=True))
        pg = w - sum(mo["lambda_g"] * qi for mo, qi in zip(md, q, strict=True))
        res = [
            (m * az, CN * al - m * gc * th + (CN + CD) * w - T * pg - T * d),
            (az, (P["V"] * p + P["a_x"]) * al - P["V"] * p * th),
            (
                I * p**2 * th,
                -CN * l_p * al
                + CD * v
                - CN * l_p * w
                + T * ug
                - T * l_g * pg
                - T * l_g * d,
            ),
            (m * v, -l_n * m_n * d),
            (I * w, -I_E * d),
            (r["u_g"], ug),
            (r["psi_g"], pg),
        ]
        for mo, qi in zip(md, q, strict=True):
            li = l_n * mo["phi_g"] - I_n / m_n * mo["lambda_g"]
            lhs = m * (p**2 + 2 * mo["zeta"] * mo["omega"] * p + mo["omega"] ** 2) * qi
            res.append(
                (
                    lhs,
                    -(T + CD) * mo["lambda_g"] * v
                    - T * mo["phi_g"] * pg
                    - (m_n * li * p**2 + T * mo["phi_g"]) * d,
                )
            )
        if inp == "delta_a":
            w_n, z_n = P["omega_n"], P["zeta_n"]
            res.append(
                (
                    I_n * (p**2 + 2 * z_n * w_n * p + w_n**2) * d,
                    w_n**2 * I_n
                    - l_n * m_n * az
                    - (I_E * p**2 + l_n * m_n * gc) * th
                    + (T + CD) * v
                    - l_n * m_n * p**2 * ug
                    - (I_n * p**2 + m_n * l_n / m * (T + CD)) * pg,
                )
            )
        for lhs, rhs in res:
            assert close(lhs, rhs, 1e-8)


@pytest.mark.parametrize("inp", ["delta", "delta_a"])
def test_cross_coupling(inp: str) -> None:
    """(e) lambda_g of mode 2 reaches q_1 only through the thrust coupling."""
    P = make_params(12)
    P2 = {**P, "modes": [dict(md) for md in P["modes"]]}
    P2["modes"][1]["lambda_g"] *= 1.7
    for p in random_p(13, 3):
        a, b = a1_response(P, p, input=inp), a1_response(P2, p, input=inp)
        assert not close(a["q"][0], b["q"][0], 1e-6)
        kw = {"thrust_coupling": False, "input": inp}
        a, b = a1_response(P, p, **kw), a1_response(P2, p, **kw)
        assert close(a["q"][0] / a["delta"], b["q"][0] / b["delta"], 1e-12)
        if inp == "delta_a":  # with the nozzle coupled, mode 2 still acts via delta
            assert not close(a["q"][0], b["q"][0], 1e-6)
            kw["nozzle_coupling"] = False
            a, b = a1_response(P, p, **kw), a1_response(P2, p, **kw)
            assert close(a["q"][0], b["q"][0], 1e-12)


def test_flag_semantics() -> None:
    """Each flag removes exactly its coupling terms of the expanded A-1."""
    P = make_params(14)
    n, T, l_g, md = len(P["modes"]), P["T"], P["l_g"], P["modes"]
    phi = np.array([mo["phi_g"] for mo in md])
    lam = np.array([mo["lambda_g"] for mo in md])
    qc, dl = slice(7, 7 + n), 7 + n
    p = random_p(15, 1)[0]

    def mat(**kw: bool) -> np.ndarray:
        return np.array(a1_system(P, p, input="delta_a", **kw)[0], dtype=complex)

    full = mat()
    expect = np.zeros_like(full)
    expect[0, qc] = -T * lam  # A1-1: -T psi_g, bending part
    expect[2, qc] = -T * (phi + l_g * lam)  # A1-3: T u_g - T l_g psi_g
    expect[7 : 7 + n, qc] = -T * np.outer(phi, lam)  # A1-8: -T phi_i psi_g
    expect[7 : 7 + n, qc] *= 1 - np.eye(n)  # ... j == i (a_bar_i) is kept
    np.testing.assert_allclose(full - mat(thrust_coupling=False), expect, atol=1e-9)
    expect[:] = 0  # A1-9: -l_n m_n p^2 u_g - (I_n p^2 + m_n l_n (T + CD)/m) psi_g
    c_psi = P["I_n"] * p**2 + P["m_n"] * P["l_n"] / P["m"] * (T + P["CD_qS"])
    expect[dl, qc] = P["l_n"] * P["m_n"] * p**2 * phi - c_psi * lam
    np.testing.assert_allclose(full - mat(nozzle_coupling=False), expect, atol=1e-9)
    no_air = {**P, "CNa_qS": 0.0, "CD_qS": 0.0}
    a0 = np.array(a1_system(no_air, p, input="delta_a")[0], dtype=complex)
    np.testing.assert_array_equal(a0, mat(aero=False))
    assert np.abs(full - a0).max() > 0
