"""The per-step series behind every metric: a trajectory sampled at each whole world step.

:func:`sample_points` samples a trajectory's points at every whole step (linear interpolation, so
continuous RRT paths and cell-centre grid paths are measured alike); :func:`step_series` adds each
risk measure's per-step term (walking distances to the enemies, their sight lines, the near-miss
window) and the shape of the motion, in a :class:`StepSeries` that :mod:`stealthsim.metrics.stats`
reduces to the summary numbers. The walking distances come from :func:`grid_distances`, the
world's one breadth-first search, cached per World and source cell.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import numpy as np

from stealthsim.errors import StealthsimError
from stealthsim.trajectory import Trajectory
from stealthsim.world.distances import walking_distances
from stealthsim.world.visibility import enemy_view, line_of_sight
from stealthsim.world.world import World

#: Near-miss window W in steps (the tool's default is 5 s at 10 samples/s; one of our steps is one
#: cell of walking, so W = 10 steps looks as far ahead and behind as a few seconds of play).
NEAR_MISS_WINDOW = 10
#: "Near a seen cell": a seen cell whose centre is within this many cells of the player's cell.
NEAR_SEEN_CELLS = 2.0
#: Longest time span measured: every step is sampled (about 0.5 KB each), so a trajectory with a
#: wild time (``1e308``) is a user error rather than an attempt to allocate that many samples.
MAX_SAMPLED_STEPS = 1_000_000

_EPS = 1e-9
#: Cells whose centre lies within NEAR_SEEN_CELLS of a cell's centre: (dx, dy) offsets.
_NEAR = [
    (dx, dy)
    for dy in range(-int(NEAR_SEEN_CELLS), int(NEAR_SEEN_CELLS) + 1)
    for dx in range(-int(NEAR_SEEN_CELLS), int(NEAR_SEEN_CELLS) + 1)
    if dx * dx + dy * dy <= NEAR_SEEN_CELLS * NEAR_SEEN_CELLS + _EPS
]
_NEAR_DX = np.array([d[0] for d in _NEAR], dtype=np.int64)
_NEAR_DY = np.array([d[1] for d in _NEAR], dtype=np.int64)


# -- time and sampling -----------------------------------------------------------------------------


@dataclass
class StepSeries:
    """A trajectory sampled at every whole world step, with each metric's per-step term.

    Attributes
    ----------
    t : int [n]
        World steps ``ceil(t0) .. floor(t_end)``.
    xy : float [n, 2]
        Player position (linear interpolation between the trajectory's points).
    cell : int [n, 2]
        The cell ``(x, y)`` containing ``xy``.
    counted : bool [n]
        Steps entering the per-step sums: ``t < t_end`` (the last point itself is not counted).
    danger, danger3, danger_seen, line_of_sight, near_miss : float [n]
        Per-step terms (0 where not counted), *before* division by ``spacetime_length``.
    enemy_distance : float [n]
        Straight-line distance to the nearest enemy (``inf`` without enemies).
    near_seen : bool [n]
        Whether a cell within :data:`NEAR_SEEN_CELLS` of the player's cell is seen.
    still : bool [n]
        ``still[i]``: the player does not move between step ``i`` and ``i + 1`` (last: False).
    spacetime_length : float
        ``L = sum |dxy| + |dt|`` over the trajectory's points (the tool's ``length3d``).
    path_length : float
        ``sum |dxy|``.
    """

    t: np.ndarray
    xy: np.ndarray
    cell: np.ndarray
    counted: np.ndarray
    danger: np.ndarray
    danger3: np.ndarray
    danger_seen: np.ndarray
    line_of_sight: np.ndarray
    near_miss: np.ndarray
    enemy_distance: np.ndarray
    near_seen: np.ndarray
    still: np.ndarray
    spacetime_length: float
    path_length: float


def sample_points(points: np.ndarray, world: World) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sample ``[[t, x, y], ...]`` at every whole step of its time span.

    Returns
    -------
    t, xy, cell
        int [n] steps, float [n, 2] positions, int [n, 2] cells.

    Raises
    ------
    StealthsimError
        When the points are empty, go back in time, start before step 0 or leave the map.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(pts) == 0:
        raise StealthsimError("the trajectory has no points")
    if not np.isfinite(pts).all():
        raise StealthsimError("the trajectory has a non-finite coordinate")
    if np.any(np.diff(pts[:, 0]) < 0):
        raise StealthsimError("the trajectory's times go backwards")
    if pts[0, 0] < -_EPS:
        raise StealthsimError(f"the trajectory starts before step 0 (t = {pts[0, 0]:g})")
    xs, ys = pts[:, 1], pts[:, 2]
    off = (xs < -_EPS) | (ys < -_EPS) | (xs > world.width + _EPS) | (ys > world.height + _EPS)
    if off.any():
        i = int(np.argmax(off))
        raise StealthsimError(
            f"the trajectory leaves the {world.width}x{world.height} map at t = {pts[i, 0]:g} "
            f"({xs[i]:g}, {ys[i]:g})"
        )
    if pts[-1, 0] - pts[0, 0] > MAX_SAMPLED_STEPS:
        raise StealthsimError(
            f"the trajectory spans {pts[-1, 0] - pts[0, 0]:g} steps (t = {pts[0, 0]:g} to "
            f"{pts[-1, 0]:g}); at most {MAX_SAMPLED_STEPS:,} can be measured"
        )
    t = np.arange(math.ceil(pts[0, 0] - 1e-6), math.floor(pts[-1, 0] + 1e-6) + 1, dtype=np.int64)
    if len(t) == 0:  # a sub-step trajectory: keep its start
        t = np.array([max(0, round(pts[0, 0]))], dtype=np.int64)
    # np.interp takes the last of repeated times, which is where the player is after the jump
    xy = np.column_stack([np.interp(t, pts[:, 0], xs), np.interp(t, pts[:, 0], ys)])
    cell = np.column_stack(
        [
            np.clip(np.floor(xy[:, 0]), 0, world.width - 1),
            np.clip(np.floor(xy[:, 1]), 0, world.height - 1),
        ]
    ).astype(np.int64)
    return t, xy, cell


# -- grid distances ------------------------------------------------------------------------------
def grid_distances(walls: np.ndarray, sources: np.ndarray) -> np.ndarray:
    """Walking distance in cells from each source cell to every cell (4-connected, free cells).

    The one breadth-first search (:func:`stealthsim.world.distances.walking_distances`) over
    a ``[k, H, W]`` stack of sources, each its own field. A source may itself be a wall (a
    camera mounted on one); the walk then starts into its free neighbours.

    Parameters
    ----------
    walls
        bool [H, W].
    sources
        int [k, 2] cells ``(x, y)`` inside the map.

    Returns
    -------
    int32 [k, H, W]
        Distance, ``-1`` where unreachable.
    """
    sources = np.asarray(sources, dtype=np.int64).reshape(-1, 2)
    k = len(sources)
    h, w = walls.shape
    if k == 0:
        return np.full((0, h, w), -1, dtype=np.int32)
    front = np.zeros((k, h, w), dtype=bool)
    front[np.arange(k), sources[:, 1], sources[:, 0]] = True
    return walking_distances(walls, front)


#: Distance fields per world and source cell. Walls never change after compilation, so a field can
#: be reused by every trajectory measured on the same World (many QCON runs share guard cells).
_FIELDS: weakref.WeakKeyDictionary[World, dict[tuple[int, int], np.ndarray]] = (
    weakref.WeakKeyDictionary()
)
_FIELD_CACHE_BYTES = 64 << 20
_BATCH_CELLS = 1 << 22  # sources * H * W per search batch (bounds the temporary stacks)


def _pair_distances(world: World, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Walking distance from cell ``src[i]`` to cell ``dst[i]``: float [n] (``inf``: none)."""
    out = np.full(len(src), np.inf)
    if len(src) == 0:
        return out
    cache = _FIELDS.setdefault(world, {})
    keys, inverse = np.unique(src, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    missing = [i for i, key in enumerate(map(tuple, keys.tolist())) if key not in cache]
    h, w = world.walls.shape
    per_batch = max(1, _BATCH_CELLS // (h * w))
    for lo in range(0, len(missing), per_batch):
        batch = keys[missing[lo : lo + per_batch]]
        fields_ = grid_distances(world.walls, batch)
        for key, field in zip(map(tuple, batch.tolist()), fields_, strict=True):
            cache[key] = field
    for i, key in enumerate(map(tuple, keys.tolist())):
        rows = np.nonzero(inverse == i)[0]
        d = cache[key][dst[rows, 1], dst[rows, 0]].astype(float)
        out[rows] = np.where(d < 0, np.inf, d)
    # keep the cache bounded: drop the oldest fields first
    limit = max(1, _FIELD_CACHE_BYTES // (h * w * 4))
    while len(cache) > limit:
        cache.pop(next(iter(cache)))
    return out


# -- the per-step terms --------------------------------------------------------------------------
def _enemy_cells(world: World, poses: np.ndarray) -> np.ndarray:
    """The cell of each enemy position, clipped into the map: int [..., 2]."""
    x = np.clip(np.floor(poses[..., 0]), 0, world.width - 1)
    y = np.clip(np.floor(poses[..., 1]), 0, world.height - 1)
    return np.stack([x, y], axis=-1).astype(np.int64)


def cone_weight(angle_deg: np.ndarray, fov_deg: float) -> np.ndarray:
    """The line-of-sight weight ``a`` of a player seen ``angle_deg`` off an enemy's facing.

    ``a = 1`` inside the cone (``angle <= fov / 2``); outside it falls linearly,
    ``a = (360 - h - angle) / (360 - 2 h)`` with ``h = fov / 2``: the tool's line from 1 at the
    cone's edge, which reaches 1/2 directly behind the enemy.
    """
    angle = np.asarray(angle_deg, dtype=float)
    half = min(float(fov_deg), 360.0) / 2.0
    if half >= 180.0 - _EPS:
        return np.ones_like(angle)
    outside = (360.0 - half - angle) / (360.0 - 2.0 * half)
    return np.where(angle <= half + _EPS, 1.0, outside)


def _danger_terms(world: World, cell: np.ndarray, ti: np.ndarray) -> np.ndarray:
    """Walking distance from the player's cell to each enemy's cell: float [n, m]."""
    m = world.n_enemies
    if m == 0 or len(cell) == 0:
        return np.full((len(cell), m), np.inf)
    ecell = _enemy_cells(world, world.enemies[ti][:, :, :2])  # [n, m, 2]
    src = ecell.reshape(-1, 2)
    dst = np.repeat(cell, m, axis=0)
    return _pair_distances(world, src, dst).reshape(len(cell), m)


def _los_terms(world: World, xy: np.ndarray, ti: np.ndarray) -> np.ndarray:
    """Sum over the enemies with line of sight to the player of ``a / d^2``: float [n]."""
    n, m = len(xy), world.n_enemies
    total = np.zeros(n)
    if m == 0 or n == 0:
        return total
    poses = world.enemies[ti]  # [n, m, 3]
    origins = poses[:, :, :2].reshape(-1, 2)
    targets = np.repeat(xy, m, axis=0)
    sight = line_of_sight(world.walls, origins, targets).reshape(n, m)
    for e in range(m):
        rows = np.nonzero(sight[:, e])[0]
        if len(rows) == 0:
            continue
        pose = poses[rows, e]  # [r, 3]
        # the cells this enemy sees at those steps: the one visibility rule
        vt, vy, vx = enemy_view(
            world.walls, pose, float(world.enemy_range[e]), float(world.enemy_fov[e])
        )
        nearest2 = np.full(len(rows), np.inf)
        d2 = (vx + 0.5 - xy[rows[vt], 0]) ** 2 + (vy + 0.5 - xy[rows[vt], 1]) ** 2
        np.minimum.at(nearest2, vt, d2)
        vec = xy[rows] - pose[:, :2]
        to_enemy = np.hypot(vec[:, 0], vec[:, 1])
        d = np.sqrt(nearest2)
        # standing in a seen cell: the tool falls back to the distance to the enemy itself
        d = np.where(d <= _EPS, to_enemy, d)
        heading = np.radians(pose[:, 2])
        with np.errstate(invalid="ignore", divide="ignore"):
            cos = (vec[:, 0] * np.cos(heading) + vec[:, 1] * np.sin(heading)) / to_enemy
        angle = np.where(to_enemy > _EPS, np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))), 0.0)
        a = cone_weight(angle, float(world.enemy_fov[e]))
        ok = np.isfinite(d) & (d > _EPS)
        total[rows[ok]] += a[ok] / d[ok] ** 2
    return total


