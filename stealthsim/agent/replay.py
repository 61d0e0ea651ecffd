"""Greedy replay of a trained QCON model (eq. 3): the simulated player's trajectories.

A greedy policy is deterministic, so runs differ only by the world time at which the player enters
the level: run ``i`` of ``N`` enters at step ``floor(i * P / N)`` where ``P`` is the enemies' cycle
(:attr:`World.period <stealthsim.world.world.World.period>`: the common period of all enemies
when the compiler found one, else the compiled horizon). Run 0 enters at step 0. A run ends

* at the goal (``reason="goal"``, success);
* at the first collision or sighting (``"collision"`` / ``"caught"``): no failure spots here, the
  trajectory ends on that step (for a collision the last point repeats the cell at the next step);
* after ``max_steps`` steps (``"timeout"``; default: the level file's horizon,
  ``World.horizon_requested``).

**Looking ahead** (:func:`replay_lookahead`; the paper is silent, this is ours). A replayed
player of a model with anticipation ``A`` (the player preset: 4) does not take the greedy
action when, whatever it does for the ``A`` steps after it, it is seen or walks into a wall,
and another action leaves it a way out: it takes the best of those by its networks' values
instead (a shield, Alshiekh et al. 2018). It reads what its anticipation sensors show, the
cells seen in the next ``A`` steps, for the cells it could reach; it is a player stepping out
of a cone or a guard's way that it sees coming. When no action has a way out, it acts greedily.
And when it has not come closer to the goal for :data:`STALL_STEPS` steps (by the walking
distance of its route sense), it first tries the step along its route (forward, or the turn
towards a closer neighbour) and takes it if that leaves a way out: a player who has waited long
and sees the way ahead clear goes on (the player preset "does not stall"). The paper preset (no
anticipation) replays exactly as before. Training, its level sampler and everything practice
decides judge the networks alone (``lookahead=0``), so no training changes.
"""

from __future__ import annotations

from collections import namedtuple
from collections.abc import Sequence
from typing import Any

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.agent.dynamics import step
from stealthsim.agent.qcon import QconModel, forward_all, greedy
from stealthsim.agent.sensors import NEVER_SEEN, encode_state, level_sensors
from stealthsim.constants import (
    GOAL,
    GUARD,
    HEADING_DX,
    HEADING_DY,
    NO_OUTCOME,
    OK,
    REASON_NAMES,
    REASON_OF_OUTCOME,
    Action,
    Reason,
)
from stealthsim.errors import StealthsimError
from stealthsim.kernels import ready
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: What one greedy replay reads: :func:`replay_greedy`'s one argument.
ReplayState = namedtuple(
    "ReplayState",
    [
        "sensors",  # what encode_state reads of the level (sensors.level_sensors)
        "fov",  # the real seen cells [T, H, W] (the dynamics')
        "start",  # int64 (x, y, heading)
        "w_in",  # the network (QconModel.packed)
        "b_hid",
        "w_out",
        "b_out",
        "phases",  # int64 [R]: the entry phases
        "max_steps",
        "lookahead",  # steps a chosen action must leave a way out for (0: plain greedy)
        "stall",  # steps without getting closer before it tries its route's step (0: never)
    ],
)

_FORWARD, _RIGHT, _LEFT = int(Action.FORWARD), int(Action.RIGHT), int(Action.LEFT)

#: The longest look ahead (:func:`replay_lookahead`): its search tries up to 4**steps sequences.
LOOKAHEAD_MAX = 8


def replay_lookahead(config: Any) -> int:
    """Steps the greedy replay of a model with ``config`` looks ahead: its anticipation, at most 8.

    The player preset: 4; the paper preset: 0 (plain greedy, the paper's replay).
    """
    return min(int(config.anticipate), LOOKAHEAD_MAX)


#: Steps without coming closer to the goal after which a replay that looks ahead tries the step
#: along its route (chosen on the validation sets, first-time and practised models: 8 to 96
#: measured; docs/agent.md).
STALL_STEPS = 64


