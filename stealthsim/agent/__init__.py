"""The QCON player-agent of the reference paper: sensors, dynamics, training and greedy replay.

* :mod:`~stealthsim.agent.sensors` -- the 88 binary inputs;
* :mod:`~stealthsim.agent.dynamics` -- what an action does and what it earns (shared with the
  exact search and the Gymnasium environment);
* :mod:`~stealthsim.agent.lockstep` -- the failure-spot rule (the trainer and the Gymnasium
  environments use it) and the batched step with observations;
* :mod:`~stealthsim.agent.qcon` -- the four networks and their update; :class:`QconModel`;
* :mod:`~stealthsim.agent.epoch` -- the one training kernel, single-agent or lock-step
  vectorised;
* :mod:`~stealthsim.agent.train` -- :class:`TrainConfig`, :func:`train` (the driver around it);
* :mod:`~stealthsim.agent.replay` -- :func:`simulate`, greedy runs over entry phases;
* :mod:`~stealthsim.agent.bench` -- :func:`~stealthsim.agent.bench.measure_training`.
"""

from __future__ import annotations

from stealthsim.agent.dynamics import step, step_world
from stealthsim.agent.lockstep import advance, step_agents
from stealthsim.agent.qcon import QconModel
from stealthsim.agent.replay import entry_phases, simulate, waits_for_guards
from stealthsim.agent.sensors import n_inputs, sense
from stealthsim.agent.train import EpochReport, TrainConfig, TrainState, train

__all__ = [
    "EpochReport",
    "QconModel",
    "TrainConfig",
    "TrainState",
    "advance",
    "entry_phases",
    "n_inputs",
    "sense",
    "simulate",
    "step",
    "step_agents",
    "step_world",
    "train",
    "waits_for_guards",
]
