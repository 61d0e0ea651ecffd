"""Methods side by side on one level: what ``stealthsim compare`` computes and writes.

:func:`compare` runs each method through :mod:`stealthsim.methods` (training QCON first when no
model is given, through the model cache of :mod:`stealthsim.api.training`) and returns a
:class:`Comparison`: per-method summaries, the trajectories, and :meth:`Comparison.save`, which
writes ``compare.json``, ``METHOD/trajectories.json`` and (optionally) the pictures, exactly as
the command does.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from functools import partial
from pathlib import Path
from typing import Any

from stealthsim.api.levels import level_paths, load_world
from stealthsim.errors import StealthsimError
from stealthsim.methods import RRT_STEPS_NOTE
from stealthsim.trajectory import Trajectory

__all__ = [
    "RRT_STEPS_NOTE",
    "TABLE_STATS",
    "Comparison",
    "compare",
    "method_entry",
    "steps_are",
    "table_rows",
    "verdict_of",
]

#: The statistics ``compare`` shows in its table, and their headers (compare.json has them all).
TABLE_STATS = {
    "steps": "steps",
    "path_length": "length, cells",
    "turns": "turns",
    "waits": "waits",
    "danger": "danger",
}

Progress = Callable[[dict[str, Any]], None]


@dataclass
class Comparison:
    """What :func:`compare` found: one entry per method, in the order asked.

    Attributes
    ----------
    world
        The compared level.
    file
        The level file compared (``None`` when a ``World`` was given).
    search
        The exact search's facts: ``solvable``, ``optimal_steps``, ``explored_steps``.
    methods
        Per method, the entry ``compare.json`` holds: ``runs``, ``successes``,
        ``success_rate``, metric means (``mean_<metric>_all`` and ``mean_<metric>_success``),
        ``trajectories`` (every run with its metrics), ``seconds`` and the method's own facts.
    """

    world: Any
    file: str | None
    search: dict[str, Any]
    methods: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def summary(self) -> dict[str, dict[str, Any]]:
        """Per method, its entry without the trajectories (success, means, timings, facts)."""
        return {
            m: {k: v for k, v in e.items() if k != "trajectories"} for m, e in self.methods.items()
        }

    @property
    def trajectories(self) -> dict[str, list[Trajectory]]:
        """Per method, its runs as :class:`~stealthsim.trajectory.Trajectory` objects."""
        return {m: [_trajectory(r) for r in e["trajectories"]] for m, e in self.methods.items()}

    def to_dict(self) -> dict[str, Any]:
        """The ``compare.json`` document (without ``plots``, which :meth:`save` adds)."""
        return {
            "level": self.world.name,
            "file": self.file,
            "solvable": self.search["solvable"],
            "optimal_steps": self.search["optimal_steps"],
            "methods": self.methods,
        }

    def save(self, out_dir: str | os.PathLike[str], *, pictures: bool = True) -> dict[str, Any]:
        """Write what ``stealthsim compare --out DIR`` writes, into ``out_dir``.

        Parameters
        ----------
        out_dir
            The folder: ``METHOD/trajectories.json`` per method, ``compare.json`` and, with
            ``pictures``, ``compare.png`` and one ``compare-METHOD.png`` per method.
        pictures
            Draw the pictures (matplotlib; slower). Their file names go under ``plots``.

        Returns
        -------
        dict
            The ``compare.json`` document written.
        """
        from stealthsim.io import write_json
        from stealthsim.trajectory import save_trajectories

        out = Path(out_dir)
        for name, entry in self.methods.items():  # each method's runs, for render, stats, report
            save_trajectories(
                out / name / "trajectories.json", [_trajectory(r) for r in entry["trajectories"]]
            )
        document = self.to_dict()
        if pictures:
            from stealthsim.methods import REGISTRY

            said = {
                m: f"{REGISTRY[m].title} verdict: {v['sentence']}"
                for m, e in self.methods.items()
                if (v := verdict_of(m, e)) is not None
            }
            document["plots"] = _plot(self.world, self.trajectories, out, said)
        write_json(out / "compare.json", document)
        return document


def _trajectory(record: Mapping[str, Any]) -> Trajectory:
    return Trajectory.from_dict({k: v for k, v in record.items() if k != "metrics"})


def method_entry(world: Any, trajectories: Sequence[Trajectory]) -> dict[str, Any]:
    """``runs``, ``success_rate``, metric means and every trajectory with its own metrics.

    Parameters
    ----------
    world
        The level the runs are on.
    trajectories
        One method's runs.

    Returns
    -------
    dict
        The means come from :func:`stealthsim.metrics.summarize_runs` twice, named by what they
        average: ``mean_<metric>_all`` over every run and ``mean_<metric>_success`` over the
        successful ones (steps to goal means something only there). Runs without actions (RRT
        paths) also count their straight ``segments``, the paper's "it chose only three
        actions".
    """
    from stealthsim.metrics import METRIC_KEYS, summarize, summarize_runs

    rows, metrics, successes = [], [], []
    for trajectory in trajectories:
        summary = summarize(trajectory, world)
        if trajectory.actions is None:
            summary["segments"] = max(len(trajectory.points) - 1, 0)
        record = trajectory.to_dict()
        record["metrics"] = summary
        rows.append(record)
        metrics.append(summary)
        successes.append(bool(trajectory.success))
    keys = [*METRIC_KEYS, *(["segments"] if any("segments" in m for m in metrics) else [])]
    every = summarize_runs(successes, metrics, "all", keys=keys)
    ok = summarize_runs(successes, metrics, "success", keys=keys)
    entry: dict[str, Any] = {
        "runs": every["runs"],
        "successes": every["successes"],
        "success_rate": every["success_rate"] if rows else 0.0,
    }
    entry.update({k: v for k, v in every.items() if k.startswith("mean_")})
    entry.update({k: v for k, v in ok.items() if k.startswith("mean_")})
    entry["trajectories"] = rows
    return entry


@dataclass
class _Ask:
    """Everything :func:`compare` was asked, for the per-method steps below."""

    world: Any
    file: Path | None
    runs: int
    seed: int
    model: Path | None
    train: list[Any] | None
    seeds: int | None
    preset: str | None
    epochs: int | None
    rrt: dict[str, Any]
    out: Path | None
    cache: Path | None
    progress: Progress
    pictures: bool = False
    search: Any = None
    """The exact search's result, once it ran (it always runs: its facts head the result)."""


