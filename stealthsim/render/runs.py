"""Pictures of runs.

Every run of one method (:func:`render_method_runs`) and one run of each method on one map
(:func:`render_comparison`, like the paper's Fig. 9).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from matplotlib.figure import Figure

from stealthsim.errors import StealthsimError
from stealthsim.render.layout import lay_out
from stealthsim.render.paths import _map_with_paths, _overlay_methods, _overlay_runs
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World


def pick_run(trajectories: Sequence[Trajectory]) -> tuple[int, str]:
    """The run to highlight and the rule that chose it.

    The median-length success, else the median-length failure (the lower middle of an even
    count; ties by position).

    Returns
    -------
    index : int
        Position of the chosen run in ``trajectories``.
    rule : str
        How it was chosen, for a caption (``"median-length success"`` or
        ``"median-length failure (no success)"``).

    Raises
    ------
    StealthsimError
        When ``trajectories`` is empty.
    """
    if not trajectories:
        raise StealthsimError("no runs to choose from")
    wins = [i for i, tr in enumerate(trajectories) if tr.success]
    pool, rule = (wins, "median-length success") if wins else (range(len(trajectories)), "")
    ranked = sorted(pool, key=lambda i: (trajectories[i].steps, i))
    return ranked[(len(ranked) - 1) // 2], rule or "median-length failure (no success)"


def _rate(trajectories: Sequence[Trajectory]) -> str:
    n = len(trajectories)
    k = sum(bool(tr.success) for tr in trajectories)
    return f"{k} of {n} run{'s' if n != 1 else ''} reached the goal ({100.0 * k / max(n, 1):.0f} %)"


def render_method_runs(
    world: World,
    method: str,
    trajectories: Sequence[Trajectory],
    *,
    highlight: bool = True,
    title: str | None = None,
    subtitle: str | None = None,
    legend: bool = True,
    figsize: tuple[float, float] | None = None,
    dpi: float = 100,
) -> Figure:
    """Every run of one method on the level, with its success rate and run count in the title.

    Successes are solid time gradients, failures dotted, each ending in a marker where it was
    caught, hit a wall or timed out. With ``highlight``, one run (the median-length success, else
    the median-length failure: :func:`pick_run`) is drawn bold with its labels, and the title
    names the rule. A ``subtitle`` (e.g. QCON's verdict) goes under the title in smaller type,
    wrapped to the figure's width, as :func:`render_comparison` draws it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    runs = [tr for tr in trajectories if tr.method == method]
    if not runs:
        raise StealthsimError(f"no runs of {method!r} to draw")
    index, rule = pick_run(runs) if highlight else (None, "")
    if title is None:
        title = f"{world.name} · {method}: {_rate(runs)}"
        if index is not None and len(runs) > 1:
            title += f"\nbold: the {rule}"
    fig = _map_with_paths(
        world,
        None,
        "heat",
        lambda ax: _overlay_runs(ax, world, runs, None, index),
        title,
        legend,
        figsize,
        dpi,
    )
    if subtitle:
        _subtitle(fig, title, subtitle, grow=figsize is None)
    return fig


def render_comparison(
    world: World,
    runs: Mapping[str, Sequence[Trajectory]],
    *,
    title: str | None = None,
    subtitle: str | None = None,
    legend: bool = True,
    figsize: tuple[float, float] | None = None,
    dpi: float = 100,
) -> Figure:
    """One run of each method on one map (like the paper's Fig. 9), each in its own style.

    Each method shows the run :func:`pick_run` chooses (its median-length success, else its
    median-length failure); the legend names the rule and the method's success rate. A
    ``subtitle`` (e.g. QCON's verdict) goes under the title in smaller type, wrapped to the
    figure's width.

    Returns
    -------
    matplotlib.figure.Figure
    """
    chosen, notes = [], {}
    for method, method_runs in runs.items():
        if not method_runs:
            continue
        i, rule = pick_run(method_runs)
        chosen.append(method_runs[i])
        notes[method] = f"{rule}; {_rate(method_runs)}" if len(method_runs) > 1 else ""
    if not chosen:
        raise StealthsimError("no runs to compare")
    if title is None:
        title = f"{world.name}: " + " vs ".join(tr.method for tr in chosen) + ", one run each"
    fig = _map_with_paths(
        world,
        None,
        "heat",
        lambda ax: _overlay_methods(ax, world, chosen, True, notes),
        title,
        legend,
        figsize,
        dpi,
        legend_below=True,
    )
    if subtitle:
        _subtitle(fig, title, subtitle, grow=figsize is None)
    return fig


def _subtitle(fig: Figure, title: str, subtitle: str, grow: bool = False) -> None:
    """The title above the map and ``subtitle`` under it, wrapped, where the title was.

    Laid out once to measure the map: the title is centred over it and the subtitle starts at
    its left edge, wrapped to its width, so neither runs into a legend or colour bar beside it.
    With ``grow`` the figure grows by the subtitle's height, so the map keeps its size.
    """
    import textwrap

    ax = fig.axes[0]
    ax.set_title("", loc="center")
    heading = fig.suptitle(title, fontsize=10)
    lay_out(fig)  # the layout: where and how wide the map is drawn
    box = ax.get_position()
    heading.set_x((box.x0 + box.x1) / 2)
    width = max(40, int(box.width * fig.get_figwidth() * 15))  # characters of 8-point type
    lines = [textwrap.fill(part, width) for part in subtitle.splitlines() if part.strip()]
    text = ax.set_title("\n".join(lines), fontsize=8, color="#333333", loc="left")
    if grow:  # room for the subtitle's lines, so the map keeps its size
        w, h = fig.get_size_inches()
        fig.set_size_inches(
            w, h + text.get_window_extent(fig.canvas.get_renderer()).height / fig.dpi
        )
