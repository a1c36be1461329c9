"""Point-to-point steering (Problem prob:opt): the least control energy
J(u) = (1/2) int_0^T u^T W u dt that takes the swimmer from q_start to q_target in time T under
the full nonlinear dynamics, and its check against the Pontryagin conditions of eq. (H).

The direct method is multiple shooting. The control is piecewise linear on ``nodes`` equally
spaced times and the state is a free variable at every node. Each segment is integrated by
Dormand-Prince with order-1 jets, which give its Jacobian exactly to integrator accuracy; order-2
jets (with fixed-step RK4, which is enough for a Hessian) give the exact Hessian of the Lagrangian.
At trial points, where the solver asks no derivative, the end states alone come from the f64
field kernel.
The NLP (continuity defects and both end states as equality constraints, the exact quadratic
energy of the piecewise-linear control as objective) goes to scipy's ``trust-constr``. It is
solved first on a grid a quarter and then half as fine, each solution interpolated as the next
start.

The costate at the nodes is read off the continuity multipliers: p(t_k+1) = -lambda_k (scipy's
sign), and p(0) = A_0^T p(t_1) with A_0 the first segment's Jacobian in its start state. Single
shooting of the extremal from p(0) over the whole horizon is hopeless in floating point: the
shape relaxes at rates up to ~15 per unit time, so the costate's equation expands perturbations
like exp(15 T), which the result reports as ``pmp["amplification"]``. The Pontryagin check is
therefore done by multiple shooting as well:

* ``segment_miss``: the extremal integrated over each segment from the direct method's (q_k, p_k)
  misses q_k+1 by the discretisation error of the piecewise-linear control (second order in
  the node spacing);
* the Pontryagin boundary-value problem, solved by Newton's method (scipy's ``hybr`` with the
  exact transition matrices) from the direct method's states and costate, gives an extremal
  through all nodes; ``refined_miss`` is its residual (continuity and both end states) and
  ``costate_change`` how far its costate moved from the direct method's;
* ``refined_single_shot_miss``: single shooting from the refined p(0) over the whole horizon,
  which lands on the target where the amplification allows it;
* ``conjugate_time`` (where the refinement succeeded): the refined extremal's first conjugate
  time, by :func:`oddswim.jacobi.conjugate_time`, ``inf`` if it has none in
  (``conjugate_search_from``, T]: before that time the Jacobi fields are not resolved. An
  extremal with a conjugate point before T is not a local minimum.
"""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Optional, Tuple

import numpy as np

from . import PiecewiseLinear, Swimmer, _core
from ._args import _count, _floats, _real, control_weight
from .jacobi import _first_conjugate, _transitions

__all__ = ["Steering", "steer", "pontryagin_check", "loop_start", "loop_start_names", "manoeuvres", "SteeringCurve", "cost_curve"]

# The segments' tolerance; the Hessians only shape the steps, so fixed-step RK4 suffices there.
_METHOD = ("dopri", 0, 1e-10, 1e-12)
_HESSIAN_STEPS = 10
# The Pontryagin Newton iteration: its transition matrices, like the Hessians, only shape steps.
_FLOW_JACOBIAN = ("rk4", 20, 0.0, 0.0)


@dataclasses.dataclass(frozen=True)
class Steering:
    """The result of :func:`steer`.

    ``control`` is the optimal piecewise-linear control (accepted by :meth:`Swimmer.simulate`);
    ``cost`` its energy (1/2) int u^T W u dt; ``times``, ``states`` and ``costate`` the nodes of the
    direct solution; ``target_miss`` the largest component of q(T) - q_target when ``control`` is
    re-simulated by :meth:`Swimmer.simulate`. ``converged`` is True only if the NLP solver
    reported success, the constraints hold to 1e-9 and the re-simulation lands within 1e-8.
    ``pmp`` holds the Pontryagin check (see the module's docstring) and ``runs`` every
    optimiser run.
    """

    control: PiecewiseLinear
    cost: float
    converged: bool
    times: np.ndarray
    states: np.ndarray
    costate: np.ndarray
    target_miss: float
    pmp: Dict[str, object]
    runs: List[dict]


def _state(name: str, q) -> np.ndarray:
    q = _floats(name, q).ravel()
    if q.size != 5 or not np.all(np.isfinite(q)):
        raise ValueError(f"{name} must be 5 finite numbers (x, y, theta, alpha_m1, alpha_p1), got {q!r}")
    return q


