"""``stealthsim check``, ``compile``, ``schema``, ``--help`` and ``--version`` as a user runs them.

Every bad input of the level format must come out as one ``FILE:LINE: message`` line per problem
on stderr, with the line of the offending key or item, exit code 2 and no traceback.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO, SHIPPED

import stealthsim
from stealthsim.cli.app import app
from stealthsim.level import level_json_schema

STEALTHSIM = Path(sys.executable).with_name("stealthsim")

# Six lines every case starts from; what a case appends starts on line 7.
BASE = """\
version: 1
name: tiny
size: [10, 8]
horizon: 20
start: {at: [0.5, 0.5], heading: east}
goal: {at: [9.5, 7.5], radius: 1.0}
"""


def problem_lines(path: Path, stderr: str) -> list[tuple[int, str]]:
    """Every stderr line as (line, message); each must be ``PATH:LINE: message``."""
    assert "Traceback" not in stderr
    out = []
    for line in stderr.splitlines():
        m = re.fullmatch(re.escape(str(path)) + r":(\d+): (.+)", line)
        assert m, f"not a FILE:LINE: message line: {line!r}"
        out.append((int(m[1]), m[2]))
    return out


def camera(extra: str = "", at: str = "[5.5, 5.5]") -> str:
    """A camera entry on lines 7-10 (line 10 is ``extra``) that does not see the start."""
    return f"cameras:\n  - at: {at}\n    heading: 0\n    {extra or 'range: 2'}\n"


# (id, file text, expected [(line, regex on the message)])
BAD = [
    # YAML itself
    ("syntax-mapping-value", BASE.replace("horizon: 20", "horizon: 20: 5"), [(4, "YAML syntax")]),
    ("syntax-tab", BASE.replace("horizon: 20", "\thorizon: 20"), [(4, "YAML syntax")]),
    ("syntax-unclosed", BASE + "walls:\n  - rect: [1, 2, 1, 1\n", [(8, "YAML syntax")]),
    ("syntax-quote", BASE.replace("name: tiny", "name: 'tiny"), [(2, "YAML syntax")]),
    ("empty", "", [(1, "empty level file")]),
    ("comments-only", "# nothing here\n\n", [(1, "empty level file")]),
    ("list-document", "# a list\n- version: 1\n- size: [3, 3]\n", [(2, "must be a mapping")]),
    ("scalar-document", "hello\n", [(1, "must be a mapping")]),
    # keys
    (
        "unknown-key",
        BASE.replace("horizon:", "horizn:"),
        [(4, "unknown key 'horizn'; did you mean 'horizon'")],
    ),
    (
        "unknown-nested-key",
        BASE + camera("rnage: 3"),
        [(10, r"unknown key 'rnage' in cameras\[0\]; did you mean 'range'")],
    ),
    (
        "unknown-top-level-key",
        BASE + "bogus: 1\n",
        [(7, r"unknown key 'bogus' \(allowed: cameras, ")],
    ),
    (
        "missing-key",
        BASE.replace("goal: {at: [9.5, 7.5], radius: 1.0}\n", ""),
        [(1, "missing required key 'goal'")],
    ),
    (
        "missing-nested-key",
        BASE + "cameras:\n  - heading: 0\n    range: 2\n",
        [(8, r"missing required key 'at' in cameras\[0\]")],
    ),
    ("duplicate-key", BASE + "horizon: 30\n", [(7, "duplicate key 'horizon'")]),
    # types
    (
        "string-for-number",
        BASE + camera("range: '3'"),
        [(10, r"cameras\[0\]\.range: expected a number, got a string")],
    ),
    (
        "bool-for-number",
        BASE + camera("range: true"),
        [(10, r"cameras\[0\]\.range: expected a number, got a boolean")],
    ),
    (
        "string-in-size",
        BASE.replace("[10, 8]", "[10, eight]"),
        [(3, r"size\[1\]: expected a whole number, got a string")],
    ),
    (
        "bool-for-horizon",
        BASE.replace("horizon: 20", "horizon: yes"),
        [(4, "horizon: expected a whole number, got a boolean")],
    ),
    (
        "float-for-size",
        BASE.replace("[10, 8]", "[10, 8.5]"),
        [(3, r"size\[1\]: expected a whole number")],
    ),
    (
        "non-slug-name",
        BASE.replace("name: tiny", "name: 'my level/1'"),
        [(2, "name: must be a slug")],
    ),
    ("version", BASE.replace("version: 1", "version: 2"), [(1, "version")]),
    # shapes
    (
        "polygon-2-points",
        BASE + "walls:\n  - polygon: [[1, 1], [2, 2]]\n",
        [(8, "at least 3 points, got 2")],
    ),
    (
        "polygon-self-intersecting",
        BASE + "walls:\n  - rect: [4, 0, 1, 1]\n  - polygon: [[3, 3], [6, 6], [6, 3], [3, 6]]\n",
        [(9, r"walls\[1\]\.polygon is not a simple polygon")],
    ),
    ("wall-without-shape", BASE + "walls:\n  - {}\n", [(8, "exactly one of 'rect' or 'polygon'")]),
    # numbers out of range
    ("range-zero", BASE + camera("range: 0"), [(10, r"cameras\[0\]\.range: must be > 0, got 0")]),
    ("range-negative", BASE + camera("range: -2.5"), [(10, r"must be > 0, got -2\.5")]),
    (
        "speed-zero",
        BASE + "guards:\n  - path: [[5.5, 5.5], [6.5, 5.5]]\n    speed: 0\n",
        [(9, r"guards\[0\]\.speed: must be > 0")],
    ),
    (
        "period-negative",
        BASE + "cameras:\n  - at: [5.5, 5.5]\n    sweep: {from: 0, to: 90, period: -4}\n",
        [(9, r"cameras\[0\]\.sweep\.period: must be > 0")],
    ),
    ("size-zero", BASE.replace("[10, 8]", "[0, 8]"), [(3, r"size\[0\]: must be > 0")]),
    ("size-negative", BASE.replace("[10, 8]", "[10, -8]"), [(3, r"size\[1\]: must be > 0")]),
    ("horizon-zero", BASE.replace("horizon: 20", "horizon: 0"), [(4, "horizon: must be > 0")]),
    (
        "rect-width-zero",
        BASE + "walls:\n  - rect: [1, 1, 0, 1]\n",
        [(8, r"rect\[2\]: must be > 0")],
    ),
    ("fov-zero", BASE + camera("fov: 0"), [(10, r"cameras\[0\]\.fov: must be > 0")]),
    ("fov-over-360", BASE + camera("fov: 360.5"), [(10, r"cameras\[0\]\.fov: must be <= 360")]),
    (
        "guard-fov-negative",
        BASE + "guards:\n  - path: [[5.5, 5.5]]\n    heading: 0\n    fov: -30\n",
        [(10, r"guards\[0\]\.fov: must be > 0")],
    ),
    (
        "goal-radius-negative",
        BASE.replace("radius: 1.0", "radius: -1"),
        [(6, r"goal\.radius: must be >= 0")],
    ),
    # headings and enemies
    (
        "bad-heading-name",
        BASE.replace("heading: east", "heading: up"),
        [(5, "start.heading: must be one of 'east', 'north', 'west' or 'south'")],
    ),
    ("heading-in-degrees", BASE.replace("heading: east", "heading: 90"), [(5, "start.heading")]),
    (
        "stationary-guard-no-heading",
        BASE + "guards:\n  - path: [[5.5, 5.5]]\n    range: 2\n",
        [(8, r"guards\[0\]: a stationary guard \(one-point path\) needs 'heading'")],
    ),
    (
        "camera-heading-and-sweep",
        BASE
        + "cameras:\n  - at: [5.5, 5.5]\n    heading: 0\n    sweep: {from: 0, to: 90, period: 4}\n",
        [(8, r"cameras\[0\]: a camera needs exactly one of 'heading' \(static\) or 'sweep'")],
    ),
    (
        "camera-no-heading",
        BASE + "cameras:\n  - at: [5.5, 5.5]\n",
        [(8, "exactly one of 'heading'")],
    ),
    (
        "camera-outside",
        BASE + camera(at="[10.5, 5.5]"),
        [(8, r"cameras\[0\] at \[10\.5, 5\.5\] is outside the 10 x 8 map")],
    ),
    (
        "guard-waypoint-outside",
        BASE + "guards:\n  - path:\n      - [5.5, 5.5]\n      - [5.5, 9.5]\n",
        [(10, r"guards\[0\] waypoint \[5\.5, 9\.5\] is outside")],
    ),
    # placement
    (
        "start-outside",
        BASE.replace("at: [0.5, 0.5]", "at: [10.5, 0.5]"),
        [(5, r"start \[10\.5, 0\.5\] is outside the 10 x 8 map")],
    ),
    ("start-negative", BASE.replace("at: [0.5, 0.5]", "at: [0.5, -0.5]"), [(5, "outside")]),
    (
        "start-in-wall-block-style",
        BASE.replace(
            "start: {at: [0.5, 0.5], heading: east}\n",
            "start:\n  heading: east\n  at: [3.5, 3.5]\n",
        )
        + "walls:\n  - rect: [3, 3, 1, 1]\n",
        [(7, r"start \[3\.5, 3\.5\] is inside a wall")],
    ),
    (
        "goal-outside",
        BASE.replace("[9.5, 7.5]", "[9.5, 8.0]"),
        [(6, r"goal \[9\.5, 8\.0\] is outside")],
    ),
    ("goal-in-wall", BASE + "walls:\n  - rect: [9, 7, 1, 1]\n", [(6, "goal .* is inside a wall")]),
    (
        "goal-area-no-free-cell",
        BASE.replace(
            "goal: {at: [9.5, 7.5], radius: 1.0}", "goal:\n  radius: 1.5\n  at: [8.5, 6.5]"
        )
        + "walls:\n  - rect: [7, 5, 3, 3]\n",
        [(6, "the goal area has no free cell"), (8, "inside a wall")],
    ),
    (
        "start-seen-at-t0",
        BASE + "cameras:\n  - at: [3.5, 0.5]\n    heading: 180\n",
        [(5, r"start \[0\.5, 0\.5\] is seen by an enemy at t = 0")],
    ),
    (
        "start-seen-by-guard-at-t0",
        BASE + "guards:\n  - path: [[0.5, 2.5], [9.5, 2.5]]\n    fov: 360\n",
        [(5, "seen by an enemy at t = 0")],
    ),
    # safety
    (
        "python-tag",
        BASE + "expect: !!python/object/apply:os.system ['echo pwned']\n",
        [(7, "tag .*python/object/apply:os.system.* is not allowed")],
    ),
    (
        "too-large",
        BASE.replace("[10, 8]", "[5000, 5000]").replace("horizon: 20", "horizon: 100000"),
        [(4, r"level too large to compile: .*use horizon <= 42")],
    ),
    # several at once, all reported
    (
        "several",
        BASE.replace("horizon: 20", "horizon: -3").replace("heading: east", "heading: up")
        + camera("range: '3'")
        + "bogus: 1\n"
        + "guards:\n  - path: [[1, 1]]\n",
        [
            (4, "horizon: must be > 0"),
            (5, "start.heading: must be one of"),
            (10, r"cameras\[0\]\.range: expected a number"),
            (11, "unknown key 'bogus'"),
            (13, r"guards\[0\]: a stationary guard"),
        ],
    ),
    (
        "several-whole-level",
        BASE.replace("[0.5, 0.5]", "[0.5, 9.5]").replace("[9.5, 7.5]", "[-1, 7.5]")
        + camera(at="[11.5, 1.5]"),
        [(5, "start .* is outside"), (6, "goal .* is outside"), (8, r"cameras\[0\] at .* outside")],
    ),
]


@pytest.mark.parametrize(("text", "expected"), [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_check_reports_each_problem_on_its_line(write_level, cli, text, expected):
    path = write_level(text)
    code, out, err = cli("check", path)
    assert code == 2
    assert err == ""  # findings go to stdout, as a linter's
    got = problem_lines(path, out)
    assert [line for line, _ in got] == [line for line, _ in expected], got
    for (_, message), (_, pattern) in zip(got, expected, strict=True):
        assert re.search(pattern, message), (message, pattern)
    n_lines = max(len(text.splitlines()), 1)
    assert all(1 <= line <= n_lines for line, _ in got)


def test_compile_reports_the_same_problems(write_level, cli, tmp_path):
    path = write_level(BASE + camera("rnage: 3"))
    code, _, err = cli("compile", path, "-o", tmp_path / "w.npz")
    assert code == 2
    assert problem_lines(path, err) == [
        (10, "unknown key 'rnage' in cameras[0]; did you mean 'range'?")
    ]
    assert not (tmp_path / "w.npz").exists()


def test_too_large_level_fails_fast(write_level, cli):
    path = write_level(
        BASE.replace("[10, 8]", "[5000, 5000]").replace("horizon: 20", "horizon: 100000")
    )
    for command in (["check", path], ["compile", path, "-o", path.with_suffix(".npz")]):
        began = time.perf_counter()
        code, out, err = cli(*command)
        assert time.perf_counter() - began < 1.0
        assert code == 2
        ((line, message),) = problem_lines(path, out if command[0] == "check" else err)
        assert line == 4 and "use horizon <= 42" in message  # a smaller horizon that fits


def test_python_tag_is_never_executed(write_level, cli, tmp_path):
    marker = tmp_path / "pwned"
    path = write_level(BASE + f"expect: !!python/object/apply:os.system ['touch {marker}']\n")
    code, out, _ = cli("check", path)
    assert code == 2 and len(problem_lines(path, out)) == 1
    assert not marker.exists()


def test_alias_bomb_errors_quickly(tmp_path):
    lines = BASE.splitlines() + ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for prev, name in zip("abcdefghi", "bcdefghij", strict=True):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 8) + "]")
    path = tmp_path / "bomb.yaml"
    path.write_text("\n".join(lines) + "\n")
    began = time.perf_counter()
    proc = subprocess.run(
        [STEALTHSIM, "check", path], capture_output=True, text=True, timeout=20, check=False
    )
    assert time.perf_counter() - began < 20
    assert proc.returncode == 2
    ((line, message),) = problem_lines(path, proc.stdout)
    assert "too large" in message and 7 <= line <= len(lines)


def test_missing_file(cli, tmp_path):
    path = tmp_path / "nope.yaml"
    for command in (["check", path], ["compile", path]):
        code, out, err = cli(*command)
        assert code == 2
        ((line, message),) = problem_lines(path, out if command[0] == "check" else err)
        assert line == 1 and "no such file" in message


def test_folder_given_to_compile(cli, tmp_path):
    code, _, err = cli("compile", tmp_path)
    assert code == 2
    ((line, message),) = problem_lines(tmp_path, err)
    assert line == 1 and "folder" in message


def test_folder_without_levels_given_to_check(cli, tmp_path):
    code, out, _ = cli("check", tmp_path)
    assert code == 2
    ((line, message),) = problem_lines(tmp_path, out)
    assert line == 1 and "no level files" in message


def test_check_reports_every_bad_file_and_passes_good_ones(write_level, cli):
    good = write_level(BASE, name="good.yaml")
    bad1 = write_level(BASE.replace("horizon:", "horizn:"), name="bad1.yaml")
    bad2 = write_level(BASE + "walls:\n  - polygon: [[1, 1], [2, 2]]\n", name="bad2.yaml")
    code, out, err = cli("check", bad1, good, bad2)
    assert code == 2
    assert any(line.startswith("ok ") and "good.yaml" in line for line in err.splitlines())
    lines = out.splitlines()  # the findings, on stdout
    assert f"{bad1}:4: unknown key 'horizn'; did you mean 'horizon'?" in lines
    assert f"{bad2}:8: walls[0]: a polygon needs at least 3 points, got 2" in lines
    assert "Traceback" not in err


def test_check_quiet_prints_nothing_for_valid_levels(write_level, cli):
    code, out, err = cli("check", "--quiet", write_level(BASE))
    assert (code, out, err) == (0, "", "")


# a guard walking 7 cells and back at 0.5 per step: period 28 steps, longer than the horizon 20
SLOW_GUARD = "guards:\n  - path: [[1.5, 5.5], [8.5, 5.5]]\n    speed: 0.5\n    mode: pingpong\n"


@pytest.mark.parametrize("quiet", [False, True], ids=["default", "quiet"])
def test_check_warns_about_a_horizon_shorter_than_the_period(write_level, cli, quiet):
    path = write_level(BASE + SLOW_GUARD)
    code, out, err = cli("check", *(["--quiet"] if quiet else []), path)
    assert code == 0  # a warning never fails the check
    assert all(line.startswith("ok ") for line in err.splitlines())  # findings: stdout
    warnings = out.splitlines()
    assert warnings == [
        f"{path}:4: warning: horizon 20 is shorter than the enemies' common period 28 steps; "
        "compiled to 28 steps so that every step is exact"
    ]
    assert any(line.startswith("ok ") for line in err.splitlines()) is not quiet
    if not quiet:  # the ok line states the compiled horizon, as compile does
        assert any(line.startswith("ok ") and "T=28," in line for line in err.splitlines())
    code, out, err = cli("check", write_level(BASE.replace("20", "28") + SLOW_GUARD))
    assert code == 0 and out == "" and "warning" not in err and "note" not in err


def test_check_still_reports_problems_beside_a_warning(write_level, cli):
    good = write_level(BASE + SLOW_GUARD, name="warned.yaml")
    bad = write_level(BASE.replace("horizon:", "horizn:"), name="bad.yaml")
    code, out, _ = cli("check", good, bad)
    assert code == 2
    lines = out.splitlines()
    assert f"{bad}:4: unknown key 'horizn'; did you mean 'horizon'?" in lines
    assert sum(f"{good}:4: warning: horizon 20 is shorter" in line for line in lines) == 1


@pytest.mark.parametrize("path", SHIPPED, ids=[str(p.relative_to(REPO)) for p in SHIPPED])
def test_every_shipped_level_passes_check(path, cli):
    code, _, err = cli("check", path)
    assert code == 0, err
    assert "Traceback" not in err and "ok" in err


def test_check_searches_a_folder(cli):
    from stealthsim.level.files import find_level_files

    code, _, err = cli("check", REPO / "levels")
    assert code == 0, err
    everything = find_level_files([REPO / "levels"])  # the YAML levels and the Tiled samples
    assert len(everything) > len(SHIPPED)
    assert err.count("ok ") == len(everything)


def test_shipped_levels_give_no_warning_or_note(cli):
    code, out, err = cli("check", REPO / "levels")
    assert code == 0, err
    assert out == "" and all(line.startswith("ok ") for line in err.splitlines()), out + err


# -- compile -------------------------------------------------------------------------------------


def test_compile_writes_the_documented_arrays(write_level, cli, tmp_path):
    path = write_level(BASE + camera())
    target = tmp_path / "out" / "world.npz"
    code, out, err = cli("compile", path, "-o", target)
    assert code == 0, err
    assert out == "" and f"wrote {target}" in err
    with np.load(target, allow_pickle=False) as data:
        assert {"walls", "goal", "fov", "start", "enemies", "meta"} <= set(data.files)
        assert data["walls"].shape == data["goal"].shape == (8, 10)
        assert data["walls"].dtype == data["goal"].dtype == data["fov"].dtype == np.bool_
        assert data["fov"].shape == (20, 8, 10)
        np.testing.assert_array_equal(data["start"], [0, 0, 0])
        assert np.issubdtype(data["start"].dtype, np.integer)
        assert data["enemies"].shape == (20, 1, 3)
        np.testing.assert_array_equal(data["enemies"][7, 0], [5.5, 5.5, 0.0])
        meta = json.loads(str(data["meta"]))
    assert meta["name"] == "tiny" and meta["format_version"] == 1
    assert meta["stealthsim_version"] == stealthsim.__version__
    assert meta["source_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()


def test_compile_names_the_output_after_the_level(write_level, cli, tmp_path, monkeypatch):
    path = write_level(BASE.replace("name: tiny", "name: my-level"))
    monkeypatch.chdir(tmp_path)
    code, _, err = cli("compile", path)
    assert code == 0, err
    assert (tmp_path / "my-level.npz").is_file()


def test_compile_refuses_an_output_that_is_not_npz(write_level, cli, tmp_path):
    code, _, err = cli("compile", write_level(BASE), "-o", tmp_path / "w.txt")
    assert code == 2
    assert "Traceback" not in err and ".npz" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "w.txt").exists()


# -- schema, help, version -----------------------------------------------------------------------

TOP_KEYS = set("version name size horizon start goal walls cameras guards expect".split())


def test_schema_prints_valid_json_with_every_top_level_key(cli):
    code, out, err = cli("schema")
    assert code == 0, err
    schema = json.loads(out)
    assert TOP_KEYS <= set(schema["properties"])
    assert schema == level_json_schema()
    assert set(schema["required"]) >= {"version", "size", "start", "goal"}


def test_schema_to_a_file(cli, tmp_path):
    code, out, _ = cli("schema", "-o", tmp_path / "s.json")
    assert code == 0 and out == ""
    assert json.loads((tmp_path / "s.json").read_text()) == level_json_schema()


def test_version(cli):
    code, out, _ = cli("--version")
    assert code == 0
    assert out.strip() == f"stealthsim {stealthsim.__version__}"


def test_python_dash_m_runs_the_command_line(tmp_path):
    """``python -m stealthsim`` is the ``stealthsim`` script: output, user errors and exit codes."""
    run = [sys.executable, "-m", "stealthsim"]
    done = subprocess.run([*run, "--version"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == f"stealthsim {stealthsim.__version__}"
    missing = tmp_path / "missing.yaml"
    done = subprocess.run(
        [*run, "check", str(missing)], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr
    said = (done.stdout + done.stderr).strip()  # check reports a level's problems on stdout
    assert str(missing) in said and len(said.splitlines()) == 1


def test_help_lists_every_command(cli):
    code, out, _ = cli("--help")
    assert code == 0
    names = {c.name or c.callback.__name__.replace("_", "-") for c in app.registered_commands}
    names |= {g.name for g in app.registered_groups}
    assert {"check", "compile", "schema"} <= names
    for name in names:
        assert re.search(rf"^\W*{re.escape(name)}\s", out, re.MULTILINE), name


def test_console_script_runs():
    proc = subprocess.run(
        [STEALTHSIM, "--version"], capture_output=True, text=True, timeout=60, check=False
    )
    assert proc.returncode == 0 and proc.stdout.strip() == f"stealthsim {stealthsim.__version__}"


# -- usage errors and odd paths --------------------------------------------------------------


@pytest.mark.parametrize("argv", [[], ["check"], ["check", "--bogus", "x.yaml"]])
def test_usage_errors_exit_2_without_traceback(cli, argv):
    code, _, err = cli(*argv)
    assert code == 2 and "Traceback" not in err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["check"], "Missing argument"),
        (["check", "--bogus", "x.yaml"], "No such option: --bogus"),
        (["compile", "x.yaml", "-o"], "requires an argument"),
        (["train", "x.yaml", "--out", "o", "--epochs", "-1"], "Invalid value for '--epochs'"),
        (["compare", "x.yaml", "--out", "o", "--runs", "abc"], "Invalid value for '--runs'"),
        (["frobnicate"], "No such command"),
    ],
)
def test_usage_errors_are_one_error_line(cli, argv, message):
    """Not typer's framed box: one ``error:`` line like every other user mistake."""
    code, out, err = cli(*argv)
    assert code == 2 and out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith("error: ") and message in line


