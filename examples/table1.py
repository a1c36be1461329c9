"""Table 1 of the paper on the steady periodic orbit, with the shape loops of its gaits."""

from _common import out_path

import oddswim
from oddswim.plot import _figure

recip, phase = oddswim.Gait.reciprocal(0.3, 4.0), oddswim.Gait.phase_shifted(0.3, 4.0)
rows = [("chi = 0, two phase-shifted inputs", 0.0, phase), ("chi = 0, single reciprocal input", 0.0, recip),
        ("chi = 0.3, single reciprocal input", 0.3, recip), ("chi = 0.6, single reciprocal input", 0.6, recip),
        ("chi = 1.0, single reciprocal input", 1.0, recip)]
fig = _figure(figsize=(6, 5))
ax = fig.add_subplot()
print(f"{'gait':38s} {'|dx|/cycle':>12s} {'dtheta/cycle':>13s} {'area':>11s}")
for name, chi, gait in rows:
    s = oddswim.Swimmer(2.0, 1.0, chi)
    c = s.steady_cycle(gait)
    print(f"{name:38s} {c.displacement:12.3e} {c.dtheta:13.1e} {c.area:11.3e}")
    orbit = s.steady_orbit(gait, n=200)
    ax.plot(orbit[:, 4], orbit[:, 5], label=name)
ax.set(xlabel="alpha_-1", ylabel="alpha_+1", title="steady shape loops (nu = 2, eps = 0.3, omega = 4)")
ax.set_aspect("equal")
ax.legend(fontsize=7)
fig.savefig(out_path("table1.png"), dpi=120)
