"""The full model's side of the synthesis: the normal extremals of the energy problem from the
straight shape at rest, with the drift, their first conjugate times, and the deformation of
those times away from the Cartan group's as the amplitude grows.

The extremal from (q_e, p0) with W = I is integrated in the core with its variational
equation, so that the Jacobi fields dq(t)/dp0 come with it; t is conjugate where that
differential is singular (at a fixed horizon the exponential map is p0 -> q(t)). Near q_e that
differential is badly conditioned in the swimmer's coordinates (its rows of weight 3 are eps^2
below those of weight 1), so the core integrates in the dilation's variables below, where every
component is of order one.

**The scaling.** Write y = L^-1 q in the adapted coordinates of
:func:`oddswim.structure.nilpotent`, of weights w = (1, 1, 2, 3, 3), and take the covector
p0 = L^-T (eps^(1 - w) P) and the time t = eps tau. In Y = eps^-w y the equations become
dY/dtau = sum_i u_i (eps delta_eps^* f_i)(Y) - eps (delta_eps^* F alpha)(Y): the fields are
of weight -1, so their rescaled parts tend to the nilpotent fields, while the drift -F(q) alpha
vanishes at q_e and is of weight 0, so its rescaled part is of order eps. As eps -> 0 the
extremal tends to the nilpotent model's geodesic of P, and its conjugate time t / eps to the
Cartan group's, through :func:`oddswim.synthesis.cartan_isomorphism`.
"""

from __future__ import annotations

import dataclasses
import math
from fractions import Fraction
from typing import Optional, Sequence, Tuple

import numpy as np

from .. import Swimmer
from .. import _core
from .. import structure
from .._args import RationalLike, _floats, _real, as_fraction
from .bridge import cartan_isomorphism
from .cartan import cartan_conjugate_time

__all__ = ["full_conjugate_times", "Deformation", "deformation"]

#: The weights of the adapted coordinates (x, y, theta, alpha_m1, alpha_p1) at q_e.
WEIGHTS = np.array(structure.WEIGHTS, dtype=float)


def _model(nu: RationalLike, k: RationalLike, ko: RationalLike) -> Tuple[Tuple[Fraction, Fraction, Fraction], Swimmer,
                                                                     np.ndarray]:
    """The exact parameters, the f64 swimmer and the adapted frame L at q_e as floats."""
    nu_f, k_f, ko_f = as_fraction("nu", nu), as_fraction("k", k), as_fraction("ko", ko)
    n = structure.nilpotent(nu_f, k_f, ko_f)
    return (nu_f, k_f, ko_f), Swimmer(float(nu_f), float(k_f), float(ko_f)), np.array(n.L, dtype=float)


#: The arithmetics of the core's right-hand side: by each extremal's amplitude, or one for all.
PRECISIONS = ("auto", "double", "double-double")


def _precision(precision: str) -> str:
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    return precision


def full_conjugate_times(nu: RationalLike, k: RationalLike, ko: RationalLike, p0, t_max: float,
                         t_min: Optional[float] = None, precision: str = "auto") -> np.ndarray:
    """The first conjugate times of the full model's normal extremals from the straight shape at
    rest, with the drift, for the energy cost with W = I.

    The core integrates in the adapted coordinates at unit amplitude. For extremals of small
    amplitude eps (below about 1e-2), whose rows of weight 3 are eps^2 below the others, give
    the covector to :func:`deformation` instead: it integrates in the dilated variables, where
    every component is of order one.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Exact parameters (the adapted frame at q_e is computed over the rationals), nu != 1.
    p0 : array_like, shape (5,) or (n, 5)
        Initial covectors in the swimmer's coordinates (x, y, theta, alpha_m1, alpha_p1).
    t_max : float
        The horizon.
    t_min : float, optional
        No zero is sought below it (default t_max / 20): at t -> 0 the Jacobi fields of weight 3
        are of the order of the integrator's tolerance.
    precision : {"auto", "double", "double-double"}, optional
        The arithmetic of the right-hand side. "auto" (default) takes f64 for extremals of
        amplitude eps / rho(P) >= 0.01 and double-double below, where f64 rounding reaches the
        dilated flow (docs/synthesis.md); from 0.01 up the two gave the same times to 7e-11
        or better in the samples measured.

    Returns
    -------
    numpy.ndarray, shape () or (n,)
        The first t in (t_min, t_max] where dq(t)/dp0 is singular, ``inf`` where there is none.

    Raises
    ------
    ValueError
        For inexact or invalid parameters, covectors that are not finite rows of 5,
        t_min >= t_max, or an unknown precision.

    Examples
    --------
    >>> import numpy as np
    >>> from oddswim import structure
    >>> L = np.array(structure.nilpotent(2, 1, 0).L, dtype=float)
    >>> eps = 0.01
    >>> p0 = np.linalg.solve(L.T, np.array([0.6, 0.8, 0.5, 0.3, -0.2]) * eps ** (1 - WEIGHTS))
    >>> t = full_conjugate_times(2, 1, 0, p0, t_max=0.3)   # about 17.2 eps
    >>> bool(0.15 < t < 0.2)
    True
    """
    _, s, L = _model(nu, k, ko)
    precision = _precision(precision)
    pts = _floats("p0", p0)
    if pts.shape[-1:] != (5,) or pts.ndim > 2 or not np.all(np.isfinite(pts)):
        raise ValueError(f"p0 must be finite covectors of shape (5,) or (n, 5), got shape {pts.shape}")
    if pts.size == 0:
        raise ValueError("p0 holds no covector")
    hi = _real("t_max", t_max)
    lo = hi / 20 if t_min is None else _real("t_min", t_min)
    if not 0 < lo < hi:
        raise ValueError(f"need 0 < t_min < t_max, got t_min = {lo}, t_max = {hi}")
    P = np.atleast_2d(pts) @ L  # the covectors in the adapted coordinates, P = L^T p0
    out = _core.full_conjugate_times(s._core, P, np.ones(len(P)), np.eye(2), L, lo, hi, precision)
    return out.reshape(pts.shape[:-1])


