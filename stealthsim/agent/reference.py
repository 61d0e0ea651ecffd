"""The numpy twin of the training kernel: the test oracle of :mod:`stealthsim.agent.train`.

* :class:`SplitMix64` is the kernel's per-agent random stream written in Python (same numbers,
  same order);
* :func:`reference_epoch` is one single-agent epoch as a plain per-step Python/numpy loop of the
  same maths (dense input vector, dense matrix products, exact ``exp`` sigmoid);
* :func:`kernel_epoch` runs one epoch of the same world and model through the compiled kernel,
  so that the two can be compared step for step.

The tests cross-check the kernel against :func:`reference_epoch`, and ``stealthsim bench`` times
both (:func:`stealthsim.bench.measure_training`); nothing here is used for training.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stealthsim.agent.dynamics import (
    CAUGHT,
    GOAL,
    OK,
    goal_dist2,
    reward,
    step,
)
from stealthsim.agent.qcon import QconModel
from stealthsim.agent.sensors import HEADING_SENSOR_BIT, goal_cell, window_offsets
from stealthsim.agent.train import NO_TRACE, EpochState, PackedWorlds, run_epoch
from stealthsim.world.world import World

_MASK64 = (1 << 64) - 1


class SplitMix64:
    """Python twin of the kernel's per-agent random stream (same numbers, same order)."""

    def __init__(self, seed: int) -> None:
        self.state = int(seed) & _MASK64

    def uniform(self) -> float:
        """Advance the stream and return its next number, uniform in [0, 1) (53 bits)."""
        self.state = (self.state + 0x9E3779B97F4A7C15) & _MASK64
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK64
        z ^= z >> 31
        return (z >> 11) * (1.0 / 9007199254740992.0)


def _sigmoid(z: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-z))


class _DenseSensors:
    """The 88 inputs as a dense float vector, by numpy fancy indexing on padded grids."""

    def __init__(self, world: World, view: int, world_aligned: bool) -> None:
        r = view // 2
        self.pad = r
        self.n = view * view
        self.walls = np.pad(world.walls, r, constant_values=True)
        self.goal = np.pad(world.goal, r, constant_values=False)
        self.fov = np.pad(world.fov, ((0, 0), (r, r), (r, r)), constant_values=False)
        self.off = window_offsets(view, world_aligned)
        self.gx, self.gy = goal_cell(world)
        self.heading_bit = HEADING_SENSOR_BIT
        self.horizon, self.period = world.horizon, world.period

    def __call__(self, t: int, x: int, y: int, h: int) -> np.ndarray:
        from stealthsim.world.timing import frame_index

        n = self.n
        cx = self.off[h, :, 0] + x + self.pad
        cy = self.off[h, :, 1] + y + self.pad
        v = np.zeros(3 * (n + 1) + 10)
        for g, grid in enumerate(
            (self.walls, self.fov[frame_index(t, self.horizon, self.period)], self.goal)
        ):
            cells = grid[cy, cx]
            v[g * (n + 1) : g * (n + 1) + n] = cells
            v[g * (n + 1) + n] = not cells.any()
        base = 3 * (n + 1)
        v[base + (0 if x > self.gx else 1 if x < self.gx else 2)] = 1
        v[base + (3 if y > self.gy else 4 if y < self.gy else 5)] = 1
        v[base + 6 + self.heading_bit[h]] = 1
        return v


