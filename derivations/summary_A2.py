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
# # From Equation Summary and Fig. 2
#
# Hofmann & Kezer (MIT Instrumentation Laboratory, 1962), Appendix A:
#
# > The introduction of these assumptions after elimination of the intermediate
# > variables v, w, u_g, and psi_g by substitution reduces the equations of
# > motion to those of Equation Summary A-2.
#
# This script does exactly that, one step per cell, with the engine
# (`booster_sym`), and compares every result with the hand transcription of the
# printed forms (`booster_sym/paper/printed_forms.py`). Each step prints what it
# shows and asserts it; a line `[ok] ...` is an assertion that held. Any failed
# assertion stops the script with a non-zero exit code.
#
# Run it from the repository root as `python -m derivations.summary_A2
# [--modes N]` or `python derivations/summary_A2.py [--modes N]` (default 2
# bending modes), or open it as a notebook with jupytext (percent format).
#
# The derivation from A-1 decides: where the print disagrees, the disagreement
# is an erratum recorded in `booster_sym/paper/errata.toml`, listed in
# `derivations/ERRATA.md` (Step 6).

# %%
"""From Equation Summary A-1 to A-2 and Fig. 2, step by step (runnable).

Run ``python -m derivations.summary_A2 [--modes N]``. Every step prints what it
shows and checks it with :func:`check`; a failed check raises
:class:`AssertionError` (also under ``python -O``), so the script exits
non-zero.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path

import sympy as sp

from booster_sym.paper.check import (
    check_against_paper,
    same_equation,
    same_expression,
)
from booster_sym.paper.printed_forms import forms
from booster_sym.symbolic.assumptions import ASSUMPTIONS, apply_assumptions
from booster_sym.symbolic.eliminate import (
    a2_label,
    eliminate,
    equation_summary_A2,
    reduce_nozzle,
)
from booster_sym.symbolic.equations import (
    INTERMEDIATES,
    Equation,
    EquationSummary,
    Term,
    booster_symbols,
    equation_summary_A1,
)
from booster_sym.symbolic.relating import relating_functions, transfer
from booster_sym.symbolic.symbols import epsilon, modes, p

if not __package__:
    # run as a file (`python derivations/summary_A2.py`): `derivations` is not an
    # installed package, so the repository root goes on the import path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from derivations._steps import Checks, heading, parse_modes  # noqa: E402
from derivations.errata_table import errata_by_section, live_status  # noqa: E402

check = Checks("summary_A2")
"""The claims checked so far, in order."""
CHECKS = check.claims



def tags(term: Term) -> str:
    """The origin tags of a term, sorted, as ``{a, b, via:c}``.

    Parameters
    ----------
    term : Term
        A tagged term of an equation.

    Returns
    -------
    str
    """
    return "{" + ", ".join(sorted(term.origin)) + "}"


def show_term(term: Term, indent: str = "      ") -> None:
    """Print one term ``coeff * var`` with its origin tags.

    Parameters
    ----------
    term : Term
        The term.
    indent : str
        Left margin.
    """
    print(f"{indent}{sp.sstr(term.expr):48s} {tags(term)}")


def show_equation(eq: Equation, with_terms: bool = True) -> None:
    """Print a labelled equation, and optionally its terms with their tags.

    Parameters
    ----------
    eq : Equation
        The equation.
    with_terms : bool
        Also list every term of both sides with its origin tags.
    """
    print(f"  ({eq.label}) {eq.title} [{eq.role}]")
    lhs = sp.Add(*(t.expr for t in eq.lhs))
    rhs = sp.Add(*(t.expr for t in eq.rhs))
    print(f"    {sp.sstr(lhs)} = {sp.sstr(rhs)}")
    if with_terms:
        for side, terms in (("lhs", eq.lhs), ("rhs", eq.rhs)):
            for t in terms:
                show_term(t, indent=f"    {side}: ")


def symbols_of(eq: Equation) -> set[sp.Symbol]:
    """Every symbol of an equation: its variables and its coefficients' symbols.

    Parameters
    ----------
    eq : Equation

    Returns
    -------
    set of sympy.Symbol
    """
    out: set[sp.Symbol] = set()
    for t in eq.terms:
        out |= {t.var} | t.coeff.free_symbols
    return out


def motion_variables(n: int) -> list[sp.Symbol]:
    """The motion variables of A-2 for ``n`` modes (for :func:`same_equation`).

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    list of sympy.Symbol
    """
    names = ("a_z alpha theta theta_bar w delta delta_a theta_dot_rg "
             "theta_dot_ig").split()
    s = booster_symbols()
    return [s[k] for k in names] + [M.q for M in modes(n)]


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Read ``--modes N`` (see :func:`derivations._steps.parse_modes`)."""
    return parse_modes("python -m derivations.summary_A2",
                       "From Equation Summary A-1 to A-2 and Fig. 2, step by step.",
                       "the printed forms are per bending mode", argv)


