"""Picture and statistics commands: ``render``, ``stats``, ``report``."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err, out, print_table
from stealthsim.cli.app import load_world as _load_world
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
            err.print(
                f"[yellow]warning[/]: {p} has paths of level {', '.join(others)}, "
                f"measured here on {world.name}"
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


@app.command()
def render(
    level: Path = typer.Argument(
        ..., help="Level file (.yaml) or compiled world (.npz).", show_default=False
    ),
    output: Path = typer.Option(
        None,
        "--output",
        "-o",
        help="Picture to write (default NAME.png; none with only --animate).",
    ),
    t: int = typer.Option(
        None,
        "--t",
        help="Show the seen cells and enemies at this step "
        "(default: how often each cell is seen over the horizon).",
    ),
    trajectory: list[Path] = typer.Option(
        None, "--trajectory", help="Trajectory JSON to overlay (repeatable)."
    ),
    heatmap: list[Path] = typer.Option(
        None,
        "--heatmap",
        help="Trajectory JSON of many runs: draw where they went "
        "and where they were caught, one panel per method (repeatable).",
    ),
    animate: Path = typer.Option(
        None,
        "--animate",
        help="Also write an animation (.gif, or "
        ".mp4 with ffmpeg) of the level and the trajectories.",
    ),
    fmt: str = typer.Option(
        None, "--format", help="png, svg or pdf (default: from the file name, else png)."
    ),
    dpi: int = typer.Option(150, "--dpi", help="Resolution of the picture (20..1200)."),
    fps: float = typer.Option(10.0, "--fps", help="Animation frames per second."),
) -> None:
    """Draw a level (walls, seen cells, cameras, guard routes, start, goal) with paths on top."""
    from stealthsim import render as r

    # checked here rather than by click, so a bad value is a one-line user error (exit 2)
    if fmt is not None:
        fmt = fmt.lower().lstrip(".")
        if fmt not in r.FORMATS:
            raise StealthsimError(f"--format must be png, svg or pdf, not {fmt!r}")
    if t is not None and t < 0:
        raise StealthsimError(f"--t must be a step >= 0, got {t}")
    if not 20 <= dpi <= 1200:
        raise StealthsimError(f"--dpi must be within 20..1200, got {dpi}")
    world = _load_world(level)
    paths = _load_trajectories(trajectory, world)
    runs = _load_trajectories(heatmap, world)
    if t is not None and t >= world.horizon:
        err.print(
            f"[yellow]note[/]: t = {t} is beyond the horizon ({world.horizon}); the "
            "enemies' cycle repeats"
        )
    target = output
    if target is None and animate is None:
        target = Path(f"{world.name}.{fmt or 'png'}")
    if target is not None:
        suffix = target.suffix.lstrip(".").lower()
        if fmt and suffix and suffix != fmt:
            raise StealthsimError(f"{target}: the name says .{suffix} but --format is {fmt}")
        if not suffix:
            target = target.with_suffix(f".{fmt or 'png'}")
        elif suffix not in r.FORMATS:
            raise StealthsimError(f"{target}: pictures are .png, .svg or .pdf")
        if runs:
            fig = r.render_heatmap(world, runs, overlay=paths, dpi=dpi)
        else:
            fig = r.render_level(world, t=t, trajectories=paths, dpi=dpi)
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


@app.command()
def stats(
    trajectories: list[Path] = typer.Argument(
        ..., help="Trajectory JSON files.", show_default=False
    ),
    level: Path = typer.Option(
        ..., "--level", "-l", help="The level they ran in (.yaml/.npz).", show_default=False
    ),
    as_json: bool = typer.Option(False, "--json", help="Print JSON on stdout."),
    csv_path: Path = typer.Option(None, "--csv", help="Write one CSV row per trajectory."),
) -> None:
    """Risk metrics (danger, line of sight, near miss, ...) of trajectories of any method."""
    from stealthsim.io import write_text
    from stealthsim.metrics import METRIC_KEYS, mean_rows, summarize

    if as_json and csv_path is not None:
        raise StealthsimError("choose one of --json or --csv")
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
    by_method = {
        m: mean_rows(
            [r for r in rows if r["method"] == m], [r["success"] for r in rows if r["method"] == m]
        )
        for m in methods
    }
    if as_json:
        doc = {"level": world.name, "keys": list(METRIC_KEYS), "rows": rows, "by_method": by_method}
        out.print(json.dumps(doc, indent=2, allow_nan=False), markup=False, highlight=False)
        return
    if csv_path is not None:
        buf = io.StringIO()
        columns = ["file", "index", "level", "method", "success", "reason", *METRIC_KEYS]
        writer = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: ("" if r[k] is None else r[k]) for k in columns})
        write_text(csv_path, buf.getvalue())
        err.print(f"wrote {csv_path}: {len(rows)} rows")
        return
    _print_table(world.name, rows, by_method)


def _print_table(name: str, rows: list[dict[str, Any]], by_method: dict[str, Any]) -> None:
    """Metrics down, runs across (a dozen metrics do not fit across a terminal); with many runs,
    one column per method with its means."""
    from rich.table import Table

    from stealthsim.metrics import METRIC_KEYS

    def cell(v: Any) -> str:
        if v is None:
            return "-"
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    per_run = len(rows) <= 6
    title = f"{name}: {len(rows)} trajectories" + ("" if per_run else " (means per method)")
    table = Table(title=title, header_style="bold")
    table.add_column("metric")
    if per_run:
        columns = [(f"{r['method']} #{r['index']}\n{r['reason']}", r) for r in rows]
    else:
        columns = [
            (f"{m}\n{v['runs']} runs, {100 * (v['success_rate'] or 0):.0f}% goal", v)
            for m, v in by_method.items()
        ]
    for header, _ in columns:
        table.add_column(header, justify="right")
    for k in METRIC_KEYS:
        table.add_row(k, *(cell(values[k]) for _, values in columns))
    print_table(table)
    if not per_run:
        err.print("per-run values: --json or --csv FILE")


@app.command()
def report(
    level: Path = typer.Argument(
        ..., help="Level file (.yaml) or compiled world (.npz).", show_default=False
    ),
    out_dir: Path = typer.Option(
        ..., "--out", help="Folder for index.html and its files.", show_default=False
    ),
    trajectory: list[Path] = typer.Option(
        None, "--trajectory", help="Trajectory JSON to include (repeatable)."
    ),
    planners: bool = typer.Option(
        True, "--planners/--no-planners", help="Run the exact search and a few RRT runs too."
    ),
    rrt_runs: int = typer.Option(5, "--rrt-runs", help="RRT runs (seeds 0..N-1)."),
    animation: bool = typer.Option(
        True, "--animation/--no-animation", help="Embed an animation of one run per method."
    ),
) -> None:
    """Write a self-contained HTML report: level, paths and metrics per method, heatmap, film."""
    from stealthsim.report import write_report

    if rrt_runs < 0:
        raise StealthsimError(f"--rrt-runs must be >= 0, got {rrt_runs}")
    world = _load_world(level)
    paths = _load_trajectories(trajectory, world)
    notes = []
    if paths:
        notes.append(f"{len(paths)} path(s) from {', '.join(str(p) for p in trajectory or [])}.")
    if planners:
        found, note = _plan(world, rrt_runs)
        paths = found + paths
        notes.extend(note)
    bar = _Progress("animating", min_total=50)
    try:
        page = write_report(
            world,
            out_dir,
            paths,
            notes=notes,
            animation=animation,
            progress=lambda stage, d, n: bar(d, n) if stage == "animation" else None,
        )
    finally:
        bar.close()
    err.print(f"wrote {page} ({page.stat().st_size / 1e6:.1f} MB, {len(paths)} paths)")


def _plan(world: Any, rrt_runs: int) -> tuple[list[Any], list[str]]:
    """The exact search's optimal path and ``rrt_runs`` RRT paths, with a note on each."""
    from stealthsim import methods

    found: list[Any] = []
    notes: list[str] = []
    with err.status("exact search..."):
        result = methods.solve("optimal", world)
    if result.facts["solvable"]:
        found.extend(result.trajectories)
        steps = result.facts["optimal_steps"]
        notes.append(f"Exact search: solvable, earliest arrival at step {steps}.")
    else:
        notes.append(f"Exact search: no path reaches the goal within {world.horizon} steps.")
    if rrt_runs > 0:
        with err.status(f"RRT x {rrt_runs}..."):
            runs = methods.run("rrt", world, methods.RrtOptions(runs=rrt_runs, seed=0))
        wins = sum(r.success for r in runs)
        found.extend(runs)
        notes.append(f"RRT: {wins} of {rrt_runs} runs (seeds 0..{rrt_runs - 1}) reached the goal.")
    return found, notes
