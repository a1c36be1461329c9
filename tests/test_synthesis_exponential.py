"""The Cartan group's exponential map in closed form (`synthesis.cartan_exponential`): against
scipy's DOP853 on the full Hamiltonian system (no pendulum, no elliptic functions in it), against
mpmath's Taylor integrator at 30 digits, and under the problem's exact symmetries."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from oddswim import synthesis as S
from oddswim.report.synthesis import _hamiltonian

# The dilation weights of (theta, c, x, y, z, v, w): the norm max |dq_i| / t^(w_i) is invariant.
WEIGHTS = np.array([0, 0, 1, 1, 2, 3, 3])

# One covector of each stratum: oscillation, rotation, the separatrix exactly (theta0 = beta,
# c0 = 2 sqrt(alpha)), the stable equilibrium, a circle, a line.
CASES = [(0.3, 0.5, 1.0, -0.4), (-1.0, -3.0, 0.3, 2.0), (0.5, 2.0, 1.0, 0.5), (0.5, 0.0, 1.0, 0.5),
         (0.3, -2.0, 0.0, 0.0), (1.3, 0.0, 0.0, 0.0)]


def _hamiltonian_end(cov, t):
    theta0, c0, alpha, beta = cov
    p0 = [math.cos(theta0), math.sin(theta0), c0, alpha * math.sin(beta), -alpha * math.cos(beta)]
    sol = solve_ivp(_hamiltonian, (0.0, t), [0.0] * 5 + p0, method="DOP853", rtol=1e-13, atol=1e-15)
    assert sol.success
    return sol.y[:5, -1]


@pytest.mark.parametrize("cov", CASES)
def test_each_stratum_is_the_hamiltonian_flow(cov):
    t = np.array([0.7, 2.5, 6.0])
    q = S.cartan_exponential(*cov, t)
    for i, ti in enumerate(t):
        ref = _hamiltonian_end(cov, ti)
        gap = np.abs(q[i, 2:] - ref) / ti ** WEIGHTS[2:]
        assert gap.max() < 1e-10, (cov, ti, gap)


def test_the_closed_form_is_good_to_the_last_digits():
    # mpmath's Taylor-series integrator (odefun) at 30 digits, on the reduced system.
    cov, t = (0.3, 0.8, 1.3, -0.4), 1.7
    with mp.workdps(30):
        al, be = mp.mpf(cov[2]), mp.mpf(cov[3])

        def f(_t, s):
            th, c, x, y = s[:4]
            u1, u2, r2 = mp.cos(th), mp.sin(th), x * x + y * y
            return [c, -al * mp.sin(th - be), u1, u2, (x * u2 - y * u1) / 2, u2 * r2 / 2, -u1 * r2 / 2]

        ref = np.array([float(v) for v in mp.odefun(f, 0, [mp.mpf(cov[0]), mp.mpf(cov[1])] + [0] * 5)(t)])
    q, closed = S.cartan_exponential(*cov, t, with_method=True)
    assert bool(closed)
    assert np.max(np.abs(q - ref) / t ** WEIGHTS) < 1e-13


angles = st.floats(-3.0, 3.0)


@settings(max_examples=25, deadline=None)
@given(angles, st.floats(-2.0, 2.0), st.floats(0.0, 2.0), angles, st.floats(0.3, 5.0), angles,
       st.floats(0.3, 3.0))
def test_rotations_mirror_and_dilations_act_exactly(theta0, c0, alpha, beta, t, phi, s):
    q, turned, mirrored, dilated = S.cartan_exponential(
        [theta0, theta0 + phi, -theta0, theta0], [c0, c0, -c0, c0 / s], [alpha, alpha, alpha, alpha / s ** 2],
        [beta, beta + phi, -beta, beta], [t, t, t, s * t])
    scale = t ** WEIGHTS
    cp, sp = math.cos(phi), math.sin(phi)
    rot = np.array([q[0] + phi, q[1], cp * q[2] - sp * q[3], sp * q[2] + cp * q[3], q[4],
                    cp * q[5] - sp * q[6], sp * q[5] + cp * q[6]])
    assert np.max(np.abs(turned - rot) / scale) < 1e-11
    # The mirror y -> -y: (theta, c, x, y, z, v, w) -> (-theta, -c, x, -y, -z, -v, w).
    assert np.max(np.abs(mirrored - q * [-1, -1, 1, -1, -1, -1, 1]) / scale) < 1e-11
    # The dilation delta_s: q_i -> s^(w_i) q_i, c -> c / s, at the time s t.
    expect = q * s ** WEIGHTS.astype(float)
    expect[1] = q[1] / s
    assert np.max(np.abs(dilated - expect) / (s * t) ** WEIGHTS) < 1e-11


def test_it_broadcasts_and_says_which_way_it_went():
    q, closed = S.cartan_exponential(0.3, [[0.5], [1.9]], 1.0, -0.4, [0.001, 1.0, 3.0], with_method=True)
    assert q.shape == (2, 3, 7) and closed.shape == (2, 3)
    # A phase of 1e-3 is integrated; the others are in closed form.
    assert closed.tolist() == [[False, True, True], [False, True, True]]
    assert np.array_equal(q[1, 2], S.cartan_exponential(0.3, 1.9, 1.0, -0.4, 3.0))
    assert np.all(S.cartan_exponential(0.3, 0.5, 1.0, -0.4, 0.0)[2:] == 0)


@pytest.mark.parametrize("args, match", [
    ((0.0, 1.0, -1.0, 0.0, 1.0), "alpha must be non-negative.*-1"),
    ((0.0, 1.0, 1.0, 0.0, -2.0), "t must be non-negative.*-2"),
    ((0.0, np.nan, 1.0, 0.0, 1.0), "c0 must be finite.*nan"),
    ((0.0, [1.0, 2.0], 1.0, 0.0, [1.0, 2.0, 3.0]), "must broadcast"),
])
def test_bad_input_is_a_value_error_naming_the_value(args, match):
    with pytest.raises(ValueError, match=match):
        S.cartan_exponential(*args)
