"""Safe reading of expressions written by booster-sym (``str()`` forms).

User text is never evaluated. :func:`parse_expression` tokenizes with sympy's
parser, refuses any name that is not a glossary symbol or an allowed function,
and binds ``I`` to the booster inertia symbol, not the imaginary unit.
"""

from __future__ import annotations

import re
from tokenize import TokenError

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

from booster_sym.symbolic.symbols import symbol

__all__ = ["parse_expression", "ExpressionError", "ALLOWED_FUNCTIONS"]

ALLOWED_FUNCTIONS = {"sqrt": sp.sqrt, "Eq": sp.Eq, "Rational": sp.Rational,
                     "Integer": sp.Integer, "Float": sp.Float}
_NAME = re.compile(r"(?<![0-9.])[A-Za-z_][A-Za-z0-9_]*")
_FORBIDDEN = re.compile(r"__|\.[A-Za-z_]|\[|\{|;|:|\blambda\b")


class ExpressionError(ValueError):
    """An expression that is malformed or names something not allowed."""


def parse_expression(text: str, extra: dict[str, sp.Basic] | None = None
                     ) -> sp.Basic:
    """Parse ``text`` into a sympy object using only whitelisted names.

    Parameters
    ----------
    text : str
        A ``str()`` form such as ``"-T*l_g/I"``.
    extra : dict, optional
        Additional allowed names, ``{name: sympy object}``; they take
        precedence over the glossary symbols.

    Returns
    -------
    sympy.Basic
        The expression (or, for an ``Eq(...)`` text, the equation), built from
        the glossary symbols.

    Raises
    ------
    ExpressionError
        For an unknown name, attribute access, or a syntax error.
    """
    if _FORBIDDEN.search(text):
        raise ExpressionError(f"not allowed in an expression: {text!r}")
    local: dict[str, object] = dict(ALLOWED_FUNCTIONS)
    if extra:
        local.update(extra)
    for name in set(_NAME.findall(text)):
        if name in local:
            continue
        try:
            local[name] = symbol(name)
        except KeyError:
            raise ExpressionError(f"unknown name {name!r} in {text!r}") from None
    try:
        return parse_expr(text, local_dict=local, global_dict={"Integer": sp.Integer,
                                                               "Float": sp.Float,
                                                               "Symbol": sp.Symbol,
                                                               "Rational": sp.Rational},
                          transformations=standard_transformations, evaluate=True)
    except (SyntaxError, TypeError, ValueError, TokenError) as err:
        raise ExpressionError(f"cannot parse {text!r}: {err}") from None
