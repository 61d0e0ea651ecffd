"""One step of many agents at once, with the training protocol's failure rule.

:func:`advance` is the protocol around :func:`~stealthsim.agent.dynamics.step`: after a collision
or a sighting the agent continues from the failure spot (its state before the failing action)
unless it has failed ``max_failures`` times in a row, then it restarts from the start. The
trainer (:func:`~stealthsim.agent.epoch.run_epoch`) and the Gymnasium environments
(:mod:`stealthsim.envs`) both call it, so the rule exists once; :func:`step_agents` applies it to
a batch of agents and encodes their next observations in the same pass.
"""

from __future__ import annotations

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.agent.dynamics import goal_dist2, reward, shaped_reward, step
from stealthsim.agent.sensors import encode_active
from stealthsim.constants import CAUGHT, COLLISION, GOAL
from stealthsim.world.timing import frame_index


@nb.njit(cache=True)
def advance(
    walls,
    goal,
    fov,
    horizon,
    period,
    start,
    goal_xy,
    t,
    x,
    y,
    h,
    fails,
    action,
    max_failures,
    phi,
    shaped,
    step_cost,
    gamma,
):
    """Apply ``action`` under the training protocol.

    ``shaped`` selects the reward: False is the paper's Fig. 5
    (:func:`~stealthsim.agent.dynamics.reward`); True is the player preset's
    :func:`~stealthsim.agent.dynamics.shaped_reward` with potential grid ``phi`` ([H, W], the
    enemy-free value of each cell), ``step_cost`` and ``gamma``.

    Returns
    -------
    (x, y, heading, fails, outcome, reward, restarted)
        The state the agent continues from at step ``t + 1``, its consecutive-failure count, the
        step's outcome and reward, and whether the failures rule sent it back to the start.
    """
    nx, ny, nh, outcome = step(walls, goal, fov, horizon, period, t, x, y, h, action)
    if shaped:
        r = shaped_reward(outcome, phi[y, x], phi[ny, nx], step_cost, gamma)
    else:
        closer = goal_dist2(nx, ny, goal_xy[0], goal_xy[1]) < goal_dist2(
            x, y, goal_xy[0], goal_xy[1]
        )
        r = reward(outcome, action, closer)
    restarted = False
    if outcome == COLLISION or outcome == CAUGHT:
        fails += 1
        if fails >= max_failures:
            x, y, h = start[0], start[1], start[2]
            fails = 0
            restarted = True
    else:
        x, y, h = nx, ny, nh
        if outcome != GOAL:
            fails = 0
    return x, y, h, fails, outcome, r, restarted


_NO_PHI = np.zeros((1, 1), np.float64)


@nb.njit(cache=True)
def step_agents(
    walls,
    goal,
    fov,
    horizon,
    period,
    start,
    goal_xy,
    goal_cell,
    offsets,
    t,
    x,
    y,
    h,
    fails,
    actions,
    max_failures,
    obs,
):
    """Advance every agent of a batch by one step (in place) and write its next observation.

    ``t, x, y, h, fails`` are int64 [N] state arrays updated in place; ``obs`` (uint8 or int8
    [N, n_inputs]) receives the dense inputs of each agent's new state. Returns the outcomes
    (int64 [N]) and rewards (float64 [N]).
    """
    n = t.shape[0]
    outcomes = np.empty(n, np.int64)
    rewards = np.empty(n, np.float64)
    idx = np.empty(obs.shape[1], np.int32)
    for i in range(n):
        xi, yi, hi, fi, oc, r, _ = advance(
            walls,
            goal,
            fov,
            horizon,
            period,
            start,
            goal_xy,
            t[i],
            x[i],
            y[i],
            h[i],
            fails[i],
            actions[i],
            max_failures,
            _NO_PHI,
            False,
            0.0,
            0.0,
        )
        t[i] += 1
        x[i], y[i], h[i], fails[i] = xi, yi, hi, fi
        outcomes[i] = oc
        rewards[i] = r
        encode_into(
            walls, goal, fov, horizon, period, goal_cell, offsets, t[i], xi, yi, hi, idx, obs[i]
        )
    return outcomes, rewards


@nb.njit(cache=True)
def encode_into(walls, goal, fov, horizon, period, goal_cell, offsets, t, x, y, h, idx, row):
    """Write the dense observation of state (t, x, y, h) into ``row`` (zeroed first)."""
    row[:] = 0
    m = encode_active(
        walls,
        goal,
        fov[frame_index(t, horizon, period)],
        x,
        y,
        h,
        goal_cell[0],
        goal_cell[1],
        offsets,
        idx,
    )
    for k in range(m):
        row[idx[k]] = 1
