"""Trajectories on the map, and :func:`render_level`.

The method pictures are in :mod:`~stealthsim.render.runs`.

Two ways to draw paths, chosen by how many methods are on the map:

- **one method** (its runs): each path is a thin gradient coloured by *steps since entry* (the
  colour bar runs from 0 to the longest of these runs, so a method's own time scale fills it);
  successes are solid, failures dotted, and every run ends in a marker saying how it ended;
- **several methods** (a comparison): each method is its own colour and line style, and time is
  shown as dots every ``k`` steps since entry, ``k`` chosen per method (RRT's 600 steps get dots
  every 100, a 58-step optimal path every 10), so no method's time scale flattens another's.

Waits are small fixed-size rings with their length as a label; labels are placed by
:mod:`~stealthsim.render.layout` so they never collide.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerBase
from matplotlib.lines import Line2D

from stealthsim.constants import Action
from stealthsim.errors import StealthsimError
from stealthsim.metrics import HIDE_MIN_STEPS, StepSeries, step_series, still_runs
from stealthsim.render.layout import LabelRequest, merge_end_labels, place_legend_below
from stealthsim.render.map import _draw_level, _figure, _finish, _map_axes
from stealthsim.render.style import COLORS, END_WORDS, TIME_CMAP, _end_marker, method_style
from stealthsim.trajectory import Trajectory
from stealthsim.world.distances import goal_distances
from stealthsim.world.world import World

#: Shortest wait (still steps, with a STAY in them) drawn as a ring.
WAIT_MIN_STEPS = 2
_FAILED_LS = (0, (2.0, 1.2))  # white gaps in a failed run's gradient


@dataclass
class _Overlay:
    """What drawing paths produced: legend handles, labels to place, the points drawn."""

    handles: list[Any] = field(default_factory=list)
    labels: list[LabelRequest] = field(default_factory=list)
    points: list[np.ndarray] = field(default_factory=list)


class _GradientHandler(HandlerBase):
    """A legend entry drawn as a short time gradient (as the paths are)."""

    def __init__(self, ls: Any) -> None:
        super().__init__()
        self.ls = ls

    def create_artists(self, legend, orig, xdescent, ydescent, width, height, fontsize, trans):
        x = np.linspace(-xdescent, width - xdescent, 7)
        y = np.full_like(x, height / 2.0 - ydescent)
        segs = np.stack([np.column_stack([x[:-1], y[:-1]]), np.column_stack([x[1:], y[1:]])], 1)
        lc = LineCollection(segs, cmap=TIME_CMAP, linewidths=2.2)
        lc.set_array(np.linspace(0.1, 0.9, len(segs)))
        lc.set_clim(0.0, 1.0)
        lc.set_transform(trans)
        if self.ls == "-":
            return [lc]
        gaps = Line2D(x, y, color="white", lw=2.6, ls=self.ls, transform=trans)
        return [lc, gaps]


def steps_since_entry(series: StepSeries) -> np.ndarray:
    """Each sample's step counted from the run's first point (its entry), as int [n]."""
    return series.t - series.t[0]


def no_path_reason(world: World) -> str:
    """Why the exact search finds no path, in words, from the World alone."""
    sx, sy, _ = (int(v) for v in world.start)
    if goal_distances(world.walls, world.goal)[sy, sx] < 0:
        return "no path: walls seal the goal off from the start"
    if world.fov[0, sy, sx]:
        return "no path: the start is seen at t = 0"
    return f"no path: enemies see every way to the goal (horizon {world.horizon} steps)"


def _nice_step(span: float) -> int:
    """A round step (1, 2, 5, 10, 20, ...) giving about eight marks over ``span`` steps."""
    target = max(span / 8.0, 1.0)
    base = 10 ** int(np.floor(np.log10(target)))
    for m in (1, 2, 5, 10):
        if m * base >= target:
            return int(m * base)
    return int(10 * base)


def _waits(
    traj: Trajectory, series: StepSeries, min_steps: int = WAIT_MIN_STEPS
) -> list[tuple[int, int]]:
    """Still runs worth a ring.

    At least :data:`WAIT_MIN_STEPS` steps and, for grid methods, with a STAY in them (a turn on
    the spot also keeps the player in place, but marking every corner or every one-step pause of
    an optimal path would bury the real waits).
    """
    runs = still_runs(series.still, min_steps)
    if traj.actions is None or len(traj.actions) != len(traj.points) - 1:
        return runs
    acts = np.asarray(traj.actions, dtype=np.int64)
    stay_t = np.asarray(traj.points, dtype=float)[:-1, 0][acts == int(Action.STAY)]
    t = series.t
    return [(a, b) for a, b in runs if np.any((stay_t >= t[a] - 1e-6) & (stay_t < t[b] - 1e-6))]


def _pauses(traj: Trajectory, series: StepSeries) -> list[int]:
    """Sample indices of the waits too short for a ring (a path creeping at half speed).

    The metrics count them (``waits``), so the picture marks them too, smaller than a ring.
    """
    return [a for a, b in _waits(traj, series, 1) if b - a < WAIT_MIN_STEPS]


def _end_text(world: World, traj: Trajectory, series: StepSeries, prefix: str) -> str:
    if traj.reason == "no_path" and traj.extra.get("iterations"):
        # a sampling planner (RRT) whose budget ran out: no word on the level, which the exact
        # search may well get through
        return f"{prefix}no path found in {int(traj.extra['iterations']):,} iterations"
    if traj.reason == "no_path":  # the exact search: why the level has no path
        return prefix + no_path_reason(world)
    steps = int(series.t[-1] - series.t[0])
    word = END_WORDS.get(traj.reason, traj.reason)
    entry = f" (entered t={int(series.t[0])})" if series.t[0] else ""
    return f"{prefix}{word} after {steps} step{'s' if steps != 1 else ''}{entry}"


def _draw_run(
    ax: Axes,
    world: World,
    traj: Trajectory,
    series: StepSeries,
    out: _Overlay,
    *,
    gid: str,
    norm: Normalize | None,
    color: str,
    ls: Any,
    lw: float,
    alpha: float,
    labels: bool,
    prefix: str = "",
    dot_every: int = 0,
    closest: bool = True,
) -> None:
    """Draw one path into ``out``.

    A time gradient (``norm``) or the method's colour with time dots every ``dot_every`` steps;
    rings where it waited; a marker where it ended; labels if asked.
    """
    xy, since = series.xy, steps_since_entry(series)
    out.points.append(xy)
    if len(xy) > 1:
        if norm is not None:  # one segment per step, coloured by its step since entry
            segs = np.stack([xy[:-1], xy[1:]], axis=1)
            line: Any = LineCollection(
                segs,
                cmap=TIME_CMAP,
                norm=norm,
                linewidths=lw,
                capstyle="round",
                alpha=alpha,
                zorder=12,
            )
            line.set_array(since[:-1].astype(float))
            ax.add_collection(line)
            if ls != "-":  # a failure: white gaps cut the gradient into dashes
                ax.plot(
                    xy[:, 0],
                    xy[:, 1],
                    color="white",
                    lw=lw + 0.4,
                    ls=ls,
                    alpha=alpha,
                    zorder=12.2,
                    solid_capstyle="butt",
                )
        else:  # one line, so the method's dash pattern runs along the whole path
            (line,) = ax.plot(
                xy[:, 0],
                xy[:, 1],
                color=color,
                lw=lw,
                ls=ls,
                alpha=alpha,
                zorder=12,
                solid_capstyle="round",
            )
        line.set_gid(gid)
        if dot_every > 0:
            idx = np.nonzero((since % dot_every == 0) & (since > 0))[0]
            ax.plot(
                xy[idx, 0],
                xy[idx, 1],
                marker="o",
                ms=3.6,
                ls="",
                mfc="white",
                mec=color,
                mew=1.0,
                zorder=12.5,
                gid=f"time-dots-{gid}",
            )
    for a, b in _waits(traj, series):
        x, y = xy[a]
        ring = color if norm is None else "black"
        ax.plot(
            [x],
            [y],
            marker="o",
            ms=6.0,
            mfc="white",
            mec=ring,
            mew=1.1,
            ls="",
            zorder=13,
            gid="still",
            alpha=max(alpha, 0.6),
        )
        if labels and b - a >= HIDE_MIN_STEPS:
            out.labels.append(LabelRequest(x, y, f"{prefix}waits {b - a}", priority=3))
    pauses = _pauses(traj, series)
    if pauses:
        ax.plot(
            xy[pauses, 0],
            xy[pauses, 1],
            marker="|",
            ms=7,
            mew=1.3,
            color=color if norm is None else "black",
            ls="",
            zorder=12.8,
            gid="pause",
            alpha=max(alpha, 0.6),
        )
        if labels and len(pauses) >= HIDE_MIN_STEPS:
            px, py = xy[pauses[len(pauses) // 2]]
            text = f"{prefix}{len(pauses)} one-step waits"
            out.labels.append(LabelRequest(px, py, text, priority=4))
    marker, mcolor, ms = _end_marker(traj.reason)
    ex, ey = xy[-1]
    mec = COLORS["caught"] if traj.reason == "no_path" else "black"
    ax.plot(
        [ex],
        [ey],
        marker=marker,
        ms=ms,
        color=mcolor,
        mec=mec,
        mew=0.8 if traj.reason != "no_path" else 2.0,
        ls="",
        zorder=14,
        gid=f"end-{traj.reason}",
    )
    if labels:
        out.labels.append(LabelRequest(ex, ey, _end_text(world, traj, series, prefix), priority=1))
        finite = np.isfinite(series.enemy_distance)
        if closest and finite.any() and world.n_enemies:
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
                    gid="closest",
                )
                text = f"{prefix}closest {series.enemy_distance[i]:.1f} cells, step {since[i]}"
                out.labels.append(LabelRequest(cx, cy, text, priority=6))


def _end_handles(trajectories: Sequence[Trajectory]) -> list[Any]:
    handles: list[Any] = []
    reasons = {tr.reason for tr in trajectories}
    for reason in ("goal", "caught", "collision", "timeout", "no_path"):
        if reason in reasons:
            m, c, ms = _end_marker(reason)
            mec = COLORS["caught"] if reason == "no_path" else "black"
            handles.append(
                Line2D(
                    [],
                    [],
                    marker=m,
                    ms=ms * 0.8,
                    color=c,
                    mec=mec,
                    ls="",
                    label=f"ended: {END_WORDS[reason]}",
                )
            )
    return handles


def _wait_handles(
    trajectories: Sequence[Trajectory], series: Sequence[StepSeries], labelled: bool
) -> list[Line2D]:
    """Legend entries for the rings (long waits) and ticks (one-step waits) that were drawn.

    "(label: how long)" only when the labels are drawn: a legend never promises a hidden label.
    """
    pairs = list(zip(trajectories, series, strict=True))
    handles = []
    if any(_waits(tr, s) for tr, s in pairs):
        how_long = " (label: how long)" if labelled else ""
        handles.append(
            Line2D([], [], marker="o", ms=6, mfc="white", mec="black", mew=1.1, ls="",
                   label=f"stood still >= {WAIT_MIN_STEPS} steps{how_long}")
        )  # fmt: skip
    if any(_pauses(tr, s) for tr, s in pairs):
        handles.append(
            Line2D([], [], marker="|", ms=7, mew=1.3, color="black", ls="",
                   label="waited one step")
        )  # fmt: skip
    return handles


def _overlay_runs(
    ax: Axes,
    world: World,
    trajectories: Sequence[Trajectory],
    labels: bool | None,
    highlight: int | None = None,
) -> _Overlay:
    """Runs of one method: time gradients (steps since entry), failures dotted."""
    out = _Overlay()
    if not trajectories:
        return out
    series = [step_series(tr, world, risk=False) for tr in trajectories]
    # runs that timed out last the whole horizon: scaling to them would darken every other path
    ended = [s for tr, s in zip(trajectories, series, strict=True) if tr.reason != "timeout"]
    longest = max(int(s.t[-1] - s.t[0]) for s in ended or series)
    norm = Normalize(vmin=0, vmax=max(longest, 1))
    full = len(trajectories) <= 3 and highlight is None
    show = labels if labels is not None else full or highlight is not None
    order = [i for i in range(len(trajectories)) if i != highlight]
    if highlight is not None:
        order.append(highlight)  # drawn last, on top
    for i in order:
        tr, s = trajectories[i], series[i]
        strong = full or i == highlight
        _draw_run(
            ax,
            world,
            tr,
            s,
            out,
            gid=f"trajectory-{i}",
            norm=norm,
            color="black",
            ls="-" if tr.success else _FAILED_LS,
            lw=2.4 if strong else 1.1,
            alpha=1.0 if strong else 0.55,
            labels=bool(show and (full or i == highlight)),
        )
    cb = ax.get_figure().colorbar(
        ScalarMappable(norm=norm, cmap=TIME_CMAP),
        ax=ax,
        location="bottom",
        shrink=0.6,
        pad=0.02,
        aspect=40,
    )
    scale = " (scale: runs that did not time out)" if ended and len(ended) < len(series) else ""
    cb.set_label(f"steps since entry (path colour){scale}", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    cb.ax.set_gid("colorbar-time")
    method = trajectories[0].method
    kinds = [(True, "-", "reached the goal"), (False, _FAILED_LS, "did not reach it")]
    for success, ls, word in kinds:
        n = sum(tr.success == success for tr in trajectories)
        if n:
            h = Line2D([], [], label=f"{method}: {n} run{'s' if n != 1 else ''} {word}")
            out.handles.append((h, ls))
    out.handles += _wait_handles(trajectories, series, bool(show))
    out.handles += _end_handles(trajectories)
    return out


def _overlay_methods(
    ax: Axes,
    world: World,
    trajectories: Sequence[Trajectory],
    labels: bool | None,
    notes: Mapping[str, str] | None = None,
) -> _Overlay:
    """Runs of several methods: each in its method's colour and line style, time as dots."""
    out = _Overlay()
    series = [step_series(tr, world, risk=False) for tr in trajectories]
    methods = list(dict.fromkeys(tr.method for tr in trajectories))
    show = labels if labels is not None else len(trajectories) <= 4
    for method in methods:
        idx = [i for i, tr in enumerate(trajectories) if tr.method == method]
        longest = max(int(series[i].t[-1] - series[i].t[0]) for i in idx)
        every = _nice_step(longest)
        color, ls = method_style(method)
        for i in idx:
            _draw_run(
                ax,
                world,
                trajectories[i],
                series[i],
                out,
                gid=f"trajectory-{i}",
                norm=None,
                color=color,
                ls=ls,
                lw=2.0,
                alpha=0.95,
                labels=show,
                prefix=f"{method}: ",
                dot_every=every,
                closest=False,
            )
        note = (notes or {}).get(method)
        runs = f" ({len(idx)} runs)" if len(idx) > 1 else ""
        label = f"{method}{runs}, dot every {every} steps" + (f"\n  {note}" if note else "")
        out.handles.append(
            Line2D(
                [],
                [],
                color=color,
                ls=ls,
                lw=2.0,
                marker="o",
                ms=3.2,
                mfc="white",
                markevery=[1],
                label=label,
            )
        )
    out.handles += _wait_handles(trajectories, series, bool(show))
    out.handles += _end_handles(trajectories)
    out.labels = merge_end_labels(out.labels)
    return out


