"""Planner commands: ``solve`` (exact space-time search) and ``compare`` (optimal vs RRT vs QCON).

Parsing and printing only; the work is in :mod:`stealthsim.planners`, the agent, the metrics and
the render modules. ``--json`` output goes to stdout one object per line; tables go to stderr.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err, out, print_table
from stealthsim.cli.app import load_world as _load_world
from stealthsim.errors import StealthsimError
from stealthsim.io import write_atomic, write_json
from stealthsim.trajectory import Trajectory

#: The statistics ``compare`` shows in its table (compare.json has every metric).
TABLE_STATS = {
    "steps": "steps",
    "path_length": "length",
    "action_changes": "changes",
    "still_steps": "still",
    "danger": "danger",
}


def _level_paths(paths: list[Path]) -> list[Path]:
    from stealthsim.level.files import find_level_files

    return find_level_files(paths)


# -- solve --------------------------------------------------------------------------------------


@app.command()
def solve(
    levels: list[Path] = typer.Argument(
        ..., help="Level files, compiled .npz worlds, or folders of levels.", show_default=False
    ),
    as_json: bool = typer.Option(
        False, "--json", help="One JSON object per level per line on stdout instead of a table."
    ),
    out_dir: Path = typer.Option(
        None,
        "--out",
        help="Also write NAME.optimal.json and the safe-region mask NAME.safe.npz per level here.",
    ),
) -> None:
    """Exact space-time search: is each level solvable, in how few steps, and by which path."""
    from stealthsim.planners.search import plan_optimal, safe_region

    rows = []
    for path in _level_paths(levels):
        world = _load_world(path)
        t0 = time.perf_counter()
        result = plan_optimal(world)
        seconds = time.perf_counter() - t0
        trajectory = result.to_trajectory(world.name)
        row: dict[str, Any] = {
            "level": world.name,
            "file": str(path),
            "solvable": result.solvable,
            "optimal_steps": result.optimal_steps,
            "horizon": world.horizon,
            "trajectory": trajectory.to_dict(),
        }
        if out_dir is not None:
            safe = safe_region(world)
            trajectory.save(out_dir / f"{world.name}.optimal.json")
            safe_path = out_dir / f"{world.name}.safe.npz"
            write_atomic(safe_path, lambda fh, s=safe: _save_safe(fh, s))
            row["safe_region"] = str(safe_path)
            row["safe_cells_at_start"] = int(safe[0].sum())
        if as_json:
            out.print(json.dumps(row, allow_nan=False), markup=False, highlight=False, emoji=False)
        rows.append((row, result, seconds))
    if not as_json:
        _print_solve_table(rows)


def _save_safe(fh: Any, safe: Any) -> None:
    import numpy as np

    np.savez_compressed(fh, safe=safe)


def _print_solve_table(rows: list[tuple[dict[str, Any], Any, float]]) -> None:
    from rich.table import Table

    from stealthsim.constants import Action

    table = Table(title="exact space-time search")
    for col in (
        "level",
        "solvable",
        "optimal steps",
        "forward",
        "turns",
        "stay",
        "horizon",
        "time",
    ):
        table.add_column(col, justify="left" if col == "level" else "right")
    for row, result, seconds in rows:
        actions = result.actions or []
        counts = [
            str(actions.count(Action.FORWARD)),
            str(actions.count(Action.LEFT) + actions.count(Action.RIGHT)),
            str(actions.count(Action.STAY)),
        ]
        table.add_row(
            row["level"],
            "[green]yes[/]" if result.solvable else "[red]no[/]",
            "-" if result.optimal_steps is None else str(result.optimal_steps),
            *(counts if result.solvable else ["-"] * 3),
            str(row["horizon"]),
            f"{seconds * 1000:.1f} ms",
        )
    print_table(table)


# -- compare ------------------------------------------------------------------------------------


@app.command()
def compare(
    level: Path = typer.Argument(
        ..., help="Level file or compiled .npz world.", show_default=False
    ),
    out_dir: Path = typer.Option(..., "--out", help="Folder for compare.json and the pictures."),
    rrt: bool = typer.Option(False, "--rrt", help="Include the space-time RRT baseline."),
    qcon: bool = typer.Option(True, "--qcon/--no-qcon", help="Include the QCON agent."),
    model: Path = typer.Option(
        None,
        "--model",
        help="A trained QCON model.npz, or a training folder (every seed's model), to replay.",
    ),
    train_levels: list[Path] = typer.Option(
        None,
        "--train",
        help="Train QCON on these levels or folders first (default: the compared level).",
    ),
    seeds: int = typer.Option(
        None,
        "--seeds",
        min=1,
        max=1000,
        help="QCON training seeds S .. S+K-1 when training (default 2).",
        show_default=False,
    ),
    preset: str = typer.Option(
        None,
        "--preset",
        help="QCON training preset: player (default) or paper.",
        show_default=False,
    ),
    runs: int = typer.Option(
        10, "--runs", min=1, help="Runs per method (RRT seeds, QCON replays)."
    ),
    seed: int = typer.Option(
        0, "--seed", min=0, help="RRT runs use seeds S .. S+N-1; QCON trains seeds S .. S+K-1."
    ),
    iterations: int = typer.Option(
        None,
        "--iterations",
        help="RRT samples per run (default: the planner's own, 100,000).",
        show_default=False,
    ),
    goal_bias: float = typer.Option(
        None,
        "--goal-bias",
        help="RRT goal-sample probability (default: the planner's own, 0.05).",
        show_default=False,
    ),
    max_speed: float = typer.Option(
        None,
        "--max-speed",
        help="RRT maximum speed, cells per step (default: the planner's own, 1).",
        show_default=False,
    ),
    extend: float = typer.Option(
        None, "--extend", help="RRT: extend at most this many steps instead of connecting."
    ),
    epochs: int = typer.Option(None, "--epochs", help="QCON training epochs (when training)."),
    plot: bool = typer.Option(
        True, "--plot/--no-plot", help="Write compare.png and one compare-METHOD.png per method."
    ),
) -> None:
    """Optimal path vs RRT vs QCON on one level: success rates, path statistics, the paths."""
    from stealthsim import methods as registry

    if model is not None and train_levels:
        raise StealthsimError("give either --model or --train, not both")
    if model is not None and (seeds is not None or preset is not None):
        raise StealthsimError("--seeds and --preset choose how to train: not with --model")
    if not (rrt or qcon):
        raise StealthsimError("nothing to compare with: pass --rrt, or keep --qcon")
    chosen = {"iterations": iterations, "goal_bias": goal_bias, "max_speed": max_speed}
    rrt_options = registry.RrtOptions(
        runs=runs, seed=seed, extend=extend, **{k: v for k, v in chosen.items() if v is not None}
    )
    world = _load_world(level)
    methods: dict[str, dict[str, Any]] = {}
    timings: dict[str, float] = {}

    t0 = time.perf_counter()
    search = registry.solve("optimal", world)
    timings["optimal"] = time.perf_counter() - t0
    methods["optimal"] = _method_entry(world, search.trajectories)

    if rrt:
        rrt_options.validate()
        t0 = time.perf_counter()
        with err.status(f"RRT: {runs} runs on {world.name}"):
            found = registry.solve("rrt", world, rrt_options)
        timings["rrt"] = time.perf_counter() - t0
        methods["rrt"] = _method_entry(world, found.trajectories)
        methods["rrt"]["seeds"] = found.facts["seeds"]
        methods["rrt"]["config"] = asdict(rrt_options.config())

    if qcon:
        t0 = time.perf_counter()
        methods["qcon"] = _run_qcon(
            world, level, model, train_levels, runs, seed, epochs, out_dir, seeds, preset
        )
        timings["qcon"] = time.perf_counter() - t0

    for name, seconds in timings.items():
        methods[name]["seconds"] = round(seconds, 4)
    report: dict[str, Any] = {
        "level": world.name,
        "file": str(level),
        "solvable": search.facts["solvable"],
        "optimal_steps": search.facts["optimal_steps"],
        "methods": methods,
    }
    if plot:
        with err.status("drawing the paths"):
            report["plots"] = _plot(world, methods, out_dir)
    write_json(out_dir / "compare.json", report)
    _print_compare_table(world.name, search.facts, methods)
    err.print(f"wrote {out_dir / 'compare.json'}")


def _run_qcon(
    world: Any,
    level: Path,
    model_path: Path | None,
    train_levels: list[Path] | None,
    runs: int,
    seed: int,
    epochs: int | None,
    out_dir: Path,
    seeds: int | None,
    preset: str | None,
) -> dict[str, Any]:
    """Replay the QCON agent (training it first, over seeds, when no model is given).

    The entry holds every seed's runs (``seed`` in each trajectory) and ``success``, the success
    over seeds and entry phases with its interval and over the phases where the start is safe.
    """
    from stealthsim import methods as registry
    from stealthsim.agent.seeds import load_models
    from stealthsim.intervals import success_summary

    if model_path is not None:
        source_path = model_path
        source: dict[str, Any] = {"model": str(model_path)}
    else:
        paths = _level_paths(list(train_levels)) if train_levels else [level]
        source_path = out_dir / "agent"
        _train_qcon(paths, source_path, seed, seeds, preset, epochs)
        source = {"model": str(source_path), "trained_on": [str(p) for p in paths]}
    models = load_models(source_path)
    options = registry.QconOptions(models=tuple(m for _, m in models), runs=runs)
    replays = registry.solve("qcon", world, options)
    entry = _method_entry(world, replays.trajectories)
    entry["success"] = success_summary(replays.facts["outcomes"], replays.facts["entry_safe"])
    entry["models"] = [{"seed": int(m.config.seed), "model": str(f)} for f, m in models]
    entry.update(source)
    return entry


def _train_qcon(
    paths: list[Path],
    out: Path,
    seed: int,
    seeds: int | None,
    preset: str | None,
    epochs: int | None,
) -> None:
    """Train seeds ``seed .. seed+K-1`` on ``paths`` into the training folder ``out``."""
    from stealthsim.agent.presets import DEFAULT_PRESET, DEFAULT_SEEDS, preset_config
    from stealthsim.agent.seeds import train_seeds
    from stealthsim.batch import default_workers, make_executor

    k = DEFAULT_SEEDS if seeds is None else seeds
    worlds = [_load_world(p) for p in paths]
    configs = [
        preset_config(preset or DEFAULT_PRESET, epochs=epochs, seed=seed + i) for i in range(k)
    ]
    for c in configs:
        c.validate()
    names = ", ".join(w.name for w in worlds)
    what = "1 seed" if k == 1 else f"{k} seeds"
    done: dict[int, int] = {c.seed: 0 for c in configs}
    with (
        err.status(f"training QCON ({what}) on {names}") as status,
        make_executor(workers=min(k, default_workers())) as executor,
    ):

        def progress(message: dict[str, Any]) -> None:
            done[message["seed"]] = message["epoch"]
            epochs_done = " ".join(f"{e}/{configs[0].epochs}" for e in done.values())
            status.update(
                f"training QCON ({what}) on {names}: epochs {epochs_done}, "
                f"reached (failures forgiven) {message['reached'] * 100:.0f}%"
            )

        train_seeds(worlds, configs, out, executor, progress=progress)


def _method_entry(world: Any, trajectories: list[Trajectory]) -> dict[str, Any]:
    """``runs``, ``success_rate``, metric means and every trajectory with its own metrics.

    The means come from :func:`stealthsim.metrics.summarize_runs` twice, named by what they
    average: ``mean_<metric>_all`` over every run and ``mean_<metric>_success`` over the
    successful ones (steps to goal means something only there). RRT rows also count their
    straight ``segments``, the paper's "it chose only three actions".
    """
    from stealthsim.metrics import METRIC_KEYS, summarize, summarize_runs

    rows, metrics, successes = [], [], []
    for trajectory in trajectories:
        summary = summarize(trajectory, world)
        if trajectory.actions is None:
            summary["segments"] = max(len(trajectory.points) - 1, 0)
        record = trajectory.to_dict()
        record["metrics"] = summary
        rows.append(record)
        metrics.append(summary)
        successes.append(bool(trajectory.success))
    keys = [*METRIC_KEYS, *(["segments"] if any("segments" in m for m in metrics) else [])]
    every = summarize_runs(successes, metrics, "all", keys=keys)
    ok = summarize_runs(successes, metrics, "success", keys=keys)
    entry: dict[str, Any] = {
        "runs": every["runs"],
        "successes": every["successes"],
        "success_rate": every["success_rate"] if rows else 0.0,
    }
    entry.update({k: v for k, v in every.items() if k.startswith("mean_")})
    entry.update({k: v for k, v in ok.items() if k.startswith("mean_")})
    entry["trajectories"] = rows
    return entry


def _print_compare_table(
    name: str, search: dict[str, Any], methods: dict[str, dict[str, Any]]
) -> None:
    from rich.table import Table

    from stealthsim.metrics import summary_key

    title = f"{name}: " + (
        f"solvable in {search['optimal_steps']} steps" if search["solvable"] else "not solvable"
    )
    table = Table(title=title, caption="means over the successful runs")
    table.add_column("method")
    for col in ("runs", "success", *TABLE_STATS.values(), "time"):
        table.add_column(col, justify="right")
    for method, entry in methods.items():
        means = [entry.get(summary_key(k, "success")) for k in TABLE_STATS]
        cells = [f"{v:.3g}" if v is not None else "-" for v in means]
        table.add_row(
            method,
            str(entry["runs"]),
            _success_cell(entry),
            *cells,
            f"{entry.get('seconds', 0.0):.2f}s",
        )
    print_table(table)
    if "success" in methods.get("qcon", {}):
        from stealthsim.intervals import format_success

        out.print(
            f"qcon: {format_success(methods['qcon']['success'])}",
            soft_wrap=True,
            markup=False,
            highlight=False,
        )


def _success_cell(entry: dict[str, Any]) -> str:
    """The success rate; for QCON with its 95 % interval over seeds (or "1 seed")."""
    rate = f"{entry['success_rate'] * 100:.0f}%"
    summary = entry.get("success")
    if summary is None:
        return rate
    lo, hi = summary["interval"]
    label = "1 seed" if summary["single_seed"] else f"{summary['seeds']} seeds"
    return f"{summary['success_rate'] * 100:.0f}% [{lo * 100:.0f}–{hi * 100:.0f}%] {label}"


def _plot(world: Any, methods: dict[str, dict[str, Any]], out_dir: Path) -> dict[str, str]:
    """The paths of the methods, like the paper's Fig. 9: one picture with one run of each
    (its median-length success, else its median-length failure) and one panel per method with
    every run."""
    from stealthsim import render

    runs = {
        method: [Trajectory.from_dict(r) for r in entry["trajectories"]]
        for method, entry in methods.items()
        if entry["trajectories"]
    }
    files = {}
    if not runs:
        return files
    fig = render.render_comparison(world, runs)
    files["all"] = render.save_figure(fig, out_dir / "compare.png").name
    for method, trajectories in runs.items():
        fig = render.render_method_runs(world, method, trajectories)
        files[method] = render.save_figure(fig, out_dir / f"compare-{method}.png").name
    return files
