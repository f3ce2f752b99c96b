"""The numeric domain (README, "Numeric domain"): refused at load, answered inside.

Every vehicle command either answers (exit 0, strict JSON) or refuses (exit 2,
one line naming the file and the field, nothing written); no command crashes on
a file another accepts. The bounds are restated here from the README table and
computed by hand (logarithms, no ``booster_sym``), the second route to
:func:`booster_sym.inputs.vehicle.check_domain`.
"""

from __future__ import annotations

import copy
import random
import warnings
from pathlib import Path

import numpy as np
import pytest
from helpers import (
    AERO,
    BOOSTER,
    COMMANDS,
    EXAMPLE,
    MODE,
    assert_refused,
    box_vehicle,
    first_violation,
    hand_checks,
    log_w,
    random_values,
    run,
    strict_loads,
    worst_relative,
    write,
)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reference_zeros import reference_zeros

from booster_sym.inputs.vehicle import (
    DOMAIN,
    VehicleError,
    VehicleWarning,
    builtin_names,
    builtin_vehicle,
    reference_frequency,
    vehicle_from_dict,
)
from booster_sym.numeric.model import BoosterModel

REAL = {"l_n", "phi_g", "lambda_g", "lambda_rg", "lambda_ig", *AERO} - {"V"}
ZERO_OK = REAL | {"zeta_n", "SR_rd", "V", "zeta"}


def vehicle(booster: dict | None = None, modes: list[dict] | None = None,
            n: int = 3) -> dict:
    """The built-in example (its first ``n`` modes) with some numbers changed."""
    data = copy.deepcopy(EXAMPLE)
    data.update(booster or {})
    data["modes"] = data["modes"][:n] if modes is None else modes
    return data


# --------------------------------------------------------------------------
# the domain restated (README table) and computed by hand


def test_domain_table_is_the_readme_table() -> None:
    """DOMAIN holds exactly the bounds restated here (fields and ranges)."""
    ours = [(f"modes[1].{b.field}" if b.per_mode else b.field, b.lo, b.hi)
            for b in DOMAIN]
    hand = [(f, lo, hi) for f, _, lo, hi in hand_checks(vehicle(n=1))]
    assert sorted(ours) == sorted(hand)
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text()
    assert "### Numeric domain" in readme


# --------------------------------------------------------------------------
# the hostile files of the issue: every command refuses the same way

HOSTILE = [
    ("T=1e300", vehicle({"T": 1e300}), "T"),
    ("omega=1e300", vehicle(modes=[dict(EXAMPLE["modes"][0], omega=1e300)]),
     "modes[1].omega"),
    ("booster=1e300", vehicle(dict.fromkeys(BOOSTER, 1e300)), "m"),
    ("booster=1e-300", vehicle(dict.fromkeys(BOOSTER, 1e-300)), "m"),
    ("m=I=1e-300", vehicle({"m": 1e-300, "I": 1e-300}), "m"),
    ("omega=1e-300", vehicle(modes=[dict(EXAMPLE["modes"][0], omega=1e-300)]),
     "modes[1].omega"),
    ("aero=1e300", vehicle(dict.fromkeys(AERO, 1e300)), "CNa_qS"),
]


@pytest.mark.parametrize("label,data,field", HOSTILE, ids=[h[0] for h in HOSTILE])
@pytest.mark.parametrize("command", list(COMMANDS))
def test_hostile_numbers_refused_by_every_command(tmp_path, capsys, label, data,
                                                  field, command) -> None:
    assert first_violation(data) == field  # the README's table says so
    path = write(tmp_path, data)
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    argv = [a.format(f=path, d=out_dir) for a in COMMANDS[command]]
    code, out, err = run(capsys, *argv)
    assert_refused(code, out, err, path, field)
    assert "outside the numeric domain" in err
    assert list(out_dir.iterdir()) == []  # nothing written


# --------------------------------------------------------------------------
# the bounds themselves


