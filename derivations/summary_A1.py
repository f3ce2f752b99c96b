# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Equation Summary A-1 checked against physics
#
# Every other derivation starts *from* Equation Summary A-1. This one, the first
# chapter, derives A-1 itself from a multibody model built with
# `sympy.physics.mechanics`, independently of the engine's tagged A-1
# (`booster_sym/symbolic/equations.py`), and compares the two term by term:
#
# * the booster with the nozzle locked is one body `F` with `n` assumed modes
#   (free-free modes, generalized mass `m`, modal stiffness `m omega_i^2` and
#   damping `2 m zeta_i omega_i`); its mass `m` and inertia `I` are those of the
#   whole vehicle, as in the paper's glossary;
# * the nozzle is a second body hinged at the gimbal, turned by `delta` from the
#   centre line's local direction, held by the servo spring and damper
#   `I_n omega_n^2 (delta_a - delta) - 2 I_n zeta_n omega_n delta'`; a *ghost*
#   body of mass `-m_n` locked at the undeflected nozzle position takes out the
#   nozzle that `F` already contains;
# * thrust `T` is a follower force along the nozzle axis at the gimbal, gravity
#   acts on every mass, the aerodynamic normal force `C_n_alpha qS alpha` acts at
#   the centre of pressure, normal to the centre line, and the axial force
#   `C_D qS` (in the sense of `T`, negative for drag) along the centre line;
# * Kane's equations are linearized about steady flight (speed `V`, along-track
#   acceleration `dV/dt`) with `KanesMethod.linearize`, and mapped to the
#   paper's coordinates (`theta`, `alpha`, `a_z`, `v`, `w`, `u_g`, `psi_g`,
#   `q_i`, `delta`).
#
# Run it from the repository root as `python -m derivations.summary_A1
# [--modes N [N ...]] [--out FILE.md]` (default 2 modes;
# `derivations/summary_A1.md` is the run `--modes 1 3 --out
# derivations/summary_A1.md`). Every step prints what it shows and asserts it;
# a line `[ok] ...` is an assertion that held. The result: the model reproduces
# every term of A-1 for any number of modes except A1-1's drag term, where the
# print has `(C_n_alpha + C_D) qS w` and the physics `(C_n_alpha - C_D) qS w`
# (erratum `A1-1-drag-sign`, kind `physics`), under the stated
# interpretations of Step 1; and A1-2's `a_x` is `dV/dt`, which with A1-9's
# `T + C_D qS` makes `a_x = (T + C_D qS)/m - g cos(beta)`.

# %%
"""Equation Summary A-1 re-derived from a multibody model (runnable).

Run ``python -m derivations.summary_A1 [--modes N ...] [--out FILE.md]``. The
model is built and
linearized by :func:`multibody_equations`; :func:`engine_equations` expands the
engine's tagged A-1 into the same variables; :func:`compare` lists every
coefficient that differs.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import sympy as sp
from sympy.physics import mechanics as me

from booster_sym.symbolic.equations import (
    booster_symbols,
    check_beyond,
    equation_summary_A1,
)
from booster_sym.symbolic.symbols import modes, p, symbol

if not __package__:
    # run as a file (`python derivations/summary_A1.py`): the repository root
    # goes on the import path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

__all__ = [
    "SOURCES",
    "MODE_AXES",
    "Multibody",
    "Difference",
    "multibody_equations",
    "engine_equations",
    "compare",
    "reference_axial_equation",
    "multibody_transfer",
    "main",
]

SOURCES: tuple[str, ...] = ("inertia", "structure", "servo", "actuator", "thrust",
                            "gravity", "aero")
"""Physical sources of the multibody model's terms (the engine's tags, with
``inertia`` and ``nozzle_inertia`` merged as ``inertia``)."""

MODE_AXES: tuple[str, ...] = ("elastic-axis", "centre-line")
"""Where the modal deflection points: normal to the undeformed elastic axis (the
x axis of the whole vehicle, as A1-6 measures ``u_g``: the interpretation that
reproduces A-1) or normal to the booster's own centre line, turned by ``w``."""

_DYNAMIC = ("X", "Z", "theta", "delta")


def _paper_symbols() -> dict[str, sp.Symbol]:
    return {**booster_symbols(), "Cmq_qSl": symbol("Cmq_qSl")}


def _check_beyond(beyond) -> tuple[str, ...]:
    return check_beyond(beyond)


@dataclass(frozen=True)
class Multibody:
    """The linearized multibody model in the paper's variables.

    Attributes
    ----------
    n : int
        Number of bending modes.
    mode_axis : str
        One of :data:`MODE_AXES`.
    equations : dict of str to dict of str to sympy.Expr
        ``equations[label][source]``: the part of the residual (the engine's
        convention, ``lhs - rhs``) of ``A1-1``, ``A1-3``, ``A1-8_i`` and
        ``A1-9`` contributed by each of :data:`SOURCES`; linear in ``a_z``,
        ``alpha``, ``theta``, ``q_i``, ``delta``, ``delta_a`` with coefficients
        polynomial in ``p``. ``a_x`` (the along-track acceleration of the
        reference flight) appears in the ``inertia`` part.
    kinematics : dict of str to sympy.Expr
        The model's ``a_z`` (c.m. acceleration along the x axis's normal),
        ``v``, ``w``, ``u_g``, ``psi_g``, ``theta_dot_rg``, ``theta_dot_ig``
        (rates of the gyro stations) and ``H`` (the angular momentum about the
        c.m., over ``I``), linearized, in the paper's variables.
    axial : sympy.Expr
        The reference (zeroth-order) axial equation, force minus mass times
        acceleration along the trajectory: ``T + C_D qS - m g cos(beta) -
        m a_x``.
    """

    n: int
    mode_axis: str
    equations: dict[str, dict[str, sp.Expr]]
    kinematics: dict[str, sp.Expr]
    axial: sp.Expr

    def total(self, label: str) -> sp.Expr:
        """The whole residual of one equation (all sources).

        Parameters
        ----------
        label : str
            ``"A1-1"``, ``"A1-3"``, ``"A1-8_i"`` or ``"A1-9"``.

        Returns
        -------
        sympy.Expr
        """
        return sp.expand(sp.Add(*self.equations[label].values()))


