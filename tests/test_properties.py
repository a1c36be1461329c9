"""Property tests (hypothesis) on the public Python functions: every call either returns finite
numbers of the documented shape, or raises ValueError/TypeError naming the offending argument.
Nothing crashes the interpreter. Example counts are bounded to keep the suite short."""

import re
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import oddswim
from oddswim import Gait, Swimmer, cost, structure

FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
# No shrinking for the slow ones: a failure is reported as found, without minutes of shrinking.
SLOW = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow],
                phases=[Phase.explicit, Phase.reuse, Phase.generate])

any_float = st.floats(allow_nan=True, allow_infinity=True)
angle = st.one_of(st.floats(-10, 10), st.sampled_from([0.0, np.pi, -np.pi, 1e-300, 1e300, np.nan, np.inf]))
param = st.one_of(st.floats(-1e3, 1e3), st.sampled_from([1.0, 1.0 + 1e-12, 1e300, 1e-300, 0.0, -0.0, np.nan, -np.inf]))
wrong = st.one_of(st.none(), st.text(max_size=3), st.lists(st.integers(), max_size=2), st.just(object()))
dtypes = st.sampled_from([np.float64, np.float32, np.int64, np.int8, np.complex128, np.bool_, object])


def arrays(n):
    """Arrays of the right length, wrong lengths, other dtypes and ranks, and non-contiguous views."""
    right = hnp.arrays(np.float64, (n,), elements=angle)
    shapes = hnp.array_shapes(min_dims=0, max_dims=3, max_side=7)
    other = st.builds(lambda a, t: a.astype(t) if t is not object else a.astype(object),
                      hnp.arrays(np.float64, shapes, elements=st.floats(-4, 4)), dtypes)
    strided = hnp.arrays(np.float64, (2 * n,), elements=st.floats(-4, 4)).map(lambda a: a[::2])
    return st.one_of(right, other, strided, wrong)


def names_argument(msg: str, name: str) -> bool:
    """Whether the message names the argument as the one at fault: a phrase ("bracket column",
    "outside the range") anywhere; a name ("k", "alpha") only as a word that the message goes on
    to judge ("k must ...", "alpha_m1 is ...", "omega: ..."), not inside a list of parameters
    such as "for nu = 2, k = 1"."""
    if " " in name:
        return name in msg
    verbs = r"(must|is|are|has|have|should|cannot|needs|need|got|:|\(|\[|,? got)"
    if re.search(rf"(?<![\w.]){re.escape(name)}(_\w+)?\s*`?'?\s*{verbs}", msg):
        return True
    # "chi = 3e182 is outside ...": the name, its value, and a verb (a word: not the ":" that
    # ends a list of parameters)
    return re.search(rf"(?<![\w.]){re.escape(name)}(_\w+)? = \S+ (is|must|has)\b", msg) is not None


def test_names_argument_is_not_fooled_by_a_list_of_parameters():
    assert names_argument("k must be positive, got -1.0", "k")
    assert names_argument("alpha_m1 must be a finite number, got NaN", "alpha")
    assert not names_argument("det L is outside the range of f64 for nu = 2, k = 1, ko = 0", "k")
    assert names_argument("chi = -2.9e+182 is outside the range where the metric fits in f64", "chi")
    assert not names_argument("bad for nu = 2, k = 1, ko = 0: its largest entry is 0", "ko")
    assert not names_argument("something broke near a bend", "a")
    assert names_argument("the bracket column 3 is outside the range of f64", "outside the range")


def ok_or_named(fn, names, finite_shape=None):
    """Call fn; it returns finite values (of the given shape) or raises naming an argument."""
    try:
        out = fn()
    except (ValueError, TypeError) as e:
        msg = str(e)
        assert any(names_argument(msg, n) for n in names), f"message does not name {names}: {msg!r}"
        return None
    for v in (out if isinstance(out, tuple) else (out,)):
        arr = np.asarray(v, dtype=np.float64)
        assert np.all(np.isfinite(arr)), out
    if finite_shape is not None:
        assert np.shape(out) == finite_shape
    return out


@FAST
@given(param, param, param)
def test_swimmer_construction(nu, k, ko):
    ok_or_named(lambda: Swimmer(nu, k, ko).nu, ["nu", "k", "ko"])


