"""Table 1: the phase of (RF)_b/(1 + SR p) at its singularities, and the print."""

from __future__ import annotations

import cmath
import json
import math
import warnings

import numpy as np
import pytest
from helpers import random_values

from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.phases import (
    CORRECTED_TABLE_1,
    PRINTED_TABLE_1,
    TABLE_1_ERRATA,
    factorization_phase,
    lag_degrees,
    matches_alternative,
    matches_row,
    paper_columns,
    singularity_phases,
)
from booster_sym.paper.check import load_errata
from derivations import table1 as script


def _deg_close(a: float, b: float, tol: float = 1e-6) -> bool:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d) <= tol


def _vehicles(region: str, count: int, seed: int) -> list[dict]:
    rng = np.random.default_rng(seed)
    return [script.sample_vehicle(rng, script.REGIONS[region]) for _ in range(count)]


def _with_configuration(region: str, configuration: str, seed: int = 0) -> dict:
    """A one-mode vehicle of a region whose upper zeros are in a configuration."""
    rng = np.random.default_rng(seed)
    for _ in range(400):
        v = script.sample_vehicle(rng, script.REGIONS[region])
        t = singularity_phases(BoosterModel.from_values(v), labels=False)
        if paper_columns(t)["configuration"] == configuration:
            return v
    raise AssertionError(f"no {configuration} vehicle in region {region}")


# ---------------------------------------------------------------------------
# the two routes, and a third (closed form) for one mode

@pytest.mark.parametrize("level", ["simplified", "approximate"])
def test_two_routes_agree_on_random_vehicles(level):
    rng = np.random.default_rng(101)
    for n in (0, 1, 2, 3):
        for _ in range(3):
            t = singularity_phases(
                BoosterModel.from_values(random_values(rng, n), level=level))
            assert len(t) >= 2
            assert all(e.lag_deg is not None for e in t)
            assert t.max_discrepancy_deg() <= 1e-6


def test_two_routes_agree_on_the_builtin_vehicles():
    for name in ("example", "paper_example", "tail_wags_dog", "rigid",
                 "greensite_t072"):
        t = singularity_phases(BoosterModel(builtin_vehicle(name)))
        assert t.max_discrepancy_deg() <= 1e-6, name
        assert [e.lag_deg for e in t.of_kind("rigid")] == [0.0]
    # the example has lambda_rg != lambda_ig for modes 2, 3: -1/SR is a pole of F
    t = singularity_phases(BoosterModel(builtin_vehicle()))
    (rate,) = t.of_kind("rate pole")
    assert rate.location == pytest.approx(-1 / 0.28)


def test_evaluation_route_is_independent_of_the_factorization():
    """Route 2 alone, by hand: the residue at a pole of a one-mode vehicle."""
    v = _vehicles("1", 1, 3)[0]
    lam = math.copysign(0.1, v["lambda_rg_1"])
    v.update(lambda_rg_1=lam, lambda_ig_1=lam)
    m = BoosterModel.from_values(v)
    t = singularity_phases(m, labels=False)
    full = singularity_phases(m, labels=False, upper_only=False)
    (pole,) = t.of_kind("pole")
    s, SR, S = pole.location, v["SR_rd"], t.S_theta
    d = min(abs(e.location - s) for e in full if e.location != s)
    for h in (1e-3, 1e-4):  # (p - s) F(p) -> residue; +-h averages O(h) away
        vals = [(p - s) * m(p) / (1 + SR * p) / S
                for p in (s + h * d * np.exp(0.3j), s - h * d * np.exp(0.3j))]
        assert _deg_close(lag_degrees(cmath.phase(sum(vals))), pole.lag_deg, 1e-3)


