"""Enemy poses over time: cameras (static or sweeping) and guards walking their paths.

Conventions (documented in docs/level-format.md):

* A sweeping camera's heading is a triangle wave: ``from`` at t = 0, ``to`` at t = period / 2,
  back to ``from`` at t = period, interpolating the numbers linearly (so 350 -> 10 sweeps through
  180; write -10 -> 10 to sweep across east).
* A guard starts on its first waypoint at t = 0 and covers ``speed`` world units per step along the
  path (``loop`` closes the path back to the first waypoint; ``pingpong`` walks it back and forth).
  Its heading at step t is the direction it walks during [t, t + 1): on reaching a waypoint it
  already faces the next segment, and at a pingpong turn it already faces back.

Each kind of enemy is one :class:`EnemyKindSpec` in :data:`KINDS`: its code, the level's list of
it, and its poses, period, places, start pose and drawn sweep or route as functions of one item.
Everything that goes over a level's enemies (:func:`enemy_poses`, :func:`common_period`, the
compiler, the whole-level checks) goes through :func:`level_enemies`, never naming a kind; the
pictures draw each kind by its code (:mod:`stealthsim.render.kinds`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from stealthsim.constants import CAMERA, ENEMY_KIND_NAMES, GUARD
from stealthsim.level.schema import Camera, Guard, Level


def camera_poses(camera: Camera, times: np.ndarray) -> np.ndarray:
    """Pose of a camera at each of ``times`` (world steps); a sweep is a triangle wave.

    Returns
    -------
    np.ndarray
        float [len(times), 3]: x, y, heading (degrees).
    """
    out = np.empty((len(times), 3))
    out[:, 0], out[:, 1] = camera.at
    if camera.sweep is None:
        out[:, 2] = camera.heading_deg
    else:
        s = camera.sweep
        phase = np.mod(times / s.period, 1.0)
        tri = np.where(phase < 0.5, 2.0 * phase, 2.0 - 2.0 * phase)
        out[:, 2] = s.from_deg + (s.to_deg - s.from_deg) * tri
    return out


def _clean_path(guard: Guard) -> np.ndarray:
    """Waypoints without zero-length segments (and, for loops, without a closing duplicate)."""
    pts = [guard.path[0]]
    for p in guard.path[1:]:
        if p != pts[-1]:
            pts.append(p)
    if guard.mode == "loop" and len(pts) > 1 and pts[-1] == pts[0]:
        pts.pop()
    return np.asarray(pts, dtype=float)


def guard_poses(guard: Guard, times: np.ndarray) -> np.ndarray:
    """Pose of a guard at each of ``times`` (world steps), walking its path at its speed.

    Returns
    -------
    np.ndarray
        float [len(times), 3]: x, y, heading (degrees): the direction of travel, or
        ``heading_deg`` for a guard with a single waypoint.
    """
    pts = _clean_path(guard)
    out = np.empty((len(times), 3))
    if len(pts) == 1:
        out[:, 0], out[:, 1] = pts[0]
        out[:, 2] = guard.heading_deg
        return out
    if guard.mode == "loop":
        pts = np.vstack([pts, pts[:1]])
    seg = np.diff(pts, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    total = cum[-1]
    seg_deg = np.degrees(np.arctan2(seg[:, 1], seg[:, 0]))
    dist = guard.speed * times.astype(float)
    if guard.mode == "loop":
        s = np.mod(dist, total)
        i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        heading = seg_deg[i]
    else:
        u = np.mod(dist, 2.0 * total)
        forward = u < total
        s = np.where(forward, u, 2.0 * total - u)
        i_fwd = np.searchsorted(cum, s, side="right") - 1
        i_back = np.searchsorted(cum, s, side="left") - 1
        i = np.clip(np.where(forward, i_fwd, i_back), 0, len(seg) - 1)
        heading = np.where(forward, seg_deg[i], seg_deg[i] + 180.0)
    frac = np.clip((s - cum[i]) / seg_len[i], 0.0, 1.0)
    out[:, 0] = pts[i, 0] + frac * seg[i, 0]
    out[:, 1] = pts[i, 1] + frac * seg[i, 1]
    out[:, 2] = np.mod(heading, 360.0)
    return out


def enemy_poses(level: Level, times: np.ndarray) -> np.ndarray:
    """Poses of every enemy at each of ``times``: cameras first, then guards, in file order.

    Returns
    -------
    np.ndarray
        float [len(times), n, 3]: x, y, heading (degrees) of each of the ``n`` enemies.
    """
    poses = [kind.poses(item, times) for kind, _, item in level_enemies(level)]
    if not poses:
        return np.zeros((len(times), 0, 3))
    return np.stack(poses, axis=1)


#: Longest period taken as a whole number of steps: above 2**53 every float is "whole", which says
#: nothing (a guard of speed 1e-300); such a period is no period, and steps wrap at the horizon.
MAX_PERIOD = 2**53


def _period_of(steps: float) -> int | None:
    """``steps`` as a whole number of steps, when it is one (up to float noise)."""
    if steps <= 0 or not math.isfinite(steps) or steps > MAX_PERIOD:
        return None
    r = round(steps)
    return int(r) if abs(steps - r) < 1e-6 * max(1.0, steps) else None


def common_period(level: Level) -> int | None:
    """Smallest number of steps after which every enemy repeats its pose, or None.

    None when some enemy's cycle is not a whole number of steps. Static enemies have period 1.
    """
    periods = [kind.period(item) for kind, _, item in level_enemies(level)]
    lcm = 1
    for p in periods:
        if p is None:
            return None
        lcm = math.lcm(lcm, p)
        if lcm > MAX_PERIOD:
            return None
    return lcm


def _camera_period(c: Camera) -> int | None:
    """A static camera repeats every step; a sweeping one after its sweep's period."""
    return 1 if c.sweep is None else _period_of(c.sweep.period)


