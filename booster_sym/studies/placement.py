"""Where to put the gyros: per-mode verdicts over a grid of gyro stations.

The paper names the gyro stations as design variables (through
``lambda_rg_i``, ``lambda_ig_i``: Observations 2 and 3). With each mode's
shape tabulated (:mod:`booster_sym.inputs.modeshape`), a rate gyro at station
``x_r`` senses ``lambda_rg_i = lambda_i(x_r)`` and an integrating gyro at
``x_i`` senses ``lambda_ig_i = lambda_i(x_i)``. :func:`placement` evaluates
every pair of a grid of stations at once (one
:class:`~booster_sym.feedback.loop_batch.LoopBatch`): closed-loop stability, each mode's
verdict and margin, and the **worst normalized margin** (the smallest over
the modes of the margin over its requirement: attenuation/``gain_margin_db``
for a gain-stabilized mode, phase margin/``phase_margin_deg`` for a
phase-stabilized one; ``-inf`` where a mode has none, below 1 where a mode
misses its requirement).

The recommended stations maximize the worst normalized margin among the
stable pairs; with ``shift > 0`` they maximize its minimum over the mode
shapes moved by ``-shift, 0, +shift`` along the vehicle (the stations of the
mode nodes and antinodes drift along a flight as propellant burns), and the
margins at the recommended stations are reported for each shift. With a
flight profile the vehicle is the profile's at several times, the shapes
drifting by ``shift`` over the flight, and the worst over the times counts.

Blending two rate gyros (the usual remedy): ``blend = (x_a, x_b)`` senses
``(1 - beta) lambda_i(x_a) + beta lambda_i(x_b)``, and the map's first axis
is the blend ratio ``beta`` in ``[0, 1]`` instead of the rate-gyro station.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym.inputs.controller import Controller
from booster_sym.inputs.modeshape import ModeShape

__all__ = ["Placement", "placement", "placement_json"]


@dataclass(frozen=True)
class Placement:
    """The verdicts over the station grid.

    Attributes
    ----------
    rate_stations : numpy.ndarray
        ``(R,)``: the rate-gyro stations (m), or the blend ratios.
    integrating_stations : numpy.ndarray
        ``(I,)``.
    stable : numpy.ndarray
        ``(R, I)`` bool.
    worst : numpy.ndarray
        ``(R, I)`` worst normalized margin (nominal shapes).
    worst_shifted : numpy.ndarray
        ``(R, I)``: its minimum over the shifted shapes (= ``worst`` without
        a shift).
    margins : numpy.ndarray
        ``(R, I, n)``: each mode's margin in its own kind (dB or deg).
    gain_stabilized, meets : numpy.ndarray
        ``(R, I, n)`` bool.
    rigid_phase_margin_deg : numpy.ndarray
        ``(R, I)``.
    recommended : tuple of int or None
        ``(r, i)`` indices, None when no pair is stable.
    at_recommended : list of dict
        Per shift (``-shift, 0, +shift``; with a profile per time, key ``t``):
        ``shift``, ``stable``, ``worst``, ``modes`` (``mode``,
        ``stabilization``, ``margin``, ``meets``).
    blend : tuple of float or None
        ``(x_a, x_b)`` when the first axis is the blend ratio.
    shift : float
    requirements : tuple of float
        ``(gain_margin_db, phase_margin_deg)``.
    """

    rate_stations: np.ndarray
    integrating_stations: np.ndarray
    stable: np.ndarray
    worst: np.ndarray
    worst_shifted: np.ndarray
    margins: np.ndarray = field(repr=False)
    gain_stabilized: np.ndarray = field(repr=False)
    meets: np.ndarray = field(repr=False)
    rigid_phase_margin_deg: np.ndarray = field(repr=False)
    recommended: tuple[int, int] | None = None
    at_recommended: list = field(default_factory=list)
    blend: tuple[float, float] | None = None
    shift: float = 0.0
    requirements: tuple[float, float] = (6.0, 30.0)


def _sensed(shapes: Sequence[ModeShape], x: np.ndarray, dx: float) -> np.ndarray:
    """``(len(x), n)``: each mode's slope at ``x`` with the shapes moved by ``dx``."""
    return np.stack([s.slope_at(x - dx) for s in shapes], axis=1)


