"""The memory limit a level must fit before anything is allocated for it.

A compiled level holds its seen cells as ``T x H x W`` booleans; :func:`size_problem` refuses a
level (a YAML file's or a Tiled map's declared size) whose grid would pass :func:`max_fov_bytes`,
from the numbers in the file alone, before a tile is decoded or a cell rasterised.
"""

from __future__ import annotations

import os

from stealthsim.errors import Problem
from stealthsim.level.loader import LevelSource
from stealthsim.level.schema import Level

#: Default ceiling on the compiled seen-cell grid (bytes): T * H * W booleans.
DEFAULT_MAX_FOV_BYTES = 1 << 30


def max_fov_bytes() -> int:
    """The memory limit for ``fov``; ``STEALTHSIM_MAX_FOV_MB`` overrides the 1 GiB default."""
    env = os.environ.get("STEALTHSIM_MAX_FOV_MB")
    if env:
        try:
            return int(float(env) * (1 << 20))
        except ValueError:
            pass
    return DEFAULT_MAX_FOV_BYTES


def size_problem(level: Level, source: LevelSource) -> Problem | None:
    """The problem when ``fov`` (T x H x W booleans) would exceed :func:`max_fov_bytes`."""
    w, h = level.size
    need = level.horizon * w * h
    limit = max_fov_bytes()
    if need <= limit:
        return _cells_problem(level, source, limit) or _poses_problem(
            level, source, level.horizon, limit
        )
    fit = max(limit // (w * h), 0)
    small = fit >= 1 and w * h * CELL_BYTES <= limit
    hint = f"use horizon <= {fit}" if small else "the map itself is too large"
    return source.problem(
        ("horizon",),
        f"level too large to compile: the seen-cell grid needs "
        f"{format_bytes(need)} ({count(level.horizon)} steps x {count(w)} x {count(h)} cells), the "
        f"limit is {format_bytes(limit)}; {hint} (or raise STEALTHSIM_MAX_FOV_MB)",
    )


#: Bytes the checks and the compiler hold per cell of the map beside the seen cells (wall and goal
#: grids, cell centres, walking distances): about 32, measured on a 4000 x 1000 map.
CELL_BYTES = 32


def _cells_problem(level: Level, source: LevelSource, limit: int) -> Problem | None:
    """The problem when the map's cells alone need more than ``limit`` bytes to check or compile.

    A short horizon keeps the seen-cell grid small, but every cell still costs
    :data:`CELL_BYTES` of working memory: a 30,000 x 30,000 map of horizon 1 would need 29 GB.
    """
    w, h = level.size
    need = w * h * CELL_BYTES
    if need <= limit:
        return None
    return source.problem(
        ("size",),
        f"level too large to compile: its {count(w)} x {count(h)} cells need "
        f"{format_bytes(need)} of working memory ({CELL_BYTES} bytes a cell), the limit is "
        f"{format_bytes(limit)}; use a smaller map (or raise STEALTHSIM_MAX_FOV_MB)",
    )


#: Bytes of one enemy's pose at one step (x, y, heading as float64): the compiler holds
#: ``T x n`` of them, and this grows with the enemies, not the map.
POSE_BYTES = 24


def _poses_problem(level: Level, source: LevelSource, steps: int, limit: int) -> Problem | None:
    """The problem when the enemies' poses over ``steps`` steps would exceed ``limit`` bytes."""
    n = len(level.cameras) + len(level.guards)
    need = steps * n * POSE_BYTES
    if need <= limit:
        return None
    fit = limit // (n * POSE_BYTES)
    return source.problem(
        ("horizon",),
        f"level too large to compile: the poses of its {n} enem{'y' if n == 1 else 'ies'} need "
        f"{format_bytes(need)} ({count(steps)} steps x {n} x {POSE_BYTES} bytes), the limit is "
        f"{format_bytes(limit)}; use horizon <= {fit} or fewer enemies "
        f"(or raise STEALTHSIM_MAX_FOV_MB)",
    )


def format_bytes(n: int) -> str:
    """A byte count for people: ``1.5 GiB``, ``12.0 KiB``, ``512 bytes``."""
    for unit, scale in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= scale:
            if n // scale > 10**300:  # a file's horizon or size of hundreds of digits: no float
                return f"{count(n // scale)} {unit}"
            return f"{n / scale:.1f} {unit}"
    return f"{n} bytes"


def count(n: int) -> str:
    """``n`` as digits, or ``more than 10^k`` past 300 digits (Python writes 4,300 at most)."""
    if abs(n) < 10**300:
        return str(n)
    return f"more than 10^{int((abs(n).bit_length() - 1) * 0.30102999566398120)}"
