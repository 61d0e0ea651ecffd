"""Guards and cameras on a draft, and the common period they repeat with.

:func:`_pick_guards` puts guards on the draft's routes (more often on those near a short path to
the goal, never setting out in view of the start); :func:`_place_cameras` puts cameras in free
corners or beside walls, away from the start; :func:`_fit_period` picks the common period and trims
every route so that each guard's cycle and each camera's sweep divide it.
"""

from __future__ import annotations

import math

import numpy as np

from stealthsim.generate.draft import _Camera, _Draft, _Guard, _Route
from stealthsim.generate.options import MAX_PERIOD
from stealthsim.world.distances import walking_distances

_GUARD_SPEEDS = (0.5, 0.5, 1.0)
_CAMERA_FOVS = (45, 60, 75, 90)
_GUARD_FOVS = (60, 90, 90, 120)
_QUADRANT = (45, 135, 225, 315)  # the open quadrant of a corner cell: NE, NW, SW, SE


def _pick_guards(rng: np.random.Generator, draft: _Draft, n: int) -> list[_Guard] | None:
    """``n`` guards on the draft's routes (reused, reversed, when there are fewer routes).

    None when a guard would set out within its view range of the start (a pingpong route is
    walked the other way instead, when that helps).
    """
    if n == 0:
        return []
    routes = [r for r in draft.routes if r.variants]  # a route too short has no variant
    if not routes:
        return None
    near = draft.near_path if draft.near_path is not None else ~draft.walls
    weights = [1.0 + 4.0 * _on(near, r.variants[r.length]) for r in routes]
    order = _weighted_order(rng, weights)
    speeds = draft.speeds or _GUARD_SPEEDS
    guards = []
    for g in range(n):
        route = routes[order[g % len(order)]]
        if g >= len(order):  # a second guard on a route walks it the other way round
            route = _reversed(route)
        view = int(rng.integers(3, 6))
        if _near(route, draft.start, view):
            if route.mode == "loop" or _near(_reversed(route), draft.start, view):
                return None
            route = _reversed(route)
        guards.append(_Guard(route, float(rng.choice(speeds)), view, int(rng.choice(_GUARD_FOVS))))
    return guards


def _reversed(route: _Route) -> _Route:
    return _Route(route.mode, {k: v[::-1] for k, v in route.variants.items()})


def _near(route: _Route, cell: tuple[int, int], view: int) -> bool:
    """Whether the route's longest variant sets out within ``view + 1.5`` cells of ``cell``."""
    x, y = route.variants[route.length][0]
    return math.hypot(x - cell[0], y - cell[1]) <= view + 1.5


def _weighted_order(rng: np.random.Generator, weights: list[float]) -> list[int]:
    """All indices of ``weights`` in a random order, heavier ones earlier (no replacement)."""
    if not weights:
        return []
    p = np.asarray(weights, float)
    return [int(i) for i in rng.choice(len(p), size=len(p), replace=False, p=p / p.sum())]


def _on(mask: np.ndarray, points: list[tuple[int, int]]) -> float:
    """Share of the cells along the axis-aligned path ``points`` that ``mask`` marks."""
    cells = [points[0]]
    for (ax, ay), (bx, by) in zip(points, points[1:], strict=False):
        n = abs(bx - ax) + abs(by - ay)
        dx, dy = int(np.sign(bx - ax)), int(np.sign(by - ay))
        cells += [(ax + dx * k, ay + dy * k) for k in range(1, n + 1)]
    return float(np.mean([mask[y, x] for x, y in cells]))


def _dilate(mask: np.ndarray, steps: int) -> np.ndarray:
    """``mask`` grown by ``steps`` cells (4-neighbourhood)."""
    out = mask.copy()
    for _ in range(steps):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


