"""Zeros of ``(RF)_b[delta; delta_c'']`` for many vehicles at once.

:func:`booster_sym.numeric.roots.zeros` solves one vehicle through the Rosenbrock
pencil, about a millisecond per vehicle. :func:`batched_zeros` solves N
vehicles with the same number of modes ``n`` from their *structured* data
(:func:`structured_arrays`, i.e. ``roots._numerator_terms``, or
``BoosterModel.structured_arrays``), in the dimensionless ``s = p/w``::

    F(s) = r(s) (1 + c s) - s^2 sum_i num_i(s) sensed_i(s) / d_i(s),
    N(s) = F(s) prod_i d_i(s),                   deg N = 2n + 3 generically.

Algorithm (compiled with numba once, cached on disk; ``prange`` over chunks
of vehicles; in a chunk :data:`LANES` vehicles are iterated at once, one per
SIMD lane, so that the compiler vectorizes every loop over the lanes):

1. **Seeds from the physics**: two per mode at the roots of ``d_i`` (the
   bending poles; the zeros sit near them when the mode is weakly coupled),
   ``-1/c`` (rate gyro) and the two roots of ``r`` (the tail-wags-dog pair,
   ``+-j/sqrt(r2)`` when ``r2 > 0``, a real pair when ``r2 < 0``). Each seed
   is moved off its pole by a small rotation (:data:`SEED_RADIUS`, a
   different angle per seed), so that the seeds are distinct and not
   conjugate-symmetric (a symmetric start could never turn two real
   approximations into a complex pair).
2. **Aberth-Ehrlich iteration** (Gauss-Seidel over the roots, all lanes in
   step) with the logarithmic derivative from the structure, O(n) per
   evaluation, never from expanded coefficients (which span hundreds of
   decades at large n)::

       N'/N(s) = F'/F(s) + sum_i d_i'(s)/d_i(s),

   the correction formed as ``N/N' = F / (F' + F sum_i d_i'/d_i)``, finite at
   an exact zero and at a zero that cancels a pole. For speed the iteration
   evaluates ``F`` in partial fractions, ``F = T(s) - sum_i (l0_i + l1_i s) /
   d_i(s)`` with the cubic ``T`` (the quotients of ``s^2 num_i sensed_i`` by
   ``d_i``, summed, :func:`_fractions`): half the work of the direct sum form.
   A root freezes once its correction is below :data:`STEP_TOL` relative; a
   lane whose roots are all frozen hands its vehicle on and takes the next
   one at the start of the next sweep, so that every vehicle is iterated
   exactly as it would be alone (its row does not depend on the batch).
3. **Checks and conjugate symmetry**: roots not closer than :data:`DUP_TOL`,
   none beyond :data:`BIG`; the polynomial is real, so each complex root is
   paired with the root nearest its conjugate, the two averaged and made
   exact conjugates, and an unpaired root with ``|Im s| <= REAL_TOL |s|`` is
   real and gets an imaginary part of exactly 0.
4. **Polish**: Newton on ``N`` with the *direct* sum form (the product
   ``s^2 num_i sensed_i`` divided by ``d_i`` mode by mode), at most
   :data:`POLISH_STEPS` steps, stopping once a step is below
   :data:`POLISH_TOL` relative, for the real roots and one root of each pair
   (the other is set to its exact conjugate; a real root stays real, the
   arithmetic being real there). The accuracy is that of the direct form.
5. Residual and condition number per zero (below), then the row is sorted
   like :func:`booster_sym.numeric.roots.zeros` and multiplied by ``w``.

A row goes to the **fallback** (the Rosenbrock pencil of
:mod:`booster_sym.numeric.roots`
built from the same arrays, :func:`_structured_rosenbrock`, solved by
``roots._pencil_zeros``: ``scipy.linalg.eig`` plus Newton refinement on
``det R``, one vehicle at a time) when any of these holds, in this order
(:attr:`BatchZeros.status`, :data:`STATUS_NAMES`): a degree deficit (the
leading coefficient of ``N``, divided by ``prod d2_i``, is below
:data:`LEAD_TOL` relative to the terms that make it up, e.g. ``SR_rd = 0``;
or some ``d_i`` is not quadratic); the iteration did not converge in
:data:`MAX_ITER` sweeps; a non-finite iterate; a root beyond :data:`BIG` (near
infinity, where the pencil decides finite or infinite like
``roots.zeros``); two roots closer than :data:`DUP_TOL` relative (a repeated
root, or two approximations on one root); roots that are not
conjugate-symmetric; a residual above :data:`RES_TOL`.

**Residual and condition number.** With ``B(s)`` the first-order bound of
``|delta N(s)| / |prod_k d_k(s)|`` when every coefficient of ``r``,
``1 + c s``, ``num_i``, ``sensed_i`` and ``d_i`` is perturbed by at most its
own magnitude (``|.|_abs``: a polynomial evaluated with the absolute values
of its coefficients at ``|s|``; ``rho_k = |d_k|_abs(s) / |d_k(s)|``;
``g_i = s^2 num_i sensed_i / d_i``)::

    B(s) = |r|_abs |1 + c s| + |r| |1 + c s|_abs + |r (1 + c s)| sum_k rho_k
           + sum_i |s|^2 (|num_i|_abs |sensed_i| + |num_i| |sensed_i|_abs) / |d_i|
           + sum_i |g_i| sum_(k != i) rho_k,

    residual(s)  = |F(s)| / B(s),
    condition(s) = B(s) / (|s| |F'(s) + F(s) sum_k d_k'(s)/d_k(s)|),

all in factored form (no coefficient of ``N`` is expanded). ``residual`` is
the relative componentwise backward error of the zero in the structured data
(about the machine epsilon for a zero computed to full accuracy, of order 1
far from any zero), ``condition`` the relative condition number, so that
``|error| / |s| <~ condition * residual``. A zero exactly on a pole that it
cancels (``num_i sensed_i = 0``, or two identical modes) is evaluated
``2**-50`` relative off it.

The tolerances below are compile-time constants of the kernels (numba reads
them when it compiles; editing them in this file invalidates the cache).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numba
import numpy as np

from booster_sym.numeric import roots as _roots

__all__ = ["BatchZeros", "batched_zeros", "structured_arrays"]

STEP_TOL = 1e-8
"""Aberth stopping rule: relative correction below this. Convergence is cubic,
so the error after that step is far below it; the Newton polish that follows
takes it to rounding level."""
MAX_ITER = 80
"""Aberth sweeps before a row is declared not converged."""
RES_TOL = 1e-12
"""Largest residual (see the module docstring) accepted from the fast path."""
DUP_TOL = 1e-8
"""Roots closer than this, relative, send the row to the fallback."""
LEAD_TOL = 1e-7
"""Relative size of the leading coefficient of N below which the row has a
degree deficit (zeros at or near infinity) and goes to the fallback."""
BIG = 1e5
"""Dimensionless roots ``|s|`` beyond this go to the fallback (the pencil
counts ``|s| > 1e7`` as infinite, :data:`booster_sym.numeric.roots.INFINITE`)."""
REAL_TOL = 1e-10
"""An unpaired root with ``|Im s| <= REAL_TOL |s|`` is real (snapped)."""
PAIR_TOL = 1e-8
"""A root and the conjugate of another closer than this (relative) form a pair."""

SEED_RADIUS = 1e-2
"""Relative size of the perturbation that moves each seed off its pole."""
POLISH_STEPS = 2
"""Newton steps of the polish, at most (per root)."""
POLISH_TOL = 1e-14
"""The polish of a root stops once its Newton step is below this, relative."""
(_OK, _DEFICIT, _NOCONV, _NONFINITE, _DUPLICATE, _RESIDUAL, _ASYMMETRIC,
 _LARGE) = range(8)
_STATUS_NAMES = ("ok", "degree deficit", "not converged", "non-finite",
                 "near-duplicate roots", "residual", "not conjugate-symmetric",
                 "root near infinity")

LANES = 32
"""Vehicles solved together, one per SIMD lane (the compiler vectorizes the
loops over lanes; shorter loops are left scalar)."""
_NUDGE = 1.0 + 2.0**-50
_JIT = {"cache": True, "error_model": "numpy", "fastmath": False, "nogil": True}


@dataclass(frozen=True)
class BatchZeros:
    """Finite zeros of many vehicles.

    Attributes
    ----------
    values : numpy.ndarray
        Complex, shape ``(N, 2n + 3)``: the zeros in ``p`` (not ``s``), each
        row sorted like :func:`booster_sym.numeric.roots.zeros` (``np.lexsort((z.real,
        np.round(z.imag, 12)))``), rows with fewer finite zeros padded at the
        end with ``nan + nanj``.
    residuals : numpy.ndarray
        Float, shape ``(N, 2n + 3)``: relative componentwise backward error of
        each zero (module docstring), ``nan`` in the padding.
    infinite : numpy.ndarray
        Int, shape ``(N,)``: zeros at infinity per row (``2n + 3`` minus the
        number of finite zeros).
    fallback : numpy.ndarray
        Bool, shape ``(N,)``: rows solved by the Rosenbrock-pencil fallback.
    status : numpy.ndarray
        Int8, shape ``(N,)``: why the fast path was left (0 if it was not;
        :data:`STATUS_NAMES` maps the codes to words).
    iterations : numpy.ndarray
        Int32, shape ``(N,)``: Aberth sweeps used by the fast path (0 for a
        degree deficit, which skips it).
    conditions : numpy.ndarray
        Float, shape ``(N, 2n + 3)``: relative condition number of each zero
        under relative perturbations of the structured coefficients (module
        docstring); the forward error is about ``conditions * residuals``.
        ``nan`` in the padding.
    """

    values: np.ndarray
    residuals: np.ndarray
    infinite: np.ndarray
    fallback: np.ndarray
    status: np.ndarray
    iterations: np.ndarray
    conditions: np.ndarray


STATUS_NAMES = dict(enumerate(_STATUS_NAMES))
"""Meaning of :attr:`BatchZeros.status`."""


# --------------------------------------------------------------------------
# structured data
# --------------------------------------------------------------------------
def structured_arrays(values_list: Sequence[Mapping[str, float]]
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                 np.ndarray, np.ndarray]:
    """The arrays :func:`batched_zeros` takes, from ``Vehicle.values()`` dicts.

    Parameters
    ----------
    values_list : sequence of mapping
        Value dicts of N vehicles, all with the same number of modes ``n``.

    Returns
    -------
    rigid, rate, num, den, sensed, w : numpy.ndarray
        Shapes ``(N, 3)``, ``(N, 2)``, ``(N, n, 3)``, ``(N, n, 3)``,
        ``(N, n, 2)``, ``(N,)``: per vehicle the output of
        ``roots._numerator_terms(values, numpy)`` (dimensionless polynomials,
        constant first) and the reference frequency ``w``.

    Raises
    ------
    ValueError
        If the vehicles do not all have the same number of modes.
    """
    counts = {_roots.count_modes(v) for v in values_list}
    if len(counts) > 1:
        raise ValueError(f"vehicles with different numbers of modes: {sorted(counts)}")
    n = counts.pop() if counts else 0
    N = len(values_list)
    rigid, rate = np.empty((N, 3)), np.empty((N, 2))
    num, den, sensed = np.empty((N, n, 3)), np.empty((N, n, 3)), np.empty((N, n, 2))
    w = np.empty(N)
    for v, values in enumerate(values_list):
        r, q, modes_, w[v] = _roots._numerator_terms(values, np)
        rigid[v], rate[v] = r, q
        for i, (a, b, e) in enumerate(modes_):
            num[v, i], den[v, i], sensed[v, i] = a, b, e
    return rigid, rate, num, den, sensed, w


def _check(rigid, rate, num, den, sensed, w):
    arrs = [np.ascontiguousarray(x, dtype=np.float64)
            for x in (rigid, rate, num, den, sensed, w)]
    rigid, rate, num, den, sensed, w = arrs
    N = rigid.shape[0] if rigid.ndim == 2 else -1
    n = num.shape[1] if num.ndim == 3 else -1
    want = {"rigid": (N, 3), "rate": (N, 2), "num": (N, n, 3), "den": (N, n, 3),
            "sensed": (N, n, 2), "w": (N,)}
    for (name, shape), x in zip(want.items(), arrs, strict=True):
        if N < 0 or n < 0 or x.shape != shape:
            raise ValueError(f"{name}: shape {x.shape}, expected {shape} "
                             "(rigid (N, 3), rate (N, 2), num/den (N, n, 3), "
                             "sensed (N, n, 2), w (N,))")
        if not np.isfinite(x).all():
            bad = np.flatnonzero(~np.isfinite(x.reshape(N, -1)).all(axis=1))
            raise ValueError(f"{name}: not finite in rows {bad[:10].tolist()}")
    if (w <= 0).any():
        raise ValueError("w: the reference frequency must be positive")
    return arrs


# --------------------------------------------------------------------------
# compiled kernels
# --------------------------------------------------------------------------
@numba.njit(**_JIT)
def _inv(z):
    """1/z without the branches of complex division (no over/underflow here)."""
    x, y = z.real, z.imag
    d = x * x + y * y
    return complex(x / d, -y / d)


@numba.njit(**_JIT)
def _abs2(z):
    return z.real * z.real + z.imag * z.imag


@numba.njit(**_JIT)
def _eval_at(s, rigid, rate, num, den, sensed):
    """``F(s)``, ``F'(s)`` and ``sum_i d_i'(s)/d_i(s)`` from the sum form.

    Written out in real arithmetic (the coefficients are real): per mode
    ``g = s^2 a e / b`` and ``g' = (s (2 a e + s (a e)')) / b - g b'/b`` with
    ``a = num_i``, ``e = sensed_i``, ``b = d_i``.
    """
    x, y = s.real, s.imag
    x2, y2 = x * x - y * y, 2.0 * x * y            # s^2
    r_re = rigid[0] + rigid[1] * x + rigid[2] * x2
    r_im = rigid[1] * y + rigid[2] * y2
    dr_re = rigid[1] + 2.0 * rigid[2] * x
    dr_im = 2.0 * rigid[2] * y
    c = rate[1]
    q_re, q_im = rate[0] + c * x, c * y
    f_re = r_re * q_re - r_im * q_im
    f_im = r_re * q_im + r_im * q_re
    df_re = dr_re * q_re - dr_im * q_im + c * r_re
    df_im = dr_re * q_im + dr_im * q_re + c * r_im
    sd_re = 0.0
    sd_im = 0.0
    for i in range(num.shape[0]):
        n0, n1, n2 = num[i, 0], num[i, 1], num[i, 2]
        d0, d1, d2 = den[i, 0], den[i, 1], den[i, 2]
        e0, e1 = sensed[i, 0], sensed[i, 1]
        a_re, a_im = n0 + n1 * x + n2 * x2, n1 * y + n2 * y2
        da_re, da_im = n1 + 2.0 * n2 * x, 2.0 * n2 * y
        e_re, e_im = e0 + e1 * x, e1 * y
        b_re, b_im = d0 + d1 * x + d2 * x2, d1 * y + d2 * y2
        db_re, db_im = d1 + 2.0 * d2 * x, 2.0 * d2 * y
        # h = a e, dh = a' e + a e'
        h_re = a_re * e_re - a_im * e_im
        h_im = a_re * e_im + a_im * e_re
        dh_re = da_re * e_re - da_im * e_im + e1 * a_re
        dh_im = da_re * e_im + da_im * e_re + e1 * a_im
        # u = s^2 h, du = s (2 h + s dh)
        u_re = x2 * h_re - y2 * h_im
        u_im = x2 * h_im + y2 * h_re
        v_re = 2.0 * h_re + x * dh_re - y * dh_im
        v_im = 2.0 * h_im + x * dh_im + y * dh_re
        du_re = x * v_re - y * v_im
        du_im = x * v_im + y * v_re
        # 1/b
        inv = 1.0 / (b_re * b_re + b_im * b_im)
        ib_re, ib_im = b_re * inv, -b_im * inv
        g_re = u_re * ib_re - u_im * ib_im
        g_im = u_re * ib_im + u_im * ib_re
        t_re = db_re * ib_re - db_im * ib_im
        t_im = db_re * ib_im + db_im * ib_re
        dg_re = du_re * ib_re - du_im * ib_im - (g_re * t_re - g_im * t_im)
        dg_im = du_re * ib_im + du_im * ib_re - (g_re * t_im + g_im * t_re)
        f_re -= g_re
        f_im -= g_im
        df_re -= dg_re
        df_im -= dg_im
        sd_re += t_re
        sd_im += t_im
    return complex(f_re, f_im), complex(df_re, df_im), complex(sd_re, sd_im)


@numba.njit(**_JIT)
def _finite(z):
    return np.isfinite(z.real) and np.isfinite(z.imag)


@numba.njit(**_JIT)
def _eval(s, rigid, rate, num, den, sensed):
    """:func:`_eval_at`, moved off an exact pole.

    If ``d_i(s) == 0`` in floating point, ``s`` is, to the last bit, a zero
    that cancels that pole; it is then evaluated ``2**-50`` relative off it.
    """
    f, df, sd = _eval_at(s, rigid, rate, num, den, sensed)
    if _finite(f) and _finite(df) and _finite(sd):
        return f, df, sd
    return _eval_at(s * _NUDGE, rigid, rate, num, den, sensed)


@numba.njit(**_JIT)
def _quality(s, rigid, rate, num, den, sensed):
    """(residual, condition number) of a zero ``s`` (module docstring).

    ``B(s)`` is the first-order bound of ``|delta N(s)| / |prod d_k(s)|`` for
    relative perturbations of size 1 of every coefficient of ``r``, ``1 + c s``,
    ``num_i``, ``sensed_i`` and ``d_i``; ``residual = |F(s)| / B(s)`` and
    ``condition = B(s) / (|s| |F'(s) + F(s) sum_k d_k'/d_k|)`` (the
    denominator is ``|s N'(s)| / |prod d_k(s)|``).
    """
    f, df, sd = _eval_at(s, rigid, rate, num, den, sensed)
    if not (_finite(f) and _finite(df) and _finite(sd)):
        s = s * _NUDGE           # exactly on a cancelled pole, see _eval
        f, df, sd = _eval_at(s, rigid, rate, num, den, sensed)
    x, y = s.real, s.imag
    A = np.sqrt(x * x + y * y)
    r = rigid[0] + s * (rigid[1] + s * rigid[2])
    q = rate[0] + rate[1] * s
    rabs = abs(rigid[0]) + A * (abs(rigid[1]) + A * abs(rigid[2]))
    qabs = abs(rate[0]) + A * abs(rate[1])
    rq = np.sqrt(_abs2(r * q))
    bound = rabs * np.sqrt(_abs2(q)) + np.sqrt(_abs2(r)) * qabs
    sum_rho = 0.0
    sum_g = 0.0
    sum_g_rho = 0.0
    s2 = s * s
    for i in range(num.shape[0]):
        b = den[i, 0] + s * (den[i, 1] + s * den[i, 2])
        bb = np.sqrt(_abs2(b))
        dabs = abs(den[i, 0]) + A * (abs(den[i, 1]) + A * abs(den[i, 2]))
        rho = dabs / bb
        a = num[i, 0] + s * (num[i, 1] + s * num[i, 2])
        e = sensed[i, 0] + sensed[i, 1] * s
        aabs = abs(num[i, 0]) + A * (abs(num[i, 1]) + A * abs(num[i, 2]))
        eabs = abs(sensed[i, 0]) + A * abs(sensed[i, 1])
        g = np.sqrt(_abs2(s2 * a * e)) / bb
        bound += A * A * (aabs * np.sqrt(_abs2(e)) + np.sqrt(_abs2(a)) * eabs) / bb
        sum_rho += rho
        sum_g += g
        sum_g_rho += g * rho
    bound += rq * sum_rho + sum_g * sum_rho - sum_g_rho
    res = np.sqrt(_abs2(f)) / bound
    dN = A * np.sqrt(_abs2(df + f * sd))
    cond = bound / dN if dN > 0.0 else np.inf
    return res, cond


@numba.njit(**_JIT)
def _newton_ratio(s, rigid, rate, num, den, sensed):
    """``N(s)/N'(s)`` (0 at an exact zero)."""
    f, df, sd = _eval(s, rigid, rate, num, den, sensed)
    if f == 0:
        return 0j
    return f * _inv(df + f * sd)


@numba.njit(**_JIT)
def _fractions(rigid, rate, num, den, sensed, poly, frac):
    """The partial-fraction form of F used by the iteration (not by the polish).

    ``s^2 num_i sensed_i = Q_i d_i + (l0_i + l1_i s)`` (division by the
    quadratic ``d_i``), so ``F(s) = T(s) - sum_i (l0_i + l1_i s)/d_i(s)`` with
    the cubic ``T = r (1 + c s) - sum_i Q_i``; one evaluation costs about half
    of the direct sum form. ``poly`` gets ``T`` (4 coefficients), ``frac[i]``
    ``(d0, d1, d2, l0, l1)``. Requires ``d2 != 0``.
    """
    poly[0] = rigid[0] * rate[0]
    poly[1] = rigid[0] * rate[1] + rigid[1] * rate[0]
    poly[2] = rigid[1] * rate[1] + rigid[2] * rate[0]
    poly[3] = rigid[2] * rate[1]
    for i in range(num.shape[0]):
        n0, n1, n2 = num[i, 0], num[i, 1], num[i, 2]
        e0, e1 = sensed[i, 0], sensed[i, 1]
        d0, d1, d2 = den[i, 0], den[i, 1], den[i, 2]
        c0, c1, c2, c3 = n0 * e0, n0 * e1 + n1 * e0, n1 * e1 + n2 * e0, n2 * e1
        q3 = c3 / d2                      # u = c0 s^2 + c1 s^3 + c2 s^4 + c3 s^5
        q2 = (c2 - q3 * d1) / d2
        q1 = (c1 - q3 * d0 - q2 * d1) / d2
        q0 = (c0 - q2 * d0 - q1 * d1) / d2
        poly[0] -= q0
        poly[1] -= q1
        poly[2] -= q2
        poly[3] -= q3
        frac[i, 0], frac[i, 1], frac[i, 2] = d0, d1, d2
        frac[i, 3] = -q0 * d0
        frac[i, 4] = -q1 * d0 - q0 * d1


@numba.njit(**_JIT)
def _quad_roots(c0, c1, c2):
    """Roots of ``c0 + c1 s + c2 s^2`` (``c2 != 0``), stable formula."""
    disc = c1 * c1 - 4.0 * c0 * c2
    if disc < 0.0:
        re = -c1 / (2.0 * c2)
        im = np.sqrt(-disc) / (2.0 * abs(c2))
        return complex(re, im), complex(re, -im)
    t = -0.5 * (c1 + np.copysign(np.sqrt(disc), c1))
    if t == 0.0:
        return 0j, 0j
    return complex(t / c2, 0.0), complex(c0 / t, 0.0)


@numba.njit(**_JIT)
def _lead_ratio(rigid, rate, num, den, sensed):
    """|leading coefficient of N| / its term magnitude (divided by prod d2)."""
    lead = rigid[2] * rate[1]
    mag = abs(lead)
    for i in range(num.shape[0]):
        if den[i, 2] == 0.0:
            return 0.0
        t = num[i, 2] * sensed[i, 1] / den[i, 2]
        lead -= t
        mag += abs(t)
    if mag == 0.0:
        return 0.0
    return abs(lead) / mag


def _rotations(m: int) -> np.ndarray:
    """Seed perturbations ``1 + SEED_RADIUS exp(i theta_k)``, golden-angle theta."""
    theta = 0.7 + 2.399963229728653 * np.arange(m)
    return 1.0 + SEED_RADIUS * np.exp(1j * theta)


@numba.njit(**_JIT)
def _seeds(z, rot, rigid, rate, den):
    """Physical seeds (poles of the modes, rate gyro, tail-wags-dog), perturbed."""
    k = 0
    for i in range(den.shape[0]):
        z[k], z[k + 1] = _quad_roots(den[i, 0], den[i, 1], den[i, 2])
        k += 2
    z[k] = complex(-rate[0] / rate[1], 0.0)
    if rigid[2] != 0.0:
        z[k + 1], z[k + 2] = _quad_roots(rigid[0], rigid[1], rigid[2])
    else:
        z[k + 1], z[k + 2] = 1j, -1j
    for j in range(z.shape[0]):
        zj = z[j] if z[j] != 0 else 1.0 + 0j
        z[j] = zj * rot[j]


@numba.njit(**_JIT)
def _symmetrize(z, partner):
    """Pair conjugates exactly and snap real roots; False if impossible.

    ``partner[k]`` is set to the index of the conjugate of root k (k itself for
    a real root).
    """
    m = z.shape[0]
    partner[:] = -1
    for k in range(m):
        zk = z[k]
        if partner[k] >= 0 or zk.imag <= 0.0:
            continue
        best, bd = -1, np.inf
        target = zk.conjugate()
        for j in range(m):
            if j != k and partner[j] < 0 and z[j].imag < 0.0:
                d = _abs2(z[j] - target)
                if d < bd:
                    best, bd = j, d
        if best < 0:
            continue
        dist = np.sqrt(bd)
        if dist <= PAIR_TOL * np.sqrt(_abs2(zk)) and dist < zk.imag:
            avg = 0.5 * (zk + z[best].conjugate())
            z[k], z[best] = avg, avg.conjugate()
            partner[k], partner[best] = best, k
    for k in range(m):
        if partner[k] < 0:
            if abs(z[k].imag) <= REAL_TOL * np.sqrt(_abs2(z[k])):
                z[k] = complex(z[k].real, 0.0)
                partner[k] = k
            else:
                return False
    return True


@numba.njit(**_JIT)
def _qualities(z, partner, res, cond, rigid, rate, num, den, sensed):
    """Residual and condition number per root (:func:`_quality`).

    A conjugate's are the same numbers (the evaluation, in real arithmetic,
    commutes with conjugation), so they are evaluated once per pair
    (``partner`` from :func:`_symmetrize`, or all -1).
    """
    for k in range(z.shape[0]):
        j = partner[k]
        if 0 <= j < k:
            res[k], cond[k] = res[j], cond[j]
        else:
            res[k], cond[k] = _quality(z[k], rigid, rate, num, den, sensed)


@numba.njit(**_JIT)
def _write_sorted(s, res, cond, w, key, perm, out_z, out_res, out_cond):
    """Write ``s * w`` to ``out_z`` in the order of ``roots.zeros``.

    The order is that of ``numpy.lexsort((z.real, numpy.round(z.imag, 12)))``
    (a stable insertion sort; ``numpy.round(x, 12)`` is ``rint(x * 1e12) /
    1e12``, done the same way here); ``res`` and ``cond`` follow.
    """
    count = s.shape[0]
    for k in range(count):
        out_z[k] = s[k] * w
        key[k] = np.rint(out_z[k].imag * 1e12) / 1e12
        perm[k] = k
    for k in range(1, count):
        pk = perm[k]
        kk, rk = key[pk], out_z[pk].real
        j = k - 1
        while j >= 0 and (key[perm[j]] > kk or (key[perm[j]] == kk
                                                 and out_z[perm[j]].real > rk)):
            perm[j + 1] = perm[j]
            j -= 1
        perm[j + 1] = pk
    for k in range(count):
        out_z[k] = s[perm[k]] * w
        out_res[k] = res[perm[k]]
        out_cond[k] = cond[perm[k]]


# --------------------------------------------------------------------------
# the fast path, LANES vehicles at a time (one SIMD lane per vehicle)
# --------------------------------------------------------------------------
@numba.njit(**_JIT)
def _fast_lanes(xr, xi, P, FR, T, out_re, out_im):
    """``N/N'`` at ``xr + j xi`` in every lane, partial-fraction form.

    ``P`` (4, L) and ``FR`` (n, 5, L) hold :func:`_fractions` per lane; ``T``
    is scratch.
    """
    fr, fi, dfr, dfi, sdr, sdi, X2, Y2 = T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7]
    for l in range(LANES):
        x, y = xr[l], xi[l]
        x2, y2 = x * x - y * y, 2.0 * x * y
        x3, y3 = x2 * x - y2 * y, x2 * y + y2 * x
        X2[l], Y2[l] = x2, y2
        fr[l] = P[0, l] + P[1, l] * x + P[2, l] * x2 + P[3, l] * x3
        fi[l] = P[1, l] * y + P[2, l] * y2 + P[3, l] * y3
        dfr[l] = P[1, l] + 2.0 * P[2, l] * x + 3.0 * P[3, l] * x2
        dfi[l] = 2.0 * P[2, l] * y + 3.0 * P[3, l] * y2
        sdr[l] = 0.0
        sdi[l] = 0.0
    for i in range(FR.shape[0]):
        d0, d1, d2, l0, l1 = FR[i, 0], FR[i, 1], FR[i, 2], FR[i, 3], FR[i, 4]
        for l in range(LANES):
            x, y, x2, y2 = xr[l], xi[l], X2[l], Y2[l]
            b_re = d0[l] + d1[l] * x + d2[l] * x2
            b_im = d1[l] * y + d2[l] * y2
            db_re = d1[l] + 2.0 * d2[l] * x
            db_im = 2.0 * d2[l] * y
            inv = 1.0 / (b_re * b_re + b_im * b_im)
            ib_re, ib_im = b_re * inv, -b_im * inv
            l_re, l_im = l0[l] + l1[l] * x, l1[l] * y
            g_re = l_re * ib_re - l_im * ib_im
            g_im = l_re * ib_im + l_im * ib_re
            t_re = db_re * ib_re - db_im * ib_im
            t_im = db_re * ib_im + db_im * ib_re
            fr[l] -= g_re
            fi[l] -= g_im
            dfr[l] -= l1[l] * ib_re - (g_re * t_re - g_im * t_im)
            dfi[l] -= l1[l] * ib_im - (g_re * t_im + g_im * t_re)
            sdr[l] += t_re
            sdi[l] += t_im
    _ratio_lanes(T, out_re, out_im)


