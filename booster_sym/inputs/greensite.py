"""Greensite's fictitious launch vehicle as booster-sym vehicles.

A. L. Greensite, *Analysis and Design of Space Vehicle Flight Control Systems*
(Spartan Books, 1970) uses a "fictitious launch vehicle" whose frozen-time
pitch-plane parameters, one set per second of flight (t = 0 ... 150 s), and
baseline autopilot are tabulated in the public repository
AlessandroZavoli/Rocket-Attitude-Dynamics (``GreensiteLPV_DATA.txt``,
``Controller.txt``). The figures used here are transcribed in
``booster_sym/data/greensite_profile.csv`` and
``booster_sym/data/greensite_autopilot.csv`` (each with a header naming the
source and the columns); nothing outside the package is read.

:func:`greensite_vehicle` turns the profile at a flight time into a
:class:`~booster_sym.inputs.vehicle.Vehicle` in the normalization of Hofmann & Kezer
(1962). The data lack what the tail-wags-dog terms need (nozzle mass, nozzle
inertia, nozzle c.m. offset, mode slope at the gimbal) and fix the mode shape
only up to a scale; every number added is a field of
:class:`GreensiteAssumptions`, whose docstring gives its value and reason.

Greensite's model, as the data is used
--------------------------------------
With Greensite's nozzle deflection ``delta_G``, bending coordinate ``eta``,
mode shape ``Y(x)`` (``x`` positive forward) and generalized mass
``M = integral Y**2 dm``::

    theta'' = A6*alpha + K1*delta_G,                      K1 = Tc*l_c/I
    eta'' + 2*zeta*omega*eta' + omega**2*eta = -Tc*phi_tvc*delta_G,
                                                         phi_tvc = Y_g/M
    theta_ins = theta + sigma_ins*eta,                    sigma_ins = dY/dx

(the data's row ``-phi_tvc*Tc`` is the modal forcing per radian; the
attitude and the attitude rate are both taken from the one inertial sensor,
"ins"). These three are mutually consistent when a station ``x`` moves
``x*theta + Y(x)*eta`` and turns ``theta + Y'(x)*eta``, with the gimbal at
``x = -l_c``.

Hofmann & Kezer's model
-----------------------
A1-6, A1-7 and A1-10 read ``u_g = v + l_g*w + sum phi_gi*q_i``,
``psi_g = w - sum lambda_gi*q_i`` and ``theta_() = p*theta + p*w -
sum p*lambda_()i*q_i``: the rigid rotation ``w`` moves the gimbal by
``+l_g*w`` and turns the centre line by ``+w``, so the local rotation of mode
``i`` in the same sense is ``-lambda_i*q_i``, i.e. ``lambda = d(phi)/dx``
with ``x`` positive forward. (The glossary's ``d(phi)/dX`` with the station
``X`` positive aft has the opposite sign; the numbers here follow the
equations, as does ``example.toml``: ``lambda_g/phi_g < 0`` at the tail.)
To leading order (A2-3, A2-4, A2-6, ``m_n -> 0``)::

    I*p**2*theta = -T*l_g*delta
    m*(p**2 + 2*zeta*omega*p + omega**2)*q = -T*phi_g*delta
    theta_ig = theta - lambda_ig*q

with the generalized mass normalized to the total mass ``m``.

The mapping
-----------
The rigid equations agree with ``T = Tc``, ``l_g = l_c`` and
``delta = -delta_G`` (Greensite's positive deflection gives a positive
``theta''``, the paper's a negative one). Both models then give the same
sensed attitude for a nozzle deflection iff the modal term relative to the
rigid one is the same, which fixes the normalization-free product::

    lambda_ig*phi_g/m = sigma_ins*phi_tvc            (1/kg * rad/m)

and ``T*phi_g*lambda_ig/m = Tc*phi_tvc*sigma_ins`` (forcing times pick-up).
The two mode shapes differ by a scale: ``phi = sqrt(m/M)*Y`` (so that the
paper's generalized mass is ``m``; the sign of a mode shape is free and is
chosen so that ``phi_g > 0``). The data give only ``Y_g/M``; the extra
assumption is Greensite's gimbal displacement ``Y_g``
(:attr:`GreensiteAssumptions.gimbal_displacement`, default 1: the mode shape
normalized to unit displacement at the gimbal, so ``M = 1/phi_tvc``; with it
``M/m`` is 0.29-0.37 over 0-100 s (0.69 at burnout), near the 0.25 of a
uniform free-free beam normalized at its end). Then::

    phi_g     = sqrt(m/M)*Y_g       = sqrt(m*phi_tvc*Y_g)                (-)
    lambda_ig = sqrt(m/M)*sigma_ins = sigma_ins*sqrt(m*phi_tvc/Y_g)      (1/m)
    lambda_rg = rate_gyro_slope_ratio*lambda_ig    (1: the same sensor)
    lambda_g  = -(kappa/L)*phi_g                                          (1/m)

``lambda_ig*phi_g/m = sigma_ins*phi_tvc`` whatever ``Y_g``; the tail-wags-dog
quantities (``l_i``, ``omega_zi``, ``a_bar_i``) are not normalization-free and
depend on ``Y_g``. The slope at the gimbal is not in the data: it is taken
from the first mode of a uniform free-free beam of length ``L``, whose end
turns about the nearest node, ``lambda_g/phi_g = -kappa/L`` with
``kappa = 4.65`` (``= sigma*beta*L`` with ``beta*L = 4.730``,
``sigma = 0.9825``). ``phi_ins`` (the displacement at the sensor, 0.5-0.8) is
not needed by an attitude-only loop; its sign is a check: ``Y_ins > 0`` and
``sigma_ins > 0`` with ``Y_g > 0`` put the sensor near the forward end of the
first mode, where the slope has the opposite sense to the tail's, so
``lambda_ig/phi_g > 0`` (the paper's cases 2 and 4) while
``lambda_g/phi_g < 0``.

Other keys: ``m = Tc/a3``, ``I = Tc*l_c/K1``, ``CNa_qS = -A6*I/l_alpha`` (so
that ``CNa_qS*l_p/I = -A6`` with ``l_p = l_alpha``: a centre of pressure ahead
of the c.m. is destabilizing), ``CD_qS`` (0: no drag in the data),
``V`` (the data's V; ``V(1)`` for ``t = 0``), ``g_cos_beta = g*cos(beta)``
(the data has no flight-path angle: ``beta = 0``), ``a_x = dV/dt =
(Tc + CD_qS)/m - g*cos(beta)`` (A1-2's ``a_x`` is the along-track acceleration;
stated assumption: the along-track balance with the assumed ``CD_qS`` and
``beta``; Greensite's ``a3 = Tc/m`` is the sensed acceleration, ``dV/dt +
g cos(beta)``), ``SR_rd = K_theta_dot/K_theta`` of the autopilot, each gain
interpolated linearly in time.

Examples
--------
>>> from booster_sym.inputs.greensite import greensite_vehicle
>>> v = greensite_vehicle(72.0)
>>> round(v.m), round(v.I, -3)
(73817, 3279000.0)
"""

