"""Gymnasium environments on a stealthsim level (optional extra ``stealthsim[gym]``).

Importing this module registers ``stealthsim/Stealth-v0``, so::

    import gymnasium
    env = gymnasium.make("stealthsim.envs:stealthsim/Stealth-v0", level="levels/paper/fig9.yaml")

works (Gymnasium 1.x has no entry-point plugins; the ``module:`` prefix imports this module).

:class:`StealthEnv` -- one player-agent, exactly the QCON trainer's world:

* **Observation**: the agent's 88 binary sensors (``MultiBinary(88)`` for the default 5 x 5 view;
  ``3 * (view**2 + 1) + 10`` inputs in general), encoded by :mod:`stealthsim.agent.sensors`.
* **Actions**: ``Discrete(4)`` in the paper's order: 0 STAY, 1 FORWARD, 2 RIGHT-TURN, 3 LEFT-TURN.
* **Reward**: the paper's Fig. 5 (:func:`stealthsim.agent.dynamics.reward`): +1 at the goal, -1 on
  a collision or a sighting, else 0.62 / 0.32 for FORWARD (closer / not) and 0.285 otherwise.
* **Collisions** follow the trainer's rule by default (``on_failure="continue"``): the agent goes
  on from the failure spot, its state before the failing action, and after ``max_failures`` (50)
  failures in a row it is put back on the start. ``on_failure="terminate"`` ends the episode on
  the first collision or sighting instead (a replay-style episode).
* **terminated** when the goal area is reached (or on failure with ``"terminate"``);
  **truncated** after ``max_steps`` steps (default: the compiled horizon).
* ``reset(options={"phase": p})`` enters the level at world step ``p`` (default 0).

:class:`StealthVectorEnv` runs ``num_envs`` copies in lock-step through one numba call per step
(:func:`stealthsim.agent.lockstep.step_agents`, the batched step also behind the trainer's
failure rule), with Gymnasium's default next-step autoreset. Copy ``i`` enters at phase
``floor(i * P / num_envs)`` of the enemies' cycle ``P``, as greedy replays do.
"""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from stealthsim.agent.lockstep import encode_into, step_agents
from stealthsim.agent.sensors import goal_cell, n_inputs, window_offsets
from stealthsim.constants import CAUGHT, COLLISION, GOAL, OUTCOME_NAMES, Reason
from stealthsim.errors import StealthsimError
from stealthsim.world.world import World

ENV_ID = "stealthsim/Stealth-v0"
_FAILURE_MODES = ("continue", "terminate")


def _world_of(level: str | os.PathLike[str] | World) -> World:
    if isinstance(level, World):
        return level
    from stealthsim.level import Level

    if isinstance(level, Level):
        from stealthsim.world import compile_level

        return compile_level(level)
    import stealthsim

    return stealthsim.load_level(level)


