"""The regenerated results against the printed paper and the errata record."""

import pytest
import sympy as sp

import booster_sym.paper.check as pc
from booster_sym.symbolic.eliminate import equation_summary_A2
from booster_sym.symbolic.equations import I_E_expr
from booster_sym.symbolic.symbols import mode, p, symbol


@pytest.mark.parametrize("n", [1, 2, 3])
def test_no_unrecorded_disagreement(n):
    report = pc.check_against_paper(n)
    assert report.ok, report.as_text()
    assert report.count("erratum") > 0 and report.count("agrees") > 0
    assert report.unused_errata == ()


def test_a2_agrees_with_print():
    report = pc.check_against_paper(2)
    status = {c.key: c.status for c in report.comparisons}
    for key in ("A2-1", "A2-2", "A2-3", "A2-4_1", "A2-4_2", "A2-5", "A2-6.rg",
                "A2-6.ig"):
        assert status[key] == "agrees", key


def test_a_wrong_derivation_is_caught(monkeypatch):
    real = pc.derived_forms

    def broken(n):
        out = dict(real(n))
        out["fig2.omega_z0_sq"] = 2 * out["fig2.omega_z0_sq"]
        out["fig2.S_theta"] = out["fig2.S_theta.approx"]  # drop the nozzle term
        return out

    monkeypatch.setattr(pc, "derived_forms", broken)
    report = pc.check_against_paper(1)
    status = {c.key: c.status for c in report.comparisons}
    assert status["fig2.omega_z0_sq"] == "UNRECORDED"
    # printed (n l_g) and corrected (m l_g) both differ from the broken form
    assert status["fig2.S_theta"] == "MISMATCH"
    assert not report.ok


def test_a_stale_erratum_is_caught(monkeypatch):
    extra = pc.Erratum(id="bogus", where="Fig. 2", kind="typo", printed="x",
                       derived="x", check="-", keys=("fig2.I_E",))
    errata = pc.load_errata()
    monkeypatch.setattr(pc, "load_errata", lambda: errata + (extra,))
    report = pc.check_against_paper(1)
    assert {c.key: c.status for c in report.comparisons}["fig2.I_E"] == "STALE"


def test_errata_records_are_complete():
    # issue 13 adds the kind "physics" (A-1 against a multibody model), issue 12
    # the kind "claim" (statements about typical vehicles, measured)
    kinds = {"ocr", "typo", "garbled", "interpretation", "physics", "claim"}
    errata = pc.load_errata()
    assert len(errata) >= 20
    for e in errata:
        assert e.kind in kinds, e.id
        assert e.where and e.printed and e.derived and e.check, e.id


def test_theta_bar_line_of_a2_6():
    """A2-6, second line: theta_dot_() = p theta_bar - sum p lambda q (bar lost)."""
    A2 = equation_summary_A2(2)
    bar = A2["A2-6.bar"].as_eq()  # theta_bar = theta - (I_E/I) delta
    rg = A2["A2-6.rg"].as_eq()
    theta, theta_bar, delta = symbol("theta"), symbol("theta_bar"), symbol("delta")
    theta_of_bar = sp.solve(bar, theta)[0]
    rhs = sp.expand(rg.rhs.subs(theta, theta_of_bar))
    expected = p * theta_bar - sum(p * mode(i).lambda_rg * mode(i).q for i in (1, 2))
    assert sp.simplify(rhs - expected) == 0
    assert sp.simplify(theta_of_bar - (theta_bar + I_E_expr() / symbol("I") * delta)
                       ) == 0


def test_unity_feedback_identities():
    """The introduction's and Appendix B's bracket algebra, printed vs derived."""
    A, B, C, D, K = sp.symbols("A B C D K", nonzero=True)
    target = (A * D + C * B) / (B * D)
    derived = (1 / (B * D)) * (((B * C / (A * D)) / (1 + B * C / (A * D)))
                               * (1 / (B * C))) ** -1
    printed = (1 / (B * D)) * ((B * C / (A * D)) * (1 / (B * C))) ** -1
    assert sp.simplify(derived - target) == 0
    assert sp.simplify(printed - target) != 0
    # Eq. 1-4 / 1-8 form gives A + K B; the B-1 print with 1/(K B/A) does not
    eq14 = (((K * B / A) / (1 + K * B / A)) * (1 / (K * B))) ** -1
    b1 = (((K * B / A) / (1 + K * B / A)) * (1 / (K * B / A))) ** -1
    assert sp.simplify(eq14 - (A + K * B)) == 0
    assert sp.simplify(b1 - (A + K * B)) != 0


def test_cli_check_exit_codes(capsys, monkeypatch):
    from booster_sym.cli.app import main

    assert main(["derive", "--modes", "2", "--check"]) == 0
    assert "OK" in capsys.readouterr().out
    real = pc.derived_forms
    monkeypatch.setattr(pc, "derived_forms", lambda n: {
        **real(n), "fig2.I_E": 2 * real(n)["fig2.I_E"]})
    assert main(["derive", "--modes", "2", "--check"]) == 1
    assert "UNRECORDED" in capsys.readouterr().out


@pytest.mark.slow
def test_ten_modes_derive_and_check(capsys):
    import json

    from booster_sym.cli.app import main

    assert main(["derive", "--modes", "10", "--check", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["check"]["ok"]
    assert {f"S_q_{i}" for i in range(1, 11)} <= set(data["fig2"])
    assert {f"A2-4_{i}" for i in range(1, 11)} <= set(data["A2"])


def test_claims_are_recorded():
    ids = {e.id: e for e in pc.load_errata() if e.kind == "claim"}
    assert {"claim-tail-wags-dog-ordering", "claim-observation-3-direction",
            "claim-lateral-control-SR", "claim-observation-4-damping"} <= set(ids)
    for e in ids.values():
        assert "tests/scripts/test_observations.py" in e.check
