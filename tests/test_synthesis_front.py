"""The full model's wave front (oddswim.synthesis.full_front): it tends to the nilpotent model's
front, integrated independently by scipy, at the rate the scaling predicts; its energy tends to
eps tau / 2; the reflection maps it to itself."""

import numpy as np
import pytest

from oddswim import synthesis
from oddswim.synthesis.full import WEIGHTS

P = synthesis.unit_speed_covectors(8, seed=3)
EPS = (1e-3, 5e-4)
TAU = 2.0


@pytest.fixture(scope="module")
def fronts():
    return {ko: [synthesis.full_front(2, 1, ko, eps=e, tau=TAU, covectors=P) for e in EPS] for ko in ("0", "3/5", "1")}


def _relative(f):
    return f.deviation() / np.abs(f.nilpotent).max()


@pytest.mark.parametrize("ko, rate, below", [("0", 2, 2e-4), ("3/5", 1, 1.5e-2), ("1", 1, 1.5e-2)])
def test_the_front_tends_to_the_nilpotent_front(fronts, ko, rate, below):
    # The scaling's prediction: the fields' corrections are even in eps (the reflection acts on
    # the adapted coordinates as the dilation by -1), the drift's first-order effect goes with
    # chi. Halving eps divides the gap by 2^rate: 4 at chi = 0, 2 with odd elasticity.
    coarse, fine = (_relative(f) for f in fronts[ko])
    assert fine < below
    assert coarse / fine == pytest.approx(2.0 ** rate, rel=0.08)


@pytest.mark.parametrize("ko", ["0", "3/5", "1"])
def test_the_energy_tends_to_eps_tau_over_two(fronts, ko):
    # Unit speed in the limit: J = eps tau / 2, with a correction of first order in eps.
    gaps = [np.abs(f.cost / (f.eps * TAU / 2) - 1).max() for f in fronts[ko]]
    assert gaps[1] < 2e-2
    assert gaps[0] / gaps[1] == pytest.approx(2.0, rel=0.1)


def test_the_reflection_maps_the_front_to_itself():
    # (x, y, theta, alpha) -> (x, -y, -theta, -alpha) is the dilation by -1 in the adapted
    # coordinates, for covectors as for points: the covector (-1)^w P ends at (-1)^w Y.
    sign = (-1.0) ** WEIGHTS
    a = synthesis.full_front(2, 1, "3/5", eps=4e-3, tau=TAU, covectors=P[:3])
    b = synthesis.full_front(2, 1, "3/5", eps=4e-3, tau=TAU, covectors=P[:3] * sign)
    assert np.abs(b.scaled - a.scaled * sign).max() <= 1e-9 * np.abs(a.scaled).max()
    assert b.cost == pytest.approx(a.cost, rel=1e-10)
    assert np.abs(b.nilpotent - a.nilpotent * sign).max() <= 1e-9 * np.abs(a.nilpotent).max()


@pytest.mark.parametrize("kwargs, match", [
    (dict(eps=0.0), "eps"), (dict(eps=np.nan), "eps"), (dict(tau=-1.0), "tau"), (dict(steps=3), "steps"),
    (dict(steps=0), "steps"), (dict(covectors=[[1.0, 1.0, 0, 0, 0]]), "unit speed"),
    (dict(covectors=np.zeros((0, 5))), "covectors"), (dict(n=0), "n"), (dict(nu=1), "nu"),
])
def test_bad_input_is_a_value_error_naming_it(kwargs, match):
    args = dict(nu=2, k=1, ko=0, eps=1e-3, tau=1.0, n=2) | kwargs
    with pytest.raises(ValueError, match=match):
        synthesis.full_front(**args)
