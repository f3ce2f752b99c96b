"""Frozen-time sweeps along a flight profile, open or closed loop, with events.

At every time of a sweep (the profile's rows, or a regular ``step``; the
profile interpolated linearly between rows, :mod:`booster_sym.inputs.profile`):

* batched, one :meth:`BoosterModel.from_arrays` over all times: the Fig. 2
  values, the poles, the zeros of ``(RF)_b[delta; delta_c'']`` and each
  mode's Fig. 5 case (:func:`batched_cases`, the rule of
  :func:`booster_sym.numeric.cases.mode_case` on arrays);
* with a controller: the closed-loop roots, batched
  (:class:`booster_sym.feedback.loop_batch.LoopBatch`: every time's closed-loop matrix
  polynomial assembled at once, linearized and solved as one stacked
  eigenvalue problem, :func:`closed_loop_eigenvalues`), the stability
  verdict (every root with ``Re < -1e-9 max(w, |p|)``, the rule of
  :func:`booster_sym.feedback.verdicts.analyze_loop`) and the per-mode verdicts and
  margins (:func:`booster_sym.feedback.loop_batch.batch_verdicts`: the definitions of
  :func:`~booster_sym.feedback.verdicts.analyze_loop`, vectorized over the times).
  No per-time Python loop in the hot path.

The controller may vary with time: a profile with an ``S_oc`` column is a
gain schedule (``S_oc`` and ``SR_rd`` from the profile at each time), and the
controller itself may be a function of ``t`` (:func:`greensite_schedule`:
Greensite's autopilot, whose bending filter frequency varies too).

Events: between two consecutive sweep times where a mode's case, a mode's
stabilization (``"phase"``/``"gain"``) or the stability verdict differs, the
change is located by bisection in ``t`` until the bracket is at most
``tolerance`` wide (default :data:`TOLERANCE`); the event's ``t`` is the
bracket's midpoint, so the state ``from`` holds at ``t - tolerance/2`` and
``to`` at ``t + tolerance/2`` (both evaluated, the bracket's ends). Only one
change per quantity and interval is found: two changes of the same
quantity within one step cancel and are missed (take a smaller ``step``).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from booster_sym._base.jsondoc import pair as _pair
from booster_sym.inputs.controller import Controller
from booster_sym.inputs.profile import Profile
from booster_sym.numeric.model import BoosterModel, Fig2Arrays
from booster_sym.numeric.pencil import SIGMA, closed_loop_eigenvalues

__all__ = ["TOLERANCE", "Event", "SweepResult", "batched_cases",
           "closed_loop_eigenvalues", "controller_at", "greensite_schedule",
           "sweep", "sweep_times", "sweep_json", "SIGMA"]

TOLERANCE = 1e-3
"""Default bracket width of the bisected event times (s)."""


ControllerLike = Controller | Callable[[float], Controller]


@dataclass(frozen=True)
class Event:
    """A change along the flight, located by bisection.

    Attributes
    ----------
    t : float
        Midpoint of the final bracket (s).
    mode : int or None
        1-based mode; None for stability.
    kind : {"case", "verdict", "stability"}
    before, after : Any
        The state at ``lo`` and at ``hi`` (case number or None;
        ``"phase"``/``"gain"``; ``"stable"``/``"unstable"``).
    lo, hi : float
        The bracket (``hi - lo <= tolerance``).
    """

    t: float
    mode: int | None
    kind: str
    before: Any
    after: Any
    lo: float
    hi: float

    def to_json(self) -> dict:
        """The event's JSON keys: ``t``, ``mode``, ``kind``, ``from``, ``to``.

        Returns
        -------
        dict
        """
        return {"t": float(self.t), "mode": self.mode, "kind": self.kind,
                "from": self.before, "to": self.after}


@dataclass(frozen=True)
class SweepResult:
    """Everything a sweep found.

    Attributes
    ----------
    profile : Profile
    times : numpy.ndarray
        Shape ``(K,)``.
    level : str
    fig2 : Fig2Arrays
    poles, zeros : numpy.ndarray
        ``(K, 2n + 2)`` and ``(K, 2n + 3)`` (``nan`` padded).
    cases : numpy.ndarray
        ``(K, n)`` int, 0 where undefined.
    slope_ratio, frequency_ratio : numpy.ndarray
        ``(K, n)``: ``lambda_rg/phi_g`` and ``omega sqrt(a_bar)/omega_z``.
    controlled : bool
        Whether a controller closed the loop.
    closed_loop_poles : numpy.ndarray or None
        ``(K, M)`` (``nan`` padded).
    stable : numpy.ndarray or None
        ``(K,)`` bool.
    modes : list or None
        Per time the list of :class:`~booster_sym.feedback.verdicts.ModeVerdict`.
    rigid : list or None
        Per time the :class:`~booster_sym.feedback.verdicts.RigidMargins`.
    events : list of Event
    tolerance : float
    """

    profile: Profile
    times: np.ndarray
    level: str
    fig2: Fig2Arrays
    poles: np.ndarray
    zeros: np.ndarray
    cases: np.ndarray
    slope_ratio: np.ndarray
    frequency_ratio: np.ndarray
    controlled: bool = False
    closed_loop_poles: np.ndarray | None = None
    stable: np.ndarray | None = None
    modes: list | None = None
    events: list = field(default_factory=list)
    tolerance: float = TOLERANCE
    rigid: list | None = None


# ----------------------------------------------------------------------
# batched pieces


def batched_cases(model: BoosterModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The Fig. 5 case of every mode of a batch, as :func:`~.cases.mode_case`.

    Parameters
    ----------
    model : BoosterModel
        A batch (:meth:`BoosterModel.from_arrays`), simplified or approximate.

    Returns
    -------
    cases : numpy.ndarray
        ``(N, n)`` int: 1-4, 0 where undefined (``a_bar <= 0``, no real
        tail-wags-dog frequency, ``lambda_rg = 0``, ``phi_g = 0``).
    slope_ratio : numpy.ndarray
        ``lambda_rg/phi_g`` (``nan`` where ``phi_g = 0``).
    frequency_ratio : numpy.ndarray
        ``omega sqrt(a_bar)/omega_z`` (``nan`` where undefined).
    """
    f = model.fig2()
    om = model.mode_array("omega")
    phi = model.mode_array("phi_g")
    lam = model.mode_array("lambda_rg")
    with np.errstate(all="ignore"):
        slope = np.where(phi != 0, lam / np.where(phi != 0, phi, 1.0), np.nan)
        wz = f.omega_z_sq
        ok = (f.a_bar > 0) & np.isfinite(wz) & (wz > 0)
        ratio = np.where(ok, om * np.sqrt(np.where(ok, f.a_bar, 1.0))
                         / np.sqrt(np.where(ok, wz, 1.0)), np.nan)
    defined = ok & (lam != 0) & np.isfinite(slope)
    neg, low = slope < 0, ratio < 1
    case = np.where(neg & low, 1, np.where(~neg & low, 2, np.where(neg & ~low, 3, 4)))
    return np.where(defined, case, 0).astype(int), slope, ratio


