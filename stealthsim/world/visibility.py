"""What enemies see: range, view cone and occlusion by wall cells.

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
camera has one, a patrolling guard one per point of its cycle) over a stencil of the cells within
range (a square, cut to the map), then combined with the cone of each time step (vectorised with
numpy). The segment test itself is one compiled kernel, :func:`segments_clear`, which the
first-time player's view uses too.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)

_EPS = 1e-9
#: Distinct enemy positions x stencil cells looked at in one block of :func:`enemy_view`: bounds
#: its temporary arrays (tens of bytes each) however many steps and positions a level has.
VIEW_CANDIDATES = 1 << 20

#: Enemies looked at in one call of :func:`enemy_view` by :func:`field_of_view` (bounds the
#: copy of their poses).
_GROUP_ENEMIES = 256


def line_of_sight(walls: np.ndarray, origins: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Whether each segment ``origins[i] -> targets[i]`` touches no wall cell.

    Parameters
    ----------
    walls
        bool [H, W], ``[y, x]``; outside the map counts as wall.
    origins, targets
        float [n, 2] world points (x, y); ``origins`` may also be one point, [1, 2] or [2], the
        origin of every segment.

    Returns
    -------
    np.ndarray
        bool [n]: true where the line of sight is clear.
    """
    targets = np.ascontiguousarray(targets, dtype=np.float64).reshape(-1, 2)
    origins = np.ascontiguousarray(origins, dtype=np.float64).reshape(-1, 2)
    padded = np.pad(walls, 1, constant_values=True)
    return segments_clear(padded, wall_counts(padded), origins, targets)


def wall_counts(padded: np.ndarray) -> np.ndarray:
    """Summed-area table of a padded wall grid: int64 [H + 3, W + 3], ``[y, x]``.

    Entry ``[y, x]`` counts the wall cells of ``padded[:y, :x]``, so any rectangle's walls are four
    lookups (:func:`segments_clear`'s shortcut).
    """
    counts = np.zeros((padded.shape[0] + 1, padded.shape[1] + 1), np.int64)
    np.cumsum(np.cumsum(padded, axis=0, dtype=np.int64), axis=1, out=counts[1:, 1:])
    return counts


#: How far past a segment's bounding box :func:`segments_clear`'s first shortcut looks (world
#: units): the crossing test reads the cells on both sides of a crossing ``_EPS`` away, and
#: rounding moves a computed crossing by far less than this.
_BOX_MARGIN = 1e-6

#: Grid-line crossings :func:`segments_clear` looks at as one block: a block whose cells hold no
#: wall (four lookups) is passed without testing its crossings one by one.
_BLOCK = 32


@nb.njit(cache=True)
def _box_walls(counts, hp, wp, x0, x1, y0, y1):
    """Wall cells of ``padded[y0 + 1 .. y1 + 1, x0 + 1 .. x1 + 1]`` (map cells, clipped as read)."""
    x0 = min(max(x0 + 1, 0), wp - 1)
    x1 = min(max(x1 + 1, 0), wp - 1)
    y0 = min(max(y0 + 1, 0), hp - 1)
    y1 = min(max(y1 + 1, 0), hp - 1)
    return counts[y1 + 1, x1 + 1] - counts[y0, x1 + 1] - counts[y1 + 1, x0] + counts[y0, x0]


