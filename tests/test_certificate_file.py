"""The committed certificates of bracket generation for every nu in [1.1, 10]
(python/oddswim/certificates/range-1.1-10.json.xz) and in (1, 1.1] (python/oddswim/certificates/range-1-1.1.json.xz, in the
scaled centroid frame), written by ``oddswim certify --nu-max``; docs/certificate.md says how they
were made.

The checker in the Rust crates re-encloses every box; that takes tens of minutes for this file,
so it is not run here. Instead:
- the covering is re-checked by a second implementation, in Python with exact fractions: the
  slabs tile [1.1, 10], and in each slab the decided boxes with their images under the file's
  symmetry cover the torus exactly;
- a random sample of the claims is re-enclosed in the reference arithmetic (interval
  coefficients), so the claims do not rest on the search's fast arithmetic alone.
"""

import json
import lzma
import random
from fractions import Fraction
from pathlib import Path

import pytest

from oddswim import certify

FILE = Path(certify.__file__).resolve().parent / "certificates" / "range-1.1-10.json.xz"
NEAR_ONE = FILE.with_name("range-1-1.1.json.xz")


@pytest.fixture(scope="module")
def doc():
    return json.loads(lzma.decompress(FILE.read_bytes()))


def _images(level, i, j, symmetry):
    last = 2**level - 1
    out = [(level, i, j)]
    if symmetry in ("reflection", "reflection-and-swap"):
        out.append((level, last - i, last - j))
    if symmetry == "reflection-and-swap":
        out += [(level, j, i), (level, last - j, last - i)]
    return out


def _union_area(cells):
    """The area of a union of dyadic cells of the torus, as a fraction of it."""
    cells = set(cells)
    area = Fraction(0)
    for level, i, j in cells:
        inside = any((level - d, i >> d, j >> d) in cells for d in range(1, level + 1))
        if not inside:
            area += Fraction(1, 4**level)
    return area


def test_the_union_area_by_hand():
    # Two level-1 quarters, one with a child of itself inside (counted once): 1/2.
    assert _union_area([(1, 0, 0), (2, 1, 1), (1, 1, 1)]) == Fraction(1, 2)
    # The half alpha_m1 >= 0 at level 1 and its mirror images: the torus.
    assert _union_area(c for j in (0, 1) for c in _images(1, 1, j, "reflection")) == 1


def _steps_of_a_tiling(doc, lo, hi):
    """Each slab's step, after checking with exact fractions that the slabs tile [lo, hi] and
    that each slab's boxes, all decided, cover the torus with their images."""
    assert doc["format"] == "oddswim-certificate-range/1"
    assert (Fraction(doc["nu"]), Fraction(doc["nu_max"])) == (lo, hi)
    at = lo
    steps = []
    for s in doc["slabs"]:
        a, b = Fraction(s["nu_lo"]), Fraction(s["nu_hi"])
        assert a == at and b > a
        at = b
        decided = [b for b in s["boxes"] if b["sign"] in (1, -1)]
        assert len(decided) == len(s["boxes"])
        cells = [c for b in decided for c in _images(b["level"], b["i"], b["j"], doc["symmetry"])]
        assert _union_area(cells) == 1, (a, b)
        steps.append(max(5 if max(b["columns"]) >= 9 else 4 if max(b["columns"]) >= 5 else 3
                         for b in decided))
    assert at == hi
    return steps


@pytest.fixture(scope="module")
def steps(doc):
    """The step of each slab of [1.1, 10], checked once for the tests here (about 8 s)."""
    return _steps_of_a_tiling(doc, Fraction(11, 10), Fraction(10))


def test_the_slabs_tile_the_range_and_cover_the_torus(doc, steps):
    assert "frame" not in doc  # the body frame
    # Degree 5 only on the slab that holds nu* = 1.198446973422.
    five = [s for s, d in zip(doc["slabs"], steps) if d == 5]
    assert len(five) == 1
    assert Fraction(five[0]["nu_lo"]) < Fraction("1.198446973422") < Fraction(five[0]["nu_hi"])


