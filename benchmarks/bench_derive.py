"""Benchmark: symbolic derivation and compilation time versus number of modes.

Run ``python benchmarks/bench_derive.py`` (optionally ``--modes 1 2 5 10``),
or ``python -m benchmarks`` for every table; each n runs in a fresh
interpreter so sympy's caches do not flatter later rows. Writes
``benchmarks/results/derive.md`` and prints the table.

Columns: the n-mode derivation (A-1 -> A-2, then the Fig. 2 relating
functions exact and approximate: the check route), the compiled generic-mode
Fig. 2 model that serves every n (generated source, both forms: what a cold
cache costs, independent of n), and the compiled full A-1 matrices for n
modes.
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
from pathlib import Path

from booster_sym._base.io import atomic_write_text

CHILD = r"""
import json, sys, time, tracemalloc
n = int(sys.argv[1])
tracemalloc.start()
t0 = time.perf_counter()
from booster_sym.symbolic.derivation import Derivation, fig2_source, full_source
t1 = time.perf_counter()
d = Derivation(n)
d.A2
t2 = time.perf_counter()
d.relating; d.relating_form("approx")
t3 = time.perf_counter()
from booster_sym.symbolic import relating
relating._relating.cache_clear()
t3b = time.perf_counter()
fig2_source("exact"); fig2_source("approx")
t4 = time.perf_counter()
full_source(n)
t5 = time.perf_counter()
peak = tracemalloc.get_traced_memory()[1]
print(json.dumps({"import": t1 - t0, "A2": t2 - t1, "fig2": t3 - t2,
                  "generic": t4 - t3b, "full": t5 - t4, "peak_MiB": peak / 2**20}))
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, nargs="+", default=[1, 2, 3, 5, 10, 20])
    ap.add_argument("--out", type=Path,
                    default=Path(__file__).parent / "results" / "derive.md")
    args = ap.parse_args(argv)
    rows = []
    for n in args.modes:
        res = subprocess.run([sys.executable, "-c", CHILD, str(n)],
                             capture_output=True, text=True, check=True)
        r = json.loads(res.stdout.strip().splitlines()[-1])
        rows.append((n, r))
        print(f"n={n}: {r}", file=sys.stderr)
    lines = ["# Derivation benchmark", "",
             f"python {platform.python_version()}, {platform.machine()}; "
             "each row a fresh interpreter; wall times in seconds, with "
             "tracemalloc on throughout (for the peak column), which slows sympy "
             "about twofold: the cold-cache cost as a user meets it is in "
             "targets.md.", "",
             "| n modes | A-1 -> A-2 | Fig. 2 exact + approx (n modes) | "
             "compiled generic mode, both forms (any n) | compiled full A-1 | "
             "peak MiB |", "|---|---|---|---|---|---|"]
    for n, r in rows:
        lines.append(f"| {n} | {r['A2']:.2f} | {r['fig2']:.2f} | {r['generic']:.2f}"
                     f" | {r['full']:.2f} | {r['peak_MiB']:.0f} |")
    text = "\n".join(lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
