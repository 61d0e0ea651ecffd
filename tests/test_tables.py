"""The one markdown table writer and the one CSV writer: awkward cells survive both."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from stealthsim.tables import csv_text, csv_value, markdown_escape, markdown_table

AWKWARD = ["a|b", "one\ntwo", "c:\\dir\\x", "ends with \\", "a\\|b", 'say "hi", twice']


def _cells(markdown: str) -> list[list[str]]:
    """The table's body cells as a GitHub-flavoured markdown parser reads them."""
    markdown_it = pytest.importorskip("markdown_it")
    md = markdown_it.MarkdownIt("commonmark", {"html": True}).enable("table")
    rows: list[list[str]] = []
    tokens = md.parse(markdown)
    in_body = False
    for tok in tokens:
        if tok.type == "tbody_open":
            in_body = True
        elif tok.type == "tr_open" and in_body:
            rows.append([])
        elif tok.type == "inline" and in_body:
            # the cell's text as rendered: code and escapes resolved, <br> kept as a break
            text = "".join(
                "\n" if c.type == "html_inline" and c.content == "<br>" else c.content
                for c in tok.children or []
            )
            rows[-1].append(text)
    return rows


def test_markdown_cells_keep_pipes_backslashes_and_line_breaks():
    table = markdown_table(["cell", "next"], [[c, "z"] for c in AWKWARD])
    lines = table.splitlines()
    assert len(lines) == 2 + len(AWKWARD)  # one line per row: no cell broke its row
    assert lines[1] == "| --- | --- |"
    assert _cells(table) == [[c, "z"] for c in AWKWARD]  # every cell reads back as written


def test_markdown_escape_and_empty_cells():
    assert markdown_escape("a|b") == "a\\|b"
    assert markdown_escape("a\r\nb\rc\nd") == "a<br>b<br>c<br>d"
    assert markdown_escape("x\\") == "x\\\\"
    assert markdown_table(["a", "b"], [["1", ""], ["", None]], align=["left", "right"]) == (
        "| a | b |\n| --- | ---: |\n| 1 |   |\n|   |   |\n"
    )


def test_csv_quotes_what_needs_quoting_and_reads_back():
    text = csv_text(["cell", "n"], [[c, i] for i, c in enumerate(AWKWARD)])
    assert '"say ""hi"", twice"' in text  # a quote doubled inside a quoted cell
    back = list(csv.reader(io.StringIO(text)))
    assert back == [["cell", "n"], *([c, str(i)] for i, c in enumerate(AWKWARD))]


def test_csv_values_are_exact_and_plain():
    assert (
        csv_value(None) == ""
        and csv_value(True) == "true"
        and csv_value(np.bool_(False)) == "false"
    )
    assert csv_value(2 / 3) == "0.6666666666666666"  # every digit: a file for machines
    assert csv_value(np.float64(0.1)) == "0.1"
    assert csv_value([1, None, True]) == "1; ; true"
    assert csv_value({"a": 1}) == '{"a": 1}'
    # a row of one empty cell is quoted, so it is not read as a blank line
    assert csv_text(["x", "y"], [[1.5, None], [None]]) == 'x,y\n1.5,\n""\n'
