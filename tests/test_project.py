"""The project stands alone: no reference outside the repository, a true Rust minimum."""

import json
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Spelled in parts so that this file does not match itself.
OUTSIDE = ("shared" + "/", "READING" + ".md")


def _files():
    for top in ("README.md", "python", "docs", "tests", "examples"):
        p = ROOT / top
        if p.is_file():
            yield p
        elif p.is_dir():
            yield from (f for f in p.rglob("*") if f.suffix in (".py", ".md", ".pyi", ".txt"))


def test_no_reference_outside_the_repository():
    bad = [str(f.relative_to(ROOT)) for f in _files() if any(o in f.read_text(errors="replace") for o in OUTSIDE)]
    assert bad == []


def test_every_path_the_readme_names_exists():
    text = (ROOT / "README.md").read_text()
    named = set(re.findall(r"\]\(([^)#]+)\)", text))  # markdown links
    named |= {m for m in re.findall(r"`((?:crates|python|docs|tests|benches|examples)/[^`\s]*)`", text)}
    missing = [p for p in sorted(named) if not (ROOT / p).exists()]
    assert named and missing == []


@pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo")
def test_rust_version_covers_the_locked_dependencies():
    host = re.search(r"^host: (\S+)", subprocess.run(["rustc", "-vV"], capture_output=True, text=True,
                                                      check=True).stdout, re.M).group(1)
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1", "--filter-platform", host],
                                     cwd=ROOT, capture_output=True, text=True, check=True).stdout)

    def key(v):
        return tuple(int(x) for x in v.split("."))[:3] + (0,) * (3 - len(v.split(".")))

    ours = re.search(r'^rust-version = "([0-9.]+)"', (ROOT / "Cargo.toml").read_text(), re.M).group(1)
    needed = max((p["rust_version"] for p in meta["packages"] if p.get("rust_version")), key=key)
    assert key(ours) >= key(needed), f"rust-version {ours} is below {needed}, which a dependency declares"