@numba.njit(**_JIT)
def _ratio_lanes(T, out_re, out_im):
    """``N/N' = F / (F' + F sum d'/d)`` from ``T[0:6]`` (0 where ``F = 0``)."""
    fr, fi, dfr, dfi, sdr, sdi = T[0], T[1], T[2], T[3], T[4], T[5]
    for l in range(LANES):
        f_re, f_im = fr[l], fi[l]
        a = dfr[l] + f_re * sdr[l] - f_im * sdi[l]
        b = dfi[l] + f_re * sdi[l] + f_im * sdr[l]
        inv = 1.0 / (a * a + b * b)
        out_re[l] = (f_re * a + f_im * b) * inv
        out_im[l] = (f_im * a - f_re * b) * inv


@numba.njit(**_JIT)
def _exact_lanes(xr, xi, R, Q, NUM, DEN, SEN, T):
    """:func:`_eval_at` in every lane.

    Writes ``T[0:6]`` = Re/Im of ``F``, ``F'`` and ``sum_i d_i'/d_i``, and
    ``T[6:8]`` = ``s^2``.
    """
    fr, fi, dfr, dfi, sdr, sdi, X2, Y2 = T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7]
    for l in range(LANES):
        x, y = xr[l], xi[l]
        x2, y2 = x * x - y * y, 2.0 * x * y
        X2[l], Y2[l] = x2, y2
        r_re = R[0, l] + R[1, l] * x + R[2, l] * x2
        r_im = R[1, l] * y + R[2, l] * y2
        dr_re = R[1, l] + 2.0 * R[2, l] * x
        dr_im = 2.0 * R[2, l] * y
        c = Q[1, l]
        q_re, q_im = Q[0, l] + c * x, c * y
        fr[l] = r_re * q_re - r_im * q_im
        fi[l] = r_re * q_im + r_im * q_re
        dfr[l] = dr_re * q_re - dr_im * q_im + c * r_re
        dfi[l] = dr_re * q_im + dr_im * q_re + c * r_im
        sdr[l] = 0.0
        sdi[l] = 0.0
    for i in range(NUM.shape[0]):
        n0, n1, n2 = NUM[i, 0], NUM[i, 1], NUM[i, 2]
        d0, d1, d2 = DEN[i, 0], DEN[i, 1], DEN[i, 2]
        e0, e1 = SEN[i, 0], SEN[i, 1]
        for l in range(LANES):
            x, y, x2, y2 = xr[l], xi[l], X2[l], Y2[l]
            a_re, a_im = n0[l] + n1[l] * x + n2[l] * x2, n1[l] * y + n2[l] * y2
            da_re, da_im = n1[l] + 2.0 * n2[l] * x, 2.0 * n2[l] * y
            e_re, e_im = e0[l] + e1[l] * x, e1[l] * y
            b_re, b_im = d0[l] + d1[l] * x + d2[l] * x2, d1[l] * y + d2[l] * y2
            db_re, db_im = d1[l] + 2.0 * d2[l] * x, 2.0 * d2[l] * y
            h_re = a_re * e_re - a_im * e_im
            h_im = a_re * e_im + a_im * e_re
            dh_re = da_re * e_re - da_im * e_im + e1[l] * a_re
            dh_im = da_re * e_im + da_im * e_re + e1[l] * a_im
            u_re = x2 * h_re - y2 * h_im
            u_im = x2 * h_im + y2 * h_re
            v_re = 2.0 * h_re + x * dh_re - y * dh_im
            v_im = 2.0 * h_im + x * dh_im + y * dh_re
            du_re = x * v_re - y * v_im
            du_im = x * v_im + y * v_re
            inv = 1.0 / (b_re * b_re + b_im * b_im)
            ib_re, ib_im = b_re * inv, -b_im * inv
            g_re = u_re * ib_re - u_im * ib_im
            g_im = u_re * ib_im + u_im * ib_re
            t_re = db_re * ib_re - db_im * ib_im
            t_im = db_re * ib_im + db_im * ib_re
            fr[l] -= g_re
            fi[l] -= g_im
            dfr[l] -= du_re * ib_re - du_im * ib_im - (g_re * t_re - g_im * t_im)
            dfi[l] -= du_re * ib_im + du_im * ib_re - (g_re * t_im + g_im * t_re)
            sdr[l] += t_re
            sdi[l] += t_im


