"""Observations 2 and 3 of Hofmann & Kezer measured over random vehicles.

The paper (after Fig. 4): "2. ... the zeros due to the inclusion of the i-th
bending mode proceed from the open loop pole locations of the i-th bending
mode with increasing magnitude of ... lambda_rg_i. 3. The direction in which
the zeros ... proceed from the i-th mode pole locations is determined by the
sign of lambda_rg_i, the relative value of the i-th bending mode resonant
frequency to the i-th mode 'tail-wags-dog' frequency, and the value of
lambda_ig_i/lambda_rg_i", with Table 2 saying where the zeros end up per
case, and: "[lambda_rg = lambda_ig] does not effect the position of the zeros
relative to the poles in the direction of the imaginary coordinate. The
parameter ratio lambda_ig_i/lambda_rg_i controls the lateral location ...
This control is usually rather weak except when 1/(SR)_rd tends to zero
and/or |lambda_ig_i/lambda_rg_i| tends to be large with respect to unity."

**The exact first-order statement** (derived here, checked against the
zero finder). With the Fig. 2 paths ``theta_bar/delta = N_0(p)/(d_0 p^2)``,
``q_j/delta = N_j(p)/D_j(p)`` and the sensed slopes
``s_j(p) = lambda_ig_j + (SR)_rd p lambda_rg_j``, the zeros of
``(RF)_b[delta; delta_c'']`` solve
``D_i(p) Phi_i(p) = d_0 p^2 N_i(p) s_i(p)`` with
``Phi_i(p) = N_0(p)(1 + (SR)_rd p) - d_0 p^2 sum_{j != i} N_j s_j / D_j``
(the relating function without mode i, times ``d_0 p^2``). At ``s_i = 0``
mode i's pole ``p_i`` is a zero (Observation 2's start); for small slopes the
zero moves to ``p_i + delta_i`` with

    delta_i = d_0 p_i^2 N_i(p_i) s_i(p_i) / (Phi_i(p_i) D_i'(p_i)).

For an undamped mode ``p_i = j w`` and ``N_i``, ``Phi_i`` are real there, so
with ``lambda_ig = lambda_rg`` the zero moves along the imaginary axis, *up*
exactly when ``lambda_rg_i N_i(j w) / Phi_i(j w) > 0``. ``N_i(j w)`` has the
sign of ``phi_g_i (omega_zi^2 - w^2)`` (mode i is forced through the gimbal
displacement; it vanishes at the tail-wags-dog frequency), so the direction
is ``sign(lambda_rg_i/phi_g_i) sign(1 - w/omega_zi) sign(Phi_i(j w))`` up to a
fixed sign: the paper's two quantities **and the sign of the rest of the
relating function at the mode's frequency**. Table 2's directions (case 1
down, case 2 up, case 4 down; case 3 either) hold exactly when
``Phi_i(j w)`` has its low-frequency sign, i.e. (one mode) when
``w < omega_z0``; they fail when the mode resonates above the rigid-body
tail-wags-dog frequency or lower modes have changed the sign of ``Phi_i``.

The ratio ``rho = lambda_ig/lambda_rg`` enters only through
``s_i(p_i)/(lambda_rg (1 + (SR)_rd p_i)) = (rho + j x)/(1 + j x)``,
``x = (SR)_rd w``: the displacement is rotated by
``arg((rho + j x)/(1 + j x))`` (the lateral effect) and scaled by its
modulus. The rotation vanishes as ``x -> infinity`` (``1/(SR)_rd -> 0``) and as
``x -> 0``; it is largest at ``x = sqrt(|rho|)`` where it approaches 90 deg
for large ``|rho|``. So the print's "weak except when 1/(SR)_rd tends to zero"
is the wrong way round (recorded as a ``claim``); "and/or |rho| large" holds.

Run from the repository root::

    python -m derivations.observations [--vehicles N] [--seed S]

It writes ``derivations/observations.md`` with the fractions.
"""

from __future__ import annotations

import math
import sys
import warnings
from pathlib import Path

import numpy as np

