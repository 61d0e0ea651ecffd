"""``stealthsim generate``: random levels that pass check, are solvable and are reproducible.

Every property is checked on the files as written, read back through the real loader
(``stealthsim.load_level``, ``check_file``) and judged by the exact search, never by assumption.
"""

from __future__ import annotations

import hashlib
import math
import re
from pathlib import Path

import numpy as np
import pytest

import stealthsim
from stealthsim.agent.replay import entry_phases
from stealthsim.errors import LevelError, StealthsimError
from stealthsim.generate import (
    MAX_PERIOD,
    MIN_HORIZON,
    SAFE_RUNS,
    STYLES,
    GenerateOptions,
    generate_level,
    parse_range,
)
from stealthsim.level.loader import read_source
from stealthsim.level.schema import SLUG_PATTERN
from stealthsim.planners.search import entry_safety, plan_optimal
from stealthsim.world import GUARD, check_file, check_source
from stealthsim.world.enemies import common_period


def body(text: str) -> str:
    """The level without its comments and name: what makes two levels the same level."""
    return "\n".join(line for line in text.splitlines() if not line.startswith(("#", "name:")))


def assert_sound(path: Path) -> tuple[float, np.ndarray]:
    """Everything a generated level promises, checked on the file: its safe share and walls."""
    text = path.read_text(encoding="utf-8")
    lines = text.splitlines()
    assert lines[0].startswith("# yaml-language-server: $schema=")
    assert "stealthsim generate --seed" in text
    level = check_file(path)  # what `stealthsim check` runs
    assert level.name == path.stem
    assert re.fullmatch(SLUG_PATTERN, level.name)
    world = stealthsim.load_level(path)
    walls = world.walls

    # the enemies: a whole common period, the horizon covering it, nobody inside a wall
    period = common_period(level)
    assert period is not None and period <= MAX_PERIOD
    assert level.horizon == max(MIN_HORIZON, period)
    for cam in level.cameras:
        assert not walls[int(cam.at[1]), int(cam.at[0])]
        assert cam.sweep is None or float(cam.sweep.period).is_integer()
    for guard in level.guards:
        assert guard.speed in (0.5, 1.0)
    guard_xy = world.enemies[:period, world.enemy_kind == GUARD, :2]
    cells = np.floor(guard_xy).astype(int)
    assert not walls[cells[..., 1], cells[..., 0]].any(), "a guard walks through a wall"

    # start and goal on free cells, the start unseen at t = 0
    sx, sy = int(world.start[0]), int(world.start[1])
    assert not walls[sy, sx] and not world.fov[0, sy, sx]
    gx, gy = (int(v) for v in np.floor(level.goal.at))
    assert not walls[gy, gx]

    # solvable as recorded: phase 0 by the optimal search, the share of safe entry phases
    assert level.expect is not None and level.expect.solvable is True
    assert plan_optimal(world).solvable
    share = float(entry_safety(world, entry_phases(world, SAFE_RUNS)).mean())
    recorded = level.expect.safe_phases.min
    assert recorded == math.floor(share * 10 + 1e-9) / 10
    assert share >= recorded >= 0.5
    assert f"safe share {share:.1f}" in text
    return share, walls


# -- the property test ----------------------------------------------------------------------------


def test_200_seeds_give_valid_solvable_distinct_levels(tmp_path):
    sizes = np.random.default_rng(2024).integers(12, 19, size=(200, 2))
    bodies, walls, styles = set(), set(), []
    for seed in range(200):
        options = GenerateOptions(seed=seed, size=(int(sizes[seed, 0]), int(sizes[seed, 1])))
        generated = generate_level(seed % 6, options)  # index % 3 picks the style under 'mix'
        path = tmp_path / generated.file_name
        path.write_text(generated.text, encoding="utf-8")
        share, wall_grid = assert_sound(path)
        assert share == pytest.approx(generated.safe_share)
        assert generated.level.size == options.size
        styles.append(generated.style)
        bodies.add(hashlib.sha256(body(generated.text).encode()).hexdigest())
        walls.add(
            hashlib.sha256(np.packbits(wall_grid).tobytes() + bytes(wall_grid.shape)).digest()
        )
    assert len(bodies) == 200, "two seeds gave the same level"
    assert len(walls) >= 195  # wall grids (alone) differ too, but for a rare small-map clash
    assert all(styles.count(s) >= 66 for s in STYLES)


@pytest.mark.parametrize(
    ("text", "expected"), [("2:5", (2, 5)), (" 0:0 ", (0, 0)), ("3", (3, 3)), ("0:12", (0, 12))]
)
def test_parse_range(text, expected):
    assert parse_range(text, "--guards") == expected


def test_options_are_checked_in_the_library_too():
    with pytest.raises(StealthsimError, match="--min-safe must be within 0..1"):
        GenerateOptions(min_safe=2.0)
    with pytest.raises(StealthsimError, match="--cameras: expected 0 <= A <= B"):
        GenerateOptions(cameras=(3, 1))
    with pytest.raises(StealthsimError, match="--seed must be a whole number >= 0"):
        GenerateOptions(seed=-3)


# -- the schema's new expectation -----------------------------------------------------------------

LEVEL = """\
version: 1
name: tiny
size: [10, 8]
start: {at: [0.5, 0.5]}
goal: {at: [9.5, 7.5]}
expect:
  safe_phases: {min: %s}
"""


def test_safe_phases_is_an_expectation_within_0_and_1():
    level = check_source(read_source("tiny.yaml", LEVEL % "0.7"))
    assert level.expect.safe_phases.min == 0.7
    with pytest.raises(LevelError) as exc:
        check_source(read_source("tiny.yaml", LEVEL % "1.5"))
    assert [str(p) for p in exc.value.problems] == [
        "tiny.yaml:7: expect.safe_phases: a share of entry phases is within 0..1, got 1.5"
    ]
