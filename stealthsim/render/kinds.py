"""How each kind of enemy is drawn, looked up by its code: an unknown code is an error.

A kind's drawing is one :class:`KindDrawing` in :data:`KIND_DRAWINGS`: its colour and marker
(the map, the animation and the HTML viewer use them), how it is drawn on the map from the
World alone (a camera's cone or sweep arc, a guard's route and direction arrows) and its legend
entry. The map (:mod:`~stealthsim.render.map`), the animation and the viewer never ask "is this
a camera, else a guard": they ask :func:`kind_drawing`, which refuses a code it does not know
rather than drawing it as something else. The World side of a kind (poses, period, places) is
its :class:`~stealthsim.world.enemies.EnemyKindSpec`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from matplotlib import patches
from matplotlib.axes import Axes
from matplotlib.lines import Line2D

from stealthsim.constants import CAMERA, ENEMY_KIND_NAMES, GUARD
from stealthsim.render.style import _CONE_POINTS, COLORS
from stealthsim.world.world import World

#: ``draw(ax, world, e, pose, enemies_at, cones, markers)``: enemy ``e`` at ``pose`` (x, y,
#: heading) on the map; ``enemies_at`` is the step shown (None: the whole horizon).
Draw = Callable[[Axes, World, int, np.ndarray, "int | None", bool, bool], None]


@dataclass(frozen=True)
class KindDrawing:
    """How one kind of enemy looks: colour, marker, its map drawing and its legend entry."""

    code: int
    """Its :class:`~stealthsim.constants.EnemyKind` code."""
    color: str
    """Cone, marker and route colour."""
    marker: str
    """Matplotlib marker of its position (``"s"`` square, ``"o"`` circle; the viewer too)."""
    draw: Draw
    """Draws enemy ``e`` of this kind on the map (see :data:`Draw`)."""
    legend: Callable[[], Line2D]
    """Its legend entry (listed once when the map shows any enemy of the kind)."""

    @property
    def name(self) -> str:
        """``"camera"``: the code's text form."""
        return ENEMY_KIND_NAMES[self.code]


def _wedge_polygon(x: float, y: float, radius: float, heading: float, fov: float) -> np.ndarray:
    """Outline of a view cone as float [k, 2] x, y points (a full disc for fov >= 360)."""
    if fov >= 360.0:
        a = np.radians(np.linspace(0.0, 360.0, _CONE_POINTS * 2))
        return np.column_stack([x + radius * np.cos(a), y + radius * np.sin(a)])
    a = np.radians(np.linspace(heading - fov / 2.0, heading + fov / 2.0, _CONE_POINTS))
    arc = np.column_stack([x + radius * np.cos(a), y + radius * np.sin(a)])
    return np.vstack([[x, y], arc, [x, y]])


def _camera_sweep(world: World, e: int) -> tuple[float, float] | None:
    """(from, to) degrees of a sweeping camera, ``None`` for a static one."""
    if world.enemy_sweep is not None:
        lo, hi = (float(v) for v in world.enemy_sweep[e])
        return None if math.isnan(lo) else (lo, hi)
    # a world file without its sweeps: the span of headings the camera takes
    h = np.unwrap(np.radians(world.enemies[:, e, 2]))
    lo, hi = float(np.degrees(h.min())), float(np.degrees(h.max()))
    return None if hi - lo < 1e-6 else (lo, hi)


def _guard_route(world: World, e: int) -> tuple[np.ndarray, str]:
    """Waypoints (closed for loops) and mode of the guard that is enemy ``e``."""
    if world.enemy_route is not None and world.enemy_route_mode is not None:
        pts, mode = world.enemy_route[e], world.enemy_route_mode[e]
        if len(pts):
            if mode == "loop" and len(pts) > 2:
                pts = np.vstack([pts, pts[:1]])
            return pts, mode
    # a world file without its routes: the positions the guard takes
    return world.enemies[:, e, :2], "trace"


def _add_cone(ax: Axes, outline: np.ndarray, color: str, alpha: float, ls: str = "-") -> None:
    """A view cone (or swept area): translucent fill, outline in the enemy's colour."""
    ax.add_patch(
        patches.Polygon(
            outline, closed=True, fc=color, alpha=alpha, ec=color, ls=ls, lw=0.9, zorder=4
        )
    )


def _sweep_arc(ax: Axes, x: float, y: float, r: float, a0: float, a1: float, color: str) -> None:
    """The arc a sweeping camera's heading travels, with arrowheads at both turning points."""
    a = np.radians(np.linspace(a0, a1, 40))
    ax.plot(x + r * np.cos(a), y + r * np.sin(a), color=color, lw=1.0, zorder=6)
    for end, before in ((a[-1], a[-3]), (a[0], a[2])):
        ax.annotate(
            "",
            xy=(x + r * np.cos(end), y + r * np.sin(end)),
            xytext=(x + r * np.cos(before), y + r * np.sin(before)),
            arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.0, "mutation_scale": 9},
            zorder=6,
        )


