"""Vehicle data: numbers for the glossary symbols, read from TOML files.

A vehicle file is a flat TOML document. The booster and nozzle constants of
the glossary (:mod:`booster_sym.symbolic.symbols`) are required top-level keys; the
lumped aerodynamic and trajectory constants are optional top-level keys
(default ``0.0``); bending modes are an array of tables ``[[modes]]``, each
with ``omega, zeta, phi_g, lambda_g, lambda_rg, lambda_ig``. Zero modes (a
rigid booster) is legal. Optional keys of the terms beyond A-1 (default
``0.0``; only the ``full`` level uses them,
:data:`booster_sym.symbolic.equations.BEYOND_A1`):
``Cmq_qSl`` at top level (after the aero keys) and ``phi_p, lambda_p`` in a
``[[modes]]`` table (after its required keys)::

    name = "example"
    source = "where the numbers come from"
    T = 1.52e6
    m = 7.38e4
    ...
    [[modes]]
    omega = 18.9
    ...

Every problem with a file raises :class:`VehicleError` (a ``ValueError``)
whose ``str()`` is one line, ``"{file}: {field}: {message}"``; only the first
problem is reported, with fields checked in a fixed order:

1. the file can be read, is UTF-8 (a leading byte-order mark is ignored)
   and is valid TOML (fields ``<file>`` and ``<toml>``);
2. top level: unknown keys (with the closest valid key suggested), then
   missing required keys, then ``name`` and ``source``, then the numbers in
   glossary order (``T, m, I, l_g, m_n, l_n, I_n, omega_n, zeta_n, SR_rd``,
   then ``CNa_qS, CD_qS, l_p, V, a_x, g_cos_beta``): each must be an int or
   float (never a bool or a string, which is never evaluated), finite, and
   satisfy the glossary's sign assumption (``> 0`` or ``>= 0``);
3. ``modes``: an array of tables; then mode by mode, unknown keys, missing
   keys and the numbers in the order above;
4. the numeric domain (:data:`DOMAIN`, :func:`check_domain`; the README's
   "Numeric domain"): the unit system and dimensionless ratios within which
   the float64 analyses answer, in :data:`DOMAIN` order; then no number may
   be subnormal (nonzero but below ``sys.float_info.min`` in magnitude: a
   field without a lower bound, such as ``V`` or ``phi_g``, may be 0 or
   tiny, but not carry fewer than 53 bits or have an infinite reciprocal).

``name`` and ``source`` may hold any text, control characters included; they
are escaped wherever they are shown (terminal, report, figures) and in every
message (:class:`VehicleError` is always one printable line).

Degenerate but legal data issue a :class:`VehicleWarning` instead (with a
``code`` of :data:`DEGENERATE_CASES`): a mode without a tail-wags-dog zero
(``l_i = 0``), a mode the integrating gyro does not sense (``lambda_ig_i =
0``), a mode destabilized by thrust (``a_bar_i <= 0``; ``a_bar_i = 0``: no
static gain), a rigid body without a tail-wags-dog zero (``I_E = 0``) or
without a moment from the nozzle (``S_theta = 0``), a nozzle inertia below
``m_n l_n**2`` and two modes with equal frequencies.

Field names in messages are dotted paths with 1-based mode numbers, such as
``modes[2].omega``.
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from booster_sym._base.shipped import ShippedKind
from booster_sym._base.text import one_line as _one_line
from booster_sym._base.text import suggestion as _suggestion
from booster_sym.inputs.validate import InputError, loads, number, read_file
from booster_sym.inputs.validate import describe as _describe

__all__ = [
    "VehicleError",
    "VehicleWarning",
    "sensed_acceleration",
    "Mode",
    "Vehicle",
    "REQUIRED_KEYS",
    "BOOSTER_KEYS",
    "AERO_KEYS",
    "BEYOND_KEYS",
    "MODE_BEYOND_KEYS",
    "MODE_KEYS",
    "mode_key",
    "load_vehicle",
    "find_vehicle",
    "vehicle_from_dict",
    "DomainBound",
    "DOMAIN",
    "check_domain",
    "reference_frequency",
    "vanishes",
    "DEGENERATE_CASES",
    "builtin_vehicle",
    "builtin_names",
]

#: Required numeric top-level keys (booster and nozzle constants), in the
#: order they are checked, with the sign assumption of the glossary.
_BOOSTER_SIGNS: tuple[tuple[str, str], ...] = (
    ("T", "positive"),
    ("m", "positive"),
    ("I", "positive"),
    ("l_g", "positive"),
    ("m_n", "positive"),
    ("l_n", "real"),
    ("I_n", "positive"),
    ("omega_n", "positive"),
    ("zeta_n", "nonnegative"),
    ("SR_rd", "nonnegative"),
)
#: Optional numeric top-level keys (lumped aerodynamics, trajectory).
_AERO_SIGNS: tuple[tuple[str, str], ...] = (
    ("CNa_qS", "real"),
    ("CD_qS", "real"),
    ("l_p", "real"),
    ("V", "nonnegative"),
    ("a_x", "real"),
    ("g_cos_beta", "real"),
)
#: Keys of one ``[[modes]]`` table, all required.
_MODE_SIGNS: tuple[tuple[str, str], ...] = (
    ("omega", "positive"),
    ("zeta", "nonnegative"),
    ("phi_g", "real"),
    ("lambda_g", "real"),
    ("lambda_rg", "real"),
    ("lambda_ig", "real"),
)

#: Optional keys beyond A-1 (default 0; only the ``full`` level uses them):
#: top level, and per ``[[modes]]`` table.
_BEYOND_SIGNS: tuple[tuple[str, str], ...] = (("Cmq_qSl", "real"),)
_MODE_BEYOND_SIGNS: tuple[tuple[str, str], ...] = (
    ("phi_p", "real"),
    ("lambda_p", "real"),
)

REQUIRED_KEYS: tuple[str, ...] = ("name",) + tuple(k for k, _ in _BOOSTER_SIGNS)
"""Required top-level keys, in checking order."""
BOOSTER_KEYS: tuple[str, ...] = REQUIRED_KEYS[1:]
"""Booster and nozzle constants (required): the numbers of :data:`REQUIRED_KEYS`."""
AERO_KEYS: tuple[str, ...] = tuple(k for k, _ in _AERO_SIGNS)
"""Optional aerodynamic/trajectory top-level keys (default ``0.0``)."""
MODE_KEYS: tuple[str, ...] = tuple(k for k, _ in _MODE_SIGNS)
"""Required keys of each ``[[modes]]`` table."""
BEYOND_KEYS: tuple[str, ...] = tuple(k for k, _ in _BEYOND_SIGNS)
"""Optional top-level keys of the terms beyond A-1 (default ``0.0``): the
pitch-damping derivative ``Cmq_qSl`` (N m s/rad, negative damps)."""
MODE_BEYOND_KEYS: tuple[str, ...] = tuple(k for k, _ in _MODE_BEYOND_SIGNS)
"""Optional keys of a ``[[modes]]`` table beyond A-1 (default ``0.0``): the
deflection ``phi_p`` and slope ``lambda_p`` (1/m) at the centre of pressure."""

_BOOSTER_KEYS: tuple[str, ...] = tuple(k for k, _ in _BOOSTER_SIGNS)
_OPTIONAL_KEYS: tuple[str, ...] = ("source",) + AERO_KEYS + BEYOND_KEYS + ("modes",)
_TOP_KEYS: tuple[str, ...] = REQUIRED_KEYS + _OPTIONAL_KEYS

DEGENERATE_CASES: dict[str, str] = {
    "no-tail-wags-dog-zero": "l_i = l_n*phi_g - (I_n/m_n)*lambda_g = 0: the mode's "
                             "tail-wags-dog zero is at infinity (omega_z_sq null)",
    "no-rigid-tail-wags-dog-zero": "I_E = I_n + m_n*l_n*l_g = 0: the rigid body's "
                                   "tail-wags-dog zero is at infinity "
                                   "(omega_z0_sq null)",
    "no-rigid-moment": "l_g*m + l_n*m_n = 0: the nozzle angle gives no rigid-body "
                       "moment (S_theta = 0; every K_j null)",
    "not-sensed-integrating": "lambda_ig_i = 0: K_i is formed with lambda_rg_i",
    "thrust-divergent": "a_bar_i <= 0: no resonance (resonance null)",
    "no-static-gain": "a_bar_i = 0: a pole at p = 0; S_q_i and K_i do not exist "
                      "(null), the monic gain k_i does",
    "no-forcing-constant": "S_q_i = 0 (l_i != 0): omega_zi = 0; K_i = 0 and its "
                           "criterion undefined (null), the monic gain k_i given",
    "not-excited": "mode i not forced or not sensed: it adds no locus "
                   "(k_i = 0, criteria null)",
    "nozzle-inertia": "I_n < m_n*l_n**2",
    "no-rigid-response": "S_theta = 0 and I_E = 0: theta_bar/delta vanishes "
                         "identically; the first locus step has no monic gain "
                         "(k null)",
    "equal-frequencies": "two modes with equal omega (identical poles: their "
                         "factor cancels in the locus step)",
    "export-mismatch": "an exported function's zeros and poles reproduce it only "
                       "approximately (ill-conditioned zeros)",
    "zeros-by-mpmath": "the float route lost finite zeros (a domain corner): the "
                       "zeros come from the mpmath route, a note says so",
    "zeros-missing": "the float route lost finite zeros and the mpmath route "
                     "failed too: the zero set is incomplete",
    "slope-inconsistent": "a mode-shape table's slopes disagree with the "
                          "derivative of its deflections",
    "gimbal-shape": "a mode-shape table disagrees with the mode's phi_g or "
                    "lambda_g at the gimbal (x = -l_g)",
    "a_x-sensed": "a_x equals the sensed acceleration (T + CD_qS)/m with "
                  "g_cos_beta != 0: A1-2's a_x is dV/dt = (T + CD_qS)/m - "
                  "g_cos_beta (a warning only; the value is used as given)",
}
"""The degenerate but legal cases: warning code -> what the documents give.

