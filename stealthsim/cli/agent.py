"""``stealthsim train`` and ``stealthsim simulate``: the QCON agent from the command line.

Parse, call :func:`stealthsim.api.train` or :func:`stealthsim.api.simulate` (which write the
files), print. Output layout::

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

from stealthsim.cli.app import app, err, note_interrupt
from stealthsim.cli.app import out as results
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    resolve_format,
)


def _pct(v: float | None) -> str:
    return "–" if v is None else f"{v * 100:.0f}%"


_TRAIN_LEVELS = typer.Argument(
    ...,
    metavar="LEVEL|FOLDER",
    help="Training level files (.yaml), compiled worlds (.npz) or folders of levels, "
    "cycled through.",
)
_OUT = out_dir_option("Output folder.", required=True)
_PRESET = typer.Option(
    None, "--preset", help="Training preset: player (the default) or paper.", show_default=False
)
_SEEDS = typer.Option(
    None,
    "--seeds",
    min=1,
    max=1000,
    help="Train this many seeds, S .. S+K-1, in parallel (default 2; 1 with --resume). "
    "Results are reported over seeds.",
    show_default=False,
)
_SEED = typer.Option(0, "--seed", min=0, help="First random seed (same seed, same model).")
_WORKERS = typer.Option(
    None,
    "--workers",
    "-j",
    min=1,
    help="Processes training seeds at once (default: one per seed, at most the CPU count).",
    show_default=False,
)
_EPOCHS = typer.Option(
    None, "--epochs", min=1, help="Epochs (default: the preset's, player 3000, paper 1000)."
)
_TIME_SAMPLES = typer.Option(
    None, "--time-samples", min=1, help="Steps per epoch (default scales with the map)."
)
_HIDDEN = typer.Option(None, "--hidden", min=1, max=4096, help="Hidden units (59).")
_TRAIN_RUNS = typer.Option(
    10, "--runs", min=1, max=100000, help="Greedy replays per level after training."
)
_RESUME = typer.Option(
    None,
    "--resume",
    help="Continue one seed from its checkpoint.npz with its settings (a larger --epochs "
    "extends it).",
)
_CHECKPOINT_EVERY = typer.Option(
    100, "--checkpoint-every", min=1, help="Epochs between checkpoints."
)
_START = typer.Option(
    None,
    "--start",
    help="Model to start from: a model.npz, 'shipped' or 'scratch' (default: practice on one "
    "level starts from the shipped model if installed, else from scratch).",
    show_default=False,
)


@app.command("train")
def train_command(
    levels: list[Path] = _TRAIN_LEVELS,
    out: Path = _OUT,
    preset: str = _PRESET,
    seeds: int = _SEEDS,
    seed: int = _SEED,
    workers: int = _WORKERS,
    epochs: int = _EPOCHS,
    time_samples: int = _TIME_SAMPLES,
    hidden: int = _HIDDEN,
    runs: int = _TRAIN_RUNS,
    resume: Path = _RESUME,
    checkpoint_every: int = _CHECKPOINT_EVERY,
    start: str = _START,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Train the QCON agent on LEVEL... over seeds and replay it greedily on each level."""
    from stealthsim.api import train

    fmt = resolve_format(fmt, as_json)
    display = _TrainDisplay()
    try:
        with display:
            summary = train(
                levels,
                out,
                seeds=seeds,
                seed=seed,
                preset=preset,
                epochs=epochs,
                time_samples=time_samples,
                hidden=hidden,
                runs=runs,
                resume=resume,
                checkpoint_every=checkpoint_every,
                workers=workers,
                progress=display,
                start=start,
            )
    except KeyboardInterrupt:
        display.interrupted(out)
        raise
    seconds = time.perf_counter() - display.t0
    _print_train_summary(summary, out, seconds, len(display.configs), fmt)


