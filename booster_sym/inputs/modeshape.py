"""Mode-shape tables: each bending mode's deflection and slope along the vehicle.

A vehicle file may carry, per ``[[modes]]`` table, three equal-length arrays::

    stations = [-9.84, -5.0, 0.0, 5.0, 10.0]   # m from the c.m., + toward the nose
    phi      = [1.62, 0.4, -0.9, -0.5, 1.2]     # deflection at each station
    lambda   = [-0.19, -0.2, 0.05, 0.25, 0.3]   # slope d(phi)/dx at each (1/m)

(``lambda`` in the convention of ``lambda_g``: the derivative along ``x``
positive toward the nose). The shape between stations is the cubic Hermite
interpolant of the deflections and slopes (``scipy.interpolate.
CubicHermiteSpline``), so the interpolated slope is the derivative of the
interpolated deflection. Where the tabulated slopes disagree with the
derivative of a cubic spline through the deflections alone by more than
:data:`SLOPE_TOLERANCE` of the largest slope, a warning names the mode; so
does a table whose value at the gimbal (``x = -l_g``) disagrees with the
mode's ``phi_g``/``lambda_g``. A gyro at station ``x`` senses
``lambda_i(x)``: that is how :mod:`booster_sym.studies.placement` turns stations into
``lambda_rg``/``lambda_ig``.
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from booster_sym.inputs.validate import numbers
from booster_sym.inputs.vehicle import VehicleError, VehicleWarning

__all__ = ["ModeShape", "SHAPE_KEYS", "SLOPE_TOLERANCE", "check_shapes",
           "load_vehicle_with_shapes", "split_shapes", "beam_shapes",
           "example_shapes_toml"]

SHAPE_KEYS = ("stations", "phi", "lambda")
"""The keys of a mode-shape table inside a ``[[modes]]`` entry."""

SLOPE_TOLERANCE = 0.1
"""Tabulated slope vs the deflection's spline derivative, relative to max |slope|."""

GIMBAL_TOLERANCE = 0.05
"""Table at the gimbal vs the mode's phi_g/lambda_g, relative."""


@dataclass(frozen=True)
class ModeShape:
    """One mode's tabulated shape.

    Attributes
    ----------
    stations : numpy.ndarray
        Strictly increasing, m from the c.m., positive toward the nose.
    phi : numpy.ndarray
        Deflections.
    slope : numpy.ndarray
        Slopes ``d phi/dx`` (1/m), the file's ``lambda``.
    """

    stations: np.ndarray
    phi: np.ndarray
    slope: np.ndarray = field(repr=False)

    def _spline(self):
        from scipy.interpolate import CubicHermiteSpline

        return CubicHermiteSpline(self.stations, self.phi, self.slope)

    def span(self) -> tuple[float, float]:
        """The first and last station.

        Returns
        -------
        tuple of float
        """
        return float(self.stations[0]), float(self.stations[-1])

    def deflection(self, x: np.ndarray | float) -> np.ndarray:
        """``phi(x)``, cubic Hermite.

        Parameters
        ----------
        x : float or array_like
            Within :meth:`span`.

        Returns
        -------
        numpy.ndarray
        """
        return self._spline()(np.asarray(x, dtype=float))

    def slope_at(self, x: np.ndarray | float) -> np.ndarray:
        """``lambda(x) = d phi/dx``, the derivative of :meth:`deflection`.

        Parameters
        ----------
        x : float or array_like
            Within :meth:`span`.

        Returns
        -------
        numpy.ndarray
        """
        return self._spline().derivative()(np.asarray(x, dtype=float))

    def slope_inconsistency(self) -> float:
        """Max ``|slope - (spline through phi)'|`` at the stations over max ``|slope|``.

        Returns
        -------
        float
            ``nan`` with fewer than 3 stations (no independent check).
        """
        if len(self.stations) < 3:
            return math.nan
        from scipy.interpolate import CubicSpline

        d = CubicSpline(self.stations, self.phi, bc_type="not-a-knot").derivative()
        ref = float(np.max(np.abs(self.slope))) or 1.0
        return float(np.max(np.abs(d(self.stations) - self.slope)) / ref)


def _numbers(file: str, where: str, value: Any) -> np.ndarray:
    """A table column (:func:`booster_sym.inputs.validate.numbers`)."""
    return np.array(numbers(file, where, value, error=VehicleError))


