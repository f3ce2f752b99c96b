"""The paper's claims about typical vehicles: exact conditions, and how often they hold.

Hofmann & Kezer state as facts things that are claims about typical boosters:

1. (footnote to the example's situation 3) the tail-wags-dog frequencies are
   "almost invariably" ordered ``omega_z0 > omega_z1 > omega_z2``; "the
   greatest ... is slightly less than sqrt(T/(m_n l_n))"; "differences between
   the frequencies ... are small";
2. they "are relatively constant during a constant thrust flight profile";
3. Observation 4: with ``lambda_rg = lambda_ig`` the zeros other than
   ``-1/(SR)_rd`` come in imaginary pairs, real pairs symmetric about the
   origin or foursomes symmetric about the imaginary axis.

**Exact conditions** (from the Fig. 2 forms the engine derives,
:mod:`booster_sym.symbolic.relating`). In the paper's approximate forms
``omega_z0^2 = T / (m_n l_n + I_n/l_g)`` and
``omega_zi^2 = T / (m_n l_n - I_n lambda_gi/phi_gi)``, so with positive
denominators

* ``omega_z0 > omega_zi``  iff  ``lambda_gi/phi_gi < -1/l_g``: the mode's
  slope-to-displacement ratio at the gimbal is beyond the rigid body's own
  (a rigid rotation has ``lambda/phi = -1/l_g``);
* ``omega_zi > omega_zj``  iff  ``lambda_gi/phi_gi > lambda_gj/phi_gj``;
* ``omega_z0 < sqrt(T/(m_n l_n))`` always; ``omega_zi < sqrt(T/(m_n l_n))``
  iff ``lambda_gi/phi_gi < 0``. In the exact form
  ``omega_z0^2 = T (l_g m + l_n m_n) / (m (I_n + l_g l_n m_n))``,
  ``omega_z0 < sqrt(T/(m_n l_n))`` iff ``I_n m > (m_n l_n)^2``, which a
  physical nozzle (``I_n >= m_n l_n^2``, ``m > m_n``) always satisfies; the
  deficit is ``1 - sqrt((1 + l_n m_n/(l_g m))/(1 + I_n/(l_g l_n m_n)))``,
  small when the nozzle's radius of gyration squared is small against
  ``l_g l_n``.

So the ordering is a statement about mode shapes (for beam-like vehicles the
aft-end ``lambda/phi`` grows in magnitude with the mode number, e.g. about
``-4.7/L``, ``-7.9/L`` for a free-free uniform beam against ``-2/L`` of the
rigid body when ``l_g = L/2``): it holds for such shapes and fails for
arbitrary ones. "Relatively constant": the frequencies scale as ``sqrt(T)``
and with the nozzle and mode-shape ratios, not with the stiffness.

**Observation 4** holds exactly only for undamped modes: with
``lambda_rg = lambda_ig`` the numerator is ``(1 + (SR)_rd p) P(p)`` with
``P`` even in ``p`` when every mode is undamped (its zeros then symmetric
about both axes); a damping ``zeta_i`` adds odd terms and the symmetry breaks
to first order in ``zeta``.

Run from the repository root::

    python -m derivations.claims [--vehicles N] [--seed S]

It writes ``derivations/claims.md``.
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


def tail_wags_dog(values: dict, level: str = "simplified") -> np.ndarray:
    """``[omega_z0, omega_z1, ...]`` (``nan`` where the square is not positive).

    Parameters
    ----------
    values : dict
    level : {"simplified", "approximate"}

    Returns
    -------
    numpy.ndarray
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        f = BoosterModel.from_values(values, level).fig2(warn=False)
    sq = [f.omega_z0_sq] + [M.omega_z_sq for M in f.modes]
    return np.array([math.sqrt(x) if x > 0 and math.isfinite(x) else math.nan
                     for x in sq])


def ordering_condition(values: dict) -> bool:
    """The exact condition of ``omega_z0 > omega_z1 > ... `` in the approximate forms.

    Parameters
    ----------
    values : dict

    Returns
    -------
    bool
        ``-1/l_g > lambda_g1/phi_g1 > lambda_g2/phi_g2 > ...`` with every
        ``m_n l_n - I_n lambda_gi/phi_gi > 0``.
    """
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())
    r = [-1.0 / values["l_g"]] + [values[f"lambda_g_{i}"] / values[f"phi_g_{i}"]
                                  for i in range(1, n + 1)]
    dens = [values["m_n"] * values["l_n"] - values["I_n"] * x for x in r[1:]]
    return all(d > 0 for d in dens) and all(a > b for a, b in zip(r, r[1:],
                                                                  strict=False))


def ordered(w: np.ndarray) -> bool:
    """``w[0] > w[1] > ...`` (all finite).

    Parameters
    ----------
    w : numpy.ndarray

    Returns
    -------
    bool
    """
    return bool(np.all(np.isfinite(w)) and np.all(np.diff(w) < 0))


