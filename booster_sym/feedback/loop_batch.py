"""The closed loop of a batch of vehicles, arrays throughout (sweeps, Monte Carlo).

A :class:`LoopBatch` is ``K`` vehicles of one structure (a batch
:class:`~booster_sym.numeric.model.BoosterModel` at the simplified or approximate
level) each in its loop: one :class:`~booster_sym.inputs.controller.Controller`
for all, or one per vehicle (a gain schedule, Greensite's time-varying
bending filter) of equal structure. It is :class:`booster_sym.feedback.loop.Loop`
without the per-vehicle Python:

* the closed-loop matrix polynomials of all ``K`` loops at once, assembled by
  the same code as the single loop's
  (:func:`booster_sym.numeric.pencil.closed_loop_matrix`
  with array coefficients), their roots by one stacked shifted eigenvalue
  problem (:func:`booster_sym.numeric.pencil.closed_loop_eigenvalues`);
* the open-loop function ``L(p) = S_oc (PF)_c2 delay (PF)_n (RF)_b`` from the
  Fig. 2 path polynomials (``theta_bar/delta``, ``q_i/delta``) and the
  gyro equations A2-6, evaluated at a ``(K, F)`` array of points;
* :func:`batch_verdicts`: the definitions of
  :func:`booster_sym.feedback.verdicts.analyze_loop` (bands, gain/phase stabilization,
  attenuation, phase and gain margins, rigid-body margins, the c2 phase a
  mode needs and its departure angle) on a per-vehicle frequency grid
  (geometric, plus points clustered at every singularity near the axis,
  uniform in a pole's phase), every interval across which ``L`` turns by
  more than 15 deg or changes by more than a factor 1.5 split into 8 (twice),
  crossings refined by regula falsi (Illinois), band peaks by golden-section
  search, all vectorized over the batch.

Each row's results agree with ``Loop(model.row(k), controller)`` and
:func:`~booster_sym.feedback.verdicts.analyze_loop` (tested: the matrices exactly,
the margins to 1e-6, the peaks to the refinement's resolution).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numba
import numpy as np

from booster_sym._base.jsondoc import finite_or_none as _opt
from booster_sym.feedback.bands import band_edges as _bands
from booster_sym.feedback.bands import bisect_rows as _bisect_rows
from booster_sym.feedback.bands import peak_in_band
from booster_sym.feedback.loop import Loop, nozzle_arrays
from booster_sym.feedback.verdicts import ModeVerdict, RigidMargins
from booster_sym.inputs.controller import Controller, Rational
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.pencil import (
    closed_loop_eigenvalues,
    closed_loop_matrix,
    gyro_rows,
    output_matrix,
)

__all__ = ["BatchVerdicts", "LoopBatch", "RationalBatch", "batch_verdicts"]


# ----------------------------------------------------------------------
# stacked rational functions


class RationalBatch:
    """``K`` proper rational functions of one order, coefficients highest first.

    Parameters
    ----------
    num, den : array_like
        Shape ``(K, k + 1)`` (the numerator padded with leading zeros);
        ``den[:, 0]`` non-zero.
    """

    def __init__(self, num: np.ndarray, den: np.ndarray) -> None:
        self.num = np.atleast_2d(np.asarray(num, dtype=float))
        self.den = np.atleast_2d(np.asarray(den, dtype=float))
        if self.num.shape != self.den.shape:
            raise ValueError(f"numerators {self.num.shape} and denominators "
                             f"{self.den.shape} differ in shape")
        if np.any(self.den[:, 0] == 0):
            raise ValueError("a denominator's leading coefficient is zero")

    @classmethod
    def from_rationals(cls, units: Sequence[Rational], what: str = "unit"
                       ) -> RationalBatch:
        """Stack single functions of one order.

        Parameters
        ----------
        units : sequence of Rational
        what : str
            Named in the error.

        Returns
        -------
        RationalBatch

        Raises
        ------
        ValueError
            The orders differ.
        """
        orders = {u.order for u in units}
        if len(orders) != 1:
            raise ValueError(f"the {what} changes order within the batch: "
                             f"{sorted(orders)}")
        k = orders.pop()
        num = np.array([np.concatenate([np.zeros(k + 1 - len(u.num)), u.num])
                        for u in units])
        den = np.array([u.den for u in units])
        return cls(num, den)

    def __len__(self) -> int:
        return len(self.den)

    @property
    def order(self) -> int:
        """The common denominator degree."""
        return self.den.shape[1] - 1

    @property
    def is_unity(self) -> bool:
        """Every row is exactly 1."""
        return bool(np.all(self.num / self.den[:, :1] == self.den / self.den[:, :1]))

    def take(self, rows: np.ndarray | slice) -> RationalBatch:
        """The functions of some rows.

        Parameters
        ----------
        rows : array of int or slice

        Returns
        -------
        RationalBatch
        """
        return RationalBatch(self.num[rows], self.den[rows])

    def __call__(self, p: np.ndarray) -> np.ndarray:
        """Each row's function at that row's points, ``p`` of shape ``(K, ...)``."""
        p = np.asarray(p)
        extra = (1,) * (p.ndim - 1)
        n = np.zeros(p.shape, dtype=complex)
        d = np.zeros(p.shape, dtype=complex)
        for j in range(self.den.shape[1]):
            n = n * p + self.num[:, j].reshape(-1, *extra)
            d = d * p + self.den[:, j].reshape(-1, *extra)
        return n / d

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Every row's controllable-form realization (:meth:`Rational.state_space`).

        Returns
        -------
        A, B, C, D : numpy.ndarray
            Shapes ``(K, k, k)``, ``(K, k)``, ``(K, k)``, ``(K,)``.
        """
        K, k = len(self), self.order
        den = self.den / self.den[:, :1]
        num = self.num / self.den[:, :1]
        D = num[:, 0].copy()
        C = num[:, 1:] - D[:, None] * den[:, 1:]
        A = np.zeros((K, k, k))
        if k:
            A[:, 0, :] = -den[:, 1:]
            A[:, 1:, :-1] = np.eye(k - 1)
        B = np.zeros((K, k))
        if k:
            B[:, 0] = 1.0
        return A, B, C, D

    def _companion_roots(self, c: np.ndarray) -> np.ndarray:
        K, k = c.shape[0], c.shape[1] - 1
        if k == 0:
            return np.zeros((K, 0), dtype=complex)
        comp = np.zeros((K, k, k))
        comp[:, 0, :] = -c[:, 1:] / c[:, :1]
        comp[:, 1:, :-1] = np.eye(k - 1)
        return np.linalg.eigvals(comp).astype(complex)

    def poles(self) -> np.ndarray:
        """Each row's poles, shape ``(K, k)`` (companion eigenvalues).

        Returns
        -------
        numpy.ndarray
        """
        return self._companion_roots(self.den)

    def zeros(self) -> np.ndarray:
        """Each row's finite zeros, shape ``(K, deg)`` (the common numerator degree).

        Returns
        -------
        numpy.ndarray
        """
        lead = np.nonzero(np.any(self.num != 0, axis=0))[0]
        if not len(lead):
            return np.zeros((len(self), 0), dtype=complex)
        c = self.num[:, lead[0]:]
        if np.any(c[:, 0] == 0):  # a degree that changes within the batch
            return np.full((len(self), c.shape[1] - 1), np.nan + 0j)
        return self._companion_roots(c)