def _guard_period(g: Guard) -> int | None:
    """Steps a guard takes to walk its path once around (a loop) or there and back (pingpong)."""
    pts = _clean_path(g)
    if len(pts) == 1:
        return 1
    closed = np.vstack([pts, pts[:1]]) if g.mode == "loop" else pts
    length = float(np.hypot(*np.diff(closed, axis=0).T).sum())
    cycle = length if g.mode == "loop" else 2.0 * length
    # exact when speed and length are simple fractions (0.5, 1.25, ...); a speed below
    # 1/20,000 has no such fraction (it would be 0)
    speed = Fraction(g.speed).limit_denominator(10_000)
    frac = Fraction(cycle).limit_denominator(10_000) / speed if speed else None
    return (
        frac.numerator
        if frac is not None and frac.denominator == 1 and abs(cycle / g.speed - float(frac)) < 1e-6
        else _period_of(cycle / g.speed)
    )


# -- the kinds ------------------------------------------------------------------------------------
Point = tuple[float, float]


@dataclass(frozen=True)
class EnemyKindSpec:
    """What the World knows about one kind of enemy: every function takes one schema item.

    The items are the level's list ``key`` (``level.cameras``): pydantic models of
    :mod:`stealthsim.level.schema` with a ``range_cells`` and a ``fov_deg`` (the view cone,
    common to every kind, :func:`~stealthsim.world.visibility.field_of_view`).
    """

    code: int
    """Its :class:`~stealthsim.constants.EnemyKind` code (``World.enemy_kind``)."""
    key: str
    """The level's list of this kind (``"cameras"``): the Level field and the file key."""
    poses: Callable[[Any, np.ndarray], np.ndarray]
    """``(item, times) -> float [len(times), 3]``: x, y, heading (degrees) at each step."""
    period: Callable[[Any], int | None]
    """Steps after which the item repeats its pose, or None when that is not a whole number."""
    places: Callable[[Any], list[tuple[tuple[Any, ...], Point, str]]]
    """Where it stands or walks, as (location within the item, point, word for the point)."""
    start: Callable[[Any], tuple[tuple[Any, ...], Point, float]]
    """Its place and heading (degrees) at t = 0, for finding an enemy copied twice."""
    sweep: Callable[[Any], tuple[float, float] | None]
    """The (from, to) headings it sweeps between, drawn as an arc; None when it does not."""
    route: Callable[[Any], tuple[np.ndarray, str]]
    """The waypoints it walks (float [k, 2], k = 0 when it stays) and their mode, drawn."""

    @property
    def name(self) -> str:
        """``"camera"``: the code's text form."""
        return ENEMY_KIND_NAMES[self.code]


def _camera_start(c: Camera) -> tuple[tuple[Any, ...], Point, float]:
    """A camera faces its static heading or its sweep's ``from``."""
    heading = c.heading_deg if c.sweep is None else c.sweep.from_deg
    return ("at",), c.at, float(heading)


def _guard_start(g: Guard) -> tuple[tuple[Any, ...], Point, float]:
    """A guard stands on its first waypoint facing the next different one (else its heading)."""
    x0, y0 = g.path[0]
    ahead = next((p for p in g.path[1:] if tuple(p) != tuple(g.path[0])), None)
    if ahead is None:
        heading = float(g.heading_deg or 0.0)
    else:
        heading = float(np.degrees(np.arctan2(ahead[1] - y0, ahead[0] - x0)))
    return ("path", 0), g.path[0], heading


KINDS: tuple[EnemyKindSpec, ...] = (
    EnemyKindSpec(
        code=CAMERA,
        key="cameras",
        poses=camera_poses,
        period=_camera_period,
        places=lambda c: [(("at",), c.at, "at")],
        start=_camera_start,
        sweep=lambda c: None if c.sweep is None else (c.sweep.from_deg, c.sweep.to_deg),
        route=lambda c: (np.zeros((0, 2)), ""),
    ),
    EnemyKindSpec(
        code=GUARD,
        key="guards",
        poses=guard_poses,
        period=_guard_period,
        places=lambda g: [(("path", j), p, "waypoint") for j, p in enumerate(g.path)],
        start=_guard_start,
        sweep=lambda g: None,
        route=lambda g: (np.asarray(g.path, dtype=float), str(g.mode)),
    ),
)
"""Every kind of enemy, in the World's order: a level's cameras come first, then its guards."""

_BY_CODE = {kind.code: kind for kind in KINDS}


def enemy_kind(code: int) -> EnemyKindSpec:
    """The kind with ``code`` (``World.enemy_kind[e]``); an unknown code is a ValueError."""
    try:
        return _BY_CODE[int(code)]
    except KeyError:
        known = ", ".join(f"{k.code} ({k.name})" for k in KINDS)
        raise ValueError(f"unknown enemy kind {int(code)}: the kinds are {known}") from None


def level_enemies(level: Level) -> list[tuple[EnemyKindSpec, int, Any]]:
    """Every enemy of ``level`` as ``(kind, index in the level's list, item)``, in World order."""
    return [(kind, i, item) for kind in KINDS for i, item in enumerate(getattr(level, kind.key))]
