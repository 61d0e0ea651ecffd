"""Furniture that never hides the level: the scale bar and the labels of moments on a map.

Both are placed after the figure's constrained layout has run, in display coordinates, so the
decision is made on what will actually be drawn:

- the scale bar goes in a corner of the map only where every cell it covers is a solid wall with no
  enemy on it (nothing a designer reads is under it); otherwise it goes outside the axes, under the
  x axis at the right;
- labels are placed greedily, most important first, at the first of a ring of candidate offsets
  around their point whose box stays inside the axes and overlaps no label placed before, no
  labelled point and no other furniture. When no candidate is free (a crowded corner) the label
  takes the candidate with the least overlap, so it is still shown.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backend_bases import RendererBase
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.transforms import Bbox
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from stealthsim.tables import visible
from stealthsim.world.world import World

#: Candidate directions for a label (unit offsets: right-up first, as readers expect).
_DIRECTIONS = ((1, 1), (1, -1), (-1, 1), (-1, -1), (0, 1), (0, -1), (1, 0), (-1, 0))
#: Distances (points) from the labelled point to the nearest corner of the label's box.
_RINGS = (6.0, 14.0, 26.0, 42.0, 64.0)
_LABEL_FONT = 7.0
_LABEL_PAD = 0.2  # the round box's pad, in font sizes


@dataclass
class LabelRequest:
    """A label to place.

    Its text, the point it describes (data coordinates), its priority (lower first) and its
    text colour.
    """

    x: float
    y: float
    text: str
    priority: int = 5
    color: str = "black"


def _apply_aspects(fig: Figure, renderer: RendererBase, visible_only: bool) -> None:
    """Each axes' (and inset axes') active position, as a draw of the figure sets it."""
    for ax in fig.axes:
        if visible_only and not ax.get_visible():
            continue
        for a in (ax, *(c for c in ax.get_children() if hasattr(c, "apply_aspect"))):
            locator = a.get_axes_locator()
            a.apply_aspect(locator(a, renderer) if locator else None)


def printable(fig: Figure) -> None:
    r"""Every text of ``fig`` with its control characters shown as escapes (``\x07``).

    A name from an input file (a level's, a method's in a runs file) may hold them; no font has
    a glyph for one, so matplotlib would warn on stderr for each and draw an empty box. Called
    before the figure is first laid out; a figure without such a text is left as it is.
    """
    for text in fig.findobj(Text):
        shown = text.get_text()
        if not shown.isprintable():
            clean = visible(shown, kinds=("Cc",), keep="\n")  # a label's line breaks stay
            if clean != shown:
                text.set_text(clean)


def lay_out(fig: Figure) -> RendererBase:
    """Lay the figure out as a draw would, and return its Agg renderer, without drawing.

    ``fig.draw_without_rendering()`` runs the layout, then goes through every artist with
    drawing switched off (resampling each image, laying out every text again): all the
    positions it leaves are those of the layout and the axes' aspects, which this sets in the
    same order (the aspects, the layout engine, the aspects again as each axes' draw does), so
    every later measurement and the picture are the same, for about half the time.
    """
    printable(fig)
    renderer = fig.canvas.get_renderer()
    _apply_aspects(fig, renderer, visible_only=False)
    engine = fig.get_layout_engine()
    if fig.axes and engine is not None:
        try:
            engine.execute(fig)
        except ValueError:  # as in Figure.draw (a layout that cannot be made)
            pass
    _apply_aspects(fig, renderer, visible_only=True)
    return renderer


def _nice_length(span: float) -> int:
    """A round scale-bar length near a fifth of ``span`` cells (1, 2, 5, 10, 20, 50, ...)."""
    target = max(span / 5.0, 1.0)
    base = 10 ** math.floor(math.log10(target))
    for m in (1, 2, 5, 10):
        if m * base >= target * 0.7:
            return int(m * base)
    return int(10 * base)


def _make_bar(ax: Axes, world: World, **where: object) -> AnchoredSizeBar:
    n = _nice_length(world.width)
    bar = AnchoredSizeBar(
        ax.transData,
        n,
        f"{n} cell" + ("s" if n != 1 else ""),
        pad=0.3,
        sep=3,
        frameon=True,
        size_vertical=max(world.height / 120.0, 0.08),
        fontproperties={"size": 7},
        **where,
    )
    bar.patch.set_alpha(0.85)
    bar.set_zorder(20)
    bar.set_gid("scale-bar")
    return bar


def _cells_under(ax: Axes, box: Bbox, world: World) -> tuple[slice, slice]:
    """The rows and columns of the cells a display box covers (clipped to the map)."""
    (x0, y0), (x1, y1) = ax.transData.inverted().transform([(box.x0, box.y0), (box.x1, box.y1)])
    cols = slice(max(0, math.floor(x0)), min(world.width, math.ceil(x1)))
    rows = slice(max(0, math.floor(y0)), min(world.height, math.ceil(y1)))
    return rows, cols


def place_scale_bar(fig: Figure, ax: Axes, world: World, keep_visible: np.ndarray) -> Bbox | None:
    """Add the scale bar where it hides nothing; returns its display box when inside the map.

    Parameters
    ----------
    keep_visible
        bool ``[H, W]``: cells the bar must not cover (every free cell, enemies, paths).
    """
    renderer = lay_out(fig)  # runs the constrained layout
    probe = _make_bar(ax, world, loc="lower right", borderpad=0.4)
    ax.add_artist(probe)
    box = probe.get_window_extent(renderer)
    probe.remove()
    axes_box = ax.get_window_extent(renderer)
    inset_x, inset_y = axes_box.x1 - box.x1, box.y0 - axes_box.y0
    w, h = box.width, box.height
    corners = {
        "lower right": (axes_box.x1 - inset_x - w, axes_box.y0 + inset_y),
        "lower left": (axes_box.x0 + inset_x, axes_box.y0 + inset_y),
        "upper right": (axes_box.x1 - inset_x - w, axes_box.y1 - inset_y - h),
        "upper left": (axes_box.x0 + inset_x, axes_box.y1 - inset_y - h),
    }
    for loc, (x0, y0) in corners.items():
        candidate = Bbox.from_bounds(x0, y0, w, h)
        rows, cols = _cells_under(ax, candidate, world)
        if not keep_visible[rows, cols].any():
            ax.add_artist(_make_bar(ax, world, loc=loc, borderpad=0.4))
            return candidate
    # outside: under the x axis (its tick labels and label) at the right end
    below = ax.xaxis.get_tightbbox(renderer)
    bottom = axes_box.y0 if below is None else min(below.y0, axes_box.y0)
    anchor_y = (bottom - axes_box.y0) / max(axes_box.height, 1.0)
    bar = _make_bar(
        ax,
        world,
        loc="upper right",
        borderpad=0.2,
        bbox_to_anchor=(1.0, anchor_y),
        bbox_transform=ax.transAxes,
    )
    ax.add_artist(bar)
    return None


def _overlap(a: Bbox, b: Bbox) -> float:
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w * h if w > 0 and h > 0 else 0.0


def _label_box(px: float, py: float, w: float, h: float, d: float, dx: int, dy: int) -> Bbox:
    """The box of a ``w`` x ``h`` label whose nearest corner is ``d`` from ``(px, py)``."""
    x0 = px + d if dx > 0 else (px - d - w if dx < 0 else px - w / 2)
    y0 = py + d if dy > 0 else (py - d - h if dy < 0 else py - h / 2)
    return Bbox.from_bounds(x0, y0, w, h)


def place_labels(
    fig: Figure,
    ax: Axes,
    requests: list[LabelRequest],
    obstacles: list[Bbox] = (),  # type: ignore[assignment]
) -> list[Bbox]:
    """Annotate each request at a free spot; returns the label boxes (display coordinates)."""
    if not requests:
        return []
    renderer = lay_out(fig)  # runs the constrained layout
    scale = fig.dpi / 72.0
    axes_box = ax.get_window_extent(renderer)
    points = ax.transData.transform([(r.x, r.y) for r in requests])
    # every labelled point stays visible: a small box around each is an obstacle
    marks = [
        Bbox.from_bounds(px - 5 * scale, py - 5 * scale, 10 * scale, 10 * scale)
        for px, py in points
    ]
    placed: list[Bbox] = []
    order = sorted(range(len(requests)), key=lambda i: requests[i].priority)
    for i in order:
        req, (px, py) = requests[i], points[i]
        ann = ax.annotate(
            req.text,
            (req.x, req.y),
            xytext=(0, 0),
            textcoords="offset points",
            fontsize=_LABEL_FONT,
            color=req.color,
            ha="left",
            va="bottom",
            zorder=16,
            annotation_clip=False,
            gid="label",
            arrowprops={
                "arrowstyle": "-",
                "color": "#777777",
                "lw": 0.6,
                "shrinkA": 0,
                "shrinkB": 2,
            },
            bbox={
                "boxstyle": f"round,pad={_LABEL_PAD}",
                "fc": "white",
                "ec": "#999999",
                "lw": 0.5,
                "alpha": 0.9,
            },
        )
        ann.set_in_layout(False)
        text_box = ann.get_window_extent(renderer)
        pad = _LABEL_PAD * _LABEL_FONT * scale + 1.0
        w, h = text_box.width + 2 * pad, text_box.height + 2 * pad
        # covering a label or furniture is far worse than covering another label's point
        others = [(b, 100.0) for b in (*placed, *obstacles)]
        others += [(m, 1.0) for j, m in enumerate(marks) if j != i]
        best: tuple[float, Bbox] | None = None
        for d in _RINGS:
            for dx, dy in _DIRECTIONS:
                box = _label_box(px, py, w, h, d * scale, dx, dy)
                if not (axes_box.x0 <= box.x0 and box.x1 <= axes_box.x1):
                    continue
                if not (axes_box.y0 <= box.y0 and box.y1 <= axes_box.y1):
                    continue
                cost = sum(weight * _overlap(box, o) for o, weight in others)
                if best is None or cost < best[0]:
                    best = (cost, box)
                if cost == 0.0:
                    break
            if best is not None and best[0] == 0.0:
                break
        if best is None:  # larger than the map: centre it on the point
            best = (0.0, Bbox.from_bounds(px - w / 2, py + 6 * scale, w, h))
        box = best[1]
        # the text's own box sits ``pad`` inside the label's box
        ann.xyann = ((box.x0 + pad - px) / scale, (box.y0 + pad - py) / scale)
        placed.append(box)
    return placed


def merge_end_labels(labels: list[LabelRequest], near: float = 1.5) -> list[LabelRequest]:
    """One label for the runs that end at the same spot (the goal, mostly), a line per run.

    Several methods' end labels at one goal piled up into a stack of boxes and arrows.
    """
    merged: list[LabelRequest] = []
    for label in labels:
        if label.priority == 1:
            for i, other in enumerate(merged):
                if other.priority == 1 and math.hypot(other.x - label.x, other.y - label.y) < near:
                    merged[i] = replace(other, text=f"{other.text}\n{label.text}")
                    break
            else:
                merged.append(label)
        else:
            merged.append(label)
    return merged


def place_legend_below(
    fig: Figure, ax: Axes, handles: list[Any], handler_map: dict[Any, Any], grow: bool
) -> None:
    """The legend under the map, in as many columns as fit: never wider than the map."""
    renderer = lay_out(fig)
    width = ax.get_window_extent(renderer).width
    for ncols in range(min(len(handles), 4), 0, -1):
        leg = fig.legend(
            handles=handles,
            handler_map=handler_map,
            loc="outside lower center",
            ncols=ncols,
            fontsize=7,
            frameon=False,
        )
        box = leg.get_window_extent(renderer)
        if box.width <= width or ncols == 1:
            break
        leg.remove()
    if grow:  # room for the legend's rows, so the map keeps its size
        w, h = fig.get_size_inches()
        fig.set_size_inches(w, h + box.height / fig.dpi)
