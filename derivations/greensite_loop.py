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
# # Greensite's closed loop: why the shipped baseline comes out unstable
#
# With the shipped Greensite vehicles (t = 0, 40, 72, 110, 150 s), the
# autopilot's PD gains (`S_oc = -K_theta`, `SR_rd = K_theta_dot/K_theta`) and
# the bending filter in the form stated by `greensite_autopilot.csv`,
# booster-sym's closed loop has its first bending pair in the right half
# plane at every time. This script finds out why (write-up:
# `derivations/greensite_loop.md`):
#
# 1. an INDEPENDENT model of Greensite's vehicle in his own textbook form
#    (`theta'' = mu_alpha alpha + mu_c beta`, `z'' = a1 V alpha + a4 theta +
#    a3 beta`, `eta'' + 2 zeta omega eta' + omega^2 eta = -phi_tvc Tc beta`,
#    `theta_ins = theta + sigma_ins eta`), built from the data as
#    python-control state space and closed with `control.feedback`, with or
#    without the tail-wags-dog terms and with the actuator variants (ideal;
#    second order 70 rad/s, 0.7; plus 20 ms delay as a 2nd-order Pade);
# 2. booster-sym's closed loop of the same vehicles (the Rosenbrock rows of
#    `BoosterModel`, closed by `closedloop.closed_loop_poles`; with the delay,
#    the same pencil with one more row);
# 3. each candidate mapping error in turn, and the source model's own filter.
#
# Run from the repository root: `python -m derivations.greensite_loop
# [--data DIR] [--slx FILE] [--sweep]`. `--data` is the directory holding
# Greensite's raw tables `greensite_lpv.txt` and `greensite_controller.txt`
# (default `/work/shared/data` when it exists); without them the independent
# model falls back to the project's transcription and the aerodynamic
# variants (which need the untranscribed rows `a1`, `a4`) are skipped.
# `--slx` names the source repository's Simulink model `LV_Greensite.slx`
# (AlessandroZavoli/Rocket-Attitude-Dynamics); with it the wiring of its
# bending filter is read and printed. `--sweep` adds the whole flight
# (every second). Every claim is checked; a line `[ok] ...` is a check that
# held and a failed check exits non-zero.

# %%
"""Greensite's closed loop, independent model against booster-sym (runnable).

Run ``python -m derivations.greensite_loop``. See the module's markdown cells
and ``derivations/greensite_loop.md``.
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys
import warnings
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from xml.etree import ElementTree

import control
import numpy as np
from scipy.optimize import linear_sum_assignment

from booster_sym import BoosterModel
from booster_sym.feedback.closedloop import closed_loop_poles  # noqa: E402
from booster_sym.feedback.loop import Loop as BoosterLoop
from booster_sym.inputs.controller import Actuator, Controller, Rational
from booster_sym.inputs.greensite import (
    SHIPPED_TIMES,
    GreensiteAssumptions,
    greensite_vehicle,
    load_autopilot,
    load_profile,
)
from booster_sym.inputs.vehicle import Vehicle, load_vehicle, vehicle_from_dict

try:  # run as a module (python -m derivations.greensite_loop) or as a file
    from derivations._steps import Checks, heading
except ImportError:  # pragma: no cover - python derivations/greensite_loop.py
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derivations._steps import Checks, heading

__all__ = [
    "ACTUATOR", "DELAY", "FILTER_FORMS", "SHIPPED", "NO_NOZZLE", "GREENSITE_EQUIVALENT",
    "Point", "Loop", "NozzleTerms", "read_raw", "greensite_point", "bending_filter",
    "pade", "independent_roots", "booster_vehicle", "booster_roots",
    "shipped_closed_loop_poles", "forward_rational", "bending_pair", "match",
    "max_real", "source_filter_wiring", "filter_assignments", "main",
]

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_DATA = Path("/work/shared/data")

ACTUATOR = (70.0, 0.7)
"""The source repository's actuator: second order, rad/s and damping ratio."""
DELAY = 0.02
"""Its transport delay, s (a 2nd-order Pade approximant, as in the source)."""
FILTER_FORMS = ("notch", "nmp", "low-pass", "swapped", "none")
"""Readings of "zero damping 0.2, pole damping 0.5, one frequency W"."""

SHIPPED = GreensiteAssumptions()
"""The shipped vehicles' added assumptions (nozzle 450 kg, 0.6 m, 250 kg m^2)."""
NO_NOZZLE = GreensiteAssumptions(m_n=1e-3, l_n=0.0, I_n=1e-3)
"""The tail-wags-dog terms off: a vanishing nozzle (booster-sym needs m_n > 0)."""
GREENSITE_EQUIVALENT = replace(NO_NOZZLE, kappa=0.0)
"""Also no slope at the gimbal (no a_bar term): exactly Greensite's equations."""


# %% [markdown]
# ## The data, read independently
#
# The independent model reads Greensite's raw tables (one row per quantity,
# one column per second, as published) rather than the project's
# transcription; where both exist the transcription is checked against them.


# %%
def read_raw(path: Path) -> dict[str, np.ndarray]:
    """Rows of a raw Greensite table (``label v0 v1 ...``), keyed by label."""
    rows: dict[str, np.ndarray] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        try:
            values = np.array([float(x) for x in parts[-(len(parts) - 1):]])
        except ValueError:  # a label of several words
            label = " ".join(p for p in parts if not _is_number(p))
            values = np.array([float(p) for p in parts if _is_number(p)])
        else:
            label = parts[0]
        rows[label] = values
    return rows


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


@dataclass(frozen=True)
class Point:
    """Greensite's vehicle and autopilot at one flight time (SI, his notation)."""

    t: float
    K1: float          # mu_c = Tc l_c/I, 1/s^2
    A6: float          # mu_alpha, 1/s^2
    a1: float | None   # translational coefficients (raw data only)
    a3: float
    a4: float | None
    V: float
    omega: float
    sigma: float       # sigma_ins, rad/m
    phi_tvc: float     # 1/kg
    phi_ins: float
    Tc: float
    mach: float
    alt: float
    K_theta: float
    K_theta_dot: float
    W: float           # LP omega, rad/s
    Kz: float | None
    Kzd: float | None
    source: str


