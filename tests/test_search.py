"""The exact space-time search against a plain breadth-first search, and on hand-made levels."""

from __future__ import annotations

import importlib.util
import json
from collections import deque
from pathlib import Path

import numpy as np
import pytest
from conftest import LEVELS, grid_world
from hypothesis import given, settings
from hypothesis import strategies as st

import stealthsim
from stealthsim.constants import Action
from stealthsim.level.schema import Bound
from stealthsim.planners import plan_optimal, safe_region
from stealthsim.world.world import World

AGENT_DYNAMICS = importlib.util.find_spec("stealthsim.agent.dynamics") is not None


# -- an independent, deliberately naive model of the rules -------------------------------------
def _legal(world: World, t: int, x: int, y: int) -> bool:
    h, w = world.walls.shape
    return 0 <= x < w and 0 <= y < h and not world.walls[y, x] and not world.fov[t, y, x]


def _step(x: int, y: int, h: int, action: int) -> tuple[int, int, int]:
    if action == Action.FORWARD:
        return x + [1, 0, -1, 0][h], y + [0, 1, 0, -1][h], h
    if action == Action.RIGHT:
        return x, y, (h - 1) % 4
    if action == Action.LEFT:
        return x, y, (h + 1) % 4
    return x, y, h


def brute_force(world: World) -> int | None:
    """Earliest arrival by BFS over (t, x, y, heading) tuples, one state at a time."""
    x, y, h = (int(v) for v in world.start)
    if not _legal(world, 0, x, y):
        return None
    queue = deque([(0, x, y, h)])
    seen = {(0, x, y, h)}
    while queue:
        t, x, y, h = queue.popleft()
        if world.goal[y, x]:
            return t
        if t + 1 >= world.horizon:
            continue
        for a in Action:
            nx, ny, nh = _step(x, y, h, a)
            if _legal(world, t + 1, nx, ny) and (t + 1, nx, ny, nh) not in seen:
                seen.add((t + 1, nx, ny, nh))
                queue.append((t + 1, nx, ny, nh))
    return None


def brute_force_safe(world: World) -> np.ndarray:
    """Backward dynamic programme, state by state: can (t, x, y, h) still reach the goal?"""
    horizon, height, width = world.fov.shape
    can = np.zeros((horizon, height, width, 4), bool)
    for t in range(horizon - 1, -1, -1):
        for y in range(height):
            for x in range(width):
                if not _legal(world, t, x, y):
                    continue
                for h in range(4):
                    ok = bool(world.goal[y, x])
                    if not ok and t + 1 < horizon:
                        for a in Action:
                            nx, ny, nh = _step(x, y, h, a)
                            if _legal(world, t + 1, nx, ny) and can[t + 1, ny, nx, nh]:
                                ok = True
                                break
                    can[t, y, x, h] = ok
    return can.any(axis=3)


def replay(world: World, actions: list[int]) -> tuple[int, int, int]:
    """Apply the actions by the rules above, asserting every step is legal."""
    x, y, h = (int(v) for v in world.start)
    for t, a in enumerate(actions):
        x, y, h = _step(x, y, h, a)
        assert _legal(world, t + 1, x, y), f"illegal step {t} -> {t + 1}: {Action(a).name}"
    return x, y, h


@st.composite
def tiny_worlds(draw: st.DrawFn) -> World:
    width = draw(st.integers(2, 6))
    height = draw(st.integers(1, 5))
    horizon = draw(st.integers(1, 14))
    cells = width * height
    flat = st.lists(st.booleans(), min_size=cells, max_size=cells)
    walls = np.array(draw(flat)).reshape(height, width) & (draw(st.integers(0, 3)) > 0)
    seen_density = draw(st.sampled_from([0.0, 0.15, 0.35]))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    fov = (rng.random((horizon, height, width)) < seen_density) & ~walls
    start = draw(st.integers(0, cells - 1))
    goal_cell = draw(st.integers(0, cells - 1))
    sy, sx = divmod(start, width)
    gy, gx = divmod(goal_cell, width)
    walls[sy, sx] = walls[gy, gx] = False
    fov[0, sy, sx] = False
    goal = np.zeros((height, width), bool)
    goal[gy, gx] = True
    if draw(st.booleans()) and gx + 1 < width and not walls[gy, gx + 1]:
        goal[gy, gx + 1] = True
    return World(
        walls=walls,
        goal=goal,
        fov=fov,
        start=np.array([sx, sy, draw(st.integers(0, 3))]),
        goal_xy=np.array([gx + 0.5, gy + 0.5]),
        enemies=np.zeros((horizon, 0, 3)),
        enemy_kind=np.zeros(0, np.int8),
        enemy_range=np.zeros(0),
        enemy_fov=np.zeros(0),
        meta={"name": "random"},
    )


