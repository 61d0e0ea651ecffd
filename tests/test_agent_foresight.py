"""The player preset's replay with foresight (stealthsim.agent.foresight)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import FIG7, FIG9, grid_world

from stealthsim import load_level
from stealthsim.agent import QconModel
from stealthsim.agent.foresight import choose, survival
from stealthsim.agent.presets import preset_config
from stealthsim.agent.replay import (
    STALL_STEPS,
    level_state,
    replay_buffers,
    replay_foresight,
    simulate,
)
from stealthsim.agent.sensors import level_sensors
from stealthsim.constants import Action
from stealthsim.errors import StealthsimError

STAY, FORWARD, RIGHT, LEFT = (int(a) for a in Action)


def _biased(action: int, preset: str = "player") -> QconModel:
    """A model whose greedy choice is always ``action`` (the others tie below it)."""
    model = QconModel.initial(preset_config(preset, hidden=4), np.random.default_rng(0))
    model.w_in[:] = 0
    model.w_out[:] = 0
    model.b_out[:] = 0
    model.b_out[action] = 1.0
    return model


def _choose(world, q, danger, stalled=False, t=0, xyh=None):
    model = _biased(int(np.argmax(q)))
    state = level_state(world, level_sensors(world, model.config), model.packed(), [0], 10, None, 4)
    x, y, h = world.start if xyh is None else xyh
    dist = np.abs(np.arange(world.walls.shape[1]) - (world.walls.shape[1] - 1))[None, :]
    dist = np.broadcast_to(dist, world.walls.shape).astype(np.int64)
    q = np.asarray(q, np.float32)
    stack = replay_buffers(state).stack
    return choose(
        world, state, t, int(x), int(y), int(h), q, int(np.argmax(q)), stack, danger, dist,
        stalled, danger.shape[0] - 1 if danger is not None else 8,
    )  # fmt: skip


def test_survival_counts_the_steps_a_plan_stays_out_of_the_prediction():
    world = grid_world(["#####", "S...G", "#####"], horizon=20)
    dist = np.zeros(world.walls.shape, np.int64)
    danger = np.zeros((9, 3, 5), bool)
    assert survival(world, 0, dist, None, 0, 1, 0, FORWARD, 8) == 8  # nothing expected seen
    assert survival(world, 0, dist, danger, 0, 1, 0, FORWARD, 8) == 8
    assert survival(world, 0, dist, danger, 0, 1, 1, FORWARD, 8) == -1  # into the wall
    danger[1, 1, 1] = True
    assert survival(world, 0, dist, danger, 0, 1, 0, FORWARD, 8) == 0  # seen at once
    assert survival(world, 0, dist, danger, 0, 1, 0, STAY, 8) == 8
    danger[1, 1, 1] = False
    danger[4:, 1, :4] = True  # the corridor is seen from 4 steps on, the goal never
    assert survival(world, 0, dist, danger, 0, 1, 0, STAY, 8) == 3  # it cannot get there
    assert survival(world, 0, dist, danger, 0, 1, 0, FORWARD, 8) == 8  # it can: the goal


def test_the_greedy_action_stands_when_the_prediction_lets_it():
    world = grid_world(["S...G"], horizon=20)
    danger = np.zeros((9, 1, 5), bool)
    assert _choose(world, [0, 1, 0, 0], danger) == FORWARD
    assert _choose(world, [0, 1, 0, 0], None) == FORWARD


def test_it_does_not_walk_where_what_it_has_seen_says_it_will_be_seen():
    # the corridor is predicted seen from step 2 on, but not the start cell: walking on, no plan
    # lasts the horizon, staying does, so it stays, though its networks say FORWARD
    world = grid_world(["S...G"], horizon=20)
    danger = np.zeros((9, 1, 5), bool)
    danger[2:, 0, 1:4] = True
    assert _choose(world, [0, 1, 0, 0], danger) == STAY
    # the best of the others by the networks' values, not the first: LEFT over STAY
    assert _choose(world, [0, 1, 0, 0.5], danger) == LEFT


def test_the_real_way_out_comes_before_the_prediction():
    # the cell ahead is really seen at step 1: FORWARD is refused whatever the prediction says
    fov = np.zeros((20, 1, 5), bool)
    fov[1, 0, 1] = True
    world = grid_world(["S...G"], horizon=20, fov=fov)
    danger = np.zeros((9, 1, 5), bool)
    assert _choose(world, [0, 1, 0, 0], danger) == STAY
    # nothing leaves a real way out: the greedy action (caught either way)
    fov[1:] = True
    world = grid_world(["S...G"], horizon=20, fov=fov)
    assert _choose(world, [0, 1, 0, 0], danger) == FORWARD


def test_a_stalled_player_takes_its_plan_first():
    world = grid_world(["S...G"], horizon=20, heading=2)  # facing away from the goal
    danger = np.zeros((9, 1, 5), bool)
    assert _choose(world, [1, 0, 0, 0], danger) == STAY  # the networks stay
    plan_first = _choose(world, [1, 0, 0, 0], danger, stalled=True)
    assert plan_first in (RIGHT, LEFT)  # its plan turns towards the goal


def test_an_idle_model_is_planned_through_a_sweeping_cone_unseen():
    # the cells ahead are seen in bursts; an always-STAY model is moved on by its plan after
    # STALL_STEPS steps, and never into a cell seen at its step
    horizon = 8 * STALL_STEPS
    fov = np.zeros((horizon, 1, 5), bool)
    for t0 in range(0, horizon, 12):
        fov[t0 : t0 + 6, 0, 2] = True
    world = grid_world(["S...G"], horizon=horizon, fov=fov)
    world.meta["period"] = 12
    runs = simulate(_biased(STAY), world, runs=4)
    assert all(run.success for run in runs)
    for run in runs:
        for t, x, y in run.points:
            assert not world.fov[world.time_index(int(t)), int(y), int(x)]


def test_the_player_replays_with_foresight_and_the_paper_preset_does_not():
    assert replay_foresight(preset_config("player"))
    assert not replay_foresight(preset_config("paper"))
    world = load_level(FIG9)
    model = _biased(FORWARD)
    wary = simulate(model, world, runs=3)
    assert [r.points.tolist() for r in wary] == [
        r.points.tolist() for r in simulate(model, world, runs=3, foresight=True)
    ]
    with pytest.raises(StealthsimError, match="foresight needs a look-ahead"):
        simulate(model, world, runs=1, lookahead=0, foresight=True)
    paper = _biased(FORWARD, "paper")
    assert [r.points.tolist() for r in simulate(paper, world, runs=3)] == [
        r.points.tolist() for r in simulate(paper, world, runs=3, foresight=False)
    ]


@pytest.mark.parametrize("path", [FIG7, FIG9], ids=lambda p: p.stem)
def test_every_step_with_foresight_is_legal_and_the_same_twice(path):
    from stealthsim.agent.shipped import shipped_model

    world = load_level(path)
    model = shipped_model()[0]
    runs = simulate(model, world, runs=4)
    again = simulate(model, world, runs=4)
    for run, other in zip(runs, again, strict=True):
        assert run.actions == other.actions and run.reason == other.reason
        cells = run.points[:, 1:].astype(int)
        steps = np.abs(np.diff(cells, axis=0)).sum(axis=1)
        assert set(steps.tolist()) <= {0, 1}  # one cell a step at most
        assert not world.walls[cells[:, 1], cells[:, 0]].any()
        rows = world.time_index(run.points[:, 0].astype(np.int64))
        seen = world.fov[rows, cells[:, 1], cells[:, 0]]
        assert not seen[:-1].any()  # only a capture ends in a seen cell
        assert seen[-1] == (run.reason == "caught")


def test_foresight_is_for_a_first_time_on_the_level():
    from stealthsim.agent.replay import foresight_for

    world = load_level(FIG9)
    model = _biased(FORWARD)
    assert foresight_for(model, world)  # trained nowhere: a first time here
    assert not foresight_for(model, world, trained_here=True)  # the verdict knows better
    model.info["levels"] = [world.name]  # trained on a level of this name: it practised it
    assert not foresight_for(model, world)
    assert foresight_for(model, world, trained_here=False)  # a copy with another guard speed
    assert not foresight_for(_biased(FORWARD, "paper"), world)
    # the default replay follows it: a model trained here replays with the look-ahead alone
    plain = [r.actions for r in simulate(model, world, runs=3, foresight=False)]
    assert [r.actions for r in simulate(model, world, runs=3)] == plain
    assert [r.actions for r in simulate(model, world, runs=3, foresight=True)] != plain


def test_foresight_predicts_with_the_first_time_players_chosen_model(monkeypatch):
    from stealthsim.agent import firsttime
    from stealthsim.agent.firsttime import FirstTimeConfig
    from stealthsim.agent.foresight import run_foresight
    from stealthsim.agent.replay import replay_lookahead

    world = load_level(FIG9)
    model = _biased(FORWARD)
    state = level_state(
        world, level_sensors(world, model.config), model.packed(), [0, 40], 60, None,
        replay_lookahead(model.config),
    )  # fmt: skip
    called = []
    for name, predictor in list(firsttime.PREDICTORS.items()):

        def spy(*args, _name=name, _predictor=predictor):
            called.append(_name)
            return _predictor(*args)

        monkeypatch.setitem(firsttime.PREDICTORS, name, spy)
    run_foresight(state, world, FirstTimeConfig(predict="reachable"))
    assert called and set(called) == {"reachable"}
    called.clear()
    run_foresight(state, world)
    assert called and set(called) == {"velocity"}
