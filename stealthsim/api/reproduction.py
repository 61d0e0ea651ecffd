"""The paper reproduction: train K seeds and judge them on level sets they never saw.

What ``stealthsim reproduce`` runs, and the source of the tables of docs/reproduction.md: one
run per preset, every figure from the files it writes (``DIR/reproduce.json``,
``DIR/reproduce.md``, the seeds' training folders under ``DIR/agent``).
"""

from __future__ import annotations

import glob
import json
import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from stealthsim.api.levels import load_worlds
from stealthsim.errors import StealthsimError

__all__ = ["eval_sets", "parse_overrides", "reproduce", "seed_configs"]


def eval_sets(specs: Sequence[str]) -> dict[str, list[Path]]:
    """``NAME=PATH[,PATH...]`` level sets (globs allowed) as ``{name: [path, ...]}``.

    Parameters
    ----------
    specs
        The ``--eval`` values.

    Returns
    -------
    dict
        The paths of each set, globs expanded in name order.

    Raises
    ------
    StealthsimError
        For a malformed spec or a glob that matches nothing.
    """
    sets: dict[str, list[Path]] = {}
    for spec in specs:
        name, sep, paths = spec.partition("=")
        if not sep or not name or not paths:
            raise StealthsimError(f"--eval {spec!r}: expected NAME=PATH[,PATH...]")
        found: list[Path] = []
        for p in paths.split(","):
            matches = sorted(glob.glob(p)) if any(c in p for c in "*?[") else [p]
            if not matches:
                raise StealthsimError(f"--eval {name}: no level matches {p}")
            found += [Path(m) for m in matches]
        sets[name] = found
    return sets


def parse_overrides(specs: Sequence[str]) -> dict[str, Any]:
    """``FIELD=VALUE`` training options (JSON values, else the text itself).

    Parameters
    ----------
    specs
        The ``--set`` values, e.g. ``["patience=16"]``.

    Returns
    -------
    dict
        ``{field: value}``, for :func:`reproduce`'s ``options``.
    """
    overrides: dict[str, Any] = {}
    for spec in specs:
        key, sep, text = spec.partition("=")
        if not sep or not key:
            raise StealthsimError(f"--set {spec!r}: expected FIELD=VALUE")
        try:
            overrides[key] = json.loads(text)
        except ValueError:
            overrides[key] = text
    return overrides


#: The training options reproduce takes as options of its own, not by ``--set``.
OWN_OPTIONS = {
    "seed": "give it as --seed",
    "epochs": "give it as --epochs",
    "preset": "give it as --preset",
}


def seed_configs(
    preset: str,
    first: int,
    count: int,
    epochs: int | None,
    overrides: Mapping[str, Any],
    own: Mapping[str, str] = OWN_OPTIONS,
) -> list[Any]:
    """The validated :class:`~stealthsim.agent.TrainConfig` of seeds ``first .. first+count-1``.

    Parameters
    ----------
    preset, epochs
        The preset and its epochs (``None``: the preset's).
    overrides
        ``--set`` values over the preset's (:func:`parse_overrides`); ``None`` (``null``) sets
        a field to ``None``, it does not leave the preset's value.
    own
        The fields a caller takes as options of its own, each with what to say instead: a
        ``--set`` of one would be overridden or clash with it.

    Returns
    -------
    list of TrainConfig
        One per seed, in seed order.

    Raises
    ------
    StealthsimError
        On an ``own`` field, an unknown field or a value no run can use.
    """
    from dataclasses import replace

    from stealthsim.agent.presets import preset_config

    for key in overrides:
        if key in own:
            raise StealthsimError(f"--set {key}: {own[key]}")
    nones = {k: None for k, v in overrides.items() if v is None}
    configs = [
        replace(preset_config(preset, seed=s, epochs=epochs, **overrides), **nones)
        for s in range(first, first + count)
    ]
    for c in configs:
        c.validate()
    return configs