def _timed(fn: Callable[..., Any], *args: Any) -> tuple[Any, float]:
    t0 = time.perf_counter()
    return fn(*args), time.perf_counter() - t0


def _run_method(ask: _Ask, registry: Any, name: str) -> dict[str, Any]:
    """Run one method as its registry entry says (options, warm-up, what its entry adds)."""
    method = registry.get_method(name)
    options = method.options() if method.compare_options is None else method.compare_options(ask)
    options.validate()
    if method.warm_up is not None:
        method.warm_up()  # numba compiles here, outside the method's time column
    found, seconds = _timed(registry.solve, name, ask.world, options)
    if name == registry.EXACT:
        ask.search = found
    entry = {**method_entry(ask.world, found.trajectories), "seconds": seconds}
    entry.update(method.compare_facts(found, options))
    return entry


def _replays_only(ask: _Ask) -> bool:
    """Whether QCON replays a given or the shipped model (nothing trains first)."""
    return ask.model is not None or (
        not ask.train and ask.seeds is None and ask.preset is None and ask.epochs is None
    )


def _replay_ahead(ask: _Ask, needs_model: Sequence[bool]) -> Any:
    """On a cold start, a forked process compiles the replay while the other methods run here.

    Only when a method replays a model without training first: the child replays the first
    model once for one step on the compared world (:func:`stealthsim.agent.replay.warm_up`), so
    its kernel is compiled for exactly the types of the real replay; this process compiles the
    network's forward pass and the dynamics first, for the child to load
    (:func:`~stealthsim.agent.replay.warm_up_steps`), then the exact search, the first-time
    player (which QCON's verdict plays before the replays) and RRT (:mod:`stealthsim.kernels`),
    and, if the child is still compiling when the replay is needed and the pictures come next,
    the picture code (:func:`_picture_code`). The walking distances' kernel, which both need
    first, is compiled before the fork (:func:`_distances_kernel`).
    """
    from contextlib import nullcontext

    if not any(needs_model) or not _replays_only(ask):
        return nullcontext()
    from stealthsim.agent import replay
    from stealthsim.agent.shipped import models_or_shipped
    from stealthsim.kernels import compiled_ahead

    try:
        model = models_or_shipped(ask.model)[0][1]
    except Exception:  # a model that does not load: the real call says why, nothing ahead
        return nullcontext()

    def job() -> None:
        replay.warm_up(model, ask.world)

    def here() -> None:
        replay.warm_up_steps(model, ask.world)

    later = _picture_code if ask.pictures else None
    kernels = replay.replay_kernels(replay.foresight_for(model, ask.world))
    return compiled_ahead("replay", kernels, job, here, later, _distances_kernel)