@pytest.mark.parametrize("zeta", [0.0, 0.02])
def test_closed_form_one_mode(zeta):
    """A third route: F/S_theta = N(p)/(p^2 D(p)) from the Fig. 2 numbers."""
    rng = np.random.default_rng(7)
    for region in ("1", "2", "3", "3f", "4", "4g"):
        for v in _vehicles(region, 3, int(rng.integers(1 << 30))):
            v["zeta_1"] = zeta
            m = BoosterModel.from_values(v)
            f = m.fig2(warn=False)
            M = f.modes[0]
            K = -v["lambda_ig_1"] * M.S_q / f.S_theta
            P = np.polynomial.Polynomial
            wz0, wz, wp = f.omega_z0_sq, M.omega_z_sq, M.resonance**2
            D = P([1.0, 2 * zeta * v["omega_1"] / wp, 1 / wp])
            N = D * P([1.0, 0.0, 1 / wz0]) + K * P([0.0, 0.0, 1.0, 0.0, 1 / wz])
            t = singularity_phases(m, labels=False)
            for e in t:
                s = e.location
                if e.kind == "rigid":
                    val = N(0) / D(0)
                elif e.kind == "pole":
                    val = N(s) / (s * s * D.deriv()(s))
                else:
                    val = N.deriv()(s) / (s * s * D(s))
                    assert abs(N(s)) <= 1e-9 * max(abs(c) for c in N.coef) * max(
                        1, abs(s)) ** 4
                assert _deg_close(lag_degrees(cmath.phase(val)), e.lag_deg, 1e-6), (
                    region, e)


def test_factorization_phase_by_hand():
    # F/S = (1 + p^2/4)/(p^2 (1 + p^2)): F (p - j) at j = (3/4)/(-2j), phase
    # +90, lag 270; F/(p - 2j) at 2j = 4j/(4 (-4)(-3)), phase +90, lag 270
    sings = [(0j, 2), (1j, 1), (-1j, 1), (2j, -1), (-2j, -1)]
    for s, m in ((1j, 1), (2j, -1)):
        others = [x for x in sings if x[0] != s]
        assert lag_degrees(factorization_phase(s, m, others)) == pytest.approx(270.0)
    assert factorization_phase(0j, 2, sings[1:]) == 0.0
    # F/S = (1 + p^2/4)/(p^2 (1 + p^2/9)): zero below the pole 3j, lag 90
    sings = [(0j, 2), (3j, 1), (-3j, 1), (2j, -1), (-2j, -1)]
    others = [x for x in sings if x[0] != 3j]
    assert lag_degrees(factorization_phase(3j, 1, others)) == pytest.approx(90.0)


# ---------------------------------------------------------------------------
# the definition, and the print

def _alternatives(t, all_):
    """Each entry's lag under the definitions the docstring rejects."""
    sings = [(e.location, e.order) for e in all_.entries]
    out = []
    for e in t.entries:
        s, m = e.location, e.order
        own = 0.0 if s == 0 else m * math.degrees(cmath.phase(-1 / s))
        evans = -sum(-mt * math.degrees(cmath.phase(s - u))
                     for u, mt in sings if u != s)
        out.append({
            "chosen": e.lag_deg,
            "normalized own factor": (e.lag_deg - own) % 360.0,
            "plain sum of angles": evans % 360.0,
            "no S_theta": (e.lag_deg + 180.0) % 360.0,
            "phase, not lag": (-e.lag_deg) % 360.0,
        })
    return out


def _fits(t, case: int, which: str, alts) -> bool:
    cols = paper_columns(t)
    lag = {id(e): a[which] for e, a in zip(t.entries, alts, strict=True)}
    rigid = [lag[id(e)] for e in t.of_kind("rigid")]
    poles = [lag[id(e)] for e in t.of_kind("pole")]
    zeros = {id(e): lag[id(e)] for e in cols["zeros"]}
    if cols["configuration"] == "real":
        neg, pos, im = (next(e for e in cols["zeros"] if e.position == p)
                        for p in ("real lhp", "real rhp", "imaginary"))
        higher, lower = (zeros[id(neg)], zeros[id(pos)]), zeros[id(im)]
    else:
        lo, hi = sorted(cols["zeros"], key=lambda e: e.location.imag)
        higher, lower = zeros[id(hi)], zeros[id(lo)]
    return matches_row({"rigid": rigid, "pole": poles, "higher": higher,
                        "lower": lower}, case) == {"rigid": True, "pole": True,
                                                   "zeros": True}