@dataclasses.dataclass(frozen=True)
class Deformation:
    """The conjugate time of one nilpotent covector P followed from the Cartan limit out to finite
    amplitude eps: ``scaled[i]`` is t_conj / eps at ``epsilons[i]`` and ``cartan`` its limit (the
    Cartan conjugate time through the isomorphism, in the model's time).

    Over the amplitudes up to ``fit_below``: |scaled / cartan - 1| ~ ``constant`` eps^``rate``
    (a straight line in log-log), and scaled / cartan - 1 = ``first_order`` eps +
    ``second_order`` eps^2 (least squares on the deviation over eps)."""

    nu: Fraction
    k: Fraction
    ko: Fraction
    covector: np.ndarray
    cartan: float
    epsilons: np.ndarray
    scaled: np.ndarray
    rate: float
    constant: float
    first_order: float
    second_order: float
    fit_below: float

    @property
    def deviation(self) -> np.ndarray:
        """scaled / cartan - 1 at each amplitude."""
        return self.scaled / self.cartan - 1.0


def deformation(nu: RationalLike, k: RationalLike, ko: RationalLike, P, epsilons: Sequence[float],
                fit_below: float = 0.005, horizon: float = 1.5, precision: str = "auto") -> Deformation:
    """The full model's first conjugate time in the dilation's scaling, against the amplitude.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Exact parameters, nu != 1; chi = ko / k.
    P : array_like, shape (5,)
        A covector of the nilpotent model at y = 0, with (P1, P2) != 0 and a finite Cartan
        conjugate time.
    epsilons : sequence of float
        Amplitudes eps > 0: the extremal starts from p0 = L^-T (eps^(1 - w) P) and its time is
        scaled by 1 / eps.
    fit_below : float, optional
        The rate is fitted over the amplitudes at or below it (at least two of them).
    horizon : float, optional
        The conjugate time is sought in (0.1, horizon] times the Cartan value (horizon > 0.1).
        The integration's cost grows with it; times up to 1.18 times the Cartan value are
        documented (docs/synthesis.md).
    precision : {"auto", "double", "double-double"}, optional
        The arithmetic, as in :func:`full_conjugate_times`.

    Returns
    -------
    Deformation

    Raises
    ------
    ValueError
        For invalid parameters or amplitudes, fewer than two amplitudes to fit, a covector
        whose extremal has no conjugate time within ``horizon`` times the Cartan value, or an
        unknown precision.

    Examples
    --------
    >>> d = deformation(2, 1, "3/5", [0.6, 0.8, 0.5, 0.3, -0.2], [2e-4, 1e-4])
    >>> round(d.cartan, 6), [round(float(v), 6) for v in d.deviation]
    (15.880566, [0.000509, 0.000227])
    """
    params, s, L = _model(nu, k, ko)
    precision = _precision(precision)
    eps = _floats("epsilons", epsilons).ravel()
    if eps.size == 0 or not np.all(np.isfinite(eps)) or not np.all(eps > 0):
        raise ValueError(f"epsilons must be positive and finite, got {epsilons!r}")
    fit_below = _real("fit_below", fit_below)
    fit = eps <= fit_below
    if fit.sum() < 2:
        raise ValueError(f"need at least two amplitudes at or below fit_below = {fit_below}, got {eps.tolist()}")
    horizon = _real("horizon", horizon)
    if not horizon > 0.1:
        raise ValueError(f"horizon must be above 0.1 (times the Cartan value), got {horizon}")
    P_a = _floats("P", P)
    if P_a.shape != (5,) or not np.all(np.isfinite(P_a)):
        raise ValueError(f"P must be five finite numbers, got {P!r}")
    cov, speed = cartan_isomorphism(*params).covector(P_a)
    tau = cartan_conjugate_time(*cov) / speed
    if not math.isfinite(tau):
        raise ValueError(f"P = {list(P_a)} is a straight line of the Cartan group: no conjugate time")
    scaled = _core.full_conjugate_times(s._core, np.tile(P_a, (eps.size, 1)), eps, np.eye(2), L, 0.1 * tau,
                                        horizon * tau, precision)
    if not np.all(np.isfinite(scaled)):
        bad = eps[~np.isfinite(scaled)]
        raise ValueError(f"no conjugate time within horizon = {horizon} times the Cartan value at eps = "
                         f"{bad.tolist()}")
    dev = scaled[fit] / tau - 1.0
    if np.any(dev == 0):
        raise ValueError("a deviation is exactly zero: no rate can be fitted")
    slope, intercept = np.polyfit(np.log(eps[fit]), np.log(np.abs(dev)), 1)
    second, first = np.polyfit(eps[fit], dev / eps[fit], 1)
    nu_f, k_f, ko_f = params
    return Deformation(nu_f, k_f, ko_f, P_a, float(tau), eps, scaled, float(slope), float(math.exp(intercept)),
                       float(first), float(second), fit_below)
