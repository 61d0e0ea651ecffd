"""The performance cases behind ``stealthsim bench``, and the run over all of them.

Each case measures one figure next to a baseline in the same run (medians of repeats), so that the
ratios mean something on whatever machine runs them: level compilation and the exact search on a
synthetic 200 x 200, 10-enemy, 2,000-step level; QCON training on a paper level beside a plain
numpy loop of the same maths and beside Stable-Baselines3 DQN (:mod:`stealthsim.bench.training`);
the space-time RRT beside OMPL's RRT planning through the same validity checker; and rendering.
A case is a plain function of a :class:`~stealthsim.bench.timing.BenchBudget` and the run's
:class:`~stealthsim.bench.levels.WorldCache` returning
:class:`~stealthsim.bench.timing.BenchRow` lists; :func:`run_bench` runs them all and
``stealthsim.cli.bench`` prints the result. Nothing here prints.
"""

from __future__ import annotations

import statistics
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from stealthsim.bench.levels import RENDER_LEVEL, RRT_LEVEL, WorldCache, level_stamp, paper_level
from stealthsim.bench.peers import measure_ompl_rrt
from stealthsim.bench.synthetic import synthetic_level
from stealthsim.bench.timing import (
    FULL,
    QUICK,
    BenchBudget,
    BenchRow,
    Stopwatch,
    load_average,
    machine_info,
    median_time,
    timed,
)
from stealthsim.bench.training import bench_presets, bench_training
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: The ratios every report carries (``None`` when the peer is not installed).
HEADLINE_RATIOS = (
    "qcon_single_over_dqn",
    "qcon_vector_over_dqn",
    "rrt_over_ompl",
    "player_over_paper",
    "seeds2_over_seeds1",
)

#: One case: rows measured with a budget, sharing compiled worlds through the run's cache.
Case = Callable[[BenchBudget, WorldCache], list[BenchRow]]


# -- compile and exact search ---------------------------------------------------------------------


