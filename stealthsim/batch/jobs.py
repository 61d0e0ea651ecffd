"""Batch jobs: what a batch runs, and how one job runs on a worker.

A :class:`Job` is one method on one level with one seed, split as the method's registry entry
says (:attr:`stealthsim.methods.Method.jobs`): ``optimal`` once per level, one ``rrt`` run per
seed (seeds ``0 .. runs-1``), the ``qcon`` greedy replays once per level and trained model (a
training folder holds one model per training seed; a model's runs differ by entry phase). A job
carries the level as canonical plain data, never a compiled world: the world is compiled inside
the job, on whichever process or machine runs it (and kept for the next job of the same level
there), so a job is a few kilobytes to ship and the expensive part scales out. Jobs are
independent and idempotent: :func:`run_job` is a pure function of the job, so a job lost with its
worker is simply run again. The method itself runs through the methods layer
(:func:`stealthsim.methods.solve`); this module only splits a batch into jobs and runs one, as
each method's entry says, and compares no method names.
"""

from __future__ import annotations

import hashlib
import json
import math
import tempfile
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import stealthsim
from stealthsim import methods as registry
from stealthsim.batch.cache import code_fingerprint
from stealthsim.errors import StealthsimError
from stealthsim.level.loader import LevelSource
from stealthsim.level.schema import Level
from stealthsim.planners.rrt import MAX_ITERATIONS as MAX_RRT_ITERATIONS

__all__ = [
    "BATCH_RRT_GOAL_BIAS",
    "BATCH_RRT_ITERATIONS",
    "METHODS",
    "Job",
    "LevelSpec",
    "MethodOptions",
    "level_spec",
    "model_blobs",
    "parse_methods",
    "plan_jobs",
    "run_job",
    "run_job_guarded",
]

#: Every method a batch can run, in report order (the methods layer's registry).
METHODS = registry.NAMES
#: Bumped when the shape of a job's result changes, so old cache entries are not reused.
RESULT_FORMAT = 3
#: Samples per RRT run in a batch: batch's own budget, smaller than the planner's default
#: (:class:`stealthsim.methods.RrtOptions`), since a batch runs levels x seeds of them.
BATCH_RRT_ITERATIONS = 20_000
#: Goal bias of a batch's RRT runs: with its smaller budget a batch aims at the goal more often
#: than the planner's default.
BATCH_RRT_GOAL_BIAS = 0.1
#: Compiled worlds each process keeps for the next job of the same level.
_WORLDS_KEPT = 2
#: Loaded QCON models each process keeps (a training folder's seeds take turns).
_MODELS_KEPT = 8


# -- what to run ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class MethodOptions:
    """How a batch runs each method; the fields a method reads are part of its jobs' cache keys.

    One bundle for the command line; :meth:`for_job` turns it into the methods layer's options of
    one job.
    """

    runs: int = registry.DEFAULT_RUNS
    """RRT runs per level (seeds ``0 .. runs-1``) and QCON greedy replays per level."""
    rrt_iterations: int = BATCH_RRT_ITERATIONS
    """Samples per RRT run (batch's own budget, :data:`BATCH_RRT_ITERATIONS`)."""
    rrt_goal_bias: float = BATCH_RRT_GOAL_BIAS
    """Probability of an RRT sample in the goal area (:data:`BATCH_RRT_GOAL_BIAS`)."""
    model_sha256: str = ""
    """SHA-256 of the QCON model file, or of the models' hashes for a training folder of several
    seeds (each model's bytes travel with its QCON jobs and key them)."""
    converged: tuple[bool | None, ...] = ()
    """Per QCON model, whether its training converged, as its training summary says (empty:
    unknown; :func:`~stealthsim.agent.seeds.training_converged`); said in QCON's verdict."""
    trained_levels: tuple[tuple[str, ...] | None, ...] = ()
    """Per QCON model, the digests of its training levels, as its training summary records them
    (empty: not recorded; :func:`~stealthsim.agent.seeds.training_digests`); QCON's verdict
    compares them with each level's to say whether the model was trained on it."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        registry.check_runs("--runs", self.runs)
        if not 1 <= self.rrt_iterations <= MAX_RRT_ITERATIONS:
            raise StealthsimError(
                f"--rrt-iterations must be within 1..{MAX_RRT_ITERATIONS}, "
                f"got {self.rrt_iterations}"
            )
        if not 0.0 <= self.rrt_goal_bias <= 1.0:
            raise StealthsimError(f"RRT goal bias must be within [0, 1], got {self.rrt_goal_bias}")

    def for_method(self, method: str) -> dict[str, Any]:
        """The options ``method`` depends on: what its cache key hashes.

        Its entry's :attr:`~stealthsim.methods.Method.cache_options`.
        """
        return registry.get_method(method).key_options(self)

    def for_shared(self, method: str) -> dict[str, Any]:
        """The options ``method``'s :attr:`~stealthsim.methods.Method.shared` job depends on."""
        return registry.get_method(method).shared_key_options(self)

    def for_job(self, method: str, seed: int | None, model: Any = None) -> Any:
        """The methods layer's options of one job.

        Its entry's :attr:`~stealthsim.methods.Method.batch_options`: one RRT run with
        ``seed``, ``runs`` replays of one QCON ``model``, or the method's default options for a
        method without batch options.
        """
        return registry.get_method(method).job_options(self, seed, model)