def term_set(dropped: Iterable[tuple[str, Term, str]]) -> set[tuple[str, Term]]:
    """The (equation label, term) pairs of a ``dropped`` record, without the names.

    Parameters
    ----------
    dropped : iterable of (str, Term, str)
        :attr:`EquationSummary.dropped`.

    Returns
    -------
    set of (str, Term)
    """
    return {(label, t) for label, t, _ in dropped}


ARGS = parse_args()
N = ARGS.modes
S = booster_symbols()
PRINTED = forms(N)
print(f"From Equation Summary A-1 to A-2 and Fig. 2, for {N} bending mode(s)")

# %% [markdown]
# ## Step 1 — Equation Summary A-1
#
# A-1 is entered as data: every equation is two tuples of terms, exactly as
# printed, and every term carries tags naming its physical origin (`inertia`,
# `aero`, `thrust`, `nozzle_inertia`, `bending`, ...). Two machine-read symbols
# are corrected on entry (errata `A1-6-7-digit-one`, `A1-10-rho`): the `[l]` of
# A1-6 and A1-7 is the digit 1, the `[rho]` of A1-10 is the Laplace operator p.
#
# There are 7 rigid-body and definition equations (A1-1 ... A1-7), one A1-8 per
# bending mode, the nozzle equation A1-9 and the three lines of A1-10 (rate
# gyro, rate-integrating gyro, and the definition of theta_bar).

# %%
heading("Step 1: Equation Summary A-1, every term tagged by its origin")
A1 = equation_summary_A1(N)
for eq in A1:
    show_equation(eq)

roles: dict[str, int] = defaultdict(int)
for eq in A1:
    roles[eq.role] += 1
print(f"\n  {len(A1.equations)} equations: " +
      ", ".join(f"{k} {v}" for k, v in roles.items()))
check(len(A1.equations) == 7 + N + 1 + 3,
      f"A-1 has 7 + n + 1 + 3 = {7 + N + 1 + 3} equations for n = {N}")
check(dict(roles) == {"rigid": 3, "definition": 4, "mode": N, "nozzle": 1,
                      "sensor": 3},
      "3 rigid-body, 4 definition (v, w, u_g, psi_g), n mode, 1 nozzle and "
      "3 sensor equations")
check(all(t.origin for eq in A1 for t in eq.terms),
      "every term of A-1 carries at least one origin tag")
check([eq.defines.name for eq in A1 if eq.role == "definition"]
      == list(INTERMEDIATES),
      "A1-4 ... A1-7 define the intermediates v, w, u_g, psi_g")

# %% [markdown]
# ## Step 2 — eliminate v, w, u_g and psi_g
#
# Each definition is solved for its variable and substituted into every other
# equation, in the order v, w, u_g, psi_g (so u_g and psi_g are already free of
# v and w when they are substituted). A substituted term keeps the tags of both
# the term it replaces and the term it came from, plus `via:<variable>`.

# %%
heading("Step 2: eliminate the intermediate variables v, w, u_g, psi_g")
stage = A1
for name in INTERMEDIATES:
    var = S[name]
    (definition,) = [e for e in stage if e.defines == var]
    expansion = definition.solved(var)
    rhs = sp.Add(*(t.expr for t in expansion))
    print(f"\n  {name} = {sp.sstr(rhs)}    (solved from {definition.label})")
    stage = eliminate(stage, [name])
    for eq in stage:
        new = [t for t in eq.lhs + eq.rhs if f"via:{name}" in t.origin]
        if new:
            print(f"    into ({eq.label}):")
            for t in new:
                show_term(t)

