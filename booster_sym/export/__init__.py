"""Export the Fig. 2 relating functions to control-design tools and files.

For one vehicle at one model level (a :class:`~booster_sym.numeric.model.BoosterModel`
at ``"simplified"``: the exact Fig. 2 forms of A-2, or ``"approximate"``: the
paper's approximate forms) :func:`relating_models` gives the relating
functions as zero-pole-gain models :class:`ZPK` in the Laplace variable ``p``
(rad/s):

========================  ==================  ===========================
key                       function            units
========================  ==================  ===========================
``RF_theta_bar``          theta_bar / delta   rad/rad
``RF_q_1`` .. ``RF_q_n``  q_i / delta         m/rad
``PF_n``                  delta / delta_a     rad/rad
``RF_delta_c2``           delta_c'' / delta   rad/rad ((RF)_b of Eq. 1-1)
========================  ==================  ===========================

One concept per module:

:mod:`~booster_sym.numeric.zpk`
    The :class:`ZPK` value (immutable, named, conjugate-closed roots) and the
    layout of its roots; numpy only.
:mod:`~booster_sym.export.functions`
    :func:`relating_models`: the relating functions of a ``BoosterModel`` as
    ZPK (roots from the model, gains fitted at a test point).
:mod:`~booster_sym.export.convert`
    :func:`to_control` (``control.zpk``), :func:`to_scipy`
    (``scipy.signal.ZerosPolesGain``) and :func:`to_statespace` (a cascade of
    sections joined by ``control.series``).
:mod:`~booster_sym.export.symbolic`
    The sympy side: :func:`to_sympy` and :func:`symbolic_transfer_function`
    (imported on first use).
:mod:`~booster_sym.export.files`
    :func:`write_export`, :func:`load_export`, :func:`export_document`.

Improper functions
------------------
``RF_delta_c2`` has ``2n + 3`` zeros over ``2n + 2`` poles when
``SR_rd > 0``: it is improper by one (the rate gyro differentiates). Transfer
functions (python-control, scipy, sympy) represent it as it is; a state-space
model cannot, so :func:`to_statespace` raises a :class:`ValueError` for an
improper model unless asked for a roll-off: ``to_statespace(zpk, rolloff=tau)``
realizes ``zpk / (1 + tau p)`` (see :meth:`ZPK.with_rolloff`). The other
functions are biproper or strictly proper.

Accuracy of polynomial forms
----------------------------
Transfer-function objects (python-control, ``scipy.signal.ZerosPolesGain.to_tf``)
hold expanded polynomial coefficients, and the coefficients of
``RF_delta_c2`` span more decades the more modes there are. Poles and zeros
recomputed from them (python-control ``poles()``/``zeros()``) reproduce the
engine's to about ``1e-12`` for one or two modes (the tests require ``1e-9``
there), but lose accuracy with more modes (typically ``1e-11`` at eight modes,
``1e-6`` at twelve), and the polynomial frequency response near the lightly
damped resonances degrades alike. For many modes use the :class:`ZPK` values
or :func:`to_statespace`, which is built from a cascade of first- and
second-order sections and stays accurate to about ``1e-13`` for any number of
modes.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

from booster_sym.export.convert import to_control, to_scipy, to_statespace
from booster_sym.export.files import (
    FORMAT_NAME,
    FORMATS,
    ExportData,
    export_document,
    load_export,
    write_export,
)
from booster_sym.export.functions import relating_models
from booster_sym.numeric.zpk import ZPK

__all__ = [
    "ZPK",
    "ExportData",
    "FORMATS",
    "FORMAT_NAME",
    "relating_models",
    "to_control",
    "to_statespace",
    "to_scipy",
    "to_sympy",
    "symbolic_transfer_function",
    "export_document",
    "write_export",
    "load_export",
]

_SYMBOLIC = ("to_sympy", "symbolic_transfer_function")


def __getattr__(name: str) -> Any:
    """The sympy-side names, imported on first use (PEP 562)."""
    if name in _SYMBOLIC:
        value = getattr(import_module("booster_sym.export.symbolic"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_SYMBOLIC))