def replay_stall(config: Any) -> int:
    """:data:`STALL_STEPS` for a replay that looks ahead (:func:`replay_lookahead`), else 0."""
    return STALL_STEPS if replay_lookahead(config) > 0 else 0


def replay_foresight(config: Any) -> bool:
    """Whether a first-time replay of a model with ``config`` has foresight (the player preset's).

    Every replay that looks ahead (:func:`replay_lookahead`) does
    (:mod:`~stealthsim.agent.foresight`) on a level the model was not trained on; the paper
    preset's never does. See :func:`foresight_for`.
    """
    return replay_lookahead(config) > 0


def foresight_for(model: QconModel, world: World, trained_here: bool | None = None) -> bool:
    """Whether ``model``'s replay on ``world`` has foresight: a first time on this level.

    Foresight is a first-time player's caution: it fears what it has seen as the first-time
    player would, for want of knowing the level. A model trained on this level (``train LEVEL``,
    practice, ``compare --train``) has practised it and knows better, so its replay is the
    look-ahead's alone, as practice judged it (a practised model that times a guard's turn is
    not to be held back by a first-time player's dead reckoning); but where practice kept the
    first-time model (``info["kept"]``, :func:`~stealthsim.agent.practice.keep_better`), that
    model replays as its first-time answer did, with foresight. ``trained_here`` as the
    verdict tells it (by content, the training summary's level digests); ``None``: by the model
    file's training level names.
    """
    if not replay_foresight(model.config):
        return False
    if model.info.get("kept") == "first-time":  # practice kept the first-time weights
        return True
    if trained_here is None:
        trained_here = world.name in (model.info.get("levels") or ())
    return not trained_here


#: What :func:`replay_greedy` writes: the runs (``cells``, ``actions``, ``length``, ``outcome``)
#: and its scratch space, allocated by :func:`replay_buffers`. Allocating here, not in the
#: kernel, spares a fresh install compiling numba's ``np.zeros``/``np.full`` for each array.
ReplayBuffers = namedtuple(
    "ReplayBuffers",
    [
        "cells",  # int64 [R, max_steps + 1, 3]: visited (x, y, heading)
        "actions",  # int64 [R, max_steps]
        "length",  # int64 [R]: steps taken
        "outcome",  # int64 [R]: the final outcome (NO_OUTCOME: a timeout)
        "idx",  # int32 [inputs]: the active inputs of a state
        "hid",  # float32 [4 * Hp]: the hidden activations
        "q",  # float32 [4]
        "mem",  # float64 [max(1, E) + 1, 4]: the sighting memory (sensors.new_memory)
        "stack",  # int64 [lookahead + 1, 4]: the look-ahead's search (x, y, heading, action)
    ],
)


def replay_buffers(state: ReplayState) -> ReplayBuffers:
    """The zeroed arrays :func:`replay_greedy` fills for ``state``."""
    runs, steps = state.phases.shape[0], int(state.max_steps)
    return ReplayBuffers(
        np.zeros((runs, steps + 1, 3), np.int64),
        np.zeros((runs, steps), np.int64),
        np.zeros(runs, np.int64),
        np.full(runs, NO_OUTCOME, np.int64),
        np.empty(state.w_in.shape[0], np.int32),
        np.empty(state.b_hid.shape[0], np.float32),
        np.empty(4, np.float32),
        np.zeros((max(1, state.sensors.enemies.shape[1]) + 1, 4)),
        np.zeros((int(state.lookahead) + 1, 4), np.int64),
    )


