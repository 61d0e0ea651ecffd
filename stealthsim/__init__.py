"""stealthsim: level analysis for stealth games.

Data flows one way: level file -> :class:`~stealthsim.level.Level` ->
:class:`~stealthsim.world.World` -> (QCON agent | planners) -> trajectories -> metrics ->
plots and reports.
"""

from __future__ import annotations

__version__ = "0.1.0"

from stealthsim.errors import LevelError, StealthsimError


def load_level(path):  # untyped: a thin re-export, documented in stealthsim.world
    """Load, validate and compile a level file into a :class:`~stealthsim.world.World`."""
    from stealthsim.world import load_world

    return load_world(path)


def compile_level(level):
    """Compile a validated :class:`~stealthsim.level.Level` into a ``World``."""
    from stealthsim.world import compile_level as _compile

    return _compile(level)


__all__ = ["LevelError", "StealthsimError", "__version__", "compile_level", "load_level"]
