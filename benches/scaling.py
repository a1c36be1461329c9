"""Scaling of det_l_grid: grid sizes 64^2 to 4096^2 on one and two threads, with each run's
peak resident memory (each run is its own process, so RAYON_NUM_THREADS takes effect).

    python3 benches/scaling.py [--max 4096]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

CHILD = """
import json, resource, sys, time
import numpy as np
import oddswim
n = int(sys.argv[1])
s = oddswim.Swimmer(2.0, 1.0, 0.6)
a = -np.pi + 2 * np.pi * np.arange(n) / n
s.det_l_grid(a[:8], a[:8])  # load and warm up
t = time.perf_counter()
g = s.det_l_grid(a, a, progress=False)
dt = time.perf_counter() - t
print(json.dumps({"n": n, "seconds": dt, "rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "output_mib": g.nbytes / 2**20}))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--max", type=int, default=4096, help="largest grid side (default: %(default)s)")
    args = ap.parse_args()
    print("| grid | threads | time | ns/point | peak RSS | output array |")
    print("|---|---|---|---|---|---|")
    n = 64
    while n <= args.max:
        for threads in (1, 2):
            env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
            out = subprocess.run([sys.executable, "-c", CHILD, str(n)], env=env, capture_output=True, text=True,
                                 check=True)
            r = json.loads(out.stdout.strip().splitlines()[-1])
            print(f"| {n}^2 | {threads} | {r['seconds']:.3f} s | {r['seconds'] / n**2 * 1e9:.0f} | "
                  f"{r['rss_mib']:.0f} MiB | {r['output_mib']:.0f} MiB |", flush=True)
        n *= 4


if __name__ == "__main__":
    main()
