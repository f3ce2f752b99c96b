"""One derivation, held as one object, and the one place that compiles it.

:class:`Derivation` is to booster-sym what ``KanesMethod`` is to
``sympy.physics.mechanics``: it holds the equations as data and hands out the
results of each stage as cached attributes (Equation Summary A-1, the
eliminated system, A-2 with the chosen assumptions, the Fig. 2 relating
functions, Summary 1), computing each only when asked.

It is also the only module that turns sympy expressions into numeric code.
Code generation writes plain Python arithmetic (no sympy, no numpy calls:
every compiled quantity is a rational function of the vehicle constants), so
the same compiled function evaluates floats, numpy arrays (broadcast) and
mpmath numbers; :mod:`booster_sym.numeric.cache` stores the source on disk.

Two compiled models exist:

* ``fig2-<form>``: the Fig. 2 parameters and path polynomials of the rigid
  body and of **one generic mode**. Under the three assumptions the relating
  functions of mode ``i`` depend only on the booster constants and mode
  ``i``'s own constants, so the one-mode derivation, vectorized over modes,
  serves every ``n`` (the ``n``-mode derivation is the check, in the tests);
* ``full-n<n>-...``: the Rosenbrock matrix coefficients of the (partly)
  unsimplified Equation Summary A-1 for ``n`` modes, one input and one output.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from functools import cached_property

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from booster_sym._base.levels import ALL_ASSUMPTIONS, INPUTS, OUTPUTS, check_assumptions
from booster_sym.symbolic.assumptions import apply_assumptions, assumption
from booster_sym.symbolic.eliminate import eliminate, equation_summary_A2
from booster_sym.symbolic.equations import (
    EquationSummary,
    booster_symbols,
    equation_summary_A1,
)
from booster_sym.symbolic.relating import (
    RelatingFunctions,
    polynomial_coefficients,
    relating_functions,
)
from booster_sym.symbolic.symbols import mode, modes, p

__all__ = ["Derivation", "fig2_source", "full_source", "ALL_ASSUMPTIONS",
           "RIGID_OUTPUTS", "MODE_OUTPUTS", "MODE_ARGUMENTS", "INPUTS", "OUTPUTS"]


RIGID_OUTPUTS = ("S_theta", "omega_z0_sq", "I_E", "rigid_num0", "rigid_num1",
                 "rigid_num2", "rigid_den0", "nozzle_den0", "nozzle_den1",
                 "nozzle_den2", "nozzle_num0", "nozzle_num1", "nozzle_num2")
"""What the compiled rigid-body function returns, in order: the Fig. 2
parameters, ``p^2 theta_bar/delta`` as numerator coefficients (constant first)
over a constant, and the denominator and numerator of ``(PF)_n`` (constant
first)."""

MODE_OUTPUTS = ("a_bar", "l", "omega_z_sq", "S_q", "num0", "num1", "num2",
                "den0", "den1", "den2")
"""What the compiled generic-mode function returns: the Fig. 2 parameters of
the mode and ``q_i/delta`` as numerator and denominator coefficients."""

MODE_ARGUMENTS = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")
"""Glossary base names of one mode's constants (vehicle-file keys)."""



