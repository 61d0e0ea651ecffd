"""``stealthsim report``: the command and its user errors."""

from __future__ import annotations

import json

from test_report import LEVEL, walk

from stealthsim.trajectory import save_trajectories


def test_report_command_runs_the_planners(tmp_path, cli):

    level = tmp_path / "hall.yaml"
    level.write_text(LEVEL.lstrip())
    runs = tmp_path / "qcon.json"
    save_trajectories(runs, [walk()])
    out = tmp_path / "report"
    result = cli(
        "report", level, "--out", out, "--trajectory", runs, "--rrt-runs", "1", "--no-animation"
    )
    assert result.code == 0, result.stdout + result.stderr
    stats = json.loads((out / "stats.json").read_text())
    methods = [r["method"] for r in stats["rows"]]
    assert methods.count("optimal") == 1 and methods.count("rrt") == 1 and "qcon" in methods
    text = (out / "static.html").read_text(encoding="utf-8")
    assert "Exact search: solvable" in text and "image/gif" not in text
    text = (out / "index.html").read_text(encoding="utf-8")
    assert "Exact search: solvable" in text and 'id="ss-data"' in text
    for method in ("optimal", "rrt", "qcon"):
        assert f'"name":"{method}"' in text


def test_report_command_user_error_exits_2(tmp_path, cli):
    code, _, err = cli("report", tmp_path / "missing.yaml", "--out", tmp_path / "r")
    assert code == 2
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_report_of_a_compare_json_counts_every_run_once(tmp_path, cli):
    """compare.json's optimal and RRT runs are not run again by the report's planners."""
    level = tmp_path / "hall.yaml"
    level.write_text(LEVEL.lstrip())
    cmp = tmp_path / "cmp"
    result = cli("compare", level, "--out", cmp, "--rrt", "--no-qcon")
    assert result.code == 0, result.stderr
    given = json.loads((cmp / "compare.json").read_text())["methods"]
    out = tmp_path / "report"
    args = ("--trajectory", cmp / "compare.json", "--rrt-runs", "3", "--no-animation")
    result = cli("report", level, "--out", out, *args)
    assert result.code == 0, result.stderr
    stats = json.loads((out / "stats.json").read_text())
    for method in ("optimal", "rrt"):
        assert stats["means"][method]["runs"] == len(given[method]["trajectories"])
    rrt = [json.dumps(r["points"]) for r in json.loads((out / "trajectories.json").read_text())]
    assert len(rrt) == len(set(rrt))  # no run twice
    assert "RRT: 3 of 3" not in (out / "static.html").read_text(encoding="utf-8")


def test_report_qcon_replays_the_shipped_first_time_model(tmp_path, cli):
    """``report --qcon`` with no model replays the shipped model, as compare does."""
    from stealthsim import methods as registry
    from stealthsim.world import load_world

    level = tmp_path / "hall.yaml"
    level.write_text(LEVEL.lstrip())
    out = tmp_path / "report"
    argv = ("report", level, "--out", out, "--qcon", "--no-planners", "--no-animation")
    result = cli(*argv)
    assert result.code == 0, result.stderr
    runs = json.loads((out / "trajectories.json").read_text())
    shipped = registry.solve("qcon", load_world(level), registry.QconOptions())
    assert [r["method"] for r in runs] == ["qcon"] * len(shipped.trajectories) == ["qcon"] * 20
    assert [r["points"] for r in runs] == [t.to_dict()["points"] for t in shipped.trajectories]
    assert {r["seed"] for r in runs} == {0, 1}
