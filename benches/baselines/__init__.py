"""Independent baselines: NumPy finite-difference implementations and an mpmath high-precision
one, like the paper's.

- :func:`numpy_grid.det_l_grid` (module ``numpy_grid``): what a competent user writes in an
  afternoon, vectorised over the whole grid at once: body-frame fields by batched solves, the
  theta-dependence of every bracket exactly (rotation equivariance), central differences in
  alpha only. This is the baseline the det L map is measured against.
- :func:`det_l_numpy` here: nested central differences in all three of (theta, alpha_m1,
  alpha_p1) at order 6, also vectorised over points, but with about 20 times as many solves per
  point. It is kept as a slow high-accuracy reference, labelled as such in BENCHMARKS.md. They share no code with the engine: R is assembled here from
eq. (Rassembly) in closed form per link, the fields by batched solves, and the brackets by nested
central differences of the full (theta, alpha) dependence.

Sign convention as in the engine: f = (-R)^{-1} B K.
"""

from __future__ import annotations

import numpy as np

# ---------------------------------------------------------------- NumPy, vectorised over points


def minus_r(nu: float, theta, am, ap):
    """-R(q) for arrays of theta, alpha_m1, alpha_p1 (broadcast), shape (..., 5, 5), from the
    link-by-link Gram integrals of eq. (Rassembly) with docs/conventions.md's kinematics."""
    theta, am, ap = np.broadcast_arrays(np.asarray(theta, float), np.asarray(am, float), np.asarray(ap, float))
    shape = theta.shape
    out = np.zeros(shape + (5, 5))
    # Each link j: tangent angle phi, arclength range, and dp/dq = const + s * lin (vectors in R^2).
    e0 = np.stack([np.cos(theta), np.sin(theta)], -1)
    n0 = np.stack([-np.sin(theta), np.cos(theta)], -1)
    links = []
    # central link: s in [-1/2, 1/2]; dp/dx = ex, dp/dy = ey, dp/dtheta = s n0.
    links.append((theta, -0.5, 0.5, {2: (0.0, n0)}, {}))
    # front link along theta + ap: p = X + e0/2 + s e1; dtheta = n0/2 + s n1, dap = s n1.
    th1 = theta + ap
    n1 = np.stack([-np.sin(th1), np.cos(th1)], -1)
    links.append((th1, 0.0, 1.0, {2: (0.5 * n0, n1), 4: (0.0, n1)}, {}))
    # rear link along theta + am: p = X - e0/2 - s e_m; dtheta = -n0/2 - s n_m, dam = -s n_m.
    thm = theta + am
    nm = np.stack([-np.sin(thm), np.cos(thm)], -1)
    links.append((thm, 0.0, 1.0, {2: (-0.5 * n0, -nm), 3: (0.0, -nm)}, {}))
    ex = np.broadcast_to(np.array([1.0, 0.0]), shape + (2,))
    ey = np.broadcast_to(np.array([0.0, 1.0]), shape + (2,))
    for phi, lo, hi, var, _ in links:
        t = np.stack([np.cos(phi), np.sin(phi)], -1)
        n = np.stack([-np.sin(phi), np.cos(phi)], -1)
        cols = {0: (ex, 0.0), 1: (ey, 0.0)}
        for k, (c, l) in var.items():
            cols[k] = (np.broadcast_to(c, shape + (2,)) if np.ndim(c) else np.zeros(shape + (2,)), l)
        # moments of s on [lo, hi]
        m0 = hi - lo
        m1 = (hi**2 - lo**2) / 2
        m2 = (hi**3 - lo**3) / 3
        for k, (ck, lk) in cols.items():
            for l_, (cl, ll) in cols.items():
                total = 0.0
                for dirv, w in ((t, 1.0), (n, nu)):
                    a0 = np.sum(ck * dirv, -1)
                    a1 = np.sum(lk * dirv, -1) if np.ndim(lk) else 0.0
                    b0 = np.sum(cl * dirv, -1)
                    b1 = np.sum(ll * dirv, -1) if np.ndim(ll) else 0.0
                    total = total + w * (a0 * b0 * m0 + (a0 * b1 + a1 * b0) * m1 + a1 * b1 * m2)
                out[..., k, l_] += total
    return out