from __future__ import annotations

import csv
import io
import math
import os
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass, fields
from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np
import tomli_w

from booster_sym.inputs.vehicle import MODE_KEYS, Vehicle, vehicle_from_dict

__all__ = [
    "GreensiteAssumptions",
    "autopilot_controller",
    "bending_filter",
    "write_shipped_controllers",
    "PROFILE_COLUMNS",
    "AUTOPILOT_COLUMNS",
    "SHIPPED_TIMES",
    "TAIL_WAGS_DOG_TIME",
    "TAIL_WAGS_DOG_ASSUMPTIONS",
    "SOURCE",
    "load_profile",
    "load_autopilot",
    "greensite_vehicle",
    "tail_wags_dog_vehicle",
    "vehicle_toml_text",
    "write_vehicle_toml",
    "write_shipped_vehicles",
]

#: Columns of ``greensite_profile.csv``, in file order.
PROFILE_COLUMNS: tuple[str, ...] = (
    "t",
    "V",
    "Q",
    "Mach",
    "Alt",
    "Tc",
    "a3",
    "K1",
    "A6",
    "omega1",
    "sigma_ins",
    "phi_tvc",
    "phi_ins",
)
#: Columns of ``greensite_autopilot.csv``, in file order.
AUTOPILOT_COLUMNS: tuple[str, ...] = ("t", "K_theta", "K_theta_dot", "LP_omega")
#: Scalar parameters in the header of ``greensite_autopilot.csv``.
_AUTOPILOT_SCALARS: tuple[str, ...] = ("LP_zeta_zero", "LP_zeta_pole")

#: Flight times (s) of the shipped ``greensite_tNNN.toml`` vehicles.
SHIPPED_TIMES: tuple[int, ...] = (0, 40, 72, 110, 150)

