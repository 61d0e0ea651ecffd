"""Batch runs: jobs over levels × methods × seeds, the executors that run them, the result cache,
the ``expect`` verdicts and the reports (JSON, JUnit XML) behind ``stealthsim batch`` and
``stealthsim sweep``.

A :class:`Job` is one method on one level with one seed: the exact search once per level, one RRT
run per seed (seeds ``0 .. runs-1``), the QCON greedy replays once per level and trained model (a
training folder holds one model per training seed; a model's runs differ by entry phase). A job
carries the level as canonical plain data, never a compiled world: the world is compiled inside
the job, on whichever process or machine runs it (and kept for the next job of the same level
there), so a job is a few kilobytes to ship and the expensive part scales out. Jobs are
independent and idempotent: :func:`run_job` is a pure function of the job, so a job lost with its
worker is simply run again, and results never depend on which worker ran what or in which order
they came back (``--workers 1`` and ``--workers 8`` write identical files).

Every executor has the same one-method interface, :meth:`Executor.imap`: in this process
(:class:`InProcessExecutor`, one worker), local processes (:class:`ProcessExecutor`, a
``concurrent.futures.ProcessPoolExecutor``) or a Dask cluster (:class:`DaskExecutor`, an existing
scheduler or a ``LocalCluster``). :func:`run_jobs` adds the cache in front of any of them: a job's
result is stored under the hash of the level's canonical data (without ``expect``, so editing a
difficulty band re-checks without re-running), the method's options, the seed and the stealthsim
version, so re-running a batch after editing one level runs only that level's jobs.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

import stealthsim
from stealthsim.errors import LevelError, Problem, StealthsimError
from stealthsim.io import read_json, write_json, write_text
from stealthsim.level.files import find_level_files
from stealthsim.level.loader import LevelSource, read_source
from stealthsim.level.schema import Level

__all__ = [
    "METHODS",
    "BatchReport",
    "DaskExecutor",
    "Executor",
    "InProcessExecutor",
    "Job",
    "LevelSpec",
    "MethodOptions",
    "ProcessExecutor",
    "ResultCache",
    "Verdict",
    "default_workers",
    "evaluate_expect",
    "junit_xml",
    "level_spec",
    "load_levels",
    "make_executor",
    "model_blobs",
    "parse_methods",
    "plan_jobs",
    "run_batch",
    "run_job",
    "run_jobs",
    "summarize_level",
    "write_level_outputs",
]

#: Every method a batch can run, in report order.
METHODS = ("optimal", "rrt", "qcon")
#: Bumped when the shape of a job's result changes, so old cache entries are not reused.
RESULT_FORMAT = 2
#: Entry phases at which the exact search judges whether the start is safe (``expect.safe_phases``).
SAFE_PHASE_RUNS = 10
#: Default cache folder (relative to the current directory).
DEFAULT_CACHE_DIR = ".stealthsim-cache"
#: Compiled worlds each process keeps for the next job of the same level.
_WORLDS_KEPT = 2
#: Loaded QCON models each process keeps (a training folder's seeds take turns).
_MODELS_KEPT = 8
#: Imported once by the forkserver, so every local worker starts with them (a missing one is
#: skipped by multiprocessing).
_PRELOAD = (
    "stealthsim.batch",
    "stealthsim.world",
    "stealthsim.planners",
    "stealthsim.metrics",
    "stealthsim.agent",
)


# -- what to run ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class MethodOptions:
    """How each method runs; the fields a method reads are part of its jobs' cache keys."""

    runs: int = 10
    """RRT runs per level (seeds ``0 .. runs-1``) and QCON greedy replays per level."""
    rrt_iterations: int = 20_000
    """Samples per RRT run (the RRT's own default)."""
    rrt_goal_bias: float = 0.1
    """Probability of an RRT sample in the goal area."""
    model_sha256: str = ""
    """SHA-256 of the QCON model file, or of the models' hashes for a training folder of several
    seeds (each model's bytes travel with its QCON jobs and key them)."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        if self.runs < 1:
            raise StealthsimError(f"--runs must be at least 1, got {self.runs}")
        if self.rrt_iterations < 1:
            raise StealthsimError(f"--rrt-iterations must be at least 1, got {self.rrt_iterations}")
        if not 0.0 <= self.rrt_goal_bias <= 1.0:
            raise StealthsimError(f"RRT goal bias must be within [0, 1], got {self.rrt_goal_bias}")

    def for_method(self, method: str) -> dict[str, Any]:
        """The options ``method`` depends on (what its cache key hashes)."""
        if method == "rrt":
            return {"iterations": self.rrt_iterations, "goal_bias": self.rrt_goal_bias}
        if method == "qcon":
            return {"runs": self.runs}  # and the job's own model (see Job.key)
        return {}


def parse_methods(text: str | Sequence[str], has_model: bool = False) -> tuple[str, ...]:
    """``"optimal,rrt"`` -> ``("optimal", "rrt")`` in report order; ``"auto"`` picks the defaults.

    ``auto`` (the default) is ``optimal`` and ``rrt``, plus ``qcon`` when a model is given. QCON
    without a model is refused rather than trained on the spot: training belongs in its own step
    (``stealthsim train``), so a CI run stays fast and every batch over the same levels sees the
    same agent.
    """
    items = [text] if isinstance(text, str) else list(text)
    names = [n.strip().lower() for item in items for n in item.split(",") if n.strip()]
    if not names or names == ["auto"]:
        return ("optimal", "rrt", "qcon") if has_model else ("optimal", "rrt")
    unknown = [n for n in names if n not in METHODS]
    if unknown:
        raise StealthsimError(
            f"--methods: unknown method {unknown[0]!r} (choose from {', '.join(METHODS)})"
        )
    if "qcon" in names and not has_model:
        raise StealthsimError(
            "--methods qcon needs --model MODEL.npz or a training folder "
            "(train one first: stealthsim train levels/train/*.yaml --out runs/agent)"
        )
    return tuple(m for m in METHODS if m in names)


@dataclass(frozen=True)
class LevelSpec:
    """A validated level as a job carries it: canonical plain data, and where it came from.

    Attributes
    ----------
    file
        The level file (for derived sweep levels, the file they were derived from).
    label
        The name reports use: the file's path relative to the batch folder (``paper/fig6.yaml``)
        or the derived level's name.
    name
        The level's ``name`` (what its trajectories are labelled with).
    data
        The level with every default filled in and ``expect`` removed, by YAML key; what the job
        compiles and what the cache key hashes.
    expect
        The ``expect`` block as plain data (``None`` when absent).
    expect_lines
        The file's line of each ``expect`` entry (verdicts point there).
    """

    file: str
    label: str
    name: str
    data: dict[str, Any]
    expect: dict[str, Any] | None = None
    expect_lines: dict[str, int] = field(default_factory=dict)

    @property
    def key(self) -> str:
        """SHA-256 of the canonical level data (the level part of every cache key)."""
        return _hash(self.data)


def level_spec(
    level: Level, file: str, label: str | None = None, source: LevelSource | None = None
) -> LevelSpec:
    """The :class:`LevelSpec` of a validated level (``source`` gives the lines of ``expect``)."""
    data = level.model_dump(mode="json", by_alias=True, exclude={"expect"}, exclude_none=True)
    expect = (
        level.expect.model_dump(mode="json", exclude_none=True)
        if level.expect is not None
        else None
    )
    lines = {k: source.line_of(("expect", k)) for k in expect or {}} if source else {}
    return LevelSpec(file, label or file, level.name, data, expect, lines)


@dataclass(frozen=True)
class Job:
    """One method on one level with one seed (``None`` for methods without one).

    For QCON the seed is the model's index in the training folder (its models in seed order).
    """

    level: LevelSpec
    method: str
    seed: int | None
    options: MethodOptions
    model: bytes | None = field(default=None, repr=False)
    version: str = stealthsim.__version__
    code: str = field(default_factory=lambda: code_fingerprint())

    @property
    def key(self) -> str:
        """The cache key: level data, method, its options, seed, stealthsim version and code."""
        return _hash(
            {
                "format": RESULT_FORMAT,
                "stealthsim": self.version,
                "code": self.code,
                "level": self.level.key,
                "method": self.method,
                "seed": self.seed,
                "options": self.options.for_method(self.method),
                "model": _model_hash(self.model),
            }
        )

    def describe(self) -> str:
        what = "model" if self.method == "qcon" else "seed"
        seed = "" if self.seed is None else f" {what} {self.seed}"
        return f"{self.level.label} {self.method}{seed}"


def _model_hash(model: bytes | None) -> str | None:
    return None if model is None else hashlib.sha256(model).hexdigest()


def model_blobs(model: bytes | Sequence[bytes] | None) -> list[bytes]:
    """The QCON models' bytes as a list: one file's bytes, or every seed's of a training folder."""
    if model is None:
        return []
    if isinstance(model, (bytes, bytearray)):
        return [bytes(model)]
    return [bytes(m) for m in model]


