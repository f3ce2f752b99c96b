"""Tests of :mod:`booster_sym.inputs.vehicle`: loading, validation and warnings."""

from __future__ import annotations

import math
import pickle
import re
import tomllib
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from helpers import to_toml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from booster_sym.inputs import vehicle
from booster_sym.inputs.vehicle import (
    AERO_KEYS,
    MODE_KEYS,
    REQUIRED_KEYS,
    Mode,
    Vehicle,
    VehicleError,
    VehicleWarning,
    builtin_names,
    builtin_vehicle,
    load_vehicle,
    vehicle_from_dict,
)
from booster_sym.symbolic import symbols

BOOSTER_KEYS = REQUIRED_KEYS[1:]

# --------------------------------------------------------------------------
# helpers


def base_dict() -> dict[str, Any]:
    """A valid, non-degenerate vehicle with two modes."""
    return {
        "name": "test",
        "source": "unit test",
        "T": 1.52e6,
        "m": 7.38e4,
        "I": 3.28e6,
        "l_g": 9.84,
        "m_n": 450.0,
        "l_n": 0.6,
        "I_n": 250.0,
        "omega_n": 70.0,
        "zeta_n": 0.5,
        "SR_rd": 0.28,
        "CNa_qS": -1.067e6,
        "V": 938.0,
        "modes": [
            {
                "omega": 18.9,
                "zeta": 0.005,
                "phi_g": 1.8,
                "lambda_g": -0.22,
                "lambda_rg": -0.15,
                "lambda_ig": -0.15,
            },
            {
                "omega": 48.0,
                "zeta": 0.005,
                "phi_g": 1.6,
                "lambda_g": -0.34,
                "lambda_rg": 0.08,
                "lambda_ig": -0.12,
            },
        ],
    }


def write(tmp_path: Path, text: str | bytes, name: str = "vehicle.toml") -> Path:
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def write_dict(tmp_path: Path, data: dict[str, Any]) -> Path:
    return write(tmp_path, to_toml(data))


def assert_error(err: VehicleError, path: Path | str, field: str) -> None:
    """The error names the file and field, on one line."""
    text = str(err)
    assert err.file == str(path)
    assert err.field == field
    assert "\n" not in text and "\r" not in text
    assert text == f"{path}: {field}: {err.message}"
    assert text.startswith(f"{path}: {field}: ")


def load_error(path: Path) -> VehicleError:
    with pytest.raises(VehicleError) as info:
        load_vehicle(path)
    return info.value


# --------------------------------------------------------------------------
# the built-in vehicles


def expected_value_keys(n: int) -> set[str]:
    keys = set(BOOSTER_KEYS) | set(AERO_KEYS)
    keys |= {f"{k}_{i}" for i in range(1, n + 1) for k in MODE_KEYS}
    return keys


def test_builtin_names() -> None:
    names = builtin_names()
    assert "example" in names and "rigid" in names
    assert names == sorted(names)


def test_example_loads_without_warnings() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        v = builtin_vehicle()
    assert v.name == "example"
    assert v.path == "<built-in:example>"
    assert v.n_modes == 3
    assert "Greensite" in v.source
    values = v.values()
    assert set(values) == expected_value_keys(3)
    assert all(isinstance(x, float) and math.isfinite(x) for x in values.values())
    assert set(v.aero) == set(AERO_KEYS)


