"""Pictures of levels, paths and risk: stills, heatmaps and animations (the only matplotlib module).

Every function builds its own :class:`~matplotlib.figure.Figure` on an Agg canvas and returns it
(or writes a file); nothing here touches pyplot's global figure list or calls ``show()``, so
rendering is headless whatever backend the process uses, and figures are freed like any object.
When nothing else chose a backend, importing this module selects Agg before pyplot can be imported,
so other code in a headless run stays headless too.

The charts of the other commands are drawn here too, from plain numbers: the learning curve of
``stealthsim train`` (:func:`render_learning_curve`) and the plots of ``stealthsim sweep``
(:func:`render_sweep_lines`, :func:`render_sweep_heatmap`).

Conventions: y points up and cells are square (``aspect="equal"``, extent ``0..W`` x ``0..H`` in
world units, so a cell ``(x, y)`` covers ``[x, x+1] x [y, y+1]``); time is shown with one colour
map (``viridis``) and methods with their own colour and line style; files are written atomically
(:func:`stealthsim.io.atomic_path`).

Animations draw the static level once and, per frame, restore that background and redraw only the
moving parts: the seen cells are tinted straight into the canvas buffer through a precomputed
pixel-to-cell map, view cones are updated with ``set_verts``, agents and trails with ``set_data``
and the time counter with ``set_text``; frames go to matplotlib's
:class:`~matplotlib.animation.PillowWriter` (GIF: one fixed palette, streamed to disk) or
:class:`~matplotlib.animation.FFMpegWriter` (MP4, when ``ffmpeg`` is on the PATH).
"""

from __future__ import annotations

import math
import os
import shutil
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib import patches
from matplotlib.animation import FFMpegWriter, PillowWriter
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.colors import ListedColormap, Normalize, to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from stealthsim.constants import Action
from stealthsim.errors import StealthsimError
from stealthsim.io import atomic_path
from stealthsim.metrics import (
    HIDE_MIN_STEPS,
    StepSeries,
    end_counts,
    step_series,
    still_runs,
    time_index,
    visit_counts,
)
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import CAMERA, GUARD, World

# None of the imports above loads pyplot. Choose Agg before anything can, unless a backend was
# asked for (MPLBACKEND, as Jupyter sets it) or pyplot is already in use.
if "matplotlib.pyplot" not in sys.modules and not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")

#: Still-picture file formats.
FORMATS: tuple[str, ...] = ("png", "svg", "pdf")
#: Animation file formats (MP4 needs ffmpeg).
ANIMATION_FORMATS: tuple[str, ...] = ("gif", "mp4")

COLORS: dict[str, str] = {
    "floor": "#f6f5f0",
    "wall": "#3a3a3a",
    "wall_edge": "#111111",
    "seen": "#ffae00",
    "goal": "#2ca02c",
    "start": "#1f5fbf",
    "camera": "#6a3d9a",
    "guard": "#c0262d",
    "caught": "#d62728",
    "grid": "#cbc8bb",
}
#: Colour and line style of each method; other methods cycle through :data:`_EXTRA_COLORS`.
METHOD_STYLE: dict[str, tuple[str, str]] = {
    "optimal": ("#111111", "-"),
    "qcon": ("#1f77b4", "-"),
    "rrt": ("#ff7f0e", "--"),
}
_EXTRA_COLORS = ("#17becf", "#e377c2", "#8c564b", "#bcbd22", "#7f7f7f")
TIME_CMAP = "viridis"
SEEN_CMAP = "YlOrRd"
VISITS_CMAP = "Blues"
SWEEP_CMAP = "viridis"
_HEADING_MARKER = (">", "^", "<", "v")
_CONE_POINTS = 24


def method_style(method: str) -> tuple[str, str]:
    """Colour and line style used for a method's paths."""
    if method in METHOD_STYLE:
        return METHOD_STYLE[method]
    i = sum(map(ord, method)) % len(_EXTRA_COLORS)
    return _EXTRA_COLORS[i], "-."


# -- figure scaffolding ----------------------------------------------------------------------------
def _figure(world: World, figsize: tuple[float, float] | None, dpi: float, side: float) -> Figure:
    """A constrained-layout figure on an Agg canvas, sized for the map plus ``side`` inches."""
    if figsize is None:
        long_side = 6.0
        scale = long_side / max(world.width, world.height)
        figsize = (
            max(world.width * scale, 2.5) + side,
            max(world.height * scale, 2.5) + 1.2,
        )
    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _map_axes(fig: Figure, world: World, ticks: bool = True) -> Axes:
    ax = fig.add_subplot()
    ax.set_xlim(0, world.width)
    ax.set_ylim(0, world.height)
    ax.set_aspect("equal")
    ax.set_facecolor(COLORS["floor"])
    if ticks:
        ax.set_xlabel("x (cells)")
        ax.set_ylabel("y (cells)")
        ax.tick_params(labelsize=7)
    else:
        ax.set_xticks([])
        ax.set_yticks([])
    if max(world.width, world.height) <= 40:  # cell lines help on small maps only
        ax.set_xticks(np.arange(0, world.width + 1), minor=True)
        ax.set_yticks(np.arange(0, world.height + 1), minor=True)
        ax.grid(which="minor", color=COLORS["grid"], linewidth=0.5)
        ax.tick_params(which="minor", length=0)
    return ax


def _extent(world: World) -> tuple[float, float, float, float]:
    return (0.0, float(world.width), 0.0, float(world.height))


def _mask_image(
    ax: Axes, world: World, mask: np.ndarray, color: str, alpha: float, zorder: float, **kw: Any
) -> Any:
    """Draw the True cells of a [H, W] mask in one colour (transparent elsewhere)."""
    cmap = ListedColormap([(0, 0, 0, 0), to_rgba(color, alpha)])
    return ax.imshow(
        mask.astype(np.uint8),
        cmap=cmap,
        vmin=0,
        vmax=1,
        origin="lower",
        extent=_extent(world),
        interpolation="nearest",
        zorder=zorder,
        **kw,
    )


