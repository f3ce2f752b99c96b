"""What the tests share: random vehicles, root matching, running the CLI, files.

One module (no test module imports another): ``from helpers import ...``
(``tests/`` is on the path through ``conftest.py``). The benchmarks and the
derivations' random vehicles read it too.
"""

from __future__ import annotations

import copy
import functools
import inspect
import json
import math
import os
import random
import re
from pathlib import Path
from typing import Any

import mpmath
import numpy as np
import pytest
from hypothesis import strategies as st

from booster_sym.inputs.controller import Rational as _Rational
from booster_sym.inputs.vehicle import builtin_vehicle, load_vehicle
from booster_sym.numeric.fig2 import numeric_model

MODE_KEYS = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")


FULL_SYMBOLIC = pytest.mark.skipif(
    not os.environ.get("BOOSTER_SYM_SLOW"),
    reason="a multibody comparison beyond one mode (minutes): run with "
           "BOOSTER_SYM_SLOW=1; python -m derivations.summary_A1 checks n = 1..3")
"""Marks the multibody comparisons kept out of the default run (CI's 15 minutes)."""


def random_values(rng: np.random.Generator, n: int, aero: bool = False) -> dict:
    """A plausible random vehicle as ``{symbol name: float}`` for ``n`` modes."""
    v = {
        "T": rng.uniform(3e5, 3e6), "m": rng.uniform(2e4, 2e5),
        "I": rng.uniform(5e5, 2e7), "l_g": rng.uniform(4, 20),
        "m_n": rng.uniform(100, 1500), "l_n": rng.uniform(0.2, 1.5),
        "omega_n": rng.uniform(40, 120), "zeta_n": rng.uniform(0.2, 0.8),
        "SR_rd": rng.uniform(0.05, 1.0),
    }
    v["I_n"] = v["m_n"] * v["l_n"] ** 2 * rng.uniform(1.0, 3.0)
    for k in ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta"):
        v[k] = 0.0
    if aero:
        v.update(CNa_qS=-rng.uniform(1e6, 3e7), CD_qS=-rng.uniform(1e4, 3e5),
                 l_p=rng.uniform(-2, 8), V=rng.uniform(100, 1500),
                 a_x=rng.uniform(5, 40), g_cos_beta=rng.uniform(0, 9.8))
    omegas = np.sort(rng.uniform(10, 150, size=n))
    for i, om in enumerate(omegas, start=1):
        v[f"omega_{i}"] = float(om)
        v[f"zeta_{i}"] = rng.uniform(0, 0.03)
        v[f"phi_g_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.5, 2.5)
        v[f"lambda_g_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.02, 0.4)
        v[f"lambda_rg_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.01, 0.4)
        v[f"lambda_ig_{i}"] = rng.choice([-1, 1]) * rng.uniform(0.01, 0.4)
    return {k: float(x) for k, x in v.items()}


def n_modes_of(values: dict) -> int:
    return sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())


def reference_params(values: dict) -> dict:
    """Convert a value dict to the ``tests/reference_a1.py`` parameter layout."""
    out = {k: x for k, x in values.items() if not k[-1].isdigit()}
    out["modes"] = [{k: values[f"{k}_{i}"] for k in MODE_KEYS}
                    for i in range(1, n_modes_of(values) + 1)]
    return out


@st.composite
def vehicle_values(draw, n: int | None = None, aero: bool = False) -> dict:
    """Hypothesis strategy: random plausible vehicle value dicts."""
    if n is None:
        n = draw(st.integers(0, 4))
    seed = draw(st.integers(0, 2**32 - 1))
    return random_values(np.random.default_rng(seed), n, aero)


def printed_nozzle(f):
    """``f`` (a :mod:`booster_sym.feedback.closedloop` function) with
    ``actuator="nozzle"``
    unless given: the closed-loop tests written around the printed Fig. 2
    quadratic at every level (the default is now the level's own (PF)_n, see
    tests/test_loop.py)."""
    pos = list(inspect.signature(f).parameters).index("actuator")

    @functools.wraps(f)
    def g(*args, **kwargs):
        if len(args) <= pos:
            kwargs.setdefault("actuator", "nozzle")
        return f(*args, **kwargs)

    return g


# ----------------------------------------------------------------------
# roots


def match_roots(a, b) -> list[tuple[complex, complex]]:
    """Each root of ``a`` paired with the nearest unpaired root of ``b``."""
    a, b = list(np.asarray(list(a), dtype=complex)), list(np.asarray(list(b),
                                                                       dtype=complex))
    assert len(a) == len(b), (len(a), len(b))
    out = []
    for z in a:
        k = int(np.argmin([abs(z - y) for y in b]))
        out.append((z, b.pop(k)))
    return out


def worst_relative(ours, ref) -> float:
    """Max relative distance after matching each reference root to one of ours
    (absolute distance for a reference root at the origin)."""
    return max((abs(o - r) / (abs(r) if r != 0 else 1.0)
                for r, o in match_roots(ref, ours)), default=0.0)


def assert_roots_close(got, want, rtol: float) -> None:
    """As many finite roots in ``got`` as in ``want``, each of ``want`` near one.

    Near: within ``rtol max(|w|, 1)``.
    """
    got = np.asarray(got, dtype=complex)
    want = np.asarray(want, dtype=complex)
    got = got[np.isfinite(got)]
    assert len(got) == len(want), (got, want)
    for w in want:
        assert np.abs(got - w).min() <= rtol * max(abs(w), 1.0), (w, got)


# ----------------------------------------------------------------------
# the command line and its files


def _reject(token: str) -> None:
    raise ValueError(f"not strict JSON: {token}")


def strict_loads(text: str) -> Any:
    """``json.loads`` that refuses NaN, Infinity and -Infinity."""
    return json.loads(text, parse_constant=_reject)


def run(capsys, *argv: str) -> tuple[int, str, str]:
    from booster_sym.cli.app import main

    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def assert_refused(code: int, out: str, err: str, path: Path, field: str) -> None:
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert str(path) in lines[0] and f": {field}: " in lines[0], lines[0]
    assert "Traceback" not in err


def box_vehicle(rng: random.Random) -> dict:
    """A vehicle anywhere inside the box (every ratio log-uniform in its range)."""
    def r(lo: float, hi: float) -> float:
        return 10 ** rng.uniform(math.log10(lo), math.log10(hi))

    def signed(lo: float, hi: float) -> float:
        return 0.0 if rng.random() < 0.1 else rng.choice([-1, 1]) * r(lo, hi)

    n = rng.randint(0, 3)
    while True:
        om = [r(1e-4, 1e8) for _ in range(n)]
        SR = 0.0 if rng.random() < 0.15 else r(1e-8, 1e4)
        logs = [math.log10(x) for x in om] + ([-math.log10(SR)] if SR else [])
        w = 10 ** (sum(logs) / len(logs)) if logs else 1.0
        if all(1e-5 <= x / w <= 1e5 for x in om) and (
                SR == 0 or 1e-6 <= SR * w <= 1e6):
            break
    m, l_g = r(1e-20, 1e20), r(1e-4, 1e8)
    d: dict[str, Any] = {"name": "box", "m": m, "l_g": l_g, "SR_rd": SR}
    d["T"] = r(1e-10, 1e8) * m * l_g * w * w
    d["I"] = r(1e-6, 1e6) * m * l_g**2
    d["m_n"] = r(1e-12, 1e8) * m
    d["l_n"] = signed(1e-10 * l_g, 1e8 * l_g)
    d["I_n"] = r(1e-12, 1e8) * d["m_n"] * l_g**2
    d["omega_n"] = r(1e-6, 1e6) * w
    d["zeta_n"] = 0.0 if rng.random() < 0.1 else r(1e-6, 1e6)
    if rng.random() < 0.5:
        T = d["T"]
        d.update(CNa_qS=signed(1e-8 * T, 1e6 * T), CD_qS=signed(1e-8 * T, 1e6 * T),
                 l_p=signed(1e-8 * l_g, 1e6 * l_g),
                 V=abs(signed(1e-8 * l_g * w, 1e6 * l_g * w)),
                 a_x=signed(1e-8 * T / m, 1e6 * T / m),
                 g_cos_beta=signed(1e-8 * T / m, 1e6 * T / m))
    d["modes"] = []
    for o in om:
        while True:
            md = {"omega": o, "zeta": 0.0 if rng.random() < 0.15 else r(1e-6, 1e4),
                  "phi_g": signed(1e-8, 1e8),
                  **{k: signed(1e-8 / l_g, 1e6 / l_g)
                     for k in ("lambda_g", "lambda_rg", "lambda_ig")}}
            if abs(d["T"] * md["phi_g"] * md["lambda_g"] / (m * o * o)) <= 1e12:
                break
        d["modes"].append(md)
    return d


def toml_value(value: Any) -> str:
    """A TOML literal for a test value (numbers, strings, bools, arrays)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(type(value))


def to_toml(data: dict[str, Any]) -> str:
    """Serialize a vehicle dictionary; ``modes`` (a list of dicts) as [[modes]]."""
    lines = []
    modes = data.get("modes")
    for key, value in data.items():
        if (
            key == "modes"
            and isinstance(value, list)
            and value
            and all(isinstance(m, dict) for m in value)
        ):
            continue
        lines.append(f"{key} = {toml_value(value)}")
    if isinstance(modes, list) and modes and all(isinstance(m, dict) for m in modes):
        for mode in modes:
            lines.append("")
            lines.append("[[modes]]")
            lines.extend(f"{k} = {toml_value(v)}" for k, v in mode.items())
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------
# the numeric domain, restated from the README (test_domain, test_hostile)


BOOSTER = ("T", "m", "I", "l_g", "m_n", "l_n", "I_n", "omega_n", "zeta_n", "SR_rd")


AERO = ("CNa_qS", "CD_qS", "l_p", "V", "a_x", "g_cos_beta")


MODE = ("omega", "zeta", "phi_g", "lambda_g", "lambda_rg", "lambda_ig")


EXAMPLE = builtin_vehicle().to_dict()


def log_w(data: dict) -> float:
    """log10 of the reference frequency: geometric mean of omegas and 1/SR_rd."""
    logs = [math.log10(m["omega"]) for m in data.get("modes", [])]
    if data["SR_rd"] > 0:
        logs.append(-math.log10(data["SR_rd"]))
    return sum(logs) / len(logs) if logs else 0.0


def _lg(x: float) -> float | None:
    return None if x == 0 else math.log10(abs(x))


def hand_checks(data: dict) -> list[tuple[str, float | None, float, float]]:
    """``(field, log10 |quantity|, lo, hi)`` in the README's checking order."""
    d = {k: float(data.get(k, 0.0)) for k in BOOSTER + AERO}
    lw = log_w(data)
    modes = data.get("modes", [])

    def q(*terms: tuple[str, float, int]) -> float | None:
        total = 0.0
        for _, x, power in terms:
            if x == 0:
                return None
            total += power * math.log10(abs(x))
        return total

    def per_mode(field: str, fn, lo: float, hi: float) -> list:
        return [(f"modes[{i}].{field}", fn(m), lo, hi)
                for i, m in enumerate(modes, start=1)]

    T, m, I, l_g = d["T"], d["m"], d["I"], d["l_g"]
    out = [("m", _lg(m), 1e-20, 1e20), ("l_g", _lg(l_g), 1e-4, 1e8),
           ("SR_rd", _lg(d["SR_rd"]), 1e-8, 1e4)]
    out += per_mode("omega", lambda md: _lg(md["omega"]), 1e-4, 1e8)
    out += per_mode("omega", lambda md: math.log10(md["omega"]) - lw, 1e-5, 1e5)
    def with_w(power: int, *terms: tuple[str, float, int]) -> float | None:
        log = q(*terms)
        return None if log is None else log + power * lw

    out += [("SR_rd", with_w(1, ("", d["SR_rd"], 1)), 1e-6, 1e6),
            ("T", with_w(-2, ("", T, 1), ("", m, -1), ("", l_g, -1)), 1e-10, 1e8),
            ("I", q(("", I, 1), ("", m, -1), ("", l_g, -2)), 1e-6, 1e6),
            ("m_n", q(("", d["m_n"], 1), ("", m, -1)), 1e-12, 1e8),
            ("l_n", q(("", d["l_n"], 1), ("", l_g, -1)), 0.0, 1e8),
            ("I_n", q(("", d["I_n"], 1), ("", d["m_n"], -1), ("", l_g, -2)),
             1e-12, 1e8),
            ("omega_n", with_w(-1, ("", d["omega_n"], 1)), 1e-6, 1e6),
            ("zeta_n", _lg(d["zeta_n"]), 0.0, 1e6),
            ("CNa_qS", q(("", d["CNa_qS"], 1), ("", T, -1)), 0.0, 1e6),
            ("CD_qS", q(("", d["CD_qS"], 1), ("", T, -1)), 0.0, 1e6),
            ("l_p", q(("", d["l_p"], 1), ("", l_g, -1)), 0.0, 1e6),
            ("V", with_w(-1, ("", d["V"], 1), ("", l_g, -1)), 0.0, 1e6),
            ("a_x", q(("", d["a_x"], 1), ("", m, 1), ("", T, -1)), 0.0, 1e6),
            ("g_cos_beta", q(("", d["g_cos_beta"], 1), ("", m, 1), ("", T, -1)),
             0.0, 1e6)]
    out += per_mode("zeta", lambda md: _lg(md["zeta"]), 0.0, 1e4)
    out += per_mode("phi_g", lambda md: _lg(md["phi_g"]), 0.0, 1e8)
    out += per_mode("lambda_g", lambda md: q(("", md["lambda_g"], 1), ("", l_g, 1)),
                    0.0, 1e6)
    out += per_mode("lambda_g", lambda md: q(
        ("", T, 1), ("", md["phi_g"], 1), ("", md["lambda_g"], 1), ("", m, -1),
        ("", md["omega"], -2)), 0.0, 1e12)
    out += per_mode("lambda_rg", lambda md: q(("", md["lambda_rg"], 1), ("", l_g, 1)),
                    0.0, 1e6)
    out += per_mode("lambda_ig", lambda md: q(("", md["lambda_ig"], 1), ("", l_g, 1)),
                    0.0, 1e6)
    # the optional keys beyond A-1 (issue 13), checked after the mode keys
    out += [("Cmq_qSl", with_w(1, ("", float(data.get("Cmq_qSl", 0.0)), 1),
                               ("", T, -1), ("", l_g, -1)), 0.0, 1e6)]
    out += per_mode("phi_p", lambda md: _lg(md.get("phi_p", 0.0)), 0.0, 1e8)
    out += per_mode("lambda_p", lambda md: q(("", md.get("lambda_p", 0.0), 1),
                                             ("", l_g, 1)), 0.0, 1e6)
    return out


def first_violation(data: dict) -> str | None:
    """The field the README's domain refuses first, or None (inside)."""
    for field, log, lo, hi in hand_checks(data):
        if log is None:
            continue
        if (lo > 0 and log < math.log10(lo)) or log > math.log10(hi):
            return field
    return None


COMMANDS = {
    "analyze": ["analyze", "{f}"],
    "analyze-json": ["analyze", "{f}", "--json"],
    "approximate": ["analyze", "{f}", "--json", "--level", "approximate"],
    "full": ["analyze", "{f}", "--json", "--level", "full"],
    "compare": ["compare", "{f}", "--json"],
    "export-json": ["export", "{f}", "--format", "json", "--out", "{d}/e.json"],
    "export-mat": ["export", "{f}", "--format", "mat", "--out", "{d}/e.mat"],
    "export-control": ["export", "{f}", "--format", "control", "--out", "{d}/e.py"],
    "report": ["report", "{f}", "--no-pdf", "--out", "{d}/report"],
    "locus": ["locus", "{f}", "--out", "{d}/locus"],
    "loop": ["loop", "{f}", "--controller", "example", "--json"],
    "sensitivity": ["sensitivity", "{f}", "--json"],
    "montecarlo": ["montecarlo", "{f}", "--controller", "example", "--dispersions",
                   str(Path(__file__).parent / "data" / "dispersion_T.toml"),
                   "--samples", "8", "--json"],
}


def write(tmp_path: Path, data: dict, name: str = "v.toml") -> Path:
    path = tmp_path / name
    path.write_text(to_toml(data), encoding="utf-8")
    return path


# ----------------------------------------------------------------------
# one-mode vehicles with closed forms (test_strict_json, test_hostile)




MODE1 = dict(EXAMPLE["modes"][0])


def example1(booster: dict | None = None, modes: list[dict] | None = None
                     ) -> dict:
    """The built-in example with its first mode only, some numbers changed."""
    data = copy.deepcopy(EXAMPLE)
    data.update(booster or {})
    data["modes"] = [dict(MODE1)] if modes is None else modes
    return data


def _m(**changes: float) -> list[dict]:
    return [dict(MODE1, **changes)]


def _pmul(a: list, b: list) -> list:
    out = [mpmath.mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _roots(c: list) -> list[complex]:
    c = list(c)
    while c and c[-1] == 0:
        c.pop()
    if len(c) <= 1:
        return []
    return [complex(r) for r in mpmath.polyroots(c[::-1], maxsteps=400,
                                                  extraprec=400)]


def _lead(c: list) -> Any:
    nz = [x for x in c if x != 0]
    return nz[-1] if nz else mpmath.mpf(0)


def one_mode_truth(d: dict) -> dict:
    """Closed form of a one-mode vehicle, at 60 digits.

    ``RF(p) = (S_theta - (I_E/I) p^2)(1 + SR p)/p^2
    + (lambda_ig + SR lambda_rg p)(X + m_n l p^2)/(m (p^2 + 2 zeta omega p
    + a_bar omega^2))``; its numerator ``N = A + KB`` with ``A = m (S_theta -
    (I_E/I) p^2)(1 + SR p) D~`` (``D~`` the monic mode quadratic) and ``KB =
    p^2 (lambda_ig + SR lambda_rg p)(X + m_n l p^2)``; the monic gain of the
    step is ``lead(KB)/lead(A)`` whatever vanishes.
    """
    with mpmath.workdps(60):
        f = {k: mpmath.mpf(d[k]) for k in ("T", "m", "I", "l_g", "m_n", "l_n", "I_n",
                                           "SR_rd")}
        md = {k: mpmath.mpf(v) for k, v in d["modes"][0].items()}
        T, m, I, l_g, m_n, l_n, I_n, SR = (f[k] for k in (
            "T", "m", "I", "l_g", "m_n", "l_n", "I_n", "SR_rd"))
        om, ze, phi, lg = md["omega"], md["zeta"], md["phi_g"], md["lambda_g"]
        lrg, lig = md["lambda_rg"], md["lambda_ig"]
        I_E = I_n + m_n * l_n * l_g
        S_theta = -T * (l_g * m + l_n * m_n) / (m * I)
        l_i = l_n * phi - (I_n / m_n) * lg
        a_bar = 1 - T * phi * lg / (m * om**2)
        X = T * phi * (1 - I_E / I) - (T / m) * lg * m_n * l_n
        D = [a_bar * om**2, 2 * ze * om, mpmath.mpf(1)]
        A = [m * x for x in _pmul(_pmul([S_theta, 0, -I_E / I], [1, SR]), D)]
        KB = _pmul(_pmul([0, 0, 1], [lig, SR * lrg]), [X, 0, m_n * l_i])
        n = max(len(A), len(KB))
        N = [(A[i] if i < len(A) else 0) + (KB[i] if i < len(KB) else 0)
             for i in range(n)]
        S_q = -X / (m * om**2 * a_bar) if a_bar != 0 else None
        lam = lig if lig != 0 else lrg
        K = (-lam * S_q / S_theta if S_q is not None and S_theta != 0 else None)
        k = _lead(KB) / _lead(A) if any(x != 0 for x in KB) else mpmath.mpf(0)
        q_num = [X, 0, m_n * l_i]
        return {
            "I_E": float(I_E), "S_theta": float(S_theta), "l": float(l_i),
            "a_bar": float(a_bar), "S_q": None if S_q is None else float(S_q),
            "omega_z0_sq": float(-S_theta * I / I_E) if I_E != 0 else None,
            "omega_z_sq": float(X / (m_n * l_i)) if l_i != 0 else None,
            "K": None if K is None else float(K), "k": float(k),
            "zeros": _roots(N), "poles": [0j, 0j] + _roots(D),
            "mode_poles": _roots(D),
            "RF_delta_c2": {"zeros": _roots(N), "gain": float(_lead(N) / m)},
            "RF_q_1": {"zeros": _roots(q_num), "gain": float(-_lead(q_num) / m)},
        }


STRICT_CASES = {
    # name: (vehicle document, field named in warnings, text in the warning)
    "a_bar=0": (example1({"T": 1e6, "m": 1e5},
                        _m(omega=10.0, phi_g=1.0, lambda_g=10.0)),
                "modes[1]", "a_bar_1 = 0"),
    "l=0": (example1({"l_n": 0.5, "m_n": 500.0}, _m(phi_g=1.0, lambda_g=1.0)),
            "modes[1]", "no tail-wags-dog zero"),  # l_1 = 0.5 - (250/500) 1 = 0
    "lambda_ig=0": (example1(modes=_m(lambda_ig=0.0)), None, None),
    "S_q=0": (example1({"l_n": 0.0}, _m(phi_g=0.0)), "modes[1]", "S_q_1 = 0"),
    "not-sensed": (example1(modes=_m(lambda_rg=0.0, lambda_ig=0.0)), "modes[1]",
                   "not forced or not sensed"),
    "I_E=0": (example1({"I_n": 256.0, "m_n": 512.0, "l_g": 8.0, "l_n": -0.0625}),
              "l_n", "I_E"),  # I_E = 256 - 512/16*8 = 0
    "S_theta=0": (example1({"m": 4500.0, "l_g": 1.0, "l_n": -10.0, "I": 3.28e4,
                           "I_n": 4.5e4}), "l_n", "S_theta = 0"),
}


def closed_form(values: dict) -> dict:
    """The Fig. 2 relating functions of a value dict in closed form (any number
    of modes), unnormalized so that no degenerate case divides by zero.

    ``theta_bar/delta = (S_theta - (I_E/I) p^2)/p^2``, ``q_i/delta = -(X_i +
    m_n l_i p^2)/(m (p^2 + 2 zeta_i omega_i p + a_bar_i omega_i^2))`` and
    ``delta_c''/delta = (1 + SR p) theta_bar/delta - sum_i (lambda_ig_i + SR
    lambda_rg_i p) q_i/delta``, as callables of a complex ``p`` (mpmath, 40
    digits).
    """
    def f(key: str) -> Any:
        return mpmath.mpf(values[key])

    T, m, I, l_g, m_n, l_n, I_n, SR = (f(k) for k in (
        "T", "m", "I", "l_g", "m_n", "l_n", "I_n", "SR_rd"))
    I_E = I_n + m_n * l_n * l_g
    S_theta = -T * (l_g * m + l_n * m_n) / (m * I)
    n = sum(1 for k in values if k.startswith("omega_") and k[6:].isdigit())

    def theta(pv: Any) -> Any:
        return (S_theta - I_E / I * pv**2) / pv**2

    def q(i: int) -> Any:
        om, ze, phi, lg = (f(f"{k}_{i}") for k in ("omega", "zeta", "phi_g",
                                                   "lambda_g"))
        l_i = l_n * phi - (I_n / m_n) * lg
        a_bar = 1 - T * phi * lg / (m * om**2)
        X = T * phi * (1 - I_E / I) - (T / m) * lg * m_n * l_n
        return lambda pv: -(X + m_n * l_i * pv**2) / (
            m * (pv**2 + 2 * ze * om * pv + a_bar * om**2))

    def delta_c2(pv: Any) -> Any:
        out = (1 + SR * pv) * theta(pv)
        for i in range(1, n + 1):
            out -= (f(f"lambda_ig_{i}") + SR * f(f"lambda_rg_{i}") * pv) * q(i)(pv)
        return out

    def wrap(fn: Any) -> Any:
        def call(pv: complex) -> complex:
            with mpmath.workdps(40):
                return complex(fn(mpmath.mpc(pv)))
        return call

    out = {"RF_theta_bar": wrap(theta), "RF_delta_c2": wrap(delta_c2)}
    out.update({f"RF_q_{i}": wrap(q(i)) for i in range(1, n + 1)})
    return out


# ----------------------------------------------------------------------
# Observation 3's one-mode cases (test_locus, test_cases)


def truncated(values, k):
    """The vehicle with modes 1..k only."""
    return {key: v for key, v in values.items()
            if not (key.rsplit("_", 1)[-1].isdigit()
                    and int(key.rsplit("_", 1)[-1]) > k)}


def one_mode_case(sign_ratio: float, above: bool):
    """The example's rigid body with one undamped mode, lambda_rg = lambda_ig,
    lambda_G/phi_g of the given sign, omega sqrt(a_bar) below/above omega_z1."""
    from importlib import resources
    path = resources.files("booster_sym") / "data/vehicles/paper_example.toml"
    v = truncated(load_vehicle(str(path)).values(), 1)
    lam = abs(v["lambda_ig_1"]) * np.sign(sign_ratio) * np.sign(v["phi_g_1"])
    v.update(lambda_rg_1=lam, lambda_ig_1=lam, zeta_1=0.0)
    wz1 = float(np.sqrt(numeric_model(1).parameters(v)["omega_z_sq_1"]))
    v["omega_1"] = 1.6 * wz1 if above else 0.3 * wz1
    par = numeric_model(1).parameters(v)
    res = v["omega_1"] * float(np.sqrt(par["a_bar_1"]))
    return v, res, wz1, float(np.sqrt(par["omega_z0_sq"]))


# ----------------------------------------------------------------------
# generated text, held to its digits


_NUMBER = re.compile(rb"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def text_difference(expected: bytes | str, got: bytes | str,
                    rtol: float = 1e-9) -> str | None:
    """None where two generated texts agree; else what first differs.

    Everything but the numbers must agree to the letter; the numbers to
    ``rtol`` (relative, with an absolute floor of ``1e-12``): another CPU's
    floating point may move the last digits of a float, nothing else.
    """
    if isinstance(expected, str):
        expected = expected.encode("utf-8")
    if isinstance(got, str):
        got = got.encode("utf-8")
    if expected == got:
        return None
    text_e, text_g = _NUMBER.split(expected), _NUMBER.split(got)
    num_e = [float(m) for m in _NUMBER.findall(expected)]
    num_g = [float(m) for m in _NUMBER.findall(got)]
    if text_e != text_g or len(num_e) != len(num_g):
        for k, (a, b) in enumerate(zip(text_e, text_g, strict=False)):
            if a != b:
                return f"text differs at piece {k}: {a[:200]!r} != {b[:200]!r}"
        return "the texts differ in length"
    for k, (a, b) in enumerate(zip(num_e, num_g, strict=True)):
        if abs(a - b) > rtol * max(abs(a), abs(b)) + 1e-12:
            return f"number {k} differs: {a!r} != {b!r}"
    return None


# ----------------------------------------------------------------------
# loops (test_loop, test_verdicts)


LEAD = _Rational((1 / 25.0, 1.0), (1 / 60.0, 1.0))           # c1: unit DC gain


NOTCH = _Rational((1 / 900.0, 2 * 0.1 / 30.0, 1.0), (1 / 400.0, 2 * 0.7 / 20.0, 1.0))


LOWPASS = _Rational((1.0,), (1 / 625.0, 2 * 0.5 / 25.0, 1.0))


def nozzle(m) -> Any:
    """The model's own nozzle-actuator quadratic as a controller's actuator."""
    from booster_sym.inputs.controller import Actuator

    return Actuator("second_order", omega=float(m.constant("omega_n")),
                    zeta=float(m.constant("zeta_n")))


def control_open_loop(m, c):
    """The open loop from the exported (RF)_b and python-control units."""
    import control

    rf = m.to_control()
    units = [control.tf(list(u.num), list(u.den)) for u in
             (c.c2, c.delay_rational(), c.actuator.rational())]
    return c.S_oc * units[0] * units[1] * units[2] * rf
