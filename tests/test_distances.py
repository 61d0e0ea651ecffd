"""The one breadth-first search over a wall grid (stealthsim.world.distances)."""

from __future__ import annotations

import numpy as np
import pytest

from stealthsim.world.distances import goal_distances, walking_distances


def _reference(walls: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """The distances by the textbook: a Python BFS from every start cell at once."""
    from collections import deque

    hgt, wid = walls.shape
    dist = np.full(walls.shape, -1, dtype=np.int32)
    queue = deque()
    for y, x in zip(*np.nonzero(starts), strict=True):
        dist[y, x] = 0
        queue.append((y, x))
    while queue:
        y, x = queue.popleft()
        for ny, nx in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
            if 0 <= ny < hgt and 0 <= nx < wid and not walls[ny, nx] and dist[ny, nx] < 0:
                dist[ny, nx] = dist[y, x] + 1
                queue.append((ny, nx))
    return dist


@pytest.mark.parametrize("seed", range(6))
def test_the_distances_are_those_of_a_textbook_bfs(seed):
    rng = np.random.default_rng(seed)
    hgt, wid = rng.integers(1, 30, size=2)
    walls = rng.random((hgt, wid)) < 0.35
    starts = np.stack([rng.random((hgt, wid)) < p for p in (0.0, 0.01, 0.05, 0.3)])
    got = walking_distances(walls, starts)  # a stack: each layer its own field
    assert got.dtype == np.int32 and got.shape == starts.shape
    for layer, front in zip(got, starts, strict=True):
        assert np.array_equal(layer, _reference(walls, front))  # wall starts included
    assert np.array_equal(walking_distances(walls, starts[2]), got[2])  # one layer, [H, W]


def test_a_long_winding_maze_is_walked_to_its_end():
    """A serpentine of 60 corridors: the far end is the whole corridor's length away."""
    rows, wid = 121, 60
    walls = np.zeros((rows, wid), dtype=bool)
    walls[1::2, :] = True  # a wall under every corridor row ...
    walls[1::4, -1] = False  # ... open at the right end, then at the left end
    walls[3::4, 0] = False
    goal = np.zeros_like(walls)
    goal[0, 0] = True
    dist = goal_distances(walls, goal)
    corridors = (rows + 1) // 2
    assert dist[rows - 1, 0 if corridors % 2 == 0 else wid - 1] == corridors * wid - 1 + (
        corridors - 1
    )
    assert (dist[walls] == -1).all() and (dist[~walls] >= 0).all()