def test_example_numbers_are_plausible() -> None:
    v = builtin_vehicle("example")
    x = v.values()
    # Greensite's fictitious vehicle at max q, t = 72 s
    assert (x["m"], x["I"], x["l_g"], x["T"], x["omega_1"]) == (
        7.38e4,
        3.28e6,
        9.84,
        1.52e6,
        18.9,
    )
    assert x["T"] * x["l_g"] / x["I"] == pytest.approx(4.56, abs=0.01)  # K1
    assert x["CNa_qS"] * x["l_p"] / x["I"] == pytest.approx(-3.38, abs=0.01)  # A6
    assert x["CNa_qS"] < 0 and x["CD_qS"] < 0 and x["l_p"] > 0
    assert x["I_n"] >= x["m_n"] * x["l_n"] ** 2
    omegas = [m.omega for m in v.modes]
    assert omegas == sorted(omegas) and len(set(omegas)) == 3
    for mode in v.modes:
        a_bar = 1 - x["T"] * mode.phi_g * mode.lambda_g / (x["m"] * mode.omega**2)
        l_i = x["l_n"] * mode.phi_g - x["I_n"] / x["m_n"] * mode.lambda_g
        assert a_bar > 0
        assert abs(l_i) > 0.1
        assert 1.4 <= abs(mode.phi_g) <= 2.0
        assert mode.lambda_ig != 0
        for lam in (mode.lambda_g, mode.lambda_rg, mode.lambda_ig):
            assert 0.04 <= abs(lam) <= 0.5
        assert mode.zeta == 0.005
    m1, m2 = v.modes[0], v.modes[1]
    assert m1.lambda_rg == m1.lambda_ig
    assert m1.lambda_ig / m1.phi_g < 0
    assert m2.lambda_rg != m2.lambda_ig


def test_rigid_has_same_body_and_no_modes() -> None:
    rigid, example = builtin_vehicle("rigid"), builtin_vehicle("example")
    assert rigid.n_modes == 0
    assert rigid.path == "<built-in:rigid>"
    assert set(rigid.values()) == expected_value_keys(0)
    for key in BOOSTER_KEYS + AERO_KEYS:
        assert rigid.values()[key] == example.values()[key]


def test_example_file_equals_builtin() -> None:
    path = (Path(__file__).resolve().parents[2]
            / "booster_sym/data/vehicles/example.toml")
    v = load_vehicle(path)
    assert v.path == str(path)
    assert v.replace(path="<built-in:example>") == builtin_vehicle()


def test_unknown_builtin() -> None:
    with pytest.raises(VehicleError) as info:
        builtin_vehicle("exampel")
    assert_error(info.value, "<built-in:exampel>", "<name>")
    assert "'example'" in str(info.value)


def test_keys_agree_with_glossary() -> None:
    """Vehicle keys and sign rules are the glossary's (symbols.py)."""
    assert list(BOOSTER_KEYS) == list(symbols.booster_glossary())
    assert list(AERO_KEYS) == list(symbols.aero_glossary())
    assert list(MODE_KEYS) == [k for k in symbols.mode_glossary(1) if k != "q"]
    glossary = {**symbols.booster_glossary(), **symbols.aero_glossary()}
    for key, sign in vehicle._BOOSTER_SIGNS + vehicle._AERO_SIGNS:
        assert glossary[key].sign == sign, key
    for key, sign in vehicle._MODE_SIGNS:
        assert symbols.mode_glossary(1)[key].sign == sign, key


# --------------------------------------------------------------------------
# the API


def test_values_and_helpers() -> None:
    v = vehicle_from_dict(base_dict(), "d")
    assert v.path == "d"
    values = v.values()
    assert set(values) == expected_value_keys(2)
    assert values["omega_2"] == 48.0 and values["lambda_ig_1"] == -0.15
    assert values["CD_qS"] == 0.0 and values["CNa_qS"] == -1.067e6  # defaults
    rigid = v.with_modes(())
    assert rigid.n_modes == 0 and set(rigid.values()) == expected_value_keys(0)
    one = v.with_modes(v.modes[:1])
    assert one.n_modes == 1 and one.modes[0] == v.modes[0]
    hotter = v.replace(T=2e6)
    assert hotter.T == 2e6 and v.T == 1.52e6
    assert hash(v) == hash(vehicle_from_dict(base_dict(), "d"))
    assert vehicle_from_dict(v.to_dict(), "d") == v


