"""Model-free linear algebra of Rosenbrock matrix polynomials.

A transfer function ``y/u`` is one Rosenbrock matrix polynomial
``R(p) = R0 + p R1 + p^2 R2`` (dynamics rows and columns first, the output
row and the input column last); its value at a point is one linear solve,
never a polynomial evaluation. :func:`rosenbrock_transfer` is that solve, for
the simplified model (:meth:`booster_sym.numeric.model.BoosterModel.__call__`),
the Rosenbrock route of :func:`booster_sym.numeric.roots.transfer` and the
full A-1 (:meth:`booster_sym.numeric.fullmodel.FullModel.transfer`);
:func:`rosenbrock_state` is the solve itself, which the closed loop
(:meth:`booster_sym.feedback.loop.Loop.rf`) also takes, robust at poles.
"""

from __future__ import annotations

import numpy as np

__all__ = ["rosenbrock_transfer", "rosenbrock_state"]


def rosenbrock_transfer(R: np.ndarray, p: complex | np.ndarray) -> complex | np.ndarray:
    """``y/u`` of a Rosenbrock matrix polynomial at ``p``, by linear solves.

    Parameters
    ----------
    R : numpy.ndarray
        ``(3, N, N)``, coefficients constant first; the last row is the
        output, the last column the input.
    p : complex or array_like of complex
        The point(s).

    Returns
    -------
    complex or numpy.ndarray
        Shaped as ``p``: ``c x + d`` with ``M x = -b``, where ``M`` is the
        dynamics block of ``R(p)``, ``b`` its input column, ``c`` the output
        row and ``d`` the corner.

    Raises
    ------
    numpy.linalg.LinAlgError
        Where ``p`` is a pole (the dynamics block is singular).
    """
    pv = np.asarray(p, dtype=complex)
    S, x = rosenbrock_state(R, pv.reshape(-1))
    h = np.einsum("kj,kj->k", S[:, -1, :-1], x) + S[:, -1, -1]
    return complex(h[0]) if pv.ndim == 0 else h.reshape(pv.shape)


def rosenbrock_state(R: np.ndarray, p: np.ndarray, robust: bool = False
                     ) -> tuple[np.ndarray, np.ndarray]:
    """``R(p)`` at each point and the state ``x`` of a unit input.

    Parameters
    ----------
    R : numpy.ndarray
        ``(3, N, N)``, constant first; input column last.
    p : numpy.ndarray
        ``(K,)`` points.
    robust : bool, default False
        At a pole give an infinite state, and solve a structurally singular
        system (``S_theta = I_E = 0``: theta_bar does not respond) in least
        squares, instead of raising.

    Returns
    -------
    S : numpy.ndarray
        ``(K, N, N)``: ``R(p)``.
    x : numpy.ndarray
        ``(K, N - 1)``: the solution of the dynamics rows with the input 1.

    Raises
    ------
    numpy.linalg.LinAlgError
        Where ``p`` is a pole and ``robust`` is false.
    """
    S = (R[0][None] + p[:, None, None] * R[1][None]
         + (p * p)[:, None, None] * R[2][None])
    if robust:
        return S, _solve(S[:, :-1, :-1], -S[:, :-1, -1], R)
    return S, np.linalg.solve(S[:, :-1, :-1], -S[:, :-1, -1:])[..., 0]


def _structurally_singular(R: np.ndarray) -> bool:
    """Whether the dynamics block of ``R(p)`` is singular at every ``p``.

    Rank-deficient at two generic points.
    """
    out = True
    for pt in (0.7318 + 1.1931j, -0.4127 + 2.3374j):
        A = R[0, :-1, :-1] + pt * R[1, :-1, :-1] + pt * pt * R[2, :-1, :-1]
        sv = np.linalg.svd(A, compute_uv=False)
        out &= bool(len(sv) and sv[-1] <= 1e-13 * sv[0])
    return out


def _solve(A: np.ndarray, b: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Solve the stacked systems ``A x = b``.

    At a pole (a singular ``A``) the response is infinite; a structurally
    singular system (e.g. ``S_theta = I_E = 0``: theta_bar does not respond)
    takes the least-squares solution.
    """
    try:
        return np.linalg.solve(A, b[..., None])[..., 0]
    except np.linalg.LinAlgError:
        pass
    structural = _structurally_singular(R)
    out = np.empty(b.shape, dtype=complex)
    for k in range(len(A)):
        try:
            if structural:
                raise np.linalg.LinAlgError
            out[k] = np.linalg.solve(A[k], b[k])
        except np.linalg.LinAlgError:
            out[k] = (np.linalg.lstsq(A[k], b[k], rcond=None)[0] if structural
                      else np.full(b.shape[1], np.inf + 0j))
    return out
