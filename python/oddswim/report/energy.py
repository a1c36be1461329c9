"""Section 6 and Table 2: the shape block C0, Phi, the reconstruction curvature, the closed forms,
the small-amplitude optimal cost of a displacement and of a turn, and its evenness in chi."""

from __future__ import annotations

from fractions import Fraction
from typing import Dict, Tuple

import numpy as np

from .. import Gait, Swimmer, cost, paper
from . import Claim, claim, judge
from ._shared import shared

NU, K, OMEGA = 2.0, 1.0, 4.0
CHIS = (0.3, 0.6, 1.0)
#: The turn's cubic forms are integrated to this tolerance: tau agrees with rtol = 1e-12 to
#: 1e-12 relative (measured at chi = 0.6), in 40% of the time.
TURN_RTOL = 1e-10

fmt = lambda v: ", ".join(f"{x:.3f}" for x in v)  # noqa: E731


def table2(chis=CHIS, **kw) -> np.ndarray:
    """cost.table2 at nu = 2, k = 1, omega = 4, computed once per report for these arguments."""
    key = ("table2", tuple(chis), tuple(sorted(kw.items())))
    return shared(key, lambda: cost.table2(NU, K, OMEGA, list(chis), **kw))


def turn(chi: float, steady: bool):
    return shared(("turn", chi, steady), lambda: cost.turn(Swimmer(NU, K, chi * K), OMEGA, steady=steady,
                                                           rtol=TURN_RTOL, atol=TURN_RTOL))


def prefetch_turns(keys) -> None:
    """Compute the (chi, steady) turns two at a time (the cubic forms release the GIL)."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        list(pool.map(lambda key: turn(*key), keys))


def turn_ratios(chis, steady: bool) -> np.ndarray:
    """(tau(0)/tau(chi))^(2/3), as cost.turn_table, from the shared turns."""
    base = turn(0.0, steady).tau
    return np.array([(base / turn(c, steady).tau) ** (2.0 / 3.0) for c in chis])


def small_amplitude(chi: float, steady: bool = False):
    return shared(("sa", chi, steady), lambda: cost.small_amplitude(Swimmer(NU, K, chi * K), OMEGA, 2, steady))


# -------------------------------------------- an independent method: central differences

H_FD = 1e-3


def _fd_q(fun, n: int, h: float = H_FD) -> Tuple[np.ndarray, np.ndarray]:
    """Linear part and symmetric Q of fun(c) = l c + c^T Q c + O(|c|^3) by central differences
    (fun returns a vector; results per output). tests/test_cost.py writes the same differences
    out on its own, so that the tests do not check the report with the report's code."""
    e = np.eye(n) * h
    f0 = fun(np.zeros(n))
    lin = np.array([(fun(e[i]) - fun(-e[i])) / (2 * h) for i in range(n)]).T
    q = np.zeros((len(f0), n, n))
    for i in range(n):
        q[:, i, i] = (fun(e[i]) - 2 * f0 + fun(-e[i])) / (2 * h * h)
        for j in range(i):
            d = (fun(e[i] + e[j]) - fun(e[i] - e[j]) - fun(-e[i] + e[j]) + fun(-e[i] - e[j])) / (8 * h * h)
            q[:, i, j] = q[:, j, i] = d
    return lin, q


def _gait(c: np.ndarray, harmonics: int) -> Gait:
    return Gait.fourier(OMEGA, np.asarray(c, dtype=float).reshape(harmonics, 2, 2))


def fd_mu(chi: float, steady: bool, harmonics: int = 2, component: str = "x", magnitude: bool = False) -> float:
    """The highest eigenvalue of the quadratic form of ``component`` per cycle over closed gaits,
    by central differences of the plain f64 simulation: from rest, one period of DOPRI5 and the
    closure map B from the final shape (closed gaits are ker B); on the steady orbit, the
    steady cycle's statistics (every steady cycle is closed)."""
    s = Swimmer(NU, K, chi * K)
    n, period = 4 * harmonics, 2 * np.pi / OMEGA
    index = {"x": 0, "area": 1}[component]
    if steady:
        def f(c):
            cyc = s.steady_cycle(_gait(c, harmonics))
            return np.array([cyc.dx, cyc.area])
        _, q = _fd_q(f, n)
        form = q[index]
    else:
        def f(c):
            _, qs = s.simulate(_gait(c, harmonics), period, t_eval=[0.0, period], rtol=1e-13, atol=1e-15)
            return qs[-1]
        lin, q = _fd_q(f, n)
        _, sv, vt = np.linalg.svd(lin[3:5])
        z = vt[int(np.sum(sv > 1e-12 * sv[0])):].T
        if component != "x":
            raise ValueError("from rest only x is differenced here")
        form = z.T @ q[0] @ z
    ev = np.linalg.eigvalsh(form)
    return float(max(abs(ev[0]), abs(ev[-1]))) if magnitude else float(ev[-1])