def test_ints_are_accepted_as_floats(tmp_path: Path) -> None:
    data = base_dict()
    data["T"] = 1520000
    data["modes"][0]["omega"] = 19
    v = load_vehicle(write_dict(tmp_path, data))
    assert isinstance(v.T, float) and v.T == 1520000.0
    assert isinstance(v.modes[0].omega, float) and v.modes[0].omega == 19.0


@pytest.mark.parametrize("modes_text", ["", "modes = []\n"])
def test_zero_modes_allowed(tmp_path: Path, modes_text: str) -> None:
    data = base_dict()
    del data["modes"]
    path = write(tmp_path, modes_text + to_toml(data))
    v = load_vehicle(path)
    assert v.modes == () and v.n_modes == 0


def test_zero_is_allowed_for_nonnegative(tmp_path: Path) -> None:
    data = base_dict()
    data.update(zeta_n=0.0, SR_rd=0.0, V=0.0, l_n=-0.1)
    data["modes"][0]["zeta"] = 0.0
    v = load_vehicle(write_dict(tmp_path, data))
    assert (v.zeta_n, v.SR_rd, v.aero["V"], v.modes[0].zeta) == (0, 0, 0, 0)


def test_error_is_value_error_and_pickles() -> None:
    err = VehicleError("f.toml", "modes[2].omega", "must be > 0, got -1.0")
    assert isinstance(err, ValueError)
    assert str(err) == "f.toml: modes[2].omega: must be > 0, got -1.0"
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err) and again.field == err.field


# --------------------------------------------------------------------------
# file-level errors


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.toml"
    err = load_error(path)
    assert_error(err, path, "<file>")
    assert "not found" in err.message


def test_directory_is_not_a_file(tmp_path: Path) -> None:
    err = load_error(tmp_path)
    assert_error(err, tmp_path, "<file>")


def test_toml_syntax_error_is_one_line(tmp_path: Path) -> None:
    path = write(tmp_path, 'name = "x"\nT = = 3\n')
    err = load_error(path)
    assert_error(err, path, "<toml>")
    try:
        tomllib.loads('name = "x"\nT = = 3\n')
    except tomllib.TOMLDecodeError as exc:
        assert " ".join(str(exc).split()) in err.message


@pytest.mark.parametrize(
    "content",
    [
        b'name = "\xff\xfe"\n',  # not UTF-8
        ("T = " + "1" * 5000 + "\n").encode(),  # beyond Python's int digit limit
        ("x = " + "[" * 3000 + "]" * 3000 + "\n").encode(),  # recursion
        b"[[modes]]\nomega = 1\n[modes]\n",  # table redefines array
    ],
    ids=["utf8", "long-int", "deep", "redefine"],
)
def test_unparsable_files(tmp_path: Path, content: bytes) -> None:
    path = write(tmp_path, content)
    assert_error(load_error(path), path, "<toml>")


def test_root_must_be_table() -> None:
    with pytest.raises(VehicleError) as info:
        vehicle_from_dict([1, 2], "list.toml")  # type: ignore[arg-type]
    assert_error(info.value, "list.toml", "<root>")


# --------------------------------------------------------------------------
# key errors


@pytest.mark.parametrize("key", REQUIRED_KEYS)
def test_missing_required_key(tmp_path: Path, key: str) -> None:
    data = base_dict()
    del data[key]
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, key)
    assert "missing" in err.message


@pytest.mark.parametrize("key", MODE_KEYS)
def test_missing_mode_key(tmp_path: Path, key: str) -> None:
    data = base_dict()
    del data["modes"][1][key]
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, f"modes[2].{key}")
    assert "missing" in err.message