from booster_sym import BoosterModel
from derivations._steps import random_values as _steps_random_values

HERE = Path(__file__).resolve().parent


def _poly(c, p):
    """A polynomial with coefficients constant first, at ``p``."""
    out = 0j
    for x in reversed(list(c)):
        out = out * p + float(x)
    return out


def _dpoly(c, p):
    c = [float(x) for x in c]
    return _poly([k * c[k] for k in range(1, len(c))], p)


def first_order(values: dict, i: int) -> dict:
    """The predicted displacement of mode ``i``'s zero from its pole (1-based).

    Parameters
    ----------
    values : dict
        A vehicle (glossary keys).
    i : int

    Returns
    -------
    dict
        ``pole`` (upper), ``delta`` (the displacement per unit of the current
        slopes, from the formula of the module docstring), ``Phi`` and
        ``Phi_rigid`` (``Phi_i`` at the pole, and its rigid part),
        ``N_i`` (``N_i`` at the pole), ``rotation_deg`` (the angle of
        ``(rho + j x)/(1 + j x)``).
    """
    m = BoosterModel.from_values(values)
    paths = m.path_coefficients()
    n0, d0 = paths["rigid"][0], float(paths["rigid"][1][0])
    SR = float(values["SR_rd"])
    p = np.asarray(m.poles(), dtype=complex)[2:].reshape(-1, 2)[i - 1]
    pole = p[0] if p[0].imag >= p[1].imag else p[1]

    def s(j, x):
        return values[f"lambda_ig_{j}"] + SR * x * values[f"lambda_rg_{j}"]

    rigid = _poly(n0, pole) * (1 + SR * pole)
    rest = 0j
    for j in range(1, m.n_modes + 1):
        if j == i:
            continue
        nj, dj = paths[f"mode_{j}"]
        rest += _poly(nj, pole) * s(j, pole) / _poly(dj, pole)
    Phi = rigid - d0 * pole**2 * rest
    ni, di = paths[f"mode_{i}"]
    Ni = _poly(ni, pole)
    delta = d0 * pole**2 * Ni * s(i, pole) / (Phi * _dpoly(di, pole))
    rho = values[f"lambda_ig_{i}"] / values[f"lambda_rg_{i}"]
    x = SR * abs(pole)
    rot = math.degrees(np.angle((rho + 1j * x) / (1 + 1j * x)))
    return {"pole": complex(pole), "delta": complex(delta), "Phi": complex(Phi),
            "Phi_rigid": complex(rigid), "N_i": complex(Ni), "rotation_deg": rot}


def measured_departure(values: dict, i: int, eps: float = 1e-5) -> dict:
    """The zero nearest mode ``i``'s pole with its slopes scaled by ``eps``.

    Parameters
    ----------
    values : dict
    i : int
    eps : float
        The slopes ``lambda_rg_i``, ``lambda_ig_i`` times ``eps``.

    Returns
    -------
    dict
        ``start`` (the nearest zero at zero slopes: the pole itself),
        ``delta`` (the zero's displacement divided by ``eps``), ``linear``
        (the displacement at ``2 eps`` over twice that at ``eps``: 1 when
        first order).
    """
    def zero_near(scale: float, pole: complex) -> complex:
        v = dict(values)
        v[f"lambda_rg_{i}"] = values[f"lambda_rg_{i}"] * scale
        v[f"lambda_ig_{i}"] = values[f"lambda_ig_{i}"] * scale
        z = BoosterModel.from_values(v).zeros()
        z = z[z.imag >= 0]
        return complex(z[np.argmin(np.abs(z - pole))])

    pole = first_order(values, i)["pole"]
    start = zero_near(0.0, pole)
    d1 = zero_near(eps, pole) - pole
    d2 = zero_near(2 * eps, pole) - pole
    return {"start": start, "delta": d1 / eps,
            "linear": abs(d2) / (2 * abs(d1)) if abs(d1) else math.nan}