class _Shooting:
    """The multiple-shooting NLP on ``n`` nodes over [0, T]: variables z = (Q (n x 5), U (n x 2))."""

    def __init__(self, s: Swimmer, q_start, q_target, T: float, n: int, W: np.ndarray):
        import scipy.sparse as sp

        self.s, self.qs, self.qt, self.T, self.n, self.W = s, q_start, q_target, T, n, W
        N = n - 1
        self.h = T / N
        self.nq = 5 * n
        self.nz = self.nq + 2 * n
        h = self.h
        # The exact energy of a piecewise-linear control: int over a segment of (linear)^T W (linear).
        mass = sp.diags([np.r_[h / 3, np.full(N - 1, 2 * h / 3), h / 3], np.full(N, h / 6), np.full(N, h / 6)],
                        [0, 1, -1])
        self.H = sp.block_diag([sp.csr_matrix((self.nq, self.nq)), sp.kron(mass, W)]).tocsr()
        k = np.arange(N)
        # Segment k depends on (Q_k, U_k, U_k+1): its 9 variable columns.
        self.idx = np.c_[5 * k[:, None] + np.arange(5), self.nq + 2 * k[:, None] + np.arange(4)]
        self.jrows = np.r_[np.repeat(np.arange(5 * N).reshape(N, 5)[:, :, None], 9, 2).ravel(), np.arange(5 * N),
                           5 * N + np.arange(10)]
        self.jcols = np.r_[np.repeat(self.idx[:, None, :], 5, 1).ravel(), 5 + np.arange(5 * N), np.arange(5),
                           5 * (n - 1) + np.arange(5)]
        self.hrows = np.repeat(self.idx[:, :, None], 9, 2).ravel()
        self.hcols = np.repeat(self.idx[:, None, :], 9, 1).ravel()
        # The last point of each kind of engine call, keyed by z's bytes.
        self._last: Dict[str, Tuple[bytes, object]] = {}

    def split(self, z):
        return z[: self.nq].reshape(self.n, 5), z[self.nq:].reshape(self.n, 2)

    def _at(self, kind: str, z, compute):
        key = z.tobytes()
        if self._last.get(kind, (None,))[0] != key:
            self._last[kind] = (key, compute(*self.split(z)))
        return self._last[kind][1]

    def ends(self, z):
        # Trial points need no Jacobian: most of them are rejected, and the end states alone
        # cost a fraction of the jets.
        return self._at("ends", z,
                        lambda Q, U: _core.steer_segments(self.s._core, Q, U, self.h, _METHOD, False)[0])

    def segments(self, z):
        return self._at("segments", z, lambda Q, U: _core.steer_segments(self.s._core, Q, U, self.h, _METHOD))

    def objective(self, z):
        g = self.H @ z
        return 0.5 * float(z @ g), g

    def constraints(self, z):
        Q, _ = self.split(z)
        ends = self.ends(z)
        return np.concatenate([(ends - Q[1:]).ravel(), Q[0] - self.qs, Q[-1] - self.qt])

    def jacobian(self, z):
        import scipy.sparse as sp

        _, jac = self.segments(z)
        data = np.r_[jac.ravel(), -np.ones(5 * (self.n - 1)), np.ones(10)]
        return sp.csr_matrix((data, (self.jrows, self.jcols)), shape=(5 * (self.n - 1) + 10, self.nz))

    def hessian(self, z, v):
        import scipy.sparse as sp

        hs = self._at("hessians", z, lambda Q, U: _core.steer_segments_hessians(
            self.s._core, Q, U, self.h, ("rk4", _HESSIAN_STEPS, 0.0, 0.0))[2])
        blocks = np.einsum("ki,kiab->kab", v[: 5 * (self.n - 1)].reshape(self.n - 1, 5), hs)
        return sp.csr_matrix((blocks.ravel(), (self.hrows, self.hcols)), shape=(self.nz, self.nz))

    def solve(self, Q0, U0, maxiter: int, gtol: float):
        from scipy.optimize import NonlinearConstraint, minimize

        z0 = np.r_[Q0.ravel(), U0.ravel()]
        con = NonlinearConstraint(self.constraints, 0.0, 0.0, jac=self.jacobian, hess=self.hessian)
        return minimize(self.objective, z0, jac=True, hess=lambda z: self.H, method="trust-constr",
                        constraints=[con],
                        options={"maxiter": maxiter, "gtol": gtol, "xtol": 1e-14, "initial_tr_radius": 0.1})

    def costate(self, z, multipliers) -> np.ndarray:
        _, jac = self.segments(z)
        P = np.zeros((self.n, 5))
        P[1:] = -np.asarray(multipliers[: 5 * (self.n - 1)]).reshape(self.n - 1, 5)
        P[0] = jac[0][:, :5].T @ P[1]
        return P