def test_definition_is_the_one_the_print_singles_out():
    """Cases 1, 2, 4 (single printed values) decide the definition: the chosen
    one fits every unambiguous row, each alternative misses one."""
    picks = [("1", "imaginary"), ("2", "imaginary"), ("2", "real"),
             ("4", "imaginary"), ("4", "real"), ("4g", "real")]
    fits = {}
    for region, conf in picks:
        v = _with_configuration(region, conf)
        m = BoosterModel.from_values(v)
        t = singularity_phases(m, labels=False)
        alts = _alternatives(t, singularity_phases(m, labels=False, upper_only=False))
        case = script.REGIONS[region].case
        for which in alts[0]:
            fits.setdefault(which, []).append(_fits(t, case, which, alts))
    assert all(fits.pop("chosen"))
    for which, ok in fits.items():
        assert not all(ok), which


@pytest.mark.parametrize("region", ["1", "2", "4", "4g"])
def test_cases_1_2_4_reproduce_the_printed_values(region):
    case = script.REGIONS[region].case
    confs = set()
    for v in _vehicles(region, 25, 11):
        t = singularity_phases(BoosterModel.from_values(v), labels=False)
        assert t.cases == (case,)
        cols = paper_columns(t)
        confs.add(cols["configuration"])
        assert matches_row(cols, case) == {"rigid": True, "pole": True, "zeros": True}
    assert confs == ({"imaginary"} if case == 1 else {"imaginary", "real"})


@pytest.mark.parametrize("region", list(script.REGIONS))
def test_regeneration_matches_the_print_or_the_erratum(region):
    case = script.REGIONS[region].case
    group = script.regenerate(20, 17, [region])[region]
    for s in group:
        assert s.table.max_discrepancy_deg() <= 1e-6
        fit = matches_row(s.columns, case)
        assert all(matches_row(s.columns, case, CORRECTED_TABLE_1).values())
        if not all(fit.values()):  # only case 3's complex pair misses the print
            assert case == 3 and s.columns["configuration"] == "complex"
            assert fit == {"rigid": True, "pole": True, "zeros": False}
    ids = {e.id: e for e in load_errata()}
    for eid in TABLE_1_ERRATA:
        assert eid in ids
        assert ids[eid].kind in {"typo", "interpretation"}


def _complex_pair(v: dict) -> tuple[float, float, complex]:
    t = singularity_phases(BoosterModel.from_values(v), labels=False)
    cols = paper_columns(t)
    assert cols["configuration"] == "complex"
    rhp = next(e for e in cols["zeros"] if e.position == "rhp")
    return cols["higher"], cols["lower"], rhp.location


def test_case3_complex_pair_lhp_erratum():
    """Fig. 5(c, e): the LHP zero's lag is 180 - the RHP zero's, in (0, 180),
    so the printed '0 to -180' (erratum table1-case3-lhp-sign) is wrong."""
    rng = np.random.default_rng(4)
    seen = 0
    for _ in range(200):
        v = script.sample_vehicle(rng, script.REGIONS["3"])
        t = singularity_phases(BoosterModel.from_values(v), labels=False)
        if paper_columns(t)["configuration"] != "complex":
            continue
        rhp, lhp, _ = _complex_pair(v)
        assert _deg_close(lhp, 180.0 - rhp)
        assert 0 < rhp < 180 and 0 < lhp < 180
        printed_rhp, printed_lhp = PRINTED_TABLE_1[3]["zeros"][1]
        assert matches_alternative(rhp, printed_rhp)
        assert not matches_alternative(lhp, printed_lhp)
        seen += 1
    assert seen >= 5
    assert "table1-case3-lhp-sign" in {e.id for e in load_errata()}


