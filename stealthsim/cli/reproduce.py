"""``stealthsim reproduce``: train K seeds and judge them on level sets they never saw.

The command behind the tables of docs/reproduction.md: one run per preset, every figure from the
files it writes (``DIR/reproduce.json``, ``DIR/reproduce.md``, the seeds' training folders).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    resolve_format,
)


@app.command("reproduce")
def reproduce_command(
    out_dir: Path = out_dir_option(
        "Output folder (reproduce.json, reproduce.md, the seeds' training folders).", required=True
    ),
    preset: str = typer.Option("player", "--preset", help="Agent preset: player or paper."),
    seeds: int = typer.Option(10, "--seeds", min=1, max=1000, help="Training seeds S..S+K-1."),
    first_seed: int = typer.Option(0, "--seed", min=0, help="First training seed S."),
    train_levels: list[Path] = typer.Option(
        [Path("levels/train")], "--train", help="Training levels or folders (repeatable)."
    ),
    eval_sets: list[str] = typer.Option(
        ["paper=levels/paper", "heldout=levels/heldout/h*.yaml"],
        "--eval",
        help="NAME=PATH[,PATH...] level sets to judge on (repeatable; globs allowed). "
        "Default: the shipped paper and heldout levels.",
        show_default=False,
    ),
    epochs: int = typer.Option(None, "--epochs", min=1, help="Epochs (the preset's default)."),
    runs: int = typer.Option(10, "--runs", min=1, max=1000, help="Entry phases per level."),
    workers: int = typer.Option(None, "--workers", min=1, help="Processes (default: cores)."),
    options: list[str] = typer.Option(
        [],
        "--set",
        help="FIELD=VALUE: a training option over the preset's (repeatable; e.g. patience=16).",
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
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

    fmt = resolve_format(fmt, as_json)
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
    document = {"preset": preset, "title": title, "training": timing, "sets": result}
    write_json(out_dir / "reproduce.json", document)
    write_text(out_dir / "reproduce.md", table)
    if fmt is Format.markdown:  # the table of docs/reproduction.md, as reproduce.md holds it
        print(table, end="")
        return
    emit(_level_rows(result), LEVEL_COLUMNS, fmt, document=document, title=title)


def _pct(v: float | None) -> str:
    return "-" if v is None else f"{v:.0%}"


#: The columns of the table (csv: the same keys, as numbers).
LEVEL_COLUMNS = (
    Column("set", "set", justify="left"),
    Column("level", "level", justify="left"),
    Column("success_rate", "success", show=_pct),
    Column("interval", "95 % interval", justify="left"),
    Column("safe_success_rate", "over safe phases", show=_pct),
    Column("safe_phases", "safe phases", justify="left"),
    Column("failures", "failures", justify="left"),
    Column("waiting", "successes that wait for a guard", justify="left"),
)


def _level_rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per level of every set, then the set's mean (what reproduce.md shows)."""
    from stealthsim.constants import Reason

    rows = []
    for name, block in result.items():
        for lv in block["levels"]:
            s = lv["success"]
            lo, hi = s["interval"]
            failed = {k: n for k, n in lv["reasons"].items() if k != Reason.GOAL.label}
            rows.append(
                {
                    "set": name,
                    "level": lv["level"],
                    "success_rate": s["success_rate"],
                    "interval": f"{lo:.0%}-{hi:.0%}",
                    "safe_success_rate": s["safe_success_rate"],
                    "safe_phases": f"{s['safe_phases']}/{s['runs_per_seed']}",
                    "failures": ", ".join(f"{n} {k}" for k, n in failed.items()) or "-",
                    "waiting": f"{lv['successes_waiting_for_guards']}/{lv['successes']}",
                }
            )
        rows.append(
            {
                "set": name,
                "level": f"mean of {len(block['levels'])} levels",
                "success_rate": block["mean_success"],
                "safe_success_rate": block["mean_safe_success"],
            }
        )
    return rows
