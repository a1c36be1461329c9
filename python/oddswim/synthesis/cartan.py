"""The sub-Riemannian problem on the Cartan group, the anchor of the optimal synthesis: its
normal geodesics, conjugate, Maxwell and cut times.

The canonical model is ``xdot = u1``, ``ydot = u2``, ``zdot = (x u2 - y u1) / 2``,
``vdot = u2 (x^2 + y^2) / 2``, ``wdot = -u1 (x^2 + y^2) / 2``, with unit speed (H = 1/2). A
normal geodesic from the identity is given by its pendulum at t = 0: ``theta0`` (the direction
of motion), ``c0`` (its rate of turn) and the pendulum's strength and axis ``alpha >= 0`` and
``beta``, so that ``theta' = c``, ``c' = -alpha sin(theta - beta)``. Times are in the
geodesic's arc length; a straight line (strata C4, C5, C7) is optimal for all time, and its
times are ``math.inf``.
"""

from __future__ import annotations

import dataclasses
import math
from typing import List, Optional, Tuple

import numpy as np

from .. import _core
from .._args import _count, _floats, _real

__all__ = ["MaxwellCandidate", "CartanTimes", "cartan_stratum", "cartan_geodesic",
           "cartan_maxwell_candidates", "cartan_times", "cartan_conjugate_time", "cartan_maxwell_time",
           "cartan_cut_time", "sachkov_maxwell_time_z"]

STRAIGHT = ("C4", "C5", "C7")


def _covector(theta0, c0, alpha, beta) -> Tuple[float, float, float, float]:
    out = (_real("theta0", theta0), _real("c0", c0), _real("alpha", alpha), _real("beta", beta))
    if out[2] < 0:
        raise ValueError(f"alpha must be non-negative (the pendulum's strength), got {alpha}")
    return out


def _horizon(t_max) -> Optional[float]:
    if t_max is None:
        return None
    t = _real("t_max", t_max)
    if not t > 0:
        raise ValueError(f"t_max must be positive, got {t_max}")
    return t


def cartan_stratum(theta0: float, c0: float, alpha: float, beta: float) -> Tuple[str, Optional[float]]:
    """Sachkov's stratum of a covector, by the pendulum's energy E = c0^2/2 - alpha cos(theta0 - beta).

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).

    Returns
    -------
    (str, float or None)
        ``"C1"`` (oscillation, k^2 = (E + alpha) / (2 alpha)), ``"C2"`` (rotation,
        k^2 = 2 alpha / (E + alpha)), ``"C3"`` (separatrix), ``"C4"`` / ``"C5"`` (stable /
        unstable equilibrium), ``"C6"`` (alpha = 0, c0 != 0) or ``"C7"`` (alpha = c0 = 0), with
        the elliptic modulus k for C1 and C2.

    Raises
    ------
    ValueError
        If a value is not finite, or alpha < 0.

    Examples
    --------
    >>> cartan_stratum(0.0, 0.5, 1.0, 0.0)
    ('C1', 0.25)
    >>> cartan_stratum(0.0, 1.0, 0.0, 0.0)
    ('C6', None)
    """
    return _core.cartan_stratum(*_covector(theta0, c0, alpha, beta))


def cartan_geodesic(theta0: float, c0: float, alpha: float, beta: float, t) -> np.ndarray:
    """The normal geodesic from the identity, at the times ``t``.

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).
    t : array_like, shape (n,)
        Sorted times, non-negative.

    Returns
    -------
    numpy.ndarray, shape (n, 7)
        Columns theta, c, x, y, z, v, w. Integrated by Dormand-Prince at a relative tolerance
        of 1e-12.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0, or t is not sorted and non-negative.

    Examples
    --------
    >>> q = cartan_geodesic(0.3, 0.0, 0.0, 0.0, [0.0, 2.0])     # a straight line
    >>> np.allclose(q[1, 2:4], [2 * np.cos(0.3), 2 * np.sin(0.3)]), bool(abs(q[1, 4]) < 1e-15)
    (True, True)
    """
    times = _floats("t", t)
    if times.ndim != 1:
        raise ValueError(f"t must be a 1-D array, got shape {times.shape}")
    if not np.all(np.isfinite(times)):
        raise ValueError(f"t must be finite, got {times[~np.isfinite(times)][0]}")
    if np.any(times < 0) or np.any(np.diff(times) < 0):
        raise ValueError(f"t must be non-negative and sorted, got {times[:6].tolist()}...")
    return _core.cartan_geodesic(*_covector(theta0, c0, alpha, beta), np.ascontiguousarray(times))


@dataclasses.dataclass(frozen=True)
class MaxwellCandidate:
    """A zero of z or V along a geodesic, and what integrating the reflected geodesic showed.

    ``outcome`` is ``"maxwell"`` (another geodesic of the same length ends at the same point,
    within ``gap``, in the dilation-invariant norm max |dq_i|^(1/w_i)), ``"same geodesic"``
    (the reflection maps the arc to itself: a trivial zero) or ``"apart"`` (the reflected
    geodesic ends ``gap`` away).
    """

    t: float
    function: str
    outcome: str
    gap: Optional[float]


