"""Profile cells read as strictly as vehicle numbers (issue 19).

A TOML profile's cell is a TOML number (a string is refused, as in a vehicle
file); a CSV cell is a decimal number (no ``_`` separators, no hexadecimal);
a gain schedule's ``S_oc`` is non-zero, as in a controller file.
"""

from __future__ import annotations

import pytest

from booster_sym.inputs.profile import ProfileError, find_profile, load_profile


def _greensite_csv() -> tuple[list[str], list[str]]:
    from booster_sym._base.shipped import shipped_bytes

    _, raw = shipped_bytes("profiles", "greensite", (".csv",))
    lines = raw.decode("utf-8").splitlines()
    head = [x for x in lines if x.startswith("#")]
    body = [x for x in lines if not x.startswith("#")]
    return head, body


def _write_csv(tmp_path, body):
    path = tmp_path / "p.csv"
    path.write_text("\n".join(body) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("cell", ["6e-1_0", "0x10", "1_000", "1e", "--1"])
def test_csv_cells_follow_one_grammar(tmp_path, cell) -> None:
    _, body = _greensite_csv()
    names = body[0].split(",")
    row = body[1].split(",")
    row[names.index("m")] = cell
    path = _write_csv(tmp_path, [body[0], ",".join(row), *body[2:4]])
    with pytest.raises(ProfileError, match=r"row 1.*: m: expected a number"):
        load_profile(path)


def test_csv_nan_is_not_finite(tmp_path) -> None:
    _, body = _greensite_csv()
    names = body[0].split(",")
    row = body[1].split(",")
    row[names.index("m")] = "nan"
    path = _write_csv(tmp_path, [body[0], ",".join(row), *body[2:4]])
    with pytest.raises(ProfileError, match="must be finite"):
        load_profile(path)


def test_a_zero_S_oc_is_refused(tmp_path) -> None:
    _, body = _greensite_csv()
    names = body[0].split(",")
    row = body[2].split(",")
    row[names.index("S_oc")] = "0"
    path = _write_csv(tmp_path, [body[0], body[1], ",".join(row), body[3]])
    with pytest.raises(ProfileError, match=r"row 2.*: S_oc: must be non-zero"):
        load_profile(path)


def test_toml_cells_are_numbers_not_strings(tmp_path) -> None:
    import tomli_w

    p = find_profile("greensite")
    rows = []
    for k, t in enumerate(p.times[:3]):
        row = {"t": float(t)}
        row.update({key: float(a[k]) for key, a in p.columns.items()})
        rows.append(row)
    good = tmp_path / "good.toml"
    good.write_text(tomli_w.dumps({"rows": rows}), encoding="utf-8")
    assert load_profile(good).times[0] == p.times[0]
    rows[1]["m"] = str(rows[1]["m"])
    bad = tmp_path / "bad.toml"
    bad.write_text(tomli_w.dumps({"rows": rows}), encoding="utf-8")
    with pytest.raises(ProfileError, match="row 2: m: expected a number, got "
                                           "string .*without quotes"):
        load_profile(bad)
