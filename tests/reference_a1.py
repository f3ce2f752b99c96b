"""Independent numeric reference for Equation Summary A-1 of Hofmann & Kezer (1962).

The unsimplified flexible-booster equations A1-1 ... A1-10 are written out
directly from the paper as a linear algebraic system at a fixed complex Laplace
value ``p`` and solved with :func:`numpy.linalg.solve` (or with
:func:`mpmath.lu_solve` at a chosen precision).  This module deliberately does
not import ``booster_sym``; it exists to check that package.

Machine-reading corrections applied to the printed A-1: the ``[l]`` before
``v`` in A1-6 and before ``w`` in A1-7 is the digit 1, and ``[rho]`` in A1-10
is the Laplace operator ``p``.  Generalized mass of every mode is ``m``;
``l_i = l_n phi_gi - (I_n / m_n) lambda_gi`` and ``I_E = I_n + m_n l_n l_g``.

Unknown ordering: ``a_z, alpha, theta, v, w, u_g, psi_g, q_1 .. q_n, delta``.
``u_g`` and ``psi_g`` are kept as unknowns defined by the full A1-6 / A1-7,
but wherever they appear in another equation they are expanded into their
rigid part (``v``, ``w``) and their bending part (``q_j``) so that the
simplifying assumptions of Appendix A can drop individual coupling terms.
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np

_AERO_KEYS = ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta")


def a1_system(
    params: dict,
    p: Any,
    *,
    aero: bool = True,
    thrust_coupling: bool = True,
    nozzle_coupling: bool = True,
    input: str = "delta",
    num: Any = float,
    drag: str = "physics",
) -> tuple[list[list[Any]], list[Any], list[str]]:
    """Assemble the A-1 system ``A x = b`` at the Laplace value ``p``.

    Parameters
    ----------
    params : dict
        Booster constants (see :func:`a1_response`).
    p : complex or mpmath.mpc
        Laplace variable.
    aero, thrust_coupling, nozzle_coupling : bool
        Keep (True) or drop (False) the coupling groups of Appendix A.
    input : {"delta", "delta_a"}
        Which quantity is the unit input.
    num : callable
        Converter applied to every float parameter (``float`` or ``mpmath.mpf``).
    drag : {"physics", "printed"}
        A1-1's w term: ``(CNa - CD) w`` (the physics, erratum A1-1-drag-sign) or
        ``(CNa + CD) w`` as printed.

    Returns
    -------
    A : list of list
        Coefficient matrix, one row per equation.
    b : list
        Right-hand side for a unit input.
    names : list of str
        Unknown names in column order.
    """
    if input not in ("delta", "delta_a"):
        raise ValueError(f"input must be 'delta' or 'delta_a', not {input!r}")
    g = {k: num(params.get(k, 0.0)) for k in _AERO_KEYS}
    T, m, I, l_g = (num(params[k]) for k in ("T", "m", "I", "l_g"))
    m_n, l_n, I_n = (num(params[k]) for k in ("m_n", "l_n", "I_n"))
    w_n, z_n = num(params["omega_n"]), num(params["zeta_n"])
    CNa, CD = (g["CNa_qS"], g["CD_qS"]) if aero else (num(0), num(0))
    l_p, V, a_x, gcb = g["l_p"], g["V"], g["a_x"], g["g_cos_beta"]
    modes = params["modes"]
    n = len(modes)
    phi = [num(md["phi_g"]) for md in modes]
    lam = [num(md["lambda_g"]) for md in modes]
    I_E = I_n + m_n * l_n * l_g
    l_i = [l_n * phi[j] - (I_n / m_n) * lam[j] for j in range(n)]

    names = ["a_z", "alpha", "theta", "v", "w", "u_g", "psi_g"]
    names += [f"q_{j + 1}" for j in range(n)] + ["delta"]
    AZ, AL, TH, V_, W, UG, PG = range(7)
    Q = [7 + j for j in range(n)]
    DL = 7 + n
    N = 8 + n
    zero = num(0) * p
    A = [[zero] * N for _ in range(N)]
    b = [zero] * N

    def add_ug(r: int, c: Any, keep: Any) -> None:
        """Add ``c * u_g`` to row r; bending term j kept when keep(j)."""
        A[r][V_] += c
        A[r][W] += c * l_g
        for j in range(n):
            if keep(j):
                A[r][Q[j]] += c * phi[j]

    def add_psig(r: int, c: Any, keep: Any) -> None:
        """Add ``c * psi_g`` to row r; bending term j kept when keep(j)."""
        A[r][W] += c
        for j in range(n):
            if keep(j):
                A[r][Q[j]] -= c * lam[j]

    tc = (lambda j: True) if thrust_coupling else (lambda j: False)
    nc = (lambda j: True) if nozzle_coupling else (lambda j: False)

    # A1-1  m a_z = CNa a - m g cb th + (CNa -+ CD) w - T psi_g - T delta
    # (issue 13: the axial force along the centre line turned by w has the
    # normal component -CD w; the print has +CD, kept as drag="printed")
    if drag not in ("physics", "printed"):
        raise ValueError(f"drag must be 'physics' or 'printed', not {drag!r}")
    r = 0
    A[r][AZ] += m
    A[r][AL] -= CNa
    A[r][TH] += m * gcb
    A[r][W] -= CNa - CD if drag == "physics" else CNa + CD
    add_psig(r, T, tc)
    A[r][DL] += T
    # A1-2  a_z = (V p + a_x) alpha - V p theta
    r = 1
    A[r][AZ] += 1
    A[r][AL] -= V * p + a_x
    A[r][TH] += V * p
    # A1-3  I p^2 th = -CNa l_p a + CD v - CNa l_p w + T u_g - T l_g psi_g - T l_g d
    r = 2
    A[r][TH] += I * p**2
    A[r][AL] += CNa * l_p
    A[r][V_] -= CD
    A[r][W] += CNa * l_p
    add_ug(r, -T, tc)
    add_psig(r, T * l_g, tc)
    A[r][DL] += T * l_g
    # A1-4  m v = -l_n m_n delta ;  A1-5  I w = -I_E delta
    A[3][V_] += m
    A[3][DL] += l_n * m_n
    A[4][W] += I
    A[4][DL] += I_E
    # A1-6  u_g = v + l_g w + sum phi q ;  A1-7  psi_g = w - sum lambda q
    A[5][UG] += 1
    add_ug(5, -1, lambda j: True)
    A[6][PG] += 1
    add_psig(6, -1, lambda j: True)
    # A1-8  m(p^2 + 2 z w p + w^2) q_i = -(T + CD) lam_i v - T phi_i psi_g
    #                                    - (m_n l_i p^2 + T phi_i) delta
    for i, md in enumerate(modes):
        r = 7 + i
        wi, zi = num(md["omega"]), num(md["zeta"])
        A[r][Q[i]] += m * (p**2 + 2 * zi * wi * p + wi**2)
        A[r][V_] += (T + CD) * lam[i]
        add_psig(r, T * phi[i], lambda j, i=i: j == i or thrust_coupling)
        A[r][DL] += m_n * l_i[i] * p**2 + T * phi[i]
    r = DL
    if input == "delta":
        A[r][DL] += 1
        b[r] += 1
    else:
        # A1-9  I_n(p^2 + 2 z_n w_n p + w_n^2) d = w_n^2 I_n d_a - l_n m_n a_z
        #   - (I_E p^2 + l_n m_n g cb) th + (T + CD) v - l_n m_n p^2 u_g
        #   - (I_n p^2 + (m_n l_n / m)(T + CD)) psi_g
        A[r][DL] += I_n * (p**2 + 2 * z_n * w_n * p + w_n**2)
        A[r][AZ] += l_n * m_n
        A[r][TH] += I_E * p**2 + l_n * m_n * gcb
        A[r][V_] -= T + CD
        add_ug(r, l_n * m_n * p**2, nc)
        add_psig(r, I_n * p**2 + (m_n * l_n / m) * (T + CD), nc)
        b[r] += w_n**2 * I_n
    return A, b, names


def a1_response(
    params: dict,
    p: complex,
    *,
    aero: bool = True,
    thrust_coupling: bool = True,
    nozzle_coupling: bool = True,
    input: str = "delta",
    dps: int | None = None,
    drag: str = "physics",
) -> dict:
    """Solve Equation Summary A-1 at ``p`` for the response per unit input.

    Parameters
    ----------
    params : dict
        Float keys ``T, m, I, l_g, m_n, l_n, I_n, omega_n, zeta_n, SR_rd,
        CNa_qS, CD_qS, l_p, V, a_x, g_cos_beta`` (aero keys default to 0) and
        ``"modes"``: a list of dicts with ``omega, zeta, phi_g, lambda_g,
        lambda_rg, lambda_ig`` (mode i is list index + 1).
    p : complex
        Laplace variable.
    aero : bool
        False drops every term containing ``C_N_alpha qS`` or ``C_D qS``.
    thrust_coupling : bool
        False drops, after substituting A1-6/A1-7, the thrust terms in ``q_j``
        of A1-1 and A1-3 and those in ``q_j, j != i`` of the mode-i A1-8.
    nozzle_coupling : bool
        False drops the ``q_j`` terms coming from ``u_g`` and ``psi_g`` in A1-9.
    input : {"delta", "delta_a"}
        Unit input: nozzle angle (A1-1..A1-8) or actuator output (adds A1-9).
    dps : int, optional
        If given, solve with mpmath at this many decimal digits and return
        ``mpmath.mpc`` values.
    drag : {"physics", "printed"}
        A1-1's drag term (:func:`a1_system`).

    Returns
    -------
    dict
        Ratios response / input: ``a_z, alpha, theta, theta_bar, v, w, u_g,
        psi_g, q`` (list), ``delta``, ``theta_dot_rg``, ``theta_dot_ig`` and
        ``delta_c2 = theta_dot_ig / p + SR_rd * theta_dot_rg``.
    """
    kw = {
        "aero": aero,
        "thrust_coupling": thrust_coupling,
        "nozzle_coupling": nozzle_coupling,
        "input": input,
        "drag": drag,
    }
    if dps is None:
        pc = complex(p)
        A, b, names = a1_system(params, pc, num=float, **kw)
        sol = np.linalg.solve(np.array(A, dtype=complex), np.array(b, dtype=complex))
        x = [complex(v) for v in sol]
        return _collect(params, pc, x, names, float)
    with mpmath.workdps(dps):
        pm = mpmath.mpc(p)
        A, b, names = a1_system(params, pm, num=mpmath.mpf, **kw)
        sol = mpmath.lu_solve(mpmath.matrix(A), mpmath.matrix(b))
        x = [sol[k] for k in range(len(names))]
        return _collect(params, pm, x, names, mpmath.mpf)


def _collect(params: dict, p: Any, x: list, names: list[str], num: Any) -> dict:
    """Build the output dictionary from the solution vector ``x``."""
    s = dict(zip(names, x, strict=True))
    modes = params["modes"]
    q = [s[f"q_{j + 1}"] for j in range(len(modes))]
    out = {k: s[k] for k in ("a_z", "alpha", "theta", "v", "w", "u_g", "psi_g")}
    out["q"] = q
    out["delta"] = s["delta"]
    out["theta_bar"] = s["theta"] + s["w"]
    for gyro in ("rg", "ig"):
        # A1-10  theta_dot = p theta + p w - sum p lambda_i q_i
        td = p * out["theta_bar"]
        for md, qj in zip(modes, q, strict=True):
            td -= p * num(md[f"lambda_{gyro}"]) * qj
        out[f"theta_dot_{gyro}"] = td
    sr = num(params.get("SR_rd", 0.0))
    out["delta_c2"] = out["theta_dot_ig"] / p + sr * out["theta_dot_rg"]
    return out
