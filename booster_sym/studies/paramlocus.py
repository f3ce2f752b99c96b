"""Loci versus any parameter: the zeros or the closed-loop roots as one value moves.

Root-locus tools trace roots against the loop gain only. Here any vehicle
key (``lambda_rg_2``, ``omega_1``, ``SR_rd``, ...), a controller's
(``S_oc``, ``SR_rd``, ``delay``, a compensation unit's corner frequency
``c2.pole_1``, ``c1.zero_1``, an actuator's ``actuator.tau`` /
``actuator.omega`` / ``actuator.zeta``) or the flight time ``t`` over a
profile runs from ``A`` to ``B``, and the zeros of
``(RF)_b[delta; delta_c'']`` (with c1/c3 where a controller has them) or the
closed-loop roots are traced:

* the values start uniform and an interval is halved while a root moves by
  more than a third of its distance to the nearest other root (or by more
  than its own size), the step control of the successive locus, so branches
  keep their identity through near-collisions (consecutive root sets matched
  by a minimum-cost assignment);
* every evaluation is batched (one :meth:`BoosterModel.from_arrays` per round
  of new values; the closed loop a :class:`~booster_sym.feedback.loop_batch.LoopBatch`);
* **crossings**: where a branch's real part changes sign, the value is
  bisected (to ``1e-10`` of the range) and the root there reported;
* **meetings**: where a branch turns from real to complex or back (two real
  roots meeting and leaving the axis as a pair, or arriving on it), the value
  is bisected likewise.

A unit's corner frequency ``cK.pole_J`` / ``cK.zero_J`` is ``|r|`` of its
J-th pole / zero (sorted by magnitude, a conjugate pair counted once);
moving it scales that root (and its conjugate) keeping its angle, and the
unit keeps its gain at ``p = 0``.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from booster_sym._base.assign import follow_roots
from booster_sym.inputs.controller import Actuator, Controller, Rational

__all__ = ["Crossing", "ParameterLocus", "controller_parameters", "parameter_locus",
           "scaled_unit"]

_UNIT = re.compile(r"^(c[123])\.(pole|zero)_([1-9][0-9]*)$")


@dataclass(frozen=True)
class Crossing:
    """A value where a branch crosses the imaginary axis or meets the real axis.

    Attributes
    ----------
    value : float
        The parameter (bisected).
    root : complex
        The root there.
    branch : int
        0-based column of :attr:`ParameterLocus.branches`.
    kind : {"imaginary_axis", "real_axis"}
    direction : str
        ``"into RHP"``/``"into LHP"`` (imaginary axis, as the parameter goes
        from A to B); ``"leaves"``/``"arrives"`` (the real axis).
    """

    value: float
    root: complex
    branch: int
    kind: str
    direction: str

    def to_json(self) -> dict:
        """``value``, ``root`` (``[re, im]``), ``branch``, ``kind``, ``direction``.

        Returns
        -------
        dict
        """
        return {"value": float(self.value),
                "root": [float(self.root.real), float(self.root.imag)],
                "branch": int(self.branch), "kind": self.kind,
                "direction": self.direction}


@dataclass(frozen=True)
class ParameterLocus:
    """Roots traced against one parameter.

    Attributes
    ----------
    parameter : str
    what : {"zeros", "closed-loop"}
    values : numpy.ndarray
        ``(M,)``, from A to B.
    branches : numpy.ndarray
        ``(M, R)`` complex; column ``j`` is one branch (``nan`` where the
        root does not exist at that value, e.g. a zero gone to infinity).
    crossings : list of Crossing
        Imaginary-axis crossings.
    meetings : list of Crossing
        Real-axis break-away / break-in points.
    nominal : float or None
        The parameter's value in the vehicle or controller as given.
    """

    parameter: str
    what: str
    values: np.ndarray
    branches: np.ndarray = field(repr=False)
    crossings: list = field(default_factory=list)
    meetings: list = field(default_factory=list)
    nominal: float | None = None

    def to_json(self) -> dict:
        """Strict-JSON data: ``parameter``, ``values``, ``branches``, ``crossings``.

        Returns
        -------
        dict
            Also ``what``, ``nominal`` and ``meetings``; ``branches`` is one
            list per root of its ``[re, im]`` at each value (``null`` where it
            does not exist).
        """
        def pair(z: complex):
            return [float(z.real), float(z.imag)] if np.isfinite(z) else None

        return {"parameter": self.parameter, "what": self.what,
                "nominal": None if self.nominal is None else float(self.nominal),
                "values": [float(v) for v in self.values],
                "branches": [[pair(z) for z in self.branches[:, j]]
                             for j in range(self.branches.shape[1])],
                "crossings": [c.to_json() for c in self.crossings],
                "meetings": [c.to_json() for c in self.meetings]}


# ----------------------------------------------------------------------
# controller parameters


def _pairs(roots: np.ndarray) -> list[complex]:
    """One of each conjugate pair (Im >= 0), sorted by magnitude."""
    up = [complex(r) for r in roots if r.imag >= -1e-12 * max(abs(r), 1.0)]
    return sorted(up, key=lambda r: (abs(r), r.imag))


def controller_parameters(controller: Controller) -> dict[str, float]:
    """The controller's parameters a locus may vary, with their values.

    Parameters
    ----------
    controller : Controller

    Returns
    -------
    dict
        ``S_oc``, ``SR_rd`` (where the controller sets it), ``delay`` (where
        it has one), ``actuator.*`` of its model, and ``cK.pole_J`` /
        ``cK.zero_J`` (the corner frequencies ``|r|``).
    """
    out = {"S_oc": float(controller.S_oc)}
    if controller.SR_rd is not None:
        out["SR_rd"] = float(controller.SR_rd)
    if controller.delay:
        out["delay"] = float(controller.delay)
    act = controller.actuator
    for k in ("tau", "omega", "zeta"):
        if getattr(act, k) is not None:
            out[f"actuator.{k}"] = float(getattr(act, k))
    for name in ("c1", "c2", "c3"):
        unit = getattr(controller, name)
        for kind, roots in (("pole", unit.poles()), ("zero", unit.zeros())):
            for j, r in enumerate(_pairs(roots), start=1):
                out[f"{name}.{kind}_{j}"] = abs(r)
    return out


def scaled_unit(unit: Rational, kind: str, index: int, value: float) -> Rational:
    """The unit with its ``index``-th pole or zero moved to magnitude ``value``.

    Parameters
    ----------
    unit : Rational
    kind : {"pole", "zero"}
    index : int
        1-based, as in :func:`controller_parameters`.
    value : float
        The new ``|r|`` (> 0).

    Returns
    -------
    Rational
        The root (and its conjugate) scaled along its ray; the gain at
        ``p = 0`` kept (the leading coefficient where the root is at 0).
    """
    roots = unit.poles() if kind == "pole" else unit.zeros()
    target = _pairs(roots)[index - 1]
    scale = value / abs(target)
    coeffs = np.asarray(unit.den if kind == "pole" else unit.num, dtype=float)
    coeffs = np.trim_zeros(coeffs, "f")
    lead = coeffs[0]
    moved, rest = [], list(np.asarray(roots, dtype=complex))
    for r in (target, target.conjugate()) if abs(target.imag) > 0 else (target,):
        k = int(np.argmin([abs(x - r) for x in rest]))
        moved.append(rest.pop(k))
    new = [r * scale for r in moved]
    poly = np.real(np.poly(np.array(rest + new))) * lead
    # keep the value at p = 0: the product of the roots changed by scale^len
    if coeffs[-1] != 0:
        poly = poly * coeffs[-1] / poly[-1]
    if kind == "pole":
        return Rational(unit.num, tuple(poly))
    return Rational(tuple(poly), unit.den)


def _with_controller_value(c: Controller, name: str, x: float) -> Controller:
    if name == "S_oc":
        return replace(c, S_oc=x)
    if name == "SR_rd":
        return replace(c, SR_rd=x)
    if name == "delay":
        return replace(c, delay=x)
    if name.startswith("actuator."):
        k = name.split(".", 1)[1]
        a = c.actuator
        return replace(c, actuator=Actuator(**{**a.__dict__, k: x}))
    m = _UNIT.match(name)
    if m:
        unit, kind, j = m.group(1), m.group(2), int(m.group(3))
        return replace(c, **{unit: scaled_unit(getattr(c, unit), kind, j, x)})
    raise KeyError(name)


# ----------------------------------------------------------------------
# the locus


def _evaluator(values: dict | None, n_modes: int, name: str, level: str,
               controller: Controller | None, what: str, profile: Any
               ) -> tuple[Callable[[np.ndarray], np.ndarray], float | None]:
    """``roots(xs) -> (len(xs), R)`` (nan padded) and the nominal value."""
    from booster_sym.feedback.loop_batch import LoopBatch
    from booster_sym.numeric.model import BoosterModel

    ctrl_keys = controller_parameters(controller) if controller is not None else {}
    is_ctrl = name in ctrl_keys or (controller is not None and _UNIT.match(name))
    if name == "t":
        if profile is None:
            raise KeyError(name)
        nominal = None
    elif is_ctrl:
        nominal = ctrl_keys.get(name)
    elif values is not None and name in values:
        nominal = float(values[name])
    else:
        raise KeyError(name)

    def vehicle_arrays(xs: np.ndarray) -> dict:
        if name == "t":
            v = profile.values_at(xs)
            return {k: v[k] for k in profile.vehicle_keys}
        out = {k: np.full(len(xs), float(v)) for k, v in values.items()}
        if not is_ctrl:
            out[name] = np.asarray(xs, dtype=float)
        return out

    def roots(xs: np.ndarray) -> np.ndarray:
        xs = np.asarray(xs, dtype=float)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            model = BoosterModel.from_arrays(vehicle_arrays(xs), n_modes, level=level)
            if controller is None:
                if what != "zeros":
                    raise ValueError("the closed-loop roots need a controller")
                return np.asarray(model.zeros(), dtype=complex).reshape(len(xs), -1)
            if is_ctrl:
                ctrls = [_with_controller_value(controller, name, float(x)) for x in xs]
            elif name == "t" and profile.scheduled:
                from booster_sym.studies.sweep import controller_at

                ctrls = [controller_at(controller, profile, float(x)) for x in xs]
            else:
                ctrls = [controller]
            lb = LoopBatch(model, ctrls)
            return lb.zeros_B1() if what == "zeros" else lb.closed_loop_poles()

    return roots, nominal


def _too_far(ra: np.ndarray, rb: np.ndarray, floor: float) -> bool:
    ok = np.isfinite(ra) & np.isfinite(rb)
    if not ok.any():
        return False
    f = ra[ok]
    sep = np.abs(f[:, None] - f[None, :]) + np.diag(np.full(len(f), np.inf))
    gap = np.min(sep, axis=1) if len(f) > 1 else np.full(len(f), np.inf)
    scale = np.maximum(np.abs(f), floor)
    moved = np.abs(rb[ok] - f)
    return bool(np.any(moved > np.minimum(gap / 3, scale)))


def parameter_locus(vehicle: Any, name: str, lo: float, hi: float,
                    controller: Controller | None = None, what: str = "zeros",
                    level: str = "simplified", points: int = 41,
                    max_points: int = 2000, profile: Any = None,
                    tolerance: float = 1e-10) -> ParameterLocus:
    """Trace the zeros (or closed-loop roots) as parameter ``name`` runs ``lo -> hi``.

    Parameters
    ----------
    vehicle : Vehicle, BoosterModel or mapping, or None
        The nominal vehicle (ignored with ``name == "t"``: the profile's).
    name : str
        A vehicle key, a controller parameter (:func:`controller_parameters`)
        or ``"t"`` with a ``profile``.
    lo, hi : float
        The range (``lo != hi``; traced from ``lo`` to ``hi``).
    controller : Controller, optional
        Needed for ``what="closed-loop"``; with c1/c3 the zeros are B-1's.
    what : {"zeros", "closed-loop"}
    level : {"simplified", "approximate"}
    points : int
        Initial uniform values.
    max_points : int
        Refinement stops there.
    profile : Profile, optional
        For ``name == "t"``.
    tolerance : float
        Bisection bracket of crossings and meetings, relative to ``|hi - lo|``.

    Returns
    -------
    ParameterLocus

    Raises
    ------
    KeyError
        ``name`` is not a parameter of the vehicle, controller or profile.
    ValueError
        A bad range or ``what``.
    """
    from booster_sym.numeric.model import count_modes, model_values

    if what not in ("zeros", "closed-loop"):
        raise ValueError(f"what must be 'zeros' or 'closed-loop', got {what!r}")
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo == hi:
        raise ValueError(f"need a finite range with lo != hi, got {lo!r}, {hi!r}")
    if name == "t":
        values, n = None, profile.n_modes if profile is not None else 0
    else:
        values = model_values(vehicle)
        n = count_modes(values)
    roots_of, nominal = _evaluator(values, n, name, level, controller, what, profile)
    xs = list(np.linspace(lo, hi, max(int(points), 2)))
    found = dict(zip(xs, roots_of(np.array(xs)), strict=True))
    width = max(r.shape[0] for r in found.values())
    floor = 1e-6 * max((float(np.nanmax(np.abs(r))) for r in found.values()
                        if np.isfinite(r).any()), default=1.0)
    span = abs(hi - lo)
    # refine: halve every interval where a root moves too far, in rounds
    while len(xs) < max_points:
        order = []
        prev = None
        bad = []
        for k, x in enumerate(xs):
            r = _pad(found[x], width)
            cur = r if prev is None else follow_roots(prev, r)
            order.append(cur)
            if prev is not None and _too_far(prev, cur, floor) and \
                    abs(x - xs[k - 1]) > 1e-9 * span:
                bad.append(0.5 * (xs[k - 1] + x))
            prev = cur
        if not bad:
            break
        bad = bad[:max_points - len(xs)]
        for x, r in zip(bad, roots_of(np.array(bad)), strict=True):
            found[x] = r
        xs = sorted(set(xs) | set(bad), key=lambda v: (v - lo) / (hi - lo))
    branches = np.full((len(xs), width), np.nan + 0j)
    prev = None
    for k, x in enumerate(xs):
        r = _pad(found[x], width)
        branches[k] = r if prev is None else follow_roots(prev, r)
        prev = branches[k]
    crossings = _bisect_events(xs, branches, roots_of, width, "imaginary_axis",
                               tolerance * span, floor)
    meetings = _bisect_events(xs, branches, roots_of, width, "real_axis",
                              tolerance * span, floor)
    return ParameterLocus(name, what, np.asarray(xs), branches, crossings, meetings,
                          nominal)


def _pad(r: np.ndarray, width: int) -> np.ndarray:
    r = np.asarray(r, dtype=complex)
    r = r[np.isfinite(r)]
    out = np.full(width, np.nan + 0j)
    out[:min(len(r), width)] = r[:width]
    return out


def _is_real(z: np.ndarray) -> np.ndarray:
    return np.abs(z.imag) <= 1e-9 * np.maximum(np.abs(z), 1e-300)


def _state(z: np.ndarray, kind: str, floor: float, exact: bool = False
           ) -> np.ndarray:
    """+1 right of the axis, -1 left, 0 on it to rounding (or real / complex)."""
    if kind == "imaginary_axis":
        tol = 0.0 if exact else 1e-9 * np.maximum(np.abs(z), floor)
        return np.where(z.real > tol, 1, np.where(z.real < -tol, -1, 0))
    return np.where(_is_real(z), 1, -1)


def _bisect_events(xs: Sequence[float], branches: np.ndarray, roots_of, width: int,
                   kind: str, tol: float, floor: float) -> list[Crossing]:
    """Bisect every change of a branch's state (RHP / real) between two values.

    A crossing of the imaginary axis goes from one side to the other (a root
    that only touches the axis, e.g. the rigid-body pole at ``S_oc = 0``, is
    not one); of a conjugate pair only the member with ``Im >= 0`` is kept.
    """
    pending = []
    for k in range(len(xs) - 1):
        a, b = branches[k], branches[k + 1]
        ok = np.isfinite(a) & np.isfinite(b)
        sa, sb = _state(a, kind, floor), _state(b, kind, floor)
        change = ok & (sa * sb < 0)
        if kind == "imaginary_axis":
            change &= (a.imag + b.imag) >= 0
        for j in np.nonzero(change)[0]:
            pending.append([xs[k], xs[k + 1], a[j], b[j], int(sa[j]), int(j)])
    for _ in range(200):
        live = [p for p in pending if abs(p[1] - p[0]) > tol]
        if not live:
            break
        mids = np.array([0.5 * (p[0] + p[1]) for p in live])
        for p, x, r in zip(live, mids, roots_of(mids), strict=True):
            r = _pad(r, width)
            r = r[np.isfinite(r)]
            # follow the branch: the root nearest its linear interpolation
            w = (x - p[0]) / (p[1] - p[0])
            guess = (1 - w) * p[2] + w * p[3]
            z = r[np.argmin(np.abs(r - guess))] if len(r) else guess
            # inside the bracket the exact sign decides (the tolerance only
            # decides whether the end points are on two sides)
            if int(_state(np.array([z]), kind, 0.0, exact=True)[0]) == p[4]:
                p[0], p[2] = x, z
            else:
                p[1], p[3] = x, z
    out: list[Crossing] = []
    for lo, hi, za, zb, was, j in pending:
        x = 0.5 * (lo + hi)
        z = 0.5 * (za + zb)
        if kind == "imaginary_axis":
            direction = "into LHP" if was > 0 else "into RHP"
        else:
            # a meeting is seen on both members of the pair: report it once
            direction = "leaves" if was > 0 else "arrives"
            z = complex(z.real, 0.0)
            if any(c.kind == kind and abs(c.value - x) <= 10 * tol
                   and abs(c.root - z) <= 1e-3 * max(abs(z), floor) for c in out):
                continue
        out.append(Crossing(float(x), complex(z), j, kind, direction))
    out.sort(key=lambda c: c.value)
    return out


