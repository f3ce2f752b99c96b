"""The hostile-input suite (issue 9): every command on every file of
``tests/data/hostile/``, which either all answer or all refuse.

Each file says what it tests and what must happen in ``# key = value`` comment
lines at its top (TOML values; a file that cannot carry them, the empty file,
has its entry in ``tests/data/hostile/_manifest.toml``):

``what``
    The case.
``expect``
    ``"ok"``: every command exits 0, strict JSON wherever JSON is written, only
    warnings on stderr (each once), no raw control character on the terminal;
    ``"refused:FIELD"``: every command exits 2 with exactly one stderr line
    naming the file and ``FIELD``, prints nothing and writes nothing.
``warns`` (optional)
    Fields that ``analyze`` must name in a warning (``"modes[1]"``, ``"l_n"``).
``locus`` (optional)
    The one command allowed another outcome, and which (``"refused:modes"``:
    a rigid booster has no locus step to plot).
``slow``, ``commands`` (optional)
    A large file (marked ``slow``), run through the listed commands only.
``known_bug`` (optional)
    A defect outside the files this suite may fix, with where it lives: a
    command that fails with exit 1 ("the float64 route failed") where the
    text says "exit 1", or float zeros that disagree with the mpmath route's,
    are an expected failure (``xfail``) naming it; whatever answers must still
    answer correctly.

Commands are run in-process through :func:`booster_sym.cli.app.main`; an
``argparse`` ``SystemExit`` counts as its exit code and no other exception may
escape.
"""

from __future__ import annotations

import copy
import io
import math
import random
import sys
import tomllib
import warnings
from fractions import Fraction
from pathlib import Path
from typing import Any

import mpmath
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
    match_roots,
    n_modes_of,
    one_mode_truth,
    strict_loads,
    write,
)
from helpers import STRICT_CASES as CASES
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reference_zeros import reference_zeros

from booster_sym._base.text import is_control
from booster_sym.cli.app import main
from booster_sym.export import load_export
from booster_sym.inputs.vehicle import (
    VehicleError,
    VehicleWarning,
    load_vehicle,
    vehicle_from_dict,
)
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.roots import zeros, zeros_mpmath

HOSTILE_DIR = Path(__file__).resolve().parents[1] / "data" / "hostile"
MANIFEST = HOSTILE_DIR / "_manifest.toml"
FILES = sorted(p for p in HOSTILE_DIR.glob("*.toml") if not p.name.startswith("_"))
SPECIAL_FIELDS = {"<toml>", "<file>", "<root>", "name", "source", "modes"}
KEYS = {"what", "expect", "warns", "locus", "slow", "commands", "known_bug"}


def manifest(path: Path) -> dict[str, Any]:
    """The expectation of one hostile file (its header, or ``_manifest.toml``)."""
    raw = path.read_bytes().removeprefix(b"\xef\xbb\xbf")
    lines = []
    for line in raw.splitlines():
        if not line.startswith(b"#"):
            break
        text = line[1:].decode("utf-8").strip()
        if " = " in text and text.split(" = ", 1)[0] in KEYS:
            lines.append(text)
    if lines:
        return tomllib.loads("\n".join(lines))
    return tomllib.loads(MANIFEST.read_text(encoding="utf-8"))[path.name]


