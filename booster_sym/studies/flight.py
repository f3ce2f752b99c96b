"""The paper's simplifications checked along Greensite's flight, second by second.

For every flight time the vehicle of
:func:`booster_sym.inputs.greensite.greensite_vehicle`
is analysed at three levels — the unsimplified A-1 (``full``), the exact A-2
(``simplified``) and the paper's approximate forms (``approximate``) — and the
errors of the second and third against the first are recorded:

* the bending pole (``omega_1 sqrt(a_bar_1)``): relative error of the pole;
* the *high-frequency* zeros of ``delta_c''/delta`` (``|z| >= omega_1/2``:
  the bending zeros and the tail-wags-dog pair, the paper's concern), each
  matched to the full model's;
* the largest gain (dB) and phase (deg) difference of the frequency response
  in the band ``0.8 .. 1.25 x omega_1 sqrt(a_bar_1)``;
* at low frequency, the largest gain difference in the rigid-body band
  ``0.3 .. 3 rad/s`` and the largest rigid-body pole of the full model
  (``rigid_pole``: the simplified model has its double pole at 0; the
  aerodynamics move it, most at high dynamic pressure).

``python -m booster_sym.flight --out DIR`` (:mod:`booster_sym.cli.flight`)
writes a CSV of all rows, a plot of the errors versus time with the dynamic
pressure (:func:`booster_sym.output.plots.write_flight_errors`), and a Markdown
findings note (by default ``derivations/findings_simplifications.md``)
regenerated from the numbers (:func:`findings_markdown`).
"""

from __future__ import annotations

import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from booster_sym.inputs.greensite import greensite_vehicle, load_profile
from booster_sym.numeric.compare import (
    band_errors,
    band_response,
    match,
    mode_resonances,
)
from booster_sym.numeric.model import BoosterModel

__all__ = ["FlightRow", "flight_models", "flight_row", "sweep", "worst_cases",
           "findings_markdown", "NEGLECTED_HEADING",
           "include_neglected"]


@dataclass(frozen=True)
class FlightRow:
    """Errors of the simplified and approximate levels at one flight time.

    Each ``*_simplified``/``*_approximate`` pair is the same error of the two
    levels against the full model (Equation Summary A-1).

    Attributes
    ----------
    t : float
        Flight time, s.
    Q : float
        Dynamic pressure, Pa.
    omega_1 : float
        Natural frequency of the first bending mode, rad/s.
    resonance : float
        The first mode's resonance ``omega_1 sqrt(a_bar_1)`` (``a_bar_1`` of the
        simplified level), rad/s: the centre of the band.
    omega_z1 : float
        The first mode's tail-wags-dog frequency ``omega_z1`` (simplified
        level), rad/s; 0 where ``omega_z1^2 <= 0``.
    pole_err_simplified, pole_err_approximate : float
        Relative error of the first mode's upper pole against the nearest pole
        of the full model.
    hf_zero_err_simplified, hf_zero_err_approximate : float
        Largest relative error of the zeros of ``delta_c''/delta`` with
        ``|z| >= resonance/2``, each matched to a zero of the full model.
    lf_gain_db_simplified, lf_gain_db_approximate : float
        Largest gain difference in the rigid-body band :data:`LF_BAND`, dB.
    rigid_pole : float
        Largest magnitude of the full model's poles below ``resonance/2``
        (the rigid-body poles), rad/s.
    gain_db_simplified, gain_db_approximate : float
        Largest gain difference in the band ``0.8 .. 1.25 x resonance``, dB.
    phase_deg_simplified, phase_deg_approximate : float
        Largest phase difference in the same band, deg.
    """

    t: float
    Q: float
    omega_1: float
    resonance: float
    omega_z1: float
    pole_err_simplified: float
    pole_err_approximate: float
    hf_zero_err_simplified: float
    hf_zero_err_approximate: float
    lf_gain_db_simplified: float
    lf_gain_db_approximate: float
    rigid_pole: float
    gain_db_simplified: float
    gain_db_approximate: float
    phase_deg_simplified: float
    phase_deg_approximate: float


def _hf_zero_error(full: np.ndarray, other: np.ndarray, split: float) -> float:
    a, b = match(full, other)
    rel = np.abs(a - b) / np.where(np.abs(a) > 0, np.abs(a), 1.0)
    return float(rel[np.abs(a) >= split].max(initial=0.0))


LF_BAND = np.geomspace(0.3, 3.0, 25)
"""The rigid-body band of the low-frequency gain error, rad/s."""


