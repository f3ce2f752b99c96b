"""How much do the paper's simplifications cost? Models held against the full one.

A comparison is a reference :class:`~booster_sym.numeric.model.BoosterModel` (normally
the ``full`` level: the unsimplified A-1) and a list of models of the same
vehicle at other levels: ``simplified`` (exact A-2, all three assumptions),
``approximate`` (the paper's ≈ forms), or the full level with some of the
assumptions applied (one alone shows what it costs; :func:`default_levels`
gives the usual list). For each model the poles and zeros of
``delta_c''/delta`` are matched to the reference's (minimum-cost assignment)
and the relative error of each is reported, together with the largest gain and
phase error of the frequency response in a band around each bending mode
(``0.8 .. 1.25 x omega_i sqrt(a_bar_i)``, ``a_bar_i`` of the simplified level).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from booster_sym._base.assign import pair_up
from booster_sym.numeric.fig2 import ModelWarning
from booster_sym.numeric.model import BoosterModel, as_model

__all__ = ["ActuatorInput", "LevelResult", "actuator_levels", "compare_levels",
           "default_levels", "match",
           "band_errors", "band_response", "mode_resonances", "LEVELS", "ALONE",
           "compare_json", "compare_text"]

ALONE = ("aero", "thrust-coupling", "nozzle-coupling")
"""The assumptions applied one at a time to the full model by :func:`default_levels`."""

LEVELS = ("simplified", "approximate") + ALONE
"""The keys of ``compare_json(...)["levels"]`` for :func:`default_levels`, in
order (an assumption's name: the full model with it alone)."""


_ONE = {"what": "compare", "single": True, "deprecated": ("mapping",)}
"""How compare takes its input (:func:`~booster_sym.numeric.model.as_model`)."""


def _full_of(source: Any) -> BoosterModel:
    """The full-level model of ``source`` (a model of another level: its vehicle)."""
    model = as_model(source, "full", stacklevel=5, **_ONE)
    return model if model.level == "full" else model.with_level("full")


def default_levels(source: Any) -> list[BoosterModel]:
    """The models usually held against the full one.

    Parameters
    ----------
    source : Vehicle or BoosterModel
        The vehicle (a model of any level stands for its vehicle).

    Returns
    -------
    list of BoosterModel
        ``simplified``, ``approximate``, then the full level with each
        assumption of :data:`ALONE` alone (input ``delta``); their labels are
        ``"simplified"``, ``"approximate"``, ``"aero alone"``,
        ``"thrust-coupling alone"``, ``"nozzle-coupling alone"``.
    """
    model = as_model(source, "full", stacklevel=4, **_ONE)
    return [model.with_level("simplified"), model.with_level("approximate"),
            *(model.with_level("full", assumptions=(a,)) for a in ALONE)]


class ActuatorInput:
    """A simplified level seen from the actuator: ``(PF)_n (RF)_b``.

    The simplified levels relate ``delta_c''`` to the nozzle angle; from the
    actuator output ``delta_a`` their transfer is the level's ``(PF)_n``
    (Fig. 2, A2-5) in series: its poles are the booster's and the nozzle's,
    its zeros the booster's. The full A-1 with input ``delta_a`` (A1-9) is
    the reference it is held against; only on this input can the
    nozzle-coupling assumption show (with ``delta`` as the input A1-9 is not
    in the loop).

    Parameters
    ----------
    model : BoosterModel
        One vehicle at the simplified or approximate level.
    """

    input = "delta_a"

    def __init__(self, model: BoosterModel) -> None:
        if model.level == "full":
            raise ValueError("ActuatorInput wraps a simplified level; the full "
                             "level takes input='delta_a' itself")
        self.model = model
        self._pf_n = model.relating_function("PF_n")

    def __getattr__(self, name: str) -> Any:
        """Everything else is the wrapped model's."""
        return getattr(self.__dict__["model"], name)

    @property
    def label(self) -> str:
        """The wrapped level's label."""
        return self.model.label

    def zeros(self) -> np.ndarray:
        """The booster's zeros (``(PF)_n`` has none).

        Returns
        -------
        numpy.ndarray
        """
        return self.model.zeros()

    def poles(self) -> np.ndarray:
        """The booster's poles, then the nozzle's.

        Returns
        -------
        numpy.ndarray
        """
        f = self.model.fig2(warn=False)
        return np.concatenate([np.asarray(self.model.poles(), dtype=complex),
                               np.asarray(f.nozzle_poles, dtype=complex)])

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """``(PF)_n (RF)_b`` at ``p = j omega``.

        Parameters
        ----------
        omega : array_like
            Frequencies (rad/s).

        Returns
        -------
        numpy.ndarray
        """
        w = np.asarray(omega, dtype=float)
        return self._pf_n(1j * w) * self.model.frequency_response(w)


def actuator_levels(source: Any) -> tuple[BoosterModel, list]:
    """The reference and the models compared on the actuator input ``delta_a``.

    Parameters
    ----------
    source : Vehicle or BoosterModel

    Returns
    -------
    full : BoosterModel
        The full A-1 with input ``delta_a`` (the nozzle equation A1-9).
    models : list
        :class:`ActuatorInput` of ``simplified`` and ``approximate``, then the
        full level with input ``delta_a`` and each assumption of
        :data:`ALONE` alone.
    """
    model = as_model(source, "full", stacklevel=4, **_ONE)
    full = model.with_level("full", input="delta_a")
    return full, [ActuatorInput(model.with_level("simplified")),
                  ActuatorInput(model.with_level("approximate")),
                  *(model.with_level("full", input="delta_a", assumptions=(a,))
                    for a in ALONE)]


def match(ref: np.ndarray, other: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Assign each root of ``other`` to one of ``ref`` (rectangular assignment).

    Parameters
    ----------
    ref, other : array_like of complex
        Two lists of roots, of any lengths.

    Returns
    -------
    ref_k, other_k : numpy.ndarray
        The matched pairs at minimum total distance; unmatched roots of the
        longer list are left out.

    Notes
    -----
    The problem is rectangular in general:
    :func:`booster_sym._base.assign.pair_up`, the pairs in the order of
    ``ref`` (as :func:`scipy.optimize.linear_sum_assignment` gives them).
    """
    ref, other = np.asarray(ref, complex), np.asarray(other, complex)
    if len(ref) == 0 or len(other) == 0:
        return np.array([], complex), np.array([], complex)
    r, c = pair_up(np.abs(ref[:, None] - other[None, :]))
    order = np.argsort(r)
    return ref[r[order]], other[c[order]]


def _mode_pole_error(poles: np.ndarray, full_poles: np.ndarray, f: complex
                     ) -> float:
    """Relative error of the model's pole nearest ``f`` from the full one's.

    Relative to the full model's pole, or to the model's where that is 0
    (0 where both are); ``nan`` where either model has no pole.
    """
    if len(poles) == 0 or len(full_poles) == 0:
        return float("nan")
    mine = poles[np.argmin(np.abs(poles - f))]
    ref = full_poles[np.argmin(np.abs(full_poles - f))]
    scale = abs(ref) if ref != 0 else abs(mine)
    return float(abs(mine - ref) / scale) if scale > 0 else 0.0


def _rel(a, b):
    den = np.where(np.abs(a) > 0, np.abs(a), 1.0)
    return np.abs(a - b) / den


@dataclass(frozen=True)
class LevelResult:
    """One model against the reference (full) model.

    Attributes
    ----------
    level : str
        The model's label (``"simplified"``, ``"aero alone"``, ...).
    poles, zeros : numpy.ndarray
        The model's poles and finite zeros.
    pole_errors, zero_errors : numpy.ndarray
        Relative error per matched reference pole / zero.
    matched_poles, matched_zeros : numpy.ndarray
        The reference poles / zeros that were matched.
    band_gain_db, band_phase_deg : list of float
        Per mode: largest gain (dB) and phase (deg) difference in the band.
    mode_pole_errors : list of float
        Per mode: relative error of the mode's upper pole.
    model : BoosterModel or None
        The model compared.
    """

    level: str
    poles: np.ndarray
    zeros: np.ndarray
    pole_errors: np.ndarray
    zero_errors: np.ndarray
    matched_poles: np.ndarray
    matched_zeros: np.ndarray
    band_gain_db: list[float]
    band_phase_deg: list[float]
    mode_pole_errors: list[float]
    model: BoosterModel | None = field(default=None, repr=False, compare=False)

    def as_dict(self) -> dict:
        """JSON-ready form.

        Returns
        -------
        dict
            ``poles``, ``zeros``, ``zero_errors``, ``max_zero_error``,
            ``mode_pole_errors``, ``band_gain_db``, ``band_phase_deg``.
        """
        def pairs(z):
            return [[float(x.real), float(x.imag)] for x in z]

        return {"poles": pairs(self.poles), "zeros": pairs(self.zeros),
                "zero_errors": [{"full": [float(a.real), float(a.imag)],
                                 "rel_error": float(e)} for a, e in
                                zip(self.matched_zeros, self.zero_errors,
                                    strict=True)],
                "max_zero_error": float(self.zero_errors.max(initial=0.0)),
                "mode_pole_errors": self.mode_pole_errors,
                "band_gain_db": self.band_gain_db,
                "band_phase_deg": self.band_phase_deg}


def mode_resonances(model: BoosterModel) -> np.ndarray:
    """Each mode's resonance ``omega_i sqrt(max(a_bar_i, 1e-12))``.

    Parameters
    ----------
    model : BoosterModel
        One vehicle at any level; ``a_bar_i`` is always the simplified level's.

    Returns
    -------
    numpy.ndarray
        Shape ``(n_modes,)``, rad/s.
    """
    with warnings.catch_warnings():  # degenerate cases are not the band's concern
        warnings.simplefilter("ignore", ModelWarning)
        f = model.with_level("simplified").fig2()
    a_bar = np.array([M.a_bar for M in f.modes], dtype=float)
    return model.mode_array("omega") * np.sqrt(np.maximum(a_bar, 1e-12))


def band_response(model: BoosterModel, points: int = 40,
                  resonances: Sequence[float] | np.ndarray | None = None
                  ) -> list[np.ndarray]:
    """The model's response on the band ``0.8 .. 1.25 x`` each mode's resonance.

    The grid is geometric with an even number of points, so it never lands
    exactly on the resonance (a pole on the axis when the damping is zero).

    Parameters
    ----------
    model : BoosterModel
        One vehicle at any level.
    points : int
        Points per band (even).
    resonances : array_like, optional
        The band centres, one per mode (default :func:`mode_resonances` of
        ``model``); pass them to reuse one computation.

    Returns
    -------
    list of numpy.ndarray
        Per mode, the complex response on the band's grid.
    """
    if points % 2:
        raise ValueError("points must be even (the grid must avoid the resonance)")
    centres = mode_resonances(model) if resonances is None else resonances
    return [model.frequency_response(np.geomspace(0.8 * res, 1.25 * res, points))
            for res in np.asarray(centres, dtype=float)]


def band_errors(full: BoosterModel, model: BoosterModel, points: int = 40,
                full_band: list[np.ndarray] | None = None,
                resonances: Sequence[float] | np.ndarray | None = None
                ) -> tuple[list[float], list[float]]:
    """Largest gain and phase difference of ``model`` from ``full`` near each mode.

    Parameters
    ----------
    full : BoosterModel
        The reference.
    model : BoosterModel
        The model compared (same vehicle).
    points : int
        Points per band (see :func:`band_response`).
    full_band : list of numpy.ndarray, optional
        ``band_response(full, points, resonances)``, when the caller has it.
    resonances : array_like, optional
        The band centres (default :func:`mode_resonances` of ``full``).

    Returns
    -------
    gains_db, phases_deg : list of float
        Per mode; ``inf`` or ``nan`` where one response vanishes and the other
        does not (``null`` in :func:`compare_json`).
    """
    centres = mode_resonances(full) if resonances is None else resonances
    if full_band is None:
        full_band = band_response(full, points, centres)
    gains, phases = [], []
    for f, o in zip(full_band, band_response(model, points, centres), strict=True):
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            ratio = np.where((f == 0) & (o == 0), 1.0 + 0j, o / f)
            gain = np.abs(20 * np.log10(np.abs(ratio)))
            phase = np.abs(np.degrees(np.angle(ratio)))
        gains.append(float(np.max(gain)))
        phases.append(float(np.max(phase)))
    return gains, phases


def compare_levels(full: Any, models: Sequence[BoosterModel] | None = None
                   ) -> dict[str, LevelResult | dict]:
    """Poles, zeros and band errors of every model against the full one.

    Parameters
    ----------
    full : BoosterModel or Vehicle
        The reference, normally the ``full`` level (a Vehicle gives its full
        model; a values dict is deprecated).
    models : sequence of BoosterModel, optional
        Models of the same vehicle (default :func:`default_levels`).

    Returns
    -------
    dict
        ``{"full": {"poles", "zeros"}, model.label: LevelResult, ...}`` in the
        order of ``models``.

    Raises
    ------
    ValueError
        Two models with the same label, or one labelled ``"full"``, or a
        model of another number of modes.
    """
    full = as_model(full, "full", stacklevel=4, **_ONE)
    models = (default_levels(full) if models is None
              else [m if isinstance(m, ActuatorInput)
                    else as_model(m, "full", stacklevel=4, **_ONE) for m in models])
    labels = [m.label for m in models]
    for m in models:
        if labels.count(m.label) > 1 or m.label == "full":
            raise ValueError(f"compare_levels: model label {m.label!r} is not "
                             "unique (or is the reference's 'full')")
        if m.n_modes != full.n_modes:
            raise ValueError(f"compare_levels: {m.label!r} has {m.n_modes} modes, "
                             f"the reference {full.n_modes}")
    pf, zf = full.poles(), full.zeros()
    out: dict[str, LevelResult | dict] = {"full": {"poles": pf, "zeros": zf}}
    centres = mode_resonances(full)
    full_band = band_response(full, resonances=centres)
    upper = [M.poles[0] for M in full.with_level("simplified").fig2().modes]
    for model in models:
        z, P = model.zeros(), model.poles()
        mp_, op = match(pf, P)
        mz, oz = match(zf, z)
        g, ph = band_errors(full, model, full_band=full_band, resonances=centres)
        per_mode = [_mode_pole_error(P, pf, f) for f in upper]
        out[model.label] = LevelResult(model.label, P, z, _rel(mp_, op),
                                       _rel(mz, oz), mp_, mz, g, ph, per_mode,
                                       model)
    return out


def _json_key(result: LevelResult) -> str:
    """The ``compare --json`` key: an assumption alone by its name (as before)."""
    m = result.model
    if m is not None and m.level == "full" and len(m.assumptions) == 1:
        return m.assumptions[0]
    return result.level


def _json(name: str, res: Mapping[str, LevelResult | dict],
          notes: Sequence[str] = ()) -> dict:
    from booster_sym._base.jsondoc import strict_json

    full = res["full"]
    return strict_json({
        "vehicle": name,
        "full": {"poles": [[float(x.real), float(x.imag)] for x in full["poles"]],
                 "zeros": [[float(x.real), float(x.imag)] for x in full["zeros"]]},
        "levels": {_json_key(v): v.as_dict() for k, v in res.items()
                   if k != "full"},
        "warnings": list(notes)})


def _notes(full: BoosterModel) -> list[str]:
    """The vehicle's degenerate cases (the simplified level's Fig. 2 notes)."""
    return list(full.with_level("simplified").fig2(warn=False).warnings)


def compare_json(source: Any, models: Sequence[BoosterModel] | None = None
                 ) -> dict:
    """``booster-sym compare --json``.

    Parameters
    ----------
    source : Vehicle or BoosterModel
        The vehicle, or a model of it (the reference is its full level).
    models : sequence of BoosterModel, optional
        Default :func:`default_levels`.

    Returns
    -------
    dict
        ``vehicle`` (name), ``full`` (``poles``, ``zeros`` as ``[re, im]``),
        ``levels``: per model (an assumption alone under its name,
        e.g. ``"aero"``) :meth:`LevelResult.as_dict`, and ``warnings``.
        Strict JSON: an error that does not exist (a band where one response
        vanishes) is ``null``, named in ``warnings``
        (:func:`booster_sym.output.report.strict_json`).
    """
    full = _full_of(source)
    doc = _json(full.name, compare_levels(full, models), _notes(full))
    doc["input"] = "delta"
    if models is None:
        ref, others = actuator_levels(full)
        act = _json(full.name, compare_levels(ref, others), [])
        doc["actuator_input"] = {"input": "delta_a", "full": act["full"],
                                 "levels": act["levels"]}
    return doc


def _fmt(x: float, spec: str) -> str:
    """``x`` formatted, ``-`` where it is not finite."""
    return format(x, spec) if np.isfinite(x) else "-"


def compare_text(source: Any, models: Sequence[BoosterModel] | None = None
                 ) -> str:
    """``booster-sym compare``: a table per level.

    Parameters
    ----------
    source : Vehicle or BoosterModel
        As for :func:`compare_json`.
    models : sequence of BoosterModel, optional
        Default :func:`default_levels`.

    Returns
    -------
    str
    """
    from booster_sym._base.text import printable

    full = _full_of(source)
    lines = [f"Vehicle: {printable(full.name)}: model levels against the full A-1"]
    tables = [("input delta (nozzle angle)", compare_levels(full, models))]
    if models is None:
        ref, others = actuator_levels(full)
        tables.append(("input delta_a (actuator output, with the nozzle "
                       "equation A1-9; simplified levels: (PF)_n (RF)_b)",
                       compare_levels(ref, others)))
    for title, res in tables:
        lines += ["", f"  {title}",
                  f"  {'level':22s} {'max zero err':>12s} {'mode pole err':>26s} "
                  f"{'band gain dB':>24s} {'band phase deg':>24s}"]
        for label, r in res.items():
            if label == "full":
                continue
            v = r.as_dict()
            lines.append(
                f"  {label:22s} {_fmt(v['max_zero_error'], '.2e'):>12s} "
                f"{' '.join(_fmt(x, '.1e') for x in v['mode_pole_errors']):>26s} "
                f"{' '.join(_fmt(x, '.2f') for x in v['band_gain_db']):>24s} "
                f"{' '.join(_fmt(x, '.1f') for x in v['band_phase_deg']):>24s}")
    lines += ["", "  (errors relative to the full model on the same input; band = "
              "0.8..1.25 x each mode's resonance; an assumption 'alone' is applied "
              "to the full model; with delta as the input the nozzle equation A1-9 "
              "is not in the transfer, so 'nozzle-coupling alone' shows only on "
              "delta_a)"]
    return "\n".join(lines)
