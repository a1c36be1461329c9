"""Figures in the style of the paper. Every function returns a matplotlib Figure."""

from __future__ import annotations

from typing import TYPE_CHECKING, Optional, Sequence

import numpy as np

from ._args import RationalLike

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from . import Swimmer


def _figure(**kw) -> "Figure":
    # The object-oriented API needs no display and no global pyplot state.
    from matplotlib.figure import Figure

    return Figure(**kw)


def det_l_heatmap(swimmer: "Swimmer", n: int = 256, curves: Optional[Sequence] = None, decades: float = 4.0,
                  weak_drift=None) -> "Figure":
    """det L over the shape torus [-pi, pi)^2, like the paper's fig:detL.

    The colour scale is symmetric-logarithmic over ``decades`` decades below the maximum: red
    for det L > 0, blue for det L < 0. Curves are drawn in black: by default Sigma as traced by
    :meth:`oddswim.Swimmer.trace_sigma`, never a contour of the grid.

    Parameters
    ----------
    swimmer : Swimmer
    n : int
        Grid points per axis.
    curves : sequence, optional
        (m, 2) arrays of (alpha_m1, alpha_p1), or objects with a ``points`` attribute.
    decades : float
        The decades of the colour scale.
    weak_drift : array_like or bool, optional
        A 2 x 2 weight W (or True for W = I): draw the boundary alpha^T W alpha = 1 of the
        weak-drift domain of Proposition prop:indicatrix, dashed.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For n < 2, decades not positive, or a bad weight.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oddswim import Swimmer
    >>> fig = det_l_heatmap(Swimmer(nu=2.0), n=32, curves=[], weak_drift=True)
    >>> len(fig.axes) >= 1
    True
    """
    from matplotlib.colors import SymLogNorm

    if int(n) < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    if not (np.isfinite(decades) and decades > 0):
        raise ValueError(f"decades must be positive and finite, got {decades!r}")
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
    if weak_drift is not None and weak_drift is not False:
        from ._args import control_weight

        w = control_weight(None if weak_drift is True else weak_drift)
        # The ellipse alpha^T W alpha = 1: alpha = W^{-1/2} (cos t, sin t).
        vals, vecs = np.linalg.eigh(w)
        t = np.linspace(0, 2 * np.pi, 400)
        ell = vecs @ np.diag(vals ** -0.5) @ np.vstack([np.cos(t), np.sin(t)])
        ax.plot(ell[0], ell[1], color="0.2", lw=1.2, ls="--", label=r"$\alpha^T W \alpha = 1$ (weak drift)")
        ax.legend(loc="upper right", fontsize=8)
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
    from the straight shape at rest over ``cycles`` periods. Right: steady per-cycle
    displacement and area, and the one-time (transient) rotation, against chi in ``growth``. The
    steady per-cycle rotation of this half-wave-symmetric gait is zero by the reflection
    symmetry, so it is not plotted.

    Parameters
    ----------
    nu : float
        Drag ratio.
    eps, omega : float
        The input's amplitude and frequency.
    chis : sequence of float
        Odd ratios for the orbits and trajectories.
    growth : sequence of float, optional
        Odd ratios for the right panel (default: 0 to 1).
    cycles : int
        Periods of the trajectories.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For bad model or gait parameters.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = simulation_figure(chis=(0.0,), growth=(0.0, 0.5), cycles=2)
    >>> len(fig.axes)
    3
    """
    from . import Gait, Swimmer

    gait = Gait.reciprocal(eps, omega, (1.0, -1.0))
    chi_axis = np.linspace(0.0, 1.0, 11) if growth is None else np.asarray(growth, float)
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
    for chi in chi_axis:
        tr = Swimmer(nu, 1.0, chi).transient(gait, cycles=12)
        disp.append(tr.steady.displacement)
        area.append(abs(tr.steady.area))
        rot.append(abs(tr.one_time_rotation))
    ax_growth.plot(chi_axis, disp, "o-", label=r"$|\Delta\mathbf{x}|$ per cycle")
    ax_growth.plot(chi_axis, rot, "s-", label=r"$|\Delta\vartheta|$ one-time (transient)")
    ax_growth.plot(chi_axis, area, "^-", label="|shape area|")
    ax_growth.set(xlabel=r"$\chi = k_o/k$", yscale="log", title=rf"growth with $\chi$ ($\nu={nu:g}$)")
    ax_growth.legend(fontsize="small")
    return fig


def rotator_figure(chi: float = 0.6, eps: float = 0.3, omega: float = 4.0, cycles: int = 40,
                   gait=None) -> "Figure":
    """Like the paper's fig:rotator: nu = 1 against nu = 2 at the given chi.

    Left: net centroid displacement |X(t) - X(0)|; right: orientation theta(t). The default gait
    is the single reciprocal input of Table 1; pass another :class:`oddswim.Gait` (for instance
    one with a second harmonic, which is not half-wave symmetric) to compare.

    Parameters
    ----------
    chi : float
        The odd ratio.
    eps, omega : float
        The default gait's amplitude and frequency.
    cycles : int
        Periods integrated.
    gait : Gait, optional
        Another gait.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For bad gait parameters.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> len(rotator_figure(cycles=2).axes)
    2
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


