"""The range engine's speed-up with dask workers: one range certified in this process (no dask),
and on a LocalCluster of 1 and of 2 worker processes; the files must agree but for "seconds".

Run: python3 benches/range_workers.py [NU NU_MAX]   (default 2 9/4: 4 slabs near nu = 2)
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

from oddswim import certify
from oddswim._slabs import cores

OPTIONS = dict(max_level=10, symmetry="reflection-and-swap", progress=False)


def untimed(path: Path) -> dict:
    d = json.loads(path.read_text())
    d.pop("seconds")
    return d


def main() -> None:
    lo, hi = (sys.argv[1:3] if len(sys.argv) >= 3 else ("2", "9/4"))
    tmp = Path(tempfile.mkdtemp())
    runs = {}
    for name, workers in (("in process (no dask)", 0), ("dask, 1 worker", 1), ("dask, 2 workers", 2)):
        out = tmp / f"{workers}.json"
        t = time.perf_counter()
        r = certify.certify_range(lo, hi, workers=workers, out=out, **OPTIONS)
        runs[name] = (time.perf_counter() - t, untimed(out))
        print(f"{name:22s} {runs[name][0]:7.1f} s  certified={r.certified} slabs={len(r.slabs)}",
              flush=True)
    base = runs["dask, 1 worker"][0]
    files = {json.dumps(d, sort_keys=True) for _, d in runs.values()}
    print(f"machine cores: {cores()}; speed-up 2 workers / 1 worker: "
          f"{base / runs['dask, 2 workers'][0]:.2f}; files identical but for seconds: {len(files) == 1}")


if __name__ == "__main__":
    main()
