"""The main job end to end: it writes the figures and a report with one row per claim; every
row's verdict is the expected one, and every verdict follows from the engine's values: with
every number the engine returns moved by about 1e-3 (tests/_engine_tape.py), each row's
verdict changes."""

import json
import subprocess
import sys
from fractions import Fraction

import pytest

from _engine_tape import Tape
from oddswim import certify, report, reproduce
from oddswim.report import _shared, controllability, energy, nilpotent, numerics, open_questions
from oddswim.report import connection as connection_rows
from oddswim.report import synthesis as synthesis_rows

ROW_MODULES = (controllability, nilpotent, energy, numerics, open_questions, synthesis_rows, connection_rows)

R, MD, MP, BP = "reproduced", "model disagrees", "misprint", "beyond the paper"
#: The verdict of every row, as the report's notes explain it (docs/conventions.md for the
#: conventions; the model's answer where it disagrees with the paper).
EXPECTED = {
    # Sections 3 and 4
    "det_l_straight": R, "det_l_formula": R, "first_bracket": R, "abnormal_covectors": R, "k_scaling": R,
    "sigma_point": R, "sigma_singular_values": R, "sigma_certificate": R, "sign_pattern": R,
    # Section 5 and Appendix B: k_o -> -k_o in six components (one with a further sign)
    "leibniz": R, "growth": R, "appendix_b_f1hat3": MP, "appendix_b_f1hat4": MP, "appendix_b_f1hat5": MP,
    "appendix_b_f2hat3": MP, "appendix_b_f2hat4": MP, "appendix_b_f2hat5": MP, "metric_scaling": MD,
    # Section 6: a = 9.6, F = 0, the full-C0 closed form, Table 2 for x and for the turn; the
    # caption's 0.66
    "shape_block": MD, "phi0": R, "curvature": MD, "closed_form": MP, "closed_form_full": MD,
    "table2_translation": MD, "table2_turn": MD, "mirror": R,
    # Section 7: the scallop row, the rotation column, the nu = 1 numbers
    "table1_displacement_area": R, "table1_scallop": MD, "table1_rotation": MD, "table1_sign_reversal": R,
    "isotropic_structure": R, "isotropic_numbers": MD,
    # the open questions
    "optimal_stroke": BP, "finite_amplitude_cost": BP, "steering": BP, "bracket_generation_certificate": BP,
    "bracket_generation_over_a_range_of_nu": BP, "bracket_generation_as_nu_tends_to_1": BP,
    "bracket_generation_through_nu_star": BP, "bracket_generation_for_every_nu_above_1": BP,
    "sigma_structure_at_nu_2": BP, "step_at_the_reflection_fixed_shapes": BP,
    # the first open question's anchor, the Cartan group
    "cartan_maxwell_time_of_z": BP, "cartan_exponential_in_closed_form": BP,
    "cartan_conjugate_time_after_the_cut_time": BP,
    "cartan_isomorphism_of_the_nilpotent_model": BP, "full_model_conjugate_time_tends_to_the_cartan_value": BP,
    # the third open question, and the connection's estimate of Table 1
    "isotropic_rotator": BP, "table1_curvature_estimate": BP,
}


@pytest.fixture(scope="module")
def main_job(tmp_path_factory):
    """One run of the main job (with its certificate searches), its calls into the engine
    recorded, shared by the tests here."""
    out = tmp_path_factory.mktemp("rep")
    tape = Tape()
    mp = pytest.MonkeyPatch()
    tape.patch(mp, ROW_MODULES)
    try:
        claims = reproduce.reproduce(str(out), grid=64, progress=False)
        yield tape, claims, out
    finally:
        mp.undo()


@pytest.fixture(scope="module")
def report_dir(main_job):
    return main_job[2]


def test_reproduce_writes_report_and_figures(main_job):
    _, claims, out = main_job
    for name in ("REPORT.md", "fig_detL.png", "fig_num.png", "fig_rotator.png", "fig_cost.png", "fig_optimal.png",
                 "fig_certificate.png", "fig_curvature.png", "fig_sphere.png", "certificate_nu2.json", "certificate_range.json", "certificate_nu_star.json"):
        assert (out / name).stat().st_size > 1000, name
    rows = [line for line in (out / "REPORT.md").read_text().splitlines() if line.startswith("| ") and "**" in line]
    assert len(rows) == len(report.CLAIMS) == len(EXPECTED) == len(claims)
    assert [line.split("**")[1] for line in rows] == [c.verdict for c in claims]
    # every row states its comparison, and its time
    assert all(c.tolerance and c.seconds > 0 for c in claims)


def test_every_verdict_is_the_expected_one(main_job):
    _, claims, _ = main_job
    got = {c.name: c.verdict for c in claims}
    assert got == EXPECTED, {n: (got.get(n), v) for n, v in EXPECTED.items() if got.get(n) != v}


def test_every_verdict_changes_when_the_engine_does(main_job, monkeypatch):
    """Each row again, with every number the engine returns moved (replayed from the main
    job's run, so the long searches are not repeated): no verdict may stay as it was."""
    tape, _, out = main_job
    tape.mode = "perturb"
    monkeypatch.setitem(open_questions.OUTPUT, "dir", str(out))
    stayed = {}
    try:
        for row in report.CLAIMS:
            _shared.clear()
            c = report._timed(row)
            if c.verdict == EXPECTED[row.__name__]:
                stayed[row.__name__] = c.engine[:200]
    finally:
        tape.mode = "record"
        _shared.clear()
    assert not stayed, stayed
    assert tape.replayed > 100