E = eliminate(A1)
check(E.equations == stage.equations,
      "substituting one variable at a time gives the same equations as "
      "eliminate(A-1)")
intermediates = {S[k] for k in INTERMEDIATES}
check(all(not (symbols_of(eq) & intermediates) for eq in E),
      "no v, w, u_g or psi_g remains in any equation (variable or coefficient)")
check(E.labels == tuple(lab for lab in A1.labels
                        if lab not in ("A1-4", "A1-5", "A1-6", "A1-7")),
      "the four definitions are used up; the other equations remain")
check(all(any(t.origin & {f"via:{k}" for k in INTERMEDIATES} for t in eq.terms)
          for eq in E if eq.label not in ("A1-2",)),
      "every equation but A1-2 received substituted terms (via: tags)")

# %% [markdown]
# ## Step 3 — the three assumptions, one at a time
#
# Appendix A states three simplifying assumptions. Each is a rule over the
# tags: (1) drops every `aero` term; (2) drops a bending term `q_j` of thrust
# origin from the rigid-body equations, and from the equation of another mode
# `i != j`; (3) drops every bending term from the nozzle equation. Applied one
# at a time to the eliminated system, each removes the terms listed below.
#
# Assumption 2 keeps the thrust term of a mode's *own* coordinate:
# `T phi_gi lambda_gi q_i` (from `-T phi_gi psi_g` with `psi_g = w - sum
# lambda_gk q_k`). It is the term that becomes `a_bar_i` in Fig. 2.

# %%
heading("Step 3: apply each assumption separately to the eliminated equations")
alone: dict[str, EquationSummary] = {}
for a in ASSUMPTIONS:
    R = apply_assumptions(E, [a])
    alone[a.name] = R
    print(f"\n  Assumption {a.number} ({a.name}): \"{a.statement}\"")
    by_eq: dict[str, list[Term]] = defaultdict(list)
    for label, t, _ in R.dropped:
        by_eq[label].append(t)
    for label, terms in by_eq.items():
        print(f"    dropped from ({label}):")
        for t in terms:
            show_term(t)
    print(f"    {len(R.dropped)} terms dropped")

aero = alone["aero"]
aero_symbols = {S["CNa_qS"], S["CD_qS"], S["l_p"]}
check(all("aero" not in t.origin for eq in aero for t in eq.terms),
      "assumption 1 leaves no term of aerodynamic origin")
check(all(not (symbols_of(eq) & aero_symbols) for eq in aero),
      "assumption 1 removes C_N_alpha qS, C_D qS and l_p from every equation")
check(aero["A1-1"].variables.count(S["alpha"]) == 0
      and aero["A1-3"].variables.count(S["alpha"]) == 0,
      "without aerodynamics alpha leaves A1-1 and A1-3 (it stays in A1-2)")

thrust = alone["thrust-coupling"]
for label in ("A1-1", "A1-3"):
    check(all(t.bending_mode() is None for t in thrust[label].terms),
          f"assumption 2 leaves no bending coordinate in the rigid-body "
          f"equation {label}")
for M in modes(N):
    eq = thrust[f"A1-8_{M.i}"]
    bending_thrust = [t for t in eq.lhs + eq.rhs
                      if t.bending_mode() is not None and "thrust" in t.origin]
    own = S["T"] * M.phi_g * M.lambda_g
    check(len(bending_thrust) == 1 and bending_thrust[0].var == M.q
          and bending_thrust[0] in eq.rhs
          and sp.simplify(bending_thrust[0].coeff - own) == 0,
          f"assumption 2 leaves exactly the own-mode thrust term "
          f"{sp.sstr(own * M.q)} in A1-8_{M.i} (the a_bar_{M.i} term)")
    check({t.var for t in eq.terms if t.bending_mode() is not None} == {M.q},
          f"A1-8_{M.i} keeps no other mode's coordinate")

nozzle = alone["nozzle-coupling"]
check(all(t.bending_mode() is None for t in nozzle["A1-9"].terms),
      "assumption 3 leaves no bending coordinate in the nozzle equation A1-9")
check(all(lab == "A1-9" for lab, _, _ in nozzle.dropped),
      "assumption 3 touches the nozzle equation only")