def fd_ratios(chis, steady: bool, **kw) -> np.ndarray:
    mus = shared(("fd", tuple(chis), steady, tuple(sorted(kw.items()))),
                 lambda: [fd_mu(c, steady, **kw) for c in (0.0, *chis)])
    return mus[0] / np.array(mus[1:])


# -------------------------------------------------------------------------------- the rows

@claim()
def shape_block() -> Claim:
    c0 = cost.shape_block(Swimmer(NU, K, 0.0))
    want = np.array([[96.0, 66.0], [66.0, 96.0]]) / (5 * NU)
    exact = float(np.max(np.abs(c0 - want)))
    trace_inv = float(np.trace(np.linalg.inv(c0)))
    isotropic_96 = float(np.max(np.abs(c0 - 9.6 * np.eye(2))))
    return Claim("eq. (closedform), Remark 6.6", "a = 9.6 in the closed-form cost: C0 = a I",
                 "a = 9.6 (C0 = c0 I, isotropic, assumed)",
                 f"C0 = {np.array2string(c0, precision=6)}; max |C0 - 9.6 I| = {isotropic_96:.3f}; tr C0^-1 = "
                 f"{trace_inv:.12f} against 16 nu/81 = {16 * NU / 81:.12f}",
                 "|C0 - 9.6 I| <= 0.05 (as printed); the reason: |C0 - (1/(5 nu)) [[96, 66], [66, 96]]| <= 1e-12 (exact "
                 "rationals, docs/conventions.md) and tr C0^-1 = 16 nu/81 to 1e-12",
                 judge(isotropic_96 <= 0.05, exact <= 1e-12 and abs(trace_inv - 16 * NU / 81) <= 1e-12),
                 "9.6 is the diagonal entry of C0; C0 is not isotropic")


@claim()
def phi0() -> Claim:
    rows = [(nu, cost.phi_exact(nu, 1, 0), cost.phi0_paper(nu, 1)) for nu in (2, 3, Fraction(7, 3))]
    chi = cost.phi_exact(2, 1, Fraction(3, 5))
    with_ko = Fraction(16 * 2 * 1, 81) / (1 + Fraction(3, 5) ** 2)  # 16 nu k / (81 (k^2 + k_o^2))
    ok = all(got == -want for _, got, want in rows) and chi == with_ko
    return Claim("Thm. 6.4 (proof)", "Phi(0) = -16 eta / (81 xi k)",
                 "-16 nu / (81 k) (negative-definite sign)",
                 "; ".join(f"nu = {nu}: {got}" for nu, got, _ in rows) + f" (physical sign; exact); at k_o = 3/5: {chi}",
                 "exact equality of rationals, up to the sign convention of R; at k_o = 3/5, exactly "
                 "16 nu k / (81 (k^2 + k_o^2))", judge(ok),
                 "with k_o != 0, Phi(0) = 16 nu k / (81 (k^2 + k_o^2)); the proof only needs chi = 0")


@claim()
def curvature() -> Claim:
    c = [cost.curvature_exact(nu, 1, ko) for nu, ko in ((2, 0), (2, Fraction(3, 5)), (3, Fraction(-4, 3)))]
    zero = all(x.total[2] == 0 for x in c)
    split = c[0].total[0] == c[0].d_a[0] + c[0].bracket[0]
    return Claim("Thm. 6.4, eq. (phase)", "dtheta = F area + O(|alpha|^3) with F, the reorientation curvature at q_e, nonzero",
                 "F != 0, independent of chi",
                 f"F = {c[0].total[2]}, {c[1].total[2]}, {c[2].total[2]} exactly at (nu, k_o) = (2, 0), (2, 3/5), "
                 f"(3, -4/3); the translation curvature is {c[0].total[0]} = dA_x {c[0].d_a[0]} + [A_1, A_2]_x "
                 f"{c[0].bracket[0]} (nu = 2)",
                 "F != 0 (as printed); the reason: F = 0 exactly (rationals)",
                 judge(not zero, zero and split),
                 "the reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) makes the theta-connection even in alpha, "
                 "so its curvature vanishes at q_e: the theorem's premise fails, and the turn is cubic in the amplitude "
                 "(the row on the optimal cost of a fixed small reorientation)")


