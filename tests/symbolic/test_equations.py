"""Equation Summary A-1 as data: structure and tags."""

import pytest
import sympy as sp

from booster_sym.symbolic.equations import equation_summary_A1
from booster_sym.symbolic.symbols import mode, p, symbol


@pytest.mark.parametrize("n", [0, 1, 3])
def test_labels_and_counts(n):
    A1 = equation_summary_A1(n)
    expected = ["A1-1", "A1-2", "A1-3", "A1-4", "A1-5", "A1-6", "A1-7"]
    expected += [f"A1-8_{i}" for i in range(1, n + 1)]
    expected += ["A1-9", "A1-10.rg", "A1-10.ig", "A1-10.bar"]
    assert list(A1.labels) == expected


def test_every_term_is_tagged_and_aero_terms_carry_qS():
    A1 = equation_summary_A1(2)
    aero = {symbol("CNa_qS"), symbol("CD_qS")}
    for eq in A1:
        for t in eq.lhs + eq.rhs:
            assert t.origin, (eq.label, t)
            has_qs = bool(t.coeff.free_symbols & aero)
            assert has_qs == ("aero" in t.origin), (eq.label, t)


def test_mode_equation_as_printed():
    """A1-8: [m p^2 + 2 m zeta omega p + m omega^2] q_i on the left."""
    M = mode(2)
    eq = equation_summary_A1(2)["A1-8_2"]
    m = symbol("m")
    lhs = sp.Add(*(t.expr for t in eq.lhs))
    assert sp.expand(lhs - (m * p**2 + 2 * m * M.zeta * M.omega * p
                            + m * M.omega**2) * M.q) == 0


def test_I_is_not_the_imaginary_unit():
    A1 = equation_summary_A1(0)
    I = symbol("I")
    assert I != sp.I and I.is_positive
    assert A1["A1-3"].lhs[0].coeff == I * p**2


def test_definitions_define_intermediates():
    A1 = equation_summary_A1(1)
    assert [str(A1[k].defines) for k in ("A1-4", "A1-5", "A1-6", "A1-7")] == [
        "v", "w", "u_g", "psi_g"]
