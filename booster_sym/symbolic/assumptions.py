"""The three simplifying assumptions of Appendix A as named transformations.

Appendix A of Hofmann & Kezer lists the assumptions that turn Equation
Summary A-1 into A-2:

1. Aerodynamics are neglected.
2. Cross couplings among the bending modes and couplings of the bending modes
   with the rigid body modes due to engine thrust are negligible.
3. Couplings of the bending modes with the nozzle dynamics are neglected.

The paper introduces them *after* eliminating ``v, w, u_g, psi_g``. Each one
here is a rule deciding, from a term's origin tags, the variable it multiplies
and the equation it stands in, whether the term is dropped. Applying them is
mechanical: :func:`apply_assumptions` removes the matching terms and records
what it removed.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

from booster_sym.symbolic.equations import Equation, EquationSummary, Term

__all__ = [
    "Assumption",
    "NEGLECT_AERODYNAMICS",
    "NEGLECT_THRUST_BENDING_COUPLINGS",
    "NEGLECT_NOZZLE_BENDING_COUPLINGS",
    "ASSUMPTIONS",
    "assumption",
    "apply_assumptions",
]


@dataclass(frozen=True)
class Assumption:
    """A simplifying assumption: a named rule over tagged terms.

    Attributes
    ----------
    name : str
        Short identifier (used on the command line and in records).
    number : int
        The assumption's number in Appendix A.
    statement : str
        The paper's wording.
    drops : callable
        ``drops(term, equation) -> bool``: whether the assumption removes the
        term from the equation.
    """

    name: str
    number: int
    statement: str
    drops: Callable[[Term, Equation], bool]


def _aero(term: Term, eq: Equation) -> bool:
    return "aero" in term.origin


def _thrust_bending(term: Term, eq: Equation) -> bool:
    j = term.bending_mode()
    if j is None or "thrust" not in term.origin:
        return False
    if eq.role == "rigid":
        return True  # bending <-> rigid body through thrust
    if eq.role == "mode":
        return j != eq.mode  # cross coupling among modes through thrust
    return False


def _nozzle_bending(term: Term, eq: Equation) -> bool:
    return eq.role == "nozzle" and term.bending_mode() is not None


NEGLECT_AERODYNAMICS = Assumption(
    "aero", 1, "Aerodynamics are neglected.", _aero)
NEGLECT_THRUST_BENDING_COUPLINGS = Assumption(
    "thrust-coupling", 2,
    "Cross couplings among the bending modes and couplings of the bending modes "
    "with the rigid body modes due to engine thrust are negligible.",
    _thrust_bending)
NEGLECT_NOZZLE_BENDING_COUPLINGS = Assumption(
    "nozzle-coupling", 3,
    "Couplings of the bending modes with the nozzle dynamics are neglected.",
    _nozzle_bending)

ASSUMPTIONS: tuple[Assumption, ...] = (
    NEGLECT_AERODYNAMICS, NEGLECT_THRUST_BENDING_COUPLINGS,
    NEGLECT_NOZZLE_BENDING_COUPLINGS)
"""The three assumptions in the paper's order."""


def assumption(name: str) -> Assumption:
    """Look an assumption up by name.

    Parameters
    ----------
    name : str
        One of ``aero``, ``thrust-coupling``, ``nozzle-coupling``.

    Returns
    -------
    Assumption
        The entry of :data:`ASSUMPTIONS` with that name.

    Raises
    ------
    KeyError
        For an unknown name; the message lists the valid ones.
    """
    for a in ASSUMPTIONS:
        if a.name == name:
            return a
    raise KeyError(f"unknown assumption {name!r}; choose from "
                   f"{', '.join(a.name for a in ASSUMPTIONS)}")


def apply_assumptions(summary: EquationSummary,
                      assumptions: Iterable[Assumption] = ASSUMPTIONS
                      ) -> EquationSummary:
    """Drop the terms the given assumptions neglect.

    Parameters
    ----------
    summary : EquationSummary
        Usually A-1 after elimination of the intermediate variables.
    assumptions : iterable of Assumption
        Defaults to all three.

    Returns
    -------
    EquationSummary
        The equations without the neglected terms; ``dropped`` lists each
        removed term with its equation and the assumption that removed it.
    """
    assumptions = tuple(assumptions)
    dropped = list(summary.dropped)
    equations = []
    for eq in summary.equations:
        gone: list[Term] = []
        for t in eq.lhs + eq.rhs:
            for a in assumptions:
                if a.drops(t, eq):
                    gone.append(t)
                    dropped.append((eq.label, t, a.name))
                    break
        equations.append(eq.without(gone))
    names = ", ".join(a.name for a in assumptions) or "none"
    return replace(summary, equations=tuple(equations),
                   history=summary.history + (f"assumptions: {names}",),
                   dropped=tuple(dropped))