def plan_jobs(
    levels: Iterable[LevelSpec],
    methods: Sequence[str],
    options: MethodOptions,
    model: bytes | Sequence[bytes] | None = None,
) -> list[Job]:
    """Every job of a batch, level by level in ``methods`` order (the order results are reported).

    The exact search is one job per level, the RRT one job per seed ``0 .. runs-1``, QCON one job
    per level and model running ``runs`` greedy replays (with the model's bytes, so a worker
    needs no shared file system). ``model`` is one model file's bytes or a list of them (the
    seeds of a training folder, in seed order).
    """
    blobs = model_blobs(model)
    jobs: list[Job] = []
    for spec in levels:
        for method in methods:
            if method == "optimal":
                jobs.append(Job(spec, "optimal", None, options))
            elif method == "rrt":
                jobs.extend(Job(spec, "rrt", seed, options) for seed in range(options.runs))
            elif method == "qcon":
                if not blobs:
                    raise StealthsimError("--methods qcon needs --model MODEL.npz")
                jobs.extend(
                    Job(spec, "qcon", i, options, model=blob) for i, blob in enumerate(blobs)
                )
            else:
                raise StealthsimError(f"unknown method {method!r}")
    return jobs


# -- running one job (on a worker) ---------------------------------------------------------------
_worlds: dict[str, Any] = {}
_models: dict[str, Any] = {}