def level_state(
    world: Any,
    sensors: Any,
    weights: Sequence[np.ndarray],
    phases: np.ndarray,
    max_steps: int,
    start: Sequence[int] | None = None,
    lookahead: int = 0,
    stall: int = 0,
) -> ReplayState:
    """The :data:`ReplayState` of greedy runs on ``world`` at entry ``phases``.

    ``weights`` are the packed ``w_in, b_hid, w_out, b_out``; ``start`` is (x, y, heading),
    default the level's; ``lookahead`` the steps a chosen action must leave a way out for
    (:func:`replay_lookahead` of the model's configuration for a player's replay; 0: plain greedy);
    ``stall`` the steps without coming closer after which it tries its route's step
    (:func:`replay_stall`; 0: never; only with a look-ahead, whose way out that step needs).
    """
    if not 0 <= lookahead <= LOOKAHEAD_MAX:
        raise StealthsimError(
            f"look-ahead must be within 0..{LOOKAHEAD_MAX} steps, got {lookahead}"
        )
    if stall < 0 or (stall > 0 and lookahead == 0):
        raise StealthsimError(f"stall steps must be >= 0, and need a look-ahead; got {stall}")
    return ReplayState(
        sensors,
        world.fov,
        np.asarray(world.start if start is None else start, dtype=np.int64)[:3],
        *weights[:4],
        np.asarray(phases, dtype=np.int64),
        int(max_steps),
        int(lookahead),
        int(stall),
    )


def run_greedy(state: ReplayState) -> ReplayBuffers:
    """Greedy runs of ``state`` (:func:`replay_greedy` into fresh :func:`replay_buffers`).

    When a forked process is compiling the replay (:func:`stealthsim.kernels.compiled_ahead`,
    group ``"replay"``, :func:`warm_up`), this waits for it first and then loads the kernel from
    numba's cache.
    """
    ready("replay")
    buffers = replay_buffers(state)
    replay_greedy(state, buffers)
    return buffers


def replay_kernels(foresight: bool) -> list[Any]:
    """The kernels a replay calls from Python first, with or without ``foresight``.

    For :func:`~stealthsim.kernels.compiled_ahead`: :func:`replay_greedy`, or with foresight the
    network's and the look-ahead's (the first-time player's search it shares with that player).
    """
    if not foresight:
        return [replay_greedy]
    return [encode_state, forward_all, _way_out]


def run_replay(state: ReplayState, world: World, foresight: bool = False) -> ReplayBuffers:
    """The runs of ``state`` on ``world``: :func:`run_greedy`, or with foresight.

    With ``foresight``, :func:`~stealthsim.agent.foresight.run_foresight` (which needs
    ``state.lookahead > 0``).
    """
    if not foresight:
        return run_greedy(state)
    from stealthsim.agent.foresight import run_foresight  # it imports this module

    return run_foresight(state, world)


@nb.njit(cache=True, error_model="numpy")
def replay_greedy(state, buffers):
    """Greedy runs from ``state.start`` at each of ``state.phases`` (a :data:`ReplayState`).

    Writes into ``buffers`` (:func:`replay_buffers`): ``cells`` the visited (x, y, heading),
    ``actions`` the actions taken, ``length`` the steps taken and ``outcome`` the final outcome
    (:data:`~stealthsim.constants.GOAL`, ``COLLISION``, ``CAUGHT`` or
    :data:`~stealthsim.constants.NO_OUTCOME` for a timeout).
    """
    sensors, fov, start = state.sensors, state.fov, state.start
    w_in, b_hid, w_out, b_out = state.w_in, state.b_hid, state.w_out, state.b_out
    phases, max_steps, ahead, stall = state.phases, state.max_steps, state.lookahead, state.stall
    walls, goal, horizon, period = sensors.walls, sensors.goal, sensors.horizon, sensors.period
    dist = sensors.dist
    cells, actions, length, outcome = (
        buffers.cells,
        buffers.actions,
        buffers.length,
        buffers.outcome,
    )
    idx, hid, q, mem, stack = buffers.idx, buffers.hid, buffers.q, buffers.mem, buffers.stack
    runs = phases.shape[0]
    for r in range(runs):
        mem[:, :3] = 0.0
        mem[:, 3] = NEVER_SEEN  # every run enters with an empty memory
        x, y, h, t = start[0], start[1], start[2], phases[r]
        cells[r, 0, 0], cells[r, 0, 1], cells[r, 0, 2] = x, y, h
        best, since = _far(dist, x, y), 0  # the closest it came, and steps since
        for k in range(max_steps):
            n = encode_state(sensors, t, x, y, h, mem, idx)
            forward_all(w_in, b_hid, w_out, b_out, idx, n, hid, q)
            a = greedy(q)
            if ahead > 0:
                stalled = stall > 0 and since >= stall
                a = _shielded(
                    walls, goal, fov, horizon, period, dist, t, x, y, h, q, a, ahead, stack, stalled
                )
            x, y, h, oc = step(walls, goal, fov, horizon, period, t, x, y, h, a)
            t += 1
            if stall > 0:  # only a replay that can stall keeps count
                d = _far(dist, x, y)
                if d < best:
                    best, since = d, 0
                else:
                    since += 1
            actions[r, k] = a
            cells[r, k + 1, 0], cells[r, k + 1, 1], cells[r, k + 1, 2] = x, y, h
            length[r] = k + 1
            if oc != 0:
                outcome[r] = oc
                break


