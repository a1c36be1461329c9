"""The paper's open questions that the engine answers: energy-optimal strokes at finite
amplitude (Problem 6.3), point-to-point steering, and the proof of bracket generation on the
whole torus, at nu = 2, over a range of nu and through nu* where the step is 5."""

from __future__ import annotations

import json
import pathlib
import tempfile
from fractions import Fraction
from typing import Dict, Optional

import numpy as np

from .. import Gait, Swimmer, optimal, steer, structure
from .. import certify as certificates
from . import Claim, beyond, claim
from ._shared import shared
from .energy import table2

#: Where the certificate rows write their files; None: a temporary folder.
OUTPUT: Dict[str, Optional[str]] = {"dir": None}

#: The finite-amplitude cost curve of the report's row, reused by its figure.
COST_CURVE = dict(nu=2.0, k=1.0, omega=4.0, chis=(0.3, 0.6, 1.0), objective="x", energies=(1e-4, 0.0707))


def cost_curve():
    c = COST_CURVE
    return shared("cost_curve", lambda: optimal.cost_curve(c["nu"], c["k"], c["omega"], list(c["chis"]),
                                                         c["objective"], energies=c["energies"]))


def _path(name: str) -> str:
    folder = OUTPUT["dir"] or shared("tmp", tempfile.mkdtemp)
    return str(pathlib.Path(folder) / name)


@claim(cost=6.0)
def optimal_stroke() -> Claim:
    s = Swimmer(2.0, 1.0, 0.6)
    ref = s.steady_cycle(Gait.reciprocal(0.3, 4.0))
    st = optimal.stroke(s, 4.0, 2, "x", ref.energy)
    agree = sum(abs(r["value"] / st.value - 1) < 1e-8 for r in st.runs)
    again = s.steady_cycle(st.gait, method="dopri")
    resim = abs(again.dx / st.value - 1)
    energy_miss = abs(again.energy / ref.energy - 1)
    ok = st.converged and resim <= 1e-8 and energy_miss <= 1e-8 and st.value > ref.dx > 0
    return Claim("Problem 6.3 (open)", "the energy-optimal odd stroke at the amplitude of Table 1",
                 "open: computed nowhere",
                 f"chi = 0.6, J = {ref.energy:.4f} (the reciprocal eps = 0.3 gait's energy), two harmonics: optimal "
                 f"dx = {st.value:.5f} per cycle against the reciprocal gait's {ref.dx:.5f} ({st.value / ref.dx:.2f} "
                 f"times as far), work {st.work:.4f} per cycle; {agree} of {len(st.runs)} SLSQP starts reach it; "
                 f"re-simulated by DOPRI5: dx to {resim:.0e}, energy to {energy_miss:.0e}",
                 "SLSQP converged; the optimum re-simulated by DOPRI5 within 1e-8 in dx and energy; it beats the "
                 "reciprocal gait",
                 beyond(ok),
                 "exact gradients from order-1 jets through the integrator with the steady start moved by the implicit "
                 "function theorem; starts: the small-amplitude optimum, its reversal, and random directions")


@claim(cost=25.0)
def finite_amplitude_cost() -> Claim:
    cc = cost_curve()
    fmt = lambda v: ", ".join(f"{x:.4f}" for x in v)  # noqa: E731
    worst_small = float(np.max(np.abs(cc.ratio[0] / cc.small_amplitude - 1)))
    worst = float(np.max(np.abs(cc.ratio[1] / cc.small_amplitude - 1)))
    steady = table2(steady=True)
    limit = float(np.max(np.abs(cc.small_amplitude / steady - 1)))
    ok = bool(cc.converged.all()) and worst_small <= 1e-2 and limit <= 1e-8
    return Claim("Thm. 6.4, Table 2, Remark 6.7", "the small-amplitude cost ratio at finite amplitude",
                 "open: the finite-amplitude statement is left open; Table 2: 0.787, 0.657, 0.571",
                 f"fixed dx per cycle, steady orbit: J = 1e-4: {fmt(cc.ratio[0])}; J = 0.0707 (eps = 0.3): "
                 f"{fmt(cc.ratio[1])}; small-amplitude limit {fmt(cc.small_amplitude)} (the Table 2 row's steady-orbit "
                 f"values to {limit:.0e}); all converged: {bool(cc.converged.all())}",
                 "every fixed-point iteration converged; at J = 1e-4 the ratios within 1% of the small-amplitude "
                 "limit; that limit equal to the Table 2 row's steady-orbit ratios to 1e-8",
                 beyond(ok),
                 f"at Table 1's amplitude the ratio moves by at most {100 * worst:.2f}% from its small-amplitude limit")


