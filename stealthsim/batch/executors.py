"""Where batch jobs run, behind one interface, and :func:`run_jobs`, the cache in front of them.

Every executor has the same one-method interface, :meth:`Executor.imap`: in this process
(:class:`InProcessExecutor`, one worker), local processes (:class:`ProcessExecutor`, a
``concurrent.futures.ProcessPoolExecutor``) or a Dask cluster (:class:`DaskExecutor`, an existing
scheduler or a ``LocalCluster``). :func:`run_jobs` takes each job's result from the cache when it
holds one and runs the others through any of them; results never depend on which worker ran what
or in which order they came back.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, TypeVar

from stealthsim.batch.cache import ResultCache
from stealthsim.batch.jobs import Job, run_job_guarded
from stealthsim.errors import StealthsimError
from stealthsim.interrupts import (
    deferred,
    run_in_worker,
    stop_workers,
    worker_context,
    worker_init,
)

__all__ = [
    "DaskExecutor",
    "Executor",
    "InProcessExecutor",
    "JobStats",
    "ProcessExecutor",
    "default_workers",
    "make_executor",
    "run_jobs",
]


class Executor(Protocol):
    """Runs a function over items somewhere; yields ``(index, result)`` as results arrive."""

    description: str

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        """Yield ``(i, fn(items[i]))`` for every item, in completion order."""
        ...

    def close(self) -> None:
        """Release processes and connections."""
        ...


_E = TypeVar("_E", bound="_ClosesOnExit")


class _ClosesOnExit:
    """The ``with`` protocol of the executors: the block's end calls ``close()``."""

    def close(self) -> None:
        """Release what the executor holds (each executor says what)."""

    def __enter__(self: _E) -> _E:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class InProcessExecutor(_ClosesOnExit):
    """Runs jobs one after the other in this process (``--workers 1``)."""

    description = "1 worker (this process)"
    #: The jobs run here, so they may call back into this process (``agent.seeds``' progress).
    in_process = True

    def imap(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        """Yield ``(i, fn(items[i]))`` for every item, in item order."""
        for i, item in enumerate(items):
            yield i, fn(item)

    def close(self) -> None:
        """Release nothing: the jobs ran in this process."""


class ProcessExecutor(_ClosesOnExit):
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
        """Yield ``(i, fn(items[i]))`` for every item, in completion order.

        Each call starts its own pool of at most ``workers`` processes and shuts it down when
        the iteration ends. When it stops early (an interrupt, an error), pending jobs are
        cancelled and the running ones interrupted: every worker is gone within
        :data:`~stealthsim.interrupts.STOP_GRACE` seconds (see
        :mod:`stealthsim.interrupts`).
        """
        from concurrent.futures import ProcessPoolExecutor, as_completed

        if not items:
            return
        ctx = worker_context()
        pool = ProcessPoolExecutor(
            max_workers=min(self.workers, len(items)), mp_context=ctx, initializer=worker_init
        )
        try:
            with deferred():  # workers start here; an interrupt meanwhile comes right after
                futures = {pool.submit(run_in_worker, fn, item): i for i, item in enumerate(items)}
            for future in as_completed(futures):
                yield futures[future], future.result()
        except BaseException:  # interrupted (or stopped early): stop every worker, boundedly
            processes = list((getattr(pool, "_processes", None) or {}).values())
            pool.shutdown(wait=False, cancel_futures=True)
            stop_workers(processes)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        """Release nothing: each :meth:`imap` shuts its own pool down."""


class DaskExecutor(_ClosesOnExit):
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
        """Yield ``(i, fn(items[i]))`` for every item, in completion order.

        Each item is submitted under the key ``stealthsim-`` plus its ``key`` attribute (a
        job's cache key; ``item-<i>`` when it has none); the futures are released at the end.
        """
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
        """Close the client (unless it was passed in) and the local cluster, if any."""
        if self._own_client:
            self.client.close()
        if self._cluster is not None:
            self._cluster.close()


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


# -- the cache in front of any executor -----------------------------------------------------------
@dataclass
class JobStats:
    """How many jobs a run had, ran and took from the cache, and which ones ran."""

    total: int = 0
    cached: int = 0
    run: list[Job] = field(default_factory=list)
    foreign: int = 0
    """Jobs run by workers whose stealthsim code differs from this process's (not cached)."""
    errors: int = 0
    """Jobs that hit an internal error (reported per level, not cached)."""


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
        ``results[i]`` belongs to ``jobs[i]``; a job that hit an internal error has an
        ``error`` entry instead of its figures (:func:`~stealthsim.batch.jobs.run_job_guarded`).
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
    for n, result in executor.imap(run_job_guarded, todo):
        job = todo[n]
        worker_code = result.pop("code", None)
        if "error" in result:  # an internal error: reported, never cached
            stats.errors += 1
        elif worker_code != job.code:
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
