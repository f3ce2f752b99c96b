"""The equation summaries as LaTeX fragments: A-1, A-2, Fig. 2, Summary 1.

Each fragment is a tuple of blocks (text, and ``align`` environments of
:class:`~booster_sym.output.latex.items.Emitted` items) built from the engine's
expressions (:mod:`booster_sym.symbolic.equations`,
:mod:`booster_sym.symbolic.eliminate`,
:mod:`booster_sym.symbolic.relating`, :mod:`booster_sym.symbolic.successive`) and
rendered with
the errata as footnotes. :func:`emitted` lists every item the document
prints.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import sympy as sp

from booster_sym.output.latex.items import (
    Emitted,
    _Block,
    _definition_item,
    _Env,
    _equation_item,
    _item,
    _items,
    _render,
)
from booster_sym.output.latex.layout import BUDGET, _width, escape_text
from booster_sym.output.latex.typeset import _modes_in, _print_names, tex
from booster_sym.symbolic.eliminate import equation_summary_A2
from booster_sym.symbolic.equations import (
    Equation,
    booster_symbols,
    equation_summary_A1,
)
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.successive import (
    Compensation,
    fig2_substitutions,
    fig2_symbols,
    mode_denominator,
    rf_delta_c2,
    successive,
)
from booster_sym.symbolic.symbols import mode, p

__all__ = ["equation_latex", "summary_A1", "summary_A2", "fig2", "summary1",
           "compensation_functions", "emitted"]


# --------------------------------------------------------------------------
# Equation Summaries


def _tag_base(label: str) -> str:
    """The printed label of an engine label: ``A1-8_2`` -> ``A1-8``."""
    return label.split("_")[0].split(".")[0]


def _summary_blocks(summary, section: str) -> list[_Block]:
    n = summary.n_modes
    blocks: list[_Block] = []
    eqs = list(summary.equations)
    k = 0
    while k < len(eqs):
        eq = eqs[k]
        base = _tag_base(eq.label)
        group = [e for e in eqs[k:] if _tag_base(e.label) == base and "." in e.label]
        if "." in eq.label and len(group) > 1:
            title = "; ".join(escape_text(e.title) for e in group)
            blocks.append(rf"\noindent\emph{{{title}.}}")
            items = tuple(_equation_item(e, n, section, base) for e in group)
            blocks.append(_Env(items, group_tag=base))
            k += len(group)
            continue
        tag = base if eq.mode is None else f"{base}, $i = {eq.mode}$"
        blocks.append(rf"\noindent\emph{{{escape_text(eq.title)}.}}")
        blocks.append(_Env((_equation_item(eq, n, section, tag),)))
        k += 1
    return blocks


@cache
def _blocks_A1(n: int) -> tuple[_Block, ...]:
    return tuple(_summary_blocks(equation_summary_A1(n), "A-1"))


@cache
def _blocks_A2(n: int) -> tuple[_Block, ...]:
    return tuple(_summary_blocks(equation_summary_A2(n), "A-2"))


def equation_latex(eq: Equation, label: str | None = None) -> str:
    r"""One engine equation as an ``align`` environment with ``\tag{label}``.

    The sides are kept as the engine has them, term by term, each term
    written ``[coefficient] variable``; long sides continue on further rows.

    Parameters
    ----------
    eq : Equation
        An equation of an :class:`booster_sym.symbolic.equations.EquationSummary`.
    label : str, optional
        The tag (default ``eq.label``).

    Returns
    -------
    str
        LaTeX, ``\begin{align} ... \end{align}``.
    """
    n = max(_modes_in(eq.as_eq()), eq.mode or 0)
    item = _equation_item(eq, n, "", label or eq.label)
    return "\\begin{align}\n" + item.row + rf" \tag{{{item.tag}}}" + "\n\\end{align}\n"


def summary_A1(n: int) -> str:
    """Equation Summary A-1 for ``n`` modes as a LaTeX fragment.

    One ``align`` per printed label (A1-1 ... A1-10; A1-8 once per mode,
    tagged ``A1-8, i = ...``; the three lines of A1-10 under one tag), with
    the errata as footnotes.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    str
    """
    return _render(_blocks_A1(n))


def summary_A2(n: int) -> str:
    """Equation Summary A-2 (regenerated from A-1) as a LaTeX fragment.

    Tags A2-1 ... A2-6 as :func:`summary_A1`; footnotes for the errata.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    str
    """
    return _render(_blocks_A2(n))


# --------------------------------------------------------------------------
# Fig. 2


def _fig2_definitions(n: int, form: str) -> dict[sp.Basic, sp.Expr]:
    """The Fig. 2 parameter symbols -> their engine expressions (``form``)."""
    return dict(fig2_substitutions(n, form))


def _symbolic_paths(n: int) -> tuple[sp.Expr, list[sp.Expr]]:
    """``(RF)_b[delta; theta_bar]`` and ``(RF)_b[delta; q_i]`` in the Fig. 2 symbols.

    Read off Eq. 1-1 (:func:`booster_sym.symbolic.successive.rf_delta_c2`): the rigid
    path with ``(SR)_rd = 0`` and no mode, and minus the derivative of Eq. 1-1
    with respect to ``lambda_ig_i``.
    """
    f = fig2_symbols(n)
    SR = booster_symbols()["SR_rd"]
    rf = rf_delta_c2(n)
    rigid = rf.xreplace({SR: 0, **{s: 0 for s in f.S_q}})
    return rigid, [-sp.diff(rf, mode(i).lambda_ig) for i in range(1, n + 1)]


def _pf_items(n: int, section: str, form: str, pf: sp.Expr,
              keys: Sequence[str]) -> list[Emitted]:
    """``(PF)_n = 1/Delta_n(p)``, ``Delta_n`` collected in powers of ``p``."""
    s = booster_symbols()
    name = rf"(PF)_n[{tex(s['delta_a'])}; {tex(s['delta'])}]"
    num, den = sp.fraction(sp.cancel(pf))
    coeffs = list(reversed(sp.Poly(sp.expand(den), p).all_coeffs()))
    addends = [sp.factor(c / num) * p**k for k, c in enumerate(coeffs) if c != 0]
    delta = sp.Add(*addends)
    rel = r"\approx" if form == "approx" else "="
    suffix = ".approx" if form == "approx" else ""
    whole = sp.Pow(delta, -1)
    if _width(tex(whole, n)) <= BUDGET - _width(name):
        return [_definition_item(f"fig2.PF_n{suffix}", name, whole, n, section,
                                 relation=rel, keys=keys)]
    D = sp.Function("Delta_n")(p)
    return [
        _definition_item(f"fig2.PF_n{suffix}", name, 1 / D, n, section,
                         relation=rel, definitions={D: delta}, keys=keys),
        _definition_item(f"fig2.PF_n_den{suffix}", tex(D, n), delta, n, section,
                         order=addends),
    ]


@cache
def _blocks_fig2(n: int, form: str) -> tuple[_Block, ...]:
    if form not in ("exact", "approx"):
        raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")
    section = f"fig2.{form}"
    approx = form == "approx"
    rel = r"\approx" if approx else "="
    sfx = ".approx" if approx else ""
    f = fig2_symbols(n)
    rf = relating_functions(n, form)
    s = booster_symbols()
    defs = _fig2_definitions(n, form)
    names = _print_names(n)
    rigid, paths = _symbolic_paths(n)

    def par(label: str, name: str, expr: sp.Expr) -> Emitted:
        return _definition_item(f"fig2.{label}{sfx}", name, expr, n, section,
                                relation=rel, keys=(f"fig2.{label}{sfx}",))

    rows: list[Emitted] = [par("S_theta", names[f.S_theta], rf.S_theta),
                           par("omega_z0_sq", tex(f.omega_z0**2, n), rf.omega_z0_sq)]
    if not approx:
        line = sp.Eq(f.S_theta * s["I"] / f.omega_z0**2, -rf.I_E)
        rows.append(_item("fig2.S_theta_line", line,
                          f"{tex(line.lhs, n)} &= {tex(line.rhs, n)}", section,
                          definitions=defs, keys=("fig2.S_theta_line",)))
        rows.append(par("I_E", "I_E", rf.I_E))
    theta_bar = rf"(RF)_b[{tex(s['delta'])}; {tex(s['theta_bar'])}]"
    rows.append(_definition_item(f"fig2.RF_theta_bar{sfx}", theta_bar, rigid, n,
                                 section, definitions=defs,
                                 keys=("fig2.RF_theta_bar",)))
    blocks: list[_Block] = [_Env(tuple(rows), starred=True)]
    for M, path in zip(rf.modes, paths, strict=True):
        i = M.i
        ms = mode(i)
        mrows: list[Emitted] = []
        if not approx:
            mrows.append(par(f"l_{i}", rf"\ell_{{{i}}}", M.l))
        mrows += [par(f"a_bar_{i}", names[f.a_bar[i - 1]], M.a_bar),
                  par(f"omega_z_sq_{i}", tex(f.omega_z[i - 1] ** 2, n),
                      M.omega_z_sq),
                  par(f"S_q_{i}", names[f.S_q[i - 1]], M.S_q),
                  _definition_item(f"fig2.RF_q_{i}{sfx}",
                                   rf"(RF)_b[{tex(s['delta'])}; {tex(ms.q)}]",
                                   path, n, section, definitions=defs,
                                   keys=(f"fig2.RF_q_{i}",))]
        blocks.append(rf"\noindent Bending mode {i}:")
        blocks.append(_Env(tuple(mrows), starred=True))
    blocks.append(r"\noindent Nozzle-actuator dynamics (from A2-5):")
    blocks.append(_Env(tuple(_pf_items(n, section, form, rf.PF_n,
                                       ("fig2.PF_n",) if approx else ())),
                       starred=True))
    return tuple(blocks)


def fig2(n: int, form: str = "exact") -> str:
    r"""The Fig. 2 relating parameters and functions as a LaTeX fragment.

    Parameters
    ----------
    n : int
        Number of bending modes.
    form : {"exact", "approx"}
        The exact forms (read off the regenerated A-2) or the paper's
        approximate forms (printed with ``\approx``).

    Returns
    -------
    str
        ``align*`` environments: ``S_b[\delta; \ddot{\theta}]``,
        ``\omega_{z_0}^2``, ``(RF)_b[\delta; \bar{\theta}]``, per mode
        ``\ell_i``, ``\bar{a}_i``, ``\omega_{z_i}^2``, ``S_b[\delta; q_i]``,
        ``(RF)_b[\delta; q_i]`` (the functions in the parameter symbols), and
        ``(PF)_n[\delta_a; \delta]``; errata as footnotes.
    """
    return _render(_blocks_fig2(n, form))


# --------------------------------------------------------------------------
# Equation Summary 1


@dataclass(frozen=True)
class _StepNames:
    """Tags and labels of one step: ``1-3a`` (first) or ``1-7a, j = 2``."""

    eq: str
    j: int | None

    def tag(self, sub: str) -> str:
        base = f"{self.eq}{sub}"
        return base if self.j is None else f"{base}, $j = {self.j}$"

    def label(self, sub: str) -> str:
        base = f"{self.eq}{sub}"
        return base if self.j is None else f"{base}_{self.j}"


PRODUCT_INDEX = sp.Symbol("k")
"""The running index of the mode products ``\\prod_{k=1}^{j} D_k(p)``
(not ``i``, which the document never prints alone: it would read as the
imaginary unit)."""


def mode_product(modes: Sequence[int], n: int) -> tuple[sp.Expr, sp.Expr]:
    r"""``\prod_k D_k(p)`` over ``modes`` as a stand-in, and its definition.

    Parameters
    ----------
    modes : sequence of int
        The modes of the product: ``1 .. j`` (printed
        ``\prod_{k=1}^{j} D_{k}(p)``).
    n : int
        Number of modes of the document.

    Returns
    -------
    product : sympy.Expr
        ``sympy.Product(D_k(p), (k, 1, j))`` with ``D_k`` an undefined
        function: what is printed.
    definition : sympy.Expr
        The product of the engine's mode denominators
        (:func:`booster_sym.symbolic.successive.mode_denominator`) it stands for.

    Raises
    ------
    ValueError
        If ``modes`` is not ``1 .. j`` (the only products Summary 1 prints).
    """
    modes = list(modes)
    if modes != list(range(1, len(modes) + 1)) or not modes:
        raise ValueError(f"a mode product runs over 1..j, got {modes}")
    D = sp.Function("D_k")(p)
    prod = sp.Product(D, (PRODUCT_INDEX, 1, len(modes)))
    return prod, sp.Mul(*(mode_denominator(i, n) for i in modes))


def _with_products(expr: sp.Expr, modes: Sequence[int], n: int,
                   budget: float) -> tuple[sp.Expr, dict[sp.Basic, sp.Expr]]:
    r"""``expr`` with its factors ``D_1 .. D_j`` written ``\prod_{k=1}^{j} D_k(p)``.

    Only where ``expr`` does not fit ``budget`` as it is (the explicit
    factors of a step grow with ``j``; the product keeps every row of
    Summary 1 one constant width, as the paper's Eqs. 1-7 and 1-8 write
    them), and the factors are those of modes ``1 .. j``. Returns the
    expression to print and the definitions of its stand-in (empty if
    ``expr`` is kept).
    """
    modes = list(modes)
    if (len(modes) < 2 or modes != list(range(1, len(modes) + 1))
            or _width(tex(expr, n)) <= budget):
        return expr, {}
    prod, value = mode_product(modes, n)
    num, den = sp.fraction(expr)
    factors = [mode_denominator(i, n) for i in modes]
    for side in (num, den):
        args = list(sp.Mul.make_args(side))
        if all(f in args for f in factors):
            rest = sp.Mul(*(a for a in args if a not in factors))
            new = rest * prod
            out = new if side is num else num / new
            if out.xreplace({prod: value}) != expr:
                raise RuntimeError(f"mode product of {modes} lost a factor")
            return out, {prod: value}
    raise RuntimeError(f"the factors D_1 .. D_{len(modes)} are not in {expr}")


@cache
def _step_rows(st, n: int, section: str, eq: str, numerator: str,
               numerator_label: str, rf_name: str) -> tuple[Emitted, ...]:
    """The rows of one successive step: ``A_j``, ``B_j``, ``K_j``, ``(RF)_b``, ``N_j``.

    ``N_j = A_j + K_j B_j`` is the numerator the next step starts from.
    Summary 1 (tags 1-3 / 1-7) and B-1 (B1-1 / B1-2) print their steps alike;
    ``numerator`` names the step numerators (``N``, or ``Ntilde`` where
    Appendix B's ``N_{c_1}`` ... are the compensation's).
    """
    j = st.mode
    first = not st.included
    names = _StepNames(eq, None if first else j)
    A = sp.Function(f"A_{j}")(p)
    B = sp.Function(f"B_{j}")(p)
    K = sp.Symbol(f"K_{j}")
    Nj = sp.Function(f"{numerator}_{j}")(p)
    defs: dict[sp.Basic, sp.Expr] = {}
    A_expr = st.A
    if not first:
        N_prev = sp.Function(f"{numerator}_{st.included[-1]}")(p)
        A_expr = st.A.xreplace({st.N_prev: N_prev})
        if N_prev not in A_expr.atoms(sp.Function):
            raise RuntimeError(f"step {j}: A_j does not hold N_prev as a factor")
        defs[N_prev] = st.N_prev
    combo = A + K * B
    combo_tex = f"{tex(A, n)} + {tex(K * B, n)}"
    B_expr, B_defs = _with_products(st.B, st.included, n,
                                    BUDGET - _width(tex(B, n)))
    rf_row = f"{rf_name} = " rf"{tex(st.prefactor, n)} \left[{combo_tex}\right]"
    pre, pre_defs = _with_products(st.prefactor, st.included + (j,), n,
                                   BUDGET - _width(rf_row)
                                   + _width(tex(st.prefactor, n)))
    return (
        _definition_item(names.label("a"), tex(A, n), A_expr, n, section,
                         tag=names.tag("a"), definitions=defs, keys=(f"{eq}a",)),
        _definition_item(names.label("b"), tex(B, n), B_expr, n, section,
                         tag=names.tag("b"), definitions=B_defs, keys=(f"{eq}b",)),
        _definition_item(names.label("c"), tex(K, n), st.K, n, section,
                         tag=names.tag("c"), keys=(f"{eq}c",)),
        _item(names.label(""), sp.Mul(pre, combo, evaluate=False),
              rf"{tex(pre, n)} \left[{combo_tex}\right]",
              section, tag=names.tag(""), name=rf_name,
              definitions={A: st.A, B: st.B, K: st.K, **pre_defs}, keys=(eq,)),
        _definition_item(f"{numerator_label}_{j}", tex(Nj, n), combo, n, section,
                         definitions={A: st.A, B: st.B, K: st.K},
                         order=(A, K * B)),
    )


def _blocks_summary1(n: int) -> tuple[_Block, ...]:
    section = "1"
    s = booster_symbols()
    f = fig2_symbols(n)
    rf_name = rf"(RF)_b[{tex(s['delta'])}; \delta_c'']"
    total = rf_delta_c2(n)

    def path_index(term: sp.Expr) -> int:
        for i, sq in enumerate(f.S_q, start=1):
            if sq in term.free_symbols:
                return i
        return 0

    paths = sorted(sp.Add.make_args(total), key=path_index)
    blocks: list[_Block] = [
        r"\noindent The open-loop booster relating function with "
        r"$(PF)_{c_1} = (PF)_{c_3} = 1$, one path per mode:",
        _Env((_definition_item("1-1", rf_name, total, n, section, tag="1-1",
                               keys=("1-1",), order=paths),)),
    ]
    for st in successive(n):
        j = st.mode
        first = not st.included
        rows = _step_rows(st, n, section, "1-3" if first else "1-7", "N", "N",
                          rf_name)
        done = ", ".join(str(i) for i in st.included)
        plural = "s" if len(st.included) > 1 else ""
        where = (f"mode {j} added to the rigid body" if first
                 else f"mode $j = {j}$ added to mode{plural} {done}")
        blocks.append(rf"\noindent Step {j}: {where}.")
        blocks.append(_Env(rows))
    return tuple(blocks)


def summary1(n: int) -> str:
    """Equation Summary 1 for ``n`` modes as a LaTeX fragment.

    Eq. 1-1 as the sum of the paths of Fig. 3, then for each step ``j`` (mode
    ``j`` added to the modes before it) ``A_j``, ``B_j``, ``K_j`` in the Fig. 2
    symbols (tags 1-3a, b, c for the first step, 1-7a, b, c with ``j`` for the
    others), ``(RF)_b = prefactor [A_j + K_j B_j]`` (1-3, 1-7) and
    ``N_j = A_j + K_j B_j``, the numerator the next step starts from.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    str
    """
    return _render(_blocks_summary1(n))


def compensation_functions() -> Compensation:
    """Appendix B's ``(PF)_c1 = N_1/D_1``, ``(PF)_c3 = N_3/D_3`` as undefined functions.

    Printed ``N_{c_1}``, ``D_{c_1}``, ``N_{c_3}``, ``D_{c_3}`` (the paper's
    ``N_1, D_1, N_3, D_3``): ``D_k`` is a mode's denominator here.

    Returns
    -------
    booster_sym.symbolic.successive.Compensation
    """
    return Compensation(*(sp.Function(name)(p) for name in (
        "N_{c_1}", "D_{c_1}", "N_{c_3}", "D_{c_3}")))


def _blocks_B1(n: int) -> tuple[_Block, ...]:
    """Equation Summary B-1: the steps of Summary 1 with c1 and c3 (Appendix B)."""
    section = "B-1"
    s = booster_symbols()
    rf_name = rf"(RF)_b[{tex(s['delta'])}; \delta_c'']"
    comp = compensation_functions()
    blocks: list[_Block] = [
        r"\noindent With $(PF)_{c_1} = N_{c_1}(p)/D_{c_1}(p)$ in the rate-gyro "
        r"path and $(PF)_{c_3} = N_{c_3}(p)/D_{c_3}(p)$ in the integrating-gyro "
        r"path (the paper's $N_1/D_1$, $N_3/D_3$; here $D_k$ is mode $k$'s "
        r"denominator), $N_{c_1}(0)/D_{c_1}(0) = N_{c_3}(0)/D_{c_3}(0) = 1$; "
        r"$\tilde{N}_j$ is the numerator after step $j$ (the zeros found so "
        r"far)."]
    for st in successive(n, comp=comp):
        j = st.mode
        first = not st.included
        rows = _step_rows(st, n, section, "B1-1" if first else "B1-2", "Ntilde",
                          "B1.Ntilde", rf_name)
        where = ("mode 1 added to the rigid body" if first
                 else f"mode $j = {j}$ added")
        blocks.append(rf"\noindent Step {j}: {where}.")
        blocks.append(_Env(rows))
    return tuple(blocks)


def _all_blocks(n: int, sections: Sequence[str] | None = None
                ) -> list[tuple[str, tuple[_Block, ...]]]:
    """``(section key, blocks)`` of the document, in order (only ``sections``)."""
    build = {"A-1": lambda: _blocks_A1(n), "A-2": lambda: _blocks_A2(n),
             "fig2.exact": lambda: _blocks_fig2(n, "exact"),
             "fig2.approx": lambda: _blocks_fig2(n, "approx"),
             "1": lambda: _blocks_summary1(n),
             "B-1": lambda: _blocks_B1(n)}
    return [(key, make()) for key, make in build.items()
            if sections is None or key in sections]


def emitted(n: int) -> list[Emitted]:
    """Every item :func:`latex_document` prints for ``n`` modes, in order.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    list of Emitted
    """
    return [e for _, blocks in _all_blocks(n) for e in _items(blocks)]

