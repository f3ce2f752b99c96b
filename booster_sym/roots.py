"""Zeros of (RF)_b[delta; delta_c''] by structured eigenvalue problems.

The numerator of the open-loop booster relating function reaches degree
``2n + 3`` and its coefficients span many decades, so its zeros are never taken
from ``numpy.roots`` on raw coefficients. Two routes are provided:

* :func:`zeros` (the default) keeps the problem in the shape the physics gives
  it: the Rosenbrock system matrix in the physical variables
  ``(theta_bar, q_1 .. q_n, delta)``,

  ``R(p) = [[p^2, 0, ..., -r(p)], [0, d_i(p), ..., -n_i(p)], [1 + SR p,
  -(lambda_ig_i + SR lambda_rg_i p), ..., 0]]``,

  a quadratic matrix polynomial, is made dimensionless (``p = omega_ref s``),
  equilibrated, linearized to a ``2(n+2)`` pencil and solved by
  :func:`scipy.linalg.eig`; each finite eigenvalue is then refined by Newton's
  method on ``det R`` (step ``-1/trace(R^-1 R')``) and its relative backward
  error ``sigma_min(R)/||R||`` is reported;
* :func:`zeros_companion` expands the numerator in the dimensionless variable,
  takes companion eigenvalues and refines each one by Newton on the sum form of
  the relating function: a second, independent route used as a check;
* :func:`zeros_mpmath` does the same expansion at ``dps`` digits with
  ``mpmath.polyroots`` (the ``--precision`` path).

``n_i/d_i`` and ``r`` are the Fig. 2 paths, :meth:`NumericModel.path_coefficients`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from booster_sym.model import BoosterModel, count_modes

Model = BoosterModel | Mapping[str, float]
"""A :class:`BoosterModel` (simplified or approximate level) or, for one more
release, a value dict with the Fig. 2 form given separately."""

__all__ = ["Zeros", "zeros", "zeros_companion", "zeros_mpmath", "rosenbrock",
           "reference_frequency", "count_modes", "as_model", "Model",
           "matrix_polynomial_roots", "scaled_system"]

INFINITE = 1e7
"""Eigenvalues beyond ``INFINITE * omega_ref`` are taken as infinite."""


@dataclass(frozen=True)
class Zeros:
    """Finite zeros with their quality.

    Attributes
    ----------
    values : numpy.ndarray
        Complex zeros, sorted by (imag, real).
    residuals : numpy.ndarray
        Relative backward error of each zero (see the route's docstring).
    method : str
        The route that produced them.
    infinite : int
        Number of zeros at infinity (degree deficit of the numerator).
    """

    values: np.ndarray
    residuals: np.ndarray
    method: str
    infinite: int = 0

    def pairs(self) -> list[list[float]]:
        """``[[re, im], ...]`` for JSON.

        Returns
        -------
        list of list of float
            Real and imaginary part (rad/s) of each zero, in order.
        """
        return [[float(z.real), float(z.imag)] for z in self.values]


def _sorted(z: np.ndarray) -> np.ndarray:
    z = np.asarray(z, dtype=complex)
    return z[np.lexsort((z.real, np.round(z.imag, 12)))]


def as_model(model: Model, form: str | None = None) -> BoosterModel:
    """The :class:`BoosterModel` of ``model`` (a model, or a value dict).

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    form : {"exact", "approx"}, optional
        The Fig. 2 form of a value dict (default exact); for a model it must
        agree with the model's level.

    Returns
    -------
    BoosterModel
        ``model`` itself, or the simplified (exact) or approximate model of
        the value dict.

    Raises
    ------
    ValueError
        If ``form`` disagrees with the level of a given model.
    """
    if isinstance(model, BoosterModel):
        if form is not None and form != model.form:
            raise ValueError(f"form {form!r} disagrees with the model level "
                             f"{model.level!r}")
        return model
    return BoosterModel.from_values(
        model, "approximate" if form == "approx" else "simplified")


def reference_frequency(model: Model, n: int | None = None) -> float:
    """A frequency scale for the problem: geometric mean of the modes and 1/SR.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    n : int, optional
        Ignored (the model knows its modes); kept for old callers.

    Returns
    -------
    float
        ``omega_ref`` (rad/s), the scale that makes the zero problem
        dimensionless (:meth:`BoosterModel.reference_frequency`).
    """
    return float(as_model(model).reference_frequency())


@dataclass(frozen=True)
class _System:
    """The Rosenbrock matrix polynomial ``R(s) = R0 + R1 s + R2 s^2``."""

    R0: np.ndarray
    R1: np.ndarray
    R2: np.ndarray
    omega_ref: float

    def at(self, s: complex) -> np.ndarray:
        return self.R0 + s * (self.R1 + s * self.R2)

    def derivative(self, s: complex) -> np.ndarray:
        return self.R1 + 2 * s * self.R2


def rosenbrock(model: Model, modes: Sequence[int] | None = None,
               gains: Mapping[int, float] | None = None,
               form: str | None = None) -> _System:
    """The equilibrated, dimensionless Rosenbrock matrix (:func:`rosenbrock_raw`).

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    modes : sequence of int, optional
        Modes included (default all).
    gains : mapping of int to float, optional
        Multiplier of a mode's forcing ``n_i(p)``, by mode number; default 1.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    _System
        The matrix polynomial ``R(s) = R0 + R1 s + R2 s^2`` in the
        dimensionless ``s = p/omega_ref`` (:func:`scaled_system`), with its
        ``omega_ref`` (rad/s).
    """
    m = as_model(model, form)
    return scaled_system(rosenbrock_raw(m, modes, gains), m.reference_frequency())


def transfer(model: Model, pv: complex, form: str | None = None) -> complex:
    """``(RF)_b[delta; delta_c'']`` at the complex point ``pv``, by a linear solve.

    The Rosenbrock system of all modes is solved at ``p = pv``.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    pv : complex
        The value of the Laplace variable ``p`` (1/s).
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    complex
        The open-loop relating function at ``pv`` (dimensionless).
    """
    R = rosenbrock_raw(model, form=form)
    S = R[0] + pv * R[1] + pv * pv * R[2]
    x = np.linalg.solve(S[:-1, :-1], -S[:-1, -1])
    return complex(S[-1, :-1] @ x + S[-1, -1])


def rosenbrock_raw(model: Model, modes: Sequence[int] | None = None,
                   gains: Mapping[int, float] | None = None,
                   form: str | None = None) -> np.ndarray:
    """The raw Rosenbrock matrix coefficients of ``delta_c''/delta``, shape (3, N, N).

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    modes : sequence of int, optional
        Modes included (default all).
    gains : mapping, optional
        Multiplier of a mode's forcing ``n_i(p)`` (the successive locus runs a
        mode's gain from 0 to 1); default 1.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    numpy.ndarray
        ``R[k]`` is the coefficient of ``p^k``; rows and columns are
        ``theta_bar``, the included modes' ``q_i`` and last the output row and
        the input (``delta``) column, in physical units.
    """
    m = as_model(model, form)
    n = m.n_modes
    modes = list(range(1, n + 1)) if modes is None else list(modes)
    gains = gains or {}
    paths = m.path_coefficients()
    lam_ig, lam_rg = m.mode_array("lambda_ig"), m.mode_array("lambda_rg")
    size = len(modes) + 2
    R = np.zeros((3, size, size))
    (num, den) = paths["rigid"]  # p^2 theta_bar = num(p)/den delta
    R[2, 0, 0] = den[0]
    for k, c in enumerate(num):
        R[k, 0, size - 1] = -c
    SR = m.constant("SR_rd")
    out = size - 1
    R[0, out, 0], R[1, out, 0] = 1.0, SR
    for col, i in enumerate(modes, start=1):
        num, den = paths[f"mode_{i}"]
        g = gains.get(i, 1.0)
        for k, c in enumerate(den):
            R[k, col, col] = c
        for k, c in enumerate(num):
            R[k, col, size - 1] = -g * c
        R[0, out, col] = -lam_ig[i - 1]
        R[1, out, col] = -SR * lam_rg[i - 1]
    return R


def scaled_system(R: np.ndarray, omega_ref: float) -> _System:
    """Make ``R[0] + R[1] p + R[2] p^2`` dimensionless and equilibrate it.

    ``p = omega_ref s``; rows, then columns, are scaled by powers of two (an
    exact scaling) so that each has largest entry near 1.

    Parameters
    ----------
    R : array_like of shape (3, N, N)
        Coefficient matrices of ``p^0, p^1, p^2`` (constant first).
    omega_ref : float
        Frequency scale (rad/s).

    Returns
    -------
    _System
        The scaled coefficients of ``s^0, s^1, s^2`` and ``omega_ref``; the
        determinant's roots in ``s`` times ``omega_ref`` are those in ``p``.
    """
    R = np.array(R, dtype=float)
    R[1] *= omega_ref
    R[2] *= omega_ref * omega_ref
    for axis in (2, 1):
        mags = np.abs(R).max(axis=(0, axis))
        mags[mags == 0] = 1.0
        scale = 2.0 ** -np.round(np.log2(mags))
        R = R * (scale[None, :, None] if axis == 2 else scale[None, None, :])
    return _System(R[0], R[1], R[2], omega_ref)


def matrix_polynomial_roots(R: np.ndarray, omega_ref: float
                            ) -> tuple[np.ndarray, np.ndarray, int]:
    """Finite roots of ``det(R[0] + R[1] p + R[2] p^2) = 0``, refined.

    Parameters
    ----------
    R : array of shape (3, N, N)
        Coefficient matrices, constant first.
    omega_ref : float
        Frequency scale used to make the problem dimensionless.

    Returns
    -------
    roots : numpy.ndarray
        Sorted by (imag, real).
    residuals : numpy.ndarray
        Relative backward error ``sigma_min/sigma_max`` of the equilibrated
        matrix at each root.
    infinite : int
        Number of infinite eigenvalues of the linearization.
    """
    system = scaled_system(R, omega_ref)
    s, errs, n_inf = _pencil_zeros(system)
    z = s * omega_ref
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    return z[order], errs[order], n_inf


def _refine(system: _System, s: complex, steps: int = 8) -> tuple[complex, float]:
    """Newton on det R(s): s <- s - 1/trace(R^-1 R'); returns (s, backward error)."""

    def backward(x):
        sv = np.linalg.svd(system.at(x), compute_uv=False)
        return float(sv[-1] / sv[0]) if sv[0] > 0 else 0.0

    # Newton steps are taken while they shrink (quadratic convergence); the
    # backward error decides between the start and the last point only
    start, err0 = s, backward(s)
    best, last = s, np.inf
    for _ in range(steps):
        try:
            X = np.linalg.solve(system.at(best), system.derivative(best))
        except np.linalg.LinAlgError:
            break
        tr = np.trace(X)
        if tr == 0 or not np.isfinite(tr):
            break
        step = abs(1.0 / tr)
        if not step < last:
            break
        best, last = best - 1.0 / tr, step
        if step <= 1e-16 * max(abs(best), 1e-300):
            break
    if best == start:
        return start, err0
    err = backward(best)
    return (best, err) if err <= err0 else (start, err0)


def _pencil_zeros(system: _System, refine: bool = True
                  ) -> tuple[np.ndarray, np.ndarray, int]:
    N = system.R0.shape[0]
    Z, Id = np.zeros((N, N)), np.eye(N)
    A = np.block([[Z, Id], [-system.R0, -system.R1]])
    B = np.block([[Id, Z], [Z, system.R2]])
    ab = scipy.linalg.eig(A, B, right=False, homogeneous_eigvals=True)
    alpha, beta = ab[0], ab[1]
    finite = np.abs(beta) * INFINITE > np.abs(alpha)
    s = alpha[finite] / beta[finite]
    if not refine:
        return s.astype(complex), np.full(len(s), np.nan), int((~finite).sum())
    refined, errs = [], []
    for x in s:
        y, e = _refine(system, complex(x))
        refined.append(y)
        errs.append(e)
    return np.array(refined, dtype=complex), np.array(errs), int((~finite).sum())


def zeros(model: Model, modes: Sequence[int] | None = None,
          gains: Mapping[int, float] | None = None, form: str | None = None,
          refine: bool = True) -> Zeros:
    """Zeros of ``(RF)_b[delta; delta_c'']`` from the Rosenbrock pencil, refined.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    modes : sequence of int, optional
        Modes included (default all).
    gains : mapping of int to float, optional
        Multiplier of a mode's forcing ``n_i(p)``, by mode number (the
        successive locus runs a mode's gain from 0 to 1); default 1.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict: the simplified (A-2) or approximate model.
    refine : bool
        Newton refinement and backward errors (default); without, the bare
        pencil eigenvalues and ``nan`` residuals (intermediate points of a
        continuation).

    Returns
    -------
    Zeros
        ``residuals`` are ``sigma_min(R)/||R||`` of the equilibrated matrix.
    """
    m = as_model(model, form)
    system = rosenbrock(m, modes, gains)
    s, errs, _ = _pencil_zeros(system, refine)
    z = s * system.omega_ref
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = m.n_modes if modes is None else len(modes)
    # the linearization has 2(n+2) eigenvalues; 2n+3 finite at full degree
    deficit = max(0, 2 * n + 3 - len(z))
    return Zeros(z[order], errs[order], "rosenbrock-pencil", deficit)


def _numerator_terms(model, lib, form=None):
    """Polynomials (constant first, dimensionless s = p/omega_ref) of N's paths."""
    m = as_model(model, form)
    n = m.n_modes
    backend = "numpy" if lib is np else "mpmath"
    paths = m.path_coefficients(backend)
    w = lib.mpf(m.reference_frequency()) if lib is not np else \
        m.reference_frequency()
    lam_ig, lam_rg = m.mode_array("lambda_ig"), m.mode_array("lambda_rg")

    def scaled(c):
        return [ck * w**k for k, ck in enumerate(c)]

    num0, den0 = paths["rigid"]
    S_theta = num0[0] / den0[0]
    # p^2 theta_bar/(S_theta delta) = r(s), r(0) = 1
    rigid = [x / (den0[0] * S_theta) for x in scaled(num0)]
    SR = m.constant("SR_rd")
    modes_ = []
    for i in range(1, n + 1):
        num, den = paths[f"mode_{i}"]
        # p^2 sensed_i q_i/(S_theta delta) = s^2 num(s) sensed(s)/den(s), den(0) = 1
        sensed = [float(lam_ig[i - 1]), SR * float(lam_rg[i - 1]) * w]
        num_s = [x * w * w / (den[0] * S_theta) for x in scaled(num)]
        modes_.append((num_s, [x / den[0] for x in scaled(den)], sensed))
    return rigid, [1, SR * w], modes_, w


def _polymul(a, b):
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] = out[i + j] + x * y
    return out


def _polyadd(a, b):
    out = list(a) + [0] * max(0, len(b) - len(a))
    for i, y in enumerate(b):
        out[i] = out[i] + y
    return out


def _numerator(values, lib, form=None):
    """N(s) = r(s)(1 + SR w s) prod d_i - s^2 sum n_i sensed_i prod_(k!=i) d_k."""
    rigid, rate, modes_, w = _numerator_terms(values, lib, form)
    total = _polymul(rigid, rate)
    for _, den, _ in modes_:
        total = _polymul(total, den)
    for i, (num, _, sensed) in enumerate(modes_):
        term = _polymul([0, 0, 1], _polymul(num, sensed))
        for k, (_, den, _) in enumerate(modes_):
            if k != i:
                term = _polymul(term, den)
        total = _polyadd(total, [-x for x in term])
    return total, w


def _sum_form(values, lib=np, form=None):
    """F(s) = N(s)/prod d_i(s) and F'(s) evaluated from the paths (no expansion)."""
    rigid, rate, modes_, w = _numerator_terms(values, lib, form)

    def poly(c, s):
        v, dv = 0, 0
        for ck in reversed(c):
            dv = dv * s + v
            v = v * s + ck
        return v, dv

    def F(s):
        r, dr = poly(rigid, s)
        q, dq = poly(rate, s)
        f, df = r * q, dr * q + r * dq
        for num, den, sensed in modes_:
            a, da = poly(num, s)
            b, db = poly(den, s)
            c, dc = poly(sensed, s)
            g = s * s * a * c / b
            dg = (2 * s * a * c + s * s * (da * c + a * dc)) / b - g * db / b
            f, df = f - g, df - dg
        return f, df

    return F, w


def _newton_sum_form(F, s, steps=12):
    def rel(x):
        f, _ = F(x)
        return abs(f)

    best, err = s, rel(s)
    for _ in range(steps):
        f, df = F(best)
        if df == 0:
            break
        cand = best - f / df
        e = rel(cand)
        if not e < err:
            break
        best, err = cand, e
    return best


def zeros_companion(values: Model) -> Zeros:
    """Zeros from the expanded numerator's companion matrix, refined on the sum form.

    The independent check of :func:`zeros`: the numerator is expanded in the
    dimensionless ``s = p/omega_ref``, its companion eigenvalues are polished
    by Newton on ``N(s)/prod d_i(s)`` evaluated path by path. ``residuals``
    are ``|F(s)|`` relative to the rigid-body term.

    Parameters
    ----------
    values : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        (exact form) ``{glossary name: value}`` in SI units.

    Returns
    -------
    Zeros
        Method ``"companion+newton"``; ``infinite`` is the degree deficit of
        the numerator against ``2n + 3``.
    """
    coeffs, w = _numerator(values, np)
    c = np.array(coeffs, dtype=float)
    while len(c) > 1 and abs(c[-1]) <= 1e-14 * np.abs(c).max():
        c = c[:-1]
    roots = np.roots(c[::-1]) if len(c) > 1 else np.array([], dtype=complex)
    F, _ = _sum_form(values)
    rigid, rate, _, _ = _numerator_terms(values, np)
    out, res = [], []
    for r in roots:
        s = _newton_sum_form(F, complex(r))
        f, _ = F(s)
        scale = abs(np.polyval(rigid[::-1], s) * np.polyval(rate[::-1], s)) or 1.0
        out.append(s * w)
        res.append(abs(f) / scale)
    z = np.array(out, dtype=complex)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = as_model(values).n_modes
    return Zeros(z[order], np.array(res)[order], "companion+newton",
                 max(0, 2 * n + 3 - len(z)))


def zeros_mpmath(values: Model, dps: int = 50, form: str | None = None) -> Zeros:
    """Zeros at ``dps`` decimal digits: mpmath expansion and ``polyroots``.

    For badly conditioned vehicles (the ``--precision`` path). Each root is
    polished by Newton on the sum form at the same precision; ``residuals``
    are ``|F|`` relative to the rigid-body term.

    Parameters
    ----------
    values : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict
        ``{glossary name: value}`` in SI units.
    dps : int, default 50
        Working precision in decimal digits.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    Zeros
        Method ``"mpmath-polyroots-<dps>"``; the zeros are rounded to complex
        doubles at the end.

    Raises
    ------
    ArithmeticError
        If ``mpmath.polyroots`` does not converge.
    """
    import mpmath

    with mpmath.workdps(dps):
        coeffs, w = _numerator(values, mpmath, form)
        big = max(abs(c) for c in coeffs)
        while len(coeffs) > 1 and abs(coeffs[-1]) <= mpmath.mpf(10) ** (10 - dps) * big:
            coeffs = coeffs[:-1]
        roots = []
        if len(coeffs) > 1:
            for extra in (2, 4, 8):
                try:
                    roots = mpmath.polyroots(coeffs[::-1], maxsteps=60 * len(coeffs),
                                             extraprec=extra * dps)
                    break
                except mpmath.libmp.libhyper.NoConvergence:
                    continue
            else:
                raise ArithmeticError("mpmath.polyroots did not converge")
        F, _ = _sum_form(values, mpmath, form)
        out, res = [], []
        for r in roots:
            s = _newton_sum_form(F, mpmath.mpc(r))
            f, _ = F(s)
            out.append(complex(s * w))
            res.append(float(abs(f)))
    z = np.array(out, dtype=complex)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = as_model(values, form).n_modes
    return Zeros(z[order], np.array(res)[order], f"mpmath-polyroots-{dps}",
                 max(0, 2 * n + 3 - len(z)))