union = set().union(*(term_set(R.dropped) for R in alone.values()))
together = apply_assumptions(E)
overlap = [(lab, t) for lab, t in union
           if sum((lab, t) in term_set(R.dropped) for R in alone.values()) > 1]
print(f"\n  dropped by more than one assumption: {len(overlap)} term(s)")
for lab, t in sorted(overlap, key=lambda x: (x[0], sp.sstr(x[1].expr))):
    show_term(t, indent=f"    ({lab}) ")
check(term_set(together.dropped) == union,
      "all three together drop exactly the union of what each drops alone")

# %% [markdown]
# ## Step 4 — all three assumptions, then the nozzle equation: Summary A-2
#
# With all three assumptions the rigid body is decoupled from the bending modes.
# The nozzle equation A1-9 still contains `a_z` and `theta`; substituting the
# simplified A1-1 (for `a_z`) and A1-3 (for `theta`) leaves it in `delta` and
# `delta_a` alone (`reduce_nozzle`). Collected, with the principal variable on
# the left, and relabelled, this is Equation Summary A-2.
#
# In A1-9 the gravity term `-l_n m_n g cos(beta) theta` is cancelled by the
# gravity carried in by `a_z` from A1-1, and the thrust terms of
# `T v`, `-(m_n l_n/m) T psi_g` and `-l_n m_n a_z` cancel as well; the thrust
# left in A2-5 enters through `-I_E p^2 theta`.

# %%
heading("Step 4: all three assumptions + reduce_nozzle -> Equation Summary A-2")
R3 = together
a_z, theta, delta = S["a_z"], S["theta"], S["delta"]
g = S["g_cos_beta"]
nz = R3["A1-9"]
print("  A1-9 after the assumptions, before the reduction:")
show_equation(nz.collected(delta), with_terms=False)
with_az = nz.substituted(a_z, R3["A1-1"].solved(a_z))
print("\n  right side of A1-9 once a_z is substituted from A1-1, theta terms:")
for t in with_az.rhs:
    if t.var == theta:
        show_term(t)
gravity = sp.cancel(sp.Add(*(t.coeff for t in with_az.rhs
                             if t.var == theta and "gravity" in t.origin)))
check(gravity == 0,
      "the two gravity terms (-l_n m_n g cos(beta) theta in A1-9 and the one "
      "carried in by a_z) cancel")
print("  ... and the delta terms of thrust origin:")
for t in with_az.rhs:
    if t.var == delta and "thrust" in t.origin:
        show_term(t)
direct_thrust = sp.cancel(sp.Add(*(t.coeff for t in with_az.rhs
                                   if t.var == delta and "thrust" in t.origin)))
check(direct_thrust == 0,
      "the thrust terms of T v, -(m_n l_n/m) T psi_g and -l_n m_n a_z cancel")
mine = reduce_nozzle(R3)
A2 = equation_summary_A2(N)
check(A2.equations == tuple(replace(e.collected(), label=a2_label(e.label))
                            for e in mine.equations),
      "equation_summary_A2 is this pipeline: eliminate, assumptions, "
      "reduce_nozzle, collect, relabel")

print("\n  Equation Summary A-2, regenerated:")
for eq in A2:
    show_equation(eq, with_terms=False)
print()
variables = motion_variables(N)
for eq in A2:
    if eq.label not in PRINTED:
        continue
    pf = PRINTED[eq.label]
    check(same_equation(eq.as_eq(), pf.reference, variables),
          f"{eq.label} agrees with the printed {eq.label.split('_')[0].split('.')[0]}")
check({e.label for e in A2} - set(PRINTED) == {"A2-6.bar"},
      "every A-2 equation has a printed counterpart but A2-6.bar (second line of "
      "A2-6, Step 6)")
check(g not in symbols_of(A2["A2-5"]), "gravity cancels in A2-5: no g_cos_beta")
nozzle_coeff = A2["A2-5"].coefficient(delta)
s_theta_a2 = -A2["A2-3"].coefficient(delta) / A2["A2-3"].coefficient(theta) * p**2
I_E = S["I_n"] + S["m_n"] * S["l_n"] * S["l_g"]
check(sp.cancel(sp.diff(nozzle_coeff, S["T"]) - sp.diff(s_theta_a2 * I_E, S["T"]))
      == 0,
      "the thrust left in A2-5 is S_b[delta; theta''] I_E: it enters through "
      "-I_E p^2 theta = -I_E S_b delta")
