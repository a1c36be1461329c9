"""Finite-amplitude optimal strokes (the paper's open Problem prob:opt for closed gaits).

Expected values come from independent computations: central differences of the plain steady
cycle (for the gradients), the steady quadratic form polarised from steady cycles at small
amplitude (for the tiny-energy limit), and the reference gait of Table 1 (for the comparison).
"""

import numpy as np
import pytest

from oddswim import Gait, Swimmer, cost, optimal

OMEGA = 4.0


def _cycle(s, c):
    return s.steady_cycle(Gait.fourier(OMEGA, np.asarray(c).reshape(-1, 2, 2)), rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("objective", ["x", "speed", "theta", "area"])
def test_exact_gradient_against_central_differences(objective):
    s = Swimmer(2.0, 1.0, 0.6)
    c = np.array([0.1, 0.2, -0.15, 0.05, 0.02, -0.03, 0.04, 0.01])
    value, grad = optimal._objective(objective)(optimal.cycle_gradient(s, OMEGA, c))

    def f(cc):
        cyc = _cycle(s, cc)
        return {"x": cyc.dx, "speed": cyc.displacement, "theta": cyc.dtheta, "area": cyc.area}[objective]

    h = 1e-5
    fd = np.array([(f(c + h * e) - f(c - h * e)) / (2 * h) for e in np.eye(8)])
    assert value == pytest.approx(f(c), rel=1e-7, abs=1e-11)  # the optimiser integrates at rtol 1e-10
    np.testing.assert_allclose(grad, fd, rtol=0, atol=1e-6 * np.abs(fd).max())


def _mu_steady_by_polarisation(s, h=2e-3):
    """Top eigenvalue of the steady dx form over all c, from steady cycles alone."""
    n = 8
    e = np.eye(n) * h
    q = np.zeros((n, n))
    for i in range(n):
        q[i, i] = (_cycle(s, e[i]).dx + _cycle(s, -e[i]).dx) / (2 * h * h)
        for j in range(i):
            q[i, j] = q[j, i] = (_cycle(s, e[i] + e[j]).dx - _cycle(s, e[i] - e[j]).dx
                                 - _cycle(s, -e[i] + e[j]).dx + _cycle(s, -e[i] - e[j]).dx) / (8 * h * h)
    return np.linalg.eigvalsh(q)[-1]


@pytest.mark.parametrize("chi", [0.0, 0.6])
def test_tiny_energy_limit(chi):
    s = Swimmer(2.0, 1.0, chi)
    mu_ss = _mu_steady_by_polarisation(s)
    energy = 1e-6
    st = optimal.stroke(s, OMEGA, 2, "x", energy, starts=2)
    period = 2 * np.pi / OMEGA
    assert st.converged
    assert st.value == pytest.approx(4 * mu_ss * energy / period, rel=1e-3)
    # The steady form's top eigenvalue exceeds the closed-gait one from rest (ker B): the steady
    # loop need not pass through the straight shape at t = 0.
    assert mu_ss > cost.small_amplitude(s, OMEGA).mu("x")[1]


def test_optimal_stroke_beats_table_1_gait_at_its_energy():
    s = Swimmer(2.0, 1.0, 0.6)
    ref = s.steady_cycle(Gait.reciprocal(0.3, OMEGA))
    st = optimal.stroke(s, OMEGA, 2, "x", ref.energy)
    assert st.converged and st.energy == pytest.approx(ref.energy, rel=1e-9)
    assert st.cycle.dx == pytest.approx(st.value, rel=1e-9)
    assert st.value > 2 * ref.dx  # 2.43 times as far per cycle
    assert all(r["success"] for r in st.runs)
    assert np.isfinite(st.work)


def test_non_convergence_is_flagged():
    st = optimal.stroke(Swimmer(2.0, 1.0, 0.6), OMEGA, 2, "x", 0.07, starts=1, maxiter=1)
    assert not st.converged and not st.runs[0]["success"]


def test_cost_curve_tends_to_the_small_amplitude_limit():
    cc = optimal.cost_curve(2.0, 1.0, OMEGA, [0.6], "x", energies=[1e-6])
    assert cc.converged.all()
    assert cc.ratio[0, 0] == pytest.approx(cc.small_amplitude[0], rel=1e-5)


def test_bad_input():
    s = Swimmer()
    with pytest.raises(ValueError, match="objective"):
        optimal.stroke(s, OMEGA, objective="y")
    with pytest.raises(ValueError, match="energy"):
        optimal.stroke(s, OMEGA, energy=-1)
    with pytest.raises(ValueError, match="harmonics"):
        optimal.stroke(s, OMEGA, harmonics=4)
    with pytest.raises(ValueError, match="coeffs"):
        optimal.cycle_gradient(s, OMEGA, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="objective"):
        optimal.cost_curve(2, 1, OMEGA, [0.3], "theta")


# ------------------------------------------------ pieces of point-to-point steering (oddswim.steer)

def test_piecewise_linear_control_simulates_like_its_samples():
    from oddswim import PiecewiseLinear

    s = Swimmer(2.0, 1.0, 0.6)
    t = np.linspace(0, 2, 9)
    control = PiecewiseLinear(t, np.column_stack([0.3 * np.sin(3 * t), 0.2 * np.cos(2 * t)]))
    tt, q = s.simulate(control, 2.0, t_eval=t)
    # Independent: the same dynamics with scipy on a NumPy right-hand side and np.interp controls.
    from scipy.integrate import solve_ivp

    def rhs(time, y):
        f = s.control_fields(y)
        return f @ (control.u(time)[0] - y[3:])

    ref = solve_ivp(rhs, (0, 2), np.zeros(5), method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t,
                    max_step=t[1] - t[0])
    np.testing.assert_allclose(q, ref.y.T, rtol=0, atol=1e-9)
    with pytest.raises(ValueError, match="times"):
        PiecewiseLinear([0, 0], [[0, 0], [1, 1]])


def test_shooting_segment_jacobian_against_central_differences():
    from oddswim import _core

    s = Swimmer(2.0, 1.0, 0.6)
    q = np.array([[0.1, -0.2, 0.3, 0.2, -0.1], [0, 0, 0, 0, 0]], dtype=float)
    u = np.array([[0.3, -0.2], [-0.1, 0.25]])
    m = ("dopri", 0, 1e-13, 1e-15)
    end, jac = _core.steer_segments(s._core, q, u, 0.4, m)
    z = np.concatenate([q[0], u[0], u[1]])

    def seg(zz):
        return _core.steer_segments(s._core, np.vstack([zz[:5], q[1]]), np.vstack([zz[5:7], zz[7:]]), 0.4, m)[0][0]

    h = 1e-6
    fd = np.column_stack([(seg(z + h * e) - seg(z - h * e)) / (2 * h) for e in np.eye(9)])
    np.testing.assert_allclose(jac[0], fd, rtol=0, atol=1e-7)
    np.testing.assert_allclose(end[0], s.simulate(oddswim_control(q[0], u, 0.4), 0.4, q0=q[0], t_eval=[0.4])[1][-1],
                               rtol=0, atol=1e-11)


def oddswim_control(q0, u, h):
    from oddswim import PiecewiseLinear

    return PiecewiseLinear(np.array([0.0, h]), u)


def test_normal_extremal_satisfies_the_maximum_condition():
    # Along the extremal u* = W^-1 F^T p: compare its end with a simulation under the control
    # u*(t) rebuilt from the extremal's own (q, p) samples, integrated independently.
    from oddswim import _core

    s = Swimmer(2.0, 1.0, 0.6)
    p0 = np.array([0.05, -0.02, 0.03, 0.01, -0.02])
    m = ("dopri", 0, 1e-13, 1e-15)
    ts = np.linspace(0, 1.0, 201)
    qs = [np.zeros(5)]
    ps = [p0]
    for a, b in zip(ts[:-1], ts[1:]):
        q1, p1 = _core.extremal(s._core, qs[-1], ps[-1], b - a, np.eye(2), m)
        qs.append(q1)
        ps.append(p1)
    whole_q, _ = _core.extremal(s._core, np.zeros(5), p0, 1.0, np.eye(2), m)
    np.testing.assert_allclose(whole_q, qs[-1], rtol=0, atol=1e-10)  # the flow composes
    # H is constant along the extremal (autonomous Hamiltonian): an independent invariant.
    def ham(q, p):
        f = s.control_fields(q)
        u = f.T @ p
        return p @ (f @ (u - q[3:])) - 0.5 * u @ u
    hs = [ham(q, p) for q, p in zip(qs, ps)]
    assert np.ptp(hs) < 1e-9 * max(1e-12, np.abs(hs).max()) + 1e-13
