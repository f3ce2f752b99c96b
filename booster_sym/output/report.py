"""What the command line prints: derivation summaries and vehicle analyses.

Pure functions from engine results to JSON-ready dicts and text tables.

Every JSON document is strict JSON (:func:`strict_json`): a quantity that does
not exist (a degenerate but legal vehicle: ``a_bar_i = 0``, ``I_E = 0``,
``l_i = 0``, ...) is ``null``, and the document's ``warnings`` list names it
(``"modes[2]: a_bar_2 = 0: ..."``); no ``NaN`` or ``Infinity`` is ever
written. Text from the vehicle file (name, path) is shown with its control
characters escaped (:func:`booster_sym.output.latex.printable`).
"""

from __future__ import annotations

import math

from booster_sym._base.jsondoc import finite_or_none, strict_json
from booster_sym._base.jsondoc import pair as _pair
from booster_sym._base.text import printable
from booster_sym.numeric.fig2 import MODELS, Fig2Values
from booster_sym.numeric.model import BoosterModel, as_model

__all__ = ["derive_json", "derive_text", "analyze_json", "analyze_text",
           "evaluate_vehicle", "strict_json", "finite_or_none", "printable",
           "steps_json"]


def derive_json(n: int) -> dict:
    """The derivation for ``n`` modes as a JSON-ready dict.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    dict
        Keys: ``modes``; ``fig2`` and ``fig2_approx`` (``str()`` forms of the
        exact and approximate parameters); ``functions`` (relating
        functions); ``A2`` (label -> ``str()`` of the regenerated equation);
        ``history``.
    """
    from booster_sym.symbolic.eliminate import equation_summary_A2
    from booster_sym.symbolic.relating import relating_functions
    exact = relating_functions(n, "exact")
    approx = relating_functions(n, "approx")
    a2 = equation_summary_A2(n)
    return {
        "modes": n,
        "fig2": {k: str(v) for k, v in exact.parameters().items()},
        "fig2_approx": {k: str(v) for k, v in approx.parameters().items()},
        "functions": {k: str(v) for k, v in exact.functions().items()},
        "A2": {e.label: str(e.as_eq()) for e in a2.equations},
        "history": list(a2.history),
    }


def derive_text(n: int) -> str:
    """The derivation for ``n`` modes as readable text.

    Parameters
    ----------
    n : int
        Number of bending modes.

    Returns
    -------
    str
    """
    import sympy as sp

    from booster_sym.symbolic.eliminate import equation_summary_A2
    from booster_sym.symbolic.relating import relating_functions
    exact = relating_functions(n, "exact")
    approx = relating_functions(n, "approx")
    a2 = equation_summary_A2(n)
    lines = [f"Equation Summary A-2 regenerated from A-1 ({n} bending modes)",
             "  steps: " + "; ".join(a2.history), ""]
    for e in a2.equations:
        lines.append(f"  ({e.label})  {sp.sstr(e.as_eq())}")
    lines += ["", "Fig. 2 relating parameters (exact  |  paper's approximate form)"]
    ap = approx.parameters()
    for k, v in exact.parameters().items():
        lines.append(f"  {k:14s} = {sp.sstr(v)}")
        if sp.simplify(v - ap[k]) != 0:
            lines.append(f"  {'':14s} ≈ {sp.sstr(ap[k])}")
    return "\n".join(lines)


def evaluate_vehicle(vehicle, model: str = "simplified") -> Fig2Values:
    """Evaluate a :class:`booster_sym.inputs.vehicle.Vehicle` with a model level.

    Parameters
    ----------
    vehicle : Vehicle
    model : {"simplified", "approximate"}

    Returns
    -------
    Fig2Values
    """
    if model not in MODELS:
        raise ValueError(f"model must be one of {sorted(MODELS)}, got {model!r}")
    return BoosterModel(vehicle, model).fig2()


def _bounds(what: str, roots) -> dict:
    """The error-bound keys of a root set (None where not computed).

    Absolute bounds (1/s), the largest relative bound and the
    ill-conditioning flag.
    """
    b = getattr(roots, "error_bounds", None)
    if b is None:
        return {f"{what}_error_bound": None,
                f"{what}_max_relative_error_bound": None,
                f"{what}_ill_conditioned": None}
    rel = roots.relative_error_bounds
    return {f"{what}_error_bound": [finite_or_none(float(x)) for x in b],
            f"{what}_max_relative_error_bound": finite_or_none(
                float(rel.max(initial=0.0))),
            f"{what}_ill_conditioned": bool(roots.ill_conditioned)}


def _zeros(model: BoosterModel, precision: int | None):
    return model.zeros_mpmath(precision) if precision is not None else model.zero_set()


