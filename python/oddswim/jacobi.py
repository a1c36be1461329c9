"""Jacobi fields along a normal extremal of the energy problem given at nodes, and its first
conjugate time: the second-order half of the Pontryagin check of :func:`oddswim.steer.steer`.

At a fixed horizon the extremals from a fixed start form the exponential map p0 -> q(t), and t is
conjugate where its differential dq(t)/dp0 is singular. A normal extremal that reaches a
conjugate point before its horizon is not a local minimum of the energy, so an extremal with none
in (0, T] passes a test that the first-order conditions cannot.

Along the swimmer's extremals the costate's equation expands perturbations like exp(15 t), so
dq(t)/dp0 cannot be carried over a long horizon as a matrix (`steer`'s ``pmp["amplification"]``
reaches 1e27 at T = 4). What the test needs is only the 5-dimensional subspace that the Jacobi
fields span, and the sign of det dq/dp0 on it. So the fields start as (dq, dp) = (0, I) and are
carried node to node by the transition matrices of the extremal's segments; at each node the
basis is orthonormalised by a QR factorisation, with R's diagonal made positive so that the sign
of the determinant of the q-block is kept. Between nodes the determinant is sampled at
``substeps`` times, and a sign change is refined by Brent's method.

Near t = 0 the fields of the directions of weight 3 are of order t^5 against t for those of
weight 1, below the integrator's tolerance, and the determinant's sign there is noise. So no zero
is sought below ``t_min``, nor at a sample where the smallest singular value of dq/dp0 is below
:data:`RESOLVED` times the largest field.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Optional

import numpy as np

from . import Swimmer, _core
from ._args import _count, _floats, _real, control_weight

__all__ = ["RESOLVED", "ConjugateTime", "conjugate_time"]

#: The smallest singular value of dq/dp0, relative to the largest field, below which the sign of
#: its determinant is within the integrator's error: such samples are skipped.
RESOLVED = 1e-8


@dataclasses.dataclass(frozen=True)
class ConjugateTime:
    """The result of :func:`conjugate_time`: ``time``, the first conjugate time (``math.inf`` if
    none), sought from ``resolved_from``, the first sample at which the Jacobi fields were
    resolved; a conjugate point before it cannot be seen."""

    time: float
    resolved_from: float


# Transition matrices for sampling the sign (fixed-step RK4), and Dormand-Prince for the zero.
_SAMPLE = ("rk4", 20, 0.0, 0.0)
_REFINE = ("dopri", 0, 1e-11, 1e-13)


def _transitions(swimmer: Swimmer, Y: np.ndarray, h: float, winv: np.ndarray, method) -> np.ndarray:
    """The transition matrices d y(h) / d y of the extremal flow from each row of Y."""
    _, phi = _core.extremal_flows(swimmer._core, Y, h, winv, method, True)
    if phi is None:  # requested with its Jacobian above; a guard that survives python -O
        raise RuntimeError("the extremal flow returned no transition Jacobians")
    return phi


def _oriented(m: np.ndarray) -> np.ndarray:
    """An orthonormal basis of m's column space with the orientation of m's columns."""
    q, r = np.linalg.qr(m)
    return q * np.sign(np.diag(r))


def _resolution(m: np.ndarray) -> float:
    """The smallest singular value of the fields' q-block over the largest field's norm."""
    return float(np.linalg.svd(m[:5], compute_uv=False)[-1] / np.linalg.norm(m, axis=0).max())


def _hadamard(m: np.ndarray) -> float:
    """det of the q-block of the fields m (10 x 5), over the product of the fields' norms: its
    sign is that of det dq/dp0, and it lies in [-1, 1]."""
    return float(np.linalg.det(m[:5]) / np.prod(np.linalg.norm(m, axis=0)))


def conjugate_time(swimmer: Swimmer, times, states, costates, W=None, t_min: Optional[float] = None,
                   substeps: int = 4) -> ConjugateTime:
    """The first conjugate time of a normal extremal of the energy problem, given at its nodes.

    The extremal is that of eq. (H) with the control u = W^-1 F(q)^T p; its start q(0) is held
    fixed and its initial covector varies. The nodes must lie on one extremal, as the refined
    nodes of :func:`oddswim.steer.steer`'s Pontryagin check do (``pmp["refined_states"]`` and
    ``pmp["refined_costate"]``).

    Parameters
    ----------
    swimmer : Swimmer
    times : array_like, shape (n,)
        Equally spaced node times, n >= 2.
    states, costates : array_like, shape (n, 5)
        q and p at the nodes.
    W : array_like, shape (2, 2), optional
        The control weight (default: the identity).
    t_min : float, optional
        No zero is sought before times[0] + t_min (default: a twentieth of the horizon).
    substeps : int
        Samples of the determinant's sign per segment, at least 1.

    Returns
    -------
    ConjugateTime
        ``time``: the first t in (times[0] + t_min, times[-1]] at which det dq(t)/dp0 changes
        sign, or ``math.inf`` if it keeps its sign there; a zero of even order is not seen.
        Samples at which dq/dp0 is not resolved (:data:`RESOLVED`) are skipped; near t = 0 that
        is all of them, and ``resolved_from`` says where the search began.

    Raises
    ------
    ValueError
        For nodes of the wrong shape, not finite, not equally spaced, or not on one extremal
        (a segment that misses its next node by more than 1e-6), for a bad W or t_min, and where
        the fields are resolved at no sample.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    On six nodes, steering's direct method lands on an extremal of the manoeuvre that passes a
    conjugate point before T = 1 (central differences of the plain extremal put it between
    0.90 and 0.95), so it is no minimum; on 40 nodes it finds a cheaper one with none.

    >>> import numpy as np
    >>> from oddswim import Swimmer
    >>> from oddswim.steer import steer
    >>> s = Swimmer(nu=2.0)
    >>> r = steer(s, np.zeros(5), [0.01, 0, 0, 0, 0], T=1.0, nodes=6)
    >>> t_c = conjugate_time(s, r.times, r.pmp["refined_states"], r.pmp["refined_costate"])
    >>> bool(0.90 < t_c.time < 0.95)
    True
    """
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    t = _floats("times", times).ravel()
    Q, P = _floats("states", states), _floats("costates", costates)
    n = t.size
    if n < 2 or Q.shape != (n, 5) or P.shape != (n, 5):
        raise ValueError(f"times must have n >= 2 entries and states, costates the shape (n, 5); got {t.shape}, "
                         f"{Q.shape} and {P.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(Q)) and np.all(np.isfinite(P))):
        raise ValueError("times, states and costates must be finite")
    h = float(t[1] - t[0])
    if h <= 0 or not np.allclose(np.diff(t), h, rtol=1e-12, atol=0.0):
        raise ValueError(f"times must be increasing and equally spaced, got steps {np.diff(t)}")
    winv = np.linalg.inv(control_weight(W))
    horizon = float(t[-1] - t[0])
    t_min = horizon / 20 if t_min is None else _real("t_min", t_min)
    if not (0 < t_min < horizon):
        raise ValueError(f"t_min must lie in (0, {horizon}), got {t_min}")
    m = _count("substeps", substeps, 1)
    Y = np.c_[Q, P]
    ends, _ = _core.extremal_flows(swimmer._core, Y[:-1], h, winv, _REFINE, False)
    miss = np.abs(ends - Y[1:]).max(axis=1) / np.maximum(1.0, np.abs(Y[1:]).max(axis=1))
    if miss.max() > 1e-6:
        raise ValueError(f"the nodes are not on one extremal: segment {int(miss.argmax())} misses its end by "
                         f"{miss.max():.3g} (relative)")
    return _first_conjugate(swimmer, float(t[0]), h, Y, winv, t_min, m)


def _first_conjugate(swimmer: Swimmer, t0: float, h: float, Y: np.ndarray, winv: np.ndarray, t_min: float,
                     m: int) -> ConjugateTime:
    """:func:`conjugate_time` on nodes already checked: Y = (q, p) at t0 + k h, on one extremal
    (steering's refinement has checked that itself, to 1e-9)."""
    from scipy.optimize import brentq

    n = len(Y)
    # phis[j][k]: the transition matrix from node k over (j + 1) h / m.
    phis = [_transitions(swimmer, Y[:-1], (j + 1) * h / m, winv, _SAMPLE) for j in range(m)]
    basis = np.r_[np.zeros((5, 5)), np.eye(5)]
    resolved_from: Optional[float] = None
    previous: Optional[tuple] = None
    for k in range(n - 1):
        for j in range(m):
            s = (j + 1) * h / m
            if k * h + s < t_min:
                continue
            fields = phis[j][k] @ basis
            if _resolution(fields) < RESOLVED:
                continue
            d = _hadamard(fields)
            if resolved_from is None:
                resolved_from = t0 + k * h + s
            if previous is not None and previous[1] * d <= 0:
                s0, _, k0, b0 = previous

                # Cached, so that brentq's own evaluation of the ends costs no integration.
                @functools.lru_cache(maxsize=None)
                def det_at(x, k=k0, b=b0):
                    return _hadamard(_transitions(swimmer, Y[k:k + 1], x, winv, _REFINE)[0] @ b)

                # The zero is refined with the accurate flow, from the node of the bracket's left
                # end; where that flow puts both ends on one side, the sampled change was the
                # coarse flow's error.
                right = s + (k - k0) * h
                if det_at(s0) * det_at(right) <= 0:
                    return ConjugateTime(float(t0 + k0 * h + brentq(det_at, s0, right, xtol=1e-14,
                                                                       rtol=4 * np.finfo(float).eps)),
                                         resolved_from)
            previous = (s, d, k, basis)
        basis = _oriented(phis[m - 1][k] @ basis)
    if resolved_from is None:
        raise ValueError(f"the Jacobi fields are never resolved after t_min = {t_min} (the smallest singular "
                         f"value of dq/dp0 stays below {RESOLVED} of the largest): no conjugate time can be told")
    return ConjugateTime(math.inf, resolved_from)
