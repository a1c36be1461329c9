"""The certificate of bracket generation: the checker finds gaps and overlaps, at nu = 1 (where
det L vanishes identically) nothing is certified, and bad input is refused. The full nu = 2
certificate is written by the main job, and tests/test_reproduce.py checks it (one search, not
two, in CI). The enclosures themselves are tested against double-double values in
crates/oddswim-core/tests/suite/certify.rs."""

import json
import re
import subprocess
import sys
import time
from fractions import Fraction

import numpy as np
import pytest

import oddswim
from oddswim import certify

CLI = [sys.executable, "-m", "oddswim._cli"]


def run(*args):
    return subprocess.run([*CLI, *args], capture_output=True, text=True)


def _level_one(signs, extra=()):
    """Claims on the four level-1 boxes (which no enclosure decides: they are far too big)."""
    boxes = [{"level": 1, "i": i, "j": j, "columns": [0, 1, 2, 3, 4], "sign": s, "enclosure": [0, 0]}
             for (i, j), s in zip([(0, 0), (1, 0), (0, 1), (1, 1)], signs)]
    return {"format": "oddswim-certificate/1", "nu": "2", "k": "1", "ko": "0", "boxes": boxes + list(extra)}


def test_the_checker_finds_gaps_and_overlaps(tmp_path):
    cases = {
        "full": (_level_one([1, 1, 1, 1]), Fraction(0), []),
        "gap": (_level_one([1, 1, 1]), Fraction(0), []),
        "overlap": (_level_one([1, 1, 1, 1], [{"level": 2, "i": 0, "j": 0, "columns": [0, 1, 2, 3, 4],
                                               "sign": 1, "enclosure": [0, 0]}]), Fraction(0), [(0, 4)]),
        "duplicate": (_level_one([1, 1, 1, 1], [{"level": 1, "i": 1, "j": 1, "columns": [0, 1, 2, 3, 4],
                                                 "sign": 1, "enclosure": [0, 0]}]), Fraction(0), [(3, 4)]),
    }
    for name, (doc, area, overlaps) in cases.items():
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps(doc))
        c = certify.check(p)
        assert not c.certified and c.certified_area == area, name
        assert [tuple(o) for o in c.overlaps] == overlaps, name
        assert c.failed == list(range(len(doc["boxes"]))), name
        r = run("certify", "--check", str(p))
        assert r.returncode == 1 and f"{len(overlaps)} overlapping" in r.stdout, name


def test_at_nu_one_nothing_is_certified():
    cert = certify.certify(1, start_level=2, max_level=3, progress=False)
    assert not cert.certified and cert.certified_area == 0 and cert.step == 0
    assert cert.undecided.size == cert.n_boxes == 16  # the start level, none evaluated
    assert "isotropic" in cert.stopped and "not certified: at nu = 1" in cert.summary()
    r = run("certify", "--nu", "1", "--start-level", "2", "--max-level", "3")
    assert r.returncode == 1 and "not certified" in r.stdout and "first undecided boxes" in r.stdout


def test_certify_at_nu_one_answers_at_once_with_the_reason():
    # The default search would split every box to level 12 (about 22 million boxes): at nu = 1
    # the answer is known before any box, and comes with the reason.
    t = time.perf_counter()
    r = run("certify", "--nu", "1", "--k", "1")
    assert time.perf_counter() - t < 10
    assert r.returncode == 1, r.stderr
    assert "not certified: at nu = 1 (isotropic drag)" in r.stdout and "vanish identically" in r.stdout
    # A range that holds nu = 1 is refused at once: halving its slabs could never help.
    r = run("certify", "--nu", "1/2", "--nu-max", "2")
    assert r.returncode == 2 and "nu = 1" in r.stderr
    with pytest.raises(ValueError, match="nu = 1"):
        certify.certify_range("1", "9/8")


def test_a_budget_of_boxes_stops_the_search():
    c = certify.certify(2, max_boxes=100, progress=False)
    assert not c.certified and c.stopped.startswith("the budget of") and c.n_boxes >= 100
    with pytest.raises(ValueError, match="max_boxes"):
        certify.certify(2, max_boxes=0, progress=False)
    r = run("certify", "--nu", "2", "--max-boxes", "50")
    assert r.returncode == 1 and "budget" in r.stdout


RANGE_DOC = {"format": "oddswim-certificate-range/1", "nu": "1", "nu_max": "1", "k": "1", "ko": "0", "slabs": []}


