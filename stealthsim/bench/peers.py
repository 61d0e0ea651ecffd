"""The optional peers the bench compares against: Stable-Baselines3 DQN and OMPL's RRT.

Each ``measure_*`` function runs a peer on the same problem as ours and returns a plain dict of
rates and seconds, or ``{"missing": note}`` when the peer cannot be imported (the extra
``stealthsim[bench]`` brings them all): a missing peer is a row that says so, never a crash.
"""

from __future__ import annotations

import gc
import importlib.util
import os
import statistics
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from stealthsim.bench.timing import Stopwatch
from stealthsim.world.world import World


def _missing(exc: ImportError, dist: str, module: str) -> str:
    """The row note for a peer that cannot be imported."""
    if exc.name == module or (exc.name is None and module in str(exc)):
        return f"{dist} not installed"
    return f"{dist} not importable ({exc})"


def measure_dqn(
    world: World,
    steps: int = 5_000,
    warmup: int = 500,
    repeats: int = 3,
    seed: int = 0,
    threads: int | None = None,
) -> dict[str, Any]:
    """Environment steps per second of Stable-Baselines3 DQN training on ``world``'s Gymnasium env.

    ``DQN("MlpPolicy", StealthEnv(level=world), policy_kwargs={"net_arch": [32]})`` on the CPU
    with SB3's other defaults (one gradient step of a 32-sample batch every 4 steps, after 100
    steps); a 100,000-transition buffer. Imports, model construction and an untimed first
    ``learn(warmup)`` are excluded; each repeat times ``learn(steps)`` continuing the same model.

    Parameters
    ----------
    threads
        ``torch.set_num_threads`` during the measurement (default: the machine's cores); the
        previous setting is restored afterwards.

    Returns
    -------
    dict
        ``steps_per_s``, ``torch_threads``, ``steps``, ``repeats``; or ``{"missing": note}`` when
        gymnasium, torch or stable-baselines3 cannot be imported.
    """
    # stable-baselines3 first: without the bench extra neither it nor torch is there, and the
    # row should say the peer is not installed rather than name torch
    for dist, module in (("stable-baselines3", "stable_baselines3"), ("torch", "torch")):
        if importlib.util.find_spec(module) is None:
            return {"missing": f"{dist} not installed"}
    try:
        import torch
        from stable_baselines3 import DQN
    except ImportError as exc:
        return {"missing": _missing(exc, "stable-baselines3", "stable_baselines3")}
    try:
        from stealthsim.envs import StealthEnv
    except ImportError as exc:
        return {"missing": _missing(exc, "gymnasium", "gymnasium")}

    threads = threads or os.cpu_count() or 1
    previous = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        env = StealthEnv(level=world)
        model = DQN(
            "MlpPolicy",
            env,
            policy_kwargs={"net_arch": [32]},
            buffer_size=100_000,
            device="cpu",
            seed=seed,
            verbose=0,
        )
        model.learn(total_timesteps=max(warmup, model.learning_starts + 1))
        rates = []
        for _ in range(repeats):
            with Stopwatch() as clock:
                model.learn(total_timesteps=steps, reset_num_timesteps=False)
            rates.append(steps / clock.seconds)
    finally:
        torch.set_num_threads(previous)
    return {
        "steps_per_s": statistics.median(rates),
        "torch_threads": threads,
        "steps": steps,
        "repeats": repeats,
        "train_freq": int(model.train_freq.frequency),
        "batch_size": int(model.batch_size),
    }


@contextmanager
def _ompl_quiet() -> Iterator[None]:
    """Silence OMPL's C++ log (it writes to stderr itself) for the duration."""
    from ompl import util as ou

    previous = ou.getLogLevel()
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    try:
        yield
    finally:
        ou.setLogLevel(previous)


