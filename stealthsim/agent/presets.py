"""The agent's two presets: ``paper`` (the reproduction) and ``player`` (the designer's default).

Both are values of one :class:`~stealthsim.agent.train.TrainConfig`, trained and replayed by the
same code; ``model.npz`` records the preset with the rest of the configuration.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any

from stealthsim.agent.train import TrainConfig
from stealthsim.errors import StealthsimError

#: Preset names, the default first.
PRESETS = ("player", "paper")
DEFAULT_PRESET = "player"

_PRESET_VALUES: dict[str, dict[str, Any]] = {
    "paper": {},
    "player": {
        "epochs": 3000,
        "reward": "shaped",
        "gamma": 0.99,
        "gap": 0.9,
        "step_cost": 0.01,
        "anticipate": 4,
        "static_as_walls": True,
        "route": True,
        "enemy_slots": 2,
        "sight": 12,
    },
}


def preset_config(name: str = DEFAULT_PRESET, **overrides: Any) -> TrainConfig:
    """The :class:`TrainConfig` of preset ``name`` with ``overrides`` (None values are ignored)."""
    if name not in _PRESET_VALUES:
        raise StealthsimError(f"unknown preset {name!r}; choose one of {', '.join(PRESETS)}")
    known = {f.name for f in fields(TrainConfig)}
    unknown = sorted(set(overrides) - known)
    if unknown:
        raise StealthsimError(f"unknown training option(s): {', '.join(unknown)}")
    values = {**_PRESET_VALUES[name], "preset": name}
    values.update({k: v for k, v in overrides.items() if v is not None})
    return TrainConfig(**values)


#: Training seeds run by default (``train --seeds``, ``compare --train``): results over seeds.
DEFAULT_SEEDS = 2
