"""Imports between objnav_mj modules point one way: no cycle (imports inside functions count,
since a lazy import is still a dependency) and no module imports another's private name."""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "objnav_mj"


def _module_names() -> dict[str, Path]:
    """Dotted module name -> file, for every module of the package (packages by __init__)."""
    out = {}
    for path in sorted((ROOT / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _owner(name: str, modules: dict[str, Path]) -> str:
    """The longest known module that `name` (a module or a name inside one) lies in."""
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name


def imports_of(
    source: str, module: str, is_package: bool, modules: dict[str, Path]
) -> tuple[set[str], list[str]]:
    """(package modules `module` imports anywhere in `source`, `from m import _x` lines that
    take another module's private name)."""
    package = module if is_package else module.rpartition(".")[0]
    targets: set[str] = set()
    private: list[str] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            targets |= {
                _owner(a.name, modules) for a in node.names if a.name.split(".")[0] == PACKAGE
            }
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join(up + ([base] if base else []))
            if base.split(".")[0] != PACKAGE:
                continue
            for alias in node.names:
                full = f"{base}.{alias.name}"
                if full in modules:
                    targets.add(full)
                    continue
                targets.add(_owner(base, modules))
                if alias.name.startswith("_"):
                    private.append(f"{module}:{node.lineno}: from {base} import {alias.name}")
    targets.discard(module)
    targets.discard("")
    return targets, private


def _graph() -> tuple[nx.DiGraph, list[str]]:
    modules = _module_names()
    graph: nx.DiGraph = nx.DiGraph()
    private: list[str] = []
    for name, path in modules.items():
        graph.add_node(name)
        targets, bad = imports_of(path.read_text(), name, path.name == "__init__.py", modules)
        graph.add_edges_from((name, t) for t in targets)
        private += bad
    return graph, private


def test_the_walk_sees_function_level_relative_and_private_imports() -> None:
    modules = {
        m: Path() for m in ("objnav_mj.a", "objnav_mj.b", "objnav_mj.pkg", "objnav_mj.pkg.c")
    }
    source = (
        "from . import b\n"
        "def f():\n"
        "    from objnav_mj.pkg.c import _hidden\n"
        "    import objnav_mj.b.thing\n"
    )
    targets, private = imports_of(source, "objnav_mj.a", False, modules)
    assert targets == {"objnav_mj.b", "objnav_mj.pkg.c"}
    assert private == ["objnav_mj.a:3: from objnav_mj.pkg.c import _hidden"]


def test_no_import_cycle_between_package_modules() -> None:
    graph, _ = _graph()
    assert graph.number_of_edges() > 100  # the walk found the package's imports
    cycles = [sorted(c) for c in nx.strongly_connected_components(graph) if len(c) > 1]
    assert cycles == [], "import cycles (break them by moving the shared code down a level)"


def test_no_module_imports_another_modules_private_name() -> None:
    _, private = _graph()
    assert private == [], "make the name public in a lower module instead"


def test_the_simulator_never_imports_the_benchmark_layer() -> None:
    graph, _ = _graph()
    upward = sorted(
        (a, b)
        for a, b in graph.edges
        if a.startswith(f"{PACKAGE}.sim.") and b.startswith(f"{PACKAGE}.bench")
    )
    assert upward == []
