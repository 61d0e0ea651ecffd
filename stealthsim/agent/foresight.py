"""The player preset's greedy replay with foresight: what the player has seen guides its networks.

The networks choose, what the player has seen keeps them out of a guard's way, and a stalled
player plans its way on.

The shield of :mod:`stealthsim.agent.replay` ("Looking ahead") reads the real seen cells of the
next ``A`` steps (4, the anticipation's), so a capture the agent can avoid only by stepping aside
five or more steps before it is out of its reach; and after :data:`~stealthsim.agent.replay.
STALL_STEPS` steps without coming closer it takes the step along its route, blind to guards. A
player on screen does better with no more knowledge than the screen gives: having watched a guard
walk or a camera sweep, it expects them to go on, and it does not step into a corridor the guard
it has just seen is walking down. The replay with foresight adds exactly that, with the
first-time player's own senses and prediction (:mod:`stealthsim.agent.firsttime`: its view, its
memory of every enemy it has seen (of a guard out of view, for 48 steps: :data:`FORESIGHT`), and
the ``velocity`` prediction of where they will look over its planning horizon, 32 steps),
nothing else of the world:

* every step the player observes, remembers and predicts as the first-time player does;
* each action is judged twice: whether it leaves a way out of the real seen cells for the
  look-ahead's ``A`` steps (as before), and for how many of the next ``horizon`` steps some plan
  after it stays out of the *predicted* danger (the first-time player's search,
  :func:`~stealthsim.agent.firsttime.plan`, from the state after the action; reaching the goal
  counts as the whole horizon);
* the networks' greedy action is taken when it passes both; otherwise, in the order the
  look-ahead already tries them (the greedy action, then the others by the networks' values),
  the first action that passes both, else the one that leaves a real way out and stays safe
  longest in the prediction (ties to the earlier in that order), else the greedy action (caught
  either way);
* when it has not come closer to the goal for ``stall`` steps, the first-time player's planned
  action comes first in that order, in place of the route's step: a player who has waited goes
  on when and where what it has seen says it can.

Chosen on the two validation sets only (docs/agent.md, "Foresight"): the shipped first-time
model's replay went from 75.0 / 88.3 % (exact-safe / fair phases) to 85.5 / 97.4 % on the first
and from 82.1 / 85.1 % to 90.2 / 95.2 % on the second, with the networks choosing about 94 % of
the steps. Revised on hand-written tuning levels (``levels/tuning``) and the same sets
(docs/agent.md, "Foresight revised"): a guard out of view is remembered for 48 steps
(:data:`FORESIGHT`), and the first-time player's memory of a camera seen after a gap is right.
Deterministic: the first-time player has no randomness, and neither has the greedy replay.
"""

from __future__ import annotations

import numpy as np

from stealthsim.agent.dynamics import step
from stealthsim.agent.firsttime import (
    PREDICTORS,
    Belief,
    FirstTimeConfig,
    Views,
    goal_walk,
    observe,
    plan,
    remember,
)
from stealthsim.agent.qcon import forward_all, greedy
from stealthsim.agent.replay import (
    ReplayBuffers,
    ReplayState,
    _far,
    _way_out,
    replay_buffers,
)
from stealthsim.agent.sensors import NEVER_SEEN, encode_state
from stealthsim.constants import COLLISION
from stealthsim.kernels import ready
from stealthsim.world.world import World

#: How the replay's player sees, remembers and predicts: the first-time player's defaults, but
#: a guard out of view is remembered for 48 steps, not 24 (chosen on the tuning and validation
#: sets, docs/agent.md "Foresight revised"): the replay follows its networks' route, which
#: passes where a guard went longer after it was seen than the first-time player's own plans do.
FORESIGHT = FirstTimeConfig(memory=48)


def survival(world, t, dist, danger, x, y, h, action, horizon) -> int:
    """Steps of the next ``horizon`` a plan stays out of ``danger`` after ``action`` at a state.

    The action is taken at world step ``t`` in cell (x, y) facing ``h``. ``danger`` is a
    prediction (``bool [horizon + 1, H, W]``, row ``k`` = ``k`` steps from now), or ``None``
    when nothing is expected seen at all. -1 when the action walks into a wall or
    off the map; 0 when the cell after it is predicted seen; ``horizon`` when some plan stays
    safe that long or reaches the goal. The action moves the player by the dynamics' own
    :func:`~stealthsim.agent.dynamics.step` (its outcome beyond a collision is the real world's,
    which the look-ahead judges, not this).
    """
    walls, goal = world.walls, world.goal
    x, y, h, oc = step(walls, goal, world.fov, world.horizon, world.period, t, x, y, h, action)
    if oc == COLLISION:
        return -1
    if danger is None or goal[y, x]:
        return horizon
    if danger[1, y, x]:
        return 0
    _, steps, arrived = plan(walls, goal, dist, danger, x, y, h, 1)
    return horizon if arrived else 1 + int(steps)


