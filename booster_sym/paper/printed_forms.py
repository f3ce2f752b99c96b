"""The printed formulas of Hofmann & Kezer (1962), transcribed by hand.

This module is the *independent* reference against which the symbolic engine's
regenerated results are compared. Every item was entered by hand from the
machine-read text of the report (``/work/shared/paper/hofmann_kezer_1962.md``)
and checked against a derivation by hand from Equation Summary A-1 (the
derivations are in the comments at the bottom of this file). Nothing here is
computed by, or copied from, the engine.

Each :class:`PrintedForm` holds

* ``printed`` -- a literal sympy reading of what is printed. Symbols that exist
  only because the print (or its OCR) shows them are kept as plain, assumption-
  free symbols (see :func:`literal`), e.g. ``n`` for the misread ``m`` of
  Fig. 2, ``omega_bar_1`` for a misread ``a-bar_1 omega_1``;
* ``corrected`` -- the form that A-1 supports, where the print is judged
  wrong, else ``None``.

Conventions
-----------
* ``I_E`` and ``l_i`` are always written as their glossary definitions,
  ``I_E = I_n + m_n l_n l_g`` and ``l_i = l_n phi_gi - (I_n/m_n) lambda_gi``.
* Shorthands (``S_b[delta; theta'']``, ``omega_z0``, ``omega_zi``, ``a_bar_i``,
  ``S_b[delta; q_i]``) inside an item are expanded into primary symbols with the
  exact Fig. 2 definitions *as corrected here* (:func:`s_theta`,
  :func:`omega_z0_sq`, :func:`omega_z_sq`, :func:`a_bar`, :func:`s_q`), both in
  ``printed`` and in ``corrected``. So an item's ``printed`` differs from its
  ``corrected`` only by the misprints of that item's own line.
* Fig. 2 and glossary items and the items of Equation Summary 1 and Appendix B
  are expressions (the right-hand side of the printed line; the key names the
  left-hand side). Equation Summary A-2 items are ``sp.Eq`` built with
  ``evaluate=False``.
* Items of Equation Summary 1 that need a mode index use the added mode
  ``j = 2`` and the previously included mode ``1`` (Eqs. 1-1 .. 1-4 use mode 1),
  whatever ``n_modes`` is. ``N_prev(p)`` stands for "the (2n+1) zeros of
  (RF)_b[delta; delta_c''] for (n-1) modes"; Appendix B's compensation
  polynomials are ``N_1(p), D_1(p), N_3(p), D_3(p)``.
* Key ``"1-6"`` is an extra item (not in the original list of items) so that
  the misplaced product of Eq. 1-6 has a record.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from booster_sym.symbolic.symbols import ModeSymbols, mode, p, symbol

__all__ = [
    "PrintedForm",
    "forms",
    "literal",
    "i_e",
    "l_mode",
    "s_theta",
    "omega_z0_sq",
    "a_bar",
    "omega_z_sq",
    "s_q",
    "char_poly",
]


@dataclass(frozen=True)
class PrintedForm:
    """One printed formula of the report.

    Attributes
    ----------
    key : str
        Identifier, e.g. ``"fig2.S_theta"``; per-mode items carry the 1-based
        mode index (``"fig2.a_bar_1"``).
    where : str
        Where the formula is printed and what it is.
    printed_text : str
        The printed LaTeX exactly as in the machine-read text (multi-block
        items joined by a newline).
    printed : sympy.Basic
        Literal sympy reading of what is printed.
    corrected : sympy.Basic or None
        The corrected form where the print is judged wrong, else ``None``.
    note : str
        Why (OCR misread, report typo, ambiguity) and how shorthands were read.
    """

    key: str
    where: str
    printed_text: str
    printed: sp.Basic
    corrected: sp.Basic | None
    note: str

    @property
    def reference(self) -> sp.Basic:
        """The form to compare against: ``corrected`` if given, else ``printed``."""
        return self.printed if self.corrected is None else self.corrected


# --- primary symbols ------------------------------------------------------------

T = symbol("T")
m = symbol("m")
I_b = symbol("I")  # total inertia; NOT the imaginary unit
l_g = symbol("l_g")
m_n = symbol("m_n")
l_n = symbol("l_n")
I_n = symbol("I_n")
omega_n = symbol("omega_n")
zeta_n = symbol("zeta_n")
SR = symbol("SR_rd")
g_cos_beta = symbol("g_cos_beta")
V = symbol("V")
a_x = symbol("a_x")
a_z = symbol("a_z")
alpha = symbol("alpha")
theta = symbol("theta")
w = symbol("w")
delta = symbol("delta")
delta_a = symbol("delta_a")
theta_dot_rg = symbol("theta_dot_rg")
theta_dot_ig = symbol("theta_dot_ig")

N_prev = sp.Function("N_prev")(p)
N_1 = sp.Function("N_1")(p)
D_1 = sp.Function("D_1")(p)
N_3 = sp.Function("N_3")(p)
D_3 = sp.Function("D_3")(p)


def literal(name: str) -> sp.Symbol:
    r"""A symbol that exists only because the print (or its OCR) shows it.

    Plain and assumption-free, so it never equals a glossary symbol. Names used:
    ``n`` (Fig. 2 ``n l_g``; Eq. 1-7b exponent ``n-1``), ``T_phi_g_<i>``
    (``T_{\phi_{g_i}}``, a subscripted T), ``l_n<i>`` (``l_{ni}``),
    ``omega_bar_<i>``, ``sigma_bar_<i>``, ``alpha_bar_<i>``, ``lambda_1g_<i>``
    (``\lambda_{1g i}``), ``phi_theta_<i>``, ``lambda_theta_<i>``.

    Parameters
    ----------
    name : str
        The symbol's name, as listed above.

    Returns
    -------
    sympy.Symbol
        A symbol without assumptions.
    """
    return sp.Symbol(name)


# --- the shorthands, exact Fig. 2 forms as corrected ----------------------------


def i_e() -> sp.Expr:
    """``I_E = I_n + m_n l_n l_g`` (glossary).

    Returns
    -------
    sympy.Expr
        ``I_E`` (kg m^2) in primary symbols.
    """
    return I_n + m_n * l_n * l_g


def l_mode(M: ModeSymbols) -> sp.Expr:
    """``l_i = l_n phi_gi - (I_n/m_n) lambda_gi`` (glossary).

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        ``l_i`` (m) in primary symbols.
    """
    return l_n * M.phi_g - I_n / m_n * M.lambda_g


def s_theta() -> sp.Expr:
    """``S_b[delta; theta'']``, Fig. 2 exact form with ``n l_g`` read ``m l_g``.

    Returns
    -------
    sympy.Expr
        The rigid-body gain (1/s^2) in primary symbols.
    """
    return -(T * l_g / I_b) * (1 + m_n * l_n / (m * l_g))


def omega_z0_sq() -> sp.Expr:
    """``omega_z0^2 = -S_b[delta; theta''] I / I_E`` (Fig. 2).

    Returns
    -------
    sympy.Expr
        The rigid-body tail-wags-dog frequency squared (rad^2/s^2) in primary
        symbols.
    """
    return -s_theta() * I_b / i_e()


def a_bar(M: ModeSymbols) -> sp.Expr:
    """``a_bar_i = 1 - T phi_gi lambda_gi / (m omega_i^2)``.

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        The dimensionless ``a_bar_i`` in primary symbols.
    """
    return 1 - T * M.phi_g * M.lambda_g / (m * M.omega**2)


def _thrust_force(M: ModeSymbols) -> sp.Expr:
    """``T phi_gi (1 - I_E/I) - (T/m) lambda_gi m_n l_n``."""
    return T * M.phi_g * (1 - i_e() / I_b) - T / m * M.lambda_g * m_n * l_n


def omega_z_sq(M: ModeSymbols) -> sp.Expr:
    """``omega_zi^2`` of Fig. 2, exact, with ``l_ni`` read ``l_n``.

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        The mode's tail-wags-dog frequency squared (rad^2/s^2) in primary
        symbols.
    """
    return _thrust_force(M) / (m_n * l_mode(M))


def s_q(M: ModeSymbols) -> sp.Expr:
    """``S_b[delta; q_i]`` of Fig. 2, exact, with ``omega-bar_i`` read ``a_bar_i``.

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        The mode's static gain (m/rad) in primary symbols.
    """
    return -(_thrust_force(M) / (m * M.omega**2 * a_bar(M)))


def char_poly(M: ModeSymbols) -> sp.Expr:
    """``1 + 2 zeta_i p / (a_bar_i omega_i) + p^2 / (a_bar_i omega_i^2)``.

    Parameters
    ----------
    M : ModeSymbols
        The symbols of bending mode ``i``.

    Returns
    -------
    sympy.Expr
        The mode's characteristic polynomial in ``p``, normalized to 1 at
        ``p = 0``, with :func:`a_bar` expanded.
    """
    ab = a_bar(M)
    return 1 + 2 * M.zeta * p / (ab * M.omega) + p**2 / (ab * M.omega**2)


def _eq(lhs: sp.Expr, rhs: sp.Expr) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)


def _poly_lit(zeta: sp.Expr, a_lit: sp.Expr, omega: sp.Expr) -> sp.Expr:
    """``1 + 2 zeta p/(a omega) + p^2/(a omega^2)`` with a literal ``a``."""
    return 1 + 2 * zeta * p / (a_lit * omega) + p**2 / (a_lit * omega**2)


def _poly_bar(zeta: sp.Expr, omega_bar: sp.Expr) -> sp.Expr:
    """``1 + 2 zeta p/omega_bar + p^2/omega_bar^2`` as printed with omega-bar."""
    return 1 + 2 * zeta * p / omega_bar + p**2 / omega_bar**2


_SHORT = (
    "Shorthands (S_b[delta; theta''], omega_z0, omega_zi, a_bar_i, S_b[delta; q_i]) "
    "are expanded with the exact Fig. 2 forms as corrected in this file; I_E and "
    "l_i with their glossary definitions."
)


_TEXT: dict[str, str] = {
    "PF_N": (
        r"(PF)_n [\delta_a; \delta] = \frac{1}{\left(1 +"
        r" \frac{2\zeta_n}{\omega_n} p + \frac{p^2}{\omega_n^2}\right)}"
    ),
    "ZLINE": (
        r"S_b [\delta; \ddot{\theta}] = \frac{S_b [\delta; \ddot{\theta}]"
        r" I}{\omega_{z_0}^2} \quad \omega_{z_0}^2 = -\frac{S_b [\delta;"
        r" \ddot{\theta}] I}{I_E}"
    ),
    "RF_THETA": (
        r"(RF)_b [\delta; \ddot{\theta}] = \frac{S_b [\delta; \ddot{\theta}]"
        r" \left(1 + \frac{p^2}{\omega_{z_0}^2}\right)}{p^2}"
    ),
    "WZ": (
        r"\omega_{z_1}^2 = \frac{T_{\phi_{g_i}} \left(1 - \frac{I_E}{I}\right) -"
        r" \frac{T}{m} \lambda_{g_i} m_n l_{ni}}{m_n l_i} \approx"
        r" \frac{T_{\phi_{g_i}}}{m_n l_i}"
    ),
    "RF_Q": (
        r"(RF)_b [\delta; q_i] = \frac{S_b [\delta; q_i] \left(1 +"
        r" \frac{p^2}{\omega_{z_1}^2}\right)}{\left(1 +"
        r" \frac{2\zeta_i}{\bar{\omega}_i} p +"
        r" \frac{p^2}{\bar{\omega}_i^2}\right)}, \quad i=1, 2, 3"
    ),
    "L_I": (r"l_i = l_n \phi_{g_i} - \frac{I_n}{m_n} \lambda_{g_i}"),
    "I_E": (r"I_E = I_n + m_n l_n l_g"),
    "S_THETA": (
        r"S_b [\delta; \ddot{\theta}] = -\frac{T l_g}{I} \left(1 + \frac{m_n"
        r" l_n}{n l_g}\right) \approx -\frac{T l_g}{I}"
    ),
    "A_BAR": (
        r"\bar{\omega}_i = 1 - \frac{T_{\phi_{g_i}} \lambda_{g_i}}{m \omega_i^2}"
        r" \approx 1"
    ),
    "S_Q": (
        r"S_b [\delta; q_i] = -\left[ \frac{T_{\phi_{g_i}} \left(1 -"
        r" \frac{I_E}{I}\right) - \frac{T}{m} \lambda_{g_i} m_n l_n}{m \omega_i^2"
        r" \bar{\omega}_i} \right] \approx -\frac{T_{\phi_{g_i}}}{m \omega_i^2}"
    ),
    "E1_1": (
        r"(RF)_b[\delta; \delta_c^*] = \frac{S_b[\delta; \ddot{\theta}] \left(1 +"
        r" \frac{p^2}{\omega_{z_0}^2}\right)}{p^2} \left(1 + p (SR)_{rd}\right) +"
        r" \frac{\lambda_{1g1} S_b[\delta; q_1] \left(1 +"
        r" \frac{p^2}{\omega_{z_1}^2}\right)}{\left(1 +"
        r" \frac{2\zeta_1}{\bar{\sigma}_1 \omega_1} p + \frac{p^2}{\bar{\sigma}_1"
        r" \omega_1^2}\right)} \left(1 + p (SR)_{rd}"
        r" \frac{\lambda_{rg1}}{\lambda_{1g1}}\right) \quad (1-1)"
    ),
    "E1_3A": (
        r"A_1 = \left(1 + \frac{2\zeta_1}{\bar{\sigma}_1 \omega_1} p +"
        r" \frac{p^2}{\bar{\sigma}_1 \omega_1^2}\right) \left(1 +"
        r" \frac{p^2}{\omega_{z_0}^2}\right) (1 + (SR)_{rd} p) \quad (1-3a)"
    ),
    "E1_3B": (
        r"B_1 = p^2 \left( 1 + \frac{p^2}{\omega_{z1}^2} \right) \left( 1 +"
        r" (SR)_{rd} \frac{\lambda_{rg1}}{\lambda_{ig1}} p \right) \quad (1-3b)"
    ),
    "E1_3C": (
        r"K_1 = \frac{-\lambda_{ig1} S_b[\delta; q_1]}{S_b[\delta; \bar{\theta}]}"
        r" \quad (1-3c)"
    ),
    "E1_5A": (
        r"(RF)_b[\delta; \delta_c^*] \Big|_{\substack{\text{for first}"
        r" \\ \text{and second} \\ \text{modes}}} = (RF)_b[\delta; \delta_c^*]"
        r" \Big|_{\substack{\text{for first} \\ \text{mode}}} -"
        r" \frac{\lambda_{ig2} S_b[\delta; q_2] \left( 1 +"
        r" \frac{p^2}{\omega_{z2}^2} \right)}{\left( 1 +"
        r" \frac{2\zeta_1}{\bar{a}_2 \omega_2} p + \frac{p^2}{\bar{a}_2"
        r" \omega_2^2} \right)} \left( 1 + p (SR)_{rd}"
        r" \frac{\lambda_{rg2}}{\lambda_{ig2}} \right) \quad (1-5a)"
    ),
    "E1_6": (
        r"\begin{aligned} (RF)_{b[\delta; \delta_c^*]} \Big|_{\text{for } n"
        r" \text{ modes}} &= \frac{S_b[\delta; \theta]}{p^2 \prod_1^n \left(1 +"
        r" \frac{2\zeta_i}{\bar{a}_i \omega_i} p + \frac{p^2}{\bar{a}_i"
        r" \omega_i^2}\right)} \times \\ &\times \left[ \left( \begin{array}{l}"
        r" \text{the } (2n+1) \text{ zeros of} \\ (RF)_{b[\delta; \delta_c^*]}"
        r" \text{ for } (n-1) \text{ modes} \end{array} \right) \left(1 +"
        r" \frac{2\zeta_j}{\bar{a}_j \omega_j} p + \frac{p^2}{\bar{a}_j"
        r" \omega_j^2}\right) + \right. \\ &\quad \left. - \frac{\lambda_{1g_j}"
        r" S_b[\delta; q_j]}{S_b[\delta; \theta]} p^2 \left(1 +"
        r" \frac{p^2}{\omega_{z_j}^2}\right) \left(1 + (SR)_{rd}"
        r" \frac{\lambda_{rg_j}}{\lambda_{1g_j}} p\right) \right] \times"
        r" \\ &\times \prod_1^{n-1} \left(1 + \frac{2\zeta_i}{\bar{a}_i \omega_i}"
        r" p + \frac{p^2}{\bar{a}_i \omega_i^2}\right) \end{aligned} \quad (1-6)"
    ),
    "E1_7A": (
        r"A_j(p) = \left(1 + \frac{2\zeta_j}{\bar{\omega}_j} p +"
        r" \frac{p^2}{\bar{\omega}_j^2}\right) \times"
        "\n"
        r"\times [\text{the } (2n+1) \text{ zeros of } (RF)_b[\delta; \delta_c^n]"
        r" \text{ for } (n-1) \text{ modes}] \quad (1-7a)"
    ),
    "E1_7B": (
        r"B_j(p) = p^2 \left(1 + \frac{p^2}{\omega_{zj}^2}\right) \left(1 +"
        r" (SR)_{rd} \frac{\lambda_{rgj}}{\lambda_{igj}} p\right)^{n-1} \left(1 +"
        r" \frac{2\zeta_i}{\bar{\omega}_i} p +"
        r" \frac{p^2}{\bar{\omega}_i^2}\right) \quad (1-7b)"
    ),
    "E1_7C": (
        r"K_j = \frac{-\lambda_{igj} S_b[\delta; q_j]}{S_b[\delta; \bar{\theta}]}"
        r" \quad (1-7c)"
    ),
    "A2_1": (
        r"[m]a_z = -[mg \cos \beta] \theta - \left[ T \left( 1 - \frac{I_E}{I}"
        r" \right) \right] \delta \quad (A2-1)"
    ),
    "A2_2": (r"a_z = [Vp + a_x] \alpha - [Vp] \theta \quad (A2-2)"),
    "A2_3": (
        r"[I p^2] \theta = - \left[ T l_g \left( 1 + \frac{m_n l_n}{m l_g}"
        r" \right) \right] \delta \quad (A2-3)"
    ),
    "A2_4": (
        r"\begin{aligned} & \left[ m (p^2 + 2 \zeta_i \omega_i p + \omega_i^2) -"
        r" T \phi_{g_i} \lambda_{g_i} \right] q_i = \\ & \left[ T l_g"
        r" \lambda_{g_i} \frac{m_n l_n}{m l_g} - T \phi_{g_i} \left( 1 -"
        r" \frac{I_E}{I} \right) - p^2 m_n l_i \right] \delta \end{aligned} \quad"
        r" (A2-4)"
    ),
    "A2_5": (
        r"\begin{aligned} & \left[ I_n (p^2 + 2 \zeta_n \omega_n p + \omega_n^2)"
        r" - \frac{T l_g}{I} \left( 1 + \frac{m_n l_n}{m l_g} \right) I_E +"
        r" \right. \\ & \left. - p^2 \left( \frac{m_n^2 l_n^2}{m} +"
        r" \frac{I_E^2}{I} \right) \right] \delta = [I_n \omega_n^2] \delta_a"
        r" \end{aligned} \quad (A2-5)"
    ),
    "A2_6": (
        r"\begin{aligned} \dot{\theta}_{( )} &= \dot{\theta} - \left[ p"
        r" \frac{I_E}{I} \right] \delta - \sum_i [p \lambda_{( )}_i] q_i \\ &="
        r" \dot{\theta} - \sum_i [p \lambda_{( )}_i] q_i \end{aligned} \quad"
        r" (A2-6)"
    ),
    "B1_1A": (
        r"A_1(p) = (N_3 D_1 + p (SR)_{rd} N_1 D_3) \left(1 +"
        r" \frac{2\zeta_1}{\bar{\alpha}_1 \omega_1} p + \frac{p^2}{\bar{\alpha}_1"
        r" \omega_1^2}\right) \left(1 + \frac{p^2}{\omega_{z_0}^2}\right) \quad"
        r" (B1-1a)"
    ),
    "B1_1B": (
        r"B_1(p) = p^2 \left(N_3 D_1 + p (SR)_{rd}"
        r" \frac{\lambda_{rg1}}{\lambda_{ig1}} N_1 D_3\right) \left(1 +"
        r" \frac{p^2}{\omega_{z_1}^2}\right) \quad (B1-1b)"
    ),
    "B1_1C": (
        r"K_1 = \frac{-\lambda_{ig1} S_b[\delta; \theta]}{S_b[\delta; \theta]}"
        r" \quad (B1-1c)"
    ),
    "GL_A_BAR": (
        r"\bar{a}_i = 1 - \frac{T \phi_{\theta_i} \lambda_{\theta_i}}{m"
        r" \omega_i^2}"
    ),
    "GL_I_E": (r"I_E = I_n + m_n l_n l_g"),
    "GL_L_I": (r"l_i = l_n \phi_{g_i} - \frac{I_n}{m_n} \lambda_{g_i}"),
}


# --- Fig. 2 ---------------------------------------------------------------------


def _fig2_rigid() -> list[PrintedForm]:
    S = s_theta()
    wz0 = omega_z0_sq()
    n_lit = literal("n")
    return [
        PrintedForm(
            "fig2.S_theta",
            "Fig. 2, S_b[delta; theta''] (exact form)",
            _TEXT["S_THETA"],
            -(T * l_g / I_b) * (1 + m_n * l_n / (n_lit * l_g)),
            S,
            "Misprint (OCR or report): the denominator 'n l_g' is 'm l_g' (booster "
            "mass m). A2-3 prints m l_g and the derivation from A1-3 gives "
            "-(T l_g/I)(1 + m_n l_n/(m l_g)); 'n' is dimensionally impossible "
            "(no such symbol). Kept as the literal symbol n in printed.",
        ),
        PrintedForm(
            "fig2.S_theta.approx",
            "Fig. 2, S_b[delta; theta''] (approximate form)",
            _TEXT["S_THETA"],
            -T * l_g / I_b,
            None,
            "Correct: the exact form with m_n l_n << m l_g.",
        ),
        PrintedForm(
            "fig2.S_theta_line",
            "Fig. 2, garbled line 'S_b[delta; theta''] = S_b[delta; theta''] I / "
            "omega_z0^2' (beside the omega_z0^2 definition)",
            _TEXT["ZLINE"],
            _eq(S, S * I_b / wz0),
            _eq(I_b * w, S * I_b / wz0 * delta),
            "Garbled, cannot be read as printed: S_b = S_b I/omega_z0^2 would force "
            "omega_z0^2 = I (1/s^2 against kg m^2). The left-hand label is "
            "unreadable. The right-hand side, with omega_z0^2 = -S_b I/I_E from the "
            "same line, is S_b[delta; theta''] I/omega_z0^2 = -I_E: the coefficient "
            "of A1-5, [I] w = -[I_E] delta, i.e. the direct path w/delta = "
            "S_b/omega_z0^2 = -I_E/I that turns theta into theta_bar = theta + w "
            "and gives (RF)_b its (1 + p^2/omega_z0^2) zero (the same -I_E is the "
            "rigid-body inertial loading of the nozzle, the I_E theta'' term of "
            "A1-9/A2-5). Best reading (corrected): I w = S_b I/omega_z0^2 delta. "
            "In printed both sides are expanded, so it shows S_b = -I_E. " + _SHORT,
        ),
        PrintedForm(
            "fig2.omega_z0_sq",
            "Fig. 2, omega_z0^2 = -S_b[delta; theta''] I / I_E",
            _TEXT["ZLINE"],
            -S * I_b / i_e(),
            None,
            "Correct: theta_bar''/delta = S_b - p^2 I_E/I = S_b(1 + p^2/omega_z0^2) "
            "with omega_z0^2 = -S_b I/I_E. S_b is expanded with the corrected exact "
            "fig2.S_theta.",
        ),
        PrintedForm(
            "fig2.I_E",
            "Fig. 2, I_E",
            _TEXT["I_E"],
            I_n + m_n * l_n * l_g,
            None,
            "Correct; same as the glossary.",
        ),
        PrintedForm(
            "fig2.RF_theta_bar",
            "Fig. 2, (RF)_b[delta; theta''] = S_b (1 + p^2/omega_z0^2)/p^2 -- it "
            "relates delta to theta_bar: theta_bar/delta",
            _TEXT["RF_THETA"],
            S * (1 + p**2 / wz0) / p**2,
            None,
            "The value is right, but it is theta_bar/delta, not theta''/delta as "
            "the bracket label reads: by A2-3 theta''/delta = S_b (constant) and "
            "theta/delta = S_b/p^2; the gyros see theta_bar = theta + w = theta - "
            "(I_E/I) delta (A1-10, A2-6), and theta_bar/delta = S_b/p^2 - I_E/I = "
            "S_b(1 + p^2/omega_z0^2)/p^2. So the label's theta'' should read "
            "theta_bar (a label misprint only; corrected is None). " + _SHORT,
        ),
        PrintedForm(
            "fig2.PF_n",
            "Fig. 2, (PF)_n[delta_a; delta] = delta/delta_a",
            _TEXT["PF_N"],
            1 / (1 + 2 * zeta_n / omega_n * p + p**2 / omega_n**2),
            None,
            "Correct as the nozzle-actuator block alone. The rigid-body inertial "
            "loading kept in A2-5 (-(T l_g/I)(1 + m_n l_n/(m l_g)) I_E and "
            "-p^2(m_n^2 l_n^2/m + I_E^2/I)) is not in this block: Fig. 1 draws it as "
            "a separate path (item 4) and the main text neglects such reaction "
            "torques in Fig. 2.",
        ),
    ]


def _fig2_mode(M: ModeSymbols) -> list[PrintedForm]:
    i = M.i
    t_lit = literal(f"T_phi_g_{i}")
    wbar = literal(f"omega_bar_{i}")
    lni = literal(f"l_n{i}")
    li = l_mode(M)
    ie = i_e()
    t_note = (
        "'T_{phi_{g_i}}' is T phi_gi with phi set as a subscript by the OCR "
        f"(literal symbol T_phi_g_{i} in printed)."
    )
    return [
        PrintedForm(
            f"fig2.l_{i}",
            f"Fig. 2, l_i for mode {i}",
            _TEXT["L_I"],
            l_n * M.phi_g - I_n / m_n * M.lambda_g,
            None,
            "Correct; same as the glossary.",
        ),
        PrintedForm(
            f"fig2.a_bar_{i}",
            f"Fig. 2, a_bar_i for mode {i} (left side printed as omega-bar_i)",
            _TEXT["A_BAR"],
            1 - t_lit * M.lambda_g / (m * M.omega**2),
            a_bar(M),
            "OCR: the left side reads omega-bar_i; it is a_bar_i (glossary; Eqs. "
            "1-4..1-6 print a-bar). " + t_note + " Derivation: the constant of "
            "A2-4's left side is m omega_i^2 - T phi_gi lambda_gi = m omega_i^2 "
            "a_bar_i.",
        ),
        PrintedForm(
            f"fig2.a_bar_{i}.approx",
            f"Fig. 2, a_bar_i for mode {i} (approximate form)",
            _TEXT["A_BAR"],
            sp.Integer(1),
            None,
            "Correct: T phi_gi lambda_gi << m omega_i^2.",
        ),
        PrintedForm(
            f"fig2.omega_z_sq_{i}",
            f"Fig. 2, omega_zi^2 for mode {i} (exact form; label printed "
            "omega_{z_1})",
            _TEXT["WZ"],
            (t_lit * (1 - ie / I_b) - T / m * M.lambda_g * m_n * lni) / (m_n * li),
            omega_z_sq(M),
            "Misreads: (a) 'l_{ni}' is l_n (there is no mode-indexed nozzle length; "
            "S_b[delta; q_i] on the same figure and A2-4 have l_n); (b) "
            + t_note
            + " (c) the label omega_{z_1} is omega_{z_i} (the line serves i = 1, 2, "
            "3). Derivation: the numerator of A2-4 is T lambda_gi m_n l_n/m - "
            "T phi_gi(1 - I_E/I) - p^2 m_n l_i = -X_i (1 + p^2/omega_zi^2) with "
            "X_i = T phi_gi(1 - I_E/I) - (T/m) lambda_gi m_n l_n, so omega_zi^2 = "
            "X_i/(m_n l_i).",
        ),
        PrintedForm(
            f"fig2.omega_z_sq_{i}.approx",
            f"Fig. 2, omega_zi^2 for mode {i} (approximate form)",
            _TEXT["WZ"],
            t_lit / (m_n * li),
            T * M.phi_g / (m_n * li),
            t_note + " Approximation I_E/I << 1 and (T/m) lambda_gi m_n l_n "
            "negligible.",
        ),
        PrintedForm(
            f"fig2.S_q_{i}",
            f"Fig. 2, S_b[delta; q_i] for mode {i} (exact form)",
            _TEXT["S_Q"],
            -(
                (t_lit * (1 - ie / I_b) - T / m * M.lambda_g * m_n * l_n)
                / (m * M.omega**2 * wbar)
            ),
            s_q(M),
            "OCR: omega-bar_i in the denominator is a_bar_i (literal symbol "
            f"omega_bar_{i} in printed). " + t_note + " Derivation: A2-4 divided by "
            "its constant m omega_i^2 a_bar_i gives the static gain "
            "-X_i/(m omega_i^2 a_bar_i).",
        ),
        PrintedForm(
            f"fig2.S_q_{i}.approx",
            f"Fig. 2, S_b[delta; q_i] for mode {i} (approximate form)",
            _TEXT["S_Q"],
            -t_lit / (m * M.omega**2),
            -T * M.phi_g / (m * M.omega**2),
            t_note + " Approximation a_bar_i ~ 1, I_E/I << 1, lambda term negligible.",
        ),
        PrintedForm(
            f"fig2.RF_q_{i}",
            f"Fig. 2, (RF)_b[delta; q_i] = q_i/delta for mode {i}",
            _TEXT["RF_Q"],
            s_q(M) * (1 + p**2 / omega_z_sq(mode(1))) / _poly_bar(M.zeta, wbar),
            s_q(M) * (1 + p**2 / omega_z_sq(M)) / char_poly(M),
            "Misprints: (a) omega_{z_1} in the numerator is omega_{z_i} (the line "
            "says i = 1, 2, 3; printed keeps mode 1's omega_z1 for every i); (b) "
            "the factor 1 + 2 zeta_i p/omega-bar_i + p^2/omega-bar_i^2 is "
            "1 + 2 zeta_i p/(a_bar_i omega_i) + p^2/(a_bar_i omega_i^2): the OCR "
            "merged 'a-bar_i omega_i' into 'omega-bar_i' (Eqs. 1-1..1-6 print "
            "a-bar_i omega_i). Reading omega-bar_i as the thrusting frequency "
            "omega_i sqrt(a_bar_i) fits the p^2 term but not the zeta term. "
            "Derivation: A2-4 gives q_i/delta = -X_i(1 + p^2/omega_zi^2)/"
            "(m omega_i^2 a_bar_i [1 + 2 zeta_i p/(a_bar_i omega_i) + "
            "p^2/(a_bar_i omega_i^2)]). " + _SHORT,
        ),
    ]


# --- Glossary -------------------------------------------------------------------


def _glossary(n_modes: int) -> list[PrintedForm]:
    out = [
        PrintedForm(
            "glossary.I_E",
            "Glossary, I_E",
            _TEXT["GL_I_E"],
            I_n + m_n * l_n * l_g,
            None,
            "Correct (definition).",
        )
    ]
    for i in range(1, n_modes + 1):
        M = mode(i)
        out += [
            PrintedForm(
                f"glossary.a_bar_{i}",
                f"Glossary, a_bar_i for mode {i}",
                _TEXT["GL_A_BAR"],
                1
                - T
                * literal(f"phi_theta_{i}")
                * literal(f"lambda_theta_{i}")
                / (m * M.omega**2),
                a_bar(M),
                "OCR: phi_{theta_i}, lambda_{theta_i} are phi_{g_i}, lambda_{g_i} "
                "(gimbal station), as in Fig. 2 and A2-4 (the thrust acts at the "
                "gimbal). Kept as literal symbols in printed.",
            ),
            PrintedForm(
                f"glossary.l_{i}",
                f"Glossary, l_i for mode {i}",
                _TEXT["GL_L_I"],
                l_n * M.phi_g - I_n / m_n * M.lambda_g,
                None,
                "Correct (definition).",
            ),
        ]
    return out


# --- Equation Summary A-2 -------------------------------------------------------


def _summary_a2(n_modes: int) -> list[PrintedForm]:
    ie = i_e()
    ms = [mode(i) for i in range(1, n_modes + 1)]
    out = [
        PrintedForm(
            "A2-1",
            "Equation Summary A-2, normal force equation (A2-1)",
            _TEXT["A2_1"],
            _eq(m * a_z, -m * g_cos_beta * theta - T * (1 - ie / I_b) * delta),
            None,
            "Correct: A1-1 without aerodynamics; -T psi_g with psi_g = w "
            "(bending coupling neglected) = -(I_E/I) delta gives T (I_E/I) delta.",
        ),
        PrintedForm(
            "A2-2",
            "Equation Summary A-2, components of normal acceleration (A2-2)",
            _TEXT["A2_2"],
            _eq(a_z, (V * p + a_x) * alpha - V * p * theta),
            None,
            "Correct: identical to A1-2 (kinematics).",
        ),
        PrintedForm(
            "A2-3",
            "Equation Summary A-2, external moment equation (A2-3)",
            _TEXT["A2_3"],
            _eq(I_b * p**2 * theta, -T * l_g * (1 + m_n * l_n / (m * l_g)) * delta),
            None,
            "Correct: A1-3 without aerodynamics, T u_g - T l_g psi_g = T v.",
        ),
    ]
    for M in ms:
        out.append(
            PrintedForm(
                f"A2-4_{M.i}",
                f"Equation Summary A-2, generalized coordinate of mode {M.i} (A2-4)",
                _TEXT["A2_4"],
                _eq(
                    (
                        m * (p**2 + 2 * M.zeta * M.omega * p + M.omega**2)
                        - T * M.phi_g * M.lambda_g
                    )
                    * M.q,
                    (
                        T * l_g * M.lambda_g * m_n * l_n / (m * l_g)
                        - T * M.phi_g * (1 - ie / I_b)
                        - p**2 * m_n * l_mode(M)
                    )
                    * delta,
                ),
                None,
                "Correct: A1-8 with v, w eliminated and the other modes' q_k in "
                "psi_g dropped (sympy cancels l_g in T l_g lambda m_n l_n/(m l_g)).",
            )
        )
    out.append(
        PrintedForm(
            "A2-5",
            "Equation Summary A-2, nozzle moment equation (A2-5)",
            _TEXT["A2_5"],
            _eq(
                (
                    I_n * (p**2 + 2 * zeta_n * omega_n * p + omega_n**2)
                    - T * l_g / I_b * (1 + m_n * l_n / (m * l_g)) * ie
                    - p**2 * (m_n**2 * l_n**2 / m + ie**2 / I_b)
                )
                * delta,
                I_n * omega_n**2 * delta_a,
            ),
            None,
            "Correct ('+ -' is a line break). Derived from A1-9 with a_z from A2-1, "
            "theta'' from A2-3, v, w, u_g, psi_g eliminated, bending terms dropped: "
            "the thrust and gravity terms cancel.",
        )
    )
    for gyro, lhs in (("rg", theta_dot_rg), ("ig", theta_dot_ig)):
        out.append(
            PrintedForm(
                f"A2-6.{gyro}",
                f"Equation Summary A-2, motion sensed by the {gyro} gyro (A2-6, "
                "first line, theta-dot = p theta)",
                _TEXT["A2_6"],
                _eq(
                    lhs,
                    p * theta
                    - p * ie / I_b * delta
                    - sum((p * M.lambda_(gyro) * M.q for M in ms), sp.Integer(0)),
                ),
                None,
                "First line taken, theta-dot = p theta; correct (A1-10 with "
                "w = -(I_E/I) delta). The second line prints theta-dot where it "
                "must be theta_bar-dot = p theta_bar (the bar is lost; A1-10's "
                "second line has it).",
            )
        )
    return out


# --- Equation Summary 1 ---------------------------------------------------------


def _summary_1() -> list[PrintedForm]:
    M1, M2 = mode(1), mode(2)
    S = s_theta()
    wz0, wz1, wz2 = omega_z0_sq(), omega_z_sq(M1), omega_z_sq(M2)
    sq1, sq2 = s_q(M1), s_q(M2)
    d1, d2 = char_poly(M1), char_poly(M2)
    lam1g1 = literal("lambda_1g_1")
    lam1g2 = literal("lambda_1g_2")
    sig1 = literal("sigma_bar_1")
    n_lit = literal("n")
    rigid = S * (1 + p**2 / wz0) / p**2 * (1 + p * SR)
    return [
        PrintedForm(
            "1-1",
            "Equation Summary 1, Eq. 1-1: (RF)_b[delta; delta_c''] with the rigid "
            "body and mode 1 (right side)",
            _TEXT["E1_1"],
            rigid
            + lam1g1
            * sq1
            * (1 + p**2 / wz1)
            / _poly_lit(M1.zeta, sig1, M1.omega)
            * (1 + p * SR * M1.lambda_rg / lam1g1),
            rigid
            - M1.lambda_ig
            * sq1
            * (1 + p**2 / wz1)
            / d1
            * (1 + p * SR * M1.lambda_rg / M1.lambda_ig),
            "Three defects: (a) the mode term has '+' but must have '-': the gyros "
            "sense theta_bar - sum lambda q_i (A1-10, A2-6); Eq. 1-2 ('+ -p^2'), "
            "1-3c (K_1 = -lambda_ig1 ...) and 1-5a/b all carry the minus (report "
            "typo or a minus lost by the OCR); (b) lambda_{1g1} is lambda_{ig1} "
            "(OCR 'i' -> '1', both places); (c) sigma-bar_1 is a_bar_1 (OCR). "
            "Reference: with (PF)_c1 = (PF)_c3 = 1 the loop signal per S_oc is "
            "delta_c'' = theta_ig + (SR)_rd theta_dot_rg. " + _SHORT,
        ),
        PrintedForm(
            "1-3a",
            "Equation Summary 1, Eq. 1-3a: A_1(p)",
            _TEXT["E1_3A"],
            _poly_lit(M1.zeta, sig1, M1.omega) * (1 + p**2 / wz0) * (1 + SR * p),
            d1 * (1 + p**2 / wz0) * (1 + SR * p),
            "OCR: sigma-bar_1 is a_bar_1 (1-4 prints a-bar_1). " + _SHORT,
        ),
        PrintedForm(
            "1-3b",
            "Equation Summary 1, Eq. 1-3b: B_1(p)",
            _TEXT["E1_3B"],
            p**2 * (1 + p**2 / wz1) * (1 + SR * M1.lambda_rg / M1.lambda_ig * p),
            None,
            "Correct. " + _SHORT,
        ),
        PrintedForm(
            "1-3c",
            "Equation Summary 1, Eq. 1-3c: K_1",
            _TEXT["E1_3C"],
            -M1.lambda_ig * sq1 / S,
            None,
            "Correct. The denominator S_b[delta; theta_bar] is the sensitivity of "
            "(RF)_b[delta; theta_bar] = S_b[delta; theta''](1 + p^2/omega_z0^2)/p^2, "
            "i.e. S_b[delta; theta''] (Eq. 1-2 writes theta''). " + _SHORT,
        ),
        PrintedForm(
            "1-5a",
            "Equation Summary 1, Eq. 1-5a: the term added for mode 2 (with its sign)",
            _TEXT["E1_5A"],
            -M2.lambda_ig
            * sq2
            * (1 + p**2 / wz2)
            / _poly_lit(M1.zeta, a_bar(M2), M2.omega)
            * (1 + p * SR * M2.lambda_rg / M2.lambda_ig),
            -M2.lambda_ig
            * sq2
            * (1 + p**2 / wz2)
            / d2
            * (1 + p * SR * M2.lambda_rg / M2.lambda_ig),
            "Misprint: zeta_1 in the mode-2 characteristic factor is zeta_2 (the "
            "a-bar_2, omega_2 beside it; 1-5b has zeta_j). The sign '-' is right. "
            + _SHORT,
        ),
        PrintedForm(
            "1-6",
            "Equation Summary 1, Eq. 1-6: (RF)_b for n = 2 modes, mode j = 2 added "
            "to mode 1; N_prev(p) = the (2n+1) zeros for mode 1 (extra item)",
            _TEXT["E1_6"],
            S
            / (p**2 * d1 * d2)
            * (
                N_prev * d2
                - lam1g2
                * sq2
                / S
                * p**2
                * (1 + p**2 / wz2)
                * (1 + SR * M2.lambda_rg / lam1g2 * p)
            )
            * d1,
            S
            / (p**2 * d1 * d2)
            * (
                N_prev * d2
                - M2.lambda_ig
                * sq2
                / S
                * p**2
                * (1 + p**2 / wz2)
                * (1 + SR * M2.lambda_rg / M2.lambda_ig * p)
                * d1
            ),
            "Misprints: (a) the product over the n-1 previously included modes "
            "multiplies only the mode-j term, not the whole bracket (printed after "
            "the closing bracket; sympy then cancels it against the prefactor); "
            "over the common denominator p^2 prod_1^n D_i the (n-1)-mode part "
            "brings D_j and the mode-j part brings prod_(i != j) D_i, as B_j of "
            "1-7b shows; (b) lambda_{1g_j} is lambda_{ig_j}; (c) S_b[delta; theta] "
            "is S_b[delta; theta'']. " + _SHORT,
        ),
        PrintedForm(
            "1-7a",
            "Equation Summary 1, Eq. 1-7a: A_j(p) for j = 2 after mode 1",
            _TEXT["E1_7A"],
            _poly_bar(M2.zeta, literal("omega_bar_2")) * N_prev,
            d2 * N_prev,
            "OCR: omega-bar_j is a_bar_j omega_j (a_bar_j omega_j^2 in the p^2 "
            "term), cf. 1-6 which prints a-bar_j omega_j. N_prev(p) = the (2n+1) "
            "zeros for the n-1 modes already included (for mode 1: A_1 + K_1 B_1). "
            + _SHORT,
        ),
        PrintedForm(
            "1-7b",
            "Equation Summary 1, Eq. 1-7b: B_j(p) for j = 2, product over the "
            "previously included mode 1",
            _TEXT["E1_7B"],
            p**2
            * (1 + p**2 / wz2)
            * (1 + SR * M2.lambda_rg / M2.lambda_ig * p) ** (n_lit - 1)
            * _poly_bar(M1.zeta, literal("omega_bar_1")),
            p**2 * (1 + p**2 / wz2) * (1 + SR * M2.lambda_rg / M2.lambda_ig * p) * d1,
            "Defects: (a) the exponent n-1 on (1 + SR lambda_rgj/lambda_igj p) is "
            "the upper limit of the product prod_(i=1, i != j)^(n-1) over the "
            "previously included modes, set as an exponent (1-6 has prod_1^(n-1); "
            "the example's step 6 counts in B_2 2n-2 roots of the included modes "
            "and ONE root from the lambda_rg/lambda_ig factor); (b) the product "
            "sign is missing before the free-index factor (1 + 2 zeta_i ...); "
            "(c) omega-bar_i is a_bar_i omega_i. Printed keeps n as a literal "
            "symbol and the single factor for i = 1; with n = 2 the exponent alone "
            "would be harmless. " + _SHORT,
        ),
        PrintedForm(
            "1-7c",
            "Equation Summary 1, Eq. 1-7c: K_j for j = 2",
            _TEXT["E1_7C"],
            -M2.lambda_ig * sq2 / S,
            None,
            "Correct; S_b[delta; theta_bar] is S_b[delta; theta''] as in 1-3c. "
            + _SHORT,
        ),
    ]


# --- Appendix B -----------------------------------------------------------------


def _appendix_b() -> list[PrintedForm]:
    M1 = mode(1)
    S = s_theta()
    return [
        PrintedForm(
            "B1-1a",
            "Equation Summary B-1, Eq. B1-1a: A_1(p) with compensation",
            _TEXT["B1_1A"],
            (N_3 * D_1 + p * SR * N_1 * D_3)
            * _poly_lit(M1.zeta, literal("alpha_bar_1"), M1.omega)
            * (1 + p**2 / omega_z0_sq()),
            (N_3 * D_1 + p * SR * N_1 * D_3)
            * char_poly(M1)
            * (1 + p**2 / omega_z0_sq()),
            "OCR: alpha-bar_1 is a_bar_1. " + _SHORT,
        ),
        PrintedForm(
            "B1-1b",
            "Equation Summary B-1, Eq. B1-1b: B_1(p) with compensation",
            _TEXT["B1_1B"],
            p**2
            * (N_3 * D_1 + p * SR * M1.lambda_rg / M1.lambda_ig * N_1 * D_3)
            * (1 + p**2 / omega_z_sq(M1)),
            None,
            "Correct. " + _SHORT,
        ),
        PrintedForm(
            "B1-1c",
            "Equation Summary B-1, Eq. B1-1c: K_1 with compensation",
            _TEXT["B1_1C"],
            -M1.lambda_ig * S / S,
            -M1.lambda_ig * s_q(M1) / S,
            "Misprint: the numerator S_b[delta; theta] must be S_b[delta; q_1] "
            "(cf. 1-3c and B1-2c); as printed S_b cancels and K_1 = -lambda_ig1. "
            + _SHORT,
        ),
    ]


def forms(n_modes: int = 2) -> dict[str, PrintedForm]:
    """The printed forms, keyed by item.

    Parameters
    ----------
    n_modes : int
        Number of bending modes for the per-mode items (Fig. 2, glossary, A2-4)
        and the sums of A2-6. Equation Summary 1 and Appendix B items always
        use modes 1 and 2 (added mode j = 2 after mode 1).

    Returns
    -------
    dict of str to PrintedForm
        Every transcribed item, by its key (``"fig2.S_theta"``, ``"A2-5"``,
        ``"1-7b"``, ...).

    Raises
    ------
    ValueError
        If ``n_modes < 1``, or two items share a key.
    """
    if n_modes < 1:
        raise ValueError(f"n_modes must be >= 1, got {n_modes}")
    items: list[PrintedForm] = []
    items += _fig2_rigid()
    for i in range(1, n_modes + 1):
        items += _fig2_mode(mode(i))
    items += _glossary(n_modes)
    items += _summary_a2(n_modes)
    items += _summary_1()
    items += _appendix_b()
    out = {f.key: f for f in items}
    if len(out) != len(items):
        raise RuntimeError("duplicate printed-form keys")
    return out


# =================================================================================
# Derivations by hand, from Equation Summary A-1
# =================================================================================
#
# Assumed fixes to A-1 itself: in A1-6 and A1-7 the "[l]" before v and w is the
# digit 1; in A1-10 "[rho]" is p. Assumptions: aerodynamics neglected
# (C_N_alpha qS = C_D qS = 0); thrust couplings of bending with the rigid body
# (the q_k in u_g, psi_g of A1-1, A1-3) and among modes (q_k, k != i, in A1-8)
# neglected; bending/nozzle couplings (q_k in A1-9) neglected.
#
# A1-4, A1-5:  v = -(l_n m_n/m) delta,   w = -(I_E/I) delta.
# A1-6, A1-7:  u_g = v + l_g w + sum phi_gk q_k,   psi_g = w - sum lambda_gk q_k.
#
# (D1) Rigid body, A1-3: I p^2 theta = T u_g - T l_g psi_g - T l_g delta
#        = T v + T l_g w - T l_g w - T l_g delta = -T l_g (1 + m_n l_n/(m l_g)) delta
#      => S_b[delta; theta''] = theta''/delta = -(T l_g/I)(1 + m_n l_n/(m l_g)).
#      fig2.S_theta prints "n l_g": must be m l_g (A2-3 agrees).
#
# (D2) Gyro signal, A1-10: theta_dot_() = p theta + p w - sum p lambda_()k q_k
#        = p theta_bar - sum p lambda_()k q_k,  theta_bar = theta - (I_E/I) delta.
#      theta_bar/delta = S_b/p^2 - I_E/I = (S_b/p^2)(1 + p^2/omega_z0^2),
#      omega_z0^2 = -S_b I/I_E.  So the printed (RF)_b[delta; theta''] of Fig. 2
#      is theta_bar/delta (label only). A2-6's second line must read theta_bar-dot.
#      Garbled line fig2.S_theta_line: S_b I/omega_z0^2 = -I_E = the A1-5
#      coefficient ([I] w = -[I_E] delta, i.e. w/delta = S_b/omega_z0^2); the
#      left-hand label cannot be read; S_b = S_b I/omega_z0^2 is impossible.
#
# (D3) Mode i, A1-8 (aero off, other modes dropped from psi_g):
#      m(p^2 + 2 zeta_i omega_i p + omega_i^2) q_i
#        = -T lambda_gi v - T phi_gi (w - lambda_gi q_i)
#          - (m_n l_i p^2 + T phi_gi) delta
#      [m(p^2 + 2 zeta_i omega_i p + omega_i^2) - T phi_gi lambda_gi] q_i
#        = [(T/m) lambda_gi m_n l_n - T phi_gi (1 - I_E/I) - p^2 m_n l_i] delta
#      (= A2-4)
#      Left constant: m omega_i^2 - T phi_gi lambda_gi = m omega_i^2 a_bar_i,
#        a_bar_i = 1 - T phi_gi lambda_gi/(m omega_i^2)
#        -> fig2.a_bar_i (printed left side omega-bar_i; "T_{phi_gi}" = T phi_gi)
#        -> glossary.a_bar_i (phi_theta, lambda_theta are phi_g, lambda_g).
#      Left side / (m omega_i^2 a_bar_i) = 1 + 2 zeta_i p/(a_bar_i omega_i)
#        + p^2/(a_bar_i omega_i^2)  =: D_i(p)
#      (natural frequency omega_i sqrt(a_bar_i))
#        -> every "omega-bar_i" (Fig. 2 RF_q_i, 1-7, 1-7a, 1-7b, 1-8), "sigma-bar_1"
#           (1-1..1-3a) and "alpha-bar_1" (B1-1, B1-1a) is a_bar_i omega_i.
#      Right side: with X_i = T phi_gi (1 - I_E/I) - (T/m) lambda_gi m_n l_n,
#        = -X_i (1 + p^2 m_n l_i/X_i) = -X_i (1 + p^2/omega_zi^2),
#        omega_zi^2 = X_i/(m_n l_i)
#        -> fig2.omega_z_sq_i: "l_{ni}" is l_n, label omega_{z_1} is omega_{z_i},
#           "T_{phi}" is T phi; approx T phi_gi/(m_n l_i).
#      q_i/delta = S_b[delta; q_i] (1 + p^2/omega_zi^2)/D_i(p),
#        S_b[delta; q_i] = -X_i/(m omega_i^2 a_bar_i)
#        -> fig2.S_q_i: omega-bar_i is a_bar_i; approx -T phi_gi/(m omega_i^2).
#        -> fig2.RF_q_i: omega_{z_1} is omega_{z_i}; omega-bar_i as above.
#
# (D4) Nozzle, A1-9 (not an item with a correction; A2-5 checks): with
#      -l_n m_n a_z = l_n m_n g cos(beta) theta + (l_n m_n/m) T (1 - I_E/I) delta,
#      -I_E p^2 theta = -I_E S_b delta, T v, -l_n m_n p^2 u_g and
#      -(I_n p^2 + (m_n l_n/m) T) psi_g, the T and g cos(beta) terms cancel and
#      [I_n(p^2 + 2 zeta_n omega_n p + omega_n^2) + S_b I_E
#       - p^2 (m_n^2 l_n^2/m + I_E^2/I)] delta = I_n omega_n^2 delta_a   (= A2-5).
#
# (D5) Loop signal without compensation ((PF)_c1 = (PF)_c3 = 1), per S_oc:
#      delta_c'' = theta_ig + (SR)_rd theta_dot_rg, theta_ig = theta_dot_ig/p. By (D2):
#      delta_c''/delta = (theta_bar/delta)(1 + (SR)_rd p)
#          - sum_k lambda_igk (q_k/delta)(1 + (SR)_rd p lambda_rgk/lambda_igk)
#      -> 1-1: the mode term carries "-" (printed "+"); lambda_{1g1} = lambda_{ig1}.
#      Over the common denominator p^2 D_1:
#      = S_b/(p^2 D_1) [D_1 (1 + p^2/omega_z0^2)(1 + (SR)_rd p)
#                       - (lambda_ig1 S_q1/S_b) p^2 (1 + p^2/omega_z1^2)
#                         (1 + (SR)_rd lambda_rg1/lambda_ig1 p)]
#      = S_b/(p^2 D_1) [A_1 + K_1 B_1] with 1-3a (sigma-bar_1 -> a_bar_1), 1-3b, 1-3c
#      as printed otherwise. 1-2 has the same lambda_{1g1} and sigma-bar misreads.
#      Unity-feedback form: A + K B = {[ (K B/A)/(1 + K B/A) ] (1/(K B))}^{-1},
#      as 1-4 and 1-8 print (1-8 lacks its opening brace).
#
# (D6) Adding mode j to (RF)|_(n-1) = S_b N_prev/(p^2 prod_(i != j) D_i):
#      (RF)|_n = (RF)|_(n-1) - lambda_igj S_qj (1 + p^2/omega_zj^2)
#                              (1 + (SR)_rd p lambda_rgj/lambda_igj)/D_j
#      -> 1-5a: zeta_1 in D_2 is zeta_2; 1-5b: lambda_{1g_j} is lambda_{ig_j}.
#      = S_b/(p^2 prod_1^n D_i) [N_prev D_j
#          - (lambda_igj S_qj/S_b) p^2 (1 + p^2/omega_zj^2)
#            (1 + (SR)_rd lambda_rgj/lambda_igj p) prod_(i != j) D_i]
#      -> 1-6: prod_1^(n-1) D_i belongs inside, on the mode-j term only;
#         lambda_{1g_j} is lambda_{ig_j}; S_b[delta; theta] is S_b[delta; theta''].
#      -> 1-7a: A_j = D_j N_prev (omega-bar_j -> a_bar_j omega_j).
#      -> 1-7b: B_j = p^2 (1 + p^2/omega_zj^2)(1 + (SR)_rd lambda_rgj/lambda_igj p)
#                     prod_(i != j, included) D_i: no exponent n-1 (it is the
#                     product's upper limit), product sign restored,
#                     omega-bar_i -> a_bar_i omega_i.
#      -> 1-7c: K_j = -lambda_igj S_qj/S_b, as printed.
#      Degree check: A_j has 2n+1 + 2 = 2n+3; B_j 2 + 2 + 1 + 2(n-1) = 2n+3, as
#      the text states (with the exponent reading B_j would not have that order
#      for n > 2).
#
# (D7) Compensation (Appendix B), (PF)_c1 = N_1/D_1 (rate), (PF)_c3 = N_3/D_3:
#      delta_c'' = (N_3/D_3) theta_ig + (SR)_rd (N_1/D_1) theta_dot_rg, so
#      delta_c''/delta = 1/(D_1 D_3) [(theta_bar/delta)(N_3 D_1 + p (SR)_rd N_1 D_3)
#          - lambda_ig1 (q_1/delta)(N_3 D_1 + p (SR)_rd lambda_rg1/lambda_ig1 N_1 D_3)]
#      = S_b/(p^2 D_1 D_3 D_mode1) [A_1 + K_1 B_1] with
#      A_1 = (N_3 D_1 + p (SR)_rd N_1 D_3) D_mode1 (1 + p^2/omega_z0^2)
#            -> B1-1a: alpha-bar_1 is a_bar_1;
#      B_1 = p^2 (N_3 D_1 + p (SR)_rd lambda_rg1/lambda_ig1 N_1 D_3)(1 + p^2/omega_z1^2)
#            -> B1-1b as printed;
#      K_1 = -lambda_ig1 S_b[delta; q_1]/S_b[delta; theta'']
#            -> B1-1c: numerator S_b[delta; theta] is S_b[delta; q_1].
#
# Misprints seen in lines that are not items here (recorded, not transcribed):
#  * introduction's example: the last line should be
#    (1/(BD)) {[ (BC/AD)/(1 + BC/AD) ] (1/(BC))}^{-1}; the "/(1 + BC/AD)" is lost.
#  * B1-1, B1-2: the trailing factor "1/(K B/A)" must be 1/(K B) (as in 1-4, 1-8):
#    with 1/(K B/A) the inverse gives (A + K B)/A, not A + K B.
#  * B1-2b: the exponent n-1 on (1 + p^2/omega_zj^2) is, as in 1-7b, the upper
#    limit of the product prod_(i != j)^(n-1) D_i printed beside it.
#  * 1-7, 1-8 prefactor prod_i^n (1 + 2 zeta_i p/omega-bar_i + ...): a_bar_i omega_i.
#  * 1-7a/1-7, 1-8 "delta_c^n", "delta_c^*": delta_c'' (OCR of the double prime).
#  * Text after 1-3c: "(RF)_b[delta; q_1]" for the i-th mode is (RF)_b[delta; q_i].
#  * Footnote to Eq. Summary 1: "c_1 and c_2" is c_1 and c_3; the page-4 footer
#    "(PF)_c1 = (PF)_c2 = 1" is (PF)_c1 = (PF)_c3 = 1; page 3 "(PF)_e1" is c1.
#  * Example: "omega_1 sqrt(a_1) ... of the i-th mode" is omega_i sqrt(a_bar_i);
#    "omega_2 sqrt(g_2)" is omega_2 sqrt(a_bar_2); Table 2 "omega_0" probably
#    omega_i sqrt(a_bar_i) (unreadable); "lambda_G", "lambda_{r theta}",
#    "lambda_{l theta}" in Figs. 5 are lambda_rg, lambda_ig; "(RF)_b[s; ...]"
#    is (RF)_b[delta; ...]; Table 1 "phi_{z_1}" is phi_{g_1}.
