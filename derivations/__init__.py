"""The runnable derivations of the paper (Appendix A, Equation Summary 1).

Not an installed package: the scripts are run from the repository root
(``python -m derivations.summary_A2`` or ``python derivations/summary_A2.py``)
and imported by the tests, which put the root on the import path
(``pythonpath`` in ``pyproject.toml``). What the library needs at run time,
the printed forms and the errata records, is in :mod:`booster_sym.paper`.
"""
