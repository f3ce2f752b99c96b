"""Terms beyond A-1 (issue 13, last item): modal aerodynamics and pitch damping.

The expected forms are typed in by hand from the physics (the normal force at
the deflected centre of pressure with the local angle of attack; the moment of
the pitch rate), never taken from the code under test; the engine's extended
A-1 is compared symbolically with the multibody model of
``derivations/summary_A1.py`` and its full model numerically with the
multibody model's own transfer function.
"""

import warnings

import numpy as np
import pytest
import sympy as sp
from helpers import FULL_SYMBOLIC

from booster_sym.inputs.vehicle import (
    BEYOND_KEYS,
    MODE_BEYOND_KEYS,
    VehicleError,
    builtin_vehicle,
    vehicle_from_dict,
)
from booster_sym.numeric.fullmodel import full_model, full_zeros_poles, has_beyond
from booster_sym.numeric.model import BoosterModel
from booster_sym.studies.flight import NEGLECTED_HEADING, include_neglected
from booster_sym.symbolic import symbols
from booster_sym.symbolic.equations import BEYOND_A1, check_beyond, equation_summary_A1
from booster_sym.symbolic.symbols import mode, p, symbol
from derivations import summary_A1

S = {k: symbol(k) for k in ("CNa_qS", "l_p", "V", "alpha", "theta", "w", "Cmq_qSl")}
EXTRA = {"Cmq_qSl": -1.2e5, "phi_p_1": 0.79, "lambda_p_1": 0.35}


def _greensite():
    return builtin_vehicle("greensite_t072").values()


# --------------------------------------------------------------------------
# the engine's extended A-1


def test_default_A1_is_unchanged():
    for n in (0, 2):
        assert equation_summary_A1(n) == equation_summary_A1(n, beyond=())
        assert not any(o.startswith("beyond:") for e in equation_summary_A1(n)
                       for t in e.terms for o in t.origin)
    assert check_beyond("all") == BEYOND_A1 == ("modal-aero", "pitch-damping")
    assert check_beyond(["pitch-damping", "modal-aero"]) == BEYOND_A1
    with pytest.raises(ValueError, match="beyond A-1 must be among"):
        equation_summary_A1(1, beyond=("sloshing",))


def test_extended_terms_typed_from_the_physics():
    """Residual (lhs - rhs) changes, by hand: N_extra = CNa (-lambda_p q + phi_p
    p q / V) in A1-1 (-N) and A1-3 (+l_p N); A1-8_i gets -phi_p_i times the whole
    normal force; A1-3 gets -Cmq p (theta + w)."""
    n = 2
    base, ext = equation_summary_A1(n), equation_summary_A1(n, beyond="all")
    CNa, l_p, V = S["CNa_qS"], S["l_p"], S["V"]
    M1, M2 = mode(1), mode(2)
    local = {M.q: -M.lambda_p + M.phi_p * p / V for M in (M1, M2)}

    def change(label, var):
        return sp.expand(ext[label].coefficient(var) - base[label].coefficient(var))

    for M in (M1, M2):
        assert sp.expand(change("A1-1", M.q) + CNa * local[M.q]) == 0
        assert sp.expand(change("A1-3", M.q) - l_p * CNa * local[M.q]) == 0
        for Mi in (M1, M2):
            assert sp.expand(change(f"A1-8_{Mi.i}", M.q)
                             + Mi.phi_p * CNa * local[M.q]) == 0
        assert sp.expand(change(f"A1-8_{M.i}", S["alpha"]) + M.phi_p * CNa) == 0
        assert sp.expand(change(f"A1-8_{M.i}", S["w"]) + M.phi_p * CNa) == 0
    assert sp.expand(change("A1-3", S["theta"]) + S["Cmq_qSl"] * p) == 0
    assert sp.expand(change("A1-3", S["w"]) + S["Cmq_qSl"] * p) == 0
    # nothing else: A1-2, A1-9, the definitions and the gyros are A-1's
    for label in ("A1-2", "A1-4", "A1-5", "A1-6", "A1-7", "A1-9", "A1-10.rg",
                  "A1-10.ig"):
        assert ext[label] == base[label]
    # every new term is aerodynamic (the first assumption drops it) and tagged
    new = [t for t in ext["A1-3"].terms if t not in base["A1-3"].terms]
    assert new and all("aero" in t.origin and any(o.startswith("beyond:")
                                                  for o in t.origin) for t in new)