@FAST
@given(st.one_of(wrong, param), st.one_of(wrong, param))
def test_swimmer_wrong_types(nu, ko):
    ok_or_named(lambda: Swimmer(nu, 1.0, ko).nu, ["nu", "ko"])


SW = [Swimmer(2.0, 1.0, 0.6), Swimmer(1.0 + 1e-9, 1.0, 0.0), Swimmer(1e6, 1.0, 0.0), Swimmer(2.0, 1.0, 1e40),
      Swimmer(2.0, 1e-20, 0.0), Swimmer(1.0, 1.0, 0.6)]
swimmers = st.sampled_from(SW)


@FAST
@given(swimmers, arrays(5))
def test_configuration_functions(s, q):
    names = ["q", "nu", "k", "ko", "alpha", "bracket column"]
    ok_or_named(lambda: s.resistance(q), names)
    ok_or_named(lambda: s.control_fields(q), names)
    ok_or_named(lambda: s.drift(q), names)


@FAST
@given(swimmers, arrays(2), st.sampled_from([2, 3, 4, 5, -1, 2.5, "3"]))
# nu = 1 at the straight shape: [f1,f2] is exactly zero there, a value and not an underflow
# (found by a random draw; the error it raised is fixed).
@example(Swimmer(1.0, 1.0, 1.0), np.zeros(2), 3)
@example(Swimmer(1.0, 1.0, 1.0), np.zeros(2), 4)
# ko = 1e40: det L's gradient overflowed inside the jets and came back as NaN (now an error).
@example(Swimmer(2.0, 1.0, 1e40), np.array([0.84765625, 0.84765625]), 2)
def test_shape_functions(s, alpha, degree):
    names = ["alpha", "degree", "nu", "k", "ko", "bracket column", "outside the range"]
    ok_or_named(lambda: s.det_l(alpha), names)
    ok_or_named(lambda: s.det_l_gradient(alpha), names)
    ok_or_named(lambda: s.det_l_dd(alpha), names)
    ok_or_named(lambda: s.bracket_matrix(alpha, degree=degree), names)
    ok_or_named(lambda: s.singular_values(alpha, degree=degree), names)
    ok_or_named(lambda: structure.growth_vector(s, alpha).ranks, names)
    ok_or_named(lambda: cost.phi(s, alpha), names)


@SLOW
@given(swimmers, st.one_of(hnp.arrays(np.float64, st.integers(0, 40), elements=angle), wrong),
       st.one_of(hnp.arrays(np.float64, st.integers(0, 5), elements=st.floats(-4, 4)), wrong))
def test_det_l_grid(s, am, ap):
    ok_or_named(lambda: s.det_l_grid(am, ap), ["alpha_m1", "alpha_p1", "nu", "k", "ko"])


@SLOW
@given(st.sampled_from(SW[:3]), arrays(2), arrays(2), st.one_of(st.floats(-1, 1), wrong))
def test_sigma_point(s, a, b, tol):
    ok_or_named(lambda: s.sigma_point(a, b, tol), ["a", "b", "tol", "sign", "det L"])


@SLOW
@given(st.one_of(st.integers(-10, 40), st.floats(), wrong))
def test_trace_sigma_grid(grid):
    ok_or_named(lambda: len(Swimmer(2.0, 1.0, 0.6).trace_sigma(grid=grid)), ["grid"])


# Frequencies: ordinary ones and invalid ones; no tiny valid omega, whose enormous period is
# correct but slow to integrate.
omegas = st.one_of(st.floats(0.5, 20), st.sampled_from([0.0, -1.0, -0.0, np.nan, np.inf, -np.inf, 1e-320, 1e300]))
gait_args = st.tuples(omegas, st.one_of(st.floats(-1, 1), any_float))


@SLOW
@given(gait_args, st.one_of(st.floats(-5, 5), any_float), st.sampled_from(["dopri", "rk4", "euler"]),
       st.one_of(st.integers(-5, 300), wrong))
def test_simulation(g, t_end, method, steps):
    omega, eps = g

    def run():
        gait = Gait.reciprocal(eps, omega)
        return s.simulate(gait, t_end, method=method, steps=steps)[1][-1]

    s = Swimmer(2.0, 1.0, 0.6)
    ok_or_named(run, ["omega", "eps", "coeffs", "t_end", "method", "steps", "gait", "alpha"])


