"""The main job end to end: it writes the figures and a report with one row per claim, and no
claim has drifted to "differs" (each verdict is computed, so this fails if the engine changes)."""

import subprocess
import sys

from oddswim import reproduce


def test_reproduce_writes_report_and_figures(tmp_path):
    out = tmp_path / "rep"
    r = subprocess.run([sys.executable, "-m", "oddswim", "reproduce", "--out", str(out), "--grid", "64"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for name in ("REPORT.md", "fig_detL.png", "fig_num.png", "fig_rotator.png", "fig_cost.png", "fig_optimal.png"):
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
    # the optimal stroke, the finite-amplitude cost, and point-to-point steering
    assert verdicts.count("beyond the paper") == 3


def test_reproduce_rejects_bad_arguments():
    r = subprocess.run([sys.executable, "-m", "oddswim", "reproduce", "--grid", "1"], capture_output=True, text=True)
    assert r.returncode == 2 and "--grid" in r.stderr
    r = subprocess.run([sys.executable, "-m", "oddswim"], capture_output=True, text=True)
    assert r.returncode == 2
