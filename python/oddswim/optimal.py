"""Energy-optimal periodic strokes at finite amplitude: the paper's open Problem prob:opt for
closed gaits (Theorem thm:cost and Table 2 hold only at vanishing amplitude).

* :func:`cycle_gradient`: per-cycle quantities of the steady periodic orbit of a Fourier gait and
  their exact gradients in its coefficients, from order-1 jets carried through the integrator;
  the steady orbit's start moves with the coefficients through the implicit function theorem.
* :func:`stroke`: maximise a per-cycle net motion at fixed control energy
  J = (1/2) int_0^T |u|^2 dt = (T/4) |c|^2, with scipy's SLSQP and several starts.
* :func:`cost_curve`: J*(chi)/J*(0) at finite amplitude for a fixed per-cycle motion, beside its
  small-amplitude limit.
* :func:`steer`: point-to-point steering at least energy by multiple shooting, checked against the
  Pontryagin conditions (it lives in :mod:`oddswim.steer`).

Coefficients c follow :meth:`oddswim.Gait.fourier` (index 4n + 2j + s: harmonic n + 1, joint j,
cos/sin), with zero mean. Objectives: ``"x"`` (dx, the body-frame displacement along the
swimmer's axis, per cycle), ``"speed"`` (|(dx, dy)| per cycle), ``"theta"`` (rotation per cycle)
and ``"area"`` (signed shape area).
"""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import Gait, Swimmer, _core, cost
from ._args import _count, _floats, _real
from ._output import emit_json
from .gait import SteadyCycle
from .steer import Steering, steer

__all__ = ["OBJECTIVES", "cycle_gradient", "Stroke", "stroke", "CostCurve", "cost_curve", "Steering", "steer"]

OBJECTIVES: Tuple[str, ...] = ("x", "speed", "theta", "area")

# Dormand-Prince tolerances of the optimiser's expansions: far below what SLSQP resolves.
_METHOD = ("dopri", 0, 1e-10, 1e-11)


def _swimmer(s) -> Swimmer:
    if not isinstance(s, Swimmer):
        raise TypeError(f"swimmer must be an oddswim.Swimmer, got {type(s).__name__}")
    return s


def _coeffs(c) -> np.ndarray:
    c = _floats("coeffs", c).ravel()
    if c.size not in (4, 8, 12) or not np.all(np.isfinite(c)):
        raise ValueError(f"coeffs must be 4, 8 or 12 finite numbers (4 per harmonic), got {c.size}")
    return np.ascontiguousarray(c)


def cycle_gradient(swimmer: Swimmer, omega: float, coeffs, steady: bool = True,
                   guess: Optional[Tuple[float, float]] = None) -> Dict[str, Tuple[float, np.ndarray]]:
    """Per-cycle values and exact gradients in the gait coefficients c.

    Of x, y, theta and the shape area per cycle, and of the shape alpha_m1, alpha_p1 after one
    period: on the steady orbit (where the shape after one period is the orbit's start) or from
    rest at the straight shape.

    Parameters
    ----------
    swimmer : Swimmer
    omega : float
        The gait's angular frequency, positive.
    coeffs : array_like, shape (H, 2, 2) or (4 H,)
        The gait's Fourier coefficients (:meth:`oddswim.Gait.fourier`'s layout).
    steady : bool
        On the steady orbit (True) or from rest.
    guess : tuple of two floats, optional
        A start for the steady orbit's Newton iteration, for instance a nearby gait's.

    Returns
    -------
    dict
        ``{name: (value, gradient)}`` for x, y, theta, area, alpha_m1 and alpha_p1.

    Raises
    ------
    ValueError
        For omega not positive, malformed coefficients, or a steady orbit that is not found.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> import numpy as np
    >>> from oddswim import Gait, Swimmer
    >>> sw, c = Swimmer(nu=2.0), np.array([0.0, 0.3, 0.3, 0.0])
    >>> g = cycle_gradient(sw, 4.0, c)
    >>> cycle = sw.steady_cycle(Gait.fourier(4.0, c.reshape(1, 2, 2)))
    >>> bool(abs(g["x"][0] - cycle.dx) < 1e-10 * abs(cycle.dx)), g["x"][1].shape
    (True, (4,))
    """
    s = _swimmer(swimmer)
    omega = _real("omega", omega)
    g = None if guess is None else (float(guess[0]), float(guess[1]))
    d = _core.period_forms(s._core, omega, _coeffs(coeffs), 1, bool(steady), _METHOD, g)
    return {k: (float(v[0]), np.asarray(v[1])) for k, v in d["components"].items()}


