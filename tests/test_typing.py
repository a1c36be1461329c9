"""The stubs match the compiled module (mypy's stubtest), and the package type-checks (mypy)."""

import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
pytest.importorskip("mypy")


def test_stubs_match_the_extension():
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "oddswim._core"], capture_output=True, text=True,
                       cwd=ROOT / "tests")
    assert r.returncode == 0, r.stdout + r.stderr


def test_package_type_checks():
    # The sources, with the stub standing for the compiled module.
    r = subprocess.run([sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
