"""The sub-Riemannian sphere of the swimmer's nilpotent model at the straight shape, with its
Maxwell (cut) points, from the Cartan group's geodesics through the isomorphism."""

from __future__ import annotations

import dataclasses
from fractions import Fraction
from typing import Optional

import numpy as np

from .. import structure
from .._args import RationalLike, _count, _real
from .bridge import cartan_isomorphism, dilate
from .cartan import cartan_times
from .exponential import cartan_exponential

__all__ = ["NilpotentSphere", "nilpotent_sphere"]

@dataclasses.dataclass(frozen=True)
class NilpotentSphere:
    """Points of the sub-Riemannian sphere of radius r of the swimmer's nilpotent model at q_e.

    ``maxwell`` are cut points: each is the end of a geodesic of length r at its cut time, where
    another geodesic of the same length meets it (a Maxwell point of z or V). ``inside`` are
    ends of geodesics of length r before their cut time, so on the sphere too. Both are in the
    swimmer's coordinates q = (x, y, theta, alpha_m1, alpha_p1), q = q_e + L Psi^-1(.); the
    canonical ones are in ``maxwell_cartan`` and ``inside_cartan``.
    """

    nu: Fraction
    k: Fraction
    ko: Fraction
    radius: float
    maxwell: np.ndarray
    inside: np.ndarray
    maxwell_cartan: np.ndarray
    inside_cartan: np.ndarray


def nilpotent_sphere(nu: RationalLike = 2, k: RationalLike = 1, ko: RationalLike = 0, radius: float = 0.05,
                     n: int = 500, seed: int = 0, progress: Optional[bool] = None) -> NilpotentSphere:
    """Sample the sphere of radius r of the nilpotent model at q_e, with its Maxwell points.

    n random unit covectors are drawn. For each, its cut time t_c and the ends of its geodesic
    at t_c and at a random s t_c (0 < s < 1) are computed; the dilation by r / t_c, and by
    r / (s t_c), takes them to geodesics of length r: the first end is a Maxwell point of the
    sphere, the second a point of it reached optimally. A covector whose cut time lies beyond
    its default horizon (none has been seen) is left out.
    The sphere of the energy problem with horizon T and cost J has r = sqrt(2 J T); at odd
    modulus chi the physical sphere of radius r is the chi = 0 one of radius r sqrt(1 + chi^2).

    Parameters
    ----------
    nu, k, ko : int, Fraction or str
        The model's rational parameters.
    radius : float
        r > 0. The model is the swimmer's leading order only for small r: the columns of L
        of weight 3 are in the hundreds at nu = 2, so r = 0.05 already moves the shape by
        about 0.5 rad.
    n : int
        Covectors drawn.
    seed : int
        For numpy's default_rng; the same seed gives the same points.
    progress : bool, optional
        A progress bar over the cut times (default: for more than one chunk).

    Returns
    -------
    NilpotentSphere

    Raises
    ------
    ValueError
        For bad parameters, radius <= 0 or n < 1.

    Examples
    --------
    >>> sph = nilpotent_sphere(2, 1, "3/5", radius=0.05, n=20)
    >>> sph.maxwell.shape, sph.inside.shape
    ((20, 5), (20, 5))
    """
    r = _real("radius", radius)
    if not r > 0:
        raise ValueError(f"radius must be positive, got {radius}")
    count = _count("n", n, 1)
    psi = cartan_isomorphism(nu, k, ko)
    rng = np.random.default_rng(seed)
    cov = np.column_stack([rng.uniform(-np.pi, np.pi, count), rng.normal(0.0, 1.5, count),
                           rng.exponential(1.0, count), rng.uniform(-np.pi, np.pi, count)])
    cut = cartan_times(cov, progress=progress).cut
    frac = rng.uniform(0.05, 1.0, count)
    found = np.isfinite(cut)  # a cut time beyond the default horizon is not drawn
    cov, cut, frac = cov[found], cut[found], frac[found]
    # The ends at s t_c and at t_c, by the exponential map (closed form) in one call.
    both = np.tile(cov, (2, 1))
    ends = cartan_exponential(both[:, 0], both[:, 1], both[:, 2], both[:, 3], np.concatenate([frac * cut, cut]))[:, 2:]
    ends_in, ends_cut = ends[:len(cut)], ends[len(cut):]
    maxwell_c = dilate(ends_cut, r / cut)
    inside_c = dilate(ends_in, r / (frac * cut))
    L = np.array(structure.nilpotent(nu, k, ko).L, dtype=float)
    to_q = lambda c: psi.inverse(c) @ L.T  # noqa: E731  (q_e = 0)
    return NilpotentSphere(psi.nu, psi.k, psi.ko, r, to_q(maxwell_c), to_q(inside_c), maxwell_c, inside_c)