def cartan_maxwell_candidates(theta0: float, c0: float, alpha: float, beta: float,
                              t_max: Optional[float] = None) -> List[MaxwellCandidate]:
    """Every zero of z and of V = x v + y w - (x^2 + y^2) z / 2 in (0, t_max], classified.

    A zero of z is tested with the reversal (the controls run backwards), a zero of V with the
    mirror reversal (the reversal reflected in the line through the origin and the end point).
    Each is integrated, and the zero is a Maxwell point only if the reflected geodesic is
    another one and ends at the same point.

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).
    t_max : float, optional
        The horizon (default: three periods of an oscillation, six rotations, or 40 time scales
        1 / max(|c0|, sqrt(alpha))).

    Returns
    -------
    list of MaxwellCandidate
        In order of t. Empty for a straight line.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0 or t_max <= 0.

    Examples
    --------
    >>> found = cartan_maxwell_candidates(0.0, 0.5, 1.0, 0.0, t_max=10.0)
    >>> [(c.function, c.outcome) for c in found]
    [('z', 'same geodesic'), ('V', 'same geodesic'), ('z', 'maxwell'), ('z', 'same geodesic')]
    """
    _, rows = _core.cartan_candidates(*_covector(theta0, c0, alpha, beta), _horizon(t_max))
    return [MaxwellCandidate(*r) for r in rows]


@dataclasses.dataclass(frozen=True)
class CartanTimes:
    """The first Maxwell times of z and V and the first conjugate time of many geodesics.

    Arrays of shape (n,); ``inf`` where none lies in (0, horizon] (always, for straight lines).
    """

    covectors: np.ndarray
    maxwell_z: np.ndarray
    maxwell_v: np.ndarray
    conjugate: np.ndarray
    horizon: np.ndarray

    @property
    def maxwell(self) -> np.ndarray:
        """The first Maxwell time of the reflections: the cut time (Ardentov and Hakavuori)."""
        return np.minimum(self.maxwell_z, self.maxwell_v)

    @property
    def cut(self) -> np.ndarray:
        """The cut time, as :attr:`maxwell`."""
        return self.maxwell


def cartan_times(covectors, t_max: Optional[float] = None, progress: Optional[bool] = None,
                 chunk: int = 256) -> CartanTimes:
    """Maxwell and conjugate times of many geodesics, in parallel (the result does not depend on
    the thread count).

    Parameters
    ----------
    covectors : array_like, shape (n, 4)
        Rows (theta0, c0, alpha, beta), alpha >= 0.
    t_max : float, optional
        One horizon for all (default: each covector's own, as in
        :func:`cartan_maxwell_candidates`).
    progress : bool, optional
        Show a progress bar over chunks (default: when there is more than one chunk).
    chunk : int
        Covectors per call into the engine.

    Returns
    -------
    CartanTimes

    Raises
    ------
    ValueError
        If covectors is not (n, 4), a value is not finite, alpha < 0, or t_max <= 0.

    Examples
    --------
    >>> r = cartan_times([[0.0, 0.5, 1.0, 0.0], [0.4, 0.0, 0.0, 0.0]])
    >>> bool(r.conjugate[0] >= r.cut[0]), float(r.cut[1])
    (True, inf)
    """
    cov = _floats("covectors", covectors)
    if cov.ndim != 2 or cov.shape[1] != 4 or cov.shape[0] == 0:
        raise ValueError(f"covectors must have shape (n, 4) with n >= 1, got shape {cov.shape}")
    if not np.all(np.isfinite(cov)):
        raise ValueError(f"covectors must be finite, got {cov[~np.isfinite(cov)][0]}")
    if np.any(cov[:, 2] < 0):
        raise ValueError(f"alpha (column 2) must be non-negative, got {cov[cov[:, 2] < 0, 2][0]}")
    horizon, chunk = _horizon(t_max), _count("chunk", chunk, 1)
    from tqdm import tqdm

    parts = []
    starts = range(0, cov.shape[0], chunk)
    show = len(starts) > 1 if progress is None else progress
    for s in tqdm(starts, desc="Cartan times (chunks)", disable=not show):
        parts.append(_core.cartan_times(np.ascontiguousarray(cov[s:s + chunk]), horizon))
    cols = [np.concatenate([p[i] for p in parts]) for i in range(4)]
    return CartanTimes(cov.copy(), *cols)


def _one(theta0, c0, alpha, beta, t_max, which: str) -> float:
    r = cartan_times([_covector(theta0, c0, alpha, beta)], t_max, progress=False)
    value = float(getattr(r, which)[0])
    if math.isinf(value) and cartan_stratum(theta0, c0, alpha, beta)[0] not in STRAIGHT:
        raise ValueError(f"no {which} time in (0, t_max = {float(r.horizon[0]):g}] for "
                         f"(theta0, c0, alpha, beta) = {(theta0, c0, alpha, beta)}: pass a larger t_max")
    return value


