"""``stealthsim train`` and ``stealthsim simulate``: the QCON agent from the command line.

Parse, call :mod:`stealthsim.agent`, write files, print to stderr. Output layout::

    train, one seed:   DIR/model.npz, checkpoint.npz, training.csv, summary.json,
                       learning_curve.png, DIR/<level>/trajectory.json, trajectory.png (phase 0)
    train, K seeds:    DIR/seed-<s>/ ... the same per seed; DIR/summary.json over the seeds
    simulate:          DIR/<level>/trajectory.json (run 0 of the first seed), trajectories.json
                       (every seed's runs), summary.json, trajectories.png

Results are over seeds and entry phases, with a 95 % interval (:mod:`stealthsim.intervals`).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err, load_world
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    resolve_format,
)


def _level_paths(paths: list[Path]) -> list[Path]:
    """Level files and compiled worlds; folders are searched for level files."""
    from stealthsim.level.files import find_level_files

    return find_level_files(list(paths))


def _load_levels(paths: list[Path]) -> list[Any]:
    return [load_world(p) for p in _level_paths(paths)]


def level_summary(
    trajectories: list[Any], level: str, model_path: str | None, safe: Any = None
) -> dict[str, Any]:
    """The per-level summary of greedy runs (``summary.json`` of ``simulate``).

    ``trajectories`` are every seed's runs (``extra["seed"]``, the same entry phases per seed);
    ``runs`` and ``phases`` are per seed, ``success_rate`` is the mean over seeds and phases and
    ``success`` its :func:`~stealthsim.intervals.success_summary` (``safe``: per phase, whether
    the exact search reaches the goal unseen from there).
    """
    from stealthsim.intervals import success_summary
    from stealthsim.metrics import summarize_runs

    by_seed: dict[Any, list[Any]] = {}
    for t in trajectories:
        by_seed.setdefault(t.extra.get("seed"), []).append(t)
    runs = next(iter(by_seed.values()))
    summary = success_summary([[t.success for t in ts] for ts in by_seed.values()], safe)
    means = summarize_runs(
        [t.success for t in trajectories],
        [{"steps": t.steps} for t in trajectories],
        "success",
        keys=["steps"],
    )
    reasons: dict[str, int] = {}
    for t in trajectories:
        reasons[t.reason] = reasons.get(t.reason, 0) + 1
    out: dict[str, Any] = {
        "level": level,
        "method": "qcon",
        "runs": len(runs),
        "success_rate": summary["success_rate"],
        "mean_steps_success": means["mean_steps_success"],
        "reasons": dict(sorted(reasons.items())),
        "phases": [t.extra.get("phase") for t in runs],
        "success": summary,
    }
    if model_path is not None:
        out["model"] = model_path
    return out


def _pct(v: float | None) -> str:
    return "–" if v is None else f"{v * 100:.0f}%"


@app.command("train")
def train_command(
    levels: list[Path] = typer.Argument(
        ...,
        metavar="LEVEL|FOLDER",
        help="Training level files (.yaml), compiled worlds (.npz) or folders of levels, "
        "cycled through.",
    ),
    out: Path = out_dir_option("Output folder.", required=True),
    preset: str = typer.Option(
        None, "--preset", help="Training preset: player (the default) or paper.", show_default=False
    ),
    seeds: int = typer.Option(
        None,
        "--seeds",
        min=1,
        max=1000,
        help="Train this many seeds, S .. S+K-1, in parallel (default 2; 1 with --resume). "
        "Results are reported over seeds.",
        show_default=False,
    ),
    seed: int = typer.Option(0, "--seed", min=0, help="First random seed (same seed, same model)."),
    workers: int = typer.Option(
        None,
        "--workers",
        "-j",
        min=1,
        help="Processes training seeds at once (default: one per seed, at most the CPU count).",
        show_default=False,
    ),
    epochs: int = typer.Option(
        None, "--epochs", min=1, help="Epochs (default: the preset's, player 3000, paper 1000)."
    ),
    time_samples: int = typer.Option(
        None, "--time-samples", min=1, help="Steps per epoch (default scales with the map)."
    ),
    hidden: int = typer.Option(None, "--hidden", min=1, max=4096, help="Hidden units (59)."),
    runs: int = typer.Option(
        10, "--runs", min=1, max=100000, help="Greedy replays per level after training."
    ),
    resume: Path = typer.Option(
        None,
        "--resume",
        help="Continue one seed from its checkpoint.npz with its settings (a larger --epochs "
        "extends it).",
    ),
    checkpoint_every: int = typer.Option(
        100, "--checkpoint-every", min=1, help="Epochs between checkpoints."
    ),
    start: str = typer.Option(
        None,
        "--start",
        help="Model to start from: a model.npz, 'shipped' or 'scratch' (default: practice on one "
        "level starts from the shipped model if installed, else from scratch).",
        show_default=False,
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Train the QCON agent on LEVEL... over seeds and replay it greedily on each level."""
    from stealthsim.agent import TrainConfig, TrainState
    from stealthsim.agent.practice import practice_epochs
    from stealthsim.agent.presets import DEFAULT_PRESET, DEFAULT_SEEDS, preset_config
    from stealthsim.agent.seeds import seed_dir, train_seeds
    from stealthsim.batch import default_workers, make_executor
    from stealthsim.errors import StealthsimError
    from stealthsim.io import make_dirs

    fmt = resolve_format(fmt, as_json)
    if resume is not None and seeds is not None and seeds > 1:
        raise StealthsimError(
            "--resume continues one seed's checkpoint; it cannot be combined with --seeds "
            f"{seeds} (resume each seed's folder on its own)"
        )
    n_seeds = seeds if seeds is not None else (1 if resume is not None else DEFAULT_SEEDS)
    worlds = _load_levels(levels)
    state = TrainState.load(resume) if resume is not None else None
    if state is not None:
        trained_on = state.model.info.get("levels", [])
        if trained_on != [w.name for w in worlds]:
            raise StealthsimError(
                f"{resume}: checkpoint trained on {trained_on}, not {[w.name for w in worlds]}"
            )
        config = TrainConfig(
            **{**state.model.config.__dict__, "epochs": epochs or state.model.config.epochs}
        )
        if config.epochs < state.epoch:  # checked before the progress bar shows
            raise StealthsimError(
                f"{resume}: the checkpoint has done {state.epoch} epochs; "
                f"--epochs {config.epochs} cannot shorten it"
            )
        if preset is not None and preset != getattr(config, "preset", preset):
            raise StealthsimError(
                f"{resume}: the checkpoint was trained with preset {config.preset!r}, "
                f"not {preset!r}"
            )
        # a resumed run continues with the checkpoint's settings; refuse others, never drop them
        asked = {"hidden": hidden, "time_samples": time_samples, "seed": seed or None}
        for name, value in asked.items():
            if value is not None and value != getattr(config, name):
                raise StealthsimError(
                    f"{resume}: the checkpoint was trained with {name.replace('_', ' ')} "
                    f"{getattr(config, name)}, not {value} (a resumed run keeps its settings)"
                )
        configs = [config]
    else:
        epochs = practice_epochs(worlds, preset, epochs, None)  # practice: fewer epochs
        configs = [
            preset_config(
                preset or DEFAULT_PRESET,
                epochs=epochs,
                seed=seed + k,
                time_samples=time_samples,
                hidden=hidden,
            )
            for k in range(n_seeds)
        ]
    for c in configs:
        c.validate()
    make_dirs(out)
    n_workers = min(n_seeds, workers or default_workers())

    progress, bars = _progress_bars(configs, state)
    t0 = time.perf_counter()
    try:
        with progress, make_executor(workers=n_workers) as executor:

            def on_epoch(message: dict[str, Any]) -> None:
                progress.update(
                    bars[message["seed"]],
                    completed=message["epoch"],
                    reached=message["reached"],
                    failures=message["failures"],
                )

            def on_done(summary: dict[str, Any]) -> None:
                task = bars[summary["seed"]]
                progress.update(task, completed=summary["epochs"])

            summary = train_seeds(
                worlds,
                configs,
                out,
                executor,
                runs=runs,
                checkpoint_every=checkpoint_every,
                resume=state,
                progress=on_epoch,
                done=on_done,
                practice=None,  # one level with the player preset: practice
                start=start,
            )
    except KeyboardInterrupt:
        if n_seeds == 1:
            checkpoint = out / "checkpoint.npz"
            err.print(
                f"interrupted: checkpoint written to {checkpoint} "
                f"(continue with --resume {checkpoint})",
                soft_wrap=True,
            )
        else:
            example = out / seed_dir(configs[0].seed)
            err.print(
                f"interrupted: each started seed's last checkpoint is in {out}/seed-<s>/"
                f"checkpoint.npz (continue one with --out {example} --resume "
                f"{example / 'checkpoint.npz'})",
                soft_wrap=True,
            )
        raise
    seconds = time.perf_counter() - t0
    _print_train_summary(summary, out, seconds, n_seeds, fmt)


