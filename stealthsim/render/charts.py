"""Charts drawn from plain numbers.

Where many runs went (:func:`render_heatmap`), the learning curve of ``stealthsim train`` and
the plots of ``stealthsim sweep``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from stealthsim.errors import StealthsimError
from stealthsim.metrics import (
    end_counts,
    visit_counts,
)
from stealthsim.render.map import (
    _draw_level,
    _figure,
    _furnish,
    _map_axes,
    _share_image,
)
from stealthsim.render.paths import _legend_parts, _overlay
from stealthsim.render.style import (
    COLORS,
    END_WORDS,
    SWEEP_CMAP,
    VISITS_CMAP,
    method_style,
)
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World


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
    """Where many runs went (share of runs through each cell) and where they ended badly.

    Methods are never pooled: runs of several methods give one panel per method, each titled with
    its own run count and success rate, on one shared colour scale.

    Parameters
    ----------
    world
        The compiled level.
    trajectories
        The runs (e.g. every training episode, or many RRT seeds).
    overlay
        Trajectories to draw on top of every panel, as in :func:`render_level`.
    title, legend, figsize, dpi
        Figure options (``title`` is the figure's, above the panels).

    Returns
    -------
    matplotlib.figure.Figure
    """
    by_method: dict[str, list[Trajectory]] = {}
    for tr in trajectories:
        by_method.setdefault(tr.method, []).append(tr)
    if not by_method:
        by_method[""] = []
    k = len(by_method)
    wide = world.width >= 1.6 * world.height
    rows, cols = (k, 1) if wide else (1, k)
    if figsize is None and k > 1:
        one = _figure(world, None, dpi, side=0.0).get_size_inches()
        figsize = (one[0] * cols + 2.6, (one[1] - 0.4) * rows + 0.6)
    fig = _figure(world, figsize, dpi, side=2.6)
    grid = fig.add_gridspec(rows, cols)
    axes = [_map_axes(fig, world, where=grid[i // cols, i % cols]) for i in range(k)]
    handles: list[Any] = []
    labelled: list[tuple[Any, list[Any], list[np.ndarray]]] = []
    img = None
    for ax, (method, runs) in zip(axes, by_method.items(), strict=True):
        img = _heat_panel(ax, world, method, runs, handles)
        drawn = _overlay(ax, world, overlay, labels=None)
        handles += [h for h in drawn.handles if not _has_label(handles, h)]
        labelled.append((ax, drawn.labels, drawn.points))
        if k > 1 or title is None:
            n = len(runs)
            rate = f", {100.0 * sum(bool(tr.success) for tr in runs) / n:.0f} % reached the goal"
            who = f"{method}: " if method else ""
            ax.set_title(f"{who}{n} run{'s' if n != 1 else ''}{rate if n else ''}", fontsize=9)
    cb = fig.colorbar(img, ax=axes, shrink=0.7 if k == 1 else 0.5, pad=0.02)
    cb.set_label("share of runs through the cell", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    cb.ax.set_gid("colorbar-visits")
    if k == 1 and title is None:
        axes[0].set_title(f"{world.name}: {axes[0].get_title()}", fontsize=10)
    elif title is not None or k > 1:
        fig.suptitle(title if title is not None else world.name, fontsize=10)
    plain, handler_map = _legend_parts(handles)
    if legend and plain:
        fig.legend(handles=plain, handler_map=handler_map, loc="outside right upper",
                   fontsize=7, frameon=False)  # fmt: skip
    for ax, labels, points in labelled:
        _furnish(fig, ax, world, labels, points)
    return fig


def _has_label(handles: list[Any], h: Any) -> bool:
    label = (h[0] if isinstance(h, tuple) else h).get_label()
    return any((o[0] if isinstance(o, tuple) else o).get_label() == label for o in handles)


def _heat_panel(
    ax: Any, world: World, method: str, runs: Sequence[Trajectory], handles: list[Any]
) -> Any:
    """One method's share of runs through each cell and its bad ends; adds legend handles."""
    share = visit_counts(world, runs) / max(len(runs), 1)
    img = _share_image(ax, world, share, VISITS_CMAP, zorder=1)
    img.set_gid(f"visits-{method}" if method else "visits")
    level = _draw_level(ax, world, t=None, seen="none")
    handles += [h for h in level if not _has_label(handles, h)]
    ends_drawn = (
        ("caught", "X", COLORS["caught"]),
        ("collision", "x", "black"),
        ("timeout", "s", COLORS["timeout"]),
    )
    for reason, marker, color in ends_drawn:
        ends = end_counts(world, runs, reason)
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
            edgecolors="white" if marker in ("X", "s") else None,
            zorder=15,
            gid=f"ends-{reason}",
        )
        h = Line2D(
            [],
            [],
            marker=marker,
            ms=8,
            color=color,
            ls="",
            label=f"{END_WORDS[reason]} here (size: how many runs)",
        )
        if not _has_label(handles, h):
            handles.append(h)
    return img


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
