"""The package's shape, as a test: no import cycles, and each heavy library stays in its one room.

The import graph is read from the source with ``ast`` (nothing is imported), at module level:
an import inside a function is a deliberate lazy edge and is allowed to point back up, and an
import under ``if TYPE_CHECKING:`` is for annotations only. docs/architecture.md draws the same
graph; this test is what keeps the drawing true.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import pytest
from conftest import REPO

PACKAGE = REPO / "stealthsim"

#: third-party library -> the only package (prefix) allowed to import it at all
ROOMS = {
    "typer": "stealthsim.cli",
    "rich": "stealthsim.cli",
    "matplotlib": "stealthsim.render",
    "gymnasium": "stealthsim.envs",
}


def _modules() -> dict[str, Path]:
    mods = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        mods[name] = path
    return mods


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _top_level_imports(tree: ast.Module) -> list[ast.Import | ast.ImportFrom]:
    """Imports run when the module is imported: the body, its try/if blocks, not functions."""
    found: list[ast.Import | ast.ImportFrom] = []
    stack: list[ast.stmt] = list(tree.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            found.append(node)
        elif isinstance(node, ast.If) and not _is_type_checking(node):
            stack.extend(node.body + node.orelse)
        elif isinstance(node, ast.Try):
            stack.extend(node.body + node.orelse + node.finalbody)
            for handler in node.handlers:
                stack.extend(handler.body)
    return found


def _all_imports(tree: ast.Module) -> list[ast.Import | ast.ImportFrom]:
    return [n for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))]


def _targets(node: ast.Import | ast.ImportFrom, name: str, is_pkg: bool) -> list[str]:
    """Absolute module names an import statement names (modules of stealthsim or third party)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:
        base = name.split(".") if is_pkg else name.split(".")[:-1]
        base = base[: len(base) - node.level + 1]
        module = ".".join(base + ([node.module] if node.module else []))
    else:
        module = node.module or ""
    return [module] + [f"{module}.{a.name}" for a in node.names]


def _graph(top_level: bool) -> dict[str, set[str]]:
    mods = _modules()
    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        nodes = _top_level_imports(tree) if top_level else _all_imports(tree)
        for node in nodes:
            for target in _targets(node, name, path.name == "__init__.py"):
                if target in mods and target != name:
                    graph[name].add(target)
                elif not target.startswith("stealthsim"):
                    graph[name].add(target)
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative enough here)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if not w.startswith("stealthsim"):
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def _package_edges(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """Module edges folded onto rooms (``stealthsim.X``), ignoring a package's own __init__."""

    def room(m: str) -> str:
        return ".".join(m.split(".")[:2])

    folded: dict[str, set[str]] = defaultdict(set)
    for src, dsts in graph.items():
        for dst in dsts:
            if dst.startswith("stealthsim.") and room(dst) != room(src) and dst != "stealthsim":
                folded[room(src)].add(room(dst))
    return folded


def test_no_module_import_cycles():
    assert _cycles(_graph(top_level=True)) == []


def test_no_import_cycles_between_rooms():
    """Rooms (top-level modules and subpackages) form a DAG at import time."""
    assert _cycles(_package_edges(_graph(top_level=True))) == []


@pytest.mark.parametrize("library", sorted(ROOMS))
def test_heavy_libraries_stay_in_their_room(library):
    room = ROOMS[library]
    users = sorted(
        name
        for name, targets in _graph(top_level=False).items()
        if any(t == library or t.startswith(library + ".") for t in targets)
    )
    assert users, f"nothing imports {library}: the rule would pass vacuously"
    assert [u for u in users if not (u == room or u.startswith(room + "."))] == []


def test_the_cycle_finder_finds_a_cycle():
    graph = {
        "stealthsim.a": {"stealthsim.b"},
        "stealthsim.b": {"stealthsim.a"},
        "stealthsim.c": set(),
    }
    assert _cycles(graph) == [["stealthsim.a", "stealthsim.b"]]
