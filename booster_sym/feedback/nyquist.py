"""The Nyquist count of any loop function, on the clockwise D-contour.

Model-free: :func:`nyquist_count` takes the loop function ``L(p)`` (evaluated
by linear solves, never from roots), its open-loop poles and zeros and a
frequency scale, and counts the counter-clockwise encirclements of ``-1``
(``N = P - Z``; the convention is stated in :mod:`booster_sym.feedback.closedloop`).
:class:`~booster_sym.feedback.loop.Loop` users reach it through
:func:`booster_sym.feedback.verdicts.analyze_loop`; :func:`_bisect` also
locates the crossings of the single loop's frequency response.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["NyquistCount", "nyquist_count"]

_AXIS_TOL = 1e-8
"""Open-loop poles with ``|Re p| <= _AXIS_TOL max(omega_ref, |p|)`` are on the axis."""

_INDENT = 1e-3
"""Largest indentation radius at an axis pole, relative to ``max(omega_ref, |p|)``."""

_MAX_TURN = math.pi / 6
"""Largest turn of ``1 + (PF)_bcs`` about 0 accepted between two samples."""

_GAIN_LIMIT = 1e9
"""Gain factors beyond ``1e9`` (or below ``1e-9``) are not resolved: a crossing
of the negative real axis at ``|(PF)_bcs| < 1e-9`` is rounding."""

_MAX_POINTS = 400_000
"""Samples per contour piece before the count is declared unconverged."""




@dataclass(frozen=True)
class NyquistCount:
    """The Nyquist encirclement count of one closed loop (:func:`nyquist`).

    Attributes
    ----------
    encirclements : int
        ``N``: counter-clockwise encirclements of ``-1`` by ``(PF)_bcs`` as
        ``p`` runs clockwise over the indented D-contour; ``N = P - Z``.
    winding : float
        The unrounded count (``encirclements`` is its nearest integer).
    open_loop_rhp_poles : int
        ``P``: open-loop poles with ``Re p > 0`` (off the axis).
    axis_poles : tuple of complex
        The open-loop poles on the imaginary axis (indented around, not in
        ``P``).
    indentation : tuple of float
        Radius (1/s) of the indentation at each distinct axis pole with
        ``Im p >= 0``.
    radius : float
        Radius ``R`` (1/s) of the right half-plane semicircle.
    min_distance : float
        Smallest ``|1 + (PF)_bcs|`` on the contour (0: a closed-loop root on
        it).
    points : int
        Samples of the upper half of the contour.
    converged : bool
        Every sample interval passed the refinement test, the count is within
        0.05 of an integer and the semicircle has no closed-loop root beyond
        it by the test of :func:`nyquist`.
    real_crossings : tuple of tuple
        ``(omega, value)`` where the plot crosses the negative real axis for
        ``p = j omega``, ``omega >= 0`` (``value < 0``, including ``omega = 0``
        when ``(PF)_bcs(0)`` is finite and negative, and ``omega = inf`` when
        ``(PF)_bcs`` tends to a negative constant); scaling ``S_oc`` by
        ``-1/value`` puts ``-1`` on the plot.
    unit_crossings : tuple of tuple
        ``(omega, value)`` where ``|(PF)_bcs(j omega)| = 1``, ``omega > 0``.
    notes : tuple of str
        What could not be checked.
    """

    encirclements: int
    winding: float
    open_loop_rhp_poles: int
    axis_poles: tuple[complex, ...]
    indentation: tuple[float, ...]
    radius: float
    min_distance: float
    points: int
    converged: bool
    real_crossings: tuple[tuple[float, float], ...]
    unit_crossings: tuple[tuple[float, complex], ...]
    notes: tuple[str, ...]

    @property
    def closed_loop_rhp_roots(self) -> int:
        """``Z = P - N``, the closed-loop roots in the right half-plane."""
        return self.open_loop_rhp_poles - self.encirclements

    @property
    def stable(self) -> bool:
        """Nyquist-stable: ``N = P`` (no closed-loop root inside the contour)."""
        return self.encirclements == self.open_loop_rhp_poles

    def gain_range(self) -> tuple[float, float]:
        """The factors on ``S_oc`` nearest 1 where the plot meets ``-1``.

        Returns
        -------
        lower, upper : float
            The largest crossing factor below 1 (0 if none) and the smallest
            above 1 (``inf`` if none): between them the count does not change.
            Factors beyond ``1e9`` or below ``1e-9`` (:data:`_GAIN_LIMIT`) are
            rounding and not counted.
        """
        ks = [-1.0 / v for _, v in self.real_crossings if v < 0]
        ks = [k for k in ks if 1 / _GAIN_LIMIT < k < _GAIN_LIMIT]
        lower = max((k for k in ks if k < 1), default=0.0)
        upper = min((k for k in ks if k > 1), default=math.inf)
        return lower, upper


def _midpoint(a: np.ndarray, b: np.ndarray, geometric: bool) -> np.ndarray:
    if not geometric:
        return 0.5 * (a + b)
    geo = (a > 0) & (b > 2 * a)
    return np.where(geo, np.sqrt(np.abs(a * b)), 0.5 * (a + b))


def _trace(L: Callable[[np.ndarray], np.ndarray], path: Callable[[np.ndarray],
           np.ndarray], t: np.ndarray, geometric: bool
           ) -> tuple[np.ndarray, np.ndarray, bool]:
    """Sample ``L(path(t))`` until ``1 + L`` turns little between samples.

    An interval is split while ``1 + L`` at its midpoint turns by more than
    :data:`_MAX_TURN` about 0 from either end, or lies further than a quarter
    of its smallest modulus from the chord.
    """
    t = np.unique(np.asarray(t, dtype=float))
    v = L(path(t))
    check = np.ones(len(t) - 1, dtype=bool)
    converged = True
    while check.any():
        i = np.nonzero(check)[0]
        a, b = t[i], t[i + 1]
        tm = _midpoint(a, b, geometric)
        vm = L(path(tm))
        fa, fb, fm = 1 + v[i], 1 + v[i + 1], 1 + vm
        with np.errstate(all="ignore"):
            turn = np.maximum(np.abs(np.angle(fm / fa)), np.abs(np.angle(fb / fm)))
            size = np.minimum(np.minimum(np.abs(fa), np.abs(fb)), np.abs(fm))
            bad = (turn > _MAX_TURN) | (np.abs(fm - 0.5 * (fa + fb)) > 0.25 * size)
        bad |= ~np.isfinite(fm)
        tiny = (b - a) <= 1e-13 * np.maximum(np.abs(a), np.abs(b)) + 1e-300
        if np.any(bad & tiny):
            converged = False
        bad &= ~tiny
        pos = i + np.arange(len(i)) + 1
        t = np.insert(t, i + 1, tm)
        v = np.insert(v, i + 1, vm)
        check = np.zeros(len(t) - 1, dtype=bool)
        check[pos - 1] = bad
        check[pos] = bad
        if len(t) > _MAX_POINTS:
            converged = False
            break
    return t, v, converged


def _bisect(g: Callable[[np.ndarray], np.ndarray], a: np.ndarray, b: np.ndarray,
            steps: int = 60) -> np.ndarray:
    """Elementwise bisection of a sign change of ``g`` on ``[a, b]``."""
    a, b = np.array(a, dtype=float), np.array(b, dtype=float)
    ga = np.sign(g(a))
    for _ in range(steps):
        c = 0.5 * (a + b)
        gc = np.sign(g(c))
        left = gc == ga
        a = np.where(left, c, a)
        b = np.where(left, b, c)
        if np.all(b - a <= 4e-16 * np.maximum(np.abs(a), np.abs(b))):
            break
    return 0.5 * (a + b)


def _axis_groups(poles: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Split poles into those on the imaginary axis and the rest."""
    tol = _AXIS_TOL * np.maximum(scale, np.abs(poles))
    on = np.abs(poles.real) <= tol
    return poles[on], poles[~on]


