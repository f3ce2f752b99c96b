# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Equation Summary 1: the successive factorization
#
# Hofmann & Kezer (MIT Instrumentation Laboratory, 1962), Equation Summary 1:
#
# > The determination of the zeros of the relating function of the open loop
# > booster control system shown in Fig. 3 involves the successive application
# > of this technique as the parallel path for each bending mode is added to the
# > analysis.
#
# This script follows Equation Summary 1 one step per cell with the engine
# (`booster_sym.symbolic.successive` symbolically, `booster_sym.numeric.locus`
# numerically):
# Eq. 1-1 as the sum of the paths of Fig. 3, the common denominator and
# `A_1 + K_1 B_1` (Eqs. 1-2 ... 1-4), the general step `A_j + K_j B_j`
# (Eqs. 1-5 ... 1-8), the comparison with the print and its errata, the
# paper's example (steps 1-10, with the vehicle `paper_example.toml`) and
# Observation 4. Each step prints what it shows and asserts it; a line
# `[ok] ...` is an assertion that held. Any failed assertion stops the script
# with a non-zero exit code.
#
# Run it from the repository root as `python -m derivations.summary_1
# [--modes N]` or `python derivations/summary_1.py [--modes N]` (default 2
# bending modes), or open it as a notebook with jupytext (percent format). `--modes`
# sets the number of modes of the symbolic Steps 1-4 (and of the symbolic part
# of Step 6); the example of Steps 5-6 has two modes, as in the paper.
#
# Everything symbolic is in the Fig. 2 parameters as symbols (`S_theta`,
# `omega_z0`, `a_bar_i`, `omega_z_i`, `S_q_i`), which is how the paper writes
# Summary 1; `in_primary_symbols` expresses a result in the vehicle constants.

# %%
"""Equation Summary 1: the successive factorization, step by step (runnable).

Run ``python -m derivations.summary_1 [--modes N]``. Every step prints what it
shows and checks it with :func:`check`; a failed check raises
:class:`AssertionError` (also under ``python -O``), so the script exits
non-zero.
"""

from __future__ import annotations

import argparse
import itertools
import random
import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np
import sympy as sp

from booster_sym.inputs.vehicle import load_vehicle
from booster_sym.numeric.locus import Branch, LocusStep, successive_locus
from booster_sym.numeric.roots import transfer as rosenbrock_transfer
from booster_sym.numeric.roots import zeros
from booster_sym.paper.check import check_against_paper, same_expression
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.successive import (
    Compensation,
    fig2_symbols,
    in_primary_symbols,
    mode_denominator,
    numerator,
    rf_delta_c2,
    successive,
)
from booster_sym.symbolic.symbols import mode, p, symbol

if not __package__:
    # run as a file (`python derivations/summary_1.py`): `derivations` is not an
    # installed package, so the repository root goes on the import path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from derivations._steps import Checks, heading, parse_modes  # noqa: E402
from derivations.errata_table import errata_by_section, live_status  # noqa: E402

check = Checks("summary_1")
"""The claims checked so far, in order."""
CHECKS = check.claims

