"""The project stands alone: no reference outside the repository, a true Rust minimum."""

import json
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Spelled in parts so that this file does not match itself: the developers' folder beside the
# repository, and the files of it that the product must not point to.
OUTSIDE = ("shared" + "/", "READING" + ".md", "ARCHITECTURE" + ".md", "DEVELOPERS" + ".md")
#: Where the guard reads: everything a user of the repository reads or runs.
READ = ("README.md", "BENCHMARKS.md", "python", "docs", "tests", "examples", "benches", "crates", ".ci")
SUFFIXES = (".py", ".md", ".pyi", ".txt", ".rs", ".toml", "")
#: The top-level folders a relative path may start with.
TOPS = ("crates", "python", "docs", "tests", "benches", "examples", ".ci")
#: Names of files the product writes (the main job's outputs, the examples' --out files), which
#: the text names but the repository does not hold.
WRITTEN = re.compile(r"^(REPORT\.md|fig_\w+\.png|certificate_\w+\.json|[\w-]+\.(json|npy|csv|png))$")


def _files(tops=READ):
    for top in tops:
        p = ROOT / top
        if p.is_file():
            yield p
        elif p.is_dir():
            yield from (f for f in sorted(p.rglob("*")) if f.is_file() and f.suffix in SUFFIXES
                        and "target" not in f.parts and "__pycache__" not in f.parts and f.suffix != ".so")


def _all_names():
    out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                         capture_output=True, text=True)
    tracked = out.stdout.split() if out.returncode == 0 else [str(f.relative_to(ROOT)) for f in _files()]
    return set(tracked), {pathlib.PurePath(t).name for t in tracked}


_PATH = re.compile(r"(?<![\w./-])((?:\.\./)*(?:[\w.-]+/)*[\w.-]+\.(?:md|pyi|py|rs|toml|json|xz|sh))(?![\w-])"
                   r"(?:::(\w+))?")


def _resolves(ref: str, f: pathlib.Path, tracked) -> "str | None":
    """The repository path a reference in file f points to, or None: relative to the root, to
    the file's folder, or (for a crate's files) to the crate."""
    bases = [ROOT, f.parent] + [d for d in f.parents if (d / "Cargo.toml").is_file() and d != ROOT]
    for base in bases:
        target = (base / ref).resolve()
        if not target.is_relative_to(ROOT):
            continue
        rel = str(target.relative_to(ROOT))
        if rel in tracked or rel + ".xz" in tracked or any(t.startswith(rel + "/") for t in tracked):
            return rel
    return None


def dangling(files, tracked=None, names=None):
    """Every reference in these files that does not resolve: a pointer outside the repository, a
    path that no tracked file has, a bare source or doc file name that no tracked file bears, or
    a test id (path::name) whose test does not exist. Returns (file, reference) pairs."""
    if tracked is None:
        tracked, names = _all_names()
    bad = []
    for f in files:
        text = f.read_text(errors="replace")
        rel = str(f.relative_to(ROOT)) if f.is_relative_to(ROOT) else str(f)
        bad += [(rel, o) for o in OUTSIDE if o in text]
        for m in _PATH.finditer(text):
            ref, test = m.group(1), m.group(2)
            if "NAME" in ref:
                continue  # a placeholder, as in examples/NAME.py
            if "/" in ref:
                if ref.lstrip("./").split("/")[0] not in TOPS and not ref.startswith("../"):
                    continue  # a module path, a URL's tail
                target = _resolves(ref, f, tracked)
                if target is None:
                    bad.append((rel, ref))
                elif test is not None and not re.search(rf"^def {test}\b", (ROOT / target).read_text(), re.M):
                    bad.append((rel, f"{ref}::{test}"))
            elif ref.endswith((".md", ".py", ".rs", ".pyi")) and ref not in names and not WRITTEN.match(ref):
                bad.append((rel, ref))
    return bad


def test_no_dangling_reference_and_none_outside_the_repository():
    # This file is left out: it names the planted references below.
    assert dangling([f for f in _files() if f != pathlib.Path(__file__).resolve()]) == []


