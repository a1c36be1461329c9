"""Point-to-point steering (oddswim.steer): the direct solution against an independent single-shooting
solver, re-simulation, the Pontryagin check, and the model's exact symmetries."""

import numpy as np
import pytest

from oddswim import PiecewiseLinear, Swimmer, _core, optimal

SW = Swimmer(2.0, 1.0, 0.6)
REST = np.zeros(5)


@pytest.fixture(scope="module")
def x_move():
    return optimal.steer(SW, REST, [0.02, 0, 0, 0, 0], 2.0)


def test_steer_reaches_its_target_when_resimulated(x_move):
    r = x_move
    assert r.converged, r.runs
    assert isinstance(r.control, PiecewiseLinear) and r.control.values.shape == (40, 2)
    _, q = SW.simulate(r.control, 2.0, t_eval=[2.0])
    assert np.abs(q[-1] - [0.02, 0, 0, 0, 0]).max() <= 1e-8
    assert r.target_miss <= 1e-8
    # The cost is the exact energy of the piecewise-linear control: check it by dense quadrature.
    t = np.linspace(0, 2.0, 40001)
    u = r.control.u(t)
    assert r.cost == pytest.approx(0.5 * np.trapezoid(np.sum(u * u, axis=1), t), rel=1e-7)


def test_pontryagin_check(x_move):
    pmp = x_move.pmp
    # Newton on the Pontryagin boundary-value problem from the direct costate: an extremal through
    # every node that lands on the target.
    assert pmp["refined"] and pmp["refined_miss"] <= 1e-9
    # The direct costate is that extremal's up to the piecewise-linear discretisation.
    assert pmp["costate_change"] < 1e-2
    # Single shooting over the whole horizon amplifies costate errors (by ~5e3 here): from the
    # direct costate it misses, from the refined one it lands.
    assert pmp["amplification"] > 1e3
    assert pmp["single_shot_miss"] > 1e-4
    assert pmp["refined_single_shot_miss"] <= 1e-6


def test_costate_is_second_order_accurate():
    # The direct costate is second-order accurate, so the extremal from it, integrated over one
    # segment of length h, misses the next node by h * O(h^2): halving the spacing must divide the
    # miss by about 8 (orders 2.6 to 3.8 accepted), where an inconsistent costate would not shrink.
    miss = [optimal.steer(SW, REST, [0.02, 0, 0, 0, 0], 2.0, nodes=n, starts=1).pmp["segment_miss"] for n in (11, 21)]
    assert 6.0 < miss[0] / miss[1] < 14.0


def test_control_is_the_pontryagin_maximiser(x_move):
    # u* = W^-1 F(q)^T p at the nodes, F from the exact Jacobian of a short segment in u.
    r = x_move
    h = 1e-3
    _, jac = _core.steer_segments(SW._core, np.vstack([r.states[5], r.states[5]]),
                                  np.vstack([r.control.values[5], r.control.values[5]]), h, ("dopri", 0, 1e-12, 1e-14))
    F = (jac[0][:, 5:7] + jac[0][:, 7:9]) / h  # d q(h) / d u over h -> F at the node
    u_star = F.T @ r.costate[5]
    assert np.abs(u_star - r.control.values[5]).max() < 0.02 * np.abs(r.control.values).max()


def _single_shooting(s, qt, T, n, u0):
    """An independent solver of the same discrete problem from the controls u0 (n x 2): single
    shooting in whitened controls (the energy is |z|^2 / 2), chained segment Jacobians, SLSQP."""
    from scipy.optimize import minimize

    h = T / (n - 1)
    mass = np.zeros((n, n))
    for k in range(n - 1):
        mass[k:k + 2, k:k + 2] += h * np.array([[1 / 3, 1 / 6], [1 / 6, 1 / 3]])
    L = np.linalg.cholesky(np.kron(mass, np.eye(2)))
    Linv_T = np.linalg.inv(L.T)
    m = ("dopri", 0, 1e-11, 1e-13)

    def shoot(z):
        U = (Linv_T @ z).reshape(n, 2)
        q, J = REST.copy(), np.zeros((5, 2 * n))
        for k in range(n - 1):
            e, jac = _core.steer_segments(s._core, np.vstack([q, q]), U[k:k + 2], h, m)
            Jn = jac[0][:, :5] @ J
            Jn[:, 2 * k:2 * k + 4] += jac[0][:, 5:9]
            q, J = e[0], Jn
        return q - qt, J @ Linv_T

    res = minimize(lambda z: (0.5 * z @ z, z), L.T @ u0.ravel(), jac=True, method="SLSQP",
                   constraints=[{"type": "eq", "fun": lambda z: shoot(z)[0], "jac": lambda z: shoot(z)[1]}],
                   options={"maxiter": 500, "ftol": 1e-15})
    assert res.success, res.message
    return 0.5 * res.x @ res.x


def test_direct_method_agrees_with_single_shooting():
    qt = np.array([0.02, 0, 0, 0, 0])
    r = optimal.steer(SW, REST, qt, 2.0, nodes=10)
    assert r.converged
    # Started 5% off the direct solution, the other solver must come back to the same minimum.
    u0 = r.control.values * (1 + 0.05 * np.random.default_rng(0).standard_normal(r.control.values.shape))
    assert r.cost == pytest.approx(_single_shooting(SW, qt, 2.0, 10, u0), rel=1e-7)


