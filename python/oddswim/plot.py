"""Figures in the style of the paper. Every function returns a matplotlib Figure."""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional, Sequence

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from . import Swimmer


def _figure(**kw) -> "Figure":
    # The object-oriented API needs no display and no global pyplot state.
    from matplotlib.figure import Figure

    return Figure(**kw)


def det_l_heatmap(swimmer: "Swimmer", n: int = 256, curves: Optional[Sequence] = None, decades: float = 4.0) -> "Figure":
    """det L over the shape torus [-pi, pi)^2, like the paper's fig:detL.

    The colour scale is symmetric-logarithmic over ``decades`` decades below the maximum: red for
    det L > 0, blue for det L < 0. ``curves`` (a list of (m, 2) arrays of (alpha_m1, alpha_p1), or
    of objects with a ``points`` attribute) are drawn in black; by default they are Sigma as traced
    by :meth:`Swimmer.trace_sigma` when available, never a contour of the grid.
    """
    from matplotlib.colors import SymLogNorm

    if int(n) < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    n = int(n)
    axis = -np.pi + 2 * np.pi * np.arange(n) / n
    grid = swimmer.det_l_grid(axis, axis)
    vmax = float(np.abs(grid).max())
    fig = _figure(figsize=(6.4, 5.4))
    ax = fig.add_subplot()
    norm = SymLogNorm(linthresh=vmax * 10.0 ** (-decades), vmin=-vmax, vmax=vmax, base=10)
    step = 2 * np.pi / n
    im = ax.imshow(grid, origin="lower", cmap="RdBu_r", norm=norm,
                   extent=(-np.pi - step / 2, np.pi - step / 2, -np.pi - step / 2, np.pi - step / 2))
    fig.colorbar(im, ax=ax, label=r"$\det L$")
    if curves is None and hasattr(swimmer, "trace_sigma"):
        curves = swimmer.trace_sigma(grid=max(64, n // 2))
    for c in curves or []:
        pts = np.asarray(getattr(c, "points", c))
        # Split where the curve wraps around the torus so no line crosses the picture.
        jumps = np.where(np.abs(np.diff(pts, axis=0)).max(axis=1) > np.pi)[0] + 1
        for seg in np.split(pts, jumps):
            ax.plot(seg[:, 0], seg[:, 1], color="black", lw=1.4)
    ax.set_xlim(-np.pi, np.pi)
    ax.set_ylim(-np.pi, np.pi)
    ax.set_xlabel(r"$\alpha_{-1}$")
    ax.set_ylabel(r"$\alpha_{+1}$")
    ax.set_title(rf"$\det L$, $\nu={swimmer.nu:g}$, $\chi={swimmer.chi:g}$ (Appendix A coordinates)")
    return fig


def simulation_figure(nu: float = 2.0, eps: float = 0.3, omega: float = 4.0, chis: Sequence[float] = (0.0, 0.6),
                      growth: Optional[Sequence[float]] = None, cycles: int = 20) -> "Figure":
    """Like the paper's fig:num, for the single reciprocal input eps sin(omega t) (1, -1).

    Left: steady shape orbits for each chi in ``chis``. Centre: lab trajectories of the midpoint
    from the straight shape at rest over ``cycles`` periods. Right: steady per-cycle displacement
    and area, and the one-time (transient) rotation, against chi in ``growth``. The steady
    per-cycle rotation of this half-wave-symmetric gait is zero by the reflection symmetry, so it is
    not plotted (READING.md).
    """
    from . import Gait, Swimmer

    gait = Gait.reciprocal(eps, omega, (1.0, -1.0))
    growth = np.linspace(0.0, 1.0, 11) if growth is None else np.asarray(growth, float)
    fig = _figure(figsize=(13.5, 4.2), layout="constrained")
    ax_shape, ax_lab, ax_growth = fig.subplots(1, 3)
    for chi in chis:
        s = Swimmer(nu, 1.0, chi)
        orbit = s.steady_orbit(gait, n=400)
        ax_shape.plot(orbit[:, 4], orbit[:, 5], label=rf"$\chi={chi:g}$")
        t = np.linspace(0, cycles * gait.period, 40 * cycles + 1)
        _, q = s.simulate(gait, t[-1], t_eval=t)
        ax_lab.plot(q[:, 0], q[:, 1], label=rf"$\chi={chi:g}$")
    ax_shape.set(xlabel=r"$\alpha_{-1}$", ylabel=r"$\alpha_{+1}$", title="steady shape orbit")
    ax_shape.set_aspect("equal", adjustable="datalim")
    ax_shape.legend()
    ax_lab.set(xlabel="x", ylabel="y", title=f"lab trajectory, {cycles} cycles")
    ax_lab.set_aspect("equal", adjustable="datalim")
    ax_lab.legend()
    disp, area, rot = [], [], []
    for chi in growth:
        tr = Swimmer(nu, 1.0, chi).transient(gait, cycles=12)
        disp.append(tr.steady.displacement)
        area.append(abs(tr.steady.area))
        rot.append(abs(tr.one_time_rotation))
    ax_growth.plot(growth, disp, "o-", label=r"$|\Delta\mathbf{x}|$ per cycle")
    ax_growth.plot(growth, rot, "s-", label=r"$|\Delta\vartheta|$ one-time (transient)")
    ax_growth.plot(growth, area, "^-", label="|shape area|")
    ax_growth.set(xlabel=r"$\chi = k_o/k$", yscale="log", title=rf"growth with $\chi$ ($\nu={nu:g}$)")
    ax_growth.legend(fontsize="small")
    return fig


def rotator_figure(chi: float = 0.6, eps: float = 0.3, omega: float = 4.0, cycles: int = 40,
                   gait=None) -> "Figure":
    """Like the paper's fig:rotator: nu = 1 against nu = 2 at the given chi.

    Left: net centroid displacement |X(t) - X(0)|; right: orientation theta(t). The default gait is
    the single reciprocal input of Table 1; pass another :class:`oddswim.Gait` (for instance one
    with a second harmonic, which is not half-wave symmetric) to compare.
    """
    from . import Gait, Swimmer

    gait = Gait.reciprocal(eps, omega, (1.0, -1.0)) if gait is None else gait
    t = np.linspace(0, cycles * gait.period, 20 * cycles + 1)
    fig = _figure(figsize=(10, 4), layout="constrained")
    ax_d, ax_t = fig.subplots(1, 2)
    for nu in (1.0, 2.0):
        _, q = Swimmer(nu, 1.0, chi).simulate(gait, t[-1], t_eval=t)
        ax_d.plot(t, np.hypot(q[:, 0] - q[0, 0], q[:, 1] - q[0, 1]), label=rf"$\nu={nu:g}$")
        ax_t.plot(t, q[:, 2], label=rf"$\nu={nu:g}$")
    ax_d.set(xlabel="t", ylabel=r"$|\mathbf{X}(t)-\mathbf{X}(0)|$", title=rf"centroid displacement, $\chi={chi:g}$")
    ax_t.set(xlabel="t", ylabel=r"$\vartheta(t)$", title="orientation")
    ax_d.legend()
    ax_t.legend()
    return fig
