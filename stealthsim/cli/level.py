"""Level commands: ``check``, ``compile``, ``schema``, ``generate``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err, out
from stealthsim.cli.options import out_dir_option, output_option
from stealthsim.errors import LevelError, StealthsimError


@app.command()
def check(
    levels: list[Path] = typer.Argument(
        ..., help="Level files or folders (searched recursively).", show_default=False
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing when all are valid."),
    strict: bool = typer.Option(
        False, "--strict", help="Treat warnings as errors (exit 2); notes stay notes."
    ),
) -> None:
    """Validate level files without compiling them: one FILE:LINE: message per problem.

    Findings go to stdout, as a linter's do: problems, warnings and their notes
    (FILE:LINE: warning: ...), even with --quiet. Warnings never fail the check, unless
    --strict makes them errors. The "ok FILE" lines go to stderr.
    """
    from stealthsim.level.files import find_level_files
    from stealthsim.world.checks import time_plan
    from stealthsim.world.compile import check_file

    problems = []
    try:
        files = find_level_files(levels)
    except LevelError as exc:  # a missing file or an empty folder: findings too
        files, problems = [], list(exc.problems)
    for path in files:
        warnings: list = []
        try:
            level = check_file(path, warnings)
        except LevelError as exc:
            problems.extend(exc.problems)
            continue
        if strict and any(w.message.startswith("warning:") for w in warnings):
            problems.extend(warnings)  # printed the same way, in line order, with its notes
            continue
        if not quiet:
            err.print(
                f"[green]ok[/] {path} ({level.name}, {level.width}x{level.height}, "
                f"T={time_plan(level).steps}, {_count(len(level.cameras), 'camera')}, "
                f"{_count(len(level.guards), 'guard')})",
                soft_wrap=True,  # one line per file, never a path broken across lines
            )
        for warning in warnings:
            print(str(warning), flush=True)  # findings on stdout, plain text
    if problems:
        for problem in problems:
            print(str(problem))
        raise typer.Exit(2)


@app.command("compile")
def compile_cmd(
    level: Path = typer.Argument(..., help="Level file.", show_default=False),
    output: Path = output_option("World file (default: NAME.npz)."),
) -> None:
    """Compile a level to a time-stepped occupancy grid (.npz: walls, goal, fov, enemies, ...)."""
    import stealthsim
    from stealthsim.io import safe_stem

    world = stealthsim.load_level(level)
    target = output or Path(f"{safe_stem(world.name)}.npz")  # never hidden nor option-like
    if target.suffix != ".npz":
        raise StealthsimError(f"{target}: the world file must end in .npz")
    world.save(target)
    seen = world.fov.mean() * 100
    err.print(
        f"wrote {target}: {world.width}x{world.height}, T={world.horizon}, "
        f"{world.n_enemies} enemies, {seen:.1f}% of cell-steps seen",
        soft_wrap=True,
    )


@app.command()
def schema(
    output: Path = output_option("Write to a file instead of stdout."),
) -> None:
    """Print the JSON Schema of the level format (for editors' YAML language server)."""
    from stealthsim.io import write_text
    from stealthsim.level import level_json_schema

    text = json.dumps(level_json_schema(), indent=2) + "\n"
    if output:
        write_text(output, text)
    else:
        out.print(text, end="", markup=False, highlight=False)


_GEN_FOLDER = out_dir_option(
    "Output folder (created when missing). Files of the same names are replaced; "
    "other files in it are left alone.",
    required=True,
)
_GEN_COUNT = typer.Option(10, "--count", "-n", min=1, max=100_000, help="Levels to write.")
_GEN_SEED = typer.Option(
    0, "--seed", min=0, help="Random seed: the same seed (and version) writes the same files."
)
_GEN_SIZE = typer.Option(
    None,
    "--size",
    help="Width and height in cells, 12..200 (default: drawn per level, 30..40 x 20..30).",
    show_default=False,
)
_GEN_CAMERAS = typer.Option(
    None,
    "--cameras",
    help="Cameras per level, A:B inclusive or N (default: rooms 1:3, hall 0:1, maze 2:4, "
    "duct 0:1, gallery 1:2, swept 2:4, office 1:2).",
    show_default=False,
)
_GEN_GUARDS = typer.Option(
    None,
    "--guards",
    help="Guards per level, A:B inclusive or N (default: rooms 2:3, hall 1:3, maze 0:1, "
    "duct 1:2, gallery 1:3, swept 0:1, office 2:4).",
    show_default=False,
)
_GEN_STYLE = typer.Option(
    "mix",
    "--style",
    help="rooms, hall, maze, or mix (rooms, hall, maze in turn); a motif: duct, gallery, "
    "swept, office; or broad (all seven in turn).",
)
_GEN_MIN_SAFE = typer.Option(
    0.5,
    "--min-safe",
    min=0.0,
    max=1.0,
    help="Least share of 10 entry phases from which the exact search must reach the goal "
    "unseen; drafts below it are drawn again.",
)


@app.command()
def generate(
    folder: Path = _GEN_FOLDER,
    count: int = _GEN_COUNT,
    seed: int = _GEN_SEED,
    size: tuple[int, int] = _GEN_SIZE,
    cameras: str = _GEN_CAMERAS,
    guards: str = _GEN_GUARDS,
    style: str = _GEN_STYLE,
    min_safe: float = _GEN_MIN_SAFE,
) -> None:
    """Write random levels (rooms, halls, mazes) that pass check and are solvable: training sets."""
    import time

    from stealthsim.generate import GenerateOptions, parse_range, write_levels

    options = GenerateOptions(
        seed=seed,
        style=style,
        size=tuple(size) if size else None,
        cameras=parse_range(cameras, "--cameras") if cameras is not None else None,
        guards=parse_range(guards, "--guards") if guards is not None else None,
        min_safe=min_safe,
    )
    out_dir = Path(folder)
    if out_dir.exists() and not out_dir.is_dir():
        raise StealthsimError(f"--out {out_dir}: is a file, not a folder")
    before = {p.name for p in out_dir.glob("*.y*ml")} if out_dir.is_dir() else set()
    began = time.perf_counter()
    shares: list[float] = []

    def progress(level: Any, path: Path) -> None:
        shares.append(level.safe_share)
        err.print(
            f"wrote {path} ({level.style}, {level.level.width}x{level.level.height}, "
            f"{_count(len(level.level.cameras), 'camera')}, "
            f"{_count(len(level.level.guards), 'guard')}, "
            f"period {level.period}, safe share {level.safe_share:.1f})",
            soft_wrap=True,
            markup=False,
            highlight=False,
        )

    paths = write_levels(out_dir, count, options, on_level=progress)
    written = {p.name for p in paths}
    replaced = len(before & written)
    others = len(before - written)
    note = f"; replaced {replaced} existing" if replaced else ""
    note += f"; {others} other level files in {out_dir} were left alone" if others else ""
    err.print(
        f"{len(paths)} levels in {time.perf_counter() - began:.1f} s, mean safe share "
        f"{sum(shares) / len(shares):.2f}{note}",
        soft_wrap=True,
        markup=False,
        highlight=False,
    )


def _count(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"