class _Evaluator:
    """The objective and its gradient along an optimisation, each steady orbit's Newton iteration
    warm-started from the previous one (the optimiser's steps are small)."""

    def __init__(self, s: Swimmer, omega: float, objective: str):
        self.s, self.omega, self.f = s, omega, _objective(objective)
        self.start: Optional[Tuple[float, float]] = None

    def __call__(self, c):
        g = cycle_gradient(self.s, self.omega, c, guess=self.start)
        self.start = (g["alpha_m1"][0], g["alpha_p1"][0])
        return self.f(g)


def _objective(name: str):
    if name not in OBJECTIVES:
        raise ValueError(f"objective must be one of {OBJECTIVES}, got {name!r}")

    def f(g):
        if name == "speed":
            (x, gx), (y, gy) = g["x"], g["y"]
            r = np.hypot(x, y)
            return r, (x * gx + y * gy) / max(r, 1e-300)
        return g[name]

    return f


@dataclasses.dataclass(frozen=True)
class Stroke:
    """The optimal stroke at fixed energy.

    ``gait`` is the optimal :class:`~oddswim.Gait`; ``value`` the per-cycle objective on its steady
    orbit; ``energy`` its control energy (1/2) int |u|^2 dt; ``work`` the joints' mechanical work per
    cycle; ``cycle`` the full :class:`~oddswim.SteadyCycle`. ``runs`` records every optimiser run
    (start, success, value, iterations, message); ``converged`` is False unless the best run
    reported success and meets the energy constraint.
    """

    objective: str
    coefficients: np.ndarray
    gait: Gait
    value: float
    energy: float
    work: float
    cycle: SteadyCycle
    runs: List[dict]
    converged: bool


def _starts(s: Swimmer, omega: float, harmonics: int, objective: str, radius: float, starts: int,
            seed: int) -> List[Tuple[str, np.ndarray]]:
    """The small-amplitude optimum (both signs) and seeded random directions, on the energy sphere."""
    out: List[Tuple[str, np.ndarray]] = []
    if objective == "theta":
        t = cost.turn(s, omega, harmonics, steady=True, starts=4, seed=seed)
        out.append(("small-amplitude cubic optimum", t.coefficients))
    else:
        sa = cost.small_amplitude(s, omega, harmonics, steady=True)
        w, v = np.linalg.eigh(sa.Q["x" if objective == "speed" else objective])
        out.append(("small-amplitude optimum", v[:, -1]))
        if objective == "speed":
            out.append(("small-amplitude backward optimum", v[:, 0]))
    out += [(f"{name} (sign reversed)", -c) for name, c in out]
    rng = np.random.default_rng(seed)
    out += [("random", rng.standard_normal(4 * harmonics)) for _ in range(max(0, starts - len(out)))]
    return [(name, radius * c / np.linalg.norm(c)) for name, c in out]


def _maximise_on_sphere(ev: "_Evaluator", c0: np.ndarray, radius2: float, maxiter: int) -> dict:
    """One SLSQP run: maximise the objective over |c|^2 = radius2 from c0 (rescaled onto it)."""
    from scipy.optimize import minimize

    def neg(c):
        v, g = ev(c)
        return -v, -g

    c0 = np.asarray(c0, dtype=float) * np.sqrt(radius2) / np.linalg.norm(c0)
    res = minimize(neg, c0, jac=True, method="SLSQP",
                   constraints=[{"type": "eq", "fun": lambda c: c @ c - radius2, "jac": lambda c: 2 * c}],
                   options={"maxiter": maxiter, "ftol": 1e-14})
    feasible = bool(abs(res.x @ res.x / radius2 - 1) < 1e-8)
    return {"success": bool(res.success) and feasible, "value": float(-res.fun), "iterations": int(res.nit),
            "message": str(res.message), "x": res.x}


