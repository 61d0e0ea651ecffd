"""The agent's sensors: what a player who sees only a small window around itself perceives.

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

import math
from typing import Any

import numba as nb
import numpy as np

from stealthsim.constants import HEADING_DX, HEADING_DY, Heading
from stealthsim.world.timing import frame_index, frame_indices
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
def _window_group(grid, outside, x, y, heading, offsets, base, out, m):  # noqa: ANN001
    """One window group: ``base + k`` for every window cell ``k`` where ``grid`` is set, and
    ``base + n`` ("none") when there is none. Cells beyond the map count as ``outside``."""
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
        if hit:
            out[m] = base + k
            m += 1
    if m == m0:
        out[m] = base + n
        m += 1
    return m


@nb.njit(cache=True, error_model="numpy")
def encode_active(walls, goal, seen, x, y, heading, goal_cx, goal_cy, offsets, out):  # noqa: ANN001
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
    m = _window_group(walls, True, x, y, heading, offsets, 0, out, 0)  # walls; outside is wall
    m = _window_group(seen, False, x, y, heading, offsets, n + 1, out, m)  # enemies
    m = _window_group(goal, False, x, y, heading, offsets, 2 * (n + 1), out, m)  # target area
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


# -- the player preset's extra senses ------------------------------------------------------------
# The ``player`` preset (stealthsim.agent.presets) sees more than the paper's 88 inputs, in groups
# appended after them, each switched by one entry of the int64 ``spec`` array the kernels take:
#
# ==========  ==========================================================================
# spec[k]     group
# ==========  ==========================================================================
# 0 NEXT      anticipation: the window's cells that will be seen within the next NEXT steps
#             (1: the next step only) -- what a player who watches the cones move expects: n + 1
# 1 ROUTE     route sense: the neighbours (ahead, right, behind, left) one step closer to the goal
#             along the free cells (the geodesic distance), and "none": 5
# 2 SLOTS     enemies themselves: the nearest ``SLOTS`` enemies in the player's line of sight
#             within ``SIGHT`` cells, each as direction x distance band, relative heading,
#             whether the player is inside its cone angle, or "none": ENEMY_BITS per slot
# 3 SIGHT     sight radius in cells for the enemy slots
# 4 AHEAD     steps ahead for each slot's "heading soon" (a guard about to turn round, the way a
#             camera sweeps): what a player who has watched a patrol expects
# 5 MEMORY    memory: the most recently seen enemy that is in no slot now, if seen within
#             MEMORY steps -- where it was last seen, which way it faced, how long ago
#             (needs SLOTS > 0; the kernels keep each agent's last sightings)
# 6 PATIENCE  patience: how long since the agent last got closer to the goal than ever before
#             in this entry (walking distance), in 4 bins: 0, 1 .. P/4 - 1, P/4 .. P - 1, >= P
#             steps (P = PATIENCE; 16 gives 0, 1-3, 4-15, >= 16): 4. What lets a deterministic
#             policy break a waiting cycle (the kernels keep each agent's best distance)
# 7 SOONPOS   each enemy slot also shows where its enemy will be AHEAD steps later (direction x
#             distance band from the player's cell now): how fast it closes in. +32 per slot
# ==========  ==========================================================================
#
# An enemy slot holds, one-hot per group: its direction from the player (8 sectors of 45 degrees,
# counter-clockwise from straight ahead) x distance band (< 2.5, < 4.5, < 7.5, up to SIGHT cells);
# its heading relative to the player's now and AHEAD steps later (same, left, opposite, right);
# whether the player is inside its cone angle; within its view range; whether it moves; or "none".
#
# All in the agent's turning frame, like the window. With every entry 0 the inputs are the
# paper's 88, in the paper's order, and the kernels compute exactly what they did before.
SPEC_NEXT, SPEC_ROUTE, SPEC_SLOTS, SPEC_SIGHT, SPEC_AHEAD, SPEC_MEMORY, SPEC_PATIENCE = range(7)
SPEC_SOONPOS = 7
SPEC_LEN = 8
#: Patience bins (spec[6] > 0).
PATIENCE_BITS = 4
#: Enemy-slot layout: 8 directions x 4 distance bands, heading now, heading soon, in cone, in
#: range, moving, none.
N_SECTORS, N_BANDS = 8, 4
_E_HEAD = N_SECTORS * N_BANDS
_E_SOON = _E_HEAD + 4
_E_CONE = _E_SOON + 4
_E_RANGE = _E_CONE + 1
_E_MOVES = _E_RANGE + 1
ENEMY_BITS = _E_MOVES + 2
#: Memory-slot layout: where the enemy was last seen (8 directions x 4 bands, from the player's
#: pose now), its heading then (relative to the player now), how long ago (4 bands), none.
_M_HEAD = N_SECTORS * N_BANDS
_M_AGE = _M_HEAD + 4
MEMORY_BITS = _M_AGE + 4 + 1
#: Upper edges of the age bands in steps (the last runs to the memory length).
AGE_EDGES = np.array([2.5, 5.5, 11.5], dtype=np.float64)
#: A memory array row that was never written (``last seen`` far in the past).
NEVER_SEEN = -1e18
#: Upper edges of the distance bands in cells (the last band runs to the sight radius).
BAND_EDGES = np.array([2.5, 4.5, 7.5], dtype=np.float64)
PAPER_SPEC = np.zeros(SPEC_LEN, dtype=np.int64)


def make_spec(
    anticipate: int,
    route: bool,
    enemy_slots: int,
    sight: int,
    ahead: int = 4,
    memory: int = 0,
    patience: int = 0,
    soon_position: bool = False,
) -> np.ndarray:
    """The int64 sensor ``spec`` of a configuration (see the table above)."""
    spec = np.zeros(SPEC_LEN, dtype=np.int64)
    spec[SPEC_SOONPOS] = int(bool(soon_position)) if enemy_slots > 0 else 0
    spec[SPEC_PATIENCE] = int(patience)
    spec[SPEC_MEMORY] = int(memory) if enemy_slots > 0 else 0
    spec[SPEC_AHEAD] = int(ahead)
    spec[SPEC_NEXT] = int(anticipate)
    spec[SPEC_ROUTE] = int(bool(route))
    spec[SPEC_SLOTS] = int(enemy_slots)
    spec[SPEC_SIGHT] = int(sight)
    return spec


def slot_bits(spec: np.ndarray) -> int:
    """Inputs per enemy slot: :data:`ENEMY_BITS`, plus the position soon with ``spec[7]``."""
    return ENEMY_BITS + (N_SECTORS * N_BANDS if spec[SPEC_SOONPOS] else 0)


def spec_inputs(view: int, spec: np.ndarray) -> int:
    """Length of the input vector for window ``view`` and sensor ``spec``."""
    n = view * view
    total = n_inputs(view)
    total += (n + 1) if spec[SPEC_NEXT] else 0
    total += 5 if spec[SPEC_ROUTE] else 0
    total += int(spec[SPEC_SLOTS]) * slot_bits(spec)
    total += MEMORY_BITS if spec[SPEC_MEMORY] > 0 else 0
    total += PATIENCE_BITS if spec[SPEC_PATIENCE] > 0 else 0
    return total


def spec_names(view: int, spec: np.ndarray) -> list[str]:
    """A readable name for every input of ``spec``, in order."""
    names = sensor_names(view)
    if spec[SPEC_NEXT]:
        names += [f"soon[r{k // view},c{k % view}]" for k in range(view * view)] + ["soon_none"]
    if spec[SPEC_ROUTE]:
        names += ["route_ahead", "route_right", "route_behind", "route_left", "route_none"]
    for s in range(int(spec[SPEC_SLOTS])):
        names += [f"enemy{s}_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)]
        rel = ("same", "left", "opposite", "right")
        names += [f"enemy{s}_faces_{r}" for r in rel]
        names += [f"enemy{s}_soon_faces_{r}" for r in rel]
        names += [f"enemy{s}_in_cone", f"enemy{s}_in_range", f"enemy{s}_moves", f"enemy{s}_none"]
        if spec[SPEC_SOONPOS]:
            names += [
                f"enemy{s}_soon_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)
            ]
    if spec[SPEC_MEMORY] > 0:
        names += [f"memory_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)]
        names += [f"memory_faced_{r}" for r in ("same", "left", "opposite", "right")]
        names += ["memory_age1", "memory_age2", "memory_age3", "memory_age4", "memory_none"]
    if spec[SPEC_PATIENCE] > 0:
        names += ["patience_0", "patience_1", "patience_2", "patience_3"]
    return names


def memory_rows(n_enemies: int) -> int:
    """Rows of an agent's memory array: one per enemy (at least one), then the patience row."""
    return max(1, n_enemies) + 1


