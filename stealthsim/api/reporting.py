"""The HTML report of one level: what ``stealthsim report`` runs, as one call."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

__all__ = ["planner_runs", "report_level"]

Progress = Callable[[dict[str, Any]], None]


#: The sampling planner a report runs beside the exact search (``rrt_runs`` runs).
_RRT = "rrt"


def planner_runs(
    world: Any,
    rrt_runs: int = 5,
    progress: Progress | None = None,
    skip: Sequence[str] = (),
) -> tuple[list[Any], list[str]]:
    """The exact search's optimal path and ``rrt_runs`` RRT paths, with a note on each.

    Methods in ``skip`` (whose runs the caller already has, e.g. from a ``compare.json``) are
    not run again, so a report never counts a method's runs twice.

    Parameters
    ----------
    world
        The compiled level.
    rrt_runs
        RRT runs, seeds ``0 .. rrt_runs-1`` (0: none).
    progress
        Called with ``{"event": "method", "method", "level", "runs"}`` before each method runs.
    skip
        Method names not to run.

    Returns
    -------
    trajectories, notes
        The paths (the optimal one only when the level is solvable), and one sentence per
        method for the report's header.
    """
    from stealthsim import methods

    notify = progress or (lambda message: None)
    found: list[Any] = []
    notes: list[str] = []
    exact, rrt = methods.EXACT, _RRT  # the report's two planners, named once
    for name in sorted({exact, rrt} & set(skip)):
        notes.append(f"{name}: the runs of the given files (not run again).")
    if exact not in skip:
        notify({"event": "method", "method": exact, "level": world.name, "runs": 1})
        result = methods.solve(exact, world)
        if result.facts["solvable"]:
            found.extend(result.trajectories)
            steps = result.facts["optimal_steps"]
            notes.append(f"Exact search: solvable, earliest arrival at step {steps}.")
        else:
            notes.append(f"Exact search: no path reaches the goal within {world.horizon} steps.")
    if rrt_runs > 0 and rrt not in skip:
        notify({"event": "method", "method": rrt, "level": world.name, "runs": rrt_runs})
        runs = methods.run(rrt, world, methods.RrtOptions(runs=rrt_runs, seed=0))
        wins = sum(r.success for r in runs)
        found.extend(runs)
        notes.append(f"RRT: {wins} of {rrt_runs} runs (seeds 0..{rrt_runs - 1}) reached the goal.")
    return found, notes


def report_level(
    world: Any,
    out_dir: str | os.PathLike[str],
    trajectories: Sequence[Any] = (),
    *,
    planners: bool = True,
    rrt_runs: int = 5,
    methods: Sequence[str] = (),
    notes: Sequence[str] = (),
    animation: bool = True,
    progress: Progress | None = None,
) -> tuple[Path, int]:
    """Write the self-contained HTML report of ``world``, with the planners' paths first.

    Parameters
    ----------
    world
        The compiled level (or a level file to load).
    out_dir
        The folder for ``index.html``, ``static.html`` and their files.
    trajectories
        Paths of any methods to include (e.g. from ``compare``'s ``trajectories.json``).
    planners
        Also run the exact search and ``rrt_runs`` RRT runs (:func:`planner_runs`).
    rrt_runs
        RRT runs with ``planners``.
    methods
        More methods to play with their default options (e.g. ``firsttime``, at 10 entry
        phases); ``qcon`` replays the shipped first-time model (for another model, give its
        paths instead, e.g. a ``compare.json``).
    notes
        Lines for the header, before the planners' notes.
    animation
        Embed an animation of one run per method in ``static.html``.
    progress
        :func:`planner_runs`'s messages, then ``{"event": "render", "stage", "done",
        "total"}`` while the pictures and the animation are drawn.

    Returns
    -------
    page, paths
        The ``index.html`` written and the number of paths in the report.
    """
    from stealthsim.api.levels import load_world
    from stealthsim.errors import StealthsimError
    from stealthsim.report import write_report
    from stealthsim.world.world import World

    if rrt_runs < 0:
        raise StealthsimError(f"--rrt-runs must be >= 0, got {rrt_runs}")
    world = world if isinstance(world, World) else load_world(world)
    paths = list(trajectories)
    notes = list(notes)
    if planners:  # only the methods the given files lack: runs are never counted twice
        found, note = planner_runs(world, rrt_runs, progress, skip={p.method for p in paths})
        paths = found + paths
        notes.extend(note)
    notify = progress or (lambda message: None)
    for name in methods:
        from stealthsim import methods as registry

        # default options: a method that replays a model replays the shipped first-time model
        options = registry.get_method(name).options()
        notify(
            {
                "event": "method",
                "method": name,
                "level": world.name,
                "runs": getattr(options, "runs", 1),
            }
        )
        paths += registry.run(name, world, options)
    page = write_report(
        world,
        out_dir,
        paths,
        notes=notes,
        animation=animation,
        progress=lambda stage, d, n: notify(
            {"event": "render", "stage": stage, "done": d, "total": n}
        ),
    )
    return page, len(paths)
