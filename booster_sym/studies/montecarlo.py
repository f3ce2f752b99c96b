"""Monte Carlo of the closed loop under dispersed vehicle data.

A :class:`MonteCarlo` is a nominal vehicle (or a flight profile at some
times), a controller (or one per time) and a
:class:`~booster_sym.inputs.dispersion.Dispersion`. :func:`run` draws the samples in
fixed chunks (:data:`booster_sym.inputs.dispersion.CHUNK`), evaluates every chunk
batched (:class:`booster_sym.feedback.loop_batch.LoopBatch`: the closed-loop roots and
:func:`~booster_sym.feedback.loop_batch.batch_verdicts`), and reduces:

* a sample is **unstable** when its closed loop is (at any of the times);
* mode ``i`` **loses its margin** when its verdict does not meet the
  requirement (``meets`` of :func:`booster_sym.feedback.verdicts.analyze_loop`: an
  attenuation of at least ``gain_margin_db`` for a gain-stabilized mode, a
  phase margin of at least ``phase_margin_deg`` for a phase-stabilized one,
  and a stable loop) at any of the times;
* each probability with its 95 % Wilson score interval (the convergence
  estimate: the interval narrows as ``1/sqrt(N)``);
* percentiles of each mode's attenuation (over its gain-stabilized samples),
  phase margin (phase-stabilized samples) and band gain margin, and of the
  rigid-body phase and gain margins;
* the worst samples: unstable ones first (largest closed-loop real part),
  then by the smallest normalized mode margin (attenuation/requirement or
  phase margin/requirement), with their draws and dispersed values.

With a profile each sample keeps its draws along the flight (a relative
draw scales the parameter at every time) and a mode's margin is the one at
its worst time. Chunks are independent tasks: :func:`run` maps them in this
process, or on Dask (:mod:`booster_sym._base.parallel`) with the same results.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym.inputs.controller import Controller
from booster_sym.inputs.dispersion import CHUNK, Dispersion, sign_rules, vehicle_keys

__all__ = ["MonteCarlo", "MonteCarloResult", "PERCENTILES", "WORST", "run",
           "run_chunk", "montecarlo_json", "wilson_interval"]

PERCENTILES = (1.0, 5.0, 50.0, 95.0, 99.0)
"""The percentiles reported of every margin."""

WORST = 10
"""Worst samples kept."""

Z95 = 1.959963984540054
"""The standard normal's 97.5 % quantile."""


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion ``k/n``.

    Parameters
    ----------
    k, n : int
        Successes and trials (``n > 0``).
    z : float
        Normal quantile (default: 95 %).

    Returns
    -------
    tuple of float
        ``(lo, hi)`` within ``[0, 1]``.
    """
    if n <= 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


@dataclass(frozen=True)
class MonteCarlo:
    """The task: nominal data, controllers, dispersions, requirements.

    Attributes
    ----------
    nominal : dict
        Vehicle key -> float (a vehicle) or ``(T,)`` array (a profile's
        values at ``times``).
    n_modes : int
    controllers : list of Controller
        One, or one per time.
    dispersion : Dispersion
    level : {"simplified", "approximate"}
    gain_margin_db, phase_margin_deg : float
        Requirements (dB, deg).
    times : numpy.ndarray or None
        The profile's times (``None``: a vehicle).
    name : str
    """

    nominal: dict
    n_modes: int
    controllers: list
    dispersion: Dispersion
    level: str = "simplified"
    gain_margin_db: float = 6.0
    phase_margin_deg: float = 30.0
    times: np.ndarray | None = None
    name: str = "vehicle"

    def __post_init__(self) -> None:
        if self.level not in ("simplified", "approximate"):
            raise ValueError("the Monte Carlo needs level 'simplified' or "
                             "'approximate'")
        T = 1 if self.times is None else len(self.times)
        if len(self.controllers) not in (1, T):
            raise ValueError(f"{len(self.controllers)} controllers for {T} times")
        self.dispersion.check_keys(vehicle_keys(self.n_modes),
                                   "the vehicle" if self.times is None
                                   else "the profile")
        if "SR_rd" in self.dispersion.names and any(
                getattr(c, "SR_rd", None) is not None for c in self.controllers):
            from booster_sym.inputs.dispersion import DispersionError

            raise DispersionError(self.dispersion.path, "parameters.SR_rd",
                                  "the controller sets SR_rd, which replaces the "
                                  "vehicle's: dispersing it would have no effect")

    @property
    def n_times(self) -> int:
        """1 for a vehicle, the number of times for a profile."""
        return 1 if self.times is None else len(self.times)

    @classmethod
    def from_vehicle(cls, vehicle: Any, controller: Controller,
                     dispersion: Dispersion, **kw: Any) -> MonteCarlo:
        """The task for one vehicle.

        Parameters
        ----------
        vehicle : Vehicle or BoosterModel or mapping
            The nominal vehicle (a value dict: glossary keys).
        controller : Controller
        dispersion : Dispersion
        **kw
            ``level``, ``gain_margin_db``, ``phase_margin_deg``.

        Returns
        -------
        MonteCarlo
        """
        from booster_sym.numeric.model import count_modes, model_values

        values = model_values(vehicle)
        name = "vehicle" if isinstance(vehicle, Mapping) else vehicle.name
        return cls(values, count_modes(values), [controller], dispersion,
                   name=str(name), **kw)

    @classmethod
    def from_profile(cls, profile: Any, controller: Any, dispersion: Dispersion,
                     times: Sequence[float] | np.ndarray | None = None,
                     step: float | None = None, **kw: Any) -> MonteCarlo:
        """The task along a flight profile.

        Parameters
        ----------
        profile : Profile
        controller : Controller or callable
            A fixed controller or ``t -> Controller``; a scheduled profile's
            gains replace its own (:func:`booster_sym.studies.sweep.controller_at`).
        dispersion : Dispersion
        times : array_like, optional
            Default the profile's rows (or every ``step`` s).
        step : float, optional
        **kw
            ``level``, ``gain_margin_db``, ``phase_margin_deg``.

        Returns
        -------
        MonteCarlo
        """
        from booster_sym.studies.sweep import _controllers, sweep_times

        t = sweep_times(profile, step) if times is None else \
            np.asarray(times, dtype=float)
        vals = profile.values_at(t)
        ctrls = _controllers(controller, profile, t, vals)
        nominal = {k: np.asarray(vals[k], dtype=float) for k in profile.vehicle_keys}
        return cls(nominal, profile.n_modes, ctrls, dispersion, times=t,
                   name=profile.name, **kw)


def _chunks(samples: int) -> list[tuple[int, int]]:
    return [(j, min(CHUNK, samples - j * CHUNK))
            for j in range((samples + CHUNK - 1) // CHUNK)]


def _valid(values: dict, rules: dict) -> np.ndarray:
    """Samples whose every value keeps its key's sign rule (and is finite)."""
    ok = None
    for k, v in values.items():
        v = np.asarray(v)
        good = np.isfinite(v)
        rule = rules.get(k, "real")
        if rule == "positive":
            good &= v > 0
        elif rule == "nonnegative":
            good &= v >= 0
        good = good.reshape(good.shape[0], -1).all(axis=1) if good.ndim else good
        ok = good if ok is None else ok & good
    return ok


