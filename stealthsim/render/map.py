"""The map: figure and axes in cell units, and the level drawn from the World alone.

Walls (cells and shape outlines), the goal, the start, what the enemies see (a heat layer over the
horizon or the cells of one step), each enemy as its kind draws it (:mod:`~stealthsim.render.kinds`:
cameras with their cones or sweep arcs, guards with their routes and direction arrows), and the
scale bar. Everything comes from the :class:`~stealthsim.world.World` (never the level file), so a
world loaded from ``.npz`` draws like one compiled from YAML.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib import patches
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.colors import ListedColormap, to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from stealthsim.render.kinds import KIND_DRAWINGS, kind_drawing
from stealthsim.render.layout import LabelRequest, place_labels, place_scale_bar
from stealthsim.render.style import (
    _HEADING_MARKER,
    COLORS,
    SEEN_CMAP,
)
from stealthsim.world.world import World


def _figure(world: World, figsize: tuple[float, float] | None, dpi: float, side: float) -> Figure:
    """A constrained-layout figure on an Agg canvas, sized for the map plus ``side`` inches."""
    if figsize is None:
        # about 6 inches on the long side; a long, thin map grows so its short side reads (2.5 in)
        long_, short = max(world.width, world.height), min(world.width, world.height)
        scale = max(6.0 / long_, min(2.5 / short, 10.0 / long_))
        figsize = (
            max(world.width * scale, 2.5) + side,
            max(world.height * scale, 2.5) + 1.2,
        )
    fig = Figure(figsize=figsize, dpi=dpi, layout="compressed")
    FigureCanvasAgg(fig)
    return fig


def _map_axes(fig: Figure, world: World, ticks: bool = True, where: Any = None) -> Axes:
    ax = fig.add_subplot() if where is None else fig.add_subplot(where)
    ax.set_xlim(0, world.width)
    ax.set_ylim(0, world.height)
    ax.set_aspect("equal")
    ax.set_facecolor(COLORS["floor"])
    if ticks:
        ax.set_xlabel("x (cells)")
        ax.set_ylabel("y (cells)")
        ax.tick_params(labelsize=7)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # cells are whole numbers
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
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


def _share_image(ax: Axes, world: World, share: np.ndarray, cmap: Any, **kw: Any) -> Any:
    """Draw a [H, W] share in [0, 1] per cell in ``cmap`` (cells at 0 stay transparent)."""
    return ax.imshow(
        np.ma.masked_less_equal(share, 0.0),
        cmap=cmap,
        vmin=0.0,
        vmax=1.0,
        origin="lower",
        extent=_extent(world),
        interpolation="nearest",
        **kw,
    )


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


def _wall_edges(walls: np.ndarray) -> np.ndarray:
    """Unit edges between wall and free cells (outside the map is free): float [k, 2, 2]."""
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
        img = _share_image(ax, world, share, SEEN_CMAP, alpha=0.85, zorder=1)
        cb = ax.get_figure().colorbar(img, ax=ax, shrink=0.7, pad=0.02)
        cb.set_label("share of steps seen", fontsize=8)
        cb.ax.tick_params(labelsize=7)
        cb.ax.set_gid("colorbar-seen")
        handles.append(patches.Patch(color=to_rgba("#f03b20", 0.8), label="seen (heat: how often)"))
    elif seen == "step" and t is not None:
        _mask_image(ax, world, world.fov[int(world.time_index(t))], COLORS["seen"], 0.55, 1)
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
        # a radius past the map's extent draws as one around it (1e308 breaks matplotlib)
        radius = min(world.goal_radius, float(sum(world.walls.shape)))
        ax.add_patch(
            patches.Circle(
                (gx, gy),
                radius,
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

    drawn: set[int] = set()
    step = 0 if enemies_at is None else int(world.time_index(enemies_at))
    for e in range(world.n_enemies):
        drawing = kind_drawing(world.enemy_kind[e])
        drawn.add(drawing.code)
        drawing.draw(ax, world, e, world.enemies[step, e], enemies_at, cones, markers)
    handles += [d.legend() for d in KIND_DRAWINGS if d.code in drawn]
    return handles


def _keep_visible(world: World, points: Sequence[np.ndarray] = ()) -> np.ndarray:
    """Cells furniture must not cover, as bool [H, W].

    Every free cell, every cell an enemy is in at some step, and the cells under ``points``
    (float ``[k, 2]`` x, y arrays, e.g. paths).
    """
    keep = ~world.walls.copy()
    h, w = keep.shape
    for xy in [world.enemies[..., :2].reshape(-1, 2), *points]:
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        cx = np.clip(np.floor(xy[:, 0]).astype(np.intp), 0, w - 1)
        cy = np.clip(np.floor(xy[:, 1]).astype(np.intp), 0, h - 1)
        keep[cy, cx] = True
    return keep


def _finish(
    fig: Figure,
    ax: Axes,
    world: World,
    handles: list[Any],
    title: str | None,
    legend: bool,
    labels: Sequence[LabelRequest] = (),
    points: Sequence[np.ndarray] = (),
    title_loc: str = "center",
) -> None:
    """Title and legend, then the scale bar and the labels where they hide nothing."""
    ax.set_title(title if title is not None else world.name, fontsize=10, loc=title_loc)
    if legend and handles:
        fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    _furnish(fig, ax, world, labels, points)


def _furnish(
    fig: Figure,
    ax: Axes,
    world: World,
    labels: Sequence[LabelRequest] = (),
    points: Sequence[np.ndarray] = (),
) -> None:
    """The scale bar and the labels of one map panel (after everything else is on the figure)."""
    bar = place_scale_bar(fig, ax, world, _keep_visible(world, points))
    place_labels(fig, ax, list(labels), [bar] if bar is not None else [])
