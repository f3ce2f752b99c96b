"""The zero-pole-gain model :class:`ZPK` and the layout of its roots.

A :class:`ZPK` is an immutable, named single-input single-output model in the
Laplace variable ``p`` (rad/s), ``H(p) = gain * prod(p - zeros) /
prod(p - poles)``, whose roots are held exactly closed under conjugation.
It is the value the exports carry; :func:`booster_sym.export.to_scipy` turns
it into a ``scipy.signal.ZerosPolesGain`` (which is mutable, unnamed, compares
by identity and evaluates only on the imaginary axis, so it is not used as the
value itself). The product form is evaluated with
:func:`numpy.polynomial.polynomial.polyvalfromroots`, never expanded.

This module needs only numpy.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.polynomial import polynomial as npoly

from booster_sym._base.jsondoc import pairs as _pairs

__all__ = ["ZPK", "split_roots", "conjugate_closed", "evaluation_point", "REAL_RTOL"]

REAL_RTOL = 1e-10
"""Real-axis tolerance: a root with ``|im| <= REAL_RTOL |z|`` is taken as real."""


@dataclass(frozen=True)
class ZPK:
    """A single-input single-output zero-pole-gain model in ``p`` (rad/s).

    ``H(p) = gain * prod(p - zeros) / prod(p - poles)``.

    Attributes
    ----------
    zeros : tuple of complex
        Finite zeros, closed under conjugation (real zeros first, then each
        complex pair as ``z, conj(z)`` with ``z.imag > 0``).
    poles : tuple of complex
        Poles, in the same layout.
    gain : float
        The real high-frequency gain ``k``.
    name : str
        Function name (``"RF_theta_bar"``, ``"RF_q_1"``, ``"PF_n"``,
        ``"RF_delta_c2"``) or ``""``.
    """

    zeros: tuple[complex, ...]
    poles: tuple[complex, ...]
    gain: float
    name: str = ""

    def __post_init__(self) -> None:
        """Store tuples of complex numbers and a float gain."""
        object.__setattr__(self, "zeros", tuple(complex(z) for z in self.zeros))
        object.__setattr__(self, "poles", tuple(complex(z) for z in self.poles))
        object.__setattr__(self, "gain", float(self.gain))

    @property
    def relative_degree(self) -> int:
        """``len(poles) - len(zeros)``; negative for an improper model."""
        return len(self.poles) - len(self.zeros)

    @property
    def is_proper(self) -> bool:
        """Whether the model has no more zeros than poles."""
        return self.relative_degree >= 0

    def __call__(self, pv: complex | np.ndarray) -> complex | np.ndarray:
        """Evaluate the product form at ``pv`` (a number or an array).

        Parameters
        ----------
        pv : complex or numpy.ndarray
            Point(s) of the complex ``p`` plane, rad/s.

        Returns
        -------
        complex or numpy.ndarray
            ``H(pv)``.
        """
        x = np.asarray(pv, dtype=complex)
        num = npoly.polyvalfromroots(x, np.asarray(self.zeros, dtype=complex))
        den = npoly.polyvalfromroots(x, np.asarray(self.poles, dtype=complex))
        out = self.gain * (num / den)
        return complex(out) if np.ndim(out) == 0 else out

    def with_rolloff(self, tau: float) -> ZPK:
        """Return ``self / (1 + tau p)``: one more pole at ``-1/tau``.

        Parameters
        ----------
        tau : float
            Roll-off time constant in s (> 0).

        Returns
        -------
        ZPK
            The rolled-off model (gain divided by ``tau``).
        """
        tau = float(tau)
        if not (math.isfinite(tau) and tau > 0):
            raise ValueError(f"rolloff time constant must be > 0, got {tau!r}")
        poles = conjugate_closed((*self.poles, -1.0 / tau))
        return ZPK(self.zeros, poles, self.gain / tau, self.name)

    def to_dict(self) -> dict[str, Any]:
        """``{"zeros": [[re, im], ...], "poles": [...], "gain": k}`` for JSON.

        Returns
        -------
        dict
            JSON-ready values (also a valid Python literal).
        """
        return {"zeros": _pairs(self.zeros), "poles": _pairs(self.poles),
                "gain": self.gain}


def split_roots(values: Iterable[complex]) -> tuple[list[float], list[complex]]:
    """Real roots and one member (``im > 0``) of each conjugate pair.

    Parameters
    ----------
    values : iterable of complex
        Roots closed under conjugation (to ``1e-6`` relative).

    Returns
    -------
    reals : list of float
        The real roots (``|im| <= REAL_RTOL |z|``), sorted.
    pairs : list of complex
        Per conjugate pair the mean of ``z`` and ``conj(w)`` (``z.imag > 0``),
        by increasing modulus.

    Raises
    ------
    ValueError
        If a root is not finite or the roots are not closed under conjugation.
    """
    reals: list[float] = []
    upper: list[complex] = []
    lower: list[complex] = []
    for z in values:
        z = complex(z)
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            raise ValueError(f"root {z!r} is not finite")
        if abs(z.imag) <= REAL_RTOL * abs(z):
            reals.append(z.real)
        elif z.imag > 0:
            upper.append(z)
        else:
            lower.append(z)
    if len(upper) != len(lower):
        raise ValueError("roots are not closed under complex conjugation")
    pairs: list[complex] = []
    for z in sorted(upper, key=abs):
        k = int(np.argmin([abs(z - w.conjugate()) for w in lower]))
        w = lower.pop(k)
        if abs(z - w.conjugate()) > 1e-6 * abs(z):
            raise ValueError(f"root {z!r} has no conjugate partner")
        pairs.append((z + w.conjugate()) / 2)
    return sorted(reals), pairs


def conjugate_closed(values: Iterable[complex]) -> tuple[complex, ...]:
    """Exactly conjugate-closed roots: real ones, then ``z, conj(z)`` pairs.

    Parameters
    ----------
    values : iterable of complex

    Returns
    -------
    tuple of complex
        The layout of :attr:`ZPK.zeros`.
    """
    reals, pairs = split_roots(values)
    out = [complex(r) for r in reals]
    for z in sorted(pairs, key=lambda w: (abs(w), w.imag)):
        out += [z, z.conjugate()]
    return tuple(out)


def evaluation_point(roots: Iterable[complex], scale: float) -> complex:
    """An off-axis point of modulus near ``scale`` far from every root.

    Candidates ``scale 2^k exp(j pi a)`` are tried from ``k = 0`` outwards;
    the first whose distance to the nearest root is at least half its modulus
    is taken (else the best one).

    Parameters
    ----------
    roots : iterable of complex
    scale : float
        Modulus of the first candidates (> 0).

    Returns
    -------
    complex
    """
    roots = list(roots)
    best, best_score = complex(scale, scale), -1.0
    for k in (0, 1, -1, 2, -2, 3, -3):
        for angle in (0.25, 0.75, 0.35, 0.65):
            pt = scale * 2.0**k * cmath.exp(1j * math.pi * angle)
            score = min((abs(pt - r) for r in roots), default=abs(pt)) / abs(pt)
            if score > best_score:
                best, best_score = pt, score
            if best_score >= 0.5:
                return best
    return best

