"""The booster as one system object: :class:`BoosterModel`.

In the manner of python-control's ``TransferFunction``/``StateSpace``, a
:class:`BoosterModel` is one vehicle (or a batch of vehicles) at one model
level, and every analysis is a method on it:

========================  ====================================================
level                     what it is
========================  ====================================================
``"simplified"``          the exact Fig. 2 relating functions of A-2 (all three
                          assumptions applied)
``"approximate"``         the paper's approximate (≈) Fig. 2 forms
``"full"``                the unsimplified Equation Summary A-1
========================  ====================================================

The numbers come from the compiled models of :mod:`booster_sym.numeric.compiled`
(derived once, cached on disk); sympy is imported only to build a missing
cache entry.

A batch (:meth:`BoosterModel.from_arrays`) holds ``N`` vehicles with the same
number of modes as arrays; ``fig2()``, ``poles()`` and ``zeros()`` are then
evaluated for all of them at once, without a Python loop per vehicle.

Values are keyed by the glossary names of
:meth:`booster_sym.inputs.vehicle.Vehicle.values` (``T``, ``m``, ...,
``omega_1``, ``lambda_ig_1``, ...); :mod:`booster_sym.inputs.vehicle` is the
one place that spells those keys (``BOOSTER_KEYS``, ``AERO_KEYS``,
``MODE_KEYS``, re-exported here).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from booster_sym._base.levels import (
    ALL_ASSUMPTIONS,
    INPUTS,
    LEVELS,
    MODELS,
    OUTPUTS,
    check_assumptions,
)
from booster_sym.inputs.vehicle import AERO_KEYS, BOOSTER_KEYS, MODE_KEYS, mode_key
from booster_sym.numeric.fig2 import Fig2Values, numeric_model
from booster_sym.numeric.solve import rosenbrock_transfer

__all__ = ["BoosterModel", "Fig2Arrays", "LEVELS", "INPUTS", "OUTPUTS",
           "BOOSTER_KEYS", "AERO_KEYS", "MODE_KEYS", "ASSUMPTIONS", "mode_key",
           "count_modes", "quadratic_roots_array", "as_model", "model_values",
           "Model"]



ASSUMPTIONS = ALL_ASSUMPTIONS


def count_modes(values: Mapping[str, Any]) -> int:
    """Number of bending modes in a value dict (``omega_1``, ``omega_2``, ...).

    Parameters
    ----------
    values : mapping

    Returns
    -------
    int
    """
    n = 0
    while mode_key("omega", n + 1) in values:
        n += 1
    return n


def quadratic_roots_array(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Roots of ``p^2 + b p + c`` elementwise, free of cancellation.

    The vectorized twin of :func:`booster_sym.numeric.fig2.quadratic_roots`, with
    the same order: the root with non-negative imaginary part first (complex
    pair), the smaller root first (real pair).

    Parameters
    ----------
    b, c : array_like
        Real coefficients (broadcast together).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast(b, c).shape + (2,)``.
    """
    b, c = np.broadcast_arrays(np.asarray(b, dtype=float), np.asarray(c, dtype=float))
    disc = b * b / 4 - c
    out = np.empty(b.shape + (2,), dtype=complex)
    with np.errstate(invalid="ignore", divide="ignore"):
        im = np.sqrt(np.where(disc < 0, -disc, 0.0))
        r = np.sqrt(np.where(disc < 0, 0.0, disc))
        big = -(b / 2 + np.copysign(r, b))
        small = np.where(big != 0, c / np.where(big != 0, big, 1.0), 0.0)
    lo = np.minimum(big, small)
    hi = np.maximum(big, small)
    lo = np.where(b == 0, -r, lo)
    hi = np.where(b == 0, r, hi)
    cplx = disc < 0
    out[..., 0] = np.where(cplx, -b / 2 + 1j * im, lo + 0j)
    out[..., 1] = np.where(cplx, -b / 2 - 1j * im, hi + 0j)
    return out


@dataclass(frozen=True)
class Fig2Arrays:
    """Fig. 2 parameters of a batch of ``N`` vehicles with ``n`` modes.

    Attributes
    ----------
    S_theta, omega_z0_sq, I_E : numpy.ndarray
        Shape ``(N,)``.
    a_bar, l, omega_z_sq, S_q : numpy.ndarray
        Shape ``(N, n)``; ``omega_z_sq`` is ``inf`` where ``l_i = 0``.
    """

    S_theta: np.ndarray
    omega_z0_sq: np.ndarray
    I_E: np.ndarray
    a_bar: np.ndarray
    l: np.ndarray
    omega_z_sq: np.ndarray
    S_q: np.ndarray


def _level(level: str) -> str:
    if level not in LEVELS:
        raise ValueError(f"level must be one of {LEVELS}, got {level!r}")
    return level


