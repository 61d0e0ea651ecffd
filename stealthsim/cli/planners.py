"""Planner commands: ``solve`` (exact space-time search) and ``compare`` (optimal vs RRT vs QCON).

Parsing and printing only; the work is in :func:`stealthsim.api.solve_levels` and
:func:`stealthsim.api.compare`. ``--json`` output goes to stdout one object per line; tables go
to stderr.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from stealthsim.api.comparison import TABLE_STATS, steps_are, table_rows, verdict_of
from stealthsim.cli.app import app, err, out
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_lines_option,
    json_option,
    method_column,
    out_dir_option,
    resolve_format,
)
from stealthsim.errors import StealthsimError

# -- solve --------------------------------------------------------------------------------------


@app.command()
def solve(
    levels: list[Path] = typer.Argument(
        ..., help="Level files, compiled .npz worlds, or folders of levels.", show_default=False
    ),
    fmt: Format = format_option(),
    as_json: bool = json_option(),
    json_lines: bool = json_lines_option(),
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

    JSON is one list with an object per level (with the path); --json-lines prints the same
    objects one per line. The table has one row per level.
    """
    from stealthsim.api import solve_levels
    from stealthsim.methods import REGISTRY

    fmt = resolve_format(fmt, as_json or json_lines)
    played = [REGISTRY[name] for name in (["firsttime"] if firsttime else [])]
    rows, table = solve_levels(levels, out_dir, methods=[m.name for m in played])
    for row, method in ((row, m) for row in rows for m in played if m.notes is not None):
        for line in method.notes(row[method.name])[1:]:  # the first is the table's
            err.print(f"{row['level']}: {line.strip()}", highlight=False, soft_wrap=True)
    emit(
        table,
        SOLVE_COLUMNS + tuple(method_column(k, h) for m in played for k, h in m.columns),
        fmt,
        document=rows,
        json_lines=json_lines,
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


# -- compare ------------------------------------------------------------------------------------


_CMP_LEVEL = typer.Argument(..., help="Level file or compiled .npz world.", show_default=False)
_CMP_OUT_DIR = out_dir_option(
    "Folder for compare.json, the pictures and each method's runs (a folder per method).",
    required=True,
)
_CMP_RRT = typer.Option(False, "--rrt", help="Include the space-time RRT baseline.")
_CMP_QCON = typer.Option(True, "--qcon/--no-qcon", help="Include the QCON agent.")
_CMP_FIRSTTIME = typer.Option(
    False,
    "--firsttime",
    help="Include the first-time player (knows only what it has seen): fair phases and "
    "unfair moments.",
)
_CMP_MODEL = typer.Option(
    None,
    "--model",
    help="A trained QCON model.npz, or a training folder (every seed's model), to replay: "
    "e.g. DIR/agent of an earlier compare, or the --out of `stealthsim train`.",
)
_CMP_TRAIN_LEVELS = typer.Option(
    None,
    "--train",
    help="Train QCON on these levels or folders first (default: no training, the shipped "
    "first-time model; --seeds, --preset or --epochs alone train on the compared level). The "
    "trained models are cached by the levels' content and the training options, so the "
    "same call trains once; they are also copied to DIR/agent, to replay with --model.",
)
_CMP_SEEDS = typer.Option(
    None,
    "--seeds",
    min=1,
    max=1000,
    help="QCON training seeds S .. S+K-1 when training (default 2).",
    show_default=False,
)
_CMP_PRESET = typer.Option(
    None,
    "--preset",
    help="QCON training preset: player (default) or paper.",
    show_default=False,
)
_CMP_RUNS = typer.Option(10, "--runs", min=1, help="Runs per method (RRT seeds, QCON replays).")
_CMP_SEED = typer.Option(
    0, "--seed", min=0, help="RRT runs use seeds S .. S+N-1; QCON trains seeds S .. S+K-1."
)
_CMP_ITERATIONS = typer.Option(
    None,
    "--iterations",
    help="RRT samples per run (default: the planner's own, 100,000).",
    show_default=False,
)
_CMP_GOAL_BIAS = typer.Option(
    None,
    "--goal-bias",
    help="RRT goal-sample probability (default: the planner's own, 0.05).",
    show_default=False,
)
_CMP_MAX_SPEED = typer.Option(
    None,
    "--max-speed",
    help="RRT maximum speed, cells per step (default: the planner's own, 1).",
    show_default=False,
)
_CMP_EXTEND = typer.Option(
    None, "--extend", help="RRT: extend at most this many steps instead of connecting."
)
_CMP_EPOCHS = typer.Option(None, "--epochs", help="QCON training epochs (when training).")
_CMP_PLOT = typer.Option(
    True, "--plot/--no-plot", help="Write compare.png and one compare-METHOD.png per method."
)
_CMP_NO_CACHE = typer.Option(
    False, "--no-cache", help="Train QCON again even when a cached model fits; store nothing."
)
_CMP_CACHE_DIR = typer.Option(
    Path(".stealthsim-cache"),
    "--cache-dir",
    envvar="STEALTHSIM_CACHE_DIR",
    file_okay=False,
    help="The cache batch uses; trained models go to its models/ folder.",
)


@app.command()
def compare(
    level: Path = _CMP_LEVEL,
    out_dir: Path = _CMP_OUT_DIR,
    rrt: bool = _CMP_RRT,
    qcon: bool = _CMP_QCON,
    firsttime: bool = _CMP_FIRSTTIME,
    model: Path = _CMP_MODEL,
    train_levels: list[Path] = _CMP_TRAIN_LEVELS,
    seeds: int = _CMP_SEEDS,
    preset: str = _CMP_PRESET,
    runs: int = _CMP_RUNS,
    seed: int = _CMP_SEED,
    iterations: int = _CMP_ITERATIONS,
    goal_bias: float = _CMP_GOAL_BIAS,
    max_speed: float = _CMP_MAX_SPEED,
    extend: float = _CMP_EXTEND,
    epochs: int = _CMP_EPOCHS,
    plot: bool = _CMP_PLOT,
    no_cache: bool = _CMP_NO_CACHE,
    cache_dir: Path = _CMP_CACHE_DIR,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Optimal path vs RRT vs QCON on one level: success rates, path statistics, the paths."""
    from stealthsim.api import compare as run_compare

    fmt = resolve_format(fmt, as_json)
    if not (rrt or qcon or firsttime):
        raise StealthsimError("nothing to compare with: pass --rrt or --firsttime, or keep --qcon")
    picked = [("rrt", rrt), ("qcon", qcon), ("firsttime", firsttime)]
    chosen = {"iterations": iterations, "goal_bias": goal_bias, "max_speed": max_speed}
    with _Status() as status:
        result = run_compare(
            level,
            ["optimal", *(m for m, on in picked if on)],
            runs=runs,
            seed=seed,
            model=model,
            train=train_levels,
            seeds=seeds,
            preset=preset,
            epochs=epochs,
            rrt={"extend": extend, **{k: v for k, v in chosen.items() if v is not None}},
            out=out_dir,
            cache=None if no_cache else cache_dir / "models",
            progress=status,
            pictures=plot,
        )
        if plot:
            status.show("drawing the paths")
        report = result.save(out_dir, pictures=plot)
    _print_compare_table(result.world.name, result.search, result.methods, fmt, report)
    err.print(
        f"wrote {out_dir / 'compare.json'} and {', '.join(f'{m}/' for m in result.methods)} "
        f"(trajectories.json) in {out_dir}",
        highlight=False,
        soft_wrap=True,
    )


class _Status:
    """The library's progress messages as one status line on stderr (and its notes)."""

    def __init__(self) -> None:
        self.status: Any = None
        self.training: dict[str, Any] = {}

    def __enter__(self) -> _Status:
        return self

    def __exit__(self, *exc: object) -> None:
        self.show(None)

    def show(self, text: str | None) -> None:
        """Show ``text`` as the status line (``None``: none)."""
        if text is None:
            if self.status is not None:
                self.status.stop()
            self.status = None
        elif self.status is None:
            self.status = err.status(text)
            self.status.start()
        else:
            self.status.update(text)

    def __call__(self, message: dict[str, Any]) -> None:
        event = message["event"]
        if event == "method":
            n = message["runs"]
            self.show(
                f"{message['method'].upper()}: {n} run{'' if n == 1 else 's'} on {message['level']}"
            )
        elif event == "cached":
            self.show(None)
            err.print(
                f"QCON: the models trained earlier on these levels ({message['entry']})",
                highlight=False,
            )
        elif event == "start":
            k = len(message["configs"])
            self.training = {
                "what": "1 seed" if k == 1 else f"{k} seeds",
                "names": ", ".join(message["levels"]),
                "epochs": message["configs"][0].epochs,
                "done": {c.seed: 0 for c in message["configs"]},
            }
            self.show(f"training QCON ({self.training['what']}) on {self.training['names']}")
        elif event == "epoch":
            t = self.training
            t["done"][message["seed"]] = message["epoch"]
            epochs_done = " ".join(f"{e}/{t['epochs']}" for e in t["done"].values())
            self.show(
                f"training QCON ({t['what']}) on {t['names']}: epochs {epochs_done}, "
                f"reached (failures forgiven) {message['reached'] * 100:.0f}%"
            )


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
    rows = table_rows(methods)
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
    if any(row["verdict"] is not None for row in rows):  # whose number measures what
        columns.append(Column("verdict", "verdict", justify="left"))
    caption = "means over each method's successful runs"
    for method, entry in methods.items():
        if "steps_are" in entry:
            caption += f"; {method}'s steps are its {steps_are(entry)} (compare.json: steps_are)"
    for method, entry in methods.items():
        verdict = verdict_of(method, entry)
        if verdict is not None and fmt is Format.markdown:  # the table's notes are not printed
            caption += f". {method}: {verdict['sentence']}"
    if fmt is Format.csv:  # the success rate as a number, beside the text with its interval
        columns.insert(3, Column("success_rate", "success_rate"))
    emit(rows, columns, fmt, document=report, title=title, caption=caption)
    from stealthsim.intervals import format_success
    from stealthsim.methods import REGISTRY

    for method, entry in methods.items():  # what a method says in words (fair phases, ...)
        notes = REGISTRY[method].notes if fmt is Format.table else None
        for line in notes(entry) if notes is not None else []:
            out.print(f"{method}: {line}", soft_wrap=True, markup=False, highlight=False)
    for method, entry in methods.items():  # success over seeds, for the methods that have seeds
        if fmt is Format.table and "success" in entry:
            out.print(
                f"{method}: {format_success(entry['success'])}",
                soft_wrap=True,
                markup=False,
                highlight=False,
            )
