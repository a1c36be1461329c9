"""The f64 and double-double right-hand sides of the full model's extremals against each other,
just above the amplitude where the default switches to f64 (jacobi::DOUBLE_FROM = 0.01), at
several (nu, k_o) with k = 1: the largest relative gap of the first conjugate times and the time
each arithmetic took (one call per extremal, so one core at a time).

Each covector of `unit_speed_covectors(10, seed=7)` is given the amplitude eps / rho(P) = A
(docs/synthesis.md, "f64 at finite amplitude"), and its first conjugate time is sought in
tau = t / eps in (0.5, 20].

    python3 benches/precision_threshold.py [--amplitude 0.011]
"""

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from bench import amplitude, machine  # noqa: E402
from oddswim import structure  # noqa: E402
from oddswim.synthesis import full_conjugate_times, unit_speed_covectors  # noqa: E402

PARAMS = [(2, 0), (2, 1), (3, "3/5"), ("3/2", "-1/2"), (5, "2")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--amplitude", type=float, default=0.011)
    a = ap.parse_args()
    print(machine())
    W = np.array(structure.WEIGHTS, float)
    P = unit_speed_covectors(10, seed=7)
    eps = a.amplitude / amplitude(P, 1.0)  # eps / rho(P) = A for every row
    for nu, ko in PARAMS:
        L = np.array(structure.nilpotent(nu, 1, ko).L, float)
        times = {"double": [], "double-double": []}
        secs = {"double": 0.0, "double-double": 0.0}
        for i in range(len(P)):
            p0 = np.linalg.solve(L.T, P[i] * eps[i] ** (1 - W))
            for prec in times:
                t0 = time.perf_counter()
                times[prec].append(float(full_conjugate_times(nu, 1, ko, p0, t_max=20 * eps[i], t_min=0.5 * eps[i],
                                                              precision=prec)))
                secs[prec] += time.perf_counter() - t0
        f, d = np.array(times["double"]), np.array(times["double-double"])
        found = np.isfinite(d)
        gap = np.max(np.abs(f[found] - d[found]) / d[found]) if found.any() else float("nan")
        print(f"nu = {nu}, ko = {ko}: {int(found.sum())} of {len(P)} with a conjugate time (the same in both: "
              f"{bool(np.array_equal(np.isfinite(f), found))}); largest relative gap {gap:.1e}; "
              f"f64 {secs['double']:.1f} s, double-double {secs['double-double']:.1f} s")


if __name__ == "__main__":
    main()
