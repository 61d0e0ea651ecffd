"""``stealthsim reproduce``: train K seeds and judge them on level sets they never saw.

The command behind the tables of docs/reproduction.md: one run per preset, every figure from the
files it writes (``DIR/reproduce.json``, ``DIR/reproduce.md``, the seeds' training folders).
"""

from __future__ import annotations

from pathlib import Path

import typer

from stealthsim.cli.app import app, err, out


@app.command("reproduce")
def reproduce_command(
    out_dir: Path = typer.Option(..., "--out", help="Output folder."),
    preset: str = typer.Option("player", "--preset", help="Agent preset: player or paper."),
    seeds: int = typer.Option(10, "--seeds", min=1, max=1000, help="Training seeds S..S+K-1."),
    first_seed: int = typer.Option(0, "--seed", min=0, help="First training seed S."),
    train_levels: list[Path] = typer.Option(
        [Path("levels/train")], "--train", help="Training levels or folders (repeatable)."
    ),
    eval_sets: list[str] = typer.Option(
        ["paper=levels/paper", "heldout=levels/heldout/h*.yaml"],
        "--eval",
        help="NAME=PATH[,PATH...] level sets to judge on (repeatable; globs allowed).",
    ),
    epochs: int = typer.Option(None, "--epochs", min=1, help="Epochs (the preset's default)."),
    runs: int = typer.Option(10, "--runs", min=1, max=1000, help="Entry phases per level."),
    workers: int = typer.Option(None, "--workers", min=1, help="Processes (default: cores)."),
    options: list[str] = typer.Option(
        [],
        "--set",
        help="FIELD=VALUE: a training option over the preset's (repeatable; e.g. patience=16).",
    ),
) -> None:
    """Train SEEDS seeds of PRESET and print success per level over seeds and entry phases."""
    import glob
    import json

    from stealthsim.agent.evaluate import evaluate_models, markdown_table
    from stealthsim.agent.presets import preset_config
    from stealthsim.agent.seeds import load_models, train_seeds
    from stealthsim.batch import default_workers, make_executor
    from stealthsim.cli.agent import _load_levels
    from stealthsim.errors import StealthsimError
    from stealthsim.io import write_json, write_text

    worlds = _load_levels(train_levels)
    sets = {}
    for spec in eval_sets:
        name, sep, paths = spec.partition("=")
        if not sep or not name or not paths:
            raise StealthsimError(f"--eval {spec!r}: expected NAME=PATH[,PATH...]")
        found: list[Path] = []
        for p in paths.split(","):
            matches = sorted(glob.glob(p)) if any(c in p for c in "*?[") else [p]
            if not matches:
                raise StealthsimError(f"--eval {name}: no level matches {p}")
            found += [Path(m) for m in matches]
        sets[name] = _load_levels(found)
    trained = {w.name for w in worlds}
    for name, ws in sets.items():
        overlap = sorted(trained & {w.name for w in ws})
        if overlap:
            raise StealthsimError(f"--eval {name} holds training levels: {', '.join(overlap)}")
    overrides = {}
    for spec in options:
        key, sep, text = spec.partition("=")
        if not sep or not key:
            raise StealthsimError(f"--set {spec!r}: expected FIELD=VALUE")
        try:
            overrides[key] = json.loads(text)
        except ValueError:
            overrides[key] = text
    configs = [
        preset_config(preset, seed=s, epochs=epochs, **overrides)
        for s in range(first_seed, first_seed + seeds)
    ]
    for c in configs:
        c.validate()
    n = min(seeds, workers or default_workers())
    err.print(f"training {seeds} seeds of the {preset} preset on {len(worlds)} levels ({n} proc.)")
    with make_executor(workers=n) as executor:
        summary = train_seeds(worlds, configs, out_dir / "agent", executor, runs=runs)
    models = [m for _, m in load_models(out_dir / "agent")]
    result = evaluate_models(models, sets, runs=runs)
    # the table holds only figures the same command reproduces exactly (no timings)
    title = (
        f"{preset} preset, {seeds} seeds"
        + (f" from {first_seed}" if first_seed else "")
        + f" x {runs} entry phases, trained on "
        f"{len(worlds)} levels ({configs[0].epochs} epochs)"
        + "".join(f", {k}={v}" for k, v in overrides.items())
    )
    table = markdown_table(result, title)
    timing = {"agent_steps": summary["agent_steps"], "seconds": summary["seconds"]}
    write_json(
        out_dir / "reproduce.json",
        {"preset": preset, "title": title, "training": timing, "sets": result},
    )
    write_text(out_dir / "reproduce.md", table)
    out.print(table, markup=False, highlight=False)