def run_chunk(task: MonteCarlo, chunk: int, size: int) -> dict[str, Any]:
    """Draw and evaluate one chunk of samples.

    Parameters
    ----------
    task : MonteCarlo
    chunk : int
        The chunk's index (its samples are ``chunk * CHUNK + arange(size)``).
    size : int

    Returns
    -------
    dict
        Per-sample arrays (``valid``, ``stable``, ``max_real``, per mode
        ``meets``, ``gain_stabilized``, ``attenuation_db``,
        ``phase_margin_deg``, ``gain_margin_db``, ``score``, rigid
        ``rigid_phase_margin_deg``, ``rigid_gain_margin_db``, ``worst_time``)
        and ``worst``: the chunk's worst samples.
    """
    from booster_sym.feedback.loop_batch import LoopBatch, batch_verdicts
    from booster_sym.numeric.model import BoosterModel

    d = task.dispersion
    x = d.draws(chunk, size)
    values = d.apply(task.nominal, x)
    valid = _valid(values, sign_rules(task.n_modes))
    S, T, n = int(valid.sum()), task.n_times, task.n_modes
    flat = {k: np.ascontiguousarray(np.asarray(v)[valid]).reshape(-1)
            for k, v in values.items()}
    out: dict[str, Any] = {"chunk": chunk, "size": size, "valid": valid}
    f32 = np.float32
    if S == 0:
        empty = np.zeros((0, n))
        out.update(stable=np.zeros(0, bool), max_real=np.zeros(0), meets=empty > 0,
                   gain_stabilized=empty > 0, attenuation_db=empty.astype(f32),
                   phase_margin_deg=empty.astype(f32), gain_margin_db=empty.astype(f32),
                   score=np.zeros(0), rigid_phase_margin_deg=np.zeros(0, f32),
                   rigid_gain_margin_db=np.zeros(0, f32), worst_time=np.zeros(0, int),
                   worst=[])
        return out
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = BoosterModel.from_arrays(flat, n, level=task.level)
        index = np.tile(np.arange(len(task.controllers)), S) if \
            len(task.controllers) > 1 else None
        lb = LoopBatch(model, task.controllers, index=index)
        bv = batch_verdicts(lb, task.gain_margin_db, task.phase_margin_deg)
    roots = bv.closed_loop_poles
    re = np.where(np.isfinite(roots), roots.real, -np.inf) / lb.w_ref[:, None]
    max_real = np.max(re, axis=1).reshape(S, T)
    stable = bv.stable.reshape(S, T)
    req = np.where(bv.gain_stabilized, task.gain_margin_db, task.phase_margin_deg)
    norm = bv.margin() / req
    norm = np.where(np.isfinite(norm), norm, -np.inf).reshape(S, T, n)
    # a mode's values at its worst time
    wt = np.argmin(norm, axis=1)  # (S, n)

    def at_worst(a: np.ndarray) -> np.ndarray:
        a = a.reshape(S, T, n)
        return np.take_along_axis(a, wt[:, None, :], axis=1)[:, 0, :]

    rpm = bv.rigid_phase_margin_deg.reshape(S, T)
    rgm = bv.rigid_gain_margin_db.reshape(S, T)
    score = np.min(np.min(norm, axis=1), axis=1, initial=np.inf)
    out.update(
        stable=stable.all(axis=1), max_real=max_real.max(axis=1),
        meets=bv.meets.reshape(S, T, n).all(axis=1),
        gain_stabilized=at_worst(bv.gain_stabilized),
        attenuation_db=at_worst(bv.attenuation_db).astype(f32),
        phase_margin_deg=at_worst(bv.phase_margin_deg).astype(f32),
        gain_margin_db=at_worst(bv.gain_margin_db).astype(f32),
        score=score,
        rigid_phase_margin_deg=np.nanmin(np.where(np.isnan(rpm), np.inf, rpm),
                                         axis=1).astype(f32),
        rigid_gain_margin_db=np.nanmin(np.where(np.isnan(rgm), np.inf, rgm),
                                       axis=1).astype(f32),
        worst_time=np.argmin(np.min(norm, axis=2, initial=np.inf), axis=1))
    for key in ("rigid_phase_margin_deg", "rigid_gain_margin_db"):
        a = out[key]
        out[key] = np.where(np.isinf(a), np.nan, a).astype(f32)
    # the chunk's worst samples
    ids = chunk * CHUNK + np.nonzero(valid)[0]
    order = _worst_order(out["stable"], out["max_real"], score)[:WORST]
    xv = x[valid]
    out["worst"] = [_worst_entry(task, out, int(k), int(ids[k]), xv[k], values,
                                 np.nonzero(valid)[0][k]) for k in order]
    return out


