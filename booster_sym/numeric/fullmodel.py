"""The unsimplified Equation Summary A-1 as numeric polynomial matrices.

After elimination of ``v, w, u_g, psi_g`` (and, optionally, some of the three
assumptions) the equations are linear in the motion variables with
coefficients that are polynomials of degree <= 2 in ``p``. Written as

    M(p) x = b(p) u,    y = c(p) x + d(p) u,   (y: delta_c'' or a gyro output)

with states ``x = (a_z, alpha, theta, q_1 .. q_n[, delta])``, input ``u`` the
nozzle angle ``delta`` (A1-1 ... A1-8, A1-10) or the actuator output
``delta_a`` (A1-9 added) and output ``y = delta_c'' = theta_ig + (SR)_rd
theta_dot_rg`` (A1-10), the poles of ``y/u`` are the roots of ``det M(p)`` and
its zeros the roots of the Rosenbrock system matrix
``[[M, -b], [c, d]]``, both found as generalized eigenvalue problems
(:func:`booster_sym.numeric.roots.matrix_polynomial_roots`), never from expanded
determinants.

The matrices are generated from the symbolic equations of
:mod:`booster_sym.symbolic.equations` by
:func:`booster_sym.symbolic.derivation.full_source`
and loaded from the disk cache; nothing is typed in twice.

A1-1's drag term follows the physics by default, ``(C_n_alpha - C_D) qS w``
(erratum ``A1-1-drag-sign``); ``drag="printed"`` gives the report's
``(C_n_alpha + C_D) qS w`` to reproduce the paper's own A-1. ``C_D qS`` enters
the eliminated A1-1 row only through that term (``w = -(I_E/I) delta``), so
the printed row is the compiled row evaluated with ``CD_qS`` negated; the other
rows keep ``CD_qS`` (``tests/test_summary_A1.py`` checks the premise
symbolically).

Terms beyond A-1 (:data:`booster_sym.symbolic.equations.BEYOND_A1`: the normal force
acting through the modes at the centre of pressure, and aerodynamic pitch
damping) are used where the values carry their constants (``phi_p_i``,
``lambda_p_i``, ``Cmq_qSl``) and any of them is nonzero: the compiled A-1
matrices plus the change the extended A-1 makes, which is derived (with sympy,
only then) by the same elimination and assumptions, once per model. Without
those constants, or with all of them 0, the model is A-1's, number for number.
The plunge term ``phi_p p q / V`` is dropped where ``V = 0``.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from booster_sym._base.levels import INPUTS, OUTPUTS, check_assumptions
from booster_sym.numeric.compiled import CompiledFull, full
from booster_sym.numeric.roots import (
    Zeros,
    count_modes,
    matrix_polynomial_roots,
    reference_frequency,
)
from booster_sym.numeric.solve import rosenbrock_transfer

__all__ = ["FullModel", "full_model", "full_zeros_poles", "INPUTS", "OUTPUTS",
           "DRAG_FORMS", "has_beyond"]

DRAG_FORMS: tuple[str, ...] = ("physics", "printed")
"""A1-1's drag term: the physics (default) or the printed form; the same words
as :data:`booster_sym.symbolic.equations.DRAG_FORMS` (not imported: the numeric path
imports no sympy)."""

_BEYOND_KEY = re.compile(r"(Cmq_qSl|phi_p_\d+|lambda_p_\d+)")


def has_beyond(values: Mapping[str, object]) -> bool:
    """Whether ``values`` carries a nonzero constant of a term beyond A-1.

    Parameters
    ----------
    values : mapping of str to float or array_like
        Vehicle constants by glossary name.

    Returns
    -------
    bool
        True where any of ``Cmq_qSl``, ``phi_p_i``, ``lambda_p_i`` is present
        and nonzero (anywhere in an array).
    """
    return any(_BEYOND_KEY.fullmatch(k) and np.any(np.asarray(x, dtype=float) != 0)
               for k, x in values.items())



@dataclass(frozen=True)
class FullModel:
    """The compiled A-1 system for ``n_modes`` modes and one input.

    Attributes
    ----------
    n_modes : int
        Number of bending modes.
    input : str
        ``"delta"`` or ``"delta_a"``.
    output : str
        ``"delta_c2"`` (the loop signal ``delta_c''``), ``"theta_dot_rg"`` or
        ``"theta_dot_ig"``.
    assumptions : tuple of str
        Assumptions applied (none: the unsimplified A-1).
    states : tuple of str
        Column order of ``M``.
    rows : tuple of str
        Equation labels, row order of ``M``.
    arguments : tuple of str
        Glossary names the matrices depend on.
    drag : str
        ``"physics"`` (default): A1-1's ``w`` term is ``(C_n_alpha - C_D) qS``;
        ``"printed"``: ``(C_n_alpha + C_D) qS`` as the report prints it.
    """

    n_modes: int
    input: str
    output: str
    assumptions: tuple[str, ...]
    states: tuple[str, ...]
    rows: tuple[str, ...]
    arguments: tuple[str, ...]
    _compiled: CompiledFull = field(repr=False)
    drag: str = "physics"

    def raw_matrices(self, values: Mapping[str, object]) -> np.ndarray:
        """All Rosenbrock coefficients, shape ``(3, size, size) + batch shape``.

        Values may be arrays (broadcast together); nothing is removed.

        Parameters
        ----------
        values : mapping of str to float or array_like
            The vehicle constants by glossary name (SI units); every name of
            :attr:`arguments` must be present.

        Returns
        -------
        numpy.ndarray
            ``R[k, row, col]``, the coefficient of ``p^k`` (constant first);
            the last row is the output, the last column the input.
        """
        out = self._evaluate(values)
        if self.drag == "printed" and "CD_qS" in self._compiled.arguments:
            flipped = dict(values)
            flipped["CD_qS"] = -np.asarray(values["CD_qS"], dtype=float)
            row = self.rows.index("A1-1")
            out[:, row] = self._evaluate(flipped)[:, row]
        return out

    def _evaluate(self, values: Mapping[str, object]) -> np.ndarray:
        """The compiled coefficients, shape ``(3, size, size) + batch``.

        The physics form, plus the terms beyond A-1 where ``values`` has them
        (:func:`has_beyond`).
        """
        c = self._compiled
        args = [np.asarray(values[a], dtype=float) for a in c.arguments]
        shape = np.broadcast_shapes(*(np.shape(a) for a in args))
        flat = c.matrices(*args)
        out = np.empty((len(flat),) + shape)
        for k, x in enumerate(flat):
            out[k] = x
        out = out.reshape((3, c.size, c.size) + shape)
        if has_beyond(values):
            delta = _beyond_change(self.n_modes, self.input, self.assumptions,
                                   self.output, self.states, self.rows)
            extra = delta(values)
            out = out + extra if extra.shape == out.shape else (
                np.broadcast_to(out, np.broadcast_shapes(out.shape, extra.shape))
                + extra)
        return out

    def system_matrix(self, values: Mapping[str, float]) -> np.ndarray:
        """The Rosenbrock matrix coefficients, shape (3, N+1, N+1).

        Row/column ``N`` are the output row and the input column. Where
        ``alpha`` enters no equation but A1-2 (no aerodynamics), ``alpha``
        and A1-2 are removed: ``alpha`` is then an output only.

        Parameters
        ----------
        values : mapping of str to float
            The vehicle constants by glossary name (SI units), as from
            :meth:`booster_sym.inputs.vehicle.Vehicle.values`.

        Returns
        -------
        numpy.ndarray
            ``R[k]``, the coefficient matrix of ``p^k``, for ``k = 0, 1, 2``.
        """
        R = self.raw_matrices(values)
        ia, ir = self.states.index("alpha"), self.rows.index("A1-2")
        col = np.abs(R[:, :, ia]).sum(axis=0)
        col[ir] = 0.0
        if not np.any(col):
            keep = [k for k in range(R.shape[1]) if k not in (ia,)]
            keep_r = [k for k in range(R.shape[1]) if k not in (ir,)]
            R = R[:, keep_r][:, :, keep]
        return R

    def transfer(self, values: Mapping[str, float], pv: complex) -> complex:
        """``y/u`` at the complex point ``pv`` (by a linear solve).

        Parameters
        ----------
        values : mapping of str to float
            The vehicle constants by glossary name (SI units), as from
            :meth:`booster_sym.inputs.vehicle.Vehicle.values`.
        pv : complex
            The value of the Laplace variable ``p`` (1/s).

        Returns
        -------
        complex
            The transfer function ``output/input`` at ``pv``.
        """
        return complex(rosenbrock_transfer(self.system_matrix(values), pv))

    def zeros_poles(self, values: Mapping[str, float]) -> tuple[Zeros, Zeros]:
        """Zeros and poles of ``y/u`` as :class:`booster_sym.numeric.roots.Zeros`.

        Parameters
        ----------
        values : mapping of str to float
            The vehicle constants by glossary name (SI units), as from
            :meth:`booster_sym.inputs.vehicle.Vehicle.values`.

        Returns
        -------
        zeros, poles : Zeros
            The finite zeros (roots of the Rosenbrock matrix) and poles (roots
            of ``det M``) in rad/s, with their backward errors.
        """
        R = self.system_matrix(values)
        w = reference_frequency(values, count_modes(values))
        z, zr, _, zb = matrix_polynomial_roots(R, w, with_bounds=True)
        P, pr, _, pb = matrix_polynomial_roots(R[:, :-1, :-1], w, with_bounds=True)
        return (Zeros(z, zr, "full-A1-rosenbrock", error_bounds=zb),
                Zeros(P, pr, "full-A1-det-M", error_bounds=pb))


@cache
def _beyond_change(n: int, input: str, assumptions: tuple[str, ...], output: str,
                   states: tuple[str, ...], rows: tuple[str, ...]):
    """The change of the Rosenbrock coefficients made by the terms beyond A-1.

    The extended A-1 (``equation_summary_A1(n, beyond="all")``) and A-1 itself
    go through the same elimination and assumptions as the compiled model; the
    difference of their coefficients, row by row, is lambdified with ``1/V``
    as its own argument (0 where ``V = 0``). The output row (A1-10) does not
    change.

    Returns
    -------
    callable
        ``f(values) -> ndarray`` of shape ``(3, size, size) + batch``; the
        constants beyond A-1 default to 0 where ``values`` lacks them.
    """
    import sympy as sp

    from booster_sym.symbolic.assumptions import apply_assumptions, assumption
    from booster_sym.symbolic.eliminate import eliminate
    from booster_sym.symbolic.equations import equation_summary_A1
    from booster_sym.symbolic.symbols import p, symbol

    chosen = [assumption(a) for a in assumptions]
    base = apply_assumptions(eliminate(equation_summary_A1(n)), chosen)
    ext = apply_assumptions(eliminate(equation_summary_A1(n, beyond="all")), chosen)
    variables = [symbol(k) for k in states] + [symbol(input)]
    V, inv_V = symbol("V"), sp.Symbol("inv_V")
    size = len(variables)
    entries = []
    for r, lab in enumerate(rows):
        cb, ce = base[lab].coefficients(), ext[lab].coefficients()
        for col, var in enumerate(variables):
            d = sp.cancel(ce.get(var, 0) - cb.get(var, 0))
            if d == 0:
                continue
            d = sp.expand(sp.cancel(d.xreplace({V: 1 / inv_V})))
            poly = sp.Poly(d, p)
            if poly.degree() > 2:
                raise ValueError(f"{lab}: coefficient of {var} has degree > 2 in p")
            for k, coef in enumerate(reversed(poly.all_coeffs())):
                if coef != 0:
                    entries.append((k, r, col, coef))
    free = sorted(set().union(*(e[3].free_symbols for e in entries)) if entries
                  else set(), key=lambda x: x.name)
    fn = sp.lambdify(free, [e[3] for e in entries], "numpy")
    names = [x.name for x in free]

    def change(values: Mapping[str, object]) -> np.ndarray:
        args = []
        for name in names:
            if name == "inv_V":
                v = np.asarray(values["V"], dtype=float)
                args.append(np.divide(1.0, v, out=np.zeros(np.shape(v)),
                                      where=v != 0))
            else:
                args.append(np.asarray(values.get(name, 0.0), dtype=float))
        shape = np.broadcast_shapes(*(np.shape(a) for a in args)) if args else ()
        out = np.zeros((3, size, size) + shape)
        for (k, r, col, _), x in zip(entries, fn(*args) if entries else [],
                                     strict=True):
            out[(k, r, col)] = x
        return out

    return change


@cache
def full_model(n: int, input: str = "delta", assumptions: tuple[str, ...] = (),
               output: str = "delta_c2", drag: str = "physics") -> FullModel:
    """Compile Equation Summary A-1 for ``n`` modes (or load it from the cache).

    Parameters
    ----------
    n : int
        Number of bending modes.
    input : {"delta", "delta_a"}
        Nozzle angle input, or actuator output with the nozzle equation A1-9.
    assumptions : tuple of str
        Names of assumptions to apply (``aero``, ``thrust-coupling``,
        ``nozzle-coupling``); the default, none, is the unsimplified model.
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}
        The loop signal ``delta_c'' = theta_ig + (SR)_rd theta_dot_rg``
        (default) or one gyro output (A1-10).
    drag : {"physics", "printed"}, default "physics"
        A1-1's drag term as the physics gives it, or as printed (erratum
        ``A1-1-drag-sign``: ``(C_n_alpha + C_D) qS w``).

    Returns
    -------
    FullModel
        The compiled model; the same object for the same arguments.
    """
    if input not in INPUTS:
        raise ValueError(f"input must be one of {INPUTS}, got {input!r}")
    if output not in OUTPUTS:
        raise ValueError(f"output must be one of {OUTPUTS}, got {output!r}")
    if drag not in DRAG_FORMS:
        raise ValueError(f"drag must be one of {DRAG_FORMS}, got {drag!r}")
    names = check_assumptions(assumptions)
    c = full(n, input, names, output)
    return FullModel(n, input, output, names, c.states, c.rows, c.arguments, c,
                     drag)


def full_zeros_poles(values: Mapping[str, float], input: str = "delta",
                     assumptions: Iterable[str] = (), output: str = "delta_c2",
                     drag: str = "physics") -> tuple[Zeros, Zeros]:
    """Zeros and poles of ``output/input`` of the (partly) unsimplified model.

    Parameters
    ----------
    values : mapping of str to float
        The vehicle constants by glossary name (SI units); the number of modes
        is read from the ``omega_i`` keys.
    input : {"delta", "delta_a"}, default "delta"
        Nozzle angle input, or actuator output with the nozzle equation A1-9.
    assumptions : iterable of str, default ()
        Names of assumptions to apply; none gives the unsimplified A-1.
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}, default "delta_c2"
        The loop signal ``delta_c''`` or one gyro output.
    drag : {"physics", "printed"}, default "physics"
        A1-1's drag term (:func:`full_model`).

    Returns
    -------
    zeros, poles : Zeros
        As :meth:`FullModel.zeros_poles`.
    """
    n = count_modes(values)
    return full_model(n, input, tuple(sorted(assumptions)), output,
                      drag).zeros_poles(values)
