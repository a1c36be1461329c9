"""The full model's wave front at finite amplitude, beside its nilpotent limit: the ends of the
energy problem's normal extremals from the straight shape at rest, with the drift, at cost
about J, for covectors sampled over the unit-speed cylinder.

With the scaling of :mod:`oddswim.synthesis.full` (adapted coordinates y = L^-1 q of weights
w = (1, 1, 2, 3, 3), covector p0 = L^-T eps^(1 - w) P, time t = eps tau), a unit-speed covector
P (P1^2 + P2^2 = 1) gives at eps -> 0 the nilpotent geodesic of length tau, and the energy
J = eps tau / 2. So the front of the full model at amplitude eps and horizon T = eps tau, in the
dilated variables Y = eps^-w y, tends to the nilpotent model's front of radius tau as eps -> 0;
at finite eps it is that front deformed. Points past an extremal's cut time lie inside the
sphere: the front contains the sphere, with those points beside it.
"""

from __future__ import annotations

import dataclasses
from fractions import Fraction
from typing import Optional

import numpy as np

from .. import _core
from .._args import RationalLike, _count, _real
from .bridge import nilpotent_geodesic
from .full import WEIGHTS, _model

__all__ = ["FullFront", "full_front"]

# The plain f64 extremal; atol far below the weight-3 parts of q (eps^3).
_METHOD = ("dopri", 0, 1e-12, 1e-16)


@dataclasses.dataclass(frozen=True)
class FullFront:
    """The full model's front at amplitude ``eps`` and its nilpotent limit, one row per covector.

    ``covectors`` are the unit-speed P in the adapted coordinates; ``ends`` the full model's
    q(eps tau) in the swimmer's coordinates (q_e = 0); ``scaled`` those ends as
    Y = eps^-w L^-1 q; ``nilpotent`` the nilpotent geodesics' ends Y(tau) (the limit eps -> 0)
    and ``nilpotent_ends`` the same in q at this eps, q = L eps^w Y; ``cost`` the full
    extremals' energy (1/2) int |u|^2 dt, against ``eps * tau / 2`` in the limit.
    """

    nu: Fraction
    k: Fraction
    ko: Fraction
    eps: float
    tau: float
    covectors: np.ndarray
    ends: np.ndarray
    scaled: np.ndarray
    nilpotent: np.ndarray
    nilpotent_ends: np.ndarray
    cost: np.ndarray

    def deviation(self) -> float:
        """The largest distance between the full and the nilpotent front, in Y.

        Returns
        -------
        float

        Raises
        ------
        It raises nothing.

        Examples
        --------
        >>> f = full_front(2, 1, 0, eps=1e-3, tau=2.0, n=2)
        >>> bool(0 < f.deviation() < 1e-3 * np.abs(f.nilpotent).max())
        True
        """
        return float(np.abs(self.scaled - self.nilpotent).max())


def unit_speed_covectors(n: int, seed: int = 0) -> np.ndarray:
    """n covectors P = (cos phi, sin phi, c, a, b) in the adapted coordinates: phi uniform,
    c, a and b normal with deviation 1.5 (the unit-speed cylinder, like the Cartan samples of
    :func:`oddswim.synthesis.nilpotent_sphere`).

    Parameters
    ----------
    n : int
        How many, at least 1.
    seed : int
        For numpy's default_rng.

    Returns
    -------
    numpy.ndarray, shape (n, 5)

    Raises
    ------
    ValueError
        If n is below 1.

    Examples
    --------
    >>> P = unit_speed_covectors(3)
    >>> np.allclose(P[:, 0] ** 2 + P[:, 1] ** 2, 1.0)
    True
    """
    count = _count("n", n, 1)
    rng = np.random.default_rng(seed)
    phi = rng.uniform(-np.pi, np.pi, count)
    return np.column_stack([np.cos(phi), np.sin(phi), rng.normal(0.0, 1.5, (count, 3))])


