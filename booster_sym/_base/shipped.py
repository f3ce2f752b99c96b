"""The files shipped in ``booster_sym/data/<kind>/``: names, bytes, name-or-path.

Vehicles, controllers, profiles and dispersions are looked up alike: an
argument that exists as a file, contains a path separator or ends in one of
the kind's extensions is a path; otherwise a shipped name.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from importlib import resources
from typing import Any

__all__ = ["is_path", "shipped_bytes", "shipped_dir", "shipped_names", "ShippedKind"]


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


@dataclass(frozen=True)
class ShippedKind:
    """One kind of shipped file and how a name or a path becomes one of them.

    Vehicles, controllers, dispersions and profiles are found alike
    (:meth:`find`): an argument that is a path (:func:`is_path`) is loaded as
    a file; otherwise a shipped name is parsed from the package's data; else
    the error lists the shipped names.

    Parameters
    ----------
    folder : str
        The folder under ``booster_sym/data`` (``"controllers"``).
    what : str
        The kind in words, singular (``"controller"``), for the messages.
    label : str
        The file name a shipped one is known by, with ``{name}``
        (``"<built-in controller:{name}>"``).
    load : callable
        ``load(path)``: a file of this kind.
    parse : callable
        ``parse(raw, ext, label)``: a shipped file's bytes.
    error : callable
        ``error(file, field, message)``: the exception to raise.
    exts : tuple of str
        The file suffixes of the kind.
    """

    folder: str
    what: str
    label: str
    load: Callable[[str], Any]
    parse: Callable[[bytes, str, str], Any]
    error: Callable[[str, str, str], Exception]
    exts: tuple[str, ...] = (".toml",)

    def names(self) -> list[str]:
        """The shipped names, sorted.

        Returns
        -------
        list of str
        """
        return shipped_names(self.folder, self.exts)

    def builtin(self, name: str) -> Any:
        """The shipped file ``name``, parsed.

        Parameters
        ----------
        name : str

        Returns
        -------
        object

        Raises
        ------
        Exception
            ``error(label, "<name>", ...)``, naming the closest shipped name.
        """
        from booster_sym._base.text import suggestion

        names = self.names()
        if name not in names:
            raise self.error(self.label.format(name=name), "<name>",
                             f"no built-in {self.what} {name!r}"
                             + suggestion(str(name), names, "available"))
        return self._shipped(name)

    def _shipped(self, name: str) -> Any:
        """The shipped file ``name`` (one of :meth:`names`), parsed."""
        ext, raw = shipped_bytes(self.folder, name, self.exts)
        return self.parse(raw, ext, self.label.format(name=name))

    def find(self, arg: str) -> Any:
        """A file of the kind, or the shipped one named ``arg``.

        Parameters
        ----------
        arg : str
            A path; where no such file exists and ``arg`` names a shipped
            file, that one.

        Returns
        -------
        object

        Raises
        ------
        Exception
            ``error(arg, "<file>", "file not found (built-in ...: ...)")``.
        """
        if is_path(arg, self.exts):
            return self.load(arg)
        names = self.names()
        if arg in names:
            return self._shipped(arg)
        raise self.error(arg, "<file>", f"file not found (built-in {self.what}s: "
                         + ", ".join(names) + ")")
