"""Layout of LaTeX math rows: width estimate, row packing, text escapes.

Plain strings only (no sympy): a side of an equation arrives as a list of
:class:`_Token` (made by :mod:`booster_sym.output.latex.typeset`); :func:`_pack`
fills display rows of :data:`BUDGET` characters greedily and :func:`_layout`
sets ``left &= right`` on as many ``align`` rows as needed.
:func:`strip_layout` removes that markup again, :func:`escape_text`
escapes plain text for LaTeX (:func:`lossy_chars` tells what it can only
transliterate) and :func:`printable` makes control characters visible.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass

from booster_sym._base.text import SPACES as _SPACES
from booster_sym._base.text import is_control as _is_control
from booster_sym._base.text import printable

__all__ = ["BUDGET", "strip_layout", "escape_text", "printable", "lossy_chars"]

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
        LaTeX as emitted (:attr:`booster_sym.output.latex.Emitted.tex`).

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

# Non-ASCII text for an ASCII-only TeX input (pdflatex, OT1 font encoding)

_ACCENTS = {
    "\u0300": "`", "\u0301": "'", "\u0302": "^", "\u0303": "~", "\u0304": "=",
    "\u0306": "u", "\u0307": ".", "\u0308": '"', "\u030a": "r", "\u030b": "H",
    "\u030c": "v", "\u0323": "d", "\u0327": "c", "\u0331": "b",
}
"""Combining accent -> the LaTeX accent command that sets it in OT1."""

_LETTERS = {
    "ß": r"\ss{}", "æ": r"\ae{}", "Æ": r"\AE{}", "œ": r"\oe{}", "Œ": r"\OE{}",
    "ø": r"\o{}", "Ø": r"\O{}", "ł": r"\l{}", "Ł": r"\L{}", "ı": r"\i{}",
    "ȷ": r"\j{}", "¡": r"\textexclamdown{}", "¿": r"\textquestiondown{}",
    "–": r"\textendash{}", "—": r"\textemdash{}", "‘": r"\textquoteleft{}",
    "’": r"\textquoteright{}", "“": r"\textquotedblleft{}",
    "”": r"\textquotedblright{}", "‚": ",", "„": ",,", "…": r"\ldots{}",
    "\u00a0": "~", "§": r"\S{}", "¶": r"\P{}", "©": r"\copyright{}",
    "£": r"\pounds{}", "†": r"\dag{}", "‡": r"\ddag{}", "°": r"$^\circ$",
    "µ": r"$\mu$", "×": r"$\times$", "÷": r"$\div$", "±": r"$\pm$",
    "−": r"$-$", "·": r"$\cdot$", "•": r"$\bullet$", "≈": r"$\approx$",
    "≤": r"$\leq$", "≥": r"$\geq$", "≠": r"$\neq$", "→": r"$\to$",
    "←": r"$\leftarrow$", "∞": r"$\infty$", "¹": r"$^1$", "²": r"$^2$",
    "³": r"$^3$",
}
"""Characters LaTeX sets exactly from ASCII input (OT1 text or math)."""

_GREEK = {
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta",
    "ε": r"\varepsilon", "ζ": r"\zeta", "η": r"\eta", "θ": r"\theta",
    "ι": r"\iota", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu", "ν": r"\nu",
    "ξ": r"\xi", "ο": "o", "π": r"\pi", "ρ": r"\rho", "ς": r"\varsigma",
    "σ": r"\sigma", "τ": r"\tau", "υ": r"\upsilon", "φ": r"\varphi",
    "χ": r"\chi", "ψ": r"\psi", "ω": r"\omega", "Γ": r"\Gamma",
    "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda", "Ξ": r"\Xi", "Π": r"\Pi",
    "Σ": r"\Sigma", "Υ": r"\Upsilon", "Φ": r"\Phi", "Ψ": r"\Psi",
    "Ω": r"\Omega", "Α": "A", "Β": "B", "Ε": "E", "Ζ": "Z", "Η": "H",
    "Ι": "I", "Κ": "K", "Μ": "M", "Ν": "N", "Ο": "O", "Ρ": "P", "Τ": "T",
    "Χ": "X",
}
"""Greek letters (without accents) in math mode, Latin look-alike capitals."""

_TRANSLIT = {
    "а": "a", "б": "b", "в": "v", "г": "g", "д": "d", "е": "e", "ё": "yo",
    "ж": "zh", "з": "z", "и": "i", "й": "y", "к": "k", "л": "l", "м": "m",
    "н": "n", "о": "o", "п": "p", "р": "r", "с": "s", "т": "t", "у": "u",
    "ф": "f", "х": "kh", "ц": "ts", "ч": "ch", "ш": "sh", "щ": "shch",
    "ъ": "", "ы": "y", "ь": "'", "э": "e", "ю": "yu", "я": "ya", "є": "ye",
    "і": "i", "ї": "yi", "ґ": "g", "ў": "u", "ђ": "dj", "ј": "j", "љ": "lj",
    "њ": "nj", "ћ": "c", "џ": "dz", "ѓ": "g", "ќ": "k", "ѕ": "dz",
    "ð": "d", "þ": "th", "đ": "d", "ħ": "h", "ŋ": "ng", "ĸ": "k",
    "€": "EUR", "«": "<<", "»": ">>", "‹": "<", "›": ">", "™": "(TM)",
    "®": "(R)",
}
"""Lossy ASCII spellings: Cyrillic (BGN/PCGN-like), a few letters and signs.

