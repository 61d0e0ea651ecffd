"""Two versions of one level compared: the cells that changed, each version's figures, a picture.

:func:`diff_levels` runs the batch's methods on both versions (through
:func:`stealthsim.batch.run_batch`, so the cache and the executors are the batch's) and compares
their level summaries with the batch baseline's rules (:mod:`stealthsim.batch.baseline`).
:func:`changed_cells` says which cells changed between the two compiled worlds: walls added and
removed, and cells whose seen fraction over the horizon (``seen_count / horizon``) moved by more
than :data:`SEEN_CHANGE`. Two versions of different sizes are compared over the cells they share.
:func:`write_diff` writes ``diff.png`` (drawn by :func:`stealthsim.render.render_diff`),
``diff.json`` and ``diff.md``.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stealthsim.batch.baseline import (
    Comparison,
    compare_levels,
    level_figure_rows,
    markdown_table,
)
from stealthsim.errors import StealthsimError
from stealthsim.io import make_dirs, write_json, write_text
from stealthsim.methods import REGISTRY

__all__ = ["CELL_CHANGES", "SEEN_CHANGE", "LevelDiff", "changed_cells", "diff_levels", "write_diff"]

#: A cell's seen fraction over the horizon must move by more than this to count as changed.
SEEN_CHANGE = 0.01
#: The kinds of changed cells, in legend order.
CELL_CHANGES = ("walls_added", "walls_removed", "seen_more", "seen_less")


def changed_cells(old: Any, new: Any, seen_change: float = SEEN_CHANGE) -> dict[str, np.ndarray]:
    """Which cells differ between two compiled worlds, as bool masks ``[y, x]``.

    Parameters
    ----------
    old, new
        The two :class:`~stealthsim.world.World` versions.
    seen_change
        How far a cell's seen fraction (seen steps / horizon) must move to count.

    Returns
    -------
    dict
        :data:`CELL_CHANGES` -> bool ``[H, W]`` over the cells both worlds have (the smaller
        height and width). A cell that became a wall is not also counted as seen less.
    """
    h = min(old.height, new.height)
    w = min(old.width, new.width)
    wall_a, wall_b = old.walls[:h, :w], new.walls[:h, :w]
    seen_a = old.seen_count[:h, :w] / max(old.horizon, 1)
    seen_b = new.seen_count[:h, :w] / max(new.horizon, 1)
    either_wall = wall_a | wall_b
    delta = seen_b - seen_a
    return {
        "walls_added": wall_b & ~wall_a,
        "walls_removed": wall_a & ~wall_b,
        "seen_more": (delta > seen_change) & ~either_wall,
        "seen_less": (delta < -seen_change) & ~either_wall,
    }


@dataclass
class LevelDiff:
    """Two versions of one level: their summaries, what changed, and what to draw."""

    old_file: str
    new_file: str
    old_summary: dict[str, Any]
    new_summary: dict[str, Any]
    comparison: Comparison
    cells: dict[str, np.ndarray]
    old_world: Any = field(repr=False)
    new_world: Any = field(repr=False)
    old_paths: list[Any] = field(default_factory=list, repr=False)
    """The old version's optimal path (empty when unsolvable or ``optimal`` was not run)."""
    new_paths: list[Any] = field(default_factory=list, repr=False)

    def figure_rows(self) -> tuple[list[str], list[list[str]]]:
        """Every figure of both versions, changed or not (the table of ``diff.md``)."""
        return level_figure_rows(self.old_summary, self.new_summary)

    def to_dict(self) -> dict[str, Any]:
        """``diff.json``: the comparison, both summaries and the changed cells as ``[x, y]``."""
        return {
            "old": self.old_file,
            "new": self.new_file,
            "comparison": self.comparison.to_dict(),
            "cells": {k: _xy(m) for k, m in self.cells.items()},
            "sizes": {
                "old": [self.old_world.width, self.old_world.height],
                "new": [self.new_world.width, self.new_world.height],
            },
            "old_summary": self.old_summary,
            "new_summary": self.new_summary,
        }

    def cells_line(self) -> str:
        """``walls added: 2, walls removed: 1, seen more: 0, seen less: 3``."""
        return ", ".join(f"{k.replace('_', ' ')}: {int(m.sum())}" for k, m in self.cells.items())

    def to_markdown(self) -> str:
        """``diff.md``: a heading, the changed cells counted, and the figure table."""
        level = self.new_summary.get("level", "level")
        head = f"### {level}: `{self.old_file}` → `{self.new_file}`\n\n"
        return (
            head + f"Changed cells: {self.cells_line()}.\n\n" + markdown_table(*self.figure_rows())
        )