def _ompl_rrt_runs(
    world: World, runs: int, timeout: float, seed: int, max_speed: float, goal_bias: float
) -> dict[str, Any]:
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    from stealthsim.planners.rrt import ValidityChecker

    checker = ValidityChecker(world, max_speed)
    checker.motion_valid((0.5, 0.5, 0.0), (0.5, 0.5, 1.0))  # load the compiled kernel
    goal_cells = np.argwhere(world.goal)  # rows (y, x)
    # (x, y, t) with the Euclidean metric: with speed 1 this is the metric our RRT's nearest
    # neighbour uses, over (x, y, max_speed * t); OMPL's SpaceTimeStateSpace was 3-5x slower here.
    space = ob.RealVectorStateSpace(3)
    bounds = ob.RealVectorBounds(3)
    for axis, high in enumerate((world.width, world.height, world.horizon)):
        bounds.setLow(axis, 0.0)
        bounds.setHigh(axis, float(high))
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: checker.state_valid(s[0], s[1], s[2]))
    calls = [0, 0]  # motion checks, valid ones

    class ForwardMotion(ob.MotionValidator):
        """Forward in time, within the speed, every point free: our RRT's edge test."""

        def checkMotion(self, a, b) -> bool:  # camelCase: OMPL's API
            ok = checker.motion_valid((a[0], a[1], a[2]), (b[0], b[1], b[2]))
            calls[0] += 1
            calls[1] += ok
            return ok

    class GoalArea(ob.GoalSampleableRegion):
        """The goal cells x any time; sampled like our RRT's goal bias."""

        def __init__(self, si: Any, rng: np.random.Generator) -> None:
            super().__init__(si)
            self.rng = rng
            self.pool: list[list[float]] = []
            self.setThreshold(0.5)

        def distanceGoal(self, s) -> float:
            return 0.0 if checker.in_goal(s[0], s[1]) else 1.0

        def sampleGoal(self, s) -> None:
            if not self.pool:  # small batches: a numpy call per sample cost OMPL 15% of its time
                u = self.rng.random((256, 4))
                cells = goal_cells[(u[:, 0] * len(goal_cells)).astype(np.int64)]
                u[:, 0] = cells[:, 1] + u[:, 1]
                u[:, 1] = cells[:, 0] + u[:, 3]
                u[:, 2] *= world.horizon
                self.pool = u[:, :3].tolist()
            s[0], s[1], s[2] = self.pool.pop()

        def maxSampleCount(self) -> int:
            return 1 << 30

    motion = ForwardMotion(si)
    si.setMotionValidator(motion)
    si.setup()
    ou.RNG.setSeed(seed + 1)  # OMPL's generator is process-global; 0 is not a valid seed
    rng = np.random.default_rng(seed)
    times, samples, valid, nodes, solved = [], [], [], [], 0
    first_path: list[list[float]] | None = None
    for _ in range(runs):
        pdef = ob.ProblemDefinition(si)
        start = si.allocState()
        start[0], start[1], start[2] = float(checker.root[0]), float(checker.root[1]), 0.0
        pdef.addStartState(start)
        goal = GoalArea(si, rng)
        pdef.setGoal(goal)
        planner = og.RRT(si)
        planner.setGoalBias(goal_bias)
        planner.setRange(space.getMaximumExtent())  # connect to the sample, as ours does
        planner.setProblemDefinition(pdef)
        planner.setup()
        calls[:] = [0, 0]
        with Stopwatch() as clock:
            planner.solve(float(timeout))
        times.append(clock.seconds)
        samples.append(calls[0])
        valid.append(calls[1])
        if pdef.hasExactSolution():
            solved += 1
            if first_path is None:
                states = pdef.getSolutionPath().getStates()
                first_path = [[float(st[0]), float(st[1]), float(st[2])] for st in states]
        data = ob.PlannerData(si)
        planner.getPlannerData(data)
        nodes.append(data.numVertices())
        del data, planner, goal, pdef, start
    del motion, si, space
    return {
        "times": times,
        "samples": samples,
        "valid": valid,
        "nodes": nodes,
        "solved": solved,
        "path": first_path,
    }


def measure_ompl_rrt(
    world: World,
    runs: int = 9,
    timeout: float = 60.0,
    seed: int = 0,
    max_speed: float = 1.0,
    goal_bias: float = 0.05,
) -> dict[str, Any]:
    """OMPL's ``ompl.geometric.RRT`` on ``world``, through our validity checker, from Python.

    The same problem as :func:`~stealthsim.planners.rrt.plan_rrt`: states ``(x, y, t)`` in a
    bounded 3-D real vector space (map x horizon), a Python ``MotionValidator`` that calls
    :meth:`ValidityChecker.motion_valid` (forward in time, at most ``max_speed``, the exact voxel
    walk), a Python goal region (the goal cells x any time) sampled with probability
    ``goal_bias``, and a range as long as the space, so each edge goes straight to its sample.
    OMPL picks the nearest node by Euclidean distance alone (it has no notion of the sample's
    reachability cone), then the validator rejects the edge when that node is later or too far.

    Returns
    -------
    dict
        ``time_to_first_solution`` (median seconds over ``runs``; an unsolved run counts as its
        ``timeout``), ``iterations_per_s`` (motion checks, one per iteration, per second of
        planning), ``median_iterations_to_solution``, ``median_nodes``,
        ``valid_motion_fraction`` (of the motion checks), ``solved``, ``runs``,
        ``first_path`` (rows ``[x, y, t]`` of the first solution, ``None`` if none); or
        ``{"missing": note}`` when ``ompl`` cannot be imported.
    """
    try:
        import ompl  # noqa: F401
        from ompl import base as _ob  # noqa: F401
    except ImportError as exc:
        return {"missing": _missing(exc, "ompl", "ompl")}
    with _ompl_quiet():
        out = _ompl_rrt_runs(world, runs, timeout, seed, max_speed, goal_bias)
    gc.collect()  # free the Python subclasses now: nanobind reports live ones at exit as leaks
    return {
        "time_to_first_solution": statistics.median(out["times"]),
        "iterations_per_s": sum(out["samples"]) / sum(out["times"]),
        "median_iterations_to_solution": float(statistics.median(out["samples"])),
        "median_nodes": float(statistics.median(out["nodes"])),
        "valid_motion_fraction": sum(out["valid"]) / max(sum(out["samples"]), 1),
        "solved": out["solved"],
        "runs": runs,
        "timeout": timeout,
        "first_path": out["path"],
    }
