"""The local connection and its curvature (the geometric-locomotion toolset), and the nu = 1
rotator: curvature maps in two body frames with Table 1's loop on them, the loop's area integral
against the exact per-cycle motion, and the reduced orientation model against the full one."""

import numpy as np
from _common import out_path

import oddswim
from oddswim import connection as C
from oddswim.plot import curvature_figure

recip = oddswim.Gait.reciprocal(0.3, 4.0, (1.0, -1.0))
s = oddswim.Swimmer(2.0, 1.0, 0.6)
print("Table 1's reciprocal gait at chi = 0.6, nu = 2: per-cycle motion in the frame of the cycle's start")
for frame in (C.BodyFrame.central(), C.BodyFrame.centroid(), C.BodyFrame.minimum_perturbation(s)):
    e = C.displacement_estimate(s, recip, frame)
    rel = np.hypot(*e.error[:2]) / np.hypot(*e.exact[:2])
    print(f"  {e.frame:32s} area integral of D {np.array2string(e.estimate, precision=4)}  exact "
          f"{np.array2string(e.exact, precision=4)}  error {100 * rel:.1f}%")

# nu = 1: the reduced model theta' = A_theta(alpha) alpha' is the whole motion.
iso = oddswim.Swimmer(1.0, 1.0, 0.6)
gait = oddswim.Gait.fourier(4.0, [[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.05, 0.0]]])
t = np.linspace(0, 20 * gait.period, 201)
_, q = iso.simulate(gait, t[-1], t_eval=t)
_, y = C.rotator(iso, gait, t[-1], t_eval=t)
print(f"nu = 1: reduced vs full theta over 20 cycles: {np.abs(q[:, 2] - y[:, 0]).max():.1e}; "
      f"centroid drift of the frame over the torus: {C.centroid_drift(1.0):.1e} (nu = 1), "
      f"{C.centroid_drift(1.01):.1e} (nu = 1.01)")

fig = curvature_figure(n=128)
fig.savefig(out_path("connection.png"), dpi=80)