def split_shapes(data: Mapping[str, Any], file: str
                 ) -> tuple[dict[str, Any], list[ModeShape | None]]:
    """Take the mode-shape tables out of a parsed vehicle file.

    Parameters
    ----------
    data : mapping
        The TOML document.
    file : str
        Named in the errors.

    Returns
    -------
    data : dict
        The document without the shape keys (a valid vehicle document).
    shapes : list
        Per mode a :class:`ModeShape`, or None where the mode has none.

    Raises
    ------
    VehicleError
        A partial table, unequal lengths, stations not strictly increasing,
        non-finite numbers.
    """
    data = dict(data)
    modes = data.get("modes", [])
    if not isinstance(modes, list):
        return data, []
    out_modes, shapes = [], []
    for i, entry in enumerate(modes, start=1):
        if not isinstance(entry, Mapping):
            out_modes.append(entry)
            shapes.append(None)
            continue
        entry = dict(entry)
        have = [k for k in SHAPE_KEYS if k in entry]
        where = f"modes[{i}]"
        if not have:
            out_modes.append(entry)
            shapes.append(None)
            continue
        if len(have) != 3:
            missing = [k for k in SHAPE_KEYS if k not in entry][0]
            raise VehicleError(file, f"{where}.{missing}", "missing: a mode-shape "
                               "table needs stations, phi and lambda")
        x = _numbers(file, f"{where}.stations", entry.pop("stations"))
        phi = _numbers(file, f"{where}.phi", entry.pop("phi"))
        lam = _numbers(file, f"{where}.lambda", entry.pop("lambda"))
        for name, a in (("phi", phi), ("lambda", lam)):
            if len(a) != len(x):
                raise VehicleError(file, f"{where}.{name}", f"has {len(a)} entries "
                                   f"for {len(x)} stations")
        if np.any(np.diff(x) <= 0):
            raise VehicleError(file, f"{where}.stations", "must be strictly "
                               "increasing")
        shapes.append(ModeShape(x, phi, lam))
        out_modes.append(entry)
    data["modes"] = out_modes
    return data, shapes


def check_shapes(vehicle: Any, file: str) -> None:
    """Warn where a mode's shape table is inconsistent (slopes, gimbal values).

    Parameters
    ----------
    vehicle : Vehicle
        With its :attr:`~booster_sym.inputs.vehicle.Vehicle.shapes`.
    file : str
        Named in the warnings.

    Warns
    -----
    VehicleWarning
        ``slope-inconsistent``, ``gimbal-shape``.
    """
    shapes = vehicle.shapes
    for i, (shape, mode) in enumerate(zip(shapes, vehicle.modes, strict=False),
                                      start=1):
        if shape is None:
            continue
        bad = shape.slope_inconsistency()
        if math.isfinite(bad) and bad > SLOPE_TOLERANCE:
            warnings.warn(VehicleWarning(
                file, f"modes[{i}].lambda", f"the tabulated slopes differ from the "
                f"derivative of the deflections by {100 * bad:.0f} % of the largest "
                "slope: check the sign convention (d phi/dx, x toward the nose)",
                "slope-inconsistent"), stacklevel=4)
        lo, hi = shape.span()
        xg = -float(vehicle.l_g)
        if lo <= xg <= hi:
            phi_g = float(shape.deflection(xg))
            lam_g = float(shape.slope_at(xg))
            for name, got, want in (("phi_g", phi_g, mode.phi_g),
                                    ("lambda_g", lam_g, mode.lambda_g)):
                if abs(got - want) > GIMBAL_TOLERANCE * max(abs(want), 1e-12):
                    warnings.warn(VehicleWarning(
                        file, f"modes[{i}].{name}", f"the shape table gives "
                        f"{got:.4g} at the gimbal (x = -l_g), the mode {want:.4g}",
                        "gimbal-shape"), stacklevel=4)


def load_vehicle_with_shapes(path: str | os.PathLike[str]) -> tuple[Any, list]:
    """Read a vehicle file and its mode-shape tables.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    vehicle : Vehicle
    shapes : list of ModeShape or None
        Per mode (empty when no mode has a table).

    Raises
    ------
    VehicleError
    """
    from booster_sym.inputs.vehicle import load_vehicle

    vehicle = load_vehicle(path)
    return vehicle, list(vehicle.shapes)


