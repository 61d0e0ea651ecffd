"""The methods layer: one registry from a method's name to how it runs on a :class:`World`.

Every command that runs "a method" (``compare``, ``batch``, ``sweep``, ``report``) goes through
:func:`solve` or :func:`run`; none of them dispatches on the name itself. A method is one
:class:`Method` entry in :data:`REGISTRY`: its name, its options (one frozen dataclass, each field
with its one default), and a function ``(world, options, rng) -> MethodResult``. Adding a method
is adding one entry here.

* ``optimal``: the exact space-time search (:func:`~stealthsim.planners.search.plan_optimal`);
  no options, no randomness; one trajectory (unsuccessful, ``reason: "no_path"``, when the level
  is unsolvable).
* ``rrt``: the space-time RRT (:func:`~stealthsim.planners.rrt.plan_rrt`), ``runs`` runs with
  seeds ``seed .. seed + runs - 1``, one generator each (so a run is the same whether it is run
  alone or among others).
* ``qcon``: greedy replays of trained QCON models (:func:`~stealthsim.agent.replay.simulate`),
  ``runs`` entry phases per model, each trajectory tagged with its model's training ``seed``.
* ``firsttime``: the first-time player (:mod:`stealthsim.planners.firsttime`), ``runs`` entry
  phases; deterministic.

The defaults of :class:`RrtOptions` are the planner's own (:class:`~stealthsim.planners.rrt.
RrtConfig`), read from it rather than restated; ``stealthsim batch`` runs a smaller budget of its
own (:data:`stealthsim.batch.BATCH_RRT_ITERATIONS`) and says so in its help.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stealthsim.errors import StealthsimError
from stealthsim.planners.rrt import RrtConfig
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

__all__ = [
    "DEFAULT_RUNS",
    "FirstTimeOptions",
    "NAMES",
    "REGISTRY",
    "Method",
    "MethodResult",
    "OptimalOptions",
    "QconOptions",
    "RrtOptions",
    "get_method",
    "run",
    "solve",
]

#: Runs per method when a command does not say: RRT seeds, QCON entry phases per model.
DEFAULT_RUNS = 10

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
        if self.runs < 1:
            raise StealthsimError(f"RRT runs must be at least 1, got {self.runs}")
        if self.seed < 0:
            raise StealthsimError(f"RRT seed must be >= 0, got {self.seed}")
        self.config().validate()


@dataclass(frozen=True)
class QconOptions:
    """Which trained QCON models replay, and at how many entry phases each."""

    models: tuple[Any, ...] = field(default=(), repr=False)
    """The :class:`~stealthsim.agent.QconModel` of each training seed, in seed order."""
    runs: int = DEFAULT_RUNS
    """Greedy replays per model, entering at ``runs`` phases spread over the enemies' cycle."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` when there is no model or no run."""
        if not self.models:
            raise StealthsimError("qcon needs a trained model (--model MODEL.npz)")
        if self.runs < 1:
            raise StealthsimError(f"QCON runs must be at least 1, got {self.runs}")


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
        successes) and ``entry_safe`` (whether the exact search reaches the goal unseen from each
        entry phase the replays used).
    """

    method: str
    trajectories: list[Trajectory]
    facts: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Method:
    """One registry entry: a name, its options' type and how it runs."""

    name: str
    options: type
    solve: Callable[[World, Any, Rng], MethodResult] = field(repr=False)
    doc: str = ""

    def run(self, world: World, options: Any = None, rng: Rng = None) -> list[Trajectory]:
        """The trajectories of :meth:`solve`."""
        return solve(self.name, world, options, rng).trajectories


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
    from stealthsim.agent.replay import entry_phases, simulate
    from stealthsim.planners.search import entry_safety

    trajectories: list[Trajectory] = []
    outcomes: list[list[bool]] = []
    for model in options.models:
        replays = simulate(model, world, runs=options.runs)
        for t in replays:
            t.extra["seed"] = int(model.config.seed)
        trajectories.extend(replays)
        outcomes.append([bool(t.success) for t in replays])
    safe = entry_safety(world, entry_phases(world, options.runs))
    return MethodResult(
        "qcon",
        trajectories,
        {
            "model_seeds": [int(m.config.seed) for m in options.models],
            "outcomes": outcomes,
            "entry_safe": [bool(s) for s in safe],
        },
    )


@dataclass(frozen=True)
class FirstTimeOptions:
    """How the first-time player plays (defaults: the planner's own, :class:`FirstTimeConfig`)."""

    runs: int = DEFAULT_RUNS
    """Entry phases, spread over the enemies' cycle as QCON's replays enter."""
    config: Any = None
    """A :class:`~stealthsim.planners.firsttime.FirstTimeConfig` (``None``: its defaults)."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        if self.runs < 1:
            raise StealthsimError(f"first-time runs must be at least 1, got {self.runs}")
        if self.config is not None:
            self.config.validate()


def _solve_firsttime(world: World, options: FirstTimeOptions, rng: Rng) -> MethodResult:
    """The first-time player at each entry phase.

    Facts: ``phases``, ``fair`` and ``entry_safe`` per phase, ``fair_phases`` (the counts,
    :func:`~stealthsim.metrics.fairness.fair_share`) and ``unfair_moments``.
    """
    from stealthsim.planners.firsttime import firsttime_runs

    result = firsttime_runs(world, options.runs, options.config)
    return MethodResult("firsttime", result.trajectories, result.facts())


#: Every method, in report order.
REGISTRY: dict[str, Method] = {
    m.name: m
    for m in (
        Method("optimal", OptimalOptions, _solve_optimal, "the exact space-time search"),
        Method("rrt", RrtOptions, _solve_rrt, "the space-time RRT baseline"),
        Method("qcon", QconOptions, _solve_qcon, "greedy replays of a trained QCON agent"),
        Method(
            "firsttime", FirstTimeOptions, _solve_firsttime, "a player who knows only what it saw"
        ),
    )
}
#: The method names, in report order.
NAMES: tuple[str, ...] = tuple(REGISTRY)


def get_method(name: str) -> Method:
    """The registry entry of ``name``.

    Raises
    ------
    StealthsimError
        For a name the registry does not hold; the message lists the known ones.
    """
    method = REGISTRY.get(name)
    if method is None:
        raise StealthsimError(f"unknown method {name!r} (choose from {', '.join(NAMES)})")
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
