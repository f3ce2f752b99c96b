"""Benchmark: the command line as a user meets it, and the 50-mode analysis.

Every figure is measured in this run next to its baseline (also measured in
this run, on this machine):

* ``booster-sym analyze`` on the built-in vehicle with a warm cache, against
  ``python -c "import numpy, scipy.linalg"`` (wall time, median of runs);
* the same with an empty cache: derivation + compile CPU beyond the warm run
  (user + sys of the child process);
* ``booster-sym analyze`` of a 50-mode vehicle, against the same analysis with
  every continuation point of the successive locus refined (the behaviour
  before refinement was limited to each step's end points), and the accuracy
  of its zeros against the independent 60-digit reference of
  ``tests/reference_zeros.py``.

Run ``python benchmarks/bench_cli.py`` or ``python -m benchmarks``.
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from helpers import random_values  # noqa: E402

MODE_KEYS = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")
BOOSTER = ("T", "m", "I", "l_g", "m_n", "l_n", "I_n", "omega_n", "zeta_n", "SR_rd")


def vehicle_file(values: dict, n: int, path: Path) -> Path:
    """Write a random vehicle's values as a vehicle TOML file."""
    lines = [f'name = "random {n}-mode vehicle"',
             'source = "tests/helpers.py random_values"']
    lines += [f"{k} = {values[k]!r}" for k in BOOSTER]
    for i in range(1, n + 1):
        lines.append("[[modes]]")
        lines += [f"{k} = {values[f'{k}_{i}']!r}" for k in MODE_KEYS]
    path.write_text("\n".join(lines) + "\n", "utf-8")
    return path


def run(cmd: list[str], env: dict) -> tuple[float, float]:
    """Wall and child CPU (user + sys) seconds of one command."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def median_run(cmd, env, repeat) -> tuple[float, float]:
    """Median wall and CPU of ``repeat`` runs."""
    runs = [run(cmd, env) for _ in range(repeat)]
    return (statistics.median(r[0] for r in runs),
            statistics.median(r[1] for r in runs))


LOCUS_CHILD = r"""
import sys, time
from booster_sym.numeric.model import BoosterModel
from booster_sym.inputs.vehicle import load_vehicle
m = BoosterModel(load_vehicle(sys.argv[1]))
m.zeros()
t = time.perf_counter()
m.locus(refine_path=sys.argv[2] == "1")
print(time.perf_counter() - t)
"""


def run_targets(repeat: int = 5) -> list[dict]:
    """Measure the command-line targets; one dict per row of the table."""
    rows = []
    exe = [sys.executable, "-m", "booster_sym"]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, BOOSTER_SYM_CACHE=str(Path(tmp) / "cache"))
        run(exe + ["analyze"], env)  # fill the cache
        warm, warm_cpu = median_run(exe + ["analyze"], env, repeat)
        base, _ = median_run([sys.executable, "-c", "import numpy, scipy.linalg"],
                             env, repeat)
        rows.append({"target": "analyze, built-in vehicle, warm cache (wall s)",
                     "goal": "<= 0.5 s and <= 2x baseline",
                     "measured": warm, "baseline": base,
                     "baseline_what": "python -c 'import numpy, scipy.linalg'",
                     "met": warm <= 0.5 and warm <= 2 * base})
        colds = []
        for k in range(max(2, repeat // 2)):
            cenv = dict(env, BOOSTER_SYM_CACHE=str(Path(tmp) / f"cold{k}"))
            colds.append(run(exe + ["analyze"], cenv)[1])
        cold = statistics.median(colds)
        rows.append({"target": "analyze n = 3, empty cache: derivation + compile "
                               "CPU beyond the warm run (s)",
                     "goal": "<= 1 s", "measured": cold - warm_cpu,
                     "baseline": warm_cpu, "baseline_what": "warm run CPU",
                     "met": cold - warm_cpu <= 1.0})
        n = 50
        values = random_values(np.random.default_rng(50), n)
        path = vehicle_file(values, n, Path(tmp) / "v50.toml")
        run(exe + ["analyze", str(path)], env)  # compile outside the timing
        t50, _ = median_run(exe + ["analyze", str(path)], env, max(1, repeat // 2))
        old = subprocess.run([sys.executable, "-c", LOCUS_CHILD, str(path), "1"],
                             env=env, capture_output=True, text=True, check=True)
        new = subprocess.run([sys.executable, "-c", LOCUS_CHILD, str(path), "0"],
                             env=env, capture_output=True, text=True, check=True)
        t_old, t_new = float(old.stdout.split()[-1]), float(new.stdout.split()[-1])
        rows.append({"target": "analyze, 50 modes (wall s)", "goal": "<= 5 s",
                     "measured": t50, "baseline": t50 - t_new + t_old,
                     "baseline_what": "same, every locus point refined",
                     "met": t50 <= 5.0})
        rows.append({"target": "successive locus alone, 50 modes (s)",
                     "goal": "(the part the refinement change speeds up)",
                     "measured": t_new, "baseline": t_old,
                     "baseline_what": "every continuation point refined",
                     "met": t_new < t_old})
        err = zeros_error(values)
        rows.append({"target": "zeros, 50 modes: max relative error vs the "
                               "60-digit reference",
                     "goal": "<= 1e-12", "measured": err, "baseline": None,
                     "baseline_what": "", "met": err <= 1e-12})
    return rows


def zeros_error(values: dict) -> float:
    """Max relative error of the engine's zeros against the 60-digit reference."""
    from bench_zeros import worst
    from reference_zeros import reference_zeros

    from booster_sym.numeric.model import BoosterModel

    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    return worst(BoosterModel.from_values(values).zeros(), ref)


def main() -> int:
    for r in run_targets():
        print(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
