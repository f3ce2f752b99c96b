# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # What A-1 neglects, measured
#
# Equation Summary A-1 neglects (among others) the distributed aerodynamic force
# on the bending modes and aerodynamic pitch damping. Both exist in the engine
# as optional terms beyond A-1 (`booster_sym.symbolic.equations.BEYOND_A1`, derived in
# the multibody model of `derivations/summary_A1.py`; vehicle keys `phi_p`,
# `lambda_p` per mode and `Cmq_qSl`, default 0). This script estimates their
# constants for the shipped vehicles and along Greensite's flight and measures
# what they change in the full model: the poles and zeros near each mode and
# the frequency response of delta_c''/delta around it, each term alone and both.
#
# Run from the repository root: `python -m derivations.neglected_terms [--step
# S]`. It writes `derivations/neglected_terms.md` and puts the same text into
# the findings note `derivations/findings_simplifications.md` (as its last
# section; `python -m booster_sym.flight` keeps it there). Every frequency
# response is checked against the multibody model's own transfer function
# (a second route that uses nothing of the engine's A-1), every moved pole and
# zero is checked to be a pole or zero of the multibody model.

# %%
"""The terms beyond A-1 (modal aerodynamics, pitch damping), measured.

Run ``python -m derivations.neglected_terms [--step S] [--out FILE.md]``.
:func:`estimates` gives the constants of one vehicle, :func:`measure` the
changes they make, :func:`flight` the same along Greensite's flight.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

if not __package__:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from booster_sym.inputs.modeshape import beam_shapes  # noqa: E402
from booster_sym.inputs.vehicle import builtin_vehicle  # noqa: E402
from booster_sym.numeric.fullmodel import full_zeros_poles  # noqa: E402
from derivations.summary_A1 import multibody_transfer  # noqa: E402

__all__ = ["CASES", "VEHICLES", "GREENSITE_LENGTH", "estimates", "Change",
           "measure", "flight", "markdown", "main"]

CASES: dict[str, tuple[str, ...]] = {
    "modal aero": ("modal-aero",),
    "pitch damping": ("pitch-damping",),
    "both": ("modal-aero", "pitch-damping"),
}
"""The terms beyond A-1 switched on, per measured case."""

VEHICLES: tuple[str, ...] = ("example", "greensite_t000", "greensite_t040",
                             "greensite_t072", "greensite_t110", "greensite_t150")
"""The shipped vehicles measured."""

GREENSITE_LENGTH = 23.0
"""Greensite's vehicle length (m) as ``booster_sym.inputs.greensite`` assumes it: the
uniform free-free beam whose end slope gives ``lambda_g``."""

_BAND = (0.8, 1.25)  # the band around a mode, in units of omega_i
_RIGID_BAND = (0.3, 3.0)  # rad/s
_ALL = ("modal-aero", "pitch-damping")


def estimates(values: Mapping[str, float], n: int, shapes: str = "beam"
              ) -> dict[str, float]:
    """First-principles constants of the terms beyond A-1 for one vehicle.

    * ``phi_p_i``, ``lambda_p_i``: the mode's deflection and slope at the centre
      of pressure ``x = l_p``, from a beam-like mode shape: ``shapes="table"``
      reads the shipped ``example_shapes`` vehicle's tabulated shapes (the
      example with free-free beam shapes of 40 m, scaled to its ``phi_g``);
      ``shapes="beam"`` takes the first free-free mode of a uniform beam of
      :data:`GREENSITE_LENGTH` with the gimbal at its aft end (the beam
      ``booster_sym.inputs.greensite`` takes ``lambda_g`` from), scaled so that its
      gimbal deflection is the vehicle's ``phi_g_i``.
    * ``Cmq_qSl = CNa_qS l_p^2 / V``: the lumped slender-body estimate, the
      normal force at the centre of pressure with the angle of attack
      ``-l_p theta'/V`` the pitch rate makes there (its moment ``-l_p`` times
      that force; negative, i.e. damping, for ``CNa_qS < 0``).

    Parameters
    ----------
    values : mapping of str to float
        The vehicle constants by glossary name.
    n : int
        Number of bending modes.
    shapes : {"beam", "table"}, default "beam"
        Where the mode shapes come from.

    Returns
    -------
    dict of str to float
        ``Cmq_qSl`` and per mode ``phi_p_i``, ``lambda_p_i``.
    """
    l_p, l_g = float(values["l_p"]), float(values["l_g"])
    out = {"Cmq_qSl": float(values["CNa_qS"]) * l_p**2 / float(values["V"])}
    if shapes == "table":
        table = builtin_vehicle("example_shapes").shapes
        for i in range(1, n + 1):
            out[f"phi_p_{i}"] = float(table[i - 1].deflection(l_p))
            out[f"lambda_p_{i}"] = float(table[i - 1].slope_at(l_p))
        return out
    if n != 1:
        raise ValueError("the beam estimate is for the first mode only")
    beam = beam_shapes(GREENSITE_LENGTH, l_g, 1, [-l_g, 0.0, l_p,
                                                   GREENSITE_LENGTH - l_g])[0]
    scale = float(values["phi_g_1"]) / float(beam.deflection(-l_g))
    out["phi_p_1"] = scale * float(beam.deflection(l_p))
    out["lambda_p_1"] = scale * float(beam.slope_at(l_p))
    return out


@dataclass(frozen=True)
class Change:
    """What one case beyond A-1 changes near one mode (relative to A-1).

    Attributes
    ----------
    mode : int
        The bending mode.
    pole, pole_base : complex
        The mode's pole with the terms and in A-1.
    zeta, zeta_base : float
        Its damping ratio ``-Re/|p|``.
    zero_shift : float
        Relative shift of the zero nearest the mode (``|dz|/|z|``).
    response : float
        Largest ``|H/H_A1 - 1|`` over the band ``0.8 .. 1.25 omega_i``.
    gain_db, phase_deg : float
        Largest change of the gain (dB) and phase (deg) over the band.
    peak_db : float
        Change of the band's peak gain (dB): the resonance's height.
    rigid_response : float
        Largest ``|H/H_A1 - 1|`` over the rigid-body band ``0.3 .. 3 rad/s``.
    checks : int
        Second-route checks that held for these numbers.
    """

    mode: int
    pole: complex
    pole_base: complex
    zeta: float
    zeta_base: float
    zero_shift: float
    response: float
    gain_db: float
    phase_deg: float
    peak_db: float
    rigid_response: float
    checks: int

    @property
    def pole_shift(self) -> float:
        """``|p - p_A1| / |p_A1|``."""
        return abs(self.pole - self.pole_base) / abs(self.pole_base)


def _nearest(xs: np.ndarray, target: complex) -> complex:
    return complex(xs[np.argmin(np.abs(xs - target))])


def _response(values: Mapping[str, float], w: np.ndarray) -> np.ndarray:
    from booster_sym.numeric.fullmodel import full_model
    from booster_sym.numeric.roots import count_modes

    fm = full_model(count_modes(values))
    return np.array([fm.transfer(values, 1j * x) for x in w])


def measure(values: Mapping[str, float], n: int, extra: Mapping[str, float],
            beyond: tuple[str, ...]) -> list[Change]:
    """The changes one case makes, per mode, each number checked twice.

    Parameters
    ----------
    values : mapping of str to float
        The vehicle (A-1: no constants beyond it).
    n : int
        Number of bending modes.
    extra : mapping of str to float
        The estimated constants (:func:`estimates`); only those of ``beyond``
        are used.
    beyond : tuple of str
        The terms switched on.

    Returns
    -------
    list of Change
        One per mode.

    Raises
    ------
    AssertionError
        Where the engine's full model and the multibody model disagree.
    """
    keep = [k for k in extra if ("pitch-damping" in beyond if k == "Cmq_qSl"
                                 else "modal-aero" in beyond)]
    new = dict(values, **{k: extra[k] for k in keep})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        z0, p0 = (x.values for x in full_zeros_poles(values))
        z1, p1 = (x.values for x in full_zeros_poles(new))
    rigid = np.geomspace(*_RIGID_BAND, 60)
    h0r, h1r = _response(values, rigid), _response(new, rigid)
    out = []
    for i in range(1, n + 1):
        checks = 0
        om = float(values[f"omega_{i}"])
        pb = _nearest(p0[p0.imag > 0], 1j * om)
        pn = _nearest(p1[p1.imag > 0], pb)
        zb = _nearest(z0[z0.imag >= 0], 1j * om)
        zn = _nearest(z1[z1.imag >= 0], zb)
        band = np.linspace(_BAND[0] * om, _BAND[1] * om, 241)
        h0, h1 = _response(values, band), _response(new, band)
        # second route: the multibody model's own delta_c''/delta
        for k in (0, 60, 120, 180, 240):
            for h, v in ((h0, values), (h1, new)):
                mb = multibody_transfer(n, v, 1j * band[k], beyond=_ALL)
                assert abs(mb - h[k]) <= 1e-8 * abs(h[k]), (i, k, mb, h[k])
                checks += 1
        for pole in (pn,):
            at = abs(1 / multibody_transfer(n, new, pole * (1 + 1e-9), beyond=_ALL))
            near = abs(1 / multibody_transfer(n, new, pole * 1.01, beyond=_ALL))
            assert at < 1e-5 * near, (i, "pole", at / near)
            checks += 1
        at = abs(multibody_transfer(n, new, zn, beyond=_ALL))
        near = abs(multibody_transfer(n, new, zn * 1.01 + 1e-3j, beyond=_ALL))
        assert at < 1e-6 * near, (i, "zero", at / near)
        checks += 1
        ratio = h1 / h0
        out.append(Change(
            i, pn, pb, -pn.real / abs(pn), -pb.real / abs(pb),
            abs(zn - zb) / abs(zb), float(np.max(np.abs(ratio - 1))),
            float(np.max(np.abs(20 * np.log10(np.abs(ratio))))),
            float(np.max(np.abs(np.degrees(np.angle(ratio))))),
            float(20 * np.log10(np.max(np.abs(h1)) / np.max(np.abs(h0)))),
            float(np.max(np.abs(h1r / h0r - 1))), checks))
    return out


def flight(step: float = 5.0) -> list[tuple[float, dict[str, Change]]]:
    """The three cases along Greensite's flight (profile ``greensite``).

    Parameters
    ----------
    step : float, default 5.0
        Time step, s (0 .. 150 s).

    Returns
    -------
    list of (float, dict of str to Change)
        Per time the change of mode 1 in each case of :data:`CASES`.
    """
    from booster_sym.inputs.profile import find_profile

    prof = find_profile("greensite")
    rows = []
    for t in np.arange(0.0, 150.0 + 1e-9, step):
        values = {k: float(x) for k, x in prof.at(float(t)).items()}
        extra = estimates(values, 1, "beam")
        rows.append((float(t), {c: measure(values, 1, extra, b)[0]
                                for c, b in CASES.items()}))
    return rows


def _fmt_pole(x: complex) -> str:
    return f"{x.real:.4g} ± {abs(x.imag):.4g}j"


def markdown(step: float = 5.0) -> str:
    """The section, every number computed (and checked) here.

    Parameters
    ----------
    step : float, default 5.0
        Time step of the flight sweep, s.

    Returns
    -------
    str
        Markdown, starting with the heading ``## What A-1 neglects, measured``.
    """
    checks = 0
    lines = [
        "## What A-1 neglects, measured",
        "",
        "Generated by `python -m derivations.neglected_terms`; do not edit by "
        "hand. A-1 neglects the distributed aerodynamic force on the bending "
        "modes, aerodynamic pitch damping, unsteady aerodynamics, sloshing and "
        "the geometric stiffness of the axial load. The first two exist as "
        "optional terms beyond A-1, derived in the multibody model of "
        "`derivations/summary_A1.py` (symbolic agreement with the engine: "
        "`tests/scripts/test_neglected_terms.py`) and used by the full level where a "
        "vehicle has their keys: `phi_p`, `lambda_p` per mode (the normal force "
        "at the deflected centre of pressure, with the local angle of attack "
        "`alpha + w - sum lambda_p q + sum phi_p p q / V`; generalized force "
        "`phi_p_i C_N_alpha qS alpha_p` on each mode) and `Cmq_qSl` (the moment "
        "`Cmq_qSl p (theta + w)`). Estimates: `phi_p`, `lambda_p` from beam "
        "mode shapes at `l_p` (the example: the tabulated shapes of "
        "`example_shapes`; Greensite: the first mode of the uniform free-free "
        f"beam of {GREENSITE_LENGTH:g} m that `booster_sym.inputs.greensite` takes "
        "`lambda_g` from, scaled to `phi_g`); `Cmq_qSl = C_N_alpha qS l_p^2/V` "
        "(the lumped normal force with the pitch rate's angle of attack at "
        "`l_p`). Measured on the full model (delta_c''/delta), relative to A-1: "
        "the mode's pole, its damping ratio, the zero nearest the mode, the "
        "largest change `|H/H_A1 - 1|` (and in gain and phase) over "
        "0.8-1.25 omega_i, and over the rigid-body band 0.3-3 rad/s.",
        "",
        "| vehicle | mode | phi_p | lambda_p (1/m) | Cmq_qSl (N m s/rad) |",
        "|---|---|---|---|---|",
    ]
    results = {}
    for name in VEHICLES:
        v = builtin_vehicle(name)
        values = v.values()
        extra = estimates(values, v.n_modes, "table" if name == "example" else "beam")
        for i in range(1, v.n_modes + 1):
            lines.append(f"| {name} | {i} | {extra[f'phi_p_{i}']:.3g} | "
                         f"{extra[f'lambda_p_{i}']:.3g} | "
                         f"{extra['Cmq_qSl']:.3g} |")
        results[name] = {c: measure(values, v.n_modes, extra, b)
                         for c, b in CASES.items()}
    lines += ["", "| vehicle | mode | case | pole (A-1 -> with the term) | "
              "pole shift | zeta (A-1 -> with) | zero shift | max abs(H/H_A1 - 1) "
              "near the mode | gain, phase change | peak gain | rigid band |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, by_case in results.items():
        for c, changes in by_case.items():
            for ch in changes:
                checks += ch.checks
                lines.append(
                    f"| {name} | {ch.mode} | {c} | {_fmt_pole(ch.pole_base)} -> "
                    f"{_fmt_pole(ch.pole)} | {ch.pole_shift:.2e} | "
                    f"{ch.zeta_base:.4f} -> {ch.zeta:.4f} | {ch.zero_shift:.2e} | "
                    f"{ch.response:.1%} | {ch.gain_db:.2f} dB, "
                    f"{ch.phase_deg:.1f} deg | {ch.peak_db:+.2f} dB | "
                    f"{ch.rigid_response:.1%} |")
    rows = flight(step)
    lines += ["", f"Along Greensite's flight (profile `greensite`, every {step:g} s, "
              "mode 1, the same estimates at each time): the largest change "
              "over the flight and where.", "",
              "| case | max pole shift (t) | max zeta change (t) | max "
              "abs(H/H_A1 - 1) near the mode (t) | max gain change (t) | "
              "max rigid-band change (t) |", "|---|---|---|---|---|---|"]
    summary = {}
    for c in CASES:
        def worst(key, c=c):
            t, by = max(rows, key=lambda r: key(r[1][c]))
            return key(by[c]), t
        ps, dz, rs, gd, rr = (worst(k) for k in (
            lambda ch: ch.pole_shift, lambda ch: abs(ch.zeta - ch.zeta_base),
            lambda ch: ch.response, lambda ch: ch.gain_db,
            lambda ch: ch.rigid_response))
        summary[c] = (ps, dz, rs, gd, rr)
        lines.append(f"| {c} | {ps[0]:.2e} ({ps[1]:.0f} s) | {dz[0]:.2e} "
                     f"({dz[1]:.0f} s) | {rs[0]:.1%} ({rs[1]:.0f} s) | "
                     f"{gd[0]:.2f} dB ({gd[1]:.0f} s) | {rr[0]:.1%} ({rr[1]:.0f} s) |")
    checks += sum(ch.checks for _, by in rows for ch in by.values())
    ex = results["example"]
    g72 = results["greensite_t072"]
    modal1 = [results[n]["modal aero"][0].response for n in VEHICLES]
    peak1 = [results[n]["modal aero"][0].peak_db for n in VEHICLES]
    pd_all = [ch.response for n in VEHICLES for ch in results[n]["pitch damping"]]
    pd_pole = [ch.pole_shift for n in VEHICLES for ch in results[n]["pitch damping"]]
    pd_rigid = [ch.rigid_response for n in VEHICLES
                for ch in results[n]["pitch damping"]]
    # superposition: the pole with both terms against the two shifts added
    sup = max(abs(b.pole - (a.pole + d.pole - a.pole_base)) / abs(a.pole_base)
              for n in VEHICLES for a, d, b in zip(
                  results[n]["modal aero"], results[n]["pitch damping"],
                  results[n]["both"], strict=True))
    lines += [
        "",
        "Findings:",
        "",
        f"* **Pitch damping** is small near the modes: at most {max(pd_all):.2%} "
        "change of the response in the modes' bands and "
        f"{max(pd_pole):.1e} relative on the mode poles over the shipped "
        "vehicles (0 up to rounding: A-1's mode equations A1-8 contain no "
        "rigid-body variable, so a moment on the rigid body cannot move the mode "
        "poles; it moves the zeros and the response); it "
        f"acts in the rigid-body band (up to {max(pd_rigid):.1%} there; issue "
        "13's first-principles estimate: about 1 %), and along the flight at "
        f"most {summary['pitch damping'][2][0]:.2%} near the mode and "
        f"{summary['pitch damping'][4][0]:.1%} in the rigid-body band.",
        "* **The normal force on the modes** is the larger term: it moves mode "
        "1's pole by "
        f"{min(results[n]['modal aero'][0].pole_shift for n in VEHICLES):.1e} to "
        f"{max(results[n]['modal aero'][0].pole_shift for n in VEHICLES):.1e} "
        "relative over the shipped vehicles (stiffness `C_N_alpha qS phi_p "
        "lambda_p`), comparable to the resonance's width (2 zeta = 1 % at 0.5 % "
        "structural damping), so the response "
        f"near the mode changes by {min(modal1):.0%} to {max(modal1):.0%} "
        f"(`|H/H_A1 - 1|`; peak gain {min(peak1):+.2f} to {max(peak1):+.2f} dB; "
        "issue 13's lumped estimate: 4-17 % near the mode), "
        f"{summary['modal aero'][2][0]:.0%} at worst along the flight "
        f"(t = {summary['modal aero'][2][1]:.0f} s). Mode 1's damping ratio goes "
        f"from {g72['modal aero'][0].zeta_base:.4f} to "
        f"{g72['modal aero'][0].zeta:.4f} at t = 72 s (the plunge term "
        "`phi_p p q / V` is an aerodynamic damping of the mode) and, on the "
        f"example, from {ex['modal aero'][0].zeta_base:.4f} to "
        f"{ex['modal aero'][0].zeta:.4f}. Where the response at the resonance "
        "matters (gain-stabilized modes, margins, filter tuning), the term "
        "belongs in the model.",
        f"* Both together: the pole shifts add to {sup:.1e} (relative).",
        "",
        f"Second route: {checks} checks held (the full model's response at five "
        "points of every band against the multibody model's own transfer "
        "function, to 1e-8; every moved pole and zero a pole or zero of the "
        "multibody model).",
    ]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Write ``derivations/neglected_terms.md`` and the findings note's section.

    Parameters
    ----------
    argv : sequence of str, optional
        ``--step S`` (flight sweep step, s, default 5), ``--out FILE.md``,
        ``--note FILE.md`` (the findings note to put the section into).

    Returns
    -------
    int
        0.
    """
    import argparse

    from booster_sym.studies.flight import include_neglected

    ap = argparse.ArgumentParser(prog="python -m derivations.neglected_terms")
    ap.add_argument("--step", type=float, default=5.0)
    ap.add_argument("--out", type=Path, default=Path("derivations/neglected_terms.md"))
    ap.add_argument("--note", type=Path,
                    default=Path("derivations/findings_simplifications.md"))
    args, unknown = ap.parse_known_args(argv)
    if unknown and "ipykernel" not in sys.modules:
        ap.error(f"unrecognized arguments: {' '.join(unknown)}")
    text = markdown(args.step)
    args.out.write_text(text, encoding="utf-8")
    print(text, end="")
    print(f"wrote {args.out}")
    if args.note.exists():
        args.note.write_text(include_neglected(
            args.note.read_text(encoding="utf-8"), text), encoding="utf-8")
        print(f"updated {args.note}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