def _near_miss_terms(
    world: World, t: np.ndarray, cell: np.ndarray, window: int = NEAR_MISS_WINDOW
) -> np.ndarray:
    """Sum over 0 < k < W of (W - k)^2 for each of t -/+ k at which the cell is seen: float [n]."""
    n = len(t)
    if n == 0 or window <= 1:
        return np.zeros(n)
    k = np.arange(1, window)
    weight = (window - k).astype(float) ** 2
    x, y = cell[:, 0:1], cell[:, 1:2]
    total = np.zeros(n)
    for sign in (-1, 1):
        when = t[:, None] + sign * k[None, :]
        valid = when >= 0  # before step 0 there is no world; beyond T it repeats
        rows = world.time_index(np.where(valid, when, 0))
        seen = world.fov[rows, y, x] & valid
        total += seen @ weight
    return total


def _near_seen(world: World, cell: np.ndarray, ti: np.ndarray) -> np.ndarray:
    """Whether a cell within NEAR_SEEN_CELLS of the player's cell is seen then: bool [n]."""
    x = cell[:, 0:1] + _NEAR_DX[None, :]
    y = cell[:, 1:2] + _NEAR_DY[None, :]
    inside = (x >= 0) & (x < world.width) & (y >= 0) & (y < world.height)
    seen = world.fov[ti[:, None], np.clip(y, 0, world.height - 1), np.clip(x, 0, world.width - 1)]
    return (seen & inside).any(axis=1)


