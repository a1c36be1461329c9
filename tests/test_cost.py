"""Section 6: Phi, the reconstruction curvature, the closed forms, and the small-amplitude cost.

Expected values come from exact rational arithmetic (Phi(0), F), from the paper's printed
formulas, or from an independent computation: central differences of the f64 one-period map
(the jets go through the integrator; the differences only call the plain simulation), the
nonlinear steady cycle at small amplitude, and the exact symmetries of the model.
"""

from fractions import Fraction as F

import numpy as np
import pytest

from oddswim import Gait, Swimmer, _core, cost, paper

OMEGA = 4.0
H = 2
N = 4 * H


def _fourier(c):
    return Gait.fourier(OMEGA, np.asarray(c, dtype=float).reshape(H, 2, 2))


def _one_period(s, c, method=("dopri", 0, 1e-13, 1e-15)):
    """The f64 one-period map from rest: (x, y, theta, alpha_m1, alpha_p1, area)."""
    return _core.one_period(s._core, _fourier(c)._args(), np.zeros(2), method)


def _fd_forms(fun, h=1e-3):
    """Linear part and Q of fun(c) = l c + c^T Q c + O(|c|^3) by central differences.
    fun returns a vector of outputs; the results are per output."""
    e = np.eye(N) * h
    f0 = fun(np.zeros(N))
    lin = np.array([(fun(e[i]) - fun(-e[i])) / (2 * h) for i in range(N)]).T
    q = np.zeros((len(f0), N, N))
    for i in range(N):
        q[:, i, i] = (fun(e[i]) - 2 * f0 + fun(-e[i])) / (2 * h * h)
        for j in range(i):
            d = (fun(e[i] + e[j]) - fun(e[i] - e[j]) - fun(-e[i] + e[j]) + fun(-e[i] - e[j])) / (8 * h * h)
            q[:, i, j] = q[:, j, i] = d
    return lin, q


# ------------------------------------------------------------------------------------------ Phi

@pytest.mark.parametrize("nu", [2, 3, F(1, 2), F(7, 3)])
def test_phi_at_the_straight_shape_exactly(nu):
    # tr C0^-1 with C0 = (1/(5 nu)) [[96, 66], [66, 96]] is 5 nu 192 / (96^2 - 66^2) = 16 nu / 81
    # (exact arithmetic by hand); with K, Phi(0) = tr (C0 K)^-1 = 16 nu k / (81 (k^2 + ko^2)).
    for k, ko in [(1, 0), (F(3, 2), F(3, 5)), (2, -1)]:
        assert cost.phi_exact(nu, k, ko) == F(16) * nu * k / (81 * (k**2 + ko**2))
    # The paper's -16 eta / (81 xi k) is the k_o = 0 value in its negative-definite sign.
    assert cost.phi_exact(nu, 1, 0) == -cost.phi0_paper(nu, 1)


@pytest.mark.parametrize("alpha", [[0.3, -0.5], [1.1, 0.4], [-2.0, 2.5]])
def test_phi_against_central_differences_of_the_one_form(alpha):
    s = Swimmer(2.0, 1.0, 0.6)

    def w(a):  # w = alpha^T J S(alpha)^-1, S the shape block of the fields (numpy, independent)
        f = s.control_fields([0, 0, 0, a[0], a[1]])
        return np.asarray(a) @ np.array([[0, 1], [-1, 0]]) @ np.linalg.inv(f[3:, :])

    h = 1e-5
    d0 = (w([alpha[0] + h, alpha[1]]) - w([alpha[0] - h, alpha[1]])) / (2 * h)
    d1 = (w([alpha[0], alpha[1] + h]) - w([alpha[0], alpha[1] - h])) / (2 * h)
    assert cost.phi(s, alpha) == pytest.approx(d0[1] - d1[0], rel=1e-8)


# ------------------------------------------------------------------------------------ curvature

@pytest.mark.parametrize("nu,ko", [(2, 0), (2, F(3, 5)), (3, F(-4, 3)), (F(5, 2), 2)])
def test_reorientation_curvature_vanishes_at_the_straight_shape(nu, ko):
    # The reflection (x, y, theta, alpha) -> (x, -y, -theta, -alpha) makes A_theta even in alpha,
    # so dA_theta = 0 at alpha = 0, exactly: the F of eq. (phase) is zero in the model.
    c = cost.curvature_exact(nu, 1, ko)
    assert c.d_a[2] == 0 and c.total[2] == 0
    assert c.total[1] == 0
    assert c.total == cost.curvature_exact(nu, 1, 0).total  # determined by R alone


