"""Section 7 and Table 1: the steady cycles of the paper's gaits at nu = 2, and the isotropic
swimmer at nu = 1."""

from __future__ import annotations

import numpy as np

from .. import Gait, Swimmer
from . import Claim, claim, judge

EPS, OMEGA = 0.3, 4.0
CYCLES = 12


def gaits():
    """Table 1's gaits: the single reciprocal input eps sin(omega t) (1, -1) and the two
    phase-shifted inputs eps (sin, cos), in Appendix A coordinates."""
    return Gait.reciprocal(EPS, OMEGA, (1.0, -1.0)), Gait.phase_shifted(EPS, OMEGA)


def _near(value: float, printed: float, unit: float) -> bool:
    return abs(value - printed) <= unit


@claim(cost=0.5)
def table1_displacement_area() -> Claim:
    recip, phase = gaits()
    rows = [(0.0, phase, "two phase-shifted", 7.7e-3, 1e-4, -1.3e-1, 1e-2),
            (0.3, recip, "single reciprocal", 5.0e-3, 1e-4, 8.0e-2, 1e-3),
            (0.6, recip, "single reciprocal", 1.1e-2, 1e-3, 1.7e-1, 1e-2),
            (1.0, recip, "single reciprocal", 1.7e-2, 1e-3, 2.8e-1, 1e-2)]
    got, ok, worst = [], True, 0.0
    for chi, g, name, dx, du, area, au in rows:
        s = Swimmer(2.0, 1.0, chi)
        c, c2, c3 = (s.steady_cycle(g, method="rk4", steps=2000), s.steady_cycle(g, method="dopri"),
                     s.steady_cycle(g, method="spectral"))
        ok &= _near(c.displacement, dx, du) and _near(c.area, area, au)
        agree = max(abs(c.displacement / c2.displacement - 1), abs(c.area / c2.area - 1))
        agree3 = max(abs(c3.displacement / c2.displacement - 1), abs(c3.area / c2.area - 1))
        worst = max(worst, agree, agree3)
        got.append(f"chi={chi:g} {name}: {c.displacement:.3e} / {c.area:.3e} (RK4 vs DOPRI {agree:.0e}, "
                   f"Fourier collocation vs DOPRI {agree3:.0e})")
    return Claim("Table 1", "per-cycle |dx| and shape area on the steady orbit (nu = 2, eps = 0.3, omega = 4)",
                 "7.7e-3/-1.3e-1; 5.0e-3/8.0e-2; 1.1e-2/1.7e-1; 1.7e-2/2.8e-1", "; ".join(got),
                 "each value within one unit of its last printed digit; the three integrators agree to 1e-9",
                 judge(ok and worst <= 1e-9),
                 "single reciprocal input eps sin(omega t) (1, -1) in Appendix A coordinates")


@claim(cost=0.3)
def table1_scallop() -> Claim:
    recip, _ = gaits()
    s = Swimmer(2.0, 1.0, 0.0)
    c = s.steady_cycle(recip)
    tr = s.transient(recip, cycles=CYCLES)
    dead = max(c.displacement, abs(c.dtheta), abs(c.area))
    spread = abs(tr.one_time_displacement) / CYCLES
    printed = _near(c.displacement, 4e-4, 1e-4)
    return Claim("Table 1, chi = 0 reciprocal", "the scallop theorem: a reciprocal gait is dead at chi = 0",
                 "|dx| 4e-4, dtheta 8e-14, area 9e-14",
                 f"|dx| {c.displacement:.1e}, dtheta {c.dtheta:.1e}, area {c.area:.1e} per steady cycle; the one-time "
                 f"start-up displacement {tr.one_time_displacement:.2e}, spread over {CYCLES} cycles {spread:.1e}",
                 "|dx| within 1e-4 of 4e-4 (as printed); the reason: |dx|, |dtheta| and |area| per steady cycle "
                 "<= 1e-12 (the theorem)",
                 judge(printed, dead <= 1e-12),
                 "the theorem holds to machine precision; the paper's |dx| = 4e-4 is not a steady per-cycle value "
                 "(a start-up transient spread over cycles is of the size above)")


@claim(cost=0.5)
def table1_rotation() -> Claim:
    recip, _ = gaits()
    parts, worst, printed = [], 0.0, True
    for chi, paper in ((0.3, -3.6e-4), (0.6, -6.3e-4), (1.0, -7.2e-4)):
        tr = Swimmer(2.0, 1.0, chi).transient(recip, cycles=CYCLES)
        worst = max(worst, abs(tr.steady.dtheta))
        printed &= _near(tr.steady.dtheta, paper, 1e-5)
        parts.append(f"chi={chi:g} (paper {paper:+.1e}): steady {tr.steady.dtheta:.1e}, one-time {tr.one_time_rotation:+.3e}")
    return Claim("Table 1, rotation column", "per-cycle reorientation of the single reciprocal input",
                 "-3.6e-4, -6.3e-4, -7.2e-4 per cycle", "; ".join(parts),
                 "each within 1e-5 of the printed value (as printed); the reason: |steady dtheta| <= 1e-12",
                 judge(printed, worst <= 1e-12),
                 "u(t + T/2) = -u(t) and the reflection (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) make the "
                 "steady per-cycle rotation exactly zero; the nonzero rotation is a one-time start-up transient "
                 "(docs/conventions.md); a gait with a second harmonic does rotate per cycle "
                 "(tests/test_simulate.py::test_second_harmonic_gait_rotates_per_cycle)")


