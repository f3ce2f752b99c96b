"""The paper's glossary as sympy symbols.

Every physical constant and variable of Hofmann & Kezer (1962) that the engine
uses is created here, with its meaning, SI unit and sign assumption. Symbols
are plain :class:`sympy.Symbol` objects: two calls with the same name return
equal symbols, so nothing here is global state.

Names follow the paper's symbols (``T``, ``m``, ``I``, ``l_g``, ``m_n`` ...).
Mode-indexed symbols carry the 1-based mode number as a suffix
(``omega_1``, ``phi_g_1``, ``lambda_rg_1``, ``q_1``).

Notes
-----
The symbol named ``I`` (total moment of inertia) is *not* the imaginary unit.
``sympy.sympify("I")`` would read it as ``sqrt(-1)``; use
:func:`booster_sym.symbolic.parsing.parse_expression` to read expressions back.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

__all__ = [
    "SymbolInfo",
    "ModeSymbols",
    "booster_glossary",
    "aero_glossary",
    "variable_glossary",
    "mode_glossary",
    "beyond_glossary",
    "mode_beyond_glossary",
    "mode",
    "modes",
    "glossary",
    "symbol",
    "p",
    "epsilon",
]


@dataclass(frozen=True)
class SymbolInfo:
    """One glossary entry.

    Attributes
    ----------
    name : str
        Symbol name as used in code, TOML files and ``str()`` forms.
    meaning : str
        The paper's definition, paraphrased.
    unit : str
        SI unit (``"-"`` for dimensionless).
    sign : str
        Sign assumption: ``"positive"``, ``"nonnegative"``, ``"real"`` or
        ``"complex"``.
    latex : str
        LaTeX in the paper's notation.
    """

    name: str
    meaning: str
    unit: str
    sign: str
    latex: str

    @property
    def symbol(self) -> sp.Symbol:
        """The sympy symbol, with the sign assumption attached."""
        return _make(self.name, self.sign)


def _make(name: str, sign: str) -> sp.Symbol:
    if sign == "complex":
        return sp.Symbol(name)
    return sp.Symbol(name, **{sign: True})


_BOOSTER = (
    ("T", "thrust", "N", "positive", r"T"),
    ("m", "total mass of booster", "kg", "positive", r"m"),
    ("I", "total moment of inertia of booster about the centre of mass", "kg m^2",
     "positive", r"I"),
    ("l_g", "distance between the booster centre of mass and the nozzle gimbal point",
     "m", "positive", r"\ell_g"),
    ("m_n", "mass of the nozzle", "kg", "positive", r"m_n"),
    ("l_n", "distance between the centre of mass of the nozzle and the gimbal point",
     "m", "real", r"\ell_n"),
    ("I_n", "moment of inertia of nozzle about gimbal point", "kg m^2", "positive",
     r"I_n"),
    ("omega_n", "undamped natural frequency of the nozzle-actuator dynamics", "rad/s",
     "positive", r"\omega_n"),
    ("zeta_n", "damping ratio of the nozzle-actuator dynamics", "-", "nonnegative",
     r"\zeta_n"),
    ("SR_rd", "rate damping sensitivity ratio (SR)_rd = S_rd / S_oc", "s",
     "nonnegative", r"(SR)_{rd}"),
)

_AERO = (
    ("CNa_qS", "aerodynamic normal force derivative C_N_alpha q S (lumped)", "N/rad",
     "real", r"C_{N_\alpha} q S"),
    ("CD_qS", "aerodynamic axial force C_D q S (lumped; in the sense of T, negative "
     "for drag)", "N", "real", r"C_D q S"),
    ("l_p", "distance from centre of mass to centre of pressure (positive forward)",
     "m", "real", r"\ell_p"),
    ("V", "booster velocity", "m/s", "nonnegative", r"V"),
    ("a_x", "along-track acceleration dV/dt of the centre of mass, "
     "(T + C_D q S)/m - g cos(beta) (not the sensed (T + C_D q S)/m)", "m/s^2",
     "real", r"a_x"),
    ("g_cos_beta", "gravity component g cos(beta) along the trajectory (beta: from "
     "the reference trajectory to the local vertical)", "m/s^2", "real",
     r"g \cos\beta"),
)

_VARIABLES = (
    ("p", "Laplace operator", "1/s", "complex", r"p"),
    ("a_z", "acceleration of the centre of mass in the z direction", "m/s^2",
     "complex", r"a_z"),
    ("alpha", "angle of attack", "rad", "complex", r"\alpha"),
    ("theta", "angle from the reference trajectory to the undeformed elastic axis",
     "rad", "complex", r"\theta"),
    ("theta_bar", "angle from the reference trajectory to the rigid body centreline "
     "(nozzle deflected)", "rad", "complex", r"\bar{\theta}"),
    ("v", "translation of the rigid body due to negative nozzle deflection (T = 0)",
     "m", "complex", r"v"),
    ("w", "rotation of the rigid body centreline due to negative nozzle deflection "
     "(T = 0)", "rad", "complex", r"w"),
    ("u_g", "deflection from the undeformed elastic axis at the engine gimbal", "m",
     "complex", r"u_g"),
    ("psi_g", "slope of the centreline at the engine gimbal", "rad", "complex",
     r"\psi_g"),
    ("delta", "nozzle deflection angle", "rad", "complex", r"\delta"),
    ("delta_a", "hydraulic actuator output in equivalent nozzle deflection", "rad",
     "complex", r"\delta_a"),
    ("theta_dot_rg", "angular velocity sensed by the rate gyro", "rad/s", "complex",
     r"\dot{\theta}_{rg}"),
    ("theta_dot_ig", "angular velocity sensed by the rate-integrating gyro", "rad/s",
     "complex", r"\dot{\theta}_{ig}"),
    ("epsilon", "book-keeping parameter of the approximate forms: nozzle-to-booster "
     "mass and inertia ratio", "-", "positive", r"\epsilon"),
)

_MODE = (
    ("omega", "undamped natural frequency of bending mode {i}", "rad/s", "positive",
     r"\omega_{{{i}}}"),
    ("zeta", "damping ratio of bending mode {i}", "-", "nonnegative", r"\zeta_{{{i}}}"),
    ("phi_g", "normalized deflection of mode {i} at the gimbal", "-", "real",
     r"\phi_{{g_{{{i}}}}}"),
    ("lambda_g", "normalized slope of mode {i} at the gimbal", "1/m", "real",
     r"\lambda_{{g_{{{i}}}}}"),
    ("lambda_rg", "normalized slope of mode {i} at the rate gyro", "1/m", "real",
     r"\lambda_{{rg_{{{i}}}}}"),
    ("lambda_ig", "normalized slope of mode {i} at the rate-integrating gyro", "1/m",
     "real", r"\lambda_{{ig_{{{i}}}}}"),
    ("q", "generalized coordinate of bending mode {i}", "m", "complex",
     r"q_{{{i}}}"),
)


_BEYOND = (
    ("Cmq_qSl", "aerodynamic pitch-damping derivative M_q = C_m_q q S l^2/V (lumped, "
     "beyond A-1): pitching moment about the c.m., in the sense of theta, per unit "
     "angular velocity of the rigid centre line; negative damps; default 0 (A-1)",
     "N m s/rad", "real", r"C_{m_q} q S l^2 / V"),
)

_MODE_BEYOND = (
    ("phi_p", "normalized deflection of mode {i} at the centre of pressure (beyond "
     "A-1: the normal force acting through the mode; default 0)", "-", "real",
     r"\phi_{{p_{{{i}}}}}"),
    ("lambda_p", "normalized slope of mode {i} at the centre of pressure (beyond A-1: "
     "the mode's slope in the local angle of attack; default 0)", "1/m", "real",
     r"\lambda_{{p_{{{i}}}}}"),
)


def _entries(table) -> dict[str, SymbolInfo]:
    return {row[0]: SymbolInfo(*row) for row in table}


def booster_glossary() -> dict[str, SymbolInfo]:
    """Booster and nozzle constants (vehicle-file keys at top level).

    Returns
    -------
    dict of str to SymbolInfo
        ``T, m, I, l_g, m_n, l_n, I_n, omega_n, zeta_n, SR_rd``, keyed by
        symbol name, in the glossary's order.
    """
    return _entries(_BOOSTER)


def aero_glossary() -> dict[str, SymbolInfo]:
    """Lumped aerodynamic and trajectory constants (optional vehicle keys).

    Returns
    -------
    dict of str to SymbolInfo
        ``CNa_qS, CD_qS, l_p, V, a_x, g_cos_beta``, keyed by symbol name.
    """
    return _entries(_AERO)


def beyond_glossary() -> dict[str, SymbolInfo]:
    """Optional top-level constants of the terms beyond A-1 (default 0).

    Returns
    -------
    dict of str to SymbolInfo
        ``Cmq_qSl``, the pitch-damping derivative (the full level only).
    """
    return _entries(_BEYOND)


def mode_beyond_glossary(i: int) -> dict[str, SymbolInfo]:
    """Optional constants of bending mode ``i`` beyond A-1 (default 0).

    Parameters
    ----------
    i : int
        Mode number, 1 or larger.

    Returns
    -------
    dict of str to SymbolInfo
        Keys ``phi_p, lambda_p`` (the mode at the centre of pressure), symbol
        names with the suffix ``_i``; used by the full level only.
    """
    if i < 1:
        raise ValueError(f"mode numbers start at 1, got {i}")
    return {
        base: SymbolInfo(f"{base}_{i}", meaning.format(i=i), unit, sign,
                         tex.format(i=i))
        for base, meaning, unit, sign, tex in _MODE_BEYOND
    }


def variable_glossary() -> dict[str, SymbolInfo]:
    """Motion variables, the Laplace variable ``p`` and ``epsilon``.

    Returns
    -------
    dict of str to SymbolInfo
        The rigid-body, nozzle and gyro variables, ``p`` and ``epsilon``, keyed
        by symbol name (the mode coordinates ``q_i`` are in
        :func:`mode_glossary`).
    """
    return _entries(_VARIABLES)


def mode_glossary(i: int) -> dict[str, SymbolInfo]:
    """Glossary of bending mode ``i`` (1-based), keyed by the base name.

    Parameters
    ----------
    i : int
        Mode number, 1 or larger.

    Returns
    -------
    dict of str to SymbolInfo
        Keys ``omega, zeta, phi_g, lambda_g, lambda_rg, lambda_ig, q``; the
        symbol names carry the suffix ``_i``.
    """
    if i < 1:
        raise ValueError(f"mode numbers start at 1, got {i}")
    return {
        base: SymbolInfo(f"{base}_{i}", meaning.format(i=i), unit, sign,
                         tex.format(i=i))
        for base, meaning, unit, sign, tex in _MODE
    }


@dataclass(frozen=True)
class ModeSymbols:
    """The symbols of one bending mode.

    Attributes
    ----------
    i : int
        Mode number, 1 or larger.
    omega : sympy.Symbol
        Undamped natural frequency ``omega_i`` (rad/s).
    zeta : sympy.Symbol
        Damping ratio ``zeta_i`` (dimensionless).
    phi_g : sympy.Symbol
        Normalized mode deflection at the gimbal ``phi_g_i`` (dimensionless).
    lambda_g : sympy.Symbol
        Normalized mode slope at the gimbal ``lambda_g_i`` (1/m).
    lambda_rg : sympy.Symbol
        Normalized mode slope at the rate gyro ``lambda_rg_i`` (1/m).
    lambda_ig : sympy.Symbol
        Normalized mode slope at the rate-integrating gyro ``lambda_ig_i``
        (1/m).
    q : sympy.Symbol
        Generalized coordinate ``q_i`` (m), a motion variable.
    """

    i: int
    omega: sp.Symbol
    zeta: sp.Symbol
    phi_g: sp.Symbol
    lambda_g: sp.Symbol
    lambda_rg: sp.Symbol
    lambda_ig: sp.Symbol
    q: sp.Symbol

    @property
    def parameters(self) -> tuple[sp.Symbol, ...]:
        """The mode's constants (vehicle-file keys), without ``q``."""
        return (self.omega, self.zeta, self.phi_g, self.lambda_g, self.lambda_rg,
                self.lambda_ig)

    def lambda_(self, gyro: str) -> sp.Symbol:
        """Mode slope at the gyro ``"rg"`` or ``"ig"``.

        Parameters
        ----------
        gyro : {"rg", "ig"}
            The rate gyro or the rate-integrating gyro.

        Returns
        -------
        sympy.Symbol
            ``lambda_rg_i`` or ``lambda_ig_i`` (1/m).

        Raises
        ------
        KeyError
            For another ``gyro``.
        """
        return {"rg": self.lambda_rg, "ig": self.lambda_ig}[gyro]

    @property
    def phi_p(self) -> sp.Symbol:
        """Deflection at the centre of pressure ``phi_p_i`` (beyond A-1)."""
        return mode_beyond_glossary(self.i)["phi_p"].symbol

    @property
    def lambda_p(self) -> sp.Symbol:
        """Slope at the centre of pressure ``lambda_p_i``, 1/m (beyond A-1)."""
        return mode_beyond_glossary(self.i)["lambda_p"].symbol