def _stable(roots: np.ndarray, w: np.ndarray) -> np.ndarray:
    mag = np.where(np.isfinite(roots), np.abs(roots), 0.0)
    tol = 1e-9 * np.maximum(w[:, None], mag)
    re = np.where(np.isfinite(roots), roots.real, -np.inf)
    return np.all(re < -tol, axis=1)


# ----------------------------------------------------------------------
# controllers along the flight


def greensite_schedule(t: float) -> Controller:
    """Greensite's autopilot at ``t``: gains and bending filter interpolated in time.

    :func:`booster_sym.inputs.greensite.autopilot_controller` (the bending filter's
    ``c2`` built per time from :func:`booster_sym.inputs.greensite.bending_filter`).

    Parameters
    ----------
    t : float
        Flight time, 0 ... 150 s.

    Returns
    -------
    Controller
    """
    from booster_sym.inputs.greensite import autopilot_controller

    return autopilot_controller(float(t))


def controller_at(controller: ControllerLike, profile: Profile, t: float,
                  values: dict | None = None) -> Controller:
    """The controller at flight time ``t``: a schedule's, then the profile's gains.

    Parameters
    ----------
    controller : Controller or callable
        A fixed controller or a function ``t -> Controller``.
    profile : Profile
        With an ``S_oc`` column its ``S_oc`` and ``SR_rd`` replace the
        controller's.
    t : float
    values : dict, optional
        ``profile.at(t)`` if already computed.

    Returns
    -------
    Controller
    """
    c = controller if isinstance(controller, Controller) else controller(float(t))
    if profile.scheduled:
        v = profile.at(t) if values is None else values
        c = replace(c, S_oc=float(v["S_oc"]), SR_rd=float(v["SR_rd"]))
    return c


