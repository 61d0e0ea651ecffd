"""Every integer code of stealthsim in one place, as IntEnums with their tables both ways.

* :class:`Heading` -- the agent's four headings, counter-clockwise from east (0 = east, 1 = north,
  2 = west, 3 = south), so a left turn adds one and a right turn subtracts one, modulo 4
  (:func:`turn_left`, :func:`turn_right`); :data:`HEADING_DX` / :data:`HEADING_DY` are the cell
  step of FORWARD. Grids are indexed ``[y, x]`` with y up.
* :class:`Action` -- the agent's four actions, in the reference paper's order.
* :class:`Outcome` -- what one step of the agent's dynamics did.
* :class:`Reason` -- why a trajectory ended (``"reason"`` in the trajectory JSON).
* :class:`EnemyKind` -- camera or guard (``World.enemy_kind``).
* :class:`EpochStat` -- the columns of the trainer's per-agent epoch statistics.

Every code's text form (tables, JSON, ``training.csv``) is its lower-case name, :attr:`Code.label`;
the ``*_NAMES`` tuples map code to text and the ``*_BY_NAME`` dicts text to code. The numba
kernels compare plain ints, so the codes they use are also given as module-level ints
(:data:`OK`, :data:`GOAL`, ..., :data:`CAMERA`, :data:`GUARD`), equal to the enum members.

This module imports only numpy: the turn helpers are plain integer functions that the numba
kernels compile (``numba.njit(turn_left)``) and Python code calls directly.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class Code(IntEnum):
    """An integer code whose text form is its lower-case name."""

    @property
    def label(self) -> str:
        """The code as written in tables and JSON (``Reason.NO_PATH.label == "no_path"``)."""
        return self.name.lower()


class Heading(Code):
    """The agent's headings, counter-clockwise from east."""

    EAST = 0
    NORTH = 1
    WEST = 2
    SOUTH = 3


class Action(Code):
    """The agent's four actions, in the reference paper's order (one time step each)."""

    STAY = 0
    FORWARD = 1
    RIGHT = 2  # turn 90 degrees clockwise in place
    LEFT = 3  # turn 90 degrees counter-clockwise in place


class Outcome(Code):
    """What one step of the agent's dynamics did (:func:`stealthsim.agent.dynamics.step`)."""

    OK = 0
    GOAL = 1  # the cell after the step is in the goal area (and unseen)
    COLLISION = 2  # FORWARD into a wall or off the map; the agent stays in its cell
    CAUGHT = 3  # the cell after the step is seen at the next step


class Reason(Code):
    """Why a run ended: the trajectory's ``reason``."""

    GOAL = 0  # reached the goal area
    CAUGHT = 1  # stepped into a seen cell
    COLLISION = 2  # walked into a wall or the border
    TIMEOUT = 3  # out of steps
    NO_PATH = 4  # a planner found no path


class EnemyKind(Code):
    """The kind of each enemy in ``World.enemy_kind`` (cameras first, then guards)."""

    CAMERA = 0
    GUARD = 1


class EpochStat(Code):
    """Columns of the per-agent statistics of a training epoch (``training.csv`` columns)."""

    STEPS = 0
    REWARD = 1
    COLLISIONS = 2  # failures of any kind: collisions and sightings
    CAUGHT = 3  # sightings
    RESTARTS = 4
    REACHED = 5


def _names(codes: type[Code]) -> tuple[str, ...]:
    return tuple(c.label for c in codes)


HEADING_NAMES: tuple[str, ...] = _names(Heading)
HEADING_BY_NAME: dict[str, int] = {name: i for i, name in enumerate(HEADING_NAMES)}
ACTION_NAMES: tuple[str, ...] = _names(Action)
ACTION_BY_NAME: dict[str, int] = {name: i for i, name in enumerate(ACTION_NAMES)}
OUTCOME_NAMES: tuple[str, ...] = _names(Outcome)
REASON_NAMES: tuple[str, ...] = _names(Reason)
REASON_BY_NAME: dict[str, int] = {name: i for i, name in enumerate(REASON_NAMES)}
ENEMY_KIND_NAMES: tuple[str, ...] = _names(EnemyKind)

#: The reason a run ends with, for the outcomes that end a replay (the others go on).
REASON_OF_OUTCOME: dict[int, Reason] = {
    Outcome.GOAL: Reason.GOAL,
    Outcome.COLLISION: Reason.COLLISION,
    Outcome.CAUGHT: Reason.CAUGHT,
}

#: Outcome codes as plain ints, for numba kernels.
OK, GOAL, COLLISION, CAUGHT = (int(o) for o in Outcome)
#: The outcome a greedy replay records when no step ended it (it ran out of steps: TIMEOUT).
NO_OUTCOME = -1
#: Enemy kind codes as plain ints (``World.enemy_kind`` is int8).
CAMERA, GUARD = (int(k) for k in EnemyKind)

#: Cell step of FORWARD for each heading index.
HEADING_DX = np.array([1, 0, -1, 0], dtype=np.int64)
HEADING_DY = np.array([0, 1, 0, -1], dtype=np.int64)


def turn_left(heading: int) -> int:
    """The heading after a LEFT turn (90 degrees counter-clockwise): ``(heading + 1) mod 4``."""
    return (heading + 1) % 4


def turn_right(heading: int) -> int:
    """The heading after a RIGHT turn (90 degrees clockwise): ``(heading + 3) mod 4``."""
    return (heading + 3) % 4