def _distances(walls: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
    """Walking distance (4-neighbourhood, free cells) from ``cell`` to every cell; -1 unreached.

    The world's one BFS (:func:`~stealthsim.world.distances.walking_distances`).
    """
    front = np.zeros(walls.shape, bool)
    front[cell[1], cell[0]] = True
    return walking_distances(walls, front)


def _near_path(
    walls: np.ndarray, start: tuple[int, int], goal: tuple[int, int]
) -> np.ndarray | None:
    """Cells on a path from start to goal at most ~30 % longer than the shortest; None if none."""
    ds, dg = _distances(walls, start), _distances(walls, goal)
    shortest = ds[goal[1], goal[0]]
    if shortest < 0:
        return None
    slack = max(4, int(0.3 * shortest))
    return (ds >= 0) & (dg >= 0) & (ds + dg <= shortest + slack)


def _corners(walls: np.ndarray) -> np.ndarray:
    """Open quadrant (index into _QUADRANT) of each free corner cell, else -1: int [H, W]."""
    pad = np.pad(walls, 1, constant_values=True)
    left, right = pad[1:-1, :-2], pad[1:-1, 2:]
    down, up = pad[:-2, 1:-1], pad[2:, 1:-1]
    free = ~walls
    out = np.full(walls.shape, -1, np.int64)
    for q, (a, b, c, d) in enumerate(
        ((left, down, right, up), (right, down, left, up), (right, up, left, down),
         (left, up, right, down))
    ):  # fmt: skip
        out[free & a & b & ~c & ~d & (out < 0)] = q
    return out


def _place_cameras(rng: np.random.Generator, draft: _Draft, n: int) -> list[_Camera] | None:
    """``n`` cameras in free corners (else beside a wall), away from the start and each other."""
    if n == 0:
        return []
    walls = draft.walls
    h, w = walls.shape
    ys, xs = np.mgrid[0:h, 0:w]
    sx, sy = draft.start
    gx, gy = draft.goal
    away = (np.hypot(xs - sx, ys - sy) > 7) & ~((xs == gx) & (ys == gy)) & draft.camera_mask
    corners = _corners(walls)
    pad = np.pad(walls, 1, constant_values=True)
    # beside a wall: look away from it (east when the wall is west of the cell, ...)
    beside = np.full(walls.shape, -1, np.int64)
    for heading, blocked in ((0, pad[1:-1, :-2]), (90, pad[:-2, 1:-1]), (180, pad[1:-1, 2:]),
                             (270, pad[2:, 1:-1])):  # fmt: skip
        beside[~walls & blocked & (beside < 0)] = heading
    chosen: list[tuple[int, int, int]] = []  # x, y, central heading
    for cells, heading_of in (
        (np.argwhere(away & (corners >= 0)), lambda y, x: _QUADRANT[corners[y, x]]),
        (np.argwhere(away & (beside >= 0)), lambda y, x: int(beside[y, x])),
    ):
        near = draft.near_path if draft.near_path is not None else ~walls
        reach = _dilate(near, 2)
        for k in _weighted_order(rng, [6.0 if reach[y, x] else 1.0 for y, x in cells]):
            if len(chosen) == n:
                break
            y, x = (int(v) for v in cells[int(k)])
            if all(math.hypot(x - cx, y - cy) >= 4 for cx, cy, _ in chosen):
                chosen.append((x, y, heading_of(y, x)))
    if len(chosen) < n:
        return None
    cameras = []
    for x, y, centre in chosen:
        cam = _Camera((x, y), int(rng.integers(3, 7)), int(rng.choice(_CAMERA_FOVS)))
        if rng.random() < draft.sweep_share:
            half = int(rng.choice([30, 45]))
            ends = (centre - half, centre + half)
            cam.sweep = ends if rng.random() < 0.5 else ends[::-1]
        else:
            cam.heading = centre + int(rng.choice([-15, 0, 15]))
        cameras.append(cam)
    return cameras


def _fit_period(
    rng: np.random.Generator, guards: list[_Guard], cameras: list[_Camera]
) -> int | None:
    """Choose the common period P and trim every guard route so that its cycle divides P.

    P is the smallest multiple of 12 up to :data:`MAX_PERIOD` that keeps (nearly) the most route
    length; sweeping cameras get periods of 24..120 steps dividing P.
    """
    sweeping = [c for c in cameras if c.sweep is not None]
    if guards:
        best: list[tuple[float, int, list[int]]] = []
        for p in range(12, MAX_PERIOD + 1, 12):
            if sweeping and not _divisors(p):
                continue
            keep = []
            for g in guards:
                fits = [n for n in g.route.variants if p % (g.factor * n) == 0]
                if not fits:
                    break
                keep.append(max(fits))
            else:
                score = sum(k / g.route.length for k, g in zip(keep, guards, strict=True))
                best.append((score, p, keep))
        if not best:
            return None
        top = max(s for s, _, _ in best)
        score, period, keep = next(b for b in best if b[0] >= top * 0.97 - 1e-9)
        for g, n in zip(guards, keep, strict=True):
            g.path = g.route.variants[n]
    else:
        period = int(rng.choice([240, 360, 480, 720]))
    for cam in sweeping:
        cam.period = int(rng.choice(_divisors(period)))
    return period


def _divisors(p: int) -> list[int]:
    return [d for d in range(24, 121) if p % d == 0]
