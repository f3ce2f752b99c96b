"""The one door of every input file: reading, TOML, numbers, the one-line error.

Vehicle, controller, dispersion, profile and mode-shape inputs are read and
checked by these functions, each failure an :class:`InputError` (or the
kind's subclass: :class:`~booster_sym.inputs.vehicle.VehicleError`,
``ControllerError``, ...) whose ``str`` is one line,
``"{file}: {field}: {message}"``; the command line turns it into exit code 2.
"""

from __future__ import annotations

import math
import os
import tomllib
from typing import Any

from booster_sym._base.text import one_line

__all__ = ["InputError", "OptionError", "describe", "number", "numbers", "loads",
           "read_file"]


class InputError(ValueError):
    """An input file or dictionary that cannot be used.

    Parameters
    ----------
    file : str
        The file (or ``"<built-in:NAME>"``, or a label) the data came from.
    field : str
        Dotted path of the offending entry, with 1-based mode numbers
        (``"modes[2].omega"``), or ``"<file>"``, ``"<toml>"``, ``"<root>"``.
    message : str
        What is wrong, in one line.

    Notes
    -----
    ``str(err)`` is always one line: ``"{file}: {field}: {message}"``.
    """

    def __init__(self, file: str, field: str, message: str) -> None:
        super().__init__(str(file), str(field), str(message))
        self.file = str(file)
        self.field = str(field)
        self.message = str(message)

    def __str__(self) -> str:
        """Return ``"{file}: {field}: {message}"`` on one line."""
        return one_line(f"{self.file}: {self.field}: {self.message}")


class OptionError(InputError):
    """A command-line option that cannot be used.

    Parameters
    ----------
    option : str
        The option (``"--step"``), named in the message.
    message : str
        What is wrong, in one line.

    Notes
    -----
    ``str(err)`` is ``"{option}: {message}"`` on one line.
    """

    def __init__(self, option: str, message: str) -> None:
        super().__init__(option, option, message)

    def __reduce__(self):
        return (type(self), (self.field, self.message))

    def __str__(self) -> str:
        """Return ``"{option}: {message}"`` on one line."""
        return one_line(f"{self.field}: {self.message}")


def describe(value: Any) -> str:
    """Short type-and-value description of a rejected TOML value.

    Parameters
    ----------
    value : object

    Returns
    -------
    str
        ``"string '1.2e5'"``, ``"array [1, 2]"`` (at most 40 characters of it).
    """
    kinds = {
        bool: "boolean",
        str: "string",
        list: "array",
        dict: "table",
    }
    kind = next(
        (name for typ, name in kinds.items() if isinstance(value, typ)),
        type(value).__name__,
    )
    text = repr(value)
    if len(text) > 40:
        text = text[:37] + "..."
    return f"{kind} {text}"


def number(file: str, where: str, value: Any, sign: str = "any",
           error: type[InputError] = InputError) -> float:
    """One numeric entry of an input file, checked, as a float.

    Parameters
    ----------
    file, where : str
        Named in the error (the file and the field's dotted path).
    value : object
        The parsed value: an int or a float (not a bool, not a string).
    sign : {"any", "positive", "nonnegative", "nonzero"}
        What the field's sign must be.
    error : type
        The error raised (:class:`InputError` or a subclass).

    Returns
    -------
    float

    Raises
    ------
    InputError
        Not a number (a string is told to lose its quotes), too large for a
        float, not finite, or of the wrong sign.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        hint = " (write numbers without quotes)" if isinstance(value, str) else ""
        raise error(file, where, f"expected a number, got {describe(value)}{hint}")
    try:
        number = float(value)
    except OverflowError:
        raise error(file, where, "number is too large for a float") from None
    if not math.isfinite(number):
        raise error(file, where, f"must be finite, got {number!r}")
    if sign == "positive" and not number > 0.0:
        raise error(file, where, f"must be > 0, got {number!r}")
    if sign == "nonnegative" and not number >= 0.0:
        raise error(file, where, f"must be >= 0, got {number!r}")
    if sign == "nonzero" and number == 0.0:
        raise error(file, where, "must be non-zero")
    return number


def loads(text_bytes: bytes, file: str, error: type[InputError] = InputError
          ) -> dict[str, Any]:
    """Decode and parse TOML; every failure is ``error`` with field ``<toml>``.

    Parameters
    ----------
    text_bytes : bytes
        The file's content (UTF-8, a byte-order mark allowed).
    file : str
        Named in the error.
    error : type
        The error raised.

    Returns
    -------
    dict
    """
    try:
        text = text_bytes.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(file, "<toml>", f"file is not valid UTF-8: {exc}") from None
    text = text.removeprefix("\ufeff")  # a UTF-8 byte-order mark, as editors write
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(file, "<toml>", f"TOML syntax error: {exc}") from None
    except RecursionError:
        raise error(file, "<toml>", "TOML nesting is too deep") from None
    except ValueError as exc:  # e.g. integers longer than Python's digit limit
        raise error(file, "<toml>", f"cannot parse TOML: {exc}") from None


def read_file(path: str | os.PathLike[str],
              error: type[InputError] = InputError) -> tuple[str, bytes]:
    """``(file name, its bytes)``; every failure is ``error`` with field ``<file>``.

    Vehicle, controller, dispersion and profile files are read alike.

    Parameters
    ----------
    path : str or path-like
    error : type
        The error raised.

    Returns
    -------
    tuple of (str, bytes)
    """
    file = os.fspath(path)
    file = file if isinstance(file, str) else os.fsdecode(file)
    try:
        with open(file, "rb") as handle:
            return file, handle.read()
    except FileNotFoundError:
        raise error(file, "<file>", "file not found") from None
    except IsADirectoryError:
        raise error(file, "<file>", "is a directory, not a file") from None
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise error(file, "<file>", f"cannot read file: {reason}") from None
    except ValueError as exc:  # e.g. embedded NUL byte in the path
        raise error(file, "<file>", f"cannot open file: {exc}") from None


def numbers(file: str, where: str, value: Any, at_least: int = 2,
            error: type[InputError] = InputError) -> list[float]:
    """An array of finite numbers (a mode-shape table's column).

    Parameters
    ----------
    file, where : str
        Named in the error; an entry is named ``where[k]`` (1-based).
    value : object
        The parsed array.
    at_least : int
        Its least length.
    error : type
        The error raised.

    Returns
    -------
    list of float
    """
    if not isinstance(value, list) or len(value) < at_least:
        raise error(file, where, f"must be an array of at least {at_least} numbers")
    return [number(file, f"{where}[{k}]", x, error=error)
            for k, x in enumerate(value, start=1)]
