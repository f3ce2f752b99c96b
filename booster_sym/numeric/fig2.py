"""Numeric Fig. 2 models: the compiled relating functions, evaluated.

Nothing numeric is typed in here: every formula is the sympy expression of
:mod:`booster_sym.symbolic.relating`, compiled once by
:mod:`booster_sym.symbolic.derivation`
into plain arithmetic and loaded from the disk cache
(:func:`booster_sym.numeric.compiled.fig2`); it evaluates numpy arrays (broadcast)
and mpmath numbers alike. This module imports neither sympy nor mpmath.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from booster_sym._base.levels import MODELS
from booster_sym.inputs.vehicle import mode_key, vanishes
from booster_sym.numeric.compiled import CompiledFig2, fig2

__all__ = [
    "ModelWarning",
    "warn_case",
    "ModeValues",
    "Fig2Values",
    "NumericModel",
    "numeric_model",
    "quadratic_roots",
    "MODELS",
]



class ModelWarning(UserWarning):
    """A degenerate but legal case met while evaluating a model.

    Parameters
    ----------
    message : str
        One line, starting with the field (``"modes[2]: a_bar_2 = 0: ..."``).
    field : str, optional
        The vehicle field concerned (``"modes[2]"``, ``"l_n"``).
    code : str, optional
        The case (a key of :data:`booster_sym.inputs.vehicle.DEGENERATE_CASES`); the
        command line prints a case once even where the vehicle's validation
        has named it already (same ``field`` and ``code``).
    """

    def __init__(self, message: str, field: str = "", code: str = "") -> None:
        super().__init__(message)
        self.field = str(field)
        self.code = str(code)


def warn_case(notes: list[str], field: str, code: str, text: str,
              issue: bool = True, stacklevel: int = 3) -> None:
    """Record one degenerate case: a note ``"{field}: {text}"`` (and a warning).

    Parameters
    ----------
    notes : list of str
        Appended to (the ``warnings`` list of a document).
    field : str
        The vehicle field concerned.
    code : str
        The case, a key of :data:`booster_sym.inputs.vehicle.DEGENERATE_CASES`.
    text : str
        What happened and what the documents give.
    issue : bool
        Also issue a :class:`ModelWarning`.
    stacklevel : int
        Of the warning.

    Returns
    -------
    None
    """
    note = f"{field}: {text}"
    if note in notes:
        return
    notes.append(note)
    if issue:
        warnings.warn(ModelWarning(note, field, code), stacklevel=stacklevel)


@dataclass(frozen=True)
class ModeValues:
    """Fig. 2 parameters of one mode, evaluated.

    Attributes
    ----------
    i : int
        Mode number (1-based).
    a_bar : float
        ``a_bar_i``, the thrust modification of the mode's stiffness (-).
    l : float
        ``l_i = l_n phi_gi - (I_n/m_n) lambda_gi``, m.
    omega_z_sq : float or None
        ``omega_zi^2``, the mode's tail-wags-dog frequency squared, (rad/s)^2;
        ``None`` where ``l_i = 0`` (no tail-wags-dog zero).
    S_q : float
        ``S_b[delta; q_i]``, the static gain of ``q_i/delta``, m/rad; not
        finite (``inf``, or ``nan`` where the forcing vanishes too) where
        ``a_bar_i = 0``: a pole at ``p = 0``, no static gain (``null`` in the
        JSON documents).
    resonance : float or None
        ``omega_i sqrt(a_bar_i)``, rad/s; ``None`` where ``a_bar_i <= 0``
        (thrust-divergent mode).
    poles : tuple of complex
        Roots of ``p^2 + 2 zeta_i omega_i p + a_bar_i omega_i^2``, 1/s.
    """

    i: int
    a_bar: float
    l: float
    omega_z_sq: float | None
    S_q: float
    resonance: float | None
    poles: tuple[complex, complex]


@dataclass(frozen=True)
class Fig2Values:
    """The Fig. 2 parameters of a vehicle, evaluated.

    Attributes
    ----------
    model : str
        The level (or form) evaluated.
    S_theta : float
        ``S_b[delta; theta'']``, 1/s^2; exactly 0 where ``l_g m + l_n m_n = 0``
        (to ``1e-12``: the nozzle angle gives no rigid-body moment).
    omega_z0_sq : float
        ``omega_z0^2``, the rigid body's tail-wags-dog frequency squared;
        ``inf`` where ``I_E = 0`` (no rigid-body tail-wags-dog zero; ``null``
        in the JSON documents).
    I_E : float
        ``I_E = I_n + l_g l_n m_n``, kg m^2.
    modes : tuple of ModeValues
        One per bending mode, mode 1 first.
    nozzle_poles : tuple of complex
        Poles of ``(PF)_n[delta_a; delta]``, 1/s.
    warnings : tuple of str
        The degenerate cases met (also issued as :class:`ModelWarning`).
    poles : list of complex
        The rigid-body double pole at 0 and every mode's pair.
    """

    model: str
    S_theta: float
    omega_z0_sq: float
    I_E: float
    modes: tuple[ModeValues, ...]
    nozzle_poles: tuple[complex, complex]
    warnings: tuple[str, ...] = field(default=())

    @property
    def poles(self) -> list[complex]:
        """Poles of the booster relating functions: ``p^2`` and every mode."""
        out: list[complex] = [0j, 0j]
        for M in self.modes:
            out.extend(M.poles)
        return out


def quadratic_roots(b: float, c: float) -> tuple[complex, complex]:
    """Roots of ``p^2 + b p + c`` for real ``b, c``, free of cancellation.

    Parameters
    ----------
    b, c : float
        Real coefficients.

    Returns
    -------
    tuple of complex
        The pair ordered with the non-negative imaginary part first (complex
        pair) or the smaller root first (real pair).
    """
    disc = b * b / 4 - c
    if disc < 0:
        im = math.sqrt(-disc)
        return complex(-b / 2, im), complex(-b / 2, -im)
    r = math.sqrt(disc)
    if b == 0:
        return complex(-r), complex(r)
    big = -(b / 2 + math.copysign(r, b))
    small = c / big
    return tuple(sorted((complex(big), complex(small)), key=lambda z: z.real))


def _mode_names(n: int) -> list[str]:
    out = []
    for i in range(1, n + 1):
        out += [f"a_bar_{i}", f"l_{i}", f"omega_z_sq_{i}", f"S_q_{i}"]
    return out


@dataclass(frozen=True)
class NumericModel:
    """The compiled Fig. 2 model evaluated for ``n_modes`` modes.

    The rigid body and every mode come from one compiled generic-mode
    function (:func:`booster_sym.numeric.compiled.fig2`), vectorized over the modes.

    Attributes
    ----------
    n_modes : int
    form : str
        ``"exact"`` or ``"approx"``.
    backend : str
        ``"numpy"`` or ``"mpmath"``.
    names : tuple of str
        Parameter names: ``S_theta, omega_z0_sq, I_E`` and per mode
        ``a_bar_i, l_i, omega_z_sq_i, S_q_i``.
    """

    n_modes: int
    form: str
    backend: str
    names: tuple[str, ...]
    _compiled: CompiledFig2 = field(repr=False)

    def _raw(self, values: Mapping[str, object]) -> tuple[dict, dict]:
        """Rigid outputs (name -> value) and mode outputs (name -> per-mode)."""
        c = self._compiled
        n = self.n_modes
        if self.backend == "mpmath":
            import mpmath

            b = [mpmath.mpf(values[k]) for k in c.booster_arguments]
            rigid = dict(zip(c.rigid_outputs, c.rigid(*b), strict=True))
            per = [c.mode(*b, *[mpmath.mpf(values[mode_key(k, i)])
                                for k in c.mode_arguments])
                   for i in range(1, n + 1)]
            modes = {k: [row[j] for row in per]
                     for j, k in enumerate(c.mode_outputs)}
            return rigid, modes
        b = [np.asarray(values[k], dtype=float) for k in c.booster_arguments]
        m = [np.asarray([values[mode_key(k, i)] for i in range(1, n + 1)], dtype=float)
             for k in c.mode_arguments]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            r = c.rigid(*b)
            shape = np.broadcast_shapes(*(np.shape(x) for x in b))
            rigid = {k: np.broadcast_to(np.asarray(x, dtype=float), shape)[()]
                     for k, x in zip(c.rigid_outputs, r, strict=True)}
            mshape = (np.broadcast_shapes(*(np.shape(x) for x in m),
                                          *((1,) + s for s in map(np.shape, b)))
                      if n else (0,) + shape)  # no modes: (0, batch)
            out = c.mode(*b, *m) if n else [np.zeros(mshape)] * len(c.mode_outputs)
            modes = {k: np.broadcast_to(np.asarray(x, dtype=float), mshape)
                     for k, x in zip(c.mode_outputs, out, strict=True)}
        return rigid, modes

    def parameters(self, values: Mapping[str, object], dps: int = 50
                   ) -> dict[str, object]:
        """Evaluate every parameter at ``values`` (symbol name -> number/array).

        Parameters
        ----------
        values : mapping
            Glossary name -> number (or array: with the numpy backend the
            values broadcast together).
        dps : int
            Decimal digits of the mpmath backend.

        Returns
        -------
        dict
            :attr:`names` -> value.
        """
        if self.backend == "mpmath":
            import mpmath

            with mpmath.workdps(dps):
                rigid, modes = self._raw(values)
        else:
            rigid, modes = self._raw(values)
        out = {k: rigid[k] for k in ("S_theta", "omega_z0_sq", "I_E")}
        for i in range(1, self.n_modes + 1):
            for key, name in (("a_bar", "a_bar"), ("l", "l"),
                              ("omega_z_sq", "omega_z_sq"), ("S_q", "S_q")):
                out[f"{name}_{i}"] = modes[key][i - 1]
        return out

    def path_coefficients(self, values: Mapping[str, object]) -> dict[str, list]:
        """Polynomial coefficients (constant first) of the Fig. 2 paths.

        Parameters
        ----------
        values : mapping
            Glossary name -> number (numpy backend: arrays broadcast).

        Returns
        -------
        dict
            ``{"rigid": [num, den], "mode_i": [num, den]}`` with each of
            ``p^2 theta_bar/delta`` (den a constant) and ``q_i/delta`` as a
            numerator and denominator coefficient list. They stay finite in the
            degenerate cases (``l_i = 0``: ``num[2] = 0``). With the mpmath
            backend the values are mpmath numbers at the working precision.
        """
        rigid, modes = self._raw(values)
        out: dict[str, list] = {
            "rigid": [[rigid["rigid_num0"], rigid["rigid_num1"], rigid["rigid_num2"]],
                      [rigid["rigid_den0"]]]}
        for i in range(1, self.n_modes + 1):
            out[f"mode_{i}"] = [[modes[f"num{k}"][i - 1] for k in range(3)],
                                [modes[f"den{k}"][i - 1] for k in range(3)]]
        return out

    def nozzle_denominator(self, values: Mapping[str, float]) -> list[float]:
        """Coefficients (constant first) of the denominator of ``(PF)_n``.

        Parameters
        ----------
        values : mapping
            Glossary name -> number.

        Returns
        -------
        list of float
            ``[c0, c1, c2]``.
        """
        rigid, _ = self._raw(values)
        return [float(rigid[f"nozzle_den{k}"]) for k in range(3)]

    def evaluate(self, values: Mapping[str, float], model: str = "") -> Fig2Values:
        """Evaluate one vehicle into :class:`Fig2Values`.

        Degenerate cases give ``None`` fields and a :class:`ModelWarning`.

        Parameters
        ----------
        values : mapping
            Glossary name -> number of one vehicle.
        model : str
            The level recorded in the result (default: the form).

        Returns
        -------
        Fig2Values
        """
        if self.backend != "numpy":
            raise ValueError("evaluate() uses the numpy backend")
        par = {k: float(v) for k, v in self.parameters(values).items()}
        notes: list[str] = []
        cases: list[tuple[str, str, str]] = []

        def note(field: str, code: str, text: str) -> None:
            warn_case(notes, field, code, text, issue=False)
            cases.append((notes[-1], field, code))

        S_theta, omega_z0_sq = par["S_theta"], par["omega_z0_sq"]
        l_n, m_n, I_n = (float(values[k]) for k in ("l_n", "m_n", "I_n"))
        if vanishes((float(values["l_g"]) * float(values["m"]), l_n * m_n)):
            S_theta = omega_z0_sq = 0.0
            note("l_n", "no-rigid-moment", "l_g*m + l_n*m_n = 0: S_theta = 0, the "
                 "nozzle angle gives no rigid-body moment; every K_j is null")
        elif vanishes((I_n, m_n * l_n * float(values["l_g"]))) or not math.isfinite(
                omega_z0_sq):
            omega_z0_sq = math.inf
            note("l_n", "no-rigid-tail-wags-dog-zero", "I_E = I_n + m_n*l_n*l_g "
                 "= 0: no rigid-body tail-wags-dog zero (omega_z0_sq null)")
        out_modes = []
        for i in range(1, self.n_modes + 1):
            field_ = f"modes[{i}]"
            omega = float(values[mode_key("omega", i)])
            zeta = float(values[mode_key("zeta", i)])
            a_bar, l_i, S_q = par[f"a_bar_{i}"], par[f"l_{i}"], par[f"S_q_{i}"]
            omega_z_sq: float | None = par[f"omega_z_sq_{i}"]
            if vanishes((l_n * float(values[mode_key("phi_g", i)]),
                         -I_n / m_n * float(values[mode_key("lambda_g", i)]))) or (
                    not math.isfinite(omega_z_sq)):
                omega_z_sq = None
                note(field_, "no-tail-wags-dog-zero",
                     f"l_{i} = 0, no tail-wags-dog zero (omega_z_sq null)")
            resonance = omega * math.sqrt(a_bar) if a_bar > 0 else None
            if a_bar == 0 or not math.isfinite(S_q):
                S_q = math.copysign(math.inf, S_q) if not math.isnan(S_q) else S_q
                note(field_, "no-static-gain",
                     f"a_bar_{i} = 0: a pole at p = 0; the static gain S_q_{i} and "
                     f"K_{i} do not exist (null), the mode is divergent")
            elif resonance is None:
                note(field_, "thrust-divergent",
                     f"a_bar_{i} = {a_bar:.6g} <= 0, thrust makes the mode "
                     "divergent (resonance null)")
            poles = quadratic_roots(2 * zeta * omega, a_bar * omega**2)
            out_modes.append(ModeValues(i, a_bar, l_i, omega_z_sq, S_q, resonance,
                                        poles))
        c0, c1, c2 = self.nozzle_denominator(values)
        if c2 != 0:
            nozzle = quadratic_roots(c1 / c2, c0 / c2)
        else:  # I (I_n m - (l_n m_n)^2) = m I_E^2: (PF)_n of first order
            nozzle = (complex(-c0 / c1),) if c1 != 0 else ()
            note("I_n", "nozzle-first-order",
                 "the p^2 coefficient of the nozzle denominator (A2-5) "
                 "vanishes: (PF)_n is of first order (or static), one nozzle "
                 "pole (or none)")
        for msg, field_, code in cases:
            warnings.warn(ModelWarning(msg, field_, code), stacklevel=2)
        return Fig2Values(model or self.form, S_theta, omega_z0_sq,
                          par["I_E"], tuple(out_modes), nozzle, tuple(notes))


@cache
def numeric_model(n: int, form: str = "exact", backend: str = "numpy"
                  ) -> NumericModel:
    """The compiled Fig. 2 parameters of ``n`` modes as a :class:`NumericModel`.

    Parameters
    ----------
    n : int
        Number of bending modes.
    form : {"exact", "approx"}
    backend : {"numpy", "mpmath"}

    Returns
    -------
    NumericModel
    """
    if backend not in ("numpy", "mpmath"):
        raise ValueError(f"backend must be 'numpy' or 'mpmath', got {backend!r}")
    if n < 0:
        raise ValueError(f"number of modes must be >= 0, got {n}")
    names = tuple(["S_theta", "omega_z0_sq", "I_E"] + _mode_names(n))
    return NumericModel(n, form, backend, names, fig2(form))
