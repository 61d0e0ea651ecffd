"""Whole-level checks that need geometry: placement, reachability of the goal area, size, t = 0.

These run on a schema-valid :class:`~stealthsim.level.Level` and return every problem found, each
located on its line; :func:`check_level` is what ``stealthsim check`` runs, without compiling the
whole horizon (only step 0 is looked at). :func:`time_plan` decides how many steps a level compiles
to (its horizon, or the enemies' common period when that is longer and fits the memory limit) and
:func:`check_warnings` reports what a valid level's author should know about it (never an error).
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon
from shapely.validation import explain_validity

from stealthsim.errors import Problem
from stealthsim.level import Level, LevelSource
from stealthsim.level.limits import DEFAULT_MAX_FOV_BYTES as DEFAULT_MAX_FOV_BYTES  # re-exported
from stealthsim.level.limits import POSE_BYTES, max_fov_bytes, size_problem
from stealthsim.level.limits import format_bytes as _size
from stealthsim.level.schema import Guard
from stealthsim.world.distances import goal_distances
from stealthsim.world.enemies import common_period, enemy_poses, level_enemies
from stealthsim.world.geometry import goal_area, rasterize_walls
from stealthsim.world.visibility import field_of_view


def check_level(level: Level, source: LevelSource) -> tuple[list[Problem], np.ndarray | None]:
    """All whole-level problems of ``level``; also the wall grid when it could be built."""
    problems: list[Problem] = []

    def add(loc: tuple, message: str) -> None:
        problems.append(source.problem(loc, message))

    too_large = size_problem(level, source)
    if too_large is not None:
        return [too_large], None
    w, h = level.size

    for i, wall in enumerate(level.walls):
        if wall.polygon is not None:
            poly = Polygon(wall.polygon)
            if not poly.is_valid:
                why = explain_validity(poly).split("[")[0].strip().lower()
                add(
                    ("walls", i, "polygon"),
                    f"walls[{i}].polygon is not a simple polygon ({why}): edges must not cross",
                )
            elif poly.area <= 0:
                add(("walls", i, "polygon"), f"walls[{i}].polygon has zero area")
    if problems:
        return problems, None
    walls = rasterize_walls(level)

    def inside(p: tuple[float, float]) -> bool:
        return 0 <= p[0] < w and 0 <= p[1] < h

    def cell(p: tuple[float, float]) -> tuple[int, int]:
        return int(np.floor(p[1])), int(np.floor(p[0]))

    where = f"outside the {w} x {h} map"
    if not inside(level.start.at):
        add(("start", "at"), f"start {list(level.start.at)} is {where}")
    elif walls[cell(level.start.at)]:
        add(("start", "at"), f"start {list(level.start.at)} is inside a wall")
    if not inside(level.goal.at):
        add(("goal", "at"), f"goal {list(level.goal.at)} is {where}")
    else:
        if walls[cell(level.goal.at)]:
            add(("goal", "at"), f"goal {list(level.goal.at)} is inside a wall")
        if not goal_area(level, walls).any():
            add(("goal",), "the goal area has no free cell (move the goal or enlarge its radius)")
    for kind, i, item in level_enemies(level):
        for loc, p, what in kind.places(item):
            if not inside(p):
                add((kind.key, i, *loc), f"{kind.key}[{i}] {what} {list(p)} is {where}")
    if problems:
        return problems, walls

    # Step 0 only: a start the player cannot stand on is a broken level, not a hard one.
    poses = enemy_poses(level, np.zeros(1))
    ranges, fovs = enemy_params(level)
    fov0 = field_of_view(walls, poses, ranges, fovs)[0]
    if fov0[cell(level.start.at)]:
        add(("start", "at"), f"start {list(level.start.at)} is seen by an enemy at t = 0")
    return problems, walls


@dataclass(frozen=True)
class TimePlan:
    """How many steps a level compiles to, and which steps of its world are exact.

    Attributes
    ----------
    requested : int
        The file's ``horizon``.
    steps : int
        Steps compiled, ``T``: ``max(horizon, period)`` when the enemies have a common period whose
        seen-cell grid fits :func:`max_fov_bytes`, else the horizon.
    period : int or None
        The enemies' common period (:func:`~stealthsim.world.enemies.common_period`).
    exact_steps : int or None
        ``None`` when every step ``t`` (also ``t >= T``, repeating the period) is exact; else ``T``:
        steps from ``T`` on wrap at ``T`` and are an approximation.
    reason : str
        Why steps from ``T`` on are approximate (empty when they are exact).
    """

    requested: int
    steps: int
    period: int | None
    exact_steps: int | None
    reason: str = ""


def time_plan(level: Level) -> TimePlan:
    """How many steps ``level`` compiles to so that, where possible, every step is exact."""
    horizon = level.horizon
    period = common_period(level)
    if period is None:
        why = "the enemies' common period is not a whole number of steps"
        return TimePlan(horizon, horizon, None, horizon, why)
    steps = max(horizon, period)
    w, h = level.size
    need, limit = steps * w * h, max_fov_bytes()
    what = f"{period} steps x {w} x {h} cells"
    n = len(level.cameras) + len(level.guards)
    if steps * n * POSE_BYTES > need:  # the enemies' poses are the larger part
        need, what = steps * n * POSE_BYTES, f"{period} steps x {n} enemies' poses"
    if need > limit:
        why = (
            f"the enemies' common period of {period} steps would need {_size(need)} "
            f"({what}), over the limit of {_size(limit)} (raise STEALTHSIM_MAX_FOV_MB)"
        )
        return TimePlan(horizon, horizon, period, horizon, why)
    return TimePlan(horizon, steps, period, None)


def check_warnings(level: Level, source: LevelSource) -> list[Problem]:
    """What the author of a valid ``level`` should know; never a reason to fail the check.

    Each is a :class:`~stealthsim.errors.Problem` whose message starts with ``warning:`` (worth
    fixing in the file) or ``note:`` (a limit of the compiled world), in line order: the horizon's
    (on the ``horizon`` line) and the :func:`design_warnings`.
    """
    plan = time_plan(level)
    line = source.line_of(("horizon",))
    horizon = f"horizon {plan.requested}"
    if ("horizon",) not in source.lines:
        horizon = f"the default {horizon} (no horizon key)"
    out: list[Problem] = []
    if plan.exact_steps is None:
        if plan.steps > plan.requested:
            out.append(
                Problem(
                    source.path,
                    line,
                    f"warning: {horizon} is shorter than the enemies' common "
                    f"period {plan.period} steps; compiled to {plan.steps} steps so that every "
                    f"step is exact",
                )
            )
    else:
        out.append(
            Problem(
                source.path,
                line,
                f"note: only steps 0..{plan.steps - 1} are exact; later steps wrap at the horizon "
                f"{plan.steps} and approximate the enemies' motion: {plan.reason}",
            )
        )
    out.extend(design_warnings(level, source))
    return sorted(out, key=lambda p: p.line)


def design_warnings(level: Level, source: LevelSource) -> list[Problem]:
    """Likely design mistakes in a level that passed :func:`check_level` (``warning:`` messages).

    Enemies inside walls (a camera, or a guard waypoint, in a wall cell), a guard path segment that
    crosses a wall cell, two enemies in one cell facing the same way at t = 0 (a copied enemy),
    and a start that cannot walk to the goal area even with no enemies.
    """
    walls = rasterize_walls(level)
    out: list[Problem] = []

    def add(loc: tuple, message: str) -> None:
        out.append(Problem(source.path, source.line_of(loc), f"warning: {message}"))

    def in_wall(p: tuple[float, float]) -> bool:
        return bool(walls[int(np.floor(p[1])), int(np.floor(p[0]))])

    for i, cam in enumerate(level.cameras):
        if in_wall(cam.at):
            add(("cameras", i, "at"), f"cameras[{i}] at {list(cam.at)} is inside a wall cell")
    for i, guard in enumerate(level.guards):
        walled = {j for j, p in enumerate(guard.path) if in_wall(p)}
        for j in sorted(walled):
            add(
                ("guards", i, "path", j),
                f"guards[{i}] waypoint {j} {list(guard.path[j])} is inside a wall cell",
            )
        for a, b, closing in _guard_segments(guard):
            if a in walled or b in walled:
                continue  # the waypoint warning already says it
            entry = _wall_entry(walls, guard.path[a], guard.path[b])
            if entry is not None:
                back = " (the loop walks back to its first waypoint)" if closing else ""
                add(
                    ("guards", i, "path", a),
                    f"guards[{i}] walks through a wall between waypoint {a} "
                    f"{list(guard.path[a])} and waypoint {b} {list(guard.path[b])}{back}, "
                    f"entering it at [{entry[0]:.2f}, {entry[1]:.2f}]",
                )

    copies = copied_enemies(level, limit=MAX_COPIED_LISTED + 1)
    for (name_a, loc_a, cell), (name_b, _, _) in copies[:MAX_COPIED_LISTED]:
        add(
            loc_a,
            f"{name_a} and {name_b} stand in the same cell [{cell[0]}, {cell[1]}] "
            "facing the same way at t = 0 (one enemy copied twice?)",
        )
    if len(copies) > MAX_COPIED_LISTED:
        add(
            copies[MAX_COPIED_LISTED][0][1],
            f"more enemies than these are copied: only the first {MAX_COPIED_LISTED:,} pairs "
            "are listed",
        )

    reach = _reachability_warning(level, walls)
    if reach is not None:
        add(*reach)

    return out


#: Most copied-enemy pairs ``stealthsim check`` lists (a level of thousands of copies in one cell
#: would print millions of lines); one more warning says that there are more.
MAX_COPIED_LISTED = 1000


def copied_enemies(
    level: Level, limit: int | None = None
) -> list[tuple[tuple[str, tuple, tuple[int, int]], ...]]:
    """Pairs of enemies in one cell facing the same way (within 1 degree) at t = 0.

    Parameters
    ----------
    level
        A valid level.
    limit
        Stop after this many pairs (the first ones in file order); ``None``: all of them.

    Returns
    -------
    list
        One ``((name, location, cell), (name, location, cell))`` pair per copied enemy, in file
        order; ``name`` is e.g. ``"guards[1]"`` and ``location`` its key path in the file.
    """
    poses = _start_poses(level)
    by_cell: dict[tuple[int, int], list[int]] = {}  # only enemies sharing a cell are compared
    for k, pose in enumerate(poses):
        by_cell.setdefault(pose[2], []).append(k)
    # within a cell, by heading (mod 360): each enemy is compared only with those facing within
    # a hair more than 1 degree of it, not with every enemy of its cell
    rings: dict[tuple[int, int], tuple[list[float], list[int]]] = {}
    for cell, members in by_cell.items():
        ring = sorted((poses[k][3] % 360.0, k) for k in members)
        rings[cell] = ([h for h, _ in ring], [k for _, k in ring])
    pairs = []
    for a, (name_a, loc_a, cell_a, head_a) in enumerate(poses):
        headings, members = rings[cell_a]
        if len(members) < 2:
            continue
        h, near = head_a % 360.0, set()
        for turn in (0.0, -360.0, 360.0):
            lo = bisect.bisect_left(headings, h + turn - _NEAR_DEG)
            near.update(members[lo : bisect.bisect_right(headings, h + turn + _NEAR_DEG)])
        for b in sorted(near):
            name_b, loc_b, cell_b, head_b = poses[b]
            if b > a and abs((head_a - head_b + 180.0) % 360.0 - 180.0) < 1.0:
                pairs.append(((name_a, loc_a, cell_a), (name_b, loc_b, cell_b)))
                if limit is not None and len(pairs) >= limit:
                    return pairs
    return pairs


#: The heading window (degrees) searched for copies: 1 degree and more than the rounding of
#: ``head_a - head_b`` for any heading a level would use.
_NEAR_DEG = 1.0 + 1e-6


def _start_poses(level: Level) -> list[tuple[str, tuple, tuple[int, int], float]]:
    """Every enemy's name, file location, cell and heading (degrees) at t = 0.

    A camera faces its static heading or its sweep's ``from``; a guard stands on its first
    waypoint facing the next different one (a stationary guard: its ``heading``).
    """
    out = []
    for kind, i, item in level_enemies(level):
        loc, (x0, y0), heading = kind.start(item)
        cell = (int(np.floor(x0)), int(np.floor(y0)))
        out.append((f"{kind.key}[{i}]", (kind.key, i, *loc), cell, heading))
    return out


def _guard_segments(guard: Guard) -> list[tuple[int, int, bool]]:
    """The segments a guard walks as (waypoint index, waypoint index, is the loop's closing one).

    Repeated consecutive waypoints are skipped (the index kept is the first of a run); a loop's
    closing segment is listed only when it is a segment of its own (not a path that already ends
    on its first waypoint, nor the reverse of a two-point path's only segment).
    """
    kept = [0]
    for j in range(1, len(guard.path)):
        if guard.path[j] != guard.path[kept[-1]]:
            kept.append(j)
    segments = [(a, b, False) for a, b in zip(kept, kept[1:], strict=False)]
    last = guard.path[kept[-1]]
    if guard.mode == "loop" and len(kept) >= 3 and last != guard.path[0]:
        segments.append((kept[-1], 0, True))
    return segments


def _wall_entry(walls: np.ndarray, p: tuple, q: tuple) -> tuple[float, float] | None:
    """Where the segment ``p -> q`` first enters a wall cell (exact), or None when it never does.

    The segment is cut at every grid line it crosses; each piece lies in one cell (the cell of its
    midpoint, as a guard standing there is in the cell containing its position).
    """
    p0, d = np.asarray(p, dtype=float), np.subtract(q, p, dtype=float)
    cuts = [0.0, 1.0]
    for k in range(2):
        if d[k] != 0:
            lo, hi = sorted((p0[k], p0[k] + d[k]))
            lines = np.arange(np.floor(lo) + 1, np.ceil(hi))
            cuts.extend(((lines - p0[k]) / d[k]).tolist())
    t = np.unique(np.clip(cuts, 0.0, 1.0))
    mid = p0 + np.outer((t[:-1] + t[1:]) / 2, d)
    hit = walls[np.floor(mid[:, 1]).astype(int), np.floor(mid[:, 0]).astype(int)]
    if not hit.any():
        return None
    x, y = p0 + t[int(np.argmax(hit))] * d
    return float(x), float(y)


def _reachability_warning(level: Level, walls: np.ndarray) -> tuple[tuple, str] | None:
    """(location, message) when no 4-connected walk over free cells joins the start and the goal.

    Worded for the smaller side: a start walled in, or a goal area walled off.
    """
    goal = goal_area(level, walls)
    sx, sy = (int(np.floor(v)) for v in level.start.at)
    to_goal = goal_distances(walls, goal)
    if to_goal[sy, sx] >= 0:
        return None
    start = np.zeros_like(walls)
    start[sy, sx] = True
    start_side = int((goal_distances(walls, start) >= 0).sum())
    goal_side = int((to_goal >= 0).sum())
    if start_side <= goal_side:
        return ("start", "at"), (
            f"the start {list(level.start.at)} cannot reach the goal area even with no enemies: "
            f"walls shut it in with {_cells(start_side)}"
        )
    return ("goal", "at"), (
        f"no free path reaches the goal area from the start, even with no enemies: walls shut "
        f"the goal in with {_cells(goal_side)}"
    )


def _cells(n: int) -> str:
    return "1 free cell" if n == 1 else f"{n} free cells"


def enemy_params(level: Level) -> tuple[np.ndarray, np.ndarray]:
    """Range and fov of every enemy, cameras first then guards."""
    enemies = [item for _, _, item in level_enemies(level)]
    return (
        np.array([e.range_cells for e in enemies], dtype=float),
        np.array([e.fov_deg for e in enemies], dtype=float),
    )