def _nice_length(span: float) -> int:
    """A round scale-bar length near a fifth of ``span`` cells (1, 2, 5, 10, 20, 50, ...)."""
    target = max(span / 5.0, 1.0)
    base = 10 ** math.floor(math.log10(target))
    for m in (1, 2, 5, 10):
        if m * base >= target * 0.7:
            return int(m * base)
    return int(10 * base)


def _scale_bar(ax: Axes, world: World) -> None:
    n = _nice_length(world.width)
    bar = AnchoredSizeBar(
        ax.transData,
        n,
        f"{n} cell" + ("s" if n != 1 else ""),
        loc="lower right",
        pad=0.3,
        borderpad=0.4,
        sep=3,
        frameon=True,
        size_vertical=max(world.height / 120.0, 0.08),
        fontproperties={"size": 7},
    )
    bar.patch.set_alpha(0.8)
    bar.set_zorder(20)
    bar.set_gid("scale-bar")
    ax.add_artist(bar)


def _wedge_polygon(x: float, y: float, radius: float, heading: float, fov: float) -> np.ndarray:
    """float [k, 2]: outline of a view cone (a full disc for fov >= 360)."""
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


def _wall_edges(walls: np.ndarray) -> np.ndarray:
    """float [k, 2, 2]: the unit edges between wall and free cells (outside the map is free)."""
    padded = np.pad(walls, 1)
    # horizontal edges at y between rows y-1 and y, vertical ones at x between columns x-1 and x
    hy, hx = np.nonzero(padded[1:, 1:-1] != padded[:-1, 1:-1])
    vy, vx = np.nonzero(padded[1:-1, 1:] != padded[1:-1, :-1])
    horizontal = np.stack([np.column_stack([hx, hy]), np.column_stack([hx + 1, hy])], axis=1)
    vertical = np.stack([np.column_stack([vx, vy]), np.column_stack([vx, vy + 1])], axis=1)
    return np.concatenate([horizontal, vertical]).astype(float)


def _draw_wall_outlines(ax: Axes, world: World) -> None:
    """The wall shapes' outlines, or the wall cells' edges when the shapes are unknown."""
    style = {"color": COLORS["wall_edge"], "lw": 0.6, "alpha": 0.6, "zorder": 3.5}
    if world.wall_outlines is None:
        if world.walls.any():
            ax.add_collection(LineCollection(_wall_edges(world.walls), **style, gid="wall-edges"))
        return
    for ring in world.wall_outlines:
        ax.plot(ring[:, 0], ring[:, 1], **style, clip_on=True)


def _draw_level(
    ax: Axes,
    world: World,
    *,
    t: int | None,
    seen: str,
    cones: bool = True,
    enemies_at: int | None = None,
    markers: bool = True,
) -> list[Any]:
    """Walls, seen cells, goal, start, cameras and guards; returns legend handles."""
    handles: list[Any] = []
    if seen == "heat" and world.horizon > 0:
        share = world.seen_count / world.horizon
        img = ax.imshow(
            np.ma.masked_less_equal(share, 0.0),
            cmap=SEEN_CMAP,
            vmin=0.0,
            vmax=1.0,
            origin="lower",
            extent=_extent(world),
            interpolation="nearest",
            alpha=0.85,
            zorder=1,
        )
        cb = ax.get_figure().colorbar(img, ax=ax, shrink=0.7, pad=0.02)
        cb.set_label("share of steps seen", fontsize=8)
        cb.ax.tick_params(labelsize=7)
        cb.ax.set_gid("colorbar-seen")
        handles.append(patches.Patch(color=to_rgba("#f03b20", 0.8), label="seen (heat: how often)"))
    elif seen == "step" and t is not None:
        _mask_image(ax, world, world.fov[int(time_index(world, t))], COLORS["seen"], 0.55, 1)
        handles.append(patches.Patch(color=to_rgba(COLORS["seen"], 0.55), label=f"seen at t={t}"))

    _mask_image(ax, world, world.goal, COLORS["goal"], 0.35, 2)
    _mask_image(ax, world, world.walls, COLORS["wall"], 1.0, 3)
    handles.append(patches.Patch(color=COLORS["wall"], label="wall"))
    _draw_wall_outlines(ax, world)
    gx, gy = (float(v) for v in world.goal_xy)
    ax.plot(
        [gx], [gy], marker="*", ms=13, color=COLORS["goal"], mec="black", mew=0.6, ls="", zorder=9
    )
    if world.goal_radius > 0:
        ax.add_patch(
            patches.Circle(
                (gx, gy),
                world.goal_radius,
                fill=False,
                ec=COLORS["goal"],
                lw=1.0,
                ls=":",
                zorder=9,
            )
        )
    handles.append(
        Line2D(
            [], [], marker="*", ms=11, color=COLORS["goal"], mec="black", ls="", label="goal area"
        )
    )
    sx, sy, sh = (int(v) for v in world.start)
    ax.plot(
        [sx + 0.5],
        [sy + 0.5],
        marker=_HEADING_MARKER[sh % 4],
        ms=10,
        color=COLORS["start"],
        mec="white",
        mew=0.8,
        ls="",
        zorder=9,
    )
    handles.append(
        Line2D(
            [],
            [],
            marker=_HEADING_MARKER[sh % 4],
            ms=9,
            color=COLORS["start"],
            ls="",
            label="start",
        )
    )

    has_camera = has_guard = False
    step = 0 if enemies_at is None else int(time_index(world, enemies_at))
    for e in range(world.n_enemies):
        x, y, h = (float(v) for v in world.enemies[step, e])
        rng, fov = float(world.enemy_range[e]), float(world.enemy_fov[e])
        if world.enemy_kind[e] == CAMERA:
            has_camera = True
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
                ax.plot(
                    [x], [y], marker="s", ms=7, color=color, mec="white", mew=0.8, ls="", zorder=10
                )
        else:
            has_guard = True
            color = COLORS["guard"]
            route, mode = _guard_route(world, e)
            ax.plot(
                route[:, 0], route[:, 1], color=color, lw=1.0, ls=(0, (4, 3)), alpha=0.75, zorder=5
            )
            _route_arrows(ax, route, mode, color)
            if cones and enemies_at is not None:
                _add_cone(ax, _wedge_polygon(x, y, rng, h, fov), color, 0.10)
            if markers:
                ax.plot(
                    [x], [y], marker="o", ms=7, color=color, mec="white", mew=0.8, ls="", zorder=10
                )
    if has_camera:
        handles.append(
            Line2D(
                [],
                [],
                marker="s",
                ms=7,
                color=COLORS["camera"],
                ls="",
                label="camera (cone / sweep)",
            )
        )
    if has_guard:
        handles.append(
            Line2D(
                [],
                [],
                marker="o",
                ms=7,
                color=COLORS["guard"],
                ls=(0, (4, 3)),
                lw=1.0,
                label="guard (route, direction)",
            )
        )
    return handles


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


