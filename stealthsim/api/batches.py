"""Many levels at once: what ``stealthsim batch`` and ``stealthsim sweep`` run, as one call each."""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

__all__ = ["batch", "batch_methods", "sweep"]


def batch_methods(
    methods: str | Sequence[str], model: str | os.PathLike[str] | None, runs: int,
    rrt_iterations: int | None,
) -> tuple[tuple[str, ...], Any, list[bytes] | None]:  # fmt: skip
    """The methods, their options and the QCON models' bytes (one per training seed).

    A wrong model file or folder fails here, in one line, before anything runs.

    Parameters
    ----------
    methods
        ``"auto"`` or method names (:func:`stealthsim.batch.parse_methods`).
    model
        The trained model file or training folder, for the methods that replay one (``None``:
        the shipped first-time model, when such a method is named).
    runs, rrt_iterations
        Runs per method and level, samples per RRT run (``None``: batch's own budget).

    Returns
    -------
    methods, options, models
        The method names in report order, their :class:`~stealthsim.batch.MethodOptions` (with
        each model's ``converged`` from its training summary), and every seed's model bytes
        (``None`` without a model).
    """
    from stealthsim import methods as registry
    from stealthsim.agent.seeds import training_converged, training_digests
    from stealthsim.agent.shipped import model_blobs_or_shipped, models_or_shipped
    from stealthsim.batch import MethodOptions, parse_methods

    # a method that replays a model, named without --model, replays the shipped first-time
    # model ("auto" still leaves it out without --model, so a default batch runs what it ran)
    named = {
        n.strip().lower() for n in (methods.split(",") if isinstance(methods, str) else methods)
    }
    shipped = model is None and registry.needs_model(named)
    chosen = parse_methods(methods, has_model=model is not None or shipped)
    blobs = None
    sha = ""
    converged: tuple[bool | None, ...] = ()
    trained: tuple[tuple[str, ...] | None, ...] = ()
    if registry.needs_model(chosen):
        # a wrong file or folder (or a damaged shipped model) fails here, in one line
        blobs = model_blobs_or_shipped(model)
        if len(blobs) == 1:
            sha = hashlib.sha256(blobs[0]).hexdigest()
        else:  # a training folder: the hash of its models' hashes, in seed order
            sha = hashlib.sha256(b"".join(hashlib.sha256(b).digest() for b in blobs)).hexdigest()
        if model is not None:  # what each seed's training summary says (the shipped: nothing)
            files = [f for f, _ in models_or_shipped(model)]
            converged = training_converged(files)
            converged = () if all(c is None for c in converged) else converged
            trained = training_digests(files)
            trained = () if all(d is None for d in trained) else trained
    budget = {} if rrt_iterations is None else {"rrt_iterations": rrt_iterations}
    options = MethodOptions(
        runs=runs, model_sha256=sha, converged=converged, trained_levels=trained, **budget
    )
    options.validate()
    return chosen, options, blobs


