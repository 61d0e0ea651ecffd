"""Hostile option values at the command line (issue 17): zero, negative, huge, NaN and inf are
one line and exit 2 before anything runs, never a traceback, a hang or a half-done output."""

from __future__ import annotations

import pytest
from test_report import LEVEL

HUGE = str(10**30)


def _one_line(result, code: int = 2) -> str:
    assert result.code == code, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.fixture
def hall(tmp_path):
    path = tmp_path / "hall.yaml"
    path.write_text(LEVEL.lstrip())
    return path


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["batch", "{dir}", "-m", "rrt", "--runs", HUGE, "--no-cache"], "--runs must be within"),
        (["sweep", "{level}", "-m", "rrt", "--set", "horizon=20", "--runs", HUGE], "--runs must"),
        (["diff", "{level}", "{level}", "-m", "rrt", "--runs", HUGE], "--runs must be within"),
        (["compare", "{level}", "--no-qcon", "--rrt", "--runs", HUGE], "RRT runs must be within"),
        (["report", "{level}", "--rrt-runs", HUGE], "RRT runs must be within 1..100000"),
    ],
    ids=["batch", "sweep", "diff", "compare", "report"],
)
def test_a_huge_number_of_runs_is_one_line_not_a_hang(cli, hall, tmp_path, args, message):
    args = [a.format(dir=hall.parent, level=hall) for a in args]
    if args[0] != "batch":
        args += ["--out", str(tmp_path / "out")]
    result = cli(*args)
    assert message in _one_line(result)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--max-speed", "inf"], "maximum speed must be a positive number, got inf"),
        (["--extend", "inf"], "RRT edge length must be a positive number, got inf"),
        (["--iterations", HUGE], "RRT iterations must be within 1..10000000"),
    ],
)
def test_compare_refuses_rrt_values_it_cannot_run_or_save(cli, hall, tmp_path, args, message):
    result = cli("compare", hall, "--out", tmp_path / "out", "--no-qcon", "--rrt", *args)
    assert message in _one_line(result)
    assert not (tmp_path / "out").exists()


def test_batch_refuses_more_rrt_iterations_than_it_can_hold(cli, hall):
    result = cli("batch", hall.parent, "-m", "rrt", "--runs", "1", "--rrt-iterations", HUGE,
                 "--no-cache", "-j", "1")  # fmt: skip
    assert "--rrt-iterations must be within 1..10000000" in _one_line(result)


@pytest.mark.parametrize("fps", ["0", "nan", "inf", "1e-300"])
def test_render_checks_the_film_before_the_picture(cli, hall, tmp_path, fps):
    still, film = tmp_path / "r.png", tmp_path / "a.gif"
    result = cli("render", hall, "-o", still, "--animate", film, "--fps", fps)
    assert "frames per second must be within 0.01..1000" in _one_line(result)
    assert not still.exists() and not film.exists()


def test_render_a_film_of_no_known_kind_writes_no_picture(cli, hall, tmp_path):
    still = tmp_path / "r.png"
    result = cli("render", hall, "-o", still, "--animate", tmp_path / "a.xyz")
    assert "animations are .gif or .mp4" in _one_line(result)
    assert not still.exists()


def test_render_a_step_beyond_64_bits_is_one_line(cli, hall, tmp_path):
    result = cli("render", hall, "-o", tmp_path / "r.png", "--t", HUGE)
    assert "--t must be a step within 0..1000000000000" in _one_line(result)


def test_train_refuses_more_time_samples_than_it_can_count(cli, hall, tmp_path):
    result = cli("train", hall, "--out", tmp_path / "tr", "--seeds", "1", "--epochs", "1",
                 "--start", "scratch", "--time-samples", HUGE)  # fmt: skip
    assert "time samples must be in 1..1000000" in _one_line(result)


def test_simulate_refuses_more_steps_than_it_can_keep(cli, hall, tmp_path):
    result = cli("simulate", hall, "--out", tmp_path / "sim", "--max-steps", HUGE)
    assert "--max-steps" in _one_line(result)
