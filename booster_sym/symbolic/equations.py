"""Equation Summary A-1 as data: labelled equations made of tagged terms.

Each equation of Hofmann & Kezer's Equation Summary A-1 (flexible booster
equations of motion, Appendix A) is held as two tuples of :class:`Term`
objects, one per side, exactly as printed. Every term carries its physical
origin as a set of tags, so that the paper's simplifying assumptions can be
applied as named transformations over the tags
(:mod:`booster_sym.symbolic.assumptions`), never by typing the simplified equations in.

Tags
----
``inertia``         mass or inertia times acceleration of the body or a mode
``structure``       bending stiffness and structural damping
``aero``            aerodynamic force or moment (any ``qS`` term)
``gravity``         gravity (its component ``g cos(beta)`` along the trajectory)
``thrust``          force or moment of the engine thrust
``nozzle_inertia``  inertial reaction of the gimballed nozzle
``servo``           nozzle-actuator stiffness and damping
``actuator``        actuator drive
``kinematic``       geometric relation between motion variables
``bending``         contribution of a bending coordinate to a local motion
``sensor``          what a gyro measures
``via:<var>``       added by substituting the intermediate variable ``<var>``

Corrections of the machine-read text that are used here (recorded in
``booster_sym/paper/errata.toml``): in A1-6 and A1-7 the printed ``[l]`` is the
digit 1; in A1-10 the printed ``[rho]`` is the Laplace operator ``p``.

Correction of the physics (erratum ``A1-1-drag-sign``, kind ``physics``, shown by
``derivations/summary_A1.py`` from a multibody model): the axial force
``C_D qS`` (in the sense of ``T``, negative for drag, as in A1-3, A1-8 and
A1-9) acts along the centre line, which is rotated by ``w``; its normal
component is ``-C_D qS w``, as the thrust's is ``-T psi_g``. A1-1's ``w`` term is
therefore ``[(C_n_alpha - C_D) qS] w``; the print has ``+ C_D``. The printed
form stays available as ``equation_summary_A1(n, drag="printed")`` (and
:data:`DRAG_FORMS`), so that the paper's own A-1 can be reproduced.

``a_x`` (A1-2) is the along-track acceleration ``dV/dt`` of the centre of mass,
``(T + C_D qS)/m - g cos(beta)``, not the sensed ``(T + C_D qS)/m``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace

import sympy as sp

from booster_sym.symbolic.symbols import ModeSymbols, modes, p, symbol

__all__ = [
    "Term",
    "Equation",
    "EquationSummary",
    "equation_summary_A1",
    "booster_symbols",
    "I_E_expr",
    "l_i_expr",
    "INTERMEDIATES",
    "DRAG_FORMS",
    "drag_term_coefficient",
    "BEYOND_A1",
    "check_beyond",
    "beyond_symbols",
]


def booster_symbols() -> dict[str, sp.Symbol]:
    """The booster, nozzle, aero and variable symbols used by A-1, by name.

    Returns
    -------
    dict of str to sympy.Symbol
        The constants ``T`` ... ``g_cos_beta`` and the motion variables
        ``a_z`` ... ``theta_dot_ig``, keyed by glossary name; the mode symbols
        are not included (:func:`booster_sym.symbolic.symbols.modes`).
    """
    names = ("T m I l_g m_n l_n I_n omega_n zeta_n SR_rd CNa_qS CD_qS l_p V a_x "
             "g_cos_beta a_z alpha theta theta_bar v w u_g psi_g delta delta_a "
             "theta_dot_rg theta_dot_ig").split()
    return {n: symbol(n) for n in names}


def I_E_expr() -> sp.Expr:
    """``I_E = I_n + m_n l_n l_g`` (glossary).

    Returns
    -------
    sympy.Expr
        The nozzle's moment of inertia about the booster centre of mass as it
        enters A-1 (kg m^2).
    """
    s = booster_symbols()
    return s["I_n"] + s["m_n"] * s["l_n"] * s["l_g"]


def l_i_expr(M: ModeSymbols) -> sp.Expr:
    """``l_i = l_n phi_gi - (I_n / m_n) lambda_gi`` (glossary).

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        The length ``l_i`` (m) of the nozzle-inertia coupling of mode ``i``.
    """
    s = booster_symbols()
    return s["l_n"] * M.phi_g - s["I_n"] / s["m_n"] * M.lambda_g


INTERMEDIATES: tuple[str, ...] = ("v", "w", "u_g", "psi_g")
"""The intermediate variables eliminated between A-1 and A-2, in order."""

DRAG_FORMS: tuple[str, ...] = ("physics", "printed")
"""The forms of A1-1's ``w`` term: ``(C_n_alpha - C_D) qS`` (physics, default)
and ``(C_n_alpha + C_D) qS`` (as printed; erratum ``A1-1-drag-sign``)."""


BEYOND_A1: tuple[str, ...] = ("modal-aero", "pitch-damping")
"""Optional terms beyond A-1 (off by default; the full level only):

