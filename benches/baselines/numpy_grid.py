"""det L over a whole grid in vectorised NumPy: the honest baseline for ``Swimmer.det_l_grid``.

Every array operation runs on all grid points together (in row chunks, to bound memory). The
fields are computed in the body frame (theta = 0) by batched 5 x 5 solves. The lab-frame fields,
and every bracket of them, are rotation-equivariant, g(theta, alpha) = Rot(theta) g(0, alpha), so
their theta-derivative at theta = 0 is exactly E g = (-g_y, g_x, 0, 0, 0). Only the alpha
derivatives are taken by central differences: the first and second derivatives of the two fields,
from a 3 x 3 stencil, from which every bracket up to degree 3 follows by the product rule.
Bracket convention as in the engine: [X, Y] = DY X - DX Y.
"""

from __future__ import annotations

import numpy as np


def _link(phi, lo, hi, c, l, nu):
    """One link's contribution to -R at theta = 0: the integral over s in [lo, hi] of
    (c + s l)^T (t t^T + nu n n^T) (c + s l), with c, l of shape (..., 2, 5) (dp/dq = c + s l)."""
    t = np.stack([np.cos(phi), np.sin(phi)], -1)
    n = np.stack([-np.sin(phi), np.cos(phi)], -1)
    d = np.stack([t, n], -2)  # (..., 2 directions, 2 components)
    a = np.einsum("...dj,...jk->...dk", d, c)
    b = np.einsum("...dj,...jk->...dk", d, l)
    w = np.array([1.0, nu])[:, None]
    m0, m1, m2 = hi - lo, (hi**2 - lo**2) / 2, (hi**3 - lo**3) / 3
    wa, wb = w * a, w * b
    return (m0 * np.einsum("...dk,...dl->...kl", wa, a) + m1 * (np.einsum("...dk,...dl->...kl", wa, b)
            + np.einsum("...dk,...dl->...kl", wb, a)) + m2 * np.einsum("...dk,...dl->...kl", wb, b))


def minus_r_body(nu, am, ap):
    """-R at theta = 0 for arrays of shapes, from eq. (Rassembly) link by link."""
    shape = np.shape(am)
    z = np.zeros(shape + (2, 5))
    c0, l0 = z.copy(), z.copy()
    c0[..., 0, 0] = c0[..., 1, 1] = 1.0  # dp/dx, dp/dy
    l0[..., 1, 2] = 1.0  # central link: dp/dtheta = s n0, n0 = (0, 1)
    out = _link(np.zeros(shape), -0.5, 0.5, c0, l0, nu)
    for ang, sign, col in ((ap, 1.0, 4), (am, -1.0, 3)):
        nl = np.stack([-np.sin(ang), np.cos(ang)], -1)
        c, l = c0.copy(), z.copy()
        c[..., 1, 2] = sign * 0.5  # dtheta: +-n0/2 + s (+-n_link)
        l[..., :, 2] = sign * nl
        l[..., :, col] = sign * nl
        out = out + _link(ang, 0.0, 1.0, c, l, nu)
    return out


def fields_body(nu, k, ko, am, ap):
    """(f1, f2) at theta = 0, stacked as (..., 5, 2): (-R)^{-1} B K by batched solves."""
    a = minus_r_body(nu, am, ap)
    bk = np.zeros((5, 2))
    bk[3:, :] = [[k, ko], [-ko, k]]
    return np.linalg.solve(a, np.broadcast_to(bk, a.shape[:-2] + (5, 2)))


def _rot(g):
    """E g = d/dtheta of an equivariant field: (-g_y, g_x, 0, 0, 0)."""
    out = np.zeros_like(g)
    out[..., 0], out[..., 1] = -g[..., 1], g[..., 0]
    return out


def _along(y, ya, yb, x):
    """DY X for equivariant Y with alpha-derivatives ya, yb, and a vector X (..., 5)."""
    return _rot(y) * x[..., 2:3] + ya * x[..., 3:4] + yb * x[..., 4:5]


def det_l_points(nu, k, ko, am, ap, h=3e-4):
    """det L at arrays of shapes (am, ap broadcast together): the fields on a 3 x 3 stencil
    (9 batched solves per point) give their first and second alpha-derivatives by central
    differences; the brackets follow from the product rule."""
    am, ap = np.broadcast_arrays(np.asarray(am, float), np.asarray(ap, float))
    F = {(i, j): fields_body(nu, k, ko, am + i * h, ap + j * h) for i in (-1, 0, 1) for j in (-1, 0, 1)}
    f = F[0, 0]
    fa = (F[1, 0] - F[-1, 0]) / (2 * h)
    fb = (F[0, 1] - F[0, -1]) / (2 * h)
    faa = (F[1, 0] - 2 * f + F[-1, 0]) / h**2
    fbb = (F[0, 1] - 2 * f + F[0, -1]) / h**2
    fab = (F[1, 1] - F[1, -1] - F[-1, 1] + F[-1, -1]) / (4 * h * h)
    f1, f2 = f[..., 0], f[..., 1]
    d1 = (fa[..., 0], fb[..., 0])
    d2 = (fa[..., 1], fb[..., 1])
    # [f1, f2] = Df2 f1 - Df1 f2 and its alpha-derivatives by the product rule.
    b = _along(f2, *d2, f1) - _along(f1, *d1, f2)
    second = {0: (faa, fab), 1: (fab, fbb)}  # d/d(alpha_c) of (f_a, f_b)
    db = []
    for c in (0, 1):
        (xa, xb) = second[c]
        g1, g2 = (fa if c == 0 else fb)[..., 0], (fa if c == 0 else fb)[..., 1]
        db.append(_along(g2, xa[..., 1], xb[..., 1], f1) + _along(f2, *d2, g1)
                  - _along(g1, xa[..., 0], xb[..., 0], f2) - _along(f1, *d1, g2))
    b1 = _along(b, *db, f1) - _along(f1, *d1, b)
    b2 = _along(b, *db, f2) - _along(f2, *d2, b)
    return np.linalg.det(np.stack([f1, f2, b, b1, b2], -1))


def det_l_grid(nu, k, ko, alpha_m1, alpha_p1, h=3e-4, rows=64):
    """det L on the grid alpha_m1[i] x alpha_p1[j] (shape (len(alpha_m1), len(alpha_p1))), in
    chunks of ``rows`` rows of the grid."""
    a = np.asarray(alpha_m1, float)
    b = np.asarray(alpha_p1, float)
    out = np.empty((a.size, b.size))
    for i in range(0, a.size, rows):
        am, ap = np.meshgrid(a[i:i + rows], b, indexing="ij")
        out[i:i + rows] = det_l_points(nu, k, ko, am, ap, h)
    return out
