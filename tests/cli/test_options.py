"""Every numeric option is held to its documented range (issue 19, first part).

A value that is not a number, not finite, outside the range of
``booster_sym.cli.options`` or asking for more work than a call may do is
refused before any work: exit 2, one line on stderr naming the option,
nothing on stdout.
"""

from __future__ import annotations

import pytest

from booster_sym.cli import options
from booster_sym.cli.app import main

MC = ["montecarlo", "example", "--controller", "example", "--dispersions", "example"]

REFUSED = [
    (["loop", "example", "--controller", "example", "--gain-margin", "nan"],
     "--gain-margin", "finite"),
    (["loop", "example", "--controller", "example", "--gain-margin", "-1"],
     "--gain-margin", "[0, 60]"),
    (["loop", "example", "--controller", "example", "--phase-margin", "inf"],
     "--phase-margin", "finite"),
    (["loop", "example", "--controller", "example", "--phase-margin", "180"],
     "--phase-margin", "[0, 180)"),
    (["sweep", "greensite", "--gain-margin", "nan"], "--gain-margin", "finite"),
    (["sweep", "greensite", "--step", "0"], "--step", "(0, inf]"),
    (["sweep", "greensite", "--step", "1e-9"], "--step", "at most 100000"),
    (["sweep", "greensite", "--tolerance", "1e-300"], "--tolerance", "resolution"),
    (["sweep", "greensite", "--workers", "0"], "--workers", "1 ... 256"),
    ([*MC, "--samples", "1000000000000"], "--samples", "1 ... 100000000"),
    ([*MC, "--samples", "0"], "--samples", "1 ... 100000000"),
    ([*MC, "--samples", "10", "--phase-margin", "nan"], "--phase-margin", "finite"),
    (["sensitivity", "example", "--top", "-1"], "--top", "1 ... 100000"),
    (["sensitivity", "example", "--top", "0"], "--top", "1 ... 100000"),
    (["placement", "example_shapes", "--controller", "example", "--shift", "nan"],
     "--shift", "finite"),
    (["locus", "example", "--vary", "T", "--from", "nan", "--to", "2e6"],
     "--from", "finite"),
    (["locus", "example", "--vary", "T", "--from", "1e6", "--to", "2e6", "--points",
      "1"], "--points", "2 ... 2000"),
]


def _run(capsys, argv):
    try:
        code = main(argv)
    except SystemExit as exc:  # the parser's own refusals
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize(("argv", "option", "says"), REFUSED,
                         ids=[" ".join(a[:1] + a[-2:]) for a, _, _ in REFUSED])
def test_a_bad_option_is_one_line_exit_2(capsys, argv, option, says) -> None:
    code, out, err = _run(capsys, argv)
    assert code == 2 and out == "", (code, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and option in lines[0] and says in lines[0], err
    assert "Traceback" not in err


def test_the_option_types_accept_their_ranges() -> None:
    assert options.gain_margin("0") == 0.0 and options.gain_margin("60") == 60.0
    assert options.phase_margin("179.9") == 179.9
    assert options.samples("100000000") == options.MAX_SAMPLES
    assert options.positive_seconds("1e-3") == 1e-3
    assert options.number()("-1e300") == -1e300
    for bad in ("1e400", "x", "-inf"):
        with pytest.raises(Exception, match="finite|number"):
            options.number()(bad)


def test_a_good_sweep_step_still_runs(capsys) -> None:
    code, out, err = _run(capsys, ["sweep", "greensite", "--step", "50", "--json"])
    assert code == 0, err
    assert '"times"' in out


@pytest.mark.parametrize(("argv", "line"), [
    (["sensitivity", "example", "--parameters", " , "],
     "booster-sym: error: --parameters: no parameter given in ' , '"),
    (["placement", "example_shapes", "--controller", "example",
      "--integrating-stations=5:1"],
     "booster-sym: error: --integrating-stations: needs A < B"),
    (["derive", "--modes", "99"], "booster-sym: error: --modes: must be between 0 "
                                  "and 60"),
])
def test_an_option_error_names_the_option_once(capsys, argv, line) -> None:
    code, out, err = _run(capsys, argv)
    assert code == 2 and out == "" and err == line + "\n"


def test_an_option_error_pickles() -> None:
    import pickle

    from booster_sym.inputs.validate import InputError, OptionError

    err = pickle.loads(pickle.dumps(OptionError("--step", "must be > 0")))
    assert isinstance(err, InputError) and str(err) == "--step: must be > 0"
