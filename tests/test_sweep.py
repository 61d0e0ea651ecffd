"""`stealthsim sweep`: the --set grammar, the grid of derived levels, outputs, one-line errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from stealthsim.batch import InProcessExecutor, MethodOptions, ResultCache
from stealthsim.errors import StealthsimError
from stealthsim.level.loader import read_source
from stealthsim.sweep import apply_values, parse_path, parse_set, plan_sweep, run_sweep

# Line numbers matter: guards[0].speed is on line 9, cameras[0].range on line 15.
LEVEL = """\
version: 1
name: hall
size: [12, 6]
horizon: 80
start: {at: [1.5, 1.5], heading: east}
goal: {at: [10.5, 1.5], radius: 0.5}
guards:
  - path: [[1.5, 4.5], [10.5, 4.5]]
    speed: 0.5
    mode: pingpong
    range: 1.5
cameras:
  - at: [6.5, 5.5]
    heading: 270
    range: 2
    fov: 60
"""
OPTIONS = MethodOptions(runs=3, rrt_iterations=300)


@pytest.fixture
def level(tmp_path: Path) -> Path:
    path = tmp_path / "hall.yaml"
    path.write_text(LEVEL)
    return path


def test_set_grammar():
    s = parse_set("guards[0].speed=0.25:1.5:6")
    assert s.loc == ("guards", 0, "speed")
    assert s.values == (0.25, 0.5, 0.75, 1.0, 1.25, 1.5)
    assert parse_set("cameras[1].range=4,6,8").values == (4, 6, 8)
    assert parse_set("horizon=100:200:3").values == (100, 150, 200)  # whole numbers stay whole
    assert parse_set("horizon=1:2:3").values == (1.0, 1.5, 2.0)
    assert parse_set("guards[0].mode=loop,pingpong").values == ("loop", "pingpong")
    assert parse_set("goal.radius=1e-1,2").values == (0.1, 2)
    assert parse_set("start.at[0] = 1.5").loc == ("start", "at", 0)
    assert parse_path("a[1][2].b") == ("a", 1, 2, "b")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("guards[0].speed", "expected PATH=VALUES"),
        ("guards[0]..speed=1", "bad path 'guards[0]..speed'"),
        ("guards[x].speed=1", "bad path"),
        ("guards[0].speed=1:2", "a range is start:stop:count"),
        ("guards[0].speed=a:2:3", "the range start must be a number, got 'a'"),
        ("guards[0].speed=1:2:x", "the count must be a whole number"),
        ("guards[0].speed=1:2:0", "the count must be in 1..10000"),
        ("guards[0].speed=1,,2", "empty value"),
        ("guards[0].speed=[1]", "not a plain value"),
        ("name=a,b", "'name' cannot be swept"),
    ],
)
def test_bad_set_syntax_names_the_set(text, message):
    with pytest.raises(StealthsimError) as info:
        parse_set(text)
    assert str(info.value).startswith(f"--set {text}: ")
    assert message in str(info.value)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("guards[3].speed=1", "no guards[3] (guards has 1 item)"),
        ("walls[0].rect=1", "the level has no walls"),
        ("guards[0].speed.x=1", "guards[0].speed is not a mapping"),
        ("guards[0].sped=1,2", ":8: unknown key 'sped' in guards[0]; did you mean 'speed'?"),
        ("guards[0].speed=0.5,-1", "guards[0].speed=-1 gives an invalid level: "),
        ("cameras[0].range=2,x", "cameras[0].range=x gives an invalid level: "),
    ],
)
def test_bad_path_or_value_is_one_line_naming_the_set(level, text, message):
    source = read_source(level)
    with pytest.raises(StealthsimError) as info:
        plan_sweep(source, [parse_set("horizon=80,90"), parse_set(text)])
    msg = str(info.value)
    assert msg.startswith(f"--set {text}: "), msg
    assert message in msg
    assert "\n" not in msg


def test_invalid_value_points_at_the_files_line(level):
    with pytest.raises(StealthsimError) as info:
        plan_sweep(read_source(level), [parse_set("guards[0].speed=-1")])
    assert f"{level}:9: guards[0].speed: must be > 0" in str(info.value)


def test_grid_points_are_validated_combinations(level):
    source = read_source(level)
    sets = [parse_set("guards[0].speed=0.5,1"), parse_set("cameras[0].range=1:3:3")]
    points = plan_sweep(source, sets)
    assert [p.params for p in points] == [
        {"guards[0].speed": s, "cameras[0].range": r} for s in (0.5, 1) for r in (1, 2, 3)
    ]
    assert points[4].spec.data["guards"][0]["speed"] == 1
    assert points[4].spec.data["cameras"][0]["range"] == 2
    assert points[4].spec.name == "hall" and points[4].spec.label == "p004"
    assert source.data["guards"][0]["speed"] == 0.5  # the file's data is untouched
    # a value the file leaves at its default can be swept too
    assert apply_values(source.data, [(parse_set("guards[0].fov=45"), 45)])["guards"][0]["fov"]


def test_sweep_results_follow_the_parameter(level, tmp_path):
    # moving the goal along the safe row changes the optimal path by one step per cell
    source = read_source(level)
    sets = [parse_set("goal.at[0]=6.5:10.5:3")]
    result = run_sweep(
        source, sets, ("optimal",), OPTIONS, InProcessExecutor(), cache=ResultCache(tmp_path)
    )
    assert [r["optimal_steps"] for r in result.rows] == [5, 7, 9]
    assert [r["solvable"] for r in result.rows] == [True, True, True]
    # the point equal to the file itself shares the cache with the batch
    again = run_sweep(
        source, [parse_set("goal.at[0]=10.5")], ("optimal",), OPTIONS, InProcessExecutor(),
        cache=ResultCache(tmp_path),
    )  # fmt: skip
    assert again.report.stats.cached == 1 and not again.report.stats.run


def test_temporary_plots_of_a_killed_run_are_removed_by_the_next(level, tmp_path):
    """A SIGKILL mid-write leaves a temporary plot behind; the next run removes it."""
    import subprocess
    import sys

    from stealthsim.io import TEMP_PREFIX
    from stealthsim.sweep import write_sweep

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)  # fmt: skip
    plots = tmp_path / "out" / "plots"
    plots.mkdir(parents=True)
    stale = plots / f"{TEMP_PREFIX}{dead.stdout.strip()}-success_rate.png.k2j3h4g5.png"
    legacy = plots / ".success_rate.png.a1b2c3d4.png"  # an older version's name
    for f in (stale, legacy):
        f.write_bytes(b"\x89PNG half")
    source = read_source(level)
    result = run_sweep(
        source, [parse_set("goal.at[0]=6.5:10.5:2")], ("optimal",), OPTIONS, InProcessExecutor()
    )
    write_sweep(result, tmp_path / "out")
    names = sorted(p.name for p in plots.iterdir())
    assert names and all(n.endswith(".png") and not n.startswith(".") for n in names), names


def test_every_point_has_its_own_qcon_verdict_in_the_rows_csv_and_words(level):
    import stealthsim
    from stealthsim import methods
    from stealthsim.api.batches import batch_methods
    from stealthsim.sweep import sweep_csv

    source = read_source(level)
    sets = [parse_set("guards[0].speed=0.5,2")]
    chosen, options, blobs = batch_methods("optimal,qcon", None, 3, None)
    result = run_sweep(source, sets, chosen, options, InProcessExecutor(), model=blobs)
    assert result.judged() == ["qcon"]
    header, *lines = sweep_csv(result).splitlines()
    column = header.split(",").index("qcon_verdict")
    for row, line, speed in zip(result.rows, lines, (0.5, 2), strict=True):
        # the point's verdict is the one QCON gives on that variant of the level alone
        data = LEVEL.replace("speed: 0.5", f"speed: {speed}")
        point = level.with_name(f"point-{row['point']}.yaml")
        point.write_text(data)
        alone = methods.solve("qcon", stealthsim.load_level(point), methods.QconOptions(runs=3))
        assert row["verdicts"]["qcon"] == alone.facts["verdict"]
        assert line.split(",")[column] == alone.facts["verdict"]["kind"]
    said = result.verdict_lines()
    assert said == [
        f"point {r['point']} (guards[0].speed={s}): qcon: {r['verdicts']['qcon']['sentence']}"
        for r, s in zip(result.rows, ("0.5", "2"), strict=True)
    ]
    # a sweep without a judged method has none: its files are as they were
    plain = run_sweep(source, sets, ("optimal",), OPTIONS, InProcessExecutor())
    assert not plain.judged() and not plain.verdict_lines()
    assert "verdicts" not in plain.rows[0] and "verdict" not in sweep_csv(plain)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("cameras[0].range=2:4:1_0", "the count must be a whole number"),  # int() read 10
        ("cameras[0].range=2:4:\u0663", "the count must be a whole number"),  # int() read 3
        ("cameras[0].range=0x" + "f" * 300 + ":1:3", "too large"),  # an OverflowError
        ("cameras[0].range=0x" + "f" * 4000, "too large a number"),  # str() refused to print it
        ("cameras[0].range=!!bool 1", "not a plain value"),  # a KeyError
    ],
)
def test_set_values_are_read_as_a_level_files_numbers_or_refused_in_one_short_line(text, message):
    with pytest.raises(StealthsimError, match=message) as info:
        parse_set(text)
    assert "\n" not in str(info.value) and len(str(info.value)) < 200


def test_a_range_count_may_be_written_in_hexadecimal():
    assert parse_set("horizon=100:200:0x3").values == (100, 150, 200)
