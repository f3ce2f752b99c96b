"""The successive root locus: end points, criteria, the paper's example and
Observations 1-5."""

import numpy as np
import pytest
from helpers import one_mode_case as _one_mode_case
from helpers import random_values, truncated, vehicle_values, worst_relative
from hypothesis import HealthCheck, given, settings
from reference_zeros import reference_zeros

from booster_sym.inputs.vehicle import builtin_vehicle, load_vehicle
from booster_sym.numeric.fig2 import numeric_model
from booster_sym.numeric.locus import successive_locus

SLOW = settings(max_examples=12, deadline=None,
                suppress_health_check=[HealthCheck.too_slow])


def normalized_G(z, poles, zeros_):
    """B_j/A_j in the paper's normalized form at z (factors 1 at p = 0)."""
    num = np.prod([(z if b == 0 else 1 - z / b) for b in zeros_])
    den = np.prod([1 - z / a for a in poles])
    return num / den


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_end_points_are_the_zeros_after_each_step(n):
    rng = np.random.default_rng(77 + n)
    values = random_values(rng, n)
    steps = successive_locus(values)
    assert [s.mode for s in steps] == list(range(1, n + 1))
    for k, st in enumerate(steps, start=1):
        ref = [complex(z) for z in reference_zeros(truncated(values, k), dps=50)]
        assert worst_relative(st.zeros, ref) <= 1e-9
        assert len(st.zeros) == 2 * k + 3 and st.at_infinity == 0


@pytest.mark.slow
def test_twenty_modes():
    values = random_values(np.random.default_rng(2020), 20)
    steps = successive_locus(values)
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative(steps[-1].zeros, ref) <= 1e-9


def test_both_criteria_and_points_on_the_locus():
    """Points of every branch satisfy 1 + t K G = 0: arg G = 180 deg for K > 0
    and 0 deg for K < 0 (the normalized-form criterion)."""
    seen = set()
    for seed in range(12):
        values = random_values(np.random.default_rng(seed), 2)
        for st in successive_locus(values):
            seen.add(st.criterion)
            assert st.criterion == (180 if st.K > 0 else 0)
            for br in st.branches:
                if br.fixed:
                    continue
                k = len(br.path) // 2
                z = br.path[k]
                t = st.t[k]
                if not np.isfinite(z) or t == 0:
                    continue
                G = normalized_G(z, st.poles, st.open_loop_zeros)
                assert abs(1 + t * st.K * G) <= 1e-6 * (1 + abs(t * st.K * G))
                expected = np.pi if st.K > 0 else 0.0
                ang = np.angle(G)
                assert min(abs(ang - expected), abs(abs(ang) - expected)) < 1e-5
        if seen == {0, 180}:
            break
    assert seen == {0, 180}


def test_double_root_and_cancellation_are_not_lost(rng):
    """Mode 2 unsensed (its poles stay zeros) and mode 3 identical to it: the
    third locus starts from double roots; lambda_rg = lambda_ig cancels."""
    values = random_values(rng, 3)
    for key in ("omega", "zeta", "phi_g", "lambda_g"):
        values[f"{key}_3"] = values[f"{key}_2"]
    values["lambda_ig_2"] = values["lambda_rg_2"] = 0.0
    values["lambda_rg_1"] = values["lambda_ig_1"]
    steps = successive_locus(values)
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative(steps[-1].zeros, ref) <= 1e-9
    assert len(steps[0].common) == 1  # the (1 + SR p) factor of step 1
    assert abs(steps[0].common[0] + 1 / values["SR_rd"]) < 1e-9
    assert any(b.fixed for b in steps[0].branches)


# --- the paper's example (Fig. 4, steps 1-10) --------------------------------------


@pytest.fixture(scope="module")
def example():
    from importlib import resources
    path = resources.files("booster_sym") / "data/vehicles/paper_example.toml"
    v = load_vehicle(str(path)).values()
    return v, successive_locus(v)


def test_example_satisfies_the_situation(example):
    v, _ = example
    par = numeric_model(2).parameters(v)
    wz0, wz1, wz2 = (float(np.sqrt(par[k])) for k in
                     ("omega_z0_sq", "omega_z_sq_1", "omega_z_sq_2"))
    r1 = v["omega_1"] * float(np.sqrt(par["a_bar_1"]))
    r2 = v["omega_2"] * float(np.sqrt(par["a_bar_2"]))
    assert v["zeta_1"] == v["zeta_2"] == 0
    assert wz0 > wz1 > wz2
    assert r1 < wz2 and r2 > wz0
    assert v["lambda_ig_1"] == v["lambda_rg_1"] and v["lambda_ig_1"] / v[
        "phi_g_1"] < 0
    assert v["lambda_ig_2"] / v["phi_g_2"] < 0 < v["lambda_rg_2"] / v["phi_g_2"]


