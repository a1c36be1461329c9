"""The examples run (each in seconds, the slowest in about 15) and each saves its figure."""

import pathlib
import subprocess
import sys

import pytest

EXAMPLES = sorted((pathlib.Path(__file__).resolve().parent.parent / "examples").glob("[a-z]*.py"))


def test_there_are_examples():
    assert {p.stem for p in EXAMPLES} >= {"detl_sigma", "sigma_rank", "table1", "cost_curves", "optimal_stroke", "steering",
                                          "connection", "synthesis"}


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.stem)
def test_example_runs_and_saves_its_figure(script, tmp_path):
    r = subprocess.run([sys.executable, str(script), str(tmp_path)], capture_output=True, text=True,
                       cwd=script.parent, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    png = tmp_path / f"{script.stem}.png"
    assert png.stat().st_size > 10_000