def steps_json(steps: list) -> list[dict]:
    """The ``steps`` of ``analyze --json``: one object per locus step.

    Parameters
    ----------
    steps : list of booster_sym.numeric.locus.LocusStep

    Returns
    -------
    list of dict
        ``mode``, ``K``, ``criterion``, ``k``, ``criterion_monic``,
        ``cancelled``, ``zeros`` (``null`` where a gain does not exist).
    """
    return [{"mode": s.mode, "K": finite_or_none(s.K), "criterion": s.criterion,
             "k": finite_or_none(s.k), "criterion_monic": s.criterion_monic,
             "cancelled": [_pair(c) for c in s.common],
             "zeros": [_pair(c) for c in s.zeros]} for s in steps]


def _notes(f: Fig2Values, steps: list, zeros=None) -> list[str]:
    """The document's warnings: the Fig. 2 cases, the locus steps', the zeros'."""
    out = list(f.warnings)
    for s in steps:
        out += [n for n in s.notes if n not in out]
    out += [n for n in getattr(zeros, "notes", ()) if n not in out]
    return out


def _max_residual(z) -> float | None:
    """The largest backward error of the zeros; None where there is no zero set."""
    if getattr(z, "identically_zero", False):
        return None
    return float(z.residuals.max(initial=0.0))


def analyze_json(vehicle, model: str = "simplified",
                 precision: int | None = None) -> dict:
    """The ``analyze --json`` object of a vehicle.

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
    model : {"simplified", "approximate"}
        The level (ignored when a :class:`BoosterModel` is given).
    precision : int, optional
        Decimal digits of the mpmath zeros.

    Returns
    -------
    dict
        Strict JSON (:func:`strict_json`): ``null`` where a quantity does not
        exist, named in ``warnings`` -- ``omega_z0_sq`` where ``I_E = 0``;
        a mode's ``omega_z_sq`` where ``l_i = 0``, ``S_q`` where
        ``a_bar_i = 0``, ``resonance`` where ``a_bar_i <= 0``, ``case``
        where undefined; a step's ``K`` where ``a_bar_j = 0`` or
        ``S_theta = 0``, ``criterion`` where ``K`` is null or 0,
        ``criterion_monic`` where ``k`` is null or 0. ``table1``: the phase
        in degrees of lag at each singularity of (RF)_b/(1 + SR_rd p)
        (:func:`booster_sym.numeric.phases.singularity_phases`).
    """
    bm = as_model(vehicle, model)
    f = bm.fig2()
    z = _zeros(bm, precision)
    steps = bm.locus() if bm.n_modes else []
    cases = bm.cases()
    doc = {
        "vehicle": bm.name,
        "level": bm.level,
        "model": bm.level,
        "I_E": f.I_E,
        "S_theta": f.S_theta,
        "omega_z0_sq": finite_or_none(f.omega_z0_sq),
        "modes": [{"mode": M.i, "a_bar": M.a_bar, "l_i": M.l,
                   "omega_z_sq": finite_or_none(M.omega_z_sq),
                   "S_q": finite_or_none(M.S_q),
                   "resonance": finite_or_none(M.resonance),
                   "case": c.case, "case_note": c.note,
                   "poles": [_pair(z) for z in M.poles]}
                  for M, c in zip(f.modes, cases, strict=True)],
        "poles": [_pair(z) for z in f.poles],
        "nozzle_poles": [_pair(z) for z in f.nozzle_poles],
        "zeros": z.pairs(),
        "zeros_method": z.method,
        "zeros_max_residual": _max_residual(z),
        **_bounds("zeros", z),
        "zeros_at_infinity": z.infinite,
        "steps": steps_json(steps),
        "table1": _table1(bm),
        "warnings": _notes(f, steps, z),
    }
    return strict_json(doc)


def _table1(bm: BoosterModel) -> dict | None:
    """Table 1's phases at the singularities (:mod:`booster_sym.numeric.phases`)."""
    from booster_sym.numeric.phases import singularity_phases

    return singularity_phases(bm).to_json()


def _g(x: float | None, fmt: str = ".6g") -> str:
    """``x`` formatted, or ``-`` where it is None or not finite."""
    x = finite_or_none(x)
    return "-" if x is None else format(x, fmt)


def _sqrt(x: float | None) -> float | None:
    """``sqrt(x)`` for a finite ``x > 0``, else None."""
    x = finite_or_none(x)
    return math.sqrt(x) if x is not None and x > 0 else None


def _where(bm: BoosterModel) -> str:
    """``name   (path)`` of a model's vehicle, control characters escaped."""
    path = getattr(bm.vehicle, "path", None)
    return printable(bm.name) + (f"   ({printable(path)})" if path else "")


