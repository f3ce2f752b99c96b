"""The Fig. 2 relating functions and parameters, read off Summary A-2.

Everything here is computed from the regenerated Equation Summary A-2
(:func:`booster_sym.symbolic.eliminate.equation_summary_A2`), never typed in:

* ``(RF)_b[delta; theta_bar] = S_theta (1 + p^2/omega_z0^2) / p^2``: from A2-3
  and the second line of A2-6, ``S_theta`` (the paper's
  ``S_b[delta; theta'']``) is the static gain of ``p^2 theta_bar / delta`` and
  ``omega_z0^2`` the ratio of its constant to its ``p^2`` coefficient;
  ``I_E = -I x`` (that ``p^2`` coefficient);
* ``(RF)_b[delta; q_i] = S_qi (1 + p^2/omega_zi^2) / (1 + 2 zeta_i p/(a_bar_i
  omega_i) + p^2/(a_bar_i omega_i^2))``: from A2-4; ``a_bar_i`` is the ratio of
  the denominator's constant to ``m omega_i^2``, ``l_i = -N_2/m_n`` from the
  numerator's ``p^2`` coefficient ``N_2``;
* ``(PF)_n[delta_a; delta]`` from A2-5.

The paper's approximate ("≈") forms are generated mechanically as the leading
term for a booster whose mass and inertia dominate: substitute
``m -> m/epsilon``, ``I -> I/epsilon``, keep the leading power of
``epsilon`` and set ``epsilon = 1``. Small are then the nozzle-to-booster
ratios ``m_n l_n/(m l_g)``, ``I_E/I`` and the thrust-to-stiffness ratio
``T phi_gi lambda_gi/(m omega_i^2)`` (see ``booster_sym/paper/errata.toml``,
record ``approx-forms``).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache

import sympy as sp

from booster_sym.symbolic.assumptions import ASSUMPTIONS
from booster_sym.symbolic.eliminate import equation_summary_A2
from booster_sym.symbolic.equations import EquationSummary, booster_symbols
from booster_sym.symbolic.symbols import epsilon, mode, p

__all__ = [
    "ModeRelating",
    "RelatingFunctions",
    "relating_functions",
    "transfer",
    "approximate",
    "polynomial_coefficients",
    "mode_denominator",
]


def transfer(summary: EquationSummary, output: sp.Symbol,
             input: sp.Symbol) -> sp.Expr:
    """Transfer function ``output / input`` of a decoupled summary.

    Each equation of ``summary`` is read as *principal = sum of others*;
    the ratio is found by back-substitution, which is exact for the simplified
    (triangular) A-2 system.

    Parameters
    ----------
    summary : EquationSummary
        A summary whose equations, each solved for its principal variable,
        form an acyclic (triangular) system, such as A-2.
    output : sympy.Symbol
        The variable whose response is wanted; it must have an equation.
    input : sympy.Symbol
        The driving variable; any other variable without an equation is taken
        as zero.

    Returns
    -------
    sympy.Expr
        ``output / input`` as a cancelled rational function of ``p``.

    Raises
    ------
    ValueError
        If the equations are coupled in a cycle or ``output`` has no equation.
    """
    solved = {}
    for e in summary.equations:
        principal = e.principal()
        solved.setdefault(principal, e.solved(principal))

    memo: dict[sp.Symbol, sp.Expr] = {input: sp.Integer(1)}
    active: set[sp.Symbol] = set()

    def ratio(var: sp.Symbol) -> sp.Expr:
        if var in memo:
            return memo[var]
        if var not in solved:
            return sp.Integer(0)  # another independent input (e.g. delta_a)
        if var in active:
            raise ValueError(f"{summary.name}: {var} is coupled in a cycle")
        active.add(var)
        memo[var] = sp.cancel(sp.Add(*(t.coeff * ratio(t.var)
                                       for t in solved[var])))
        active.discard(var)
        return memo[var]

    if output not in solved:
        raise ValueError(f"{summary.name}: no equation for {output}")
    return ratio(output)


def mode_denominator(i: int, a_bar: sp.Expr) -> sp.Expr:
    """``D_i(p) = 1 + 2 zeta_i p/(a_bar_i omega_i) + p^2/(a_bar_i omega_i^2)``.

    The one definition of a mode's denominator (Fig. 2), for ``a_bar_i`` given
    as an expression (exact or approximate) or as the Fig. 2 symbol.

    Parameters
    ----------
    i : int
        Mode number (1-based).
    a_bar : sympy.Expr
        ``a_bar_i``, the dimensionless thrust modification of the mode's
        stiffness (an expression or the symbol itself).

    Returns
    -------
    sympy.Expr
        ``D_i(p)``, dimensionless, 1 at ``p = 0``.
    """
    M = mode(i)
    return 1 + 2 * M.zeta * p / (a_bar * M.omega) + p**2 / (a_bar * M.omega**2)


def polynomial_coefficients(expr: sp.Expr) -> list[sp.Expr]:
    """Coefficients of a polynomial in ``p``, constant first.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``p`` (after expansion).

    Returns
    -------
    list of sympy.Expr
        ``[c_0, c_1, ..., c_d]`` of ``sum c_k p^k``, ``d`` the degree.
    """
    poly = sp.Poly(sp.expand(expr), p)
    return list(reversed(poly.all_coeffs()))


def approximate(expr: sp.Expr) -> sp.Expr:
    """The paper's approximate form: the leading term for a dominant booster.

    Substitutes ``m -> m/epsilon`` and ``I -> I/epsilon``, keeps the leading
    term of the series in ``epsilon`` at ``epsilon = 0`` and sets
    ``epsilon = 1``. A quantity free of ``m`` and ``I`` (such as ``l_i``) is
    unchanged.

    Parameters
    ----------
    expr : sympy.Expr
        An exact Fig. 2 parameter or polynomial, in the glossary symbols.

    Returns
    -------
    sympy.Expr
        Its leading term, factored.
    """
    s = booster_symbols()
    scaled = expr.subs({s["m"]: s["m"] / epsilon, s["I"]: s["I"] / epsilon},
                       simultaneous=True)
    lead = sp.cancel(scaled).as_leading_term(epsilon)
    return sp.factor(sp.cancel(lead.subs(epsilon, 1)))


@dataclass(frozen=True)
class ModeRelating:
    """Fig. 2 parameters of bending mode ``i`` (exact or approximate).

    Attributes
    ----------
    i : int
        Mode number (1-based).
    l : sympy.Expr
        ``l_i``.
    a_bar : sympy.Expr
        ``a_bar_i``, the thrust modification of the bending stiffness.
    omega_z_sq : sympy.Expr
        ``omega_zi^2``, the mode's tail-wags-dog frequency squared
        (``zoo`` where ``l_i = 0``).
    S_q : sympy.Expr
        ``S_b[delta; q_i]``.
    RF : sympy.Expr
        ``(RF)_b[delta; q_i]`` as a rational function of ``p``.
    """

    i: int
    l: sp.Expr
    a_bar: sp.Expr
    omega_z_sq: sp.Expr
    S_q: sp.Expr
    RF: sp.Expr

    def denominator(self) -> sp.Expr:
        """``1 + 2 zeta_i p/(a_bar_i omega_i) + p^2/(a_bar_i omega_i^2)``.

        Returns
        -------
        sympy.Expr
            :func:`mode_denominator` of this mode with its ``a_bar_i``.
        """
        return mode_denominator(self.i, self.a_bar)


@dataclass(frozen=True)
class RelatingFunctions:
    """The Fig. 2 relating functions and parameters for ``n`` modes.

    Attributes
    ----------
    form : str
        ``"exact"`` (the A-2 model) or ``"approx"`` (the paper's ≈ forms).
    n_modes : int
        Number of bending modes.
    S_theta, omega_z0_sq, I_E : sympy.Expr
        ``S_b[delta; theta'']``, ``omega_z0^2`` and ``I_E``.
    RF_theta_bar : sympy.Expr
        ``(RF)_b[delta; theta_bar]``.
    modes : tuple of ModeRelating
        The parameters of modes 1..n, in order.
    PF_n : sympy.Expr
        ``(PF)_n[delta_a; delta]``.
    """

    form: str
    n_modes: int
    S_theta: sp.Expr
    omega_z0_sq: sp.Expr
    I_E: sp.Expr
    RF_theta_bar: sp.Expr
    modes: tuple[ModeRelating, ...]
    PF_n: sp.Expr

    def parameters(self) -> dict[str, sp.Expr]:
        """Flat ``{name: expr}`` of the Fig. 2 parameters.

        Returns
        -------
        dict of str to sympy.Expr
            ``S_theta, omega_z0_sq, I_E`` and per mode ``a_bar_i, l_i,
            omega_z_sq_i, S_q_i``.
        """
        out = {"S_theta": self.S_theta, "omega_z0_sq": self.omega_z0_sq,
               "I_E": self.I_E}
        for M in self.modes:
            out.update({f"a_bar_{M.i}": M.a_bar, f"l_{M.i}": M.l,
                        f"omega_z_sq_{M.i}": M.omega_z_sq, f"S_q_{M.i}": M.S_q})
        return out

    def functions(self) -> dict[str, sp.Expr]:
        """``{name: expr}`` of the relating functions in ``p``.

        Returns
        -------
        dict of str to sympy.Expr
            ``RF_theta_bar``, ``PF_n`` and ``RF_q_i`` for each mode.
        """
        out = {"RF_theta_bar": self.RF_theta_bar, "PF_n": self.PF_n}
        out.update({f"RF_q_{M.i}": M.RF for M in self.modes})
        return out

    def RF_delta_c2(self) -> sp.Expr:
        """``(RF)_b[delta; delta_c'']`` of Eq. 1-1, built from these functions.

        ``theta_ig/delta + (SR)_rd theta_dot_rg/delta`` with the gyro outputs
        of A2-6: ``theta_bar (1 + (SR)_rd p) - sum_i (lambda_ig_i +
        (SR)_rd p lambda_rg_i) q_i``.

        Returns
        -------
        sympy.Expr
            The open-loop booster relating function, a rational function of
            ``p`` (not cancelled).
        """
        SR = booster_symbols()["SR_rd"]
        out = self.RF_theta_bar * (1 + SR * p)
        for M in self.modes:
            ms = mode(M.i)
            out -= (ms.lambda_ig + SR * p * ms.lambda_rg) * M.RF
        return out


def _exact(summary: EquationSummary) -> RelatingFunctions:
    s = booster_symbols()
    delta, theta_bar = s["delta"], s["theta_bar"]
    rf_bar = transfer(summary, theta_bar, delta)
    N = polynomial_coefficients(sp.cancel(p**2 * rf_bar))
    if len(N) != 3 or sp.simplify(N[1]) != 0:
        raise ValueError(f"p^2 theta_bar/delta is not of the form a + b p^2: {N}")
    S_theta = sp.factor(N[0])
    omega_z0_sq = sp.factor(N[0] / N[2])
    I_E = sp.factor(-s["I"] * N[2])
    mode_out = []
    for i in range(1, summary.n_modes + 1):
        M = mode(i)
        eq = summary[f"A2-4_{i}"]
        D = polynomial_coefficients(eq.coefficient(M.q))
        Nq = polynomial_coefficients(-eq.coefficient(delta))
        if len(D) != 3 or len(Nq) != 3 or sp.simplify(Nq[1]) != 0:
            raise ValueError(f"A2-4_{i} is not second order over (a + b p^2)")
        a_bar = sp.factor(D[0] / (D[2] * M.omega**2))
        S_q = sp.factor(Nq[0] / D[0])
        omega_z_sq = sp.factor(Nq[0] / Nq[2])
        l_i = sp.factor(-Nq[2] / s["m_n"])
        RF = S_q * (1 + p**2 / omega_z_sq) / mode_denominator(i, a_bar)
        mode_out.append(ModeRelating(i, l_i, a_bar, omega_z_sq, S_q, RF))
    PF_n = transfer(summary, delta, s["delta_a"])
    rf_theta = S_theta * (1 + p**2 / omega_z0_sq) / p**2
    return RelatingFunctions("exact", summary.n_modes, S_theta, omega_z0_sq, I_E,
                             rf_theta, tuple(mode_out), PF_n)


def _approx(exact: RelatingFunctions) -> RelatingFunctions:
    S_theta = approximate(exact.S_theta)
    omega_z0_sq = approximate(exact.omega_z0_sq)
    mode_out = []
    for M in exact.modes:
        a_bar, S_q = approximate(M.a_bar), approximate(M.S_q)
        omega_z_sq = approximate(M.omega_z_sq)
        RF = S_q * (1 + p**2 / omega_z_sq) / mode_denominator(M.i, a_bar)
        mode_out.append(ModeRelating(M.i, approximate(M.l), a_bar, omega_z_sq,
                                     S_q, RF))
    num, den = sp.fraction(sp.cancel(exact.PF_n))
    PF_n = sp.cancel(approximate(num) / approximate(den))
    return RelatingFunctions("approx", exact.n_modes, S_theta, omega_z0_sq,
                             approximate(exact.I_E),
                             S_theta * (1 + p**2 / omega_z0_sq) / p**2,
                             tuple(mode_out), PF_n)


@cache
def _relating(n: int, assumption_names: tuple[str, ...]) -> tuple[
        RelatingFunctions, RelatingFunctions]:
    chosen = tuple(a for a in ASSUMPTIONS if a.name in assumption_names)
    exact = _exact(equation_summary_A2(n, chosen))
    return exact, _approx(exact)


def relating_functions(n: int, form: str = "exact",
                       assumptions: Iterable[str] = tuple(a.name for a in ASSUMPTIONS)
                       ) -> RelatingFunctions:
    """The Fig. 2 relating functions for ``n`` bending modes.

    Parameters
    ----------
    n : int
        Number of bending modes.
    form : {"exact", "approx"}
        ``"exact"``: read off the regenerated A-2; ``"approx"``: the paper's
        approximate (≈) forms.
    assumptions : iterable of str
        Names of the assumptions (default all three, which gives A-2).

    Returns
    -------
    RelatingFunctions
        The parameters and functions in the chosen form (cached per ``n`` and
        set of assumptions).
    """
    if form not in ("exact", "approx"):
        raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")
    exact, approx = _relating(n, tuple(sorted(assumptions)))
    return exact if form == "exact" else approx
