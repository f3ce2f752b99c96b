"""Flight profiles: a vehicle (and a gain schedule) at many flight times.

A profile file holds one row per flight time, ``t`` (s) first, the other
columns named as the keys of :meth:`booster_sym.inputs.vehicle.Vehicle.values`:
the booster keys (``T``, ``m``, ..., ``SR_rd``, required), the aero keys
(``CNa_qS``, ..., optional, default 0) and the modes as ``omega_1``,
``zeta_1``, ``phi_g_1``, ``lambda_g_1``, ``lambda_rg_1``, ``lambda_ig_1``,
``omega_2``, ... Optional gain-schedule column: ``S_oc``. With it, the
profile is a gain schedule: at each time the controller's ``S_oc`` is the
column's and its ``SR_rd`` the profile's ``SR_rd`` (so the schedule columns
are ``S_oc`` and ``SR_rd``); without it, a controller is used as given.

Two formats:

* CSV (``.csv``): lines starting with ``#`` are comments, except ``# name =
  ...`` and ``# source = ...``; the first other line is the header::

      # name = my flight
      # source = where the numbers come from
      t,T,m,...,omega_1,zeta_1,...
      0,1.5e6,7.4e4,...

* TOML (``.toml``): ``name``, ``source`` and an array of tables ``[[rows]]``,
  each with ``t`` and the same keys.

Validated like vehicle files (:class:`ProfileError` is a
:class:`~booster_sym.inputs.vehicle.VehicleError`: one line ``file: field: message``,
exit 2 from the command line): unknown columns (with a suggestion), missing
columns, values that are not finite numbers, times not strictly increasing,
and every row's vehicle through :func:`~booster_sym.inputs.vehicle.vehicle_from_dict`
(signs and the numeric domain), the field named as
``row 3 (t = 40): omega_1``. Rows are counted from 1.

Between rows every column is interpolated linearly (:meth:`Profile.at`,
:meth:`Profile.values_at`); outside ``[t_first, t_last]`` nothing is
extrapolated.
"""

from __future__ import annotations

import csv
import io
import math
import os
import re
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from booster_sym._base.shipped import ShippedKind
from booster_sym.inputs.validate import describe, loads, read_file
from booster_sym.inputs.vehicle import (
    AERO_KEYS,
    BOOSTER_KEYS,
    MODE_KEYS,
    VehicleError,
    VehicleWarning,
    _suggestion,
    mode_key,
    vehicle_from_dict,
)

__all__ = ["Profile", "ProfileError", "SCHEDULE_KEYS", "load_profile",
           "profile_from_rows", "find_profile", "builtin_profile_names",
           "greensite_profile_text", "write_greensite_profile"]

SCHEDULE_KEYS = ("S_oc",)
"""Gain-schedule columns beside the vehicle keys (``SR_rd`` is a vehicle key)."""

_MODE_RE = re.compile(r"^(" + "|".join(MODE_KEYS) + r")_([1-9][0-9]*)$")
_FIELD_RE = re.compile(r"^modes\[([0-9]+)\]\.(\w+)$")


class ProfileError(VehicleError):
    """A profile file that cannot be used (one line: ``file: field: message``).

    Parameters
    ----------
    file : str
        The profile file (or its label).
    field : str
        The column, ``row K (t = T): column``, or ``<file>``, ``<csv>``,
        ``<toml>``.
    message : str
        What is wrong.
    """