def test_reflection_symmetry_of_the_cost():
    # (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) maps solutions to solutions, for any
    # k_o, and leaves the energy unchanged: from mirrored starts, a turn either way costs the same
    # and takes the mirrored control.
    t = np.linspace(0, 2.0, 33)
    g = np.stack([np.cos(2 * np.pi * t) - 1, np.sin(2 * np.pi * t)], 1) * 0.5
    a = optimal.steer(SW, REST, [0, 0, 0.05, 0, 0], 2.0, nodes=20, guess=PiecewiseLinear(t, g))
    b = optimal.steer(SW, REST, [0, 0, -0.05, 0, 0], 2.0, nodes=20, guess=PiecewiseLinear(t, -g))
    assert a.converged and b.converged
    assert a.cost == pytest.approx(b.cost, rel=1e-9)
    assert np.abs(a.control.values + b.control.values).max() < 1e-6


def test_front_back_mirror_of_the_cost():
    # Renaming the rear link as the front one (theta -> theta + pi, alpha_-1 <-> alpha_+1) sends
    # k_o to -k_o, and +x to -x in the lab frame of the start.
    t = np.linspace(0, 2.0, 33)
    g = np.stack([np.cos(2 * np.pi * t) - 1, np.sin(2 * np.pi * t)], 1) * 0.5
    a = optimal.steer(Swimmer(2.0, 1.0, 0.6), REST, [0.02, 0, 0, 0, 0], 2.0, nodes=20, guess=PiecewiseLinear(t, g))
    b = optimal.steer(Swimmer(2.0, 1.0, -0.6), REST, [-0.02, 0, 0, 0, 0], 2.0, nodes=20,
                      guess=PiecewiseLinear(t, g[:, ::-1].copy()))
    assert a.converged and b.converged
    assert a.cost == pytest.approx(b.cost, rel=1e-9)
    assert np.abs(a.control.values - b.control.values[:, ::-1]).max() < 1e-6


def test_target_on_sigma():
    # A shape on Sigma = {det L = 0} as the end shape, with a small displacement.
    a = SW.sigma_point([0.5, 0.5], [1.5, 1.5])
    assert abs(SW.det_l(a)) < 1e-10
    qt = np.r_[0.005, 0.0, 0.0, a]
    r = optimal.steer(SW, REST, qt, 2.0, nodes=20)
    assert r.converged and r.target_miss <= 1e-8


@pytest.mark.parametrize("kw, match", [
    ({"q_target": [0, 0, 0]}, "q_target"),
    ({"q_target": [0, 0, np.nan, 0, 0]}, "q_target"),
    ({"T": -1.0}, "T must be positive"),
    ({"W": [[1, 0], [0, -1]]}, "positive definite"),
    ({"W": [[1, 2], [0, 1]]}, "symmetric"),
    ({"nodes": 2}, "nodes"),
])
def test_steer_rejects_bad_input(kw, match):
    args = {"q_start": REST, "q_target": [0.01, 0, 0, 0, 0], "T": 1.0}
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        optimal.steer(SW, **args)


def test_new_bindings_refuse_bad_input():
    m = ("dopri", 0, 1e-10, 1e-12)
    with pytest.raises(ValueError, match="columns of y"):
        _core.extremal_flows(SW._core, np.zeros((3, 9)), 0.1, np.eye(2), m)
    with pytest.raises(ValueError, match="extremal input"):
        _core.extremal_flows(SW._core, np.full((2, 10), np.nan), 0.1, np.eye(2), m)
    with pytest.raises(ValueError, match="W\\^-1"):
        _core.extremal_flows(SW._core, np.zeros((2, 10)), 0.1, np.eye(3), m)
    with pytest.raises(ValueError, match="h"):
        _core.steer_segments_hessians(SW._core, np.zeros((3, 5)), np.zeros((3, 2)), -0.1, m)
    with pytest.raises(ValueError, match="control nodes"):
        _core.steer_segments_hessians(SW._core, np.zeros((3, 5)), np.zeros((2, 2)), 0.1, m)
    with pytest.raises(TypeError, match="guess"):
        optimal.steer(SW, REST, [0.01, 0, 0, 0, 0], 1.0, guess=np.zeros((4, 2)))


def test_the_default_weighs_both_loop_senses_and_returns_the_cheapest_minimum_found():
    # Issue 22's case, as a new user tried it: nu = 2, chi = 0.6, from rest to
    # (0.015, 0.004, -0.04, 0, 0) in T = 4. One start (a loop of sense +1) converges to
    # J = 0.613481; the cheapest of six starts and of six random guesses, measured there, is
    # J = 0.612396. The default must reach it, and say what it weighed.
    q = [0.015, 0.004, -0.04, 0, 0]
    one = optimal.steer(SW, REST, q, 4.0, starts=1, check=False)
    r = optimal.steer(SW, REST, q, 4.0, check=False)
    assert one.converged and r.converged
    assert len(one.runs) == 1 and len(r.runs) == 2
    assert r.cost <= 0.612396 + 5e-7 < one.cost - 1e-3
    assert r.cost == min(run["cost"] for run in r.runs if run["success"])
