"""Atomic file output: nothing half-written is ever left behind."""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["atomic_write", "atomic_write_table", "atomic_write_text", "have_pyarrow"]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _mode_of(target: Path) -> int:
    """The permissions ``open(target, "w")`` would leave the file with.

    An existing regular file keeps its permissions; a new one gets
    ``0o666`` less the umask.
    """
    try:
        st = os.stat(target)
    except OSError:
        return 0o666 & ~_umask()
    if stat.S_ISREG(st.st_mode):
        return stat.S_IMODE(st.st_mode)
    return 0o666 & ~_umask()


def _naming(err: OSError, target: str, tmp: str | None) -> OSError:
    """``err`` with the user's path ``target`` in place of the temporary name.

    An error creating the temporary file, or about it, or about ``target``
    itself is renamed; an error naming some other file (one the writer
    read), or one without an error number (raised by the writer with just a
    message), is returned as it is.
    """
    ours = (tmp is None or err.filename is None
            or os.fspath(err.filename) in (tmp, target, os.path.abspath(target)))
    if not ours or err.errno is None:  # not about us, or not an OS error code
        return err
    # a new error of the same class (OSError maps errno to it), one file name
    return OSError(err.errno, err.strerror, target).with_traceback(err.__traceback__)


def atomic_write(path: str | os.PathLike, write: Callable[[str], object]) -> Path:
    """Call ``write(tmp_name)`` on a temporary file beside ``path``, then rename.

    The file gets the permissions a plain ``open(path, "w")`` would give (a
    new file ``0o666`` less the umask, a replaced file its old permissions).
    On any error the temporary file is removed and ``path`` is untouched.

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

    Raises
    ------
    OSError
        If the file cannot be written (its directory missing, not a
        directory, read-only, the disk full ...): the error of the failed
        step, with ``filename`` the user's ``path`` (never the temporary
        name), so that ``f"{err.filename}: {err.strerror}"`` is the message.
    """
    target = Path(path)
    shown = os.fspath(path)
    tmp: str | None = None
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                                   suffix=target.suffix or ".tmp")
        os.close(fd)
        write(tmp)
        os.chmod(tmp, _mode_of(target))
        os.replace(tmp, target)
    except OSError as err:
        raise _naming(err, shown, tmp) from None
    finally:
        if tmp is not None and os.path.lexists(tmp):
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

    Raises
    ------
    OSError
        As :func:`atomic_write`, naming ``path``.
    """
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text, "utf-8"))


def have_pyarrow() -> bool:
    """Whether pyarrow is importable (Parquet output).

    Returns
    -------
    bool
    """
    import importlib.util

    return importlib.util.find_spec("pyarrow") is not None


def atomic_write_table(stem: str | os.PathLike, columns: dict,
                       parquet: bool | None = None) -> Path:
    """Write named columns as ``stem.parquet`` (pyarrow) or ``stem.csv``, atomically.

    Parameters
    ----------
    stem : str or os.PathLike
        The path without its suffix.
    columns : dict of str to array_like
        Equal-length columns (numbers or booleans; ``nan`` is an empty CSV
        cell and a Parquet null).
    parquet : bool, optional
        Default: where pyarrow is installed.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import numpy as np

    parquet = have_pyarrow() if parquet is None else parquet
    cols = {k: np.asarray(v) for k, v in columns.items()}
    if parquet:
        import pyarrow as pa
        import pyarrow.parquet as pq

        arrays = {}
        for k, v in cols.items():
            if v.dtype.kind == "f":
                arrays[k] = pa.array(v, mask=~np.isfinite(v))
            else:
                arrays[k] = pa.array(v)
        table = pa.table(arrays)
        return atomic_write(Path(f"{os.fspath(stem)}.parquet"),
                            lambda tmp: pq.write_table(table, tmp))
    names = list(cols)
    n = len(next(iter(cols.values()))) if cols else 0

    def cell(v) -> str:
        if isinstance(v, (bool, np.bool_)):
            return "true" if v else "false"
        if isinstance(v, (float, np.floating)):
            return repr(float(v)) if np.isfinite(v) else ""
        return str(v)

    lines = [",".join(names)]
    lines += [",".join(cell(cols[k][i]) for k in names) for i in range(n)]
    return atomic_write_text(Path(f"{os.fspath(stem)}.csv"), "\n".join(lines) + "\n")