@dataclass(frozen=True)
class Profile:
    """A validated flight profile.

    Attributes
    ----------
    name : str
    source : str
    path : str
        The file it came from.
    times : numpy.ndarray
        Flight times, strictly increasing, shape ``(K,)``.
    columns : dict of str to numpy.ndarray
        Every vehicle key (aero keys filled with 0) and schedule column,
        shape ``(K,)`` each.
    n_modes : int
    """

    name: str
    source: str
    path: str
    times: np.ndarray
    columns: dict[str, np.ndarray] = field(repr=False)
    n_modes: int = 0

    @property
    def scheduled(self) -> bool:
        """Whether the profile carries a gain schedule (an ``S_oc`` column)."""
        return "S_oc" in self.columns

    @property
    def vehicle_keys(self) -> list[str]:
        """The vehicle keys, in :meth:`Vehicle.values` order."""
        keys = list(BOOSTER_KEYS) + list(AERO_KEYS)
        keys += [mode_key(k, i) for i in range(1, self.n_modes + 1) for k in MODE_KEYS]
        return keys

    def _check_times(self, t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        lo, hi = float(self.times[0]), float(self.times[-1])
        bad = ~np.isfinite(t) | (t < lo) | (t > hi)
        if np.any(bad):
            x = float(np.atleast_1d(t)[np.atleast_1d(bad)][0])
            raise ValueError(f"{self.path}: t = {x!r} is outside the profile "
                             f"({lo:g} ... {hi:g} s)")
        return t

    def at(self, t: float) -> dict[str, float]:
        """The vehicle values (and schedule) at time ``t``, linearly interpolated.

        Parameters
        ----------
        t : float
            Flight time (s), within the profile's rows.

        Returns
        -------
        dict of str to float
            Vehicle keys, then ``S_oc`` where scheduled.
        """
        t = float(self._check_times(np.asarray(float(t))))
        return {k: float(np.interp(t, self.times, a)) for k, a in self.columns.items()}

    def values_at(self, times: Sequence[float] | np.ndarray) -> dict[str, np.ndarray]:
        """The columns at many times, as arrays for :meth:`BoosterModel.from_arrays`.

        Parameters
        ----------
        times : array_like
            Flight times (s), within the profile's rows.

        Returns
        -------
        dict of str to numpy.ndarray
            Key -> shape ``(len(times),)``; the vehicle keys and ``S_oc``
            where scheduled (pass only :attr:`vehicle_keys` to the model).
        """
        t = np.atleast_1d(self._check_times(np.asarray(times, dtype=float)))
        return {k: np.interp(t, self.times, a) for k, a in self.columns.items()}

    def vehicle_values(self, values: Mapping[str, Any]) -> dict[str, Any]:
        """The vehicle keys of a value dict of :meth:`at` or :meth:`values_at`.

        Parameters
        ----------
        values : mapping

        Returns
        -------
        dict
        """
        return {k: values[k] for k in self.vehicle_keys}


def _err(file: str, where: str, message: str) -> ProfileError:
    return ProfileError(file, where, message)


def _row_label(k: int, t: Any) -> str:
    try:
        return f"row {k} (t = {float(t):g})"
    except (TypeError, ValueError):
        return f"row {k}"


def _check_columns(file: str, names: Sequence[str]) -> int:
    """Check the column names; return the number of modes."""
    if not names or names[0] != "t":
        raise _err(file, "t", "the first column must be 't' (flight time, s), got "
                   + (repr(names[0]) if names else "no columns"))
    seen: set[str] = set()
    modes: dict[int, set[str]] = {}
    valid = ["t", *BOOSTER_KEYS, *AERO_KEYS, *SCHEDULE_KEYS]
    valid += [mode_key(k, 1) for k in MODE_KEYS]
    for name in names:
        if name in seen:
            raise _err(file, name, f"duplicate column {name!r}")
        seen.add(name)
        m = _MODE_RE.match(name)
        if m:
            modes.setdefault(int(m.group(2)), set()).add(m.group(1))
            continue
        if name not in valid:
            raise _err(file, name, f"unknown column {name!r}"
                       + _suggestion(name, valid, "valid columns"))
    for key in BOOSTER_KEYS:
        if key not in seen:
            raise _err(file, key, f"missing column {key!r}")
    n = len(modes)
    for i in range(1, n + 1):
        if i not in modes:
            raise _err(file, mode_key("omega", i), f"missing column "
                       f"{mode_key('omega', i)!r} (modes are numbered 1 ... {n})")
        for key in MODE_KEYS:
            if key not in modes[i]:
                raise _err(file, mode_key(key, i),
                           f"missing column {mode_key(key, i)!r}")
    return n


_CSV_NUMBER = re.compile(r"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
                         r"|inf|infinity|nan)", re.IGNORECASE)
"""A CSV cell's number: decimal digits with an optional exponent (no ``_``
separators, no hexadecimal); ``inf``/``nan`` are read to be refused as
not finite."""


def _cell(file: str, where: str, value: Any) -> float:
    if isinstance(value, str):
        text = value.strip()
        if not text:
            raise _err(file, where, "missing value")
        if not _CSV_NUMBER.fullmatch(text):
            raise _err(file, where, f"expected a number, got {value!r}")
        value = float(text)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _err(file, where, f"expected a number, got {type(value).__name__} "
                   f"{value!r}")
    try:
        x = float(value)
    except OverflowError:
        raise _err(file, where, "number is too large for a float") from None
    if not math.isfinite(x):
        raise _err(file, where, f"must be finite, got {x!r}")
    return x


def _vehicle_field(field_name: str) -> str:
    m = _FIELD_RE.match(field_name)
    return mode_key(m.group(2), int(m.group(1))) if m else field_name


def profile_from_rows(rows: Sequence[Mapping[str, Any]], names: Sequence[str],
                      file: str, name: str = "", source: str = "") -> Profile:
    """Validate parsed rows and build the :class:`Profile`.

    Parameters
    ----------
    rows : sequence of mapping
        One mapping per row, column name -> value (number or text).
    names : sequence of str
        The columns, ``t`` first.
    file : str
        Where the rows came from (in messages).
    name, source : str
        The profile's name and source.

    Returns
    -------
    Profile

    Raises
    ------
    ProfileError
        The first problem found: columns, then row by row the values, the
        times and the row's vehicle.

    Warns
    -----
    VehicleWarning
        Degenerate but legal vehicle data, once per field and case, naming
        the first row where it occurs.
    """
    file = str(file)
    names = [str(x) for x in names]
    n = _check_columns(file, names)
    if not rows:
        raise _err(file, "<rows>", "no rows")
    table = np.empty((len(rows), len(names)))
    seen_warn: set = set()
    prev = -math.inf
    for k, row in enumerate(rows, start=1):
        label = _row_label(k, row.get("t"))
        for key in row:
            if key not in names:
                raise _err(file, f"{label}: {key}", f"unknown column {key!r}")
        for j, key in enumerate(names):
            if key not in row:
                raise _err(file, f"{label}: {key}", "missing value")
            table[k - 1, j] = _cell(file, f"{label}: {key}", row[key])
        t = table[k - 1, 0]
        label = _row_label(k, t)
        if not t > prev:
            raise _err(file, f"{label}: t", f"times must be strictly increasing "
                       f"(previous row t = {prev:g})")
        prev = t
        values = dict(zip(names, table[k - 1], strict=True))
        if "S_oc" in values and values["S_oc"] == 0.0:  # as a controller file
            raise _err(file, f"{label}: S_oc", "must be non-zero")
        data: dict[str, Any] = {"name": name or "profile"}
        data.update({key: values[key] for key in (*BOOSTER_KEYS, *AERO_KEYS)
                     if key in values})
        data["modes"] = [{key: values[mode_key(key, i)] for key in MODE_KEYS}
                         for i in range(1, n + 1)]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                vehicle_from_dict(data, file)
            except VehicleError as err:
                raise _err(file, f"{label}: {_vehicle_field(err.field)}",
                           err.message) from None
        for w in caught:
            msg = w.message
            if isinstance(msg, VehicleWarning):
                key = (_vehicle_field(msg.field), msg.code)
                if key not in seen_warn:
                    seen_warn.add(key)
                    warnings.warn(VehicleWarning(
                        file, f"{label}: {key[0]}", msg.message, msg.code),
                        stacklevel=2)
    columns = {key: table[:, j].copy() for j, key in enumerate(names) if key != "t"}
    for key in AERO_KEYS:
        columns.setdefault(key, np.zeros(len(rows)))
    order = [*BOOSTER_KEYS, *AERO_KEYS,
             *(mode_key(k, i) for i in range(1, n + 1) for k in MODE_KEYS),
             *(k for k in SCHEDULE_KEYS if k in columns)]
    columns = {key: columns[key] for key in order}
    for a in columns.values():
        a.setflags(write=False)
    times = table[:, 0].copy()
    times.setflags(write=False)
    return Profile(name or Path(file).stem, source, file, times, columns, n)


def _parse_csv(text: str, file: str) -> Profile:
    meta = {"name": "", "source": ""}
    body = []
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("#"):
            key, sep, value = stripped[1:].partition("=")
            if sep and key.strip() in meta and not meta[key.strip()]:
                meta[key.strip()] = value.strip()
            continue
        if stripped:
            body.append(line)
    if not body:
        raise _err(file, "<csv>", "no header line (t, T, m, ...)")
    try:
        records = list(csv.reader(io.StringIO("\n".join(body))))
    except csv.Error as exc:
        raise _err(file, "<csv>", f"CSV syntax error: {exc}") from None
    names = [x.strip() for x in records[0]]
    rows = []
    for k, rec in enumerate(records[1:], start=1):
        if len(rec) != len(names):
            raise _err(file, f"row {k}", f"{len(rec)} values for {len(names)} "
                       "columns")
        rows.append(dict(zip(names, rec, strict=True)))
    return profile_from_rows(rows, names, file, meta["name"], meta["source"])


def _parse_toml(raw: bytes, file: str) -> Profile:
    data = loads(raw, file, ProfileError)
    for key in data:
        if key not in ("name", "source", "rows"):
            raise _err(file, key, f"unknown key {key!r}"
                       + _suggestion(str(key), ["name", "source", "rows"]))
    rows = data.get("rows")
    if not isinstance(rows, list) or not all(isinstance(r, dict) for r in rows):
        raise _err(file, "rows", "must be an array of tables ([[rows]])")
    if not rows:
        raise _err(file, "rows", "no rows")
    for key in ("name", "source"):
        if not isinstance(data.get(key, ""), str):
            raise _err(file, key, "must be a string")
    names = list(rows[0])
    if "t" in names:
        names.remove("t")
        names.insert(0, "t")
    for k, row in enumerate(rows, start=1):  # TOML numbers are numbers
        for key, value in row.items():
            if isinstance(value, str):
                raise _err(file, f"{_row_label(k, None)}: {key}",
                           f"expected a number, got {describe(value)} (write "
                           "numbers without quotes)")
    return profile_from_rows(rows, names, file, data.get("name", ""),
                             data.get("source", ""))


def load_profile(path: str | os.PathLike[str]) -> Profile:
    """Read and validate a profile file (``.csv`` or ``.toml``).

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    Profile

    Raises
    ------
    ProfileError
        Missing or unreadable file (``<file>``), bad syntax, bad contents.
    """
    file, raw = read_file(path, ProfileError)
    if file.lower().endswith(".toml"):
        return _parse_toml(raw, file)
    try:
        text = raw.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError as exc:
        raise _err(file, "<csv>", f"file is not valid UTF-8: {exc}") from None
    return _parse_csv(text, file)


def _parse_shipped(raw: bytes, ext: str, label: str) -> Profile:
    if ext == ".toml":
        return _parse_toml(raw, label)
    return _parse_csv(raw.decode("utf-8"), label)


_SHIPPED = ShippedKind(
    "profiles", "profile", "<built-in profile:{name}>",
    load=lambda path: load_profile(path), parse=_parse_shipped,
    error=ProfileError, exts=(".csv", ".toml"))
"""The shipped profiles (``booster_sym/data/profiles``)."""


def builtin_profile_names() -> list[str]:
    """Names of the profiles shipped in ``booster_sym/data/profiles``.

    Returns
    -------
    list of str
    """
    return _SHIPPED.names()


def find_profile(arg: str) -> Profile:
    """A profile file, or a shipped profile named ``arg`` (e.g. ``greensite``).

    Parameters
    ----------
    arg : str

    Returns
    -------
    Profile

    Raises
    ------
    ProfileError
        Neither a file nor a shipped name.
    """
    return _SHIPPED.find(arg)


# ----------------------------------------------------------------------
# Greensite's profile


def greensite_profile_text(times: Sequence[float] | None = None) -> str:
    """Greensite's flight as a profile CSV (vehicle and autopilot gain schedule).

    Each row is :func:`booster_sym.inputs.greensite.greensite_vehicle` at that time
    (numbers written with 17 significant digits, so a row reproduces it
    exactly), with ``S_oc = -K_theta`` of the autopilot (its ``SR_rd`` is the
    vehicle's, ``K_theta_dot/K_theta``). The bending filter's frequency also
    varies with time; it is not a profile column: the sweep builds ``c2`` per
    time from :func:`booster_sym.inputs.greensite.bending_filter` for the controller
    ``greensite`` (see :mod:`booster_sym.studies.sweep`).

    Parameters
    ----------
    times : sequence of float, optional
        Default every second, 0 ... 150 s.

    Returns
    -------
    str
    """
    from booster_sym.inputs.greensite import SOURCE, greensite_vehicle, load_autopilot

    times = list(range(0, 151)) if times is None else list(times)
    ap = load_autopilot()
    rows = []
    keys: list[str] | None = None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for t in times:
            v = greensite_vehicle(float(t)).values()
            if keys is None:
                keys = list(v)
            k = float(np.interp(t, ap["t"], ap["K_theta"]))
            rows.append([float(t)] + [v[key] for key in keys] + [-k])
    assert keys is not None
    header = [
        "# name = greensite",
        f"# source = Greensite's fictitious launch vehicle, 0-150 s: {SOURCE}; "
        "each row is booster_sym.inputs.greensite.greensite_vehicle(t) (its source "
        "names every assumption), S_oc = -K_theta of the baseline autopilot "
        "(SR_rd = K_theta_dot/K_theta is the vehicle's).",
        "# Generated by booster_sym.inputs.profile.write_greensite_profile; "
        "do not edit.",
        "# The bending filter's frequency (LP_omega) varies too: the sweep builds",
        "# c2 per time from booster_sym.inputs.greensite.bending_filter(t) for the",
        "# controller 'greensite'.",
    ]
    lines = header + [",".join(["t", *keys, "S_oc"])]
    lines += [",".join(repr(float(x)) for x in row) for row in rows]
    return "\n".join(lines) + "\n"


def write_greensite_profile(path: str | os.PathLike[str] | None = None) -> Path:
    """Write the shipped ``greensite.csv`` profile (:func:`greensite_profile_text`).

    Parameters
    ----------
    path : str or path-like, optional
        Default the package's ``data/profiles/greensite.csv``.

    Returns
    -------
    Path
    """
    from booster_sym._base.io import atomic_write_text

    target = Path(path) if path is not None else (
        Path(__file__).resolve().parents[1] / "data" / "profiles" / "greensite.csv")
    target.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(target, greensite_profile_text())
    return target


if __name__ == "__main__":  # pragma: no cover
    print(write_greensite_profile())
