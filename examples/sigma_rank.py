"""Bracket generation along Sigma: the smallest relative singular value s5/s1 of the degree-3 and
degree-4 bracket families at every traced point of Sigma (a dense numerical check, not a proof)."""

import numpy as np
from _common import out_path

import oddswim
from oddswim.plot import _figure

s = oddswim.Swimmer(nu=2.0, k=1.0, ko=0.6)
curves = s.trace_sigma(grid=256)
fig = _figure(figsize=(7, 4))
ax = fig.add_subplot()
for i, c in enumerate(curves):
    arc = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(c.points, axis=0), axis=1))])
    ax.semilogy(arc, c.sv4[:, 4] / c.sv4[:, 0], label=f"curve {i + 1}, degree 4")
    ax.semilogy(arc, np.maximum(c.sv3[:, 4] / c.sv3[:, 0], 1e-17), ls=":", color="0.5")
ax.set(xlabel="arc length along Sigma", ylabel="s5 / s1",
       title=f"min s5/s1 (degree 4) = {curves.min_rel_sv4:.2e}; degree 3 (dotted) is rank 4 on Sigma")
ax.legend(fontsize=8)
print(f"degree-4 family: min s5/s1 = {curves.min_rel_sv4:.3e}, rank drops: {len(curves.rank_drops)}")
fig.savefig(out_path("sigma_rank.png"), dpi=120)