def _overlay(
    ax: Axes, world: World, trajectories: Sequence[Trajectory], labels: bool | None
) -> _Overlay:
    """Paths of one method as time gradients, of several methods in their own styles."""
    if len({tr.method for tr in trajectories}) > 1:
        return _overlay_methods(ax, world, trajectories, labels)
    return _overlay_runs(ax, world, trajectories, labels)


def _legend_parts(handles: list[Any]) -> tuple[list[Any], dict[Any, Any]]:
    """Legend handles and the handler map for gradient entries (given as ``(line, ls)``)."""
    plain, handler_map = [], {}
    for h in handles:
        if isinstance(h, tuple):
            line, ls = h
            handler_map[line] = _GradientHandler(ls)
            plain.append(line)
        else:
            plain.append(h)
    return plain, handler_map


def _map_with_paths(
    world: World,
    t: int | None,
    seen: str,
    overlay: Any,
    title: str,
    legend: bool,
    figsize: tuple[float, float] | None,
    dpi: float,
    legend_below: bool = False,
) -> Figure:
    fig = _figure(world, figsize, dpi, side=0.3 if legend_below else 2.6)
    ax = _map_axes(fig, world)
    handles = _draw_level(ax, world, t=t, seen=seen, enemies_at=t)
    drawn: _Overlay = overlay(ax)
    plain, handler_map = _legend_parts(handles + drawn.handles)
    ax.set_title(title, fontsize=10)
    if legend and plain and legend_below:
        place_legend_below(fig, ax, plain, handler_map, grow=figsize is None)
    elif legend and plain:
        fig.legend(
            handles=plain,
            handler_map=handler_map,
            loc="outside right upper",
            fontsize=7,
            frameon=False,
        )
    _finish(fig, ax, world, [], title, False, drawn.labels, drawn.points)
    return fig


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
        Paths to overlay. Runs of one method are time gradients (steps since entry, one colour
        bar), failures dotted; runs of several methods are each in the method's colour and line
        style with time dots. Small rings mark waits, markers how each run ended, and labels
        moments of interest (end, long waits, closest approach to an enemy).
    seen
        ``"heat"``, ``"step"`` or ``"none"``; default ``"heat"`` without ``t``, ``"step"`` with it.
    labels
        Label moments of interest; default: when at most three runs (or four of several
        methods) are drawn.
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
    if title is None:
        title = world.name + (f" at t = {t}" if t is not None else f" (T = {world.horizon})")
    return _map_with_paths(
        world,
        t,
        seen,
        lambda ax: _overlay(ax, world, trajectories, labels),
        title,
        legend,
        figsize,
        dpi,
    )
