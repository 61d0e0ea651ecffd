"""Level commands: ``check``, ``compile``, ``schema``."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from stealthsim.cli.app import app, err, out
from stealthsim.errors import LevelError, StealthsimError


@app.command()
def check(
    levels: list[Path] = typer.Argument(
        ..., help="Level files or folders (searched recursively).", show_default=False
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing when all are valid."),
) -> None:
    """Validate level files without compiling them: one FILE:LINE: message per problem.

    Warnings and notes (``FILE:LINE: warning: ...``) are printed too, even with --quiet; they
    never fail the check.
    """
    from stealthsim.level.files import find_level_files
    from stealthsim.world.compile import check_file

    problems = []
    for path in find_level_files(levels):
        warnings: list = []
        try:
            level = check_file(path, warnings)
        except LevelError as exc:
            problems.extend(exc.problems)
            continue
        if not quiet:
            err.print(
                f"[green]ok[/] {path} ({level.name}, {level.width}x{level.height}, "
                f"T={level.horizon}, {len(level.cameras)} cameras, {len(level.guards)} guards)",
                soft_wrap=True,  # one line per file, never a path broken across lines
            )
        for warning in warnings:
            err.print(str(warning), markup=False, highlight=False, soft_wrap=True)
    if problems:
        raise LevelError(problems)


@app.command("compile")
def compile_cmd(
    level: Path = typer.Argument(..., help="Level file.", show_default=False),
    output: Path = typer.Option(None, "--output", "-o", help="World file (default: NAME.npz)."),
) -> None:
    """Compile a level to a time-stepped occupancy grid (.npz: walls, goal, fov, enemies, ...)."""
    import stealthsim

    world = stealthsim.load_level(level)
    target = output or Path(f"{world.name}.npz")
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
    output: Path = typer.Option(None, "--output", "-o", help="Write to a file instead of stdout."),
) -> None:
    """Print the JSON Schema of the level format (for editors' YAML language server)."""
    from stealthsim.io import write_text
    from stealthsim.level import level_json_schema

    text = json.dumps(level_json_schema(), indent=2) + "\n"
    if output:
        write_text(output, text)
    else:
        out.print(text, end="", markup=False, highlight=False)