def paper_direction(values: dict, i: int) -> str | None:
    """Table 2's direction for mode ``i`` with ``lambda_ig = lambda_rg``.

    Parameters
    ----------
    values : dict
    i : int

    Returns
    -------
    {"up", "down"} or None
        Case 1 down (towards 0), case 2 up (towards omega_zi), case 4 down
        (towards omega_zi below), case 3 None (the table allows both).
    """
    case = BoosterModel.from_values(values).cases()[i - 1].case
    return {1: "down", 2: "up", 4: "down"}.get(case)


def survey(vehicles: int = 400, seed: int = 0, modes: tuple = (1, 2, 3)) -> dict:
    """Observations 2 and 3 over random vehicles (undamped, ``lambda_ig = lambda_rg``).

    Parameters
    ----------
    vehicles : int
    seed : int
    modes : tuple of int
        Numbers of modes drawn (cycled).

    Returns
    -------
    dict
        Counts and the records of every counterexample.
    """
    random_values = _steps_random_values()
    rng = np.random.default_rng(seed)
    out = {"modes": 0, "starts_at_pole": 0, "linear": 0, "formula_direction": 0,
           "formula_value": 0, "paper_defined": 0, "paper_holds": 0,
           "paper_holds_iff_phi_sign": 0, "counterexamples": []}
    for k in range(vehicles):
        n = modes[k % len(modes)]
        v = random_values(rng, n)
        for j in range(1, n + 1):
            v[f"zeta_{j}"] = 0.0
            v[f"lambda_ig_{j}"] = v[f"lambda_rg_{j}"]
        for i in range(1, n + 1):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                f = first_order(v, i)
                meas = measured_departure(v, i)
                paper = paper_direction(v, i)
            out["modes"] += 1
            pole = f["pole"]
            out["starts_at_pole"] += abs(meas["start"] - pole) <= 1e-8 * abs(pole)
            out["linear"] += abs(meas["linear"] - 1) < 1e-3
            up = meas["delta"].imag > 0
            out["formula_direction"] += up == (f["delta"].imag > 0)
            out["formula_value"] += abs(meas["delta"] - f["delta"]) <= 1e-3 * abs(
                f["delta"])
            if paper is None:
                continue
            out["paper_defined"] += 1
            holds = (paper == "up") == up
            out["paper_holds"] += holds
            # Phi_i keeps its low-frequency sign: that of the rigid part at 0
            phi_low = _phi_sign_at_zero(v)
            same = np.sign(f["Phi"].real) == phi_low
            out["paper_holds_iff_phi_sign"] += holds == same
            if not holds:
                fz0 = BoosterModel.from_values(v).fig2(warn=False)
                wz0 = math.sqrt(fz0.omega_z0_sq) if fz0.omega_z0_sq > 0 else math.nan
                out["counterexamples"].append({
                    "n": n, "mode": i, "case": BoosterModel.from_values(v).cases()[
                        i - 1].case,
                    "w_over_omega_z0": abs(pole) / wz0,
                    "phi_sign_changed": bool(not same),
                    "rigid_sign_changed": bool(np.sign(f["Phi_rigid"].real) != phi_low),
                })
    return out


def _phi_sign_at_zero(values: dict) -> float:
    """The sign of ``Phi`` near ``p = 0`` (the rigid part, ``N_0(0)``)."""
    m = BoosterModel.from_values(values)
    return float(np.sign(float(m.path_coefficients()["rigid"][0][0])))


def lateral(vehicles: int = 200, seed: int = 1) -> list[dict]:
    """The ratio ``lambda_ig/lambda_rg``: zeros with the actual ratio vs 1.

    Parameters
    ----------
    vehicles : int
    seed : int

    Returns
    -------
    list of dict
        Per mode: ``rho``, ``x`` (= ``(SR)_rd |p_i|``), the zero's shifts
        ``d_re``, ``d_im`` (relative to ``|p_i|``), the predicted rotation.
    """
    random_values = _steps_random_values()
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(vehicles):
        v = random_values(rng, 1)
        v["zeta_1"] = 0.0
        g = dict(v)
        g["lambda_ig_1"] = g["lambda_rg_1"]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            f = first_order(v, 1)
            mv, mg = measured_departure(v, 1), measured_departure(g, 1)
        w = abs(f["pole"])
        rows.append({"rho": v["lambda_ig_1"] / v["lambda_rg_1"],
                     "x": v["SR_rd"] * w,
                     "rotation_measured_deg": math.degrees(
                         np.angle(mv["delta"] / mg["delta"])),
                     "rotation_predicted_deg": f["rotation_deg"],
                     "scale_measured": abs(mv["delta"]) / abs(mg["delta"])})
    return rows