@SLOW
@given(omegas, st.one_of(st.floats(-0.5, 0.5), any_float))
# A huge amplitude whose cycle integrals overflowed to NaN, once returned silently.
@example(7.846000894682044, 2.377248309671827e222)
# omega = 1e300: a period of 6e-300, which no integrator resolves; the error now names omega.
@example(1e300, 0.02060530273798522)
def test_steady_cycle(omega, eps):
    def run():
        c = Swimmer(2.0, 1.0, 0.6).steady_cycle(Gait.reciprocal(eps, omega))
        return np.array([c.dx, c.dy, c.dtheta, c.area, c.work])

    ok_or_named(run, ["omega", "eps", "coeffs", "Newton", "steady", "gait", "alpha"])


@FAST
@given(st.one_of(st.integers(-5, 5), st.fractions(), st.text(max_size=4), any_float, wrong))
def test_exact_paths(ko):
    names = ["ko", "nu"]
    # Exact results are Fractions: checked as such (a float of a huge one would overflow).
    for fn in (lambda: oddswim.det_l_straight_exact(2, 1, ko), lambda: cost.phi_exact(2, 1, ko),
               lambda: structure.abnormal_basis(2, 1, ko, check_ko=()).v1[1]):
        try:
            assert isinstance(fn(), Fraction)
        except (ValueError, TypeError) as e:
            assert any(names_argument(str(e), n) for n in names), str(e)


@FAST
@given(st.one_of(hnp.arrays(np.float64, hnp.array_shapes(max_dims=3, max_side=4), elements=angle), wrong),
       st.one_of(st.none(), hnp.arrays(np.float64, (2, 2), elements=st.floats(-3, 3)), wrong))
def test_weak_drift(alpha, w):
    try:
        structure.weak_drift(alpha, w)
    except (ValueError, TypeError) as e:
        assert names_argument(str(e), "alpha") or names_argument(str(e), "W"), str(e)


@FAST
@given(st.one_of(st.floats(-3, 3), any_float), st.one_of(st.floats(0.1, 20), any_float),
       st.one_of(st.floats(0.1, 20), any_float))
def test_closed_forms(chi, a, omega):
    ok_or_named(lambda: cost.closed_form(chi, a, omega), ["a", "omega", "chi"])


@SLOW
@given(omegas, st.one_of(st.integers(-1, 4), wrong), st.one_of(st.integers(1, 4), wrong))
def test_small_amplitude(omega, harmonics, order):
    ok_or_named(lambda: cost.small_amplitude(Swimmer(2.0, 1.0, 0.6), omega, harmonics, order=order).Q["x"],
                ["omega", "harmonics", "order"])


def test_fractions_and_integers_are_accepted():
    assert Swimmer(Fraction(2), 1, 0).nu == 2.0
    with pytest.raises(ValueError, match="nu"):
        Swimmer(Fraction(10**400), 1, 0)


@SLOW
@given(st.sampled_from(SW[:3]), arrays(5), st.one_of(st.integers(-3, 70), wrong))
def test_quadrature_and_orbits(s, q, n):
    ok_or_named(lambda: s.resistance_quadrature(q, n), ["q", "n"])
    gait = Gait.reciprocal(0.3, 4.0)
    ok_or_named(lambda: s.steady_orbit(gait, n=n if not isinstance(n, int) else min(n, 64)), ["n"])
    ok_or_named(lambda: s.transient(gait, cycles=n if not isinstance(n, int) else min(n, 3)).one_time, ["cycles"])


@FAST
@given(st.one_of(st.floats(-10, 10), any_float), st.one_of(hnp.arrays(np.float64, hnp.array_shapes(max_dims=3, max_side=3),
                                                              elements=st.floats(-1, 1)), wrong))
def test_gait_fourier(omega, coeffs):
    try:
        g = Gait.fourier(omega, coeffs)
    except (ValueError, TypeError) as e:
        assert any(names_argument(str(e), n) for n in ("omega", "coeffs", "mean")), str(e)
        return
    assert np.all(np.isfinite(g.u(np.linspace(0, g.period, 5))))


@FAST
@given(swimmers, arrays(2))
def test_structure_and_curvature(s, alpha):
    names = ["alpha", "nu", "k", "ko", "bracket column", "outside the range"]
    ok_or_named(lambda: structure.annihilator(s, alpha), names)
    ok_or_named(lambda: structure.drift_brackets(s, alpha), names)
    ok_or_named(lambda: cost.reconstruction_curvature(s, alpha).total, names)