class _TrainDisplay:
    """The training's progress messages as one rich bar per seed on stderr."""

    def __init__(self) -> None:
        self.progress: Any = None
        self.bars: dict[int, Any] = {}
        self.configs: list[Any] = []
        self.t0 = time.perf_counter()

    def __enter__(self) -> _TrainDisplay:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.progress is not None:
            self.progress.stop()

    def __call__(self, message: dict[str, Any]) -> None:
        event = message["event"]
        if event == "start":  # the options are checked: the bars show from here
            self.configs = message["configs"]
            self.progress, self.bars = _progress_bars(self.configs, message["resume_epoch"])
            self.progress.start()
            self.t0 = time.perf_counter()
        elif event == "epoch":
            self.progress.update(
                self.bars[message["seed"]],
                completed=message["epoch"],
                reached=message["reached"],
                failures=message["failures"],
            )
        elif event == "seed_done":
            summary = message["summary"]
            # the epochs its last attempt ran (practice stops early), not the budget
            ran = (summary.get("epochs_run") or [summary["epochs"]])[-1]
            self.progress.update(self.bars[summary["seed"]], total=ran, completed=ran)

    def interrupted(self, out: Path) -> None:
        """Say where the checkpoints are, after Ctrl-C."""
        from stealthsim.agent.seeds import seed_dir

        if not self.configs:
            return
        if len(self.configs) == 1:
            checkpoint = out / "checkpoint.npz"
            note_interrupt(
                f"interrupted: checkpoint written to {checkpoint} "
                f"(continue with --resume {checkpoint})"
            )
        else:
            example = out / seed_dir(self.configs[0].seed)
            note_interrupt(
                f"interrupted: each started seed's last checkpoint is in {out}/seed-<s>/"
                f"checkpoint.npz (continue one with --out {example} --resume "
                f"{example / 'checkpoint.npz'})"
            )


def _progress_bars(configs: list[Any], resume_epoch: int | None) -> tuple[Any, dict[int, Any]]:
    """One bar per seed with an ETA in a terminal, else a plain line every few seconds."""
    from stealthsim.cli.progress import FORGIVEN_NOTE, training_progress

    err.print(FORGIVEN_NOTE, markup=False, highlight=False, soft_wrap=True)
    labels = [
        ("train" if len(configs) == 1 else f"seed {c.seed}", c.epochs, resume_epoch or 0)
        for c in configs
    ]
    progress, tasks = training_progress(err, labels)
    return progress, {c.seed: t for c, t in zip(configs, tasks, strict=True)}


def _epochs_done(summary: dict[str, Any]) -> int | None:
    """The epochs of the training one seed's summary describes (practice: its kept attempt's)."""
    practice = summary.get("practice")
    if isinstance(practice, dict) and practice.get("attempts"):
        return int(practice["attempts"][practice.get("attempt", -1)]["epochs_done"])
    runs = summary.get("epochs_run")
    return int(runs[-1]) if runs else summary.get("epochs")


def _reached_window(summary: dict[str, Any]) -> int:
    """The epochs the reached share is over: its window, or fewer in a shorter run."""
    seeds = summary.get("per_seed") or [summary]
    done = [n for n in map(_epochs_done, seeds) if n is not None]
    return min([summary["training_reached_window"], *([max(done)] if done else [])])


def _print_train_summary(
    summary: dict[str, Any], out: Path, seconds: float, k: int, fmt: Format
) -> None:
    """Notes on the training on stderr; the greedy replay per level as the results table."""
    from stealthsim.agent.practice import seed_lines
    from stealthsim.intervals import format_success

    reached = summary["training_reached_rate"]
    window = _reached_window(summary)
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
        row["verdict"] = g["verdict"]["kind"] if "verdict" in g else None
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
    columns.append(Column("verdict", "verdict", justify="left"))
    said = [(g["level"], g.get("verdict")) for g in summary["greedy"]]
    title = "greedy replay after training"
    emit(rows, columns, fmt, document=summary, title=title, caption=_said(said, fmt))
    _say_verdicts(said, fmt)
    what = f"{out}/model.npz" if k == 1 else f"{k} models to {out}/seed-*/"
    err.print(
        f"wrote {what} ({summary['agent_steps']:,} agent-steps in {seconds:.1f} s)",
        highlight=False,
        soft_wrap=True,
        markup=False,
    )
    # compare --train keys its own cache by its options: say how to reuse these models instead
    err.print(
        f"replay them with --model {out} (compare, simulate, batch, watch --agent)",
        highlight=False,
        soft_wrap=True,
        markup=False,
    )