def choose(world, state, t, x, y, h, q, a, stack, danger, dist, stalled, horizon) -> int:
    """The action the replay with foresight takes at (t, x, y, h); ``a`` is the greedy one.

    The order and the two tests of the module's docstring: ``stack`` is the look-ahead's scratch
    space (:class:`~stealthsim.agent.replay.ReplayBuffers`), ``danger`` the player's prediction
    (:func:`survival`; ``None``: nothing expected seen), ``dist`` the walking distance to the
    goal over the walls, ``horizon`` the prediction's steps.
    """
    walls, goal = world.walls, world.goal
    order = []
    if stalled:
        ahead = np.zeros((horizon + 1,) + walls.shape, bool) if danger is None else danger
        order.append(int(plan(walls, goal, dist, ahead, x, y, h, 0)[0]))
    order.append(a)
    order.extend(b for b in np.argsort(-q, kind="stable").tolist() if b != a)
    best, best_score = a, (False, -2)
    for b in order:
        out = _way_out(
            walls, goal, world.fov, world.horizon, world.period, t, x, y, h, b,
            state.lookahead, stack,
        )  # fmt: skip
        score = (bool(out), survival(world, t, dist, danger, x, y, h, b, horizon))
        if out and score[1] >= horizon:
            return b
        if score > best_score:
            best, best_score = b, score
    return best if best_score[0] else a


def run_foresight(
    state: ReplayState, world: World, config: FirstTimeConfig = FORESIGHT
) -> ReplayBuffers:
    """The greedy runs of ``state`` on ``world`` with foresight, into fresh buffers.

    The runs, their ends and the buffers are :func:`~stealthsim.agent.replay.run_greedy`'s; the
    choice of each step is :func:`choose`'s (``state.lookahead`` must be > 0). ``state.stall``
    counts the steps without coming closer (by ``state.sensors.dist``) before the plan comes first.
    """
    ready("replay")  # a forked process compiling its kernels (replay.replay_kernels): wait
    buffers = replay_buffers(state)
    cells, actions, length, outcome = buffers[:4]
    idx, hid, q, mem, stack = buffers.idx, buffers.hid, buffers.q, buffers.mem, buffers.stack
    sensors, start = state.sensors, state.start
    w_in, b_hid, w_out, b_out = state.w_in, state.b_hid, state.w_out, state.b_out
    walls, goal, fov, horizon, period = (
        world.walls,
        world.goal,
        world.fov,
        world.horizon,
        world.period,
    )
    dist = goal_walk(walls, goal).astype(np.int64)
    views = Views(walls, config.view_radius)
    predict = PREDICTORS[config.predict]  # the first-time player's own choice (play's)
    for r, phase in enumerate(state.phases.tolist()):
        mem[:, :3] = 0.0
        mem[:, 3] = NEVER_SEEN  # every run enters with an empty memory
        belief = Belief()
        x, y, h, t = int(start[0]), int(start[1]), int(start[2]), int(phase)
        cells[r, 0] = x, y, h
        best, since = _far(sensors.dist, x, y), 0
        for k in range(state.max_steps):
            n = encode_state(sensors, t, x, y, h, mem, idx)
            forward_all(w_in, b_hid, w_out, b_out, idx, n, hid, q)
            obs = observe(world, views, t, x, y)
            remember(belief, obs, views, config)
            danger = None  # nothing seen yet, nothing seen now: nothing to expect
            if belief.enemies or obs.seen.any():
                danger = predict(belief, obs, views, config)
            stalled = state.stall > 0 and since >= state.stall
            a = choose(
                world, state, t, x, y, h, q, int(greedy(q)), stack, danger, dist, stalled,
                config.horizon,
            )  # fmt: skip
            x, y, h, oc = step(walls, goal, fov, horizon, period, t, x, y, h, a)
            t += 1
            d = _far(sensors.dist, x, y)
            best, since = (d, 0) if d < best else (best, since + 1)
            actions[r, k] = a
            cells[r, k + 1] = x, y, h
            length[r] = k + 1
            if oc != 0:
                outcome[r] = oc
                break
    return buffers
