"""The planner commands end to end: ``stealthsim solve`` and ``stealthsim compare``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import TINY_HALL, grid_world


@pytest.fixture(autouse=True)
def _own_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """compare --train caches its models: in this test's folder, never the working directory."""
    monkeypatch.setenv("STEALTHSIM_CACHE_DIR", str(tmp_path / "cache"))


@pytest.fixture
def hall(write_level) -> Path:
    return write_level(TINY_HALL, "tiny-hall.yaml")


@pytest.fixture
def sealed(tmp_path: Path) -> Path:
    world = grid_world(
        """
        #######
        #S.#G.#
        #######
        """,
        name="sealed",
    )
    path = tmp_path / "sealed.npz"
    world.save(path)
    return path


def test_solve_json_is_one_document_and_json_lines_one_object_per_line(
    hall: Path, sealed: Path, cli
) -> None:
    code, stdout, _ = cli("solve", str(hall), str(sealed), "--json-lines")
    assert code == 0
    lines = [json.loads(line) for line in stdout.splitlines()]
    code, stdout, _ = cli("solve", str(hall), str(sealed), "--json")
    assert code == 0
    assert json.loads(stdout) == lines  # one JSON document: the list of the same objects
    assert [row["level"] for row in lines] == ["tiny-hall", "sealed"]
    for row in lines:
        assert {"level", "solvable", "optimal_steps", "trajectory"} <= set(row)
        assert row["trajectory"]["method"] == "optimal"
    solved, unsolved = lines
    assert solved["solvable"] is True and solved["optimal_steps"] > 0
    assert solved["trajectory"]["steps"] == solved["optimal_steps"]
    assert solved["trajectory"]["success"] is True
    assert len(solved["trajectory"]["actions"]) == solved["optimal_steps"]
    assert unsolved["solvable"] is False and unsolved["optimal_steps"] is None
    assert unsolved["trajectory"]["reason"] == "no_path"


def test_solve_table_is_the_result_on_stdout_at_full_width(hall: Path, cli) -> None:
    # results go to stdout (`stealthsim solve levels > f` keeps them), at full width when
    # stdout is not a terminal: no cell cut short, no ANSI codes
    code, stdout, stderr = cli("solve", str(hall))
    assert code == 0 and "tiny-hall" in stdout and "yes" in stdout
    assert "…" not in stdout and "\x1b[" not in stdout
    assert "tiny-hall" not in stderr


def test_solve_out_writes_path_and_safe_region(hall: Path, tmp_path: Path, cli) -> None:
    out = tmp_path / "solved"
    code, stdout, _ = cli("solve", str(hall), "--json", "--out", str(out))
    assert code == 0
    (row,) = json.loads(stdout)
    trajectory = json.loads((out / "tiny-hall.optimal.json").read_text())
    assert trajectory == row["trajectory"]
    with np.load(out / "tiny-hall.safe.npz") as data:
        safe = data["safe"]
    assert safe.shape == (80, 5, 12) and safe.dtype == bool
    assert safe[0, 2, 1]  # the start is safe since the level is solvable
    assert row["safe_cells_at_start"] == int(safe[0].sum())