def report(vehicles: int, seed: int) -> str:
    """The markdown of ``derivations/observations.md``.

    Parameters
    ----------
    vehicles : int
    seed : int

    Returns
    -------
    str
    """
    s = survey(vehicles, seed)
    lat = lateral(max(vehicles // 2, 20), seed + 1)
    n = s["modes"]
    ce = s["counterexamples"]
    above = sum(1 for c in ce if c["w_over_omega_z0"] > 1)
    pct = 100.0 * s["paper_holds"] / max(s["paper_defined"], 1)
    errs = np.array([abs(r["rotation_measured_deg"] - r["rotation_predicted_deg"])
                     for r in lat])
    big = [r for r in lat if abs(r["rotation_predicted_deg"]) > 10]
    lines = [
        "# Observations 2 and 3 measured", "",
        "Generated by `python -m derivations.observations "
        f"--vehicles {vehicles} --seed {seed}` (random plausible vehicles of "
        "`tests/helpers.py`, 1-3 modes, undamped, the derivation in the script's "
        "docstring).", "",
        f"- mode-zero pairs examined: {n}",
        f"- Observation 2, the zeros start at the mode's pole (slopes 0): "
        f"{s['starts_at_pole']} of {n}; they leave it linearly in the slope: "
        f"{s['linear']} of {n}",
        f"- the first-order formula gives the displacement to 1e-3: "
        f"{s['formula_value']} of {n}; its direction: {s['formula_direction']} of {n}",
        f"- Table 2's direction (cases 1, 2, 4; case 3 allows both): holds for "
        f"{s['paper_holds']} of {s['paper_defined']} ({pct:.1f} %)",
        f"- it holds exactly when Phi_i keeps its low-frequency sign at the mode: "
        f"{s['paper_holds_iff_phi_sign']} of {s['paper_defined']}",
        f"- counterexamples: {len(ce)}, of which {above} resonate above the "
        "rigid-body tail-wags-dog frequency omega_z0 (one mode: the rigid part "
        "of Phi changes sign there); the others have Phi's sign changed by a lower "
        "mode", "",
        "## lambda_ig / lambda_rg (one mode, the actual ratio against 1)", "",
        f"- the rotation of the displacement, measured (slopes 1e-5 of the "
        f"vehicle's) against arg((rho + j x)/(1 + j x)), x = (SR)_rd |p|: within "
        f"0.05 deg for {int(np.sum(errs <= 0.05))} of {len(lat)} vehicles (median "
        f"difference {np.median(errs):.1e} deg; the others are not yet linear at "
        f"that slope, as in Observation 2's count)",
        f"- rotations above 10 deg: {len(big)} of {len(lat)}; their x = (SR)_rd w: "
        + (", ".join(f"{r['x']:.3g} (rho {r['rho']:.2g})" for r in big[:8]) or "-"),
        "- the rotation vanishes as x grows (1/(SR)_rd -> 0), contrary to the "
        "print's 'weak except when 1/(SR)_rd tends to zero'; it is largest at "
        "x = sqrt(|rho|) and grows with |rho| (as printed)", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m derivations.observations [--vehicles N] [--seed S] [--out FILE]``.

    Parameters
    ----------
    argv : list of str, optional

    Returns
    -------
    int
    """
    from derivations._steps import survey_main

    return survey_main(argv, __doc__.splitlines()[0], report, 600,
                       HERE / "observations.md")


if __name__ == "__main__":
    sys.exit(main())
