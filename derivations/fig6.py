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
# # Fig. 6(a-f) regenerated
#
# Hofmann & Kezer (1962), Fig. 6: the root locus versus `S_oc` of the rigid
# booster and one bending mode, with a first-order actuator lag, both gyros at
# one station and `(SR)_rd` fixed, for three zero configurations of
# `(RF)_b[delta; delta_c'']`, each without and with a second-order low pass
# `(PF)_c2`. The paper: "(a), (d), and (e) represent cases of correctly
# compensated systems, and (b), (c) and (f) represent cases of incorrectly
# compensated systems", and in flight (d) -> (f) when `omega_1 sqrt(a_bar_1)/
# omega_z1` rises through 1, (a) -> (c) when `lambda_rg1/phi_g1` turns positive.
#
# This script builds the six loops from the built-in example's first mode
# (`booster_sym.feedback.compensation`), traces the loci
# (`booster_sym.feedback.verdicts.gain_locus`),
# decides "correctly compensated" by
# `booster_sym.feedback.compensation.compensation_verdict`,
# checks the paper's statements, finds where an actuator lag swaps a verdict,
# and writes `derivations/fig6.png` and `derivations/fig6.md`.
#
# Run from the repository root: `python -m derivations.fig6 [--out-dir DIR]`
# or `python derivations/fig6.py`. Every claim is checked; a failed check
# exits non-zero.

