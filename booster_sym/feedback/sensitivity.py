"""Sensitivities of the zeros and of the loop margins to the vehicle parameters.

Every derivative with respect to a vehicle parameter comes from the symbolic
Fig. 2 relating functions: sympy differentiates the path polynomials that
:func:`booster_sym.symbolic.derivation.fig2_source` compiles (``p^2 theta_bar/delta``,
``q_i/delta`` of one generic mode, ``(PF)_n``) with respect to every booster
and mode constant; the derivatives are compiled by the engine's code
generator into plain arithmetic and kept in the engine's disk cache next to
the model itself (:func:`fig2_jacobian`, key ``fig2-<form>-jacobian``).
Numbers then flow by the chain rule (first-order forward mode: each quantity
carries its value, its derivative in ``p`` and its derivatives in the
parameters):

* a finite zero ``z`` of ``(RF)_b[delta; delta_c'']`` is a simple root of the
  numerator ``N(p) = R(p) prod d_k - p^2 sum_i s_i n_i prod_(k!=i) d_k``
  (``R = p^2 theta_bar/delta (1 + (SR)_rd p)``, ``q_i/delta = n_i/d_i``,
  ``s_i = lambda_ig_i + (SR)_rd p lambda_rg_i``), so
  ``dz/dtheta = -(dN/dtheta)/(dN/dp)`` at ``z``;
* a margin of :func:`booster_sym.feedback.verdicts.analyze_loop` is ``ln L(j omega)``
  (``L = S_oc (PF)_c2 delay (PF)_n (RF)_b`` with c1, c3) read at a
  frequency fixed by an equation in ``omega``: at a unit crossing
  (``Re ln L = 0``) the phase margin moves by
  ``d arg L/dtheta = Im g_theta + Im g_omega domega/dtheta`` with
  ``domega/dtheta = -Re g_theta/Re g_omega`` (implicit differentiation,
  ``g = ln L``); at a crossing of the negative real axis (``Im ln L = pi``)
  the gain margin ``-20 log10 |L|`` likewise; at the peak of a
  gain-stabilized mode (``d|L|/domega = 0``) the attenuation moves by
  ``-20/ln 10 Re g_theta`` alone (the envelope theorem), or, where the peak
  is the band's edge, with the edge's motion (the band edges are the mode
  frequencies').

``dL/dtheta = S_oc (PF)_c2 delay [(PF)_n d(RF)_b/dtheta + d(PF)_n/dtheta
(RF)_b]``: the second term only where the actuator is the vehicle's own
nozzle. A controller's ``SR_rd`` replaces the vehicle's, whose derivative is
then 0. The aerodynamic constants are not in the simplified levels (the
first assumption): their derivatives are exactly 0.

Undefined sensitivities (a multiple zero, a margin that does not exist, a
tangent crossing) are ``None`` with a reason, never ``nan``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np

from booster_sym._base.jsondoc import finite_or_none as _f
from booster_sym.numeric.model import as_model

__all__ = ["CompiledJacobian", "fig2_jacobian", "jacobian_source",
           "parameter_names", "ZeroSensitivity", "MarginSensitivity",
           "RankedEntry", "zero_sensitivities", "margin_sensitivities",
           "ranked", "sensitivity_document", "MULTIPLE_ZERO_RTOL"]

RIGID_COEFFICIENTS = ("rigid_num0", "rigid_num1", "rigid_num2", "rigid_den0",
                      "nozzle_den0", "nozzle_den1", "nozzle_den2", "nozzle_num0",
                      "nozzle_num1", "nozzle_num2")
"""The rigid-body outputs of the compiled Fig. 2 model that are differentiated
(names of :data:`booster_sym.symbolic.derivation.RIGID_OUTPUTS`)."""

MODE_COEFFICIENTS = ("num0", "num1", "num2", "den0", "den1", "den2")
"""The generic-mode outputs differentiated (``q_i/delta``, constant first)."""

MULTIPLE_ZERO_RTOL = 1e-6
"""Two zeros closer than this (relative to ``max(|z|, omega_ref)``) are taken
as one multiple zero, whose derivative does not exist."""

_TANGENT_RTOL = 1e-9
"""A crossing where the equation's derivative in ``omega`` is below this
(relative) is tangent: the margin is not differentiable there."""

_LN10 = math.log(10.0)


# ----------------------------------------------------------------------
# the symbolic derivatives, compiled


@dataclass(frozen=True)
class CompiledJacobian:
    """The compiled derivatives of the Fig. 2 path coefficients.

    Attributes
    ----------
    form : str
        ``"exact"`` or ``"approx"``.
    booster_arguments : tuple of str
        The booster constants (the compiled Fig. 2 model's arguments).
    mode_arguments : tuple of str
        Base names of one mode's constants.
    rigid_outputs, mode_outputs : tuple of str
        The coefficients differentiated (:data:`RIGID_COEFFICIENTS`,
        :data:`MODE_COEFFICIENTS`).
    rigid : callable
        ``rigid(*booster)`` returns the derivatives flat, row-major:
        ``d rigid_outputs[r] / d booster_arguments[c]`` at ``r * nb + c``.
    mode : callable
        ``mode(*booster, *mode_constants)`` returns ``d mode_outputs[r] /
        d (booster_arguments + mode_arguments)[c]`` flat, row-major; it
        broadcasts over arrays of the mode constants (every mode at once).
    """

    form: str
    booster_arguments: tuple[str, ...]
    mode_arguments: tuple[str, ...]
    rigid_outputs: tuple[str, ...]
    mode_outputs: tuple[str, ...]
    rigid: Any = field(repr=False)
    mode: Any = field(repr=False)


def jacobian_source(form: str = "exact") -> str:
    """Source of the compiled derivatives of the Fig. 2 path coefficients.

    The coefficients are built from
    :func:`booster_sym.symbolic.relating.relating_functions`
    exactly as :func:`booster_sym.symbolic.derivation.fig2_source` builds them; sympy
    differentiates each with respect to every argument, and the engine's code
    generator writes the result (plain arithmetic, common subexpressions
    shared).

    Parameters
    ----------
    form : {"exact", "approx"}, default "exact"
        The Fig. 2 form.

    Returns
    -------
    str
        Python module source defining ``BOOSTER_ARGUMENTS``,
        ``MODE_ARGUMENTS``, ``RIGID_OUTPUTS``, ``MODE_OUTPUTS``,
        ``rigid_jacobian`` and ``mode_jacobian``.
    """
    import sympy as sp

    from booster_sym.symbolic.derivation import MODE_ARGUMENTS, _booster_args, _function
    from booster_sym.symbolic.relating import (
        polynomial_coefficients,
        relating_functions,
    )
    from booster_sym.symbolic.symbols import mode, p

    rf = relating_functions(1, form)
    booster = _booster_args()
    margs = tuple(mode(1).parameters)
    num, den = sp.fraction(sp.cancel(p**2 * rf.RF_theta_bar))
    rnum, rden = polynomial_coefficients(num), polynomial_coefficients(den)
    pnum, pden = sp.fraction(sp.cancel(rf.PF_n))
    nden, nnum = polynomial_coefficients(pden), polynomial_coefficients(pnum)
    nnum += [sp.Integer(0)] * (3 - len(nnum))
    qnum, qden = sp.fraction(sp.cancel(rf.modes[0].RF))
    mnum, mden = polynomial_coefficients(qnum), polynomial_coefficients(qden)
    mnum += [sp.Integer(0)] * (3 - len(mnum))
    if (len(rnum), len(rden), len(nden), len(nnum), len(mnum), len(mden)) != (
            3, 1, 3, 3, 3, 3):
        raise ValueError("the Fig. 2 paths are not of the compiled model's orders")
    rigid = [*rnum, *rden, *nden, *nnum]
    modev = [*mnum, *mden]
    rjac = [sp.diff(e, b) for e in rigid for b in booster]
    mjac = [sp.diff(e, b) for e in modev for b in booster + margs]
    bnames = tuple(str(b) for b in booster)
    out = [
        f"# derivatives of the Fig. 2 path coefficients, form {form!r}",
        f"BOOSTER_ARGUMENTS = {bnames!r}",
        f"MODE_ARGUMENTS = {tuple(MODE_ARGUMENTS)!r}",
        f"RIGID_OUTPUTS = {RIGID_COEFFICIENTS!r}",
        f"MODE_OUTPUTS = {MODE_COEFFICIENTS!r}",
        "",
        _function("rigid_jacobian", booster, rjac, bnames),
        _function("mode_jacobian", booster + margs, mjac,
                  bnames + tuple(MODE_ARGUMENTS)),
    ]
    return "\n".join(out)


def _source_version() -> str:
    """16 hex digits of :func:`jacobian_source`'s own text.

    The engine hash (part of every cache file name) covers the derivation's
    files; this covers the differentiation written here. It is stored in the
    compiled source (``SOURCE_VERSION``), and an entry of another version is
    rebuilt in place.
    """
    import hashlib
    import inspect

    try:
        text = inspect.getsource(jacobian_source)
    except (OSError, TypeError):  # pragma: no cover - no source files
        text = "no-source"
    text += repr((RIGID_COEFFICIENTS, MODE_COEFFICIENTS))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@cache
def fig2_jacobian(form: str = "exact") -> CompiledJacobian:
    """The compiled derivatives of the Fig. 2 paths (cached in memory and on disk).

    The source is kept by :mod:`booster_sym.numeric.cache` under the key
    ``fig2-<form>-jacobian``, next to the compiled model itself; sympy is
    imported only to build a missing, corrupt or stale entry.

    Parameters
    ----------
    form : {"exact", "approx"}, default "exact"

    Returns
    -------
    CompiledJacobian
        The same object for the same ``form``.
    """
    from booster_sym._base.levels import FORMS
    from booster_sym.numeric import cache as _cache

    if form not in FORMS:
        raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")
    key = f"fig2-{form}-jacobian"
    version = _source_version()

    def build() -> str:
        return f"SOURCE_VERSION = {version!r}\n" + jacobian_source(form)

    def load(source: str) -> dict | None:
        ns: dict = {"__builtins__": {}}
        try:
            exec(compile(source, f"<booster-sym cache {key}>", "exec"), ns)
        except Exception:  # a valid checksum but unusable code
            return None
        return ns if ns.get("SOURCE_VERSION") == version else None

    ns = load(_cache.load_source(key, build)[0])
    if ns is None:  # another version of this file, or unusable: rebuild it
        body = f"# key: {key}\n# engine: {_cache.engine_hash()}\n\n" + build()
        _cache.store_source(_cache._path(key), body)
        ns = load(body)
    return CompiledJacobian(form, tuple(ns["BOOSTER_ARGUMENTS"]),
                            tuple(ns["MODE_ARGUMENTS"]), tuple(ns["RIGID_OUTPUTS"]),
                            tuple(ns["MODE_OUTPUTS"]), ns["rigid_jacobian"],
                            ns["mode_jacobian"])


# ----------------------------------------------------------------------
# parameters


def _where(model) -> str:
    vehicle = getattr(model, "vehicle", None)
    return getattr(vehicle, "path", None) or model.name or "<values>"


def parameter_names(model, parameters: Iterable[str] | None = None
                    ) -> tuple[str, ...]:
    """The parameters to differentiate with respect to, checked.

    Parameters
    ----------
    model : booster_sym.numeric.model.BoosterModel
        One vehicle.
    parameters : iterable of str, optional
        Vehicle keys (``T``, ``m``, ..., modes as ``omega_1``,
        ``lambda_rg_2``, :func:`booster_sym.inputs.vehicle.mode_key`); default every
        booster and mode constant (the aerodynamic constants, which the
        simplified levels do not contain, only when named).

    Returns
    -------
    tuple of str
        In the order given (duplicates dropped).

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        A name that is not a key of this vehicle (one line, naming it), or an
        empty selection.
    """
    from booster_sym.inputs.vehicle import VehicleError, mode_key
    from booster_sym.numeric.model import AERO_KEYS, BOOSTER_KEYS, MODE_KEYS

    keys = list(BOOSTER_KEYS) + [mode_key(k, i) for i in range(1, model.n_modes + 1)
                                 for k in MODE_KEYS]
    if parameters is None:
        return tuple(keys)
    known = set(keys) | set(AERO_KEYS)
    out: list[str] = []
    for name in parameters:
        name = str(name)
        if name not in known:
            modes = (f"; per mode {', '.join(k + '_i' for k in MODE_KEYS)} "
                     f"(i = 1..{model.n_modes})" if model.n_modes else
                     "; the vehicle has no bending mode")
            raise VehicleError(_where(model), "parameters",
                               f"unknown parameter {name!r}: not a key of this "
                               f"vehicle ({', '.join(BOOSTER_KEYS + AERO_KEYS)}"
                               f"{modes})")
        if name not in out:
            out.append(name)
    if not out:
        raise VehicleError(_where(model), "parameters", "no parameter given")
    return tuple(out)


# ----------------------------------------------------------------------
# first-order jets


class _Jet:
    """A value with its derivative in ``p`` and its derivatives in the parameters.

    ``v`` and ``dp`` have the shape of the points, ``dt`` one more leading
    axis (the parameters); constants broadcast.
    """

    __slots__ = ("v", "dp", "dt")

    def __init__(self, v, dp, dt) -> None:
        self.v, self.dp, self.dt = v, dp, dt

    def __add__(self, o):
        if not isinstance(o, _Jet):
            return _Jet(self.v + o, self.dp, self.dt)
        return _Jet(self.v + o.v, self.dp + o.dp, self.dt + o.dt)

    __radd__ = __add__

    def __neg__(self):
        return _Jet(-self.v, -self.dp, -self.dt)

    def __sub__(self, o):
        return self + (-o)

    def __rsub__(self, o):
        return (-self) + o

    def __mul__(self, o):
        if not isinstance(o, _Jet):
            return _Jet(self.v * o, self.dp * o, self.dt * o)
        return _Jet(self.v * o.v, self.dp * o.v + self.v * o.dp,
                    self.dt * o.v + self.v * o.dt)

    __rmul__ = __mul__

    def __truediv__(self, o):
        if not isinstance(o, _Jet):
            return _Jet(self.v / o, self.dp / o, self.dt / o)
        v = self.v / o.v
        return _Jet(v, (self.dp - v * o.dp) / o.v, (self.dt - v * o.dt) / o.v)

    def __rtruediv__(self, o):
        v = o / self.v
        return _Jet(v, -v * self.dp / self.v, -v * self.dt / self.v)


def _poly(coeffs: Sequence, x):
    """``sum c_k x^k`` (constant first) by Horner; floats or jets."""
    acc = coeffs[-1]
    for c in reversed(coeffs[:-1]):
        acc = acc * x + c
    return acc


def _rational(unit, x):
    """A controller :class:`~.inputs.controller.Rational` (constant) at ``x``."""
    return _poly(list(unit.num[::-1]), x) / _poly(list(unit.den[::-1]), x)


class _Paths:
    """The Fig. 2 path coefficients of one vehicle with their parameter tangents."""

    def __init__(self, model, parameters: Sequence[str], sr_fixed: bool = False
                 ) -> None:
        from booster_sym.inputs.vehicle import mode_key

        jac = fig2_jacobian(model.form)
        v = model.values()
        rigid, modes = model._raw
        n, P = model.n_modes, len(parameters)
        self.n, self.P = n, P
        b = [float(v[k]) for k in jac.booster_arguments]
        nb, nm = len(b), len(jac.mode_arguments)
        RJ = np.asarray(jac.rigid(*b), dtype=float).reshape(len(RIGID_COEFFICIENTS),
                                                            nb)
        if n:
            m = [np.array([float(v[mode_key(k, i)]) for i in range(1, n + 1)])
                 for k in jac.mode_arguments]
            flat = jac.mode(*b, *m)
            MJ = np.stack([np.broadcast_to(np.asarray(x, dtype=float), (n,))
                           for x in flat]).reshape(len(MODE_COEFFICIENTS), nb + nm, n)
        else:
            MJ = np.zeros((len(MODE_COEFFICIENTS), nb + nm, 0))
        t_rig = np.zeros((P, len(RIGID_COEFFICIENTS)))
        t_mode = np.zeros((P, n, len(MODE_COEFFICIENTS)))
        t_lig, t_lrg, t_sr = np.zeros((P, n)), np.zeros((P, n)), np.zeros(P)
        for a, name in enumerate(parameters):
            if name in jac.booster_arguments:
                j = jac.booster_arguments.index(name)
                t_rig[a] = RJ[:, j]
                t_mode[a] = MJ[:, j, :].T
            elif name == "SR_rd":
                t_sr[a] = 0.0 if sr_fixed else 1.0
            else:
                base, _, idx = name.rpartition("_")
                if base in jac.mode_arguments and idx.isdigit() and \
                        1 <= int(idx) <= n:
                    i = int(idx) - 1
                    t_mode[a, i] = MJ[:, nb + jac.mode_arguments.index(base), i]
                    if base == "lambda_ig":
                        t_lig[a, i] = 1.0
                    elif base == "lambda_rg":
                        t_lrg[a, i] = 1.0
                # else: an aerodynamic constant, not in the simplified levels

        def const(x, t):
            return _Jet(float(x), 0.0, np.asarray(t, dtype=float)[:, None])

        rc = [const(rigid[k], t_rig[:, j]) for j, k in enumerate(RIGID_COEFFICIENTS)]
        self.rnum, self.rden0 = rc[0:3], rc[3]
        self.nden, self.nnum = rc[4:7], rc[7:10]
        self.num = [[const(np.asarray(modes[f"num{k}"])[i], t_mode[:, i, k])
                     for k in range(3)] for i in range(n)]
        self.den = [[const(np.asarray(modes[f"den{k}"])[i], t_mode[:, i, 3 + k])
                     for k in range(3)] for i in range(n)]
        lig, lrg = model.mode_array("lambda_ig"), model.mode_array("lambda_rg")
        self.lig = [const(lig[i], t_lig[:, i]) for i in range(n)]
        self.lrg = [const(lrg[i], t_lrg[:, i]) for i in range(n)]
        self.SR = const(v["SR_rd"], t_sr)

    def point(self, p) -> _Jet:
        """``p`` itself as a jet (derivative 1 in ``p``, 0 in the parameters)."""
        p = np.asarray(p, dtype=complex)
        return _Jet(p, np.ones_like(p), np.zeros((1,) + p.shape))

    def nozzle(self, x: _Jet) -> _Jet:
        """``(PF)_n[delta_a; delta]`` of the level at ``x``."""
        return _poly(self.nnum, x) / _poly(self.nden, x)

    def gyros(self, x: _Jet) -> tuple[_Jet, _Jet]:
        """``theta_ig/delta`` and ``theta_dot_rg/delta`` (A2-6) at ``x``."""
        Q = _poly(self.rnum, x) / self.rden0          # p^2 theta_bar/delta
        att = Q / (x * x)
        rate = Q / x
        for i in range(self.n):
            q = _poly(self.num[i], x) / _poly(self.den[i], x)
            att = att - self.lig[i] * q
            rate = rate - self.lrg[i] * (x * q)
        return att, rate

    def numerator(self, x: _Jet) -> tuple[_Jet, np.ndarray]:
        """``N(p) = p^2 prod d_k (RF)_b`` as a polynomial product, and its scale.

        The scale is the rounding scale of ``N``: the same sum of products with
        every coefficient and ``p`` replaced by its magnitude (for a residual
        test). No division, so a zero that is also a mode pole (a mode not
        sensed) is a root like any other.
        """
        a = np.abs(x.v)

        def pabs(coeffs):
            return _poly([abs(c.v) for c in coeffs], a)

        R = _poly(self.rnum, x) / self.rden0 * (1.0 + self.SR * x)
        scale = pabs(self.rnum) / abs(self.rden0.v) * (1.0 + abs(self.SR.v) * a)
        d = [_poly(self.den[i], x) for i in range(self.n)]
        dabs = [pabs(self.den[i]) for i in range(self.n)]
        # prefix and suffix products of the mode denominators
        pre, pre_a = [_Jet(1.0, 0.0, 0.0)], [1.0]
        for di, da in zip(d, dabs, strict=True):
            pre.append(pre[-1] * di)
            pre_a.append(pre_a[-1] * da)
        suf, suf_a = [_Jet(1.0, 0.0, 0.0)], [1.0]
        for di, da in zip(reversed(d), reversed(dabs), strict=True):
            suf.append(suf[-1] * di)
            suf_a.append(suf_a[-1] * da)
        suf, suf_a = suf[::-1], suf_a[::-1]
        total = R * pre[-1]
        scale = scale * pre_a[-1]
        for i in range(self.n):
            s = self.lig[i] + self.SR * x * self.lrg[i]
            total = total - (x * x) * s * _poly(self.num[i], x) * pre[i] * suf[i + 1]
            scale = scale + a * a * (abs(self.lig[i].v) + abs(self.SR.v) * a
                                     * abs(self.lrg[i].v)) * pabs(self.num[i]) \
                * pre_a[i] * suf_a[i + 1]
        return total, scale

    def mode_pole_tangents(self, poles: np.ndarray) -> np.ndarray:
        """``dp_i/dtheta`` of each mode's pole ``p_i`` (a root of ``d_i``).

        Returns shape ``(P, n)``; ``nan`` where the root is not simple.
        """
        out = np.full((self.P, self.n), np.nan + 0j)
        for i in range(self.n):
            J = _poly(self.den[i], self.point(poles[i]))
            if J.dp != 0:
                dt = np.broadcast_to(np.asarray(J.dt, dtype=complex), (self.P, 1))
                out[:, i] = -dt[:, 0] / complex(J.dp)
        return out


# ----------------------------------------------------------------------
# zeros


@dataclass(frozen=True)
class ZeroSensitivity:
    """Derivatives of the finite zeros of ``(RF)_b[delta; delta_c'']``.

    Attributes
    ----------
    level : str
        The model level.
    parameters : tuple of str
        The parameters, in column order.
    values : dict of str to float
        Each parameter's value.
    zeros : numpy.ndarray
        The zeros (:meth:`booster_sym.numeric.model.BoosterModel.zeros`), complex,
        shape ``(k,)``.
    derivatives : numpy.ndarray
        ``dz/dtheta``, complex, shape ``(k, P)``; ``nan`` in the rows of the
        zeros whose derivative does not exist (see ``reasons``).
    reasons : tuple of (str or None)
        Per zero: why its derivative does not exist, or None.
    relative : numpy.ndarray
        ``theta/|z| dz/dtheta`` (logarithmic sensitivity), shaped as
        ``derivatives``; ``nan`` where undefined (and for ``z = 0``).
    """

    level: str
    parameters: tuple[str, ...]
    values: dict[str, float]
    zeros: np.ndarray
    derivatives: np.ndarray
    reasons: tuple[str | None, ...]
    relative: np.ndarray

    def derivative(self, k: int, parameter: str) -> complex | None:
        """``dz_k/dtheta`` for one zero and parameter, or None where undefined.

        Parameters
        ----------
        k : int
            Index of the zero in :attr:`zeros`.
        parameter : str

        Returns
        -------
        complex or None
        """
        d = self.derivatives[k, self.parameters.index(parameter)]
        return None if self.reasons[k] is not None else complex(d)

    def to_json(self) -> list[dict]:
        """One strict-JSON object per zero.

        Returns
        -------
        list of dict
            ``zero`` ``[re, im]``, ``derivatives`` ``{param: [re, im]}`` and
            ``relative`` (likewise, entries null for ``z = 0``), both null with
            a ``reason`` where the derivative does not exist.
        """
        out = []
        for k, z in enumerate(self.zeros):
            entry: dict[str, Any] = {"zero": [_f(z.real), _f(z.imag)],
                                     "derivatives": None, "relative": None,
                                     "reason": self.reasons[k]}
            if self.reasons[k] is None:
                entry["derivatives"] = {
                    name: [_f(d.real), _f(d.imag)]
                    for name, d in zip(self.parameters, self.derivatives[k],
                                       strict=True)}
                entry["relative"] = {
                    name: (None if not np.isfinite(r) else [_f(r.real), _f(r.imag)])
                    for name, r in zip(self.parameters, self.relative[k],
                                       strict=True)}
            out.append(entry)
        return out


def zero_sensitivities(model, parameters: Iterable[str] | None = None
                       ) -> ZeroSensitivity:
    """The derivative of each finite zero with respect to each parameter.

    ``dz/dtheta = -(dN/dtheta)/(dN/dp)`` at the zero, ``N`` the numerator of
    ``(RF)_b[delta; delta_c'']`` in the Fig. 2 path polynomials, whose
    derivatives are sympy's (:func:`fig2_jacobian`).

    Parameters
    ----------
    model : booster_sym.numeric.model.BoosterModel
        One vehicle at the ``simplified`` or ``approximate`` level.
    parameters : iterable of str, optional
        Vehicle keys (default: every booster and mode constant,
        :func:`parameter_names`).

    Returns
    -------
    ZeroSensitivity

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        An unknown parameter name.
    ValueError
        A batch or the full level.
    """
    as_model(model, what="zero_sensitivities()", single=True, accept=("model",),
             levels=("simplified", "approximate"))
    names = parameter_names(model, parameters)
    values = model.values()
    z = np.asarray(model.zeros(), dtype=complex)
    bounds = getattr(model.zero_set(), "error_bounds", None)
    bounds = np.zeros(len(z)) if bounds is None else np.asarray(bounds, dtype=float)
    paths = _Paths(model, names)
    w = float(model.reference_frequency())
    P = len(names)
    deriv = np.full((len(z), P), np.nan + 0j)
    reasons: list[str | None] = []
    if len(z):
        N, scale = paths.numerator(paths.point(z))
        Nv = np.broadcast_to(N.v, z.shape)
        Ndp = np.broadcast_to(N.dp, z.shape)
        Ndt = np.broadcast_to(N.dt, (P,) + z.shape)
    for k, zk in enumerate(z):
        size = max(abs(zk), w)
        others = np.delete(z, k)
        near = int(np.argmin(np.abs(others - zk))) if len(others) else -1
        if not np.isfinite(zk):
            reasons.append("not a finite zero")
        elif near >= 0 and abs(others[near] - zk) <= MULTIPLE_ZERO_RTOL * size:
            j = near + (near >= k)
            reasons.append(f"a multiple zero (zeros[{k}] and zeros[{j}] coincide): "
                           "not differentiable")
        elif Ndp[k] == 0 or abs(Ndp[k]) * size <= 1e-12 * scale[k]:
            reasons.append("a multiple root of the numerator: not differentiable")
        elif abs(Nv[k]) > 1e-6 * scale[k] and abs(Nv[k]) > abs(Ndp[k]) * max(
                10.0 * bounds[k], 1e-9 * size):  # (a zero snapped onto an axis
            # within its error bound is that far from the root)
            reasons.append("not a root of the Fig. 2 numerator (relative residual "
                           f"{abs(Nv[k]) / scale[k]:.1e})")
        else:
            reasons.append(None)
            deriv[k] = -Ndt[:, k] / Ndp[k]
    theta = np.array([float(values[n]) for n in names])
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = deriv * theta[None, :] / np.abs(z)[:, None]
    rel = np.where(np.abs(z)[:, None] > 0, rel, np.nan + 0j)
    return ZeroSensitivity(model.level, names, {n: float(values[n]) for n in names},
                           z, deriv, tuple(reasons), rel)


# ----------------------------------------------------------------------
# margins


@dataclass(frozen=True)
class MarginSensitivity:
    """The derivatives of one margin of the loop.

    Attributes
    ----------
    margin : str
        ``"rigid.phase_margin_deg"``, ``"rigid.gain_margin_db"``,
        ``"rigid.gain_margin_lower_db"``, ``"mode_<i>.attenuation_db"``,
        ``"mode_<i>.phase_margin_deg"``, ``"mode_<i>.gain_margin_db"`` or
        ``"high_frequency.gain_margin_db"``.
    value : float or None
        The margin as :func:`booster_sym.feedback.verdicts.analyze_loop` reports it
        (None: it does not exist).
    frequency : float or None
        Where it is read (rad/s): the unit crossing, the phase crossover, the
        peak.
    derivatives : dict of str to float, or None
        ``dM/dtheta`` per parameter (margin units per parameter unit); None
        with a ``reason`` where undefined.
    relative : dict of str to (float or None), or None
        ``theta/|M| dM/dtheta`` (None for ``M = 0``).
    reason : str or None
        Why the derivatives do not exist.
    """

    margin: str
    value: float | None
    frequency: float | None
    derivatives: dict[str, float] | None
    relative: dict[str, float | None] | None
    reason: str | None

    def to_json(self) -> dict:
        """Strict-JSON object.

        Returns
        -------
        dict
            ``margin``, ``value``, ``frequency``, ``derivatives``,
            ``relative``, ``reason``.
        """
        return {"margin": self.margin, "value": _f(self.value),
                "frequency": _f(self.frequency),
                "derivatives": None if self.derivatives is None else
                {k: _f(x) for k, x in self.derivatives.items()},
                "relative": None if self.relative is None else
                {k: _f(x) for k, x in self.relative.items()},
                "reason": self.reason}


class _LoopJets:
    """``L = S_oc (PF)_c2 delay (PF)_n (RF)_b`` with c1, c3 as jets."""

    def __init__(self, loop, parameters: Sequence[str]) -> None:
        self.loop = loop
        self.paths = _Paths(loop.model, parameters,
                            sr_fixed=loop.controller.SR_rd is not None)
        self.bare = _Paths(loop.model, ())
        self.vehicle_nozzle = loop.controller.actuator.model == "vehicle"

    def at(self, p, bare: bool = False) -> _Jet:
        paths = self.bare if bare else self.paths
        x = paths.point(p)
        lp = self.loop
        att, rate = paths.gyros(x)
        rf = att * _rational(lp.c3, x) + paths.SR * rate * _rational(lp.c1, x)
        act = paths.nozzle(x) if self.vehicle_nozzle else _rational(lp.actuator, x)
        return lp.S_oc * _rational(lp.forward, x) * act * rf

    def log_derivatives(self, omega: float) -> tuple[complex, np.ndarray, complex]:
        """``L``, ``d ln L/dtheta`` (P,) and ``d ln L/domega`` at ``j omega``."""
        J = self.at(1j * omega)
        L = complex(J.v)
        g_t = np.broadcast_to(np.asarray(J.dt, dtype=complex).reshape(-1),
                              (self.paths.P,)) / L
        return L, g_t, 1j * complex(J.dp) / L

    def dlog_mag(self, omega: np.ndarray) -> np.ndarray:
        """``d ln|L(j omega)|/domega`` (no parameter tangents)."""
        J = self.at(1j * np.asarray(omega, dtype=float), bare=True)
        return np.real(1j * J.dp / J.v)


def _pm(v: complex) -> float:
    out = math.remainder(180.0 + math.degrees(math.atan2(v.imag, v.real)), 360.0)
    return 180.0 if out == -180.0 else out


def _gain_db(v: complex) -> float:
    return -20.0 * math.log10(abs(v))


def _phase_derivative(jets: _LoopJets, omega: float) -> tuple[np.ndarray | None,
                                                              str | None]:
    """``d arg L/dtheta`` (deg) along the unit crossing near ``omega``."""
    _, g_t, g_w = jets.log_derivatives(omega)
    if abs(g_w.real) * omega <= _TANGENT_RTOL * max(abs(g_w) * omega, 1.0):
        return None, "the loop gain touches 1 without crossing (tangent): " \
                     "not differentiable"
    dw = -g_t.real / g_w.real
    return np.degrees(g_t.imag + g_w.imag * dw), None


def _gain_derivative(jets: _LoopJets, omega: float) -> tuple[np.ndarray | None,
                                                             str | None]:
    """``d(-20 log10 |L|)/dtheta`` along the phase crossover near ``omega``."""
    _, g_t, g_w = jets.log_derivatives(omega)
    if abs(g_w.imag) * omega <= _TANGENT_RTOL * max(abs(g_w) * omega, 1.0):
        return None, "the loop touches the negative real axis without crossing " \
                     "(tangent): not differentiable"
    dw = -g_t.imag / g_w.imag
    return -20.0 / _LN10 * (g_t.real + g_w.real * dw), None


def _bisect_root(f, a: float, b: float) -> float:
    """The root of ``f`` in ``[a, b]`` (a sign change), to rounding (Brent)."""
    from scipy.optimize import brentq

    fa, fb = f(a), f(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    return float(brentq(f, a, b, xtol=1e-300, rtol=4 * np.finfo(float).eps,
                        maxiter=200))


def _band_edge_tangents(jets: _LoopJets, poles: np.ndarray, i: int
                        ) -> tuple[np.ndarray, np.ndarray]:
    """``d lo/dtheta``, ``d hi/dtheta`` of mode ``i``'s band (0-based)."""
    dp = jets.paths.mode_pole_tangents(poles)
    f = np.abs(poles)
    with np.errstate(invalid="ignore", divide="ignore"):
        df = np.real(np.conj(poles)[None, :] * dp) / f[None, :]
    order = list(np.argsort(f))
    k = order.index(i)
    if k == 0:
        dlo = 0.5 * df[:, i]
    else:
        j = order[k - 1]
        dlo = 0.5 * math.sqrt(f[j] * f[i]) * (df[:, j] / f[j] + df[:, i] / f[i])
    if k == len(order) - 1:
        dhi = 2.0 * df[:, i]
    else:
        j = order[k + 1]
        dhi = 0.5 * math.sqrt(f[j] * f[i]) * (df[:, j] / f[j] + df[:, i] / f[i])
    return dlo, dhi


def _attenuation(jets: _LoopJets, analysis: dict, verdict, poles: np.ndarray
                 ) -> tuple[float | None, np.ndarray | None, str | None]:
    """The peak frequency and ``d attenuation/dtheta`` of a gain-stabilized mode."""
    w, h = analysis["grid"], np.abs(analysis["response"])
    lo, hi = verdict.band
    inside = np.nonzero((w >= lo) & (w <= hi))[0]
    if not len(inside):
        return None, None, "no frequency of the grid in the mode's band"
    j = int(inside[np.argmax(h[inside])])
    a = w[j - 1] if j - 1 >= inside[0] else lo
    b = w[j + 1] if j + 1 <= inside[-1] else hi
    fa, fj, fb = jets.dlog_mag(np.array([a, w[j], b]))
    edge = None
    if a == lo and fa < 0 and fj <= 0:
        edge, peak = "lo", lo
    elif b == hi and fb > 0 and fj >= 0:
        edge, peak = "hi", hi
    elif fa >= 0 >= fj:
        peak = _bisect_root(lambda x: float(jets.dlog_mag(np.array([x]))[0]), a, w[j])
    elif fj >= 0 >= fb:
        peak = _bisect_root(lambda x: float(jets.dlog_mag(np.array([x]))[0]), w[j], b)
    else:
        return None, None, "the peak of the loop gain in the band is not resolved"
    _, g_t, g_w = jets.log_derivatives(peak)
    d = g_t.real
    if edge is not None:  # the maximum is the band's edge, which moves
        dlo, dhi = _band_edge_tangents(jets, poles, verdict.mode - 1)
        d = d + g_w.real * (dlo if edge == "lo" else dhi)
        if not np.all(np.isfinite(d)):
            return peak, None, "the peak is at the band edge of a mode whose " \
                               "pole is not simple: not differentiable"
    return peak, -20.0 / _LN10 * d, None


def _entry(name: str, value, omega, d, reason, names, values) -> MarginSensitivity:
    if value is None:
        return MarginSensitivity(name, None, None, None, None,
                                 reason or "the margin does not exist")
    if d is None:
        return MarginSensitivity(name, float(value), _f(omega), None, None,
                                 reason or "not differentiable")
    derivs = {n: float(x) for n, x in zip(names, d, strict=True)}
    rel = {n: (None if value == 0 else float(values[n] * x / abs(value)))
           for n, x in derivs.items()}
    return MarginSensitivity(name, float(value), _f(omega), derivs, rel, None)


def margin_sensitivities(loop, parameters: Iterable[str] | None = None,
                         analysis: dict | None = None) -> list[MarginSensitivity]:
    """The derivative of each margin of the loop with respect to each parameter.

    The margins are those :func:`booster_sym.feedback.verdicts.analyze_loop` reports:
    the rigid body's phase margin and upper and lower gain margins, per mode
    the attenuation (gain-stabilized), the phase margin (phase-stabilized)
    and the gain margin, and the gain margin above the highest mode.

    Parameters
    ----------
    loop : booster_sym.feedback.loop.Loop
        A vehicle at the ``simplified`` or ``approximate`` level in its loop.
    parameters : iterable of str, optional
        Vehicle keys (default: every booster and mode constant).
    analysis : dict, optional
        ``analyze_loop(loop)``, if already computed.

    Returns
    -------
    list of MarginSensitivity
        Rigid body first, then the modes in order, then the high-frequency
        gain margin; a margin that does not exist has ``value`` None.

    Raises
    ------
    booster_sym.inputs.vehicle.VehicleError
        An unknown parameter name.
    ValueError
        The full level.

    Notes
    -----
    The crossings are those of ``analyze_loop`` (bisected to rounding). The
    attenuation's ``value`` is ``analyze_loop``'s, the maximum on its grid;
    its derivative and ``frequency`` are those of the continuous maximum of
    ``|L(j omega)|`` in the band (refined from the grid's by Brent's method
    on ``d ln|L|/d omega``): the grid point follows the mode pole, not the
    peak, so the grid value's own variation is not the peak's.
    """
    from booster_sym.feedback.verdicts import _crossings, analyze_loop, mode_poles
    as_model(loop.model, what="margin_sensitivities()", single=True,
             accept=("model",), levels=("simplified", "approximate"))
    names = parameter_names(loop.model, parameters)
    values = loop.model.values()
    if analysis is None:
        analysis = analyze_loop(loop)
    jets = _LoopJets(loop, names)
    real, unit = _crossings(loop, analysis["grid"], analysis["response"])
    out: list[MarginSensitivity] = []

    def add(name, value, omega, how, reason=None, sign=1.0):
        d = None
        if value is not None and omega is not None:
            d, reason = how(jets, omega)
            if d is not None:
                d = sign * d
        out.append(_entry(name, value, omega, d, reason, names, values))

    rigid = analysis["rigid"]
    top_rigid = rigid.band[1]
    add("rigid.phase_margin_deg", rigid.phase_margin_deg, rigid.crossover,
        _phase_derivative, "no gain crossover in the rigid-body band")
    add("rigid.gain_margin_db", rigid.gain_margin_db, rigid.phase_crossover,
        _gain_derivative, "no crossing of the negative real axis above the present "
                          "gain in the rigid-body band")
    lower = None
    if rigid.gain_margin_lower_db is not None:
        cands = [(abs(_gain_db(v) - rigid.gain_margin_lower_db), x)
                 for x, v in real if x < top_rigid]
        lower = min(cands)[1] if cands else None
    add("rigid.gain_margin_lower_db", rigid.gain_margin_lower_db, lower,
        _gain_derivative, "no crossing of the negative real axis below the present "
                          "gain in the rigid-body band")
    poles = mode_poles(loop)
    for m in analysis["modes"]:
        pre = f"mode_{m.mode}"
        if m.stabilization == "gain":
            peak, d, reason = _attenuation(jets, analysis, m, poles)
            out.append(_entry(f"{pre}.attenuation_db", m.attenuation_db, peak, d,
                              reason, names, values))
        else:
            out.append(_entry(f"{pre}.attenuation_db", None, None, None,
                              f"mode {m.mode} is phase-stabilized (the loop gain "
                              "reaches 1 in its band): no attenuation", names,
                              values))
        if m.phase_margin_deg is None:
            add(f"{pre}.phase_margin_deg", None, None, _phase_derivative,
                f"mode {m.mode} is gain-stabilized: no unit crossing in its band")
        else:
            pms = sorted((abs(_pm(complex(loop.open_loop(1j * x)))), x)
                         for x in m.unit_crossings)
            x0 = pms[0][1]
            v0 = _pm(complex(loop.open_loop(1j * x0)))
            if len(pms) > 1 and pms[1][0] - pms[0][0] <= 1e-9 * max(pms[0][0], 1.0):
                add(f"{pre}.phase_margin_deg", m.phase_margin_deg, x0,
                    lambda *_: (None, "two unit crossings with the same margin: "
                                      "not differentiable"))
            elif v0 == 0.0:
                add(f"{pre}.phase_margin_deg", m.phase_margin_deg, x0,
                    lambda *_: (None, "a zero phase margin: not differentiable"))
            else:
                sign = (1.0 if m.closed_loop_stable else -1.0) * math.copysign(1.0, v0)
                add(f"{pre}.phase_margin_deg", m.phase_margin_deg, x0,
                    _phase_derivative, sign=sign)
        add(f"{pre}.gain_margin_db", m.gain_margin_db, m.phase_crossover,
            _gain_derivative, f"no crossing of the negative real axis in mode "
                              f"{m.mode}'s band")
    hf = analysis["high_frequency"]
    add("high_frequency.gain_margin_db", hf["gain_margin_db"], hf["phase_crossover"],
        _gain_derivative, "no crossing of the negative real axis above the modes")
    return out


# ----------------------------------------------------------------------
# the ranked table


@dataclass(frozen=True)
class RankedEntry:
    """One row of the ranked table.

    Attributes
    ----------
    kind : {"margin", "zero"}
    margin : str
        The margin's name, or ``"zeros[k]"`` (index into the zeros).
    parameter : str
    relative : float
        Margins: ``theta/|M| dM/dtheta`` (signed); zeros:
        ``|theta/|z| dz/dtheta|``.
    derivative : float or complex
        ``dM/dtheta`` or ``dz/dtheta``.
    value : float or complex
        The margin or the zero.
    """

    kind: str
    margin: str
    parameter: str
    relative: float
    derivative: float | complex
    value: float | complex

    def to_json(self) -> dict:
        """Strict-JSON object.

        Returns
        -------
        dict
            ``kind``, ``margin``, ``parameter``, ``relative``, ``derivative``
            (``[re, im]`` for a zero) and ``value`` (likewise).
        """
        def num(x):
            if isinstance(x, complex):
                return [_f(x.real), _f(x.imag)]
            return _f(x)

        return {"kind": self.kind, "margin": self.margin,
                "parameter": self.parameter, "relative": _f(self.relative),
                "derivative": num(self.derivative), "value": num(self.value)}


def ranked(zeros: ZeroSensitivity | None = None,
           margins: Sequence[MarginSensitivity] | None = None,
           top: int | None = None) -> list[RankedEntry]:
    """The sensitivities ranked by the magnitude of their relative value.

    Parameters
    ----------
    zeros : ZeroSensitivity, optional
        One zero of each conjugate pair (``Im >= 0``) is ranked, by
        ``|theta/|z| dz/dtheta|``.
    margins : sequence of MarginSensitivity, optional
        Ranked by ``|theta/|M| dM/dtheta|``.
    top : int, optional
        Keep the first ``top`` rows.

    Returns
    -------
    list of RankedEntry
        Largest first (ties by name); undefined sensitivities left out.
    """
    rows: list[RankedEntry] = []
    for m in margins or ():
        if m.derivatives is None or m.relative is None:
            continue
        for name, d in m.derivatives.items():
            r = m.relative[name]
            if r is not None and math.isfinite(r):
                rows.append(RankedEntry("margin", m.margin, name, r, d, m.value))
    if zeros is not None:
        for k, z in enumerate(zeros.zeros):
            if zeros.reasons[k] is not None or z.imag < 0:
                continue
            for a, name in enumerate(zeros.parameters):
                r = zeros.relative[k, a]
                if np.isfinite(r):
                    rows.append(RankedEntry("zero", f"zeros[{k}]", name,
                                            float(abs(r)),
                                            complex(zeros.derivatives[k, a]),
                                            complex(z)))
    rows.sort(key=lambda e: (-abs(e.relative), e.margin, e.parameter))
    return rows if top is None else rows[:max(int(top), 0)]


def sensitivity_document(model, loop=None, parameters: Iterable[str] | None = None,
                         top: int | None = None) -> dict:
    """The ``sensitivity --json`` document.

    Parameters
    ----------
    model : booster_sym.numeric.model.BoosterModel
        One vehicle (simplified or approximate level).
    loop : booster_sym.feedback.loop.Loop, optional
        The vehicle in its loop: the margins too.
    parameters : iterable of str, optional
        Vehicle keys (default: every booster and mode constant).
    top : int, optional
        Rows of ``ranked`` per kind (zeros, margins); default all.

    Returns
    -------
    dict
        ``vehicle``, ``level``, ``controller`` (null without a loop),
        ``parameters``, ``values``, ``zeros``, ``margins``, ``ranked``,
        ``warnings`` (each null named with its reason).
    """
    names = parameter_names(model, parameters)
    zs = zero_sensitivities(model, names)
    ms = margin_sensitivities(loop, names) if loop is not None else []
    rows = ranked(margins=ms, top=top) + ranked(zeros=zs, top=top)
    rows.sort(key=lambda e: (-abs(e.relative), e.margin, e.parameter))
    notes = [f"zeros[{k}]: derivatives null: {r}"
             for k, r in enumerate(zs.reasons) if r is not None]
    notes += [f"{m.margin}: {'null' if m.value is None else 'derivatives null'}: "
              f"{m.reason}" for m in ms if m.reason is not None]
    return {"vehicle": model.name, "level": model.level,
            "controller": None if loop is None else loop.controller.name,
            "parameters": list(names),
            "values": {k: _f(x) for k, x in zs.values.items()},
            "zeros": zs.to_json(), "margins": [m.to_json() for m in ms],
            "ranked": [e.to_json() for e in rows], "warnings": notes}
