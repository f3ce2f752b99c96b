"""What a person reads: text and JSON, the HTML report, LaTeX, figures.

Imports the stages before it; matplotlib only inside the plotting functions.

- :mod:`~booster_sym.output.report` — text and strict JSON of an analysis.
- :mod:`~booster_sym.output.html` — the standalone HTML (and PDF) report.
- :mod:`~booster_sym.output.loop_report` — the closed loop as JSON and figures.
- :mod:`~booster_sym.output.plots` — every figure, one style.
- :mod:`~booster_sym.output.latex` — the equation summaries typeset.
"""