def asymmetry(values: dict) -> float:
    """How far the zeros (without ``-1/(SR)_rd``) are from their mirror image.

    Parameters
    ----------
    values : dict
        With ``lambda_ig = lambda_rg`` for every mode.

    Returns
    -------
    float
        ``max_k min_j |z_k + conj(z_j)| / max |z|``: 0 when the set is
        symmetric about the imaginary axis.
    """
    z = BoosterModel.from_values(values).zeros()
    pole = -1.0 / values["SR_rd"]
    k = int(np.argmin(np.abs(z - pole)))
    z = np.delete(z, k)
    mirror = -np.conj(z)
    d = np.abs(z[:, None] - mirror[None, :]).min(axis=1)
    return float(d.max() / np.abs(z).max())


def beam_ratios(n: int, L: float) -> list[float]:
    """Aft-end ``lambda/phi`` of a free-free uniform beam's first ``n`` modes.

    With ``x`` from the aft end toward the nose, mode ``k`` is
    ``cosh bx + cos bx - s_k (sinh bx + sin bx)``,
    ``s_k = (cosh bL - cos bL)/(sinh bL - sin bL)``, ``b L`` the roots of
    ``cos bL cosh bL = 1``; ``phi = 2``, ``d phi/dx = -2 s_k b`` at ``x = 0``.

    Parameters
    ----------
    n : int
    L : float

    Returns
    -------
    list of float
    """
    from scipy.optimize import brentq

    out = []
    for k in range(1, n + 1):
        lo, hi = (k + 0.5) * math.pi - 0.5, (k + 0.5) * math.pi + 0.5
        bl = brentq(lambda x: math.cos(x) * math.cosh(x) - 1, lo, hi)
        s = (math.cosh(bl) - math.cos(bl)) / (math.sinh(bl) - math.sin(bl))
        b = bl / L
        out.append(-2 * s * b / 2.0)
    return out


def survey(vehicles: int = 400, seed: int = 0) -> dict:
    """The claims over random vehicles, beam-like vehicles and Greensite's flight.

    Parameters
    ----------
    vehicles : int
    seed : int

    Returns
    -------
    dict
    """
    random_values = _steps_random_values()
    rng = np.random.default_rng(seed)
    out = {"random": 0, "random_ordered_approx": 0, "condition_matches_approx": 0,
           "exact_matches_approx": 0, "z0_below_bound": 0, "deficits": [],
           "beam": 0, "beam_ordered_exact": 0, "beam_ordered_approx": 0,
           "beam_spread": []}
    for _k in range(vehicles):
        v = random_values(rng, 2)
        wa = tail_wags_dog(v, "approximate")
        we = tail_wags_dog(v)
        out["random"] += 1
        out["random_ordered_approx"] += ordered(wa)
        out["condition_matches_approx"] += ordered(wa) == ordering_condition(v)
        out["exact_matches_approx"] += ordered(we) == ordered(wa)
        bound = math.sqrt(v["T"] / (v["m_n"] * v["l_n"]))
        out["z0_below_bound"] += we[0] < bound
        out["deficits"].append(1 - we[0] / bound)
        # a beam-like vehicle: the same booster, aft-end ratios of a free-free
        # beam of length L = 2 l_g (gimbal at the aft end), random amplitude
        b = dict(v)
        for i, r in enumerate(beam_ratios(2, 2 * v["l_g"]), start=1):
            b[f"phi_g_{i}"] = abs(v[f"phi_g_{i}"])
            b[f"lambda_g_{i}"] = r * b[f"phi_g_{i}"] * rng.uniform(0.7, 1.3)
        wb = tail_wags_dog(b)
        out["beam"] += 1
        out["beam_ordered_exact"] += ordered(wb)
        out["beam_ordered_approx"] += ordered(tail_wags_dog(b, "approximate"))
        if np.all(np.isfinite(wb)):
            out["beam_spread"].append(float((wb[0] - wb[-1]) / wb[0]))
    return out


def greensite_flight() -> dict:
    """The tail-wags-dog frequencies along Greensite's flight (1 s steps).

    Returns
    -------
    dict
        ``t``, ``w`` (``(K, n + 1)``), ``omega_1`` (the bending frequency),
        ``T``.
    """
    from booster_sym.inputs.profile import find_profile
    from booster_sym.studies.sweep import sweep_times

    p = find_profile("greensite")
    t = sweep_times(p, 1.0)
    rows, om, T = [], [], []
    for x in t:
        v = p.vehicle_values(p.at(float(x)))
        rows.append(tail_wags_dog(v))
        om.append(v["omega_1"])
        T.append(v["T"])
    return {"t": t, "w": np.array(rows), "omega_1": np.array(om), "T": np.array(T)}