def beam_shapes(length: float, cm: float, n: int, stations: Sequence[float],
                scale: Sequence[float] | None = None) -> list[ModeShape]:
    """Free-free uniform beam modes tabulated at ``stations``.

    Parameters
    ----------
    length : float
        Beam length (m).
    cm : float
        Distance of the c.m. from the aft end (m): station ``x`` is at
        ``cm + x`` from the aft end.
    n : int
        Modes.
    stations : sequence of float
        m from the c.m., toward the nose.
    scale : sequence of float, optional
        Amplitude factor per mode (default: aft-end deflection 2).

    Returns
    -------
    list of ModeShape
    """
    from scipy.optimize import brentq

    x = np.asarray(stations, dtype=float)
    s = cm + x
    out = []
    for k in range(1, n + 1):
        bl = brentq(lambda z: math.cos(z) * math.cosh(z) - 1,
                    (k + 0.5) * math.pi - 0.5, (k + 0.5) * math.pi + 0.5)
        b = bl / length
        sig = (math.cosh(bl) - math.cos(bl)) / (math.sinh(bl) - math.sin(bl))
        phi = np.cosh(b * s) + np.cos(b * s) - sig * (np.sinh(b * s) + np.sin(b * s))
        dphi = b * (np.sinh(b * s) - np.sin(b * s)
                    - sig * (np.cosh(b * s) + np.cos(b * s)))
        c = 1.0 if scale is None else float(scale[k - 1])
        out.append(ModeShape(x, c * phi, c * dphi))
    return out


EXAMPLE_LENGTH = 40.0
"""Length (m) of the free-free beam behind the example's mode shapes."""

EXAMPLE_GYROS = (5.0, 12.0)
"""Rate- and integrating-gyro stations (m) of the ``example_shapes`` vehicle."""


def example_shapes_toml() -> str:
    """The shipped ``example_shapes`` vehicle: the example with tabulated beam shapes.

    The built-in example's booster and modes (frequencies, damping); the
    shapes of a free-free uniform beam of :data:`EXAMPLE_LENGTH` with the
    gimbal (``x = -l_g``) at its aft end, scaled to the example's ``phi_g``,
    tabulated every metre; ``lambda_g`` is the table's at the gimbal and the
    gyros sit at :data:`EXAMPLE_GYROS`.

    Returns
    -------
    str
        TOML (``python -m booster_sym.inputs.modeshape`` writes it into
        ``booster_sym/data/vehicles/example_shapes.toml``).
    """
    import tomli_w

    from booster_sym.inputs.vehicle import AERO_KEYS, BOOSTER_KEYS, builtin_vehicle

    v = builtin_vehicle("example")
    values = v.values()
    lg = float(v.l_g)
    stations = np.linspace(-lg, EXAMPLE_LENGTH - lg, int(EXAMPLE_LENGTH) + 1)
    doc: dict[str, Any] = {
        "name": "example_shapes",
        "source": ("The built-in example (booster, nozzle, mode frequencies and "
                   "damping) with NOTIONAL mode shapes: a free-free uniform beam "
                   f"of {EXAMPLE_LENGTH:g} m, gimbal at its aft end, scaled to the "
                   "example's phi_g, tabulated every metre "
                   "(booster_sym.inputs.modeshape.example_shapes_toml); gyros at "
                   f"{EXAMPLE_GYROS[0]:g} m (rate) and {EXAMPLE_GYROS[1]:g} m "
                   "(integrating) from the c.m.")}
    for k in list(BOOSTER_KEYS) + list(AERO_KEYS):
        doc[k] = float(values[k])
    beams = beam_shapes(EXAMPLE_LENGTH, lg, len(v.modes), stations)
    modes = []
    for m, b in zip(v.modes, beams, strict=True):
        c = m.phi_g / float(b.phi[0])
        s = ModeShape(stations, c * b.phi, c * b.slope)
        modes.append({"omega": m.omega, "zeta": m.zeta, "phi_g": float(s.phi[0]),
                      "lambda_g": float(s.slope[0]),
                      "lambda_rg": float(s.slope_at(EXAMPLE_GYROS[0])),
                      "lambda_ig": float(s.slope_at(EXAMPLE_GYROS[1])),
                      "stations": [round(float(x), 6) for x in stations],
                      "phi": [float(x) for x in s.phi],
                      "lambda": [float(x) for x in s.slope]})
    doc["modes"] = modes
    head = ("# Generated by `python -m booster_sym.inputs.modeshape` "
            "(booster_sym.inputs.modeshape.example_shapes_toml): the built-in example\n"
            "# with tabulated free-free beam mode shapes, for `booster-sym "
            "placement`.\n")
    return head + tomli_w.dumps(doc)


if __name__ == "__main__":  # pragma: no cover
    from booster_sym._base.shipped import shipped_dir

    target = Path(str(shipped_dir("vehicles"))) / "example_shapes.toml"
    target.write_text(example_shapes_toml(), encoding="utf-8")
    print(f"wrote {target}")
