"""booster-sym: the bending-mode coupling of flexible boosters, derived.

A symbolic-to-numeric engine after L. G. Hofmann and A. Kezer, *Simplified
Analysis of Flexible Booster Flight Control Systems* (MIT Instrumentation
Laboratory, 1962). The stages, each a subpackage, feed one another one way;
each imports only those before it::

    _base -> symbolic (A-1 -> A-2 -> Fig. 2 -> Summary 1) -> paper (the check)
          -> inputs (vehicle, controller, ... files) -> numeric (BoosterModel)
          -> feedback (Loop, verdicts) -> studies (sweeps, Monte Carlo)
          -> output (report, LaTeX, plots) / export -> cli

Quick start
-----------
>>> from booster_sym import relating_functions
>>> rf = relating_functions(1)
>>> rf.omega_z0_sq
T*(l_g*m + l_n*m_n)/(m*(I_n + l_g*l_n*m_n))
"""

__version__ = "0.1.0"

__all__ = ["__version__", "equation_summary_A1", "equation_summary_A2",
           "relating_functions", "Derivation", "BoosterModel"]

_LAZY = {
    "equation_summary_A1": "booster_sym.symbolic.equations",
    "equation_summary_A2": "booster_sym.symbolic.eliminate",
    "relating_functions": "booster_sym.symbolic.relating",
    "Derivation": "booster_sym.symbolic.derivation",
    "BoosterModel": "booster_sym.numeric.model",
}


def __getattr__(name: str):
    """Import the public names on first use (the numeric path never loads sympy)."""
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'booster_sym' has no attribute {name!r}")
