"""The symbolic stage: Equation Summary A-1 to A-2, Fig. 2 and Summary 1 (sympy).

Imports only :mod:`booster_sym._base`. The data flows one way::

    symbols -> equations (A-1) -> assumptions -> eliminate (A-2)
            -> relating (Fig. 2) -> successive (Summary 1) -> derivation

- :mod:`~booster_sym.symbolic.symbols` — the paper's glossary as sympy symbols.
- :mod:`~booster_sym.symbolic.parsing` — the safe expression parser.
- :mod:`~booster_sym.symbolic.equations` — Equation Summary A-1, tagged terms.
- :mod:`~booster_sym.symbolic.assumptions` — the three simplifying assumptions.
- :mod:`~booster_sym.symbolic.eliminate` — elimination of v, w, u_g, psi_g (A-2).
- :mod:`~booster_sym.symbolic.relating` — the Fig. 2 relating functions.
- :mod:`~booster_sym.symbolic.successive` — Summary 1: A_j, B_j, K_j.
- :mod:`~booster_sym.symbolic.derivation` — one object per derivation, and the
  generated source of the compiled models.
"""
