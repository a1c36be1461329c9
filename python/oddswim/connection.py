"""The local connection of the swimmer over the shape torus, its curvature, body frames, and the
reduced orientation model at nu = 1 (the paper's third open question).

The rigid motion is kinematic: zero net force and torque give the body velocity
xi = (xi_x, xi_y, theta_dot), in the frame of the central link, as ``xi = A(alpha) alpha_dot``,
A = -R_rr^-1 R_rs. Geometric-mechanics texts (Hatton and Choset) write ``xi = -A alpha_dot``: their
A is minus this one. The odd elasticity enters only through the shape equation, so A does not
depend on k or k_o.

* :func:`local_connection`, :func:`curvature`, :func:`connection_maps`: A, and the curvature
  D = dA + [A_1, A_2] (exact through jets), at shapes or over a grid, in any body frame.
* :class:`BodyFrame`: the central link's frame, the links' centroid, minimum-perturbation
  coordinates (a Poisson problem on the torus, solved by FFT), or a frame of your own.
* :func:`loop_integral`, :func:`displacement_estimate`: the integral of D over the region a
  closed shape loop encloses (counted with its winding number), against the exact per-cycle
  motion of the steady orbit.
* :func:`connection_exact`: A, D and the centroid's connection in exact rationals, at shapes
  whose sine and cosine are rational.
* :func:`rotator`: theta' = A_theta(alpha) alpha' with the shape equation: the whole motion at
  nu = 1, where the centroid does not move.

Arrays of shapes have a last axis of length 2, (alpha_m1, alpha_p1); A has shape (..., 3, 2)
(rows x, y, theta; columns alpha_m1, alpha_p1), D has shape (..., 3). Grids are indexed
[alpha_p1, alpha_m1], as :meth:`oddswim.Swimmer.det_l_grid`.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction
from typing import Callable, Optional, Tuple, Union

import numpy as np

from . import Gait, Swimmer, _axis, _core, _count, _real, _vector
from ._args import RationalLike, as_fraction, fraction_strings, from_pair

__all__ = ["BodyFrame", "ConnectionMaps", "ExactConnection", "DisplacementEstimate", "local_connection",
           "curvature", "connection_maps", "connection_exact", "loop_integral", "steady_loop",
           "displacement_estimate", "rotator", "centroid_drift", "FRAMES", "FrameLike", "main"]


def _swimmer(swimmer) -> Swimmer:
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    return swimmer


def _shapes(alpha) -> np.ndarray:
    a = np.asarray(alpha, dtype=float)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"alpha must have a last axis of length 2 (alpha_m1, alpha_p1), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"alpha must be finite, got {a[~np.isfinite(a)].ravel()[:3]}")
    return a


def _bracket(a1: np.ndarray, a2: np.ndarray) -> np.ndarray:
    """se(2)'s bracket of (..., 3) arrays: (w1 J v2 - w2 J v1, 0), J (x, y) = (-y, x)."""
    x1, y1, w1 = np.moveaxis(a1, -1, 0)
    x2, y2, w2 = np.moveaxis(a2, -1, 0)
    return np.stack([-w1 * y2 + w2 * y1, w1 * x2 - w2 * x1, np.zeros_like(x1)], axis=-1)


def _rotate(v: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """R(phi) applied to the last axis (length 2)."""
    c, s = np.cos(phi), np.sin(phi)
    return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1]], axis=-1)


def _perp(v: np.ndarray) -> np.ndarray:
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


# ----------------------------------------------------------------------------------- body frames

