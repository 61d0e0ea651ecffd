"""The per-level tables the sensors read, computed once per level with whole-array operations.

The walking distance to the goal (:func:`~stealthsim.world.distances.goal_distances`, re-exported
here; around static cones for route sense and the shaping potential, :func:`route_distances` and
:func:`level_distances`), the anticipation grid of the cells seen within the next steps
(:func:`soon_seen`) and what the sensors show when static cones count as walls
(:func:`sensed_world`). No numba here: these are built before the kernels run.
"""

from __future__ import annotations

import numpy as np

from stealthsim.world.distances import goal_distances as goal_distances  # re-exported
from stealthsim.world.timing import frame_indices
from stealthsim.world.world import World


def soon_seen(fov: np.ndarray, period: int, steps: int) -> np.ndarray:
    """Cells seen soon, bool [T, H, W]: row ``t`` marks those seen at steps ``t + 1 .. t + steps``.

    Steps past the horizon follow the one time rule (:func:`~stealthsim.world.timing.
    frame_indices`), so the row of any step ``t >= T`` is the row of its time index, as for
    ``fov``. ``steps = 0`` gives none.
    """
    horizon = fov.shape[0]
    out = np.zeros_like(fov)
    if steps <= 0 or horizon == 0:
        return out
    t = np.arange(horizon, dtype=np.int64)
    for k in range(1, steps + 1):
        u = t + k
        out |= fov[frame_indices(u, horizon, period)]
    return out


def route_distances(walls: np.ndarray, goal: np.ndarray, fov: np.ndarray) -> np.ndarray:
    """The walking distance behind route sense and the shaping potential (int32 [H, W]).

    Cells seen at every compiled step (a static camera's cone) are walls to a player, who sees
    at once that they never clear; so the distance walks around them. Where that leaves the
    start cut off from the goal (a static cone over the only door), a player must cross it:
    the caller falls back to :func:`goal_distances` over the walls alone.
    """
    always = fov.all(axis=0) if len(fov) else np.zeros_like(walls)
    return goal_distances(walls | (always & ~goal), goal)


def sensed_world(
    walls: np.ndarray, fov: np.ndarray, static_as_walls: bool
) -> tuple[np.ndarray, np.ndarray]:
    """What the sensors show: ``(sense_walls, sense_fov)``.

    With ``static_as_walls`` the cells seen at every compiled step (a static camera's cone) are
    shown as walls and not as seen cells: a player sees at once that such a cone never moves and
    treats it like a wall it must not walk into; everything else is shown as it is. Without it
    the arrays are returned unchanged (the paper's sensors). The dynamics always use the real
    walls and ``fov``: stepping into a static cone is still being caught.
    """
    if not static_as_walls or len(fov) == 0:
        return walls, fov
    always = fov.all(axis=0)
    return walls | always, fov & ~always


def level_distances(world: World) -> np.ndarray:
    """:func:`route_distances` of a World, or the walls-only distance when it cuts the start off."""
    dist = route_distances(world.walls, world.goal, world.fov)
    sx, sy = int(world.start[0]), int(world.start[1])
    if dist[sy, sx] < 0:
        dist = goal_distances(world.walls, world.goal)
    return dist