def test_translation_curvature_against_a_small_loop():
    # Independent: the steady cycle of a tiny circular gait moves dx = F_x * area.
    s = Swimmer(2.0, 1.0, 0.6)
    fx = float(cost.curvature_exact(2, 1, F(3, 5)).total[0])
    c = s.steady_cycle(Gait.phase_shifted(1e-3, OMEGA))
    assert c.dx / c.area == pytest.approx(fx, rel=1e-5)
    assert abs(c.dtheta / c.area) < 1e-8


# --------------------------------------------------------------------------------- closed forms

@pytest.mark.parametrize("chi", [0.0, 0.3, -0.6, 1.0, 2.5])
def test_isotropic_closed_form_against_the_spectral_radius(chi):
    # eq. (closedform) against the eigenvalues of H = M^dagger J M / 2i with C0 = c0 I.
    a, omega = 9.6, OMEGA
    lam = [cost.area_form_radius(a * np.eye(2), 1.0, x, omega) for x in (0.0, chi)]
    assert lam[0] / lam[1] == pytest.approx(cost.closed_form(chi, a, omega), rel=1e-13)
    # Remark rem:isotropiccost's Lambda(chi) formula as well.
    assert lam[1] == pytest.approx(0.5 * a**2 * (1 + chi**2) / (a**2 + (omega - a * abs(chi)) ** 2), rel=1e-13)


def test_closed_form_slope_by_differences():
    h = 1e-7
    assert (cost.closed_form(h, 9.6, 4) - 1) / h == pytest.approx(cost.closed_form_slope(9.6, 4), rel=1e-5)


def test_closed_form_values_quoted_with_table_2():
    # The caption's "1.000, 0.79, 0.66, 0.57" for a = 9.6, omega = 4: the formula gives 0.792,
    # 0.648 and 0.571; 0.648 does not round to the printed 0.66.
    got = cost.closed_form(np.array(paper.TABLE2_CHI), 9.6, 4)
    assert np.round(got, 2).tolist() == [1.0, 0.79, 0.65, 0.57]


def test_closed_form_full_uses_the_non_isotropic_block():
    s = Swimmer(2.0, 1.0, 0.0)
    np.testing.assert_allclose(cost.shape_block(s), np.array([[96, 66], [66, 96]]) / 10, rtol=1e-14)
    got = cost.closed_form_full(s, OMEGA, [0.0, 0.3, 0.6, 1.0])
    assert got[0] == 1.0 and np.all(np.diff(got) < 0)
    assert abs(got[2] - cost.closed_form(0.6, 9.6, OMEGA)) > 0.1  # far from the isotropic form


# ---------------------------------------------------------------------- small-amplitude forms

@pytest.fixture(scope="module")
def rest06():
    return cost.small_amplitude(Swimmer(2.0, 1.0, 0.6), OMEGA, H)