EDGES = [
    # (field, how to reach the bound: a function of the bound value)
    ("T", lambda d, x: d.update(T=x * d["m"] * d["l_g"] * 10 ** (2 * log_w(d)),
                                **dict.fromkeys(AERO, 0.0))),  # aero ratios use T
    ("I", lambda d, x: d.update(I=x * d["m"] * d["l_g"] ** 2)),
    ("m_n", lambda d, x: d.update(m_n=x * d["m"],  # I_n/(m_n l_g^2) kept
                                  I_n=d["I_n"] * x * d["m"] / d["m_n"])),
    ("l_n", lambda d, x: d.update(l_n=-x * d["l_g"])),
    ("I_n", lambda d, x: d.update(I_n=x * d["m_n"] * d["l_g"] ** 2)),
    ("omega_n", lambda d, x: d.update(omega_n=x * 10 ** log_w(d))),
    ("zeta_n", lambda d, x: d.update(zeta_n=x)),
    ("CNa_qS", lambda d, x: d.update(CNa_qS=-x * d["T"])),
    ("l_p", lambda d, x: d.update(l_p=x * d["l_g"])),
    ("V", lambda d, x: d.update(V=x * d["l_g"] * 10 ** log_w(d))),
    ("a_x", lambda d, x: d.update(a_x=x * d["T"] / d["m"])),
    ("modes[2].zeta", lambda d, x: d["modes"][1].update(zeta=x)),
    ("modes[2].phi_g", lambda d, x: d["modes"][1].update(phi_g=-x)),
    ("modes[2].lambda_rg", lambda d, x: d["modes"][1].update(lambda_rg=x / d["l_g"])),
    ("modes[1].lambda_ig", lambda d, x: d["modes"][0].update(lambda_ig=-x / d["l_g"])),
]


def _bound(field: str, which: str) -> float:
    key = field.split(".")[-1]
    for f, _, lo, hi in hand_checks(vehicle()):
        if f.split(".")[-1] == key and (lo > 0 or which == "hi"):
            return lo if which == "lo" else hi
    raise KeyError(field)


def _edges() -> list:
    out = []
    for field, move in EDGES:
        for which in ("hi", "lo"):
            try:
                out.append(pytest.param(field, move, which, _bound(field, which),
                                        id=f"{field}-{which}"))
            except KeyError:  # no lower bound
                continue
    return out


@pytest.mark.parametrize("field,move,which,bound", _edges())
def test_each_bound_just_inside_and_just_outside(field, move, which, bound) -> None:
    for factor, inside in ((0.99, True), (1.01, False)) if which == "hi" else (
            (1.01, True), (0.99, False)):
        data = vehicle()
        move(data, bound * factor)
        assert (first_violation(data) is None) == inside  # the restated table
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", VehicleWarning)
            if inside:
                vehicle_from_dict(data, "edge.toml")
                continue
            with pytest.raises(VehicleError) as info:
                vehicle_from_dict(data, "edge.toml")
        err = info.value
        assert err.field == field and err.file == "edge.toml"
        assert "outside the numeric domain" in err.message
        assert len(str(err).splitlines()) == 1


def test_frequency_bounds_relative_to_w() -> None:
    """omega_i/w and SR_rd*w: two modes far apart, no rate gyro (w = sqrt(w1 w2))."""
    for ratio, ok in ((0.99e10, True), (1.01e10, False)):
        data = vehicle({"SR_rd": 0.0}, n=2)
        data["modes"][1]["omega"] = 1e7
        data["modes"][0]["omega"] = 1e7 / ratio  # omega_1/w = 1/sqrt(ratio)
        assert (first_violation(data) is None) == ok
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", VehicleWarning)
            if ok:
                vehicle_from_dict(data, "w.toml")
            else:
                with pytest.raises(VehicleError, match="omega/w") as info:
                    vehicle_from_dict(data, "w.toml")
                assert info.value.field == "modes[1].omega"
    data = vehicle({"SR_rd": 500.0}, n=1)
    data["modes"][0]["omega"] = 1e7  # SR*w = omega/w = sqrt(SR*omega) = 7e4
    assert first_violation(data) is None
    vehicle_from_dict(data, "w.toml")
    data = vehicle({"SR_rd": 0.9e4}, n=2)
    for mode in data["modes"]:
        mode["omega"] = 0.9e8  # SR*w = (SR^2 omega^2)^(1/3) = 8.7e7
    assert first_violation(data) == "SR_rd"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        with pytest.raises(VehicleError, match=r"SR_rd\*w") as info:
            vehicle_from_dict(data, "w.toml")
    assert info.value.field == "SR_rd"


def test_reference_frequency_is_the_models() -> None:
    """The domain's w is BoosterModel.reference_frequency (and the hand formula)."""
    rng = np.random.default_rng(7)
    cases = [builtin_vehicle(n) for n in builtin_names()]
    for n in range(4):
        cases.append(vehicle_from_dict(_as_dict(random_values(rng, n)), "r.toml"))
    cases.append(vehicle_from_dict(vehicle({"SR_rd": 0.0}, n=0), "rigid.toml"))
    for v in cases:
        w = reference_frequency(v)
        assert w == pytest.approx(BoosterModel(v).reference_frequency(), rel=1e-13)
        assert w == pytest.approx(10 ** log_w(v.to_dict()), rel=1e-13)


