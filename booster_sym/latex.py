"""LaTeX of the engine's symbolic results, in the paper's notation.

Every formula printed here is an expression the engine computed
(:mod:`booster_sym.equations`, :mod:`booster_sym.eliminate`,
:mod:`booster_sym.relating`, :mod:`booster_sym.summary1`), turned into LaTeX by
``sympy.latex`` with :func:`symbol_names`; nothing is typed in by hand. What
this module adds is layout:

* equations keep their sides and terms as the engine holds them, each term
  written as the paper writes it, ``[coefficient] variable``;
* long sides are broken between terms (or between the addends of a long
  bracketed coefficient, or the factors of a long product) onto continuation
  rows of an ``align`` environment;
* the recorded errata of ``booster_sym/paper/errata.toml`` are attached as
  footnotes to the items they concern.

Every printed item is kept in a registry, :func:`emitted`, as
``Emitted(label, expr, tex, ...)``: the expression the LaTeX was printed from,
the LaTeX exactly as it appears in the document, and the definitions of any
stand-in (a Fig. 2 parameter symbol, ``N_{j-1}(p)``, ``A_j(p)`` ...), so that a
test can parse the LaTeX back or evaluate the expression against the engine.

Notes
-----
Footnotes inside ``align`` lose their text (the cells are typeset in boxes),
so an erratum is set as ``\\footnotemark`` after its row's tag
(``\\tag*{(A2-6)\\footnotemark}``) and its
``\\footnotetext{Printed: ...; derived: ... (erratum <id>).}`` right after
the environment. Each erratum is footnoted once per fragment, at the first
item it covers.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import sympy as sp

from booster_sym.eliminate import equation_summary_A2
from booster_sym.equations import Equation, booster_symbols, equation_summary_A1
from booster_sym.paper_check import Erratum, load_errata
from booster_sym.relating import relating_functions
from booster_sym.summary1 import (
    fig2_substitutions,
    fig2_symbols,
    rf_delta_c2,
    successive,
)
from booster_sym.symbols import glossary, mode, p

__all__ = [
    "Emitted",
    "symbol_names",
    "tex",
    "strip_layout",
    "escape_text",
    "equation_latex",
    "summary_A1",
    "summary_A2",
    "fig2",
    "summary1",
    "emitted",
    "errata_for",
    "footnote_text",
    "latex_document",
    "write_latex",
    "compile_pdf",
    "TEXT_ERRATA_ITEMS",
]

BUDGET = 62.0
"""Estimated width of one display row, in characters of math (see ``_width``)."""

TEXT_ERRATA_ITEMS: dict[str, tuple[str, ...]] = {
    "fig2-RF_theta-label": ("fig2.RF_theta_bar", "fig2.RF_theta_bar.approx"),
    "approx-forms": ("fig2.S_theta.approx", "fig2.omega_z0_sq.approx",
                     "fig2.PF_n.approx"),
}
"""Errata without item keys whose ``where`` names a Fig. 2 item, not an
equation label: erratum id -> item labels the footnote is attached to.
(Text-only errata whose ``where`` names an equation label, such as
``Eq. A2-6``, are attached by that label.)"""

_SECTIONS = {
    "A-1": "Equation Summary A-1",
    "A-2": "Equation Summary A-2",
    "fig2.exact": "Fig. 2, exact forms",
    "fig2.approx": "Fig. 2, approximate forms",
    "1": "Equation Summary 1",
}


# --------------------------------------------------------------------------
# notation


def _fig2_names(n: int) -> dict[sp.Symbol, str]:
    f = fig2_symbols(n)
    out: dict[sp.Symbol, str] = {f.S_theta: r"S_b[\delta; \ddot{\theta}]",
                                 f.omega_z0: r"\omega_{z_0}"}
    for i in range(1, n + 1):
        q = mode(i).q
        out[f.a_bar[i - 1]] = rf"\bar{{a}}_{{{i}}}"
        out[f.omega_z[i - 1]] = rf"\omega_{{z_{{{i}}}}}"
        out[f.S_q[i - 1]] = rf"S_b[\delta; {glossary(i)[q.name].latex}]"
    return out


@cache
def _symbol_names(n: int) -> dict[sp.Symbol, str]:
    out = {info.symbol: info.latex for info in glossary(n).values()}
    out.update(_fig2_names(n))
    return out


def symbol_names(n: int) -> dict[sp.Symbol, str]:
    """The paper's notation for every symbol the engine uses with ``n`` modes.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    dict of sympy.Symbol to str
        The glossary symbols (booster, aero, variables, modes ``1..n``) mapped
        to :attr:`booster_sym.symbols.SymbolInfo.latex`, and the Fig. 2
        parameter symbols of :func:`booster_sym.summary1.fig2_symbols`:
        ``S_theta`` -> ``S_b[\\delta; \\ddot{\\theta}]``, ``omega_z0`` ->
        ``\\omega_{z_0}``, ``a_bar_i`` -> ``\\bar{a}_i``, ``omega_z_i`` ->
        ``\\omega_{z_i}``, ``S_q_i`` -> ``S_b[\\delta; q_i]``. The symbol named
        ``I`` (the inertia) maps to ``I``.
    """
    return dict(_symbol_names(n))


@cache
def _print_names(n: int) -> dict[sp.Symbol, str]:
    """:func:`symbol_names` as the printer uses them: a notation made of
    several factors (``C_{N_\\alpha} q S``, ``g \\cos\\beta``) is parenthesized
    so that it cannot merge with its neighbours in a product."""
    return {s: f"({name})" if _is_product(name) else name
            for s, name in _symbol_names(n).items()}


def _is_product(notation: str) -> bool:
    """Whether a notation is several juxtaposed factors (a space outside any
    bracket or brace), like ``g \\cos\\beta``."""
    depth = 0
    for c in notation.strip():
        if c in "[{(":
            depth += 1
        elif c in "]})":
            depth -= 1
        elif c == " " and depth == 0:
            return True
    return False


_MODE_SUFFIX = re.compile(r"_(\d+)$")


def _modes_in(expr: sp.Basic) -> int:
    """Largest mode number among the symbol names of ``expr`` (0 if none)."""
    best = 0
    for s in expr.free_symbols:
        m = _MODE_SUFFIX.search(s.name)
        if m:
            best = max(best, int(m.group(1)))
    return best


def tex(expr: sp.Basic, n: int | None = None) -> str:
    """``sympy.latex`` of ``expr`` in the paper's notation.

    Parameters
    ----------
    expr : sympy.Basic
        Any engine expression.
    n : int, optional
        Number of modes whose symbols to name (default: inferred from the
        symbol names in ``expr``).
    """
    n = _modes_in(expr) if n is None else max(n, _modes_in(expr))
    if isinstance(expr, sp.Symbol) and expr in _symbol_names(n):
        return _symbol_names(n)[expr]  # alone: no grouping parentheses needed
    return sp.latex(expr, symbol_names=_print_names(n))


def strip_layout(text: str) -> str:
    """One-line math of an emitted LaTeX text: the layout markup removed.

    Drops alignment points ``&``, row ends ``\\\\``, ``\\notag`` and
    ``\\quad``, and turns the row-spanning ``\\Bigl[``/``\\Bigr]`` into
    ``\\left[``/``\\right]``.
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
    """Escape plain ASCII text (such as the errata's pseudo-math) for LaTeX.

    ``_ ^ & % # { } \\ ~ $`` and the characters ``< > |`` (which the default
    OT1 font encoding would misprint) are replaced by their LaTeX commands.
    """
    return "".join(_ESCAPES.get(c, c) for c in text)


