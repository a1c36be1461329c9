"""The paper's third open question (a reduced model of the orientation at isotropic drag), and
the local connection's curvature as an estimate of Table 1's displacements."""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from .. import Gait, Swimmer, connection, optimal
from . import Claim, beyond, claim
from .numerics import gaits

#: Not half-wave symmetric (a second harmonic), so it turns on every cycle.
ASYMMETRIC = Gait.fourier(4.0, [[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.05, 0.0]]])
TRIPLES = [(3, 4, 5), (4, -3, 5), (5, 12, 13), (-12, 5, 13), (8, -15, 17)]


def _centroid_law():
    """Exact: the centroid's connection at nu = 1 and nu = 2 over Pythagorean shapes."""
    pairs = [(Fraction(s, h), Fraction(c, h)) for s, c, h in TRIPLES]
    at = {nu: [connection.connection_exact(nu, a, b) for a in pairs for b in pairs] for nu in (1, 2)}
    zero = all(v == 0 for e in at[1] for row in e.centroid for v in row)
    largest_two = max(abs(v) for e in at[2] for row in e.centroid for v in row)
    return zero, len(at[1]), float(largest_two)


def _sign_regions(d: np.ndarray) -> int:
    from .controllability import components

    return components(d > 0, periodic=True) + components(d < 0, periodic=True)


@claim(cost=20.0)
def isotropic_rotator() -> Claim:
    s = Swimmer(1.0, 1.0, 0.6)
    zero, shapes, largest_two = _centroid_law()
    deltas = (1e-2, 1e-3, 1e-4)
    drift = [connection.centroid_drift(1 + d, 32) for d in deltas]
    slope = float(np.mean(np.diff(np.log(drift)) / np.diff(np.log(deltas))))
    T = ASYMMETRIC.period
    t = np.linspace(0, 20 * T, 201)
    _, q = s.simulate(ASYMMETRIC, 20 * T, t_eval=t)
    _, y = connection.rotator(s, ASYMMETRIC, 20 * T, t_eval=t)
    reduced = float(np.abs(q[:, 2] - y[:, 0]).max())
    turns = {nu: connection.displacement_estimate(Swimmer(nu, 1.0, 0.6), ASYMMETRIC) for nu in (1.0, 2.0)}
    stokes = max(abs(e.error[2]) for e in turns.values())
    axis = np.linspace(-np.pi, np.pi, 256, endpoint=False)
    d = connection.connection_maps(s, axis, axis).curvature[..., 2]
    on_diagonal = float(np.abs(np.diagonal(d)).max())
    regions = _sign_regions(d)
    cen = connection.connection_maps(s, axis[::4], axis[::4], "centroid")
    a_xy, d_xy = float(np.abs(cen.a[..., :2, :]).max()), float(np.abs(cen.curvature[..., :2]).max())
    a_theta = float(np.sqrt((cen.a[..., 2, :] ** 2).mean()))
    energy = s.steady_cycle(gaits()[0]).energy
    best = optimal.stroke(s, 4.0, 2, "theta", energy, starts=2)
    est = connection.displacement_estimate(s, best.gait)
    ok = (zero and largest_two > 1e-2 and abs(slope - 1) < 0.02 and reduced <= 1e-12 and stokes <= 1e-9
          and on_diagonal <= 1e-15 and a_xy <= 1e-14 and d_xy <= 1e-14 and a_theta > 0.1 and best.converged
          and abs(est.error[2]) <= 1e-9 and abs(best.value) > 1e-4)
    engine = (f"centroid law: the centroid frame's translation rows are exactly 0 at nu = 1 at {shapes} rational shapes "
              f"(up to {largest_two:.3f} at nu = 2), and grow like (nu - 1)^{slope:.3f} (max {drift[0]:.2e} at "
              f"nu - 1 = 1e-2). Reduced model theta' = A_theta(alpha) alpha' with the shape equation: its theta "
              f"matches the full model's to {reduced:.1e} over 20 cycles of a gait with a second harmonic; the "
              f"per-cycle turn equals the area integral of dA_theta to {stokes:.1e} (nu = 1 and 2; turn "
              f"{turns[1.0].exact[2]:.3e} at nu = 1). In the centroid frame A_x, A_y, D_x, D_y vanish (max "
              f"{max(a_xy, d_xy):.1e}); A_theta survives (rms {a_theta:.3f}) with dA_theta in "
              f"[{d.min():.3f}, {d.max():.3f}], zero on the diagonal alpha_m1 = alpha_p1 ({on_diagonal:.0e}), "
              f"{regions} sign regions on the torus. The energy-optimal turning stroke at Table 1's energy "
              f"({energy:.4f}) turns by {best.value:.4e} per cycle")
    return Claim("Section 8, open question 3", "a reduced one-dimensional model of the orientation at nu = 1",
                 "suggested, not identified", engine,
                 "centroid rows exactly 0 (rationals); drift slope 1 +- 0.02; reduced vs full theta <= 1e-12; turn vs "
                 "area integral <= 1e-9; centroid-frame translation parts <= 1e-14; optimiser converged",
                 beyond(ok),
                 "with xi = eta the drag density is -xi v, so zero net force is zero centroid velocity: the centroid "
                 "frame's translation connection is zero and the orientation obeys theta' = A_theta(alpha) alpha' "
                 "alone, driven by the shape equation; dA_theta is odd under the front-back swap, hence zero on the "
                 "diagonal; docs/connection.md")


