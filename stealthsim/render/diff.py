"""Two versions of one level side by side, with the changed cells marked (``stealthsim diff``).

Each side is :func:`~stealthsim.render.render_level` of its version with its optimal path; the
changed cells (:func:`stealthsim.diff.changed_cells`) are marked on both sides at the same
places, so the eye can go back and forth: a wall added or removed has a thick outline, a cell
seen more or less often over the horizon a hatch. Magenta marks what the new version added (a
wall, more watching), cyan what it took away. The two pictures are joined as images, so this
module needs nothing but the public drawing functions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from stealthsim.render.files import figure_rgb
from stealthsim.render.paths import no_path_reason, render_level
from stealthsim.render.style import COLORS

__all__ = ["DIFF_MARKS", "render_diff"]

#: How each kind of changed cell is marked: label, colour, outline or hatch.
DIFF_MARKS: dict[str, dict[str, Any]] = {
    "walls_added": {"label": "wall added", "color": "#e6007e", "hatch": None},
    "walls_removed": {"label": "wall removed", "color": "#00a5cf", "hatch": None},
    "seen_more": {"label": "seen more often", "color": "#e6007e", "hatch": "xxx"},
    "seen_less": {"label": "seen less often", "color": "#00a5cf", "hatch": "///"},
}


def _mark_cells(ax: Any, cells: Mapping[str, np.ndarray]) -> list[Patch]:
    handles: list[Patch] = []
    for kind, style in DIFF_MARKS.items():
        mask = cells.get(kind)
        if mask is None or not mask.any():
            continue
        color, hatch = style["color"], style["hatch"]
        for y, x in np.argwhere(mask):
            if hatch is None:  # a wall change: a thick outline inside the cell
                patch = Rectangle(
                    (x + 0.08, y + 0.08), 0.84, 0.84, fill=False, ec=color, lw=2.2, zorder=6
                )
            else:
                patch = Rectangle(
                    (x, y), 1, 1, fill=False, ec=color, hatch=hatch, lw=0, zorder=5, alpha=0.9
                )
            ax.add_patch(patch)
        n = int(mask.sum())
        label = f"{style['label']} ({n})"
        if hatch is None:
            handles.append(Patch(fill=False, ec=color, lw=2.2, label=label))
        else:
            handles.append(Patch(fill=False, ec=color, hatch=hatch, lw=0, label=label))
    return handles


def _side(
    world: Any,
    paths: Sequence[Any],
    cells: Mapping[str, np.ndarray],
    title: str,
    dpi: float,
    unsolvable: bool = False,
) -> np.ndarray:
    fig = render_level(world, trajectories=paths, title=title, labels=False, dpi=dpi)
    if unsolvable:  # a lost solution must show on the panel, not only in the table
        fig.axes[0].text(
            0.5, 0.5, f"unsolvable: {no_path_reason(world).removeprefix('no path: ')}",
            transform=fig.axes[0].transAxes, ha="center", va="center", fontsize=10,
            color=COLORS["caught"], fontweight="bold", zorder=30, gid="unsolvable",
            bbox={"boxstyle": "round", "fc": "white", "ec": COLORS["caught"], "alpha": 0.92},
        )  # fmt: skip
    handles = _mark_cells(fig.axes[0], cells)
    if handles:
        fig.legend(
            handles=handles, loc="outside lower center", ncols=len(handles), fontsize=8,
            frameon=False, title="changed cells", title_fontsize=8,
        )  # fmt: skip
    return figure_rgb(fig)


def render_diff(
    old_world: Any,
    new_world: Any,
    cells: Mapping[str, np.ndarray],
    *,
    old_paths: Sequence[Any] = (),
    new_paths: Sequence[Any] = (),
    old_title: str = "before",
    new_title: str = "after",
    old_solvable: bool | None = None,
    new_solvable: bool | None = None,
    dpi: float = 100,
) -> Figure:
    """Both versions of a level side by side, changed cells marked on both.

    Parameters
    ----------
    old_world, new_world
        The compiled versions.
    cells
        Bool masks ``[y, x]`` by kind (``walls_added``, ``walls_removed``, ``seen_more``,
        ``seen_less``; see :func:`stealthsim.diff.changed_cells`), over the cells both share.
    old_paths, new_paths
        Trajectories drawn on each side (the optimal path of each version).
    old_title, new_title, dpi
        Titles of the two sides and the resolution.
    old_solvable, new_solvable
        Whether the exact search solves each version; ``False`` writes "unsolvable" and why
        on that panel (``None``: not known, nothing written).

    Returns
    -------
    matplotlib.figure.Figure
        One figure holding the two pictures as an image (no resampling at ``dpi``).
    """
    left = _side(old_world, old_paths, cells, old_title, dpi, old_solvable is False)
    right = _side(new_world, new_paths, cells, new_title, dpi, new_solvable is False)
    height = max(left.shape[0], right.shape[0])
    gap = np.full((height, 12, 3), 255, dtype=np.uint8)
    joined = np.hstack([_pad(left, height), gap, _pad(right, height)])
    fig = Figure(figsize=(joined.shape[1] / dpi, joined.shape[0] / dpi), dpi=dpi)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.imshow(joined, interpolation="none", aspect="auto")
    ax.set_axis_off()
    return fig


def _pad(image: np.ndarray, height: int) -> np.ndarray:
    extra = height - image.shape[0]
    if extra <= 0:
        return image
    top = extra // 2
    return np.pad(image, ((top, extra - top), (0, 0), (0, 0)), constant_values=255)
