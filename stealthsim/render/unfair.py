"""Unfair moments on the map: where the first-time player was caught by what it could not foresee.

:func:`draw_unfair_moments` marks each moment (:func:`stealthsim.metrics.fairness.unfair_moments`)
on a map panel: a ring on the cell where the player was caught, numbered, and a dashed sight line
from the enemy that saw it (its position at that step, from the World) to the cell.
:func:`mark_unfair` does that on a finished picture's map and lists the moments under it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from stealthsim.metrics.fairness import describe_moment
from stealthsim.render.kinds import kind_drawing
from stealthsim.world.world import World

__all__ = ["UNFAIR_COLOR", "draw_unfair_moments", "mark_unfair"]

#: The colour of unfair moments (apart from the red of every capture's cross).
UNFAIR_COLOR = "#d4009b"


def draw_unfair_moments(ax: Axes, world: World, moments: Sequence[dict[str, Any]]) -> list[Any]:
    """Ring, number and sight line of each moment on the map ``ax``; returns a legend handle.

    The enemy's position is read from the world at the moment's step (its time rule), so the
    line starts where the enemy stood when it saw the player.
    """
    for i, m in enumerate(moments, start=1):
        x, y = float(m["x"]), float(m["y"])
        e = int(m["enemy"])
        if 0 <= e < world.n_enemies:
            ex, ey = (float(v) for v in world.enemies[world.time_index(int(m["t"])), e, :2])
            ax.plot([ex, x], [ey, y], color=UNFAIR_COLOR, lw=1.4, ls="--", zorder=9)
            color = kind_drawing(int(world.enemy_kind[e])).color  # the kind's own colour
            ax.plot(
                [ex], [ey], "o", ms=6, mfc=color, mec=UNFAIR_COLOR, mew=1.5, zorder=10
            )  # fmt: skip
        ax.plot([x], [y], "o", ms=17, mfc="none", mec=UNFAIR_COLOR, mew=2.2, zorder=10)
        ax.annotate(
            str(i), (x, y), xytext=(8, 8), textcoords="offset points", color=UNFAIR_COLOR,
            fontsize=9, fontweight="bold", zorder=11,
        )  # fmt: skip
    if not moments:
        return []
    n = len(moments)
    label = f"unfair moment{'s' if n != 1 else ''} ({n}): caught by an enemy first seen too late"
    return [
        Line2D([], [], ls="none", marker="o", ms=10, mfc="none", mec=UNFAIR_COLOR, mew=2.0,
               label=label)
    ]  # fmt: skip


def mark_unfair(fig: Figure, world: World, moments: Sequence[dict[str, Any]]) -> Figure:
    """Draw the moments on ``fig``'s map panel (its first axes) and list them in a legend.

    The list is a second figure legend below the first, one numbered entry per moment (the
    numbers on the map), each :func:`~stealthsim.metrics.fairness.describe_moment` on two lines.
    """
    if not moments or not fig.axes:
        return fig
    handles = draw_unfair_moments(fig.axes[0], world, moments)
    for i, m in enumerate(moments, start=1):
        where, _, who = describe_moment(m).partition(": ")
        handles.append(Line2D([], [], ls="none", label=f"{i}. {where}\n    {who}"))
    fig.legend(
        handles=handles, loc="outside right lower", fontsize=7, frameon=False,
        labelcolor=UNFAIR_COLOR, handlelength=1.0,
    )  # fmt: skip
    return fig
