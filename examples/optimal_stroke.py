"""The small-amplitude optimal stroke for forward swimming: the top eigenvector of the steady
orbit's quadratic form of dx, scaled to the energy of Table 1's chi = 0.6 gait, and simulated on
the full nonlinear model beside that gait. (The finite-amplitude optimum is not computed here.)"""

import numpy as np
from _common import out_path

import oddswim
from oddswim import cost
from oddswim.plot import _figure

s = oddswim.Swimmer(2.0, 1.0, 0.6)
recip = oddswim.Gait.reciprocal(0.3, 4.0)
ref = s.steady_cycle(recip)
sa = cost.small_amplitude(s, 4.0, harmonics=2, steady=True)
c = sa.optimal_coefficients("x")
c *= np.sqrt(ref.energy / sa.energy_per_norm2)  # same control energy per cycle as the reference
if sa.Q["x"] @ c @ c < 0:
    c = -c
best = oddswim.Gait.fourier(4.0, c.reshape(2, 2, 2))
opt = s.steady_cycle(best)
print(f"energy per cycle: {ref.energy:.4f} (reciprocal) vs {opt.energy:.4f} (small-amplitude optimum)")
print(f"dx per cycle: {ref.dx:+.4e} (reciprocal) vs {opt.dx:+.4e}; small-amplitude prediction "
      f"{sa.Q['x'] @ c @ c:+.4e}")
fig = _figure(figsize=(6, 5))
ax = fig.add_subplot()
for name, g in (("Table 1 reciprocal gait", recip), ("small-amplitude optimal stroke", best)):
    orbit = s.steady_orbit(g, n=200)
    ax.plot(orbit[:, 4], orbit[:, 5], label=name)
ax.set(xlabel="alpha_-1", ylabel="alpha_+1", title="steady shape loops at equal energy (chi = 0.6)")
ax.set_aspect("equal")
ax.legend(fontsize=8)
fig.savefig(out_path("optimal_stroke.png"), dpi=120)
