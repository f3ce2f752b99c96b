"""A :class:`~booster_sym.numeric.zpk.ZPK` as python-control and scipy objects.

:func:`to_scipy` gives a ``scipy.signal.ZerosPolesGain`` (the roots as they
are); :func:`to_control` a python-control ``TransferFunction`` built by
``control.zpk`` (``scipy.signal.zpk2tf`` expands the roots); both represent an
improper model (``RF_delta_c2`` with a rate gyro) as it is.

:func:`to_statespace` is a python-control ``StateSpace`` that stays accurate
for any number of modes: the model is split into first- and second-order
sections, each realized in a frequency-scaled, balanced controllable form and
the sections connected with ``control.series``. A realization of the expanded
polynomials (``TransferFunction`` -> ``ss``) loses accuracy with many modes
(see :mod:`booster_sym.export`), so it is not used.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from booster_sym.export.functions import signals
from booster_sym.numeric.zpk import ZPK, conjugate_closed, evaluation_point, split_roots

__all__ = ["to_control", "to_scipy", "to_statespace"]


def to_control(zpk: ZPK) -> Any:
    """Convert to a python-control ``TransferFunction``.

    Parameters
    ----------
    zpk : ZPK

    Returns
    -------
    control.TransferFunction
        ``control.zpk(zeros, poles, gain)``, i.e. ``gain * poly(zeros) /
        poly(poles)``, with named input and output; an improper model
        (``RF_delta_c2``) stays improper.

    Notes
    -----
    The polynomial coefficients are exact products of the roots, but roots
    recomputed from them (``poles()``, ``zeros()``) lose accuracy beyond two
    bending modes; see :mod:`booster_sym.export`.
    """
    import control

    inp, outp, _, _ = signals(zpk.name)
    return control.zpk(np.asarray(zpk.zeros, dtype=complex),
                       np.asarray(zpk.poles, dtype=complex), zpk.gain,
                       inputs=inp, outputs=outp, name=zpk.name or None)


def to_scipy(zpk: ZPK) -> Any:
    """Convert to ``scipy.signal.ZerosPolesGain`` (continuous time).

    Parameters
    ----------
    zpk : ZPK

    Returns
    -------
    scipy.signal.ZerosPolesGain
        ``.to_tf()`` works (improper models included); ``.to_ss()`` only for
        proper ones, and with the accuracy caveat of :mod:`booster_sym.export`.
    """
    from scipy import signal

    return signal.ZerosPolesGain(np.asarray(zpk.zeros, dtype=complex),
                                 np.asarray(zpk.poles, dtype=complex), zpk.gain)


def _monic(roots: tuple[complex, ...]) -> np.ndarray:
    """Real monic coefficients (highest power first) of conjugate-closed roots."""
    from scipy import signal

    return np.atleast_1d(np.asarray(signal.zpk2tf(list(roots), [], 1.0)[0],
                                    dtype=float))


def _sections(zs: tuple[complex, ...], ps: tuple[complex, ...]
              ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Pair zeros with poles into proper first/second-order sections.

    Returns ``(num, den)`` monic coefficient arrays (highest power first),
    ``len(num) <= len(den) <= 3``.
    """
    zr, zc = split_roots(zs)
    pr, pc = split_roots(ps)
    # pole sections: conjugate pairs, then real poles two by two
    den_roots: list[tuple[complex, ...]] = [(z, z.conjugate()) for z in pc]
    den_roots += [(complex(a), complex(b)) for a, b in zip(pr[::2], pr[1::2],
                                                          strict=False)]
    single_pole = [complex(pr[-1])] if len(pr) % 2 else []
    # zero units: conjugate pairs, then real zeros two by two
    num_units: list[tuple[complex, ...]] = [(z, z.conjugate()) for z in zc]
    num_units += [(complex(a), complex(b)) for a, b in zip(zr[::2], zr[1::2],
                                                          strict=False)]
    single_zero = [complex(zr[-1])] if len(zr) % 2 else []
    assigned: list[tuple[complex, ...] | None] = [None] * len(den_roots)

    def nearest_free(unit: tuple[complex, ...]) -> int:
        free = [j for j, a in enumerate(assigned) if a is None]
        if not free:
            raise ValueError("more zeros than poles: the model is improper")
        return min(free, key=lambda j: min(abs(z - q) for z in unit
                                           for q in den_roots[j]))

    for unit in sorted(num_units, key=lambda u: abs(u[0])):
        assigned[nearest_free(unit)] = unit
    out: list[tuple[np.ndarray, np.ndarray]] = []
    if single_zero and not single_pole:
        assigned[nearest_free(tuple(single_zero))] = tuple(single_zero)
        single_zero = []
    for roots_, unit in zip(den_roots, assigned, strict=True):
        out.append((_monic(unit or ()), _monic(roots_)))
    if single_pole:
        out.append((_monic(tuple(single_zero)), _monic(tuple(single_pole))))
    return out


