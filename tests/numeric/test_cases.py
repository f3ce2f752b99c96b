"""Fig. 5 cases: the classification, and Table 2 against the locus."""

import pytest
from helpers import one_mode_case as _one_mode_case
from helpers import random_values

from booster_sym.numeric.cases import TABLE_2, mode_case, mode_cases


@pytest.mark.parametrize("ratio,above,expected", [(-1, False, 1), (+1, False, 2),
                                                  (-1, True, 3), (+1, True, 4)])
def test_classification_of_the_four_cases(ratio, above, expected):
    v, res, wz1, _ = _one_mode_case(ratio, above)
    c = mode_case(v, 1)
    assert c.case == expected and c.note == ""
    assert (c.slope_ratio < 0) == (ratio < 0)
    assert c.frequency_ratio == pytest.approx(res / wz1, rel=1e-12)
    assert c.zeros_of_mode == TABLE_2[expected][0]


def test_undefined_cases_are_named(rng):
    v = random_values(rng, 2)
    v["lambda_rg_1"] = 0.0
    v["lambda_g_2"] = v["l_n"] * v["phi_g_2"] * v["m_n"] / v["I_n"]  # l_2 = 0
    c1, c2 = mode_cases(v)
    assert c1.case is None and "rate gyro" in c1.note
    assert c2.case is None and "tail-wags-dog" in c2.note


def test_builtin_example_cases(capsys):
    import json

    from booster_sym.cli.app import main

    assert main(["analyze", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]
    assert [m["case"] for m in modes] == [1, 2, 4]
