"""Training over several seeds, and finding the models of a training folder again.

One training seed is one sample of what the agent learns; results are reported over seeds
(:func:`stealthsim.intervals.success_summary`). :func:`train_seeds` trains seeds ``S .. S+K-1``
through a :mod:`stealthsim.batch` executor (in this process, or one local process per core):
every seed is one job, :func:`train_seed`, a picklable top-level function that trains, writes the
seed's files and replays the model greedily at entry phases on every training level. Output::

    K = 1:  DIR/model.npz, checkpoint.npz, training.csv, summary.json, learning_curve.png,
            DIR/<level>/trajectory.json, trajectory.png          (greedy, entry phase 0)
    K > 1:  DIR/seed-<s>/ ... the same for each seed;  DIR/summary.json over the seeds

A training folder is read back by :func:`find_models` (``DIR/model.npz`` or ``DIR/seed-*/``).
The library never prints: progress goes to a callback.
"""

from __future__ import annotations

import re
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from stealthsim.errors import StealthsimError

__all__ = [
    "GREEDY_RUNS",
    "REACHED_WINDOW",
    "SeedJob",
    "find_models",
    "is_training_folder",
    "level_dirs",
    "load_models",
    "seed_dir",
    "train_seed",
    "train_seeds",
    "training_converged",
    "training_digests",
]

#: Greedy replays per training level after training (entry phases spread over the cycle).
GREEDY_RUNS = 10
#: ``training_reached_rate`` is over this many last epochs.
REACHED_WINDOW = 20
#: Seconds between progress messages from a worker process.
_PROGRESS_EVERY = 0.2


def seed_dir(seed: int) -> str:
    """The folder of seed ``seed`` in a multi-seed training folder."""
    return f"seed-{seed}"


def level_dirs(names: Sequence[str]) -> list[str]:
    """A folder name per level: its name, with -2, -3 ... when two levels share one.

    Names are told apart without regard to case (``hall`` and ``HALL`` are one folder on macOS
    and Windows), and a suffixed name never meets a level's own (``a``, ``a``, ``a-2``).
    """
    from stealthsim.io import distinct

    used: set[str] = set()
    out = []
    for n in names:
        base = "".join(c if c.isalnum() or c in "-_." else "_" for c in n)
        base = base.lstrip(".") or "level"  # a level named ".." must not climb out of --out
        out.append(distinct(base, used))
    return out


# -- one seed ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SeedJob:
    """Everything one seed's training needs (picklable: it travels to a worker process)."""

    worlds: tuple[Any, ...]
    """The training levels (compiled worlds)."""
    config: Any
    """The seed's :class:`~stealthsim.agent.train.TrainConfig`."""
    out: str
    """The seed's output folder."""
    safe: tuple[tuple[bool, ...], ...] | None = None
    """Per level, whether the start is safe at each greedy replay's entry phase (or None)."""
    runs: int = GREEDY_RUNS
    """Greedy replays per level after training."""
    checkpoint_every: int = 100
    resume: Any = None
    """A :class:`~stealthsim.agent.train.TrainState` to continue from (one-seed runs only)."""
    progress: Any = None
    """Something with ``put(message)`` for progress messages, or None."""
    practice: bool = False
    """Practice (:mod:`stealthsim.agent.practice`): the reverse curriculum, then the better of
    the starting and the practised model."""
    start_model: Any = None
    """The :class:`~stealthsim.agent.qcon.QconModel` to start from (None: fresh networks)."""
    start_name: str | None = None
    """How the starting model is named in the summary ("shipped", "scratch" or its file)."""


def _put(progress: Any, message: dict[str, Any]) -> None:
    try:
        progress.put(message)
    except Exception:  # progress is best effort; it must never stop a training
        pass


def _reached(report: Any) -> float:
    """The share of episodes that reached the goal (failures forgiven) in an EpochReport."""
    value = getattr(report, "reached_rate", None)
    return float(report.success_rate if value is None else value)


