"""One save of a watched level: check, compile, solve, replay and redraw (``stealthsim watch``).

:func:`rebuild` handles one save and returns a :class:`BuildResult`, the lines to print and the
files written; the command calls it on every save. Every file is written atomically.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from stealthsim.errors import LevelError, StealthsimError

__all__ = ["BuildResult", "rebuild"]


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
        from stealthsim import methods as registry
        from stealthsim.agent.seeds import training_converged, training_digests

        options = registry.QconOptions(
            models=tuple(m for _, m in models),
            runs=runs,
            converged=training_converged([f for f, _ in models]),
            trained_levels=training_digests([f for f, _ in models]),
        )
        replays = registry.solve("qcon", world, options)  # with its verdict on its number
        runs_done = replays.trajectories
        wins = sum(t.success for t in runs_done)
        judged = replays.facts["verdict"]
        agent = f"; agent {wins}/{len(runs_done)} runs reach the goal ({judged['kind']})"
        lines.append(f"agent verdict: {judged['sentence']}")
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