#: How many of the loop starts :func:`steer` weighs by default: a loop of each sense.
DEFAULT_STARTS = 2


def _loop_spec(i: int) -> Tuple[int, int]:
    """The loops and the sense of start i: 2, 2, 3, 3, ... loops, of sense +1, -1, +1, ..."""
    return 2 + i // 2, (-1) ** i


def loop_start_names(starts: int) -> List[str]:
    """The names of the first ``starts`` initial controls of :func:`steer`, as its ``runs`` give them.

    Parameters
    ----------
    starts : int
        How many, at least 1.

    Returns
    -------
    list of str

    Raises
    ------
    ValueError
        If starts is below 1 or not an integer.

    Examples
    --------
    >>> loop_start_names(3)
    ['2 loops of sense +1', '2 loops of sense -1', '3 loops of sense +1']
    """
    return ["{} loops of sense {:+d}".format(*_loop_spec(i)) for i in range(_count("starts", starts, 1))]


def loop_start(T: float, i: int) -> PiecewiseLinear:
    """The i-th initial control of :func:`steer` (i from 0): 2 + i // 2 circular loops of the
    control of radius 1/2 about the straight shape, of sense (-1)^i, on [0, T].

    Parameters
    ----------
    T : float
        The horizon, positive.
    i : int
        Which start, from 0.

    Returns
    -------
    PiecewiseLinear
        16 nodes a loop.

    Raises
    ------
    ValueError
        If T is not positive and finite, or i is negative or not an integer.

    Examples
    --------
    >>> u = loop_start(2.0, 1)
    >>> u.values.shape, float(u.values[:, 1].min()) < 0
    ((33, 2), True)
    """
    T = _real("T", T)
    if not np.isfinite(T) or T <= 0:
        raise ValueError(f"T must be positive and finite, got {T}")
    i = _count("i", i, 0)
    loops, sense = _loop_spec(i)
    t = np.linspace(0.0, T, 16 * loops + 1)
    phase = 2 * np.pi * loops * t / T
    return PiecewiseLinear(t, 0.5 * np.stack([np.cos(phase) - 1, sense * np.sin(phase)], axis=1))


def _start(s: Swimmer, q_start, control: PiecewiseLinear, T: float, t: np.ndarray):
    """A control sampled at the nodes t, and the states it drives."""
    _, Q = s.simulate(control, T, q0=q_start, t_eval=t)
    return Q, control.u(t)