def stroke(swimmer: Swimmer, omega: float, harmonics: int = 2, objective: str = "x", energy: float = 0.07,
           starts: int = 4, seed: int = 0, maxiter: int = 200) -> Stroke:
    """The energy-optimal stroke: maximise a per-cycle objective on the steady orbit over Fourier
    gaits at fixed control energy.

    The optimiser is scipy's SLSQP with the exact gradient (:func:`cycle_gradient`) and the exact
    constraint (T/4)|c|^2 = energy. The global optimum is sought from the small-amplitude
    optimum (the top eigenvector of the steady quadratic form, or the cubic turn's maximiser),
    its reversal, and seeded random directions, ``starts`` runs in all; the best converged run
    wins.

    Parameters
    ----------
    swimmer : Swimmer
    omega : float
        The gaits' angular frequency, positive.
    harmonics : int
        Harmonics per joint, 1-3.
    objective : str
        One of ``OBJECTIVES``: "x", "y", "theta", "area" or "speed".
    energy : float
        The control energy (1/2) int |u|^2 dt, positive.
    starts : int
        Optimiser runs, at least 1.
    seed : int
        The random starts' seed.
    maxiter : int
        SLSQP's iterations per run.

    Returns
    -------
    Stroke

    Raises
    ------
    ValueError
        For an unknown objective, harmonics outside 1-3, or energy or omega not positive.
    TypeError
        If swimmer is not a Swimmer.

    Examples
    --------
    >>> from oddswim import Swimmer
    >>> s = stroke(Swimmer(nu=2.0), 4.0, harmonics=1, energy=0.01, starts=2)
    >>> s.converged, bool(abs(s.energy - 0.01) < 1e-8)
    (True, True)
    """
    s = _swimmer(swimmer)
    omega = _real("omega", omega)
    harmonics = _count("harmonics", harmonics, 1)
    if harmonics > 3:
        raise ValueError(f"harmonics must be 1, 2 or 3, got {harmonics}")
    energy = _real("energy", energy)
    if not np.isfinite(energy) or energy <= 0:
        raise ValueError(f"energy must be positive and finite, got {energy}")
    period = 2 * np.pi / omega
    radius2 = 4 * energy / period
    ev = _Evaluator(s, omega, objective)
    runs, best = [], None
    for name, c0 in _starts(s, omega, harmonics, objective, np.sqrt(radius2), _count("starts", starts, 1), seed):
        ev.start = None
        res = _maximise_on_sphere(ev, c0, radius2, _count("maxiter", maxiter, 1))
        runs.append({"start": name, **res})
        if best is None or (res["success"], res["value"]) > (best[0], best[1]):
            best = (res["success"], res["value"], res["x"])
    if best is None:  # _starts yields at least one start; a guard that survives python -O
        raise RuntimeError("the optimiser was given no start")
    ok, value, c = best
    gait = Gait.fourier(omega, c.reshape(harmonics, 2, 2))
    cyc = s.steady_cycle(gait)
    return Stroke(objective, c, gait, float(_objective(objective)(cycle_gradient(s, omega, c))[0]), cyc.energy,
                  cyc.work, cyc, runs, ok)


@dataclasses.dataclass(frozen=True)
class CostCurve:
    """J*(chi)/J*(0) at finite amplitude.

    ``ratio[i, j]`` is the minimal energy of the per-cycle motion ``targets[i]`` at ``chis[j]``,
    over its minimal energy at chi = 0, which is ``energies[i]``. ``small_amplitude`` is the
    limit mu(0)/mu(chi) of the steady quadratic form (``None`` for the turn, whose form is cubic).
    ``converged`` flags every optimisation. ``strokes[i]`` holds the optimal strokes at energy
    ``energies[i]``: at chi = 0 first, then at each of ``chis``.
    """

    chis: np.ndarray
    energies: np.ndarray
    targets: np.ndarray
    ratio: np.ndarray
    small_amplitude: Optional[np.ndarray]
    converged: np.ndarray
    strokes: Optional[List[List[Stroke]]] = None