def _as_dict(values: dict) -> dict:
    """A value dict (``omega_1`` ...) as a vehicle document."""
    out = {"name": "random", **{k: values[k] for k in BOOSTER + AERO}}
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())
    out["modes"] = [{k: values[f"{k}_{i}"] for k in MODE} for i in range(1, n + 1)]
    return out


def test_shipped_and_plausible_vehicles_are_inside() -> None:
    for name in builtin_names():
        assert first_violation(builtin_vehicle(name).to_dict()) is None
    rng = np.random.default_rng(2026)
    for _ in range(200):
        data = _as_dict(random_values(rng, int(rng.integers(0, 6)),
                                      aero=bool(rng.integers(0, 2))))
        assert first_violation(data) is None
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", VehicleWarning)
            vehicle_from_dict(data, "plausible.toml")


UNITS = {"T": (1, 1, -2), "m": (1, 0, 0), "I": (1, 2, 0), "l_g": (0, 1, 0),
         "m_n": (1, 0, 0), "l_n": (0, 1, 0), "I_n": (1, 2, 0), "omega_n": (0, 0, -1),
         "zeta_n": (0, 0, 0), "SR_rd": (0, 0, 1), "CNa_qS": (1, 1, -2),
         "CD_qS": (1, 1, -2), "l_p": (0, 1, 0), "V": (0, 1, -1), "a_x": (0, 1, -2),
         "g_cos_beta": (0, 1, -2), "omega": (0, 0, -1), "zeta": (0, 0, 0),
         "phi_g": (0, 0, 0), "lambda_g": (0, -1, 0), "lambda_rg": (0, -1, 0),
         "lambda_ig": (0, -1, 0)}


def rescaled(data: dict, mass: float = 1.0, length: float = 1.0,
             time: float = 1.0) -> dict:
    """The same vehicle in other units (kg -> mass kg, m -> length m, s -> time s)."""
    def f(key: str) -> float:
        a, b, c = UNITS[key]
        return mass**a * length**b * time**c

    out = {k: (v * f(k) if k in UNITS else v) for k, v in data.items() if k != "modes"}
    out["modes"] = [{k: v * f(k) for k, v in m.items()} for m in data["modes"]]
    return out


@pytest.mark.parametrize("mass,length,time", [
    (1e-24, 1, 1), (1e15, 1, 1), (1, 1e-4, 1), (1, 1e7, 1), (1, 1, 1e-6),
    (1, 1, 1e4), (1e-9, 1e-4, 1e-3), (1e9, 1e5, 1e3)])
def test_physically_rescaled_vehicle_passes_with_the_same_answers(
        mass, length, time) -> None:
    """Units do not matter inside the README's ranges: the zeros (times the time
    unit) agree with the 60-digit reference of the rescaled vehicle."""
    data = rescaled(EXAMPLE, mass, length, time)
    assert first_violation(data) is None
    v = vehicle_from_dict(data, "scaled.toml")
    zeros = BoosterModel(v).zeros() * time
    ref = [complex(z) * time for z in reference_zeros(v.values(), dps=60)]
    assert worst_relative(zeros, ref) <= 1e-9
    unscaled = [complex(z) for z in reference_zeros(builtin_vehicle().values(),
                                                    dps=60)]
    assert worst_relative(zeros, unscaled) <= 1e-9


@pytest.mark.parametrize("mass,length,time,field", [
    (1e-26, 1, 1, "m"), (1e17, 1, 1, "m"), (1, 1e-6, 1, "l_g"),
    (1, 1e8, 1, "l_g"), (1, 1, 1e-8, "SR_rd"), (1, 1, 1e6, "SR_rd")])
def test_rescaled_beyond_the_ranges_is_refused(mass, length, time, field) -> None:
    data = rescaled(EXAMPLE, mass, length, time)
    assert first_violation(data) == field
    with pytest.raises(VehicleError) as info:
        vehicle_from_dict(data, "scaled.toml")
    assert info.value.field == field


# --------------------------------------------------------------------------
# random vehicles: refused exactly where the table says, and every command
# answers or refuses alike


@st.composite
def wide_vehicles(draw: st.DrawFn, decades: float | None = None,
                  negative_l_n: bool = True) -> dict:
    """The example with every number moved by up to ``decades`` decades (by
    default 2, 4 or 8, drawn: most inside the domain, many outside), signs as
    validation allows, some exact zeros, 0-3 modes, aerodynamics or not."""
    if decades is None:
        decades = draw(st.sampled_from([2.0, 4.0, 8.0]))
    n = draw(st.integers(0, 3))
    data = vehicle(n=n)
    if not draw(st.booleans()):
        for key in AERO:
            data.pop(key)
    keys = [k for k in BOOSTER + AERO if k in data]

    def new(key: str, x: float) -> float:
        if key in ZERO_OK and draw(st.integers(0, 11)) == 0:
            return 0.0
        x = (x or 1.0) * 10.0 ** draw(st.floats(-decades, decades))
        if key in REAL and (key != "l_n" or negative_l_n) and draw(st.booleans()):
            x = -x
        return float(x)

    for key in keys:
        data[key] = new(key, data[key])
    for mode in data["modes"]:
        for key in MODE:
            mode[key] = new(key, mode[key])
    return data