_SIM_PATHS = typer.Argument(
    ...,
    metavar="[MODEL] LEVEL...",
    help="The model to replay, then the levels. MODEL: a trained model.npz, or a training "
    "folder (every seed's model is replayed); without one (nor --model), the shipped "
    "first-time model replays. LEVEL: level files (.yaml), compiled worlds (.npz) or folders "
    "of levels.",
    show_default=False,
)
_SIM_MODEL = typer.Option(
    None,
    "--model",
    help="The model to replay, instead of naming it first (default: the shipped first-time model).",
    show_default=False,
)
_SIM_RUNS = typer.Option(
    10,
    "--runs",
    min=1,
    max=100000,
    help="Runs per level and seed, entering at phases spread over the enemies' cycle.",
)
_MAX_STEPS = typer.Option(
    None,
    "--max-steps",
    min=1,
    max=1_000_000,  # stealthsim.agent.replay.MAX_STEPS, without importing numba for --help
    help="Steps before a run times out (default: the level file's horizon).",
)


@app.command("simulate")
def simulate_command(
    paths: list[Path] = _SIM_PATHS,
    model: Path = _SIM_MODEL,
    out: Path = _OUT,
    runs: int = _SIM_RUNS,
    max_steps: int = _MAX_STEPS,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Replay trained models greedily on LEVEL... (runs differ by entry phase and seed)."""
    from stealthsim.api import simulate
    from stealthsim.api.simulation import split_model_and_levels
    from stealthsim.intervals import format_success

    fmt = resolve_format(fmt, as_json)
    model, levels = split_model_and_levels(paths, model)
    summaries = simulate(
        model, levels, out, runs=runs, max_steps=max_steps, progress=_simulate_progress
    )
    rows = [
        {
            "level": m["level"],
            "success_rate": m["success_rate"],
            "success": format_success(m["success"]),
            "mean_steps_success": m["mean_steps_success"],
            "verdict": m["verdict"]["kind"],
            "folder": m["folder"],
        }
        for m in summaries
    ]
    columns = [
        Column("level", "level", justify="left"),
        Column("success_rate", "success", show=_pct),
        Column("success", "over seeds and entry phases", justify="left"),
        Column("mean_steps_success", "steps (successes)"),
        Column("verdict", "verdict", justify="left"),
        Column("folder", "folder", justify="left"),
    ]
    said = [(m["level"], m["verdict"]) for m in summaries]
    emit(
        rows,
        columns,
        fmt,
        document=summaries,
        title=f"greedy replay of {_replayed(model)}",
        caption=_said(said, fmt),
    )
    _say_verdicts(said, fmt)


def _said(verdicts: list[tuple[str, dict[str, Any] | None]], fmt: Format) -> str | None:
    """The verdicts in words, as a markdown table's caption (other formats: none)."""
    lines = [f"{level}: {v['sentence']}" for level, v in verdicts if v is not None]
    return "; ".join(lines) if fmt is Format.markdown and lines else None


def _say_verdicts(verdicts: list[tuple[str, dict[str, Any] | None]], fmt: Format) -> None:
    """The verdicts in words, one line per level under the table."""
    for level, v in verdicts:
        if fmt is Format.table and v is not None:
            results.print(
                f"{level}: {v['sentence']}", soft_wrap=True, markup=False, highlight=False
            )


def _replayed(model: Path | None) -> str:
    return "the shipped first-time model" if model is None else str(model)


def _simulate_progress(message: dict[str, Any]) -> None:
    """Which model replays (the shipped one, or the path given), then each level's folder."""
    if message["event"] == "models":
        files = ", ".join(Path(f).name for f in message["models"])
        text = f"replaying {_replayed(message['model'])} ({files})"
    else:
        text = f"wrote {message['folder']}/"
    err.print(text, highlight=False, soft_wrap=True, markup=False)
