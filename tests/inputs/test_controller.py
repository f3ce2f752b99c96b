"""Controller files: validation (one line naming file and field) and the units."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from booster_sym.inputs.controller import (
    Controller,
    ControllerError,
    Rational,
    controller_from_dict,
    load_controller,
)

GOOD = """
name = "baseline"
S_oc = -0.5
SR_rd = 0.3
delay = 0.02
pade_order = 2
S_oc_range = [-2.0, -0.1]
[actuator]
model = "lag"
tau = 0.02
[c1]
num = [0.04, 1.0]
den = [0.02, 1.0]
[c2]
zeros = [[-5.0, 40.0]]
poles = [[-20.0, 30.0], [-60.0, 0.0]]
[c3]
num = [1.0, 25.0]
den = [1.0, 25.0]
"""


def test_a_good_file(tmp_path) -> None:
    path = tmp_path / "c.toml"
    path.write_bytes(("\ufeff" + GOOD).encode())  # a BOM is accepted
    c = load_controller(path)
    assert c.name == "baseline" and c.S_oc == -0.5 and c.SR_rd == 0.3
    assert c.actuator.model == "lag" and c.actuator.tau == 0.02
    assert c.S_oc_range == (-2.0, -0.1) and c.delay == 0.02 and c.pade_order == 2
    assert c.c1.num == (0.04, 1.0) and c.c1.den == (0.02, 1.0)  # exactly as given
    assert c.c3.is_unity and not c.c1.is_unity
    # zeros/poles: conjugates implied, unit gain at p = 0
    z = np.sort_complex(c.c2.zeros())
    assert np.allclose(z, [-5 - 40j, -5 + 40j])
    assert np.allclose(np.sort_complex(c.c2.poles()),
                       np.sort_complex([-60, -20 - 30j, -20 + 30j]))
    assert math.isclose(c.c2.dc_gain(), 1.0, rel_tol=1e-14)
    assert c.to_dict()["c1"] == {"num": [0.04, 1.0], "den": [0.02, 1.0]}


BAD = [
    ("S_oc = 0", "S_oc", "non-zero"),
    ("", "S_oc", "missing"),
    ('S_oc = "a"', "S_oc", "without quotes"),
    ("S_oc = nan", "S_oc", "finite"),
    ("S_oc = -1\nSoc = 2", "Soc", "did you mean 'S_oc'"),
    ("S_oc = -1\nSR_rd = -0.1", "SR_rd", ">= 0"),
    ("S_oc = -1\npade_order = 2", "pade_order", "without a delay"),
    ("S_oc = -1\ndelay = 0.1\npade_order = 0", "pade_order", "1..10"),
    ("S_oc = -1\nS_oc_range = [1, 0]", "S_oc_range", "lo < hi"),
    ("S_oc = -1\nS_oc_range = [1]", "S_oc_range", "[lo, hi]"),
    ("S_oc = -1\n[actuator]\ntau = 1", "actuator.model", "missing"),
    ('S_oc = -1\n[actuator]\nmodel = "lagg"', "actuator.model", "did you mean 'lag'"),
    ('S_oc = -1\n[actuator]\nmodel = "lag"', "actuator.tau", "missing"),
    ('S_oc = -1\n[actuator]\nmodel = "lag"\ntau = 0', "actuator.tau", "> 0"),
    ('S_oc = -1\n[actuator]\nmodel = "lag"\ntau = 1\nomega = 2', "actuator.omega",
     "unknown key"),
    ("S_oc = -1\n[c2]\nnum = [1, 2, 3]\nden = [1, 2]", "c2.num", "proper"),
    ("S_oc = -1\n[c2]\nnum = [1]\nden = [0, 1]", "c2.den[0]", "leading"),
    ("S_oc = -1\n[c2]\nnum = [1]", "c2.den", "missing"),
    ("S_oc = -1\n[c2]\nnum = [0]\nden = [1]", "c2.num", "zero"),
    ("S_oc = -1\n[c2]\nnum = [1]\nden = [1]\nzeros = []", "c2", "not both"),
    ("S_oc = -1\n[c2]\nnums = [1]", "c2.nums", "did you mean 'num'"),
    ("S_oc = -1\n[c2]\nzeros = [[-1, -2]]\npoles = [[-3, 0]]", "c2.zeros[0]",
     "im > 0"),
    ("S_oc = -1\n[c2]\npoles = [[0, 0]]", "c2.poles[0]", "p = 0"),
    ("S_oc = -1\n[c2]\nzeros = [[-1, 0]]", "c2.zeros", "proper"),
    ("S_oc = -1\n[c1]\nnum = [1, 2]\nden = [1, 1]", "c1", "N(0)/D(0) = 2"),
    ("S_oc = -1\n[c3]\nnum = [1]\nden = [1, 0]", "c3.den", "N(0)/D(0) = 1"),
    ("S_oc = -1\nc1 = 3", "c1", "table"),
    ("S_oc = -1\n[c2]\nnum = [1, inf]\nden = [1, 1]", "c2.num[1]", "finite"),
    ("S_oc = [", "<toml>", "TOML"),
]


@pytest.mark.parametrize("text,field,words", BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_bad_controllers_name_the_field(tmp_path, text, field, words) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(ControllerError) as info:
        load_controller(path)
    err = info.value
    assert err.field == field and err.file == str(path)
    assert words in err.message
    assert len(str(err).splitlines()) == 1 and str(err).startswith(str(path))


def test_missing_file(tmp_path) -> None:
    with pytest.raises(ControllerError) as info:
        load_controller(tmp_path / "nope.toml")
    assert info.value.field == "<file>"


def test_a_controller_error_is_a_vehicle_error() -> None:
    """The CLI's one-line, exit-2 handling catches both."""
    from booster_sym.inputs.vehicle import VehicleError

    assert issubclass(ControllerError, VehicleError)