def fields_numpy(nu, k, ko, theta, am, ap):
    """(f1, f2) stacked as (..., 5, 2) at arrays of configurations."""
    a = minus_r(nu, theta, am, ap)
    bk = np.zeros((5, 2))
    bk[3:, :] = [[k, ko], [-ko, k]]
    return np.linalg.solve(a, np.broadcast_to(bk, a.shape[:-2] + (5, 2)))


_CENTRAL = {2: [1 / 2], 4: [2 / 3, -1 / 12], 6: [3 / 4, -3 / 20, 1 / 60], 8: [4 / 5, -1 / 5, 4 / 105, -1 / 280]}


def _jacobian(field, z, h, order):
    """d field / d(theta, am, ap) at stacked points z (..., 3): returns (..., 5, 3)."""
    w = _CENTRAL[order]
    cols = []
    for v in range(3):
        acc = 0.0
        for j, wj in enumerate(w, start=1):
            dz = np.zeros(3)
            dz[v] = j * h
            acc = acc + wj * (field(z + dz) - field(z - dz))
        cols.append(acc / h)
    return np.stack(cols, -1)


def _bracket(fx, fy, h, order):
    """[X, Y] = DY X - DX Y, with X, Y functions of z = (theta, am, ap) returning (..., 5)."""

    def br(z):
        x, y = fx(z), fy(z)
        jx, jy = _jacobian(fx, z, h, order), _jacobian(fy, z, h, order)
        # only the theta, am, ap components (2, 3, 4) of the velocity move z
        return np.einsum("...ij,...j->...i", jy, x[..., 2:]) - np.einsum("...ij,...j->...i", jx, y[..., 2:])

    return br


def _family_fd(nu, k, ko, am, ap, h, order, degree):
    """The degree-3 (5) or degree-4 (9) bracket columns at arrays of shapes, stacked as
    (..., 5, n), by nested central differences vectorised over the points."""
    am, ap = np.broadcast_arrays(np.asarray(am, float), np.asarray(ap, float))
    z0 = np.stack([np.zeros_like(am), am, ap], -1)

    def f(i):
        return lambda z: fields_numpy(nu, k, ko, z[..., 0], z[..., 1], z[..., 2])[..., i]

    f1, f2 = f(0), f(1)
    b12 = _bracket(f1, f2, h, order)
    b112, b212 = _bracket(f1, b12, h, order), _bracket(f2, b12, h, order)
    fams = [f1, f2, b12, b112, b212]
    if degree == 4:
        # The engine's order: [f1,[f1,b]], [f1,[f2,b]], [f2,[f1,b]], [f2,[f2,b]], b = [f1,f2].
        fams += [_bracket(x, y, h, order) for x in (f1, f2) for y in (b112, b212)]
    return np.stack([g(z0) for g in fams], -1)


def det_l_numpy(nu, k, ko, am, ap, h=1e-3, order=4):
    """det L at arrays of shapes by nested central differences, vectorised over the points."""
    return np.linalg.det(_family_fd(nu, k, ko, am, ap, h, order, 3))


def singular_values_numpy(nu, k, ko, am, ap, h=1e-3, order=2):
    """Singular values of the degree-4 family at arrays of shapes: the nine columns by nested
    central differences (as det_l_numpy; by default second order, the paper's scheme), then one
    batched np.linalg.svd, vectorised over the points. Three nested differences trade truncation
    (h^order) against rounding (eps / h^3): about 1e-5 relative at the defaults. Each nesting
    multiplies the field solves by 1 + 3 order, so order 4 costs 6x more for 3e-6."""
    return np.linalg.svd(_family_fd(nu, k, ko, am, ap, h, order, 4), compute_uv=False)