# -- trajectories ----------------------------------------------------------------------------------
def _end_marker(reason: str) -> tuple[str, str, float]:
    """Marker, colour and size of where a run ended."""
    return {
        "goal": ("*", COLORS["goal"], 12.0),
        "caught": ("X", COLORS["caught"], 10.0),
        "collision": ("x", "black", 9.0),
        "timeout": ("s", "#7f7f7f", 7.0),
    }.get(reason, ("o", "#7f7f7f", 6.0))


def _draw_trajectory(
    ax: Axes,
    traj: Trajectory,
    series: StepSeries,
    index: int,
    norm: Normalize,
    labels: bool,
    world: World,
) -> None:
    """One time-coloured path with its still markers and labelled moments."""
    color, ls = method_style(traj.method)
    xy = series.xy
    t = series.t
    label = traj.method + (f" #{index}" if index else "")
    if len(xy) > 1:
        ax.plot(
            xy[:, 0], xy[:, 1], color=color, lw=5.0, alpha=0.28, solid_capstyle="round", zorder=11
        )
        segs = np.stack([xy[:-1], xy[1:]], axis=1)
        lc = LineCollection(
            segs,
            cmap=TIME_CMAP,
            norm=norm,
            linewidths=2.2,
            linestyles=ls,
            capstyle="round",
            zorder=12,
        )
        lc.set_array(t[:-1].astype(float))
        lc.set_gid(f"trajectory-{index}")
        lc.set_label(label)
        ax.add_collection(lc)

    cmap = matplotlib.colormaps[TIME_CMAP]
    for a, b in _waits(traj, series):
        steps = b - a
        x, y = xy[a]
        ax.plot(
            [x],
            [y],
            marker="o",
            ms=4.0 + 2.2 * math.sqrt(steps),
            mfc=cmap(norm(t[a])),
            mec="black",
            mew=0.7,
            ls="",
            zorder=13,
            gid="still",
        )
        if labels and steps >= HIDE_MIN_STEPS:
            _label(ax, x, y, f"waits {steps} (t={t[a]}-{t[b]})")
    marker, mcolor, ms = _end_marker(traj.reason)
    ex, ey = xy[-1]
    ax.plot([ex], [ey], marker=marker, ms=ms, color=mcolor, mec="black", mew=0.6, ls="", zorder=14)
    if labels:
        _label(ax, ex, ey, f"{traj.reason} t={int(t[-1])}")
        finite = np.isfinite(series.enemy_distance)
        if finite.any() and world.n_enemies:
            i = int(np.argmin(np.where(finite, series.enemy_distance, np.inf)))
            if 0 < i < len(xy) - 1:
                cx, cy = xy[i]
                ax.plot(
                    [cx],
                    [cy],
                    marker="D",
                    ms=5,
                    color="white",
                    mec=COLORS["caught"],
                    mew=1.2,
                    ls="",
                    zorder=14,
                )
                _label(
                    ax, cx, cy, f"closest {series.enemy_distance[i]:.1f} (t={int(t[i])})", dy=-12
                )


def _waits(traj: Trajectory, series: StepSeries) -> list[tuple[int, int]]:
    """Still runs worth a marker: for grid methods those with a STAY in them (a turn on the spot
    also keeps the player in place, but marking every corner would bury the waits)."""
    runs = still_runs(series.still, 1)
    if traj.actions is None or len(traj.actions) != len(traj.points) - 1:
        return runs
    acts = np.asarray(traj.actions, dtype=np.int64)
    stay_t = np.asarray(traj.points, dtype=float)[:-1, 0][acts == int(Action.STAY)]
    t = series.t
    return [(a, b) for a, b in runs if np.any((stay_t >= t[a] - 1e-6) & (stay_t < t[b] - 1e-6))]


def _label(ax: Axes, x: float, y: float, text: str, dy: float = 9) -> None:
    ax.annotate(
        text,
        (x, y),
        xytext=(7, dy),
        textcoords="offset points",
        fontsize=7,
        zorder=16,
        bbox={
            "boxstyle": "round,pad=0.2",
            "fc": "white",
            "ec": "#999999",
            "lw": 0.5,
            "alpha": 0.85,
        },
    )


def _time_norm(series: list[StepSeries]) -> Normalize:
    lo = min((int(s.t[0]) for s in series), default=0)
    hi = max((int(s.t[-1]) for s in series), default=1)
    return Normalize(vmin=lo, vmax=max(hi, lo + 1))