def nyquist_count(L: Callable[[np.ndarray], np.ndarray], poles: np.ndarray,
                  zeros: np.ndarray, w_ref: float, scale: float = 1.0
                  ) -> NyquistCount:
    """The Nyquist count of any loop function (the contour of :func:`nyquist`).

    Parameters
    ----------
    L : callable
        ``(PF)_bcs`` evaluated elementwise over an array of ``p`` (linear
        solves, not roots).
    poles : numpy.ndarray
        All open-loop poles of ``L`` (1/s).
    zeros : numpy.ndarray
        Its finite open-loop zeros (they limit the indentation radii).
    w_ref : float
        The problem's frequency scale (rad/s).
    scale : float, default 1.0
        A further frequency (rad/s) the semicircle must lie well beyond (the
        actuator's).

    Returns
    -------
    NyquistCount
    """
    poles = np.asarray(poles, dtype=complex)
    scale = max([w_ref, float(scale), 1.0] + [float(abs(x)) for x in poles])
    axis, off = _axis_groups(poles, w_ref)
    P = int(np.sum(off.real > 0))
    notes: list[str] = []

    # distinct axis poles with Im >= 0 and their indentation radii: small
    # enough to hold no other open-loop pole and no open-loop zero, and
    # |(PF)_bcs| > 10 on the whole circle, so that (Rouche) 1 + (PF)_bcs has
    # no zero inside: no closed-loop root is cut off by an indentation
    zeros = np.asarray(zeros, dtype=complex)
    zeros = zeros[np.isfinite(zeros)]
    centres: list[float] = []
    for w in sorted(float(abs(x.imag)) for x in axis):
        if w <= 100 * _AXIS_TOL * w_ref:
            w = 0.0  # the pole at the origin
        if not centres or w - centres[-1] > 100 * _AXIS_TOL * max(w_ref, w):
            centres.append(w)
    radii = []
    ring = np.exp(2j * np.pi * np.arange(64) / 64)
    for w in centres:
        c = 1j * w
        group = _AXIS_TOL * max(w_ref, w) * 100
        others = [abs(x - c) for x in poles if abs(x - c) > group]
        others += [abs(w - u) for u in centres if u != w]
        if w > 0:
            others.append(w)  # stay clear of the real axis
        rho = _INDENT * max(w_ref, w)
        if others:
            rho = min(rho, 0.01 * min(others))
        if len(zeros):
            rho = min(rho, 0.5 * float(np.min(np.abs(zeros - c))))
        floor = 1e-12 * max(w_ref, w)
        while rho > floor and not np.all(np.abs(L(c + rho * ring)) > 10):
            rho /= 10
        if not np.all(np.abs(L(c + rho * ring)) > 10):
            notes.append(f"axis pole at {w:.6g}j: |(PF)_bcs| not above 10 around "
                         f"it down to radius {rho:.3g} (a zero next to the pole)")
        worst = max((abs(x.real) for x in axis if abs(abs(x.imag) - w) <= rho),
                    default=0.0)
        if rho <= 10 * worst:
            notes.append(f"axis pole at {w:.6g}j: indentation radius {rho:.3g} "
                         f"is not well above its real part {worst:.3g}")
        radii.append(rho)

    # the semicircle: grow R until no closed-loop root can lie beyond it
    R = 1e3 * scale
    theta = np.linspace(0.0, np.pi / 2, 65)
    far_ok = False
    for _ in range(5):
        arc = L(R * np.exp(1j * theta))
        if np.all(np.isfinite(arc)) and (
                np.max(np.abs(arc)) < 0.5
                or np.max(np.abs(arc - arc[0])) < 0.25 * abs(1 + arc[0])):
            far_ok = True
            break
        R *= 10
    if not far_ok:
        notes.append(f"(PF)_bcs is not small on the semicircle |p| = {R:.3g}: "
                     "closed-loop roots may lie beyond the contour")

    # the pieces of the upper half contour: (path(t), initial t, geometric, kind)
    pieces: list[tuple[Callable, np.ndarray, bool, str]] = []
    start = 0.0
    if centres and centres[0] == 0.0:
        r0 = radii[0]
        pieces.append((lambda t, r0=r0: r0 * np.exp(1j * t),
                       np.linspace(0.0, np.pi / 2, 17), False, "indent"))
        start = r0
    bounds = [(w - r, w + r) for w, r in zip(centres, radii, strict=True) if w > 0]
    seg_lo = start
    near = [x for x in off if x.imag >= 0]
    for k, (lo, hi) in enumerate([*bounds, (R, R)]):
        grid = [seg_lo, lo]
        base_lo = max(seg_lo, 1e-6 * w_ref)
        if lo > base_lo:
            count = 1 + int(60 * np.log10(lo / base_lo))
            grid += list(np.geomspace(base_lo, lo, count))
        offsets = np.geomspace(1e-2, 1e3, 31)
        for x in near:
            sig = abs(x.real)
            grid += list(x.imag + sig * np.concatenate([[0.0], offsets, -offsets]))
        for w in centres:
            r = radii[centres.index(w)]
            grid += list(w + r * np.concatenate([np.geomspace(1, 1e4, 17),
                                                 -np.geomspace(1, 1e4, 17)]))
        g = np.asarray(grid)
        g = g[(g >= seg_lo) & (g <= lo)]
        pieces.append((lambda t: 1j * t, g, True, "axis"))
        if k < len(bounds):
            w = 0.5 * (lo + hi)
            r = 0.5 * (hi - lo)
            pieces.append((lambda t, w=w, r=r: 1j * w + r * np.exp(1j * t),
                           np.linspace(-np.pi / 2, np.pi / 2, 33), False, "indent"))
            seg_lo = hi
    pieces.append((lambda t, R=R: R * np.exp(1j * (np.pi / 2 - t)),
                   np.linspace(0.0, np.pi / 2, 33), False, "arc"))

    values, converged = [], far_ok
    real_crossings: list[tuple[float, float]] = []
    unit_crossings: list[tuple[float, complex]] = []
    points = 0
    for path, t0, geometric, kind in pieces:
        t, v, ok = _trace(L, path, t0, geometric)
        converged &= ok
        values.append(v)
        points += len(t)
        if kind != "axis":
            continue
        im = v.imag
        i = np.nonzero(np.sign(im[:-1]) * np.sign(im[1:]) < 0)[0]
        if len(i):
            wc = _bisect(lambda w: L(1j * w).imag, t[i], t[i + 1])
            vc = L(1j * wc).real
            real_crossings += [(float(a), float(b)) for a, b in zip(wc, vc,
                                                                    strict=True)
                               if b < 0]
        mag = np.abs(v) - 1
        i = np.nonzero(np.sign(mag[:-1]) * np.sign(mag[1:]) < 0)[0]
        if len(i):
            wc = _bisect(lambda w: np.abs(L(1j * w)) - 1, t[i], t[i + 1])
            unit_crossings += [(float(a), complex(b)) for a, b in zip(
                wc, L(1j * wc), strict=True)]
    if not (centres and centres[0] == 0.0):
        v0 = complex(L(np.array([0j]))[0])
        if np.isfinite(v0) and v0.real < 0:  # a real root through p = 0
            real_crossings.append((0.0, float(v0.real)))
    vR, v10R = (complex(x) for x in L(np.array([R, 10 * R], dtype=complex)))
    v_inf = (10 * v10R - vR) / 9  # (PF)_bcs(inf), removing the 1/p term
    if v_inf.real < 0 and abs(v10R - vR) <= 0.1 * abs(vR):  # a root via infinity
        real_crossings.append((math.inf, float(v_inf.real)))
    f = 1 + np.concatenate(values)
    if not np.all(np.isfinite(f)):
        converged = False
        notes.append(f"(PF)_bcs is not finite at {int(np.sum(~np.isfinite(f)))} "
                     "contour point(s) (a pole on the contour): the count skips "
                     "them")
        f = f[np.isfinite(f)]
    if len(f) < 2:
        f = np.ones(2, dtype=complex)
    winding = float(np.sum(np.angle(f[1:] / f[:-1])) / np.pi)
    count = int(round(winding))
    if abs(winding - count) > 0.05:
        converged = False
        notes.append(f"the winding {winding:.3f} is not near an integer")
    for end in (f[0], f[-1]):
        if abs(end.imag) > 1e-6 * abs(end):
            converged = False
            notes.append("1 + (PF)_bcs is not real where the contour meets the "
                         "real axis")
    if not converged:
        notes.append("the Nyquist count did not converge")
    return NyquistCount(count, winding, P, tuple(complex(x) for x in axis),
                        tuple(radii), float(R), float(np.min(np.abs(f))), points,
                        bool(converged), tuple(sorted(real_crossings)),
                        tuple(sorted(unit_crossings, key=lambda x: x[0])),
                        tuple(notes))
