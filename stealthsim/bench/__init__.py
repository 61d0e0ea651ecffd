"""The performance cases behind ``stealthsim bench``, one module per job.

* :mod:`~stealthsim.bench.timing`: rows, budgets, the one clock (:class:`Stopwatch`,
  :func:`timed`) and the machine a run happened on;
* :mod:`~stealthsim.bench.cases`: compile, exact search, RRT and rendering cases, and
  :func:`run_bench` over every case;
* :mod:`~stealthsim.bench.training`: QCON training beside a numpy loop and SB3 DQN, the presets
  and the seeds;
* :mod:`~stealthsim.bench.peers`: the optional peers, Stable-Baselines3 DQN and OMPL's RRT;
* :mod:`~stealthsim.bench.levels` and :mod:`~stealthsim.bench.synthetic`: the worlds the cases
  run on (the shipped paper levels, the synthetic 200 x 200 level, the run's cache).

Imports point one way: ``cases`` → ``training`` → ``peers`` → ``levels`` / ``timing``; nothing
outside ``stealthsim.cli`` imports this package.
"""

from __future__ import annotations

from stealthsim.bench.cases import (
    CASES,
    HEADLINE_RATIOS,
    BenchReport,
    bench_compile,
    bench_rendering,
    bench_rrt,
    bench_search,
    measure_render,
    measure_rrt_solve,
    measure_search,
    ratios,
    rrt_rows,
    run_bench,
)
from stealthsim.bench.levels import WorldCache, level_stamp, paper_level, paper_level_path
from stealthsim.bench.peers import measure_dqn, measure_ompl_rrt
from stealthsim.bench.synthetic import synthetic_level
from stealthsim.bench.timing import (
    FULL,
    QUICK,
    BenchBudget,
    BenchRow,
    Stopwatch,
    machine_info,
    median_time,
    timed,
)
from stealthsim.bench.training import (
    bench_presets,
    bench_training,
    measure_seeds,
    measure_training,
    training_rows,
)

__all__ = [
    "CASES",
    "FULL",
    "HEADLINE_RATIOS",
    "QUICK",
    "BenchBudget",
    "BenchReport",
    "BenchRow",
    "Stopwatch",
    "WorldCache",
    "bench_compile",
    "bench_presets",
    "bench_rendering",
    "bench_rrt",
    "bench_search",
    "bench_training",
    "level_stamp",
    "machine_info",
    "measure_dqn",
    "measure_ompl_rrt",
    "measure_render",
    "measure_rrt_solve",
    "measure_search",
    "measure_seeds",
    "measure_training",
    "median_time",
    "paper_level",
    "paper_level_path",
    "ratios",
    "rrt_rows",
    "run_bench",
    "synthetic_level",
    "timed",
    "training_rows",
]