#: The reference, in one line.
SOURCE = (
    "A. L. Greensite, Analysis and Design of Space Vehicle Flight Control "
    "Systems (Spartan Books, 1970), fictitious launch vehicle, as tabulated in "
    "the public repository AlessandroZavoli/Rocket-Attitude-Dynamics "
    "(GreensiteLPV_DATA.txt, Controller.txt)"
)

_T_MIN = 0.0
_T_MAX = 150.0


@dataclass(frozen=True)
class GreensiteAssumptions:
    """Every number :func:`greensite_vehicle` adds to Greensite's data.

    The defaults are plausible choices, not data; each is stated in the
    ``source`` text of the vehicles built with it.

    Attributes
    ----------
    l_c : float, default 9.84
        Gimbal-to-c.m. distance ``l_g``, m, held constant over the flight (the
        max-q value of a study of the same vehicle; it reproduces the quoted
        ``I = 3.28e6 kg m^2`` from ``K1`` at t = 72 s). Used for ``l_g`` and
        ``I = Tc*l_c/K1``.
    l_alpha : float, default 10.39
        Centre-of-pressure-to-c.m. distance, m (forward positive), held
        constant at its max-q value (the real one moves with Mach number).
        Used for ``l_p`` and ``CNa_qS = -A6*I/l_alpha``.
    m_n : float, default 450.0
        Nozzle mass, kg (notional; as ``example.toml``).
    l_n : float, default 0.6
        Gimbal to nozzle c.m., m (notional; as ``example.toml``).
    I_n : float, default 250.0
        Nozzle moment of inertia about the gimbal, kg m^2 (notional; as
        ``example.toml``; at least ``m_n*l_n**2 = 162``).
    omega_n : float, default 70.0
        Nozzle-actuator natural frequency, rad/s (the second-order actuator
        used with this vehicle in the source repository; its 20 ms delay is
        not represented).
    zeta_n : float, default 0.7
        Nozzle-actuator damping ratio (the same actuator).
    zeta_1 : float, default 0.005
        Damping ratio of the first bending mode (the usual value for this
        vehicle; not in the data).
    length : float, default 23.0
        Vehicle length ``L``, m, for the slope at the gimbal. Not in the data:
        the uniform-rod length with the max-q radius of gyration,
        ``sqrt(12*I/m) = 23.1 m`` at t = 72 s (20.5-25.9 m over the flight);
        the sensor's ``sigma_ins/phi_ins = 0.22 1/m`` at max q, about
        ``4.65/21 m``, is of the same size.
    kappa : float, default 4.65
        ``-L*lambda_g/phi_g``: the end-slope factor of the first free-free
        mode of a uniform beam (its end turns about the nearest node, 0.215*L
        away), so ``lambda_g = -(kappa/L)*phi_g``. With ``l_g > L/kappa``
        it gives the paper's ordering ``omega_z0 > omega_z1``.
    gimbal_displacement : float, default 1.0
        ``Y_g``, the first-mode displacement at the gimbal in Greensite's
        normalization (the data give only ``phi_tvc = Y_g/M``): 1 is a mode
        shape normalized to unit displacement at the gimbal, so the
        generalized mass is ``M = Y_g/phi_tvc``. Fixes the paper's
        ``phi_g = sqrt(m*phi_tvc*Y_g)`` (generalized mass ``m``).
    rate_gyro_slope_ratio : float, default 1.0
        ``lambda_rg/lambda_ig``. The data has one inertial sensor giving both
        attitude and rate, so the rate gyro and the integrating gyro sit at
        the same station: 1.
    sr_rd : float or None, default None
        ``SR_rd``, s. ``None``: the autopilot's ``K_theta_dot/K_theta``, each
        gain interpolated linearly in time (PD law
        ``K_theta*(1 + p*K_theta_dot/K_theta)``, the paper's
        ``S_oc*(1 + p*SR_rd)``).
    cd_qs : float, default 0.0
        ``C_D*q*S``, N: the data has no drag.
    beta_deg : float, default 0.0
        The angle ``beta`` of ``g_cos_beta = g*cos(beta)``, degrees: the data
        has no flight-path angle, so 0.
    g : float, default 9.81
        Acceleration of gravity, m/s^2.
    """

    l_c: float = 9.84
    l_alpha: float = 10.39
    m_n: float = 450.0
    l_n: float = 0.6
    I_n: float = 250.0
    omega_n: float = 70.0
    zeta_n: float = 0.7
    zeta_1: float = 0.005
    length: float = 23.0
    kappa: float = 4.65
    gimbal_displacement: float = 1.0
    rate_gyro_slope_ratio: float = 1.0
    sr_rd: float | None = None
    cd_qs: float = 0.0
    beta_deg: float = 0.0
    g: float = 9.81

    def __post_init__(self) -> None:
        """Reject non-finite numbers and non-positive lengths and scales."""
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None:
                continue
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, float))
                or not math.isfinite(value)
            ):
                raise ValueError(f"{f.name} must be a finite number, got {value!r}")
        for name in ("l_c", "length", "gimbal_displacement"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)!r}")

    def describe(self) -> str:
        """One sentence listing every assumed value.

        Returns
        -------
        str
            ``"l_c = 9.84 m, ..."``, for ``source`` texts.
        """
        sr = (
            "K_theta_dot/K_theta of the autopilot (gains interpolated linearly)"
            if self.sr_rd is None
            else f"{self.sr_rd:g} s"
        )
        return (
            f"l_g = l_c = {self.l_c:g} m and l_p = l_alpha = {self.l_alpha:g} m "
            "(max-q values, held constant); T = Tc (all thrust gimballed); "
            f"nozzle m_n = {self.m_n:g} kg, l_n = {self.l_n:g} m, "
            f"I_n = {self.I_n:g} kg m^2 about the gimbal (notional); actuator "
            f"omega_n = {self.omega_n:g} rad/s, zeta_n = {self.zeta_n:g}; "
            f"bending damping {self.zeta_1:g}; mode shape normalized to "
            f"Greensite's gimbal displacement Y_g = {self.gimbal_displacement:g} "
            "(generalized mass M = Y_g/phi_tvc), rescaled to generalized mass m; "
            f"slope at the gimbal lambda_g = -({self.kappa:g}/L) phi_g with "
            f"L = {self.length:g} m (first free-free mode); one inertial sensor: "
            f"lambda_rg = {self.rate_gyro_slope_ratio:g} lambda_ig; SR_rd = {sr}; "
            f"CD_qS = {self.cd_qs:g} N; g_cos_beta = "
            f"{self.g:g} cos({self.beta_deg:g} deg) (no flight-path angle in "
            "the data); a_x = dV/dt = (Tc + CD_qS)/m - g_cos_beta (the "
            "along-track balance with these CD_qS and beta; Tc/m = a3 is the "
            "sensed acceleration)"
        )


