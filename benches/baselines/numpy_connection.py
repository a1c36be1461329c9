"""The local connection and its curvature over a grid in vectorised NumPy: the honest baseline for
``connection.connection_maps``.

-R at theta = 0 comes from the link-by-link assembly of ``numpy_grid`` (no engine code), A from
batched 3 x 3 solves A = -R_rr^-1 R_rs, and dA from central differences of A at +-h in each angle
(four more solves per point). D = dA + [A_1, A_2] with se(2)'s bracket.
"""

from __future__ import annotations

import numpy as np

from .numpy_grid import minus_r_body


def connection(nu, am, ap):
    """A (..., 3, 2) at arrays of shapes."""
    m = minus_r_body(nu, am, ap)          # -R: the same A, since A = -(-R_rr)^-1 (-R_rs)
    return -np.linalg.solve(m[..., :3, :3], m[..., :3, 3:])


def curvature_grid(nu, alpha_m1, alpha_p1, h=1e-5):
    """D over the grid alpha_p1 x alpha_m1, shape (n_p1, n_m1, 3)."""
    am, ap = np.meshgrid(alpha_m1, alpha_p1, indexing="xy")
    a = connection(nu, am, ap)
    d2_a1 = (connection(nu, am, ap + h)[..., 0] - connection(nu, am, ap - h)[..., 0]) / (2 * h)
    d1_a2 = (connection(nu, am + h, ap)[..., 1] - connection(nu, am - h, ap)[..., 1]) / (2 * h)
    (x1, y1, w1), (x2, y2, w2) = np.moveaxis(a[..., 0], -1, 0), np.moveaxis(a[..., 1], -1, 0)
    bracket = np.stack([-w1 * y2 + w2 * y1, w1 * x2 - w2 * x1, np.zeros_like(x1)], axis=-1)
    return d1_a2 - d2_a1 + bracket
