"""The disk cache of compiled models.

A compiled model is the Python source that :mod:`booster_sym.symbolic.derivation`
generates from the symbolic results (plain arithmetic, no sympy), stored as
one file per entry under the platform cache directory
(``platformdirs.user_cache_dir("booster-sym")``, or ``$XDG_CACHE_HOME/booster-sym``),
overridden by the environment variable ``BOOSTER_SYM_CACHE``.

Each entry is keyed by what it was derived from (kind, number of modes, form,
assumptions, input, output) and by a hash of the engine's symbolic source
files and the sympy version, so a change to the derivation never reuses an
old entry. Every file starts with a header line holding the SHA-256 of the
rest; an entry whose checksum or key does not match (truncated, edited,
stale) is rebuilt, never trusted. Entries are written to a temporary file
and renamed, so concurrent processes filling the same entry cannot leave a
corrupt one.

Nothing here imports sympy or numpy.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

__all__ = ["cache_dir", "engine_hash", "load_source", "store_source", "clear",
           "info", "CacheInfo", "CACHE_ENV"]

CACHE_ENV = "BOOSTER_SYM_CACHE"
"""Environment variable naming the cache directory (overrides the default)."""

_ENGINE_FILES = ("symbolic/symbols.py", "symbolic/equations.py",
                 "symbolic/assumptions.py", "symbolic/eliminate.py",
                 "symbolic/relating.py", "symbolic/derivation.py", "numeric/cache.py")
"""Source files whose content decides what a compiled model holds."""

_HEADER = "# booster-sym compiled model; sha256 "
_SUFFIX = ".py"


def cache_dir() -> Path:
    """The cache directory (not created here).

    Returns
    -------
    pathlib.Path
        ``$BOOSTER_SYM_CACHE`` if set, else ``$XDG_CACHE_HOME/booster-sym``
        if set, else the platform's user cache directory for booster-sym.
    """
    env = os.environ.get(CACHE_ENV)
    if env:
        return Path(env).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg:
        return Path(xdg).expanduser() / "booster-sym"
    try:
        import platformdirs
    except ImportError:  # pragma: no cover - platformdirs is a dependency
        return Path.home() / ".cache" / "booster-sym"
    return Path(platformdirs.user_cache_dir("booster-sym", appauthor=False))


_ENGINE_HASH: list[str] = []


def engine_hash() -> str:
    """SHA-256 (16 hex digits) of the engine's symbolic sources and sympy's version.

    Returns
    -------
    str
        Changes whenever a file that decides a derivation changes.
    """
    if _ENGINE_HASH:
        return _ENGINE_HASH[0]
    h = hashlib.sha256()
    here = Path(__file__).resolve().parents[1]
    for name in _ENGINE_FILES:
        h.update(name.encode())
        h.update((here / name).read_bytes())
    try:
        h.update(metadata.version("sympy").encode())
    except metadata.PackageNotFoundError:  # pragma: no cover
        pass
    _ENGINE_HASH.append(h.hexdigest()[:16])
    return _ENGINE_HASH[0]


def _path(key: str) -> Path:
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in key)
    return cache_dir() / f"{safe}-{engine_hash()}{_SUFFIX}"


def _checked(text: str, key: str) -> str | None:
    first, _, body = text.partition("\n")
    if not first.startswith(_HEADER):
        return None
    digest = first[len(_HEADER):].strip()
    if hashlib.sha256(body.encode("utf-8")).hexdigest() != digest:
        return None
    if f"# key: {key}\n" not in body.split("\n\n", 1)[0] + "\n":
        return None
    return body


def load_source(key: str, build: Callable[[], str]) -> tuple[str, bool]:
    """The cached source of ``key``, building and storing it where needed.

    Parameters
    ----------
    key : str
        What the entry was derived from, e.g. ``"fig2-exact"``.
    build : callable
        Returns the source (without header) when the entry is missing,
        corrupt or stale. It is called at most once.

    Returns
    -------
    source : str
        The entry's source (its first line is ``# key: <key>``).
    hit : bool
        Whether it came from the cache.
    """
    path = _path(key)
    try:
        body = _checked(path.read_text("utf-8"), key)
    except (OSError, UnicodeDecodeError):
        body = None
    if body is not None:
        return body, True
    body = f"# key: {key}\n# engine: {engine_hash()}\n\n" + build()
    if store_source(path, body):
        _prune(path)
    return body, False


def _prune(current: Path) -> None:
    """Remove the entries of the same key built by other engine versions."""
    stem = current.name[: -len(_SUFFIX) - len(engine_hash()) - 1]
    try:
        for other in current.parent.glob(f"{stem}-*{_SUFFIX}"):
            rest = other.name[len(stem) + 1: -len(_SUFFIX)]
            if other != current and len(rest) == 16 and rest.isalnum():
                other.unlink(missing_ok=True)
    except OSError:
        pass


def store_source(path: Path, body: str) -> bool:
    """Write one entry atomically (temp file, then rename).

    Parameters
    ----------
    path : pathlib.Path
        Target file.
    body : str
        Source without the checksum header.

    Returns
    -------
    bool
        False where the cache directory cannot be written (the model is then
        used from memory; nothing is left half-written).
    """
    from booster_sym._base.io import atomic_write_text

    text = f"{_HEADER}{hashlib.sha256(body.encode('utf-8')).hexdigest()}\n{body}"
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path, text)
    except OSError:
        return False
    return True


@dataclass(frozen=True)
class CacheInfo:
    """What the cache holds.

    Attributes
    ----------
    directory : pathlib.Path
        The cache directory (:func:`cache_dir`).
    engine : str
        The current engine hash; entries of other hashes are stale.
    entries : tuple of (str, int, bool)
        ``(file name, size in bytes, current)`` per entry.
    """

    directory: Path
    engine: str
    entries: tuple[tuple[str, int, bool], ...]

    @property
    def total_bytes(self) -> int:
        """Size of all entries."""
        return sum(size for _, size, _ in self.entries)

    def as_text(self) -> str:
        """Readable summary, one line per entry.

        Returns
        -------
        str
            The cache directory, the engine hash and the entry count and
            total size, then each entry's file name and size in bytes, marked
            ``(stale)`` when it was built under another engine hash.
        """
        lines = [f"cache directory: {self.directory}",
                 f"engine hash:     {self.engine}",
                 f"entries:         {len(self.entries)} "
                 f"({self.total_bytes / 1024:.1f} KiB)"]
        for name, size, current in self.entries:
            lines.append(f"  {name}  {size} B{'' if current else '  (stale)'}")
        return "\n".join(lines)


def _entries() -> list[Path]:
    d = cache_dir()
    if not d.is_dir():
        return []
    return sorted(p for p in d.iterdir()
                  if p.suffix == _SUFFIX and p.is_file())


def info() -> CacheInfo:
    """Describe the cache directory and its entries.

    Returns
    -------
    CacheInfo
    """
    eng = engine_hash()
    rows = tuple((p.name, p.stat().st_size, p.stem.endswith(eng))
                 for p in _entries())
    return CacheInfo(cache_dir(), eng, rows)


def clear() -> int:
    """Remove every entry (and stray temporary files) of the cache.

    Returns
    -------
    int
        Number of files removed.
    """
    d = cache_dir()
    if not d.is_dir():
        return 0
    removed = 0
    for p in d.iterdir():
        if p.is_file() and (p.suffix == _SUFFIX or p.name.endswith(".tmp")):
            p.unlink()
            removed += 1
    return removed
