"""Tiled map commands: ``import`` (map -> YAML level) and ``export`` (level -> Tiled JSON map)."""

from __future__ import annotations

from pathlib import Path

import typer

from stealthsim.cli.app import app, err
from stealthsim.cli.options import output_option
from stealthsim.errors import StealthsimError


@app.command("import")
def import_cmd(
    map_path: Path = typer.Argument(
        ..., metavar="MAP", help="Tiled map (.tmj, .json or .tmx).", show_default=False
    ),
    output: Path = output_option("Level file to write (default: NAME.yaml)."),
) -> None:
    """Convert a Tiled map to a commented YAML level (the mapping: docs/tiled.md)."""
    from stealthsim.io import safe_stem, write_text
    from stealthsim.level.loader import read_source
    from stealthsim.level.tiled import TiledSource, level_yaml
    from stealthsim.world import check_source

    source = read_source(map_path)
    if not isinstance(source, TiledSource):
        raise StealthsimError(f"{map_path}: not a Tiled map (.tmj, .tmx, or Tiled .json)")
    check_source(source)  # the whole-level checks too: a map that imports is a valid level
    target = output or Path(f"{safe_stem(source.data['name'])}.yaml")  # never hidden
    if target.suffix not in (".yaml", ".yml"):
        raise StealthsimError(f"{target}: the level file must end in .yaml or .yml")
    write_text(target, level_yaml(source))
    data = source.data
    err.print(
        f"wrote {target}: {data['size'][0]}x{data['size'][1]}, {len(data.get('walls', []))} walls, "
        f"{len(data.get('cameras', []))} cameras, {len(data.get('guards', []))} guards",
        soft_wrap=True,
        highlight=False,
    )


@app.command("export")
def export_cmd(
    level: Path = typer.Argument(..., help="Level file (or Tiled map).", show_default=False),
    output: Path = output_option("Tiled JSON map to write (.tmj or .json; default NAME.tmj)."),
    tile_px: int = typer.Option(
        32, "--tile-size", min=1, max=1024, help="Tile width and height in pixels."
    ),
) -> None:
    """Convert a level to a Tiled JSON map: walls as shapes, enemies, start and goal as objects."""
    from stealthsim.io import refuse_inputs_as_outputs, safe_stem, write_text
    from stealthsim.level.loader import read_source, validate_source
    from stealthsim.level.tiled import map_json

    # schema-valid is enough: a level with a misplaced start can be opened and fixed in the editor
    lvl = validate_source(read_source(level))
    target = output or Path(f"{safe_stem(lvl.name)}.tmj")  # never hidden nor option-like
    if target.suffix not in (".tmj", ".json"):
        raise StealthsimError(f"{target}: a Tiled JSON map must end in .tmj or .json")
    refuse_inputs_as_outputs([("-o", target)], [level])
    try:
        text = map_json(lvl, tile_px)
    except StealthsimError as exc:  # a level Tiled cannot hold: say which file
        raise StealthsimError(f"{level}: {exc}") from None
    write_text(target, text)
    err.print(
        f"wrote {target}: {lvl.width}x{lvl.height} tiles of {tile_px} px, {len(lvl.walls)} walls, "
        f"{len(lvl.cameras)} cameras, {len(lvl.guards)} guards",
        soft_wrap=True,
        highlight=False,
    )
