"""Which extremal is optimal, target by target: the cheapest of the steering problem's local
minima over a grid of targets, against what :func:`oddswim.steer.steer` returns by default.

Single shooting of the normal extremals from many covectors cannot be done here in floating
point: the shape relaxes at rates up to about 15, so an error in p(0) grows like exp(15 T)
(``pmp["amplification"]`` of a steering result, about 1e26 at T = 4). Each candidate extremal
is therefore found by multiple shooting (the direct method of :func:`oddswim.steer.steer`, whose
Pontryagin refinement makes it a normal extremal through every node), from many starts:

* the family of circular control loops of :func:`oddswim.steer.steer` (``starts`` of them: two,
  three, ... loops of either sense);
* continuation: the cheapest solutions of the ``continuation`` targets just before, each as
  a ``guess`` (so order the targets as a path through the grid, neighbours one after another);
* the reflection (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u), an exact symmetry at
  any k_o: where a target's mirror image is in the list and was found cheaper, its mirrored
  control starts the target once more (when q_start is its own mirror image).

The cheapest converged candidate is the synthesis's answer at that target. It is the best
found, not a proof of global optimality: a minimum that no start falls into is missed.
"""

from __future__ import annotations

import dataclasses
from typing import List, Optional

import numpy as np

from .. import PiecewiseLinear, Swimmer
from .._args import _count, _real
from ..steer import DEFAULT_STARTS, Steering, loop_start, loop_start_names, pontryagin_check, steer

__all__ = ["TargetSynthesis", "target_synthesis"]


@dataclasses.dataclass(frozen=True)
class TargetSynthesis:
    """The cheapest extremal found for each target, beside ``steer``'s default answer.

    Arrays have one row per target, in the order given. ``cost`` is the least energy of any
    converged candidate and ``winner`` the start that gave it; ``candidates`` counts the
    converged candidates weighed. ``default_cost`` is what ``steer(swimmer, q_start, target, T,
    nodes=nodes)`` returns (its default starts), and ``local`` marks the targets where that is
    above ``cost`` by more than ``tol``: there the default stops in a local minimum only.
    ``refined`` and ``conjugate_time`` are the Pontryagin check of the winner (a normal extremal
    through every node, and its first conjugate time: a local minimum needs it beyond T).
    """

    targets: np.ndarray
    T: float
    cost: np.ndarray
    winner: List[str]
    candidates: np.ndarray
    default_cost: np.ndarray
    local: np.ndarray
    refined: np.ndarray
    conjugate_time: np.ndarray
    controls: List[PiecewiseLinear]
    tol: float

    def summary(self) -> str:
        """One line: how many targets, and where the default is only a local minimum.

        Returns
        -------
        str

        Raises
        ------
        It raises nothing.

        Examples
        --------
        >>> r = target_synthesis(Swimmer(nu=2.0), [[0.01, 0, 0, 0, 0]], T=1.0, starts=1, nodes=6, progress=False)
        >>> r.summary().startswith("1 targets, 1 converged candidates")
        True
        """
        bad = np.flatnonzero(self.local)
        where = ", ".join(f"{i} ({self.default_cost[i]:.6f} > {self.cost[i]:.6f})" for i in bad)
        return (f"{len(self.cost)} targets, {int(self.candidates.sum())} converged candidates; steer's default "
                f"is only a local minimum at {len(bad)}" + (f": {where}" if where else ""))


def _default_cost(loops: List[Steering], swimmer: Swimmer, qs, q, T: float, nodes: int) -> float:
    """What ``steer``'s default returns at q. Its starts are the first loops run here, each run
    alone from the same control: pick among them as it does (the first of the converged
    runs of least cost) instead of solving them again."""
    if len(loops) < DEFAULT_STARTS:
        return steer(swimmer, qs, q, T, nodes=nodes, check=False).cost
    return max(loops[:DEFAULT_STARTS], key=lambda r: (r.runs[0]["success"], -r.cost)).cost


def _time(pmp: dict) -> float:
    t = pmp.get("conjugate_time", np.nan)
    return float(t) if isinstance(t, (int, float)) else np.nan


