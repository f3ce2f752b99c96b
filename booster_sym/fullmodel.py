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
(:func:`booster_sym.roots.matrix_polynomial_roots`), never from expanded
determinants.

The matrices are generated from the symbolic equations of
:mod:`booster_sym.equations` by :func:`booster_sym.derivation.full_source`
and loaded from the disk cache; nothing is typed in twice.

A1-1's drag term follows the physics by default, ``(C_n_alpha - C_D) qS w``
(erratum ``A1-1-drag-sign``); ``drag="printed"`` gives the report's
``(C_n_alpha + C_D) qS w`` to reproduce the paper's own A-1. ``C_D qS`` enters
the eliminated A1-1 row only through that term (``w = -(I_E/I) delta``), so
the printed row is the compiled row evaluated with ``CD_qS`` negated; the other
rows keep ``CD_qS`` (``tests/test_summary_A1.py`` checks the premise
symbolically).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from booster_sym.compiled import CompiledFull, full
from booster_sym.levels import INPUTS, OUTPUTS, check_assumptions
from booster_sym.roots import (
    Zeros,
    count_modes,
    matrix_polynomial_roots,
    reference_frequency,
)

__all__ = ["FullModel", "full_model", "full_zeros_poles", "INPUTS", "OUTPUTS",
           "DRAG_FORMS"]

DRAG_FORMS: tuple[str, ...] = ("physics", "printed")
"""A1-1's drag term: the physics (default) or the printed form; the same words
as :data:`booster_sym.equations.DRAG_FORMS` (not imported: the numeric path
imports no sympy)."""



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
        """The compiled (physics) coefficients, shape ``(3, size, size) + batch``."""
        c = self._compiled
        args = [np.asarray(values[a], dtype=float) for a in c.arguments]
        shape = np.broadcast_shapes(*(np.shape(a) for a in args))
        flat = c.matrices(*args)
        out = np.empty((len(flat),) + shape)
        for k, x in enumerate(flat):
            out[k] = x
        return out.reshape((3, c.size, c.size) + shape)

    def system_matrix(self, values: Mapping[str, float]) -> np.ndarray:
        """The Rosenbrock matrix coefficients, shape (3, N+1, N+1).

        Row/column ``N`` are the output row and the input column. Where
        ``alpha`` enters no equation but A1-2 (no aerodynamics), ``alpha``
        and A1-2 are removed: ``alpha`` is then an output only.

        Parameters
        ----------
        values : mapping of str to float
            The vehicle constants by glossary name (SI units), as from
            :meth:`booster_sym.vehicle.Vehicle.values`.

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
            :meth:`booster_sym.vehicle.Vehicle.values`.
        pv : complex
            The value of the Laplace variable ``p`` (1/s).

        Returns
        -------
        complex
            The transfer function ``output/input`` at ``pv``.
        """
        R = self.system_matrix(values)
        S = R[0] + pv * R[1] + pv * pv * R[2]
        M, b = S[:-1, :-1], -S[:-1, -1]
        c, d = S[-1, :-1], S[-1, -1]
        x = np.linalg.solve(M, b)
        return complex(c @ x + d)

    def zeros_poles(self, values: Mapping[str, float]) -> tuple[Zeros, Zeros]:
        """Zeros and poles of ``y/u`` as :class:`booster_sym.roots.Zeros`.

        Parameters
        ----------
        values : mapping of str to float
            The vehicle constants by glossary name (SI units), as from
            :meth:`booster_sym.vehicle.Vehicle.values`.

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
