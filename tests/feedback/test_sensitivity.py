"""Sensitivities of the zeros and margins against finite differences.

The second route is always the quantity itself, recomputed by the engine on a
perturbed vehicle: the zeros by ``BoosterModel.from_values(...).zeros()``
(matched to the nominal ones by nearest), the phase and gain margins by
``analyze_loop`` on the perturbed loop. The attenuation of a gain-stabilized
mode is the maximum of ``|L(j omega)|`` over the band; ``analyze_loop``
reports the maximum on its grid (whose point follows the pole, not the peak:
its value is the peak's to ~1e-11 dB, its derivative is not), so the test
takes the maximum of the engine's ``loop.open_loop`` refined by a bounded
scalar search from the grid's.

Central differences with Richardson extrapolation (steps ``h`` and ``h/2``,
``h = 2e-4`` relative: truncation ~h^4, rounding ~1e-16 * conditioning / h).
The comparison is of ``theta dX/dtheta`` (the change of ``X`` per unit
relative change of ``theta``), to ``RTOL`` of it plus an absolute floor
``ATOL`` times the quantity's own scale.
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from booster_sym.cli import sensitivity as cli_sensitivity
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.sensitivity import (
    _LoopJets,
    fig2_jacobian,
    margin_sensitivities,
    parameter_names,
    ranked,
    sensitivity_document,
    zero_sensitivities,
)
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import find_controller
from booster_sym.inputs.vehicle import VehicleError, builtin_vehicle
from booster_sym.numeric.compiled import fig2
from booster_sym.numeric.model import BoosterModel

H = 2e-4
RTOL = 1e-5
ATOL = 1e-8


def richardson(f, values: dict, name: str):
    """``theta df/dtheta`` by central differences, Richardson-extrapolated.

    ``f(values)`` returns a dict of numbers (or None); the result is a dict of
    the keys defined at all four points.
    """
    theta = values[name]
    h = H * abs(theta) if theta else H

    def at(step):
        v = dict(values)
        v[name] = theta + step
        return f(v)

    pts = {s: at(s * h) for s in (1.0, -1.0, 0.5, -0.5)}
    out = {}
    for key in pts[1.0]:
        vals = [pts[s].get(key) for s in (1.0, -1.0, 0.5, -0.5)]
        if any(x is None for x in vals):
            continue
        d1 = (vals[0] - vals[1]) / (2 * h)
        d2 = (vals[2] - vals[3]) / h
        out[key] = (4 * d2 - d1) / 3 * (theta if theta else 1.0)
    return out


# ----------------------------------------------------------------------
# zeros


def zeros_of(level: str, nominal: np.ndarray):
    """The zeros of a perturbed vehicle, each matched to the nearest nominal."""
    def f(values):
        z = BoosterModel.from_values(values, level).zeros()
        return {k: z[np.argmin(np.abs(z - z0))] for k, z0 in enumerate(nominal)}

    return f


def check_zeros(model: BoosterModel, names=None) -> float:
    """Compare every zero derivative with finite differences; the worst error."""
    zs = zero_sensitivities(model, names)
    values = model.values()
    f = zeros_of(model.level, zs.zeros)
    w = float(model.reference_frequency())
    worst = 0.0
    for a, name in enumerate(zs.parameters):
        fd = richardson(f, values, name)
        theta = values[name] if values[name] else 1.0
        for k, z in enumerate(zs.zeros):
            assert zs.reasons[k] is None, zs.reasons[k]
            an = theta * zs.derivatives[k, a]
            err = abs(fd[k] - an)
            tol = RTOL * abs(an) + ATOL * max(abs(z), w)
            assert err <= tol, (name, k, z, an, fd[k])
            worst = max(worst, err / (abs(an) + ATOL * max(abs(z), w)))
    return worst


@pytest.mark.parametrize("vehicle,level", [
    ("example", "simplified"), ("example", "approximate"),
    ("greensite_t072", "simplified"), ("greensite_t072", "approximate"),
    ("rigid", "simplified")])
def test_zero_derivatives_match_finite_differences(vehicle, level) -> None:
    model = BoosterModel(builtin_vehicle(vehicle), level)
    check_zeros(model)


@pytest.mark.parametrize("form", ["exact", "approx"])
def test_the_symbolic_jacobian_is_that_of_the_compiled_model(form) -> None:
    # the derivatives sympy took, against central differences of the engine's
    # own compiled Fig. 2 model (booster_sym.numeric.compiled.fig2)
    jac = fig2_jacobian(form)
    model = fig2(form)
    values = builtin_vehicle("example").values()
    b = [values[k] for k in jac.booster_arguments]
    m = [values[f"{k}_2"] for k in jac.mode_arguments]
    args = b + m
    rj = np.reshape(jac.rigid(*b), (len(jac.rigid_outputs), len(b)))
    mj = np.reshape(jac.mode(*b, *m), (len(jac.mode_outputs), len(args)))
    ri = [model.rigid_outputs.index(k) for k in jac.rigid_outputs]
    mi = [model.mode_outputs.index(k) for k in jac.mode_outputs]
    for c, x in enumerate(args):
        h = 1e-4 * abs(x)

        def f(step, c=c):
            a = list(args)
            a[c] += step
            return (np.array(model.rigid(*a[:len(b)]))[ri],
                    np.array(model.mode(*a))[mi])

        (rp, mp), (rm, mm), (rp2, mp2), (rm2, mm2) = (f(h), f(-h), f(h / 2),
                                                      f(-h / 2))
        fd_r = (4 * (rp2 - rm2) / h - (rp - rm) / (2 * h)) / 3
        fd_m = (4 * (mp2 - mm2) / h - (mp - mm) / (2 * h)) / 3
        scale_r = np.abs(np.array(model.rigid(*b))[ri]) / abs(x)
        scale_m = np.abs(np.array(model.mode(*args))[mi]) / abs(x)
        if c < len(b):
            assert np.all(np.abs(fd_r - rj[:, c]) <= 1e-8 * scale_r + 1e-300)
        assert np.all(np.abs(fd_m - mj[:, c]) <= 1e-8 * scale_m + 1e-300)


def test_a_stale_jacobian_entry_is_rebuilt(tmp_path, monkeypatch) -> None:
    from booster_sym.numeric import cache

    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path))
    fig2_jacobian.cache_clear()
    try:
        first = fig2_jacobian("approx")
        (path,) = tmp_path.glob("fig2-approx-jacobian-*.py")
        body = path.read_text().partition("\n")[2]
        assert "SOURCE_VERSION = '" in body
        cache.store_source(path, body.replace("SOURCE_VERSION = '",
                                              "SOURCE_VERSION = 'old"))
        fig2_jacobian.cache_clear()
        again = fig2_jacobian("approx")
        assert "SOURCE_VERSION = 'old" not in path.read_text()
        b = [float(k + 2) for k in range(len(first.booster_arguments))]
        assert again.rigid(*b) == first.rigid(*b)
    finally:
        fig2_jacobian.cache_clear()


def test_an_aerodynamic_constant_does_not_move_the_zeros() -> None:
    # the simplified levels do not contain the aerodynamics (first assumption)
    model = BoosterModel(builtin_vehicle("example"))
    zs = zero_sensitivities(model, ["CNa_qS", "V"])
    assert np.all(zs.derivatives == 0)
    check_zeros(model, ["CNa_qS", "V"])


def test_relative_sensitivity_is_logarithmic() -> None:
    model = BoosterModel(builtin_vehicle("example"))
    zs = zero_sensitivities(model, ["T", "omega_2"])
    theta = np.array([model.values()[n] for n in zs.parameters])
    want = zs.derivatives * theta / np.abs(zs.zeros)[:, None]
    assert np.allclose(zs.relative, want, rtol=1e-15, atol=0)


def test_a_multiple_zero_has_no_derivative_and_strict_json() -> None:
    # three identical modes: their denominator squared divides the numerator
    values = builtin_vehicle("example").values()
    for i in (2, 3):
        for k in ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig"):
            values[f"{k}_{i}"] = values[f"{k}_1"]
    model = BoosterModel.from_values(values, name="triple")
    zs = zero_sensitivities(model)
    multiple = [k for k, r in enumerate(zs.reasons) if r is not None]
    assert len(multiple) == 4 and all("multiple zero" in zs.reasons[k]
                                      for k in multiple)
    assert all(zs.derivative(k, "T") is None for k in multiple)
    doc = sensitivity_document(model)
    text = json.dumps(doc, allow_nan=False)
    assert all(doc["zeros"][k]["derivatives"] is None for k in multiple)
    assert sum("multiple zero" in w for w in doc["warnings"]) == 4
    assert "NaN" not in text
    # the simple zeros of the same vehicle still agree with finite differences
    simple = [k for k, r in enumerate(zs.reasons) if r is None]
    f = zeros_of("simplified", zs.zeros)
    fd = richardson(f, values, "T")
    for k in simple:
        an = values["T"] * zs.derivatives[k, zs.parameters.index("T")]
        assert abs(fd[k] - an) <= RTOL * abs(an) + ATOL * abs(zs.zeros[k])


# ----------------------------------------------------------------------
# margins


def refined_peak_db(loop: Loop, analysis: dict, band) -> float:
    """``20 log10 max |L(j omega)|`` over ``band``, refined from the grid's."""
    w, h = analysis["grid"], np.abs(analysis["response"])
    lo, hi = band
    inside = np.nonzero((w >= lo) & (w <= hi))[0]
    j = int(inside[np.argmax(h[inside])])
    a = w[j - 1] if j - 1 >= inside[0] else lo
    b = w[j + 1] if j + 1 <= inside[-1] else hi
    res = minimize_scalar(lambda x: -abs(loop.open_loop(1j * x)), bounds=(a, b),
                          method="bounded", options={"xatol": 1e-14 * b})
    peak = max(-res.fun, abs(loop.open_loop(1j * a)), abs(loop.open_loop(1j * b)))
    return 20 * math.log10(peak)


