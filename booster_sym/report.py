"""What the command line prints: derivation summaries and vehicle analyses.

Pure functions from engine results to JSON-ready dicts and text tables.
"""

from __future__ import annotations

import math

from booster_sym.model import BoosterModel
from booster_sym.numeric import MODELS, Fig2Values

__all__ = ["derive_json", "derive_text", "analyze_json", "analyze_text",
           "evaluate_vehicle"]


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
    from booster_sym.eliminate import equation_summary_A2
    from booster_sym.relating import relating_functions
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

    from booster_sym.eliminate import equation_summary_A2
    from booster_sym.relating import relating_functions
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
    """Evaluate a :class:`booster_sym.vehicle.Vehicle` with a model level.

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


def _pair(z: complex) -> list[float]:
    return [float(z.real), float(z.imag)]


def _as_model(vehicle, level: str) -> BoosterModel:
    if isinstance(vehicle, BoosterModel):
        return vehicle
    return BoosterModel(vehicle, level)


def _zeros(model: BoosterModel, precision: int | None):
    return model.zeros_mpmath(precision) if precision is not None else model.zero_set()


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
    """
    bm = _as_model(vehicle, model)
    f = bm.fig2()
    z = _zeros(bm, precision)
    steps = bm.locus() if bm.n_modes else []
    cases = bm.cases()
    return {
        "vehicle": bm.name,
        "level": bm.level,
        "model": bm.level,
        "I_E": f.I_E,
        "S_theta": f.S_theta,
        "omega_z0_sq": f.omega_z0_sq,
        "modes": [{"mode": M.i, "a_bar": M.a_bar, "l_i": M.l,
                   "omega_z_sq": M.omega_z_sq, "S_q": M.S_q,
                   "resonance": M.resonance,
                   "case": c.case, "case_note": c.note,
                   "poles": [_pair(z) for z in M.poles]}
                  for M, c in zip(f.modes, cases, strict=True)],
        "poles": [_pair(z) for z in f.poles],
        "nozzle_poles": [_pair(z) for z in f.nozzle_poles],
        "zeros": z.pairs(),
        "zeros_method": z.method,
        "zeros_max_residual": float(z.residuals.max(initial=0.0)),
        "zeros_at_infinity": z.infinite,
        "steps": [{"mode": s.mode, "K": s.K, "criterion": s.criterion,
                   "k": s.k, "criterion_monic": s.criterion_monic,
                   "cancelled": [_pair(c) for c in s.common],
                   "zeros": [_pair(c) for c in s.zeros]} for s in steps],
        "warnings": list(f.warnings),
    }


def _g(x: float | None) -> str:
    return "-" if x is None else f"{x:.6g}"


def analyze_text(vehicle, model: str = "simplified",
                 precision: int | None = None) -> str:
    """The ``analyze`` table of a vehicle (or :class:`BoosterModel`).

    Parameters
    ----------
    vehicle : Vehicle or BoosterModel
    model : {"simplified", "approximate"}
    precision : int, optional

    Returns
    -------
    str
    """
    bm = _as_model(vehicle, model)
    vehicle = bm.vehicle
    f = bm.fig2()
    zs = _zeros(bm, precision)
    steps = bm.locus() if bm.n_modes else []
    wz0 = math.sqrt(f.omega_z0_sq) if f.omega_z0_sq > 0 else None
    lines = [f"Vehicle: {vehicle.name}   ({vehicle.path})",
             f"Model:   {bm.level}", "",
             f"  S_theta = S_b[delta; theta'']  = {f.S_theta:.6g} 1/s^2",
             f"  I_E                           = {f.I_E:.6g} kg m^2",
             f"  omega_z0^2                    = {f.omega_z0_sq:.6g} (rad/s)^2"
             f"   omega_z0 = {_g(wz0)} rad/s", ""]
    cases = bm.cases()
    head = (f"  {'mode':>4} {'omega':>9} {'a_bar':>10} {'resonance':>10} "
            f"{'omega_z':>9} {'l_i':>10} {'S_q':>11} {'case':>5}")
    lines += [head, "  " + "-" * (len(head) - 2)]
    for M, m, c in zip(f.modes, vehicle.modes, cases, strict=True):
        wz = (math.sqrt(M.omega_z_sq) if M.omega_z_sq is not None
              and M.omega_z_sq > 0 else None)
        lines.append(f"  {M.i:>4} {m.omega:>9.4g} {M.a_bar:>10.6g} "
                     f"{_g(M.resonance):>10} {_g(wz):>9} {M.l:>10.4g} "
                     f"{M.S_q:>11.4g} {c.case or '-':>5}")
    lines += ["", "  poles of the booster relating functions (1/s):"]
    for z in f.poles:
        lines.append(f"    {z.real:+.6g} {z.imag:+.6g}j")
    lines.append("  nozzle poles: " + ", ".join(
        f"{z.real:+.5g}{z.imag:+.5g}j" for z in f.nozzle_poles))
    lines += ["", f"  zeros of (RF)_b[delta; delta_c''] ({zs.method}, max backward "
              f"error {zs.residuals.max(initial=0.0):.1e}):"]
    for c in zs.values:
        lines.append(f"    {c.real:+.6g} {c.imag:+.6g}j")
    for s in steps:
        base = list(s.included) or "rigid body"
        lines.append(f"  step: mode {s.mode} added to {base}"
                     f"  K = {s.K:+.4g} ({s.criterion} deg criterion)"
                     + (f", cancelled factor at {s.common[0].real:.4g}"
                        if len(s.common) else ""))
    if f.warnings:
        lines += ["", *("  note: " + w for w in f.warnings)]
    return "\n".join(lines)


def full_json(vehicle, input: str = "delta", output: str = "delta_c2") -> dict:
    """``analyze --model full --json``: poles and zeros of the unsimplified A-1."""
    model = BoosterModel(vehicle, "full", input, output=output)
    z, P = model.zero_set(), model.pole_set()
    return {"vehicle": vehicle.name, "level": "full", "model": "full", "input": input,
            "output": output,
            "poles": P.pairs(), "zeros": z.pairs(), "zeros_method": z.method,
            "poles_method": P.method,
            "zeros_max_residual": float(z.residuals.max(initial=0.0)),
            "poles_max_residual": float(P.residuals.max(initial=0.0))}


def full_text(vehicle, input: str = "delta", output: str = "delta_c2") -> str:
    """``analyze --model full``: readable poles and zeros."""
    d = full_json(vehicle, input, output)
    lines = [f"Vehicle: {vehicle.name}   ({vehicle.path})",
             f"Model:   full A-1 (no simplifying assumption), input {input}", "",
             f"  poles of {output}/{input} (max backward error "
             f"{d['poles_max_residual']:.1e}):"]
    lines += [f"    {re:+.6g} {im:+.6g}j" for re, im in d["poles"]]
    lines += ["", f"  zeros (max backward error {d['zeros_max_residual']:.1e}):"]
    lines += [f"    {re:+.6g} {im:+.6g}j" for re, im in d["zeros"]]
    return "\n".join(lines)
