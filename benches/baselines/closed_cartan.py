"""The Cartan exponential map in closed form, written again outside the engine: vectorised with
NumPy and scipy.special (ellipj, ellipkinc, ellipeinc), and at 30 digits with mpmath (the
reference the engine's accuracy is measured against). Oscillations (C1) and rotations (C2)
only, which a sample from a continuous distribution lands in with probability 1.

The formulas are docs/synthesis.md's: in the frame turned by beta, with dt = lambda du, the
primitives Xh, Yh, P1 = int Yh Xh', P2 = int Xh' Yh^2, P3 = int Xh Xh' Yh of each stratum, and
z, v, w assembled from their differences. One generic function serves both libraries.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
from scipy import special


class _NumPy:
    sin, cos, sqrt, arctan2, sign, where = np.sin, np.cos, np.sqrt, np.arctan2, np.sign, np.where

    @staticmethod
    def jacobi(u, m):
        sn, cn, dn, am = special.ellipj(u, m)
        return am, sn, cn, dn

    f, e = staticmethod(special.ellipkinc), staticmethod(special.ellipeinc)


class _MpMath:
    sin, cos, sqrt, sign = staticmethod(mp.sin), staticmethod(mp.cos), staticmethod(mp.sqrt), staticmethod(mp.sign)
    arctan2 = staticmethod(mp.atan2)

    @staticmethod
    def where(c, a, b):
        return a if c else b

    @staticmethod
    def jacobi(u, m):
        sn, cn, dn = (mp.ellipfun(w, u, m=m) for w in ("sn", "cn", "dn"))
        a, quarter = mp.atan2(sn, cn), mp.ellipk(m)
        am = a + 2 * mp.pi * mp.nint((mp.pi * u / (2 * quarter) - a) / (2 * mp.pi))
        return am, sn, cn, dn

    f, e = staticmethod(mp.ellipf), staticmethod(mp.ellipe)


def _assemble(lam, p0, p, x, y):
    xh0, yh0 = p0[0], p0[1]
    d1, d2, d3 = p[2] - p0[2], p[3] - p0[3], p[4] - p0[4]
    iyx = d1 - yh0 * x
    i1 = d2 - 2 * yh0 * d1 + yh0 * yh0 * x
    i2 = d3 - xh0 * d1 - yh0 * (p[0] * p[0] - xh0 * xh0) / 2 + xh0 * yh0 * x
    return (lam * x, lam * y, lam ** 2 * (x * y / 2 - iyx), lam ** 3 * (y ** 3 / 3 + x * x * y - 2 * i2) / 2,
            -lam ** 3 * (x ** 3 / 3 + i1) / 2)


def _oscillation(L, m, sigma, phi0, c0, t):
    k = L.sqrt(m)
    am0 = L.arctan2(L.sin(phi0 / 2), c0 / (2 * sigma))

    def prim(u, am, sn, cn, dn):
        e = L.e(am, m)
        xh = 2 * e - u
        return (xh, -2 * k * cn, -2 * k * sn * dn, 4 * (2 * m * sn * cn * dn + (2 * m - 1) * e + (1 - m) * u) / 3,
                -2 * k * (xh * sn * dn - (2 * m - 1) * cn + 2 * m * cn ** 3 / 3))

    u0 = L.f(am0, m)
    p0 = prim(u0, am0, L.sin(am0), L.cos(am0), L.cos(phi0 / 2))
    u = u0 + sigma * t
    am, sn, cn, dn = L.jacobi(u, m)
    p = prim(u, am, sn, cn, dn)
    q = _assemble(1 / sigma, p0, p, p[0] - p0[0], p[1] - p0[1])
    return (2 * L.arctan2(k * sn, dn), 2 * k * sigma * cn) + q


def _rotation(L, m, sigma, phi0, c0, t):
    k, s = L.sqrt(m), L.sign(c0)

    def prim(u, am, sn, cn, dn):
        e = L.e(am, m)
        xh = u - 2 * (u - e) / m
        return (xh, -2 * dn / m, -2 * sn * cn / m,
                4 * ((2 - m) * e + 2 * m * sn * cn * dn - 2 * (1 - m) * u) / (3 * m ** 3),
                -2 * (xh * sn * cn - (2 - m) * dn / m ** 2 + 2 * dn ** 3 / (3 * m ** 2)) / m)

    am0 = phi0 / 2
    u0 = L.f(am0, m)
    p0 = prim(u0, am0, L.sin(am0), L.cos(am0), L.sqrt(1 - m * L.sin(am0) ** 2))
    u = u0 + s * sigma * t / k
    am, sn, cn, dn = L.jacobi(u, m)
    p = prim(u, am, sn, cn, dn)
    q = _assemble(s * k / sigma, p0, p, p[0] - p0[0], p[1] - p0[1])
    return (2 * am, 2 * s * sigma * dn / k) + q


def _exponential(L, theta0, c0, alpha, beta, t):
    sigma = L.sqrt(alpha)
    phi0 = L.arctan2(L.sin(theta0 - beta), L.cos(theta0 - beta))
    energy = c0 * c0 / 2 - alpha * L.cos(phi0)
    osc = energy < alpha
    # Each branch on its own modulus (the other's would be out of range and give NaN, discarded).
    m1 = L.where(osc, (energy + alpha) / (2 * alpha), 0.5)
    m2 = L.where(osc, 0.5, 2 * alpha / (energy + alpha))
    a = _oscillation(L, m1, sigma, phi0, c0, t)
    b = _rotation(L, m2, sigma, phi0, c0, t)
    out = [L.where(osc, u, v) for u, v in zip(a, b)]
    out[0] = theta0 + (out[0] - phi0)
    cb, sb = L.cos(beta), L.sin(beta)
    x, y, z, v, w = out[2:]
    return [out[0], out[1], cb * x - sb * y, sb * x + cb * y, z, cb * v - sb * w, sb * v + cb * w]


def exponential_numpy(theta0, c0, alpha, beta, t) -> np.ndarray:
    """The end points (theta, c, x, y, z, v, w), shape (n, 7), vectorised over all geodesics."""
    return np.stack(_exponential(_NumPy, *(np.asarray(a, float) for a in (theta0, c0, alpha, beta, t))), axis=-1)


def exponential_mpmath(theta0, c0, alpha, beta, t, dps: int = 30) -> list:
    """One end point at ``dps`` digits, as mpmath numbers."""
    with mp.workdps(dps):
        return _exponential(_MpMath, *(mp.mpf(float(a)) for a in (theta0, c0, alpha, beta, t)))