def _steer_pair(name: str, targets):
    a = steer.steer(Swimmer(2.0, 1.0, 0.0), np.zeros(5), targets[name], 2.0)
    b = steer.steer(Swimmer(2.0, 1.0, 0.6), np.zeros(5), targets[name], 2.0, guess=a.control)
    return a, b


@claim(cost=30.0)
def steering() -> Claim:
    from concurrent.futures import ThreadPoolExecutor

    targets = steer.manoeuvres(Swimmer(2.0, 1.0, 0.6))
    with ThreadPoolExecutor(max_workers=2) as pool:
        pairs = dict(zip(("x", "turn"), pool.map(lambda n: _steer_pair(n, targets), ("x", "turn"))))
    rows, ok = [], True
    for name, (a, b) in pairs.items():
        miss = max(a.target_miss, b.target_miss)
        refined = bool(a.pmp.get("refined") and b.pmp.get("refined"))
        # The second-order condition: no conjugate point on (search start, T].
        second = refined and min(a.pmp["conjugate_time"], b.pmp["conjugate_time"]) > 2.0
        ok = ok and a.converged and b.converged and miss <= 1e-8 and refined and second and a.cost > 0 and b.cost > 0
        start = max(a.pmp.get("conjugate_search_from", 0.0), b.pmp.get("conjugate_search_from", 0.0))
        rows.append(f"{name}: J*(0) = {a.cost:.5f}, J*(0.6)/J*(0) = {b.cost / a.cost:.3f} (re-simulated miss "
                    f"{miss:.0e}; Pontryagin extremal through every node: {refined}; no conjugate point on "
                    f"({start:.2f}, 2]: {second})")
    small = table2(steady=True)[1]
    return Claim("Problem 6.3 (open), Thm. 6.4", "the least energy of a finite point-to-point manoeuvre, in the full model",
                 "open: Thm. 6.4 covers vanishing closed strokes only",
                 "from rest in T = 2, 40 shooting nodes, nu = 2: " + "; ".join(rows)
                 + f"; Table 2's small-amplitude steady-orbit +x ratio at chi = 0.6 is {small:.3f}",
                 "both solvers converged; the re-simulated controls reach the target within 1e-8; the Pontryagin "
                 "check refined, and the refined extremals have no conjugate point before T", beyond(ok),
                 "multiple shooting with exact Jacobians and Hessians (trust-constr), then Newton on the Pontryagin "
                 "boundary-value problem of eq. (H) from the direct costate, and Jacobi fields along the refined "
                 "extremal for its first conjugate time; a manoeuvre from rest to rest is not a "
                 "steady cycle, so its ratio need not be Table 2's")


#: The symmetry of the report's certificates: the boxes cover the quarter |alpha_p1| <= alpha_m1,
#: their exact images the rest of the torus (about 4 times less work than the whole torus).
SYMMETRY = "reflection-and-swap"


def nu2_certificate():
    """The certificate at nu = 2 (written to certificate_nu2.json), shared with its figure."""
    return shared("nu2", lambda: certificates.certify(2, 1, symmetry=SYMMETRY, progress=False,
                                                      out=_path("certificate_nu2.json")))


