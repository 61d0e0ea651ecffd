"""Time beyond the compiled horizon: one rule, exact at every step when the enemies repeat.

The compiler compiles ``T = max(horizon, P)`` steps when the enemies' common period ``P`` fits the
memory limit, so step ``t >= T`` is the compiled frame ``T - P + (t - T) mod P`` exactly; else it
keeps the horizon and records ``exact_steps = T`` (``stealthsim check`` says why in a note).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import FIG7, LEVELS

from stealthsim.agent.dynamics import step_world
from stealthsim.constants import OUTCOME_NAMES
from stealthsim.level import read_source, validate_source
from stealthsim.world import World, compile_level, load_world
from stealthsim.world.checks import time_plan
from stealthsim.world.timing import frame_index, frame_indices

# A guard walking a pingpong route of 7 cells at 0.5 per step: period 2 * 7 / 0.5 = 28 steps, and
# a camera sweeping with period 4: the common period is lcm(28, 4) = 28 > the horizon 10.
SHORT = """\
version: 1
name: short
size: [10, 8]
horizon: 10
start: {at: [0.5, 0.5], heading: east}
goal: {at: [9.5, 7.5], radius: 1.0}
cameras:
  - at: [9.5, 0.5]
    range: 3
    fov: 60
    sweep: {from: 90, to: 180, period: 4}
guards:
  - path: [[1.5, 5.5], [8.5, 5.5]]
    speed: 0.5
    mode: pingpong
    range: 3
    fov: 90
