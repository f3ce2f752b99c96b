"""Layout of LaTeX math rows: width estimate, row packing, text escapes.

Plain strings only (no sympy): a side of an equation arrives as a list of
:class:`_Token` (made by :mod:`booster_sym.latex.typeset`); :func:`_pack`
fills display rows of :data:`BUDGET` characters greedily and :func:`_layout`
sets ``left &= right`` on as many ``align`` rows as needed.
:func:`strip_layout` removes that markup again, and :func:`escape_text`
escapes plain text for LaTeX.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

__all__ = ["BUDGET", "strip_layout", "escape_text"]

BUDGET = 62.0
"""Estimated width of one display row, in characters of math (see ``_width``)."""

def strip_layout(text: str) -> str:
    r"""One-line math of an emitted LaTeX text: the layout markup removed.

    Drops alignment points ``&``, row ends ``\\``, ``\notag`` and
    ``\quad``, and turns the row-spanning ``\Bigl[``/``\Bigr]`` into
    ``\left[``/``\right]``.

    Parameters
    ----------
    text : str
        LaTeX as emitted (:attr:`booster_sym.latex.Emitted.tex`).

    Returns
    -------
    str
        The math on one line, runs of white space collapsed.
    """
    out = text.replace(r"\Bigl[", r"\left[").replace(r"\Bigr]", r"\right]")
    for token in (r"\notag", r"\qquad", r"\quad", "\\\\", "&"):
        out = out.replace(token, " ")
    return re.sub(r"\s+", " ", out).strip()


_ESCAPES = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "_": r"\_",
    "^": r"\textasciicircum{}", "&": r"\&", "%": r"\%", "#": r"\#",
    "~": r"\textasciitilde{}", "$": r"\$", "<": r"\textless{}",
    ">": r"\textgreater{}", "|": r"\textbar{}",
}


def escape_text(text: str) -> str:
    r"""Escape plain ASCII text (such as the errata's pseudo-math) for LaTeX.

    ``_ ^ & % # { } \ ~ $`` and the characters ``< > |`` (which the default
    OT1 font encoding would misprint) are replaced by their LaTeX commands.

    Parameters
    ----------
    text : str

    Returns
    -------
    str
    """
    return "".join(_ESCAPES.get(c, c) for c in text)



# width estimate and row packing


def _group(s: str, i: int) -> tuple[str, int]:
    """The argument starting at ``s[i]`` and the index after it.

    The argument is a brace group or one token.
    """
    while i < len(s) and s[i] == " ":
        i += 1
    if i >= len(s):
        return "", i
    if s[i] == "{":
        depth, j = 0, i
        while j < len(s):
            depth += {"{": 1, "}": -1}.get(s[j], 0)
            if depth == 0:
                return s[i + 1:j], j + 1
            j += 1
        return s[i + 1:], len(s)
    if s[i] == "\\":
        m = re.match(r"\\[A-Za-z]+|\\.", s[i:])
        assert m is not None
        return m.group(0), i + len(m.group(0))
    return s[i], i + 1


def _width(s: str) -> float:
    """Rough typeset width of LaTeX math, in characters.

    A fraction counts as its wider part, scripts as 0.6 of their width, a
    Greek letter as one character; sizing and spacing commands count nothing.
    """
    w, i = 0.0, 0
    while i < len(s):
        c = s[i]
        if c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", s[i:])
            assert m is not None
            name = m.group(1)
            i += len(m.group(0))
            if name == "frac":
                a, i = _group(s, i)
                b, i = _group(s, i)
                w += max(_width(a), _width(b)) + 0.5
            elif name in ("left", "right", "Bigl", "Bigr", "notag", "mathrm"):
                continue
            elif name in ("quad", "qquad"):
                w += 2.0 if name == "quad" else 4.0
            elif name in ("bar", "ddot", "dot", "tilde", "hat"):
                a, i = _group(s, i)
                w += _width(a)
            elif name in (",", ";", "!", " ", "\\"):
                w += 0.3
            else:
                w += 1.0
        elif c in "^_":
            a, i = _group(s, i + 1)
            w += 0.6 * _width(a)
        elif c in "{}& ":
            i += 1
        elif c in "+-=":
            w += 2.0
            i += 1
        else:
            w += 1.0
            i += 1
    return w


@dataclass(frozen=True)
class _Token:
    """A piece of a row.

    ``body`` follows its neighbour on the same row after ``inline`` and starts
    a continuation row after ``lead``.
    """

    body: str
    inline: str = " + "
    lead: str = "+ "



def _pack(tokens: Sequence[_Token], first_budget: float,
          budget: float) -> list[str]:
    """Fill rows greedily; the first row has ``first_budget``."""
    rows: list[str] = []
    row, width = "", 0.0
    limit = first_budget
    for tok in tokens:
        w = _width(tok.body) + 2.0
        if not row:
            row, width = (tok.body if not rows else tok.lead + tok.body), w
        elif width + w > limit:
            rows.append(row)
            row, width, limit = tok.lead + tok.body, w, budget
        else:
            row, width = row + tok.inline + tok.body, width + w
    rows.append(row)
    return rows


_CONT = "\\notag \\\\\n&\\quad "


def _layout(left: Sequence[_Token], relation: str,
            right: Sequence[_Token]) -> str:
    """``left &relation right`` on as many align rows as needed."""
    lrows = _pack(left, BUDGET, BUDGET)
    if len(lrows) == 1:
        rrows = _pack(right, BUDGET - _width(lrows[0]), BUDGET)
        head = f"{lrows[0]} &{relation} {rrows[0]}"
        return _CONT.join([head] + rrows[1:])
    rrows = _pack(right, BUDGET, BUDGET)
    text = "&" + _CONT.join(lrows) + "\\notag \\\\\n"
    return text + f"&{relation} " + _CONT.join(rrows)