#: Assumptions of the shipped ``tail_wags_dog.toml``: Greensite's vehicle at
#: burnout with a heavy gimballed engine (notional).
TAIL_WAGS_DOG_ASSUMPTIONS = GreensiteAssumptions(m_n=1600.0, l_n=1.2, I_n=3300.0)
#: Flight time (s) of the shipped ``tail_wags_dog.toml``.
TAIL_WAGS_DOG_TIME = 150

_TAIL_WAGS_DOG_NOTE = (
    "Tail-wags-dog case: Greensite's vehicle at burnout (t = "
    f"{TAIL_WAGS_DOG_TIME} s, its highest bending frequency) with a NOTIONAL "
    "heavy gimballed engine: the whole engine gimbals, "
    f"m_n = {TAIL_WAGS_DOG_ASSUMPTIONS.m_n:g} kg (about 1 t per MN of thrust, "
    f"a thrust-to-weight ratio near 100), l_n = {TAIL_WAGS_DOG_ASSUMPTIONS.l_n:g} "
    f"m, I_n = {TAIL_WAGS_DOG_ASSUMPTIONS.I_n:g} kg m^2 about the gimbal "
    "(m_n l_n^2 plus a radius of gyration of 0.79 m about the engine c.m.). "
    "The heavy engine lowers the mode's tail-wags-dog frequency omega_z1 "
    "below the thrusting bending frequency omega_1 sqrt(a_bar_1); a low "
    "bending frequency alone would not do it, since a_bar_1 is near 1."
)


# --------------------------------------------------------------------------
# data files


def _data_text(name: str) -> str:
    return resources.files("booster_sym").joinpath("data", name).read_text("utf-8")