def test_a_sample_of_the_claims_holds_in_the_reference_arithmetic(doc, tmp_path):
    rng = random.Random(20261216)
    slabs = rng.sample(doc["slabs"], 6)
    slabs += [s for s in doc["slabs"] if any(max(b["columns"]) >= 9 for b in s["boxes"])][:1]
    sample = {k: v for k, v in doc.items() if k != "slabs"}
    sample["slabs"] = [dict(s, boxes=rng.sample(s["boxes"], 12)) for s in slabs]
    # A slab is also required to contain boxes with degree-5 claims, if it has any.
    sample["slabs"][-1]["boxes"] += [b for b in slabs[-1]["boxes"] if max(b["columns"]) >= 9][:4]
    sample["slabs"].sort(key=lambda s: Fraction(s["nu_lo"]))
    # The sample covers little of the torus and does not tile the range: each slab is
    # uncertified, but every one of its claims must hold.
    sample["nu"], sample["nu_max"] = sample["slabs"][0]["nu_lo"], sample["slabs"][-1]["nu_hi"]
    p = tmp_path / "sample.json"
    p.write_text(json.dumps(sample))
    r = certify.check_range(p, reference=True)
    assert len(r.slabs) == 7
    for lo, hi, ok, n, undecided in r.slabs:
        assert n >= 12 and undecided == 0 and not ok, (lo, hi)


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory, doc):
    path = tmp_path_factory.mktemp("range") / "range-1.1-10.json"
    path.write_bytes(lzma.decompress(FILE.read_bytes()))
    return path


def test_a_sample_check_of_the_committed_file_finds_no_fault_and_is_no_proof(unpacked, doc):
    r = certify.check_range(unpacked, sample=0.001, seed=1)
    n = sum(len(s["boxes"]) for s in doc["slabs"])
    assert r.claims == n and 0.0007 * n < r.enclosed < 0.0013 * n
    assert r.sample_holds is True and r.certified is False  # a sample is not the proof
    assert r.nu_max == 10 and len(r.slabs) == 101


def test_a_sample_check_finds_a_wrong_sign_and_a_gap(unpacked, tmp_path):
    d = json.loads(unpacked.read_text())
    # Every claim of the first slab with its sign flipped: the sample meets some of them.
    for b in d["slabs"][0]["boxes"]:
        b["sign"] = -b["sign"]
    # One box removed leaves a hole in slab 50's covering, which is checked in full even
    # though the sample re-encloses almost none of its boxes.
    d["slabs"][50]["boxes"].pop(17)
    p = tmp_path / "tampered.json"
    p.write_text(json.dumps(d))
    r = certify.check_range(p, sample=0.001, seed=1, reference=False)
    ok = [s[2] for s in r.slabs]
    assert r.sample_holds is False and not ok[0] and not ok[50]
    assert all(ok[1:50]) and all(ok[51:])


@pytest.mark.parametrize("sample, match", [(0, "sample must be"), (1.5, "sample must be"),
                                           (True, "sample must be"), (1e-9, "picked none")])
def test_an_empty_or_invalid_sample_is_an_error(unpacked, sample, match):
    with pytest.raises(ValueError, match=match):
        certify.check_range(unpacked, sample=sample)


@pytest.fixture(scope="module")
def near_one(tmp_path_factory):
    path = tmp_path_factory.mktemp("near-one") / "range-1-1.1.json"
    path.write_bytes(lzma.decompress(NEAR_ONE.read_bytes()))
    return path


def test_near_1_the_slabs_tile_from_1_in_the_scaled_frame(near_one):
    doc = json.loads(near_one.read_text())
    assert doc["frame"] == "centroid-scaled"
    steps = _steps_of_a_tiling(doc, Fraction(1), Fraction(11, 10))
    assert max(steps) == 4  # no degree 5 needed as nu -> 1
    # With the [1.1, 10] file the two cover (1, 10]: one ends where the other starts.
    assert Fraction(doc["nu_max"]) == Fraction(json.loads(lzma.decompress(FILE.read_bytes()))["nu"])


