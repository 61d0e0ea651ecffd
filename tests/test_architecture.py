"""The package's shape, as a test: ordered layers of rooms, and each heavy library in its one room.

A room is a top-level module or subpackage of ``stealthsim`` (``world``, ``render``, ``sweep``).
:data:`LAYERS` lists them once, from the floor up; every import of a module, at module level or
inside a function (a lazy import is still a dependency), absolute or relative, must point into
its own room or into a room further down the list. So the rooms form no cycle, and a room's
place in the list says what it may use. The imports are read from the source with ``ast``
(nothing is imported); one under ``if TYPE_CHECKING:`` counts too, since it names a dependency
of the annotations. docs/architecture.md draws the same list; this test keeps the drawing true.
"""

from __future__ import annotations

import ast
import textwrap
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import pytest
from conftest import REPO

PACKAGE = REPO / "stealthsim"

#: The rooms, from the floor up. A module imports only its own room and the rooms before it.
#: A new room goes in at the height of what it uses; the package itself (``stealthsim``, the
#: re-exports of its ``__init__``) stands above them all.
LAYERS: tuple[str, ...] = (
    # the floor: the one user error, integer codes, seeds, atomic files, intervals
    "errors",
    "jitcache",
    "interrupts",
    "kernels",
    "constants",
    "seeding",
    "io",
    "intervals",
    "tables",
    # the pipeline: level file -> World -> trajectories -> metrics -> pictures
    "level",
    "world",
    "trajectory",
    "metrics",
    "render",
    # what moves through a World: the exact search and RRT, the learning agent, the registry
    "planners",
    "agent",
    "methods",
    # built on the methods: generated levels, the Gymnasium env, jobs over many levels
    "generate",
    "envs",
    "batch",
    "bench",
    # the applications
    "diff",
    "sweep",
    "interactive",
    "report",
    "api",
    "cli",
    # ``python -m stealthsim``: the command line
    "__main__",
)

#: third-party library -> the only room allowed to import it at all
LIBRARY_ROOMS = {
    "typer": "cli",
    "rich": "cli",
    "matplotlib": "render",
    "gymnasium": "envs",
}


@dataclass(frozen=True)
class Edge:
    """One import: ``src`` (a module) names ``dst`` (a module of the package, or a library)."""

    src: str
    dst: str
    line: int
    lazy: bool

    def __str__(self) -> str:
        where = "inside a function" if self.lazy else "at module level"
        return f"{self.src} -> {self.dst} (line {self.line}, {where})"


