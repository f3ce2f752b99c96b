"""The small Hungarian assignment against scipy's linear_sum_assignment."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from booster_sym._base.assign import linear_assignment


@pytest.mark.parametrize("seed", range(5))
def test_minimum_cost_equals_scipy(seed):
    rng = np.random.default_rng(seed)
    for _ in range(60):
        n = int(rng.integers(1, 25))
        m = n + int(rng.integers(0, 3))
        c = rng.random((n, m)) * rng.choice([1.0, 1e6])
        if rng.random() < 0.3:
            c = np.round(c * 4)  # ties
        r1, c1 = linear_sum_assignment(c)
        r2, c2 = linear_assignment(c)
        assert list(r2) == list(range(n)) and len(set(c2)) == n
        assert c[r2, c2].sum() == pytest.approx(c[r1, c1].sum(), rel=1e-12, abs=1e-12)


def test_bad_input():
    with pytest.raises(ValueError, match="rows <= columns"):
        linear_assignment(np.ones((3, 2)))
    with pytest.raises(ValueError, match="finite"):
        linear_assignment(np.array([[np.inf]]))


def test_pair_up_is_rectangular_either_way() -> None:
    import itertools

    from booster_sym._base.assign import pair_up

    rng = np.random.default_rng(5)
    for n, m in ((2, 5), (5, 2), (4, 4), (0, 3), (3, 0)):
        cost = rng.uniform(size=(n, m))
        rows, cols = pair_up(cost)
        assert len(rows) == len(cols) == min(n, m)
        assert len(set(rows)) == len(rows) and len(set(cols)) == len(cols)
        if min(n, m) == 0:
            continue
        best = min(sum(cost[r, c] for r, c in zip(rs, cs, strict=True))
                   for rs in itertools.permutations(range(n), min(n, m))
                   for cs in itertools.permutations(range(m), min(n, m)))
        assert np.isclose(cost[rows, cols].sum(), best)


def test_follow_roots_keeps_branches_through_infinity() -> None:
    from booster_sym._base.assign import follow_roots

    prev = np.array([1 + 1j, 1 - 1j, -5.0 + 0j])
    new = np.array([-5.1 + 0j, 1.1 - 1j, 1.1 + 1j])
    assert np.array_equal(follow_roots(prev, new), [1.1 + 1j, 1.1 - 1j, -5.1 + 0j])
    gone = follow_roots(prev, np.array([1.2 - 1j, 1.2 + 1j]))  # one went away
    assert gone[0] == 1.2 + 1j and gone[1] == 1.2 - 1j and np.isnan(gone[2])
    back = follow_roots(gone, np.array([1.3 + 1j, 40.0 + 0j, 1.3 - 1j]))
    assert back[0] == 1.3 + 1j and back[1] == 1.3 - 1j and back[2] == 40.0
