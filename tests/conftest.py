"""Shared test helpers: random plausible vehicles as value dicts."""

from __future__ import annotations

import functools
import inspect

import numpy as np
import pytest
from hypothesis import strategies as st

MODE_KEYS = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")

FULL_SYMBOLIC = pytest.mark.skipif(
    not __import__("os").environ.get("BOOSTER_SYM_SLOW"),
    reason="a multibody comparison beyond one mode (minutes): run with "
           "BOOSTER_SYM_SLOW=1; python -m derivations.summary_A1 checks n = 1..3")
"""Marks the multibody comparisons kept out of the default run (CI's 15 minutes)."""


def random_values(rng: np.random.Generator, n: int, aero: bool = False) -> dict:
    """A plausible random vehicle as ``{symbol name: float}`` for ``n`` modes."""
    v = {
        "T": rng.uniform(3e5, 3e6), "m": rng.uniform(2e4, 2e5),
        "I": rng.uniform(5e5, 2e7), "l_g": rng.uniform(4, 20),
        "m_n": rng.uniform(100, 1500), "l_n": rng.uniform(0.2, 1.5),
        "omega_n": rng.uniform(40, 120), "zeta_n": rng.uniform(0.2, 0.8),
        "SR_rd": rng.uniform(0.05, 1.0),
    }
    v["I_n"] = v["m_n"] * v["l_n"] ** 2 * rng.uniform(1.0, 3.0)
    for k in ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta"):
        v[k] = 0.0
    if aero:
        v.update(CNa_qS=-rng.uniform(1e6, 3e7), CD_qS=-rng.uniform(1e4, 3e5),
                 l_p=rng.uniform(-2, 8), V=rng.uniform(100, 1500),
                 a_x=rng.uniform(5, 40), g_cos_beta=rng.uniform(0, 9.8))
    omegas = np.sort(rng.uniform(10, 150, size=n))
    for i, om in enumerate(omegas, start=1):
        v[f"omega_{i}"] = float(om)
        v[f"zeta_{i}"] = rng.uniform(0, 0.03)
        v[f"phi_g_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.5, 2.5)
        v[f"lambda_g_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.02, 0.4)
        v[f"lambda_rg_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.01, 0.4)
        v[f"lambda_ig_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.01, 0.4)
    return {k: float(x) for k, x in v.items()}


def n_modes_of(values: dict) -> int:
    return sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())


def reference_params(values: dict) -> dict:
    """Convert a value dict to the ``tests/reference_a1.py`` parameter layout."""
    out = {k: x for k, x in values.items() if not k[-1].isdigit()}
    out["modes"] = [{k: values[f"{k}_{i}"] for k in MODE_KEYS}
                    for i in range(1, n_modes_of(values) + 1)]
    return out


@st.composite
def vehicle_values(draw, n: int | None = None, aero: bool = False) -> dict:
    """Hypothesis strategy: random plausible vehicle value dicts."""
    if n is None:
        n = draw(st.integers(0, 4))
    seed = draw(st.integers(0, 2**32 - 1))
    return random_values(np.random.default_rng(seed), n, aero)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261214)


def printed_nozzle(f):
    """``f`` (a :mod:`booster_sym.closedloop` function) with ``actuator="nozzle"``
    unless given: the closed-loop tests written around the printed Fig. 2
    quadratic at every level (the default is now the level's own (PF)_n, see
    tests/test_loop.py)."""
    pos = list(inspect.signature(f).parameters).index("actuator")

    @functools.wraps(f)
    def g(*args, **kwargs):
        if len(args) <= pos:
            kwargs.setdefault("actuator", "nozzle")
        return f(*args, **kwargs)

    return g
