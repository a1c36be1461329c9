"""The synthesis over targets (oddswim.synthesis.target_synthesis): it weighs every start and
the continuation, its answer is never dearer than steer's default, and its winning controls,
re-simulated, land on their targets with the energy it reports."""

import numpy as np
import pytest

from oddswim import Swimmer, steer, synthesis

SW = Swimmer(2.0, 1.0, 0.6)
# The third is the second's mirror image under the reflection.
TARGETS = [[0.01, 0, 0, 0, 0], [0.012, 0.001, 0.002, 0, 0], [0.012, -0.001, -0.002, 0, 0]]


@pytest.fixture(scope="module")
def result():
    return synthesis.target_synthesis(SW, TARGETS, T=1.0, starts=2, nodes=12, progress=False)


def test_every_start_and_every_earlier_target_is_weighed(result):
    # Two loops at each target; the second and third also start from the solutions of the two
    # before them; the mirror pass may add one more.
    assert result.candidates.tolist()[:2] == [2, 3] and result.candidates[2] in (4, 5)
    assert result.winner[0] in steer.loop_start_names(2)
    assert result.winner[1] in steer.loop_start_names(2) + ["continued from target 0", "mirror of target 2"]


def test_never_dearer_than_the_default_which_is_recomputed_independently(result):
    d = steer.steer(SW, np.zeros(5), TARGETS[1], 1.0, nodes=12, check=False)
    assert result.default_cost[1] == d.cost
    # The default's two loops are among the starts weighed at every target.
    assert (result.cost <= result.default_cost).all()
    assert result.local.tolist() == (result.default_cost > result.cost + result.tol).tolist()
    assert result.summary().startswith("3 targets, ")


def test_mirror_images_cost_the_same(result):
    # (x, y, theta, alpha, u) -> (x, -y, -theta, -alpha, -u) maps solutions to solutions of equal
    # energy at any k_o (the reflection of docs/conventions.md), so the cheapest found for a target
    # and for its image agree to the solver's tolerance.
    assert result.cost[1] == pytest.approx(result.cost[2], rel=1e-7)


def test_the_winners_land_on_their_targets_with_the_reported_energy(result):
    for i, q in enumerate(TARGETS):
        u = result.controls[i]
        _, end = SW.simulate(u, 1.0, t_eval=[1.0])
        assert np.abs(end[-1] - q).max() <= 1e-8
        # The energy by dense trapezoidal quadrature of the piecewise-linear control.
        t = np.linspace(0.0, 1.0, 20001)
        assert result.cost[i] == pytest.approx(0.5 * np.trapezoid(np.sum(u.u(t) ** 2, axis=1), t), rel=1e-7)
        # A normal extremal through every node, with no conjugate point before T.
        assert result.refined[i] and result.conjugate_time[i] > 1.0


@pytest.mark.parametrize("kwargs, match", [
    (dict(targets=np.zeros((0, 5))), "targets"), (dict(targets=[[0, 0, 0, 0]]), "targets"),
    (dict(targets=[[np.nan, 0, 0, 0, 0]]), "targets"), (dict(T=0.0), "T"), (dict(T=np.inf), "T"),
    (dict(starts=0), "starts"), (dict(nodes=3), "nodes"), (dict(tol=-1.0), "tol"),
    (dict(continuation=-1), "continuation"), (dict(q_start=[0, 0, 0]), "q_start"),
])
def test_bad_input_is_a_value_error_naming_it(kwargs, match):
    args = dict(targets=TARGETS[:1], T=1.0, starts=1, nodes=6, progress=False) | kwargs
    with pytest.raises(ValueError, match=match):
        synthesis.target_synthesis(SW, **args)


def test_a_loop_start_is_steer_s_own():
    # steer's runs name their starts as loop_start_names does, and loop_start(T, i) is the
    # control it starts from: the same run from it as a guess costs exactly the same.
    a = steer.steer(SW, np.zeros(5), TARGETS[0], 1.0, nodes=6, starts=2, check=False)
    assert [r["start"] for r in a.runs] == steer.loop_start_names(2)
    costs = [steer.steer(SW, np.zeros(5), TARGETS[0], 1.0, nodes=6, guess=steer.loop_start(1.0, i), check=False).cost
             for i in range(2)]
    assert costs == [r["cost"] for r in a.runs]
    with pytest.raises(ValueError, match="T"):
        steer.loop_start(-1.0, 0)
    with pytest.raises(ValueError, match="i"):
        steer.loop_start(1.0, -1)
