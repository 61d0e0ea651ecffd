"""Greedy replay: how runs end, what the trajectories hold, entry phases."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import grid_world

from stealthsim.agent import QconModel, TrainConfig, entry_phases, simulate, waits_for_guards
from stealthsim.constants import Action
from stealthsim.errors import StealthsimError
from stealthsim.trajectory import Trajectory


def fixed_policy(action: int) -> QconModel:
    """A model whose greedy choice is always ``action`` (only its output bias is high)."""
    model = QconModel.initial(TrainConfig(hidden=4), np.random.default_rng(0))
    model.w_in[:] = 0
    model.w_out[:] = 0
    model.b_out[:] = 0
    model.b_out[action] = 3.0
    return model


def test_run_to_the_goal():
    world = grid_world(["S...G"], horizon=20)
    (run,) = simulate(fixed_policy(Action.FORWARD), world)
    assert (run.success, run.reason, run.steps, run.method) == (True, "goal", 4, "qcon")
    assert run.points.tolist() == [[t, t + 0.5, 0.5] for t in range(5)]
    assert run.actions == [Action.FORWARD] * 4
    data = run.to_dict()
    assert data["level"] == "tiny" and data["actions"] == ["forward"] * 4
    assert Trajectory.from_dict(data).points.tolist() == run.points.tolist()


def test_collision_and_sighting_end_the_run_on_that_step():
    walled = grid_world(["S..#G"], horizon=20)
    (run,) = simulate(fixed_policy(Action.FORWARD), walled)
    assert (run.success, run.reason, run.steps) == (False, "collision", 3)
    assert run.points[-1].tolist() == [3, 2.5, 0.5]  # stayed in its cell, one step later
    fov = np.zeros((20, 1, 5), bool)
    fov[2, 0, 2] = True
    watched = grid_world(["S...G"], horizon=20, fov=fov)
    (run,) = simulate(fixed_policy(Action.FORWARD), watched)
    assert (run.success, run.reason, run.steps) == (False, "caught", 2)
    assert run.points[-1].tolist() == [2, 2.5, 0.5]  # the cell where it was seen


def test_timeout_at_the_horizon_or_max_steps():
    world = grid_world(["S...G"], horizon=12)
    (run,) = simulate(fixed_policy(Action.STAY), world)
    assert (run.success, run.reason, run.steps) == (False, "timeout", 12)
    (run,) = simulate(fixed_policy(Action.LEFT), world, max_steps=5)
    assert (run.reason, run.steps) == ("timeout", 5)
    assert run.extra["headings"] == [0, 1, 2, 3, 0, 1]


def test_runs_enter_at_phases_spread_over_the_cycle():
    fov = np.zeros((30, 1, 5), bool)
    fov[np.arange(30) % 10 < 3, 0, 2] = True  # cell 2 watched 3 steps of every 10
    world = grid_world(["S...G"], horizon=30, fov=fov)
    world.meta["period"] = 10
    assert entry_phases(world, 4).tolist() == [0, 2, 5, 7]
    runs = simulate(fixed_policy(Action.FORWARD), world, runs=4)
    assert [r.extra["phase"] for r in runs] == [0, 2, 5, 7]
    assert [r.points[0, 0] for r in runs] == [0, 2, 5, 7]
    # FORWARD reaches cell 2 at phase + 2: watched for phases 0 (t=2) and 9, free otherwise
    assert [r.reason for r in runs] == ["caught", "goal", "goal", "goal"]
    del world.meta["period"]
    assert entry_phases(world, 3).tolist() == [0, 10, 20]  # the horizon is the cycle


def test_bad_arguments():
    world = grid_world(["S...G"], horizon=5)
    with pytest.raises(StealthsimError):
        simulate(fixed_policy(0), world, runs=0)
    with pytest.raises(StealthsimError):
        simulate(fixed_policy(0), world, max_steps=0)


def test_waits_for_guards_finds_a_wait_in_an_alcove():
    from stealthsim.world.world import GUARD

    # a hall y = 0 with an alcove cell above x = 2; a guard walks the hall east to west
    world = grid_world(["##.##", "S...G"], horizon=12)
    gx = np.clip(5.0 - 0.5 * np.arange(12), 0.5, 4.5)
    world.enemies = np.stack([gx, np.full(12, 0.5), np.full(12, 180.0)], axis=1)[:, None, :]
    world.enemy_kind = np.array([GUARD], np.int8)
    world.enemy_range = np.array([2.0])
    cells = [(0, 0), (1, 0), (2, 0), (2, 1), (2, 1), (2, 1), (2, 1), (2, 1), (2, 1), (2, 0)]
    pts = np.array([[t, x + 0.5, y + 0.5] for t, (x, y) in enumerate(cells)])
    run = Trajectory("tiny", "qcon", False, pts, [0] * (len(pts) - 1), "timeout")
    (event,) = waits_for_guards(world, run)
    assert (event["t_from"], event["t_to"], event["x"], event["y"]) == (3, 8, 2.5, 1.5)
    assert event["off_line"] and event["guard"] == 0
    # the same wait with no guard about, or a wait that never moves on, is no event
    world.enemy_kind = np.array([0], np.int8)  # a camera
    assert waits_for_guards(world, run) == []
    world.enemy_kind = np.array([GUARD], np.int8)
    assert waits_for_guards(world, Trajectory("tiny", "qcon", False, pts[:8])) == []


# -- looking ahead (replay.replay_lookahead) --------------------------------------------------
def _walker(anticipate: int) -> QconModel:
    """A player-preset model whose greedy choice is always FORWARD (the rest tie)."""
    from stealthsim.agent.presets import preset_config

    model = QconModel.initial(
        preset_config("player", anticipate=anticipate, hidden=4), np.random.default_rng(0)
    )
    model.w_in[:] = 0
    model.w_out[:] = 0
    model.b_out[:] = 0
    model.b_out[Action.FORWARD] = 3.0
    return model


def _seen_at(cells, steps, horizon=20, width=5) -> np.ndarray:
    fov = np.zeros((horizon, 1, width), bool)
    for x in cells:
        fov[steps, 0, x] = True
    return fov


def test_the_replay_waits_out_a_cone_it_sees_coming():
    # the cell ahead of the corridor is seen at steps 2..5: walking on is caught at step 2
    world = grid_world(["S...G"], horizon=20, fov=_seen_at([2], slice(2, 6)))
    model = _walker(anticipate=4)
    (plain,) = simulate(model, world, lookahead=0)
    assert (plain.reason, plain.steps) == ("caught", 2)
    (ahead,) = simulate(model, world, lookahead=4)  # its anticipation, 4 steps, no foresight
    assert (ahead.reason, ahead.steps) == ("goal", 8)
    # it stays at cell 1 (STAY, the best of the others) until cell 2 is dark at step 6
    assert ahead.actions == [Action.FORWARD] + [Action.STAY] * 4 + [Action.FORWARD] * 3
    (wary,) = simulate(model, world)  # the player's replay: with foresight too
    # a cell it sees seen at step 5 it fears at step 6 as well: it waits one step longer
    assert wary.actions == [Action.FORWARD] + [Action.STAY] * 5 + [Action.FORWARD] * 3
    for run in (ahead, wary):
        for t, x, y in run.points:  # never in a seen cell at its step
            assert not world.fov[int(t), int(y), int(x)]


def test_the_replay_acts_greedily_when_no_action_leaves_a_way_out():
    # from step 2 on, every cell is seen: whatever it does, it is caught at step 2
    world = grid_world(["S...G"], horizon=20, fov=_seen_at(range(5), slice(2, 20)))
    model = _walker(anticipate=4)
    (plain,) = simulate(model, world, lookahead=0)
    (ahead,) = simulate(model, world)
    assert ahead.reason == plain.reason == "caught"
    assert ahead.actions == plain.actions == [Action.FORWARD] * 2


def test_the_replay_looks_ahead_only_as_far_as_the_model_anticipates():
    from stealthsim.agent.presets import preset_config
    from stealthsim.agent.replay import LOOKAHEAD_MAX, level_state, replay_lookahead

    assert replay_lookahead(preset_config("player")) == 4
    assert replay_lookahead(preset_config("paper")) == 0  # the paper's replay, unchanged
    assert replay_lookahead(preset_config("player", anticipate=50)) == LOOKAHEAD_MAX
    # a cone seen 3 steps after the step that leads into a dead end: 1 step of look-ahead
    # walks in, 4 steps wait
    world = grid_world(["S...G"], horizon=20, fov=_seen_at([1, 2, 3], slice(3, 6)))
    (short,) = simulate(_walker(anticipate=1), world)
    (long,) = simulate(_walker(anticipate=4), world)
    assert short.reason == "caught" and long.reason == "goal"
    with pytest.raises(StealthsimError, match="look-ahead"):
        level_state(world, None, (), [0], 5, lookahead=LOOKAHEAD_MAX + 1)


def test_a_replay_that_looks_ahead_goes_on_after_waiting_too_long():
    from stealthsim.agent.replay import STALL_STEPS

    # an idler (greedy STAY) in an empty corridor: after STALL_STEPS steps with no progress it
    # takes the step along its route, then waits again
    world = grid_world(["S...G"], horizon=4 * STALL_STEPS + 40)
    idler = _walker(anticipate=4)
    idler.b_out[:] = 0
    idler.b_out[Action.STAY] = 3.0
    (plain,) = simulate(idler, world, lookahead=0)
    assert plain.reason == "timeout"
    (ahead,) = simulate(idler, world, lookahead=4)  # a look-ahead alone does not move it
    assert ahead.reason == "timeout"
    (player,) = simulate(idler, world)  # the model's own replay: look-ahead and stall steps
    assert (player.reason, player.steps) == ("goal", 4 * (STALL_STEPS + 1))
    assert player.actions == ([Action.STAY] * STALL_STEPS + [Action.FORWARD]) * 4


def test_the_step_along_the_route_is_not_taken_into_a_cone():
    from stealthsim.agent.replay import STALL_STEPS

    # the idler has waited long enough at cell 1, but cell 2 is seen for 24 steps from then on
    n = STALL_STEPS
    seen = slice(2 * n + 2, 2 * n + 26)
    world = grid_world(["S...G"], horizon=5 * n, fov=_seen_at([2], seen, horizon=5 * n))
    idler = _walker(anticipate=4)
    idler.b_out[:] = 0
    idler.b_out[Action.STAY] = 3.0
    (run,) = simulate(idler, world)
    assert run.success
    for t, x, y in run.points:
        assert not world.fov[int(t), int(y), int(x)]
    times = run.points[:, 0]
    moves = [int(t) for t, a in zip(times, run.actions, strict=False) if a == Action.FORWARD]
    assert moves[0] == n and moves[1] >= seen.stop - 1  # the second step waits for the cone
