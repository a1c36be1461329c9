"""The foundation from Python: every API function, its error paths, and checks whose expected
values come from the paper, docs/conventions.md, exact rationals or an independent implementation."""

import os
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

import baselines
import oddswim
from oddswim import Swimmer, paper

RNG = np.random.default_rng(20261213)


def random_q(n):
    return np.column_stack([RNG.uniform(-2, 2, n), RNG.uniform(-2, 2, n), RNG.uniform(-np.pi, np.pi, (n, 3))])


# ------------------------------------------------------------------ resistance matrix


@pytest.mark.parametrize("nu", [0.5, 1.0, 2.0, 4.0])
def test_resistance_matches_independent_assembly(nu):
    s = Swimmer(nu=nu)
    for q in random_q(20):
        r = s.resistance(q)
        assert np.abs(r + baselines.minus_r(nu, q[2], q[3], q[4])).max() <= 1e-13
        assert np.abs(r - s.resistance_quadrature(q, n=3)).max() <= 1e-13


def test_resistance_symmetric_negative_definite():
    s = Swimmer(2.0, 1.0, 0.6)
    for q in random_q(30):
        r = s.resistance(q)
        assert np.array_equal(r, r.T)
        assert np.linalg.eigvalsh(r).max() < 0
    assert s.resistance(np.zeros(5))[3, 3] == pytest.approx(-2 / 3, abs=0)  # Appendix A: -nu/3


# ------------------------------------------------------------------ fields and drift


def test_straight_shape_fields_are_documented_rationals():
    # docs/conventions.md, in the physical sign (exact rationals; Appendix A's sign flips both).
    f = Swimmer(2.0, 1.0, 0.0).control_fields(np.zeros(5))
    np.testing.assert_allclose(f[:, 0], [0, 0.5, -4.2, 9.6, 6.6], atol=1e-14)
    np.testing.assert_allclose(f[:, 1], [0, -0.5, -4.2, 6.6, 9.6], atol=1e-14)


def test_fields_match_independent_solve_and_equivariance():
    s = Swimmer(1.7, 0.9, -0.3)
    for q in random_q(20):
        ref = baselines.fields_numpy(1.7, 0.9, -0.3, q[2], q[3], q[4])
        np.testing.assert_allclose(s.control_fields(q), ref, atol=1e-12)
        # f(theta, alpha) = T(theta) f(0, alpha)
        c, sn = np.cos(q[2]), np.sin(q[2])
        t = np.eye(5)
        t[:2, :2] = [[c, -sn], [sn, c]]
        np.testing.assert_allclose(s.control_fields(q), t @ s.control_fields([0, 0, 0, q[3], q[4]]), atol=1e-12)


def test_drift_identity():
    s = Swimmer(2.0, 1.0, 0.6)
    for q in random_q(20):
        f = s.control_fields(q)
        np.testing.assert_allclose(s.drift(q), -(q[3] * f[:, 0] + q[4] * f[:, 1]), rtol=0, atol=1e-14)


# ------------------------------------------------------------------ brackets


def test_first_bracket_is_three_e_x_at_straight_shape():
    # docs/conventions.md: [f1,f2] = 3 e_x exactly for nu = 2, k = 1, ko = 0.
    b = Swimmer(2.0, 1.0, 0.0).bracket_matrix([0.0, 0.0], degree=3)
    assert b.shape == (5, 5)
    np.testing.assert_allclose(b[:, 2], [3, 0, 0, 0, 0], atol=1e-13)


def test_bracket_shapes_and_column_names():
    s = Swimmer()
    assert s.bracket_matrix([0.2, 0.1], degree=2).shape == (5, 3)
    assert s.bracket_matrix([0.2, 0.1], degree=4).shape == (5, 9)
    assert oddswim.BRACKET_COLUMNS[5] == "[f1,[f1,[f1,f2]]]"
    assert len(oddswim.BRACKET_COLUMNS) == 9


@pytest.mark.parametrize("degree", [3, 4])
def test_fd_brackets_agree_with_jets(degree):
    s = Swimmer(2.0, 1.0, 0.6)
    a = [0.7, -0.4]
    jet = s.bracket_matrix(a, degree=degree)
    fd = s.bracket_matrix(a, degree=degree, method="fd", order=8)
    scale = np.abs(jet).max()
    assert np.abs(jet - fd).max() / scale < 1e-6


def test_fd_error_falls_with_order():
    s = Swimmer(2.0, 1.0, 0.6)
    a = [0.3, 0.9]
    jet = s.bracket_matrix(a, degree=3)
    errs = [np.abs(jet - s.bracket_matrix(a, 3, "fd", order=p, step=0.1)).max() for p in (2, 4, 6, 8)]
    assert all(e2 < 0.5 * e1 for e1, e2 in zip(errs, errs[1:])), errs


def test_jets_agree_with_independent_numpy_fd_det_l():
    s = Swimmer(2.0, 1.0, 0.6)
    am, ap = RNG.uniform(-2, 2, 6), RNG.uniform(-2, 2, 6)
    ref = baselines.det_l_numpy(2.0, 1.0, 0.6, am, ap, h=2e-3, order=6)
    got = np.array([s.det_l([a, b]) for a, b in zip(am, ap)])
    np.testing.assert_allclose(got, ref, rtol=1e-6, atol=1e-6 * np.abs(ref).max())