def _route_arrows(ax: Axes, route: np.ndarray, mode: str, color: str) -> None:
    """Direction arrows at the middle of each route segment (both ways for pingpong)."""
    if mode == "trace":  # no waypoints: arrows every so many steps along the recorded positions
        idx = np.linspace(0, len(route) - 2, num=min(8, max(len(route) - 1, 0)), dtype=int)
        segs = [(route[i], route[i + 1]) for i in np.unique(idx)]
    else:
        segs = list(zip(route[:-1], route[1:], strict=True))
    style = "<|-|>" if mode == "pingpong" else "-|>"
    for p, q in segs:
        d = np.asarray(q, float) - np.asarray(p, float)
        length = float(np.hypot(*d))
        if length < 1e-9:
            continue
        mid = (np.asarray(p, float) + np.asarray(q, float)) / 2.0
        u = d / length * min(0.45, length / 3.0)
        ax.annotate(
            "",
            xy=mid + u,
            xytext=mid - u,
            arrowprops={"arrowstyle": style, "color": color, "lw": 1.1, "mutation_scale": 10},
            zorder=6,
        )


def _draw_camera(
    ax: Axes,
    world: World,
    e: int,
    pose: np.ndarray,
    enemies_at: int | None,
    cones: bool,
    markers: bool,
) -> None:
    """A camera: its sweep (area and arc) over the horizon, or its cone at the step; a square."""
    x, y, h = (float(v) for v in pose)
    rng, fov = float(world.enemy_range[e]), float(world.enemy_fov[e])
    color = COLORS["camera"]
    sweep = _camera_sweep(world, e)
    if sweep is not None and enemies_at is None:
        lo, hi = min(sweep), max(sweep)
        span = min(hi - lo + fov, 360.0)
        _add_cone(ax, _wedge_polygon(x, y, rng, (lo + hi) / 2.0, span), color, 0.08, "--")
        _sweep_arc(ax, x, y, 0.65 * rng, sweep[0], sweep[1], color)
    elif cones:
        _add_cone(ax, _wedge_polygon(x, y, rng, h, fov), color, 0.10)
    if markers:
        ax.plot([x], [y], marker="s", ms=7, color=color, mec="white", mew=0.8, ls="", zorder=10)


def _draw_guard(
    ax: Axes,
    world: World,
    e: int,
    pose: np.ndarray,
    enemies_at: int | None,
    cones: bool,
    markers: bool,
) -> None:
    """A guard: its route with direction arrows, its cone at the step; a dot."""
    x, y, h = (float(v) for v in pose)
    rng, fov = float(world.enemy_range[e]), float(world.enemy_fov[e])
    color = COLORS["guard"]
    route, mode = _guard_route(world, e)
    ax.plot(route[:, 0], route[:, 1], color=color, lw=1.0, ls=(0, (4, 3)), alpha=0.75, zorder=5)
    _route_arrows(ax, route, mode, color)
    if cones and enemies_at is not None:
        _add_cone(ax, _wedge_polygon(x, y, rng, h, fov), color, 0.10)
    if markers:
        ax.plot([x], [y], marker="o", ms=7, color=color, mec="white", mew=0.8, ls="", zorder=10)


KIND_DRAWINGS: tuple[KindDrawing, ...] = (
    KindDrawing(
        code=CAMERA,
        color=COLORS["camera"],
        marker="s",
        draw=_draw_camera,
        legend=lambda: Line2D(
            [], [], marker="s", ms=7, color=COLORS["camera"], ls="", label="camera (cone / sweep)"
        ),
    ),
    KindDrawing(
        code=GUARD,
        color=COLORS["guard"],
        marker="o",
        draw=_draw_guard,
        legend=lambda: Line2D(
            [],
            [],
            marker="o",
            ms=7,
            color=COLORS["guard"],
            ls=(0, (4, 3)),
            lw=1.0,
            label="guard (route, direction)",
        ),
    ),
)
"""The drawing of every kind, in code order (the order of their legend entries)."""

_BY_CODE = {d.code: d for d in KIND_DRAWINGS}


def kind_drawing(code: int) -> KindDrawing:
    """The drawing of the enemy kind ``code``; a kind with no drawing is a ValueError."""
    try:
        return _BY_CODE[int(code)]
    except KeyError:
        known = ", ".join(f"{d.code} ({d.name})" for d in KIND_DRAWINGS)
        raise ValueError(f"enemy kind {int(code)} has no drawing: the kinds are {known}") from None