class Derivation:
    """The derivation for ``n`` modes, one stage per cached attribute.

    Parameters
    ----------
    n : int
        Number of bending modes.
    assumptions : iterable of str, optional
        Names of the simplifying assumptions to apply (default: all three,
        which gives Equation Summary A-2).
    form : {"exact", "approx"}
        Which Fig. 2 forms :attr:`relating` holds: read off A-2, or the
        paper's approximate (≈) forms. The other form is derived only when
        :meth:`relating_form` asks for it.

    Examples
    --------
    >>> d = Derivation(1)
    >>> d.relating.omega_z0_sq
    T*(l_g*m + l_n*m_n)/(m*(I_n + l_g*l_n*m_n))
    """

    def __init__(self, n: int, assumptions: Iterable[str] = ALL_ASSUMPTIONS,
                 form: str = "exact") -> None:
        if n < 0:
            raise ValueError(f"number of modes must be >= 0, got {n}")
        if form not in ("exact", "approx"):
            raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")
        names = check_assumptions(assumptions)
        self.n = n
        self.assumptions = names
        self.form = form

    def __repr__(self) -> str:
        return (f"Derivation({self.n}, assumptions={self.assumptions!r}, "
                f"form={self.form!r})")

    @cached_property
    def A1(self) -> EquationSummary:
        """Equation Summary A-1, every term tagged by origin."""
        return equation_summary_A1(self.n)

    @cached_property
    def eliminated(self) -> EquationSummary:
        """A-1 with ``v, w, u_g, psi_g`` eliminated (no assumption applied)."""
        return eliminate(self.A1)

    @cached_property
    def simplified(self) -> EquationSummary:
        """The eliminated system with the chosen assumptions applied."""
        return apply_assumptions(self.eliminated,
                                 [assumption(a) for a in self.assumptions])

    @cached_property
    def A2(self) -> EquationSummary:
        """Equation Summary A-2 (with the chosen assumptions)."""
        return equation_summary_A2(self.n, [assumption(a) for a in self.assumptions])

    @property
    def complete(self) -> bool:
        """Whether all three assumptions are applied (Fig. 2 exists)."""
        return self.assumptions == ALL_ASSUMPTIONS

    @cached_property
    def relating(self) -> RelatingFunctions:
        """The Fig. 2 relating functions in this derivation's form."""
        return self.relating_form(self.form)

    def relating_form(self, form: str) -> RelatingFunctions:
        """The Fig. 2 relating functions in ``form`` ("exact" or "approx").

        Parameters
        ----------
        form : {"exact", "approx"}
            Read off A-2, or the paper's approximate (≈) forms.

        Returns
        -------
        RelatingFunctions
            The relating functions for this derivation's ``n`` modes.

        Raises
        ------
        ValueError
            Where not all three assumptions are applied: the rigid body is
            then coupled to the modes and Fig. 2 does not exist.
        """
        if not self.complete:
            raise ValueError("the Fig. 2 relating functions need all three "
                             f"assumptions; this derivation has {self.assumptions}")
        return relating_functions(self.n, form)

    @cached_property
    def summary1(self):
        """Equation Summary 1, one step per mode (``summary1.successive``)."""
        from booster_sym.symbolic.successive import successive

        return successive(self.n)

    def fig2_source(self) -> str:
        """Python source of the compiled Fig. 2 model (:func:`fig2_source`).

        Returns
        -------
        str
            The module source for this derivation's form (independent of
            ``n``: one generic mode serves every mode).
        """
        return fig2_source(self.form)

    def full_source(self, input: str = "delta", output: str = "delta_c2") -> str:
        """Python source of the compiled A-1 matrices (:func:`full_source`).

        Parameters
        ----------
        input : {"delta", "delta_a"}, default "delta"
            The input: the nozzle deflection, or the actuator output (the
            nozzle equation A1-9 is then kept).
        output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}, default "delta_c2"
            The output: the booster feedback ``delta_c''`` of Eq. 1-1, or one
            gyro's sensed rate.

        Returns
        -------
        str
            The module source for this derivation's ``n`` and assumptions.
        """
        return full_source(self.n, input, self.assumptions, output)


# --------------------------------------------------------------------------
# code generation


class _Printer(PythonCodePrinter):
    """Plain arithmetic; refuses anything that would need a math library."""

    def _print_Function(self, expr):  # pragma: no cover - guarded
        raise ValueError(f"cannot compile {expr}: only rational functions are")

    def _print_Pow(self, expr, rational=False):
        base, ex = expr.as_base_exp()
        if ex.is_Integer:
            if ex < 0:
                return f"1/({self._print(base ** -ex)})"
            return f"({self._print(base)})**{int(ex)}"
        raise ValueError(f"cannot compile {expr}: only rational functions are")

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"

    def _print_Integer(self, expr):
        return str(expr.p)


