"""Central differences of the plain extremal from rest in its initial covector: the independent
method the conjugate-time tests check against (no variational equation, no renormalisation)."""

from __future__ import annotations

from typing import Optional

import numpy as np

from oddswim import _core, structure

TIGHT = ("dopri", 0, 1e-12, 1e-14)
WEIGHTS = np.array(structure.WEIGHTS, dtype=float)


def fd_determinant(sw, p0, t, L: Optional[np.ndarray] = None, h=1e-6) -> float:
    """det of L^-1 (dq(t)/dp0) L^-T, rows scaled by t^-w and columns to unit length (which
    keeps its sign), by central differences of the extremal from rest integrated as a whole;
    steps h relative to each covector component's own size. L defaults to the identity."""
    L = np.eye(5) if L is None else L
    P0 = L.T @ p0
    cols = []
    for j in range(5):
        d = np.zeros(5)
        d[j] = h * abs(P0[j])
        ends = [np.linalg.solve(L, _core.extremal(sw._core, np.zeros(5), np.linalg.solve(L.T, P0 + s * d), t,
                                                  np.eye(2), TIGHT)[0]) for s in (1, -1)]
        cols.append((ends[0] - ends[1]) / (2 * d[j]))
    m = np.array(cols).T / t ** WEIGHTS[:, None]
    return float(np.linalg.det(m / np.linalg.norm(m, axis=0)))