def _lf_gain_error(full_lf: np.ndarray, model: BoosterModel) -> float:
    other = model.frequency_response(LF_BAND)
    return float(np.max(np.abs(20 * np.log10(np.abs(other / full_lf)))))


def flight_models(t: float) -> dict[str, BoosterModel]:
    """The three levels of Greensite's vehicle at flight time ``t``.

    Parameters
    ----------
    t : float
        Flight time, s.

    Returns
    -------
    dict of str to BoosterModel
        ``full``, ``simplified`` and ``approximate``.
    """
    full = BoosterModel(greensite_vehicle(t), "full")
    return {"full": full, "simplified": full.with_level("simplified"),
            "approximate": full.with_level("approximate")}


def flight_row(models: dict[str, BoosterModel], t: float, Q: float) -> FlightRow:
    """The errors of the simplified and approximate models against the full one.

    Parameters
    ----------
    models : dict of str to BoosterModel
        ``full``, ``simplified`` and ``approximate`` (:func:`flight_models`);
        the first bending mode is the one measured.
    t, Q : float
        Flight time (s) and dynamic pressure (Pa), recorded in the row.

    Returns
    -------
    FlightRow
        The errors at time ``t``.
    """
    full = models["full"]
    zf, pf = full.zeros(), full.poles()  # once per vehicle
    fig2 = {level: models[level].fig2() for level in ("simplified", "approximate")}
    first = fig2["simplified"].modes[0]
    omega_1 = float(full.mode_array("omega")[0])
    centres = mode_resonances(full)
    res = float(centres[0])
    wz1 = float(np.sqrt(first.omega_z_sq)) if (first.omega_z_sq or 0) > 0 else 0.0
    out = {}
    full_band = band_response(full, points=30, resonances=centres)
    full_lf = full.frequency_response(LF_BAND)
    for level in ("simplified", "approximate"):
        model = models[level]
        mine = fig2[level].modes[0].poles[0]
        ref = pf[np.argmin(np.abs(pf - mine))]
        out[f"pole_err_{level}"] = float(abs(mine - ref) / abs(ref))
        out[f"hf_zero_err_{level}"] = _hf_zero_error(zf, model.zeros(), 0.5 * res)
        out[f"lf_gain_db_{level}"] = _lf_gain_error(full_lf, model)
        g, ph = band_errors(full, model, points=30, full_band=full_band,
                            resonances=centres)
        out[f"gain_db_{level}"], out[f"phase_deg_{level}"] = g[0], ph[0]
    low = pf[np.abs(pf) < 0.5 * res]
    rigid = float(np.abs(low).max(initial=0.0))
    return FlightRow(t, Q, omega_1, res, wz1, rigid_pole=rigid, **out)


