"""docs/api.md's first python block runs as written (from the repository root)."""

from __future__ import annotations

import re

from conftest import REPO


def _first_python_block(text: str) -> str:
    match = re.search(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert match, "docs/api.md has no python block"
    return match.group(1)


def test_the_first_example_of_docs_api_runs(monkeypatch, capsys) -> None:
    code = _first_python_block((REPO / "docs" / "api.md").read_text(encoding="utf-8"))
    monkeypatch.chdir(REPO)  # the example names levels from the repository root
    exec(compile(code, "docs/api.md", "exec"), {"__name__": "docs_api"})
    printed = capsys.readouterr().out.splitlines()
    assert printed[0] == "True 51"
    assert [line.split()[0] for line in printed[1:4]] == ["optimal", "rrt", "qcon"]
    from stealthsim.metrics.verdict import KINDS

    assert printed[4] in KINDS  # QCON's verdict on its own number
    assert printed[5].startswith("0 [")


def test_the_block_finder_takes_the_first_block() -> None:
    text = "x\n```python\na = 1\n```\n```python\nb = 2\n```\n"
    assert _first_python_block(text) == "a = 1\n"