@claim(cost=16.0)
def bracket_generation_certificate() -> Claim:
    c = nu2_certificate()
    counts = np.bincount(c.verdicts(), minlength=5)
    ok = c.certified and c.certified_area == 1 and c.undecided.size == 0 and c.step == 4
    return Claim("Remark rem:detL, open question 2", "bracket generation on the whole torus, step <= 4",
                 "established numerically (dense sampling of Sigma); a symbolic proof is asked for",
                 f"proved for nu = 2 (any chi, by the K-scaling lemma): {c.n_boxes} boxes over a quarter of the torus, "
                 f"{counts[0] + counts[1]} by det L and {counts[2]} by a degree-4 minor, smallest side "
                 f"{c.smallest_box:.2g}, certified area with the boxes' images {c.certified_area} of 4 pi^2, in "
                 f"{c.seconds:.0f} s",
                 "certified area exactly 1, no box undecided, step 4", beyond(ok),
                 "a computer-assisted proof: rigorous Taylor-model enclosures of det L or of a 5 x 5 minor of the "
                 "degree-4 family on every box of a dyadic cover (searched with float coefficients and a rounding "
                 "bound, outward-rounded inari intervals for the check); the images of the boxes under "
                 "alpha -> -alpha and the swap of the joints cover the rest of the torus; `oddswim certify --check` "
                 "re-verifies the file; docs/certificate.md")


#: The range the report certifies: one slab of nu, as a sample of `oddswim certify --nu-max`
#: (the run over [1.1, 10] is in BENCHMARKS.md: too long for the main job).
RANGE = (Fraction(2), Fraction(33, 16))


def _tiles(slabs, lo: Fraction, hi: Fraction) -> bool:
    ends = [(Fraction(a), Fraction(b)) for a, b, *_ in slabs]
    return bool(ends) and ends[0][0] == lo and ends[-1][1] == hi and all(x[1] == y[0] for x, y in zip(ends, ends[1:]))


@claim(cost=16.0)
def bracket_generation_over_a_range_of_nu() -> Claim:
    r = certificates.certify_range(*RANGE, 1, symmetry=SYMMETRY, out=_path("certificate_range.json"))
    boxes = sum(s[3] for s in r.slabs)
    ok = r.certified and _tiles(r.slabs, *RANGE) and all(s[4] == 0 for s in r.slabs) and r.step == 4
    return Claim("Remark rem:detL, open question 2", "bracket generation for a whole range of nu at once",
                 "not addressed (the paper fixes nu = 2)",
                 f"proved for every nu in [{RANGE[0]}, {RANGE[1]}] (any chi): {len(r.slabs)} slab(s) with nu a "
                 f"Taylor-model variable, {boxes} boxes over a quarter of the torus, in {r.seconds:.0f} s",
                 "the slabs tile the range exactly, no box undecided, step 4", beyond(ok),
                 f"`oddswim certify --nu 2 --nu-max 33/16 --symmetry {SYMMETRY}`: the quarter's images under "
                 "alpha -> -alpha and the swap of the joints cover the torus; docs/certificate.md")


#: The slab of nu from 1 that the report certifies in the scaled centroid frame (the committed
#: python/oddswim/certificates/range-1-1.1.json.xz covers (1, 1.1]; docs/certificate.md, "Near nu = 1").
NEAR_ONE = (Fraction(1), Fraction(33, 32))


@claim(cost=14.0)
def bracket_generation_as_nu_tends_to_1() -> Claim:
    body = certificates.certify(1, 1, progress=False)
    r = certificates.certify_range(*NEAR_ONE, 1, symmetry=SYMMETRY, frame="centroid-scaled",
                                   out=_path("certificate_near_one.json"))
    boxes = sum(s[3] for s in r.slabs)
    ok = (r.certified and _tiles(r.slabs, *NEAR_ONE) and all(s[4] == 0 for s in r.slabs)
          and r.step == 4 and r.frame == "centroid-scaled" and not body.certified)
    return Claim("Remark rem:detL, open question 2", "bracket generation as nu -> 1, where every minor vanishes",
                 "not addressed (the paper fixes nu = 2)",
                 f"proved for every nu in {r.interval()} (any chi): the family in the centroid frame scaled by "
                 f"nu - 1 has minors = body minors / (nu - 1)^2 and a limit at nu = 1; {len(r.slabs)} slab(s), "
                 f"{boxes} boxes over a quarter of the torus, step <= {r.step}, in {r.seconds:.0f} s; in the body "
                 f"frame nu = 1 is {'certified' if body.certified else 'not certified'} (every minor vanishes)",
                 "the slabs tile [1, 33/32] exactly, no box undecided, step 4, and the body frame at nu = 1 not "
                 "certified", beyond(ok),
                 "`oddswim certify --nu 1 --nu-max 33/32 --frame centroid-scaled --symmetry reflection-and-swap`; "
                 "zero drag force makes the centroid's speed exactly (nu - 1) times a smooth function; "
                 "python/oddswim/certificates/range-1-1.1.json.xz proves (1, 1.1] the same way; docs/certificate.md")