def test_near_1_a_sample_holds_and_a_flipped_claim_or_the_body_frame_fails(near_one, tmp_path):
    r = certify.check_range(near_one, sample=0.05, seed=3)
    assert r.sample_holds is True and r.certified is False
    assert (r.frame, r.interval()) == ("centroid-scaled", "(1, 11/10]")
    d = json.loads(near_one.read_text())
    # The same claims in the body frame: at and near nu = 1 its minors are those of the scaled
    # frame times (nu - 1)^2, so over the slab from 1 no enclosure excludes 0.
    body = dict(d)
    del body["frame"]
    body["slabs"] = [d["slabs"][0]]
    body["nu_max"] = body["requested_nu_max"] = d["slabs"][0]["nu_hi"]
    p = tmp_path / "body.json"
    p.write_text(json.dumps(body))
    r = certify.check_range(p, sample=0.05, seed=3, reference=False)
    assert r.sample_holds is False and r.slabs[0][4] == r.enclosed
    # One claim's sign flipped, in a slab away from 1.
    d["slabs"][2]["boxes"][5]["sign"] *= -1
    p = tmp_path / "flipped.json"
    p.write_text(json.dumps(d))
    r = certify.check_range(p, reference=False)
    assert not r.certified and [s[4] for s in r.slabs] == [0, 0, 1]


def _runs(doc, steps):
    """(lo, hi, step) per run of slabs of the same step, from the tiling checked by hand."""
    runs = []
    for s, step in zip(doc["slabs"], steps):
        a, b = Fraction(s["nu_lo"]), Fraction(s["nu_hi"])
        if runs and runs[-1][2] == step and runs[-1][1] == a:
            runs[-1] = (runs[-1][0], b, step)
        else:
            runs.append((a, b, step))
    return runs


def _ends(text):
    a, b = text[1:-1].split(", ")
    return Fraction(a), Fraction(b)


def test_the_whole_claim_joins_the_two_proofs_into_1_to_10(doc, steps, near_one):
    p = certify.check_all(sample=0.001, seed=5, reference=False)
    assert p.holds and p.sampled and not p.certified
    assert [x["file"].rsplit("/", 1)[-1] for x in p.parts] == [NEAR_ONE.name, FILE.name]
    assert (p.covered, p.uncovered) == (["(1, 10]"], ["(10, infinity)"])
    # The runs of equal step, from the two files read here with fractions: the end at 1 is
    # open (the scaled frame's limit), and the runs that meet at 11/10 are one.
    d = json.loads(near_one.read_text())
    runs = _runs(d, _steps_of_a_tiling(d, Fraction(1), Fraction(11, 10)))
    runs += _runs(doc, steps)
    joined = [runs[0]]
    for a, b, step in runs[1:]:
        if joined[-1][2] == step and joined[-1][1] == a:
            joined[-1] = (joined[-1][0], b, step)
        else:
            joined.append((a, b, step))
    assert [(*_ends(s), k) for s, k in p.steps] == joined
    assert [k for *_, k in joined] == [4, 5, 4] and p.steps[0][0].startswith("(")
    assert "for every nu in (1, 10]" in p.theorem and "not covered: (10, infinity)" in p.theorem


def test_the_whole_claim_refuses_an_empty_folder_and_states_nothing_on_a_fault(near_one, tmp_path, capsys):
    with pytest.raises(ValueError, match="proves nothing"):
        certify.check_all(tmp_path)
    with pytest.raises(ValueError, match="sample must be"):
        certify.check_all(sample=0)
    d = json.loads(near_one.read_text())
    d["slabs"][1]["boxes"][7]["sign"] *= -1
    (tmp_path / "flipped.json").write_text(json.dumps(d))
    p = certify.check_all(tmp_path, reference=False)
    assert not p.holds and not p.certified and p.theorem.startswith("no theorem")
    assert p.parts[0]["enclosed"] == p.parts[0]["claims"]  # no sample: every claim enclosed
    # The progress bar counted the file's three slabs.
    assert "3/3" in capsys.readouterr().err