@numba.njit(**_JIT)
def _quality_lanes(xr, xi, R, Q, NUM, DEN, SEN, T, res, cond):
    """:func:`_quality` in every lane.

    Gives nan where ``s`` is exactly on a pole; the caller redoes those lanes
    with the scalar, nudged version.
    """
    _exact_lanes(xr, xi, R, Q, NUM, DEN, SEN, T)
    fr, fi, dfr, dfi, sdr, sdi, X2, Y2 = T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7]
    bound, srho, sg, sgr, AA = T[8], T[9], T[10], T[11], T[12]
    for l in range(LANES):
        x, y, x2, y2 = xr[l], xi[l], X2[l], Y2[l]
        A = np.sqrt(x * x + y * y)
        AA[l] = A
        r_re = R[0, l] + R[1, l] * x + R[2, l] * x2
        r_im = R[1, l] * y + R[2, l] * y2
        q_re, q_im = Q[0, l] + Q[1, l] * x, Q[1, l] * y
        rabs = abs(R[0, l]) + A * (abs(R[1, l]) + A * abs(R[2, l]))
        qabs = abs(Q[0, l]) + A * abs(Q[1, l])
        rm = np.sqrt(r_re * r_re + r_im * r_im)
        qm = np.sqrt(q_re * q_re + q_im * q_im)
        bound[l] = rabs * qm + rm * qabs
        srho[l] = rm * qm              # |r q|, times sum rho at the end
        sg[l] = 0.0
        sgr[l] = 0.0
        T[13][l] = 0.0                 # sum rho
    for i in range(NUM.shape[0]):
        n0, n1, n2 = NUM[i, 0], NUM[i, 1], NUM[i, 2]
        d0, d1, d2 = DEN[i, 0], DEN[i, 1], DEN[i, 2]
        e0, e1 = SEN[i, 0], SEN[i, 1]
        sum_rho = T[13]
        for l in range(LANES):
            x, y, x2, y2, A = xr[l], xi[l], X2[l], Y2[l], AA[l]
            a_re, a_im = n0[l] + n1[l] * x + n2[l] * x2, n1[l] * y + n2[l] * y2
            e_re, e_im = e0[l] + e1[l] * x, e1[l] * y
            b_re, b_im = d0[l] + d1[l] * x + d2[l] * x2, d1[l] * y + d2[l] * y2
            bb = np.sqrt(b_re * b_re + b_im * b_im)
            dabs = abs(d0[l]) + A * (abs(d1[l]) + A * abs(d2[l]))
            aabs = abs(n0[l]) + A * (abs(n1[l]) + A * abs(n2[l]))
            eabs = abs(e0[l]) + A * abs(e1[l])
            am = np.sqrt(a_re * a_re + a_im * a_im)
            em = np.sqrt(e_re * e_re + e_im * e_im)
            rho = dabs / bb
            g = A * A * am * em / bb
            bound[l] += A * A * (aabs * em + am * eabs) / bb
            sum_rho[l] += rho
            sg[l] += g
            sgr[l] += g * rho
    sum_rho = T[13]
    for l in range(LANES):
        total = bound[l] + (srho[l] + sg[l]) * sum_rho[l] - sgr[l]
        f_re, f_im = fr[l], fi[l]
        res[l] = np.sqrt(f_re * f_re + f_im * f_im) / total
        a = dfr[l] + f_re * sdr[l] - f_im * sdi[l]
        b = dfi[l] + f_re * sdi[l] + f_im * sdr[l]
        dN = AA[l] * np.sqrt(a * a + b * b)
        cond[l] = total / dN if dN > 0.0 else np.inf