def train_seed(job: SeedJob) -> dict[str, Any]:
    """Train one seed, write its files into ``job.out`` and return its summary.

    The summary (also written as ``summary.json``) holds the configuration, agent-steps, seconds,
    ``training_reached_rate`` (episodes that reached the goal during the last
    :data:`REACHED_WINDOW` epochs; failure spots let an episode continue after a sighting, so it
    forgives failures), and ``greedy``: per level, the greedy replays at ``job.runs`` entry
    phases (``greedy_success_rate``, the outcome of each phase, the phase-0 run).
    ``greedy_success_rate`` is their mean over levels and phases. A KeyboardInterrupt leaves the
    last checkpoint in ``job.out/checkpoint.npz`` (written by :func:`~stealthsim.agent.train`).
    """
    from stealthsim import render
    from stealthsim.agent import simulate, train
    from stealthsim.agent.replay import foresight_for
    from stealthsim.agent.train import CSV_COLUMNS
    from stealthsim.interrupts import check_interrupt
    from stealthsim.io import make_dirs, write_json, write_text
    from stealthsim.metrics import success_over_seeds, summarize_runs
    from stealthsim.tables import csv_text

    config = job.config
    out = Path(job.out)
    make_dirs(out)
    worlds = list(job.worlds)
    steps = [0]
    last = [0.0]

    def on_epoch(r: Any) -> None:
        check_interrupt()  # an interrupt the worker swallowed (in numba's compiler) stops here
        steps[0] += int(r.agent_steps)
        now = time.perf_counter()
        if job.progress is not None and (now - last[0] >= _PROGRESS_EVERY or r.epoch == r.epochs):
            last[0] = now
            _put(
                job.progress,
                {
                    "seed": config.seed,
                    "epoch": int(r.epoch),
                    "epochs": int(r.epochs),
                    "reached": _reached(r),
                    "failures": float(r.collisions),
                    "temperature": float(r.temperature),
                },
            )

    from stealthsim.agent import practice

    t0 = time.perf_counter()
    options = {
        "progress": on_epoch,
        "checkpoint": out / "checkpoint.npz",
        "checkpoint_every": job.checkpoint_every,
    }
    attempts = None
    if job.practice:
        starts = practice.restart_starts(job.start_model, job.start_name)
        model, attempts = practice.practise(worlds[0], config, starts, **options)
    else:
        model = train(worlds, config, resume=job.resume, initial=job.start_model, **options)
    seconds = time.perf_counter() - t0
    config = model.config
    practised = None
    if job.practice:
        # chosen at the check phases, never at the report's (job.runs) phases
        safe0 = attempts.pop("check_safe")
        practised = practice.keep_better(
            model, job.start_model, worlds[0], practice.CHECK_RUNS, safe0
        )
        practised["start_model"] = job.start_name
        kept_attempt = attempts["attempts"][attempts["attempt"]]
        practised["curriculum"] = kept_attempt["curriculum"]
        practised["attempt"] = attempts["attempt"]
        practised["restarts"] = len(attempts["attempts"]) - 1
        practised["attempts"] = attempts["attempts"]
        practised["safe_check_phases"] = attempts["safe_check_phases"]
        # no exact-safe check phase: nothing to converge to, so unknown / not applicable
        practised["converged"] = (
            None
            if attempts["safe_check_phases"] == 0
            else max(practised["practised_rate"], practised["first_time_rate"] or 0.0)
            >= practice.CONVERGED_RATE
        )
    model.save(out / "model.npz")
    rows = ([row.get(c) for c in CSV_COLUMNS] for row in model.history)
    write_text(out / "training.csv", csv_text(CSV_COLUMNS, rows))
    render.save_figure(render.render_learning_curve(model.history), out / "learning_curve.png")

    greedy = []
    subs = level_dirs([w.name for w in worlds])
    for i, (world, sub) in enumerate(zip(worlds, subs, strict=True)):
        # trained on these levels: no first-time foresight (unless practice kept the first-time
        # model), the replay practice judged it by
        trs = simulate(
            model, world, runs=job.runs, foresight=foresight_for(model, world, trained_here=True)
        )
        for t in trs:
            t.extra["seed"] = int(config.seed)
        first = trs[0]
        first.save(out / sub / "trajectory.json")
        fig = render.render_level(
            world,
            None,
            [first],
            title=f"{world.name}\ngreedy replay (phase 0): {first.reason} in {first.steps} steps",
        )
        render.save_figure(fig, out / sub / "trajectory.png")
        outcomes = [bool(t.success) for t in trs]
        # the one summary function: the mean steps of the successful runs, named so
        means = summarize_runs(
            outcomes, [{"steps": t.steps} for t in trs], "success", keys=["steps"]
        )
        reasons: dict[str, int] = {}
        for t in trs:
            reasons[t.reason] = reasons.get(t.reason, 0) + 1
        safe = job.safe[i] if job.safe is not None else None
        greedy.append(
            {
                "level": world.name,
                "runs": len(trs),
                "greedy_success_rate": sum(outcomes) / len(outcomes),
                "mean_steps_success": means["mean_steps_success"],
                "reasons": dict(sorted(reasons.items())),
                "phases": [int(t.extra["phase"]) for t in trs],
                "outcomes": outcomes,
                "success": success_over_seeds(trs, safe),
                "phase0_reason": first.reason,
                "phase0_steps": first.steps,
                "trajectory": f"{sub}/trajectory.json",
            }
        )
    recent = model.history[-len(worlds) * REACHED_WINDOW :]
    summary = {
        "method": "qcon",
        "preset": getattr(config, "preset", None),
        "levels": [w.name for w in worlds],
        # what "trained on this level" compares (the model file records names only, and its
        # bytes are pinned by golden hashes): each level's compiled content
        "level_digests": [w.digest for w in worlds],
        "seed": config.seed,
        "epochs": config.epochs,
        # what ran: practice stops early (and may restart), so per attempt, not the budget
        "epochs_run": (
            [int(a["epochs_done"]) for a in attempts["attempts"]]
            if attempts is not None
            else [int(model.info.get("epochs_done", config.epochs))]
        ),
        "config": asdict(config),
        "agent_steps": steps[0],
        "seconds": round(seconds, 3),
        "steps_per_s": round(steps[0] / seconds) if seconds > 0 else None,
        "training_reached_rate": (
            sum(float(r["reached"]) for r in recent) / len(recent) if recent else None
        ),
        "training_reached_window": REACHED_WINDOW,
        "greedy_runs": job.runs,
        "greedy_success_rate": sum(g["greedy_success_rate"] for g in greedy) / len(greedy),
        "greedy": greedy,
        "model": "model.npz",
        "models": ["model.npz"],
        "converged": (
            practised["converged"]
            if practised is not None
            # nothing to converge to where the exact search gets through at no report phase of
            # any level (as practice says at its check phases): not applicable, not "did not"
            else None
            if job.safe is not None and not any(any(s) for s in job.safe)
            else practice.converged(
                model.history, sum(g["greedy_success_rate"] for g in greedy) / len(greedy)
            )
        ),
        "converged_window": practice.CONVERGE_WINDOW,
    }
    if practised is not None:
        summary["practice"] = practised
        summary["kept"] = practised["kept"]
    write_json(out / "summary.json", summary)
    return summary


