"""Walking distances over the free cells of a wall grid (breadth-first search).

The whole-level checks (can the start walk to the goal at all), the pictures (why there is no
path), the agent's sensors (route sense, the shaping potential) and the risk metrics (the walking
distance from the player to each enemy) all measure with this one search,
:func:`walking_distances`; it lives with the World because it needs nothing but a wall grid.
"""

from __future__ import annotations

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)


def goal_distances(walls: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Walking distance (4-connected, free cells) from every cell to the goal area: int32 [H, W].

    0 on goal cells, -1 where the goal cannot be reached (and on walls). One breadth-first
    search (:func:`walking_distances`), computed once per level.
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
        Distance from the nearest start cell, ``-1`` where none can be reached. A queue per
        layer in a numba kernel (:func:`_breadth_first`): each cell is visited once, so a long
        winding maze costs what an open room of as many cells does.
    """
    front = np.asarray(front, dtype=bool)
    walls = np.asarray(walls, dtype=bool)
    stack = np.ascontiguousarray(front.reshape((-1, *walls.shape)))
    dist = np.full(stack.shape, -1, dtype=np.int32)
    _breadth_first(np.ascontiguousarray(~walls), stack, dist)
    return dist.reshape(front.shape)


@nb.njit(cache=True)
def _breadth_first(free, starts, dist):
    """Fill ``dist`` (int32 [k, H, W], all -1) with each layer's BFS from its ``starts``.

    A start cell gets 0 even on a wall and is expanded like any other; a cell that is not a
    start is entered only when ``free``. Each cell goes into the queue at most once.
    """
    k, hgt, wid = starts.shape
    queue = np.empty(hgt * wid, dtype=np.int64)
    for layer in range(k):
        tail = 0
        for y in range(hgt):
            for x in range(wid):
                if starts[layer, y, x]:
                    dist[layer, y, x] = 0
                    queue[tail] = y * wid + x
                    tail += 1
        head = 0
        while head < tail:
            cell = queue[head]
            head += 1
            y, x = cell // wid, cell % wid
            d = dist[layer, y, x] + 1
            for dy, dx in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                ny, nx = y + dy, x + dx
                if 0 <= ny < hgt and 0 <= nx < wid and free[ny, nx] and dist[layer, ny, nx] < 0:
                    dist[layer, ny, nx] = d
                    queue[tail] = ny * wid + nx
                    tail += 1
