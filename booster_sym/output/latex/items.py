r"""The registry of printed items and their errata footnotes.

Every printed item is kept as ``Emitted(label, expr, tex, ...)``: the
expression the LaTeX was printed from, the LaTeX exactly as it appears in the
document, and the definitions of any stand-in (a Fig. 2 parameter symbol,
``N_{j-1}(p)``, ``A_j(p)`` ...), so that a test can parse the LaTeX back or
evaluate the expression against the engine. The recorded errata of
``booster_sym/paper/errata.toml`` are attached to the items they concern
(:func:`errata_for`) and rendered as footnotes (:func:`_render`).

Notes
-----
Footnotes inside ``align`` lose their text (the cells are typeset in boxes),
so an erratum is set as ``\footnotemark`` after its row's tag
(``\tag*{(A2-6)\footnotemark}``) and its
``\footnotetext{Printed: ...; derived: ... (erratum <id>).}`` right after
the environment. Each erratum is footnoted once per fragment, at the first
item it covers.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import sympy as sp

from booster_sym.output.latex.layout import (
    _CONT,
    BUDGET,
    _layout,
    _pack,
    _width,
    escape_text,
)
from booster_sym.output.latex.typeset import _expr_tokens, _side_tokens
from booster_sym.paper.check import Erratum, load_errata
from booster_sym.symbolic.equations import Equation

__all__ = ["Emitted", "errata_for", "footnote_text", "TEXT_ERRATA_ITEMS"]

TEXT_ERRATA_ITEMS: dict[str, tuple[str, ...]] = {
    "fig2-RF_theta-label": ("fig2.RF_theta_bar", "fig2.RF_theta_bar.approx"),
    "approx-forms": ("fig2.S_theta.approx", "fig2.omega_z0_sq.approx",
                     "fig2.PF_n.approx"),
}
"""Errata without item keys whose ``where`` names a Fig. 2 item, not an
equation label: erratum id -> item labels the footnote is attached to.
(Text-only errata whose ``where`` names an equation label, such as
``Eq. A2-6``, are attached by that label.)"""


# --------------------------------------------------------------------------
# the registry


@dataclass(frozen=True)
class Emitted:
    r"""One printed item: what was printed, and from what.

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
        ``\\``, ``\notag``, ``\quad``); :func:`strip_layout` gives one-line
        math. For an equation it is ``lhs &= rhs``; for a definition the right
        side only.
    section : str
        ``"A-1"``, ``"A-2"``, ``"fig2.exact"``, ``"fig2.approx"`` or ``"1"``.
    tag : str or None
        Printed equation label (``\tag``), ``None`` if untagged.
    name : str
        LaTeX of the defined quantity (empty for an equation).
    relation : str
        ``"="`` or ``"\approx"``.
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
        """``expr`` with the stand-ins replaced by their definitions.

        An equation stays an unevaluated ``Eq``.

        Returns
        -------
        sympy.Basic
        """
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
        with :meth:`booster_sym.paper.check.Erratum.covers`.
    tag : str, optional
        The printed label (``"A2-6"``); an erratum without keys whose
        ``where`` names it (``"Eq. A2-6, second line"``) is included.
    label : str, optional
        The item label, looked up in :data:`TEXT_ERRATA_ITEMS`.

    Returns
    -------
    tuple of booster_sym.paper.check.Erratum
        In the order of the errata file.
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
    """``Printed: <printed>; derived: <derived> (erratum <id>).``, escaped.

    Parameters
    ----------
    e : booster_sym.paper.check.Erratum

    Returns
    -------
    str
        LaTeX text (:func:`escape_text`).
    """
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
    r"""Blocks as LaTeX, each erratum footnoted once (at its first item).

    A row's footnote marks follow its tag, ``\tag*{(A2-6)\footnotemark}``
    (``\tag*{\footnotemark}`` for an untagged row); in an environment with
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
