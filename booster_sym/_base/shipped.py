"""The files shipped in ``booster_sym/data/<kind>/``: names, bytes, name-or-path.

Vehicles, controllers, profiles and dispersions are looked up alike: an
argument that exists as a file, contains a path separator or ends in one of
the kind's extensions is a path; otherwise a shipped name.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from importlib import resources
from typing import Any

__all__ = ["is_path", "shipped_bytes", "shipped_dir", "shipped_names"]


def shipped_dir(kind: str) -> Any:
    """The package directory of a kind (``"vehicles"``, ``"controllers"``, ...).

    Parameters
    ----------
    kind : str

    Returns
    -------
    importlib.resources.abc.Traversable
    """
    return resources.files("booster_sym").joinpath("data", kind)


def shipped_names(kind: str, exts: Sequence[str] = (".toml",)) -> list[str]:
    """The sorted file stems of a kind's shipped files.

    Parameters
    ----------
    kind : str
    exts : sequence of str
        The extensions that count.

    Returns
    -------
    list of str
    """
    d = shipped_dir(kind)
    if not d.is_dir():
        return []
    return sorted({e.name.rsplit(".", 1)[0] for e in d.iterdir()
                   if e.is_file() and e.name.endswith(tuple(exts))})


def shipped_bytes(kind: str, name: str, exts: Sequence[str] = (".toml",)
                  ) -> tuple[str, bytes] | None:
    """``(extension, content)`` of a shipped file, or ``None``.

    Parameters
    ----------
    kind, name : str
    exts : sequence of str
        Tried in order.

    Returns
    -------
    tuple or None
    """
    for ext in exts:
        entry = shipped_dir(kind).joinpath(name + ext)
        if entry.is_file():
            return ext, entry.read_bytes()
    return None


def is_path(arg: str, exts: Sequence[str] = (".toml",)) -> bool:
    """Whether ``arg`` is meant as a file path rather than a shipped name.

    Parameters
    ----------
    arg : str
    exts : sequence of str

    Returns
    -------
    bool
    """
    return os.path.exists(arg) or os.sep in arg or arg.endswith(tuple(exts))
