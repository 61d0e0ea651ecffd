"""Trajectories on the map: time-coloured paths, waits, ends and labels; :func:`render_level`."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from stealthsim.constants import Action
from stealthsim.errors import StealthsimError
from stealthsim.metrics import (
    HIDE_MIN_STEPS,
    StepSeries,
    step_series,
    still_runs,
)
from stealthsim.render.map import (
    _draw_level,
    _figure,
    _finish,
    _map_axes,
)
from stealthsim.render.style import (
    COLORS,
    TIME_CMAP,
    _end_marker,
    method_style,
)
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World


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