def test_bad_level_path_is_exit_2_without_traceback(tmp_path: Path) -> None:
    missing = tmp_path / "no-such-level.yaml"
    proc = subprocess.run(
        [sys.executable, "-c", "from stealthsim.cli import main; main()", "solve", str(missing)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "no-such-level.yaml" in proc.stderr
    assert proc.stdout == ""


def test_compare_with_rrt(hall: Path, tmp_path: Path, cli) -> None:
    out = tmp_path / "cmp"
    argv = ["compare", str(hall), "--rrt", "--no-qcon", "--runs", "4", "--seed", "3", "--no-plot"]
    code, stdout, stderr = cli(*argv, "--out", str(out))
    assert code == 0, stderr
    report = json.loads((out / "compare.json").read_text())
    assert report["level"] == "tiny-hall" and report["solvable"] is True
    assert set(report["methods"]) == {"optimal", "rrt"}
    optimal, rrt = report["methods"]["optimal"], report["methods"]["rrt"]
    assert optimal["runs"] == 1 and optimal["success_rate"] == 1.0
    assert optimal["mean_steps_all"] == optimal["mean_steps_success"] == report["optimal_steps"]
    assert optimal["mean_turns_success"] == optimal["mean_turns_all"] > 0
    assert rrt["runs"] == 4 and rrt["seeds"] == [3, 4, 5, 6]
    assert [t["seed"] for t in rrt["trajectories"]] == [3, 4, 5, 6]
    assert rrt["success_rate"] == sum(t["success"] for t in rrt["trajectories"]) / 4
    core = {"steps", "path_length", "turns", "waits", "danger", "near_miss"}
    for entry in (optimal, rrt):
        assert {f"mean_{k}_{over}" for k in core for over in ("all", "success")} <= set(entry)
        assert all(core <= set(t["metrics"]) for t in entry["trajectories"])
    assert rrt["mean_turns_all"] is None  # no discrete actions ...
    assert rrt["mean_waits_all"] is not None  # ... but it can stand still
    assert "arrival time" in rrt["steps_are"] and "steps_are" not in optimal
    segments = [len(t["points"]) - 1 for t in rrt["trajectories"] if t["success"]]
    assert rrt["mean_segments_success"] == pytest.approx(sum(segments) / len(segments))  # segments
    # the two averages are what their names say: over every run, over the successful ones
    steps = [t["steps"] for t in rrt["trajectories"]]
    won = [t["steps"] for t in rrt["trajectories"] if t["success"]]
    assert rrt["mean_steps_all"] == pytest.approx(sum(steps) / len(steps))
    assert rrt["mean_steps_success"] == pytest.approx(sum(won) / len(won))
    # At one cell a step the RRT needs at least 10 - 1.5 steps to enter the goal cell at x = 10.
    assert all(t["points"][-1][0] >= 8.5 for t in rrt["trajectories"] if t["success"])
    assert "rrt" in stdout and "optimal" in stdout and "arrival time" in stdout
    assert "steps (successes)" in stdout
    # each method's runs as a trajectory file, which stats reads, and compare.json as well
    for method in ("optimal", "rrt"):
        saved = json.loads((out / method / "trajectories.json").read_text())
        assert saved == [{k: v for k, v in t.items() if k != "metrics"}
                         for t in report["methods"][method]["trajectories"]]  # fmt: skip
    for source in (out / "compare.json", out / "rrt" / "trajectories.json"):
        code, stats_out, stderr = cli("stats", str(source), "-l", str(hall), "--json")
        assert code == 0, stderr
        doc = json.loads(stats_out)
        assert len(doc["rows"]) == (5 if source.name == "compare.json" else 4)
        by = doc["by_method"]["rrt"]
        assert by["mean_steps_all"] == pytest.approx(rrt["mean_steps_all"])
    # Same seeds, same answer.
    code, _, _ = cli(*argv, "--out", str(tmp_path / "again"))
    again = json.loads((tmp_path / "again" / "compare.json").read_text())
    for key in ("trajectories", "mean_danger_all", "mean_steps_success", "success_rate"):
        assert again["methods"]["rrt"][key] == rrt[key]


def test_compare_rejects_model_and_train_together(hall: Path, tmp_path: Path, cli) -> None:
    argv = ["compare", str(hall), "--model", "m.npz", "--train", str(hall), "--out", str(tmp_path)]
    code, _, stderr = cli(*argv)
    assert code == 2 and "either --model or --train" in stderr


def test_compare_bad_rrt_flag_is_a_user_error(hall: Path, tmp_path: Path, cli) -> None:
    argv = ["compare", str(hall), "--rrt", "--no-qcon", "--goal-bias", "2", "--out", str(tmp_path)]
    code, _, stderr = cli(*argv)
    assert code == 2 and "goal bias" in stderr


def test_compare_trains_and_replays_qcon(hall: Path, tmp_path: Path, cli) -> None:
    pytest.importorskip("stealthsim.agent")
    pytest.importorskip("stealthsim.render")
    out = tmp_path / "cmp"
    argv = ["compare", str(hall), "--rrt", "--runs", "2", "--epochs", "20", "--seeds", "1",
            "--out", str(out)]  # fmt: skip
    code, stdout, stderr = cli(*argv)
    assert code == 0, stderr
    report = json.loads((out / "compare.json").read_text())
    qcon = report["methods"]["qcon"]
    assert qcon["runs"] == 2 and len(qcon["trajectories"]) == 2
    assert all(t["method"] == "qcon" for t in qcon["trajectories"])
    assert qcon["trained_on"] == [str(hall)] and (out / "agent" / "model.npz").exists()
    assert qcon["model"] == str(out / "agent")  # a training folder, good for --model
    success = qcon["success"]
    assert success["single_seed"] and success["interval_method"] == "Wilson"
    assert success["success_rate"] == qcon["success_rate"]
    assert "1 seed" in stdout and "(single seed)" in stdout
    assert set(report["plots"]) == {"all", "optimal", "rrt", "qcon"}
    for name in report["plots"].values():
        assert (out / name).stat().st_size > 1000
    # The saved model replays the same way when given back with --model.
    again = tmp_path / "again"
    argv = [
        "compare",
        str(hall),
        "--model",
        str(out / "agent" / "model.npz"),
        "--runs",
        "2",
        "--no-plot",
        "--out",
        str(again),
    ]
    code, _, stderr = cli(*argv)
    assert code == 0, stderr
    replayed = json.loads((again / "compare.json").read_text())["methods"]["qcon"]
    assert replayed["trajectories"] == qcon["trajectories"]
    assert replayed["model"] == str(out / "agent" / "model.npz")


def test_compare_train_caches_the_model(hall: Path, tmp_path: Path, cli) -> None:
    base = ["compare", str(hall), "--runs", "2", "--epochs", "10", "--seeds", "1", "--no-plot"]
    code, _, stderr = cli(*base, "--out", str(tmp_path / "a"))
    assert code == 0, stderr and "trained earlier" not in stderr
    first = json.loads((tmp_path / "a" / "compare.json").read_text())["methods"]["qcon"]
    assert "cached" not in first
    models = list((tmp_path / "cache" / "models").glob("*/model.npz"))
    assert len(models) == 1
    # the same levels and options: no training, the same model and the same runs
    code, _, stderr = cli(*base, "--out", str(tmp_path / "b"))
    assert code == 0 and "trained earlier" in stderr, stderr
    second = json.loads((tmp_path / "b" / "compare.json").read_text())["methods"]["qcon"]
    assert second["cached"] is True and second["trajectories"] == first["trajectories"]
    assert (tmp_path / "b" / "agent" / "model.npz").read_bytes() == models[0].read_bytes()
    # other options, or an edited level, train again
    code, _, stderr = cli(*base, "--seed", "1", "--out", str(tmp_path / "c"))
    assert code == 0 and "trained earlier" not in stderr
    hall.write_text(hall.read_text() + "\n# edited\n")
    code, _, stderr = cli(*base, "--out", str(tmp_path / "d"))
    assert code == 0 and "trained earlier" not in stderr
    assert len(list((tmp_path / "cache" / "models").glob("*/model.npz"))) == 3
    code, _, stderr = cli(*base, "--no-cache", "--out", str(tmp_path / "e"))
    assert code == 0 and "trained earlier" not in stderr
    assert len(list((tmp_path / "cache" / "models").iterdir())) == 3


def test_compare_over_seeds(hall: Path, tmp_path: Path, cli) -> None:
    from stealthsim import load_level
    from stealthsim.agent import entry_phases
    from stealthsim.planners.search import entry_safety

    out = tmp_path / "cmp"
    argv = ["compare", str(hall), "--runs", "4", "--epochs", "10", "--seeds", "2", "--seed", "5",
            "--no-plot", "--out", str(out)]  # fmt: skip
    code, stdout, stderr = cli(*argv)
    assert code == 0, stderr
    qcon = json.loads((out / "compare.json").read_text())["methods"]["qcon"]
    assert [m["seed"] for m in qcon["models"]] == [5, 6]
    assert [t["seed"] for t in qcon["trajectories"]] == [5] * 4 + [6] * 4
    success = qcon["success"]
    assert success["seeds"] == 2 and success["runs_per_seed"] == 4 and not success["single_seed"]
    assert success["interval_method"] == "bootstrap over seeds"
    world = load_level(hall)
    assert success["safe_phases"] == int(entry_safety(world, entry_phases(world, 4)).sum())
    assert (out / "agent/seed-5/model.npz").is_file() and (out / "agent/seed-6/model.npz").is_file()
    assert "2 seeds" in stdout and "over 2 seeds x 4 phases" in stdout
    # the training folder replays every seed again
    code, _, stderr = cli(
        "compare",
        str(hall),
        "--model",
        str(out / "agent"),
        "--runs",
        "4",
        "--no-plot",
        "--out",
        str(tmp_path / "again"),
    )
    assert code == 0, stderr
    again = json.loads((tmp_path / "again/compare.json").read_text())["methods"]["qcon"]
    assert again["trajectories"] == qcon["trajectories"] and again["success"] == success
    # --seeds belongs to training
    code, _, stderr = cli(
        "compare",
        str(hall),
        "--model",
        str(out / "agent"),
        "--seeds",
        "2",
        "--out",
        str(tmp_path / "x"),
    )
    assert code == 2 and "not with --model" in stderr


def test_compare_help_states_the_planner_defaults(cli) -> None:
    from stealthsim.methods import RrtOptions

    code, out, _ = cli("compare", "--help")
    assert code == 0
    text = " ".join(out.replace("│", " ").split())
    defaults = RrtOptions()
    assert f"(default: the planner's own, {defaults.iterations:,})" in text
    assert f"(default: the planner's own, {defaults.goal_bias:g})" in text
    assert f"(default: the planner's own, {defaults.max_speed:g})" in text


def test_the_rrt_time_leaves_the_jit_warm_up_out(hall: Path, tmp_path: Path, cli, monkeypatch):
    """numba's compile time (here a 2 s stand-in) is not charged to the RRT's time column."""
    import time as clock

    from stealthsim.planners import rrt

    warm_up = rrt.warm_up
    calls = []

    def slow_warm_up() -> None:
        calls.append(1)
        warm_up()
        clock.sleep(2.0)

    monkeypatch.setattr(rrt, "warm_up", slow_warm_up)
    out = tmp_path / "cmp"
    code, _, err = cli("compare", hall, "--out", out, "--rrt", "--no-qcon", "--runs", "2")
    assert code == 0, err
    assert calls == [1]
    seconds = json.loads((out / "compare.json").read_text())["methods"]["rrt"]["seconds"]
    assert seconds < 2.0
