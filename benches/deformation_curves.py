"""The finite-amplitude deformation of the first conjugate time, for a set of covectors and chi
(issue 22, item 3): t_conj / eps against eps, from the Cartan limit out to eps = 0.02, at
nu = 2, k = 1 and chi = 0, 0.6, 1, with the time it takes.

The covectors are the P of docs/synthesis.md's deformation table and three unit-speed ones of
`synthesis.unit_speed_covectors(3, seed=1)`. Each row is one `synthesis.deformation` call (its
amplitudes two at a time on the two cores); a covector whose extremal has no conjugate time
within 1.5 times the Cartan value at some amplitude is reported as such.

    python3 benches/deformation_curves.py
"""

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from bench import machine  # noqa: E402
from oddswim.synthesis import deformation, unit_speed_covectors  # noqa: E402

EPSILONS = [0.02, 0.01, 0.005, 0.0025, 0.00125]
CHIS = {"0": "0", "0.6": "3/5", "1": "1"}


def main():
    print(machine())
    covectors = np.vstack([[0.6, 0.8, 0.5, 0.3, -0.2], unit_speed_covectors(3, seed=1)])
    print("| P | chi | Cartan value | " + " | ".join(f"eps = {e:g}" for e in EPSILONS) + " | rate below 0.0025 |")
    print("|---|---|---|" + "---|" * len(EPSILONS) + "---|")
    start, extremals = time.perf_counter(), 0
    for P in covectors:
        name = "(" + ", ".join(f"{v:.3g}" for v in P) + ")"
        for chi, ko in CHIS.items():
            extremals += len(EPSILONS)  # integrated, whether or not each finds its time
            try:
                d = deformation(2, 1, ko, P, EPSILONS, fit_below=0.0025)
            except ValueError as e:
                print(f"| {name} | {chi} | - | {e} |")
                continue
            cells = " | ".join(f"{v:+.2%}" for v in d.deviation)
            print(f"| {name} | {chi} | {d.cartan:.6f} | {cells} | {d.rate:.2f} |")
    wall = time.perf_counter() - start
    print(f"\n{extremals} extremals with their Jacobi fields in {wall:.1f} s on 2 cores "
          f"({wall / max(extremals, 1):.2f} s each); entries are t_conj / eps over the Cartan value, minus 1")


if __name__ == "__main__":
    main()