@nb.njit(cache=True)
def segments_clear(padded, counts, origins, targets):
    """Whether each segment ``origins[i] -> targets[i]`` (one origin: ``origins[0]``) is clear.

    The rule of the module's docstring, one segment at a time: the cells of both end points, then
    every crossing of a vertical grid line and of a horizontal one, the (up to four) cells at each
    (``_EPS`` either side of the crossing point). ``padded`` is the wall grid with a wall border,
    ``counts`` its :func:`wall_counts`. Two shortcuts, both exact since they only skip cells that
    hold no wall: a segment whose bounding box (widened by :data:`_BOX_MARGIN`) holds no wall is
    clear at once, and the crossings of one axis are taken :data:`_BLOCK` at a time, a block
    tested one by one only when the cells it reads (between its first and last crossing, which
    move monotonically along the segment) hold a wall. So a view across an open floor costs the
    same however long it is, and a long one across a few walls a thirty-second of the steps.
    """
    hp, wp = padded.shape
    n = targets.shape[0]
    single = origins.shape[0] == 1
    out = np.empty(n, np.bool_)
    for i in range(n):
        j = 0 if single else i
        ox, oy = origins[j, 0], origins[j, 1]
        px, py = targets[i, 0], targets[i, 1]
        box = _box_walls(
            counts, hp, wp,
            int(np.floor(min(ox, px) - _BOX_MARGIN)), int(np.floor(max(ox, px) + _BOX_MARGIN)),
            int(np.floor(min(oy, py) - _BOX_MARGIN)), int(np.floor(max(oy, py) + _BOX_MARGIN)),
        )  # fmt: skip
        if box == 0:
            out[i] = True
            continue
        blocked = False
        for qx, qy in ((ox, oy), (px, py)):
            cx = min(max(int(np.floor(qx)) + 1, 0), wp - 1)
            cy = min(max(int(np.floor(qy)) + 1, 0), hp - 1)
            blocked |= padded[cy, cx]
        d0, d1 = px - ox, py - oy
        for axis in range(2):
            if blocked:
                break
            if axis == 0:
                oa, ob, pa, da, db = ox, oy, px, d0, d1
            else:
                oa, ob, pa, da, db = oy, ox, py, d1, d0
            lo, hi = min(oa, pa), max(oa, pa)
            k = np.floor(lo) + 1.0
            while k < hi and not blocked:
                last = k + (_BLOCK - 1)
                if not last < hi:  # the block's last crossing: the last line before hi
                    last = np.ceil(hi) - 1.0
                c0 = ob + (k - oa) / da * db
                c1 = ob + (last - oa) / da * db
                a0, a1 = int(k) - 1, int(last)
                b0 = int(np.floor(min(c0, c1) - _EPS))
                b1 = int(np.floor(max(c0, c1) + _EPS))
                if axis == 0:
                    walls_here = _box_walls(counts, hp, wp, a0, a1, b0, b1)
                else:
                    walls_here = _box_walls(counts, hp, wp, b0, b1, a0, a1)
                if walls_here == 0:
                    k = last + 1.0
                    continue
                while k <= last and not blocked:
                    lam = (k - oa) / da
                    cross = ob + lam * db
                    a0 = int(k) - 1
                    b0 = int(np.floor(cross - _EPS))
                    b1 = int(np.floor(cross + _EPS))
                    for a in (a0, a0 + 1):
                        for b in (b0, b1):
                            ax, by = (a, b) if axis == 0 else (b, a)
                            if padded[min(max(by + 1, 0), hp - 1), min(max(ax + 1, 0), wp - 1)]:
                                blocked = True
                    k += 1.0
        out[i] = not blocked
    return out


def stencil(
    range_cells: float, reach: tuple[float, float] = (math.inf, math.inf)
) -> tuple[np.ndarray, np.ndarray]:
    """Cell offsets (dx, dy) around an enemy's cell that can be within ``range_cells``.

    ``reach`` (:func:`map_reach`) bounds them on each axis: no cell of the map lies farther that
    way, so a long range on a long, thin map gives a long, thin stencil, not a square of the
    map's length (200,000 x 1 cells and a range of 1e5 asked for 596 GiB).
    """
    rx = int(math.ceil(min(range_cells, reach[0]))) + 1
    ry = int(math.ceil(min(range_cells, reach[1]))) + 1
    dy, dx = np.mgrid[-ry : ry + 1, -rx : rx + 1]
    return dx.ravel(), dy.ravel()


def map_reach(poses: np.ndarray, shape: tuple[int, ...]) -> tuple[float, float]:
    """How far along x and along y any point of the map is from these poses, at most."""
    h, w = shape
    x, y = poses[:, 0], poses[:, 1]
    reach_x = float(np.maximum(np.abs(x), np.abs(x - w)).max())
    reach_y = float(np.maximum(np.abs(y), np.abs(y - h)).max())
    return reach_x, reach_y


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
    dx, dy = stencil(range_cells, map_reach(poses, walls.shape))
    # each distinct position's line of sight is computed once, a block of positions at a time
    # (bounding the [positions, stencil] arrays); its steps are then read through ``inverse``
    padded = np.pad(walls, 1, constant_values=True)  # the sight lines' grids, once per call
    sight = (padded, wall_counts(padded))
    block = max(1, VIEW_CANDIDATES // len(dx))
    order = np.argsort(inverse, kind="stable")  # steps grouped by position
    bounds = np.searchsorted(inverse[order], np.arange(0, len(uniq) + block, block))
    rows_t, rows_y, rows_x = [], [], []
    for b, lo in enumerate(range(0, len(uniq), block)):
        steps = order[bounds[b] : bounds[b + 1]]
        t, y, x = _view_block(
            walls, poses, first[lo : lo + block], inverse[steps] - lo, steps, dx, dy,
            range_cells, fov_deg, sight,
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
    return min(range_cells, math.hypot(*map_reach(poses, shape)) + 1.0)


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
    sight: tuple[np.ndarray, np.ndarray],
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`enemy_view` for the distinct positions ``poses[first]`` and the ``steps`` at them.

    ``inverse[k]`` is the index (into ``first``) of the position of step ``steps[k]``; ``sight``
    is the padded walls and their :func:`wall_counts`, for :func:`segments_clear`.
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
    visible[ui, si] = segments_clear(*sight, np.ascontiguousarray(origin[ui]), targets)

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
