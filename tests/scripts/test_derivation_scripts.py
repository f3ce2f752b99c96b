"""The runnable derivations in ``derivations/``: they run, check, and are current."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from booster_sym.paper.check import load_errata
from derivations import errata_table

ROOT = Path(__file__).resolve().parents[2]
REGENERATE = "python -m derivations.errata_table --out derivations/ERRATA.md"


def run_summary(*args: str, code: str | None = None) -> subprocess.CompletedProcess:
    """Run ``python -m derivations.summary_A2`` (or ``python -c code``) in ROOT."""
    cmd = [sys.executable, "-m", "derivations.summary_A2"] if code is None else [
        sys.executable, "-c", code]
    return subprocess.run([*cmd, *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)


@pytest.mark.parametrize("n", [1, 3])
def test_summary_A2_runs_and_checks(n: int) -> None:
    res = run_summary("--modes", str(n))
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr
    out = res.stdout
    for line in (
        f"for {n} bending mode(s)",
        f"[ok] A-1 has 7 + n + 1 + 3 = {11 + n} equations for n = {n}",
        "[ok] no v, w, u_g or psi_g remains in any equation",
        'Assumption 2 (thrust-coupling): "Cross couplings among the bending modes',
        f"[ok] assumption 2 leaves exactly the own-mode thrust term "
        f"T*lambda_g_{n}*phi_g_{n}*q_{n} in A1-8_{n} (the a_bar_{n} term)",
        f"[ok] A2-4_{n} agrees with the printed A2-4",
        "[ok] A2-5 agrees with the printed A2-5",
        "[ok] gravity cancels in A2-5: no g_cos_beta",
        "[ok] S_theta: the leading order reproduces the printed ~ form",
        f"[ok] S_q_{n}: the leading order reproduces the printed ~ form",
        "[ok] PF_n: the leading order reproduces the printed ~ form (fig2.PF_n)",
        "fig2-S_theta-n [ocr]",
        "[ok] A2-3 as printed follows from A-1 only with l = 1",
        "summary_A2: all ",
        f"checks passed for {n} bending mode(s)",
    ):
        assert line in out, line
    for step in range(1, 7):
        assert f"\nStep {step}: " in out, step
    assert "Traceback" not in res.stderr


def test_summary_A2_rejects_zero_modes() -> None:
    res = run_summary("--modes", "0")
    assert res.returncode == 2
    assert "--modes" in res.stderr


def test_summary_A2_fails_on_a_wrong_engine() -> None:
    # break the engine's approximate forms: the script's own epsilon rule must
    # disagree, and the script must stop with a non-zero exit code
    code = ("import runpy, booster_sym.symbolic.relating as r; "
            "r.approximate = lambda e: e; "
            "runpy.run_module('derivations.summary_A2', run_name='__main__')")
    res = run_summary("--modes", "1", code=code)
    assert res.returncode != 0
    assert "summary_A2: check failed: S_theta" in res.stderr


def test_errata_md_is_up_to_date(tmp_path: Path) -> None:
    out = tmp_path / "ERRATA.md"
    assert errata_table.main(["--out", str(out)]) == 0
    current = (ROOT / "derivations" / "ERRATA.md").read_text(encoding="utf-8")
    assert out.read_text(encoding="utf-8") == current, (
        f"derivations/ERRATA.md is out of date; regenerate it with: {REGENERATE}")


def test_errata_table_lists_every_record_once() -> None:
    sections = errata_table.errata_by_section()
    ids = [e.id for recs in sections.values() for e in recs]
    assert sorted(ids) == sorted(e.id for e in load_errata())
    assert len(set(ids)) == len(ids)
    assert list(sections)[:3] == ["Equation Summary A-1", "Equation Summary A-2",
                                  "Fig. 2"]
    text = (ROOT / "derivations" / "ERRATA.md").read_text(encoding="utf-8")
    for i in ids:
        assert text.count(f"| `{i}` |") == 1, i


def test_compact_keys() -> None:
    keys = ["fig2.a_bar_1", "fig2.a_bar_2", "fig2.a_bar_3", "fig2.S_q_1.approx",
            "fig2.S_q_3.approx", "fig2.S_theta", "A2-4_2"]
    assert errata_table.compact_keys(keys) == [
        "fig2.a_bar_1..3", "fig2.S_q_1,3.approx", "fig2.S_theta", "A2-4_2"]


def test_sections_follow_the_headers() -> None:
    first, second = (e.id for e in load_errata()[:2])
    text = (f'# --- First part (a remark) ---\n[[erratum]]\nid = "{first}"\n'
            f'# --- Second ---------\n[[erratum]]\nid = "{second}"\n')
    sections = errata_table.errata_by_section(text)
    assert [e.id for e in sections["First part"]] == [first]
    assert [e.id for e in sections["Second"]] == [second]
    assert len(sections[errata_table.OTHER]) == len(load_errata()) - 2