def _read_csv(name: str) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    """Columns and ``# KEY = VALUE`` header scalars of a package CSV."""
    scalars: dict[str, float] = {}
    body: list[str] = []
    for line in _data_text(name).splitlines():
        if line.startswith("#"):
            key, sep, value = line[1:].partition("=")
            if sep and key.strip() in _AUTOPILOT_SCALARS:
                scalars[key.strip()] = float(value)
            continue
        if line.strip():
            body.append(line)
    reader = csv.reader(io.StringIO("\n".join(body)))
    header = next(reader)
    rows = [[float(x) for x in row] for row in reader]
    table = np.array(rows, dtype=float)
    return {key: table[:, j].copy() for j, key in enumerate(header)}, scalars


@cache
def _profile() -> dict[str, np.ndarray]:
    columns, _ = _read_csv("greensite_profile.csv")
    if tuple(columns) != PROFILE_COLUMNS:
        raise ValueError(f"greensite_profile.csv: unexpected columns {tuple(columns)}")
    for array in columns.values():
        array.setflags(write=False)
    return columns


@cache
def _autopilot() -> tuple[dict[str, np.ndarray], dict[str, float]]:
    columns, scalars = _read_csv("greensite_autopilot.csv")
    if tuple(columns) != AUTOPILOT_COLUMNS:
        raise ValueError(
            f"greensite_autopilot.csv: unexpected columns {tuple(columns)}"
        )
    for array in columns.values():
        array.setflags(write=False)
    return columns, scalars


def load_profile() -> dict[str, np.ndarray]:
    """Greensite's flight profile, one row per second (t = 0 ... 150 s).

    Returns
    -------
    dict of str to numpy.ndarray
        One array of 151 floats per column of ``greensite_profile.csv``
        (:data:`PROFILE_COLUMNS`: ``t, V, Q, Mach, Alt, Tc, a3, K1, A6,
        omega1, sigma_ins, phi_tvc, phi_ins``), as tabulated: ``V[0]`` is the
        suspect 0 of the source. Fresh copies, free to modify.
    """
    return {key: array.copy() for key, array in _profile().items()}


def load_autopilot() -> dict[str, np.ndarray | float]:
    """Greensite's baseline autopilot, every 10 s (t = 0 ... 150 s).

    Returns
    -------
    dict
        Arrays ``t``, ``K_theta`` (rad/rad), ``K_theta_dot`` (s) and
        ``LP_omega`` (rad/s) of ``greensite_autopilot.csv``, and the floats
        ``LP_zeta_zero`` (0.2) and ``LP_zeta_pole`` (0.5) of its header.
        Arrays are fresh copies. The bending filter is
        ``(s^2 - 2 LP_zeta_zero LP_omega s + LP_omega^2)/(s^2 + 2 LP_zeta_pole
        LP_omega s + LP_omega^2)`` (zeros in the right half plane; see the CSV
        header and :func:`bending_filter`).
    """
    columns, scalars = _autopilot()
    out: dict[str, np.ndarray | float] = {k: a.copy() for k, a in columns.items()}
    out.update(scalars)
    return out


def bending_filter(t: float):
    """The autopilot's second-order bending filter at flight time ``t``.

    ``F(s) = (s^2 - 2 zeta_z W s + W^2)/(s^2 + 2 zeta_p W s + W^2)`` with
    ``W`` the ``LP_omega`` column interpolated linearly in ``t``: the form of
    the source's Simulink model (non-minimum phase: it phase-stabilizes the
    first mode; derivations/greensite_loop.md).

    Parameters
    ----------
    t : float
        Flight time, 0 ... 150 s.

    Returns
    -------
    booster_sym.inputs.controller.Rational
        Coefficients highest power first.
    """
    from booster_sym.inputs.controller import Rational

    t = _check_time(t)
    ap = load_autopilot()
    W = float(np.interp(t, ap["t"], ap["LP_omega"]))
    zz, zp = float(ap["LP_zeta_zero"]), float(ap["LP_zeta_pole"])
    return Rational((1.0, -2 * zz * W, W * W), (1.0, 2 * zp * W, W * W))


