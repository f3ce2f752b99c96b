"""Elimination of the intermediate variables and regeneration of Summary A-2.

The paper: "The introduction of these assumptions after elimination of the
intermediate variables v, w, u_g, and psi_g by substitution reduces the
equations of motion to those of Equation Summary A-2." This module does
exactly that, term by term, keeping the origin tags:

1. :func:`eliminate` solves A1-4 ... A1-7 for ``v, w, u_g, psi_g`` (in that
   order) and substitutes them into every other equation;
2. :func:`booster_sym.symbolic.assumptions.apply_assumptions` drops the neglected terms;
3. :func:`reduce_nozzle` substitutes the simplified rigid-body equations
   (A2-1 for ``a_z``, A2-3 for ``theta``) into the nozzle equation, which
   gives the printed A2-5 in ``delta`` and ``delta_a`` alone;
4. :func:`equation_summary_A2` relabels and collects the result.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

from booster_sym.symbolic.assumptions import ASSUMPTIONS, Assumption, apply_assumptions
from booster_sym.symbolic.equations import (
    INTERMEDIATES,
    Equation,
    EquationSummary,
    booster_symbols,
    equation_summary_A1,
)

__all__ = ["eliminate", "reduce_nozzle", "equation_summary_A2", "A2_LABELS",
           "a2_label"]


def eliminate(summary: EquationSummary,
              names: Iterable[str] = INTERMEDIATES) -> EquationSummary:
    """Substitute the intermediate variables out of a summary.

    Parameters
    ----------
    summary : EquationSummary
        Equation Summary A-1 (or a summary holding the definitions).
    names : iterable of str
        Intermediate variables, eliminated in this order; each must have a
        definition equation (``defines``) in ``summary``.

    Returns
    -------
    EquationSummary
        The summary without the definitions of the eliminated variables and
        without any term in them. Substituted terms carry ``via:<var>`` tags.
    """
    s = booster_symbols()
    equations = list(summary.equations)
    for name in names:
        var = s[name]
        defining = [e for e in equations if e.defines == var]
        if len(defining) != 1:
            raise ValueError(f"{summary.name}: need one definition of {name}, "
                             f"found {len(defining)}")
        expansion = defining[0].solved(var)
        equations = [e.substituted(var, expansion) for e in equations
                     if e is not defining[0]]
    return replace(summary, name=f"{summary.name} eliminated",
                   equations=tuple(equations),
                   history=summary.history + (f"eliminated {', '.join(names)}",))


def reduce_nozzle(summary: EquationSummary, rigid_force: str = "A1-1",
                  rigid_moment: str = "A1-3", nozzle: str = "A1-9"
                  ) -> EquationSummary:
    """Express the nozzle equation in ``delta`` and ``delta_a`` only.

    Substitutes ``a_z`` solved from the (simplified) normal force equation and
    then ``theta`` solved from the (simplified) moment equation. Valid only
    once the assumptions have decoupled the rigid body from the bending modes:
    it raises if either equation still contains another motion variable.

    Parameters
    ----------
    summary : EquationSummary
        A-1 after :func:`eliminate` and the assumptions.
    rigid_force : str, default "A1-1"
        Label of the normal force equation (solved for ``a_z``).
    rigid_moment : str, default "A1-3"
        Label of the moment equation (solved for ``theta``).
    nozzle : str, default "A1-9"
        Label of the nozzle moment equation to reduce.

    Returns
    -------
    EquationSummary
        ``summary`` with the nozzle equation collected in ``delta`` (the
        printed A2-5), the substitution recorded in its history.

    Raises
    ------
    ValueError
        If the force equation couples ``a_z`` to anything but ``theta`` and
        ``delta``, or the moment equation ``theta`` to anything but ``delta``.
    """
    s = booster_symbols()
    a_z, theta, delta = s["a_z"], s["theta"], s["delta"]
    force, moment = summary[rigid_force], summary[rigid_moment]
    force_vars = set(force.collected(a_z).variables)
    if not force_vars <= {a_z, theta, delta}:
        raise ValueError(f"{rigid_force} still couples a_z to "
                         f"{sorted(map(str, force_vars - {a_z, theta, delta}))}")
    moment_vars = set(moment.collected(theta).variables)
    if not moment_vars <= {theta, delta}:
        raise ValueError(f"{rigid_moment} still couples theta to "
                         f"{sorted(map(str, moment_vars - {theta, delta}))}")
    eq = summary[nozzle]
    eq = eq.substituted(a_z, force.solved(a_z)).collected(delta)
    eq = eq.substituted(theta, moment.solved(theta)).collected(delta)
    equations = tuple(eq if e.label == nozzle else e for e in summary.equations)
    return replace(summary, equations=equations,
                   history=summary.history + (
                       f"{nozzle}: substituted a_z from {rigid_force} and theta "
                       f"from {rigid_moment}",))


A2_LABELS = {"A1-1": "A2-1", "A1-2": "A2-2", "A1-3": "A2-3", "A1-9": "A2-5",
             "A1-10.rg": "A2-6.rg", "A1-10.ig": "A2-6.ig",
             "A1-10.bar": "A2-6.bar"}


def a2_label(a1_label: str) -> str:
    """The A-2 label of an A-1 equation (``A1-8_i`` becomes ``A2-4_i``).

    Parameters
    ----------
    a1_label : str
        ``"A1-1"``, ``"A1-2"``, ``"A1-3"``, ``"A1-8_i"``, ``"A1-9"`` or one of
        the ``"A1-10.*"`` sensor equations.

    Returns
    -------
    str
        The label in Equation Summary A-2 (see :data:`A2_LABELS`).

    Raises
    ------
    KeyError
        For a label with no A-2 counterpart (the eliminated definitions).
    """
    if a1_label.startswith("A1-8_"):
        return "A2-4_" + a1_label.split("_", 1)[1]
    return A2_LABELS[a1_label]


def equation_summary_A2(n: int,
                        assumptions: Iterable[Assumption] = ASSUMPTIONS
                        ) -> EquationSummary:
    """Regenerate Equation Summary A-2 from A-1 for ``n`` bending modes.

    Parameters
    ----------
    n : int
        Number of bending modes.
    assumptions : iterable of Assumption
        The assumptions to apply; all three give the paper's A-2. With fewer
        the nozzle equation is left un-reduced when the rigid body is still
        coupled.

    Returns
    -------
    EquationSummary
        Equations ``A2-1``, ``A2-2``, ``A2-3``, ``A2-4_1`` ... ``A2-4_n``,
        ``A2-5``, ``A2-6.rg``, ``A2-6.ig`` and ``A2-6.bar``, each collected
        with its principal variable on the left.
    """
    assumptions = tuple(assumptions)
    reduced = apply_assumptions(eliminate(equation_summary_A1(n)), assumptions)
    try:
        reduced = reduce_nozzle(reduced)
    except ValueError:
        pass  # rigid body still coupled: keep the nozzle equation as it is
    out: list[Equation] = []
    for e in reduced.equations:
        e = e.collected()
        out.append(replace(e, label=a2_label(e.label)))
    return replace(reduced, name="A-2", equations=tuple(out),
                   history=reduced.history + ("relabelled A-2",))