def test_closure_map_and_forms_against_central_differences(rest06):
    s = Swimmer(2.0, 1.0, 0.6)
    lin, q = _fd_forms(lambda c: _one_period(s, c))
    np.testing.assert_allclose(rest06.B, lin[3:5], rtol=0, atol=1e-6 * np.abs(rest06.B).max())
    for idx, name in [(0, "x"), (5, "area")]:
        scale = np.abs(rest06.Q[name]).max()
        np.testing.assert_allclose(rest06.Q[name], q[idx], rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(rest06.linear["theta"], lin[2], rtol=0, atol=1e-6 * np.abs(lin[2]).max())


def test_steady_forms_against_central_differences():
    s = Swimmer(2.0, 1.0, 0.6)
    sa = cost.small_amplitude(s, OMEGA, H, steady=True)

    def steady(c):
        cyc = s.steady_cycle(_fourier(c), rtol=1e-13, atol=1e-15)
        return np.array([cyc.dx, cyc.area])

    _, q = _fd_forms(steady)
    for idx, name in [(0, "x"), (1, "area")]:
        np.testing.assert_allclose(sa.Q[name], q[idx], rtol=0, atol=1e-6 * np.abs(sa.Q[name]).max())


def test_mu_does_not_depend_on_the_integration(rest06):
    mu = rest06.mu("x")[1]
    s = Swimmer(2.0, 1.0, 0.6)
    for kw in (dict(method="rk4", steps=3000), dict(method="dopri", rtol=1e-11)):
        assert cost.small_amplitude(s, OMEGA, H, **kw).mu("x")[1] == pytest.approx(mu, rel=1e-8)


def test_reflection_kills_the_lateral_and_turning_forms(rest06):
    # (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u): y and theta are odd in c.
    assert np.abs(rest06.Q["y"]).max() == 0 and np.abs(rest06.Q["theta"]).max() == 0
    assert np.abs(rest06.linear["x"]).max() == 0


def test_x_form_is_the_curvature_times_the_area_form_on_closed_gaits(rest06):
    fx = float(cost.curvature_exact(2, 1, F(3, 5)).total[0])
    np.testing.assert_allclose(rest06.restricted("x"), fx * rest06.restricted("area"), rtol=0,
                               atol=1e-9 * np.abs(rest06.restricted("x")).max())


def test_steady_and_rest_forms_agree_on_closed_gaits(rest06):
    # For c in ker B the first-order loop from rest is the steady loop, so the two forms agree there,
    # and mu_steady (over all c) >= mu from rest (over ker B).
    st = cost.small_amplitude(Swimmer(2.0, 1.0, 0.6), OMEGA, H, steady=True)
    z = rest06.constraint_basis()
    np.testing.assert_allclose(z.T @ st.Q["x"] @ z, rest06.restricted("x"), rtol=0, atol=1e-10)
    assert st.mu("x")[1] >= rest06.mu("x")[1]


@pytest.mark.parametrize("chi", [0.6, 1.3])
def test_mirror_relation(chi):
    # Front-back mirror: swimmer(chi) under c is swimmer(-chi) under c[perm], with x, y and the
    # area reversed, theta kept, and the joints swapped in alpha(T).
    p = cost.mirror_permutation(H)
    a = cost.small_amplitude(Swimmer(2.0, 1.0, chi), OMEGA, H)
    b = cost.small_amplitude(Swimmer(2.0, 1.0, -chi), OMEGA, H)
    tol = 1e-11
    np.testing.assert_allclose(b.Q["x"][np.ix_(p, p)], -a.Q["x"], atol=tol)
    np.testing.assert_allclose(b.Q["area"][np.ix_(p, p)], -a.Q["area"], atol=tol)
    np.testing.assert_allclose(b.linear["theta"][p], a.linear["theta"], atol=tol)
    np.testing.assert_allclose(b.B[::-1][:, p], a.B, atol=tol)
    # Consequence: mu_max(-chi) = -mu_min(chi), so J* of a signed +x manoeuvre is not even in chi,
    # while J* for |dx| (either direction) is.
    assert b.mu("x")[1] == pytest.approx(-a.mu("x")[0], rel=1e-9)
    assert b.mu("x")[1] != pytest.approx(a.mu("x")[1], rel=1e-3)


def test_table2_full_model():
    got = cost.table2(2.0, 1.0, OMEGA, [0.3, 0.6, 1.0])
    assert np.all(np.diff(np.concatenate([[1.0], got])) < 0)
    # The model disagrees with Table 2 (0.787, 0.657, 0.571) by far more than its rounding.
    assert np.all(np.abs(got - np.array(paper.TABLE2_FULL[1:])) > 0.05)


def _fd_mu(chi, steady, harmonics=H, index=0, magnitude=False):
    """The top eigenvalue of a per-cycle quadratic form on closed gaits, by the central
    differences of this file (independent of the jets): from rest, the f64 one-period map and
    its closure map (closed gaits are ker B); on the steady orbit, the steady cycle (closed)."""
    s = Swimmer(2.0, 1.0, chi)
    n = 4 * harmonics

    def fourier(c):
        return Gait.fourier(OMEGA, np.asarray(c, dtype=float).reshape(harmonics, 2, 2))

    if steady:
        def f(c):
            cyc = s.steady_cycle(fourier(c))
            return np.array([cyc.dx, cyc.area])
    else:
        def f(c):
            return _core.one_period(s._core, fourier(c)._args(), np.zeros(2), ("dopri", 0, 1e-13, 1e-15))

    e = np.eye(n) * 1e-3
    f0, h = f(np.zeros(n)), 1e-3
    q = np.zeros((n, n))
    lin = np.array([(f(e[i]) - f(-e[i])) / (2 * h) for i in range(n)]).T
    for i in range(n):
        q[i, i] = ((f(e[i]) - 2 * f0 + f(-e[i])) / (2 * h * h))[index]
        for j in range(i):
            q[i, j] = q[j, i] = ((f(e[i] + e[j]) - f(e[i] - e[j]) - f(-e[i] + e[j]) + f(-e[i] - e[j]))
                                 / (8 * h * h))[index]
    if not steady:
        _, sv, vt = np.linalg.svd(lin[3:5])
        z = vt[int(np.sum(sv > 1e-12 * sv[0])):].T
        q = z.T @ q @ z
    ev = np.linalg.eigvalsh(q)
    return max(abs(ev[0]), abs(ev[-1])) if magnitude else ev[-1]


# README's Table 2 numbers, each against central differences of the plain simulation (the
# expected value), and to the 3 digits README prints.
@pytest.mark.parametrize("steady, printed", [(False, (0.690, 0.435, 0.248)), (True, (0.681, 0.414, 0.214))])
def test_table2_ratios_against_central_differences(steady, printed):
    got = cost.table2(2.0, 1.0, OMEGA, [0.3, 0.6, 1.0], steady=steady)
    mus = [_fd_mu(chi, steady) for chi in (0.0, 0.3, 0.6, 1.0)]
    np.testing.assert_allclose(got, mus[0] / np.array(mus[1:]), rtol=1e-5)
    np.testing.assert_allclose(got, printed, atol=5e-4)


def test_full_c0_closed_form_against_the_steady_cycle_and_eq_closedform():
    # README's 0.718, 0.498, 0.352: the spectral radius with the model's C0 is the one-harmonic
    # steady-orbit area form (max |eigenvalue|), which central differences of the steady cycle
    # give independently.
    got = cost.closed_form_full(Swimmer(2.0, 1.0, 0.0), OMEGA, [0.3, 0.6, 1.0])
    mus = [_fd_mu(chi, True, harmonics=1, index=1, magnitude=True) for chi in (0.0, 0.3, 0.6, 1.0)]
    np.testing.assert_allclose(got, mus[0] / np.array(mus[1:]), rtol=1e-5)
    np.testing.assert_allclose(got, (0.718, 0.498, 0.352), atol=5e-4)
    # With C0 = 9.6 I the spectral radius is eq. (closedform), written out here as printed:
    # (a^2 + (omega - a|chi|)^2) / ((1 + chi^2)(a^2 + omega^2)).
    a = 9.6
    for chi in (0.3, 0.6, 1.0):
        lam = [cost.area_form_radius(a * np.eye(2), 1.0, x, OMEGA) for x in (0.0, chi)]
        want = (a**2 + (OMEGA - a * chi) ** 2) / ((1 + chi**2) * (a**2 + OMEGA**2))
        assert lam[0] / lam[1] == pytest.approx(want, rel=1e-13)


def test_table2_is_even_in_chi_only_for_a_target_of_either_sign():
    plus = cost.table2(2.0, 1.0, OMEGA, [0.6], magnitude=True)
    minus = cost.table2(2.0, 1.0, OMEGA, [-0.6], magnitude=True)
    assert plus[0] == pytest.approx(minus[0], rel=1e-9)


# -------------------------------------------------------------------------------- the cubic turn

def test_cubic_turn_against_the_nonlinear_steady_cycle():
    s = Swimmer(2.0, 1.0, 0.6)
    sa = cost.small_amplitude(s, OMEGA, H, steady=True, order=3)
    c = np.random.default_rng(3).standard_normal(N)
    c /= np.linalg.norm(c)
    t3 = np.einsum("ijk,i,j,k->", sa.cubic["theta"], c, c, c)
    # theta per steady cycle is odd in c: eps^3 T[c] + O(eps^5); Richardson on two amplitudes.
    th = [s.steady_cycle(_fourier(e * c), rtol=1e-13, atol=1e-16).dtheta / e**3 for e in (2e-2, 1e-2)]
    assert (4 * th[1] - th[0]) / 3 == pytest.approx(t3, rel=1e-5)


def test_turn_from_rest_with_closure_equals_the_steady_turn_on_closed_gaits():
    s = Swimmer(2.0, 1.0, 0.6)
    rest = cost.turn(s, OMEGA, H, steady=False, starts=4)
    st = cost.small_amplitude(s, OMEGA, H, steady=True, order=3)
    z = rest.basis
    tz = np.einsum("abc,ai,bj,ck->ijk", st.cubic["theta"], z, z, z)
    np.testing.assert_allclose(rest.tensor, tz, rtol=0, atol=1e-9 * np.abs(tz).max())
    assert rest.optimiser_agreeing >= 2


def test_bad_input():
    s = Swimmer()
    with pytest.raises(ValueError, match="omega"):
        cost.small_amplitude(s, -1.0)
    with pytest.raises(ValueError, match="harmonics"):
        cost.small_amplitude(s, 4.0, harmonics=4)
    with pytest.raises(ValueError, match="harmonics"):
        cost.small_amplitude(s, 4.0, harmonics=3, order=3)
    with pytest.raises(ValueError, match="order"):
        cost.small_amplitude(s, 4.0, order=4)
    with pytest.raises(ValueError, match="component"):
        cost.small_amplitude(s, 4.0).mu("z")
    with pytest.raises(ValueError, match="chis"):
        cost.closed_form_full(s, 4.0, [])
    with pytest.raises(ValueError, match="a must be positive"):
        cost.closed_form(0.3, -1, 4)
    with pytest.raises(TypeError, match="Swimmer"):
        cost.phi(None, [0, 0])