def margins_of(controller, level: str):
    """Every margin of the perturbed vehicle's loop, by name (None: absent)."""
    def f(values):
        loop = Loop(BoosterModel.from_values(values, level), controller)
        a = analyze_loop(loop)
        r = a["rigid"]
        out = {"rigid.phase_margin_deg": r.phase_margin_deg,
               "rigid.gain_margin_db": r.gain_margin_db,
               "rigid.gain_margin_lower_db": r.gain_margin_lower_db,
               "high_frequency.gain_margin_db": a["high_frequency"]["gain_margin_db"]}
        for m in a["modes"]:
            out[f"mode_{m.mode}.phase_margin_deg"] = m.phase_margin_deg
            out[f"mode_{m.mode}.gain_margin_db"] = m.gain_margin_db
            out[f"mode_{m.mode}.attenuation_db"] = (
                -refined_peak_db(loop, a, m.band) if m.stabilization == "gain"
                else None)
        return out

    return f


def check_margins(loop: Loop, names=None) -> tuple[float, int]:
    """Compare every margin derivative with finite differences.

    Returns the worst scaled error and the number of derivatives compared.
    """
    ms = margin_sensitivities(loop, names)
    values = loop.model.values()  # a controller's SR_rd replaces it again
    f = margins_of(loop.controller, loop.model.level)
    defined = [m for m in ms if m.derivatives is not None]
    assert defined
    worst, count = 0.0, 0
    for name in defined[0].derivatives:
        fd = richardson(f, values, name)
        theta = values[name] if values[name] else 1.0
        for m in defined:
            if m.margin not in fd:
                continue
            an = theta * m.derivatives[name]
            err = abs(fd[m.margin] - an)
            tol = RTOL * abs(an) + ATOL * max(abs(m.value), 1.0)
            assert err <= tol, (m.margin, name, an, fd[m.margin])
            worst = max(worst, err / (abs(an) + ATOL * max(abs(m.value), 1.0)))
            count += 1
    return worst, count


