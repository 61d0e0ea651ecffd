"""The paper's 88 inputs: what a player who sees only a small window around itself perceives.

The encoding follows the reference paper (Choi & Na 2016, section 3.3). For a window of ``view``
cells (default 5, so ``n = view * view = 25``) the input vector has ``3 * (n + 1) + 10`` binary
entries, 88 for the default:

======================  =====================================================================
indices (view 5)        meaning
======================  =====================================================================
``0 .. 24``             wall sensors: the window cell is a wall or outside the map
``25``                  1 when all 25 wall sensors are 0
``26 .. 50``            enemy sensors: the window cell is seen by an enemy at the current step
``51``                  1 when all 25 enemy sensors are 0
``52 .. 76``            target sensors: the window cell is in the goal area
``77``                  1 when all 25 target sensors are 0
``78, 79, 80``          player x > target x, player x < target x, equal (cell columns)
``81, 82, 83``          player y > target y, player y < target y, equal (cell rows)
``84, 85, 86, 87``      heading east, west, south, north (the paper's order)
======================  =====================================================================

Window cell ``k = row * view + col`` is read as a picture of what lies before the agent: row 0 is
the farthest row *ahead*, the last row is behind it, and each row runs from the agent's left to
its right, with the agent at the centre. The window therefore turns with the agent (as the authors'
Unity implementation does), so "the cell straight ahead" is always bit ``(view // 2 - 1) * view +
view // 2`` (bit 7 for view 5). With ``world_aligned=True`` the window does not turn: it is the
map as drawn, row 0 the top (largest y), column 0 the left (smallest x); it equals the turning
window of an agent facing north.

Target direction compares the agent's cell with the cell that holds the goal point
(``floor(world.goal_xy)``), so exactly one column and one row count as "equal".

The hot path is :func:`encode_active`, a numba function that writes the indices of the active
(1) inputs, since the networks only need those; :func:`sense` gives the dense vector for one state
(tests, the Gymnasium environment).
"""

from __future__ import annotations

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.constants import HEADING_DX, HEADING_DY, Heading
from stealthsim.world.world import World

#: Sensor bit of each heading index (0 east, 1 north, 2 west, 3 south) in the paper's E, W, S, N.
HEADING_SENSOR_BIT = np.array([0, 3, 1, 2], dtype=np.int64)


def n_inputs(view: int = 5) -> int:
    """Length of the input vector for a ``view`` x ``view`` window (88 for the default 5)."""
    return 3 * (view * view + 1) + 10


def sensor_names(view: int = 5) -> list[str]:
    """A readable name for every input, in order (``wall[r0,c0]`` ... ``heading_north``)."""
    names: list[str] = []
    for group in ("wall", "enemy", "target"):
        names += [f"{group}[r{k // view},c{k % view}]" for k in range(view * view)]
        names.append(f"{group}_none")
    names += ["player_x_gt_target", "player_x_lt_target", "player_x_eq_target"]
    names += ["player_y_gt_target", "player_y_lt_target", "player_y_eq_target"]
    names += ["heading_east", "heading_west", "heading_south", "heading_north"]
    return names


def window_offsets(view: int = 5, world_aligned: bool = False) -> np.ndarray:
    """Cell offsets of the window for each heading: int64 ``[4, view * view, 2]`` of ``(dx, dy)``.

    Parameters
    ----------
    view
        Window side in cells; odd and at least 1.
    world_aligned
        Keep the window aligned with the map instead of turning it with the agent.
    """
    if view < 1 or view % 2 == 0:
        raise ValueError(f"view must be an odd number of cells >= 1, got {view}")
    r = view // 2
    out = np.zeros((4, view * view, 2), dtype=np.int64)
    for h in range(4):
        fh = Heading.NORTH if world_aligned else h
        fx, fy = int(HEADING_DX[fh]), int(HEADING_DY[fh])
        rx, ry = fy, -fx  # the agent's right: forward turned clockwise
        for row in range(view):
            for col in range(view):
                ahead, right = r - row, col - r
                out[h, row * view + col] = (ahead * fx + right * rx, ahead * fy + right * ry)
    return out


