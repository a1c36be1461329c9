"""The nonlinear simulation from Python: Table 1, the scallop theorem, the symmetries, an
independent scipy integration, the figures, and the error paths."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import baselines
import oddswim
from oddswim import Gait, Swimmer

EPS, OMEGA = 0.3, 4.0
RECIP = Gait.reciprocal(EPS, OMEGA)
PHASE = Gait.phase_shifted(EPS, OMEGA)


def test_gait_constructors():
    t = np.linspace(0, 2, 9)
    np.testing.assert_allclose(RECIP.u(t), EPS * np.sin(OMEGA * t)[:, None] * [1, -1], atol=1e-15)
    np.testing.assert_allclose(PHASE.u(t), EPS * np.column_stack([np.sin(OMEGA * t), np.cos(OMEGA * t)]), atol=1e-15)
    g = Gait.fourier(2.0, [[[0.1, 0.2], [0.3, 0.4]], [[0.0, 0.5], [0.6, 0.0]]], mean=(0.05, -0.05))
    want = np.column_stack([0.05 + 0.1 * np.cos(2 * t) + 0.2 * np.sin(2 * t) + 0.5 * np.sin(4 * t),
                            -0.05 + 0.3 * np.cos(2 * t) + 0.4 * np.sin(2 * t) + 0.6 * np.cos(4 * t)])
    np.testing.assert_allclose(g.u(t), want, atol=1e-15)
    assert RECIP.is_half_wave_symmetric and not g.is_half_wave_symmetric
    assert RECIP.period == pytest.approx(2 * np.pi / OMEGA)
    np.testing.assert_allclose(g.mirrored().u(t), -g.u(t))


@pytest.mark.parametrize("chi,gait,dx,dx_unit,area,area_unit", [
    (0.0, PHASE, 7.7e-3, 1e-4, -1.3e-1, 1e-2),
    (0.3, RECIP, 5.0e-3, 1e-4, 8.0e-2, 1e-3),
    (0.6, RECIP, 1.1e-2, 1e-3, 1.7e-1, 1e-2),
    (1.0, RECIP, 1.7e-2, 1e-3, 2.8e-1, 1e-2),
])
def test_table_1(chi, gait, dx, dx_unit, area, area_unit):
    # Table 1 of the paper, to one unit of the last printed digit.
    c = Swimmer(2.0, 1.0, chi).steady_cycle(gait, method="rk4")
    assert abs(c.displacement - dx) <= dx_unit
    assert abs(c.area - area) <= area_unit
    d = Swimmer(2.0, 1.0, chi).steady_cycle(gait, method="dopri")
    assert d.displacement == pytest.approx(c.displacement, rel=1e-8)
    assert d.area == pytest.approx(c.area, rel=1e-8)
    assert c.fixed_point_residual < 1e-12


@pytest.mark.parametrize("chi", [0.0, 0.6])
def test_against_independent_scipy_integration(chi):
    # scipy DOP853 on a NumPy right-hand side that shares no code with the engine.
    gait = PHASE if chi == 0 else RECIP
    h = gait.harmonics[0]
    u = lambda t: h[:, 0] * np.cos(OMEGA * t) + h[:, 1] * np.sin(OMEGA * t)  # noqa: E731
    dx, dth, area = baselines.steady_cycle_scipy(2.0, 1.0, chi, u, gait.period)
    c = Swimmer(2.0, 1.0, chi).steady_cycle(gait)
    assert c.displacement == pytest.approx(dx, rel=1e-8)
    assert c.area == pytest.approx(area, rel=1e-8)
    assert abs(c.dtheta - dth) < 1e-10


def test_scallop_theorem():
    c = Swimmer(2.0, 1.0, 0.0).steady_cycle(RECIP)
    assert max(c.displacement, abs(c.dtheta), abs(c.area)) <= 1e-12


def test_half_wave_gait_has_no_steady_rotation_but_a_transient_one():
    tr = Swimmer(2.0, 1.0, 0.6).transient(RECIP, cycles=15)
    assert abs(tr.steady.dtheta) <= 1e-12
    assert abs(tr.one_time_rotation) > 1e-3
    assert tr.cycles_to_converge is not None and tr.cycles_to_converge <= 15
    assert tr.placements.shape == (15, 3) and tr.shape_error.shape == (15,)
    # the orientation at cycle ends converges to the one-time offset (no per-cycle drift)
    assert abs(tr.placements[-1, 2] - tr.one_time_rotation) < 1e-12


def test_reflection_symmetry_of_the_orbit():
    # docs/conventions.md: the mirror (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u).
    s = Swimmer(2.0, 1.0, 0.6)
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0.1, -0.3]], [[0.1, 0], [0, 0.1]]])
    a, b = s.steady_cycle(g), s.steady_cycle(g.mirrored())
    assert abs(a.dtheta) > 1e-5
    assert b.dtheta == pytest.approx(-a.dtheta, rel=1e-9)
    assert b.dy == pytest.approx(-a.dy, rel=1e-9) and b.dx == pytest.approx(a.dx, rel=1e-9)
    np.testing.assert_allclose(b.alpha0, -a.alpha0, atol=1e-12)


def test_work_identity_and_energy():
    for k, ko in ((1.0, 0.3), (2.0, 1.0)):
        c = Swimmer(2.0, k, ko).steady_cycle(RECIP)
        assert c.work_u0 == pytest.approx(2 * ko * c.area, rel=1e-10)
    # (1/2) closed integral |u|^2 dt = eps^2 T / 2 for eps sin(wt)(1, -1)
    assert c.energy == pytest.approx(0.5 * EPS**2 * 2 * RECIP.period / 2, rel=1e-12)


def test_simulate_outputs_and_progress_chunks_agree():
    s = Swimmer(2.0, 1.0, 0.6)
    t_eval = np.linspace(0, 5 * RECIP.period, 11)
    t, q = s.simulate(RECIP, t_eval[-1], t_eval=t_eval)
    np.testing.assert_array_equal(t, t_eval)
    assert q.shape == (11, 5)
    t2, q2 = s.simulate(RECIP, t_eval[-1], t_eval=t_eval, method="rk4", steps=4000)
    np.testing.assert_allclose(q, q2, atol=1e-10)
    t3, q3 = s.simulate(RECIP, t_eval[-1], t_eval=t_eval, progress=True)
    np.testing.assert_allclose(q3, q, atol=1e-12)
    tf, qf = s.simulate(RECIP, 1.0)
    assert tf[0] == 0 and tf[-1] == pytest.approx(1.0) and np.all(np.diff(tf) > 0)


def test_isotropic_drag_model_answer():
    # Paper: at nu = 1 a pure rotator. The model: the half-wave-symmetric reciprocal gait neither
    # translates nor rotates per cycle; a second-harmonic gait rotates with almost no translation.
    c = Swimmer(1.0, 1.0, 0.6).steady_cycle(RECIP)
    assert c.displacement < 1e-12 and abs(c.dtheta) < 1e-12
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0, -0.3]], [[0.1, 0], [0, 0.1]]])
    c1, c2 = Swimmer(1.0, 1.0, 0.6).steady_cycle(g), Swimmer(2.0, 1.0, 0.6).steady_cycle(g)
    assert abs(c1.dtheta) > 1e-4
    assert c1.displacement < 1e-2 * c2.displacement


def test_second_harmonic_gait_rotates_per_cycle():
    # Without u(t + T/2) = -u(t) the reflection no longer forces a zero steady rotation: a gait
    # with a second harmonic turns every cycle at nu = 2. Expected: nonzero (the symmetry no
    # longer applies), and the same by Fourier collocation and by DOPRI5 (independent methods).
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0, -0.3]], [[0.1, 0], [0, 0.1]]])
    s = Swimmer(2.0, 1.0, 0.6)
    spectral, dopri = s.steady_cycle(g), s.steady_cycle(g, method="dopri")
    assert abs(spectral.dtheta) > 1e-6  # 5.5e-5 per cycle, against rounding at 1e-15
    assert spectral.dtheta == pytest.approx(dopri.dtheta, rel=1e-8)
    assert abs(s.steady_cycle(RECIP).dtheta) <= 1e-12


def test_figures_draw(tmp_path):
    from oddswim import plot

    f = plot.simulation_figure(growth=[0.0, 0.5], cycles=3)
    assert len(f.axes) == 3
    f.savefig(tmp_path / "num.png")
    g = plot.rotator_figure(cycles=3)
    assert len(g.axes) == 2 and len(g.axes[0].lines) == 2
    g.savefig(tmp_path / "rot.png")


def test_simulation_errors():
    s = Swimmer()
    with pytest.raises(ValueError, match="omega"):
        Gait.reciprocal(0.3, 0.0)
    with pytest.raises(ValueError, match="coeffs"):
        Gait.fourier(4.0, [[0.1, 0.2]])
    with pytest.raises(ValueError, match="direction"):
        Gait.reciprocal(0.3, 4.0, direction=(1, 2, 3))
    with pytest.raises(ValueError, match="gait"):
        s.simulate("sine", 1.0)
    with pytest.raises(ValueError, match="t_end"):
        s.simulate(RECIP, -1.0)
    with pytest.raises(ValueError, match="q0"):
        s.simulate(RECIP, 1.0, q0=[0, 0])
    with pytest.raises(ValueError, match="method"):
        s.simulate(RECIP, 1.0, method="euler")
    with pytest.raises(ValueError, match="steps"):
        s.steady_cycle(RECIP, method="rk4", steps=0)
    with pytest.raises(ValueError, match="rtol"):
        s.steady_cycle(RECIP, rtol=-1.0)
    with pytest.raises(ValueError, match="t_eval"):
        s.simulate(RECIP, 1.0, t_eval=[0.5, 0.2])
    with pytest.raises(ValueError, match="t_eval"):
        s.simulate(RECIP, 1.0, t_eval=[0.5, 2.0])
    with pytest.raises(ValueError, match="cycles"):
        s.transient(RECIP, cycles=0)
    with pytest.raises(ValueError, match="n must"):
        s.steady_orbit(RECIP, n=0)


def test_lab_frame_and_transient_accessors():
    s = Swimmer(2.0, 1.0, 0.6)
    tr = s.transient(RECIP, cycles=12)
    c = tr.steady
    # The lab displacement of a cycle starting at orientation theta is R(theta) (dx, dy).
    for theta in (0.0, 0.7, -2.0):
        lab = c.lab_displacement(theta)
        assert np.hypot(*lab) == pytest.approx(c.displacement, rel=1e-14)
    np.testing.assert_allclose(c.lab_displacement(0.0), [c.dx, c.dy])
    # Independently: simulate from the steady shape at orientation theta0 and compare one period.
    theta0 = 0.7
    t, q = s.simulate(RECIP, RECIP.period, q0=[0, 0, theta0, *c.alpha0], t_eval=[0, RECIP.period])
    np.testing.assert_allclose(q[-1, :2], c.lab_displacement(theta0), atol=1e-10)
    assert q[-1, 2] - theta0 == pytest.approx(c.dtheta, abs=1e-10)
    assert tr.one_time_displacement == pytest.approx(np.hypot(*tr.one_time[:2]))


def test_every_simulation_method_rejects_a_non_gait():
    s = Swimmer()
    for call in (lambda: s.steady_cycle("gait"), lambda: s.steady_orbit(None), lambda: s.transient(3.0),
                 lambda: s.simulate([1, 2], 1.0)):
        with pytest.raises(ValueError, match="gait must be an oddswim.Gait"):
            call()


# Fourier collocation (method="spectral", the default of steady_cycle) against time stepping, an
# independent method: Dormand-Prince at rtol 1e-13 with Newton on the one-period shape map.
_CYCLE_FIELDS = ("dx", "dy", "dtheta", "area", "work", "work_u0", "energy")


def _assert_cycles_agree(a, b, rel):
    size = max(abs(getattr(b, f)) for f in _CYCLE_FIELDS)
    for f in _CYCLE_FIELDS:
        assert abs(getattr(a, f) - getattr(b, f)) <= rel * abs(getattr(b, f)) + 1e-3 * rel * size, f
    np.testing.assert_allclose(a.alpha0, b.alpha0, rtol=0, atol=rel)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(chi=st.floats(-1.5, 1.5), omega=st.floats(0.5, 12.0),
       coeffs=st.lists(st.floats(-0.4, 0.4), min_size=8, max_size=8),
       mean=st.tuples(st.floats(-0.3, 0.3), st.floats(-0.3, 0.3)))
def test_collocation_agrees_with_time_stepping(chi, omega, coeffs, mean):
    s = Swimmer(2.0, 1.0, chi)
    g = Gait.fourier(omega, np.reshape(coeffs, (2, 2, 2)), mean=mean)
    a = s.steady_cycle(g)
    b = s.steady_cycle(g, method="dopri", rtol=1e-13, atol=1e-15)
    _assert_cycles_agree(a, b, 1e-9)
    if a.method.startswith("spectral"):
        assert 0 <= a.fixed_point_residual < 1e-12  # the Fourier tail: below 1e-13 of the orbit's size


def test_collocation_refines_large_amplitudes():
    # A large, fast reciprocal stroke needs more than the first 33 nodes.
    s = Swimmer(2.0, 1.0, 0.6)
    g = Gait.reciprocal(1.2, 2.0, (1.0, 0.5))
    _assert_cycles_agree(s.steady_cycle(g), s.steady_cycle(g, method="dopri", rtol=1e-13, atol=1e-15), 1e-10)


def test_collocation_k_scaling_lemma():
    # Scaling (k, ko) by lam is a change of time scale: the same orbit for the gait at omega / lam,
    # with the same net motion and area, and work and energy (integrals in time) lam times larger.
    lam = 2.5
    a = Swimmer(2.0, lam * 1.0, lam * 0.6).steady_cycle(Gait.reciprocal(0.3, OMEGA))
    b = Swimmer(2.0, 1.0, 0.6).steady_cycle(Gait.reciprocal(0.3, OMEGA / lam))
    for f in ("dx", "dy", "dtheta", "area"):
        assert getattr(a, f) == pytest.approx(getattr(b, f), rel=1e-11, abs=1e-16), f
    assert a.work == pytest.approx(lam * b.work, rel=1e-11)
    assert a.energy == pytest.approx(b.energy / lam, rel=1e-12)


def test_collocation_hands_over_past_129_nodes():
    # eps = 2.5 is not resolved by 129 Fourier nodes: the cycle is time-stepped instead, and says so.
    s = Swimmer(2.0, 1.0, 0.6)
    g = Gait.reciprocal(2.5, OMEGA)
    c = s.steady_cycle(g)
    assert c.method.startswith("dopri (collocation gave way: ") and "129" in c.method
    d = s.steady_cycle(g, method="dopri")
    assert (c.dx, c.area) == (d.dx, d.area) and d.method == "dopri"
    assert s.steady_cycle(RECIP).method == "spectral (65 nodes)"
    assert s.steady_cycle(RECIP, method="rk4").method == "rk4"


def test_steady_cycle_method_names():
    with pytest.raises(ValueError, match='"spectral", "dopri" or "rk4"'):
        Swimmer(2.0, 1.0, 0.6).steady_cycle(RECIP, method="collocation")


def test_steady_orbit_by_collocation():
    # Every sample from the Fourier series (placement integrated exactly), against one period of
    # Dormand-Prince at rtol 1e-13 from its own steady shape; the last row is the cycle's motion.
    s = Swimmer(2.0, 1.0, 0.6)
    g = Gait.fourier(OMEGA, [[[0, 0.3], [0.1, -0.3]], [[0.1, 0], [0, 0.1]]])
    a = s.steady_orbit(g, n=50)
    b = s.steady_orbit(g, n=50, method="dopri", rtol=1e-13, atol=1e-15)
    assert a.shape == b.shape == (51, 6)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-10)
    c = s.steady_cycle(g)
    np.testing.assert_allclose(a[-1, 1:4], [c.dx, c.dy, c.dtheta], rtol=0, atol=1e-15)
    np.testing.assert_allclose(a[0], [0, 0, 0, 0, *c.alpha0], rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match="method"):
        s.steady_orbit(g, method="euler")
