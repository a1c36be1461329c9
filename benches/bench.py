"""Python benchmarks with their baselines measured in the same run.

    python3 benches/bench.py [--quick] [--markdown FILE]

Baselines: a vectorised NumPy central-difference implementation and an mpmath one at 50 digits
(benches/baselines/). Accuracy is stated against double-double det L and exact values.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import platform
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import baselines  # noqa: E402
import oddswim  # noqa: E402

SIGMA_A = 1.053464935557326


def best_of(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}"


def bench_det_l_grid(rows, quick):
    from baselines import numpy_grid

    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    n = 256 if quick else 1024
    a = -np.pi + 2 * np.pi * np.arange(n) / n
    t_eng, _ = best_of(lambda: s.det_l_grid(a, a))
    per_eng = t_eng / n**2
    # The honest baseline: vectorised over the whole grid (see benches/baselines/numpy_grid.py).
    m = 64 if quick else 256
    b = -np.pi + 2 * np.pi * np.arange(m) / m
    t_np, ref = best_of(lambda: numpy_grid.det_l_grid(2.0, 1.0, 0.6, b, b), repeat=1)
    am, ap = np.meshgrid(b, b, indexing="ij")
    dd = np.array([sum(s.det_l_dd([x, y])) for x, y in zip(am.ravel(), ap.ravel())]).reshape(am.shape)
    eng = s.det_l_grid(b, b)

    def rel(x, floor):
        mask = np.abs(dd) >= floor * np.abs(dd).max()
        return np.max(np.abs(x - dd)[mask] / np.abs(dd)[mask])

    per_np = t_np / m**2
    rows.append((f"det_l_grid {n}x{n}", f"{t_eng:.3f} s ({per_eng * 1e9:.0f} ns/point)",
                 f"NumPy, grid-vectorised, 3x3 stencil + product rule, {m}x{m}: {t_np:.2f} s "
                 f"({per_np * 1e6:.1f} us/point)", f"{per_np / per_eng:.0f}x",
                 f"max rel. vs double-double where |det L| >= 1e-6 max: engine {rel(eng, 1e-6):.1e}, NumPy "
                 f"{rel(ref, 1e-6):.1e}; where >= 1e-2 max: NumPy {rel(ref, 1e-2):.1e}"))
    # The engine's own generic path (the kernel's reference), on the same grid.
    t_gen, _ = best_of(lambda: s.det_l_grid(a, a, reference=True), repeat=2)
    rows.append((f"det_l_grid {n}x{n}, generic code (reference=True)", f"{t_gen:.3f} s "
                 f"({t_gen / n**2 * 1e9:.0f} ns/point)", "-", f"kernel {t_gen / t_eng:.1f}x faster",
                 f"max rel. vs double-double where |det L| >= 1e-6 max: "
                 f"{rel(s.det_l_grid(b, b, reference=True), 1e-6):.1e}"))
    # The slow reference (nested differences in all three variables, order 6), labelled as such.
    k = 16 if quick else 32
    c = -np.pi + 2 * np.pi * np.arange(k) / k
    cm, cp = np.meshgrid(c, c)
    t_slow, _ = best_of(lambda: baselines.det_l_numpy(2.0, 1.0, 0.6, cm, cp, h=2e-3, order=6), repeat=1)
    rows.append((f"det_l_grid {n}x{n} (slow reference baseline)", f"{per_eng * 1e9:.0f} ns/point",
                 f"NumPy nested FD in (theta, alpha), order 6, {k}x{k}: {t_slow / k**2 * 1e6:.0f} us/point "
                 "(not a fair baseline: ~20x the solves per point)", f"{t_slow / k**2 / per_eng:.0f}x", "-"))


def bench_singular_values(rows, quick):
    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    alpha = np.array([SIGMA_A, -SIGMA_A])
    reps = 2000
    t0 = time.perf_counter()
    for _ in range(reps):
        sv = s.singular_values(alpha, 4)
    t_eng = (time.perf_counter() - t0) / reps
    shapes = np.random.default_rng(0).uniform(-np.pi, np.pi, (10000, 2))
    t_many, _ = best_of(lambda: s.singular_values(shapes, 4), repeat=3)
    t_many /= len(shapes)
    dps = 25 if quick else 50
    t_mp, sv_mp = best_of(lambda: baselines.singular_values_mpmath(2.0, 1.0, 0.6, SIGMA_A, -SIGMA_A, dps=dps), repeat=1)
    rel = np.max(np.abs(sv - np.array(sv_mp)) / np.array(sv_mp))
    rows.append(("degree-4 singular values at the Sigma point", f"{t_eng * 1e6:.1f} us (incl. Python call); "
                 f"{t_many * 1e6:.1f} us per shape in one call on 10000 shapes",
                 f"mpmath {dps} digits, nested central differences: {t_mp:.1f} s", f"{t_mp / t_eng:.0f}x",
                 f"agree to {rel:.1e} relative"))
    # The vectorised NumPy baseline on a batch of shapes, against the engine's batch call.
    few = shapes[: 5 if quick else 20]
    t_np, sv_np = best_of(lambda: baselines.singular_values_numpy(2.0, 1.0, 0.6, few[:, 0], few[:, 1]), repeat=1)
    t_np /= len(few)
    ref = s.singular_values(few, 4)
    err = np.max(np.abs(sv_np - ref) / ref[:, :1])
    rows.append(("degree-4 singular values, many shapes", f"{t_many * 1e6:.1f} us per shape (one call, 10000 shapes)",
                 f"NumPy nested 2nd-order central differences + batched SVD, vectorised over {len(few)} shapes: "
                 f"{t_np * 1e3:.0f} ms per shape", f"{t_np / t_many:.0f}x",
                 f"NumPy {err:.1e} of s1 (engine: 1e-13 of each column against double-double, tests)"))


def bench_trace_sigma(rows, quick):
    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    grid = 256 if quick else 512
    t, curves = best_of(lambda: s.trace_sigma(grid=grid))
    worst = max(float(np.max(np.abs(c.det_l) / c.grad_norm)) for c in curves)
    rows.append((f"trace_sigma grid {grid} with certificate", f"{t:.3f} s for {curves.n_points} points "
                 f"({t / curves.n_points * 1e6:.0f} us/point)", "-", "-",
                 f"max |det L|/|grad det L| = {worst:.1e}; min s5/s1 (deg 4) = {curves.min_rel_sv4:.2e}"))


def bench_steady_cycle(rows, quick):
    recip, phase = oddswim.Gait.reciprocal(0.3, 4.0), oddswim.Gait.phase_shifted(0.3, 4.0)
    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    t_spec, c = best_of(lambda: s.steady_cycle(recip), repeat=20)
    t_dopri, cd = best_of(lambda: s.steady_cycle(recip, method="dopri"), repeat=5)
    t_rk4, c4 = best_of(lambda: s.steady_cycle(recip, method="rk4", steps=2000), repeat=5)
    ref = s.steady_cycle(recip, method="dopri", rtol=1e-13, atol=1e-15)
    h = recip.harmonics[0]
    u = lambda t: h[:, 0] * np.cos(4.0 * t) + h[:, 1] * np.sin(4.0 * t)  # noqa: E731
    t_sp, (dx, _, area) = best_of(lambda: baselines.steady_cycle_scipy(2.0, 1.0, 0.6, u, recip.period), repeat=1)
    rel = max(abs(c.displacement / dx - 1), abs(c.area / area - 1))
    to_ref = max(abs(c.displacement / ref.displacement - 1), abs(c.area / ref.area - 1))
    rows.append(("steady_cycle, Table 1 row chi = 0.6", f"Fourier collocation: {t_spec * 1e3:.2f} ms; DOPRI5 rtol 1e-12: "
                 f"{t_dopri * 1e3:.1f} ms; RK4 2000/period: {t_rk4 * 1e3:.1f} ms",
                 f"scipy solve_ivp DOP853 rtol 1e-12, NumPy RHS, 11 periods: {t_sp:.2f} s",
                 f"{t_sp / t_spec:.0f}x (collocation), {t_sp / t_dopri:.0f}x (DOPRI5)",
                 f"collocation vs DOPRI5 rtol 1e-13: {to_ref:.1e}; vs scipy: {rel:.1e} relative (|dx|, area); "
                 f"RK4 vs DOPRI5 {abs(c4.displacement / cd.displacement - 1):.0e}"))
    table = [(0.0, phase), (0.0, recip), (0.3, recip), (0.6, recip), (1.0, recip)]
    t_all, _ = best_of(lambda: [oddswim.Swimmer(2.0, 1.0, chi).steady_cycle(g) for chi, g in table], repeat=3)
    t_all_d, _ = best_of(lambda: [oddswim.Swimmer(2.0, 1.0, chi).steady_cycle(g, method="dopri") for chi, g in table],
                         repeat=3)
    rows.append(("every row of Table 1 (5 steady cycles)", f"collocation {t_all * 1e3:.1f} ms; DOPRI5 "
                 f"{t_all_d * 1e3:.0f} ms", "-", "-", "collocation resolved to 1e-13; DOPRI5 rtol 1e-12"))


def bench_cost(rows, quick):
    from oddswim import _core, cost

    chis = [0.3, 0.6, 1.0]
    t_eng, ratios = best_of(lambda: cost.table2(2.0, 1.0, 4.0, chis), repeat=3)
    # Baseline: the same mu(chi) from central differences of the f64 one-period map (what a user
    # without jets would do): 1 + 2n + 2n(n-1) one-period simulations per chi, n = 8.
    method = ("dopri", 0, 1e-12, 1e-12)

    def fd_mu(chi):
        s = oddswim.Swimmer(2.0, 1.0, chi)
        n, h = 8, 1e-3
        f = lambda c: _core.one_period(s._core, oddswim.Gait.fourier(4.0, c.reshape(2, 2, 2))._args(),  # noqa: E731
                                       np.zeros(2), method)
        e = np.eye(n) * h
        f0 = f(np.zeros(n))
        fp = [f(e[i]) for i in range(n)]
        fm = [f(-e[i]) for i in range(n)]
        b = np.array([(fp[i] - fm[i])[3:5] / (2 * h) for i in range(n)]).T
        q = np.zeros((n, n))
        for i in range(n):
            q[i, i] = (fp[i][0] - 2 * f0[0] + fm[i][0]) / (2 * h * h)
            for j in range(i):
                q[i, j] = q[j, i] = (f(e[i] + e[j])[0] - f(e[i] - e[j])[0] - f(-e[i] + e[j])[0]
                                     + f(-e[i] - e[j])[0]) / (8 * h * h)
        _, sv, vt = np.linalg.svd(b)
        z = vt[2:].T
        return np.linalg.eigvalsh(z.T @ q @ z)[-1]

    t_fd, mus = best_of(lambda: [fd_mu(c) for c in [0.0] + chis], repeat=1)
    fd_ratios = mus[0] / np.array(mus[1:])
    rows.append(("cost.table2, 4 chi (0, 0.3, 0.6, 1), two harmonics", f"{t_eng * 1e3:.0f} ms (jets through DOPRI5, "
                 f"{os.cpu_count()} threads)", f"central differences of the f64 one-period map: {t_fd:.2f} s",
                 f"{t_fd / t_eng:.0f}x", f"ratios agree to {np.max(np.abs(ratios / fd_ratios - 1)):.1e}"))
    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    t3, _ = best_of(lambda: cost.small_amplitude(s, 4.0, steady=True, order=3), repeat=2)
    t2, _ = best_of(lambda: cost.small_amplitude(s, 4.0), repeat=3)
    rows.append(("cost.small_amplitude, two harmonics", f"order 2: {t2 * 1e3:.0f} ms; order 3 (steady): {t3:.2f} s",
                 "-", "-", "order 3 carries 286 coefficients per state component"))


def bench_optimal(rows, quick):
    from scipy.optimize import minimize

    from oddswim import optimal

    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    energy = 0.0707
    t_eng, st = best_of(lambda: optimal.stroke(s, 4.0, 2, "x", energy), repeat=2)
    # Baseline: the same SLSQP from the same start, with gradients by scipy's finite differences
    # of the plain steady cycle (9 steady cycles per gradient).
    period = 2 * np.pi / 4.0
    r2 = 4 * energy / period
    start = optimal._starts(s, 4.0, 2, "x", np.sqrt(r2), 1, 0)[0][1]

    def f(c):
        return -s.steady_cycle(oddswim.Gait.fourier(4.0, c.reshape(2, 2, 2)), rtol=1e-10, atol=1e-11).dx

    def fd_run():
        return minimize(f, start, method="SLSQP", options={"maxiter": 200, "ftol": 1e-14},
                        constraints=[{"type": "eq", "fun": lambda c: c @ c - r2, "jac": lambda c: 2 * c}])

    t_fd, res = best_of(fd_run, repeat=1)
    one = sum(r["iterations"] for r in st.runs[:1])
    rows.append(("optimal.stroke, 2 harmonics, chi = 0.6, J = 0.0707", f"{t_eng:.2f} s for {len(st.runs)} starts "
                 f"(exact gradients; first start {one} iterations)",
                 f"SLSQP with finite-difference gradients, one start: {t_fd:.2f} s ({res.nit} iterations, "
                 f"success {res.success})", f"{t_fd / (t_eng / len(st.runs)):.1f}x per start",
                 f"dx {st.value:.10f} vs {-res.fun:.10f}"))


def bench_steer(rows, quick):
    from scipy.optimize import BFGS, NonlinearConstraint, minimize

    from oddswim import optimal
    from oddswim import steer as st

    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    qt = np.array([0.02, 0, 0, 0, 0])
    for nodes in (10, 40):
        t_eng, r = best_of(lambda: optimal.steer(s, np.zeros(5), qt, 2.0, nodes=nodes), repeat=2)
        it = r.runs[0]["iterations"]
        if nodes == 40:
            rows.append((f"optimal.steer, x by 0.02 in T = 2, {nodes} nodes, one start",
                         f"{t_eng:.2f} s ({it} iterations over 3 grids, incl. the Pontryagin check)", "-", "-",
                         f"re-simulated miss {r.target_miss:.1e}; PMP refined miss {r.pmp['refined_miss']:.1e}"))
            continue
        # Baseline: the same multiple-shooting NLP from the same start, with trust-constr's
        # finite-difference Jacobian and a BFGS Hessian (one grid, no Pontryagin check).
        nlp = st._Shooting(s, np.zeros(5), qt, 2.0, nodes, np.eye(2))
        t = np.linspace(0, 2.0, nodes)
        Q0, U0 = st._start(s, np.zeros(5), st._loops(2.0, 1.0, 2), 2.0, t)

        def fd_run():
            con = NonlinearConstraint(nlp.constraints, 0.0, 0.0, jac="2-point", hess=BFGS())
            return minimize(nlp.objective, np.r_[Q0.ravel(), U0.ravel()], jac=True, hess=lambda z: nlp.H,
                            method="trust-constr", constraints=[con],
                            options={"maxiter": 300, "gtol": 1e-10, "xtol": 1e-14, "initial_tr_radius": 0.1})

        t_fd, res = best_of(fd_run, repeat=1)
        rows.append((f"optimal.steer, x by 0.02 in T = 2, {nodes} nodes, one start",
                     f"{t_eng:.2f} s ({it} iterations over 3 grids, incl. the Pontryagin check)",
                     f"same NLP, finite-difference Jacobian + BFGS: {t_fd:.2f} s ({res.nit} iterations, "
                     f"status {res.status})", f"{t_fd / t_eng:.1f}x", f"cost {r.cost:.10f} vs {res.fun:.10f}"))


def bench_certify(rows, quick):
    import tempfile

    from oddswim import certify

    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "nu2.json"
        t = time.perf_counter()
        c = certify.certify(2, 1, out=str(path), progress=False)
        t_search = time.perf_counter() - t
        t = time.perf_counter()
        v = certify.check(path)
        t_check = time.perf_counter() - t
    counts = np.bincount(c.verdicts(), minlength=4)
    rows.append(("certify nu = 2, k = 1: bracket generation on the whole torus",
                 f"search {t_search:.1f} s for {c.n_boxes} boxes ({1e3 * t_search / c.n_boxes:.1f} ms/box on 2 threads; "
                 f"{counts[0] + counts[1]} by det L, {counts[2]} by a degree-4 minor, deepest level {c.deepest_level}); "
                 f"check {t_check:.1f} s", "plain interval evaluation: no box wider than 1e-5 decided (see docs/certificate.md)",
                 "-", f"certified {c.certified}, area {c.certified_area}; re-verified {v.certified}"))


def bench_connection(rows, quick):
    from baselines import numpy_connection

    from oddswim import connection

    s = oddswim.Swimmer(2.0, 1.0, 0.6)
    n = 128 if quick else 512
    a = -np.pi + 2 * np.pi * np.arange(n) / n
    t_eng, maps = best_of(lambda: connection.connection_maps(s, a, a))
    t_np, ref = best_of(lambda: numpy_connection.curvature_grid(2.0, a, a), repeat=1)
    # Accuracy against fourth-order differences at h = 1e-3 of the engine's own A (independent of D).
    b = a[:: n // 16]
    grid = np.stack(np.meshgrid(b, b), axis=-1)
    h = 1e-3
    fd = []
    for j, col in ((0, 1), (1, 0)):
        e = np.zeros(2)
        e[j] = h
        v = [connection.local_connection(s, grid + k * e)[..., col] for k in (2, 1, -1, -2)]
        fd.append((-v[0] + 8 * v[1] - 8 * v[2] + v[3]) / (12 * h))
    A = connection.local_connection(s, grid)
    (x1, y1, w1), (x2, y2, w2) = np.moveaxis(A[..., 0], -1, 0), np.moveaxis(A[..., 1], -1, 0)
    d4 = fd[0] - fd[1] + np.stack([-w1 * y2 + w2 * y1, w1 * x2 - w2 * x1, 0 * x1], axis=-1)
    eng = maps.curvature[:: n // 16, :: n // 16]
    rows.append((f"curvature maps x, y, theta {n}x{n}", f"{t_eng:.3f} s ({t_eng / n**2 * 1e9:.0f} ns/point)",
                 f"NumPy, grid-vectorised, batched solves + central differences: {t_np:.2f} s",
                 f"{t_np / t_eng:.0f}x",
                 f"max abs. vs 4th-order differences of A: engine {np.abs(eng - d4).max():.1e}; NumPy vs engine "
                 f"{np.abs(ref - maps.curvature).max():.1e}"))


def bench_cartan(rows, quick):
    from baselines import scipy_cartan

    from oddswim import synthesis

    rng = np.random.default_rng(22)
    n, n_base = (100, 5) if quick else (1000, 20)
    cov = np.column_stack([rng.uniform(-np.pi, np.pi, n), rng.normal(0, 1.5, n), rng.exponential(1.0, n),
                           rng.uniform(-np.pi, np.pi, n)])
    t_eng, r = best_of(lambda: synthesis.cartan_times(cov, progress=False))
    t0 = time.perf_counter()
    base = np.array([scipy_cartan.times(c, h) for c, h in zip(cov[:n_base], r.horizon[:n_base])])
    t_base = (time.perf_counter() - t0) / n_base * n
    eng = np.column_stack([r.maxwell_z, r.maxwell_v, r.conjugate])[:n_base]
    both = np.isfinite(eng) & np.isfinite(base)
    agree = bool(np.array_equal(np.isfinite(eng), np.isfinite(base)))
    rel = float(np.max(np.abs(eng[both] - base[both]) / eng[both]))
    rows.append((f"Cartan Maxwell (z, V) and conjugate times, {n} covectors",
                 f"{t_eng:.2f} s ({t_eng / n * 1e3:.1f} ms/geodesic)",
                 f"scipy DOP853 with events, reflected geodesics, finite-difference Jacobian + brentq, one "
                 f"geodesic at a time ({n_base} timed, scaled to {n}): {t_base:.0f} s",
                 f"{t_base / t_eng:.0f}x",
                 f"same times found: {'yes' if agree else 'no'}; max rel. difference {rel:.1e}"))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smaller sizes, for a smoke run")
    ap.add_argument("--markdown", help="write the table to this file")
    ap.add_argument("--only", nargs="*", help="run only these benchmarks (det_l_grid, singular_values, "
                    "trace_sigma, steady_cycle, cost, optimal, steer, certify, connection, cartan)")
    args = ap.parse_args()
    rows = []
    benches = (bench_det_l_grid, bench_singular_values, bench_trace_sigma, bench_steady_cycle, bench_cost,
               bench_optimal, bench_steer, bench_certify, bench_connection, bench_cartan)
    for fn in benches:
        if args.only and fn.__name__.removeprefix("bench_") not in args.only:
            continue
        before = len(rows)
        fn(rows, args.quick)
        for row in rows[before:]:
            print(" | ".join(row), flush=True)
    table = ["| benchmark | oddswim | baseline | ratio | accuracy |", "|---|---|---|---|---|"]
    table += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
    text = f"Machine: {machine()}\n\n" + "\n".join(table) + "\n"
    print(text)
    if args.markdown:
        pathlib.Path(args.markdown).write_text(text)


if __name__ == "__main__":
    main()


def amplitude(P, eps):
    """eps / rho(P) for the rows P (n, 5) of nilpotent covectors, as the core's jacobi::amplitude:
    the amplitude that chooses the arithmetic of the full model's extremals."""
    s = np.hypot(P[:, 0], P[:, 1])
    rho = np.maximum.reduce([np.abs(P[:, 2]) / s, np.sqrt(np.abs(P[:, 3]) / s), np.sqrt(np.abs(P[:, 4]) / s)])
    return eps / rho