def cost_figure(nu: float = 2.0, k: float = 1.0, omega: float = 4.0, chis: Optional[Sequence[float]] = None,
                turn_chis: Sequence[float] = (0.0, 0.3, 0.6, 1.0), turn_ratios: Optional[dict] = None) -> "Figure":
    """Small-amplitude optimal cost J*(chi)/J*(0) on the full model, against the closed forms and
    the paper's Table 2.

    Curves: a fixed forward displacement (+x) and a displacement of either sign (|x|) from rest
    on closed gaits; a fixed turn (cubic order, steady orbit and from rest, at ``turn_chis`` and
    their negatives, since the turn's cost is even in chi); eq. (closedform) with a = 9.6 and
    the spectral-radius form with the model's full C0. Markers: Table 2 and its caption.

    Parameters
    ----------
    nu, k, omega : float
        Drag ratio, stiffness and the gaits' frequency.
    chis : sequence of float, optional
        The curves' odd ratios (default: -1 to 1).
    turn_chis : sequence of float
        The turn's odd ratios, non-negative.
    turn_ratios : dict, optional
        ``{True: ratios, False: ratios}`` of the turn at ``turn_chis`` on the steady orbit and
        from rest, where a caller has them already (the main job's Table 2 row).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For bad parameters, or turn ratios of the wrong length.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = cost_figure(chis=[0.0, 0.5], turn_chis=(0.0, 0.5), turn_ratios={True: [1.0, 0.8], False: [1.0, 0.8]})
    >>> len(fig.axes) >= 1
    True
    """
    from . import Swimmer, cost, paper

    if turn_ratios is not None:
        want = len(turn_chis)
        for steady in (True, False):
            if steady not in turn_ratios or len(turn_ratios[steady]) != want:
                raise ValueError(f"turn_ratios must map True and False to {want} ratios (one per turn_chis), "
                                 f"got {turn_ratios!r}")
    axis = np.linspace(-1, 1, 21) if chis is None else np.asarray(chis, dtype=float)
    fig = _figure(figsize=(7.2, 4.8))
    ax = fig.add_subplot()
    # One expansion per chi serves both curves: mu(chi) for +x, the largest |eigenvalue| for |x|.
    mus = cost.mu_extremes(nu, k, omega, axis)
    signed, either = mus[:, 1], np.abs(mus).max(axis=1)
    ax.plot(axis, signed[0] / signed[1:], color="C0", lw=2, label="full model, fixed +x (from rest, ker B)")
    ax.plot(axis, either[0] / either[1:], color="C0", lw=1.2, ls="--",
            label="full model, fixed |x| (either direction)")
    tc = np.asarray(turn_chis, dtype=float)
    for steady, colour, name in ((True, "C3", "steady orbit"), (False, "C1", "from rest, closed")):
        if turn_ratios is not None:
            r = np.asarray(turn_ratios[steady], dtype=float)
        else:
            r = np.concatenate([[1.0], cost.turn_table(nu, k, omega, tc[tc > 0], steady=steady)]) if np.any(tc == 0) \
                else cost.turn_table(nu, k, omega, tc, steady=steady)
        x = np.concatenate([-tc[::-1], tc]) if np.any(tc == 0) else tc
        y = np.concatenate([r[::-1], r]) if np.any(tc == 0) else r
        ax.plot(x, y, "o-", color=colour, ms=4, lw=1.2, label=f"full model, fixed turn (cubic), {name}")
    ax.plot(axis, cost.closed_form(axis, 9.6, omega), color="0.4", lw=1.2, ls=":", label="eq. (closedform), a = 9.6")
    ax.plot(axis, cost.closed_form_full(Swimmer(nu, k, 0.0), omega, axis), color="C2", lw=1.2,
            label="spectral radius with the full C0")
    ax.plot(paper.TABLE2_CHI, paper.TABLE2_FULL, "ks", ms=6, mfc="none", label="paper, Table 2")
    ax.plot(paper.TABLE2_CHI, paper.TABLE2_CLOSED_FORM, "k^", ms=6, mfc="none", label="paper, caption of Table 2")
    ax.set_xlabel(r"$\chi = k_o / k$")
    ax.set_ylabel(r"$J^\star(\chi) / J^\star(0)$")
    ax.set_ylim(0, 1.6)
    ax.set_title(rf"Small-amplitude optimal cost, $\nu={nu:g}$, $\omega={omega:g}$, two harmonics")
    ax.legend(fontsize=7, loc="upper center", ncol=2)
    ax.grid(alpha=0.3)
    return fig