@claim(cost=6.0)
def table1_curvature_estimate() -> Claim:
    recip, phase = gaits()
    rows = [(0.0, phase, "two phase-shifted"), (0.3, recip, "reciprocal"), (0.6, recip, "reciprocal"),
            (1.0, recip, "reciprocal")]
    parts, ok, factors = [], True, []
    for chi, g, name in rows:
        s = Swimmer(2.0, 1.0, chi)
        errs = []
        for frame in (None, "minimum-perturbation"):
            e = connection.displacement_estimate(s, g, frame)
            errs.append(float(np.hypot(*e.error[:2]) / np.hypot(*e.exact[:2])))
            if frame is None:
                central = e
        factors.append(errs[0] / errs[1])
        ok &= abs(central.error[2]) <= 1e-9 and errs[1] < errs[0] < 0.1
        parts.append(f"chi={chi:g} {name}: area integral of D_x {central.estimate[0]:.4e} against dx "
                     f"{central.exact[0]:.4e}; |error|/|motion| {100 * errs[0]:.1f}% (central link) -> "
                     f"{100 * errs[1]:.1f}% (minimum perturbation)")
    eps = np.array([0.1, 0.05, 0.025])
    s = Swimmer(2.0, 1.0, 0.6)
    err = [np.hypot(*connection.displacement_estimate(s, Gait.reciprocal(e, 4.0, (1.0, -1.0)), n=128).error[:2]) for e in eps]
    rate = float(np.mean(np.diff(np.log(err)) / np.diff(np.log(eps))))
    ok &= abs(rate - 3) < 0.05
    return Claim("Table 1 (beyond)", "the curvature estimate of Table 1's displacements, in two body frames",
                 "not addressed", "; ".join(parts) + f"; the error falls like eps^{rate:.3f}; minimum-perturbation "
                 f"coordinates cut it by {min(factors):.2f}-{max(factors):.2f}x",
                 "theta exact to 1e-9 (Stokes); error below 10% and smaller in minimum-perturbation coordinates; "
                 "error rate eps^3 +- 0.05", beyond(bool(ok)),
                 "the area integral of D is exact to second order in the loop's size, so the error is third order; "
                 "most of it is dy, which the integral misses for these half-wave-symmetric loops (D_y is odd under "
                 "alpha -> -alpha); docs/connection.md")
