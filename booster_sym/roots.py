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
  error ``sigma_min(R)/||R||`` is reported, with an absolute error bound
  (below) by which zeros on the real and imaginary axes are snapped onto them;
* :func:`zeros_companion` expands the numerator in the dimensionless variable,
  takes companion eigenvalues and refines each one by Newton on the sum form of
  the relating function: a second, independent route used as a check;
* :func:`zeros_mpmath` does the same expansion at ``dps`` digits with
  ``mpmath.polyroots`` (the ``--precision`` path).

``n_i/d_i`` and ``r`` are the Fig. 2 paths, :meth:`NumericModel.path_coefficients`.

**Error bounds.** Let ``s`` be a computed zero (dimensionless), ``R = R(s)``
the equilibrated Rosenbrock matrix there and ``R' = R1 + 2 s R2``. For a
simple zero ``s*`` of the data with null vectors ``y^* R(s*) = 0``,
``R(s*) x = 0``, a perturbation ``E`` of the matrix polynomial moves it by
``-y^* E(s*) x / (y^* R'(s*) x)`` to first order, and, expanding ``R(s)``
about ``s*``, ``s - s* = y^* R(s) x / (y^* R'(s) x)`` to second order. With
unit approximate null vectors ``u``, ``v`` of ``R(s)`` (two steps of inverse
iteration on ``R`` and ``R^*``, :func:`_null_vectors`)::

    |s - s*| <~ BOUND_SAFETY * (max(sigma_min, |u^* R v|)
                                + gamma |u|^T (|R0| + |s||R1| + |s|^2|R2|) |v|)
                               / |u^* R'(s) v|        (times omega_ref: 1/s)

* ``sigma_min/|u^* R' v| = eta ||R|| / |u^* R' v|``: the reported backward
  error ``eta = sigma_min/sigma_max`` times the normwise condition number
  ``||R||/|u^* R' v|`` (``s`` is an exact zero of ``R - sigma_min u v^*``).
  The SVD finds ``sigma_min`` only to about ``eps sigma_max``, so it may
  understate the true ``sigma_min`` (by a factor 5 on one full A-1 matrix
  of the tests); ``|u^* R v|``, formed from a matrix-vector product, is
  accurate to the componentwise term below, hence the larger of the two.
* ``gamma |u|^T |R|(|s|) |v| / |u^* R' v|``: the uncertainty of the data,
  every entry of ``R(s)`` taken as uncertain by ``gamma`` =
  :data:`COEFFICIENT_RTOL` of its magnitude (the compiled Fig. 2 arithmetic,
  the scaling by ``omega_ref``, the evaluation at ``s``); this is the
  componentwise condition number of a polynomial eigenvalue (Tisseur 2000)
  and dominates for well-converged zeros, where ``sigma_min`` is at rounding
  level.
* :data:`BOUND_SAFETY` covers the second-order terms and ``u``, ``v``
  standing in for ``y``, ``x``.

Where the bound reaches :data:`CLUSTER` of the distance to the nearest other
zero the first-order picture fails (a near-multiple zero split by rounding):
the bound is widened to that distance. A zero at the origin that the sparsity
of ``R`` forces (a factor ``s^l`` of a column or row, e.g. the rigid-body
double pole of A-1 without aerodynamics) is exact: value 0, bound 0
(:func:`_structural_origin`). The bound is an estimate, not a proof;
``tests/test_root_bounds.py`` checks that it contains the error against
independent 60-digit routes on a few hundred random vehicles, with at least
a factor 2 to spare (typically a few hundred).

**Snapping.** The numerator is a real polynomial, so its zeros are real or
exact conjugate pairs (:func:`snap_zeros`): each complex zero is paired with
the nearest conjugate of another and the two are made exact conjugates (their
average; in the pencil route only one of each pair is refined and the other
set to its conjugate); a zero whose imaginary part is within its bound is
real (imaginary part exactly 0), one whose real part is within its bound lies
on the imaginary axis (real part exactly 0), never moving a zero farther than
its bound. Undamped modes (``zeta_i = 0``) are where zeros sit on the
imaginary axis exactly (e.g. all modes undamped with ``lambda_rg_i =
lambda_ig_i``: the numerator is ``(1 + SR p) A(p^2)``).
"""

from __future__ import annotations

import warnings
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
           "matrix_polynomial_roots", "scaled_system", "snap_zeros"]

INFINITE = 1e7
"""Eigenvalues beyond ``INFINITE * omega_ref`` are taken as infinite."""

EPS = float(np.finfo(float).eps)

COEFFICIENT_RTOL = 16 * EPS
"""Componentwise relative uncertainty assumed for every entry of the Rosenbrock
matrix ``R(s)`` (and, in the coefficient routes, of every path coefficient):
the rounding of the compiled Fig. 2 arithmetic, of the scaling by
``omega_ref`` and of the evaluation at ``s``."""

BOUND_SAFETY = 2.0
"""Factor on the first-order error bound (module docstring)."""

CLUSTER = 0.25
"""A first-order bound above this fraction of the distance to the nearest
other zero is widened to that distance (module docstring)."""

PAIR_RTOL = 1e-8
"""Candidate conjugate partners closer than this (relative) are paired."""

ORIGIN_TOL = 1e-6
"""A computed root within this (dimensionless) of 0 where the sparsity of ``R``
forces a root at the origin is that root (:func:`_structural_origin`)."""

ILL_CONDITIONED = 1e-6
"""Relative error bound above which :attr:`Zeros.ill_conditioned` is true."""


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
    error_bounds : numpy.ndarray or None
        Absolute error bound of each zero (1/s), in the order of ``values``
        (module docstring); ``None`` where the route computed none (e.g.
        ``zeros(..., refine=False)``).
    ill_conditioned : bool
        Some bound exceeds :data:`ILL_CONDITIONED` relative (property).
    relative_error_bounds : numpy.ndarray or None
        ``error_bounds / |values|`` (property).
    """

    values: np.ndarray
    residuals: np.ndarray
    method: str
    infinite: int = 0
    error_bounds: np.ndarray | None = None

    @property
    def relative_error_bounds(self) -> np.ndarray | None:
        """Each zero's error bound relative to its modulus.

        A zero at the origin is measured against the largest modulus of the
        set (the problem's frequency scale).

        Returns
        -------
        numpy.ndarray or None
            ``error_bounds / |values|``; ``None`` without bounds.
        """
        if self.error_bounds is None:
            return None
        mag = np.abs(np.asarray(self.values, dtype=complex))
        scale = np.where(mag > 0, mag, mag.max(initial=0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.asarray(self.error_bounds, dtype=float) / scale
        return np.where(np.isnan(rel), np.inf, rel)

    @property
    def ill_conditioned(self) -> bool:
        """Some zero's error bound exceeds :data:`ILL_CONDITIONED` relative.

        Returns
        -------
        bool
            ``False`` also where no bounds were computed.
        """
        rel = self.relative_error_bounds
        return bool(rel is not None and np.any(rel > ILL_CONDITIONED))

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


def matrix_polynomial_roots(R: np.ndarray, omega_ref: float, with_bounds: bool = False
                            ) -> (tuple[np.ndarray, np.ndarray, int]
                                  | tuple[np.ndarray, np.ndarray, int, np.ndarray]):
    """Finite roots of ``det(R[0] + R[1] p + R[2] p^2) = 0``, refined.

    Parameters
    ----------
    R : array of shape (3, N, N)
        Coefficient matrices, constant first.
    omega_ref : float
        Frequency scale used to make the problem dimensionless.
    with_bounds : bool, default False
        Also return each root's error bound (module docstring) and snap the
        roots onto the real and imaginary axes where the bounds allow
        (:func:`snap_zeros`).

    Returns
    -------
    roots : numpy.ndarray
        Sorted by (imag, real). Complex roots of a real ``R`` are exact
        conjugate pairs (one of each pair is refined, the other is its
        conjugate).
    residuals : numpy.ndarray
        Relative backward error ``sigma_min/sigma_max`` of the equilibrated
        matrix at each root.
    infinite : int
        Number of infinite eigenvalues of the linearization.
    error_bounds : numpy.ndarray
        Only with ``with_bounds``: absolute error bound of each root (units
        of ``omega_ref``).
    """
    system = scaled_system(R, omega_ref)
    s, errs, n_inf, bounds = _pencil_roots(system, True, with_bounds)
    z = s * omega_ref
    if not with_bounds:
        order = np.lexsort((z.real, np.round(z.imag, 12)))
        return z[order], errs[order], n_inf
    b = _widen(z, bounds * omega_ref)
    z = snap_zeros(z, b)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    return z[order], errs[order], n_inf, b[order]


def _start_vector(n: int) -> np.ndarray:
    """A fixed, generic start vector of the inverse iterations (seeded)."""
    return np.random.default_rng(20261214).standard_normal(n) + 0j


def _null_vectors(R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit left and right null vectors of a nearly singular ``R`` (``u, v``).

    Two steps of inverse iteration on ``R`` and ``R^*`` from one LU
    factorization (cheaper than an SVD with vectors, and as accurate where
    ``sigma_min`` is well below the next singular value); an SVD where the
    factorization breaks down.
    """
    n = R.shape[0]
    b = _start_vector(n)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        try:
            lu = scipy.linalg.lu_factor(R, check_finite=False)
            v, u = b, b
            for _ in range(2):
                v = scipy.linalg.lu_solve(lu, v, check_finite=False)
                v = v / np.linalg.norm(v)
                u = scipy.linalg.lu_solve(lu, u, trans=2, check_finite=False)
                u = u / np.linalg.norm(u)
            if np.all(np.isfinite(v)) and np.all(np.isfinite(u)):
                return u, v
        except (np.linalg.LinAlgError, ValueError, ZeroDivisionError):
            pass
    U, _, Vh = np.linalg.svd(R)
    return U[:, -1], Vh[-1].conj()


def _first_order_bound(system: _System, absR: tuple[np.ndarray, ...], x: complex,
                       sv: np.ndarray) -> float:
    """The first-order error bound of the zero ``x`` (module docstring).

    ``BOUND_SAFETY (max(sigma_min, |u^* R v|) + gamma |u|^T |R|(|x|) |v|)
    / |u^* R'(x) v|`` with ``R = R(x)``, ``sv`` its singular values and
    ``u``, ``v`` its null vectors (:func:`_null_vectors`).
    """
    R = system.at(x)
    u, v = _null_vectors(R)
    d = abs(np.vdot(u, system.derivative(x) @ v))
    a = abs(x)
    au, av = np.abs(u), np.abs(v)
    comp = float(au @ (absR[0] @ av) + a * (au @ (absR[1] @ av))
                 + a * a * (au @ (absR[2] @ av)))
    num = max(float(sv[-1]), abs(np.vdot(u, R @ v))) + COEFFICIENT_RTOL * comp
    if not d > 0:
        return np.inf
    return BOUND_SAFETY * num / float(d)


def _refine(system: _System, s: complex, steps: int = 8
            ) -> tuple[complex, float, np.ndarray]:
    """Newton on det R(s): s <- s - 1/trace(R^-1 R').

    Returns ``(s, backward error, singular values of R(s))``.
    """

    def backward(x):
        sv = np.linalg.svd(system.at(x), compute_uv=False)
        return (float(sv[-1] / sv[0]) if sv[0] > 0 else 0.0), sv

    # Newton steps are taken while they shrink (quadratic convergence); the
    # backward error decides between the start and the last point only
    start, (err0, sv0) = s, backward(s)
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
        return start, err0, sv0
    err, sv = backward(best)
    return (best, err, sv) if err <= err0 else (start, err0, sv0)


def _conjugate_partners(z: np.ndarray, rtol: float = PAIR_RTOL) -> np.ndarray:
    """Index of each root's conjugate partner: itself for a real root, -1 if none.

    Each root with positive imaginary part takes the unpaired root with
    negative imaginary part nearest its conjugate, if closer than ``rtol |z|``
    and than its own imaginary part.
    """
    z = np.asarray(z, dtype=complex)
    m = len(z)
    partner = np.full(m, -1, dtype=np.int64)
    partner[z.imag == 0] = np.flatnonzero(z.imag == 0)
    upper, lower = np.flatnonzero(z.imag > 0), np.flatnonzero(z.imag < 0)
    if not len(upper) or not len(lower):
        return partner
    d = np.abs(z[upper][:, None] - z[lower][None, :].conj())
    for a in np.argsort(d.min(axis=1), kind="stable"):
        k = upper[a]
        row = np.where(partner[lower] < 0, d[a], np.inf)
        b = int(np.argmin(row))
        if row[b] <= rtol * abs(z[k]) and row[b] < z[k].imag:
            j = lower[b]
            partner[k], partner[j] = j, k
    return partner


def _widen(z: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    """Bounds that reach :data:`CLUSTER` of the nearest-neighbour distance, widened.

    A first-order bound that large says two zeros may be exchanging roles
    (a near-multiple zero): the bound becomes the distance to the nearest
    other zero, if that is larger.
    """
    z = np.asarray(z, dtype=complex)
    b = np.array(bounds, dtype=float)
    if len(z) < 2:
        return b
    d = np.abs(z[:, None] - z[None, :])
    np.fill_diagonal(d, np.inf)
    sep = d.min(axis=1)
    wide = b >= CLUSTER * sep
    b[wide] = np.maximum(b[wide], sep[wide])
    return b


def snap_zeros(values: np.ndarray, error_bounds: np.ndarray) -> np.ndarray:
    """Zeros of a real polynomial made conjugate-symmetric and snapped onto the axes.

    Each complex zero is paired with the nearest conjugate of another (closer
    than :data:`PAIR_RTOL` relative); a pair is replaced by the average and
    its conjugate where that moves neither zero farther than its bound. Then
    a zero (and its partner) whose imaginary part is within its bound is made
    real (imaginary part exactly 0), and one whose real part is within what
    is left of its bound is put on the imaginary axis (real part exactly 0).
    No zero moves farther than its bound; non-finite bounds move nothing.

    Parameters
    ----------
    values : array_like of complex
        The zeros, any order.
    error_bounds : array_like of float
        The absolute error bound of each zero (same units).

    Returns
    -------
    numpy.ndarray
        The snapped zeros, in the order given: a pair's two members are
        exact conjugates (``z[j] == z[k].conjugate()``), a real zero has
        imaginary part ``+0.0``, a zero on the imaginary axis real part
        ``+0.0``.
    """
    z = np.array(values, dtype=complex)
    b = np.asarray(error_bounds, dtype=float)
    partner = _conjugate_partners(z)
    out = z.copy()
    done = np.zeros(len(z), dtype=bool)
    for k in range(len(z)):
        if done[k]:
            continue
        j = int(partner[k])
        if j < 0 or j == k:
            members, bk = [k], b[k]
            x = z[k]
        else:
            if z[k].imag < 0:
                k, j = j, k
            x = 0.5 * (z[k] + z[j].conjugate())
            half = 0.5 * abs(z[k] - z[j].conjugate())
            bk = min(b[k], b[j])
            if not (np.isfinite(bk) and half <= bk):   # dishonest: keep both
                done[k] = done[j] = True
                continue
            members, bk = [k, j], bk - half
        done[members] = True
        re, im, left = float(x.real), float(x.imag), bk
        if np.isfinite(left):
            if im != 0.0 and abs(im) <= left:
                left, im = left - abs(im), 0.0
            if re != 0.0 and abs(re) <= left:
                re = 0.0
        x = complex(re + 0.0, im + 0.0)    # no -0.0
        out[members[0]] = x
        if len(members) == 2:
            out[members[1]] = x.conjugate() if im != 0.0 else x
    return out


def _structural_origin(system: _System) -> int:
    """Multiplicity of the root at ``s = 0`` that the sparsity of ``R`` forces.

    Column ``j`` whose lowest nonzero coefficient is that of ``s^l`` puts the
    factor ``s^l`` into ``det R(s)`` (likewise rows); a componentwise
    perturbation (:data:`COEFFICIENT_RTOL`) keeps the zero entries zero, so
    that root stays exactly at the origin (e.g. the rigid-body double pole
    of A-1 without aerodynamics). Returns the larger of the column and row
    counts.
    """
    nz = np.stack([system.R0 != 0, system.R1 != 0, system.R2 != 0])
    counts = []
    for axis in (1, 2):              # over rows (per column), over columns
        anyk = nz.any(axis=axis)     # (3, N): power k present in column/row
        low = np.where(anyk.any(axis=0), np.argmax(anyk, axis=0), 0)
        counts.append(int(low.sum()))
    return max(counts)


def _pencil_roots(system: _System, refine: bool = True, bounds: bool = False
                  ) -> tuple[np.ndarray, np.ndarray, int, np.ndarray | None]:
    """Finite eigenvalues of the linearization; refined, with bounds if asked.

    Complex eigenvalues of the real pencil come in exact conjugate pairs
    (LAPACK ``ggev``); only the one with positive imaginary part is refined
    and its partner set to the conjugate (``R(conj s) = conj R(s)``: the
    same backward error and bound).
    """
    N = system.R0.shape[0]
    Z, Id = np.zeros((N, N)), np.eye(N)
    A = np.block([[Z, Id], [-system.R0, -system.R1]])
    B = np.block([[Id, Z], [Z, system.R2]])
    ab = scipy.linalg.eig(A, B, right=False, homogeneous_eigvals=True)
    alpha, beta = ab[0], ab[1]
    finite = np.abs(beta) * INFINITE > np.abs(alpha)
    s = (alpha[finite] / beta[finite]).astype(complex)
    n_inf = int((~finite).sum())
    if not refine:
        return s, np.full(len(s), np.nan), n_inf, None
    absR = (np.abs(system.R0), np.abs(system.R1), np.abs(system.R2)) if bounds \
        else None
    partner = _conjugate_partners(s)
    refined, errs, bnd = s.copy(), np.empty(len(s)), np.full(len(s), np.nan)
    origin = np.zeros(len(s), dtype=bool)
    m0 = _structural_origin(system) if bounds else 0
    if m0:
        near = np.argsort(np.abs(s), kind="stable")[:m0]
        origin[near[np.abs(s[near]) <= ORIGIN_TOL]] = True
    for k, x in enumerate(s):
        j = partner[k]
        if j >= 0 and j != k and x.imag < 0:
            continue                     # the conjugate of a refined root
        y, e, sv = _refine(system, complex(x))
        bk = _first_order_bound(system, absR, y, sv) if bounds else np.nan
        if origin[k]:   # exact by structure: no perturbation of the data moves it
            y, bk = 0j, 0.0
        if x.imag == 0:
            y = complex(y.real, 0.0)     # real arithmetic: stays real
        refined[k], errs[k], bnd[k] = y, e, bk
        if j >= 0 and j != k:
            refined[j], errs[j], bnd[j] = y.conjugate(), e, bk
    return refined, errs, n_inf, (bnd if bounds else None)


def _pencil_zeros(system: _System, refine: bool = True
                  ) -> tuple[np.ndarray, np.ndarray, int]:
    """``(roots, backward errors, number infinite)`` of :func:`_pencil_roots`."""
    s, errs, n_inf, _ = _pencil_roots(system, refine)
    return s, errs, n_inf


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
        Newton refinement, backward errors, error bounds and snapping onto the
        axes (default); without, the bare pencil eigenvalues, ``nan``
        residuals and no bounds (intermediate points of a continuation).

    Returns
    -------
    Zeros
        ``residuals`` are ``sigma_min(R)/||R||`` of the equilibrated matrix,
        ``error_bounds`` absolute (1/s, module docstring); complex zeros are
        exact conjugate pairs, and zeros within their bound of the real or
        imaginary axis lie on it exactly (:func:`snap_zeros`).
    """
    m = as_model(model, form)
    system = rosenbrock(m, modes, gains)
    s, errs, _, bounds = _pencil_roots(system, refine, refine)
    z = s * system.omega_ref
    if refine:
        bounds = _widen(z, bounds * system.omega_ref)
        z = snap_zeros(z, bounds)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = m.n_modes if modes is None else len(modes)
    # the linearization has 2(n+2) eigenvalues; 2n+3 finite at full degree
    deficit = max(0, 2 * n + 3 - len(z))
    return Zeros(z[order], errs[order], "rosenbrock-pencil", deficit,
                 None if bounds is None else bounds[order])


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
        if lib is np:
            sensed = [float(lam_ig[i - 1]), SR * float(lam_rg[i - 1]) * w]
        else:  # no product rounded to a double on the high-precision path
            sensed = [lib.mpf(float(lam_ig[i - 1])),
                      lib.mpf(SR) * lib.mpf(float(lam_rg[i - 1])) * w]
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


def _sum_form_magnitude(values, lib=np, form=None):
    """``M(s)``, the rounding scale of the sum form ``F(s)``.

    First-order bound of ``|delta F(s)|`` per unit relative perturbation of
    every path coefficient:
    ``M = |r|_a |q|_a + sum_i |s|^2 |num_i|_a |sensed_i|_a / |d_i(s)|
    (1 + |d_i|_a / |d_i(s)|)``, ``|c|_a`` the polynomial with the absolute
    values of its coefficients at ``|s|`` (the division by ``d_i`` amplifies
    the error of ``d_i(s)`` by ``|d_i|_a/|d_i(s)|``).
    """
    rigid, rate, modes_, _ = _numerator_terms(values, lib, form)

    def pabs(c, a):
        v = 0
        for ck in reversed(c):
            v = v * a + abs(ck)
        return v

    def pval(c, s):
        v = 0
        for ck in reversed(c):
            v = v * s + ck
        return v

    def M(s):
        a = abs(s)
        total = pabs(rigid, a) * pabs(rate, a)
        for num, den, sensed in modes_:
            b = abs(pval(den, s))
            if b == 0:
                return lib.inf
            total = total + a * a * pabs(num, a) * pabs(sensed, a) / b * (
                1 + pabs(den, a) / b)
        return total

    return M


def _sum_form_bound(f, df, mag, rtol):
    """``BOUND_SAFETY (|F| + rtol M) / |F'|`` (dimensionless); ``inf`` if F' = 0."""
    if df == 0:
        return np.inf
    return float(BOUND_SAFETY * (abs(f) + rtol * mag) / abs(df))


def zeros_companion(values: Model) -> Zeros:
    """Zeros from the expanded numerator's companion matrix, refined on the sum form.

    The independent check of :func:`zeros`: the numerator is expanded in the
    dimensionless ``s = p/omega_ref``, its companion eigenvalues are polished
    by Newton on ``N(s)/prod d_i(s)`` evaluated path by path. ``residuals``
    are ``|F(s)|`` relative to the rigid-body term. The error bounds are the
    first-order ``BOUND_SAFETY (|F| + gamma M)/|F'|`` (``M``: the rounding
    scale of the sum form, ``gamma`` = :data:`COEFFICIENT_RTOL`), widened in
    clusters like :func:`zeros`, and the zeros are snapped like its
    (:func:`snap_zeros`).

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
    mag = _sum_form_magnitude(values)
    rigid, rate, _, _ = _numerator_terms(values, np)
    out, res, bnd = [], [], []
    for r in roots:
        s = _newton_sum_form(F, complex(r))
        f, df = F(s)
        scale = abs(np.polyval(rigid[::-1], s) * np.polyval(rate[::-1], s)) or 1.0
        out.append(s * w)
        res.append(abs(f) / scale)
        bnd.append(_sum_form_bound(f, df, mag(s), COEFFICIENT_RTOL) * w)
    z = np.array(out, dtype=complex)
    b = _widen(z, np.array(bnd, dtype=float))
    z = snap_zeros(z, b)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = as_model(values).n_modes
    return Zeros(z[order], np.array(res)[order], "companion+newton",
                 max(0, 2 * n + 3 - len(z)), b[order])


def zeros_mpmath(values: Model, dps: int = 50, form: str | None = None) -> Zeros:
    """Zeros at ``dps`` decimal digits: mpmath expansion and ``polyroots``.

    For badly conditioned vehicles (the ``--precision`` path). Each root is
    polished by Newton on the sum form at the same precision; ``residuals``
    are ``|F|`` relative to the rigid-body term. The error bounds are the
    first-order ``BOUND_SAFETY (|F| + 10^(1 - dps) M)/|F'|`` at ``dps`` digits
    (the inputs are exact floats, so the only data error is the working
    precision) plus the rounding of the result to complex doubles,
    ``eps |z|``; widened in clusters and the zeros snapped like
    :func:`zeros` (:func:`snap_zeros`).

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
        mag = _sum_form_magnitude(values, mpmath, form)
        rtol = mpmath.mpf(10) ** (1 - dps)
        out, res, bnd = [], [], []
        for r in roots:
            s = _newton_sum_form(F, mpmath.mpc(r))
            f, df = F(s)
            zc = complex(s * w)
            out.append(zc)
            res.append(float(abs(f)))
            bnd.append(_sum_form_bound(f, df, mag(s), rtol) * float(w)
                       + EPS * abs(zc))
    z = np.array(out, dtype=complex)
    b = _widen(z, np.array(bnd, dtype=float))
    z = snap_zeros(z, b)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = as_model(values, form).n_modes
    return Zeros(z[order], np.array(res)[order], f"mpmath-polyroots-{dps}",
                 max(0, 2 * n + 3 - len(z)), b[order])
