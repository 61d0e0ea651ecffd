"""The methods layer: one registry from a method's name to everything about it.

Every command that runs "a method" (``compare``, ``batch``, ``sweep``, ``report``, ``diff``)
goes through :func:`solve` or :func:`run` and reads what else it needs from the method's
:class:`Method` entry in :data:`REGISTRY`; none of them compares method names. The methods:

* ``optimal``: the exact search (:func:`~stealthsim.planners.search.plan_optimal`);
  no options, no randomness; one trajectory (unsuccessful, ``reason: "no_path"``, when the level
  is unsolvable). ``optimal`` is its one name in the JSON, the files and the tables; "the exact
  search" is prose for what it is.
* ``rrt``: the space-time RRT (:func:`~stealthsim.planners.rrt.plan_rrt`), ``runs`` runs with
  seeds ``seed .. seed + runs - 1``, one generator each (so a run is the same whether it is run
  alone or among others).
* ``qcon``: greedy replays of trained QCON models (:func:`~stealthsim.agent.replay.simulate`),
  ``runs`` entry phases per model, each trajectory tagged with its model's training ``seed``;
  the first-time player plays the same phases, for the verdict (:func:`qcon_verdict`; in a
  batch once per level, for every model, :func:`player_facts`).
* ``firsttime``: the first-time player (:mod:`stealthsim.agent.firsttime`), who knows only
  what it has seen, at ``runs`` entry phases; deterministic. Its fair phases and unfair moments
  are :mod:`stealthsim.metrics.fairness`'s.

A new method is its own module (the planner or player model) plus one entry here::

    Method(
        "mine",                     # its one name: JSON, files, --methods, tables
        MineOptions,                # a frozen dataclass, every field with its default, .validate()
        _solve_mine,                # (world, options, rng) -> MethodResult
        "what it is, in a few words",
        label="Mine",               # how tables name it (default: the name)
        jobs="seeds",               # batch: "level" (one job), "seeds" (0 .. runs-1), "models"
        batch_options=lambda opts, seed, model: MineOptions(seed=seed or 0),
        figures=(Figure("mine_success", ("success_rate",), "Mine success", "share"),),
    )

Everything but the first three fields has a default, so an entry says only what differs:

* what ``stealthsim batch`` runs (:attr:`Method.jobs`, :attr:`Method.batch_options`,
  :attr:`Method.cache_options`, :attr:`Method.needs_model`, :attr:`Method.auto`), keeps of a
  job besides its trajectories and metrics (:attr:`Method.job_facts`) and computes once per level
  for all its jobs there (:attr:`Method.shared`);
* how its runs become its summary row (:func:`stealthsim.metrics.summarize_runs` over the
  successful runs for every method, then :attr:`Method.summary`; a :attr:`Method.seeded` method
  reports its success over training seeds and entry phases, :func:`success_over_seeds`);
* the level figures it measures (:attr:`Method.figures`: top-level keys of a batch level summary,
  the sweep CSV and the tables' columns, and what ``expect`` keys check: each key of
  :data:`~stealthsim.level.expectations.EXPECTATIONS` names its method, :attr:`Method.expects`);
* what two batches are compared by (:attr:`Method.compared`, :attr:`Method.compared_metrics`,
  read by :data:`stealthsim.batch.baseline.FIGURES`);
* how ``stealthsim compare`` runs it (:attr:`Method.compare_options`, :attr:`Method.warm_up`,
  :attr:`Method.compare_facts`, :attr:`Method.steps_are`; a :attr:`Method.needs_model` method
  is trained first when no model is given);
* what a report adds to its row of means (:attr:`Method.report_row`), draws on its paths
  picture (:attr:`Method.draw_paths`) and says in words (:attr:`Method.notes`: under compare's
  table, in reports, beside solve's and render's output); whether ``stealthsim diff`` draws
  its successful paths (:attr:`Method.diff_paths`). Every method gets its own paths picture
  in reports; its colour is :func:`stealthsim.render.method_style`'s;
* whether its number measures the level or the method itself (:attr:`Method.verdict`: QCON's
  verdict against the exact search and the first-time player at the same entry phases,
  :mod:`stealthsim.metrics.verdict`), shown wherever its result is.

The defaults of :class:`RrtOptions` are the planner's own (:class:`~stealthsim.planners.rrt.
RrtConfig`), read from it rather than restated; ``stealthsim batch`` runs a smaller budget of its
own (:data:`stealthsim.batch.BATCH_RRT_ITERATIONS`) and says so in its help.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np

from stealthsim.errors import StealthsimError
from stealthsim.planners.rrt import RrtConfig
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

__all__ = [
    "DEFAULT_RUNS",
    "EXACT",
    "JOBS",
    "MAX_RUNS",
    "NAMES",
    "REGISTRY",
    "FirstTimeOptions",
    "Figure",
    "LevelFigure",
    "Method",
    "MethodResult",
    "OptimalOptions",
    "QconOptions",
    "RrtOptions",
    "auto_methods",
    "check_runs",
    "compared_figures",
    "entry_safe",
    "get_method",
    "in_order",
    "level_figures",
    "names",
    "needs_model",
    "order_of",
    "player_facts",
    "qcon_verdict",
    "run",
    "solve",
    "success_over_seeds",
    "table_figures",
]

#: Runs per method when a command does not say: RRT seeds, QCON entry phases per model.
DEFAULT_RUNS = 10
#: The most runs per method and level a command takes (``train`` and ``simulate --runs`` too):
#: beyond it, a typo such as ``--runs 10000000000`` would run for ever instead of failing.
MAX_RUNS = 100_000


def check_runs(what: str, runs: int) -> None:
    """Raise a one-line :class:`StealthsimError` unless ``1 <= runs <=`` :data:`MAX_RUNS`."""
    if not 1 <= runs <= MAX_RUNS:
        raise StealthsimError(f"{what} must be within 1..{MAX_RUNS}, got {runs}")


#: The exact search: every comparison runs it (its facts head the result) and judges entry
#: phases safe by it.
EXACT = "optimal"

Rng = np.random.Generator | int | None


@dataclass(frozen=True)
class OptimalOptions:
    """The exact search has no options: its answer is exact."""

    def validate(self) -> None:
        """Nothing to check."""


@dataclass(frozen=True)
class RrtOptions:
    """How the space-time RRT runs (defaults: the planner's own, :class:`RrtConfig`)."""

    iterations: int = RrtConfig.iterations
    """Samples per run before giving up."""
    goal_bias: float = RrtConfig.goal_bias
    """Probability that a sample is drawn in the goal area."""
    max_speed: float = RrtConfig.max_speed
    """The player's maximum speed, cells per step."""
    extend: float | None = RrtConfig.max_edge_steps
    """``None``: connect straight to each sample (Tremblay); a number: extend at most that far."""
    runs: int = DEFAULT_RUNS
    """Runs, with seeds ``seed .. seed + runs - 1``."""
    seed: int = 0
    """The first run's seed."""

    def config(self) -> RrtConfig:
        """The planner's configuration of one run."""
        return RrtConfig(
            iterations=self.iterations,
            goal_bias=self.goal_bias,
            max_speed=self.max_speed,
            max_edge_steps=self.extend,
        )

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        check_runs("RRT runs", self.runs)
        if self.seed < 0:
            raise StealthsimError(f"RRT seed must be >= 0, got {self.seed}")
        self.config().validate()


@dataclass(frozen=True)
class QconOptions:
    """Which trained QCON models replay, and at how many entry phases each."""

    models: tuple[Any, ...] = field(default=(), repr=False)
    """The :class:`~stealthsim.agent.QconModel` of each training seed, in seed order; empty:
    the shipped first-time models (:func:`~stealthsim.agent.shipped.shipped_model`)."""
    runs: int = DEFAULT_RUNS
    """Greedy replays per model, entering at ``runs`` phases spread over the enemies' cycle."""
    max_steps: int | None = None
    """Steps before a replay times out (``None``: the level file's horizon)."""
    converged: tuple[bool | None, ...] = ()
    """Per model, whether its training converged (on its training levels), as its training
    summary says (``None`` or empty: unknown; :func:`~stealthsim.agent.seeds.training_converged`).
    On a level the model was not trained on, the verdict says so first."""
    trained_levels: tuple[tuple[str, ...] | None, ...] = ()
    """Per model, the digests (:attr:`~stealthsim.world.World.digest`) of its training levels,
    as its training summary records them (``None`` or empty: not recorded;
    :func:`~stealthsim.agent.seeds.training_digests`). "Trained on this level" compares them
    with the world's; without them it is unknown when the model file names this level."""
    player: bool = True
    """Whether the first-time player plays the replays' entry phases for the verdict (False:
    the caller has its facts already; a batch plays it once per level, :func:`player_facts`,
    for every model's job, which then has no ``entry_safe``, ``fair``, ``player_unfair`` or
    ``verdict``)."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` when there is no run."""
        check_runs("QCON runs", self.runs)
        if self.converged and len(self.converged) != len(self.models):
            raise StealthsimError("QCON converged needs one value per model")
        if self.trained_levels and len(self.trained_levels) != len(self.models):
            raise StealthsimError("QCON trained_levels needs one value per model")

    def resolved(self) -> tuple[Any, ...]:
        """The models that replay: :attr:`models`, or the shipped first-time models."""
        if self.models:
            return self.models
        from stealthsim.agent.shipped import shipped_model

        return tuple(shipped_model())


@dataclass(frozen=True)
class FirstTimeOptions:
    """How the first-time player plays (defaults: the planner's own, ``FirstTimeConfig``)."""

    runs: int = DEFAULT_RUNS
    """Entry phases, spread over the enemies' cycle as QCON's replays enter."""
    config: Any = None
    """A :class:`~stealthsim.agent.firsttime.FirstTimeConfig` (``None``: its defaults)."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        check_runs("first-time runs", self.runs)
        if self.config is not None:
            self.config.validate()


@dataclass
class MethodResult:
    """What one method found on one world.

    Attributes
    ----------
    method
        The method's name.
    trajectories
        Every run, in run order (RRT: seed order; QCON: model by model, phase by phase).
    facts
        What the method knows beyond its paths, as plain data. ``optimal``: ``solvable``,
        ``optimal_steps``, ``explored_steps``. ``rrt``: ``seeds`` (``None`` for runs drawn from
        one given generator). ``qcon``: ``model_seeds``, ``outcomes`` (``[model][phase]``
        successes), ``entry_safe`` (whether the exact search reaches the goal unseen from each
        entry phase the replays used), ``fair`` (whether the first-time player gets through at
        each), ``converged`` and ``trained_here`` per model, and ``verdict``
        (:func:`qcon_verdict`).
    """

    method: str
    trajectories: list[Trajectory]
    facts: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Figure:
    """One figure of a level that a method measures: a top-level key of a batch level summary.

    The level summary (:func:`stealthsim.batch.summarize_level`), the sweep's rows and CSV and
    the tables carry it under :attr:`key` (``None`` when the method did not run); ``expect`` keys
    check it by that key (:attr:`~stealthsim.level.expectations.Expectation.measured`).
    """

    key: str
    """Its name in the level summary, the sweep CSV and the JSON (``rrt_success``)."""
    path: tuple[str, ...]
    """Where the method's summary row holds it (``("success_rate",)``)."""
    header: str = ""
    """The table column's header; empty: not a table column (only in the JSON)."""
    kind: str = "number"
    """``flag`` (true / false), ``count``, ``share`` (0..1), ``interval`` or ``number``."""
    column: str = ""
    """Its column's key in the command line's tables and CSV files (default: :attr:`key`)."""


@dataclass(frozen=True)
class LevelFigure:
    """One figure two batches are compared by (``stealthsim batch --baseline``, ``diff``)."""

    name: str
    """The figure's name (tables, JSON, ``--fail-on``)."""
    method: str
    """The method that measures it (compared only when it ran in both batches)."""
    path: tuple[str, ...]
    """Where a level summary holds it (keys from the level's top)."""
    noise: str
    """``exact``, ``wilson`` (a share of seeded runs) or ``interval`` (a 95 % interval)."""
    doc: str
    """One line for the docs."""
    kind: str = "number"
    """``flag`` (true / false: no threshold), ``count``, ``share`` (0..1) or ``number``."""
    interval: tuple[str, ...] = ()
    """``interval`` noise: where the level summary holds the figure's 95 % interval (else the
    Wilson interval of the method's successes over its runs)."""


def _no_facts(world: World, result: MethodResult) -> dict[str, Any]:
    return {}


def _row_as_is(results: list[dict[str, Any]], row: dict[str, Any]) -> dict[str, Any]:
    return row


def _no_compare_facts(result: MethodResult, options: Any) -> dict[str, Any]:
    return {}


def _default_job_options(method: Method) -> Callable[[Any, int | None, Any], Any]:
    return lambda batch, seed, model: method.options()


#: How a batch can split a method into jobs (:attr:`Method.jobs`).
JOBS = ("level", "seeds", "models")


@dataclass(frozen=True)
class Method:
    """One registry entry: a method's name, options and run, and everything commands read of it.

    Only the first three fields are required; see the module docstring for an example entry.
    """

    name: str
    """The method's one name: JSON, trajectory files, ``--methods``, folder names."""
    options: type
    """Its options: a frozen dataclass, each field with its one default, and ``validate()``."""
    solve: Callable[[World, Any, Rng], MethodResult] = field(repr=False)
    """``(world, options, rng) -> MethodResult``."""
    doc: str = ""
    """What it is, in a few words."""
    label: str = ""
    """How tables and messages name it (default: the name)."""

    # -- what `stealthsim batch` runs for it
    jobs: str = "level"
    """``level``: one job per level; ``seeds``: one per seed ``0 .. runs-1``; ``models``: one
    per trained model given with ``--model`` (a training folder's seeds)."""
    batch_options: Callable[[Any, int | None, Any], Any] | None = field(default=None, repr=False)
    """``(batch options, seed, model) -> options`` of one job (default: ``options()``); the batch
    options are a :class:`stealthsim.batch.MethodOptions`."""
    cache_options: Callable[[Any], dict[str, Any]] | None = field(default=None, repr=False)
    """``(batch options) -> dict``: the batch options its jobs depend on (their cache keys)."""
    needs_model: bool = False
    """It replays trained models: ``--methods`` refuses it without ``--model``."""
    auto: bool = False
    """``--methods auto`` (the default) runs it (when its model is given, if it needs one)."""
    job_facts: Callable[[World, MethodResult], dict[str, Any]] = field(
        default=_no_facts, repr=False
    )
    """``(world, result) -> dict``: what a batch job keeps besides trajectories and metrics."""
    shared: Callable[[World, Any], dict[str, Any]] | None = field(default=None, repr=False)
    """``(world, batch options) -> dict``: what every job of it on one level shares, computed by
    a batch once per level in a job of its own (cached like any job, keyed by
    :attr:`shared_options`) and merged into each of its jobs' results before :attr:`summary`
    (QCON: the first-time player's facts at the replays' entry phases, for the verdict, which
    its model jobs then leave out, :attr:`batch_options`)."""
    shared_options: Callable[[Any], dict[str, Any]] | None = field(default=None, repr=False)
    """``(batch options) -> dict``: the batch options the :attr:`shared` job depends on (its
    cache key; default: :attr:`cache_options`)."""
    shared_doc: str = "shared facts"
    """What the :attr:`shared` job is, for progress lines (``level.yaml qcon: ...``)."""

    # -- how its runs become its summary row
    summary: Callable[[list[dict[str, Any]], dict[str, Any]], dict[str, Any]] = field(
        default=_row_as_is, repr=False
    )
    """``(job results, row) -> row``: a batch level's row of this method, from the common row
    (:func:`stealthsim.metrics.summarize_runs` over the successful runs, and ``reasons``) and
    its jobs' results (in seed order, with their :attr:`job_facts`)."""
    seeded: bool = False
    """Its runs come from several trained models (``seed`` in each trajectory): its success is
    reported over seeds and entry phases with a 95 % interval (:func:`success_over_seeds`)."""
    figures: tuple[Figure, ...] = ()
    """The level figures it measures (level summary keys, sweep CSV, table columns)."""

    # -- what two batches are compared by
    compared: tuple[LevelFigure, ...] = ()
    """Its figures of :data:`stealthsim.batch.baseline.FIGURES` (``method`` may be left empty)."""
    compared_metrics: tuple[tuple[str, str], ...] = ()
    """``(metric, what it is)``: risk metrics compared exactly as ``<name>_<metric>``, the mean
    over the successful runs (for a deterministic method)."""

    # -- reports and pictures
    report_row: Callable[[World, list[Trajectory]], dict[str, Any]] | None = field(
        default=None, repr=False
    )
    """``(world, its runs) -> dict``: what ``stealthsim report`` adds to its row of means
    (``stats.json``), e.g. QCON's ``success`` over seeds and entry phases."""
    draw_paths: Callable[[Any, World, dict[str, Any]], None] | None = field(
        default=None, repr=False
    )
    """``(figure, world, its row of means)``: drawn over its paths picture in reports."""
    diff_paths: bool = False
    """``stealthsim diff`` draws its successful paths on both versions."""
    notes: Callable[[dict[str, Any]], list[str]] | None = field(default=None, repr=False)
    """``(its row) -> lines``: what it says in words of its compare entry, batch row or report
    row of means (all hold its facts); printed under compare's table, beside solve's and
    render's output, and a section of reports."""

    columns: tuple[tuple[str, str], ...] = ()
    """``(key, header)``: table columns of its own beside the figures' (solve's and batch's
    tables, when it ran), filled by :attr:`cells`."""
    cells: Callable[[dict[str, Any]], dict[str, Any]] | None = field(default=None, repr=False)
    """``(its row) -> {key: cell}``: the :attr:`columns`' cells from its facts."""
    verdict: Callable[[dict[str, Any]], dict[str, Any] | None] | None = field(
        default=None, repr=False
    )
    """``(its row) -> verdict or None``: whether its number measures the level or itself
    (QCON's :func:`qcon_verdict`: ``kind``, ``sentence``, counts), for a method whose number
    needs one; its kind is a table column and its sentence is said under tables and in reports."""

    # -- how `stealthsim compare` runs it
    compare_options: Callable[[Any], Any] | None = field(default=None, repr=False)
    """``(the compare call's request) -> options``: from its ``runs``, ``seed`` and ``rrt``
    (:func:`stealthsim.api.compare`; default: ``options()``). Not used for a
    :attr:`needs_model` method, whose models compare trains or loads first."""
    warm_up: Callable[[], None] | None = field(default=None, repr=False)
    """Compiles its kernels before it is timed (its ``seconds`` leave numba's warm-up out)."""
    compare_facts: Callable[[MethodResult, Any], dict[str, Any]] = field(
        default=_no_compare_facts, repr=False
    )
    """``(result, options) -> dict``: what its compare entry holds besides the runs' figures."""
    steps_are: str = ""
    """What its ``steps`` figure means, when that needs saying (in compare's table and JSON)."""

    def __post_init__(self) -> None:
        if self.jobs not in JOBS:
            known = ", ".join(JOBS)
            raise ValueError(f"{self.name}: jobs must be one of {known}, not {self.jobs!r}")

    @property
    def title(self) -> str:
        """How tables and messages name it: :attr:`label`, else the name."""
        return self.label or self.name

    @property
    def expects(self) -> tuple[str, ...]:
        """The ``expect`` keys it feeds (each key of ``EXPECTATIONS`` names its method)."""
        from stealthsim.level.expectations import EXPECTATIONS

        return tuple(e.name for e in EXPECTATIONS if e.method == self.name)

    def job_options(self, batch: Any, seed: int | None, model: Any = None) -> Any:
        """The options of one batch job (:attr:`batch_options`, default: ``options()``)."""
        make = self.batch_options or _default_job_options(self)
        return make(batch, seed, model)

    def key_options(self, batch: Any) -> dict[str, Any]:
        """The batch options its jobs depend on (:attr:`cache_options`, default: none)."""
        return {} if self.cache_options is None else self.cache_options(batch)

    def shared_key_options(self, batch: Any) -> dict[str, Any]:
        """The batch options its :attr:`shared` job depends on (default: :meth:`key_options`)."""
        if self.shared_options is None:
            return self.key_options(batch)
        return self.shared_options(batch)

    def level_figures(self, row: dict[str, Any] | None) -> dict[str, Any]:
        """:attr:`figures` read from its summary ``row`` (``None`` each when it did not run)."""
        return {f.key: _at(row, f.path) for f in self.figures}

    def run(self, world: World, options: Any = None, rng: Rng = None) -> list[Trajectory]:
        """The trajectories of :meth:`solve`."""
        return solve(self.name, world, options, rng).trajectories


def _at(row: Any, path: tuple[str, ...]) -> Any:
    for key in path:
        if not isinstance(row, dict):
            return None
        row = row.get(key)
    return row


def _solve_optimal(world: World, options: OptimalOptions, rng: Rng) -> MethodResult:
    from stealthsim.planners.search import plan_optimal

    result = plan_optimal(world)
    return MethodResult(
        "optimal",
        [result.to_trajectory(world.name)],
        {
            "solvable": bool(result.solvable),
            "optimal_steps": None if result.optimal_steps is None else int(result.optimal_steps),
            "explored_steps": int(result.explored_steps),
        },
    )


def _solve_rrt(world: World, options: RrtOptions, rng: Rng) -> MethodResult:
    from stealthsim.planners.rrt import plan_rrt, rrt_trajectories

    config = options.config()
    if isinstance(rng, np.random.Generator):  # every run draws from the one generator, in turn
        results = [plan_rrt(world, config, rng=rng) for _ in range(options.runs)]
        return MethodResult("rrt", [r.to_trajectory(world.name) for r in results], {"seeds": None})
    first = options.seed if rng is None else int(rng)
    trajectories = rrt_trajectories(world, options.runs, seed=first, config=config)
    return MethodResult("rrt", trajectories, {"seeds": list(range(first, first + options.runs))})


def _solve_qcon(world: World, options: QconOptions, rng: Rng) -> MethodResult:
    from stealthsim.agent.replay import foresight_for, simulate
    from stealthsim.agent.shipped import is_shipped
    from stealthsim.interrupts import share_work
    from stealthsim.kernels import ready

    trajectories: list[Trajectory] = []
    outcomes: list[list[bool]] = []
    models = options.resolved()
    digests = list(options.trained_levels) or [None] * len(models)
    trained = [_trained_here(world, m, d) for m, d in zip(models, digests, strict=True)]
    converged = list(options.converged) or [None] * len(models)  # on its training levels
    shipped = [is_shipped(m) for m in models]
    # the first-time player at the same entry phases, for the verdict. It plays first: on a
    # cold start a forked process compiles the replay meanwhile (stealthsim.kernels in compare)
    players = player_facts(world, options.runs, options.max_steps) if options.player else None
    wary = [foresight_for(m, world, h) for m, h in zip(models, trained, strict=True)]
    jobs = [
        partial(simulate, m, world, runs=options.runs, max_steps=options.max_steps, foresight=f)
        for m, f in zip(models, wary, strict=True)
    ]
    if any(wary):  # a first time here, the player's foresight: Python, a second a model
        ready("replay")  # the child compiling the replay, if any, is this process's to wait for
        runs = share_work(jobs, "replaying", lambda i: f"seed {models[i].config.seed}")
    else:  # compiled replays, milliseconds each: not worth a process
        runs = [job() for job in jobs]
    for model, replays, here, ok, ship in zip(
        models, runs, trained, converged, shipped, strict=True
    ):
        for t in replays:  # each run says whose it is, so saved runs still give the verdict
            t.extra.update(
                seed=int(model.config.seed), trained_here=here, converged=ok, shipped=ship
            )
            if options.max_steps is not None:  # saved runs judge their phases by the same limit
                t.extra["max_steps"] = int(options.max_steps)
        trajectories.extend(replays)
        outcomes.append([bool(t.success) for t in replays])
    facts: dict[str, Any] = {
        "model_seeds": [int(m.config.seed) for m in models],
        "outcomes": outcomes,
        "converged": converged,
        "trained_here": trained,
        "shipped_model": shipped,
    }
    if players is not None:
        facts.update(players)
        facts["verdict"] = qcon_verdict(facts)
    return MethodResult("qcon", trajectories, facts)


def player_facts(world: World, runs: int, max_steps: int | None = None) -> dict[str, Any]:
    """The first-time player at QCON's ``runs`` entry phases: what the verdict sets beside them.

    ``entry_safe`` (the exact search's verdict per phase, with the same step limit: the one the
    replays are judged by), ``fair`` (whether the first-time player gets through at each) and
    ``player_unfair`` (how many of its captures were unfair moments).
    """
    from stealthsim.agent.firsttime import firsttime_runs

    players = firsttime_runs(world, runs, max_steps=max_steps)
    return {
        "entry_safe": list(players.entry_safe),
        "fair": list(players.fair),
        "player_unfair": len(players.unfair),
    }


def _trained_here(world: World, model: Any, digests: Sequence[str] | None) -> bool | None:
    """Whether ``model`` was trained on ``world``: by content, not by name.

    With its training levels' ``digests`` recorded (its training summary), whether the world's
    :attr:`~stealthsim.world.World.digest` is one of them. Without: ``False`` when the model
    file's training levels do not name the world, else ``None`` (unknown: a level of the same
    name may differ, e.g. a copy with a guard's speed changed).
    """
    if digests is not None:
        return world.digest in digests
    return None if world.name in (model.info.get("levels") or ()) else False


def qcon_verdict(facts: dict[str, Any]) -> dict[str, Any]:
    """The verdict (:func:`~stealthsim.metrics.verdict.agent_verdict`) of QCON's facts, as JSON.

    ``facts`` holds ``entry_safe`` and ``fair`` per phase, ``outcomes[seed][phase]``,
    ``model_seeds`` and, per seed, ``converged``, ``trained_here`` and ``shipped_model`` (``None``
    when unknown),
    and ``player_unfair``, the count of the first-time player's unfair captures at those
    phases (absent or ``None``: unknown; a level it never gets through is ``unfair`` only with
    at least one).
    """
    from stealthsim.metrics.verdict import agent_verdict

    k = len(facts["outcomes"])
    return agent_verdict(
        facts["entry_safe"],
        facts["fair"],
        facts["outcomes"],
        facts.get("converged") or [None] * k,
        seeds=facts.get("model_seeds"),
        trained_here=facts.get("trained_here") or [None] * k,
        unfair_moments=facts.get("player_unfair"),
        shipped=facts.get("shipped_model") or [None] * k,
    ).to_dict()


def _solve_firsttime(world: World, options: FirstTimeOptions, rng: Rng) -> MethodResult:
    """The first-time player at each entry phase.

    Facts: ``phases``, ``fair`` and ``entry_safe`` per phase, ``fair_phases`` (the counts,
    :func:`~stealthsim.metrics.fairness.fair_share`) and ``unfair_moments``.
    """
    from stealthsim.agent.firsttime import firsttime_runs

    result = firsttime_runs(world, options.runs, options.config)
    return MethodResult("firsttime", result.trajectories, result.facts())


def entry_safe(world: World, runs: int) -> list[bool]:
    """Whether the exact search reaches the goal unseen from each of ``runs`` entry phases.

    The phases are the greedy replays' (:func:`~stealthsim.agent.replay.entry_phases`).
    """
    from stealthsim.agent.replay import entry_phases
    from stealthsim.planners.search import entry_safety

    return [bool(s) for s in entry_safety(world, entry_phases(world, runs))]


def success_over_seeds(world: World, trajectories: Sequence[Trajectory]) -> dict[str, Any] | None:
    """The success of a seeded method's runs over seeds and entry phases, with its interval.

    :func:`stealthsim.metrics.success_over_seeds` of ``trajectories`` (grouped by their
    ``seed``; ``None`` unless every seed has as many runs); when every seed entered at the same
    ``phase`` values, the figures over safe phases use
    :func:`~stealthsim.planners.search.entry_safety` at those phases.
    """
    from stealthsim.metrics import success_over_seeds as over_seeds

    by_seed: dict[Any, list[Trajectory]] = {}
    for tr in trajectories:
        by_seed.setdefault(tr.extra.get("seed"), []).append(tr)
    groups = list(by_seed.values())
    safe = None
    phases = [[tr.extra.get("phase") for tr in g] for g in groups]
    same = all(p == phases[0] for p in phases)
    if groups and same and all(_step(p) for p in phases[0]) and _limit_usable(world, trajectories):
        from stealthsim.planners.search import entry_safety

        limit = _runs_max_steps(trajectories)
        safe = [bool(x) for x in entry_safety(world, phases[0], max_steps=limit)]
    return over_seeds(trajectories, safe)


# -- the entries ---------------------------------------------------------------------------------
def _optimal_facts(world: World, result: MethodResult) -> dict[str, Any]:
    from stealthsim.level.expectations import SAFE_PHASE_RUNS

    return {**result.facts, "entry_safe": entry_safe(world, SAFE_PHASE_RUNS)}


def _optimal_row(results: list[dict[str, Any]], row: dict[str, Any]) -> dict[str, Any]:
    first = results[0]
    out = {
        "solvable": first["solvable"],
        "optimal_steps": first["optimal_steps"],
        "explored_steps": first["explored_steps"],
        **row,
    }
    if first.get("entry_safe") is not None:
        safe = [bool(x) for x in first["entry_safe"]]
        out["entry_safe"] = safe
        out["safe_phase_share"] = round(sum(safe) / len(safe), 9) if safe else None
    return out


def _rrt_row(results: list[dict[str, Any]], row: dict[str, Any]) -> dict[str, Any]:
    return {**row, "seeds": [r["seed"] for r in results]}


#: What a QCON job, compare entry and summary row keep of the verdict's facts.
_VERDICT_FACTS = (
    "entry_safe",
    "fair",
    "converged",
    "trained_here",
    "shipped_model",
    "player_unfair",
)


def _qcon_job_options(batch: Any, seed: int | None, model: Any) -> QconOptions:
    converged = tuple(batch.converged)
    trained = tuple(getattr(batch, "trained_levels", ()))
    i = int(seed or 0)
    return QconOptions(
        models=(model,),
        runs=batch.runs,
        converged=converged[i : i + 1] if converged else (),
        trained_levels=trained[i : i + 1] if trained else (),
        player=False,  # played once per level by the shared job (_qcon_shared)
    )


def _qcon_shared(world: World, batch: Any) -> dict[str, Any]:
    return player_facts(world, batch.runs)


def _qcon_cache_options(batch: Any) -> dict[str, Any]:
    converged = list(batch.converged)
    trained = [None if d is None else list(d) for d in getattr(batch, "trained_levels", ())]
    return {
        "runs": batch.runs,
        **({"converged": converged} if converged else {}),
        **({"trained_levels": trained} if trained else {}),
    }


def _qcon_facts(world: World, result: MethodResult) -> dict[str, Any]:
    facts = result.facts
    kept = {k: facts[k] for k in _VERDICT_FACTS if k in facts}  # the player's: shared
    return {"model_seed": facts["model_seeds"][0], **kept}


def _qcon_compare_facts(result: MethodResult, options: QconOptions) -> dict[str, Any]:
    keep = ("model_seeds", "outcomes", *_VERDICT_FACTS, "verdict")
    return {k: result.facts[k] for k in keep}


def _qcon_report_row(world: World, runs: list[Trajectory]) -> dict[str, Any]:
    success = success_over_seeds(world, runs)
    if success is None:
        return {}
    if not _limit_usable(world, runs):
        return {"success": success}
    return {"success": success, **_runs_verdict(world, runs)}


#: A runs file's ``max_steps`` beyond this many times the level's horizon is no replay's: the
#: exact search and the first-time player would walk that many steps per phase (a hang).
MAX_STEPS_PER_HORIZON = 100


def _step(value: Any) -> bool:
    """Whether ``value`` (from a runs file) is a world step: an int in 0..2**62."""
    return type(value) is int and 0 <= value <= 1 << 62


def _limit_usable(world: World, runs: Sequence[Trajectory]) -> bool:
    """Whether the runs' step limit is one to search with: none, or 1..100 x the horizon."""
    limit = _runs_max_steps(runs)
    return limit is None or 1 <= limit <= MAX_STEPS_PER_HORIZON * world.horizon_requested


def _runs_max_steps(runs: Sequence[Trajectory]) -> int | None:
    """The step limit the runs were replayed with (their ``max_steps``; None: the horizon)."""
    limits = {tr.extra.get("max_steps") for tr in runs}
    limit = limits.pop() if len(limits) == 1 else None
    return int(limit) if type(limit) is int else None


def _runs_verdict(world: World, runs: list[Trajectory]) -> dict[str, Any]:
    """The verdict of saved QCON runs, when every seed entered at the replays' own phases.

    Their training is not in the runs: each seed's convergence is unknown, unless the runs
    say (``converged`` and ``trained_here`` in their extra fields).
    """
    from stealthsim.agent.firsttime import firsttime_runs
    from stealthsim.agent.replay import entry_phases

    by_seed: dict[Any, list[Trajectory]] = {}
    for tr in runs:
        by_seed.setdefault(tr.extra.get("seed"), []).append(tr)
    groups = list(by_seed.values())
    n = len(groups[0])
    phases = [int(p) for p in entry_phases(world, n)]
    if any([tr.extra.get("phase") for tr in g] != phases for g in groups):
        return {}
    players = firsttime_runs(world, n, max_steps=_runs_max_steps(runs))
    facts = {
        "model_seeds": [g[0].extra.get("seed") for g in groups],
        "outcomes": [[bool(tr.success) for tr in g] for g in groups],
        "entry_safe": list(players.entry_safe),
        "fair": list(players.fair),
        "converged": [g[0].extra.get("converged") for g in groups],
        "trained_here": [g[0].extra.get("trained_here") for g in groups],
        "shipped_model": [g[0].extra.get("shipped") for g in groups],
        "player_unfair": len(players.unfair),
    }
    if any(not isinstance(s, int) for s in facts["model_seeds"]):
        facts["model_seeds"] = list(range(len(groups)))
    return {**facts, "verdict": qcon_verdict(facts)}


def _qcon_row(results: list[dict[str, Any]], row: dict[str, Any]) -> dict[str, Any]:
    from stealthsim.metrics import success_over_seeds as over_seeds

    out = {**row, "model_seeds": [r.get("model_seed") for r in results]}
    trajectories = [t for r in results for t in r["trajectories"]]
    out["success"] = over_seeds(trajectories, results[0].get("entry_safe"))
    # the mean over seeds and phases (every model has the same entry phases)
    out["success_rate"] = out["success"]["success_rate"]
    if all("fair" in r for r in results):
        facts = {
            "model_seeds": out["model_seeds"],
            "outcomes": [[bool(t["success"]) for t in r["trajectories"]] for r in results],
            "entry_safe": list(results[0]["entry_safe"]),
            "fair": list(results[0]["fair"]),
            "converged": [r["converged"][0] for r in results],
            "trained_here": [r["trained_here"][0] for r in results],
            "shipped_model": [(r.get("shipped_model") or [None])[0] for r in results],
            "player_unfair": results[0].get("player_unfair"),
        }
        out.update(facts)
        out["verdict"] = qcon_verdict(facts)
    return out


def _qcon_notes(row: dict[str, Any]) -> list[str]:
    verdict = row.get("verdict")
    return [] if verdict is None else [verdict["sentence"]]


def _qcon_cells(row: dict[str, Any]) -> dict[str, Any]:
    verdict = row.get("verdict")
    return {"verdict": "–" if verdict is None else verdict["kind"]}


#: What an RRT's ``steps`` is: said next to the number in compare's table and JSON.
RRT_STEPS_NOTE = (
    "arrival time: the RRT samples time up to the horizon, so a path may creep or wait long "
    "before it arrives; path_length is the walk in cells and waits the steps it stands still"
)


def _rrt_warm_up() -> None:
    from stealthsim.planners import rrt as rrt_planner

    rrt_planner.warm_up()


def _rrt_compare_facts(result: MethodResult, options: RrtOptions) -> dict[str, Any]:
    from dataclasses import asdict

    return {"seeds": result.facts["seeds"], "config": asdict(options.config())}


def _firsttime_report_row(world: World, runs: list[Trajectory]) -> dict[str, Any]:
    from stealthsim.agent.firsttime import facts_of_runs

    return facts_of_runs(world, runs) or {}


def _firsttime_notes(row: dict[str, Any]) -> list[str]:
    from stealthsim.metrics.fairness import fairness_lines

    return fairness_lines(row) if "fair" in row and "entry_safe" in row else []


def _firsttime_cells(row: dict[str, Any]) -> dict[str, Any]:
    from stealthsim.metrics.fairness import fairness_row

    return fairness_row(row)


def _firsttime_draw(fig: Any, world: World, row: dict[str, Any]) -> None:
    from stealthsim.render.unfair import mark_unfair

    mark_unfair(fig, world, row.get("unfair_moments", []))


def _firsttime_row(results: list[dict[str, Any]], row: dict[str, Any]) -> dict[str, Any]:
    from stealthsim.metrics.fairness import batch_summary

    return {**row, **batch_summary(results[0])}


#: The risk metrics two batches compare of the optimal path.
_OPTIMAL_COMPARED = (
    ("danger", "danger (1/l^2)"),
    ("danger3", "danger (1/l^3)"),
    ("danger_seen", "danger weighted by exposure"),
    ("line_of_sight", "line of sight"),
    ("near_miss", "near miss"),
)

#: Every method, in report order.
REGISTRY: dict[str, Method] = {
    m.name: m
    for m in (
        Method(
            "optimal",
            OptimalOptions,
            _solve_optimal,
            "the exact search",
            auto=True,
            job_facts=_optimal_facts,
            summary=_optimal_row,
            figures=(
                Figure("solvable", ("solvable",), "solvable", "flag"),
                Figure("optimal_steps", ("optimal_steps",), "optimal steps", "count"),
                Figure("safe_phase_share", ("safe_phase_share",), kind="share"),
            ),
            compared=(
                LevelFigure(
                    "solvable",
                    "",
                    ("solvable",),
                    "exact",
                    "the exact search reaches the goal unseen",
                    kind="flag",
                ),
                LevelFigure(
                    "optimal_steps",
                    "",
                    ("optimal_steps",),
                    "exact",
                    "the exact search's earliest arrival, steps",
                    kind="count",
                ),
                LevelFigure(
                    "safe_phases",
                    "",
                    ("safe_phase_share",),
                    "exact",
                    "share of entry phases from which the goal is reachable unseen",
                    kind="share",
                ),
            ),
            compared_metrics=_OPTIMAL_COMPARED,
            diff_paths=True,
        ),
        Method(
            "rrt",
            RrtOptions,
            _solve_rrt,
            "the space-time RRT baseline",
            label="RRT",
            jobs="seeds",
            auto=True,
            batch_options=lambda batch, seed, model: RrtOptions(
                iterations=batch.rrt_iterations,
                goal_bias=batch.rrt_goal_bias,
                runs=1,
                seed=int(seed or 0),
            ),
            cache_options=lambda batch: {
                "iterations": batch.rrt_iterations,
                "goal_bias": batch.rrt_goal_bias,
            },
            summary=_rrt_row,
            compare_options=lambda ask: RrtOptions(runs=ask.runs, seed=ask.seed, **ask.rrt),
            warm_up=_rrt_warm_up,
            compare_facts=_rrt_compare_facts,
            steps_are=RRT_STEPS_NOTE,
            figures=(Figure("rrt_success", ("success_rate",), "RRT success", "share"),),
            compared=(
                LevelFigure(
                    "rrt_success",
                    "",
                    ("rrt_success",),
                    "wilson",
                    "share of RRT runs reaching the goal",
                    kind="share",
                ),
            ),
        ),
        Method(
            "qcon",
            QconOptions,
            _solve_qcon,
            "greedy replays of a trained QCON agent",
            label="QCON",
            jobs="models",
            auto=True,
            needs_model=True,
            batch_options=_qcon_job_options,
            cache_options=_qcon_cache_options,  # and the job's own model
            job_facts=_qcon_facts,
            shared=_qcon_shared,
            shared_options=lambda batch: {"runs": batch.runs},
            shared_doc="first-time player",
            summary=_qcon_row,
            seeded=True,
            compare_facts=_qcon_compare_facts,
            report_row=_qcon_report_row,
            notes=_qcon_notes,
            columns=(("verdict", "verdict"),),
            cells=_qcon_cells,
            verdict=lambda row: row.get("verdict"),
            figures=(
                Figure("agent_success", ("success_rate",), "QCON success", "share", "qcon_success"),
                Figure("agent_interval", ("success", "interval"), kind="interval"),
            ),
            compared=(
                LevelFigure(
                    "agent_success",
                    "",
                    ("agent_success",),
                    "interval",
                    "share of QCON greedy replays reaching the goal",
                    kind="share",
                    interval=("agent_interval",),
                ),
            ),
        ),
        Method(
            "firsttime",
            FirstTimeOptions,
            _solve_firsttime,
            "a player who knows only what it has seen",
            label="first-time",
            job_facts=lambda world, result: dict(result.facts),  # plain data already
            summary=_firsttime_row,
            compare_options=lambda ask: FirstTimeOptions(runs=ask.runs),
            compare_facts=lambda result, options: dict(result.facts),
            report_row=_firsttime_report_row,
            draw_paths=_firsttime_draw,
            notes=_firsttime_notes,
            columns=(
                ("safe_phases", "safe phases"),
                ("fair_phases", "fair phases"),
                ("unfair", "unfair moments"),
            ),
            cells=_firsttime_cells,
            figures=(Figure("fair_phase_share", ("fair_phase_share",), kind="share"),),
            compared=(
                LevelFigure(
                    "fair_phases",
                    "",
                    ("fair_phase_share",),
                    "exact",
                    "share of entry phases the first-time player gets through",
                    kind="share",
                ),
            ),
        ),
    )
}
#: The method names, in report order (as the registry stood at import; :func:`names` is live).
NAMES: tuple[str, ...] = tuple(REGISTRY)


def names() -> tuple[str, ...]:
    """Every registered method's name, in report order."""
    return tuple(REGISTRY)


def in_order(chosen: Iterable[str]) -> tuple[str, ...]:
    """``chosen`` in report order (names the registry does not hold are left out)."""
    wanted = set(chosen)
    return tuple(n for n in REGISTRY if n in wanted)


def order_of(name: str) -> int:
    """Where method ``name`` comes in report order (unknown names last)."""
    order = names()
    return order.index(name) if name in order else len(order)


def auto_methods(has_model: bool) -> tuple[str, ...]:
    """What ``--methods auto`` runs: every :attr:`Method.auto` method whose needs are met."""
    return tuple(m.name for m in REGISTRY.values() if m.auto and (has_model or not m.needs_model))


def needs_model(chosen: Iterable[str]) -> bool:
    """Whether any of ``chosen`` replays trained models (unknown names do not)."""
    return any(REGISTRY[n].needs_model for n in chosen if n in REGISTRY)


def level_figures(rows: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Every method's :attr:`~Method.figures` from its summary row (``rows[name]``), in order."""
    out: dict[str, Any] = {}
    for method in REGISTRY.values():
        out.update(method.level_figures(rows.get(method.name)))
    return out


def table_figures(chosen: Iterable[str] | None = None) -> list[tuple[Method, Figure]]:
    """The figures that are table columns (a header), of ``chosen`` methods or of all."""
    wanted = None if chosen is None else set(chosen)
    return [
        (m, f)
        for m in REGISTRY.values()
        if wanted is None or m.name in wanted
        for f in m.figures
        if f.header
    ]


def compared_figures() -> tuple[LevelFigure, ...]:
    """What two batches are compared by, in report order.

    Each method's :attr:`~Method.compared` figures, then each method's
    :attr:`~Method.compared_metrics` (``<name>_<metric>``).
    """
    from dataclasses import replace

    out = [replace(f, method=f.method or m.name) for m in REGISTRY.values() for f in m.compared]
    for m in REGISTRY.values():
        for metric, doc in m.compared_metrics:
            out.append(
                LevelFigure(
                    f"{m.name}_{metric}",
                    m.name,
                    ("methods", m.name, f"mean_{metric}_success"),
                    "exact",
                    f"{doc} of the {m.name} path",
                )
            )
    return tuple(out)


def get_method(name: str) -> Method:
    """The registry entry of ``name``.

    Raises
    ------
    StealthsimError
        For a name the registry does not hold; the message lists the known ones.
    """
    method = REGISTRY.get(name)
    if method is None:
        raise StealthsimError(f"unknown method {name!r} (choose from {', '.join(names())})")
    return method


def solve(name: str, world: World, options: Any = None, rng: Rng = None) -> MethodResult:
    """Run method ``name`` on ``world``: its trajectories and facts.

    Parameters
    ----------
    name
        A name of :data:`NAMES`.
    world
        The compiled level.
    options
        The method's options dataclass (default: its defaults); QCON has no default model.
    rng
        RRT only: a first seed (overriding ``options.seed``), or one generator every run draws
        from in turn; the other methods are deterministic and ignore it.
    """
    method = get_method(name)
    options = method.options() if options is None else options
    if not isinstance(options, method.options):
        raise TypeError(f"{name} takes {method.options.__name__}, got {type(options).__name__}")
    options.validate()
    return method.solve(world, options, rng)


def run(name: str, world: World, options: Any = None, rng: Rng = None) -> list[Trajectory]:
    """The trajectories of :func:`solve`."""
    return solve(name, world, options, rng).trajectories