def cost_curve(nu: float, k: float, omega: float, chis, objective: str = "x",
               energies=(1e-4, 1e-3, 1e-2, 0.07), harmonics: int = 2, starts: int = 4,
               seed: int = 0, tol: float = 1e-10) -> CostCurve:
    """Finite-amplitude optimal cost ratios J*(chi)/J*(0).

    For each energy J0 the target is the best per-cycle ``objective`` at chi = 0 with energy J0
    (:func:`stroke`). At each chi the least energy that reaches the target is the J with
    D*(J) = target, D*(J) the best objective at energy J: a fixed-point iteration
    J <- J target / D*(J) (exact where D* is linear in J, as at small amplitude), each D* a
    warm-started SLSQP run, until the target is met to ``tol``.

    Parameters
    ----------
    nu, k : float
        Drag ratio and stiffness.
    omega : float
        The gaits' angular frequency, positive.
    chis : array_like
        Odd ratios ko / k, finite.
    objective : {"x", "area", "speed"}
    energies : array_like
        The energies J0 at chi = 0, positive.
    harmonics : int
        Harmonics per joint, 1-3.
    starts : int
        Optimiser runs per stroke.
    seed : int
        The random starts' seed.
    tol : float
        The relative tolerance on the target.

    Returns
    -------
    CostCurve

    Raises
    ------
    ValueError
        For another objective, or chis or energies that are not finite (and positive).

    Examples
    --------
    >>> curve = cost_curve(2.0, 1.0, 4.0, [0.3], energies=[1e-3], harmonics=1, starts=1)
    >>> curve.ratio.shape, bool(curve.converged.all())
    ((1, 1), True)
    """
    if objective not in ("x", "area", "speed"):
        raise ValueError(f"objective must be 'x', 'area' or 'speed' for a cost curve, got {objective!r}")
    chi_axis = np.atleast_1d(_floats("chis", chis))
    levels = np.atleast_1d(_floats("energies", energies))
    if chi_axis.ndim != 1 or not np.all(np.isfinite(chi_axis)):
        raise ValueError(f"chis must be a 1-D array of finite numbers, got {chis!r}")
    if levels.ndim != 1 or not np.all(np.isfinite(levels) & (levels > 0)):
        raise ValueError(f"energies must be positive and finite, got {energies!r}")
    omega = _real("omega", omega)
    period = 2 * np.pi / omega
    ratio = np.empty((levels.size, chi_axis.size))
    conv = np.zeros_like(ratio, dtype=bool)
    targets = np.empty(levels.size)
    strokes: List[List[Stroke]] = []
    for i, j0 in enumerate(levels):
        base = stroke(Swimmer(nu, k, 0.0), omega, harmonics, objective, j0, starts, seed)
        targets[i] = base.value
        strokes.append([base])
        for j, chi in enumerate(chi_axis):
            s = Swimmer(nu, k, chi * k)
            first = stroke(s, omega, harmonics, objective, j0, starts, seed)
            strokes[i].append(first)
            energy, c, ok = j0, first.coefficients, first.converged
            value = first.value
            ev = _Evaluator(s, omega, objective)
            for _ in range(30):
                if abs(value / base.value - 1) <= tol:
                    break
                energy *= base.value / value
                r = _maximise_on_sphere(ev, c, 4 * energy / period, 200)
                c, value, ok = r["x"], r["value"], ok and r["success"]
            conv[i, j] = ok and base.converged and abs(value / base.value - 1) <= tol
            ratio[i, j] = energy / j0
    limit = None
    if objective in ("x", "area"):
        limit = cost.table2(nu, k, omega, chi_axis, component=objective, harmonics=harmonics, steady=True)
    return CostCurve(chi_axis, levels, targets, ratio, limit, conv, strokes)



def add_arguments(ap) -> None:
    """The options of ``oddswim optimise``."""
    ap.add_argument("--nu", type=float, default=2.0, help="drag ratio (default: %(default)s)")
    ap.add_argument("--k", type=float, default=1.0, help="stiffness (default: %(default)s)")
    ap.add_argument("--ko", type=float, default=0.6, help="odd modulus (default: %(default)s)")
    ap.add_argument("--omega", type=float, default=4.0, help="angular frequency (default: %(default)s)")
    ap.add_argument("--harmonics", type=int, default=2, help="1, 2 or 3 (default: %(default)s)")
    ap.add_argument("--objective", choices=OBJECTIVES, default="x", help="per-cycle motion to maximise")
    ap.add_argument("--energy", type=float, default=0.0707,
                    help="control energy (1/2) int |u|^2 dt per cycle (default: %(default)s, Table 1's gait)")
    ap.add_argument("--starts", type=int, default=4, help="optimiser starts (default: %(default)s)")
    ap.add_argument("--out", help="write the JSON here instead of standard output")


def run_cli(args) -> int:
    """``oddswim optimise``: one optimal stroke as JSON; exit status 2 for bad input."""
    import sys

    try:
        st = stroke(Swimmer(args.nu, args.k, args.ko), args.omega, args.harmonics, args.objective, args.energy,
                    args.starts)
    except (ValueError, TypeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    c = st.cycle
    doc = {"nu": args.nu, "k": args.k, "ko": args.ko, "omega": args.omega, "objective": st.objective,
           "value": st.value, "energy": st.energy, "work": st.work, "converged": st.converged,
           "coeffs": st.coefficients.reshape(-1, 2, 2).tolist(),
           "cycle": {"dx": c.dx, "dy": c.dy, "dtheta": c.dtheta, "area": c.area, "alpha0": list(c.alpha0)},
           "runs": [{k: v for k, v in r.items() if k != "x"} for r in st.runs]}
    return emit_json(doc, args.out, indent=2)


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="oddswim optimise", description=stroke.__doc__,
                                 epilog="Example: oddswim optimise --ko 0.6 --objective x --energy 0.0707 --out stroke.json",
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(ap)
    return run_cli(ap.parse_args(argv))