# --------------------------------------------------------------------------
# width estimate and row packing


def _group(s: str, i: int) -> tuple[str, int]:
    """The argument starting at ``s[i]`` (a brace group or one token) and the
    index after it."""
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
    """A piece of a row: ``body`` follows its neighbour on the same row after
    ``inline`` and starts a continuation row after ``lead``."""

    body: str
    inline: str = " + "
    lead: str = "+ "


def _sum_tokens(addends: Sequence[sp.Expr], n: int, open_: str = "",
                close: str = "") -> list[_Token]:
    """Tokens of a sum printed addend by addend, with optional brackets."""
    tokens = []
    for k, a in enumerate(addends):
        neg = a.could_extract_minus_sign()
        body = tex(-a if neg else a, n)
        if k == 0:
            body = open_ + ("- " if neg else "") + body
            tokens.append(_Token(body))
        else:
            tokens.append(_Token(body, " - " if neg else " + ",
                                 "- " if neg else "+ "))
    if tokens and close:
        last = tokens[-1]
        tokens[-1] = _Token(last.body + close, last.inline, last.lead)
    return tokens


def _product_tokens(expr: sp.Expr, n: int) -> list[_Token]:
    """Tokens of a product printed factor by factor (``\\times`` on a new row)."""
    coeff, factors = expr.as_coeff_mul()
    tokens = []
    lead = "- " if coeff == -1 else ("" if coeff == 1 else tex(coeff, n) + " ")
    for k, f in enumerate(factors):
        body = tex(f, n)
        if isinstance(f, sp.Add):
            body = rf"\left({body}\right)"
        tokens.append(_Token((lead if k == 0 else "") + body, " ", r"\times "))
    return tokens


def _expr_tokens(expr: sp.Expr, n: int, budget: float,
                 order: Sequence[sp.Expr] | None = None) -> list[_Token]:
    """Breakable tokens of an expression that does not fit ``budget``."""
    if order is None and _width(tex(expr, n)) <= budget:
        return [_Token(tex(expr, n))]
    if isinstance(expr, sp.Add):
        return _sum_tokens(list(order) if order is not None
                           else expr.as_ordered_terms(), n)
    if isinstance(expr, sp.Mul) and sp.fraction(expr)[1] == 1:
        return _product_tokens(expr, n)
    return [_Token(tex(expr, n))]


