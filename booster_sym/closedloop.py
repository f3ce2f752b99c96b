"""Closing the loop (the paper's last section, Fig. 6): poles and margins.

With the loop opened ahead of the sensitivity ``S_oc`` (Fig. 3), the open-loop
performance function is

    (PF)_bcs = S_oc (PF)_c2[delta_c'; delta_c] (PF)_n[delta_c; delta]
               (RF)_b[delta; delta_c''],

and the characteristic roots of the closed loop are the roots of
``1 + (PF)_bcs = 0``. They are found here, without expanding any polynomial,
as the roots of one matrix polynomial: the booster's Rosenbrock rows
(:func:`booster_sym.roots.rosenbrock_raw`), a row for the nozzle-actuator
``(PF)_n = 1/(1 + 2 zeta_n p/omega_n + p^2/omega_n^2)`` (Fig. 2; the paper's
example also uses a first-order lag, ``actuator="lag"``), and a row for the
forward compensation ``(PF)_c2 = N_c(p)/D_c(p)`` (polynomials of degree <= 2,
e.g. the second-order low pass of Fig. 6), closed through ``S_oc``.

Sign convention: the characteristic equation is ``1 + (PF)_bcs = 0`` with
``(RF)_b[delta; delta_c'']`` as derived (its rigid-body gain ``S_theta`` is
negative: a positive nozzle angle pitches the nose down), so a stabilizing
attitude loop has ``S_oc < 0`` here (``S_oc S_theta > 0``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from booster_sym.model import BoosterModel
from booster_sym.roots import Model, as_model, matrix_polynomial_roots, rosenbrock_raw

__all__ = ["Compensator", "closed_loop_poles", "open_loop", "margins",
           "second_order_low_pass"]


@dataclass(frozen=True)
class Compensator:
    """``(PF)_c2 = N(p)/D(p)``; coefficients constant first, degree <= 2.

    Attributes
    ----------
    num : tuple of float
        Coefficients of ``N(p)``, constant first (the coefficient of ``p^k``
        in s^k); default ``(1.0,)``.
    den : tuple of float
        Coefficients of ``D(p)``, constant first, not all zero; default
        ``(1.0,)``.

    Raises
    ------
    ValueError
        If either polynomial has degree above 2, or the denominator is zero.
    """

    num: tuple[float, ...] = (1.0,)
    den: tuple[float, ...] = (1.0,)

    def __post_init__(self) -> None:
        if len(self.num) > 3 or len(self.den) > 3 or not any(self.den):
            raise ValueError("compensator polynomials must have degree <= 2 and a "
                             "non-zero denominator")

    def __call__(self, pv: complex) -> complex:
        """``N(pv)/D(pv)``, at a point or elementwise over an array of points."""
        return (np.polyval(self.num[::-1], pv) / np.polyval(self.den[::-1], pv))


def second_order_low_pass(omega: float, zeta: float = 0.5) -> Compensator:
    """``1/(1 + 2 zeta p/omega + p^2/omega^2)``, the low pass of Fig. 6.

    Parameters
    ----------
    omega : float
        Undamped natural frequency of the filter (rad/s), positive.
    zeta : float, default 0.5
        Damping ratio, nonnegative.

    Returns
    -------
    Compensator
        Unit gain at ``p = 0``.

    Raises
    ------
    ValueError
        If ``omega <= 0`` or ``zeta < 0``.
    """
    if omega <= 0 or zeta < 0:
        raise ValueError("omega must be > 0 and zeta >= 0")
    return Compensator((1.0,), (1.0, 2 * zeta / omega, 1 / omega**2))


def _actuator(model: BoosterModel, actuator: str) -> tuple[float, ...]:
    wn, zn = model.constant("omega_n"), model.constant("zeta_n")
    if actuator == "nozzle":
        return (1.0, 2 * zn / wn, 1 / wn**2)
    if actuator == "lag":  # first order with the same low-frequency phase
        return (1.0, 2 * zn / wn)
    raise ValueError(f"actuator must be 'nozzle' or 'lag', got {actuator!r}")


def open_loop(model: Model, pv: complex | np.ndarray, S_oc: float = 1.0,
              c2: Compensator | None = None, actuator: str = "nozzle",
              form: str | None = None) -> complex | np.ndarray:
    """``(PF)_bcs`` at ``p = pv`` (a point or an array of points).

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    pv : complex or array_like
        Value(s) of the Laplace variable ``p`` (1/s), e.g. ``1j * omega``.
    S_oc : float, default 1.0
        Orientation-loop sensitivity (the loop gain).
    c2 : Compensator, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"nozzle", "lag"}, default "nozzle"
        Second-order nozzle-actuator (Fig. 2) or a first-order lag.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    complex or numpy.ndarray
        ``(PF)_bcs(pv)``, dimensionless; an array of the shape of ``pv`` for
        an array.
    """
    m = as_model(model, form)
    c2 = c2 or Compensator()
    act = _actuator(m, actuator)
    pv = np.asarray(pv, dtype=complex)
    out = S_oc * c2(pv) / np.polyval(act[::-1], pv) * m(pv)
    return complex(out) if out.ndim == 0 else out


def closed_loop_poles(model: Model, S_oc: float,
                      c2: Compensator | None = None, actuator: str = "nozzle",
                      form: str | None = None) -> np.ndarray:
    """Characteristic roots of the closed booster control loop.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    S_oc : float
        Orientation-loop sensitivity (the loop gain).
    c2 : Compensator, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"nozzle", "lag"}
        Second-order nozzle-actuator (Fig. 2) or a first-order lag.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    numpy.ndarray
        The characteristic roots, sorted by (imag, real).
    """
    m = as_model(model, form)
    c2 = c2 or Compensator()
    R = rosenbrock_raw(m)  # rows: booster paths, output row
    N = R.shape[1]                          # columns: theta_bar, q_i, delta
    size = N + 2                            # + delta_c, + y (= delta_c'')
    M = np.zeros((3, size, size))
    M[:, :N - 1, :N] = R[:, :N - 1, :]      # booster dynamics
    M[:, N - 1, :N] = R[:, N - 1, :]        # output: c x + d delta ...
    M[0, N - 1, N + 1] = -1.0               # ... - y = 0
    act = _actuator(m, actuator)            # (PF)_n^-1 delta - delta_c = 0
    for k, a in enumerate(act):
        M[k, N, N - 1] = a
    M[0, N, N] = -1.0
    for k, d in enumerate(c2.den):          # D_c delta_c + S_oc N_c y = 0
        M[k, N + 1, N] = d
    for k, c in enumerate(c2.num):
        M[k, N + 1, N + 1] = S_oc * c
    roots, _, _ = matrix_polynomial_roots(M, m.reference_frequency())
    return roots


def margins(model: Model, S_oc: float,
            c2: Compensator | None = None, actuator: str = "nozzle",
            omega: Sequence[float] | None = None, form: str | None = None) -> dict:
    """Gain and phase margins of the loop, from its frequency response.

    Uses :func:`control.stability_margins` on a frequency-response data model
    of ``(PF)_bcs`` on a grid dense around every bending mode.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    S_oc : float
        Orientation-loop sensitivity (the loop gain).
    c2 : Compensator, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"nozzle", "lag"}, default "nozzle"
        Second-order nozzle-actuator (Fig. 2) or a first-order lag.
    omega : sequence of float, optional
        Frequencies (rad/s) of the response; default the model's
        :meth:`~booster_sym.model.BoosterModel.frequency_grid`.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    dict
        ``gain_margin``, ``phase_margin`` (deg), ``omega_gain_crossover``,
        ``omega_phase_crossover`` and ``stable`` (no closed-loop root in the
        right half plane).
    """
    import control

    m = as_model(model, form)
    w = m.frequency_grid() if omega is None else np.asarray(omega, dtype=float)
    h = open_loop(m, 1j * w, S_oc, c2, actuator)
    frd = control.FrequencyResponseData(h, w)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(frd, returnall=False)
    poles = closed_loop_poles(m, S_oc, c2, actuator)
    return {"gain_margin": float(gm), "phase_margin": float(pm),
            "omega_phase_crossover": float(wpc), "omega_gain_crossover": float(wgc),
            "stable": bool(np.all(poles.real < 0))}
