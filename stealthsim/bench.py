"""The performance cases behind ``stealthsim bench``.

Each case measures one figure next to a baseline in the same run (medians of repeats), so that the
ratios mean something on whatever machine runs them: level compilation and the exact search on a
synthetic 200 x 200, 10-enemy, 2,000-step level; QCON training on a paper level beside a plain
numpy loop of the same maths and beside Stable-Baselines3 DQN on the Gymnasium environment of the
same level; the space-time RRT beside OMPL's RRT planning through the same validity checker; and
rendering. The peers (``stable-baselines3``, ``ompl``) are optional imports: without them a row
says "not installed" and its ratio is ``None``. Cases are plain functions of a
:class:`BenchBudget` returning :class:`BenchRow` lists; :func:`run_bench` runs them all and
``stealthsim.cli.bench`` prints the result. Nothing here prints.
"""

from __future__ import annotations

import gc
import importlib.util
import os
import platform
import statistics
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stealthsim.errors import StealthsimError
from stealthsim.level.schema import Level
from stealthsim.world.world import World

#: The ratios every report carries (``None`` when the peer is not installed).
HEADLINE_RATIOS = (
    "qcon_single_over_dqn",
    "qcon_vector_over_dqn",
    "rrt_over_ompl",
    "player_over_paper",
    "seeds2_over_seeds1",
)
#: The paper level each case runs on (``levels/paper/NAME.yaml``).
TRAIN_LEVEL = "fig9"
RRT_LEVEL = "fig6"
RENDER_LEVEL = "fig6"


@dataclass
class BenchRow:
    """One measured figure: ``value`` in ``unit``; ``baseline`` (same unit) when there is one."""

    case: str
    value: float | None
    unit: str
    baseline: float | None = None
    baseline_name: str = ""
    target: str = ""
    note: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def ratio(self) -> float | None:
        """How many times better than the baseline (higher is better, whatever the unit)."""
        if self.value is None or self.baseline is None or self.value == 0 or self.baseline == 0:
            return None
        lower_is_better = self.unit in ("s", "ms")
        return self.baseline / self.value if lower_is_better else self.value / self.baseline

    def to_dict(self) -> dict[str, Any]:
        return {
            "case": self.case,
            "value": self.value,
            "unit": self.unit,
            "baseline": self.baseline,
            "baseline_name": self.baseline_name,
            "ratio": self.ratio,
            "target": self.target,
            "note": self.note,
            **self.extra,
        }


@dataclass(frozen=True)
class BenchBudget:
    """How long each case runs. :data:`FULL` is ``stealthsim bench``, :data:`QUICK` ``--quick``."""

    repeats: int = 3
    """Repeats of each timed figure; the median is reported."""
    horizon: int = 2000
    """Horizon of the synthetic compile and search level."""
    train_steps: int = 400_000
    """Agent-steps per repeat of the compiled QCON modes."""
    reference_steps: int = 4_000
    """Agent-steps per repeat of the numpy reference loop."""
    agents: int = 256
    """Agents in lock-step in the vectorised QCON mode."""
    dqn_steps: int = 5_000
    """Environment steps per timed ``DQN.learn`` call."""
    dqn_warmup: int = 500
    """Steps of an untimed first ``learn`` call (past ``learning_starts``, torch warmed up)."""
    rrt_iterations: int = 100_000
    """Iterations of the fixed-budget RRT run behind the iterations-per-second figure."""
    rrt_runs: int = 9
    """Seeded runs behind each planner's median time to first solution."""
    ompl_timeout: float = 60.0
    """Seconds after which one OMPL run counts as unsolved."""
    frames: int = 300
    """Frames of the benchmarked animation."""
    seed_epochs: int = 1000
    """Epochs per seed of the multi-seed training case (on the six training levels)."""


FULL = BenchBudget()
QUICK = BenchBudget(
    repeats=1,
    train_steps=20_000,
    reference_steps=1_000,
    dqn_steps=300,
    dqn_warmup=200,
    rrt_iterations=20_000,
    rrt_runs=3,
    ompl_timeout=10.0,
    seed_epochs=100,
)


