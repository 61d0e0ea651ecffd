"""The shared step rule and the paper's reward (Fig. 5)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import grid_world

import stealthsim.constants as constants
from stealthsim.agent.dynamics import reward, step_world
from stealthsim.constants import (
    CAUGHT,
    COLLISION,
    GOAL,
    OK,
    Action,
    Heading,
    Outcome,
    turn_left,
    turn_right,
)
from stealthsim.world.timing import frame_index

F, S, R, L = Action.FORWARD, Action.STAY, Action.RIGHT, Action.LEFT


def open_world(fov=None):
    # goal point at the centre of (4, 2); start (1, 2)
    return grid_world(["......", "..#...", ".S..G.", "......"], fov=fov)


def test_paper_reward_figures():
    w = open_world()
    # FORWARD towards the target: 0.02 + 0.6
    assert step_world(w, 0, 1, 1, 0, F).reward == pytest.approx(0.62)
    # FORWARD away from it: 0.02 + 0.3
    assert step_world(w, 0, 1, 1, 2, F).reward == pytest.approx(0.32)
    # turns and STAY do not get closer: -0.015 + 0.3
    for a in (S, R, L):
        assert step_world(w, 0, 1, 1, 0, a).reward == pytest.approx(0.285)
    # into the goal area: +1
    res = step_world(w, 0, 3, 1, 0, F)
    assert (res.outcome, res.reward) == (GOAL, 1.0)
    # into a wall or the border: -1
    res = step_world(w, 0, 1, 2, 0, F)
    assert (res.outcome, res.reward, res.x, res.y) == (COLLISION, -1.0, 1, 2)
    res = step_world(w, 0, 0, 0, 3, F)
    assert (res.outcome, res.reward, res.x, res.y) == (COLLISION, -1.0, 0, 0)
    assert reward(CAUGHT, int(S), False) == -1.0
    assert reward(OK, int(F), True) == pytest.approx(0.62)


def test_turns_and_moves():
    w = open_world()
    assert step_world(w, 0, 1, 1, 0, R).heading == 3  # east, clockwise -> south
    assert step_world(w, 0, 1, 1, 3, R).heading == 2
    assert step_world(w, 0, 1, 1, 0, L).heading == 1  # east, counter-clockwise -> north
    assert step_world(w, 0, 1, 1, 3, L).heading == 0
    res = step_world(w, 7, 1, 1, 1, F)
    assert (res.t, res.x, res.y, res.heading, res.outcome) == (8, 1, 2, 1, OK)
    assert step_world(w, 0, 2, 2, 1, S)[1:4] == (2, 2, 1)


def test_caught_reads_the_next_step_and_beats_goal():
    fov = np.zeros((4, 4, 6), dtype=bool)
    fov[1, 1, 2] = True  # cell (2, 1) seen at step 1
    fov[2, 1, 4] = True  # the goal cell seen at step 2
    fov[1, 1, 1] = True  # the agent's own cell (1, 1) seen at step 1
    w = open_world(fov)
    res = step_world(w, 0, 1, 1, 0, F)  # into (2, 1) at step 1
    assert (res.outcome, res.reward, res.x, res.y) == (CAUGHT, -1.0, 2, 1)
    assert step_world(w, 1, 1, 1, 0, F).outcome == OK  # (2, 1) is free at step 2
    assert step_world(w, 0, 1, 1, 0, S).outcome == CAUGHT  # standing still in a seen cell
    assert step_world(w, 0, 1, 1, 0, L).outcome == CAUGHT
    assert step_world(w, 1, 3, 1, 0, F).outcome == CAUGHT  # seen in the goal: caught, not goal
    assert step_world(w, 0, 3, 1, 0, F).outcome == GOAL


def test_turn_helpers_are_the_turns_of_the_dynamics():
    w = open_world()
    for h in Heading:
        left, right = turn_left(int(h)), turn_right(int(h))
        assert turn_right(left) == h == turn_left(right)
        assert step_world(w, 0, 1, 1, int(h), L).heading == left
        assert step_world(w, 0, 1, 1, int(h), R).heading == right
    assert [turn_left(int(h)) for h in Heading] == [1, 2, 3, 0]  # east -> north -> west ...
    assert [turn_right(int(h)) for h in Heading] == [3, 0, 1, 2]  # east -> south -> west ...


def test_integer_codes_have_tables_both_ways():
    assert constants.OUTCOME_NAMES == ("ok", "goal", "collision", "caught")
    assert (OK, GOAL, COLLISION, CAUGHT) == tuple(Outcome) == (0, 1, 2, 3)
    assert constants.REASON_NAMES == ("goal", "caught", "collision", "timeout", "no_path")
    assert constants.ENEMY_KIND_NAMES == ("camera", "guard")
    assert (constants.CAMERA, constants.GUARD) == (0, 1)
    for names, by_name in (
        (constants.HEADING_NAMES, constants.HEADING_BY_NAME),
        (constants.ACTION_NAMES, constants.ACTION_BY_NAME),
        (constants.REASON_NAMES, constants.REASON_BY_NAME),
    ):
        assert [names[by_name[n]] for n in names] == list(names)
    reasons = {constants.REASON_NAMES[r] for r in constants.REASON_OF_OUTCOME.values()}
    assert reasons == {"goal", "collision", "caught"}
    for h in Heading:  # FORWARD's cell step turns with the heading
        dx, dy = int(constants.HEADING_DX[h]), int(constants.HEADING_DY[h])
        nh = turn_left(int(h))
        assert (int(constants.HEADING_DX[nh]), int(constants.HEADING_DY[nh])) == (-dy, dx)


def test_time_beyond_the_horizon():
    assert [frame_index(t, 10, 10) for t in (0, 9, 10, 11, 25)] == [0, 9, 0, 1, 5]
    # with a period of 4 inside a horizon of 10, steps >= 10 repeat steps 6..9
    assert [frame_index(t, 10, 4) for t in (9, 10, 11, 13, 14)] == [9, 6, 7, 9, 6]
    w = open_world(np.zeros((12, 4, 6), dtype=bool))
    assert w.period == 12
    w.meta["period"] = 3
    assert w.period == 3
    for bad in (0, 13, 2.5, True, "3"):
        w.meta["period"] = bad
        assert w.period == 12
