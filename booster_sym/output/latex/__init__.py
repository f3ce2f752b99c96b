r"""LaTeX of the engine's symbolic results, in the paper's notation.

Every formula printed here is an expression the engine computed
(:mod:`booster_sym.symbolic.equations`, :mod:`booster_sym.symbolic.eliminate`,
:mod:`booster_sym.symbolic.relating`, :mod:`booster_sym.symbolic.successive`), turned
into LaTeX by
``sympy.latex`` with :func:`symbol_names`; nothing is typed in by hand. What
this package adds is layout:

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

One concept per module:

:mod:`~booster_sym.output.latex.typeset`
    Expressions in the paper's notation (:func:`tex`, :func:`symbol_names`)
    and cut into breakable row tokens (sympy).
:mod:`~booster_sym.output.latex.layout`
    Width estimate and row packing of LaTeX strings, :func:`strip_layout`,
    :func:`escape_text`, :func:`lossy_chars`, :func:`printable` (plain
    strings, no sympy).
:mod:`~booster_sym.output.latex.items`
    The registry :class:`Emitted` and the errata footnotes
    (:func:`errata_for`, :func:`footnote_text`).
:mod:`~booster_sym.output.latex.summaries`
    The fragments :func:`summary_A1`, :func:`summary_A2`, :func:`fig2`,
    :func:`summary1`, :func:`equation_latex` and :func:`emitted`.
:mod:`~booster_sym.output.latex.document`
    :func:`latex_document` and :func:`write_latex`.
:mod:`~booster_sym.output.latex.pdf`
    :func:`compile_pdf` and its :class:`TexError`, :func:`first_tex_error`,
    and :func:`text_plan`, the engine and escapes for a document's plain
    text (no sympy).

The names are imported from their modules on first use, so that
``from booster_sym.output.latex import compile_pdf, escape_text, text_plan`` does
not import sympy.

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

from importlib import import_module
from typing import Any

__all__ = [
    "Emitted",
    "symbol_names",
    "tex",
    "strip_layout",
    "escape_text",
    "lossy_chars",
    "printable",
    "equation_latex",
    "summary_A1",
    "summary_A2",
    "fig2",
    "summary1",
    "compensation_functions",
    "emitted",
    "errata_for",
    "footnote_text",
    "latex_document",
    "write_latex",
    "compile_pdf",
    "first_tex_error",
    "TexError",
    "TextPlan",
    "text_plan",
    "TEXT_ERRATA_ITEMS",
]

_HOME = {
    "symbol_names": "typeset",
    "tex": "typeset",
    "BUDGET": "layout",
    "strip_layout": "layout",
    "escape_text": "layout",
    "lossy_chars": "layout",
    "printable": "layout",
    "Emitted": "items",
    "errata_for": "items",
    "footnote_text": "items",
    "TEXT_ERRATA_ITEMS": "items",
    "equation_latex": "summaries",
    "summary_A1": "summaries",
    "summary_A2": "summaries",
    "fig2": "summaries",
    "summary1": "summaries",
    "compensation_functions": "summaries",
    "emitted": "summaries",
    "latex_document": "document",
    "write_latex": "document",
    "ENGINES": "pdf",
    "compile_pdf": "pdf",
    "first_tex_error": "pdf",
    "TexError": "pdf",
    "TextPlan": "pdf",
    "text_plan": "pdf",
}
"""Public name -> the module of this package that defines it."""


def __getattr__(name: str) -> Any:
    """Import a public name from its module on first use (PEP 562)."""
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f"{__name__}.{home}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_HOME))