coef = st.floats(-10, 10, allow_nan=False).filter(lambda x: abs(x) > 1e-3)


@settings(max_examples=60, deadline=None)
@given(st.lists(coef, min_size=1, max_size=5), st.lists(coef, min_size=1, max_size=5),
       st.complex_numbers(max_magnitude=20, allow_nan=False, allow_infinity=False))
def test_realization_reproduces_the_function(num, den, p) -> None:
    """``C (pI - A)^-1 B + D`` equals ``N(p)/D(p)`` (np.polyval: a second route)."""
    if len(num) > len(den):
        num, den = den, num
    r = Rational(tuple(num), tuple(den))
    A, B, C, D = r.state_space()
    k = r.order
    dval = np.polyval(den, p)
    if abs(dval) < 1e-6 * max(1.0, abs(p)) ** k:
        return
    h = D + (C @ np.linalg.solve(p * np.eye(k) - A, B) if k else 0.0)
    want = np.polyval(num, p) / dval
    assert abs(h - want) <= 1e-8 * (1 + abs(want))


def test_delay_is_pythons_control_pade() -> None:
    import control

    c = Controller(S_oc=-1.0, delay=0.02, pade_order=3)
    num, den = control.pade(0.02, 3)
    d = c.delay_rational()
    assert np.allclose(d.num, num) and np.allclose(d.den, den)
    w = 10.0
    assert abs(abs(d(1j * w)) - 1) < 1e-12  # all-pass
    assert abs(np.angle(d(1j * w)) + 0.02 * w) < 1e-6


def test_from_dict_defaults() -> None:
    c = controller_from_dict({"S_oc": -2}, "x.toml")
    assert c.actuator.model == "vehicle" and c.c1.is_unity and c.c2.is_unity
    assert c.delay == 0.0 and c.SR_rd is None and c.name == "x"


def test_toml_round_trip(tmp_path) -> None:
    from booster_sym.inputs.controller import controller_toml

    c = load_controller_text(tmp_path, GOOD)
    path = tmp_path / "again.toml"
    path.write_text(controller_toml(c, "a comment\nover two lines"))
    back = load_controller(path)
    for key in ("S_oc", "SR_rd", "actuator", "c1", "c2", "c3", "delay",
                "pade_order", "S_oc_range", "name"):
        assert getattr(back, key) == getattr(c, key)


def load_controller_text(tmp_path, text: str) -> Controller:
    path = tmp_path / "c.toml"
    path.write_text(text)
    return load_controller(path)


def test_shipped_controllers() -> None:
    """The shipped Greensite files are what the generator writes (regenerate
    with booster_sym.inputs.greensite.write_shipped_controllers), and `example`
    loads; find_controller takes a name where no such file exists."""
    from booster_sym.inputs.controller import (
        builtin_controller,
        builtin_controller_names,
        find_controller,
    )
    from booster_sym.inputs.greensite import SHIPPED_TIMES, autopilot_controller

    names = builtin_controller_names()
    assert "example" in names
    for t in SHIPPED_TIMES:
        c = builtin_controller(f"greensite_t{t:03d}")
        want = autopilot_controller(t)
        for key in ("S_oc", "SR_rd", "actuator", "c2", "delay", "pade_order"):
            assert getattr(c, key) == getattr(want, key)
    assert find_controller("example").S_oc == -0.5
    with pytest.raises(ControllerError, match="built-in controllers"):
        find_controller("nonesuch")
