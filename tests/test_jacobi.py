"""The first conjugate time along a normal extremal given at nodes (oddswim.jacobi), and steering's
second-order check: against central differences of the plain extremal (an independent method:
no variational equation, no renormalisation), and under the model's exact symmetries."""

import math

import numpy as np
import pytest

from oddswim import Swimmer
from oddswim.jacobi import conjugate_time
from oddswim.steer import manoeuvres, steer

from _extremal_fd import fd_determinant

SW = Swimmer(2.0, 1.0, 0.0)
REST = np.zeros(5)
TARGET = [0.01, 0, 0, 0, 0]
# The extremals studied here are those of one start (a loop of sense +1), not the cheapest of
# steer's default two: these tests are about the second-order check, not the choice of start.


@pytest.fixture(scope="module")
def coarse():
    # Six nodes: the refined extremal is not the minimum (see the docstring's example).
    return steer(SW, REST, TARGET, 1.0, nodes=6, starts=1)


@pytest.fixture(scope="module")
def fine():
    return steer(SW, REST, TARGET, 1.0, nodes=40, starts=1)


def nodes(r):
    return r.times, r.pmp["refined_states"], r.pmp["refined_costate"]


def test_a_conjugate_point_before_t_is_where_central_differences_change_sign(coarse, fine):
    assert coarse.pmp["refined"] and fine.pmp["refined"]
    t_c = coarse.pmp["conjugate_time"]
    assert 0.05 < t_c < 1.0
    p0 = coarse.pmp["refined_costate"][0]
    before, after = fd_determinant(SW, p0, t_c * 0.99), fd_determinant(SW, p0, t_c * 1.01)
    assert before * after < 0, (before, after)
    # The extremal without one: the differences keep their sign over [0.3, T] (before, their
    # values are below the differences' rounding) ...
    assert math.isinf(fine.pmp["conjugate_time"])
    dets = [fd_determinant(SW, fine.pmp["refined_costate"][0], t) for t in np.linspace(0.3, 1.0, 8)]
    assert all(d > 0 for d in dets) or all(d < 0 for d in dets), dets
    # ... and it is the cheaper of the two.
    assert fine.cost < coarse.cost


def test_the_zero_is_refined_to_the_accuracy_of_the_flow(coarse):
    t, q, p = nodes(coarse)
    values = [conjugate_time(SW, t, q, p, substeps=m).time for m in (2, 4, 8)]
    assert max(values) - min(values) < 1e-9, values
    # A later t_min than the zero: none is sought before it, and the extremal has no other.
    assert math.isinf(conjugate_time(SW, t, q, p, t_min=0.97).time)


def test_the_reflection_and_the_front_back_mirror_keep_the_time():
    # (x, y, theta, alpha) -> (x, -y, -theta, -alpha) is a symmetry for any k_o, and acts on
    # the costate in the same way; the front-back mirror C = (x, y, theta, a1, a2) ->
    # (-x, -y, theta, a2, a1) sends k_o to -k_o.
    sw = Swimmer(2.0, 1.0, 0.6)
    r = steer(sw, REST, [0.01, 0.003, 0.02, 0, 0], 1.0, nodes=6, starts=1)
    assert r.pmp["refined"]
    t, q, p = nodes(r)
    t_c = conjugate_time(sw, t, q, p, t_min=0.02).time
    reflect = np.diag([1.0, -1, -1, -1, -1])
    assert conjugate_time(sw, t, q @ reflect, p @ reflect, t_min=0.02).time == pytest.approx(t_c, rel=1e-9, abs=0)
    mirror = np.array([[-1.0, 0, 0, 0, 0], [0, -1, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, 1], [0, 0, 0, 1, 0]])
    assert conjugate_time(Swimmer(2.0, 1.0, -0.6), t, q @ mirror.T, p @ mirror.T,
                          t_min=0.02).time == pytest.approx(t_c, rel=1e-9, abs=0)


def test_the_k_scaling_lemma(coarse):
    # Under K -> lam K the extremal of covector p0 at time t is that of K with lam p0 at lam t:
    # the nodes (t / lam, q, p / lam) lie on an extremal of lam K, conjugate at t_c / lam.
    t, q, p = nodes(coarse)
    t_c = coarse.pmp["conjugate_time"]
    lam = 2.5
    scaled = conjugate_time(Swimmer(2.0, lam, 0.0), t / lam, q, p / lam).time
    assert scaled == pytest.approx(t_c / lam, rel=1e-9)


#: Steering solutions whose refined extremal passes a conjugate point before T, found by the
#: survey below and each confirmed by central differences: (chi, manoeuvre, T, nodes).
CONJUGATE_BEFORE_T = set()


def test_refined_steering_solutions_have_no_conjugate_point_before_t_or_are_named():
    found, checked = set(), 0
    for chi in (0.0, 0.6):
        sw = Swimmer(2.0, 1.0, chi)
        for name, qt in manoeuvres(sw).items():
            if name == "sigma":
                continue
            r = steer(sw, REST, qt, 1.0, nodes=10, starts=1)
            if not r.pmp["refined"]:
                continue
            checked += 1
            t_c = r.pmp["conjugate_time"]
            if t_c <= 1.0:
                found.add((chi, name, 1.0, 10))
                p0 = r.pmp["refined_costate"][0]
                assert fd_determinant(sw, p0, 0.99 * t_c) * fd_determinant(sw, p0, 1.01 * t_c) < 0, (chi, name)
    assert checked >= 4 and found == CONJUGATE_BEFORE_T, (checked, found)


@pytest.mark.parametrize("change, match", [
    ({"times": np.linspace(0, 1, 5)}, "shape"),
    ({"times": np.r_[0, 0.1, 0.3, 0.35, 0.4, 1.0]}, "equally spaced"),
    ({"W": [[1, 0], [0, -1]]}, "positive definite"),
    ({"t_min": 2.0}, "t_min"),
    ({"substeps": 0}, "substeps"),
])
def test_bad_input_is_a_clear_error(coarse, change, match):
    t, q, p = nodes(coarse)
    kw = {"times": t, "states": q, "costates": p}
    kw.update(change)
    with pytest.raises(ValueError, match=match):
        conjugate_time(SW, **kw)


def test_nodes_off_an_extremal_are_refused(coarse):
    # The direct method's costate is the extremal's only up to the discretisation.
    with pytest.raises(ValueError, match="not on one extremal"):
        conjugate_time(SW, coarse.times, coarse.states, coarse.costate)
    with pytest.raises(ValueError, match="finite"):
        conjugate_time(SW, coarse.times, coarse.states * np.nan, coarse.costate)
    with pytest.raises(TypeError, match="Swimmer"):
        conjugate_time("swimmer", *nodes(coarse))
