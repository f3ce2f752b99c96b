"""Comparison of the regenerated results with the printed paper.

The printed forms are transcribed by hand in
``booster_sym/paper/printed_forms.py`` (literally as printed, plus the
transcriber's corrected reading); the errata are recorded in
``booster_sym/paper/errata.toml`` (shown as a table in the repository's
``derivations/ERRATA.md``, which is generated from it).
:func:`check_against_paper` compares each regenerated expression or equation
with its printed form:

* ``agrees``       derived equals printed, and no erratum is recorded for it;
* ``erratum``      derived differs from printed, an erratum records it, and the
                   hand-entered corrected form equals the derived one;
* ``UNRECORDED``   derived differs from printed and no erratum names the item;
* ``STALE``        an erratum names an item whose print agrees with the
                   derivation;
* ``MISMATCH``     the hand-entered corrected form differs from the derived;
* ``pending``      no derived counterpart yet (reported, not failed).

The derivation decides; any of the capitalised states fails the check.
"""

from __future__ import annotations

import random
import re
import tomllib
import zlib
from dataclasses import dataclass, field
from functools import cache
from importlib import resources

import sympy as sp

from booster_sym.symbolic.eliminate import equation_summary_A2
from booster_sym.symbolic.equations import equation_summary_A1
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.symbols import modes, p, symbol

__all__ = ["KINDS", "Erratum", "Comparison", "CheckReport", "load_errata",
           "derived_forms",
           "same_expression", "same_equation", "check_against_paper"]

FAILING = ("UNRECORDED", "STALE", "MISMATCH")

KINDS = ("ocr", "typo", "garbled", "interpretation", "physics", "claim")
"""The kinds of erratum records (see ``booster_sym/paper/errata.toml``)."""

PAPER = "booster_sym.paper"
"""The package that holds ``printed_forms.py`` and ``errata.toml``."""


@dataclass(frozen=True)
class Erratum:
    """One recorded disagreement with the printed paper.

    ``keys`` are item keys, where ``{i}`` stands for any mode number
    (``fig2.a_bar_{i}``); an erratum of the text alone (no formula item) has
    no keys and names the test that shows it in ``check``.

    Attributes
    ----------
    id : str
        Unique identifier of the record (e.g. ``"A1-10-rho"``).
    where : str
        Where in the paper the disagreement is.
    kind : str
        ``"ocr"`` (misread scan), ``"typo"`` (the print is wrong),
        ``"garbled"`` (unreadable; a reading is given),
        ``"interpretation"`` (a reading the engine had to choose) or
        ``"physics"`` (A-1 itself disagrees with the physics it models:
        :attr:`printed` is the print, :attr:`derived` the physics,
        :attr:`check` the derivation that shows it) or ``"claim"`` (a
        statement about typical vehicles stated as a fact: :attr:`derived`
        is the exact condition and how often it holds).
    printed : str
        What is printed, as machine-read.
    derived : str
        What the derivation gives.
    check : str
        The script or test that shows the disagreement.
    keys : tuple of str
        The items of ``printed_forms.py`` the record covers (``{i}``: any mode
        number); empty for an erratum of the text alone.
    note : str
        Free comment.
    """

    id: str
    where: str
    kind: str
    printed: str
    derived: str
    check: str
    keys: tuple[str, ...] = ()
    note: str = ""

    def covers(self, key: str) -> bool:
        """Whether the erratum is recorded for item ``key``.

        Parameters
        ----------
        key : str
            An item key such as ``"fig2.a_bar_2"`` or ``"A2-5"``.

        Returns
        -------
        bool
            True if one of :attr:`keys` matches ``key`` (``{i}`` matching any
            mode number).
        """
        return any(re.fullmatch(re.escape(k).replace(re.escape("{i}"), r"[0-9]+"),
                                key) for k in self.keys)