def step_series(
    trajectory: Trajectory,
    world: World,
    near_miss_window: int = NEAR_MISS_WINDOW,
    *,
    risk: bool = True,
) -> StepSeries:
    """Sample a trajectory at every whole step and compute each metric's per-step term.

    Parameters
    ----------
    trajectory
        Any method's trajectory (grid cell centres or continuous RRT points).
    world
        The compiled world it ran in.
    near_miss_window
        ``W`` of the near-miss measure, in steps.
    risk
        ``False`` skips the risk terms (left at zero): enough for drawing a path and its moments.

    Returns
    -------
    StepSeries
    """
    pts = np.asarray(trajectory.points, dtype=float).reshape(-1, 3)
    t, xy, cell = sample_points(pts, world)
    ti = world.time_index(t)
    n = len(t)
    counted = t < pts[-1, 0] - 1e-6 if n > 1 else np.zeros(n, dtype=bool)

    seg = np.diff(pts, axis=0)
    spatial = np.hypot(seg[:, 1], seg[:, 2])
    path_length = float(spatial.sum())
    spacetime = float((spatial + np.abs(seg[:, 0])).sum())

    zeros = np.zeros(n)
    danger, danger3, danger_seen, los, near_miss = (zeros.copy() for _ in range(5))
    c = np.nonzero(counted)[0] if risk else np.zeros(0, dtype=np.int64)
    if world.n_enemies and len(c):
        dist = _danger_terms(world, cell[c], ti[c])  # [len(c), m]
        with np.errstate(divide="ignore"):
            ok = np.isfinite(dist) & (dist > 0)  # same cell or unreachable: the tool adds nothing
            inv = np.where(ok, 1.0 / np.where(ok, dist, 1.0), 0.0)
        danger[c] = (inv**2).sum(axis=1)
        danger3[c] = (inv**3).sum(axis=1)
        seen_count = world.seen_count
        top = float(seen_count.max()) if seen_count.size else 0.0
        if top > 0:
            share = seen_count[cell[c, 1], cell[c, 0]] / top
            danger_seen[c] = danger3[c] * share
        los[c] = _los_terms(world, xy[c], ti[c])
    if len(c):
        near_miss[c] = _near_miss_terms(world, t[c], cell[c], near_miss_window)

    if world.n_enemies:
        epos = world.enemies[ti][:, :, :2]
        gap = np.hypot(epos[..., 0] - xy[:, None, 0], epos[..., 1] - xy[:, None, 1])
        enemy_distance = gap.min(axis=1)
    else:
        enemy_distance = np.full(n, np.inf)
    still = np.zeros(n, dtype=bool)
    if n > 1:
        still[:-1] = np.hypot(*np.diff(xy, axis=0).T) <= 1e-6
    return StepSeries(
        t=t,
        xy=xy,
        cell=cell,
        counted=counted,
        danger=danger,
        danger3=danger3,
        danger_seen=danger_seen,
        line_of_sight=los,
        near_miss=near_miss,
        enemy_distance=enemy_distance,
        near_seen=_near_seen(world, cell, ti),
        still=still,
        spacetime_length=spacetime,
        path_length=path_length,
    )