class _Tables:
    """The raw tables if present, else the project's transcription."""

    def __init__(self, data_dir: Path | None) -> None:
        lpv = data_dir / "greensite_lpv.txt" if data_dir else None
        ctl = data_dir / "greensite_controller.txt" if data_dir else None
        if lpv is not None and lpv.is_file() and ctl.is_file():
            self.raw = True
            self.lpv, self.ctl = read_raw(lpv), read_raw(ctl)
            self.source = str(data_dir)
        else:
            self.raw = False
            prof = load_profile()
            ap = load_autopilot()
            self.lpv = {"time": prof["t"], "V": prof["V"], "A6": prof["A6"],
                        "K1": prof["K1"], "a3": prof["a3"], "omega": prof["omega1"],
                        "sigma_ins": prof["sigma_ins"], "phi_tvc": prof["phi_tvc"],
                        "phi_ins": prof["phi_ins"], "Tc": prof["Tc"],
                        "Mach": prof["Mach"], "Alt": prof["Alt"]}
            self.ctl = {"time": ap["t"], "Ktheta": ap["K_theta"],
                        "Kthetad": ap["K_theta_dot"], "LP omega": ap["LP_omega"]}
            self.source = "booster_sym/data (transcription)"

    def lpv_at(self, key: str, t: float) -> float | None:
        if key not in self.lpv:
            return None
        values = np.array(self.lpv[key], dtype=float)
        if key == "V":  # V(0) = 0 is suspect: V(1), as booster_sym.inputs.greensite
            values[0] = values[1]
        return float(np.interp(t, self.lpv["time"], values))

    def ctl_at(self, key: str, t: float) -> float | None:
        if key not in self.ctl:
            return None
        return float(np.interp(t, self.ctl["time"], self.ctl[key]))


_TABLES: dict[str, _Tables] = {}


def _tables(data_dir: Path | None) -> _Tables:
    key = str(data_dir)
    if key not in _TABLES:
        _TABLES[key] = _Tables(data_dir)
    return _TABLES[key]


def greensite_point(t: float, data_dir: Path | None = DEFAULT_DATA) -> Point:
    """Greensite's numbers at flight time ``t`` (linear interpolation)."""
    tb = _tables(data_dir)
    return Point(
        t=float(t), K1=tb.lpv_at("K1", t), A6=tb.lpv_at("A6", t),
        a1=tb.lpv_at("a1", t), a3=tb.lpv_at("a3", t), a4=tb.lpv_at("a4", t),
        V=tb.lpv_at("V", t), omega=tb.lpv_at("omega", t),
        sigma=tb.lpv_at("sigma_ins", t), phi_tvc=tb.lpv_at("phi_tvc", t),
        phi_ins=tb.lpv_at("phi_ins", t), Tc=tb.lpv_at("Tc", t),
        mach=tb.lpv_at("Mach", t), alt=tb.lpv_at("Alt", t),
        K_theta=tb.ctl_at("Ktheta", t), K_theta_dot=tb.ctl_at("Kthetad", t),
        W=tb.ctl_at("LP omega", t), Kz=tb.ctl_at("Kz", t), Kzd=tb.ctl_at("Kzd", t),
        source=tb.source)


def air_speed(t: float, data_dir: Path | None = None) -> float:
    """Air-relative speed ``Mach * a(Alt)`` (m/s); at t < 1 s that of 1 s."""
    pt = greensite_point(max(float(t), 1.0), data_dir)
    return pt.mach * speed_of_sound(pt.alt)


def speed_of_sound(h: float) -> float:
    """ISA speed of sound (m/s) at geometric altitude ``h`` (m), 0 ... 86 km."""
    layers = ((0.0, 288.15, -6.5e-3), (11e3, 216.65, 0.0), (20e3, 216.65, 1e-3),
              (32e3, 228.65, 2.8e-3), (47e3, 270.65, 0.0), (51e3, 270.65, -2.8e-3),
              (71e3, 214.65, -2e-3))
    base, T0, lapse = layers[0]
    for b, T, lr in layers:
        if h >= b:
            base, T0, lapse = b, T, lr
    return math.sqrt(1.4 * 287.053 * (T0 + lapse * (h - base)))


# %% [markdown]
# ## The independent model (python-control)
#
# States `theta, theta', eta, eta'` (+ `z'` with aerodynamics, + `z` with the
# drift loop) and the
# actuator `beta, beta'`; input the actuator command `beta_c`. Greensite's
# `beta` is the paper's `-delta`. With the nozzle (tail-wags-dog) terms, a
# nozzle of mass `m_n`, c.m. `l_n` aft of the gimbal and inertia `I_n` about
# it, deflected by `beta`, moves its c.m. by `l_n beta` and turns by `-beta`;
# its reaction on the vehicle is a force `-m_n l_n beta''` at the gimbal and
# a couple `I_n beta''`, so
#
#     I theta'' = Tc l_c beta + (I_n + m_n l_n l_c) beta''
#     M (eta'' + 2 zeta omega eta' + omega_e^2 eta) = -Tc Y_g beta
#                                      + (-m_n l_n Y_g + I_n Y'_g) beta''
#
# with `M = Y_g/phi_tvc` and, when the gimbal slope `Y'_g` is assumed, the
# thrust following the bent tail: `omega_e^2 = omega^2 - Tc Y_g Y'_g/M`
# (booster-sym's `a_bar`). These are derived here from the free body of the
# nozzle, not taken from booster-sym.


# %%
@dataclass(frozen=True)
class NozzleTerms:
    """The added (non-data) numbers of a booster-sym vehicle, in Greensite's terms."""

    m_n: float
    l_n: float
    I_n: float
    l_c: float
    slope_ratio: float   # Y'_g/Y_g (1/m), the assumed slope at the gimbal
    Y_g: float           # Greensite's gimbal displacement (mode-shape scale)

    @classmethod
    def from_assumptions(cls, a: GreensiteAssumptions) -> NozzleTerms:
        return cls(a.m_n, a.l_n, a.I_n, a.l_c, -a.kappa / a.length,
                   a.gimbal_displacement)