@cache
def load_errata() -> tuple[Erratum, ...]:
    """The records of ``booster_sym/paper/errata.toml``.

    Returns
    -------
    tuple of Erratum
        In file order (read once, then cached).

    Raises
    ------
    ValueError
        If two records share an ``id``, or a record's ``kind`` is not one of
        :data:`KINDS`.
    """
    text = resources.files(PAPER).joinpath("errata.toml").read_text("utf-8")
    data = tomllib.loads(text)
    out = []
    for rec in data.get("erratum", []):
        rec = dict(rec)
        rec["keys"] = tuple(rec.get("keys", ()))
        out.append(Erratum(**rec))
    for e in out:
        if e.kind not in KINDS:
            raise ValueError(f"booster_sym/paper/errata.toml: {e.id}: kind "
                             f"{e.kind!r} is not one of {KINDS}")
    ids = [e.id for e in out]
    if len(set(ids)) != len(ids):
        raise ValueError("booster_sym/paper/errata.toml: duplicate erratum id")
    return tuple(out)


def _motion_variables(n: int) -> list[sp.Symbol]:
    names = ("a_z alpha theta theta_bar w delta delta_a theta_dot_rg "
             "theta_dot_ig").split()
    return [symbol(k) for k in names] + [M.q for M in modes(n)]


def _probe_nonzero(expr: sp.Expr) -> bool:
    """True if ``expr`` is certainly non-zero: it is at a random rational point."""
    free = sorted(expr.free_symbols, key=lambda s: s.name)
    if not free:
        return sp.nsimplify(expr) != 0
    rng = random.Random(zlib.crc32(" ".join(s.name for s in free).encode()))
    for _ in range(2):
        point = {s: sp.Rational(rng.randint(3, 997), rng.randint(3, 97)) for s in free}
        try:
            val = expr.xreplace(point)
        except (ZeroDivisionError, ValueError):
            continue
        if val.is_number and val.is_finite and val != 0:
            return True
    return False


def same_expression(a: sp.Basic, b: sp.Basic) -> bool:
    """Symbolic equality of two rational expressions.

    A random exact rational point rules out most unequal pairs at once; an
    equality is then proved by ``cancel`` (exact for rational functions),
    with ``simplify`` as the last resort for anything else.

    Parameters
    ----------
    a, b : sympy.Basic
        The two expressions.

    Returns
    -------
    bool
        True if ``a - b`` is proved zero.
    """
    diff = a - b
    if _probe_nonzero(diff):
        return False
    diff = sp.cancel(sp.together(diff))
    return diff == 0 or sp.simplify(diff) == 0


def _residual_coefficients(eq: sp.Eq, variables) -> dict[sp.Symbol, sp.Expr] | None:
    """Coefficients of ``lhs - rhs`` in the motion variables.

    None if the residual is not homogeneous linear in them.
    """
    r = sp.expand(eq.lhs - eq.rhs)
    out = {v: sp.cancel(r.coeff(v)) for v in variables}
    rest = sp.expand(r - sum(c * v for v, c in out.items()))
    if rest != 0 and sp.simplify(rest) != 0:
        return None
    return {v: c for v, c in out.items() if c != 0}


def same_equation(a: sp.Eq, b: sp.Eq, variables) -> bool:
    """Whether two linear equations agree up to a constant factor (free of p).

    Parameters
    ----------
    a, b : sympy.Eq
        Equations linear and homogeneous in ``variables``.
    variables : iterable of sympy.Symbol
        The motion variables.

    Returns
    -------
    bool
        True if both residuals ``lhs - rhs`` have nonzero coefficients for the
        same variables and one is a multiple of the other by a factor free of
        ``p``; False also where either is not linear in ``variables``.
    """
    ca, cb = _residual_coefficients(a, variables), _residual_coefficients(b, variables)
    if ca is None or cb is None or set(ca) != set(cb) or not ca:
        return False
    v0 = next(iter(ca))
    k = sp.cancel(cb[v0] / ca[v0])
    if symbol("p") in k.free_symbols:
        return False
    return all(same_expression(cb[v], k * ca[v]) for v in ca)


