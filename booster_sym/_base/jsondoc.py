"""Strict JSON: the one guard and the small converters every document uses.

Every JSON document booster-sym writes is strict JSON: a quantity that does
not exist is ``null``, never ``NaN`` or ``Infinity``, and complex numbers are
``[re, im]`` pairs. :func:`strict_json` is the guarantee behind every one.

One style, two levels: a result object of one quantity serializes itself
(``ModeVerdict.to_json()``, ``Event.to_json()``, ``SingularityPhase.to_json()``);
a command's whole document is a pure function of the stage that computed it,
named ``<command>_json`` (``analyze_json``, ``loop_json``, ``sweep_json``,
``montecarlo_json``), composed of those objects and of these converters.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

__all__ = ["finite_or_none", "pair", "finite_pair", "pairs", "strict_json"]


def finite_or_none(x: Any) -> float | None:
    """``float(x)`` where it is a finite number, else None (JSON ``null``).

    Parameters
    ----------
    x : float, int or None

    Returns
    -------
    float or None
    """
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def pair(z: complex) -> list[float]:
    """``[re, im]`` of a complex number, as floats.

    Parameters
    ----------
    z : complex

    Returns
    -------
    list of float
    """
    return [float(z.real), float(z.imag)]


def finite_pair(z: complex) -> list[float | None]:
    """``[re, im]`` with a part that is not finite as None.

    Parameters
    ----------
    z : complex

    Returns
    -------
    list of float or None
    """
    return [finite_or_none(z.real), finite_or_none(z.imag)]


def pairs(values: Iterable[complex]) -> list[list[float]]:
    """``[re, im]`` of each value.

    Parameters
    ----------
    values : iterable of complex

    Returns
    -------
    list of list of float
    """
    return [pair(complex(z)) for z in values]


def strict_json(doc: Any, warnings: list[str] | None = None, path: str = "") -> Any:
    """A copy of ``doc`` with every non-finite float replaced by None.

    The engine's documents name the quantities that do not exist themselves;
    this is the guarantee behind them: any other ``nan`` or ``inf`` becomes
    ``null`` too and is named in ``warnings`` (``"steps[0].k: not a finite
    number (nan): null"``).

    Parameters
    ----------
    doc : dict, list or scalar
        A JSON-ready document (numpy scalars are converted).
    warnings : list of str, optional
        Where to name the replaced values (default: ``doc["warnings"]`` if
        ``doc`` is a dict with such a list, else a new list added there).
    path : str
        The location of ``doc`` in the whole document (for the names).

    Returns
    -------
    object
        The strict copy (a dict gets its ``warnings`` list where a value was
        replaced).
    """
    top = warnings is None and isinstance(doc, dict)
    if top:
        warnings = list(doc.get("warnings", []))
    notes = [] if warnings is None else warnings

    def walk(x: Any, where: str) -> Any:
        if isinstance(x, dict):
            return {k: walk(v, f"{where}.{k}" if where else str(k))
                    for k, v in x.items()}
        if isinstance(x, (list, tuple)):
            return [walk(v, f"{where}[{i}]") for i, v in enumerate(x)]
        if isinstance(x, bool) or x is None or isinstance(x, (str, int)):
            return x
        if hasattr(x, "item") and not isinstance(x, float):  # numpy scalar
            x = x.item()
            if isinstance(x, (bool, int, str)):
                return x
        if isinstance(x, complex):
            return walk([x.real, x.imag], where)
        x = float(x)
        if math.isfinite(x):
            return x
        note = f"{where}: not a finite number ({x!r}): null"
        if note not in notes:
            notes.append(note)
        return None

    out = walk(doc, path)
    if top and (notes or "warnings" in doc):
        out["warnings"] = notes
    return out
