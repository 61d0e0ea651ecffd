"""The player preset's extra inputs and its shaped reward, against independent references.

* The extra input groups of :func:`stealthsim.agent.sensors.encode_state` (the anticipation
  window of cells seen within the next ``spec[0]`` steps, route sense, enemy slots) against a
  plain-Python reference written here from their documented meaning (line of sight through
  shapely), on hand-made frames. The sensors show the level as it is (``sense_walls`` = walls).
* With every spec entry 0 the encoder is exactly the paper's :func:`encode_active`.
* The potential-based shaping keeps the optimal policy: value iteration in the test, under the
  agent's own dynamics, with the base and with the shaped reward, checked against the exact
  search.
* :func:`goal_distances` against a plain breadth-first search.
"""

from __future__ import annotations

import inspect
import math
from collections import deque

import numpy as np
import pytest
from conftest import grid_world
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from stealthsim.agent.dynamics import (
    CAUGHT,
    COLLISION,
    GOAL,
    OK,
    potential,
    reward,
    shaped_reward,
    step,
    step_world,
)
from stealthsim.agent.sensors import (
    PAPER_SPEC,
    encode_active,
    encode_state,
    goal_cell,
    goal_distances,
    level_distances,
    make_spec,
    n_inputs,
    new_memory,
    sense,
    sensor_names,
    soon_seen,
    spec_inputs,
    spec_names,
    window_offsets,
)
from stealthsim.agent.sensors.encode import LevelSensors
from stealthsim.constants import Action
from stealthsim.planners.search import entry_safety, plan_optimal
from stealthsim.world.timing import frame_index
from stealthsim.world.world import CAMERA, GUARD, World

VIEW = 5
N = VIEW * VIEW
PAPER = 3 * (N + 1) + 10  # 88
# The documented enemy-slot layout: 8 directions x 4 distance bands, heading now (same, left,
# opposite, right), heading AHEAD steps later, in cone, in range, moving, none; bands end at 2.5,
# 4.5 and 7.5 cells (the last runs to the sight radius).
SECTORS, BANDS = 8, 4
E_HEAD = SECTORS * BANDS
E_SOON = E_HEAD + 4
E_CONE, E_RANGE, E_MOVES, E_NONE = E_SOON + 4, E_SOON + 5, E_SOON + 6, E_SOON + 7
SLOT_BITS = E_NONE + 1
BAND_UPPER = (2.5, 4.5, 7.5)
STAY = int(Action.STAY)


# -- helpers --------------------------------------------------------------------------------------
def call_encode_state(**args):
    """Call ``encode_state`` with its arguments by name: the level's fields and the state's."""
    params = list(inspect.signature(encode_state.py_func).parameters)[1:]  # after `sensors`
    missing = (set(LevelSensors._fields) | set(params)) - set(args)
    assert not missing, f"encode_state reads arguments this test does not know: {missing}"
    sensors = LevelSensors(*[args[f] for f in LevelSensors._fields])
    return encode_state(sensors, *[args[p] for p in params])


def encode(world: World, spec: np.ndarray, t: int, x: int, y: int, heading: int, dist=None):
    """The dense vector of the indices ``encode_state`` writes (checked increasing, unique).

    The sensors show the level as it is (``sense_walls`` the walls, the fov unchanged).
    """
    if dist is None:
        dist = goal_distances(world.walls, world.goal)
    gx, gy = goal_cell(world)
    total = spec_inputs(VIEW, spec)
    out = np.full(total + 8, -1, dtype=np.int32)
    m = call_encode_state(
        walls=world.walls,
        sense_walls=world.walls,
        goal=world.goal,
        fov=world.fov,
        soon=soon_seen(world.fov, world.period, int(spec[0])) if spec[0] else world.fov,
        horizon=world.horizon,
        period=world.period,
        dist=np.ascontiguousarray(dist, dtype=np.int32),
        enemies=np.ascontiguousarray(world.enemies, dtype=np.float64),
        n_enemies=world.n_enemies,
        enemy_fov=np.ascontiguousarray(world.enemy_fov, dtype=np.float64),
        enemy_range=np.ascontiguousarray(world.enemy_range, dtype=np.float64),
        goal_cx=gx,
        goal_cy=gy,
        offsets=window_offsets(VIEW),
        spec=np.ascontiguousarray(spec, dtype=np.int64),
        t=int(t),
        x=int(x),
        y=int(y),
        heading=int(heading),
        mem=new_memory(world.n_enemies),
        out=out,
    )
    idx = out[:m]
    assert np.all(np.diff(idx) > 0), f"indices not strictly increasing: {idx}"
    assert m == 0 or (idx[0] >= 0 and idx[-1] < total)
    vec = np.zeros(total, dtype=np.uint8)
    vec[idx] = 1
    return vec


