"""The closed booster control loop with its compensation (Fig. 3, Appendix B).

A :class:`Loop` is one vehicle (a :class:`~booster_sym.numeric.model.BoosterModel`
at any level) and one :class:`~booster_sym.inputs.controller.Controller`::

    delta_c'' = (PF)_c3 theta_ig + (SR)_rd (PF)_c1 theta_dot_rg      (Fig. 3)
    (RF)_b[delta; delta_c'']  with c1, c3                           (Eq. B-1)
    (PF)_bcs = S_oc (PF)_c2 e^{-tau p} (PF)_n (RF)_b[delta; delta_c'']
    1 + (PF)_bcs = 0                                                (closed loop)

Everything is one matrix polynomial of degree 2 (no polynomial is ever
expanded): the booster's Rosenbrock rows at the model's level, then each
compensation unit, the Pade approximant of the delay and the actuator as a
state-space realization (first-order rows ``p z - A z - B u = 0``,
``y - C z - D u = 0``). The zeros of B-1 are the finite roots of the
open-loop Rosenbrock matrix (output ``delta_c''``, input ``delta``), the
closed-loop roots those of the loop closed through ``S_oc``
(:func:`booster_sym.numeric.roots.matrix_polynomial_roots`: scaled, refined, with
their backward errors). Frequency responses are linear solves at each point,
never evaluated from roots.

``(PF)_n`` is one definition per model level (:mod:`booster_sym.inputs.controller`):
the level's own ``delta/delta_a`` -- the loaded nozzle of A2-5 (simplified),
the printed Fig. 2 quadratic (approximate), A1-9 inside A-1 (full) -- unless
the controller names another actuator.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from booster_sym.inputs.controller import UNITY, Controller, Rational, check_with
from booster_sym.numeric.model import BoosterModel, as_model
from booster_sym.numeric.pencil import (
    Expr,
    Pencil,
    b1_rosenbrock,
    closed_loop_matrix,
    compensated_output,
    gyro_rows,
    output_matrix,
)
from booster_sym.numeric.roots import matrix_polynomial_roots
from booster_sym.numeric.solve import rosenbrock_state

__all__ = ["Loop", "Zeros_B1", "b1_rosenbrock", "closed_loop_matrix", "LOOP_IO"]

LOOP_IO = ("delta", "delta_c2")
"""The transfer a loop is closed around: ``delta -> delta_c''`` (at the full level)."""


@dataclass(frozen=True)
class Zeros_B1:
    """The zeros of ``(RF)_b[delta; delta_c'']`` with the controller's c1 and c3.

    Attributes
    ----------
    values : numpy.ndarray
        Finite zeros (1/s), sorted by (imag, real), snapped onto the axes
        within their error bounds.
    error_bounds : numpy.ndarray
        Absolute error bound of each zero (1/s).
    residuals : numpy.ndarray
        Relative backward error of each (equilibrated pencil).
    at_infinity : int
        Zeros at infinity: ``expected - len(values)``.
    expected : int
        ``2n + u + v + 3`` (Appendix B: ``u``, ``v`` the orders of c1, c3).
    """

    values: np.ndarray
    error_bounds: np.ndarray
    residuals: np.ndarray
    at_infinity: int
    expected: int


class Loop:
    """One vehicle in its flight control loop.

    Parameters
    ----------
    model : BoosterModel
        One vehicle at any level. At the ``"full"`` level the input must be
        ``delta`` and the output ``delta_c2``; with the ``"vehicle"`` actuator
        the loop uses the same A-1 with input ``delta_a`` (A1-9 inside).
    controller : Controller
        Gain, actuator, compensation, delay; its ``SR_rd`` (if given)
        replaces the vehicle's.

    Raises
    ------
    ValueError
        A batch, or a full model with another input or output.
    """

    def __init__(self, model: BoosterModel, controller: Controller) -> None:
        model = as_model(model, what="Loop", single=True, accept=("model",),
                         full_io=LOOP_IO)
        self.controller = controller
        if controller.SR_rd is not None:
            check_with(controller, model.vehicle)
            model = model.with_values({"SR_rd": float(controller.SR_rd)})
        self.model = model
        """The vehicle of the loop (with the controller's SR_rd)."""
        act = controller.actuator
        if act.model == "vehicle" and model.level == "full":
            self.booster = model.with_level("full", "delta_a", model.assumptions)
            self.actuator: Rational = UNITY
        else:
            self.booster = model
            self.actuator = act.rational() if act.model != "vehicle" else \
                _nozzle(model)
        self.forward = controller.forward()
        self.c1, self.c3 = controller.c1, controller.c3
        self.S_oc = float(controller.S_oc)
        self.SR_rd = float(self.model.constant("SR_rd"))

    # ------------------------------------------------------------------
    # the booster's rows

    @cached_property
    def _rows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The loop's booster rows (input ``delta_a``: full level, vehicle actuator)."""
        return self._rows_of(self.booster)

    @cached_property
    def _rows_delta(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The rows of ``(RF)_b[delta; delta_c'']`` (input ``delta``)."""
        return self._rows_of(self.model)

    def _rows_of(self, b: BoosterModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Booster coefficients, attitude row and rate row (shapes (3,N,N), (3,N))."""
        R = np.array(b.rosenbrock_coefficients())
        if b.level == "full":
            rate = np.array(b.with_level("full", b.input, b.assumptions,
                                         "theta_dot_rg").rosenbrock_coefficients())
            if not np.array_equal(rate[:, :-1, :], R[:, :-1, :]):
                raise AssertionError("gyro output rows on other states")
            rate_row = rate[:, -1, :]
            att_row = R[:, -1, :] - self.SR_rd * rate_row
        else:
            att_row, rate_row = gyro_rows(R.shape[1], b.mode_array("lambda_ig"),
                                           b.mode_array("lambda_rg"))
            if not np.allclose(att_row + self.SR_rd * rate_row, R[:, -1, :],
                               rtol=1e-12, atol=0):
                raise AssertionError("output row is not theta_ig + SR_rd theta_dot_rg")
        return R, att_row, rate_row

    def _output(self, P: Pencil, att: np.ndarray, rate: np.ndarray) -> Expr:
        """``delta_c'' = c3 (attitude) + SR_rd c1 (rate)``, blocks appended to ``P``."""
        return compensated_output(P, att, rate, self.c1, self.c3, self.SR_rd)

    # ------------------------------------------------------------------
    # matrices

    def rosenbrock_B1(self) -> np.ndarray:
        """The Rosenbrock matrix of B-1 (``delta -> delta_c''``), shape (3, N, N).

        Returns
        -------
        numpy.ndarray
            Coefficients constant first; last row the output, the booster's
            input column ``N_b - 1``.
        """
        R, att, rate = self._rows_delta
        return output_matrix(R, att, rate, self.c1, self.c3, self.SR_rd)

    def closed_loop_matrix(self, S_oc: float | None = None) -> np.ndarray:
        """The matrix polynomial of the closed loop, shape (3, N, N).

        Parameters
        ----------
        S_oc : float, optional
            Loop gain; default the controller's.

        Returns
        -------
        numpy.ndarray
        """
        k = self.S_oc if S_oc is None else float(S_oc)
        R, att, rate = self._rows
        return closed_loop_matrix(R, att, rate, self.c1, self.c3, self.SR_rd,
                                  self.forward, self.actuator, k)

    # ------------------------------------------------------------------
    # roots

    def zeros(self) -> Zeros_B1:
        """The zeros of B-1 (:class:`Zeros_B1`), refined, with error bounds.

        Returns
        -------
        Zeros_B1
        """
        return self._zeros

    @cached_property
    def _zeros(self) -> Zeros_B1:
        M = self.rosenbrock_B1()
        z, res, _, b = matrix_polynomial_roots(M, self._w_ref, with_bounds=True)
        extra = self.c1.order + self.c3.order
        if self.model.level == "full":  # the model's own finite zeros, plus u + v
            expected = len(self.model.zeros()) + extra
        else:
            expected = 2 * self.model.n_modes + 3 + extra
        return Zeros_B1(z, b, res, max(expected - len(z), 0), expected)

    def closed_loop_poles(self, S_oc: float | None = None) -> np.ndarray:
        """The characteristic roots of the closed loop, sorted by (imag, real).

        Parameters
        ----------
        S_oc : float, optional
            Loop gain; default the controller's.

        Returns
        -------
        numpy.ndarray
        """
        roots, _, _ = matrix_polynomial_roots(self.closed_loop_matrix(S_oc),
                                              self._w_ref)
        return roots

    def open_loop_poles(self) -> np.ndarray:
        """Poles of ``(PF)_bcs``: booster, c1 and c3, forward path, actuator (1/s).

        Returns
        -------
        numpy.ndarray
        """
        parts = [np.asarray(self.booster.poles(), dtype=complex)]
        for unit in (self.c3, self.c1, self.forward, self.actuator):
            if not unit.is_unity:
                parts.append(unit.poles())
        return np.concatenate(parts)

    def open_loop_zeros(self) -> np.ndarray:
        """Finite zeros of ``(PF)_bcs``: B-1's, the forward path's, the actuator's.

        Returns
        -------
        numpy.ndarray
        """
        parts = [self.zeros().values]
        for unit in (self.forward, self.actuator):
            if not unit.is_unity:
                parts.append(unit.zeros())
        return np.concatenate(parts)

    @cached_property
    def _w_ref(self) -> float:
        return float(self.model.reference_frequency())

    # ------------------------------------------------------------------
    # frequency responses

    def rf(self, p: complex | np.ndarray) -> complex | np.ndarray:
        """``(RF)_b[delta; delta_c'']`` with c1 and c3 (B-1) at ``p``.

        At the full level with the ``"vehicle"`` actuator this is
        ``delta_c''/delta_a`` (the nozzle equation inside).

        Parameters
        ----------
        p : complex or array_like

        Returns
        -------
        complex or numpy.ndarray
        """
        R, att, rate = self._rows
        pv = np.asarray(p, dtype=complex)
        flat = pv.reshape(-1)
        _, x = rosenbrock_state(R, flat, robust=True)
        x = np.concatenate([x, np.ones((len(flat), 1))], axis=1)

        def signal(row: np.ndarray) -> np.ndarray:
            r = row[0][None] + flat[:, None] * row[1][None] + (flat**2)[:, None] \
                * row[2][None]
            return np.einsum("kj,kj->k", r, x)

        h = self.c3(flat) * signal(att) + self.SR_rd * self.c1(flat) * signal(rate)
        return complex(h[0]) if pv.ndim == 0 else h.reshape(pv.shape)

    def open_loop(self, p: complex | np.ndarray, S_oc: float | None = None
                  ) -> complex | np.ndarray:
        """``(PF)_bcs = S_oc (PF)_c2 delay (PF)_n (RF)_b`` at ``p``.

        Parameters
        ----------
        p : complex or array_like
        S_oc : float, optional
            Loop gain; default the controller's.

        Returns
        -------
        complex or numpy.ndarray
        """
        k = self.S_oc if S_oc is None else float(S_oc)
        pv = np.asarray(p, dtype=complex)
        with np.errstate(all="ignore"):
            out = k * self.forward(pv) * self.actuator(pv) * self.rf(pv)
        return complex(out) if np.ndim(out) == 0 else out

    # ------------------------------------------------------------------
    # exports

    def zpk(self, what: str = "loop"):
        """The loop or the closed loop as a zero-pole-gain model.

        Parameters
        ----------
        what : {"loop", "closed_loop", "rf"}
            ``"loop"``: ``(PF)_bcs``; ``"closed_loop"``: the paper's
            ``(PF)_bcs[theta_c; delta] = S_oc (PF)_c2 (PF)_n / (1 + (PF)_bcs)``;
            ``"rf"``: ``(RF)_b[delta; delta_c'']`` with c1 and c3 (improper by
            one: the rate gyro differentiates; the actuator makes the loop
            proper).

        Returns
        -------
        booster_sym.numeric.zpk.ZPK
            Roots from the pencils, the gain from one evaluation of the
            function by linear solves at a point away from every root.
        """
        from booster_sym.numeric.zpk import ZPK, conjugate_closed, evaluation_point

        fwd = [u for u in (self.forward, self.actuator) if not u.is_unity]
        rf_poles = [np.asarray(self.booster.poles(), dtype=complex)]
        rf_poles += [u.poles() for u in (self.c3, self.c1) if not u.is_unity]
        if what == "rf":
            zeros, poles, f = self.zeros().values, np.concatenate(rf_poles), self.rf
        elif what == "loop":
            zeros, poles = self.open_loop_zeros(), self.open_loop_poles()
            f = self.open_loop
        elif what == "closed_loop":
            zeros = np.concatenate([*(u.zeros() for u in fwd), *rf_poles])
            poles = self.closed_loop_poles()

            def f(p):
                L = self.open_loop(p)
                return self.S_oc * self.forward(p) * self.actuator(p) / (1 + L)
        else:
            raise ValueError(f"what must be 'loop', 'closed_loop' or 'rf', got "
                             f"{what!r}")
        zeros = np.asarray(conjugate_closed(zeros), dtype=complex)
        poles = np.asarray(conjugate_closed(poles), dtype=complex)
        scale = float(self.model.reference_frequency())
        pt = evaluation_point(np.concatenate([zeros, poles]), scale)
        shape = np.prod(pt - zeros) / np.prod(pt - poles)
        gain = complex(f(pt)) / shape
        name = {"loop": "PF_bcs", "closed_loop": "PF_bcs_theta_c_delta",
                "rf": "RF_delta_c2"}[what]
        return ZPK(tuple(zeros), tuple(poles), float(gain.real), name)

    def to_control(self, what: str = "loop"):
        """A python-control ``TransferFunction`` of :meth:`zpk`.

        Parameters
        ----------
        what : {"loop", "closed_loop", "rf"}

        Returns
        -------
        control.TransferFunction
        """
        import control

        z = self.zpk(what)
        return control.zpk(np.asarray(z.zeros), np.asarray(z.poles), z.gain)

    def to_state_space(self, what: str = "loop"):
        """A python-control ``StateSpace`` (proper functions only).

        Parameters
        ----------
        what : {"loop", "closed_loop"}

        Returns
        -------
        control.StateSpace

        Raises
        ------
        ValueError
            For an improper function (``"rf"``: ``(RF)_b[delta; delta_c'']``
            has one more zero than poles; close it with the actuator, i.e.
            export ``"loop"``, or add a roll-off).
        """
        import control

        z = self.zpk(what)
        if len(z.zeros) > len(z.poles):
            raise ValueError(f"{z.name} is improper ({len(z.zeros)} zeros, "
                             f"{len(z.poles)} poles): no state space; the loop "
                             "with the actuator is proper")
        return control.ss(self.to_control(what))

    def loop_function(self) -> Callable[[np.ndarray], np.ndarray]:
        """``(PF)_bcs`` as a vectorized callable of ``p`` (for Nyquist).

        Returns
        -------
        callable
        """
        return lambda pv: np.asarray(self.open_loop(np.asarray(pv)), dtype=complex)


def nozzle_arrays(model: BoosterModel) -> tuple[np.ndarray, np.ndarray]:
    """The coefficients of the level's ``(PF)_n``, highest power first.

    Parameters
    ----------
    model : BoosterModel
        One vehicle or a batch.

    Returns
    -------
    num, den : numpy.ndarray
        ``(3,)`` each, or ``(K, 3)`` for a batch of ``K``.
    """
    rigid, _ = model._raw
    shape = (len(model),) if model.batch else ()
    num, den = (np.stack([np.broadcast_to(np.asarray(rigid[f"nozzle_{part}{k}"], float),
                                          shape) for k in (2, 1, 0)], axis=-1)
                for part in ("num", "den"))
    return num, den


def _nozzle(model: BoosterModel) -> Rational:
    """The model level's ``(PF)_n = delta/delta_a`` (Fig. 2 / A2-5)."""
    num, den = nozzle_arrays(model)
    return Rational(tuple(np.trim_zeros(num, "f")) or (0.0,),
                    tuple(np.trim_zeros(den, "f")))