def _negative(expr: sp.Expr) -> bool:
    """Whether to print ``expr`` as ``-(...)``: a negative product, or a sum
    that is mostly negative and whose first printed addend is negative."""
    if isinstance(expr, sp.Add):
        return (expr.could_extract_minus_sign()
                and expr.as_ordered_terms()[0].could_extract_minus_sign())
    return expr.could_extract_minus_sign()


def _term_tokens(coeff: sp.Expr, var: sp.Basic, n: int, budget: float,
                 first: bool) -> list[_Token]:
    """Tokens of one equation term ``[coeff] var`` with its sign.

    A bracketed sum wider than half a row is split into its addends, so that
    the row packing can break inside the bracket.
    """
    neg = _negative(coeff)
    c = -coeff if neg else coeff
    v = tex(var, n)
    if c == 1:
        body = v
    else:
        body = rf"\left[{tex(c, n)}\right] {v}"
        if _width(body) > budget / 2 and isinstance(c, sp.Add):
            inner = _sum_tokens(c.as_ordered_terms(), n, r"\Bigl[", rf"\Bigr] {v}")
            head = inner[0]
            sign_in = "- " if neg else ""
            sign_out = (" - " if neg else " + ", "- " if neg else "+ ")
            inner[0] = _Token((sign_in if first else "") + head.body, *sign_out)
            return inner
    if first:
        return [_Token(("- " if neg else "") + body)]
    return [_Token(body, " - " if neg else " + ", "- " if neg else "+ ")]


def _side_tokens(terms, n: int, budget: float) -> list[_Token]:
    out: list[_Token] = []
    for t in terms:
        out += _term_tokens(t.coeff, t.var, n, budget, first=not out)
    if not out:
        out = [_Token("0")]
    return out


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


# --------------------------------------------------------------------------
# the registry


@dataclass(frozen=True)
class Emitted:
    """One printed item: what was printed, and from what.

    Attributes
    ----------
    label : str
        Engine label or item key: ``"A1-8_2"``, ``"A2-6.rg"``,
        ``"fig2.S_q_1"``, ``"fig2.S_q_1.approx"``, ``"1-1"``, ``"1-3a"``,
        ``"1-7a_2"`` (step ``j = 2``), ``"N_1"`` ...
    expr : sympy.Basic
        What the LaTeX was printed from: a ``sympy.Eq`` with the engine's sides
        for an equation, otherwise the expression on the right of ``name``.
    tex : str
        The LaTeX exactly as in the fragment, layout included (``&``,
        ``\\\\``, ``\\notag``, ``\\quad``); :func:`strip_layout` gives one-line
        math. For an equation it is ``lhs &= rhs``; for a definition the right
        side only.
    section : str
        ``"A-1"``, ``"A-2"``, ``"fig2.exact"``, ``"fig2.approx"`` or ``"1"``.
    tag : str or None
        Printed equation label (``\\tag``), ``None`` if untagged.
    name : str
        LaTeX of the defined quantity (empty for an equation).
    relation : str
        ``"="`` or ``"\\approx"``.
    definitions : mapping
        Stand-ins used in ``expr`` (Fig. 2 parameter symbols, ``N_{j-1}(p)``,
        ``A_j(p)``, ``K_j`` ...) to the engine expressions they stand for.
    keys : tuple of str
        Item keys matched against the erratum records.
    errata : tuple of str
        Ids of the errata that concern the item.
    """

    label: str
    expr: sp.Basic
    tex: str
    section: str
    tag: str | None = None
    name: str = ""
    relation: str = "="
    definitions: Mapping[sp.Basic, sp.Expr] = field(default_factory=dict)
    keys: tuple[str, ...] = ()
    errata: tuple[str, ...] = ()

    @property
    def is_equation(self) -> bool:
        """Whether ``expr`` is an equation (``tex`` holds both sides)."""
        return isinstance(self.expr, sp.Equality)

    def resolved(self) -> sp.Basic:
        """``expr`` with the stand-ins replaced by their definitions (an
        equation stays an unevaluated ``Eq``)."""
        if isinstance(self.expr, sp.Equality):
            return sp.Eq(self._resolve(self.expr.lhs), self._resolve(self.expr.rhs),
                         evaluate=False)
        return self._resolve(self.expr)

    def _resolve(self, expr: sp.Basic) -> sp.Basic:
        defs = dict(self.definitions)
        for _ in range(4):
            new = expr.xreplace(defs)
            if new == expr:
                break
            expr = new
        return expr

    @property
    def row(self) -> str:
        """The align row(s) of the item, without tag or footnote mark."""
        if self.is_equation:
            return self.tex
        return f"{self.name} &{self.relation} {self.tex}"