#: The slab of nu through nu* that the report certifies at degree 5 (a degree-4 certificate
#: cannot exist there).
NU_STAR_SLAB = (Fraction(1227, 1024), Fraction(1228, 1024))


def _degree5_boxes(path: str):
    """The centres of the boxes a degree-5 minor decides, from the range file."""
    doc = json.loads(pathlib.Path(path).read_text())
    out = []
    for slab in doc["slabs"]:
        for b in slab["boxes"]:
            if max(b["columns"]) >= 9:
                side = 2 * np.pi / 2 ** b["level"]
                out.append((-np.pi + (b["i"] + 0.5) * side, -np.pi + (b["j"] + 0.5) * side))
    return np.array(out).reshape(-1, 2)


@claim(cost=25.0)
def bracket_generation_through_nu_star() -> Claim:
    path = _path("certificate_nu_star.json")
    r = certificates.certify_range(*NU_STAR_SLAB, 1, halvings=0, symmetry=SYMMETRY, degree=5, out=path)
    boxes = sum(s[3] for s in r.slabs)
    centres = _degree5_boxes(path)
    # Distance on the torus from (pi, 0), where the fundamental quarter meets Sigma's crossing.
    wrap = lambda d: (d + np.pi) % (2 * np.pi) - np.pi  # noqa: E731
    far = float(np.max(np.hypot(wrap(centres[:, 0] - np.pi), wrap(centres[:, 1])))) if len(centres) else np.inf
    ok = r.certified and r.step == 5 and _tiles(r.slabs, *NU_STAR_SLAB) and len(centres) > 0
    return Claim("Remark rem:detL, open question 2", "bracket generation where the degree-4 family loses rank",
                 "not addressed (the paper fixes nu = 2)",
                 f"proved for every nu in [{NU_STAR_SLAB[0]}, {NU_STAR_SLAB[1]}], which holds nu*: step <= "
                 f"{r.step} on the whole torus, {boxes} boxes over a quarter of it, in {r.seconds:.0f} s; "
                 f"{len(centres)} boxes need a degree-5 minor, all within {far:.3f} of (pi, 0)",
                 "the slab certified, with step 5, and some box decided by a degree-5 minor", beyond(ok),
                 "`oddswim certify --nu 1227/1024 --nu-max 1228/1024 --degree 5 --symmetry reflection-and-swap`; "
                 "the quarter's images under alpha -> -alpha and the swap of the joints cover the torus; "
                 "docs/certificate.md")


#: The fraction of the committed proofs' claims the report encloses again (the full check is
#: ``oddswim certify --check-all``, about 20 minutes in the fast arithmetic, hours in the reference).
THEOREM_SAMPLE = 0.002


@claim(cost=8.0)
def bracket_generation_for_every_nu_above_1() -> Claim:
    p = certificates.check_all(sample=THEOREM_SAMPLE, reference=False, progress=False)
    enclosed, claims = sum(x["enclosed"] for x in p.parts), sum(x["claims"] for x in p.parts)
    runs = ", ".join(f"step <= {k} on {s}" for s, k in p.steps)
    # The committed proofs: (1, 1.1] (scaled centroid frame) and [1.1, 10], one interval from 1.
    ok = (p.holds and [(lo, hi, a) for lo, hi, a, _ in p.bounds] == [(1, 10, True)]
          and p.uncovered == ["(10, infinity)"] and len(p.parts) == 2)
    return Claim("Remark rem:detL, open question 2", "bracket generation for every nu > 1 (the whole claim)",
                 "open: the paper proves nu = 2 only, numerically",
                 f"{len(p.parts)} committed range proofs join into nu in {' and '.join(p.covered)}: {runs}; "
                 f"not covered: {' and '.join(p.uncovered)}; a sample of {enclosed} of {claims} claims "
                 f"re-enclosed (fast arithmetic), the tiling and covering of every file in full, in {p.seconds:.0f} s",
                 "every file holds, and their ranges join into (1, 10] with nothing else of nu > 1 covered",
                 beyond(ok),
                 "`oddswim certify --check-all python/oddswim/certificates` checks every claim (the proof; "
                 "a sample is not); nu -> infinity is still open; docs/certificate.md")