# -- several seeds -------------------------------------------------------------------------------
class _Direct:
    """Progress messages straight to the callback (the jobs run in this process)."""

    def __init__(self, callback: Callable[[dict[str, Any]], None]) -> None:
        self.callback = callback

    def put(self, message: dict[str, Any]) -> None:
        self.callback(message)


def train_seeds(
    worlds: Sequence[Any],
    configs: Sequence[Any],
    out: str | Path,
    executor: Any,
    *,
    runs: int = GREEDY_RUNS,
    checkpoint_every: int = 100,
    resume: Any = None,
    progress: Callable[[dict[str, Any]], None] | None = None,
    done: Callable[[dict[str, Any]], None] | None = None,
    practice: bool | None = False,
    start: str | None = None,
) -> dict[str, Any]:
    """Train one model per configuration (one per seed) through ``executor``.

    Parameters
    ----------
    worlds
        The training levels.
    configs
        One :class:`~stealthsim.agent.train.TrainConfig` per seed (seeds must differ).
    out
        The training folder: the files themselves for one seed, ``seed-<s>/`` per seed otherwise.
    executor
        A :func:`stealthsim.batch.make_executor` executor (each seed is one job).
    runs
        Greedy replays per level and seed after training.
    resume
        A checkpoint's :class:`~stealthsim.agent.train.TrainState` (one seed only).
    progress
        Called with ``{"seed", "epoch", "epochs", "reached", "failures", "temperature"}`` during
        training, a few times a second per seed and after the last epoch.
    done
        Called with each seed's summary as it finishes.
    practice
        Practise (:mod:`stealthsim.agent.practice`: reverse curriculum, keep the better of the
        starting and the practised model); False (the default) never; None: when training one
        level with the player preset and no ``resume``, what ``stealthsim train`` asks
        (:func:`~stealthsim.agent.practice.practice_enabled`).
    start
        The starting model (:func:`~stealthsim.agent.practice.starting_model`); None: in
        practice the shipped first-time model if available else fresh networks, otherwise
        fresh networks.

    Returns
    -------
    dict
        With one seed, its summary (:func:`train_seed`) plus ``seeds``. With several, the
        summary over seeds (also written to ``out/summary.json``): ``seeds``, ``per_seed``
        (each seed's folder, model, ``training_reached_rate`` and ``greedy_success_rate``), their
        means, and ``greedy``: per level, ``greedy_success_rate`` and ``success``
        (:func:`~stealthsim.intervals.success_summary` over seeds and entry phases, and over
        the phases where the exact search says the start is safe). Either way each level of
        ``greedy`` also has ``entry_safe`` and ``fair`` per phase (the exact search and the
        first-time player at the replays' phases) and ``verdict``
        (:func:`~stealthsim.metrics.verdict.agent_verdict`, with each seed's convergence).
    """
    from stealthsim.agent.replay import entry_phases
    from stealthsim.intervals import success_summary
    from stealthsim.io import make_dirs, write_json
    from stealthsim.planners.search import entry_safety

    configs = list(configs)
    seeds = [c.seed for c in configs]
    if not configs:
        raise StealthsimError("training needs at least one seed")
    if len(set(seeds)) != len(seeds):
        raise StealthsimError(f"training seeds must differ, got {seeds}")
    if resume is not None and len(configs) > 1:
        raise StealthsimError("--resume continues one seed's checkpoint; use --seeds 1")
    from stealthsim.agent import practice as practice_mod

    if practice is None:
        practice = practice_mod.practice_enabled(worlds, configs[0], resume)
    start_model, start_name = None, None
    if practice or start is not None:
        if resume is not None:
            raise StealthsimError("--resume continues a checkpoint; it takes no starting model")
        start_model, start_name = practice_mod.starting_model(start)
        configs = [practice_mod.practice_config(c, start_model, practice) for c in configs]
    root = Path(out)
    make_dirs(root)
    safe = tuple(tuple(bool(s) for s in entry_safety(w, entry_phases(w, runs))) for w in worlds)
    single = len(configs) == 1
    jobs_out = [str(root if single else root / seed_dir(s)) for s in seeds]

    manager = None
    drain: threading.Thread | None = None
    channel: Any = None
    if progress is not None:
        if getattr(executor, "in_process", False):  # its jobs can call the callback
            channel = _Direct(progress)
        else:
            from stealthsim.interrupts import deferred

            with deferred():  # a manager interrupted while it starts prints a traceback
                manager = _manager()
                channel = manager.Queue()
            drain = threading.Thread(target=_drain, args=(channel, progress), daemon=True)
            drain.start()
    jobs = [
        SeedJob(
            worlds=tuple(worlds),
            config=c,
            out=o,
            safe=safe,
            runs=runs,
            checkpoint_every=checkpoint_every,
            resume=resume,
            progress=channel,
            practice=bool(practice),
            start_model=start_model,
            start_name=start_name,
        )
        for c, o in zip(configs, jobs_out, strict=True)
    ]
    results: list[dict[str, Any] | None] = [None] * len(jobs)
    # The first-time player's verdicts need no model: they are worked out here while the seeds
    # train (this process only waits for them), not after, where they were a serial tail.
    fair_later = _Meanwhile(_fair_phases, worlds, runs)
    t0 = time.perf_counter()
    try:
        for i, result in executor.imap(train_seed, jobs):
            results[i] = result
            if done is not None:
                done(result)
    finally:
        if drain is not None:
            _put(channel, None)  # type: ignore[arg-type]
            drain.join(timeout=5)
        if manager is not None:
            manager.shutdown()
    seconds = time.perf_counter() - t0
    summaries = [r for r in results if r is not None]
    fair = fair_later.result()
    if single:
        summary = {**summaries[0]}
        _judge(summary["greedy"], summaries, safe, fair)
        write_json(root / "summary.json", summary)
        return {**summary, "seeds": seeds}
    aggregate = _aggregate(seeds, summaries, safe, seconds, success_summary)
    _judge(aggregate["greedy"], summaries, safe, fair)
    write_json(root / "summary.json", aggregate)
    return aggregate


