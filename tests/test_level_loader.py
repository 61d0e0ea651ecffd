"""The safe loader: YAML text -> plain data with a line map -> Level, every problem on its line.

The bad-input cases as a user meets them (through ``stealthsim check``) are in test_cli_level.py;
here are the loader's own promises: defaults, the line map, safe tags, aliases and merge keys,
syntax-error lines, and the shape of :class:`LevelError`.
"""

from __future__ import annotations

import textwrap

import pytest

from stealthsim.errors import LevelError, Problem, StealthsimError
from stealthsim.level import Level, loader, read_source, validate_source
from stealthsim.world import check_file, check_source

MINIMAL = """\
version: 1
size: [10, 8]
start: {at: [0.5, 0.5]}
goal: {at: [9.5, 7.5]}
"""


def parse(text: str, path: str = "level.yaml") -> Level:
    return validate_source(read_source(path, textwrap.dedent(text)))


def problems_of(text: str, path: str = "level.yaml") -> list[tuple[int, str]]:
    """(line, message) of every problem the full check finds."""
    with pytest.raises(LevelError) as info:
        check_source(read_source(path, textwrap.dedent(text)))
    return [(p.line, p.message) for p in info.value.problems]


# -- defaults and plain data ---------------------------------------------------------------------


def test_defaults_of_absent_keys():
    cameras = "cameras:\n  - {at: [5.5, 5.5], heading: 0}\n"
    level = parse(MINIMAL + cameras + "guards:\n  - path: [[1.5, 1.5], [2.5, 1.5]]\n")
    assert level.horizon == 1000
    assert level.goal.radius == 1.0
    assert level.start.heading == "east"
    assert level.walls == [] and level.expect is None
    cam, guard = level.cameras[0], level.guards[0]
    assert (cam.range_cells, cam.fov_deg, cam.sweep) == (5, 90, None)
    assert (guard.range_cells, guard.fov_deg, guard.mode, guard.speed) == (5, 90, "loop", 1.0)


def test_name_defaults_to_the_file_stem():
    assert parse(MINIMAL, "levels/my-level_2.yaml").name == "my-level_2"
    assert parse(MINIMAL + "name: given\n", "other.yaml").name == "given"


def test_name_from_a_non_slug_file_stem_is_refused():
    with pytest.raises(LevelError) as info:
        parse(MINIMAL, "my level.yaml")
    assert info.value.line == 1
    assert info.value.message.startswith("name: must be a slug")
    assert "file name" in info.value.message


def test_integral_floats_are_whole_numbers_and_yaml_core_tags_are_fine():
    level = parse(MINIMAL.replace("[10, 8]", "[10.0, !!int '8']") + "name: !!str 123\n")
    assert level.size == (10, 8) and isinstance(level.size[0], int)
    assert level.name == "123"


def test_all_fields_of_a_full_level(write_level):
    path = write_level(
        """
        # a comment block first
        version: 1
        name: full.level-1
        size: [20, 10]
        horizon: 50
        start: {at: [1.5, 1.5], heading: north}
        goal: {at: [18.5, 8.5], radius: 2}
        walls:
          - rect: [5, 0, 2, 4]
          - polygon: [[10, 5], [14, 5], [12, 8]]
        cameras:
          - {at: [9.5, 1.5], range: 3, fov: 45, sweep: {from: 0, to: 90, period: 10}}
        guards:
          - {path: [[15.5, 1.5], [15.5, 4.5]], speed: 0.5, mode: pingpong, range: 2, fov: 60}
        expect:
          solvable: true
          optimal_steps: {min: 10, max: 40}
          rrt_success: {min: 0.5}
          agent_success: {max: 1}
        """
    )
    level = check_file(path)
    assert level.name == "full.level-1" and level.size == (20, 10) and level.horizon == 50
    assert level.start.heading == "north" and level.goal.radius == 2
    assert level.walls[0].rect == (5, 0, 2, 4) and len(level.walls[1].polygon) == 3
    sweep = level.cameras[0].sweep
    assert (sweep.from_deg, sweep.to_deg, sweep.period) == (0, 90, 10)
    assert level.guards[0].mode == "pingpong"
    assert level.expect.solvable is True and level.expect.optimal_steps.max == 40


# -- the line map --------------------------------------------------------------------------------


