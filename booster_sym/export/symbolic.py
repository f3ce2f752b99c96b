"""The symbolic side of the exports: ``sympy.physics.control`` objects.

:func:`to_sympy` writes a :class:`~booster_sym.numeric.zpk.ZPK` as a
``TransferFunction`` in ``p`` kept in real linear and quadratic factors;
:func:`symbolic_transfer_function` turns the engine's symbolic relating
functions (:func:`booster_sym.symbolic.relating.relating_functions`) into
``TransferFunction`` objects.

This is the only export module that imports sympy.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import sympy as sp

from booster_sym.export.functions import check_form
from booster_sym.numeric.zpk import ZPK, split_roots
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import p as p_symbol

__all__ = ["to_sympy", "symbolic_transfer_function"]


def _sympy_poly(roots: Iterable[complex], var: sp.Symbol) -> sp.Expr:
    """Product of real linear and quadratic factors of conjugate roots."""
    reals, pairs = split_roots(roots)
    factors: list[sp.Expr] = [var - sp.Float(r) for r in reals]
    factors += [var**2 - sp.Float(2 * z.real) * var + sp.Float(z.real**2 + z.imag**2)
                for z in pairs]
    return sp.Mul(*factors)


def to_sympy(zpk: ZPK, var: sp.Symbol = p_symbol) -> Any:
    """Convert to ``sympy.physics.control.TransferFunction`` in ``p``.

    Parameters
    ----------
    zpk : ZPK
    var : sympy.Symbol, default booster_sym.symbolic.symbols.p
        The Laplace variable.

    Returns
    -------
    sympy.physics.control.TransferFunction
        Numerator ``gain * prod(factors)`` and denominator ``prod(factors)``,
        kept factored into real linear and quadratic factors with float
        coefficients.
    """
    from sympy.physics.control import TransferFunction

    num = sp.Float(zpk.gain) * _sympy_poly(zpk.zeros, var)
    return TransferFunction(num, _sympy_poly(zpk.poles, var), var)


def symbolic_transfer_function(expr: str | sp.Expr, n: int = 0,
                               form: str = "exact") -> Any:
    """A symbolic relating function as ``sympy.physics.control.TransferFunction``.

    Parameters
    ----------
    expr : str or sympy.Expr
        A rational expression in ``p`` (e.g. a value of
        :meth:`booster_sym.symbolic.relating.RelatingFunctions.functions` or
        :meth:`~booster_sym.symbolic.relating.RelatingFunctions.RF_delta_c2`), or the
        name of one: ``"RF_theta_bar"``, ``"RF_q_i"``, ``"PF_n"``,
        ``"RF_delta_c2"``.
    n : int, default 0
        Number of bending modes (used only to look up a name).
    form : {"exact", "approx"}
        Form of the relating functions looked up by name.

    Returns
    -------
    sympy.physics.control.TransferFunction
        In ``booster_sym.symbolic.symbols.p``, numerator and denominator from
        :func:`sympy.together` (not expanded or cancelled).
    """
    from sympy.physics.control import TransferFunction

    if isinstance(expr, str):
        check_form(form)
        rf = relating_functions(int(n), form)
        table = dict(rf.functions())
        if expr == "RF_delta_c2":
            e = rf.RF_delta_c2()
        elif expr in table:
            e = table[expr]
        else:
            raise ValueError(f"no relating function {expr!r} for {n} modes; choose "
                             f"from {', '.join([*table, 'RF_delta_c2'])}")
    else:
        e = sp.sympify(expr)
    num, den = sp.fraction(sp.together(e))
    return TransferFunction(num, den, p_symbol)