def _modules(package: Path) -> dict[str, Path]:
    mods = {}
    for path in sorted(package.rglob("*.py")):
        parts = path.relative_to(package.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        mods[name] = path
    return mods


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports(tree: ast.Module) -> list[tuple[ast.Import | ast.ImportFrom, bool]]:
    """Every import statement with whether it is lazy (inside a function or class body)."""
    found: list[tuple[ast.Import | ast.ImportFrom, bool]] = []
    stack: list[tuple[ast.AST, bool]] = [(tree, False)]
    while stack:
        node, lazy = stack.pop()
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            found.append((node, lazy))
            continue
        inner = lazy or isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
        if isinstance(node, ast.If) and _is_type_checking(node):
            inner = True  # not run at import time, but still a dependency
        stack.extend((child, inner) for child in ast.iter_child_nodes(node))
    return sorted(found, key=lambda f: f[0].lineno)


def _targets(
    node: ast.Import | ast.ImportFrom, name: str, is_pkg: bool, mods: dict[str, Path]
) -> list[str]:
    """The modules an import statement names: a package's own, or a library's top name.

    ``from P import x`` names ``P.x`` when that is a module, else ``P``; relative imports
    (``from . import x``, ``from ..world import World``) are resolved against ``name``.
    """
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:
        base = name.split(".") if is_pkg else name.split(".")[:-1]
        base = base[: len(base) - node.level + 1]
        module = ".".join(base + ([node.module] if node.module else []))
    else:
        module = node.module or ""
    named = [f"{module}.{a.name}" if f"{module}.{a.name}" in mods else module for a in node.names]
    return list(dict.fromkeys(named))


def _edges(package: Path) -> list[Edge]:
    """Every import of every module of ``package``, with its line and whether it is lazy.

    A bare ``import stealthsim`` is left out: modules do it to read ``__version__``, and Python
    runs the package's ``__init__`` before any module of it anyway, so it adds no dependency.
    """
    root = package.name
    mods = _modules(package)
    edges = []
    for name, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node, lazy in _imports(tree):
            if isinstance(node, ast.Import) and [a.name for a in node.names] == [root]:
                continue
            for target in _targets(node, name, path.name == "__init__.py", mods):
                if target != name:
                    edges.append(Edge(name, target, node.lineno, lazy))
    return edges


def room_of(module: str) -> str:
    """``stealthsim.world.checks`` -> ``world``; the package itself is the room ``stealthsim``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def layer_violations(edges: list[Edge], layers: tuple[str, ...], root: str) -> list[str]:
    """Each import that points up or sideways into another room, and each room not in ``layers``.

    The package itself (``root``, its ``__init__``) is above every room.
    """
    rank = {room: i for i, room in enumerate(layers)}
    rank[root] = len(layers)
    out = []
    rooms = {room_of(e.src) for e in edges} | {
        room_of(e.dst) for e in edges if e.dst.split(".")[0] == root
    }
    out += [f"room {r!r} is not in LAYERS: add it at its height" for r in sorted(rooms - set(rank))]
    for e in edges:
        if e.dst.split(".")[0] != root:
            continue  # a library
        src, dst = room_of(e.src), room_of(e.dst)
        if src == dst or src not in rank or dst not in rank:
            continue
        if rank[dst] >= rank[src]:
            way = "sideways" if rank[dst] == rank[src] else "up"
            out.append(f"{e} imports {way}: room {src!r} is below room {dst!r} in LAYERS")
    return out


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one node (Tarjan)."""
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


def _graph(edges: list[Edge], *, lazy: bool, rooms: bool) -> dict[str, set[str]]:
    """The package's own import graph, of modules or of rooms, with or without lazy imports."""
    graph: dict[str, set[str]] = defaultdict(set)
    for e in edges:
        if e.dst.split(".")[0] != PACKAGE.name or (e.lazy and not lazy):
            continue
        src, dst = (room_of(e.src), room_of(e.dst)) if rooms else (e.src, e.dst)
        if src != dst and dst != PACKAGE.name:
            graph[src].add(dst)
    return graph


EDGES = _edges(PACKAGE)


def test_every_import_points_down_the_layers():
    """Module level and inside functions alike: the rooms are ordered, nothing imports up."""
    assert layer_violations(EDGES, LAYERS, PACKAGE.name) == []


def test_no_import_cycles_between_rooms_counting_lazy_imports():
    assert _cycles(_graph(EDGES, lazy=True, rooms=True)) == []


def test_no_module_import_cycles_at_import_time():
    assert _cycles(_graph(EDGES, lazy=False, rooms=False)) == []


@pytest.mark.parametrize("library", sorted(LIBRARY_ROOMS))
def test_heavy_libraries_stay_in_their_room(library):
    room = LIBRARY_ROOMS[library]
    users = sorted({e.src for e in EDGES if e.dst == library or e.dst.startswith(library + ".")})
    assert users, f"nothing imports {library}: the rule would pass vacuously"
    assert [u for u in users if room_of(u) != room] == []


# -- the checker itself, on a tiny package that breaks the rules ----------------------------------
def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    pkg = tmp_path / "stealthsim"
    for rel, text in files.items():
        path = pkg / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text), encoding="utf-8")
    return pkg


def test_the_checker_finds_a_lazy_upward_import_and_a_relative_one(tmp_path):
    pkg = _package(
        tmp_path,
        {
            "__init__.py": "from stealthsim.top import run\n",
            "floor.py": """
                import stealthsim

                def helper():
                    from stealthsim.top import run  # lazy, and up
                """,
            "mid/__init__.py": "",
            "mid/a.py": "from . import b\nfrom ..floor import helper\n",
            "mid/b.py": "def f():\n    from .. import top\n",
            "top.py": "from stealthsim.mid import a\n\ndef run():\n    pass\n",
        },
    )
    edges = _edges(pkg)
    assert "stealthsim.mid.a -> stealthsim.mid.b (line 1, at module level)" in map(str, edges)
    found = layer_violations(edges, ("floor", "mid", "top"), "stealthsim")
    assert found == [
        "stealthsim.floor -> stealthsim.top (line 5, inside a function) imports up: "
        "room 'floor' is below room 'top' in LAYERS",
        "stealthsim.mid.b -> stealthsim.top (line 2, inside a function) imports up: "
        "room 'mid' is below room 'top' in LAYERS",
    ]
    assert layer_violations(edges, ("floor", "top", "mid"), "stealthsim") == [
        found[0],
        "stealthsim.top -> stealthsim.mid.a (line 1, at module level) imports up: "
        "room 'top' is below room 'mid' in LAYERS",
    ]
    # the lazy edge closes a cycle of rooms that the module-level imports alone do not show
    assert _cycles(_graph(edges, lazy=True, rooms=True)) == [["floor", "mid", "top"]]
    assert _cycles(_graph(edges, lazy=False, rooms=True)) == []


def test_the_checker_names_a_room_missing_from_the_layers(tmp_path):
    pkg = _package(tmp_path, {"__init__.py": "", "a.py": "", "b.py": "from stealthsim import a\n"})
    assert layer_violations(_edges(pkg), ("a",), "stealthsim") == [
        "room 'b' is not in LAYERS: add it at its height"
    ]
    assert layer_violations(_edges(pkg), ("a", "b"), "stealthsim") == []


def test_the_real_package_has_lazy_edges_to_check():
    """The lazy imports are read (a checker that skipped them would pass vacuously)."""
    lazy = [e for e in EDGES if e.lazy and e.dst.startswith("stealthsim.")]
    assert len(lazy) > 50
    assert any(str(e).startswith("stealthsim.cli.") for e in lazy)
