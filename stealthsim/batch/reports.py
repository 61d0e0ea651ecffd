"""What a batch found: each level's summary, the whole report, its JSON, JUnit and per-level files.

:func:`run_batch` plans a batch's jobs, runs them (:func:`~stealthsim.batch.run_jobs`), sums each
level up (:func:`summarize_level`, with :func:`stealthsim.metrics.summarize_runs`: a method's means
are over its successful runs, and their names say so; then the method's registry entry adds its
own, :attr:`stealthsim.methods.Method.summary`) and checks each level's ``expect`` block
(:func:`~stealthsim.batch.evaluate_expect`). :class:`BatchReport` is the result: the ``--json``
document, :func:`junit_xml` and :func:`write_level_outputs` are views of it. A level summary's
top-level figures (each method's :attr:`~stealthsim.methods.Method.figures`: ``solvable``,
``optimal_steps``, ``safe_phase_share``, ``rrt_success``, ``agent_success`` with
``agent_interval``) are what the expectations check and what two batch documents are compared
by.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import stealthsim
from stealthsim import methods as registry
from stealthsim.batch.cache import ResultCache
from stealthsim.batch.executors import Executor, JobStats, run_jobs
from stealthsim.batch.expect import Verdict, evaluate_expect
from stealthsim.batch.jobs import (
    Job,
    LevelSpec,
    MethodOptions,
    level_spec,
    plan_jobs,
)
from stealthsim.errors import LevelError, Problem
from stealthsim.io import write_json, write_text
from stealthsim.level.files import find_level_files
from stealthsim.level.loader import read_source
from stealthsim.level.schema import Level

__all__ = [
    "BatchReport",
    "junit_xml",
    "load_levels",
    "run_batch",
    "summarize_level",
    "write_junit",
    "write_level_outputs",
]


# -- results per level ---------------------------------------------------------------------------
def summarize_level(spec: LevelSpec, results: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One level's results: each method's summary (runs, success rate, mean steps, mean metrics).

    ``results`` are the job results of this level (any methods, any order); RRT runs are put in
    seed order. A method's means are over its successful runs (a failed RRT run has no path to
    measure), named so: ``mean_steps_success``, ``mean_danger_success``, ...; ``None`` when there
    were none; its registry entry adds the rest (:attr:`~stealthsim.methods.Method.summary`,
    given each job's result with the facts of the method's shared job on the level merged in,
    :attr:`~stealthsim.methods.Method.shared`).
    The level's own figures are every method's :attr:`~stealthsim.methods.Method.figures`:
    ``solvable``, ``optimal_steps``, ``safe_phase_share``, ``rrt_success``, ``agent_success``
    (QCON's success over seeds and entry phases) and ``agent_interval`` (its 95 % interval),
    ``None`` when their method did not run. A method whose job hit an internal error is left
    out of ``methods`` (its expectations are skipped) and the level gets ``errors``: each failed
    job's ``method``, ``seed``, exception ``type``, ``message`` and ``traceback``. A level that
    ``stealthsim check`` warns about has ``warnings``: its ``FILE:LINE: warning: ...`` lines.
    """
    errors = [r for r in results if "error" in r]
    broken = {r["method"] for r in errors}  # a method with an internal error is not summarized
    shared: dict[str, dict[str, Any]] = {}  # each method's facts shared by its jobs here
    by_method: dict[str, list[dict[str, Any]]] = {}
    for r in results:
        if r["method"] in broken:
            continue
        if r.get("shared"):
            shared[r["method"]] = {k: v for k, v in r.items() if k not in _NOT_SHARED}
        else:
            by_method.setdefault(r["method"], []).append(r)
    methods: dict[str, Any] = {}
    for method in registry.REGISTRY.values():  # report order
        rs = by_method.get(method.name)
        if not rs:
            continue
        rs = sorted(rs, key=lambda r: -1 if r["seed"] is None else r["seed"])
        if method.name in shared:
            rs = [{**shared[method.name], **r} for r in rs]
        trajectories = [t for r in rs for t in r["trajectories"]]
        metrics = [m for r in rs for m in r["metrics"]]
        methods[method.name] = method.summary(rs, _aggregate(trajectories, metrics))
    summary = {
        "level": spec.name,
        "file": spec.label,
        "source": spec.file,
        "key": spec.key,
        **registry.level_figures(methods),
        "methods": methods,
    }
    if spec.warnings:
        summary["warnings"] = list(spec.warnings)
    if errors:
        summary["errors"] = [
            {"method": r["method"], "seed": r["seed"], **r["error"]}
            for r in sorted(errors, key=lambda r: (registry.order_of(r["method"]), r["seed"] or 0))
        ]
    return summary


