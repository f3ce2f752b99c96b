# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # A tour of booster-sym
#
# Derive the bending-mode coupling of a flexible booster from Hofmann & Kezer's
# Equation Summary A-1, factor the open-loop relating function one mode at a
# time, check the paper's simplifications against the unsimplified model, and
# export the result to other tools. Every cell asserts what it shows.

# %%
import numpy as np
import sympy as sp

from booster_sym import equation_summary_A1, equation_summary_A2, relating_functions
from booster_sym.inputs.vehicle import builtin_vehicle

# %% [markdown]
# ## 1. Derive: A-1 as tagged terms, eliminated, simplified to A-2

# %%
A1 = equation_summary_A1(2)
eq = A1["A1-8_1"]
print(eq.title)
for t in eq.rhs:
    print(f"  {sp.sstr(t.expr):40s} {sorted(t.origin)}")
A2 = equation_summary_A2(2)
print(A2["A2-4_1"].as_eq())
assert len(A2.dropped) > 0  # the three assumptions removed terms

# %%
rf = relating_functions(2)
print("S_theta     =", rf.S_theta)
print("omega_z0^2  =", rf.omega_z0_sq)
print("a_bar_1     =", rf.modes[0].a_bar)
approx = relating_functions(2, "approx")
print("omega_z1^2 ~", approx.modes[0].omega_z_sq)
assert approx.modes[0].a_bar == 1

# %% [markdown]
# ## 2. Factor: the zeros of (RF)_b[delta; delta_c''], one mode at a time

# %% [markdown]
# Every numeric analysis is a method of one system object, `BoosterModel`: a
# vehicle at a model level ("simplified" = exact A-2, "approximate" = the
# paper's forms, "full" = the unsimplified A-1). The numbers come from models
# compiled once and cached on disk (`booster-sym cache info`).

# %%
from booster_sym import BoosterModel  # noqa: E402

v = builtin_vehicle()
model = BoosterModel(v)
steps = model.locus()
for s in steps:
    print(f"mode {s.mode}: K = {s.K:+.3e} ({s.criterion} deg), "
          f"{len(s.zeros)} zeros")
direct = model.zeros()
assert np.allclose(np.sort_complex(steps[-1].zeros), np.sort_complex(direct))
print("max backward error of the zeros:", model.residuals().max())

# %% [markdown]
# A batch of vehicles is the same object over arrays: here the thrust swept
# over +-20 %, all zeros at once.

# %%
values = {k: np.full(200, x) for k, x in v.values().items()}
values["T"] = v.T * np.linspace(0.8, 1.2, 200)
batch = BoosterModel.from_arrays(values, v.n_modes)
Z = batch.zeros()
print(Z.shape, "zeros; at nominal thrust:", np.round(Z[100, :3], 3))
assert np.allclose(BoosterModel.from_arrays(values, v.n_modes).row(100).zeros(),
                   Z[100], rtol=1e-12)

# %% [markdown]
# ## 3. Compare: the simplified model against the unsimplified A-1

# %%
from booster_sym.numeric.compare import compare_levels  # noqa: E402

res = compare_levels(BoosterModel(v, "full"))
for level in ("simplified", "approximate"):
    r = res[level]
    print(f"{level:12s} max zero error {r.zero_errors.max():.2e}, "
          f"gain error near the modes {np.round(r.band_gain_db, 2)} dB")
assert max(res["simplified"].mode_pole_errors) < 1e-3

# %% [markdown]
# ## 4. Export: python-control, scipy.signal, sympy.physics.control

# %%
import control  # noqa: E402

from booster_sym.export import relating_models, to_control, to_scipy, to_sympy  # noqa: E402

models = relating_models(BoosterModel(v))
tf = to_control(models["RF_q_1"])
print(tf)
w = 20.0
assert np.isclose(complex(tf(1j * w)), models["RF_q_1"](1j * w))
print(to_scipy(models["PF_n"]))
print(to_sympy(models["RF_q_1"]))
print(control.poles(tf))