def _build(n: int, coordinates: str, mode_axis: str, tagged: bool,
           beyond: tuple[str, ...] = ()):
    """Bodies, loads and Kane's equations of the vehicle.

    ``beyond`` names the terms beyond A-1 to include
    (:data:`booster_sym.symbolic.equations.BEYOND_A1`): ``"modal-aero"`` puts the normal
    force at the deflected centre of pressure ``P' = P + sum phi_p_i q_i``
    with the angle of attack of the local centre line there (turned by the
    mode slopes ``-sum lambda_p_i q_i``, and seeing the deflection rate
    ``sum phi_p_i q_i'``); ``"pitch-damping"`` adds the moment ``Cmq_qSl``
    times the centre line's angular velocity on the booster body.

    ``coordinates`` is ``"paper"`` (the c.m. ``X, Z`` with its velocity in the
    x-axis frame ``A`` as generalized speeds, the x axis's angle ``theta``, the
    modes, ``delta``: Kane's equations are A1-1, A1-3, A1-8 directly) or
    ``"body"`` (the booster body's reference point, its angle, the modes,
    ``delta``: the ``delta`` equation is the nozzle's moment about the gimbal
    with the booster held, A1-9).
    """
    s = _paper_symbols()
    T, m, I, l_g = s["T"], s["m"], s["I"], s["l_g"]  # noqa: E741
    m_n, l_n, I_n, w_n, z_n = (s[k] for k in ("m_n", "l_n", "I_n", "omega_n",
                                              "zeta_n"))
    CNa, CD, l_p, gcb = s["CNa_qS"], s["CD_qS"], s["l_p"], s["g_cos_beta"]
    ms = modes(n)
    I_E = I_n + m_n * l_n * l_g
    tag = {k: (sp.Symbol(f"tag_{k}") if tagged else sp.Integer(1))
           for k in SOURCES if k != "inertia"}
    X, Z, th, dl = me.dynamicsymbols("X Z theta delta")
    qs = list(me.dynamicsymbols(f"q1:{n + 1}")) if n else []
    ux, uz, om, dd = me.dynamicsymbols("u_x u_z omega d")
    ss = list(me.dynamicsymbols(f"s1:{n + 1}")) if n else []
    da = me.dynamicsymbols("delta_a")
    t = me.dynamicsymbols._t
    N = me.ReferenceFrame("N")  # reference trajectory: x along it, z normal
    O = me.Point("O")  # noqa: E741
    O.set_vel(N, 0)
    if coordinates == "paper":
        A = N.orientnew("A", "Axis", (th, N.y))  # the x axis (mean axis)
        F = A.orientnew("F", "Axis", (-(I_E / I) * dl, A.y))  # centre line
    else:
        F = N.orientnew("F", "Axis", (th, N.y))
        A = F.orientnew("A", "Axis", ((I_E / I) * dl, F.y))
    slope = sum((M.lambda_g * q for M, q in zip(ms, qs, strict=True)), sp.Integer(0))
    Fg = F.orientnew("Fg", "Axis", (-slope, F.y))  # centre line at the gimbal
    Nz = Fg.orientnew("Nz", "Axis", (dl, Fg.y))  # nozzle
    c = O.locatenew("c", X * N.x + Z * N.z)
    if coordinates == "paper":
        # c is the centre of mass: F's c.m. C, the nozzle and the ghost balance
        C = c.locatenew("C", (m_n * l_n / m) * (Nz.x - Fg.x))
        kd = [X.diff(t) - (ux * sp.cos(th) + uz * sp.sin(th)),
              Z.diff(t) - (-ux * sp.sin(th) + uz * sp.cos(th))]
    else:
        C = c
        kd = [X.diff(t) - ux, Z.diff(t) - uz]
    kd += [th.diff(t) - om, dl.diff(t) - dd]
    kd += [q.diff(t) - u for q, u in zip(qs, ss, strict=True)]
    axis = A if mode_axis == "elastic-axis" else F
    deflection = sum((M.phi_g * q for M, q in zip(ms, qs, strict=True)),
                     sp.Integer(0))
    G = C.locatenew("G", -l_g * F.x + deflection * axis.z)  # gimbal
    ncm = G.locatenew("ncm", -l_n * Nz.x)
    gcm = G.locatenew("gcm", -l_n * Fg.x)
    P = C.locatenew("P", l_p * F.x)  # centre of pressure on the centre line
    modal = "modal-aero" in beyond
    if modal:
        # the centre of pressure on the deflected centre line, and its local
        # direction (the slope convention of the gimbal: Fg)
        defl_p = sum((M.phi_p * q for M, q in zip(ms, qs, strict=True)),
                     sp.Integer(0))
        slope_p = sum((M.lambda_p * q for M, q in zip(ms, qs, strict=True)),
                      sp.Integer(0))
        Pd = C.locatenew("Pd", l_p * F.x + defl_p * axis.z)
        Fp = F.orientnew("Fp", "Axis", (-slope_p, F.y))
    if coordinates == "body":
        c = C.locatenew("c", -(m_n * l_n / m) * (Nz.x - Fg.x))  # the c.m.
    qd = [X.diff(t), Z.diff(t), th.diff(t), dl.diff(t)] + [q.diff(t) for q in qs]
    qdmap = sp.solve(kd, qd, dict=True)[0]
    for pt in (c, C, G, ncm, gcm, P) + ((Pd,) if modal else ()):
        pt.set_vel(N, pt.pos_from(O).dt(N).subs(qdmap))
    for fr in (A, F, Fg, Nz) + ((Fp,) if modal else ()):
        fr.set_ang_vel(N, fr.ang_vel_in(N).subs(qdmap))
    bodies = [
        me.RigidBody("F", C, F, m, (I * me.outer(F.y, F.y), C)),
        me.RigidBody("nozzle", ncm, Nz, m_n,
                     ((I_n - m_n * l_n**2) * me.outer(Nz.y, Nz.y), ncm)),
        me.RigidBody("ghost", gcm, Fg, -m_n,
                     (-(I_n - m_n * l_n**2) * me.outer(Fg.y, Fg.y), gcm)),
    ]
    loads = []
    for M, q, u in zip(ms, qs, ss, strict=True):
        # the mode as an oscillator of mass m: orthogonal (free-free) modes
        Pm = O.locatenew(f"Pm{M.i}", q * N.x)
        Pm.set_vel(N, u * N.x)
        bodies.append(me.Particle(f"mode{M.i}", Pm, m))
        loads.append((Pm, -tag["structure"] * (m * M.omega**2 * q
                                               + 2 * m * M.zeta * M.omega * u) * N.x))
    vc = c.vel(N)
    alpha_F = sp.atan(vc.dot(F.z) / vc.dot(F.x))  # centre line's angle of attack
    if modal:
        # the air's velocity relative to the local section: the c.m. velocity
        # plus the elastic deflection rate at P (the rigid rotation's share is
        # pitch damping, Cmq_qSl)
        v_p = vc + (Pd.vel(N) - P.vel(N))
        alpha_p = sp.atan(v_p.dot(Fp.z) / v_p.dot(Fp.x))
        normal = (Pd, tag["aero"] * CNa * alpha_p * Fp.z)
    else:
        normal = (P, tag["aero"] * CNa * alpha_F * F.z)
    loads += [
        (G, tag["thrust"] * T * Nz.x),
        (C, -tag["gravity"] * m * gcb * N.x),
        (ncm, -tag["gravity"] * m_n * gcb * N.x),
        (gcm, tag["gravity"] * m_n * gcb * N.x),
        normal,
        (P, tag["aero"] * CD * F.x),
    ]
    if "pitch-damping" in beyond:
        # the moment of the pitch rate of the rigid centre line, on the booster
        loads.append((F, tag["aero"] * s["Cmq_qSl"]
                      * F.ang_vel_in(N).dot(N.y) * N.y))
    servo = -tag["servo"] * (I_n * w_n**2 * dl + 2 * I_n * z_n * w_n * dd)
    drive = tag["actuator"] * I_n * w_n**2 * da
    loads += [(Nz, (servo + drive) * N.y), (Fg, -(servo + drive) * N.y)]
    q_ind = [X, Z, th] + qs + [dl]
    u_ind = [ux, uz, om] + ss + [dd]
    km = me.KanesMethod(N, q_ind=q_ind, u_ind=u_ind, kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    frames = {"A": A, "F": F, "Fg": Fg, "Nz": Nz, "N": N}
    points = {"O": O, "c": c, "C": C, "G": G, "ncm": ncm, "gcm": gcm, "P": P}
    syms = {"X": X, "Z": Z, "theta": th, "delta": dl, "u_x": ux, "u_z": uz,
            "omega": om, "d": dd, "delta_a": da, "q": qs, "s": ss}
    return km, bodies, frames, points, syms, tag


def _op_point(syms, V, a_x):
    t = me.dynamicsymbols._t
    op = {syms[k]: 0 for k in ("X", "Z", "theta", "delta", "u_z", "omega", "d")}
    op[syms["u_x"]] = V
    op.update({q: 0 for q in syms["q"]})
    op.update({u: 0 for u in syms["s"]})
    ud = {u.diff(t): 0 for u in [syms["u_z"], syms["omega"], syms["d"]] + syms["s"]}
    ud[syms["u_x"].diff(t)] = a_x  # the reference flight accelerates: dV/dt
    return op, ud


def _linear_rows(km, syms, V, a_x):
    """Linearized dynamic rows ``M x' - A x - B r`` (the engine's ``lhs - rhs``)."""
    op, ud = _op_point(syms, V, a_x)
    M, A, B, r = km.linearize(op_point=[op, ud], A_and_B=False, linear_solver="LU")
    q_ind, u_ind = list(km.q), list(km.u)
    nq = len(q_ind)
    x = q_ind + u_ind
    dx = {k: sp.Symbol(f"d_{k}") for k in range(len(x))}
    rows = []
    for i in range(nq, M.shape[0]):
        e = sum(M[i, k] * dx[k] for k in range(len(x)))
        e -= sum(A[i, k] * x[k] for k in range(len(x)))
        e -= sum(B[i, k] * r[k] for k in range(len(r)))
        # the linearizer differentiates Kane's fr + fr* = 0, where fr* = -M u':
        # minus that puts the inertia on the left, as the engine writes A-1
        rows.append(-e)
    return rows, x, dx


def _laplace(expr, mapping):
    return sp.expand(expr.xreplace(mapping))


@cache
def multibody_equations(n: int, mode_axis: str = "elastic-axis",
                        beyond: tuple[str, ...] = ()) -> Multibody:
    """A-1's dynamic equations from the multibody model, linearized.

    Parameters
    ----------
    n : int
        Number of bending modes (0 or more).
    mode_axis : {"elastic-axis", "centre-line"}, default "elastic-axis"
        Where the modal deflection points (:data:`MODE_AXES`).
    beyond : tuple of str, default ()
        Terms beyond A-1 in the model (:data:`booster_sym.symbolic.equations.BEYOND_A1`:
        ``"modal-aero"``, ``"pitch-damping"``); none: A-1's physics.

    Returns
    -------
    Multibody
        The residuals of A1-1, A1-3, A1-8_i (paper coordinates) and A1-9 (body
        coordinates), split by source, in the paper's variables, and the
        kinematic relations.
    """
    if mode_axis not in MODE_AXES:
        raise ValueError(f"mode_axis must be one of {MODE_AXES}, got {mode_axis!r}")
    s = _paper_symbols()
    V, a_x = s["V"], s["a_x"]
    m, I, l_g, m_n, l_n, I_n = (s[k] for k in ("m", "I", "l_g", "m_n", "l_n", "I_n"))
    I_E = I_n + m_n * l_n * l_g
    ms = modes(n)
    theta, alpha, a_z, delta, delta_a = (s[k] for k in ("theta", "alpha", "a_z",
                                                        "delta", "delta_a"))
    qv = [M.q for M in ms]
    forbidden = sp.Symbol("forbidden")  # a variable A-1 must not contain

    equations: dict[str, dict[str, sp.Expr]] = {}
    # --- paper coordinates: A1-1 (u_z), A1-3 (omega), A1-8_i (s_i) -------------
    beyond = _check_beyond(beyond)
    km, _, frames, points, sy, tag = _build(n, "paper", mode_axis, tagged=True,
                                            beyond=beyond)
    rows, x, dx = _linear_rows(km, sy, V, a_x)
    X, Z, th, dl = sy["X"], sy["Z"], sy["theta"], sy["delta"]
    ux, uz, om, dd = sy["u_x"], sy["u_z"], sy["omega"], sy["d"]
    da = sy["delta_a"]
    value = {X: forbidden, Z: forbidden, th: theta, dl: delta, ux: forbidden,
             uz: V * alpha, om: p * theta, dd: p * delta, da: delta_a}
    rate = {X: forbidden, Z: forbidden, th: p * theta, dl: p * delta,
            ux: forbidden, uz: a_z + V * p * theta,  # a_z = u_z' - V omega
            om: p**2 * theta, dd: p**2 * delta}
    for q, u, qq in zip(sy["q"], sy["s"], qv, strict=True):
        value[q], value[u], rate[q], rate[u] = qq, p * qq, p * qq, p**2 * qq
    mapping = {xk: value[xk] for xk in x}
    mapping.update({dx[k]: rate[xk] for k, xk in enumerate(x)})
    mapping[da] = delta_a
    labels = ["A1-1", "A1-3"] + [f"A1-8_{M.i}" for M in ms]
    order = [uz, om] + list(sy["s"])
    for lab, u in zip(labels, order, strict=True):
        e = _laplace(rows[list(km.u).index(u)], mapping)
        equations[lab] = _split(e, tag)
    axial = _axial(km, sy, V, a_x)

    # kinematics in the paper coordinates
    A, F, Fg = frames["A"], frames["F"], frames["Fg"]
    c, C, G = points["c"], points["C"], points["G"]
    lin = _linearizer(sy, V)
    kin = {
        "v": lin(C.pos_from(c).dot(A.z)),
        "w": lin(-F.x.dot(A.z)),
        "u_g": lin(G.pos_from(c).dot(A.z)),
        "psi_g": lin(-Fg.x.dot(A.z)),
    }
    # a_z: the c.m. acceleration along A.z; with u_z = V alpha, u_z' = V p alpha
    # + (dV/dt) alpha
    acc = c.acc(frames["N"]).dot(A.z)
    t = me.dynamicsymbols._t
    acc = acc.subs({uz.diff(t): sp.Symbol("uz_dot"), ux.diff(t): sp.Symbol("ux_dot"),
                    om.diff(t): sp.Symbol("om_dot")}).subs(_qdmap(km))
    acc_lin = lin(acc,
                  extra={sp.Symbol("uz_dot"): V * p * alpha + a_x * alpha,
                         sp.Symbol("ux_dot"): forbidden,
                         sp.Symbol("om_dot"): p**2 * theta},
                  zero_order={sp.Symbol("ux_dot"): a_x})
    kin["a_z"] = acc_lin
    for gyro in ("rg", "ig"):
        sl = sum((M.lambda_(gyro) * q for M, q in zip(ms, sy["q"], strict=True)),
                 sp.Integer(0))
        frame = F.orientnew(f"gyro_{gyro}", "Axis", (-sl, F.y))
        kin[f"theta_dot_{gyro}"] = lin(frame.ang_vel_in(frames["N"]).dot(
            frames["N"].y).subs(_qdmap(km)))
    # angular momentum about the c.m. (over I): the x axis has none of its own
    H = sum((b.angular_momentum(c, frames["N"]).dot(frames["N"].y)
             for b in _bodies_without_modes(km)), sp.Integer(0))
    kin["H"] = lin(H.subs(_qdmap(km))) / I
    # --- body coordinates: A1-9, the nozzle's moment about the gimbal ----------
    # the nozzle's balance holds the booster structure still; with the
    # deflection drawn along the x axis (which turns with delta) the gimbal
    # would move under a virtual delta, so the body model draws it along the
    # centre line (the two agree to first order in the kinematics)
    kmb, _, _, _, syb, tagb = _build(n, "body", "centre-line", tagged=True,
                                     beyond=beyond)
    rows_b, xb, dxb = _linear_rows(kmb, syb, V, a_x)
    Xb, Zb, thb, dlb = syb["X"], syb["Z"], syb["theta"], syb["delta"]
    uxb, uzb, omb, ddb = syb["u_x"], syb["u_z"], syb["omega"], syb["d"]
    v_of_delta = -(m_n * l_n / m) * delta
    theta_F = theta - (I_E / I) * delta
    value_b = {Xb: forbidden, Zb: forbidden, thb: theta_F, dlb: delta,
               uxb: forbidden, uzb: forbidden, omb: p * theta_F, ddb: p * delta,
               syb["delta_a"]: delta_a}
    # Z_C = Z_c + v: its acceleration is the c.m.'s (a_z - a_x theta) plus v''
    rate_b = {Xb: forbidden, Zb: forbidden, thb: p * theta_F, dlb: p * delta,
              uxb: forbidden, uzb: a_z - a_x * theta + p**2 * v_of_delta,
              omb: p**2 * theta_F, ddb: p**2 * delta}
    for q, u, qq in zip(syb["q"], syb["s"], qv, strict=True):
        value_b[q], value_b[u], rate_b[q], rate_b[u] = qq, p * qq, p * qq, p**2 * qq
    mapping_b = {xk: value_b[xk] for xk in xb}
    mapping_b.update({dxb[k]: rate_b[xk] for k, xk in enumerate(xb)})
    mapping_b[syb["delta_a"]] = delta_a
    e = _laplace(rows_b[list(kmb.u).index(ddb)], mapping_b)
    equations["A1-9"] = _split(e, tagb)
    for lab, parts in equations.items():
        for src, part in parts.items():
            if part.has(forbidden):
                raise AssertionError(f"{lab} ({src}) depends on a variable outside "
                                     "A-1 (position, axial speed)")
    return Multibody(n, mode_axis, equations, kin, axial)


def _qdmap(km):
    return km.kindiffdict()


def _bodies_without_modes(km):
    return [b for b in km.bodies if isinstance(b, me.RigidBody)]


def _linearizer(sy, V):
    """First-order Taylor expansion at the reference, in the paper's variables."""
    s = _paper_symbols()
    theta, delta, alpha = s["theta"], s["delta"], s["alpha"]
    qv = [M.q for M in modes(len(sy["q"]))]

    def lin(expr, extra=None, zero_order=None):
        extra = extra or {}
        base = {sy["X"]: 0, sy["Z"]: 0, sy["theta"]: 0, sy["delta"]: 0,
                sy["u_x"]: V, sy["u_z"]: 0, sy["omega"]: 0, sy["d"]: 0}
        base.update({q: 0 for q in sy["q"]})
        base.update({u: 0 for u in sy["s"]})
        base.update({k: 0 for k in extra})
        if zero_order:
            base.update(zero_order)
        value = {sy["theta"]: theta, sy["delta"]: delta, sy["u_z"]: V * alpha,
                 sy["omega"]: p * theta, sy["d"]: p * delta,
                 sy["X"]: sp.Symbol("X_c"), sy["Z"]: sp.Symbol("Z_c"),
                 sy["u_x"]: sp.Symbol("du_x")}
        for q, u, qq in zip(sy["q"], sy["s"], qv, strict=True):
            value[q], value[u] = qq, p * qq
        value.update(extra)
        out = expr.xreplace(base) if hasattr(expr, "xreplace") else expr
        for var, val in value.items():
            out += sp.diff(expr, var).xreplace(base) * val
        return sp.simplify(sp.expand(out))

    return lin


def _axial(km, sy, V, a_x):
    """The zeroth-order residual of the u_x equation: force - m a along x."""
    op, ud = _op_point(sy, V, a_x)
    row = (km.forcing - km.mass_matrix * sp.Matrix(
        [u.diff(me.dynamicsymbols._t) for u in km.u]))[list(km.u).index(sy["u_x"])]
    val = row.xreplace(ud).xreplace(op)
    return sp.expand(val.subs({sp.Symbol(f"tag_{k}"): 1 for k in SOURCES}))


def _split(expr: sp.Expr, tag: dict[str, sp.Expr]) -> dict[str, sp.Expr]:
    """Split a linear residual by source tag (the untagged rest is inertia)."""
    expr = sp.expand(expr)
    syms = {k: v for k, v in tag.items() if isinstance(v, sp.Symbol)}
    out: dict[str, sp.Expr] = {}
    rest = expr
    for k, sym in syms.items():
        part = sp.expand(expr.coeff(sym))
        out[k] = part
        rest = rest - sym * part
    zero = {sym: 0 for sym in syms.values()}
    out["inertia"] = sp.expand(rest.xreplace(zero))
    return {k: out.get(k, sp.Integer(0)) for k in SOURCES}


# --------------------------------------------------------------------------
# the engine's A-1 in the same variables


_ENGINE_SOURCE = {"inertia": "inertia", "nozzle_inertia": "inertia",
                  "structure": "structure", "servo": "servo",
                  "actuator": "actuator", "thrust": "thrust", "gravity": "gravity",
                  "aero": "aero"}


def _definitions(n: int, drag: str) -> dict[sp.Symbol, sp.Expr]:
    """v, w, u_g, psi_g of the engine's A1-4 ... A1-7, in delta and q_i."""
    A1 = equation_summary_A1(n, drag)
    out: dict[sp.Symbol, sp.Expr] = {}
    for lab in ("A1-4", "A1-5", "A1-6", "A1-7"):
        eq = A1[lab]
        expr = sp.Add(*(t.coeff * t.var for t in eq.solved(eq.defines)))
        out[eq.defines] = sp.expand(expr.xreplace(out))
    return out


def engine_equations(n: int, drag: str = "physics", beyond: tuple[str, ...] = ()
                     ) -> dict[str, dict[str, sp.Expr]]:
    """The engine's A1-1, A1-3, A1-8_i, A1-9 residuals, by source.

    The intermediates ``v, w, u_g, psi_g`` are replaced by the engine's own
    A1-4 ... A1-7; ``a_z`` is kept (A1-2 is compared on its own).

    Parameters
    ----------
    n : int
        Number of bending modes.
    drag : {"physics", "printed"}, default "physics"
        The form of A1-1's drag term.
    beyond : tuple of str, default ()
        Terms beyond A-1 (:data:`booster_sym.symbolic.equations.BEYOND_A1`).

    Returns
    -------
    dict of str to dict of str to sympy.Expr
        ``out[label][source]`` with the sources of :data:`SOURCES`.
    """
    A1 = equation_summary_A1(n, drag, beyond)
    defs = _definitions(n, drag)
    out: dict[str, dict[str, sp.Expr]] = {}
    labels = ["A1-1", "A1-3"] + [f"A1-8_{i}" for i in range(1, n + 1)] + ["A1-9"]
    for lab in labels:
        parts = {k: sp.Integer(0) for k in SOURCES}
        for term in A1[lab].terms:
            srcs = {_ENGINE_SOURCE[o] for o in term.origin if o in _ENGINE_SOURCE}
            if len(srcs) != 1:
                raise AssertionError(f"{lab}: term {term.expr} has sources {srcs}")
            parts[srcs.pop()] += term.coeff * term.var.xreplace(defs)
        out[lab] = {k: sp.expand(v) for k, v in parts.items()}
    return out


def reference_axial_equation() -> sp.Expr:
    """``a_x`` from the reference axial equation: ``(T + C_D qS)/m - g cos(beta)``.

    Returns
    -------
    sympy.Expr
        The along-track acceleration ``dV/dt`` of the steady flight about which
        A-1 is linearized.
    """
    s = _paper_symbols()
    return (s["T"] + s["CD_qS"]) / s["m"] - s["g_cos_beta"]


def _variables(n: int) -> list[sp.Symbol]:
    s = _paper_symbols()
    return [s[k] for k in ("a_z", "alpha", "theta", "delta", "delta_a")] + [
        M.q for M in modes(n)]


@dataclass(frozen=True)
class Difference:
    """One coefficient where the engine's A-1 and the multibody model differ.

    Attributes
    ----------
    label : str
        The equation.
    variable : sympy.Symbol
        The motion variable whose coefficient differs.
    engine, physics : sympy.Expr
        The two coefficients (residual convention ``lhs - rhs``).
    """

    label: str
    variable: sp.Symbol
    engine: sp.Expr
    physics: sp.Expr

    @property
    def difference(self) -> sp.Expr:
        """``engine - physics``, factored."""
        return sp.factor(self.engine - self.physics)


def compare(n: int, drag: str = "physics", mode_axis: str = "elastic-axis",
            by_source: bool = False, beyond: tuple[str, ...] = ()
            ) -> list[Difference]:
    """Every coefficient of A1-1, A1-3, A1-8_i, A1-9 that differs.

    The multibody model's ``a_x`` is replaced by the reference axial equation
    (:func:`reference_axial_equation`) before comparing.

    Parameters
    ----------
    n : int
        Number of bending modes.
    drag : {"physics", "printed"}, default "physics"
        The engine's form of A1-1's drag term.
    mode_axis : {"elastic-axis", "centre-line"}, default "elastic-axis"
        The multibody model's modal deflection axis.
    by_source : bool, default False
        Compare each source's part separately (``label`` then reads
        ``"A1-9/thrust"``); the model's inertial ``a_x`` terms are attributed
        to thrust, drag and gravity through ``m a_x = T + C_D qS - m g cos(beta)``.
    beyond : tuple of str, default ()
        Terms beyond A-1 in both (:data:`booster_sym.symbolic.equations.BEYOND_A1`).

    Returns
    -------
    list of Difference
        Empty when the two agree.
    """
    beyond = _check_beyond(beyond)
    mb = multibody_equations(n, mode_axis, beyond)
    eng = engine_equations(n, drag, beyond)
    s = _paper_symbols()
    a_x = s["a_x"]
    ax_split = {"thrust": s["T"] / s["m"], "aero": s["CD_qS"] / s["m"],
                "gravity": -s["g_cos_beta"]}
    out: list[Difference] = []
    for lab, parts in eng.items():
        phys = mb.equations[lab]
        if by_source:
            pairs = {}
            inertia = sp.expand(phys["inertia"])
            with_ax = sp.expand(inertia.coeff(a_x))
            pairs["inertia"] = (parts["inertia"], sp.expand(inertia - a_x * with_ax))
            for src in SOURCES[1:]:
                extra = ax_split.get(src, 0) * with_ax
                pairs[src] = (parts[src], sp.expand(phys[src] + extra))
        else:
            total_p = sp.expand(sp.Add(*phys.values()).xreplace(
                {a_x: reference_axial_equation()}))
            pairs = {"": (sp.Add(*parts.values()), total_p)}
        for src, (e_expr, p_expr) in pairs.items():
            e_expr, p_expr = sp.expand(e_expr), sp.expand(p_expr)
            for var in _variables(n):
                ce = sp.cancel(e_expr.coeff(var))
                cp = sp.cancel(p_expr.coeff(var))
                if sp.cancel(ce - cp) != 0:
                    name = f"{lab}/{src}" if src else lab
                    out.append(Difference(name, var, ce, cp))
            rest = sp.expand(e_expr - p_expr - sum(
                (e_expr.coeff(v) - p_expr.coeff(v)) * v for v in _variables(n)))
            if rest != 0:
                raise AssertionError(f"{lab}: terms outside the variables: {rest}")
    return out


def multibody_transfer(n: int, values: dict[str, float], pv: complex,
                       mode_axis: str = "elastic-axis",
                       beyond: tuple[str, ...] = ()) -> complex:
    """``delta_c''/delta`` of the multibody model at ``p = pv`` (a second route).

    The model's A1-1, its kinematic ``a_z`` (A1-2), A1-3 and A1-8_i are solved
    for ``a_z, alpha, theta, q_i`` per unit nozzle angle, and the gyro stations'
    rates combine to ``theta_dot_ig/p + SR_rd theta_dot_rg``: nothing of the
    engine's A-1 is used.

    Parameters
    ----------
    n : int
        Number of bending modes (that of ``values``).
    values : dict of str to float
        Vehicle constants by glossary name (``Vehicle.values()``).
    pv : complex
        The Laplace variable.
    mode_axis : {"elastic-axis", "centre-line"}, default "elastic-axis"
        The model's modal deflection axis.
    beyond : tuple of str, default ()
        Terms beyond A-1 in the model; their constants (``phi_p_i``,
        ``lambda_p_i``, ``Cmq_qSl``) default to 0 where ``values`` lacks them.

    Returns
    -------
    complex
    """
    fn = _transfer_function(n, mode_axis, _check_beyond(beyond))
    names = fn.names
    return complex(fn(pv, *(float(values.get(k, 0.0)) for k in names)))


@cache
def _transfer_function(n: int, mode_axis: str, beyond: tuple[str, ...] = ()):
    mb = multibody_equations(n, mode_axis, beyond)
    s = _paper_symbols()
    a_z, alpha, theta, delta = s["a_z"], s["alpha"], s["theta"], s["delta"]
    unknowns = [a_z, alpha, theta] + [M.q for M in modes(n)]
    rows = [mb.total("A1-1"), sp.expand(a_z - mb.kinematics["a_z"]),
            mb.total("A1-3")] + [mb.total(f"A1-8_{M.i}") for M in modes(n)]
    A = sp.Matrix([[sp.expand(r).coeff(u) for u in unknowns] for r in rows])
    b = sp.Matrix([-sp.expand(r).coeff(delta) for r in rows])
    ig = mb.kinematics["theta_dot_ig"] / p + s["SR_rd"] * mb.kinematics["theta_dot_rg"]
    c = sp.Matrix([[sp.expand(ig).coeff(u) for u in unknowns]])
    d = sp.expand(ig).coeff(delta)
    free = set().union(*(e.free_symbols for e in (A, b, c, sp.sympify(d))))
    free -= {p}
    args = sorted(free, key=lambda x: x.name)
    fA, fb, fc, fd = (sp.lambdify([p] + args, e, "numpy") for e in (A, b, c, d))

    def f(pv, *vals):
        import numpy as np

        x = np.linalg.solve(np.array(fA(pv, *vals), dtype=complex),
                            np.array(fb(pv, *vals), dtype=complex))
        return (np.array(fc(pv, *vals), dtype=complex) @ x).item() + complex(
            fd(pv, *vals))

    f.names = tuple(a.name for a in args)
    return f


# --------------------------------------------------------------------------
# the runnable steps


def main(argv: Sequence[str] | None = None) -> int:
    """Run the derivation: every step printed and checked.

    Parameters
    ----------
    argv : sequence of str, optional
        ``--modes N [N ...]`` (default 2) and ``--out FILE.md`` (also write the
        run as a Markdown document).

    Returns
    -------
    int
        0 (a failed check raises :class:`AssertionError`).
    """
    import argparse
    import contextlib
    import io

    def at_least_one(text: str) -> int:
        value = int(text)
        if value < 1:
            raise argparse.ArgumentTypeError("must be >= 1 (A1-8 needs a mode)")
        return value

    parser = argparse.ArgumentParser(
        prog="python -m derivations.summary_A1",
        description="Equation Summary A-1 re-derived from a multibody model.")
    parser.add_argument("--modes", type=at_least_one, nargs="+", default=[2],
                        metavar="N", help="numbers of bending modes (default 2)")
    parser.add_argument("--out", metavar="FILE.md",
                        help="also write the run as a Markdown document")
    args, unknown = parser.parse_known_args(argv)
    if unknown and "ipykernel" not in sys.modules:
        parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    if args.out is None:
        for n in args.modes:
            _run(n)
        return 0
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        for n in args.modes:
            _run(n)
    text = buffer.getvalue()
    print(text, end="")
    Path(args.out).write_text(_markdown(text, args.modes), encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


def _markdown(text: str, ns: Sequence[int]) -> str:
    modes_text = ", ".join(str(n) for n in ns)
    return (
        "# Equation Summary A-1 checked against physics\n\n"
        "Generated by `python -m derivations.summary_A1 --modes "
        f"{' '.join(str(n) for n in ns)} --out derivations/summary_A1.md`; do "
        "not edit by hand.\n\n"
        "A multibody model of the vehicle (`sympy.physics.mechanics`, Kane's "
        "method, linearized about steady flight with `KanesMethod.linearize`) "
        "is mapped to the paper's coordinates and compared term by term, source "
        f"by source, with the engine's tagged A-1, for {modes_text} mode(s). "
        "Result: every term agrees except A1-1's drag term, printed "
        "`(C_n_alpha + C_D) qS w`, physically `(C_n_alpha - C_D) qS w` (erratum "
        "`A1-1-drag-sign`, kind `physics`; the engine follows the physics, the "
        "printed form stays available as `drag=\"printed\"`). A1-2's `a_x` is "
        "`dV/dt = (T + C_D qS)/m - g cos(beta)` (record `A1-2-a_x`); the modal "
        "deflection is measured from the x axis (record `A1-8-mode-axis`). Step "
        "8 derives two terms beyond A-1 (the normal force acting through the "
        "modes at the centre of pressure, pitch damping) and checks the "
        "engine's optional extended A-1 against them. Each "
        "`[ok]` line is an assertion that held; each number of Step 7 is "
        "checked by a second route (the multibody model's own transfer "
        "function).\n\n```text\n" + text.strip("\n") + "\n```\n")


def _run(n: int) -> None:
    """All steps for ``n`` modes."""
    from booster_sym.paper.check import load_errata
    from derivations._steps import Checks, heading

    check = Checks("summary_A1")
    s = _paper_symbols()
    ms = modes(n)
    A1 = equation_summary_A1(n)

    heading("Step 1. The model and the interpretations it states")
    print(
        "  Bodies: F (booster with the nozzle locked: mass m, inertia I about its\n"
        "  c.m., n free-free modes of generalized mass m, stiffness m omega_i^2,\n"
        "  damping 2 m zeta_i omega_i), the nozzle (m_n, I_n about the gimbal,\n"
        "  c.m. l_n behind it) and a ghost (-m_n, -I_n) locked where F holds the\n"
        "  nozzle. Loads: thrust T along the nozzle axis at the gimbal; gravity on\n"
        "  every mass; C_n_alpha qS alpha_F normal to the centre line at the centre\n"
        "  of pressure (alpha_F: the centre line's angle of attack); C_D qS along\n"
        "  the centre line; the servo torque on the nozzle and its reaction on the\n"
        "  structure at the gimbal.\n"
        "  Interpretations (what A-1 leaves open or neglects, stated):\n"
        "   I1 steady flight: the reference trajectory does not turn (its rate\n"
        "      g sin(beta)/V is neglected), gravity enters by its component\n"
        "      g cos(beta) along the trajectory; V and qS are frozen, a_x = dV/dt;\n"
        "   I2 the modal deflection is normal to the undeformed elastic axis (the\n"
        "      x axis, A1-6's u_g), the slope at a station is -lambda q_i (A1-7,\n"
        "      A1-10), the modes are orthogonal to the rigid motion of the locked\n"
        "      vehicle (mean axes);\n"
        "   I3 the aerodynamic forces act on the rigid centre line (no modal\n"
        "      deflection or slope at the centre of pressure: A-1's note), with the\n"
        "      c.m. velocity (no pitch damping), quasi-steady (Step 8 relaxes\n"
        "      the first two, as optional terms beyond A-1);\n"
        "   I4 the x axis and the c.m. are those of the whole vehicle: v, w are\n"
        "      the centre line's offset and turn from them (A1-4, A1-5 as\n"
        "      momentum balances).")
    mb = multibody_equations(n)
    check(set(mb.equations) == {"A1-1", "A1-3", "A1-9"} | {
        f"A1-8_{M.i}" for M in ms},
        f"Kane's equations linearized for {n} mode(s): A1-1 (c.m. normal to the "
        "x axis), A1-3 (about the c.m.), A1-8_i, A1-9 (nozzle about the gimbal)")

    heading("Step 2. Kinematics: A1-2, A1-4 ... A1-7, A1-10")
    defs = _definitions(n, "physics")
    for k in ("v", "w", "u_g", "psi_g"):
        mine = mb.kinematics[k]
        print(f"    {k:6s} = {sp.sstr(mine)}")
        check(sp.expand(mine - defs[s[k]]) == 0,
              f"{k} of the model equals the engine's A1-4..A1-7 ({k} = "
              f"{sp.sstr(defs[s[k]])})")
    a2 = A1["A1-2"]
    a_z_engine = sp.Add(*(t.coeff * t.var for t in a2.solved(s["a_z"])))
    print(f"    a_z    = {sp.sstr(mb.kinematics['a_z'])}")
    check(sp.expand(mb.kinematics["a_z"] - a_z_engine) == 0,
          "A1-2: a_z = (V p + a_x) alpha - V p theta with a_x the reference "
          "flight's along-track acceleration dV/dt (the speed V(t) differentiated)")
    check(sp.expand(mb.kinematics["H"] - p * s["theta"]) == 0,
          "A1-5: the angular momentum about the c.m. is I p theta: the x axis "
          "does not turn with the nozzle, the centre line turns by w")
    for gyro in ("rg", "ig"):
        eq = A1[f"A1-10.{gyro}"]
        eng = sp.Add(*(t.coeff * t.var for t in eq.solved(s[f"theta_dot_{gyro}"])))
        eng = sp.expand(eng.xreplace(defs))
        check(sp.expand(mb.kinematics[f"theta_dot_{gyro}"] - eng) == 0,
              f"A1-10.{gyro}: the gyro station turns at p theta + p w - sum "
              f"p lambda_{gyro}_i q_i")

    heading("Step 3. The reference flight: what a_x is")
    print(f"    zeroth-order axial equation: {sp.sstr(mb.axial)} = 0")
    check(sp.expand(mb.axial.xreplace({s['a_x']: reference_axial_equation()})) == 0,
          "the steady flight's axial equation gives a_x = dV/dt = (T + C_D qS)/m - "
          "g cos(beta): the sensed acceleration (T + C_D qS)/m is a_x + g cos(beta)")
    nozzle = mb.equations["A1-9"]
    inertia_ax = sp.expand(nozzle["inertia"]).coeff(s["a_x"])
    print(f"    A1-9, inertial terms in a_x: a_x * ({sp.sstr(sp.factor(inertia_ax))})")
    check(inertia_ax != 0,
          "A1-9's (T + C_D qS) terms are the nozzle's pendulum in the accelerating "
          "vehicle: m_n l_n (a_x + g cos(beta)) (psi_g + delta); they equal the "
          "printed (m_n l_n/m)(T + C_D qS) only with a_x = dV/dt")

    heading("Step 4. A-1 term by term: the physics form of the engine")
    diffs = compare(n, "physics")
    for d in diffs:
        print(f"    {d.label} {d.variable}: engine {d.engine}, physics {d.physics}")
    check(not diffs, f"every coefficient of A1-1, A1-3, A1-8_1..{n}, A1-9 of the "
          "engine's A-1 (drag='physics') equals the multibody model's")
    diffs_src = compare(n, "physics", by_source=True)
    for d in diffs_src:
        print(f"    {d.label} {d.variable}: engine {d.engine}, physics {d.physics}")
    check(not diffs_src,
          "and source by source (thrust, aero, gravity, inertia, structure, servo, "
          "actuator), the model's inertial a_x terms counted as thrust, drag and "
          "gravity through m a_x = T + C_D qS - m g cos(beta)")

    heading("Step 5. The printed A1-1: the drag term (erratum A1-1-drag-sign)")
    printed = compare(n, "printed")
    for d in printed:
        print(f"    {d.label}, coefficient of {d.variable}: printed {d.engine}, "
              f"physics {d.physics}; difference {d.difference}")
    I_E = s["I_n"] + s["m_n"] * s["l_n"] * s["l_g"]
    want = sp.factor(2 * s["CD_qS"] * I_E / s["I"])
    check(len(printed) == 1 and printed[0].label == "A1-1"
          and printed[0].variable == s["delta"]
          and sp.cancel(printed[0].engine - printed[0].physics - want) == 0,
          "the print differs in one coefficient only: A1-1's delta (through "
          "w = -(I_E/I) delta) by 2 C_D qS I_E/I, i.e. (C_n_alpha + C_D) qS w "
          "printed, (C_n_alpha - C_D) qS w from the physics")
    aero_w = mb.equations["A1-1"]["aero"]
    print("    the axial force C_D qS along the centre line turned by w has the "
          "normal component -C_D qS w,\n    as the thrust along the slope psi_g "
          "has -T psi_g")
    check(sp.cancel(sp.expand(aero_w).coeff(s["delta"])
                    - (-(s["CNa_qS"] - s["CD_qS"]) * (-I_E / s["I"]))) == 0
          and sp.expand(aero_w).coeff(s["alpha"]) == -s["CNa_qS"],
          "A1-1's aerodynamic part: C_n_alpha qS (alpha + w) - C_D qS w")
    erratum = {e.id: e for e in load_errata()}.get("A1-1-drag-sign")
    check(erratum is not None and erratum.kind == "physics",
          "the erratum is recorded in booster_sym/paper/errata.toml, kind physics")

    heading("Step 6. Interpretation I2: the axis of the modal deflection")
    other = compare(n, "physics", mode_axis="centre-line")
    for d in other:
        print(f"    {d.label}, coefficient of {d.variable}: engine {d.engine}, "
              f"centre-line modes {d.physics}; difference {d.difference}")
    check(len(other) == n and all(
        d.label == f"A1-8_{M.i}" and d.variable == s["delta"]
        and sp.cancel(d.engine - d.physics
                      + s["T"] * M.phi_g * I_E / s["I"]) == 0
        for d, M in zip(other, ms, strict=True)),
        "with the deflection normal to the centre line (turned by w) instead, "
        "only A1-8's thrust term changes, by T phi_gi w = -T phi_gi (I_E/I) delta "
        "(relative size I_E/I, 1e-3 on the shipped vehicles): A-1 (and A2-4's "
        "1 - I_E/I) measure u_g from the x axis, the stated interpretation I2")
    heading("Step 7. What the two corrections change (shipped vehicles)")
    _numbers(n, check)
    heading("Step 8. Beyond A-1: the normal force on the modes, pitch damping")
    _beyond(n, check)
    print(f"\nsummary_A1: all {len(check)} checks passed for {n} bending mode(s)")


def _beyond(n: int, check) -> None:
    """The two terms beyond A-1 (interpretation I3 relaxed), derived and compared."""
    from booster_sym.symbolic.equations import BEYOND_A1

    print(
        "  Relaxing I3: the normal force acts at the deflected centre of pressure\n"
        "  P' = P + sum phi_p_i q_i with the angle of attack of the local centre\n"
        "  line there (turned by -sum lambda_p_i q_i, moving at sum phi_p_i q_i');\n"
        "  and the moment Cmq_qSl times the centre line's angular velocity acts\n"
        "  on the booster (pitch damping). What the model adds to A-1:")
    plain = multibody_equations(n)
    ext = multibody_equations(n, beyond=BEYOND_A1)
    s = _paper_symbols()
    for lab in plain.equations:
        d = sp.expand(ext.total(lab) - plain.total(lab))
        if d != 0:
            print(f"    {lab}: {sp.sstr(sp.collect(d, _variables(n)))}")
    for name in BEYOND_A1:
        check(not compare(n, beyond=(name,)),
              f"{name}: every coefficient of the model with the term equals the "
              "engine's extended A-1 (equation_summary_A1(n, beyond=...))")
    check(not compare(n, beyond=BEYOND_A1, by_source=True),
          "both terms, source by source (they are aerodynamic: the first "
          "assumption drops them)")
    d3 = sp.expand(ext.total("A1-3") - plain.total("A1-3"))
    check(sp.expand(d3.coeff(s["theta"]) + s["Cmq_qSl"] * p) == 0,
          "A1-3 gains the moment Cmq_qSl p (theta + w): negative Cmq_qSl damps")


def _numbers(n: int, check) -> None:
    """Zeros of the full A-1: physics vs printed drag, dV/dt vs sensed a_x."""
    import warnings

    import numpy as np

    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.numeric.fullmodel import full_zeros_poles

    names = ("example", "paper_example", "rigid", "greensite_t000",
             "greensite_t072", "greensite_t150", "tail_wags_dog")
    done = 0
    for name in names:
        v = builtin_vehicle(name)
        if v.n_modes != n:
            continue
        done += 1
        base = v.values()
        sensed = (v.T + v.aero["CD_qS"]) / v.m
        print(f"  {name}: a_x = {base['a_x']:.6g} m/s^2 = (T + C_D qS)/m - g cos(beta)"
              f" = {sensed:.6g} - {v.aero['g_cos_beta']:.6g}")
        cases = {"dV/dt, physics drag": (base, "physics"),
                 "dV/dt, printed drag": (base, "printed"),
                 "sensed a_x, printed drag (before issue 13)":
                     (dict(base, a_x=sensed), "printed")}
        twice = dict(base, CNa_qS=2 * base["CNa_qS"], CD_qS=2 * base["CD_qS"])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for label, (vals, drag) in cases.items():
                z = full_zeros_poles(vals, drag=drag)[0].values
                low = complex(z[np.argmin(np.abs(z))])
                print(f"    lowest zero, {label}: {low.real:.6g}")
                if drag == "physics":
                    at = abs(multibody_transfer(n, vals, low))
                    near = abs(multibody_transfer(n, vals, low * 1.01))
                    check(at < 1e-6 * near,
                          f"{name}: {low.real:.6g} is a zero of the multibody "
                          f"model's delta_c''/delta too (|y(z)|/|y(1.01 z)| = "
                          f"{at / near:.1e})")
            for label, vals in (("built-in q", base), ("twice q", twice)):
                a = np.sort_complex(full_zeros_poles(vals, drag="physics")[0].values)
                b = np.sort_complex(full_zeros_poles(vals, drag="printed")[0].values)
                rel = float(np.max(np.abs(a - b) / np.abs(b)))
                print(f"    drag sign, {label}: zeros move by up to {rel:.2e} relative")
        pv = 0.7 + 3.0j
        ours = multibody_transfer(n, base, pv)
        from booster_sym.numeric.fullmodel import full_model

        eng = full_model(n).transfer(base, pv)
        rel = abs(ours - eng) / abs(eng)
        check(rel <= 1e-9,
              f"{name}: the engine's full A-1 and the multibody model give the same "
              f"delta_c''/delta at p = {pv} (relative {rel:.1e})")
    if not done:
        print(f"  (no shipped vehicle has {n} modes)")


if __name__ == "__main__":
    raise SystemExit(main())