@numba.njit(**_JIT)
def _fill_lane(l, nxt, hi, rigid, rate, num, den, sensed, rot, P, FR, ZR, ZI, DONE,
               lane_v, status, z, poly, frac):
    """Put the next vehicle of ``nxt .. hi - 1`` with no degree deficit in lane ``l``.

    Vehicles with a deficit on the way get their status; returns the new
    ``nxt``. ``lane_v[l]`` is the vehicle, or -1 if none is left (then every
    root of the lane is frozen).
    """
    m, n = ZR.shape[0], num.shape[1]
    while nxt < hi:
        v = nxt
        nxt += 1
        if rate[v, 1] == 0.0 or not _lead_ratio(rigid[v], rate[v], num[v], den[v],
                                                sensed[v]) >= LEAD_TOL:
            status[v] = _DEFICIT
            continue
        _seeds(z, rot, rigid[v], rate[v], den[v])
        _fractions(rigid[v], rate[v], num[v], den[v], sensed[v], poly, frac)
        for k in range(m):
            ZR[k, l], ZI[k, l] = z[k].real, z[k].imag
            DONE[k, l] = False
        for j in range(4):
            P[j, l] = poly[j]
        for i in range(n):
            for j in range(5):
                FR[i, j, l] = frac[i, j]
        lane_v[l] = v
        return nxt
    lane_v[l] = -1
    for k in range(m):
        DONE[k, l] = True
    return nxt


