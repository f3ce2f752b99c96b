"""Benchmark: Monte Carlo samples per second, one process and a 2-worker Dask cluster.

Run ``python benchmarks/bench_montecarlo.py [--samples N] [--quick]``; prints
and returns the rows of ``benchmarks/results/montecarlo.md``. The task: the
built-in example vehicle (n = 3) in the loop of the shipped ``example``
controller, four dispersed mode parameters (two correlated), the default
requirements. Measured, each beside its baseline in the same run:

* samples/s of :func:`booster_sym.studies.montecarlo.run` in this process, against
  the per-sample route (``Loop`` + ``analyze_loop`` per sample, on a few
  hundred samples);
* samples/s on a local Dask cluster of 2 worker processes (started and
  stopped inside the timing), against the single process; the results are
  checked identical;
* memory: the per-sample result arrays per million samples, and the peak
  traced allocation of one chunk's evaluation (``tracemalloc``), against
  the chunk's own result arrays.
"""

from __future__ import annotations

import argparse
import sys
import time
import tracemalloc
import warnings

__all__ = ["run", "main"]

SPEC = {
    "seed": 20261215,
    "parameters": {
        "omega_1": {"dist": "normal", "sigma": 0.1},
        "omega_2": {"dist": "normal", "sigma": 0.1},
        "lambda_rg_1": {"dist": "uniform", "low": -0.3, "high": 0.3},
        "zeta_2": {"dist": "lognormal", "sigma": 0.3},
    },
    "correlations": [{"between": ["omega_1", "omega_2"], "rho": 0.7}],
}


def run(samples: int = 1_000_000, quick: bool = False) -> list[dict]:
    """Time the Monte Carlo.

    Parameters
    ----------
    samples : int
        Samples of the timed runs.
    quick : bool
        20,000 samples (a smoke run).

    Returns
    -------
    list of dict
        ``target, goal, measured, baseline, baseline_what, met``.
    """
    from booster_sym.feedback.loop import Loop
    from booster_sym.feedback.verdicts import analyze_loop
    from booster_sym.inputs.controller import find_controller
    from booster_sym.inputs.dispersion import CHUNK, dispersion_from_dict
    from booster_sym.inputs.vehicle import builtin_vehicle
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.studies.montecarlo import MonteCarlo, montecarlo_json, run_chunk
    from booster_sym.studies.montecarlo import run as run_mc

    if quick:
        samples = 20_000
    warnings.simplefilter("ignore")
    vehicle, ctrl = builtin_vehicle("example"), find_controller("example")
    task = MonteCarlo.from_vehicle(vehicle, ctrl, dispersion_from_dict(SPEC, "spec"))
    run_chunk(task, 0, 100)  # JIT and compiled models warm
    # the per-sample baseline
    few = 200 if not quick else 40
    nominal = BoosterModel(vehicle).values()
    x = task.dispersion.draws(0, few)
    t0 = time.perf_counter()
    for k in range(few):
        v = dict(nominal)
        for j, name in enumerate(task.dispersion.names):
            v[name] = nominal[name] * (1 + x[k, j])
        analyze_loop(Loop(BoosterModel.from_values(v), ctrl))
    per_sample = few / (time.perf_counter() - t0)
    t0 = time.perf_counter()
    one = run_mc(task, samples)
    t_one = time.perf_counter() - t0
    rows = [{"target": f"Monte Carlo, n = 3 with a controller, {samples:,} samples, "
                       "one process (samples/s)",
             "goal": "faster than per-sample analyze_loop",
             "measured": samples / t_one, "baseline": per_sample,
             "baseline_what": f"Loop + analyze_loop per sample ({few} samples)",
             "met": samples / t_one > per_sample}]
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        rows.append({"target": "Monte Carlo on a 2-worker local Dask cluster",
                     "goal": "-", "measured": None, "baseline": samples / t_one,
                     "baseline_what": "not run: dask.distributed not installed",
                     "met": True})
    else:
        t0 = time.perf_counter()
        two = run_mc(task, samples, workers=2)
        t_two = time.perf_counter() - t0
        a, b = montecarlo_json(one), montecarlo_json(two)
        a.pop("workers"), b.pop("workers")
        rows.append({"target": f"Monte Carlo, {samples:,} samples, 2-worker local "
                               "Dask cluster incl. its start (samples/s)",
                     "goal": "identical results; faster than one process",
                     "measured": samples / t_two, "baseline": samples / t_one,
                     "baseline_what": "one process (same run)",
                     "met": a == b and t_two < t_one})
    arrays = sum(v.nbytes for v in one.arrays.values())
    per_million = arrays * 1e6 / max(one.valid, 1) / 2**20
    tracemalloc.start()
    part = run_chunk(task, 1, CHUNK)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    chunk_arrays = sum(v.nbytes for k, v in part.items()
                       if hasattr(v, "nbytes")) / 2**20
    rows.append({"target": "memory of the per-sample results per million samples "
                           "(MiB)", "goal": "< 200 MiB", "measured": per_million,
                 "baseline": None, "baseline_what": "-", "met": per_million < 200})
    rows.append({"target": f"peak traced memory of one chunk ({CHUNK:,} samples) "
                           "(MiB)", "goal": "-", "measured": peak / 2**20,
                 "baseline": chunk_arrays,
                 "baseline_what": "the chunk's own result arrays (MiB)", "met": True})
    return rows


def main(argv: list[str] | None = None) -> int:
    """``python benchmarks/bench_montecarlo.py [--samples N] [--quick]``.

    Parameters
    ----------
    argv : list of str, optional

    Returns
    -------
    int
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1_000_000)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    rows = run(args.samples, args.quick)
    print("| target | goal | measured | baseline | baseline is | met |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        m = "-" if r["measured"] is None else f"{r['measured']:.4g}"
        b = "-" if r["baseline"] is None else f"{r['baseline']:.4g}"
        print(f"| {r['target']} | {r['goal']} | {m} | {b} | {r['baseline_what']} | "
              f"{'yes' if r['met'] else 'NO'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