def run_cli(argv: list[Any], capsys) -> tuple[int, str, str]:
    """``main(argv)``: (exit code, stdout, stderr); SystemExit is an exit code."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 2
    out = capsys.readouterr()
    return code, out.out, out.err


def raw_controls(text: str) -> set[str]:
    """Control characters a terminal would receive raw (newline excepted)."""
    return {repr(ch) for ch in text if ch != "\n" and is_control(ch, breaks=True)}


def n_modes(path: Path) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        return load_vehicle(path).n_modes


# --------------------------------------------------------------------------
# the manifest itself


def test_manifest_is_complete() -> None:
    """Every file has an expectation (exactly one source), and the suite is
    broad: many refusals and answers, the limit and beyond."""
    listed = set(tomllib.loads(MANIFEST.read_text(encoding="utf-8")))
    assert listed <= {p.name for p in FILES}
    expects = []
    for path in FILES:
        m = manifest(path)
        assert set(m) <= KEYS and "what" in m and "expect" in m, path.name
        assert (path.name in listed) == (path.read_bytes().strip() == b""), path.name
        expect = m["expect"]
        assert expect == "ok" or expect.startswith("refused:"), path.name
        if expect != "ok":  # a field of the glossary, or an unknown key written
            field = expect.split(":", 1)[1]
            key = field.split(".")[-1].split("[")[0]
            assert (field in SPECIAL_FIELDS or key in BOOSTER + AERO + MODE + ("modes",)
                    or key.encode() in path.read_bytes()), path.name
        expects.append(expect)
    assert len(FILES) >= 150
    assert expects.count("ok") >= 60 and len(expects) - expects.count("ok") >= 60


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_loading_agrees_with_the_manifest(path: Path) -> None:
    """The validation's own verdict (field and all) is the file's expectation."""
    expect = manifest(path)["expect"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        if expect == "ok":
            load_vehicle(path)
            return
        with pytest.raises(VehicleError) as info:
            load_vehicle(path)
    assert f"refused:{info.value.field}" == expect
    assert info.value.file == str(path)
    assert len(str(info.value).splitlines()) == 1


# --------------------------------------------------------------------------
# every command on every file


def _cases() -> list:
    out = []
    for path in FILES:
        m = manifest(path)
        commands = m.get("commands", list(COMMANDS))
        marks = [pytest.mark.slow] if m.get("slow") else []
        for name in commands:
            out.append(pytest.param(path, name, marks=marks, id=f"{path.name}-{name}"))
    return out


def _check_answer(path: Path, name: str, argv: list[str], out: str, err: str,
                  out_dir: Path, m: dict) -> None:
    """An answer: strict JSON, files that read back, warnings only, once each."""
    lines = err.strip().splitlines()
    assert all(line.startswith("booster-sym: warning: ") for line in lines), err
    assert len(lines) == len(set(lines)), err  # every warning once
    assert not raw_controls(out) and not raw_controls(err)
    if "--json" in argv:
        doc = strict_loads(out)
        assert isinstance(doc.get("warnings", []), list)
    if name in ("analyze", "analyze-json"):
        for field in m.get("warns", []):
            assert any(f": {field}: " in line for line in lines), (field, err)
    if name.startswith("export"):
        target = next(out_dir.iterdir())
        if name == "export-json":
            doc = strict_loads(target.read_text(encoding="utf-8"))
            assert isinstance(doc["warnings"], list)
        data = load_export(target)  # json, mat and the module's DATA literal
        assert "RF_delta_c2" in data.models
        for zpk in data.models.values():
            assert math.isfinite(zpk.gain)
            assert np.all(np.isfinite(np.asarray(zpk.zeros + zpk.poles, complex)))
        if name == "export-control":
            compile(target.read_text(encoding="utf-8"), str(target), "exec")
    if name == "report":
        html = (out_dir / "report" / "report.html").read_text(encoding="utf-8")
        assert html.lstrip().lower().startswith("<!doctype html")
        assert not raw_controls(html.replace("\r", "").replace("\t", ""))
    if name == "locus":
        pngs = sorted((out_dir / "locus").glob("*.png"))
        assert len(pngs) == n_modes(path) and all(p.stat().st_size for p in pngs)


@pytest.mark.parametrize("path,name", _cases())
def test_every_command_answers_or_refuses(tmp_path, capsys, path: Path,
                                          name: str) -> None:
    m = manifest(path)
    expect = m.get(name, m["expect"])
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    argv = [a.format(f=path, d=out_dir) for a in COMMANDS[name]]
    code, out, err = run_cli(argv, capsys)
    assert "Traceback" not in err
    if code == 1 and "exit 1" in m.get("known_bug", ""):  # said once, cleanly
        last = err.strip().splitlines()[-1]
        assert last.startswith(f"booster-sym: error: {path}: the float64 route "
                               "failed ("), err
        assert out == "" and list(out_dir.iterdir()) == []
        pytest.xfail(m["known_bug"])
    if expect == "ok":
        assert code == 0, err
        _check_answer(path, name, argv, out, err, out_dir, m)
    else:
        if name in m:  # refused after loading: the load's warnings come first
            err = "".join(line for line in err.splitlines(keepends=True)
                          if not line.startswith("booster-sym: warning: "))
        assert_refused(code, out, err, path, expect.split(":", 1)[1])
        assert list(out_dir.iterdir()) == []  # nothing written


# --------------------------------------------------------------------------
# --precision (the mpmath route) at the exact boundaries


DEGENERATE = [p for p in FILES if manifest(p)["expect"] == "ok"
              and not p.name.startswith("domain_") and not manifest(p).get("slow")]


@pytest.mark.parametrize("path", DEGENERATE, ids=[p.name for p in DEGENERATE])
def test_precision_answers_at_every_boundary(capsys, path: Path) -> None:
    """analyze --precision answers where the float route does (a_bar = 0,
    S_theta = 0, l_i = 0, I_E = 0, not sensed, coincident modes ...), the same
    zeros within the two routes' error bounds, the same warnings; where the
    float route finds no zero set ((RF)_b = 0: zeros null), --precision
    refuses it on one line, for the same reason."""
    bug = manifest(path).get("known_bug")
    code, out, err = run_cli(["analyze", path, "--json"], capsys)
    if code == 1 and bug and "exit 1" in bug:
        pytest.xfail(bug)
    assert code == 0, err
    ref = strict_loads(out)
    code, out, err2 = run_cli(["analyze", path, "--json", "--precision", "30"],
                              capsys)
    if ref["zeros"] is None:
        assert ref["zeros_error_bound"] is None and ref["zeros_at_infinity"] is None
        assert "vanishes identically" in err
        last = err2.strip().splitlines()[-1]
        assert code == 2 and out == "", err2
        assert last.startswith("booster-sym: error: --precision: ") and (
            "vanishes identically" in last), err2
        return
    assert code == 0, err2
    doc = strict_loads(out)
    assert doc["zeros_method"] == "mpmath-polyroots-30"
    assert doc["warnings"] == ref["warnings"] and err2 == err
    zf = [complex(*z) for z in ref["zeros"]]
    zm = [complex(*z) for z in doc["zeros"]]
    if bug and len(zf) != len(zm):
        pytest.xfail(bug)
    bf = dict(zip(zf, ref["zeros_error_bound"], strict=True))
    bm = dict(zip(zm, doc["zeros_error_bound"], strict=True))
    apart = [(z, y) for z, y in match_roots(zm, zf)
             if abs(z - y) > bm[z] + bf[y] + 1e-12 * abs(y)]
    if bug and apart:
        pytest.xfail(bug)
    assert apart == []
    assert doc["zeros_at_infinity"] == ref["zeros_at_infinity"]


@pytest.mark.parametrize("name", list(CASES))
def test_zeros_mpmath_at_the_boundaries_is_the_closed_form(name: str) -> None:
    """The API (BoosterModel and value dict): no ZeroDivisionError at a_bar = 0,
    S_theta = 0, l_i = 0, I_E = 0; the 60-digit closed form of one mode."""
    data = CASES[name][0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        v = vehicle_from_dict(data, "c.toml")
        model = BoosterModel(v)
        zs = model.zeros_mpmath(40)
        again = zeros_mpmath(v.values(), 40)
    truth = one_mode_truth(data)["zeros"]
    assert np.array_equal(zs.values, again.values)
    for z, t in match_roots(list(zs.values), truth):
        assert abs(z - t) <= zs.error_bounds[list(zs.values).index(z)] + 1e-300
        assert abs(z - t) <= 1e-14 * max(abs(t), 1.0)
    assert np.all(np.isfinite(zs.residuals)) and zs.residuals.max() <= 1e-30


def test_zeros_mpmath_keeps_the_pair_of_a_mode_not_sensed() -> None:
    """A mode nothing senses leaves its pole pair a zero of the numerator;
    Newton on the sum form N/prod d once walked it to another root."""
    data = CASES["not-sensed"][0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = BoosterModel(vehicle_from_dict(data, "n.toml"))
    pair = one_mode_truth(data)["mode_poles"]
    zs = model.zeros_mpmath(30).values
    for p in pair:
        assert np.min(np.abs(zs - p)) <= 1e-13 * abs(p)
    assert len(set(np.round(zs, 8))) == len(zs)  # no root found twice


def test_zeros_mpmath_exact_origin_and_identically_zero() -> None:
    """S_theta = 0: the double zero at the origin is exact (bound 0); S_theta =
    I_E = 0 with nothing sensed: (RF)_b = 0, every p a zero, said so."""
    data = CASES["S_theta=0"][0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        v = vehicle_from_dict(data, "s.toml")
    zs = BoosterModel(v).zeros_mpmath(30)
    origin = zs.values == 0
    assert origin.sum() == 2 and np.all(zs.error_bounds[origin] == 0)
    values = v.values()
    values.update(l_n=-values["l_g"] * values["m"] / values["m_n"],
                  lambda_rg_1=0.0, lambda_ig_1=0.0)
    values["I_n"] = -values["m_n"] * values["l_n"] * values["l_g"]
    with pytest.raises(ArithmeticError, match="vanishes identically"):
        zeros_mpmath(values, 30)


@pytest.mark.parametrize("seed", [1008, 1013, 1044, 1048, 1049])
def test_zeros_mpmath_in_the_corners_of_the_box(seed: int) -> None:
    """Vehicles with several ratios at their extremes (test_domain.box_vehicle):
    at 16 digits as at 30, every zero of the 60-digit reference, within its
    bound (a leading coefficient is dropped only where it vanishes to working
    precision against its own rounding scale, not against the largest)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        values = vehicle_from_dict(box_vehicle(random.Random(seed)), "b.toml").values()
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    for dps in (16, 30):
        zs = zeros_mpmath(values, dps)
        assert len(zs.values) == len(ref)
        assert zs.infinite == 2 * n_modes_of(values) + 3 - len(ref)
        for z, r in match_roots(list(zs.values), ref):
            assert abs(z - r) <= zs.error_bounds[list(zs.values).index(z)], (dps, z, r)