def _evaluate(values: dict, n: int, controller: Controller, lam_rg: np.ndarray,
              lam_ig: np.ndarray, level: str, gm: float, pm: float) -> dict:
    from booster_sym.feedback.loop_batch import LoopBatch, batch_verdicts
    from booster_sym.inputs.vehicle import mode_key
    from booster_sym.numeric.model import BoosterModel

    K = lam_rg.shape[0]
    arr = {k: np.full(K, float(v)) for k, v in values.items()}
    for i in range(1, n + 1):
        arr[mode_key("lambda_rg", i)] = lam_rg[:, i - 1]
        arr[mode_key("lambda_ig", i)] = lam_ig[:, i - 1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        lb = LoopBatch(BoosterModel.from_arrays(arr, n, level=level), controller)
        bv = batch_verdicts(lb, gm, pm)
    req = np.where(bv.gain_stabilized, gm, pm)
    norm = bv.margin() / req
    norm = np.where(np.isfinite(norm), norm, -np.inf)
    return {"stable": bv.stable, "worst": np.min(norm, axis=1, initial=np.inf),
            "margins": bv.margin(), "gain": bv.gain_stabilized, "meets": bv.meets,
            "rigid_pm": bv.rigid_phase_margin_deg}


def placement(vehicle: Any, shapes: Sequence[ModeShape | None],
              controller: Controller, rate_stations: Sequence[float] | np.ndarray,
              integrating_stations: Sequence[float] | np.ndarray,
              blend: tuple[float, float] | None = None, shift: float = 0.0,
              level: str = "simplified", gain_margin_db: float = 6.0,
              phase_margin_deg: float = 30.0, profile: Any = None,
              times: Sequence[float] | np.ndarray | None = None) -> Placement:
    """The loop's verdicts for every pair of gyro stations (or blend ratio).

    Parameters
    ----------
    vehicle : Vehicle or mapping
        Its ``lambda_rg``/``lambda_ig`` are replaced by the shapes' slopes.
    shapes : sequence of ModeShape
        One per mode (none missing).
    controller : Controller
    rate_stations : array_like
        Rate-gyro stations (m), or with ``blend`` the blend ratios in [0, 1].
    integrating_stations : array_like
        Integrating-gyro stations (m).
    blend : tuple of float, optional
        ``(x_a, x_b)``: two rate gyros blended.
    shift : float
        Move the shapes by ``-shift`` and ``+shift`` (m) for the robustness.
    level : {"simplified", "approximate"}
    gain_margin_db, phase_margin_deg : float
        Requirements.
    profile : Profile, optional
        Along a flight: at each of ``times`` the profile's vehicle (its mode
        frequencies, gimbal data, booster) with the gyro slopes from the
        shapes moved by ``shift (t - t_0)/(t_1 - t_0)`` (the shapes drift
        by ``shift`` over the flight); the margins are the worst over the
        times, and the recommended stations maximize that.
    times : array_like, optional
        With a profile (default: 5 times from its first to its last row).

    Returns
    -------
    Placement

    Raises
    ------
    ValueError
        A mode without a shape, stations outside a table, a ratio outside
        [0, 1].
    """
    values = dict(vehicle.values() if hasattr(vehicle, "values") and
                  callable(vehicle.values) else vehicle)
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())
    if n == 0:
        raise ValueError("the vehicle has no bending modes")
    if len(shapes) < n or any(s is None for s in shapes[:n]):
        missing = next(i for i in range(1, n + 1)
                       if i > len(shapes) or shapes[i - 1] is None)
        raise ValueError(f"mode {missing} has no shape table (stations, phi, lambda)")
    shapes = list(shapes[:n])
    rs = np.asarray(rate_stations, dtype=float)
    xs = np.asarray(integrating_stations, dtype=float)
    lo = max(s.span()[0] for s in shapes) + abs(shift)
    hi = min(s.span()[1] for s in shapes) - abs(shift)
    pts = list(xs) + (list(blend) if blend is not None else list(rs))
    for x in pts:
        if not lo - 1e-12 <= x <= hi + 1e-12:
            raise ValueError(f"station {x:g} m is outside the shape tables "
                             f"({lo:g} ... {hi:g} m with the shift)")
    if blend is not None and (np.any(rs < 0) or np.any(rs > 1)):
        raise ValueError("blend ratios must be in [0, 1]")
    R, I_ = len(rs), len(xs)

    def sensed(dx: float) -> tuple[np.ndarray, np.ndarray]:
        ig = _sensed(shapes, xs, dx)                        # (I, n)
        if blend is None:
            rg = _sensed(shapes, rs, dx)                    # (R, n)
        else:
            a = _sensed(shapes, np.array([blend[0]]), dx)[0]
            b = _sensed(shapes, np.array([blend[1]]), dx)[0]
            rg = (1 - rs)[:, None] * a[None, :] + rs[:, None] * b[None, :]
        return np.repeat(rg, I_, axis=0), np.tile(ig, (R, 1))

    results = []
    if profile is None:
        shifts = [0.0] + ([-abs(shift), abs(shift)] if shift else [])
        for dx in shifts:
            lam_rg, lam_ig = sensed(dx)
            results.append(_evaluate(values, n, controller, lam_rg, lam_ig, level,
                                     gain_margin_db, phase_margin_deg))
    else:
        if profile.n_modes != n:
            raise ValueError(f"the profile has {profile.n_modes} modes, the vehicle "
                             f"{n}")
        t = (np.linspace(profile.times[0], profile.times[-1], 5) if times is None
             else np.asarray(times, dtype=float))
        span = float(t[-1] - t[0]) or 1.0
        shifts = [float(shift * (x - t[0]) / span) for x in t]
        from booster_sym.studies.sweep import controller_at

        for x, dx in zip(t, shifts, strict=True):
            row = profile.at(float(x))
            lam_rg, lam_ig = sensed(dx)
            results.append(_evaluate(profile.vehicle_values(row), n,
                                     controller_at(controller, profile, float(x), row),
                                     lam_rg, lam_ig, level, gain_margin_db,
                                     phase_margin_deg))
        shifts = [float(x) for x in t]  # reported per time
    nom = results[0]
    stable = nom["stable"].reshape(R, I_)
    worst = nom["worst"].reshape(R, I_)
    worst_all = np.min([r["worst"].reshape(R, I_) for r in results], axis=0)
    stable_all = np.all([r["stable"].reshape(R, I_) for r in results], axis=0)
    score = np.where(stable_all, worst_all, -np.inf)
    rec = None
    at = []
    if np.any(stable_all):
        rec = tuple(int(v) for v in np.unravel_index(np.argmax(score), score.shape))
        k = rec[0] * I_ + rec[1]
        for dx, r in zip(shifts, results, strict=True):
            key = "t" if profile is not None else "shift"
            at.append({key: dx, "stable": bool(r["stable"][k]),
                       "worst": float(r["worst"][k]),
                       "modes": [{"mode": i + 1,
                                  "stabilization": "gain" if r["gain"][k, i]
                                  else "phase",
                                  "margin": float(r["margins"][k, i]),
                                  "meets": bool(r["meets"][k, i])}
                                 for i in range(n)]})
    return Placement(rs, xs, stable, worst, worst_all,
                     nom["margins"].reshape(R, I_, n), nom["gain"].reshape(R, I_, n),
                     nom["meets"].reshape(R, I_, n), nom["rigid_pm"].reshape(R, I_),
                     rec, at, blend, float(shift), (gain_margin_db, phase_margin_deg))