"""


def compile_text(text: str, path: str = "level.yaml") -> World:
    source = read_source(path, text)
    return compile_level(validate_source(source), source)


# -- the horizon shorter than the period ---------------------------------------------------------


def test_a_horizon_shorter_than_the_period_compiles_one_whole_period():
    world = compile_text(SHORT)
    assert world.meta["period"] == 28 == world.period == world.horizon
    assert world.meta["horizon_requested"] == 10
    assert world.meta["exact_steps"] is None and world.exact_steps is None
    assert world.fov.shape[0] == world.enemies.shape[0] == 28


def test_steps_past_the_horizon_are_the_frames_of_a_longer_compile():
    world = compile_text(SHORT)
    long = compile_text(SHORT.replace("horizon: 10", "horizon: 200"))
    assert long.horizon == 200 and long.exact_steps is None
    t = np.arange(200)
    rows = world.time_index(t)
    np.testing.assert_array_equal(world.fov[rows], long.fov)
    np.testing.assert_allclose(world.enemies[rows], long.enemies)
    # no jump at the file's horizon nor at T: a guard moves at most `speed` per step
    pos = world.enemies[rows, 1, :2]
    assert np.hypot(*np.diff(pos, axis=0).T).max() <= 0.5 + 1e-9


def test_the_agents_dynamics_past_the_horizon_match_a_longer_compile():
    world = compile_text(SHORT)
    long = compile_text(SHORT.replace("horizon: 10", "horizon: 200"))
    free = [(int(x), int(y)) for y, x in np.argwhere(~world.walls)]
    caught = 0
    for t in range(world.horizon - 2, 200 - 1):
        for x, y in free:
            for action in range(4):
                got = step_world(world, t, x, y, 0, action)
                want = step_world(long, t, x, y, 0, action)
                assert got == want, (t, x, y, action, OUTCOME_NAMES[got.outcome])
                caught += got.outcome_name == "caught"
    assert caught > 0  # the comparison saw the enemies at work


def test_long_compiles_are_computed_in_blocks_of_positions_with_the_same_result(monkeypatch):
    import stealthsim.world.visibility as visibility

    whole = compile_text(SHORT.replace("horizon: 10", "horizon: 100"))
    monkeypatch.setattr(visibility, "VIEW_CANDIDATES", 100)  # one or two positions per block
    blocks = compile_text(SHORT.replace("horizon: 10", "horizon: 100"))
    np.testing.assert_array_equal(blocks.fov, whole.fov)


def test_time_plan_when_the_horizon_covers_the_period():
    level = validate_source(read_source("x.yaml", SHORT.replace("horizon: 10", "horizon: 30")))
    plan = time_plan(level)
    assert (plan.requested, plan.steps, plan.period, plan.exact_steps) == (30, 30, 28, None)


# -- one time rule -------------------------------------------------------------------------------


def hand_world(make_grid_world, horizon: int, period) -> World:
    world = make_grid_world(["S..", "..G"], horizon=horizon)
    world.meta["period"] = period
    return world


@pytest.mark.parametrize("horizon", [1, 2, 5, 12, 37])
def test_world_time_index_is_the_numba_kernel_formula(make_grid_world, horizon):
    t = np.arange(0, 5 * horizon + 50)
    for period in [*range(1, horizon + 3), None, True, 0, -3, 2.0]:
        world = hand_world(make_grid_world, horizon, period)
        p = world.period
        assert 1 <= p <= horizon
        if isinstance(period, int) and not isinstance(period, bool) and 1 <= period <= horizon:
            assert p == period
        else:
            assert p == horizon
        # the rule as stated: its own frame before T, then the last P frames over and over
        stated = np.where(t < horizon, t, horizon - p + (t - horizon) % p)
        kernel = np.array([frame_index(int(s), horizon, p) for s in t])
        np.testing.assert_array_equal(kernel, stated)
        np.testing.assert_array_equal(frame_indices(t, horizon, p), kernel)
        rows = world.time_index(t)
        assert rows.dtype == np.int64 and rows.shape == t.shape
        np.testing.assert_array_equal(rows, kernel)
        np.testing.assert_array_equal(world.time_index(t.reshape(-1, 1)), kernel.reshape(-1, 1))
        np.testing.assert_array_equal(world.time_index(t.tolist()), kernel)
        for s in (0, horizon - 1, horizon, 3 * horizon + 1, int(t[-1])):
            got = world.time_index(s)
            assert type(got) is int and got == frame_index(s, horizon, p)
            assert world.time_index(np.int64(s)) == got
        assert 0 <= rows.min() and rows.max() < horizon


def test_world_time_index_repeats_the_last_period(make_grid_world):
    world = hand_world(make_grid_world, 10, 3)
    assert [world.time_index(t) for t in range(8, 17)] == [8, 9, 7, 8, 9, 7, 8, 9, 7]


# -- persistence ---------------------------------------------------------------------------------


def test_save_and_load_keep_the_time_meta(tmp_path):
    world = compile_text(SHORT)
    world.save(tmp_path / "w.npz")
    back = World.load(tmp_path / "w.npz")
    assert back.meta == world.meta
    assert (back.period, back.exact_steps, back.meta["horizon_requested"]) == (28, None, 10)


@pytest.mark.parametrize(
    ("period", "exact_steps"), [(7, None), (28, 10), (None, 10)], ids=["fits", "longer", "none"]
)
def test_world_files_without_the_new_keys_still_load(tmp_path, period, exact_steps):
    # a world file from before horizon_requested / exact_steps: 10 steps, the given period
    world = compile_text(SHORT.replace("period: 4}", "period: 2.5}"))
    world.meta = {
        k: v for k, v in world.meta.items() if k not in ("horizon_requested", "exact_steps")
    }
    world.meta["period"] = period
    world.save(tmp_path / "old.npz")
    with np.load(tmp_path / "old.npz") as data:
        assert set(json.loads(str(data["meta"]))) >= {"period", "name"}
        assert "exact_steps" not in json.loads(str(data["meta"]))
    back = World.load(tmp_path / "old.npz")
    assert back.horizon == 10
    assert back.exact_steps == exact_steps
    assert back.period == (period if exact_steps is None else 10)


def test_shipped_levels_are_exact_at_every_step():

    for path in sorted(LEVELS.glob("**/*.yaml")):
        level = validate_source(read_source(path))
        plan = time_plan(level)
        assert plan.exact_steps is None, path
        assert plan.steps == level.horizon, f"{path}: horizon shorter than the period"


def test_load_world_of_the_paper_fig7_is_exact():

    world = load_world(FIG7)
    assert world.meta["period"] == 1456 == world.horizon == world.period
    assert world.exact_steps is None