class _Core:
    """What both environments share: the world arrays, the sensor window, the failure rule."""

    def __init__(
        self,
        level: Any,
        view: int,
        max_steps: int | None,
        on_failure: str,
        world_aligned: bool,
        max_failures: int,
    ) -> None:
        if on_failure not in _FAILURE_MODES:
            raise StealthsimError(
                f"on_failure must be 'continue' or 'terminate', got {on_failure!r}"
            )
        if max_steps is not None and max_steps < 1:
            raise StealthsimError(f"max_steps must be >= 1, got {max_steps}")
        self.world = _world_of(level)
        w = self.world
        self.view = view
        self.offsets = window_offsets(view, world_aligned)
        self.n_in = n_inputs(view)
        self.horizon = w.horizon
        self.period = w.period
        self.start = np.asarray(w.start, dtype=np.int64)[:3].copy()
        self.goal_xy = np.asarray(w.goal_xy, dtype=np.float64)
        self.goal_cell = np.array(goal_cell(w), dtype=np.int64)
        self.max_steps = int(max_steps) if max_steps is not None else w.horizon
        self.terminate_on_failure = on_failure == "terminate"
        # "terminate" never reaches the restart rule; keep the counter harmless then
        self.max_failures = int(max_failures)
        self.idx = np.empty(self.n_in, np.int32)

    def step(self, t, x, y, h, fails, actions, obs):
        w = self.world
        return step_agents(
            w.walls,
            w.goal,
            w.fov,
            self.horizon,
            self.period,
            self.start,
            self.goal_xy,
            self.goal_cell,
            self.offsets,
            t,
            x,
            y,
            h,
            fails,
            actions,
            self.max_failures,
            obs,
        )

    def encode(self, t: int, x: int, y: int, h: int, row: np.ndarray) -> None:
        w = self.world
        encode_into(
            w.walls,
            w.goal,
            w.fov,
            self.horizon,
            self.period,
            self.goal_cell,
            self.offsets,
            t,
            x,
            y,
            h,
            self.idx,
            row,
        )

    def done_flags(self, outcomes: np.ndarray, steps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        terminated = outcomes == GOAL
        if self.terminate_on_failure:
            terminated |= (outcomes == COLLISION) | (outcomes == CAUGHT)
        truncated = ~terminated & (steps >= self.max_steps)
        return terminated, truncated


class StealthEnv(gym.Env):
    """One player-agent on a stealthsim level (see the module docstring for the contract).

    Parameters
    ----------
    level
        A level file path, a :class:`~stealthsim.level.Level` or a compiled
        :class:`~stealthsim.world.World`.
    view
        Side of the sensor window in cells (odd; default 5, the paper's 88 inputs).
    max_steps
        Steps before ``truncated``; default the compiled horizon.
    render_mode
        ``None`` or ``"rgb_array"`` (frames drawn like ``stealthsim render LEVEL --t STEP``).
    on_failure
        ``"continue"`` (the trainer's failure-spot rule) or ``"terminate"``.
    world_aligned
        Keep the sensor window aligned with the map instead of turning it with the agent.
    max_failures
        Consecutive failures after which the agent restarts from the start (``"continue"``).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 8}

    def __init__(
        self,
        level: str | os.PathLike[str] | World,
        view: int = 5,
        max_steps: int | None = None,
        render_mode: str | None = None,
        on_failure: str = "continue",
        world_aligned: bool = False,
        max_failures: int = 50,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise StealthsimError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._core = _Core(level, view, max_steps, on_failure, world_aligned, max_failures)
        self.world = self._core.world
        self.render_mode = render_mode
        self.observation_space = spaces.MultiBinary(self._core.n_in)
        self.action_space = spaces.Discrete(4)
        self._state = np.zeros((5, 1), np.int64)  # t, x, y, heading, fails
        self._obs = np.zeros((1, self._core.n_in), np.int8)
        self._steps = 0
        self._path: list[tuple[int, float, float]] = []
        self._actions: list[int] = []

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Start an episode on the level's start at world step ``options["phase"]`` (default 0).

        Returns
        -------
        observation : np.ndarray
            int8 [n_inputs]: the binary sensors.
        info : dict
            ``t``, ``x``, ``y``, ``heading`` and ``failures`` (consecutive failures so far).

        Raises
        ------
        StealthsimError
            When the phase is negative.
        """
        super().reset(seed=seed)
        phase = int((options or {}).get("phase", 0))
        if phase < 0:
            raise StealthsimError(f"phase must be >= 0, got {phase}")
        sx, sy, sh = (int(v) for v in self._core.start)
        self._state[:, 0] = (phase, sx, sy, sh, 0)
        self._steps = 0
        self._core.encode(phase, sx, sy, sh, self._obs[0])
        self._path = [(phase, sx + 0.5, sy + 0.5)]
        self._actions = []
        return self._obs[0].copy(), self._info(None)

    def step(self, action: int) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Apply ``action`` (0 STAY, 1 FORWARD, 2 RIGHT-TURN, 3 LEFT-TURN) for one step.

        Returns
        -------
        observation : np.ndarray
            int8 [n_inputs]: the binary sensors after the step.
        reward : float
            The paper's Fig. 5 reward.
        terminated, truncated : bool
            As in the module docstring.
        info : dict
            As :meth:`reset` gives it, plus ``outcome`` (the step's outcome name).

        Raises
        ------
        StealthsimError
            When ``action`` is not one of 0..3.
        """
        if not self.action_space.contains(action):
            raise StealthsimError(f"action must be 0..3, got {action!r}")
        t, x, y, h, fails = self._state
        outcomes, rewards = self._core.step(t, x, y, h, fails, np.array([int(action)]), self._obs)
        self._steps += 1
        terminated, truncated = self._core.done_flags(outcomes, np.array([self._steps]))
        self._path.append((int(t[0]), int(x[0]) + 0.5, int(y[0]) + 0.5))
        self._actions.append(int(action))
        return (
            self._obs[0].copy(),
            float(rewards[0]),
            bool(terminated[0]),
            bool(truncated[0]),
            self._info(int(outcomes[0])),
        )

    def _info(self, outcome: int | None) -> dict[str, Any]:
        t, x, y, h, fails = (int(v[0]) for v in self._state)
        info = {"t": t, "x": x, "y": y, "heading": h, "failures": fails}
        if outcome is not None:
            info["outcome"] = OUTCOME_NAMES[outcome]
        return info

    def render(self) -> np.ndarray | None:
        """The level at the agent's world step with its path so far, as an RGB frame.

        Returns
        -------
        np.ndarray or None
            uint8 [height, width, 3] with ``render_mode="rgb_array"``, else ``None``.
        """
        if self.render_mode != "rgb_array":
            return None
        from stealthsim import render
        from stealthsim.trajectory import Trajectory

        traj = Trajectory(
            self.world.name,
            "agent",
            False,
            np.array(self._path, dtype=float),
            list(self._actions),
            reason=Reason.TIMEOUT.label,
        )
        fig = render.render_level(
            self.world,
            t=int(self._state[0, 0]),  # drawn as frame world.time_index(t), what the agent sees
            trajectories=[traj],
            labels=False,
        )
        return render.figure_rgb(fig)


class StealthVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`StealthEnv` stepped in lock-step by one numba call.

    Same parameters as :class:`StealthEnv` (without rendering), plus ``num_envs``. Uses
    next-step autoreset: after a copy's episode ends, its next ``step`` resets it (the action is
    ignored, the reward is 0) and returns its first observation.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(
        self,
        level: str | os.PathLike[str] | World,
        num_envs: int = 8,
        view: int = 5,
        max_steps: int | None = None,
        on_failure: str = "continue",
        world_aligned: bool = False,
        max_failures: int = 50,
    ) -> None:
        if num_envs < 1:
            raise StealthsimError(f"num_envs must be >= 1, got {num_envs}")
        self._core = _Core(level, view, max_steps, on_failure, world_aligned, max_failures)
        self.world = self._core.world
        self.num_envs = int(num_envs)
        self.single_observation_space = spaces.MultiBinary(self._core.n_in)
        self.single_action_space = spaces.Discrete(4)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        n = self.num_envs
        self._t, self._x, self._y, self._h, self._fails = (np.zeros(n, np.int64) for _ in range(5))
        self._steps = np.zeros(n, np.int64)
        self._phase = (np.arange(n) * self._core.period // n).astype(np.int64)
        self._obs = np.zeros((n, self._core.n_in), np.int8)
        self._autoreset = np.zeros(n, dtype=bool)

    def _reset_one(self, i: int) -> None:
        sx, sy, sh = (int(v) for v in self._core.start)
        self._t[i], self._x[i], self._y[i], self._h[i] = self._phase[i], sx, sy, sh
        self._fails[i] = 0
        self._steps[i] = 0
        self._core.encode(int(self._t[i]), sx, sy, sh, self._obs[i])

    def reset(
        self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every copy to the start, each at its entry phase.

        Parameters
        ----------
        seed
            Reseeds ``np_random`` (of a list, its first element).
        options
            ``{"phases": [...]}`` sets each copy's entry phase (world step), kept for later
            resets.

        Returns
        -------
        observations : np.ndarray
            int8 [num_envs, n_inputs].
        info : dict
            Empty.

        Raises
        ------
        StealthsimError
            When ``phases`` is not ``num_envs`` steps >= 0.
        """
        if seed is not None:
            self._np_random, self._np_random_seed = gym.utils.seeding.np_random(
                seed if isinstance(seed, int) else seed[0]
            )
        if options and "phases" in options:
            phases = np.asarray(options["phases"], dtype=np.int64).reshape(-1)
            if phases.shape != (self.num_envs,) or (phases < 0).any():
                raise StealthsimError(f"phases must be {self.num_envs} steps >= 0")
            self._phase = phases.copy()
        for i in range(self.num_envs):
            self._reset_one(i)
        self._autoreset[:] = False
        return self._obs.copy(), {}

    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Step every copy with its action, with next-step autoreset.

        A copy whose episode ended on the previous step is reset instead: its action is ignored,
        its reward is 0 and it is neither terminated nor truncated.

        Returns
        -------
        observations : np.ndarray
            int8 [num_envs, n_inputs].
        rewards, terminated, truncated : np.ndarray
            [num_envs] each.
        info : dict
            ``outcome`` (int outcome codes, [num_envs]) and its mask ``_outcome`` (false for the
            copies that were reset).

        Raises
        ------
        StealthsimError
            When an action is not one of 0..3.
        """
        actions = np.asarray(actions, dtype=np.int64).reshape(self.num_envs)
        if ((actions < 0) | (actions > 3)).any():
            raise StealthsimError("actions must be 0..3")
        resetting = self._autoreset.copy()
        outcomes, rewards = self._core.step(
            self._t, self._x, self._y, self._h, self._fails, actions, self._obs
        )
        self._steps += 1
        terminated, truncated = self._core.done_flags(outcomes, self._steps)
        for i in np.flatnonzero(resetting):
            self._reset_one(int(i))
        rewards[resetting] = 0.0
        terminated[resetting] = False
        truncated[resetting] = False
        self._autoreset = terminated | truncated
        info = {"outcome": outcomes, "_outcome": ~resetting}
        return self._obs.copy(), rewards, terminated, truncated, info


gym.register(
    id=ENV_ID,
    entry_point="stealthsim.envs:StealthEnv",
    vector_entry_point="stealthsim.envs:StealthVectorEnv",
)