def _pmp(s: Swimmer, times, Q, P, q_start, q_target, W) -> Dict[str, object]:
    """The Pontryagin check of a direct solution (see the module's docstring)."""
    from scipy.optimize import root

    n, h, winv = len(times), times[1] - times[0], np.linalg.inv(W)
    Y0 = np.c_[Q, P]

    def single_shot(p0) -> float:
        try:
            q_end, _ = _core.extremal(s._core, q_start, p0, times[-1] - times[0], winv, _METHOD)
            return float(np.abs(q_end - q_target).max())
        except ValueError:
            return float("inf")  # the extremal left every finite range

    def defects(Y, ends):
        return np.r_[(ends - Y[1:]).ravel(), Y[0, :5] - q_start, Y[-1, :5] - q_target]

    ends0, _ = _core.extremal_flows(s._core, Y0[:-1], h, winv, _METHOD, False)
    phi0 = _transitions(s, Y0[:-1], h, winv, _FLOW_JACOBIAN)
    # Newton's first residual and Jacobian are at Y0, already computed for the diagnostics.
    first = Y0.ravel().tobytes()

    def residual(y):
        Y = y.reshape(n, 10)
        if y.tobytes() == first:
            return defects(Y, ends0)
        return defects(Y, _core.extremal_flows(s._core, Y[:-1], h, winv, _METHOD, False)[0])

    def jacobian(y):
        phi = phi0 if y.tobytes() == first else _transitions(s, y.reshape(n, 10)[:-1], h, winv, _FLOW_JACOBIAN)
        J = np.zeros((10 * n, 10 * n))
        for k in range(n - 1):
            J[10 * k:10 * k + 10, 10 * k:10 * k + 10] = phi[k]
            J[10 * k:10 * k + 10, 10 * k + 10:10 * k + 20] = -np.eye(10)
        J[10 * (n - 1):10 * (n - 1) + 5, :5] = np.eye(5)
        J[10 * (n - 1) + 5:, 10 * (n - 1):10 * (n - 1) + 5] = np.eye(5)
        return J

    prod = np.eye(10)
    for m in phi0:
        prod = m @ prod
    out: Dict[str, object] = {"segment_miss": float(np.abs(ends0[:, :5] - Q[1:]).max()),
                              "single_shot_miss": single_shot(P[0]),
                              "amplification": float(np.linalg.norm(prod, 2))}
    try:
        r = root(residual, Y0.ravel(), jac=jacobian, method="hybr", options={"xtol": 1e-13})
    except ValueError as e:  # an iterate left the model's range
        out.update(refined=False, refined_miss=float("inf"), message=str(e))
        return out
    Y = r.x.reshape(n, 10)
    miss = float(np.abs(r.fun).max())
    out.update(refined=bool(miss <= 1e-9), refined_miss=miss, refined_states=Y[:, :5], refined_costate=Y[:, 5:],
               costate_change=float(np.abs(Y[:, 5:] - P).max() / max(np.abs(P).max(), 1e-300)),
               message=str(r.message), refined_single_shot_miss=single_shot(Y[0, 5:]))
    if out["refined"]:
        # The second-order condition: a normal extremal is no local minimum past its first
        # conjugate time.
        # Its nodes are on one extremal (refined_miss <= 1e-9): conjugate_time's own check of
        # that would integrate every segment once more.
        found = _first_conjugate(s, float(times[0]), h, Y, winv, (times[-1] - times[0]) / 20, 4)
        out.update(conjugate_time=found.time, conjugate_search_from=found.resolved_from)
    return out


def pontryagin_check(swimmer: Swimmer, result: Steering, q_start, q_target, W=None) -> Dict[str, object]:
    """The Pontryagin check of a result of ``steer(..., check=False)``: the dict that ``check=True``
    would have put in its ``pmp`` (see the module's docstring), for the same start, target and W.

    Parameters
    ----------
    swimmer : Swimmer
        The swimmer ``result`` was computed for.
    result : Steering
        A result of :func:`steer`.
    q_start, q_target : array_like, shape (5,)
        Its start and target.
    W : array_like, shape (2, 2), optional
        Its control weight (default: the identity).

    Returns
    -------
    dict
        ``refined``, ``refined_miss``, ``amplification``, ``conjugate_time`` (where refined), ...

    Raises
    ------
    ValueError
        For states that are not five finite numbers or a bad W.
    TypeError
        If swimmer is not a Swimmer or result not a Steering.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> s = Swimmer(nu=2.0)
    >>> r = steer(s, np.zeros(5), [0.01, 0, 0, 0, 0], T=1.0, nodes=6, check=False)
    >>> pontryagin_check(s, r, np.zeros(5), [0.01, 0, 0, 0, 0])["refined"]
    True
    """
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    if not isinstance(result, Steering):
        raise TypeError(f"result must be an oddswim.steer.Steering, got {type(result).__name__}")
    qs, qt = _state("q_start", q_start), _state("q_target", q_target)
    return _pmp(swimmer, result.times, result.states, result.costate, qs, qt, control_weight(W))