``"modal-aero"``
    the lumped normal force acting at the *deflected* centre of pressure: its
    generalized force ``phi_p_i N`` on each mode (A1-8_i), and the local angle
    of attack there, ``alpha + w - sum lambda_p_j q_j - sum phi_p_j p q_j / V``
    (the mode slopes turn the local centre line, the deflection rate is a
    plunge velocity), in A1-1, A1-3 and A1-8_i;
``"pitch-damping"``
    the aerodynamic moment ``Cmq_qSl p (theta + w)`` about the c.m. (A1-3): the
    pitch-damping derivative times the angular velocity of the rigid centre
    line.

Both are tagged ``aero`` (so the first assumption drops them with the rest of
the aerodynamics) and ``beyond:<name>``; both are derived from the multibody
model of ``derivations/summary_A1.py``. Their constants are
:func:`beyond_symbols`: ``phi_p_i``, ``lambda_p_i`` and ``Cmq_qSl``.
"""


def check_beyond(beyond: Iterable[str]) -> tuple[str, ...]:
    """Validate names of terms beyond A-1, in the order of :data:`BEYOND_A1`.

    Parameters
    ----------
    beyond : iterable of str
        Names from :data:`BEYOND_A1`, or ``"all"`` in place of the sequence.

    Returns
    -------
    tuple of str
        The distinct names, in :data:`BEYOND_A1` order.

    Raises
    ------
    ValueError
        For an unknown name.
    """
    names = set(BEYOND_A1) if beyond == "all" else set(beyond)
    unknown = sorted(names - set(BEYOND_A1))
    if unknown:
        raise ValueError(f"terms beyond A-1 must be among {BEYOND_A1}, got "
                         f"{unknown}")
    return tuple(k for k in BEYOND_A1 if k in names)


def beyond_symbols(n: int) -> dict[str, sp.Symbol]:
    """The constants of the terms beyond A-1 for ``n`` modes, by name.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    dict of str to sympy.Symbol
        ``Cmq_qSl`` and, per mode, ``phi_p_i``, ``lambda_p_i``.
    """
    out = {"Cmq_qSl": symbol("Cmq_qSl")}
    for M in modes(n):
        out[M.phi_p.name] = M.phi_p
        out[M.lambda_p.name] = M.lambda_p
    return out


def drag_term_coefficient(drag: str = "physics") -> sp.Expr:
    """The coefficient of ``w`` in A1-1 (the normal-force equation).

    Parameters
    ----------
    drag : {"physics", "printed"}, default "physics"
        ``"physics"``: ``(C_n_alpha - C_D) qS``, the normal force of the
        centre line's angle of attack plus the normal component ``-C_D qS w``
        of the axial force along the centre line rotated by ``w``;
        ``"printed"``: ``(C_n_alpha + C_D) qS`` as the report prints it.

    Returns
    -------
    sympy.Expr
        ``CNa_qS - CD_qS`` or ``CNa_qS + CD_qS`` (N/rad).

    Raises
    ------
    ValueError
        For any other ``drag``.
    """
    if drag not in DRAG_FORMS:
        raise ValueError(f"drag must be one of {DRAG_FORMS}, got {drag!r}")
    s = booster_symbols()
    sign = -1 if drag == "physics" else 1
    return s["CNa_qS"] + sign * s["CD_qS"]


@dataclass(frozen=True)
class Term:
    """One term ``coeff * var`` of an equation, with its physical origin.

    Attributes
    ----------
    coeff : sympy.Expr
        Coefficient, a rational function of ``p`` and the constants.
    var : sympy.Symbol
        The motion variable the term multiplies.
    origin : frozenset of str
        Tags naming the physical origin (see the module docstring).
    """

    coeff: sp.Expr
    var: sp.Symbol
    origin: frozenset[str]

    def __neg__(self) -> Term:
        return replace(self, coeff=-self.coeff)

    @property
    def expr(self) -> sp.Expr:
        """The term as one sympy expression."""
        return self.coeff * self.var

    def bending_mode(self) -> int | None:
        """Mode number if the term multiplies a bending coordinate ``q_i``.

        Returns
        -------
        int or None
            ``i`` for a term in ``q_i``, None for any other variable.
        """
        name = self.var.name
        if name.startswith("q_") and name[2:].isdigit():
            return int(name[2:])
        return None


def _t(coeff, var: sp.Symbol, *tags: str) -> Term:
    return Term(sp.sympify(coeff), var, frozenset(tags))


@dataclass(frozen=True)
class Equation:
    """A labelled linear equation ``sum(lhs) = sum(rhs)``.

    Attributes
    ----------
    label : str
        The paper's label, e.g. ``"A1-8_2"`` (mode 2 of Eq. A1-8).
    title : str
        The paper's heading for the equation.
    role : str
        ``"rigid"``, ``"definition"``, ``"mode"``, ``"nozzle"`` or ``"sensor"``.
    lhs, rhs : tuple of Term
        The two sides, term by term as printed.
    mode : int or None
        The bending mode of a mode equation.
    defines : sympy.Symbol or None
        For a definition (A1-4 ... A1-7, the second line of A1-10) the variable
        it defines; its left side is that variable alone.
    """

    label: str
    title: str
    role: str
    lhs: tuple[Term, ...]
    rhs: tuple[Term, ...]
    mode: int | None = None
    defines: sp.Symbol | None = None

    @property
    def terms(self) -> tuple[Term, ...]:
        """All terms as a residual ``sum(lhs) - sum(rhs) = 0``."""
        return self.lhs + tuple(-t for t in self.rhs)

    @property
    def variables(self) -> tuple[sp.Symbol, ...]:
        """Motion variables in order of first appearance."""
        seen: dict[sp.Symbol, None] = {}
        for t in self.terms:
            seen.setdefault(t.var, None)
        return tuple(seen)

    def coefficient(self, var: sp.Symbol) -> sp.Expr:
        """Total residual coefficient of ``var`` (zero if absent).

        Parameters
        ----------
        var : sympy.Symbol
            A motion variable.

        Returns
        -------
        sympy.Expr
            The sum of the coefficients of ``var`` in :attr:`terms` (right side
            negated), not simplified.
        """
        return sp.Add(*(t.coeff for t in self.terms if t.var == var))

    def coefficients(self) -> dict[sp.Symbol, sp.Expr]:
        """Residual coefficient of every variable, ``sum(c * var) = 0``.

        Returns
        -------
        dict of sympy.Symbol to sympy.Expr
            :meth:`coefficient` of each of :attr:`variables`, in their order.
        """
        return {v: self.coefficient(v) for v in self.variables}

    def as_eq(self) -> sp.Eq:
        """The equation as ``sympy.Eq`` with the sides as printed.

        Returns
        -------
        sympy.Eq
            Unevaluated ``Eq(sum(lhs), sum(rhs))``.
        """
        return sp.Eq(sp.Add(*(t.expr for t in self.lhs)),
                     sp.Add(*(t.expr for t in self.rhs)), evaluate=False)

    def solved(self, var: sp.Symbol) -> tuple[Term, ...]:
        """Terms of the expansion ``var = sum(...)`` obtained from this equation.

        Parameters
        ----------
        var : sympy.Symbol
            The variable to solve for.

        Returns
        -------
        tuple of Term
            The other terms, each coefficient divided by minus the coefficient
            of ``var`` and cancelled; origins are kept.

        Raises
        ------
        ValueError
            If ``var`` does not appear.
        """
        c = sp.cancel(self.coefficient(var))
        if c == 0:
            raise ValueError(f"{var} does not appear in {self.label}")
        return tuple(Term(sp.cancel(-t.coeff / c), t.var, t.origin)
                     for t in self.terms if t.var != var)

    def collected(self, principal: sp.Symbol | None = None) -> Equation:
        """Merge terms by variable: ``principal`` terms on the left, the rest right.

        Coefficients are cancelled to a polynomial ratio and collected in ``p``;
        merged terms carry the union of their origins. Terms whose coefficient
        is zero are removed.

        Parameters
        ----------
        principal : sympy.Symbol, optional
            The variable kept on the left side; default :meth:`principal`.

        Returns
        -------
        Equation
            A copy with one term per variable.
        """
        principal = principal if principal is not None else self.principal()
        lhs: list[Term] = []
        rhs: list[Term] = []
        for v in self.variables:
            ts = [t for t in self.terms if t.var == v]
            c = sp.cancel(sp.Add(*(t.coeff for t in ts)))
            if c == 0:
                continue
            origin = frozenset().union(*(t.origin for t in ts))
            if v == principal:
                lhs.append(Term(sp.collect(sp.expand(c), p), v, origin))
            else:
                rhs.append(Term(sp.collect(sp.expand(-c), p), v, origin))
        return replace(self, lhs=tuple(lhs), rhs=tuple(rhs))

    def principal(self) -> sp.Symbol:
        """The variable the equation is 'for': the first one on the left side.

        Returns
        -------
        sympy.Symbol
            :attr:`defines` for a definition, otherwise the variable of the
            first left-side term.
        """
        if self.defines is not None:
            return self.defines
        return self.lhs[0].var

    def substituted(self, var: sp.Symbol, expansion: Iterable[Term]) -> Equation:
        """Replace every term in ``var`` by ``coeff * expansion`` (tags merged).

        Parameters
        ----------
        var : sympy.Symbol
            The variable to eliminate.
        expansion : iterable of Term
            The terms of ``var = sum(expansion)``, e.g. from :meth:`solved`.

        Returns
        -------
        Equation
            A copy in which each term ``c * var`` becomes the terms
            ``c * e.coeff * e.var``, tagged with both origins and
            ``via:<var>``.
        """
        expansion = tuple(expansion)

        def expand_side(side: tuple[Term, ...]) -> tuple[Term, ...]:
            out: list[Term] = []
            for t in side:
                if t.var != var:
                    out.append(t)
                    continue
                for e in expansion:
                    out.append(Term(t.coeff * e.coeff, e.var,
                                    t.origin | e.origin | {f"via:{var}"}))
            return tuple(out)

        return replace(self, lhs=expand_side(self.lhs), rhs=expand_side(self.rhs))

    def without(self, dropped: Iterable[Term]) -> Equation:
        """The equation without the given terms (compared by equality).

        Parameters
        ----------
        dropped : iterable of Term
            Terms to remove from either side.

        Returns
        -------
        Equation
            A copy without them.
        """
        drop = list(dropped)
        return replace(self, lhs=tuple(t for t in self.lhs if t not in drop),
                       rhs=tuple(t for t in self.rhs if t not in drop))


@dataclass(frozen=True)
class EquationSummary:
    """An ordered set of labelled equations for ``n_modes`` bending modes.

    Attributes
    ----------
    name : str
        ``"A-1"``, ``"A-1 eliminated"``, ``"A-2"``, ...
    n_modes : int
        Number of bending modes.
    equations : tuple of Equation
        The equations, in the paper's order.
    history : tuple of str
        The transformations applied to reach this summary from A-1.
    dropped : tuple of (str, Term, str)
        Terms removed by assumptions: (equation label, term, assumption name).
    """

    name: str
    n_modes: int
    equations: tuple[Equation, ...]
    history: tuple[str, ...] = ()
    dropped: tuple[tuple[str, Term, str], ...] = field(default=())

    @property
    def labels(self) -> tuple[str, ...]:
        """Equation labels in order."""
        return tuple(e.label for e in self.equations)

    def __getitem__(self, label: str) -> Equation:
        for e in self.equations:
            if e.label == label:
                return e
        raise KeyError(f"no equation {label!r} in {self.name}; have {self.labels}")

    def __iter__(self):
        return iter(self.equations)

    def as_dict(self) -> Mapping[str, sp.Eq]:
        """``{label: sympy.Eq}``.

        Returns
        -------
        dict of str to sympy.Eq
            :meth:`Equation.as_eq` of every equation, in order.
        """
        return {e.label: e.as_eq() for e in self.equations}


def equation_summary_A1(n: int, drag: str = "physics",
                        beyond: Iterable[str] = ()) -> EquationSummary:
    """Equation Summary A-1 for ``n`` bending modes, every term tagged.

    Parameters
    ----------
    n : int
        Number of bending modes (0 for a rigid booster).
    drag : {"physics", "printed"}, default "physics"
        The form of A1-1's ``w`` term (:func:`drag_term_coefficient`):
        ``(C_n_alpha - C_D) qS`` as the physics gives it, or the printed
        ``(C_n_alpha + C_D) qS`` (erratum ``A1-1-drag-sign``).
    beyond : iterable of str, default ()
        Terms beyond A-1 to add (:data:`BEYOND_A1`), tagged ``aero`` and
        ``beyond:<name>``; none (the default) is the paper's A-1.

    Returns
    -------
    EquationSummary
        Equations ``A1-1`` ... ``A1-7``, ``A1-8_1`` ... ``A1-8_n``, ``A1-9``,
        ``A1-10.rg``, ``A1-10.ig`` and ``A1-10.bar`` (the second line of A1-10,
        defining ``theta_bar = theta + w``).
    """
    drag_w = drag_term_coefficient(drag)
    beyond = check_beyond(beyond)
    s = booster_symbols()
    T, m, I, l_g = s["T"], s["m"], s["I"], s["l_g"]
    m_n, l_n, I_n = s["m_n"], s["l_n"], s["I_n"]
    omega_n, zeta_n = s["omega_n"], s["zeta_n"]
    CNa, CD, l_p, V, a_x, gcb = (s[k] for k in
                                 ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta"))
    a_z, alpha, theta, theta_bar = s["a_z"], s["alpha"], s["theta"], s["theta_bar"]
    v, w, u_g, psi_g = s["v"], s["w"], s["u_g"], s["psi_g"]
    delta, delta_a = s["delta"], s["delta_a"]
    I_E = I_E_expr()
    ms = modes(n)

    eqs: list[Equation] = [
        Equation("A1-1", "Normal force equation", "rigid",
                 lhs=(_t(m, a_z, "inertia"),),
                 rhs=(_t(CNa, alpha, "aero"),
                      _t(-m * gcb, theta, "gravity"),
                      _t(drag_w, w, "aero"),
                      _t(-T, psi_g, "thrust"),
                      _t(-T, delta, "thrust"))),
        Equation("A1-2", "Components of normal acceleration", "rigid",
                 lhs=(_t(1, a_z, "kinematic"),),
                 rhs=(_t(V * p + a_x, alpha, "kinematic"),
                      _t(-V * p, theta, "kinematic"))),
        Equation("A1-3", "External moment equation", "rigid",
                 lhs=(_t(I * p**2, theta, "inertia"),),
                 rhs=(_t(-CNa * l_p, alpha, "aero"),
                      _t(CD, v, "aero"),
                      _t(-CNa * l_p, w, "aero"),
                      _t(T, u_g, "thrust"),
                      _t(-T * l_g, psi_g, "thrust"),
                      _t(-T * l_g, delta, "thrust"))),
        Equation("A1-4", "Deflection of centre line due to nozzle deflection",
                 "definition", lhs=(_t(m, v, "kinematic"),),
                 rhs=(_t(-l_n * m_n, delta, "nozzle_inertia"),), defines=v),
        Equation("A1-5", "Rotation of centre line due to nozzle deflection",
                 "definition", lhs=(_t(I, w, "kinematic"),),
                 rhs=(_t(-I_E, delta, "nozzle_inertia"),), defines=w),
        Equation("A1-6", "Deflection at the engine gimbal point", "definition",
                 lhs=(_t(1, u_g, "kinematic"),),
                 rhs=(_t(1, v, "kinematic"), _t(l_g, w, "kinematic"))
                 + tuple(_t(M.phi_g, M.q, "bending") for M in ms), defines=u_g),
        Equation("A1-7", "Slope at the engine gimbal point", "definition",
                 lhs=(_t(1, psi_g, "kinematic"),),
                 rhs=(_t(1, w, "kinematic"),)
                 + tuple(_t(-M.lambda_g, M.q, "bending") for M in ms),
                 defines=psi_g),
    ]
    for M in ms:
        eqs.append(Equation(
            f"A1-8_{M.i}", f"Generalized coordinate of bending mode {M.i}", "mode",
            lhs=(_t(m * p**2, M.q, "inertia"),
                 _t(2 * m * M.zeta * M.omega * p, M.q, "structure"),
                 _t(m * M.omega**2, M.q, "structure")),
            rhs=(_t(-T * M.lambda_g, v, "thrust"),
                 _t(-CD * M.lambda_g, v, "aero"),
                 _t(-T * M.phi_g, psi_g, "thrust"),
                 _t(-m_n * l_i_expr(M) * p**2, delta, "nozzle_inertia"),
                 _t(-T * M.phi_g, delta, "thrust")),
            mode=M.i))
    eqs.append(Equation(
        "A1-9", "Nozzle moment equation", "nozzle",
        lhs=(_t(I_n * p**2, delta, "inertia"),
             _t(2 * I_n * zeta_n * omega_n * p, delta, "servo"),
             _t(I_n * omega_n**2, delta, "servo")),
        rhs=(_t(omega_n**2 * I_n, delta_a, "actuator"),
             _t(-l_n * m_n, a_z, "nozzle_inertia"),
             _t(-I_E * p**2, theta, "nozzle_inertia"),
             _t(-l_n * m_n * gcb, theta, "gravity"),
             _t(T, v, "thrust"),
             _t(CD, v, "aero"),
             _t(-l_n * m_n * p**2, u_g, "nozzle_inertia"),
             _t(-I_n * p**2, psi_g, "nozzle_inertia"),
             _t(-(m_n * l_n / m) * T, psi_g, "thrust"),
             _t(-(m_n * l_n / m) * CD, psi_g, "aero"))))
    for gyro in ("rg", "ig"):
        out = s[f"theta_dot_{gyro}"]
        eqs.append(Equation(
            f"A1-10.{gyro}", f"Motion sensed by the {gyro} gyro", "sensor",
            lhs=(_t(1, out, "sensor"),),
            rhs=(_t(p, theta, "sensor"), _t(p, w, "sensor"))
            + tuple(_t(-p * M.lambda_(gyro), M.q, "bending", "sensor") for M in ms)))
    eqs.append(Equation(
        "A1-10.bar", "Rigid body centre line (nozzle deflected)", "sensor",
        lhs=(_t(1, theta_bar, "kinematic"),),
        rhs=(_t(1, theta, "kinematic"), _t(1, w, "kinematic")), defines=theta_bar))
    if beyond:
        extra = _beyond_terms(n, beyond)
        eqs = [replace(e, rhs=e.rhs + extra[e.label]) if e.label in extra else e
               for e in eqs]
    return EquationSummary("A-1", n, tuple(eqs))


def _beyond_terms(n: int, beyond: tuple[str, ...]) -> dict[str, tuple[Term, ...]]:
    """Right-side terms beyond A-1, by equation label (:data:`BEYOND_A1`).

    The forms are those of the multibody model of ``derivations/summary_A1.py``
    (``tests/scripts/test_neglected_terms.py`` compares them symbolically): the normal
    force at the deflected centre of pressure is ``N = C_n_alpha qS alpha_p``
    with ``alpha_p = alpha + w - sum lambda_p_j q_j + sum phi_p_j p q_j / V``;
    its part beyond A-1 enters A1-1 as itself and A1-3 times ``-l_p`` (as the
    printed ``C_n_alpha qS alpha`` terms), and all of ``N`` enters A1-8_i
    through ``phi_p_i``; the pitch-damping moment is ``Cmq_qSl p (theta + w)``.
    """
    s = booster_symbols()
    CNa, l_p, V = s["CNa_qS"], s["l_p"], s["V"]
    alpha, theta, w = s["alpha"], s["theta"], s["w"]
    ms = modes(n)
    out: dict[str, list[Term]] = {}
    if "modal-aero" in beyond:
        tags = ("aero", "beyond:modal-aero")
        # the local angle of attack's share beyond A-1, per unit CNa_qS
        local = [(-M.lambda_p + M.phi_p * p / V, M.q) for M in ms]
        out.setdefault("A1-1", []).extend(_t(CNa * c, q, *tags) for c, q in local)
        out.setdefault("A1-3", []).extend(
            _t(-CNa * l_p * c, q, *tags) for c, q in local)
        for M in ms:
            out.setdefault(f"A1-8_{M.i}", []).extend(
                [_t(M.phi_p * CNa, alpha, *tags), _t(M.phi_p * CNa, w, *tags)]
                + [_t(M.phi_p * CNa * c, q, *tags) for c, q in local])
    if "pitch-damping" in beyond:
        tags = ("aero", "beyond:pitch-damping")
        Cmq = symbol("Cmq_qSl")
        out.setdefault("A1-3", []).extend(
            [_t(Cmq * p, theta, *tags), _t(Cmq * p, w, *tags)])
    return {k: tuple(v) for k, v in out.items()}