def run_job(job: Job) -> dict[str, Any]:
    """Run one job and return its result as plain JSON data (what the cache stores).

    The world is compiled here, on the worker, and kept for the next job of the same level.

    Returns
    -------
    dict
        ``method``, ``seed``, ``trajectories`` (trajectory JSON), ``metrics`` (one summary per
        trajectory); for the exact search ``solvable``, ``optimal_steps``, ``explored_steps`` and
        ``entry_safe`` (whether the start is safe at each of :data:`SAFE_PHASE_RUNS` entry
        phases); for QCON ``model_seed`` (the model's training seed) and ``entry_safe`` at the
        replays' entry phases.
    """
    if job.version != stealthsim.__version__:
        raise StealthsimError(
            f"this worker runs stealthsim {stealthsim.__version__}, the batch was planned with "
            f"{job.version}: install the same stealthsim on every worker"
        )
    world = _world(job.level)
    out: dict[str, Any] = {"method": job.method, "seed": job.seed}
    if job.method == "optimal":
        from stealthsim.planners.search import plan_optimal

        result = plan_optimal(world)
        trajectories = [result.to_trajectory(world.name)]
        out.update(
            solvable=bool(result.solvable),
            optimal_steps=None if result.optimal_steps is None else int(result.optimal_steps),
            explored_steps=int(result.explored_steps),
            entry_safe=_entry_safe(world, SAFE_PHASE_RUNS),
        )
    elif job.method == "rrt":
        from stealthsim.planners.rrt import RrtConfig, rrt_trajectories

        config = RrtConfig(
            iterations=job.options.rrt_iterations, goal_bias=job.options.rrt_goal_bias
        )
        trajectories = rrt_trajectories(world, 1, seed=int(job.seed or 0), config=config)
    elif job.method == "qcon":
        from stealthsim.agent import simulate

        model = _model(job)
        trajectories = list(simulate(model, world, runs=job.options.runs))
        for t in trajectories:
            t.extra["seed"] = int(model.config.seed)
        out.update(
            model_seed=int(model.config.seed),
            entry_safe=_entry_safe(world, job.options.runs),
        )
    else:
        raise StealthsimError(f"unknown method {job.method!r}")
    from stealthsim.metrics import summarize

    out["trajectories"] = [_jsonable(t.to_dict()) for t in trajectories]
    out["metrics"] = [_numbers(summarize(t, world)) for t in trajectories]
    out["code"] = code_fingerprint()  # checked (and removed) by run_jobs
    return out


def _entry_safe(world: Any, runs: int) -> list[bool]:
    """Whether the start is safe at each of ``runs`` entry phases (the replays' phases)."""
    from stealthsim.agent.replay import entry_phases
    from stealthsim.planners.search import entry_safety

    return [bool(s) for s in entry_safety(world, entry_phases(world, runs))]