def test_reproduce_rejects_bad_arguments():
    r = subprocess.run([sys.executable, "-m", "oddswim", "reproduce", "--grid", "1"], capture_output=True, text=True)
    assert r.returncode == 2 and "--grid" in r.stderr
    r = subprocess.run([sys.executable, "-m", "oddswim"], capture_output=True, text=True)
    assert r.returncode == 2
    with pytest.raises(ValueError, match="grid"):
        reproduce.reproduce("unused", grid=1)


def test_a_failed_figure_still_leaves_the_report(tmp_path, monkeypatch):
    def broken():
        raise ModuleNotFoundError("No module named 'scipy'")

    monkeypatch.setattr(report, "CLAIMS", [controllability.det_l_straight])
    monkeypatch.setattr(reproduce, "figures", lambda grid: [("fig_bad.png", broken)])
    with pytest.raises(reproduce.FiguresFailed, match="fig_bad.png"):
        reproduce.reproduce(str(tmp_path), grid=2, progress=False)
    text = (tmp_path / "REPORT.md").read_text()
    assert "**reproduced**" in text and "Figures not drawn (an error): fig_bad.png" in text


def test_a_row_that_raises_is_reported_as_an_error():
    def broken():
        raise ModuleNotFoundError("No module named 'scipy'")

    (c,) = report.run([broken])
    assert c.verdict == "error" and "scipy" in c.engine and c.name == "broken"


# The certificate the main job writes (its report row says "proved for nu = 2").

CLI = [sys.executable, "-m", "oddswim._cli"]


def run(*args):
    return subprocess.run([*CLI, *args], capture_output=True, text=True)


def _cover(boxes, symmetry):
    """The cells of the boxes and of their images, recomputed here from the claims alone
    (independent of the engine): alpha -> -alpha maps cell (i, j) of level L to
    (n-1-i, n-1-j), n = 2^L, and the swap of the joints to (j, i)."""
    assert symmetry in ("none", "reflection", "reflection-and-swap")
    cells = set()
    for b in boxes:
        level, i, j = b["level"], b["i"], b["j"]
        last = 2**level - 1
        images = [(i, j)]
        if symmetry != "none":
            images.append((last - i, last - j))
        if symmetry == "reflection-and-swap":
            images += [(j, i), (last - j, last - i)]
        cells |= {(level, a, c) for a, c in images}
    return cells


def _exactly_covers_the_torus(cells):
    # Dyadic cells either nest or are disjoint: distinct cells none inside another, whose
    # areas sum to exactly 1, tile the torus.
    for level, i, j in cells:
        for up in range(1, level + 1):
            assert (level - up, i >> up, j >> up) not in cells
    return sum(Fraction(1, 4**level) for level, _, _ in cells) == 1


def test_the_cover_check_can_fail():
    four = [{"level": 1, "i": i, "j": j} for i in (0, 1) for j in (0, 1)]
    assert _exactly_covers_the_torus(_cover(four, "none"))
    assert not _exactly_covers_the_torus(_cover(four[:3], "none"))
    # (0, 0) and its mirror (1, 1): half the torus; with the swap too, still half.
    assert not _exactly_covers_the_torus(_cover(four[:1], "reflection-and-swap"))
    assert _exactly_covers_the_torus(_cover([four[0], four[1]], "reflection"))


def test_nu2_certificate_covers_the_torus(report_dir):
    out = report_dir
    path = out / "certificate_nu2.json"
    doc = json.loads(path.read_text())
    assert doc["certified"] is True and doc["certified_area"] == "1" and doc["undecided"] == 0
    assert doc["symmetry"] == open_questions.SYMMETRY
    cells = {(b["level"], b["i"], b["j"]) for b in doc["boxes"]}
    assert len(cells) == len(doc["boxes"])
    assert _exactly_covers_the_torus(_cover(doc["boxes"], doc["symmetry"]))
    # Both kinds of verdict occur: Sigma crosses the torus, so det L alone cannot do it.
    det_l = [b for b in doc["boxes"] if b["columns"] == [0, 1, 2, 3, 4]]
    assert 0 < len(det_l) < len(doc["boxes"])
    assert {b["sign"] for b in det_l} == {-1, 1}


def test_the_checker_reverifies_the_certificate(report_dir, tmp_path):
    out = report_dir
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


def test_the_range_certificate_tiles_its_slab_and_rechecks(report_dir, tmp_path):
    out = report_dir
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
        assert _exactly_covers_the_torus(_cover(s["boxes"], doc["symmetry"]))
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


def test_the_slab_through_nu_star_certifies_at_degree_5(report_dir):
    # Around nu* = 1.19845 Sigma meets (pi, 0) and (0, pi), where the degree-4 family has rank
    # 4: that slab cannot be certified at degree 4 (docs/certificate.md), and is at degree 5.
    # The main job's file records the step, and the check accepts it.
    p = report_dir / "certificate_nu_star.json"
    doc = json.loads(p.read_text())
    assert (Fraction(doc["nu"]), Fraction(doc["nu_max"])) == open_questions.NU_STAR_SLAB
    assert doc["step"] == 5 and doc["slabs"][0]["step"] == 5 and doc["symmetry"] == "reflection-and-swap"
    assert len(doc["columns_legend"]) == 17 and doc["columns_legend"][16] == "[f2,[f2,[f2,[f1,f2]]]]"
    fives = [b for b in doc["slabs"][0]["boxes"] if max(b["columns"]) >= 9]
    assert 0 < len(fives) < 40
    assert _exactly_covers_the_torus(_cover(doc["slabs"][0]["boxes"], doc["symmetry"]))
    back = certify.check_range(p, reference=False)
    assert back.certified and back.step == 5