def _stack_units(units: Sequence[Rational], what: str, index: np.ndarray
                 ) -> RationalBatch:
    """Row ``k`` is ``units[index[k]]``."""
    return RationalBatch.from_rationals(units, what).take(index)


def _nozzle_batch(model: BoosterModel) -> RationalBatch:
    """The level's ``(PF)_n`` of every row (as :func:`.loop._nozzle`)."""
    num, den = nozzle_arrays(model)
    for lead in range(3):
        nz = den[:, lead] != 0
        if np.all(nz):
            break
        if np.any(nz):
            raise ValueError("the nozzle (PF)_n changes order within the batch")
    else:
        raise ValueError("the nozzle (PF)_n has a zero denominator")
    if np.any(num[:, :lead] != 0):
        raise ValueError("the nozzle (PF)_n is improper in some row")
    return RationalBatch(num[:, lead:], den[:, lead:])


# ----------------------------------------------------------------------
# the batch of loops


class LoopBatch:
    """``K`` vehicles of one structure, each in its flight control loop.

    Parameters
    ----------
    model : BoosterModel
        A batch (:meth:`BoosterModel.from_arrays`) or one vehicle, at the
        ``"simplified"`` or ``"approximate"`` level.
    controller : Controller or sequence of Controller
        One for all rows, or one per row (equal unit orders and actuator
        kind), or with ``index`` a list of ``U`` distinct ones. A
        controller's ``SR_rd`` (if given) replaces the vehicle's.
    S_oc : float or array_like, optional
        The loop gain per row (default the controllers').
    index : array_like of int, optional
        Row ``k`` uses ``controller[index[k]]`` (e.g. samples x times of a
        flight: the times' controllers, tiled).

    Raises
    ------
    ValueError
        The full level, a sequence of the wrong length, or units whose
        order changes within the batch.
    """

    def __init__(self, model: BoosterModel,
                 controller: Controller | Sequence[Controller],
                 S_oc: float | np.ndarray | None = None,
                 index: np.ndarray | None = None) -> None:
        if model.level not in ("simplified", "approximate"):
            raise ValueError("the batched loop needs level 'simplified' or "
                             "'approximate' (the full level is closed per vehicle: "
                             "booster_sym.feedback.loop.Loop)")
        ctrls = [controller] if isinstance(controller, Controller) else list(controller)
        K = len(model) if model.batch else 1
        if index is None:
            if len(ctrls) not in (1, K):
                raise ValueError(f"{len(ctrls)} controllers for {K} vehicles")
            index = np.zeros(K, dtype=int) if len(ctrls) == 1 else np.arange(K)
        index = np.asarray(index, dtype=int)
        if index.shape != (K,) or index.min(initial=0) < 0 or \
                index.max(initial=0) >= len(ctrls):
            raise ValueError(f"index must be {K} integers in [0, {len(ctrls)})")
        self.controllers = ctrls
        """The controller(s): one, one per row, or those ``index`` points to."""
        self.index = index
        """Row ``k``'s controller is ``controllers[index[k]]``."""
        SR = [c.SR_rd for c in ctrls]
        values = model.values() if model.batch else {
            k: np.array([v]) for k, v in model.values().items()}
        if any(s is not None for s in SR):
            if any(s is None for s in SR):
                raise ValueError("some controllers set SR_rd and some do not")
            values = dict(values)
            values["SR_rd"] = np.asarray(SR, dtype=float)[index]
        if not model.batch or any(s is not None for s in SR):
            model = BoosterModel.from_arrays(values, model.n_modes, level=model.level,
                                             name=model.name)
        self.model = model
        """The batch (with the controllers' SR_rd)."""
        self.size = K
        self.n_modes = model.n_modes
        kinds = {c.actuator.model == "vehicle" for c in ctrls}
        if len(kinds) != 1:
            raise ValueError(f"the actuator changes kind within the batch: {kinds}")
        if kinds == {True}:
            self.actuator = _nozzle_batch(model)
        else:
            self.actuator = _stack_units([c.actuator.rational() for c in ctrls],
                                         "actuator", index)
        self.forward = _stack_units([c.forward() for c in ctrls], "forward path",
                                    index)
        self.c1 = _stack_units([c.c1 for c in ctrls], "c1", index)
        self.c3 = _stack_units([c.c3 for c in ctrls], "c3", index)
        self.c2 = _stack_units([c.c2 for c in ctrls], "c2", index)
        gains = np.array([c.S_oc for c in ctrls], dtype=float)[index] \
            if S_oc is None else np.asarray(S_oc, dtype=float)
        self.S_oc = np.broadcast_to(gains, (K,)).copy()
        """The loop gain per row."""
        self.SR_rd = np.broadcast_to(np.asarray(model.values()["SR_rd"], float),
                                     (K,)).copy()
        self.w_ref = np.broadcast_to(np.asarray(model.reference_frequency(), float),
                                     (K,)).copy()
        paths = model.path_coefficients()
        b = np.broadcast_to
        num, den = paths["rigid"]
        self._rigid_num = np.stack([b(np.asarray(c, float), (K,)) for c in num], 1)
        self._rigid_den = b(np.asarray(den[0], float), (K,)).copy()
        n = self.n_modes
        self._mode_num = np.zeros((K, n, 3))
        self._mode_den = np.zeros((K, n, 3))
        for i in range(n):
            mn, md = paths[f"mode_{i + 1}"]
            for k in range(3):
                self._mode_num[:, i, k] = b(np.asarray(mn[k], float), (K,))
                self._mode_den[:, i, k] = b(np.asarray(md[k], float), (K,))
        self._lam_ig = model.mode_array("lambda_ig").reshape(K, n)
        self._lam_rg = model.mode_array("lambda_rg").reshape(K, n)

    def __len__(self) -> int:
        return self.size

    def controller(self, k: int) -> Controller:
        """The controller of row ``k`` (with the row's gain).

        Parameters
        ----------
        k : int

        Returns
        -------
        Controller
        """
        c = self.controllers[int(self.index[k])]
        return replace(c, S_oc=float(self.S_oc[k]))

    def row(self, k: int) -> Loop:
        """Row ``k`` as a per-vehicle :class:`~booster_sym.feedback.loop.Loop`.

        Parameters
        ----------
        k : int

        Returns
        -------
        Loop
        """
        return Loop(self.model.row(k), self.controller(k))

    # ------------------------------------------------------------------
    # matrices and roots

    def rosenbrock(self) -> np.ndarray:
        """The booster's Rosenbrock coefficients of every row, ``(K, 3, N, N)``.

        As :func:`booster_sym.numeric.roots.rosenbrock_raw`: rows and columns
        ``theta_bar``, the modes' ``q_i``, last the output row and the input
        (``delta``) column.

        Returns
        -------
        numpy.ndarray
        """
        K, n = self.size, self.n_modes
        N = n + 2
        R = np.zeros((K, 3, N, N))
        R[:, 2, 0, 0] = self._rigid_den
        R[:, :, 0, N - 1] = -self._rigid_num
        R[:, 0, N - 1, 0], R[:, 1, N - 1, 0] = 1.0, self.SR_rd
        for i in range(n):
            R[:, :, i + 1, i + 1] = self._mode_den[:, i]
            R[:, :, i + 1, N - 1] = -self._mode_num[:, i]
            R[:, 0, N - 1, i + 1] = -self._lam_ig[:, i]
            R[:, 1, N - 1, i + 1] = -self.SR_rd * self._lam_rg[:, i]
        return R

    def _rows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        R = self.rosenbrock()
        att, rate = gyro_rows(R.shape[-1], self._lam_ig, self._lam_rg)
        return R, att, rate

    def closed_loop_matrices(self, S_oc: float | np.ndarray | None = None
                             ) -> np.ndarray:
        """The closed-loop matrix polynomial of every row, ``(K, 3, M, M)``.

        Parameters
        ----------
        S_oc : float or array_like, optional
            Default the rows' gains.

        Returns
        -------
        numpy.ndarray
        """
        k = self.S_oc if S_oc is None else np.broadcast_to(
            np.asarray(S_oc, dtype=float), (self.size,))
        R, att, rate = self._rows()
        return closed_loop_matrix(R, att, rate, self.c1, self.c3, self.SR_rd,
                                  self.forward, self.actuator, k)

    def rosenbrock_B1(self) -> np.ndarray:
        """The Rosenbrock matrix of B-1 of every row (input column last).

        Returns
        -------
        numpy.ndarray
        """
        R, att, rate = self._rows()
        return output_matrix(R, att, rate, self.c1, self.c3, self.SR_rd)

    def closed_loop_poles(self) -> np.ndarray:
        """The closed-loop roots of every row, ``(K, M)`` (``nan`` padded).

        Returns
        -------
        numpy.ndarray
        """
        return closed_loop_eigenvalues(self.closed_loop_matrices(), self.w_ref)

    def zeros_B1(self) -> np.ndarray:
        """The zeros of B-1 of every row, ``(K, 2n + u + v + 3)`` (``nan`` padded).

        Without c1 and c3 the batched zeros of the model
        (:meth:`BoosterModel.zeros`), otherwise the roots of the batched
        Rosenbrock matrices.

        Returns
        -------
        numpy.ndarray
        """
        if self.c1.is_unity and self.c3.is_unity:
            try:
                return np.asarray(self.model.zeros(), dtype=complex).reshape(
                    self.size, -1)
            except ValueError:  # a degenerate row (S_theta = 0 ...): the pencil
                pass
        return closed_loop_eigenvalues(self.rosenbrock_B1(), self.w_ref)

    def mode_poles(self) -> np.ndarray:
        """Each row's open-loop pole of each mode (``Im >= 0``), ``(K, n)``.

        Returns
        -------
        numpy.ndarray
        """
        n = self.n_modes
        p = np.asarray(self.model.poles(), dtype=complex).reshape(self.size, -1)
        p = p[:, 2:].reshape(self.size, n, 2)
        return np.where(p[..., 0].imag >= p[..., 1].imag, p[..., 0], p[..., 1])

    def open_loop_poles(self) -> np.ndarray:
        """Poles of ``(PF)_bcs`` of every row: booster, c3, c1, forward, actuator.

        Returns
        -------
        numpy.ndarray
        """
        parts = [np.asarray(self.model.poles(), dtype=complex).reshape(self.size, -1)]
        for u in (self.c3, self.c1, self.forward, self.actuator):
            if not u.is_unity:
                parts.append(u.poles())
        return np.concatenate(parts, axis=1)

    def open_loop_zeros(self) -> np.ndarray:
        """Finite zeros of ``(PF)_bcs`` of every row (``nan`` padded).

        Returns
        -------
        numpy.ndarray
        """
        parts = [self.zeros_B1()]
        for u in (self.forward, self.actuator):
            if not u.is_unity:
                parts.append(u.zeros())
        return np.concatenate(parts, axis=1)

    # ------------------------------------------------------------------
    # responses

    def rf(self, p: np.ndarray, rows: np.ndarray | slice = slice(None)) -> np.ndarray:
        """``(RF)_b[delta; delta_c'']`` with c1 and c3 at each row's points.

        Parameters
        ----------
        p : numpy.ndarray
            Shape ``(R, F)``: the points of each selected row.
        rows : array of int or slice
            The rows (default all).

        Returns
        -------
        numpy.ndarray
            Complex, shaped as ``p``.
        """
        p = np.asarray(p, dtype=complex)
        rn = self._rigid_num[rows]
        theta = (rn[:, :1] + p * (rn[:, 1:2] + p * rn[:, 2:3])) / (
            self._rigid_den[rows][:, None] * p * p)
        att = theta.copy()
        rate = theta.copy()
        mn, md = self._mode_num[rows], self._mode_den[rows]
        li, lr = self._lam_ig[rows], self._lam_rg[rows]
        for i in range(self.n_modes):
            q = (mn[:, i, :1] + p * (mn[:, i, 1:2] + p * mn[:, i, 2:3])) / (
                md[:, i, :1] + p * (md[:, i, 1:2] + p * md[:, i, 2:3]))
            att -= li[:, i:i + 1] * q
            rate -= lr[:, i:i + 1] * q
        c3 = 1.0 if self.c3.is_unity else self.c3.take(rows)(p)
        c1 = 1.0 if self.c1.is_unity else self.c1.take(rows)(p)
        return c3 * att + self.SR_rd[rows][:, None] * c1 * p * rate

    def open_loop(self, p: np.ndarray, rows: np.ndarray | slice = slice(None),
                  without_c2: bool = False) -> np.ndarray:
        """``(PF)_bcs = S_oc (PF)_c2 delay (PF)_n (RF)_b`` at each row's points.

        Compiled (numba): the same expression as :meth:`rf` times the gain,
        the forward path and the actuator, point by point.

        Parameters
        ----------
        p : numpy.ndarray
            Shape ``(R, F)``.
        rows : array of int or slice
        without_c2 : bool
            Leave ``(PF)_c2`` out (the departure rule's residue).

        Returns
        -------
        numpy.ndarray
        """
        p = np.ascontiguousarray(np.asarray(p, dtype=complex))
        idx = np.arange(self.size)[rows] if isinstance(rows, slice) else \
            np.ascontiguousarray(np.asarray(rows, dtype=np.int64))
        flags = np.array([not self.c1.is_unity, not self.c3.is_unity, without_c2])
        return _open_loop_kernel(
            p, idx, self._rigid_num, self._rigid_den, self._mode_num, self._mode_den,
            self._lam_ig, self._lam_rg, self.SR_rd, self.S_oc,
            self.forward.num, self.forward.den, self.actuator.num,
            self.actuator.den, self.c1.num, self.c1.den, self.c3.num, self.c3.den,
            self.c2.num, self.c2.den, flags)


