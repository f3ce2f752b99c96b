"""Old module paths that keep working: scipy-style forwarding shims.

Before the package was cut into subpackages (``booster_sym.vehicle`` is now
:mod:`booster_sym.inputs.vehicle`, and so on) the README documented the flat
module paths. Each such path is a file of a few lines that forwards every name
to the module's new home, with a :class:`DeprecationWarning` naming it.
"""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable
from typing import Any

__all__ = ["forward"]


def forward(old: str, new: str) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of a shim module.

    Parameters
    ----------
    old : str
        The deprecated module path (the shim's ``__name__``).
    new : str
        The module that now holds the names.

    Returns
    -------
    tuple of callable
        ``(__getattr__, __dir__)`` for the shim's namespace: every public name
        of ``new`` is forwarded, with a :class:`DeprecationWarning` saying where
        it lives now.
    """

    def __getattr__(name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(f"module {old!r} has no attribute {name!r}")
        module = importlib.import_module(new)
        try:
            value = getattr(module, name)
        except AttributeError:
            raise AttributeError(f"module {old!r} has no attribute {name!r}") from None
        warnings.warn(f"{old}.{name} has moved: import it from {new} "
                      f"({old} is deprecated)", DeprecationWarning, stacklevel=2)
        return value

    def __dir__() -> list[str]:
        return sorted(dir(importlib.import_module(new)))

    return __getattr__, __dir__