@claim()
def closed_form() -> Claim:
    chis = np.array(paper.TABLE2_CHI)
    got = cost.closed_form(chis, 9.6, OMEGA)
    formula = np.array([paper.closed_form(c, 9.6, OMEGA) for c in chis])
    same = float(np.max(np.abs(got - formula)))
    rounded = np.round(formula, 2)
    wrong = [f"{p:.2f} at chi = {c:g} (the formula gives {f:.4f})"
             for c, p, f, r in zip(chis, paper.TABLE2_CLOSED_FORM, formula, rounded) if abs(r - p) > 1e-9]
    if same > 1e-14:
        verdict = "differs"
    else:
        verdict = "reproduced" if not wrong else "misprint"
    return Claim("Remark 6.6, Table 2 caption", "eq. (closedform) with a = 9.6, omega = 4 gives 1.000, 0.79, 0.66, 0.57",
                 "1.000, 0.79, 0.66, 0.57",
                 ", ".join(f"{v:.4f}" for v in got) + f" (engine); eq. (closedform) as printed, evaluated here, "
                 f"agrees to {same:.0e}",
                 "engine = the printed formula to 1e-14; the formula rounded to 2 digits = each printed value",
                 verdict, "; ".join(wrong) if wrong else "")


@claim(cost=3.0)
def closed_form_full() -> Claim:
    got = cost.closed_form_full(Swimmer(NU, K, 0.0), OMEGA, CHIS)
    full = table2(steady=True)
    worst = float(np.max(np.abs(got / full - 1)))
    c0 = cost.shape_block(Swimmer(NU, K, 0.0))
    anisotropy = float(abs(c0[0, 1]) / c0[0, 0])
    one_harmonic = table2(steady=True, harmonics=1, component="area", magnitude=True)
    exact_there = float(np.max(np.abs(got / one_harmonic - 1)))
    return Claim("Remark 6.6", "the closed form reproduces the full optimisation of Table 2 to within one percent",
                 "within 1% of 1.000/0.787/0.657/0.571 (Table 2)",
                 f"with the model's C0 instead of 9.6 I: {fmt(got)}; the full small-amplitude optimisation (two "
                 f"harmonics, steady orbit, fixed +x): {fmt(full)}, {100 * worst:.0f}% apart; C0's off-diagonal is "
                 f"{anisotropy:.3f} of its diagonal; the closed form equals the one-harmonic area optimisation on the "
                 f"steady orbit to {exact_there:.0e}",
                 "within 1% of the model's full optimisation (as printed); the reason: C0 anisotropic (off-diagonal > "
                 "0.1 of the diagonal), and the closed form exact for one harmonic (1e-6)",
                 judge(worst <= 0.01, anisotropy > 0.1 and exact_there <= 1e-6),
                 "the closed form is the one-harmonic answer; a second harmonic and the model's anisotropic C0 lower "
                 "the cost further")


@claim(cost=4.0)
def table2_translation() -> Claim:
    rest = table2()
    ss = table2(steady=True)
    area = table2(component="area")
    printed = np.array(paper.TABLE2_FULL[1:])
    matches = bool(np.all(np.abs(rest - printed) <= 5e-4) or np.all(np.abs(ss - printed) <= 5e-4))
    fd_rest, fd_ss = fd_ratios(CHIS, False), fd_ratios(CHIS, True)
    dev = float(max(np.max(np.abs(rest / fd_rest - 1)), np.max(np.abs(ss / fd_ss - 1))))
    sa = small_amplitude(0.6)
    z = sa.constraint_basis()
    qx, qa = z.T @ sa.Q["x"] @ z, z.T @ sa.Q["area"] @ z
    stokes = float(np.max(np.abs(qx - (5 / 81) * qa)) / np.max(np.abs(qx)))
    return Claim("Table 2", "J*(chi)/J*(0) = mu(0)/mu(chi), two harmonics, nu = 2, omega = 4",
                 "0.787, 0.657, 0.571 (chi = 0.3, 0.6, 1.0)",
                 f"fixed +x from rest on ker B: {fmt(rest)}; on the steady orbit: {fmt(ss)}; fixed area: {fmt(area)}; "
                 f"central differences (step {H_FD:g}) of the f64 one-period map and of the steady cycle agree to "
                 f"{dev:.0e}; on ker B, Q_x = (5/81) Q_area to {stokes:.0e} (chi = 0.6)",
                 "each ratio within 5e-4 of the printed one (as printed); the reason: the engine's ratios agree with "
                 "central differences of the plain simulation to 1e-5",
                 judge(matches, dev <= 1e-5),
                 "B and Q come from jets through the integrator; 5/81 is the translation curvature at q_e, so x and "
                 "area give the same ratios at this order; the printed values are not those of the model's "
                 "displacement targets above")


