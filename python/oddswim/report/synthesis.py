"""The paper's first open question, the optimal synthesis, from its anchor: the sub-Riemannian
problem on the Cartan group, whose cut time is known (Sachkov; Ardentov and Hakavuori)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import ellipj

from .. import structure, synthesis
from . import Claim, beyond, claim

#: The oscillating pendulums of the row: moduli k, each at three phases, alpha = 1.3.
MODULI = (0.2, 0.45, 0.7, 0.9)
PHASES = (-1.1, 0.3, 2.0)
ALPHA = 1.3


#: The weights of the dilations on (x, y, z, v, w).
WEIGHTS = np.array(structure.WEIGHTS)

#: Covectors whose conjugate time the finite-difference determinant locates: two oscillations
#: (C1) and two rotations (C2).
FD_COVECTORS = ((0.3, 0.7, 1.0, 0.4), (-1.0, 0.2, 2.0, 1.0), (1.0, 3.0, 1.0, 0.0), (0.5, -2.5, 0.7, 2.0))


def _hamiltonian(_t, y):
    """H = (h1^2 + h2^2) / 2 on (q, p) in R^10 with the canonical fields: no pendulum in it."""
    x, yy, _, _, _, px, py, pz, pv, pw = y
    r2 = x * x + yy * yy
    h1 = px - 0.5 * yy * pz - 0.5 * r2 * pw
    h2 = py + 0.5 * x * pz + 0.5 * r2 * pv
    dx = h1 * (-x * pw) + h2 * (0.5 * pz + x * pv)
    dy = h1 * (-0.5 * pz - yy * pw) + h2 * (yy * pv)
    return [h1, h2, 0.5 * (x * h2 - yy * h1), 0.5 * r2 * h2, -0.5 * r2 * h1, -dx, -dy, 0.0, 0.0, 0.0]


def _ends(p, times) -> np.ndarray:
    """(q, p) at the times, from q = 0 with p = (cos theta0, sin theta0, c0, h4, h5), by DOP853."""
    theta0, c0, h4, h5 = p
    sol = solve_ivp(_hamiltonian, (0.0, times[-1]), [0.0] * 5 + [math.cos(theta0), math.sin(theta0), c0, h4, h5],
                    method="DOP853", rtol=1e-13, atol=1e-15, t_eval=times)
    if not sol.success:
        raise RuntimeError(f"DOP853 failed: {sol.message}")
    return sol.y


def _fd_determinant(cov, times, h: float = 1e-5) -> np.ndarray:
    """The endpoint map's Jacobian in (theta0, c0, h4, h5) by central differences, beside the
    velocity; rows scaled by t^-WEIGHTS, columns to unit length; its determinant at the times."""
    theta0, c0, alpha, beta = cov
    p = np.array([theta0, c0, alpha * math.sin(beta), -alpha * math.cos(beta)])
    steps = np.eye(4) * h
    cols = [(_ends(p + e, times)[:5] - _ends(p - e, times)[:5]) / (2 * h) for e in steps]
    base = _ends(p, times)
    out = []
    for i, t in enumerate(times):
        m = np.column_stack([c[:, i] for c in cols] + [_hamiltonian(0.0, base[:, i])[:5]]) / t ** WEIGHTS[:, None]
        out.append(np.linalg.det(m / np.linalg.norm(m, axis=0)))
    return np.array(out)


def _fd_conjugate_time(cov, guess: float, width: float = 1e-6) -> float:
    """The zero of the finite-difference determinant by one secant step on guess (1 -+ width);
    NaN if it does not change sign there."""
    lo, hi = guess * (1 - width), guess * (1 + width)
    a, b = _fd_determinant(cov, [lo, hi])
    return lo + (hi - lo) * a / (a - b) if a * b < 0 else math.nan


def _oscillation(k: float, phase: float) -> tuple:
    sn, cn, _, _ = ellipj(phase, k * k)
    return (2 * np.arcsin(k * sn), 2 * k * np.sqrt(ALPHA) * cn, ALPHA, 0.0)


@claim(cost=1.0)
def cartan_maxwell_time_of_z() -> Claim:
    cov = [_oscillation(k, u) for k in MODULI for u in PHASES]
    r = synthesis.cartan_times(cov, progress=False)
    closed = np.repeat([synthesis.sachkov_maxwell_time_z(k, ALPHA) for k in MODULI], len(PHASES))
    worst = float(np.max(np.abs(r.maxwell_z - closed) / closed))
    return Claim("open question 1 (the optimal synthesis): its anchor", "the Cartan group's first Maxwell time of z",
                 "not addressed (the paper asks for the synthesis; the Cartan cut time is its nilpotent anchor)",
                 f"at k = {', '.join(map(str, MODULI))} (three phases each, alpha = {ALPHA}): the first zero of z "
                 f"along the integrated geodesic that two distinct geodesics share, against Sachkov's closed form "
                 f"2 p / sqrt(alpha), f_z(p) = 0: largest relative difference {worst:.1e}",
                 "relative difference below 1e-8 at every k and phase", beyond(worst < 1e-8),
                 "oddswim.synthesis.cartan_times and sachkov_maxwell_time_z; each Maxwell point is tested by "
                 "integrating the reflected geodesic; docs/synthesis.md")


@claim(cost=0.5)
def cartan_exponential_in_closed_form() -> Claim:
    rng = np.random.default_rng(22)
    n, checked = 20000, 24
    cov = np.column_stack([rng.uniform(-np.pi, np.pi, n), rng.normal(0, 1.5, n), rng.exponential(1.0, n),
                           rng.uniform(-np.pi, np.pi, n)])
    t = rng.uniform(0.5, 5.0, n)
    q, closed = synthesis.cartan_exponential(cov[:, 0], cov[:, 1], cov[:, 2], cov[:, 3], t, with_method=True)
    share = float(np.mean(closed))
    # The first `checked` geodesics that the closed form gave, against DOP853 on (q, p) in R^10.
    idx = np.flatnonzero(closed)[:checked]
    gaps = []
    for i in idx:
        theta0, c0, alpha, beta = cov[i]
        end = _ends((theta0, c0, alpha * math.sin(beta), -alpha * math.cos(beta)), [t[i]])[:5, -1]
        gaps.append(np.max(np.abs(q[i, 2:] - end) / t[i] ** WEIGHTS))
    worst = float(np.max(gaps))
    return Claim("open question 1 (the optimal synthesis): its anchor",
                 "the Cartan group's exponential map in closed form (Jacobi's elliptic functions)",
                 "not addressed (the synthesis needs the exponential map; Sachkov gives it in elliptic functions)",
                 f"{n} random covectors at t in (0.5, 5): {share * 100:.1f} % in closed form (the rest, short "
                 f"phases or within 1e-6 of the separatrix, integrated); {len(idx)} closed-form end points "
                 f"against scipy's DOP853 on the full Hamiltonian system: largest gap {worst:.1e} in the "
                 f"dilation-invariant norm max |dq_i| / t^(w_i)",
                 "gap below 1e-10 at every point checked, and at least 90 % in closed form",
                 beyond(worst < 1e-10 and share >= 0.9),
                 "oddswim.synthesis.cartan_exponential; the derivation and the fallback rule are in "
                 "docs/synthesis.md; BENCHMARKS.md times 10^6 geodesics")


@claim(cost=4.0)
def cartan_conjugate_time_after_the_cut_time() -> Claim:
    rng = np.random.default_rng(22)
    n = 300
    cov = np.column_stack([rng.uniform(-np.pi, np.pi, n), rng.normal(0, 1.5, n), rng.exponential(1.0, n),
                           rng.uniform(-np.pi, np.pi, n)])
    r = synthesis.cartan_times(cov, progress=False)
    found = bool(np.all(np.isfinite(r.cut)) and np.all(np.isfinite(r.conjugate)))
    ratio = float(np.min(r.conjugate / r.cut)) if found else math.nan
    by_v = int(np.sum(r.maxwell_v < r.maxwell_z))
    engine = synthesis.cartan_times(FD_COVECTORS, progress=False).conjugate
    fd = np.array([_fd_conjugate_time(c, t) for c, t in zip(FD_COVECTORS, engine)])
    located = bool(np.all(np.isfinite(fd)))
    worst = float(np.max(np.abs(engine - fd) / fd)) if located else math.nan
    return Claim("open question 1 (the optimal synthesis): its anchor",
                 "on the Cartan group the first conjugate time is never below the first Maxwell time",
                 "not addressed (Sachkov, J. Dyn. Control Syst. 2021, proves it)",
                 f"{n} random covectors: every one has a Maxwell and a conjugate time within its horizon "
                 f"({'yes' if found else 'no'}); smallest t_conj / t_cut = {ratio:.10f}; the cut comes from V "
                 f"on {by_v} and from z on {n - by_v}. On two oscillations and two rotations the conjugate time "
                 f"is the zero of a finite-difference determinant (scipy's DOP853 on the full Hamiltonian "
                 f"system): located {'yes' if located else 'no'}, largest relative difference {worst:.1e}",
                 "every time found, t_conj >= t_cut (1 - 1e-8), and the finite-difference zero within 1e-8",
                 beyond(found and ratio >= 1 - 1e-8 and located and worst < 1e-8),
                 "the engine's conjugate time is the first sign change of the endpoint map's Jacobian (Jacobi "
                 "fields as jets); the cut time is the first Maxwell time, by Ardentov and Hakavuori's theorem")


def _value(poly, point) -> Fraction:
    return sum((c * math.prod((v ** a for v, a in zip(point, e)), start=Fraction(1)) for e, c in poly.items()),
               start=Fraction(0))


def _derivative(poly, m: int):
    return {tuple(a - (i == m) for i, a in enumerate(e)): c * e[m] for e, c in poly.items() if e[m] > 0}


def _pushforward_residual(psi, nilpotent, points) -> Fraction:
    """max |Psi_* B - X| over the five free brackets B and the rational points, exactly: the image
    of [f1hat, f2hat] must be X3 = d_z + x d_v + y d_w, and so on."""
    grads = [[_derivative(c, m) for m in range(5)] for c in psi.components]
    worst = Fraction(0)
    for point in points:
        frame = synthesis.bridge._cartan_frame(*(_value(c, point) for c in psi.components[:2]))
        for word, target in [((1,), 0), ((2,), 1), ((1, 2), 2), ((1, 1, 2), 3), ((2, 1, 2), 4)]:
            field = [_value(nilpotent.brackets[word][m], point) for m in range(1, 6)]
            for j in range(5):
                pushed = sum((_value(grads[j][m], point) * field[m] for m in range(5)), start=Fraction(0))
                worst = max(worst, abs(pushed - frame[target][j]))
    return worst


@claim(cost=6.0)
def cartan_isomorphism_of_the_nilpotent_model() -> Claim:
    params = (2, 1, "3/5")
    psi = synthesis.cartan_isomorphism(*params)
    rng = np.random.default_rng(5)
    points = [tuple(Fraction(int(v), 7) for v in rng.integers(-9, 10, 5)) for _ in range(4)]
    residual = _pushforward_residual(psi, structure.nilpotent(*params), points)
    t = np.linspace(0.0, 6.0, 13)
    worst = 0.0
    for p in rng.normal(size=(6, 5)):
        cov, s = psi.covector(p)
        q = synthesis.cartan_geodesic(*cov, s * t)[:, 2:]
        got = psi(synthesis.nilpotent_geodesic(*params, p, t))
        worst = max(worst, float(np.max(np.abs(got - q) / np.maximum(1.0, np.abs(q)))))
    z = ", ".join(f"{c} {''.join(f'y{i + 1}' * a for i, a in enumerate(e))}" for e, c in
                  sorted(psi.components[2].items()))
    return Claim("open question 1 (the optimal synthesis): the bridge to the swimmer",
                 "the nilpotent model at q_e is the Cartan group, through an exact graded isomorphism",
                 "Theorem thm:nilpotent identifies the model with the Cartan group, coordinate-free (by the growth "
                 "vector); no explicit isomorphism",
                 f"at (nu, k, k_o) = (2, 1, 3/5): Psi = identity plus terms of equal weight (z: {z}); "
                 f"|Psi_* B - X| over the five free brackets at four rational points = {residual} (exact); "
                 f"six normal geodesics of the model (scipy's DOP853) against the engine's Cartan geodesics "
                 f"through Psi: largest relative difference {worst:.1e}",
                 "residual exactly 0, geodesics within 1e-10", beyond(residual == 0 and worst < 1e-10),
                 "oddswim.synthesis.cartan_isomorphism (solved weight by weight over the rationals, sympy); "
                 "chi enters as a metric scale, chi_frame_change; docs/synthesis.md")


@claim(cost=30.0)
def full_model_conjugate_time_tends_to_the_cartan_value() -> Claim:
    params, P, small = (2, 1, "3/5"), [0.6, 0.8, 0.5, 0.3, -0.2], [4e-4, 2e-4, 1e-4]
    d = synthesis.deformation(*params, P, [0.02] + small, fit_below=1e-3)
    dev = d.deviation
    shrinks = bool(abs(dev[3]) < abs(dev[2]) < abs(dev[1]))
    # the two-term expansion fitted on the three small amplitudes must reproduce them
    model = d.first_order * d.epsilons[1:] + d.second_order * d.epsilons[1:] ** 2
    residual = float(np.max(np.abs(model - dev[1:]) / np.abs(dev[1:])))
    return Claim("open question 1 (the optimal synthesis): the full model, with the drift",
                 "the full model's first conjugate time, in the dilation's scaling, tends to the Cartan value "
                 "as the amplitude vanishes, and deforms away from it at finite amplitude",
                 "asks for the finite-amplitude deformation in chi of the normal geodesics; no conjugate time given",
                 f"at (nu, k, k_o) = (2, 1, 3/5), W = I, one covector P: Cartan value {d.cartan:.6f} (through the "
                 f"isomorphism); t_conj / eps = {d.scaled[1]:.7f}, {d.scaled[2]:.7f}, {d.scaled[3]:.7f} at eps = "
                 f"4e-4, 2e-4, 1e-4, and {d.scaled[0]:.4f} ({dev[0]:+.1%}) at eps = 0.02; deviation = "
                 f"{d.first_order:.4f} eps + {d.second_order:.0f} eps^2 (fit residual {residual:.1e}): of first "
                 f"order, from odd elasticity (at chi = 0 the eps term vanishes)",
                 "the deviation shrinks with eps, is below 5e-4 at eps = 1e-4, and the two-term fit reproduces "
                 "the three small amplitudes within 1e-2 with a first-order coefficient above 1",
                 beyond(shrinks and abs(dev[3]) < 5e-4 and residual < 1e-2 and d.first_order > 1),
                 "oddswim.synthesis.deformation: the extremal with its variational equation in the dilated "
                 "variables, right-hand side in double-double below the amplitude 0.01 (here at the three small "
                 "eps) and in f64 above it (eps = 0.02); docs/synthesis.md")
