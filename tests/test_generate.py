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
import yaml

import stealthsim
from stealthsim.agent.replay import entry_phases
from stealthsim.errors import LevelError, StealthsimError
from stealthsim.level.generate import (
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


def generate_cli(cli, out: Path, *args: str) -> list[Path]:
    """``stealthsim generate --out OUT ARGS`` through typer's runner; the files written."""
    result = cli("generate", "--out", out, *args)
    assert result.code == 0, result.stdout + result.stderr
    return sorted(out.glob("*.yaml"))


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


# -- determinism ----------------------------------------------------------------------------------


def test_the_same_seed_writes_byte_identical_files_and_another_seed_others(tmp_path, cli):
    args = ["--count", "6", "--seed", "7", "--size", "20", "16"]
    first = generate_cli(cli, tmp_path / "a", *args)
    second = generate_cli(cli, tmp_path / "b", *args)
    assert [p.name for p in first] == [p.name for p in second]
    assert len(first) == 6
    assert all(a.read_bytes() == b.read_bytes() for a, b in zip(first, second, strict=True))

    other = generate_cli(cli, tmp_path / "c", "--count", "6", "--seed", "8", "--size", "20", "16")
    assert {p.name for p in other}.isdisjoint(p.name for p in first)  # the seed is in the name
    assert {body(p.read_text()) for p in other}.isdisjoint(body(p.read_text()) for p in first)


def test_a_level_does_not_depend_on_count_or_on_other_levels(tmp_path, cli):
    few = generate_cli(cli, tmp_path / "few", "--count", "2", "--seed", "3")
    many = generate_cli(cli, tmp_path / "many", "--count", "4", "--seed", "3")
    assert len(few) == 2 and len(many) == 4
    for path in few:  # gen-rooms-s3-000, gen-hall-s3-001
        assert path.read_bytes() == (tmp_path / "many" / path.name).read_bytes()
    # index by index, the library gives the same text as the command
    assert (tmp_path / "few" / "gen-hall-s3-001.yaml").read_text() == generate_level(
        1, GenerateOptions(seed=3)
    ).text


def test_the_header_says_how_to_make_it_again(tmp_path, cli):
    (path,) = generate_cli(
        cli, tmp_path, "--count", "1", "--seed", "11", "--style", "maze", "--guards", "1:1"
    )
    assert path.name == "gen-maze-s11-000.yaml"
    head = path.read_text().split("version: 1")[0]
    assert head.startswith("# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json")
    assert "level 0 of:\n#   stealthsim generate --seed 11 --style maze --guards 1:1\n" in head
    assert "Style maze:" in head and "1 guard" in head and "safe share" in head
    doc = yaml.safe_load(path.read_text())
    assert doc["expect"]["solvable"] is True and 0.5 <= doc["expect"]["safe_phases"]["min"] <= 1


# -- options --------------------------------------------------------------------------------------


@pytest.mark.parametrize("style", STYLES)
def test_each_style_respects_size_and_enemy_counts(tmp_path, style, cli):
    paths = generate_cli(
        cli, tmp_path, "--count", "4", "--seed", "5", "--style", style,
        "--size", "22", "15", "--cameras", "1:2", "--guards", "0:2",
    )  # fmt: skip
    assert len(paths) == 4
    for path in paths:
        assert path.name.startswith(f"gen-{style}-s5-")
        level = check_file(path)
        assert level.size == (22, 15)
        assert 1 <= len(level.cameras) <= 2 and 0 <= len(level.guards) <= 2
        assert path.read_text().count(f"# Style {style}:") == 1


def test_exact_counts_and_drawn_sizes(tmp_path, cli):
    paths = generate_cli(
        cli, tmp_path, "--count", "6", "--seed", "1", "--cameras", "2", "--guards", "1"
    )
    styles = []
    for path in paths:
        level = check_file(path)
        assert (len(level.cameras), len(level.guards)) == (2, 1)
        assert 30 <= level.width <= 40 and 20 <= level.height <= 30
        styles.append(path.name.split("-")[1])
    assert sorted(styles) == sorted(STYLES * 2)  # the default 'mix' takes the styles in turn


def test_generated_levels_pass_stealthsim_check_without_warnings(tmp_path, cli):
    generate_cli(cli, tmp_path, "--count", "3", "--seed", "9", "--size", "16", "12")
    code, out, err = cli("check", tmp_path)
    assert code == 0, err
    assert err.count("ok ") == 3 and "warning" not in err and "note" not in err


def test_an_existing_folder_keeps_the_files_it_does_not_write(tmp_path, cli):
    keep = tmp_path / "mine.yaml"
    keep.write_text("# not a generated level\n")
    stale = tmp_path / "gen-rooms-s2-000.yaml"
    stale.write_text("stale\n")
    result = cli("generate", "--out", tmp_path, "--count", "1", "--seed", "2")
    assert result.code == 0
    assert keep.read_text() == "# not a generated level\n"
    assert stale.read_text().startswith("# yaml-language-server")
    output = result.stdout + result.stderr
    assert "replaced 1 existing" in output and "1 other level files" in output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--guards", "3:1"], "--guards 3:1: the low end 3 is larger than the high end 1"),
        (["--guards", "x"], "--guards: expected a range A:B"),
        (["--cameras", "1:2:3"], "--cameras: expected a range A:B"),
        (["--cameras", "-1:2"], "--cameras: expected a range A:B"),
        (["--cameras", "0:99"], "at most 12 per level"),
        (["--size", "5", "20"], "--size: the width must be within 12..200 cells, got 5"),
        (["--size", "20", "x"], "Invalid value for '--size'"),
        (["--style", "roms"], "--style must be one of rooms, hall, maze, mix, got 'roms'"),
        (["--min-safe", "1.5"], "Invalid value for '--min-safe'"),
        (["--count", "0"], "Invalid value for '--count'"),
        (["--seed", "-1"], "Invalid value for '--seed'"),
    ],
)
def test_bad_options_are_one_line_and_exit_2(tmp_path, cli, args, message):
    code, out, err = cli("generate", "--out", tmp_path / "out", *args)
    assert code == 2 and out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith("error: ") and message in line
    assert not (tmp_path / "out").exists()


