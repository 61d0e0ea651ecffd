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