# ---------------------------------------------------------------- mpmath, one point, high precision


def singular_values_mpmath(nu, k, ko, am, ap, dps=50, h=None, degree=4):
    """Singular values of the degree-3 or degree-4 family at one shape with mpmath at `dps`
    digits, brackets by nested second-order central differences (the paper's approach)."""
    import mpmath as mp

    mp.mp.dps = dps
    h = mp.mpf(10) ** (-(dps // 5)) if h is None else mp.mpf(h)
    nu, k, ko = mp.mpf(nu), mp.mpf(k), mp.mpf(ko)

    def minus_r_mp(z):
        th, a, b = z
        # same Gram integrals as minus_r, written out per link in mpmath
        out = mp.zeros(5, 5)
        e0 = (mp.cos(th), mp.sin(th))
        n0 = (-mp.sin(th), mp.cos(th))
        def add(phi, lo, hi, var):
            t = (mp.cos(phi), mp.sin(phi))
            n = (-mp.sin(phi), mp.cos(phi))
            cols = {0: ((1, 0), (0, 0)), 1: ((0, 1), (0, 0))}
            cols.update(var)
            m0, m1, m2 = hi - lo, (hi**2 - lo**2) / 2, (hi**3 - lo**3) / 3
            for kk, (ck, lk) in cols.items():
                for ll, (cl, lv) in cols.items():
                    tot = 0
                    for d, w in ((t, 1), (n, nu)):
                        a0 = ck[0] * d[0] + ck[1] * d[1]
                        a1 = lk[0] * d[0] + lk[1] * d[1]
                        b0 = cl[0] * d[0] + cl[1] * d[1]
                        b1 = lv[0] * d[0] + lv[1] * d[1]
                        tot += w * (a0 * b0 * m0 + (a0 * b1 + a1 * b0) * m1 + a1 * b1 * m2)
                    out[kk, ll] += tot
        half = mp.mpf(1) / 2
        zero = (0, 0)
        add(th, -half, half, {2: (zero, n0)})
        n1 = (-mp.sin(th + b), mp.cos(th + b))
        add(th + b, 0, 1, {2: ((half * n0[0], half * n0[1]), n1), 4: (zero, n1)})
        nm = (-mp.sin(th + a), mp.cos(th + a))
        add(th + a, 0, 1, {2: ((-half * n0[0], -half * n0[1]), (-nm[0], -nm[1])), 3: (zero, (-nm[0], -nm[1]))})
        return out

    def field(i):
        def f(z):
            rhs = mp.matrix([0, 0, 0, [k, ko][i], [-ko, k][i]])
            return mp.lu_solve(minus_r_mp(z), rhs)
        return f

    def bracket(fx, fy):
        def br(z):
            x, y = fx(z), fy(z)
            out = mp.matrix(5, 1)
            for v in range(3):
                zp = list(z); zm = list(z)
                zp[v] += h; zm[v] -= h
                dy = (fy(zp) - fy(zm)) / (2 * h)
                dx = (fx(zp) - fx(zm)) / (2 * h)
                out += dy * x[2 + v] - dx * y[2 + v]
            return out
        return br

    z = [mp.mpf(0), mp.mpf(am), mp.mpf(ap)]
    f1, f2 = field(0), field(1)
    b12 = bracket(f1, f2)
    b112, b212 = bracket(f1, b12), bracket(f2, b12)
    fams = [f1, f2, b12, b112, b212]
    if degree == 4:
        fams += [bracket(f1, b112), bracket(f1, b212), bracket(f2, b112), bracket(f2, b212)]
    cols = [g(z) for g in fams]
    m = mp.matrix(5, len(cols))
    for j, c in enumerate(cols):
        for i in range(5):
            m[i, j] = c[i]
    s = mp.svd_r(m, compute_uv=False)
    return sorted((float(v) for v in s), reverse=True)


# ---------------------------------------------------------------- scipy, the nonlinear dynamics


def minus_r_point(nu, theta, am, ap):
    """-R at one configuration: the same link Gram integrals as `minus_r`, in plain floats."""
    from math import cos, sin

    out = np.zeros((5, 5))
    n0 = (-sin(theta), cos(theta))
    # (angle, s range, {q index: (constant vector, vector multiplying s)}) per link
    n1 = (-sin(theta + ap), cos(theta + ap))
    nm = (-sin(theta + am), cos(theta + am))
    z = (0.0, 0.0)
    links = [
        (theta, -0.5, 0.5, {2: (z, n0)}),
        (theta + ap, 0.0, 1.0, {2: ((0.5 * n0[0], 0.5 * n0[1]), n1), 4: (z, n1)}),
        (theta + am, 0.0, 1.0, {2: ((-0.5 * n0[0], -0.5 * n0[1]), (-nm[0], -nm[1])), 3: (z, (-nm[0], -nm[1]))}),
    ]
    for phi, lo, hi, var in links:
        dirs = (((cos(phi), sin(phi)), 1.0), ((-sin(phi), cos(phi)), nu))
        cols = {0: ((1.0, 0.0), z), 1: ((0.0, 1.0), z), **var}
        m0, m1, m2 = hi - lo, (hi**2 - lo**2) / 2, (hi**3 - lo**3) / 3
        for kk, (ck, lk) in cols.items():
            for ll, (cl, lv) in cols.items():
                tot = 0.0
                for d, w in dirs:
                    a0, a1 = ck[0] * d[0] + ck[1] * d[1], lk[0] * d[0] + lk[1] * d[1]
                    b0, b1 = cl[0] * d[0] + cl[1] * d[1], lv[0] * d[0] + lv[1] * d[1]
                    tot += w * (a0 * b0 * m0 + (a0 * b1 + a1 * b0) * m1 + a1 * b1 * m2)
                out[kk, ll] += tot
    return out


def qdot_numpy(nu, k, ko, gait_u):
    """Right-hand side (-R) qdot = B K (u - alpha) in NumPy, for scipy's solve_ivp; state
    (x, y, theta, am, ap, area)."""
    kmat = np.array([[k, ko], [-ko, k]])

    def f(t, y):
        a = minus_r_point(nu, 0.0, y[3], y[4])
        u = gait_u(t)
        rhs = np.zeros(5)
        rhs[3:] = kmat @ (u - y[3:5])
        loc = np.linalg.solve(a, rhs)
        c, s = np.cos(y[2]), np.sin(y[2])
        d = np.array([c * loc[0] - s * loc[1], s * loc[0] + c * loc[1], loc[2], loc[3], loc[4]])
        return np.append(d, 0.5 * (y[3] * d[4] - y[4] * d[3]))

    return f


def steady_cycle_scipy(nu, k, ko, gait_u, period, relax_cycles=10, rtol=1e-12, atol=1e-14):
    """Steady per-cycle |dx| and area by plain relaxation: scipy DOP853 from the straight shape
    for `relax_cycles` periods, then one period from placement zero."""
    from scipy.integrate import solve_ivp

    f = qdot_numpy(nu, k, ko, gait_u)
    y = np.zeros(6)
    sol = solve_ivp(f, (0, relax_cycles * period), y, method="DOP853", rtol=rtol, atol=atol)
    y = np.zeros(6)
    y[3:5] = sol.y[3:5, -1]
    t0 = relax_cycles * period
    sol = solve_ivp(f, (t0, t0 + period), y, method="DOP853", rtol=rtol, atol=atol)
    yT = sol.y[:, -1]
    return float(np.hypot(yT[0], yT[1])), float(yT[2]), float(yT[5])
