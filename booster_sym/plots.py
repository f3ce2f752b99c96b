"""Deprecated path: moved to :mod:`booster_sym.output.plots`."""

from booster_sym._base.moved import forward

__getattr__, __dir__ = forward(__name__, "booster_sym.output.plots")