# ----------------------------------------------------------------------
# the sweep


def sweep_times(profile: Profile, step: float | None = None) -> np.ndarray:
    """The sweep's times: the profile's rows, or every ``step`` s from the first row.

    Parameters
    ----------
    profile : Profile
    step : float, optional
        > 0; the last row is always included.

    Returns
    -------
    numpy.ndarray
    """
    if step is None:
        return np.array(profile.times, dtype=float)
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"step must be > 0, got {step!r}")
    t0, t1 = float(profile.times[0]), float(profile.times[-1])
    n = int(math.floor((t1 - t0) / step + 1e-9))
    t = t0 + step * np.arange(n + 1)
    if t1 - t[-1] > 1e-9 * max(1.0, abs(t1)):
        t = np.append(t, t1)
    return np.minimum(t, t1)


def _controllers(controller: ControllerLike, profile: Profile, times: np.ndarray,
                 vals: dict) -> list[Controller]:
    """The controller at every time (one, when it does not vary)."""
    if isinstance(controller, Controller) and not profile.scheduled:
        return [controller]
    return [controller_at(controller, profile, float(t),
                          {key: float(a[k]) for key, a in vals.items()})
            for k, t in enumerate(times)]


def _evaluate(profile: Profile, times: np.ndarray, controller: ControllerLike | None,
              level: str, gm: float, pm: float, verdicts: bool,
              bar: Any = None) -> dict:
    from booster_sym.feedback.loop_batch import LoopBatch, batch_verdicts

    vals = profile.values_at(times)
    model = BoosterModel.from_arrays(profile.vehicle_values(vals), profile.n_modes,
                                     level=level, name=profile.name)
    cases, slope, ratio = batched_cases(model)
    out = {"fig2": model.fig2(), "poles": model.poles(),
           "zeros": model.zeros(), "cases": cases, "slope_ratio": slope,
           "frequency_ratio": ratio}
    if controller is None:
        return out
    lb = LoopBatch(model, _controllers(controller, profile, times, vals))
    roots = lb.closed_loop_poles()
    modes = rigid = None
    if verdicts:
        bv = batch_verdicts(lb, gm, pm, roots)
        modes = [bv.mode_verdicts(k) for k in range(len(times))]
        rigid = [bv.rigid_margins(k) for k in range(len(times))]
    if bar is not None:
        bar.update(len(times))
    out.update(closed_loop_poles=roots, stable=_stable(roots, lb.w_ref),
               modes=modes, rigid=rigid)
    return out


SWEEP_CHUNK = 64
"""Times per task of a sweep on Dask."""


@dataclass(frozen=True)
class _SweepTask:
    profile: Profile
    times: np.ndarray
    controller: Any
    level: str
    gm: float
    pm: float
    verdicts: bool


