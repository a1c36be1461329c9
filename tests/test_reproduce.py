"""The main job end to end: it writes the figures and a report with one row per claim, and no
claim has drifted to "differs" (each verdict is computed, so this fails if the engine changes)."""

import json
import subprocess
import sys
from fractions import Fraction

import pytest

from oddswim import certify

from oddswim import reproduce


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """One run of the main job (with the nu = 2 certificate search), shared by the tests here."""
    out = tmp_path_factory.mktemp("rep")
    r = subprocess.run([sys.executable, "-m", "oddswim", "reproduce", "--out", str(out), "--grid", "64"],
                       capture_output=True, text=True)
    return r, out


def test_reproduce_writes_report_and_figures(report):
    r, out = report
    assert r.returncode == 0, r.stderr
    for name in ("REPORT.md", "fig_detL.png", "fig_num.png", "fig_rotator.png", "fig_cost.png", "fig_optimal.png",
                 "fig_certificate.png"):
        assert (out / name).stat().st_size > 1000, name
    rows = [line for line in (out / "REPORT.md").read_text().splitlines() if line.startswith("| ") and "**" in line]
    assert len(rows) == len(reproduce.CLAIMS)
    verdicts = [line.split("**")[1] for line in rows]
    assert "differs" not in verdicts, rows
    # scallop row, rotation column, nu = 1 numbers, a = 9.6; metric scaling, F = 0, full-C0 closed form,
    # Table 2 for x and for the turn
    assert verdicts.count("model disagrees") == 9
    # Appendix B: k_o -> -k_o in six components (one with a further sign), and the caption's 0.66
    assert verdicts.count("misprint") == 7
    # the optimal stroke, the finite-amplitude cost, point-to-point steering, the certificate at
    # nu = 2, the one over a slab of nu, the step at the reflection-fixed shapes, and the
    # degree-5 certificate of the slab through nu*
    assert verdicts.count("beyond the paper") == 7


def test_reproduce_rejects_bad_arguments():
    r = subprocess.run([sys.executable, "-m", "oddswim", "reproduce", "--grid", "1"], capture_output=True, text=True)
    assert r.returncode == 2 and "--grid" in r.stderr
    r = subprocess.run([sys.executable, "-m", "oddswim"], capture_output=True, text=True)
    assert r.returncode == 2


# The certificate the main job writes (its report row says "proved for nu = 2").

CLI = [sys.executable, "-m", "oddswim._cli"]


def run(*args):
    return subprocess.run([*CLI, *args], capture_output=True, text=True)


def test_nu2_certificate_covers_the_torus(report):
    r, out = report
    path = out / "certificate_nu2.json"
    doc = json.loads(path.read_text())
    assert doc["certified"] is True and doc["certified_area"] == "1" and doc["undecided"] == 0
    # Exact covering, recomputed here from the claims alone (independent of the engine):
    # dyadic areas sum to exactly 1 and no box lies inside another.
    cells = {(b["level"], b["i"], b["j"]) for b in doc["boxes"]}
    assert len(cells) == len(doc["boxes"])
    assert sum(Fraction(1, 4 ** b["level"]) for b in doc["boxes"]) == 1
    for level, i, j in cells:
        for up in range(1, level + 1):
            assert (level - up, i >> up, j >> up) not in cells
    # Both kinds of verdict occur: Sigma crosses the torus, so det L alone cannot do it.
    det_l = [b for b in doc["boxes"] if b["columns"] == [0, 1, 2, 3, 4]]
    assert 0 < len(det_l) < len(doc["boxes"])
    assert {b["sign"] for b in det_l} == {-1, 1}


def test_the_checker_reverifies_the_certificate(report, tmp_path):
    _, out = report
    path = out / "certificate_nu2.json"
    for arithmetic in ("reference", "fast"):
        r = run("certify", "--check", str(path), "--arithmetic", arithmetic)
        assert r.returncode == 0 and "certificate holds" in r.stdout, r.stdout + r.stderr
    # Wrong claims on real boxes: the first 40 boxes with a flipped sign each fail, and the same
    # claims at nu = 1 fail too (the check recomputes every enclosure; the file's are ignored).
    doc = json.loads(path.read_text())
    part = doc["boxes"][:40]
    flipped = [{**b, "sign": -b["sign"], "enclosure": [-b["enclosure"][1], -b["enclosure"][0]]} for b in part]
    for name, params, boxes in (("flipped", {}, flipped), ("nu1", {"nu": "1"}, part), ("kept", {}, part)):
        p = tmp_path / f"{name}.json"
        p.write_text(json.dumps({**doc, **params, "boxes": boxes}))
        c = certify.check(p)
        assert not c.certified, name  # 40 boxes never cover the torus
        assert c.failed == ([] if name == "kept" else list(range(40))), name
        for arithmetic in ("reference", "fast"):
            r = run("certify", "--check", str(p), "--arithmetic", arithmetic)
            assert r.returncode == 1, (name, arithmetic)
            assert ("index 0" in r.stderr) == (name != "kept"), (name, arithmetic)


def test_the_range_certificate_tiles_its_slab_and_rechecks(report, tmp_path):
    _, out = report
    path = out / "certificate_range.json"
    doc = json.loads(path.read_text())
    assert doc["certified"] is True
    lo, hi = (Fraction(doc[k]) for k in ("nu", "nu_max"))
    assert (lo, hi) == reproduce.RANGE
    # The slabs tile [lo, hi] exactly, and each slab's boxes cover the torus (recomputed here).
    ends = [(Fraction(s["nu_lo"]), Fraction(s["nu_hi"])) for s in doc["slabs"]]
    assert ends[0][0] == lo and ends[-1][1] == hi
    assert all(a[1] == b[0] for a, b in zip(ends, ends[1:]))
    for s in doc["slabs"]:
        assert sum(Fraction(1, 4 ** b["level"]) for b in s["boxes"]) == 1
    # Re-checked in the fast arithmetic (the reference check of a whole slab takes minutes; the
    # Rust tests re-check a slab's boxes in the reference arithmetic).
    again = certify.check_range(path, reference=False)
    assert again.certified
    # Claims of the last slab over a wider one, [lo, 3], must fail box by box: Sigma moves
    # with nu. (Its deepest boxes, near Sigma, as a sample: a check encloses every box.)
    last = doc["slabs"][-1]
    last["nu_hi"] = doc["nu_max"] = "3"
    last["boxes"] = sorted(last["boxes"], key=lambda b: -b["level"])[:200]
    wide = tmp_path / "wide.json"
    wide.write_text(json.dumps(doc))
    widened = certify.check_range(wide, reference=False)
    assert not widened.certified and widened.slabs[-1][4] > 0
