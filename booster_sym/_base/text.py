r"""The one terminal escaper: text from a user's file, made safe to show.

A vehicle's name or a path can hold control characters (an escape sequence,
a line break, a bidirectional override) that would rewrite what a terminal,
an HTML page or a figure shows. Two views of the same rule:

- :func:`printable` — for what is shown (reports, figures, tables): a line
  break or tab becomes a space, any other control character its escape.
- :func:`one_line` — for error messages, which must stay on one line and say
  exactly what the file holds: every control character, line breaks
  included, becomes its Python escape (``\n``, ``\x1b``, ``\u202e``).
"""

from __future__ import annotations

import difflib
import unicodedata
from collections.abc import Iterable
from typing import Any

__all__ = ["printable", "one_line", "is_control", "suggestion", "SPACES", "BIDI"]

SPACES = frozenset("\t\n\r\v\f\x85\u2028\u2029")
"""Line and page breaks: a space in one line of text (:func:`printable`)."""

BIDI = frozenset("\u061c\u200e\u200f\u202a\u202b\u202c\u202d\u202e"
                 "\u2066\u2067\u2068\u2069")
"""Bidirectional formatting characters (they reorder what a terminal shows)."""

_LINE_BREAKS = frozenset("\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029")


def is_control(c: str, breaks: bool = False) -> bool:
    r"""Whether ``c`` is a control character (C0, DEL, C1, a surrogate, bidi).

    Parameters
    ----------
    c : str
        One character.
    breaks : bool, default False
        Count the line and page breaks (``\u2028``, ``\x85``, ...) as well.

    Returns
    -------
    bool
    """
    if breaks and c in _LINE_BREAKS:
        return True
    return unicodedata.category(c) in ("Cc", "Cs") or c in BIDI


def printable(text: Any) -> str:
    r"""``text`` with every control character made visible, on one line.

    Line breaks and tabs become a space; any other control character (C0,
    DEL, C1, a lone surrogate, a bidirectional override) is written as its
    Python escape, ``\x07`` or ``\u202e``. Used for what reaches a terminal,
    an HTML page, a figure or (through the LaTeX escaping) a ``.tex`` file.

    Parameters
    ----------
    text : object
        Any text, such as a vehicle's name (``str()`` is taken).

    Returns
    -------
    str
        The same text where it holds no control character.
    """
    text = str(text)
    if text.isprintable():
        return text
    out = []
    for c in text:
        if c in SPACES:
            out.append(" ")
        elif is_control(c):
            out.append(f"\\x{ord(c):02x}" if ord(c) < 0x100 else f"\\u{ord(c):04x}")
        else:
            out.append(c)
    return "".join(out)


def one_line(text: Any) -> str:
    r"""Escape control characters (``\n``, ``\x1b``, ``\u202e``) onto one line.

    Parameters
    ----------
    text : object
        A message, a field's value or a path (``str()`` is taken).

    Returns
    -------
    str
        The text with every control character and line break as its Python
        escape.
    """
    text = str(text)
    if text.isprintable():
        return text
    return "".join(
        ch.encode("unicode_escape", "backslashreplace").decode("ascii")
        if is_control(ch, breaks=True) else ch
        for ch in text
    )


def suggestion(key: str, valid: Iterable[str], what: str = "valid keys") -> str:
    """``"; did you mean 'X'?"`` for the valid key closest to ``key``.

    Parameters
    ----------
    key : str
        What the user wrote.
    valid : iterable of str
        What is accepted.
    what : str
        The word for them, where none is close (``"; valid keys: a, b"``).

    Returns
    -------
    str
    """
    valid = tuple(valid)
    lowered = {v.lower(): v for v in valid}
    if key.lower() in lowered:
        return f"; did you mean {lowered[key.lower()]!r}?"
    close = difflib.get_close_matches(key.lower(), list(lowered), n=1, cutoff=0.6)
    if close:
        return f"; did you mean {lowered[close[0]]!r}?"
    return f"; {what}: {', '.join(valid)}"
