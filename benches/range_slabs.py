"""Time the range search on four slabs spread over [1.1, 10] (BENCHMARKS.md, issue 24 item 5).

    python3 benches/range_slabs.py

Each slab is searched as in the committed proof (symmetry reflection-and-swap, max level 10,
degree 4), in this process (workers=0), with rayon on every core. For an A/B of two builds, run
it once with each installed.
"""
import time
from fractions import Fraction

from oddswim import certify

SLABS = [("11/10", "1.115625"), ("2", "2.0625"), ("4", "33/8"), ("539/64", "547/64")]


def main() -> None:
    for lo, hi in SLABS:
        t = time.perf_counter()
        r = certify.certify_range(Fraction(lo), Fraction(hi), symmetry="reflection-and-swap",
                                  max_level=10, workers=0, progress=False)
        boxes = [s[3] for s in r.slabs]
        print(f"[{lo}, {hi}]  certified {r.certified}  boxes {boxes}  "
              f"{time.perf_counter() - t:.1f} s", flush=True)


if __name__ == "__main__":
    main()