def cartan_conjugate_time(theta0: float, c0: float, alpha: float, beta: float,
                          t_max: Optional[float] = None) -> float:
    """The first conjugate time: the first zero of det [dq/d(theta0, c0, h4, h5) | qdot].

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).
    t_max : float, optional
        The horizon (default as in :func:`cartan_maxwell_candidates`).

    Returns
    -------
    float
        ``inf`` for a straight line.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0, t_max <= 0, or no conjugate time lies in
        (0, t_max] on a geodesic that is not a line.

    Examples
    --------
    >>> t = cartan_conjugate_time(0.0, 0.5, 1.0, 0.0)
    >>> 9.0 < t < 9.5
    True
    """
    return _one(theta0, c0, alpha, beta, t_max, "conjugate")


def cartan_maxwell_time(theta0: float, c0: float, alpha: float, beta: float,
                        t_max: Optional[float] = None) -> float:
    """The first Maxwell time of the reflections (of z or V, whichever is first).

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).
    t_max : float, optional
        The horizon (default as in :func:`cartan_maxwell_candidates`).

    Returns
    -------
    float
        ``inf`` for a straight line.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0, t_max <= 0, or no Maxwell time lies in
        (0, t_max] on a geodesic that is not a line.

    Examples
    --------
    >>> round(cartan_maxwell_time(0.0, 0.5, 1.0, 0.0), 6)
    9.118003
    """
    return _one(theta0, c0, alpha, beta, t_max, "maxwell")


def cartan_cut_time(theta0: float, c0: float, alpha: float, beta: float,
                    t_max: Optional[float] = None) -> float:
    """The cut time: the first Maxwell time of the reflections, by Ardentov and Hakavuori's
    theorem (this function does not prove it; the conjugate time is computed alongside, and a
    test checks that it never comes first).

    Parameters
    ----------
    theta0, c0, alpha, beta : float
        The pendulum at t = 0 (alpha >= 0).
    t_max : float, optional
        The horizon (default as in :func:`cartan_maxwell_candidates`).

    Returns
    -------
    float
        ``inf`` for a straight line.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0, t_max <= 0, or no cut time lies in
        (0, t_max] on a geodesic that is not a line.

    Examples
    --------
    >>> t = cartan_cut_time(1.0, 3.0, 1.0, 0.0)      # a rotating pendulum: a Maxwell point of V
    >>> 3.0 < t < cartan_conjugate_time(1.0, 3.0, 1.0, 0.0)
    True
    """
    return _one(theta0, c0, alpha, beta, t_max, "cut")


def _f_z(p: np.ndarray, m: float) -> np.ndarray:
    from scipy.special import ellipeinc, ellipj

    sn, cn, dn, am = ellipj(p, m)
    return dn * sn + (p - 2.0 * ellipeinc(am, m)) * cn


def sachkov_maxwell_time_z(k: float, alpha: float) -> float:
    """The first Maxwell time of z on an oscillating pendulum (C1), in closed form:
    ``2 p / sqrt(alpha)`` with p the first positive root of Sachkov's
    ``f_z(p) = dn p sn p + (p - 2 E(p)) cn p`` (Jacobi functions of modulus k, E(p) the
    incomplete integral of the second kind at am p). It depends on k alone, not on the phase.

    Parameters
    ----------
    k : float
        The modulus, in (0, 1).
    alpha : float
        Positive.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If k is not in (0, 1) or alpha <= 0.

    Examples
    --------
    >>> round(sachkov_maxwell_time_z(0.25, 1.0), 6)
    9.118003
    """
    from scipy.optimize import brentq
    from scipy.special import ellipk

    k, alpha = _real("k", k), _real("alpha", alpha)
    if not 0 < k < 1:
        raise ValueError(f"k must be in (0, 1), got {k}")
    if not alpha > 0:
        raise ValueError(f"alpha must be positive, got {alpha}")
    m = k * k
    big_k = float(ellipk(m))
    # f_z = p^3/3 + ... near 0; f_z(3K) = -sqrt(1 - m) < 0, and the first root lies past K for
    # every k tried (0.05 to 0.999), so the scan starts well clear of p = 0.
    p = np.linspace(0.25 * big_k, 3.0 * big_k, 2048)
    f = _f_z(p, m)
    i = int(np.flatnonzero(np.sign(f[1:]) != np.sign(f[:-1]))[0])
    root = brentq(lambda s: float(_f_z(np.array(s), m)), p[i], p[i + 1], xtol=1e-15, rtol=1e-15)
    return 2.0 * root / math.sqrt(alpha)


# ----------------------------------------------------------------------- the bridge to the swimmer