def derived_forms(n: int) -> dict[str, sp.Basic]:
    """The regenerated counterpart of each printed item, by item key.

    Parameters
    ----------
    n : int
        Number of bending modes (the Summary 1 items use at least two).

    Returns
    -------
    dict of str to sympy.Basic
        Expressions (Fig. 2 parameters and functions, Summary 1 and B-1
        items) and equations (A-2, A1-5), by the keys of
        :func:`booster_sym.paper.printed_forms.forms`.
    """
    ex, ap = relating_functions(n, "exact"), relating_functions(n, "approx")
    out: dict[str, sp.Basic] = {
        "fig2.S_theta": ex.S_theta, "fig2.S_theta.approx": ap.S_theta,
        "fig2.omega_z0_sq": ex.omega_z0_sq, "fig2.I_E": ex.I_E,
        "glossary.I_E": ex.I_E, "fig2.RF_theta_bar": ex.RF_theta_bar,
        "fig2.PF_n": ap.PF_n,
        # the garbled line is read as the direct path w/delta of A1-5
        "fig2.S_theta_line": equation_summary_A1(n)["A1-5"].as_eq(),
    }
    for M, A in zip(ex.modes, ap.modes, strict=True):
        i = M.i
        out.update({
            f"fig2.l_{i}": M.l, f"glossary.l_{i}": M.l,
            f"fig2.a_bar_{i}": M.a_bar, f"glossary.a_bar_{i}": M.a_bar,
            f"fig2.a_bar_{i}.approx": A.a_bar,
            f"fig2.omega_z_sq_{i}": M.omega_z_sq,
            f"fig2.omega_z_sq_{i}.approx": A.omega_z_sq,
            f"fig2.S_q_{i}": M.S_q, f"fig2.S_q_{i}.approx": A.S_q,
            f"fig2.RF_q_{i}": M.RF,
        })
    for e in equation_summary_A2(n).equations:
        out[e.label] = e.as_eq()
    out.update(_summary1_forms(max(n, 2)))
    return out


def _summary1_forms(n: int) -> dict[str, sp.Basic]:
    """Equation Summary 1 and B-1 items: mode 1, then mode j = 2 added to mode 1.

    ``N_prev(p)`` stands for the numerator before the step, and
    ``N_1, D_1, N_3, D_3`` for the gyro-path compensation, as printed.
    """
    from booster_sym.symbolic.successive import (
        Compensation,
        in_primary_symbols,
        mode_denominator,
        rf_delta_c2,
        successive,
    )

    def prim(e):
        return in_primary_symbols(e, n)

    N_prev = sp.Function("N_prev")(p)
    one, two = successive(2)
    comp = Compensation(*(sp.Function(k)(p) for k in ("N_1", "D_1", "N_3", "D_3")))
    (b1,) = successive(1, comp=comp)
    A2_general = mode_denominator(2, n) * N_prev
    return {
        "1-1": prim(rf_delta_c2(1)),
        "1-3a": prim(one.A), "1-3b": prim(one.B), "1-3c": prim(one.K),
        "1-5a": prim(rf_delta_c2(2) - rf_delta_c2(1)),
        "1-6": prim(two.prefactor * (A2_general + two.K * two.B)),
        "1-7a": prim(A2_general), "1-7b": prim(two.B), "1-7c": prim(two.K),
        "B1-1a": prim(b1.A), "B1-1b": prim(b1.B), "B1-1c": prim(b1.K),
    }


def _agrees(derived: sp.Basic, printed: sp.Basic, n: int) -> bool:
    if isinstance(derived, sp.Eq):
        return isinstance(printed, sp.Eq) and same_equation(
            derived, printed, _motion_variables(n))
    if isinstance(printed, sp.Eq):
        return False
    return same_expression(derived, printed)


@dataclass(frozen=True)
class Comparison:
    """The outcome for one printed item.

    Attributes
    ----------
    key : str
        The item key (``"fig2.S_theta"``, ``"A2-5"``, ...).
    where : str
        Where in the paper the item is printed.
    status : str
        ``"agrees"``, ``"erratum"``, ``"pending"``, or one of the failing
        ``"UNRECORDED"``, ``"STALE"``, ``"MISMATCH"`` (see the module
        docstring).
    printed_text : str
        The item as printed (machine-read text).
    derived : str
        The derived counterpart as ``sympy.sstr``; empty where there is none.
    errata : tuple of str
        Ids of the errata that cover the item.
    detail : str
        Why the status was given, where it needs saying.
    """

    key: str
    where: str
    status: str
    printed_text: str
    derived: str
    errata: tuple[str, ...] = ()
    detail: str = ""


