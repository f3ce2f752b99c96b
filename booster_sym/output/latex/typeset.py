"""Typesetting of engine expressions in the paper's notation.

Every formula is an expression the engine computed, turned into LaTeX by
``sympy.latex`` with :func:`symbol_names`; nothing is typed in by hand. An
equation term is written as the paper writes it, ``[coefficient] variable``,
and a side too wide for a row is cut into breakable :class:`_Token` s
(between terms, between the addends of a long bracketed coefficient, or the
factors of a long product) for :mod:`booster_sym.output.latex.layout` to pack.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import cache

import sympy as sp

from booster_sym.output.latex.layout import _Token, _width
from booster_sym.symbolic.successive import fig2_symbols
from booster_sym.symbolic.symbols import glossary, mode

__all__ = ["symbol_names", "tex"]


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
    r"""The paper's notation for every symbol the engine uses with ``n`` modes.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    dict of sympy.Symbol to str
        The glossary symbols (booster, aero, variables, modes ``1..n``) mapped
        to :attr:`booster_sym.symbolic.symbols.SymbolInfo.latex`, and the Fig. 2
        parameter symbols of :func:`booster_sym.symbolic.successive.fig2_symbols`:
        ``S_theta`` -> ``S_b[\delta; \ddot{\theta}]``, ``omega_z0`` ->
        ``\omega_{z_0}``, ``a_bar_i`` -> ``\bar{a}_i``, ``omega_z_i`` ->
        ``\omega_{z_i}``, ``S_q_i`` -> ``S_b[\delta; q_i]``. The symbol named
        ``I`` (the inertia) maps to ``I``.
    """
    return dict(_symbol_names(n))


@cache
def _print_names(n: int) -> dict[sp.Symbol, str]:
    r"""The names of :func:`symbol_names` as the printer uses them.

    A notation made of several factors (``C_{N_\alpha} q S``,
    ``g \cos\beta``) is parenthesized so that it cannot merge with its
    neighbours in a product.
    """
    return {s: f"({name})" if _is_product(name) else name
            for s, name in _symbol_names(n).items()}


def _is_product(notation: str) -> bool:
    r"""Whether a notation is several juxtaposed factors, like ``g \cos\beta``.

    That is, it has a space outside any bracket or brace.
    """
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

    Returns
    -------
    str
        LaTeX math (without ``$``).
    """
    n = _modes_in(expr) if n is None else max(n, _modes_in(expr))
    if isinstance(expr, sp.Symbol) and expr in _symbol_names(n):
        return _symbol_names(n)[expr]  # alone: no grouping parentheses needed
    return sp.latex(expr, symbol_names=_print_names(n))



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
    r"""Tokens of a product printed factor by factor (``\times`` on a new row)."""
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
    """Whether to print ``expr`` as ``-(...)``.

    True for a negative product, or a sum that is mostly negative and whose
    first printed addend is negative.
    """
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