def full_front(nu: RationalLike, k: RationalLike, ko: RationalLike, eps: float, tau: float, n: int = 200,
               seed: int = 0, covectors=None, steps: int = 32, progress: Optional[bool] = None) -> FullFront:
    """The ends of the full model's normal extremals at amplitude eps, horizon eps tau, from q_e.

    Each covector P starts the extremal from (q_e, p0 = L^-T eps^(1 - w) P) with W = I; the
    extremal is integrated in f64 by the core (Dormand-Prince, rtol 1e-12) in ``steps`` equal
    steps, at whose ends the control u = F(q)^T p gives the energy by Simpson's rule. The
    nilpotent model's geodesic of P (scipy's DOP853) gives the limit.

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        Exact parameters (the adapted frame is computed over the rationals), nu != 1.
    eps : float
        The amplitude, positive; the f64 extremal resolves the rows of weight 3 at least down
        to eps = 5e-4 (where the tests use it).
    tau : float
        The nilpotent geodesics' length, positive.
    n : int
        Covectors drawn by :func:`unit_speed_covectors` when ``covectors`` is not given.
    seed : int
        Their seed.
    covectors : array_like, shape (m, 5), optional
        Unit-speed covectors P to use instead (P1^2 + P2^2 = 1).
    steps : int
        Integration steps, even, at least 2.
    progress : bool, optional
        A progress bar over the nilpotent geodesics (default: for more than 50).

    Returns
    -------
    FullFront

    Raises
    ------
    ValueError
        For bad parameters, eps or tau not positive, covectors not of unit speed, or bad steps.

    Examples
    --------
    >>> f = full_front(2, 1, "3/5", eps=1e-3, tau=2.0, n=3)
    >>> f.ends.shape, bool(np.allclose(f.cost, 1e-3, rtol=0.1))
    ((3, 5), True)
    """
    e, t = _real("eps", eps), _real("tau", tau)
    for name, v in (("eps", e), ("tau", t)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be positive and finite, got {v}")
    m = _count("steps", steps, 2)
    if m % 2:
        raise ValueError(f"steps must be even (Simpson's rule), got {steps}")
    P = unit_speed_covectors(n, seed) if covectors is None else np.atleast_2d(np.asarray(covectors, dtype=float))
    if P.ndim != 2 or P.shape[1] != 5 or len(P) == 0 or not np.isfinite(P).all():
        raise ValueError(f"covectors must be rows of five finite numbers, got shape {P.shape}")
    if not np.allclose(P[:, 0] ** 2 + P[:, 1] ** 2, 1.0, rtol=0, atol=1e-12):
        raise ValueError("covectors must have unit speed, P1^2 + P2^2 = 1")
    (nu_f, k_f, ko_f), s, L = _model(nu, k, ko)
    scale = e ** WEIGHTS
    p0 = np.linalg.solve(L.T, (P * e ** (1.0 - WEIGHTS)).T).T
    h = e * t / m
    Y = np.c_[np.zeros((len(P), 5)), p0]
    speed2 = np.empty((m + 1, len(P)))
    for j in range(m + 1):
        if j:
            Y, _ = _core.extremal_flows(s._core, Y, h, np.eye(2), _METHOD, False)
        speed2[j] = [np.sum((s.control_fields(y[:5]).T @ y[5:]) ** 2) for y in Y]
    w = np.ones(m + 1)
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    cost = 0.5 * (h / 3.0) * (w @ speed2)
    ends = Y[:, :5].copy()
    scaled = np.linalg.solve(L, ends.T).T / scale
    rows = range(len(P))
    if progress is None:
        progress = len(P) > 50
    if progress:
        from tqdm import tqdm

        rows = tqdm(rows, desc="nilpotent geodesics", unit="geodesic")
    nil = np.array([nilpotent_geodesic(nu_f, k_f, ko_f, P[i], [0.0, t])[-1] for i in rows])
    return FullFront(nu_f, k_f, ko_f, e, t, P, ends, scaled, nil, (nil * scale) @ L.T, cost)