_LABEL_RE = re.compile(r"(?<![\w.-])([AB]?\d+-\d+[a-z]?)(?![\w-])")


def _where_labels(where: str) -> set[str]:
    return set(_LABEL_RE.findall(where))


def errata_for(keys: Iterable[str], tag: str | None = None,
               label: str | None = None) -> tuple[Erratum, ...]:
    """The recorded errata that concern an item.

    Parameters
    ----------
    keys : iterable of str
        Item keys (``"A2-4_1"``, ``"fig2.S_theta"``, ``"1-7a"`` ...), matched
        with :meth:`booster_sym.paper_check.Erratum.covers`.
    tag : str, optional
        The printed label (``"A2-6"``); an erratum without keys whose
        ``where`` names it (``"Eq. A2-6, second line"``) is included.
    label : str, optional
        The item label, looked up in :data:`TEXT_ERRATA_ITEMS`.
    """
    keys = tuple(keys)
    out = []
    for e in load_errata():
        if e.keys:
            if any(e.covers(k) for k in keys):
                out.append(e)
        elif (tag is not None and tag in _where_labels(e.where)) or (
                label is not None and label in TEXT_ERRATA_ITEMS.get(e.id, ())):
            out.append(e)
    return tuple(out)


def footnote_text(e: Erratum) -> str:
    """``Printed: <printed>; derived: <derived> (erratum <id>).``, escaped."""
    return (f"Printed: {escape_text(e.printed)}; derived: "
            f"{escape_text(e.derived)} (erratum {escape_text(e.id)}).")


def _item(label: str, expr: sp.Basic, tex_: str, section: str, *,
          tag: str | None = None, name: str = "", relation: str = "=",
          definitions: Mapping | None = None,
          keys: Sequence[str] = ()) -> Emitted:
    base = tag.split(",")[0] if tag else None
    ids = tuple(e.id for e in errata_for(keys, base, label))
    return Emitted(label, expr, tex_, section, tag, name, relation,
                   dict(definitions or {}), tuple(keys), ids)


def _equation_item(eq: Equation, n: int, section: str, tag: str | None,
                   label: str | None = None) -> Emitted:
    left = _side_tokens(eq.lhs, n, BUDGET)
    right = _side_tokens(eq.rhs, n, BUDGET)
    return _item(label or eq.label, eq.as_eq(), _layout(left, "=", right),
                 section, tag=tag, keys=(eq.label,))


def _definition_item(label: str, name: str, expr: sp.Expr, n: int,
                     section: str, *, relation: str = "=",
                     tag: str | None = None, definitions: Mapping | None = None,
                     keys: Sequence[str] = (),
                     order: Sequence[sp.Expr] | None = None) -> Emitted:
    budget = BUDGET - _width(name)
    rows = _pack(_expr_tokens(expr, n, budget, order), budget, BUDGET)
    return _item(label, expr, _CONT.join(rows), section, tag=tag, name=name,
                 relation=relation, definitions=definitions, keys=keys)


# --------------------------------------------------------------------------
# blocks: text and align environments, rendered with footnotes


@dataclass(frozen=True)
class _Env:
    rows: tuple[Emitted, ...]
    starred: bool = False
    group_tag: str | None = None  # one tag for all rows (on the last)


_Block = str | _Env


def _render(blocks: Sequence[_Block]) -> str:
    """Blocks as LaTeX, each erratum footnoted once (at its first item).

    A row's footnote marks follow its tag, ``\\tag*{(A2-6)\\footnotemark}``
    (``\\tag*{\\footnotemark}`` for an untagged row); in an environment with
    one tag for all rows, all marks go with that tag.
    """
    by_id = {e.id: e for e in load_errata()}
    used: set[str] = set()
    out: list[str] = []
    for b in blocks:
        if isinstance(b, str):
            out.append(b)
            continue
        env = "align*" if b.starred else "align"
        rows, notes = [], []
        pending: list[str] = []
        for k, e in enumerate(b.rows):
            for eid in e.errata:
                if eid not in used:
                    used.add(eid)
                    notes.append(by_id[eid])
                    pending.append(r"\footnotemark")
            last = k == len(b.rows) - 1
            if b.group_tag is not None and not last:
                rows.append(e.row + r" \notag")
                continue
            tag = b.group_tag if b.group_tag is not None else e.tag
            marks = r"\textsuperscript{,}".join(pending)
            pending = []
            if tag and marks:  # the mark after the parentheses: "(A2-6)^3"
                end = rf" \tag*{{({tag}){marks}}}"
            elif tag:
                end = rf" \tag{{{tag}}}"
            else:
                end = rf" \tag*{{{marks}}}" if marks else r" \notag"
            rows.append(e.row + end)
        text = f"\\begin{{{env}}}\n" + " \\\\\n".join(rows) + f"\n\\end{{{env}}}"
        if notes:
            text += f"\n\\addtocounter{{footnote}}{{-{len(notes)}}}%"
            for e in notes:
                text += ("\n\\stepcounter{footnote}"
                         f"\\footnotetext{{{footnote_text(e)}}}%")
        out.append(text)
    return "\n".join(out) + "\n"