@pytest.mark.parametrize("name", ["sensed_tiny.toml", "tiny_1e-300_all.toml",
                                  "tiny_smallest_normal_all.toml"])
def test_zeros_mpmath_with_tiny_numbers_is_the_reference(name: str) -> None:
    """Fields without a lower bound at 1e-100 .. 2.2e-308: the mpmath route
    and the float route keep every finite zero of the 60-digit reference
    (the float route once lost the rigid-body pair +-j omega_z0 of
    sensed_tiny.toml to infinity, unflagged: its scaling spread the 1e-100
    coupling over a cycle of the Rosenbrock matrix)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        values = load_vehicle(HOSTILE_DIR / name).values()
    ref = [complex(z) for z in reference_zeros(values, dps=60)]
    for zs in (zeros_mpmath(values, 30), zeros(values)):
        assert len(zs.values) == len(ref) == 5 and zs.infinite == 0, zs.method
        for z, r in match_roots(list(zs.values), ref):
            assert abs(z - r) <= zs.error_bounds[list(zs.values).index(z)], (z, r)


def test_zeros_mpmath_bounds_a_multiple_zero() -> None:
    """Five identical modes: the mode pair is a 4-fold zero, split by rounding
    into a cluster of radius ~ 10^(-dps/4), where N' ~ 0: at 20 digits the
    first-order bound grew beyond |z| and snapped 8 zeros onto the origin.
    The cluster is bounded by its Taylor coefficients instead, and holds."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", VehicleWarning)
        v = load_vehicle(HOSTILE_DIR / "modes_five_identical.toml")
    model = BoosterModel(v)
    pair = model.poles()[2:4]
    zs = model.zeros_mpmath(20)
    assert not np.any(zs.values == 0)
    near = [(z, b) for z, b in zip(zs.values, zs.error_bounds, strict=True)
            if np.min(np.abs(z - pair)) < 1.0]
    assert len(near) == 8
    for z, b in near:
        assert np.min(np.abs(z - pair)) <= b < 1e-3


