"""The certificate of bracket generation: the checker finds gaps and overlaps, at nu = 1 (where
det L vanishes identically) nothing is certified, and bad input is refused. The full nu = 2
certificate is written by the main job, and tests/test_reproduce.py checks it (one search, not
two, in CI). The enclosures themselves are tested against double-double values in
crates/oddswim-core/tests/certify.rs."""

import json
import subprocess
import sys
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
    assert not cert.certified and cert.certified_area == 0
    assert cert.undecided.size == cert.n_boxes == 64
    r = run("certify", "--nu", "1", "--start-level", "2", "--max-level", "3")
    assert r.returncode == 1 and "not certified" in r.stdout and "first undecided boxes" in r.stdout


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
    # nu = 2 over the quarter |alpha_p1| <= alpha_m1: about a quarter of the full search's 4690
    # boxes (docs/certificate.md), and the reference check must accept the file. Its claims
    # alone, read without the symmetry or with the reflection only, leave gaps.
    p = tmp_path / "quarter.json"
    c = certify.certify(2, symmetry="reflection-and-swap", out=str(p), progress=False)
    assert c.certified and c.certified_area == 1 and c.symmetry == "reflection-and-swap"
    assert 0.2 * 4690 < c.n_boxes < 0.3 * 4690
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


def test_the_slab_through_nu_star_certifies_at_degree_5(tmp_path):
    # Around nu* = 1.19845 Sigma meets (pi, 0) and (0, pi), where the degree-4 family has rank
    # 4: that slab cannot be certified at degree 4 (docs/certificate.md), and is at degree 5.
    # The file records the step, and the check accepts it.
    p = tmp_path / "gap.json"
    r = certify.certify_range("1227/1024", "1228/1024", halvings=0, symmetry="reflection-and-swap",
                              degree=5, out=str(p))
    assert r.certified and r.step == 5 and r.symmetry == "reflection-and-swap"
    doc = json.loads(p.read_text())
    assert doc["step"] == 5 and doc["slabs"][0]["step"] == 5
    assert len(doc["columns_legend"]) == 17 and doc["columns_legend"][16] == "[f2,[f2,[f2,[f1,f2]]]]"
    fives = [b for b in doc["slabs"][0]["boxes"] if max(b["columns"]) >= 9]
    assert 0 < len(fives) < 40
    back = certify.check_range(p, reference=False)
    assert back.certified and back.step == 5