def reference_epoch(
    world: World,
    model: QconModel,
    phase: int,
    seed: int,
    temperature: float,
    max_steps: int,
) -> dict[str, Any]:
    """One single-agent epoch, step by step in numpy; updates ``model`` in place (float64 maths).

    Same algorithm as :func:`~stealthsim.agent.epoch.run_epoch` with one agent (see
    :mod:`stealthsim.agent.train`); returns the actions taken and the epoch's statistics.
    """
    cfg = model.config
    w_in = model.w_in.astype(np.float64)  # [inputs, 4, H]
    b_hid = model.b_hidden.astype(np.float64)  # [4, H]
    w_out = model.w_out.astype(np.float64)  # [4, H]
    b_out = model.b_out.astype(np.float64)  # [4]
    period = world.period
    gx, gy = float(world.goal_xy[0]), float(world.goal_xy[1])
    rng = SplitMix64(seed)
    q_lo, q_span = cfg.q_range()
    sensors = _DenseSensors(world, cfg.view, cfg.world_aligned)
    n_hidden = b_hid.shape[1]

    def forward(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        hid = _sigmoid(v @ w_in.reshape(len(v), -1) + b_hid.reshape(-1)).reshape(4, n_hidden)
        return hid, _sigmoid((hid * w_out).sum(axis=1) + b_out)

    x, y, h = (int(v) for v in world.start[:3])
    t = int(phase)
    fails = 0
    stats = {"steps": 0, "reward": 0.0, "collisions": 0, "caught": 0, "restarts": 0, "reached": 0}
    actions = []
    v = sensors(t, x, y, h)
    _, q_next = forward(v)
    while True:
        u = rng.uniform()
        if temperature <= 0:
            a = int(np.argmax(q_next))
        else:  # eq. (2) on Q values: the outputs scaled by q_span
            w = np.exp((q_next - q_next.max()) * q_span / temperature)
            a = min(int(np.searchsorted(np.cumsum(w), u * w.sum(), side="right")), 3)
        hid_all, q_all = forward(v)
        hid_a, q_a = hid_all[a], q_all[a]
        nx, ny, nh, outcome = step(
            world.walls, world.goal, world.fov, world.horizon, period, t, x, y, h, a
        )
        r = reward(outcome, a, goal_dist2(nx, ny, gx, gy) < goal_dist2(x, y, gx, gy))
        actions.append(a)
        stats["steps"] += 1
        stats["reward"] += r
        t += 1
        done = False
        if outcome == GOAL:
            stats["reached"] = 1
            done = True
        elif outcome == OK:
            x, y, h, fails = nx, ny, nh, 0
        else:
            stats["collisions"] += 1
            stats["caught"] += outcome == CAUGHT
            fails += 1
            if fails >= cfg.max_failures:
                x, y, h = (int(s) for s in world.start[:3])
                fails = 0
                stats["restarts"] += 1
        if stats["steps"] >= max_steps:
            done = True
        target = r
        v_next = v
        if outcome == OK or not done:
            v_next = sensors(t, x, y, h)
            _, q_next = forward(v_next)
            if outcome == OK:
                target = r + cfg.gamma * (q_lo + q_span * q_next.max())
        value = q_lo + q_span * q_a
        y_t = np.clip((value + cfg.alpha * (target - value) - q_lo) / q_span, 0.0, 1.0)
        delta = cfg.lr * (y_t - q_a) * q_a * (1.0 - q_a)
        d_hid = delta * w_out[a] * hid_a * (1.0 - hid_a)
        w_out[a] += delta * hid_a
        b_out[a] += delta
        b_hid[a] += d_hid
        w_in[:, a, :] += np.outer(v, d_hid)
        v = v_next
        if done:
            break
    model.w_in, model.b_hidden = w_in.astype(np.float32), b_hid.astype(np.float32)
    model.w_out, model.b_out = w_out.astype(np.float32), b_out.astype(np.float32)
    return {"actions": actions, **stats}


def kernel_epoch(
    world: World | PackedWorlds,
    model: QconModel,
    phases: np.ndarray,
    seeds: np.ndarray,
    temperature: float,
    max_steps: int,
    lr_scale: float = 1.0,
    trace: np.ndarray | None = None,
    weights: tuple[np.ndarray, ...] | None = None,
) -> np.ndarray:
    """One epoch of ``len(phases)`` agents on one level through the training kernel.

    Updates ``model`` in place (or, when given, the kernel-form ``weights`` from
    :meth:`QconModel.packed`, leaving ``model`` alone) and returns the per-agent statistics.
    """
    cfg = model.config
    packed = world if isinstance(world, PackedWorlds) else PackedWorlds.from_worlds([world], cfg)
    w_in, b_hid, w_out, b_out, mask = weights if weights is not None else model.packed()
    q_lo, q_span = cfg.q_range()
    n = len(phases)
    stats = run_epoch(
        EpochState(
            packed.kernel_args(),
            window_offsets(cfg.view, cfg.world_aligned),
            cfg.spec(),
            w_in,
            b_hid,
            w_out,
            b_out,
            mask,
            np.zeros(n, np.int64),
            np.asarray(phases, np.int64),
            np.full(n, max_steps, np.int64),
            np.asarray(seeds, np.uint64),
            temperature / q_span,
            cfg.alpha,
            cfg.gamma,
            cfg.lr * lr_scale,
            q_lo,
            q_span,
            cfg.max_failures,
            cfg.reward == "shaped",
            cfg.step_cost,
            cfg.gap,
            cfg.replay,
            NO_TRACE if trace is None else trace,
        )
    )
    if weights is None:
        model.unpack(w_in, b_hid, w_out, b_out)
    return stats