@settings(max_examples=300, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(wide_vehicles(decades=12.0))
def test_load_refuses_exactly_outside_the_table(data: dict) -> None:
    expected = first_violation(data)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        if expected is None:
            vehicle_from_dict(data, "random.toml")
            return
        with pytest.raises(VehicleError) as info:
            vehicle_from_dict(data, "random.toml")
    assert info.value.field == expected
    assert "outside the numeric domain" in info.value.message


def _answer_or_refuse(capsys, tmp_path: Path, argv: list[str], path: Path,
                      out_file: Path | None = None) -> int:
    """Run one command; check it answered strictly or refused on one line."""
    code, out, err = run(capsys, *argv)
    assert "Traceback" not in err
    if code == 0:
        if out_file is None:
            if "--json" in argv:
                strict_loads(out)
        else:
            text = out_file.read_text()
            if out_file.suffix == ".json":
                strict_loads(text)
        assert all(line.startswith("booster-sym: warning: ")
                   for line in err.strip().splitlines() if line), err
        return 0
    assert code == 2, err
    field = err.split(": ")[3]
    assert field.split(".")[-1] in BOOSTER + AERO + MODE, err
    assert_refused(code, out, err, path, field)
    if out_file is not None:
        assert not out_file.exists()
    return 2


@settings(max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.too_slow,
                                 HealthCheck.function_scoped_fixture])
@given(wide_vehicles())
def test_analyze_and_export_answer_or_refuse(tmp_path_factory, capsys,
                                             data: dict) -> None:
    """analyze --json and export --format json on wide-range vehicles: exit 0
    with strict JSON, or exit 2 with one line naming the file and the field;
    the two agree, and refuse exactly where the README's table does."""
    tmp = tmp_path_factory.mktemp("wide")
    path = write(tmp, data)
    out = tmp / "e.json"
    a = _answer_or_refuse(capsys, tmp, ["analyze", str(path), "--json"], path)
    e = _answer_or_refuse(capsys, tmp, ["export", str(path), "--format", "json",
                                        "--out", str(out)], path, out)
    assert a == e == (0 if first_violation(data) is None else 2)


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.too_slow,
                                 HealthCheck.function_scoped_fixture])
@given(wide_vehicles())
def test_report_answers_or_refuses(tmp_path_factory, capsys, data: dict) -> None:
    """report --no-pdf likewise, and agrees with analyze."""
    tmp = tmp_path_factory.mktemp("wide")
    path = write(tmp, data)
    html = tmp / "report" / "report.html"
    r = _answer_or_refuse(capsys, tmp, ["report", str(path), "--no-pdf", "--out",
                                        str(tmp / "report")], path, html)
    a = _answer_or_refuse(capsys, tmp, ["analyze", str(path), "--json"], path)
    assert r == a == (0 if first_violation(data) is None else 2)


def test_report_negative_l_n(tmp_path, capsys) -> None:
    """analyze answers a negative l_n (omega_z0^2 < 0), so report must."""
    path = write(tmp_path, vehicle({"l_n": -0.6}))
    code, out, err = run(capsys, "report", path, "--no-pdf", "--out",
                         tmp_path / "r")
    assert code == 0 and (tmp_path / "r" / "report.html").exists()


@pytest.mark.parametrize("seed", range(8))
def test_anywhere_in_the_box_every_command_answers(tmp_path, capsys, seed) -> None:
    """Vehicles with every ratio anywhere in its range, through the commands:
    each answers (exit 0), strict JSON."""
    data = box_vehicle(random.Random(seed))
    assert first_violation(data) is None
    path = write(tmp_path, data)
    for name, argv in COMMANDS.items():
        if name in ("report", "analyze") or (name == "locus" and not data["modes"]):
            continue  # report: test_report_answers_or_refuses; locus needs a mode
        out_dir = tmp_path / name
        out_dir.mkdir()
        argv = [a.format(f=path, d=out_dir) for a in argv]
        code, out, err = run(capsys, *argv)
        assert code == 0, (name, err)
        if "--json" in argv:
            strict_loads(out)
        if name == "export-json":
            strict_loads((out_dir / "e.json").read_text())
