"""The full sensor encoding: :func:`encode_state`, the paper's inputs plus the groups ``spec`` adds.

The numba kernel :func:`encode_state` writes the active inputs of one state under a sensor
``spec`` (:mod:`stealthsim.agent.sensors.spec`): the paper's window groups
(:func:`~stealthsim.agent.sensors.paper.encode_active`), anticipation, route sense, the enemy
slots with their sight lines (:func:`line_of_sight`), the memory slot and patience. The trainer
and the replay call it from their kernels; :func:`level_sensors` bundles what it reads of one
level and :func:`state_inputs` is its Python form for one state.
"""

from __future__ import annotations

import math
from collections import namedtuple
from typing import Any

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.agent.sensors.paper import _window_group, encode_active, goal_cell, window_offsets
from stealthsim.agent.sensors.spec import (
    _E_CONE,
    _E_HEAD,
    _E_MOVES,
    _E_RANGE,
    _E_SOON,
    _M_AGE,
    _M_HEAD,
    AGE_EDGES,
    BAND_EDGES,
    ENEMY_BITS,
    MEMORY_BITS,
    N_BANDS,
    N_SECTORS,
    NEVER_SEEN,
    new_memory,
)
from stealthsim.agent.sensors.tables import level_distances, sensed_world, soon_seen
from stealthsim.constants import HEADING_DX, HEADING_DY
from stealthsim.world.timing import frame_index
from stealthsim.world.world import World


@nb.njit(cache=True, error_model="numpy")
def line_of_sight(walls, x0, y0, x1, y1):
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


#: What :func:`encode_state` reads of one level: one struct (a named tuple of arrays and numbers)
#: that :func:`level_sensors` builds once per level and the kernels pass on as it is.
LevelSensors = namedtuple(
    "LevelSensors",
    [
        "walls",
        "sense_walls",
        "goal",
        "fov",
        "soon",
        "horizon",
        "period",
        "dist",
        "enemies",
        "n_enemies",
        "enemy_fov",
        "enemy_range",
        "goal_cx",
        "goal_cy",
        "offsets",
        "spec",
    ],
)


# Inlined into its callers (the parts it calls stay calls): as a call, every step passed the
# level's struct of arrays and unpacked it again, taking a reference to each array on the way in
# and dropping it on the way out; inlined, the trainer ran 10-15 % faster (alternating pairs,
# same bytes) for about 2.5 s more of its one cold compile.
@nb.njit(cache=True, error_model="numpy", inline="always")
def encode_state(sensors, t, x, y, heading, mem, out):
    """Write the active inputs of state ``(t, x, y, heading)`` under sensor ``spec`` into ``out``.

    ``sensors`` is the level's :data:`LevelSensors`. The paper's inputs first
    (:func:`encode_active` on ``sense_walls`` and ``fov[t]``), then the groups ``spec`` switches
    on (the table in :mod:`~stealthsim.agent.sensors.spec`). ``walls``
    are the level's walls (for the lines of sight and the route), ``sense_walls`` what the wall
    sensors show (the walls, or with :func:`sensed_world` static cones as well), ``fov`` the
    sensed ``[T, H, W]`` grid, ``soon`` its :func:`soon_seen` for ``spec[0]`` steps (any array
    when that group is off), ``dist`` its :func:`goal_distances`, ``enemies`` its ``[T, E, 3]``
    poses (the first ``n_enemies`` are real) and ``enemy_fov`` the cone angles in degrees.
    ``mem`` (float64 ``[max(1, n_enemies) + 1, 4]``, :func:`new_memory`) is the agent's memory:
    with ``spec[5] > 0`` the enemies put in a slot are written into it (x, y, heading, t), with
    ``spec[6] > 0`` its last row keeps the patience state, so one agent's calls must come in
    time order. Returns how many indices were written.
    """
    (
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
    ) = sensors
    ti = frame_index(t, horizon, period)
    m = encode_active(sense_walls, goal, fov[ti], x, y, heading, goal_cx, goal_cy, offsets, out)
    n = offsets.shape[1]
    hgt, wid = walls.shape
    base = 3 * (n + 1) + 10
    if spec[0] != 0:
        m = _window_group(soon[ti], np.bool_(False), x, y, heading, offsets, base, out, m)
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
def _encode_patience(d, t, row, patience, base, out, m):
    """The patience bin: steps since the walking distance ``d`` last fell below its best.

    The best is that of this entry. ``row`` (the memory's last row) keeps the best distance and
    the step it was reached; a row marked ``NEVER_SEEN`` (a new entry or a restart) starts again
    at ``t``.
    """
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
def _where(px, py, agent_deg, ex, ey, d):
    """Bit of ``(ex, ey)`` seen from ``(px, py)``: its sector x distance band.

    Sectors are 8 of 45 degrees, counter-clockwise, sector 0 centred straight ahead; the band is
    that of the distance ``d`` (:data:`BAND_EDGES`).
    """
    band = 0
    while band < N_BANDS - 1 and d >= BAND_EDGES[band]:
        band += 1
    bearing = math.degrees(math.atan2(ey - py, ex - px)) - agent_deg
    sector = int(math.floor(((bearing + 22.5) % 360.0) / 45.0)) % N_SECTORS
    return sector * N_BANDS + band


@nb.njit(cache=True, error_model="numpy")
def _relative(deg, agent_deg):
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
):
    """The enemy slots (nearest visible enemies first) and the memory slot, one-hot groups."""
    width = ENEMY_BITS + (N_SECTORS * N_BANDS if soon_pos != 0 else 0)
    px, py = x + 0.5, y + 0.5
    agent_deg = 90.0 * heading
    sight2 = float(sight) * float(sight)
    # Selection without allocation (this runs every step): each slot takes the nearest enemy not
    # taken or rejected yet (ties: file order), testing the line of sight only for that one.
    # Enemies are taken in increasing (squared distance, index) order, so the ones taken so far
    # are exactly those up to the last taken, ``(last_d2, last)``: no mask, however many enemies.
    last, last_d2 = -1, 0.0
    for _slot in range(slots):
        e = -1
        while True:
            best, best_d2 = -1, sight2
            for c in range(n_enemies):
                d2 = (poses[c, 0] - px) ** 2 + (poses[c, 1] - py) ** 2
                if last >= 0 and (d2 < last_d2 or (d2 == last_d2 and c <= last)):
                    continue  # taken or rejected already
                if d2 < best_d2 or (d2 == best_d2 and best < 0):
                    best, best_d2 = c, d2
            if best < 0:
                break
            last, last_d2 = best, best_d2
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


def level_sensors(world: World, config: Any) -> LevelSensors:
    """What :func:`encode_state` reads of one level under ``config``: its :data:`LevelSensors`.

    ``(walls, sense_walls, goal, fov, soon, horizon, period, dist, enemies, n_enemies,
    enemy_fov, enemy_range, goal_cx, goal_cy, offsets, spec)``: the sensed walls and seen cells
    (:func:`sensed_world`), the anticipation grid (:func:`soon_seen`), the walking distance
    (:func:`level_distances`) and the window, built once per level; the replay and
    :func:`state_inputs` pass it on as it is.
    """
    spec = config.spec()
    sense_walls, sense_fov = sensed_world(world.walls, world.fov, config.static_as_walls)
    soon = soon_seen(sense_fov, world.period, int(spec[0])) if spec[0] else sense_fov
    gx, gy = goal_cell(world)
    return LevelSensors(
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
    n = encode_state(sensors, int(t), int(x), int(y), int(heading), mem, idx)
    return idx[:n].copy()