LOOPS = [("example", "example", "simplified"),
         ("example", "example", "approximate"),
         ("greensite_t072", "greensite_t072", "simplified"),
         ("greensite_t072", "greensite_t072", "approximate"),
         ("example", "greensite_t072", "simplified")]


@pytest.mark.parametrize("vehicle,controller,level", LOOPS)
def test_margin_derivatives_match_finite_differences(vehicle, controller,
                                                     level) -> None:
    loop = Loop(BoosterModel(builtin_vehicle(vehicle), level),
                find_controller(controller))
    _, count = check_margins(loop)
    assert count > 30


def test_every_margin_of_analyze_loop_is_there() -> None:
    loop = Loop(BoosterModel(builtin_vehicle("example")),
                find_controller("greensite_t072"))
    a = analyze_loop(loop)
    ms = {m.margin: m for m in margin_sensitivities(loop, ["T"], analysis=a)}
    assert ms["rigid.phase_margin_deg"].value == a["rigid"].phase_margin_deg
    for m in a["modes"]:
        for k in ("phase_margin_deg", "gain_margin_db", "attenuation_db"):
            assert ms[f"mode_{m.mode}.{k}"].value == getattr(m, k)
    # this loop is unstable in mode 1: a negative phase margin, differentiated
    pm = ms["mode_1.phase_margin_deg"]
    assert pm.value < 0 and pm.derivatives is not None
    # the grid's attenuation is the refined peak's (the grid holds the pole's
    # damped frequency, near which the peak is)
    m3 = a["modes"][2]
    assert m3.stabilization == "gain"
    assert abs(m3.attenuation_db + refined_peak_db(loop, a, m3.band)) < 1e-6
    absent = [m for m in ms.values() if m.value is None]
    assert absent and all(m.derivatives is None and m.reason for m in absent)


