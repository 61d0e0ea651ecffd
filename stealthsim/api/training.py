"""Training the QCON agent over seeds, as a library: the resume checks and the model cache.

:func:`train` is what ``stealthsim train`` runs (and :func:`stealthsim.train` is): it checks the
options (a resumed run keeps its checkpoint's settings, refusing others), then trains one model
per seed through :mod:`stealthsim.batch`'s executors (:func:`~stealthsim.agent.seeds.
train_seeds`). :func:`train_cached` is what ``compare --train`` runs: the same training, stored
in a cache of trained models so that the same call trains once.

The cache (``CACHE/<key>/``, one training folder per key) is keyed by the training levels'
bytes, the options, the version and :func:`~stealthsim.batch.code_fingerprint` (every source
file but the command line's, which holds no training code). An entry is whole or absent: it is
trained in a ``.training-<pid>-*`` folder and renamed into place. An entry whose models do not
load (a damaged or truncated file) is a miss and is trained again; a ``.training-*`` folder left
by a killed run (its process gone) is removed by the next call.

The library never prints: progress reaches the caller as plain dicts through ``progress``.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from stealthsim.api.levels import load_worlds
from stealthsim.errors import StealthsimError

__all__ = ["cache_key", "train", "train_cached"]

Progress = Callable[[dict[str, Any]], None]

#: The prefix of a cache entry's scratch folder while it trains (never read as an entry).
SCRATCH_PREFIX = ".training-"


def _resume_configs(
    state: Any,
    resume: Path,
    worlds: list[Any],
    *,
    preset: str | None,
    epochs: int | None,
    seed: int,
    time_samples: int | None,
    hidden: int | None,
) -> list[Any]:
    """The one configuration a resumed run continues with: the checkpoint's, checked."""
    from stealthsim.agent import TrainConfig

    trained_on = state.model.info.get("levels", [])
    if trained_on != [w.name for w in worlds]:
        raise StealthsimError(
            f"{resume}: checkpoint trained on {trained_on}, not {[w.name for w in worlds]}"
        )
    config = TrainConfig(
        **{**state.model.config.__dict__, "epochs": epochs or state.model.config.epochs}
    )
    if config.epochs < state.epoch:  # checked before any training starts
        raise StealthsimError(
            f"{resume}: the checkpoint has done {state.epoch} epochs; "
            f"--epochs {config.epochs} cannot shorten it"
        )
    if preset is not None and preset != getattr(config, "preset", preset):
        raise StealthsimError(
            f"{resume}: the checkpoint was trained with preset {config.preset!r}, not {preset!r}"
        )
    # a resumed run continues with the checkpoint's settings; refuse others, never drop them
    asked = {"hidden": hidden, "time_samples": time_samples, "seed": seed or None}
    for name, value in asked.items():
        if value is not None and value != getattr(config, name):
            raise StealthsimError(
                f"{resume}: the checkpoint was trained with {name.replace('_', ' ')} "
                f"{getattr(config, name)}, not {value} (a resumed run keeps its settings)"
            )
    return [config]


