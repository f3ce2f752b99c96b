"""The Fig. 2 relating functions of a :class:`~.numeric.model.BoosterModel` as ZPK.

:func:`relating_models` reads everything from the model:

* the poles are the Fig. 2 poles of :meth:`BoosterModel.fig2`
  (``p^2`` and the mode quadratics; the nozzle quadratic for ``PF_n``);
* the zeros of the second-order paths are the roots of ``p^2 + omega_z^2``
  (:func:`booster_sym.numeric.fig2.quadratic_roots`; none where ``l_i = 0``), the
  zeros of ``RF_delta_c2`` those of :meth:`BoosterModel.zero_set` (the
  structured root finder: its numerator has degree ``2n + 3`` with
  coefficients spanning many decades, so it is never expanded);
* the gain is fitted at an off-axis test point ``p_t`` (the candidate
  farthest, relative to ``|p_t|``, from every zero and pole) so that the
  model equals :meth:`BoosterModel.relating_function` there (the compiled
  Fig. 2 paths; ``model(p_t)`` for ``RF_delta_c2``). No sympy is imported.

:func:`signals` names the input, output and units of each function.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any

from booster_sym._base.levels import FORMS
from booster_sym.numeric.fig2 import quadratic_roots, warn_case
from booster_sym.numeric.model import as_model
from booster_sym.numeric.zpk import ZPK, conjugate_closed, evaluation_point

__all__ = ["relating_models", "signals", "check_form", "FORMS", "FIG2_LEVELS",
           "FUNCTION_SIGNALS", "MISMATCH_RTOL"]

FIG2_LEVELS = ("simplified", "approximate")
"""The levels the Fig. 2 relating functions exist at."""

FUNCTION_SIGNALS: dict[str, tuple[str, str, str, str]] = {
    "RF_theta_bar": ("delta", "theta_bar", "rad/rad",
                     "(RF)_b[delta; theta_bar]: rigid-body attitude per nozzle "
                     "angle"),
    "RF_q": ("delta", "q_{i}", "m/rad",
             "(RF)_b[delta; q_{i}]: bending mode {i} per nozzle angle"),
    "PF_n": ("delta_a", "delta", "rad/rad",
             "(PF)_n[delta_a; delta]: nozzle angle per actuator output"),
    "RF_delta_c2": ("delta", "delta_c2", "rad/rad",
                    "(RF)_b[delta; delta_c''] of Eq. 1-1: integrating gyro plus "
                    "SR_rd times rate gyro, per nozzle angle"),
    "PF_bcs": ("delta_c_error", "feedback", "rad/rad",
               "(PF)_bcs = S_oc (PF)_c2 (PF)_n (RF)_b[delta; delta_c'']: the open "
               "loop of the controller (export --controller), proper"),
    "PF_bcs_theta_c_delta": ("theta_c", "delta", "rad/rad",
                             "(PF)_bcs[theta_c; delta] = S_oc (PF)_c2 (PF)_n / "
                             "(1 + (PF)_bcs): the closed loop, commanded attitude "
                             "to nozzle angle"),
}
"""``(input, output, units, description)`` per function (``RF_q`` for every
``RF_q_i``, with ``{i}`` the mode number)."""


def signals(name: str) -> tuple[str, str, str, str]:
    """``(input, output, units, description)`` of a relating function.

    Parameters
    ----------
    name : str
        ``"RF_theta_bar"``, ``"RF_q_i"``, ``"PF_n"``, ``"RF_delta_c2"``; any
        other name gives ``("u", "y", "", name)``.

    Returns
    -------
    tuple of str
    """
    if name.startswith("RF_q_"):
        i = name[len("RF_q_"):]
        inp, outp, units, description = FUNCTION_SIGNALS["RF_q"]
        return inp, outp.format(i=i), units, description.format(i=i)
    if name in FUNCTION_SIGNALS:
        return FUNCTION_SIGNALS[name]
    return ("u", "y", "", name)


def check_form(form: str) -> None:
    """Check a Fig. 2 form name.

    Parameters
    ----------
    form : str

    Raises
    ------
    ValueError
        One line naming the forms, unless ``form`` is ``"exact"`` or
        ``"approx"``.
    """
    if form not in FORMS:
        raise ValueError(f"form must be one of {', '.join(FORMS)}, got {form!r}")


MISMATCH_RTOL = 1e-6
"""A fitted model that differs from the relating function by more than this
(relative, at the test point) is written with a warning naming the function."""


def _fit(name: str, zs: Iterable[complex], ps: Iterable[complex],
         f: Callable[[complex], complex], scale: float,
         notes: list[str] | None = None) -> ZPK:
    """The ZPK with these roots whose value at a test point equals ``f``.

    The gain is the real part of ``f(p_t)/prod(p_t - z)/prod(p_t - p)``; where
    its imaginary part is more than :data:`MISMATCH_RTOL` of it (the roots
    reproduce ``f`` only approximately: ill-conditioned zeros), a note naming
    the function and the mismatch is added to ``notes`` and issued as a
    :class:`~booster_sym.numeric.fig2.ModelWarning`.
    """
    zs, ps = conjugate_closed(zs), conjugate_closed(ps)
    pt = evaluation_point(zs + ps, scale)
    unit = ZPK(zs, ps, 1.0)(pt)
    k = complex(f(pt)) / unit
    if not (math.isfinite(k.real) and math.isfinite(k.imag)):
        raise ArithmeticError(f"{name}: no finite gain ({k!r}) at p = {pt!r}")
    mismatch = abs(k.imag) / abs(k) if k != 0 else 0.0
    if mismatch > MISMATCH_RTOL:
        warn_case([] if notes is None else notes, name, "export-mismatch",
                  f"the zeros and poles reproduce the relating function to "
                  f"{mismatch:.1e} relative at p = {pt:.6g} (ill-conditioned "
                  "zeros); the gain is the real part of the fit", stacklevel=4)
    return ZPK(zs, ps, k.real, name)


def _z_pair(omega_z_sq: float | None) -> tuple[complex, ...]:
    """Roots of ``p^2 + omega_z^2`` (none where the zero is missing)."""
    if omega_z_sq is None or not math.isfinite(omega_z_sq):
        return ()
    return tuple(quadratic_roots(0.0, float(omega_z_sq)))


def relating_models(model: Any, form: str | None = None,
                    notes: list[str] | None = None) -> dict[str, ZPK]:
    """The Fig. 2 relating functions of a vehicle as :class:`ZPK` models.

    Parameters
    ----------
    model : BoosterModel
        One vehicle at the ``"simplified"`` (exact Fig. 2 forms) or
        ``"approximate"`` level. A :class:`~booster_sym.inputs.vehicle.Vehicle` (or
        its value mapping) is still accepted, with a
        :class:`DeprecationWarning`, for one release.
    form : {"exact", "approx"}, optional
        Only with a vehicle or mapping: the Fig. 2 form (default
        ``"exact"``). With a model it must be omitted or equal ``model.form``.
    notes : list of str, optional
        Receives a note per function whose zeros and poles reproduce it only
        approximately (more than :data:`MISMATCH_RTOL` at the test point).

    Returns
    -------
    dict of str to ZPK
        Keys ``"RF_theta_bar"`` (theta_bar/delta), ``"RF_q_1"`` ..
        ``"RF_q_n"`` (q_i/delta), ``"PF_n"`` (delta/delta_a) and
        ``"RF_delta_c2"`` ((RF)_b[delta; delta_c'']), in that order.

    Warns
    -----
    booster_sym.numeric.fig2.ModelWarning
        For degenerate modes (``l_i = 0``: no zeros for ``RF_q_i``;
        ``a_bar_i <= 0``: real poles).

    Examples
    --------
    >>> from booster_sym.numeric.model import BoosterModel
    >>> from booster_sym.inputs.vehicle import builtin_vehicle
    >>> models = relating_models(BoosterModel(builtin_vehicle(), "simplified"))
    >>> list(models)[-1], models["RF_delta_c2"].relative_degree
    ('RF_delta_c2', -1)
    """
    if form is not None:
        check_form(form)
    model = as_model(model, form=form, what="relating_models", single=True,
                     levels=FIG2_LEVELS, deprecated=("vehicle", "mapping"))
    fig2 = model.fig2()
    omega = model.mode_array("omega")
    w_ref = float(model.reference_frequency())

    def sym(name: str) -> Callable[[complex], complex]:
        f = model.relating_function(name)
        return lambda pv: complex(f(pv))

    out: dict[str, ZPK] = {}
    out["RF_theta_bar"] = _fit("RF_theta_bar", _z_pair(fig2.omega_z0_sq),
                               (0j, 0j), sym("RF_theta_bar"), w_ref, notes)
    for M in fig2.modes:
        name = f"RF_q_{M.i}"
        out[name] = _fit(name, _z_pair(M.omega_z_sq), M.poles, sym(name),
                         float(omega[M.i - 1]), notes)
    out["PF_n"] = _fit("PF_n", (), fig2.nozzle_poles, sym("PF_n"),
                       float(model.constant("omega_n")), notes)
    out["RF_delta_c2"] = _fit("RF_delta_c2", model.zero_set().values, fig2.poles,
                              sym("RF_delta_c2"), w_ref, notes)
    return out
