"""Finding level files: folders are searched recursively for ``*.yaml``, ``*.yml`` and Tiled maps.

Tiled maps are ``*.tmj``, ``*.tmx``, and ``*.json`` files with a Tiled map's keys (other JSON in a
folder, such as batch results, is not a level).
"""

from __future__ import annotations

import os
from pathlib import Path

from stealthsim.errors import LevelError
from stealthsim.level.tiled import TILED_SUFFIXES, is_tiled_file

LEVEL_SUFFIXES = (".yaml", ".yml", *TILED_SUFFIXES)


def find_level_files(paths: list[str | os.PathLike[str]]) -> list[Path]:
    """Expand ``paths`` (files or folders) into level files, folders sorted, files kept in order.

    A missing path is an error; a folder without level files is an error too (a CI job pointed at
    the wrong folder should fail, not pass with nothing checked). Both are a :class:`LevelError`
    on line 1, so they print as ``FILE:LINE: message`` like every other level problem.
    """
    found: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files = sorted(
                f
                for f in p.rglob("*")
                if f.is_file()  # first: a FIFO named *.json is never opened to look inside
                and (f.suffix in LEVEL_SUFFIXES or (f.suffix == ".json" and is_tiled_file(f)))
                and not any(part.startswith(".") for part in f.relative_to(p).parts)
            )
            if not files:
                raise LevelError(
                    str(p),
                    1,
                    "no level files (*.yaml, *.yml, Tiled *.tmj, *.tmx, *.json) in this folder",
                )
            found.extend(files)
        elif p.exists():
            found.append(p)
        else:
            raise LevelError(str(p), 1, "no such file or folder")
    return found
