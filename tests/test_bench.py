"""``stealthsim bench``: the quick run emits every row and the headline ratios; absent peers are
rows that say so, never a crash. Values are not asserted: this is a benchmark, not a timed test."""

from __future__ import annotations

import sys

import numpy as np
import pytest
from conftest import grid_world

from stealthsim import bench
from stealthsim.planners.rrt import ValidityChecker
from stealthsim.planners.search import plan_optimal

CORRIDOR = """
S.........
..........
.........G
"""


def test_ratios_always_carry_the_headline_keys():
    assert bench.ratios([]) == dict.fromkeys(bench.HEADLINE_RATIOS)


def test_without_stable_baselines3_the_dqn_rows_say_not_installed(monkeypatch):
    monkeypatch.setitem(sys.modules, "stable_baselines3", None)
    dqn = bench.measure_dqn(grid_world(CORRIDOR), steps=10, warmup=10, repeats=1)
    assert dqn == {"missing": "stable-baselines3 not installed"}
    qcon = {
        "single_steps_per_s": 1e5,
        "vector_steps_per_s": 2e5,
        "reference_steps_per_s": 1e3,
        "agents": 8,
    }
    rows = bench.training_rows(qcon, dqn, "tiny")
    found = bench.ratios(rows)
    assert found["qcon_single_over_dqn"] is None and found["qcon_vector_over_dqn"] is None
    assert found["qcon_single_over_reference"] == pytest.approx(100.0)
    assert sum("not installed" in r.note for r in rows) == 2


def test_without_ompl_the_rrt_row_says_not_installed(monkeypatch):
    monkeypatch.setitem(sys.modules, "ompl", None)
    world = grid_world(CORRIDOR)
    ompl = bench.measure_ompl_rrt(world, runs=1, timeout=1.0)
    assert ompl == {"missing": "ompl not installed"}
    ours = bench.measure_rrt_solve(world, runs=1, iterations=100)
    rows = bench.rrt_rows(ours, ompl, "tiny")
    assert bench.ratios(rows)["rrt_over_ompl"] is None
    assert rows[-1].note == "ompl not installed"


def test_ompl_solves_the_same_problem_through_our_checker():
    pytest.importorskip("ompl")
    fov = np.zeros((40, 3, 10), bool)
    fov[:20, :, 5] = True  # a wall of sight across the corridor for the first 20 steps
    world = grid_world(CORRIDOR, horizon=40, fov=fov)
    ompl = bench.measure_ompl_rrt(world, runs=2, timeout=10.0)
    assert ompl["solved"] == 2
    assert ompl["median_iterations_to_solution"] >= 1
    path = np.array(ompl["first_path"])  # rows (x, y, t)
    checker = ValidityChecker(world)
    assert all(checker.motion_valid(a, b) for a, b in zip(path[:-1], path[1:], strict=True))
    assert path[path[:, 0] >= 6, 2].min() >= 20  # waited for the view across x = 5 to lift
    assert checker.in_goal(path[-1, 0], path[-1, 1])


def test_timed_reports_the_median_and_the_last_result():
    calls = []
    seconds, result = bench.timed(lambda: calls.append(len(calls)) or len(calls), repeats=3)
    assert calls == [0, 1, 2] and result == 3
    assert seconds >= 0


def test_the_search_case_plans_on_the_world_the_compile_case_left(monkeypatch):
    def small(horizon):  # the compile case's level, small enough for a test
        return bench.synthetic_level(size=60, n_cameras=1, n_guards=1, horizon=horizon)

    monkeypatch.setattr("stealthsim.bench.cases.synthetic_level", small)
    budget = bench.BenchBudget(repeats=1, horizon=20)
    worlds = bench.WorldCache()
    bench.bench_compile(budget, worlds)
    compiled = worlds.take(("synthetic", 20), lambda: None)
    assert compiled.name == "bench-60" and compiled.width == 60
    corridor = grid_world(CORRIDOR)
    worlds.put(("synthetic", 20), corridor)
    rows = bench.bench_search(budget, worlds)
    assert rows[0].extra["optimal_steps"] == plan_optimal(corridor).optimal_steps
    assert worlds.take(("synthetic", 20), lambda: "built") == "built"  # taken, not copied


def test_the_rendering_case_times_a_still_and_a_film_of_a_paper_level():
    rows = bench.bench_rendering(bench.BenchBudget(repeats=1, frames=3))
    assert [r.case.split(",")[0] for r in rows] == ["render still PNG", "render 3-frame GIF"]
    assert all(r.unit == "s" and r.value > 0 for r in rows)
    assert rows[1].extra["frames"] == 3
    assert {"level_file", "level_sha256"} <= rows[0].extra.keys()


def test_measure_render_draws_the_trajectories_it_is_given():
    world = grid_world(CORRIDOR, horizon=12)
    path = plan_optimal(world).to_trajectory("corridor")
    out = bench.measure_render(world, [path], frames=4)
    assert out["animation_frames"] == 4
    assert out["still_seconds"] > 0 and out["animation_seconds"] > 0
    assert out["seconds_per_frame"] == pytest.approx(out["animation_seconds"] / 4)


@pytest.mark.parametrize(
    ("value", "unit", "baseline", "target", "quick", "verdict"),
    [
        (0.4, "s", None, "< 2 s", False, "met"),
        (2.5, "s", None, "< 2 s", False, "missed"),
        (60_663.0, "steps/s", None, ">= 300,000 steps/s", False, "missed"),
        (211.0, "steps/s", 1.0, ">= 70x DQN", False, "met"),
        (234.0, "steps/s", 1.0, ">= 700x DQN", False, "missed"),
        (1.0, "steps/s", 1.0, "~1x", False, "met"),
        (100.0, "steps/s", None, ">= 70x DQN", False, ""),  # no baseline measured: no verdict
        (1.0, "s", None, "", False, ""),
    ],
)
def test_a_row_says_whether_it_met_its_target(value, unit, baseline, target, quick, verdict):
    row = bench.BenchRow("case", value, unit, baseline, target=target)
    assert row.verdict(quick) == verdict


def test_a_quick_figure_that_cannot_stand_for_the_full_one_is_not_held_against_its_target():
    row = bench.BenchRow("2 seeds", 11_249.0, "steps/s", 11_516.0, target=">= 1.8x", full_only=True)
    assert row.verdict(quick=False) == "missed"
    assert row.verdict(quick=True) == "not comparable at --quick"
    report = bench.BenchReport({}, True, [row, bench.BenchRow("c", 3.0, "s", target="< 2 s")], 1.0)
    data = report.to_dict()
    assert [r["verdict"] for r in data["rows"]] == ["not comparable at --quick", "missed"]
    assert data["missed"] == ["c"]
