"""The synthesis over a grid of targets (issue 22, item 5), timed: where does steer's default
stop in a local minimum? nu = 2, chi = 0.6, from rest in T = 4, 40 nodes; targets
(x, y, theta, 0, 0) on a 3 x 2 x 2 grid around (0.015, 0.004, -0.04), in a snake order so that
each target continues from its neighbours.

    python3 benches/target_synthesis.py [--starts 6] [--out table.json]
"""

import argparse
import json
import time

import numpy as np

from oddswim import Swimmer, synthesis


def grid():
    rows = []
    for i, x in enumerate((0.005, 0.015, 0.025)):
        ys = (-0.004, 0.004) if i % 2 == 0 else (0.004, -0.004)
        for j, y in enumerate(ys):
            ths = (-0.04, 0.04) if (i + j) % 2 == 0 else (0.04, -0.04)
            rows += [[x, y, th, 0.0, 0.0] for th in ths]
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--starts", type=int, default=6)
    ap.add_argument("--continuation", type=int, default=2)
    ap.add_argument("--out")
    a = ap.parse_args()
    targets = grid()
    t0 = time.perf_counter()
    r = synthesis.target_synthesis(Swimmer(2.0, 1.0, 0.6), targets, T=4.0, starts=a.starts,
                                   continuation=a.continuation, nodes=40, progress=True)
    wall = time.perf_counter() - t0
    print(f"{len(targets)} targets in {wall:.0f} s ({wall / len(targets):.1f} s a target)")
    print("| target (x, y, theta) | default J | cheapest J | by | candidates | refined | t_conj | local |")
    print("|---|---|---|---|---|---|---|---|")
    for i, q in enumerate(targets):
        print(f"| ({q[0]:g}, {q[1]:g}, {q[2]:g}) | {r.default_cost[i]:.6f} | {r.cost[i]:.6f} | {r.winner[i]} | "
              f"{r.candidates[i]} | {r.refined[i]} | {r.conjugate_time[i]:.3g} | {'**yes**' if r.local[i] else 'no'} |")
    print(r.summary())
    if a.out:
        with open(a.out, "w") as f:
            json.dump({"targets": targets.tolist(), "default": r.default_cost.tolist(), "cost": r.cost.tolist(),
                       "winner": r.winner, "candidates": r.candidates.tolist(), "refined": r.refined.tolist(),
                       "conjugate_time": r.conjugate_time.tolist(), "seconds": wall}, f, indent=1)


if __name__ == "__main__":
    main()
