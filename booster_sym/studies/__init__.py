"""Many loops at once: along a flight, under dispersions, versus a parameter.

Imports the stages before it (:mod:`booster_sym.feedback` and below).

- :mod:`~booster_sym.studies.sweep` — frozen-time sweeps along a profile.
- :mod:`~booster_sym.studies.montecarlo` — the loop under dispersions.
- :mod:`~booster_sym.studies.paramlocus` — loci versus any parameter.
- :mod:`~booster_sym.studies.placement` — gyro placement.
- :mod:`~booster_sym.studies.flight` — the model levels along Greensite's flight.
"""