@nb.njit(cache=True, error_model="numpy")
def _window_group(grid, outside, x, y, heading, offsets, base, out, m):
    """Write one window group: ``base + k`` for every window cell ``k`` where ``grid`` is set.

    ``base + n`` ("none") when there is none. Cells beyond the map count as ``outside``.

    Every cell's index is written at ``out[m]`` and ``m`` advances only on a hit: whether a
    cell is set is as good as random, and a branch on it was mispredicted often. The extra
    writes land at or past the group's end (an index is never below the count written
    before it), inside ``out``, and are overwritten or beyond the returned count.
    """
    n = offsets.shape[1]
    hgt, wid = grid.shape
    m0 = m
    for k in range(n):
        cx = x + offsets[heading, k, 0]
        cy = y + offsets[heading, k, 1]
        if cx < 0 or cy < 0 or cx >= wid or cy >= hgt:
            hit = outside
        else:
            hit = grid[cy, cx]
        out[m] = base + k
        m += np.int64(hit)
    out[m] = base + n
    return m + np.int64(m == m0)


@nb.njit(cache=True, error_model="numpy")
def encode_active(walls, goal, seen, x, y, heading, goal_cx, goal_cy, offsets, out):
    """Write the indices of the active inputs of state ``(x, y, heading)`` into ``out``.

    Parameters
    ----------
    walls, goal : bool [H, W]
        Wall and goal cells of the level (``[y, x]``); cells beyond the arrays count as wall.
    seen : bool [H, W]
        Cells seen by enemies at the current step (``fov[time_index(t)]``).
    x, y, heading
        Agent cell and heading index.
    goal_cx, goal_cy
        Cell of the goal point (``floor(goal_xy)``).
    offsets
        :func:`window_offsets` for the window in use.
    out : int32 [>= n_inputs]
        Receives the active indices in increasing order.

    Returns
    -------
    int
        How many indices were written.
    """
    n = offsets.shape[1]
    # typed values, not literals: numba compiles one _window_group for every call, not one per
    # constant (a fresh install compiles each version once)
    no, yes, zero = np.bool_(False), np.bool_(True), np.int64(0)
    m = _window_group(walls, yes, x, y, heading, offsets, zero, out, zero)  # walls; outside: wall
    m = _window_group(seen, no, x, y, heading, offsets, n + 1, out, m)  # enemies
    m = _window_group(goal, no, x, y, heading, offsets, 2 * (n + 1), out, m)  # target area
    base = 3 * (n + 1)
    if x > goal_cx:
        out[m] = base
    elif x < goal_cx:
        out[m] = base + 1
    else:
        out[m] = base + 2
    m += 1
    if y > goal_cy:
        out[m] = base + 3
    elif y < goal_cy:
        out[m] = base + 4
    else:
        out[m] = base + 5
    m += 1
    out[m] = base + 6 + HEADING_SENSOR_BIT[heading]
    return m + 1


def goal_cell(world: World) -> tuple[int, int]:
    """The cell holding the goal point, the reference of the target-direction sensors."""
    gx, gy = np.floor(np.asarray(world.goal_xy, dtype=float)).astype(int)
    return int(gx), int(gy)


def sense(
    world: World,
    t: int,
    x: int,
    y: int,
    heading: int,
    view: int = 5,
    world_aligned: bool = False,
) -> np.ndarray:
    """The dense input vector (``uint8 [n_inputs(view)]``) of the agent at cell (x, y) at step t.

    Parameters
    ----------
    world
        The compiled level.
    t
        World time step; beyond the horizon see :meth:`~stealthsim.world.world.World.time_index`.
    x, y, heading
        Agent cell and heading index (0 east, 1 north, 2 west, 3 south).
    view, world_aligned
        Window size and orientation (see the module docstring).
    """
    ti = world.time_index(int(t))
    idx = np.zeros(n_inputs(view), dtype=np.int32)
    gx, gy = goal_cell(world)
    m = encode_active(
        world.walls,
        world.goal,
        world.fov[ti],
        int(x),
        int(y),
        int(heading),
        gx,
        gy,
        window_offsets(view, world_aligned),
        idx,
    )
    vec = np.zeros(n_inputs(view), dtype=np.uint8)
    vec[idx[:m]] = 1
    return vec