def _sweep_chunk(task: _SweepTask, j: int, size: int) -> dict:
    """One chunk of a sweep's times (a Dask task)."""
    t = task.times[j * SWEEP_CHUNK: j * SWEEP_CHUNK + size]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ev = _evaluate(task.profile, t, task.controller, task.level, task.gm,
                       task.pm, task.verdicts)
    ev["chunk"] = j
    return ev


def _pad_cat(parts: list[np.ndarray]) -> np.ndarray:
    width = max(p.shape[1] for p in parts)
    return np.concatenate([np.pad(p, ((0, 0), (0, width - p.shape[1])),
                                  constant_values=np.nan) for p in parts])


def _join(parts: list[dict]) -> dict:
    """The chunks' evaluations as one (in time order)."""
    parts = sorted(parts, key=lambda p: p["chunk"])
    f = parts[0]["fig2"]
    out = {"fig2": Fig2Arrays(*(np.concatenate([getattr(p["fig2"], k) for p in parts])
                                for k in f.__dataclass_fields__)),
           "poles": _pad_cat([p["poles"] for p in parts]),
           "zeros": _pad_cat([p["zeros"] for p in parts])}
    for k in ("cases", "slope_ratio", "frequency_ratio"):
        out[k] = np.concatenate([p[k] for p in parts])
    if "closed_loop_poles" in parts[0]:
        out["closed_loop_poles"] = _pad_cat([p["closed_loop_poles"] for p in parts])
        out["stable"] = np.concatenate([p["stable"] for p in parts])
        for k in ("modes", "rigid"):
            out[k] = None if parts[0][k] is None else [x for p in parts for x in p[k]]
    return out


def _state(ev: dict, kind: str, mode: int | None, k: int = 0) -> Any:
    if kind == "case":
        c = int(ev["cases"][k, mode - 1])
        return c or None
    if kind == "stability":
        return "stable" if bool(ev["stable"][k]) else "unstable"
    return ev["modes"][k][mode - 1].stabilization