def _overlay(
    ax: Axes, world: World, trajectories: Sequence[Trajectory], labels: bool | None
) -> list[Any]:
    """Draw trajectories with a shared time colour bar; returns legend handles."""
    if not trajectories:
        return []
    series = [step_series(tr, world, risk=False) for tr in trajectories]
    norm = _time_norm(series)
    show = labels if labels is not None else len(trajectories) <= 3
    counts: dict[str, int] = {}
    for tr, s in zip(trajectories, series, strict=True):
        k = counts.get(tr.method, 0)
        counts[tr.method] = k + 1
        _draw_trajectory(ax, tr, s, k, norm, show, world)
    handles: list[Any] = []
    for method, n in counts.items():  # one legend entry per method
        color, ls = method_style(method)
        label = method + (f" ({n} runs)" if n > 1 else "")
        handles.append(Line2D([], [], color=color, lw=2.2, ls=ls, label=label))
    cb = ax.get_figure().colorbar(
        ScalarMappable(norm=norm, cmap=TIME_CMAP),
        ax=ax,
        location="bottom",
        shrink=0.6,
        pad=0.02,
        aspect=40,
    )
    cb.set_label("time step (path colour)", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    cb.ax.set_gid("colorbar-time")
    handles.append(
        Line2D(
            [],
            [],
            marker="o",
            ms=7,
            mfc="white",
            mec="black",
            ls="",
            label="stood still (size: how long)",
        )
    )
    reasons = {tr.reason for tr in trajectories}
    for reason in ("goal", "caught", "collision", "timeout"):
        if reason in reasons:
            m, c, ms = _end_marker(reason)
            handles.append(
                Line2D(
                    [],
                    [],
                    marker=m,
                    ms=ms * 0.8,
                    color=c,
                    mec="black",
                    ls="",
                    label=f"ended: {reason}",
                )
            )
    return handles


def _finish(
    fig: Figure, ax: Axes, world: World, handles: list[Any], title: str | None, legend: bool
) -> None:
    ax.set_title(title if title is not None else world.name, fontsize=10)
    _scale_bar(ax, world)
    if legend and handles:
        fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)