@cache
def mode(i: int) -> ModeSymbols:
    """Symbols of bending mode ``i`` (1-based).

    Parameters
    ----------
    i : int
        Mode number, 1 or larger.

    Returns
    -------
    ModeSymbols
        The mode's constants and its coordinate ``q_i`` (cached: the same
        object for the same ``i``).
    """
    g = mode_glossary(i)
    return ModeSymbols(i, *(g[b].symbol for b in
                            ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg",
                             "lambda_ig", "q")))


def modes(n: int) -> tuple[ModeSymbols, ...]:
    """Symbols of modes 1..n.

    Parameters
    ----------
    n : int
        Number of bending modes, 0 or larger.

    Returns
    -------
    tuple of ModeSymbols
        ``(mode(1), ..., mode(n))``; empty for ``n = 0``.
    """
    if n < 0:
        raise ValueError(f"number of modes must be >= 0, got {n}")
    return tuple(mode(i) for i in range(1, n + 1))


def glossary(n: int = 0) -> dict[str, SymbolInfo]:
    """Every glossary entry for a vehicle with ``n`` modes, keyed by symbol name.

    Parameters
    ----------
    n : int, default 0
        Number of bending modes whose entries (``omega_1`` ... ``q_n``) are
        included.

    Returns
    -------
    dict of str to SymbolInfo
        Booster, aerodynamic and variable entries, then those of modes 1..n;
        then the optional constants beyond A-1 (:func:`beyond_glossary`, and
        :func:`mode_beyond_glossary` of modes 1..n).
    """
    out: dict[str, SymbolInfo] = {}
    out.update(booster_glossary())
    out.update(aero_glossary())
    out.update(variable_glossary())
    for i in range(1, n + 1):
        out.update({e.name: e for e in mode_glossary(i).values()})
    out.update(beyond_glossary())
    for i in range(1, n + 1):
        out.update({e.name: e for e in mode_beyond_glossary(i).values()})
    return out


def symbol(name: str) -> sp.Symbol:
    """The symbol of a glossary name (booster, aero, variable or ``base_i``).

    Parameters
    ----------
    name : str
        A glossary name such as ``"T"``, ``"theta_bar"`` or ``"lambda_rg_2"``;
        mode-indexed names may use any mode number 1 or larger.

    Returns
    -------
    sympy.Symbol
        The symbol, with its sign assumption.

    Raises
    ------
    KeyError
        If the name is not in the glossary.
    """
    g = glossary()
    if name in g:
        return g[name].symbol
    base, _, idx = name.rpartition("_")
    if idx.isdigit() and int(idx) >= 1 and base in {row[0] for row in _MODE}:
        return mode_glossary(int(idx))[base].symbol
    if idx.isdigit() and int(idx) >= 1 and base in {row[0] for row in _MODE_BEYOND}:
        return mode_beyond_glossary(int(idx))[base].symbol
    raise KeyError(f"unknown symbol {name!r}")


p = symbol("p")
epsilon = symbol("epsilon")