_JIT = {"cache": True, "error_model": "numpy", "nogil": True}


@numba.njit(**_JIT)
def _div(a: complex, b: complex) -> complex:
    """``a / b``, infinite (or nan) at ``b = 0`` as numpy's, not an exception."""
    if b.real == 0.0 and b.imag == 0.0:
        if a.real == 0.0 and a.imag == 0.0:
            return complex(np.nan, np.nan)
        return complex(np.inf, np.inf)
    return a / b


@numba.njit(**_JIT)
def _ratio(num: np.ndarray, den: np.ndarray, s: complex) -> complex:
    n = 0j
    d = 0j
    for j in range(den.shape[0]):
        n = n * s + num[j]
        d = d * s + den[j]
    return _div(n, d)


@numba.njit(**_JIT)
def _open_loop_kernel(p, rows, rn, rd, mn, md, lig, lrg, SR, S, fn, fd, an, ad,
                      c1n, c1d, c3n, c3d, c2n, c2d, flags):  # pragma: no cover
    R, F = p.shape
    n = mn.shape[1]
    out = np.empty((R, F), dtype=np.complex128)
    for a in range(R):
        k = rows[a]
        for j in range(F):
            s = p[a, j]
            th = _div(rn[k, 0] + s * (rn[k, 1] + s * rn[k, 2]), rd[k] * s * s)
            att = th
            rate = th
            for i in range(n):
                q = _div(mn[k, i, 0] + s * (mn[k, i, 1] + s * mn[k, i, 2]),
                         md[k, i, 0] + s * (md[k, i, 1] + s * md[k, i, 2]))
                att -= lig[k, i] * q
                rate -= lrg[k, i] * q
            if flags[0]:
                rate = rate * _ratio(c1n[k], c1d[k], s)
            if flags[1]:
                att = att * _ratio(c3n[k], c3d[k], s)
            v = S[k] * _ratio(fn[k], fd[k], s) * _ratio(an[k], ad[k], s) * (
                att + SR[k] * s * rate)
            if flags[2]:
                v = _div(v, _ratio(c2n[k], c2d[k], s))
            out[a, j] = v
    return out


