"""Range certificates on dask.distributed: the file of a run on a LocalCluster is the file of the
core's one-process search, bit for bit but for its timing; a stopped run resumes from its file to
the same result; Ctrl-C stops a distributed run cleanly; bad arguments are refused.

The reference is the core's own loop over the whole range in one call (its slabs in one
process, as the standalone CLI runs it), which the engine does not use: it cuts the range, has
the core search each cut as a separate task, and joins the parts. (The Rust suite checks that a
range joined from parts is the text the core writes for the whole range.)"""

import json
import re
import signal
import subprocess
import sys
import time
from fractions import Fraction

import pytest

import distributed  # noqa: F401  (a runtime dependency: missing, the suite must fail, not skip)

from oddswim import _core, certify

CLI = [sys.executable, "-m", "oddswim._cli"]
# Boxes of level 4 decide nothing, so every slab fails and is halved once: each part holds
# several slabs, and most boxes carry a finite enclosure of det L, floats that must survive the
# trip through the parts. Near nu = 4 the initial slabs are 1/8 wide: three of them here. (A
# certified slab takes 30 s at levels 5-10: the Rust suite has that case.)
RANGE = ("4", "35/8")
LEVELS = dict(start_level=4, max_level=4, minors=2, halvings=1, symmetry="reflection-and-swap")


def _reference(path) -> str:
    # The core's own loop over the whole range, in one call, written as a single part.
    o = LEVELS
    whole = _core.certify_cut(*RANGE, "1", "0", o["start_level"], o["max_level"], o["minors"],
                              o["halvings"], o["symmetry"], 4)
    _core.write_range([whole], *RANGE, RANGE[1], "1", "0", o["symmetry"], 0.0, str(path))
    return path.read_text()


def _untimed(text: str) -> str:
    # A run's "seconds" is the one field that depends on how it ran.
    return re.sub(r'"seconds":[^,}]+', '"seconds":null', text)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return _reference(tmp_path_factory.mktemp("ref") / "serial.json")


def test_the_reference_range_halves_its_slabs_and_carries_enclosures(reference):
    d = json.loads(reference)
    assert len(d["slabs"]) == 2 * len(_core.range_cuts(*RANGE)), "every slab should be halved"
    ends = {x for s in d["slabs"] for b in s["boxes"] for x in b["enclosure"] if x is not None}
    assert len(ends) > 300 and all(isinstance(x, float) for x in ends)


def test_dask_and_in_process_runs_write_the_core_s_file_bit_for_bit(tmp_path, reference):
    for workers in (2, 0):
        out = tmp_path / f"w{workers}.json"
        r = certify.certify_range(*RANGE, **LEVELS, workers=workers, progress=False, out=out)
        assert _untimed(out.read_text()) == _untimed(reference), workers
        d = json.loads(reference)
        assert r.certified is d["certified"] and r.step == d["step"]
        assert [(str(a), str(b)) for a, b, *_ in r.slabs] == [(s["nu_lo"], s["nu_hi"]) for s in d["slabs"]]


def _partial(reference: str, cuts_done: int) -> str:
    """The file a run stopped after its first cuts would have left."""
    d = json.loads(reference)
    end = _core.range_cuts(*RANGE)[cuts_done - 1][1]
    d["slabs"] = [s for s in d["slabs"] if Fraction(s["nu_hi"]) <= Fraction(end)]
    d["nu_max"], d["complete"] = end, False
    return json.dumps(d)


def test_a_stopped_run_resumes_from_its_file_to_the_same_certificate(tmp_path, reference):
    out = tmp_path / "r.json"
    out.write_text(_partial(reference, 2))
    certify.certify_range(*RANGE, **LEVELS, workers=2, progress=False, out=out, resume=True)
    assert _untimed(out.read_text()) == _untimed(reference)
    # In process, from a file one cut further on.
    out.write_text(_partial(reference, 1))
    certify.certify_range(*RANGE, **LEVELS, workers=0, progress=False, out=out, resume=True)
    assert _untimed(out.read_text()) == _untimed(reference)


