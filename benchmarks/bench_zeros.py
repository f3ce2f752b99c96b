"""Benchmark: accuracy and time of the zero finders versus number of modes.

Run ``python benchmarks/bench_zeros.py [--modes 2 5 10 20 30]``. Each route is
compared with the independent 60-digit reference of
``tests/reference_zeros.py`` on the same random plausible vehicle; writes
``benchmarks/results/zeros.md``.

Routes: the Rosenbrock pencil with refinement (the engine's default), the
companion matrix of the expanded numerator refined by Newton (the check
route), ``numpy.roots`` on the raw expanded coefficients (what not to do), the
successive root-locus continuation, the batch zero finder on a batch of one
vehicle (its JIT warm-up outside the timing), and mpmath at 40 digits (80
above 30 modes, where the expanded numerator spans more decades than 40
digits hold).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from helpers import random_values  # noqa: E402
from reference_zeros import numerator_coefficients, reference_zeros  # noqa: E402

from booster_sym._base.io import atomic_write_text  # noqa: E402
from booster_sym.numeric.batch import batched_zeros, structured_arrays  # noqa: E402
from booster_sym.numeric.fig2 import numeric_model  # noqa: E402
from booster_sym.numeric.locus import successive_locus  # noqa: E402
from booster_sym.numeric.roots import zeros, zeros_companion, zeros_mpmath  # noqa: E402


def worst(ours, ref) -> float:
    """Max relative error of ``ours`` against ``ref``, root by root (nan: a
    different number of roots)."""
    ours = list(np.asarray(ours, dtype=complex))
    if len(ours) != len(ref):
        return float("nan")
    out = 0.0
    for r in ref:
        k = int(np.argmin([abs(o - r) for o in ours]))
        out = max(out, abs(ours.pop(k) - r) / abs(r))
    return out


def timed(fn):
    t = time.perf_counter()
    res = fn()
    return res, time.perf_counter() - t


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, nargs="+", default=[2, 5, 10, 20, 30])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", type=Path, default=HERE / "results" / "zeros.md")
    args = ap.parse_args(argv)
    rows = []
    for n in args.modes:
        values = random_values(np.random.default_rng(args.seed + n), n)
        numeric_model(n)  # compile outside the timings
        numeric_model(n, backend="mpmath")
        batched_zeros(*structured_arrays([values]))
        dps = 60 if n <= 30 else 100  # the reference verifies itself to dps/2
        ref = [complex(z) for z in reference_zeros(values, dps=dps)]
        raw = [float(c) for c in numerator_coefficients(values, dps=30)]
        routes = {
            "rosenbrock": lambda v=values: zeros(v).values,
            "companion+newton": lambda v=values: zeros_companion(v).values,
            "numpy.roots raw": lambda c=raw: np.roots(c[::-1]),
            "successive locus": lambda v=values: successive_locus(v)[-1].zeros,
            "batch (one row)": lambda v=values: batched_zeros(
                *structured_arrays([v])).values[0],
            "mpmath 40": lambda v=values: zeros_mpmath(v, 40).values,
        }
        if n > 30:  # the expansion spans more decades than 40 digits carry
            routes["mpmath 80"] = lambda v=values: zeros_mpmath(v, 80).values
            del routes["mpmath 40"]
        for name, fn in routes.items():
            z, dt = timed(fn)
            rows.append((n, name, worst(z, ref), dt))
            print(f"n={n:3d} {name:18s} err={rows[-1][2]:.1e} t={dt:.3f}s",
                  file=sys.stderr)
    lines = ["# Zeros of (RF)_b[delta; delta_c'']: accuracy and time", "",
             "Max relative error against a 60-digit (100 above 30 modes) mpmath "
             "reference; one random "
             f"plausible vehicle per n (seed {args.seed} + n); wall time in s.", "",
             "| n modes | route | max rel. error | time (s) |", "|---|---|---|---|"]
    lines += [f"| {n} | {name} | {err:.1e} | {dt:.3f} |" for n, name, err, dt in rows]
    text = "\n".join(lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
