"""booster-sym: the bending-mode coupling of flexible boosters, derived.

A symbolic-to-numeric engine after L. G. Hofmann and A. Kezer, *Simplified
Analysis of Flexible Booster Flight Control Systems* (MIT Instrumentation
Laboratory, 1962). The stages, each a module, feed one another one way::

    symbols -> equations (A-1) -> assumptions -> eliminate (A-2)
            -> relating (Fig. 2) -> numeric -> report / cli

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
    "equation_summary_A1": "booster_sym.equations",
    "equation_summary_A2": "booster_sym.eliminate",
    "relating_functions": "booster_sym.relating",
    "Derivation": "booster_sym.derivation",
    "BoosterModel": "booster_sym.model",
}


def __getattr__(name: str):
    """Import the public names on first use (the numeric path never loads sympy)."""
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'booster_sym' has no attribute {name!r}")
