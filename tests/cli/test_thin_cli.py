"""The command line stays thin: parse, one library call, print (issue 19).

Read with ``ast`` (nothing is imported): no function of ``stealthsim/cli/`` is over
:data:`MAX_LINES` lines, and no cli module compares a method's name (it asks
:mod:`stealthsim.methods` instead). A function is counted whole, from its ``def`` line to its last
line, as a reviewer counts it: the signature with its typer options and the docstring too (the
options live in module constants, so a long option list is no excuse).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from conftest import REPO

from stealthsim.methods import NAMES

CLI = REPO / "stealthsim" / "cli"
MAX_LINES = 60


def _lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    """The whole function: signature, docstring and body (its decorators aside)."""
    return node.end_lineno - node.lineno + 1  # type: ignore[operator]


def _long_functions(source: str, limit: int = MAX_LINES) -> list[tuple[str, int]]:
    tree = ast.parse(source)
    return [
        (node.name, _lines(node))
        for node in ast.walk(tree)
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and _lines(node) > limit
    ]


def _name_comparisons(source: str) -> list[int]:
    """Lines comparing something with a method's name (``==``, ``!=``, ``in``, ``not in``)."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.Compare):
            continue
        operands = [node.left, *node.comparators]
        named = any(isinstance(o, ast.Constant) and o.value in NAMES for o in operands)
        if named and any(isinstance(op, (ast.Eq, ast.NotEq, ast.In, ast.NotIn)) for op in node.ops):
            found.append(node.lineno)
    return found


CLI_FILES = sorted(CLI.glob("*.py"))


@pytest.mark.parametrize("path", CLI_FILES, ids=lambda p: p.name)
def test_no_cli_function_is_over_60_lines(path: Path) -> None:
    assert _long_functions(path.read_text(encoding="utf-8")) == []


@pytest.mark.parametrize("path", CLI_FILES, ids=lambda p: p.name)
def test_no_cli_module_compares_method_names(path: Path) -> None:
    assert _name_comparisons(path.read_text(encoding="utf-8")) == []


def test_the_checks_can_fail() -> None:
    body = "\n".join(f"    x{i} = {i}" for i in range(57))
    assert _long_functions(f'def f():\n    """Doc."""\n{body}\n') == []  # 59 lines
    long_signature = "def f(\n" + "".join(f"    a{i}: int = 0,\n" for i in range(3)) + "):\n"
    assert _long_functions(f'{long_signature}    """Doc."""\n{body}\n') == [("f", 63)]
    assert _long_functions(f'def f():\n    """Doc."""\n{body}\n    y = 1\n    z = 2\n') == [
        ("f", 61)
    ]
    assert _name_comparisons('if method == "rrt":\n    pass\n') == [1]
    assert _name_comparisons('if "qcon" in methods:\n    pass\n') == [1]
    assert _name_comparisons('solve("optimal", world)\n') == []
