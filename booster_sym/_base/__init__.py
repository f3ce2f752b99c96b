"""What every stage shares: levels, files, the shipped data, progress, workers.

Nothing here imports another part of booster-sym.

- :mod:`~booster_sym._base.levels` — the model levels, forms and assumptions.
- :mod:`~booster_sym._base.io` — atomic writes and output paths.
- :mod:`~booster_sym._base.shipped` — the one lookup of shipped files by name.
- :mod:`~booster_sym._base.assign` — linear assignment (root matching).
- :mod:`~booster_sym._base.progress` — progress bars on stderr.
- :mod:`~booster_sym._base.parallel` — chunks on Dask or in this process.
"""