@pytest.mark.parametrize(
    ("bad", "suggested"),
    [
        ("omega_m", "omega_n"),
        ("t", "T"),
        ("SR_RD", "SR_rd"),
        ("mode", "modes"),
        ("CNa_qs", "CNa_qS"),
        ("zeta", "zeta_n"),
        ("sources", "source"),
    ],
)
def test_unknown_top_key_suggests(tmp_path: Path, bad: str, suggested: str) -> None:
    data = base_dict()
    data[bad] = 1.0
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, bad)
    assert f"unknown key {bad!r}" in err.message
    assert f"did you mean {suggested!r}?" in err.message


def test_unknown_key_without_close_match_lists_keys(tmp_path: Path) -> None:
    data = base_dict()
    data["xyzzy"] = 1.0
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "xyzzy")
    assert "valid keys" in err.message and "omega_n" in err.message


def test_aero_table_is_rejected_with_hint(tmp_path: Path) -> None:
    path = write(tmp_path, to_toml(base_dict()) + "\n[aero]\nV = 938.0\n")
    err = load_error(path)
    assert_error(err, path, "aero")
    assert "top level" in err.message


def test_unknown_mode_key_suggests(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"][1]["omgea"] = 48.0
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "modes[2].omgea")
    assert "did you mean 'omega'?" in err.message


def test_unknown_key_before_missing_key(tmp_path: Path) -> None:
    """A misspelt required key is reported as unknown, with the right spelling."""
    data = base_dict()
    data["omega_N"] = data.pop("omega_n")
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "omega_N")
    assert "did you mean 'omega_n'?" in err.message


def test_quoted_key_with_newline_stays_one_line(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        to_toml(base_dict()).replace('name = "test"', 'name = "test"\n"a\\nb" = 1.0'),
    )
    err = load_error(path)
    assert err.field == "a\nb"
    assert "\n" not in str(err)


# --------------------------------------------------------------------------
# value errors

NOT_NUMBERS: list[Any] = [
    "1e3",
    "__import__('os')",
    "inf",
    "0x10",
    "",
    True,
    False,
    [1.52e6],
    [],
    {"value": 1.0},
]


@pytest.mark.parametrize("value", NOT_NUMBERS, ids=repr)
@pytest.mark.parametrize("key", ["T", "l_n", "SR_rd", "V", "g_cos_beta"])
def test_not_a_number(tmp_path: Path, key: str, value: Any) -> None:
    data = base_dict()
    data[key] = value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, key)
    assert "expected a number" in err.message


@pytest.mark.parametrize("value", ["1e3", "__import__('os')", True, [1.0]], ids=repr)
@pytest.mark.parametrize("key", MODE_KEYS)
def test_mode_value_not_a_number(tmp_path: Path, key: str, value: Any) -> None:
    data = base_dict()
    data["modes"][0][key] = value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, f"modes[1].{key}")
    assert "expected a number" in err.message


def test_strings_are_never_evaluated(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    data = base_dict()
    data["T"] = f"__import__('pathlib').Path({str(marker)!r}).touch() or 1.0"
    err = load_error(write_dict(tmp_path, data))
    assert err.field == "T"
    assert not marker.exists()


def test_toml_datetime_is_not_a_number(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        to_toml(base_dict()).replace("T = 1520000.0", "T = 1979-05-27T07:32:00Z"),
    )
    err = load_error(path)
    assert_error(err, path, "T")
    assert "expected a number" in err.message


@pytest.mark.parametrize("value", [math.inf, -math.inf, math.nan], ids=repr)
@pytest.mark.parametrize("key", ["T", "l_n", "zeta_n", "CNa_qS", "a_x"])
def test_non_finite(tmp_path: Path, key: str, value: float) -> None:
    data = base_dict()
    data[key] = value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, key)
    assert "finite" in err.message


@pytest.mark.parametrize("value", [math.inf, math.nan], ids=repr)
@pytest.mark.parametrize("key", MODE_KEYS)
def test_mode_non_finite(tmp_path: Path, key: str, value: float) -> None:
    data = base_dict()
    data["modes"][1][key] = value
    path = write_dict(tmp_path, data)
    assert_error(load_error(path), path, f"modes[2].{key}")


