"""The agent's sensors: what a player who sees only a small window around itself perceives.

Four modules, by job; every name is importable from ``stealthsim.agent.sensors`` itself:

* :mod:`~stealthsim.agent.sensors.paper` -- the paper's 88 inputs (the window groups, target
  direction and heading; their layout in its docstring), :func:`encode_active` and :func:`sense`;
* :mod:`~stealthsim.agent.sensors.spec` -- the player preset's extra groups: the sensor ``spec``
  (:func:`make_spec`), its layout and names (:func:`spec_inputs`, :func:`spec_names`) and the
  agent's memory (:func:`new_memory`);
* :mod:`~stealthsim.agent.sensors.tables` -- the per-level tables they read: walking distances
  to the goal, the anticipation grid, the sensed walls and cones;
* :mod:`~stealthsim.agent.sensors.encode` -- the numba kernel :func:`encode_state` (every group
  under a ``spec``), :func:`level_sensors` and :func:`state_inputs`.
"""

from __future__ import annotations

from stealthsim.agent.sensors.encode import (
    encode_state,
    level_sensors,
    line_of_sight,
    state_inputs,
)
from stealthsim.agent.sensors.paper import (
    HEADING_SENSOR_BIT,
    encode_active,
    goal_cell,
    n_inputs,
    sense,
    sensor_names,
    window_offsets,
)
from stealthsim.agent.sensors.spec import (
    AGE_EDGES,
    BAND_EDGES,
    ENEMY_BITS,
    MEMORY_BITS,
    N_BANDS,
    N_SECTORS,
    NEVER_SEEN,
    PAPER_SPEC,
    PATIENCE_BITS,
    SPEC_AHEAD,
    SPEC_LEN,
    SPEC_MEMORY,
    SPEC_NEXT,
    SPEC_PATIENCE,
    SPEC_ROUTE,
    SPEC_SIGHT,
    SPEC_SLOTS,
    SPEC_SOONPOS,
    make_spec,
    memory_rows,
    new_memory,
    slot_bits,
    spec_inputs,
    spec_names,
)
from stealthsim.agent.sensors.tables import (
    goal_distances,
    level_distances,
    route_distances,
    sensed_world,
    soon_seen,
)

__all__ = [
    "AGE_EDGES",
    "BAND_EDGES",
    "ENEMY_BITS",
    "HEADING_SENSOR_BIT",
    "MEMORY_BITS",
    "NEVER_SEEN",
    "N_BANDS",
    "N_SECTORS",
    "PAPER_SPEC",
    "PATIENCE_BITS",
    "SPEC_AHEAD",
    "SPEC_LEN",
    "SPEC_MEMORY",
    "SPEC_NEXT",
    "SPEC_PATIENCE",
    "SPEC_ROUTE",
    "SPEC_SIGHT",
    "SPEC_SLOTS",
    "SPEC_SOONPOS",
    "encode_active",
    "encode_state",
    "goal_cell",
    "goal_distances",
    "level_distances",
    "level_sensors",
    "line_of_sight",
    "make_spec",
    "memory_rows",
    "n_inputs",
    "new_memory",
    "route_distances",
    "sense",
    "sensed_world",
    "sensor_names",
    "slot_bits",
    "soon_seen",
    "spec_inputs",
    "spec_names",
    "state_inputs",
    "window_offsets",
]
