"""The first open question's anchor and bridge: the Cartan group's exponential map in closed
form, cut and conjugate times on the Cartan group against Sachkov's closed form, the exact isomorphism from the swimmer's nilpotent model, and the
model's sphere with its Maxwell points at three odd moduli."""

import time

import numpy as np
from _common import out_path

from oddswim import synthesis as S
from oddswim.plot import sphere_figure

print("Oscillating pendulums (C1), alpha = 1: the first Maxwell time of z, integrated and closed form,")
print("that of V, and the conjugate time")
moduli = (0.3, 0.6, 0.9)
r = S.cartan_times([(2 * np.arcsin(k), 0.0, 1.0, 0.0) for k in moduli])   # each at its turning point
for k, z, v, c in zip(moduli, r.maxwell_z, r.maxwell_v, r.conjugate):
    print(f"  k = {k}: z {z:.10f} vs {S.sachkov_maxwell_time_z(k, 1.0):.10f}; V {v:.6f}; conjugate {c:.6f}")

rng = np.random.default_rng(0)
n = 100_000
cov = [rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, n), rng.uniform(0, 1, n), rng.uniform(-np.pi, np.pi, n)]
t = rng.uniform(0.5, 5.0, n)
t0 = time.perf_counter()
q, closed = S.cartan_exponential(*cov, t, with_method=True)
wall = time.perf_counter() - t0
one = S.cartan_geodesic(*(c[0] for c in cov), [t[0]])[0]     # the integrated flow, for one of them
print(f"the exponential map of {n} geodesics in {wall:.3f} s, {closed.mean():.1%} in closed form; "
      f"the first against the integrated flow: {np.abs(q[0] - one).max():.1e}")

psi = S.cartan_isomorphism(2, 1, "3/5")
print("Psi at (nu, k, k_o) = (2, 1, 3/5), z component:", dict(sorted(psi.components[2].items())))
p = np.array([0.6, 0.8, 0.5, 0.3, -0.2])
cov, s = psi.covector(p)
t = np.linspace(0.0, 6.0, 7)
gap = np.abs(psi(S.nilpotent_geodesic(2, 1, "3/5", p, t)) - S.cartan_geodesic(*cov, s * t)[:, 2:]).max()
print(f"a nilpotent geodesic through Psi against the Cartan one: {gap:.1e}; "
      f"its cut time {S.cartan_cut_time(*cov) / s:.6f} in the model's time")

fig = sphere_figure(n=200)
fig.savefig(out_path("synthesis.png"), dpi=80)
