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
