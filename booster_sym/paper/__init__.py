"""The printed paper as the engine checks it: forms transcribed and errata.

* :mod:`booster_sym.paper.printed_forms` -- the printed formulas of Hofmann &
  Kezer (1962), transcribed by hand, independent of the engine;
* ``errata.toml`` -- the record of every disagreement between the print and
  the derivation from Equation Summary A-1 (read with
  :func:`booster_sym.paper.check.load_errata`).

:mod:`booster_sym.paper.check` compares the regenerated results with both.
The runnable derivations in the repository's ``derivations/`` folder show the
same comparison step by step, and ``derivations/ERRATA.md`` is generated from
``errata.toml``.
"""