@numba.njit(**_JIT)
def _aberth_chunk(lo, hi, rigid, rate, num, den, sensed, rot, max_iter, out_z,
                  status, sweeps_out, ws):
    """Aberth-Ehrlich for vehicles ``lo .. hi - 1``, LANES of them at a time.

    Gauss-Seidel sweeps over the roots, every lane in step. Root ``k`` of a
    lane freezes (``DONE``) once its correction is below ``STEP_TOL``
    relative. A lane whose roots are all frozen, that produced a non-finite
    iterate, or that used ``max_iter`` sweeps, gives its vehicle back (the
    dimensionless roots in ``out_z[v]``, the status, the sweeps) and, at the
    start of the next sweep, takes the next vehicle: every vehicle is iterated
    exactly as it would be alone, whatever its neighbours.
    """
    (R, Q, NUM, DEN, SEN, P, FR, ZR, ZI, DONE, RES, COND, T, ok, stop, vs, sweeps,
     lane_status, z, poly, frac, key, partner, perm, res, cond, zz, PAIR,
     lane_c) = ws
    m = ZR.shape[0]
    lane_v, lane_left, lane_sweep = vs, lane_status, sweeps
    newly = stop
    rr, ri, sr, si = T[8], T[9], T[10], T[11]
    tol2 = STEP_TOL * STEP_TOL
    nxt = lo
    for l in range(LANES):
        lane_v[l] = -1
        for k in range(m):
            DONE[k, l] = True
            ZR[k, l], ZI[k, l] = k + 1.0, 0.0
        for j in range(4):
            P[j, l] = 1.0
        for i in range(num.shape[1]):
            for j in range(5):
                FR[i, j, l] = 1.0
    while True:
        occupied = 0
        for l in range(LANES):            # sweep boundary: (re)fill lanes
            if lane_v[l] < 0 and nxt < hi:
                nxt = _fill_lane(l, nxt, hi, rigid, rate, num, den, sensed, rot, P,
                                 FR, ZR, ZI, DONE, lane_v, status, z, poly, frac)
                lane_left[l], lane_sweep[l] = m, 0
            if lane_v[l] >= 0:
                occupied += 1
                lane_sweep[l] += 1
        if occupied == 0:
            break
        for k in range(m):
            busy = False
            for l in range(LANES):
                busy = busy or not DONE[k, l]
            if not busy:
                continue
            xr, xi = ZR[k], ZI[k]
            _fast_lanes(xr, xi, P, FR, T, rr, ri)
            for l in range(LANES):
                sr[l] = 0.0
                si[l] = 0.0
            for j in range(m):
                if j == k:
                    continue
                zjr, zji = ZR[j], ZI[j]
                for l in range(LANES):
                    dx = xr[l] - zjr[l]
                    dy = xi[l] - zji[l]
                    inv = 1.0 / (dx * dx + dy * dy)
                    sr[l] += dx * inv
                    si[l] -= dy * inv
            for l in range(LANES):
                # correction = ratio / (1 - ratio * sigma)
                ar = 1.0 - (rr[l] * sr[l] - ri[l] * si[l])
                ai = -(rr[l] * si[l] + ri[l] * sr[l])
                inv = 1.0 / (ar * ar + ai * ai)
                cr = (rr[l] * ar + ri[l] * ai) * inv
                ci = (ri[l] * ar - rr[l] * ai) * inv
                nr = xr[l] - cr
                ni = xi[l] - ci
                d = DONE[k, l]
                conv = cr * cr + ci * ci <= tol2 * (nr * nr + ni * ni)
                ZR[k, l] = xr[l] if d else nr
                ZI[k, l] = xi[l] if d else ni
                DONE[k, l] = d or conv
                newly[l] = conv and not d
            for l in range(LANES):        # bookkeeping, give vehicles back
                v = lane_v[l]
                if v < 0:
                    continue
                lane_left[l] -= newly[l]
                bad = not (np.isfinite(ZR[k, l]) and np.isfinite(ZI[k, l]))
                if lane_left[l] == 0 or bad:
                    for kk in range(m):
                        out_z[v, kk] = complex(ZR[kk, l], ZI[kk, l])
                        DONE[kk, l] = True
                        ZR[kk, l], ZI[kk, l] = kk + 1.0, 0.0
                    status[v] = _NONFINITE if bad else _OK
                    sweeps_out[v] = lane_sweep[l]
                    lane_v[l] = -1
        for l in range(LANES):
            v = lane_v[l]
            if v >= 0 and lane_sweep[l] >= max_iter:
                status[v] = _NOCONV
                sweeps_out[v] = lane_sweep[l]
                for kk in range(m):
                    DONE[kk, l] = True
                    ZR[kk, l], ZI[kk, l] = kk + 1.0, 0.0
                lane_v[l] = -1


