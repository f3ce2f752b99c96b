"""Frequency bands, peaks and crossings: what the single and the batch loop share.

Model-free helpers on arrays: :func:`band_edges` files each mode's band,
:func:`peak_in_band` finds ``max |L(j omega)|`` in a band to rounding, and
:func:`bisect_rows` locates sign changes (gain and phase crossings) row by row.
:func:`booster_sym.feedback.verdicts.analyze_loop` uses them with one row,
:func:`booster_sym.feedback.loop_batch.batch_verdicts` with many.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["band_edges", "bisect_rows", "peak_in_band", "GOLDEN_STEPS"]


def band_edges(freq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each mode's band ``[lo, hi]``, per row.

    A mode's band reaches halfway (geometrically) to its neighbours, and
    from half the lowest mode's frequency to twice the highest's.

    Parameters
    ----------
    freq : numpy.ndarray
        ``(K, n)``: each row's mode frequencies (rad/s), any order.

    Returns
    -------
    lo, hi : numpy.ndarray
        ``(K, n)``, in the order of ``freq``.
    """
    K, n = freq.shape
    order = np.argsort(freq, axis=1)
    f = np.take_along_axis(freq, order, axis=1)
    lo_s, hi_s = np.empty_like(f), np.empty_like(f)
    if n:
        mids = np.sqrt(f[:, :-1] * f[:, 1:])
        lo_s[:, 0], lo_s[:, 1:] = f[:, 0] / 2, mids
        hi_s[:, -1], hi_s[:, :-1] = 2 * f[:, -1], mids
    lo, hi = np.empty_like(f), np.empty_like(f)
    np.put_along_axis(lo, order, lo_s, axis=1)
    np.put_along_axis(hi, order, hi_s, axis=1)
    return lo, hi


def bisect_rows(g, rows: np.ndarray, a: np.ndarray, b: np.ndarray,
                 steps: int = 80) -> np.ndarray:
    """A sign change of ``g(rows, x)`` on ``[a, b]``, elementwise, to rounding.

    The Illinois variant of regula falsi (superlinear on a smooth ``g``),
    with a bisection step where the secant leaves the bracket; the bracket
    always holds the sign change. An entry stops when its bracket is a few
    ulps wide or two successive iterates agree to rounding.

    Parameters
    ----------
    g : callable
        ``g(rows, x)``: one value per entry (the rows it belongs to, points).
    rows : numpy.ndarray
        The row of each entry.
    a, b : numpy.ndarray
        The brackets; ``g`` changes sign between them.
    steps : int, default 80
        At most this many iterations.

    Returns
    -------
    numpy.ndarray
        The sign change of each entry.
    """
    a, b = a.copy(), b.copy()
    fa, fb = g(rows, a), g(rows, b)
    x = np.full(len(a), np.nan)
    done = np.zeros(len(a), dtype=bool)
    for _ in range(steps):
        live = np.nonzero(~done)[0]
        if not len(live):
            break
        al, bl, fal, fbl = a[live], b[live], fa[live], fb[live]
        with np.errstate(all="ignore"):
            c = bl - fbl * (bl - al) / (fbl - fal)
        lo, hi = np.minimum(al, bl), np.maximum(al, bl)
        bad = ~np.isfinite(c) | (c <= lo) | (c >= hi)
        c = np.where(bad, 0.5 * (al + bl), c)
        fc = g(rows[live], c)
        same = np.sign(fc) == np.sign(fbl)
        a[live] = np.where(same, al, bl)
        fa[live] = np.where(same, fal * 0.5, fbl)  # Illinois: halve the stale end
        b[live], fb[live] = c, fc
        tol = 4e-16 * np.abs(c)
        stop = (fc == 0) | (np.abs(c - x[live]) <= tol) | (np.abs(bl - al) <= tol)
        x[live] = c
        done[live] = stop
    return np.where(np.isnan(x), 0.5 * (a + b), x)


GOLDEN_STEPS = 32
"""Golden-section steps of a band's peak (the bracket shrinks by 0.618 each)."""


def peak_in_band(f, rows: np.ndarray, w: np.ndarray, mag: np.ndarray,
                 lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The maximum of ``|L(j omega)|`` over ``[lo, hi]`` of each row.

    The grid's largest value inside the band, the band's two edges, and the
    grid maximum refined by golden-section search between its neighbours
    (clipped to the band): the peak of a resonance or at an edge to rounding,
    whatever the grid.

    Parameters
    ----------
    f : callable
        ``f(rows, x)`` is ``|L(j x)|`` at one frequency per row.
    rows : numpy.ndarray
        The rows (``(R,)``).
    w, mag : numpy.ndarray
        ``(R, F)``: each row's grid and ``|L|`` on it (sorted ``w``).
    lo, hi : numpy.ndarray
        ``(R,)`` band edges.

    Returns
    -------
    peak, at : numpy.ndarray
        ``(R,)``: the maximum and its frequency.
    """
    inside = (w >= lo[:, None]) & (w <= hi[:, None])
    m = np.where(inside, mag, -np.inf)
    j = np.argmax(m, axis=1)
    r = np.arange(len(rows))
    F = w.shape[1]
    a = np.where(j > 0, w[r, np.maximum(j - 1, 0)], lo)
    b = np.where(j < F - 1, w[r, np.minimum(j + 1, F - 1)], hi)
    a, b = np.maximum(a, lo), np.minimum(b, hi)
    g = 0.5 * (math.sqrt(5.0) - 1.0)
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = f(rows, x1), f(rows, x2)
    for _ in range(GOLDEN_STEPS):
        left = f1 >= f2  # the maximum is in [a, x2]
        b = np.where(left, x2, b)
        a = np.where(left, a, x1)
        x2n = np.where(left, x1, a + g * (b - a))
        x1n = np.where(left, b - g * (b - a), x2)
        f2n = np.where(left, f1, np.nan)
        f1n = np.where(left, np.nan, f2)
        need1, need2 = np.isnan(f1n), np.isnan(f2n)
        if need1.any():
            f1n[need1] = f(rows[need1], x1n[need1])
        if need2.any():
            f2n[need2] = f(rows[need2], x2n[need2])
        x1, x2, f1, f2 = x1n, x2n, f1n, f2n
    cand_x = np.stack([w[r, j], lo, hi, x1, x2], axis=1)
    cand_f = np.stack([np.where(np.isfinite(m[r, j]), m[r, j], -np.inf),
                       f(rows, lo), f(rows, hi), f1, f2], axis=1)
    cand_f = np.where(np.isfinite(cand_f), cand_f, -np.inf)
    best = np.argmax(cand_f, axis=1)
    return cand_f[r, best], cand_x[r, best]
