"""Walking distances over the free cells of a wall grid (a breadth-first wavefront).

The whole-level checks (can the start walk to the goal at all), the pictures (why there is no
path) and the agent's sensors (route sense, the shaping potential) all measure with this one
wavefront; it lives with the World because it needs nothing but a wall grid.
"""

from __future__ import annotations

import numpy as np


def goal_distances(walls: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Walking distance (4-connected, free cells) from every cell to the goal area: int32 [H, W].

    0 on goal cells, -1 where the goal cannot be reached (and on walls). A breadth-first
    wavefront of whole-array operations, computed once per level.
    """
    h, w = walls.shape
    dist = np.full((h, w), -1, dtype=np.int32)
    front = goal & ~walls
    dist[front] = 0
    open_ = ~walls & ~front
    nxt = np.empty_like(front)
    d = 0
    while front.any():
        d += 1
        nxt[:] = False
        nxt[1:, :] |= front[:-1, :]
        nxt[:-1, :] |= front[1:, :]
        nxt[:, 1:] |= front[:, :-1]
        nxt[:, :-1] |= front[:, 1:]
        nxt &= open_
        dist[nxt] = d
        open_ &= ~nxt
        front, nxt = nxt, front
    return dist
