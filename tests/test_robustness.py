"""Robustness: Ctrl-C, out-of-range parameters, integer arguments, and concurrent calls."""

import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import oddswim
from oddswim import Gait, Swimmer, cost

PY = sys.executable


def _default_sigint():
    # A process started in the background by a non-interactive shell inherits SIGINT ignored,
    # and Python then installs no KeyboardInterrupt handler: restore the default in the child,
    # so that the test measures the engine and not how the suite was started.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _interrupt(cmd, wait=1.5, **kw):
    """Start cmd, send SIGINT after `wait` s; return (returncode, seconds to exit, stderr)."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=_default_sigint, **kw)
    time.sleep(wait)
    assert p.poll() is None, "the command finished before the signal: make it longer"
    t = time.perf_counter()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    return p.returncode, time.perf_counter() - t, err


LONG = {
    "det_l_grid": "import numpy as np, oddswim; a = np.linspace(-3, 3, 4096); "
                  "oddswim.Swimmer(2, 1, 0.6).det_l_grid(a, a, progress=False)",
    "trace_sigma": "import oddswim; oddswim.Swimmer(2, 1, 0.6).trace_sigma(grid=8192)",
    "simulate": "import oddswim; g = oddswim.Gait.reciprocal(0.3, 4.0); "
                "oddswim.Swimmer(2, 1, 0.6).simulate(g, 1e5, progress=False)",
    "steady_cycle": "import oddswim; g = oddswim.Gait.reciprocal(0.3, 1e-4); "
                    "oddswim.Swimmer(2, 1, 0.6).steady_cycle(g, method='rk4', steps=10**8)",
    "small_amplitude": "import oddswim; from oddswim import cost; "
                       "cost.small_amplitude(oddswim.Swimmer(2, 1, 0.6), 4.0, order=3, method='rk4', steps=10**7)",
}


@pytest.mark.parametrize("name", sorted(LONG))
def test_ctrl_c_raises_keyboard_interrupt_promptly(name):
    code, seconds, err = _interrupt([PY, "-c", LONG[name]])
    assert "KeyboardInterrupt" in err, err[-500:]
    assert code != 0 and seconds < 1.0, (code, seconds)


def test_ctrl_c_stops_the_cli_with_status_130(tmp_path):
    exe = shutil.which("oddswim")
    if exe is None:
        pytest.skip("the oddswim command is not installed")
    code, seconds, err = _interrupt([exe, "detl", "--grid", "8192", "--out", str(tmp_path / "m.npy")], wait=2.0)
    assert code == 130 and seconds < 1.0, (code, seconds, err[-300:])
    assert not (tmp_path / "m.npy").exists()  # nothing partial written


@pytest.mark.parametrize("kw", [dict(ko=1e300), dict(nu=1e300), dict(nu=1e-300), dict(k=1e-200)])
def test_out_of_range_parameters_give_a_clear_error(kw):
    s = Swimmer(**kw)
    for call in (lambda: s.det_l([0.1, 0.2]), lambda: s.det_l_grid([0.1], [0.2]),
                 lambda: s.singular_values([0.1, 0.2], 4), lambda: s.bracket_matrix([0.1, 0.2], 3)):
        with pytest.raises(ValueError, match="outside the range of f64"):
            call()


def test_large_but_representable_parameters_follow_the_scaling_lemma():
    # (k^2 + ko^2)^5 scaling: ko = 1e30 still fits, and agrees with ko = 0 times the factor.
    a = [0.1, 0.2]
    big = Swimmer(2.0, 1.0, 1e30).det_l(a)
    assert big == pytest.approx(Swimmer(2.0, 1.0, 0.0).det_l(a) * (1 + 1e60) ** 5, rel=1e-12)


def test_nu_one_keeps_its_exact_zero():
    assert abs(Swimmer(1.0, 1.0, 0.6).det_l([0.3, 0.2])) < 1e-12


@pytest.mark.parametrize("call", [
    lambda s: s.trace_sigma(grid=-5), lambda s: s.trace_sigma(grid=float("inf")),
    lambda s: s.bracket_matrix([0, 0], degree=-1), lambda s: s.resistance_quadrature(np.zeros(5), n=-3),
    lambda s: s.steady_orbit(Gait.reciprocal(0.3, 4.0), n=-1),
    lambda s: s.transient(Gait.reciprocal(0.3, 4.0), cycles=-2),
    lambda s: s.simulate(Gait.reciprocal(0.3, 4.0), 1.0, method="rk4", steps=-1),
])
def test_negative_and_infinite_counts_are_value_errors(call):
    with pytest.raises(ValueError):
        call(Swimmer())


def test_wrong_types_name_the_argument():
    with pytest.raises(TypeError, match="nu"):
        Swimmer(nu="2")
    with pytest.raises(TypeError, match="grid"):
        Swimmer().trace_sigma(grid="64")
    assert issubclass(oddswim.ArgumentTypeError, ValueError)


def test_concurrent_calls_are_bit_identical_to_serial():
    shared = Swimmer(2.0, 1.0, 0.6)
    a = np.linspace(-np.pi, np.pi, 96, endpoint=False)
    gait = Gait.reciprocal(0.3, 4.0)
    jobs = {
        "grid": lambda s: s.det_l_grid(a, a),
        "sigma": lambda s: np.concatenate([c.points for c in s.trace_sigma(grid=64)]),
        "cycle": lambda s: np.array([getattr(s.steady_cycle(gait), f) for f in ("dx", "dy", "dtheta", "area", "work")]),
        "forms": lambda s: cost.small_amplitude(s, 4.0, harmonics=1).Q["x"],
    }
    serial = {k: f(shared) for k, f in jobs.items()}
    results, errors = {}, []

    def run(i):
        try:
            s = shared if i % 2 == 0 else Swimmer(2.0, 1.0, 0.6)
            name = list(jobs)[i % len(jobs)]
            results[i] = (name, jobs[name](s))
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 8
    for name, value in results.values():
        np.testing.assert_array_equal(value, serial[name])