def sweep(times: Iterable[float] | None = None, progress: bool = False
          ) -> list[FlightRow]:
    """Rows for the given flight times (default every second, 0 ... 150 s).

    Parameters
    ----------
    times : iterable of float, optional
        Flight times, s.
    progress : bool
        Print the progress on stderr.

    Returns
    -------
    list of FlightRow
    """
    prof = load_profile()
    times = list(times) if times is not None else list(range(0, 151))
    rows = []
    for k, t in enumerate(times):
        Q = float(np.interp(t, prof["t"], prof["Q"]))
        rows.append(flight_row(flight_models(float(t)), float(t), Q))
        if progress:
            print(f"\rflight sweep: t = {t:5.1f} s ({k + 1}/{len(times)})",
                  end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    return rows


METRICS = (("pole_err", "bending pole, relative"),
           ("hf_zero_err", "high-frequency zeros, relative"),
           ("gain_db", "gain near the resonance, dB"),
           ("lf_gain_db", "low-frequency gain (0.3-3 rad/s), dB"),
           ("phase_deg", "phase near the resonance, deg"))


def worst_cases(rows: Sequence[FlightRow]) -> list[dict]:
    """For each metric and level, the worst value and the time it occurs.

    Parameters
    ----------
    rows : sequence of FlightRow
        The sweep (:func:`sweep`), at least one row.

    Returns
    -------
    list of dict
        ``metric``, ``level``, ``worst``, ``t`` and ``Q``.
    """
    out = []
    for key, label in METRICS:
        for level in ("simplified", "approximate"):
            vals = np.array([getattr(r, f"{key}_{level}") for r in rows])
            k = int(np.argmax(vals))
            out.append({"metric": label, "level": level, "worst": float(vals[k]),
                        "t": rows[k].t, "Q": rows[k].Q})
    return out


def findings_markdown(rows: Sequence[FlightRow]) -> str:
    """The findings note, with every number taken from ``rows``.

    Parameters
    ----------
    rows : sequence of FlightRow
        The sweep (:func:`sweep`), at least one row.

    Returns
    -------
    str
        Markdown.
    """
    worst = worst_cases(rows)
    maxq = max(rows, key=lambda r: r.Q)

    def w(metric, level):
        for d in worst:
            if d["metric"].startswith(metric) and d["level"] == level:
                return d
        raise KeyError(metric)

    s_hf, s_lf = w("high", "simplified"), w("low", "simplified")
    q_lf = min(rows, key=lambda r: r.Q)
    rig = max(rows, key=lambda r: r.rigid_pole)
    a_gain, s_gain = w("gain", "approximate"), w("gain", "simplified")
    s_pole = w("bending", "simplified")
    a_pole = w("bending", "approximate")
    lines = [
        "# Do the simplifying assumptions hold? Greensite's vehicle, 0-150 s",
        "",
        "Generated by `python -m booster_sym.flight` from the rows in "
        "`flight_sweep.csv`; do not edit by hand. Vehicle: "
        "`booster_sym.inputs.greensite.greensite_vehicle(t)` (first bending mode; the "
        "nozzle and mode-slope assumptions are listed in its `source`). Levels: "
        "full = Equation Summary A-1 with every term; simplified = A-2 (the three "
        "assumptions of Appendix A); approximate = the paper's ≈ forms of Fig. 2. "
        "Errors are relative to the full model; transfer function "
        "delta_c''/delta.",
        "",
        "| metric | level | worst | at t (s) | Q there (Pa) |",
        "|---|---|---|---|---|",
    ]
    for d in worst:
        lines.append(f"| {d['metric']} | {d['level']} | {d['worst']:.3g} | "
                     f"{d['t']:.0f} | {d['Q']:.0f} |")
    lines += [
        "",
        "## Findings",
        "",
        f"* **High frequency (the paper's concern).** The bending pole of the "
        f"simplified model is never off by more than {s_pole['worst']:.1e} "
        f"(relative); its high-frequency zeros (bending and tail-wags-dog) by at "
        f"most {s_hf['worst']:.1e}, at t = {s_hf['t']:.0f} s. The gain near the "
        f"resonance differs by at most {s_gain['worst']:.2f} dB. On this vehicle "
        "the paper's claim that the assumptions lose no significant accuracy for "
        "the bending behaviour holds.",
        f"* **Low frequency.** In the rigid-body band (0.3-3 rad/s) the simplified "
        f"model's gain is off by up to {s_lf['worst']:.1f} dB, worst at "
        f"t = {s_lf['t']:.0f} s (Q = {s_lf['Q']:.0f} Pa; maximum Q is "
        f"{maxq.Q:.0f} Pa at t = {maxq.t:.0f} s), against "
        f"{q_lf.lf_gain_db_simplified:.2f} dB at t = {q_lf.t:.0f} s "
        f"(Q = {q_lf.Q:.0f} Pa). The full model's rigid-body poles leave the "
        f"origin by up to {rig.rigid_pole:.2f} rad/s (t = {rig.t:.0f} s), where "
        "the simplified model keeps a double pole at 0: as the paper warns, "
        "neglecting the aerodynamics is good at low frequency only when the "
        "dynamic pressure is low.",
        f"* **The approximate forms.** Their errors are larger: up to "
        f"{a_gain['worst']:.1f} dB near the resonance (t = {a_gain['t']:.0f} s). "
        f"The approximations (a_bar ~ 1 above all) move the bending pole by up "
        f"to {a_pole['worst']:.1%}, which with 0.5 % structural damping is "
        "several resonance widths: fine for locating poles and zeros and for "
        "the qualitative analysis (the paper's use), not for gain margins at "
        "the resonance.",
        "",
        "Figure: `flight_errors.png` (errors versus time, with Q).",
    ]
    return "\n".join(lines) + "\n"


NEGLECTED_HEADING = "## What A-1 neglects, measured"
"""The heading of the findings note's last section, generated by
``python -m derivations.neglected_terms`` (``derivations/neglected_terms.md``)."""


def include_neglected(note: str, section: str) -> str:
    """The findings note with ``section`` as its last section.

    Any previous section under :data:`NEGLECTED_HEADING` (to the end of the
    note) is replaced.

    Parameters
    ----------
    note : str
        The findings note (Markdown).
    section : str
        The section, starting with :data:`NEGLECTED_HEADING`.

    Returns
    -------
    str
    """
    head = note.split("\n" + NEGLECTED_HEADING, 1)[0].rstrip("\n")
    return head + "\n\n" + section.strip("\n") + "\n"

