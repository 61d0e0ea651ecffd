"""The training configuration: every value that defines a QCON run, stored in ``model.npz``.

The two presets (:mod:`stealthsim.agent.presets`) are values of this one dataclass; each field
has a one-line doc (``TrainConfig.field_docs``, used by help texts and docs).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields

import numpy as np

from stealthsim.agent.dynamics import (
    REWARD_CLOSER,
    REWARD_FAIL,
    REWARD_FORWARD,
    REWARD_GOAL,
)
from stealthsim.agent.sensors import make_spec, spec_inputs
from stealthsim.errors import StealthsimError

START_PHASES = ("zero", "random")
TARGET_MAPS = ("scale", "clip")
REWARDS = ("paper", "shaped")
LEVEL_SCORES = ("failure", "learnability")


def _is_int(value: object) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _is_real(value: object) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


#: Each field's annotation: how :meth:`TrainConfig.validate` checks its value's type, and how it
#: names the type it wants (numpy's numbers count as numbers; a bool is not one).
_KINDS = {
    "int": (_is_int, "a whole number"),
    "float": (_is_real, "a number"),
    "bool": (lambda v: isinstance(v, (bool, np.bool_)), "true or false"),
    "str": (lambda v: isinstance(v, str), "a string"),
}


@dataclass
class TrainConfig:
    """Everything that defines a QCON training run (stored in ``model.npz``)."""

    epochs: int = 1000
    """Epochs; in an epoch every training level is played once (one episode per agent)."""
    time_samples: int | None = None
    """Steps per epoch at most; None: per level, ``clip(8 * (width + height), 500, 2000)``."""
    hidden: int = 59
    """Hidden units per network (the authors' code: (inputs + 1) * 2 / 3 = 59)."""
    lr: float = 1.0
    """Back-propagation step size on the squared error ``(y - Q)^2 / 2``."""
    lr_end: float | None = 0.1
    """Step size at the last epoch, reached linearly from ``lr``; None: constant ``lr``."""
    alpha: float = 0.5
    """Q-learning rate of eq. (1): the network target is ``Q + alpha * (r + gamma max Q' - Q)``."""
    gamma: float = 0.6
    """Discount factor of eq. (1)."""
    temp_start: float = 1.0
    """Boltzmann temperature at the first epoch (in Q-value units, as eq. 2 reads)."""
    temp_end: float = 0.05
    """Temperature reached at epoch ``temp_epochs`` and kept afterwards."""
    temp_epochs: int | None = None
    """Epochs over which the temperature falls linearly; None: all epochs."""
    view: int = 5
    """Side of the square sensor window in cells (odd); 5 gives the paper's 88 inputs."""
    world_aligned: bool = False
    """Keep the sensor window aligned with the map instead of turning it with the agent."""
    agents: int = 1
    """Agents stepped in lock-step; 1 is the faithful single-agent mode."""
    seed: int = 0
    """Seed of the one random generator behind initial weights, phases and exploration."""
    max_failures: int = 50
    """Consecutive failures after which the agent restarts from the start instead of the spot."""
    init_scale: float = 0.1
    """Initial weights are uniform in +-init_scale; biases start at 0."""
    start_phase: str = "random"
    """World time at which epochs start: "zero", or "random" (uniform over the enemies' cycle)."""
    target_map: str = "scale"
    """How Q values fit the sigmoid's (0, 1): "scale" ([-1, 1.55] mapped linearly) or "clip"."""
    batch_lr_power: float = 0.5
    """In lock-step, each agent's update is scaled by ``1 / agents ** batch_lr_power``."""
    preset: str = "paper"
    """The preset these values came from ("paper", "player"), recorded in ``model.npz``."""
    reward: str = "paper"
    """"paper" (Fig. 5) or "shaped": +1 goal, -1 failure, -step_cost, plus potential shaping."""
    step_cost: float = 0.01
    """With reward "shaped": the cost of every step that neither reaches the goal nor fails."""
    anticipate: int = 0
    """Add the window's cells that will be seen within this many steps (0: off, 1: next step)."""
    route: bool = False
    """Add route sense: which neighbours are one step closer to the goal along free cells."""
    enemy_slots: int = 0
    """Add the nearest ``enemy_slots`` enemies in line of sight (position, heading, cone)."""
    sight: int = 12
    """Sight radius in cells for the enemy slots."""
    ahead: int = 4
    """Steps ahead for each enemy slot's "heading soon" input."""
    memory: int = 0
    """Remember enemies seen within this many steps (last position, heading, age); 0: off."""
    replay: int = 0
    """Lin's lesson replay: passes back over each episode that reached the goal (0: off)."""
    static_as_walls: bool = False
    """Show cells seen at every step (static cones) to the sensors as walls, not as seen cells."""
    gap: float = 0.0
    """Advantage learning: targets lowered by ``gap * (V(s) - Q(s, a))``, gaps grow 1/(1-gap)."""
    patience: int = 0
    """Add patience: steps since the agent last got closer to the goal, 4 bins up to P (0: off)."""
    soon_position: bool = False
    """Each enemy slot also shows where its enemy will be ``ahead`` steps later (how it closes)."""
    level_replay: bool = False
    """Prioritised level replay: each epoch draws its levels by how the agent fails them."""
    level_episodes: int = 0
    """With level replay: episodes per epoch (0: as many as there are training levels)."""
    level_beta: float = 0.3
    """With level replay: rank temperature, ``P_score ~ (1 / rank) ** (1 / beta)``."""
    level_rho: float = 0.3
    """With level replay: share of staleness in each draw, ``(1 - rho) P_score + rho P_stale``."""
    level_score_every: int = 50
    """With level replay: epochs between greedy re-scorings of every level."""
    level_score: str = "failure"
    """With level replay: "failure" (1 - greedy success) or "learnability" (p (1 - p))."""
    level_fixed: int = 0
    """With level replay: the first N training levels are played every epoch, never drawn."""
    demo_passes: int = 0
    """After each epoch, replay the exact path of every level it played as a lesson N times."""
    demo_phases: int = 1
    """With demonstrations: entry phases the lessons rotate over, epoch by epoch (1: step 0)."""

    def validate(self) -> None:
        """Raise StealthsimError on a value no run can use."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise StealthsimError(f"training configuration: {message}")

        for f in fields(self):  # the type first: a --set FIELD=abc is a user's error, one line
            kind = _KINDS.get(str(f.type).removesuffix(" | None"))
            value = getattr(self, f.name)
            if kind is None or (value is None and str(f.type).endswith(" | None")):
                continue
            check, what = kind
            need(check(value), f"{f.name} must be {what}, got {value!r}")
        need(isinstance(self.epochs, int) and self.epochs >= 1, "epochs must be >= 1")
        need(
            self.time_samples is None or 1 <= self.time_samples <= 1_000_000,
            "time samples must be in 1..1000000",
        )
        need(1 <= self.hidden <= 4096, "hidden units must be in 1..4096")
        need(self.lr > 0 and math.isfinite(self.lr), "lr must be > 0")
        need(
            self.lr_end is None or (self.lr_end > 0 and math.isfinite(self.lr_end)),
            "lr end must be > 0",
        )
        need(0 < self.alpha <= 1, "alpha must be in (0, 1]")
        need(0 <= self.gamma <= 1, "gamma must be in [0, 1]")
        need(self.temp_start >= 0 and self.temp_end >= 0, "temperatures must be >= 0")
        need(self.temp_epochs is None or self.temp_epochs >= 1, "temp epochs must be >= 1")
        need(self.view >= 1 and self.view % 2 == 1, "view must be an odd number >= 1")
        need(1 <= self.agents <= 65536, "agents must be in 1..65536")
        need(0 <= self.seed < 2**63, f"seed must be in 0..2**63-1, got {self.seed}")
        need(self.max_failures >= 1, "max failures must be >= 1")
        need(self.init_scale > 0, "init scale must be > 0")
        need(self.start_phase in START_PHASES, f"start phase must be one of {START_PHASES}")
        need(self.batch_lr_power >= 0, "batch lr power must be >= 0")
        need(self.target_map in TARGET_MAPS, f"target map must be one of {TARGET_MAPS}")
        need(self.reward in REWARDS, f"reward must be one of {REWARDS}")
        need(self.reward != "shaped" or self.gamma < 1, "a shaped reward needs gamma < 1")
        need(0 <= self.step_cost < 1 and math.isfinite(self.step_cost), "step cost in [0, 1)")
        need(0 <= self.enemy_slots <= 8, "enemy slots must be in 0..8")
        need(1 <= self.sight <= 1000, "sight must be in 1..1000 cells")
        need(0 <= self.gap < 1, "gap must be in [0, 1)")
        need(0 <= self.replay <= 100, "replay must be in 0..100 passes")
        need(0 <= self.ahead <= 100, "ahead must be in 0..100 steps")
        need(0 <= self.anticipate <= 100, "anticipate must be in 0..100 steps")
        need(0 <= self.memory <= 100_000, "memory must be in 0..100000 steps")
        need(0 <= self.patience <= 100_000, "patience must be in 0..100000 steps")
        need(isinstance(self.level_replay, bool), "level replay must be true or false")
        need(0 <= self.level_episodes <= 1_000_000, "level episodes must be in 0..1000000")
        need(0 < self.level_beta <= 100, "level beta must be in (0, 100]")
        need(0 <= self.level_rho <= 1, "level rho must be in [0, 1]")
        need(1 <= self.level_score_every <= 1_000_000, "level score every must be >= 1")
        need(self.level_score in LEVEL_SCORES, f"level score must be one of {LEVEL_SCORES}")
        need(0 <= self.level_fixed <= 1_000_000, "level fixed must be >= 0")
        need(0 <= self.demo_passes <= 100, "demo passes must be in 0..100")
        need(1 <= self.demo_phases <= 1000, "demo phases must be in 1..1000")

    def spec(self) -> np.ndarray:
        """The sensor ``spec`` the kernels take (:func:`stealthsim.agent.sensors.make_spec`)."""
        return make_spec(
            self.anticipate,
            self.route,
            self.enemy_slots,
            self.sight,
            self.ahead,
            self.memory,
            self.patience,
            self.soon_position,
        )

    @property
    def inputs(self) -> int:
        """Length of the input vector (88 for the paper's sensors)."""
        return spec_inputs(self.view, self.spec())

    def q_range(self) -> tuple[float, float]:
        """``(q_lo, q_span)``: the values network outputs 0 and 1 stand for (minus q_lo)."""
        return q_range(self.target_map, self.gamma, self.reward)

    def temperature(self, epoch: int) -> float:
        """Boltzmann temperature of epoch ``epoch`` (0-based): linear, then flat."""
        span = self.temp_epochs or self.epochs
        if span <= 1:
            return float(self.temp_end)
        f = min(epoch / (span - 1), 1.0)
        return float(self.temp_start + (self.temp_end - self.temp_start) * f)

    def step_size(self, epoch: int) -> float:
        """Back-propagation step size of epoch ``epoch`` (0-based)."""
        if self.lr_end is None or self.epochs <= 1:
            return float(self.lr)
        f = min(epoch / (self.epochs - 1), 1.0)
        return float(self.lr + (self.lr_end - self.lr) * f)

    @classmethod
    def field_docs(cls) -> dict[str, str]:
        """Field name -> its one-line description (for help texts and docs)."""
        import ast
        import inspect

        tree = ast.parse(inspect.getsource(cls))
        body = tree.body[0].body  # type: ignore[attr-defined]
        docs: dict[str, str] = {}
        for node, nxt in zip(body, body[1:], strict=False):
            if isinstance(node, ast.AnnAssign) and isinstance(nxt, ast.Expr):
                docs[node.target.id] = str(nxt.value.value)  # type: ignore[attr-defined]
        return docs


def q_range(target_map: str, gamma: float, reward: str = "paper") -> tuple[float, float]:
    """``(q_lo, q_span)``: the values that network outputs 0 and 1 stand for, minus q_lo.

    ``"clip"``: output = value (targets outside [0, 1] are clipped). ``"scale"`` with the paper's
    reward: output 0 is the failure value -1 and output 1 the largest value the paper's rewards
    allow, ``max(1, 0.62 / (1 - gamma))`` (1.55 for gamma 0.6), so no target is ever clipped.
    ``"scale"`` with the shaped reward: the shaped values lie in [-2, 0] (the potential is the
    enemy-free value, so ``Q - potential <= 0``, and a failure costs at most ``-1 - 1``); outputs
    0 and 1 stand for -2.2 and +0.3, keeping 0 off the sigmoid's flat top.
    """
    if target_map == "clip":
        return 0.0, 1.0
    if reward == "shaped":
        return SHAPED_Q_LO, SHAPED_Q_HI - SHAPED_Q_LO
    best = REWARD_FORWARD + REWARD_CLOSER
    top = REWARD_GOAL if gamma >= 1 else max(REWARD_GOAL, best / (1.0 - gamma))
    return REWARD_FAIL, top - REWARD_FAIL


SHAPED_Q_LO = -2.2
SHAPED_Q_HI = 0.3
