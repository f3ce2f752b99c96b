"""Equation Summary 1: (RF)_b[delta; delta_c''], A_j, B_j, K_j for any order.

The open-loop booster relating function of Fig. 3 with ``(PF)_c1 = (PF)_c3 =
1`` (Eq. 1-1) is the rigid-body path plus one parallel path per bending mode,

    (RF)_b = S_theta (1 + p^2/omega_z0^2)(1 + (SR)_rd p)/p^2
             - sum_i S_qi (1 + p^2/omega_zi^2)(lambda_igi + (SR)_rd lambda_rgi p)/D_i,

    D_i(p) = 1 + 2 zeta_i p/(a_bar_i omega_i) + p^2/(a_bar_i omega_i^2),

so that ``(RF)_b = S_theta N(p) / (p^2 prod_i D_i)`` with the numerator
``N(p)`` of degree ``2n + 3`` and ``N(0) = 1``. Adding mode ``j`` to the
modes already included (Eqs. 1-7, 1-8)::

    A_j = D_j N_prev,
    B_j = p^2 (1 + p^2/omega_zj^2)(1 + (SR)_rd (lambda_rgj/lambda_igj) p)
          prod_(i included) D_i,
    K_j = -lambda_igj S_qj / S_theta,       N_new = A_j + K_j B_j.

Everything is built here in the Fig. 2 *parameters as symbols*
(:func:`fig2_symbols`), which is how the paper writes Summary 1; use
:func:`in_primary_symbols` to express a result in the vehicle constants.
With compensation in the gyro paths (Appendix B, Eq. B1-1),
``(PF)_c1 = N_1/D_1`` (rate path) and ``(PF)_c3 = N_3/D_3`` (integrating path)
replace ``(1 + (SR)_rd p)`` by ``N_3 D_1 + (SR)_rd p N_1 D_3`` and the prefactor
gains ``1/(D_1 D_3)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from booster_sym.symbolic.equations import booster_symbols
from booster_sym.symbolic.relating import mode_denominator as relating_mode_denominator
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import mode, p

__all__ = [
    "Fig2Symbols",
    "fig2_symbols",
    "fig2_substitutions",
    "in_primary_symbols",
    "mode_denominator",
    "rf_delta_c2",
    "numerator",
    "Step",
    "successive",
    "Compensation",
]


@dataclass(frozen=True)
class Fig2Symbols:
    """The Fig. 2 parameters of ``n`` modes as plain positive/real symbols.

    Attributes
    ----------
    S_theta : sympy.Symbol
        ``S_b[delta; theta'']``, the rigid-body gain (1/s^2), real and
        nonzero.
    omega_z0 : sympy.Symbol
        The rigid-body tail-wags-dog frequency ``omega_z0`` (rad/s), positive.
    a_bar : tuple of sympy.Symbol
        ``a_bar_1 .. a_bar_n``, the dimensionless thrust modifications of the
        mode stiffnesses, real and nonzero.
    omega_z : tuple of sympy.Symbol
        ``omega_z_1 .. omega_z_n``, the modes' tail-wags-dog frequencies
        (rad/s), positive.
    S_q : tuple of sympy.Symbol
        ``S_q_1 .. S_q_n``, the gains ``S_b[delta; q_i]`` (m/rad), real.
    """

    S_theta: sp.Symbol
    omega_z0: sp.Symbol
    a_bar: tuple[sp.Symbol, ...]
    omega_z: tuple[sp.Symbol, ...]
    S_q: tuple[sp.Symbol, ...]


def fig2_symbols(n: int) -> Fig2Symbols:
    """Symbols ``S_theta, omega_z0, a_bar_i, omega_z_i, S_q_i`` for ``n`` modes.

    ``omega_z*`` are taken positive (``omega_z^2 > 0``); a negative
    ``omega_zi^2`` enters through :func:`in_primary_symbols`.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    Fig2Symbols
        Fresh symbols; equal names give equal symbols on every call.
    """
    return Fig2Symbols(
        sp.Symbol("S_theta", real=True, nonzero=True),
        sp.Symbol("omega_z0", positive=True),
        tuple(sp.Symbol(f"a_bar_{i}", real=True, nonzero=True) for i in
              range(1, n + 1)),
        tuple(sp.Symbol(f"omega_z_{i}", positive=True) for i in range(1, n + 1)),
        tuple(sp.Symbol(f"S_q_{i}", real=True) for i in range(1, n + 1)),
    )


def fig2_substitutions(n: int, form: str = "exact") -> dict[sp.Symbol, sp.Expr]:
    """The Fig. 2 parameter symbols mapped to their expressions in the constants.

    Parameters
    ----------
    n : int
        Number of bending modes.
    form : {"exact", "approx"}, default "exact"
        The Fig. 2 form of the expressions (:func:`relating_functions`).

    Returns
    -------
    dict of sympy.Symbol to sympy.Expr
        Every symbol of :func:`fig2_symbols` to its expression in the vehicle
        constants (``omega_z0`` and ``omega_z_i`` as square roots of
        ``omega_z0^2`` and ``omega_zi^2``).
    """
    f = fig2_symbols(n)
    rf = relating_functions(n, form)
    subs: dict[sp.Symbol, sp.Expr] = {f.S_theta: rf.S_theta,
                                      f.omega_z0: sp.sqrt(rf.omega_z0_sq)}
    for i, M in enumerate(rf.modes):
        subs[f.a_bar[i]] = M.a_bar
        subs[f.omega_z[i]] = sp.sqrt(M.omega_z_sq)
        subs[f.S_q[i]] = M.S_q
    return subs


def in_primary_symbols(expr: sp.Expr, n: int, form: str = "exact") -> sp.Expr:
    """Replace the Fig. 2 parameter symbols by their expressions in the constants.

    Parameters
    ----------
    expr : sympy.Expr
        An expression in the symbols of :func:`fig2_symbols` (and others).
    n : int
        Number of bending modes.
    form : {"exact", "approx"}, default "exact"
        The Fig. 2 form substituted (:func:`fig2_substitutions`).

    Returns
    -------
    sympy.Expr
        ``expr`` in the vehicle constants, not simplified.
    """
    return expr.xreplace(fig2_substitutions(n, form))


def mode_denominator(i: int, n: int | None = None) -> sp.Expr:
    """``D_i(p) = 1 + 2 zeta_i p/(a_bar_i omega_i) + p^2/(a_bar_i omega_i^2)``.

    Parameters
    ----------
    i : int
        Mode number (1-based).
    n : int, optional
        Number of modes of the problem; the result is the same for any
        ``n >= i``.

    Returns
    -------
    sympy.Expr
        ``D_i(p)`` in the symbol ``a_bar_i`` of :func:`fig2_symbols`.
    """
    f = fig2_symbols(max(i, n or 0))
    return relating_mode_denominator(i, f.a_bar[i - 1])


@dataclass(frozen=True)
class Compensation:
    """Gyro-path compensation of Appendix B: ``(PF)_c1 = N1/D1``, ``(PF)_c3 = N3/D3``.

    The default (all ones) is Equation Summary 1's ``(PF)_c1 = (PF)_c3 = 1``.

    Attributes
    ----------
    N1, D1 : sympy.Expr
        Numerator and denominator of the rate-gyro path compensation
        ``(PF)_c1``, polynomials in ``p``.
    N3, D3 : sympy.Expr
        Numerator and denominator of the integrating-gyro path compensation
        ``(PF)_c3``, polynomials in ``p``.
    """

    N1: sp.Expr = sp.Integer(1)
    D1: sp.Expr = sp.Integer(1)
    N3: sp.Expr = sp.Integer(1)
    D3: sp.Expr = sp.Integer(1)

    def rate_path(self, ratio: sp.Expr | int = 1) -> sp.Expr:
        """``N3 D1 + (SR)_rd ratio p N1 D3`` (``ratio = lambda_rg/lambda_ig``).

        Parameters
        ----------
        ratio : sympy.Expr or int, default 1
            The gyro slope ratio ``lambda_rg_j/lambda_ig_j`` of a mode path; 1
            for the rigid-body path.

        Returns
        -------
        sympy.Expr
            The sensed-rate polynomial of the path, which is
            ``1 + (SR)_rd ratio p`` without compensation.
        """
        SR = booster_symbols()["SR_rd"]
        return self.N3 * self.D1 + SR * ratio * p * self.N1 * self.D3


def rf_delta_c2(n: int, comp: Compensation | None = None) -> sp.Expr:
    """``(RF)_b[delta; delta_c'']`` of Eq. 1-1 (sum of the paths of Fig. 3).

    In the Fig. 2 parameter symbols, for ``n`` modes. With compensation:
    ``theta_bar (N3/D3 + (SR)_rd p N1/D1) - sum q_i (lambda_ig N3/D3 + (SR)_rd
    p lambda_rg N1/D1)``.

    Parameters
    ----------
    n : int
        Number of bending modes.
    comp : Compensation, optional
        Gyro-path compensation (Appendix B); default none.

    Returns
    -------
    sympy.Expr
        The relating function as a sum of the paths, not over a common
        denominator.
    """
    comp = comp or Compensation()
    f = fig2_symbols(n)
    SR = booster_symbols()["SR_rd"]
    c3, c1 = comp.N3 / comp.D3, comp.N1 / comp.D1
    out = f.S_theta * (1 + p**2 / f.omega_z0**2) / p**2 * (c3 + SR * p * c1)
    for i in range(1, n + 1):
        M = mode(i)
        out -= (f.S_q[i - 1] * (1 + p**2 / f.omega_z[i - 1] ** 2)
                * (M.lambda_ig * c3 + SR * p * M.lambda_rg * c1)
                / mode_denominator(i, n))
    return out


def numerator(n: int, comp: Compensation | None = None) -> sp.Expr:
    """``N(p)`` with ``(RF)_b = S_theta N / (p^2 D_c1 D_c3 prod D_i)``, expanded.

    Built from the sum of the paths over the common denominator (the form of
    Eq. 1-2 for any n), not by the successive steps::

        N = (1 + p^2/omega_z0^2)(N3 D1 + SR p N1 D3) prod_i D_i
            - sum_i (S_qi/S_theta) p^2 (1 + p^2/omega_zi^2)
                    (lambda_igi N3 D1 + SR p lambda_rgi N1 D3) prod_(k != i) D_k

    Parameters
    ----------
    n : int
        Number of bending modes.
    comp : Compensation, optional
        Gyro-path compensation (Appendix B); default none.

    Returns
    -------
    sympy.Expr
        ``N(p)`` expanded in the Fig. 2 symbols; ``N(0) = 1`` without
        compensation.
    """
    comp = comp or Compensation()
    f = fig2_symbols(n)
    SR = booster_symbols()["SR_rd"]
    D = [mode_denominator(i, n) for i in range(1, n + 1)]
    out = (1 + p**2 / f.omega_z0**2) * comp.rate_path() * sp.Mul(*D)
    for i in range(1, n + 1):
        M = mode(i)
        sensed = (M.lambda_ig * comp.N3 * comp.D1
                  + SR * p * M.lambda_rg * comp.N1 * comp.D3)
        others = sp.Mul(*(D[k] for k in range(n) if k != i - 1))
        out -= (f.S_q[i - 1] / f.S_theta * p**2 * (1 + p**2 / f.omega_z[i - 1] ** 2)
                * sensed * others)
    return sp.expand(out)


@dataclass(frozen=True)
class Step:
    """One root-locus operation: mode ``mode`` added to ``included``.

    Attributes
    ----------
    mode : int
        The mode added (the paper's ``j``).
    included : tuple of int
        Modes already in ``N_prev``.
    A, B, K : sympy.Expr
        ``A_j``, ``B_j``, ``K_j`` of Eqs. 1-7a,b,c (1-3a,b,c for the first).
    N_prev, N : sympy.Expr
        Numerator before and after the step (``N = A + K B``).
    prefactor : sympy.Expr
        ``S_theta / (p^2 D_c1 D_c3 prod D_i)`` over the modes after the step.
    """

    mode: int
    included: tuple[int, ...]
    A: sp.Expr
    B: sp.Expr
    K: sp.Expr
    N_prev: sp.Expr
    N: sp.Expr
    prefactor: sp.Expr

    @property
    def RF(self) -> sp.Expr:
        """``(RF)_b[delta; delta_c'']`` after the step, Eq. 1-7 form."""
        return self.prefactor * self.N


def successive(n: int, order: Sequence[int] | None = None,
               comp: Compensation | None = None,
               N_start: sp.Expr | None = None) -> list[Step]:
    """The successive factorization of Equation Summary 1, one step per mode.

    Parameters
    ----------
    n : int
        Number of modes.
    order : sequence of int, optional
        Order in which modes are added (default ``1..n``); the paper notes any
        order may be used.
    comp : Compensation
        Gyro-path compensation (Appendix B); default none.
    N_start : sympy.Expr, optional
        Replace the rigid-body numerator ``(1 + p^2/omega_z0^2) x rate path``
        (e.g. by an undefined function, to print the general step).

    Returns
    -------
    list of Step
        One step per mode, in ``order``; the last step's ``N`` is the full
        numerator (unexpanded).
    """
    comp = comp or Compensation()
    f = fig2_symbols(n)
    order = list(order) if order is not None else list(range(1, n + 1))
    if sorted(order) != list(range(1, n + 1)):
        raise ValueError(f"order must be a permutation of 1..{n}, got {order}")
    N_prev = (N_start if N_start is not None
              else (1 + p**2 / f.omega_z0**2) * comp.rate_path())
    included: list[int] = []
    steps = []
    for j in order:
        M = mode(j)
        Dj = mode_denominator(j, n)
        A = Dj * N_prev
        B = (p**2 * (1 + p**2 / f.omega_z[j - 1] ** 2)
             * comp.rate_path(M.lambda_rg / M.lambda_ig))
        for i in included:
            B *= mode_denominator(i, n)
        K = -M.lambda_ig * f.S_q[j - 1] / f.S_theta
        N_new = A + K * B
        den = p**2 * comp.D1 * comp.D3
        for i in included + [j]:
            den *= mode_denominator(i, n)
        steps.append(Step(j, tuple(included), A, B, K, N_prev, N_new,
                          f.S_theta / den))
        included.append(j)
        N_prev = N_new
    return steps