def reproduce(
    out: str | os.PathLike[str],
    *,
    train: Sequence[Any] = ("levels/train",),
    sets: Mapping[str, Sequence[Any]] | None = None,
    preset: str = "player",
    seeds: int = 10,
    seed: int = 0,
    epochs: int | None = None,
    runs: int = 10,
    workers: int | None = None,
    options: Mapping[str, Any] | None = None,
    progress: Callable[[dict[str, Any]], None] | None = None,
) -> dict[str, Any]:
    """Train ``seeds`` seeds of ``preset`` and judge them on level sets they never saw.

    Parameters
    ----------
    out
        The folder: ``reproduce.json``, ``reproduce.md`` and the seeds' training folders
        (``agent/``).
    train
        Training levels or folders.
    sets
        Level sets to judge on, ``{name: [level or folder, ...]}`` (default: ``paper`` =
        ``levels/paper`` and ``heldout`` = ``levels/heldout/h*.yaml``); none may hold a training
        level.
    preset
        ``"player"`` or ``"paper"``.
    seeds, seed
        Train seeds ``seed .. seed+seeds-1``.
    epochs
        Epochs (default: the preset's).
    runs
        Entry phases per level.
    workers
        Processes (default: the cores).
    options
        Training options over the preset's (e.g. ``{"patience": 16}``; ``None`` sets a field to
        ``None``; not ``seed``, ``epochs`` or ``preset``, which are parameters here).
    progress
        Called with ``{"event": "start", "seeds", "preset", "levels", "workers"}`` before the
        training.

    Returns
    -------
    dict
        The ``reproduce.json`` document: ``preset``, ``title``, ``training`` (agent-steps and
        seconds) and ``sets`` (per set, per level success over seeds and entry phases, and the
        ``verdict`` of that number: :attr:`stealthsim.methods.Method.verdict`, against the exact
        search and the first-time player at the same entry phases, with each seed's convergence);
        ``out/reproduce.md`` holds its markdown table and each level's verdict in words.
    """
    from stealthsim.agent.evaluate import evaluate_models, markdown_table
    from stealthsim.agent.seeds import load_models, train_seeds
    from stealthsim.batch import default_workers, make_executor
    from stealthsim.io import write_json, write_text

    out = Path(out)
    if sets is None:
        sets = eval_sets(["paper=levels/paper", "heldout=levels/heldout/h*.yaml"])
    worlds = load_worlds(list(train))
    judged = {name: load_worlds(list(levels)) for name, levels in sets.items()}
    trained = {w.name for w in worlds}
    for name, ws in judged.items():
        overlap = sorted(trained & {w.name for w in ws})
        if overlap:
            raise StealthsimError(f"--eval {name} holds training levels: {', '.join(overlap)}")
    overrides = dict(options or {})
    configs = seed_configs(preset, seed, seeds, epochs, overrides)
    n = min(seeds, workers or default_workers())
    if progress is not None:
        progress(
            {
                "event": "start",
                "seeds": seeds,
                "preset": preset,
                "levels": len(worlds),
                "workers": n,
            }
        )
    with make_executor(workers=n) as executor:
        summary = train_seeds(worlds, configs, out / "agent", executor, runs=runs)
    found = load_models(out / "agent")
    models = [m for _, m in found]
    result = evaluate_models(
        models, judged, runs=runs, replay=_judged_replays(models, [f for f, _ in found], runs)
    )
    # the table holds only figures the same command reproduces exactly (no timings)
    title = (
        f"{preset} preset, {seeds} seeds"
        + (f" from {seed}" if seed else "")
        + f" x {runs} entry phases, trained on "
        f"{len(worlds)} levels ({configs[0].epochs} epochs)"
        + "".join(f", {k}={v}" for k, v in overrides.items())
    )
    table = markdown_table(result, title)
    timing = {"agent_steps": summary["agent_steps"], "seconds": summary["seconds"]}
    document = {"preset": preset, "title": title, "training": timing, "sets": result}
    write_json(out / "reproduce.json", document)
    write_text(out / "reproduce.md", table)
    return document


def _judged_replays(models: Sequence[Any], files: Sequence[Path], runs: int) -> Any:
    """``(world) -> (trajectories, facts)``: the models' replays through the methods registry.

    QCON's entry plays them (the same greedy replays
    :func:`~stealthsim.agent.evaluate.evaluate_level` makes) and judges them
    (:attr:`~stealthsim.methods.Method.verdict`), with each seed's convergence and training
    levels from its summary, so a level it never trained on is said to be one.
    """
    from stealthsim import methods as registry
    from stealthsim.agent.seeds import training_converged, training_digests

    qcon = registry.get_method("qcon")
    options = registry.QconOptions(
        models=tuple(models),
        runs=runs,
        converged=training_converged(files),
        trained_levels=training_digests(files),
    )

    def replay(world: Any) -> tuple[list[Any], dict[str, Any]]:
        result = registry.solve(qcon.name, world, options)
        verdict = None if qcon.verdict is None else qcon.verdict(result.facts)
        return result.trajectories, {"verdict": verdict}

    return replay
