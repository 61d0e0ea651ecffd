"""The output options every command shares, defined once, and :func:`emit`, which prints results.

One meaning per spelling, in every command (as sqlite-utils defines its output options once):

* ``--format table|csv|json|markdown`` on each command that prints a results table; ``--json``
  is a flag, shorthand for ``--format json``. Markdown is a GitHub table (what a CI job posts on
  a pull request), CSV one header row and one row per result.
* ``-o/--output FILE`` is always a file, ``--out DIR`` always a folder, with no short form.

Results go to stdout; progress and notes go to stderr (:data:`stealthsim.cli.app.err`).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import out, print_table
from stealthsim.cli.text import plain
from stealthsim.errors import StealthsimError


class Format(str, Enum):
    """How a command prints its results on stdout."""

    table = "table"
    csv = "csv"
    json = "json"
    markdown = "markdown"


def format_option() -> Any:
    """``--format table|csv|json|markdown`` (default: table)."""
    return typer.Option(
        None,
        "--format",
        case_sensitive=False,
        help="How to print the results on stdout: table (the default), csv, json or markdown "
        "(a GitHub table).",
        show_default=False,
    )


def json_option() -> Any:
    """``--json``: a flag, the same as ``--format json``."""
    return typer.Option(
        False, "--json", help="Print the results as JSON on stdout (the same as --format json)."
    )


def json_lines_option() -> Any:
    """``--json-lines``: JSON with one compact object per line, for streaming (``jq -c``)."""
    return typer.Option(
        False,
        "--json-lines",
        help="Print the results as JSON Lines on stdout: one object per line, for streaming.",
    )


def output_option(help: str, default: Any = None) -> Any:
    """``-o/--output FILE``: always a file, never a folder."""
    return typer.Option(
        default, "--output", "-o", dir_okay=False, metavar="FILE", help=help, show_default=False
    )


def out_dir_option(help: str, required: bool = False) -> Any:
    """``--out DIR``: always a folder; it has no short form (``-o`` is a file)."""
    return typer.Option(
        ... if required else None,
        "--out",
        file_okay=False,
        metavar="DIR",
        help=help,
        show_default=False,
    )


def resolve_format(fmt: Format | str | None, as_json: bool) -> Format:
    """The format chosen by ``--format`` and ``--json`` (table when neither is given)."""
    chosen = Format(fmt.value if isinstance(fmt, Format) else fmt) if fmt is not None else None
    if as_json and chosen not in (None, Format.json):
        raise StealthsimError(
            f"--json means --format json; it cannot go with --format {chosen.value}"
        )
    if as_json:
        return Format.json
    return chosen or Format.table


@dataclass(frozen=True)
class Column:
    """One column of a results table.

    ``key`` picks the value from a row (CSV prints it as it is); ``show`` turns it into the text
    of the table and the markdown (default: numbers to 3 significant digits, ``None`` as ``-``);
    ``rich`` may add colour in the terminal table only.
    """

    key: str
    header: str
    show: Callable[[Any], str] | None = None
    rich: Callable[[Any], str] | None = None
    justify: str = "right"

    def text(self, row: dict[str, Any]) -> str:
        """The plain text of this column's value in ``row`` (``show``, else :func:`cell`)."""
        value = row.get(self.key)
        return self.show(value) if self.show is not None else cell(value)


#: Method columns (:attr:`stealthsim.methods.Method.columns`) whose cells are words, not numbers:
#: left-aligned in the table and the markdown.
TEXT_COLUMNS = frozenset({"verdict"})


def method_column(key: str, header: str) -> Column:
    """The table column of one of a method's own columns (words left, numbers right)."""
    return Column(key, header, justify="left" if key in TEXT_COLUMNS else "right")


def cell(value: Any) -> str:
    """The plain text of a value: ``-`` for none, 3 significant digits for a float."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.3g}"
    return str(value)


def emit(
    rows: Sequence[dict[str, Any]],
    columns: Sequence[Column],
    fmt: Format,
    *,
    document: Any = None,
    title: str | None = None,
    caption: str | None = None,
    json_lines: bool = False,
) -> None:
    """Print results on stdout in ``fmt``.

    Parameters
    ----------
    rows
        One dict per result row; ``columns`` pick and show their values.
    columns
        The table's columns, in order.
    fmt
        table (rich, full width outside a terminal), csv, json or markdown.
    document
        What ``json`` prints (default: ``rows``); with ``json_lines``, a list printed one
        compact object per line.
    title, caption
        Above and below the table (markdown: a bold line above, an italic one below).
    """
    if fmt is Format.json:
        doc = rows if document is None else document
        if json_lines:
            text = "".join(json.dumps(item, allow_nan=False) + "\n" for item in doc)
        else:
            text = json.dumps(doc, indent=2, allow_nan=False) + "\n"
        _write(text)
    elif fmt is Format.csv:
        from stealthsim.tables import csv_text

        _write(
            csv_text([c.key for c in columns], ([row.get(c.key) for c in columns] for row in rows))
        )
    elif fmt is Format.markdown:
        _write(markdown(rows, columns, title=title, caption=caption))
    else:
        from rich.table import Table

        from stealthsim.cli.text import markup as escape  # names from files: plain, visible text

        table = Table(title=title, caption=caption, title_justify="left")
        for c in columns:
            table.add_column(escape(c.header), justify=c.justify, overflow="fold")  # type: ignore[arg-type]
        for row in rows:
            table.add_row(
                *(c.rich(row.get(c.key)) if c.rich else escape(c.text(row)) for c in columns)
            )
        print_table(table)


def markdown(
    rows: Sequence[dict[str, Any]],
    columns: Sequence[Column],
    *,
    title: str | None = None,
    caption: str | None = None,
) -> str:
    """A GitHub table of ``rows`` through the one markdown writer (:mod:`stealthsim.tables`)."""
    from stealthsim.tables import markdown_escape, markdown_table

    def visible(text: str) -> str:  # control characters shown, line breaks kept (as <br>)
        return "\n".join(plain(part) for part in text.splitlines() or [""])

    table = markdown_table(
        [visible(c.header) for c in columns],
        ([visible(c.text(row)) for c in columns] for row in rows),
        ["right" if c.justify == "right" else "left" for c in columns],
    )
    head = f"**{markdown_escape(visible(title))}**\n\n" if title else ""
    tail = f"\n_{markdown_escape(visible(caption))}_\n" if caption else ""
    return head + table + tail


def _write(text: str) -> None:
    out.file.write(text)
    out.file.flush()


def write_output(path: Path | None, document: Any) -> None:
    """Write the full results JSON to ``-o FILE`` atomically (nothing without ``-o``)."""
    if path is None:
        return
    from stealthsim.cli.app import err
    from stealthsim.io import write_json

    write_json(path, document)
    err.print(f"wrote {path}", highlight=False, soft_wrap=True)
