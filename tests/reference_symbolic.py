"""Independent reference: the engine's symbolic relating functions, lambdified.

A second route for the numeric relating functions (the compiled Fig. 2 model,
the exports): sympy's own ``lambdify`` of the n-mode symbolic expressions of
:mod:`booster_sym.symbolic.relating`, with nothing shared with the compiled model but
the symbolic derivation. Test-only; the library compiles in one place
(:mod:`booster_sym.symbolic.derivation`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import p as p_symbol


@cache
def _symbolic_functions(n: int, form: str) -> tuple[tuple[sp.Symbol, ...],
                                                     dict[str, Callable[..., Any]]]:
    """Lambdified symbolic relating functions ``f(p, *args)``, and ``args``."""
    rf = relating_functions(n, form)
    exprs = dict(rf.functions())
    exprs["RF_delta_c2"] = rf.RF_delta_c2()
    free: set[sp.Symbol] = set()
    for e in exprs.values():
        free |= e.free_symbols
    free.discard(p_symbol)
    args = tuple(sorted(free, key=lambda s: s.name))
    fns = {k: sp.lambdify((p_symbol, *args), e, modules="numpy")
           for k, e in exprs.items()}
    return args, fns


def symbolic_function(name: str, n: int, form: str = "exact"
                      ) -> Callable[[complex | np.ndarray, Any], Any]:
    """The engine's symbolic relating function ``name`` as ``f(pv, model)``.

    Parameters
    ----------
    name : str
        ``"RF_theta_bar"``, ``"RF_q_i"``, ``"PF_n"`` or ``"RF_delta_c2"``
        (the last one in the sum form of
        :meth:`booster_sym.symbolic.relating.RelatingFunctions.RF_delta_c2`).
    n : int
        Number of bending modes.
    form : {"exact", "approx"}

    Returns
    -------
    callable
        ``f(pv, model)``, evaluated with numpy (``pv`` may be an array);
        ``model`` is a :class:`~booster_sym.numeric.model.BoosterModel` of one vehicle
        or its glossary values (:meth:`BoosterModel.values`).
    """
    args, fns = _symbolic_functions(int(n), form)
    if name not in fns:
        raise ValueError(f"no relating function {name!r}; choose from "
                         f"{', '.join(fns)}")
    fn = fns[name]

    def f(pv: complex | np.ndarray, model: Any) -> Any:
        values: Mapping[str, float] = (model if isinstance(model, Mapping)
                                       else model.values())
        x = np.asarray(pv, dtype=complex)
        return fn(x, *[float(values[a.name]) for a in args])

    return f