def test_an_attenuation_peak_at_the_band_edge_moves_with_the_edge() -> None:
    # modes 2 and 3 barely sensed: mode 2's largest loop gain is at the lower
    # edge of its band (the geometric mean of the mode 1 and 2 frequencies)
    values = builtin_vehicle("example").values()
    values.update(lambda_ig_2=1e-4, lambda_rg_2=-1e-4, lambda_ig_3=1e-4,
                  lambda_rg_3=1e-4)
    loop = Loop(BoosterModel.from_values(values, name="edge"),
                find_controller("example"))
    a = analyze_loop(loop)
    att = {m.margin: m for m in margin_sensitivities(loop, ["T"], analysis=a)}
    m2 = att["mode_2.attenuation_db"]
    assert m2.frequency == a["modes"][1].band[0] and m2.derivatives is not None
    _, count = check_margins(loop)
    assert count > 100


def test_a_controllers_SR_rd_makes_the_vehicles_irrelevant() -> None:
    loop = Loop(BoosterModel(builtin_vehicle("greensite_t072")),
                find_controller("greensite_t072"))
    assert loop.controller.SR_rd is not None
    for m in margin_sensitivities(loop, ["SR_rd"]):
        if m.derivatives is not None:
            assert m.derivatives["SR_rd"] == 0.0


def test_the_loop_function_is_the_engines() -> None:
    for vehicle, controller, level in LOOPS:
        loop = Loop(BoosterModel(builtin_vehicle(vehicle), level),
                    find_controller(controller))
        p = 1j * np.geomspace(0.1, 300, 50) + 0.01
        mine = _LoopJets(loop, ()).at(p, bare=True).v
        assert np.allclose(mine, loop.open_loop(p), rtol=1e-10, atol=0)


@settings(max_examples=5, deadline=None, derandomize=True)
@given(st.lists(st.floats(-0.05, 0.05), min_size=28, max_size=28),
       st.lists(st.integers(0, 27), min_size=3, max_size=3, unique=True))
def test_perturbed_vehicles_agree_with_finite_differences(scale, picks) -> None:
    nominal = builtin_vehicle("example").values()
    keys = parameter_names(BoosterModel(builtin_vehicle("example")))
    values = dict(nominal)
    for k, s in zip(keys, scale, strict=True):
        values[k] = nominal[k] * (1 + s)
    model = BoosterModel.from_values(values, name="perturbed")
    names = [keys[i] for i in picks]
    check_zeros(model, names)
    check_margins(Loop(model, find_controller("example")), names)


# ----------------------------------------------------------------------
# ranking, parameters, command line