def _xy(mask: np.ndarray) -> list[list[int]]:
    ys, xs = np.nonzero(mask)
    return [[int(x), int(y)] for x, y in zip(xs, ys, strict=True)]


def diff_levels(
    old: str | os.PathLike[str],
    new: str | os.PathLike[str],
    methods: Sequence[str],
    options: Any,
    executor: Any,
    *,
    cache: Any = None,
    model: Any = None,
) -> LevelDiff:
    """Run ``methods`` on both versions of a level and compare them.

    Parameters
    ----------
    old, new
        The two level files (each validated as ``stealthsim check`` does; problems of either
        raise :class:`~stealthsim.errors.LevelError` before anything runs).
    methods, options, executor, cache, model
        As for :func:`stealthsim.batch.run_batch`.
    """
    from stealthsim.batch import load_levels, run_batch
    from stealthsim.errors import LevelError
    from stealthsim.level.schema import Level
    from stealthsim.trajectory import Trajectory
    from stealthsim.world import compile_level

    specs = []
    problems = []
    for path in (old, new):
        if not Path(path).is_file():
            raise StealthsimError(f"{path}: no such level file")
        found, bad, _ = load_levels([path])
        problems.extend(bad)
        specs.extend(found)
    if problems:
        raise LevelError(problems)
    report = run_batch(specs, methods, options, executor, cache=cache, model=model)
    (old_spec, old_results), (new_spec, new_results) = report.results
    old_summary, new_summary = report.levels
    changes, skipped = compare_levels(old_summary, new_summary)
    comparison = Comparison(changes=changes, compared=1)
    if skipped:
        comparison.not_compared[new_summary["file"]] = skipped
    worlds = [compile_level(Level.model_validate(s.data)) for s in (old_spec, new_spec)]
    drawn = {m.name for m in REGISTRY.values() if m.diff_paths}  # the exact search's path
    paths = [
        [
            Trajectory.from_dict(t)
            for r in results
            if r["method"] in drawn
            for t in r["trajectories"]
            if t["success"]
        ]
        for results in (old_results, new_results)
    ]
    return LevelDiff(
        str(old),
        str(new),
        old_summary,
        new_summary,
        comparison,
        changed_cells(*worlds),
        worlds[0],
        worlds[1],
        paths[0],
        paths[1],
    )


def write_diff(diff: LevelDiff, out_dir: str | os.PathLike[str]) -> list[Path]:
    """Write ``diff.png``, ``diff.json`` and ``diff.md`` into ``out_dir`` (each atomically)."""
    from stealthsim.render import render_diff, save_figure

    root = make_dirs(out_dir)
    fig = render_diff(
        diff.old_world,
        diff.new_world,
        diff.cells,
        old_paths=diff.old_paths,
        new_paths=diff.new_paths,
        old_title=f"before: {Path(diff.old_file).name}",
        new_title=f"after: {Path(diff.new_file).name}",
        old_solvable=diff.old_summary.get("solvable"),
        new_solvable=diff.new_summary.get("solvable"),
    )
    return [
        save_figure(fig, root / "diff.png"),
        write_json(root / "diff.json", diff.to_dict()),
        write_text(root / "diff.md", diff.to_markdown()),
    ]