@pytest.mark.parametrize("change, match", [
    (lambda d: d.update(k="2"), "its k is 2"),
    (lambda d: d.update(requested_nu_max="5"), "its requested_nu_max is 5"),
    (lambda d: d.update(symmetry="reflection"), "its symmetry is reflection,"),
    (lambda d: d.update(nu_max="65/16"), "not the end of one of this range's slabs"),
    (lambda d: d.update(slabs=[]), "no slab to resume from"),
])
def test_resume_refuses_a_file_of_another_run(tmp_path, reference, change, match):
    d = json.loads(_partial(reference, 2))
    change(d)
    out = tmp_path / "r.json"
    out.write_text(json.dumps(d))
    with pytest.raises(ValueError, match=match):
        certify.certify_range(*RANGE, **LEVELS, workers=0, progress=False, out=out, resume=True)


@pytest.mark.parametrize("kw, match", [
    (dict(workers=-1), "workers must be an integer"),
    (dict(workers=2, scheduler="tcp://127.0.0.1:8786"), "not both"),
    (dict(scheduler=""), "scheduler must be an address"),
    (dict(resume=True), "resume=True needs out"),
    (dict(resume=1, out="x.json"), "resume must be True or False"),
])
def test_bad_engine_arguments_are_refused_before_any_work(kw, match):
    with pytest.raises(ValueError, match=match):
        certify.certify_range(*RANGE, **LEVELS, progress=False, **kw)


def test_an_unreachable_scheduler_is_a_clear_error():
    # Port 9 (discard) has no dask scheduler: the error names the address, after dask's own
    # connect timeout, set short here.
    import dask

    with dask.config.set({"distributed.comm.timeouts.connect": "2s"}), \
            pytest.raises(ValueError, match="cannot reach a dask scheduler at 'tcp://127.0.0.1:9'"):
        certify.certify_range(*RANGE, **LEVELS, scheduler="tcp://127.0.0.1:9", progress=False)


def _default_sigint():
    # A process started in the background inherits SIGINT ignored: restore the default, so that
    # the test does not depend on how the suite was started.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_stops_a_distributed_run_which_then_resumes(tmp_path, reference):
    out = tmp_path / "cli.json"
    levels = ["--start-level", "4", "--max-level", "4", "--minors", "2", "--halvings", "1",
              "--symmetry", "reflection-and-swap", "--workers", "2", "--out", str(out)]
    # [4, 6] is 16 initial slabs of about 3 s each: still going when its first are in the file.
    p = subprocess.Popen([*CLI, "certify", "--nu", "4", "--nu-max", "6", *levels],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=_default_sigint)
    deadline = time.monotonic() + 120
    while not out.exists() and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.1)
    assert p.poll() is None and out.exists(), "the run ended, or wrote nothing, before the signal"
    t = time.monotonic()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130 and "interrupted" in err and "--resume" in err, err[-800:]
    assert time.monotonic() - t < 30
    d = json.loads(out.read_text())
    assert d["complete"] is False and 4 < Fraction(d["nu_max"]) < 6
    # The partial file is a certificate of the part done: the checker takes it as it is.
    assert certify.check_range(out, reference=False).nu_max == Fraction(d["nu_max"])
    # A run resumed from a file of the reference's first slab ends with the reference's file.
    out.write_text(_partial(reference, 1))
    r = subprocess.run([*CLI, "certify", "--nu", RANGE[0], "--nu-max", RANGE[1], *levels,
                        "--resume"], capture_output=True, text=True)
    assert r.returncode == 1 and "slabs not certified" in r.stdout, r.stderr[-800:]
    assert _untimed(out.read_text()) == _untimed(reference)
    assert "initial slabs done" in r.stderr and "2/2" in r.stderr


def test_the_standalone_binary_refuses_the_dask_options():
    code = _core.cli_main(["oddswim", "certify", "--nu", "2", "--nu-max", "3", "--workers", "2"])
    assert code == 2