@pytest.mark.parametrize("beyond", [
    pytest.param(("modal-aero",), marks=FULL_SYMBOLIC),
    pytest.param(("pitch-damping",), marks=FULL_SYMBOLIC),
    ("modal-aero", "pitch-damping")])
def test_multibody_model_agrees_with_the_extended_A1(beyond):
    assert summary_A1.compare(1, beyond=beyond) == []
    assert summary_A1.compare(1, beyond=beyond, by_source=True) == []


@FULL_SYMBOLIC
def test_multibody_model_agrees_for_two_modes():
    assert summary_A1.compare(2, beyond=BEYOND_A1) == []
    # the drag erratum is still the only printed difference
    printed = summary_A1.compare(2, "printed", beyond=BEYOND_A1)
    assert [(d.label, d.variable) for d in printed] == [("A1-1", symbol("delta"))]


def test_multibody_model_without_the_terms_is_A1():
    """The terms really are in the model: switched on, A-1 no longer matches."""
    mb = summary_A1.multibody_equations(1, beyond=BEYOND_A1)
    plain = summary_A1.multibody_equations(1)
    d = sp.expand(mb.total("A1-3") - plain.total("A1-3"))
    assert d.coeff(S["theta"]) == -S["Cmq_qSl"] * p


# --------------------------------------------------------------------------
# the full model


def test_full_model_with_the_terms_equals_the_multibody_transfer():
    values = dict(_greensite(), **EXTRA)
    fm = full_model(1)
    for pv in (0.5 + 2j, 0.1 + 19j, 3 + 60j):
        ours = fm.transfer(values, pv)
        mb = summary_A1.multibody_transfer(1, values, pv, beyond=BEYOND_A1)
        assert abs(ours - mb) <= 1e-10 * abs(mb)
        # and the terms change it (a test that could fail)
        assert abs(ours - fm.transfer(_greensite(), pv)) > 1e-4 * abs(mb)


def test_zero_constants_are_A1_number_for_number():
    base = _greensite()
    zeros = dict(base, Cmq_qSl=0.0, phi_p_1=0.0, lambda_p_1=0.0)
    assert not has_beyond(zeros) and has_beyond(dict(base, phi_p_1=1.0))
    fm = full_model(1)
    np.testing.assert_array_equal(fm.raw_matrices(zeros), fm.raw_matrices(base))


def test_aero_assumption_drops_the_terms():
    values = dict(_greensite(), **EXTRA)
    fm = full_model(1, assumptions=("aero",))
    assert fm.transfer(values, 1 + 10j) == fm.transfer(_greensite(), 1 + 10j)