# ----------------------------------------------------------------------
# batched verdicts


@dataclass(frozen=True)
class BatchVerdicts:
    """The verdicts of :func:`booster_sym.feedback.verdicts.analyze_loop` for every row.

    Arrays of shape ``(K,)`` or ``(K, n)`` (modes); ``nan`` where a
    quantity does not exist (as ``None`` in the per-vehicle verdicts).

    Attributes
    ----------
    closed_loop_poles : numpy.ndarray
        ``(K, M)``, ``nan`` padded.
    stable : numpy.ndarray
        ``(K,)`` bool.
    frequency, band_lo, band_hi : numpy.ndarray
        ``(K, n)``: ``|p_i|`` and the mode bands.
    peak_gain_db, attenuation_db, phase_margin_deg, gain_margin_db,
    phase_crossover : numpy.ndarray
        ``(K, n)``; attenuation only where gain-stabilized, the phase margin
        only where phase-stabilized (negative where the mode's closed-loop
        pole is unstable).
    gain_stabilized : numpy.ndarray
        ``(K, n)`` bool.
    required_c2_phase_deg, c2_phase_deg, departure_deg : numpy.ndarray
        ``(K, n)``.
    closed_loop_pole : numpy.ndarray
        ``(K, n)`` complex: the closed-loop root nearest each mode pole.
    closed_loop_stable, meets : numpy.ndarray
        ``(K, n)`` bool.
    rigid_gain_margin_db, rigid_gain_margin_lower_db, rigid_phase_margin_deg,
    crossover, rigid_phase_crossover, top_rigid : numpy.ndarray
        ``(K,)``.
    high_gain_margin_db, high_phase_crossover : numpy.ndarray
        ``(K,)``: the nearest ``-1`` crossing above the highest mode band.
    unit_crossings : tuple of numpy.ndarray
        ``(row, band, omega)`` of every ``|L| = 1`` crossing (band ``-1``:
        rigid body, ``n``: above the modes).
    gain_margin_db_required, phase_margin_deg_required : float
    """

    closed_loop_poles: np.ndarray
    stable: np.ndarray
    frequency: np.ndarray
    band_lo: np.ndarray
    band_hi: np.ndarray
    peak_gain_db: np.ndarray
    gain_stabilized: np.ndarray
    attenuation_db: np.ndarray
    phase_margin_deg: np.ndarray
    gain_margin_db: np.ndarray
    phase_crossover: np.ndarray
    required_c2_phase_deg: np.ndarray
    c2_phase_deg: np.ndarray
    departure_deg: np.ndarray
    closed_loop_pole: np.ndarray
    closed_loop_stable: np.ndarray
    meets: np.ndarray
    rigid_gain_margin_db: np.ndarray
    rigid_gain_margin_lower_db: np.ndarray
    rigid_phase_margin_deg: np.ndarray
    crossover: np.ndarray
    rigid_phase_crossover: np.ndarray
    top_rigid: np.ndarray
    high_gain_margin_db: np.ndarray
    high_phase_crossover: np.ndarray
    unit_crossings: tuple[np.ndarray, np.ndarray, np.ndarray]
    gain_margin_db_required: float
    phase_margin_deg_required: float

    def __len__(self) -> int:
        return len(self.stable)

    def margin(self) -> np.ndarray:
        """Each mode's margin in its own kind, ``(K, n)``.

        The attenuation (dB) of a gain-stabilized mode, the phase margin
        (deg) of a phase-stabilized one (``nan`` where none exists).

        Returns
        -------
        numpy.ndarray
        """
        return np.where(self.gain_stabilized, self.attenuation_db,
                        self.phase_margin_deg)

    def mode_verdicts(self, k: int) -> list:
        """Row ``k``'s per-mode verdicts as :class:`~.verdicts.ModeVerdict`.

        Parameters
        ----------
        k : int

        Returns
        -------
        list of ModeVerdict
        """
        rows, bands, om = self.unit_crossings
        out = []
        for i in range(self.frequency.shape[1]):
            sel = (rows == k) & (bands == i)
            gain = bool(self.gain_stabilized[k, i])
            out.append(ModeVerdict(
                mode=i + 1, stabilization="gain" if gain else "phase",
                frequency=float(self.frequency[k, i]),
                band=(float(self.band_lo[k, i]), float(self.band_hi[k, i])),
                peak_gain_db=float(self.peak_gain_db[k, i]),
                attenuation_db=_opt(self.attenuation_db[k, i]) if gain else None,
                phase_margin_deg=None if gain else _opt(self.phase_margin_deg[k, i]),
                gain_margin_db=_opt(self.gain_margin_db[k, i]),
                phase_crossover=_opt(self.phase_crossover[k, i]),
                unit_crossings=tuple(float(x) for x in np.sort(om[sel])),
                required_c2_phase_deg=float(self.required_c2_phase_deg[k, i]),
                c2_phase_deg=float(self.c2_phase_deg[k, i]),
                departure_deg=float(self.departure_deg[k, i]),
                closed_loop_pole=complex(self.closed_loop_pole[k, i]),
                closed_loop_stable=bool(self.closed_loop_stable[k, i]),
                meets=bool(self.meets[k, i])))
        return out

    def rigid_margins(self, k: int):
        """Row ``k``'s :class:`~booster_sym.feedback.verdicts.RigidMargins`.

        Parameters
        ----------
        k : int

        Returns
        -------
        RigidMargins
        """
        top = float(self.top_rigid[k])
        return RigidMargins(
            gain_margin_db=_opt(self.rigid_gain_margin_db[k]),
            gain_margin_lower_db=_opt(self.rigid_gain_margin_lower_db[k]),
            phase_margin_deg=_opt(self.rigid_phase_margin_deg[k]),
            crossover=_opt(self.crossover[k]),
            phase_crossover=_opt(self.rigid_phase_crossover[k]),
            band=(0.0, top if math.isfinite(top) else math.inf))


