"""What enemies see: range, view cone and occlusion by wall cells, vectorised with numpy.

The rule, used by every part of stealthsim (compiler, metrics, plots):

* A cell is seen at step t by an enemy at position p with heading h when its centre c satisfies
  ``|c - p| <= range``, the angle between ``c - p`` and h is at most ``fov / 2``, and the closed
  segment from p to c touches no wall cell. The cell the enemy stands on is always seen.
* Occlusion is computed exactly against wall *cells* (closed unit squares), not the wall polygons,
  so what blocks sight is exactly what blocks walking. The segment is tested at every point where
  it crosses a grid line: the (up to four) cells meeting at that point are looked up. A segment
  grazing a wall cell's corner is therefore blocked, and sight never leaks through a diagonal gap.
* Walls themselves are never seen.

Occlusion depends only on an enemy's position, so it is computed once per distinct position (a
camera has one, a patrolling guard one per point of its cycle) over a square stencil of the cells
within range, then combined with the cone of each time step.
"""

from __future__ import annotations

import math

import numpy as np

_EPS = 1e-9
#: Distinct enemy positions x stencil cells looked at in one block of :func:`enemy_view`: bounds
#: its temporary arrays (tens of bytes each) however many steps and positions a level has.
VIEW_CANDIDATES = 1 << 20

#: Enemies looked at in one call of :func:`enemy_view` by :func:`field_of_view` (bounds the
#: copy of their poses).
_GROUP_ENEMIES = 256

#: Rays tested per chunk in :func:`line_of_sight` (bounds the temporary arrays).
_CHUNK_RAYS = 1 << 16


