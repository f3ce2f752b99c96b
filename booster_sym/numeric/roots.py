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
  (below) by which zeros on the real and imaginary axes are snapped onto them.
  ``R`` is diagonal but for its last row and column, ``det R = prod_k d_k
  (e - sum_k r_k c_k/d_k)``: from :data:`ARROW_MIN` rows on, the Newton
  steps, the backward errors and the null vectors of the bounds use that
  structure (:class:`_Arrow`), ``O(N)`` per zero instead of dense
  factorizations (``O(N^3)``), and a model remembers its last refined
  results (:data:`MEMO_SIZE`);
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
  :data:`COEFFICIENT_RTOL` of its rounding scale (the compiled Fig. 2
  arithmetic, the scaling by ``omega_ref``, the evaluation at ``s``); this is
  the componentwise condition number of a polynomial eigenvalue (Tisseur
  2000) and dominates for well-converged zeros, where ``sigma_min`` is at
  rounding level. The rounding scale of an entry is its magnitude plus
  ``1/gamma`` times the error bound of the arithmetic that formed it
  (:func:`rosenbrock_scale`, a running error analysis with each operation's
  rounding found exactly): ``a_bar_i omega_i^2`` one ulp from 0 is formed by
  cancellation, and its error is ``eps omega_i^2``, not ``eps`` of itself;
  an entry that cancels exactly (binary data) has no error, and one that is
  exactly 0 for the vehicle's numbers scale 0. Near a multiple zero the
  first-order bound fails; there the cluster is bounded from the Taylor
  coefficients of the expanded numerator (:func:`_cluster_bounds`).
* :data:`BOUND_SAFETY` covers the second-order terms and ``u``, ``v``
  standing in for ``y``, ``x``.

Where the bound reaches :data:`CLUSTER` of the distance to the nearest other
zero the first-order picture fails (a near-multiple zero split by rounding):
the bound is widened to that distance. A zero at the origin that the sparsity
of ``R`` forces (a factor ``s^l`` of a column or row, e.g. the rigid-body
double pole of A-1 without aerodynamics) is exact: value 0, bound 0
(:func:`_structural_origin`). The bound is an estimate, not a proof;
``tests/numeric/test_root_bounds.py`` checks that it contains the error against
independent 60-digit routes on a few hundred random vehicles, with at least
a factor 2 to spare (typically a few hundred).

**Self-check.** For a whole vehicle :func:`zeros` also expands ``det R`` with
the rounding scale of each coefficient (:func:`_numerator_degree`): where
every coefficient vanishes to working precision, or the pencil has fewer
finite zeros than the degree the data resolve (zeros beyond
:data:`INFINITE` ``omega_ref``, at the corners of the numeric domain), the
vehicle goes to :func:`zeros_mpmath` with a named warning; where the
numerator vanishes there too, ``(RF)_b`` is identically zero and there is no
zero set (:attr:`Zeros.identically_zero`).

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

import dataclasses
import warnings
import weakref
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

import numpy as np
import scipy.linalg

from booster_sym.numeric.model import BoosterModel, Model, as_model, count_modes
from booster_sym.numeric.solve import rosenbrock_transfer

__all__ = ["Zeros", "zeros", "zeros_companion", "zeros_mpmath", "rosenbrock",
           "reference_frequency", "count_modes", "as_model", "Model",
           "matrix_polynomial_roots", "scaled_system", "snap_zeros",
           "rosenbrock_scale"]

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

ARROW_MIN = 24
"""Size of the Rosenbrock matrix (``n + 2`` for ``n`` modes) from which its
bordered-diagonal structure is used (:class:`_Arrow`): Newton steps, backward
errors and null vectors in ``O(N)`` instead of dense factorizations. Smaller
matrices are factorized densely, which is faster there (per zero about
``O(N^3)`` flops against tens of small array operations)."""