def test_the_reference_guard_catches_a_planted_reference(tmp_path):
    planted = tmp_path / "planted.md"
    planted.write_text("See docs/nowhere.md, tests/test_project.py::test_that_is_not_there, "
                       "ghost_module.py and ../" + "shar" + "ed/paper; docs/conventions.md and REPORT.md are fine.")
    got = {ref for _, ref in dangling([planted])}
    assert got == {"docs/nowhere.md", "tests/test_project.py::test_that_is_not_there", "ghost_module.py",
                   "shared" + "/"}, got


def test_every_path_the_readme_names_exists():
    text = (ROOT / "README.md").read_text()
    named = set(re.findall(r"\]\(([^)#]+)\)", text))  # markdown links
    named |= {m for m in re.findall(r"`((?:crates|python|docs|tests|benches|examples)/[^`\s]*)`", text)}
    missing = [p for p in sorted(named) if not (ROOT / p).exists()]
    assert named and missing == []


def _third_party_imports(path):
    import ast

    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0]


def test_every_third_party_import_is_a_runtime_dependency():
    # README's command 1 installs only [project] dependencies: a module of the package that
    # imports anything else crashes on a fresh machine (scipy once did, at claim 30 of 39).
    import sys
    import tomllib

    deps = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    declared = {re.split(r"[<>=!~\[; ]", d, maxsplit=1)[0].lower().replace("-", "_") for d in deps}
    stdlib = set(sys.stdlib_module_names) | {"oddswim", "__future__"}
    used = {}
    for f in (ROOT / "python" / "oddswim").rglob("*.py"):
        for name in _third_party_imports(f):
            if name not in stdlib:
                used.setdefault(name, str(f.relative_to(ROOT)))
    missing = {n: where for n, where in used.items() if n.lower() not in declared}
    assert missing == {}, f"imported but not in [project] dependencies: {missing}"
    assert {"numpy", "scipy", "matplotlib", "tqdm"} <= set(used)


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


def _readme_commands():
    """The code blocks of README's section "The two commands"."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## The two commands", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```\n(.*?)\n```", section, re.S)


def test_ci_runs_readme_s_two_commands_verbatim():
    commands = _readme_commands()
    ci = (ROOT / ".ci" / "run").read_text()
    assert len(commands) == 2 and all("\n" not in c for c in commands)
    assert all(c in ci.splitlines() for c in commands), commands


def _features(*args):
    """{package: features} of one resolution of the workspace, for the host."""
    out = subprocess.run(["cargo", "tree", *args, "-f", "{p}|{f}", "--prefix", "none"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    return {line.split("|")[0].split(" (")[0]: line.split("|")[1].split(" (")[0] for line in out.splitlines() if "|" in line}


@pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo")
def test_the_rust_tests_resolve_the_engine_as_the_wheel_does():
    # Command 2's `cargo test --profile wheel --workspace --exclude oddswim-bench` reuses command
    # 1's compiled engine and CLI only if every crate the wheel shares with the tests has the
    # same features in both resolutions (a dev-dependency of a benchmark once turned on a
    # feature of `either`, so the engine was compiled twice, for about 5 minutes; criterion's
    # serde features recompiled serde_json and the CLI). The benchmarks' package is left out of
    # the tests' resolution for that reason, and must stay out of the wheel's.
    engine = _features("-p", "oddswim-core", "-e", "normal,build")
    wheel = _features("-p", "oddswim-py", "-e", "normal,build")
    tests = _features("--workspace", "--exclude", "oddswim-bench", "-e", "normal,build,dev")
    assert len(engine) > 20 and set(engine) <= set(wheel) & set(tests)
    names = lambda r: {p.split(" ")[0] for p in r}  # noqa: E731
    assert {"oddswim-cli", "serde_json"} <= names(wheel) & names(tests)
    assert not {"oddswim-bench", "criterion"} & (names(wheel) | names(tests))
    differ = {p: (wheel[p], tests[p]) for p in set(wheel) & set(tests) if wheel[p] != tests[p]}
    assert differ == {}, f"features of the wheel's build and of the tests' differ: {differ}"
    # Nothing but the benchmarks may be left out of the tests.
    assert "cargo test --profile wheel --workspace --exclude oddswim-bench " in (ROOT / "README.md").read_text()