@claim(cost=0.4)
def table1_sign_reversal() -> Claim:
    recip, _ = gaits()
    a = Swimmer(2.0, 1.0, 0.6).transient(recip, cycles=CYCLES)
    b = Swimmer(2.0, 1.0, -0.6).transient(recip, cycles=CYCLES)
    ok = (abs(a.steady.dx + b.steady.dx) <= 1e-12 and abs(a.steady.area + b.steady.area) <= 1e-12
          and abs(a.one_time_rotation + b.one_time_rotation) <= 1e-10 and abs(a.steady.dx) > 1e-6)
    return Claim("Section 7", "displacement, rotation and area reverse sign with k_o", "reverse with k_o",
                 f"k_o = +-0.6: dx {a.steady.dx:+.3e} / {b.steady.dx:+.3e}; area {a.steady.area:+.3e} / {b.steady.area:+.3e}; "
                 f"one-time rotation {a.one_time_rotation:+.3e} / {b.one_time_rotation:+.3e}; body-frame dy "
                 f"{a.steady.dy:+.3e} / {b.steady.dy:+.3e}",
                 "|sum| <= 1e-12 for dx and area, <= 1e-10 for the rotation; dx nonzero", judge(ok))


@claim(cost=0.3)
def isotropic_structure() -> Claim:
    s = Swimmer(1.0, 1.0, 0.6)
    rng = np.random.default_rng(3)
    ranks = []
    for a in rng.uniform(-np.pi, np.pi, (40, 2)):
        sv = s.singular_values(a, 4)
        ranks.append(int(np.sum(sv > 1e-10 * sv[0])))
    axis = np.linspace(-np.pi, np.pi, 64, endpoint=False)
    det_one = float(np.max(np.abs(s.det_l_grid(axis, axis))))
    det_two = float(np.max(np.abs(Swimmer(2.0, 1.0, 0.6).det_l_grid(axis, axis))))
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0.1, -0.3]], [[0.1, 0], [0, 0.1]]], mean=(0.1, 0.0))
    t = np.linspace(0, 10, 51)
    _, q = s.simulate(g, 10.0, q0=[0.2, -0.1, 0.4, 0, 0], t_eval=t)
    cx = q[:, 0] + (np.cos(q[:, 2] + q[:, 4]) - np.cos(q[:, 2] + q[:, 3])) / 6
    cy = q[:, 1] + (np.sin(q[:, 2] + q[:, 4]) - np.sin(q[:, 2] + q[:, 3])) / 6
    drift = float(np.max(np.hypot(cx - cx[0], cy - cy[0])))
    turn = float(np.max(np.abs(q[:, 2] - 0.4)))
    ok = max(ranks) == 3 and min(ranks) == 3 and det_one <= 1e-12 * det_two and drift <= 1e-9 and turn > 1e-2
    return Claim("Remark 4.4, Section 7", "at nu = 1 the odd swimmer cannot translate but can still turn",
                 "the bracket structure degenerates; a pure rotator",
                 f"rank of the degree-4 family = {sorted(set(ranks))} at 40 random shapes; max |det L| on a 64^2 grid "
                 f"{det_one:.1e} (against {det_two:.1e} at nu = 2); the centroid of the links moves by {drift:.1e} over "
                 f"10 time units of a generic gait while theta turns by {turn:.2f}",
                 "rank 3 everywhere (singular values above 1e-10 s1); |det L| <= 1e-12 of its nu = 2 size; centroid "
                 "drift <= 1e-9; turn > 1e-2", judge(ok),
                 "with xi = eta the drag is -xi v at every point, so zero net force fixes the centroid exactly; "
                 "the reachable set from a shape is 3-dimensional (shape and orientation)")


@claim(cost=0.4)
def isotropic_numbers() -> Claim:
    recip, _ = gaits()
    c = Swimmer(1.0, 1.0, 0.6).steady_cycle(recip)
    tr = Swimmer(1.0, 1.0, 0.6).transient(recip, cycles=CYCLES)
    c0 = Swimmer(1.0, 1.0, 0.0).steady_cycle(recip)
    printed = (_near(c.displacement, 2.6e-4, 1e-5) and _near(c0.displacement, 2.2e-4, 1e-5)
               and _near(c.dtheta, -7e-5, 1e-5))
    reason = max(c.displacement, c0.displacement, abs(c.dtheta)) <= 1e-12
    return Claim("Section 7, fig:rotator", "nu = 1, single reciprocal input: translation and per-cycle rotation",
                 "translation 2.6e-4 at chi = 0.6 (2.2e-4 at chi = 0); rotation -7e-5 per cycle, accumulating",
                 f"chi = 0.6: |dx| {c.displacement:.1e}, dtheta {c.dtheta:.1e} per steady cycle, one-time rotation "
                 f"{tr.one_time_rotation:+.3e}; chi = 0: |dx| {c0.displacement:.1e}",
                 "each within 1e-5 of the printed value (as printed); the reason: |dx| and |dtheta| per steady cycle "
                 "<= 1e-12", judge(printed, reason),
                 "the gait is half-wave symmetric, so the reflection symmetry makes its steady rotation zero: the "
                 "orientation settles at the one-time offset above instead of accumulating (fig_rotator.png); gaits "
                 "without that symmetry do turn at nu = 1 (the previous row)")