class BoosterModel:
    """One vehicle, or a batch of vehicles, at one model level.

    Parameters
    ----------
    vehicle : Vehicle
        A validated vehicle (:func:`booster_sym.inputs.vehicle.load_vehicle`).
    level : {"simplified", "approximate", "full"}
    input : {"delta", "delta_a"}
        The input of the full model (the simplified levels take ``delta``).
    assumptions : iterable of str, optional
        Full level only: assumptions applied to A-1 (``"aero"``,
        ``"thrust-coupling"``, ``"nozzle-coupling"``); default none, the
        unsimplified model. One assumption alone shows what it costs.
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}
        Full level only: the loop signal ``delta_c''`` (default) or one gyro
        output.

    See Also
    --------
    BoosterModel.from_arrays : a batch of vehicles.

    Examples
    --------
    >>> from booster_sym.inputs.vehicle import builtin_vehicle
    >>> model = BoosterModel(builtin_vehicle())
    >>> model.n_modes
    3
    >>> model.zeros().shape
    (9,)
    """

    def __init__(self, vehicle: Any, level: str = "simplified",
                 input: str = "delta", assumptions: Iterable[str] = (),
                 output: str = "delta_c2") -> None:
        self._setup(level, input, assumptions, output)
        self.vehicle = vehicle
        self.name = getattr(vehicle, "name", "")
        self.n_modes = int(vehicle.n_modes)
        self._values = {k: float(x) for k, x in vehicle.values().items()}
        self.batch = False
        self.size = 1

    def _setup(self, level: str, input: str, assumptions: Iterable[str],
               output: str = "delta_c2") -> None:
        self.level = _level(level)
        if output not in OUTPUTS:
            raise ValueError(f"output must be one of {OUTPUTS}, got {output!r}")
        if output != "delta_c2" and level != "full":
            raise ValueError(f"output {output!r} needs the full model level")
        self.output = output
        if input not in INPUTS:
            raise ValueError(f"input must be one of {INPUTS}, got {input!r}")
        if input != "delta" and level != "full":
            raise ValueError("input 'delta_a' needs the full model level")
        names = check_assumptions(assumptions)
        if names and level != "full":
            raise ValueError("assumptions are chosen for the full level; the "
                             "simplified levels have all three")
        self.input = input
        self.assumptions = names

    @classmethod
    def from_values(cls, values: Mapping[str, float], level: str = "simplified",
                    input: str = "delta", assumptions: Iterable[str] = (),
                    name: str = "") -> BoosterModel:
        """One vehicle from a value dict (as :meth:`Vehicle.values` gives it).

        Parameters
        ----------
        values : mapping of str to float
            Glossary name -> number; the modes are counted from ``omega_1``,
            ``omega_2``, ... Aerodynamic keys are optional (default 0).
        level, input, assumptions
            As for :class:`BoosterModel`.
        name : str

        Returns
        -------
        BoosterModel
        """
        self = cls.__new__(cls)
        self._setup(level, input, assumptions)
        self.vehicle = None
        self.name = name
        self.n_modes = count_modes(values)
        out = dict.fromkeys(AERO_KEYS, 0.0)
        out.update({k: float(x) for k, x in values.items()})
        self._values = out
        self.batch = False
        self.size = 1
        return self

    def with_level(self, level: str, input: str = "delta",
                   assumptions: Iterable[str] = (), output: str = "delta_c2"
                   ) -> BoosterModel:
        """The same vehicle(s) at another level.

        Parameters
        ----------
        level, input, assumptions, output
            As for :class:`BoosterModel`.

        Returns
        -------
        BoosterModel
        """
        out = BoosterModel.__new__(BoosterModel)
        out._setup(level, input, assumptions, output)
        out.vehicle, out.name, out.n_modes = self.vehicle, self.name, self.n_modes
        out._values, out.batch, out.size = self._values, self.batch, self.size
        return out

    def with_values(self, changes: Mapping[str, Any], name: str | None = None
                    ) -> BoosterModel:
        """The same level, input, output and assumptions with some values changed.

        The one way a stage changes a vehicle's numbers (a controller's
        ``SR_rd`` replacing the vehicle's, effective slopes): the result no
        longer is the vehicle file's, so its :attr:`vehicle` is None.

        Parameters
        ----------
        changes : mapping of str to float or array
            Glossary name -> new value (per row for a batch); names of this
            model's values only.
        name : str, optional
            The new model's name (default this one's).

        Returns
        -------
        BoosterModel

        Raises
        ------
        KeyError
            A name that is not one of this model's values.
        """
        unknown = set(changes) - set(self._values)
        if unknown:
            raise KeyError(f"not values of this model: {sorted(unknown)}")
        out = BoosterModel.__new__(BoosterModel)
        out._setup(self.level, self.input, self.assumptions, self.output)
        out.vehicle, out.n_modes = None, self.n_modes
        out.name = self.name if name is None else name
        values = dict(self._values)
        for k, v in changes.items():
            values[k] = float(v) if not self.batch else np.broadcast_to(
                np.asarray(v, dtype=float), (self.size,)).copy()
        out._values, out.batch, out.size = values, self.batch, self.size
        return out

    @property
    def label(self) -> str:
        """The level in words: ``"full"``, ``"aero alone"``, ``"simplified"``..."""
        if self.level != "full" or not self.assumptions:
            return self.level
        return " + ".join(self.assumptions) + (" alone" if len(self.assumptions) == 1
                                               else "")

    def constant(self, name: str) -> Any:
        """One booster constant (``T``, ``SR_rd``, ``V``, ...): float or ``(N,)``.

        Parameters
        ----------
        name : str

        Returns
        -------
        float or numpy.ndarray
        """
        if name not in BOOSTER_KEYS + AERO_KEYS:
            raise ValueError(f"unknown booster constant {name!r}")
        return self._values[name]
    @classmethod
    def from_arrays(cls, values: Mapping[str, Any], n_modes: int,
                    level: str = "simplified", name: str = "batch"
                    ) -> BoosterModel:
        """A batch of vehicles given as arrays.

        Parameters
        ----------
        values : mapping of str to array_like
            The glossary names of :meth:`Vehicle.values` (``T``, ``m``, ...,
            ``omega_1``, ``lambda_ig_1``, ...) to equal-length 1-D arrays;
            scalars broadcast. Aerodynamic keys are optional (default 0).
        n_modes : int
            Number of bending modes of every vehicle.
        level : {"simplified", "approximate", "full"}
        name : str

        Returns
        -------
        BoosterModel
            ``batch`` is True and ``size`` the number of vehicles.

        Raises
        ------
        ValueError
            A missing or unknown key, arrays of unequal length or more than one
            dimension, or a non-finite number (naming the key).
        """
        self = cls.__new__(cls)
        self._setup(level, "delta", ())
        self.vehicle = None
        self.name = name
        if n_modes < 0:
            raise ValueError(f"n_modes must be >= 0, got {n_modes}")
        self.n_modes = int(n_modes)
        keys = list(BOOSTER_KEYS) + [mode_key(k, i) for i in range(1, n_modes + 1)
                                     for k in MODE_KEYS]
        known = set(keys) | set(AERO_KEYS)
        for k in values:
            if k not in known:
                raise ValueError(f"from_arrays: unknown key {k!r}")
        arrays: dict[str, np.ndarray] = {}
        for k in keys + list(AERO_KEYS):
            if k not in values:
                if k in AERO_KEYS:
                    continue
                raise ValueError(f"from_arrays: missing key {k!r}")
            a = np.asarray(values[k], dtype=float)
            if a.ndim > 1:
                raise ValueError(f"from_arrays: {k!r} must be 1-D, got shape {a.shape}")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"from_arrays: {k!r} has a non-finite value")
            arrays[k] = a
        try:
            shape = np.broadcast_shapes(*(a.shape for a in arrays.values()))
        except ValueError:
            lengths = sorted({a.shape[0] for a in arrays.values() if a.ndim})
            raise ValueError(f"from_arrays: arrays of unequal lengths {lengths}"
                             ) from None
        self.size = int(shape[0]) if shape else 1
        N = self.size
        for k in AERO_KEYS:
            arrays.setdefault(k, np.zeros(()))
        self._values = {k: np.broadcast_to(a, (N,)) for k, a in arrays.items()}
        self.batch = True
        return self

    def __repr__(self) -> str:
        what = f"{self.size} vehicles" if self.batch else repr(self.name)
        return (f"BoosterModel({what}, n_modes={self.n_modes}, level={self.level!r}"
                + (f", input={self.input!r}" if self.input != "delta" else "")
                + (f", output={self.output!r}" if self.output != "delta_c2" else "")
                + (f", assumptions={self.assumptions!r}" if self.assumptions else "")
                + ")")

    def __len__(self) -> int:
        return self.size

    # ------------------------------------------------------------------
    # values

    @property
    def form(self) -> str:
        """The Fig. 2 form of the level: ``"exact"`` or ``"approx"``."""
        return MODELS.get(self.level, "exact")

    def values(self, k: int | None = None) -> dict[str, Any]:
        """The glossary values: floats (one vehicle), arrays, or row ``k``.

        Parameters
        ----------
        k : int, optional
            Row of a batch.

        Returns
        -------
        dict
            Glossary name -> number (or ``(N,)`` array for a whole batch).
        """
        if k is None:
            return dict(self._values)
        if not self.batch:
            if k != 0:
                raise IndexError(f"a single vehicle has only row 0, not {k}")
            return dict(self._values)
        return {key: float(a[k]) for key, a in self._values.items()}

    def mode_array(self, name: str) -> np.ndarray:
        """One mode constant of every mode, shape ``(n,)`` or ``(N, n)``.

        Parameters
        ----------
        name : str
            One of :data:`MODE_KEYS`.

        Returns
        -------
        numpy.ndarray
        """
        if name not in MODE_KEYS:
            raise ValueError(f"unknown mode constant {name!r}; one of {MODE_KEYS}")
        cols = [np.asarray(self._values[mode_key(name, i)], dtype=float)
                for i in range(1, self.n_modes + 1)]
        if not cols:
            return np.zeros((self.size, 0) if self.batch else (0,))
        return np.stack(cols, axis=-1)

    def path_coefficients(self, backend: str = "numpy") -> dict[str, list]:
        """The Fig. 2 path polynomials (one vehicle), constant first.

        Parameters
        ----------
        backend : {"numpy", "mpmath"}
            mpmath evaluates at the caller's working precision.

        Returns
        -------
        dict
            ``{"rigid": [num, den], "mode_i": [num, den]}``, as
            :meth:`booster_sym.numeric.fig2.NumericModel.path_coefficients`.
        """
        self._simplified_only("path_coefficients()")
        if backend == "numpy" and not self.batch:
            return self._paths
        return numeric_model(self.n_modes, self.form, backend).path_coefficients(
            self._values)

    @cached_property
    def _paths(self) -> dict[str, list]:
        return numeric_model(self.n_modes, self.form).path_coefficients(self._values)

    def relating_function(self, name: str):
        """One Fig. 2 relating function of one vehicle, as a callable of ``p``.

        Parameters
        ----------
        name : str
            ``"RF_theta_bar"`` (theta_bar/delta), ``"RF_q_i"`` (q_i/delta),
            ``"PF_n"`` (delta/delta_a) or ``"RF_delta_c2"`` (delta_c''/delta).

        Returns
        -------
        callable
            ``f(p)`` for a complex point or an array of them.
        """
        self._single_only("relating_function()")
        self._simplified_only("relating_function()")
        if name == "RF_delta_c2":
            return self
        paths = self._paths

        def poly(c, p):
            return np.polyval(np.asarray(c, dtype=float)[::-1], p)

        if name == "RF_theta_bar":
            num, den = paths["rigid"]
            return lambda p: poly(num, p) / (poly(den, p) * np.asarray(p) ** 2)
        if name == "PF_n":
            rigid, _ = self._raw
            num = [float(rigid[f"nozzle_num{k}"]) for k in range(3)]
            den = [float(rigid[f"nozzle_den{k}"]) for k in range(3)]
            return lambda p: poly(num, p) / poly(den, p)
        if name.startswith("RF_q_") and name[5:].isdigit():
            i = int(name[5:])
            if 1 <= i <= self.n_modes:
                num, den = paths[f"mode_{i}"]
                return lambda p: poly(num, p) / poly(den, p)
        raise ValueError(f"unknown relating function {name!r}: RF_theta_bar, "
                         f"RF_q_1 .. RF_q_{self.n_modes}, PF_n or RF_delta_c2")

    def reference_frequency(self) -> float | np.ndarray:
        """The problem's frequency scale: geometric mean of the modes and 1/(SR)_rd.

        Returns
        -------
        float or numpy.ndarray
            rad/s; 1 where there is neither a mode nor a rate gyro.
        """
        om = self.mode_array("omega")
        SR = np.asarray(self._values["SR_rd"], dtype=float)
        with np.errstate(divide="ignore"):
            logs = np.log(om).sum(axis=-1) + np.where(
                SR > 0, -np.log(np.where(SR > 0, SR, 1.0)), 0.0)
        count = self.n_modes + (SR > 0)
        w = np.where(count > 0, np.exp(logs / np.maximum(count, 1)), 1.0)
        return float(w) if np.ndim(w) == 0 else w

    def frequency_grid(self, points: int = 2000, dense: int = 400,
                       width: float = 0.1, lo: float = 0.05,
                       hi_factor: float = 20.0) -> np.ndarray:
        """The one frequency grid of the analyses (margins, Bode plots).

        Geometric from ``lo`` to ``hi_factor`` times the highest of the mode
        frequencies, the nozzle-actuator frequency and 10 rad/s, with
        ``dense`` linear points in ``(1 +- width)`` times each mode frequency
        (where the lightly damped resonances are).

        Parameters
        ----------
        points, dense : int
        width, lo, hi_factor : float

        Returns
        -------
        numpy.ndarray
            Sorted unique frequencies, rad/s.
        """
        self._single_only("frequency_grid()")
        marks = [float(x) for x in self.mode_array("omega")]
        top = max(marks + [float(self._values["omega_n"]), 10.0])
        base = np.geomspace(lo, hi_factor * top, points)
        near = [np.linspace((1 - width) * w, (1 + width) * w, dense) for w in marks]
        return np.unique(np.concatenate([base, *near]))

    def _simplified_only(self, what: str) -> None:
        if self.level == "full":
            raise ValueError(f"{what} is defined for the simplified and approximate "
                             "levels (Fig. 2 needs the three assumptions)")

    def _single_only(self, what: str) -> None:
        if self.batch:
            raise ValueError(f"{what} is per vehicle: take model.row(k) of a batch")

    def row(self, k: int) -> BoosterModel:
        """Vehicle ``k`` of a batch as a single-vehicle model.

        Parameters
        ----------
        k : int

        Returns
        -------
        BoosterModel
        """
        if not self.batch:
            return self
        out = BoosterModel.__new__(BoosterModel)
        out._setup(self.level, self.input, self.assumptions, self.output)
        out.vehicle = None
        out.name = f"{self.name}[{k}]"
        out.n_modes = self.n_modes
        out._values = self.values(k)
        out.batch, out.size = False, 1
        return out

    # ------------------------------------------------------------------
    # Fig. 2

    @cached_property
    def _numeric(self):
        return numeric_model(self.n_modes, self.form)

    @cached_property
    def _raw(self) -> tuple[dict, dict]:
        """The compiled Fig. 2 outputs (rigid, per mode), evaluated once."""
        return self._numeric._raw(self._values)

    def fig2(self, warn: bool = True) -> Fig2Values | Fig2Arrays:
        """The Fig. 2 parameters.

        Parameters
        ----------
        warn : bool
            One vehicle: issue the degenerate-case :class:`ModelWarning` s
            (``l_i = 0``, ``a_bar_i <= 0``); they are in ``warnings`` either way.

        Returns
        -------
        Fig2Values or Fig2Arrays
            :class:`~booster_sym.numeric.fig2.Fig2Values` for one vehicle (with the
            degenerate-case warnings), :class:`Fig2Arrays` for a batch.
        """
        self._simplified_only("fig2()")
        if not self.batch:
            if not warn:
                return self._fig2_single
            return self._numeric.evaluate(self._values, self.level)
        return self._fig2_arrays

    @cached_property
    def _fig2_arrays(self) -> Fig2Arrays:
        rigid, modes = self._raw
        N = self.size

        def per_mode(a):
            return np.ascontiguousarray(np.asarray(a).reshape(self.n_modes, N).T)

        return Fig2Arrays(np.broadcast_to(rigid["S_theta"], (N,)).copy(),
                          np.broadcast_to(rigid["omega_z0_sq"], (N,)).copy(),
                          np.broadcast_to(rigid["I_E"], (N,)).copy(),
                          per_mode(modes["a_bar"]), per_mode(modes["l"]),
                          per_mode(modes["omega_z_sq"]), per_mode(modes["S_q"]))

    # ------------------------------------------------------------------
    # poles and zeros

    def poles(self) -> np.ndarray:
        """Poles of ``(RF)_b[delta; delta_c'']``.

        Simplified levels: the rigid-body double pole at 0, then each mode's
        pair (``p^2 + 2 zeta omega p + a_bar omega^2``) in mode order; the full
        level: the roots of ``det M(p)``.

        Returns
        -------
        numpy.ndarray
            Complex, shape ``(2n + 2,)`` or ``(N, 2n + 2)``.
        """
        if self.level == "full":
            if self.batch:
                return np.stack([self.row(k).poles() for k in range(self.size)])
            return self._full_roots[1].values
        om, ze = self.mode_array("omega"), self.mode_array("zeta")
        if self.batch:
            a_bar = self._fig2_arrays.a_bar
        else:
            f = self._fig2_single
            a_bar = np.array([M.a_bar for M in f.modes])
        pairs = quadratic_roots_array(2 * ze * om, a_bar * om**2)
        lead = np.zeros(pairs.shape[:-2] + (2,), dtype=complex)
        return np.concatenate([lead, pairs.reshape(pairs.shape[:-2] + (-1,))],
                              axis=-1)

    @cached_property
    def _fig2_single(self) -> Fig2Values:
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return self._numeric.evaluate(self._values, self.level)

    @cached_property
    def _full_roots(self):
        from booster_sym.numeric.fullmodel import full_model

        fm = full_model(self.n_modes, self.input, self.assumptions, self.output)
        return fm.zeros_poles(self._values)

    @cached_property
    def _zeros_single(self):
        from booster_sym.numeric.roots import zeros

        if self.level == "full":
            return self._full_roots[0]
        return zeros(self._values, form=self.form)

    @cached_property
    def _zeros_batch(self):
        from booster_sym.numeric.batch import batched_zeros

        if self.level == "full":
            rows = [self.row(k)._zeros_single for k in range(self.size)]
            width = max((len(z.values) for z in rows), default=0)
            vals = np.full((self.size, width), np.nan + 1j * np.nan)
            res = np.full((self.size, width), np.nan)
            for k, z in enumerate(rows):
                vals[k, :len(z.values)] = z.values
                res[k, :len(z.values)] = z.residuals
            return vals, res
        out = batched_zeros(*self.structured_arrays())
        return out.values, out.residuals

    def zeros(self) -> np.ndarray:
        """Finite zeros of ``(RF)_b[delta; delta_c'']`` (or of the full model's output).

        One vehicle: the Rosenbrock pencil, refined
        (:func:`booster_sym.numeric.roots.zeros`).
        A batch: :func:`booster_sym.numeric.batch.batched_zeros`, the same answers.

        Returns
        -------
        numpy.ndarray
            Complex, sorted by (imag, real); shape ``(k,)`` or ``(N, 2n + 3)``
            (rows with fewer finite zeros padded with ``nan``).
        """
        if self.batch:
            return self._zeros_batch[0]
        return self._zeros_single.values

    def residuals(self) -> np.ndarray:
        """Relative backward error of each zero, shaped as :meth:`zeros`.

        Returns
        -------
        numpy.ndarray
        """
        if self.batch:
            return self._zeros_batch[1]
        return self._zeros_single.residuals

    def zero_set(self):
        """The zeros with their method and count at infinity (one vehicle).

        Returns
        -------
        booster_sym.numeric.roots.Zeros
        """
        self._single_only("zero_set()")
        return self._zeros_single

    def pole_set(self):
        """The full level's poles with their backward errors (one vehicle).

        Returns
        -------
        booster_sym.numeric.roots.Zeros
        """
        self._single_only("pole_set()")
        if self.level != "full":
            raise ValueError("pole_set() is for the full level; the simplified "
                             "levels' poles are closed form (poles())")
        return self._full_roots[1]

    def zeros_mpmath(self, dps: int):
        """The zeros at ``dps`` decimal digits (mpmath; the ``--precision`` path).

        Defined wherever :meth:`zeros` is, the degenerate boundaries included
        (``a_bar_i = 0``, ``S_theta = 0``, ``l_i = 0``, ``I_E = 0``): see
        :func:`booster_sym.numeric.roots.zeros_mpmath`.

        Parameters
        ----------
        dps : int

        Returns
        -------
        booster_sym.numeric.roots.Zeros

        Raises
        ------
        ArithmeticError
            If ``mpmath.polyroots`` does not converge, or ``(RF)_b`` vanishes
            identically (``S_theta = I_E = 0`` and no mode sensed).
        """
        self._single_only("zeros_mpmath()")
        self._simplified_only("zeros_mpmath()")
        from booster_sym.numeric.roots import zeros_mpmath

        return zeros_mpmath(self._values, dps, self.form)

    def structured_arrays(self) -> tuple[np.ndarray, ...]:
        """The batch zero finder's input: ``(rigid, rate, num, den, sensed, w)``.

        In the dimensionless ``s = p/w`` (``w`` the geometric mean of the mode
        frequencies and ``1/(SR)_rd``): ``rigid`` (N, 3) is
        ``p^2 theta_bar/(S_theta delta)``, ``rate`` (N, 2) ``1 + (SR)_rd w s``,
        and per mode ``num`` (N, n, 3), ``den`` (N, n, 3), ``sensed`` (N, n, 2)
        such that ``F(s) = rigid rate - s^2 sum num sensed/den`` has the zeros
        of ``(RF)_b[delta; delta_c'']`` (the sum form of
        :func:`booster_sym.numeric.roots._numerator_terms`).

        Returns
        -------
        tuple of numpy.ndarray
        """
        self._simplified_only("structured_arrays()")
        rigid, modes = self._raw
        N, n = self.size, self.n_modes
        v = self._values
        SR = np.broadcast_to(np.asarray(v["SR_rd"], dtype=float), (N,))
        w = np.broadcast_to(np.asarray(self.reference_frequency()), (N,))
        wk = np.stack([np.ones(N), w, w * w], axis=-1)  # (N, 3)

        def b(x):
            return np.broadcast_to(np.asarray(x, dtype=float), (N,))

        num0 = np.stack([b(rigid[f"rigid_num{k}"]) for k in range(3)], axis=-1)
        den0 = b(rigid["rigid_den0"])
        S_theta = num0[:, 0] / den0
        rigid_s = num0 * wk / (den0 * S_theta)[:, None]
        rate = np.stack([np.ones(N), SR * w], axis=-1)

        def m(x):  # (n, N) or broadcast -> (N, n)
            return np.broadcast_to(np.asarray(x, dtype=float), (n, N)).T

        num = np.stack([m(modes[f"num{k}"]) for k in range(3)], axis=-1)
        den = np.stack([m(modes[f"den{k}"]) for k in range(3)], axis=-1)
        d0 = den[..., :1]
        num_s = num * wk[:, None, :] * (w * w)[:, None, None] / (
            d0 * S_theta[:, None, None])
        den_s = den * wk[:, None, :] / d0
        lam_ig = self.mode_array("lambda_ig").reshape(N, n)
        lam_rg = self.mode_array("lambda_rg").reshape(N, n)
        sensed = np.stack([lam_ig, (SR * w)[:, None] * lam_rg], axis=-1)
        return (np.ascontiguousarray(rigid_s), np.ascontiguousarray(rate),
                np.ascontiguousarray(num_s), np.ascontiguousarray(den_s),
                np.ascontiguousarray(sensed), np.ascontiguousarray(w))

    # ------------------------------------------------------------------
    # per-vehicle analyses

    def locus(self, order=None, refine_path: bool = False) -> list:
        """The successive root-locus factorization of Equation Summary 1.

        Parameters
        ----------
        order : sequence of int, optional
            Order in which the modes are added (default 1..n).
        refine_path : bool
            Refine every continuation point, not only each step's end points.

        Returns
        -------
        list of booster_sym.numeric.locus.LocusStep
        """
        self._single_only("locus()")
        self._simplified_only("locus()")
        if order is None and not refine_path:
            return list(self._default_locus)  # computed once per model
        from booster_sym.numeric.locus import successive_locus

        return successive_locus(self, order, refine_path=refine_path)

    @cached_property
    def _default_locus(self) -> tuple:
        from booster_sym.numeric.locus import successive_locus

        return tuple(successive_locus(self))

    def cases(self) -> list:
        """The Fig. 5 case of every mode.

        Returns
        -------
        list of booster_sym.numeric.cases.ModeCase
        """
        self._single_only("cases()")
        self._simplified_only("cases()")
        from booster_sym.numeric.cases import mode_cases

        return mode_cases(self._values, self.form)

    def rosenbrock(self, p: complex) -> np.ndarray:
        """The Rosenbrock system matrix at the complex point ``p``.

        Rows/columns: ``(theta_bar, q_1 .. q_n, delta)`` for the simplified
        levels, the A-1 states then the input for the full level; the last row
        is the output ``delta_c''``.

        Parameters
        ----------
        p : complex

        Returns
        -------
        numpy.ndarray
            Complex square matrix.
        """
        R = self._rosenbrock_coefficients
        return R[0] + p * R[1] + p * p * R[2]

    def rosenbrock_coefficients(self) -> np.ndarray:
        """The coefficients ``R0, R1, R2`` of :meth:`rosenbrock`, constant first.

        Returns
        -------
        numpy.ndarray
            Shape ``(3, N, N)``: ``R(p) = R0 + R1 p + R2 p^2``; last row the
            output, last column the input (read-only, shared).
        """
        return self._rosenbrock_coefficients

    @cached_property
    def _rosenbrock_coefficients(self) -> np.ndarray:
        self._single_only("rosenbrock()")
        if self.level == "full":
            from booster_sym.numeric.fullmodel import full_model

            return full_model(self.n_modes, self.input, self.assumptions,
                              self.output).system_matrix(self._values)
        from booster_sym.numeric.roots import rosenbrock_raw

        return rosenbrock_raw(self._values, form=self.form)

    def __call__(self, p: complex | np.ndarray) -> complex | np.ndarray:
        """``(RF)_b[delta; delta_c'']`` (or the full model's output/input) at ``p``.

        Parameters
        ----------
        p : complex or array_like of complex

        Returns
        -------
        complex or numpy.ndarray
            Shaped as ``p``.
        """
        return rosenbrock_transfer(self._rosenbrock_coefficients, p)

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """The complex frequency response at ``p = j omega``.

        Parameters
        ----------
        omega : array_like
            Frequencies, rad/s.

        Returns
        -------
        numpy.ndarray
            Complex, shaped as ``omega``.
        """
        return self(1j * np.asarray(omega, dtype=float))

    # ------------------------------------------------------------------
    # exports

    def _zpk(self, name: str):
        self._single_only("exports")
        self._simplified_only("exports")
        from booster_sym.export import relating_models

        models = relating_models(self)
        if name not in models:
            raise ValueError(f"unknown relating function {name!r}; one of "
                             f"{sorted(models)}")
        return models[name]

    def to_control(self, name: str = "RF_delta_c2"):
        """A python-control ``TransferFunction`` of one relating function.

        Parameters
        ----------
        name : str
            ``RF_delta_c2`` (default), ``RF_theta_bar``, ``RF_q_i`` or ``PF_n``.

        Returns
        -------
        control.TransferFunction
        """
        from booster_sym.export import to_control

        return to_control(self._zpk(name))

    def to_scipy(self, name: str = "RF_delta_c2"):
        """A ``scipy.signal.ZerosPolesGain`` of one relating function.

        Parameters
        ----------
        name : str

        Returns
        -------
        scipy.signal.ZerosPolesGain
        """
        from booster_sym.export import to_scipy

        return to_scipy(self._zpk(name))

    def to_sympy(self, name: str = "RF_delta_c2"):
        """A ``sympy.physics.control.TransferFunction`` of one relating function.

        Parameters
        ----------
        name : str

        Returns
        -------
        sympy.physics.control.TransferFunction
        """
        from booster_sym.export import to_sympy

        return to_sympy(self._zpk(name))


