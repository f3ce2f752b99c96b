"""The words of the model choice, in one place (no sympy, no numpy).

A *level* is what a :class:`~booster_sym.numeric.model.BoosterModel` computes:
``"simplified"`` (the exact Fig. 2 relating functions of A-2),
``"approximate"`` (the paper's ≈ forms) or ``"full"`` (the unsimplified
Equation Summary A-1, with some of the three assumptions if asked). The two
simplified levels use a Fig. 2 *form*, ``"exact"`` or ``"approx"``
(:data:`MODELS`); the full level has an input, an output and the assumptions
applied to it.
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["LEVELS", "MODELS", "FORMS", "INPUTS", "OUTPUTS", "ALL_ASSUMPTIONS",
           "MAX_MODES", "check_assumptions"]

MAX_MODES = 60
"""The one limit on the number of bending modes of every command and vehicle
file (a 60-mode analyze takes about 12 s; the locus grows about as n^4).
The Python API (batches included) has no such limit."""

LEVELS = ("simplified", "approximate", "full")
"""The model levels, in order of fidelity."""

MODELS = {"simplified": "exact", "approximate": "approx"}
"""The Fig. 2 form of each simplified level."""

FORMS = ("exact", "approx")
"""The Fig. 2 forms."""

INPUTS = ("delta", "delta_a")
"""Inputs: the nozzle angle, or the actuator output (with the nozzle equation A1-9)."""

OUTPUTS = ("delta_c2", "theta_dot_rg", "theta_dot_ig")
"""Outputs of the full level: the loop signal ``delta_c''`` or a gyro output."""

ALL_ASSUMPTIONS = ("aero", "nozzle-coupling", "thrust-coupling")
"""Names of the three assumptions (sorted), as in
:mod:`booster_sym.symbolic.assumptions`
(a test holds the two together; this copy keeps the numeric side sympy-free)."""


def check_assumptions(names: Iterable[str]) -> tuple[str, ...]:
    """Validate assumption names; the sorted, de-duplicated tuple.

    Parameters
    ----------
    names : iterable of str

    Returns
    -------
    tuple of str

    Raises
    ------
    ValueError
        An unknown name (the valid ones are listed).
    """
    out = tuple(sorted(set(names)))
    for a in out:
        if a not in ALL_ASSUMPTIONS:
            raise ValueError(f"unknown assumption {a!r}; choose from "
                             f"{list(ALL_ASSUMPTIONS)}")
    return out
