"""Zeros in other length units: the same physics, the same zeros.

Changing the unit of length by a factor ``L`` (every length of the vehicle
times ``L``) multiplies each vehicle key by ``L`` to the power of its length
dimension in the glossary (:mod:`booster_sym.symbolic.symbols`): ``T``, ``CNa_qS``,
``CD_qS`` (N), ``l_g``, ``l_n``, ``l_p`` (m), ``V`` (m/s), ``a_x``,
``g_cos_beta`` (m/s^2) by ``L``; ``I``, ``I_n`` (kg m^2) by ``L^2``; the mode
slopes ``lambda_g``, ``lambda_rg``, ``lambda_ig`` (1/m) by ``1/L``. The mode
deflection ``phi_g`` is dimensionless (each mode is normalized to the
generalized mass ``m``, so the bending coordinates ``q_i`` carry the metres)
and, like the masses, the frequencies, the dampings and ``SR_rd``, does not
change. Every frequency of the problem, the zeros among them, must then be
the same.

What was found (issue 9). :func:`booster_sym.numeric.roots.scaled_system` scaled the
rows of the Rosenbrock matrix by their largest entry, then the columns; that
depends on which entry is largest, and a change of length unit changes it (the
bending columns scale by ``L``, the gyro row's slopes by ``1/L``). Inside the
numeric domain (``l_g >= 1e-4 m``, :data:`booster_sym.inputs.vehicle.DOMAIN`) the
zeros stayed within about 5e-14 of each other, but their error bounds grew
as ``1/L^2`` (850 times at ``l_g = 1e-4 m``), which moves the snapping onto
the axes and the ill-conditioned flag; outside it (``l_g`` near 1e-11 m) the
zeros themselves moved by 1e-4 relative: the failure that the domain's lower
bound on ``l_g`` keeps out. The Curtis-Reid equilibration now used
(``roots._equilibration``) is exactly invariant under diagonal changes of
units: a power-of-two unit gives bit-identical zeros and bounds, any other
unit the same zeros and bounds to rounding, inside the domain and, as tested
below, beyond its bound on ``l_g``, for factors from 1e-12 to 1e12.
"""

from __future__ import annotations

import math
import re
import warnings

import numpy as np
import pytest
from helpers import random_values, reference_params
from hypothesis import given, settings
from hypothesis import strategies as st

from booster_sym.inputs.vehicle import VehicleError, check_domain, vehicle_from_dict
from booster_sym.numeric import roots
from booster_sym.numeric.model import BoosterModel
from booster_sym.symbolic.symbols import glossary


def length_dimension(unit: str) -> int:
    """The power of metres in a glossary unit (``"kg m^2"`` -> 2, ``"N"`` -> 1)."""
    num, _, den = unit.partition("/")
    power = 0
    for sign, part in ((1, num), (-1, den)):
        for factor in part.split():
            base, _, exp = factor.partition("^")
            k = int(exp) if exp else 1
            if base == "m":
                power += sign * k
            elif base == "N":          # kg m / s^2
                power += sign * k
    return power


def key_dimensions(n: int) -> dict[str, int]:
    """Vehicle key -> its length dimension, from the glossary."""
    return {name: length_dimension(info.unit) for name, info in glossary(n).items()}


def in_units(values: dict[str, float], L: float) -> dict[str, float]:
    """The same vehicle with every length times ``L``."""
    dims = key_dimensions(max((int(k.rsplit("_", 1)[1]) for k in values
                               if re.fullmatch(r"omega_\d+", k)), default=0))
    return {k: x * L ** dims[k] for k, x in values.items()}


