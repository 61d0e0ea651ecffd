"""Counting over many runs, what the heatmaps draw: cells visited and cells where runs ended.

:func:`visit_counts` counts, per cell, the runs whose path passes through it (the cells under the
polyline through a run's points, so a continuous RRT path marks the cells between its points
too); :func:`end_counts` counts the runs that ended in each cell with a given reason. Both
validate every trajectory against the map with :func:`~stealthsim.metrics.series.sample_points`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from stealthsim.metrics.series import sample_points
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World


def visit_counts(world: World, trajectories: Sequence[Trajectory]) -> np.ndarray:
    """int64 [H, W]: in how many of the runs the player passed through each cell.

    A run counts once per cell however long it stays; the cells are those under the polyline
    through its points (so a continuous RRT path marks the cells between its points too).
    """
    counts = np.zeros(world.walls.shape, dtype=np.int64)
    for tr in trajectories:
        sample_points(tr.points, world)  # validates the points against the map
        cell = _path_cells(np.asarray(tr.points, dtype=float).reshape(-1, 3), world)
        visited = np.zeros(world.walls.shape, dtype=bool)
        visited[cell[:, 1], cell[:, 0]] = True
        counts += visited
    return counts


def _path_cells(points: np.ndarray, world: World, spacing: float = 0.2) -> np.ndarray:
    """The cells under the polyline through ``points``: int64 [k, 2] of x, y.

    The polyline is sampled every ``spacing`` world units.
    """
    xy = points[:, 1:3]
    if len(xy) > 1:
        seg = np.diff(xy, axis=0)
        n = np.maximum(1, np.ceil(np.hypot(seg[:, 0], seg[:, 1]) / spacing)).astype(np.int64)
        which = np.repeat(np.arange(len(seg)), n)
        frac = np.concatenate([np.arange(k) / k for k in n])
        xy = np.vstack([xy[which] + seg[which] * frac[:, None], xy[-1:]])
    cx = np.clip(np.floor(xy[:, 0]), 0, world.width - 1).astype(np.int64)
    cy = np.clip(np.floor(xy[:, 1]), 0, world.height - 1).astype(np.int64)
    return np.column_stack([cx, cy])


def end_counts(world: World, trajectories: Sequence[Trajectory], reason: str) -> np.ndarray:
    """int64 [H, W]: how many runs ended in each cell with the given reason (e.g. ``caught``)."""
    counts = np.zeros(world.walls.shape, dtype=np.int64)
    for tr in trajectories:
        if tr.reason == reason:
            _, _, cell = sample_points(tr.points, world)
            counts[cell[-1, 1], cell[-1, 0]] += 1
    return counts
