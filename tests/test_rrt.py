"""The space-time RRT: every edge it returns re-checked against the world by a separate helper."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import CORRIDOR, LEVELS, grid_world

import stealthsim
from stealthsim.errors import StealthsimError
from stealthsim.planners import RrtConfig, ValidityChecker, plan_rrt, rrt_trajectories
from stealthsim.world.world import World


def edge_problems(world: World, a: np.ndarray, b: np.ndarray, max_speed: float) -> list[str]:
    """Independent check of one edge ``(t, x, y) -> (t, x, y)`` by dense point sampling.

    Samples every 1/64 of a cell or step along the edge (plus both ends) and looks each point up
    in the grids with floor semantics, which is what "no point of it is in a wall or seen" means.
    """
    (t0, x0, y0), (t1, x1, y1) = a, b
    problems = []
    if not t1 > t0:
        problems.append(f"time does not increase: {t0} -> {t1}")
        return problems
    speed = np.hypot(x1 - x0, y1 - y0) / (t1 - t0)
    if speed > max_speed * (1 + 1e-9):
        problems.append(f"speed {speed:.4f} > {max_speed}")
    n = int(np.ceil(64 * (abs(x1 - x0) + abs(y1 - y0) + (t1 - t0)))) + 2
    s = np.linspace(0.0, 1.0, n)
    xs, ys, ts = x0 + s * (x1 - x0), y0 + s * (y1 - y0), t0 + s * (t1 - t0)
    ix, iy, it = np.floor(xs).astype(int), np.floor(ys).astype(int), np.floor(ts).astype(int)
    h, w = world.walls.shape
    inside = (ix >= 0) & (iy >= 0) & (ix < w) & (iy < h) & (it >= 0) & (it < world.horizon)
    if not inside.all():
        problems.append("leaves the map or the horizon")
        return problems
    if world.walls[iy, ix].any():
        problems.append("passes through a wall")
    seen = world.fov[it, iy, ix]
    if seen.any():
        k = int(np.argmax(seen))
        problems.append(f"seen at t={ts[k]:.3f} in cell ({ix[k]}, {iy[k]})")
    return problems


def tree_problems(world: World, result, max_speed: float = 1.0) -> list[str]:
    out = []
    for child in range(1, result.n_nodes):
        parent = result.parents[child]
        for p in edge_problems(world, result.nodes[parent], result.nodes[child], max_speed):
            out.append(f"edge {parent}->{child}: {p}")
    return out


def path_problems(world: World, path: np.ndarray, max_speed: float = 1.0) -> list[str]:
    out = []
    for a, b in zip(path[:-1], path[1:], strict=True):
        out.extend(edge_problems(world, a, b, max_speed))
    sx, sy, _ = world.start
    if path[0].tolist() != [0.0, sx + 0.5, sy + 0.5]:
        out.append(f"does not start at the start: {path[0]}")
    gx, gy = int(np.floor(path[-1, 1])), int(np.floor(path[-1, 2]))
    if not world.goal[gy, gx]:
        out.append(f"ends outside the goal area: {path[-1]}")
    return out


def guard_corridor() -> World:
    world = grid_world(CORRIDOR, horizon=60)
    world.fov[2:10, 1, 3:6] = True  # a guard's view covers x = 3..5 during steps 2..9
    return world


def test_the_edge_helper_catches_what_it_should() -> None:
    world = guard_corridor()
    assert edge_problems(world, np.array([0, 1.5, 1.5]), np.array([6, 6.5, 1.5]), 1.0) == [
        "seen at t=2.000 in cell (3, 1)"
    ]
    assert edge_problems(world, np.array([0, 1.5, 1.5]), np.array([1, 1.5, 2.5]), 1.0) == [
        "passes through a wall"
    ]
    assert edge_problems(world, np.array([0, 1.5, 1.5]), np.array([1, 3.5, 1.5]), 1.0) == [
        "speed 2.0000 > 1.0"
    ]


def test_open_corridor_is_solved_and_every_edge_is_valid(corridor) -> None:
    world = corridor(horizon=60)
    result = plan_rrt(world, RrtConfig(iterations=5000), rng=np.random.default_rng(0))
    assert result.success
    assert path_problems(world, result.path) == []
    assert tree_problems(world, result) == []
    trajectory = result.to_trajectory("tiny")
    assert trajectory.method == "rrt" and trajectory.success and trajectory.actions is None
    assert trajectory.points.tolist() == result.path.tolist()
    assert trajectory.to_dict()["nodes"] == result.n_nodes


@pytest.mark.parametrize("seed", range(5))
def test_waits_for_the_guard(seed: int) -> None:
    world = guard_corridor()
    result = plan_rrt(world, RrtConfig(iterations=20_000), rng=np.random.default_rng(seed))
    assert result.success
    assert path_problems(world, result.path) == []
    assert tree_problems(world, result) == []
    # x < 3 until t = 10, then at most one cell per step to the goal cell at x = 7.
    assert result.path[-1, 0] >= 14 - 1e-9


def test_the_speed_limit_is_a_parameter(corridor) -> None:
    world = corridor(horizon=60)
    config = RrtConfig(iterations=20_000, max_speed=0.5)
    result = plan_rrt(world, config, rng=np.random.default_rng(1))
    assert result.success
    assert path_problems(world, result.path, max_speed=0.5) == []
    assert tree_problems(world, result, max_speed=0.5) == []
    assert result.path[-1, 0] >= (7 - 1.5) / 0.5 - 1e-9
    # ... while the default speed grows edges the slower limit rejects (the helper can fail).
    fast = RrtConfig(iterations=2000, stop_at_goal=False)
    problems = tree_problems(world, plan_rrt(world, fast, rng=np.random.default_rng(1)), 0.5)
    assert problems and all("speed" in p for p in problems)


def test_extend_mode_limits_edge_duration() -> None:
    world = guard_corridor()
    config = RrtConfig(iterations=20_000, max_edge_steps=2.0, stop_at_goal=False)
    result = plan_rrt(world, config, rng=np.random.default_rng(3))
    assert result.success and result.iterations == 20_000
    durations = result.nodes[1:, 0] - result.nodes[result.parents[1:], 0]
    assert durations.max() <= 2.0 + 1e-9
    assert tree_problems(world, result) == []


def test_sealed_goal_fails_as_a_result() -> None:
    world = grid_world(
        """
        #######
        #S.#G.#
        #######
        """,
        horizon=30,
    )
    result = plan_rrt(world, RrtConfig(iterations=3000), rng=np.random.default_rng(0))
    assert not result.success and result.path is None and result.first_solution_iteration is None
    assert result.iterations == 3000
    trajectory = result.to_trajectory("sealed")
    assert not trajectory.success and trajectory.reason == "no_path"
    assert trajectory.points.tolist() == [[0.0, 1.5, 1.5]]
    assert tree_problems(world, result) == []


def test_same_seed_same_tree_other_seed_other_tree() -> None:
    world = guard_corridor()
    config = RrtConfig(iterations=4000, stop_at_goal=False)
    a = plan_rrt(world, config, rng=np.random.default_rng(7))
    b = plan_rrt(world, config, rng=np.random.default_rng(7))
    c = plan_rrt(world, config, rng=np.random.default_rng(8))
    np.testing.assert_array_equal(a.nodes, b.nodes)
    np.testing.assert_array_equal(a.parents, b.parents)
    assert a.n_nodes != c.n_nodes or not np.array_equal(a.nodes, c.nodes)


def test_runs_record_their_seeds() -> None:
    world = guard_corridor()
    runs = rrt_trajectories(world, runs=3, seed=5, config=RrtConfig(iterations=20_000))
    assert [t.extra["seed"] for t in runs] == [5, 6, 7]
    assert all(t.success for t in runs)
    again = rrt_trajectories(world, runs=1, seed=6, config=RrtConfig(iterations=20_000))
    assert again[0].points.tolist() == runs[1].points.tolist()


def test_validity_checker_cases() -> None:
    world = grid_world(
        """
        ######
        #S...#
        #..#.#
        #...G#
        ######
        """,
        horizon=10,
    )
    world.fov[3, 3, 2] = True  # cell (2, 3) seen at step 3 only
    check = ValidityChecker(world)
    assert check.state_valid(1.5, 3.5, 0.0)
    assert not check.state_valid(3.5, 2.5, 0.0)  # wall
    assert not check.state_valid(2.5, 3.5, 3.2) and check.state_valid(2.5, 3.5, 4.0)
    assert not check.state_valid(-0.1, 3.5, 0.0) and not check.state_valid(1.5, 3.5, 10.0)
    assert check.motion_valid((1.5, 3.5, 0.0), (2.5, 3.5, 1.0))
    assert not check.motion_valid((1.5, 3.5, 1.0), (2.5, 3.5, 0.5))  # back in time
    assert not check.motion_valid((1.5, 3.5, 0.0), (3.5, 3.5, 1.0))  # too fast
    # Crosses the seen cell for a fraction of a step only: t in [3, 3.05) inside cell (2, 3).
    assert not check.motion_valid((1.9, 3.5, 2.0), (2.05, 3.5, 3.05))
    assert check.motion_valid((1.9, 3.5, 2.0), (1.99, 3.5, 3.05))
    # Clips the corner of the wall cell (3, 2): x + y = 5.45 passes through x 3.0..3.45.
    assert not check.motion_valid((2.6, 2.85, 0.0), (3.9, 1.55, 2.0))
    assert check.motion_valid((2.9, 1.5, 0.0), (4.5, 1.5, 2.0))
    # A segment ending exactly on a wall's boundary enters the wall (floor semantics).
    assert not check.motion_valid((2.5, 2.5, 0.0), (3.0, 2.5, 1.0))
    assert check.motion_valid((4.5, 2.5, 0.0), (4.0, 2.5, 1.0))
    assert check.in_goal(4.2, 1.7) and not check.in_goal(1.5, 3.5)


@pytest.mark.parametrize(
    "config",
    [
        RrtConfig(iterations=0),
        RrtConfig(goal_bias=1.5),
        RrtConfig(max_speed=0),
        RrtConfig(max_edge_steps=-1),
    ],
)
def test_bad_parameters_are_user_errors(config: RrtConfig, corridor) -> None:
    with pytest.raises(StealthsimError):
        plan_rrt(corridor(), config, rng=np.random.default_rng(0))


@pytest.mark.parametrize("name", ["fig6", "fig7", "fig9"])
def test_paper_maps_succeed_with_the_defaults(name: str) -> None:
    path = LEVELS / "paper" / f"{name}.yaml"
    if not path.exists():
        pytest.skip("paper levels not shipped yet")
    world = stealthsim.load_level(path)
    for seed in range(5):
        result = plan_rrt(world, rng=np.random.default_rng(seed))
        assert result.success, f"seed {seed}"
        assert path_problems(world, result.path) == []
    grown = plan_rrt(
        world, RrtConfig(iterations=3000, stop_at_goal=False), rng=np.random.default_rng(0)
    )
    assert tree_problems(world, grown) == []


def test_a_longer_run_extends_a_shorter_one() -> None:
    world = guard_corridor()
    short = plan_rrt(
        world, RrtConfig(iterations=2000, stop_at_goal=False), rng=np.random.default_rng(4)
    )
    long = plan_rrt(
        world, RrtConfig(iterations=6000, stop_at_goal=False), rng=np.random.default_rng(4)
    )
    np.testing.assert_array_equal(long.nodes[: short.n_nodes], short.nodes)
    np.testing.assert_array_equal(long.parents[: short.n_nodes], short.parents)


def test_kd_tree_nearest_equals_a_linear_scan() -> None:
    """The nearest-neighbour index returns exactly what scanning every node would."""
    from stealthsim.planners.rrt import _kd_insert, _kd_nearest, _kd_new

    rng = np.random.default_rng(0)
    n = 3000
    pts = rng.random((n, 3)) * np.array([40.0, 30.0, 200.0])
    pts[100:110] = pts[99]  # duplicates must not break leaf splits
    tree = _kd_new(n)
    stack = np.empty(tree[0].shape[0] + 2, np.int64)
    inserted = 0
    for count in (1, 17, 300, n):
        while inserted < count:
            _kd_insert(tree, pts, inserted)
            inserted += 1
        queries = rng.random((400, 3)) * np.array([40.0, 30.0, 220.0])
        for qx, qy, qt in queries:
            dt = qt - pts[:count, 2]
            d2 = (qx - pts[:count, 0]) ** 2 + (qy - pts[:count, 1]) ** 2
            metric = np.where((dt > 0) & (d2 <= dt * dt), d2 + dt * dt, np.inf)
            expected = int(np.argmin(metric)) if np.isfinite(metric).any() else -1
            assert _kd_nearest(tree, pts, qx, qy, qt, stack) == expected