def analyze_text(vehicle, model: str = "simplified",
                 precision: int | None = None) -> str:
    """The ``analyze`` table of a vehicle (or :class:`BoosterModel`).

    A quantity that does not exist is shown as ``-``; the degenerate cases
    are not repeated here: they are issued as warnings
    (:class:`~booster_sym.numeric.fig2.ModelWarning`, which the command line
    prints once each on stderr).

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
    model : {"simplified", "approximate"}
    precision : int, optional

    Returns
    -------
    str
    """
    bm = as_model(vehicle, model)
    f = bm.fig2()
    zs = _zeros(bm, precision)
    steps = bm.locus() if bm.n_modes else []
    lines = [f"Vehicle: {_where(bm)}",
             f"Model:   {bm.level}", "",
             f"  S_theta = S_b[delta; theta'']  = {_g(f.S_theta)} 1/s^2",
             f"  I_E                           = {_g(f.I_E)} kg m^2",
             f"  omega_z0^2                    = {_g(f.omega_z0_sq)} (rad/s)^2"
             f"   omega_z0 = {_g(_sqrt(f.omega_z0_sq))} rad/s", ""]
    cases = bm.cases()
    head = (f"  {'mode':>4} {'omega':>9} {'a_bar':>10} {'resonance':>10} "
            f"{'omega_z':>9} {'l_i':>10} {'S_q':>11} {'case':>5}")
    lines += [head, "  " + "-" * (len(head) - 2)]
    omega = bm.mode_array("omega")
    for M, om, c in zip(f.modes, omega, cases, strict=True):
        lines.append(f"  {M.i:>4} {om:>9.4g} {_g(M.a_bar):>10} "
                     f"{_g(M.resonance):>10} {_g(_sqrt(M.omega_z_sq)):>9} "
                     f"{_g(M.l, '.4g'):>10} {_g(M.S_q, '.4g'):>11} "
                     f"{c.case or '-':>5}")
    lines += ["", "  poles of the booster relating functions (1/s):"]
    for z in f.poles:
        lines.append(f"    {z.real:+.6g} {z.imag:+.6g}j")
    lines.append("  nozzle poles: " + ", ".join(
        f"{z.real:+.5g}{z.imag:+.5g}j" for z in f.nozzle_poles))
    bound = ("" if zs.error_bounds is None else
             f", max relative error bound "
             f"{float(zs.relative_error_bounds.max(initial=0.0)):.1e}")
    lines += ["", f"  zeros of (RF)_b[delta; delta_c''] ({zs.method}, max backward "
              f"error {zs.residuals.max(initial=0.0):.1e}{bound}):"]
    if zs.ill_conditioned:
        lines.append("  note: zeros ill-conditioned (relative error bound > 1e-6)")
    for c in zs.values:
        lines.append(f"    {c.real:+.6g} {c.imag:+.6g}j")
    for s in steps:
        base = list(s.included) or "rigid body"
        crit = "-" if s.criterion is None else s.criterion
        lines.append(f"  step: mode {s.mode} added to {base}"
                     f"  K = {_g(s.K, '+.4g')} ({crit} deg criterion)"
                     + (f", cancelled factor at {s.common[0].real:.4g}"
                        if len(s.common) else ""))
    return "\n".join(lines)


def full_json(vehicle, input: str = "delta", output: str = "delta_c2") -> dict:
    """``analyze --level full --json``: poles and zeros of the unsimplified A-1.

    Parameters
    ----------
    vehicle : Vehicle
    input : {"delta", "delta_a"}
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}

    Returns
    -------
    dict
        Strict JSON (:func:`strict_json`), with a ``warnings`` list.
    """
    model = BoosterModel(vehicle, "full", input, output=output)
    z, P = model.zero_set(), model.pole_set()
    return strict_json({
        "vehicle": vehicle.name, "level": "full", "model": "full", "input": input,
        "output": output,
        "poles": P.pairs(), "zeros": z.pairs(), "zeros_method": z.method,
        "poles_method": P.method,
        "zeros_max_residual": float(z.residuals.max(initial=0.0)),
        "poles_max_residual": float(P.residuals.max(initial=0.0)),
        **_bounds("zeros", z), **_bounds("poles", P),
        "warnings": []})


def full_text(vehicle, input: str = "delta", output: str = "delta_c2") -> str:
    """``analyze --level full``: readable poles and zeros.

    Parameters
    ----------
    vehicle : Vehicle
    input : {"delta", "delta_a"}
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}

    Returns
    -------
    str
    """
    d = full_json(vehicle, input, output)
    where = printable(vehicle.name) + f"   ({printable(vehicle.path)})"
    lines = [f"Vehicle: {where}",
             f"Model:   full A-1 (no simplifying assumption), input {input}", "",
             f"  poles of {output}/{input} (max backward error "
             f"{_g(d['poles_max_residual'], '.1e')}):"]
    lines += [f"    {_g(re, '+.6g')} {_g(im, '+.6g')}j" for re, im in d["poles"]]
    lines += ["", f"  zeros (max backward error {_g(d['zeros_max_residual'], '.1e')}):"]
    lines += [f"    {_g(re, '+.6g')} {_g(im, '+.6g')}j" for re, im in d["zeros"]]
    return "\n".join(lines)