@settings(max_examples=300, deadline=None)
@given(tiny_worlds())
def test_search_matches_brute_force(world: World) -> None:
    result = plan_optimal(world)
    expected = brute_force(world)
    assert result.optimal_steps == expected
    assert result.solvable == (expected is not None)
    if result.solvable:
        assert len(result.actions) == expected
        x, y, _ = replay(world, result.actions)
        assert world.goal[y, x]
        assert [tuple(s[1:]) for s in result.states[-1:]] == [(x, y, result.states[-1, 3])]
        if AGENT_DYNAMICS:
            _assert_agent_agrees(world, result)


@settings(max_examples=120, deadline=None)
@given(tiny_worlds())
def test_safe_region_matches_brute_force(world: World) -> None:
    safe = safe_region(world)
    np.testing.assert_array_equal(safe, brute_force_safe(world))
    # Solvable implies the start is safe at t = 0 (the mask is over all headings, so not the
    # converse: facing the other way might have been enough).
    sx, sy, _ = world.start
    if plan_optimal(world).solvable:
        assert safe[0, sy, sx]


def test_corridor_walks_straight(corridor) -> None:
    result = plan_optimal(corridor())
    assert result.solvable and result.optimal_steps == 6
    assert result.actions == [Action.FORWARD] * 6
    trajectory = result.to_trajectory("tiny")
    assert trajectory.method == "optimal" and trajectory.success and trajectory.steps == 6
    assert trajectory.points[0].tolist() == [0, 1.5, 1.5]
    assert trajectory.points[-1].tolist() == [6, 7.5, 1.5]


def test_turning_costs_a_step(corridor) -> None:
    # Facing west, the player must turn twice before walking east.
    result = plan_optimal(corridor(heading=2))
    assert result.optimal_steps == 8
    assert sorted(result.actions[:2]) in ([Action.RIGHT] * 2, [Action.LEFT] * 2)


def test_sealed_goal_is_unsolvable() -> None:
    world = grid_world(
        """
        #######
        #S.#G.#
        #..####
        #######
        """
    )
    result = plan_optimal(world)
    assert not result.solvable and result.optimal_steps is None and result.actions is None
    trajectory = result.to_trajectory("sealed")
    assert not trajectory.success and trajectory.reason == "no_path" and len(trajectory.points) == 1
    safe = safe_region(world)
    assert safe[:, 2, 4].all()  # standing in the goal is safe
    assert not safe[:, :, :3].any()  # nothing on the start side is


def test_horizon_too_short_is_unsolvable(corridor) -> None:
    assert plan_optimal(corridor(horizon=6)).solvable is False
    assert plan_optimal(corridor(horizon=7)).optimal_steps == 6


def test_start_in_goal_takes_no_step() -> None:
    world = grid_world("#S.G#")
    world.goal[0, 1] = True
    result = plan_optimal(world)
    assert result.solvable and result.optimal_steps == 0 and result.actions == []
    assert result.to_trajectory("tiny").points.tolist() == [[0, 1.5, 0.5]]


def test_waiting_for_a_guard_uses_stay(corridor) -> None:
    # A 1-cell-wide corridor: a guard's view sweeps over cells 3..5 during steps 2..9, and the
    # goal cell is sealed by walls except through the corridor, so the player has to wait.
    horizon = 40
    world = corridor(horizon=horizon)
    world.fov[2:10, 1, 3:6] = True
    result = plan_optimal(world)
    # The player may enter x=3 at t=10 at the earliest, then four more cells to x=7.
    assert result.optimal_steps == 14
    assert Action.STAY in result.actions
    assert result.actions.count(Action.FORWARD) == 6
    x, y, _ = replay(world, result.actions)
    assert world.goal[y, x]