def test_line_map_points_at_keys_and_items():
    source = read_source(
        "l.yaml",
        textwrap.dedent(
            """\
            # comment
            version: 1
            cameras:
              - at: [1.5, 1.5]
                heading: 0
              - at: [2.5, 2.5]

                sweep: {from: 0, to: 90, period: 4}
            """
        ),
    )
    assert source.lines[("version",)] == 2
    assert source.lines[("cameras",)] == 3
    assert source.lines[("cameras", 0)] == 4
    assert source.lines[("cameras", 0, "heading")] == 5
    assert source.lines[("cameras", 1)] == 6
    assert source.lines[("cameras", 1, "sweep", "period")] == 8
    assert source.line_of(("cameras", 1, "sweep", "nothing", 3)) == 8  # deepest known prefix
    assert source.line_of(("nothing",)) == 2  # the document itself


def test_source_keeps_the_hash_of_the_text():
    import hashlib

    text = MINIMAL + "# x\n"
    assert read_source("a.yaml", text).sha256 == hashlib.sha256(text.encode()).hexdigest()
    assert read_source("a.yaml", MINIMAL).sha256 != read_source("a.yaml", text).sha256


# -- LevelError ----------------------------------------------------------------------------------


def test_level_error_is_a_stealthsim_error_with_sorted_located_problems():
    err = LevelError([Problem("b.yaml", 3, "late"), Problem("b.yaml", 1, "early")])
    assert isinstance(err, StealthsimError)
    assert str(err) == "b.yaml:1: early\nb.yaml:3: late"
    assert (err.path, err.line, err.message) == ("b.yaml", 1, "early")
    single = LevelError("a.yaml", 7, "boom")
    assert str(single) == "a.yaml:7: boom" and single.problems == [Problem("a.yaml", 7, "boom")]


def test_schema_problems_come_together_in_line_order():
    got = problems_of(
        """\
        version: 2
        name: tiny
        size: [10, -8]
        horizon: 20
        start: {at: [0.5, 0.5], heading: up}
        goal: {at: [9.5, 7.5], radius: -1}
        cameras:
          - {at: [5.5, 5.5], heading: 0, rnage: 3}
        """
    )
    assert [line for line, _ in got] == [1, 3, 5, 6, 8]
    assert "did you mean 'range'" in got[-1][1]


@pytest.mark.parametrize("version", ["true", "yes", "on", "'1'"])
def test_a_version_that_is_not_the_number_1_is_refused(version):
    got = problems_of(MINIMAL.replace("version: 1", f"version: {version}", 1))
    assert [line for line, _ in got] == [1] and "version" in got[0][1]  # true was taken for 1


@pytest.mark.parametrize("horizon", ["3:20", "1_000", "0b11", "!!int 3:20", "!!float 1_0.5"])
def test_numbers_yaml_1_1_would_convert_are_refused(horizon):
    """YAML 1.1 read 3:20 as 200 (base 60), 1_000 as 1000, 0b11 as 3: here they are no numbers."""
    got = problems_of(MINIMAL + f"horizon: {horizon}\n")
    assert len(got) == 1 and got[0][0] == 5, got  # the horizon's line
    assert "horizon" in got[0][1] or "not a number" in got[0][1], got


@pytest.mark.parametrize("value", ["!!bool maybe", '!!bool ""', "!!bool 1"])
def test_a_tagged_boolean_that_is_none_is_one_problem(value):
    got = problems_of(MINIMAL + f"horizon: {value}\n")
    assert len(got) == 1 and got[0][0] == 5, got  # was a KeyError traceback


def test_a_horizon_too_long_to_print_is_one_problem():
    """0x and 4,000 f's is under the 4,300-digit cap but prints as 4,817 digits (Python's limit)."""
    got = problems_of(MINIMAL + "horizon: 0x" + "f" * 4000 + "\n")
    assert len(got) == 1 and "too large to compile" in got[0][1] and "more than 10^" in got[0][1]


@pytest.mark.parametrize(
    ("text", "value"), [("010", 10), ("0x1f", 31), ("0o17", 15), ("+12", 12), ("1e2", 100.0)]
)
def test_numbers_are_read_by_yaml_1_2s_core_schema(text, value):
    source = read_source("n.yaml", f"a: {text}\n")
    assert source.data["a"] == value and type(source.data["a"]) is type(value)


