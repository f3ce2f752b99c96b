"""Controller files: the loop gain, the actuator and the compensation units.

A controller file (TOML) closes the loop of Fig. 3 around a vehicle::

    name = "baseline"
    S_oc = -0.5              # forward gain: 1 + S_oc (PF)_c2 (PF)_n (RF)_b = 0
    SR_rd = 0.28             # optional: overrides the vehicle's (SR)_rd
    delay = 0.02             # optional transport delay (s) ...
    pade_order = 3           # ... as a Pade approximant of this order (1-10)
    S_oc_range = [-2.0, 0.0] # optional: the gain range of loci
    [actuator]               # optional: replaces the model level's (PF)_n
    model = "lag"            # "lag" (tau) | "second_order" (omega, zeta) | "vehicle"
    tau = 0.02
    [c1]                     # rate-gyro path; likewise [c2] forward, [c3] attitude
    num = [1.0, 25.0]        # highest power first, used exactly as given
    den = [1.0, 25.0]
    # or: zeros = [[re, im], ...], poles = [[re, im], ...]; unit gain at p = 0

Conventions:

* ``num``/``den`` are coefficients with the highest power of ``p`` first (the
  python-control and :mod:`scipy.signal` convention) and are used exactly as
  given.
* ``zeros``/``poles`` list roots as ``[re, im]`` in 1/s; an entry with
  ``im != 0`` stands for the conjugate pair ``re +- j im`` and is written once,
  with ``im > 0``. The gain is set so that the unit has gain 1 at ``p = 0``
  (no root may lie at ``p = 0``).
* Every unit must be proper (numerator degree <= denominator degree). The rate
  and attitude compensations ``c1`` and ``c3`` must have ``N(0)/D(0) = 1``
  (Appendix B: the compensation does not change the static sensitivities).
* Without ``[actuator]`` (or with ``model = "vehicle"``) the actuator is the
  model level's ``(PF)_n``: the nozzle with its inertial loading (A2-5) at the
  ``simplified`` level, the printed ``1/(1 + 2 zeta_n p/omega_n +
  p^2/omega_n^2)`` of Fig. 2 at the ``approximate`` level, and the nozzle
  equation A1-9 itself (input ``delta_a``) at the ``full`` level. ``"lag"`` is
  the paper's own closed-loop example (a first-order lag ``1/(1 + tau p)``);
  ``"second_order"`` is ``1/(1 + 2 zeta p/omega + p^2/omega^2)``.

Errors are :class:`ControllerError` (a :class:`booster_sym.inputs.vehicle.
VehicleError`): one line naming the file and the field, as for vehicles.
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym._base.shipped import ShippedKind
from booster_sym.inputs.validate import loads, number, read_file
from booster_sym.inputs.vehicle import (
    VehicleError,
    _describe,
    _one_line,
    _suggestion,
    check_domain,
)

__all__ = ["Actuator", "Controller", "ControllerError", "Rational", "check_with",
           "controller_from_dict", "load_controller", "ACTUATOR_MODELS",
           "builtin_controller", "builtin_controller_names", "controller_toml",
           "find_controller"]

ACTUATOR_MODELS = ("vehicle", "lag", "second_order")
"""The actuator models of a controller file."""

_TOP_KEYS = ("name", "S_oc", "SR_rd", "delay", "pade_order", "S_oc_range",
             "actuator", "c1", "c2", "c3")
_UNIT_KEYS = ("num", "den", "zeros", "poles")
_ACTUATOR_KEYS = {"vehicle": (), "lag": ("tau",), "second_order": ("omega", "zeta")}
_MAX_ORDER = 20
"""Largest polynomial degree of one compensation unit."""


class ControllerError(VehicleError):
    """A controller file or dictionary that cannot be used.

    Parameters
    ----------
    file : str
        The file (or label) the data came from.
    field : str
        Dotted path of the offending entry (``"c2.den[1]"``,
        ``"actuator.tau"``), or ``"<file>"``, ``"<toml>"``.
    message : str
        What is wrong, in one line.

    Notes
    -----
    ``str(err)`` is always one line: ``"{file}: {field}: {message}"``.
    """


# ----------------------------------------------------------------------
# a rational function of p


@dataclass(frozen=True)
class Rational:
    """A proper rational function ``N(p)/D(p)``, coefficients highest power first.

    Attributes
    ----------
    num : tuple of float
        Numerator coefficients, highest power of ``p`` first.
    den : tuple of float
        Denominator coefficients, highest power first; leading coefficient
        non-zero.

    Raises
    ------
    ValueError
        An empty or zero denominator, a zero leading denominator coefficient
        or an improper function.
    """

    num: tuple[float, ...] = (1.0,)
    den: tuple[float, ...] = (1.0,)

    def __post_init__(self) -> None:
        num = tuple(float(c) for c in self.num)
        den = tuple(float(c) for c in self.den)
        if not den or den[0] == 0.0:
            raise ValueError("the denominator's leading coefficient must be non-zero")
        num = tuple(np.trim_zeros(np.asarray(num), "f")) or (0.0,)
        if len(num) > len(den):
            raise ValueError("the function must be proper (numerator degree <= "
                             "denominator degree)")
        object.__setattr__(self, "num", tuple(float(c) for c in num))
        object.__setattr__(self, "den", den)

    @classmethod
    def from_roots(cls, zeros: Sequence[complex], poles: Sequence[complex]
                   ) -> Rational:
        """The function with these zeros and poles and unit gain at ``p = 0``.

        Parameters
        ----------
        zeros, poles : sequence of complex
            All roots (conjugates included), none at ``p = 0``.

        Returns
        -------
        Rational
            ``prod(1 - p/z) / prod(1 - p/p_k)``, real coefficients.
        """
        num = np.real(np.poly(np.asarray(zeros, dtype=complex))) if len(zeros) else \
            np.ones(1)
        den = np.real(np.poly(np.asarray(poles, dtype=complex))) if len(poles) else \
            np.ones(1)
        num = num / num[-1]
        den = den / den[-1]
        return cls(tuple(num), tuple(den))

    @property
    def order(self) -> int:
        """Degree of the denominator (the number of states of a realization)."""
        return len(self.den) - 1

    @property
    def is_unity(self) -> bool:
        """Exactly 1 (``num == den`` after normalization)."""
        d0 = self.den[0]
        n = np.concatenate([np.zeros(len(self.den) - len(self.num)), self.num])
        return bool(np.all(n / d0 == np.asarray(self.den) / d0))

    def __call__(self, p: complex | np.ndarray) -> complex | np.ndarray:
        """``N(p)/D(p)`` at a point or elementwise over an array of points."""
        return np.polyval(self.num, p) / np.polyval(self.den, p)

    def dc_gain(self) -> float:
        """``N(0)/D(0)`` (``inf`` for a pole at the origin).

        Returns
        -------
        float
        """
        d = self.den[-1]
        return math.inf if d == 0 else self.num[-1] / d

    def zeros(self) -> np.ndarray:
        """Finite zeros (1/s).

        Returns
        -------
        numpy.ndarray
        """
        c = np.trim_zeros(np.asarray(self.num), "f")
        return np.roots(c).astype(complex) if len(c) > 1 else np.zeros(0, complex)

    def poles(self) -> np.ndarray:
        """Poles (1/s).

        Returns
        -------
        numpy.ndarray
        """
        if not self.order:
            return np.zeros(0, complex)
        return np.roots(self.den).astype(complex)

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """A minimal-order realization ``(A, B, C, D)`` (controllable form).

        Returns
        -------
        A, B, C : numpy.ndarray
            Shapes ``(k, k)``, ``(k,)``, ``(k,)`` with ``k`` the order.
        D : float
            The feedthrough (the value at ``p = inf``).
        """
        k = self.order
        den = np.asarray(self.den) / self.den[0]
        num = np.concatenate([np.zeros(k + 1 - len(self.num)), self.num]) / self.den[0]
        D = float(num[0])
        rest = num[1:] - D * den[1:]           # strictly proper part, p^{k-1}..p^0
        A = np.zeros((k, k))
        if k:
            A[0, :] = -den[1:]
            A[1:, :-1] = np.eye(k - 1)
        B = np.zeros(k)
        if k:
            B[0] = 1.0
        return A, B, rest.astype(float), D

    def to_dict(self) -> dict[str, list[float]]:
        """``{"num": [...], "den": [...]}``, highest power first.

        Returns
        -------
        dict
        """
        return {"num": list(self.num), "den": list(self.den)}


UNITY = Rational()
"""The unit performance function 1."""


# ----------------------------------------------------------------------
# the controller


@dataclass(frozen=True)
class Actuator:
    """The actuator model of a controller.

    Attributes
    ----------
    model : {"vehicle", "lag", "second_order"}
        ``"vehicle"``: the model level's ``(PF)_n`` (module docstring).
    tau : float or None
        Time constant (s) of ``"lag"``.
    omega, zeta : float or None
        Natural frequency (rad/s) and damping ratio of ``"second_order"``.
    """

    model: str = "vehicle"
    tau: float | None = None
    omega: float | None = None
    zeta: float | None = None

    def rational(self) -> Rational | None:
        """``(PF)_n`` as a :class:`Rational` (``None`` for ``"vehicle"``).

        Returns
        -------
        Rational or None
        """
        if self.model == "lag":
            return Rational((1.0,), (float(self.tau), 1.0))
        if self.model == "second_order":
            w, z = float(self.omega), float(self.zeta)
            return Rational((1.0,), (1 / w**2, 2 * z / w, 1.0))
        return None


@dataclass(frozen=True)
class Controller:
    """A flight control system around the booster (Fig. 3).

    Attributes
    ----------
    name : str
    S_oc : float
        Orientation-loop sensitivity; the characteristic equation is
        ``1 + S_oc (PF)_c2 (PF)_n (RF)_b[delta; delta_c''] = 0``.
    SR_rd : float or None
        Rate-damping sensitivity ratio; ``None`` keeps the vehicle's.
    actuator : Actuator
    c1, c2, c3 : Rational
        Rate-path, forward and attitude-path compensation (default 1).
    delay : float
        Transport delay (s), 0 for none.
    pade_order : int
        Order of the Pade approximant of the delay.
    S_oc_range : tuple of float or None
        ``(lo, hi)`` of gain loci.
    path : str
        The file the controller came from.
    """

    name: str = "controller"
    S_oc: float = -1.0
    SR_rd: float | None = None
    actuator: Actuator = field(default_factory=Actuator)
    c1: Rational = UNITY
    c2: Rational = UNITY
    c3: Rational = UNITY
    delay: float = 0.0
    pade_order: int = 3
    S_oc_range: tuple[float, float] | None = None
    path: str = "<controller>"

    def delay_rational(self) -> Rational:
        """The Pade approximant of the delay (1 when there is none).

        Returns
        -------
        Rational
        """
        if self.delay == 0.0:
            return UNITY
        import control

        num, den = control.pade(self.delay, self.pade_order)
        return Rational(tuple(num), tuple(den))

    def forward(self) -> Rational:
        """``(PF)_c2`` times the delay approximant (the path ahead of the actuator).

        Returns
        -------
        Rational
        """
        d = self.delay_rational()
        return Rational(tuple(np.polymul(self.c2.num, d.num)),
                        tuple(np.polymul(self.c2.den, d.den)))

    def to_dict(self) -> dict[str, Any]:
        """The controller as the TOML file's tables (strict-JSON numbers).

        Returns
        -------
        dict
        """
        out: dict[str, Any] = {"name": self.name, "S_oc": self.S_oc}
        if self.SR_rd is not None:
            out["SR_rd"] = self.SR_rd
        if self.delay:
            out["delay"], out["pade_order"] = self.delay, self.pade_order
        if self.S_oc_range is not None:
            out["S_oc_range"] = list(self.S_oc_range)
        act = {"model": self.actuator.model}
        for k in _ACTUATOR_KEYS[self.actuator.model]:
            act[k] = getattr(self.actuator, k)
        out["actuator"] = act
        for k in ("c1", "c2", "c3"):
            unit = getattr(self, k)
            if unit != UNITY:  # written as given, even when it equals 1
                out[k] = unit.to_dict()
        return out


# ----------------------------------------------------------------------
# validation


def _err(file: str, where: str, message: str) -> ControllerError:
    return ControllerError(file, where, message)


def _number(file: str, where: str, value: Any, sign: str = "any") -> float:
    """One number of a controller file (:func:`booster_sym.inputs.validate.number`)."""
    return number(file, where, value, sign, ControllerError)


def _keys(file: str, prefix: str, table: Mapping[str, Any], valid: Sequence[str]
          ) -> None:
    for key in table:
        if key not in valid:
            where = f"{prefix}{key}"
            raise _err(file, where, f"unknown key{_suggestion(str(key), valid)}")


def _coefficients(file: str, where: str, value: Any) -> tuple[float, ...]:
    if not isinstance(value, list) or not value:
        raise _err(file, where, "expected a non-empty array of numbers (highest "
                   f"power first), got {_describe(value)}")
    if len(value) > _MAX_ORDER + 1:
        raise _err(file, where, f"degree {len(value) - 1}: at most {_MAX_ORDER}")
    return tuple(_number(file, f"{where}[{k}]", c) for k, c in enumerate(value))


def _roots(file: str, where: str, value: Any) -> list[complex]:
    if not isinstance(value, list):
        raise _err(file, where, f"expected an array of [re, im] pairs, got "
                   f"{_describe(value)}")
    out: list[complex] = []
    for k, entry in enumerate(value):
        at = f"{where}[{k}]"
        if not isinstance(entry, list) or len(entry) != 2:
            raise _err(file, at, f"expected [re, im], got {_describe(entry)}")
        re_, im = (_number(file, f"{at}[{j}]", x) for j, x in enumerate(entry))
        if im < 0:
            raise _err(file, at, "write a conjugate pair once, with im > 0")
        if re_ == 0 and im == 0:
            raise _err(file, at, "a root at p = 0 leaves no unit gain at p = 0; "
                       "use num/den")
        out += [complex(re_, im), complex(re_, -im)] if im > 0 else [complex(re_)]
    if len(out) > _MAX_ORDER:
        raise _err(file, where, f"{len(out)} roots: at most {_MAX_ORDER}")
    return out


def _unit(file: str, name: str, table: Any) -> Rational:
    if not isinstance(table, dict):
        raise _err(file, name, f"expected a table [{name}], got {_describe(table)}")
    _keys(file, f"{name}.", table, _UNIT_KEYS)
    coeffs = "num" in table or "den" in table
    roots = "zeros" in table or "poles" in table
    if coeffs and roots:
        raise _err(file, name, "give either num/den or zeros/poles, not both")
    if coeffs:
        for k in ("num", "den"):
            if k not in table:
                raise _err(file, f"{name}.{k}", "missing (num and den go together)")
        num = _coefficients(file, f"{name}.num", table["num"])
        den = _coefficients(file, f"{name}.den", table["den"])
        if not any(den):
            raise _err(file, f"{name}.den", "the denominator is zero")
        if den[0] == 0:
            raise _err(file, f"{name}.den[0]", "the leading coefficient must be "
                       "non-zero (drop leading zeros)")
        if not any(num):
            raise _err(file, f"{name}.num", "the numerator is zero: the unit "
                       "would open the loop")
        trimmed = tuple(np.trim_zeros(np.asarray(num), "f"))
        if len(trimmed) > len(den):
            raise _err(file, f"{name}.num", f"degree {len(trimmed) - 1} above the "
                       f"denominator's {len(den) - 1}: the unit must be proper")
        unit = Rational(num, den)
    elif roots:
        zeros = _roots(file, f"{name}.zeros", table.get("zeros", []))
        poles = _roots(file, f"{name}.poles", table.get("poles", []))
        if len(zeros) > len(poles):
            raise _err(file, f"{name}.zeros", f"{len(zeros)} zeros and "
                       f"{len(poles)} poles: the unit must be proper")
        unit = Rational.from_roots(zeros, poles)
    else:
        raise _err(file, name, "give num/den or zeros/poles")
    if name in ("c1", "c3"):
        d0, n0 = unit.den[-1], unit.num[-1]
        if d0 == 0:
            raise _err(file, f"{name}.den", "a pole at p = 0: Appendix B requires "
                       "N(0)/D(0) = 1")
        if not math.isclose(n0 / d0, 1.0, rel_tol=1e-9):
            raise _err(file, name, f"N(0)/D(0) = {n0 / d0:.6g}: Appendix B requires "
                       "N(0)/D(0) = 1 (scale num or den)")
    return unit


def _actuator(file: str, table: Any) -> Actuator:
    if not isinstance(table, dict):
        raise _err(file, "actuator", f"expected a table [actuator], got "
                   f"{_describe(table)}")
    if "model" not in table:
        raise _err(file, "actuator.model", "missing; one of "
                   + ", ".join(ACTUATOR_MODELS))
    model = table["model"]
    if model not in ACTUATOR_MODELS:
        raise _err(file, "actuator.model", f"unknown model {model!r}"
                   + _suggestion(str(model), ACTUATOR_MODELS, "models"))
    need = _ACTUATOR_KEYS[model]
    _keys(file, "actuator.", table, ("model", *need))
    for k in need:
        if k not in table:
            raise _err(file, f"actuator.{k}", f"missing (model {model!r} needs "
                       f"{', '.join(need)})")
    if model == "lag":
        return Actuator("lag", tau=_number(file, "actuator.tau", table["tau"],
                                           "positive"))
    if model == "second_order":
        return Actuator("second_order",
                        omega=_number(file, "actuator.omega", table["omega"],
                                      "positive"),
                        zeta=_number(file, "actuator.zeta", table["zeta"],
                                     "nonnegative"))
    return Actuator("vehicle")


def controller_from_dict(data: Mapping[str, Any], file: str = "<controller>"
                         ) -> Controller:
    """Validate a controller given as the TOML file's tables.

    Parameters
    ----------
    data : mapping
        As :func:`tomllib.loads` gives it (module docstring).
    file : str, default "<controller>"
        Label used in error messages.

    Returns
    -------
    Controller

    Raises
    ------
    ControllerError
        One line naming ``file`` and the field.
    """
    if not isinstance(data, Mapping):
        raise _err(file, "<root>", f"expected a table, got {_describe(data)}")
    _keys(file, "", data, _TOP_KEYS)
    if "S_oc" not in data:
        raise _err(file, "S_oc", "missing (the forward gain of the loop)")
    name = data.get("name", os.path.splitext(os.path.basename(file))[0] or "controller")
    if not isinstance(name, str):
        raise _err(file, "name", f"expected a string, got {_describe(name)}")
    S_oc = _number(file, "S_oc", data["S_oc"], "nonzero")
    SR_rd = _number(file, "SR_rd", data["SR_rd"], "nonnegative") if "SR_rd" in data \
        else None
    delay = _number(file, "delay", data.get("delay", 0.0), "nonnegative")
    order = data.get("pade_order", 3)
    if isinstance(order, bool) or not isinstance(order, int) or not 1 <= order <= 10:
        raise _err(file, "pade_order", f"expected an integer 1..10, got "
                   f"{_describe(order)}")
    if "pade_order" in data and "delay" not in data:
        raise _err(file, "pade_order", "given without a delay")
    rng = None
    if "S_oc_range" in data:
        r = data["S_oc_range"]
        if not isinstance(r, list) or len(r) != 2:
            raise _err(file, "S_oc_range", f"expected [lo, hi], got {_describe(r)}")
        lo, hi = (_number(file, f"S_oc_range[{k}]", x) for k, x in enumerate(r))
        if not lo < hi:
            raise _err(file, "S_oc_range", f"expected lo < hi, got [{lo!r}, {hi!r}]")
        rng = (lo, hi)
    actuator = _actuator(file, data["actuator"]) if "actuator" in data else Actuator()
    units = {k: _unit(file, k, data[k]) if k in data else UNITY
             for k in ("c1", "c2", "c3")}
    return Controller(name=_one_line(name), S_oc=S_oc, SR_rd=SR_rd, actuator=actuator,
                      delay=delay, pade_order=order, S_oc_range=rng, path=file,
                      **units)


def check_with(controller: Controller, vehicle: Any) -> None:
    """Refuse a controller whose ``SR_rd`` takes the vehicle out of the domain.

    A controller's ``SR_rd`` replaces the vehicle's, so it is held to the
    vehicle's numeric domain (:func:`booster_sym.inputs.vehicle.check_domain`:
    ``SR_rd`` itself and ``SR_rd w``, ``w`` the reference frequency it enters),
    the refusal naming the controller file and its field ``SR_rd``.

    Parameters
    ----------
    controller : Controller
    vehicle : Vehicle or None
        The vehicle the loop is closed around (None: nothing to check).

    Raises
    ------
    ControllerError
        The vehicle with the controller's ``SR_rd`` outside the domain.
    """
    if controller.SR_rd is None or vehicle is None:
        return
    try:
        check_domain(dataclasses.replace(vehicle, SR_rd=float(controller.SR_rd)),
                     controller.path)
    except VehicleError as err:
        where = "" if err.field == "SR_rd" else f"{err.field}: "
        raise _err(controller.path, "SR_rd", f"with the vehicle {vehicle.name!r}: "
                   f"{where}{err.message}") from None


def load_controller(path: str | os.PathLike[str]) -> Controller:
    """Read and validate a controller TOML file.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    Controller

    Raises
    ------
    ControllerError
        A missing or unreadable file (field ``<file>``), bad TOML (``<toml>``)
        or a bad controller.
    """
    file, raw = read_file(path, ControllerError)
    return controller_from_dict(loads(raw, file, ControllerError), file)


# ----------------------------------------------------------------------
# files and the shipped controllers


def controller_toml(controller: Controller, comment: str = "") -> str:
    """The controller as a TOML file :func:`load_controller` reads back.

    Parameters
    ----------
    controller : Controller
    comment : str, optional
        Lines written as ``#`` comments at the top.

    Returns
    -------
    str
    """
    import textwrap

    import tomli_w

    lines = [w for line in comment.splitlines()
             for w in (textwrap.wrap(line, 76) or [""])]
    head = "".join(f"# {line}".rstrip() + "\n" for line in lines)
    return head + tomli_w.dumps(controller.to_dict())


_SHIPPED = ShippedKind(
    "controllers", "controller", "<built-in controller:{name}>",
    load=lambda path: load_controller(path),
    parse=lambda raw, ext, label: controller_from_dict(
        loads(raw, label, ControllerError), label),
    error=ControllerError)
"""The shipped controllers (``booster_sym/data/controllers``)."""


def builtin_controller_names() -> list[str]:
    """Names of the controllers shipped in ``booster_sym/data/controllers``.

    Returns
    -------
    list of str
    """
    return _SHIPPED.names()


def builtin_controller(name: str) -> Controller:
    """A shipped controller (``example``, ``greensite_t072`` ...).

    Parameters
    ----------
    name : str

    Returns
    -------
    Controller

    Raises
    ------
    ControllerError
        No such controller (field ``<name>``).
    """
    return _SHIPPED.builtin(name)


def find_controller(arg: str) -> Controller:
    """A controller file, or a shipped controller named ``arg``.

    Parameters
    ----------
    arg : str
        A path; where no such file exists and ``arg`` names a shipped
        controller, that one.

    Returns
    -------
    Controller

    Raises
    ------
    ControllerError
        Neither a file nor a shipped name (the shipped names are listed).
    """
    return _SHIPPED.find(arg)