@dataclasses.dataclass(frozen=True)
class BodyFrame:
    """A shape-dependent body frame: its reference point ``(b_x, b_y)`` and angle ``phi``,
    relative to the central link's centre and axis.

    ``offset(alpha)`` maps shapes (..., 2) to (..., 3) values (b_x, b_y, phi), and
    ``jacobian(alpha)`` to their derivatives (..., 3, 2) in (alpha_m1, alpha_p1). The frame's
    placement is g' = g beta(alpha), so its connection is A' = Ad_{beta^-1} A + beta^-1 d beta and
    its curvature D' = Ad_{beta^-1} D. Build one with :meth:`central`, :meth:`centroid`,
    :meth:`minimum_perturbation`, or directly from two vectorised callables.
    """

    name: str
    offset: Callable[[np.ndarray], np.ndarray]
    jacobian: Callable[[np.ndarray], np.ndarray]

    @staticmethod
    def central() -> "BodyFrame":
        """The central link's frame, in which the engine works (beta = 0).

        Returns
        -------
        BodyFrame

        Raises
        ------
        It raises nothing.

        Examples
        --------
        >>> BodyFrame.central().offset(np.zeros(2)).tolist()
        [0.0, 0.0, 0.0]
        """
        return BodyFrame("central link", lambda a: np.zeros(np.shape(a)[:-1] + (3,)),
                         lambda a: np.zeros(np.shape(a)[:-1] + (3, 2)))

    @staticmethod
    def centroid() -> "BodyFrame":
        """The links' centroid, with the central link's axes: b = (e_+1 - e_-1)/6.

        Returns
        -------
        BodyFrame

        Raises
        ------
        It raises nothing.

        Examples
        --------
        >>> BodyFrame.centroid().offset(np.zeros(2)).tolist()      # straight: the central centre
        [0.0, 0.0, 0.0]
        """
        def offset(a):
            a = np.asarray(a, dtype=float)
            m, p = a[..., 0], a[..., 1]
            return np.stack([(np.cos(p) - np.cos(m)) / 6, (np.sin(p) - np.sin(m)) / 6, np.zeros_like(m)], axis=-1)

        def jacobian(a):
            a = np.asarray(a, dtype=float)
            m, p = a[..., 0], a[..., 1]
            z = np.zeros_like(m)
            rows = [np.stack([np.sin(m), -np.sin(p)], -1) / 6, np.stack([-np.cos(m), np.cos(p)], -1) / 6,
                    np.stack([z, z], -1)]
            return np.stack(rows, axis=-2)

        return BodyFrame("centroid", offset, jacobian)

    @staticmethod
    def minimum_perturbation(swimmer: Swimmer, n: int = 64) -> "BodyFrame":
        """Minimum-perturbation coordinates: per component c of (x, y, theta), the frame offset
        beta_c that minimises the mean square of A_c + grad beta_c over the torus.

        The Euler-Lagrange equation is Poisson's, laplacian beta_c = -div A_c, periodic on the
        torus; it is solved by FFT on an n x n grid of A, and beta is its Fourier series, so
        beta and its gradient are exact trigonometric polynomials at any shape. The translation
        rows use the linearised problem (Hatton and Choset's choice); the frame change itself is
        then applied exactly. docs/connection.md gives the convergence in n.

        Parameters
        ----------
        swimmer : Swimmer
        n : int
            Grid points per angle, at least 8.

        Returns
        -------
        BodyFrame

        Raises
        ------
        ValueError
            If n < 8.
        TypeError
            If swimmer is not a Swimmer.

        Examples
        --------
        >>> f = BodyFrame.minimum_perturbation(Swimmer(nu=2.0), n=16)
        >>> f.offset(np.zeros(2)).shape, f.jacobian(np.zeros((4, 2))).shape
        ((3,), (4, 3, 2))
        """
        s = _swimmer(swimmer)
        n = _count("n", n, 8)
        axis = 2 * np.pi * np.arange(n) / n
        a = connection_maps(s, axis, axis).a                  # (p1, m1, 3, 2)
        k = np.fft.fftfreq(n, 1.0 / n)
        kp, km = np.meshgrid(k, k, indexing="ij")             # axis 0: alpha_p1, axis 1: alpha_m1
        k2 = km ** 2 + kp ** 2
        k2[0, 0] = 1.0
        hat = np.fft.fft2(a, axes=(0, 1))                     # (p1, m1, 3, 2)
        beta = 1j * (km[..., None] * hat[..., 0] + kp[..., None] * hat[..., 1]) / k2[..., None]
        beta[0, 0] = 0.0
        if n % 2 == 0:                                        # the Nyquist modes have no real derivative
            beta[n // 2] = 0.0
            beta[:, n // 2] = 0.0
        coeff = beta / n ** 2                                 # (p1, m1, 3)
        # Keep the modes up to the last one above rounding: the series converges geometrically.
        size = np.abs(coeff).max(axis=-1)
        keep_k = np.abs(k) <= max(np.abs(kp[size > 1e-17 * size.max()]).max(initial=0),
                                  np.abs(km[size > 1e-17 * size.max()]).max(initial=0))
        kk = k[keep_k]
        coeff = coeff[np.ix_(keep_k, keep_k)]
        kp, km = kp[np.ix_(keep_k, keep_k)], km[np.ix_(keep_k, keep_k)]
        m = len(kk)

        def series(a, weight):
            a = np.asarray(a, dtype=float)
            pts = a.reshape(-1, 2)
            w = (coeff * weight[..., None]).reshape(m, m * 3)
            out = np.empty((len(pts), 3))
            for lo in range(0, len(pts), 4096):               # chunks bound the memory
                chunk = pts[lo:lo + 4096]
                t = (np.exp(1j * chunk[:, 1, None] * kk) @ w).reshape(-1, m, 3)   # summed over alpha_p1
                out[lo:lo + 4096] = np.einsum("pi,pic->pc", np.exp(1j * chunk[:, 0, None] * kk), t).real
            return out.reshape(a.shape[:-1] + (3,))

        ones = np.ones((m, m))
        return BodyFrame(f"minimum perturbation (n = {n})", lambda a: series(a, ones),
                         lambda a: np.stack([series(a, 1j * km), series(a, 1j * kp)], axis=-1))

    def transform(self, alpha, a: np.ndarray, d: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """The connection and curvature in this frame from the central link's.

        Parameters
        ----------
        alpha : array_like, shape (..., 2)
        a : numpy.ndarray, shape (..., 3, 2)
            A in the central link's frame.
        d : numpy.ndarray, shape (..., 3)
            D in the central link's frame.

        Returns
        -------
        a, d : numpy.ndarray
            A' = Ad_{beta^-1} A + beta^-1 d beta and D' = Ad_{beta^-1} D.

        Raises
        ------
        ValueError
            If the frame's callables return arrays of the wrong shape, or values that are not
            finite.

        Examples
        --------
        >>> a, d = np.zeros((3, 2)), np.array([1.0, 0.0, 0.0])
        >>> BodyFrame.central().transform(np.zeros(2), a, d)[1].tolist()
        [1.0, 0.0, 0.0]
        """
        alpha = np.asarray(alpha, dtype=float)
        beta = np.asarray(self.offset(alpha), dtype=float)
        jac = np.asarray(self.jacobian(alpha), dtype=float)
        if beta.shape != alpha.shape[:-1] + (3,) or jac.shape != alpha.shape[:-1] + (3, 2):
            raise ValueError(f"the frame {self.name!r} returned offsets of shape {beta.shape} and a jacobian "
                             f"of shape {jac.shape} for shapes {alpha.shape}; expected (..., 3) and (..., 3, 2)")
        if not (np.all(np.isfinite(beta)) and np.all(np.isfinite(jac))):
            raise ValueError(f"the frame {self.name!r} returned a non-finite offset or jacobian")
        b, phi = beta[..., :2], beta[..., 2]
        at = a[..., 2, :]                                     # (..., 2): A_theta's columns
        # xy rows, per column j: R(-phi) (A_xy,j + A_theta,j J b + d_j b)
        cols = np.moveaxis(a[..., :2, :], -1, -2) + at[..., None] * _perp(b)[..., None, :] \
            + np.moveaxis(jac[..., :2, :], -1, -2)
        xy = np.moveaxis(_rotate(cols, -phi[..., None]), -1, -2)
        a_new = np.concatenate([xy, (at + jac[..., 2, :])[..., None, :]], axis=-2)
        d_new = np.concatenate([_rotate(d[..., :2] + d[..., 2, None] * _perp(b), -phi), d[..., 2:]], axis=-1)
        return a_new, d_new

    def conjugate(self, alpha0, motion) -> np.ndarray:
        """A rigid motion (dx, dy, dtheta), given in the central frame at the start of a closed
        shape loop at alpha0, seen in this frame: beta0^-1 g beta0.

        Parameters
        ----------
        alpha0 : array_like, shape (2,)
        motion : array_like, shape (3,)

        Returns
        -------
        numpy.ndarray, shape (3,)

        Raises
        ------
        ValueError
            If alpha0 or motion has the wrong length.

        Examples
        --------
        >>> BodyFrame.central().conjugate([0.1, 0.2], [1.0, 2.0, 0.5]).tolist()
        [1.0, 2.0, 0.5]
        """
        b0 = np.asarray(self.offset(_vector("alpha0", alpha0, 2)), dtype=float)
        g = _vector("motion", motion, 3)
        # beta0^-1 g beta0 = (R(-phi) (R(dtheta) b + t - b), dtheta)
        t = g[:2] + _rotate(b0[:2], g[2]) - b0[:2]
        return np.array([*_rotate(t, -b0[2]), g[2]])


# ------------------------------------------------------------------------- connection, curvature

FRAMES = ("central", "centroid", "minimum-perturbation")

#: A body frame, or the name of a built-in one (``FRAMES``).
FrameLike = Union[BodyFrame, str, None]


def _frame(swimmer: Swimmer, frame: FrameLike) -> Optional[BodyFrame]:
    """A BodyFrame from a frame or a name; None for the central link's frame."""
    if frame is None or frame == "central":
        return None
    if isinstance(frame, BodyFrame):
        return frame
    if frame == "centroid":
        return BodyFrame.centroid()
    if frame == "minimum-perturbation":
        return BodyFrame.minimum_perturbation(swimmer)
    raise ValueError(f"frame must be a BodyFrame or one of {FRAMES}, got {frame!r}")



def _central(swimmer: Swimmer, alpha: np.ndarray):
    pts = alpha.reshape(-1, 2)
    a, d_a, d = _core.connection_points(swimmer._core, np.ascontiguousarray(pts))
    lead = alpha.shape[:-1]
    return a[0].reshape(lead + (3, 2)), d_a[0].reshape(lead + (3,)), d[0].reshape(lead + (3,))


def local_connection(swimmer: Swimmer, alpha, frame: FrameLike = None) -> np.ndarray:
    """The local connection A(alpha): xi = A alpha_dot, xi the body velocity in the frame.

    Parameters
    ----------
    swimmer : Swimmer
    alpha : array_like, shape (..., 2)
        Shapes (alpha_m1, alpha_p1).
    frame : BodyFrame or str, optional
        The body frame, or one of ``FRAMES`` by name (default: the central link's).

    Returns
    -------
    numpy.ndarray, shape (..., 3, 2)
        Rows (x, y, theta), columns (alpha_m1, alpha_p1).

    Raises
    ------
    ValueError
        If alpha is not finite or its last axis is not 2.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> a = local_connection(Swimmer(nu=2.0), [0.0, 0.0])
    >>> a.shape, bool(abs(a[2, 0] - a[2, 1]) < 1e-15)      # the straight shape is symmetric
    ((3, 2), True)
    """
    s, alpha = _swimmer(swimmer), _shapes(alpha)
    a, _, d = _central(s, alpha)
    f = _frame(s, frame)
    return a if f is None else f.transform(alpha, a, d)[0]


def curvature(swimmer: Swimmer, alpha, frame: FrameLike = None) -> np.ndarray:
    """The curvature D = dA + [A_1, A_2] (dA = d_{alpha_m1} A_2 - d_{alpha_p1} A_1), exact
    through jets: a small shape loop of signed area a moves the frame by a D to leading order.

    Parameters
    ----------
    swimmer : Swimmer
    alpha : array_like, shape (..., 2)
    frame : BodyFrame or str, optional
        The body frame, or one of ``FRAMES`` by name (default: the central link's). D' = Ad_{beta^-1} D.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Components (x, y, theta).

    Raises
    ------
    ValueError
        If alpha is not finite or its last axis is not 2.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> d = curvature(Swimmer(nu=2.0), [0.0, 0.0])
    >>> bool(abs(d[0] - 5 / 81) < 1e-15)                  # the exact value at the straight shape
    True
    """
    s, alpha = _swimmer(swimmer), _shapes(alpha)
    a, _, d = _central(s, alpha)
    f = _frame(s, frame)
    return d if f is None else f.transform(alpha, a, d)[1]


@dataclasses.dataclass(frozen=True)
class ConnectionMaps:
    """A, dA and D over a grid, indexed [alpha_p1, alpha_m1] as :meth:`Swimmer.det_l_grid`.

    ``a``: (n_p1, n_m1, 3, 2); ``d_a``: dA = D - [A_1, A_2] and ``curvature``: D, (n_p1, n_m1, 3);
    ``frame``: the body frame's name.
    """

    alpha_m1: np.ndarray
    alpha_p1: np.ndarray
    a: np.ndarray
    d_a: np.ndarray
    curvature: np.ndarray
    frame: str


def connection_maps(swimmer: Swimmer, alpha_m1, alpha_p1, frame: FrameLike = None) -> ConnectionMaps:
    """A, dA and D over the grid alpha_p1 x alpha_m1, computed in Rust in parallel (the sines and
    cosines once per grid line); the result does not depend on the thread count.

    Parameters
    ----------
    swimmer : Swimmer
    alpha_m1, alpha_p1 : array_like
        The grid's axes.
    frame : BodyFrame or str, optional
        The body frame, or one of ``FRAMES`` by name (default: the central link's).

    Returns
    -------
    ConnectionMaps

    Raises
    ------
    ValueError
        If an axis is empty or not finite.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> x = np.linspace(-np.pi, np.pi, 5)
    >>> m = connection_maps(Swimmer(nu=1.0), x, x)
    >>> m.curvature.shape       # dA_theta is odd under alpha -> -alpha (the reflection)
    (5, 5, 3)
    >>> bool(np.allclose(m.curvature[..., 2], -m.curvature[::-1, ::-1, 2], atol=1e-14))
    True
    """
    s = _swimmer(swimmer)
    am, ap = _axis("alpha_m1", alpha_m1), _axis("alpha_p1", alpha_p1)
    f = _frame(s, frame)
    a, d_a, d = _core.connection_grid(s._core, am, ap)
    if f is None:
        return ConnectionMaps(am, ap, a, d_a, d, BodyFrame.central().name)
    grid = np.stack(np.meshgrid(am, ap, indexing="xy"), axis=-1)
    a, d = f.transform(grid, a, d)
    return ConnectionMaps(am, ap, a, d - _bracket(a[..., 0], a[..., 1]), d, f.name)


@dataclasses.dataclass(frozen=True)
class ExactConnection:
    """A (3 x 2), dA, [A_1, A_2], D (each (x, y, theta)) and the centroid frame's translation
    rows (2 x 2), as Fractions."""

    a: tuple
    d_a: tuple
    bracket: tuple
    total: tuple
    centroid: tuple


def connection_exact(nu: RationalLike, trig_m1, trig_p1) -> ExactConnection:
    """The connection and its curvature in exact rationals, at a shape given by the sines and
    cosines of its angles. R is a polynomial in them, so a shape with rational sine and cosine
    (a Pythagorean triple) gives an exact answer.

    Parameters
    ----------
    nu : int, Fraction or str
        The drag ratio, positive.
    trig_m1, trig_p1 : pair of int, Fraction or str
        (sin, cos) of alpha_m1 and of alpha_p1, with sin^2 + cos^2 = 1 exactly.

    Returns
    -------
    ExactConnection

    Raises
    ------
    ValueError
        For a float, nu <= 0, or a pair off the unit circle.

    Examples
    --------
    >>> c = connection_exact(1, ("3/5", "4/5"), ("-12/13", "5/13"))
    >>> c.centroid                                   # isotropic drag: the centroid does not move
    ((Fraction(0, 1), Fraction(0, 1)), (Fraction(0, 1), Fraction(0, 1)))
    """
    nu = as_fraction("nu", nu)
    if nu <= 0:
        raise ValueError(f"nu must be positive, got {nu}")
    pairs = []
    for name, pair in (("trig_m1", trig_m1), ("trig_p1", trig_p1)):
        if len(pair) != 2:
            raise ValueError(f"{name} must be a pair (sin, cos), got {pair!r}")
        sin, cos = fraction_strings(as_fraction(name, pair[0]), as_fraction(name, pair[1]))
        pairs.append((sin, cos))
    a, curv, cen = _core.connection_exact(fraction_strings(nu)[0], pairs[0], pairs[1])
    table = lambda rows: tuple(tuple(from_pair(p) for p in r) for r in rows)  # noqa: E731
    d_a, bracket, total = table(curv)
    return ExactConnection(table(a), d_a, bracket, total, table(cen))


# ----------------------------------------------------------------------------- loop integrals

def steady_loop(swimmer: Swimmer, gait: Gait, n: int = 256) -> np.ndarray:
    """The shape loop of a gait's steady orbit, at n equally spaced times over one period.

    Parameters
    ----------
    swimmer : Swimmer
    gait : Gait
    n : int
        Samples, at least 8.

    Returns
    -------
    numpy.ndarray, shape (n, 2)
        The loop from its start alpha0 (the steady cycle's), the end point not repeated.

    Raises
    ------
    ValueError
        If the orbit does not close in the plane (it winds around the torus).
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> steady_loop(Swimmer(), Gait.phase_shifted(0.3, 4.0), n=16).shape
    (16, 2)
    """
    s = _swimmer(swimmer)
    orbit = s.steady_orbit(gait, n=_count("n", n, 8))
    gap = np.abs(orbit[-1, 4:] - orbit[0, 4:]).max()
    if gap > 1e-9 * (1 + np.abs(orbit[:, 4:]).max()):
        raise ValueError(f"the steady shape orbit does not close in the plane (it ends {gap:.3g} from its start): "
                         "it winds around the torus and encloses no region")
    return np.ascontiguousarray(orbit[:-1, 4:])


def loop_integral(swimmer: Swimmer, loop, frame: FrameLike = None, nodes: int = 24) -> np.ndarray:
    """The integral of D over the region a closed shape loop encloses, each point counted with
    the loop's winding number about it (counter-clockwise in (alpha_m1, alpha_p1) is positive).

    By Green's theorem it is the loop integral of F d alpha_p1, with F(a, b) the integral of
    D(s, b) over s from the loop's mean alpha_m1 to a; F is computed by Gauss-Legendre quadrature
    of D, and the loop integral by the trapezoid rule over the samples, with alpha_p1's derivative
    from the loop's Fourier series. So it integrates D itself, never A: for theta, whose D is dA,
    it checks Stokes' theorem against the exact turn. Both rules converge spectrally for a smooth
    loop.

    Parameters
    ----------
    swimmer : Swimmer
    loop : array_like, shape (n, 2)
        A smooth closed loop sampled at n >= 8 equally spaced parameter values (the end point not
        repeated), as :func:`steady_loop` gives.
    frame : BodyFrame or str, optional
        The body frame of D, or one of ``FRAMES`` by name (default: the central link's).
    nodes : int
        Gauss-Legendre nodes along each segment, at least 2.

    Returns
    -------
    numpy.ndarray, shape (3,)
        The (x, y, theta) components.

    Raises
    ------
    ValueError
        If the loop has fewer than 8 points or is not finite.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> t = 2 * np.pi * np.arange(64) / 64
    >>> loop = 1e-3 * np.stack([np.cos(t), np.sin(t)], axis=1)      # area pi 1e-6
    >>> est = loop_integral(Swimmer(nu=2.0), loop)
    >>> bool(abs(est[0] / (np.pi * 1e-6) - 5 / 81) < 1e-5)
    True
    """
    s = _swimmer(swimmer)
    frame = _frame(s, frame)
    loop = _shapes(loop)
    if loop.ndim != 2 or len(loop) < 8:
        raise ValueError(f"loop must be an (n, 2) array with n >= 8, got shape {loop.shape}")
    nodes = _count("nodes", nodes, 2)
    n = len(loop)
    k = np.fft.fftfreq(n, 1.0 / n)
    if n % 2 == 0:
        k[n // 2] = 0.0
    db = np.fft.ifft(1j * k * np.fft.fft(loop[:, 1])).real          # d alpha_p1 / d tau, tau in [0, 2 pi)
    base = loop[:, 0].mean()
    x, w = np.polynomial.legendre.leggauss(nodes)
    half = (loop[:, 0] - base) / 2                                   # (n,)
    pts = np.empty((n, nodes, 2))
    pts[..., 0] = base + half[:, None] * (x + 1)
    pts[..., 1] = loop[:, 1, None]
    d = curvature(s, pts, frame)                                     # (n, nodes, 3)
    f = np.einsum("j,ijc->ic", w, d) * half[:, None]                 # F at each sample
    return (2 * np.pi / n) * np.einsum("ic,i->c", f, db)


@dataclasses.dataclass(frozen=True)
class DisplacementEstimate:
    """The integral of D over a gait's steady shape loop against the exact per-cycle motion.

    ``estimate`` and ``exact`` are (dx, dy, dtheta) in ``frame``'s body frame at the cycle's start;
    ``error`` = estimate - exact; ``area`` the loop's signed area; ``cycle`` the steady cycle.
    """

    frame: str
    estimate: np.ndarray
    exact: np.ndarray
    error: np.ndarray
    area: float
    cycle: object


def displacement_estimate(swimmer: Swimmer, gait: Gait, frame: FrameLike = None,
                          n: int = 256) -> DisplacementEstimate:
    """Estimate a gait's per-cycle motion from the curvature, as the geometric-locomotion
    literature does, and compare it with the exact motion on the steady orbit.

    The estimate is exact to second order in the loop's size; the remainder is of third order.
    Minimum-perturbation coordinates make the connection, and so the remainder, small.

    Parameters
    ----------
    swimmer : Swimmer
    gait : Gait
    frame : BodyFrame or str, optional
        The body frame, or one of ``FRAMES`` by name (default: the central link's).
    n : int
        Samples of the loop, at least 8.

    Returns
    -------
    DisplacementEstimate

    Raises
    ------
    ValueError
        If the steady shape orbit winds around the torus, or n < 8.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> e = displacement_estimate(Swimmer(nu=2.0), Gait.phase_shifted(0.1, 4.0), n=64)
    >>> bool(abs(e.error[2]) < 1e-12), bool(abs(e.error[0]) < 0.05 * abs(e.exact[0]))
    (True, True)
    """
    s = _swimmer(swimmer)
    frame = _frame(s, frame) or BodyFrame.central()
    loop = steady_loop(s, gait, n)
    cyc = s.steady_cycle(gait)
    exact = frame.conjugate(cyc.alpha0, [cyc.dx, cyc.dy, cyc.dtheta])
    est = loop_integral(s, loop, frame)
    return DisplacementEstimate(frame.name, est, exact, est - exact, cyc.area, cyc)


# ------------------------------------------------------------------------------- the rotator

def rotator(swimmer: Swimmer, gait: Gait, t_end: float, y0=None, method: str = "dopri", steps: int = 2000,
            rtol: float = 1e-12, atol: float = 1e-14, t_eval=None) -> Tuple[np.ndarray, np.ndarray]:
    """The reduced orientation model theta' = A_theta(alpha) alpha', alpha' = S(alpha)(u - alpha).

    At nu = 1 the links' centroid does not move, so this three-dimensional system is the whole
    motion: the answer to the paper's question of a reduced model for the orientation alone. At
    any nu it is exact for theta, since SE(2)'s rotations commute.

    Parameters
    ----------
    swimmer : Swimmer
    gait : Gait
    t_end : float
        Positive.
    y0 : array_like, shape (3,), optional
        (theta, alpha_m1, alpha_p1) at t = 0 (default: zero).
    method : {"dopri", "rk4"}
        As :meth:`Swimmer.simulate`.
    steps : int
        RK4's steps per period.
    rtol, atol : float
        Dormand-Prince's tolerances.
    t_eval : array_like, optional
        Non-decreasing times in [0, t_end].

    Returns
    -------
    t : numpy.ndarray, shape (n,)
    y : numpy.ndarray, shape (n, 3)
        Rows (theta, alpha_m1, alpha_p1).

    Raises
    ------
    ValueError
        For a t_end that is not positive, an unknown method, bad tolerances or times.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> gait = Gait.fourier(4.0, [[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.0, 0.0]]])
    >>> s = Swimmer(nu=1.0, ko=0.6)
    >>> t, y = rotator(s, gait, 2.0, t_eval=[2.0])
    >>> _, q = s.simulate(gait, 2.0, t_eval=[2.0])
    >>> bool(abs(y[-1, 0] - q[-1, 2]) < 1e-10)
    True
    """
    s = _swimmer(swimmer)
    t_end = _real("t_end", t_end)         # the core checks that it is positive and finite
    y0 = np.zeros(3) if y0 is None else _vector("y0", y0, 3)
    m = s._method(method, steps, rtol, atol)
    times = None if t_eval is None else _axis("t_eval", t_eval)
    return _core.rotator(s._core, Swimmer._gait(gait)._args(), t_end, y0, m, times)


def centroid_drift(nu: float, n: int = 64) -> float:
    """The largest entry of the centroid frame's translation rows over an n x n grid of the
    torus: zero to rounding at nu = 1, and how it grows with nu - 1.

    Parameters
    ----------
    nu : float
        Positive.
    n : int
        Grid points per angle, at least 4.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If nu is not positive or n < 4.

    Examples
    --------
    >>> centroid_drift(1.0, n=8) < 1e-14, centroid_drift(2.0, n=8) > 1e-2
    (True, True)
    """
    axis = 2 * np.pi * np.arange(_count("n", n, 4)) / n
    m = connection_maps(Swimmer(nu=_real("nu", nu)), axis, axis, BodyFrame.centroid())
    return float(np.abs(m.a[..., :2, :]).max())


# ------------------------------------------------------------------------------------ the CLI


def add_arguments(ap) -> None:
    """The options of ``oddswim curvature``."""
    ap.add_argument("--nu", type=float, default=2.0, help="drag ratio (default: %(default)s)")
    ap.add_argument("--grid", type=int, default=512, help="points per angle on [-pi, pi) (default: %(default)s)")
    ap.add_argument("--frame", choices=FRAMES, default="central", help="body frame (default: %(default)s)")
    ap.add_argument("--out", required=True, help="the .npz file: alpha_m1, alpha_p1, a, d_a, curvature")
    ap.add_argument("--figure", help="also draw the three maps into this image file")


def run_cli(args) -> int:
    """``oddswim curvature``: the connection and curvature maps to an .npz file; exit status 2 for
    bad input."""
    import sys

    try:
        if args.grid < 8:
            raise ValueError(f"--grid must be at least 8, got {args.grid}")
        s = Swimmer(nu=args.nu)
        axis = np.linspace(-np.pi, np.pi, args.grid, endpoint=False)
        m = connection_maps(s, axis, axis, args.frame)
    except (ValueError, TypeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    np.savez(args.out, alpha_m1=m.alpha_m1, alpha_p1=m.alpha_p1, a=m.a, d_a=m.d_a, curvature=m.curvature,
             frame=m.frame, nu=args.nu)
    if args.figure:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(13, 3.8), layout="constrained")
        for c, ax in enumerate(fig.subplots(1, 3)):
            lim = float(np.abs(m.curvature[..., c]).max()) or 1.0
            mesh = ax.pcolormesh(axis, axis, m.curvature[..., c], cmap="RdBu_r", vmin=-lim, vmax=lim, shading="nearest")
            fig.colorbar(mesh, ax=ax)
            ax.set(xlabel="alpha_m1", ylabel="alpha_p1", aspect="equal", title=f"D_{'xyt'[c]}, nu = {args.nu:g}, {m.frame}")
        fig.savefig(args.figure, dpi=120)
    print(f"wrote {args.out} ({args.grid} x {args.grid}, {m.frame} frame)", file=sys.stderr)
    return 0


def main(argv=None) -> int:
    """``oddswim curvature`` as a program.

    Parameters
    ----------
    argv : list of str, optional
        The arguments (default: the command line's).

    Returns
    -------
    int
        The exit status: 0, or 2 for bad input.

    Raises
    ------
    SystemExit
        From argparse, for unknown options.

    Examples
    --------
    >>> import os, tempfile
    >>> path = os.path.join(tempfile.mkdtemp(), "maps.npz")
    >>> main(["--grid", "8", "--out", path]), sorted(np.load(path).files)[:3]
    (0, ['a', 'alpha_m1', 'alpha_p1'])
    """
    import argparse

    ap = argparse.ArgumentParser(prog="oddswim curvature", description="The local connection A and its curvature "
                                 "D = dA + [A_1, A_2] over the shape torus, in a body frame, written to an .npz file.",
                                 epilog="Example: oddswim curvature --nu 2 --frame minimum-perturbation --out maps.npz "
                                        "--figure maps.png")
    add_arguments(ap)
    return run_cli(ap.parse_args(argv))