# -- public figures --------------------------------------------------------------------------------
def render_level(
    world: World,
    t: int | None = None,
    trajectories: Sequence[Trajectory] = (),
    *,
    seen: str | None = None,
    labels: bool | None = None,
    title: str | None = None,
    legend: bool = True,
    figsize: tuple[float, float] | None = None,
    dpi: float = 100,
) -> Figure:
    """The level at step ``t`` (or over its horizon), optionally with trajectories on top.

    Parameters
    ----------
    world
        The compiled level.
    t
        Draw the cells seen at this step and the enemies' positions and cones then; ``None`` draws
        how often each cell is seen over the horizon (a heat layer), camera sweep arcs, and guard
        routes with direction arrows.
    trajectories
        Paths to overlay: coloured by time (one shared colour bar), styled by method, with markers
        where the player stood still and labels for moments of interest (end, waits, closest
        approach to an enemy).
    seen
        ``"heat"``, ``"step"`` or ``"none"``; default ``"heat"`` without ``t``, ``"step"`` with it.
    labels
        Label moments of interest; default: when at most three trajectories are drawn.
    title, legend, figsize, dpi
        Figure options (the title defaults to the level name, and the step when ``t`` is given).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if t is not None and t < 0:
        raise StealthsimError(f"the step must be >= 0, got {t}")
    seen = seen or ("heat" if t is None else "step")
    if seen not in ("heat", "step", "none"):
        raise StealthsimError(f"unknown seen layer {seen!r} (heat, step or none)")
    fig = _figure(world, figsize, dpi, side=2.4)
    ax = _map_axes(fig, world)
    handles = _draw_level(ax, world, t=t, seen=seen, enemies_at=t)
    handles += _overlay(ax, world, trajectories, labels)
    if title is None:
        title = world.name + (f" at t = {t}" if t is not None else f" (T = {world.horizon})")
    _finish(fig, ax, world, handles, title, legend)
    return fig


def render_heatmap(
    world: World,
    trajectories: Sequence[Trajectory],
    *,
    overlay: Sequence[Trajectory] = (),
    title: str | None = None,
    legend: bool = True,
    figsize: tuple[float, float] | None = None,
    dpi: float = 100,
) -> Figure:
    """Where many runs went (share of runs through each cell) and where they were caught.

    Parameters
    ----------
    world
        The compiled level.
    trajectories
        The runs (e.g. every training episode, or many RRT seeds).
    overlay
        Trajectories to draw on top, as in :func:`render_level`.
    title, legend, figsize, dpi
        Figure options.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _figure(world, figsize, dpi, side=2.4)
    ax = _map_axes(fig, world)
    n = len(trajectories)
    visits = visit_counts(world, trajectories)
    share = visits / max(n, 1)
    img = ax.imshow(
        np.ma.masked_less_equal(share, 0.0),
        cmap=VISITS_CMAP,
        vmin=0.0,
        vmax=1.0,
        origin="lower",
        extent=_extent(world),
        interpolation="nearest",
        zorder=1,
    )
    img.set_gid("visits")
    cb = fig.colorbar(img, ax=ax, shrink=0.7, pad=0.02)
    cb.set_label("share of runs through the cell", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    cb.ax.set_gid("colorbar-visits")
    handles = _draw_level(ax, world, t=None, seen="none")
    successes = sum(bool(tr.success) for tr in trajectories)
    for reason, marker, color in (("caught", "X", COLORS["caught"]), ("collision", "x", "black")):
        ends = end_counts(world, trajectories, reason)
        ys, xs = np.nonzero(ends)
        if len(xs) == 0:
            continue
        sizes = 25.0 + 90.0 * ends[ys, xs] / ends.max()
        ax.scatter(
            xs + 0.5,
            ys + 0.5,
            s=sizes,
            marker=marker,
            c=color,
            linewidths=1.2,
            edgecolors="white" if marker == "X" else None,
            zorder=15,
            gid=f"ends-{reason}",
        )
        handles.append(
            Line2D(
                [],
                [],
                marker=marker,
                ms=8,
                color=color,
                ls="",
                label=f"{reason} ({int(ends.sum())} runs)",
            )
        )
    handles += _overlay(ax, world, overlay, labels=None)
    if title is None:
        rate = f", {100.0 * successes / n:.0f}% reached the goal" if n else ""
        title = f"{world.name}: {n} runs{rate}"
    _finish(fig, ax, world, handles, title, legend)
    return fig


# -- charts: training and parameter sweeps ---------------------------------------------------------
def _chart(figsize: tuple[float, float], dpi: float) -> Figure:
    """A constrained-layout figure on an Agg canvas, for charts that are not maps."""
    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def render_learning_curve(
    history: Sequence[Mapping[str, Any]],
    *,
    title: str = "QCON training",
    figsize: tuple[float, float] = (8.0, 4.5),
    dpi: float = 100,
) -> Figure:
    """Success rate (per epoch and a 20-epoch mean) and failures per episode, over the epochs.

    Parameters
    ----------
    history
        Training rows (as in ``training.csv``), each with ``epoch``, ``reached`` and
        ``collisions``; the rows of one epoch (one per level) are averaged.
    title, figsize, dpi
        Figure options.

    Returns
    -------
    matplotlib.figure.Figure
    """
    epochs = sorted({int(r["epoch"]) for r in history})
    reached = np.array(
        [np.mean([r["reached"] for r in history if r["epoch"] == e]) for e in epochs]
    )
    fails = np.array(
        [np.mean([r["collisions"] for r in history if r["epoch"] == e]) for e in epochs]
    )
    fig = _chart(figsize, dpi)
    ax = fig.add_subplot()
    if epochs:
        k = min(20, len(epochs))
        smooth = np.convolve(reached, np.ones(k) / k, mode="valid")
        ax.plot(epochs, reached, color="tab:blue", alpha=0.25, lw=0.8, label="reached (epoch)")
        ax.plot(epochs[k - 1 :], smooth, color="tab:blue", lw=2, label=f"reached ({k}-epoch mean)")
    ax.set_xlabel("epoch")
    # training episodes go on after a sighting (failure spots): this is not the greedy success
    ax.set_ylabel("episodes that reached the goal (failures forgiven)")
    ax.set_ylim(-0.02, 1.02)
    ax2 = ax.twinx()
    ax2.plot(epochs, fails, color="tab:red", alpha=0.6, lw=0.8, label="failures per episode")
    ax2.set_ylabel("failures per episode (collisions + sightings)")
    lines, labels = ax.get_legend_handles_labels()
    lines2, labels2 = ax2.get_legend_handles_labels()
    ax.legend(lines + lines2, labels + labels2, loc="center right", fontsize=8)
    ax.set_title(title)
    return fig


def render_sweep_lines(
    xs: Sequence[float],
    lines: Mapping[str, Sequence[float]],
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
    xticklabels: Sequence[str] | None = None,
    ylim: tuple[float, float] | None = None,
    figsize: tuple[float, float] = (6.4, 4.2),
    dpi: float = 100,
) -> Figure:
    """One metric against one swept parameter: a line per method, in the method's style.

    Parameters
    ----------
    xs
        Positions of the parameter's values on the x axis.
    lines
        Method -> the metric at each of ``xs`` (NaN where not measured: a gap in the line).
    xlabel, ylabel, title
        Axis labels and title.
    xticklabels
        Tick labels at ``xs`` (for values that are words); default: the numbers.
    ylim
        Y range; default: from the data.
    figsize, dpi
        Figure options.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = _chart(figsize, dpi)
    ax = fig.add_subplot()
    for method, ys in lines.items():
        color, ls = method_style(method)
        ax.plot(xs, ys, marker="o", color=color, linestyle=ls, label=method)
    if xticklabels is not None:
        ax.set_xticks(xs, xticklabels)
    if ylim is not None:
        ax.set_ylim(*ylim)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(title="method")
    return fig


def render_sweep_heatmap(
    panels: Mapping[str, np.ndarray],
    x_ticks: Sequence[str],
    y_ticks: Sequence[str],
    *,
    xlabel: str,
    ylabel: str,
    colorbar_label: str = "",
    title: str = "",
    vmin: float | None = None,
    vmax: float | None = None,
    dpi: float = 100,
) -> Figure:
    """One metric over a grid of two swept parameters: a panel per method, grey where not measured.

    Parameters
    ----------
    panels
        Method -> float ``[len(y_ticks), len(x_ticks)]`` (NaN: not measured).
    x_ticks, y_ticks
        The parameters' values, as shown on the axes.
    xlabel, ylabel, colorbar_label, title
        Labels (the title is the figure's, above the panels).
    vmin, vmax
        Colour range; default: each panel's own.
    dpi
        Resolution.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if not panels:
        raise StealthsimError("a sweep heatmap needs at least one panel")
    cmap = matplotlib.colormaps[SWEEP_CMAP].with_extremes(bad="#dddddd")  # grey: not measured
    fig = _chart((4.6 * len(panels), 4.0), dpi)
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (method, grid) in zip(axes, panels.items(), strict=True):
        image = ax.imshow(
            np.asarray(grid, dtype=float),
            origin="lower",
            aspect="auto",
            cmap=cmap,
            vmin=vmin,
            vmax=vmax,
        )
        ax.set_xticks(range(len(x_ticks)), list(x_ticks))
        ax.set_yticks(range(len(y_ticks)), list(y_ticks))
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(method)
        fig.colorbar(image, ax=ax, label=colorbar_label)
    fig.suptitle(title, fontsize=10)
    return fig


def _write(fig: Figure, target: Any, fmt: str, dpi: float | None) -> None:
    """``savefig`` without dates, versions or random ids: the same picture gives the same bytes."""
    metadata = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    with matplotlib.rc_context({"svg.hashsalt": "stealthsim"}):
        # "tight": the saved canvas grows to hold every artist, so a long title or the legend
        # beside a tall, narrow map is never cut off at the figure's edge
        fig.savefig(
            target,
            format=fmt,
            dpi=dpi if dpi is not None else "figure",
            metadata=metadata[fmt],
            bbox_inches="tight",
            pad_inches=0.08,
        )


def _format(fmt: str | None, target: Path | None = None) -> str:
    name = (fmt or (target.suffix.lstrip(".") if target is not None else "") or "png").lower()
    if name not in FORMATS:
        where = f"{target}: " if target is not None else ""
        raise StealthsimError(f"{where}unknown picture format {name!r} (png, svg or pdf)")
    return name


def figure_bytes(fig: Figure, format: str = "png", dpi: float | None = None) -> bytes:  # noqa: A002
    """The figure encoded as PNG, SVG or PDF, in memory (for embedding in reports)."""
    import io

    buf = io.BytesIO()
    _write(fig, buf, _format(format), dpi)
    return buf.getvalue()


def figure_rgb(fig: Figure) -> np.ndarray:
    """The figure rasterised as an RGB array ``uint8 [height, width, 3]`` (Gymnasium frames)."""
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def save_figure(
    fig: Figure,
    path: str | os.PathLike[str],
    format: str | None = None,  # noqa: A002 - matplotlib's own name for it
    dpi: float | None = None,
) -> Path:
    """Write a figure atomically as PNG, SVG or PDF (format from ``format`` or the suffix).

    Parameters
    ----------
    fig
        A figure from this module (or any matplotlib figure).
    path
        Target file.
    format
        ``png``, ``svg`` or ``pdf``; default: the file's suffix.
    dpi
        Resolution for PNG (and the raster parts of the others); default: the figure's.

    Returns
    -------
    Path
        ``path``.
    """
    target = Path(path)
    fmt = _format(format, target)
    with atomic_path(target, suffix=f".{fmt}") as tmp:
        _write(fig, tmp, fmt, dpi)
    return target


# -- animation -------------------------------------------------------------------------------------
@dataclass
class AnimationResult:
    """What :func:`animate` wrote."""

    path: Path
    frames: int
    writer: str
    seconds: float
    size: tuple[int, int]


class _Blitter:
    """A figure whose static part is drawn once; :meth:`frame` draws the moving part of step t."""

    def __init__(
        self,
        world: World,
        trajectories: Sequence[Trajectory],
        dpi: float,
        trail: int,
        t0: int,
        t1: int,
    ) -> None:
        self.world = world
        self.trajectories = list(trajectories)
        self.t0, self.t1 = t0, t1
        self.trail = trail
        long_side = 6.0
        scale = long_side / max(world.width, world.height)
        w_in = max(world.width * scale, 3.0) + 2.6
        h_in = max(world.height * scale, 3.0) + 0.9
        # even pixel sizes (H.264 needs them), and a size that dpi times inches reproduces exactly
        self.px = (int(round(w_in * dpi / 2)) * 2, int(round(h_in * dpi / 2)) * 2)
        fig = Figure(figsize=(self.px[0] / dpi, self.px[1] / dpi), dpi=dpi, layout="constrained")
        self.canvas = FigureCanvasAgg(fig)
        self.fig = fig
        ax = _map_axes(fig, world, ticks=True)
        self.ax = ax
        handles = _draw_level(ax, world, t=None, seen="none", cones=False, markers=False)
        handles.insert(0, patches.Patch(color=to_rgba(COLORS["seen"], 0.55), label="seen now"))
        kinds = world.enemy_kind
        face = [to_rgba(COLORS["camera"] if k == CAMERA else COLORS["guard"], 0.12) for k in kinds]
        edge = [COLORS["camera"] if k == CAMERA else COLORS["guard"] for k in kinds]
        self.cones = PolyCollection(
            [], facecolors=face, edgecolors=edge, linewidths=0.8, zorder=4, animated=True
        )
        ax.add_collection(self.cones)
        self.cams = Line2D(
            [],
            [],
            marker="s",
            ms=6,
            color=COLORS["camera"],
            mec="white",
            ls="",
            zorder=10,
            animated=True,
        )
        self.guards = Line2D(
            [],
            [],
            marker="o",
            ms=6,
            color=COLORS["guard"],
            mec="white",
            ls="",
            zorder=10,
            animated=True,
        )
        ax.add_line(self.cams)
        ax.add_line(self.guards)
        self.series = [step_series(tr, world, risk=False) for tr in self.trajectories]
        self.trails: list[Line2D] = []
        self.heads: list[Line2D] = []
        counts: dict[str, int] = {}
        for tr in self.trajectories:
            color, ls = method_style(tr.method)
            k = counts.get(tr.method, 0)
            counts[tr.method] = k + 1
            trail_line = Line2D(
                [],
                [],
                color=color,
                lw=2.0,
                ls=ls,
                alpha=0.8,
                zorder=12,
                animated=True,
                solid_capstyle="round",
            )
            head = Line2D(
                [],
                [],
                marker="o",
                ms=7,
                color=color,
                mec="black",
                mew=0.8,
                ls="",
                zorder=14,
                animated=True,
            )
            ax.add_line(trail_line)
            ax.add_line(head)
            self.trails.append(trail_line)
            self.heads.append(head)
            if k == 0:
                handles.append(Line2D([], [], marker="o", color=color, ls=ls, label=tr.method))
        # the counter's box is static (drawn once); only its text changes per frame
        width = len(f"t = {t1} / {t1}")
        ax.text(
            0.01,
            0.99,
            "t = " + "0" * (width - 4),
            transform=ax.transAxes,
            va="top",
            ha="left",
            fontsize=9,
            family="monospace",
            zorder=29,
            color=(0, 0, 0, 0),
            bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "#888888", "alpha": 0.9},
        )
        self.clock = ax.text(
            0.01,
            0.99,
            "",
            transform=ax.transAxes,
            va="top",
            ha="left",
            fontsize=9,
            family="monospace",
            zorder=30,
            animated=True,
        )
        _finish(fig, ax, world, handles, world.name, legend=True)
        self.animated = [self.cones, self.cams, self.guards, *self.trails, *self.heads, self.clock]
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)
        self._map_pixels()
        self._is_cam = kinds == CAMERA
        self._is_guard = kinds == GUARD

    def _map_pixels(self) -> None:
        """Which cell each pixel of the map area shows (the axes transform is affine)."""
        buf = np.asarray(self.canvas.buffer_rgba())
        h_px, w_px = buf.shape[:2]
        (x0, y0), (x1, y1) = self.ax.transData.transform(
            [(0.0, 0.0), (self.world.width, self.world.height)]
        )
        c0, c1 = max(0, int(math.floor(x0))), min(w_px, int(math.ceil(x1)))
        d0, d1 = max(0, int(math.floor(y0))), min(h_px, int(math.ceil(y1)))  # display rows, up
        fx = (np.arange(c0, c1) + 0.5 - x0) / (x1 - x0) * self.world.width
        fy = (np.arange(d0, d1) + 0.5 - y0) / (y1 - y0) * self.world.height
        inside_x = (fx >= 0) & (fx < self.world.width)
        inside_y = (fy >= 0) & (fy < self.world.height)
        self._cols = slice(c0, c1)
        self._rows = slice(h_px - d1, h_px - d0)  # buffer rows run top-down
        self._cell_x = np.clip(np.floor(fx), 0, self.world.width - 1).astype(np.intp)
        self._cell_y = np.clip(np.floor(fy), 0, self.world.height - 1).astype(np.intp)[::-1]
        self._inside = inside_y[::-1, None] & inside_x[None, :]
        self._tint = np.array(to_rgba(COLORS["seen"])[:3]) * 255.0
        self._alpha = 0.55

    def _draw_seen(self, row: int) -> None:
        """Tint the pixels of the cells seen at ``row`` straight in the canvas buffer."""
        seen = self.world.fov[row]
        mask = seen[self._cell_y[:, None], self._cell_x[None, :]] & self._inside
        if not mask.any():
            return
        block = np.asarray(self.canvas.buffer_rgba())[self._rows, self._cols, :3]
        px = block[mask].astype(np.float32)
        block[mask] = (px * (1.0 - self._alpha) + self._tint * self._alpha + 0.5).astype(np.uint8)

    def frame(self, t: int) -> np.ndarray:
        """uint8 [h, w, 4]: the picture at world step ``t`` (a view of the canvas buffer)."""
        world = self.world
        row = int(time_index(world, t))
        self.canvas.restore_region(self.background)
        self._draw_seen(row)
        poses = world.enemies[row]
        self.cones.set_verts(
            [
                _wedge_polygon(
                    float(x),
                    float(y),
                    float(world.enemy_range[e]),
                    float(h),
                    float(world.enemy_fov[e]),
                )
                for e, (x, y, h) in enumerate(poses)
            ]
        )
        self.cams.set_data(poses[self._is_cam, 0], poses[self._is_cam, 1])
        self.guards.set_data(poses[self._is_guard, 0], poses[self._is_guard, 1])
        for tr, s, trail_line, head in zip(
            self.trajectories, self.series, self.trails, self.heads, strict=True
        ):
            i = int(np.searchsorted(s.t, t, side="right")) - 1
            if i < 0:  # not started yet
                trail_line.set_data([], [])
                head.set_data([], [])
                continue
            lo = max(0, i - self.trail)
            trail_line.set_data(s.xy[lo : i + 1, 0], s.xy[lo : i + 1, 1])
            head.set_data([s.xy[i, 0]], [s.xy[i, 1]])
            if i == len(s.t) - 1 and t >= s.t[-1]:
                marker, color, ms = _end_marker(tr.reason)
                head.set_marker(marker)
                head.set_markerfacecolor(color)
                head.set_markersize(ms)
            else:
                color, _ = method_style(tr.method)
                head.set_marker("o")
                head.set_markerfacecolor(color)
                head.set_markersize(7)
        self.clock.set_text(f"t = {t:>{len(str(self.t1))}d} / {self.t1}")
        for artist in self.animated:
            self.ax.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())


