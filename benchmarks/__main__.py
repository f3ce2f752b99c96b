"""``python -m benchmarks``: every speed and memory goal, one table.

Runs, in this order, and writes under ``benchmarks/results/``:

* ``targets.md``: the goals of the numeric model object (issue 8), each
  figure next to its baseline measured in the same run, with the machine and
  the library versions (:mod:`benchmarks.bench_cli`, :mod:`benchmarks.bench_batch`);
* ``derive.md``: derivation and compile times versus the number of modes
  (:mod:`benchmarks.bench_derive`);
* ``zeros.md``: accuracy and time of the zero finders versus the number of
  modes (:mod:`benchmarks.bench_zeros`);
* ``montecarlo.md``: Monte Carlo samples/s (10^6 samples, n = 3 with a
  controller) in one process and on a 2-worker local Dask cluster, and the
  memory per million samples (:mod:`benchmarks.bench_montecarlo`);
* ``large.md``: the stages of an analysis (build, Fig. 2, poles, zeros by the
  pencil and the batch route, successive locus) at 50, 100 and 200 modes
  through the Python API, each beside a baseline of the same run
  (:mod:`benchmarks.bench_large`).

Options: ``--quick`` (fewer repetitions, smaller tables: a smoke run),
``--only targets|derive|zeros|montecarlo|large``, ``--slow`` (also the successive locus
at 200 modes in ``large.md``: several minutes more; without it that row says
it was not run). The default run takes about 20 minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
from datetime import date
from importlib import metadata
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests"))

RESULTS = HERE / "results"


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "-"


def machine() -> list[str]:
    """Lines describing the machine and the versions."""
    try:
        import threadpoolctl

        blas = "; ".join(f"{i['internal_api']} {i.get('version')} "
                         f"({i.get('num_threads')} threads)"
                         for i in threadpoolctl.threadpool_info())
    except ImportError:
        blas = "-"
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return [f"- date: {date.today().isoformat()}",
            f"- machine: {cpu}, {os.cpu_count()} cores, {platform.system()} "
            f"{platform.release()}",
            f"- python {platform.python_version()}; numpy {_version('numpy')}, "
            f"scipy {_version('scipy')}, sympy {_version('sympy')}, numba "
            f"{_version('numba')}, control {_version('control')}, booster-sym "
            f"{_version('booster-sym')}",
            f"- BLAS: {blas}"]


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    x = float(x)
    if x == 0 or 1e-3 <= abs(x) < 1e6:
        return f"{x:.3g}"
    return f"{x:.2e}"


def targets_table(rows: list[dict]) -> str:
    """The Markdown table of the target rows."""
    lines = ["| target | goal | measured | baseline (same run) | baseline is | met |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['target']} | {r['goal']} | {_fmt(r['measured'])} | "
                     f"{_fmt(r.get('baseline'))} | {r.get('baseline_what', '')} | "
                     f"{'yes' if r['met'] else '**no**'} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    """Run the benchmarks and write the tables."""
    ap = argparse.ArgumentParser(prog="python -m benchmarks",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="fewer repetitions and smaller sizes (a smoke run)")
    ap.add_argument("--only", choices=("targets", "derive", "zeros", "montecarlo",
                                       "large"),
                    default=None)
    ap.add_argument("--slow", action="store_true",
                    help="large.md: also the successive locus at 200 modes (minutes)")
    args = ap.parse_args(argv)
    from booster_sym._base.io import atomic_write_text

    RESULTS.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if args.only in (None, "targets"):
        import bench_cli

        print("benchmarks: command line and 50-mode analysis ...", file=sys.stderr)
        rows = bench_cli.run_targets(repeat=3 if args.quick else 7)
        try:
            import bench_batch
        except ImportError:
            bench_batch = None
        if bench_batch is not None:
            print("benchmarks: batched zeros ...", file=sys.stderr)
            rows += bench_batch.target_rows(quick=args.quick)
        import bench_sweep

        print("benchmarks: sweep along Greensite's flight ...", file=sys.stderr)
        rows += bench_sweep.run(quick=args.quick)
        text = "\n".join([
            "# Targets of the numeric model object", "",
            "Written by `python -m benchmarks`; every figure beside its baseline "
            "measured in the same run on this machine (absolute times are "
            "noisy here, the ratios less so).", "", *machine(), "",
            targets_table(rows), ""])
        atomic_write_text(RESULTS / "targets.md", text)
        print(text)
    if args.only in (None, "derive"):
        import bench_derive

        print("benchmarks: derivation ...", file=sys.stderr)
        bench_derive.main(["--modes", *(["1", "3"] if args.quick else
                                        ["1", "2", "3", "5", "10", "20"])])
    if args.only in (None, "zeros"):
        import bench_zeros

        print("benchmarks: zero finders ...", file=sys.stderr)
        bench_zeros.main(["--modes", *(["2", "5"] if args.quick else
                                       ["2", "5", "10", "20", "30", "50"])])
    if args.only in (None, "montecarlo"):
        import bench_montecarlo

        print("benchmarks: Monte Carlo, one process and Dask ...", file=sys.stderr)
        rows = bench_montecarlo.run(quick=args.quick)
        text = "\n".join([
            "# Monte Carlo", "",
            "Written by `python -m benchmarks --only montecarlo`; the example "
            "vehicle (n = 3) with the `example` controller, four dispersed mode "
            "parameters; every figure beside its baseline measured in the same run.",
            "", *machine(), "", targets_table(rows), ""])
        atomic_write_text(RESULTS / "montecarlo.md", text)
        print(text)
    if args.only in (None, "large"):
        import bench_large

        print("benchmarks: 50, 100, 200 modes ...", file=sys.stderr)
        bench_large.main(["--modes", *(["20", "50"] if args.quick else
                                       ["50", "100", "200"]),
                          "--repeat", "1" if args.quick else "3",
                          *(["--slow"] if args.slow else [])])
    print(f"benchmarks: done in {time.perf_counter() - t0:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