def _worst_order(stable: np.ndarray, max_real: np.ndarray, score: np.ndarray
                 ) -> np.ndarray:
    """Unstable first (largest real part), then the smallest normalized margin."""
    key1 = np.where(stable, 1, 0)
    key2 = np.where(stable, score, -max_real)
    return np.lexsort((key2, key1))


def _worst_entry(task: MonteCarlo, out: dict, k: int, sample: int, x: np.ndarray,
                 values: dict, raw: int) -> dict:
    from booster_sym._base.jsondoc import finite_or_none as fn

    n = task.n_modes
    entry = {
        "sample": sample, "stable": bool(out["stable"][k]),
        "max_real_over_w_ref": fn(out["max_real"][k]),
        "score": fn(out["score"][k]),
        "modes": [{"mode": i + 1,
                   "stabilization": "gain" if out["gain_stabilized"][k, i]
                   else "phase",
                   "attenuation_db": fn(out["attenuation_db"][k, i]),
                   "phase_margin_deg": fn(out["phase_margin_deg"][k, i]),
                   "gain_margin_db": fn(out["gain_margin_db"][k, i]),
                   "meets": bool(out["meets"][k, i])} for i in range(n)],
        "draws": {p.name: float(x[j])
                  for j, p in enumerate(task.dispersion.parameters)},
    }
    if task.times is None:
        entry["parameters"] = {p.name: float(np.asarray(values[p.name])[raw])
                               for p in task.dispersion.parameters}
    else:
        wt = int(out["worst_time"][k])
        entry["worst_time"] = float(task.times[wt])
        entry["parameters"] = {p.name: float(np.asarray(values[p.name])[raw, wt])
                               for p in task.dispersion.parameters}
    return entry