def _progress_bars(configs: list[Any], state: Any) -> tuple[Any, dict[int, Any]]:
    """A rich progress display with one bar per seed."""
    from rich.progress import (
        BarColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    progress = Progress(
        TextColumn("[bold]{task.description}[/]"),
        BarColumn(bar_width=16),
        TextColumn("epoch {task.completed}/{task.total}"),
        TextColumn("reached (failures forgiven) {task.fields[reached]:.0%}"),
        TextColumn("failures {task.fields[failures]:.1f}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=err,
        transient=False,
    )
    bars = {
        c.seed: progress.add_task(
            "train" if len(configs) == 1 else f"seed {c.seed}",
            total=c.epochs,
            completed=state.epoch if state else 0,
            reached=0.0,
            failures=0.0,
        )
        for c in configs
    }
    return progress, bars


def _print_train_summary(
    summary: dict[str, Any], out: Path, seconds: float, k: int, fmt: Format
) -> None:
    """Notes on the training on stderr; the greedy replay per level as the results table."""
    from stealthsim.agent.practice import seed_lines
    from stealthsim.intervals import format_success

    reached = summary["training_reached_rate"]
    window = summary["training_reached_window"]
    line = (
        f"training (failures forgiven): reached the goal in {_pct(reached)} of the episodes of "
        f"the last {window} epochs"
    )
    if k > 1:
        per_seed = ", ".join(_pct(s["training_reached_rate"]) for s in summary["per_seed"])
        line += f" (mean of {per_seed})"
    err.print(line, highlight=False, soft_wrap=True, markup=False)
    for note in seed_lines(summary):
        err.print(note, highlight=False, soft_wrap=True, markup=False)
    rows = []
    for g in summary["greedy"]:
        row = {
            "level": g["level"],
            "success_rate": g["success"]["success_rate"],
            "success": format_success(g["success"]),
        }
        if k == 1:
            row["phase0"] = f"{g['phase0_reason']} in {g['phase0_steps']} steps"
            row["mean_steps_success"] = g["mean_steps_success"]
        rows.append(row)
    columns = [
        Column("level", "level", justify="left"),
        Column("success_rate", "success", show=_pct),
        Column("success", "over seeds and entry phases", justify="left"),
    ]
    if k == 1:
        columns += [
            Column("mean_steps_success", "steps (successes)"),
            Column("phase0", "phase 0", justify="left"),
        ]
    emit(rows, columns, fmt, document=summary, title="greedy replay after training")
    what = f"{out}/model.npz" if k == 1 else f"{k} models to {out}/seed-*/"
    err.print(
        f"wrote {what} ({summary['agent_steps']:,} agent-steps in {seconds:.1f} s)",
        highlight=False,
        soft_wrap=True,
        markup=False,
    )


@app.command("simulate")
def simulate_command(
    model_path: Path = typer.Argument(
        ...,
        metavar="MODEL",
        help="A trained model.npz, or a training folder (every seed's model is replayed).",
    ),
    levels: list[Path] = typer.Argument(
        ...,
        metavar="LEVEL",
        help="Level files (.yaml), compiled worlds (.npz) or folders of levels to replay on.",
    ),
    out: Path = out_dir_option("Output folder.", required=True),
    runs: int = typer.Option(
        10,
        "--runs",
        min=1,
        max=100000,
        help="Runs per level and seed, entering at phases spread over the enemies' cycle.",
    ),
    max_steps: int = typer.Option(
        None,
        "--max-steps",
        min=1,
        help="Steps before a run times out (default: the level file's horizon).",
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Replay trained models greedily on LEVEL... (runs differ by entry phase and seed)."""
    from rich.markup import escape

    from stealthsim import render
    from stealthsim.agent import entry_phases, simulate
    from stealthsim.agent.seeds import level_dirs, load_models
    from stealthsim.intervals import format_success
    from stealthsim.io import write_json
    from stealthsim.planners.search import entry_safety
    from stealthsim.trajectory import save_trajectories

    fmt = resolve_format(fmt, as_json)
    models = load_models(model_path)
    worlds = _load_levels(levels)
    summaries = []
    for world, sub in zip(worlds, level_dirs([w.name for w in worlds]), strict=True):
        trs = []
        for _, model in models:
            for t in simulate(model, world, runs=runs, max_steps=max_steps):
                t.extra["seed"] = int(model.config.seed)
                trs.append(t)
        safe = entry_safety(world, entry_phases(world, runs), max_steps)
        trs[0].save(out / sub / "trajectory.json")
        save_trajectories(out / sub / "trajectories.json", trs)
        summary = level_summary(trs, world.name, str(model_path), safe)
        summary["models"] = [{"seed": int(m.config.seed), "model": str(f)} for f, m in models]
        write_json(out / sub / "summary.json", summary)
        s = summary["success"]
        runs_text = f"{runs} runs" if s["single_seed"] else f"{s['seeds']} seeds x {runs} runs"
        fig = render.render_level(
            world, None, trs, title=f"{world.name}: {summary['success_rate']:.0%} of {runs_text}"
        )
        render.save_figure(fig, out / sub / "trajectories.png")
        summary["folder"] = str(out / sub)
        summaries.append(summary)
        err.print(f"wrote {escape(str(out / sub))}/", highlight=False, soft_wrap=True)
    rows = [
        {
            "level": m["level"],
            "success_rate": m["success_rate"],
            "success": format_success(m["success"]),
            "mean_steps_success": m["mean_steps_success"],
            "folder": m["folder"],
        }
        for m in summaries
    ]
    columns = [
        Column("level", "level", justify="left"),
        Column("success_rate", "success", show=_pct),
        Column("success", "over seeds and entry phases", justify="left"),
        Column("mean_steps_success", "steps (successes)"),
        Column("folder", "folder", justify="left"),
    ]
    emit(rows, columns, fmt, document=summaries, title="greedy replay")