def test_ranked_is_sorted_and_leaves_out_the_undefined() -> None:
    loop = Loop(BoosterModel(builtin_vehicle("example")), find_controller("example"))
    zs = zero_sensitivities(loop.model)
    ms = margin_sensitivities(loop)
    rows = ranked(zs, ms)
    mags = [abs(r.relative) for r in rows]
    assert mags == sorted(mags, reverse=True)
    assert {r.kind for r in rows} == {"zero", "margin"}
    assert not any(r.margin == "mode_1.attenuation_db" for r in rows)
    assert all(r.value.imag >= 0 for r in rows if r.kind == "zero")
    assert ranked(zs, ms, top=5) == rows[:5]
    m = next(x for x in ms if x.margin == "rigid.phase_margin_deg")
    r = next(x for x in rows if x.margin == m.margin and x.parameter == "T")
    assert r.relative == pytest.approx(1520000.0 * m.derivatives["T"] / m.value,
                                       rel=1e-14)


def test_unknown_parameter_is_one_line_naming_it() -> None:
    model = BoosterModel(builtin_vehicle("example"))
    with pytest.raises(VehicleError) as err:
        zero_sensitivities(model, ["T", "lambda_rg_4"])
    text = str(err.value)
    assert "'lambda_rg_4'" in text and "\n" not in text
    assert text.startswith("<built-in:example>: parameters: unknown parameter")
    with pytest.raises(VehicleError, match="'omega'"):
        parameter_names(model, ["omega"])
    with pytest.raises(VehicleError, match="no parameter given"):
        parameter_names(model, [])


def test_the_full_level_is_refused() -> None:
    with pytest.raises(ValueError, match="simplified"):
        zero_sensitivities(BoosterModel(builtin_vehicle("example"), "full"))


def _run(argv: list[str]) -> tuple[int, str]:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    cli_sensitivity.add_parser(sub, "vehicle TOML file")
    args = parser.parse_args(["sensitivity", *argv])
    vehicle = builtin_vehicle(args.vehicle or "example")
    out: list[str] = []

    def to_json(doc):
        return json.dumps(doc, allow_nan=False, indent=1)

    code = cli_sensitivity.run(args, vehicle, lambda fn, where="": fn(),
                               out.append, to_json)
    return code, "\n".join(out)


def test_cli_json_has_the_documented_keys() -> None:
    code, out = _run(["--controller", "example", "--parameters", "T, omega_1",
                      "--json"])
    assert code == 0
    doc = json.loads(out, parse_constant=lambda c: pytest.fail(c))
    assert {"vehicle", "level", "zeros", "margins", "ranked"} <= set(doc)
    assert doc["vehicle"] == "example" and doc["level"] == "simplified"
    assert doc["parameters"] == ["T", "omega_1"]
    zs = zero_sensitivities(BoosterModel(builtin_vehicle("example")),
                            ["T", "omega_1"])
    for k, z in enumerate(doc["zeros"]):
        assert complex(*z["zero"]) == zs.zeros[k]
        assert complex(*z["derivatives"]["omega_1"]) == zs.derivatives[k, 1]
    names = [m["margin"] for m in doc["margins"]]
    assert "mode_1.phase_margin_deg" in names and "rigid.phase_margin_deg" in names
    pm = doc["margins"][names.index("mode_1.phase_margin_deg")]
    assert set(pm["derivatives"]) == {"T", "omega_1"}
    assert all(set(r) >= {"margin", "parameter", "relative"} for r in doc["ranked"])
    mags = [abs(r["relative"]) for r in doc["ranked"]]
    assert mags == sorted(mags, reverse=True)


def test_cli_text_and_top() -> None:
    code, out = _run(["greensite_t072", "--controller", "greensite_t072",
                      "--level", "approximate", "--top", "3"])
    assert code == 0
    assert "at level approximate" in out and "margins: most sensitive" in out
    table = out.split("margins: most sensitive")[1].splitlines()[2:5]
    assert all("mode_1" in line or "rigid" in line or "high_frequency" in line
               for line in table)
    code, out = _run(["--parameters", "T"])
    assert code == 0 and "zeros of (RF)_b" in out and "margins" not in out


def test_cli_unknown_parameter_is_a_vehicle_error() -> None:
    # booster_sym.cli.app.main turns a VehicleError into one line and exit code 2
    with pytest.raises(VehicleError, match="unknown parameter 'zeta_9'"):
        _run(["--parameters", "T,zeta_9"])
