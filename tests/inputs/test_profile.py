"""Flight profiles: the shipped Greensite profile, interpolation, validation."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

from booster_sym.inputs.greensite import greensite_vehicle, load_autopilot
from booster_sym.inputs.profile import (
    Profile,
    ProfileError,
    find_profile,
    greensite_profile_text,
    load_profile,
)
from booster_sym.inputs.vehicle import VehicleError

SHIPPED = Path(__file__).resolve().parents[2] / "booster_sym" / "data" / \
    "profiles" / "greensite.csv"


@pytest.fixture(scope="module")
def greensite() -> Profile:
    return find_profile("greensite")


def _csv(profile: Profile, times, change=None) -> str:
    """A CSV of ``profile`` at ``times``; ``change``: {(row, col): text}."""
    keys = list(profile.columns)
    lines = ["# name = test", "t," + ",".join(keys)]
    for r, t in enumerate(times, start=1):
        v = profile.at(t)
        cells = [repr(float(t))] + [repr(v[k]) for k in keys]
        for (row, col), text in (change or {}).items():
            if row == r:
                cells[(["t"] + keys).index(col)] = text
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


def test_shipped_file_is_regenerated_from_greensite() -> None:
    assert SHIPPED.read_text(encoding="utf-8") == greensite_profile_text()


def test_greensite_rows_are_greensites_vehicle(greensite) -> None:
    assert greensite.n_modes == 1 and greensite.scheduled
    assert greensite.times[0] == 0 and greensite.times[-1] == 150
    ap = load_autopilot()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for t in (0.0, 40.0, 72.0, 150.0):
            want = greensite_vehicle(t).values()
            got = greensite.at(t)
            assert all(got[k] == want[k] for k in want)
            assert got["S_oc"] == -float(np.interp(t, ap["t"], ap["K_theta"]))
            assert got["SR_rd"] == pytest.approx(
                np.interp(t, ap["t"], ap["K_theta_dot"])
                / np.interp(t, ap["t"], ap["K_theta"]), rel=1e-15)
    assert "Greensite" in greensite.source


def test_interpolation_exact_at_rows_linear_between(greensite) -> None:
    t = greensite.times
    for k in (0, 17, 149):
        row = greensite.at(float(t[k]))
        for key, col in greensite.columns.items():
            assert row[key] == col[k]
    for k, frac in ((3, 0.5), (80, 0.25)):
        x = t[k] + frac * (t[k + 1] - t[k])
        got = greensite.at(float(x))
        for key, col in greensite.columns.items():
            assert got[key] == pytest.approx((1 - frac) * col[k] + frac * col[k + 1],
                                             rel=1e-13, abs=1e-300)
    times = np.array([0.0, 2.5, 77.75, 150.0])
    arrays = greensite.values_at(times)
    for j, x in enumerate(times):
        one = greensite.at(float(x))
        assert all(arrays[key][j] == one[key] for key in one)
    with pytest.raises(ValueError, match="outside the profile"):
        greensite.at(150.5)


def test_toml_profile_is_the_csv_profile(tmp_path, greensite) -> None:
    import tomli_w

    rows = [{"t": float(t), **greensite.at(float(t))} for t in (0.0, 10.0, 20.0)]
    path = tmp_path / "p.toml"
    path.write_text(tomli_w.dumps({"name": "p", "rows": rows}), encoding="utf-8")
    p = load_profile(path)
    csv_path = tmp_path / "p.csv"
    csv_path.write_text(_csv(greensite, (0.0, 10.0, 20.0)), encoding="utf-8")
    q = load_profile(csv_path)
    assert p.name == "p" and q.name == "test"
    assert np.array_equal(p.times, q.times)
    assert all(np.array_equal(p.columns[k], q.columns[k]) for k in q.columns)


BAD = [
    ({(3, "omega_1"): "-1.0"}, None, "row 3 (t = 40): omega_1", "must be > 0"),
    ({(2, "t"): "0.0"}, None, "row 2 (t = 0): t", "strictly increasing"),
    ({(2, "m"): ""}, None, "row 2 (t = 20): m", "missing value"),
    ({(1, "T"): "abc"}, None, "row 1 (t = 0): T", "expected a number"),
    ({(1, "T"): "inf"}, None, "row 1 (t = 0): T", "must be finite"),
    ({(3, "zeta_n"): "-0.1"}, None, "row 3 (t = 40): zeta_n", "must be >= 0"),
    ({(2, "m"): "1e30"}, None, "row 2 (t = 20): m", "numeric domain"),
    (None, ("omega_1", "omegaa_1"), "omegaa_1", "unknown column"),
    (None, ("lambda_ig_1", "lambda_ig_2"), "lambda_ig_1", "missing column"),
    (None, ("T", "TT"), "TT", "unknown column"),
    (None, ("t", "time"), "t", "first column must be 't'"),
]


@pytest.mark.parametrize("change, rename, field, message", BAD)
def test_bad_profile_names_file_and_field(tmp_path, greensite, change, rename,
                                          field, message) -> None:
    text = _csv(greensite, (0.0, 20.0, 40.0), change)
    if rename:
        head = text.splitlines()[1].split(",")
        head = [rename[1] if h == rename[0] else h for h in head]
        lines = text.splitlines()
        lines[1] = ",".join(head)
        text = "\n".join(lines) + "\n"
    path = tmp_path / "bad.csv"
    path.write_text(text, encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(ProfileError) as info:
            load_profile(path)
    err = info.value
    assert isinstance(err, VehicleError)
    line = str(err)
    assert "\n" not in line
    assert line.startswith(f"{path}: {field}: "), line
    assert message in line


def test_missing_file_and_unknown_name(tmp_path) -> None:
    with pytest.raises(ProfileError, match="<file>: file not found"):
        load_profile(tmp_path / "nope.csv")
    with pytest.raises(ProfileError, match="built-in profiles: greensite"):
        find_profile("nosuch")
