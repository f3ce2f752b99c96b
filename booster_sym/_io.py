"""Atomic file output: nothing half-written is ever left behind."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["atomic_write", "atomic_write_text"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(path: str | os.PathLike, write: Callable[[str], object]) -> Path:
    """Call ``write(tmp_name)`` on a temporary file beside ``path``, then rename.

    The file gets the permissions a plain ``open(path, "w")`` would give. On
    any error the temporary file is removed and ``path`` is untouched.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write; its directory must exist.
    write : callable
        ``write(tmp_name)`` writes the whole content to the file named
        ``tmp_name`` (a string); its return value is ignored.

    Returns
    -------
    pathlib.Path
        ``path``, once it holds the new content.
    """
    target = Path(path)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                               suffix=target.suffix or ".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return target


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write; its directory must exist.
    text : str
        The whole new content.

    Returns
    -------
    pathlib.Path
        ``path``, once it holds ``text``.
    """
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text, "utf-8"))
