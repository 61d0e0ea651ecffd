"""The player preset's extra senses: the sensor ``spec``, the layout of its groups, their names.

The ``player`` preset sees more than the paper's 88 inputs (:mod:`stealthsim.agent.sensors.paper`):
groups appended after them, each switched by one entry of the int64 ``spec`` array the kernels
take (the table below). This module fixes that layout -- where each group and each enemy or memory
slot's bits lie (:func:`spec_inputs`, :func:`slot_bits`, :func:`spec_names`) -- and the agent's
memory array the kernels keep between steps (:func:`new_memory`); the bits themselves are written
by :func:`~stealthsim.agent.sensors.encode.encode_state`.
"""

from __future__ import annotations

import numpy as np

from stealthsim.agent.sensors.paper import n_inputs, sensor_names

# -- the player preset's extra senses ------------------------------------------------------------
# The ``player`` preset (stealthsim.agent.presets) sees more than the paper's 88 inputs, in groups
# appended after them, each switched by one entry of the int64 ``spec`` array the kernels take:
#
# ==========  ==========================================================================
# spec[k]     group
# ==========  ==========================================================================
# 0 NEXT      anticipation: the window's cells that will be seen within the next NEXT steps
#             (1: the next step only) -- what a player who watches the cones move expects: n + 1
# 1 ROUTE     route sense: the neighbours (ahead, right, behind, left) one step closer to the goal
#             along the free cells (the geodesic distance), and "none": 5
# 2 SLOTS     enemies themselves: the nearest ``SLOTS`` enemies in the player's line of sight
#             within ``SIGHT`` cells, each as direction x distance band, relative heading,
#             whether the player is inside its cone angle, or "none": ENEMY_BITS per slot
# 3 SIGHT     sight radius in cells for the enemy slots
# 4 AHEAD     steps ahead for each slot's "heading soon" (a guard about to turn round, the way a
#             camera sweeps): what a player who has watched a patrol expects
# 5 MEMORY    memory: the most recently seen enemy that is in no slot now, if seen within
#             MEMORY steps -- where it was last seen, which way it faced, how long ago
#             (needs SLOTS > 0; the kernels keep each agent's last sightings)
# 6 PATIENCE  patience: how long since the agent last got closer to the goal than ever before
#             in this entry (walking distance), in 4 bins: 0, 1 .. P/4 - 1, P/4 .. P - 1, >= P
#             steps (P = PATIENCE; 16 gives 0, 1-3, 4-15, >= 16): 4. What lets a deterministic
#             policy break a waiting cycle (the kernels keep each agent's best distance)
# 7 SOONPOS   each enemy slot also shows where its enemy will be AHEAD steps later (direction x
#             distance band from the player's cell now): how fast it closes in. +32 per slot
# ==========  ==========================================================================
#
# An enemy slot holds, one-hot per group: its direction from the player (8 sectors of 45 degrees,
# counter-clockwise from straight ahead) x distance band (< 2.5, < 4.5, < 7.5, up to SIGHT cells);
# its heading relative to the player's now and AHEAD steps later (same, left, opposite, right);
# whether the player is inside its cone angle; within its view range; whether it moves; or "none".
#
# All in the agent's turning frame, like the window. With every entry 0 the inputs are the
# paper's 88, in the paper's order, and the kernels compute exactly what they did before.
SPEC_NEXT, SPEC_ROUTE, SPEC_SLOTS, SPEC_SIGHT, SPEC_AHEAD, SPEC_MEMORY, SPEC_PATIENCE = range(7)
SPEC_SOONPOS = 7
SPEC_LEN = 8
#: Patience bins (spec[6] > 0).
PATIENCE_BITS = 4
#: Enemy-slot layout: 8 directions x 4 distance bands, heading now, heading soon, in cone, in
#: range, moving, none.
N_SECTORS, N_BANDS = 8, 4
_E_HEAD = N_SECTORS * N_BANDS
_E_SOON = _E_HEAD + 4
_E_CONE = _E_SOON + 4
_E_RANGE = _E_CONE + 1
_E_MOVES = _E_RANGE + 1
ENEMY_BITS = _E_MOVES + 2
#: Memory-slot layout: where the enemy was last seen (8 directions x 4 bands, from the player's
#: pose now), its heading then (relative to the player now), how long ago (4 bands), none.
_M_HEAD = N_SECTORS * N_BANDS
_M_AGE = _M_HEAD + 4
MEMORY_BITS = _M_AGE + 4 + 1
#: Upper edges of the age bands in steps (the last runs to the memory length).
AGE_EDGES = np.array([2.5, 5.5, 11.5], dtype=np.float64)
#: A memory array row that was never written (``last seen`` far in the past).
NEVER_SEEN = -1e18
#: Upper edges of the distance bands in cells (the last band runs to the sight radius).
BAND_EDGES = np.array([2.5, 4.5, 7.5], dtype=np.float64)
PAPER_SPEC = np.zeros(SPEC_LEN, dtype=np.int64)


