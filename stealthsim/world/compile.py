"""Level -> World: rasterise walls and the goal, move the enemies, compute what they see."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

import stealthsim
from stealthsim.constants import HEADING_BY_NAME
from stealthsim.errors import LevelError, Problem
from stealthsim.level import Level, LevelSource, read_source, validate_source
from stealthsim.world.checks import (
    check_level,
    check_warnings,
    enemy_params,
    size_problem,
    time_plan,
)
from stealthsim.world.enemies import enemy_poses, level_enemies
from stealthsim.world.geometry import goal_area, rasterize_walls, wall_shape
from stealthsim.world.visibility import field_of_view
from stealthsim.world.world import World


def check_source(source: LevelSource, warnings: list[Problem] | None = None) -> Level:
    """Validate a parsed level completely (schema and whole-level checks), or raise LevelError.

    When a ``warnings`` list is given, the warnings and notes of a valid level
    (:func:`~stealthsim.world.checks.check_warnings`, messages starting ``warning:`` or ``note:``)
    are appended to it; they never make the level invalid.
    """
    level = validate_source(source)
    problems, _ = check_level(level, source)
    if problems:
        raise LevelError(problems)
    if warnings is not None:
        warnings.extend(check_warnings(level, source))
    return level


def check_file(path: str | os.PathLike[str], warnings: list[Problem] | None = None) -> Level:
    """Validate a level file without compiling its horizon (what ``stealthsim check`` runs).

    ``warnings`` as in :func:`check_source`.
    """
    return check_source(read_source(path), warnings)


def compile_level(level: Level, source: LevelSource | None = None) -> World:
    """Compile a validated level into a :class:`World`.

    Parameters
    ----------
    level
        A schema-valid level. When ``source`` is given the whole-level checks run first, so the
        result is guaranteed playable at t = 0; without it the caller vouches for the level.
    source
        The parsed file it came from (for error lines and the source hash).

    The world has ``T = max(horizon, P)`` steps when the enemies repeat with a common period ``P``
    and that many steps fit the memory limit, so every step ``t`` is exact (``t >= T`` is the
    frame :meth:`World.time_index` gives); else ``T = horizon`` and ``meta["exact_steps"] = T``
    (steps from ``T`` on wrap at ``T``). See :func:`~stealthsim.world.checks.time_plan`.
    """
    if source is not None:
        problems, walls = check_level(level, source)
        if problems:
            raise LevelError(problems)
    else:
        # a level the caller vouches for is still never allocated past the memory limit
        too_large = size_problem(level, LevelSource(f"<level {level.name}>", None))
        if too_large is not None:
            raise LevelError([too_large])
    walls = rasterize_walls(level)
    plan = time_plan(level)
    times = np.arange(plan.steps)
    enemies = enemy_poses(level, times)
    ranges, fovs = enemy_params(level)
    fov = field_of_view(walls, enemies, ranges, fovs)
    kinds = np.array([kind.code for kind, _, _ in level_enemies(level)], dtype=np.int8)
    meta = {
        "name": level.name,
        "format_version": level.version,
        "stealthsim_version": stealthsim.__version__,
        "source_sha256": source.sha256 if source is not None else "",
        "source": source.path if source is not None else "",
        "period": plan.period,
        "horizon_requested": plan.requested,
        "exact_steps": plan.exact_steps,
    }
    sx, sy = level.start.at
    return World(
        walls=walls,
        goal=goal_area(level, walls),
        fov=fov,
        start=np.array(
            [int(np.floor(sx)), int(np.floor(sy)), HEADING_BY_NAME[level.start.heading]]
        ),
        goal_xy=np.array(level.goal.at, dtype=float),
        enemies=enemies,
        enemy_kind=kinds,
        enemy_range=ranges,
        enemy_fov=fovs,
        meta=meta,
        level=level,
        **_drawing(level),
    )


def _drawing(level: Level) -> dict[str, Any]:
    """What the pictures draw besides the grids: wall outlines, guard routes, camera sweeps.

    Kept in the World (and its ``.npz``) so that a loaded world draws like a compiled one.
    """
    outlines = []
    for wall in level.walls:
        shape = wall_shape(wall)
        outlines += [
            np.asarray(ring.coords, dtype=float) for ring in [shape.exterior, *shape.interiors]
        ]
    enemies = level_enemies(level)
    sweep = np.full((len(enemies), 2), np.nan)
    for e, (kind, _, item) in enumerate(enemies):
        swept = kind.sweep(item)
        if swept is not None:
            sweep[e] = swept
    drawn = [kind.route(item) for kind, _, item in enemies]
    routes = [route for route, _ in drawn]
    modes = [mode for _, mode in drawn]
    return {
        "wall_outlines": tuple(outlines),
        "enemy_sweep": sweep,
        "enemy_route": tuple(routes),
        "enemy_route_mode": tuple(modes),
        "goal_radius": float(level.goal.radius),
    }


def load_world(path: str | os.PathLike[str]) -> World:
    """Read, validate and compile a level file (``stealthsim.load_level``)."""
    source = read_source(path)
    level = validate_source(source)
    return compile_level(level, source)
