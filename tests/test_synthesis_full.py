"""The full model's conjugate times, with the drift (issue 22, item 3): each against an
independent method (finite differences of the plain extremal, which carries no Jacobi fields),
the model's exact symmetries, and the Cartan limit through the dilation."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import oddswim
from oddswim import structure
from oddswim import synthesis as S

from _extremal_fd import fd_determinant

W = np.array(structure.WEIGHTS, dtype=float)
P = np.array([0.6, 0.8, 0.5, 0.3, -0.2])
#: An amplitude where the conjugate time lies well inside the horizon T_MAX (about 0.23 at nu = 2).
EPS, T_MAX = 0.02, 0.4


def frame(nu, k, ko) -> np.ndarray:
    return np.array(structure.nilpotent(nu, k, ko).L, dtype=float)


def covector(L, eps, p=P) -> np.ndarray:
    return np.linalg.solve(L.T, p * eps ** (1 - W))


def test_the_conjugate_time_is_where_differences_of_the_plain_extremal_turn_singular():
    # Independent method: the determinant of a finite-difference Jacobian of q(t) in p0, from
    # the f64 extremal alone (no variational equation, no dilation), keeps one sign before the
    # engine's time and has the other just after it.
    ko = "3/5"
    L = frame(2, 1, ko)
    sw = oddswim.Swimmer(2.0, 1.0, float(Fraction(ko)))
    p0 = covector(L, EPS)
    t_c = float(S.full_conjugate_times(2, 1, ko, p0, t_max=T_MAX))
    assert 0.05 < t_c < T_MAX
    signs = [np.sign(fd_determinant(sw, p0, f * t_c, L)) for f in (0.3, 0.6, 0.9)]
    after = np.sign(fd_determinant(sw, p0, 1.1 * t_c, L))
    assert len(set(signs)) == 1 and after == -signs[0], (signs, after)


def test_the_reflection_keeps_the_conjugate_time():
    # The reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) maps extremals to
    # extremals, and covectors by the same diagonal map.
    L = frame(2, 1, "3/5")
    p0 = covector(L, EPS)
    R = np.diag([1.0, -1.0, -1.0, -1.0, -1.0])
    t = S.full_conjugate_times(2, 1, "3/5", np.array([p0, R @ p0]), t_max=T_MAX)
    assert np.isfinite(t).all() and abs(t[0] - t[1]) < 1e-9 * t[0], t


def test_the_front_back_mirror_maps_ko_to_minus_ko():
    # Renaming the rear link as the front one, then turning by pi about the origin, is
    # C: (x, y, theta, a1, a2) -> (-x, -y, theta, a2, a1), which fixes q_e and sends k_o to
    # -k_o; covectors go by C too (it is orthogonal and symmetric).
    L = frame(2, 1, "3/5")
    p0 = covector(L, EPS)
    C = np.array([[-1, 0, 0, 0, 0], [0, -1, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, 1], [0, 0, 0, 1, 0]], float)
    a = float(S.full_conjugate_times(2, 1, "3/5", p0, t_max=T_MAX))
    b = float(S.full_conjugate_times(2, 1, "-3/5", C @ p0, t_max=T_MAX))
    assert np.isfinite(a) and abs(a - b) < 1e-9 * a, (a, b)


def test_the_k_scaling_lemma():
    # K -> lam K multiplies the fields by lam, so H*_lam(q, p) = H*_1(q, lam p): the extremal of
    # p0 at lam K is that of lam p0 at K, run lam times faster. t_c(lam K; p0) = t_c(K; lam p0) / lam.
    lam = 3
    L = frame(2, 1, "3/5")
    p0 = covector(L, EPS)
    a = float(S.full_conjugate_times(2, lam, f"{3 * lam}/5", p0, t_max=T_MAX / lam))
    b = float(S.full_conjugate_times(2, 1, "3/5", lam * p0, t_max=T_MAX)) / lam
    assert np.isfinite(a) and abs(a - b) < 1e-9 * a, (a, b)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="t_min"):
        S.full_conjugate_times(2, 1, 0, np.ones(5), t_max=0.1, t_min=0.2)
    with pytest.raises(ValueError, match="shape"):
        S.full_conjugate_times(2, 1, 0, np.ones(4), t_max=0.1)
    with pytest.raises(ValueError, match="finite"):
        S.full_conjugate_times(2, 1, 0, [np.nan, 0, 0, 0, 0], t_max=0.1)
    with pytest.raises(ValueError, match="nu"):
        S.full_conjugate_times(2.0, 1, 0, np.ones(5), t_max=0.1)
    with pytest.raises(ValueError, match="epsilons"):
        S.deformation(2, 1, 0, P, [0.01, -0.01])
    with pytest.raises(ValueError, match="straight line"):
        S.deformation(2, 1, 0, [1.0, 0.0, 0.0, 0.0, 0.0], [0.005, 0.0025])
    with pytest.raises(ValueError, match="'quad'"):
        S.full_conjugate_times(2, 1, 0, np.ones(5), t_max=0.1, precision="quad")
    with pytest.raises(ValueError, match="precision"):
        S.deformation(2, 1, 0, P, [0.01, 0.005], precision="single")


def test_f64_and_double_double_give_one_time_at_finite_amplitude():
    # The default takes f64 at this amplitude (eps / rho(P) = 0.036); double-double, which the
    # core uses below 0.01, must give the same time to the integration's accuracy.
    L = frame(2, 1, "3/5")
    p0 = covector(L, EPS)
    t = [float(S.full_conjugate_times(2, 1, "3/5", p0, t_max=T_MAX, precision=prec))
         for prec in ("auto", "double", "double-double")]
    assert np.isfinite(t).all() and t[0] == t[1] and abs(t[1] - t[2]) < 1e-11 * t[2], t


SMALL = [4e-4, 2e-4, 1e-4]


def test_the_conjugate_time_tends_to_the_cartan_value_like_eps_squared_without_odd_elasticity():
    # The limit: the Cartan group's conjugate time of the covector through the isomorphism
    # (from the Cartan code, not the full model's). At chi = 0 the deviation is of order eps^2:
    # the control fields' corrections are even in eps (the reflection acts on the adapted
    # coordinates as the dilation by -1), and the drift's first-order effect vanishes there.
    d = S.deformation(2, 1, 0, P, SMALL, fit_below=1.0)
    cov, speed = S.cartan_isomorphism(2, 1, 0).covector(P)
    assert d.cartan == pytest.approx(S.cartan_conjugate_time(*cov) / speed, rel=1e-12)
    dev = np.abs(d.deviation)
    assert dev[0] > dev[1] > dev[2] and dev[2] < 5e-5, d.deviation
    assert 1.9 < d.rate < 2.1, d.rate
    assert abs(d.first_order) < 0.05 * abs(d.second_order) * SMALL[0], (d.first_order, d.second_order)


def test_odd_elasticity_deforms_the_conjugate_time_at_first_order_in_proportion_to_chi():
    # At chi = 0.6 and 1 the deviation is of order eps (rate 1), and its first-order coefficient
    # is proportional to chi (measured: 3.317 chi at both, docs/synthesis.md).
    a = {}
    for ko in ("3/5", 1):
        d = S.deformation(2, 1, ko, P, SMALL, fit_below=1.0)
        assert np.all(np.diff(np.abs(d.deviation)) < 0) and abs(d.deviation[-1]) < 5e-4, d.deviation
        local = np.log(d.deviation[1] / d.deviation[2]) / np.log(2.0)
        assert 0.9 < local < 1.3, local
        a[ko] = d.first_order
    assert a[1] > 1 and a["3/5"] / 0.6 == pytest.approx(a[1], rel=0.01), a