def sweep(profile: Profile, controller: ControllerLike | None = None,
          times: Sequence[float] | np.ndarray | None = None,
          step: float | None = None, level: str = "simplified",
          gain_margin_db: float = 6.0, phase_margin_deg: float = 30.0,
          verdicts: bool = True, events: bool = True,
          tolerance: float = TOLERANCE, progress: bool = False,
          workers: int | None = None, scheduler: str | None = None) -> SweepResult:
    """Sweep a profile: Fig. 2, poles, zeros, cases; closed loop with a controller.

    Parameters
    ----------
    profile : Profile
    controller : Controller or callable, optional
        A fixed controller or ``t -> Controller`` (:func:`greensite_schedule`);
        a scheduled profile's ``S_oc``/``SR_rd`` replace its gains.
    times : array_like, optional
        The times (default :func:`sweep_times` with ``step``).
    step : float, optional
        Regular step (s) instead of the profile's rows.
    level : {"simplified", "approximate"}
    gain_margin_db, phase_margin_deg : float
        Requirements of the per-mode verdicts.
    verdicts : bool
        Compute the per-mode verdicts (per time; the costly part).
    events : bool
        Locate the events by bisection.
    tolerance : float
        Bracket width of the event times (s).
    progress : bool
        A progress bar on stderr (:func:`booster_sym._base.progress.progress`).
    workers : int, optional
        Evaluate chunks of :data:`SWEEP_CHUNK` times on a local Dask cluster
        of this many processes (:func:`booster_sym._base.parallel.map_chunks`).
    scheduler : str, optional
        ... or on the Dask cluster at this address. Either way the result is
        the single-process one; the events are bisected in this process.

    Returns
    -------
    SweepResult
    """
    from booster_sym._base.progress import NullProgress
    from booster_sym._base.progress import progress as bar_of

    if level not in ("simplified", "approximate"):
        raise ValueError("the sweep needs level 'simplified' or 'approximate' "
                         "(Fig. 2 and the cases)")
    t = (sweep_times(profile, step) if times is None
         else np.asarray(times, dtype=float))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if workers is None and scheduler is None:
            bar = (bar_of(len(t), "sweep") if progress and controller is not None
                   else NullProgress())
            with bar:
                ev = _evaluate(profile, t, controller, level, gain_margin_db,
                               phase_margin_deg, verdicts, bar)
        else:
            from booster_sym._base.parallel import map_chunks

            task = _SweepTask(profile, t, controller, level, gain_margin_db,
                              phase_margin_deg, verdicts)
            chunks = [(j, min(SWEEP_CHUNK, len(t) - j * SWEEP_CHUNK))
                      for j in range((len(t) + SWEEP_CHUNK - 1) // SWEEP_CHUNK)]
            ev = _join(map_chunks(_sweep_chunk, task, chunks, workers=workers,
                                  scheduler=scheduler, progress=progress,
                                  label="sweep"))
        found = (_events(profile, t, ev, controller, level, gain_margin_db,
                         phase_margin_deg, verdicts, tolerance) if events else [])
    return SweepResult(profile, t, level, ev["fig2"], ev["poles"], ev["zeros"],
                       ev["cases"], ev["slope_ratio"], ev["frequency_ratio"],
                       controller is not None, ev.get("closed_loop_poles"),
                       ev.get("stable"), ev.get("modes"), found, tolerance,
                       ev.get("rigid"))


def _events(profile, t, ev, controller, level, gm, pm, verdicts, tol) -> list[Event]:
    n = profile.n_modes
    kinds: list[tuple[str, int | None]] = [("case", i) for i in range(1, n + 1)]
    if controller is not None:
        kinds.append(("stability", None))
        if verdicts:
            kinds += [("verdict", i) for i in range(1, n + 1)]
    cache: dict[tuple[float, bool], dict] = {}

    def state_at(x: float, kind: str, mode: int | None) -> Any:
        key = (x, kind == "verdict")
        if key not in cache:
            cache[key] = _evaluate(profile, np.array([x]), controller, level, gm,
                                   pm, key[1])
        return _state(cache[key], kind, mode)

    out = []
    for kind, mode in kinds:
        for k in range(len(t) - 1):
            a, b = _state(ev, kind, mode, k), _state(ev, kind, mode, k + 1)
            if a == b:
                continue
            lo, hi = float(t[k]), float(t[k + 1])
            after = b
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                s = state_at(mid, kind, mode)
                if s == a:
                    lo = mid
                else:
                    hi, after = mid, s
            out.append(Event(0.5 * (lo + hi), mode, kind, a, after, lo, hi))
    out.sort(key=lambda e: (e.t, e.kind, e.mode or 0))
    return out


# ----------------------------------------------------------------------
# outputs


def sweep_json(result: SweepResult) -> dict:
    """The sweep as strict-JSON data: ``times``, ``points``, ``events``.

    Parameters
    ----------
    result : SweepResult

    Returns
    -------
    dict
        ``times``; ``points``, one per time: ``t``, ``cases`` (per mode 1-4
        or null), ``zeros`` (``[re, im]``), and with a controller ``stable``
        and ``modes`` (as ``loop --json``; ``[]`` without verdicts);
        ``events``: ``t``, ``mode`` (1-based, null for stability), ``kind``,
        ``from``, ``to``.
    """
    from booster_sym._base.jsondoc import strict_json

    points = []
    for k, t in enumerate(result.times):
        z = result.zeros[k]
        p = {"t": float(t),
             "cases": [int(c) or None for c in result.cases[k]],
             "zeros": [_pair(x) for x in z[np.isfinite(z)]]}
        if result.controlled:
            p["stable"] = bool(result.stable[k])
            p["modes"] = ([m.to_json() for m in result.modes[k]]
                          if result.modes is not None else [])
        points.append(p)
    return strict_json({"times": [float(x) for x in result.times],
                        "points": points,
                        "events": [e.to_json() for e in result.events]})
