"""The full model's extremals with their Jacobi fields, out to the first conjugate time (issue
22's second target: 10^4 of them in <= 30 s on 2 cores).

Each extremal starts from the straight shape at rest with the covector P of docs/synthesis.md's
deformation table, at one amplitude eps, and is integrated with its variational equation in
the dilated variables (double-double right-hand side) until the sign of det dq/dp0 changes:
`synthesis.deformation` on the amplitudes below, two at a time on the two cores. The first
call, which also solves the exact frame L, is not timed. There is no baseline: finite
differences of the plain f64 extremal cannot resolve the rows of weight 3 below eps of about
1e-2 (docs/synthesis.md), so they do not compute the same thing here.

At finite amplitude the core integrates in f64 (precision "auto" from the amplitude
eps / rho(P) = 0.01 up): the second part times N extremals of `unit_speed_covectors` there, and
the same extremals in double-double in the same run, which is the baseline of that choice.

    python3 benches/full_extremals.py [--repeat 3] [--n 100]
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from bench import amplitude, best_of, machine  # noqa: E402
from oddswim import structure  # noqa: E402
from oddswim.synthesis import deformation, full_conjugate_times, unit_speed_covectors  # noqa: E402

P = np.array([0.6, 0.8, 0.5, 0.3, -0.2])
PAIRS = ([0.02, 0.005], [0.0025, 0.00125], [4e-4, 1e-4])
#: The finite amplitude and the window in tau = t / eps of the second part.
EPS, TAU_MIN, TAU_MAX = 0.05, 0.5, 20.0


def finite_amplitude(n, repeat):
    L = np.array(structure.nilpotent(2, 1, "3/5").L, dtype=float)
    W = np.array(structure.WEIGHTS, dtype=float)
    P = unit_speed_covectors(n, seed=3)
    p0 = np.linalg.solve(L.T, (P * EPS ** (1 - W)).T).T
    a = amplitude(P, EPS)
    run = {prec: best_of(lambda: full_conjugate_times(2, 1, "3/5", p0, t_max=EPS * TAU_MAX, t_min=EPS * TAU_MIN,
                                                      precision=prec), repeat)
           for prec in ("auto", "double-double")}
    (ta, ca), (td, cd) = run["auto"], run["double-double"]
    found = np.isfinite(cd)
    same = np.array_equal(np.isfinite(ca), found)
    gap = float(np.max(np.abs(ca[found] - cd[found]) / cd[found])) if found.any() else float("nan")
    print(f"eps = {EPS}, tau in ({TAU_MIN}, {TAU_MAX}], {n} covectors (amplitudes {a.min():.3g} to {a.max():.3g}; "
          f"{int((a >= 0.01).sum())} in f64 under auto); {int(found.sum())} with a conjugate time")
    print(f"  auto: {ta:.2f} s ({ta / n * 1e3:.1f} ms an extremal on 2 cores; 10^4: {ta / n * 1e4:.0f} s)")
    print(f"  double-double: {td:.2f} s ({td / n * 1e3:.1f} ms an extremal); ratio {td / ta:.1f}x")
    print(f"  same extremals with a conjugate time: {same}; largest relative gap of the times: {gap:.1e}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--n", type=int, default=100)
    a = ap.parse_args()
    print(machine())
    deformation(2, 1, "3/5", P, [0.02, 0.01], fit_below=1.0)
    total = 0.0
    for eps in PAIRS:
        t, d = best_of(lambda: deformation(2, 1, "3/5", P, eps, fit_below=1.0), a.repeat)
        total += t
        print(f"eps = {eps}: {t:.2f} s for 2 extremals on 2 cores; t_conj / eps = {d.scaled.tolist()}")
    per = total / (2 * len(PAIRS))
    print(f"{per:.2f} s an extremal on 2 cores (wall time / extremals); 10^4 of them: about "
          f"{per * 1e4 / 3600:.1f} h")
    finite_amplitude(a.n, a.repeat)


if __name__ == "__main__":
    main()