def test_an_out_that_is_a_file_is_one_line(tmp_path, cli):
    (tmp_path / "file").write_text("")
    code, _, err = cli("generate", "--out", tmp_path / "file", "--count", "1")
    assert code == 2
    (line,) = err.strip().splitlines()
    assert line.startswith("error: ") and "is a file" in line


def test_an_impossible_request_is_a_one_line_error(tmp_path, cli, monkeypatch):
    import stealthsim.level.generate as gen

    monkeypatch.setattr(gen, "MAX_ATTEMPTS", 3)
    argv = ["generate", "--out", tmp_path, "--count", "1", "--style", "hall", "--size", "12", "12"]
    code, _, err = cli(*argv, "--guards", "12", "--cameras", "12", "--min-safe", "1")
    assert code == 2
    (line,) = err.strip().splitlines()
    assert "no 12x12 hall level with a safe share >= 1 in 3 attempts" in line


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


def test_the_help_states_the_defaults_the_library_uses(cli):
    from stealthsim.level.generate import DEFAULT_CAMERAS, DEFAULT_GUARDS

    code, out, _ = cli("generate", "--help")
    assert code == 0
    text = " ".join(out.replace("│", " ").split())
    for option, defaults in (("Cameras", DEFAULT_CAMERAS), ("Guards", DEFAULT_GUARDS)):
        listed = ", ".join(f"{s} {a}:{b}" for s, (a, b) in defaults.items())
        assert f"{option} per level, A:B inclusive or N (default: {listed})." in text
