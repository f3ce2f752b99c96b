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
# # The paper's example: Fig. 4, steps 1-10
#
# Hofmann & Kezer factor the numerator of (RF)_b[delta; delta_c''] for two
# bending modes under a stated "Situation" (no damping, omega_z0 > omega_z1 >
# omega_z2, mode 1 below and mode 2 above the tail-wags-dog frequencies, signs
# of the gyro slopes). The shipped vehicle `paper_example.toml` satisfies it.

# %%
from importlib import resources

import numpy as np

from booster_sym.inputs.vehicle import load_vehicle
from booster_sym.numeric.model import BoosterModel
from booster_sym.output.plots import write_locus_plots

path = resources.files("booster_sym") / "data/vehicles/paper_example.toml"
model = BoosterModel(load_vehicle(str(path)))
f = model.fig2()
wz = [float(np.sqrt(x)) for x in (f.omega_z0_sq, f.modes[0].omega_z_sq,
                                   f.modes[1].omega_z_sq)]
print("tail-wags-dog frequencies:", np.round(wz, 2))
assert wz[0] > wz[1] > wz[2]

# %% [markdown]
# Steps 1-5: the first mode. (1 + SR p) divides out of A_1 and B_1; the locus
# criterion is 180 degrees and every root stays on the imaginary axis.

# %%
s1, s2 = model.locus()
print("cancelled:", s1.common, " criterion:", s1.criterion)
print("zeros after step 5:", np.round(s1.zeros, 3))
assert s1.criterion == 180 and len(s1.common) == 1

# %% [markdown]
# Steps 6-10: the second mode. A_2 has the 2n+1 = 5 zeros of step 5 and the
# mode-2 poles; B_2 two zeros at the origin, the tail-wags-dog pair of mode 2,
# the mode-1 poles and the rate-gyro zero. Nothing divides out.

# %%
print("roots of A_2:", np.round(s2.poles, 3))
print("roots of B_2:", np.round(s2.open_loop_zeros, 3))
print("zeros after step 10:", np.round(s2.zeros, 3))
assert len(s2.poles) == 7 and len(s2.common) == 0 and len(s2.zeros) == 7

# %%
import tempfile  # noqa: E402

out = tempfile.mkdtemp()
files = write_locus_plots([s1, s2], out)
print(files)
assert len(files) == 2