def test_fig5f_complex_pair_erratum():
    """Fig. 5(f): the RHP zero's lag leaves 0 and returns to 0 within (-90, 90),
    = -phi + arg(1 - rho exp(-2j phi)) (erratum table1-case3-fig5f-complex-pair)."""
    rng = np.random.default_rng(3)
    v = script.base_values(1)
    assert script.sample_mode(rng, v, 1, -1, "above", lam=(0.01, 0.0101))
    wp = BoosterModel.from_values(v).fig2(warn=False).modes[0].resonance
    lags = []
    for g in np.geomspace(0.004, 0.9, 40):
        lam = math.copysign(g, v["lambda_rg_1"])
        vv = dict(v, lambda_rg_1=lam, lambda_ig_1=lam)
        t = singularity_phases(BoosterModel.from_values(vv), labels=False)
        if paper_columns(t)["configuration"] != "complex":
            continue
        rhp, lhp, z = _complex_pair(vv)
        phi = math.pi / 2 - cmath.phase(z)
        rho = abs(z) ** 2 / wp**2
        assert rho < 1
        formula = -phi + cmath.phase(1 - rho * cmath.exp(-2j * phi))
        assert _deg_close(rhp, lag_degrees(-formula))
        signed = (rhp + 180.0) % 360.0 - 180.0
        assert -90 < signed < 90
        assert _deg_close(lhp, 180.0 - rhp)
        lags.append(signed)
    assert len(lags) >= 10
    assert min(lags) < 0 < max(lags)  # outside the printed 180..0 at one end
    printed_rhp = PRINTED_TABLE_1[3]["zeros"][1][0]
    assert not all(matches_alternative(x % 360.0, printed_rhp) for x in lags)
    corrected = CORRECTED_TABLE_1[3]["zeros"][3]
    assert all(matches_alternative(x % 360.0, corrected[0]) for x in lags)


# ---------------------------------------------------------------------------
# Observation 5, origins, degenerate vehicles, JSON

def test_pole_lag_is_fixed_by_the_mode_alone():
    """Observation 5: at mode i's pole only its own term is singular; lag 90 if
    K_i (1 - omega_i^2 a_i/omega_zi^2) > 0, else 270 (any number of modes)."""
    rng = np.random.default_rng(55)
    for n in (1, 2, 3):
        for _ in range(4):
            v = random_values(rng, n)
            for i in range(1, n + 1):
                v[f"lambda_rg_{i}"] = v[f"lambda_ig_{i}"]
                v[f"zeta_{i}"] = 0.0
            m = BoosterModel.from_values(v)
            f = m.fig2(warn=False)
            for e in singularity_phases(m, labels=False).of_kind("pole"):
                M = f.modes[e.mode - 1]
                K = -v[f"lambda_ig_{e.mode}"] * M.S_q / f.S_theta
                want = 90.0 if K * (1 - M.resonance**2 / M.omega_z_sq) > 0 else 270.0
                assert _deg_close(e.lag_deg, want), (n, e)


def test_zero_origins_along_the_locus():
    t = singularity_phases(BoosterModel(builtin_vehicle()))
    by = {e.origin: e for e in t.of_kind("zero")}
    assert {("mode 1",), ("mode 2",), ("mode 3",), ("tail-wags-dog",),
            ("rate gyro",)} <= set(by)
    assert by[("mode 1",)].mode == 1 and by[("mode 1",)].case == 1
    # case 3 with a complex pair: the two branches met, either may be either
    v = _with_configuration("3", "complex", seed=2)
    t = singularity_phases(BoosterModel.from_values(v))
    zs = t.of_kind("zero")
    assert all(e.origin == ("mode 1", "tail-wags-dog") and e.mode is None
               for e in zs)
    # case 1: each zero has one origin
    v = _vehicles("1", 1, 9)[0]
    origins = sorted(e.origin for e in singularity_phases(
        BoosterModel.from_values(v)).of_kind("zero"))
    assert origins == [("mode 1",), ("tail-wags-dog",)]