def _items(blocks: Sequence[_Block]) -> list[Emitted]:
    return [e for b in blocks if isinstance(b, _Env) for e in b.rows]


# --------------------------------------------------------------------------
# Equation Summaries


def _tag_base(label: str) -> str:
    """The printed label of an engine label: ``A1-8_2`` -> ``A1-8``."""
    return label.split("_")[0].split(".")[0]


def _summary_blocks(summary, section: str) -> list[_Block]:
    n = summary.n_modes
    blocks: list[_Block] = []
    eqs = list(summary.equations)
    k = 0
    while k < len(eqs):
        eq = eqs[k]
        base = _tag_base(eq.label)
        group = [e for e in eqs[k:] if _tag_base(e.label) == base and "." in e.label]
        if "." in eq.label and len(group) > 1:
            title = "; ".join(escape_text(e.title) for e in group)
            blocks.append(rf"\noindent\emph{{{title}.}}")
            items = tuple(_equation_item(e, n, section, base) for e in group)
            blocks.append(_Env(items, group_tag=base))
            k += len(group)
            continue
        tag = base if eq.mode is None else f"{base}, $i = {eq.mode}$"
        blocks.append(rf"\noindent\emph{{{escape_text(eq.title)}.}}")
        blocks.append(_Env((_equation_item(eq, n, section, tag),)))
        k += 1
    return blocks


@cache
def _blocks_A1(n: int) -> tuple[_Block, ...]:
    return tuple(_summary_blocks(equation_summary_A1(n), "A-1"))


@cache
def _blocks_A2(n: int) -> tuple[_Block, ...]:
    return tuple(_summary_blocks(equation_summary_A2(n), "A-2"))


def equation_latex(eq: Equation, label: str | None = None) -> str:
    """One engine equation as an ``align`` environment with ``\\tag{label}``.

    The sides are kept as the engine has them, term by term, each term
    written ``[coefficient] variable``; long sides continue on further rows.

    Parameters
    ----------
    eq : Equation
        An equation of an :class:`booster_sym.equations.EquationSummary`.
    label : str, optional
        The tag (default ``eq.label``).

    Returns
    -------
    str
        LaTeX, ``\\begin{align} ... \\end{align}``.
    """
    n = max(_modes_in(eq.as_eq()), eq.mode or 0)
    item = _equation_item(eq, n, "", label or eq.label)
    return "\\begin{align}\n" + item.row + rf" \tag{{{item.tag}}}" + "\n\\end{align}\n"


def summary_A1(n: int) -> str:
    """Equation Summary A-1 for ``n`` modes as a LaTeX fragment.

    One ``align`` per printed label (A1-1 ... A1-10; A1-8 once per mode,
    tagged ``A1-8, i = ...``; the three lines of A1-10 under one tag), with
    the errata as footnotes.
    """
    return _render(_blocks_A1(n))


def summary_A2(n: int) -> str:
    """Equation Summary A-2 (regenerated from A-1) as a LaTeX fragment.

    Tags A2-1 ... A2-6 as :func:`summary_A1`; footnotes for the errata.
    """
    return _render(_blocks_A2(n))


# --------------------------------------------------------------------------
# Fig. 2


def _fig2_definitions(n: int, form: str) -> dict[sp.Basic, sp.Expr]:
    """The Fig. 2 parameter symbols -> their engine expressions (``form``)."""
    return dict(fig2_substitutions(n, form))


def _symbolic_paths(n: int) -> tuple[sp.Expr, list[sp.Expr]]:
    """``(RF)_b[delta; theta_bar]`` and ``(RF)_b[delta; q_i]`` in the Fig. 2
    symbols, read off Eq. 1-1 (:func:`booster_sym.summary1.rf_delta_c2`): the
    rigid path with ``(SR)_rd = 0`` and no mode, and minus the derivative of
    Eq. 1-1 with respect to ``lambda_ig_i``."""
    f = fig2_symbols(n)
    SR = booster_symbols()["SR_rd"]
    rf = rf_delta_c2(n)
    rigid = rf.xreplace({SR: 0, **{s: 0 for s in f.S_q}})
    return rigid, [-sp.diff(rf, mode(i).lambda_ig) for i in range(1, n + 1)]