class _Meanwhile:
    """``fn(*args)`` in a daemon thread from now on; :meth:`result` waits for it.

    A daemon, so that a training stopped early (an interrupt, an error) is not held up by it:
    its result is then never asked for.
    """

    def __init__(self, fn: Callable[..., Any], *args: Any) -> None:
        self._out: list[Any] = []
        self._error: list[BaseException] = []
        self._thread = threading.Thread(target=self._run, args=(fn, args), daemon=True)
        self._thread.start()

    def _run(self, fn: Callable[..., Any], args: tuple[Any, ...]) -> None:
        try:
            self._out.append(fn(*args))
        except BaseException as error:  # handed to the caller by result()
            self._error.append(error)

    def result(self) -> Any:
        """``fn``'s return value, or its exception raised here."""
        self._thread.join()
        if self._error:
            raise self._error[0]
        return self._out[0]


def _fair_phases(worlds: Sequence[Any], runs: int) -> list[tuple[list[bool], int]]:
    """Per level, the first-time player's success at each replay phase and its unfair moments."""
    from stealthsim.agent.firsttime import firsttime_runs

    players = [firsttime_runs(w, runs) for w in worlds]
    return [(list(p.fair), len(p.unfair)) for p in players]


def _judge(
    greedy: list[dict[str, Any]],
    summaries: list[dict[str, Any]],
    safe: tuple[tuple[bool, ...], ...],
    fair: list[tuple[list[bool], int]],
) -> None:
    """Add each level's per-phase facts and verdict (:mod:`stealthsim.metrics.verdict`).

    Every seed trained on every level; its convergence is its training summary's (over all
    its levels when it trained on several).
    """
    from stealthsim.metrics.verdict import agent_verdict

    for i, row in enumerate(greedy):
        outcomes = [s["greedy"][i]["outcomes"] for s in summaries]
        players, unfair = fair[i]
        verdict = agent_verdict(
            safe[i],
            players,
            outcomes,
            [s.get("converged") for s in summaries],
            seeds=[s["seed"] for s in summaries],
            trained_here=[True] * len(summaries),
            unfair_moments=unfair,
            shipped=[False] * len(summaries),  # a training's own models
        )
        row.update(
            entry_safe=list(safe[i]),
            fair=list(players),
            player_unfair=unfair,
            verdict=verdict.to_dict(),
        )


