"""Picture and statistics commands: ``render``, ``stats``, ``report``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err
from stealthsim.cli.app import load_world as _load_world
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    output_option,
    resolve_format,
)
from stealthsim.cli.text import markup, plain
from stealthsim.errors import StealthsimError


def _load_trajectories(paths: list[Path] | None, world: Any) -> list[Any]:
    from stealthsim.metrics import sample_points
    from stealthsim.trajectory import load_trajectories

    found = []
    for p in paths or []:
        runs = load_trajectories(p)
        for i, run in enumerate(runs):  # a path that cannot be in this world fails here, named
            try:
                sample_points(run.points, world)
            except StealthsimError as exc:
                raise StealthsimError(f"{p}: trajectory {i}: {exc}") from exc
        others = sorted({r.level for r in runs if r.level != world.name})
        if others:
            err.print(  # names and paths from the user's files: plain text, never markup
                f"[yellow]warning[/]: {markup(p)} has paths of level "
                f"{', '.join(markup(o) for o in others)}, measured here on {markup(world.name)}"
            )
        found.extend(runs)
    return found


class _Progress:
    """A rich progress bar on stderr, shown only for long jobs."""

    def __init__(self, label: str, min_total: int = 50) -> None:
        self.label = label
        self.min_total = min_total
        self._bar: Any = None
        self._task: Any = None

    def __call__(self, done: int, total: int) -> None:
        if total < self.min_total:
            return
        if self._bar is None:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

            self._bar = Progress(
                "[progress.description]{task.description}",
                BarColumn(),
                MofNCompleteColumn(),
                TimeRemainingColumn(),
                console=err,
                transient=True,
            )
            self._bar.start()
            self._task = self._bar.add_task(self.label, total=total)
        self._bar.update(self._task, completed=done)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.stop()


_RENDER_LEVEL = typer.Argument(
    ..., help="Level file (.yaml) or compiled world (.npz).", show_default=False
)
_RENDER_OUTPUT = output_option("Picture to write (default NAME.png; none with only --animate).")
_RENDER_T = typer.Option(
    None,
    "--t",
    help="Show the seen cells and enemies at this step "
    "(default: how often each cell is seen over the horizon).",
)
_RENDER_TRAJECTORY = typer.Option(
    None,
    "--trajectory",
    help="Trajectory file to overlay: a trajectory JSON, trajectories.json or compare.json "
    "(repeatable).",
)
_RENDER_HEATMAP = typer.Option(
    None,
    "--heatmap",
    help="Trajectory JSON of many runs: draw where they went "
    "and where they were caught, one panel per method (repeatable).",
)
_RENDER_ANIMATE = typer.Option(
    None,
    "--animate",
    help="Also write an animation (.gif, or .mp4 with ffmpeg) of the level and the trajectories.",
)
_RENDER_FMT = typer.Option(
    None, "--format", help="png, svg or pdf (default: from the file name, else png)."
)
_RENDER_DPI = typer.Option(150, "--dpi", help="Resolution of the picture (20..1200).")
_RENDER_FPS = typer.Option(10.0, "--fps", help="Animation frames per second.")


@app.command()
def render(
    level: Path = _RENDER_LEVEL,
    output: Path = _RENDER_OUTPUT,
    t: int = _RENDER_T,
    trajectory: list[Path] = _RENDER_TRAJECTORY,
    heatmap: list[Path] = _RENDER_HEATMAP,
    animate: Path = _RENDER_ANIMATE,
    fmt: str = _RENDER_FMT,
    dpi: int = _RENDER_DPI,
    fps: float = _RENDER_FPS,
) -> None:
    """Draw a level (walls, seen cells, cameras, guard routes, start, goal) with paths on top."""
    from stealthsim import render as r
    from stealthsim.api.pictures import check_picture_options, picture_target
    from stealthsim.io import refuse_inputs_as_outputs

    # checked here rather than by click, so a bad value is a one-line user error (exit 2)
    fmt = check_picture_options(fmt, t, dpi)
    if animate is not None:  # before the still is drawn: a bad film name fails with nothing written
        r.check_animation(animate, fps)
    refuse_inputs_as_outputs(
        [("-o", output), ("--animate", animate)], [level, *(trajectory or []), *(heatmap or [])]
    )
    world = _load_world(level)
    paths = _load_trajectories(trajectory, world)
    runs = _load_trajectories(heatmap, world)
    if t is not None and t >= world.horizon:
        err.print(
            f"[yellow]note[/]: t = {t} is beyond the horizon ({world.horizon}); the "
            "enemies' cycle repeats"
        )
    target = picture_target(output, animate, world.name, fmt)
    if target is not None:
        if runs:
            fig = r.render_heatmap(world, runs, overlay=paths, dpi=dpi)
        else:
            fig = r.render_level(world, t=t, trajectories=paths, dpi=dpi)
        _mark_methods(fig, world, paths)
        r.save_figure(fig, target, format=fmt, dpi=dpi)
        err.print(f"wrote {target}")
    if animate is not None:
        bar = _Progress(f"animating {animate.name}")
        try:
            result = r.animate(world, animate, paths, fps=fps, progress=bar)
        finally:
            bar.close()
        err.print(
            f"wrote {animate}: a {result.duration:.1f} s film, {result.frames} frames at "
            f"{result.fps:g} fps, {result.size[0]}x{result.size[1]} px"
        )


def _mark_methods(fig: Any, world: Any, paths: list[Any]) -> None:
    """Draw and say what each method among ``paths`` adds to its runs (its entry's hooks).

    Its ``draw_paths`` and ``notes``: the first-time player's unfair moments.
    """
    from stealthsim.methods import REGISTRY

    by_method: dict[str, list[Any]] = {}
    for p in paths:
        by_method.setdefault(p.method, []).append(p)
    for name, runs in by_method.items():
        entry = REGISTRY.get(name)
        if entry is None or entry.report_row is None or not (entry.draw_paths or entry.notes):
            continue
        row = entry.report_row(world, runs)
        if entry.draw_paths is not None:
            entry.draw_paths(fig, world, row)
        for line in entry.notes(row) if entry.notes is not None else []:
            err.print(f"{name}: {line.strip()}", highlight=False, soft_wrap=True)


@app.command()
def stats(
    trajectories: list[Path] = typer.Argument(
        ...,
        help="Trajectory files: a trajectory JSON, a list of them (trajectories.json), or a "
        "compare.json (every method's runs).",
        show_default=False,
    ),
    level: Path = typer.Option(
        ..., "--level", "-l", help="The level they ran in (.yaml/.npz).", show_default=False
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Risk metrics (danger, line of sight, near miss, ...) of trajectories of any method.

    The table shows each run, or with many runs each method's means over all its runs; CSV has
    one row per run, JSON both (rows, and by_method with mean_<metric>_all).
    """
    from stealthsim.metrics import METRIC_KEYS, summarize, summarize_runs

    fmt = resolve_format(fmt, as_json)
    world = _load_world(level)
    rows: list[dict[str, Any]] = []
    for path in trajectories:
        runs = _load_trajectories([path], world)  # warns about paths of another level
        for i, tr in enumerate(runs):
            try:
                values = summarize(tr, world)
            except StealthsimError as exc:
                raise StealthsimError(f"{path}: trajectory {i}: {exc}") from exc
            rows.append(
                {
                    "file": str(path),
                    "index": i,
                    "level": tr.level,
                    "method": tr.method,
                    "success": bool(tr.success),
                    "reason": tr.reason,
                    **values,
                }
            )
    methods = list(dict.fromkeys(r["method"] for r in rows))
    by_method = {}
    for m in methods:  # the one summary function, over every run (as the keys say)
        mine = [r for r in rows if r["method"] == m]
        by_method[m] = summarize_runs([r["success"] for r in mine], mine, "all")
    if fmt is Format.json:
        doc = {"level": world.name, "keys": list(METRIC_KEYS), "rows": rows, "by_method": by_method}
        emit(rows, [], fmt, document=doc)
    elif fmt is Format.csv:
        columns = ["file", "index", "level", "method", "success", "reason", *METRIC_KEYS]
        emit(rows, [Column(k, k) for k in columns], fmt)
    else:
        _print_stats_table(world.name, rows, by_method, fmt)


def _print_stats_table(
    name: str, rows: list[dict[str, Any]], by_method: dict[str, Any], fmt: Format
) -> None:
    """Print the stats table: metrics down, runs across.

    A dozen metrics do not fit across a terminal; with many runs, one column per method with its
    means over all its runs.
    """
    from stealthsim.metrics import METRIC_KEYS, summary_key

    def show(v: Any) -> str:
        if v is None:
            return "-"
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    per_run = len(rows) <= 6
    title = f"{name}: {_count(len(rows), 'trajectory', 'trajectories')}" + (
        "" if per_run else " (means over all runs, per method)"
    )
    if per_run:
        heads = [(f"{plain(r['method'])} #{r['index']}\n{plain(r['reason'])}", r, "") for r in rows]
    else:
        heads = [
            (
                f"{plain(m)}\n{_count(v['runs'], 'run')}, "
                f"{100 * (v['success_rate'] or 0):.0f}% goal",
                v,
                "all",
            )
            for m, v in by_method.items()
        ]
    table = []
    for k in METRIC_KEYS:
        row = {"metric": k if per_run else f"{k} (all)"}
        for i, (_, values, over) in enumerate(heads):
            row[f"c{i}"] = values[summary_key(k, over) if over else k]
        table.append(row)
    columns = [Column("metric", "metric", justify="left")]
    columns += [Column(f"c{i}", head, show=show) for i, (head, _, _) in enumerate(heads)]
    emit(table, columns, fmt, title=title)
    if not per_run:
        err.print("per-run values: --format csv or --json")


def _count(n: int, word: str, plural: str | None = None) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {plural or word + 's'}"


@app.command()
def report(
    level: Path = typer.Argument(
        ..., help="Level file (.yaml) or compiled world (.npz).", show_default=False
    ),
    out_dir: Path = out_dir_option("Folder for index.html and its files.", required=True),
    trajectory: list[Path] = typer.Option(
        None,
        "--trajectory",
        help="Trajectory file to include: a trajectory JSON, trajectories.json or compare.json "
        "(repeatable).",
    ),
    planners: bool = typer.Option(
        True, "--planners/--no-planners", help="Run the exact search and a few RRT runs too."
    ),
    rrt_runs: int = typer.Option(5, "--rrt-runs", help="RRT runs (seeds 0..N-1)."),
    firsttime: bool = typer.Option(
        False,
        "--firsttime",
        help="Play the first-time player at 10 entry phases too: fair phases, unfair moments.",
    ),
    qcon: bool = typer.Option(
        False, "--qcon", help="Replay the shipped first-time QCON model at 10 entry phases too."
    ),
    animation: bool = typer.Option(
        True, "--animation/--no-animation", help="Embed an animation of one run per method."
    ),
) -> None:
    """Write a self-contained HTML report: level, paths and metrics per method, heatmap, film."""
    from stealthsim.api.reporting import report_level

    if rrt_runs < 0:
        raise StealthsimError(f"--rrt-runs must be >= 0, got {rrt_runs}")
    world = _load_world(level)
    paths = _load_trajectories(trajectory, world)
    notes = []
    if paths:
        notes.append(f"{len(paths)} path(s) from {', '.join(str(p) for p in trajectory or [])}.")
    show = _ReportProgress()
    try:
        page, n_paths = report_level(
            world,
            out_dir,
            paths,
            planners=planners,
            rrt_runs=rrt_runs,
            methods=[m for m, on in (("firsttime", firsttime), ("qcon", qcon)) if on],
            notes=notes,
            animation=animation,
            progress=show,
        )
    finally:
        show.close()
    err.print(
        f"wrote {markup(page)} ({page.stat().st_size / 1e6:.1f} MB, {n_paths} paths)",
        soft_wrap=True,
    )


class _ReportProgress:
    """The report's progress: a status while a method runs, a bar while the film is drawn."""

    def __init__(self) -> None:
        self.status: Any = None
        self.bar = _Progress("animating", min_total=50)

    def __call__(self, message: dict[str, Any]) -> None:
        if message["event"] == "method":
            self._status(f"{message['method']} x {message['runs']}...")
        elif message["event"] == "render":
            self._status(None)
            if message["stage"] == "animation":
                self.bar(message["done"], message["total"])

    def _status(self, text: str | None) -> None:
        if self.status is not None:
            self.status.stop()
            self.status = None
        if text is not None:
            self.status = err.status(text)
            self.status.start()

    def close(self) -> None:
        """Stop whatever shows."""
        self._status(None)
        self.bar.close()