# -- YAML syntax ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ("version: 1\nname: tiny\nhorizon: 20: 5\nsize: [1, 1]\n", 3),  # mapping value in a value
        ("version: 1\n\thorizon: 20\n", 2),  # a tab cannot start a token
        ("version: 1\nsize: [10, 8]\n  horizon: 5\n", 3),  # bad indentation
        ("version: 1\nwalls:\n  - rect: [1, 2, 1, 1\n", 3),  # unclosed at the end: the '['
        ("version: 1\nname: 'tiny\nsize: [1, 1]\n", 2),  # unterminated quote: where it opened
        ("version: 1\nstart: {at: [0.5, 0.5]\n", 2),  # unclosed flow mapping, no newline after
        ("version: 1\nwalls: *nope\n", 2),  # undefined alias
        ("version: 1\n---\nversion: 1\n", 2),  # two documents
    ],
)
def test_yaml_syntax_error_lines(text, line):
    with pytest.raises(LevelError) as info:
        read_source("s.yaml", text)
    assert len(info.value.problems) == 1
    assert info.value.line == line
    assert info.value.message.startswith("YAML syntax error")
    assert 1 <= info.value.line <= len(text.splitlines())


# -- safety: tags, aliases, merge keys, sizes ----------------------------------------------------


@pytest.mark.parametrize(
    "value",
    [
        "!!python/object/apply:os.system ['touch {marker}']",
        "!!python/object/new:os.system ['touch {marker}']",
        "!!python/name:os.system",
        "!!python/tuple [1, 2]",
        "!custom 5",
        "!!binary aGVsbG8=",
        "!!set {a, b}",
        "!!timestamp 2001-12-14",
    ],
)
def test_tags_that_are_not_plain_values_are_refused(tmp_path, value):
    marker = tmp_path / "ran"
    text = MINIMAL + "expect:\n  solvable: " + value.replace("{marker}", str(marker)) + "\n"
    with pytest.raises(LevelError) as info:
        read_source("t.yaml", text)
    assert [p.line for p in info.value.problems] == [6]
    assert "is not allowed in a level file" in info.value.message
    assert not marker.exists()


def test_aliases_are_expanded():
    level = parse(
        MINIMAL
        + "cameras:\n  - &cam {at: [5.5, 5.5], heading: 0, range: &r 2}\n  - *cam\n"
        + "guards:\n  - {path: [[1.5, 6.5]], heading: 0, range: *r}\n"
    )
    assert level.cameras[0] == level.cameras[1]
    assert level.guards[0].range_cells == 2


def test_merge_keys_give_way_to_explicit_keys():
    level = parse(
        MINIMAL
        + textwrap.dedent(
            """\
            cameras:
              - &cam {at: [5.5, 5.5], heading: 0, range: 2}
              - <<: *cam
                heading: 180
              - {<<: [{fov: 30}, *cam], at: [1.5, 6.5]}
            """
        )
    )
    first, second, third = level.cameras
    assert (second.at, second.heading_deg, second.range_cells) == ((5.5, 5.5), 180, 2)
    assert (third.at, third.fov_deg, third.heading_deg) == ((1.5, 6.5), 30, 0)


def test_a_merge_key_needs_a_mapping():
    with pytest.raises(LevelError) as info:
        read_source("m.yaml", MINIMAL + "walls:\n  - {<<: 5, rect: [1, 1, 1, 1]}\n")
    assert [p.line for p in info.value.problems] == [6]
    assert "merge" in info.value.message


def test_duplicate_keys_point_at_the_second_one():
    text = (
        MINIMAL + "horizon: 5\nhorizon: 6\ncameras:\n  - {at: [1.5, 1.5], at: [2, 2], heading: 0}\n"
    )
    with pytest.raises(LevelError) as info:
        read_source("d.yaml", text)
    assert [(p.line, p.message) for p in info.value.problems] == [
        (6, "duplicate key 'horizon'"),
        (8, "duplicate key 'at'"),
    ]


def test_keys_must_be_strings():
    with pytest.raises(LevelError) as info:
        read_source("k.yaml", MINIMAL + "3: three\n[a]: b\n")
    assert [p.line for p in info.value.problems] == [5, 6]
    assert all("keys must be plain strings" in p.message for p in info.value.problems)


def test_alias_expansion_is_bounded():
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for prev, name in zip("abcdefg", "bcdefgh", strict=True):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    with pytest.raises(LevelError, match="too large"):
        read_source("bomb.yaml", "\n".join(lines) + "\n")


def test_nesting_is_bounded():
    with pytest.raises(LevelError, match="nesting"):
        read_source("n.yaml", "a: " + "[" * 60 + "]" * 60 + "\n")
    with pytest.raises(LevelError):  # far deeper than the parser's own limit: still a LevelError
        read_source("n.yaml", "a: " + "[" * 20000 + "]" * 20000 + "\n")


