"""Shared fixtures: the CLI runner, tiny hand-drawn worlds and level files."""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pytest

from stealthsim.cli import main
from stealthsim.world.world import World

REPO = Path(__file__).resolve().parents[1]
"""The repository root: tests name files from here, never from the working directory."""
LEVELS = REPO / "levels"
SHIPPED = sorted(p for ext in ("yaml", "yml") for p in LEVELS.glob(f"**/*.{ext}"))
"""Every shipped YAML level."""
FIG6, FIG7, FIG9 = (LEVELS / "paper" / f"{name}.yaml" for name in ("fig6", "fig7", "fig9"))
TRAIN = sorted((LEVELS / "train").glob("*.yaml"))
"""The shipped training levels."""

CORRIDOR = """
#########
#S.....G#
#########
"""
"""A corridor of seven free cells, from S facing east to G, for :func:`grid_world`."""


def grid_world(
    rows: list[str] | str,
    horizon: int = 50,
    fov: np.ndarray | None = None,
    heading: int = 0,
    name: str = "tiny",
) -> World:
    """Build a :class:`World` from ASCII art, top row first (so y = 0 is the *last* row).

    ``#`` wall, ``S`` start, ``G`` goal cell, ``.`` free. ``fov`` ([T, H, W] bool) defaults to
    nothing seen. ``goal_xy`` is the centre of the ``G`` cells, or of the map when there is no
    ``G``. No enemies are recorded; tests that need enemy positions build levels instead.
    """
    if isinstance(rows, str):
        rows = [r for r in textwrap.dedent(rows).strip().splitlines()]
    grid = np.array([list(r) for r in rows[::-1]])
    walls = grid == "#"
    goal = grid == "G"
    (sy,), (sx,) = np.nonzero(grid == "S")
    h, w = walls.shape
    if fov is None:
        fov = np.zeros((horizon, h, w), dtype=bool)
    if goal.any():
        gy, gx = np.argwhere(goal).mean(axis=0)
        goal_xy = np.array([gx + 0.5, gy + 0.5])
    else:  # no goal cell: the map's centre (the mean of no cells would be NaN, with a warning)
        goal_xy = np.array([w / 2.0, h / 2.0])
    return World(
        walls=walls,
        goal=goal,
        fov=fov.astype(bool),
        start=np.array([sx, sy, heading]),
        goal_xy=goal_xy,
        enemies=np.zeros((fov.shape[0], 0, 3)),
        enemy_kind=np.zeros(0, np.int8),
        enemy_range=np.zeros(0),
        enemy_fov=np.zeros(0),
        meta={"name": name, "version": 1},
    )


def _arrays(world: World) -> dict[str, np.ndarray]:
    return {k: v.copy() for k, v in vars(world).items() if isinstance(v, np.ndarray)}


def _assert_unchanged(world: World, before: dict[str, np.ndarray]) -> None:
    for name, array in before.items():
        nan = array.dtype.kind in "fc"  # NaN marks "none" in float arrays (e.g. enemy_sweep)
        same = np.array_equal(getattr(world, name), array, equal_nan=nan)
        assert same, f"a test changed {name} of a shared world"


@pytest.fixture(scope="session")
def fig9() -> World:
    """The paper's Fig. 9 level, compiled once per session; checked unchanged at the end."""
    from stealthsim import load_level

    world = load_level(FIG9)
    before = _arrays(world)
    yield world
    _assert_unchanged(world, before)


@pytest.fixture(scope="session")
def train_levels() -> list[World]:
    """The shipped training levels, compiled once per session; checked unchanged at the end."""
    from stealthsim import load_level

    worlds = [load_level(p) for p in TRAIN]
    before = [_arrays(w) for w in worlds]
    yield worlds
    for world, arrays in zip(worlds, before, strict=True):
        _assert_unchanged(world, arrays)


def interrupted_training(worlds, cfg, epoch: int, checkpoint: Path, every: int):
    """Train ``worlds`` until a Ctrl-C at the end of ``epoch``; the checkpoint's state then.

    The checkpoint is written every ``every`` epochs and at the interrupt.
    """
    from stealthsim.agent import TrainState, train

    def stop(report) -> None:
        if report.epoch == epoch:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        train(worlds, cfg, progress=stop, checkpoint=checkpoint, checkpoint_every=every)
    return TrainState.load(checkpoint)


@pytest.fixture
def corridor():
    """:data:`CORRIDOR` as a world: ``corridor(horizon=50, heading=0, fov=None)``."""

    def _corridor(**kwargs) -> World:
        return grid_world(CORRIDOR, **kwargs)

    return _corridor


@pytest.fixture
def make_grid_world():
    return grid_world


@pytest.fixture
def write_level(tmp_path: Path):
    """Write a YAML level text (dedented) to a file and return its path."""

    def _write(text: str, name: str = "level.yaml") -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
        return path

    return _write


class Result(NamedTuple):
    """One in-process run of the console script: exit code, stdout, stderr."""

    code: int
    stdout: str
    stderr: str


def exit_code(exc: SystemExit) -> int:
    """The process exit code of a ``SystemExit``: ``None`` is 0, any non-int (a message) is 1."""
    if exc.code is None:
        return 0
    return exc.code if isinstance(exc.code, int) else 1


@pytest.fixture
def cli(capsys: pytest.CaptureFixture[str]):
    """Run ``stealthsim ARGS`` in-process: ``cli(*args) -> Result(code, stdout, stderr)``.

    Arguments are turned into strings (paths may be passed as they are). ``stealthsim.cli.main``
    is what the console script calls, so user errors exit 2 with one line, as in a shell; the
    output is what ``capsys`` captured since the last read, stdout and stderr apart.
    """

    def _run(*args: object) -> Result:
        try:
            main([str(a) for a in args])
            code = 0
        except SystemExit as exc:
            code = exit_code(exc)
        captured = capsys.readouterr()
        return Result(code, captured.out, captured.err)

    return _run


#: A tiny hall with one pacing guard: the level the API, compare and verdict tests replay on.
TINY_HALL = """
version: 1
name: tiny-hall
size: [12, 5]
horizon: 80
start: {at: [1.5, 2.5], heading: east}
goal: {at: [10.5, 2.5], radius: 0.5}
walls:
  - rect: [0, 0, 12, 1]
  - rect: [0, 4, 12, 1]
guards:
  - path: [[5.5, 3.5], [5.5, 1.5]]
    speed: 0.25
    mode: pingpong
    range: 2
    fov: 90
"""
