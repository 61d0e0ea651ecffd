"""The exact space-time search on one level or many: what ``stealthsim solve`` computes."""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from stealthsim import methods as registry
from stealthsim.api.levels import level_paths, load_world
from stealthsim.errors import StealthsimError

__all__ = ["solve", "solve_levels"]


def solve(world: Any) -> Any:
    """Is the level solvable, in how few steps, and by which path (the exact search).

    Parameters
    ----------
    world
        A :class:`~stealthsim.world.World`, or a level file or compiled ``.npz`` to load.

    Returns
    -------
    SearchResult
        ``solvable``, ``optimal_steps``, ``states``, ``actions`` and ``to_trajectory(level)``
        (:class:`stealthsim.planners.search.SearchResult`); "no path" is ``solvable=False``,
        not an exception.
    """
    from stealthsim.planners.search import plan_optimal
    from stealthsim.world.world import World

    return plan_optimal(world if isinstance(world, World) else load_world(world))


def solve_levels(
    levels: Sequence[str | os.PathLike[str]],
    out: str | os.PathLike[str] | None = None,
    methods: Sequence[str] = (),
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Solve every level of ``levels`` (files or folders): the JSON rows and the table rows.

    Parameters
    ----------
    levels
        Level files, compiled worlds or folders of levels.
    out
        Also write ``NAME.optimal.json`` and the safe-region mask ``NAME.safe.npz`` per level
        here (NAME through :func:`~stealthsim.io.fresh_stem`: a second level of the same name is
        ``NAME-2``).
    methods
        Methods to play beside the exact search, at the entry phases of its ``safe_phases``
        (e.g. ``firsttime``: fair phases beside safe phases): each one's facts go under its name
        in the JSON row, its :attr:`~stealthsim.methods.Method.cells` into the table row.

    Returns
    -------
    rows, table
        Per level, the JSON object (``level``, ``file``, ``solvable``, ``optimal_steps``,
        ``horizon``, ``trajectory``; with ``out`` the ``safe_region`` file and
        ``safe_cells_at_start``) and the table row (its action counts and the time in ms).
    """
    from stealthsim.constants import Action
    from stealthsim.io import fresh_stem, write_atomic
    from stealthsim.planners.search import plan_optimal, safe_region

    played = [_played_beside(name) for name in methods]
    rows, table = [], []
    stems: set[str] = set()  # two levels of one name must not write one file twice
    paths = level_paths(levels)
    _check_all(paths)  # every file's problems first, before anything is solved or written
    for path in paths:
        world = load_world(path)
        t0 = time.perf_counter()
        result = plan_optimal(world)
        seconds = time.perf_counter() - t0
        trajectory = result.to_trajectory(world.name)
        row: dict[str, Any] = {
            "level": world.name,
            "file": str(path),
            "solvable": result.solvable,
            "optimal_steps": result.optimal_steps,
            "horizon": world.horizon,
            "trajectory": trajectory.to_dict(),
        }
        if out is not None:
            safe = safe_region(world)
            stem = fresh_stem(world.name, stems)  # never a hidden or option-like file name
            trajectory.save(Path(out) / f"{stem}.optimal.json")
            safe_path = Path(out) / f"{stem}.safe.npz"
            write_atomic(safe_path, lambda fh, s=safe: _save_safe(fh, s))
            row["safe_region"] = str(safe_path)
            row["safe_cells_at_start"] = int(safe[0].sum())
        rows.append(row)
        actions = result.actions or []
        counted = result.solvable
        table.append(
            {
                "level": world.name,
                "solvable": result.solvable,
                "optimal_steps": result.optimal_steps,
                # the same words as the metrics: a turn is on the spot, a wait stands still
                "forward": actions.count(Action.FORWARD) if counted else None,
                "turns": actions.count(Action.LEFT) + actions.count(Action.RIGHT)
                if counted
                else None,
                "waits": actions.count(Action.STAY) if counted else None,
                "horizon": world.horizon,
                "ms": round(seconds * 1000, 1),
            }
        )
        for method, options in played:
            facts = dict(registry.solve(method.name, world, options).facts)
            row[method.name] = facts
            table[-1].update(method.cells(facts) if method.cells is not None else {})
    return rows, table


def _played_beside(name: str) -> tuple[Any, Any]:
    """A method solve plays beside the exact search, and its options (the safe phases' runs)."""
    from dataclasses import fields

    from stealthsim.level.expectations import SAFE_PHASE_RUNS

    method = registry.get_method(name)
    if method.needs_model:
        raise StealthsimError(f"solve cannot play {name}: it needs a trained model (use compare)")
    has_runs = "runs" in {f.name for f in fields(method.options)}
    return method, method.options(runs=SAFE_PHASE_RUNS) if has_runs else method.options()


def _save_safe(fh: Any, safe: Any) -> None:
    import numpy as np

    np.savez_compressed(fh, safe=safe)


def _check_all(paths: Sequence[Path]) -> None:
    """Raise one :class:`~stealthsim.errors.LevelError` with the problems of every level file.

    :func:`stealthsim.batch.load_levels`, as ``batch`` and ``diff`` check: a folder with a broken
    file writes nothing, and every broken file is named, not only the first. Compiled worlds
    (``.npz``) are read when solved.
    """
    from stealthsim.batch import load_levels
    from stealthsim.errors import LevelError

    _, problems, _ = load_levels([p for p in paths if Path(p).suffix != ".npz"])
    if problems:
        raise LevelError(problems)
