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
# # Designing (PF)_c2 for the built-in vehicle
#
# The paper's design procedure (section "Relation of control system analysis to
# control system design"): close the loop without compensation, read each
# bending mode's verdict (phase- or gain-stabilized) and the phase the forward
# compensation must supply at its frequency (the departure angle of the
# locus), choose a c2 that supplies it without disturbing the rigid body, and
# check the result by recomputing everything. Every cell asserts what it
# shows.

# %%
import numpy as np

from booster_sym import BoosterModel
from booster_sym.feedback.c2design import design_c2, requirements, with_c2
from booster_sym.feedback.loop import Loop
from booster_sym.feedback.verdicts import analyze_loop
from booster_sym.inputs.controller import Controller
from booster_sym.inputs.vehicle import builtin_vehicle

vehicle = builtin_vehicle()
loop = Loop(BoosterModel(vehicle), Controller(name="no compensation", S_oc=-1.0))

# %% [markdown]
# ## 1. The loop with (PF)_c2 = 1
#
# At S_oc = -1 the loop is stable but modes 2 and 3 are gain-stabilized with
# less than the 6 dB of attenuation the usual practice asks for.

# %%
a = analyze_loop(loop)
print("stable:", a["stable"], " rigid-body phase margin:",
      round(a["rigid"].phase_margin_deg, 1), "deg")
for m in a["modes"]:
    margin = (f"{m.attenuation_db:.1f} dB" if m.stabilization == "gain"
              else f"{m.phase_margin_deg:.1f} deg")
    print(f"mode {m.mode}: {m.stabilization}-stabilized, {margin}, c2 phase "
          f"needed {m.required_c2_phase_deg:.0f} deg, meets: {m.meets}")
assert a["stable"] and not all(m.meets for m in a["modes"])

# %% [markdown]
# ## 2. What each mode asks of c2
#
# A phase-stabilized mode needs c2's phase near its departure requirement; a
# gain-stabilized one a c2 gain below a maximum over its band.

# %%
for r in requirements(loop):
    print(f"mode {r.mode} ({r.stabilization}): phase {r.required_c2_phase_deg:.0f} "
          f"deg, or gain at most {r.max_c2_gain_db:.1f} dB")

# %% [markdown]
# ## 3. A proposal, verified by recomputing the verdicts
#
# The helper searches low-pass, lead/lag and notch filters (and products) and
# keeps a proposal only if the recomputed loop meets every requirement and
# the rigid-body phase margin moves by less than 5 deg.

# %%
design = design_c2(loop, families=("low_pass", "notch", "low_pass*notch"))
print(design.summary())
assert design.met

# %% [markdown]
# ## 4. The independent check: closed-loop roots of the compensated loop

# %%
compensated = with_c2(loop, design.c2)
roots = compensated.closed_loop_poles()
assert np.all(roots.real < 0)
check = analyze_loop(compensated)
assert all(m.meets for m in check["modes"])
change = check["rigid"].phase_margin_deg - a["rigid"].phase_margin_deg
assert abs(change) < 5.0
print("closed-loop bending poles:",
      [f"{m.closed_loop_pole:.3f}" for m in check["modes"]])
print(f"rigid-body phase margin change: {change:+.2f} deg")

# %% [markdown]
# The same loop from the command line, with its figures:
# `booster-sym loop --controller example --out loop` (the shipped `example`
# controller is S_oc = -0.5, no compensation).