def parse_methods(text: str | Sequence[str], has_model: bool = False) -> tuple[str, ...]:
    """``"optimal,rrt"`` -> ``("optimal", "rrt")`` in report order; ``"auto"`` picks the defaults.

    ``auto`` (the default) is every method whose entry says
    :attr:`~stealthsim.methods.Method.auto` (``optimal`` and ``rrt``, plus ``qcon`` when a model
    is given). A method that replays trained models is refused without one rather than trained
    on the spot: training belongs in its own step (``stealthsim train``), so a CI run stays fast
    and every batch over the same levels sees the same agent.
    """
    items = [text] if isinstance(text, str) else list(text)
    names = [n.strip().lower() for item in items for n in item.split(",") if n.strip()]
    if not names or names == ["auto"]:
        return registry.auto_methods(has_model)
    for name in names:
        try:
            method = registry.get_method(name)
        except StealthsimError as exc:
            raise StealthsimError(f"--methods: {exc}") from None
        if method.needs_model and not has_model:
            raise StealthsimError(
                f"--methods {name} needs --model MODEL.npz or a training folder "
                "(train one first: stealthsim train levels/train/*.yaml --out runs/agent)"
            )
    return registry.in_order(names)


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
    warnings
        ``stealthsim check``'s warnings about the level (``FILE:LINE: warning: ...``), which
        never stop it from running; not part of the cache key.
    """

    file: str
    label: str
    name: str
    data: dict[str, Any]
    expect: dict[str, Any] | None = None
    expect_lines: dict[str, int] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()

    @property
    def key(self) -> str:
        """SHA-256 of the canonical level data (the level part of every cache key)."""
        return _hash(self.data)


def level_spec(
    level: Level,
    file: str,
    label: str | None = None,
    source: LevelSource | None = None,
    warnings: Sequence[str] = (),
) -> LevelSpec:
    """The :class:`LevelSpec` of a validated level (``source`` gives the lines of ``expect``)."""
    data = level.model_dump(mode="json", by_alias=True, exclude={"expect"}, exclude_none=True)
    expect = (
        level.expect.model_dump(mode="json", exclude_none=True)
        if level.expect is not None
        else None
    )
    lines = {k: source.line_of(("expect", k)) for k in expect or {}} if source else {}
    return LevelSpec(file, label or file, level.name, data, expect, lines, tuple(warnings))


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
    shared: bool = False
    """The method's :attr:`~stealthsim.methods.Method.shared` job of this level (no seed, no
    model): what every job of the method on the level shares, computed once."""

    @property
    def key(self) -> str:
        """The cache key: level data, method, its options, seed, stealthsim version and code."""
        key = {
            "format": RESULT_FORMAT,
            "stealthsim": self.version,
            "code": self.code,
            "level": self.level.key,
            "method": self.method,
            "seed": self.seed,
            "options": self.options.for_method(self.method),
            "model": _model_hash(self.model),
        }
        if self.shared:
            key.update(shared=True, options=self.options.for_shared(self.method))
        return _hash(key)

    def describe(self) -> str:
        """The job for people: ``<level label> <method>``, plus ``seed N`` or ``model N``."""
        method = registry.get_method(self.method)
        if self.shared:
            return f"{self.level.label} {self.method}: {method.shared_doc}"
        what = "model" if method.jobs == "models" else "seed"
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

    As each method's :attr:`~stealthsim.methods.Method.jobs` says: ``seeds`` (the RRT) is one job
    per seed ``0 .. runs-1``, ``models`` (QCON) one job per level and model running ``runs``
    greedy replays (with the model's bytes, so a worker needs no shared file system), ``level``
    (the exact search) one job per level. ``model`` is one model file's bytes or a list of them
    (the seeds of a training folder, in seed order). An unknown name is refused, with the known
    ones. A method with :attr:`~stealthsim.methods.Method.shared` facts gets one job more per
    level, before its own, that computes them once for all of them (QCON: the first-time
    player, whom every model's verdict sets beside it).
    """
    blobs = model_blobs(model)
    entries = [registry.get_method(m) for m in methods]
    jobs: list[Job] = []
    for spec in levels:
        for method in entries:
            if method.shared is not None:
                jobs.append(Job(spec, method.name, None, options, shared=True))
            if method.jobs == "seeds":
                jobs.extend(Job(spec, method.name, seed, options) for seed in range(options.runs))
            elif method.jobs == "models":
                if not blobs:
                    raise StealthsimError(f"--methods {method.name} needs --model MODEL.npz")
                jobs.extend(
                    Job(spec, method.name, i, options, model=blob) for i, blob in enumerate(blobs)
                )
            else:
                jobs.append(Job(spec, method.name, None, options))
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
        ``method``, ``seed``, the method's :attr:`~stealthsim.methods.Method.job_facts`,
        ``trajectories`` (trajectory JSON), ``metrics`` (each run's numbers,
        :func:`stealthsim.metrics.run_metrics`). The facts: for ``optimal`` ``solvable``,
        ``optimal_steps``, ``explored_steps`` and ``entry_safe`` (whether the start is safe at
        each of :data:`~stealthsim.level.expectations.SAFE_PHASE_RUNS` entry phases); for
        ``qcon`` ``model_seed`` (the model's training seed) and ``entry_safe`` at the replays'
        entry phases.
    """
    if job.version != stealthsim.__version__:
        raise StealthsimError(
            f"this worker runs stealthsim {stealthsim.__version__}, the batch was planned with "
            f"{job.version}: install the same stealthsim on every worker"
        )
    world = _world(job.level)
    method = registry.get_method(job.method)
    if job.shared and method.shared is not None:  # facts only: no runs to keep or measure
        facts = _jsonable(method.shared(world, job.options))
        return {
            "method": job.method,
            "seed": None,
            "shared": True,
            **facts,
            "trajectories": [],
            "metrics": [],
            "code": code_fingerprint(),
        }
    model = _model(job) if method.needs_model else None
    result = registry.solve(job.method, world, job.options.for_job(job.method, job.seed, model))
    trajectories = result.trajectories
    out: dict[str, Any] = {"method": job.method, "seed": job.seed}
    out.update(method.job_facts(world, result))
    from stealthsim.metrics import run_metrics

    out["trajectories"] = [_jsonable(t.to_dict()) for t in trajectories]
    out["metrics"] = [_numbers(run_metrics(t, world)) for t in trajectories]
    out["code"] = code_fingerprint()  # checked (and removed) by run_jobs
    return out


def run_job_guarded(job: Job) -> dict[str, Any]:
    """:func:`run_job`, with an internal error (a bug, not a user error) returned as a result.

    A job that raises anything but a :class:`StealthsimError` gives ``{"method", "seed",
    "error": {"type", "message", "traceback"}}`` instead of stopping the whole batch: its level
    is reported with an error case (JUnit ``<error>``) and every other level still runs. User
    errors (a worker with another stealthsim) still stop the batch, as one line.
    """
    try:
        return run_job(job)
    except StealthsimError:
        raise
    except Exception as exc:  # a bug in one job must not lose the other levels' results
        import traceback

        return {
            "method": job.method,
            "seed": job.seed,
            "error": {
                "type": type(exc).__name__,
                "message": str(exc).splitlines()[0] if str(exc) else type(exc).__name__,
                "traceback": traceback.format_exc(),
            },
            "code": code_fingerprint(),
        }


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
            raise StealthsimError(f"a {job.method} job needs the model's bytes")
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


# -- helpers -------------------------------------------------------------------------------------
def _hash(obj: Any) -> str:
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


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
