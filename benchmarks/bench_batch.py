"""Benchmark: batched zeros (:func:`~.numeric.batch.batched_zeros`) against one
stacked ``numpy.linalg.eigvals`` over the companion matrices of the same
vehicles.

Run ``python benchmarks/bench_batch.py [--n3 100000] [--n20 20000]``; prints a
Markdown table (vehicles per second after the JIT warm-up, best of
``--repeats``, and the peak memory of the call) to stdout. :func:`run` returns
the rows as dicts; :func:`target_rows` gives the goals of the batch zero
finder in the layout of ``python -m benchmarks`` (``targets.md``), with the
accuracy against ``roots.zeros`` and the 60-digit reference.

The vehicles are random plausible ones (``tests/helpers.py::random_values``);
building their structured arrays (``roots._numerator_terms`` per vehicle, in
Python) is timed separately and is not part of either route; to keep that
part short, ``distinct`` vehicles are drawn and tiled up to the batch size.
The companion matrices are built from the numerator coefficients expanded in the
dimensionless variable (vectorized), outside the timing: only the ``eigvals``
call is timed, and its zeros are not refined (at n = 20 they are not accurate
either; it is a speed yardstick only).
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from helpers import random_values  # noqa: E402

from booster_sym.numeric.batch import batched_zeros, structured_arrays  # noqa: E402

__all__ = ["run", "target_rows", "accuracy", "companion_matrices", "table", "main"]


def _polymul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise product of polynomials, constant first: (N, la) x (N, lb)."""
    out = np.zeros((a.shape[0], a.shape[1] + b.shape[1] - 1))
    for j in range(b.shape[1]):
        out[:, j:j + a.shape[1]] += a * b[:, j:j + 1]
    return out


def companion_matrices(rigid, rate, num, den, sensed) -> np.ndarray:
    """Companion matrices ``(N, 2n+3, 2n+3)`` of the expanded numerator N(s).

    ``N = r (1 + c s) prod d_i - s^2 sum_i num_i sensed_i prod_(k != i) d_k``,
    made monic by its leading coefficient (assumed non-zero).
    """
    N, n = num.shape[0], num.shape[1]
    prefix = [np.ones((N, 1))]
    for i in range(n):
        prefix.append(_polymul(prefix[-1], den[:, i]))
    suffix = [np.ones((N, 1))]
    for i in range(n - 1, -1, -1):
        suffix.append(_polymul(suffix[-1], den[:, i]))
    suffix.reverse()
    total = _polymul(_polymul(rigid, rate), prefix[n])
    s2 = np.zeros((N, 3))
    s2[:, 2] = 1.0
    for i in range(n):
        term = _polymul(_polymul(s2, _polymul(num[:, i], sensed[:, i])),
                        _polymul(prefix[i], suffix[i + 1]))
        total[:, :term.shape[1]] -= term
    m = total.shape[1] - 1
    C = np.zeros((N, m, m))
    C[:, 0, :] = -total[:, m - 1::-1] / total[:, m:m + 1]
    idx = np.arange(m - 1)
    C[:, idx + 1, idx] = 1.0
    return C


