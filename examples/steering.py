"""Point-to-point steering at least energy (Problem prob:opt): J*(chi)/J*(0) for a translation and
a turn, each from rest in T = 2, by multiple shooting (20 nodes and the two ends chi = 0 and 1
here, to keep the example short; the documentation's table has four manoeuvres on 40 nodes),
and the optimal x control at chi = 0.6 re-simulated."""

import numpy as np
from _common import out_path

import oddswim
from oddswim import steer
from oddswim.plot import _figure

chis = np.array([0.0, 1.0])
curve = steer.cost_curve(2.0, 1.0, chis, T=2.0, names=("x", "turn"), nodes=20, starts=1, progress=False)
print("manoeuvre  " + "  ".join(f"chi={c:.2f}" for c in chis))
for name in curve.cost:
    print(f"{name:9s}  " + "  ".join(f"{j:8.5f}" for j in curve.cost[name]),
          "" if curve.converged[name].all() else "(not all converged)")

s = oddswim.Swimmer(2.0, 1.0, 0.6)
r = steer.steer(s, np.zeros(5), curve.targets["x"], 2.0, nodes=20)
t, q = s.simulate(r.control, 2.0)
print(f"x move at chi = 0.6: cost {r.cost:.5f}, re-simulated miss {r.target_miss:.1e}, "
      f"Pontryagin refinement {'converged' if r.pmp['refined'] else 'failed'}")

fig = _figure(figsize=(10, 4))
ax = fig.add_subplot(1, 2, 1)
for name in curve.cost:
    ax.plot(chis, curve.ratio(name), "o-", label=name)
ax.set(xlabel="chi = k_o / k", ylabel="J*(chi) / J*(0)", title="least steering energy, T = 2")
ax.legend(fontsize=8)
ax = fig.add_subplot(1, 2, 2)
ax.plot(q[:, 3], q[:, 4], label="shape path")
ax.plot(r.control.values[:, 0], r.control.values[:, 1], ".", label="control nodes")
ax.set(xlabel="alpha_-1", ylabel="alpha_+1", title="optimal x move, chi = 0.6")
ax.legend(fontsize=8)
fig.savefig(out_path("steering.png"), dpi=120)
