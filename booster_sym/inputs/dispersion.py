"""Dispersion files: how a vehicle's parameters scatter, and the samples drawn from it.

A dispersion file is TOML::

    seed = 20261215                 # required: the same seed, the same samples
    name = "mode data +-5 %"        # optional

    [parameters.omega_1]            # any vehicle key; modes as omega_1, ...
    dist = "normal"                 # "normal" (sigma), "uniform" (low, high),
    sigma = 0.05                    # or "lognormal" (sigma)
    relative = true                 # value * (1 + X)  (default); false: value + X

    [parameters.lambda_rg_1]
    dist = "uniform"
    low = -0.02
    high = 0.02
    relative = false

    [[correlations]]                # optional, between two parameters
    between = ["omega_1", "omega_2"]
    rho = 0.8

``X`` is drawn per parameter: ``normal``: ``sigma Z``; ``uniform``:
``low + (high - low) Phi(Z)``; ``lognormal``: ``exp(sigma Z) - 1`` (so
``1 + X`` is log-normal with median 1; relative only). ``Z`` is a vector of
standard normals with the stated correlations (a Gaussian copula: for
uniform parameters ``rho`` is the correlation of the underlying normals);
the correlation matrix must be positive definite.

Samples are drawn in chunks of a fixed size (:data:`CHUNK`): chunk ``j`` uses
the generator ``numpy.random.default_rng(SeedSequence(seed, spawn_key=(j,)))``,
so sample ``i`` is the same whatever the number of workers, the order of the
chunks or the total number of samples.

A drawn value that breaks a vehicle key's sign rule (``omega_1 <= 0``,
``zeta_1 < 0``, ``m <= 0``, ...) makes its sample *rejected*: counted,
reported, not analysed.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym._base.shipped import ShippedKind
from booster_sym.inputs.validate import loads, number, read_file
from booster_sym.inputs.vehicle import (
    AERO_KEYS,
    BOOSTER_KEYS,
    MODE_KEYS,
    VehicleError,
    _suggestion,
    mode_key,
)

__all__ = ["CHUNK", "DISTRIBUTIONS", "Dispersion", "DispersionError", "Parameter",
           "builtin_dispersion_names", "dispersion_from_dict", "find_dispersion",
           "load_dispersion", "sign_rules", "vehicle_keys"]

CHUNK = 5_000
"""Samples per chunk (fixed: the samples do not depend on the workers)."""

DISTRIBUTIONS = ("normal", "uniform", "lognormal")
"""The distributions a parameter may have."""

_KEYS = {"normal": ("sigma",), "uniform": ("low", "high"), "lognormal": ("sigma",)}


class DispersionError(VehicleError):
    """A dispersion file that cannot be used (one line: file, field, reason)."""


@dataclass(frozen=True)
class Parameter:
    """One dispersed parameter.

    Attributes
    ----------
    name : str
        A vehicle key (``T``, ``omega_1``, ...).
    dist : {"normal", "uniform", "lognormal"}
    sigma : float
        Standard deviation of ``X`` (normal) or of ``log(1 + X)`` (lognormal).
    low, high : float
        Bounds of ``X`` (uniform).
    relative : bool
        ``value (1 + X)`` or ``value + X``.
    """

    name: str
    dist: str
    sigma: float = 0.0
    low: float = 0.0
    high: float = 0.0
    relative: bool = True

    def to_dict(self) -> dict[str, Any]:
        """The parameter's table (strict-JSON numbers).

        Returns
        -------
        dict
        """
        out: dict[str, Any] = {"dist": self.dist}
        for k in _KEYS[self.dist]:
            out[k] = getattr(self, k)
        out["relative"] = self.relative
        return out

    def transform(self, z: np.ndarray) -> np.ndarray:
        """``X`` from standard normals ``z``.

        Parameters
        ----------
        z : numpy.ndarray

        Returns
        -------
        numpy.ndarray
        """
        if self.dist == "normal":
            return self.sigma * z
        if self.dist == "lognormal":
            return np.expm1(self.sigma * z)
        from scipy.special import ndtr

        return self.low + (self.high - self.low) * ndtr(z)

    def apply(self, value: np.ndarray | float, x: np.ndarray) -> np.ndarray:
        """The dispersed value.

        Parameters
        ----------
        value : float or numpy.ndarray
            The nominal value (broadcast against ``x``).
        x : numpy.ndarray
            Draws of ``X``.

        Returns
        -------
        numpy.ndarray
        """
        return value * (1.0 + x) if self.relative else value + x


@dataclass(frozen=True)
class Dispersion:
    """A validated dispersion file.

    Attributes
    ----------
    seed : int
    parameters : tuple of Parameter
    correlation : numpy.ndarray
        ``(P, P)``, positive definite, unit diagonal.
    name : str
    path : str
    """

    seed: int
    parameters: tuple[Parameter, ...]
    correlation: np.ndarray = field(repr=False)
    name: str = "dispersions"
    path: str = "<dispersions>"

    @property
    def names(self) -> list[str]:
        """The dispersed parameters' names, in file order."""
        return [p.name for p in self.parameters]

    def check_keys(self, valid: Sequence[str], where: str = "the vehicle") -> None:
        """Every parameter must be a key of the vehicle (or profile) dispersed.

        Parameters
        ----------
        valid : sequence of str
        where : str
            Named in the error.

        Raises
        ------
        DispersionError
        """
        for p in self.parameters:
            if p.name not in valid:
                raise DispersionError(self.path, f"parameters.{p.name}",
                                      f"not a key of {where}"
                                      + _suggestion(p.name, valid))

    def normals(self, chunk: int, size: int = CHUNK) -> np.ndarray:
        """The correlated standard normals of one chunk, ``(size, P)``.

        Parameters
        ----------
        chunk : int
            The chunk's index.
        size : int
            Samples in the chunk (the first ``size`` of the full chunk).

        Returns
        -------
        numpy.ndarray
        """
        rng = np.random.default_rng(np.random.SeedSequence(self.seed,
                                                           spawn_key=(chunk,)))
        z = rng.standard_normal((CHUNK, len(self.parameters)))[:size]
        if len(self.parameters) > 1:
            z = z @ np.linalg.cholesky(self.correlation).T
        return z

    def draws(self, chunk: int, size: int = CHUNK) -> np.ndarray:
        """The draws ``X`` of one chunk, ``(size, P)``.

        Parameters
        ----------
        chunk : int
        size : int

        Returns
        -------
        numpy.ndarray
        """
        z = self.normals(chunk, size)
        if not len(self.parameters):
            return z
        return np.stack([p.transform(z[:, j]) for j, p in enumerate(self.parameters)],
                        axis=1)

    def apply(self, nominal: Mapping[str, Any], x: np.ndarray) -> dict[str, np.ndarray]:
        """The dispersed values: ``nominal`` with each parameter's draws applied.

        Parameters
        ----------
        nominal : mapping
            Key -> scalar (a vehicle) or ``(T,)`` array (a profile's times).
        x : numpy.ndarray
            ``(S, P)`` draws.

        Returns
        -------
        dict
            Key -> ``(S,)`` or ``(S, T)``.
        """
        S = x.shape[0]
        out = {}
        for k, v in nominal.items():
            v = np.asarray(v, dtype=float)
            out[k] = np.broadcast_to(v, (S,) + v.shape)
        for j, p in enumerate(self.parameters):
            v = np.asarray(nominal[p.name], dtype=float)
            xj = x[:, j].reshape((S,) + (1,) * v.ndim)
            out[p.name] = p.apply(v, xj)
        return out

    def to_dict(self) -> dict[str, Any]:
        """The file's content as strict-JSON data.

        Returns
        -------
        dict
        """
        corr = []
        P = len(self.parameters)
        for i in range(P):
            for j in range(i + 1, P):
                if self.correlation[i, j]:
                    corr.append({"between": [self.parameters[i].name,
                                             self.parameters[j].name],
                                 "rho": float(self.correlation[i, j])})
        return {"name": self.name, "seed": self.seed,
                "parameters": {p.name: p.to_dict() for p in self.parameters},
                "correlations": corr}


