"""The summary metrics of one trajectory: the names, their meanings and the reduction.

:data:`METRIC_KEYS` and :data:`METRIC_HELP` name every metric and say what it measures;
:class:`TrajectoryStats` holds them for one trajectory, :func:`stats_from_series` reduces a
:class:`~stealthsim.metrics.series.StepSeries` to them (normalising the risk sums by the path's
space-time length, counting turns, waits and hides) and :func:`compute_stats` / :func:`summarize`
do both steps for a trajectory in a World.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np

from stealthsim.constants import Action
from stealthsim.metrics.series import (
    NEAR_MISS_WINDOW,
    NEAR_SEEN_CELLS,
    StepSeries,
    step_series,
)
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: A hide is a maximal run of at least this many still steps.
HIDE_MIN_STEPS = 3


#: The summary keys, in the order tables and CSV files show them.
METRIC_KEYS: tuple[str, ...] = (
    "danger",
    "danger3",
    "danger_seen",
    "line_of_sight",
    "near_miss",
    "steps",
    "path_length",
    "heading_changes",
    "turns",
    "waits",
    "min_enemy_distance",
    "near_seen_steps",
    "hides",
)

#: One-line meaning and unit of every key (tables, the HTML report, ``stealthsim stats``).
METRIC_HELP: dict[str, str] = {
    "danger": "sum over steps and enemies of 1/l^2 (l: walking distance, cells) per unit length",
    "danger3": "as danger with 1/l^3 (nearby enemies weigh more)",
    "danger_seen": "danger3 weighted by how often the player's cell is seen over the horizon",
    "line_of_sight": "sum of a/d^2 while an enemy has line of sight (d: to its nearest seen cell)",
    "near_miss": "sum of (W-k)^2 for each step k < W before or after when the cell is seen",
    "steps": "world steps from the first point to the last",
    "path_length": "2-D length of the path, cells",
    "heading_changes": "direction changes of the motion, 90-degree turns per cell walked",
    "turns": "turns on the spot, 90 degrees each (grid methods only; RRT: heading_changes)",
    "waits": "steps standing in place without turning",
    "min_enemy_distance": "smallest straight-line distance to any enemy, cells",
    "near_seen_steps": f"steps within {NEAR_SEEN_CELLS:g} cells of a seen cell",
    "hides": f"stops of >= {HIDE_MIN_STEPS} steps in place (waiting or turning) with a view within "
    f"{NEAR_SEEN_CELLS:g} cells",
}


def still_runs(still: np.ndarray, min_steps: int = 1) -> list[tuple[int, int]]:
    """Maximal runs of still steps, as ``(first, last)`` sample indices of the standing position.

    A run of ``k`` still steps spans samples ``first .. first + k`` (``last = first + k``); only
    runs with ``k >= min_steps`` are returned.
    """
    s = np.concatenate([[False], np.asarray(still, dtype=bool), [False]])
    edges = np.diff(s.astype(np.int8))
    starts = np.nonzero(edges == 1)[0]
    ends = np.nonzero(edges == -1)[0]  # exclusive index into still
    return [(int(a), int(b)) for a, b in zip(starts, ends, strict=True) if b - a >= min_steps]


def heading_changes(points: np.ndarray) -> float:
    """Total turning of the direction of motion, in 90-degree turns (not per length).

    Zero-length segments (waiting) are skipped, so the angle between the moves before and after a
    wait counts once; each change is the signed angle wrapped to ``[-180, 180]``.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    d = np.diff(pts[:, 1:], axis=0)
    moving = np.hypot(d[:, 0], d[:, 1]) > 1e-9
    ang = np.degrees(np.arctan2(d[moving, 1], d[moving, 0]))
    if len(ang) < 2:
        return 0.0
    turn = (np.diff(ang) + 180.0) % 360.0 - 180.0
    return float(np.abs(turn).sum() / 90.0)