def line_of_sight(walls: np.ndarray, origins: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Whether each segment ``origins[i] -> targets[i]`` touches no wall cell.

    Parameters
    ----------
    walls
        bool [H, W], ``[y, x]``; outside the map counts as wall.
    origins, targets
        float [n, 2] world points (x, y).

    Returns
    -------
    np.ndarray
        bool [n]: true where the line of sight is clear.
    """
    origins = np.asarray(origins, dtype=float).reshape(-1, 2)
    targets = np.asarray(targets, dtype=float).reshape(-1, 2)
    n = len(origins)
    out = np.empty(n, dtype=bool)
    padded = np.pad(walls, 1, constant_values=True)
    span = np.abs(targets - origins).max(axis=0, initial=0.0) if n else np.zeros(2)
    m = int(math.ceil(float(span.max(initial=0.0)))) + 2
    for lo in range(0, n, _CHUNK_RAYS):
        hi = min(lo + _CHUNK_RAYS, n)
        out[lo:hi] = ~_blocked(padded, origins[lo:hi], targets[lo:hi], m)
    return out


def _blocked(padded: np.ndarray, o: np.ndarray, p: np.ndarray, m: int) -> np.ndarray:
    """Rays touching a wall cell (``padded`` has a wall border; ``m`` crossings per axis)."""
    hp, wp = padded.shape
    # A segment inside a single cell crosses no grid line: look up its endpoints' cells directly.
    blocked = np.zeros(len(o), dtype=bool)
    for q in (o, p):
        qx = np.clip(np.floor(q[:, 0]).astype(np.int64) + 1, 0, wp - 1)
        qy = np.clip(np.floor(q[:, 1]).astype(np.int64) + 1, 0, hp - 1)
        blocked |= padded[qy, qx]
    d = p - o
    j = np.arange(m)
    for axis in (0, 1):  # crossings of vertical lines x = k (axis 0), then horizontal y = k
        other = 1 - axis
        lo = np.minimum(o[:, axis], p[:, axis])
        hi = np.maximum(o[:, axis], p[:, axis])
        k = np.floor(lo)[:, None] + 1.0 + j[None, :]  # grid lines strictly after lo
        valid = k < hi[:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            lam = (k - o[:, axis, None]) / d[:, axis, None]
        lam = np.where(valid, lam, 0.0)
        cross = o[:, other, None] + lam * d[:, other, None]
        # the cells on both sides of the line, and both sides of the crossing point
        a0 = k.astype(np.int64) - 1
        b0 = np.floor(cross - _EPS).astype(np.int64)
        b1 = np.floor(cross + _EPS).astype(np.int64)
        hit = np.zeros(k.shape, dtype=bool)
        for a in (a0, a0 + 1):
            for b in (b0, b1):
                if axis == 0:
                    ax, by = a, b
                else:
                    ax, by = b, a
                hit |= padded[np.clip(by + 1, 0, hp - 1), np.clip(ax + 1, 0, wp - 1)]
        blocked |= (hit & valid).any(axis=1)
    return blocked


def stencil(range_cells: float) -> tuple[np.ndarray, np.ndarray]:
    """Cell offsets (dx, dy) around an enemy's cell that can be within ``range_cells``."""
    r = int(math.ceil(range_cells)) + 1
    dy, dx = np.mgrid[-r : r + 1, -r : r + 1]
    return dx.ravel(), dy.ravel()


def enemy_view(
    walls: np.ndarray,
    poses: np.ndarray,
    range_cells: float,
    fov_deg: float,
    owner: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Seen cells of one enemy at every given step, as flat (t, y, x) index arrays.

    Parameters
    ----------
    walls
        bool [H, W].
    poses
        float [T, 3]: x, y, heading (degrees) at each step.
    owner
        int [T], optional: rows of different owners are never taken for one position (so the
        poses of several enemies of one range and cone give what one call each would give).

    Returns
    -------
    t, y, x
        int arrays of equal length: cell (x, y) is seen at step ``t`` (0-based row of ``poses``).
    """
    n_t = len(poses)
    if n_t == 0:
        empty = np.zeros(0, np.int64)
        return empty, empty, empty
    key = np.round(poses[:, :2] * 1e6).astype(np.int64)
    if owner is not None:
        key = np.column_stack([np.asarray(owner, np.int64), key])
    uniq, inverse = np.unique(key, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    # one exact representative position per distinct (rounded) position
    first = np.zeros(len(uniq), np.int64)
    first[inverse[::-1]] = np.arange(n_t)[::-1]
    range_cells = clip_range(range_cells, poses, walls.shape)
    dx, dy = stencil(range_cells)
    # each distinct position's line of sight is computed once, a block of positions at a time
    # (bounding the [positions, stencil] arrays); its steps are then read through ``inverse``
    block = max(1, VIEW_CANDIDATES // len(dx))
    order = np.argsort(inverse, kind="stable")  # steps grouped by position
    bounds = np.searchsorted(inverse[order], np.arange(0, len(uniq) + block, block))
    rows_t, rows_y, rows_x = [], [], []
    for b, lo in enumerate(range(0, len(uniq), block)):
        steps = order[bounds[b] : bounds[b + 1]]
        t, y, x = _view_block(
            walls, poses, first[lo : lo + block], inverse[steps] - lo, steps, dx, dy,
            range_cells, fov_deg,
        )  # fmt: skip
        rows_t.append(t)
        rows_y.append(y)
        rows_x.append(x)
    return np.concatenate(rows_t), np.concatenate(rows_y), np.concatenate(rows_x)


def clip_range(range_cells: float, poses: np.ndarray, shape: tuple[int, ...]) -> float:
    """``range_cells``, at most the farthest any cell centre of the map is from these poses.

    No cell lies farther, so a larger range sees exactly the same cells: the stencil (and memory)
    stays the size of the map for a range of 1e12 or infinity. NaN sees only the own cell.
    """
    if math.isnan(range_cells):
        return 0.0
    h, w = shape
    x, y = poses[:, 0], poses[:, 1]
    reach_x = float(np.maximum(np.abs(x), np.abs(x - w)).max())
    reach_y = float(np.maximum(np.abs(y), np.abs(y - h)).max())
    return min(range_cells, math.hypot(reach_x, reach_y) + 1.0)


def _view_block(
    walls: np.ndarray,
    poses: np.ndarray,
    first: np.ndarray,
    inverse: np.ndarray,
    steps: np.ndarray,
    dx: np.ndarray,
    dy: np.ndarray,
    range_cells: float,
    fov_deg: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`enemy_view` for the distinct positions ``poses[first]`` and the ``steps`` at them.

    ``inverse[k]`` is the index (into ``first``) of the position of step ``steps[k]``.
    """
    h, w = walls.shape
    origin = poses[first, :2]
    cell_x = np.floor(origin[:, 0]).astype(np.int64)[:, None] + dx[None, :]  # [U, S]
    cell_y = np.floor(origin[:, 1]).astype(np.int64)[:, None] + dy[None, :]
    vx = cell_x + 0.5 - origin[:, 0, None]
    vy = cell_y + 0.5 - origin[:, 1, None]
    dist2 = vx * vx + vy * vy
    inside = (cell_x >= 0) & (cell_x < w) & (cell_y >= 0) & (cell_y < h)
    cand = inside & (dist2 <= range_cells * range_cells + _EPS)
    cand &= ~walls[np.clip(cell_y, 0, h - 1), np.clip(cell_x, 0, w - 1)]
    ui, si = np.nonzero(cand)
    visible = np.zeros(cand.shape, dtype=bool)
    targets = np.stack([cell_x[ui, si] + 0.5, cell_y[ui, si] + 0.5], axis=1)
    visible[ui, si] = line_of_sight(walls, origin[ui], targets)

    # the cone, per step: angle between (cell - enemy) and the heading at most fov / 2
    cos_half = math.cos(math.radians(min(fov_deg, 360.0) / 2.0))
    norm = np.sqrt(dist2)
    with np.errstate(divide="ignore", invalid="ignore"):
        ux = np.where(norm > 0, vx / norm, 0.0)
        uy = np.where(norm > 0, vy / norm, 0.0)
    hd = np.radians(poses[steps, 2])
    cos_t, sin_t = np.cos(hd), np.sin(hd)
    # own cell: always seen (when it is not a wall)
    own = (dx == 0) & (dy == 0)
    rows_t, rows_s = [], []
    chunk = max(1, (1 << 22) // max(len(dx), 1))
    for lo in range(0, len(steps), chunk):
        hi = min(lo + chunk, len(steps))
        inv = inverse[lo:hi]
        dot = ux[inv] * cos_t[lo:hi, None] + uy[inv] * sin_t[lo:hi, None]
        seen = visible[inv] & ((dot >= cos_half - _EPS) | (norm[inv] <= _EPS))
        seen |= (
            own[None, :]
            & inside[inv]
            & ~walls[np.clip(cell_y[inv], 0, h - 1), np.clip(cell_x[inv], 0, w - 1)]
        )
        tt, ss = np.nonzero(seen)
        rows_t.append(steps[lo:hi][tt])
        rows_s.append(inv[tt] * len(dx) + ss)
    flat = np.concatenate(rows_s)
    return np.concatenate(rows_t), cell_y.ravel()[flat], cell_x.ravel()[flat]


def field_of_view(
    walls: np.ndarray,
    enemies: np.ndarray,
    ranges: np.ndarray,
    fovs: np.ndarray,
) -> np.ndarray:
    """Cells seen by any enemy at each step.

    Parameters
    ----------
    walls
        bool [H, W], ``[y, x]``.
    enemies
        float [T, n, 3]: x, y, heading (degrees) of each enemy at each step.
    ranges, fovs
        float [n]: each enemy's view range (cells) and field of view (degrees).

    Returns
    -------
    np.ndarray
        bool [T, H, W], ``[t, y, x]``.
    """
    n_t, n = enemies.shape[:2]
    h, w = walls.shape
    fov = np.zeros((n_t, h, w), dtype=bool)
    flat = fov.reshape(-1)
    # enemies of one range and cone in one call, each its own owner: the same cells as one call
    # per enemy, without a call's fixed cost per enemy (1,500 cameras: seconds less)
    groups: dict[tuple[float, float], list[int]] = {}
    for e in range(n):
        groups.setdefault((float(ranges[e]), float(fovs[e])), []).append(e)
    for (range_cells, fov_deg), members in groups.items():
        for lo in range(0, len(members), _GROUP_ENEMIES):
            part = members[lo : lo + _GROUP_ENEMIES]
            poses = enemies[:, part].transpose(1, 0, 2).reshape(-1, 3)  # enemy-major rows
            owner = np.repeat(np.arange(len(part)), n_t)
            t, y, x = enemy_view(walls, poses, range_cells, fov_deg, owner)
            flat[((t % n_t) * h + y) * w + x] = True
    return fov