def test_huge_int_in_dict() -> None:
    data = base_dict()
    data["T"] = 10**400
    with pytest.raises(VehicleError) as info:
        vehicle_from_dict(data, "d")
    assert_error(info.value, "d", "T")


@pytest.mark.parametrize("value", [0.0, -1.0, 0, -1e-300])
@pytest.mark.parametrize("key", ["T", "m", "I", "m_n", "I_n", "omega_n", "l_g"])
def test_must_be_positive(tmp_path: Path, key: str, value: float) -> None:
    data = base_dict()
    data[key] = value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, key)
    assert "must be > 0" in err.message


@pytest.mark.parametrize("value", [0.0, -18.9])
def test_mode_omega_must_be_positive(tmp_path: Path, value: float) -> None:
    data = base_dict()
    data["modes"][1]["omega"] = value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "modes[2].omega")
    assert "must be > 0" in err.message


@pytest.mark.parametrize("key", ["zeta_n", "SR_rd", "V"])
def test_must_be_nonnegative(tmp_path: Path, key: str) -> None:
    data = base_dict()
    data[key] = -0.1
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, key)
    assert "must be >= 0" in err.message


def test_mode_zeta_must_be_nonnegative(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"][0]["zeta"] = -0.005
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "modes[1].zeta")
    assert "must be >= 0" in err.message


@pytest.mark.parametrize("name", ["", "   ", 3, True, ["x"]], ids=repr)
def test_name_must_be_nonempty_string(tmp_path: Path, name: Any) -> None:
    data = base_dict()
    data["name"] = name
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "name")
    assert "non-empty string" in err.message


def test_source_must_be_string(tmp_path: Path) -> None:
    data = base_dict()
    data["source"] = 42
    path = write_dict(tmp_path, data)
    assert_error(load_error(path), path, "source")


@pytest.mark.parametrize(
    "modes_text",
    ["modes = 3\n", 'modes = "none"\n', "[modes]\nomega = 18.9\n"],
    ids=["number", "string", "table"],
)
def test_modes_must_be_array_of_tables(tmp_path: Path, modes_text: str) -> None:
    data = base_dict()
    del data["modes"]
    path = write(tmp_path, to_toml(data) + modes_text)
    err = load_error(path)
    assert_error(err, path, "modes")
    assert "array of tables" in err.message


@pytest.mark.parametrize(
    ("modes_value", "field"),
    [
        ([1.0, 2.0], "modes[1]"),
        ([[18.9, 0.005]], "modes[1]"),
        (["omega = 18.9"], "modes[1]"),
        (None, "modes[2]"),  # a valid table then a number
    ],
    ids=["numbers", "array", "string", "mixed"],
)
def test_mode_entry_must_be_table(
    tmp_path: Path, modes_value: list[Any] | None, field: str
) -> None:
    data = base_dict()
    if modes_value is None:
        modes_value = [data["modes"][0], 5.0]
    data["modes"] = modes_value
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, field)
    assert "must be a table" in err.message


@pytest.mark.parametrize(
    ("mutate", "field"),
    [
        (lambda d: d.update(bogus=1.0, T=-1.0), "bogus"),
        (lambda d: d.update(T=-1.0, m=-1.0), "T"),
        (lambda d: (d.pop("m"), d.update(T=-1.0)), "m"),
        (lambda d: d.update(SR_rd=-1.0, V=-1.0), "SR_rd"),
        (lambda d: (d.update(V=-1.0), d["modes"][0].update(omega=-1.0)), "V"),
        (
            lambda d: (
                d["modes"][0].update(zeta=-1.0),
                d["modes"][1].update(omega=-1.0),
            ),
            "modes[1].zeta",
        ),
        (lambda d: d["modes"][0].update(omega=-1.0, lambda_ig="x"), "modes[1].omega"),
        (lambda d: d.update(name="", T="x"), "name"),
    ],
)
def test_first_problem_in_fixed_order(
    tmp_path: Path, mutate: Callable[[dict[str, Any]], Any], field: str
) -> None:
    data = base_dict()
    mutate(data)
    path = write_dict(tmp_path, data)
    assert_error(load_error(path), path, field)