def target_synthesis(swimmer: Swimmer, targets, T: float, q_start=None, starts: int = 6, continuation: int = 2,
                     nodes: int = 40, tol: float = 1e-6, progress: Optional[bool] = None) -> TargetSynthesis:
    """The cheapest normal extremal found for each target, and where ``steer``'s default misses it.

    For each target, in the order given, the direct method runs from ``starts`` loops of the
    control and from the cheapest solutions of the ``continuation`` targets before it (order the
    targets so that neighbours follow each other). The cheapest converged run wins; its
    Pontryagin check is run. ``steer``'s default, for the comparison, is read off the loop runs
    it shares with these (it is run alone only when ``starts`` is below its default count).

    Parameters
    ----------
    swimmer : Swimmer
    targets : array_like, shape (n, 5)
        Target states, n >= 1.
    T : float
        The horizon, positive.
    q_start : array_like, shape (5,), optional
        The start (default: the straight shape at rest).
    starts : int
        Control loops tried at each target, at least 1.
    continuation : int
        How many of the targets just before start each target from their solutions, at least 0.
    nodes : int
        Shooting nodes, at least 4.
    tol : float
        How much dearer than the cheapest the default may be and still count as the same minimum.
    progress : bool, optional
        A progress bar over the targets (default: when there are more than 4).

    Returns
    -------
    TargetSynthesis

    Raises
    ------
    ValueError
        For targets that are not rows of five finite numbers, or a bad q_start, T, starts,
        continuation, nodes or tol.
    TypeError
        If swimmer is not a Swimmer.
    RuntimeError
        If no start converges at some target.

    Examples
    --------
    >>> r = target_synthesis(Swimmer(nu=2.0), [[0.01, 0, 0, 0, 0]], T=1.0, starts=1, nodes=6, progress=False)
    >>> bool(r.cost[0] <= r.default_cost[0] + r.tol), int(r.candidates[0]) >= 1
    (True, True)
    """
    if not isinstance(swimmer, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(swimmer).__name__}")
    goal = np.asarray(targets, dtype=float)
    if goal.ndim == 1:
        goal = goal[None, :]
    if goal.ndim != 2 or goal.shape[1] != 5 or goal.shape[0] == 0 or not np.isfinite(goal).all():
        raise ValueError(f"targets must be n >= 1 rows of five finite numbers, got shape {goal.shape}")
    T = _real("T", T)
    if not np.isfinite(T) or T <= 0:
        raise ValueError(f"T must be positive and finite, got {T}")
    tol = _real("tol", tol)
    if not np.isfinite(tol) or tol < 0:
        raise ValueError(f"tol must be finite and not negative, got {tol}")
    starts, nodes = _count("starts", starts, 1), _count("nodes", nodes, 4)
    continuation = _count("continuation", continuation, 0)
    qs = np.zeros(5) if q_start is None else q_start  # steer checks it, naming q_start
    if progress is None:
        progress = len(goal) > 4
    rows = range(len(goal))
    if progress:
        from tqdm import tqdm

        rows = tqdm(rows, desc="synthesis (targets done)", unit="target")
    found: List[PiecewiseLinear] = []
    cost, winner, count, default, refined, tconj = [], [], [], [], [], []
    for i in rows:
        q = goal[i]
        tries = [(name, loop_start(T, j)) for j, name in enumerate(loop_start_names(starts))]
        tries += [(f"continued from target {j}", found[j]) for j in range(max(0, i - continuation), i)]
        runs = [(name, steer(swimmer, qs, q, T, nodes=nodes, guess=g, check=False)) for name, g in tries]
        ok = [(r.cost, name, r) for name, r in runs if r.converged]
        if not ok:
            raise RuntimeError(f"no start converged at target {i}, {q.tolist()}: try more nodes or starts")
        best_cost, name, best = min(ok, key=lambda c: c[0])
        checked = pontryagin_check(swimmer, best, qs, q)
        found.append(best.control)
        cost.append(best_cost)
        winner.append(name)
        count.append(len(ok))
        default.append(_default_cost([r for _, r in runs[:starts]], swimmer, qs, q, T, nodes))
        refined.append(bool(checked["refined"]))
        # A winner that is not refined has no conjugate time; ``refined`` says so.
        tconj.append(_time(checked))
    # The reflection (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) maps solutions to
    # solutions of equal energy (for any k_o): where a target's mirror image is cheaper, its
    # mirrored control starts the target once more.
    flip = np.array([1.0, -1.0, -1.0, -1.0, -1.0])
    if np.array_equal(flip * np.asarray(qs, dtype=float), np.asarray(qs, dtype=float)):
        for i in range(len(goal)):
            for j in np.flatnonzero((goal == flip * goal[i]).all(axis=1)):
                if cost[j] >= cost[i] - tol:
                    continue
                mirrored = PiecewiseLinear(found[j].times, -found[j].values)
                r = steer(swimmer, qs, goal[i], T, nodes=nodes, guess=mirrored, check=False)
                count[i] += int(r.converged)
                if r.converged and r.cost < cost[i]:
                    checked = pontryagin_check(swimmer, r, qs, goal[i])
                    found[i], cost[i], winner[i] = r.control, r.cost, f"mirror of target {j}"
                    refined[i] = bool(checked["refined"])
                    tconj[i] = _time(checked)
    cost_a, default_a = np.array(cost), np.array(default)
    return TargetSynthesis(goal.copy(), T, cost_a, winner, np.array(count), default_a, default_a > cost_a + tol,
                           np.array(refined), np.array(tconj), found, tol)