def _pf_items(n: int, section: str, form: str, pf: sp.Expr,
              keys: Sequence[str]) -> list[Emitted]:
    """``(PF)_n = 1/Delta_n(p)``, ``Delta_n`` collected in powers of ``p``."""
    s = booster_symbols()
    name = rf"(PF)_n[{tex(s['delta_a'])}; {tex(s['delta'])}]"
    num, den = sp.fraction(sp.cancel(pf))
    coeffs = list(reversed(sp.Poly(sp.expand(den), p).all_coeffs()))
    addends = [sp.factor(c / num) * p**k for k, c in enumerate(coeffs) if c != 0]
    delta = sp.Add(*addends)
    rel = r"\approx" if form == "approx" else "="
    suffix = ".approx" if form == "approx" else ""
    whole = sp.Pow(delta, -1)
    if _width(tex(whole, n)) <= BUDGET - _width(name):
        return [_definition_item(f"fig2.PF_n{suffix}", name, whole, n, section,
                                 relation=rel, keys=keys)]
    D = sp.Function("Delta_n")(p)
    return [
        _definition_item(f"fig2.PF_n{suffix}", name, 1 / D, n, section,
                         relation=rel, definitions={D: delta}, keys=keys),
        _definition_item(f"fig2.PF_n_den{suffix}", tex(D, n), delta, n, section,
                         order=addends),
    ]


@cache
def _blocks_fig2(n: int, form: str) -> tuple[_Block, ...]:
    if form not in ("exact", "approx"):
        raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")
    section = f"fig2.{form}"
    approx = form == "approx"
    rel = r"\approx" if approx else "="
    sfx = ".approx" if approx else ""
    f = fig2_symbols(n)
    rf = relating_functions(n, form)
    s = booster_symbols()
    defs = _fig2_definitions(n, form)
    names = _print_names(n)
    rigid, paths = _symbolic_paths(n)

    def par(label: str, name: str, expr: sp.Expr) -> Emitted:
        return _definition_item(f"fig2.{label}{sfx}", name, expr, n, section,
                                relation=rel, keys=(f"fig2.{label}{sfx}",))

    rows: list[Emitted] = [par("S_theta", names[f.S_theta], rf.S_theta),
                           par("omega_z0_sq", tex(f.omega_z0**2, n), rf.omega_z0_sq)]
    if not approx:
        line = sp.Eq(f.S_theta * s["I"] / f.omega_z0**2, -rf.I_E)
        rows.append(_item("fig2.S_theta_line", line,
                          f"{tex(line.lhs, n)} &= {tex(line.rhs, n)}", section,
                          definitions=defs, keys=("fig2.S_theta_line",)))
        rows.append(par("I_E", "I_E", rf.I_E))
    theta_bar = rf"(RF)_b[{tex(s['delta'])}; {tex(s['theta_bar'])}]"
    rows.append(_definition_item(f"fig2.RF_theta_bar{sfx}", theta_bar, rigid, n,
                                 section, definitions=defs,
                                 keys=("fig2.RF_theta_bar",)))
    blocks: list[_Block] = [_Env(tuple(rows), starred=True)]
    for M, path in zip(rf.modes, paths, strict=True):
        i = M.i
        ms = mode(i)
        mrows: list[Emitted] = []
        if not approx:
            mrows.append(par(f"l_{i}", rf"\ell_{{{i}}}", M.l))
        mrows += [par(f"a_bar_{i}", names[f.a_bar[i - 1]], M.a_bar),
                  par(f"omega_z_sq_{i}", tex(f.omega_z[i - 1] ** 2, n),
                      M.omega_z_sq),
                  par(f"S_q_{i}", names[f.S_q[i - 1]], M.S_q),
                  _definition_item(f"fig2.RF_q_{i}{sfx}",
                                   rf"(RF)_b[{tex(s['delta'])}; {tex(ms.q)}]",
                                   path, n, section, definitions=defs,
                                   keys=(f"fig2.RF_q_{i}",))]
        blocks.append(rf"\noindent Bending mode {i}:")
        blocks.append(_Env(tuple(mrows), starred=True))
    blocks.append(r"\noindent Nozzle-actuator dynamics (from A2-5):")
    blocks.append(_Env(tuple(_pf_items(n, section, form, rf.PF_n,
                                       ("fig2.PF_n",) if approx else ())),
                       starred=True))
    return tuple(blocks)


def fig2(n: int, form: str = "exact") -> str:
    """The Fig. 2 relating parameters and functions as a LaTeX fragment.

    Parameters
    ----------
    n : int
        Number of bending modes.
    form : {"exact", "approx"}
        The exact forms (read off the regenerated A-2) or the paper's
        approximate forms (printed with ``\\approx``).

    Returns
    -------
    str
        ``align*`` environments: ``S_b[\\delta; \\ddot{\\theta}]``,
        ``\\omega_{z_0}^2``, ``(RF)_b[\\delta; \\bar{\\theta}]``, per mode
        ``\\ell_i``, ``\\bar{a}_i``, ``\\omega_{z_i}^2``, ``S_b[\\delta; q_i]``,
        ``(RF)_b[\\delta; q_i]`` (the functions in the parameter symbols), and
        ``(PF)_n[\\delta_a; \\delta]``; errata as footnotes.
    """
    return _render(_blocks_fig2(n, form))