class _StreamingGifWriter(PillowWriter):
    """PillowWriter fed by the blitter that streams the GIF to disk as frames arrive.

    Each frame is quantised at once to one fixed palette (no colour flicker, no per-frame palette
    search) and written with Pillow's GIF encoder as the rectangle that changed since the frame
    before (drawn over it: disposal 1). Memory therefore stays at two frames whatever the length;
    the stock writer keeps every frame until the end (about a gigabyte for 1,000 frames).
    """

    def __init__(self, source: Callable[[], np.ndarray], palette: Any, fps: float) -> None:
        super().__init__(fps=fps)
        self._source = source
        self._palette = palette
        self._fh: Any = None
        self._prev: np.ndarray | None = None
        self._duration = max(20, int(round(1000 / fps)))

    def setup(self, fig: Figure, outfile: Any, dpi: float | None = None) -> None:
        super().setup(fig, outfile, dpi)
        self._fh = open(outfile, "wb")  # noqa: SIM115 - closed in finish()
        self._prev = None

    def grab_frame(self, **savefig_kwargs: Any) -> None:
        from PIL import GifImagePlugin, Image

        rgba = self._source()
        h, w = rgba.shape[:2]
        im = Image.frombuffer("RGBA", (w, h), rgba, "raw", "RGBA", 0, 1).convert("RGB")
        frame = im.quantize(palette=self._palette, dither=Image.Dither.NONE)
        index = np.asarray(frame)
        params = {"duration": self._duration, "disposal": 1}
        if self._prev is None:
            header, _ = GifImagePlugin.getheader(frame, None, {"loop": 0, **params})
            self._fh.write(b"".join(header))
            box = (0, 0, w, h)
        else:
            changed = index != self._prev
            rows, cols = np.nonzero(changed.any(axis=1))[0], np.nonzero(changed.any(axis=0))[0]
            if len(rows):
                box = (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1)
            else:  # nothing moved: still one (1-pixel) frame, so every step keeps its frame
                box = (0, 0, 1, 1)
        part = frame if box == (0, 0, w, h) else frame.crop(box)
        self._fh.write(b"".join(GifImagePlugin.getdata(part, offset=box[:2], **params)))
        self._prev = index

    def finish(self) -> None:
        if self._fh is not None:
            self._fh.write(b";")  # GIF trailer
            self._fh.close()
            self._fh = None


