"""Section 3, Section 5 and Appendix B: growth vector, abnormal covectors, Leibniz, nilpotent model.

Expected values come from the paper (v1, v2, Appendix B's printed polynomials), from exact
rational arithmetic, or from an independent computation (least squares against the fields).
"""

from fractions import Fraction as F

import numpy as np
import pytest

from oddswim import Swimmer, paper, structure

RNG = np.random.default_rng(7)
SHAPES = RNG.uniform(-2.5, 2.5, (12, 2))

# The paper's abnormal covectors at q_e (Theorem thm:rigidity), as (p1, ..., p5) with p1 = 0.
PAPER_V1 = (F(0), F(3), F(27, 14), F(0), F(1))
PAPER_V2 = (F(0), F(-3), F(27, 14), F(1), F(0))


@pytest.mark.parametrize("ko", [0, F(3, 5), F(-13, 10)])
def test_abnormal_basis_is_the_papers_exactly(ko):
    b = structure.abnormal_basis(2, 1, ko)
    assert b.v1 == PAPER_V1 and b.v2 == PAPER_V2
    assert b.ko_independent


@pytest.mark.parametrize("nu", [F(1, 2), 3, F(7, 3)])
def test_abnormal_basis_is_parameter_free(nu):
    # The paper calls the kernel parameter-free: it does not depend on nu or k either.
    b = structure.abnormal_basis(nu, F(5, 2), F(1, 3))
    assert (b.v1, b.v2) == (PAPER_V1, PAPER_V2)


def test_abnormal_basis_annihilates_the_flag_in_f64():
    cols = Swimmer(2.0, 1.0, 0.6).bracket_matrix([0, 0], degree=2)
    for v in (PAPER_V1, PAPER_V2):
        assert np.abs(np.array([float(x) for x in v]) @ cols).max() < 1e-13


@pytest.mark.parametrize("alpha", SHAPES[:6].tolist())
def test_annihilator_dimension_and_ko_independence(alpha):
    bases = [structure.annihilator(Swimmer(2.0, 1.0, ko), alpha) for ko in (0.0, 0.6, -2.0)]
    assert all(b.shape == (2, 5) for b in bases)
    for b in bases[1:]:
        assert structure.subspace_distance(bases[0], b) < 1e-12
    cols = Swimmer(2.0, 1.0, 0.6).bracket_matrix(alpha, degree=2)
    assert np.abs(bases[1] @ cols).max() < 1e-12 * np.abs(cols).max()


@pytest.mark.parametrize("alpha", SHAPES.tolist())
def test_drift_brackets_lie_in_the_flag(alpha):
    s = Swimmer(2.0, 1.0, 0.6)
    assert structure.leibniz_residual(s, alpha) < 1e-12
    # The Leibniz identity itself, from the fields alone:
    # [f0, f1] = (f1 . d alpha_-1) f1 + (f1 . d alpha_+1) f2 + alpha_+1 [f1, f2], and symmetrically.
    f = s.bracket_matrix(alpha, degree=2)
    f1, f2, f12 = f[:, 0], f[:, 1], f[:, 2]
    want1 = f1[3] * f1 + f1[4] * f2 + alpha[1] * f12
    want2 = f2[3] * f1 + f2[4] * f2 - alpha[0] * f12
    got = structure.drift_brackets(s, alpha)
    scale = np.abs(got).max()
    assert np.abs(got[:, 0] - want1).max() < 1e-12 * scale
    assert np.abs(got[:, 1] - want2).max() < 1e-12 * scale


def test_growth_vector_at_the_straight_shape_and_on_sigma():
    s = Swimmer(2.0, 1.0, 0.6)
    assert structure.growth_vector(s, [0, 0]).vector == (2, 3, 5)
    on_sigma = s.sigma_point([0.9, -0.9], [1.2, -1.2])
    g = structure.growth_vector(s, on_sigma)
    assert g.vector == (2, 3, 4, 5) and g.step == 4
    assert g.singular_values[2][-1] < 1e-12 * g.singular_values[2][0]
    # nu = 1: det L vanishes everywhere and the degree-4 family has rank 3.
    assert structure.growth_vector(Swimmer(1.0, 1.0, 0.6), [0.3, 0.2]).ranks == (2, 3, 3, 3)


@pytest.mark.parametrize("params", [(2, 1, 0), (2, 1, F(3, 5)), (3, F(1, 2), F(-7, 4)), (F(5, 3), 2, 1)])
def test_nilpotent_model_is_the_free_step_three_algebra(params):
    n = structure.nilpotent(*params)
    assert n.growth == (2, 3, 5)
    assert n.length4_vanish
    # In adapted coordinates the brackets at the origin are the columns of L, i.e. the unit vectors.
    assert n.det_at_origin == 1
    for i, w in enumerate([(1,), (2,), (1, 2), (1, 1, 2), (2, 1, 2)]):
        assert n.value_at_origin(w) == [F(int(r == i)) for r in range(5)]
    # Linearly adapted coordinates happen to be privileged here: nothing below the weight.
    assert n.lower_weight_terms() == {}


