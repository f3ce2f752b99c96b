"""Minimum-cost assignment (the Hungarian method), for matching roots.

A small, dependency-free replacement for
:func:`scipy.optimize.linear_sum_assignment` on the square cost matrices of
root matching (tens of roots): importing :mod:`scipy.optimize` costs more
than the whole analysis of a vehicle.
"""

from __future__ import annotations

import numpy as np

__all__ = ["linear_assignment", "pair_up", "follow_roots"]


def linear_assignment(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows and the columns assigned to them at minimum total cost.

    Parameters
    ----------
    cost : array_like of shape (n, m), n <= m
        Finite costs.

    Returns
    -------
    rows, cols : numpy.ndarray
        ``rows = arange(n)``; ``cols[i]`` is the column of row ``i``, as
        :func:`scipy.optimize.linear_sum_assignment` returns them.

    Notes
    -----
    Shortest augmenting paths with row and column potentials, O(n^2 m); the
    inner loop over columns is vectorized.
    """
    c = np.asarray(cost, dtype=float)
    n, m = c.shape
    if n > m:
        raise ValueError(f"need rows <= columns, got {c.shape}")
    if not np.all(np.isfinite(c)):
        raise ValueError("costs must be finite")
    u = np.zeros(n + 1)
    v = np.zeros(m + 1)
    owner = np.zeros(m + 1, dtype=int)  # owner[j]: row (1-based) of column j
    way = np.zeros(m + 1, dtype=int)
    for i in range(1, n + 1):
        owner[0] = i
        j0 = 0
        minv = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[j0] = True
            i0 = owner[j0]
            free = ~used[1:]
            cur = c[i0 - 1] - u[i0] - v[1:]
            better = free & (cur < minv[1:])
            minv[1:][better] = cur[better]
            way[1:][better] = j0
            cand = np.where(free, minv[1:], np.inf)
            j1 = int(np.argmin(cand)) + 1
            delta = cand[j1 - 1]
            u[owner[used]] += delta
            v[used] -= delta
            minv[1:][free] -= delta
            j0 = j1
            if owner[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            owner[j0] = owner[j1]
            j0 = j1
    cols = np.empty(n, dtype=int)
    for j in range(1, m + 1):
        if owner[j]:
            cols[owner[j] - 1] = j - 1
    return np.arange(n), cols


def pair_up(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The pairs of a rectangular matching at minimum total cost.

    The one root matcher: the shorter side is matched whole, the longer side's
    leftovers stay unpaired.

    Parameters
    ----------
    cost : array_like of shape (n, m)
        Finite costs (any ``n``, ``m``).

    Returns
    -------
    rows, cols : numpy.ndarray
        ``min(n, m)`` pairs: row ``rows[k]`` goes with column ``cols[k]``
        (``rows`` ascending where ``n <= m``, ``cols`` ascending otherwise).
    """
    c = np.asarray(cost, dtype=float)
    n, m = c.shape
    if n == 0 or m == 0:
        none = np.zeros(0, dtype=int)
        return none, none
    if n <= m:
        return linear_assignment(c)
    cols, rows = linear_assignment(c.T)
    return rows, cols


def follow_roots(prev: np.ndarray, new: np.ndarray) -> np.ndarray:
    """``new`` reordered to follow ``prev``: the branches of a root locus.

    Finite roots are paired at minimum total distance (:func:`pair_up`); a
    root that went to infinity leaves its branch ``nan``, and one that came
    back takes a free branch.

    Parameters
    ----------
    prev : numpy.ndarray
        The branches so far (``nan`` where a branch is at infinity).
    new : numpy.ndarray
        The roots at the next parameter value (non-finite ones ignored).

    Returns
    -------
    numpy.ndarray
        Complex, the length of ``prev``.
    """
    out = np.full(len(prev), np.nan + 0j)
    a = np.nonzero(np.isfinite(prev))[0]
    b = new[np.isfinite(new)]
    if not len(a) or not len(b):
        out[:len(b)] = b[:len(out)]
        return out
    # fewer roots now (one went to infinity): each new root one branch
    rows, cols = pair_up(np.abs(prev[a][:, None] - b[None, :]))
    out[a[rows]] = b[cols]
    left = [x for j, x in enumerate(b) if j not in set(cols)]
    free = [i for i in range(len(out)) if not np.isfinite(out[i])]
    for i, x in zip(free, left, strict=False):
        out[i] = x
    return out