def _vehicles(n: int, count: int, seed: int, distinct: int) -> tuple:
    """Structured arrays of ``count`` vehicles: ``distinct`` random ones, tiled."""
    rng = np.random.default_rng(seed)
    t = time.perf_counter()
    arrays = structured_arrays([random_values(rng, n) for _ in range(distinct)])
    build = (time.perf_counter() - t) / distinct
    reps = -(-count // distinct)
    return tuple(np.concatenate([a] * reps)[:count] for a in arrays), build


def _timed(fn, repeats: int) -> tuple[float, object]:
    best, out = np.inf, None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def _peak(fn) -> float:
    """Peak traced allocation of one call, MiB."""
    tracemalloc.start()
    tracemalloc.reset_peak()
    fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / 2**20


def run(n3: int = 100_000, n20: int = 20_000, repeats: int = 3, seed: int = 7,
        distinct: int = 5_000) -> list[dict]:
    """Time both routes at n = 3 and n = 20.

    Parameters
    ----------
    n3, n20 : int
        Batch sizes at 3 and 20 modes (0 skips).
    repeats : int
        Best of this many runs.
    seed : int
        Seed of the random vehicles.
    distinct : int
        Distinct vehicles generated (tiled up to the batch size; building the
        value dicts and structured arrays in Python is the slow part).

    Returns
    -------
    list of dict
        One row per (n, route): ``n, N, route, seconds, per_second,
        speedup`` (batch over eigvals), ``peak_mib`` (tracemalloc peak of
        one call), ``fallback`` (rows that took the fallback), ``build_us``
        (structured arrays per vehicle, microseconds).
    """
    rows = []
    for n, N in ((3, n3), (20, n20)):
        if N <= 0:
            continue
        arrays, build = _vehicles(n, N, seed + n, min(distinct, N))
        batched_zeros(*(a[:8] for a in arrays))                 # JIT warm-up
        t_batch, res = _timed(lambda a=arrays: batched_zeros(*a), repeats)
        peak_batch = _peak(lambda a=arrays: batched_zeros(*a))
        C = companion_matrices(*arrays[:5])
        np.linalg.eigvals(C[:8])
        t_eig, _ = _timed(lambda C=C: np.linalg.eigvals(C), repeats)
        peak_eig = _peak(lambda C=C: np.linalg.eigvals(C))
        common = {"n": n, "N": N, "build_us": build * 1e6}
        rows.append({**common, "route": "batched_zeros (numba Aberth)",
                     "seconds": t_batch, "per_second": N / t_batch,
                     "speedup": t_eig / t_batch, "peak_mib": peak_batch,
                     "fallback": int(res.fallback.sum())})
        rows.append({**common, "route": "stacked numpy.linalg.eigvals",
                     "seconds": t_eig, "per_second": N / t_eig, "speedup": 1.0,
                     "peak_mib": peak_eig, "fallback": 0})
    return rows


def api_rate(n: int = 3, N: int = 100_000, repeats: int = 3, seed: int = 7,
             distinct: int = 5_000) -> dict:
    """Vehicles/s of the public batch API: ``from_arrays``, ``zeros()`` and ``poles()``.

    Everything a user's call costs is timed: building the model from the
    glossary arrays, the compiled Fig. 2 evaluation, the structured arrays,
    the zeros and the poles.

    Parameters
    ----------
    n, N : int
        Modes and batch size.
    repeats : int
        Best of this many runs.
    seed, distinct : int
        Random vehicles (``distinct`` drawn, tiled up to ``N``).

    Returns
    -------
    dict
        ``seconds``, ``per_second``, ``peak_mib`` (tracemalloc peak of one
        call) and ``maxrss_mib`` (the process's peak resident size after it).
    """
    from booster_sym.numeric.model import BoosterModel

    rng = np.random.default_rng(seed)
    vs = [random_values(rng, n) for _ in range(min(distinct, N))]
    idx = np.arange(N) % len(vs)
    arrays = {k: np.array([v[k] for v in vs])[idx] for k in vs[0]}

    def call():
        m = BoosterModel.from_arrays(arrays, n)
        return m.zeros(), m.poles()

    BoosterModel.from_arrays({k: a[:8] for k, a in arrays.items()}, n).zeros()
    t, _ = _timed(call, repeats)
    peak = _peak(call)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"seconds": t, "per_second": N / t, "peak_mib": peak, "maxrss_mib": rss}


def accuracy(per_n: int = 300, n20: int = 5, seed: int = 11) -> dict:
    """Worst errors of the batch against ``roots.zeros`` and the reference.

    Parameters
    ----------
    per_n : int
        Random vehicles per n = 0..6 compared with ``roots.zeros`` root by root.
    n20 : int
        Vehicles with 20 modes compared with ``reference_zeros`` (60 digits,
        a few seconds each).
    seed : int

    Returns
    -------
    dict
        ``worst_vs_zeros`` (max over zeros of ``|z - z_ref| / max(|z_ref|,
        w)``), ``worst_well_conditioned`` (the same over zeros of condition
        number <= 1e3), ``worst_excess`` (max of the error over
        ``max(1e-12, 32 eps condition)``, the test's criterion: <= 1 passes),
        ``worst_vs_reference`` (n = 20, relative).
    """
    from reference_zeros import reference_zeros

    from booster_sym.numeric.roots import zeros

    rng = np.random.default_rng(seed)
    eps = np.finfo(float).eps
    worst = well = excess = 0.0
    for n in range(7):
        vehicles = [random_values(rng, n, aero=bool(k % 2)) for k in range(per_n)]
        arrays = structured_arrays(vehicles)
        res = batched_zeros(*arrays)
        for v, values in enumerate(vehicles):
            ours = res.values[v][~np.isnan(res.values[v])]
            cond = res.conditions[v][~np.isnan(res.values[v])]
            free = list(range(len(ours)))
            for r in zeros(values).values:
                k = min(free, key=lambda j, r=r: abs(ours[j] - r))
                free.remove(k)
                err = abs(ours[k] - r) / max(abs(r), arrays[5][v])
                c = 1.0 if np.isnan(cond[k]) else cond[k]
                worst = max(worst, err)
                well = max(well, err) if c <= 1e3 else well
                excess = max(excess, err / max(1e-12, 32 * eps * c))
    ref_worst = 0.0
    for k in range(n20):
        values = random_values(np.random.default_rng(seed + 100 + k), 20)
        ref = np.array([complex(z) for z in reference_zeros(values, dps=60)])
        ours = batched_zeros(*structured_arrays([values])).values[0]
        for z in ours:
            ref_worst = max(ref_worst, float(np.min(np.abs(ref - z)) / abs(z)))
    return {"worst_vs_zeros": worst, "worst_well_conditioned": well,
            "worst_excess": excess, "worst_vs_reference": ref_worst}