def _aggregate(
    seeds: list[int],
    summaries: list[dict[str, Any]],
    safe: tuple[tuple[bool, ...], ...],
    seconds: float,
    success_summary: Callable[..., dict[str, Any]],
) -> dict[str, Any]:
    first = summaries[0]
    greedy = []
    for i, level in enumerate(first["levels"]):
        outcomes = [s["greedy"][i]["outcomes"] for s in summaries]
        summary = success_summary(outcomes, safe[i])
        greedy.append(
            {
                "level": level,
                "runs": first["greedy"][i]["runs"],
                "phases": first["greedy"][i]["phases"],
                "greedy_success_rate": summary["success_rate"],
                "success": summary,
                "trajectories": [
                    f"{seed_dir(s)}/{first['greedy'][i]['trajectory']}" for s in seeds
                ],
            }
        )
    reached = [s["training_reached_rate"] for s in summaries]
    steps = sum(s["agent_steps"] for s in summaries)
    config = {k: v for k, v in first["config"].items() if k != "seed"}
    aggregate = {
        "method": "qcon",
        "preset": first.get("preset"),
        "levels": first["levels"],
        "level_digests": first.get("level_digests"),
        "seeds": seeds,
        "epochs": first["epochs"],
        "config": config,
        "agent_steps": steps,
        "seconds": round(seconds, 3),
        "steps_per_s": round(steps / seconds) if seconds > 0 else None,
        "training_reached_rate": (
            sum(reached) / len(reached) if all(r is not None for r in reached) else None
        ),
        "training_reached_window": REACHED_WINDOW,
        "greedy_runs": first["greedy_runs"],
        "greedy_success_rate": sum(g["greedy_success_rate"] for g in greedy) / len(greedy),
        "greedy": greedy,
        "per_seed": [
            {
                "seed": s["seed"],
                "dir": seed_dir(s["seed"]),
                "model": f"{seed_dir(s['seed'])}/model.npz",
                "training_reached_rate": s["training_reached_rate"],
                "greedy_success_rate": s["greedy_success_rate"],
                "seconds": s["seconds"],
                "epochs_run": s.get("epochs_run"),
                "converged": s["converged"],
                **({"kept": s["kept"], "practice": s["practice"]} if "kept" in s else {}),
            }
            for s in summaries
        ],
        "models": [f"{seed_dir(s)}/model.npz" for s in seeds],
    }
    return aggregate