@numba.njit(**_JIT)
def _polish_lanes(ZR, ZI, R, Q, NUM, DEN, SEN, T, ok, lane_c, stop, vs, rigid, rate,
                  num, den, sensed):
    """Polish roots ``0 .. lane_c[l] - 1`` of every ``ok`` lane by Newton on ``N``.

    The direct sum form is used; at most ``POLISH_STEPS`` steps, stopping once
    the step is below ``POLISH_TOL`` relative. A lane exactly on a pole is
    redone with the scalar, nudged :func:`_newton_ratio` (vehicle ``vs[l]``).
    """
    tol2 = POLISH_TOL * POLISH_TOL
    rr, ri = T[14], T[15]
    kmax = 0
    for l in range(LANES):
        if ok[l]:
            kmax = max(kmax, lane_c[l])
    for k in range(kmax):
        for l in range(LANES):
            stop[l] = not ok[l] or k >= lane_c[l]
        for _ in range(POLISH_STEPS):
            busy = False
            for l in range(LANES):
                busy = busy or not stop[l]
            if not busy:
                break
            xr, xi = ZR[k], ZI[k]
            _exact_lanes(xr, xi, R, Q, NUM, DEN, SEN, T)
            _ratio_lanes(T, rr, ri)
            for l in range(LANES):
                if stop[l]:
                    continue
                dr, di = rr[l], ri[l]
                if not (np.isfinite(dr) and np.isfinite(di)):
                    v = vs[l]
                    dz = _newton_ratio(complex(xr[l], xi[l]), rigid[v], rate[v],
                                       num[v], den[v], sensed[v])
                    if not _finite(dz):
                        stop[l] = True
                        continue
                    dr, di = dz.real, dz.imag
                nr, ni = xr[l] - dr, xi[l] - di
                ZR[k, l], ZI[k, l] = nr, ni
                if dr * dr + di * di <= tol2 * (nr * nr + ni * ni):
                    stop[l] = True
    return kmax


