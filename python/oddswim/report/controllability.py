"""Sections 3 and 4: det L at the straight shape, the first bracket, the abnormal covectors,
the K-scaling lemma, the singular set Sigma and the sign pattern of det L."""

from __future__ import annotations

from fractions import Fraction
from typing import List

import numpy as np

from .. import Swimmer, det_l_straight_exact, paper, structure
from . import Claim, claim, judge

#: docs/conventions.md: the point (a, -a) of Sigma at nu = 2, from an independent 40-digit
#: computation.
SIGMA_A_CONVENTIONS = 1.05346493555732


@claim()
def det_l_straight() -> Claim:
    got = det_l_straight_exact(2, 1, "3/5")
    want = Fraction(668046171592224, 6103515625)
    return Claim("Prop. 4.1, eq. (detL)", "det L at q_e for nu = 2, k = 1, k_o = 3/5 (exact)",
                 f"{want} (eq. (detL) with xi = 1; docs/conventions.md)", f"{got} (exact rational jets)",
                 "exact equality of rationals", judge(got == want))


@claim()
def det_l_formula() -> Claim:
    cases: List[tuple] = [(1, 1, 0), (2, 1, 0), (Fraction(3, 2), Fraction(2, 3), Fraction(1, 5)), (5, 1, -1),
                          (Fraction(7, 4), 3, Fraction(11, 10)), (Fraction(1, 3), Fraction(1, 2), 2),
                          (3, 1, Fraction(1, 2))]
    got = [det_l_straight_exact(*c) for c in cases]
    bad = [c for c, g in zip(cases, got) if g != paper.det_l(*c)]
    at_one = got[0]
    return Claim("Prop. 4.1, eq. (detL)", "the closed form of det L at q_e holds for all (nu, k, k_o)",
                 "eq. (detL)", f"exact equality at {len(cases) - len(bad)}/{len(cases)} rational parameter sets; "
                 f"at nu = 1: det L = {at_one}",
                 "exact equality of rationals, at every set", judge(not bad),
                 "the sets include nu = 1, where eq. (detL) has the factor (nu - 1)^2 (Remark 4.4)")


@claim()
def first_bracket() -> Claim:
    b = Swimmer(2.0, 1.0, 0.0).bracket_matrix([0.0, 0.0], degree=2)[:, 2]
    dev = float(np.max(np.abs(b - np.array([3.0, 0, 0, 0, 0]))))
    return Claim("Thm. 3.4 (Goh condition)", "[f1,f2] at q_e is along e_x",
                 "[f1,f2] proportional to e_x; docs/conventions.md: = 3 e_x (exact rationals)",
                 np.array2string(b, precision=15), f"max |[f1,f2] - 3 e_x| = {dev:.0e} <= 1e-13",
                 judge(dev <= 1e-13))


@claim()
def abnormal_covectors() -> Claim:
    params = ((2, 1, 0), (2, 1, Fraction(3, 5)), (3, 1, Fraction(-13, 10)), (Fraction(5, 2), 2, 1))
    bases = [structure.abnormal_basis(*p) for p in params]
    want = ((0, 3, Fraction(27, 14), 0, 1), (0, -3, Fraction(27, 14), 1, 0))
    ok = all((b.v1, b.v2) == want and b.ko_independent for b in bases)
    checked = sorted({x for b in bases for x in b.checked_ko})
    fmt = lambda v: "(" + ", ".join(str(x) for x in v[1:]) + ")"  # noqa: E731
    return Claim("Thm. 3.4", "the abnormal covectors at q_e: v1 = (3, 27/14, 0, 1), v2 = (-3, 27/14, 1, 0) in (p2..p5)",
                 "the annihilator of span{f1, f2, [f1,f2]}, two-dimensional and parameter-free",
                 f"exact annihilator from rational jets: v1 = {fmt(bases[0].v1)}, v2 = {fmt(bases[0].v2)} at (nu, k, k_o) = "
                 "(2, 1, 0), (2, 1, 3/5), (3, 1, -13/10), (5/2, 2, 1); at each, the same at k_o = "
                 + ", ".join(str(x) for x in checked),
                 "exact equality of rationals, at every parameter set", judge(ok),
                 "independent of nu, k and k_o on these sets")


