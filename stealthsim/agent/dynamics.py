"""The agent's dynamics and reward: the one definition of what an action does in a World.

State at world step ``t``: the agent's cell ``(x, y)`` and heading index ``h``. An action takes one
step and the world moves on to ``t + 1``:

* FORWARD moves one cell along ``h``; RIGHT / LEFT turn 90 degrees in place; STAY stays.
* The outcome is :data:`COLLISION` if FORWARD would enter a wall or leave the map (the agent stays
  in its cell); else :data:`CAUGHT` if the agent's cell after the step is seen at ``t + 1``
  (``fov[t + 1, y, x]``); else :data:`GOAL` if that cell is in the goal area; else :data:`OK`.
  Collision and caught take precedence over goal: a caught player did not make it.

World time beyond the compiled horizon ``T`` continues periodically by the one time rule,
:func:`stealthsim.world.timing.frame_index` (``World.time_index`` in Python): with the cycle
``P =`` :attr:`World.period <stealthsim.world.world.World.period>` step ``t >= T`` shows the same
picture as ``T - P + (t - T) mod P``. Trajectories keep the absolute time ``t``.

The reward is the paper's Fig. 5: +1 on reaching the goal, -1 on a collision or a sighting;
otherwise +0.02 for FORWARD and -0.015 for the other actions, plus 0.6 if the Euclidean distance
from the cell centre to the goal point shrank, else 0.3 (so 0.62, 0.32 or 0.285).

:func:`step` and :func:`reward` are numba functions callable from Python and from other numba code
(the trainer, the exact search, the Gymnasium environment); :func:`step_world` is the friendly
Python form.
"""

from __future__ import annotations

from typing import NamedTuple

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.constants import (
    CAUGHT,
    COLLISION,
    GOAL,
    HEADING_DX,
    HEADING_DY,
    OK,
    OUTCOME_NAMES,
    Action,
    turn_left,
    turn_right,
)
from stealthsim.world.timing import frame_index
from stealthsim.world.world import World

#: Reward values of the paper's Fig. 5.
REWARD_GOAL = 1.0
REWARD_FAIL = -1.0
REWARD_FORWARD = 0.02
REWARD_OTHER = -0.015
REWARD_CLOSER = 0.6
REWARD_NOT_CLOSER = 0.3

_DX = HEADING_DX
_DY = HEADING_DY
_FORWARD = int(Action.FORWARD)
_RIGHT = int(Action.RIGHT)
_LEFT = int(Action.LEFT)
_turn_left = nb.njit(cache=True)(turn_left)
_turn_right = nb.njit(cache=True)(turn_right)


@nb.njit(cache=True)
def step(walls, goal, fov, horizon, period, t, x, y, heading, action):
    """Apply ``action`` to the agent at cell (x, y) with ``heading`` at world step ``t``.

    Parameters
    ----------
    walls, goal : bool [H, W]
        Wall and goal cells ``[y, x]``; cells beyond the arrays count as wall.
    fov : bool [>= horizon, H, W]
        Seen cells per step.
    horizon, period
        Compiled horizon T and the cycle beyond it (:attr:`World.period`).
    t, x, y, heading, action
        Current step, cell, heading index and :class:`~stealthsim.constants.Action`.

    Returns
    -------
    (x, y, heading, outcome)
        The cell and heading after the step (unchanged on a collision) and the outcome code.
    """
    nx, ny, h = x, y, heading
    if action == _FORWARD:
        nx = x + _DX[heading]
        ny = y + _DY[heading]
        if nx < 0 or ny < 0 or ny >= walls.shape[0] or nx >= walls.shape[1] or walls[ny, nx]:
            return x, y, heading, COLLISION
    elif action == _RIGHT:
        h = _turn_right(heading)
    elif action == _LEFT:
        h = _turn_left(heading)
    if fov[frame_index(t + 1, horizon, period), ny, nx]:
        return nx, ny, h, CAUGHT
    if goal[ny, nx]:
        return nx, ny, h, GOAL
    return nx, ny, h, OK