@numba.njit(**_JIT)
def _arrange(z, partner, out, pair, orig):
    """Order roots as representatives first, then the conjugates.

    Representatives are the real roots and the complex roots with ``Im > 0``
    (``partner`` from :func:`_symmetrize`); returns their number ``c``.
    ``out[c + j]`` is the conjugate of representative ``pair[c + j]``;
    ``pair[k]`` is -2 for a real representative, -1 for a complex one.
    """
    m = z.shape[0]
    c = 0
    for k in range(m):
        if partner[k] == k or z[k].imag > 0.0:
            out[c] = z[k]
            pair[c] = -2 if partner[k] == k else -1
            orig[c] = k
            c += 1
    pos = c
    for j in range(c):
        k = orig[j]
        if partner[k] != k:
            out[pos] = z[partner[k]]
            pair[pos] = j
            pos += 1
    return c


@numba.njit(**_JIT)
def _load_lanes(vs, rigid, rate, num, den, sensed, status, out_z, R, Q, NUM, DEN, SEN,
                ZR, ZI, ok):
    """Load vehicles ``vs`` (coefficients, and roots from ``out_z``) into lanes.

    A lane whose vehicle left the fast path already (``status``) gets
    harmless roots and ``ok[l] = False``.
    """
    m, n = ZR.shape[0], num.shape[1]
    for l in range(LANES):
        v = vs[l]
        for j in range(3):
            R[j, l] = rigid[v, j]
        Q[0, l], Q[1, l] = rate[v, 0], rate[v, 1]
        for i in range(n):
            for j in range(3):
                NUM[i, j, l] = num[v, i, j]
                DEN[i, j, l] = den[v, i, j]
            SEN[i, 0, l], SEN[i, 1, l] = sensed[v, i, 0], sensed[v, i, 1]
        ok[l] = status[v] == _OK
        for k in range(m):
            if ok[l]:
                ZR[k, l], ZI[k, l] = out_z[v, k].real, out_z[v, k].imag
            else:
                ZR[k, l], ZI[k, l] = k + 1.0, 0.0


@numba.njit(**_JIT)
def _min_separation_lanes(ZR, ZI, out):
    """:func:`_min_separation` in every lane."""
    m = ZR.shape[0]
    for l in range(LANES):
        out[l] = np.inf
    for k in range(m):
        for j in range(k + 1, m):
            for l in range(LANES):
                dx, dy = ZR[k, l] - ZR[j, l], ZI[k, l] - ZI[j, l]
                sk = ZR[k, l] * ZR[k, l] + ZI[k, l] * ZI[k, l]
                sj = ZR[j, l] * ZR[j, l] + ZI[j, l] * ZI[j, l]
                r = (dx * dx + dy * dy) / max(sk, sj)
                out[l] = min(out[l], r)
    for l in range(LANES):
        out[l] = np.sqrt(out[l])


@numba.njit(**_JIT)
def _finish_group(v0, count, rigid, rate, num, den, sensed, w, out_z, out_res,
                  out_cond, status, ws):
    """Check, symmetrize, polish, qualify and sort vehicles ``v0 .. v0+count-1``.

    ``count <= LANES``; the spare lanes repeat the last vehicle. Each row's
    dimensionless roots come from :func:`_aberth_chunk` in ``out_z``; the row
    gets its final zeros (in ``p``, sorted) or a status for the fallback.
    Only the real roots and one root of each conjugate pair are polished and
    qualified; the other root of a pair is made its exact conjugate.
    """
    (R, Q, NUM, DEN, SEN, P, FR, ZR, ZI, DONE, RES, COND, T, ok, stop, vs, sweeps,
     lane_status, z, poly, frac, key, partner, perm, res, cond, zz, PAIR,
     lane_c) = ws
    m = ZR.shape[0]
    for l in range(LANES):
        vs[l] = v0 + min(l, count - 1)
    _load_lanes(vs, rigid, rate, num, den, sensed, status, out_z, R, Q, NUM, DEN,
                SEN, ZR, ZI, ok)
    sep = T[16]
    _min_separation_lanes(ZR, ZI, sep)
    for l in range(LANES):            # checks, pairs, representatives first
        lane_status[l] = status[vs[l]]
        lane_c[l] = 0
        if not ok[l]:
            continue
        for k in range(m):
            z[k] = complex(ZR[k, l], ZI[k, l])
            if _abs2(z[k]) > BIG * BIG and lane_status[l] == _OK:
                lane_status[l] = _LARGE
        if lane_status[l] == _OK and not sep[l] >= DUP_TOL:
            lane_status[l] = _DUPLICATE
        if lane_status[l] == _OK and not _symmetrize(z, partner):
            lane_status[l] = _ASYMMETRIC
        ok[l] = lane_status[l] == _OK
        if ok[l]:
            lane_c[l] = _arrange(z, partner, zz, PAIR[:, l], perm)
            for k in range(m):
                ZR[k, l], ZI[k, l] = zz[k].real, zz[k].imag
    kmax = _polish_lanes(ZR, ZI, R, Q, NUM, DEN, SEN, T, ok, lane_c, stop, vs,
                         rigid, rate, num, den, sensed)
    for l in range(LANES):            # reals stay real, conjugates exact
        if not ok[l]:
            continue
        for k in range(m):
            j = PAIR[k, l]
            if j == -2:
                ZI[k, l] = 0.0
            elif j >= 0:
                ZR[k, l], ZI[k, l] = ZR[j, l], -ZI[j, l]
    for k in range(kmax):
        _quality_lanes(ZR[k], ZI[k], R, Q, NUM, DEN, SEN, T, RES[k], COND[k])
    for l in range(count):
        v = v0 + l
        status[v] = lane_status[l]
        if not ok[l]:
            continue
        for k in range(m):
            z[k] = complex(ZR[k, l], ZI[k, l])
            j = PAIR[k, l]
            if j >= 0:
                res[k], cond[k] = res[j], cond[j]
                continue
            res[k], cond[k] = RES[k, l], COND[k, l]
            if not (np.isfinite(res[k]) and np.isfinite(cond[k])):
                res[k], cond[k] = _quality(z[k], rigid[v], rate[v], num[v], den[v],
                                           sensed[v])
            if not _finite(z[k]):
                status[v] = _NONFINITE
            elif not res[k] <= RES_TOL:
                status[v] = _RESIDUAL
        if status[v] == _OK:
            _write_sorted(z, res, cond, w[v], key, perm, out_z[v], out_res[v],
                          out_cond[v])