# %%
"""Regenerate Fig. 6(a-f) of Hofmann & Kezer and check the paper's statements.

Run ``python -m derivations.fig6 [--out-dir DIR]``.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a file: the repository root on the path
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from booster_sym.feedback.c2design import check_design, design_c2  # noqa: E402
from booster_sym.feedback.compensation import (  # noqa: E402
    HIGH_RATIO,
    LOW_PASS_ZETA,
    PAPER_CORRECT,
    S_OC_NOMINAL,
    S_OC_RANGE,
    SITUATIONS,
    case_loop,
    compensation_verdict,
    departure_flip,
    departure_swap,
    fig6_actuator,
    fig6_c2,
    fig6_vehicle,
    one_mode_vehicle,
    reproduce_fig6,
    rigid_stability_limit,
)
from booster_sym.feedback.loop import Loop  # noqa: E402
from booster_sym.feedback.verdicts import mode_poles  # noqa: E402
from booster_sym.inputs.controller import Actuator, Controller  # noqa: E402
from booster_sym.inputs.vehicle import builtin_vehicle  # noqa: E402
from booster_sym.numeric.cases import mode_case  # noqa: E402
from booster_sym.numeric.model import BoosterModel  # noqa: E402
from booster_sym.output.plots import plot_fig6  # noqa: E402

OUT_DIR = Path(__file__).resolve().parent
"""Where fig6.png and fig6.md go by default."""


class Checks:
    """Claims checked along the way; any failure makes the exit code 1."""

    def __init__(self) -> None:
        self.items: list[tuple[str, bool]] = []

    def __call__(self, claim: str, ok: bool) -> bool:
        self.items.append((claim, bool(ok)))
        print(f"[{'ok' if ok else 'FAILED'}] {claim}")
        return bool(ok)

    @property
    def failed(self) -> list[str]:
        return [c for c, ok in self.items if not ok]


def _c(z: complex, digits: int = 3) -> str:
    sign = "+" if z.imag >= 0 else "-"
    return f"{z.real:.{digits}f} {sign} {abs(z.imag):.{digits}f}j"


def _rng(v) -> str:
    return "none" if v.useful_range is None else f"({v.useful_range[0]:.3g}, 0)"


def _verdict_row(name: str, case: int, with_c2: bool, v, paper: bool | None) -> str:
    agree = "" if paper is None else ("yes" if v.correct == paper else "**NO**")
    paper_s = "" if paper is None else ("correct" if paper else "incorrect")
    shift = "" if not math.isfinite(v.max_shift) else \
        f"{v.min_real:.3g} .. {v.max_real:.3g}"
    return (f"| {name} | {case} | {'low pass' if with_c2 else '1'} | "
            f"{v.departure_deg:.1f} | {v.required_c2_phase_deg:.1f} | "
            f"{v.c2_phase_deg:.1f} | {_rng(v)} | {_c(v.at_nominal)} | {shift} | "
            f"{'correct' if v.correct else 'incorrect'} | {paper_s} | {agree} |")


HEADER = ("| panel | case | c2 | departure (deg) | c2 phase needed (deg) | "
          "c2 phase (deg) | useful S_oc range | bending root at S_oc = -0.5 | "
          "Re of the bending root over the useful range (1/s) | verdict | paper | "
          "agree |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|")


def main(argv: list[str] | None = None) -> int:
    """Run the reproduction; write the figure and the page.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 when every check passed, 1 otherwise.
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out-dir", type=Path, default=OUT_DIR)
    args = ap.parse_args(argv)
    check = Checks()
    base = builtin_vehicle()
    act = fig6_actuator()
    c2 = fig6_c2(act)
    md: list[str] = []

    # %% the vehicles
    rows = []
    for case in (1, 2, 3, 4):
        m = BoosterModel(fig6_vehicle(case))
        mc = mode_case(m, 1)
        f2 = m.fig2(warn=False).modes[0]
        z = case_loop(case).zeros().values
        zs = ", ".join(_c(x, 2) for x in z if x.imag >= 0)
        rows.append(f"| {case} | {mc.slope_ratio:+.4f} | "
                    f"{m.mode_array('omega')[0]:.2f} | {f2.resonance:.2f} | "
                    f"{math.sqrt(f2.omega_z_sq):.2f} | {mc.frequency_ratio:.3f} | "
                    f"{zs} |")
        check(f"the case-{case} vehicle classifies as Fig. 5 case {case}",
              mc.case == case)
    tau = act.tau
    wf = 1.0 / math.sqrt(c2.den[0])
    p_c = complex(mode_poles(case_loop(2))[0])
    c2_at = math.degrees(np.angle(c2(1j * abs(p_c))))

    # %% the six panels
    results = reproduce_fig6(act, c2)
    for k, (_, v) in results.items():
        check(f"Fig. 6({k}) is {'correctly' if PAPER_CORRECT[k] else 'incorrectly'} "
              f"compensated, as the paper says ({v.reason})",
              v.correct == PAPER_CORRECT[k])
    for k, (loop, v) in results.items():
        roots = loop.closed_loop_poles(S_OC_NOMINAL)
        near = roots[np.argmin(np.abs(roots - v.bending_pole))]
        left = near.real < v.bending_pole.real
        check(f"({k}) at S_oc = {S_OC_NOMINAL} the closed-loop bending root "
              f"{_c(near)} lies {'left' if left else 'right'} of the open-loop "
              f"pole {_c(v.bending_pole)}, as the verdict says", left == v.correct)
        if v.correct:
            check(f"({k}) the loop is stable at S_oc = {S_OC_NOMINAL} "
                  "(closed-loop roots)", bool(np.all(roots.real < 0)))
    out_png = plot_fig6(results, args.out_dir / "fig6.png")
    print(f"wrote {out_png}")

    # %% flight changes
    a_v, c_v = results["a"][1], results["c"][1]
    d_v, f_v = results["d"][1], results["f"][1]
    check("(a) -> (c): reversing the sign of lambda_rg1/phi_g1 turns a correct "
          "loop into an incorrect one", a_v.correct and not c_v.correct)
    lam_flip = departure_flip(
        lambda lam: Loop(BoosterModel(one_mode_vehicle(lam, base=base)),
                         Controller(S_oc=S_OC_NOMINAL, actuator=act)),
        -abs(base.modes[0].lambda_rg), abs(base.modes[0].lambda_rg),
        geometric=False)
    check(f"... and the departure turns over exactly where lambda_G changes sign "
          f"(lambda_G = {lam_flip:.2e} 1/m)",
          lam_flip is not None and abs(lam_flip) < 1e-9)
    check("(d) -> (f): the same low pass with the resonance ratio above 1 turns a "
          "correct loop into an incorrect one", d_v.correct and not f_v.correct)
    lam = abs(base.modes[0].lambda_rg) * math.copysign(1.0, base.modes[0].phi_g)
    r_flip = departure_flip(
        lambda r: Loop(BoosterModel(one_mode_vehicle(lam, r, base)),
                       Controller(S_oc=S_OC_NOMINAL, actuator=act, c2=c2)),
        0.5, HIGH_RATIO)
    check(f"... and the departure turns over where the resonance ratio crosses 1 "
          f"(at {r_flip:.4f})", r_flip is not None and abs(r_flip - 1) < 0.01)

    # %% case 3 (not in Fig. 6)
    case3 = {w: compensation_verdict(case_loop(3, c2 if w else None, act))
             for w in (False, True)}
    check("case 3 (not in Fig. 6) behaves as case 2: incorrect without, correct "
          "with the low pass", not case3[False].correct and case3[True].correct)

    # %% the actuator lag
    swaps_lag = {c: departure_swap(c, "lag", 1e-3, 3.0) for c in (1, 2, 3, 4)}
    limit_lag = {c: rigid_stability_limit(
        lambda t, c=c: case_loop(c, None, Actuator("lag", tau=t)), 1e-3, 3.0)
        for c in (1, 2, 3, 4)}
    limit_lag_c2 = rigid_stability_limit(
        lambda t: case_loop(2, c2, Actuator("lag", tau=t)), 1e-3, 3.0)
    zeta_n = base.zeta_n
    swaps_2nd = {c: departure_swap(c, "second_order", 5.0, 1000.0, zeta=zeta_n)
                 for c in (1, 2, 3, 4)}
    SR = base.SR_rd
    check(f"with the first-order lag the departures of cases 1, 2 turn over at "
          f"tau = {swaps_lag[1]:.4f} s, next to SR_rd = {SR} s",
          abs(swaps_lag[1] - SR) < 0.01 * SR
          and abs(swaps_lag[2] - swaps_lag[1]) < 1e-6)
    check(f"... where the rigid body itself reaches its stability limit (tau = "
          f"{limit_lag[1]:.4f} s, Routh: tau < SR_rd)",
          all(abs(limit_lag[c] - SR) < 1e-3 * SR for c in (1, 2, 3, 4)))
    check(f"... and cases 3, 4 turn over only at tau = {swaps_lag[3]:.3f} s, "
          "beyond it", swaps_lag[3] > limit_lag[3])
    check(f"a second-order actuator (zeta = {zeta_n}) swaps cases 3, 4 below "
          f"omega_n = {swaps_2nd[3]:.1f} rad/s (the mode is at "
          f"{abs(results['e'][1].bending_pole):.1f} rad/s), cases 1, 2 below "
          f"{swaps_2nd[1]:.1f} rad/s",
          55.0 < swaps_2nd[3] < 150.0 and swaps_2nd[1] < 55.0)
    grids = {}
    for name, a in (("second order, 55 rad/s, zeta 0.5",
                     Actuator("second_order", omega=55.0, zeta=0.5)),
                    ("the vehicle's loaded nozzle (A2-5)", Actuator())):
        grids[name] = {(case, w): compensation_verdict(
            case_loop(case, c2 if w else None, a))
            for case in (1, 2, 3, 4) for w in (False, True)}
        g = grids[name]
        check(f"with {name}: cases 3 and 4 swap (case 3 correct and case 4 "
              "incorrect without c2, the reverse with the low pass); (a)-(d) keep "
              "their verdicts",
              g[(3, False)].correct and not g[(4, False)].correct
              and g[(4, True)].correct and not g[(3, True)].correct
              and g[(1, False)].correct and not g[(1, True)].correct
              and not g[(2, False)].correct and g[(2, True)].correct)

    # %% the c2 design helper on (c)
    design = design_c2(results["c"][0])
    paper_met, paper_reasons, paper_a, paper_change = check_design(
        results["c"][0], c2)
    dpm = design.rigid_phase_margin_change_deg
    check("booster_sym.feedback.c2design finds a c2 for (c) meeting 30 deg / 6 dB "
          "with the "
          f"rigid-body phase margin changed by {dpm:+.2f} deg (limit 5)", design.met)
    check(f"... while the low pass of (d) changes it by {paper_change:+.2f} deg",
          not paper_met and paper_change < -5)

    # %% the page
    req_e = results["e"][1].required_c2_phase_deg
    w_lo = abs(results["a"][1].bending_pole)
    w_hi = abs(results["e"][1].bending_pole)
    md += [
        "# Fig. 6(a-f) regenerated",
        "",
        "Generated by `python -m derivations.fig6` (do not edit): the root loci "
        "versus `S_oc` of Hofmann & Kezer's Fig. 6, the paper's verdicts checked, "
        "and where an actuator lag swaps them. Figure: [`fig6.png`](fig6.png) "
        "(each panel: the locus, and a zoom on the bending pole with the "
        "departure arrow; the bending branch thick over the useful gain range, "
        "green for correct, red for incorrect).",
        "",
        "## Set-up",
        "",
        f"* Vehicles: the built-in example's first mode alone "
        f"(`booster_sym.feedback.compensation.fig6_vehicle`), both gyros at one "
        f"station "
        f"(`lambda_G = lambda_rg = lambda_ig = +-{abs(base.modes[0].lambda_rg)} 1/m`, "
        f"sign relative to `phi_g = {base.modes[0].phi_g}`), the gimbal slope "
        "`lambda_g` and everything else unchanged; the resonance ratio "
        "`omega_1 sqrt(a_bar_1)/omega_z1` is the example's own below 1 and "
        f"{HIGH_RATIO} above (`omega_1` solved for it; `omega_z1` does not "
        "depend on it). The simplified level (A-2).",
        f"* Actuator: the paper's \"single first order lag\" `1/(1 + tau p)` with "
        f"`tau = 2 zeta_n/omega_n = {tau:.5f} s` (1/70 s: the example nozzle's "
        "quadratic to first order, the same phase at low frequency).",
        f"* `(SR)_rd = {SR} s` fixed, `(PF)_c1 = (PF)_c3 = 1`; loci over `S_oc` "
        f"in [{S_OC_RANGE[0]}, 0] (the stabilizing sign: `S_theta < 0`), nominal "
        f"`S_oc = {S_OC_NOMINAL}`.",
        f"* `(PF)_c2`: the second-order low pass `1/(1 + 2 zeta p/omega_f + "
        f"p^2/omega_f^2)`, `zeta = {LOW_PASS_ZETA}`, `omega_f = {wf:.3f} rad/s`, "
        "chosen as the paper says: the departure angle of the uncompensated "
        f"case-2 locus asks for a c2 phase of {c2_at:.1f} deg at the bending pole "
        f"({abs(p_c):.2f} rad/s) to send the closed-loop pole straight left, and "
        "this low pass has exactly that phase there. The one filter serves (b), "
        "(d) and (f), as one flight control system does when the vehicle changes "
        "in flight.",
        "",
        "| case | lambda_G/phi_g (1/m) | omega_1 (rad/s) | omega_1 sqrt(a_bar_1) | "
        "omega_z1 | ratio | zeros of (RF)_b (upper half) |",
        "|---|---|---|---|---|---|---|",
        *rows,
        "",
        "## Mapping of (a)-(f) onto the Fig. 5 cases",
        "",
        "The figure is not in the machine-read copy; the text fixes the mapping:",
        "",
        "* the footnote to \"a case without compensation, `(PF)_c2 = 1`\" reads "
        "\"see Fig. 6(a), (c), and (e)\": (a), (c), (e) are uncompensated and "
        "(b), (d), (f) are the same three zero configurations with the low pass;",
        "* (a) -> (c) is the sign of `lambda_rg1/phi_g1` alone turning from "
        "negative to positive: (a) and (c) share the resonance ratio;",
        "* (d) -> (f) is the resonance ratio alone rising through 1: (c, d) lie "
        "below 1, (e, f) above, both with `lambda_G/phi_g > 0`.",
        "",
        "So (a, b) = case 1, (c, d) = case 2, (e, f) = case 4. This agrees with "
        "Table 1: cases 1 and 4 have 90 deg of lag at the bending pole (the "
        "uncompensated loop adds damping), case 2 has 270 deg (it needs about "
        "180 deg more, the low pass's lag above its corner).",
        "",
        "| panel | case | c2 | why |",
        "|---|---|---|---|",
        *[f"| ({k}) | {s.case} | {'low pass' if s.compensated else '1'} | {s.why} |"
          for k, s in SITUATIONS.items()],
        "",
        "## \"Correctly compensated\", made precise",
        "",
        "`booster_sym.feedback.compensation.compensation_verdict`: with `beta(S_oc)` "
        "the branch "
        "of the locus leaving the open-loop bending pole `p_b`,",
        "",
        "1. the *useful range* `(S_u, 0)` -- from 0 down to the first gain at "
        "which a root other than the bending pair (rigid body, actuator, filter) "
        "reaches the right half plane, by bisection -- contains the nominal gain;",
        "2. the branch *departs* into the left half: `cos(departure) < 0` "
        "(first order, from the residue of the loop at `p_b`);",
        "3. the branch *stays left of the open-loop pole*, `Re beta < Re p_b`, "
        "at every gain of the locus in the useful range: the closed-loop mode "
        "has more damping than the structure's own.",
        "",
        "\"Moved left\" rather than \"stable\": the example's structural damping "
        "(0.005) keeps a pole moving right in the left half plane at small gains "
        "(it does so in (f)); the paper's sketches have no damping, where the two "
        "coincide.",
        "",
        "## The six verdicts",
        "",
        HEADER,
        *[_verdict_row(f"({k})", SITUATIONS[k].case, SITUATIONS[k].compensated, v,
                       PAPER_CORRECT[k]) for k, (_, v) in results.items()],
        _verdict_row("case 3 (not in Fig. 6)", 3, False, case3[False], None),
        _verdict_row("case 3 (not in Fig. 6)", 3, True, case3[True], None),
        "",
        "All six agree with the paper. The departure is the first-order "
        "direction; `c2 phase needed` is the phase that sends the pole straight "
        "left (`booster_sym.feedback.verdicts.departure`): any c2 within 90 deg of it "
        "moves the pole left. In (d) the low pass supplies it exactly (departure "
        f"{results['d'][1].departure_deg:.1f} deg); in (b) it supplies it 180 deg "
        "wrong (the case-1 mode needs none: its sensed slope has the other sign). "
        f"Case 4 needs {req_e:+.1f} deg, a lead: a low pass keeps (e) correct "
        f"only while its lag at the bending frequency stays below "
        f"{90 - req_e:.1f} deg, i.e. only if it is no phase-shifting filter "
        "there at all; the low pass of (d), carried to the case-4 frequency, "
        f"lags by {-results['f'][1].c2_phase_deg:.1f} deg.",
        "",
        "## The two flight changes",
        "",
        f"* (a) -> (c): with `(PF)_c2 = 1` the departure turns over where "
        f"`lambda_G` changes sign (bisection: `lambda_G = {lam_flip:.1e}`): "
        "the residue of the mode is proportional to the sensed slope.",
        f"* (d) -> (f): with (d)'s low pass kept, the departure turns over at the "
        f"resonance ratio {r_flip:.4f} (bisection on `omega_1`), i.e. where the "
        "mode's pole meets the tail-wags-dog zeros `+-j omega_z1` of "
        "`q_1/delta`: the pole cancels, the mode's residue passes through 0 and "
        "changes sign (the structural damping moves the point off 1 by "
        f"{abs(r_flip - 1):.1%}).",
        "",
        "## Where an actuator lag swaps the verdict",
        "",
        "The bending residue's phase is, to first order, that of "
        "`(1 + j omega (SR)_rd) (PF)_n(j omega) (PF)_c2(j omega)` at the bending "
        "frequency times a real number whose sign is the case's: the rate gyro "
        f"leads by `atan(omega (SR)_rd)` ({math.degrees(math.atan(w_lo * SR)):.1f} "
        f"deg at {w_lo:.1f} rad/s, {math.degrees(math.atan(w_hi * SR)):.1f} deg at "
        f"{w_hi:.1f} rad/s), and a verdict swaps when the actuator's lag there "
        "exceeds that lead.",
        "",
        f"* **First-order lag** `1/(1 + tau p)`: its lag `atan(omega tau)` exceeds "
        "the gyro's lead when `tau > (SR)_rd`, at every frequency. The "
        f"departures of cases 1, 2 turn over at tau = {swaps_lag[1]:.4f} s, those "
        f"of cases 3, 4 at tau = {swaps_lag[3]:.3f} s; but the rigid body (and so "
        f"the useful range) is lost at tau = {limit_lag[1]:.4f} s = (SR)_rd "
        "(Routh on `p^2 (1 + tau p) + K (1 + (SR)_rd p)`: stable iff "
        f"`tau < (SR)_rd`), with the low pass already at tau = {limit_lag_c2:.4f} "
        "s. So within the paper's model no verdict swaps while the rigid body is "
        f"stable, but for a sliver tau in ({swaps_lag[1]:.4f}, {limit_lag[1]:.4f})"
        " s where (c) is marginally \"correct\" (negligible damping added).",
        f"* **Second-order actuator** `1/(1 + 2 zeta p/omega_n + p^2/omega_n^2)`, "
        f"zeta = {zeta_n}: its lag passes 90 deg at `omega_n`, so the verdict "
        "swaps once `omega_n` falls to about the bending frequency: cases 3, 4 "
        f"(mode at {abs(results['e'][1].bending_pole):.1f} rad/s) swap below "
        f"omega_n = {swaps_2nd[3]:.1f} rad/s, cases 1, 2 ({w_lo:.1f} rad/s) below "
        f"{swaps_2nd[1]:.1f} rad/s. The cases with ratio > 1 have their mode above "
        "`omega_z1` (about 71 rad/s here, slightly below `sqrt(T/(m_n l_n))`), "
        "typically above the nozzle's bandwidth: for them a real actuator "
        "commonly *reverses* Fig. 6's statement. This is the issue's check "
        "(\"with a 55 rad/s nozzle cases 3 and 4 swap\"), confirmed below; the "
        "example's own loaded nozzle (A2-5, 70 rad/s) does the same.",
        "",
    ]
    for name, g in grids.items():
        md += [f"With {name} (the same low pass):", "", HEADER]
        for case in (1, 2, 3, 4):
            for w in (False, True):
                label = {(1, False): "(a)", (1, True): "(b)", (2, False): "(c)",
                         (2, True): "(d)", (4, False): "(e)",
                         (4, True): "(f)"}.get((case, w), "case 3")
                paper = None if case == 3 else PAPER_CORRECT[label[1]]
                md.append(_verdict_row(label, case, w, g[(case, w)], paper))
        md.append("")
    dv = design.analysis["modes"][0]
    dm = (f"phase-stabilized, phase margin {dv.phase_margin_deg:.1f} deg"
          if dv.stabilization == "phase" else
          f"gain-stabilized, attenuation {dv.attenuation_db:.1f} dB")
    md += [
        "## The same design with the c2 helper",
        "",
        "`booster_sym.feedback.c2design.design_c2` on (c) (30 deg phase margin or 6 dB "
        "attenuation per mode, rigid-body phase margin changed by at most 5 deg, "
        "every verdict recomputed): "
        f"`{design.family}` with " + "; ".join(
            ", ".join(f"{k} = {x:.4g}" for k, x in prm.items())
            for prm in design.parameters) + f" -- mode 1 {dm}, closed-loop pole "
        f"{_c(dv.closed_loop_pole)}, rigid-body phase margin "
        f"{design.rigid_phase_margin_change_deg:+.2f} deg. The paper-style low "
        f"pass of (d) (zeta = {LOW_PASS_ZETA}, corner {wf:.2f} rad/s) supplies "
        "the phase but not these margins: " + "; ".join(paper_reasons) + ".",
        "",
    ]
    md += ["## Checks", ""]
    md += [f"* [{'ok' if ok else 'FAILED'}] {c}" for c, ok in check.items]
    md.append("")
    out_md = args.out_dir / "fig6.md"
    out_md.write_text("\n".join(md), encoding="utf-8")
    print(f"wrote {out_md}")
    if check.failed:
        print(f"fig6: {len(check.failed)} check(s) FAILED", file=sys.stderr)
        return 1
    print(f"fig6: all {len(check.items)} checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