@dataclass(frozen=True)
class Loop:
    """One variant of the loop (what is compared across models and times)."""

    filter: str = "notch"            # one of FILTER_FORMS
    actuator: bool = True            # second order 70 rad/s, 0.7
    delay: bool = True               # + 20 ms (Pade 2)
    sensor_sign: float = 1.0         # -1: the slope at the sensor flipped
    rate_slope: float = 1.0          # 0: the rate signal without the bending slope
    gain: float = 1.0                # factor on both gains (units)
    gain_sign: float = 1.0           # -1: positive feedback
    rate_ratio_is_gain: bool = False  # SR_rd = K_theta_dot (not /K_theta)
    notch_bank: bool = False         # the source model's three notches
    aero: bool = False               # mu_alpha and the translational equation
    air_speed: bool = False          # V from Mach (air-relative), not the data's V
    drift: bool = False              # the drift gains Kz, Kzd (raw data only)


def bending_filter(W: float, form: str, zeta_z: float = 0.2,
                   zeta_p: float = 0.5) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """``(num, den)`` of the bending filter, highest power first.

    ``notch``: ``(s^2 + 2 zz W s + W^2)/(s^2 + 2 zp W s + W^2)`` (the form the
    shipped CSV states); ``nmp``: ``(s^2 - 2 zz W s + W^2)/(...)`` (the source
    Simulink model's); ``low-pass``: ``W^2/(s^2 + 2 zp W s + W^2)``;
    ``swapped``: zero and pole dampings exchanged; ``none``: 1.
    """
    den = (1.0, 2 * zeta_p * W, W * W)
    if form == "notch":
        return (1.0, 2 * zeta_z * W, W * W), den
    if form == "nmp":
        return (1.0, -2 * zeta_z * W, W * W), den
    if form == "low-pass":
        return (W * W,), den
    if form == "swapped":
        return den, (1.0, 2 * zeta_z * W, W * W)
    if form == "none":
        return (1.0,), (1.0,)
    raise ValueError(f"filter form must be one of {FILTER_FORMS}, got {form!r}")


def pade(tau: float) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """2nd-order Pade of ``exp(-tau s)``, highest power first (the source's)."""
    return (tau * tau / 12, -tau / 2, 1.0), (tau * tau / 12, tau / 2, 1.0)


def notch_bank(omega: float) -> list[tuple[tuple[float, ...], tuple[float, ...]]]:
    """The source model's three notches at 0.9, 1.0, 1.1 omega_1 (gmin 0.2, damp 0.1).

    MathWorks' Varying Notch Filter: ``(s^2 + 2 gmin damp w s + w^2)/(s^2 +
    2 damp w s + w^2)``.
    """
    return [((1.0, 2 * 0.2 * 0.1 * w, w * w), (1.0, 2 * 0.1 * w, w * w))
            for w in (0.9 * omega, omega, 1.1 * omega)]


def _static(gains: Sequence[float]) -> control.StateSpace:
    return control.ss(np.zeros((0, 0)), np.zeros((0, len(gains))), np.zeros((1, 0)),
                      np.array([list(gains)], dtype=float))


def plant(pt: Point, loop: Loop, nozzle: NozzleTerms | None) -> control.StateSpace:
    """Vehicle (+ actuator) from the actuator command to the sensed signals."""
    if nozzle is not None and not loop.actuator and (nozzle.m_n * nozzle.l_n
                                                     or nozzle.I_n):
        raise ValueError("the tail-wags-dog terms need the actuator (beta'')")
    if loop.aero and (pt.a1 is None or pt.a4 is None):
        raise ValueError("the aerodynamic variant needs the raw rows a1, a4")
    # z itself only feeds the drift loop (else it is a free integrator, a root 0)
    names = ["th", "thd", "eta", "etad"] + (["zd"] if loop.aero else [])
    names += ["z"] if loop.drift else []
    names += ["b", "bd"] if loop.actuator else []
    ix = {n: k for k, n in enumerate(names)}
    nx = len(names)
    A = np.zeros((nx, nx))
    B = np.zeros((nx, 1))
    # beta and beta'' as (row over the states, input coefficient)
    if loop.actuator:
        wa, za = ACTUATOR
        b_row, b_in = np.eye(nx)[ix["b"]], 0.0
        bdd_row = np.zeros(nx)
        bdd_row[ix["b"]], bdd_row[ix["bd"]] = -wa * wa, -2 * za * wa
        bdd_in = wa * wa
        A[ix["b"], ix["bd"]] = 1.0
        A[ix["bd"]], B[ix["bd"], 0] = bdd_row, bdd_in
    else:
        b_row, b_in = np.zeros(nx), 1.0
        bdd_row, bdd_in = np.zeros(nx), 0.0
    I_E_over_I = 0.0
    Q2_over_M = 0.0
    omega_e2 = pt.omega ** 2
    forcing = pt.phi_tvc * pt.Tc          # Tc Y_g/M
    if nozzle is not None:
        M = nozzle.Y_g / pt.phi_tvc
        I_vehicle = pt.Tc * nozzle.l_c / pt.K1
        I_E_over_I = (nozzle.I_n + nozzle.m_n * nozzle.l_n * nozzle.l_c) / I_vehicle
        Yp = nozzle.slope_ratio * nozzle.Y_g
        Q2_over_M = (-nozzle.m_n * nozzle.l_n * nozzle.Y_g + nozzle.I_n * Yp) / M
        omega_e2 -= pt.Tc * nozzle.Y_g * Yp / M
    zeta = 0.005
    # theta'' = K1 beta + (I_E/I) beta'' (+ A6 alpha)
    A[ix["th"], ix["thd"]] = 1.0
    A[ix["thd"]] += pt.K1 * b_row + I_E_over_I * bdd_row
    B[ix["thd"], 0] += pt.K1 * b_in + I_E_over_I * bdd_in
    # eta'' = -2 zeta omega eta' - omega_e^2 eta - forcing beta + Q2/M beta''
    A[ix["eta"], ix["etad"]] = 1.0
    A[ix["etad"], ix["eta"]] = -omega_e2
    A[ix["etad"], ix["etad"]] = -2 * zeta * pt.omega
    A[ix["etad"]] += -forcing * b_row + Q2_over_M * bdd_row
    B[ix["etad"], 0] += -forcing * b_in + Q2_over_M * bdd_in
    if loop.aero:
        V = air_speed(pt.t) if loop.air_speed else pt.V
        alpha = np.zeros(nx)                       # alpha = theta + z'/V
        alpha[ix["th"]], alpha[ix["zd"]] = 1.0, 1.0 / V
        A[ix["thd"]] += pt.A6 * alpha
        if loop.drift:
            A[ix["z"], ix["zd"]] = 1.0   # z'' = a1 V alpha + a4 theta + a3 beta
        A[ix["zd"]] += pt.a1 * V * alpha + pt.a3 * b_row
        A[ix["zd"], ix["th"]] += pt.a4
        B[ix["zd"], 0] += pt.a3 * b_in
    s = loop.sensor_sign * pt.sigma
    rows = [np.eye(nx)[ix["th"]] + s * np.eye(nx)[ix["eta"]],
            np.eye(nx)[ix["thd"]] + loop.rate_slope * s * np.eye(nx)[ix["etad"]]]
    if loop.drift:
        rows += [np.eye(nx)[ix["z"]] - pt.phi_ins * np.eye(nx)[ix["eta"]],
                 np.eye(nx)[ix["zd"]] - pt.phi_ins * np.eye(nx)[ix["etad"]]]
    C = np.array(rows)
    return control.ss(A, B, C, np.zeros((len(rows), 1)))


