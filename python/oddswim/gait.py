"""Gaits (prescribed rest angles u(t)) and the results of the simulation."""

from __future__ import annotations

import dataclasses
from typing import Optional, Sequence

import numpy as np

from . import _core
from ._args import _floats, _real


#: The shortest gait period the integrators resolve: their smallest step is 1e-14 of the span
#: integrated, and a period must hold many steps.
MIN_PERIOD = 1e-10

@dataclasses.dataclass(frozen=True)
class Gait:
    """Rest angles u(t) = mean + sum_n (c_n cos(n omega t) + s_n sin(n omega t)), per joint.

    ``harmonics`` has shape (H, 2, 2): ``harmonics[n-1, j] = (c, s)`` for harmonic n of joint j
    (j = 0 is alpha_-1, j = 1 is alpha_+1). Build one with :meth:`reciprocal`,
    :meth:`phase_shifted` or :meth:`fourier`.
    """

    omega: float
    harmonics: np.ndarray
    mean: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))

    def __post_init__(self):
        omega = _real("omega", self.omega)
        if not np.isfinite(omega) or omega <= 0 or not np.isfinite(2 * np.pi / omega):
            raise ValueError(f"omega must be positive and finite, with a finite period 2 pi / omega, got {self.omega}")
        if 2 * np.pi / omega < MIN_PERIOD:
            raise ValueError(f"omega must be at most {2 * np.pi / MIN_PERIOD:.3g} (a period of at least "
                             f"{MIN_PERIOD:g}, which the integrators resolve), got {self.omega}")
        h = _floats("coeffs", self.harmonics)
        if h.ndim != 3 or h.shape[1:] != (2, 2):
            raise ValueError(f"coeffs must have shape (H, 2, 2), got shape {h.shape}")
        if not np.all(np.isfinite(h)):
            raise ValueError("coeffs must be finite")
        m = _floats("mean", self.mean)
        if m.shape != (2,) or not np.all(np.isfinite(m)):
            raise ValueError(f"mean must be two finite numbers, got {self.mean!r}")
        object.__setattr__(self, "omega", omega)
        object.__setattr__(self, "harmonics", np.ascontiguousarray(h))
        object.__setattr__(self, "mean", m)

    @classmethod
    def reciprocal(cls, eps: float, omega: float, direction: Sequence[float] = (1.0, -1.0)) -> "Gait":
        """The single reciprocal input u = eps sin(omega t) d (Table 1 uses d = (1, -1)).

        Parameters
        ----------
        eps : float
            The amplitude, in radians.
        omega : float
            The angular frequency, positive.
        direction : sequence of two floats
            The direction d in the shape plane.

        Returns
        -------
        Gait

        Raises
        ------
        ValueError
            If direction does not have two entries, or omega is not positive and finite.

        Examples
        --------
        >>> g = Gait.reciprocal(eps=0.3, omega=4.0)
        >>> g.u(g.period / 4).round(12).tolist()
        [[0.3, -0.3]]
        """
        d = np.asarray(direction, dtype=np.float64)
        if d.shape != (2,):
            raise ValueError(f"direction must have two entries, got {direction!r}")
        return cls(omega, np.array([[[0.0, eps * d[0]], [0.0, eps * d[1]]]]))

    @classmethod
    def phase_shifted(cls, eps: float, omega: float) -> "Gait":
        """Two phase-shifted inputs u = eps (sin omega t, cos omega t): a circle in the shape plane.

        Parameters
        ----------
        eps : float
            The radius, in radians.
        omega : float
            The angular frequency, positive.

        Returns
        -------
        Gait

        Raises
        ------
        ValueError
            If omega is not positive and finite.

        Examples
        --------
        >>> Gait.phase_shifted(eps=0.3, omega=4.0).u(0.0).tolist()
        [[0.0, 0.3]]
        """
        return cls(omega, np.array([[[0.0, eps], [eps, 0.0]]]))

    @classmethod
    def fourier(cls, omega: float, coeffs, mean: Sequence[float] = (0.0, 0.0)) -> "Gait":
        """A truncated Fourier series of rest angles.

        Parameters
        ----------
        omega : float
            The angular frequency, positive.
        coeffs : array_like, shape (H, 2, 2)
            ``coeffs[n-1, j] = (c, s)``: the cosine and sine coefficients of harmonic n of joint j.
        mean : sequence of two floats
            The constant part.

        Returns
        -------
        Gait

        Raises
        ------
        ValueError
            If coeffs has another shape, or any value is not finite.

        Examples
        --------
        >>> g = Gait.fourier(2.0, [[[0.0, 0.2], [0.2, 0.0]]], mean=[0.1, 0.0])
        >>> g.u(0.0).tolist()
        [[0.1, 0.2]]
        """
        return cls(omega, _floats("coeffs", coeffs), _floats("mean", mean))

    @property
    def period(self) -> float:
        return 2 * np.pi / self.omega

    def u(self, t) -> np.ndarray:
        """The rest angles at the times t.

        Parameters
        ----------
        t : float or array_like
            Times.

        Returns
        -------
        numpy.ndarray, shape (len(t), 2)

        Raises
        ------
        ValueError
            If t is not real.

        Examples
        --------
        >>> Gait.phase_shifted(eps=0.5, omega=1.0).u([0.0, 1.0]).shape
        (2, 2)
        """
        return _core.gait_u(self._args(), np.atleast_1d(np.asarray(t, np.float64)))

    def mirrored(self) -> "Gait":
        """The mirror gait -u(t): by the reflection of the model it swims the mirror image.

        Returns
        -------
        Gait

        Raises
        ------
        ValueError
            Never for a valid gait (the same checks as the constructor).

        Examples
        --------
        >>> g = Gait.phase_shifted(eps=0.3, omega=4.0)
        >>> g.mirrored().u(0.0).tolist()
        [[-0.0, -0.3]]
        """
        return Gait(self.omega, -self.harmonics, -self.mean)

    @property
    def is_half_wave_symmetric(self) -> bool:
        """u(t + T/2) = -u(t): no mean and no even harmonics."""
        return bool(np.all(self.mean == 0) and np.all(self.harmonics[1::2] == 0))

    def _args(self):
        return self.omega, self.mean, self.harmonics.ravel()