def bfs_distances(walls: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Walking distance (4-connected, free cells) to the goal cells; -1 unreachable or wall."""
    h, w = walls.shape
    dist = np.full((h, w), -1, dtype=np.int64)
    queue: deque[tuple[int, int]] = deque()
    for y in range(h):
        for x in range(w):
            if goal[y, x] and not walls[y, x]:
                dist[y, x] = 0
                queue.append((x, y))
    while queue:
        x, y = queue.popleft()
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            nx, ny = x + dx, y + dy
            if 0 <= nx < w and 0 <= ny < h and not walls[ny, nx] and dist[ny, nx] < 0:
                dist[ny, nx] = dist[y, x] + 1
                queue.append((nx, ny))
    return dist


def agent_frame(heading: int) -> tuple[tuple[int, int], tuple[int, int], tuple[int, int]]:
    """(ahead, right, left) unit cell steps of a heading (0 east, counter-clockwise)."""
    a = math.radians(90 * heading)
    fx, fy = round(math.cos(a)), round(math.sin(a))
    return (fx, fy), (fy, -fx), (-fy, fx)


def window_picture(grid: np.ndarray, x: int, y: int, heading: int) -> np.ndarray:
    """The window of a bool grid in the agent's turning frame, flattened (outside: False).

    Built as the map drawn around the agent (row 0 the largest y, column 0 the smallest x, which
    is what an agent facing north sees) and turned so that the agent's heading points up.
    """
    r = VIEW // 2
    h, w = grid.shape
    north = np.zeros((VIEW, VIEW), dtype=bool)
    for row in range(VIEW):
        for col in range(VIEW):
            cx, cy = x + col - r, y + r - row
            if 0 <= cx < w and 0 <= cy < h:
                north[row, col] = grid[cy, cx]
    return np.rot90(north, k=(1 - heading) % 4).ravel()


def with_none(bits: np.ndarray) -> np.ndarray:
    bits = np.asarray(bits, dtype=np.uint8)
    return np.append(bits, np.uint8(not bits.any()))


def visible(walls: np.ndarray, px: float, py: float, ex: float, ey: float) -> bool:
    """Line of sight: the segment enters the interior of no wall cell but the enemy's own."""
    seg = LineString([(px, py), (ex, ey)])
    own = (math.floor(ex), math.floor(ey))
    for cy, cx in np.argwhere(walls):
        if (cx, cy) == own:
            continue
        if seg.relate_pattern(box(cx, cy, cx + 1, cy + 1), "T********"):
            return False
    return True


def wall_corners(walls: np.ndarray) -> list[Point]:
    corners = set()
    for cy, cx in np.argwhere(walls):
        corners |= {(cx, cy), (cx + 1, cy), (cx, cy + 1), (cx + 1, cy + 1)}
    return [Point(c) for c in sorted(corners)]


def _near_half(value: float, tol: float = 1e-6) -> bool:
    """Whether ``value`` is (nearly) half-way between two integers: a rounding boundary."""
    return abs(abs(value - math.floor(value)) - 0.5) < tol


def relative_heading(edeg: float, heading: int) -> tuple[int, bool]:
    """An enemy heading relative to the agent's: 0 same, 1 left, 2 opposite, 3 right (nearest),
    and whether it lies on a bin edge."""
    turn = (edeg - 90.0 * heading) % 360.0  # counter-clockwise from the agent's heading
    return round(turn / 90.0) % 4, _near_half(turn / 90.0)


def enemy_facts(
    world: World, t: int, x: int, y: int, heading: int, e: int, sight: float, ahead: int
):
    """The documented meaning of enemy ``e`` for the agent at (x, y, heading) at step t.

    Returns ``(visible, distance, bits, degenerate)``, ``bits`` the slot's active offsets when
    visible. ``degenerate`` flags a frame on a convention boundary, which is not compared: the
    segment through a wall corner (a grid traversal that forbids peeking between two walls and a
    polygon test that sees through a touching corner disagree there), or a distance, bearing or
    angle exactly on the edge of a bin (sight radius, band, view range, sector, heading, cone).
    """
    ti = world.time_index(t)
    ex, ey, edeg = (float(v) for v in world.enemies[ti, e])
    later = world.enemies[world.time_index(t + ahead), e]
    after = world.enemies[world.time_index(t + 1), e]
    px, py = x + 0.5, y + 0.5
    vx, vy = ex - px, ey - py
    d = math.hypot(vx, vy)
    if d > sight + 1e-6:
        return False, d, [], False
    seg = LineString([(px, py), (ex, ey)])
    degenerate = abs(d - sight) < 1e-6 or d < 1e-6
    degenerate |= any(seg.distance(c) < 1e-7 for c in wall_corners(world.walls))
    seen = d <= sight and visible(world.walls, px, py, ex, ey)
    if not seen:
        return False, d, [], degenerate
    (fx, fy), _, (lx, ly) = agent_frame(heading)
    bearing = math.degrees(math.atan2(vx * lx + vy * ly, vx * fx + vy * fy))  # ccw from ahead
    degenerate |= _near_half(bearing / 45.0)
    sector = round(bearing / 45.0) % SECTORS
    degenerate |= any(abs(d - edge) < 1e-6 for edge in BAND_UPPER)
    band = sum(d >= edge for edge in BAND_UPPER)
    rel, edge = relative_heading(edeg, heading)
    degenerate |= edge
    rel_later, edge = relative_heading(float(later[2]), heading)  # vs the agent's heading now
    degenerate |= edge
    # the angle between the enemy's heading and its direction to the player
    ux, uy = px - ex, py - ey
    cos_off = (ux * math.cos(math.radians(edeg)) + uy * math.sin(math.radians(edeg))) / d
    off = math.degrees(math.acos(max(-1.0, min(1.0, cos_off))))
    half = 0.5 * float(world.enemy_fov[e])
    degenerate |= abs(off - half) < 1e-6
    in_range = d <= float(world.enemy_range[e])
    degenerate |= abs(d - float(world.enemy_range[e])) < 1e-6
    moves = (float(after[0]), float(after[1])) != (ex, ey)  # its position at the next step
    bits = [sector * BANDS + band, E_HEAD + rel, E_SOON + rel_later]
    bits += [E_CONE] * (off <= half) + [E_RANGE] * in_range + [E_MOVES] * moves
    return True, d, bits, degenerate


def reference_extra(world: World, spec: np.ndarray, t: int, x: int, y: int, heading: int):
    """The extra groups (next, route, slots) as a dense vector, and whether any was degenerate."""
    parts: list[np.ndarray] = []
    degenerate = False
    if spec[0]:
        # cells seen at any of the next spec[0] steps
        soon = np.zeros_like(world.walls)
        for k in range(1, int(spec[0]) + 1):
            soon |= world.fov[world.time_index(t + k)]
        parts.append(with_none(window_picture(soon, x, y, heading)))
    if spec[1]:
        dist = bfs_distances(world.walls, world.goal)
        here = dist[y, x]
        ahead, right, left = agent_frame(heading)
        behind = (-ahead[0], -ahead[1])
        bits = []
        h, w = world.walls.shape
        for dx, dy in (ahead, right, behind, left):
            nx, ny = x + dx, y + dy
            closer = False
            if 0 <= nx < w and 0 <= ny < h and not world.walls[ny, nx] and dist[ny, nx] >= 0:
                # one step closer along the free cells; from a cell that cannot reach the goal
                # (infinitely far) any cell that can is closer
                closer = here < 0 or dist[ny, nx] == here - 1
            bits.append(closer)
        parts.append(with_none(bits))
    slots, sight, ahead = int(spec[2]), float(spec[3]), int(spec[4])
    if slots:
        seen = []
        for e in range(world.n_enemies):
            ok, d, bits, degen = enemy_facts(world, t, x, y, heading, e, sight, ahead)
            degenerate |= degen
            if ok:
                seen.append((d, bits))
        seen.sort(key=lambda item: item[0])  # stable: equal distances keep file order
        if any(abs(a[0] - b[0]) < 1e-9 for a, b in zip(seen, seen[1:], strict=False)):
            degenerate = True
        for s in range(slots):
            slot = np.zeros(SLOT_BITS, dtype=np.uint8)
            slot[seen[s][1] if s < len(seen) else [E_NONE]] = 1
            parts.append(slot)
    extra = np.concatenate(parts) if parts else np.zeros(0, np.uint8)
    return extra.astype(np.uint8), degenerate


def reference_dense(world: World, spec: np.ndarray, t: int, x: int, y: int, heading: int):
    """The paper's 88 (:func:`sense`, tested on its own) followed by the reference extra groups."""
    extra, degenerate = reference_extra(world, spec, t, x, y, heading)
    return np.concatenate([sense(world, t, x, y, heading), extra]), degenerate


def active_extra_names(vec: np.ndarray, spec: np.ndarray) -> set[str]:
    names = spec_names(VIEW, spec)
    return {names[i] for i in np.flatnonzero(vec) if i >= PAPER}


def set_enemies(world: World, poses, kinds, fovs, ranges=None) -> World:
    """Give a hand-made world its enemies: poses [T, n, 3] (or [n, 3], the same at every step)."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, len(kinds), 3)
    if poses.shape[0] == 1:
        poses = np.repeat(poses, world.horizon, axis=0)
    assert poses.shape == (world.horizon, len(kinds), 3)
    world.enemies = poses
    world.enemy_kind = np.asarray(kinds, dtype=np.int8)
    world.enemy_fov = np.asarray(fovs, dtype=np.float64)
    world.enemy_range = np.asarray(ranges if ranges is not None else [5.0] * len(kinds), float)
    return world


def test_layout_of_the_extra_groups():
    spec = make_spec(1, True, 2, 12, 4)
    assert spec.tolist() == [1, 1, 2, 12, 4, 0, 0, 0]
    assert spec_inputs(VIEW, spec) == PAPER + (N + 1) + 5 + 2 * SLOT_BITS
    names = spec_names(VIEW, spec)
    assert len(names) == spec_inputs(VIEW, spec)
    assert names[:PAPER] == sensor_names(VIEW)
    assert names[PAPER] == "soon[r0,c0]" and names[PAPER + N] == "soon_none"
    route = PAPER + N + 1
    assert names[route : route + 5] == [
        "route_ahead",
        "route_right",
        "route_behind",
        "route_left",
        "route_none",
    ]
    slot = route + 5
    assert names[slot] == "enemy0_dir0_band0" and names[slot + 1] == "enemy0_dir0_band1"
    assert names[slot + BANDS] == "enemy0_dir1_band0"
    assert names[slot + E_HEAD : slot + E_HEAD + 4] == [
        "enemy0_faces_same",
        "enemy0_faces_left",
        "enemy0_faces_opposite",
        "enemy0_faces_right",
    ]
    assert names[slot + E_SOON] == "enemy0_soon_faces_same"
    assert names[slot + E_CONE : slot + SLOT_BITS + 1] == [
        "enemy0_in_cone",
        "enemy0_in_range",
        "enemy0_moves",
        "enemy0_none",
        "enemy1_dir0_band0",
    ]


# -- 1a: the next-seen window -----------------------------------------------------------------
# A 9 x 9 room, agent at (4, 4), wall at (4, 2). Step 1 sees (3, 5) (only now) and (5, 5) (now
# and next); step 2 sees (5, 5), (6, 3) and (2, 6) (only next) and (8, 8) (outside the window).
# Step 3 sees nothing; step 0 (what step 4 = T shows, period 4) sees (4, 5).
ROOM = [
    ".........",
    ".........",
    "......G..",
    ".........",
    "....S....",
    ".........",
    "....#....",
    ".........",
    ".........",
]


def next_seen_world() -> World:
    fov = np.zeros((4, 9, 9), dtype=bool)
    for t, cells in {0: [(4, 5)], 1: [(3, 5), (5, 5)], 2: [(5, 5), (6, 3), (2, 6), (8, 8)]}.items():
        for x, y in cells:
            fov[t, y, x] = True
    world = grid_world(ROOM, fov=fov)
    world.meta["period"] = 4
    return world


# window index of (5, 5), (6, 3), (2, 6) per heading, worked out by hand: row 0 is the row
# farthest ahead, each row runs from the agent's left to its right
NEXT_BY_HAND = {
    1: {8, 19, 0},  # north: the map as drawn, row = 6 - y, col = x - 2
    0: {6, 3, 20},  # east: row = 2 - dx, col = 2 - dy
    3: {16, 5, 24},  # south: row = 2 + dy, col = 2 - dx
    2: {18, 21, 4},  # west: row = 2 + dx, col = 2 + dy
}
NOW_BY_HAND = {1: {6, 8}, 0: {16, 6}, 3: {18, 16}, 2: {8, 18}}  # (3, 5) and (5, 5) at step 1


@pytest.mark.parametrize("heading", [0, 1, 2, 3])
def test_next_seen_window_every_heading(heading):
    world = next_seen_world()
    spec = make_spec(1, False, 0, 12)  # anticipate 1: the next step only
    assert spec_inputs(VIEW, spec) == PAPER + N + 1
    vec = encode(world, spec, 1, 4, 4, heading)
    want, _ = reference_dense(world, spec, 1, 4, 4, heading)
    np.testing.assert_array_equal(vec, want)
    # by hand: exactly the cells seen at t + 1 (seen only now: not; outside the window: not)
    assert set(np.flatnonzero(vec[PAPER:]).tolist()) == NEXT_BY_HAND[heading]
    assert set(np.flatnonzero(vec[N + 1 : 2 * N + 1]).tolist()) == NOW_BY_HAND[heading]
    # the only cell seen both now and next, (5, 5), is in both pictures
    assert len(NEXT_BY_HAND[heading] & NOW_BY_HAND[heading]) == 1
    # anticipating two steps from step 0: steps 1 and 2 together, (3, 5) included
    two = make_spec(2, False, 0, 12)
    vec = encode(world, two, 0, 4, 4, heading)
    np.testing.assert_array_equal(vec, reference_dense(world, two, 0, 4, 4, heading)[0])
    assert set(np.flatnonzero(vec[PAPER:]).tolist()) == NEXT_BY_HAND[heading] | NOW_BY_HAND[heading]


def test_next_seen_window_none_and_wrap():
    world = next_seen_world()
    spec = make_spec(1, False, 0, 12)
    for heading in range(4):
        # step 2: step 3 sees nothing, so only soon_none
        vec = encode(world, spec, 2, 4, 4, heading)
        assert np.flatnonzero(vec[PAPER:]).tolist() == [N]
        # step 3 = T - 1: the next step is T, which shows step 0 (period 4): (4, 5)
        vec = encode(world, spec, 3, 4, 4, heading)
        want, _ = reference_dense(world, spec, 3, 4, 4, heading)
        np.testing.assert_array_equal(vec, want)
        north_of_agent = {1: 7, 0: 11, 3: 17, 2: 13}[heading]  # (4, 5): ahead, left, behind, right
        assert np.flatnonzero(vec[PAPER:]).tolist() == [north_of_agent]
        # far past the horizon, t = 11 shows step 3 (4 + 7 mod 4), and its next step 0 again
        np.testing.assert_array_equal(encode(world, spec, 11, 4, 4, heading), vec)


@pytest.mark.parametrize("anticipate", [1, 3])
def test_next_seen_window_sweep_matches_reference(anticipate):
    world = next_seen_world()
    spec = make_spec(anticipate, False, 0, 12)
    for t in range(6):
        for y in range(9):
            for x in range(9):
                if world.walls[y, x]:
                    continue
                for heading in range(4):
                    want, _ = reference_dense(world, spec, t, x, y, heading)
                    np.testing.assert_array_equal(encode(world, spec, t, x, y, heading), want)


# -- 1b: route sense in a small maze ----------------------------------------------------------
# Distances from G (0, 4) by hand: (2, 2) is 4 with two neighbours at 3, west (1, 2) and north
# (2, 3); (5, 4) is 9 with (4, 4) and (5, 3) at 8; (5, 0) is a sealed pocket.
MAZE = [
    "G..#..",
    ".#.#..",
    "......",
    ".##.##",
    "S...#.",
]


def maze_world() -> World:
    return grid_world(MAZE, horizon=3)


def test_maze_distances_by_hand():
    world = maze_world()
    dist = goal_distances(world.walls, world.goal)
    assert dist[2, 2] == 4 and dist[4, 5] == 9 and dist[0, 0] == 4 and dist[0, 3] == 7
    assert dist[0, 5] == -1  # the pocket
    np.testing.assert_array_equal(dist, bfs_distances(world.walls, world.goal))
    np.testing.assert_array_equal(level_distances(world), dist)  # nothing is always seen


@pytest.mark.parametrize(
    ("x", "y", "by_heading"),
    [
        # two neighbours one step closer: west and north
        (
            2,
            2,
            {
                0: {"behind", "left"},
                1: {"ahead", "left"},
                2: {"ahead", "right"},
                3: {"right", "behind"},
            },
        ),
        # a corridor cell: only north, (0, 1) -> (0, 2)
        (0, 1, {0: {"left"}, 1: {"ahead"}, 2: {"right"}, 3: {"behind"}}),
        # the far corner: west (4, 4) and south (5, 3)
        (
            5,
            4,
            {
                0: {"behind", "right"},
                1: {"behind", "left"},
                2: {"ahead", "left"},
                3: {"ahead", "right"},
            },
        ),
        # the goal itself and the pocket: nothing is closer
        (0, 4, {h: {"none"} for h in range(4)}),
        (5, 0, {h: {"none"} for h in range(4)}),
    ],
)
def test_route_sense_by_hand(x, y, by_heading):
    world = maze_world()
    spec = make_spec(0, True, 0, 12)
    assert spec_inputs(VIEW, spec) == PAPER + 5
    for heading, want in by_heading.items():
        vec = encode(world, spec, 0, x, y, heading)
        assert active_extra_names(vec, spec) == {f"route_{w}" for w in want}, (x, y, heading)
        ref, _ = reference_dense(world, spec, 0, x, y, heading)
        np.testing.assert_array_equal(vec, ref)


def test_route_sense_sweep_matches_reference():
    world = maze_world()
    spec = make_spec(0, True, 0, 12)
    for y in range(world.height):
        for x in range(world.width):
            if world.walls[y, x]:
                continue
            for heading in range(4):
                want, _ = reference_dense(world, spec, 0, x, y, heading)
                np.testing.assert_array_equal(encode(world, spec, 0, x, y, heading), want)


# -- 1c: enemy slots in a room split by a wall with a doorway ---------------------------------
# An 11 x 7 map; the wall is the column x = 5 but for the doorway (5, 3). The agent stands at
# (2, 3) (centre (2.5, 3.5)), facing east.
#   A (8.3, 3.9), heading 170, cone 60, range 7: seen through the doorway, 5.81 away (band 2),
#     straight ahead (sector 0), facing the agent (opposite); the agent is 13.9 deg off its axis
#     (in the cone) and within its range.
#   A' (8.3, 5.5): the same guard behind the wall (the segment enters the wall cell (5, 4)).
#   B (4.2, 1.3), heading 0, cone 90, range 2: same room, 2.78 away (band 1), ahead-right
#     (sector 7: the sectors count counter-clockwise from ahead), not in its cone nor range.
#   C (5.5, 5.5), range 5: a camera on the wall cell (5, 5), seen (its own cell does not block),
#     3.61 away (band 1), ahead-left (sector 1), facing west (opposite), the agent in its cone.
DOOR = [
    ".....#....G",
    ".....#.....",
    ".....#.....",
    "..S........",
    ".....#.....",
    ".....#.....",
    ".....#.....",
]
A = (8.3, 3.9, 170.0)
A_HIDDEN = (8.3, 5.5, 170.0)
B = (4.2, 1.3, 0.0)
C = (5.5, 5.5, 180.0)


def door_world(poses, kinds, fovs, ranges, horizon: int = 2) -> World:
    world = grid_world(DOOR, horizon=horizon)
    return set_enemies(world, poses, kinds, fovs, ranges)


def slot_names(vec: np.ndarray, spec: np.ndarray) -> set[str]:
    return active_extra_names(vec, spec)


def seen_as(slot: int, *names: str) -> set[str]:
    return {f"enemy{slot}_{name}" for name in names}


def test_guard_through_the_doorway_is_slot_zero():
    world = door_world([A], [GUARD], [60.0], [7.0])
    spec = make_spec(0, False, 1, 12)
    assert spec_inputs(VIEW, spec) == PAPER + SLOT_BITS
    vec = encode(world, spec, 0, 2, 3, 0)
    assert slot_names(vec, spec) == seen_as(
        0, "dir0_band2", "faces_opposite", "soon_faces_opposite", "in_cone", "in_range"
    )
    # the numbers behind the names: sector 0 band 2, heading 2 now and soon, cone, range
    assert np.flatnonzero(vec[PAPER:]).tolist() == [2, E_HEAD + 2, E_SOON + 2, E_CONE, E_RANGE]
    ref, degenerate = reference_dense(world, spec, 0, 2, 3, 0)
    assert not degenerate
    np.testing.assert_array_equal(vec, ref)
    # the other headings: A lies to the agent's right (facing north), behind (west), left (south)
    for heading, (sector, faces) in {1: (6, "left"), 2: (4, "same"), 3: (2, "right")}.items():
        vec = encode(world, spec, 0, 2, 3, heading)
        assert slot_names(vec, spec) == seen_as(
            0, f"dir{sector}_band2", f"faces_{faces}", f"soon_faces_{faces}", "in_cone", "in_range"
        ), heading
        ref, degenerate = reference_dense(world, spec, 0, 2, 3, heading)
        assert not degenerate
        np.testing.assert_array_equal(vec, ref)


def test_guard_facing_away_is_not_in_cone():
    world = door_world([(8.3, 3.9, 90.0)], [GUARD], [60.0], [5.0])  # and 5.81 is out of range
    spec = make_spec(0, False, 1, 12)
    vec = encode(world, spec, 0, 2, 3, 0)
    assert slot_names(vec, spec) == seen_as(0, "dir0_band2", "faces_left", "soon_faces_left")
    np.testing.assert_array_equal(vec, reference_dense(world, spec, 0, 2, 3, 0)[0])


def test_guard_behind_the_wall_is_none():
    world = door_world([A_HIDDEN], [GUARD], [60.0], [7.0])
    assert not visible(world.walls, 2.5, 3.5, A_HIDDEN[0], A_HIDDEN[1])
    spec = make_spec(0, False, 2, 12)
    for heading in range(4):
        vec = encode(world, spec, 0, 2, 3, heading)
        assert slot_names(vec, spec) == {"enemy0_none", "enemy1_none"}
        np.testing.assert_array_equal(vec, reference_dense(world, spec, 0, 2, 3, heading)[0])
    # from the doorway itself the same guard is in plain view (no wall in between)
    vec = encode(world, spec, 0, 5, 3, 0)
    assert "enemy0_none" not in slot_names(vec, spec)
    np.testing.assert_array_equal(vec, reference_dense(world, spec, 0, 5, 3, 0)[0])


def test_guard_beyond_sight_is_none():
    world = door_world([A], [GUARD], [60.0], [7.0])  # 5.81 cells away
    far = make_spec(0, False, 1, 5)
    vec = encode(world, far, 0, 2, 3, 0)
    assert slot_names(vec, far) == {"enemy0_none"}
    np.testing.assert_array_equal(vec, reference_dense(world, far, 0, 2, 3, 0)[0])
    near = make_spec(0, False, 1, 6)
    assert "enemy0_dir0_band2" in slot_names(encode(world, near, 0, 2, 3, 0), near)


def test_two_enemies_nearest_first_and_hidden_ones_skipped():
    # file order: A (far), A' (hidden), B (near), C (camera on the wall)
    world = door_world(
        [A, A_HIDDEN, B, C],
        [GUARD, GUARD, GUARD, CAMERA],
        [60.0, 60.0, 90.0, 90.0],
        [7.0, 7.0, 2.0, 5.0],
    )
    b_names = seen_as(0, "dir7_band1", "faces_same", "soon_faces_same")  # 2.78, ahead-right
    c_names = seen_as(
        1, "dir1_band1", "faces_opposite", "soon_faces_opposite", "in_cone", "in_range"
    )
    spec = make_spec(0, False, 2, 12)
    vec = encode(world, spec, 0, 2, 3, 0)
    assert slot_names(vec, spec) == b_names | c_names
    np.testing.assert_array_equal(vec, reference_dense(world, spec, 0, 2, 3, 0)[0])
    # four slots: A third, the fourth empty (A' is hidden)
    spec4 = make_spec(0, False, 4, 12)
    vec = encode(world, spec4, 0, 2, 3, 0)
    a_names = seen_as(
        2, "dir0_band2", "faces_opposite", "soon_faces_opposite", "in_cone", "in_range"
    )
    assert slot_names(vec, spec4) == b_names | c_names | a_names | {"enemy3_none"}
    np.testing.assert_array_equal(vec, reference_dense(world, spec4, 0, 2, 3, 0)[0])


def test_enemy_slots_follow_the_current_step():
    # A turns on the spot from 170 to 260 degrees; B walks from (4.2, 1.3) to the far side of
    # the doorway (8.7, 3.2), farther than A, and back
    poses = np.array([[A, B], [(8.3, 3.9, 260.0), (8.7, 3.2, 0.0)]])
    world = door_world(poses, [GUARD, GUARD], [60.0, 90.0], [7.0, 2.0])
    spec = make_spec(0, False, 2, 12, 1)  # "soon" is one step ahead
    v0 = encode(world, spec, 0, 2, 3, 0)
    assert slot_names(v0, spec) == seen_as(
        0, "dir7_band1", "faces_same", "soon_faces_same", "moves"
    ) | seen_as(1, "dir0_band2", "faces_opposite", "soon_faces_right", "in_cone", "in_range")
    # at step 1 the order flips: A (5.81 away) first, B (6.21 away, through the door) second
    v1 = encode(world, spec, 1, 2, 3, 0)
    assert slot_names(v1, spec) == seen_as(
        0, "dir0_band2", "faces_right", "soon_faces_opposite", "in_range"
    ) | seen_as(1, "dir0_band2", "faces_same", "soon_faces_same", "moves")
    for t, vec in ((0, v0), (1, v1)):
        np.testing.assert_array_equal(vec, reference_dense(world, spec, t, 2, 3, 0)[0])


def test_all_groups_sweep_matches_reference():
    """Every free cell, heading and step of the door room with every group switched on."""
    poses = np.array(
        [
            [A, A_HIDDEN, B, (5.4, 5.65, 180.0), (9.6, 0.4, 300.0)],
            [(7.7, 2.6, 200.0), A_HIDDEN, (3.1, 5.8, 135.5), (5.4, 5.65, 230.0), (9.6, 1.4, 250.0)],
            [(7.1, 2.9, 215.0), A_HIDDEN, (3.4, 5.2, 10.0), (5.4, 5.65, 280.0), (9.6, 2.4, 10.0)],
        ]
    )
    world = door_world(
        poses,
        [GUARD, GUARD, GUARD, CAMERA, GUARD],
        [60.0, 60.0, 90.0, 90.0, 120.0],
        [7.0, 4.0, 2.0, 5.0, 3.3],
        horizon=3,
    )
    world.fov[0, 3, 6:9] = True
    world.fov[1, 1:5, 7] = True
    world.fov[1, 3, 3] = True
    world.fov[2, 0:2, 0:3] = True
    spec = make_spec(2, True, 3, 7, 2)
    compared = skipped = 0
    for t in range(4):
        for y in range(world.height):
            for x in range(world.width):
                if world.walls[y, x]:
                    continue
                for heading in range(4):
                    want, degenerate = reference_dense(world, spec, t, x, y, heading)
                    if degenerate:
                        skipped += 1
                        continue
                    compared += 1
                    got = encode(world, spec, t, x, y, heading)
                    if not np.array_equal(got, want):
                        names = spec_names(VIEW, spec)
                        diff = {
                            "missing": [names[i] for i in np.flatnonzero(want & ~got)],
                            "extra": [names[i] for i in np.flatnonzero(got & ~want)],
                        }
                        pytest.fail(f"t={t} cell=({x}, {y}) heading={heading}: {diff}")
    assert compared > 10 * skipped and compared > 1000


# -- 2: with every spec entry 0 the encoder is the paper's ------------------------------------
@st.composite
def random_states(draw):
    h = draw(st.integers(1, 6))
    w = draw(st.integers(1, 6))
    horizon = draw(st.integers(1, 4))
    period = draw(st.integers(1, horizon))
    n_enemies = draw(st.integers(0, 3))
    cells = st.lists(st.booleans(), min_size=h * w, max_size=h * w)
    walls = np.array(draw(cells), dtype=bool).reshape(h, w)
    goal = np.array(draw(cells), dtype=bool).reshape(h, w) & ~walls
    fov = np.array(
        draw(st.lists(st.booleans(), min_size=horizon * h * w, max_size=horizon * h * w)),
        dtype=bool,
    ).reshape(horizon, h, w)
    fov &= ~walls
    coords = st.floats(0.0, float(max(h, w)), allow_nan=False)
    k = horizon * n_enemies * 3
    enemies = np.array(draw(st.lists(coords, min_size=k, max_size=k)), dtype=np.float64)
    view = draw(st.sampled_from([1, 3, 5]))
    state = (
        draw(st.integers(0, 3 * horizon)),
        draw(st.integers(0, w - 1)),
        draw(st.integers(0, h - 1)),
        draw(st.integers(0, 3)),
    )
    goal_c = (draw(st.integers(0, w - 1)), draw(st.integers(0, h - 1)))
    return walls, goal, fov, period, enemies.reshape(horizon, n_enemies, 3), view, state, goal_c


@settings(max_examples=60, deadline=None)
@given(random_states())
def test_paper_spec_is_exactly_encode_active(case):
    walls, goal, fov, period, enemies, view, (t, x, y, heading), (gx, gy) = case
    horizon = fov.shape[0]
    offsets = window_offsets(view)
    n = n_inputs(view)
    assert not PAPER_SPEC.any()
    assert spec_inputs(view, PAPER_SPEC) == n and spec_names(view, PAPER_SPEC) == sensor_names(view)
    dist = goal_distances(walls, goal)
    want = np.full(n + 4, -7, np.int32)
    m_want = encode_active(
        walls, goal, fov[frame_index(t, horizon, period)], x, y, heading, gx, gy, offsets, want
    )
    e = enemies.shape[1]
    enemy_fov, enemy_range = np.full(e, 90.0), np.full(e, 5.0)
    # every entry 0; and sight / ahead alone, which only shape slots that are not there
    for spec in (PAPER_SPEC, make_spec(0, False, 0, 9, 4)):
        got = np.full(n + 4, -7, np.int32)
        m_got = call_encode_state(
            walls=walls,
            sense_walls=walls,
            goal=goal,
            fov=fov,
            soon=fov,
            horizon=horizon,
            period=period,
            dist=dist,
            enemies=enemies,
            n_enemies=e,
            enemy_fov=enemy_fov,
            enemy_range=enemy_range,
            goal_cx=gx,
            goal_cy=gy,
            offsets=offsets,
            spec=spec,
            t=t,
            x=x,
            y=y,
            heading=heading,
            mem=new_memory(e),
            out=got,
        )
        assert m_got == m_want
        np.testing.assert_array_equal(got, want)  # the same indices, nothing written beyond


# -- 3: the shaping keeps the optimal policy --------------------------------------------------
def blinking(shape: tuple[int, int], period: int, repeats: int, seen: dict) -> np.ndarray:
    """fov [period * repeats, H, W]: cell (x, y) seen at the steps t with t mod period in set."""
    fov = np.zeros((period * repeats, *shape), dtype=bool)
    for (x, y), phases in seen.items():
        for t in range(period * repeats):
            if t % period in phases:
                fov[t, y, x] = True
    return fov


def corridor_world() -> World:
    # straight on, the agent would reach (2, 0) at step 2, when it is seen: it waits one step
    rows = ["S...G"]
    world = grid_world(rows, fov=blinking((1, 5), 4, 4, {(2, 0): {2}}))
    world.meta["period"] = 4
    return world


def open_world() -> World:
    # (2, 1) is seen at steps 0 and 2 mod 3; going round costs more turns than waiting
    rows = [".....", "S...G", "....."]
    world = grid_world(rows, fov=blinking((3, 5), 3, 5, {(2, 1): {0, 2}, (2, 2): {1}}))
    world.meta["period"] = 3
    return world


def doors_world() -> World:
    # a door (2, 2) open only at steps 3 and 4 mod 5, the corner (4, 2) before the goal seen at
    # 4 mod 5, a cell off the route always seen, and a sealed pocket (5, 0)
    rows = [
        "...#G#",
        "S....#",
        ".#.#.#",
        "....#.",
    ]
    seen = {(2, 2): {0, 1, 2}, (4, 2): {4}, (1, 0): {0, 1, 2, 3, 4}}
    world = grid_world(rows, fov=blinking((4, 6), 5, 4, seen))
    world.meta["period"] = 5
    return world


WORLDS = [corridor_world, open_world, doors_world]
DISCOUNTS = [(0.95, 0.01), (0.8, 0.05)]  # the player preset's, and a steeper one
TOL = 1e-9


def value_iteration(world: World, gamma: float, step_cost: float, phi: np.ndarray):
    """Q of the base and of the shaped reward over states (t mod P, x, y, heading).

    Transitions are the agent's :func:`step`; goal, collision and caught end the episode.
    """
    period = world.period
    assert world.horizon % period == 0
    h, w = world.walls.shape
    states = [
        (tm, x, y, hd)
        for tm in range(period)
        for y in range(h)
        for x in range(w)
        if not world.walls[y, x]
        for hd in range(4)
    ]
    index = {s: i for i, s in enumerate(states)}
    ns = len(states)
    nxt = np.zeros((ns, 4), np.int64)
    cont = np.zeros((ns, 4))
    r_base = np.zeros((ns, 4))
    r_shaped = np.zeros((ns, 4))
    for i, (tm, x, y, hd) in enumerate(states):
        for a in range(4):
            nx, ny, nh, oc = step(
                world.walls, world.goal, world.fov, world.horizon, period, tm, x, y, hd, a
            )
            if oc == GOAL:
                r_base[i, a] = 1.0
            elif oc in (COLLISION, CAUGHT):
                r_base[i, a] = -1.0
            else:
                r_base[i, a] = -step_cost
                nxt[i, a] = index[((tm + 1) % period, nx, ny, nh)]
                cont[i, a] = 1.0
            r_shaped[i, a] = shaped_reward(oc, phi[y, x], phi[ny, nx], step_cost, gamma)
            if oc == OK and (nx, ny) == (x, y):  # standing still (STAY or a turn) never pays
                assert r_shaped[i, a] <= 1e-12
    iters = int(math.ceil(math.log(1e-15) / math.log(gamma))) + 100
    out = []
    for r in (r_base, r_shaped):
        q = np.zeros((ns, 4))
        for _ in range(iters):
            q = r + gamma * cont * q.max(axis=1)[nxt]
        residual = np.abs(r + gamma * cont * q.max(axis=1)[nxt] - q).max()
        assert residual < 1e-13
        out.append(q)
    return states, index, out[0], out[1]


def greedy_set(q: np.ndarray) -> frozenset[int]:
    return frozenset(np.flatnonzero(q >= q.max() - TOL).tolist())


def greedy_rollout(world: World, index, q, phase: int, prefer_move: bool):
    """Follow the greedy policy from the start entering at ``phase``: (outcome, steps, actions).

    Ties: the lowest action index (STAY first), or with ``prefer_move`` the lowest greedy action
    that is not STAY when STAY ties with another.
    """
    x, y, hd = (int(v) for v in world.start)
    t = phase
    actions = []
    for k in range(world.horizon):
        best = sorted(greedy_set(q[index[(t % world.period, x, y, hd)]]))
        if prefer_move and len(best) > 1 and best[0] == STAY:
            best = best[1:]
        a = best[0]
        actions.append(a)
        x, y, hd, oc = step(
            world.walls, world.goal, world.fov, world.horizon, world.period, t, x, y, hd, a
        )
        t += 1
        if oc != OK:
            return oc, k + 1, actions
    return None, world.horizon, actions


@pytest.mark.parametrize(("gamma", "step_cost"), DISCOUNTS)
@pytest.mark.parametrize("make_world", WORLDS)
def test_shaping_keeps_the_optimal_policy(make_world, gamma, step_cost):
    world = make_world()
    result = plan_optimal(world)
    assert result.solvable
    free = plan_optimal(_without_enemies(world))
    assert result.optimal_steps > free.optimal_steps  # the route must wait (or detour)
    assert STAY in result.actions or len(result.actions) > free.optimal_steps

    dist = goal_distances(world.walls, world.goal)
    np.testing.assert_array_equal(dist, bfs_distances(world.walls, world.goal))
    phi = potential(dist, step_cost, gamma)
    states, index, q_base, q_shaped = value_iteration(world, gamma, step_cost, phi)

    # Q_shaped = Q_base - phi(s), for every state and action
    phi_s = np.array([phi[y, x] for _, x, y, _ in states])
    np.testing.assert_allclose(q_shaped, q_base - phi_s[:, None], rtol=0, atol=1e-9)
    # the potential is the enemy-free value, an upper bound: shaped values are <= 0 (q_range)
    assert q_shaped.max() <= 1e-9 and q_shaped.min() >= -2.0 - 1e-9
    # the same greedy actions everywhere
    for i in range(len(states)):
        assert greedy_set(q_base[i]) == greedy_set(q_shaped[i]), states[i]

    # the greedy policy from the start at t = 0 arrives exactly when the exact search does
    sx, sy, sh = (int(v) for v in world.start)
    k = result.optimal_steps
    c = step_cost / (1 - gamma)
    v_start = q_base[index[(0, sx, sy, sh)]].max()
    assert v_start == pytest.approx(gamma ** (k - 1) * (1 + c) - c, abs=1e-9)
    for q in (q_base, q_shaped):
        for prefer_move in (False, True):
            outcome, steps, _ = greedy_rollout(world, index, q, 0, prefer_move)
            assert (outcome, steps) == (GOAL, k)

    # every entry phase: the greedy policy arrives as early as any legal path can (the exact
    # entry check succeeds within that many steps and not within one fewer)
    for p in range(world.period):
        for prefer_move in (False, True):
            outcome, steps, _ = greedy_rollout(world, index, q_shaped, p, prefer_move)
            assert outcome == GOAL, p
            assert entry_safety(world, np.array([p]), max_steps=steps)[0], (p, steps)
            assert not entry_safety(world, np.array([p]), max_steps=steps - 1)[0], (p, steps)


def _without_enemies(world: World) -> World:
    return World(
        walls=world.walls,
        goal=world.goal,
        fov=np.zeros_like(world.fov),
        start=world.start,
        goal_xy=world.goal_xy,
        enemies=world.enemies,
        enemy_kind=world.enemy_kind,
        enemy_range=world.enemy_range,
        enemy_fov=world.enemy_fov,
        meta=dict(world.meta),
    )


@pytest.mark.parametrize(("gamma", "step_cost"), DISCOUNTS)
def test_potential_is_the_enemy_free_value_along_the_corridor(gamma, step_cost):
    world = _without_enemies(corridor_world())
    dist = goal_distances(world.walls, world.goal)
    phi = potential(dist, step_cost, gamma)
    _, index, q_base, q_shaped = value_iteration(world, gamma, step_cost, phi)
    for x in range(4):  # facing east, along the free route
        i = index[(0, x, 0, 0)]
        assert q_base[i].max() == pytest.approx(phi[0, x], abs=1e-9)
        assert q_shaped[i].max() == pytest.approx(0.0, abs=1e-9)  # the free route earns 0
        assert greedy_set(q_shaped[i]) == {int(Action.FORWARD)}


@pytest.mark.parametrize(("gamma", "step_cost"), [*DISCOUNTS, (0.6, 0.0)])
@pytest.mark.parametrize("make_world", WORLDS)
def test_standing_still_never_pays(make_world, gamma, step_cost):
    world = make_world()
    dist = goal_distances(world.walls, world.goal)
    phi = potential(dist, step_cost, gamma)
    for y, x in np.argwhere(~world.walls):
        r = shaped_reward(OK, phi[y, x], phi[y, x], step_cost, gamma)
        if dist[y, x] >= 1:
            assert r < 0, (x, y, dist[y, x], r)
        else:  # unreachable cells: exactly nothing (the never-arriving value does not change)
            assert dist[y, x] == -1 or world.goal[y, x]
            assert r <= 1e-12
    # the paper's reward pays 0.285 for standing still (STAY or a turn, not closer)
    sx, sy, sh = (int(v) for v in world.start)
    for a in (Action.STAY, Action.RIGHT, Action.LEFT):
        res = step_world(world, 1, sx, sy, sh, a)
        assert res.outcome == OK and (res.x, res.y) == (sx, sy)
        assert res.reward == pytest.approx(0.285)
    assert reward(OK, int(Action.STAY), False) == pytest.approx(0.285)


# -- 4: goal_distances against a breadth-first search -----------------------------------------
@st.composite
def random_grids(draw):
    h = draw(st.integers(1, 8))
    w = draw(st.integers(1, 8))
    walls = np.array(draw(st.lists(st.booleans(), min_size=h * w, max_size=h * w)), bool)
    goal = np.array(
        draw(st.lists(st.integers(0, 9), min_size=h * w, max_size=h * w)), dtype=np.int64
    )
    walls = walls.reshape(h, w)
    goal = (goal.reshape(h, w) == 0) & ~walls  # a few goal cells, free ones (sometimes none)
    return walls, goal


@settings(max_examples=150, deadline=None)
@given(random_grids())
def test_goal_distances_match_bfs(grid):
    walls, goal = grid
    dist = goal_distances(walls, goal)
    want = bfs_distances(walls, goal)
    assert dist.dtype == np.int32 and dist.shape == walls.shape
    np.testing.assert_array_equal(dist, want)
    assert np.all(dist[walls] == -1) and np.all(dist[goal] == 0)


def test_goal_distances_unreachable_and_no_goal():
    walls = np.array([[0, 0, 1, 0], [0, 0, 1, 0], [1, 1, 1, 0]], bool)
    goal = np.zeros_like(walls)
    goal[0, 0] = True
    dist = goal_distances(walls, goal)
    np.testing.assert_array_equal(dist, [[0, 1, -1, -1], [1, 2, -1, -1], [-1, -1, -1, -1]])
    np.testing.assert_array_equal(goal_distances(walls, np.zeros_like(walls)), -np.ones((3, 4)))