CLOSED_FORM_TOL = 1e-6
"""Largest ``||R v||/||R||_F`` (and ``||R^* u||``) at which the closed-form null
vectors of a bordered-diagonal ``R`` are taken as its null vectors
(:meth:`_Arrow.null_vectors`); at a computed zero it is near the rounding
level, of order 1 where the form does not apply."""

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
    identically_zero : bool
        The relating function vanishes identically (every ``p`` is a zero):
        there is no zero set; ``values`` and ``residuals`` are empty,
        ``infinite`` and ``error_bounds`` are ``None`` and :meth:`pairs` is
        ``None`` (``null`` in JSON).
    notes : tuple of str
        The warnings issued with the result (``"{field}: {text}"``, as
        :func:`booster_sym.numeric.fig2.warn_case`): a vehicle without a zero set,
        zeros taken from the mpmath route (:data:`MPMATH_DPS`).
    ill_conditioned : bool
        Some bound exceeds :data:`ILL_CONDITIONED` relative (property).
    relative_error_bounds : numpy.ndarray or None
        ``error_bounds / |values|`` (property).
    """

    values: np.ndarray
    residuals: np.ndarray
    method: str
    infinite: int | None = 0
    error_bounds: np.ndarray | None = None
    identically_zero: bool = False
    notes: tuple[str, ...] = ()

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

    def pairs(self) -> list[list[float]] | None:
        """``[[re, im], ...]`` for JSON.

        Returns
        -------
        list of list of float or None
            Real and imaginary part (rad/s) of each zero, in order; ``None``
            where there is no zero set (:attr:`identically_zero`).
        """
        if self.identically_zero:
            return None
        return [[float(z.real), float(z.imag)] for z in self.values]


def _sorted(z: np.ndarray) -> np.ndarray:
    z = np.asarray(z, dtype=complex)
    return z[np.lexsort((z.real, np.round(z.imag, 12)))]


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
    scale: np.ndarray | None = None
    """Shape ``(3, N, N)``: the rounding scale of each entry
    (:func:`rosenbrock_scale`), scaled like the entries; ``None``: the
    entries' own magnitudes."""

    def magnitudes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``|R0|, |R1|, |R2|`` for the componentwise bound: the rounding scale.

        Returns
        -------
        tuple of numpy.ndarray
            :attr:`scale` where it is known, else the entries' magnitudes.
        """
        if self.scale is None:
            return np.abs(self.R0), np.abs(self.R1), np.abs(self.R2)
        return self.scale[0], self.scale[1], self.scale[2]

    def at(self, s: complex) -> np.ndarray:
        return self.R0 + s * (self.R1 + s * self.R2)

    def derivative(self, s: complex) -> np.ndarray:
        return self.R1 + 2 * s * self.R2

    @cached_property
    def arrow(self) -> _Arrow | None:
        """The bordered-diagonal structure of ``R``, if it has it (:class:`_Arrow`).

        The Rosenbrock matrix of the simplified levels is diagonal but for
        its last row and column; the full A-1 matrices are not (``None``).
        Below :data:`ARROW_MIN` rows the dense route is faster: ``None``.
        """
        if self.R0.shape[0] < ARROW_MIN:
            return None
        return _Arrow.of(self)


@dataclass(frozen=True)
class _Arrow:
    """``R(s) = [[diag d(s), c(s)], [r(s)^T, e(s)]]``: coefficients, constant first.

    ``d``, ``c``, ``r`` have shape ``(3, N - 1)``, ``e`` shape ``(3,)``. Then
    ``det R = prod_k d_k (e - sum_k r_k c_k / d_k)``, so that the logarithmic
    derivative ``trace(R^-1 R')`` of Newton's method on ``det R`` costs
    ``O(N)`` (:meth:`log_derivative`) instead of a dense solve.
    """

    d: np.ndarray
    c: np.ndarray
    r: np.ndarray
    e: np.ndarray
    magnitude: tuple[np.ndarray, ...] = ()
    """The rounding scales of ``d, c, r, e`` (:meth:`_System.magnitudes`)."""

    @staticmethod
    def of(system: _System) -> _Arrow | None:
        """The structure of ``system``; ``None`` unless bordered diagonal."""
        R = np.stack([system.R0, system.R1, system.R2])
        N = R.shape[1]
        if N < 2:
            return None
        lead = R[:, :-1, :-1]
        k = np.arange(N - 1)
        off = lead.copy()
        off[:, k, k] = 0.0
        if np.any(off != 0):
            return None
        S = np.stack(system.magnitudes())
        return _Arrow(lead[:, k, k].copy(), R[:, :-1, -1].copy(),
                      R[:, -1, :-1].copy(), R[:, -1, -1].copy(),
                      (S[:, k, k].copy(), S[:, :-1, -1].copy(),
                       S[:, -1, :-1].copy(), S[:, -1, -1].copy()))

    def _at(self, s: complex) -> tuple[np.ndarray, np.ndarray, np.ndarray, complex]:
        """``d, c, r, e`` at ``s``."""
        def val(a):
            return a[0] + s * (a[1] + s * a[2])

        return val(self.d), val(self.c), val(self.r), complex(val(self.e))

    def _der(self, s: complex) -> tuple[np.ndarray, np.ndarray, np.ndarray, complex]:
        """``d', c', r', e'`` at ``s``."""
        def der(a):
            return a[1] + 2 * s * a[2]

        return der(self.d), der(self.c), der(self.r), complex(der(self.e))

    @staticmethod
    def _apply(parts, v: np.ndarray) -> np.ndarray:
        """``R v`` from the parts ``(d, c, r, e)`` of ``R``: ``O(N)``."""
        d, c, r, e = parts
        return np.concatenate([d * v[:-1] + c * v[-1], [r @ v[:-1] + e * v[-1]]])

    def _closed_form(self, s: complex
                     ) -> tuple[np.ndarray, np.ndarray, float] | None:
        """Unnormalized ``u~ = [-conj(r/d), 1]``, ``v~ = [-c/d, 1]`` and ``|phi|``.

        ``R v~ = phi e_N`` and ``u~^* R = phi e_N^T``. ``None`` where they are
        not both approximate null vectors: some ``d_k(s) = 0``, or
        ``|phi|/||v~||`` or ``|phi|/||u~||`` above :data:`CLOSED_FORM_TOL` of
        ``||R||_F`` (a zero at a pole that the mode's sensing or forcing
        cancels, ``r_k c_k = 0``: there the null vectors are ``e_k``, not these).
        """
        d, c, r, e = self._at(s)
        if np.any(d == 0):
            return None
        with np.errstate(over="ignore", invalid="ignore"):
            v = np.append(-c / d, 1.0)
            u = np.append(-np.conj(r / d), 1.0)
            phi = abs(complex(e + np.vdot(u[:-1], c)))   # e - sum r c/d
            nu, nv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
            scale = float(np.sqrt(np.vdot(d, d).real + np.vdot(c, c).real
                                  + np.vdot(r, r).real + abs(e) ** 2))
        if not (np.isfinite(phi) and np.isfinite(nu * nv) and scale > 0):
            return None
        if max(phi / nu, phi / nv) > CLOSED_FORM_TOL * scale:
            return None
        return u, v, phi

    def null_vectors(self, s: complex) -> tuple[np.ndarray, np.ndarray] | None:
        """Unit left and right null vectors of ``R(s)`` near a zero of ``phi``.

        In closed form (:meth:`_closed_form`): the approximate null vectors,
        first order in the distance to the zero; ``None`` where that form
        does not hold (the caller iterates densely there).
        """
        cf = self._closed_form(s)
        if cf is None:
            return None
        u, v, _ = cf
        return u / np.linalg.norm(u), v / np.linalg.norm(v)

    def rayleigh(self, s: complex) -> float | None:
        """``|u^* R(s) v|`` of the unit closed-form null vectors, ``O(N)``.

        ``|phi| / (||u~|| ||v~||)``: ``sigma_min(R(s))`` to first order near
        a simple zero (how Newton's result is compared with its start,
        :func:`_refine`); ``None`` where the closed form does not hold.
        """
        cf = self._closed_form(s)
        if cf is None:
            return None
        u, v, phi = cf
        return phi / float(np.linalg.norm(u) * np.linalg.norm(v))

    def norm2(self, s: complex, steps: int = 4) -> float:
        """A lower bound of ``||R(s)||_2`` (within a few per cent), ``O(N)``.

        The largest row and column 2-norm, then ``steps`` power iterations on
        ``R^* R`` from the largest column; every ``||R x||`` of a unit ``x``
        is a lower bound, so the backward error it divides is never
        understated.
        """
        d, c, r, e = parts = self._at(s)
        cols = np.append(np.abs(d) ** 2 + np.abs(r) ** 2,
                         np.vdot(c, c).real + abs(e) ** 2)
        rows = np.append(np.abs(d) ** 2 + np.abs(c) ** 2,
                         np.vdot(r, r).real + abs(e) ** 2)
        best = float(np.sqrt(max(cols.max(), rows.max())))
        x = np.zeros(len(cols), dtype=complex)
        x[int(np.argmax(cols))] = 1.0
        for _ in range(steps):
            y = self._apply(parts, x)
            ny = float(np.linalg.norm(y))
            if not (ny > 0 and np.isfinite(ny)):
                break
            best = max(best, ny)
            x = np.concatenate([np.conj(d) * y[:-1] + np.conj(r) * y[-1],
                                [np.vdot(c, y[:-1]) + np.conj(e) * y[-1]]])
            nx = float(np.linalg.norm(x))
            if not (nx > 0 and np.isfinite(nx)):
                break
            x = x / nx
        return best

    def bound_terms(self, s: complex, u: np.ndarray, v: np.ndarray
                    ) -> tuple[complex, complex, float]:
        """``(u^* R v, u^* R' v, |u|^T (|R0| + |s| |R1| + |s|^2 |R2|) |v|)``.

        ``|Rk|`` are the rounding scales (:attr:`magnitude`).
        """
        parts, dparts = self._at(s), self._der(s)
        Rv = self._apply(parts, v)
        dRv = self._apply(dparts, v)
        a = abs(s)
        au, av = np.abs(u), np.abs(v)
        md, mc, mr, me = self.magnitude or tuple(
            np.abs(x) for x in (self.d, self.c, self.r, self.e))
        comp = 0.0
        for k in range(3):
            w = a ** k
            comp += w * float(au[:-1] @ (md[k] * av[:-1])
                              + (au[:-1] @ mc[k]) * av[-1]
                              + au[-1] * (mr[k] @ av[:-1])
                              + au[-1] * me[k] * av[-1])
        return complex(np.vdot(u, Rv)), complex(np.vdot(u, dRv)), comp

    def log_derivative(self, s: complex) -> complex | None:
        """``d/ds log det R(s) = trace(R(s)^-1 R'(s))`` in ``O(N)``.

        ``sum_k d_k'/d_k + phi'/phi`` with ``phi = e - sum_k r_k c_k/d_k``;
        ``None`` where some ``d_k(s) = 0`` (the caller solves densely there),
        ``inf`` where ``phi(s) = 0`` (an exact zero).
        """
        d, c, r, e = self._at(s)
        if np.any(d == 0):
            return None
        dd, dc, dr, de = self._der(s)
        q = r * c / d
        phi = complex(e - q.sum())
        dphi = complex(de - ((dr * c + r * dc) / d - q * dd / d).sum())
        if phi == 0:
            return complex(np.inf)
        return complex((dd / d).sum()) + dphi / phi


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
        ``omega_ref`` (rad/s) and the rounding scale of its entries
        (:func:`rosenbrock_scale`).
    """
    m = as_model(model, form=form)
    return scaled_system(rosenbrock_raw(m, modes, gains), m.reference_frequency(),
                         rosenbrock_scale(m, modes, gains))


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
    return complex(rosenbrock_transfer(rosenbrock_raw(model, form=form), pv))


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
    m = as_model(model, form=form)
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


def _exact_error(exact: Fraction, v: float) -> float:
    """``|exact - v|`` as a float, rounded up a little (``inf``: ``v`` not finite)."""
    if not np.isfinite(v):
        return np.inf
    return float(abs(exact - Fraction(float(v)))) * (1 + 4 * EPS)


class _Rounding:
    """A float and a bound on its rounding error (running error analysis).

    ``v`` is computed as in floating point from the vehicle's numbers (taken
    as exact: they are the data); ``e`` bounds ``|v - exact|`` to first order:
    each operation adds the propagated errors of its operands and its own
    rounding error, found exactly (:class:`fractions.Fraction`), so that an
    operation that happens to be exact adds nothing. Where ``v`` is formed by
    cancellation (``a_bar_i omega_i^2 = omega_i^2 - T phi_gi lambda_gi/m``
    one ulp from 0) ``e`` is of the size of ``eps`` times the terms, not of
    the rounded result; where the data cancel exactly (``l_g m + l_n m_n =
    0`` in binary) it is 0. The generated Fig. 2 code is plain arithmetic
    (:mod:`booster_sym.numeric.compiled`), so it runs on these.
    """

    __slots__ = ("v", "e")

    def __init__(self, v: float, e: float = 0.0) -> None:
        self.v = np.float64(v)
        self.e = np.float64(e)

    @staticmethod
    def of(y: object) -> _Rounding:
        """``y`` itself, or a number (exact) as a ``_Rounding``."""
        return y if isinstance(y, _Rounding) else _Rounding(float(y))

    def _sum(self, y: _Rounding, sign: int) -> _Rounding:
        v = self.v + sign * y.v
        local = (_exact_error(Fraction(float(self.v)) + sign * Fraction(float(y.v)), v)
                 if np.isfinite(self.v) and np.isfinite(y.v) else np.inf)
        return _Rounding(v, self.e + y.e + local)

    def __add__(self, y: object) -> _Rounding:
        return self._sum(_Rounding.of(y), 1)

    __radd__ = __add__

    def __sub__(self, y: object) -> _Rounding:
        return self._sum(_Rounding.of(y), -1)

    def __rsub__(self, y: object) -> _Rounding:
        return _Rounding.of(y)._sum(self, -1)

    def __mul__(self, y: object) -> _Rounding:
        y = _Rounding.of(y)
        v = self.v * y.v
        local = (_exact_error(Fraction(float(self.v)) * Fraction(float(y.v)), v)
                 if np.isfinite(self.v) and np.isfinite(y.v) else np.inf)
        return _Rounding(v, np.abs(self.v) * y.e + np.abs(y.v) * self.e
                         + self.e * y.e + local)

    __rmul__ = __mul__

    def __truediv__(self, y: object) -> _Rounding:
        y = _Rounding.of(y)
        q = self.v / y.v
        b = np.abs(y.v)
        if not (b > y.e and np.isfinite(self.v) and np.isfinite(b)):
            return _Rounding(q, np.inf)
        local = _exact_error(Fraction(float(self.v)) / Fraction(float(y.v)), q)
        return _Rounding(q, (self.e + np.abs(q) * y.e) / (b - y.e) + local)

    def __rtruediv__(self, y: object) -> _Rounding:
        return _Rounding.of(y) / self

    def __pow__(self, k: object) -> _Rounding:
        k = int(k)
        if k < 0:
            return 1 / self ** (-k)
        out = _Rounding(1.0)
        for _ in range(k):
            out = out * self
        return out

    def __neg__(self) -> _Rounding:
        return _Rounding(-self.v, self.e)

    def __pos__(self) -> _Rounding:
        return self


def _rounding_error(x: object) -> float:
    """The error bound of a compiled output (0 for a constant)."""
    return float(x.e) if isinstance(x, _Rounding) else 0.0


_PATH_ERRORS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
"""Per model: the error bounds of its path coefficients (:func:`_path_errors`)."""


def _path_errors(m: BoosterModel) -> tuple[dict[str, float], list[dict[str, float]]]:
    """Error bounds of the rigid and per-mode path coefficients of one vehicle.

    The compiled Fig. 2 arithmetic run on :class:`_Rounding` numbers; once
    per model (its values never change).
    """
    from booster_sym.inputs.vehicle import mode_key
    from booster_sym.numeric.compiled import fig2

    known = _PATH_ERRORS.get(m)
    if known is not None:
        return known
    vals = m.values()
    compiled = fig2(m.form)
    with np.errstate(all="ignore"):
        booster = [_Rounding(vals[k]) for k in compiled.booster_arguments]
        out = dict(zip(compiled.rigid_outputs, compiled.rigid(*booster), strict=True))
        rigid = {k: _rounding_error(out[k])
                 for k in ("rigid_den0", "rigid_num0", "rigid_num1", "rigid_num2")}
        modes = []
        for i in range(1, m.n_modes + 1):
            args = [_Rounding(vals[mode_key(k, i)]) for k in compiled.mode_arguments]
            out = dict(zip(compiled.mode_outputs, compiled.mode(*booster, *args),
                           strict=True))
            modes.append({f"{a}{k}": _rounding_error(out[f"{a}{k}"])
                          for a in ("num", "den") for k in range(3)})
    _PATH_ERRORS[m] = (rigid, modes)
    return rigid, modes


def rosenbrock_scale(model: Model, modes: Sequence[int] | None = None,
                     gains: Mapping[int, float] | None = None,
                     form: str | None = None) -> np.ndarray:
    """The rounding scale of each entry of :func:`rosenbrock_raw`, shape (3, N, N).

    ``|R| + E/gamma``: the entry's magnitude (the rounding of the scaling by
    ``omega_ref`` and of the evaluation at ``s``) plus ``1/gamma`` times the
    error bound ``E`` of the compiled Fig. 2 arithmetic that formed it
    (:class:`_Rounding`), ``gamma`` = :data:`COEFFICIENT_RTOL`, so that the
    componentwise bound, which takes every entry as uncertain by ``gamma`` of
    this scale (module docstring), covers both. Some path coefficients are
    formed by cancellation (``a_bar_i omega_i^2`` where ``a_bar_i`` is near
    0, ``S_theta`` where ``l_g m + l_n m_n`` nearly cancels): their error is
    a fraction ``eps`` of the terms, not of the rounded result. The scale is
    0 only where the entry is exactly 0 for the vehicle's numbers (a
    structural zero, :func:`_structural_origin`); where ``E`` is not finite
    (an intermediate overflow) the magnitude alone.

    Parameters
    ----------
    model : BoosterModel or mapping
        One vehicle (simplified or approximate level), or its value dict.
    modes : sequence of int, optional
        Modes included (default all).
    gains : mapping of int to float, optional
        Multiplier of a mode's forcing, by mode number; default 1.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    numpy.ndarray
        Nonnegative, the pattern of :func:`rosenbrock_raw` (and the entries
        that round to 0 without being 0), in physical units.
    """
    m = as_model(model, form=form)
    R = rosenbrock_raw(m, modes, gains)
    A = np.abs(R)
    if m.batch:
        return A
    n = m.n_modes
    modes = list(range(1, n + 1)) if modes is None else list(modes)
    gains = gains or {}
    rigid, paths = _path_errors(m)
    E = np.zeros_like(R)
    out = len(modes) + 1
    E[2, 0, 0] = rigid["rigid_den0"]
    for k in range(3):
        E[k, 0, out] = rigid[f"rigid_num{k}"]
    for col, i in enumerate(modes, start=1):
        g = abs(float(gains.get(i, 1.0)))
        for k in range(3):
            E[k, col, col] = paths[i - 1][f"den{k}"]
            E[k, col, out] = g * paths[i - 1][f"num{k}"]
    with np.errstate(all="ignore"):
        S = A + E / COEFFICIENT_RTOL
    return np.where(np.isfinite(S), S, A)


def scaled_system(R: np.ndarray, omega_ref: float,
                  scale: np.ndarray | None = None) -> _System:
    """Make ``R[0] + R[1] p + R[2] p^2`` dimensionless and equilibrate it.

    ``p = omega_ref s``; then rows and columns are scaled by powers of two
    (an exact scaling) chosen by :func:`_equilibration`: the Curtis-Reid
    scaling of the entries' magnitudes, which depends on the data only
    through scale-free combinations, so that a change of the units (all
    lengths times ``L``: the bending coordinates' columns and the gyro row
    scale) gives the same scaled matrix.

    Parameters
    ----------
    R : array_like of shape (3, N, N)
        Coefficient matrices of ``p^0, p^1, p^2`` (constant first).
    omega_ref : float
        Frequency scale (rad/s).
    scale : array_like of shape (3, N, N), optional
        The rounding scale of each entry of ``R`` (:func:`rosenbrock_scale`),
        scaled alike; default the entries' magnitudes.

    Returns
    -------
    _System
        The scaled coefficients of ``s^0, s^1, s^2`` and ``omega_ref``; the
        determinant's roots in ``s`` times ``omega_ref`` are those in ``p``.
    """
    R = np.array(R, dtype=float)
    R[1] *= omega_ref
    R[2] *= omega_ref * omega_ref
    rows, cols = _equilibration(np.abs(R).max(axis=0))
    # 2^(x_i + y_j) in one exact step: a row's and a column's exponent may
    # each be out of the float range where their sum is not
    exponents = (rows[:, None] + cols[None, :]).astype(np.int64)[None]
    R = np.ldexp(R, exponents)
    S = None
    if scale is not None:
        S = np.array(scale, dtype=float)
        S[1] *= omega_ref
        S[2] *= omega_ref * omega_ref
        S = np.maximum(np.ldexp(S, exponents), np.abs(R))
        S = np.where(np.isfinite(S), S, np.abs(R))
    return _System(R[0], R[1], R[2], omega_ref, S)


NEGLIGIBLE = 100.0
"""An entry that the Curtis-Reid scaling leaves more than ``2^NEGLIGIBLE``
below 1 is a negligible coupling (a slope of 1e-300 beside ones of order 1):
it is left out of the least squares, which would otherwise pull its row and
column up by hundreds of binades (:func:`_equilibration`)."""


def _curtis_reid(a: np.ndarray, nz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Real exponents minimizing ``sum_(nz) (a_ij + x_i + y_j)^2``.

    The solution is unique up to ``(x + t, y - t)`` on each connected part of
    the pattern (rows and columns linked by nonzeros); the first column of
    each part is pinned at ``y_j = 0``, so that data shifted by integers
    (a change of units by powers of two) gives exponents shifted by
    integers. Normal equations with ``x`` eliminated: a symmetric solve in
    the free ``y``.
    """
    N = a.shape[0]
    S = nz.astype(float)
    a = np.where(nz, a, 0.0)
    rows = S.sum(axis=1)
    dr = np.where(rows > 0, rows, 1.0)
    br, bc = -a.sum(axis=1), -a.sum(axis=0)
    K = np.diag(S.sum(axis=0)) - S.T @ (S / dr[:, None])
    rhs = bc - S.T @ (br / dr)
    free = np.flatnonzero(~_pinned_columns(nz))
    y = np.zeros(N)
    if len(free):
        y[free] = np.linalg.solve(K[np.ix_(free, free)], rhs[free])
    return (br - S @ y) / dr, y


def _pinned_columns(nz: np.ndarray) -> np.ndarray:
    """The first column of each connected part of the bipartite pattern ``nz``.

    Rows and columns are linked by the nonzeros; a part is grown from its
    first column by alternating steps (columns -> their rows -> their
    columns), a few for the bordered-diagonal and dense patterns here.
    """
    N = nz.shape[0]
    left = np.ones(N, dtype=bool)
    pinned = np.zeros(N, dtype=bool)
    while left.any():
        j = int(np.argmax(left))
        pinned[j] = True
        cols = np.zeros(N, dtype=bool)
        cols[j] = True
        while True:
            grown = nz[nz[:, cols].any(axis=1)].any(axis=0) | cols
            if np.array_equal(grown, cols):
                break
            cols = grown
        left &= ~cols
    return pinned


MAX_BINADES = 300.0
"""A Curtis-Reid scaling that would leave an entry more than ``2^MAX_BINADES``
from 1 (data at the ends of the float range, such as every field 1e-300) is
not used: the max-norm scaling of rows, then columns, which never moves an
entry above 1, is (:func:`_equilibration`)."""

ROUNDING_OFFSET = 0.1
"""The exponents are rounded up from ``k + 0.5 - ROUNDING_OFFSET`` on
(:func:`_to_integers`), not from ``k + 0.5``: exact halves are common (an entry
split evenly between its row and column), and the solve's rounding would
decide them either way."""


SPREAD = 16.0
"""A kept entry that the Curtis-Reid scaling leaves more than ``2^SPREAD``
below 1 is tried as a negligible coupling on a cycle of the pattern
(:func:`_drop_on_cycles`)."""

MAX_TRIALS = 8
"""At most this many entries are tried by :func:`_drop_on_cycles`."""


def _drop_on_cycles(a: np.ndarray, keep: np.ndarray, x: np.ndarray, y: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Negligible couplings on a cycle of the pattern, left out of the scaling.

    On a cycle of the nonzero pattern the least squares cannot bring every
    entry to 1: their product is fixed, and its defect is shared out over the
    cycle. A coupling of ``1e-100`` on a cycle of six entries (a mode sensed
    at ``lambda_rg = 1e-100``: the gyro row, the rigid and modal columns)
    ends up ``2^-55`` below 1 and drags the other five ``2^55`` away from 1,
    so that the pencil loses the rigid-body pair ``+-j omega_z0`` to
    infinity; :data:`NEGLIGIBLE` alone never drops it. Each entry left more
    than ``2^SPREAD`` below 1 (the lowest first, at most :data:`MAX_TRIALS`)
    is therefore tried: it is negligible, and stays out, if the scaling
    solved without it leaves it more than ``2^NEGLIGIBLE`` below 1; else it
    is kept and the trials end. The test depends only on the cycle products,
    so that the dropped set is unit-free like the scaling.

    Parameters
    ----------
    a : numpy.ndarray
        ``log2`` of the magnitudes (0 where there is no entry).
    keep : numpy.ndarray of bool
        The entries in the least squares so far.
    x, y : numpy.ndarray
        Their Curtis-Reid solution (:func:`_curtis_reid`).

    Returns
    -------
    tuple of numpy.ndarray
        ``(x, y, keep)`` with the negligible entries left out.
    """
    for _ in range(MAX_TRIALS):
        res = np.where(keep, a + x[:, None] + y[None, :], np.inf)
        k = np.unravel_index(int(np.argmin(res)), res.shape)
        if not res[k] < -SPREAD:
            break
        trial = keep.copy()
        trial[k] = False
        xt, yt = _curtis_reid(a, trial)
        if not a[k] + xt[k[0]] + yt[k[1]] < -NEGLIGIBLE:
            break
        keep, x, y = trial, xt, yt
    return x, y, keep


def _to_integers(x: np.ndarray) -> np.ndarray:
    """Exponents rounded to integers, away from the ties at ``k + 0.5``."""
    return np.floor(x + 0.5 + ROUNDING_OFFSET)


def _equilibration(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integer exponents ``(x, y)`` of the row and column scaling ``2^x_i 2^y_j``.

    Curtis and Reid (1972): minimize ``sum (log2 M_ij + x_i + y_j)^2`` over the
    nonzero magnitudes ``M_ij``, so that every scaled nonzero is as near 1 as
    a diagonal scaling allows (the geometric mean of each row and column is
    1). The optimum of ``D_r M D_c`` is that of ``M`` shifted by ``-log2 D_r``,
    ``-log2 D_c``: the scaled matrix does not depend on diagonal changes of
    units, unlike a max-norm scaling of the rows and then of the columns,
    which depends on which entry is largest in each row. Solved through the
    normal equations (:func:`_curtis_reid`); entries the scaling leaves
    :data:`NEGLIGIBLE` binades below 1 are dropped and the scaling solved
    again (at most twice; the dropped set is itself unit-free). Exponents are
    rounded to integers (:func:`_to_integers`). Falls back to the max-norm
    scaling of rows, then columns, where the magnitudes are not finite, the
    solve fails or the scaling would move an entry :data:`MAX_BINADES` away
    from 1.
    """
    N = M.shape[0]
    nz = M > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.where(nz, np.log2(np.where(nz, M, 1.0)), 0.0)
    if np.all(np.isfinite(a)) and nz.any():
        keep = nz
        try:
            for _ in range(3):
                x, y = _curtis_reid(a, keep)
                low = keep & (a + x[:, None] + y[None, :] < -NEGLIGIBLE)
                if not low.any():
                    break
                keep = keep & ~low
            x, y, keep = _drop_on_cycles(a, keep, x, y)
            x, y = _to_integers(x), _to_integers(y)
            scaled = np.where(nz, a + x[:, None] + y[None, :], 0.0)
            if np.all(np.isfinite(scaled)) and np.abs(scaled).max() <= MAX_BINADES:
                return x, y
        except np.linalg.LinAlgError:
            pass
    rows = np.zeros(N)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for axis in (1, 0):
            mags = (M * (2.0 ** rows)[:, None]).max(axis=axis)
            mags[~(mags > 0) | ~np.isfinite(mags)] = 1.0
            if axis == 0:
                return rows, -np.round(np.log2(mags))
            rows = -np.round(np.log2(mags))
    raise AssertionError("unreachable")  # pragma: no cover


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
    / |u^* R'(x) v|`` with ``R = R(x)``, ``sv`` its singular values (largest
    first; only ``sv[-1] = sigma_min`` is used) and ``u``, ``v`` its null
    vectors: in closed form where ``R`` is bordered diagonal
    (:meth:`_Arrow.null_vectors`, every term in ``O(N)``), otherwise by
    inverse iteration (:func:`_null_vectors`).
    """
    arrow = system.arrow
    uv = arrow.null_vectors(x) if arrow is not None else None
    if uv is not None:            # bordered diagonal: O(N), closed-form u, v
        uRv, uDv, comp = arrow.bound_terms(x, *uv)
        d, uRv = abs(uDv), abs(uRv)
    else:
        R = system.at(x)
        u, v = _null_vectors(R)
        d = abs(np.vdot(u, system.derivative(x) @ v))
        a = abs(x)
        au, av = np.abs(u), np.abs(v)
        comp = float(au @ (absR[0] @ av) + a * (au @ (absR[1] @ av))
                     + a * a * (au @ (absR[2] @ av)))
        uRv = abs(np.vdot(u, R @ v))
    num = max(float(sv[-1]), uRv) + COEFFICIENT_RTOL * comp
    if not d > 0:
        return np.inf
    return BOUND_SAFETY * num / float(d)


def _svdvals(R: np.ndarray) -> np.ndarray:
    """Singular values of ``R``, largest first (``nan`` if ``R`` is not finite)."""
    if not np.all(np.isfinite(R)):
        return np.full(R.shape[0], np.nan)
    return np.linalg.svd(R, compute_uv=False)


def _dense_log_derivative(system: _System, s: complex) -> complex:
    """``trace(R(s)^-1 R'(s))`` by a dense solve (``nan`` if ``R`` is singular)."""
    try:
        X = np.linalg.solve(system.at(s), system.derivative(s))
    except np.linalg.LinAlgError:
        return complex(np.nan)
    return complex(np.trace(X))


def _refine(system: _System, s: complex, steps: int = 8
            ) -> tuple[complex, float, np.ndarray]:
    """Newton on det R(s): s <- s - 1/trace(R^-1 R').

    The trace is ``d/ds log det R``: from the bordered-diagonal structure in
    ``O(N)`` where ``R`` has it (:meth:`_Arrow.log_derivative`), otherwise by
    a dense LU solve. Newton's result replaces the start only if its backward
    error is not larger (:func:`_backward`). Returns ``(s, backward error,
    [sigma_max, ..., sigma_min] of R(s))``.
    """
    arrow = system.arrow
    # Newton steps are taken while they shrink (quadratic convergence); the
    # backward error decides between the start and the last point only
    start, best, last = s, s, np.inf
    for _ in range(steps):
        tr = arrow.log_derivative(best) if arrow is not None else None
        if tr is None:
            tr = _dense_log_derivative(system, best)
        if tr == 0 or not np.isfinite(tr):
            break
        step = abs(1.0 / tr)
        if not step < last:
            break
        best, last = best - 1.0 / tr, step
        if step <= 1e-16 * max(abs(best), 1e-300):
            break
    err0, sv0 = _backward(system, start)
    if best == start:
        return start, err0, sv0
    err, sv = _backward(system, best)
    return (best, err, sv) if err <= err0 else (start, err0, sv0)


def _backward(system: _System, x: complex) -> tuple[float, np.ndarray]:
    """Relative backward error ``sigma_min/sigma_max`` of ``R(x)``, and the sigmas.

    From an SVD; where ``R`` is bordered diagonal and its closed-form null
    vectors hold (:meth:`_Arrow.rayleigh`), from the ``O(N)`` first-order
    ``sigma_min = |u^* R v|`` over the lower bound :meth:`_Arrow.norm2` of
    ``sigma_max`` instead (the same to rounding at a computed zero: both are
    of the order of the machine epsilon there). The second value is then the
    pair ``[sigma_max, sigma_min]``.
    """
    arrow = system.arrow
    ray = arrow.rayleigh(x) if arrow is not None else None
    if ray is not None:
        smax = arrow.norm2(x)
        sv = np.array([smax, ray])
    else:
        sv = _svdvals(system.at(x))
    if not np.isfinite(sv[0]):
        return np.inf, sv
    return (float(sv[-1] / sv[0]) if sv[0] > 0 else 0.0), sv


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
    of A-1 without aerodynamics). An entry is structurally zero only where
    its rounding scale is zero too (:meth:`_System.magnitudes`): ``l_g m +
    l_n m_n`` that rounds to 0 from terms that do not cancel exactly is an
    uncertain entry, not a zero one. Returns the larger of the column and
    row counts.
    """
    nz = np.stack(system.magnitudes()) != 0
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
    absR = system.magnitudes() if bounds else None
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
        ``residuals`` are ``sigma_min(R)/||R||`` of the equilibrated matrix
        (from :data:`ARROW_MIN` rows on, their ``O(N)`` first-order estimate,
        :func:`_backward`), ``error_bounds`` absolute (1/s, module docstring);
        the arrays are the caller's own (a model's refined results are
        remembered, :data:`MEMO_SIZE`, and copied out); complex zeros are
        exact conjugate pairs, and zeros within their bound of the real or
        imaginary axis lie on it exactly (:func:`snap_zeros`). For the whole
        vehicle (``modes``, ``gains`` not given) where the float route cannot
        resolve the zeros, those of :func:`zeros_mpmath` (method
        ``"mpmath-polyroots-<dps>"``), or no zero set where ``(RF)_b``
        vanishes identically (:attr:`Zeros.identically_zero`), each with a
        :class:`~booster_sym.numeric.fig2.ModelWarning` (:func:`_handed_over`).
    """
    m = as_model(model, form=form)
    if not refine or m is not model or MEMO_SIZE <= 0:
        return _zeros(m, modes, gains, refine)
    key = (None if modes is None else tuple(modes),
           tuple(sorted((gains or {}).items())))
    memo = _MEMO.get(m)
    if memo is not None and key in memo:
        return _copy(memo[key])
    out = _zeros(m, modes, gains, refine)
    memo = _MEMO.setdefault(m, {})
    if len(memo) >= MEMO_SIZE:
        memo.pop(next(iter(memo)))
    memo[key] = out
    return _copy(out)


MEMO_SIZE = 4
"""Refined results of :func:`zeros` remembered per :class:`BoosterModel` (a
model's values never change; the successive locus asks twice for each step's
end point)."""

_MEMO: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _copy(z: Zeros) -> Zeros:
    """``z`` with its own arrays (a remembered result is never shared)."""
    return dataclasses.replace(
        z, values=z.values.copy(), residuals=z.residuals.copy(),
        error_bounds=None if z.error_bounds is None else z.error_bounds.copy())


MPMATH_DPS = 30
"""Decimal digits of the mpmath route where :func:`zeros` hands a vehicle over
to it (:func:`_numerator_degree`)."""

VANISHES = 4.0
"""A coefficient of the numerator is zero to working precision where it is
below ``VANISHES N gamma`` times its rounding scale (``N`` the size of the
Rosenbrock matrix, ``gamma`` = :data:`COEFFICIENT_RTOL`; each coefficient is
a sum of products of ``N`` entries, each uncertain by ``gamma``)."""


def _numerator_coefficients(system: _System
                            ) -> tuple[np.ndarray, np.ndarray] | None:
    """``det R(s)`` expanded (constant first), and each coefficient's rounding scale.

    ``R`` bordered diagonal (:class:`_Arrow`): ``det R = e prod_k d_k -
    sum_k r_k c_k prod_(j != k) d_j``, accumulated mode by mode (``P <- P
    d_k``, ``A <- A d_k + r_k c_k P``: ``O(N^2)``) in the equilibrated,
    dimensionless ``s``; the scale is the same sum of products on the
    rounding scales of the entries (:meth:`_System.magnitudes`) with every
    sign positive. Both are renormalized by one power of two per step (an
    exact common factor: the roots and the ratio of a coefficient to its
    scale do not change).

    Returns
    -------
    tuple of numpy.ndarray or None
        ``(coefficients, scales)``; ``None`` where ``R`` is not bordered
        diagonal or the expansion leaves the float range.
    """
    arrow = _Arrow.of(system)
    if arrow is None:
        return None
    md, mc, mr, me = arrow.magnitude
    P, A = np.ones(1), np.zeros(1)
    SP, SA = np.ones(1), np.zeros(1)
    with np.errstate(all="ignore"):
        for k in range(arrow.d.shape[1]):
            rc = np.convolve(arrow.r[:, k], arrow.c[:, k])
            src = np.convolve(mr[:, k], mc[:, k])
            A = _padded_sum(np.convolve(A, arrow.d[:, k]), np.convolve(P, rc))
            SA = _padded_sum(np.convolve(SA, md[:, k]), np.convolve(SP, src))
            P = np.convolve(P, arrow.d[:, k])
            SP = np.convolve(SP, md[:, k])
            top = max(float(SP.max(initial=0.0)), float(SA.max(initial=0.0)))
            if not (np.isfinite(top) and top > 0):
                return None
            shift = -np.frexp(top)[1]
            P, A, SP, SA = (np.ldexp(x, shift) for x in (P, A, SP, SA))
        c = _padded_sum(np.convolve(P, arrow.e), -A)
        sc = _padded_sum(np.convolve(SP, me), SA)
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(sc))):
        return None
    return c, sc


CLUSTER_RADIUS = 1e-3
"""Roots within this of a root (relative, at least absolute in the
dimensionless ``s``) form its cluster (:func:`_cluster_bounds`), as in
:func:`zeros_mpmath`."""


def _taylor(c: np.ndarray, x: complex | float, K: int) -> list:
    """``N^(j)(x)/j!``, ``j = 0 .. K``, of ``sum_i c_i s^i`` (synthetic division)."""
    a, out = list(c[::-1]), []
    for _ in range(K + 1):
        q, acc = [], 0.0 * x
        for y in a:
            acc = acc * x + y
            q.append(acc)
        out.append(q[-1] if q else 0.0 * x)
        a = q[:-1]
    return out


def _cluster_bounds(system: _System, s: np.ndarray, bounds: np.ndarray
                    ) -> np.ndarray:
    """First-order bounds that fail in a cluster, replaced by the cluster's radius.

    Near a multiple zero (two near-vanishing coefficients at once, such as
    ``S_theta`` and ``a_bar_i`` both rounding to about 0, or identical
    modes) the first-order bound of the module docstring is not an upper
    bound: a perturbation ``delta`` of the data moves a ``K``-fold zero by
    ``delta^(1/K)``, and the pencil may put such zeros at the origin with a
    bound of 1e-20 where the reference has them at 1e-16. Where a bound is
    at least :data:`CLUSTER` of the distance to the nearest other root (or
    not finite), the ``K`` roots within :data:`CLUSTER_RADIUS` of it are
    bounded together from the Taylor coefficients ``t_j`` of the expanded
    numerator (:func:`_numerator_coefficients`) at their centre ``x``: the
    perturbed ``sum_j t_j h^j`` keeps ``K`` roots in ``|h| < rho`` where
    ``|t_K| rho^K`` beats the lower terms, each widened by its rounding
    scale (the Taylor coefficients of the scale polynomial at ``|x|``, times
    ``VANISHES N gamma``), as :func:`zeros_mpmath` does. A root's bound
    becomes ``|s - x| + BOUND_SAFETY rho`` where that is larger.

    Parameters
    ----------
    system : _System
        The equilibrated Rosenbrock matrix.
    s : numpy.ndarray
        The roots (dimensionless).
    bounds : numpy.ndarray
        Their first-order bounds (dimensionless).

    Returns
    -------
    numpy.ndarray
        The bounds, widened in clusters.
    """
    s = np.asarray(s, dtype=complex)
    b = np.array(bounds, dtype=float)
    if len(s) < 2:
        return b
    d = np.abs(s[:, None] - s[None, :])
    np.fill_diagonal(d, np.inf)
    wide = ~(b < CLUSTER * d.min(axis=1))
    if not wide.any():
        return b
    expanded = _numerator_coefficients(system)
    if expanded is None:
        return b
    c, sc = expanded
    tol = VANISHES * system.R0.shape[0] * COEFFICIENT_RTOL
    with np.errstate(all="ignore"):
        for k in np.flatnonzero(wide):
            members = np.abs(s - s[k]) <= CLUSTER_RADIUS * max(abs(s[k]), 1.0)
            K = int(members.sum())
            if K < 2:
                continue
            x = complex(s[members].mean())
            t = _taylor(c.astype(complex), x, K)
            T = _taylor(sc, abs(x), K)
            lead = abs(t[K]) - tol * T[K]
            if not lead > 0:
                continue
            rho = max(((abs(t[j]) + tol * T[j]) / lead) ** (1.0 / (K - j))
                      for j in range(K))
            new = abs(s[k] - x) + BOUND_SAFETY * float(rho)
            if np.isfinite(new):
                b[k] = max(b[k], new) if np.isfinite(b[k]) else new
    return b


def _padded_sum(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a + b`` of two coefficient arrays (constant first) of any lengths."""
    out = np.zeros(max(len(a), len(b)))
    out[:len(a)] += a
    out[:len(b)] += b
    return out


def _numerator_degree(system: _System) -> int | None:
    """Degree of ``det R(s)`` as far as the data resolve it; ``-1``: none.

    The highest coefficient of :func:`_numerator_coefficients` that does not
    vanish against its rounding scale (:data:`VANISHES`): the number of
    finite zeros the data give. ``-1`` where every coefficient vanishes
    (the relating function is zero to working precision); ``None`` where it
    cannot be told (no expansion).
    """
    expanded = _numerator_coefficients(system)
    if expanded is None:
        return None
    c, sc = expanded
    tol = VANISHES * system.R0.shape[0] * COEFFICIENT_RTOL
    resolved = np.flatnonzero(np.abs(c) > tol * sc)
    return int(resolved[-1]) if len(resolved) else -1


def _zeros(m: BoosterModel, modes: Sequence[int] | None,
           gains: Mapping[int, float] | None, refine: bool) -> Zeros:
    """:func:`zeros` of a model, not remembered.

    For the whole vehicle (all modes, unit gains, refined) the float route
    checks itself against the degree of the numerator that the data resolve
    (:func:`_numerator_degree`): where every coefficient vanishes to
    working precision, or where the pencil finds fewer finite zeros than the
    degree says (zeros beyond :data:`INFINITE` times ``omega_ref``, lost to
    the linearization's scaling), the vehicle is handed over to
    :func:`zeros_mpmath` at :data:`MPMATH_DPS` digits, with a note
    (:func:`_handed_over`).
    """
    # the rounding scale only where the bounds are computed
    system = rosenbrock(m, modes, gains) if refine else scaled_system(
        rosenbrock_raw(m, modes, gains), m.reference_frequency())
    s, errs, _, bounds = _pencil_roots(system, refine, refine)
    z = s * system.omega_ref
    if refine:
        bounds = _cluster_bounds(system, s, bounds)
        bounds = _widen(z, bounds * system.omega_ref)
        snapped = snap_zeros(z, bounds)
        # the bound holds the unsnapped zero; the snapped one is that far more
        bounds = bounds + np.abs(snapped - z)
        z = snapped
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    n = m.n_modes if modes is None else len(modes)
    # the linearization has 2(n+2) eigenvalues; 2n+3 finite at full degree
    deficit = max(0, 2 * n + 3 - len(z))
    if refine and modes is None and not gains and not m.batch:
        degree = _numerator_degree(system)
    out = Zeros(z[order], errs[order], "rosenbrock-pencil", deficit,
                None if bounds is None else bounds[order])
    if refine and modes is None and not gains and not m.batch:
        degree = _numerator_degree(system)
        if degree is not None and (degree < 0 or len(z) < degree):
            return _handed_over(m, degree, out)
    return out


def _handed_over(m: BoosterModel, degree: int, pencil: Zeros) -> Zeros:
    """The zeros of ``m`` from :func:`zeros_mpmath`, where the float route fails.

    ``degree < 0``: the numerator vanishes to float precision. If it
    vanishes at :data:`MPMATH_DPS` digits too, ``(RF)_b`` is identically
    zero (``S_theta = I_E = 0`` and no mode both forced and sensed): no zero
    set (:attr:`Zeros.identically_zero`), a
    :class:`~booster_sym.numeric.fig2.ModelWarning` on ``l_n`` (code
    ``no-rigid-response``). Otherwise the ``pencil`` resolved fewer than
    ``degree`` finite zeros: the mpmath zeros, a ``ModelWarning`` on
    ``modes`` (code ``zeros-by-mpmath``); should mpmath fail too, the
    pencil's zeros, with a ``ModelWarning`` that some are missing (code
    ``zeros-missing``).

    Parameters
    ----------
    m : BoosterModel
        One vehicle.
    degree : int
        :func:`_numerator_degree` of its Rosenbrock matrix.
    pencil : Zeros
        The float route's answer.

    Returns
    -------
    Zeros
        With the warning in :attr:`Zeros.notes`.
    """
    from booster_sym.numeric.fig2 import warn_case

    notes: list[str] = []
    found = len(pencil.values)
    try:
        out = zeros_mpmath(m, MPMATH_DPS)
    except ArithmeticError as exc:
        if "vanishes identically" not in str(exc):
            warn_case(notes, "modes", "zeros-missing",
                      f"the float64 route resolves {found} of the "
                      f"{max(degree, 0)} finite zeros and mpmath failed "
                      f"({exc}): zeros missing", stacklevel=5)
            return dataclasses.replace(pencil, notes=tuple(notes))
        warn_case(notes, "l_n", "no-rigid-response",
                  "(RF)_b[delta; delta_c''] vanishes identically (S_theta = 0 "
                  "and I_E = 0, no mode both forced and sensed): every p is a "
                  "zero, there is no zero set (zeros null)", stacklevel=5)
        return Zeros(np.zeros(0, dtype=complex), np.zeros(0), "rosenbrock-pencil",
                     None, None, True, tuple(notes))
    what = ("the numerator vanishes to float64 precision" if degree < 0 else
            f"the float64 route resolves {found} of the {degree} finite zeros")
    warn_case(notes, "modes", "zeros-by-mpmath",
              f"{what}: the zeros are taken from mpmath at {MPMATH_DPS} digits "
              f"({out.method})", stacklevel=5)
    return dataclasses.replace(out, notes=tuple(notes))


def _numerator_terms(model, lib, form=None):
    """Polynomials (constant first, dimensionless s = p/omega_ref) of N's paths."""
    m = as_model(model, form=form)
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

    For badly conditioned vehicles (the ``--precision`` path). The numerator is
    built from the Fig. 2 path polynomials as the compiled model gives them,
    without normalizing them (no division by ``S_theta``, ``a_bar_i
    omega_i**2`` or ``I_E``), so that every legal vehicle has its zeros, as on
    the float route, the degenerate ones (``a_bar_i = 0``, ``S_theta = 0``,
    ``l_i = 0``, ``I_E = 0``, a mode not sensed) included: in ``s = p/w``,

    ``N(s) = R(s) (1 + SR w s) prod_i D_i(s)
    - w^2 c s^2 sum_i n_i(s) sensed_i(s) prod_(k != i) D_k(s)``,

    ``R/(c p^2)`` = theta_bar/delta and ``n_i/D_i`` = q_i/delta
    (:meth:`BoosterModel.path_coefficients`, ``c`` the constant denominator of
    the rigid path). A coefficient of the expanded ``N`` vanishes where it is
    within ``10^(5 - dps)`` of the same sum of products on absolute values (its
    rounding scale): vanishing leading coefficients are zeros at infinity,
    vanishing low-order ones zeros at the origin (exact, bound 0, where they
    are exactly 0, as the float route's structural zeros; otherwise bounded by
    what their rounding allows). The other roots, of ``mpmath.polyroots``, are
    polished by Newton on this
    product form (evaluated factor by factor, no expansion and no division, so
    that a root shared with a ``D_i``, such as the pair of a mode that is not
    sensed, stays where it is). ``residuals`` are ``|N(s)|/M(s)``, ``M`` the
    same product form on the absolute values of the coefficients at ``|s|``.
    The error bounds are the first-order ``BOUND_SAFETY (|N| + 10^(1 - dps)
    M)/|N'|`` at ``dps`` digits (the inputs are exact floats, so the only data
    error is the working precision) plus the rounding of the result to complex
    doubles, ``eps |z|``; widened in clusters and the zeros snapped like
    :func:`zeros` (:func:`snap_zeros`).

    Parameters
    ----------
    values : BoosterModel or mapping
        One vehicle (simplified or approximate level), or its value dict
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
    ValueError
        For a batch of vehicles.
    ArithmeticError
        If ``mpmath.polyroots`` does not converge, or the numerator vanishes
        identically (``(RF)_b`` = 0: every ``p`` is a zero).
    """
    import mpmath

    from booster_sym.inputs.vehicle import mode_key
    from booster_sym.numeric.compiled import fig2

    model = as_model(values, form=form)
    if model.batch:
        raise ValueError("zeros_mpmath() is for one vehicle, not a batch")
    n = model.n_modes
    vals = model.values()
    compiled = fig2(model.form)

    class Quiet:
        """An mpmath number whose division by zero is nan, not an exception.

        The compiled Fig. 2 code also computes the parameters (``S_q_i``,
        ``omega_z_sq_i``, ``omega_z0_sq``) by dividing by ``a_bar_i``, ``l_i``,
        ``I_E``; the path coefficients used here never divide by them.
        """

        __slots__ = ("x",)

        def __init__(self, x):
            self.x = x

        def __add__(self, y):
            return Quiet(self.x + value(y))

        __radd__ = __add__

        def __sub__(self, y):
            return Quiet(self.x - value(y))

        def __rsub__(self, y):
            return Quiet(value(y) - self.x)

        def __mul__(self, y):
            return Quiet(self.x * value(y))

        __rmul__ = __mul__

        def __truediv__(self, y):
            d = value(y)
            return Quiet(mpmath.nan if d == 0 else self.x / d)

        def __rtruediv__(self, y):
            return Quiet(mpmath.nan if self.x == 0 else value(y) / self.x)

        def __pow__(self, k):
            k = value(k)
            return Quiet(mpmath.nan if self.x == 0 and k < 0 else self.x ** k)

        def __neg__(self):
            return Quiet(-self.x)

        def __pos__(self):
            return self

    def value(y):
        return y.x if isinstance(y, Quiet) else y

    def outputs(names, results) -> dict:
        return {k: mpmath.mpf(value(x)) for k, x in zip(names, results, strict=True)}

    def ev(c, s):
        """Value and derivative of the polynomial ``c`` (constant first) at s."""
        v = dv = mpmath.mpf(0)
        for ck in reversed(c):
            dv = dv * s + v
            v = v * s + ck
        return v, dv

    def ev_abs(c, a):
        v = mpmath.mpf(0)
        for ck in reversed(c):
            v = v * a + abs(ck)
        return v

    with mpmath.workdps(dps):
        booster = [Quiet(mpmath.mpf(vals[k])) for k in compiled.booster_arguments]
        rigid = outputs(compiled.rigid_outputs, compiled.rigid(*booster))
        paths = []
        for i in range(1, n + 1):
            args = [Quiet(mpmath.mpf(vals[mode_key(k, i)]))
                    for k in compiled.mode_arguments]
            paths.append(outputs(compiled.mode_outputs, compiled.mode(*booster, *args)))
        used = [rigid[f"rigid_num{k}"] for k in range(3)] + [rigid["rigid_den0"]]
        used += [p[f"{a}{k}"] for p in paths for a in ("num", "den") for k in range(3)]
        if not all(mpmath.isfinite(x) for x in used):
            raise ArithmeticError("a Fig. 2 path coefficient is not finite")
        w = mpmath.mpf(model.reference_frequency())
        SR = mpmath.mpf(vals["SR_rd"])

        def scaled(c):
            return [ck * w**k for k, ck in enumerate(c)]

        R = scaled([rigid[f"rigid_num{k}"] for k in range(3)])
        rate = [mpmath.mpf(1), SR * w]
        D = [scaled([p[f"den{k}"] for k in range(3)]) for p in paths]
        G = w * w * rigid["rigid_den0"]
        num = [[G * x for x in scaled([p[f"num{k}"] for k in range(3)])]
               for p in paths]
        sensed = [[mpmath.mpf(vals[mode_key("lambda_ig", i)]),
                   SR * mpmath.mpf(vals[mode_key("lambda_rg", i)]) * w]
                  for i in range(1, n + 1)]
        U = [_polymul(a, b) for a, b in zip(num, sensed, strict=True)]

        def expand(sign, R, rate, D, U):
            """``R rate prod D + sign s^2 sum_i U_i prod_(k != i) D_k``."""
            total = _polymul(R, rate)
            for d in D:
                total = _polymul(total, d)
            for i, u in enumerate(U):
                term = _polymul([0, 0, 1], u)
                for k, d in enumerate(D):
                    if k != i:
                        term = _polymul(term, d)
                total = _polyadd(total, [sign * x for x in term])
            return [mpmath.mpf(x) for x in total]

        def absolute(c):
            return [abs(x) for x in c]

        # the expanded numerator, for polyroots, and the same sum of products
        # on absolute values: the scale of each coefficient's rounding
        coeffs = expanded = expand(-1, R, rate, D, U)
        scale = expand(1, absolute(R), absolute(rate), [absolute(d) for d in D],
                       [_polymul(absolute(a), absolute(b))
                        for a, b in zip(num, sensed, strict=True)])
        tol = mpmath.mpf(10) ** (5 - dps)  # vanishes to working precision
        small = [abs(c) <= tol * a for c, a in zip(coeffs, scale, strict=True)]
        if all(small):
            raise ArithmeticError("the numerator of (RF)_b vanishes identically "
                                  "(S_theta = 0, I_E = 0 and no mode sensed): "
                                  "every p is a zero")
        top = max(k for k, x in enumerate(small) if not x)
        origin = min(k for k, x in enumerate(small) if not x)
        # zeros at the origin: exact where the low coefficients are exactly 0,
        # otherwise within what their rounding allows
        lead = abs(coeffs[origin])
        origin_bound = max((float((tol * scale[j] / lead) ** (mpmath.mpf(1) / (
            origin - j)) * w) for j in range(origin) if coeffs[j] != 0),
            default=0.0)
        big = max(abs(c) for c in coeffs[origin:top + 1])
        coeffs = [c / big for c in coeffs[origin:top + 1]]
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

        def F(s):
            """``N(s)`` and ``N'(s)`` factor by factor (prefix/suffix products)."""
            r, dr = ev(R, s)
            q, dq = ev(rate, s)
            ds = [ev(d, s) for d in D]
            pre = [(mpmath.mpf(1), mpmath.mpf(0))]
            for d, dd in ds:
                a, da = pre[-1]
                pre.append((a * d, da * d + a * dd))
            suf = [(mpmath.mpf(1), mpmath.mpf(0))]
            for d, dd in reversed(ds):
                a, da = suf[-1]
                suf.append((a * d, da * d + a * dd))
            suf.reverse()
            P, dP = pre[-1]
            f, df = r * q * P, (dr * q + r * dq) * P + r * q * dP
            for i, u in enumerate(U):
                (a, da), (b, db) = pre[i], suf[i + 1]
                e, de = a * b, da * b + a * db
                g, dg = ev(u, s)
                f -= s * s * g * e
                df -= 2 * s * g * e + s * s * (dg * e + g * de)
            return f, df

        def M(s):
            a = abs(s)
            dabs = [ev_abs(d, a) for d in D]
            total = ev_abs(R, a) * ev_abs(rate, a)
            for x in dabs:
                total *= x
            for i in range(n):
                term = a * a * ev_abs(num[i], a) * ev_abs(sensed[i], a)
                for k, x in enumerate(dabs):
                    if k != i:
                        term *= x
                total += term
            return total

        def taylor(s, K):
            """``N^(j)(s)/j!`` for ``j = 0 .. K`` (repeated synthetic division)."""
            a, out = list(reversed(expanded)), []
            for _ in range(K + 1):
                q, acc = [], mpmath.mpf(0)
                for x in a:
                    acc = acc * s + x
                    q.append(acc)
                out.append(q[-1] if q else mpmath.mpf(0))
                a = q[:-1]
            return out

        def bound(s, f, df, eps, K):
            """Radius holding the root's cluster of ``K`` roots.

            ``K = 1``: the first-order ``BOUND_SAFETY (|N| + eps)/|N'|``;
            otherwise the perturbed ``sum_j t_j h^j`` keeps ``K`` roots in
            ``|h| < rho`` where ``|t_K| rho^K`` beats the lower terms (their
            size is the cluster's spread).
            """
            if K == 1:
                return _sum_form_bound(f, df, eps, 1)
            t = taylor(s, K)
            t[0], t[1] = f, df
            lead = abs(t[K])
            if lead == 0:
                return np.inf
            lower = [abs(t[0]) + eps] + [abs(x) for x in t[1:K]]
            return float(BOUND_SAFETY * max(
                (x / lead) ** (mpmath.mpf(1) / (K - j)) for j, x in enumerate(lower)))

        rtol = mpmath.mpf(10) ** (1 - dps)
        polished = [_newton_sum_form(F, mpmath.mpc(r)) for r in roots]
        out, res, bnd = [0j] * origin, [0.0] * origin, [origin_bound] * origin
        for s in polished:
            f, df = F(s)
            mag = M(s)
            # a cluster (a multiple zero split by rounding, e.g. identical
            # modes): the roots within 1e-3 of it, bounded together
            radius = mpmath.mpf("1e-3") * max(abs(s), 1)
            K = sum(1 for x in polished if abs(x - s) <= radius)
            zc = complex(s * w)
            out.append(zc)
            res.append(float(abs(f) / mag) if mag else 0.0)
            bnd.append(bound(s, f, df, rtol * mag, K) * float(w) + EPS * abs(zc))
    z = np.array(out, dtype=complex)
    b = _widen(z, np.array(bnd, dtype=float))
    z = snap_zeros(z, b)
    order = np.lexsort((z.real, np.round(z.imag, 12)))
    return Zeros(z[order], np.array(res, dtype=float)[order], f"mpmath-polyroots-{dps}",
                 max(0, 2 * n + 3 - len(z)), b[order])