# --------------------------------------------------------------------------
# Equation Summary 1


@dataclass(frozen=True)
class _StepNames:
    """Tags and labels of one step: ``1-3a`` (first) or ``1-7a, j = 2``."""

    eq: str
    j: int | None

    def tag(self, sub: str) -> str:
        base = f"{self.eq}{sub}"
        return base if self.j is None else f"{base}, $j = {self.j}$"

    def label(self, sub: str) -> str:
        base = f"{self.eq}{sub}"
        return base if self.j is None else f"{base}_{self.j}"


@cache
def _blocks_summary1(n: int) -> tuple[_Block, ...]:
    section = "1"
    s = booster_symbols()
    f = fig2_symbols(n)
    rf_name = rf"(RF)_b[{tex(s['delta'])}; \delta_c'']"
    total = rf_delta_c2(n)

    def path_index(term: sp.Expr) -> int:
        for i, sq in enumerate(f.S_q, start=1):
            if sq in term.free_symbols:
                return i
        return 0

    paths = sorted(sp.Add.make_args(total), key=path_index)
    blocks: list[_Block] = [
        r"\noindent The open-loop booster relating function with "
        r"$(PF)_{c_1} = (PF)_{c_3} = 1$, one path per mode:",
        _Env((_definition_item("1-1", rf_name, total, n, section, tag="1-1",
                               keys=("1-1",), order=paths),)),
    ]
    steps = successive(n)
    for st in steps:
        j = st.mode
        first = not st.included
        eq = "1-3" if first else "1-7"
        tag = _StepNames(eq, None if first else j).tag
        lab = _StepNames(eq, None if first else j).label
        A = sp.Function(f"A_{j}")(p)
        B = sp.Function(f"B_{j}")(p)
        K = sp.Symbol(f"K_{j}")
        Nj = sp.Function(f"N_{j}")(p)
        defs: dict[sp.Basic, sp.Expr] = {}
        A_expr = st.A
        if not first:
            N_prev = sp.Function(f"N_{st.included[-1]}")(p)
            A_expr = st.A.xreplace({st.N_prev: N_prev})
            if N_prev not in A_expr.atoms(sp.Function):
                raise RuntimeError(f"step {j}: A_j does not hold N_prev as a factor")
            defs[N_prev] = st.N_prev
        combo = A + K * B
        combo_tex = f"{tex(A, n)} + {tex(K * B, n)}"
        rows = (
            _definition_item(lab("a"), tex(A, n), A_expr, n, section,
                             tag=tag("a"), definitions=defs, keys=(f"{eq}a",)),
            _definition_item(lab("b"), tex(B, n), st.B, n, section, tag=tag("b"),
                             keys=(f"{eq}b",)),
            _definition_item(lab("c"), tex(K, n), st.K, n, section, tag=tag("c"),
                             keys=(f"{eq}c",)),
            _item(lab(""), sp.Mul(st.prefactor, combo, evaluate=False),
                  rf"{tex(st.prefactor, n)} \left[{combo_tex}\right]",
                  section, tag=tag(""), name=rf_name,
                  definitions={A: st.A, B: st.B, K: st.K}, keys=(eq,)),
            _definition_item(f"N_{j}", tex(Nj, n), combo, n, section,
                             definitions={A: st.A, B: st.B, K: st.K},
                             order=(A, K * B)),
        )
        done = ", ".join(str(i) for i in st.included)
        plural = "s" if len(st.included) > 1 else ""
        where = (f"mode {j} added to the rigid body" if first
                 else f"mode $j = {j}$ added to mode{plural} {done}")
        blocks.append(rf"\noindent Step {j}: {where}.")
        blocks.append(_Env(rows))
    return tuple(blocks)


def summary1(n: int) -> str:
    """Equation Summary 1 for ``n`` modes as a LaTeX fragment.

    Eq. 1-1 as the sum of the paths of Fig. 3, then for each step ``j`` (mode
    ``j`` added to the modes before it) ``A_j``, ``B_j``, ``K_j`` in the Fig. 2
    symbols (tags 1-3a, b, c for the first step, 1-7a, b, c with ``j`` for the
    others), ``(RF)_b = prefactor [A_j + K_j B_j]`` (1-3, 1-7) and
    ``N_j = A_j + K_j B_j``, the numerator the next step starts from.
    """
    return _render(_blocks_summary1(n))


# --------------------------------------------------------------------------
# document


def _all_blocks(n: int) -> list[tuple[str, tuple[_Block, ...]]]:
    return [("A-1", _blocks_A1(n)), ("A-2", _blocks_A2(n)),
            ("fig2.exact", _blocks_fig2(n, "exact")),
            ("fig2.approx", _blocks_fig2(n, "approx")),
            ("1", _blocks_summary1(n))]