@claim(cost=20.0)
def table2_turn() -> Claim:
    h = 0.01
    prefetch_turns([(c, st) for st in (True, False) for c in (0.0, *CHIS)] + [(h, True), (-0.6, True)])
    sa = small_amplitude(0.6)
    zero = float(np.abs(sa.Q["theta"]).max())
    scale = float(np.abs(sa.Q["x"]).max())
    ss = turn_ratios(CHIS, steady=True)
    rest = turn_ratios(CHIS, steady=False)
    curv = (1 - turn_ratios([h], steady=True)[0]) / h**2
    slope = (1 - table2([h], magnitude=True)[0]) / h
    printed = np.array(paper.TABLE2_FULL[1:])
    matches = bool(np.all(np.abs(ss - printed) <= 5e-4) or np.all(np.abs(rest - printed) <= 5e-4))
    return Claim("Table 2, Thm. 6.4", "the optimal cost of a fixed small reorientation",
                 "dtheta = c^T Q c; 0.787, 0.657, 0.571; a corner at chi = 0 with slopes -+|A|",
                 f"Q_theta = 0 identically (max |entry| {zero:.0e}, against {scale:.1e} for Q_x); at cubic order, "
                 f"(tau(0)/tau(chi))^(2/3): steady orbit {fmt(ss)}, from rest on closed gaits {fmt(rest)}; near 0 the "
                 f"turn's ratio is 1 - {curv:.2f} chi^2 (no corner), while a displacement of either sign has the corner, "
                 f"1 - {slope:.2f} |chi|",
                 "each ratio within 5e-4 of the printed one (as printed); the reason: max |Q_theta| <= 1e-12 max |Q_x|",
                 judge(matches, zero <= 1e-12 * scale),
                 "theta per cycle is odd in c (reflection), so its quadratic form vanishes; the turn costs "
                 "J* = (T/4) (dtheta/tau)^(2/3): cheaper with |chi|, but smoothly, at second order in chi")


@claim(cost=8.0)
def mirror() -> Claim:
    p = cost.mirror_permutation(2)
    a = small_amplitude(0.6)
    b = small_amplitude(-0.6)
    dev = float(np.abs(b.Q["x"][np.ix_(p, p)] + a.Q["x"]).max())
    plus, minus = table2([0.6, -0.6])
    mag = table2([0.6, -0.6], magnitude=True)
    tau = [turn(chi, True).tau for chi in (0.6, -0.6)]
    ok = (abs(tau[0] / tau[1] - 1) <= 1e-8 and abs(mag[0] / mag[1] - 1) <= 1e-8
          and dev <= 1e-10 * float(np.abs(a.Q["x"]).max()))
    return Claim("Thm. 6.4 (proof)", "J* is even in chi: reversing k_o mirrors the swimmer",
                 "J*(chi) = J*(-chi)",
                 f"front-back mirror: Q_x(-chi) = -P Q_x(chi) P to {dev:.0e}; fixed +x: {plus:.3f} at chi = 0.6, {minus:.3f} at "
                 f"-0.6; fixed |x|: {mag[0]:.3f} and {mag[1]:.3f}; fixed turn: tau = {tau[0]:.6e} and {tau[1]:.6e}",
                 "|x| and turn costs equal at +-chi to 1e-8 relative; the mirror identity to 1e-10 of Q_x",
                 judge(ok),
                 "even for a turn and for a displacement of either sign, not for a signed displacement, whose mirror "
                 "is the opposite displacement")