@functools.cache
def code_fingerprint() -> str:
    """SHA-256 over stealthsim's own source files (the command-line layer excepted).

    Part of every cache key, so results computed by other code are never reused, even between
    development builds that share a version number. Workers report theirs with each result; a
    result computed by other code than the batch was planned with is used but not cached, and
    counted (:attr:`JobStats.foreign`) so the command line can say so.
    """
    root = Path(stealthsim.__file__).parent
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        if rel.startswith("cli/"):
            continue
        digest.update(rel.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def _world(spec: LevelSpec) -> Any:
    key = spec.key
    world = _worlds.get(key)
    if world is None:
        from stealthsim.world import compile_level

        level = Level.model_validate(spec.data)
        world = compile_level(level)
        world.meta["source"] = spec.file
        world.meta["source_sha256"] = key
        while len(_worlds) >= _WORLDS_KEPT:
            _worlds.pop(next(iter(_worlds)))
        _worlds[key] = world
    return world


def _model(job: Job) -> Any:
    sha = hashlib.sha256(job.model or b"").hexdigest()
    model = _models.get(sha)
    if model is None:
        from stealthsim.agent import QconModel

        if job.model is None:
            raise StealthsimError("a QCON job needs the model's bytes")
        # The model travels as bytes (workers may not share a file system); load it from a
        # private temporary file so QconModel.load stays the one way models are read.
        with tempfile.TemporaryDirectory(prefix="stealthsim-model-") as tmp:
            path = Path(tmp) / "model.npz"
            path.write_bytes(job.model)
            model = QconModel.load(path)
        while len(_models) >= _MODELS_KEPT:
            _models.pop(next(iter(_models)))
        _models[sha] = model
    return model


# -- executors -----------------------------------------------------------------------------------
class Executor(Protocol):
    """Runs a function over items somewhere; yields ``(index, result)`` as results arrive."""

    description: str

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        """Yield ``(i, fn(items[i]))`` for every item, in completion order."""
        ...

    def close(self) -> None:
        """Release processes and connections."""
        ...


class InProcessExecutor:
    """Runs jobs one after the other in this process (``--workers 1``)."""

    description = "1 worker (this process)"

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        for i, item in enumerate(items):
            yield i, fn(item)

    def close(self) -> None:
        pass

    def __enter__(self) -> InProcessExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class ProcessExecutor:
    """Runs jobs in ``workers`` local processes (``concurrent.futures.ProcessPoolExecutor``).

    Workers are forked from a ``forkserver`` that has imported stealthsim once (never from this
    process, which may run a progress-bar thread); on platforms without it they are spawned.
    """

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise StealthsimError(f"--workers must be at least 1, got {workers}")
        self.workers = workers
        self.description = f"{workers} local processes"

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        if not items:
            return
        methods = multiprocessing.get_all_start_methods()
        ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        if ctx.get_start_method() == "forkserver":
            ctx.set_forkserver_preload(list(_PRELOAD))
        pool = ProcessPoolExecutor(max_workers=min(self.workers, len(items)), mp_context=ctx)
        try:
            futures = {pool.submit(fn, item): i for i, item in enumerate(items)}
            for future in as_completed(futures):
                yield futures[future], future.result()
        finally:
            pool.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        pass

    def __enter__(self) -> ProcessExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class DaskExecutor:
    """Runs jobs on a Dask distributed cluster (the optional extra ``stealthsim[dask]``).

    Parameters
    ----------
    address
        A scheduler address (``tcp://host:8786``), or ``"local"`` to start a ``LocalCluster`` of
        ``workers`` single-threaded worker processes on this machine.
    workers
        Worker processes of the local cluster (default: the CPU count); ignored for a remote one.
    client
        An existing ``dask.distributed.Client`` to use instead (it is not closed afterwards).
    timeout
        How long to try to reach a remote scheduler.

    Every job is submitted under its cache key, so a job whose worker is lost is re-run by the
    scheduler on another worker (Dask's own retry of tasks from dead workers), and two batches
    submitting the same job share one run.
    """

    def __init__(
        self,
        address: str | None = None,
        workers: int | None = None,
        client: Any = None,
        timeout: str = "15s",
    ) -> None:
        self._cluster = None
        self._own_client = client is None
        if client is None:
            try:
                from dask.distributed import Client, LocalCluster
            except ImportError:
                raise StealthsimError(
                    "--scheduler needs Dask: pip install 'stealthsim[dask]'"
                ) from None
            if address == "local":
                import logging

                self._cluster = LocalCluster(
                    n_workers=workers or default_workers(),
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=":0",
                    silence_logs=logging.ERROR,
                )
                client = Client(self._cluster)
            else:
                try:
                    client = Client(address, timeout=timeout)
                except (OSError, TimeoutError, ValueError) as exc:
                    reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                    raise StealthsimError(
                        f"--scheduler {address}: cannot reach a Dask scheduler ({reason})"
                    ) from None
        self.client = client
        n = len(client.scheduler_info().get("workers", {}))
        where = "local cluster" if self._cluster is not None else str(address or "cluster")
        self.description = f"Dask {where}, {n} workers"

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        from dask.distributed import as_completed

        futures = [
            self.client.submit(fn, item, key=f"stealthsim-{_item_key(item, i)}", pure=False)
            for i, item in enumerate(items)
        ]
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for future in as_completed(futures):
                yield index[future.key], future.result()
        finally:
            for f in futures:
                f.release()

    def close(self) -> None:
        if self._own_client:
            self.client.close()
        if self._cluster is not None:
            self._cluster.close()

    def __enter__(self) -> DaskExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _item_key(item: Any, i: int) -> str:
    key = getattr(item, "key", None)
    return str(key) if key is not None else f"item-{i}"


def default_workers() -> int:
    """The CPU count available to this process."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def make_executor(workers: int | None = None, scheduler: str | None = None) -> Executor:
    """The executor for ``--workers`` / ``--scheduler`` (use it as a context manager)."""
    if scheduler:
        return DaskExecutor(scheduler, workers=workers)
    n = default_workers() if workers is None else workers
    if n < 1:
        raise StealthsimError(f"--workers must be at least 1, got {n}")
    return InProcessExecutor() if n == 1 else ProcessExecutor(n)


# -- the cache -----------------------------------------------------------------------------------
class ResultCache:
    """Job results on disk, one JSON file per cache key (written atomically).

    A missing, unreadable or mismatched entry is a miss, never an error: the job just runs again.
    """

    def __init__(self, root: str | os.PathLike[str] = DEFAULT_CACHE_DIR) -> None:
        self.root = Path(root)

    def path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        path = self.path(key)
        if not path.is_file():
            return None
        try:
            entry = read_json(path)
        except StealthsimError:
            return None
        if not isinstance(entry, dict) or entry.get("key") != key:
            return None
        result = entry.get("result")
        return result if isinstance(result, dict) else None

    def put(self, key: str, result: dict[str, Any]) -> None:
        write_json(self.path(key), {"key": key, "result": result}, indent=None)


@dataclass
class JobStats:
    """How many jobs a run had, ran and took from the cache, and which ones ran."""

    total: int = 0
    cached: int = 0
    run: list[Job] = field(default_factory=list)
    foreign: int = 0
    """Jobs run by workers whose stealthsim code differs from this process's (not cached)."""


def run_jobs(
    jobs: Sequence[Job],
    executor: Executor,
    cache: ResultCache | None = None,
    progress: Callable[[Job, bool], None] | None = None,
) -> tuple[list[dict[str, Any]], JobStats]:
    """Results of every job, in job order: from the cache, else run through ``executor``.

    Parameters
    ----------
    jobs
        The jobs (see :func:`plan_jobs`). Jobs with the same key run once.
    executor
        Where to run the jobs that are not cached.
    cache
        ``None`` runs everything (``--no-cache``) and stores nothing.
    progress
        Called once per job as it completes, with ``cached=True`` for cache hits.

    Returns
    -------
    results, stats
        ``results[i]`` belongs to ``jobs[i]``.
    """
    results: list[dict[str, Any] | None] = [None] * len(jobs)
    stats = JobStats(total=len(jobs))
    pending: dict[str, list[int]] = {}
    for i, job in enumerate(jobs):
        key = job.key
        hit = cache.get(key) if cache is not None else None
        if hit is not None:
            results[i] = hit
            stats.cached += 1
            if progress:
                progress(job, True)
        else:
            pending.setdefault(key, []).append(i)
    todo = [jobs[idx[0]] for idx in pending.values()]
    stats.run = list(todo)
    for n, result in executor.imap(run_job, todo):
        job = todo[n]
        worker_code = result.pop("code", None)
        if worker_code != job.code:
            stats.foreign += 1
        elif cache is not None:
            cache.put(job.key, result)
        for i in pending[job.key]:
            results[i] = result
            if progress:
                progress(jobs[i], False)
    missing = [jobs[i].describe() for i, r in enumerate(results) if r is None]
    if missing:  # pragma: no cover - every executor yields every item or raises
        raise RuntimeError(f"jobs without a result: {missing[:3]}")
    return results, stats  # type: ignore[return-value]


# -- results per level ---------------------------------------------------------------------------
def summarize_level(spec: LevelSpec, results: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One level's results: each method's summary (runs, success rate, mean steps, mean metrics).

    ``results`` are the job results of this level (any methods, any order); RRT runs are put in
    seed order. Mean steps and mean metrics are over the successful runs (a failed RRT run has no
    path to measure); ``None`` when there were none.
    """
    by_method: dict[str, list[dict[str, Any]]] = {}
    for r in results:
        by_method.setdefault(r["method"], []).append(r)
    methods: dict[str, Any] = {}
    for method in METHODS:
        rs = by_method.get(method)
        if not rs:
            continue
        rs = sorted(rs, key=lambda r: -1 if r["seed"] is None else r["seed"])
        trajectories = [t for r in rs for t in r["trajectories"]]
        metrics = [m for r in rs for m in r["metrics"]]
        summary = _aggregate(trajectories, metrics)
        if method == "optimal":
            summary = {
                "solvable": rs[0]["solvable"],
                "optimal_steps": rs[0]["optimal_steps"],
                "explored_steps": rs[0]["explored_steps"],
                **summary,
            }
            if rs[0].get("entry_safe") is not None:
                safe = [bool(x) for x in rs[0]["entry_safe"]]
                summary["entry_safe"] = safe
                summary["safe_phase_share"] = _round(sum(safe) / len(safe)) if safe else None
        elif method == "rrt":
            summary["seeds"] = [r["seed"] for r in rs]
        elif method == "qcon":
            from stealthsim.intervals import success_summary

            outcomes = [[bool(t["success"]) for t in r["trajectories"]] for r in rs]
            summary["model_seeds"] = [r.get("model_seed") for r in rs]
            summary["success"] = success_summary(outcomes, rs[0].get("entry_safe"))
            # the mean over seeds and phases (every model has the same entry phases)
            summary["success_rate"] = summary["success"]["success_rate"]
        methods[method] = summary
    opt = methods.get("optimal", {})
    qcon = methods.get("qcon", {})
    return {
        "level": spec.name,
        "file": spec.label,
        "source": spec.file,
        "key": spec.key,
        "solvable": opt.get("solvable"),
        "optimal_steps": opt.get("optimal_steps"),
        "safe_phase_share": opt.get("safe_phase_share"),
        "rrt_success": methods.get("rrt", {}).get("success_rate"),
        "qcon_success": qcon.get("success_rate"),
        "qcon_interval": qcon["success"]["interval"] if "success" in qcon else None,
        "methods": methods,
    }


def _aggregate(trajectories: list[dict[str, Any]], metrics: list[dict[str, Any]]) -> dict[str, Any]:
    runs = len(trajectories)
    ok = [i for i, t in enumerate(trajectories) if t["success"]]
    reasons: dict[str, int] = {}
    for t in trajectories:
        reasons[t["reason"]] = reasons.get(t["reason"], 0) + 1
    keys: list[str] = []
    for m in metrics:
        keys.extend(k for k in m if k not in keys)
    means: dict[str, float | None] = {}
    for k in keys:
        values = [metrics[i][k] for i in ok if i < len(metrics) and metrics[i].get(k) is not None]
        means[k] = _round(sum(values) / len(values)) if values else None
    return {
        "runs": runs,
        "successes": len(ok),
        "success_rate": _round(len(ok) / runs) if runs else None,
        "mean_steps": _round(sum(trajectories[i]["steps"] for i in ok) / len(ok)) if ok else None,
        "reasons": dict(sorted(reasons.items())),
        "metrics": means,
    }


# -- expectations --------------------------------------------------------------------------------
@dataclass(frozen=True)
class Verdict:
    """One ``expect`` entry of one level, checked.

    ``status`` is ``pass``, ``fail`` or ``skip`` (the method that measures it was not run).
    """

    level: str
    file: str
    name: str
    expected: str
    measured: Any
    status: str
    message: str
    source: str = ""
    line: int = 0

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def __str__(self) -> str:
        """``FILE:LINE: message``, pointing at the ``expect`` entry."""
        where = f"{self.source or self.file}:{self.line}" if self.line else self.source or self.file
        return f"{where}: {self.message}"


#: Which method measures each expectation (``safe_phases``: the share of the
#: :data:`SAFE_PHASE_RUNS` entry phases at which the exact search reaches the goal unseen).
EXPECT_METHOD = {
    "solvable": "optimal",
    "optimal_steps": "optimal",
    "safe_phases": "optimal",
    "rrt_success": "rrt",
    "agent_success": "qcon",
}
_EPS = 1e-9


def evaluate_expect(
    expect: dict[str, Any] | None,
    result: dict[str, Any],
    lines: dict[str, int] | None = None,
) -> list[Verdict]:
    """Check a level's ``expect`` block against its results (see :func:`summarize_level`).

    ``lines`` (the file's line of each entry) lets every verdict print as ``FILE:LINE: message``.
    """
    verdicts: list[Verdict] = []
    level, file = result["level"], result["file"]
    source = result.get("source", file)
    lines = lines or {}
    for name in EXPECT_METHOD:
        if not expect or expect.get(name) is None:
            continue
        want = expect[name]
        method = EXPECT_METHOD[name]
        expected = str(want).lower() if name == "solvable" else _bound_text(want)
        if method not in result["methods"]:
            verdicts.append(
                Verdict(
                    level, file, name, expected, None, "skip",
                    f"{name}: not measured ({method} was not run"
                    + (": pass --model" if method == "qcon" else "")
                    + ")",
                    source, lines.get(name, 0),
                )
            )  # fmt: skip
            continue
        if name == "solvable":
            got = result["solvable"]
            ok = got == want
            text = f"solvable = {str(got).lower()}, expected {expected}"
        else:
            got = {
                "optimal_steps": result["optimal_steps"],
                "safe_phases": result.get("safe_phase_share"),
                "rrt_success": result["rrt_success"],
                "agent_success": result["qcon_success"],
            }[name]
            lo, hi = want.get("min"), want.get("max")
            if got is None:
                ok = False
                why = "the level is unsolvable" if name == "optimal_steps" else "no result"
                text = f"{name}: not measured ({why}), expected {expected}"
            else:
                ok = (lo is None or got >= lo - _EPS) and (hi is None or got <= hi + _EPS)
                text = f"{name} = {_fmt(got)}, expected {expected}"
        status = "pass" if ok else "fail"
        verdicts.append(
            Verdict(level, file, name, expected, got, status, text, source, lines.get(name, 0))
        )
    return verdicts


def _bound_text(bound: dict[str, Any]) -> str:
    lo, hi = bound.get("min"), bound.get("max")
    if lo is not None and hi is not None:
        return f"within [{_fmt(lo)}, {_fmt(hi)}]"
    return f">= {_fmt(lo)}" if lo is not None else f"<= {_fmt(hi)}"


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


# -- a whole batch -------------------------------------------------------------------------------
@dataclass
class BatchReport:
    """Everything a batch found: invalid files, or every level's results and verdicts."""

    methods: tuple[str, ...]
    options: MethodOptions
    levels: list[dict[str, Any]] = field(default_factory=list)
    verdicts: list[Verdict] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)
    labels: dict[str, str] = field(default_factory=dict)
    stats: JobStats = field(default_factory=JobStats)
    results: list[tuple[LevelSpec, list[dict[str, Any]]]] = field(default_factory=list)

    @property
    def failures(self) -> list[Verdict]:
        return [v for v in self.verdicts if v.status == "fail"]

    @property
    def skipped(self) -> list[Verdict]:
        return [v for v in self.verdicts if v.status == "skip"]

    @property
    def exit_code(self) -> int:
        """0 when every expectation holds, 1 when any fails, 2 for invalid input."""
        if self.problems:
            return 2
        return 1 if self.failures else 0

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (deterministic: no times, no cache statistics)."""
        opts = asdict(self.options)
        if "qcon" not in self.methods:
            opts.pop("model_sha256")
        return {
            "stealthsim_version": stealthsim.__version__,
            "ok": self.exit_code == 0,
            "methods": list(self.methods),
            "options": opts,
            "counts": {
                "levels": len(self.levels),
                "invalid_files": len({p.path for p in self.problems}),
                "expectations": len(self.verdicts),
                "failed": len(self.failures),
                "skipped": len(self.skipped),
            },
            "problems": [str(p) for p in self.problems],
            "levels": [
                {**lv, "expect": [v.to_dict() for v in self.verdicts if v.file == lv["file"]]}
                for lv in self.levels
            ],
        }


def load_levels(
    paths: Sequence[str | os.PathLike[str]],
) -> tuple[list[LevelSpec], list[Problem], dict[str, str]]:
    """Find and validate every level under ``paths``; nothing is compiled or run.

    Returns
    -------
    specs, problems, labels
        The valid levels, every problem of the invalid files (``FILE:LINE: message``), and the
        report label of every file found (valid or not).
    """
    from stealthsim.world import check_source

    specs: list[LevelSpec] = []
    problems: list[Problem] = []
    labels: dict[str, str] = {}
    seen_files: set[Path] = set()
    used: set[str] = set()
    for root in map(Path, paths):
        for f in find_level_files([root]):
            if f.resolve() in seen_files:
                continue  # the same file reached through two arguments
            seen_files.add(f.resolve())
            label = f.relative_to(root).as_posix() if root.is_dir() else f.name
            if label in used:  # the same relative name under two folders
                label = f.as_posix()
            used.add(label)
            labels[str(f)] = label
            try:
                source = read_source(f)
                level = check_source(source)
            except LevelError as exc:
                problems.extend(exc.problems)
                continue
            specs.append(level_spec(level, str(f), label, source))
    return specs, problems, labels


def run_batch(
    levels: Sequence[LevelSpec],
    methods: Sequence[str],
    options: MethodOptions,
    executor: Executor,
    *,
    cache: ResultCache | None = None,
    model: bytes | Sequence[bytes] | None = None,
    progress: Callable[[Job, bool], None] | None = None,
) -> BatchReport:
    """Run every method on every level and check every expectation.

    Parameters
    ----------
    levels
        Validated levels (see :func:`load_levels`).
    methods
        Method names from :data:`METHODS` (see :func:`parse_methods`).
    options
        Runs, RRT iterations, model hash.
    executor
        Where the jobs run (see :func:`make_executor`).
    cache
        Job result cache, ``None`` for ``--no-cache``.
    model
        The QCON model file's bytes, or every seed's model of a training folder (needed when
        ``qcon`` is among ``methods``).
    progress
        Called once per finished job (see :func:`run_jobs`).
    """
    options.validate()
    methods = tuple(methods)
    jobs = plan_jobs(levels, methods, options, model)
    results, stats = run_jobs(jobs, executor, cache, progress)
    report = BatchReport(methods=methods, options=options, stats=stats)
    per_level: dict[int, list[dict[str, Any]]] = {}
    spec_index = {id(spec): i for i, spec in enumerate(levels)}
    for job, result in zip(jobs, results, strict=True):
        per_level.setdefault(spec_index[id(job.level)], []).append(result)
    for i, spec in enumerate(levels):
        rs = per_level.get(i, [])
        summary = summarize_level(spec, rs)
        report.levels.append(summary)
        report.results.append((spec, rs))
        report.verdicts.extend(evaluate_expect(spec.expect, summary, spec.expect_lines))
    return report


# -- reports -------------------------------------------------------------------------------------
def junit_xml(report: BatchReport, suite: str = "stealthsim batch") -> str:
    """JUnit XML: one testcase per level × expectation, one per invalid file.

    A failed expectation is a ``<failure>`` whose message has the measured value and the bound;
    an expectation whose method was not run is ``<skipped>``; an invalid file is an ``<error>``
    with its ``FILE:LINE: message`` lines. A level without an ``expect`` block gets one passing
    testcase, ``completed``, so every level checked shows up in the CI report.
    """
    root = ET.Element("testsuites", name="stealthsim")
    ts = ET.SubElement(root, "testsuite", name=suite)
    counts = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}

    bad_files: dict[str, list[Problem]] = {}
    for p in report.problems:
        bad_files.setdefault(p.path, []).append(p)
    for path, problems in bad_files.items():
        case = ET.SubElement(
            ts, "testcase", classname=report.labels.get(path, path), name="valid level", file=path
        )
        error = ET.SubElement(case, "error", message=str(problems[0]), type="LevelError")
        error.text = "\n".join(str(p) for p in problems)
        counts["tests"] += 1
        counts["errors"] += 1

    for level in report.levels:
        verdicts = [v for v in report.verdicts if v.file == level["file"]]
        if not verdicts:
            ET.SubElement(
                ts, "testcase", classname=level["file"], name="completed", file=level["source"]
            )
            counts["tests"] += 1
        for v in verdicts:
            case = ET.SubElement(
                ts, "testcase", classname=v.file, name=v.name, file=level["source"]
            )
            counts["tests"] += 1
            if v.status == "fail":
                failure = ET.SubElement(case, "failure", message=v.message, type="expectation")
                failure.text = str(v)
                counts["failures"] += 1
            elif v.status == "skip":
                ET.SubElement(case, "skipped", message=v.message)
                counts["skipped"] += 1
    for el in (root, ts):
        for k, n in counts.items():
            el.set(k, str(n))
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, "unicode") + "\n"


def write_junit(path: str | os.PathLike[str], report: BatchReport) -> None:
    """Write :func:`junit_xml` atomically."""
    write_text(path, junit_xml(report))


def write_level_outputs(
    report: BatchReport, out_dir: str | os.PathLike[str], pictures: bool = True
) -> list[Path]:
    """Per level, under ``out_dir/<file without suffix>/``: the trajectories of each method
    (``<method>.json``), the level's summary (``summary.json``) and, with ``pictures``, a picture
    of the level with every successful path (``paths.png``).

    The pictures need the world, so each level is compiled once more here.
    """
    from stealthsim.trajectory import Trajectory, save_trajectories

    written: list[Path] = []
    root = Path(out_dir)
    for (spec, results), summary in zip(report.results, report.levels, strict=True):
        parts = [p for p in Path(spec.label).with_suffix("").parts if p not in ("/", ".", "..")]
        folder = root.joinpath(*parts)
        by_method: dict[str, list[Trajectory]] = {}
        for r in sorted(results, key=lambda r: (METHODS.index(r["method"]), r["seed"] or 0)):
            by_method.setdefault(r["method"], []).extend(
                Trajectory.from_dict(t) for t in r["trajectories"]
            )
        for method, trajectories in by_method.items():
            save_trajectories(folder / f"{method}.json", trajectories)
            written.append(folder / f"{method}.json")
        verdicts = [v.to_dict() for v in report.verdicts if v.file == spec.label]
        write_json(folder / "summary.json", {**summary, "expect": verdicts})
        written.append(folder / "summary.json")
        if pictures:
            paths = [t for ts in by_method.values() for t in ts if t.success]
            written.append(_picture(spec, paths, folder / "paths.png"))
    return written


def _picture(spec: LevelSpec, trajectories: list[Any], path: Path) -> Path:
    from stealthsim.render import render_level, save_figure
    from stealthsim.world import compile_level

    world = compile_level(Level.model_validate(spec.data))
    return save_figure(render_level(world, trajectories=trajectories, title=spec.label), path)


# -- helpers -------------------------------------------------------------------------------------
def _hash(obj: Any) -> str:
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _round(v: float) -> float:
    # Means are rounded so that JSON output does not carry float noise from summation order.
    return round(float(v), 9)


def _numbers(summary: Any) -> dict[str, float]:
    """The numeric entries of a metrics summary (``to_dict()`` or a mapping)."""
    if hasattr(summary, "to_dict"):
        summary = summary.to_dict()
    out: dict[str, float] = {}
    for k, v in dict(summary).items():
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, float, np.number)):
            continue
        f = float(v)
        if math.isfinite(f):
            out[str(k)] = f
    return out


def _jsonable(obj: Any) -> Any:
    return json.loads(json.dumps(obj, default=_default, allow_nan=False))


def _default(o: Any) -> Any:
    if hasattr(o, "tolist"):
        return o.tolist()
    raise TypeError(f"not JSON serializable: {type(o).__name__}")