def timed(fn: Callable[[], Any], repeats: int = 3) -> tuple[float, Any]:
    """Median wall-clock seconds of ``fn()`` over ``repeats`` calls, and the last call's result."""
    times, result = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def median_time(fn: Callable[[], Any], repeats: int = 3) -> float:
    """Median wall-clock seconds of ``fn()`` over ``repeats`` calls."""
    return timed(fn, repeats)[0]


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def load_average() -> list[float] | None:
    """The 1-, 5- and 15-minute load averages (``None`` where the system has none)."""
    try:
        return [round(v, 2) for v in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def _version(dist: str) -> str | None:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(dist)
    except PackageNotFoundError:
        return None


def machine_info() -> dict[str, Any]:
    """Python, numpy, CPU, core count, load average and the versions of the optional peers."""
    return {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "machine": platform.machine(),
        "processor": _cpu_model(),
        "cpus": os.cpu_count(),
        "system": f"{platform.system()} {platform.release()}",
        "load_average": load_average(),
        "peers": {
            name: _version(name)
            for name in ("numba", "gymnasium", "stable-baselines3", "torch", "ompl", "matplotlib")
        },
    }


def synthetic_level(
    size: int = 200, n_cameras: int = 4, n_guards: int = 6, horizon: int = 2000, seed: int = 0
) -> Level:
    """A reproducible big level: a grid of rooms with doorways, cameras and patrolling guards."""
    rng = np.random.default_rng(seed)
    walls: list[dict[str, Any]] = []
    step = 25
    for k in range(step, size, step):
        # a vertical and a horizontal wall with a door every room
        for a in range(0, size, step):
            door = a + int(rng.integers(3, step - 5))
            walls.append({"rect": [k, a, 1, door - a]})
            walls.append({"rect": [k, door + 3, 1, max(a + step - door - 3, 1)]})
            walls.append({"rect": [a, k, door - a, 1]})
            walls.append({"rect": [door + 3, k, max(a + step - door - 3, 1), 1]})
    cameras = []
    for i in range(n_cameras):
        at = [float(rng.integers(5, size - 5)) + 0.5, float(rng.integers(5, size - 5)) + 0.5]
        if i % 2:
            cameras.append(
                {"at": at, "range": 9, "fov": 60, "sweep": {"from": 0, "to": 180, "period": 50}}
            )
        else:
            cameras.append({"at": at, "range": 8, "fov": 90, "heading": float(90 * i)})
    guards = []
    for i in range(n_guards):
        x0 = float(rng.integers(10, size - 40)) + 0.5
        y0 = float(rng.integers(10, size - 40)) + 0.5
        guards.append(
            {
                "path": [[x0, y0], [x0 + 20, y0], [x0 + 20, y0 + 20], [x0, y0 + 20]],
                "speed": 0.5 if i % 2 else 1.0,
                "mode": "loop" if i % 3 else "pingpong",
                "range": 10,
                "fov": 90,
            }
        )
    data = {
        "version": 1,
        "name": f"bench-{size}",
        "size": [size, size],
        "horizon": horizon,
        "start": {"at": [1.5, 1.5], "heading": "east"},
        "goal": {"at": [size - 1.5, size - 1.5], "radius": 1.0},
        "walls": walls,
        "cameras": cameras,
        "guards": guards,
    }
    return Level.model_validate(data)


def paper_level_path(name: str) -> Path:
    """The shipped paper level ``levels/paper/NAME.yaml``.

    The levels live in the source tree, not in the installed package: they are looked up beside
    the package (a source checkout or editable install) and then in the current directory.

    Raises
    ------
    StealthsimError
        When neither place has the file.
    """
    import stealthsim

    places = [Path(stealthsim.__file__).resolve().parent.parent, Path.cwd()]
    for root in places:
        path = root / "levels" / "paper" / f"{name}.yaml"
        if path.is_file():
            return path
    looked = ", ".join(str(p / "levels" / "paper") for p in places)
    raise StealthsimError(
        f"paper level {name}.yaml not found (looked in {looked}); "
        "run stealthsim bench from a source checkout"
    )


def paper_level(name: str) -> World:
    """Compile the shipped paper level ``levels/paper/NAME.yaml`` (see :func:`paper_level_path`)."""
    import stealthsim

    return stealthsim.load_level(paper_level_path(name))


def level_stamp(name: str) -> dict[str, str]:
    """Which level file a row ran on: its path and the first 12 hex digits of its SHA-256."""
    import hashlib

    path = paper_level_path(name)
    return {
        "level_file": str(path),
        "level_sha256": hashlib.sha256(path.read_bytes()).hexdigest()[:12],
    }


def _missing(exc: ImportError, dist: str, module: str) -> str:
    """The row note for a peer that cannot be imported."""
    if exc.name == module or (exc.name is None and module in str(exc)):
        return f"{dist} not installed"
    return f"{dist} not importable ({exc})"


# -- compile and exact search ---------------------------------------------------------------------

# The world compiled by the compile case, handed to the search case (which pops it), so that the
# search runs on exactly the world that was timed; the search compiles its own when run alone.
_compiled: dict[int, World] = {}


def bench_compile(budget: BenchBudget = FULL) -> list[BenchRow]:
    """Compile the 200 x 200, 10-enemy, 2,000-step level (target < 2 s)."""
    from stealthsim.world import compile_level

    compile_level(synthetic_level(horizon=20))  # warm-up: imports, compiled kernels
    level = synthetic_level(horizon=budget.horizon)
    _compiled.clear()

    def run() -> None:
        _compiled[budget.horizon] = compile_level(level)

    seconds = median_time(run, repeats=budget.repeats)
    return [
        BenchRow(
            f"compile 200x200, 10 enemies, T={level.horizon}",
            seconds,
            "s",
            target="< 2 s",
            extra={"repeats": budget.repeats},
        )
    ]


def bench_search(budget: BenchBudget = FULL) -> list[BenchRow]:
    """Exact space-time search on the compiled 200 x 200 level (target < 1 s)."""
    from stealthsim.planners.bench import measure_search
    from stealthsim.world import compile_level

    world = _compiled.pop(budget.horizon, None)
    if world is None:
        world = compile_level(synthetic_level(horizon=budget.horizon))
    m = measure_search(world, repeats=budget.repeats)
    return [
        BenchRow(
            "exact search, same world",
            m["seconds"],
            "s",
            target="< 1 s",
            note=f"{m['optimal_steps']} steps; safe region {m['safe_region_seconds']:.3g} s",
            extra={k: m[k] for k in ("safe_region_seconds", "optimal_steps", "states_per_second")}
            | {"repeats": budget.repeats},
        )
    ]


# -- training: QCON beside a numpy loop and Stable-Baselines3 DQN --------------------------------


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
            t0 = time.perf_counter()
            model.learn(total_timesteps=steps, reset_num_timesteps=False)
            rates.append(steps / (time.perf_counter() - t0))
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


def training_rows(qcon: dict[str, Any], dqn: dict[str, Any], level: str) -> list[BenchRow]:
    """The four training rows: each QCON mode beside the numpy loop and beside SB3 DQN."""
    single, vector, ref = (
        qcon["single_steps_per_s"],
        qcon["vector_steps_per_s"],
        qcon["reference_steps_per_s"],
    )
    agents = qcon["agents"]
    dqn_rate = dqn.get("steps_per_s")
    if dqn_rate is None:
        dqn_note = dqn.get("missing", "not measured")
    else:
        dqn_note = f"torch threads = {dqn['torch_threads']}"
    dqn_name = "SB3 DQN"
    dqn_extra = {k: v for k, v in dqn.items() if k != "steps_per_s"}
    return [
        BenchRow(
            f"QCON single agent, {level}",
            single,
            "steps/s",
            ref,
            "numpy loop",
            extra={"ratio_key": "qcon_single_over_reference"},
        ),
        BenchRow(
            f"QCON {agents} agents lock-step, {level}",
            vector,
            "steps/s",
            ref,
            "numpy loop",
            extra={"ratio_key": "qcon_vector_over_reference"},
        ),
        BenchRow(
            f"QCON single agent vs DQN, {level}",
            single,
            "steps/s",
            dqn_rate,
            dqn_name,
            target=">= 70x DQN",
            note=dqn_note,
            extra={"ratio_key": "qcon_single_over_dqn", "dqn": dqn_extra},
        ),
        BenchRow(
            f"QCON {agents} agents vs DQN, {level}",
            vector,
            "steps/s",
            dqn_rate,
            dqn_name,
            target=">= 700x DQN",
            note=dqn_note,
            extra={"ratio_key": "qcon_vector_over_dqn", "dqn": dqn_extra},
        ),
    ]


def bench_training(budget: BenchBudget = FULL) -> list[BenchRow]:
    """QCON training (single, lock-step) beside a numpy loop and SB3 DQN, on a paper level."""
    from stealthsim.agent.bench import measure_training

    world = paper_level(TRAIN_LEVEL)
    qcon = measure_training(
        world,
        agents=budget.agents,
        steps=budget.train_steps,
        reference_steps=budget.reference_steps,
        repeats=budget.repeats,
    )
    dqn = measure_dqn(
        world, steps=budget.dqn_steps, warmup=budget.dqn_warmup, repeats=budget.repeats
    )
    rows = training_rows(qcon, dqn, world.name)
    if "steps_per_s" in dqn and dqn["torch_threads"] > 1:
        # Torch's thread pool collapses when other processes hold the cores (up to 8x slower
        # here, against equal speeds when idle): this row shows whether that happened.
        one = measure_dqn(
            world,
            steps=budget.dqn_steps,
            warmup=budget.dqn_warmup,
            repeats=budget.repeats,
            threads=1,
        )
        speedup = one["steps_per_s"] / dqn["steps_per_s"]
        rows.append(
            BenchRow(
                f"SB3 DQN at 1 torch thread, {world.name}",
                one["steps_per_s"],
                "steps/s",
                dqn["steps_per_s"],
                f"{dqn['torch_threads']} threads",
                target="~1x",
                note="the DQN rows above ran under CPU contention: read them with care"
                if speedup > 1.5
                else "no sign of CPU contention in the DQN rows",
                extra={"ratio_key": "dqn_1thread_over_dqn"},
            )
        )
    for row in rows:
        row.extra |= level_stamp(TRAIN_LEVEL)
    return rows


def bench_presets(budget: BenchBudget = FULL) -> list[BenchRow]:
    """The player preset beside the paper preset, and two seeds in parallel beside one."""
    from stealthsim.agent.bench import measure_training
    from stealthsim.agent.presets import preset_config

    world = paper_level(TRAIN_LEVEL)
    rates = {}
    for preset in ("paper", "player"):
        rates[preset] = measure_training(
            world,
            config=preset_config(preset),
            agents=1,
            steps=budget.train_steps,
            reference_steps=0,
            repeats=budget.repeats,
        )["single_steps_per_s"]
    one, two = measure_seeds(budget.seed_epochs)
    rows = [
        BenchRow(
            f"QCON player preset, single agent, {world.name}",
            rates["player"],
            "steps/s",
            rates["paper"],
            "paper preset",
            target=">= 300,000 steps/s",
            note=f"{preset_config('player').inputs} inputs against 88",
            extra={"ratio_key": "player_over_paper"} | level_stamp(TRAIN_LEVEL),
        ),
        BenchRow(
            "QCON player preset, 2 seeds in 2 processes (train --seeds 2), levels/train",
            two,
            "steps/s",
            one,
            "2 seeds in 1 process",
            target=">= 1.8x",
            note=f"{budget.seed_epochs} epochs per seed, whole train_seeds runs incl. replays",
            extra={"ratio_key": "seeds2_over_seeds1"},
        ),
    ]
    return rows


def measure_seeds(epochs: int) -> tuple[float, float]:
    """Agent-steps per wall second of ``train_seeds`` for two seeds: one after the other in this
    process, and in two processes at once.

    The same two trainings both ways (they are deterministic), through the whole multi-seed path
    of ``stealthsim train --seeds 2``: process start, training, the greedy replays and the files,
    timed from outside. The ratio is what the second core buys.
    """
    import tempfile

    import stealthsim
    from stealthsim.agent.presets import preset_config
    from stealthsim.agent.seeds import train_seeds
    from stealthsim.batch import InProcessExecutor, ProcessExecutor

    train_dir = paper_level_path("fig6").parent.parent / "train"
    worlds = [stealthsim.load_level(p) for p in sorted(train_dir.glob("*.yaml"))]
    configs = [preset_config("player", epochs=epochs, seed=s) for s in range(2)]
    out = []
    for executor in (InProcessExecutor(), ProcessExecutor(2)):
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            summary = train_seeds(worlds, configs, tmp, executor)
            seconds = time.perf_counter() - t0
        out.append(summary["agent_steps"] / seconds)
    return out[0], out[1]


# -- RRT beside OMPL's RRT on the same validity checker -------------------------------------------


def measure_rrt_solve(
    world: World, runs: int = 9, iterations: int = 100_000, seed: int = 0
) -> dict[str, Any]:
    """Our RRT: iterations per second of a fixed budget, and time to first solution over seeds.

    Both with :class:`~stealthsim.planners.rrt.RrtConfig`'s defaults (connect to each sample, 5%
    goal bias, speed 1). The fixed-budget run (``iterations`` samples, not stopping at the goal,
    median over ``min(runs, 3)`` seeds) gives the rate; runs with seeds ``seed .. seed + runs - 1``
    stopping at the first goal node give the median time to first solution.
    """
    from stealthsim.planners.rrt import RrtConfig, plan_rrt, warm_up

    warm_up()
    full = RrtConfig(iterations=iterations, stop_at_goal=False)
    times, nodes = [], []
    for s in range(seed, seed + min(runs, 3)):
        t0 = time.perf_counter()
        grown = plan_rrt(world, full, rng=np.random.default_rng(s))
        times.append(time.perf_counter() - t0)
        nodes.append(grown.n_nodes)
    solve_times, solve_iters, solved = [], [], 0
    for s in range(seed, seed + runs):
        t0 = time.perf_counter()
        result = plan_rrt(world, RrtConfig(), rng=np.random.default_rng(s))
        solve_times.append(time.perf_counter() - t0)
        solve_iters.append(result.iterations)
        solved += result.success
    return {
        "iterations_per_s": iterations / statistics.median(times),
        "fixed_iterations": iterations,
        "fixed_nodes": int(statistics.median(nodes)),
        "time_to_first_solution": statistics.median(solve_times),
        "median_iterations_to_solution": float(statistics.median(solve_iters)),
        "solved": solved,
        "runs": runs,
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

        def checkMotion(self, a, b) -> bool:  # noqa: ANN001, N802 - OMPL's API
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

        def distanceGoal(self, s) -> float:  # noqa: ANN001, N802
            return 0.0 if checker.in_goal(s[0], s[1]) else 1.0

        def sampleGoal(self, s) -> None:  # noqa: ANN001, N802
            if not self.pool:  # small batches: a numpy call per sample cost OMPL 15% of its time
                u = self.rng.random((256, 4))
                cells = goal_cells[(u[:, 0] * len(goal_cells)).astype(np.int64)]
                u[:, 0] = cells[:, 1] + u[:, 1]
                u[:, 1] = cells[:, 0] + u[:, 3]
                u[:, 2] *= world.horizon
                self.pool = u[:, :3].tolist()
            s[0], s[1], s[2] = self.pool.pop()

        def maxSampleCount(self) -> int:  # noqa: N802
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
        t0 = time.perf_counter()
        planner.solve(float(timeout))
        times.append(time.perf_counter() - t0)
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


def rrt_rows(ours: dict[str, Any], ompl: dict[str, Any], level: str) -> list[BenchRow]:
    """The RRT rows: iterations per second and time to first solution, each beside OMPL's."""
    if "missing" in ompl:
        note, name = ompl["missing"], "OMPL RRT"
        it_base = ttfs_base = None
    else:
        name = "OMPL RRT"
        it_base, ttfs_base = ompl["iterations_per_s"], ompl["time_to_first_solution"]
        note = "solved {}/{} in a median {:,.0f} iterations; OMPL {}/{} in {:,.0f}".format(
            ours["solved"],
            ours["runs"],
            ours["median_iterations_to_solution"],
            ompl["solved"],
            ompl["runs"],
            ompl["median_iterations_to_solution"],
        )
    ours_extra = {k: v for k, v in ours.items() if k not in ("iterations_per_s",)}
    return [
        BenchRow(
            f"RRT iterations, {level}",
            ours["iterations_per_s"],
            "it/s",
            it_base,
            name,
            note="" if it_base is None else f"ours over {ours['fixed_iterations']:,} iterations",
            extra={"ratio_key": "rrt_iterations_over_ompl"},
        ),
        BenchRow(
            f"RRT first solution, {level}",
            ours["time_to_first_solution"],
            "s",
            ttfs_base,
            name,
            target=">= 3x OMPL",
            note=note,
            extra={"ratio_key": "rrt_over_ompl", "ours": ours_extra, "ompl": ompl},
        ),
    ]


def bench_rrt(budget: BenchBudget = FULL) -> list[BenchRow]:
    """Space-time RRT on a paper map beside OMPL's RRT through the same validity checker."""
    world = paper_level(RRT_LEVEL)
    ours = measure_rrt_solve(world, runs=budget.rrt_runs, iterations=budget.rrt_iterations)
    ompl = measure_ompl_rrt(world, runs=budget.rrt_runs, timeout=budget.ompl_timeout)
    rows = rrt_rows(ours, ompl, world.name)
    for row in rows:
        row.extra |= level_stamp(RRT_LEVEL)
    return rows


# -- rendering ------------------------------------------------------------------------------------


def bench_rendering(budget: BenchBudget = FULL) -> list[BenchRow]:
    """Render a paper level with its optimal path: a still (PNG) and an animation (GIF)."""
    from stealthsim.planners.search import plan_optimal
    from stealthsim.render import bench_render

    world = paper_level(RENDER_LEVEL)
    paths = [plan_optimal(world).to_trajectory(world.name)]
    bench_render(world, paths, frames=5)  # warm-up: matplotlib imports, fonts
    results = [bench_render(world, paths, frames=budget.frames) for _ in range(budget.repeats)]
    still = statistics.median(r["still_seconds"] for r in results)
    anim = statistics.median(r["animation_seconds"] for r in results)
    frames = results[0]["animation_frames"]
    stamp = level_stamp(RENDER_LEVEL)
    return [
        BenchRow(
            f"render still PNG, {world.name}", still, "s", extra={"repeats": budget.repeats} | stamp
        ),
        BenchRow(
            f"render {frames}-frame GIF, {world.name}",
            anim,
            "s",
            note=f"{1000 * anim / max(frames, 1):.3g} ms/frame",
            extra={"frames": frames, "repeats": budget.repeats} | stamp,
        ),
    ]


# -- the run --------------------------------------------------------------------------------------


def ratios(rows: Sequence[BenchRow]) -> dict[str, float | None]:
    """The ratios by key: the headline ones always (null when a peer is not installed)."""
    found: dict[str, float | None] = dict.fromkeys(HEADLINE_RATIOS)
    for r in rows:
        key = r.extra.get("ratio_key")
        if key:
            found[key] = r.ratio
    return found


#: The cases, in the order the table shows them.
CASES: list[Callable[[BenchBudget], list[BenchRow]]] = [
    bench_compile,
    bench_search,
    bench_training,
    bench_presets,
    bench_rrt,
    bench_rendering,
]


@dataclass
class BenchReport:
    """Every row of one ``stealthsim bench`` run, with the machine it ran on."""

    machine: dict[str, Any]
    quick: bool
    rows: list[BenchRow]
    seconds: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "machine": self.machine,
            "quick": self.quick,
            "seconds": self.seconds,
            "rows": [r.to_dict() for r in self.rows],
            "ratios": ratios(self.rows),
        }


def run_bench(quick: bool = False, progress: Callable[[str], None] | None = None) -> BenchReport:
    """Run every case of :data:`CASES` with the full or the ``--quick`` budget.

    Parameters
    ----------
    quick
        One repeat and small budgets (:data:`QUICK`): under a minute on two cores.
    progress
        Called with each case's one-line description before it runs.
    """
    budget = QUICK if quick else FULL
    machine = machine_info()
    t0 = time.perf_counter()
    rows: list[BenchRow] = []
    for case in CASES:
        if progress is not None:
            progress((case.__doc__ or case.__name__).splitlines()[0])
        rows.extend(case(budget))
    machine["load_average_end"] = load_average()
    return BenchReport(machine, quick, rows, time.perf_counter() - t0)