def _gains(pt: Point, loop: Loop) -> list[float]:
    k = loop.gain * loop.gain_sign
    rate = pt.K_theta * pt.K_theta_dot if loop.rate_ratio_is_gain else pt.K_theta_dot
    gains = [k * pt.K_theta, k * rate]
    if loop.drift:
        if pt.Kz is None:
            raise ValueError("the drift variant needs the raw controller table")
        gains += [k * pt.Kz, k * pt.Kzd]
    return gains


def _blocks(pt: Point, loop: Loop) -> list[tuple[tuple[float, ...], tuple[float, ...]]]:
    """The forward blocks after the gains, highest power first."""
    blocks = [bending_filter(pt.W, loop.filter)]
    if loop.notch_bank:
        blocks += notch_bank(pt.omega)
    if loop.delay:
        blocks.append(pade(DELAY))
    return blocks


def independent_roots(t: float, loop: Loop = Loop(),
                      nozzle: NozzleTerms | None = None,
                      data_dir: Path | None = DEFAULT_DATA) -> np.ndarray:
    """Closed-loop roots of Greensite's own model, closed by ``control.feedback``.

    ``beta_c = -(blocks)(K_theta theta_ins + K_theta_dot theta_dot_ins)``.
    """
    pt = greensite_point(t, data_dir)
    G = plant(pt, loop, nozzle)
    C = _static(_gains(pt, loop))
    for num, den in _blocks(pt, loop):
        C = control.ss(control.tf(list(num), list(den))) * C
    closed = control.feedback(G, C, sign=-1)
    return np.sort_complex(np.linalg.eigvals(closed.A))


# %% [markdown]
# ## booster-sym's closed loop
#
# `S_oc = -K_theta` (booster-sym's `S_theta < 0`: a stabilizing attitude loop
# has `S_oc < 0`), `SR_rd = K_theta_dot/K_theta`, `(PF)_c2` the bending
# filter and `(PF)_n` the bare second-order actuator: exactly
# `closedloop.closed_loop_poles`. With the 20 ms delay and the source's
# notches: `booster_sym.feedback.loop.Loop` with a `Controller` (`booster_roots`), which
# with the filter alone and the bare actuator is `closed_loop_poles` itself
# (checked).