# -- summaries -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class TrajectoryStats:
    """Every metric of one trajectory (see :data:`METRIC_HELP` and ``docs/metrics.md``).

    ``turns`` is ``None`` for methods without discrete actions (RRT) and
    ``min_enemy_distance`` is ``None`` in a level without enemies.
    """

    danger: float
    danger3: float
    danger_seen: float
    line_of_sight: float
    near_miss: float
    steps: int
    path_length: float
    heading_changes: float
    turns: int | None
    waits: int
    min_enemy_distance: float | None
    near_seen_steps: int
    hides: int

    def to_dict(self) -> dict[str, Any]:
        """The metrics under their stable snake_case keys, in :data:`METRIC_KEYS` order."""
        d = asdict(self)
        return {k: d[k] for k in METRIC_KEYS}


def stats_from_series(series: StepSeries, trajectory: Trajectory) -> TrajectoryStats:
    """Reduce a :class:`StepSeries` to the summary metrics."""
    length = series.spacetime_length

    def norm(v: np.ndarray) -> float:
        return float(v.sum() / length) if length > 0 else 0.0

    actions = trajectory.actions
    n_turns = None
    if actions is not None:
        a = np.asarray(actions, dtype=np.int64)
        n_turns = int(np.count_nonzero((a == Action.LEFT) | (a == Action.RIGHT)))
    near = series.near_seen
    hides = sum(1 for a, b in still_runs(series.still, HIDE_MIN_STEPS) if near[a : b + 1].any())
    finite = series.enemy_distance[np.isfinite(series.enemy_distance)]
    turns = heading_changes(trajectory.points)
    return TrajectoryStats(
        danger=norm(series.danger),
        danger3=norm(series.danger3),
        danger_seen=norm(series.danger_seen),
        line_of_sight=norm(series.line_of_sight),
        near_miss=norm(series.near_miss),
        steps=int(trajectory.steps),
        path_length=series.path_length,
        heading_changes=turns / series.path_length if series.path_length > 0 else 0.0,
        turns=n_turns,
        # a turn on the spot is a still step too; a wait is one that does not turn
        waits=int(np.count_nonzero(series.still)) - (n_turns or 0),
        min_enemy_distance=float(finite.min()) if len(finite) else None,
        near_seen_steps=int(np.count_nonzero(near & series.counted)),
        hides=int(hides),
    )


def compute_stats(
    trajectory: Trajectory, world: World, near_miss_window: int = NEAR_MISS_WINDOW
) -> TrajectoryStats:
    """Every metric of one trajectory in a world.

    Parameters
    ----------
    trajectory
        The run to measure.
    world
        The compiled world it ran in (its enemies, walls and seen cells).
    near_miss_window
        ``W`` of the near-miss measure, in steps.

    Returns
    -------
    TrajectoryStats

    Raises
    ------
    StealthsimError
        When the trajectory cannot belong to this world (leaves the map, runs backwards in time).
    """
    series = step_series(trajectory, world, near_miss_window)
    return stats_from_series(series, trajectory)


def summarize(
    trajectory: Trajectory, world: World, near_miss_window: int = NEAR_MISS_WINDOW
) -> dict[str, Any]:
    """The metrics of one trajectory as a plain dict (keys :data:`METRIC_KEYS`).

    This is what every method's summary carries; values are floats, ints or ``None``.
    """
    return compute_stats(trajectory, world, near_miss_window).to_dict()


def run_metrics(
    trajectory: Trajectory, world: World, near_miss_window: int = NEAR_MISS_WINDOW
) -> dict[str, Any]:
    """One run's row: ``success``, ``reason`` and its metrics (:func:`summarize`).

    The one per-run path: every table, CSV and JSON of runs (batch jobs, reports, ``stats``,
    ``compare``) starts from this row and adds only where the run came from.
    """
    return {
        "success": bool(trajectory.success),
        "reason": trajectory.reason,
        **summarize(trajectory, world, near_miss_window),
    }


# the dataclass and the key list must agree (a cheap guard against editing one without the other)
assert tuple(f.name for f in fields(TrajectoryStats)) == METRIC_KEYS
