"""Fig. 5 cases: which pole-zero pattern each bending mode falls into.

Hofmann & Kezer classify a mode by two signs (Fig. 5, Tables 1 and 2), with
``lambda_G = lambda_rg = lambda_ig``:

=====  ======================  =================================
case   lambda_G / phi_g        omega_i sqrt(a_bar_i) / omega_zi
=====  ======================  =================================
1      < 0                     < 1
2      > 0                     < 1
3      < 0                     > 1
4      > 0                     > 1
=====  ======================  =================================

``lambda_G/phi_g`` does not depend on how the mode shape is normalized; its
sign is the phase of the mode's motion seen by the gyro relative to the force
on the mode. The ratio says whether the thrust's transverse component (< 1)
or the nozzle's inertial reaction (> 1) dominates at the resonance. Where the
rate and integrating gyro slopes differ, the case is taken from the rate gyro
(Observations 2-3: the zeros proceed with ``lambda_rg``) and flagged.

Table 2 (where the zeros lie) is stated per case; the statements are tested
against the successive root locus in ``tests/numeric/test_locus.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from booster_sym.numeric.model import Model, as_model

__all__ = ["ModeCase", "mode_case", "mode_cases", "TABLE_2"]

TABLE_2 = {
    1: ("on the imaginary axis between omega_i sqrt(a_i) and 0",
        "on the imaginary axis between omega_z0 and omega_zi"),
    2: ("on the imaginary axis between omega_zi and omega_i sqrt(a_i)",
        "on the imaginary axis above omega_z0, or on the real axis"),
    3: ("both on the imaginary axis between omega_i sqrt(a_i) and omega_z0; or "
        "one in the RHP and one in the LHP below the greater of omega_i sqrt(a_i) "
        "and omega_z0; or both on the imaginary axis between omega_zi and 0", ""),
    4: ("on the imaginary axis between omega_i sqrt(a_i) and omega_zi",
        "on the imaginary axis above omega_z0, or on the real axis"),
}
"""Table 2: (zeros associated with the mode, tail-wags-dog zeros) per case.
'omega_0' of the print is read as infinity (erratum ``table2-omega-0``)."""


@dataclass(frozen=True)
class ModeCase:
    """The Fig. 5 case of one mode.

    Attributes
    ----------
    i : int
        Mode number.
    case : int or None
        1-4, or None where it is undefined (``lambda_rg = 0``, ``phi_g = 0``,
        ``l_i = 0``, ``a_bar_i <= 0``).
    slope_ratio : float
        ``lambda_rg_i / phi_g_i``.
    frequency_ratio : float or None
        ``omega_i sqrt(a_bar_i) / omega_zi``.
    note : str
        Why the case is undefined, or a caveat.
    """

    i: int
    case: int | None
    slope_ratio: float
    frequency_ratio: float | None
    note: str = ""

    @property
    def zeros_of_mode(self) -> str:
        """Table 2: where the zeros associated with the mode lie."""
        return TABLE_2[self.case][0] if self.case else ""

    @property
    def tail_wags_dog_zeros(self) -> str:
        """Table 2: where the booster's tail-wags-dog zeros lie."""
        return TABLE_2[self.case][1] if self.case else ""


def mode_case(model: Model, i: int, form: str | None = None) -> ModeCase:
    """Classify mode ``i`` of a vehicle into a Fig. 5 case.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    i : int
        Mode number (1-based).
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    ModeCase
        The case with the two ratios it is decided by, and a note where it is
        undefined or the gyro slopes differ.
    """
    m = as_model(model, form=form)
    M = m.fig2(warn=False).modes[i - 1]
    phi = float(m.mode_array("phi_g")[i - 1])
    lam_rg = float(m.mode_array("lambda_rg")[i - 1])
    lam_ig = float(m.mode_array("lambda_ig")[i - 1])
    slope = lam_rg / phi if phi != 0 else math.nan
    a_bar = M.a_bar
    wz_sq = M.omega_z_sq if M.omega_z_sq is not None else math.inf
    notes = []
    ratio = None
    if a_bar <= 0:
        notes.append("a_bar <= 0: no resonance")
    elif not math.isfinite(wz_sq) or wz_sq <= 0:
        notes.append("no real tail-wags-dog frequency (l_i = 0 or omega_zi^2 < 0)")
    else:
        ratio = M.resonance / math.sqrt(wz_sq)
    if lam_rg == 0:
        notes.append("mode not seen by the rate gyro")
    elif not math.isfinite(slope):
        notes.append("phi_g = 0: lambda_G/phi_g undefined")
    if lam_rg != lam_ig:
        notes.append("lambda_rg != lambda_ig: the cases assume equal slopes; "
                     "classified by the rate gyro")
    case = None
    if ratio is not None and lam_rg != 0 and math.isfinite(slope):
        case = {(True, True): 1, (False, True): 2, (True, False): 3,
                (False, False): 4}[(slope < 0, ratio < 1)]
    return ModeCase(i, case, slope, ratio, "; ".join(notes))


def mode_cases(model: Model, form: str | None = None) -> list[ModeCase]:
    """The case of every mode.

    Parameters
    ----------
    model : BoosterModel or mapping
        The vehicle (simplified or approximate level), or its value dict.
    form : {"exact", "approx"}, optional
        Fig. 2 form of a value dict.

    Returns
    -------
    list of ModeCase
        :func:`mode_case` of modes 1..n, in order.
    """
    m = as_model(model, form=form)
    return [mode_case(m, i) for i in range(1, m.n_modes + 1)]