@dataclass(frozen=True)
class CheckReport:
    """All comparisons for ``n`` modes.

    Attributes
    ----------
    n_modes : int
        Number of bending modes checked.
    comparisons : tuple of Comparison
        One per printed item, in the order of the printed forms.
    unused_errata : tuple of str
        Ids of errata with keys that name no printed item.
    stale_errata : tuple of str
        Ids of errata every item of which agrees with the derivation.
    """

    n_modes: int
    comparisons: tuple[Comparison, ...]
    unused_errata: tuple[str, ...] = field(default=())
    stale_errata: tuple[str, ...] = field(default=())

    @property
    def ok(self) -> bool:
        """No unrecorded, stale or mismatched item, and no stale record.

        A record is stale when every item it names agrees with the
        derivation; an item is STALE when it agrees but a record names it.
        """
        return not self.stale_errata and not any(
            c.status in FAILING for c in self.comparisons)

    def count(self, status: str) -> int:
        """Number of items with ``status``.

        Parameters
        ----------
        status : str
            One of the statuses of :class:`Comparison`.

        Returns
        -------
        int
        """
        return sum(1 for c in self.comparisons if c.status == status)

    def as_text(self) -> str:
        """A readable table: one line per item.

        Returns
        -------
        str
            Status, key and place of each item (failing items with the printed
            and derived forms), then the count of each status and OK/FAILED.
        """
        lines = [f"Check against the printed paper ({self.n_modes} modes):"]
        for c in self.comparisons:
            tag = f" [{', '.join(c.errata)}]" if c.errata else ""
            lines.append(f"  {c.status:10s} {c.key:26s} {c.where}{tag}")
            if c.status in FAILING:
                lines.append(f"  {'':10s} printed: {c.printed_text}")
                lines.append(f"  {'':10s} derived: {c.derived}")
                if c.detail:
                    lines.append(f"  {'':10s} {c.detail}")
        summary = ", ".join(f"{s}: {self.count(s)}" for s in
                            ("agrees", "erratum", "pending", *FAILING))
        if self.stale_errata:
            lines.append(f"  stale records: {', '.join(self.stale_errata)}")
        lines.append(f"  -- {summary}; {'OK' if self.ok else 'FAILED'}")
        return "\n".join(lines)

    def as_dict(self) -> dict:
        """JSON-ready summary.

        Returns
        -------
        dict
            ``{"ok": bool, "items": [{"key", "status", "errata", "where"},
            ...]}``.
        """
        return {"ok": self.ok, "items": [
            {"key": c.key, "status": c.status, "errata": list(c.errata),
             "where": c.where} for c in self.comparisons]}


def check_against_paper(n: int = 2) -> CheckReport:
    """Compare every transcribed printed item with the derivation for ``n`` modes.

    Parameters
    ----------
    n : int
        Number of bending modes (per-mode items are checked for each mode);
        at least 1 is used.

    Returns
    -------
    CheckReport
        Its :attr:`~CheckReport.ok` is the verdict.
    """
    from booster_sym.paper.printed_forms import forms

    n = max(n, 1)  # the per-mode printed items need at least one mode
    printed = forms(n)
    derived = derived_forms(n)
    errata = load_errata()
    used: set[str] = set()
    out = []
    for key, pf in printed.items():
        recs = tuple(e.id for e in errata if e.covers(key))
        used.update(recs)
        if key not in derived:
            out.append(Comparison(key, pf.where, "pending", pf.printed_text, "",
                                  recs, "no derived counterpart yet"))
            continue
        d = derived[key]
        dstr = sp.sstr(d)
        agrees = _agrees(d, pf.printed, n)
        if agrees:
            status = "STALE" if recs else "agrees"
            detail = ""
            if pf.corrected is not None and not _agrees(d, pf.corrected, n):
                status, detail = "MISMATCH", "transcriber's correction differs"
        elif not recs:
            status, detail = "UNRECORDED", ""
        elif pf.corrected is not None and not _agrees(d, pf.corrected, n):
            status, detail = "MISMATCH", "corrected form differs from the derivation"
        else:
            status, detail = "erratum", ""
        out.append(Comparison(key, pf.where, status, pf.printed_text, dstr, recs,
                              detail))
    unused = tuple(e.id for e in errata if e.keys and e.id not in used)
    stale = tuple(e.id for e in errata if e.keys and e.id in used and not any(
        c.status not in ("agrees", "STALE") for c in out if e.id in c.errata))
    return CheckReport(n, tuple(out), unused, stale)