def _distances_kernel() -> None:
    """Compile (or load) the walking distances' kernel, before the fork.

    The replay's sensors and the first-time player both need it first: compiled once here, the
    child inherits it.
    """
    import numpy as np

    from stealthsim.world.distances import walking_distances

    walking_distances(np.zeros((1, 1), dtype=bool), np.ones((1, 1), dtype=bool))


def _picture_code() -> None:
    """Import the picture code (:mod:`stealthsim.render`, matplotlib: about a second cold).

    What this process does while it waits for the child compiling the replay, when the caller
    said the pictures come next (``compare(pictures=True)``).
    """
    import stealthsim.render  # noqa: F401


def _run_trained(ask: _Ask, registry: Any, name: str) -> dict[str, Any]:
    """Replay the QCON agent: a given model, one trained first, else the shipped model.

    It trains first with ``train``, or with ``seeds``, ``preset`` or ``epochs`` alone (then on
    the compared level); with none of them it replays the shipped first-time model.

    The entry holds every seed's runs (``seed`` in each trajectory) and ``success``, the success
    over seeds and entry phases with its interval and over the phases where the start is safe.
    """
    from stealthsim.agent.seeds import training_converged, training_digests
    from stealthsim.agent.shipped import models_or_shipped, shipped_source
    from stealthsim.api.training import train, train_cached
    from stealthsim.intervals import success_summary

    t0 = time.perf_counter()
    if ask.model is not None:
        source_path = ask.model
        source: dict[str, Any] = {"model": str(ask.model)}
    elif _replays_only(ask):
        source_path = None  # no model, no training asked for: the shipped first-time model
        source = shipped_source()
    else:
        if ask.out is None:
            raise StealthsimError("training QCON needs out=DIR: its models go to DIR/agent")
        source_path = ask.out / "agent"
        levels = ask.train if ask.train else [ask.file or ask.world]
        paths = level_paths(levels) if ask.train or ask.file else levels
        options = {"seed": ask.seed, "seeds": ask.seeds, "preset": ask.preset, "epochs": ask.epochs}
        if all(isinstance(p, Path) for p in paths):
            cached = train_cached(
                paths, source_path, cache=ask.cache, progress=ask.progress, **options
            )
        else:  # a World object: nothing to key a cache entry by
            train(paths, source_path, progress=ask.progress, practice=False, **options)
            cached = False
        source = {"model": str(source_path), "trained_on": [str(p) for p in paths]}
        if cached:
            source["cached"] = True
    models = models_or_shipped(source_path)
    options = registry.QconOptions(
        models=tuple(m for _, m in models),
        runs=ask.runs,
        converged=training_converged([f for f, _ in models]),
        trained_levels=training_digests([f for f, _ in models]),
    )
    replays = registry.solve(name, ask.world, options)
    entry = method_entry(ask.world, replays.trajectories)
    entry["success"] = success_summary(replays.facts["outcomes"], replays.facts["entry_safe"])
    entry["models"] = [{"seed": int(m.config.seed), "model": str(f)} for f, m in models]
    entry.update(registry.get_method(name).compare_facts(replays, options))
    entry.update(source)
    entry["seconds"] = time.perf_counter() - t0
    return entry