def optimal_figure(nu: float = 2.0, k: float = 1.0, omega: float = 4.0, chis: Sequence[float] = (0.0, 0.3, 0.6, 1.0),
                   energy: float = 0.0707, n: int = 128, curve=None) -> "Figure":
    """Energy-optimal forward strokes at finite amplitude (the open Problem prob:opt).

    Left: the steady shape loops of the optimal +x stroke at control energy ``energy`` for each
    chi, over the det L map (chi = 0.6). Right: the finite-amplitude cost ratio J*(chi)/J*(0) at
    that energy and at 1e-4, beside the small-amplitude limit and the paper's Table 2. The
    strokes run two at a time.

    Parameters
    ----------
    nu, k, omega : float
        Drag ratio, stiffness and the gaits' frequency.
    chis : sequence of float
        Odd ratios, the first 0.
    energy : float
        The strokes' control energy.
    n : int
        Points per drawn loop.
    curve : oddswim.optimal.CostCurve, optional
        :func:`oddswim.optimal.cost_curve` at the positive ``chis``, if the caller has it
        already (the main job's row); otherwise it is computed.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For bad parameters.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from oddswim.optimal import cost_curve
    >>> curve = cost_curve(2.0, 1.0, 4.0, [0.3], energies=[1e-4, 0.01], harmonics=2, starts=1)
    >>> len(optimal_figure(chis=(0.0, 0.3), energy=0.01, n=32, curve=curve).axes)
    2
    """
    from matplotlib.colors import SymLogNorm

    from . import Swimmer, optimal, paper

    fig = _figure(figsize=(12, 5), layout="constrained")
    ax, bx = fig.subplots(1, 2)
    axis = -np.pi + 2 * np.pi * np.arange(n) / n
    grid = Swimmer(nu, k, 0.6 * k).det_l_grid(axis, axis)
    vmax = float(np.abs(grid).max())
    ax.imshow(grid, origin="lower", cmap="RdBu_r", norm=SymLogNorm(linthresh=vmax * 1e-4, vmin=-vmax, vmax=vmax),
              extent=(-np.pi, np.pi, -np.pi, np.pi), alpha=0.5)
    known = {}
    if curve is not None and curve.strokes is not None and energy in list(curve.energies):
        row = curve.strokes[list(curve.energies).index(energy)]
        known = dict(zip([0.0, *curve.chis], row))

    def loop(chi):
        s = Swimmer(nu, k, chi * k)
        st = known.get(float(chi)) or optimal.stroke(s, omega, 2, "x", energy)
        return st, s.steady_orbit(st.gait, n=200)

    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        loops = list(pool.map(loop, chis))
    for chi, (st, orbit) in zip(chis, loops):
        ax.plot(orbit[:, 4], orbit[:, 5], lw=1.8, label=rf"$\chi={chi:g}$: dx = {st.value:.4f}/cycle")
    lim = 1.1 * max(0.5, float(np.abs(ax.lines[-1].get_xydata()).max())) if ax.lines else np.pi
    ax.set(xlim=(-lim, lim), ylim=(-lim, lim), xlabel=r"$\alpha_{-1}$", ylabel=r"$\alpha_{+1}$",
           title=f"optimal +x strokes at energy {energy:g} (over det L, chi = 0.6)")
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    positive = np.array([c for c in chis if c > 0], dtype=float)
    cc = curve if curve is not None else optimal.cost_curve(nu, k, omega, positive, "x", energies=(1e-4, energy))
    xs = np.concatenate([[0.0], positive])
    for i, e in enumerate(cc.energies):
        bx.plot(xs, np.concatenate([[1.0], cc.ratio[i]]), "o-", label=f"finite amplitude, J = {e:g}")
    if cc.small_amplitude is not None:
        bx.plot(xs, np.concatenate([[1.0], cc.small_amplitude]), "k--", label="small-amplitude limit (steady orbit)")
    bx.plot(paper.TABLE2_CHI, paper.TABLE2_FULL, "ks", mfc="none", label="paper, Table 2")
    bx.set(xlabel=r"$\chi$", ylabel=r"$J^\star(\chi)/J^\star(0)$", title="optimal cost of a fixed per-cycle dx",
           ylim=(0, 1.05))
    bx.grid(alpha=0.3)
    bx.legend(fontsize=8)
    return fig


