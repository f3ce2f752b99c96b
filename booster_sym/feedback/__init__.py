"""The closed loop (Fig. 3, Appendix B): stability, margins, verdicts, design.

Imports the stages before it (:mod:`booster_sym.numeric` and below).

- :mod:`~booster_sym.feedback.loop` — :class:`~booster_sym.feedback.loop.Loop`,
  the closed loop and B-1 as one matrix polynomial.
- :mod:`~booster_sym.feedback.loop_batch` — the closed loops of a batch.
- :mod:`~booster_sym.feedback.verdicts` — margins and per-mode verdicts.
- :mod:`~booster_sym.feedback.closedloop` — the thin closed-loop API.
- :mod:`~booster_sym.feedback.compensation` — Fig. 6: compensation verdicts.
- :mod:`~booster_sym.feedback.c2design` — the c2 design helper.
- :mod:`~booster_sym.feedback.shortcut` — the effective-slope shortcut.
- :mod:`~booster_sym.feedback.sensitivity` — derivatives of zeros and margins.
"""
