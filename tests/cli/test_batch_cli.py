"""``stealthsim batch``: exit codes, JUnit and JSON reports, workers, trained models."""

from __future__ import annotations

import json
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import test_batch
from test_batch import PASSING, room

from stealthsim.batch import (
    MethodOptions,
)

folder = test_batch.folder  # the fixture, shared with the library tests


FAST = ["--runs", "4", "--rrt-iterations", "400"]


def test_invalid_file_is_reported_and_nothing_runs(folder, tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    junit = tmp_path / "report.xml"
    code, _, err = cli("batch", folder, *FAST, "--junit", junit, "-o", "r.json")
    assert code == 2
    assert f"{folder / 'broken.yaml'}:7: unknown key 'sped'" in err
    assert "nothing was run" in err
    assert not (tmp_path / ".stealthsim-cache").exists()  # no job ran
    cases = ET.parse(junit).getroot().findall(".//testcase")
    assert [(c.get("classname"), c.get("name")) for c in cases] == [("broken.yaml", "valid level")]
    assert "broken.yaml:7:" in cases[0].find("error").get("message")
    doc = json.loads((tmp_path / "r.json").read_text())
    assert doc["ok"] is False and doc["counts"]["invalid_files"] == 1 and doc["levels"] == []


def test_failing_expectation_exit_1_with_junit_and_json(folder, tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (folder / "broken.yaml").unlink()
    junit, report = tmp_path / "report.xml", tmp_path / "results.json"
    code, _, err = cli("batch", folder, *FAST, "-j", "1", "--junit", junit, "-o", report)
    assert code == 1
    hard = folder / "sub" / "hard.yaml"
    assert f"{hard}:14: optimal_steps = 9, expected within [20, 40]" in err  # the bound's line
    assert "1 of 5 expectations failed" in err

    suite = ET.parse(junit).getroot()
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("5", "1", "0")
    cases = {(c.get("classname"), c.get("name")): c for c in suite.iter("testcase")}
    assert set(cases) == {
        ("easy.yaml", "solvable"),
        ("easy.yaml", "optimal_steps"),
        ("easy.yaml", "rrt_success"),
        ("sub/hard.yaml", "solvable"),
        ("sub/hard.yaml", "optimal_steps"),
    }
    failure = cases["sub/hard.yaml", "optimal_steps"].find("failure")
    assert failure.get("message") == "optimal_steps = 9, expected within [20, 40]"
    assert failure.text == f"{hard}:14: optimal_steps = 9, expected within [20, 40]"
    assert all(
        c.find("failure") is None
        for k, c in cases.items()
        if k != ("sub/hard.yaml", "optimal_steps")
    )

    doc = json.loads(report.read_text())
    assert doc["ok"] is False and doc["counts"]["failed"] == 1
    easy, hard = doc["levels"]
    assert (easy["level"], easy["file"], hard["file"]) == ("easy", "easy.yaml", "sub/hard.yaml")
    assert easy["solvable"] is True and easy["optimal_steps"] == 9
    assert set(easy["methods"]) == {"optimal", "rrt"}
    rrt = easy["methods"]["rrt"]
    assert rrt["runs"] == 4 and rrt["seeds"] == [0, 1, 2, 3]
    assert rrt["success_rate"] == easy["rrt_success"] >= 0.5
    assert easy["methods"]["optimal"]["mean_steps_success"] == 9
    verdict = {v["name"]: v for v in hard["expect"]}["optimal_steps"]
    assert (verdict["status"], verdict["measured"]) == ("fail", 9)


def test_all_hold_exit_0_and_out_dir(tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "levels").mkdir()
    (tmp_path / "levels" / "easy.yaml").write_text(room("easy", **PASSING))
    (tmp_path / "levels" / "plain.yaml").write_text(room("plain").replace("expect:\n", ""))
    code, _, err = cli("batch", "levels", *FAST, "-j", "1", "--out", "out", "--junit", "r.xml")
    assert code == 0, err
    assert "all 3 expectations hold" in err
    trajectories = json.loads((tmp_path / "out/easy/optimal.json").read_text())
    assert trajectories[0]["method"] == "optimal" and trajectories[0]["steps"] == 9
    assert len(json.loads((tmp_path / "out/easy/rrt.json").read_text())) == 4
    assert (tmp_path / "out/easy/paths.png").stat().st_size > 1000
    # a level without expectations still shows up in the CI report
    names = {(c.get("classname"), c.get("name")) for c in ET.parse("r.xml").iter("testcase")}
    assert ("plain.yaml", "completed") in names


def test_workers_1_and_2_give_identical_results(folder, tmp_path, cli, monkeypatch):
    (folder / "broken.yaml").unlink()
    monkeypatch.chdir(tmp_path)
    for n in ("1", "2"):
        code, _, err = cli("batch", folder, *FAST, "-j", n, "--no-cache", "-o", f"w{n}.json")
        assert code == 1, err
    assert "2 local processes" in err
    one, two = Path("w1.json").read_bytes(), Path("w2.json").read_bytes()
    assert one == two  # byte for byte, although the jobs came back in another order
    doc = json.loads(one)
    assert [len(lv["methods"]["rrt"]["seeds"]) for lv in doc["levels"]] == [4, 4]


def test_qcon_with_a_trained_folder(tmp_path, cli, monkeypatch):
    from stealthsim import load_level
    from stealthsim.agent import QconModel, entry_phases, simulate
    from stealthsim.planners.search import entry_safety
    from stealthsim.trajectory import load_trajectories

    monkeypatch.chdir(tmp_path)
    level = tmp_path / "easy.yaml"
    level.write_text(room("easy", **PASSING))
    code, _, err = cli(
        "train",
        level,
        "--out",
        "agent",
        "--epochs",
        "30",
        "--time-samples",
        "100",
        "--hidden",
        "8",
        "--seeds",
        "2",
        "--runs",
        "2",
    )
    assert code == 0, err
    # what the batch must find, computed here without it: each seed's greedy replays
    world = load_level(level)
    models = [QconModel.load(f"agent/seed-{s}/model.npz") for s in (0, 1)]
    per_seed = [[t.success for t in simulate(m, world, runs=4)] for m in models]
    rate = sum(map(sum, per_seed)) / 8
    share = float(entry_safety(world, entry_phases(world, 10)).mean())

    def batch(bound: str) -> tuple[int, dict, str]:
        extra = {"agent_success": bound, "safe_phases": f"{{min: {share}}}"}
        level.write_text(room("easy", **PASSING, **extra))
        code, _, err = cli(
            "batch", level, *FAST, "-j", "1", "--model", "agent", "-o", "r.json", "--out", "out"
        )
        return code, json.loads(Path("r.json").read_text()), err

    # a band around the independent value holds, one beside it fails: the verdict is checked
    code, doc, err = batch(f"{{min: {max(rate - 0.01, 0)}, max: {min(rate + 0.01, 1)}}}")
    assert code == 0, err
    # each replay the batch kept, judged from the world's grids alone: it ends in a goal cell
    # and no point of it stands in a cell seen at its time
    kept = load_trajectories("out/easy/qcon.json")
    judged = [_reaches_goal_unseen(world, t) for t in kept]
    assert len(kept) == 8 and [t.success for t in kept] == judged
    assert sum(judged) / 8 == pytest.approx(rate)
    lv = doc["levels"][0]
    qcon = lv["methods"]["qcon"]
    assert qcon["runs"] == 8 and qcon["model_seeds"] == [0, 1]
    assert lv["agent_success"] == qcon["success_rate"] == pytest.approx(rate)
    success = qcon["success"]
    assert success["seeds"] == 2 and success["per_seed"] == [sum(o) / 4 for o in per_seed]
    assert lv["agent_interval"] == success["interval"]
    assert success["interval_method"] == "bootstrap over seeds"
    assert lv["safe_phase_share"] == pytest.approx(share)
    verdicts = {v["name"]: v for v in lv["expect"]}
    assert verdicts["agent_success"]["status"] == "pass"
    assert verdicts["agent_success"]["measured"] == pytest.approx(rate)
    assert verdicts["safe_phases"]["status"] == "pass"
    wrong = f"{{min: {rate + 0.05}}}" if rate <= 0.9 else f"{{max: {rate - 0.05}}}"
    code, doc, err = batch(wrong)
    assert code == 1, err
    verdict = {v["name"]: v for v in doc["levels"][0]["expect"]}["agent_success"]
    assert verdict["status"] == "fail" and "agent_success = " in err

    # one seed's model file: a single seed, labelled so
    code, _, err = cli(
        "batch", level, *FAST, "-j", "1", "--model", "agent/seed-1/model.npz", "-o", "one.json"
    )
    one = json.loads(Path("one.json").read_text())["levels"][0]["methods"]["qcon"]
    assert one["success"]["single_seed"] and one["success"]["per_seed"] == [sum(per_seed[1]) / 4]

    # a file that is not a model, a folder without models: one line, exit 2
    Path("bad.npz").write_text("nope")
    code, _, err = cli("batch", level, "--model", "bad.npz")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "bad.npz" in err
    Path("empty").mkdir()
    code, _, err = cli("batch", level, "--model", "empty")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "no model.npz" in err


def _reaches_goal_unseen(world, trajectory) -> bool:
    """Success as a player would check it: the last cell is a goal cell, no cell was seen."""
    pts = np.asarray(trajectory.points)
    t = pts[:, 0].astype(np.int64)
    x, y = np.floor(pts[:, 1]).astype(np.int64), np.floor(pts[:, 2]).astype(np.int64)
    seen = world.fov[world.time_index(t), y, x].any()
    return bool(world.goal[y[-1], x[-1]]) and not bool(seen)


def test_bad_invocations_are_one_line(tmp_path, cli):
    code, _, err = cli("batch", tmp_path / "missing")
    assert code == 2 and "no such file or folder" in err and len(err.strip().splitlines()) == 1
    (tmp_path / "empty").mkdir()
    code, _, err = cli("batch", tmp_path / "empty")
    assert code == 2 and "no level files" in err
    level = tmp_path / "x.yaml"
    level.write_text(textwrap.dedent(room("x", **PASSING)))
    code, _, err = cli("batch", level, "--workers", "0")
    assert code == 2 and "--workers" in err


def test_the_rrt_budget_help_is_true(cli):
    from stealthsim.batch import BATCH_RRT_ITERATIONS
    from stealthsim.planners.rrt import RrtConfig

    assert MethodOptions().rrt_iterations == BATCH_RRT_ITERATIONS
    assert BATCH_RRT_ITERATIONS < RrtConfig().iterations  # a budget of its own, and smaller
    code, out, _ = cli("batch", "--help")
    assert code == 0
    text = " ".join(out.replace("│", " ").split())  # rich's box, wrapped at any width
    assert f"Default {BATCH_RRT_ITERATIONS:,}: batch's own budget" in text
    assert f"planner's {RrtConfig().iterations:,}" in text


def test_an_internal_error_is_a_junit_error_and_the_other_levels_still_run(
    tmp_path, cli, monkeypatch
):

    from stealthsim import methods as registry

    monkeypatch.chdir(tmp_path)
    root = tmp_path / "levels"
    root.mkdir()
    for name in ("a", "bad", "c"):
        (root / f"{name}.yaml").write_text(room(name, solvable="true"))
    solve = registry.solve

    def buggy(method, world, options=None):
        if world.name == "bad" and method == "optimal":
            raise ZeroDivisionError("a bug in one job")
        return solve(method, world, options)

    monkeypatch.setattr(registry, "solve", buggy)
    junit, report = tmp_path / "report.xml", tmp_path / "results.json"
    code, _, err = cli(
        "batch", root, "--methods", "optimal", "-j", "1", "--junit", junit, "-o", report
    )
    assert code == 1
    assert "bad.yaml: internal error in optimal: ZeroDivisionError: a bug in one job" in err
    suite = ET.parse(junit).getroot()
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("4", "0", "1")
    cases = {(c.get("classname"), c.get("name")): c for c in suite.iter("testcase")}
    error = cases[("bad.yaml", "internal error")].find("error")
    assert error.get("type") == "ZeroDivisionError"
    assert "optimal: ZeroDivisionError: a bug in one job" in error.get("message")
    assert "Traceback" in error.text and "buggy" in error.text
    assert cases[("bad.yaml", "solvable")].find("skipped") is not None  # not measured
    for ok in ("a.yaml", "c.yaml"):  # the other levels ran and passed
        case = cases[(ok, "solvable")]
        assert case.find("failure") is None and case.find("skipped") is None
    doc = json.loads(report.read_text())
    assert doc["counts"]["errors"] == 1
    levels = {lv["file"]: lv for lv in doc["levels"]}
    assert levels["a.yaml"]["solvable"] is True and "errors" not in levels["a.yaml"]
    assert levels["bad.yaml"]["errors"][0]["type"] == "ZeroDivisionError"
    cached = list((tmp_path / ".stealthsim-cache").rglob("*.json"))
    assert len(cached) == 2  # the two good jobs are cached, the broken one is not
