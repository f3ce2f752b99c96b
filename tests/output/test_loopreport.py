"""The loop's JSON (strict, the issue's keys) and its figures."""

from __future__ import annotations

import json

import numpy as np
import pytest
from helpers import _reject

from booster_sym import BoosterModel
from booster_sym.feedback.loop import Loop
from booster_sym.inputs.controller import Controller, Rational
from booster_sym.inputs.vehicle import builtin_vehicle
from booster_sym.output.loop_report import locus_range, loop_json, write_loop_plots

KEYS = {"closed_loop_poles", "stable", "rhp_open_loop_poles", "rigid", "modes",
        "table1"}
MODE_KEYS = {"mode", "stabilization", "gain_margin_db", "phase_margin_deg",
             "frequency", "required_c2_phase_deg"}


@pytest.mark.parametrize("level", ["simplified", "full"])
def test_json_is_strict_and_has_the_keys(level) -> None:
    loop = Loop(BoosterModel(builtin_vehicle(), level),
                Controller(S_oc=-0.5, c1=Rational((0.02, 1.0), (0.01, 1.0))))
    data = loop_json(loop)
    text = json.dumps(data, allow_nan=False)
    back = json.loads(text, parse_constant=_reject)
    assert KEYS <= set(back)
    assert {"gain_margin_db", "phase_margin_deg", "crossover"} <= set(back["rigid"])
    assert len(back["modes"]) == 3
    for m in back["modes"]:
        assert MODE_KEYS <= set(m) and m["stabilization"] in ("gain", "phase")
    roots = np.array([complex(*r) for r in back["closed_loop_poles"]])
    assert back["stable"] == bool(np.all(roots.real < 0))
    assert back["zeros_B1"]["expected"] == len(back["zeros_B1"]["zeros"]) + \
        back["zeros_B1"]["at_infinity"]


def test_locus_range() -> None:
    m = BoosterModel(builtin_vehicle())
    assert locus_range(Loop(m, Controller(S_oc=-0.5))) == (-1.5, 0.0)
    assert locus_range(Loop(m, Controller(S_oc=-0.5, S_oc_range=(-3.0, -0.1)))) == \
        (-3.0, -0.1)


@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_plots_are_written(tmp_path, fmt) -> None:
    loop = Loop(BoosterModel(builtin_vehicle()), Controller(S_oc=-0.5))
    files = write_loop_plots(loop, tmp_path / "out", fmt=fmt)
    assert [f.name for f in files] == [f"loop_locus.{fmt}", f"loop_bode.{fmt}",
                                       f"loop_nichols.{fmt}"]
    assert all(f.stat().st_size > 1000 for f in files)
