"""Benchmark: the batched frozen-time sweep against a per-time Python loop.

Run ``python benchmarks/bench_sweep.py [--step 0.1] [--repeats 3]``; prints a
Markdown table to stdout. Greensite's shipped profile (0-150 s) is swept at
``step`` (1501 times at 0.1 s):

* open loop: :func:`booster_sym.studies.sweep.sweep` without a controller (one
  ``BoosterModel.from_arrays``: Fig. 2, poles, zeros, cases) against
  ``BoosterModel.from_values(...)`` per time with ``fig2()``, ``poles()``,
  ``zeros()`` and ``cases()``;
* the closed-loop sweep with Greensite's autopilot (batched verdicts) against
  ``Loop`` + :func:`~booster_sym.feedback.verdicts.analyze_loop` per time;
* closed-loop roots: :func:`booster_sym.studies.sweep.closed_loop_eigenvalues` on the
  stacked closed-loop matrices against ``matrix_polynomial_roots`` per time
  (:meth:`Loop.closed_loop_poles`' route) on the same matrices (building the
  matrices, per time in both, is not timed).

:func:`run` returns the rows (``target, goal, measured, baseline,
baseline_what, met``, the layout of ``targets.md``). To hook it into
``python -m benchmarks``, add ``rows += bench_sweep.run(quick=args.quick)``
next to ``bench_batch.target_rows`` in ``benchmarks/__main__.py``.
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings

import numpy as np

__all__ = ["run", "main"]


def _best(fn, repeats: int) -> float:
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def run(step: float = 0.1, repeats: int = 3, quick: bool = False) -> list[dict]:
    """Time the batched sweep and the batched closed-loop roots against per-time loops.

    Parameters
    ----------
    step : float
        Sweep step (s) over Greensite's 0-150 s.
    repeats : int
        Best of this many runs.
    quick : bool
        Step 1 s and one repetition (a smoke run).

    Returns
    -------
    list of dict
        ``target, goal, measured, baseline, baseline_what, met``.
    """
    from booster_sym.feedback.loop import Loop
    from booster_sym.inputs.profile import find_profile
    from booster_sym.numeric.model import BoosterModel
    from booster_sym.numeric.roots import matrix_polynomial_roots
    from booster_sym.studies.sweep import (
        closed_loop_eigenvalues,
        controller_at,
        greensite_schedule,
        sweep,
        sweep_times,
    )

    if quick:
        step, repeats = 1.0, 1
    warnings.simplefilter("ignore")
    profile = find_profile("greensite")
    times = sweep_times(profile, step)
    K = len(times)

    def batched():
        sweep(profile, times=times, events=False)

    def per_time():
        for t in times:
            m = BoosterModel.from_values(profile.vehicle_values(profile.at(float(t))))
            m.fig2(warn=False), m.poles(), m.zeros(), m.cases()

    batched()  # warm-up (compiled models, JIT)
    tb = _best(batched, repeats)
    tl = _best(per_time, max(1, repeats - 1))
    def loop_at(t):
        v = profile.at(float(t))
        return Loop(BoosterModel.from_values(profile.vehicle_values(v)),
                    controller_at(greensite_schedule, profile, float(t), v))

    loops = [loop_at(t) for t in times]
    M = np.stack([lp.closed_loop_matrix() for lp in loops])
    w = np.array([float(lp.model.reference_frequency()) for lp in loops])
    closed_loop_eigenvalues(M[:2], w[:2])
    te = _best(lambda: closed_loop_eigenvalues(M, w), repeats)
    tr = _best(lambda: [matrix_polynomial_roots(M[k], w[k]) for k in range(K)],
               max(1, repeats - 1))
    from booster_sym.feedback.verdicts import analyze_loop

    tv = _best(lambda: sweep(profile, greensite_schedule, times=times,
                             events=False), 1)
    ts = _best(lambda: sweep(profile, greensite_schedule, times=times,
                             verdicts=False, events=False), 1)
    few = times[::10]
    t0 = time.perf_counter()
    for t in few:
        analyze_loop(loop_at(t))
    tp = (time.perf_counter() - t0) / len(few)
    return [
        {"target": f"closed-loop sweep with Greensite's autopilot, {K} times, "
                   "batched roots, stability and per-mode verdicts (times/s)",
         "goal": "faster than the per-time loop", "measured": K / tv,
         "baseline": 1 / tp,
         "baseline_what": f"Loop + analyze_loop per time ({len(few)} times)",
         "met": K / tv > 1 / tp},
        {"target": f"closed-loop sweep, {K} times, roots and stability only "
                   "(times/s)",
         "goal": "-", "measured": K / ts, "baseline": K / tv,
         "baseline_what": "the same with the batched verdicts", "met": True},
        {"target": f"open-loop sweep, Greensite, {K} times (times/s)",
         "goal": "faster than the per-time loop", "measured": K / tb,
         "baseline": K / tl, "baseline_what": "BoosterModel per time: fig2, "
         "poles, zeros, cases", "met": tb < tl},
        {"target": f"closed-loop roots, {K} times, N = {M.shape[-1]} (times/s)",
         "goal": "faster than the per-time roots", "measured": K / te,
         "baseline": K / tr, "baseline_what": "matrix_polynomial_roots per time "
         "(refined)", "met": te < tr},
    ]


def main(argv: list[str] | None = None) -> int:
    """``python benchmarks/bench_sweep.py [--step S] [--repeats R] [--quick]``.

    Parameters
    ----------
    argv : list of str, optional

    Returns
    -------
    int
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--step", type=float, default=0.1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    rows = run(args.step, args.repeats, args.quick)
    print("| target | goal | measured | baseline | baseline is | met |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['target']} | {r['goal']} | {r['measured']:.4g} | "
              f"{r['baseline']:.4g} | {r['baseline_what']} | "
              f"{'yes' if r['met'] else 'NO'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
