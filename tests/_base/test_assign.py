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