def sign_rules(n_modes: int) -> dict[str, str]:
    """Each vehicle key's sign rule (``"positive"``, ``"nonnegative"``, ``"real"``).

    Parameters
    ----------
    n_modes : int

    Returns
    -------
    dict
    """
    from booster_sym.inputs.vehicle import _AERO_SIGNS, _BOOSTER_SIGNS, _MODE_SIGNS

    out = dict(_BOOSTER_SIGNS) | dict(_AERO_SIGNS)
    for i in range(1, n_modes + 1):
        for k, sign in _MODE_SIGNS:
            out[mode_key(k, i)] = sign
    return out


def vehicle_keys(n_modes: int) -> list[str]:
    """The keys a dispersion may name for a vehicle with ``n_modes`` modes.

    Parameters
    ----------
    n_modes : int

    Returns
    -------
    list of str
    """
    return list(BOOSTER_KEYS) + list(AERO_KEYS) + [
        mode_key(k, i) for i in range(1, n_modes + 1) for k in MODE_KEYS]


def _err(file: str, where: str, message: str) -> DispersionError:
    return DispersionError(file, where, message)


def _number(file: str, where: str, value: Any, sign: str = "any") -> float:
    """One number of a dispersion file (:func:`booster_sym.inputs.validate.number`)."""
    return number(file, where, value, sign, DispersionError)


