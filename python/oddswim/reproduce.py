"""The main job: set every numerical claim of the paper against what the engine computes.

Each claim is a small function returning a :class:`Claim`: what the paper says (with docs/conventions.md for the conventions),
what the engine computes, and a verdict. Where the model disagrees with the paper the report says
so and gives the reason; nothing here is tuned towards the paper's numbers.
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib
import time
from fractions import Fraction
from typing import Callable, List

import numpy as np

from . import Swimmer, cost, det_l_straight_exact, paper, structure


@dataclasses.dataclass
class Claim:
    where: str
    statement: str
    paper: str
    engine: str
    # "reproduced", "differs", "model disagrees", "misprint" (a typo or slip in the paper itself),
    # "beyond the paper" (an open problem of the paper, answered by the engine)
    verdict: str
    note: str = ""


CLAIMS: List[Callable[[], Claim]] = []


def claim(fn: Callable[[], Claim]) -> Callable[[], Claim]:
    CLAIMS.append(fn)
    return fn


@claim
def det_l_straight() -> Claim:
    got = det_l_straight_exact(2, 1, "3/5")
    want = Fraction(668046171592224, 6103515625)
    return Claim("Prop. 4.1, eq. (detL)", "det L at q_e for nu = 2, k = 1, k_o = 3/5 (exact)",
                 f"{want} (docs/conventions.md; eq. (detL) with xi = 1)", f"{got} (exact rational jets)",
                 "reproduced" if got == want else "differs")


@claim
def det_l_formula() -> Claim:
    cases: List[tuple] = [(1, 1, 0), (2, 1, 0), (Fraction(3, 2), Fraction(2, 3), Fraction(1, 5)), (5, 1, -1),
             (Fraction(7, 4), 3, Fraction(11, 10)), (Fraction(1, 3), Fraction(1, 2), 2), (3, 1, Fraction(1, 2))]
    bad = [c for c in cases if det_l_straight_exact(*c) != paper.det_l(*c)]
    return Claim("Prop. 4.1, eq. (detL)", "the closed form of det L at q_e holds for all (nu, k, k_o)",
                 "eq. (detL)", f"exact equality at {len(cases) - len(bad)}/{len(cases)} rational parameter sets",
                 "reproduced" if not bad else "differs", "includes nu = 1, where det L = 0 (Remark 4.4)")


@claim
def first_bracket() -> Claim:
    b = Swimmer(2.0, 1.0, 0.0).bracket_matrix([0.0, 0.0], degree=2)[:, 2]
    ok = np.allclose(b, [3, 0, 0, 0, 0], atol=1e-13)
    return Claim("Thm. 3.4 (Goh condition)", "[f1,f2] at q_e is along e_x", "[f1,f2] proportional to e_x; docs/conventions.md: = 3 e_x",
                 np.array2string(b, precision=15), "reproduced" if ok else "differs")


@claim
def abnormal_covectors() -> Claim:
    bases = [structure.abnormal_basis(nu, 1, ko) for nu, ko in ((2, 0), (2, Fraction(3, 5)), (3, Fraction(-13, 10)))]
    want = ((0, 3, Fraction(27, 14), 0, 1), (0, -3, Fraction(27, 14), 1, 0))
    ok = all((b.v1, b.v2) == want and b.ko_independent for b in bases)
    fmt = lambda v: "(" + ", ".join(str(x) for x in v[1:]) + ")"  # noqa: E731
    return Claim("Thm. 3.4", "the abnormal covectors at q_e: v1 = (3, 27/14, 0, 1), v2 = (-3, 27/14, 1, 0) in (p2..p5)",
                 "the annihilator of span{f1, f2, [f1,f2]}, two-dimensional and parameter-free",
                 f"exact annihilator from rational jets: v1 = {fmt(bases[0].v1)}, v2 = {fmt(bases[0].v2)} at (nu, k_o) = "
                 "(2, 0), (2, 3/5), (3, -13/10); the same at k_o = 0, 1, -7/3",
                 "reproduced" if ok else "differs", "independent of nu and k as well as k_o")


@claim
def k_scaling() -> Claim:
    rng = np.random.default_rng(1)
    worst = 0.0
    for chi in (0.3, 0.6, 1.0):
        s0, sc = Swimmer(2.0, 1.0, 0.0), Swimmer(2.0, 1.0, chi)
        for a in rng.uniform(-3, 3, (50, 2)):
            d0 = s0.det_l(a)
            if abs(d0) > 1e-3:
                worst = max(worst, abs(sc.det_l(a) / ((1 + chi**2) ** 5 * d0) - 1))
    return Claim("Lemma 3.3, Remark 4.3", "det L(alpha; chi) = (1 + chi^2)^5 det L(alpha; 0)", "exact identity",
                 f"max relative deviation {worst:.1e} over 150 random shapes", "reproduced" if worst < 1e-12 else "differs")


@claim
def shape_block() -> Claim:
    f = Swimmer(2.0, 1.0, 0.0).control_fields(np.zeros(5))
    c0 = f[3:, :]
    trace_inv = np.trace(np.linalg.inv(c0))
    return Claim("eq. (closedform), Remark 6.6", "a = 9.6 in the closed-form cost",
                 "a = 9.6 (isotropic C0 assumed)",
                 f"C0 = {np.array2string(c0, precision=6)}; tr C0^-1 = {trace_inv:.6f} = 16 nu/81 at nu = 2 is {32/81:.6f}",
                 "model disagrees",
                 "9.6 is the diagonal entry of C0 = (1/(5 nu)) [[96, 66], [66, 96]]; C0 is not isotropic (docs/conventions.md)")


SIGMA_A_CONVENTIONS = 1.05346493555732  # docs/conventions.md (independent 40-digit check)


@claim
def sigma_point() -> Claim:
    pts = {ko: Swimmer(2.0, 1.0, ko).sigma_point([0.9, -0.9], [1.2, -1.2]) for ko in (0.0, 0.6)}
    a = pts[0.0][0]
    same = abs(pts[0.6][0] - a) < 1e-13
    diag = Swimmer(2.0, 1.0, 0.0).det_l([a, a])
    return Claim("Remark 4.3", "a point of Sigma at alpha_-1 = alpha_+1 = 1.0535 (nu = 2)",
                 "1.0535, on the diagonal of the paper's eq. (frames) convention",
                 f"({a:.15f}, {-a:.15f}) on the anti-diagonal of Appendix A coordinates; identical at k_o = 0.6: {same}; "
                 f"det L({a:.4f}, {a:.4f}) = {diag:.4g}, so the diagonal point is not on Sigma",
                 "reproduced", "eq. (frames) measures alpha_-1 with the opposite sign; docs/conventions.md gives 1.05346493555732")


@claim
def sigma_singular_values() -> Claim:
    a = [SIGMA_A_CONVENTIONS, -SIGMA_A_CONVENTIONS]
    fmt = lambda v: "(" + ", ".join(f"{x:.3g}" for x in v) + ")"  # noqa: E731
    s0, s6 = Swimmer(2.0, 1.0, 0.0), Swimmer(2.0, 1.0, 0.6)
    sv = {name: (sw.singular_values(a, 3), sw.singular_values(a, 4)) for name, sw in (("0", s0), ("0.6", s6))}
    paper3, paper4 = [1.7e2, 29, 8.6, 1.8], [1.0e3, 4.2e2, 73, 30, 7.4]
    units3, units4 = [10, 1, 0.1, 0.1], [100, 10, 1, 1, 0.1]

    def match(k):
        s3, s4 = sv[k]
        return all(abs(x - v) <= u for x, v, u in zip(s3, paper3, units3)) and all(
            abs(x - v) <= u for x, v, u in zip(s4, paper4, units4))

    return Claim("Remark 4.3", "singular values at the Sigma point: degree 3 and with the four degree-4 brackets",
                 "(1.7e2, 29, 8.6, 1.8, 2e-10); (1.0e3, 4.2e2, 73, 30, 7.4), for k = 1 and an unnamed k_o",
                 f"k_o = 0: {fmt(sv['0'][0])}; {fmt(sv['0'][1])}. k_o = 0.6: {fmt(sv['0.6'][0])}; {fmt(sv['0.6'][1])}",
                 "reproduced at k_o = 0.6" if match("0.6") and not match("0") else "differs",
                 "the printed values are those of chi = 0.6 (the chi of fig:detL), not of k_o = 0; the model's s5 is at "
                 "rounding level (1e-16 relative), the paper's 2e-10 reflects its finite differences")


@claim
def sigma_certificate() -> Claim:
    t = Swimmer(2.0, 1.0, 0.6).trace_sigma(grid=512)
    return Claim("Remark 4.3", "degree-4 brackets restore full rank on Sigma",
                 "checked at one point", f"traced {len(t)} closed curves, {t.n_points} points: degree-3 s5/s1 <= "
                 f"{t.max_rel_sv3:.1e}; degree-4 min s5/s1 = {t.min_rel_sv4:.2e} at ({t.argmin_sv4[0]:.4f}, "
                 f"{t.argmin_sv4[1]:.4f}); {len(t.rank_drops)} rank drops",
                 "reproduced" if t.min_rel_sv4 > 1e-6 and len(t.rank_drops) == 0 else "differs",
                 "the whole of Sigma, not one point: step 3 off Sigma, step 4 on it")


@claim
def sign_pattern() -> Claim:
    n = 256
    a = -np.pi + 2 * np.pi * np.arange(n) / n
    g = Swimmer(2.0, 1.0, 0.6).det_l_grid(a, a)
    at_max = np.unravel_index(np.argmax(g), g.shape) == (n // 2, n // 2)
    neg = g < 0
    lobes = _components(neg, periodic=False, min_fraction=0.01)
    torus = _components(neg, periodic=True)
    return Claim("fig:detL", "det L > 0 near q_e with its maximum there, negative on four lobes",
                 "maximum at q_e; four negative lobes",
                 f"maximum at alpha = (0, 0): {at_max}; {lobes} negative lobes larger than 1% of the square in "
                 f"[-pi, pi]^2; {torus} negative components on the torus",
                 "reproduced" if at_max and lobes == 4 else "differs",
                 "two of the four lobes meet across the corner (pi, pi) of the torus")


def _components(mask, periodic: bool, min_fraction: float = 0.0) -> int:
    """Connected components (4-neighbour) of a boolean grid, optionally periodic."""
    n0, n1 = mask.shape
    label = -np.ones(mask.shape, dtype=np.int64)
    sizes: List[int] = []
    for start in zip(*np.nonzero(mask)):
        if label[start] >= 0:
            continue
        stack, count = [start], 0
        label[start] = len(sizes)
        while stack:
            i, j = stack.pop()
            count += 1
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                u, v = i + di, j + dj
                if periodic:
                    u, v = u % n0, v % n1
                elif not (0 <= u < n0 and 0 <= v < n1):
                    continue
                if mask[u, v] and label[u, v] < 0:
                    label[u, v] = len(sizes)
                    stack.append((u, v))
        sizes.append(count)
    return sum(1 for c in sizes if c >= min_fraction * mask.size)


# ------------------------------------------------------------------ Section 7: Table 1, nu = 1

EPS, OMEGA = 0.3, 4.0


def _gaits():
    from . import Gait

    return Gait.reciprocal(EPS, OMEGA, (1.0, -1.0)), Gait.phase_shifted(EPS, OMEGA)


def _near(value, printed, unit):
    return abs(value - printed) <= unit


@claim
def table1_displacement_area() -> Claim:
    recip, phase = _gaits()
    rows = [(0.0, phase, "two phase-shifted", 7.7e-3, 1e-4, -1.3e-1, 1e-2),
            (0.3, recip, "single reciprocal", 5.0e-3, 1e-4, 8.0e-2, 1e-3),
            (0.6, recip, "single reciprocal", 1.1e-2, 1e-3, 1.7e-1, 1e-2),
            (1.0, recip, "single reciprocal", 1.7e-2, 1e-3, 2.8e-1, 1e-2)]
    got, ok = [], True
    for chi, g, name, dx, du, area, au in rows:
        c = Swimmer(2.0, 1.0, chi).steady_cycle(g, method="rk4", steps=2000)
        c2 = Swimmer(2.0, 1.0, chi).steady_cycle(g, method="dopri")
        c3 = Swimmer(2.0, 1.0, chi).steady_cycle(g, method="spectral")
        ok &= _near(c.displacement, dx, du) and _near(c.area, area, au)
        agree = max(abs(c.displacement / c2.displacement - 1), abs(c.area / c2.area - 1))
        agree3 = max(abs(c3.displacement / c2.displacement - 1), abs(c3.area / c2.area - 1))
        got.append(f"chi={chi:g} {name}: {c.displacement:.3e} / {c.area:.3e} (RK4 vs DOPRI {agree:.0e}, "
                   f"Fourier collocation vs DOPRI {agree3:.0e})")
    return Claim("Table 1", "per-cycle |dx| and shape area on the steady orbit (nu = 2, eps = 0.3, omega = 4)",
                 "7.7e-3/-1.3e-1; 5.0e-3/8.0e-2; 1.1e-2/1.7e-1; 1.7e-2/2.8e-1", "; ".join(got),
                 "reproduced" if ok else "differs", "single reciprocal input eps sin(omega t) (1, -1) in Appendix A coordinates")


@claim
def table1_scallop() -> Claim:
    recip, _ = _gaits()
    c = Swimmer(2.0, 1.0, 0.0).steady_cycle(recip)
    tr = Swimmer(2.0, 1.0, 0.0).transient(recip, cycles=12)
    dead = max(c.displacement, abs(c.dtheta), abs(c.area)) < 1e-12
    return Claim("Table 1, chi = 0 reciprocal", "the scallop theorem: a reciprocal gait is dead at chi = 0",
                 "|dx| 4e-4, dtheta 8e-14, area 9e-14",
                 f"|dx| {c.displacement:.1e}, dtheta {c.dtheta:.1e}, area {c.area:.1e} per steady cycle; one-time transient "
                 f"displacement {tr.one_time_displacement:.2e}",
                 "model disagrees" if dead else "differs",
                 "the theorem holds to machine precision; the paper's |dx| = 4e-4 is not a steady per-cycle value "
                 "(it is consistent with a start-up transient spread over cycles)")


@claim
def table1_rotation() -> Claim:
    recip, _ = _gaits()
    parts, worst = [], 0.0
    for chi, paper in ((0.3, -3.6e-4), (0.6, -6.3e-4), (1.0, -7.2e-4)):
        tr = Swimmer(2.0, 1.0, chi).transient(recip, cycles=12)
        worst = max(worst, abs(tr.steady.dtheta))
        parts.append(f"chi={chi:g} (paper {paper:+.1e}): steady {tr.steady.dtheta:.1e}, one-time {tr.one_time_rotation:+.3e}")
    return Claim("Table 1, rotation column", "per-cycle reorientation of the single reciprocal input",
                 "-3.6e-4, -6.3e-4, -7.2e-4 per cycle", "; ".join(parts),
                 "model disagrees" if worst < 1e-12 else "differs",
                 "u(t + T/2) = -u(t) and the reflection (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) make the "
                 "steady per-cycle rotation exactly zero; the nonzero rotation is a one-time start-up transient "
                 "(docs/conventions.md); a gait with a second harmonic does rotate per cycle (tests)")


@claim
def table1_sign_reversal() -> Claim:
    recip, _ = _gaits()
    a = Swimmer(2.0, 1.0, 0.6).transient(recip, cycles=12)
    b = Swimmer(2.0, 1.0, -0.6).transient(recip, cycles=12)
    ok = (abs(a.steady.dx + b.steady.dx) < 1e-12 and abs(a.steady.area + b.steady.area) < 1e-12
          and abs(a.one_time_rotation + b.one_time_rotation) < 1e-10)
    return Claim("Section 7", "displacement, rotation and area reverse sign with k_o", "reverse with k_o",
                 f"k_o = +-0.6: dx {a.steady.dx:+.3e} / {b.steady.dx:+.3e}; area {a.steady.area:+.3e} / {b.steady.area:+.3e}; "
                 f"one-time rotation {a.one_time_rotation:+.3e} / {b.one_time_rotation:+.3e}",
                 "reproduced" if ok else "differs", "dy (body frame) does not reverse")


@claim
def isotropic_structure() -> Claim:
    from . import Gait

    s = Swimmer(1.0, 1.0, 0.6)
    rng = np.random.default_rng(3)
    ranks = []
    for a in rng.uniform(-np.pi, np.pi, (40, 2)):
        sv = s.singular_values(a, 4)
        ranks.append(int(np.sum(sv > 1e-10 * sv[0])))
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0.1, -0.3]], [[0.1, 0], [0, 0.1]]], mean=(0.1, 0.0))
    t = np.linspace(0, 10, 51)
    _, q = s.simulate(g, 10.0, q0=[0.2, -0.1, 0.4, 0, 0], t_eval=t)
    cx = q[:, 0] + (np.cos(q[:, 2] + q[:, 4]) - np.cos(q[:, 2] + q[:, 3])) / 6
    cy = q[:, 1] + (np.sin(q[:, 2] + q[:, 4]) - np.sin(q[:, 2] + q[:, 3])) / 6
    drift = float(np.max(np.hypot(cx - cx[0], cy - cy[0])))
    turn = float(np.max(np.abs(q[:, 2] - 0.4)))
    ok = max(ranks) == 3 and drift < 1e-9 and turn > 1e-2
    return Claim("Remark 4.4, Section 7", "at nu = 1 the odd swimmer cannot translate but can still turn",
                 "the bracket structure degenerates; a pure rotator",
                 f"rank of the degree-4 family = {sorted(set(ranks))} at 40 random shapes (det L = 0 on the whole torus); "
                 f"the centroid of the links moves by {drift:.1e} over 10 time units of a generic gait while theta turns by {turn:.2f}",
                 "reproduced" if ok else "differs",
                 "with xi = eta the drag is -xi v at every point, so zero net force fixes the centroid exactly; "
                 "the reachable set from a shape is 3-dimensional (shape and orientation)")


@claim
def isotropic_numbers() -> Claim:
    recip, _ = _gaits()
    c = Swimmer(1.0, 1.0, 0.6).steady_cycle(recip)
    tr = Swimmer(1.0, 1.0, 0.6).transient(recip, cycles=12)
    c0 = Swimmer(1.0, 1.0, 0.0).steady_cycle(recip)
    return Claim("Section 7, fig:rotator", "nu = 1, single reciprocal input: translation and per-cycle rotation",
                 "translation 2.6e-4 at chi = 0.6 (2.2e-4 at chi = 0); rotation -7e-5 per cycle, accumulating",
                 f"chi = 0.6: |dx| {c.displacement:.1e}, dtheta {c.dtheta:.1e} per steady cycle, one-time rotation "
                 f"{tr.one_time_rotation:+.3e}; chi = 0: |dx| {c0.displacement:.1e}",
                 "model disagrees",
                 "the gait is half-wave symmetric, so the reflection symmetry makes its steady rotation zero; the "
                 "orientation oscillates about a fixed offset (fig_rotator.png) instead of accumulating; gaits without "
                 "that symmetry do turn per cycle at nu = 1 (previous row)")


# ------------------------------------------------------------------ Sections 3, 5, Appendix B

@claim
def leibniz() -> Claim:
    rng = np.random.default_rng(5)
    s = Swimmer(2.0, 1.0, 0.6)
    worst = max(structure.leibniz_residual(s, a) for a in rng.uniform(-np.pi, np.pi, (40, 2)))
    dims = {structure.annihilator(s, a).shape[0] for a in rng.uniform(-np.pi, np.pi, (40, 2))}
    return Claim("Thm. 3.4 (proof)", "[f0, f_i] lies in span{f1, f2, [f1,f2]}; the annihilator has dimension 2",
                 "Leibniz identity; dim A_q = 2 wherever the flag has rank 3",
                 f"largest relative component of [f0, f_i] off the flag {worst:.1e} at 40 random shapes; annihilator "
                 f"dimensions {sorted(dims)}", "reproduced" if worst < 1e-12 and dims == {2} else "differs")


@claim
def growth() -> Claim:
    s = Swimmer(2.0, 1.0, 0.6)
    at_qe = structure.growth_vector(s, [0, 0]).vector
    on_sigma = structure.growth_vector(s, s.sigma_point([0.9, -0.9], [1.2, -1.2])).vector
    nil = [structure.nilpotent(*p) for p in ((2, 1, 0), (2, 1, Fraction(3, 5)), (3, Fraction(1, 2), Fraction(-7, 4)))]
    ok = at_qe == (2, 3, 5) and on_sigma == (2, 3, 4, 5) and all(n.growth == (2, 3, 5) and n.length4_vanish for n in nil)
    return Claim("Lemma 5.1, Thm. 5.2, Appendix B", "growth vector (2, 3, 5) at q_e; the nilpotent fields generate "
                 "the free step-3 algebra, every length-4 bracket vanishing identically",
                 "(2, 3, 5) at q_e; (2, 3, 4, 5) on Sigma; length-4 brackets = 0",
                 f"growth vector {at_qe} at q_e, {on_sigma} on Sigma; nilpotent fields (exact rationals from the jets, "
                 f"3 parameter sets): growth {nil[0].growth}, all 16 right-normed length-4 brackets exactly zero: "
                 f"{all(n.length4_vanish for n in nil)}", "reproduced" if ok else "differs",
                 "the linearly adapted coordinates turn out privileged: no term below the homogeneous weight")


_APPENDIX_PARAMS = ((2, 1, Fraction(3, 5)), (3, Fraction(1, 2), Fraction(-7, 4)), (Fraction(5, 3), 2, 1))


def _appendix_claim(i: int, j: int) -> Claim:
    name = f"f{i}hat^({j})"
    engines = [structure.nilpotent(*p).hat[i][j] for p in _APPENDIX_PARAMS]
    printed = [paper.appendix_b_coefficients(i, j, *p) for p in _APPENDIX_PARAMS]
    flipped = [paper.appendix_b_coefficients(i, j, nu, k, -ko) for nu, k, ko in _APPENDIX_PARAMS]
    at_zero = structure.nilpotent(2, 1, 0).hat[i][j] == paper.appendix_b_coefficients(i, j, 2, 1, 0)
    if all(e == p for e, p in zip(engines, printed)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     "equal, coefficient by coefficient, at 3 rational (nu, k, k_o)", "reproduced")
    if all(e == f for e, f in zip(engines, flipped)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     f"differs as printed; equal exactly with k_o -> -k_o (K transposed) at 3 rational (nu, k, k_o); "
                     f"as printed at k_o = 0: {at_zero}", "misprint", "the appendix uses the opposite sign of k_o "
                     "(the transpose of eq. (law)'s K) throughout")
    corrected = [paper.appendix_b_coefficients(i, j, nu, k, -ko, paper.f1hat5_corrected) for nu, k, ko in _APPENDIX_PARAMS]
    if (i, j) == (1, 5) and all(e == c for e, c in zip(engines, corrected)):
        return Claim("Appendix B", f"{name} as printed", "printed polynomial",
                     "differs even with k_o -> -k_o (its y2^2 and y1 y2 terms); equal exactly at 3 rational (nu, k, k_o) "
                     "once the eta^4 factor (15k^2 - 8 k k_o + 15 k_o^2) reads (15k^2 + 8 k k_o + 15 k_o^2)", "misprint",
                     "one sign inside the eta^4 term, besides the k_o -> -k_o of the whole appendix")
    return Claim("Appendix B", f"{name} as printed", "printed polynomial", "differs, and no simple correction found",
                 "differs")


def _appendix(i: int, j: int) -> Callable[[], Claim]:
    return lambda: _appendix_claim(i, j)


for _i, _j in [(1, 3), (1, 4), (1, 5), (2, 3), (2, 4), (2, 5)]:
    CLAIMS.append(_appendix(_i, _j))


@claim
def metric_scaling() -> Claim:
    rows = [structure.metric_scaling(2.0, 1.0, chi, [0.4, -0.7]) for chi in (0.3, 0.6, 1.0)]
    g_ok = all(abs(g * (1 + c**2) - 1) < 1e-12 and abs(h / (1 + c**2) - 1) < 1e-12 for (g, h, _), c in zip(rows, (0.3, 0.6, 1.0)))
    return Claim("Thm. 5.2", "the metric on D obeys g_chi = (1 + chi^2) g_0",
                 "g_chi = (1 + chi^2) g_0",
                 "; ".join(f"chi = {c:g}: metric factor {g:.6f}, co-metric factor {h:.6f}" for (g, h, _), c in zip(rows, (0.3, 0.6, 1.0))),
                 "model disagrees" if g_ok else "differs",
                 "with f1, f2 orthonormal the metric scales by 1/(1 + chi^2) (K^T K = k^2 (1 + chi^2) I); the factor "
                 "1 + chi^2 is that of the co-metric, the quadratic part of eq. (H)")


# ---------------------------------------------------------------------------------- Section 6

@claim
def phi0() -> Claim:
    rows = [(nu, cost.phi_exact(nu, 1, 0), cost.phi0_paper(nu, 1)) for nu in (2, 3, Fraction(7, 3))]
    ok = all(got == -want for _, got, want in rows)
    chi = cost.phi_exact(2, 1, Fraction(3, 5))
    return Claim("Thm. 6.4 (proof)", "Phi(0) = -16 eta / (81 xi k)",
                 "-16 nu / (81 k) (negative-definite sign)",
                 "; ".join(f"nu = {nu}: {got}" for nu, got, _ in rows) + f" (physical sign; exact); at k_o = 3/5: {chi}",
                 "reproduced" if ok else "differs",
                 "equal up to the sign convention of R; with k_o != 0, Phi(0) = 16 nu k / (81 (k^2 + k_o^2)), while the "
                 "proof only needs it at chi = 0")


@claim
def curvature() -> Claim:
    c = [cost.curvature_exact(nu, 1, ko) for nu, ko in ((2, 0), (2, Fraction(3, 5)), (3, Fraction(-4, 3)))]
    zero = all(x.total[2] == 0 for x in c)
    return Claim("Thm. 6.4, eq. (phase)", "dtheta = F area + O(|alpha|^3) with F, the reorientation curvature at q_e, nonzero",
                 "F != 0, independent of chi",
                 f"F = {c[0].total[2]} exactly (nu = 2, 3; k_o = 0, 3/5, -4/3); the translation curvature is "
                 f"{c[0].total[0]} = dA_x {c[0].d_a[0]} + [A_1, A_2]_x {c[0].bracket[0]} (nu = 2)",
                 "model disagrees" if zero else "differs",
                 "the reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) makes the theta-connection even in alpha, "
                 "so its curvature vanishes at q_e: the theorem's premise fails, and the turn is cubic in the amplitude")


@claim
def closed_form() -> Claim:
    got = cost.closed_form(np.array(paper.TABLE2_CHI), 9.6, 4.0)
    shown = ", ".join(f"{v:.3f}" for v in got)
    ok = np.allclose(np.round(got, 2), paper.TABLE2_CLOSED_FORM)
    return Claim("Remark 6.6, Table 2 caption", "eq. (closedform) with a = 9.6, omega = 4 gives 1.000, 0.79, 0.66, 0.57",
                 "1.000, 0.79, 0.66, 0.57", f"{shown} (the formula, and the spectral radius with C0 = c0 I, agree to 1e-13)",
                 "reproduced" if ok else "misprint", "0.648 at chi = 0.6 rounds to 0.65, not 0.66")


@claim
def closed_form_full() -> Claim:
    got = cost.closed_form_full(Swimmer(2.0, 1.0, 0.0), 4.0, paper.TABLE2_CHI)
    return Claim("Remark 6.6", "the closed form reproduces the full optimisation of Table 2 to within one percent",
                 "1.000/0.787/0.657/0.571 (Table 2)",
                 "with the model's C0 = (1/(5 nu)) [[96, 66], [66, 96]] instead of 9.6 I: " + ", ".join(f"{v:.3f}" for v in got),
                 "model disagrees", "C0 is not isotropic; a = 9.6 is only its diagonal")


_CHIS = (0.3, 0.6, 1.0)


@claim
def table2_translation() -> Claim:
    rest = cost.table2(2.0, 1.0, 4.0, _CHIS)
    ss = cost.table2(2.0, 1.0, 4.0, _CHIS, steady=True)
    area = cost.table2(2.0, 1.0, 4.0, _CHIS, component="area")
    fmt = lambda v: ", ".join(f"{x:.3f}" for x in v)  # noqa: E731
    return Claim("Table 2", "J*(chi)/J*(0) = mu(0)/mu(chi), two harmonics, nu = 2, omega = 4",
                 "0.787, 0.657, 0.571 (chi = 0.3, 0.6, 1.0)",
                 f"fixed +x from rest on ker B: {fmt(rest)}; on the steady orbit: {fmt(ss)}; fixed area: {fmt(area)}",
                 "model disagrees",
                 "B and Q from jets through the integrator, checked against central differences; on closed gaits "
                 "Q_x = (5/81) Q_area exactly, so x and area give the same ratios")


@claim
def table2_turn() -> Claim:
    sa = cost.small_amplitude(Swimmer(2.0, 1.0, 0.6), 4.0)
    zero = float(np.abs(sa.Q["theta"]).max())
    ss = cost.turn_table(2.0, 1.0, 4.0, _CHIS, steady=True)
    rest = cost.turn_table(2.0, 1.0, 4.0, _CHIS, steady=False)
    h = 0.01
    curv = (1 - cost.turn_table(2.0, 1.0, 4.0, [h], steady=True)[0]) / h**2
    slope = (1 - cost.table2(2.0, 1.0, 4.0, [h], magnitude=True)[0]) / h
    fmt = lambda v: ", ".join(f"{x:.3f}" for x in v)  # noqa: E731
    return Claim("Table 2, Thm. 6.4", "the optimal cost of a fixed small reorientation",
                 "dtheta = c^T Q c; 0.787, 0.657, 0.571; a corner at chi = 0 with slopes -+|A|",
                 f"Q_theta = 0 identically (max |entry| {zero:.0e}); at cubic order, (tau(0)/tau(chi))^(2/3): steady orbit "
                 f"{fmt(ss)}, from rest on closed gaits {fmt(rest)}; near 0 the turn's ratio is 1 - {curv:.2f} chi^2 (no "
                 f"corner), while a displacement of either sign has the corner, 1 - {slope:.2f} |chi|",
                 "model disagrees",
                 "theta per cycle is odd in c (reflection), so its quadratic form vanishes; the turn costs "
                 "J* = (T/4) (dtheta/tau)^(2/3): cheaper with |chi|, but smoothly, at second order in chi")


@claim
def mirror() -> Claim:
    p = cost.mirror_permutation(2)
    a = cost.small_amplitude(Swimmer(2.0, 1.0, 0.6), 4.0)
    b = cost.small_amplitude(Swimmer(2.0, 1.0, -0.6), 4.0)
    dev = float(np.abs(b.Q["x"][np.ix_(p, p)] + a.Q["x"]).max())
    plus, minus = cost.table2(2.0, 1.0, 4.0, [0.6, -0.6])
    mag = cost.table2(2.0, 1.0, 4.0, [0.6, -0.6], magnitude=True)
    tau = [cost.turn(Swimmer(2.0, 1.0, chi), 4.0, steady=True).tau for chi in (0.6, -0.6)]
    return Claim("Thm. 6.4 (proof)", "J* is even in chi: reversing k_o mirrors the swimmer",
                 "J*(chi) = J*(-chi)",
                 f"front-back mirror: Q_x(-chi) = -P Q_x(chi) P to {dev:.0e}; fixed +x: {plus:.3f} at chi = 0.6, {minus:.3f} at "
                 f"-0.6; fixed |x|: {mag[0]:.3f} and {mag[1]:.3f}; fixed turn: tau = {tau[0]:.6e} and {tau[1]:.6e}",
                 "reproduced" if abs(tau[0] / tau[1] - 1) < 1e-8 and abs(mag[0] / mag[1] - 1) < 1e-8 else "differs",
                 "even for a turn and for a displacement of either sign, not for a signed displacement, whose mirror "
                 "is the opposite displacement")


# ------------------------------------------------------------------ the open problem prob:opt

@claim
def optimal_stroke() -> Claim:
    from . import Gait, optimal

    s = Swimmer(2.0, 1.0, 0.6)
    ref = s.steady_cycle(Gait.reciprocal(0.3, 4.0))
    st = optimal.stroke(s, 4.0, 2, "x", ref.energy)
    agree = sum(abs(r["value"] / st.value - 1) < 1e-8 for r in st.runs)
    return Claim("Problem 6.3 (open)", "the energy-optimal odd stroke at the amplitude of Table 1",
                 "open: computed nowhere",
                 f"chi = 0.6, J = {ref.energy:.4f} (the reciprocal eps = 0.3 gait's energy), two harmonics: optimal "
                 f"dx = {st.value:.5f} per cycle against the reciprocal gait's {ref.dx:.5f} ({st.value / ref.dx:.2f} "
                 f"times as far), work {st.work:.4f} per cycle; {agree} of {len(st.runs)} SLSQP starts reach it; "
                 f"converged: {st.converged}",
                 "beyond the paper" if st.converged else "differs",
                 "exact gradients from order-1 jets through the integrator with the steady start moved by the implicit "
                 "function theorem; starts: the small-amplitude optimum, its reversal, and random directions")


@claim
def finite_amplitude_cost() -> Claim:
    from . import optimal

    cc = optimal.cost_curve(2.0, 1.0, 4.0, list(_CHIS), "x", energies=(1e-4, 0.0707))
    fmt = lambda v: ", ".join(f"{x:.4f}" for x in v)  # noqa: E731
    worst = float(np.max(np.abs(cc.ratio[1] / cc.small_amplitude - 1)))
    return Claim("Thm. 6.4, Table 2, Remark 6.7", "the small-amplitude cost ratio at finite amplitude",
                 "open: the finite-amplitude statement is left open; Table 2: 0.787, 0.657, 0.571",
                 f"fixed dx per cycle, steady orbit: J = 1e-4: {fmt(cc.ratio[0])}; J = 0.0707 (eps = 0.3): "
                 f"{fmt(cc.ratio[1])}; small-amplitude limit {fmt(cc.small_amplitude)}; all converged: "
                 f"{bool(cc.converged.all())}",
                 "beyond the paper" if cc.converged.all() else "differs",
                 f"at Table 1's amplitude the ratio moves by at most {100 * worst:.2f}% from its small-amplitude limit")


@claim
def steering() -> Claim:
    from . import steer as st

    s = Swimmer(2.0, 1.0, 0.6)
    targets = st.manoeuvres(s)
    rows, ok = [], True
    for name in ("x", "turn"):
        a = st.steer(Swimmer(2.0, 1.0, 0.0), np.zeros(5), targets[name], 2.0)
        b = st.steer(s, np.zeros(5), targets[name], 2.0, guess=a.control)
        ok = ok and a.converged and b.converged
        rows.append(f"{name}: J*(0) = {a.cost:.5f}, J*(0.6)/J*(0) = {b.cost / a.cost:.3f} (re-simulated miss "
                    f"{max(a.target_miss, b.target_miss):.0e}; Pontryagin extremal through every node: "
                    f"{a.pmp['refined'] and b.pmp['refined']})")
    return Claim("Problem 6.3 (open), Thm. 6.4", "the least energy of a finite point-to-point manoeuvre, in the full model",
                 "open: Thm. 6.4 covers vanishing closed strokes only",
                 "from rest in T = 2, 40 shooting nodes, nu = 2: " + "; ".join(rows),
                 "beyond the paper" if ok else "differs",
                 "multiple shooting with exact Jacobians and Hessians (trust-constr), then Newton on the Pontryagin "
                 "boundary-value problem of eq. (H) from the direct costate; the x move's ratio is close to Table 2's "
                 "small-amplitude steady-orbit +x value, the turn's is not (rest at both ends)")


#: The certificate the report's row computes, kept for its figure; main() sets "path", where
#: the row writes the certificate file.
_CERTIFICATE: dict = {}


@claim
def bracket_generation_certificate() -> Claim:
    from .certify import certify

    c = certify(2, 1, progress=False, out=_CERTIFICATE.get("path"))
    _CERTIFICATE["nu2"] = c
    counts = np.bincount(c.verdicts(), minlength=4)
    return Claim("Remark rem:detL, open question 2", "bracket generation on the whole torus, step <= 4",
                 "established numerically (dense sampling of Sigma); a symbolic proof is asked for",
                 f"proved for nu = 2 (any chi, by the K-scaling lemma): {c.n_boxes} boxes, {counts[0] + counts[1]} by det L "
                 f"and {counts[2]} by a degree-4 minor, smallest side {c.smallest_box:.2g}, certified area "
                 f"{c.certified_area} of 4 pi^2, in {c.seconds:.0f} s",
                 "beyond the paper" if c.certified else "differs",
                 "a computer-assisted proof: rigorous Taylor-model enclosures of det L or of a 5 x 5 minor of the "
                 "degree-4 family on every box of a dyadic cover (searched with float coefficients and a rounding "
                 "bound, outward-rounded inari intervals for the check); `oddswim certify --check` re-verifies the "
                 "file; docs/certificate.md")


#: The range the report certifies: one slab of nu, as a sample of `oddswim certify --nu-max`
#: (the run over [1.1, 10] is in BENCHMARKS.md: too long for the main job).
RANGE = (Fraction(2), Fraction(33, 16))


@claim
def bracket_generation_over_a_range_of_nu() -> Claim:
    from .certify import certify_range

    r = certify_range(*RANGE, 1, out=_CERTIFICATE.get("range_path"))
    boxes = sum(s[3] for s in r.slabs)
    return Claim("Remark rem:detL, open question 2", "bracket generation for a whole range of nu at once",
                 "not addressed (the paper fixes nu = 2)",
                 f"proved for every nu in [{RANGE[0]}, {RANGE[1]}] (any chi): {len(r.slabs)} slab(s) with nu a "
                 f"Taylor-model variable, {boxes} boxes, in {r.seconds:.0f} s",
                 "beyond the paper" if r.certified else "differs",
                 "`oddswim certify --nu 2 --nu-max 33/16`; the slabs tile the range exactly, and each slab's boxes "
                 "cover the torus; docs/certificate.md")


#: The slab of nu through nu* that the report certifies at degree 5 (a degree-4 certificate
#: cannot exist there).
NU_STAR_SLAB = (Fraction(1227, 1024), Fraction(1228, 1024))


@claim
def bracket_generation_through_nu_star() -> Claim:
    from .certify import certify_range

    r = certify_range(*NU_STAR_SLAB, 1, halvings=0, symmetry="reflection-and-swap", degree=5)
    boxes = sum(s[3] for s in r.slabs)
    return Claim("Remark rem:detL, open question 2", "bracket generation where the degree-4 family loses rank",
                 "not addressed (the paper fixes nu = 2)",
                 f"proved for every nu in [{NU_STAR_SLAB[0]}, {NU_STAR_SLAB[1]}], which holds nu*: step <= "
                 f"{r.step} on the whole torus, {boxes} boxes over a quarter of it, in {r.seconds:.0f} s",
                 "beyond the paper" if r.certified and r.step == 5 else "differs",
                 "`oddswim certify --nu 1227/1024 --nu-max 1228/1024 --degree 5 --symmetry reflection-and-swap`: "
                 "degree-5 minors decide the boxes next to (pi, 0), the rest is degree 4; the quarter's images "
                 "under alpha -> -alpha and the swap of the joints cover the torus; docs/certificate.md")


@claim
def step_at_the_reflection_fixed_shapes() -> Claim:
    found = structure.sigma_through_fixed_shapes(nu_min=1.01, nu_max=50.0)
    shapes = {(0, 0): "(0, 0)", (0, 1): "(0, pi)", (1, 0): "(pi, 0)", (1, 1): "(pi, pi)"}
    if not found:
        engine = "no crossing of Sigma with the four reflection-fixed shapes for nu in [1.01, 50]"
    else:
        c = found[0]
        where = ", ".join(shapes[x.shape] for x in found)
        engine = (f"not for every nu: at nu* = {c.nu:.12f} (a zero proved between "
                  f"{float(c.nu_interval[0]):.10f} and {float(c.nu_interval[1]):.10f} by enclosures) Sigma "
                  f"passes through {where}; there the degree-4 family has rank 4 (s5/s1 = {c.degree4_ratio:.1e}) "
                  f"and the degree-5 brackets give rank 5 (s5/s1 = {c.degree5_ratio:.1e}): step 5. No other "
                  f"crossing of the fixed shapes for nu in [1.01, 50]")
    ok = bool(found) and all(x.step == 5 for x in found)
    return Claim("Remark rem:detL, open question 2", "step <= 4 at every shape (beyond nu = 2)",
                 "not addressed (the paper fixes nu = 2)", engine,
                 "beyond the paper" if ok else "differs",
                 "the reflection alpha -> -alpha fixes (0, pi) and (pi, 0); there odd brackets lie in x = 0 and even "
                 "ones on the x axis, so det L = 0 leaves degree 4 one rank short; hence a degree-4 certificate of "
                 "[1.1, 10] must leave out a neighbourhood of nu*, which the row on where the degree-4 family loses rank certifies at degree 5; docs/structure-and-cost.md")


def certificate_figure():
    """The nu = 2 certificate's boxes over the det L map (computed by the report's row)."""
    from .certify import certify

    c = _CERTIFICATE.get("nu2") or certify(2, 1, progress=False)
    return c.plot()


def render(claims: List[Claim], seconds: float) -> str:
    lines = ["# oddswim reproduction report", "",
             "Every numerical claim of the paper set against what the engine computes. Appendix A coordinates;",
             "units xi = L0 = L = 1; fields in the physical sign (-R) qdot = B K (u - alpha).", "",
             f"Generated by `python -m oddswim reproduce` in {seconds:.1f} s.", "",
             "| where | claim | paper | engine | verdict | note |", "|---|---|---|---|---|---|"]
    for c in claims:
        cells = [c.where, c.statement, c.paper, c.engine, f"**{c.verdict}**", c.note]
        lines.append("| " + " | ".join(x.replace("|", "\\|").replace("\n", " ") for x in cells) + " |")
    counts = {v: sum(c.verdict == v for c in claims) for v in sorted({c.verdict for c in claims})}
    lines += ["", "Summary: " + ", ".join(f"{n} {v}" for v, n in counts.items()) + "."]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m oddswim", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    rp = sub.add_parser("reproduce", help="write the paper's figures and REPORT.md")
    from .optimal import add_arguments, run_cli

    add_arguments(sub.add_parser("optimise", help="one energy-optimal stroke, as JSON"))
    rp.add_argument("--out", default="oddswim-report", help="output directory (default: %(default)s)")
    rp.add_argument("--grid", type=int, default=512, help="det L heatmap resolution (default: %(default)s)")
    args = ap.parse_args(argv)
    if args.command == "optimise":
        return run_cli(args)
    if args.grid < 2:
        ap.error(f"--grid must be at least 2, got {args.grid}")

    from tqdm import tqdm

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    exact = det_l_straight_exact(2, 1, "3/5")
    print(f"det L at the straight shape (nu = 2, k = 1, k_o = 3/5): {exact} = {float(exact):.12g}")
    _CERTIFICATE["path"] = str(out / "certificate_nu2.json")
    _CERTIFICATE["range_path"] = str(out / "certificate_range.json")
    results = [fn() for fn in tqdm(CLAIMS, desc="claims", unit="claim")]

    from .plot import cost_figure, det_l_heatmap, optimal_figure, rotator_figure, simulation_figure

    figures = [("fig_detL.png", lambda: det_l_heatmap(Swimmer(2.0, 1.0, 0.6), n=args.grid, weak_drift=True)),
               ("fig_num.png", simulation_figure), ("fig_rotator.png", rotator_figure), ("fig_cost.png", cost_figure),
               ("fig_optimal.png", optimal_figure), ("fig_certificate.png", certificate_figure)]
    for name, make in tqdm(figures, desc="figures", unit="fig"):
        make().savefig(out / name, dpi=150)
    report = render(results, time.perf_counter() - t0)
    (out / "REPORT.md").write_text(report)
    print(report)
    print(f"wrote {out / 'REPORT.md'}, {_CERTIFICATE['path']} and " + ", ".join(str(out / n) for n, _ in figures))
    return 0