@nb.njit(cache=True)
def _far(dist, x, y):
    """The walking distance of cell (x, y) to the goal; off the map or unreachable: very far."""
    if x < 0 or y < 0 or y >= dist.shape[0] or x >= dist.shape[1] or dist[y, x] < 0:
        return 1 << 30
    return dist[y, x]


@nb.njit(cache=True)
def _route_step(dist, x, y, h):
    """The step along the route from (x, y, h); -1 when no neighbour is closer to the goal.

    Forward when the cell ahead is closer, else the turn towards a closer neighbour (right, left,
    then round by the right).
    """
    here = _far(dist, x, y)
    for j in range(4):  # ahead, right, left, behind
        hh = (h, (h + 3) % 4, (h + 1) % 4, (h + 2) % 4)[j]
        if _far(dist, x + HEADING_DX[hh], y + HEADING_DY[hh]) < here:
            return (_FORWARD, _RIGHT, _LEFT, _RIGHT)[j]
    return -1


@nb.njit(cache=True)
def _way_out(walls, goal, fov, horizon, period, t, x, y, h, b, steps, stack):
    """Whether action ``b`` at (t, x, y, h) leaves a way out of the seen cells and the walls.

    Some ``steps`` actions after it neither collide nor are seen (or it, or one of them, reaches
    the goal).

    A depth-first search over the action sequences in ``stack`` (``steps + 1`` rows of x, y,
    heading and the next action to try; row 0 is this step, where only ``b`` is tried), with no
    allocation.
    """
    stack[0, 0], stack[0, 1], stack[0, 2], stack[0, 3] = x, y, h, b
    d = 0
    while d >= 0:
        c = stack[d, 3]
        if c == 4 or (d == 0 and c != b):  # every action from this depth tried
            d -= 1
            continue
        stack[d, 3] = c + 1
        nx, ny, nh, oc = step(
            walls, goal, fov, horizon, period, t + d, stack[d, 0], stack[d, 1], stack[d, 2], c
        )
        if oc == GOAL or (oc == OK and d == steps):
            return True
        if oc == OK:
            d += 1
            stack[d, 0], stack[d, 1], stack[d, 2], stack[d, 3] = nx, ny, nh, 0
    return False