def autopilot_controller(t: float, delay: bool = True):
    """Greensite's baseline loop at flight time ``t`` as a controller.

    ``S_oc = -K_theta`` (the source feeds back ``-(K_theta theta + K_theta_dot
    theta_dot)``), ``SR_rd = K_theta_dot/K_theta``, ``c2`` the bending filter,
    the repository's actuator (second order, 70 rad/s, 0.7) and its 20 ms
    transport delay (Pade, order 2).

    Parameters
    ----------
    t : float
        Flight time, 0 ... 150 s (gains interpolated linearly).
    delay : bool, default True
        Include the 20 ms delay.

    Returns
    -------
    booster_sym.inputs.controller.Controller
    """
    from booster_sym.inputs.controller import Actuator, Controller

    t = _check_time(t)
    ap = load_autopilot()
    k = float(np.interp(t, ap["t"], ap["K_theta"]))
    kd = float(np.interp(t, ap["t"], ap["K_theta_dot"]))
    return Controller(name=f"greensite_autopilot_t{_time_label(t)}", S_oc=-k,
                      SR_rd=kd / k, actuator=Actuator("second_order", omega=70.0,
                                                      zeta=0.7),
                      c2=bending_filter(t), delay=0.02 if delay else 0.0,
                      pade_order=2)


# --------------------------------------------------------------------------
# vehicles


def _check_time(t: float) -> float:
    if isinstance(t, bool) or not isinstance(t, (int, float, np.integer, np.floating)):
        raise TypeError(f"flight time must be a number, got {type(t).__name__}")
    t = float(t)
    if not (math.isfinite(t) and _T_MIN <= t <= _T_MAX):
        raise ValueError(f"flight time t = {t!r} s is outside the data (0 ... 150 s)")
    return t


def _at(column: str, t: float) -> float:
    prof = _profile()
    values = prof[column]
    if column == "V":  # V(0) = 0 is suspect: use V(1) at t = 0
        values = values.copy()
        values[0] = values[1]
    return float(np.interp(t, prof["t"], values))


def _time_label(t: float) -> str:
    return f"{int(t):03d}" if float(t).is_integer() else f"{t:g}"


def _build(t: float, a: GreensiteAssumptions, name: str, note: str | None) -> Vehicle:
    t = _check_time(t)
    Tc, a3, K1 = _at("Tc", t), _at("a3", t), _at("K1", t)
    m = Tc / a3
    I = Tc * a.l_c / K1  # noqa: E741 - the paper's symbol
    phi_tvc, sigma = _at("phi_tvc", t), _at("sigma_ins", t)
    y_g = a.gimbal_displacement
    phi_g = math.sqrt(m * phi_tvc * y_g)
    lambda_ig = sigma * math.sqrt(m * phi_tvc / y_g)
    lambda_g = -(a.kappa / a.length) * phi_g
    if a.sr_rd is None:
        ap, _ = _autopilot()
        k_theta = float(np.interp(t, ap["t"], ap["K_theta"]))
        k_theta_dot = float(np.interp(t, ap["t"], ap["K_theta_dot"]))
        sr_rd = k_theta_dot / k_theta
    else:
        sr_rd = float(a.sr_rd)
    g_cos_beta = a.g * math.cos(math.radians(a.beta_deg))
    data = {
        "name": name,
        "T": Tc,
        "m": m,
        "I": I,
        "l_g": a.l_c,
        "m_n": a.m_n,
        "l_n": a.l_n,
        "I_n": a.I_n,
        "omega_n": a.omega_n,
        "zeta_n": a.zeta_n,
        "SR_rd": sr_rd,
        "CNa_qS": -_at("A6", t) * I / a.l_alpha,
        "CD_qS": a.cd_qs,
        "l_p": a.l_alpha,
        "V": _at("V", t),
        "a_x": (Tc + a.cd_qs) / m - g_cos_beta,
        "g_cos_beta": g_cos_beta,
        "modes": [
            {
                "omega": _at("omega1", t),
                "zeta": a.zeta_1,
                "phi_g": phi_g,
                "lambda_g": lambda_g,
                "lambda_rg": a.rate_gyro_slope_ratio * lambda_ig,
                "lambda_ig": lambda_ig,
            }
        ],
    }
    v0 = " (V(1) used: the tabulated V(0) = 0 is suspect)" if t < 1.0 else ""
    source = (
        f"Greensite's fictitious launch vehicle at t = {t:g} s (Q = "
        f"{_at('Q', t):.6g} Pa): {SOURCE}; transcribed in booster_sym/data/"
        "greensite_profile.csv and greensite_autopilot.csv, mapped by "
        "booster_sym.inputs.greensite. From the data: T = Tc, m = Tc/a3, "
        "I = Tc l_c/K1, omega_1, phi_g_1 = sqrt(m phi_tvc Y_g), "
        "lambda_ig_1 = sigma_ins sqrt(m phi_tvc/Y_g) (so that lambda_ig phi_g/m "
        "= sigma_ins phi_tvc), CNa_qS = -A6 I/l_alpha, V" + v0 + ". "
        "Assumed: " + a.describe() + "."
    )
    if note:
        source = note + " " + source
    data["source"] = source
    return vehicle_from_dict(data, f"<greensite t={t:g}>")


