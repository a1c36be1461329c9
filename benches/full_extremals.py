"""The full model's extremals with their Jacobi fields, out to the first conjugate time (issue
22's second target: 10^4 of them in <= 30 s on 2 cores).

Each extremal starts from the straight shape at rest with the covector P of docs/synthesis.md's
deformation table, at one amplitude eps, and is integrated with its variational equation in
the dilated variables (double-double right-hand side) until the sign of det dq/dp0 changes:
`synthesis.deformation` on the amplitudes below, two at a time on the two cores. The first
call, which also solves the exact frame L, is not timed. There is no baseline: finite
differences of the plain f64 extremal cannot resolve the rows of weight 3 below eps of about
1e-2 (docs/synthesis.md), so they do not compute the same thing here.

    python3 benches/full_extremals.py [--repeat 3]
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from bench import best_of, machine  # noqa: E402
from oddswim.synthesis import deformation  # noqa: E402

P = np.array([0.6, 0.8, 0.5, 0.3, -0.2])
PAIRS = ([0.02, 0.005], [0.0025, 0.00125], [4e-4, 1e-4])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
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


if __name__ == "__main__":
    main()