def test_zeros_mpmath_refuses_a_batch() -> None:
    v = vehicle_from_dict(copy.deepcopy(EXAMPLE), "b.toml").values()
    batch = BoosterModel.from_arrays({k: np.full(2, x) for k, x in v.items()}, 3)
    with pytest.raises(ValueError, match="one vehicle"):
        zeros_mpmath(batch, 20)


# --------------------------------------------------------------------------
# derive and latex take no vehicle: their own argument edges


@pytest.mark.parametrize("command", ["derive", "latex"])
def test_help(capsys, command: str) -> None:
    code, out, err = run_cli([command, "--help"], capsys)
    assert code == 0 and err == ""
    assert out.startswith(f"usage: booster-sym {command}") and "--modes N" in out


MODES_EDGES = [
    # (value, outcome): "ok", "range" (our one-line refusal) or "argparse"
    ("0", "ok"), ("-1", "range"), ("-60", "range"), ("61", "range"),
    ("1000000000000000000000000", "range"), ("1.5", "argparse"), ("x", "argparse"),
    ("", "argparse"), ("1e1", "argparse"), ("0x10", "argparse"),
    ("nan", "argparse"), (None, "argparse"),
]


@pytest.mark.parametrize("command", ["derive", "latex"])
@pytest.mark.parametrize("value,outcome", MODES_EDGES,
                         ids=[f"{v!r}-{o}" for v, o in MODES_EDGES])
