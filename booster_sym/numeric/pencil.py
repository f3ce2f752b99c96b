"""The matrix polynomials of the closed loop and of B-1, and their batched roots.

A degree-2 matrix polynomial (a Rosenbrock pencil) is built block by block:
the booster's Rosenbrock rows (:func:`booster_sym.numeric.roots.rosenbrock_raw`
or the full model's), the gyro rows (A2-6), and every unit (compensation,
delay, actuator: a :class:`~booster_sym.inputs.controller.Rational` or a batch
of them) realized in state space, so that no polynomial is ever expanded.
:func:`closed_loop_matrix` closes the loop through ``S_oc``;
:func:`output_matrix` and :func:`b1_rosenbrock` give ``delta -> delta_c''``
with c1 and c3 (Appendix B). The same code serves one loop
(:class:`booster_sym.feedback.loop.Loop`) and a batch of equal structure
(:class:`booster_sym.feedback.loop_batch.LoopBatch`).

:func:`closed_loop_eigenvalues` is the batched root finder of such stacks:
a ``(K, 3, N, N)`` stack goes in, the finite roots of each determinant come
out; the single-matrix route with error bounds is
:func:`booster_sym.numeric.roots.matrix_polynomial_roots`.
"""

from __future__ import annotations

import numpy as np

from booster_sym.inputs.controller import Rational
from booster_sym.numeric.model import BoosterModel
from booster_sym.numeric.roots import matrix_polynomial_roots, rosenbrock_raw

__all__ = ["SIGMA", "closed_loop_eigenvalues", "closed_loop_matrix", "output_matrix",
           "b1_rosenbrock", "gyro_rows", "compensated_output", "Pencil", "Expr",
           "row_expr"]

SIGMA = 0.37 + 0.91j
"""The shift of the batched eigenvalue problem, in units of the reference frequency."""