def _wrap(deg: np.ndarray) -> np.ndarray:
    out = np.remainder(deg + 180.0, 360.0) - 180.0
    return np.where(out == -180.0, 180.0, out)


GEOMETRIC_POINTS = 120
"""Geometric grid points per vehicle (over the span of the singularities x 1e+-3)."""

CLUSTER = np.concatenate([np.tan(np.radians(np.linspace(-88.0, 88.0, 23))),
                          [-1e3, -200.0, -60.0, 60.0, 200.0, 1e3]])
"""Offsets ``t`` of the points ``omega_d + sigma t`` at each near-axis
singularity: uniform in the phase of a single pole (8 deg apart), then far out."""


def _grid(sing: np.ndarray, w_ref: np.ndarray) -> np.ndarray:
    """Per row: a geometric grid and points clustered at the near-axis singularities."""
    K = len(w_ref)
    mag = np.where(np.isfinite(sing) & (np.abs(sing) > 0), np.abs(sing), np.nan)
    with np.errstate(all="ignore"):
        lo = 1e-3 * np.fmin(w_ref, np.nanmin(np.where(np.isnan(mag), np.inf, mag), 1))
        hi = 1e3 * np.fmax(w_ref, np.nanmax(np.where(np.isnan(mag), 0.0, mag), 1))
    u = np.linspace(0.0, 1.0, GEOMETRIC_POINTS)
    geo = lo[:, None] * (hi / lo)[:, None] ** u[None, :]
    t = CLUSTER
    near = np.isfinite(sing) & (sing.imag > 0) & (np.abs(sing.real) <= sing.imag)
    sig = np.maximum(np.abs(sing.real), 1e-9 * np.abs(sing))
    pts = sing.imag[:, :, None] + sig[:, :, None] * t[None, None, :]
    pts = np.where(near[:, :, None] & (pts > 0), pts, np.nan).reshape(K, -1)
    pts = np.sort(pts, axis=1)  # nan last: keep the widest row's valid points
    width = int(np.max(np.sum(np.isfinite(pts), axis=1), initial=0))
    w = np.concatenate([geo, pts[:, :width]], axis=1)
    w = np.where(np.isfinite(w), w, lo[:, None])  # unused points: duplicates
    return np.sort(w, axis=1)