def target_rows(quick: bool = False) -> list[dict]:
    """The goals of the batched zero finder, as rows of ``targets.md``.

    Parameters
    ----------
    quick : bool
        Smaller batches and fewer comparisons (a smoke run).

    Returns
    -------
    list of dict
        ``target, goal, measured, baseline, baseline_what, met`` per row.
    """
    n3, n20 = (20_000, 4_000) if quick else (100_000, 20_000)
    rows = run(n3=n3, n20=n20, repeats=2 if quick else 3,
               distinct=2_000 if quick else 5_000)
    b3, e3, b20, e20 = rows
    api = api_rate(3, n3, repeats=2 if quick else 3)
    acc = accuracy(per_n=40 if quick else 300, n20=1 if quick else 3)
    eig = "stacked numpy.linalg.eigvals on the companion matrices, same vehicles"
    return [
        {"target": f"BoosterModel.from_arrays(...).zeros() + .poles(), n = 3, "
                   f"N = {n3}: the whole public call (vehicles/s)",
         "goal": ">= 300,000 and >= 4x eigvals", "measured": api["per_second"],
         "baseline": e3["per_second"], "baseline_what": eig,
         "met": api["per_second"] >= 3e5 and api["per_second"] >= 4 * e3["per_second"]},
        {"target": f"the same call: peak memory (MiB, tracemalloc; process peak RSS "
                   f"{api['maxrss_mib']:.0f} MiB)",
         "goal": "< 1024", "measured": api["peak_mib"], "baseline": e3["peak_mib"],
         "baseline_what": "eigvals call (tracemalloc)",
         "met": api["peak_mib"] < 1024 and api["maxrss_mib"] < 1024},
        {"target": f"batched zeros, n = 3, N = {n3} (vehicles/s)",
         "goal": ">= 300,000", "measured": b3["per_second"],
         "baseline": e3["per_second"], "baseline_what": eig,
         "met": b3["per_second"] >= 3e5},
        {"target": "batched zeros, n = 3: speed-up over stacked eigvals",
         "goal": ">= 4x", "measured": b3["speedup"], "baseline": 1.0,
         "baseline_what": eig, "met": b3["speedup"] >= 4},
        {"target": f"batched zeros, n = 3, N = {n3}: peak memory of the call (MiB)",
         "goal": "< 1024", "measured": b3["peak_mib"], "baseline": e3["peak_mib"],
         "baseline_what": "eigvals call (tracemalloc)", "met": b3["peak_mib"] < 1024},
        {"target": f"batched zeros, n = 20, N = {n20} (vehicles/s)",
         "goal": ">= 10,000", "measured": b20["per_second"],
         "baseline": e20["per_second"], "baseline_what": eig,
         "met": b20["per_second"] >= 1e4},
        {"target": "batched zeros, n = 20: max relative error vs 60-digit reference",
         "goal": "<= 1e-10", "measured": acc["worst_vs_reference"],
         "baseline": None, "baseline_what": "tests/reference_zeros.py",
         "met": acc["worst_vs_reference"] <= 1e-10},
        {"target": "batched zeros, n = 0..6: max error vs roots.zeros, zeros of "
                   "condition <= 1e3", "goal": "<= 1e-12",
         "measured": acc["worst_well_conditioned"], "baseline": None,
         "baseline_what": "roots.zeros per vehicle (relative to max(|z|, w))",
         "met": acc["worst_well_conditioned"] <= 1e-12},
        {"target": "batched zeros, n = 0..6: max error vs roots.zeros, all zeros",
         "goal": "<= max(1e-12, 32 eps cond)", "measured": acc["worst_vs_zeros"],
         "baseline": None, "baseline_what": "ratio to the goal: "
                                            f"{acc['worst_excess']:.2f}",
         "met": acc["worst_excess"] <= 1},
    ]


def table(rows: list[dict]) -> str:
    """The rows as a Markdown table."""
    lines = ["| n | N | route | time (s) | vehicles/s | vs eigvals | peak MiB "
             "| fallback rows |", "|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['n']} | {r['N']} | {r['route']} | {r['seconds']:.3f} | "
              f"{r['per_second']:,.0f} | {r['speedup']:.1f}x | {r['peak_mib']:.1f} | "
              f"{r['fallback']} |" for r in rows]
    return "\n".join(lines)


def main(argv=None) -> int:
    """Print the speed table (and, with ``--accuracy``, the worst errors)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n3", type=int, default=100_000)
    ap.add_argument("--n20", type=int, default=20_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--distinct", type=int, default=5_000,
                    help="distinct random vehicles, tiled up to N")
    ap.add_argument("--accuracy", action="store_true",
                    help="also compare with roots.zeros and the 60-digit reference")
    args = ap.parse_args(argv)
    rows = run(args.n3, args.n20, args.repeats, args.seed, args.distinct)
    print("# Batched zeros of (RF)_b[delta; delta_c'']\n")
    print(table(rows))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    builds = ", ".join(f"n = {r['n']}: {r['build_us']:.0f} us"
                       for r in rows[::2])
    print(f"\nProcess peak RSS {rss:.0f} MiB. Structured arrays from value dicts "
          f"(Python, per vehicle, not timed above): {builds}.")
    if args.accuracy:
        acc = accuracy()
        print("\n| accuracy | worst |\n|---|---|")
        for key, value in acc.items():
            print(f"| {key} | {value:.2e} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