# --------------------------------------------------------------------------
# warnings for degenerate but legal data


def load_warning(tmp_path: Path, data: dict[str, Any], match: str) -> VehicleWarning:
    path = write_dict(tmp_path, data)
    with pytest.warns(VehicleWarning, match=re.escape(match)) as record:
        v = load_vehicle(path)
    assert isinstance(v, Vehicle)
    hits = [w.message for w in record if match in str(w.message)]
    assert hits
    warning = hits[0]
    assert isinstance(warning, VehicleWarning)
    assert str(warning).startswith(f"{path}: ")
    assert warning.file == str(path)
    return warning


def test_no_tail_wags_dog_zero(tmp_path: Path) -> None:
    data = base_dict()
    data.update(l_n=0.5, I_n=250.0, m_n=500.0)  # I_n/m_n = 0.5
    data["modes"][1].update(phi_g=1.0, lambda_g=1.0)  # l_2 = 0.5 - 0.5 = 0
    w = load_warning(tmp_path, data, "no tail-wags-dog zero for mode 2")
    assert w.field == "modes[2]"


def test_no_tail_wags_dog_zero_within_tolerance(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"][0].update(phi_g=250.0 / 450.0, lambda_g=0.6)  # equal up to ulps
    w = load_warning(tmp_path, data, "no tail-wags-dog zero for mode 1")
    assert w.field == "modes[1]"


def test_not_sensed_by_integrating_gyro(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"][0]["lambda_ig"] = 0.0
    w = load_warning(tmp_path, data, "mode 1 not sensed by the integrating gyro")
    assert w.field == "modes[1].lambda_ig"


@pytest.mark.parametrize(
    "update",
    [
        {"omega": 1.0, "phi_g": 2.0, "lambda_g": 0.5},  # a_bar = 1 - 20.6 < 0
        None,  # a_bar == 0 exactly
    ],
    ids=["negative", "zero"],
)
def test_thrust_destabilizes_mode(
    tmp_path: Path, update: dict[str, float] | None
) -> None:
    data = base_dict()
    if update is None:
        data.update(T=100.0, m=100.0)  # T/m = 1
        update = {"omega": 2.0, "phi_g": 2.0, "lambda_g": 2.0}
    data["modes"][1].update(update)
    w = load_warning(tmp_path, data, "thrust destabilizes mode 2 (a_bar <= 0)")
    assert w.field == "modes[2]"


def test_nozzle_inertia_below_point_mass(tmp_path: Path) -> None:
    data = base_dict()
    data["I_n"] = 100.0  # < m_n l_n^2 = 162
    w = load_warning(tmp_path, data, "m_n*l_n**2")
    assert w.field == "I_n"


def test_equal_mode_frequencies(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"].append(dict(data["modes"][0], lambda_ig=-0.1))
    w = load_warning(tmp_path, data, "equal frequencies")
    assert w.field == "modes[3].omega"


def test_unordered_modes_are_legal(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"].reverse()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        v = load_vehicle(write_dict(tmp_path, data))
    assert [m.omega for m in v.modes] == [48.0, 18.9]


def test_valid_file_issues_no_warning(tmp_path: Path) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_vehicle(write_dict(tmp_path, base_dict()))


# --------------------------------------------------------------------------
# property-based round trip


def floats(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


POSITIVE = floats(1e-6, 1e9).filter(lambda x: x > 0)
NONNEGATIVE = floats(0.0, 1e3)
REAL = floats(-1e9, 1e9)
SIGN = {"positive": POSITIVE, "nonnegative": NONNEGATIVE, "real": REAL}


def _number(strategy: st.SearchStrategy[float]) -> st.SearchStrategy[float | int]:
    ints = strategy.map(int).filter(lambda i: strategy is REAL or i > 0)
    return st.one_of(strategy, ints) if strategy is not NONNEGATIVE else strategy


@st.composite
def vehicle_dicts(draw: st.DrawFn) -> dict[str, Any]:
    gl_booster = symbols.booster_glossary()
    data: dict[str, Any] = {
        "name": draw(st.text(min_size=1, max_size=20).filter(str.strip)),
    }
    if draw(st.booleans()):
        data["source"] = draw(st.text(max_size=40))
    for key in BOOSTER_KEYS:
        data[key] = draw(_number(SIGN[gl_booster[key].sign]))
    gl_aero = symbols.aero_glossary()
    for key in AERO_KEYS:
        if draw(st.booleans()):
            data[key] = draw(SIGN[gl_aero[key].sign])
    gl_mode = symbols.mode_glossary(1)
    n = draw(st.integers(0, 4))
    if n or draw(st.booleans()):
        data["modes"] = [
            {key: draw(SIGN[gl_mode[key].sign]) for key in MODE_KEYS} for _ in range(n)
        ]
    return data


def expected_values(data: dict[str, Any]) -> dict[str, float]:
    out = {key: float(data[key]) for key in BOOSTER_KEYS}
    out.update({key: float(data.get(key, 0.0)) for key in AERO_KEYS})
    for i, mode in enumerate(data.get("modes", []), start=1):
        out.update({f"{key}_{i}": float(mode[key]) for key in MODE_KEYS})
    return out


@settings(max_examples=200, suppress_health_check=[HealthCheck.too_slow])
@given(vehicle_dicts())
def test_random_valid_dicts_round_trip(data: dict[str, Any]) -> None:
    """Keys, types and signs valid: the vehicle round-trips (``domain=False``);
    with the numeric domain it is the same vehicle or one domain error."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        v = vehicle_from_dict(data, "random.toml", domain=False)
        assert v.values() == expected_values(data)
        assert v.n_modes == len(data.get("modes", []))
        assert v.name == data["name"]
        assert v.source == data.get("source", "")
        assert v.path == "random.toml"
        assert vehicle_from_dict(v.to_dict(), "random.toml", domain=False) == v
        # and through TOML text
        parsed = tomllib.loads(to_toml(data))
        assert vehicle_from_dict(parsed, "random.toml", domain=False) == v
        try:
            assert vehicle_from_dict(data, "random.toml") == v
        except VehicleError as err:
            assert "outside the numeric domain" in err.message
            assert err.field.split(".")[-1] in set(BOOSTER_KEYS) | set(
                AERO_KEYS) | set(MODE_KEYS)
            assert len(str(err).splitlines()) == 1


@settings(max_examples=100)
@given(
    vehicle_dicts(),
    st.sampled_from(list(BOOSTER_KEYS) + list(AERO_KEYS)),
    st.sampled_from(["1e3", "__import__('os')", True, [1.0], {"a": 1.0}]),
)
def test_random_non_numbers_rejected(data: dict[str, Any], key: str, bad: Any) -> None:
    data[key] = bad
    with pytest.raises(VehicleError) as info:
        vehicle_from_dict(data, "random.toml")
    assert info.value.field == key
    assert "expected a number" in info.value.message


def test_mode_dataclass() -> None:
    mode = Mode(18.9, 0.005, 1.8, 0.22, -0.15, -0.15)
    assert mode.values(2) == {
        "omega_2": 18.9,
        "zeta_2": 0.005,
        "phi_g_2": 1.8,
        "lambda_g_2": 0.22,
        "lambda_rg_2": -0.15,
        "lambda_ig_2": -0.15,
    }
    with pytest.raises(AttributeError):
        mode.omega = 1.0  # type: ignore[misc]


# --------------------------------------------------------------------------
# byte-order mark, control characters, the numeric domain at load


def test_utf8_bom_is_ignored(tmp_path: Path) -> None:
    text = to_toml(base_dict())
    plain = load_vehicle(write(tmp_path, text, "plain.toml"))
    bom = load_vehicle(write(tmp_path, b"\xef\xbb\xbf" + text.encode(), "bom.toml"))
    assert bom.values() == plain.values() and bom.name == plain.name
    # a BOM before a syntax error: still the TOML error, not "at line 1, column 1"
    path = write(tmp_path, b"\xef\xbb\xbfname = 'x'\nT = [\n", "bad.toml")
    err = load_error(path)
    assert_error(err, path, "<toml>")
    assert "line 1, column 1" not in err.message


def test_only_one_bom_is_ignored(tmp_path: Path) -> None:
    path = write(tmp_path, b"\xef\xbb\xbf\xef\xbb\xbf" + to_toml(base_dict()).encode())
    assert_error(load_error(path), path, "<toml>")


@pytest.mark.parametrize("char", ["\x1b", "\x07", "\x00", "\x7f", "\x9b", "\u202e",
                                  "\n", "\u2028"])
def test_control_characters_in_names_load_and_stay_in_the_data(
        tmp_path: Path, char: str) -> None:
    """Control characters in name/source are legal data (escaped for display,
    not refused): the vehicle keeps them; messages escape them."""
    data = base_dict()
    data["name"] = f"bad{char}name"
    data["source"] = f"line one{char}line two"
    v = load_vehicle(write_dict(tmp_path, data))
    assert v.name == data["name"] and v.source == data["source"]
    err = VehicleError(f"dir{char}/v.toml", "T", f"x{char}y")
    text = str(err)
    assert len(text.splitlines()) == 1 and char not in text
    assert text.isprintable()


def test_domain_error_is_one_line_naming_the_field(tmp_path: Path) -> None:
    data = base_dict()
    data["modes"][1]["zeta"] = 1e5  # zeta <= 1e4
    path = write_dict(tmp_path, data)
    err = load_error(path)
    assert_error(err, path, "modes[2].zeta")
    assert "outside the numeric domain" in err.message and "1e+04" in err.message


def test_domain_can_be_skipped_explicitly() -> None:
    data = base_dict()
    data["T"] = 1e300
    with pytest.raises(VehicleError, match="numeric domain"):
        vehicle_from_dict(data, "x.toml")
    assert vehicle_from_dict(data, "x.toml", domain=False).T == 1e300


def test_warnings_carry_their_case(tmp_path: Path) -> None:
    data = base_dict()
    data.update(T=100.0, m=100.0)
    data["modes"][1].update(omega=2.0, phi_g=2.0, lambda_g=2.0)  # a_bar_2 = 0
    data["modes"][0]["lambda_ig"] = 0.0
    with pytest.warns(VehicleWarning) as record:
        load_vehicle(write_dict(tmp_path, data))
    cases = {(w.message.field, w.message.code) for w in record
             if isinstance(w.message, VehicleWarning)}
    assert ("modes[2]", "no-static-gain") in cases
    assert ("modes[1].lambda_ig", "not-sensed-integrating") in cases
    assert all(code in vehicle.DEGENERATE_CASES for _, code in cases)


def test_rigid_body_degenerate_cases_warn(tmp_path: Path) -> None:
    data = base_dict()
    data.update(I_n=256.0, m_n=512.0, l_g=8.0, l_n=-0.0625)  # I_E = 0
    w = load_warning(tmp_path, data, "no rigid-body tail-wags-dog zero")
    assert w.field == "l_n" and w.code == "no-rigid-tail-wags-dog-zero"
    data = base_dict()
    data.update(m=4500.0, l_g=1.0, m_n=450.0, l_n=-10.0, I=3.28e4, I_n=4.5e4)
    w = load_warning(tmp_path, data, "no rigid-body moment")
    assert w.field == "l_n" and w.code == "no-rigid-moment"