def curvature_figure(nus: Sequence[float] = (2.0, 1.0), k: float = 1.0, ko: float = 0.6, n: int = 256,
                     gaits: Optional[Sequence] = None, mp_grid: int = 64) -> "Figure":
    """The curvature D = dA + [A_1, A_2] of x, y and theta over the shape torus, in the central
    link's frame and in minimum-perturbation coordinates, one row per (nu, frame), with gait loops
    drawn on them (:mod:`oddswim.connection`).

    Each loop's legend gives its area integral of D beside the exact per-cycle motion of its
    steady orbit, in that row's frame.

    Parameters
    ----------
    nus : sequence of float
        The drag ratios, one pair of rows each.
    k, ko : float
        The stiffness and odd modulus (the gaits' steady loops depend on them; D does not).
    n : int
        Grid points per angle, at least 8.
    gaits : sequence of (str, Gait), optional
        Named gaits (default: Table 1's single reciprocal input, and one with a second harmonic).
    mp_grid : int
        The grid of the minimum-perturbation Poisson solve.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If n < 8 or a parameter is out of range.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> len(curvature_figure(nus=(1.0,), n=16, gaits=[], mp_grid=16).axes)
    12
    """
    from . import Gait, Swimmer
    from . import connection as C

    if n < 8:
        raise ValueError(f"n must be at least 8, got {n}")
    if gaits is None:
        gaits = [("reciprocal", Gait.reciprocal(0.3, 4.0, (1.0, -1.0))),
                 ("two harmonics", Gait.fourier(4.0, [[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.05, 0.0]]]))]
    axis = np.linspace(-np.pi, np.pi, n, endpoint=False)
    rows = len(nus) * 2
    fig = _figure(figsize=(13, 3.6 * rows), layout="constrained")
    axes = fig.subplots(rows, 3, squeeze=False)
    names = ("x", "y", r"\vartheta")
    for i, nu in enumerate(nus):
        s = Swimmer(nu, k, ko)
        for j, frame in enumerate((C.BodyFrame.central(), C.BodyFrame.minimum_perturbation(s, mp_grid))):
            row = axes[2 * i + j]
            d = C.connection_maps(s, axis, axis, frame).curvature
            loops = [(name, C.steady_loop(s, g, 128), C.displacement_estimate(s, g, frame, 128)) for name, g in gaits]
            for c, ax in enumerate(row):
                lim = float(np.abs(d[..., c]).max()) or 1.0
                mesh = ax.pcolormesh(axis, axis, d[..., c], cmap="RdBu_r", vmin=-lim, vmax=lim, shading="nearest")
                fig.colorbar(mesh, ax=ax, shrink=0.85)
                for name, loop, est in loops:
                    closed = np.vstack([loop, loop[:1]])
                    ax.plot(closed[:, 0], closed[:, 1], lw=1.2,
                            label=f"{name}: $\\iint D$ {est.estimate[c]:+.2e}, exact {est.exact[c]:+.2e}")
                if loops:
                    ax.legend(fontsize=6, loc="lower left")
                ax.set(xlabel=r"$\alpha_{-1}$", ylabel=r"$\alpha_{+1}$", aspect="equal",
                       title=rf"$D_{{{names[c]}}}$, $\nu={nu:g}$, {frame.name}")
    return fig