def test_modes_argument_edges(tmp_path, capsys, command: str, value: str | None,
                              outcome: str) -> None:
    out_dir = tmp_path / "latex"
    argv = [command, "--modes"] + ([] if value is None else [value])
    argv += ["--out", out_dir, "--no-pdf"] if command == "latex" else ["--json"]
    code, out, err = run_cli(argv, capsys)
    assert "Traceback" not in err
    if outcome == "ok":
        assert code == 0, err
        if command == "derive":
            assert strict_loads(out)["modes"] == 0
        else:
            assert [p.name for p in out_dir.iterdir()] == ["booster_sym_n0.tex"]
        return
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    if outcome == "range":
        assert lines == ["booster-sym: error: --modes: must be between 0 and 60"]
    else:  # argparse: usage, then one error line naming the option
        assert lines[-1].startswith(f"booster-sym {command}: error: argument "
                                    "--modes"), err
    assert not out_dir.exists()  # nothing written


@pytest.mark.parametrize("value", ["15", "1001", "-3", "x", "1e3"])
def test_precision_argument_edges(capsys, value: str) -> None:
    code, out, err = run_cli(["analyze", "--json", "--precision", value], capsys)
    assert code == 2 and out == "" and "--precision" in err.strip().splitlines()[-1]


# --------------------------------------------------------------------------
# output paths and terminals


OUT_COMMANDS = {
    "export": ["export", "{f}", "--format", "json", "--out", "{o}"],
    "report": ["report", "{f}", "--no-pdf", "--out", "{o}"],
    "locus": ["locus", "{f}", "--out", "{o}"],
    "latex": ["latex", "--modes", "0", "--no-pdf", "--out", "{o}"],
    "compare": ["compare", "{f}", "--plot", "{o}"],
}


