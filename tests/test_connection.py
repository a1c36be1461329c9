"""The local connection, its curvature, body frames, loop integrals and the nu = 1 rotator.

Expected values and their sources:
* the centroid law at nu = 1: exact rational arithmetic at Pythagorean shapes (zero total drag
  force with isotropic drag fixes the centroid);
* D(0) = 5/81 in x at nu = 2: the cost module's exact curvature, computed from the control fields
  (G_r S^-1), not from R_rr;
* D against fourth-order central differences of A (an independent method);
* the per-cycle turn against the steady orbit's dtheta (Stokes' theorem: theta is abelian);
* the reduced model's theta against the full five-dimensional simulation;
* the displacement estimates against the steady orbit's exact motion.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from oddswim import Gait, Swimmer, cost
from oddswim import connection as C

#: Not half-wave symmetric (a second harmonic), so it turns per cycle.
ASYMMETRIC = Gait.fourier(4.0, [[[0.3, 0.0], [0.0, -0.3]], [[0.0, 0.1], [0.05, 0.0]]])
TRIPLES = [(3, 4, 5), (4, -3, 5), (5, 12, 13), (-12, 5, 13), (8, -15, 17), (-7, -24, 25)]
angles = st.floats(-np.pi, np.pi)


def _pairs():
    return [(Fraction(s, h), Fraction(c, h)) for s, c, h in TRIPLES]


def test_the_centroid_does_not_move_at_nu_1_exactly_and_does_at_nu_2():
    largest = Fraction(0)
    for tm in _pairs():
        for tp in _pairs():
            one = C.connection_exact(1, tm, tp)
            assert all(v == 0 for row in one.centroid for v in row)
            assert any(v != 0 for v in one.a[2])          # theta's row survives
            two = C.connection_exact(2, tm, tp)
            largest = max(largest, max(abs(v) for row in two.centroid for v in row))
    assert largest > Fraction(1, 100)


def test_the_exact_curvature_at_the_straight_shape_is_the_cost_modules():
    c = C.connection_exact(2, (0, 1), (0, 1))
    ref = cost.curvature_exact(2, 1, 0)
    assert c.total == ref.total and c.d_a == ref.d_a and c.bracket == ref.bracket
    assert (c.total[0], c.d_a[0], c.bracket[0]) == (Fraction(5, 81), Fraction(4, 27), Fraction(-7, 81))


def test_exact_arguments_are_checked():
    with pytest.raises(ValueError, match="trig_m1"):
        C.connection_exact(2, ("1/2", "1/2"), (0, 1))
    with pytest.raises(ValueError, match="nu"):
        C.connection_exact(0, (0, 1), (0, 1))
    with pytest.raises(ValueError):
        C.connection_exact(2.0, (0, 1), (0, 1))


def test_the_float_connection_matches_the_exact_one():
    tm, tp = (Fraction(3, 5), Fraction(4, 5)), (Fraction(-12, 13), Fraction(5, 13))
    alpha = [np.arctan2(float(tm[0]), float(tm[1])), np.arctan2(float(tp[0]), float(tp[1]))]
    ex = C.connection_exact(2, tm, tp)
    s = Swimmer(2.0)
    assert np.allclose(C.local_connection(s, alpha), np.array(ex.a, dtype=float), rtol=0, atol=1e-15)
    assert np.allclose(C.curvature(s, alpha), np.array(ex.total, dtype=float), rtol=0, atol=1e-14)
    cen = C.local_connection(s, alpha, C.BodyFrame.centroid())[:2]
    assert np.allclose(cen, np.array(ex.centroid, dtype=float), rtol=0, atol=1e-15)


def _curvature_by_differences(s, alpha, frame=None, h=1e-3):
    """dA + [A_1, A_2] from fourth-order central differences of A (an independent method)."""
    alpha = np.asarray(alpha, dtype=float)

    def diff(j, col):
        e = np.zeros(2)
        e[j] = h
        v = C.local_connection(s, alpha + np.array([2, 1, -1, -2])[:, None] * e, frame)[:, :, col]
        return (-v[0] + 8 * v[1] - 8 * v[2] + v[3]) / (12 * h)

    A = C.local_connection(s, alpha, frame)
    br = np.array([-A[2, 0] * A[1, 1] + A[2, 1] * A[1, 0], A[2, 0] * A[0, 1] - A[2, 1] * A[0, 0], 0.0])
    return diff(0, 1) - diff(1, 0) + br


@settings(max_examples=30, deadline=None)
@given(a=angles, b=angles, nu=st.floats(0.3, 6.0))
def test_curvature_from_jets_matches_central_differences_of_the_connection(a, b, nu):
    s = Swimmer(nu)
    assert np.abs(_curvature_by_differences(s, [a, b]) - C.curvature(s, [a, b])).max() < 1e-8


@settings(max_examples=30, deadline=None)
@given(a=angles, b=angles, k=st.floats(0.2, 3.0), ko=st.floats(-2.0, 2.0))
def test_the_connection_maps_the_fields_shape_rows_to_their_rigid_rows(a, b, k, ko):
    s = Swimmer(2.0, k, ko)
    g = s.control_fields([0, 0, 0, a, b])                     # (5, 2): columns f1, f2
    A = C.local_connection(s, [a, b])
    assert np.allclose(A @ g[3:], g[:3], rtol=1e-12, atol=1e-13)


def test_maps_agree_with_points_and_do_not_depend_on_the_frame_for_theta():
    s = Swimmer(2.0, 1.0, 0.6)
    x = np.linspace(-3, 3, 7)
    y = np.linspace(-2, 2, 5)
    m = C.connection_maps(s, x, y)
    grid = np.stack(np.meshgrid(x, y), axis=-1)
    assert m.curvature.shape == (5, 7, 3)
    assert np.array_equal(m.curvature, C.curvature(s, grid))
    assert np.array_equal(m.a, C.local_connection(s, grid))
    mp = C.connection_maps(s, x, y, C.BodyFrame.minimum_perturbation(s, 32))
    assert np.allclose(mp.curvature[..., 2], m.curvature[..., 2], rtol=0, atol=1e-15)
    # dA + [A1, A2] = D in the new frame too (D transforms by the adjoint)
    assert np.abs(mp.d_a - m.d_a).max() > 1e-3


def test_the_curvature_in_another_frame_matches_differences_of_its_connection():
    s = Swimmer(2.0)
    fr, al = C.BodyFrame.minimum_perturbation(s, 64), [0.4, -1.1]
    assert np.abs(_curvature_by_differences(s, al, fr) - C.curvature(s, al, fr)).max() < 1e-8
    # and the frame matters: D' differs from D
    assert np.abs(C.curvature(s, al, fr) - C.curvature(s, al)).max() > 1e-3


def test_a_user_frame_is_checked():
    bad = C.BodyFrame("bad", lambda a: np.zeros(2), lambda a: np.zeros((3, 2)))
    with pytest.raises(ValueError, match="bad"):
        C.local_connection(Swimmer(), [0.1, 0.2], bad)
    nan = C.BodyFrame("nan", lambda a: np.full(3, np.nan), lambda a: np.zeros((3, 2)))
    with pytest.raises(ValueError, match="non-finite"):
        C.curvature(Swimmer(), [0.1, 0.2], nan)
    with pytest.raises(ValueError, match="frame"):
        C.curvature(Swimmer(), [0.1, 0.2], "lab")


def test_the_minimum_perturbation_frame_is_resolved_and_smaller():
    s = Swimmer(2.0, 1.0, 0.6)
    pts = np.array([[0.3, -0.5], [1.0, 2.0], [-2.5, 0.7]])
    b64, b128 = (C.BodyFrame.minimum_perturbation(s, n).offset(pts) for n in (64, 128))
    assert np.abs(b64 - b128).max() < 1e-11
    x = np.linspace(-np.pi, np.pi, 48, endpoint=False)
    rms = [np.sqrt((C.connection_maps(s, x, x, f).a[..., :2, :] ** 2).mean())
           for f in (None, C.BodyFrame.minimum_perturbation(s, 64))]
    assert rms[1] < 0.5 * rms[0]


@pytest.mark.parametrize("nu", [1.0, 2.0])
def test_the_per_cycle_turn_is_the_area_integral_of_d_a_theta(nu):
    e = C.displacement_estimate(Swimmer(nu, 1.0, 0.6), ASYMMETRIC)
    assert abs(e.exact[2]) > 1e-4
    assert abs(e.error[2]) < 1e-9 * max(1.0, abs(e.exact[2]))
    assert abs(e.error[2]) < 1e-12                     # in fact to rounding


def test_the_reduced_model_reproduces_theta_at_nu_1_over_20_cycles():
    s = Swimmer(1.0, 1.0, 0.6)
    T = ASYMMETRIC.period
    t = np.linspace(0, 20 * T, 101)
    for method in ("rk4", "dopri"):
        _, q = s.simulate(ASYMMETRIC, 20 * T, t_eval=t, method=method, steps=4000)
        _, y = C.rotator(s, ASYMMETRIC, 20 * T, t_eval=t, method=method, steps=4000)
        assert np.ptp(q[:, 2]) > 0.1
        assert np.abs(q[:, 2] - y[:, 0]).max() < 1e-12
        assert np.abs(q[:, 3:] - y[:, 1:]).max() < 1e-12
    # the centroid does not move along the full simulation
    cx = q[:, 0] + (np.cos(q[:, 2] + q[:, 4]) - np.cos(q[:, 2] + q[:, 3])) / 6
    cy = q[:, 1] + (np.sin(q[:, 2] + q[:, 4]) - np.sin(q[:, 2] + q[:, 3])) / 6
    assert np.hypot(cx - cx[0], cy - cy[0]).max() < 1e-12


def test_the_rotator_refuses_bad_input():
    s = Swimmer(1.0)
    with pytest.raises(ValueError, match="t_end"):
        C.rotator(s, ASYMMETRIC, -1.0)
    with pytest.raises(ValueError, match="y0"):
        C.rotator(s, ASYMMETRIC, 1.0, y0=[0.0, np.nan, 0.0])


def test_the_centroid_drift_grows_linearly_with_nu_minus_1():
    assert C.centroid_drift(1.0, 32) < 1e-15
    d = [C.centroid_drift(1 + delta, 32) for delta in (1e-2, 1e-3, 1e-4)]
    slopes = np.diff(np.log(d)) / np.diff(np.log([1e-2, 1e-3, 1e-4]))
    assert np.allclose(slopes, 1.0, atol=0.01)


def test_d_a_theta_vanishes_on_the_diagonal_by_the_front_back_swap():
    x = np.linspace(-np.pi, np.pi, 33)
    for nu in (1.0, 2.0):
        d = C.connection_maps(Swimmer(nu), x, x).curvature[..., 2]
        assert np.abs(np.diagonal(d)).max() < 1e-15
        assert np.allclose(d, -d.T, rtol=0, atol=1e-15)


def _table1():
    recip, phase = Gait.reciprocal(0.3, 4.0, (1.0, -1.0)), Gait.phase_shifted(0.3, 4.0)
    return [(0.0, phase), (0.3, recip), (0.6, recip), (1.0, recip)]


def test_minimum_perturbation_coordinates_improve_the_estimate_of_table_1():
    for chi, gait in _table1():
        s = Swimmer(2.0, 1.0, chi)
        errors = []
        for frame in (None, C.BodyFrame.minimum_perturbation(s, 64)):
            e = C.displacement_estimate(s, gait, frame)
            errors.append(np.hypot(*e.error[:2]) / np.hypot(*e.exact[:2]))
        # measured: 5.5 % -> 3.5 % (chi = 0), 3.6 % -> 2.3 % (chi = 0.6), a factor of 1.56-1.58
        assert errors[0] / errors[1] > 1.5, (chi, errors)
        assert errors[1] < 0.05


def test_the_estimate_error_is_third_order_in_the_amplitude():
    s = Swimmer(2.0, 1.0, 0.6)
    eps = np.array([0.1, 0.05, 0.025])
    err = [np.hypot(*C.displacement_estimate(s, Gait.reciprocal(e, 4.0, (1.0, -1.0)), n=128).error[:2])
           for e in eps]
    slopes = np.diff(np.log(err)) / np.diff(np.log(eps))
    assert np.allclose(slopes, 3.0, atol=0.02)


def test_loop_integral_refuses_short_and_non_finite_loops():
    with pytest.raises(ValueError, match="n >= 8"):
        C.loop_integral(Swimmer(), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="finite"):
        C.loop_integral(Swimmer(), np.full((8, 2), np.nan))
