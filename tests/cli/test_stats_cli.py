"""``stealthsim stats``: JSON, CSV and user errors."""

from __future__ import annotations

import json

import pytest
from test_metrics import CORRIDOR, L, grid_run

from stealthsim.trajectory import save_trajectories


# -- the stats command ---------------------------------------------------------------------------
@pytest.fixture
def corridor_files(tmp_path, write_level):
    level = write_level(CORRIDOR)
    runs = tmp_path / "runs.json"
    save_trajectories(runs, [grid_run(), grid_run(method="optimal")])
    return level, runs


def test_stats_json_is_parseable(corridor_files, cli):

    level, runs = corridor_files
    result = cli("stats", runs, "--level", level, "--json")
    assert result.code == 0
    doc = json.loads(result.stdout)
    assert doc["level"] == "corridor" and len(doc["rows"]) == 2
    assert doc["rows"][0]["near_miss"] == pytest.approx(194 / L)
    assert set(doc["by_method"]) == {"qcon", "optimal"}
    # the one summary function, over every run, named so
    qcon = doc["by_method"]["qcon"]
    assert qcon["runs"] == 1 and qcon["mean_near_miss_all"] == pytest.approx(194 / L)
    assert "near_miss" not in qcon


def test_stats_csv(corridor_files, tmp_path, cli):

    level, runs = corridor_files
    result = cli("stats", runs, "--level", level, "--format", "csv")
    assert result.code == 0
    lines = result.stdout.splitlines()
    assert lines[0].split(",")[:7] == ["file", "index", "level", "method", "success", "reason",
                                       "danger"]  # fmt: skip
    assert len(lines) == 3


@pytest.mark.parametrize(
    "args",
    [
        ["stats", "missing.json", "--level", "{level}"],
        ["stats", "{bad}", "--level", "{level}"],
        ["stats", "{runs}", "--level", "missing.yaml"],
        ["stats", "{runs}", "--level", "{level}", "--json", "--format", "csv"],
        ["stats", "{offmap}", "--level", "{level}"],
    ],
)
def test_stats_bad_input_exits_2_in_one_line(args, corridor_files, tmp_path, cli):
    level, runs = corridor_files
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    offmap = tmp_path / "offmap.json"
    save_trajectories(offmap, [grid_run(cells=[0, 1, 2, 30], actions=[1, 1, 1])])
    argv = [a.format(level=level, runs=runs, bad=bad, offmap=offmap) for a in args]
    code, out, err = cli(*argv)
    assert code == 2
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert out == ""