def test_pitch_damping_of_a_rigid_booster_by_hand():
    """CNa_qS = 0, no modes: A1-3 is I p^2 theta = Cmq p theta + ... and det M
    has the root Cmq/I besides the double root at 0 (typed by hand)."""
    v = builtin_vehicle("rigid").values()
    v.update(CNa_qS=0.0, CD_qS=0.0, Cmq_qSl=-3.0e5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        poles = full_zeros_poles(v)[1].values
    want = v["Cmq_qSl"] / v["I"]
    assert np.min(np.abs(poles - want)) <= 1e-9 * abs(want)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plain = full_zeros_poles(builtin_vehicle("rigid").values()
                                 | {"CNa_qS": 0.0, "CD_qS": 0.0})[1].values
    assert np.min(np.abs(plain - want)) > 0.5 * abs(want)


def test_modal_stiffness_and_damping_by_hand():
    """The mode alone (thrust coupling dropped): the generalized force phi_p N
    with N = CNa (... - lambda_p q + phi_p p q / V) adds CNa phi_p lambda_p to the
    stiffness m omega^2 - T phi_g lambda_g and -CNa phi_p^2 / V to the damping
    2 m zeta omega; the rest of the coupling (through alpha) is small."""
    values = dict(_greensite(), phi_p_1=0.79, lambda_p_1=0.35)
    m, CNa, V, T = values["m"], values["CNa_qS"], values["V"], values["T"]
    om, ze = values["omega_1"], values["zeta_1"]
    k = m * om**2 - T * values["phi_g_1"] * values["lambda_g_1"] + CNa * 0.79 * 0.35
    c = 2 * m * ze * om - CNa * 0.79**2 / V
    want = np.roots([m, c, k])
    fm = full_model(1, assumptions=("thrust-coupling",))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        poles = fm.zeros_poles(values)[1].values
        plain = fm.zeros_poles(_greensite())[1].values
    for r in want:
        assert np.min(np.abs(poles - r)) <= 2e-4 * abs(r)
        assert np.min(np.abs(plain - r)) > 5e-3 * abs(r)
    # the damping ratio rises: the plunge term is an aerodynamic damping
    mine = poles[np.argmin(np.abs(poles - want[0]))]
    base = plain[np.argmin(np.abs(plain - want[0]))]
    assert -mine.real / abs(mine) > 1.04 * (-base.real / abs(base))


def test_simplified_levels_ignore_the_keys():
    data = builtin_vehicle("example").to_dict()
    plain = vehicle_from_dict(data, "plain.toml")
    data["Cmq_qSl"] = -2e5
    data["modes"][0].update(phi_p=-1.1, lambda_p=0.005)
    extended = vehicle_from_dict(data, "ext.toml")
    for level in ("simplified", "approximate"):
        np.testing.assert_array_equal(BoosterModel(extended, level).zeros(),
                                      BoosterModel(plain, level).zeros())
    full_e = BoosterModel(extended, "full").zeros()
    full_p = BoosterModel(plain, "full").zeros()
    assert np.max(np.abs(np.sort_complex(full_e) - np.sort_complex(full_p))) > 1e-6


# --------------------------------------------------------------------------
# vehicle files


def test_vehicle_keys_are_optional_and_validated():
    v = builtin_vehicle("example")
    assert "Cmq_qSl" not in v.values() and "phi_p_1" not in v.values()
    assert v.Cmq_qSl == 0.0 and v.modes[0].phi_p == 0.0 == v.modes[0].lambda_p
    assert "Cmq_qSl" not in v.to_dict()
    assert all("phi_p" not in m for m in v.to_dict()["modes"])
    data = v.to_dict()
    data["Cmq_qSl"] = -1e5
    data["modes"][1]["lambda_p"] = 0.02
    w = vehicle_from_dict(data, "w.toml")
    assert w.values()["Cmq_qSl"] == -1e5 and w.values()["lambda_p_2"] == 0.02
    assert "phi_p_2" not in w.values()
    assert vehicle_from_dict(w.to_dict(), "again.toml").values() == w.values()
    bad = [({"Cmq_qSl": "1"}, None, "Cmq_qSl: expected a number"),
           ({"Cmq_qSl": float("inf")}, None, "Cmq_qSl: must be finite"),
           ({}, {"phi_p": True}, "modes[1].phi_p: expected a number"),
           ({}, {"lambda_p": float("nan")}, "modes[1].lambda_p: must be finite"),
           ({}, {"phi_pp": 1.0}, "modes[1].phi_pp: unknown key 'phi_pp'; did you "
            "mean 'phi_p'?"),
           ({}, {"phi_p": 1e300}, "modes[1].phi_p: outside the numeric domain")]
    for top, mode_keys, message in bad:
        d = v.to_dict() | top
        if mode_keys:
            d["modes"][0].update(mode_keys)
        with pytest.raises(VehicleError) as err:
            vehicle_from_dict(d, "bad.toml")
        assert str(err.value).startswith("bad.toml: " + message)
        assert "\n" not in str(err.value)


def test_keys_agree_with_the_glossary():
    assert list(BEYOND_KEYS) == list(symbols.beyond_glossary())
    assert list(MODE_BEYOND_KEYS) == list(symbols.mode_beyond_glossary(1))
    g = symbols.glossary(2)
    assert g["Cmq_qSl"].unit == "N m s/rad" and g["lambda_p_2"].unit == "1/m"
    assert symbol("phi_p_3") == mode(3).phi_p


# --------------------------------------------------------------------------
# the findings note


def test_include_neglected_replaces_the_section():
    note = "# Findings\n\ntext\n"
    one = include_neglected(note, NEGLECTED_HEADING + "\n\nfirst\n")
    two = include_neglected(one, NEGLECTED_HEADING + "\n\nsecond\n")
    assert one.startswith(note.rstrip("\n")) and "first" in one
    assert "first" not in two and two.count(NEGLECTED_HEADING) == 1
    assert two.endswith("second\n")