REFINE_PASSES = 2
"""Passes of the splitting (:func:`_subdivide`: each rough interval into 8)."""

REFINE_DEG = 15.0
"""An interval is refined where ``L`` turns by more than this (deg) or its
magnitude changes by more than the factor :data:`REFINE_GAIN` across it."""

REFINE_GAIN = 1.5


_COS_TURN = math.cos(math.radians(REFINE_DEG))


@numba.njit(**_JIT)
def _rough_pair(ha: complex, hb: complex, a: float, b: float) -> bool:
    """Whether ``L`` turns or grows fast from ``a`` to ``b``."""
    if not b > a:
        return False
    ma, mb = abs(ha), abs(hb)
    if not (math.isfinite(ma) and math.isfinite(mb)) or ma == 0.0 or mb == 0.0:
        return False
    if mb > REFINE_GAIN * ma or ma > REFINE_GAIN * mb:
        return True
    return (ha.real * hb.real + ha.imag * hb.imag) < _COS_TURN * ma * mb


@numba.njit(**_JIT)
def _rough_grid(w: np.ndarray, h: np.ndarray) -> np.ndarray:  # pragma: no cover
    K, F = w.shape
    out = np.zeros((K, F - 1), dtype=np.bool_)
    for k in range(K):
        for j in range(F - 1):
            out[k, j] = _rough_pair(h[k, j], h[k, j + 1], w[k, j], w[k, j + 1])
    return out


@numba.njit(**_JIT)
def _rough_flat(a, b, ha, hb) -> np.ndarray:  # pragma: no cover
    out = np.zeros(len(a), dtype=np.bool_)
    for j in range(len(a)):
        out[j] = _rough_pair(ha[j], hb[j], a[j], b[j])
    return out


def _subdivide(lb: LoopBatch, rows: np.ndarray, a: np.ndarray, b: np.ndarray,
               ha: np.ndarray, hb: np.ndarray) -> tuple[np.ndarray, ...]:
    """Each interval split into 8 (geometric): the 8 pieces and the 7 new points.

    Two crossings of the negative real axis (or of the unit circle) within
    one interval would cancel in a sign test; where ``L`` changes little
    across an interval (:func:`_rough_pair`) they cannot occur, elsewhere the
    interval is split.
    """
    m = len(rows)
    u = np.arange(1, 8) / 8.0
    pts = a[:, None] * (b / a)[:, None] ** u[None, :]  # (m, 7)
    hp = lb.open_loop(1j * pts.reshape(-1, 1), np.repeat(rows, 7))[:, 0].reshape(m, 7)
    nodes = np.concatenate([a[:, None], pts, b[:, None]], axis=1)  # (m, 9)
    hn = np.concatenate([ha[:, None], hp, hb[:, None]], axis=1)
    pieces = (np.repeat(rows, 8), nodes[:, :-1].reshape(-1), nodes[:, 1:].reshape(-1),
              hn[:, :-1].reshape(-1), hn[:, 1:].reshape(-1))
    return pieces, (np.repeat(rows, 7), pts.reshape(-1), hp.reshape(-1))