def closed_loop_eigenvalues(M: np.ndarray, w: np.ndarray | float,
                            sigma: complex = SIGMA, finite: int | None = None
                            ) -> np.ndarray:
    """Finite roots of ``det(M0 + p M1 + p^2 M2)`` for a stack of matrix polynomials.

    In ``s = p/w`` each polynomial is linearized to the pencil ``A - s B``
    of size ``N + r``, velocities only for the ``r`` columns ``J`` with a
    ``p^2`` coefficient: ``A = [[-M0, 0], [0, I]]``,
    ``B = [[w M1, w^2 M2[:, J]], [E_J, 0]]`` (``E_J`` selects ``x_J``; rows
    equilibrated); with the shift ``sigma``, ``(A - sigma B)^-1 B`` has
    the eigenvalues ``mu = 1/(s - sigma)``. One batched
    :func:`numpy.linalg.solve` and :func:`numpy.linalg.eig`. The infinite
    eigenvalues (``mu = 0``, perturbed by rounding: a Jordan block of them
    spreads as a root of the machine precision) are dropped by count: the
    ``finite`` eigenvalues of largest ``|mu|`` are kept, ``finite`` the number
    of finite roots of the first polynomial by the per-matrix route
    (:func:`booster_sym.numeric.roots.matrix_polynomial_roots`; the structure, hence
    the degree of the determinant, is the same along a sweep).

    Parameters
    ----------
    M : numpy.ndarray
        ``(K, 3, N, N)``, coefficients constant first.
    w : float or numpy.ndarray
        Frequency scale per polynomial, ``(K,)``.
    sigma : complex
        The shift (units of ``w``).
    finite : int, optional
        Number of finite roots per polynomial (default: counted on ``M[0]``).

    Returns
    -------
    numpy.ndarray
        ``(K, 2N)`` complex, each row's finite roots sorted by (imag, real),
        padded with ``nan``.
    """
    M = np.asarray(M, dtype=float)
    K, _, N, _ = M.shape
    w = np.broadcast_to(np.asarray(w, dtype=float), (K,))
    S0 = M[:, 0]
    S1 = M[:, 1] * w[:, None, None]
    S2 = M[:, 2] * (w * w)[:, None, None]
    scale = np.maximum(np.abs(np.concatenate([S0, S1, S2], axis=2)).max(axis=2), 1e-300)
    S0, S1, S2 = (S / scale[:, :, None] for S in (S0, S1, S2))
    # a compact linearization: velocities only of the columns J that carry
    # p^2 anywhere in the batch, (M0 + s M1) x + s M2[:, J] y = 0, y = s x_J
    J = np.nonzero(np.any(S2 != 0, axis=(0, 1)))[0]
    r = len(J)
    E = np.zeros((r, N))
    E[np.arange(r), J] = 1.0
    A = np.zeros((K, N + r, N + r))
    B = np.zeros((K, N + r, N + r), dtype=complex)
    A[:, :N, :N] = -S0
    A[:, N:, N:] = np.eye(r)
    B[:, :N, :N] = S1
    B[:, :N, N:] = S2[:, :, J]
    B[:, N:, :N] = E
    singular: dict[int, np.ndarray] = {}
    try:
        mu = np.linalg.eigvals(np.linalg.solve(A - sigma * B, B))
    except np.linalg.LinAlgError:
        # a row whose pencil is singular at the shift (e.g. a loop that does
        # not respond: S_theta = I_E = 0) goes through the per-matrix route
        mu = np.zeros((K, N + r), dtype=complex)
        for k in range(K):
            try:
                mu[k] = np.linalg.eigvals(np.linalg.solve(A[k] - sigma * B[k], B[k]))
            except np.linalg.LinAlgError:
                singular[k] = matrix_polynomial_roots(M[k], float(w[k]))[0]
    if finite is None:
        finite = len(matrix_polynomial_roots(M[0], float(w[0]))[0])
    order = np.argsort(-np.abs(mu), axis=1)[:, :finite]
    mu = np.take_along_axis(mu, order, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = sigma + 1 / mu
    p = s * w[:, None]
    for k, roots in singular.items():
        p[k] = np.nan
        p[k, :min(len(roots), p.shape[1])] = roots[:p.shape[1]]
    out = np.full(p.shape, np.nan + 1j * np.nan)
    for k in range(K):  # sorting only
        r = p[k][np.isfinite(p[k])]
        r = r[np.lexsort((r.real, r.imag))]
        out[k, :len(r)] = r
    return out


Expr = dict[int, tuple[float, float, float]]
"""A signal as a combination of pencil variables: column -> (c0, c1, c2)."""


class Pencil:
    """Rows and columns of a degree-2 matrix polynomial, built block by block.

    Parameters
    ----------
    R : numpy.ndarray
        The booster's Rosenbrock coefficients ``(3, N, N)`` (constant first),
        or ``(K, 3, N, N)`` for a batch of equal structure; its first
        ``N - 1`` rows (the dynamics) start the pencil.
    """

    def __init__(self, R: np.ndarray) -> None:
        # R: (3, N, N), or (K, 3, N, N) for a batch of equal structure (the
        # coefficients are then arrays of shape (K,), broadcast throughout)
        self.rows: list[Expr] = []
        self.batch = R.shape[:-3]
        self.n = R.shape[-1]
        for i in range(self.n - 1):         # the booster's dynamics rows
            self.rows.append({j: tuple(R[..., c, i, j] for c in range(3))
                              for j in range(self.n) if np.any(R[..., i, j])})

    def var(self) -> int:
        """A new column (variable).

        Returns
        -------
        int
            Its index.
        """
        self.n += 1
        return self.n - 1

    def block(self, unit: Rational, signal: Expr, out: int | None = None) -> int:
        """Append ``out = unit(signal)``, the unit realized in state space.

        Parameters
        ----------
        unit : Rational or RationalBatch
            The unit (a batch: arrays with a leading batch axis).
        signal : Expr
            Its input, a combination of the pencil's columns.
        out : int, optional
            The output's column (default a new one).

        Returns
        -------
        int
            The output's column.
        """
        # a Rational, or a batch of them (arrays with a leading batch axis)
        A, B, C, D = unit.state_space()
        k = unit.order
        z = [self.var() for _ in range(k)]
        for r in range(k):                  # p z_r - sum A z - B_r signal = 0
            row: Expr = {z[r]: (0.0, 1.0, 0.0)}
            for c in range(k):
                if np.any(A[..., r, c]):
                    _add(row, z[c], (-A[..., r, c], 0.0, 0.0))
            if np.any(B[..., r]):
                for col, co in signal.items():
                    _add(row, col, tuple(-B[..., r] * x for x in co))
            self.rows.append(row)
        y = self.var() if out is None else out
        row = {y: (-1.0, 0.0, 0.0)}         # C z + D signal - y = 0
        for c in range(k):
            if np.any(C[..., c]):
                _add(row, z[c], (C[..., c], 0.0, 0.0))
        if np.any(D):
            for col, co in signal.items():
                _add(row, col, tuple(D * x for x in co))
        self.rows.append(row)
        return y

    def matrix(self) -> np.ndarray:
        """The coefficients.

        Returns
        -------
        numpy.ndarray
            ``(3, n, n)``, constant first (the batch axes first for a batch).
        """
        if len(self.rows) != self.n:
            raise AssertionError(f"pencil is {len(self.rows)} x {self.n}")
        M = np.zeros(self.batch + (3, self.n, self.n))
        for i, row in enumerate(self.rows):
            for j, co in row.items():
                for c in range(3):
                    M[..., c, i, j] = co[c]
        return M


def _add(row: Expr, col: int, co: tuple[float, ...]) -> None:
    old = row.get(col, (0.0, 0.0, 0.0))
    row[col] = tuple(a + b for a, b in zip(old, co, strict=True))


def _scale(expr: Expr, k: float) -> Expr:
    return {c: tuple(k * x for x in co) for c, co in expr.items()}


def _sum(*exprs: Expr) -> Expr:
    out: Expr = {}
    for e in exprs:
        for c, co in e.items():
            _add(out, c, co)
    return out


def row_expr(row: np.ndarray) -> Expr:
    """A Rosenbrock output row as an expression.

    Parameters
    ----------
    row : numpy.ndarray
        ``(3, N)``, or ``(K, 3, N)`` for a batch.

    Returns
    -------
    Expr
        ``{column: (c0, c1, c2)}`` of its non-zero columns.
    """
    return {j: tuple(row[..., c, j] for c in range(3)) for j in range(row.shape[-1])
            if np.any(row[..., j])}


def b1_rosenbrock(model: BoosterModel, c1: Rational, c3: Rational,
                  modes: list[int] | None = None,
                  gains: dict[int, float] | None = None) -> np.ndarray:
    """The Rosenbrock matrix of B-1 for some of the modes, their forcing scaled.

    The successive factorization with compensation
    (:func:`booster_sym.numeric.locus.successive_locus` with ``compensation``) runs a
    mode's gain from 0 to 1 on this matrix, as Equation Summary 1's does on
    :func:`booster_sym.numeric.roots.rosenbrock_raw`.

    Parameters
    ----------
    model : BoosterModel
        One vehicle, simplified or approximate level.
    c1, c3 : Rational
        Rate-path and attitude-path compensation.
    modes : list of int, optional
        Modes included (default all).
    gains : dict of int to float, optional
        Multiplier of a mode's forcing (default 1).

    Returns
    -------
    numpy.ndarray
        Shape ``(3, N, N)``, constant first; last row the output
        ``delta_c''``, last column the input ``delta``.
    """
    modes = list(range(1, model.n_modes + 1)) if modes is None else list(modes)
    R = rosenbrock_raw(model, modes, gains)
    idx = np.asarray(modes, dtype=int) - 1
    att, rate = gyro_rows(R.shape[1], model.mode_array("lambda_ig")[idx],
                           model.mode_array("lambda_rg")[idx])
    return output_matrix(R, att, rate, c1, c3, float(model.constant("SR_rd")))


def gyro_rows(N: int, lam_ig: np.ndarray, lam_rg: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
    """Attitude and rate rows over ``(theta_bar, q_i.., delta)``.

    ``theta_ig = theta_bar - sum lambda_ig q_i`` and ``theta_dot_rg = p
    (theta_bar - sum lambda_rg q_i)`` (A2-6), the modes' columns in order.

    Parameters
    ----------
    N : int
        Columns of the booster's Rosenbrock matrix (``n + 2``).
    lam_ig, lam_rg : numpy.ndarray
        The modes' gyro slopes, ``(n,)`` or ``(K, n)`` for a batch.

    Returns
    -------
    att, rate : numpy.ndarray
        ``(3, N)`` each (``(K, 3, N)`` for a batch), constant first.
    """
    lam_ig = np.asarray(lam_ig, dtype=float)   # (n,) or (K, n) for a batch
    att = np.zeros(lam_ig.shape[:-1] + (3, N))
    rate = np.zeros(lam_ig.shape[:-1] + (3, N))
    att[..., 0, 0] = rate[..., 1, 0] = 1.0
    att[..., 0, 1:N - 1] = -lam_ig
    rate[..., 1, 1:N - 1] = -np.asarray(lam_rg, dtype=float)
    return att, rate


def compensated_output(P: Pencil, att: np.ndarray, rate: np.ndarray,
                        c1: Rational, c3: Rational, SR: float) -> Expr:
    """``delta_c'' = c3 (attitude) + SR c1 (rate)``; the units' blocks go into ``P``.

    Parameters
    ----------
    P : Pencil
    att, rate : numpy.ndarray
        The gyro rows (:func:`gyro_rows`).
    c1, c3 : Rational or RationalBatch
        Rate- and attitude-path compensation.
    SR : float or numpy.ndarray
        ``(SR)_rd``.

    Returns
    -------
    Expr
        ``delta_c''`` over the pencil's columns.
    """
    a, r = row_expr(att), row_expr(rate)
    if not c3.is_unity:
        a = {P.block(c3, a): (1.0, 0.0, 0.0)}
    if not c1.is_unity:
        r = {P.block(c1, r): (1.0, 0.0, 0.0)}
    return _sum(a, _scale(r, SR))


def closed_loop_matrix(R: np.ndarray, att: np.ndarray, rate: np.ndarray,
                       c1, c3, SR, forward, actuator, S_oc) -> np.ndarray:
    """The closed loop's matrix polynomial from the booster's rows and the units.

    One vehicle (``R`` of shape ``(3, N, N)``, ``att``/``rate`` ``(3, N)``,
    scalars and :class:`~booster_sym.inputs.controller.Rational` units) or a batch
    of equal structure (a leading axis ``K`` on ``R``, ``att``, ``rate``;
    ``SR`` and ``S_oc`` scalars or ``(K,)``; units
    :class:`~booster_sym.feedback.loop_batch.RationalBatch`).

    Parameters
    ----------
    R : numpy.ndarray
        The booster's Rosenbrock coefficients, constant first; last row the
        output, last column the input.
    att, rate : numpy.ndarray
        The attitude and rate gyro rows.
    c1, c3 : Rational or RationalBatch
        Rate- and attitude-path compensation.
    SR : float or numpy.ndarray
        ``(SR)_rd``.
    forward, actuator : Rational or RationalBatch
        ``(PF)_c2`` with the delay, and ``(PF)_n``.
    S_oc : float or numpy.ndarray
        The loop gain.

    Returns
    -------
    numpy.ndarray
        ``(3, M, M)`` or ``(K, 3, M, M)``.
    """
    P = Pencil(R)
    y = compensated_output(P, att, rate, c1, c3, SR)
    u = R.shape[-2] - 1
    v = P.block(forward, _scale(y, -S_oc))
    P.block(actuator, {v: (1.0, 0.0, 0.0)}, out=u)
    return P.matrix()


def output_matrix(R: np.ndarray, att: np.ndarray, rate: np.ndarray, c1: Rational,
                   c3: Rational, SR: float) -> np.ndarray:
    """The Rosenbrock matrix of ``delta -> delta_c''`` with c1, c3: input last.

    Parameters
    ----------
    R : numpy.ndarray
        The booster's Rosenbrock coefficients (one vehicle or a batch).
    att, rate : numpy.ndarray
        The gyro rows (:func:`gyro_rows`).
    c1, c3 : Rational or RationalBatch
        Rate- and attitude-path compensation.
    SR : float or numpy.ndarray
        ``(SR)_rd``.

    Returns
    -------
    numpy.ndarray
        ``(3, M, M)`` or ``(K, 3, M, M)``; last row the output, last column
        the input ``delta``.
    """
    P = Pencil(R)
    P.rows.append(compensated_output(P, att, rate, c1, c3, SR))
    M = P.matrix()
    u = R.shape[-2] - 1  # the booster's input column moves last
    order = [j for j in range(M.shape[-1]) if j != u] + [u]
    return M[..., order]
