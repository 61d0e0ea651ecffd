"""``stealthsim reproduce``: train K seeds and judge them on level sets they never saw.

The command behind the tables of docs/reproduction.md: parse, call
:func:`stealthsim.api.reproduce` (which writes ``DIR/reproduce.json``, ``DIR/reproduce.md`` and
the seeds' training folders), print.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err, out
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    out_dir_option,
    resolve_format,
)
from stealthsim.tables import plural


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
    """Train SEEDS seeds of PRESET and print success per level over seeds and entry phases.

    Each level's number has its verdict (measures the level or the agent?), also in words.
    """
    from stealthsim.api import reproduce
    from stealthsim.api.reproduction import eval_sets as parse_eval_sets
    from stealthsim.api.reproduction import parse_overrides

    fmt = resolve_format(fmt, as_json)
    document = reproduce(
        out_dir,
        train=train_levels,
        sets=parse_eval_sets(eval_sets),
        preset=preset,
        seeds=seeds,
        seed=first_seed,
        epochs=epochs,
        runs=runs,
        workers=workers,
        options=parse_overrides(options),
        progress=lambda m: err.print(
            f"training {m['seeds']} seeds of the {m['preset']} preset on {m['levels']} levels "
            f"({m['workers']} proc.)"
        ),
    )
    if fmt is Format.markdown:  # the table of docs/reproduction.md, as reproduce.md holds it
        print((out_dir / "reproduce.md").read_text(encoding="utf-8"), end="")
        return
    _print_levels(document, fmt)


def _print_levels(document: dict[str, Any], fmt: Format) -> None:
    """The table (csv, json) and, under a table, each level's verdict in words."""
    from stealthsim.agent.evaluate import verdict_lines

    rows = _level_rows(document["sets"])
    emit(rows, LEVEL_COLUMNS, fmt, document=document, title=document["title"])
    if fmt is Format.table:  # reproduce.md has them too
        for line in verdict_lines(document["sets"]):
            out.print(line, soft_wrap=True, markup=False, highlight=False)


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
    Column("verdict", "verdict", justify="left"),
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
                    "verdict": (lv.get("verdict") or {}).get("kind"),
                }
            )
        rows.append(
            {
                "set": name,
                "level": f"mean of {plural(len(block['levels']), 'level')}",
                "success_rate": block["mean_success"],
                "safe_success_rate": block["mean_safe_success"],
            }
        )
    return rows
