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
