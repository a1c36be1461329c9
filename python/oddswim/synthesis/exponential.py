"""The exponential map of the Cartan group in closed form, through Jacobi's elliptic functions.

For a covector (theta0, c0, alpha, beta) on H = 1/2 and a time t, the end point of the normal
geodesic from the identity, with its pendulum: (theta, c, x, y, z, v, w). The closed form covers
every stratum (oscillations, rotations, the separatrix, circles and lines). Where its
differences of primitives would cancel (an elapsed phase below 0.1, or within 1e-6 of the
separatrix in the complementary modulus) the engine integrates the flow instead, so that every
answer is good to about 1e-11 in the dilation-invariant norm. docs/synthesis.md derives the
formulas.
"""

from __future__ import annotations

from typing import Literal, Tuple, overload

import numpy as np

from .. import _core
from .._args import _floats

__all__ = ["cartan_exponential"]


@overload
def cartan_exponential(theta0, c0, alpha, beta, t, *, with_method: Literal[False] = ...) -> np.ndarray: ...
@overload
def cartan_exponential(theta0, c0, alpha, beta, t, *, with_method: Literal[True]) -> Tuple[np.ndarray, np.ndarray]: ...


def cartan_exponential(theta0, c0, alpha, beta, t, *, with_method: bool = False):
    """The exponential map (covector, t) -> end point, for many geodesics at once, in parallel.

    Parameters
    ----------
    theta0, c0, alpha, beta : array_like
        The pendulum at t = 0 (alpha >= 0), broadcast against each other and ``t``.
    t : array_like
        The times (arc lengths), non-negative.
    with_method : bool, optional
        Also return, for each geodesic, whether its value came from the closed form (True) or
        from the integrated flow (False).

    Returns
    -------
    numpy.ndarray, shape (..., 7)
        theta, c, x, y, z, v, w at time t, over the broadcast shape of the inputs.
    numpy.ndarray of bool, shape (...)
        Only with ``with_method``: True where the closed form was used.

    Raises
    ------
    ValueError
        If a value is not finite, alpha < 0 or t < 0, or the inputs do not broadcast.

    Examples
    --------
    >>> q = cartan_exponential(0.3, 0.5, 1.0, -0.4, [1.0, 2.0])
    >>> q.shape
    (2, 7)
    >>> from oddswim.synthesis import cartan_geodesic
    >>> bool(np.allclose(q[1], cartan_geodesic(0.3, 0.5, 1.0, -0.4, [2.0])[0], rtol=1e-10, atol=1e-12))
    True
    >>> cartan_exponential(1.0, 0.0, 0.0, 0.0, 3.0)[2:]     # a line: v = t^3 sin(theta0) / 6
    array([ 1.62090692,  2.52441295,  0.        ,  3.78661943, -2.43136038])
    """
    names = ("theta0", "c0", "alpha", "beta", "t")
    given = [_floats(n, v) for n, v in zip(names, (theta0, c0, alpha, beta, t))]
    try:
        arrays = np.broadcast_arrays(*given)
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, given))
        raise ValueError(f"the inputs must broadcast against each other, got {shapes}") from None
    shape = arrays[0].shape
    for n, a in zip(names, arrays):
        bad = ~np.isfinite(a)
        if bad.any():
            raise ValueError(f"{n} must be finite, got {a[bad].flat[0]}")
    if (arrays[2] < 0).any():
        raise ValueError(f"alpha must be non-negative (the pendulum's strength), got {arrays[2][arrays[2] < 0].flat[0]}")
    if (arrays[4] < 0).any():
        raise ValueError(f"t must be non-negative, got {arrays[4][arrays[4] < 0].flat[0]}")
    covectors = np.ascontiguousarray(np.stack([a.ravel() for a in arrays[:4]], axis=1))
    states, closed = _core.cartan_exponential(covectors, np.ascontiguousarray(arrays[4].ravel()))
    states = states.reshape(shape + (7,))
    if with_method:
        return states, closed.reshape(shape)
    return states