def dispersion_from_dict(data: Mapping[str, Any], file: str = "<dispersions>"
                         ) -> Dispersion:
    """Validate a parsed dispersion file.

    Parameters
    ----------
    data : mapping
        The TOML document.
    file : str
        Named in the errors.

    Returns
    -------
    Dispersion

    Raises
    ------
    DispersionError
        One line naming the file and the field.
    """
    top = ("seed", "name", "parameters", "correlations")
    for k in data:
        if k not in top:
            raise _err(file, k, "unknown key" + _suggestion(k, top))
    if "seed" not in data:
        raise _err(file, "seed", "missing (an integer: the same seed, the same "
                   "samples)")
    seed = data["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _err(file, "seed", f"must be an integer >= 0, got {seed!r}")
    stem = os.path.splitext(os.path.basename(file))[0]
    name = data.get("name", stem or "dispersions")
    if not isinstance(name, str):
        raise _err(file, "name", "must be a string")
    table = data.get("parameters", {})
    if not isinstance(table, Mapping) or not table:
        raise _err(file, "parameters", "missing or empty: at least one "
                   "[parameters.NAME] table")
    params = []
    for pname, spec in table.items():
        where = f"parameters.{pname}"
        if not isinstance(spec, Mapping):
            raise _err(file, where, "must be a table")
        dist = spec.get("dist")
        if dist is None:
            raise _err(file, f"{where}.dist", "missing (normal, uniform or lognormal)")
        if dist not in DISTRIBUTIONS:
            raise _err(file, f"{where}.dist", f"unknown distribution {dist!r}"
                       + _suggestion(str(dist), DISTRIBUTIONS, "distributions"))
        allowed = ("dist", "relative", *_KEYS[dist])
        for k in spec:
            if k not in allowed:
                raise _err(file, f"{where}.{k}", f"not a key of a {dist} parameter"
                           + _suggestion(k, allowed))
        for k in _KEYS[dist]:
            if k not in spec:
                raise _err(file, f"{where}.{k}", f"missing (a {dist} parameter needs "
                           + ", ".join(_KEYS[dist]) + ")")
        relative = spec.get("relative", True)
        if not isinstance(relative, bool):
            raise _err(file, f"{where}.relative", "must be true or false")
        kw: dict[str, Any] = {}
        if dist in ("normal", "lognormal"):
            kw["sigma"] = _number(file, f"{where}.sigma", spec["sigma"], "nonnegative")
        else:
            kw["low"] = _number(file, f"{where}.low", spec["low"])
            kw["high"] = _number(file, f"{where}.high", spec["high"])
            if not kw["low"] < kw["high"]:
                raise _err(file, f"{where}.high", f"must exceed low ({kw['low']!r}), "
                           f"got {kw['high']!r}")
            if relative and kw["low"] <= -1:
                raise _err(file, f"{where}.low", "a relative draw must stay above -1 "
                           "(value x (1 + X) would change sign)")
        if dist == "lognormal" and not relative:
            raise _err(file, f"{where}.relative", "a lognormal dispersion is "
                       "relative only (value x exp(sigma Z))")
        params.append(Parameter(str(pname), dist, relative=relative, **kw))
    P = len(params)
    index = {p.name: j for j, p in enumerate(params)}
    C = np.eye(P)
    corr = data.get("correlations", [])
    if not isinstance(corr, list):
        raise _err(file, "correlations", "must be an array of tables [[correlations]]")
    for k, entry in enumerate(corr, start=1):
        where = f"correlations[{k}]"
        if not isinstance(entry, Mapping):
            raise _err(file, where, "must be a table with between and rho")
        for key in entry:
            if key not in ("between", "rho"):
                raise _err(file, f"{where}.{key}", "unknown key"
                           + _suggestion(key, ("between", "rho")))
        pair = entry.get("between")
        if (not isinstance(pair, list) or len(pair) != 2
                or not all(isinstance(x, str) for x in pair)):
            raise _err(file, f"{where}.between", "must be two parameter names")
        for x in pair:
            if x not in index:
                raise _err(file, f"{where}.between", f"{x!r} is not a dispersed "
                           "parameter" + _suggestion(x, list(index)))
        if pair[0] == pair[1]:
            raise _err(file, f"{where}.between", "a parameter with itself")
        if "rho" not in entry:
            raise _err(file, f"{where}.rho", "missing")
        rho = _number(file, f"{where}.rho", entry["rho"])
        if not -1 < rho < 1:
            raise _err(file, f"{where}.rho", f"must be in (-1, 1), got {rho!r}")
        i, j = index[pair[0]], index[pair[1]]
        if C[i, j] != 0:
            raise _err(file, f"{where}.between", "this pair is given twice")
        C[i, j] = C[j, i] = rho
    if P > 1:
        try:
            np.linalg.cholesky(C)
        except np.linalg.LinAlgError:
            raise _err(file, "correlations", "the correlation matrix is not positive "
                       "definite (the stated correlations cannot hold together)"
                       ) from None
    return Dispersion(int(seed), tuple(params), C, name, file)


def load_dispersion(path: str | os.PathLike[str]) -> Dispersion:
    """Read and validate a dispersion file.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    Dispersion

    Raises
    ------
    DispersionError
    """
    file, raw = read_file(path, DispersionError)
    return dispersion_from_dict(loads(raw, file, DispersionError), file)


_SHIPPED = ShippedKind(
    "dispersions", "dispersion", "<built-in dispersions:{name}>",
    load=lambda path: load_dispersion(path),
    parse=lambda raw, ext, label: dispersion_from_dict(
        loads(raw, label, DispersionError), label),
    error=DispersionError)
"""The shipped dispersion files (``booster_sym/data/dispersions``)."""


def builtin_dispersion_names() -> list[str]:
    """Names of the dispersion files shipped in ``booster_sym/data/dispersions``.

    Returns
    -------
    list of str
    """
    return _SHIPPED.names()


def find_dispersion(arg: str) -> Dispersion:
    """A dispersion file, or a shipped one named ``arg`` (``example``).

    Parameters
    ----------
    arg : str

    Returns
    -------
    Dispersion

    Raises
    ------
    DispersionError
        Neither a file nor a shipped name (the shipped names are listed).
    """
    return _SHIPPED.find(arg)
