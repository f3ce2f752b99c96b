"""The numeric stage: compiled Fig. 2 values, the model, its zeros and loci.

Imports :mod:`booster_sym._base`, :mod:`booster_sym.inputs` and (to compile a
derivation the first time) :mod:`booster_sym.symbolic`; the numeric path itself
never imports sympy.

- :mod:`~booster_sym.numeric.cache` — the disk cache of compiled models.
- :mod:`~booster_sym.numeric.compiled` — the generated Fig. 2 and A-1 functions.
- :mod:`~booster_sym.numeric.fig2` — Fig. 2 values of one vehicle.
- :mod:`~booster_sym.numeric.model` — :class:`BoosterModel`, the facade.
- :mod:`~booster_sym.numeric.roots` — the zeros of the relating functions.
- :mod:`~booster_sym.numeric.batch` — zeros of many vehicles at once.
- :mod:`~booster_sym.numeric.locus` — the successive root loci of Summary 1.
- :mod:`~booster_sym.numeric.fullmodel` — the unsimplified A-1.
- :mod:`~booster_sym.numeric.cases` — the Fig. 5 case of each mode.
- :mod:`~booster_sym.numeric.compare` — the simplified levels against A-1.
- :mod:`~booster_sym.numeric.phases` — Table 1: the phase at each singularity.
- :mod:`~booster_sym.numeric.zpk` — zeros, poles and gain.
"""
