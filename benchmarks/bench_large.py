"""Benchmark: the main stages at 50, 100 and 200 bending modes, through the API.

The command line and vehicle files stop at ``booster_sym._base.levels.MAX_MODES``
(60 modes); the Python API does not. For each ``n`` one random plausible
vehicle (``tests/helpers.py::random_values``, seed ``n``) goes through the
stages of an analysis, each timed on a fresh :class:`BoosterModel` (wall
seconds, best of ``--repeat`` for the fast stages, one run of the locus):

* **build**: ``BoosterModel.from_values(values)``;
* **Fig. 2**: ``model.fig2(warn=False)``, the compiled Fig. 2 arithmetic (the
  compiled code is loaded beforehand, on another vehicle of the same ``n``);
* **poles**: ``model.poles()``;
* **zeros, pencil**: ``roots.zeros(model)``, the Rosenbrock pencil refined,
  with error bounds (what ``model.zeros()`` and ``analyze`` use);
* **zeros, batch**: ``batched_zeros(*structured_arrays([values]))``, the
  batch route on a batch of one (its JIT compiled outside the timing);
* **successive locus**: ``model.locus()``.

Each beside a baseline measured in the same run:

* build, Fig. 2, poles: one ``numpy.linalg.eigvals`` of a random
  ``(2n + 4)``-square matrix (the size of the zero pencil), a yardstick of
  the machine;
* zeros (pencil) and the locus: the same call with the dense refinement of
  before (``roots.ARROW_MIN`` above the matrix size, ``roots.MEMO_SIZE = 0``:
  every Newton step a dense solve, two SVDs per zero, null vectors by
  inverse iteration, each step's end point solved twice);
* zeros (batch): the pencil route, ``roots.zeros``, on the same vehicle.

The growth exponent ``k`` (time ~ ``n^k``) is taken between consecutive rows
of a stage. The locus at 200 modes takes minutes: it runs only with
``--slow`` (``python -m benchmarks --slow``), and its dense baseline (tens of
minutes) never; a row says so and gives the dense route's time projected
with its exponent between 50 and 100 modes. The machine's load average is
recorded: on a shared machine every multithreaded LAPACK call slows down
many times over, the structured refinement (no LAPACK) much less.

Run ``python benchmarks/bench_large.py [--modes 50 100 200] [--slow]``;
writes ``benchmarks/results/large.md``.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests"))

from helpers import random_values  # noqa: E402

from booster_sym._base.io import atomic_write_text  # noqa: E402
from booster_sym.numeric import roots  # noqa: E402
from booster_sym.numeric.batch import batched_zeros, structured_arrays  # noqa: E402
from booster_sym.numeric.model import BoosterModel  # noqa: E402

__all__ = ["run", "table", "main", "dense_route"]

EIGVALS = "numpy.linalg.eigvals, one random (2n+4)-square matrix"
DENSE = "dense refinement of before (no structure, no memo)"
PENCIL = "the pencil route, roots.zeros"


@contextmanager
def dense_route():
    """The refinement as it was before the bordered-diagonal route and the memo."""
    old = roots.ARROW_MIN, roots.MEMO_SIZE
    roots.ARROW_MIN, roots.MEMO_SIZE = 10**9, 0
    try:
        yield
    finally:
        roots.ARROW_MIN, roots.MEMO_SIZE = old


def _best(fn, repeat: int) -> float:
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def _stage_times(values: dict, repeat: int) -> dict[str, float]:
    """Build, Fig. 2 and poles, each on a fresh model; best of ``repeat``."""
    out = {"build": math.inf, "fig2": math.inf, "poles": math.inf}
    for _ in range(repeat):
        t = time.perf_counter()
        m = BoosterModel.from_values(values)
        t1 = time.perf_counter()
        m.fig2(warn=False)
        t2 = time.perf_counter()
        m.poles()
        t3 = time.perf_counter()
        out["build"] = min(out["build"], t1 - t)
        out["fig2"] = min(out["fig2"], t2 - t1)
        out["poles"] = min(out["poles"], t3 - t2)
    return out


def _locus_time(values: dict) -> float:
    m = BoosterModel.from_values(values)
    m.fig2(warn=False)
    t = time.perf_counter()
    m.locus()
    return time.perf_counter() - t


def run(modes=(50, 100, 200), slow: bool = False, repeat: int = 3,
        log=print) -> list[dict]:
    """Measure every stage at each ``n``; one dict per table row.

    Parameters
    ----------
    modes : sequence of int
        Numbers of modes, increasing.
    slow : bool
        Also the successive locus above 100 modes.
    repeat : int
        Best of this many runs for the fast stages.
    log : callable
        Progress lines.

    Returns
    -------
    list of dict
        Keys ``n``, ``stage``, ``time``, ``baseline``, ``baseline_what``,
        ``note``.
    """
    rows = []
    for n in modes:
        values = random_values(np.random.default_rng(n), n)
        warm = random_values(np.random.default_rng(n + 10_000), n)
        BoosterModel.from_values(warm).fig2(warn=False)   # load the compiled code
        batched_zeros(*structured_arrays([warm]))          # JIT
        rng = np.random.default_rng(0)
        A = rng.standard_normal((2 * n + 4, 2 * n + 4))
        eig = _best(lambda A=A: np.linalg.eigvals(A), repeat)
        st = _stage_times(values, repeat)
        for stage, label in (("build", "build: BoosterModel.from_values"),
                             ("fig2", "Fig. 2 values: model.fig2()"),
                             ("poles", "poles: model.poles()")):
            rows.append(dict(n=n, stage=label, time=st[stage], baseline=eig,
                             baseline_what=EIGVALS))
        def pencil_zeros(v=values):
            return roots.zeros(BoosterModel.from_values(v))

        pencil = _best(pencil_zeros, repeat)
        with dense_route():
            dense = _best(pencil_zeros, repeat)
        rows.append(dict(n=n, stage="zeros, Rosenbrock pencil: roots.zeros",
                         time=pencil, baseline=dense, baseline_what=DENSE))
        batch = _best(lambda v=values: batched_zeros(*structured_arrays([v])), repeat)
        rows.append(dict(n=n, stage="zeros, batch route: batched_zeros (N = 1)",
                         time=batch, baseline=pencil, baseline_what=PENCIL))
        log(f"n={n}: build {st['build']:.2g} s, fig2 {st['fig2']:.2g} s, poles "
            f"{st['poles']:.2g} s, zeros {pencil:.3g} s (dense {dense:.3g} s), "
            f"batch {batch:.3g} s")
        label = "successive locus: model.locus()"
        if n > 100 and not slow:
            rows.append(dict(n=n, stage=label, time=None, baseline=None,
                             baseline_what=DENSE,
                             note="not run: minutes; `python -m benchmarks --slow`"))
            continue
        loc = _locus_time(values)
        log(f"n={n}: locus {loc:.3g} s")
        if n <= 100:
            with dense_route():
                base = _locus_time(values)
            log(f"n={n}: locus, dense route {base:.3g} s")
            rows.append(dict(n=n, stage=label, time=loc, baseline=base,
                             baseline_what=DENSE))
        else:
            rows.append(dict(n=n, stage=label, time=loc, baseline=None,
                             baseline_what=DENSE,
                             note="baseline not run (tens of minutes)"))
    _growth(rows)
    _project_dense_locus(rows)
    return rows


def _growth(rows: list[dict]) -> None:
    """Exponent ``k`` of time ~ n^k against the previous row of the same stage."""
    last: dict[str, dict] = {}
    for r in rows:
        prev = last.get(r["stage"])
        if prev is not None and r.get("time") and prev.get("time"):
            r["growth"] = (math.log(r["time"] / prev["time"])
                           / math.log(r["n"] / prev["n"]))
        if r.get("time"):
            last[r["stage"]] = r


def _project_dense_locus(rows: list[dict]) -> None:
    """The dense locus above 100 modes, from its growth between 50 and 100."""
    loc = [r for r in rows if r["stage"].startswith("successive locus")
           and r.get("baseline")]
    if len(loc) < 2:
        return
    a, b = loc[-2], loc[-1]
    k = math.log(b["baseline"] / a["baseline"]) / math.log(b["n"] / a["n"])
    for r in rows:
        if r["stage"].startswith("successive locus") and r["n"] > b["n"] \
                and r.get("baseline") is None:
            r["projected"] = b["baseline"] * (r["n"] / b["n"]) ** k
            r["note"] = (r.get("note", "") + f"; dense route projected "
                         f"{r['projected']:.3g} s (n^{k:.1f} from {a['n']} and "
                         f"{b['n']} modes)").lstrip("; ")


def _fmt(x) -> str:
    if x is None:
        return "-"
    return f"{x:.3g}" if x >= 1e-3 else f"{x:.2e}"


def table(rows: list[dict]) -> str:
    """The Markdown table of the rows."""
    lines = ["| n modes | stage | time (s) | baseline (s, same run) | baseline is | "
             "time / baseline | growth n^k | note |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ratio = (f"{r['time'] / r['baseline']:.3g}" if r.get("time")
                 and r.get("baseline") else "-")
        growth = f"{r['growth']:.1f}" if "growth" in r else "-"
        lines.append(f"| {r['n']} | {r['stage']} | {_fmt(r.get('time'))} | "
                     f"{_fmt(r.get('baseline'))} | {r['baseline_what']} | {ratio} | "
                     f"{growth} | {r.get('note', '')} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    """Run the benchmark and write ``benchmarks/results/large.md``."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", type=int, nargs="+", default=[50, 100, 200])
    ap.add_argument("--slow", action="store_true",
                    help="also the successive locus above 100 modes (minutes)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", type=Path, default=HERE / "results" / "large.md")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(HERE.parent))
    from benchmarks.__main__ import machine

    load0 = os.getloadavg()
    t0 = time.perf_counter()
    rows = run(sorted(args.modes), args.slow, args.repeat,
               log=lambda s: print(s, file=sys.stderr))
    load1 = os.getloadavg()
    text = "\n".join([
        "# Large n: the stages of an analysis at 50, 100 and 200 modes", "",
        "Written by `python -m benchmarks` (`--slow` for the locus at 200 "
        "modes); the Python API, which has no mode limit (the command line "
        "and vehicle files stop at 60). One random plausible vehicle per n "
        "(tests/helpers.py random_values, seed n); wall seconds, best of "
        f"{args.repeat} (the locus: one run), each beside its baseline "
        "measured in the same run. See benchmarks/bench_large.py.", "",
        *machine(),
        f"- load average (1 min) {load0[0]:.2f} at the start, {load1[0]:.2f} at "
        f"the end, on {os.cpu_count()} cores; this run took "
        f"{time.perf_counter() - t0:.0f} s", "",
        table(rows), ""])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
