"""The QCON training kernel: one epoch of Q-learning, Boltzmann exploration and failure spots.

One numba kernel, :func:`run_epoch`, steps ``N`` agents in lock-step through one epoch each. With
``N = 1`` it is the paper's faithful single-agent online learner; with many agents (across levels,
start phases and random streams) it is the vectorised mode: every agent chooses and steps with the
same weights, then every agent's update is applied (one batched forward/backward per step).

Per agent and step (the maths of :mod:`stealthsim.agent.qcon`):

1. choose ``a`` by Boltzmann selection (eq. 2) over ``Q(s, .)`` at temperature ``T`` (greedy when
   ``T == 0``); the Q values are those computed for ``s`` at the previous step;
2. recompute network ``a`` at ``s`` with the current weights (activations for back-propagation);
3. apply :func:`~stealthsim.agent.dynamics.step`, get the reward of Fig. 5;
4. the next state: the new cell on success; the *failure spot* (the cell and heading before the
   action) after a collision or a sighting, or the start cell after ``max_failures`` failures in a
   row; the world clock advances in every case;
5. ``Q(s', .)`` with the current weights: the bootstrap ``r + gamma * max Q(s', .)`` (none on
   terminal steps: goal, collision, sighting) and the values for the next choice;
6. the update of network ``a`` (after all agents of the step have done 1-5).

An epoch plays every training level once: each agent runs from its level's start, entering at its
start phase, until it reaches the goal or its time samples run out.

The kernel's parts (the epoch, lesson replay, the random streams) are jitted together here, with
:class:`PackedWorlds`, the levels in the arrays they read; :mod:`stealthsim.agent.train` is the
Python driver around them (the epochs, the temperature schedule, checkpoints, ``training.csv``).
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.agent.config import TrainConfig
from stealthsim.agent.dynamics import potential
from stealthsim.agent.lockstep import advance
from stealthsim.agent.qcon import apply_update, forward_all, forward_one, td_delta
from stealthsim.agent.sensors import (
    NEVER_SEEN,
    encode_state,
    level_distances,
    sensed_world,
    soon_seen,
)
from stealthsim.agent.sensors.encode import LevelSensors
from stealthsim.constants import CAUGHT, GOAL, OK, EpochStat
from stealthsim.errors import StealthsimError
from stealthsim.world.world import World


# -- the levels, packed for the kernels ---------------------------------------------------------
@dataclass(eq=False)
class PackedWorlds:
    """Several Worlds in common-shape arrays; cells beyond a level's own extent are walls."""

    walls: np.ndarray  # bool [L, Hm, Wm]
    goal: np.ndarray  # bool [L, Hm, Wm]
    fov: np.ndarray  # bool [L, Tm, Hm, Wm]
    sense_walls: np.ndarray  # bool [L, Hm, Wm]: what the wall sensors show (sensed_world)
    sense_fov: np.ndarray  # bool [L, Tm, Hm, Wm]: what the enemy sensors show (or fov itself)
    soon: np.ndarray  # bool [L, Tm, Hm, Wm]: sensed as seen within the anticipation steps
    horizon: np.ndarray  # int64 [L]
    period: np.ndarray  # int64 [L]
    start: np.ndarray  # int64 [L, 3]
    goal_xy: np.ndarray  # float64 [L, 2]
    goal_cell: np.ndarray  # int64 [L, 2]
    dist: np.ndarray  # int32 [L, Hm, Wm]: walking distance to the goal area, -1 unreachable
    phi: np.ndarray  # float64 [L, Hm, Wm]: shaping potential (zeros with the paper's reward)
    enemies: np.ndarray  # float64 [L, Tm, Em, 3]: enemy poses (x, y, heading degrees)
    n_enemies: np.ndarray  # int64 [L]
    enemy_fov: np.ndarray  # float64 [L, Em]: cone angles (degrees)
    enemy_range: np.ndarray  # float64 [L, Em]: view ranges (cells)
    names: list[str]

    @classmethod
    def from_worlds(cls, worlds: list[World], config: TrainConfig | None = None) -> PackedWorlds:
        """Pack ``worlds``; ``config`` gives the shaping potential (its reward, gamma, cost)."""
        if not worlds:
            raise StealthsimError("training needs at least one level")
        n = len(worlds)
        hm = max(w.height for w in worlds)
        wm = max(w.width for w in worlds)
        tm = max(w.horizon for w in worlds)
        em = max(1, max(w.n_enemies for w in worlds))
        walls = np.ones((n, hm, wm), dtype=np.bool_)
        goal = np.zeros((n, hm, wm), dtype=np.bool_)
        fov = np.zeros((n, tm, hm, wm), dtype=np.bool_)
        dist = np.full((n, hm, wm), -1, dtype=np.int32)
        phi = np.zeros((n, hm, wm), dtype=np.float64)
        enemies = np.zeros((n, tm, em, 3), dtype=np.float64)
        enemy_fov = np.zeros((n, em), dtype=np.float64)
        enemy_range = np.zeros((n, em), dtype=np.float64)
        shaped = config is not None and config.reward == "shaped"
        ahead = config.anticipate if config is not None else 0
        static = config is not None and config.static_as_walls
        soon = np.zeros_like(fov) if ahead > 0 else fov
        sense_walls = walls.copy() if static else walls
        sense_fov = np.zeros_like(fov) if static else fov
        for i, w in enumerate(worlds):
            walls[i, : w.height, : w.width] = w.walls
            goal[i, : w.height, : w.width] = w.goal
            fov[i, : w.horizon, : w.height, : w.width] = w.fov
            s_walls, s_fov = sensed_world(w.walls, w.fov, static)
            if static:
                sense_walls[i, : w.height, : w.width] = s_walls
                sense_fov[i, : w.horizon, : w.height, : w.width] = s_fov
            if ahead > 0:
                soon[i, : w.horizon, : w.height, : w.width] = soon_seen(s_fov, w.period, ahead)
            dist[i, : w.height, : w.width] = level_distances(w)
            if shaped:
                phi[i] = potential(dist[i], config.step_cost, config.gamma)
            enemies[i, : w.horizon, : w.n_enemies] = w.enemies
            enemy_fov[i, : w.n_enemies] = w.enemy_fov
            enemy_range[i, : w.n_enemies] = w.enemy_range
        goal_xy = np.array([np.asarray(w.goal_xy, dtype=np.float64) for w in worlds])
        return cls(
            walls=walls,
            goal=goal,
            fov=fov,
            sense_walls=sense_walls,
            sense_fov=sense_fov,
            soon=soon,
            horizon=np.array([w.horizon for w in worlds], dtype=np.int64),
            period=np.array([w.period for w in worlds], dtype=np.int64),
            start=np.array([np.asarray(w.start, dtype=np.int64)[:3] for w in worlds]),
            goal_xy=goal_xy,
            goal_cell=np.floor(goal_xy).astype(np.int64),
            dist=dist,
            phi=phi,
            enemies=enemies,
            n_enemies=np.array([w.n_enemies for w in worlds], dtype=np.int64),
            enemy_fov=enemy_fov,
            enemy_range=enemy_range,
            names=[w.name for w in worlds],
        )

    def kernel_args(self) -> PackedLevels:
        """The level arrays as the kernels read them (:data:`PackedLevels`)."""
        return PackedLevels(
            self.walls,
            self.goal,
            self.fov,
            self.sense_walls,
            self.sense_fov,
            self.soon,
            self.horizon,
            self.period,
            self.start,
            self.goal_xy,
            self.goal_cell,
            self.dist,
            self.phi,
            self.enemies,
            self.n_enemies,
            self.enemy_fov,
            self.enemy_range,
        )


