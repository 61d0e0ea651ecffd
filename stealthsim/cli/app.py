"""The typer application object and what every command shares (consoles, output helpers).

Command modules (``stealthsim.cli.level``, ``.agent``, ...) register on :data:`app`; human text goes
to stderr through :data:`err` so that ``--json`` output on stdout stays parseable.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer
from rich.console import Console

import stealthsim

app = typer.Typer(
    name="stealthsim",
    help="Level analysis for stealth games: compile levels, simulate players, measure risk.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)

#: Tables and progress for humans (stderr keeps stdout clean for --json).
err = Console(stderr=True)
#: Machine-readable output only.
out = Console(highlight=False, soft_wrap=True)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"stealthsim {stealthsim.__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
    debug: bool = typer.Option(False, "--debug", help="Show full tracebacks with locals on bugs."),
) -> None:
    """Level analysis for stealth games."""
    state["debug"] = debug


state: dict[str, Any] = {"debug": False}


def note_interrupt(message: str) -> None:
    """The one line printed instead of ``interrupted`` if the command is interrupted now."""
    state["interrupted"] = message


def print_table(table: Any) -> None:
    """A result table on stdout (results go to stdout, progress and notes to stderr).

    In a terminal it fits the window; anywhere else (a file, a pipe, a CI log) it is printed at
    its full width, so no cell is ever cut to ``0.002…`` and no file name wraps.
    """
    if out.is_terminal:
        out.print(table)
    else:
        Console(file=out.file, width=10_000, highlight=False, color_system=None).print(table)


def load_world(path: Path) -> Any:
    """A compiled world (``.npz``) or a level file (YAML, compiled now)."""
    from stealthsim.api.levels import load_world as _load

    return _load(path)