def greensite_vehicle(
    t: float, assumptions: GreensiteAssumptions = GreensiteAssumptions()
) -> Vehicle:
    """Greensite's vehicle at flight time ``t`` as a booster-sym vehicle.

    Parameters
    ----------
    t : float
        Flight time, s, in ``[0, 150]``. The profile is interpolated linearly
        between whole seconds (each column, then the derived keys), so a
        whole ``t`` uses that row of the data.
    assumptions : GreensiteAssumptions, optional
        The numbers not in the data (see :class:`GreensiteAssumptions` and the
        module docstring for the mapping).

    Returns
    -------
    Vehicle
        One bending mode; name ``"greensite_tNNN"`` (``NNN`` the whole
        seconds, or ``t`` itself when fractional), a ``source`` paragraph
        naming the data and every assumption, path ``"<greensite t=...>"``.

    Raises
    ------
    ValueError
        If ``t`` is outside ``[0, 150]`` or not finite, or the assumptions
        make an invalid vehicle (:class:`~booster_sym.inputs.vehicle.VehicleError`).
    TypeError
        If ``t`` is not a number.

    Warns
    -----
    VehicleWarning
        For degenerate assumptions (e.g. ``I_n < m_n*l_n**2``).
    """
    t = _check_time(t)
    return _build(t, assumptions, f"greensite_t{_time_label(t)}", None)


def tail_wags_dog_vehicle() -> Vehicle:
    """The shipped tail-wags-dog case (``tail_wags_dog.toml``).

    Returns
    -------
    Vehicle
        :func:`greensite_vehicle` at :data:`TAIL_WAGS_DOG_TIME` (150 s,
        burnout) with :data:`TAIL_WAGS_DOG_ASSUMPTIONS` (a notional heavy
        gimballed engine), named ``"tail_wags_dog"``; its first mode has
        ``omega_1*sqrt(a_bar_1) > omega_z1``.
    """
    return _build(
        TAIL_WAGS_DOG_TIME,
        TAIL_WAGS_DOG_ASSUMPTIONS,
        "tail_wags_dog",
        _TAIL_WAGS_DOG_NOTE,
    )


# --------------------------------------------------------------------------
# TOML output

_UNITS = {
    "T": "N",
    "m": "kg",
    "I": "kg m^2, about the c.m.",
    "l_g": "m, c.m. to gimbal",
    "m_n": "kg",
    "l_n": "m, gimbal to nozzle c.m.",
    "I_n": "kg m^2, about the gimbal",
    "omega_n": "rad/s",
    "zeta_n": "-",
    "SR_rd": "s",
    "CNa_qS": "N/rad",
    "CD_qS": "N",
    "l_p": "m, centre of pressure forward of the c.m.",
    "V": "m/s",
    "a_x": "m/s^2",
    "g_cos_beta": "m/s^2",
    "omega": "rad/s",
    "zeta": "-",
    "phi_g": "-",
    "lambda_g": "1/m",
    "lambda_rg": "1/m",
    "lambda_ig": "1/m",
}


def _units_comment() -> list[str]:
    """The unit of every key, as comment lines (TOML keeps no inline comments)."""
    keys = {key: f"modes.{key}" if key in MODE_KEYS else key for key in _UNITS}
    width = max(map(len, keys.values()))
    return ["Units (SI):"] + [f"  {keys[key]:<{width}}  {unit}"
                              for key, unit in _UNITS.items()]


def _check_finite(data: dict) -> None:
    """Raise ``ValueError`` for a non-finite number (TOML would write ``nan``)."""
    numbers = [v for v in data.values() if isinstance(v, float)]
    numbers += [v for mode in data["modes"] for v in mode.values()]
    for value in numbers:
        if not math.isfinite(value):
            raise ValueError(f"cannot write a non-finite number {value!r}")