def emitted(n: int) -> list[Emitted]:
    """Every item :func:`latex_document` prints for ``n`` modes, in order."""
    return [e for _, blocks in _all_blocks(n) for e in _items(blocks)]


_INTRO = (
    r"Generated by \texttt{booster-sym} from its own symbolic derivation "
    r"after Hofmann \& Kezer, \emph{Simplified Analysis of Flexible Booster "
    r"Flight Control Systems} (MIT Instrumentation Laboratory, 1962). Every "
    r"formula below is printed from an expression the engine computed: "
    r"Equation Summary A-1 as tagged terms, A-2 regenerated from A-1 by "
    r"eliminating $v, w, u_g, \psi_g$ and applying the paper's assumptions, "
    r"the Fig.~2 relating parameters and functions read off A-2, and "
    r"Equation Summary~1 built from them. A term is written as the paper "
    r"writes it, [coefficient]~variable. Footnotes give the recorded "
    r"disagreements with the printed report "
    r"(\texttt{booster\_sym/paper/errata.toml})."
)


def latex_document(n: int) -> str:
    """A standalone LaTeX article with all summaries for ``n`` bending modes.

    Sections: Equation Summary A-1, A-2, Fig. 2 exact, Fig. 2 approximate,
    Equation Summary 1. Needs only ``amsmath``, ``amssymb`` and ``geometry``.
    """
    modes_word = "bending mode" if n == 1 else "bending modes"
    parts = [
        r"\documentclass[10pt]{article}",
        r"\usepackage{amsmath}",
        r"\usepackage{amssymb}",
        r"\usepackage[margin=2cm]{geometry}",
        r"\allowdisplaybreaks",
        r"\emergencystretch=3em",
        rf"\title{{booster-sym: equation summaries for {n} {modes_word}}}",
        r"\author{}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        _INTRO,
        "",
    ]
    for key, blocks in _all_blocks(n):
        parts.append(rf"\section{{{_SECTIONS[key]}}}")
        if key == "1":
            parts.append(r"In the Fig.~2 parameter symbols; "
                         r"$D_i(p) = 1 + 2\zeta_i p/(\bar{a}_i \omega_i) + "
                         r"p^2/(\bar{a}_i \omega_i^2)$ is the denominator of "
                         r"mode $i$.")
            parts.append("")
        parts.append(_render(blocks))
    parts.append(r"\end{document}")
    return "\n".join(parts) + "\n"


def write_latex(n: int, out_dir: str | os.PathLike[str]) -> Path:
    """Write :func:`latex_document` to ``out_dir/booster_sym_n{n}.tex``.

    The file is written to a temporary file in ``out_dir`` and moved into
    place with ``os.replace``, so a reader never sees a partial file.

    Parameters
    ----------
    n : int
        Number of bending modes.
    out_dir : path-like
        Output folder (created if missing).

    Returns
    -------
    pathlib.Path
        The path of the ``.tex`` file.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    target = out / f"booster_sym_n{n}.tex"
    text = latex_document(n)
    fd, tmp = tempfile.mkstemp(dir=out, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


ENGINES: tuple[str, ...] = ("pdflatex", "lualatex")
"""TeX engines tried by :func:`compile_pdf`, in order."""


def compile_pdf(tex_path: str | os.PathLike[str], *, runs: int = 2,
                timeout: float = 300.0) -> Path | None:
    """Compile a ``.tex`` file with pdflatex (or lualatex) if one is installed.

    Runs the engine ``runs`` times with ``-interaction=nonstopmode
    -halt-on-error`` in the file's folder.

    Parameters
    ----------
    tex_path : path-like
        The ``.tex`` file.
    runs : int
        Number of passes (two resolve the footnote and tag references).
    timeout : float
        Seconds allowed for each pass.

    Returns
    -------
    pathlib.Path or None
        The PDF, or ``None`` when no TeX engine is on ``PATH``.

    Raises
    ------
    RuntimeError
        If a pass fails; the message holds the last lines of the log.
    """
    exe = next((w for w in map(shutil.which, ENGINES) if w), None)
    if exe is None:
        return None
    path = Path(tex_path).resolve()
    cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", path.name]
    for _ in range(max(1, runs)):
        try:
            res = subprocess.run(cmd, cwd=path.parent, capture_output=True,
                                 text=True, errors="replace", timeout=timeout,
                                 stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired as exc:
            raise RuntimeError(f"{Path(exe).name} timed out on {path}") from exc
        if res.returncode != 0:
            log = path.with_suffix(".log")
            text = (log.read_text("utf-8", errors="replace") if log.exists()
                    else res.stdout + res.stderr)
            tail = "\n".join(text.splitlines()[-30:])
            raise RuntimeError(f"{Path(exe).name} failed on {path} "
                               f"(exit {res.returncode}):\n{tail}")
    pdf = path.with_suffix(".pdf")
    if not pdf.exists():
        raise RuntimeError(f"{Path(exe).name} wrote no PDF for {path}")
    return pdf