:class:`VehicleWarning` (at load) and :class:`booster_sym.numeric.fig2.ModelWarning`
(in the analyses) carry these codes; the ``warnings`` lists of the JSON
documents name the field and the case."""

_BUILTIN_PREFIX = "<built-in:"
_A_X_SENSED_RTOL = 0.05
"""``a_x`` within this fraction of ``|g_cos_beta|`` of ``(T + CD_qS)/m`` warns."""
_L_I_RTOL = 1e-12
_OMEGA_RTOL = 1e-12


class VehicleError(InputError):
    """A vehicle file or dictionary that cannot be used.

    Parameters
    ----------
    file : str
        The file (or ``"<built-in:NAME>"``, or the label given to
        :func:`vehicle_from_dict`) the data came from.
    field : str
        Dotted path of the offending entry, with 1-based mode numbers
        (``"modes[2].omega"``), or ``"<file>"``, ``"<toml>"``, ``"<root>"``.
    message : str
        What is wrong, in one line.

    Notes
    -----
    ``str(err)`` is always one line: ``"{file}: {field}: {message}"``; every
    input's error (``ControllerError``, ``ProfileError``, ...) is one of these.
    """


class VehicleWarning(UserWarning):
    """Degenerate but legal vehicle data.

    Parameters
    ----------
    file : str
        The file the data came from.
    field : str
        Dotted path of the entry concerned (``"modes[1]"``, ``"I_n"``...).
    message : str
        What is degenerate, in one line.
    code : str, optional
        Which degenerate case (one of :data:`DEGENERATE_CASES`); the same
        ``(field, code)`` names the case in
        :class:`booster_sym.numeric.fig2.ModelWarning`, so that the command line
        prints each case once.

    Notes
    -----
    ``str(w)`` is ``"{file}: {field}: {message}"``.
    """

    def __init__(self, file: str, field: str, message: str, code: str = "") -> None:
        super().__init__(str(file), str(field), str(message), str(code))
        self.file = str(file)
        self.field = str(field)
        self.message = str(message)
        self.code = str(code)

    def __str__(self) -> str:
        """Return ``"{file}: {field}: {message}"`` on one line."""
        return _one_line(f"{self.file}: {self.field}: {self.message}")


@dataclass(frozen=True)
class Mode:
    """Constants of one bending mode (normalized to the total mass ``m``).

    Attributes
    ----------
    omega : float
        Undamped natural frequency, rad/s (> 0).
    zeta : float
        Damping ratio (>= 0).
    phi_g : float
        Normalized deflection at the gimbal (-).
    lambda_g : float
        Normalized slope at the gimbal, 1/m.
    lambda_rg : float
        Normalized slope at the rate gyro, 1/m.
    lambda_ig : float
        Normalized slope at the rate-integrating gyro, 1/m.
    phi_p : float, default 0.0
        Normalized deflection at the centre of pressure (-), beyond A-1: the
        normal force acting through the mode (the ``full`` level only).
    lambda_p : float, default 0.0
        Normalized slope at the centre of pressure, 1/m, beyond A-1.
    """

    omega: float
    zeta: float
    phi_g: float
    lambda_g: float
    lambda_rg: float
    lambda_ig: float
    phi_p: float = 0.0
    lambda_p: float = 0.0

    def __post_init__(self) -> None:
        """Store every constant as a float."""
        for key in MODE_KEYS + MODE_BEYOND_KEYS:
            object.__setattr__(self, key, float(getattr(self, key)))

    def values(self, i: int) -> dict[str, float]:
        """Return the constants keyed by glossary name with suffix ``_i``.

        Parameters
        ----------
        i : int
            1-based mode number.

        Returns
        -------
        dict of str to float
            ``{"omega_i": ..., "zeta_i": ..., ..., "lambda_ig_i": ...}``, then
            ``phi_p_i``, ``lambda_p_i`` where nonzero (absent is 0: A-1).
        """
        out = {mode_key(key, i): getattr(self, key) for key in MODE_KEYS}
        out.update({mode_key(key, i): getattr(self, key) for key in MODE_BEYOND_KEYS
                    if getattr(self, key) != 0.0})
        return out


def mode_key(name: str, i: int) -> str:
    """The value-dict key of mode ``i``'s constant ``name``, e.g. ``omega_2``.

    The one place (with :meth:`Mode.values`) that spells the mode keys of
    :meth:`Vehicle.values`.

    Parameters
    ----------
    name : str
        One of :data:`MODE_KEYS`.
    i : int
        1-based mode number.

    Returns
    -------
    str
    """
    return f"{name}_{i}"


def _default_aero() -> dict[str, float]:
    return dict.fromkeys(AERO_KEYS, 0.0)


@dataclass(frozen=True)
class Vehicle:
    """Numbers for every glossary constant of one booster.

    Attributes
    ----------
    name : str
        Vehicle name.
    T, m, I, l_g, m_n, l_n, I_n, omega_n, zeta_n, SR_rd : float
        Booster and nozzle constants (SI units, see
        :mod:`booster_sym.symbolic.symbols`).
    modes : tuple of Mode
        Bending modes, mode 1 first; may be empty (rigid booster).
    aero : dict of str to float
        ``CNa_qS, CD_qS, l_p, V, a_x, g_cos_beta``; always all present
        (missing ones are ``0.0``).
    source : str
        Free text: where the numbers come from.
    path : str
        The file the vehicle came from, or ``"<built-in:NAME>"``.
    shapes : tuple of ModeShape or None
        Per mode its shape table (``stations``, ``phi``, ``lambda`` in the
        ``[[modes]]`` entry: :mod:`booster_sym.inputs.modeshape`), None where it has
        none; empty when no mode has one.
    Cmq_qSl : float, default 0.0
        Pitch-damping derivative beyond A-1 (N m s/rad): the aerodynamic moment
        about the c.m., in the sense of ``theta``, per unit angular velocity of
        the rigid centre line; negative damps (the ``full`` level only).

    Notes
    -----
    Building a ``Vehicle`` directly does no range checking; use
    :func:`vehicle_from_dict` or :func:`load_vehicle` for validated data.
    ``aero`` is not part of the hash.
    """

    name: str
    T: float
    m: float
    I: float  # noqa: E741 - the paper's symbol
    l_g: float
    m_n: float
    l_n: float
    I_n: float
    omega_n: float
    zeta_n: float
    SR_rd: float
    modes: tuple[Mode, ...] = ()
    aero: dict[str, float] = field(default_factory=_default_aero, hash=False)
    source: str = ""
    path: str = "<dict>"
    shapes: tuple = field(default=(), hash=False, compare=False, repr=False)
    Cmq_qSl: float = 0.0

    def __post_init__(self) -> None:
        """Store floats, a tuple of modes and all six aero keys."""
        object.__setattr__(self, "Cmq_qSl", float(self.Cmq_qSl))
        for key in _BOOSTER_KEYS:
            object.__setattr__(self, key, float(getattr(self, key)))
        modes = tuple(self.modes)
        for i, mode in enumerate(modes, start=1):
            if not isinstance(mode, Mode):
                raise VehicleError(
                    self.path,
                    f"modes[{i}]",
                    f"expected a Mode, got {type(mode).__name__}",
                )
        object.__setattr__(self, "modes", modes)
        aero = dict(self.aero)
        for key in aero:
            if key not in AERO_KEYS:
                raise VehicleError(
                    self.path,
                    f"aero.{key}",
                    f"unknown aero key {key!r}{_suggestion(str(key), AERO_KEYS)}",
                )
        object.__setattr__(
            self, "aero", {key: float(aero.get(key, 0.0)) for key in AERO_KEYS}
        )

    @property
    def n_modes(self) -> int:
        """Number of bending modes."""
        return len(self.modes)

    def values(self) -> dict[str, float]:
        """Numbers keyed by glossary symbol name.

        Returns
        -------
        dict of str to float
            The booster keys (``T, m, I, ...``), the aero keys and, per mode
            ``i``, ``omega_i, zeta_i, phi_g_i, lambda_g_i, lambda_rg_i,
            lambda_ig_i``; the constants beyond A-1 (``Cmq_qSl``, ``phi_p_i``,
            ``lambda_p_i``) only where nonzero.
        """
        out = {key: getattr(self, key) for key in _BOOSTER_KEYS}
        out.update(self.aero)
        if self.Cmq_qSl != 0.0:
            out["Cmq_qSl"] = self.Cmq_qSl
        for i, mode in enumerate(self.modes, start=1):
            out.update(mode.values(i))
        return out

    def to_dict(self) -> dict[str, Any]:
        """Return the vehicle as a TOML-like dictionary.

        Returns
        -------
        dict
            Accepted by :func:`vehicle_from_dict`; ``path`` is not included.
        """
        out: dict[str, Any] = {"name": self.name, "source": self.source}
        out.update({key: getattr(self, key) for key in _BOOSTER_KEYS})
        out.update(self.aero)
        if self.Cmq_qSl != 0.0:
            out["Cmq_qSl"] = self.Cmq_qSl
        out["modes"] = [
            {key: getattr(mode, key) for key in MODE_KEYS}
            | {key: getattr(mode, key) for key in MODE_BEYOND_KEYS
               if getattr(mode, key) != 0.0}
            for mode in self.modes
        ]
        return out

    def replace(self, **changes: Any) -> Vehicle:
        """Return a copy with some attributes changed (:func:`dataclasses.replace`).

        Parameters
        ----------
        **changes
            New attribute values, e.g. ``T=1.6e6``.

        Returns
        -------
        Vehicle
            The modified copy (not re-validated).
        """
        return dataclasses.replace(self, **changes)

    def with_modes(self, modes: Iterable[Mode]) -> Vehicle:
        """Return a copy with other bending modes (e.g. ``v.modes[:1]``).

        Parameters
        ----------
        modes : iterable of Mode
            The new modes, mode 1 first.

        Returns
        -------
        Vehicle
            The modified copy.
        """
        return dataclasses.replace(self, modes=tuple(modes))


# --------------------------------------------------------------------------
# validation


def _check_keys(
    file: str,
    table: Mapping[Any, Any],
    valid: tuple[str, ...],
    required: tuple[str, ...],
    prefix: str,
) -> None:
    """Reject unknown keys (table order), then missing keys (``required`` order)."""
    for key in table:
        if key not in valid:
            name = str(key)
            if prefix == "" and name == "aero":
                hint = "; put the aero keys (" + ", ".join(AERO_KEYS) + ") at top level"
            else:
                hint = _suggestion(name, valid)
            raise VehicleError(file, prefix + name, f"unknown key {name!r}{hint}")
    for key in required:
        if key not in table:
            raise VehicleError(file, prefix + key, f"missing required key {key!r}")


def _parse_mode(file: str, i: int, entry: Any) -> Mode:
    where = f"modes[{i}]"
    if not isinstance(entry, Mapping):
        raise VehicleError(
            file,
            where,
            f"each mode must be a table ([[modes]]), got {_describe(entry)}",
        )
    _check_keys(file, entry, MODE_KEYS + MODE_BEYOND_KEYS, MODE_KEYS, where + ".")
    numbers = {
        key: number(file, f"{where}.{key}", entry[key], sign, error=VehicleError)
        for key, sign in _MODE_SIGNS + _MODE_BEYOND_SIGNS
        if key in entry
    }
    return Mode(**numbers)


def _warn(file: str, where: str, message: str, code: str = "") -> None:
    warnings.warn(VehicleWarning(file, where, message, code), stacklevel=4)


def vanishes(terms: Iterable[float]) -> bool:
    """Whether the sum of ``terms`` is zero to ``1e-12`` of the terms' size.

    The test of the degenerate cases (``l_i = 0``, ``I_E = 0``, ...), shared by
    the validation and :mod:`booster_sym.numeric.fig2`.

    Parameters
    ----------
    terms : iterable of float

    Returns
    -------
    bool
        ``|sum| <= 1e-12 * sum(|terms|)`` (True for all-zero terms).
    """
    terms = list(terms)
    scale = sum(abs(t) for t in terms)
    return math.isfinite(scale) and abs(sum(terms)) <= _L_I_RTOL * scale


def sensed_acceleration(vehicle: Vehicle) -> float:
    """The specific force along the axis, ``(T + CD_qS)/m`` (m/s^2).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.

    Returns
    -------
    float
        What an accelerometer on the axis reads; ``a_x`` (A1-2: ``dV/dt``) is
        this minus ``g_cos_beta``.
    """
    return (vehicle.T + vehicle.aero["CD_qS"]) / vehicle.m


def _a_x_warning(v: Vehicle, file: str) -> None:
    """Warn when ``a_x`` looks like the sensed acceleration, not ``dV/dt``."""
    gcb, a_x = v.aero["g_cos_beta"], v.aero["a_x"]
    sensed = sensed_acceleration(v)
    if gcb != 0.0 and abs(a_x - sensed) <= _A_X_SENSED_RTOL * abs(gcb):
        _warn(
            file,
            "a_x",
            f"a_x = {a_x!r} looks like the sensed acceleration (T + CD_qS)/m = "
            f"{sensed:.6g}; A1-2's a_x is dV/dt = (T + CD_qS)/m - g_cos_beta = "
            f"{sensed - gcb:.6g}",
            "a_x-sensed",
        )


def _degeneracy_warnings(vehicle: Vehicle, file: str) -> None:
    """Issue a :class:`VehicleWarning` for each degenerate but legal feature."""
    v = vehicle
    if v.I_n < v.m_n * v.l_n**2:
        _warn(
            file,
            "I_n",
            f"I_n = {v.I_n!r} is less than m_n*l_n**2 = {v.m_n * v.l_n**2!r}; "
            "I_n is about the gimbal, so it should be at least m_n*l_n**2",
            "nozzle-inertia",
        )
    if vanishes((v.l_g * v.m, v.l_n * v.m_n)):
        _warn(file, "l_n", "the nozzle angle gives no rigid-body moment: "
              "l_g*m + l_n*m_n = 0, so S_theta = 0 and no K_j exists",
              "no-rigid-moment")
    elif vanishes((v.I_n, v.m_n * v.l_n * v.l_g)):
        _warn(file, "l_n", "no rigid-body tail-wags-dog zero: "
              "I_E = I_n + m_n*l_n*l_g = 0", "no-rigid-tail-wags-dog-zero")
    for i, mode in enumerate(v.modes, start=1):
        where = f"modes[{i}]"
        if vanishes((v.l_n * mode.phi_g, -(v.I_n / v.m_n) * mode.lambda_g)):
            _warn(
                file,
                where,
                f"no tail-wags-dog zero for mode {i}: "
                f"l_{i} = l_n*phi_g - (I_n/m_n)*lambda_g = 0",
                "no-tail-wags-dog-zero",
            )
        if mode.lambda_ig == 0.0:
            _warn(
                file,
                f"{where}.lambda_ig",
                f"mode {i} not sensed by the integrating gyro (lambda_ig_{i} = 0)",
                "not-sensed-integrating",
            )
        a_bar = 1.0 - (v.T / v.m) * (mode.phi_g * mode.lambda_g / mode.omega) / (
            mode.omega
        )
        if a_bar == 0.0:
            _warn(
                file,
                where,
                f"thrust destabilizes mode {i} (a_bar <= 0): "
                f"a_bar_{i} = 1 - T*phi_g*lambda_g/(m*omega**2) = 0, a pole at "
                f"p = 0: S_q_{i} and K_{i} do not exist",
                "no-static-gain",
            )
        elif not a_bar > 0.0:
            _warn(
                file,
                where,
                f"thrust destabilizes mode {i} (a_bar <= 0): "
                f"a_bar_{i} = 1 - T*phi_g*lambda_g/(m*omega**2) = {a_bar!r}",
                "thrust-divergent",
            )
    _a_x_warning(v, file)
    for j, mode_j in enumerate(v.modes, start=1):
        for i, mode_i in enumerate(v.modes[: j - 1], start=1):
            if math.isclose(mode_i.omega, mode_j.omega, rel_tol=_OMEGA_RTOL):
                _warn(
                    file,
                    f"modes[{j}].omega",
                    f"modes {i} and {j} have equal frequencies "
                    f"(omega = {mode_j.omega!r})",
                    "equal-frequencies",
                )
                break


# --------------------------------------------------------------------------
# the numeric domain


@dataclass(frozen=True)
class DomainBound:
    """One bound of the numeric domain (README, "Numeric domain").

    The checked quantity is the monomial ``prod(x_k ** e_k)`` of vehicle
    numbers (and of the reference frequency ``w``); it is evaluated through
    logarithms, so it never overflows. The check is skipped where a factor is
    exactly zero (a legal zero such as ``l_n = 0``, ``SR_rd = 0`` or
    ``phi_g = 0``).

    Attributes
    ----------
    field : str
        The key named in the error: a booster or aero key, or a mode key
        (``"omega"``), checked per mode as ``modes[i].omega``.
    quantity : str
        The quantity as printed, e.g. ``"I/(m*l_g**2)"``.
    factors : tuple of (str, int)
        ``(key, exponent)`` pairs; ``"w"`` is the reference frequency, mode
        keys are those of the mode checked.
    lo, hi : float
        Bounds of the quantity's magnitude (``lo = 0``: no lower bound).
    reason : str
        Why the bound exists, in a few words (shown in the error).
    """

    field: str
    quantity: str
    factors: tuple[tuple[str, int], ...]
    lo: float
    hi: float
    reason: str

    @property
    def per_mode(self) -> bool:
        """Whether the bound is checked once per mode."""
        return self.field in MODE_KEYS + MODE_BEYOND_KEYS


_SPAN = "roots spread beyond what the float64 zero finder resolves"

#: The numeric domain, in checking order. ``w`` is the reference frequency of
#: :func:`reference_frequency` (the scale the engine divides ``p`` by).
DOMAIN: tuple[DomainBound, ...] = (
    # the unit system: mass, length, frequency (the frequencies below are
    # bounded relative to w, and w through the mode frequencies and SR_rd)
    DomainBound("m", "m (kg)", (("m", 1),), 1e-20, 1e20,
                "the unit of mass: float64 range of the products"),
    DomainBound("l_g", "l_g (m)", (("l_g", 1),), 1e-4, 1e8,
                "the unit of length: below it the zero finder loses accuracy"),
    DomainBound("SR_rd", "SR_rd (s)", (("SR_rd", 1),), 1e-8, 1e4,
                "the unit of time: float64 range of the products"),
    DomainBound("omega", "omega (rad/s)", (("omega", 1),), 1e-4, 1e8,
                "the unit of frequency: float64 range of the products"),
    DomainBound("omega", "omega/w", (("omega", 1), ("w", -1)), 1e-5, 1e5, _SPAN),
    DomainBound("SR_rd", "SR_rd*w", (("SR_rd", 1), ("w", 1)), 1e-6, 1e6, _SPAN),
    # booster and nozzle, dimensionless
    DomainBound("T", "T/(m*l_g*w**2)", (("T", 1), ("m", -1), ("l_g", -1), ("w", -2)),
                1e-10, 1e8, _SPAN),
    DomainBound("I", "I/(m*l_g**2)", (("I", 1), ("m", -1), ("l_g", -2)),
                1e-6, 1e6, _SPAN),
    DomainBound("m_n", "m_n/m", (("m_n", 1), ("m", -1)), 1e-12, 1e8, _SPAN),
    DomainBound("l_n", "|l_n|/l_g", (("l_n", 1), ("l_g", -1)), 0.0, 1e8, _SPAN),
    DomainBound("I_n", "I_n/(m_n*l_g**2)", (("I_n", 1), ("m_n", -1), ("l_g", -2)),
                1e-12, 1e8, _SPAN),
    DomainBound("omega_n", "omega_n/w", (("omega_n", 1), ("w", -1)), 1e-6, 1e6,
                _SPAN),
    DomainBound("zeta_n", "zeta_n", (("zeta_n", 1),), 0.0, 1e6, _SPAN),
    # aerodynamics and trajectory
    DomainBound("CNa_qS", "|CNa_qS|/T", (("CNa_qS", 1), ("T", -1)), 0.0, 1e6, _SPAN),
    DomainBound("CD_qS", "|CD_qS|/T", (("CD_qS", 1), ("T", -1)), 0.0, 1e6, _SPAN),
    DomainBound("l_p", "|l_p|/l_g", (("l_p", 1), ("l_g", -1)), 0.0, 1e6, _SPAN),
    DomainBound("V", "V/(l_g*w)", (("V", 1), ("l_g", -1), ("w", -1)), 0.0, 1e6,
                _SPAN),
    DomainBound("a_x", "|a_x|*m/T", (("a_x", 1), ("m", 1), ("T", -1)), 0.0, 1e6,
                _SPAN),
    DomainBound("g_cos_beta", "|g_cos_beta|*m/T",
                (("g_cos_beta", 1), ("m", 1), ("T", -1)), 0.0, 1e6, _SPAN),
    # each mode
    DomainBound("zeta", "zeta", (("zeta", 1),), 0.0, 1e4, _SPAN),
    DomainBound("phi_g", "|phi_g|", (("phi_g", 1),), 0.0, 1e8, _SPAN),
    DomainBound("lambda_g", "|lambda_g|*l_g", (("lambda_g", 1), ("l_g", 1)), 0.0, 1e6,
                _SPAN),
    DomainBound("lambda_g", "|1 - a_bar| = |T*phi_g*lambda_g/(m*omega**2)|",
                (("T", 1), ("phi_g", 1), ("lambda_g", 1), ("m", -1), ("omega", -2)),
                0.0, 1e12, _SPAN),
    DomainBound("lambda_rg", "|lambda_rg|*l_g", (("lambda_rg", 1), ("l_g", 1)), 0.0,
                1e6, _SPAN),
    DomainBound("lambda_ig", "|lambda_ig|*l_g", (("lambda_ig", 1), ("l_g", 1)), 0.0,
                1e6, _SPAN),
    # beyond A-1 (optional)
    DomainBound("Cmq_qSl", "|Cmq_qSl|*w/(T*l_g)",
                (("Cmq_qSl", 1), ("w", 1), ("T", -1), ("l_g", -1)), 0.0, 1e6, _SPAN),
    DomainBound("phi_p", "|phi_p|", (("phi_p", 1),), 0.0, 1e8, _SPAN),
    DomainBound("lambda_p", "|lambda_p|*l_g", (("lambda_p", 1), ("l_g", 1)), 0.0,
                1e6, _SPAN),
)


def _log10_reference_frequency(vehicle: Vehicle) -> float:
    """``log10`` of :func:`reference_frequency` (no overflow for any float)."""
    logs = [math.log10(mode.omega) for mode in vehicle.modes]
    if vehicle.SR_rd > 0:
        logs.append(-math.log10(vehicle.SR_rd))
    return sum(logs) / len(logs) if logs else 0.0


def reference_frequency(vehicle: Vehicle) -> float:
    """The frequency scale ``w`` of the numeric domain, rad/s.

    The geometric mean of the mode frequencies and ``1/SR_rd`` (where
    ``SR_rd > 0``), 1 rad/s where there is neither: the scale by which the
    engine makes the Laplace variable dimensionless
    (:meth:`booster_sym.numeric.model.BoosterModel.reference_frequency` computes the
    same number).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    float
        ``w`` in rad/s.
    """
    return 10.0 ** _log10_reference_frequency(vehicle)


def _format_log(log: float) -> str:
    """``10**log`` as ``%.3g``, or as ``1e+NNN`` beyond the float range."""
    if abs(log) < 300:
        return f"{10.0 ** log:.3g}"
    return f"1e{round(log):+d}"


def check_domain(vehicle: Vehicle, file: str | None = None) -> None:
    """Refuse a vehicle outside the numeric domain (:data:`DOMAIN`).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (already checked for types and signs).
    file : str, optional
        For the message (default ``vehicle.path``).

    Raises
    ------
    VehicleError
        For the first bound violated, in :data:`DOMAIN` order (a mode bound
        for mode 1, 2, ... in turn), naming the field (``"T"``,
        ``"modes[2].omega"``); then for the first subnormal number (booster,
        aerodynamic, then mode keys).
    """
    file = vehicle.path if file is None else file
    top = {key: getattr(vehicle, key) for key in _BOOSTER_KEYS}
    top.update(vehicle.aero)
    top["Cmq_qSl"] = vehicle.Cmq_qSl
    log_w = _log10_reference_frequency(vehicle)

    def check(bound: DomainBound, values: Mapping[str, float], where: str) -> None:
        log = 0.0
        for key, power in bound.factors:
            if key == "w":
                log += power * log_w
                continue
            x = values[key]
            if x == 0.0:
                return  # a legal zero: nothing to bound
            log += power * math.log10(abs(x))
        if bound.lo > 0 and log < math.log10(bound.lo):
            side, limit = "below", bound.lo
        elif log > math.log10(bound.hi):
            side, limit = "above", bound.hi
        else:
            return
        w_note = (f"; w = {_format_log(log_w)} rad/s, the reference frequency"
                  if any(key == "w" for key, _ in bound.factors) else "")
        raise VehicleError(
            file, where,
            f"outside the numeric domain: {bound.quantity} = {_format_log(log)} "
            f"is {side} {limit:.0e} ({bound.reason}){w_note}; see the README, "
            "'Numeric domain'")

    per_mode = []
    for mode in vehicle.modes:
        values = dict(top)
        values.update({key: getattr(mode, key)
                       for key in MODE_KEYS + MODE_BEYOND_KEYS})
        per_mode.append(values)
    for bound in DOMAIN:
        if not bound.per_mode:
            check(bound, top, bound.field)
            continue
        for i, values in enumerate(per_mode, start=1):
            check(bound, values, f"modes[{i}].{bound.field}")
    numbers = list(top.items()) + [
        (f"modes[{i}].{key}", getattr(mode, key))
        for i, mode in enumerate(vehicle.modes, start=1)
        for key in MODE_KEYS + MODE_BEYOND_KEYS]
    for where, x in numbers:
        if x != 0.0 and abs(x) < sys.float_info.min:
            raise VehicleError(
                file, where,
                f"outside the numeric domain: {x!r} is subnormal (nonzero, below "
                f"{sys.float_info.min:.3g} in magnitude: too few significant "
                "digits, and its reciprocal overflows); write 0 or a normal "
                "number; see the README, 'Numeric domain'")


def vehicle_from_dict(data: Mapping[str, Any], file: str, *,
                      domain: bool = True) -> Vehicle:
    """Validate a parsed vehicle document and build the :class:`Vehicle`.

    Parameters
    ----------
    data : mapping
        The parsed TOML document (or an equivalent dictionary).
    file : str
        Where the data came from; used in messages and stored as
        :attr:`Vehicle.path`.
    domain : bool, default True
        Also refuse a vehicle outside the numeric domain (:func:`check_domain`);
        ``False`` checks keys, types and signs only (the vehicle may then be
        beyond what the float64 analyses can answer).

    Returns
    -------
    Vehicle
        The validated vehicle.

    Raises
    ------
    VehicleError
        For the first problem found (see the module docstring for the order).

    Warns
    -----
    VehicleWarning
        For degenerate but legal data.
    """
    file = str(file)
    if not isinstance(data, Mapping):
        raise VehicleError(
            file, "<root>", f"expected a table of keys, got {_describe(data)}"
        )
    _check_keys(file, data, _TOP_KEYS, REQUIRED_KEYS, "")

    name = data["name"]
    if not isinstance(name, str) or not name.strip():
        raise VehicleError(
            file, "name", f"must be a non-empty string, got {_describe(name)}"
        )
    source = data.get("source", "")
    if not isinstance(source, str):
        raise VehicleError(file, "source", f"must be a string, got {_describe(source)}")

    booster = {key: number(file, key, data[key], sign, error=VehicleError)
               for key, sign in _BOOSTER_SIGNS}
    aero = {
        key: number(file, key, data[key], sign, error=VehicleError)
        for key, sign in _AERO_SIGNS
        if key in data
    }
    beyond = {
        key: number(file, key, data[key], sign, error=VehicleError)
        for key, sign in _BEYOND_SIGNS
        if key in data
    }

    raw_modes = data.get("modes", [])
    if not isinstance(raw_modes, (list, tuple)):
        raise VehicleError(
            file,
            "modes",
            f"must be an array of tables ([[modes]]), got {_describe(raw_modes)}",
        )
    from booster_sym._base.levels import MAX_MODES

    if len(raw_modes) > MAX_MODES:
        raise VehicleError(
            file,
            "modes",
            f"{len(raw_modes)} modes: at most {MAX_MODES} (the limit of every "
            "command; the Python API has none)",
        )
    from booster_sym.inputs.modeshape import check_shapes, split_shapes

    stripped, shapes = split_shapes({"modes": list(raw_modes)}, file)
    modes = tuple(
        _parse_mode(file, i, entry)
        for i, entry in enumerate(stripped["modes"], start=1)
    )

    vehicle = Vehicle(
        name=name, modes=modes, aero=aero, source=source, path=file,
        shapes=tuple(shapes) if any(x is not None for x in shapes) else (),
        **booster, **beyond
    )
    if domain:
        check_domain(vehicle, file)
    _degeneracy_warnings(vehicle, file)
    check_shapes(vehicle, file)
    return vehicle


def load_vehicle(path: str | os.PathLike[str]) -> Vehicle:
    """Read and validate a vehicle TOML file.

    Parameters
    ----------
    path : str or path-like
        The TOML file.

    Returns
    -------
    Vehicle
        The validated vehicle, with ``path`` set to ``str(path)``.

    Raises
    ------
    VehicleError
        If the file is missing or unreadable (field ``<file>``), not valid
        TOML (field ``<toml>``) or not a valid vehicle.

    Warns
    -----
    VehicleWarning
        For degenerate but legal data.
    """
    file, raw = read_file(path, VehicleError)
    return vehicle_from_dict(loads(raw, file, VehicleError), file)


_SHIPPED = ShippedKind(
    "vehicles", "vehicle", _BUILTIN_PREFIX + "{name}>",
    load=lambda path: load_vehicle(path),
    parse=lambda raw, ext, label: vehicle_from_dict(
        loads(raw, label, VehicleError), label),
    error=VehicleError)
"""The shipped vehicles (``booster_sym/data/vehicles``)."""


def builtin_names() -> list[str]:
    """Names of the vehicles shipped in ``booster_sym/data/vehicles``.

    Returns
    -------
    list of str
        Sorted file stems, e.g. ``["example", "rigid"]``.
    """
    return _SHIPPED.names()


def builtin_vehicle(name: str = "example") -> Vehicle:
    """Load a vehicle shipped with the package.

    Parameters
    ----------
    name : str, default "example"
        One of :func:`builtin_names`.

    Returns
    -------
    Vehicle
        The vehicle, with ``path`` ``"<built-in:NAME>"``.

    Raises
    ------
    VehicleError
        If there is no built-in vehicle of that name (field ``<name>``).
    """
    return _SHIPPED.builtin(name)


def find_vehicle(arg: str | None = None) -> Vehicle:
    """A vehicle file, or a shipped vehicle named ``arg`` (``greensite_t072``).

    Parameters
    ----------
    arg : str, optional
        A path; where no such file exists and ``arg`` names a shipped
        vehicle, that one; None: the built-in example.

    Returns
    -------
    Vehicle

    Raises
    ------
    VehicleError
        Neither a file nor a shipped name (the shipped names are listed).
    """
    return builtin_vehicle() if arg is None else _SHIPPED.find(str(arg))