@pytest.mark.parametrize("bad", ["", "x\0y.png"], ids=["empty", "nul"])
@pytest.mark.parametrize("command", list(OUT_COMMANDS))
def test_impossible_output_paths_are_refused(tmp_path, capsys, monkeypatch,
                                             command: str, bad: str) -> None:
    """An empty output path (once: the current directory) or one with a NUL
    byte (once: ValueError from open) is one line naming the option, exit 2."""
    monkeypatch.chdir(tmp_path)
    vehicle = HOSTILE_DIR / "one_mode.toml"
    argv = [a.format(f=vehicle, o=bad) for a in OUT_COMMANDS[command]]
    code, out, err = run_cli(argv, capsys)
    option = "--plot" if command == "compare" else "--out"
    assert code == 2 and out == ""
    assert err.strip().splitlines() == [err.strip()]
    assert err.startswith(f"booster-sym: error: {option}: ") and "\0" not in err
    assert list(tmp_path.iterdir()) == []


def test_control_characters_in_an_output_path_are_escaped(tmp_path, capsys) -> None:
    target = tmp_path / "a\x1b[31m\nb.json"
    code, out, err = run_cli(["export", HOSTILE_DIR / "one_mode.toml", "--format",
                              "json", "--out", target], capsys)
    assert code == 0 and target.exists()
    assert out.strip().splitlines() == [str(target).replace("\x1b", "\\x1b")
                                        .replace("\n", "\\n")]
    code, out, err = run_cli(["export", HOSTILE_DIR / "one_mode.toml", "--format",
                              "json", "--out", tmp_path / "no\x07dir" / "e.json"],
                             capsys)
    assert code == 2 and "\\x07" in err and not raw_controls(err)


def _stream(encoding: str) -> io.TextIOWrapper:
    return io.TextIOWrapper(io.BytesIO(), encoding=encoding, errors="strict")


def test_unencodable_names_and_paths_do_not_crash(tmp_path, monkeypatch) -> None:
    """A Cyrillic name on an ASCII terminal, an undecodable byte of a path
    (argv's surrogate escape) on a strict UTF-8 one: escaped, exit 0."""
    for encoding, argv, shown in (
            ("ascii", ["analyze", HOSTILE_DIR / "name_cyrillic.toml"],
             "\\u0420\\u0430\\u043a"),  # Рак...
            ("ascii", ["locus", HOSTILE_DIR / "one_mode.toml", "--out",
                       tmp_path / "локус"], "\\u043b\\u043e\\u043a"),
            ("utf-8", ["export", HOSTILE_DIR / "one_mode.toml", "--format", "json",
                       "--out", str(tmp_path) + "/\udcff.json"], "\\udcff.json")):
        out, err = _stream(encoding), _stream(encoding)
        monkeypatch.setattr(sys, "stdout", out)
        monkeypatch.setattr(sys, "stderr", err)
        try:
            code = main([str(a) for a in argv])
        finally:
            monkeypatch.undo()
        assert code == 0
        out.flush()
        assert shown in out.buffer.getvalue().decode(encoding)


def test_an_unexpected_value_error_is_one_line(capsys, monkeypatch) -> None:
    """A numeric failure inside the domain that is not an ArithmeticError
    (scipy's "array must not contain infs or NaNs", once from all-subnormal
    aerodynamics in the full model) is one line and exit 1, no traceback."""
    import booster_sym.output.report as report

    def fail(*args, **kwargs):
        raise ValueError("array must not contain infs or NaNs")

    monkeypatch.setattr(report, "analyze_json", fail)
    code, out, err = run_cli(["analyze", HOSTILE_DIR / "one_mode.toml", "--json"],
                             capsys)
    errors = [line for line in err.splitlines()
              if not line.startswith("booster-sym: warning: ")]  # the load's warnings
    assert code == 1 and out == "" and len(errors) == 1, err
    assert "the float64 route failed (ValueError: array must not" in errors[0]