def test_nilpotent_brackets_are_homogeneous():
    n = structure.nilpotent(2, 1, F(3, 5))
    for word, field in n.brackets.items():
        for j, poly in field.items():
            for mono in poly:
                assert sum(e * w for e, w in zip(mono, structure.WEIGHTS)) == structure.WEIGHTS[j - 1] - len(word)


APPENDIX_PARAMS = [(2, F(1), F(3, 5)), (3, F(1, 2), F(-7, 4)), (F(5, 3), F(2), F(1)), (7, F(3), F(-2, 9))]


@pytest.mark.parametrize("i,j", sorted(paper.APPENDIX_B))
@pytest.mark.parametrize("params", APPENDIX_PARAMS)
def test_appendix_b_component(i, j, params):
    """Appendix B against the engine's truncation, component by component.

    Findings: (a) every component printed with k_o holds with k_o replaced by -k_o, that is with
    K transposed; as printed, the k_o-dependent components (3, 4, 5) differ. (b) f1hat^(5) has,
    besides, one sign wrong: the factor (15k^2 - 8 k k_o + 15 k_o^2) of its eta^4 term must read
    (15k^2 + 8 k k_o + 15 k_o^2). At k_o = 0 every component holds as printed.
    """
    nu, k, ko = params
    n = structure.nilpotent(nu, k, ko)
    engine = n.hat[i][j]
    corrected = paper.f1hat5_corrected if (i, j) == (1, 5) else None
    assert engine == paper.appendix_b_coefficients(i, j, nu, k, -ko, corrected)
    as_printed = paper.appendix_b_coefficients(i, j, nu, k, ko)
    if j <= 2:
        assert engine == as_printed
    else:
        assert engine != as_printed
    if (i, j) == (1, 5):
        assert engine != paper.appendix_b_coefficients(1, 5, nu, k, -ko)


@pytest.mark.parametrize("i,j", sorted(paper.APPENDIX_B))
def test_appendix_b_holds_as_printed_at_ko_zero(i, j):
    for nu, k in [(2, 1), (F(9, 4), F(3, 2))]:
        assert structure.nilpotent(nu, k, 0).hat[i][j] == paper.appendix_b_coefficients(i, j, nu, k, 0)


@pytest.mark.parametrize("chi", [0.3, 0.6, -1.7])
def test_metric_scaling(chi):
    # The metric in which f1, f2 are orthonormal scales by 1/(1 + chi^2); the co-metric of the
    # Hamiltonian (eq. (H)) by 1 + chi^2, which is Theorem thm:nilpotent's g_chi = (1 + chi^2) g_0
    # read as a co-metric. Expected: K^T K = k^2 (1 + chi^2) I, exactly.
    for alpha in SHAPES[:4]:
        g, h, res = structure.metric_scaling(2.0, 1.3, chi, alpha)
        assert abs(g * (1 + chi**2) - 1) < 1e-12
        assert abs(h / (1 + chi**2) - 1) < 1e-12
        assert res < 1e-12


def test_weak_drift():
    assert structure.weak_drift([0.5, 0.5]) is True
    assert structure.weak_drift([0.8, 0.8]) is False
    w = np.diag([4.0, 0.25])
    got = structure.weak_drift(np.array([[0.3, 1.5], [0.6, 0.0], [0.0, 2.1]]), w)
    assert got.tolist() == [True, False, False]
    with pytest.raises(ValueError, match="W must be symmetric"):
        structure.weak_drift([0.1, 0.1], [[1, 1], [0, 1]])
    with pytest.raises(ValueError, match="positive definite"):
        structure.weak_drift([0.1, 0.1], [[1, 0], [0, -1]])
    with pytest.raises(ValueError, match="alpha must have shape"):
        structure.weak_drift([0.1, 0.1, 0.2])


def test_bad_input():
    with pytest.raises(ValueError, match="nu"):
        structure.abnormal_basis(0, 1, 0)
    with pytest.raises(ValueError, match="ko"):
        structure.nilpotent(2, 1, 0.6)  # a float is not a rational the user meant
    with pytest.raises(ValueError, match="nu"):
        structure.nilpotent(1, 1, 0)  # det L = 0 at nu = 1: no adapted coordinates
    with pytest.raises(ValueError, match="rel_tol"):
        structure.growth_vector(Swimmer(), [0, 0], rel_tol=2)
    with pytest.raises(TypeError, match="Swimmer"):
        structure.growth_vector("swimmer", [0, 0])


