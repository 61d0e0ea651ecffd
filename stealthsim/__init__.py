"""stealthsim: level analysis for stealth games.

Data flows one way: level file -> :class:`~stealthsim.level.Level` ->
:class:`~stealthsim.world.World` -> (QCON agent | planners) -> trajectories -> metrics ->
plots and reports.

The library's calls (:mod:`stealthsim.api`, docs/api.md) are re-exported here and imported on
first use, so ``import stealthsim`` stays light::

    from stealthsim import load_world, solve, compare, train, simulate, batch, write_report

``stealthsim.batch`` is also the package of batch runs; calling it is :func:`stealthsim.api.batch`.
"""

from __future__ import annotations

__version__ = "0.1.0"

import sys
import types
from typing import TYPE_CHECKING, Any

from stealthsim.errors import LevelError, StealthsimError

if TYPE_CHECKING:
    from stealthsim.api import (
        Comparison,
        compare,
        load_world,
        reproduce,
        simulate,
        solve,
        train,
        write_report,
    )

#: The calls of :mod:`stealthsim.api` that ``stealthsim.NAME`` gives (imported when first used).
_API = (
    "Comparison",
    "compare",
    "load_world",
    "reproduce",
    "simulate",
    "solve",
    "train",
    "write_report",
)


def __getattr__(name: str) -> Any:
    if name in _API:
        import stealthsim.api

        return getattr(stealthsim.api, name)
    if name == "batch":  # the package, callable as stealthsim.api.batch
        import stealthsim.batch

        return stealthsim.batch
    if name == "api":
        import stealthsim.api

        return stealthsim.api
    raise AttributeError(f"module 'stealthsim' has no attribute {name!r}")


class _CallablePackage(types.ModuleType):
    """A subpackage that is also the library call of its name: ``stealthsim.batch(paths)``.

    ``from stealthsim import batch`` gives the package once it is imported (a submodule wins over
    a name of its parent), so the package itself is callable, as :func:`stealthsim.api.batch`.
    """

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        import stealthsim.api

        return getattr(stealthsim.api, self.__name__.rpartition(".")[2])(*args, **kwargs)


def _callable_package(name: str) -> None:
    """Make the package ``name`` (``stealthsim.batch``) callable as its library call."""
    sys.modules[name].__class__ = _CallablePackage


def __dir__() -> list[str]:
    return sorted([*globals(), *_API, "batch"])


def load_level(path):  # untyped: a thin re-export, documented in stealthsim.world
    """Load, validate and compile a level file into a :class:`~stealthsim.world.World`."""
    from stealthsim.world import load_world

    return load_world(path)


def compile_level(level):
    """Compile a validated :class:`~stealthsim.level.Level` into a ``World``."""
    from stealthsim.world import compile_level as _compile

    return _compile(level)


__all__ = [
    "Comparison",
    "LevelError",
    "StealthsimError",
    "__version__",
    "batch",
    "compare",
    "compile_level",
    "load_level",
    "load_world",
    "reproduce",
    "simulate",
    "solve",
    "train",
    "write_report",
]