@dataclass(frozen=True)
class MonteCarloResult:
    """The reduced Monte Carlo.

    Attributes
    ----------
    task : MonteCarlo
    samples : int
        Requested samples.
    valid : int
        Analysed samples (the others broke a sign rule).
    arrays : dict
        Per analysed sample, in sample order: ``sample`` (index), ``stable``,
        ``max_real``, ``meets``, ``gain_stabilized``, ``attenuation_db``,
        ``phase_margin_deg``, ``gain_margin_db``, ``score``,
        ``rigid_phase_margin_deg``, ``rigid_gain_margin_db``.
    worst : list of dict
    workers : int or None
        Dask workers used (``None``: this process).
    """

    task: MonteCarlo
    samples: int
    valid: int
    arrays: dict = field(repr=False)
    worst: list = field(default_factory=list)
    workers: int | None = None

    @property
    def rejected(self) -> int:
        """Samples not analysed (a drawn value broke its key's sign rule)."""
        return self.samples - self.valid

    def probability_unstable(self) -> tuple[float, tuple[float, float]]:
        """The fraction of unstable samples and its 95 % interval.

        Returns
        -------
        tuple
        """
        k = int(np.sum(~self.arrays["stable"]))
        return (k / self.valid if self.valid else math.nan,
                wilson_interval(k, self.valid))

    def probability_margin_lost(self, mode: int) -> tuple[float, tuple[float, float]]:
        """The fraction of samples where mode ``mode`` (1-based) misses its margin.

        Parameters
        ----------
        mode : int

        Returns
        -------
        tuple
        """
        k = int(np.sum(~self.arrays["meets"][:, mode - 1]))
        return (k / self.valid if self.valid else math.nan,
                wilson_interval(k, self.valid))

    def convergence(self, points: int = 30) -> dict[str, np.ndarray]:
        """The running estimate of ``probability_unstable`` and its interval.

        Parameters
        ----------
        points : int

        Returns
        -------
        dict
            ``n``, ``p``, ``lo``, ``hi`` (arrays).
        """
        bad = np.cumsum(~self.arrays["stable"])
        if not len(bad):
            z = np.zeros(0)
            return {"n": z, "p": z, "lo": z, "hi": z}
        ns = np.unique(np.geomspace(1, len(bad), points).astype(int))
        p = bad[ns - 1] / ns
        ci = np.array([wilson_interval(int(bad[m - 1]), int(m)) for m in ns])
        return {"n": ns, "p": p, "lo": ci[:, 0], "hi": ci[:, 1]}


def run(task: MonteCarlo, samples: int, workers: int | None = None,
        scheduler: str | None = None, progress: bool = False) -> MonteCarloResult:
    """Run the Monte Carlo: every chunk, here or on Dask, then reduce.

    Parameters
    ----------
    task : MonteCarlo
    samples : int
        ``> 0``.
    workers : int, optional
        Start a local Dask cluster of this many worker processes.
    scheduler : str, optional
        Connect to the Dask scheduler at this address.
    progress : bool
        A progress bar on stderr.

    Returns
    -------
    MonteCarloResult
        The same numbers for the same seed, whatever ``workers``.
    """
    from booster_sym._base.parallel import map_chunks

    if isinstance(samples, bool) or not isinstance(samples, int | np.integer) \
            or samples <= 0:
        raise ValueError(f"samples must be a positive integer, got {samples!r}")
    parts = map_chunks(run_chunk, task, _chunks(int(samples)), workers=workers,
                       scheduler=scheduler, progress=progress, label="montecarlo")
    return reduce_chunks(task, int(samples), parts, workers)