def placement_json(p: Placement) -> dict:
    """Strict-JSON data: ``recommended`` and ``map``.

    Parameters
    ----------
    p : Placement

    Returns
    -------
    dict
        ``recommended``: ``rate_station`` (or ``blend_ratio``),
        ``integrating_station``, ``worst_normalized_margin``, ``margins``
        (per shift); ``map``: ``rate_stations`` (or ``blend_ratios``),
        ``integrating_stations``, ``stable`` (a list per rate station of
        booleans per integrating station), ``worst_normalized_margin`` (same
        shape, null for none), ``worst_normalized_margin_shifted``; and
        ``blend``, ``shift``, ``requirements``.
    """
    def f(x: float) -> float | None:
        x = float(x)
        return x if math.isfinite(x) else None

    first = "blend_ratio" if p.blend is not None else "rate_station"
    rec = None
    if p.recommended is not None:
        r, i = p.recommended
        rec = {first: float(p.rate_stations[r]),
               "integrating_station": float(p.integrating_stations[i]),
               "worst_normalized_margin": f(p.worst[r, i]),
               "worst_normalized_margin_shifted": f(p.worst_shifted[r, i]),
               "margins": [{**a, "worst": f(a["worst"]),
                            "modes": [{**m, "margin": f(m["margin"])}
                                      for m in a["modes"]]}
                           for a in p.at_recommended]}
        if p.blend is not None:
            rec["rate_stations"] = list(p.blend)
    axis = "blend_ratios" if p.blend is not None else "rate_stations"
    return {
        "recommended": rec,
        "map": {axis: [float(x) for x in p.rate_stations],
                "integrating_stations": [float(x) for x in p.integrating_stations],
                "stable": [[bool(b) for b in row] for row in p.stable],
                "worst_normalized_margin": [[f(x) for x in row] for row in p.worst],
                "worst_normalized_margin_shifted": [[f(x) for x in row]
                                                    for row in p.worst_shifted]},
        "blend": None if p.blend is None else list(p.blend),
        "shift": p.shift,
        "requirements": {"gain_margin_db": p.requirements[0],
                         "phase_margin_deg": p.requirements[1]},
    }


