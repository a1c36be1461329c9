"""det L over the shape torus with Sigma traced on it, and the weak-drift boundary (nu = 2, chi = 0.6)."""

from _common import out_path

import oddswim
from oddswim import plot

s = oddswim.Swimmer(nu=2.0, k=1.0, ko=0.6)
sigma = s.trace_sigma(grid=256)
print(f"Sigma: {len(sigma)} closed curves, {sigma.n_points} points")
fig = plot.det_l_heatmap(s, n=256, curves=sigma, weak_drift=True)
fig.savefig(out_path("detl_sigma.png"), dpi=120)