def test_degenerate_vehicles_give_strict_json():
    base = builtin_vehicle().values()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for upd in ({"lambda_ig_1": 0.0, "lambda_rg_1": 0.0}, {"SR_rd": 0.0},
                    {"l_n": -base["I_n"] / (base["m_n"] * base["l_g"])},
                    {"omega_2": base["omega_1"], "zeta_2": base["zeta_1"],
                     "phi_g_2": base["phi_g_1"], "lambda_g_2": base["lambda_g_1"]},
                    {"l_n": -base["m"] * base["l_g"] / base["m_n"], "I_n": 1e6}):
            t = singularity_phases(BoosterModel.from_values(dict(base, **upd)))
            doc = json.loads(json.dumps(t.to_json(), allow_nan=False))
            assert doc["entries"]
            if t.S_theta == 0:  # no sign to refer to: null, and named
                assert all(e["lag_deg"] is None for e in doc["entries"])
                assert any(w.startswith("S_theta") for w in doc["warnings"])
            else:
                assert t.max_discrepancy_deg() <= 1e-6
    # not excited (lambda = 0): the mode's poles are zeros too; they cancel
    t = singularity_phases(BoosterModel.from_values(
        dict(base, lambda_ig_1=0.0, lambda_rg_1=0.0)))
    assert not [e for e in t if e.mode == 1]
    assert any("cancel" in w for w in t.warnings)


def test_json_document():
    t = singularity_phases(BoosterModel(builtin_vehicle()))
    text = json.dumps(t.to_json(), allow_nan=False)
    doc = json.loads(text)
    assert doc["unit"] == "degrees of lag" and doc["cases"] == [1, 2, 4]
    e = doc["entries"][0]
    assert set(e) >= {"kind", "location", "order", "mode", "origin", "position",
                      "lag_deg", "lag_check_deg", "case"}
    assert all(isinstance(x["location"], list) and len(x["location"]) == 2
               for x in doc["entries"])
    assert all(0 <= x["lag_deg"] < 360 for x in doc["entries"])


def test_upper_half_plane_only_by_default():
    m = BoosterModel(builtin_vehicle())
    up, full = singularity_phases(m, labels=False), singularity_phases(
        m, labels=False, upper_only=False)
    assert all(e.location.imag >= 0 for e in up)
    assert len(full) > len(up)
    # conjugate singularities: lag' = -lag (F real on the real axis)
    for e in full:
        if e.location.imag < 0:
            twin = min(full, key=lambda x: abs(x.location - e.location.conjugate()))
            assert _deg_close(e.lag_deg, -twin.lag_deg)


def test_rejects_full_level_and_batches():
    v = builtin_vehicle()
    with pytest.raises(ValueError, match="simplified or approximate"):
        singularity_phases(BoosterModel(v, level="full"))
    batch = BoosterModel.from_arrays(v.values(), v.n_modes)
    with pytest.raises(ValueError, match="per vehicle"):
        singularity_phases(batch)


def test_printed_table_transcription():
    assert set(PRINTED_TABLE_1) == {1, 2, 3, 4}
    assert [PRINTED_TABLE_1[c]["pole"] for c in (1, 2, 3, 4)] == [90, 270, 270, 90]
    assert all(PRINTED_TABLE_1[c]["rigid"] == 0 for c in (1, 2, 3, 4))
    assert PRINTED_TABLE_1[3]["printed"][3] == "270°, or 0° to -180°, or 90°"
    assert matches_alternative((0.0, 180.0), ("pair", 0.0, 180.0))
    assert matches_alternative(350.0, ("range", -90.0, 90.0))
    assert not matches_alternative(90.0, ("range", 0.0, -180.0))


def test_derivation_script_runs(tmp_path):
    out = tmp_path / "table1.md"
    assert script.main(["--samples", "4", "--two-mode-samples", "1",
                        "--out", str(out)]) == 0
    text = out.read_text("utf-8")
    assert text.startswith("# Table 1 regenerated")
    for eid in TABLE_1_ERRATA:
        assert f"`{eid}`" in text
    assert "## Two modes" in text


def test_shipped_page_is_generated_and_names_the_errata():
    from pathlib import Path

    page = (Path(script.__file__).parent / "table1.md").read_text("utf-8")
    assert "Generated by `python -m derivations.table1`" in page
    for eid in TABLE_1_ERRATA:
        assert f"`{eid}`" in page
    assert "corrected 150/150" in page