def test_a_failed_report_leaves_no_directory(tmp_path, capsys, monkeypatch) -> None:
    """report creates its directory only once the analysis has answered."""
    import booster_sym.output.html as report_doc

    def fail(*args, **kwargs):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(report_doc, "blocks", fail)
    code, out, err = run_cli(["report", HOSTILE_DIR / "one_mode.toml", "--no-pdf",
                              "--out", tmp_path / "r"], capsys)
    assert code == 1 and "float64 route failed" in err
    assert not (tmp_path / "r").exists()


# --------------------------------------------------------------------------
# property: wide binary vehicles with exact degeneracies planted


def _log2(x: float) -> int:
    return round(math.log2(abs(x)))


EX_EXP = {k: _log2(EXAMPLE[k]) for k in BOOSTER + AERO if EXAMPLE[k]}
EX_MODE_EXP = {k: _log2(EXAMPLE["modes"][0][k]) for k in MODE}
SIGNED = {"l_n", "phi_g", "lambda_g", "lambda_rg", "lambda_ig", *AERO} - {"V"}
DEGENERACIES = ("a_bar", "l", "S_theta", "I_E", "nozzle_c2", "S_q", "not_sensed",
                "not_forced", "coincident", "SR_rd", "zeta")


@st.composite
def binary_vehicles(draw: st.DrawFn) -> dict:
    """Every number a power of two up to ``2**±16`` (about 5 decades) from the
    example's, any sign validation allows, exact zeros; then some exact
    degeneracies planted, exact in binary (a_bar_i = 0, l_i = 0, S_theta = 0,
    I_E = 0, both, the nozzle's p^2 coefficient 0, S_q_i = 0, modes not sensed
    or not forced, coincident modes, SR_rd = 0, undamped)."""
    def num(key: str, exp: int, zero: bool = True) -> float:
        if zero and key in SIGNED | {"zeta_n", "SR_rd", "V", "zeta"} and (
                draw(st.integers(0, 9)) == 0):
            return 0.0
        x = 2.0 ** (exp + draw(st.integers(-16, 16)))
        return -x if key in SIGNED and draw(st.booleans()) else x

    d: dict[str, Any] = {"name": "binary"}
    for key in BOOSTER:
        d[key] = num(key, EX_EXP[key])
    if draw(st.booleans()):
        for key in AERO:
            d[key] = num(key, EX_EXP[key])
    n = draw(st.integers(0, 3))
    d["modes"] = [{k: num(k, EX_MODE_EXP[k] + 2 * i * (k == "omega"))
                   for k in MODE} for i in range(n)]
    planted = draw(st.sets(st.sampled_from(DEGENERACIES), max_size=3))
    i = draw(st.integers(0, max(n - 1, 0)))
    mode = d["modes"][i] if n else None
    if "S_theta" in planted:
        d["l_n"] = -d["l_g"] * d["m"] / d["m_n"]
    if "I_E" in planted:  # with S_theta = 0 too: theta_bar/delta = 0
        d["l_n"] = -abs(d["l_n"]) or -2.0 ** EX_EXP["l_n"]
        d["I_n"] = -d["m_n"] * d["l_n"] * d["l_g"]
    if "nozzle_c2" in planted:  # I (I_n m - (l_n m_n)^2) = m I_E^2: (PF)_n 1st order
        d["l_n"], d["I"] = 0.0, d["I_n"]
    if "SR_rd" in planted:
        d["SR_rd"] = 0.0
    if "zeta" in planted:
        d["zeta_n"] = 0.0
        for md in d["modes"]:
            md["zeta"] = 0.0
    if mode is not None:
        if "S_q" in planted:
            mode["phi_g"], d["l_n"] = 0.0, 0.0
        if "l" in planted and d["l_n"] != 0 and mode["phi_g"] != 0:
            mode["lambda_g"] = d["l_n"] * mode["phi_g"] * d["m_n"] / d["I_n"]
        elif "a_bar" in planted and mode["phi_g"] != 0:
            mode["lambda_g"] = d["m"] * mode["omega"] ** 2 / (d["T"] * mode["phi_g"])
        if "not_sensed" in planted:
            mode["lambda_rg"] = mode["lambda_ig"] = 0.0
        if "not_forced" in planted:
            mode["phi_g"] = mode["lambda_g"] = 0.0
        if "coincident" in planted:
            d["modes"].append(dict(mode))
    return d


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow,
                                 HealthCheck.function_scoped_fixture])
