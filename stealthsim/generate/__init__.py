"""Random levels on demand (``stealthsim generate``): rooms, halls and mazes, solvable by design.

Every level is drawn from its own random stream, ``numpy.random.default_rng(SeedSequence([seed,
index]))``, so level ``index`` of seed ``seed`` is the same whatever ``--count`` is and whichever
other levels are generated, and two seeds give independent sets. A draft is built on a cell grid in
a canonical frame (corridors run east-west, the start is near the south-west corner), the enemies
are placed on free cells, the whole thing is turned by a random symmetry of the rectangle, and the
result is judged on the compiled world exactly as every other tool sees it:

* the start is not seen at t = 0 and the exact search solves the level from phase 0
  (:func:`~stealthsim.planners.search.plan_optimal`), so ``expect: {solvable: true}`` holds;
* the share of :data:`SAFE_RUNS` entry phases spread over the enemies' cycle
  (:func:`~stealthsim.agent.replay.entry_phases`) from which the goal can be reached unseen
  (:func:`~stealthsim.planners.search.entry_safety`) is at least ``min_safe``; it is recorded,
  rounded down to a tenth, as ``expect: {safe_phases: {min: ...}}``.

A draft that fails is thrown away and the next one is drawn from the same stream, so the outcome
is still a function of ``(seed, index, options)`` alone. The YAML text is finally read back through
the real loader and checks (what ``stealthsim check`` runs) and must give the same level.

Guard speeds are 0.5 or 1 and paths join cell centres along the grid, so every guard's cycle is a
whole number of steps; route lengths are trimmed (by at most a few cells) so that every cycle and
every camera's sweep period divide one common period of at most :data:`MAX_PERIOD` steps, and the
horizon is ``max(MIN_HORIZON, period)``.

This module never prints; :func:`write_levels` writes through :mod:`stealthsim.io`'s atomic
writers.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from stealthsim.errors import StealthsimError
from stealthsim.generate.attempt import _attempt, _finish
from stealthsim.generate.options import (
    DEFAULT_CAMERAS,
    DEFAULT_GUARDS,
    DEFAULT_HEIGHT,
    DEFAULT_MIN_SAFE,
    DEFAULT_WIDTH,
    MAX_ATTEMPTS,
    MAX_ENEMIES,
    MAX_PERIOD,
    MAX_SIDE,
    MIN_HORIZON,
    MIN_SIDE,
    MIX,
    SAFE_RUNS,
    SCHEMA_REF,
    STYLES,
    GeneratedLevel,
    GenerateOptions,
)

__all__ = [
    "DEFAULT_CAMERAS",
    "DEFAULT_GUARDS",
    "DEFAULT_HEIGHT",
    "DEFAULT_MIN_SAFE",
    "DEFAULT_WIDTH",
    "MAX_ATTEMPTS",
    "MAX_ENEMIES",
    "MAX_PERIOD",
    "MAX_SIDE",
    "MIN_HORIZON",
    "MIN_SIDE",
    "MIX",
    "SAFE_RUNS",
    "SCHEMA_REF",
    "STYLES",
    "GenerateOptions",
    "GeneratedLevel",
    "generate_level",
    "generate_levels",
    "level_name",
    "parse_range",
    "style_of",
    "write_levels",
]


def parse_range(text: str, option: str) -> tuple[int, int]:
    """``"A:B"`` (or ``"N"`` for ``N:N``) as an inclusive ``(A, B)``; one-line error otherwise."""
    parts = text.strip().split(":")
    try:
        if len(parts) not in (1, 2) or not all(p.strip().isdigit() for p in parts):
            raise ValueError
        low, high = int(parts[0]), int(parts[-1])
    except ValueError:
        raise StealthsimError(
            f"{option}: expected a range A:B of two whole numbers >= 0 (or one number), "
            f"got {text!r}"
        ) from None
    if low > high:
        raise StealthsimError(
            f"{option} {text}: the low end {low} is larger than the high end {high}"
        )
    if high > MAX_ENEMIES:
        raise StealthsimError(f"{option} {text}: at most {MAX_ENEMIES} per level")
    return low, high


def style_of(index: int, style: str) -> str:
    """The style of level ``index``: ``style`` itself, or for ``mix`` rooms, hall, maze in turn."""
    return STYLES[index % len(STYLES)] if style == MIX else style


def level_name(seed: int, index: int, style: str) -> str:
    """The slug of level ``index`` (``gen-rooms-s7-003``); files are named after it."""
    return f"gen-{style}-s{seed}-{index:03d}"


def generate_level(index: int, options: GenerateOptions | None = None) -> GeneratedLevel:
    """Generate level ``index`` of ``options.seed``; the same arguments give the same text.

    Raises
    ------
    StealthsimError
        When :data:`MAX_ATTEMPTS` drafts in a row fail (too many enemies for the map, or a
        ``min_safe`` that the style cannot reach).
    """
    options = options or GenerateOptions()
    if index < 0:
        raise StealthsimError(f"level index must be >= 0, got {index}")
    style = style_of(index, options.style)
    rng = np.random.default_rng(np.random.SeedSequence([options.seed, index]))
    name = level_name(options.seed, index, style)
    for attempt in range(1, MAX_ATTEMPTS + 1):
        result = _attempt(rng, name, style, options)
        if result is not None:
            return _finish(result, index, name, style, options, attempt)
    size = f"{options.size[0]}x{options.size[1]}" if options.size else "default-size"
    raise StealthsimError(
        f"{name}: no {size} {style} level with a safe share >= {options.min_safe:g} in "
        f"{MAX_ATTEMPTS} attempts; ask for fewer enemies, a larger --size or a lower --min-safe"
    )


def generate_levels(count: int, options: GenerateOptions | None = None) -> Iterator[GeneratedLevel]:
    """Levels ``0 .. count-1`` of ``options.seed``, one at a time."""
    for index in range(count):
        yield generate_level(index, options)


def write_levels(
    out: str | os.PathLike[str],
    count: int,
    options: GenerateOptions | None = None,
    on_level: Callable[[GeneratedLevel, Path], None] | None = None,
) -> list[Path]:
    """Write ``count`` levels as ``OUT/NAME.yaml`` (atomically), overwriting only those files.

    ``on_level(level, path)`` is called after each file is written (for progress output).
    """
    from stealthsim.io import make_dirs, write_text

    if count < 1:
        raise StealthsimError(f"--count must be >= 1, got {count}")
    folder = make_dirs(out)
    paths = []
    for generated in generate_levels(count, options):
        path = write_text(folder / generated.file_name, generated.text)
        paths.append(path)
        if on_level is not None:
            on_level(generated, path)
    return paths