def _band_of(lb_lo: np.ndarray, lb_hi: np.ndarray, top: np.ndarray, rows: np.ndarray,
             x: np.ndarray) -> np.ndarray:
    """The band index of frequencies ``x`` of rows: -1 rigid, i mode, n above."""
    n = lb_lo.shape[1]
    band = np.full(len(x), -2, dtype=int)
    band[x < top[rows]] = -1
    for i in range(n):
        inside = (x >= lb_lo[rows, i]) & (x <= lb_hi[rows, i]) & (band == -2)
        band[inside] = i
    band[band == -2] = n
    return band


def _group_pick(rows: np.ndarray, bands: np.ndarray, key: np.ndarray,
                value: np.ndarray, K: int, n_bands: int, offset: int = 1
                ) -> tuple[np.ndarray, np.ndarray]:
    """Per (row, band) the ``value`` of the smallest ``key``; nan where none."""
    out = np.full((K, n_bands), np.nan)
    idx = np.full((K, n_bands), -1)
    if len(rows):
        order = np.lexsort((key, bands, rows))
        r, b = rows[order], bands[order]
        first = np.ones(len(r), dtype=bool)
        first[1:] = (r[1:] != r[:-1]) | (b[1:] != b[:-1])
        sel = order[first]
        out[rows[sel], bands[sel] + offset] = value[sel]
        idx[rows[sel], bands[sel] + offset] = sel
    return out, idx


def batch_verdicts(lb: LoopBatch, gain_margin_db: float = 6.0,
                   phase_margin_deg: float = 30.0,
                   roots: np.ndarray | None = None) -> BatchVerdicts:
    """The verdicts of :func:`booster_sym.feedback.verdicts.analyze_loop` for every row.

    Parameters
    ----------
    lb : LoopBatch
    gain_margin_db : float, default 6.0
        Required attenuation of a gain-stabilized mode (dB).
    phase_margin_deg : float, default 30.0
        Required phase margin of a phase-stabilized mode (deg).
    roots : numpy.ndarray, optional
        The closed-loop roots if already computed
        (:meth:`LoopBatch.closed_loop_poles`).

    Returns
    -------
    BatchVerdicts
    """
    K, n = lb.size, lb.n_modes
    if roots is None:
        roots = lb.closed_loop_poles()
    fin = np.isfinite(roots)
    mag = np.where(fin, np.abs(roots), 0.0)
    tol = 1e-9 * np.maximum(lb.w_ref[:, None], mag)
    stable = np.all(np.where(fin, roots.real, -np.inf) < -tol, axis=1)

    poles_m = lb.mode_poles()
    freq = np.abs(poles_m)
    lo, hi = _bands(freq)
    top = np.min(lo, axis=1) if n else np.full(K, np.inf)
    ol_p, ol_z = lb.open_loop_poles(), lb.open_loop_zeros()
    sing = np.concatenate([ol_p, ol_z], axis=1)
    w = _grid(sing, lb.w_ref)
    h = lb.open_loop(1j * w)
    # intervals where L turns or grows fast are split (twice): the coarse
    # grid's smooth intervals, then the pieces, are tested as they are
    rough = _rough_grid(w, h)
    r0, c0 = np.nonzero(rough)
    todo = (r0, w[r0, c0], w[r0, c0 + 1], h[r0, c0], h[r0, c0 + 1])
    flat, extra = [], []
    for k in range(REFINE_PASSES):
        pieces, points = _subdivide(lb, *todo)
        extra.append(points)
        if k == REFINE_PASSES - 1:
            flat.append(pieces)
            break
        again = _rough_flat(pieces[1], pieces[2], pieces[3], pieces[4])
        flat.append(tuple(x[~again] for x in pieces))
        todo = tuple(x[again] for x in pieces)
    smooth = ~rough
    extra_r = np.concatenate([e[0] for e in extra])
    extra_x = np.concatenate([e[1] for e in extra])
    extra_h = np.concatenate([e[2] for e in extra])

    def changes(f):
        """Intervals over which ``f(L)`` changes sign: (rows, a, b)."""
        g = np.sign(f(h))
        r, c = np.nonzero((g[:, :-1] * g[:, 1:] < 0) & smooth)
        rows, lo_, hi_ = [r], [w[r, c]], [w[r, c + 1]]
        for pr, pa, pb, pha, phb in flat:
            sel = np.sign(f(pha)) * np.sign(f(phb)) < 0
            rows.append(pr[sel])
            lo_.append(pa[sel])
            hi_.append(pb[sel])
        return np.concatenate(rows), np.concatenate(lo_), np.concatenate(hi_)

    def mag_minus_1(rows, x):
        return np.abs(lb.open_loop(1j * x[:, None], rows)[:, 0]) - 1

    def imag(rows, x):
        return lb.open_loop(1j * x[:, None], rows)[:, 0].imag

    with np.errstate(all="ignore"):
        # unit crossings
        r, ua, ub = changes(lambda v: np.abs(v) - 1)
        xu = _bisect_rows(mag_minus_1, r, ua, ub) if len(r) else np.zeros(0)
        vu = lb.open_loop(1j * xu[:, None], r)[:, 0] if len(r) else np.zeros(0, complex)
        bu = _band_of(lo, hi, top, r, xu)
        pm_u = _wrap(180.0 + np.degrees(np.angle(vu)))
        # negative-real-axis crossings
        r2, ra, rb = changes(lambda v: v.imag)
        xr = _bisect_rows(imag, r2, ra, rb) if len(r2) else np.zeros(0)
        vr = lb.open_loop(1j * xr[:, None], r2)[:, 0] if len(r2) else \
            np.zeros(0, complex)
        keep = (vr.real < 0) & (np.abs(vr.imag) <= 1e-6 * np.abs(vr))
        r2, xr, vr = r2[keep], xr[keep], vr[keep]
        br = _band_of(lo, hi, top, r2, xr)
        gm_r = -20.0 * np.log10(np.abs(vr))

    nb = n + 2  # rigid (-1), modes 0..n-1, above (n); column = band + 1
    # per-mode
    pm_abs, _ = _group_pick(r, bu, np.abs(pm_u), np.abs(pm_u), K, nb)
    gm_near, gm_idx = _group_pick(r2, br, np.abs(gm_r), gm_r, K, nb)
    pc_near = np.where(gm_idx >= 0, xr[np.maximum(gm_idx, 0)] if len(xr) else np.nan,
                       np.nan)
    absh = np.abs(h)
    peak = np.zeros((K, n))
    all_rows = np.arange(K)

    def mag(rows, x):
        return np.abs(lb.open_loop(1j * x[:, None], rows)[:, 0])

    extra_band = _band_of(lo, hi, top, extra_r, extra_x)
    with np.errstate(all="ignore"):
        for i in range(n):
            peak[:, i] = np.maximum(peak_in_band(mag, all_rows, w, absh, lo[:, i],
                                                 hi[:, i])[0], 0.0)
            inb = extra_band == i
            np.maximum.at(peak[:, i], extra_r[inb], np.abs(extra_h[inb]))
    with np.errstate(divide="ignore"):
        peak_db = 20 * np.log10(peak)
    gain = peak < 1
    if roots.shape[1]:
        d = np.abs(np.where(fin, roots, np.inf)[:, None, :] - poles_m[:, :, None])
        near = np.take_along_axis(roots, np.argmin(d, axis=2), axis=1)
    else:
        near = np.full((K, n), np.nan + 0j)
    mode_stable = near.real < 0
    pm = pm_abs[:, 1:n + 1]
    pm = np.where(mode_stable, pm, -pm)
    pm = np.where(gain, np.nan, pm)
    att = np.where(gain, -peak_db, np.nan)
    with np.errstate(invalid="ignore"):
        meets = stable[:, None] & ((gain & (att >= gain_margin_db))
                                   | (~gain & (pm >= phase_margin_deg)))

    # the departure rule: the residue of L/c2 at each mode pole
    req, dep, c2ph = _departure(lb, poles_m, sing)

    # rigid body
    rig = br == -1
    ups = rig & (gm_r > 0)
    downs = rig & (gm_r < 0)
    up, up_i = _group_pick(r2[ups], br[ups], gm_r[ups], gm_r[ups], K, nb)
    down, _ = _group_pick(r2[downs], br[downs], -gm_r[downs], gm_r[downs], K, nb)
    rigid_up = up[:, 0]
    rigid_pc = np.where(up_i[:, 0] >= 0,
                        xr[ups][np.maximum(up_i[:, 0], 0)] if ups.any() else np.nan,
                        np.nan)
    ru = bu == -1
    cross, cross_i = _group_pick(r[ru], bu[ru], -xu[ru], xu[ru], K, nb)
    rigid_pm = np.where(cross_i[:, 0] >= 0,
                        pm_u[ru][np.maximum(cross_i[:, 0], 0)] if ru.any() else np.nan,
                        np.nan)
    return BatchVerdicts(
        closed_loop_poles=roots, stable=stable, frequency=freq, band_lo=lo,
        band_hi=hi, peak_gain_db=peak_db, gain_stabilized=gain,
        attenuation_db=att, phase_margin_deg=pm,
        gain_margin_db=gm_near[:, 1:n + 1], phase_crossover=pc_near[:, 1:n + 1],
        required_c2_phase_deg=req, c2_phase_deg=c2ph, departure_deg=dep,
        closed_loop_pole=near, closed_loop_stable=mode_stable, meets=meets,
        rigid_gain_margin_db=rigid_up, rigid_gain_margin_lower_db=down[:, 0],
        rigid_phase_margin_deg=rigid_pm, crossover=cross[:, 0],
        rigid_phase_crossover=rigid_pc, top_rigid=top,
        high_gain_margin_db=gm_near[:, n + 1], high_phase_crossover=pc_near[:, n + 1],
        unit_crossings=(r, bu, xu), gain_margin_db_required=float(gain_margin_db),
        phase_margin_deg_required=float(phase_margin_deg))