# ----------------------------------------------------------------------
# the one coercer

Model = BoosterModel | Mapping[str, float]
"""What the algorithm functions take: a model, or (older API) a value mapping."""

_KINDS = ("model", "vehicle", "mapping")
_LEVEL_OF_FORM = {"exact": "simplified", "approx": "approximate"}


def _kind(source: Any) -> str | None:
    if isinstance(source, BoosterModel):
        return "model"
    if hasattr(source, "values") and hasattr(source, "modes") and \
            not isinstance(source, Mapping):
        return "vehicle"
    if isinstance(source, Mapping):
        return "mapping"
    return None


def as_model(source: Any, level: str | None = None, *, form: str | None = None,
             what: str = "this function", single: bool = False,
             levels: Iterable[str] | None = None, accept: Iterable[str] = _KINDS,
             deprecated: Iterable[str] = (), full_io: tuple[str, str] | None = None,
             stacklevel: int = 3) -> BoosterModel:
    """The :class:`BoosterModel` of ``source``: the one place an input becomes a model.

    A model is returned as it is (never rebuilt); a
    :class:`~booster_sym.inputs.vehicle.Vehicle` becomes ``BoosterModel(vehicle,
    level)`` and a value mapping ``{glossary name: value}`` (the older API)
    ``BoosterModel.from_values(values, level)``. The checks every caller used to
    write for itself are options here, each with one message.

    Parameters
    ----------
    source : BoosterModel, Vehicle or mapping
    level : str, optional
        The level of a model built from a vehicle or a mapping (default: that
        of ``form``, else ``"simplified"``).
    form : {"exact", "approx"}, optional
        The Fig. 2 form: for a vehicle or a mapping the level
        (``"simplified"``/``"approximate"``), for a model its form must agree.
    what : str
        The caller's name, for the messages.
    single : bool
        Refuse a batch (``take model.row(k)``).
    levels : iterable of str, optional
        The levels the caller works at (default any).
    accept : iterable of {"model", "vehicle", "mapping"}
        The kinds of ``source`` accepted (default all three).
    deprecated : iterable of {"vehicle", "mapping"}
        Kinds accepted with a :class:`DeprecationWarning`.
    full_io : (str, str), optional
        The input and output a full-level model must have (a loop is closed
        around ``("delta", "delta_c2")``).
    stacklevel : int
        Of that warning (3: the caller of the function calling this one).

    Returns
    -------
    BoosterModel

    Raises
    ------
    TypeError
        A kind of ``source`` that is not accepted.
    ValueError
        An unknown form, a form other than the model's, a batch where one
        vehicle is needed, or a level the caller does not work at.

    Examples
    --------
    >>> from booster_sym.inputs.vehicle import builtin_vehicle
    >>> as_model(builtin_vehicle(), form="approx").level
    'approximate'
    """
    if form is not None and form not in _LEVEL_OF_FORM:
        raise ValueError(f"{what}: form must be one of {tuple(_LEVEL_OF_FORM)}, "
                         f"got {form!r}")
    kind = _kind(source)
    if kind is None or kind not in tuple(accept):
        names = {"model": "a BoosterModel", "vehicle": "a Vehicle",
                 "mapping": "a value mapping"}
        wanted = " or ".join(names[k] for k in accept)
        raise TypeError(f"{what} needs {wanted}, got {type(source).__name__}")
    if kind == "model":
        model = source
        if form is not None and form != model.form:
            raise ValueError(f"{what}: form {form!r} conflicts with the model's "
                             f"level {model.level!r} (form {model.form!r})")
    else:
        lev = level or _LEVEL_OF_FORM[form or "exact"]
        if kind == "vehicle":
            model = BoosterModel(source, lev)
        else:
            model = BoosterModel.from_values(source, lev)
        if kind in tuple(deprecated):
            import warnings

            passed = "a Vehicle" if kind == "vehicle" else "a values dict"
            warnings.warn(f"{what}: passing {passed} is deprecated; pass a "
                          "BoosterModel(vehicle, level)", DeprecationWarning,
                          stacklevel=stacklevel)
    if single:
        model._single_only(what)
    if levels is not None:
        allowed = tuple(levels)
        if model.level not in allowed:
            raise ValueError(f"{what} works at the {' or '.join(allowed)} level "
                             f"(not {model.level!r})")
    if full_io is not None and model.level == "full" and \
            (model.input, model.output) != tuple(full_io):
        raise ValueError(f"{what} needs the full model's {full_io[0]} -> "
                         f"{full_io[1]} transfer: input {full_io[0]!r}, output "
                         f"{full_io[1]!r} (got input {model.input!r}, output "
                         f"{model.output!r})")
    return model


def model_values(source: Any) -> dict[str, float]:
    """The value dict of a model, a vehicle or a mapping, as floats.

    Parameters
    ----------
    source : BoosterModel, Vehicle or mapping

    Returns
    -------
    dict of str to float
        ``{glossary name: value}`` (:meth:`BoosterModel.values`).
    """
    kind = _kind(source)
    values = source.values() if kind in ("model", "vehicle") else dict(source)
    return {k: float(v) for k, v in values.items()}
