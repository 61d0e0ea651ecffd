"""Exact space-time search: is the level solvable, how fast, and from where is it still solvable.

The state of the player at step ``t`` is ``(heading, y, x)``; every action (STAY, FORWARD, RIGHT,
LEFT) takes one step, and it is legal when the cell after it is inside the map, not a wall and not
seen at ``t + 1`` -- the agent's own dynamics (:mod:`stealthsim.agent.dynamics`). Because every
action costs one step, a breadth-first wavefront over time is exact: the set of states reachable at
``t + 1`` is the set of successors of the states reachable at ``t`` that are legal at ``t + 1``, and
the first step at which that set touches the goal area is the earliest arrival.

The set at one step is a ``uint8 [H, W]`` grid with one bit per heading (bit ``h`` set: "reachable
facing ``h``"). Turns are bit rotations, FORWARD is a shift of bit ``h`` by one cell along ``h``,
STAY keeps the bits, and legality is an AND with the free cells of the next step, so a step is a
dozen whole-array numpy operations and no Python loop touches a cell. Packing the four headings in
one byte keeps the stored wavefront (needed to backtrack) at ``H * W`` bytes per step and lets one
operation act on all headings at once. The shifts are derived from the same heading tables
(:data:`~stealthsim.constants.HEADING_DX`, :data:`~stealthsim.constants.HEADING_DY`) the agent uses.

The backward pass (:func:`safe_region`) runs the same recurrence in reverse from the goal: a cell is
*safe* at step ``t`` when, for at least one heading, some legal action sequence from there reaches
the goal area by the last step of the horizon.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stealthsim.constants import HEADING_DX, HEADING_DY, Action, Reason, turn_left, turn_right
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: Bit of each heading in a wavefront grid.
_BIT = np.array([1 << h for h in range(4)], dtype=np.uint8)
_ALL = np.uint8(15)

# Preference when several predecessors reach the same state during the backtrack: wait, else move,
# else turn. Preferring STAY going backwards means every move happens as early as it can, so the
# path walks up to the danger and waits there (in the alcove, behind the corner) rather than
# idling at the start; and it waits with STAY rather than by turning on the spot.
_PREFERENCE = (Action.STAY, Action.FORWARD, Action.RIGHT, Action.LEFT)


@dataclass
class SearchResult:
    """The outcome of :func:`plan_optimal` on one world.

    Attributes
    ----------
    solvable
        Whether the goal area can be reached within the horizon without being seen.
    optimal_steps
        Earliest arrival step (``None`` when unsolvable).
    states
        ``int [optimal_steps + 1, 4]`` rows ``(t, x, y, heading_idx)`` of one optimal path, start
        first (``None`` when unsolvable).
    actions
        The :class:`~stealthsim.constants.Action` indices of that path, one per step (``None`` when
        unsolvable).
    explored_steps
        How many steps the wavefront advanced before it met the goal or died out.
    start
        ``(x, y, heading_idx)`` the search started from.
    """

    solvable: bool
    optimal_steps: int | None
    states: np.ndarray | None
    actions: list[int] | None
    explored_steps: int
    start: tuple[int, int, int]

    def to_trajectory(self, level: str) -> Trajectory:
        """The optimal path as the shared trajectory record (``method: "optimal"``).

        Points are cell centres; an unsolvable world gives a one-point, unsuccessful trajectory
        with ``reason: "no_path"``.
        """
        if not self.solvable or self.states is None or self.actions is None:
            x, y, _ = self.start
            points = np.array([[0.0, x + 0.5, y + 0.5]])
            return Trajectory(level, "optimal", False, points, [], reason=Reason.NO_PATH.label)
        points = np.column_stack(
            [self.states[:, 0], self.states[:, 1] + 0.5, self.states[:, 2] + 0.5]
        ).astype(float)
        return Trajectory(
            level, "optimal", True, points, list(self.actions), reason=Reason.GOAL.label
        )


def _shift_slices(dx: int, dy: int, h: int, w: int) -> tuple[tuple[slice, slice], ...]:
    """``(dst, src)`` slices so that ``dst[...] = src[...]`` moves a grid by ``(dx, dy)`` cells."""

    def axis(d: int, n: int) -> tuple[slice, slice]:
        if d > 0:
            return slice(d, n), slice(0, n - d)
        if d < 0:
            return slice(0, n + d), slice(-d, n)
        return slice(0, n), slice(0, n)

    (dy_dst, dy_src), (dx_dst, dx_src) = axis(dy, h), axis(dx, w)
    return (dy_dst, dx_dst), (dy_src, dx_src)


class _Stepper:
    """The one-step successor (or predecessor) operator on heading-bit grids of one world."""

    def __init__(self, world: World, backward: bool) -> None:
        h, w = world.walls.shape
        sign = -1 if backward else 1
        # FORWARD along heading k moves bit k by (dx, dy); the predecessor moves it back.
        self.moves = [
            (_shift_slices(sign * int(HEADING_DX[k]), sign * int(HEADING_DY[k]), h, w), _BIT[k])
            for k in range(4)
        ]
        self.open = ~world.walls
        self._tmp = np.empty((h, w), np.uint8)
        self._acc = np.empty((h, w), np.uint8)
        self._free = np.empty((h, w), bool)
        self._mask = np.empty((h, w), np.uint8)

    def free_mask(self, fov_t: np.ndarray) -> np.ndarray:
        """255 where the cell is free (open and unseen) at this step, else 0."""
        np.greater(self.open, fov_t, out=self._free)  # open and not seen, in one operation
        np.negative(self._free.view(np.uint8), out=self._mask)
        return self._mask

    def step(self, bits: np.ndarray, mask: np.ndarray, out: np.ndarray) -> np.ndarray:
        """Neighbours of ``bits`` under all four actions, restricted to ``mask``, into ``out``.

        The action set is closed under reversal in time (STAY is STAY, a left turn undoes a right
        turn), so the same rotation serves both passes; only FORWARD's direction flips.
        """
        acc, tmp = self._acc, self._tmp
        # STAY, LEFT (bit h -> h+1), RIGHT (bit h -> h-1): bits 4..6 that the shifts leave behind
        # are cleared by the final AND with 15.
        np.left_shift(bits, 1, out=acc)
        np.bitwise_or(acc, bits, out=acc)
        np.right_shift(bits, 1, out=tmp)
        np.bitwise_or(acc, tmp, out=acc)
        np.left_shift(bits, 3, out=tmp)
        np.bitwise_or(acc, tmp, out=acc)
        np.right_shift(bits, 3, out=tmp)
        np.bitwise_or(acc, tmp, out=acc)
        # FORWARD: each heading's bit moves one cell along that heading.
        for (dst, src), bit in self.moves:
            np.bitwise_and(bits[src], bit, out=tmp[src])
            np.bitwise_or(acc[dst], tmp[src], out=acc[dst])
        np.bitwise_and(acc, _ALL, out=acc)
        np.bitwise_and(acc, mask, out=out)
        return out


def _goal_box(goal: np.ndarray) -> tuple[tuple[slice, slice], np.ndarray]:
    """The bounding box of the goal area and the goal cells inside it as 15/0 bytes."""
    ys, xs = np.nonzero(goal)
    if len(ys) == 0:
        return (slice(0, 0), slice(0, 0)), np.zeros((0, 0), np.uint8)
    box = (slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1))
    return box, goal[box].astype(np.uint8) * _ALL


def plan_optimal(world: World, phase: int = 0) -> SearchResult:
    """Find the earliest arrival at the goal area under the agent's dynamics, and one such path.

    Parameters
    ----------
    world
        The compiled world; its horizon bounds the search (steps ``0 .. T-1`` after entry).
    phase
        World step at which the player enters (default 0); later steps continue periodically
        (:meth:`~stealthsim.world.world.World.time_index`). The path's rows then carry world
        steps ``phase ..``; ``arrival`` stays the number of steps after entry.

    Returns
    -------
    SearchResult
        ``solvable=False`` (not an exception) when no legal path reaches the goal area in time.
    """
    h, w = world.walls.shape
    sx, sy, sh = (int(v) for v in world.start)
    start = (sx, sy, sh)
    stepper = _Stepper(world, backward=False)
    box, goal_bits = _goal_box(world.goal)

    bits = np.zeros((h, w), np.uint8)
    phase = int(phase)
    if 0 <= sx < w and 0 <= sy < h and world.free_at(world.time_index(phase), sx, sy):
        bits[sy, sx] = _BIT[sh % 4]
    frames = [bits]
    arrived = None
    for t in range(world.horizon):
        if np.bitwise_and(bits[box], goal_bits).any():
            arrived = t
            break
        if t + 1 >= world.horizon or not bits.any():
            break
        mask = stepper.free_mask(world.fov[world.time_index(phase + t + 1)])
        bits = stepper.step(bits, mask, np.empty((h, w), np.uint8))
        frames.append(bits)

    explored = len(frames) - 1
    if arrived is None:
        return SearchResult(False, None, None, None, explored, start)
    states, actions = _backtrack(frames, world.goal)
    if phase:
        states[:, 0] += phase
    return SearchResult(True, arrived, states, actions, explored, start)


def _backtrack(frames: list[np.ndarray], goal: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """One optimal path through the stored wavefronts, goal first, returned start first."""
    last = len(frames) - 1
    h, w = goal.shape
    ys, xs = np.nonzero((frames[last] != 0) & goal)
    x, y = int(xs[0]), int(ys[0])
    heading = int(np.flatnonzero(frames[last][y, x] & _BIT)[0])
    states = [(last, x, y, heading)]
    actions: list[int] = []
    for t in range(last, 0, -1):
        prev = frames[t - 1]
        for action in _PREFERENCE:
            if action == Action.FORWARD:
                px, py, ph = x - int(HEADING_DX[heading]), y - int(HEADING_DY[heading]), heading
            elif action == Action.STAY:
                px, py, ph = x, y, heading
            elif action == Action.RIGHT:  # heading = turn_right(previous)
                px, py, ph = x, y, turn_left(heading)
            else:  # LEFT: heading = turn_left(previous)
                px, py, ph = x, y, turn_right(heading)
            if 0 <= px < w and 0 <= py < h and prev[py, px] & _BIT[ph]:
                break
        else:  # pragma: no cover - a reachable state always has a reachable predecessor
            raise AssertionError(f"wavefront broken at t={t}")
        x, y, heading = px, py, ph
        actions.append(int(action))
        states.append((t - 1, x, y, heading))
    return np.array(states[::-1], dtype=np.int64), actions[::-1]


def safe_region(world: World) -> np.ndarray:
    """Cells from which the goal area is still reachable unseen, per step (the backward pass).

    Parameters
    ----------
    world
        The compiled world.

    Returns
    -------
    numpy.ndarray
        ``bool [T, H, W]``: ``True`` at ``[t, y, x]`` when a player standing in cell ``(x, y)`` at
        step ``t``, facing some heading, can still reach the goal area by step ``T - 1`` without
        entering a wall or a seen cell. Walls and seen cells are never safe; the goal area is safe
        whenever it is unseen.
    """
    h, w = world.walls.shape
    horizon = world.horizon
    safe = np.zeros((horizon, h, w), bool)
    if horizon == 0:
        return safe
    stepper = _Stepper(world, backward=True)
    box, goal_bits = _goal_box(world.goal)
    bits = np.zeros((h, w), np.uint8)
    nxt = np.empty((h, w), np.uint8)
    for t in range(horizon - 1, -1, -1):
        mask = stepper.free_mask(world.fov[t])
        if t == horizon - 1:
            nxt.fill(0)
        else:
            stepper.step(bits, mask, nxt)
        # Standing in the (unseen) goal area at t is arrival.
        nxt[box] |= goal_bits & mask[box]
        bits, nxt = nxt, bits
        np.not_equal(bits, 0, out=safe[t])
    return safe


def entry_safety(world: World, phases: np.ndarray, max_steps: int | None = None) -> np.ndarray:
    """Whether a player entering at each of ``phases`` can reach the goal unseen (exactly).

    Parameters
    ----------
    world
        The compiled world. Steps beyond its horizon continue periodically, as the agent's do
        (:meth:`~stealthsim.world.world.World.time_index`), so late entry phases are judged on
        the same world the agent plays.
    phases
        Entry steps (``int [R]``), e.g. :func:`stealthsim.agent.replay.entry_phases`.
    max_steps
        Steps after entry within which the goal must be reached (default: the level file's
        horizon, :attr:`~stealthsim.world.world.World.horizon_requested`, as a greedy replay's
        time-out).

    Returns
    -------
    numpy.ndarray
        ``bool [R]``: ``True`` when some legal action sequence from the start, entering at that
        phase, reaches the goal area within ``max_steps`` steps without being seen.
    """
    phases = np.asarray(phases, dtype=np.int64)
    steps = world.horizon_requested if max_steps is None else int(max_steps)
    h, w = world.walls.shape
    sx, sy, sh = (int(v) for v in world.start)
    stepper = _Stepper(world, backward=False)
    box, goal_bits = _goal_box(world.goal)
    out = np.zeros(len(phases), bool)
    nxt = np.empty((h, w), np.uint8)
    for r, p in enumerate(phases):
        bits = np.zeros((h, w), np.uint8)
        if not world.fov[world.time_index(int(p)), sy, sx]:
            bits[sy, sx] = _BIT[sh % 4]
        for k in range(steps + 1):
            if np.bitwise_and(bits[box], goal_bits).any():
                out[r] = True
                break
            if k == steps or not bits.any():
                break
            mask = stepper.free_mask(world.fov[world.time_index(int(p) + k + 1)])
            stepper.step(bits, mask, nxt)
            bits, nxt = nxt, bits
    return out