def reduce_chunks(task: MonteCarlo, samples: int, parts: list[dict],
                  workers: int | None = None) -> MonteCarloResult:
    """Join the chunks' results (in chunk order) into one result.

    Parameters
    ----------
    task : MonteCarlo
    samples : int
    parts : list of dict
        :func:`run_chunk`'s outputs.
    workers : int, optional

    Returns
    -------
    MonteCarloResult
    """
    parts = sorted(parts, key=lambda p: p["chunk"])
    keys = ("stable", "max_real", "meets", "gain_stabilized", "attenuation_db",
            "phase_margin_deg", "gain_margin_db", "score", "rigid_phase_margin_deg",
            "rigid_gain_margin_db")
    arrays = {k: np.concatenate([p[k] for p in parts]) for k in keys}
    arrays["sample"] = np.concatenate(
        [p["chunk"] * CHUNK + np.nonzero(p["valid"])[0] for p in parts])
    worst = [w for p in parts for w in p["worst"]]
    stable = np.array([w["stable"] for w in worst], dtype=bool)
    mr = np.array([w["max_real_over_w_ref"] if w["max_real_over_w_ref"] is not None
                   else -np.inf for w in worst])
    sc = np.array([w["score"] if w["score"] is not None else -np.inf for w in worst])
    order = _worst_order(stable, mr, sc)[:WORST] if worst else []
    return MonteCarloResult(task, samples, int(len(arrays["stable"])), arrays,
                            [worst[k] for k in order], workers)


def _percentiles(a: np.ndarray) -> dict[str, Any]:
    from booster_sym._base.jsondoc import finite_or_none as fn

    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    out: dict[str, Any] = {"count": int(len(a))}
    if not len(a):
        out.update({f"p{q:g}": None for q in PERCENTILES}, min=None, max=None)
        return out
    vals = np.percentile(a, PERCENTILES)
    out.update({f"p{q:g}": fn(v) for q, v in zip(PERCENTILES, vals, strict=True)})
    out.update(min=fn(a.min()), max=fn(a.max()))
    return out


def montecarlo_json(result: MonteCarloResult) -> dict:
    """The Monte Carlo as strict-JSON data.

    Parameters
    ----------
    result : MonteCarloResult

    Returns
    -------
    dict
        ``samples``, ``seed``, ``probability_unstable``,
        ``probability_unstable_ci`` (``[lo, hi]``, 95 %), ``modes`` (per mode
        ``mode``, ``probability_margin_lost`` with ``_ci``,
        ``probability_phase_stabilized``, percentiles of
        ``attenuation_db``, ``phase_margin_deg``, ``gain_margin_db``),
        ``rigid`` (percentiles), ``worst``, and ``valid``, ``rejected``,
        ``level``, ``vehicle``, ``controller``, ``dispersions``,
        ``requirements``, ``times``, ``chunk_size``, ``workers``.
    """
    from booster_sym._base.jsondoc import finite_or_none as fn

    t, a = result.task, result.arrays
    p, ci = result.probability_unstable()
    modes = []
    for i in range(1, t.n_modes + 1):
        q, qci = result.probability_margin_lost(i)
        gain = a["gain_stabilized"][:, i - 1]
        modes.append({
            "mode": i, "probability_margin_lost": fn(q),
            "probability_margin_lost_ci": [fn(qci[0]), fn(qci[1])],
            "probability_phase_stabilized": fn(float(np.mean(~gain))
                                               if len(gain) else math.nan),
            "attenuation_db": _percentiles(a["attenuation_db"][gain, i - 1]),
            "phase_margin_deg": _percentiles(a["phase_margin_deg"][~gain, i - 1]),
            "gain_margin_db": _percentiles(a["gain_margin_db"][:, i - 1]),
        })
    ctrl = t.controllers[0]
    return {
        "samples": result.samples, "seed": t.dispersion.seed,
        "valid": result.valid, "rejected": result.rejected,
        "probability_unstable": fn(p),
        "probability_unstable_ci": [fn(ci[0]), fn(ci[1])],
        "modes": modes,
        "rigid": {"phase_margin_deg": _percentiles(a["rigid_phase_margin_deg"]),
                  "gain_margin_db": _percentiles(a["rigid_gain_margin_db"])},
        "worst": result.worst,
        "level": t.level, "vehicle": t.name,
        "controller": ctrl.name if len(t.controllers) == 1 else
        f"{ctrl.name} (scheduled, {len(t.controllers)} times)",
        "dispersions": t.dispersion.to_dict(),
        "requirements": {"gain_margin_db": t.gain_margin_db,
                         "phase_margin_deg": t.phase_margin_deg},
        "times": None if t.times is None else [float(x) for x in t.times],
        "chunk_size": CHUNK, "workers": result.workers,
    }