@nb.njit(cache=True)
def _shielded(walls, goal, fov, horizon, period, dist, t, x, y, h, q, a, steps, stack, stalled):
    """The action a replay that looks ahead takes at (t, x, y, h), greedy choice ``a``.

    When ``stalled``, the step along the route (:func:`_route_step`) comes first, if it leaves a
    way out (:func:`_way_out`, ``steps`` actions after it). Then ``a`` if it leaves one, else the
    best action by ``q`` that does (ties to the lower action, as in ``greedy``), else ``a``.
    """
    route = _route_step(dist, x, y, h) if stalled else -1
    best, best_q = a, -np.inf
    for k in range(5):  # the route's step, the greedy action, then the others in order
        if k == 0:
            if route < 0:
                continue
            b = route
        elif k == 1:
            b = a
        else:
            b = k - 2 if k - 2 < a else k - 1
            if not q[b] > best_q:
                continue
        if _way_out(walls, goal, fov, horizon, period, t, x, y, h, b, steps, stack):
            if k <= 1:
                return b
            best, best_q = b, q[b]
    return best


def warm_up(model: QconModel, world: World) -> None:
    """Compile (or load) :func:`replay_greedy` for ``model`` on ``world``: one one-step run.

    The argument types are those of every replay of this model on this world, whatever the
    number of runs and steps, so a later :func:`simulate` of it compiles nothing.
    """
    simulate(model, world, runs=1, max_steps=1)


def warm_up_steps(model: QconModel, world: World) -> None:
    """Compile (or load) the kernels :func:`replay_greedy` calls last, with its types.

    :func:`~stealthsim.agent.qcon.forward_all`, :func:`~stealthsim.agent.qcon.greedy` and the
    dynamics' :func:`~stealthsim.agent.dynamics.step`, called once on zeros: while a forked
    process compiles the replay (:func:`warm_up`), this process compiles these (the first-time
    player needs ``step`` anyway), and the child, which reaches them after the sensors, loads
    them from the cache.
    """
    w_in, b_hid, w_out, b_out = model.packed()[:4]
    idx = np.zeros(w_in.shape[0], np.int32)
    hid, q = np.zeros(b_hid.shape[0], np.float32), np.zeros(4, np.float32)
    forward_all(w_in, b_hid, w_out, b_out, idx, 0, hid, q)
    x, y, h = (int(v) for v in world.start[:3])
    step(world.walls, world.goal, world.fov, world.horizon, world.period, 0, x, y, h, greedy(q))


#: The most steps a replay may take before it times out (``simulate --max-steps``): every step
#: of every run is kept (24 bytes a run), so a larger bound could not be allocated.
MAX_STEPS = 1_000_000


def entry_phases(world: World, runs: int) -> np.ndarray:
    """World steps at which the ``runs`` replays enter: spread evenly over the enemies' cycle."""
    return (np.arange(runs, dtype=np.int64) * world.period) // runs