# ------------------------------------------------------------------ det L


def test_det_l_exact_documented_value():
    assert oddswim.det_l_straight_exact(2, 1, "3/5") == Fraction(668046171592224, 6103515625)
    assert oddswim.det_l_straight_exact(2, 1, Fraction(3, 5)) == Fraction(668046171592224, 6103515625)


@pytest.mark.parametrize("nu,k,ko", [(1, 1, 0), ("1", "2", "3/7"), (2, 1, 0), ("3/2", "2/3", "1/5"),
                                      (5, 1, -1), ("7/4", 3, "11/10"), ("1/3", "1/2", 2)])
def test_det_l_exact_matches_eq_detl(nu, k, ko):
    got = oddswim.det_l_straight_exact(nu, k, ko)
    assert isinstance(got, Fraction)
    assert got == paper.det_l(Fraction(nu), Fraction(k), Fraction(ko))
    if Fraction(nu) == 1:
        assert got == 0


def test_float_det_l_at_straight_shape_matches_exact():
    exact = oddswim.det_l_straight_exact(2, 1, "1/2")
    assert Swimmer(2.0, 1.0, 0.5).det_l([0, 0]) == pytest.approx(float(exact), rel=1e-14)


@pytest.mark.parametrize("chi", [0.3, 0.6, 1.0])
def test_k_scaling_lemma(chi):
    s0, sc = Swimmer(2.0, 1.0, 0.0), Swimmer(2.0, 1.0, chi)
    for a in RNG.uniform(-3, 3, (15, 2)):
        d0 = s0.det_l(a)
        if abs(d0) > 1e-3:
            assert sc.det_l(a) == pytest.approx((1 + chi**2) ** 5 * d0, rel=1e-12)
        np.testing.assert_allclose(sc.bracket_matrix(a, 2)[:, 2], (1 + chi**2) * s0.bracket_matrix(a, 2)[:, 2],
                                   rtol=1e-12, atol=1e-12)


def test_det_l_f64_against_double_double():
    s = Swimmer(2.0, 1.0, 0.6)
    for a in RNG.uniform(-3, 3, (30, 2)):
        hi, lo = s.det_l_dd(a)
        if abs(hi) > 1e-2:
            assert s.det_l(a) == pytest.approx(hi + lo, rel=1e-11)


def test_det_l_reflection_and_swap_symmetry():
    # The mirror alpha -> -alpha flips the orientation of the frame: f_i -> -M f_i, [f1,f2] ->
    # M [f1,f2], degree 3 -> -M, with det M = 1, so det L(-alpha) = det L(alpha).
    s = Swimmer(2.0, 1.0, 0.6)
    for a in RNG.uniform(-3, 3, (10, 2)):
        assert s.det_l(-a) == pytest.approx(s.det_l(a), rel=1e-12, abs=1e-9)


def test_det_l_grid_matches_pointwise():
    s = Swimmer(2.0, 1.0, 0.6)
    am, ap = np.linspace(-3, 3, 7), np.linspace(-2, 2.5, 5)
    g = s.det_l_grid(am, ap, reference=True)
    fast = s.det_l_grid(am, ap)
    assert g.shape == fast.shape == (5, 7)
    for i, b in enumerate(ap):
        for j, a in enumerate(am):
            assert g[i, j] == s.det_l([a, b])
    # The vectorised kernel rounds in another order: it agrees to round-off of det L's scale.
    np.testing.assert_allclose(fast, g, rtol=1e-10, atol=1e-15 * np.abs(g).max())


def _output_on_1_and_2_threads(code: str) -> list:
    """The standard output of ``code`` run in a fresh interpreter with 1, then 2, rayon threads."""
    outs = []
    for n in ("1", "2"):
        env = dict(os.environ, RAYON_NUM_THREADS=n)
        outs.append(subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, check=True).stdout)
    return outs


def test_det_l_grid_independent_of_thread_count():
    code = ("import numpy as np, oddswim; a = np.linspace(-3, 3, 64);"
            "import sys; sys.stdout.write(oddswim.Swimmer(2, 1, 0.6).det_l_grid(a, a).tobytes().hex())")
    outs = _output_on_1_and_2_threads(code)
    assert outs[0] == outs[1] and len(outs[0]) == 64 * 64 * 16


def test_singular_values_shapes():
    s = Swimmer()
    assert s.singular_values([0.1, 0.2], 3).shape == (5,)
    assert s.singular_values([0.1, 0.2], 4).shape == (5,)
    sv = s.singular_values([0.1, 0.2], 3)
    assert np.all(np.diff(sv) <= 0)


