"""The Cartan exponential map in closed form (issue 22's first speed target: 10^6 geodesics in
<= 1 s on 2 cores), against the same closed form vectorised with NumPy and scipy.special, and
its accuracy against the same formulas at 30 digits with mpmath.

Covectors: theta0, beta uniform on (-pi, pi), c0 uniform on (-2, 2), alpha uniform on (0, 1),
t uniform on (0.5, 5) (seed 0). Both are run in the same process; the best of 3 runs is kept.

    python3 benches/cartan_exponential.py [--n 1000000] [--mp 200]
"""

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from baselines.closed_cartan import exponential_mpmath, exponential_numpy  # noqa: E402
from bench import best_of  # noqa: E402
from oddswim.synthesis import cartan_exponential  # noqa: E402

WEIGHTS = np.array([0, 0, 1, 1, 2, 3, 3])


def sample(n, seed=0):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, n), rng.uniform(0, 1, n),
            rng.uniform(-np.pi, np.pi, n), rng.uniform(0.5, 5, n))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--mp", type=int, default=200)
    a = ap.parse_args()
    args = sample(a.n)
    t_engine, (q, closed) = best_of(lambda: cartan_exponential(*args, with_method=True))
    t_numpy, q_np = best_of(lambda: exponential_numpy(*args))
    print(f"{a.n} geodesics: engine {t_engine:.3f} s ({closed.mean() * 100:.2f} % in closed form), "
          f"NumPy/scipy {t_numpy:.3f} s: {t_numpy / t_engine:.1f}x")
    t = args[4][:, None]
    scale = t ** WEIGHTS
    print(f"engine vs NumPy/scipy, dilation-weighted: max {np.nanmax(np.abs(q - q_np) / scale):.2e}")
    idx = np.arange(a.mp)
    t0 = time.perf_counter()
    ref = np.array([[float(v) for v in exponential_mpmath(*(x[i] for x in args))] for i in idx])
    t_mp = time.perf_counter() - t0
    gap = lambda x: np.abs(x[idx] - ref) / scale[idx]  # noqa: E731
    print(f"mpmath at 30 digits: {a.mp} geodesics in {t_mp:.1f} s ({t_mp / a.mp * 1e3:.1f} ms each, "
          f"{t_mp / a.mp * a.n / t_engine:.0f}x the engine's time per geodesic)")
    print(f"against mpmath: engine max {gap(q).max():.2e} (median {np.median(gap(q).max(axis=1)):.1e}), "
          f"NumPy/scipy max {gap(q_np).max():.2e} (median {np.median(gap(q_np).max(axis=1)):.1e})")


if __name__ == "__main__":
    main()