def new_memory(n_enemies: int) -> np.ndarray:
    """A fresh memory for one agent: float64 [max(1, n) + 1, 4]; row e < n is enemy e's last
    sighting (x, y, heading, t), the last row the patience state (best distance, step it was
    reached, -, entry step); ``t = NEVER_SEEN`` marks a row never written."""
    mem = np.zeros((memory_rows(n_enemies), 4), dtype=np.float64)
    mem[:, 3] = NEVER_SEEN
    return mem


def soon_seen(fov: np.ndarray, period: int, steps: int) -> np.ndarray:
    """bool [T, H, W]: row ``t`` marks the cells seen at any of steps ``t + 1 .. t + steps``.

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


@nb.njit(cache=True, error_model="numpy")
def line_of_sight(walls, x0, y0, x1, y1):  # noqa: ANN001
    """Whether the segment from (x0, y0) to (x1, y1) (world units) crosses no wall cell.

    A grid traversal (Amanatides & Woo) over every cell the segment enters; the end cell itself is
    not tested (a camera may be mounted on a wall).
    """
    hgt, wid = walls.shape
    cx, cy = int(math.floor(x0)), int(math.floor(y0))
    ex, ey = int(math.floor(x1)), int(math.floor(y1))
    dx, dy = x1 - x0, y1 - y0
    sx = 1 if dx > 0 else -1
    sy = 1 if dy > 0 else -1
    inf = 1e30
    tdx = abs(1.0 / dx) if dx != 0 else inf
    tdy = abs(1.0 / dy) if dy != 0 else inf
    if dx > 0:
        tmx = (cx + 1 - x0) * tdx
    elif dx < 0:
        tmx = (x0 - cx) * tdx
    else:
        tmx = inf
    if dy > 0:
        tmy = (cy + 1 - y0) * tdy
    elif dy < 0:
        tmy = (y0 - cy) * tdy
    else:
        tmy = inf
    for _ in range(4 * (abs(ex - cx) + abs(ey - cy)) + 4):
        if cx == ex and cy == ey:
            return True
        if tmx < tmy:
            cx += sx
            tmx += tdx
        elif tmy < tmx:
            cy += sy
            tmy += tdy
        else:  # through a corner: both neighbours must be open (no peeking between walls)
            ax, ay = cx + sx, cy
            bx, by = cx, cy + sy
            if (ax == ex and ay == ey) or (bx == ex and by == ey):
                return True
            if ax < 0 or ay < 0 or ax >= wid or ay >= hgt or walls[ay, ax]:
                return False
            if bx < 0 or by < 0 or bx >= wid or by >= hgt or walls[by, bx]:
                return False
            cx += sx
            cy += sy
            tmx += tdx
            tmy += tdy
        if cx == ex and cy == ey:
            return True
        if cx < 0 or cy < 0 or cx >= wid or cy >= hgt or walls[cy, cx]:
            return False
    return True


@nb.njit(cache=True, error_model="numpy")
def encode_state(
    walls,
    sense_walls,
    goal,
    fov,
    soon,
    horizon,
    period,
    dist,
    enemies,
    n_enemies,
    enemy_fov,
    enemy_range,
    goal_cx,
    goal_cy,
    offsets,
    spec,
    t,
    x,
    y,
    heading,
    mem,
    out,
):  # noqa: ANN001
    """Write the active inputs of state ``(t, x, y, heading)`` under sensor ``spec`` into ``out``.

    The paper's inputs first (:func:`encode_active` on ``sense_walls`` and ``fov[t]``), then the
    groups ``spec`` switches on (see the table above). ``walls`` are the level's walls (for the
    lines of sight and the route), ``sense_walls`` what the wall sensors show (the walls, or with
    :func:`sensed_world` static cones as well), ``fov`` the sensed ``[T, H, W]`` grid, ``soon``
    its :func:`soon_seen` for ``spec[0]`` steps (any array when that group is off), ``dist``
    its :func:`goal_distances`, ``enemies`` its ``[T, E, 3]`` poses (the first ``n_enemies`` are
    real) and ``enemy_fov`` the cone angles in degrees. ``mem`` (float64
    ``[max(1, n_enemies) + 1, 4]``, :func:`new_memory`) is the agent's memory: with
    ``spec[5] > 0`` the enemies put in a slot are written into it (x, y, heading, t), with
    ``spec[6] > 0`` its last row keeps the patience state, so one agent's calls must come in
    time order. Returns how many indices were written.
    """
    ti = frame_index(t, horizon, period)
    m = encode_active(sense_walls, goal, fov[ti], x, y, heading, goal_cx, goal_cy, offsets, out)
    n = offsets.shape[1]
    hgt, wid = walls.shape
    base = 3 * (n + 1) + 10
    if spec[0] != 0:
        m = _window_group(soon[ti], False, x, y, heading, offsets, base, out, m)
        base += n + 1
    if spec[1] != 0:
        here = dist[y, x]
        m0 = m
        for rel in range(4):  # ahead, right, behind, left
            hh = (heading - rel) % 4
            cx = x + HEADING_DX[hh]
            cy = y + HEADING_DY[hh]
            if cx >= 0 and cy >= 0 and cx < wid and cy < hgt and not walls[cy, cx]:
                d = dist[cy, cx]
                if d >= 0 and (here < 0 or d < here):
                    out[m] = base + rel
                    m += 1
        if m == m0:
            out[m] = base + 4
            m += 1
        base += 5
    slots = spec[2]
    if slots > 0:
        soon = enemies[frame_index(t + spec[4], horizon, period)]
        after = enemies[frame_index(t + 1, horizon, period)]
        m = _encode_enemies(
            walls,
            enemies[ti],
            soon,
            after,
            n_enemies,
            enemy_fov,
            enemy_range,
            x,
            y,
            heading,
            slots,
            spec[3],
            base,
            out,
            m,
            t,
            mem,
            spec[5],
            spec[7],
        )
        width = ENEMY_BITS + (N_SECTORS * N_BANDS if spec[7] != 0 else 0)
        base += slots * width + (MEMORY_BITS if spec[5] > 0 else 0)
    if spec[6] > 0:
        m = _encode_patience(dist[y, x], t, mem[mem.shape[0] - 1], spec[6], base, out, m)
    return m


@nb.njit(cache=True, error_model="numpy")
def _encode_patience(d, t, row, patience, base, out, m):  # noqa: ANN001
    """The patience bin: steps since the walking distance ``d`` last fell below its best of
    this entry. ``row`` (the memory's last row) keeps the best distance and the step it was
    reached; a row marked ``NEVER_SEEN`` (a new entry or a restart) starts again at ``t``."""
    if row[3] == NEVER_SEEN:
        row[0], row[1], row[3] = d if d >= 0 else 1e18, t, t
    elif d >= 0 and d < row[0]:
        row[0], row[1] = d, t
    wait = t - row[1]
    if wait <= 0:
        k = 0
    elif wait < max(2, patience // 4):
        k = 1
    elif wait < patience:
        k = 2
    else:
        k = 3
    out[m] = base + k
    return m + 1


@nb.njit(cache=True, error_model="numpy")
def _where(px, py, agent_deg, ex, ey, d):  # noqa: ANN001
    """Bit of ``(ex, ey)`` seen from ``(px, py)``: sector (8 of 45 degrees, counter-clockwise,
    sector 0 centred straight ahead) x distance band (``d``, :data:`BAND_EDGES`)."""
    band = 0
    while band < N_BANDS - 1 and d >= BAND_EDGES[band]:
        band += 1
    bearing = math.degrees(math.atan2(ey - py, ex - px)) - agent_deg
    sector = int(math.floor(((bearing + 22.5) % 360.0) / 45.0)) % N_SECTORS
    return sector * N_BANDS + band


@nb.njit(cache=True, error_model="numpy")
def _relative(deg, agent_deg):  # noqa: ANN001
    """A heading relative to the player's: 0 same, 1 left, 2 opposite, 3 right (90-degree bins)."""
    return int(math.floor((((deg - agent_deg) + 45.0) % 360.0) / 90.0)) % 4


@nb.njit(cache=True, error_model="numpy")
def _encode_enemies(
    walls,
    poses,
    soon,
    after,
    n_enemies,
    enemy_fov,
    enemy_range,
    x,
    y,
    heading,
    slots,
    sight,
    base,
    out,
    m,
    t,
    mem,
    memory,
    soon_pos,
):  # noqa: ANN001
    """The enemy slots (nearest visible enemies first) and the memory slot, one-hot groups."""
    width = ENEMY_BITS + (N_SECTORS * N_BANDS if soon_pos != 0 else 0)
    px, py = x + 0.5, y + 0.5
    agent_deg = 90.0 * heading
    sight2 = float(sight) * float(sight)
    # Selection without allocation (this runs every step): each slot takes the nearest enemy not
    # taken or rejected yet (ties: file order), testing the line of sight only for that one.
    # ``used`` is a bit mask; levels with more than 64 enemies keep a boolean array instead.
    used = np.int64(0)
    many = n_enemies > 64
    used_many = np.zeros(n_enemies if many else 1, np.bool_)
    for _slot in range(slots):
        e = -1
        while True:
            best, best_d2 = -1, sight2
            for c in range(n_enemies):
                taken = used_many[c] if many else (used >> c) & 1
                if taken:
                    continue
                d2 = (poses[c, 0] - px) ** 2 + (poses[c, 1] - py) ** 2
                if d2 < best_d2 or (d2 == best_d2 and best < 0):
                    best, best_d2 = c, d2
            if best < 0:
                break
            if many:
                used_many[best] = True
            else:
                used |= np.int64(1) << best
            if line_of_sight(walls, px, py, poses[best, 0], poses[best, 1]):
                e = best
                break
        if e < 0:
            out[m] = base + ENEMY_BITS - 1
            m += 1
            base += width
            continue
        ex, ey, edeg = poses[e, 0], poses[e, 1], poses[e, 2]
        d = math.sqrt(best_d2)
        out[m] = base + _where(px, py, agent_deg, ex, ey, d)
        m += 1
        out[m] = base + _E_HEAD + _relative(edeg, agent_deg)
        m += 1
        out[m] = base + _E_SOON + _relative(soon[e, 2], agent_deg)
        m += 1
        # is the player inside the enemy's cone angle (whatever the range)?
        to_player = math.degrees(math.atan2(py - ey, px - ex))
        off = abs(((to_player - edeg) + 180.0) % 360.0 - 180.0)
        if d < 1e-9 or off <= 0.5 * enemy_fov[e]:
            out[m] = base + _E_CONE
            m += 1
        if d <= enemy_range[e]:
            out[m] = base + _E_RANGE
            m += 1
        if after[e, 0] != ex or after[e, 1] != ey:
            out[m] = base + _E_MOVES
            m += 1
        if soon_pos != 0:  # where it will be AHEAD steps later, seen from the player's cell now
            sx, sy = soon[e, 0], soon[e, 1]
            ds = math.sqrt((sx - px) ** 2 + (sy - py) ** 2)
            out[m] = base + ENEMY_BITS + _where(px, py, agent_deg, sx, sy, ds)
            m += 1
        base += width
        if memory > 0:
            mem[e, 0], mem[e, 1], mem[e, 2], mem[e, 3] = ex, ey, edeg, t
    if memory <= 0:
        return m
    # the memory slot: the most recent sighting of an enemy in no slot now (ties: file order)
    best, best_t = -1, t - memory - 1.0
    for c in range(n_enemies):
        seen_at = mem[c, 3]
        if seen_at != t and seen_at > best_t:
            best, best_t = c, seen_at
    if best < 0:
        out[m] = base + MEMORY_BITS - 1
        return m + 1
    mx, my, mdeg = mem[best, 0], mem[best, 1], mem[best, 2]
    d = math.sqrt((mx - px) ** 2 + (my - py) ** 2)
    out[m] = base + _where(px, py, agent_deg, mx, my, d)
    m += 1
    out[m] = base + _M_HEAD + _relative(mdeg, agent_deg)
    m += 1
    age = t - best_t
    k = 0
    while k < 3 and age >= AGE_EDGES[k]:
        k += 1
    out[m] = base + _M_AGE + k
    return m + 1


def level_sensors(world: World, config: Any) -> tuple[Any, ...]:
    """What :func:`encode_state` reads of one level under ``config``, in its argument order.

    ``(walls, sense_walls, goal, fov, soon, horizon, period, dist, enemies, n_enemies,
    enemy_fov, enemy_range, goal_cx, goal_cy, offsets, spec)``: the sensed walls and seen cells
    (:func:`sensed_world`), the anticipation grid (:func:`soon_seen`), the walking distance
    (:func:`level_distances`) and the window, built once per level; the replay and
    :func:`state_inputs` pass it on as ``*level_sensors(world, config)``.
    """
    spec = config.spec()
    sense_walls, sense_fov = sensed_world(world.walls, world.fov, config.static_as_walls)
    soon = soon_seen(sense_fov, world.period, int(spec[0])) if spec[0] else sense_fov
    gx, gy = goal_cell(world)
    return (
        world.walls,
        sense_walls,
        world.goal,
        sense_fov,
        soon,
        world.horizon,
        world.period,
        level_distances(world),
        np.asarray(world.enemies, dtype=np.float64),
        world.n_enemies,
        np.asarray(world.enemy_fov, dtype=np.float64),
        np.asarray(world.enemy_range, dtype=np.float64),
        gx,
        gy,
        window_offsets(config.view, config.world_aligned),
        spec,
    )


def state_inputs(world: World, config: Any, t: int, x: int, y: int, heading: int) -> np.ndarray:
    """The active input indices (int32, increasing per group) of a state under ``config``.

    The Python form of what the trainer and the replay compute with :func:`encode_state`, for
    any :class:`~stealthsim.agent.config.TrainConfig` (tests, diagnostics, the docs' figures),
    as for an agent that has just entered (an empty sighting memory).
    """
    idx = np.zeros(config.inputs, dtype=np.int32)
    sensors = level_sensors(world, config)
    mem = new_memory(world.n_enemies)
    n = encode_state(*sensors, int(t), int(x), int(y), int(heading), mem, idx)
    return idx[:n].copy()