def batch(
    paths: Sequence[str | os.PathLike[str]],
    methods: str | Sequence[str] = "auto",
    *,
    model: str | os.PathLike[str] | None = None,
    runs: int = 10,
    rrt_iterations: int | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    cache: str | os.PathLike[str] | None = ".stealthsim-cache",
    progress: Callable[[dict[str, Any]], None] | None = None,
    outputs: Sequence[tuple[str, str | os.PathLike[str] | None]] = (),
    keep: Sequence[str | os.PathLike[str]] = (),
    out_dir: str | os.PathLike[str] | None = None,
) -> Any:
    """Run the methods on every level under ``paths`` and check each level's ``expect`` block.

    Parameters
    ----------
    paths
        Level folders (searched recursively) or files.
    methods
        ``"auto"`` (optimal and rrt, plus qcon with ``model``), or names such as
        ``"optimal,rrt"`` or ``["optimal", "qcon"]``.
    model
        A trained QCON ``model.npz`` or training folder, for ``qcon``.
    runs
        RRT runs (seeds ``0..N-1``) and QCON replays per level.
    rrt_iterations
        Samples per RRT run (default: batch's own budget,
        :data:`stealthsim.batch.BATCH_RRT_ITERATIONS`).
    workers, scheduler
        Where the jobs run (:func:`stealthsim.batch.make_executor`): local processes, this
        process (``workers=1``) or a Dask scheduler (``"local"`` or an address).
    cache
        The job result cache folder, ``None`` to run everything and store nothing.
    progress
        Called with ``{"event": "warnings", "lines"}`` (the levels' design warnings, when
        any), ``{"event": "start", "jobs", "executor"}`` before the jobs run, then
        ``{"event": "job", "job", "cached"}`` as each finishes.
    outputs, keep
        The files the caller will write, as ``(option, path)`` pairs (``None`` paths are
        skipped), and other input files besides the levels and the model: an output that is
        one of the inputs (or two outputs onto one file) is refused before anything runs.
    out_dir
        The folder the caller will write per-level results to
        (:func:`stealthsim.batch.write_level_outputs`): a file in its way is refused before
        anything runs.

    Returns
    -------
    BatchReport
        Every level's summary and verdicts (``.exit_code``, ``.failures``, ``.to_dict()``). When
        any file is invalid nothing runs and the report holds only ``.problems`` (``exit_code``
        2).
    """
    from stealthsim.batch import (
        BatchReport,
        ResultCache,
        load_levels,
        make_executor,
        plan_jobs,
        run_batch,
    )
    from stealthsim.io import check_output, refuse_inputs_as_outputs

    chosen, options, blob = batch_methods(methods, model, runs, rrt_iterations)
    specs, problems, labels = load_levels(
        [paths] if isinstance(paths, (str, os.PathLike)) else paths
    )
    refuse_inputs_as_outputs(  # before anything runs, even the report of invalid files
        list(outputs), [*labels, *filter(None, (model, *keep))]
    )
    if out_dir is not None:
        check_output(out_dir, folder=True)
    notify = progress or (lambda message: None)
    warnings = [line for spec in specs for line in spec.warnings]
    if warnings:
        notify({"event": "warnings", "lines": warnings})
    if problems:
        return BatchReport(methods=chosen, options=options, problems=problems, labels=labels)
    with make_executor(workers, scheduler) as executor:
        jobs = len(plan_jobs(specs, chosen, options, blob))
        notify({"event": "start", "jobs": jobs, "executor": executor.description})
        report = run_batch(
            specs,
            chosen,
            options,
            executor,
            cache=None if cache is None else ResultCache(Path(cache)),
            model=blob,
            progress=lambda job, cached: notify({"event": "job", "job": job, "cached": cached}),
        )
    report.labels = labels
    return report


def sweep(
    level: str | os.PathLike[str],
    sets: Sequence[str],
    methods: str | Sequence[str] = "auto",
    *,
    model: str | os.PathLike[str] | None = None,
    runs: int = 10,
    rrt_iterations: int | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    cache: str | os.PathLike[str] | None = ".stealthsim-cache",
    progress: Callable[[dict[str, Any]], None] | None = None,
) -> Any:
    """Run a level's variants over a grid of parameter values (``stealthsim sweep``).

    Parameters
    ----------
    level
        The level file to vary.
    sets
        ``PATH=VALUES`` specs, e.g. ``"guards[0].speed=0.5:1.5:3"`` or ``"horizon=100,200"``
        (:func:`stealthsim.sweep.parse_set`); the grid is their product.
    methods, model, runs, rrt_iterations, workers, scheduler, cache
        As for :func:`batch`.
    progress
        Called with ``{"event": "planned", "points", "methods", "sets"}`` once the grid is
        checked, then as :func:`batch` calls it.

    Returns
    -------
    SweepResult
        Every point's values and summary (:class:`stealthsim.sweep.SweepResult`);
        :func:`stealthsim.sweep.write_sweep` writes ``sweep.csv``, ``sweep.json`` and the plots.
    """
    from stealthsim.batch import ResultCache, make_executor, plan_jobs
    from stealthsim.level.loader import read_source
    from stealthsim.sweep import parse_set, plan_sweep, run_sweep
    from stealthsim.world import check_source

    chosen, options, blob = batch_methods(methods, model, runs, rrt_iterations)
    source = read_source(level)
    check_source(source)  # the file itself first: its problems are the file's, not a --set's
    specs = [parse_set(s) for s in sets]
    points = plan_sweep(source, specs)
    notify = progress or (lambda message: None)
    notify({"event": "planned", "points": len(points), "methods": chosen, "sets": specs})
    with make_executor(workers, scheduler) as executor:
        jobs = len(plan_jobs([p.spec for p in points], chosen, options, blob))
        notify({"event": "start", "jobs": jobs, "executor": executor.description})
        return run_sweep(
            source,
            specs,
            chosen,
            options,
            executor,
            cache=None if cache is None else ResultCache(Path(cache)),
            model=blob,
            progress=lambda job, cached: notify({"event": "job", "job": job, "cached": cached}),
            points=points,
        )