@pytest.mark.parametrize("change, match", [
    ({}, "empty or a point"),                                   # the false theorem once accepted
    ({"nu": "2", "nu_max": "3"}, "empty: it proves nothing"),   # no slab
    ({"nu": "2", "nu_max": "2", "slabs": [{"nu_lo": "2", "nu_hi": "2", "boxes": []}]}, "empty or a point"),
    ({"nu": "2", "nu_max": "3", "slabs": [{"nu_lo": "2", "nu_hi": "3", "boxes": []}]}, "empty: it proves nothing"),
    ({"nu": "2", "nu_max": "3", "slabs": [{"nu_lo": "2", "nu_hi": "3"}]}, "no \"boxes\" list"),
    ({"nu_max": None}, "nu_max"),
])
def test_a_checker_proves_nothing_by_default(tmp_path, change, match):
    doc = {**RANGE_DOC, **change}
    doc = {k: v for k, v in doc.items() if v is not None}
    p = tmp_path / "range.json"
    p.write_text(json.dumps(doc))
    r = run("certify", "--check", str(p))
    assert r.returncode == 2 and "bracket-generating" not in r.stdout, r.stdout
    assert match in r.stderr, r.stderr
    with pytest.raises(ValueError, match=re.escape(match)):
        certify.check_range(p)


def test_an_empty_single_certificate_is_refused(tmp_path):
    p = tmp_path / "empty.json"
    p.write_text(json.dumps({"format": "oddswim-certificate/1", "nu": "2", "k": "1", "ko": "0", "boxes": []}))
    r = run("certify", "--check", str(p))
    assert r.returncode == 2 and "empty: it proves nothing" in r.stderr
    with pytest.raises(ValueError, match="proves nothing"):
        certify.check(p)
    p.write_text(json.dumps({"format": "oddswim-certificate/1", "nu": "2", "k": "1", "ko": "0"}))
    with pytest.raises(ValueError, match="boxes"):
        certify.check(p)


def test_the_check_message_states_the_step_and_the_symmetry(tmp_path):
    p = tmp_path / "c.json"
    c = certify.certify(3, symmetry="reflection-and-swap", out=str(p), progress=False)
    assert c.certified
    r = run("certify", "--check", str(p), "--arithmetic", "fast")
    assert r.returncode == 0
    assert "(symmetry reflection-and-swap)" in r.stdout and "step <= 4" in r.stdout