def test_singular_values_of_many_shapes():
    # The batch is the single-shape call row by row, bit for bit, and does not depend on the
    # thread count.
    s = Swimmer(2.0, 1.0, 0.6)
    alphas = np.random.default_rng(3).uniform(-np.pi, np.pi, (40, 2))
    for degree in (3, 4):
        many = s.singular_values(alphas, degree)
        assert many.shape == (40, 5)
        for n in (0, 17, 39):
            assert np.array_equal(many[n], s.singular_values(alphas[n], degree))
    code = ("import numpy as np, sys; from oddswim import Swimmer; "
            "a = np.random.default_rng(3).uniform(-3, 3, (300, 2)); "
            "sys.stdout.buffer.write(Swimmer(2.0, 1.0, 0.6).singular_values(a, 4).tobytes())")
    outs = _output_on_1_and_2_threads(code)
    assert outs[0] == outs[1] and len(outs[0]) == 300 * 5 * 8
    for bad, match in (([[0.1, 0.2, 0.3]], "shape"), (np.zeros((0, 2)), "shape"), ([[0.1, np.nan]], "finite")):
        with pytest.raises(ValueError, match=match):
            s.singular_values(bad, 4)


# ------------------------------------------------------------------ errors


@pytest.mark.parametrize("args,needle", [((0.0, 1.0, 0.0), "nu"), ((-1.0, 1.0, 0.0), "-1"),
                                         ((2.0, 0.0, 0.0), "k"), ((2.0, 1.0, float("nan")), "ko"),
                                         ((float("inf"), 1.0, 0.0), "nu"), (("2", 1.0, 0.0), "nu")])
def test_bad_parameters(args, needle):
    with pytest.raises(ValueError, match=needle):
        Swimmer(*args)


def test_bad_arrays():
    s = Swimmer()
    with pytest.raises(ValueError, match=r"q must have shape \(5,\)"):
        s.resistance([0, 0, 0])
    with pytest.raises(ValueError, match="q must be finite"):
        s.control_fields([0, 0, np.nan, 0, 0])
    with pytest.raises(ValueError, match="q"):
        s.drift(np.zeros((5, 1)))
    with pytest.raises(ValueError, match="alpha"):
        s.det_l([1.0])
    with pytest.raises(ValueError, match="alpha"):
        s.det_l_dd([np.inf, 0])
    with pytest.raises(ValueError, match="alpha_m1 must not be empty"):
        s.det_l_grid([], [0.0])
    with pytest.raises(ValueError, match="alpha_p1 must be a 1-D"):
        s.det_l_grid([0.0], [[0.0]])
    with pytest.raises(ValueError, match="alpha_m1 must be finite"):
        s.det_l_grid([np.nan], [0.0])
    with pytest.raises(ValueError, match="degree"):
        s.bracket_matrix([0, 0], degree=5)
    with pytest.raises(ValueError, match="method"):
        s.bracket_matrix([0, 0], method="symbolic")
    with pytest.raises(ValueError, match="order"):
        s.bracket_matrix([0, 0], method="fd", order=3)
    with pytest.raises(ValueError, match="step"):
        s.bracket_matrix([0, 0], method="fd", step=-1e-3)
    with pytest.raises(ValueError, match="degree"):
        s.singular_values([0, 0], degree=2)
    with pytest.raises(ValueError, match="n must be"):
        s.resistance_quadrature(np.zeros(5), n=0)


def test_bad_exact_inputs():
    with pytest.raises(ValueError, match="nu"):
        oddswim.det_l_straight_exact(0, 1, 0)
    with pytest.raises(ValueError, match="k"):
        oddswim.det_l_straight_exact(2, "-1/2", 0)
    with pytest.raises(ValueError, match="ko"):
        oddswim.det_l_straight_exact(2, 1, "three fifths")
    with pytest.raises(ValueError, match="ko"):
        oddswim.det_l_straight_exact(2, 1, 0.6)
    with pytest.raises(ValueError, match="nu"):
        oddswim.det_l_straight_exact("1/0", 1, 0)


def test_repr_and_properties():
    s = Swimmer(2.0, 2.0, 1.0)
    assert (s.nu, s.k, s.ko, s.chi) == (2.0, 2.0, 1.0, 0.5)
    assert "Swimmer(nu=2.0" in repr(s)


def test_det_l_gradient_matches_central_differences():
    s = Swimmer(2.0, 1.0, 0.6)
    for a in RNG.uniform(-3, 3, (8, 2)):
        d, g = s.det_l_gradient(a)
        assert d == pytest.approx(s.det_l(a), rel=1e-12, abs=1e-9)
        h = 1e-5
        fd = [(s.det_l(a + h * e) - s.det_l(a - h * e)) / (2 * h) for e in np.eye(2)]
        np.testing.assert_allclose(g, fd, rtol=1e-6, atol=1e-6 * np.abs(fd).max())
    with pytest.raises(ValueError, match="alpha"):
        s.det_l_gradient([0.0])


def test_det_l_grid_progress_blocks_give_identical_values(monkeypatch):
    monkeypatch.setattr(oddswim, "_GRID_BLOCK", 200)  # 4 rows per block: 11 blocks
    s = Swimmer(2.0, 1.0, 0.6)
    am, ap = np.linspace(-3, 3, 50), np.linspace(-3, 3, 41)
    np.testing.assert_array_equal(s.det_l_grid(am, ap, progress=True), s.det_l_grid(am, ap, progress=False))
