"""``stealthsim watch``: re-check, re-solve and re-draw a level every time it is saved.

:func:`stealthsim.api.watching.rebuild` handles one save (check, compile, exact search, optional
agent replay, picture or report) and returns what to print; :func:`watch_level` runs it on every
change that ``watchfiles`` reports for the file. Both are separate from the typer command so tests
can drive a save, or the real watcher loop with a ``stop_event``. Every file is written
atomically, so stopping at any moment (Ctrl-C) leaves the previous picture or the new one, never
half of one.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer

from stealthsim.api.watching import rebuild
from stealthsim.cli.app import app, err
from stealthsim.cli.options import output_option
from stealthsim.errors import StealthsimError


def watch_level(
    level: Path,
    on_save: Callable[[], Any],
    stop_event: Any = None,
    step_ms: int = 50,
) -> int:
    """Call ``on_save()`` each time ``level`` is written, until ``stop_event`` is set (or Ctrl-C).

    The folder is watched rather than the file, so an editor that saves by writing a new file and
    renaming it over the old one is seen too. Returns how many saves were handled.
    """
    import logging

    from watchfiles import Change, watch

    # watchfiles logs its own line on Ctrl-C; the command says "stopped watching" instead
    logging.getLogger("watchfiles.main").setLevel(logging.ERROR)
    target = level.resolve()

    def is_level(change: Change, path: str) -> bool:
        return Path(path) == target

    handled = 0
    for changes in watch(
        target.parent,
        watch_filter=is_level,
        stop_event=stop_event,
        step=step_ms,
        raise_interrupt=False,
        recursive=False,
    ):
        # a rename-over-save may report a delete and an add together: what counts is the end
        if any(change != Change.deleted for change, _ in changes) and target.exists():
            on_save()
            handled += 1
    return handled


@app.command()
def watch(
    level: Path = typer.Argument(..., help="Level file or Tiled map to watch.", show_default=False),
    output: Path = output_option("Picture to redraw on every save (png, svg or pdf)."),
    report_dir: Path = typer.Option(
        None,
        "--report",
        file_okay=False,
        metavar="DIR",
        help="Folder for an HTML report rewritten on every save.",
    ),
    agent: Path = typer.Option(
        None,
        "--agent",
        help="Trained model (or training folder) to replay; never retrained (default: the "
        "shipped first-time model).",
    ),
    runs: int = typer.Option(10, "--runs", min=1, max=1000, help="Agent runs per save."),
) -> None:
    """On every save: re-check LEVEL, print its problems, re-solve and redraw. Ctrl-C stops."""
    if not level.is_file():
        raise StealthsimError(f"{level}: no such file")
    from stealthsim.io import refuse_inputs_as_outputs

    refuse_inputs_as_outputs([("-o", output)], [level, *([agent] if agent else [])])
    from stealthsim.agent.shipped import models_or_shipped

    # no --agent: the shipped first-time model
    models: list[tuple[Path, Any]] = models_or_shipped(agent)

    def on_save() -> None:
        for line in rebuild(level, output, report_dir, models, runs).lines:
            err.print(line, markup=False, highlight=False, soft_wrap=True)

    try:
        on_save()
        err.print(f"watching {level} (Ctrl-C to stop)", highlight=False, soft_wrap=True)
        watch_level(level, on_save)
    except KeyboardInterrupt:  # mid-rebuild: every file is written atomically, nothing is half
        pass
    err.print("stopped watching", highlight=False)