def steer(swimmer: Swimmer, q_start, q_target, T: float, W=None, nodes: int = 40, starts: int = DEFAULT_STARTS,
          maxiter: int = 1000, check: bool = True, guess: Optional[PiecewiseLinear] = None) -> Steering:
    """The least-energy control from ``q_start`` to ``q_target`` in time ``T``.

    Minimise (1/2) int_0^T u^T W u dt under the full nonlinear dynamics, by multiple shooting on
    ``nodes`` nodes with exact derivatives and scipy's ``trust-constr``. ``starts`` initial
    controls are tried (two circular loops of either sense, then more loops); the cheapest
    converged run wins, and ``runs`` lists every candidate weighed. The default weighs both
    senses: one alone can settle in a local minimum that the other avoids. A ``guess``
    replaces them.

    Parameters
    ----------
    swimmer : Swimmer
    q_start, q_target : array_like, shape (5,)
        States (x, y, theta, alpha_m1, alpha_p1), as in :meth:`oddswim.Swimmer.simulate`.
    T : float
        The horizon, positive.
    W : array_like, shape (2, 2), optional
        The control weight, symmetric positive definite (default: the identity).
    nodes : int
        Shooting nodes, at least 4.
    starts : int
        Initial controls tried, at least 1 (default 2: a loop of each sense).
    maxiter : int
        trust-constr's iterations per grid.
    check : bool
        Run the Pontryagin check of eq. (H): the costates, and the extremal they generate.
    guess : PiecewiseLinear, optional
        An initial control on [0, T], for instance a nearby solution's.

    Returns
    -------
    Steering

    Raises
    ------
    ValueError
        For states that are not five finite numbers, T not positive, a bad W, or too few nodes.
    TypeError
        If swimmer is not a Swimmer or guess not a PiecewiseLinear.

    Examples
    --------
    >>> import numpy as np
    >>> from oddswim import Swimmer
    >>> s = steer(Swimmer(nu=2.0), np.zeros(5), [0.01, 0, 0, 0, 0], T=1.0, nodes=6, check=False)
    >>> s.converged and s.target_miss < 1e-8
    True
    """
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    qs, qt = _state("q_start", q_start), _state("q_target", q_target)
    T = _real("T", T)
    if not np.isfinite(T) or T <= 0:
        raise ValueError(f"T must be positive and finite, got {T}")
    W = control_weight(W)
    nodes = _count("nodes", nodes, 4)
    starts = _count("starts", starts, 1)
    maxiter = _count("maxiter", maxiter, 1)
    grids = sorted({max(4, nodes // 4), max(4, nodes // 2), nodes})
    runs: List[dict] = []
    best: Optional[tuple] = None
    if guess is not None and not isinstance(guess, PiecewiseLinear):
        raise TypeError(f"guess must be an oddswim.PiecewiseLinear, got {type(guess).__name__}")
    tries = [("guess", guess)] if guess is not None else [
        (name, loop_start(T, i)) for i, name in enumerate(loop_start_names(starts))]
    for name, first in tries:
        t0 = np.linspace(0.0, T, grids[0])
        Q, U = _start(swimmer, qs, first, T, t0)
        ok, iterations = True, 0
        for n in grids:
            t = np.linspace(0.0, T, n)
            Q = np.stack([np.interp(t, t0, Q[:, j]) for j in range(5)], axis=1)
            U = np.stack([np.interp(t, t0, U[:, j]) for j in range(2)], axis=1)
            nlp = _Shooting(swimmer, qs, qt, T, n, W)
            # The coarse grids only make starts: a loose tolerance is enough there.
            res = nlp.solve(Q, U, maxiter, 1e-10 if n == nodes else 1e-7)
            Q, U = nlp.split(res.x)
            t0, iterations = t, iterations + int(res.nit)
            ok = ok and res.status in (1, 2)
        feasible = bool(res.constr_violation <= 1e-9)
        run = {"start": name, "success": bool(ok and feasible), "cost": float(res.fun),
               "iterations": iterations, "optimality": float(res.optimality), "message": str(res.message)}
        runs.append(run)
        if best is None or (run["success"], -res.fun) > (best[0]["success"], -best[2].fun):
            best = (run, nlp, res)
    if best is None:  # starts >= 1 is checked above; a guard that survives python -O
        raise RuntimeError("the steering solver was given no start")
    run, nlp, res = best
    Q, U = nlp.split(res.x)
    times = np.linspace(0.0, T, nodes)
    control = PiecewiseLinear(times, U.copy())
    _, q_end = swimmer.simulate(control, T, q0=qs, t_eval=[T])
    miss = float(np.abs(q_end[-1] - qt).max())
    P = nlp.costate(res.x, res.v[0])
    pmp = _pmp(swimmer, times, Q, P, qs, qt, W) if check else {}
    return Steering(control, float(res.fun), bool(run["success"] and miss <= 1e-8), times, Q.copy(), P, miss, pmp,
                    runs)


def manoeuvres(swimmer: Swimmer) -> Dict[str, np.ndarray]:
    """The four test manoeuvres from rest: a translation along x, a pure turn, a lateral shift
    along y, and a small x-displacement ending on Sigma = {det L = 0} (the point of Sigma on the
    diagonal alpha_m1 = alpha_p1 between 0.5 and 1.5; Sigma does not depend on ko).

    Parameters
    ----------
    swimmer : Swimmer

    Returns
    -------
    dict
        ``{"x", "turn", "y", "sigma"}`` to target states, shape (5,).

    Raises
    ------
    ValueError
        If Sigma does not cross that diagonal segment (det L of one sign along it).

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> sorted(manoeuvres(Swimmer(nu=2.0)))
    ['sigma', 'turn', 'x', 'y']
    """
    sigma = swimmer.sigma_point([0.5, 0.5], [1.5, 1.5])
    return {"x": np.array([0.02, 0, 0, 0, 0.0]), "turn": np.array([0, 0, 0.05, 0, 0.0]),
            "y": np.array([0, 0.01, 0, 0, 0.0]), "sigma": np.r_[0.005, 0.0, 0.0, sigma]}


@dataclasses.dataclass(frozen=True)
class SteeringCurve:
    """J*(chi) for each manoeuvre: ``cost[name][j]`` at ``chis[j]``, with ``converged`` and the
    Pontryagin refinement's success ``refined`` alongside."""

    chis: np.ndarray
    T: float
    targets: Dict[str, np.ndarray]
    cost: Dict[str, np.ndarray]
    converged: Dict[str, np.ndarray]
    refined: Dict[str, np.ndarray]

    def ratio(self, name: str) -> np.ndarray:
        """J*(chi) / J*(chi_0) of a manoeuvre, chi_0 the first chi.

        Parameters
        ----------
        name : str
            A manoeuvre of the curve.

        Returns
        -------
        numpy.ndarray, shape (len(chis),)

        Raises
        ------
        KeyError
            For a manoeuvre the curve does not hold.

        Examples
        --------
        >>> import numpy as np
        >>> curve = SteeringCurve(np.array([0.0, 0.5]), 2.0, {}, {"x": np.array([2.0, 1.5])}, {}, {})
        >>> curve.ratio("x").tolist()
        [1.0, 0.75]
        """
        return self.cost[name] / self.cost[name][0]


def cost_curve(nu: float, k: float, chis, T: float = 2.0, names=("x", "turn", "y", "sigma"), nodes: int = 40,
               starts: int = 2, progress: Optional[bool] = None) -> SteeringCurve:
    """J*(chi) of each manoeuvre of :func:`manoeuvres` over ``chis`` (ko = chi k), by continuation:
    ``starts`` starts at the first chi, then each solution starts the next chi.

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    chis : array_like
        Odd ratios, finite.
    T : float
        The horizon, positive.
    names : sequence of str
        Manoeuvres of :func:`manoeuvres`.
    nodes : int
        Shooting nodes.
    starts : int
        Initial controls at the first chi.
    progress : bool, optional
        Show a progress bar (default: yes).

    Returns
    -------
    SteeringCurve

    Raises
    ------
    ValueError
        For an unknown manoeuvre, chis that are not finite, or bad solver arguments.

    Examples
    --------
    >>> curve = cost_curve(2.0, 1.0, [0.0, 0.5], T=1.0, names=("x",), nodes=6, starts=1, progress=False)
    >>> bool(curve.converged["x"].all())
    True
    """
    chi_axis = np.atleast_1d(_floats("chis", chis))
    if chi_axis.ndim != 1 or chi_axis.size == 0 or not np.all(np.isfinite(chi_axis)):
        raise ValueError(f"chis must be a non-empty 1-D array of finite numbers, got {chis!r}")
    targets = manoeuvres(Swimmer(nu, k, 0.0))
    unknown = [n for n in names if n not in targets]
    if unknown:
        raise ValueError(f"unknown manoeuvres {unknown}; choose from {sorted(targets)}")
    from tqdm import tqdm

    show = (len(names) * chi_axis.size > 4) if progress is None else bool(progress)
    cost, conv, refined = {}, {}, {}
    bar = tqdm(total=len(names) * chi_axis.size, desc="steer", unit="solve", disable=not show)
    for name in names:
        c, ok, ref, guess = [], [], [], None
        for chi in chi_axis:
            r = steer(Swimmer(nu, k, chi * k), np.zeros(5), targets[name], T, nodes=nodes, starts=starts,
                      guess=guess)
            guess = r.control if r.converged else None
            c.append(r.cost)
            ok.append(r.converged)
            ref.append(bool(r.pmp.get("refined", False)))
            bar.update()
        cost[name], conv[name], refined[name] = np.array(c), np.array(ok), np.array(ref)
    bar.close()
    return SteeringCurve(chi_axis, float(T), {n: targets[n] for n in names}, cost, conv, refined)
