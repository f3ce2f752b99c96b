"""What a user hands the tool: vehicle, controller, dispersion, profile files.

And mode-shape tables, and Greensite's published vehicle.

Imports only :mod:`booster_sym._base` (and :mod:`booster_sym.symbolic` for the
safe parser). Every reader gives one line naming the file and the field on bad
input.

- :mod:`~booster_sym.inputs.vehicle` — vehicle files and the numeric domain.
- :mod:`~booster_sym.inputs.controller` — controller files (Fig. 3, Appendix B).
- :mod:`~booster_sym.inputs.dispersion` — dispersion files for Monte Carlo.
- :mod:`~booster_sym.inputs.profile` — flight profiles (a vehicle per time).
- :mod:`~booster_sym.inputs.modeshape` — mode-shape tables.
- :mod:`~booster_sym.inputs.greensite` — Greensite's vehicle and autopilot.
"""