@given(binary_vehicles())
def test_binary_vehicles_answer_or_refuse_alike(tmp_path_factory, capsys,
                                                data: dict) -> None:
    """analyze --json (and --precision), report --no-pdf and export --format
    json on wide-range vehicles with exact degeneracies: each exits 0 with
    strict JSON or 2 with one line naming the file and the field, all alike,
    and refuse exactly where the README's domain table does."""
    tmp = tmp_path_factory.mktemp("binary")
    path = write(tmp, data)
    expected = 0 if first_violation(data) is None else 2
    runs = {
        "analyze": (["analyze", path, "--json"], None),
        "precision": (["analyze", path, "--json", "--precision", "20"], None),
        "export": (["export", path, "--format", "json", "--out", tmp / "e.json"],
                   tmp / "e.json"),
        "report": (["report", path, "--no-pdf", "--out", tmp / "r"],
                   tmp / "r" / "report.html"),
    }
    for name, (argv, target) in runs.items():
        code, out, err = run_cli(argv, capsys)
        assert "Traceback" not in err
        if name == "precision" and code == 2 and expected == 0:
            # (RF)_b = 0 (S_theta = I_E = 0, nothing sensed): no zero set to
            # find; the option, not the vehicle, is refused, on one line
            last = err.strip().splitlines()[-1]
            assert last.startswith("booster-sym: error: --precision: ") and (
                "vanishes identically" in last), err
            continue
        assert code == expected, (name, err)
        if code == 2:
            field = err.split(": ")[3]
            assert_refused(code, out, err, path, field)
            assert not (tmp / "e.json").exists() and not (tmp / "r").exists()
            continue
        lines = err.strip().splitlines()
        assert all(line.startswith("booster-sym: warning: ") for line in lines), err
        if target is None:
            strict_loads(out)
        elif target.suffix == ".json":
            strict_loads(target.read_text(encoding="utf-8"))
        else:
            assert target.stat().st_size > 0


def test_binary_vehicles_plant_exact_degeneracies() -> None:
    """The strategy's planted cases are exact in float64 (the second route:
    fractions), so the property meets the boundaries, not their neighbours."""
    d = copy.deepcopy(EXAMPLE)
    d.update(T=2.0**20, m=2.0**16, l_g=8.0, m_n=512.0, I_n=256.0, l_n=-0.5)
    d["modes"] = [{"omega": 16.0, "zeta": 0.0, "phi_g": 2.0, "lambda_g": 0.0,
                   "lambda_rg": 0.25, "lambda_ig": 0.25}]
    mode = d["modes"][0]
    mode["lambda_g"] = d["m"] * mode["omega"] ** 2 / (d["T"] * mode["phi_g"])
    T, m = Fraction(d["T"]), Fraction(d["m"])
    om, phi, lam = (Fraction(mode[k]) for k in ("omega", "phi_g", "lambda_g"))
    assert 1 - T * phi * lam / (m * om**2) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        f = BoosterModel(vehicle_from_dict(d, "b.toml")).fig2()
        assert f.modes[0].a_bar == 0.0
        d["l_n"] = -d["l_g"] * d["m"] / d["m_n"]
        assert Fraction(d["l_g"]) * m + Fraction(d["l_n"]) * Fraction(d["m_n"]) == 0
        f = BoosterModel(vehicle_from_dict(d, "b.toml")).fig2()
    assert f.S_theta == 0.0
    with mpmath.workdps(30):  # exact at the mpmath route's precision too
        assert mpmath.mpf(d["l_g"]) * d["m"] + mpmath.mpf(d["l_n"]) * d["m_n"] == 0