@claim()
def k_scaling() -> Claim:
    rng = np.random.default_rng(1)
    worst, n = 0.0, 0
    for chi in (0.3, 0.6, 1.0):
        s0, sc = Swimmer(2.0, 1.0, 0.0), Swimmer(2.0, 1.0, chi)
        for a in rng.uniform(-3, 3, (50, 2)):
            d0 = s0.det_l(a)
            if abs(d0) > 1e-3:
                n += 1
                worst = max(worst, abs(sc.det_l(a) / ((1 + chi**2) ** 5 * d0) - 1))
    return Claim("Lemma 3.3, Remark 4.3", "det L(alpha; chi) = (1 + chi^2)^5 det L(alpha; 0)", "exact identity",
                 f"max relative deviation {worst:.1e} over {n} random shapes (|det L| > 1e-3) and chi = 0.3, 0.6, 1",
                 "relative deviation <= 1e-12", judge(n > 100 and worst <= 1e-12))


@claim()
def sigma_point() -> Claim:
    pts = {ko: Swimmer(2.0, 1.0, ko).sigma_point([0.9, -0.9], [1.2, -1.2]) for ko in (0.0, 0.6)}
    a = float(pts[0.0][0])
    on_anti = abs(pts[0.0][1] + a) <= 1e-14
    same = abs(pts[0.6][0] - a) <= 1e-13
    s = Swimmer(2.0, 1.0, 0.0)
    diag, scale = s.det_l([a, a]), abs(s.det_l([0.0, 0.0]))
    printed = abs(a - 1.0535) <= 5e-5
    independent = abs(a - SIGMA_A_CONVENTIONS) <= 1e-13
    return Claim("Remark 4.3", "a point of Sigma at alpha_-1 = alpha_+1 = 1.0535 (nu = 2)",
                 "1.0535, on the diagonal of the paper's eq. (frames) convention",
                 f"({a:.15f}, {-a:.15f}) on the anti-diagonal of Appendix A coordinates: {on_anti}; the same at "
                 f"k_o = 0.6: {same}; det L({a:.4f}, {a:.4f}) = {diag:.4g} ({abs(diag) / scale:.1e} of det L(q_e)), so "
                 f"the diagonal point of Appendix A coordinates is not on Sigma",
                 "|a - 1.0535| <= 5e-5 (the printed digits); |a - 1.05346493555732| <= 1e-13 (docs/conventions.md, "
                 "40 digits); on the anti-diagonal; k_o-independent to 1e-13; |det L(a, a)| > 1e-3 det L(q_e)",
                 judge(printed and independent and on_anti and same and abs(diag) > 1e-3 * scale),
                 "eq. (frames) measures alpha_-1 with the opposite sign, so its diagonal is this anti-diagonal")


@claim()
def sigma_singular_values() -> Claim:
    a = [SIGMA_A_CONVENTIONS, -SIGMA_A_CONVENTIONS]
    fmt = lambda v: "(" + ", ".join(f"{x:.3g}" for x in v) + ")"  # noqa: E731
    s0, s6 = Swimmer(2.0, 1.0, 0.0), Swimmer(2.0, 1.0, 0.6)
    sv = {name: (sw.singular_values(a, 3), sw.singular_values(a, 4)) for name, sw in (("0", s0), ("0.6", s6))}
    fd = np.linalg.svd(s6.bracket_matrix(a, degree=3, method="fd", order=2, step=1e-3), compute_uv=False)
    paper3, paper4 = [1.7e2, 29, 8.6, 1.8], [1.0e3, 4.2e2, 73, 30, 7.4]
    units3, units4 = [10, 1, 0.1, 0.1], [100, 10, 1, 1, 0.1]

    def match(k):
        s3, s4 = sv[k]
        return all(abs(x - v) <= u for x, v, u in zip(s3, paper3, units3)) and all(
            abs(x - v) <= u for x, v, u in zip(s4, paper4, units4))

    rel5 = float(sv["0.6"][0][4] / sv["0.6"][0][0])
    ok = match("0.6") and not match("0") and rel5 <= 1e-12
    return Claim("Remark 4.3", "singular values at the Sigma point: degree 3 and with the four degree-4 brackets",
                 "(1.7e2, 29, 8.6, 1.8, 2e-10); (1.0e3, 4.2e2, 73, 30, 7.4), for k = 1 and an unnamed k_o",
                 f"k_o = 0: {fmt(sv['0'][0])}; {fmt(sv['0'][1])}. k_o = 0.6: {fmt(sv['0.6'][0])}; {fmt(sv['0.6'][1])}; "
                 f"degree-3 s5/s1 = {rel5:.1e}; by second-order central differences (step 1e-3) s5/s1 = "
                 f"{fd[4] / fd[0]:.1e}",
                 "each printed value within one unit of its last digit at k_o = 0.6 (and not at k_o = 0); "
                 "degree-3 s5/s1 <= 1e-12",
                 judge(ok),
                 "the printed values are those of chi = 0.6 (the chi of fig:detL), not of k_o = 0; the exact jets put s5 "
                 "at rounding level, and finite differences leave it far above (the value above)")