def _manager() -> Any:
    """A multiprocessing manager (for a progress queue that worker processes can reach)."""
    from stealthsim.interrupts import worker_context

    return worker_context().Manager()


def _drain(channel: Any, callback: Callable[[dict[str, Any]], None]) -> None:
    while True:
        try:
            message = channel.get()
        except Exception:  # the manager went away (interrupted): stop quietly
            return
        if message is None:
            return
        try:
            callback(message)
        except Exception:  # a progress display must not kill the drain
            pass


# -- reading a training folder back ----------------------------------------------------------------
_SEED_DIR = re.compile(r"^seed-(\d+)$")


def find_models(path: str | Path) -> list[Path]:
    """The model files of ``path``: a ``model.npz`` itself, or a training folder.

    A folder's ``summary.json`` (written by ``stealthsim train``) names its models; without one,
    ``DIR/model.npz``, else every ``DIR/seed-<s>/model.npz`` in seed order. Nothing found is a
    one-line :class:`StealthsimError`.
    """
    p = Path(path)
    if not p.is_dir():
        if not p.exists():
            raise StealthsimError(f"{p}: no such file or folder")
        return [p]
    listed = _listed_models(p)
    if listed:
        return listed
    if (p / "model.npz").is_file():
        return [p / "model.npz"]
    found = []
    for sub in p.iterdir():
        m = _SEED_DIR.match(sub.name)
        if m and (sub / "model.npz").is_file():
            found.append((int(m.group(1)), sub / "model.npz"))
    if not found:
        raise StealthsimError(f"{p}: no model.npz and no seed-*/model.npz in this folder")
    return [f for _, f in sorted(found)]


def is_training_folder(path: str | Path) -> bool:
    """Whether ``path`` is a folder of trained models (what :func:`find_models` reads).

    A folder whose ``summary.json`` names its models, or with a ``model.npz`` or a
    ``seed-<s>/model.npz``; a folder of levels is none of these.
    """
    p = Path(path)
    if not p.is_dir():
        return False
    if (p / "model.npz").is_file() or _listed_models(p):
        return True
    return any(_SEED_DIR.match(s.name) and (s / "model.npz").is_file() for s in p.iterdir())