def sphere_figure(nu: RationalLike = 2, k: RationalLike = 1, kos: Sequence[RationalLike] = (0, "3/5", 1),
                  radius: float = 0.05, n: int = 250) -> "Figure":
    """The sub-Riemannian sphere of the swimmer's nilpotent model at q_e, with its Maxwell points,
    one column per odd modulus (:func:`oddswim.synthesis.nilpotent_sphere`): the projection onto
    (x, y, theta) above, onto the shape (alpha_m1, alpha_p1) below.

    Parameters
    ----------
    nu, k : int, Fraction or str
        Rational drag ratio and stiffness.
    kos : sequence of int, Fraction or str
        Rational odd moduli, one column each.
    radius : float
        The sphere's radius r (cost J = r^2 / (2 T) for horizon T).
    n : int
        Covectors drawn per column.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For a parameter out of range.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> len(sphere_figure(kos=(0,), n=10).axes)
    2
    """
    from fractions import Fraction

    from .synthesis import nilpotent_sphere

    fig = _figure(figsize=(4.6 * len(kos), 8.4), layout="constrained")
    for col, ko in enumerate(kos):
        sph = nilpotent_sphere(nu, k, ko, radius=radius, n=n, progress=False)
        chi = float(Fraction(ko) / Fraction(k))
        _projections(fig, len(kos), col, ((sph.inside, "0.6", "reached optimally", 3),
                                          (sph.maxwell, "tab:red", "Maxwell points (cut locus)", 5)),
                     rf"nilpotent sphere, r = {radius:g}, $\chi$ = {chi:g}", equal=True)
    return fig


def _projections(fig, columns: int, col: int, layers, title: str, equal: bool = False) -> None:
    """Column col of a two-row figure: points q projected onto (x, y, theta) above and onto the
    shape below, one scatter per (points, colour, label, size) layer."""
    top = fig.add_subplot(2, columns, col + 1, projection="3d")
    bottom = fig.add_subplot(2, columns, columns + col + 1)
    for pts, colour, label, size in layers:
        top.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=size, c=colour, label=label, depthshade=False)
        bottom.scatter(pts[:, 3], pts[:, 4], s=size, c=colour, label=label)
    top.set(xlabel="x", ylabel="y", zlabel=r"$\vartheta$", title=title)
    bottom.set(xlabel=r"$\alpha_{-1}$", ylabel=r"$\alpha_{+1}$")
    if equal:
        bottom.set_aspect("equal")
    bottom.legend(fontsize=7, loc="lower left")


def front_figure(nu: RationalLike = 2, k: RationalLike = 1, kos: Sequence[RationalLike] = (0, "3/5", 1),
                 eps: float = 4e-3, tau: float = 2.0, n: int = 150) -> "Figure":
    """The full model's wave front at amplitude eps beside its nilpotent limit, one column per
    odd modulus (:func:`oddswim.synthesis.full_front`): the ends of the extremals of length tau
    (cost about eps tau / 2, horizon eps tau) projected onto (x, y, theta) above, onto the shape
    below; grey is the nilpotent model's front of the same covectors at the same eps.

    Parameters
    ----------
    nu, k : int, Fraction or str
        Rational drag ratio and stiffness.
    kos : sequence of int, Fraction or str
        Rational odd moduli, one column each.
    eps : float
        The amplitude.
    tau : float
        The geodesics' length in the dilated time.
    n : int
        Covectors per column.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For a parameter out of range.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> len(front_figure(kos=(0,), n=4).axes)
    2
    """
    from fractions import Fraction

    from .synthesis import full_front

    fig = _figure(figsize=(4.6 * len(kos), 8.4), layout="constrained")
    for col, ko in enumerate(kos):
        f = full_front(nu, k, ko, eps=eps, tau=tau, n=n, progress=False)
        chi = float(Fraction(ko) / Fraction(k))
        _projections(fig, len(kos), col, ((f.nilpotent_ends, "0.6", "nilpotent model", 3),
                                          (f.ends, "tab:blue", "full model, with the drift", 3)),
                     rf"front, $\varepsilon$ = {eps:g}, $\tau$ = {tau:g}, $\chi$ = {chi:g}")
    return fig