def train(
    levels: Sequence[Any],
    out: str | os.PathLike[str],
    *,
    seeds: int | None = None,
    seed: int = 0,
    preset: str | None = None,
    epochs: int | None = None,
    time_samples: int | None = None,
    hidden: int | None = None,
    runs: int = 10,
    resume: str | os.PathLike[str] | None = None,
    checkpoint_every: int = 100,
    workers: int | None = None,
    progress: Progress | None = None,
    start: str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """Train the QCON agent on ``levels`` over seeds and replay it greedily on each level.

    On one level with the player preset (and no ``resume``) this is *practice*
    (:mod:`stealthsim.agent.practice`): a reverse curriculum along the exact search's optimal
    path from a starting model, keeping the better of the starting and the practised model.

    Parameters
    ----------
    levels
        Level files, compiled worlds (``.npz``), folders of levels, or :class:`~stealthsim.
        world.World` objects; cycled through in this order.
    out
        The training folder: ``model.npz``, ``checkpoint.npz``, ``training.csv``,
        ``summary.json``, ``learning_curve.png`` and a replay per level for one seed;
        ``seed-<s>/`` per seed and a ``summary.json`` over the seeds otherwise.
    seeds
        Seeds ``seed .. seed+K-1`` to train (default 2, or 1 with ``resume``).
    seed
        The first seed.
    preset
        ``"player"`` (default) or ``"paper"``.
    epochs, time_samples, hidden
        Override the preset's epochs, steps per epoch and hidden units.
    runs
        Greedy replays per level and seed after training.
    resume
        A ``checkpoint.npz`` to continue (one seed; its settings are kept, other settings are
        refused, and ``epochs`` may only extend it).
    checkpoint_every
        Epochs between checkpoints.
    workers
        Processes training seeds at once (default: one per seed, at most the CPU count).
    progress
        Called with ``{"event": "start", "configs", "resume_epoch", "workers"}`` once the options
        are checked (before any training), ``{"event": "epoch", "seed", "epoch", "epochs",
        "reached", "failures", ...}`` during training and ``{"event": "seed_done", "summary"}``
        as each seed finishes.
    start
        The model practice starts from: a ``model.npz``, ``"shipped"`` or ``"scratch"``
        (default: the shipped first-time model when installed, else from scratch).

    Returns
    -------
    dict
        The summary :func:`~stealthsim.agent.seeds.train_seeds` returns (one seed's, or the
        one over seeds with ``greedy`` per level).

    Raises
    ------
    StealthsimError
        For options that contradict each other or the checkpoint, and for unreadable levels.
    """
    from stealthsim.agent import TrainState
    from stealthsim.agent.practice import practice_epochs
    from stealthsim.agent.presets import DEFAULT_PRESET, DEFAULT_SEEDS, preset_config
    from stealthsim.agent.seeds import train_seeds
    from stealthsim.batch import default_workers, make_executor
    from stealthsim.io import make_dirs

    if resume is not None and seeds is not None and seeds > 1:
        raise StealthsimError(
            "--resume continues one seed's checkpoint; it cannot be combined with --seeds "
            f"{seeds} (resume each seed's folder on its own)"
        )
    n_seeds = seeds if seeds is not None else (1 if resume is not None else DEFAULT_SEEDS)
    worlds = load_worlds(levels)
    state = TrainState.load(resume) if resume is not None else None
    if state is not None:
        configs = _resume_configs(
            state,
            Path(resume),  # type: ignore[arg-type]
            worlds,
            preset=preset,
            epochs=epochs,
            seed=seed,
            time_samples=time_samples,
            hidden=hidden,
        )
    else:
        epochs = practice_epochs(worlds, preset, epochs, None)  # practice: fewer epochs
        configs = [
            preset_config(
                preset or DEFAULT_PRESET,
                epochs=epochs,
                seed=seed + k,
                time_samples=time_samples,
                hidden=hidden,
            )
            for k in range(n_seeds)
        ]
    for c in configs:
        c.validate()
    make_dirs(Path(out))
    n_workers = min(n_seeds, workers or default_workers())
    notify = progress or (lambda message: None)
    notify(
        {
            "event": "start",
            "configs": configs,
            "levels": [w.name for w in worlds],
            "resume_epoch": state.epoch if state is not None else None,
            "workers": n_workers,
        }
    )
    with make_executor(workers=n_workers) as executor:
        return train_seeds(
            worlds,
            configs,
            Path(out),
            executor,
            runs=runs,
            checkpoint_every=checkpoint_every,
            resume=state,
            progress=None if progress is None else lambda m: notify({"event": "epoch", **m}),
            done=None if progress is None else lambda s: notify(_seed_done(s)),
            practice=None,  # one level with the player preset: practice
            start=None if start is None else str(start),
        )


def _seed_done(summary: dict[str, Any]) -> dict[str, Any]:
    return {"event": "seed_done", "summary": summary}


# -- the cache of trained models -------------------------------------------------------------------


def cache_key(
    paths: Sequence[Path], seed: int, seeds: int | None, preset: str | None, epochs: int | None
) -> str:
    """The cache key of a training: levels' bytes, options, version and code (32 hex digits).

    The same seeds train the same models, so a cached model is the one this call would train.

    Parameters
    ----------
    paths
        The training level files, in training order.
    seed, seeds, preset, epochs
        The training options, as :func:`train` takes them (``None``: the default).

    Returns
    -------
    str
        The entry's folder name in the cache.
    """
    import stealthsim
    from stealthsim.batch.cache import code_fingerprint

    digest = hashlib.sha256()
    for p in paths:
        digest.update(hashlib.sha256(Path(p).read_bytes()).digest())
    options = {"seed": seed, "seeds": seeds, "preset": preset, "epochs": epochs}
    digest.update(json.dumps(options, sort_keys=True).encode())
    digest.update(f"{stealthsim.__version__}\0{code_fingerprint()}".encode())
    return digest.hexdigest()[:32]


def _entry_is_whole(entry: Path) -> bool:
    """Whether a cache entry holds a summary and models that load (a damaged one is a miss)."""
    from stealthsim.agent.seeds import load_models

    if not (entry / "summary.json").is_file():
        return False
    try:
        load_models(entry)
    except (StealthsimError, OSError, ValueError, KeyError, EOFError):
        return False
    return True


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    except OSError:
        return False
    return True


def remove_leftovers(cache: Path) -> list[Path]:
    """Remove the ``.training-*`` folders of runs that died (their process is gone).

    A folder named ``.training-<pid>-*`` whose process still runs is another call training now
    and is left alone; one without a readable pid (an older layout) is removed.

    Parameters
    ----------
    cache
        The cache folder.

    Returns
    -------
    list of Path
        The folders removed.
    """
    removed = []
    if not cache.is_dir():
        return removed
    for sub in cache.iterdir():
        if not (sub.name.startswith(SCRATCH_PREFIX) and sub.is_dir()):
            continue
        head = sub.name[len(SCRATCH_PREFIX) :].split("-", 1)[0]
        if head.isdigit() and _pid_alive(int(head)):
            continue
        shutil.rmtree(sub, ignore_errors=True)
        removed.append(sub)
    return removed


def train_cached(
    paths: Sequence[Path],
    out: str | os.PathLike[str],
    *,
    seed: int = 0,
    seeds: int | None = None,
    preset: str | None = None,
    epochs: int | None = None,
    cache: str | os.PathLike[str] | None = None,
    progress: Progress | None = None,
) -> bool:
    """Train into ``out``, or copy the models an identical earlier call trained.

    Parameters
    ----------
    paths
        The training level files (their bytes are part of the key).
    out
        The training folder to fill (as :func:`train` writes it).
    seed, seeds, preset, epochs
        As for :func:`train`.
    cache
        The cache folder (``.stealthsim-cache/models`` at the command line); ``None`` trains
        and stores nothing.
    progress
        :func:`train`'s messages, and ``{"event": "cached", "entry"}`` on a hit.

    Returns
    -------
    bool
        Whether the models came from the cache.
    """
    options = {"seed": seed, "seeds": seeds, "preset": preset, "epochs": epochs}
    if cache is None:
        train(paths, out, progress=progress, **options)
        return False
    cache = Path(cache)
    remove_leftovers(cache)
    entry = cache / cache_key(paths, **options)
    hit = _entry_is_whole(entry)
    if hit:
        if progress is not None:
            progress({"event": "cached", "entry": entry})
    else:
        cache.mkdir(parents=True, exist_ok=True)
        scratch = Path(tempfile.mkdtemp(prefix=f"{SCRATCH_PREFIX}{os.getpid()}-", dir=cache))
        try:
            train(paths, scratch, progress=progress, **options)
            if entry.exists() and not _entry_is_whole(entry):
                shutil.rmtree(entry, ignore_errors=True)  # damaged: replaced by this training
            try:
                scratch.rename(entry)  # atomic: a cache entry is whole or absent
            except OSError:  # another call stored the same entry first
                pass
            if not entry.is_dir():  # not stored (the cache refused it): the models are here
                shutil.copytree(scratch, out, dirs_exist_ok=True)
                return False
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    shutil.copytree(entry, out, dirs_exist_ok=True)
    return hit
