"""Bit fingerprints of the engine's fast paths, to show that a refactoring changed no result.

Prints one SHA-256 per family of outputs: the det L grids (fast and reference paths), the ODE
fields (the control fields, the drift and trajectories of both integrators), the bracket family
(jets, singular values) and a range certificate (the file, less its timing). Run it before and
after a change; the lines must be identical.

    python .ci/fingerprint.py [--range]      # --range adds the certificate of nu in [2, 2 + 1/256]
"""

import hashlib
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

import oddswim
from oddswim import certify

PARAMS = [(2.0, 1.0, 0.0), (3.5, 1.0, 0.7), (1.1, 2.0, -1.3), (10.0, 0.5, 2.0)]


def digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(np.asarray(a, dtype=np.float64))
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def main() -> None:
    axis = np.linspace(-np.pi, np.pi, 129)
    rng = np.random.default_rng(20261217)
    q = np.column_stack([rng.uniform(-3, 3, (64, 3)), rng.uniform(-np.pi, np.pi, (64, 2))])
    alphas = rng.uniform(-np.pi, np.pi, (64, 2))
    out = {}
    grids, fields, traj, family = [], [], [], []
    for nu, k, ko in PARAMS:
        sw = oddswim.Swimmer(nu=nu, k=k, ko=ko)
        grids += [sw.det_l_grid(axis, axis), sw.det_l_grid(axis[::8], axis[::8], reference=True)]
        fields += [sw.control_fields(x) for x in q] + [sw.drift(x) for x in q]
        gait = oddswim.Gait.phase_shifted(eps=0.6, omega=1.0)
        for method in ("rk4", "dopri"):
            traj += list(sw.simulate(gait, 4 * np.pi, method=method))
        family += [sw.bracket_matrix(a) for a in alphas[:16]] + [sw.singular_values(alphas), sw.singular_values(alphas, degree=4)]
    out["det L grids"] = digest(*grids)
    out["ODE fields"] = digest(*fields)
    out["trajectories"] = digest(*traj)
    out["bracket family"] = digest(*family)
    if "--range" in sys.argv:
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "range.json"
            r = certify.certify_range(2, "513/256", out=path)
            data = json.loads(path.read_text())
        assert r.certified
        strip = lambda x: ({k: strip(v) for k, v in x.items() if "second" not in k and "time" not in k}
                           if isinstance(x, dict) else [strip(v) for v in x] if isinstance(x, list) else x)
        out["range certificate [2, 513/256]"] = hashlib.sha256(
            json.dumps(strip(data), sort_keys=True).encode()).hexdigest()
    for name, h in out.items():
        print(f"{h}  {name}")


if __name__ == "__main__":
    main()