def test_a_tab_in_the_indentation_is_named(write_level, cli):
    path = write_level(BASE.replace("start: {", "start:\n\tat: [0.5, 0.5]\nx: {"))
    code, out, _ = cli("check", path)
    assert code == 2
    assert problem_lines(path, out) == [
        (6, "YAML syntax error: a tab character; YAML indents with spaces only")
    ]


def test_a_compiled_world_is_not_a_level_file(write_level, cli, tmp_path):
    level = write_level(BASE)
    world = tmp_path / "tiny.npz"
    assert cli("compile", level, "-o", world)[0] == 0
    code, out, _ = cli("check", world)
    assert code == 2
    assert problem_lines(world, out) == [
        (1, "a compiled world (.npz) or other archive, not a level file")
    ]


def test_outputs_onto_a_folder_or_under_a_file_are_one_line(write_level, cli, tmp_path):
    level = write_level(BASE)
    (tmp_path / "out.npz").mkdir()
    (tmp_path / "file").write_text("")
    for argv, message in [
        (["compile", level, "-o", tmp_path / "out.npz"], "is a directory"),
        (["schema", "-o", tmp_path / "file" / "s.json"], "file is a file, not a folder"),
    ]:
        code, _, err = cli(*argv)
        assert code == 2 and err.count("\n") == 1 and message in err, err


def test_a_path_with_a_space_keeps_the_file_line_format(tmp_path, cli):
    folder = tmp_path / "my levels"
    folder.mkdir()
    path = folder / "a.yaml"
    path.write_text(BASE.replace("horizon:", "horizn:"))
    code, out, _ = cli("check", path)
    assert code == 2
    assert problem_lines(path, out) == [(4, "unknown key 'horizn'; did you mean 'horizon'?")]