@claim(cost=0.6)
def sigma_certificate() -> Claim:
    t = Swimmer(2.0, 1.0, 0.6).trace_sigma(grid=512)
    ok = t.min_rel_sv4 > 1e-6 and len(t.rank_drops) == 0 and t.max_rel_sv3 <= 1e-8
    return Claim("Remark 4.3", "degree-4 brackets restore full rank on Sigma",
                 "checked at one point", f"traced {len(t)} closed curves, {t.n_points} points: degree-3 s5/s1 <= "
                 f"{t.max_rel_sv3:.1e}; degree-4 min s5/s1 = {t.min_rel_sv4:.2e} at ({t.argmin_sv4[0]:.4f}, "
                 f"{t.argmin_sv4[1]:.4f}); {len(t.rank_drops)} rank drops",
                 "degree-3 s5/s1 <= 1e-8 on Sigma (rank 4) and degree-4 s5/s1 > 1e-6 at every traced point",
                 judge(ok), "the whole of Sigma, not one point: the degree-3 family has rank 4 there and the "
                 "degree-4 family rank 5")


def components(mask: np.ndarray, periodic: bool, min_fraction: float = 0.0) -> int:
    """Connected components (4-neighbour) of a boolean grid, optionally periodic (a torus), of
    at least ``min_fraction`` of the grid: scipy's labelling, with the labels that meet across
    the wrapped edges merged."""
    from scipy import ndimage

    labels, count = ndimage.label(mask)
    parent = list(range(count + 1))

    def find(x: int) -> int:
        while parent[x] != x:
            x = parent[x]
        return x

    if periodic:
        for u, v in list(zip(labels[0], labels[-1])) + list(zip(labels[:, 0], labels[:, -1])):
            if u and v:
                parent[find(int(u))] = find(int(v))
    sizes: dict = {}
    for lab, n in enumerate(np.bincount(labels.ravel())[1:], start=1):
        root = find(lab)
        sizes[root] = sizes.get(root, 0) + int(n)
    return sum(1 for c in sizes.values() if c >= min_fraction * mask.size)


@claim(cost=0.3)
def sign_pattern() -> Claim:
    n = 256
    a = -np.pi + 2 * np.pi * np.arange(n) / n
    g = Swimmer(2.0, 1.0, 0.6).det_l_grid(a, a)
    at_max = np.unravel_index(np.argmax(g), g.shape) == (n // 2, n // 2)
    exact = float(det_l_straight_exact(2, 1, "3/5"))
    positive_there = abs(g[n // 2, n // 2] / exact - 1) <= 1e-12
    neg = g < 0
    lobes = components(neg, periodic=False, min_fraction=0.01)
    torus = components(neg, periodic=True)
    return Claim("fig:detL", "det L > 0 near q_e with its maximum there, negative on four lobes",
                 "maximum at q_e; four negative lobes",
                 f"maximum at alpha = (0, 0): {at_max}; {lobes} negative lobes larger than 1% of the square in "
                 f"[-pi, pi]^2; {torus} negative components on the torus (256^2 grid); the grid's value at (0, 0) "
                 f"against the exact det L there: {abs(g[n // 2, n // 2] / exact - 1):.0e}",
                 "the grid's maximum at (0, 0), equal to the exact rational det L(q_e) to 1e-12; exactly 4 lobes",
                 judge(at_max and positive_there and lobes == 4),
                 f"on the torus the four lobes make {torus} components: lobes meet across the square's edges")
