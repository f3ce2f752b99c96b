"""Compiling a ``.tex`` file to PDF with an installed TeX engine (no sympy).

:func:`compile_pdf` runs the engine; a failed run raises :class:`TexError`
naming TeX's own first error line (``! ...``) and its ``l.NN`` context.
:func:`text_plan` decides how plain text (a vehicle's name, its source)
is typeset: pure ASCII for pdflatex (:func:`~booster_sym.output.latex.escape_text`),
or, for characters that only a Unicode engine can set (Cyrillic, emoji ...),
lualatex with fontspec and fallback fonts, when a trial run shows that this
engine sets exactly those characters.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from booster_sym.output.latex.layout import escape_text, lossy_chars, printable

__all__ = ["ENGINES", "compile_pdf", "first_tex_error", "TexError", "TextPlan",
           "text_plan"]


ENGINES: tuple[str, ...] = ("pdflatex", "lualatex")
"""TeX engines tried by :func:`compile_pdf`, in order."""

_TEX_ENV = {"max_print_line": "10000", "error_line": "254", "half_error_line": "238"}
"""kpathsea settings for the run: log lines unwrapped, long error contexts."""


class TexError(RuntimeError):
    """A TeX run that failed, with TeX's own account of why.

    The message is one line: the engine, its exit status, the first TeX
    error (the log's first line starting with ``!``, continuation lines
    joined), the ``l.NN`` line where it happened, and where the log is.

    Parameters
    ----------
    engine : str
        The engine's name (``"pdflatex"``).
    returncode : int or None
        Its exit status (None: it timed out, or wrote no PDF).
    error : str
        TeX's error line, or what else went wrong.
    context : str
        The ``l.NN ...`` line of the error ("" if the log has none).
    log : Path or None
        The log file, where one exists.
    tex : Path or None
        The ``.tex`` file compiled.
    """

    def __init__(self, engine: str, returncode: int | None, error: str,
                 context: str = "", log: Path | None = None,
                 tex: Path | None = None):
        self.engine, self.returncode = engine, returncode
        self.error, self.context = printable(error), printable(context)
        self.log, self.tex = log, tex
        super().__init__(self._message())

    def _message(self) -> str:
        status = "" if self.returncode is None else f" (exit {self.returncode})"
        where = f" (log: {self.log})" if self.log is not None else ""
        context = f" at {self.context}" if self.context else ""
        return f"{self.engine} failed{status}: {self.error}{context}{where}"

    def moved(self, log: Path | None) -> TexError:
        """The same error, its log now at ``log``.

        Parameters
        ----------
        log : Path or None
            Where the log was kept (None: not kept).

        Returns
        -------
        TexError
            A new error; the message names ``log``.
        """
        return TexError(self.engine, self.returncode, self.error, self.context,
                        log, self.tex)


def first_tex_error(log: str) -> tuple[str, str]:
    """TeX's first error in a log: the ``!`` line and its ``l.NN`` line.

    Parameters
    ----------
    log : str
        The text of a TeX log (or of the engine's terminal output).

    Returns
    -------
    error : str
        The first line starting with ``!``, with its continuation lines
        (the indented lines of a LaTeX message, or a line wrapped at 79
        characters) joined; the last non-empty line if there is none.
    context : str
        The first ``l.NN ...`` line after it, stripped; "" if none.
    """
    lines = log.splitlines()
    start = next((k for k, line in enumerate(lines) if line.startswith("!")), None)
    if start is None:
        rest = [line.strip() for line in lines if line.strip()]
        return (rest[-1] if rest else "no log"), ""
    error = lines[start].rstrip()
    k = start + 1
    while k < len(lines) and lines[k].strip():
        line = lines[k]
        wrapped = len(lines[k - 1].encode("utf-8", "replace")) >= 79
        if wrapped and not line[:1].isspace():
            error += line.rstrip()  # wrapped at max_print_line
        elif line[:1].isspace() and not re.match(r"\s*l\.\d+", line):
            error += " " + line.strip()
        else:
            break
        k += 1
    context = next((line.strip() for line in lines[start + 1:start + 40]
                    if re.match(r"l\.\d+ ", line)), "")
    return re.sub(r"\s+", " ", error), context


def compile_pdf(tex_path: str | os.PathLike[str], *, runs: int = 2,
                timeout: float = 300.0,
                engines: Sequence[str] | None = None) -> Path | None:
    """Compile a ``.tex`` file with pdflatex (or lualatex) if one is installed.

    Runs the engine ``runs`` times with ``-interaction=nonstopmode
    -halt-on-error`` in the file's folder; the log (``<name>.log``) stays
    beside the ``.tex`` file.

    Parameters
    ----------
    tex_path : path-like
        The ``.tex`` file.
    runs : int
        Number of passes (two resolve the footnote and tag references).
    timeout : float
        Seconds allowed for each pass.
    engines : sequence of str, optional
        The engines to try, the first one on ``PATH`` is used (default
        :data:`ENGINES`).

    Returns
    -------
    pathlib.Path or None
        The PDF, or ``None`` when no TeX engine is on ``PATH``.

    Raises
    ------
    TexError
        If a pass fails (a :class:`RuntimeError`); the one-line message holds
        TeX's first error line and its ``l.NN`` context, and names the log.
    """
    exe = next((w for w in map(shutil.which, engines or ENGINES) if w), None)
    if exe is None:
        return None
    name = Path(exe).name
    path = Path(tex_path).resolve()
    log = path.with_suffix(".log")
    cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", path.name]
    env = {**os.environ, **_TEX_ENV}
    for _ in range(max(1, runs)):
        try:
            res = subprocess.run(cmd, cwd=path.parent, capture_output=True,
                                 text=True, errors="replace", timeout=timeout,
                                 stdin=subprocess.DEVNULL, env=env)
        except subprocess.TimeoutExpired as exc:
            raise TexError(name, None, f"timed out after {timeout:g} s",
                           log=log if log.exists() else None, tex=path) from exc
        if res.returncode != 0:
            text = (log.read_text("utf-8", errors="replace") if log.exists()
                    else res.stdout + res.stderr)
            error, context = first_tex_error(text)
            raise TexError(name, res.returncode, error, context,
                           log if log.exists() else None, path)
    pdf = path.with_suffix(".pdf")
    if not pdf.exists():
        raise TexError(name, None, "no PDF written", log=log if log.exists()
                       else None, tex=path)
    return pdf


@dataclass(frozen=True)
class TextPlan:
    r"""How a document's plain text is typeset, and by which engine.

    Attributes
    ----------
    engines : tuple of str
        The engines :func:`compile_pdf` may use for the document.
    preamble : tuple of str
        Lines to add after ``\documentclass`` (none for pdflatex).
    keep : frozenset of str
        Non-ASCII characters typeset as they are (only with lualatex).
    lossy : frozenset of str
        Characters the PDF shows only in an ASCII spelling (transliterated,
        or ``[U+XXXX]``).
    """

    engines: tuple[str, ...] = ENGINES
    preamble: tuple[str, ...] = ()
    keep: frozenset[str] = field(default_factory=frozenset)
    lossy: frozenset[str] = field(default_factory=frozenset)

    def escape(self, text: str) -> str:
        """``text`` as LaTeX for this plan (:func:`escape_text` with ``keep``).

        Parameters
        ----------
        text : str
            Plain text.

        Returns
        -------
        str
            LaTeX text mode source.
        """
        return escape_text(text, self.keep)


_FALLBACK = "boostersymfallback"
_SAFE_PATH = re.compile(r"[A-Za-z0-9/._+-]+\Z")


def _charset(ranges: str) -> list[tuple[int, int]]:
    """The code point ranges of a fontconfig charset text (``"20-7e a0-17f"``)."""
    out = []
    for part in ranges.split():
        lo, _, hi = part.partition("-")
        try:
            out.append((int(lo, 16), int(hi or lo, 16)))
        except ValueError:
            continue
    return out


def _fonts_for(chars: Iterable[str], limit: int = 6) -> list[str]:
    """Font files (fontconfig) that together cover most of ``chars``.

    Upright outline fonts only (no colour bitmaps), plain serif ones
    preferred; chosen greedily, each covering the most characters still
    uncovered.
    """
    fc = shutil.which("fc-list")
    if fc is None:
        return []
    try:
        res = subprocess.run([fc, "--format", "%{file}|%{family}|%{charset}\n"],
                             capture_output=True, text=True, timeout=60,
                             errors="replace", stdin=subprocess.DEVNULL)
    except (OSError, subprocess.SubprocessError):
        return []
    fonts = []
    for line in res.stdout.splitlines():
        file, _, rest = line.partition("|")
        family, _, ranges = rest.partition("|")
        name = (file + " " + family).lower()
        if (not file.lower().endswith((".ttf", ".otf")) or not _SAFE_PATH.match(file)
                or any(w in name for w in ("color", "bold", "italic", "oblique"))):
            continue
        serif = "serif" in name and "sans" not in name
        plain = not any(w in name for w in ("condensed", "light", "mono", "narrow"))
        fonts.append((2 * (not serif) + (not plain), file, _charset(ranges)))
    todo = {ord(c) for c in chars}
    found: list[str] = []
    while todo and len(found) < limit:
        best = max(((sum(any(lo <= c <= hi for lo, hi in cs) for c in todo), -rank,
                     -len(file), file, cs) for rank, file, cs in sorted(fonts)
                    if file not in found), default=None)
        if best is None or best[0] == 0:
            break
        found.append(best[3])
        todo = {c for c in todo if not any(lo <= c <= hi for lo, hi in best[4])}
    return found


def _unicode_preamble(fonts: Sequence[str]) -> tuple[str, ...]:
    """The fontspec preamble: Latin Modern, fallback ``fonts`` (lualatex)."""
    spec = ", ".join(f'"[{f}]:mode=node;"' for f in fonts)
    return (r"\usepackage{fontspec}",
            r"\directlua{if luaotfload and luaotfload.add_fallback then "
            f'luaotfload.add_fallback("{_FALLBACK}", {{{spec}}}) else '
            r'tex.error("luaotfload has no fallback fonts") end}',
            r"\setmainfont{Latin Modern Roman}[RawFeature={fallback="
            f"{_FALLBACK}}}]")


_MISSING = re.compile(r"Missing character: There is no (.)")


@lru_cache(maxsize=32)
def _lualatex_sets(chars: frozenset[str], exe: str, timeout: float
                   ) -> tuple[tuple[str, ...], frozenset[str]] | None:
    """A trial run of lualatex ``exe``: the preamble and which ``chars`` it sets.

    None where lualatex or fontspec does not work at all.
    """
    preamble = _unicode_preamble(_fonts_for(chars))
    body = " ".join(escape_text(c, chars) for c in sorted(chars))
    doc = "\n".join([r"\documentclass{article}", *preamble, r"\begin{document}",
                     r"\tracinglostchars=2", body, r"\textbf{" + body + "}",
                     r"\end{document}", ""])
    with tempfile.TemporaryDirectory(prefix="booster-sym-tex-") as tmp:
        tex = Path(tmp) / "probe.tex"
        tex.write_text(doc, "utf-8")
        try:
            res = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error",
                                  tex.name], cwd=tmp, capture_output=True,
                                 text=True, errors="replace", timeout=timeout,
                                 stdin=subprocess.DEVNULL,
                                 env={**os.environ, **_TEX_ENV})
        except (OSError, subprocess.SubprocessError):
            return None
        log = tex.with_suffix(".log")
        if res.returncode != 0 or not log.exists() or not (
                Path(tmp) / "probe.pdf").exists():
            return None
        missing = set(_MISSING.findall(log.read_text("utf-8", errors="replace")))
    return preamble, frozenset(chars - missing)


def text_plan(texts: Iterable[str], *, unicode_engine: bool = True,
              timeout: float = 300.0) -> TextPlan:
    """How to typeset ``texts``: ASCII for pdflatex, or lualatex for the rest.

    Text that :func:`escape_text` sets exactly from ASCII (including accented
    Latin and Greek letters) is compiled as before, with :data:`ENGINES`.
    Characters it could only transliterate (:func:`lossy_chars`) are, where
    ``unicode_engine`` is set and lualatex is installed, tried in a small
    lualatex + fontspec run with fallback fonts found by fontconfig; those
    that run sets (no "Missing character" in its log) are kept as they are
    and the document is compiled with lualatex. The others are written in
    their ASCII spelling, and listed in :attr:`TextPlan.lossy`.

    Parameters
    ----------
    texts : iterable of str
        Every piece of plain text of the document.
    unicode_engine : bool
        Try lualatex for non-Latin text (False: always ASCII).
    timeout : float
        Seconds allowed for the trial run (a first fontspec run builds the
        font name database).

    Returns
    -------
    TextPlan
        The engines, extra preamble lines and characters kept or spelled.
    """
    lossy = frozenset().union(*(lossy_chars(t) for t in texts))
    if not lossy:
        return TextPlan()
    exe = shutil.which("lualatex") if unicode_engine else None
    sets = _lualatex_sets(lossy, exe, timeout) if exe else None
    if sets is None or not sets[1]:
        return TextPlan(lossy=lossy)
    preamble, keep = sets
    return TextPlan(("lualatex",), preamble, keep, lossy - keep)