def _function(name: str, args: Sequence[sp.Symbol], exprs: Sequence[sp.Expr],
              argnames: Sequence[str]) -> str:
    """``def name(args): ... return (e0, e1, ...)`` with common subexpressions."""
    exprs = [sp.sympify(e) for e in exprs]
    for e in exprs:
        extra = e.free_symbols - set(args)
        if extra:
            raise ValueError(f"{name}: unexpected symbols {sorted(map(str, extra))}")
        if e.has(sp.zoo, sp.nan, sp.oo):
            raise ValueError(f"{name}: {e} is not finite")
    rename = {a: sp.Symbol(n) for a, n in zip(args, argnames, strict=True)}
    exprs = [e.xreplace(rename) for e in exprs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_c"), order="none")
    pr = _Printer()
    lines = [f"def {name}({', '.join(argnames)}):"]
    for sym, e in repl:
        lines.append(f"    {sym} = {pr.doprint(e)}")
    body = ", ".join(pr.doprint(e) for e in reduced)
    lines.append(f"    return ({body},)")
    return "\n".join(lines) + "\n"


def _booster_args() -> tuple[sp.Symbol, ...]:
    s = booster_symbols()
    return tuple(s[k] for k in ("T", "m", "I", "l_g", "m_n", "l_n", "I_n",
                                "omega_n", "zeta_n"))


def fig2_source(form: str = "exact") -> str:
    """Source of the compiled Fig. 2 model in ``form``.

    Defines ``BOOSTER_ARGUMENTS``, ``MODE_ARGUMENTS``, ``RIGID_OUTPUTS``,
    ``MODE_OUTPUTS`` and the functions ``rigid(*booster)`` and
    ``mode(*booster, *mode)`` (one generic mode), from the one-mode
    derivation.

    Parameters
    ----------
    form : {"exact", "approx"}, default "exact"
        The Fig. 2 form compiled (:func:`relating_functions`).

    Returns
    -------
    str
        Python module source: plain arithmetic, no imports.
    """
    rf = relating_functions(1, form)
    booster = _booster_args()
    M = rf.modes[0]
    ms = mode(1)
    # rigid: p^2 theta_bar/delta = num(p)/den with den a constant
    num, den = sp.fraction(sp.cancel(p**2 * rf.RF_theta_bar))
    rnum = polynomial_coefficients(num)
    rden = polynomial_coefficients(den)
    if len(rnum) != 3 or len(rden) != 1:
        raise ValueError("p^2 theta_bar/delta is not (a + b p + c p^2)/d")
    pnum, pden = sp.fraction(sp.cancel(rf.PF_n))
    nden, nnum = polynomial_coefficients(pden), polynomial_coefficients(pnum)
    if len(nden) != 3 or len(nnum) > 3:
        raise ValueError("(PF)_n is not (at most second order)/(second order)")
    nnum += [sp.Integer(0)] * (3 - len(nnum))
    rigid = [rf.S_theta, rf.omega_z0_sq, rf.I_E, *rnum, *rden, *nden, *nnum]
    qnum, qden = sp.fraction(sp.cancel(M.RF))
    mnum, mden = polynomial_coefficients(qnum), polynomial_coefficients(qden)
    mnum += [sp.Integer(0)] * (3 - len(mnum))
    if len(mnum) != 3 or len(mden) != 3:
        raise ValueError("q_i/delta is not second order over second order")
    # omega_z_sq is infinite where l_i = 0: compile num0/num2 as a quotient
    modev = [M.a_bar, M.l, M.omega_z_sq, M.S_q, *mnum, *mden]
    bnames = tuple(str(b) for b in booster)
    margs = tuple(ms.parameters)
    out = [
        f"# Fig. 2 model, form {form!r}: the rigid body and one generic mode",
        f"BOOSTER_ARGUMENTS = {bnames!r}",
        f"MODE_ARGUMENTS = {MODE_ARGUMENTS!r}",
        f"RIGID_OUTPUTS = {RIGID_OUTPUTS!r}",
        f"MODE_OUTPUTS = {MODE_OUTPUTS!r}",
        "",
        _function("rigid", booster, rigid, bnames),
        _function("mode", booster + margs, modev, bnames + MODE_ARGUMENTS),
    ]
    return "\n".join(out)


def _coeff_matrices(expr_rows, variables):
    """3 x N x M nested lists of p-coefficients (constant first)."""
    out = [[[sp.Integer(0)] * len(variables) for _ in expr_rows] for _ in range(3)]
    for r, row in enumerate(expr_rows):
        for c, var in enumerate(variables):
            e = sp.expand(row.get(var, 0))
            poly = sp.Poly(e, p)
            if poly.degree() > 2:
                raise ValueError(f"coefficient of {var} has degree > 2 in p")
            for k, coef in enumerate(reversed(poly.all_coeffs())):
                out[k][r][c] = coef
    return out


def full_matrices(n: int, input: str = "delta",
                  assumptions: Iterable[str] = (), output: str = "delta_c2"
                  ) -> tuple[list, tuple[str, ...], tuple[str, ...]]:
    """The symbolic Rosenbrock coefficient matrices of the (partly) unsimplified A-1.

    Parameters
    ----------
    n : int
        Number of bending modes.
    input : {"delta", "delta_a"}, default "delta"
        The input variable.
    assumptions : iterable of str, default ()
        Names of the assumptions applied after elimination (none: the full
        A-1).
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}, default "delta_c2"
        The output variable.

    Returns
    -------
    R : nested list, 3 x (N+1) x (N+1)
        ``R[k][row][col]``, constant first; the last row is the output, the
        last column the input (residual form).
    states : tuple of str
        The motion variables of the columns before the input
        (``a_z, alpha, theta, q_1 .. q_n`` and, for ``delta_a``, ``delta``).
    rows : tuple of str
        Equation labels.
    """
    if input not in INPUTS:
        raise ValueError(f"input must be one of {INPUTS}, got {input!r}")
    if output not in OUTPUTS:
        raise ValueError(f"output must be one of {OUTPUTS}, got {output!r}")
    chosen = [assumption(a) for a in assumptions]
    summary = apply_assumptions(eliminate(equation_summary_A1(n)), chosen)
    s = booster_symbols()
    ms = modes(n)
    states = [s["a_z"], s["alpha"], s["theta"]] + [M.q for M in ms]
    labels = ["A1-1", "A1-2", "A1-3"] + [f"A1-8_{M.i}" for M in ms]
    u = s["delta"]
    if input == "delta_a":
        states.append(s["delta"])
        labels.append("A1-9")
        u = s["delta_a"]
    rows = []
    for lab in labels:
        coeffs = summary[lab].coefficients()
        rows.append({v: sp.cancel(coeffs.get(v, 0)) for v in states + [u]})
    # output y = theta_ig + SR theta_dot_rg = theta_dot_ig/p + SR theta_dot_rg
    SR = s["SR_rd"]
    y: dict[sp.Symbol, sp.Expr] = {}
    weights = {"delta_c2": (("ig", 1 / p), ("rg", SR)),
               "theta_dot_rg": (("rg", 1),), "theta_dot_ig": (("ig", 1),)}[output]
    for gyro, weight in weights:
        eq = summary[f"A1-10.{gyro}"]
        for t in eq.solved(s[f"theta_dot_{gyro}"]):
            y[t.var] = y.get(t.var, 0) + sp.cancel(weight * t.coeff)
    variables = states + [u]
    M_rows = [{v: r.get(v, 0) for v in states} for r in rows]
    for r_new, r in zip(M_rows, rows, strict=True):
        r_new[u] = r.get(u, 0)  # the input column holds -b: residual form
    out_row = {v: sp.cancel(y.get(v, 0)) for v in variables}
    R = _coeff_matrices(M_rows + [out_row], variables)
    return R, tuple(v.name for v in states), tuple(labels)


def full_source(n: int, input: str = "delta", assumptions: Iterable[str] = (),
                output: str = "delta_c2") -> str:
    """Source of the compiled A-1 Rosenbrock matrices.

    Defines ``ARGUMENTS``, ``STATES``, ``ROWS``, ``SIZE`` and
    ``matrices(*ARGUMENTS)`` returning the ``3 * SIZE * SIZE`` entries flat
    (row-major, constant coefficient matrix first).

    Parameters
    ----------
    n : int
        Number of bending modes.
    input : {"delta", "delta_a"}, default "delta"
        The input: the nozzle deflection, or the actuator output (the nozzle
        equation A1-9 is then kept).
    assumptions : iterable of str, default ()
        Names of the assumptions applied after elimination (none: the full
        A-1).
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}, default "delta_c2"
        The output: the booster feedback ``delta_c''`` of Eq. 1-1, or one
        gyro's sensed rate.

    Returns
    -------
    str
        Python module source: plain arithmetic, no imports.
    """
    R, states, rows = full_matrices(n, input, assumptions, output)
    flat = [sp.sympify(e) for k in range(3) for row in R[k] for e in row]
    free: set[sp.Symbol] = set()
    for e in flat:
        free |= e.free_symbols
    free.discard(p)
    args = tuple(sorted(free, key=lambda x: x.name))
    names = tuple(a.name for a in args)
    out = [
        f"# A-1 Rosenbrock matrices: n = {n}, input {input!r}, output {output!r}, "
        f"assumptions {tuple(sorted(assumptions))!r}",
        f"ARGUMENTS = {names!r}",
        f"STATES = {states!r}",
        f"ROWS = {rows!r}",
        f"SIZE = {len(rows) + 1}",
        "",
        _function("matrices", args, flat, names),
    ]
    return "\n".join(out)