def symmetry(vehicles: int = 100, seed: int = 2) -> dict:
    """Observation 4: asymmetry of the zeros undamped and damped.

    Parameters
    ----------
    vehicles : int
    seed : int

    Returns
    -------
    dict
        ``undamped`` and ``damped`` (``zeta = 0.02``) asymmetries, and their
        ratio to ``zeta`` at ``zeta = 0.01`` (first order).
    """
    random_values = _steps_random_values()
    rng = np.random.default_rng(seed)
    und, dam, slope = [], [], []
    for k in range(vehicles):
        n = 1 + k % 3
        v = random_values(rng, n)
        for i in range(1, n + 1):
            v[f"lambda_ig_{i}"] = v[f"lambda_rg_{i}"]
            v[f"zeta_{i}"] = 0.0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            und.append(asymmetry(v))
            d = dict(v)
            for i in range(1, n + 1):
                d[f"zeta_{i}"] = 0.02
            dam.append(asymmetry(d))
            h = dict(v)
            for i in range(1, n + 1):
                h[f"zeta_{i}"] = 0.01
            slope.append(asymmetry(h) / 0.01)
    return {"undamped": np.array(und), "damped": np.array(dam),
            "per_zeta": np.array(slope)}


def report(vehicles: int, seed: int) -> str:
    """The markdown of ``derivations/claims.md``.

    Parameters
    ----------
    vehicles : int
    seed : int

    Returns
    -------
    str
    """
    s = survey(vehicles, seed)
    g = greensite_flight()
    sym = symmetry(max(vehicles // 4, 12), seed + 2)
    w = g["w"]
    ok = np.all(np.isfinite(w), axis=1)
    g_ord = sum(ordered(row) for row in w)
    n = s["random"]
    dz0 = (np.nanmax(w[:, 0]) - np.nanmin(w[:, 0])) / np.nanmin(w[:, 0])
    dz1 = (np.nanmax(w[:, 1]) - np.nanmin(w[:, 1])) / np.nanmin(w[:, 1])
    dom = (g["omega_1"].max() - g["omega_1"].min()) / g["omega_1"].min()
    spread = np.array(s["beam_spread"])
    lines = [
        "# The paper's claims about typical vehicles, measured", "",
        f"Generated by `python -m derivations.claims --vehicles {vehicles} --seed "
        f"{seed}`; the exact conditions are derived in the script's docstring.", "",
        "## Tail-wags-dog ordering (footnote to the example, situation 3)", "",
        f"- random vehicles of `tests/helpers.py` (2 modes, slopes and "
        f"displacements of random sign): ordered in the approximate forms "
        f"{s['random_ordered_approx']} of {n}; the exact condition "
        f"(-1/l_g > lambda_g1/phi_g1 > lambda_g2/phi_g2) decides it in "
        f"{s['condition_matches_approx']} of {n}",
        f"- the exact forms order them as the approximate ones in "
        f"{s['exact_matches_approx']} of {n}",
        f"- beam-like vehicles (aft-end lambda/phi of a free-free uniform beam, "
        f"+-30 %): ordered {s['beam_ordered_exact']} of {s['beam']} (exact forms), "
        f"{s['beam_ordered_approx']} (approximate); the relative spread "
        f"(omega_z0 - omega_z2)/omega_z0: median "
        f"{np.median(spread):.3g}, max {np.max(spread):.3g} ('small')",
        f"- omega_z0 below sqrt(T/(m_n l_n)): {s['z0_below_bound']} of {n} "
        f"(always, given I_n >= m_n l_n^2); the deficit 1 - omega_z0/sqrt(T/(m_n "
        f"l_n)): median {np.median(s['deficits']):.3g}, max "
        f"{np.max(s['deficits']):.3g} ('slightly less')",
        f"- Greensite's flight (0-150 s, 1 s): ordered at {g_ord} of {len(w)} times "
        f"(one mode: omega_z0 > omega_z1), all finite at {int(ok.sum())}", "",
        "## Nearly constant along the flight", "",
        f"- Greensite: omega_z0 varies by {100 * dz0:.3g} %, omega_z1 by "
        f"{100 * dz1:.3g} %, the bending frequency omega_1 by {100 * dom:.3g} % "
        f"(thrust from {g['T'].min():.4g} to {g['T'].max():.4g} N)", "",
        "## Observation 4 (symmetry with lambda_rg = lambda_ig)", "",
        f"- undamped modes: largest asymmetry {sym['undamped'].max():.2e} "
        "(rounding)",
        f"- zeta = 0.02 on every mode: asymmetry median "
        f"{np.median(sym['damped']):.3g}, max {sym['damped'].max():.3g}; at "
        f"zeta = 0.01 the asymmetry per unit zeta is median "
        f"{np.median(sym['per_zeta']):.3g} (first order in zeta): the symmetry is "
        "exact only without damping", ""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m derivations.claims [--vehicles N] [--seed S] [--out FILE]``.

    Parameters
    ----------
    argv : list of str, optional

    Returns
    -------
    int
    """
    from derivations._steps import survey_main

    return survey_main(argv, __doc__.splitlines()[0], report, 400,
                       HERE / "claims.md")


if __name__ == "__main__":
    sys.exit(main())