def test_nesting_is_bounded_without_libyaml_too(monkeypatch):
    import yaml

    class PurePythonLoader(yaml.SafeLoader):
        construct_scalar_value = loader._Loader.construct_scalar_value

    monkeypatch.setattr(loader, "_Loader", PurePythonLoader)
    assert parse(MINIMAL).size == (10, 8)
    with pytest.raises(LevelError, match="nesting") as info:
        read_source("n.yaml", "a: " + "[" * 1500 + "]" * 1500 + "\n")
    assert info.value.line == 1


def test_file_size_is_bounded(tmp_path, monkeypatch):
    monkeypatch.setattr(loader, "MAX_FILE_BYTES", 100)
    path = tmp_path / "big.yaml"
    path.write_text(MINIMAL + "# " + "x" * 200 + "\n")
    with pytest.raises(LevelError, match="file too large") as info:
        read_source(path)
    assert info.value.line == 1


def test_non_utf8_points_at_the_line_of_the_bad_byte(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"version: 1\nsize: [10, 8]\nname: caf\xe9\n")
    with pytest.raises(LevelError, match="not UTF-8") as info:
        read_source(path)
    assert info.value.line == 3


@pytest.mark.parametrize(
    ("tail", "message"),
    [
        (b"name: a\x00b\n", "a NUL byte"),
        (b"name: a\x07b\n", "control characters"),
        (b"\x89PNG\r\n\x1a\n\x00\x00", "not UTF-8"),
    ],
)
def test_binary_data_is_one_problem_at_its_own_line(tmp_path, tail, message, cli):
    path = tmp_path / "binary.yaml"
    path.write_bytes(b"version: 1\nsize: [10, 8]\n" + tail)
    with pytest.raises(LevelError, match=message) as info:
        read_source(path)
    assert info.value.line == 3 and len(info.value.problems) == 1
    code, out, _ = cli("check", path)
    assert code != 0  # the check exits (SystemExit) with a failure
    assert out.count("\n") == 1 and out.startswith(f"{path}:3: ")


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(LevelError, match="no such file") as info:
        read_source(tmp_path / "nope.yaml")
    assert (info.value.path, info.value.line) == (str(tmp_path / "nope.yaml"), 1)
    with pytest.raises(LevelError, match="folder") as info:
        read_source(tmp_path)
    assert info.value.line == 1


@pytest.mark.parametrize(
    ("text", "line"),
    [("", 1), ("\n\n", 1), ("# only a comment\n", 1), ("---\n", 1), ("~\n", 1)],
)
def test_empty_documents(text, line):
    with pytest.raises(LevelError, match="empty level file") as info:
        read_source("e.yaml", text)
    assert info.value.line == line


@pytest.mark.parametrize(
    ("text", "line"),
    [("- a\n- b\n", 1), ("# comment\n\n- a\n", 3), ("just text\n", 1), ("# c\n42\n", 2)],
)
def test_non_mapping_documents(text, line):
    with pytest.raises(LevelError, match="must be a mapping") as info:
        read_source("l.yaml", text)
    assert info.value.line == line


# -- messages ------------------------------------------------------------------------------------


def test_unknown_key_did_you_mean_at_every_depth():
    got = problems_of(
        MINIMAL.replace("start: {at: [0.5, 0.5]}", "start: {at: [0.5, 0.5], headng: east}")
        + "horizn: 5\ncameras:\n  - {at: [5.5, 5.5], sweep: {form: 0, to: 90, period: 4}}\n"
        + "expect: {solvabel: true}\n"
    )
    assert len(got) == 5
    assert set(got) >= {
        (3, "unknown key 'headng' in start; did you mean 'heading'?"),
        (5, "unknown key 'horizn'; did you mean 'horizon'?"),
        (7, "unknown key 'form' in cameras[0].sweep; did you mean 'from'?"),
        (7, "missing required key 'from' in cameras[0].sweep"),
        (8, "unknown key 'solvabel' in expect; did you mean 'solvable'?"),
    }


def test_unknown_key_without_a_close_match_lists_the_allowed_keys():
    ((line, message),) = problems_of(MINIMAL + "zzz: 1\n")
    assert line == 5
    assert message == (
        "unknown key 'zzz' (allowed: cameras, expect, goal, guards, horizon, name, size, start, "
        "version, walls)"
    )


def test_success_bounds_lie_within_0_and_1():
    text = MINIMAL + "expect:\n  rrt_success: {min: 1.5}\n  agent_success: {min: 0, max: 1}\n"
    assert problems_of(text) == [
        (6, "expect.rrt_success: a success rate is within 0..1, got 1.5")  # it could never hold
    ]
