"""Charts: where many runs went (:func:`render_heatmap`), the learning curve of ``stealthsim
train`` and the plots of ``stealthsim sweep``, drawn from plain numbers."""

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
    _extent,
    _figure,
    _finish,
    _map_axes,
)
from stealthsim.render.paths import _overlay
from stealthsim.render.style import (
    COLORS,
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