class _BlitFFMpegWriter(FFMpegWriter):
    """FFMpegWriter fed raw RGBA frames from the blitter (no per-frame ``savefig``)."""

    def __init__(self, source: Callable[[], np.ndarray], size: tuple[int, int], fps: float) -> None:
        super().__init__(fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"])
        self.frame_format = "rgba"
        self._source = source
        self._size = size

    @property
    def frame_size(self) -> tuple[int, int]:
        return self._size

    def grab_frame(self, **savefig_kwargs: Any) -> None:
        self._proc.stdin.write(np.ascontiguousarray(self._source()).tobytes())


def ffmpeg_available() -> bool:
    """Whether MP4 animations can be written (``ffmpeg`` on the PATH)."""
    return shutil.which(matplotlib.rcParams["animation.ffmpeg_path"]) is not None


def animate(
    world: World,
    path: str | os.PathLike[str],
    trajectories: Sequence[Trajectory] = (),
    *,
    t0: int = 0,
    t1: int | None = None,
    fps: float = 10.0,
    dpi: float = 80,
    trail: int = 15,
    progress: Callable[[int, int], None] | None = None,
) -> AnimationResult:
    """Play the level over time into a GIF (Pillow) or MP4 (ffmpeg): one frame per world step.

    Each frame shows the cells seen at that step, the enemies and their view cones, every agent
    with a trail of its last ``trail`` steps (and how it ended, once it has), and a time counter.

    Parameters
    ----------
    world
        The compiled level.
    path
        ``.gif`` or ``.mp4`` file, written atomically.
    trajectories
        Agents to show.
    t0, t1
        First and last step (inclusive); ``t1`` defaults to the last step of the trajectories, or
        the horizon's last step without any. Steps beyond the horizon repeat the enemies' cycle.
    fps, dpi
        Playback speed and resolution.
    trail
        Steps of trail behind each agent.
    progress
        Called as ``progress(frames_done, frames_total)`` after each frame.

    Returns
    -------
    AnimationResult
    """
    target = Path(path)
    fmt = target.suffix.lstrip(".").lower()
    if fmt not in ANIMATION_FORMATS:
        raise StealthsimError(f"{target}: animations are .gif or .mp4, not {target.suffix!r}")
    if fmt == "mp4" and not ffmpeg_available():
        raise StealthsimError(f"{target}: writing MP4 needs ffmpeg on the PATH (or use .gif)")
    if fps <= 0:
        raise StealthsimError(f"frames per second must be positive, got {fps:g}")
    if t1 is None:
        ends = [
            int(math.floor(float(tr.points[-1, 0]) + 1e-6)) for tr in trajectories if len(tr.points)
        ]
        t1 = max(ends) if ends else world.horizon - 1
    if t0 < 0 or t1 < t0:
        raise StealthsimError(f"bad animation range t = {t0} .. {t1}")
    start = time.perf_counter()
    blit = _Blitter(world, trajectories, dpi, trail, t0, t1)
    steps = range(t0, t1 + 1)
    state = {"t": t0}

    def source() -> np.ndarray:
        return blit.frame(state["t"])

    height, width = blit.frame(t0).shape[:2]
    if fmt == "gif":
        writer: Any = _StreamingGifWriter(source, _palette(blit, steps), fps)
        name = "pillow"
    else:
        writer = _BlitFFMpegWriter(source, (width, height), fps)
        name = "ffmpeg"
    total = len(steps)
    with atomic_path(target) as tmp:
        with writer.saving(blit.fig, str(tmp), dpi):
            for done, t in enumerate(steps, start=1):
                state["t"] = t
                writer.grab_frame()
                if progress is not None:
                    progress(done, total)
    return AnimationResult(target, total, name, time.perf_counter() - start, (width, height))


def _palette(blit: _Blitter, steps: range) -> Any:
    """A 255-colour palette from a few frames spread over the film (plus pure black and white)."""
    from PIL import Image

    picks = sorted({steps[0], steps[len(steps) // 3], steps[(2 * len(steps)) // 3], steps[-1]})
    rgb = np.concatenate([np.array(blit.frame(t)[..., :3]) for t in picks], axis=0)
    sample = Image.fromarray(np.ascontiguousarray(rgb), "RGB")
    return sample.quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)


__all__ = [
    "ANIMATION_FORMATS",
    "AnimationResult",
    "COLORS",
    "FORMATS",
    "METHOD_STYLE",
    "animate",
    "ffmpeg_available",
    "figure_bytes",
    "method_style",
    "render_heatmap",
    "render_learning_curve",
    "render_level",
    "render_sweep_heatmap",
    "render_sweep_lines",
    "save_figure",
]