EXACT_UP_TO = 4
"""Largest number of modes for which polynomial identities are expanded."""


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Read ``--modes N`` (see :func:`derivations._steps.parse_modes`)."""
    return parse_modes("python -m derivations.summary_1",
                       "Equation Summary 1: the successive factorization, step by "
                       "step.",
                       "Equation Summary 1 adds at least one mode", argv)


def random_point(exprs: Iterable[sp.Expr], rng: random.Random,
                 keep: Iterable[sp.Symbol] = ()) -> dict[sp.Symbol, sp.Rational]:
    """A random exact rational value for every free symbol of ``exprs``.

    Symbols declared positive get positive values, the others either sign.

    Parameters
    ----------
    exprs : iterable of sympy.Expr
        The expressions whose symbols are given values.
    rng : random.Random
        The source of randomness (seeded: the script is deterministic).
    keep : iterable of sympy.Symbol
        Symbols left free (e.g. ``p``).

    Returns
    -------
    dict of sympy.Symbol to sympy.Rational
    """
    free: set[sp.Symbol] = set()
    for e in exprs:
        free |= e.free_symbols
    free -= set(keep)
    point = {}
    for s in sorted(free, key=lambda s: s.name):
        value = sp.Rational(rng.randint(3, 997), rng.randint(3, 97))
        if not s.is_positive and rng.random() < 0.5:
            value = -value
        point[s] = value
    return point


def same_at_points(a: sp.Expr, b: sp.Expr, rng: random.Random,
                   count: int = 3) -> bool:
    """Whether ``a`` and ``b`` take the same exact value at random rational points.

    Parameters
    ----------
    a, b : sympy.Expr
        Rational expressions (in ``p`` and any parameters).
    rng : random.Random
        Source of the points.
    count : int
        Number of points.

    Returns
    -------
    bool
    """
    done = 0
    for _ in range(10 * count):
        point = random_point([a, b], rng)
        va, vb = a.xreplace(point), b.xreplace(point)
        if not (va.is_finite and vb.is_finite):
            continue  # a pole hit by chance: draw another point
        if sp.nsimplify(va - vb) != 0:
            return False
        done += 1
        if done == count:
            return True
    return False


def same_polynomial(a: sp.Expr, b: sp.Expr, exact: bool,
                    rng: random.Random) -> bool:
    """``a == b`` by expansion (``exact``) or at random rational points.

    Parameters
    ----------
    a, b : sympy.Expr
        Polynomials in ``p`` with symbolic coefficients.
    exact : bool
        Expand the difference (for large orders this is slow).
    rng : random.Random
        Source of the points when not ``exact``.

    Returns
    -------
    bool
    """
    if exact:
        return sp.expand(a - b) == 0
    return same_at_points(a, b, rng)


def degree_in_p(expr: sp.Expr, exact: bool, rng: random.Random) -> int:
    """Degree in ``p``: of the expansion, or with the parameters at a rational point.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``p``.
    exact : bool
        Expand with symbolic coefficients.
    rng : random.Random
        Source of the parameter values when not ``exact``.

    Returns
    -------
    int
    """
    if not exact:
        expr = expr.xreplace(random_point([expr], rng, keep=[p]))
    return int(sp.degree(sp.expand(expr), p))


def cfmt(z: complex) -> str:
    """A complex number as ``-0.0271 + 12.8699j`` (4 decimals).

    Parameters
    ----------
    z : complex

    Returns
    -------
    str
    """
    z = complex(z)
    re = 0.0 if abs(z.real) < 5e-5 else z.real
    im = 0.0 if abs(z.imag) < 5e-5 else z.imag
    return f"{re:+.4f} {'-' if im < 0 else '+'} {abs(im):.4f}j"


def rfmt(roots: Iterable[complex]) -> str:
    """A list of complex numbers, formatted with :func:`cfmt`.

    Parameters
    ----------
    roots : iterable of complex

    Returns
    -------
    str
    """
    return "[" + ", ".join(cfmt(z) for z in roots) + "]"


def numeric(expr: sp.Expr, n: int, values: Mapping[str, float]
            ) -> Callable[[complex], complex]:
    """A Fig. 2-symbol expression as a function of ``p`` for a vehicle.

    The Fig. 2 symbols are replaced by their exact expressions in the vehicle
    constants (:func:`in_primary_symbols`), then by the vehicle's numbers: the
    symbolic route, independent of :mod:`booster_sym.numeric.fig2`.

    Parameters
    ----------
    expr : sympy.Expr
        In ``p``, the Fig. 2 symbols and the glossary symbols.
    n : int
        Number of modes of the Fig. 2 parameters.
    values : mapping
        Vehicle values (``Vehicle.values()``).

    Returns
    -------
    callable
        ``p -> complex``.
    """
    subs = {symbol(k): sp.Float(v, 30) for k, v in values.items()}
    e = in_primary_symbols(expr, n).xreplace(subs)
    leftover = e.free_symbols - {p}
    if leftover:
        raise ValueError(f"symbols without a value: {sorted(map(str, leftover))}")
    f = sp.lambdify(p, e, "mpmath")
    return lambda pv: complex(f(pv))


def relative(a: complex, b: complex) -> float:
    """``|a - b| / max(|a|, |b|)``.

    Parameters
    ----------
    a, b : complex

    Returns
    -------
    float
    """
    scale = max(abs(a), abs(b))
    return abs(a - b) / scale if scale else 0.0


def product_form(zs: Iterable[complex], pv: complex) -> complex:
    """``prod_k (1 - p/z_k)`` at ``p = pv`` (a zero at the origin gives ``p``).

    Parameters
    ----------
    zs : iterable of complex
        The roots.
    pv : complex
        The point.

    Returns
    -------
    complex
    """
    out = 1 + 0j
    for z in zs:
        out *= pv if z == 0 else 1 - pv / complex(z)
    return out


def on_imaginary_axis(zs: Iterable[complex], rel: float = 1e-9) -> bool:
    """Whether every number of ``zs`` has a negligible real part.

    Parameters
    ----------
    zs : iterable of complex
    rel : float
        Tolerance relative to the largest modulus.

    Returns
    -------
    bool
    """
    arr = np.asarray(list(zs), dtype=complex)
    return bool(np.all(np.abs(arr.real) <= rel * max(np.abs(arr).max(), 1.0)))


def contains(zs: Sequence[complex], z: complex, rel: float = 1e-9) -> bool:
    """Whether ``z`` is among ``zs`` (to ``rel`` of its modulus, at least 1).

    Parameters
    ----------
    zs : sequence of complex
    z : complex
    rel : float

    Returns
    -------
    bool
    """
    return bool(np.min(np.abs(np.asarray(zs) - z), initial=np.inf)
                <= rel * max(abs(z), 1.0))


def same_roots(a: Sequence[complex], b: Sequence[complex], rel: float = 1e-9
               ) -> bool:
    """Whether two lists of roots agree as multisets (greedy matching).

    Parameters
    ----------
    a, b : sequence of complex
    rel : float
        Tolerance relative to each root's modulus (at least 1).

    Returns
    -------
    bool
    """
    rest = list(b)
    if len(rest) != len(a):
        return False
    for z in a:
        k = int(np.argmin([abs(z - w) for w in rest]))
        if abs(z - rest[k]) > rel * max(abs(z), 1.0):
            return False
        rest.pop(k)
    return True


def show_branches(st: LocusStep) -> None:
    """Print every branch of a locus step: start, kind, end.

    Parameters
    ----------
    st : LocusStep
    """
    for b in st.branches:
        end = "infinity" if b.end is None else cfmt(b.end)
        tag = "  (fixed: common to A and B)" if b.fixed else ""
        print(f"    {b.start_kind:14s} {cfmt(b.start):>24s} -> {end}{tag}")


def branches_of(st: LocusStep, kind: str) -> list[Branch]:
    """The moving branches of ``st`` that start at a root of kind ``kind``.

    Parameters
    ----------
    st : LocusStep
    kind : str
        ``"previous zero"`` or ``"mode j pole"``.

    Returns
    -------
    list of Branch
    """
    return [b for b in st.branches if b.start_kind == kind and not b.fixed]


def show_roots(label: str, roots: Mapping[sp.Expr, int],
               origin: Callable[[sp.Expr], str]) -> None:
    """Print the symbolic roots of a polynomial with multiplicity and origin.

    Parameters
    ----------
    label : str
        What the roots are of.
    roots : mapping
        ``sympy.roots`` output.
    origin : callable
        Root -> readable origin.
    """
    print(f"  roots of {label}:")
    for r, k in roots.items():
        mult = f" (x{k})" if k > 1 else ""
        print(f"    {sp.sstr(r):54s}{mult:6s} {origin(r)}")


def matches(roots: Mapping[sp.Expr, int], expected: Sequence[sp.Expr]) -> bool:
    """Whether ``roots`` (with multiplicities) are exactly ``expected``.

    Parameters
    ----------
    roots : mapping
        ``sympy.roots`` output.
    expected : sequence of sympy.Expr
        The expected roots, repeated by multiplicity.

    Returns
    -------
    bool
    """
    found = [r for r, k in roots.items() for _ in range(k)]
    if len(found) != len(expected):
        return False
    rest = list(found)
    for e in expected:
        hit = [r for r in rest if sp.simplify(r - e) == 0]
        if not hit:
            return False
        rest.remove(hit[0])
    return True


ARGS = parse_args()
N = ARGS.modes
EXACT = N <= EXACT_UP_TO
RNG = random.Random(1962)
F = fig2_symbols(N)
SR = symbol("SR_rd")
print(f"Equation Summary 1, the successive factorization, for {N} bending mode(s)")

# %% [markdown]
# ## Step 1 — Eq. 1-1: the sum of the parallel paths of Fig. 3
#
# With `(PF)_c1 = (PF)_c3 = 1` the signal `delta_c''` is the integrating gyro's
# output plus `(SR)_rd` times the rate gyro's. Both gyros see `theta_bar`
# less the local slope of each mode (A2-6), so `(RF)_b[delta; delta_c'']` is
# one path for the rigid body, `(RF)_b[delta; theta_bar] (1 + (SR)_rd p)`, and
# one parallel path per mode, `-(lambda_igi + (SR)_rd lambda_rgi p)
# (RF)_b[delta; q_i]`. `rf_delta_c2` writes this sum in the Fig. 2 symbols;
# `relating_functions(n).RF_delta_c2()` builds it from the relating functions
# read off A-2. The two must be the same function of the vehicle constants.

# %%
heading("Step 1: Eq. 1-1, (RF)_b[delta; delta_c''] as the sum of the paths of "
        "Fig. 3")
RF = rf_delta_c2(N)
PATHS = [rf_delta_c2(0)] + [rf_delta_c2(i) - rf_delta_c2(i - 1)
                            for i in range(1, N + 1)]
print(f"  rigid body:  {sp.sstr(PATHS[0])}")
for i in range(1, N + 1):
    print(f"  mode {i}:      {sp.sstr(PATHS[i])}")
check(sp.expand(sum(PATHS) - RF) == 0,
      f"(RF)_b[delta; delta_c''] is the rigid-body path plus {N} mode path(s)")
for i in range(1, N + 1):
    M = mode(i)
    expected = (-M.lambda_ig * F.S_q[i - 1] * (1 + p**2 / F.omega_z[i - 1] ** 2)
                / mode_denominator(i, N)
                * (1 + p * SR * M.lambda_rg / M.lambda_ig))
    check(same_expression(PATHS[i], expected),
          f"mode {i}'s path is -lambda_ig{i} S_q{i} (1 + p^2/omega_z{i}^2)/D_{i} "
          f"(1 + p SR lambda_rg{i}/lambda_ig{i}) (Eq. 1-1 / 1-5b, with the minus)")

EX = relating_functions(N)
check(same_expression(in_primary_symbols(PATHS[0], N),
                      EX.RF_theta_bar * (1 + SR * p)),
      "in the vehicle constants, the rigid-body path is (RF)_b[delta; theta_bar] "
      "(1 + SR p) of Fig. 2 (exactly)")
for i, MR in enumerate(EX.modes, start=1):
    M = mode(i)
    check(same_expression(in_primary_symbols(PATHS[i], N),
                          -(M.lambda_ig + SR * p * M.lambda_rg) * MR.RF),
          f"mode {i}'s path is -(lambda_ig{i} + SR p lambda_rg{i}) "
          f"(RF)_b[delta; q_{i}] of Fig. 2 (exactly)")
RF_PRIMARY = in_primary_symbols(RF, N)
check(same_expression(RF_PRIMARY, EX.RF_delta_c2()),
      "Eq. 1-1 equals relating_functions(n).RF_delta_c2() (the Fig. 2 functions "
      "with the gyro outputs of A2-6), exactly")
check(same_at_points(RF_PRIMARY, EX.RF_delta_c2(), RNG),
      "... and at 3 random rational points of p and the vehicle constants")

# %% [markdown]
# ## Step 2 — the first mode over the common denominator (Eqs. 1-2 ... 1-4)
#
# With one mode, the sum over `p^2 D_1` gives Eq. 1-2; the notation of Eq. 1-3
# names the two parts of the bracket `A_1` and `K_1 B_1`. The paper: "the five
# zeros of the relating function are contained in the bracketed term. One zero
# results from the rate gyro 'differentiation'; two from placing the
# polynomials over a common denominator, and two 'tail-wags-dog' zeros from the
# inertial reactions of the gimballed nozzle." These are the roots of `A_1`,
# the zeros at `K_1 = 0`; as `K_1` grows they move toward the roots of `B_1`.
# Eq. 1-4 puts `A_1 + K_1 B_1` into the unity-feedback form whose inner bracket
# is factored by a root locus.

# %%
heading("Step 2: mode 1 over the common denominator, A_1 + K_1 B_1 (Eqs. 1-2 "
        "... 1-4)")
STEPS = successive(N)
S1 = STEPS[0]
D1 = mode_denominator(1, N)
M1 = mode(1)
print(f"  A_1 = {sp.sstr(S1.A)}")
print(f"  B_1 = {sp.sstr(S1.B)}")
print(f"  K_1 = {sp.sstr(S1.K)}")
N1_sum = numerator(1)
check(sp.expand(S1.A + S1.K * S1.B - N1_sum) == 0,
      "A_1 + K_1 B_1 equals the numerator of the sum over the common denominator "
      "p^2 D_1 exactly (Eq. 1-2 = Eq. 1-3)")
check(sp.cancel(F.S_theta * (S1.A + S1.K * S1.B) / (p**2 * D1) - rf_delta_c2(1))
      == 0,
      "S_theta (A_1 + K_1 B_1)/(p^2 D_1) is Eq. 1-1 for one mode, exactly")
G1 = S1.B / S1.A
unity = 1 / ((S1.K * G1 / (1 + S1.K * G1)) * (1 / (S1.K * S1.B)))
check(sp.cancel(unity - (S1.A + S1.K * S1.B)) == 0,
      "Eq. 1-4: {[K_1 (B_1/A_1)/(1 + K_1 B_1/A_1)] 1/(K_1 B_1)}^-1 = A_1 + K_1 B_1")
degrees = [sp.degree(sp.expand(e), p) for e in (S1.A, S1.B, N1_sum)]
check(degrees == [5, 5, 5],
      f"A_1, B_1 and A_1 + K_1 B_1 are of degree 5 in p (found {degrees})")
check(sp.expand(N1_sum).subs(p, 0) == 1,
      "A_1(0) + K_1 B_1(0) = 1: the bracket is normalized to 1 at p = 0")
check(sp.expand(N1_sum.subs(F.S_q[0], 0) - S1.A) == 0,
      "with mode 1 unforced (S_q1 = 0, so K_1 = 0) the zeros are the roots of A_1")

MODE1_POLES = sp.solve(D1, p)
ROOTS_A1 = sp.roots(sp.Poly(sp.expand(S1.A), p))
ROOTS_B1 = sp.roots(sp.Poly(sp.expand(S1.B), p))


def origin_A1(r: sp.Expr) -> str:
    """The paper's origin of a root of ``A_1`` (a zero at ``K_1 = 0``).

    Parameters
    ----------
    r : sympy.Expr

    Returns
    -------
    str
    """
    if sp.simplify(r + 1 / SR) == 0:
        return "rate gyro 'differentiation' (1 + SR p)"
    if any(sp.simplify(r - s) == 0 for s in (sp.I * F.omega_z0, -sp.I * F.omega_z0)):
        return "tail-wags-dog of the rigid body (1 + p^2/omega_z0^2)"
    return "common denominator: a root of D_1 (mode 1 pole)"


def origin_B1(r: sp.Expr) -> str:
    """The origin of a root of ``B_1`` (an end point of the locus).

    Parameters
    ----------
    r : sympy.Expr

    Returns
    -------
    str
    """
    if r == 0:
        return "p^2: the rigid-body poles at the origin"
    if sp.simplify(r ** 2 + F.omega_z[0] ** 2) == 0:
        return "tail-wags-dog of mode 1 (1 + p^2/omega_z1^2)"
    return "rate vs integrating gyro slope (1 + SR lambda_rg1/lambda_ig1 p)"


show_roots("A_1 (the five zeros at K_1 = 0)", ROOTS_A1, origin_A1)
show_roots("B_1 (where the zeros go as |K_1| grows)", ROOTS_B1, origin_B1)
check(matches(ROOTS_A1, [-1 / SR, sp.I * F.omega_z0, -sp.I * F.omega_z0,
                         *MODE1_POLES]),
      "A_1's roots: one rate-gyro zero -1/SR, two from the common denominator "
      "(the roots of D_1), two tail-wags-dog +-j omega_z0")
check(matches(ROOTS_B1, [0, 0, sp.I * F.omega_z[0], -sp.I * F.omega_z[0],
                         -M1.lambda_ig / (SR * M1.lambda_rg)]),
      "B_1's roots: 0 (twice), +-j omega_z1, -lambda_ig1/(SR lambda_rg1)")

# %% [markdown]
# ## Step 3 — adding mode j to the modes already included (Eqs. 1-5 ... 1-8)
#
# Eq. 1-5b adds mode `j`'s path to the relating function of the modes already
# included; over the common denominator `p^2 prod D_i` the bracket is
# `A_j + K_j B_j` with `A_j = D_j N_prev` (Eq. 1-7a) and
# `B_j = p^2 (1 + p^2/omega_zj^2)(1 + SR lambda_rgj/lambda_igj p) prod_(i
# included) D_i` (Eq. 1-7b, read as corrected). Each step is checked against
# the sum form (`numerator`), exactly while the number of modes is at most 4
# and at random rational points (exact arithmetic) beyond; the paper's claim
# that the polynomials are of order `2n + 3` after `n` modes is checked too,
# and that the modes may be added in any order.

# %%
heading("Step 3: adding mode j, A_j + K_j B_j (Eqs. 1-5 ... 1-8)")
if N == 1:
    print("  one mode: Step 2 was the whole factorization")
for st in STEPS[1:]:
    j = st.mode
    exact_j = j <= EXACT_UP_TO
    how = "exactly" if exact_j else "at 3 random rational points"
    Dj = mode_denominator(j, N)
    Mj = mode(j)
    print(f"\n  mode {j} added to mode(s) {', '.join(map(str, st.included))}:")
    print(f"  A_{j} = D_{j}(p) N_{j - 1}(p),  D_{j} = {sp.sstr(Dj)}")
    print(f"  B_{j} = {sp.sstr(st.B)}")
    print(f"  K_{j} = {sp.sstr(st.K)}")
    check(same_polynomial(st.A, Dj * STEPS[j - 2].N, exact_j, RNG)
          and st.N_prev is STEPS[j - 2].N,
          f"A_{j} = D_{j} N_{j - 1}: the previous step's numerator times mode "
          f"{j}'s characteristic polynomial (Eq. 1-7a), {how}")
    B_expected = (p**2 * (1 + p**2 / F.omega_z[j - 1] ** 2)
                  * (1 + SR * Mj.lambda_rg / Mj.lambda_ig * p)
                  * sp.Mul(*(mode_denominator(i, N) for i in st.included)))
    check(same_expression(st.B, B_expected),
          f"B_{j} = p^2 (1 + p^2/omega_z{j}^2)(1 + SR lambda_rg{j}/lambda_ig{j} p)"
          f" prod_(i < {j}) D_i (Eq. 1-7b as corrected)")
    check(same_expression(st.K, -Mj.lambda_ig * F.S_q[j - 1] / F.S_theta),
          f"K_{j} = -lambda_ig{j} S_q{j}/S_theta (Eq. 1-7c)")
    if exact_j:
        check(sp.expand(st.N - numerator(j)) == 0,
              f"N_{j} = A_{j} + K_{j} B_{j} equals the sum-form numerator for "
              f"{j} modes exactly")
    else:
        print(f"  (j = {j} > {EXACT_UP_TO}: the exact expansion is skipped)")
    sum_form = p**2 * sp.Mul(*(mode_denominator(i, N) for i in range(1, j + 1))) \
        * rf_delta_c2(j) / F.S_theta
    check(same_at_points(st.N, sum_form, RNG),
          f"N_{j} equals p^2 prod D_i (RF)_b/S_theta of Eq. 1-5b at 3 random "
          f"rational points")
    degs = [degree_in_p(e, exact_j, RNG) for e in (st.A, st.B, st.N)]
    check(degs == [2 * j + 3] * 3,
          f"A_{j}, B_{j} and N_{j} are of degree 2j + 3 = {2 * j + 3} "
          f"(found {degs}; two zeros more per mode)")

if N >= 2:
    perms = list(itertools.permutations(range(1, N + 1)))
    if len(perms) > 6:
        perms = [perms[0], perms[-1], perms[len(perms) // 2],
                 tuple(RNG.sample(range(1, N + 1), N))]
    print(f"\n  orders tried: {', '.join(''.join(map(str, o)) for o in perms)}")
    ref = STEPS[-1].N
    others = [successive(N, order=o) for o in perms[1:]]
    check(all(same_polynomial(steps[-1].N, ref, EXACT, RNG) for steps in others),
          f"every order of adding the {N} modes gives the same numerator "
          f"({'exactly' if EXACT else 'at random rational points'})")
    check(all([s.mode for s in steps] == list(o)
              for steps, o in zip(others, perms[1:], strict=True)),
          "successive(order=...) adds the modes in the order given")

# %% [markdown]
# ## Step 4 — the printed Summary 1 and B-1, and their errata
#
# `check_against_paper` compares each transcribed item of Equation Summary 1
# (Eqs. 1-1 ... 1-7c) and of Equation Summary B-1 (B1-1a, b, c; with the gyro
# compensation `(PF)_c1 = N_1/D_1`, `(PF)_c3 = N_3/D_3`) with the engine. An
# item either agrees or is covered by an erratum whose correction the engine
# reproduces. The records of those sections of `errata.toml` follow, each with
# what is printed and what is derived; three are also shown from the
# derivation itself.

# %%
heading("Step 4: the printed Summary 1 and B-1, and their errata")
REPORT = check_against_paper(N)
ITEMS = [c for c in REPORT.comparisons if c.key.startswith(("1-", "B1-"))]
for c in ITEMS:
    tag = f" [{', '.join(c.errata)}]" if c.errata else ""
    print(f"  {c.status:10s} {c.key:6s} {c.where}{tag}")
check([c.key for c in ITEMS] == ["1-1", "1-3a", "1-3b", "1-3c", "1-5a", "1-6",
                                 "1-7a", "1-7b", "1-7c", "B1-1a", "B1-1b",
                                 "B1-1c"],
      "the items 1-1 ... 1-7c and B1-1a ... B1-1c are all compared")
check(all(c.status in ("agrees", "erratum") for c in ITEMS),
      f"each either agrees with the print or is a recorded erratum "
      f"({sum(c.status == 'agrees' for c in ITEMS)} agree, "
      f"{sum(c.status == 'erratum' for c in ITEMS)} errata)")

COMP = Compensation(*(sp.Function(k)(p) for k in ("N_1", "D_1", "N_3", "D_3")))
(B1,) = successive(1, comp=COMP)
print("\n  with compensation (Equation Summary B-1):")
print(f"  A_1 = {sp.sstr(B1.A)}")
print(f"  B_1 = {sp.sstr(B1.B)}")
print(f"  K_1 = {sp.sstr(B1.K)}")
check(sp.expand(B1.N - numerator(1, COMP)) == 0,
      "B-1: A_1 + K_1 B_1 is the sum-form numerator with compensation, exactly")

LIVE = live_status(REPORT)
SHOWN_HERE = {
    "eq1-1-sign-and-labels": "below: with '+' Eq. 1-1 is not the A-2 function",
    "eq1-6-product": "below: the product belongs to the mode-j term only",
    "eq1-7b-exponent": "below: as printed, B_3 is of degree 8, not 2n + 3 = 9",
    "intro-unity-feedback": "below: the identity of the introduction",
    "B1-inner-bracket": "Step 2: Eq. 1-4 (the same bracket) gives A + K B",
}
SECTIONS = errata_by_section()
for section in ("Equation Summary 1", "Appendix B"):
    check(section in SECTIONS and bool(SECTIONS[section]),
          f"errata.toml has the section {section}")
    print(f"\n  --- {section} ---")
    for e in SECTIONS[section]:
        print(f"  {e.id} [{e.kind}] {e.where}")
        print(f"    printed: {e.printed}")
        print(f"    derived: {e.derived}")
        print(f"    check:   {e.check}")
        if e.id in SHOWN_HERE:
            print(f"    here:    {SHOWN_HERE[e.id]}")
        if e.keys:
            statuses = {c.status for c in REPORT.comparisons if e.id in c.errata}
            print(f"    live:    {LIVE.get(e.id, 'no item matched')}")
            check(statuses == {"erratum"},
                  f"{e.id}: every item it covers is a recorded erratum")

print("\n  eq1-1-sign-and-labels: the mode path printed with '+'")
plus = PATHS[0] + sum(-PATHS[i] for i in range(1, N + 1))
check(not same_expression(in_primary_symbols(plus, N), EX.RF_delta_c2())
      and same_expression(RF_PRIMARY, EX.RF_delta_c2()),
      "with '+' the sum is not the relating function of A-2; with '-' it is")

print("\n  eq1-6-product: where the product over the included modes belongs")
M2 = mode(2)
F2 = fig2_symbols(2)
D_1, D_2 = mode_denominator(1, 2), mode_denominator(2, 2)
N_prev = successive(1)[0].N
mode_term = (-M2.lambda_ig * F2.S_q[1] / F2.S_theta * p**2
             * (1 + p**2 / F2.omega_z[1] ** 2)
             * (1 + SR * M2.lambda_rg / M2.lambda_ig * p))
pre = F2.S_theta / (p**2 * D_1 * D_2)
printed_16 = pre * (N_prev * D_2 + mode_term) * D_1
derived_16 = pre * (N_prev * D_2 + mode_term * D_1)
check(not same_at_points(printed_16, rf_delta_c2(2), RNG, count=1)
      and same_at_points(derived_16, rf_delta_c2(2), RNG),
      "Eq. 1-6 (n = 2) with the product after the bracket is not Eq. 1-5a's sum; "
      "with prod_(i != j) D_i on the mode-j term it is")

print("\n  eq1-7b-exponent: B_3 read as printed, (1 + SR lambda_rg3/lambda_ig3 p)^"
      "(n-1) and one factor D_1")
M3 = mode(3)
F3 = fig2_symbols(3)
printed_B3 = (p**2 * (1 + p**2 / F3.omega_z[2] ** 2)
              * (1 + SR * M3.lambda_rg / M3.lambda_ig * p) ** 2
              * mode_denominator(1, 3))
third = successive(3)[2]
deg_printed = sp.degree(sp.expand(printed_B3), p)
deg_derived = sp.degree(sp.expand(third.B), p)
print(f"    printed B_3: degree {deg_printed};  derived B_3: degree {deg_derived}")
N3_sum = numerator(3)
check(deg_printed == 8 and deg_derived == 9
      and sp.expand(third.A + third.K * printed_B3 - N3_sum) != 0
      and sp.expand(third.N - N3_sum) == 0,
      "as printed B_3 has degree 8, contradicting the paper's own 'order 2n + 3'"
      " = 9, and A_3 + K_3 B_3 is then not the numerator; with the product it is")

print("\n  intro-unity-feedback: q_out/q_in = A/B + C/D")
A_, B_, C_, D_ = sp.symbols("A B C D")
derived_uf = (1 / (B_ * D_)) / (((B_ * C_ / (A_ * D_)) / (1 + B_ * C_ / (A_ * D_)))
                                * (1 / (B_ * C_)))
printed_uf = (1 / (B_ * D_)) / ((B_ * C_ / (A_ * D_)) * (1 / (B_ * C_)))
check(sp.cancel(derived_uf - (A_ / B_ + C_ / D_)) == 0
      and sp.cancel(printed_uf - (A_ / B_ + C_ / D_)) != 0,
      "(1/BD){[(BC/AD)/(1 + BC/AD)] (1/BC)}^-1 = A/B + C/D; the printed "
      "(1/BD){[BC/AD](1/BC)}^-1 is not")

# %% [markdown]
# ## Step 5 — the paper's example, steps 1-10, in numbers
#
# The vehicle `paper_example.toml` is made to satisfy the example's situation
# (no bending damping, `omega_z0 > omega_z1 > omega_z2`, mode 1 resonant below
# and mode 2 above the tail-wags-dog frequencies, the signs of the gyro
# slopes, `lambda_ig1 = lambda_rg1`). `successive_locus` traces the two root
# loci; each of the paper's steps is narrated with its numbers and checked,
# and the symbolic `A_j`, `B_j`, `K_j` of Step 3 (in the vehicle's constants)
# are checked against the numeric locus: `A_j = prod (1 - p/pole)`,
# `B_j = p^2 prod (1 - p/zero)` and `N_j = prod (1 - p/z)` over the zeros
# found, which is "the sensitivity of the outer bracketed term becomes unity".

# %%
heading("Step 5: the paper's example (Fig. 4, steps 1-10) with paper_example.toml")
PATH = resources.files("booster_sym") / "data/vehicles/paper_example.toml"
VEHICLE = load_vehicle(str(PATH))
V = VEHICLE.values()
check(VEHICLE.n_modes == 2, "the example vehicle has two bending modes")
EX2 = relating_functions(2)
num_par = {k: complex(sp.N(e.xreplace({symbol(n): sp.Float(x, 30)
                                          for n, x in V.items()})))
           for k, e in EX2.parameters().items()}
wz0, wz1, wz2 = (float(np.sqrt(num_par[k].real)) for k in
                 ("omega_z0_sq", "omega_z_sq_1", "omega_z_sq_2"))
res1 = V["omega_1"] * float(np.sqrt(num_par["a_bar_1"].real))
res2 = V["omega_2"] * float(np.sqrt(num_par["a_bar_2"].real))
print(f"  omega_z0 = {wz0:.4f}, omega_z1 = {wz1:.4f}, omega_z2 = {wz2:.4f} rad/s")
print(f"  omega_1 sqrt(a_bar_1) = {res1:.4f}, omega_2 sqrt(a_bar_2) = {res2:.4f} "
      f"rad/s;  1/SR = {1 / V['SR_rd']:.4f} 1/s")
print(f"  S_theta = {num_par['S_theta'].real:.6g}, S_q1 = "
      f"{num_par['S_q_1'].real:.6g}, S_q2 = {num_par['S_q_2'].real:.6g}")
check(V["zeta_1"] == V["zeta_2"] == 0, "situation 2: zeta_1 = zeta_2 = 0")
check(wz0 > wz1 > wz2, "situation 3: omega_z0 > omega_z1 > omega_z2")
check(res1 < wz2 and res2 > wz0,
      "situation 4: omega_1 sqrt(a_bar_1) < omega_z2 and omega_2 sqrt(a_bar_2) > "
      "omega_z0 (erratum example-sqrt-g2: the printed g_2 is a_bar_2)")
check(V["lambda_ig_1"] / V["phi_g_1"] < 0 and V["lambda_rg_1"] / V["phi_g_1"] < 0
      and V["lambda_ig_2"] / V["phi_g_2"] < 0 < V["lambda_rg_2"] / V["phi_g_2"]
      and V["lambda_ig_1"] == V["lambda_rg_1"],
      "situation 5: lambda_ig1/phi_g1 = lambda_rg1/phi_g1 < 0, lambda_ig2/phi_g2 "
      "< 0 < lambda_rg2/phi_g2")

LOCUS = successive_locus(V)
L1, L2 = LOCUS
SYM = successive(2)
SR_v = V["SR_rd"]
TEST_POINTS = (7.0 + 31.0j, -2.5 + 88.0j, 0.4 - 15.0j)


def agrees_with_product(expr: sp.Expr, roots: Sequence[complex],
                        at_origin: int = 0) -> bool:
    """Whether a symbolic polynomial is ``p^k prod (1 - p/r)`` for the vehicle.

    Parameters
    ----------
    expr : sympy.Expr
        Polynomial in ``p`` in the Fig. 2 symbols (normalized: 1 at ``p = 0``
        after dividing out ``p^k``).
    roots : sequence of complex
        Its non-zero roots, from the numeric locus.
    at_origin : int
        ``k``, the multiplicity of the root at the origin.

    Returns
    -------
    bool
        True if they agree to 1e-8 at three test points.
    """
    f = numeric(expr, 2, V)
    return all(relative(f(pv), pv**at_origin * product_form(roots, pv)) < 1e-8
               for pv in TEST_POINTS)


print("\n  step 1: plot B_1/A_1; poles = roots of A_1 (1-3a), zeros = roots of B_1 "
      "(1-3b)")
print(f"    poles (A_1): {rfmt(L1.poles)}")
print(f"    zeros (B_1): {rfmt(L1.open_loop_zeros)}")
print(f"    common:      {rfmt(L1.common)}")
check(agrees_with_product(SYM[0].A, L1.poles),
      "the symbolic A_1 of Step 2, in the vehicle's numbers, is prod (1 - p/pole) "
      "over the locus's open-loop poles")
nonzero_B1 = [z for z in L1.open_loop_zeros if z != 0]
check(agrees_with_product(SYM[0].B, nonzero_B1, at_origin=2),
      "the symbolic B_1 is p^2 prod (1 - p/zero) over the open-loop zeros")
check(len(L1.common) == 1 and abs(L1.common[0] + 1 / SR_v) <= 1e-9 / SR_v,
      f"lambda_ig1 = lambda_rg1: A_1 and B_1 share the factor (1 + SR p), the root "
      f"-1/SR = {-1 / SR_v:.4f}, which divides out")
fixed = [b for b in L1.branches if b.fixed]
check(len(fixed) == 1 and fixed[0].end is not None
      and abs(fixed[0].end + 1 / SR_v) <= 1e-9 / SR_v,
      "the cancelled root does not move: it stays a zero at -1/SR")

print("\n  step 2: the roots of K_1 (B_1/A_1)/[1 + K_1 (B_1/A_1)] by the root locus")
print(f"    K_1 = {L1.K:.6g}  ->  {L1.criterion} deg criterion "
      f"(monic gain k_1 = {L1.k:.6g}: {L1.criterion_monic} deg)")
check(L1.criterion == 180 and L1.K > 0,
      "the locus criterion is 180 deg (K_1 > 0), as the paper states")
check(relative(L1.K, complex(numeric(SYM[0].K, 2, V)(0))) < 1e-10,
      "K_1 of the locus is the symbolic K_1 = -lambda_ig1 S_q1/S_theta in numbers")
moving1 = [b for b in L1.branches if not b.fixed]
olz1 = [z for z in L1.open_loop_zeros if abs(z + 1 / SR_v) > 1e-9 / SR_v]
check(on_imaginary_axis([b.start for b in moving1]) and on_imaginary_axis(olz1),
      "all the remaining open-loop roots lie on the imaginary axis")
check(all(on_imaginary_axis(b.path, 1e-7) for b in moving1),
      "... and the locus stays on it: every branch moves along the imaginary axis")
show_branches(L1)
for b in branches_of(L1, "mode 1 pole") + branches_of(L1, "previous zero"):
    im = np.abs(b.path.imag)
    check(bool(np.all(np.diff(im) <= 1e-9 * im[0])) and im[-1] < im[0],
          f"the branch from {cfmt(b.start)} moves monotonically toward the "
          f"open-loop zeros (|Im| {im[0]:.4f} -> {im[-1]:.4f})")
bigger = VEHICLE.with_modes([replace(VEHICLE.modes[0],
                                      lambda_rg=1.5 * V["lambda_rg_1"],
                                      lambda_ig=1.5 * V["lambda_ig_1"])])
big1 = successive_locus(bigger.values())[0]


def lowest_mode_zero(st: LocusStep) -> float:
    """``|Im|`` of the zero that leaves the mode-1 pole.

    Parameters
    ----------
    st : LocusStep

    Returns
    -------
    float
    """
    return min(abs(b.end.imag) for b in branches_of(st, "mode 1 pole"))


pole1 = abs(branches_of(L1, "mode 1 pole")[0].start.imag)
check(pole1 - lowest_mode_zero(big1) > pole1 - lowest_mode_zero(L1) > 0,
      f"1.5 x |lambda_rg1 = lambda_ig1| moves the mode-1 zero further from its "
      f"pole ({lowest_mode_zero(L1):.4f} -> {lowest_mode_zero(big1):.4f} rad/s)")

print("\n  step 3: multiply by 1/(K_1 B_1): the open-loop zeros cancel")
f_A, f_B = numeric(SYM[0].A, 2, V), numeric(SYM[0].B, 2, V)
K1 = complex(numeric(SYM[0].K, 2, V)(0))
pv0 = TEST_POINTS[0]
G = f_B(pv0) / f_A(pv0)
closed = (K1 * G / (1 + K1 * G)) / (K1 * f_B(pv0))
check(relative(closed, 1 / product_form(L1.zeros, pv0)) < 1e-8,
      "[K_1 G/(1 + K_1 G)] 1/(K_1 B_1) = 1/prod (1 - p/z): only the closed-loop "
      "poles remain, with unit sensitivity")

print("\n  step 4: invert: the poles left after step 3 become zeros")
print(f"    zeros of N_1: {rfmt(L1.zeros)}")
check(len(L1.zeros) == 5 and L1.at_infinity == 0,
      "five zeros (2n + 3 with n = 1), none at infinity")
check(agrees_with_product(SYM[0].N, L1.zeros),
      "N_1 = A_1 + K_1 B_1 of Step 2 is prod (1 - p/z) over these five zeros")
z_mode1 = [b.end for b in branches_of(L1, "mode 1 pole")]
z_twd = [b.end for b in branches_of(L1, "previous zero")]
check(all(0 < abs(z.imag) < res1 for z in z_mode1),
      f"the zeros from the mode-1 poles, {rfmt(z_mode1)}, lie between the origin "
      f"and omega_1 sqrt(a_bar_1) = {res1:.4f}")
check(all(wz1 < abs(z.imag) < wz0 for z in z_twd),
      f"the tail-wags-dog zeros, {rfmt(z_twd)}, lie between omega_z1 and omega_z0")

print("\n  step 5: multiply by the sensitivity and poles outside the bracket, "
      "S_theta/(p^2 D_1)")
f_rf1 = numeric(rf_delta_c2(1), 2, V)
S_th = num_par["S_theta"].real
check(all(relative(f_rf1(pv), S_th * product_form(L1.zeros, pv)
                   / (pv**2 * product_form(L1.poles[-2:], pv))) < 1e-8
          for pv in TEST_POINTS),
      "S_theta prod (1 - p/z)/(p^2 D_1) is Eq. 1-1 (one mode) in the vehicle's "
      "numbers: the result of steps 1-5")

print("\n  step 6: plot B_2/A_2 (Eqs. 1-7a, b)")
print(f"    poles (A_2): {rfmt(L2.poles)}")
print(f"    zeros (B_2): {rfmt(L2.open_loop_zeros)}")
kinds2 = [b.start_kind for b in L2.branches]
check(kinds2.count("previous zero") == 5 and kinds2.count("mode 2 pole") == 2
      and same_roots(L2.poles[:5], L1.zeros, 1e-12),
      "A_2 has the 2n + 1 = 5 zeros of step 5 plus the two poles of mode 2: 7 "
      "roots (Observation 1: previous zeros and Fig. 2 singularities)")
check(same_roots(L2.poles[5:], [1j * res2, -1j * res2], 1e-9),
      f"the mode-2 poles are +-j omega_2 sqrt(a_bar_2) = +-j{res2:.4f} (zeta_2 = 0)")
bz = list(L2.open_loop_zeros)
origin2 = [z for z in bz if z == 0]
twd2 = [z for z in bz if contains([1j * wz2, -1j * wz2], z)]
mode1_2 = [z for z in bz if contains([1j * res1, -1j * res1], z)]
rate2 = [z for z in bz if contains([-V["lambda_ig_2"] / (SR_v * V["lambda_rg_2"])], z)]
print(f"    B_2: {len(origin2)} at the origin, {len(twd2)} at +-j omega_z2, "
      f"{len(mode1_2)} (2n - 2) at the mode-1 poles, {len(rate2)} rate-gyro zero "
      f"at {cfmt(rate2[0]) if rate2 else '-'}")
check(len(bz) == 7 and (len(origin2), len(twd2), len(mode1_2), len(rate2))
      == (2, 2, 2, 1),
      "B_2's roots as the paper counts them: 2 at the origin, 2 at the tail-wags-"
      "dog frequency of mode 2, 2n - 2 = 2 at the mode-1 poles, 1 from the "
      "different rate and integrating gyro slopes")
check(len(L2.common) == 0,
      "lambda_ig2 != lambda_rg2: (1 + SR lambda_rg2/lambda_ig2 p) of B_2 and "
      "(1 + SR p) of A_2 do not divide out")
check(agrees_with_product(SYM[1].A, L2.poles)
      and agrees_with_product(SYM[1].B, [z for z in bz if z != 0], at_origin=2),
      "the symbolic A_2 and B_2 of Step 3 are prod (1 - p/pole) and p^2 prod "
      "(1 - p/zero) over these roots")

print("\n  step 7: the roots of K_2 (B_2/A_2)/[1 + K_2 (B_2/A_2)] by the root locus")
print(f"    K_2 = {L2.K:.6g}  ->  {L2.criterion} deg criterion "
      f"(monic gain k_2 = {L2.k:.6g}: {L2.criterion_monic} deg, the rate-gyro zero "
      f"{cfmt(rate2[0])} is in the right half plane)")
check(L2.criterion == (180 if L2.K > 0 else 0)
      and relative(L2.K, complex(numeric(SYM[1].K, 2, V)(0))) < 1e-10,
      f"K_2 = -lambda_ig2 S_q2/S_theta = {L2.K:.4g}: the {L2.criterion} deg "
      f"criterion of the normalized form")
check(L2.criterion_monic != L2.criterion and rate2[0].real > 0,
      "in the monic (Evans) form the sign flips: one real open-loop zero in the "
      "right half plane")
show_branches(L2)
check(not on_imaginary_axis(L2.zeros, 1e-6),
      "with lambda_ig2 != lambda_rg2 the branches leave the imaginary axis")

print("\n  step 8: multiply by 1/(K_2 B_2): the open-loop zeros cancel")
f_A2, f_B2 = numeric(SYM[1].A, 2, V), numeric(SYM[1].B, 2, V)
K2 = complex(numeric(SYM[1].K, 2, V)(0))
G2 = f_B2(pv0) / f_A2(pv0)
closed2 = (K2 * G2 / (1 + K2 * G2)) / (K2 * f_B2(pv0))
check(relative(closed2, 1 / product_form(L2.zeros, pv0)) < 1e-8,
      "[K_2 G/(1 + K_2 G)] 1/(K_2 B_2) = 1/prod (1 - p/z), unit sensitivity")

print("\n  step 9: invert: the seven zeros of N_2")
check(len(L2.zeros) == 7 and L2.at_infinity == 0,
      "seven zeros (2n + 3 with n = 2), none at infinity")
check(agrees_with_product(SYM[1].N, L2.zeros),
      "N_2 = A_2 + K_2 B_2 of Step 3 is prod (1 - p/z) over these seven zeros")

print("\n  step 10: multiply by S_theta/(p^2 D_1 D_2): (RF)_b[delta; delta_c''] with "
      "both modes")
poles_rf = [0j, 0j, 1j * res1, -1j * res1, 1j * res2, -1j * res2]
f_rf2 = numeric(rf_delta_c2(2), 2, V)
check(all(relative(f_rf2(pv), S_th * product_form(L2.zeros, pv)
                   / (pv**2 * product_form(poles_rf[2:], pv))) < 1e-8
          and relative(f_rf2(pv), rosenbrock_transfer(V, pv)) < 1e-8
          for pv in TEST_POINTS),
      "S_theta prod (1 - p/z)/(p^2 D_1 D_2) is Eq. 1-1 with both modes, and "
      "equals roots.transfer (the Rosenbrock system) at three points")
print("    zeros of (RF)_b[delta; delta_c''], with the root each branch left:")
for b in L2.branches:
    print(f"      {cfmt(b.end):>24s}   from the {b.start_kind} {cfmt(b.start)}")
print(f"    poles: {rfmt(poles_rf)}")
Z = zeros(V)
print(f"    roots.zeros: {rfmt(Z.values)}  (max residual {Z.residuals.max():.1e})")
check(same_roots(L2.zeros, Z.values, 1e-9),
      "the end points of the second locus are the zeros of roots.zeros (the "
      "Rosenbrock pencil) to 1e-9")
rhp = [z for z in L2.zeros if z.real > 0]
check(len(rhp) == 2 and all(wz2 < abs(z.imag) < wz0 for z in rhp),
      f"adding mode 2 pushes the rigid-body tail-wags-dog pair into the right "
      f"half plane: {rfmt(rhp)}")

# %% [markdown]
# ## Step 6 — Observation 4: equal gyro slopes
#
# "If lambda_rgi = lambda_igi = lambda_Gi for all the modes included in the
# analysis, one zero of (RF)_b[delta; delta_c''] occurs on the real axis at
# -1/(SR)_rd. The rest of the zeros occur in conjugate imaginary pairs, in
# real pairs symmetric about the origin, or in complex conjugate foursomes
# which are symmetric about the imaginary axis." With no damping (as in the
# example) the reason is visible in Summary 1: `(1 + SR p)` divides every `A_j`
# and `B_j`, and what is left is a polynomial in `p^2`. Shown symbolically for
# the `--modes` modes, and numerically with the example, `lambda_rg2` set to
# `lambda_ig2`.

# %%
heading("Step 6: Observation 4, lambda_rg = lambda_ig for all modes (zeta = 0)")
equal = {mode(i).lambda_rg: mode(i).lambda_ig for i in range(1, N + 1)}
equal |= {mode(i).zeta: 0 for i in range(1, N + 1)}
N_eq = STEPS[-1].N.xreplace(equal)
if not EXACT:
    N_eq = N_eq.xreplace(random_point([N_eq], RNG, keep=[p, SR]))
quotient, remainder = sp.div(sp.expand(N_eq), 1 + SR * p, p)
print(f"  N_{N} / (1 + SR p) has {len(sp.Poly(quotient, p).terms())} terms, "
      f"remainder {remainder}")
check(remainder == 0 and sp.expand(quotient - quotient.subs(p, -p)) == 0,
      f"with lambda_rg = lambda_ig and zeta = 0, N_{N} = (1 + SR p) E(p^2): one "
      f"zero at -1/SR, the others symmetric about both axes"
      + ("" if EXACT else " (parameters at a random rational point)"))

V4 = dict(V, lambda_rg_2=V["lambda_ig_2"])
LOCUS4 = successive_locus(V4)
Z4 = LOCUS4[-1].zeros
print(f"  example with lambda_rg2 = lambda_ig2 = {V['lambda_ig_2']}:")
show_branches(LOCUS4[-1])
check(all(len(st.common) == 1 and abs(st.common[0] + 1 / SR_v) <= 1e-9 / SR_v
          for st in LOCUS4),
      "(1 + SR p) now divides out in both locus operations")
k_sr = int(np.argmin(np.abs(Z4 + 1 / SR_v)))
check(abs(Z4[k_sr] + 1 / SR_v) <= 1e-9 / SR_v,
      f"one zero at -1/SR = {-1 / SR_v:.4f}")
rest4 = np.delete(Z4, k_sr)
scale4 = float(np.abs(rest4).max())
check(all(np.min(np.abs(rest4 + np.conj(x))) <= 1e-7 * scale4
          and np.min(np.abs(rest4 - np.conj(x))) <= 1e-7 * scale4 for x in rest4),
      "the other six come with -conj(z) and conj(z): symmetric about both axes")
imag_pairs = [x for x in rest4 if abs(x.real) <= 1e-7 * scale4 and x.imag > 0]
real_pairs = [x for x in rest4 if abs(x.imag) <= 1e-7 * scale4 and x.real > 0]
quads = [x for x in rest4 if x.real > 1e-7 * scale4 and x.imag > 1e-7 * scale4]
print(f"    {len(imag_pairs)} conjugate imaginary pair(s) {rfmt(imag_pairs)}, "
      f"{len(real_pairs)} symmetric real pair(s) {rfmt(real_pairs)}, "
      f"{len(quads)} foursome(s) {rfmt(quads)}")
check(2 * len(imag_pairs) + 2 * len(real_pairs) + 4 * len(quads) == len(rest4),
      "every zero but -1/SR is in an imaginary pair, a symmetric real pair or a "
      "foursome")
rest_ex = np.delete(L2.zeros, int(np.argmin(np.abs(L2.zeros + 1 / SR_v))))
scale_ex = float(np.abs(rest_ex).max())
check(not all(np.min(np.abs(rest_ex + np.conj(x))) <= 1e-7 * scale_ex
              for x in rest_ex),
      "for contrast, the example itself (lambda_rg2 != lambda_ig2) has no such "
      "symmetry")

# %% [markdown]
# ## Summary

# %%
print(f"\nsummary_1: all {len(CHECKS)} checks passed for {N} bending mode(s)")