# ------------------------------------------------------- Sigma through the reflection-fixed shapes

def test_sigma_meets_the_fixed_shapes_only_near_nu_1_1984_with_step_5():
    # nu* = 1.19844697342195: scipy's brentq on Swimmer.det_l at (0, pi) in f64, an independent
    # root finder on the generic code (the engine's own bisection runs in double-double).
    from scipy.optimize import brentq

    want = brentq(lambda nu: Swimmer(nu, 1.0, 0.0).det_l([0.0, np.pi]), 1.19, 1.21, xtol=1e-14)
    found = structure.sigma_through_fixed_shapes(nu_min=1.01, nu_max=50.0, samples=1500)
    assert sorted(c.shape for c in found) == [(0, 1), (1, 0)]
    for c in found:
        assert c.nu == pytest.approx(want, abs=1e-11)
        lo, hi = c.nu_interval
        assert lo < F(want) < hi and hi - lo < F(1, 10**8)
        (a_lo, a_hi), (b_lo, b_hi) = c.enclosures
        assert a_hi < 0 < b_lo  # det L goes from negative to positive as nu crosses nu*
        assert c.degree4_ratio < 1e-12 and c.degree5_ratio > 1e-6 and c.step == 5


def test_the_crossing_does_not_depend_on_k_and_ko():
    # The K-scaling lemma: det L scales by a power of k^2 + ko^2, so its zeros do not move.
    a = structure.sigma_through_fixed_shapes(nu_min=1.1, nu_max=1.3, samples=50)
    b = structure.sigma_through_fixed_shapes(k="1/2", ko="3/5", nu_min=1.1, nu_max=1.3, samples=50)
    assert [c.shape for c in a] == [c.shape for c in b] == [(0, 1), (1, 0)]
    for x, y in zip(a, b):
        assert x.nu == pytest.approx(y.nu, abs=1e-11)


def test_away_from_the_crossing_the_degree_4_family_has_rank_5_at_0_pi():
    s4, s5 = structure.degree_five_singular_values(Swimmer(2.0, 1.0, 0.0), [0.0, np.pi])
    assert s4.shape == (5,) and s5.shape == (5,)
    assert s4[4] / s4[0] > 1e-4 and s5[0] >= s4[0]


def test_fixed_shape_bad_input():
    with pytest.raises(ValueError, match="nu_min"):
        structure.sigma_through_fixed_shapes(nu_min=2.0, nu_max=1.0)
    with pytest.raises(ValueError, match="samples"):
        structure.sigma_through_fixed_shapes(samples=1)
    with pytest.raises(ValueError, match="width"):
        structure.sigma_through_fixed_shapes(width=0.0)
    with pytest.raises(ValueError, match="ko"):
        structure.sigma_through_fixed_shapes(ko=0.5)


def _det_l_dd(nu, alpha):
    return sum(Swimmer(nu, 1.0, 0.0).det_l_dd(list(alpha)))


@pytest.mark.parametrize("alpha", [(0.3, -0.5), (2.0, -1.0), (0.6, 0.6)])
def test_det_l_falls_like_nu_to_the_minus_10_at_generic_shapes(alpha):
    # As nu -> infinity the normal drag dominates: away from the aligned shapes R/nu has the
    # invertible limit R_n, so the fields scale as 1/nu (time runs nu times slower), a bracket
    # of length w as nu^-w, and det L, of weights 1 + 1 + 2 + 3 + 3, as nu^-10 (docs/certificate.md).
    # The correction is of order 1/nu: the local slope's distance from -10 shrinks tenfold a
    # decade.
    d = np.log10(np.abs([_det_l_dd(nu, alpha) for nu in (1e4, 1e5, 1e6, 1e7)]))
    off = np.diff(d) + 10
    assert abs(off[-1]) < 1e-3
    assert off[1:] / off[:-1] == pytest.approx([0.1, 0.1], rel=0.1)


def test_near_the_straight_shape_det_l_lives_on_the_scale_one_over_sqrt_nu():
    # Measured (docs/certificate.md): nu^7 det L at alpha = beta / sqrt(nu) tends to a limit
    # G(beta) as nu -> infinity, with corrections of order 1/nu; G changes sign along the
    # diagonal, so Sigma comes to the straight shape at distance of order nu^-1/2.
    for beta in [(1.0, -1.0), (3.0, 0.0), (0.9, -2.4)]:
        g = [nu**7 * _det_l_dd(nu, np.array(beta) / np.sqrt(nu)) for nu in (1e5, 1e6)]
        assert g[1] == pytest.approx(g[0], rel=1e-3)
    along = [1e6**7 * _det_l_dd(1e6, (b / 1e3, b / 1e3)) for b in (1.0, 3.0)]
    assert along[0] > 0 > along[1]