@dataclasses.dataclass(frozen=True)
class SteadyCycle:
    """Per-cycle statistics on the steady periodic orbit.

    dx, dy, dtheta: net rigid motion over one cycle in the body frame of the cycle's start (a cycle
    starting at lab orientation theta moves by R(theta) (dx, dy)); displacement = |(dx, dy)|;
    area: signed shape area (1/2) closed integral (alpha_-1 dalpha_+1 - alpha_+1 dalpha_-1);
    work: closed integral of tau . dalpha with tau = -K (alpha - u); work_u0: the same with u
    omitted (= 2 ko area); energy: (1/2) closed integral of |u|^2 dt; alpha0: the shape at t = 0.
    newton_iterations and fixed_point_residual describe the solve: for time stepping, the Newton
    steps on the one-period map and |P(alpha0) - alpha0|; for Fourier collocation, the Newton and
    chord steps on the finest grid and the tail of the orbit's Fourier series. method says which:
    "dopri", "rk4", "spectral (N nodes)", or "dopri (collocation gave way: ...)".
    """

    alpha0: np.ndarray
    period: float
    dx: float
    dy: float
    dtheta: float
    displacement: float
    area: float
    work: float
    work_u0: float
    energy: float
    newton_iterations: int
    fixed_point_residual: float
    method: str = ""

    def lab_displacement(self, theta: float) -> np.ndarray:
        """The per-cycle displacement in the lab frame, for a cycle that starts at orientation theta.

        Parameters
        ----------
        theta : float
            The lab orientation at the cycle's start.

        Returns
        -------
        numpy.ndarray, shape (2,)
            R(theta) (dx, dy).

        Raises
        ------
        ValueError
            Never: theta may be any float.

        Examples
        --------
        >>> import numpy as np
        >>> from oddswim import Swimmer
        >>> c = Swimmer().steady_cycle(Gait.phase_shifted(eps=0.3, omega=4.0))
        >>> bool(np.isclose(np.hypot(*c.lab_displacement(1.0)), c.displacement))
        True
        """
        c, s = np.cos(theta), np.sin(theta)
        return np.array([c * self.dx - s * self.dy, s * self.dx + c * self.dy])

    @classmethod
    def _from(cls, d: dict) -> "SteadyCycle":
        d = dict(d)
        d["alpha0"] = np.asarray(d["alpha0"])
        return cls(**d)


@dataclasses.dataclass(frozen=True)
class Transient:
    """The start-up transient from the straight shape at rest.

    placements: (cycles, 3) lab (x, y, theta) at the end of each cycle; shape_error: distance of
    the shape at each cycle end from the steady orbit; one_time: the one-time rigid motion (x, y,
    theta), the total motion composed with the inverse of ``cycles`` steady cycles;
    cycles_to_converge: first cycle with shape_error < 1e-12; steady: the steady cycle.
    """

    placements: np.ndarray
    shape_error: np.ndarray
    one_time: np.ndarray
    cycles_to_converge: Optional[int]
    steady: SteadyCycle

    @property
    def one_time_rotation(self) -> float:
        return float(self.one_time[2])

    @property
    def one_time_displacement(self) -> float:
        return float(np.hypot(self.one_time[0], self.one_time[1]))


@dataclasses.dataclass(frozen=True)
class PiecewiseLinear:
    """A control u(t) linear between the nodes (times[i], values[i]) and constant outside them:
    what :func:`oddswim.optimal.steer` returns, and what :meth:`oddswim.Swimmer.simulate` accepts in
    place of a periodic :class:`Gait`. ``values`` has shape (len(times), 2)."""

    times: np.ndarray
    values: np.ndarray

    def __post_init__(self):
        t = _floats("times", self.times)
        v = _floats("values", self.values)
        if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
            raise ValueError("times must be at least two finite, strictly increasing numbers")
        if v.shape != (t.size, 2) or not np.all(np.isfinite(v)):
            raise ValueError(f"values must be finite with shape ({t.size}, 2), got shape {v.shape}")
        object.__setattr__(self, "times", np.ascontiguousarray(t))
        object.__setattr__(self, "values", np.ascontiguousarray(v))

    @property
    def period(self) -> float:
        """The horizon, times[-1] - times[0] (it sets RK4's steps like a gait's period)."""
        return float(self.times[-1] - self.times[0])

    def u(self, t) -> np.ndarray:
        """The control at the times t: linear between the nodes, constant outside them.

        Parameters
        ----------
        t : float or array_like
            Times.

        Returns
        -------
        numpy.ndarray, shape (len(t), 2)

        Raises
        ------
        ValueError
            If t is not real.

        Examples
        --------
        >>> p = PiecewiseLinear([0.0, 1.0], [[0.0, 0.0], [1.0, -1.0]])
        >>> p.u([0.5, 2.0]).tolist()
        [[0.5, -0.5], [1.0, -1.0]]
        """
        t = np.atleast_1d(_floats("t", t))
        return np.stack([np.interp(t, self.times, self.values[:, j]) for j in range(2)], axis=1)