@FAST
@given(st.one_of(st.floats(0.5, 5), any_float), st.one_of(st.floats(-2, 2), any_float),
       st.one_of(hnp.arrays(np.float64, (2, 2), elements=st.floats(-5, 5)), wrong))
# A zero c0 has no area form; the error named omega, and now names c0.
@example(1.0, 0.0, np.zeros((2, 2)))
# An omega so large that Lambda underflows: the message names omega as the cause.
@example(2.7315484008013998e+162, 0.0, None)
def test_area_form(omega, chi, c0):
    ok_or_named(lambda: cost.area_form_radius(c0, 1.0, chi, omega), ["c0", "k", "chi", "omega"])
    ok_or_named(lambda: cost.closed_form_full(Swimmer(2.0, 1.0, 0.0), omega, [chi]), ["omega", "chis"])


@SLOW
@given(st.one_of(st.integers(-2, 5), st.fractions(), st.text(max_size=3), wrong), st.one_of(st.floats(-2, 2), any_float))
def test_exact_structure_and_scaling(ko, chi):
    ok_or_named(lambda: float(cost.curvature_exact(2, 1, ko).total[0]), ["ko"])
    ok_or_named(lambda: structure.metric_scaling(2.0, 1.0, chi, [0.3, 0.2]), ["chi", "ko", "alpha"])


@SLOW
@given(omegas, st.one_of(hnp.arrays(np.float64, st.sampled_from([3, 4, 8, 13]), elements=angle), wrong),
       st.sampled_from(["x", "speed", "theta", "area", "z"]), st.one_of(st.floats(-1, 1), any_float))
def test_optimal_inputs(omega, coeffs, objective, energy):
    from oddswim import optimal

    s = Swimmer(2.0, 1.0, 0.6)
    ok_or_named(lambda: optimal.cycle_gradient(s, omega, coeffs)["x"], ["omega", "coeffs", "alpha", "gait"])
    if not (np.isfinite(energy) and energy > 0) or objective == "z":  # only inputs that must be refused
        with pytest.raises(ValueError, match="objective|energy"):
            optimal.stroke(s, 4.0, 1, objective, energy, starts=1)


@FAST
@given(st.floats(0.3, 20.0), st.floats(0.2, 3.0), st.floats(-2.0, 2.0),
       hnp.arrays(np.float64, st.integers(1, 19), elements=st.floats(-3.2, 3.2)),
       hnp.arrays(np.float64, st.integers(1, 3), elements=st.floats(-3.2, 3.2)))
# nu = 1: det L vanishes identically, and both codes return rounding noise of either sign.
@example(1.0, 1.0, 0.0, np.array([0.0]), np.array([0.0]))
# nu = 1 next to the straight shape: the kernel gives 0.0 and the generic code 3.8e-24, both
# rounding around an exact 0, below a Hadamard bound of the computed (vanishing) columns.
@example(1.0, 1.0, 0.2, np.array([0.0]), np.array([4e-159]))
def test_det_l_grid_kernel_agrees_with_the_generic_code(nu, k, ko, am, ap):
    # The vectorised kernel against the generic code it replaces, on any parameters and grid
    # lengths (partial lane blocks included): round-off apart, the same numbers.
    s = Swimmer(nu, k, ko)
    try:
        ref = s.det_l_grid(am, ap, reference=True)
    except ValueError:  # outside f64's range for these parameters: the kernel must say so too
        with pytest.raises(ValueError):
            s.det_l_grid(am, ap)
        return
    fast = s.det_l_grid(am, ap)
    # Rounding in a determinant is relative to the product of its column norms (Hadamard's
    # bound), not to the determinant, which may cancel to nothing (nu = 1). A column that
    # itself cancels (at nu = 1, [f1,f2] -> 0 at the straight shape) still carries the rounding
    # of its natural size |f|^d, d its bracket degree, |f| the larger of f1 and f2: each column
    # counts with the larger of its norm and that size. A floor of a few ulps of that bound.
    def hadamard(a, b):
        cols = np.linalg.norm(s.bracket_matrix([a, b], 3), axis=0)
        return np.prod(np.maximum(cols, max(cols[0], cols[1]) ** np.array([1, 1, 2, 3, 3])))

    bound = max(hadamard(a, b) for a in am for b in ap)
    np.testing.assert_allclose(fast, ref, rtol=1e-10, atol=max(1e-13 * np.abs(ref).max(), 1e-14 * bound))