def test_example_step_1_to_5(example):
    v, (s1, _) = example
    # step 1: (1 + SR p) divides out of A_1 and B_1
    assert len(s1.common) == 1 and abs(s1.common[0] + 1 / v["SR_rd"]) < 1e-9
    # step 2: 180 deg criterion; all remaining open-loop roots on the imaginary axis
    assert s1.criterion == 180
    moving = [b for b in s1.branches if not b.fixed]
    for arr in [np.array([b.start for b in moving]), s1.open_loop_zeros[
            np.abs(s1.open_loop_zeros + 1 / v["SR_rd"]) > 1e-9]]:
        assert np.all(np.abs(arr.real) <= 1e-9 * np.abs(arr).max())
    # ... and the branches stay on it (zeros of step 4 are imaginary pairs)
    for b in moving:
        assert np.all(np.abs(b.path.real) <= 1e-7 * np.abs(b.path).max())
    # the zero from the mode-1 pole moves toward the open-loop zeros (below it)
    from_pole = [b for b in moving if b.start_kind == "mode 1 pole"]
    assert len(from_pole) == 2
    for b in from_pole:
        assert abs(b.end.imag) < abs(b.start.imag)
    # step 5: five zeros including -1/SR
    assert len(s1.zeros) == 5


def test_example_larger_slope_moves_zeros_further(example):
    v, (s1, _) = example

    def lowest(values):
        st = successive_locus(values)[0]
        return min(abs(b.end.imag) for b in st.branches
                   if b.start_kind == "mode 1 pole")

    bigger = dict(v, lambda_rg_1=1.5 * v["lambda_rg_1"],
                  lambda_ig_1=1.5 * v["lambda_ig_1"])
    pole = abs(s1.branches[-1].start.imag)
    assert pole - lowest(bigger) > pole - lowest(v) > 0


def test_example_step_6_to_10(example):
    v, (s1, s2) = example
    # A_2: the 2n+1 = 5 zeros of step 5 plus the two mode-2 poles
    assert len(s2.poles) == 7
    assert worst_relative(s2.poles[:5], list(s1.zeros)) <= 1e-12
    # B_2: 2 at the origin, 2 at +-j omega_z2, 2n-2 = 2 mode-1 poles, one from
    # the different rate and integrating gyro slopes of mode 2
    bz = s2.open_loop_zeros
    assert np.sum(bz == 0) == 2 and len(bz) == 7
    par = numeric_model(2).parameters(v)
    assert np.min(np.abs(bz - 1j * np.sqrt(par["omega_z_sq_2"]))) < 1e-9 * 70
    rate_zero = -v["lambda_ig_2"] / (v["SR_rd"] * v["lambda_rg_2"])
    assert np.min(np.abs(bz - rate_zero)) < 1e-9 * abs(rate_zero)
    # lambda_ig2 != lambda_rg2: nothing divides out this time
    assert len(s2.common) == 0
    # step 10: the result has 2n + 3 = 7 zeros
    assert len(s2.zeros) == 7


# --- Observations ---------------------------------------------------------------


@SLOW
@given(vehicle_values())
def test_observation_1_and_counts(values):
    """Open-loop singularities of a step are Fig. 2 singularities or previous
    zeros; each step adds two zeros."""
    steps = successive_locus(values)
    prev = None
    for k, st in enumerate(steps, start=1):
        assert len(st.zeros) + st.at_infinity == 2 * k + 3
        if prev is not None:
            assert worst_relative(st.poles[:len(prev)], list(prev)) <= 1e-12
        prev = st.zeros


@SLOW
@given(vehicle_values(n=2))
def test_observation_4_equal_slopes_undamped(values):
    """lambda_rg = lambda_ig and no damping: a zero at -1/SR, the rest in
    imaginary pairs, symmetric real pairs or quadruples about the imaginary axis."""
    for i in (1, 2):
        values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
        values[f"zeta_{i}"] = 0.0
    z = successive_locus(values)[-1].zeros
    SR = values["SR_rd"]
    k = int(np.argmin(np.abs(z + 1 / SR)))
    assert abs(z[k] + 1 / SR) <= 1e-9 / SR
    rest = np.delete(z, k)
    scale = np.abs(rest).max()
    for x in rest:
        assert np.min(np.abs(rest + np.conj(x))) <= 1e-7 * scale  # -conj(x)
        assert np.min(np.abs(rest - np.conj(x))) <= 1e-7 * scale  # conj(x)


@SLOW
@given(vehicle_values(n=2))
def test_observation_2_zeros_leave_the_mode_poles(values):
    """With a small mode-slope sensed by the gyros the zeros due to mode i stay
    next to its poles; they proceed from there as the slope grows."""
    small = dict(values)
    for i in (1, 2):
        small[f"lambda_rg_{i}"] *= 1e-4
        small[f"lambda_ig_{i}"] *= 1e-4
    for st in successive_locus(small):
        for b in st.branches:
            if b.start_kind.startswith("mode"):
                assert abs(b.end - b.start) <= 1e-2 * abs(b.start)