check(set(A2["A2-5"].variables) == {delta, S["delta_a"]},
      "A2-5 is in delta and delta_a alone")

# %% [markdown]
# ## Step 5 — Fig. 2: the relating parameters, exact and approximate
#
# The Fig. 2 parameters are read off A-2 (`relating_functions`):
# `S_b[delta; theta'']` and `omega_z0^2` from A2-3 with `theta_bar`,
# `a_bar_i`, `S_b[delta; q_i]` and `omega_zi^2` from A2-4. Each exact form is
# compared with the printed one as corrected in `printed_forms.py`.
#
# The paper's approximate (~) forms follow from one rule: the booster is large
# — substitute `m -> m/eps`, `I -> I/eps` and keep the leading term of the
# series in `eps` (then `eps = 1`). The leading order is not always `eps^0`:
# `S_b[delta; theta'']` itself is of order `eps`, and its leading term is the
# printed `-T l_g/I`. The same rule turns A2-5 into the printed `(PF)_n`.

# %%
heading("Step 5: Fig. 2 parameters, exact and approximate (m -> m/eps, I -> I/eps)")
EX = relating_functions(N, "exact")
AP = relating_functions(N, "approx")
exact_p, approx_p = EX.parameters(), AP.parameters()
for k, v in exact_p.items():
    print(f"  {k:14s} = {sp.sstr(v)}")
    print(f"  {'':14s} ~ {sp.sstr(approx_p[k])}")

EXACT_KEYS = {"S_theta": "fig2.S_theta", "omega_z0_sq": "fig2.omega_z0_sq",
              "I_E": "fig2.I_E"}
for M in modes(N):
    EXACT_KEYS.update({f"a_bar_{M.i}": f"fig2.a_bar_{M.i}",
                       f"l_{M.i}": f"fig2.l_{M.i}",
                       f"omega_z_sq_{M.i}": f"fig2.omega_z_sq_{M.i}",
                       f"S_q_{M.i}": f"fig2.S_q_{M.i}"})
print()
for k, key in EXACT_KEYS.items():
    check(same_expression(exact_p[k], PRINTED[key].reference),
          f"exact {k} agrees with the printed {key}"
          + (" (as corrected)" if PRINTED[key].corrected is not None else ""))
functions = EX.functions()
check(same_expression(functions["RF_theta_bar"],
                      PRINTED["fig2.RF_theta_bar"].reference),
      "(RF)_b[delta; theta_bar] agrees with the printed S_b (1 + p^2/omega_z0^2)/p^2")
for M in modes(N):
    check(same_expression(functions[f"RF_q_{M.i}"],
                          PRINTED[f"fig2.RF_q_{M.i}"].reference),
          f"(RF)_b[delta; q_{M.i}] agrees with the printed form (as corrected)")
    lhs_const = A2[f"A2-4_{M.i}"].coefficient(M.q).subs(p, 0)
    check(same_expression(lhs_const, S["m"] * M.omega**2 * EX.modes[M.i - 1].a_bar),
          f"the constant of A2-4_{M.i}'s left side is m omega_{M.i}^2 a_bar_{M.i} "
          f"(the thrust term kept in Step 3)")


