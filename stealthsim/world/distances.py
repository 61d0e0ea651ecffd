"""Walking distances over the free cells of a wall grid (a breadth-first wavefront).

The whole-level checks (can the start walk to the goal at all), the pictures (why there is no
path), the agent's sensors (route sense, the shaping potential) and the risk metrics (the walking
distance from the player to each enemy) all measure with this one wavefront,
:func:`walking_distances`; it lives with the World because it needs nothing but a wall grid.
"""

from __future__ import annotations

import numpy as np


def goal_distances(walls: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Walking distance (4-connected, free cells) from every cell to the goal area: int32 [H, W].

    0 on goal cells, -1 where the goal cannot be reached (and on walls). A breadth-first
    wavefront of whole-array operations, computed once per level.
    """
    return walking_distances(walls, goal & ~walls)


def walking_distances(walls: np.ndarray, front: np.ndarray) -> np.ndarray:
    """Walking distance (4-connected, free cells) from the cells of ``front``: the one BFS.

    Parameters
    ----------
    walls
        bool [H, W].
    front
        bool [H, W], the cells the walk starts from (distance 0), or a stack [k, H, W] of ``k``
        such start sets measured at once (each layer its own field). A start cell may be a wall
        (a camera mounted on one); the walk then starts into its free neighbours.

    Returns
    -------
    int32, the shape of ``front``
        Distance from the nearest start cell, ``-1`` where none can be reached. Each step of the
        wavefront is a handful of whole-array operations on the stack, no Python loop over cells.
    """
    front = np.asarray(front, dtype=bool)
    stack = front.reshape((-1, *walls.shape)).copy()
    dist = np.full(stack.shape, -1, dtype=np.int32)
    dist[stack] = 0
    open_ = np.broadcast_to(~walls, stack.shape) & ~stack
    nxt = np.empty_like(stack)
    d = 0
    while True:
        d += 1
        nxt[:] = False
        nxt[:, 1:, :] |= stack[:, :-1, :]
        nxt[:, :-1, :] |= stack[:, 1:, :]
        nxt[:, :, 1:] |= stack[:, :, :-1]
        nxt[:, :, :-1] |= stack[:, :, 1:]
        nxt &= open_
        if not nxt.any():
            return dist.reshape(front.shape)
        np.copyto(dist, d, where=nxt)
        open_ &= ~nxt
        stack, nxt = nxt, stack