@nb.njit(cache=True)
def reward(outcome, action, closer):
    """The paper's reinforcement value for one step (Fig. 5).

    Parameters
    ----------
    outcome
        :data:`OK`, :data:`GOAL`, :data:`COLLISION` or :data:`CAUGHT`.
    action
        The action taken.
    closer
        Whether the Euclidean distance from the agent's cell centre to the goal point shrank.
    """
    if outcome == GOAL:
        return REWARD_GOAL
    if outcome == COLLISION or outcome == CAUGHT:
        return REWARD_FAIL
    v = REWARD_FORWARD if action == _FORWARD else REWARD_OTHER
    return v + (REWARD_CLOSER if closer else REWARD_NOT_CLOSER)


@nb.njit(cache=True)
def shaped_reward(outcome, phi_from, phi_to, step_cost, gamma):
    """The player preset's reward: a base reward plus potential-based shaping.

    Base: +1 at the goal, -1 on a collision or a sighting, ``-step_cost`` otherwise -- standing
    still never pays. Shaping (Ng, Harada & Russell 1999): ``F = gamma * phi(s') - phi(s)``, with
    the potential of terminal steps (goal, collision, sighting) taken as 0, so ``F = -phi(s)``
    there; such shaping leaves the optimal policy unchanged. ``phi`` is the enemy-free value
    of a cell (:func:`potential`, which counts moves, not turns), so a move one step closer to
    the goal earns exactly 0 and every delay (a wait, a turn, a detour) costs.
    """
    if outcome == GOAL:
        return REWARD_GOAL - phi_from
    if outcome == COLLISION or outcome == CAUGHT:
        return REWARD_FAIL - phi_from
    return -step_cost + gamma * phi_to - phi_from


def potential(dist: np.ndarray, step_cost: float, gamma: float) -> np.ndarray:
    """The shaping potential of each cell: its value if there were no enemies (float64 [H, W]).

    With ``d`` the walking distance to the goal area (:func:`stealthsim.agent.sensors.
    goal_distances`), the enemy-free optimal return under the base reward is
    ``gamma^(d-1) * (1 + c / (1 - gamma)) - c / (1 - gamma)`` for ``c = step_cost``; cells that
    cannot reach the goal (and walls) get the never-arriving value ``-c / (1 - gamma)``.
    """
    c = float(step_cost) / (1.0 - float(gamma))
    d = np.asarray(dist, dtype=np.float64)
    phi = np.where(d >= 1, gamma ** np.maximum(d - 1, 0) * (REWARD_GOAL + c) - c, -c)
    return np.where(d == 0, REWARD_GOAL, phi)


@nb.njit(cache=True)
def goal_dist2(x, y, goal_x, goal_y):
    """Squared distance from the centre of cell (x, y) to the goal point (world coordinates)."""
    dx = x + 0.5 - goal_x
    dy = y + 0.5 - goal_y
    return dx * dx + dy * dy


class StepResult(NamedTuple):
    """What one action did: the new state, the outcome and the paper's reward."""

    t: int
    x: int
    y: int
    heading: int
    outcome: int
    reward: float

    @property
    def outcome_name(self) -> str:
        """The outcome's name (:data:`OUTCOME_NAMES`)."""
        return OUTCOME_NAMES[self.outcome]


def step_world(world: World, t: int, x: int, y: int, heading: int, action: int) -> StepResult:
    """Apply ``action`` at world step ``t`` (Python form of :func:`step` plus :func:`reward`)."""
    nx, ny, nh, outcome = step(
        world.walls,
        world.goal,
        world.fov,
        world.horizon,
        world.period,
        int(t),
        int(x),
        int(y),
        int(heading),
        int(action),
    )
    gx, gy = float(world.goal_xy[0]), float(world.goal_xy[1])
    closer = goal_dist2(nx, ny, gx, gy) < goal_dist2(int(x), int(y), gx, gy)
    return StepResult(
        int(t) + 1,
        int(nx),
        int(ny),
        int(nh),
        int(outcome),
        float(reward(outcome, int(action), closer)),
    )