def simulate(
    model: QconModel,
    world: World,
    runs: int = 1,
    max_steps: int | None = None,
    lookahead: int | None = None,
    stall: int | None = None,
    foresight: bool | None = None,
) -> list[Trajectory]:
    """Replay ``model`` greedily on ``world``; one :class:`Trajectory` per entry phase.

    Parameters
    ----------
    model
        A trained model.
    world
        The level (need not be one it trained on).
    runs
        Number of runs; run ``i`` enters at step ``floor(i * period / runs)``.
    max_steps
        Steps before a run times out; default the level file's horizon
        (``World.horizon_requested``; the compiled world may be longer, a whole enemy period).
    lookahead
        Steps a chosen action must leave a way out for (see the module's "Looking ahead");
        default :func:`replay_lookahead` of the model's configuration, 0 plain greedy.
    stall
        Steps without coming closer after which it tries its route's step (with foresight, its
        plan); default :func:`replay_stall` of the configuration when ``lookahead`` is its
        default, else 0.
    foresight
        Heed the first-time player's prediction of what it has seen (:mod:`~stealthsim.agent.
        foresight`); default :func:`foresight_for` the model and world (on for a player-preset
        model not trained on this level) when ``lookahead`` is its default, else off. Needs a
        look-ahead.
    """
    if runs < 1:
        raise StealthsimError(f"runs must be >= 1, got {runs}")
    steps = world.horizon_requested if max_steps is None else int(max_steps)
    if not 1 <= steps <= MAX_STEPS:
        raise StealthsimError(f"max steps must be within 1..{MAX_STEPS}, got {steps}")
    cfg = model.config
    phases = entry_phases(world, runs)
    ahead = replay_lookahead(cfg) if lookahead is None else int(lookahead)
    if stall is None:
        stall = replay_stall(cfg) if lookahead is None else 0
    if foresight is None:
        foresight = foresight_for(model, world) if lookahead is None else False
    if foresight and ahead == 0:
        raise StealthsimError("foresight needs a look-ahead of at least 1 step")
    state = level_state(
        world,
        level_sensors(world, cfg),
        model.packed(),
        phases,
        steps,
        lookahead=ahead,
        stall=int(stall),
    )
    cells, actions, length, outcome = run_replay(state, world, bool(foresight))[:4]
    out = []
    for r in range(runs):
        n = int(length[r])
        t = phases[r] + np.arange(n + 1)
        pts = np.column_stack([t, cells[r, : n + 1, 0] + 0.5, cells[r, : n + 1, 1] + 0.5])
        reason = REASON_NAMES[REASON_OF_OUTCOME.get(int(outcome[r]), Reason.TIMEOUT)]
        out.append(
            Trajectory(
                level=world.name,
                method="qcon",
                success=reason == Reason.GOAL.label,
                points=pts.astype(float),
                actions=[int(a) for a in actions[r, :n]],
                reason=reason,
                extra={
                    "run": r,
                    "phase": int(phases[r]),
                    "headings": [int(h) for h in cells[r, : n + 1, 2]],
                },
            )
        )
    return out


def waits_for_guards(world: World, trajectory: Trajectory, min_wait: int = 3) -> list[dict]:
    """Where the player let a guard go by.

    The player stood in one cell for at least ``min_wait`` steps while a guard passed it (the
    guard's position along the line from the player crossed it, or came within the guard's view
    range), and then moved on.

    Returns
    -------
    list of dict
        One per wait: ``t_from``, ``t_to`` (world steps), ``x``, ``y`` (cell centre), ``guard``
        (enemy index), ``closest`` (closest guard distance during the wait), ``off_line``
        (whether the cell lies off the guard's own track, i.e. in an alcove or aside).
    """
    pts = np.asarray(trajectory.points)
    if len(pts) < min_wait + 1:
        return []
    guards = [g for g in range(world.n_enemies) if world.enemy_kind[g] == GUARD]
    track = {g: world.enemies[:, g, :2] for g in guards}
    events = []
    k = 0
    while k < len(pts) - 1:
        j = k
        while j + 1 < len(pts) and np.all(pts[j + 1, 1:] == pts[k, 1:]):
            j += 1
        if j - k >= min_wait and j < len(pts) - 1:  # a wait, followed by a move
            x, y = pts[k, 1], pts[k, 2]
            ts = world.time_index(pts[k : j + 1, 0].astype(np.int64))
            for g in guards:
                pos = world.enemies[ts, g, :2]
                dist = np.hypot(pos[:, 0] - x, pos[:, 1] - y)
                side = np.sign(pos[:, 0] - x) + 1j * np.sign(pos[:, 1] - y)
                crossed = len(set(np.round(side.real))) > 1 or len(set(np.round(side.imag))) > 1
                near = dist.min() <= float(world.enemy_range[g]) + 1.0
                if crossed or near:
                    on_line = np.hypot(track[g][:, 0] - x, track[g][:, 1] - y).min() < 1.0
                    events.append(
                        {
                            "t_from": int(pts[k, 0]),
                            "t_to": int(pts[j, 0]),
                            "x": float(x),
                            "y": float(y),
                            "guard": int(g),
                            "closest": round(float(dist.min()), 3),
                            "off_line": bool(not on_line),
                        }
                    )
                    break
        k = j + 1
    return events
