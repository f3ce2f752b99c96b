"""The numeric options of the commands, each held to a documented range.

An option that is not a number, not finite or outside its range is refused by
the parser before any work: one line naming the option, exit code 2
(``booster-sym loop: error: argument --gain-margin: must be finite, got nan``).
The limits bound the work one call may ask for.

=================  =========================  ==================================
option             range                      why
=================  =========================  ==================================
``--gain-margin``  0 ... 60 dB                a required attenuation / margin
``--phase-margin`` 0 ... 180 deg (< 180)      a required phase margin
``--top``          1 ... 100000               rows of a ranked table
``--samples``      1 ... 10^8 (MAX_SAMPLES)   Monte Carlo draws of one call
``--workers``      1 ... 256                  Dask processes
``--points``       2 ... 2000                 initial values of a parameter locus
``--step``         > 0 s, finite              a sweep's times (at most
                                              MAX_TIMES of them, checked against
                                              the profile's span)
``--tolerance``    > 0 s, finite              event bisection (at least
                                              1e-12 of the span)
=================  =========================  ==================================
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

__all__ = ["number", "integer", "gain_margin", "phase_margin", "top", "samples",
           "workers", "points", "positive_seconds", "MAX_SAMPLES", "MAX_TIMES"]

MAX_SAMPLES = 100_000_000
"""Most Monte Carlo samples one call may ask for."""

MAX_TIMES = 100_000
"""Most times one sweep may evaluate (``--step`` over the profile's span)."""


def number(lo: float = -math.inf, hi: float = math.inf, *, lo_open: bool = False,
           hi_open: bool = False) -> Callable[[str], float]:
    """An argparse ``type``: a finite float in ``[lo, hi]`` (ends open if asked).

    Parameters
    ----------
    lo, hi : float
        The range.
    lo_open, hi_open : bool
        Exclude the end.

    Returns
    -------
    callable
        ``str -> float``, raising :class:`argparse.ArgumentTypeError` with
        one line.
    """
    interval = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"

    def parse(text: str) -> float:
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") \
                from None
        if not math.isfinite(x):
            raise argparse.ArgumentTypeError(f"must be finite, got {text}")
        below = x <= lo if lo_open else x < lo
        above = x >= hi if hi_open else x > hi
        if below or above:
            raise argparse.ArgumentTypeError(f"must be in {interval}, got {x:g}")
        return x

    parse.__name__ = "number"
    parse.__doc__ = (f"A finite number in {interval}.\n\n"
                     "Parameters\n----------\ntext : str\n\n"
                     "Returns\n-------\nfloat\n")
    return parse


def integer(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse ``type``: an integer in ``[lo, hi]``.

    Parameters
    ----------
    lo, hi : int
        The range.

    Returns
    -------
    callable
        ``str -> int``, raising :class:`argparse.ArgumentTypeError` with one
        line.
    """
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") \
                from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be {lo} ... {hi}, got {v}")
        return v

    parse.__name__ = "integer"
    parse.__doc__ = (f"An integer in {lo} ... {hi}.\n\n"
                     "Parameters\n----------\ntext : str\n\n"
                     "Returns\n-------\nint\n")
    return parse


gain_margin = number(0.0, 60.0)
"""``--gain-margin`` (dB)."""
phase_margin = number(0.0, 180.0, hi_open=True)
"""``--phase-margin`` (deg)."""
top = integer(1, 100_000)
"""``--top``."""
samples = integer(1, MAX_SAMPLES)
"""``--samples``."""
workers = integer(1, 256)
"""``--workers``."""
points = integer(2, 2000)
"""``--points``."""
positive_seconds = number(0.0, lo_open=True)
"""``--step``, ``--tolerance`` (s)."""
