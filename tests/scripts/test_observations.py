"""Observations 2-4 and the tail-wags-dog claims: exact conditions over random vehicles.

The derivations live in ``derivations/observations.py`` and
``derivations/claims.py``; here each exact statement must hold on every
vehicle tried (it could fail), and the paper's looser statements are measured.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers import random_values

from derivations.claims import (
    asymmetry,
    beam_ratios,
    ordered,
    ordering_condition,
    tail_wags_dog,
)
from derivations.observations import (
    first_order,
    lateral,
    measured_departure,
    survey,
)


def test_zeros_start_at_the_pole_and_follow_the_first_order_formula() -> None:
    s = survey(vehicles=45, seed=7)
    n = s["modes"]
    assert n == 90
    assert s["starts_at_pole"] == n           # Observation 2: from the pole
    assert s["formula_direction"] == n        # the derived direction, always
    assert s["formula_value"] >= 0.9 * n      # and its size (first order)
    # Table 2's direction holds exactly where Phi_i keeps its sign
    assert s["paper_holds_iff_phi_sign"] == s["paper_defined"] > 0
    # ... and is not universal: the counterexamples resonate above omega_z0
    # or sit above a lower mode that changed Phi's sign
    for c in s["counterexamples"]:
        assert c["phi_sign_changed"]


def test_first_order_displacement_is_the_zero_finders() -> None:
    rng = np.random.default_rng(11)
    for _ in range(10):
        v = random_values(rng, 2)
        for i in (1, 2):
            f = first_order(v, i)
            m = measured_departure(v, i, eps=1e-6)
            assert abs(m["delta"] - f["delta"]) <= 1e-3 * abs(f["delta"])


def test_ratio_rotates_the_departure_as_derived() -> None:
    rows = lateral(vehicles=25, seed=3)
    for r in rows:
        assert r["rotation_measured_deg"] == pytest.approx(
            r["rotation_predicted_deg"], abs=0.05)
    # the rotation vanishes for large x = (SR)_rd w (1/(SR)_rd -> 0)
    v = random_values(np.random.default_rng(4), 1)
    v["lambda_ig_1"] = 3.0 * v["lambda_rg_1"]
    angles = []
    for SR in (1e-6, 0.03, 10.0, 1e4):
        v["SR_rd"] = SR
        angles.append(abs(first_order(v, 1)["rotation_deg"]))
    assert angles[-1] < 0.1 and angles[0] < 1.0 and max(angles) > 10.0


def test_tail_wags_dog_ordering_condition_is_exact() -> None:
    rng = np.random.default_rng(5)
    hits = 0
    for _ in range(200):
        v = random_values(rng, 2)
        w = tail_wags_dog(v, "approximate")
        assert ordered(w) == ordering_condition(v)
        hits += ordered(w)
        bound = math.sqrt(v["T"] / (v["m_n"] * v["l_n"]))
        assert tail_wags_dog(v)[0] < bound  # I_n >= m_n l_n^2 in the generator
    assert 0 < hits < 200  # random shapes: the claim is about shapes


def test_beam_like_shapes_are_ordered() -> None:
    r = beam_ratios(3, 20.0)
    assert r[0] > r[1] > r[2] and -1 / 10.0 > r[0]   # rigid body: -1/l_g, l_g = L/2
    assert r[0] == pytest.approx(-4.7300 * 0.9825 / 20.0, rel=1e-3)


def test_observation_4_symmetry_is_exact_only_undamped() -> None:
    rng = np.random.default_rng(9)
    for n in (1, 2, 3):
        v = random_values(rng, n)
        for i in range(1, n + 1):
            v[f"lambda_ig_{i}"] = v[f"lambda_rg_{i}"]
            v[f"zeta_{i}"] = 0.0
        assert asymmetry(v) < 1e-10
        d = dict(v)
        for i in range(1, n + 1):
            d[f"zeta_{i}"] = 0.02
        h = dict(v)
        for i in range(1, n + 1):
            h[f"zeta_{i}"] = 0.01
        a2, a1 = asymmetry(d), asymmetry(h)
        assert a2 > 1e-4
        assert a2 / a1 == pytest.approx(2.0, rel=0.1)  # first order in zeta