# -- random numbers inside the kernel ----------------------------------------------------------
@nb.njit(cache=True)
def _next_uniform(state, i):
    """splitmix64 stream ``i`` of ``state`` (uint64 [N]) -> float in [0, 1)."""
    s = state[i] + np.uint64(0x9E3779B97F4A7C15)
    state[i] = s
    z = s
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return float(z >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@nb.njit(cache=True)
def boltzmann(q, temperature, u):
    """Action drawn by eq. (2) with uniform ``u``; greedy (eq. 3) when ``temperature <= 0``."""
    best = 0
    for a in range(1, 4):
        if q[a] > q[best]:
            best = a
    if temperature <= 0.0:
        return best
    # weights exp((q_a - q_best) / T) <= 1; no allocation on this hot path
    w0 = math.exp((q[0] - q[best]) / temperature)
    w1 = math.exp((q[1] - q[best]) / temperature)
    w2 = math.exp((q[2] - q[best]) / temperature)
    w3 = math.exp((q[3] - q[best]) / temperature)
    u *= w0 + w1 + w2 + w3
    if u < w0:
        return 0
    if u < w0 + w1:
        return 1
    if u < w0 + w1 + w2:
        return 2
    return 3


#: Columns of the per-agent statistics returned by :func:`run_epoch`
#: (:class:`~stealthsim.constants.EpochStat`, as plain ints for the kernel).
STAT_STEPS, STAT_REWARD, STAT_COLLISIONS, STAT_CAUGHT, STAT_RESTARTS, STAT_REACHED = (
    int(s) for s in EpochStat
)
N_STATS = len(EpochStat)
#: ``trace`` argument of :func:`run_epoch` that records nothing.
NO_TRACE = np.zeros((0, 0, 6), dtype=np.int64)


#: The packed levels as the kernels read them (:meth:`PackedWorlds.kernel_args`).
PackedLevels = namedtuple(
    "PackedLevels",
    [
        "walls",
        "goal",
        "fov",
        "sense_walls",
        "sense_fov",
        "soon",
        "horizon",
        "period",
        "start",
        "goal_xy",
        "goal_cell",
        "dist",
        "phi",
        "enemies",
        "n_enemies",
        "enemy_fov",
        "enemy_range",
    ],
)

#: Everything one epoch reads and updates: :func:`run_epoch`'s one argument.
EpochState = namedtuple(
    "EpochState",
    [
        "levels",  # PackedLevels
        "offsets",  # the sensor window
        "spec",  # the sensor groups
        "w_in",  # the networks (updated in place)
        "b_hid",
        "w_out",
        "b_out",
        "mask",
        "level",  # per agent: its level, entry phase, step budget and random stream
        "phase",
        "max_steps",
        "rng_state",
        "temperature",  # the learning rule
        "alpha",
        "gamma",
        "lr",
        "q_lo",
        "q_span",
        "max_failures",
        "shaped",
        "step_cost",
        "gap",
        "replay",
        "trace",  # int64 [N, S, 6] or NO_TRACE
    ],
)


@nb.njit(cache=True, error_model="numpy")
def run_epoch(state):
    """Run one epoch of ``N = len(state.level)`` agents in lock-step; float64 stats [N, 6].

    ``state`` is an :data:`EpochState`: the packed levels, the sensors, the networks (updated in
    place), the agents and the learning rule. Agent ``i`` plays level ``level[i]`` from its
    start at world step ``phase[i]`` for at most ``max_steps[i]`` steps, drawing exploration
    from splitmix64 stream ``rng_state[i]``.
    ``trace`` (int64 ``[N, S, 6]``, or with ``N = 0`` for none) receives, per step, the action,
    the outcome and the state the agent continues from: t, x, y, heading. With ``replay > 0``
    an episode that reaches the goal is replayed backwards ``replay`` times at its end (Lin's
    lesson replay, :func:`replay_lesson`), which keeps every state of the episode in memory.
    """
    (
        walls,
        goal,
        fov,
        sense_walls,
        sense_fov,
        soon,
        horizon,
        period,
        start,
        goal_xy,
        goal_cell,
        dist,
        phi,
        enemies,
        n_enemies,
        enemy_fov,
        enemy_range,
    ) = state.levels
    offsets, spec = state.offsets, state.spec
    w_in, b_hid, w_out, b_out, mask = state.w_in, state.b_hid, state.w_out, state.b_out, state.mask
    level, phase, max_steps, rng_state = state.level, state.phase, state.max_steps, state.rng_state
    temperature, alpha, gamma, lr = state.temperature, state.alpha, state.gamma, state.lr
    q_lo, q_span, max_failures, shaped = state.q_lo, state.q_span, state.max_failures, state.shaped
    step_cost, gap, replay, trace = state.step_cost, state.gap, state.replay, state.trace
    n_agents = level.shape[0]
    n_in = w_in.shape[0]
    width = b_hid.shape[0]
    hp = width // 4
    stats = np.zeros((n_agents, 6))
    xs = np.empty(n_agents, np.int64)
    ys = np.empty(n_agents, np.int64)
    hs = np.empty(n_agents, np.int64)
    ts = np.empty(n_agents, np.int64)
    fails = np.zeros(n_agents, np.int64)
    idx = np.empty((n_agents, 2, n_in), np.int32)  # double buffer: active inputs of s and s'
    nidx = np.zeros((n_agents, 2), np.int64)
    cur = np.zeros(n_agents, np.int64)
    q_next = np.empty((n_agents, 4), np.float32)
    hid = np.empty((n_agents, hp), np.float32)
    hid4 = np.empty(width, np.float32)
    act = np.empty(n_agents, np.int64)
    delta = np.zeros(n_agents, np.float32)
    active = np.empty(n_agents, np.int64)
    w_out_old = np.empty(width, np.float32)
    # memory per agent: the enemies' last sightings, then the patience row (sensors.new_memory)
    mem = np.zeros((n_agents, max(1, enemies.shape[2]) + 1, 4))
    mem[:, :, 3] = NEVER_SEEN
    # the episode so far, for lesson replay: states (active inputs), actions, rewards, terminal
    keep = n_agents if replay > 0 else 0
    longest = 1
    for i in range(n_agents):
        longest = max(longest, max_steps[i])
    hist_idx = np.empty((keep, longest + 1 if keep else 0, n_in), np.int32)
    hist_n = np.zeros((keep, longest + 1 if keep else 0), np.int64)
    hist_a = np.zeros((keep, longest if keep else 0), np.int64)
    hist_r = np.zeros((keep, longest if keep else 0), np.float64)
    hist_term = np.zeros((keep, longest if keep else 0), np.bool_)
    hist_len = np.zeros(n_agents, np.int64)

    for i in range(n_agents):
        lv = level[i]
        xs[i], ys[i], hs[i], ts[i] = start[lv, 0], start[lv, 1], start[lv, 2], phase[i]
        nidx[i, 0] = encode_state(
            LevelSensors(
                walls[lv],
                sense_walls[lv],
                goal[lv],
                sense_fov[lv],
                soon[lv],
                horizon[lv],
                period[lv],
                dist[lv],
                enemies[lv],
                n_enemies[lv],
                enemy_fov[lv],
                enemy_range[lv],
                goal_cell[lv, 0],
                goal_cell[lv, 1],
                offsets,
                spec,
            ),
            ts[i],
            xs[i],
            ys[i],
            hs[i],
            mem[i],
            idx[i, 0],
        )
        forward_all(w_in, b_hid, w_out, b_out, idx[i, 0], nidx[i, 0], hid4, q_next[i])
        if keep:
            hist_n[i, 0] = nidx[i, 0]
            hist_idx[i, 0, : nidx[i, 0]] = idx[i, 0, : nidx[i, 0]]
        active[i] = i
    n_active = n_agents

    while n_active > 0:
        for k in range(n_active):
            i = active[k]
            lv = level[i]
            c = cur[i]
            a = boltzmann(q_next[i], temperature, _next_uniform(rng_state, i))
            v_s = q_next[i, 0]  # max_b Q(s, b), for the action-gap term
            for b in range(1, 4):
                if q_next[i, b] > v_s:
                    v_s = q_next[i, b]
            q_a = forward_one(w_in, b_hid, w_out, b_out, a, idx[i, c], nidx[i, c], hid[i])
            t = ts[i]
            # the step, its reward and the failure-spot / restart rule (lockstep.advance)
            xs[i], ys[i], hs[i], fails[i], outcome, r, restarted = advance(
                walls[lv],
                goal[lv],
                fov[lv],
                horizon[lv],
                period[lv],
                start[lv],
                goal_xy[lv],
                t,
                xs[i],
                ys[i],
                hs[i],
                fails[i],
                a,
                max_failures,
                phi[lv],
                shaped,
                step_cost,
                gamma,
            )
            stats[i, STAT_STEPS] += 1.0
            stats[i, STAT_REWARD] += r
            ts[i] = t + 1
            done = False
            if outcome == GOAL:
                stats[i, STAT_REACHED] = 1.0
                done = True
            elif outcome != OK:
                stats[i, STAT_COLLISIONS] += 1.0
                if outcome == CAUGHT:
                    stats[i, STAT_CAUGHT] += 1.0
                if restarted:
                    stats[i, STAT_RESTARTS] += 1.0
                    mem[i, mem.shape[1] - 1, 3] = NEVER_SEEN  # patience starts again
            if trace.shape[0] > 0:
                k_step = int(stats[i, STAT_STEPS]) - 1
                if k_step < trace.shape[1]:
                    trace[i, k_step, 0] = a
                    trace[i, k_step, 1] = outcome
                    trace[i, k_step, 2] = ts[i]
                    trace[i, k_step, 3] = xs[i]
                    trace[i, k_step, 4] = ys[i]
                    trace[i, k_step, 5] = hs[i]
            if stats[i, STAT_STEPS] >= max_steps[i]:
                done = True
            if keep:
                k_step = hist_len[i]
                hist_a[i, k_step] = a
                hist_r[i, k_step] = r
                hist_term[i, k_step] = outcome != OK
                hist_len[i] = k_step + 1
            target = r
            if outcome == OK or not done:
                # the next state: bootstrap (non-terminal steps) and the next choice
                n2 = 1 - c
                nidx[i, n2] = encode_state(
                    LevelSensors(
                        walls[lv],
                        sense_walls[lv],
                        goal[lv],
                        sense_fov[lv],
                        soon[lv],
                        horizon[lv],
                        period[lv],
                        dist[lv],
                        enemies[lv],
                        n_enemies[lv],
                        enemy_fov[lv],
                        enemy_range[lv],
                        goal_cell[lv, 0],
                        goal_cell[lv, 1],
                        offsets,
                        spec,
                    ),
                    ts[i],
                    xs[i],
                    ys[i],
                    hs[i],
                    mem[i],
                    idx[i, n2],
                )
                forward_all(w_in, b_hid, w_out, b_out, idx[i, n2], nidx[i, n2], hid4, q_next[i])
                if keep:
                    k_step = hist_len[i]
                    hist_n[i, k_step] = nidx[i, n2]
                    hist_idx[i, k_step, : nidx[i, n2]] = idx[i, n2, : nidx[i, n2]]
                if outcome == OK:
                    qm = q_next[i, 0]
                    for b in range(1, 4):
                        if q_next[i, b] > qm:
                            qm = q_next[i, b]
                    target = r + gamma * (q_lo + q_span * qm)
            act[i] = a
            if gap > 0.0:
                # advantage learning (Baird 1999; Bellemare et al. 2016): the target of a
                # non-greedy action is lowered by gap * (V(s) - Q(s, a)); the greedy policy is
                # unchanged and the gaps between actions grow by 1 / (1 - gap)
                target -= gap * q_span * (v_s - q_a)
            delta[i] = td_delta(q_a, target, alpha, lr, q_lo, q_span)
            if done:
                act[i] = -1 - a  # still update, then retire
        # the batched backward pass: every agent's gradient at the weights of this step
        for j in range(width):
            w_out_old[j] = w_out[j]
        kept = 0
        for k in range(n_active):
            i = active[k]
            a = act[i]
            retire = a < 0
            if retire:
                a = -1 - a
            c = cur[i]
            apply_update(
                w_in,
                b_hid,
                w_out,
                b_out,
                w_out_old,
                mask,
                a,
                idx[i, c],
                nidx[i, c],
                hid[i],
                delta[i],
            )
            cur[i] = 1 - c
            if not retire:
                active[kept] = i
                kept += 1
            elif keep and stats[i, STAT_REACHED] > 0.0:
                for _ in range(replay):
                    replay_lesson(
                        w_in,
                        b_hid,
                        w_out,
                        b_out,
                        mask,
                        hist_idx[i],
                        hist_n[i],
                        hist_a[i],
                        hist_r[i],
                        hist_term[i],
                        hist_len[i],
                        hid4,
                        hid[i],
                        w_out_old,
                        alpha,
                        gamma,
                        lr,
                        q_lo,
                        q_span,
                        gap,
                    )
        n_active = kept
    return stats


@nb.njit(cache=True, error_model="numpy")
def replay_lesson(
    w_in,
    b_hid,
    w_out,
    b_out,
    mask,
    states,
    counts,
    actions,
    rewards,
    terminal,
    length,
    hid4,
    hid,
    w_out_old,
    alpha,
    gamma,
    lr,
    q_lo,
    q_span,
    gap,
):
    """Lin's lesson replay: the episode's transitions again, last first, as ordinary updates.

    Going backwards carries the goal's reward down the whole path in one pass instead of one
    step per episode. Each transition ``k`` is ``(states[k], actions[k], rewards[k],
    states[k + 1])``, terminal when ``terminal[k]``; the update is the online one (eq. 1, the
    action gap, one back-propagation step) with the current weights.
    """
    q4 = np.empty(4, np.float32)
    for k in range(length - 1, -1, -1):
        a = actions[k]
        q_a = forward_one(w_in, b_hid, w_out, b_out, a, states[k], counts[k], hid)
        target = rewards[k]
        if not terminal[k] and counts[k + 1] > 0:
            forward_all(w_in, b_hid, w_out, b_out, states[k + 1], counts[k + 1], hid4, q4)
            qm = max(max(q4[0], q4[1]), max(q4[2], q4[3]))
            target = target + gamma * (q_lo + q_span * qm)
        if gap > 0.0:
            forward_all(w_in, b_hid, w_out, b_out, states[k], counts[k], hid4, q4)
            v_s = max(max(q4[0], q4[1]), max(q4[2], q4[3]))
            target -= gap * q_span * (v_s - q_a)
        delta = td_delta(q_a, target, alpha, lr, q_lo, q_span)
        for j in range(w_out.shape[0]):
            w_out_old[j] = w_out[j]
        apply_update(
            w_in, b_hid, w_out, b_out, w_out_old, mask, a, states[k], counts[k], hid, delta
        )
