"""Where the cases get their worlds: the shipped paper levels, their stamp, and the run's cache.

The paper levels live in the source tree (``levels/paper/NAME.yaml``), not in the installed
package; :func:`level_stamp` records which file a row ran on, so that a report says what it
measured. :class:`WorldCache` hands a world compiled by one case to a later one.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from pathlib import Path

from stealthsim.errors import StealthsimError
from stealthsim.world.world import World

#: The paper level each case runs on (``levels/paper/NAME.yaml``).
TRAIN_LEVEL = "fig9"
RRT_LEVEL = "fig6"
RENDER_LEVEL = "fig6"


def paper_level_path(name: str) -> Path:
    """The shipped paper level ``levels/paper/NAME.yaml``.

    The levels live in the source tree, not in the installed package: they are looked up beside
    the package (a source checkout or editable install) and then in the current directory.

    Raises
    ------
    StealthsimError
        When neither place has the file.
    """
    import stealthsim

    places = [Path(stealthsim.__file__).resolve().parent.parent, Path.cwd()]
    for root in places:
        path = root / "levels" / "paper" / f"{name}.yaml"
        if path.is_file():
            return path
    looked = ", ".join(str(p / "levels" / "paper") for p in places)
    raise StealthsimError(
        f"paper level {name}.yaml not found (looked in {looked}); "
        "run stealthsim bench from a source checkout"
    )


def paper_level(name: str) -> World:
    """Compile the shipped paper level ``levels/paper/NAME.yaml`` (see :func:`paper_level_path`)."""
    import stealthsim

    return stealthsim.load_level(paper_level_path(name))


def level_stamp(name: str) -> dict[str, str]:
    """Which level file a row ran on: its path and the first 12 hex digits of its SHA-256."""
    import hashlib

    path = paper_level_path(name)
    return {
        "level_file": str(path),
        "level_sha256": hashlib.sha256(path.read_bytes()).hexdigest()[:12],
    }


class WorldCache:
    """Worlds one case of a run compiled and a later case uses, by key.

    :func:`~stealthsim.bench.cases.run_bench` passes one cache to every case: the compile case
    stores the synthetic world it timed, and the search case takes that very world (and frees it),
    so the search runs on exactly what was compiled. A case run alone, without a cache or before
    anything was stored, builds its own.
    """

    def __init__(self) -> None:
        self._worlds: dict[Hashable, World] = {}

    def put(self, key: Hashable, world: World) -> None:
        """Keep ``world`` under ``key`` for a later case (replacing any world there)."""
        self._worlds[key] = world

    def take(self, key: Hashable, build: Callable[[], World]) -> World:
        """Remove and return the world under ``key``, or ``build()`` one when there is none."""
        world = self._worlds.pop(key, None)
        return build() if world is None else world