def test_safe_region_shrinks_before_a_sweep(corridor) -> None:
    world = corridor(horizon=20)
    world.fov[5:, 1, 4] = True  # the corridor is cut for good at step 5
    safe = safe_region(world)
    # Cell x=4 is seen from step 5 on: the player must stand on x=5 by then. From x=1 that is
    # four moves, so it works from t=1 facing east, and from t=0 after at most one turn.
    assert safe[0, 1, 1] and safe[1, 1, 1]
    assert not safe[2, 1, 1]
    assert safe[:18, 1, 5:8].all()  # beyond the cut the goal is still in reach
    assert not safe[19, 1, 5] and safe[19, 1, 7]  # ... unless time runs out
    assert plan_optimal(corridor(horizon=20, heading=1, fov=world.fov)).solvable
    assert not plan_optimal(corridor(horizon=20, heading=2, fov=world.fov)).solvable


def test_replay_through_the_agent_dynamics(corridor) -> None:
    """The optimal actions are legal under the agent's own step rule and end in the goal."""
    world = corridor(horizon=40, heading=3)
    world.fov[2:10, 1, 3:6] = True
    result = plan_optimal(world)
    assert Action.STAY in result.actions and Action.LEFT in result.actions
    _assert_agent_agrees(world, result)


SHIPPED = sorted(LEVELS.glob("*/*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_shipped_levels_solve_as_expected(path: Path) -> None:
    world = stealthsim.load_level(path)
    result = plan_optimal(world)
    expect = getattr(world.level, "expect", None)
    if expect is not None and expect.solvable is not None:
        assert result.solvable == expect.solvable
    if expect is not None and expect.optimal_steps is not None:
        assert result.solvable and within(result.optimal_steps, expect.optimal_steps)
    if result.solvable:
        x, y, _ = replay(world, result.actions)
        assert world.goal[y, x]
        sx, sy, _ = world.start
        assert safe_region(world)[0, sy, sx]
        _assert_agent_agrees(world, result)


def within(value: float, bound: Bound) -> bool:
    """Whether ``value`` lies in the closed interval ``bound`` (an end may be open)."""
    return (bound.min is None or value >= bound.min) and (bound.max is None or value <= bound.max)


@pytest.mark.parametrize(
    ("bound", "holds"),
    [({"min": 7, "max": 7}, True), ({"max": 6}, False), ({"min": 8}, False), ({"min": 1}, True)],
)
def test_an_optimal_steps_bound_is_checked_as_an_interval(write_level, bound, holds) -> None:
    # a straight corridor: 7 FORWARD steps from (0, 0) to the goal cell (7, 0)
    path = write_level(
        f"""
        version: 1
        name: bounded
        size: [8, 1]
        horizon: 20
        start: {{at: [0.5, 0.5], heading: east}}
        goal: {{at: [7.5, 0.5], radius: 0}}
        expect: {{solvable: true, optimal_steps: {json.dumps(bound)}}}
        """
    )
    world = stealthsim.load_level(path)
    result = plan_optimal(world)
    assert result.optimal_steps == 7
    assert isinstance(world.level.expect.optimal_steps, Bound)
    assert within(result.optimal_steps, world.level.expect.optimal_steps) is holds


def _assert_agent_agrees(world: World, result) -> None:
    """Replay the optimal actions through the agent's own step rule: all OK, then GOAL."""
    dynamics = pytest.importorskip("stealthsim.agent.dynamics")
    t, x, y, h = 0, *(int(v) for v in world.start)
    outcomes = []
    for action in result.actions:
        t, x, y, h, outcome, _ = dynamics.step_world(world, t, x, y, h, action)
        outcomes.append(outcome)
    expected = [dynamics.OK] * (len(outcomes) - 1) + [dynamics.GOAL] if outcomes else []
    assert outcomes == expected
    assert [t, x, y, h] == result.states[-1].tolist()
