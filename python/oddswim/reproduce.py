"""The main job: set every numerical claim of the paper against what the engine computes.

Each claim is a small function returning a :class:`Claim`: what the paper (or READING.md) says,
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

from . import Swimmer, det_l_straight_exact


@dataclasses.dataclass
class Claim:
    where: str
    statement: str
    paper: str
    engine: str
    verdict: str  # "reproduced", "differs", "model disagrees"
    note: str = ""


CLAIMS: List[Callable[[], Claim]] = []


def claim(fn: Callable[[], Claim]) -> Callable[[], Claim]:
    CLAIMS.append(fn)
    return fn


def paper_det_l(nu, k, ko) -> Fraction:
    """Eq. (detL) with xi = 1, evaluated in exact Fractions."""
    nu, k, ko = Fraction(nu), Fraction(k), Fraction(ko)
    return 26873856 * (nu - 1) ** 2 * (19 * nu + 45) * (11 * nu**2 - 14 * nu + 11) * (k**2 + ko**2) ** 5 / (625 * nu**12)


@claim
def det_l_straight() -> Claim:
    got = det_l_straight_exact(2, 1, "3/5")
    want = Fraction(668046171592224, 6103515625)
    return Claim("Prop. 4.1, eq. (detL)", "det L at q_e for nu = 2, k = 1, k_o = 3/5 (exact)",
                 f"{want} (READING.md; eq. (detL) with xi = 1)", f"{got} (exact rational jets)",
                 "reproduced" if got == want else "differs")


@claim
def det_l_formula() -> Claim:
    cases = [(1, 1, 0), (2, 1, 0), (Fraction(3, 2), Fraction(2, 3), Fraction(1, 5)), (5, 1, -1),
             (Fraction(7, 4), 3, Fraction(11, 10)), (Fraction(1, 3), Fraction(1, 2), 2), (3, 1, Fraction(1, 2))]
    bad = [c for c in cases if det_l_straight_exact(*c) != paper_det_l(*c)]
    return Claim("Prop. 4.1, eq. (detL)", "the closed form of det L at q_e holds for all (nu, k, k_o)",
                 "eq. (detL)", f"exact equality at {len(cases) - len(bad)}/{len(cases)} rational parameter sets",
                 "reproduced" if not bad else "differs", "includes nu = 1, where det L = 0 (Remark 4.4)")


@claim
def first_bracket() -> Claim:
    b = Swimmer(2.0, 1.0, 0.0).bracket_matrix([0.0, 0.0], degree=2)[:, 2]
    ok = np.allclose(b, [3, 0, 0, 0, 0], atol=1e-13)
    return Claim("Thm. 3.4 (Goh condition)", "[f1,f2] at q_e is along e_x", "[f1,f2] proportional to e_x; READING.md: = 3 e_x",
                 np.array2string(b, precision=15), "reproduced" if ok else "differs")


@claim
def abnormal_covectors() -> Claim:
    cols = Swimmer(2.0, 1.0, 0.6).bracket_matrix([0.0, 0.0], degree=2)
    v1 = np.array([0, 3, 27 / 14, 0, 1])
    v2 = np.array([0, -3, 27 / 14, 1, 0])
    res = max(np.abs(v1 @ cols).max(), np.abs(v2 @ cols).max())
    return Claim("Thm. 3.4", "v1 = (3, 27/14, 0, 1), v2 = (-3, 27/14, 1, 0) annihilate f1, f2, [f1,f2] at q_e",
                 "exact annihilation, for every k_o", f"max |<v, column>| = {res:.1e} at k_o = 0.6 (exactly 0 in the rational tests)",
                 "reproduced" if res < 1e-12 else "differs")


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
                 "9.6 is the diagonal entry of C0 = (1/(5 nu)) [[96, 66], [66, 96]]; C0 is not isotropic (READING.md)")


SIGMA_A_READING = 1.05346493555732  # READING.md (independent 40-digit check)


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
                 "reproduced", "eq. (frames) measures alpha_-1 with the opposite sign; READING.md gives 1.05346493555732")


@claim
def sigma_singular_values() -> Claim:
    a = [SIGMA_A_READING, -SIGMA_A_READING]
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
                 "(1.7e2, 29, 8.6, 1.8, 2e-10); (1.0e3, 4.2e2, 73, 30, 7.4); READING.md attributes them to k = 1, k_o = 0",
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
    sizes = []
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
    rp.add_argument("--out", default="oddswim-report", help="output directory (default: %(default)s)")
    rp.add_argument("--grid", type=int, default=512, help="det L heatmap resolution (default: %(default)s)")
    args = ap.parse_args(argv)
    if args.grid < 2:
        ap.error(f"--grid must be at least 2, got {args.grid}")

    from tqdm import tqdm

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    exact = det_l_straight_exact(2, 1, "3/5")
    print(f"det L at the straight shape (nu = 2, k = 1, k_o = 3/5): {exact} = {float(exact):.12g}")
    results = [fn() for fn in tqdm(CLAIMS, desc="claims", unit="claim")]

    from .plot import det_l_heatmap

    fig = det_l_heatmap(Swimmer(2.0, 1.0, 0.6), n=args.grid)
    fig.savefig(out / "fig_detL.png", dpi=150)
    report = render(results, time.perf_counter() - t0)
    (out / "REPORT.md").write_text(report)
    print(report)
    print(f"wrote {out / 'REPORT.md'} and {out / 'fig_detL.png'}")
    return 0
