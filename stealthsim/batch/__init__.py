"""Batch runs behind ``stealthsim batch`` and ``stealthsim sweep``.

Jobs over levels × methods × seeds, where they run, the result cache, the ``expect`` verdicts and
the reports (JSON, JUnit XML).

One module per job, in the order a batch flows through them:

* :mod:`~stealthsim.batch.jobs`: :class:`LevelSpec`, :class:`Job`, :func:`plan_jobs` and
  :func:`run_job` (one method on one level, through :mod:`stealthsim.methods`);
* :mod:`~stealthsim.batch.cache`: :class:`ResultCache` and :func:`code_fingerprint`;
* :mod:`~stealthsim.batch.executors`: in this process, local processes or Dask, and
  :func:`run_jobs` (the cache in front of any of them);
* :mod:`~stealthsim.batch.expect`: the :data:`EXPECTATIONS` table and the verdicts;
* :mod:`~stealthsim.batch.reports`: :func:`run_batch`, each level's summary,
  :class:`BatchReport`, JUnit and the per-level files;
* :mod:`~stealthsim.batch.baseline`: :func:`compare_batches` (a batch against an earlier one)
  and the ``--fail-on`` rules.

Results never depend on which worker ran what or in which order results came back
(``--workers 1`` and ``--workers 8`` write identical files).
"""

from __future__ import annotations

from stealthsim.batch.baseline import (
    FIGURES,
    Comparison,
    FailRule,
    FigureChange,
    compare_batches,
    compare_levels,
    parse_fail_on,
)
from stealthsim.batch.cache import DEFAULT_CACHE_DIR, ResultCache, code_fingerprint
from stealthsim.batch.executors import (
    DaskExecutor,
    Executor,
    InProcessExecutor,
    JobStats,
    ProcessExecutor,
    default_workers,
    make_executor,
    run_jobs,
)
from stealthsim.batch.expect import (
    EXPECT_METHOD,
    EXPECTATIONS,
    SAFE_PHASE_RUNS,
    Expectation,
    Verdict,
    evaluate_expect,
    expectations_markdown,
)
from stealthsim.batch.jobs import (
    BATCH_RRT_GOAL_BIAS,
    BATCH_RRT_ITERATIONS,
    METHODS,
    Job,
    LevelSpec,
    MethodOptions,
    level_spec,
    model_blobs,
    parse_methods,
    plan_jobs,
    run_job,
)
from stealthsim.batch.reports import (
    BatchReport,
    junit_xml,
    load_levels,
    run_batch,
    summarize_level,
    write_junit,
    write_level_outputs,
)

__all__ = [
    "BATCH_RRT_GOAL_BIAS",
    "BATCH_RRT_ITERATIONS",
    "DEFAULT_CACHE_DIR",
    "EXPECTATIONS",
    "EXPECT_METHOD",
    "FIGURES",
    "METHODS",
    "SAFE_PHASE_RUNS",
    "BatchReport",
    "Comparison",
    "DaskExecutor",
    "Executor",
    "Expectation",
    "FailRule",
    "FigureChange",
    "InProcessExecutor",
    "Job",
    "JobStats",
    "LevelSpec",
    "MethodOptions",
    "ProcessExecutor",
    "ResultCache",
    "Verdict",
    "code_fingerprint",
    "compare_batches",
    "compare_levels",
    "default_workers",
    "evaluate_expect",
    "expectations_markdown",
    "junit_xml",
    "level_spec",
    "load_levels",
    "make_executor",
    "model_blobs",
    "parse_fail_on",
    "parse_methods",
    "plan_jobs",
    "run_batch",
    "run_job",
    "run_jobs",
    "summarize_level",
    "write_junit",
    "write_level_outputs",
]


# ``stealthsim.batch(paths, ...)`` is the library's call stealthsim.api.batch: one name for both
import stealthsim as _stealthsim

_stealthsim._callable_package(__name__)