#: What a shared job's result holds besides the facts it shares.
_NOT_SHARED = ("method", "seed", "shared", "trajectories", "metrics")


def _aggregate(trajectories: list[dict[str, Any]], metrics: list[dict[str, Any]]) -> dict[str, Any]:
    """A method's runs: success rate, means over the successful runs, why runs ended."""
    from stealthsim.metrics import summarize_runs

    keys: list[str] = []
    for m in metrics:
        keys.extend(k for k in m if k not in keys)
    successes = [bool(t["success"]) for t in trajectories]
    summary = summarize_runs(successes, metrics, "success", keys=keys)
    reasons: dict[str, int] = {}
    for t in trajectories:
        reasons[t["reason"]] = reasons.get(t["reason"], 0) + 1
    summary["reasons"] = dict(sorted(reasons.items()))
    return summary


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
        """The verdicts that failed."""
        return [v for v in self.verdicts if v.status == "fail"]

    @property
    def skipped(self) -> list[Verdict]:
        """The verdicts that were skipped."""
        return [v for v in self.verdicts if v.status == "skip"]

    @property
    def errors(self) -> list[tuple[str, dict[str, Any]]]:
        """Every job that hit an internal error: ``(level file, error)``."""
        return [(lv["file"], e) for lv in self.levels for e in lv.get("errors", [])]

    @property
    def exit_code(self) -> int:
        """The exit status of ``stealthsim batch``.

        0 when every expectation holds, 1 when any fails or a job hit an internal error, 2 for
        invalid input.
        """
        if self.problems:
            return 2
        return 1 if self.failures or self.errors else 0

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` document (deterministic: no times, no cache statistics)."""
        opts = asdict(self.options)
        if not registry.needs_model(self.methods):
            opts.pop("model_sha256")
        if not opts.get("converged"):
            opts.pop("converged", None)
        else:
            opts["converged"] = list(opts["converged"])
        if not opts.get("trained_levels"):
            opts.pop("trained_levels", None)
        else:
            opts["trained_levels"] = [
                None if d is None else list(d) for d in opts["trained_levels"]
            ]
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
                "errors": len(self.errors),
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
            found: list[Problem] = []
            try:
                source = read_source(f)
                level = check_source(source, warnings=found)
            except LevelError as exc:
                problems.extend(exc.problems)
                continue
            warnings = [str(w) for w in found if w.message.startswith("warning:")]
            specs.append(level_spec(level, str(f), label, source, warnings))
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
        Method names of :data:`stealthsim.methods.REGISTRY` (see :func:`parse_methods`).
    options
        Runs, RRT iterations, model hash.
    executor
        Where the jobs run (see :func:`make_executor`).
    cache
        Job result cache, ``None`` for ``--no-cache``.
    model
        The QCON model file's bytes, or every seed's model of a training folder (needed when a
        method that replays models, ``qcon``, is among ``methods``).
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
    with its ``FILE:LINE: message`` lines. A level whose job hit an internal error gets an
    ``<error>`` testcase, ``internal error``, with the exception and its traceback. A level
    without an ``expect`` block (and without errors) gets one passing testcase, ``completed``, so
    every level checked shows up in the CI report.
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
        errors = level.get("errors", [])
        if errors:
            case = ET.SubElement(
                ts, "testcase", classname=level["file"], name="internal error", file=level["source"]
            )
            first = errors[0]
            error = ET.SubElement(
                case,
                "error",
                message=f"{first['method']}: {first['type']}: {first['message']}",
                type=first["type"],
            )
            error.text = "\n".join(
                f"{e['method']} seed {e['seed']}:\n{e['traceback']}" for e in errors
            )
            counts["tests"] += 1
            counts["errors"] += 1
        if not verdicts and not errors:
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
    """Write each level's files under ``out_dir/<file without suffix>/``.

    The trajectories of each method (``<method>.json``), the level's summary (``summary.json``)
    and, with ``pictures``, a picture of the level with every successful path (``paths.png``).

    The pictures need the world, so each level is compiled once more here.

    Returns
    -------
    list of Path
        Every file written, in order.
    """
    from stealthsim.trajectory import Trajectory, save_trajectories

    written: list[Path] = []
    root = Path(out_dir)
    for (spec, results), summary in zip(report.results, report.levels, strict=True):
        parts = [p for p in Path(spec.label).with_suffix("").parts if p not in ("/", ".", "..")]
        folder = root.joinpath(*parts)
        by_method: dict[str, list[Trajectory]] = {}
        for r in sorted(results, key=lambda r: (registry.order_of(r["method"]), r["seed"] or 0)):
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
