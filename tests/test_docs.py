"""The documentation: the mkdocs site builds with warnings as errors, covers every public name,
and a planted warning fails it; every public function and method has a numpydoc docstring with
its sections; and the examples in the docstrings run (doctest)."""

from __future__ import annotations

import doctest
import importlib
import inspect
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODULES = ["oddswim", "oddswim.gait", "oddswim.structure", "oddswim.cost", "oddswim.connection", "oddswim.certify",
           "oddswim.optimal", "oddswim.steer", "oddswim.jacobi", "oddswim.synthesis", "oddswim.synthesis.cartan", "oddswim.synthesis.exponential",
           "oddswim.synthesis.bridge", "oddswim.synthesis.sphere", "oddswim.synthesis.full", "oddswim.synthesis.front", "oddswim.synthesis.targets",
           "oddswim.synthesis.targets_cli",
           "oddswim.synthesis.cli",
           "oddswim.plot", "oddswim.paper",
           "oddswim.reproduce", "oddswim.report"]
SECTIONS = ("Parameters", "Returns", "Raises", "Examples")
#: What a docstring says in place of a Raises section when the function raises nothing.
NO_RAISES = "It raises nothing"


def public_callables():
    """(qualified name, object, kind) of every public function, class and method that a module
    defines and lists in ``__all__`` (or, without one, does not hide behind an underscore)."""
    for modname in MODULES:
        mod = importlib.import_module(modname)
        for name in getattr(mod, "__all__", [n for n in dir(mod) if not n.startswith("_")]):
            obj = getattr(mod, name)
            if inspect.ismodule(obj) or getattr(obj, "__module__", None) != modname:
                continue
            if inspect.isclass(obj):
                yield f"{modname}.{name}", obj, "class"
                for attr, value in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(value, (classmethod, staticmethod)):
                        yield f"{modname}.{name}.{attr}", value.__func__, "method"
                    elif inspect.isfunction(value):
                        yield f"{modname}.{name}.{attr}", value, "method"
            elif inspect.isfunction(obj):
                yield f"{modname}.{name}", obj, "function"


def has_section(doc: str, section: str) -> bool:
    return re.search(rf"^{section}\n-{{3,}}$", doc, re.M) is not None


def missing_sections(obj) -> list:
    doc = inspect.getdoc(obj) or ""
    missing = [s for s in SECTIONS if not has_section(doc, s)]
    if "Raises" in missing and NO_RAISES.lower() in " ".join(doc.split()).lower():
        missing.remove("Raises")  # said in words where there is nothing to list
    params = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls")]
    if not params and "Parameters" in missing:
        missing.remove("Parameters")  # nothing to list
    if has_section(doc, "Examples") and ">>>" not in doc.split("Examples\n--------", 1)[1]:
        missing.append("a doctest in Examples")
    return missing


def test_the_inventory_is_not_empty():
    kinds = [k for _, _, k in public_callables()]
    assert kinds.count("function") >= 55 and kinds.count("method") >= 35 and kinds.count("class") >= 20


def test_every_public_function_and_method_has_its_numpydoc_sections():
    gaps = {}
    for name, obj, kind in public_callables():
        if kind == "class":
            if not (inspect.getdoc(obj) or "").strip():
                gaps[name] = ["a docstring"]
            continue
        missing = missing_sections(obj)
        if missing:
            gaps[name] = missing
    assert not gaps, "\n".join(f"{n}: {', '.join(m)}" for n, m in sorted(gaps.items()))


def test_the_section_check_can_fail():
    def bare(x):
        """Only a summary."""

    def complete(x):
        """Summary.

        Parameters
        ----------
        x : int

        Returns
        -------
        int

        Raises
        ------
        ValueError

        Examples
        --------
        >>> complete(1)
        """

    assert missing_sections(bare) == list(SECTIONS)
    assert missing_sections(complete) == []


#: Examples too long for the test suite, shown but not run: the main job takes minutes (its run is
#: .ci/run's command 1, and tests/test_reproduce.py runs its rows).
SKIPPED = {"oddswim.reproduce.reproduce"}


def test_the_docstring_examples_run():
    attempted = 0
    for name, obj, kind in public_callables():
        doc = inspect.getdoc(obj) or ""
        assert ("+SKIP" in doc) == (name in SKIPPED), f"{name}: only {sorted(SKIPPED)} may skip their examples"
    for modname in MODULES:
        mod = importlib.import_module(modname)
        finder = doctest.DocTestFinder(exclude_empty=True)
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        # The finder keeps to objects the module defines, so no example runs twice.
        for test in finder.find(mod, modname, globs=dict(vars(mod))):
            result = runner.run(test, out=lambda s: None)
            assert result.failed == 0, f"{test.name}: {result.failed} of {result.attempted} examples fail"
            attempted += result.attempted
    # Every function and method above, but the skipped ones, has at least one example that runs.
    assert attempted >= sum(1 for _, _, k in public_callables() if k != "class") - len(SKIPPED)


def mkdocs(config: Path, site: Path):
    # Not -q: mkdocs counts the warnings it logs, and -q would hide them from strict mode.
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(config),
                           "-d", str(site)], capture_output=True, text=True, cwd=config.parent)


def test_the_site_builds_with_warnings_as_errors_and_covers_every_public_name(tmp_path):
    run = mkdocs(ROOT / "mkdocs.yml", tmp_path / "site")
    assert run.returncode == 0, run.stderr
    pages = {p: (tmp_path / "site" / "api" / p / "index.html").read_text()
             for p in ("oddswim", "gait", "structure", "cost", "connection", "certify", "optimal", "steer",
                       "synthesis", "plot", "paper", "reproduce", "core")}
    everything = "\n".join(pages.values())
    for name, _, _ in public_callables():
        assert name.rsplit(".", 1)[-1] in everything, name
    cli = (tmp_path / "site" / "cli" / "index.html").read_text()
    for command in ("detl", "sigma", "exact", "certify", "cycle", "reproduce", "optimise", "curvature", "cartan",
                    "synthesis"):
        # clap writes "Usage:", argparse (the Python subcommands) "usage:"
        assert f"sage: oddswim {command}" in cli or f"python -m oddswim {command}" in cli, command
    examples = (tmp_path / "site" / "examples" / "index.html").read_text()
    for path in (ROOT / "examples").glob("[a-z]*.py"):
        assert f"examples/{path.name}" in examples, path.name


def test_a_planted_warning_fails_the_build(tmp_path):
    # The same configuration over a copy of docs/ with one broken link: strict mode must refuse.
    shutil.copytree(ROOT / "docs", tmp_path / "docs")
    shutil.copy(ROOT / "mkdocs.yml", tmp_path / "mkdocs.yml")
    (tmp_path / "python").symlink_to(ROOT / "python")
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    page = tmp_path / "docs" / "index.md"
    missing = "nowhere" + ".md"  # spelled in parts, so that this file itself points nowhere
    page.write_text(page.read_text() + f"\nSee [a page that does not exist]({missing}).\n")
    run = mkdocs(tmp_path / "mkdocs.yml", tmp_path / "site")
    assert run.returncode != 0
    assert missing in run.stderr
