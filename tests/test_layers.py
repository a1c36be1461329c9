"""The house's layering, from the sources: no module of the Rust core or the Python package
imports one that imports it back (no cycle), and the certificate's checker does not depend on
the search it checks. docs/architecture.md draws the layers these tests hold the code to."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORE = ROOT / "crates" / "oddswim-core" / "src"
PACKAGE = ROOT / "python" / "oddswim"


def rust_modules(src: Path) -> dict:
    """{module path: source text}: src/a.rs is "a", src/a/mod.rs is "a", src/a/b.rs is "a::b"."""
    out = {}
    for f in src.rglob("*.rs"):
        parts = list(f.relative_to(src).with_suffix("").parts)
        if parts == ["lib"]:
            continue
        if parts[-1] == "mod":
            parts = parts[:-1]
        out["::".join(parts)] = f.read_text()
    return out


def code_only(text: str) -> str:
    """Rust source without comments and without its #[cfg(test)] module (tests may look anywhere)."""
    text = re.sub(r"//[^\n]*", "", text)
    return text.split("#[cfg(test)]")[0]


def rust_graph(modules: dict) -> dict:
    """Edges between modules: crate::x[::y] names module x (or x::y when that is one), and in a
    folder module super::y names its sibling y. A folder's mod.rs is its facade (it re-exports its
    children), so its edges to its own children are not dependencies."""
    edges = {m: set() for m in modules}
    for m, text in modules.items():
        code = code_only(text)
        parent = m.rsplit("::", 1)[0] if "::" in m else None
        for path in re.findall(r"crate::([a-z_]+(?:::[a-z_]+)?)", code):
            target = path if path in modules else path.split("::")[0]
            if target in modules and target != m and not (parent is None and target.startswith(m + "::")):
                edges[m].add(target)
        if parent is not None:
            for sibling in re.findall(r"super::([a-z_]+)", code):
                if f"{parent}::{sibling}" in modules:
                    edges[m].add(f"{parent}::{sibling}")
    return edges


def cycle(edges: dict):
    """A cycle of the graph as a list of nodes, or None."""
    state, stack = {}, []

    def visit(n):
        state[n] = "open"
        stack.append(n)
        for t in sorted(edges.get(n, ())):
            if state.get(t) == "open":
                return stack[stack.index(t):] + [t]
            if t not in state:
                found = visit(t)
                if found:
                    return found
        stack.pop()
        state[n] = "done"
        return None

    for n in sorted(edges):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def reachable(edges: dict, start: str) -> set:
    seen, todo = set(), [start]
    while todo:
        for t in edges.get(todo.pop(), ()):
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


def test_the_cycle_finder_finds_a_planted_cycle():
    assert cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    planted = {"x": "use crate::y::Thing;", "y": "use crate::x::Other;"}
    assert cycle(rust_graph(planted)) is not None


def test_the_rust_core_has_no_cycle():
    modules = rust_modules(CORE)
    assert {"jet", "certify::verify", "certify::search", "field_kernel::series", "detl_kernel"} <= set(modules)
    edges = rust_graph(modules)
    assert sum(len(e) for e in edges.values()) > 50  # the graph is read, not empty
    assert cycle(edges) is None, " -> ".join(cycle(edges))


def test_the_checker_does_not_depend_on_the_search():
    edges = rust_graph(rust_modules(CORE))
    below = reachable(edges, "certify::verify")
    assert {"certify::enclosure", "certify::certificate"} <= below
    assert not below & {"certify::search", "certify::minors", "certify::range"}, sorted(below)


def test_the_fast_paths_sit_on_the_field_kernel():
    edges = rust_graph(rust_modules(CORE))
    for fast in ("detl_kernel", "family_kernel", "simulate"):
        assert "field_kernel" in edges[fast] or any(e.startswith("field_kernel::") for e in edges[fast]), fast
    assert not reachable(edges, "field_kernel") & {"detl_kernel", "family_kernel", "simulate"}


def python_graph() -> dict:
    """Edges between the package's modules from their imports. A package's __init__ that imports
    its submodules at its end, to offer them as attributes, is a facade: those trailing imports
    are left out (the submodules import the package for what it defines above them)."""
    names = {}
    # The extension is a module too (its stub stands for it): importing it is no edge to the
    # package's __init__.
    extensions = {"oddswim." + f.stem for f in PACKAGE.glob("*.pyi")}
    for f in PACKAGE.rglob("*.py"):
        rel = f.relative_to(PACKAGE).with_suffix("").parts
        mod = ".".join(("oddswim",) + (rel[:-1] if rel[-1] == "__init__" else rel))
        names[mod] = f
    edges = {m: set() for m in names}
    for mod, f in names.items():
        tree = ast.parse(f.read_text())
        package = mod if f.name == "__init__.py" else mod.rsplit(".", 1)[0]
        body = tree.body
        if f.name == "__init__.py":
            # Drop the trailing run of facade imports of its own submodules.
            while body and isinstance(body[-1], ast.ImportFrom) and body[-1].level == 1 and body[-1].module is None:
                body = body[:-1]
        for node in ast.walk(ast.Module(body=body, type_ignores=[])):
            if isinstance(node, ast.ImportFrom):
                base = package
                for _ in range(max(0, node.level - 1)):
                    base = base.rsplit(".", 1)[0]
                target = (base + "." + node.module if node.module else base) if node.level else (node.module or "")
                submodules = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in names
                              or f"{target}.{a.name}" in extensions]
                # `from . import x` of submodules only is no edge to the package itself.
                candidates = submodules if len(submodules) == len(node.names) else [target] + submodules
            elif isinstance(node, ast.Import):
                candidates = [a.name for a in node.names]
            else:
                continue
            for c in candidates:
                if c in names and c != mod:
                    edges[mod].add(c)
    return edges


#: Arrows that run back up on purpose, each with its reason. Swimmer.certify is a convenience
#: that forwards to oddswim.certify.certify, importing it when called (both are loaded by then).
UPWARD = {("oddswim", "oddswim.certify")}


def test_the_python_package_has_no_cycle():
    edges = python_graph()
    for a, b in UPWARD:
        assert b in edges[a], f"{a} -> {b} is listed as running up but is no longer there: drop it"
        edges[a].discard(b)
    assert {"oddswim", "oddswim.certify", "oddswim.report", "oddswim.report.energy"} <= set(edges)
    assert sum(len(e) for e in edges.values()) > 20
    assert cycle(edges) is None, " -> ".join(cycle(edges))
