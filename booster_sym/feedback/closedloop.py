"""Closing the loop (the paper's last section, Fig. 6): poles, Nyquist, margins.

With the loop opened ahead of the sensitivity ``S_oc`` (Fig. 3), the open-loop
performance function is

    (PF)_bcs = S_oc (PF)_c2[delta_c'; delta_c] (PF)_n[delta_c; delta]
               (RF)_b[delta; delta_c''],

and the characteristic roots of the closed loop are the roots of
``1 + (PF)_bcs = 0``. They are found here, without expanding any polynomial,
as the roots of one matrix polynomial: the booster's Rosenbrock rows, a row
for the nozzle-actuator ``(PF)_n = 1/(1 + 2 zeta_n p/omega_n + p^2/omega_n^2)``
(Fig. 2; the paper's example also uses a first-order lag, ``actuator="lag"``),
and a row for the forward compensation ``(PF)_c2 = N_c(p)/D_c(p)``
(polynomials of degree <= 2, e.g. the second-order low pass of Fig. 6), closed
through ``S_oc``. The booster rows are those of the model's level: the
simplified Rosenbrock matrix of A-2 (:func:`booster_sym.numeric.roots.rosenbrock_raw`)
for ``"simplified"``/``"approximate"``, and the Rosenbrock coefficient
matrices of the unsimplified A-1 (:meth:`booster_sym.numeric.fullmodel.FullModel.
system_matrix`, input ``delta``, output ``delta_c''``, with the model's
assumptions if any) for ``"full"``. A stability verdict is always about one
level: the simplified levels drop the aerodynamics (the assumption ``aero``),
and the full A-1 of the same vehicle may be open-loop unstable where the
simplified model is not.

Sign convention: the characteristic equation is ``1 + (PF)_bcs = 0`` with
``(RF)_b[delta; delta_c'']`` as derived (its rigid-body gain ``S_theta`` is
negative: a positive nozzle angle pitches the nose down), so a stabilizing
attitude loop has ``S_oc < 0`` here (``S_oc S_theta > 0``).

Nyquist convention (:func:`nyquist`): ``p`` runs over the Nyquist D-contour
*clockwise* -- up the imaginary axis from ``-j R`` to ``+j R``, indented to the
right around every open-loop pole on the imaginary axis (always the
rigid-body double pole at ``p = 0`` when the model has no aerodynamics), and
back over the right half-plane semicircle of radius ``R``. The count ``N`` is
the number of *counter-clockwise* encirclements of ``-1`` by ``(PF)_bcs``
along it; by the argument principle applied to ``1 + (PF)_bcs``,

    N = P - Z,

with ``P`` the open-loop poles of ``(PF)_bcs`` in the open right half-plane
(booster, actuator and compensator poles; those on the axis are indented
around and not counted) and ``Z`` the closed-loop roots there. The closed
loop is Nyquist-stable when ``N = P``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from booster_sym._base.levels import ALL_ASSUMPTIONS
from booster_sym.feedback.loop import LOOP_IO
from booster_sym.feedback.nyquist import _GAIN_LIMIT, NyquistCount, nyquist_count
from booster_sym.inputs.controller import Rational
from booster_sym.numeric.model import AERO_KEYS, BoosterModel, Model, as_model

__all__ = ["Compensator", "NyquistCount", "closed_loop_poles", "open_loop",
           "open_loop_poles", "margins", "nyquist", "nyquist_count",
           "second_order_low_pass"]


def Compensator(num: Sequence[float] = (1.0,), den: Sequence[float] = (1.0,)
                ) -> Rational:
    """``(PF)_c2 = N(p)/D(p)`` from coefficients *constant first* (deprecated).

    The one rational type is :class:`~booster_sym.inputs.controller.Rational`
    (coefficients highest power first); this builds one from the older
    constant-first form, with a :class:`DeprecationWarning`.

    Parameters
    ----------
    num, den : sequence of float
        Coefficients of ``N(p)`` and ``D(p)``, constant first, degree <= 2;
        ``den`` not all zero.

    Returns
    -------
    Rational

    Raises
    ------
    ValueError
        If either polynomial has degree above 2, or the denominator is zero.
    """
    import warnings

    if len(num) > 3 or len(den) > 3 or not any(den):
        raise ValueError("compensator polynomials must have degree <= 2 and a "
                         "non-zero denominator")
    warnings.warn("Compensator(num, den) (constant first) is deprecated: use "
                  "booster_sym.inputs.controller.Rational (highest power first)",
                  DeprecationWarning, stacklevel=2)
    n = np.trim_zeros(np.asarray(num, dtype=float)[::-1], "f")
    d = np.trim_zeros(np.asarray(den, dtype=float)[::-1], "f")
    return Rational(tuple(n) or (0.0,), tuple(d))


def second_order_low_pass(omega: float, zeta: float = 0.5) -> Rational:
    """``1/(1 + 2 zeta p/omega + p^2/omega^2)``, the low pass of Fig. 6.

    Parameters
    ----------
    omega : float
        Undamped natural frequency of the filter (rad/s), positive.
    zeta : float, default 0.5
        Damping ratio, nonnegative.

    Returns
    -------
    Rational
        Unit gain at ``p = 0``.

    Raises
    ------
    ValueError
        If ``omega <= 0`` or ``zeta < 0``.
    """
    if omega <= 0 or zeta < 0:
        raise ValueError("omega must be > 0 and zeta >= 0")
    return Rational((1.0,), (1 / omega**2, 2 * zeta / omega, 1.0))


_ACTUATORS = ("vehicle", "nozzle", "lag")


def _controller(m: BoosterModel, S_oc: float, c2: Rational | None,
                actuator: str):
    """The :class:`~.inputs.controller.Controller` these arguments describe."""
    from booster_sym.inputs.controller import Actuator, Controller

    if actuator not in _ACTUATORS:
        raise ValueError(f"actuator must be one of {_ACTUATORS}, got {actuator!r}")
    wn, zn = float(m.constant("omega_n")), float(m.constant("zeta_n"))
    act = {"vehicle": Actuator(),
           "nozzle": Actuator("second_order", omega=wn, zeta=zn),
           "lag": Actuator("lag", tau=2 * zn / wn)}[actuator]
    return Controller(S_oc=float(S_oc), actuator=act, c2=c2 or Rational())


def _loop(model: Model, S_oc: float, c2: Rational | None, actuator: str,
          form: str | None):
    from booster_sym.feedback.loop import Loop

    m = as_model(model, form=form, what="the loop", single=True,
                 full_io=LOOP_IO)
    return Loop(m, _controller(m, S_oc, c2, actuator))


def open_loop(model: Model, pv: complex | np.ndarray, S_oc: float = 1.0,
              c2: Rational | None = None, actuator: str = "vehicle",
              form: str | None = None) -> complex | np.ndarray:
    """``(PF)_bcs`` at ``p = pv`` (a point or an array of points).

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle at any level (``"full"``: input ``delta``, output
        ``delta_c2``), or its value dict (simplified level).
    pv : complex or array_like
        Value(s) of the Laplace variable ``p`` (1/s), e.g. ``1j * omega``.
    S_oc : float, default 1.0
        Orientation-loop sensitivity (the loop gain).
    c2 : Rational, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"vehicle", "nozzle", "lag"}, default "vehicle"
        ``(PF)_n`` (:class:`booster_sym.feedback.loop.Loop`): the level's own, the
        printed quadratic, or a first-order lag.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    complex or numpy.ndarray
        ``(PF)_bcs(pv)``, dimensionless; an array of the shape of ``pv`` for
        an array.
    """
    return _loop(model, S_oc, c2, actuator, form).open_loop(pv)


def open_loop_poles(model: Model, c2: Rational | None = None,
                    actuator: str = "vehicle", form: str | None = None
                    ) -> np.ndarray:
    """The poles of ``(PF)_bcs``: booster, compensator, then actuator poles.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle at any level, or its value dict (simplified level).
    c2 : Rational, optional
        Forward compensation ``(PF)_c2``; default 1 (no poles).
    actuator : {"vehicle", "nozzle", "lag"}, default "vehicle"
        As for :func:`open_loop`.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    numpy.ndarray
        Complex (1/s): :meth:`BoosterModel.poles` (with the ``"vehicle"``
        actuator at the full level: those of A-1 with A1-9), then the roots
        of ``D_c`` and of the actuator denominator.
    """
    return _loop(model, 1.0, c2, actuator, form).open_loop_poles()


def closed_loop_poles(model: Model, S_oc: float,
                      c2: Rational | None = None, actuator: str = "vehicle",
                      form: str | None = None) -> np.ndarray:
    """Characteristic roots of the closed booster control loop.

    One matrix pencil (:meth:`booster_sym.feedback.loop.Loop.closed_loop_matrix`): the
    booster's Rosenbrock rows at the model's level, the compensator and the
    actuator realized in state space, closed through ``S_oc``.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle at any level (``"full"``: input ``delta``, output
        ``delta_c2``), or its value dict (simplified level).
    S_oc : float
        Orientation-loop sensitivity (the loop gain).
    c2 : Rational, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"vehicle", "nozzle", "lag"}, default "vehicle"
        As for :func:`open_loop`.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    numpy.ndarray
        The characteristic roots, sorted by (imag, real).
    """
    return _loop(model, S_oc, c2, actuator, form).closed_loop_poles()


# ----------------------------------------------------------------------
# Nyquist


def nyquist(model: Model, S_oc: float, c2: Rational | None = None,
            actuator: str = "vehicle", form: str | None = None) -> NyquistCount:
    """Count the encirclements of ``-1`` by ``(PF)_bcs`` on the D-contour.

    The frequency response is evaluated by linear solves
    (:meth:`BoosterModel.__call__`), never from the closed-loop roots. The
    contour is the upper half ``Im p >= 0`` (the lower half is its mirror
    image: the count is twice the upper half's change of ``arg(1 + (PF)_bcs)``
    over ``2 pi``): a quarter circle of radius ``rho`` from ``p = rho`` to
    ``j rho`` where there is an axis pole at 0 (else the start ``p = 0``), the
    imaginary axis with a half circle of radius ``rho_k`` to the right of each
    axis pole ``j omega_k``, then the semicircle ``R e^{j theta}`` from
    ``theta = pi/2`` to 0. Each ``rho_k`` is at most ``1e-3 max(omega_ref,
    omega_k)``, a hundredth of the distance to the next open-loop pole and
    half that to the nearest open-loop zero (:meth:`BoosterModel.zeros`, the
    compensator's), and is divided by 10 until ``|(PF)_bcs| > 10`` on the
    whole circle: then (Rouche) no closed-loop root lies inside it, so none
    is cut off by the indentation. Samples are refined until
    ``1 + (PF)_bcs`` turns by at most 30 degrees between two of them
    (starting from a grid clustered around every open-loop pole near the
    axis, at the scale of its distance to the axis). ``R`` starts at
    ``1e3`` times the largest open-loop pole, reference or actuator
    frequency and grows tenfold (at most four times) until
    ``|(PF)_bcs| < 0.5`` on the semicircle or ``(PF)_bcs`` is nearly
    constant there, so that no closed-loop root lies beyond it.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle at any level (``"full"``: input ``delta``, output
        ``delta_c2``), or its value dict (simplified level).
    S_oc : float
        Orientation-loop sensitivity (the loop gain).
    c2 : Rational, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"vehicle", "nozzle", "lag"}, default "vehicle"
        As for :func:`open_loop`.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    NyquistCount
        The count ``N`` (counter-clockwise, ``N = P - Z``), ``P``, the
        crossings of the negative real axis and of the unit circle.
    """
    loop = _loop(model, S_oc, c2, actuator, form)
    act = loop.actuator.poles()
    return nyquist_count(loop.loop_function(), loop.open_loop_poles(),
                         loop.open_loop_zeros(),
                         float(loop.model.reference_frequency()),
                         max([float(loop.model.constant("omega_n")),
                              *(float(abs(x)) for x in act)]))


# ----------------------------------------------------------------------
# margins and the verdict


def _has_aerodynamics(m: BoosterModel) -> bool:
    return any(float(m.constant(k)) != 0.0 for k in AERO_KEYS)


def margins(model: Model, S_oc: float,
            c2: Rational | None = None, actuator: str = "vehicle",
            omega: Sequence[float] | None = None, form: str | None = None) -> dict:
    """The stability verdict of the loop at the model's level, and its margins.

    ``stable`` comes from the closed-loop roots (:func:`closed_loop_poles`);
    it is checked against the Nyquist criterion (:func:`nyquist`:
    ``N = P - Z``, counter-clockwise encirclements on the clockwise D-contour,
    stable when ``N = P``). The classical margins come from
    :func:`control.stability_margins` on a frequency-response data model of
    ``(PF)_bcs`` (a grid dense around every bending mode). They are reported
    only where they mean something: the closed loop is stable, the Nyquist
    count agrees with the roots and the classical numbers agree with the
    crossings the Nyquist plot gives; otherwise they are ``None`` with a note.
    With open-loop right half-plane poles the classical numbers are distances
    to the nearest crossing, not a verdict (a gain margin below 1 is a
    factor by which the gain may be *lowered*): read ``stable``.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle at any level (``"full"``: the unsimplified A-1 with its
        aerodynamics, input ``delta``, output ``delta_c2``), or its value dict
        (simplified level).
    S_oc : float
        Orientation-loop sensitivity (the loop gain).
    c2 : Rational, optional
        Forward compensation ``(PF)_c2``; default 1.
    actuator : {"vehicle", "nozzle", "lag"}, default "vehicle"
        As for :func:`open_loop`.
    omega : sequence of float, optional
        Frequencies (rad/s) of the response for the classical margins; default
        the model's :meth:`~booster_sym.numeric.model.BoosterModel.frequency_grid`.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    dict
        ``level`` (``"simplified"``, ``"approximate"`` or ``"full"``),
        ``label`` (:attr:`BoosterModel.label`), ``assumptions`` (the
        assumptions in the model: all three for the simplified levels, those
        applied to A-1 for the full level, ``[]`` for the unsimplified A-1),
        ``aerodynamics`` (the verdict includes aerodynamic terms), ``S_oc``;
        ``stable`` (every closed-loop root has ``Re < 0``),
        ``closed_loop_rhp_roots`` (``Z``, roots with ``Re > 0``),
        ``open_loop_rhp_poles`` (``P``, poles of ``(PF)_bcs`` with
        ``Re > 0``: booster, actuator, compensator), ``open_loop_axis_poles``
        (poles on the imaginary axis, indented around),
        ``nyquist_encirclements`` (``N``), ``nyquist_stable`` (``N = P``),
        ``nyquist_converged``; the classical ``gain_margin``,
        ``phase_margin`` (deg), ``omega_phase_crossover``,
        ``omega_gain_crossover`` (rad/s) or ``None``; ``gain_margin_upper``
        and ``gain_margin_lower``, the factors on ``S_oc`` above and below 1
        where the Nyquist plot meets ``-1`` (``inf``/``0.0`` if none; ``None``
        when not stable); ``notes`` (list of str).
    """
    import control

    m = as_model(model, form=form, what="the loop", single=True,
                 full_io=LOOP_IO)
    roots = closed_loop_poles(m, S_oc, c2, actuator)
    stable = bool(np.all(roots.real < 0))
    Z = int(np.sum(roots.real > 0))
    ny = nyquist(m, S_oc, c2, actuator)
    assumptions = list(ALL_ASSUMPTIONS) if m.level != "full" else list(m.assumptions)
    aero = m.level == "full" and "aero" not in m.assumptions and _has_aerodynamics(m)
    notes: list[str] = []
    if m.level != "full" and _has_aerodynamics(m):
        notes.append(f"level {m.level!r} applies the three assumptions: the "
                     "vehicle's aerodynamics are not in this verdict (see level "
                     "'full')")
    notes += list(ny.notes)
    scale = float(m.reference_frequency())
    marginal = roots[np.abs(roots.real) <= 1e-8 * np.maximum(scale, np.abs(roots))]
    if len(marginal):
        notes.append(f"{len(marginal)} closed-loop root(s) on the imaginary axis "
                     "to rounding: marginal")
    agree = ny.converged and ny.closed_loop_rhp_roots == Z and ny.stable == stable
    if not agree:
        notes.append(f"the Nyquist count (N = {ny.encirclements}, P = "
                     f"{ny.open_loop_rhp_poles}: Z = {ny.closed_loop_rhp_roots}) "
                     f"disagrees with the closed-loop roots (Z = {Z}, stable = "
                     f"{stable}) or did not converge: numerics; the verdict is "
                     "the roots'")
    if ny.open_loop_rhp_poles:
        notes.append(f"the open loop has {ny.open_loop_rhp_poles} right half-plane "
                     "pole(s): classical gain/phase margins are not a stability "
                     "verdict; the verdict is the closed-loop roots, checked by "
                     "the Nyquist count")

    out: dict = {
        "level": m.level, "label": m.label, "assumptions": assumptions,
        "aerodynamics": bool(aero), "S_oc": float(S_oc),
        "stable": stable, "closed_loop_rhp_roots": Z,
        "open_loop_rhp_poles": ny.open_loop_rhp_poles,
        "open_loop_axis_poles": len(ny.axis_poles),
        "nyquist_encirclements": ny.encirclements,
        "nyquist_stable": ny.stable, "nyquist_converged": ny.converged,
        "gain_margin": None, "phase_margin": None,
        "omega_phase_crossover": None, "omega_gain_crossover": None,
        "gain_margin_upper": None, "gain_margin_lower": None,
    }
    if not stable:
        notes.append(f"closed loop unstable at the {m.label} level: no margins")
    elif agree:
        lower, upper = ny.gain_range()
        out["gain_margin_upper"], out["gain_margin_lower"] = float(upper), float(lower)
        w = m.frequency_grid() if omega is None else np.asarray(omega, dtype=float)
        h = open_loop(m, 1j * w, S_oc, c2, actuator)
        frd = control.FrequencyResponseData(h, w)
        gm, pm, _, wpc, wgc, _ = control.stability_margins(frd, returnall=False)
        gm, pm, wpc, wgc = float(gm), float(pm), float(wpc), float(wgc)
        if gm >= _GAIN_LIMIT:  # a crossing at |(PF)_bcs| < 1e-9: rounding
            gm, wpc = math.inf, math.nan
        # the Nyquist plot's own nearest crossings, for the check (a tie
        # between the two sides may go either way)
        sides = [k for k in (lower, upper) if 0 < k < math.inf]
        near_k = min(sides, key=lambda k: abs(math.log(k)), default=math.inf)
        pms = [(float(np.remainder(np.angle(v, deg=True), 360.0) - 180.0), wv)
               for wv, v in ny.unit_crossings]
        near_pm = min(pms, key=lambda x: abs(x[0]), default=(math.inf, math.nan))
        gm_ok = (math.isinf(gm) and math.isinf(near_k)) or (
            0 < gm < math.inf and math.isfinite(near_k)
            and any(abs(gm - k) <= 1e-3 * k for k in sides)
            and abs(math.log(gm)) <= abs(math.log(near_k)) + 1e-3)
        pm_ok = (math.isinf(pm) and math.isinf(near_pm[0])) or (
            math.isfinite(pm) and math.isfinite(near_pm[0])
            and abs(pm - near_pm[0]) <= 0.5)
        if gm_ok:
            out["gain_margin"], out["omega_phase_crossover"] = gm, wpc
            if math.isfinite(gm) and gm < 1:
                notes.append(f"gain_margin {gm:.4g} < 1: the loop is conditionally "
                             "stable; multiplying S_oc by this factor destabilizes "
                             f"it, as does multiplying it by {upper:.4g}")
        else:
            notes.append(f"classical gain margin {gm:.4g} disagrees with the "
                         f"Nyquist crossing {near_k:.4g} (grid or multiple "
                         "crossings): not reported; see gain_margin_upper/lower")
        if pm_ok:
            out["phase_margin"], out["omega_gain_crossover"] = pm, wgc
        else:
            notes.append(f"classical phase margin {pm:.4g} deg disagrees with the "
                         f"Nyquist plot's {near_pm[0]:.4g} deg: not reported")
    else:
        notes.append("the verdicts disagree: margins not reported")
    out["notes"] = notes
    return out