@numba.njit(**_JIT)
def _workspace(m, n):
    L = LANES
    return (np.empty((3, L)), np.empty((2, L)), np.empty((n, 3, L)),
            np.empty((n, 3, L)), np.empty((n, 2, L)), np.empty((4, L)),
            np.empty((n, 5, L)), np.empty((m, L)), np.empty((m, L)),
            np.empty((m, L), dtype=np.bool_), np.empty((m, L)), np.empty((m, L)),
            np.empty((17, L)), np.empty(L, dtype=np.bool_),
            np.empty(L, dtype=np.bool_), np.empty(L, dtype=np.int64),
            np.empty(L, dtype=np.int64), np.empty(L, dtype=np.int64),
            np.empty(m, dtype=np.complex128), np.empty(4), np.empty((n, 5)),
            np.empty(m), np.empty(m, dtype=np.int64), np.empty(m, dtype=np.int64),
            np.empty(m), np.empty(m), np.empty(m, dtype=np.complex128),
            np.empty((m, L), dtype=np.int64), np.empty(L, dtype=np.int64))


@numba.njit(parallel=True, **_JIT)
def _batch_kernel(rigid, rate, num, den, sensed, w, rot, max_iter, out_z, out_res,
                  out_cond, status, sweeps, chunks):
    N, m = out_z.shape
    n = num.shape[1]
    for c in numba.prange(chunks):
        lo, hi = (c * N) // chunks, ((c + 1) * N) // chunks
        ws = _workspace(m, n)
        _aberth_chunk(lo, hi, rigid, rate, num, den, sensed, rot, max_iter, out_z,
                      status, sweeps, ws)
        for v0 in range(lo, hi, LANES):
            _finish_group(v0, min(LANES, hi - v0), rigid, rate, num, den, sensed, w,
                          out_z, out_res, out_cond, status, ws)


@numba.njit(**_JIT)
def _finish_fallback(s, rigid, rate, num, den, sensed, w, out_z, out_res, out_cond):
    """Conjugate symmetry (where it holds), qualities, scaling and sorting."""
    count = s.shape[0]
    t = s.copy()
    partner = np.empty(count, dtype=np.int64)
    if _symmetrize(t, partner):
        s = t
    else:
        partner[:] = -1
    res, cond, key = np.empty(count), np.empty(count), np.empty(count)
    perm = np.empty(count, dtype=np.int64)
    _qualities(s, partner, res, cond, rigid, rate, num, den, sensed)
    _write_sorted(s, res, cond, w, key, perm, out_z, out_res, out_cond)


# --------------------------------------------------------------------------
# fallback: the Rosenbrock pencil from the structured arrays
# --------------------------------------------------------------------------
def _structured_rosenbrock(rigid, rate, num, den, sensed) -> np.ndarray:
    """Dimensionless Rosenbrock coefficients ``(3, n+2, n+2)``, det = N(s).

    Unknowns ``(x_0, y_1 .. y_n, delta)`` with ``s^2 x_0 = r delta``,
    ``d_i y_i = num_i delta`` and output ``(1 + c s) x_0 - sum_i sensed_i y_i
    = F/s^2``.
    """
    n = num.shape[0]
    out = n + 1
    R = np.zeros((3, n + 2, n + 2))
    R[2, 0, 0] = 1.0
    R[:, 0, out] = -rigid
    idx = np.arange(1, n + 1)
    R[:, idx, idx] = den.T
    R[:, idx, out] = -num.T
    R[:2, out, 0] = rate
    R[:2, out, idx] = -sensed.T
    return R


def _fallback_row(rigid, rate, num, den, sensed, w, out_z, out_res, out_cond) -> int:
    """Solve one row by the pencil; returns the number of zeros at infinity."""
    system = _roots.scaled_system(_structured_rosenbrock(rigid, rate, num, den,
                                                         sensed), 1.0)
    s, _, _ = _roots._pencil_zeros(system)
    s = np.ascontiguousarray(s, dtype=np.complex128)
    if len(s) > out_z.shape[0]:          # never seen; keep the row's width
        s = np.ascontiguousarray(s[np.argsort(np.abs(s))[:out_z.shape[0]]])
    out_z[:] = complex(np.nan, np.nan)
    out_res[:] = np.nan
    out_cond[:] = np.nan
    _finish_fallback(s, rigid, rate, num, den, sensed, w, out_z, out_res, out_cond)
    return out_z.shape[0] - len(s)


def batched_zeros(rigid, rate, num, den, sensed, w) -> BatchZeros:
    """Finite zeros of ``(RF)_b[delta; delta_c'']`` for N vehicles with n modes.

    Parameters
    ----------
    rigid : array_like, shape (N, 3)
        ``r(s)``, constant first (``r(0) = 1``).
    rate : array_like, shape (N, 2)
        ``[1, c]``: the rate-gyro factor ``1 + c s``.
    num, den : array_like, shape (N, n, 3)
        Per mode ``num_i(s)`` and ``d_i(s)`` (``d_i(0) = 1``).
    sensed : array_like, shape (N, n, 2)
        Per mode the sensed combination ``sensed_i(s)``.
    w : array_like, shape (N,)
        Reference frequency: ``p = w s``.

    Returns
    -------
    BatchZeros
        Zeros in ``p``, sorted per row like :func:`booster_sym.numeric.roots.zeros`,
        with residuals, zeros at infinity and the fallback flags.

    Notes
    -----
    The arrays are those of :func:`structured_arrays`. The first call compiles
    the kernel (cached on disk afterwards). See the module docstring for the
    algorithm, the residual and when a row takes the fallback.
    """
    rigid, rate, num, den, sensed, w = _check(rigid, rate, num, den, sensed, w)
    N, n = num.shape[0], num.shape[1]
    m = 2 * n + 3
    values = np.full((N, m), complex(np.nan, np.nan))
    residuals = np.full((N, m), np.nan)
    conditions = np.full((N, m), np.nan)
    status = np.zeros(N, dtype=np.int8)
    sweeps = np.zeros(N, dtype=np.int32)
    infinite = np.zeros(N, dtype=np.int64)
    if N:
        chunks = max(1, min(-(-N // (8 * LANES)), 8 * numba.get_num_threads()))
        _batch_kernel(rigid, rate, num, den, sensed, w, _rotations(m), MAX_ITER,
                      values, residuals, conditions, status, sweeps, chunks)
    fallback = status != _OK
    for v in np.flatnonzero(fallback):
        infinite[v] = _fallback_row(rigid[v], rate[v], num[v], den[v], sensed[v],
                                    w[v], values[v], residuals[v], conditions[v])
    return BatchZeros(values, residuals, infinite, fallback, status, sweeps,
                      conditions)