@claim(cost=20.0)
def sigma_structure_at_nu_2() -> Claim:
    s = certificates.sigma_structure(2)
    traced = Swimmer(nu=2.0).trace_sigma(grid=256)
    points = np.concatenate([np.asarray(c.points) for c in traced])
    inside = s.may_meet(points)
    ok = s.certified and s.components == len(traced) and s.growth == (2, 3, 4, 5) and bool(inside.all())
    return Claim("Remark rem:detL, open question 2", "the non-equiregular stratum Sigma at nu = 2, proved",
                 "a smooth curve on which the degree-3 family has rank 4 and a degree-4 bracket restores "
                 "rank 5 (numerical, at one point)",
                 f"proved on {s.boxes} boxes over a quarter of the torus ({s.sigma_boxes} meet Sigma) in "
                 f"{s.seconds:.0f} s: {'smooth' if s.smooth else 'smoothness not proved'}, growth "
                 f"{s.growth if s.growth else 'not proved'} at every point of Sigma, "
                 f"{s.components if s.components is not None else 'unproved number of'} components with "
                 f"windings {s.windings}; traced in f64: {len(traced)} closed curves, {int(inside.sum())} of "
                 f"their {len(points)} points in the boxes the proof leaves to Sigma",
                 "smoothness, growth (2, 3, 4, 5) and the component count proved, the count equal to the "
                 "traced curves', every traced point in a box that Sigma may meet", beyond(ok),
                 "`oddswim.certify.sigma_structure(2)`: det L's gradient and minors of each order "
                 "enclosed on every box; components from det L's exact signs at the corners of the "
                 "boxes Sigma crosses; docs/certificate.md")


@claim(cost=0.3)
def step_at_the_reflection_fixed_shapes() -> Claim:
    found = structure.sigma_through_fixed_shapes(nu_min=1.01, nu_max=50.0)
    shapes = {(0, 0): "(0, 0)", (0, 1): "(0, pi)", (1, 0): "(pi, 0)", (1, 1): "(pi, pi)"}
    ok = bool(found) and all(
        x.step == 5 and x.nu_interval[0] < Fraction(x.nu) < x.nu_interval[1] and x.degree4_ratio <= 1e-10
        and x.degree5_ratio > 1e-6 and NU_STAR_SLAB[0] <= x.nu_interval[0] and x.nu_interval[1] <= NU_STAR_SLAB[1]
        for x in found)
    if not found:
        engine = "no crossing of Sigma with the four reflection-fixed shapes for nu in [1.01, 50]"
    else:
        c = found[0]
        where = ", ".join(shapes[x.shape] for x in found)
        engine = (f"{len(found)} crossing(s) of the fixed shapes for nu in [1.01, 50]: at nu* = {c.nu:.12f} (a zero "
                  f"proved between {float(c.nu_interval[0]):.10f} and {float(c.nu_interval[1]):.10f} by enclosures) "
                  f"Sigma passes through {where}; there the degree-4 family has rank 4 (s5/s1 = {c.degree4_ratio:.1e}) "
                  f"and the degree-5 brackets give rank 5 (s5/s1 = {c.degree5_ratio:.1e}): step 5")
    return Claim("Remark rem:detL, open question 2", "step <= 4 at every shape (beyond nu = 2)",
                 "not addressed (the paper fixes nu = 2)", engine,
                 "each crossing proved by enclosures, inside the slab the previous row certifies; degree-4 s5/s1 <= "
                 "1e-10 and degree-5 s5/s1 > 1e-6", beyond(ok),
                 "the reflection alpha -> -alpha fixes (0, pi) and (pi, 0); there odd brackets lie in x = 0 and even "
                 "ones on the x axis, so det L = 0 leaves degree 4 one rank short; hence a degree-4 certificate of "
                 "[1.1, 10] must leave out a neighbourhood of nu*, which the previous row certifies at degree 5; "
                 "the sampling of nu (2000 values) sees no crossing closer than its step; docs/structure-and-cost.md")
