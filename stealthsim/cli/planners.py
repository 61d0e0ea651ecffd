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

from stealthsim.cli.app import app, err, out
from stealthsim.cli.app import load_world as _load_world
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    resolve_format,
)
from stealthsim.errors import StealthsimError
from stealthsim.io import write_atomic, write_json
from stealthsim.trajectory import Trajectory, save_trajectories

#: The statistics ``compare`` shows in its table, and their headers (compare.json has them all).
TABLE_STATS = {
    "steps": "steps",
    "path_length": "length, cells",
    "turns": "turns",
    "waits": "waits",
    "danger": "danger",
}

#: What an RRT's ``steps`` is: said next to the number in compare's table and JSON.
RRT_STEPS_NOTE = (
    "arrival time: the RRT samples time up to the horizon, so a path may creep or wait long "
    "before it arrives; path_length is the walk in cells and waits the steps it stands still"
)


def _level_paths(paths: list[Path]) -> list[Path]:
    from stealthsim.level.files import find_level_files

    return find_level_files(paths)


# -- solve --------------------------------------------------------------------------------------


@app.command()
def solve(
    levels: list[Path] = typer.Argument(
        ..., help="Level files, compiled .npz worlds, or folders of levels.", show_default=False
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
    out_dir: Path = out_dir_option(
        "Also write NAME.optimal.json and the safe-region mask NAME.safe.npz per level here."
    ),
    firsttime: bool = typer.Option(
        False,
        "--firsttime",
        help="Also play the first-time player at 10 entry phases: its fair phases beside the "
        "exact search's safe phases, and its unfair moments.",
    ),
) -> None:
    """Exact space-time search: is each level solvable, in how few steps, and by which path.

    JSON is one object per level per line (with the path), the table one row per level.
    """
    from stealthsim.constants import Action
    from stealthsim.planners.search import plan_optimal, safe_region

    fmt = resolve_format(fmt, as_json)
    rows, table = [], []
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
        rows.append(row)
        actions = result.actions or []
        counted = result.solvable
        table.append(
            {
                "level": world.name,
                "solvable": result.solvable,
                "optimal_steps": result.optimal_steps,
                # the same words as the metrics: a turn is on the spot, a wait stands still
                "forward": actions.count(Action.FORWARD) if counted else None,
                "turns": actions.count(Action.LEFT) + actions.count(Action.RIGHT)
                if counted
                else None,
                "waits": actions.count(Action.STAY) if counted else None,
                "horizon": world.horizon,
                "ms": round(seconds * 1000, 1),
            }
        )
        if firsttime:
            from stealthsim.metrics.fairness import fairness_lines, fairness_row

            facts = _firsttime_facts(world)
            row["firsttime"] = facts
            table[-1].update(fairness_row(facts))
            for line in fairness_lines(facts)[1:]:
                err.print(f"{world.name}: {line.strip()}", highlight=False, soft_wrap=True)
    emit(
        table,
        SOLVE_COLUMNS + (FAIRNESS_COLUMNS if firsttime else ()),
        fmt,
        document=rows,
        json_lines=True,
        title="exact space-time search",
    )


def _yes_no(v: Any) -> str:
    return "[green]yes[/]" if v else "[red]no[/]"


SOLVE_COLUMNS = (
    Column("level", "level", justify="left"),
    Column("solvable", "solvable", rich=_yes_no),
    Column("optimal_steps", "optimal steps"),
    Column("forward", "forward"),
    Column("turns", "turns"),
    Column("waits", "waits"),
    Column("horizon", "horizon"),
    Column("ms", "time", show=lambda v: f"{v:.1f} ms"),
)


FAIRNESS_COLUMNS = (
    Column("safe_phases", "safe phases"),
    Column("fair_phases", "fair phases"),
    Column("unfair", "unfair moments"),
)


def _firsttime_facts(world: Any) -> dict[str, Any]:
    """The first-time player's facts at the entry phases of the exact ``safe_phases``."""
    from stealthsim import methods as registry
    from stealthsim.level.expectations import SAFE_PHASE_RUNS

    options = registry.FirstTimeOptions(runs=SAFE_PHASE_RUNS)
    facts = registry.solve("firsttime", world, options).facts
    return {k: facts[k] for k in ("phases", "fair", "entry_safe", "fair_phases", "unfair_moments")}


def _save_safe(fh: Any, safe: Any) -> None:
    import numpy as np

    np.savez_compressed(fh, safe=safe)


# -- compare ------------------------------------------------------------------------------------


@app.command()
def compare(
    level: Path = typer.Argument(
        ..., help="Level file or compiled .npz world.", show_default=False
    ),
    out_dir: Path = out_dir_option(
        "Folder for compare.json, each method's runs (METHOD/trajectories.json) and the pictures.",
        required=True,
    ),
    rrt: bool = typer.Option(False, "--rrt", help="Include the space-time RRT baseline."),
    qcon: bool = typer.Option(True, "--qcon/--no-qcon", help="Include the QCON agent."),
    firsttime: bool = typer.Option(
        False,
        "--firsttime",
        help="Include the first-time player (knows only what it has seen): fair phases and "
        "unfair moments.",
    ),
    model: Path = typer.Option(
        None,
        "--model",
        help="A trained QCON model.npz, or a training folder (every seed's model), to replay: "
        "e.g. DIR/agent of an earlier compare, or the --out of `stealthsim train`.",
    ),
    train_levels: list[Path] = typer.Option(
        None,
        "--train",
        help="Train QCON on these levels or folders first (default: the compared level). The "
        "trained models are cached by the levels' content and the training options, so the "
        "same call trains once; they are also copied to DIR/agent, to replay with --model.",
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
    no_cache: bool = typer.Option(
        False, "--no-cache", help="Train QCON again even when a cached model fits; store nothing."
    ),
    cache_dir: Path = typer.Option(
        Path(".stealthsim-cache"),
        "--cache-dir",
        envvar="STEALTHSIM_CACHE_DIR",
        file_okay=False,
        help="The cache batch uses; trained models go to its models/ folder.",
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Optimal path vs RRT vs QCON on one level: success rates, path statistics, the paths."""
    from stealthsim import methods as registry

    fmt = resolve_format(fmt, as_json)
    if model is not None and train_levels:
        raise StealthsimError("give either --model or --train, not both")
    if model is not None and (seeds is not None or preset is not None):
        raise StealthsimError("--seeds and --preset choose how to train: not with --model")
    if not (rrt or qcon or firsttime):
        raise StealthsimError("nothing to compare with: pass --rrt or --firsttime, or keep --qcon")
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
        cache = None if no_cache else cache_dir / "models"
        methods["qcon"] = _run_qcon(
            world, level, model, train_levels, runs, seed, epochs, out_dir, seeds, preset, cache
        )
        timings["qcon"] = time.perf_counter() - t0

    if firsttime:
        t0 = time.perf_counter()
        with err.status(f"first-time player: {runs} entry phases on {world.name}"):
            found = registry.solve("firsttime", world, registry.FirstTimeOptions(runs=runs))
        timings["firsttime"] = time.perf_counter() - t0
        methods["firsttime"] = {**_method_entry(world, found.trajectories), **found.facts}

    for name, seconds in timings.items():
        methods[name]["seconds"] = round(seconds, 4)
    if "rrt" in methods:
        methods["rrt"]["steps_are"] = RRT_STEPS_NOTE
    for name, entry in methods.items():  # each method's runs, for render, stats and report
        save_trajectories(
            out_dir / name / "trajectories.json",
            [
                Trajectory.from_dict({k: v for k, v in r.items() if k != "metrics"})
                for r in entry["trajectories"]
            ],
        )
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
    _print_compare_table(world.name, search.facts, methods, fmt, report)
    err.print(
        f"wrote {out_dir / 'compare.json'} and {', '.join(f'{m}/' for m in methods)} "
        f"(trajectories.json) in {out_dir}",
        highlight=False,
        soft_wrap=True,
    )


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
    cache: Path | None = None,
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
        cached = _train_cached(paths, source_path, seed, seeds, preset, epochs, cache)
        source = {"model": str(source_path), "trained_on": [str(p) for p in paths]}
        if cached:
            source["cached"] = True
    models = load_models(source_path)
    options = registry.QconOptions(models=tuple(m for _, m in models), runs=runs)
    replays = registry.solve("qcon", world, options)
    entry = _method_entry(world, replays.trajectories)
    entry["success"] = success_summary(replays.facts["outcomes"], replays.facts["entry_safe"])
    entry["models"] = [{"seed": int(m.config.seed), "model": str(f)} for f, m in models]
    entry.update(source)
    return entry


def _train_cached(
    paths: list[Path],
    out: Path,
    seed: int,
    seeds: int | None,
    preset: str | None,
    epochs: int | None,
    cache: Path | None,
) -> bool:
    """Train into ``out``, or copy the models an identical earlier call trained; True if cached.

    The key is the training levels' bytes, the training options, the version and the code
    (:func:`~stealthsim.batch.code_fingerprint`): the same seeds train the same models, so a
    cached model is the one this call would train.
    """
    import hashlib
    import shutil
    import tempfile

    import stealthsim
    from stealthsim.batch.cache import code_fingerprint

    if cache is None:
        _train_qcon(paths, out, seed, seeds, preset, epochs)
        return False
    digest = hashlib.sha256()
    for p in paths:
        digest.update(hashlib.sha256(p.read_bytes()).digest())
    options = {"seed": seed, "seeds": seeds, "preset": preset, "epochs": epochs}
    digest.update(json.dumps(options, sort_keys=True).encode())
    digest.update(f"{stealthsim.__version__}\0{code_fingerprint()}".encode())
    entry = cache / digest.hexdigest()[:32]
    hit = (entry / "summary.json").is_file()
    if hit:
        err.print(f"QCON: the models trained earlier on these levels ({entry})", highlight=False)
    else:
        cache.mkdir(parents=True, exist_ok=True)
        scratch = Path(tempfile.mkdtemp(prefix=".training-", dir=cache))
        try:
            _train_qcon(paths, scratch, seed, seeds, preset, epochs)
            try:
                scratch.rename(entry)  # atomic: a cache entry is whole or absent
            except OSError:  # another call stored the same entry first
                pass
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    shutil.copytree(entry, out, dirs_exist_ok=True)
    return hit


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
    name: str,
    search: dict[str, Any],
    methods: dict[str, dict[str, Any]],
    fmt: Format,
    report: dict[str, Any],
) -> None:
    """One row per method; the means are over its successful runs, as the headers say."""
    from stealthsim.metrics import summary_key

    title = f"{name}: " + (
        f"solvable in {search['optimal_steps']} steps" if search["solvable"] else "not solvable"
    )
    rows = []
    for method, entry in methods.items():
        row: dict[str, Any] = {
            "method": method,
            "runs": entry["runs"],
            "success_rate": entry["success_rate"],
            "success": _success_cell(entry),
        }
        for k in TABLE_STATS:
            row[summary_key(k, "success")] = entry.get(summary_key(k, "success"))
        row["steps_are"] = "arrival time" if method == "rrt" else "steps walked"
        row["seconds"] = entry.get("seconds", 0.0)
        rows.append(row)
    columns = [
        Column("method", "method", justify="left"),
        Column("runs", "runs"),
        Column("success", "success"),
        Column(
            summary_key("steps", "success"),
            "steps (successes)",
            show=lambda v: "-" if v is None else f"{v:.3g}",
        ),
        Column("steps_are", "steps are", justify="left"),
        *(
            Column(summary_key(k, "success"), f"{header} (successes)")
            for k, header in TABLE_STATS.items()
            if k != "steps"
        ),
        Column("seconds", "time", show=lambda v: f"{v:.2f}s"),
    ]
    caption = "means over each method's successful runs"
    if "rrt" in methods:
        caption += "; rrt's steps are its arrival time (compare.json: steps_are)"
    if fmt is Format.csv:  # the success rate as a number, beside the text with its interval
        columns.insert(3, Column("success_rate", "success_rate"))
    emit(rows, columns, fmt, document=report, title=title, caption=caption)
    if fmt is Format.table and "firsttime" in methods:
        from stealthsim.metrics.fairness import fairness_lines

        for line in fairness_lines(methods["firsttime"]):
            out.print(f"firsttime: {line}", soft_wrap=True, markup=False, highlight=False)
    if fmt is Format.table and "success" in methods.get("qcon", {}):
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
    """Save the paths of the methods, like the paper's Fig. 9; return the files by method.

    One picture with one run of each (its median-length success, else its median-length
    failure), ``compare.png`` under ``"all"``, and one per method with every run,
    ``compare-<method>.png``; none when no method has a run.
    """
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
        if methods[method].get("unfair_moments"):
            from stealthsim.render.unfair import mark_unfair

            mark_unfair(fig, world, methods[method]["unfair_moments"])
        files[method] = render.save_figure(fig, out_dir / f"compare-{method}.png").name
    return files