def epsilon_rule(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The approximate form by the rule ``m -> m/eps, I -> I/eps``, leading order.

    Written out here, independently of
    :func:`booster_sym.symbolic.relating.approximate`.

    Parameters
    ----------
    expr : sympy.Expr
        An exact Fig. 2 quantity.

    Returns
    -------
    scaled : sympy.Expr
        ``expr`` with ``m -> m/eps`` and ``I -> I/eps``, cancelled.
    order : sympy.Expr
        The exponent of ``eps`` of the leading term.
    approx : sympy.Expr
        The leading term at ``eps = 1``, factored.
    """
    scaled = sp.cancel(expr.subs({S["m"]: S["m"] / epsilon, S["I"]: S["I"] / epsilon},
                                 simultaneous=True))
    lead = scaled.as_leading_term(epsilon)
    _, order = lead.as_coeff_exponent(epsilon)
    return scaled, order, sp.factor(sp.cancel(lead.subs(epsilon, 1)))


APPROX_KEYS = {"S_theta": "fig2.S_theta.approx"}
for M in modes(N):
    APPROX_KEYS.update({f"a_bar_{M.i}": f"fig2.a_bar_{M.i}.approx",
                        f"omega_z_sq_{M.i}": f"fig2.omega_z_sq_{M.i}.approx",
                        f"S_q_{M.i}": f"fig2.S_q_{M.i}.approx"})
print("\n  the epsilon rule, quantity by quantity:")
items = [(k, exact_p[k], approx_p[k], APPROX_KEYS.get(k)) for k in exact_p]
items.append(("PF_n", EX.PF_n, AP.PF_n, "fig2.PF_n"))
for k, exact_v, engine_v, key in items:
    scaled, order, approx_v = epsilon_rule(exact_v)
    print(f"\n  {k}: with m -> m/eps, I -> I/eps")
    print(f"    = {sp.sstr(scaled)}")
    print(f"    leading order eps^{order}: {sp.sstr(approx_v)}")
    check(same_expression(approx_v, engine_v),
          f"{k}: the rule written out here gives the engine's approximate form")
    if key is not None:
        check(same_expression(approx_v, PRINTED[key].reference),
              f"{k}: the leading order reproduces the printed ~ form ({key})")
    elif k == "omega_z0_sq":
        print("    (no ~ form printed for omega_z0^2; the rule gives T l_g/I_E)")
        check(same_expression(approx_v, S["T"] * S["l_g"] / EX.I_E),
              "omega_z0_sq ~ T l_g / I_E")
    else:
        check(same_expression(approx_v, exact_v),
              f"{k} is of order 1 in booster and nozzle: the rule leaves it alone")
check(same_expression(EX.PF_n, transfer(A2, delta, S["delta_a"]))
      and not same_expression(EX.PF_n, AP.PF_n),
      "the exact delta/delta_a of A2-5 carries the inertial loading; the printed "
      "(PF)_n is its leading order")

# %% [markdown]
# ## Step 6 — errata of and Fig. 2
#
# The records of `booster_sym/paper/errata.toml` in the sections for Equation
# Summary and Fig. 2, each with what is printed and what the derivation gives,
# and the live status of its items (`check_against_paper`). Three of them are
# also shown here from the derivation itself:
#
# * `A1-6-7-digit-one`: with the printed `[l]` read as a symbol `l`, A2-1, A2-3
#   and A2-4 follow from A-1 only for `l = 1`;
# * `A2-6-second-line`: the gyros see `p theta_bar - sum p lambda q_i`, not
#   `theta_dot - sum p lambda q_i` as printed;
# * `fig2-RF_theta-label`: `S_b (1 + p^2/omega_z0^2)/p^2` is `theta_bar/delta`;
#   `theta''/delta` is the constant `S_b`.

# %%
heading("Step 6: errata that concern A-1, A-2 and Fig. 2")
REPORT = check_against_paper(N)
LIVE = live_status(REPORT)
SHOWN_HERE = {
    "A1-6-7-digit-one": "below: A2-1, A2-3, A2-4 follow from A-1 only with l = 1",
    "A1-10-rho": "Step 4: A2-6.rg and A2-6.ig (with p) agree with the print",
    "A2-6-second-line": "below: the gyros see p theta_bar - sum p lambda q_i",
    "fig2-S_theta-line-garbled": "below: w/delta = S_b/omega_z0^2 = -I_E/I",
    "fig2-RF_theta-label": "below: the function is theta_bar/delta",
    "approx-forms": "Step 5: the epsilon rule, quantity by quantity",
}
sections = errata_by_section()
shown = [s for s in sections if s.startswith(("Equation Summary A-", "Fig. 2"))]
check(len(shown) == 3, f"errata.toml has the sections {', '.join(shown)}")
for section in shown:
    print(f"\n  --- {section} ---")
    for e in sections[section]:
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
                  f"{e.id}: every item it covers is a recorded erratum for "
                  f"n = {N}")
check(REPORT.ok, f"check_against_paper({N}) is OK: "
      f"{REPORT.count('agrees')} agree, {REPORT.count('erratum')} errata, "
      f"{REPORT.count('pending')} pending")

print("\n  A1-6-7-digit-one: read the printed [l] as a symbol l")
ell = sp.Symbol("l")
v_, w_ = S["v"], S["w"]


def with_printed_l(eq: Equation) -> Equation:
    """A1-6 / A1-7 with the unit coefficient of ``v`` / ``w`` replaced by ``l``.

    Parameters
    ----------
    eq : Equation
        An equation of A-1.

    Returns
    -------
    Equation
        The equation as it would read if the printed ``[l]`` were a symbol.
    """
    target = {"A1-6": v_, "A1-7": w_}.get(eq.label)
    if target is None:
        return eq
    rhs = tuple(replace(t, coeff=ell * t.coeff) if t.var == target else t
                for t in eq.rhs)
    return replace(eq, rhs=rhs)


A1_l = replace(A1, equations=tuple(with_printed_l(e) for e in A1))
R_l = apply_assumptions(eliminate(A1_l))
for a1, a2 in (("A1-1", "A2-1"), ("A1-3", "A2-3"), (f"A1-8_{N}", f"A2-4_{N}")):
    eq_l = R_l[a1].collected()
    show_equation(replace(eq_l, label=f"{a1} with [l]"), with_terms=False)
    residual = sp.cancel(eq_l.coefficient(delta) / eq_l.coefficient(eq_l.principal())
                         - A2[a2].coefficient(delta)
                         / A2[a2].coefficient(A2[a2].principal()))
    roots = sp.solve(sp.numer(sp.together(residual)), ell)
    check(not same_equation(eq_l.as_eq(), PRINTED[a2].reference, variables)
          and roots == [1]
          and same_equation(eq_l.as_eq().subs(ell, 1), PRINTED[a2].reference,
                            variables),
          f"{a2} as printed follows from A-1 only with l = 1 (solve gives {roots})")

print("\n  A2-6-second-line: what the gyros see, in theta_bar")
theta_bar = S["theta_bar"]
bar = A2["A2-6.bar"]
print(f"    (A2-6.bar) {sp.sstr(bar.as_eq().lhs)} = {sp.sstr(bar.as_eq().rhs)}")
theta_of_bar = sp.solve(bar.as_eq(), theta)[0]
for gyro in ("rg", "ig"):
    eq = A2[f"A2-6.{gyro}"].as_eq()
    seen = sp.expand(eq.rhs.subs(theta, theta_of_bar))
    bending = sum(p * M.lambda_(gyro) * M.q for M in modes(N))
    second_line = p * theta_bar - bending
    printed_line = p * theta - bending  # the printed second line, theta_dot = p theta
    print(f"    theta_dot_{gyro} = {sp.sstr(seen)}")
    check(sp.expand(seen - second_line) == 0
          and sp.expand(eq.rhs - printed_line) != 0,
          f"theta_dot_{gyro} = p theta_bar - sum p lambda_{gyro}_i q_i; the printed "
          f"'theta_dot - sum ...' misses {sp.sstr(sp.factor(eq.rhs - printed_line))}")

print("\n  fig2-RF_theta-label: which ratio is S_b (1 + p^2/omega_z0^2)/p^2?")
theta_dd = sp.cancel(p**2 * transfer(A2, theta, delta))
bar_ratio = transfer(A2, theta_bar, delta)
print(f"    theta''/delta   = {sp.sstr(sp.factor(theta_dd))}")
print(f"    theta_bar/delta = {sp.sstr(sp.factor(bar_ratio))}")
check(same_expression(theta_dd, EX.S_theta)
      and same_expression(bar_ratio, EX.RF_theta_bar)
      and not same_expression(theta_dd, EX.RF_theta_bar),
      "the Fig. 2 function is theta_bar/delta; theta''/delta is the constant "
      "S_b[delta; theta'']")
check(same_expression(sp.cancel(bar_ratio - transfer(A2, theta, delta)),
                      EX.S_theta / EX.omega_z0_sq),
      "the direct path w/delta = S_b/omega_z0^2 = -I_E/I (the garbled line of "
      "fig2-S_theta-line-garbled, read as A1-5)")

# %% [markdown]
# ## Summary

# %%
print(f"\nsummary_A2: all {len(CHECKS)} checks passed for {N} bending mode(s)")