Capitals are the capitalized lower-case spelling (``Щ`` -> ``Shch``).
"""


def _exact(c: str) -> str | None:
    """The LaTeX of ``c`` from ASCII input, if it sets ``c`` itself."""
    if c in _LETTERS:
        return _LETTERS[c]
    if unicodedata.category(c) == "Zs":  # spaces: no-break ones stay unbroken
        return "~" if c in "\u00a0\u2007\u202f" else " "
    if c in _GREEK:
        g = _GREEK[c]
        return g if g.isascii() and g.isalpha() else f"${g}$"
    base, *marks = unicodedata.normalize("NFD", c)
    if not marks or not (base.isascii() and base.isalpha()) or any(
            m not in _ACCENTS for m in marks):
        return None
    out = {"i": r"\i{}", "j": r"\j{}"}.get(base, base) if marks[0] not in (
        "\u0323", "\u0327", "\u0331") else base
    for m in marks:
        out = rf"\{_ACCENTS[m]}{{{out}}}"
    return out


def _lossy(c: str) -> str:
    """An ASCII spelling of ``c`` that LaTeX can set (not ``c`` itself)."""
    low = c.lower()
    if low in _TRANSLIT:
        t = _TRANSLIT[low]
        return t.capitalize() if c != low else t
    if c in _TRANSLIT:
        return _TRANSLIT[c]
    if c == "\u200d" or unicodedata.name(c, "").startswith("VARIATION SELECTOR"):
        return ""  # invisible parts of an emoji sequence
    base = unicodedata.normalize("NFD", c)
    stripped = "".join(x for x in base if not unicodedata.combining(x))
    if stripped and stripped != c and all(_exact(x) or " " <= x <= "~"
                                          for x in stripped):
        return "".join(_exact(x) or x for x in stripped)
    folded = unicodedata.normalize("NFKC", c)
    if folded != c and folded.isascii() and folded.isprintable():
        return "".join(_ESCAPES.get(x, x) for x in folded)
    return f"[U+{ord(c):04X}]"


def lossy_chars(text: str) -> frozenset[str]:
    """The characters of ``text`` that :func:`escape_text` only transliterates.

    Printable ASCII, accented Latin letters, Greek letters and the common
    typographic signs are set exactly from ASCII input; what is left (for
    example Cyrillic, CJK, emoji) is returned.

    Parameters
    ----------
    text : str
        Plain text.

    Returns
    -------
    frozenset of str
        The characters set as an ASCII spelling, not as themselves.
    """
    if text.isascii():
        return frozenset()
    text = unicodedata.normalize("NFC", text)
    return frozenset(c for c in set(text) if not c.isascii() and not _is_control(c)
                     and c not in _SPACES and _exact(c) is None)


def escape_text(text: str, keep: frozenset[str] | set[str] = frozenset()) -> str:
    r"""Escape plain text (a vehicle's name, the errata's pseudo-math) for LaTeX.

    ``_ ^ & % # { } \ ~ $`` and the characters ``< > |`` (which the default
    OT1 font encoding would misprint) are replaced by their LaTeX commands.
    Line breaks and tabs become spaces and other control characters their
    visible escapes (``\x07``, as :func:`printable`), so none reaches TeX.
    Other non-ASCII characters not in ``keep`` are written in ASCII: accented
    Latin letters with accent commands (``\'{e}``), Greek letters in math,
    common signs with their commands, and anything else as an ASCII spelling
    (:func:`lossy_chars`: Cyrillic transliterated, ``[U+1F680]`` for the rest),
    so the result compiles with pdflatex.

    Parameters
    ----------
    text : str
        Plain text.
    keep : set of str, optional
        Non-ASCII characters to pass through as they are, for an engine that
        sets them (lualatex with a font that has them).

    Returns
    -------
    str
        LaTeX text mode source; pure ASCII when ``keep`` is empty.
    """
    if text.isascii() and text.isprintable():
        return "".join(_ESCAPES.get(c, c) for c in text)
    out = []
    for c in printable(unicodedata.normalize("NFC", text)):
        if c in _ESCAPES:
            out.append(_ESCAPES[c])
        elif c.isascii() or c in keep:
            out.append(c)
        else:
            out.append(_exact(c) or _lossy(c))
    return "".join(out)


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