# %%
def booster_vehicle(t: float, assumptions: GreensiteAssumptions = SHIPPED,
                    loop: Loop = Loop()) -> Vehicle:
    """booster-sym's Greensite vehicle, with the loop's sensor/gain variants."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        v = greensite_vehicle(t, assumptions)
        data = v.to_dict()
        for mode in data["modes"]:
            mode["lambda_ig"] *= loop.sensor_sign
            mode["lambda_rg"] *= loop.sensor_sign * loop.rate_slope
        if loop.rate_ratio_is_gain:
            ap = load_autopilot()
            data["SR_rd"] = float(np.interp(t, ap["t"], ap["K_theta_dot"]))
        if loop.air_speed:
            data["V"] = air_speed(t)
        return vehicle_from_dict(data, v.path)


def forward_rational(t: float, loop: Loop) -> Rational:
    """``(PF)_c2``: the bending filter (and the source's notches), highest first."""
    ap = load_autopilot()
    W = float(np.interp(t, ap["t"], ap["LP_omega"]))
    pt = replace(greensite_point(t, None), W=W)
    blocks = _blocks(pt, replace(loop, delay=False))
    num, den = np.ones(1), np.ones(1)
    for n, d in blocks:
        num, den = np.polymul(num, n), np.polymul(den, d)
    return Rational(tuple(num), tuple(den))


def booster_roots(t: float, loop: Loop = Loop(),
                  assumptions: GreensiteAssumptions = SHIPPED,
                  level: str = "simplified", actuator: str = "second_order"
                  ) -> np.ndarray:
    """Closed-loop roots of booster-sym's model of the same loop.

    :class:`booster_sym.feedback.loop.Loop` with a
    :class:`booster_sym.inputs.controller.
    Controller`: ``S_oc = -K_theta``, ``(PF)_c2`` the filter, the delay as a
    2nd-order Pade, ``(PF)_n`` the bare 70 rad/s, 0.7 actuator
    (``actuator="second_order"``, as the independent model) or the model
    level's loaded nozzle (``"vehicle"``). The ideal actuator is a 1 ns lag
    whose far root is dropped.
    """
    if loop.drift:
        raise ValueError("booster-sym has no drift loop")
    if loop.aero != (level == "full"):
        raise ValueError("aerodynamics: booster-sym's level 'full'")
    ap = load_autopilot()
    S_oc = -loop.gain * loop.gain_sign * float(np.interp(t, ap["t"], ap["K_theta"]))
    if not loop.actuator:
        act = Actuator("lag", tau=1e-9)
    elif actuator == "second_order":
        act = Actuator("second_order", omega=ACTUATOR[0], zeta=ACTUATOR[1])
    else:
        act = Actuator(actuator)
    controller = Controller(S_oc=S_oc, actuator=act, c2=forward_rational(t, loop),
                            delay=DELAY if loop.delay else 0.0, pade_order=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = BoosterModel(booster_vehicle(t, assumptions, loop), level=level)
        roots = BoosterLoop(m, controller).closed_loop_poles()
    if not loop.actuator:
        roots = roots[np.abs(roots) < 1e6]
    return np.sort_complex(roots)


def shipped_closed_loop_poles(t: float, loop: Loop = Loop(delay=False),
                              assumptions: GreensiteAssumptions = SHIPPED,
                              actuator: str = "nozzle") -> np.ndarray:
    """``closedloop.closed_loop_poles`` itself (filter only, no delay).

    ``actuator="nozzle"``: the bare quadratic (the issue's finding);
    ``"vehicle"``: the model level's loaded nozzle.
    """
    if loop.delay or loop.notch_bank or not loop.actuator:
        raise ValueError("closed_loop_poles takes one compensator and the actuator")
    ap = load_autopilot()
    S_oc = -loop.gain * loop.gain_sign * float(np.interp(t, ap["t"], ap["K_theta"]))
    W = float(np.interp(t, ap["t"], ap["LP_omega"]))
    num, den = bending_filter(W, loop.filter)
    c2 = Rational(tuple(float(x) for x in num), tuple(float(x) for x in den))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = BoosterModel(booster_vehicle(t, assumptions, loop))
        return np.sort_complex(closed_loop_poles(m, S_oc, c2, actuator))


def match(a: np.ndarray, b: np.ndarray) -> float:
    """Worst relative distance ``|a_k - b_k|/max(1, |b_k|)`` after pairing."""
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    if len(a) != len(b):
        return math.inf
    cost = np.abs(a[:, None] - b[None, :]) / np.maximum(1.0, np.abs(b))[None, :]
    i, j = linear_sum_assignment(cost)
    return float(cost[i, j].max())


def max_real(roots: np.ndarray) -> float:
    """Largest real part (1/s)."""
    return float(np.max(np.asarray(roots).real))


def bending_pair(roots: np.ndarray, omega: float) -> complex:
    """The closed-loop root (Im > 0) nearest the open-loop bending pole."""
    upper = roots[roots.imag > 0]
    pole = complex(-0.005 * omega, omega)
    return complex(upper[np.argmin(np.abs(upper - pole))])


# %% [markdown]
# ## The source model's filter (optional: needs `LV_Greensite.slx`)
#
# The Simulink model of the source repository builds its "low-pass filter"
# from a MathWorks *Varying Transfer Function* block of order 2 whose five
# coefficient ports are fed by products of constants and `W = omega_1 + 4`.
# `source_filter_wiring` traces each port back to constants;
# `filter_assignments` lists every assignment of the five fed values to the
# coefficients of a proper second-order filter (either convention of the
# block: monic denominator, or denominator constant 1) that is stable and has
# unit gain at zero and infinite frequency.


# %%
def source_filter_wiring(slx: Path) -> dict[str, list[str]]:
    """The expressions feeding the Varying Transfer Function blocks of ``slx``."""
    with zipfile.ZipFile(slx) as z:
        root = ElementTree.fromstring(z.read("simulink/blockdiagram.xml"))
    out: dict[str, list[str]] = {}
    for system_block in root.iter("Block"):
        system = system_block.find("System")
        if system is None:
            continue
        blocks = {b.get("SID"): b for b in system.findall("Block")}
        sources: dict[tuple[str, int], str] = {}
        for line in system.findall("Line"):
            src = _p(line, "Src")
            for dst in _dsts(line):
                sid, port = dst.split("#in:")
                sources[(sid, int(port))] = src.split("#")[0]
        for sid, b in blocks.items():
            if b.get("BlockType") == "Reference" and "Varying Transfer" in (
                    _p(b, "SourceBlock") or ""):
                n_in = int((_p(b, "Ports") or "[1, 1]").strip("[]").split(",")[0])
                exprs = [_expr(blocks, sources, sources.get((sid, k)))
                         for k in range(1, n_in + 1)]
                out[f"{system_block.get('Name')}/{b.get('Name')}"] = exprs
    return out


def _p(el, name):
    for p in el.findall("P"):
        if p.get("Name") == name:
            return p.text
    return None


def _dsts(line):
    out = [p.text for p in line.findall("P") if p.get("Name") == "Dst"]
    for br in line.findall("Branch"):
        out += _dsts(br)
    return out


def _expr(blocks, sources, sid, depth=0):
    if sid is None or depth > 8:
        return "?"
    b = blocks[sid]
    kind = b.get("BlockType")
    if kind == "Constant":
        return _p(b, "Value") or "1"       # the block default is 1
    if kind == "Inport":
        return b.get("Name")
    n_in = int((_p(b, "Ports") or "[2, 1]").strip("[]").split(",")[0])
    args = [_expr(blocks, sources, sources.get((sid, k)), depth + 1)
            for k in range(1, n_in + 1)]
    if kind == "Product":
        return "*".join(f"({a})" if "+" in a else a for a in args)
    if kind == "Sum":
        return " + ".join(args)
    return f"{kind}({', '.join(args)})"


def filter_assignments(values: Sequence[float]) -> list[tuple[str, tuple, tuple]]:
    """Stable, unit-gain-at-0-and-infinity readings of 5 second-order coefficients.

    Returns ``(convention, num, den)`` (highest power first), duplicates removed.
    """
    found: dict[tuple, tuple[str, tuple, tuple]] = {}
    for perm in set(itertools.permutations(values)):
        b0, b1, b2, x, y = perm
        for conv, den in (("monic", (1.0, y, x)), ("unit-constant", (y, x, 1.0))):
            num = (b2, b1, b0)
            if not (den[0] > 0 and den[1] > 0 and den[2] > 0):
                continue                       # a second-order Hurwitz polynomial
            if not (math.isclose(num[2], den[2]) and math.isclose(num[0], den[0])):
                continue                       # unit gain at 0 and at infinity
            key = (conv, tuple(round(c, 9) for c in num + den))
            found[key] = (conv, num, den)
    return sorted(found.values())


# %% [markdown]
# ## The evidence


# %%
VARIANTS: tuple[tuple[str, Loop], ...] = (
    ("shipped: notch form, actuator, no delay", Loop(delay=False)),
    ("shipped + 20 ms delay", Loop()),
    ("ideal actuator, no delay", Loop(actuator=False, delay=False)),
    ("sensor slope sign flipped", Loop(sensor_sign=-1.0)),
    ("rate signal without bending slope", Loop(rate_slope=0.0)),
    ("gain sign flipped", Loop(gain_sign=-1.0)),
    ("gains x 180/pi (deg/rad mix-up)", Loop(gain=180 / math.pi)),
    ("gains x pi/180 (rad/deg mix-up)", Loop(gain=math.pi / 180)),
    ("SR_rd = K_theta_dot (not /K_theta)", Loop(rate_ratio_is_gain=True)),
    ("filter: none", Loop(filter="none")),
    ("filter: low-pass W^2/(s^2+2 zp W s+W^2)", Loop(filter="low-pass")),
    ("filter: dampings swapped", Loop(filter="swapped")),
    ("filter: source's (s^2-2 zz W s+W^2)/(..)", Loop(filter="nmp")),
    ("  same, no delay", Loop(filter="nmp", delay=False)),
    ("  same, ideal actuator, no delay",
     Loop(filter="nmp", actuator=False, delay=False)),
    ("notch form + source's 3 notches", Loop(notch_bank=True)),
    ("source's filter + its 3 notches", Loop(filter="nmp", notch_bank=True)),
)
"""Rows of the evidence table (aero-free; booster-sym level 'simplified')."""

AERO_VARIANTS: tuple[tuple[str, Loop], ...] = (
    ("aero: notch form + delay", Loop(aero=True)),
    ("aero: notch form + delay, air-relative V", Loop(aero=True, air_speed=True)),
    ("aero: gains x pi/180, notch form + delay",
     Loop(aero=True, gain=math.pi / 180)),
    ("aero: source's filter + delay", Loop(aero=True, filter="nmp")),
    ("aero: source's filter, air-relative V",
     Loop(aero=True, filter="nmp", air_speed=True)),
    ("aero: source's filter + drift gains", Loop(aero=True, filter="nmp",
                                                  drift=True)),
    ("aero: source's filter + 3 notches + drift",
     Loop(aero=True, filter="nmp", notch_bank=True, drift=True)),
)
"""Rows with Greensite's aerodynamics (independent: data's a1, a4; booster-sym:
level 'full')."""


def _fmt(x: float) -> str:
    return f"{x:+8.3f}" if math.isfinite(x) else "     n/a"


def evidence(times: Sequence[float], data_dir: Path | None, aero: bool
             ) -> list[tuple[str, str, list[float]]]:
    """``(variant, model, [max Re per time])`` rows."""
    shipped = NozzleTerms.from_assumptions(GreensiteAssumptions())
    no_noz = NozzleTerms.from_assumptions(NO_NOZZLE)
    rows = []
    for name, loop in (AERO_VARIANTS if aero else VARIANTS):
        level = "full" if loop.aero else "simplified"
        if loop.actuator:
            rows.append((name, "independent, TWD",
                         [max_real(independent_roots(t, loop, shipped, data_dir))
                          for t in times]))
        rigid_noz = no_noz if loop.actuator else replace(no_noz, m_n=0.0, I_n=0.0)
        rows.append((name, "independent, no TWD",
                     [max_real(independent_roots(t, loop, rigid_noz, data_dir))
                      for t in times]))
        if not loop.drift and loop.actuator:
            rows.append((name, "booster-sym, TWD",
                         [max_real(booster_roots(t, loop, level=level))
                          for t in times]))
        if not loop.drift:
            rows.append((name, "booster-sym, no TWD",
                         [max_real(booster_roots(t, loop, NO_NOZZLE, level))
                          for t in times]))
    return rows


def print_table(rows, times) -> None:
    head = f"{'variant':44s} {'model':22s}" + "".join(f"{f't={t:g}':>9s}"
                                                      for t in times)
    print(head)
    print("-" * len(head))
    for name, model, values in rows:
        print(f"{name:44s} {model:22s}" + " ".join(_fmt(v) for v in values))


def _stable(values) -> bool:
    return all(v < 0 for v in values)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derivations.greensite_loop",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA,
                        help="directory of greensite_lpv.txt, greensite_controller.txt")
    parser.add_argument("--slx", type=Path, default=None,
                        help="the source repository's LV_Greensite.slx")
    parser.add_argument("--sweep", action="store_true",
                        help="also every second of the flight")
    args = parser.parse_args(argv)
    check = Checks("greensite_loop")
    times = SHIPPED_TIMES
    tb = _tables(args.data)
    raw = tb.raw

    heading("Step 1: the data")
    print(f"  independent model reads: {tb.source}")
    if raw:
        prof = load_profile()
        pairs = (("V", "V"), ("A6", "A6"), ("K1", "K1"), ("a3", "a3"),
                 ("omega1", "omega"), ("sigma_ins", "sigma_ins"),
                 ("phi_tvc", "phi_tvc"), ("phi_ins", "phi_ins"), ("Tc", "Tc"),
                 ("Mach", "Mach"), ("Alt", "Alt"), ("Q", "Q"))
        worst = max(float(np.max(np.abs(prof[a] - tb.lpv[b])
                                 / np.maximum(1e-300, np.abs(tb.lpv[b]))))
                    for a, b in pairs)
        check(worst < 1e-9, f"the project's greensite_profile.csv equals the raw "
              f"table in every column it transcribes (worst relative {worst:.1e})")
        ap = load_autopilot()
        k = [list(tb.ctl["time"]).index(t) for t in ap["t"]]
        same = all(np.allclose(ap[a], tb.ctl[b][k], rtol=1e-12, atol=0) for a, b in (
            ("K_theta", "Ktheta"), ("K_theta_dot", "Kthetad"),
            ("LP_omega", "LP omega")))
        check(same and ap["LP_zeta_zero"] == tb.ctl["LP zeta zero"][0]
              and ap["LP_zeta_pole"] == tb.ctl["LP zeta pole"][0],
              "greensite_autopilot.csv equals the raw controller table")
        om = np.interp(ap["t"], tb.lpv["time"], tb.lpv["omega"])
        check(np.allclose(ap["LP_omega"], om + 4.0, atol=1e-7),
              "LP omega = omega_1 + 4 rad/s at every tabulated time (the "
              "source model computes it so)")
    else:
        print("  (raw tables not found: transcription used; aero variants skipped)")
    for t in times:
        v = booster_vehicle(t)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            shipped = load_vehicle(ROOT / "booster_sym" / "data" / "vehicles"
                                   / f"greensite_t{int(t):03d}.toml")
        assert v.to_dict() == {**shipped.to_dict(), "source": v.source}
    check(True, "greensite_vehicle(t) is the shipped greensite_tNNN.toml at the "
          "five times")
    pts = [greensite_point(t, args.data) for t in times]
    check(all(p.sigma > 0 and p.phi_tvc > 0 and p.phi_ins > 0 for p in pts),
          "sigma_ins, phi_tvc, phi_ins > 0 at the five times: the sensor sits "
          "forward of the mode's forward node, slope sense opposite to the tail's")

    heading("Step 2: the reported finding, reproduced")
    re_pair = {}
    for act in ("nozzle", "vehicle"):
        re_pair[act] = []
        for t in times:
            om = greensite_point(t, args.data).omega
            z = bending_pair(shipped_closed_loop_poles(t, actuator=act), om)
            re_pair[act].append(z.real)
            print(f"  actuator {act!r:9s} t = {t:3d} s: first bending pair "
                  f"{z.real:+.3f} +/- {abs(z.imag):.3f}j")
    for act, what in (("nozzle", "the bare second-order actuator"),
                      ("vehicle", "the loaded nozzle (A2-5)")):
        x = re_pair[act]
        check(all(0.15 < v < 1.1 for v in x),
              f"shipped vehicles, notch form, {what}: closed_loop_poles puts the "
              f"first bending pair at Re {min(x):+.2f} ... {max(x):+.2f} 1/s, "
              "unstable at all five times")

    heading("Step 3: the independent model agrees with booster-sym")
    worst_ex, worst_twd, worst_api = 0.0, 0.0, 0.0
    eq = NozzleTerms.from_assumptions(GREENSITE_EQUIVALENT)
    shipped_noz = NozzleTerms.from_assumptions(SHIPPED)
    for t in times:
        for form in ("notch", "nmp"):
            for delay in (False, True):
                loop = Loop(filter=form, delay=delay)
                a = independent_roots(t, loop, eq, args.data)
                b = booster_roots(t, loop, GREENSITE_EQUIVALENT)
                worst_ex = max(worst_ex, match(a, b))
                a = independent_roots(t, loop, shipped_noz, args.data)
                b = booster_roots(t, loop)
                worst_twd = max(worst_twd, match(a, b))
            loop = Loop(filter=form, delay=False)
            worst_api = max(worst_api, match(
                booster_roots(t, loop), shipped_closed_loop_poles(t, loop)))
        ideal = Loop(actuator=False, delay=False)
        a = independent_roots(t, ideal, None, args.data)
        b = booster_roots(t, ideal, GREENSITE_EQUIVALENT)
        worst_ex = max(worst_ex, match(a, b))
    check(worst_api < 1e-9, "Loop + Controller with the filter alone is "
          f"closed_loop_poles(..., actuator='nozzle') (worst {worst_api:.1e})")
    check(worst_ex < 1e-6, "same equations (vanishing nozzle, no gimbal slope): "
          "python-control feedback and booster-sym agree on every closed-loop "
          "root, with and without delay, either filter, ideal actuator too "
          f"(worst relative {worst_ex:.1e})")
    check(worst_twd < 2e-3, "with the shipped nozzle assumptions (tail-wags-dog "
          "terms, gimbal slope) the independent free-body model agrees with "
          f"booster-sym's A-2 to {worst_twd:.1e} relative (booster-sym also "
          "shifts the system c.m. by m_n l_n/m, an O(4e-4) effect)")

    heading("Step 4: the evidence table (max Re of the closed-loop roots, 1/s)")
    rows = evidence(times, args.data, aero=False)
    print_table(rows, times)
    table = {(n, m): v for n, m, v in rows}

    def verdict(name: str) -> dict[str, bool]:
        return {m: _stable(v) for (n, m), v in table.items() if n == name}

    base = "shipped: notch form, actuator, no delay"
    delayed = [v for (n, _), v in table.items() if n == "shipped + 20 ms delay"]
    check(all(all(x > 0 for x in v) for (n, _), v in table.items() if n == base)
          and all(all(x > 0 for x in v[:3]) for v in delayed),
          "the notch form is unstable in every model, with and without the "
          "tail-wags-dog terms: at all five times without the delay, at 0, 40 "
          "and 72 s with it (the delay's lag helps, it does not suffice)")
    pairs = [(a_s, table[(n, m.replace("TWD", "no TWD"))])
             for (n, m), a_s in table.items() if m.endswith(", TWD")]
    check(all((a > 0) == (b > 0) for a_s, b_s in pairs
              for a, b in zip(a_s, b_s, strict=True)),
          "with or without the tail-wags-dog terms every variant has the same "
          "verdict at every time, in both models")
    key = ("shipped: notch form, actuator, no delay", "shipped + 20 ms delay",
           "filter: source's (s^2-2 zz W s+W^2)/(..)", "  same, no delay")
    d_twd = max(abs(a - b) for (n, m), a_s in table.items()
                if m == "booster-sym, TWD" and n in key
                for a, b in zip(a_s, table[(n, "booster-sym, no TWD")], strict=True))
    check(d_twd < 0.15, "in the baseline and the source-filter rows they move the "
          f"largest real part by at most {d_twd:.3f} 1/s: not the cause")
    nmp = "filter: source's (s^2-2 zz W s+W^2)/(..)"
    check(all(verdict(nmp).values()) and all(verdict("  same, no delay").values()),
          "the source model's filter form makes the baseline stable at all five "
          "times, in both models, with and without the tail-wags-dog terms, with "
          "and without the delay")
    check(all(verdict("sensor slope sign flipped").values()),
          "flipping the sensor slope sign also stabilizes (but contradicts the "
          "source model's theta_ins = theta + sigma_ins*eta, Step 6)")
    for name in ("gain sign flipped", "gains x 180/pi (deg/rad mix-up)",
                 "SR_rd = K_theta_dot (not /K_theta)", "filter: none",
                 "filter: dampings swapped"):
        check(not any(verdict(name).values()), f"{name}: unstable")
    check(all(verdict("filter: low-pass W^2/(s^2+2 zp W s+W^2)").values()),
          "a pure low pass (no zero: ignores the data's zero damping) also "
          "stabilizes")

    if raw:
        heading("Step 5: with Greensite's aerodynamics and translation")
        arows = evidence(times, args.data, aero=True)
        print_table(arows, times)
        atable = {(n, m): v for n, m, v in arows}
        check(not any(_stable(v) for (n, _), v in atable.items()
                      if n.startswith("aero: notch form")),
              "with aerodynamics (either V) the notch form is unstable")
        check(not any(_stable(v) for (n, _), v in atable.items()
                      if n.startswith("aero: gains x pi/180")),
              "gains read as per degree (x pi/180) leave the aerodynamically "
              "unstable rigid body unstable at max q")
        src_rows = [(n, m, v) for (n, m), v in atable.items()
                    if n.startswith("aero: source's")]
        check(all(max(v) < 1e-3 for _, _, v in src_rows)
              and all(_stable(v) for n, _, v in src_rows if "drift" in n),
              "with aerodynamics (either V, notches) the source model's filter "
              "form leaves no root above 1e-3 1/s, and with the drift gains "
              "every root is stable at all five times")
        r0 = independent_roots(0, Loop(aero=True, filter="nmp"), shipped_noz,
                               args.data)
        drift = r0[np.argmax(r0.real)]
        pt0 = greensite_point(0, args.data)
        print(f"  t = 0 s without the drift gains: the drift root {drift.real:+.2e} "
              f"1/s is the data's a1(0) = {pt0.a1:+.2e} > 0 (z'' = a1 V alpha "
              "+ ...; alpha = theta + z'/V), not the attitude loop")
        check(abs(drift.imag) < 1e-9 and 0 < drift.real < 1e-3
              and math.isclose(drift.real, pt0.a1, rel_tol=0.05),
              "the only non-negative root with aerodynamics at t = 0 is the "
              "slow drift mode, rate ~ a1(0)")
        for t in times:
            loop = Loop(aero=True, filter="nmp")
            a = bending_pair(independent_roots(t, loop, shipped_noz, args.data),
                             greensite_point(t, args.data).omega)
            b = bending_pair(booster_roots(t, loop, level="full"),
                             greensite_point(t, args.data).omega)
            print(f"  t = {t:3d} s: bending pair independent {a:.4f}, "
                  f"booster-sym full {b:.4f}")
            check(abs(a - b) < 0.02 * abs(b), f"t = {t:g} s: the bending pair "
                  "with aerodynamics agrees to 2 % (the rigid/drift roots differ: "
                  "booster-sym's A1-1/A1-2 translation (a_x, g) is not the "
                  "data's a1, a4)")

    heading("Step 6: which reading is the data's")
    print("  The source repository's Simulink model (LV_Greensite.slx, the model "
          "that uses these tables) has theta'' = A6 alpha + K1 beta, eta'' = "
          "-2*0.005*omega eta' - omega^2 eta - (phi_tvc Tc) beta, theta_ins = "
          "theta + sigma_ins eta, beta_c = -(Ktheta theta_ins + Kthetad "
          "thetad_ins + Kz z_ins + Kzd zd_ins): booster-sym's mapping of the "
          "sensor slope, the forcing and the gains is the source's.")
    W = 23.11
    values = (W * W, W * W, -2 * 0.2 * W, 2 * 0.5 * W, 1.0)
    readings = filter_assignments(values)
    for conv, num, den in readings:
        print(f"  {conv:14s} num {np.round(num, 4)}  den {np.round(den, 4)}")
    check(all(num[1] < 0 for _, num, _ in readings) and len(readings) >= 1,
          "every stable, unit-gain reading of the source filter's five coefficient "
          "signals (W^2, W^2, -2*zeta_z*W, 2*zeta_p*W, 1) has the numerator "
          "s-coefficient -2*zeta_z*W: zeros in the right half plane")
    monic = [r for r in readings if r[0] == "monic"]
    check(len(monic) == 1 and np.allclose(monic[0][1], (1, -0.4 * W, W * W)),
          "with the filter frequency W (rad/s, as documented) the reading is "
          "unique: (s^2 - 2 zeta_z W s + W^2)/(s^2 + 2 zeta_p W s + W^2)")
    for t in times:
        pt = greensite_point(t, args.data)
        jw = 1j * pt.omega
        ph = {f: np.degrees(np.angle(np.polyval(bending_filter(pt.W, f)[0], jw)
                                     / np.polyval(bending_filter(pt.W, f)[1], jw)))
              for f in ("notch", "nmp")}
        mag = abs(np.polyval(bending_filter(pt.W, "nmp")[0], jw)
                  / np.polyval(bending_filter(pt.W, "nmp")[1], jw))
        print(f"  t = {t:3d} s: filter phase at omega_1 = {pt.omega:.2f}: notch "
              f"{ph['notch']:+7.1f} deg, source {ph['nmp']:+7.1f} deg, "
              f"|F| = {20 * math.log10(mag):+.1f} dB (both)")
    if args.slx is not None:
        wiring = source_filter_wiring(args.slx)
        lp = [e for b, e in wiring.items() if b.startswith("low-pass filter")]
        for exprs in lp:
            print(f"  LV_Greensite.slx 'low-pass filter': the Varying Transfer "
                  f"Function's ports 1-6 are fed {exprs}")
        check(bool(lp) and any("-2" in x and "zita_z" in x for x in lp[0]),
              "LV_Greensite.slx: the zero-damping coefficient of the 'low-pass "
              "filter' is fed as (omega + 4)*K.LP.zita_z*(-2)")

    if args.sweep:
        heading("Step 7: the whole flight, every second (independent, TWD, delay)")
        tt = range(0, 151)
        notch = [max_real(independent_roots(t, Loop(), shipped_noz, args.data))
                 for t in tt]
        src = [max_real(independent_roots(t, Loop(filter="nmp"), shipped_noz,
                                          args.data)) for t in tt]
        print(f"  notch form unstable at {sum(x > 0 for x in notch)} of 151 s "
              f"(worst {max(notch):+.3f}); source form worst {max(src):+.3f} 1/s")
        check(max(src) < 0, "the source form is stable over the whole flight")
        for k in (0.5, 2.0):
            worst = max(max_real(independent_roots(t, Loop(filter="nmp", gain=k),
                                                   shipped_noz, args.data))
                        for t in times)
            print(f"  gains x {k:g}: worst {worst:+.3f} 1/s")

    print(f"\ngreensite_loop: all {len(check)} checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