def make_spec(
    anticipate: int,
    route: bool,
    enemy_slots: int,
    sight: int,
    ahead: int = 4,
    memory: int = 0,
    patience: int = 0,
    soon_position: bool = False,
) -> np.ndarray:
    """The int64 sensor ``spec`` of a configuration (see the table above)."""
    spec = np.zeros(SPEC_LEN, dtype=np.int64)
    spec[SPEC_SOONPOS] = int(bool(soon_position)) if enemy_slots > 0 else 0
    spec[SPEC_PATIENCE] = int(patience)
    spec[SPEC_MEMORY] = int(memory) if enemy_slots > 0 else 0
    spec[SPEC_AHEAD] = int(ahead)
    spec[SPEC_NEXT] = int(anticipate)
    spec[SPEC_ROUTE] = int(bool(route))
    spec[SPEC_SLOTS] = int(enemy_slots)
    spec[SPEC_SIGHT] = int(sight)
    return spec


def slot_bits(spec: np.ndarray) -> int:
    """Inputs per enemy slot: :data:`ENEMY_BITS`, plus the position soon with ``spec[7]``."""
    return ENEMY_BITS + (N_SECTORS * N_BANDS if spec[SPEC_SOONPOS] else 0)


def spec_inputs(view: int, spec: np.ndarray) -> int:
    """Length of the input vector for window ``view`` and sensor ``spec``."""
    n = view * view
    total = n_inputs(view)
    total += (n + 1) if spec[SPEC_NEXT] else 0
    total += 5 if spec[SPEC_ROUTE] else 0
    total += int(spec[SPEC_SLOTS]) * slot_bits(spec)
    total += MEMORY_BITS if spec[SPEC_MEMORY] > 0 else 0
    total += PATIENCE_BITS if spec[SPEC_PATIENCE] > 0 else 0
    return total


def spec_names(view: int, spec: np.ndarray) -> list[str]:
    """A readable name for every input of ``spec``, in order."""
    names = sensor_names(view)
    if spec[SPEC_NEXT]:
        names += [f"soon[r{k // view},c{k % view}]" for k in range(view * view)] + ["soon_none"]
    if spec[SPEC_ROUTE]:
        names += ["route_ahead", "route_right", "route_behind", "route_left", "route_none"]
    for s in range(int(spec[SPEC_SLOTS])):
        names += [f"enemy{s}_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)]
        rel = ("same", "left", "opposite", "right")
        names += [f"enemy{s}_faces_{r}" for r in rel]
        names += [f"enemy{s}_soon_faces_{r}" for r in rel]
        names += [f"enemy{s}_in_cone", f"enemy{s}_in_range", f"enemy{s}_moves", f"enemy{s}_none"]
        if spec[SPEC_SOONPOS]:
            names += [
                f"enemy{s}_soon_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)
            ]
    if spec[SPEC_MEMORY] > 0:
        names += [f"memory_dir{d}_band{b}" for d in range(N_SECTORS) for b in range(N_BANDS)]
        names += [f"memory_faced_{r}" for r in ("same", "left", "opposite", "right")]
        names += ["memory_age1", "memory_age2", "memory_age3", "memory_age4", "memory_none"]
    if spec[SPEC_PATIENCE] > 0:
        names += ["patience_0", "patience_1", "patience_2", "patience_3"]
    return names


def memory_rows(n_enemies: int) -> int:
    """Rows of an agent's memory array: one per enemy (at least one), then the patience row."""
    return max(1, n_enemies) + 1


def new_memory(n_enemies: int) -> np.ndarray:
    """A fresh memory for one agent: float64 [max(1, n) + 1, 4].

    Row e < n is enemy e's last sighting (x, y, heading, t), the last row the patience state
    (best distance, step it was reached, -, entry step); ``t = NEVER_SEEN`` marks a row never
    written.
    """
    mem = np.zeros((memory_rows(n_enemies), 4), dtype=np.float64)
    mem[:, 3] = NEVER_SEEN
    return mem