def bench_compile(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """Compile the 200 x 200, 10-enemy, 2,000-step level (target < 2 s).

    The world of the last repeat goes into ``worlds`` under ``("synthetic", horizon)``, where
    :func:`bench_search` finds it.
    """
    from stealthsim.world import compile_level

    compile_level(synthetic_level(horizon=20))  # warm-up: imports, compiled kernels
    level = synthetic_level(horizon=budget.horizon)
    seconds, world = timed(lambda: compile_level(level), repeats=budget.repeats)
    if worlds is not None:
        worlds.put(("synthetic", budget.horizon), world)
    return [
        BenchRow(
            f"compile 200x200, 10 enemies, T={level.horizon}",
            seconds,
            "s",
            target="< 2 s",
            extra={"repeats": budget.repeats},
        )
    ]


def measure_search(world: World, repeats: int = 3) -> dict[str, Any]:
    """Time the exact search (forward wavefront + backtrack) and the safe-region backward pass.

    Returns
    -------
    dict
        ``seconds`` (forward search and backtrack), ``safe_region_seconds``, ``solvable``,
        ``optimal_steps``, ``explored_steps``, ``states_per_second`` (heading × cell × step states
        swept per second by the forward pass), ``width``, ``height``, ``horizon``, ``repeats``.
    """
    from stealthsim.planners.search import plan_optimal, safe_region

    seconds, result = timed(lambda: plan_optimal(world), repeats)
    safe_seconds = median_time(lambda: safe_region(world), repeats)
    states = 4 * world.width * world.height * max(result.explored_steps, 1)
    return {
        "seconds": seconds,
        "safe_region_seconds": safe_seconds,
        "solvable": result.solvable,
        "optimal_steps": result.optimal_steps,
        "explored_steps": result.explored_steps,
        "states_per_second": states / seconds if seconds > 0 else None,
        "width": world.width,
        "height": world.height,
        "horizon": world.horizon,
        "repeats": repeats,
    }


def bench_search(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """Exact space-time search on the compiled 200 x 200 level (target < 1 s).

    Plans on the world :func:`bench_compile` left in ``worlds`` (and removes it from there), or
    compiles the level when there is none.
    """
    from stealthsim.world import compile_level

    def build() -> World:
        return compile_level(synthetic_level(horizon=budget.horizon))

    world = (worlds or WorldCache()).take(("synthetic", budget.horizon), build)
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
        with Stopwatch() as clock:
            grown = plan_rrt(world, full, rng=np.random.default_rng(s))
        times.append(clock.seconds)
        nodes.append(grown.n_nodes)
    solve_times, solve_iters, solved = [], [], 0
    for s in range(seed, seed + runs):
        with Stopwatch() as clock:
            result = plan_rrt(world, RrtConfig(), rng=np.random.default_rng(s))
        solve_times.append(clock.seconds)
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


def bench_rrt(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """Space-time RRT on a paper map beside OMPL's RRT through the same validity checker."""
    world = paper_level(RRT_LEVEL)
    ours = measure_rrt_solve(world, runs=budget.rrt_runs, iterations=budget.rrt_iterations)
    ompl = measure_ompl_rrt(world, runs=budget.rrt_runs, timeout=budget.ompl_timeout)
    rows = rrt_rows(ours, ompl, world.name)
    for row in rows:
        row.extra |= level_stamp(RRT_LEVEL)
    return rows


# -- rendering ------------------------------------------------------------------------------------


def measure_render(
    world: World, trajectories: Sequence[Trajectory] = (), frames: int = 300
) -> dict[str, Any]:
    """Seconds to render and save one still (PNG) and a ``frames``-step GIF of ``world``.

    The still is :func:`~stealthsim.render.render_level` then
    :func:`~stealthsim.render.save_figure`; the film is :func:`~stealthsim.render.animate` over
    steps ``0 .. frames - 1``; both with ``trajectories`` drawn, into a temporary folder.

    Returns
    -------
    dict
        ``still_seconds``, ``animation_seconds``, ``animation_frames``, ``seconds_per_frame``,
        ``width``, ``height``, ``horizon``, ``enemies``.
    """
    from stealthsim.render import animate, render_level, save_figure

    with tempfile.TemporaryDirectory(prefix="stealthsim-bench-") as tmp:
        with Stopwatch() as still:
            fig = render_level(world, trajectories=trajectories)
            save_figure(fig, Path(tmp) / "still.png")
        with Stopwatch() as film:
            result = animate(world, Path(tmp) / "anim.gif", trajectories, t0=0, t1=frames - 1)
    return {
        "still_seconds": still.seconds,
        "animation_seconds": film.seconds,
        "animation_frames": result.frames,
        "seconds_per_frame": film.seconds / max(result.frames, 1),
        "width": world.width,
        "height": world.height,
        "horizon": world.horizon,
        "enemies": world.n_enemies,
    }


def bench_rendering(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """Render a paper level with its optimal path: a still (PNG) and an animation (GIF)."""
    from stealthsim.planners.search import plan_optimal

    world = paper_level(RENDER_LEVEL)
    paths = [plan_optimal(world).to_trajectory(world.name)]
    measure_render(world, paths, frames=5)  # warm-up: matplotlib imports, fonts
    results = [measure_render(world, paths, frames=budget.frames) for _ in range(budget.repeats)]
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


# -- the first-time player -----------------------------------------------------------------------

#: The first-time player's level: generated (seed 0, level 0, a hall), 60 x 40 cells.
FIRSTTIME_SIZE = (60, 40)


def bench_firsttime(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """The first-time player: one run on a generated 60 x 40 level (target < 1 s a run).

    The run re-plans every step (observe, remember, predict, a 32-step space-time search); a
    warm-up run first loads the compiled kernels. The row is the median over ``repeats`` entry
    phases spread over the enemies' cycle (each run from an empty sight-line cache), the note
    the slowest.
    """
    from stealthsim.agent.firsttime import play
    from stealthsim.agent.replay import entry_phases
    from stealthsim.generate import GenerateOptions, generate_level
    from stealthsim.world import compile_level

    options = GenerateOptions(seed=0, style="hall", size=FIRSTTIME_SIZE)
    world = compile_level(generate_level(0, options).level)
    play(world, 0, max_steps=20)  # warm-up: compiled kernels
    times, steps = [], []
    for phase in entry_phases(world, max(budget.repeats, 3)):
        with Stopwatch() as clock:
            run = play(world, int(phase)).trajectory
        times.append(clock.seconds)
        steps.append(run.steps)
    width, height = FIRSTTIME_SIZE
    return [
        BenchRow(
            f"first-time player, one run, {width}x{height}",
            statistics.median(times),
            "s",
            target="< 1 s",
            note=f"slowest {max(times):.3g} s; {min(steps)}-{max(steps)} steps a run",
            extra={"runs": len(times), "steps": steps, "seconds": times, "level": world.name},
        )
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
CASES: list[Case] = [
    bench_compile,
    bench_search,
    bench_training,
    bench_presets,
    bench_rrt,
    bench_rendering,
    bench_firsttime,
]


@dataclass
class BenchReport:
    """Every row of one ``stealthsim bench`` run, with the machine it ran on."""

    machine: dict[str, Any]
    quick: bool
    rows: list[BenchRow]
    seconds: float

    def to_dict(self) -> dict[str, Any]:
        """The report as the JSON of ``stealthsim bench --json``, with :func:`ratios` by key."""
        return {
            "machine": self.machine,
            "quick": self.quick,
            "seconds": self.seconds,
            "rows": [r.to_dict() | {"verdict": r.verdict(self.quick)} for r in self.rows],
            "missed": [r.case for r in self.rows if r.verdict(self.quick) == "missed"],
            "ratios": ratios(self.rows),
        }


def run_bench(quick: bool = False, progress: Callable[[str], None] | None = None) -> BenchReport:
    """Run every case of :data:`CASES` with the full or the ``--quick`` budget.

    Parameters
    ----------
    quick
        One repeat and small budgets (:data:`~stealthsim.bench.timing.QUICK`): about a minute on
        two cores (most of it process start-up and JIT compilation).
    progress
        Called with each case's one-line description before it runs.

    Returns
    -------
    BenchReport
        Every case's rows, the machine (with the load average at the end) and the run's seconds.
    """
    budget = QUICK if quick else FULL
    machine = machine_info()
    worlds = WorldCache()
    rows: list[BenchRow] = []
    with Stopwatch() as clock:
        for case in CASES:
            if progress is not None:
                progress((case.__doc__ or case.__name__).splitlines()[0])
            rows.extend(case(budget, worlds))
        machine["load_average_end"] = load_average()
    return BenchReport(machine, quick, rows, clock.seconds)
