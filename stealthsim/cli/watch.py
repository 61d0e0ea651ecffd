"""``stealthsim watch``: re-check, re-solve and re-draw a level every time it is saved.

:func:`rebuild` handles one save (check, compile, exact search, optional agent replay, picture or
report) and returns what to print; :func:`watch_level` runs it on every change that
``watchfiles`` reports for the file. Both are separate from the typer command so tests can drive a
save, or the real watcher loop with a ``stop_event``. Every file is written atomically, so stopping
at any moment (Ctrl-C) leaves the previous picture or the new one, never half of one.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err
from stealthsim.cli.options import output_option
from stealthsim.errors import LevelError, StealthsimError


@dataclass
class BuildResult:
    """What one save gave.

    Attributes
    ----------
    ok
        The level is valid (and the outputs were written).
    lines
        One-liners to print: the problems, or the warnings and a summary.
    solvable, optimal_steps
        The exact search's verdict (``None`` when the level is invalid).
    written
        The files written.
    """

    ok: bool
    lines: list[str] = field(default_factory=list)
    solvable: bool | None = None
    optimal_steps: int | None = None
    written: list[Path] = field(default_factory=list)


def rebuild(
    level: Path,
    picture: Path | None = None,
    report_dir: Path | None = None,
    models: Sequence[tuple[Path, Any]] = (),
    runs: int = 10,
) -> BuildResult:
    """Check ``level`` and, when it is valid, solve it and write the picture and/or the report.

    Parameters
    ----------
    level
        A level file or Tiled map.
    picture
        PNG/SVG/PDF to draw the level and its optimal path into (the title gives the verdict).
    report_dir
        Folder for the HTML report (the exact search's path, and the agent's runs), no animation.
    models
        Trained models (``load_models``) to replay ``runs`` times each; never trained here.
    runs
        Agent runs per model, entering at phases spread over the enemies' cycle.

    Returns
    -------
    BuildResult
        A broken level is a result (``ok=False`` and its problems), not an exception.
    """
    from stealthsim.level.loader import read_source
    from stealthsim.planners.search import plan_optimal
    from stealthsim.world.compile import check_source, compile_level

    began = time.perf_counter()
    warnings: list[Any] = []
    try:
        source = read_source(level)
        lvl = check_source(source, warnings)
        world = compile_level(lvl, source)
    except LevelError as exc:
        return BuildResult(False, [str(p) for p in exc.problems])
    except StealthsimError as exc:
        return BuildResult(False, [f"error: {line}" for line in str(exc).splitlines()])
    lines = [str(w) for w in warnings]
    result = plan_optimal(world)
    if result.solvable:
        verdict = f"solvable, optimal {result.optimal_steps} steps"
        title = f"{world.name}: optimal {result.optimal_steps} steps"
    else:
        verdict = f"unsolvable within {world.horizon} steps"
        title = f"{world.name}: no unseen path within {world.horizon} steps"
    paths = [result.to_trajectory(world.name)] if result.solvable else []
    agent = ""
    if models:
        from stealthsim.agent import simulate

        runs_done = [t for _, m in models for t in simulate(m, world, runs=runs)]
        wins = sum(t.success for t in runs_done)
        agent = f"; agent {wins}/{len(runs_done)} runs reach the goal"
        paths += runs_done
    out = BuildResult(True, lines, result.solvable, result.optimal_steps)
    try:
        if picture is not None:
            from stealthsim import render

            fig = render.render_level(world, trajectories=paths, title=title + agent)
            out.written.append(render.save_figure(fig, picture))
        if report_dir is not None:
            from stealthsim.report import write_report

            notes = [f"Exact search: {verdict}{agent}."]
            out.written.append(write_report(world, report_dir, paths, notes=notes, animation=False))
    except StealthsimError as exc:
        out.ok = False
        out.lines.append(f"error: {exc}")
    seconds = time.perf_counter() - began
    wrote = f" -> {', '.join(str(p) for p in out.written)}" if out.written else ""
    out.lines.append(
        f"{'ok' if out.ok else 'failed'} {level}: {verdict}{agent}{wrote} ({seconds:.1f} s)"
    )
    return out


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
        None, "--agent", help="Trained model (or training folder) to replay; never retrained."
    ),
    runs: int = typer.Option(10, "--runs", min=1, max=1000, help="Agent runs per save."),
) -> None:
    """On every save: re-check LEVEL, print its problems, re-solve and redraw. Ctrl-C stops."""
    if not level.is_file():
        raise StealthsimError(f"{level}: no such file")
    from stealthsim.io import refuse_inputs_as_outputs

    refuse_inputs_as_outputs([("-o", output)], [level, *([agent] if agent else [])])
    models: list[tuple[Path, Any]] = []
    if agent is not None:
        from stealthsim.agent.seeds import load_models

        models = load_models(agent)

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