def _departure(lb: LoopBatch, poles_m: np.ndarray, sing: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Required c2 phase, departure angle and forward-path phase at each mode pole."""
    K, n = poles_m.shape
    req = np.zeros((K, n))
    dep = np.zeros((K, n))
    c2ph = np.zeros((K, n))
    pts = 32
    e_unit = np.exp(2j * np.pi * (np.arange(pts) + 0.5) / pts)
    rows = np.arange(K)
    for i in range(n):
        p0 = poles_m[:, i]
        d = np.abs(np.where(np.isfinite(sing), sing, np.inf) - p0[:, None])
        d = np.where(d > 1e-9 * np.maximum(np.abs(p0), 1.0)[:, None], d, np.inf)
        dmin = np.min(d, axis=1)
        radius = np.where(np.isfinite(dmin), 0.2 * dmin,
                          1e-3 * np.maximum(np.abs(p0), 1.0))
        e = radius[:, None] * e_unit[None, :]
        f = lb.open_loop(p0[:, None] + e, rows, without_c2=True)
        res = np.mean(e * f, axis=1)
        req[:, i] = _wrap(-np.degrees(np.angle(res)))
        c2v = lb.c2(p0[:, None])[:, 0]
        dv = -res * c2v
        dep[:, i] = np.degrees(np.angle(dv))
        fv = lb.forward(p0[:, None])[:, 0]
        c2ph[:, i] = np.degrees(np.angle(fv))
    return req, dep, c2ph