def vehicle_toml_text(vehicle: Vehicle, comment: str | None = None) -> str:
    """The TOML text of a vehicle file.

    The document is ``tomli_w.dumps(vehicle.to_dict())`` after a ``#`` comment
    header: ``comment`` (if given) and the unit of every key.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle; every number is written with ``repr`` (exact round trip).
    comment : str, optional
        Text for the ``#`` comment header (one comment line per line).

    Returns
    -------
    str
        A document :func:`~booster_sym.inputs.vehicle.load_vehicle` reads back to the
        same values (``tomllib.loads`` of it equals ``vehicle.to_dict()``).

    Raises
    ------
    ValueError
        For a non-finite number.
    """
    data = vehicle.to_dict()
    _check_finite(data)
    header: list[str] = []
    if comment:
        header += comment.splitlines() + [""]
    header += _units_comment()
    lines = [f"# {line}".rstrip() for line in header]
    return "\n".join(lines) + "\n\n" + tomli_w.dumps(data)


def write_vehicle_toml(
    vehicle: Vehicle, path: str | os.PathLike[str], comment: str | None = None
) -> Path:
    r"""Write a vehicle as a TOML file (:func:`vehicle_toml_text`).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    path : str or path-like
        The file to write (UTF-8, ``\n`` line ends).
    comment : str, optional
        Text for a ``#`` comment header.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    path = Path(path)
    path.write_text(vehicle_toml_text(vehicle, comment), encoding="utf-8", newline="\n")
    return path


def _comment(vehicle: Vehicle, title: str) -> str:
    body = textwrap.fill(vehicle.source, width=76, break_long_words=False,
                         break_on_hyphens=False)  # fmt: skip
    return (
        f"{title}\n"
        "Generated by booster_sym.inputs.greensite "
        "(python -m booster_sym.inputs.greensite);\n"
        "do not edit by hand: change the code or GreensiteAssumptions and\n"
        "regenerate. SI units throughout.\n\n"
        f"{body}"
    )


def write_shipped_vehicles(
    directory: str | os.PathLike[str] | None = None,
    times: Sequence[int] = SHIPPED_TIMES,
) -> list[Path]:
    """Regenerate the shipped Greensite and tail-wags-dog vehicle files.

    Parameters
    ----------
    directory : str or path-like, optional
        Where to write; by default the package's ``data/vehicles``.
    times : sequence of int, default SHIPPED_TIMES
        Flight times of the ``greensite_tNNN.toml`` files.

    Returns
    -------
    list of pathlib.Path
        The files written, ``tail_wags_dog.toml`` last.
    """
    if directory is None:
        directory = Path(__file__).resolve().parents[1] / "data" / "vehicles"
    directory = Path(directory)
    written = []
    for t in times:
        v = greensite_vehicle(t)
        title = f"Greensite's fictitious launch vehicle at t = {t} s."
        written.append(
            write_vehicle_toml(v, directory / f"{v.name}.toml", _comment(v, title))
        )
    v = tail_wags_dog_vehicle()
    title = "Tail-wags-dog case: omega_1*sqrt(a_bar_1) > omega_z1."
    written.append(
        write_vehicle_toml(v, directory / "tail_wags_dog.toml", _comment(v, title))
    )
    return written


# regeneration script: python -m booster_sym.inputs.greensite [DIR]
if __name__ == "__main__":
    import sys

    for written_path in write_shipped_vehicles(*sys.argv[1:2]):
        print(written_path)


def write_shipped_controllers(directory: str | Path | None = None) -> list[Path]:
    """Write ``greensite_tTTT.toml`` (the baseline autopilot) at the shipped times.

    Parameters
    ----------
    directory : str or Path, optional
        Default ``booster_sym/data/controllers`` of the source tree.

    Returns
    -------
    list of Path
    """
    from booster_sym._base.io import atomic_write_text
    from booster_sym.inputs.controller import controller_toml

    out = Path(directory) if directory is not None else (
        Path(__file__).resolve().parents[1] / "data" / "controllers")
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for t in SHIPPED_TIMES:
        c = autopilot_controller(t)
        comment = (f"Greensite's baseline autopilot at t = {t:g} s: {SOURCE}.\n"
                   "S_oc = -K_theta, SR_rd = K_theta_dot/K_theta, c2 the bending\n"
                   "filter (s^2 - 2 zeta_z W s + W^2)/(s^2 + 2 zeta_p W s + W^2)\n"
                   "(the source's Simulink form, derivations/greensite_loop.md),\n"
                   "the repository's actuator (70 rad/s, 0.7) and 20 ms delay.\n"
                   "Generated by "
                   "booster_sym.inputs.greensite.write_shipped_controllers.")
        target = out / f"greensite_t{_time_label(t)}.toml"
        atomic_write_text(target, controller_toml(c, comment))
        written.append(target)
    return written