def _section_ss(num: np.ndarray, den: np.ndarray, g: float, scale: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Scaled controllable-form realization of ``g num(p)/den(p)`` (monic den)."""
    order = len(den) - 1
    b = np.zeros(order + 1)
    b[order + 1 - len(num):] = num
    d = b[0]
    c = (b[1:] - d * den[1:])[::-1] * g  # constant first
    if order == 1:
        A = np.array([[-den[1]]])
        C = np.array([[c[0]]])
    else:
        a1, a0 = den[1], den[2]
        w = math.sqrt(abs(a0)) or abs(a1) or scale
        A = np.array([[0.0, w], [-a0 / w, -a1]])
        C = np.array([[c[0] / w, c[1]]])
    B = np.zeros((order, 1))
    B[-1, 0] = 1.0
    norm = float(np.abs(C).max())
    if norm > 0:
        beta = math.sqrt(norm)
        B, C = B * beta, C / beta
    return A, B, C, np.array([[g * d]])


def _cancel(zpk: ZPK, rtol: float) -> ZPK:
    """Remove pole-zero pairs closer than ``rtol`` (relative)."""
    zs, ps = list(zpk.zeros), list(zpk.poles)
    keep = []
    for z in zs:
        j = next((j for j, q in enumerate(ps)
                  if abs(z - q) <= rtol * max(abs(z), abs(q))), None)
        if j is None:
            keep.append(z)
        else:
            ps.pop(j)
    return ZPK(conjugate_closed(keep), conjugate_closed(ps), zpk.gain, zpk.name)


def to_statespace(zpk: ZPK, rolloff: float | None = None,
                  cancel_rtol: float = 1e-10) -> Any:
    """A minimal, well-conditioned python-control ``StateSpace`` realization.

    The model is split into first- and second-order sections (each complex
    pair of poles with the nearest pair of zeros, real roots two by two), each
    section realized in a frequency-scaled controllable form with its input
    and output vectors balanced and its gain normalized, and the sections
    connected in series (``control.series``). Pole-zero pairs that coincide to
    ``cancel_rtol`` are removed first, so the state dimension is the number of
    remaining poles.

    Parameters
    ----------
    zpk : ZPK
    rolloff : float, optional
        Time constant ``tau`` (s): realize ``zpk / (1 + tau p)`` instead. Needed
        for an improper model such as ``RF_delta_c2`` (``SR_rd > 0``).
    cancel_rtol : float, default 1e-10
        Relative distance below which a zero cancels a pole (``0``: only exact
        cancellations).

    Returns
    -------
    control.StateSpace
        With named input and output.

    Raises
    ------
    ValueError
        If the model is improper and no ``rolloff`` is given.
    """
    import control

    if rolloff is not None:
        zpk = zpk.with_rolloff(rolloff)
    zpk = _cancel(zpk, cancel_rtol)
    if not zpk.is_proper:
        raise ValueError(
            f"{zpk.name or 'model'} is improper ({len(zpk.zeros)} zeros, "
            f"{len(zpk.poles)} poles) and has no state-space form; pass "
            "rolloff=tau to export it times 1/(1 + tau p)")
    roots = [abs(r) for r in zpk.zeros + zpk.poles if r != 0]
    scale = float(np.exp(np.mean(np.log(roots)))) if roots else 1.0
    sections = _sections(zpk.zeros, zpk.poles)
    # normalize each section to unit modulus at an off-axis point of its own
    raw = []
    log_k = math.log(abs(zpk.gain)) if zpk.gain != 0 else 0.0
    for num, den in sections:
        rts = [abs(r) for r in np.roots(num)] + [abs(r) for r in np.roots(den)]
        s_scale = max([r for r in rts if r > 0], default=scale)
        pt = evaluation_point(list(np.roots(num)) + list(np.roots(den)), s_scale)
        mag = abs(np.polyval(num, pt) / np.polyval(den, pt))
        raw.append((num, den, 1.0 / mag))
        log_k += math.log(mag)
    share = math.exp(log_k / len(raw)) if raw else 0.0
    inp, outp, _, _ = signals(zpk.name)
    if not raw or zpk.gain == 0:
        return control.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)),
                          [[zpk.gain]], inputs=inp, outputs=outp,
                          name=zpk.name or None)
    parts = []
    for k, (num, den, g0) in enumerate(raw):
        g = g0 * share * (math.copysign(1.0, zpk.gain) if k == 0 else 1.0)
        parts.append(control.ss(*_section_ss(num, den, g, scale)))
    chain = control.series(*parts)  # parts[-1] * ... * parts[0]
    return control.ss(chain.A, chain.B, chain.C, chain.D, inputs=inp,
                      outputs=outp, name=zpk.name or None)
