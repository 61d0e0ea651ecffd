"""Reading levels for the library's calls: any level file, a compiled world, or a folder."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["level_paths", "load_world", "load_worlds"]


def load_world(path: str | os.PathLike[str]) -> Any:
    """Load a level as a compiled :class:`~stealthsim.world.World`.

    Parameters
    ----------
    path
        A level file (``.yaml``, a Tiled map ``.tmj``/``.json``/``.tmx``: validated and compiled
        now) or a compiled world (``.npz``, as ``stealthsim compile`` writes it).

    Returns
    -------
    World
        The compiled level.

    Raises
    ------
    LevelError
        For a level file with problems (every one, with its line).
    StealthsimError
        For a missing or unreadable file.
    """
    path = Path(path)
    if path.suffix == ".npz":
        from stealthsim.world.world import World

        return World.load(path)
    from stealthsim.world import load_world as _load

    return _load(path)


def level_paths(paths: Sequence[str | os.PathLike[str]]) -> list[Path]:
    """Level files and compiled worlds of ``paths``; folders are searched for level files.

    Parameters
    ----------
    paths
        Level files, compiled worlds (``.npz``) or folders.

    Returns
    -------
    list of Path
        The files, folders expanded in name order.
    """
    from stealthsim.level.files import find_level_files

    if isinstance(paths, (str, os.PathLike)):  # one path, not its characters
        paths = [paths]
    return find_level_files([Path(p) for p in paths])


def load_worlds(levels: Sequence[Any]) -> list[Any]:
    """Worlds of ``levels``: ``World`` objects as they are, paths loaded (folders searched).

    Parameters
    ----------
    levels
        ``World`` objects, or level files and folders (not a mix of both).

    Returns
    -------
    list of World
        One per level file (or given world), in order.
    """
    from stealthsim.errors import StealthsimError
    from stealthsim.world.world import World

    if isinstance(levels, (str, os.PathLike, World)):  # one level, not a sequence of them
        levels = [levels]
    if all(isinstance(lv, World) for lv in levels):
        return list(levels)
    if any(isinstance(lv, World) for lv in levels):
        raise StealthsimError("give level files or worlds, not both at once")
    return [load_world(p) for p in level_paths(levels)]
