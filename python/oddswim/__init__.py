"""oddswim: geometric control of the odd-elastic Purcell three-link microswimmer.

Conventions (see README):

* Configurations are ``q = (x, y, theta, alpha_m1, alpha_p1)`` in Appendix A coordinates: the rear
  link points along ``theta + alpha_m1`` and the front link along ``theta + alpha_p1``.
* Units are Appendix A's: ``xi = L0 = L = 1``, so ``nu = eta / xi`` is the only drag parameter.
* :meth:`Swimmer.resistance` is Appendix A's grand resistance matrix, negative definite.
* The control fields are in the physical sign, ``(f1 f2) = (-R)^{-1} B K``, so that
  ``(-R) qdot = B K (u - alpha)`` relaxes the shape towards the rest angles ``u``.
  Appendix A's sign flips ``f1``, ``f2`` and every odd-degree bracket; ``det L``, spans and
  singular values do not change.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Optional

import dataclasses
import math

import numpy as np

from . import _core
from ._args import ArgumentTypeError, RationalLike, _count, _floats, _real, as_fraction, fraction_strings, from_pair
from .gait import Gait, PiecewiseLinear, SteadyCycle, Transient

__all__ = ["Swimmer", "Gait", "PiecewiseLinear", "ArgumentTypeError", "structure", "cost", "certify", "SteadyCycle", "Transient", "SigmaCurve", "SigmaCurves", "det_l_straight_exact", "BRACKET_COLUMNS", "__version__"]
__version__: str = _core.__version__

#: Column labels of :meth:`Swimmer.bracket_matrix` (degree 4 uses all nine).
BRACKET_COLUMNS: tuple[str, ...] = tuple(_core.bracket_column_names())


# Points per call when det_l_grid reports progress.
_GRID_BLOCK = 1_000_000


def _vector(name: str, value, n: int) -> np.ndarray:
    arr = _floats(name, value)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got shape {arr.shape}")
    # A few entries: the Python test is several times faster than np.isfinite's ufunc call.
    if not all(map(math.isfinite, arr.tolist())):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    # The binding reads the entries through the array's strides: no contiguous copy is needed.
    return arr


def _axis(name: str, value) -> np.ndarray:
    arr = _floats(name, value)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got shape {arr.shape}")
    if arr.size == 0:
        raise ValueError(f"{name} must not be empty")
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)][0]
        raise ValueError(f"{name} must be finite, got {bad}")
    return np.ascontiguousarray(arr)


@dataclasses.dataclass(frozen=True)
class SigmaCurve:
    """One closed component of Sigma with the certificate at every point.

    points: (m, 2) shapes (alpha_m1, alpha_p1), wrapped to [-pi, pi); det_l: (m,) residuals in
    double-double; grad_norm: (m,) |grad det L|; sv3, sv4: (m, 5) singular values of the degree-3
    and degree-4 families, largest first.
    """

    points: np.ndarray
    det_l: np.ndarray
    grad_norm: np.ndarray
    sv3: np.ndarray
    sv4: np.ndarray
    closed: bool

    def __len__(self) -> int:
        return len(self.points)


class SigmaCurves(list):
    """The traced curves of Sigma, with the certificate over all of them:

    min_rel_sv4 (minimum of s5/s1 of the degree-4 family) and argmin_sv4 where it is attained,
    max_rel_sv3 (maximum of s5/s1 of the degree-3 family), rank_drops ((r, 2) points where the
    degree-4 family loses rank, s5/s1 < 1e-8), grid (the seeding resolution).
    """

    min_rel_sv4: float
    argmin_sv4: np.ndarray
    max_rel_sv3: float
    rank_drops: np.ndarray
    grid: int

    @property
    def n_points(self) -> int:
        return sum(len(c) for c in self)


class Swimmer:
    """The odd-elastic three-link swimmer.

    Parameters
    ----------
    nu : float
        Drag ratio ``eta / xi > 0`` (``nu = 1`` is isotropic drag).
    k : float
        Joint stiffness, ``k > 0``.
    ko : float
        Odd modulus (any finite value); ``chi = ko / k``.
    """

    __slots__ = ("_core",)

    def __init__(self, nu: float = 2.0, k: float = 1.0, ko: float = 0.0) -> None:
        self._core = _core.Swimmer(_real("nu", nu), _real("k", k), _real("ko", ko))

    nu = property(lambda self: self._core.nu, doc="Drag ratio eta/xi.")
    k = property(lambda self: self._core.k, doc="Joint stiffness.")
    ko = property(lambda self: self._core.ko, doc="Odd modulus.")
    chi = property(lambda self: self._core.ko / self._core.k, doc="chi = ko / k.")

    def __repr__(self) -> str:
        return f"Swimmer(nu={self.nu!r}, k={self.k!r}, ko={self.ko!r})"

    def resistance(self, q) -> np.ndarray:
        """Appendix A's grand resistance matrix R(q), symmetric negative definite.

        Parameters
        ----------
        q : array_like, shape (5,)
            The configuration (x, y, theta, alpha_m1, alpha_p1).

        Returns
        -------
        numpy.ndarray, shape (5, 5)

        Raises
        ------
        ValueError
            If q does not hold five finite numbers.

        Examples
        --------
        >>> import numpy as np
        >>> r = Swimmer(nu=2.0).resistance(np.zeros(5))
        >>> r.shape, bool(np.allclose(r, r.T)), bool(np.all(np.linalg.eigvalsh(r) < 0))
        ((5, 5), True, True)
        """
        return self._core.resistance(_vector("q", q, 5))

    def resistance_quadrature(self, q, n: int = 4) -> np.ndarray:
        """R(q) assembled independently, from eq. (Rassembly) by n-point Gauss-Legendre quadrature.

        The integrands are polynomials of degree 2 in the arclength, so n >= 2 is exact: this is
        the independent check of :meth:`resistance`.

        Parameters
        ----------
        q : array_like, shape (5,)
            The configuration (x, y, theta, alpha_m1, alpha_p1).
        n : int
            Gauss-Legendre points per link, at least 1.

        Returns
        -------
        numpy.ndarray, shape (5, 5)

        Raises
        ------
        ValueError
            If q does not hold five finite numbers, or n < 1.

        Examples
        --------
        >>> import numpy as np
        >>> sw, q = Swimmer(nu=3.0), np.array([0.1, -0.2, 0.4, 0.7, -1.1])
        >>> bool(np.allclose(sw.resistance_quadrature(q, n=3), sw.resistance(q), rtol=0, atol=1e-13))
        True
        """
        return self._core.resistance_quadrature(_vector("q", q, 5), _count("n", n, 1))

    def control_fields(self, q) -> np.ndarray:
        """The control fields f1 and f2 at q, in the physical sign: (f1 f2) = (-R)^-1 B K.

        Parameters
        ----------
        q : array_like, shape (5,)
            The configuration (x, y, theta, alpha_m1, alpha_p1).

        Returns
        -------
        numpy.ndarray, shape (5, 2)
            Columns f1 and f2.

        Raises
        ------
        ValueError
            If q does not hold five finite numbers.

        Examples
        --------
        >>> Swimmer().control_fields([0, 0, 0, 0.3, -0.2]).shape
        (5, 2)
        """
        return self._core.control_fields(_vector("q", q, 5))

    def drift(self, q) -> np.ndarray:
        """The drift f0(q) = -(alpha_m1 f1 + alpha_p1 f2): the relaxation of the shape at zero input.

        Parameters
        ----------
        q : array_like, shape (5,)
            The configuration (x, y, theta, alpha_m1, alpha_p1).

        Returns
        -------
        numpy.ndarray, shape (5,)

        Raises
        ------
        ValueError
            If q does not hold five finite numbers.

        Examples
        --------
        >>> import numpy as np
        >>> bool(np.all(Swimmer().drift(np.zeros(5)) == 0))  # the straight shape is at rest
        True
        """
        return self._core.drift(_vector("q", q, 5))

    def bracket_matrix(self, alpha, degree: int = 3, method: str = "jet", order: int = 8,
                       step: float | None = None) -> np.ndarray:
        """The bracket family at the shape ``alpha`` (theta = 0), as columns.

        Degree 2 gives (5, 3): f1, f2, [f1,f2]; degree 3 gives (5, 5), adding [f1,[f1,f2]] and
        [f2,[f1,f2]]; degree 4 gives (5, 9), adding the four brackets [f_i,[f_j,[f1,f2]]] in the
        order of ``BRACKET_COLUMNS``.

        Parameters
        ----------
        alpha : array_like, shape (2,)
            The shape (alpha_m1, alpha_p1), in radians.
        degree : int
            2, 3 or 4.
        method : {"jet", "fd"}
            ``"jet"`` differentiates exactly with Taylor jets; ``"fd"`` by central differences.
        order : int
            The order of the central differences (2, 4, 6 or 8); only for ``method="fd"``.
        step : float, optional
            The difference step (default: one balancing truncation against rounding).

        Returns
        -------
        numpy.ndarray, shape (5, 3), (5, 5) or (5, 9)

        Raises
        ------
        ValueError
            For a method other than "jet" or "fd", a degree outside 2-4, an order outside 2-8, or
            a shape that is not two finite numbers.

        Examples
        --------
        >>> import numpy as np
        >>> sw = Swimmer(nu=2.0, k=1.0, ko=0.5)
        >>> jet = sw.bracket_matrix([0.4, -0.3], degree=4)
        >>> fd = sw.bracket_matrix([0.4, -0.3], degree=4, method="fd", order=8)
        >>> jet.shape, bool(np.abs(jet - fd).max() < 1e-8 * np.abs(jet).max())
        ((5, 9), True)
        """
        if method not in ("jet", "fd"):
            raise ValueError(f'method must be "jet" or "fd", got {method!r}')
        if step is not None:
            step = _real("step", step)
        return self._core.bracket_matrix(_vector("alpha", alpha, 2), _count("degree", degree, 0), method,
                                         _count("order", order, 0), step)

    def det_l(self, alpha) -> float:
        """det L(alpha) = det(f1, f2, [f1,f2], [f1,[f1,f2]], [f2,[f1,f2]]); it does not depend on theta.

        Parameters
        ----------
        alpha : array_like, shape (2,)
            The shape (alpha_m1, alpha_p1), in radians.

        Returns
        -------
        float

        Raises
        ------
        ValueError
            If alpha is not two finite numbers.

        Examples
        --------
        >>> from fractions import Fraction
        >>> sw = Swimmer(nu=2.0, k=1.0, ko=0.6)
        >>> exact = det_l_straight_exact(2, 1, "3/5")     # the straight shape, in rationals
        >>> abs(sw.det_l([0.0, 0.0]) - float(exact)) < 1e-9 * float(exact)
        True
        """
        return self._core.det_l(_vector("alpha", alpha, 2))

    def det_l_gradient(self, alpha) -> tuple[float, np.ndarray]:
        """det L and its exact gradient in (alpha_m1, alpha_p1), from order-3 jets.

        Parameters
        ----------
        alpha : array_like, shape (2,)
            The shape (alpha_m1, alpha_p1), in radians.

        Returns
        -------
        value : float
        gradient : numpy.ndarray, shape (2,)

        Raises
        ------
        ValueError
            If alpha is not two finite numbers.

        Examples
        --------
        >>> sw = Swimmer(nu=3.0)
        >>> value, grad = sw.det_l_gradient([0.5, 0.2])
        >>> h = 1e-6
        >>> fd = (sw.det_l([0.5 + h, 0.2]) - sw.det_l([0.5 - h, 0.2])) / (2 * h)
        >>> bool(abs(grad[0] - fd) < 1e-6 * abs(grad).max())
        True
        """
        return self._core.det_l_gradient(_vector("alpha", alpha, 2))

    def det_l_dd(self, alpha) -> tuple[float, float]:
        """det L in double-double arithmetic, as its two words (hi, lo): about 32 digits, for the sign
        of det L where f64 cannot resolve it.

        Parameters
        ----------
        alpha : array_like, shape (2,)
            The shape (alpha_m1, alpha_p1), in radians.

        Returns
        -------
        hi, lo : float
            det L = hi + lo, with abs(lo) at most half an ulp of hi.

        Raises
        ------
        ValueError
            If alpha is not two finite numbers.

        Examples
        --------
        >>> sw = Swimmer(nu=2.0)
        >>> hi, lo = sw.det_l_dd([0.3, 0.1])
        >>> abs(hi - sw.det_l([0.3, 0.1])) <= 1e-12 * abs(hi)
        True
        """
        return self._core.det_l_dd(_vector("alpha", alpha, 2))

    def det_l_grid(self, alpha_m1, alpha_p1, progress: Optional[bool] = None,
                   reference: bool = False) -> np.ndarray:
        """det L on a grid of shapes, in parallel with the GIL released.

        Entry [i, j] is at (alpha_m1[j], alpha_p1[i]). The values are the same point by point for
        any number of threads and with or without the progress bar. By default a vectorised kernel
        computes 8 shapes at once (AVX-512 or AVX2, chosen at run time); ``reference=True`` runs the
        generic code of :meth:`det_l` instead, bit for bit equal to it and about 10x slower. The two
        agree to about 1e-13 of max|det L| (the kernel rounds in a different order).

        Parameters
        ----------
        alpha_m1, alpha_p1 : array_like
            The grid's axes: one-dimensional, non-empty, finite.
        progress : bool, optional
            Show a progress bar (default: for grids of more than 4 million points).
        reference : bool
            Use the generic code rather than the vectorised kernel.

        Returns
        -------
        numpy.ndarray, shape (len(alpha_p1), len(alpha_m1))

        Raises
        ------
        ValueError
            If an axis is empty, not one-dimensional or not finite, or reference is not a bool.

        Examples
        --------
        >>> import numpy as np
        >>> sw, axis = Swimmer(nu=2.0), np.linspace(-np.pi, np.pi, 5)
        >>> grid = sw.det_l_grid(axis, axis)
        >>> grid.shape, bool(abs(grid[1, 3] - sw.det_l([axis[3], axis[1]])) < 1e-12 * abs(grid).max())
        ((5, 5), True)
        """
        am, ap = _axis("alpha_m1", alpha_m1), _axis("alpha_p1", alpha_p1)
        if not isinstance(reference, (bool, np.bool_)):
            raise ValueError(f"reference must be True or False, got {reference!r}")
        if progress is None:
            progress = am.size * ap.size > 4_000_000
        if not progress:
            return self._core.det_l_grid(am, ap, bool(reference))
        from tqdm import tqdm

        out = np.empty((ap.size, am.size))
        rows = max(1, _GRID_BLOCK // am.size)
        for i in tqdm(range(0, ap.size, rows), desc="det L", unit="block"):
            out[i:i + rows] = self._core.det_l_grid(am, ap[i:i + rows], bool(reference))
        return out

    def sigma_point(self, a, b, tol: float = 0.0) -> np.ndarray:
        """A point of Sigma = {det L = 0} by bisection on the segment from shape ``a`` to ``b``.

        Signs near zero are resolved in double-double. The residual and gradient are available from
        :meth:`sigma_point_info`.

        Parameters
        ----------
        a, b : array_like, shape (2,)
            The ends of the segment; det L must differ in sign there.
        tol : float
            The length of the final bracket (0: down to the resolution of f64).

        Returns
        -------
        numpy.ndarray, shape (2,)

        Raises
        ------
        ValueError
            If det L has the same sign at both ends, or tol is negative or not finite.

        Examples
        --------
        >>> import numpy as np
        >>> sw = Swimmer(nu=2.0)
        >>> alpha = sw.sigma_point([0.0, 0.0], [np.pi, np.pi])
        >>> abs(sw.det_l(alpha)) < 1e-10 * abs(sw.det_l([0.0, 0.0]))
        True
        """
        return self.sigma_point_info(a, b, tol)[0]

    def sigma_point_info(self, a, b, tol: float = 0.0) -> tuple[np.ndarray, float, float]:
        """:meth:`sigma_point`, with the det L residual (in double-double) and |grad det L| there.

        Parameters
        ----------
        a, b : array_like, shape (2,)
            The ends of the segment; det L must differ in sign there.
        tol : float
            The length of the final bracket (0: down to the resolution of f64).

        Returns
        -------
        alpha : numpy.ndarray, shape (2,)
        residual : float
        gradient_norm : float

        Raises
        ------
        ValueError
            If det L has the same sign at both ends, or tol is negative or not finite.

        Examples
        --------
        >>> import numpy as np
        >>> alpha, residual, gradient = Swimmer(nu=2.0).sigma_point_info([0, 0], [np.pi, np.pi])
        >>> gradient > 0
        True
        """
        tol = _real("tol", tol)
        if not np.isfinite(tol) or tol < 0:
            raise ValueError(f"tol must be a non-negative finite number, got {tol}")
        return self._core.sigma_point(_vector("a", a, 2), _vector("b", b, 2), tol)

    def trace_sigma(self, grid: int = 256) -> "SigmaCurves":
        """Trace the whole nodal set Sigma of det L on the shape torus.

        Seeds come from the sign changes of a periodic ``grid`` x ``grid`` det L map; every crossing
        is refined onto Sigma by Newton's method along the exact gradient (bisection as a fallback),
        and the crossings are joined into closed curves. At every point the singular values of the
        degree-3 and degree-4 families are computed.

        Parameters
        ----------
        grid : int
            The seed map's size per axis.

        Returns
        -------
        SigmaCurves
            A list of :class:`SigmaCurve`, with the certificate summary as attributes.

        Raises
        ------
        ValueError
            If grid is too small to resolve the torus.

        Examples
        --------
        >>> curves = Swimmer(nu=2.0).trace_sigma(grid=64)
        >>> len(curves) > 0 and curves.min_rel_sv4 > 0    # rank 5 at degree 4 along all of Sigma
        True
        """
        d = self._core.trace_sigma(_count("grid", grid, 0))
        curves = SigmaCurves(SigmaCurve(**c) for c in d["curves"])
        curves.min_rel_sv4 = d["min_rel_sv4"]
        curves.argmin_sv4 = np.asarray(d["argmin_sv4"])
        curves.max_rel_sv3 = d["max_rel_sv3"]
        curves.rank_drops = d["rank_drops"]
        curves.grid = d["grid"]
        return curves

    # ------------------------------------------------------------ nonlinear simulation

    @staticmethod
    def _gait(gait) -> Gait:
        if not isinstance(gait, Gait):
            raise ValueError(f"gait must be an oddswim.Gait, got {type(gait).__name__}")
        return gait

    @staticmethod
    def _method(method: str, steps: int, rtol: float, atol: float):
        if method not in ("dopri", "rk4"):
            raise ValueError(f'method must be "dopri" or "rk4", got {method!r}')
        return method, _count("steps", steps, 1), _real("rtol", rtol), _real("atol", atol)

    def simulate(self, gait: "Gait | PiecewiseLinear", t_end: float, q0=None, method: str = "dopri", steps: int = 2000,
                 rtol: float = 1e-12, atol: float = 1e-14, t_eval=None, progress: Optional[bool] = None):
        """Integrate (-R) qdot = B K (u(t) - alpha) from q0 to t_end.

        With ``t_eval`` the integration stops exactly at each requested time; otherwise every step
        end is returned. Runs longer than 200 periods show a progress bar.

        Parameters
        ----------
        gait : Gait or PiecewiseLinear
            The rest angles u(t).
        t_end : float
            The final time, positive.
        q0 : array_like, shape (5,), optional
            The initial configuration (default: the straight shape at rest at the origin).
        method : {"dopri", "rk4"}
            Adaptive Dormand-Prince 5(4), or RK4 with ``steps`` fixed steps per period.
        steps : int
            RK4's steps per gait period.
        rtol, atol : float
            Dormand-Prince's tolerances.
        t_eval : array_like, optional
            Non-decreasing times in [0, t_end].
        progress : bool, optional
            Show a progress bar (default: for runs longer than 200 periods).

        Returns
        -------
        t : numpy.ndarray, shape (n,)
        q : numpy.ndarray, shape (n, 5)

        Raises
        ------
        ValueError
            For a gait of another type, a t_end that is not positive and finite or spans more than
            1e8 periods, an unknown method, or bad tolerances or times.

        Examples
        --------
        >>> import numpy as np
        >>> gait = Gait.phase_shifted(eps=0.3, omega=4.0)
        >>> t, q = Swimmer(nu=2.0).simulate(gait, 2 * gait.period, t_eval=[0.0, gait.period])
        >>> t.tolist() == [0.0, gait.period], q.shape
        (True, (2, 5))
        """
        control = gait if isinstance(gait, PiecewiseLinear) else self._gait(gait)
        t_end = _real("t_end", t_end)
        if not np.isfinite(t_end) or t_end <= 0:
            raise ValueError(f"t_end must be positive and finite, got {t_end}")
        q0 = np.zeros(5) if q0 is None else _vector("q0", q0, 5)
        m = self._method(method, steps, rtol, atol)
        if t_eval is not None:
            t_eval = _axis("t_eval", t_eval)
        if isinstance(control, PiecewiseLinear):
            return _core.simulate_piecewise(self._core, control.times, control.values, t_end, q0, m, t_eval)
        n_periods = t_end / control.period
        if n_periods > 1e8:
            raise ValueError(f"t_end = {t_end} spans {n_periods:.3g} periods of the gait (omega = {control.omega}): "
                             "more than 1e8, too many to integrate")
        if progress is None:
            progress = n_periods > 200
        if not progress:
            return self._core.simulate(control._args(), t_end, q0, m, t_eval)
        return self._simulate_chunked(control, t_end, q0, m, t_eval)

    def _simulate_chunked(self, gait, t_end, q0, m, t_eval):
        # Chunks of 50 periods; each restarts from the last state with the gait's phase shifted.
        from tqdm import tqdm

        edges = np.append(np.arange(0.0, t_end, 50 * gait.period), t_end)
        if t_eval is None:
            ts, qs = [np.zeros(1)], [q0[None, :]]
        else:
            zeros = int(np.sum(t_eval == 0))
            ts, qs = [np.zeros(zeros)], [np.repeat(q0[None, :], zeros, axis=0)]
        q = q0
        for a, b in tqdm(list(zip(edges[:-1], edges[1:])), desc="simulate", unit="chunk"):
            shifted = Gait(gait.omega, *_phase_shift(gait, a))
            if t_eval is None:
                t, qq = self._core.simulate(shifted._args(), b - a, q, m, None)
                ts.append(t[1:] + a)
                qs.append(qq[1:])
            else:
                req = t_eval[(t_eval > a) & (t_eval <= b)]
                sub = np.append(req - a, b - a)  # the chunk end carries the state on
                t, qq = self._core.simulate(shifted._args(), b - a, q, m, sub)
                ts.append(req)
                qs.append(qq[: len(req)])
            q = qq[-1]
        return np.concatenate(ts), np.concatenate(qs)

    def steady_cycle(self, gait: Gait, method: str = "spectral", steps: int = 2000, rtol: float = 1e-12,
                     atol: float = 1e-14) -> SteadyCycle:
        """The steady periodic orbit of a gait and its per-cycle statistics.

        ``method="spectral"`` solves for the periodic orbit directly, by Fourier collocation with
        Newton's method, and doubles the nodes until the orbit's Fourier series is resolved to 1e-13
        of its size; its ``fixed_point_residual`` is then that series' tail, a bound of the
        truncation error. Beyond 129 nodes it gives way to ``"dopri"`` at rtol 1e-12, and the
        result's ``method`` says so. ``"dopri"`` and ``"rk4"`` integrate in time instead: Newton on
        the one-period shape map, then one period for the statistics. The methods agree to about
        1e-13 relative on smooth gaits; collocation is about ten times faster.

        Parameters
        ----------
        gait : Gait
        method : {"spectral", "dopri", "rk4"}
        steps : int
            RK4's steps per period.
        rtol, atol : float
            Dormand-Prince's tolerances.

        Returns
        -------
        SteadyCycle

        Raises
        ------
        ValueError
            For a gait of another type, an unknown method or bad tolerances.

        Examples
        --------
        >>> gait = Gait.phase_shifted(eps=0.3, omega=4.0)
        >>> spectral = Swimmer(nu=2.0).steady_cycle(gait)
        >>> stepped = Swimmer(nu=2.0).steady_cycle(gait, method="dopri")
        >>> abs(spectral.dx - stepped.dx) < 1e-10 * abs(spectral.dx)
        True
        """
        gait = self._gait(gait)
        return SteadyCycle._from(self._core.steady_cycle(gait._args(), self._steady_method(method, steps, rtol, atol)))

    def _steady_method(self, method: str, steps: int, rtol: float, atol: float):
        if method not in ("spectral", "dopri", "rk4"):
            raise ValueError(f'method must be "spectral", "dopri" or "rk4", got {method!r}')
        # steps, rtol and atol are checked whatever the method, though collocation uses none of them.
        m = self._method("dopri" if method == "spectral" else method, steps, rtol, atol)
        return (method,) + m[1:]

    def steady_orbit(self, gait: Gait, n: int = 256, method: str = "spectral", steps: int = 2000,
                     rtol: float = 1e-12, atol: float = 1e-14) -> np.ndarray:
        """The steady orbit over one period at n + 1 equally spaced times, from placement 0.

        By collocation every row comes from the orbit's Fourier series, the placement by exact
        term-by-term integration; time stepping samples one integrated period.

        Parameters
        ----------
        gait : Gait
        n : int
            Intervals over the period.
        method : {"spectral", "dopri", "rk4"}
            As for :meth:`steady_cycle`.
        steps : int
            RK4's steps per period.
        rtol, atol : float
            Dormand-Prince's tolerances.

        Returns
        -------
        numpy.ndarray, shape (n + 1, 6)
            Rows (t, x, y, theta, alpha_m1, alpha_p1).

        Raises
        ------
        ValueError
            For a gait of another type, n < 1, an unknown method or bad tolerances.

        Examples
        --------
        >>> orbit = Swimmer().steady_orbit(Gait.phase_shifted(eps=0.3, omega=4.0), n=8)
        >>> orbit.shape, orbit[0, 1:4].tolist()
        ((9, 6), [0.0, 0.0, 0.0])
        """
        gait = self._gait(gait)
        return self._core.steady_orbit(gait._args(), self._steady_method(method, steps, rtol, atol),
                                       _count("n", n, 1))

    def transient(self, gait: Gait, cycles: int = 20, method: str = "dopri", steps: int = 2000,
                  rtol: float = 1e-12, atol: float = 1e-14) -> Transient:
        """The start-up transient from the straight shape at rest, over ``cycles`` periods.

        Parameters
        ----------
        gait : Gait
        cycles : int
            Periods to integrate, at least 1.
        method : {"dopri", "rk4"}
        steps : int
            RK4's steps per period.
        rtol, atol : float
            Dormand-Prince's tolerances.

        Returns
        -------
        Transient
            The placements at each period's end, the one-time rotation and displacement, and the
            cycles it takes to converge.

        Raises
        ------
        ValueError
            For a gait of another type, cycles < 1, an unknown method or bad tolerances.

        Examples
        --------
        >>> tr = Swimmer().transient(Gait.phase_shifted(eps=0.3, omega=4.0), cycles=10)
        >>> len(tr.placements)     # one per period's end
        10
        """
        gait = self._gait(gait)
        d = self._core.transient(gait._args(), _count("cycles", cycles, 1), self._method(method, steps, rtol, atol))
        return Transient(d["placements"], d["shape_error"], np.asarray(d["one_time"]), d["cycles_to_converge"],
                         SteadyCycle._from(d["steady"]))

    def certify(self, **options) -> "certify.Certificate":
        """A certificate that the distribution is bracket-generating at every shape, at this swimmer's
        parameters taken exactly (a float is a dyadic rational).

        For a decimal nu such as 1.1 call :func:`oddswim.certify.certify` with the string ``'1.1'``
        instead, since the float 1.1 is not 11/10. By the K-scaling lemma the answer does not depend
        on k or ko.

        Parameters
        ----------
        **options
            The options of :func:`oddswim.certify.certify`.

        Returns
        -------
        oddswim.certify.Certificate

        Raises
        ------
        ValueError
            For bad options (see :func:`oddswim.certify.certify`).

        Examples
        --------
        >>> c = Swimmer(nu=2.0).certify(start_level=2, max_level=3, progress=False)
        >>> c.certified      # boxes of side pi/4 are too coarse to decide the whole torus
        False
        """
        from .certify import certify as search

        return search(Fraction(self.nu), Fraction(self.k), Fraction(self.ko), **options)

    def singular_values(self, alpha, degree: int = 3) -> np.ndarray:
        """Singular values, largest first, of the degree-3 (5 columns) or degree-4 (9 columns) family.

        Parameters
        ----------
        alpha : array_like, shape (2,) or (m, 2)
            One shape, or m shapes (computed in parallel; row n is shape n's, whatever the thread
            count).
        degree : int
            3 or 4.

        Returns
        -------
        numpy.ndarray, shape (5,) or (m, 5)

        Raises
        ------
        ValueError
            If alpha has another shape or a non-finite entry, or degree is not 3 or 4.

        Examples
        --------
        >>> import numpy as np
        >>> sw = Swimmer(nu=2.0)
        >>> s = sw.singular_values([[0.0, 0.0], [0.5, -0.5]])
        >>> s.shape, bool(np.all(s[:, 0] >= s[:, -1]))
        ((2, 5), True)
        """
        degree = _count("degree", degree, 0)
        arr = _floats("alpha", alpha)
        if arr.shape == (2,):
            # The binding checks that both angles are finite, and names the one that is not.
            return self._core.singular_values(arr, degree)
        if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] == 0:
            raise ValueError(f"alpha must have shape (2,) or (m, 2) with m >= 1, got shape {arr.shape}")
        if not np.isfinite(arr).all():
            bad = arr[~np.isfinite(arr)][0]
            raise ValueError(f"alpha must be finite, got {bad}")
        return self._core.singular_values_many(np.ascontiguousarray(arr), degree)


def _phase_shift(gait: Gait, t0: float):
    """Harmonics and mean of u(t + t0) as a gait in t."""
    h = gait.harmonics.copy()
    for n in range(h.shape[0]):
        ph = (n + 1) * gait.omega * t0
        c, s = np.cos(ph), np.sin(ph)
        a, b = gait.harmonics[n, :, 0], gait.harmonics[n, :, 1]
        h[n, :, 0] = a * c + b * s
        h[n, :, 1] = b * c - a * s
    return h, gait.mean


def det_l_straight_exact(nu: RationalLike, k: RationalLike, ko: RationalLike) -> Fraction:
    """The exact det L at the straight shape, for rational nu > 0, k > 0 and ko.

    Computed by the same jets as :meth:`Swimmer.det_l`, in exact rational arithmetic; the paper's
    eq. (detL) gives the same closed form.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Rationals, such as ``2``, ``Fraction(3, 5)`` or ``"3/5"`` (floats are refused: 0.6 is not
        3/5).

    Returns
    -------
    fractions.Fraction

    Raises
    ------
    ValueError
        For a float, a string that is not a rational, nu <= 0 or k <= 0.

    Examples
    --------
    >>> det_l_straight_exact(2, 1, "3/5")
    Fraction(668046171592224, 6103515625)
    >>> det_l_straight_exact(1, 1, 0)      # isotropic drag: the factor (nu - 1)^2
    Fraction(0, 1)
    """
    fr = [as_fraction(n, v) for n, v in (("nu", nu), ("k", k), ("ko", ko))]
    return from_pair(_core.det_l_straight_exact(*fraction_strings(*fr)))


# Analysis modules sit above Swimmer; imported last so that they can use it.
from . import certify, cost, structure  # noqa: E402
