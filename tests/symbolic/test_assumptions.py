"""The three assumptions drop exactly the terms the paper names."""

import pytest
import sympy as sp

from booster_sym.symbolic.assumptions import (
    ASSUMPTIONS,
    NEGLECT_AERODYNAMICS,
    NEGLECT_NOZZLE_BENDING_COUPLINGS,
    NEGLECT_THRUST_BENDING_COUPLINGS,
    apply_assumptions,
    assumption,
)
from booster_sym.symbolic.eliminate import eliminate
from booster_sym.symbolic.equations import equation_summary_A1
from booster_sym.symbolic.symbols import mode, symbol


@pytest.fixture(scope="module")
def elim():
    return eliminate(equation_summary_A1(3))


def test_no_intermediates_left(elim):
    names = {"v", "w", "u_g", "psi_g"}
    for eq in elim:
        assert not names & {str(v) for v in eq.variables}, eq.label


def test_aero_drops_every_qS_term_and_nothing_else(elim):
    out = apply_assumptions(elim, [NEGLECT_AERODYNAMICS])
    aero = {symbol("CNa_qS"), symbol("CD_qS")}
    for eq in out:
        for t in eq.lhs + eq.rhs:
            assert not (t.coeff.free_symbols & aero)
    assert all(a == "aero" for _, _, a in out.dropped)
    assert len(out.dropped) > 0


def test_thrust_coupling_keeps_own_mode_term(elim):
    out = apply_assumptions(elim, [NEGLECT_THRUST_BENDING_COUPLINGS])
    for i in (1, 2, 3):
        eq = out[f"A1-8_{i}"]
        qs = {str(t.var) for t in eq.lhs + eq.rhs if t.bending_mode()}
        assert qs == {f"q_{i}"}  # own a_bar term stays, others gone
    for label in ("A1-1", "A1-3"):
        assert not any(t.bending_mode() for t in out[label].lhs + out[label].rhs)
    # the nozzle equation is untouched by assumption 2
    assert sum(1 for t in out["A1-9"].rhs if t.bending_mode()) > 0


def test_nozzle_coupling_only_touches_the_nozzle(elim):
    out = apply_assumptions(elim, [NEGLECT_NOZZLE_BENDING_COUPLINGS])
    assert not any(t.bending_mode() for t in out["A1-9"].lhs + out["A1-9"].rhs)
    assert {lbl for lbl, _, _ in out.dropped} == {"A1-9"}


def test_thrust_cross_coupling_term_dropped_is_the_printed_one(elim):
    out = apply_assumptions(elim, [NEGLECT_THRUST_BENDING_COUPLINGS])
    M1, M2 = mode(1), mode(2)
    T = symbol("T")
    dropped = [t.expr for lbl, t, _ in out.dropped if lbl == "A1-8_1"]
    # -T phi_g1 psi_g with psi_g = ... - lambda_g2 q_2 gives +T phi_g1 lambda_g2 q_2
    assert any(sp.simplify(e - T * M1.phi_g * M2.lambda_g * M2.q) == 0
               for e in dropped)


def test_lookup_by_name():
    assert [assumption(a.name) for a in ASSUMPTIONS] == list(ASSUMPTIONS)
    with pytest.raises(KeyError, match="choose from"):
        assumption("nope")