def inside_domain(values: dict[str, float]) -> bool:
    """Whether the vehicle passes :func:`booster_sym.inputs.vehicle.check_domain`."""
    doc = {"name": "scaled", "source": "tests/numeric/test_length_units.py",
           **reference_params(values)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        vehicle = vehicle_from_dict(doc, "scaled.toml", domain=False)
    try:
        check_domain(vehicle)
    except VehicleError:
        return False
    return True


def assert_same_zeros(base: dict[str, float], other: dict[str, float],
                      rtol: float = 1e-12) -> None:
    """Zeros equal root by root, within ``rtol`` and within the two bounds;
    the bounds themselves equal within a factor 2; the poles equal."""
    a, b = roots.zeros(base), roots.zeros(other)
    assert len(a.values) == len(b.values) and a.infinite == b.infinite
    free = list(range(len(b.values)))
    for z, bound in zip(a.values, a.error_bounds, strict=True):
        k = min(free, key=lambda j: abs(b.values[j] - z))
        free.remove(k)
        err = abs(b.values[k] - z)
        assert err <= rtol * abs(z) + 1e-300, (z, b.values[k])
        assert err <= bound + b.error_bounds[k] + 1e-300, (z, b.values[k])
        if bound > 0:
            ratio = b.error_bounds[k] / bound
            assert 0.5 <= ratio <= 2.0, (z, bound, b.error_bounds[k])
    pa = BoosterModel.from_values(base).poles()
    pb = BoosterModel.from_values(other).poles()
    np.testing.assert_allclose(pb, pa, rtol=1e-13, atol=0)


def test_length_dimensions_from_the_glossary():
    dims = key_dimensions(1)
    assert {k for k, d in dims.items() if d == 1} >= {
        "T", "l_g", "l_n", "l_p", "CNa_qS", "CD_qS", "V", "a_x", "g_cos_beta", "q_1"}
    assert dims["I"] == dims["I_n"] == 2
    assert dims["lambda_g_1"] == dims["lambda_rg_1"] == dims["lambda_ig_1"] == -1
    for k in ("m", "m_n", "omega_n", "zeta_n", "SR_rd", "omega_1", "zeta_1", "phi_g_1"):
        assert dims[k] == 0, k


_VEHICLE = st.tuples(st.integers(0, 2**32 - 1), st.integers(0, 4), st.booleans())


@settings(max_examples=40, deadline=None)
@given(vehicle=_VEHICLE, where=st.floats(0.0, 1.0))
def test_zeros_do_not_depend_on_the_length_unit(vehicle, where):
    """Inside the numeric domain: any unit of length between 1e-12 and 1e12
    times the metre that keeps ``l_g`` within the domain's 1e-4 .. 1e8 m."""
    seed, n, aero = vehicle
    base = random_values(np.random.default_rng(seed), n, aero=aero)
    lo = max(-12.0, math.log10(1e-4 / base["l_g"]))
    hi = min(12.0, math.log10(1e8 / base["l_g"]))
    other = in_units(base, 10.0 ** (lo + where * (hi - lo)))
    assert inside_domain(other)
    assert_same_zeros(base, other)


@settings(max_examples=25, deadline=None)
@given(vehicle=_VEHICLE, where=st.floats(0.0, 1.0), small=st.booleans())
def test_zeros_do_not_depend_on_the_length_unit_beyond_the_domain(vehicle, where,
                                                                   small):
    """Beyond the domain's bound on ``l_g`` (the only bound a change of length
    unit crosses: every other one is on a dimensionless ratio). This is where
    the zeros themselves used to move (1e-4 relative at ``l_g`` near 1e-11 m);
    they no longer do, so that bound is no longer needed by the zero finder."""
    seed, n, aero = vehicle
    base = random_values(np.random.default_rng(seed), n, aero=aero)
    if small:   # 0.01 decade off the domain's bound
        lo, hi = -12.0, math.log10(1e-4 / base["l_g"]) - 0.01
    else:
        lo, hi = math.log10(1e8 / base["l_g"]) + 0.01, 12.0
    other = in_units(base, 10.0 ** (lo + where * (hi - lo)))
    assert not inside_domain(other)
    assert_same_zeros(base, other)


@pytest.mark.parametrize("k", [-40, -7, 13, 40])
def test_power_of_two_units_give_identical_bits(k):
    """A unit of ``2^k`` metres scales every entry of the raw Rosenbrock
    matrix by an exact power of two; the equilibrated matrices, the zeros and
    their bounds are then the same bits."""
    for seed in range(6):
        base = random_values(np.random.default_rng(seed), seed % 5, aero=seed % 2 == 1)
        a, b = roots.zeros(base), roots.zeros(in_units(base, 2.0**k))
        np.testing.assert_array_equal(a.values, b.values)
        np.testing.assert_array_equal(a.error_bounds, b.error_bounds)
        np.testing.assert_array_equal(a.residuals, b.residuals)


@pytest.mark.parametrize("exponent", [-10, -5, 5, 10])
def test_many_modes_unit_free(exponent):
    """The bordered-diagonal route of many modes (``roots.ARROW_MIN``) too."""
    n = 30
    assert n + 2 >= roots.ARROW_MIN
    base = random_values(np.random.default_rng(30), n)
    assert_same_zeros(base, in_units(base, 10.0**exponent))


def test_the_builtin_vehicle_where_it_was_found():
    """The built-in example at 1e-8 of its length unit (``l_g`` = 1e-7 m):
    the bounds were 1e4 times wider and the zeros moved at 1e-10."""
    from booster_sym.inputs.vehicle import builtin_vehicle

    base = builtin_vehicle().values()
    for exponent in (-10, -8, -4):
        assert_same_zeros(base, in_units(base, 10.0**exponent))