def compare(
    world: Any,
    methods: Sequence[str] = ("optimal", "rrt"),
    *,
    runs: int = 10,
    seed: int = 0,
    model: str | os.PathLike[str] | None = None,
    train: Sequence[Any] | None = None,
    seeds: int | None = None,
    preset: str | None = None,
    epochs: int | None = None,
    rrt: Mapping[str, Any] | None = None,
    out: str | os.PathLike[str] | None = None,
    cache: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
    pictures: bool = False,
) -> Comparison:
    """Run ``methods`` on one level: success rates, path statistics and every run.

    Parameters
    ----------
    world
        A level file (YAML, Tiled, or a compiled ``.npz``) or a :class:`~stealthsim.world.
        World`.
    methods
        Names of :data:`stealthsim.methods.NAMES`, in the order of the result; the exact search
        always runs (its facts head the result) but is an entry only when named.
    runs
        Runs per method: RRT seeds ``seed .. seed+runs-1``, QCON entry phases per model.
    seed
        The first RRT seed, and the first QCON training seed.
    model
        A trained ``model.npz`` or training folder for ``qcon`` to replay; without it, QCON is
        trained first (on ``train``, default the compared level) into ``out/agent``.
    train
        Levels or folders to train QCON on.
    seeds, preset, epochs
        How QCON trains: seeds ``seed .. seed+K-1`` (default 2), preset (default ``player``),
        epochs (default the preset's).
    rrt
        RRT options over the planner's defaults: ``iterations``, ``goal_bias``, ``max_speed``,
        ``extend`` (:class:`~stealthsim.methods.RrtOptions`).
    out
        Where trained models go (``out/agent``); needed only when QCON trains.
    cache
        The trained-model cache folder (``None``: train every time, store nothing).
    progress
        Called with ``{"event": "method", "method", "level", "runs"}`` before each method runs,
        and with the training's messages (:func:`stealthsim.api.training.train`) and
        ``{"event": "cached", "entry"}`` when QCON's models come from the cache.
    pictures
        Whether the caller draws the pictures next (``Comparison.save(dir)``): then, on a cold
        start, this process imports the picture code while a forked process compiles the
        replay (:mod:`stealthsim.kernels`). The result is the same either way.

    Returns
    -------
    Comparison
        ``.summary[method]``, ``.trajectories[method]`` and ``.save(dir)``.

    Raises
    ------
    StealthsimError
        For contradicting options (``model`` with ``train``, ``seeds`` or ``preset``), an unknown
        method, a bad RRT option or an unreadable level or model.
    """
    from stealthsim import methods as registry
    from stealthsim.world.world import World

    if model is not None and train:
        raise StealthsimError("give either --model or --train, not both")
    if model is not None and (seeds is not None or preset is not None):
        raise StealthsimError("--seeds and --preset choose how to train: not with --model")
    for name in methods:
        registry.get_method(name)
    file = None if isinstance(world, World) else Path(world)
    ask = _Ask(
        world=world if file is None else load_world(file),
        file=file,
        runs=runs,
        seed=seed,
        model=None if model is None else Path(model),
        train=list(train) if train else None,
        seeds=seeds,
        preset=preset,
        epochs=epochs,
        rrt=dict(rrt or {}),
        out=None if out is None else Path(out),
        cache=None if cache is None else Path(cache),
        progress=progress or (lambda message: None),
        pictures=pictures,
    )
    entries: dict[str, dict[str, Any]] = {}
    with _replay_ahead(ask, [registry.get_method(m).needs_model for m in methods]):
        for name in methods:
            has_runs = "runs" in {f.name for f in fields(registry.get_method(name).options)}
            ask.progress(
                {
                    "event": "method",
                    "method": name,
                    "level": ask.world.name,
                    "runs": runs if has_runs else 1,
                }
            )
            # each says how long its method took (a trained method: its training too)
            run = _run_trained if registry.get_method(name).needs_model else _run_method
            entries[name] = run(ask, registry, name)
        if ask.search is None:
            _run_method(ask, registry, registry.EXACT)
    for entry in entries.values():  # after every method's own facts, as compare.json has it
        entry["seconds"] = round(entry.pop("seconds"), 4)
    for name, entry in entries.items():  # what its figures mean (said in the table too)
        if registry.get_method(name).steps_are:
            entry["steps_are"] = registry.get_method(name).steps_are
    return Comparison(ask.world, None if file is None else str(file), ask.search.facts, entries)