def test_python_api_and_the_swimmer_method_agree():
    # A coarse search (64 boxes, none split): both entry points must give the same verdicts.
    a = certify.certify("2", "1", start_level=3, max_level=3, progress=False)
    b = oddswim.Swimmer(2.0, 1.0, 0.0).certify(start_level=3, max_level=3, progress=False)
    for f in ("level", "i", "j", "columns", "sign"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    assert a.nu == Fraction(2) and a.n_boxes == b.n_boxes
    assert a.bounds().shape == (a.n_boxes, 2, 2)
    inside = a.bounds()
    assert (inside >= -np.pi - 1e-12).all() and (inside <= np.pi + 1e-12).all()
    assert "nu = 2" in a.summary()


@pytest.mark.parametrize("kwargs, match", [
    (dict(nu=1.5), "nu"),
    (dict(nu="-1"), "nu"),
    (dict(nu="2", k="0"), "k"),
    (dict(nu="2", max_level=2, start_level=3), "max_level"),
    (dict(nu="2", max_level=31), "max_level"),
    (dict(nu="2", minors=-1), "minors"),
    (dict(nu="2", degree=6), "degree"),
    (dict(nu="2", degree=3), "degree"),
])
def test_bad_input_is_a_value_error(kwargs, match):
    with pytest.raises(ValueError, match=match):
        certify.certify(**kwargs, progress=False)


def test_bad_files_and_cli_input(tmp_path):
    p = tmp_path / "x.json"
    p.write_text('{"format": "something else"}')
    with pytest.raises(ValueError, match="not an oddswim certificate"):
        certify.check(p)
    r = run("certify", "--check", str(p))
    assert r.returncode == 2 and "not an oddswim certificate" in r.stderr
    r = run("certify", "--nu", "abc")
    assert r.returncode == 2 and "nu" in r.stderr
    r = run("certify", "--check", str(tmp_path / "missing.json"))
    assert r.returncode == 2 and "cannot read" in r.stderr
    r = run("certify", "--check", str(p), "--arithmetic", "exact")
    assert r.returncode == 2 and "--arithmetic must be reference or fast" in r.stderr
    r = run("certify", "--nu", "2", "--arithmetic", "fast")  # only with --check
    assert r.returncode == 2 and "--check" in r.stderr


def test_a_symmetric_certificate_covers_the_torus_through_its_images(tmp_path):
    # nu = 2 over the quarter |alpha_p1| <= alpha_m1: its boxes fill a quarter of the torus and
    # a little more (the cells on the quarter's edges come in whole), and the reference check
    # must accept the file. Its claims alone, read without the symmetry or with the reflection
    # only, leave gaps.
    p = tmp_path / "quarter.json"
    c = certify.certify(2, symmetry="reflection-and-swap", out=str(p), progress=False)
    assert c.certified and c.certified_area == 1 and c.symmetry == "reflection-and-swap"
    sides = np.diff(c.bounds(), axis=2)[:, :, 0]
    assert 0.25 <= float(np.prod(sides, axis=1).sum()) / (2 * np.pi) ** 2 < 0.3
    centres = c.bounds().mean(axis=2)
    assert (np.abs(centres[:, 1]) <= centres[:, 0] + 2 * np.pi / 2.0 ** c.level).all()
    assert c.images().shape == (3 * c.n_boxes, 3)
    back = certify.check(p)
    assert back.certified and back.symmetry == "reflection-and-swap" and not back.failed
    doc = json.loads(p.read_text())
    for name, symmetry in (("none", None), ("half", "reflection")):
        bad = dict(doc)
        if symmetry is None:
            del bad["symmetry"]
        else:
            bad["symmetry"] = symmetry
        q = tmp_path / f"{name}.json"
        q.write_text(json.dumps(bad))
        r = run("certify", "--check", str(q), "--arithmetic", "fast")
        assert r.returncode == 1 and "0 fail to re-verify" in r.stdout, name
        assert "re-verified area 1 of" not in r.stdout, name


def test_a_bad_symmetry_is_refused():
    with pytest.raises(ValueError, match="swap"):
        certify.certify(2, symmetry="swap", progress=False)
    with pytest.raises(ValueError, match="mirror"):
        certify.certify_range(2, 3, symmetry="mirror")
    r = run("certify", "--nu", "2", "--symmetry", "swap")
    assert r.returncode == 2 and "symmetry" in r.stderr and "swap" in r.stderr


@pytest.fixture(scope="module")
def sigma_at_2():
    return certify.sigma_structure(2)


def test_sigma_at_nu_2_is_three_smooth_curves_with_growth_2_3_4_5(sigma_at_2):
    s = sigma_at_2
    assert s.certified and s.smooth and s.growth == (2, 3, 4, 5) and s.failure is None
    # The independent method: Sigma traced in f64 from a 256 x 256 det L map, joined into curves.
    traced = oddswim.Swimmer(nu=2.0).trace_sigma(grid=256)
    assert s.components == len(traced) == 3
    assert sorted(s.windings) == [(0, 0)] * 3  # each curve bounds a disc of the torus
    assert 0 < s.sigma_boxes < s.boxes and s.arcs > 0
    # Every traced point lies in a box the proof leaves to Sigma (or in its image); the straight
    # shape, where det L > 0, in none.
    points = np.concatenate([np.asarray(c.points) for c in traced])
    assert s.may_meet(points).all() and not s.may_meet([[0.0, 0.0]])[0]
    assert len(s.sigma_cells) == s.sigma_boxes


def test_sigma_structure_does_not_depend_on_ko(sigma_at_2):
    # K-scaling lemma: the fields change by a constant invertible combination, so det L by a
    # constant factor: the same Sigma, the same structure.
    s = certify.sigma_structure(2, 1, "3/5")
    assert (s.certified, s.components, s.growth) == (True, sigma_at_2.components, (2, 3, 4, 5))


@pytest.mark.parametrize("kwargs, match", [
    (dict(nu=2.5), "nu"), (dict(nu=0), "nu"), (dict(nu=2, start_level=2), "start_level"),
    (dict(nu=2, start_level=6, max_level=5), "max_level"), (dict(nu=2, reference=1), "reference")])
def test_sigma_structure_refuses_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        certify.sigma_structure(**kwargs)