def _listed_models(folder: Path) -> list[Path]:
    summary = _read_summary(folder / "summary.json")
    names = summary.get("models") if summary is not None else None
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        return []
    outside = [n for n in names if Path(n).is_absolute() or ".." in Path(n).parts]
    if outside:  # names from a file never choose paths: the models are the folder's own
        raise StealthsimError(
            f"{folder / 'summary.json'} lists {outside[0][:60]!r}, which is not a file of "
            "its folder (a damaged training folder)"
        )
    files = [folder / n for n in names]
    missing = [n for n, f in zip(names, files, strict=True) if not f.is_file()]
    if missing:
        raise StealthsimError(
            f"{folder / 'summary.json'} lists {', '.join(missing)}, which "
            f"{'is' if len(missing) == 1 else 'are'} missing (a damaged training folder)"
        )
    return files


def load_models(path: str | Path) -> list[tuple[Path, Any]]:
    """``(file, QconModel)`` of every model :func:`find_models` finds, in seed order.

    Two models trained with the same seed are refused (a folder mixing two trainings).
    """
    from stealthsim.agent import QconModel

    models = [(f, QconModel.load(f)) for f in find_models(path)]
    seeds = [m.config.seed for _, m in models]
    if len(set(seeds)) != len(seeds):
        raise StealthsimError(f"{path}: several models were trained with the same seed {seeds}")
    # results over seeds mean one training repeated with other seeds: the rest must agree
    first_file, first = models[0]
    for f, m in models[1:]:
        a = {k: v for k, v in asdict(first.config).items() if k != "seed"}
        b = {k: v for k, v in asdict(m.config).items() if k != "seed"}
        if a != b or first.info.get("levels") != m.info.get("levels"):
            diff = sorted(k for k in a if a[k] != b.get(k))
            why = f"settings {', '.join(diff)}" if diff else "training levels"
            raise StealthsimError(
                f"{path}: {f} and {first_file} differ in more than the seed ({why}); "
                "results over seeds need one training repeated with other seeds"
            )
    return models


def _read_summary(path: Path) -> dict[str, Any] | None:
    """A training ``summary.json`` as a dict; ``None`` when absent, unreadable or no object.

    Read through :func:`~stealthsim.io.read_json`, so a summary without an end (a link to
    ``/dev/zero``) is read only up to its bound.
    """
    from stealthsim.io import read_json

    if not path.is_file():
        return None
    try:
        summary = read_json(path)
    except StealthsimError:
        return None
    return summary if isinstance(summary, dict) else None


def _summary_beside(f: Path) -> dict[str, Any] | None:
    return _read_summary(f.parent / "summary.json")


def training_digests(files: Sequence[str | Path]) -> tuple[tuple[str, ...] | None, ...]:
    """Per model file, the digests (:attr:`World.digest`) of the levels it was trained on.

    From the ``level_digests`` of the ``summary.json`` beside it; ``None`` for a model without
    one, or from a training that did not record them (before digests were recorded, the shipped
    first-time models): then only the names in the model file are known.
    """
    out: list[tuple[str, ...] | None] = []
    for f in map(Path, files):
        summary = _summary_beside(f)
        value = summary.get("level_digests") if summary is not None else None
        ok = isinstance(value, list) and all(isinstance(d, str) for d in value)
        out.append(tuple(value) if ok else None)
    return tuple(out)


def training_converged(files: Sequence[str | Path]) -> tuple[bool | None, ...]:
    """Per model file, whether its training converged, as its training summary says.

    Each seed's ``summary.json`` lies beside its ``model.npz`` (``stealthsim train`` writes
    both); ``None`` for a model without one, or whose summary does not say (the shipped
    first-time models, a model file copied elsewhere).
    """
    out: list[bool | None] = []
    for f in map(Path, files):
        summary = _summary_beside(f)
        value = summary.get("converged") if summary is not None else None
        out.append(value if isinstance(value, bool) else None)
    return tuple(out)
