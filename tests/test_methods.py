"""The methods registry runs what the planners run; the one run summary averages what it says."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import grid_world

from stealthsim import methods
from stealthsim.errors import StealthsimError
from stealthsim.metrics import summarize, summarize_runs, summary_key
from stealthsim.trajectory import Trajectory

HALL = """
#########
#S.....G#
#.......#
#########
"""


@pytest.fixture
def hall():
    # a guard-free hall with one cell seen at every step in the middle of the top row
    fov = np.zeros((60, 4, 9), dtype=bool)
    fov[:, 2, 4] = True
    return grid_world(HALL, horizon=60, fov=fov, name="hall")


def _same(a: list[Trajectory], b: list[Trajectory]) -> None:
    assert [t.to_dict() for t in a] == [t.to_dict() for t in b]


def test_optimal_is_the_exact_search(hall):
    from stealthsim.planners.search import plan_optimal

    direct = plan_optimal(hall)
    result = methods.solve("optimal", hall)
    _same(result.trajectories, [direct.to_trajectory("hall")])
    assert result.facts == {
        "solvable": True,
        "optimal_steps": direct.optimal_steps,
        "explored_steps": direct.explored_steps,
    }
    assert direct.optimal_steps > 6  # it has to go round the seen cell


def test_rrt_runs_are_the_planner_runs(hall):
    from stealthsim.planners.rrt import RrtConfig, plan_rrt, rrt_trajectories

    options = methods.RrtOptions(iterations=3000, goal_bias=0.2, runs=3, seed=5)
    config = RrtConfig(iterations=3000, goal_bias=0.2)
    result = methods.solve("rrt", hall, options)
    _same(result.trajectories, rrt_trajectories(hall, 3, seed=5, config=config))
    assert result.facts["seeds"] == [5, 6, 7]
    # a seed given to run overrides the options' first seed
    _same(methods.run("rrt", hall, options, 9), rrt_trajectories(hall, 3, 9, config))
    # one generator: every run draws from it in turn
    rng = np.random.default_rng(1)
    expected = [plan_rrt(hall, config, rng=rng).to_trajectory("hall") for _ in range(3)]
    _same(methods.run("rrt", hall, options, np.random.default_rng(1)), expected)
    # the defaults are the planner's own, in one place
    assert methods.RrtOptions().config() == RrtConfig()


def test_qcon_replays_are_the_agent_replays(hall):
    from stealthsim.agent import QconModel, TrainConfig, entry_phases, simulate
    from stealthsim.planners.search import entry_safety

    models = tuple(
        QconModel.initial(TrainConfig(hidden=4, seed=s), np.random.default_rng(s)) for s in (3, 4)
    )
    result = methods.solve("qcon", hall, methods.QconOptions(models=models, runs=4))
    expected = []
    for m in models:
        for t in simulate(m, hall, runs=4):
            t.extra.update(seed=m.config.seed, trained_here=False, converged=None, shipped=False)
            expected.append(t)
    _same(result.trajectories, expected)
    assert [t.extra["seed"] for t in result.trajectories] == [3] * 4 + [4] * 4
    assert result.facts["model_seeds"] == [3, 4]
    assert result.facts["outcomes"] == [[t.success for t in expected[i * 4 : i * 4 + 4]]
                                        for i in range(2)]  # fmt: skip
    safe = entry_safety(hall, entry_phases(hall, 4))
    assert result.facts["entry_safe"] == [bool(s) for s in safe]
    # the first-time player at the same phases, and the verdict of them all
    from stealthsim.agent.firsttime import firsttime_runs

    assert result.facts["fair"] == firsttime_runs(hall, 4).fair
    assert result.facts["trained_here"] == [False, False]  # fresh networks, trained on nothing
    assert result.facts["verdict"] == methods.qcon_verdict(result.facts)
    assert result.facts["verdict"]["agent"] == sum(map(sum, result.facts["outcomes"]))
    # no model: the shipped first-time models replay, every seed of them
    from stealthsim.agent.shipped import shipped_model

    shipped = methods.solve("qcon", hall, methods.QconOptions(runs=2))
    assert shipped.facts["model_seeds"] == [m.config.seed for m in shipped_model()]
    assert len(shipped.trajectories) == 2 * len(shipped_model())


def test_unknown_method_is_a_user_error_listing_the_known_ones(hall):
    with pytest.raises(StealthsimError) as info:
        methods.run("astar", hall)
    assert "unknown method 'astar'" in str(info.value)
    assert "optimal, rrt, qcon" in str(info.value)
    assert methods.NAMES == ("optimal", "rrt", "qcon", "firsttime")
    with pytest.raises(TypeError, match="RrtOptions"):
        methods.run("rrt", hall, methods.QconOptions())
    with pytest.raises(StealthsimError, match="iterations"):
        methods.run("rrt", hall, methods.RrtOptions(iterations=0))


def test_every_method_options_field_is_documented():
    import ast
    import inspect

    for method in methods.REGISTRY.values():
        tree = ast.parse(inspect.getsource(method.options))
        body = tree.body[0].body
        for i, node in enumerate(body):
            if isinstance(node, ast.AnnAssign):
                doc = body[i + 1] if i + 1 < len(body) else None
                assert isinstance(doc, ast.Expr) and isinstance(doc.value, ast.Constant), (
                    f"{method.options.__name__}.{node.target.id} has no docstring"
                )


# -- one summary over runs -----------------------------------------------------------------------
def _walk(steps: int, y: int = 1) -> Trajectory:
    """A walk east along row ``y`` from x = 1, one cell a step for ``steps`` steps."""
    points = np.array([[t, 1.5 + t, y + 0.5] for t in range(steps + 1)], dtype=float)
    return Trajectory("hall", "test", True, points, [1] * steps, reason="goal")


def test_summary_averages_what_its_names_say(hall):
    runs = [_walk(6), _walk(2), _walk(4)]
    runs[1].success, runs[1].reason = False, "seen"
    rows = [summarize(t, hall) for t in runs]
    successes = [t.success for t in runs]
    assert [r["steps"] for r in rows] == [6, 2, 4] and [r["path_length"] for r in rows] == [6, 2, 4]

    every = summarize_runs(successes, rows, "all")
    assert (every["runs"], every["successes"], every["averaged_runs"]) == (3, 2, 3)
    assert every["success_rate"] == pytest.approx(2 / 3)
    assert every["mean_steps_all"] == 4.0 and every["mean_path_length_all"] == 4.0
    assert every["mean_min_enemy_distance_all"] is None  # no enemies: defined for no run

    won = summarize_runs(successes, rows, "success")
    assert won["mean_steps_success"] == 5.0 and won["averaged_runs"] == 2
    assert "mean_steps_all" not in won

    safe = summarize_runs(successes, rows, "safe", safe=[False, True, True])
    assert safe["mean_steps_safe"] == 3.0 and safe["averaged_runs"] == 2
    assert safe["success_rate"] == every["success_rate"]  # the rate is always over every run


def test_summary_skips_missing_values_and_checks_its_arguments():
    rows = [{"steps": 10, "danger": 0.5}, {"steps": 20, "danger": None}, {"steps": 33}]
    out = summarize_runs([True, True, False], rows, "success", keys=["steps", "danger"])
    assert out == {
        "runs": 3,
        "successes": 2,
        "success_rate": pytest.approx(2 / 3),
        "averaged_runs": 2,
        "mean_steps_success": 15.0,
        "mean_danger_success": 0.5,
    }
    empty = summarize_runs([], [], "all", keys=["steps"])
    assert empty["success_rate"] is None and empty["mean_steps_all"] is None
    assert summary_key("steps", "success") == "mean_steps_success"
    with pytest.raises(ValueError, match="over must be one of all, success, safe"):
        summarize_runs([True], [{"steps": 1}], "best")
    with pytest.raises(ValueError, match="needs safe"):
        summarize_runs([True], [{"steps": 1}], "safe")
    with pytest.raises(ValueError, match="2 successes for 1 rows"):
        summarize_runs([True, False], [{"steps": 1}])


def test_saved_qcon_runs_are_judged_with_the_step_limit_they_ran_with(hall):
    from stealthsim.agent import QconModel, TrainConfig

    models = (QconModel.initial(TrainConfig(hidden=4, seed=3), np.random.default_rng(3)),)
    result = methods.solve("qcon", hall, methods.QconOptions(models=models, runs=4, max_steps=3))
    assert result.facts["entry_safe"] == [False] * 4  # 3 steps do not reach the goal
    assert all(t.extra["max_steps"] == 3 for t in result.trajectories)
    again = methods._runs_verdict(hall, result.trajectories)
    assert again["entry_safe"] == result.facts["entry_safe"]
    assert again["fair"] == result.facts["fair"]
    assert again["verdict"]["exact"] == result.facts["verdict"]["exact"] == 0
    over = methods.success_over_seeds(hall, result.trajectories)
    assert over is not None and over["safe_phases"] == 0  # judged by the same limit
