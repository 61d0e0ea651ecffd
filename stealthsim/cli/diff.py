"""``stealthsim diff OLD NEW --out DIR``: two versions of one level, side by side."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import typer

from stealthsim.cli.app import app, err, print_table
from stealthsim.cli.batch import (
    _CACHE_DIR,
    _METHODS,
    _MODEL,
    _NO_CACHE,
    _RRT_ITERATIONS,
    _RUNS,
    _cache,
    _prepare,
    _print_rows,
)
from stealthsim.cli.options import out_dir_option, resolve_format
from stealthsim.errors import StealthsimError

_FORMATS = ("table", "csv", "json", "markdown")


@app.command()
def diff(
    old: Path = typer.Argument(..., help="The level before the change.", show_default=False),
    new: Path = typer.Argument(..., help="The level after the change.", show_default=False),
    out_dir: Path = out_dir_option("Folder for diff.png, diff.json and diff.md.", required=True),
    methods: str = _METHODS,
    model: Path = _MODEL,
    runs: int = _RUNS,
    rrt_iterations: int = _RRT_ITERATIONS,
    workers: int = typer.Option(
        1, "--workers", "-j", help="Local worker processes (1 runs in this process)."
    ),
    no_cache: bool = _NO_CACHE,
    cache_dir: Path = _CACHE_DIR,
    fmt: str = typer.Option(
        None, "--format", help="table, csv, json or markdown (stdout; default: table)."
    ),
    as_json: bool = typer.Option(False, "--json", help="The figure table as JSON on stdout."),
) -> None:
    """Compare two versions of a level.

    A side-by-side picture with the changed cells marked and each version's optimal path, and
    the figures of both (what changed, beyond noise).
    """
    from stealthsim.batch import make_executor
    from stealthsim.diff import diff_levels, write_diff

    if fmt is not None and fmt not in _FORMATS:
        raise StealthsimError(f"--format must be one of {', '.join(_FORMATS)}, not {fmt!r}")
    fmt = resolve_format(fmt, as_json).value  # --json with --format csv: one line, as elsewhere
    chosen, options, blob = _prepare(methods, model, runs, rrt_iterations)
    with make_executor(workers) as executor:
        result = diff_levels(
            old, new, chosen, options, executor, cache=_cache(no_cache, cache_dir), model=blob
        )
    written = write_diff(result, out_dir)
    headers, rows = result.figure_rows()
    if fmt == "table":
        from rich.markup import escape
        from rich.table import Table

        table = Table(title=f"stealthsim diff: {escape(result.new_summary['level'])}")
        for h in headers:
            table.add_column(h, justify="left" if h == "figure" else "right")
        for row in rows:
            table.add_row(*(escape(c) for c in row))
        print_table(table)
    elif fmt == "markdown":
        sys.stdout.write(result.to_markdown())
    elif fmt == "json":
        sys.stdout.write(json.dumps(result.to_dict(), indent=2) + "\n")
    else:
        _print_rows(headers, rows, fmt=fmt, document=None)
    err.print(f"changed cells: {result.cells_line()}", highlight=False)
    err.print(f"wrote {', '.join(p.name for p in written)} to {out_dir}/", highlight=False)