def test_builtin_example_runs(capsys):
    from booster_sym.cli.app import main

    v = builtin_vehicle()
    steps = successive_locus(v.values())
    assert len(steps) == 3
    assert main(["analyze", "--json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert [s["mode"] for s in data["steps"]] == [1, 2, 3]
    assert worst_relative([complex(*z) for z in data["zeros"]],
                          list(steps[-1].zeros)) <= 1e-12
    assert all(s["criterion"] in (0, 180) for s in data["steps"])


@pytest.mark.parametrize("case,ratio,above", [(1, -1, False), (2, +1, False),
                                              (3, -1, True), (4, +1, True)])
def test_observation_3_and_table_2(case, ratio, above):
    """Obs. 3 / Table 2: where the zeros lie for each case of Fig. 5 (one mode,
    lambda_G = lambda_rg = lambda_ig, no damping). Table 2's 'omega_0' is read
    as infinity (erratum table2-omega-0)."""
    v, res, wz1, wz0 = _one_mode_case(ratio, above)
    st = successive_locus(v)[0]
    assert st.criterion == (180 if ratio < 0 else 0)
    SR = v["SR_rd"]
    z = [x for x in st.zeros if abs(x + 1 / SR) > 1e-9 / SR and x.imag >= -1e-12]
    scale = max(abs(x) for x in z)
    imag = sorted(x.imag for x in z if abs(x.real) <= 1e-9 * scale)
    real = [x for x in z if abs(x.imag) <= 1e-9 * scale]
    cplx = [x for x in z if abs(x.real) > 1e-9 * scale and abs(x.imag) > 1e-9 * scale]
    if case == 1:  # mode zero in (0, w sqrt(a)); tail-wags-dog in (wz1, wz0)
        assert len(imag) == 2 and 0 < imag[0] < res
        assert min(wz0, wz1) < imag[1] < max(wz0, wz1)
    elif case == 2:  # mode zero in (w sqrt(a), wz1); other above wz0 or real
        inside = [w for w in imag if res < w < wz1]
        assert len(inside) == 1
        assert len(real) == 2 or any(w > wz0 for w in imag)
    elif case == 3:  # e.g. one RHP, one LHP zero below max(w sqrt(a), wz0)
        if cplx:
            assert len(cplx) == 2 and {np.sign(x.real) for x in cplx} == {-1, 1}
            assert all(0 < x.imag < max(res, wz0) for x in cplx)
        else:
            assert all(0 < w < max(res, wz0) or 0 < w < wz1 for w in imag)
    else:  # case 4: mode zero in (wz1, w sqrt(a)); other above wz0 or real
        inside = [w for w in imag if wz1 < w < res]
        assert len(inside) == 1
        assert len(real) == 2 or any(w > wz0 for w in imag if w not in inside)


def test_ten_modes_end_points():
    values = random_values(np.random.default_rng(1010), 10)
    steps = successive_locus(values)
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    assert worst_relative(steps[-1].zeros, ref) <= 1e-9


@SLOW
@given(vehicle_values(n=2))
def test_observation_5_phase_is_0_or_180_on_the_axis(values):
    """Obs. 5: with lambda_rg = lambda_ig and no damping, (RF)_b/(1 + SR p) is
    real on p = j omega, so its phase at every frequency (and so at each
    resonance) is 0 or 180 deg, fixed by the mode parameters and lambda_G."""
    from booster_sym.numeric.roots import transfer

    for i in (1, 2):
        values[f"lambda_rg_{i}"] = values[f"lambda_ig_{i}"]
        values[f"zeta_{i}"] = 0.0
    SR = values["SR_rd"]
    for w in (0.7, 5.0, 33.0, 140.0):
        h = transfer(values, 1j * w) / (1 + SR * 1j * w)
        assert abs(h.imag) <= 1e-9 * abs(h)


def test_a_zero_at_infinity_is_reported(rng):
    """When the leading coefficient of the numerator cancels, one zero is at
    infinity: the pencil and the locus both say so and the rest are right."""
    from booster_sym.numeric.roots import zeros

    values = random_values(rng, 1)
    par = numeric_model(1).parameters(values)
    # lead coefficient SR/(wz0^2 a w^2) - (S_q/S) SR lambda_rg/wz1^2 = 0
    values["lambda_rg_1"] = (par["S_theta"] * par["omega_z_sq_1"]) / (
        par["S_q_1"] * par["omega_z0_sq"] * par["a_bar_1"] * values["omega_1"] ** 2)
    z = zeros(values)
    assert len(z.values) == 4 and z.infinite == 1
    ref = [complex(x) for x in reference_zeros(values, dps=60, lead_rtol=1e-10,
                                               rtol=1e-6)]
    assert worst_relative(z.values, ref) <= 1e-8
    st = successive_locus(values)[0]
    assert st.at_infinity == 1 and len(st.zeros) == 4
