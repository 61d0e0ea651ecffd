"""``stealthsim generate``: seeds, styles, counts, folders and user errors."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from test_generate import body

from stealthsim.generate import (
    STYLES,
    GenerateOptions,
    generate_level,
)
from stealthsim.world import check_file


def generate_cli(cli, out: Path, *args: str) -> list[Path]:
    """``stealthsim generate --out OUT ARGS`` through typer's runner; the files written."""
    result = cli("generate", "--out", out, *args)
    assert result.code == 0, result.stdout + result.stderr
    return sorted(out.glob("*.yaml"))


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
    assert err.count("ok ") == 3 and out == ""  # no finding: no warning, no note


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
    import stealthsim.generate as gen

    monkeypatch.setattr(gen, "MAX_ATTEMPTS", 3)
    argv = ["generate", "--out", tmp_path, "--count", "1", "--style", "hall", "--size", "12", "12"]
    code, _, err = cli(*argv, "--guards", "12", "--cameras", "12", "--min-safe", "1")
    assert code == 2
    (line,) = err.strip().splitlines()
    assert "no 12x12 hall level with a safe share >= 1 in 3 attempts" in line


def test_the_help_states_the_defaults_the_library_uses(cli):
    from stealthsim.generate import DEFAULT_CAMERAS, DEFAULT_GUARDS

    code, out, _ = cli("generate", "--help")
    assert code == 0
    text = " ".join(out.replace("│", " ").split())
    for option, defaults in (("Cameras", DEFAULT_CAMERAS), ("Guards", DEFAULT_GUARDS)):
        listed = ", ".join(f"{s} {a}:{b}" for s, (a, b) in defaults.items())
        assert f"{option} per level, A:B inclusive or N (default: {listed})." in text
