"""The runnable derivation ``derivations/summary_1.py``: it runs, checks, and fails
on a broken engine."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MODULE = "derivations.summary_1"


def run_script(*args: str, code: str | None = None) -> subprocess.CompletedProcess:
    """Run ``python -m derivations.summary_1`` (or ``python -c code``) in ROOT.

    Parameters
    ----------
    *args : str
        Command-line arguments of the script.
    code : str, optional
        Python code to run instead (e.g. a patch of the engine followed by
        ``runpy.run_module``).

    Returns
    -------
    subprocess.CompletedProcess
    """
    cmd = [sys.executable, "-m", MODULE] if code is None else [
        sys.executable, "-c", code]
    return subprocess.run([*cmd, *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)


@pytest.fixture(scope="module", params=[2, 3])
def finished(request: pytest.FixtureRequest
             ) -> tuple[int, subprocess.CompletedProcess]:
    """The script run once per number of modes, shared by the tests below."""
    n = request.param
    return n, run_script("--modes", str(n))


def test_summary_1_runs_and_checks(
        finished: tuple[int, subprocess.CompletedProcess]) -> None:
    n, res = finished
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr
    assert "Traceback" not in res.stderr
    out = res.stdout
    for line in (
        f"for {n} bending mode(s)",
        f"[ok] (RF)_b[delta; delta_c''] is the rigid-body path plus {n} mode path(s)",
        "[ok] Eq. 1-1 equals relating_functions(n).RF_delta_c2()",
        "[ok] A_1 + K_1 B_1 equals the numerator of the sum over the common "
        "denominator p^2 D_1 exactly",
        "[ok] A_1, B_1 and A_1 + K_1 B_1 are of degree 5 in p",
        "[ok] A_1's roots: one rate-gyro zero -1/SR, two from the common "
        "denominator (the roots of D_1), two tail-wags-dog +-j omega_z0",
        "-1/SR_rd",
        "rate gyro 'differentiation' (1 + SR p)",
        f"[ok] N_{n} = A_{n} + K_{n} B_{n} equals the sum-form numerator for {n} "
        f"modes exactly",
        f"[ok] A_{n}, B_{n} and N_{n} are of degree 2j + 3 = {2 * n + 3}",
        f"[ok] every order of adding the {n} modes gives the same numerator "
        f"(exactly)",
        "[ok] each either agrees with the print or is a recorded erratum "
        "(4 agree, 8 errata)",
        "eq1-7b-exponent [ocr]",
        "[ok] eq1-7b-exponent: every item it covers is a recorded erratum",
        "[ok] as printed B_3 has degree 8",
        "[ok] lambda_ig1 = lambda_rg1: A_1 and B_1 share the factor (1 + SR p), "
        "the root -1/SR = -3.5714, which divides out",
        "[ok] the locus criterion is 180 deg (K_1 > 0), as the paper states",
        "[ok] all the remaining open-loop roots lie on the imaginary axis",
        "[ok] five zeros (2n + 3 with n = 1), none at infinity",
        "[ok] A_2 has the 2n + 1 = 5 zeros of step 5 plus the two poles of mode 2",
        "[ok] B_2's roots as the paper counts them: 2 at the origin, 2 at the "
        "tail-wags-dog frequency of mode 2, 2n - 2 = 2 at the mode-1 poles, 1 "
        "from the different rate and integrating gyro slopes",
        "[ok] lambda_ig2 != lambda_rg2: (1 + SR lambda_rg2/lambda_ig2 p) of B_2 "
        "and (1 + SR p) of A_2 do not divide out",
        "[ok] seven zeros (2n + 3 with n = 2), none at infinity",
        "roots.zeros: [",
        "[ok] the end points of the second locus are the zeros of roots.zeros",
        f"[ok] with lambda_rg = lambda_ig and zeta = 0, N_{n} = (1 + SR p) E(p^2)",
        "[ok] one zero at -1/SR = -3.5714",
        "[ok] the other six come with -conj(z) and conj(z)",
        "summary_1: all ",
        f"checks passed for {n} bending mode(s)",
    ):
        assert line in out, line
    for step in range(1, 7):
        assert f"\nStep {step}: " in out, step
    for step in range(1, 11):  # the paper's example, steps 1-10
        assert f"\n  step {step}: " in out, step
    if n >= 3:
        assert "[ok] A_3 = D_3 N_2" in out


@pytest.mark.parametrize("args", [["--modes", "0"], ["--modes", "-1"],
                                  ["--modes", "two"], ["--frobnicate"]])
def test_summary_1_rejects_bad_arguments(args: list[str]) -> None:
    res = run_script(*args)
    assert res.returncode == 2
    assert "usage: python -m derivations.summary_1" in res.stderr


BROKEN_B = """
import dataclasses, runpy
import sympy as sp
import booster_sym.symbolic.successive as s
right = s.successive
def wrong(n, order=None, comp=None, N_start=None):
    # B_j without the product over the modes already included (the print's 1-7b)
    out = []
    for st in right(n, order, comp, N_start):
        B = st.B / sp.Mul(*(s.mode_denominator(i, n) for i in st.included))
        out.append(dataclasses.replace(st, B=B, N=st.A + st.K * B))
    return out
s.successive = wrong
runpy.run_module('derivations.summary_1', run_name='__main__')
"""

BROKEN_K = """
import runpy
import booster_sym.numeric.locus as loc
right = loc.open_loop_zeros
def wrong(*args, **kwargs):
    roots, K, note = right(*args, **kwargs)
    return roots, -K, note  # the gain with the wrong sign
loc.open_loop_zeros = wrong
runpy.run_module('derivations.summary_1', run_name='__main__')
"""

BROKEN_N = """
import runpy
import sympy as sp
import booster_sym.symbolic.successive as s
from booster_sym.symbolic.symbols import p
right = s.numerator
s.numerator = lambda n, comp=None: sp.expand(right(n, comp) + p**(2 * n + 3))
runpy.run_module('derivations.summary_1', run_name='__main__')
"""


@pytest.mark.parametrize("code,message", [
    (BROKEN_B, "summary_1: check failed: B_2 = p^2 (1 + p^2/omega_z2^2)"),
    (BROKEN_K, "summary_1: check failed: the locus criterion is 180 deg"),
    (BROKEN_N, "summary_1: check failed: A_1 + K_1 B_1 equals the numerator"),
], ids=["B_j-without-product", "locus-gain-sign", "sum-form-numerator"])
def test_summary_1_fails_on_a_broken_engine(code: str, message: str) -> None:
    res = run_script("--modes", "2", code=code)
    assert res.returncode != 0
    assert message in res.stderr, res.stderr[-3000:]
    assert "checks passed" not in res.stdout