def _plot(
    world: Any,
    runs: dict[str, list[Trajectory]],
    out_dir: Path,
    verdicts: Mapping[str, str] | None = None,
) -> dict[str, str]:
    """Save the paths of the methods, like the paper's Fig. 9; return the files by method.

    One picture with one run of each (its median-length success, else its median-length
    failure), ``compare.png`` under ``"all"``, and one per method with every run,
    ``compare-<method>.png``; none when no method has a run. ``verdicts`` holds, by method, the
    line that says its verdict (``QCON verdict: ...``, for the methods that have one): each
    method's picture has its own under its title, ``compare.png`` every one.
    """
    from stealthsim import render
    from stealthsim.methods import REGISTRY

    runs = {method: trajectories for method, trajectories in runs.items() if trajectories}
    if not runs:
        return {}

    verdicts = dict(verdicts or {})
    subtitle = "\n".join(verdicts.values()) or None

    def method_picture(method: str) -> Any:
        fig = render.render_method_runs(world, method, runs[method], subtitle=verdicts.get(method))
        entry = REGISTRY.get(method)
        if entry is not None and entry.draw_paths is not None:  # e.g. the unfair moments
            row = {} if entry.report_row is None else entry.report_row(world, runs[method])
            entry.draw_paths(fig, world, row)
        return fig

    jobs = {
        "all": (
            out_dir / "compare.png",
            lambda: render.render_comparison(world, runs, subtitle=subtitle),
        )
    }
    for method in runs:
        jobs[method] = (out_dir / f"compare-{method}.png", partial(method_picture, method))
    # on two CPUs, two at a time, the costliest first: a picture's time grows with its runs
    drawn = {"all": len(runs), **{method: len(runs[method]) for method in runs}}
    order = sorted(jobs, key=lambda key: -drawn[key])
    written = dict(zip(order, render.save_figures([jobs[key] for key in order]), strict=True))
    return {key: written[key].name for key in jobs}


def steps_are(entry: Mapping[str, Any]) -> str:
    """What a method's steps are: its entry says so when they are not the steps walked.

    Parameters
    ----------
    entry
        One method's entry of :attr:`Comparison.methods`.

    Returns
    -------
    str
        ``"steps walked"``, or the first part of the entry's ``steps_are`` (RRT: arrival time).
    """
    return entry["steps_are"].split(":")[0] if "steps_are" in entry else "steps walked"


def _success_cell(entry: Mapping[str, Any]) -> str:
    """The success rate; for a method with seeds with its 95 % interval (or "1 seed")."""
    rate = f"{entry['success_rate'] * 100:.0f}%"
    summary = entry.get("success")
    if summary is None:
        return rate
    lo, hi = summary["interval"]
    label = "1 seed" if summary["single_seed"] else f"{summary['seeds']} seeds"
    return f"{summary['success_rate'] * 100:.0f}% [{lo * 100:.0f}–{hi * 100:.0f}%] {label}"


def table_rows(methods: Mapping[str, Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One table row per method of a comparison: runs, success and means over its successes.

    Parameters
    ----------
    methods
        The per-method entries, :attr:`Comparison.methods` (or ``compare.json``'s ``methods``).

    Returns
    -------
    list of dict
        Per method, in order: ``method``, ``runs``, ``success_rate``, ``success`` (the rate as
        text, with its 95 % interval over seeds when the method has seeds), the means over its
        successful runs of :data:`TABLE_STATS` (keyed as :func:`stealthsim.metrics.summary_key`
        names them, ``None`` when it has none), ``steps_are`` (:func:`steps_are`),
        ``seconds`` and ``verdict`` (the kind of its :attr:`~stealthsim.methods.Method.verdict`,
        QCON's; ``None`` for a method without one).
    """
    from stealthsim.metrics import summary_key

    rows = []
    for method, entry in methods.items():
        row: dict[str, Any] = {
            "method": method,
            "runs": entry["runs"],
            "success_rate": entry["success_rate"],
            "success": _success_cell(entry),
        }
        for k in TABLE_STATS:
            row[summary_key(k, "success")] = entry.get(summary_key(k, "success"))
        row["steps_are"] = steps_are(entry)
        row["seconds"] = entry.get("seconds", 0.0)
        row["verdict"] = (verdict_of(method, entry) or {}).get("kind")
        rows.append(row)
    return rows


def verdict_of(method: str, entry: Mapping[str, Any]) -> dict[str, Any] | None:
    """The verdict of one method's compare entry (its registry entry's ``verdict``).

    Parameters
    ----------
    method
        The method's name.
    entry
        Its entry of :attr:`Comparison.methods` (or ``compare.json``'s ``methods``).

    Returns
    -------
    dict or None
        ``kind``, ``sentence`` and the counts (QCON: :func:`stealthsim.methods.qcon_verdict`);
        ``None`` for a method without a verdict.
    """
    from stealthsim.methods import REGISTRY

    found = REGISTRY.get(method)
    if found is None or found.verdict is None:
        return None
    return found.verdict(dict(entry))
