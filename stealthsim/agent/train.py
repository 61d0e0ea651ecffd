"""QCON training: the Python driver around the epoch kernel, with checkpoints and the CSV log.

:func:`train` runs the epochs: per epoch the temperature and step size of the schedule, the
lock-step rounds of agents over the training levels (:func:`epoch_rounds`), each one call of the
numba kernel :func:`~stealthsim.agent.epoch.run_epoch` (the per-step algorithm is described in
:mod:`stealthsim.agent.epoch`), then the rows of ``training.csv`` (:data:`CSV_COLUMNS`), the
progress callback (:class:`EpochReport`) and a resumable checkpoint (:class:`TrainState`) every
``checkpoint_every`` epochs, at the end and on Ctrl-C. The kernel's names stay importable from here.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from stealthsim import seeding
from stealthsim.agent.config import START_PHASES, TARGET_MAPS, TrainConfig  # noqa: F401
from stealthsim.agent.epoch import (  # noqa: F401  (the kernel's names, importable from here too)
    N_STATS,
    NO_TRACE,
    STAT_CAUGHT,
    STAT_COLLISIONS,
    STAT_REACHED,
    STAT_RESTARTS,
    STAT_REWARD,
    STAT_STEPS,
    EpochState,
    PackedWorlds,
    _next_uniform,
    boltzmann,
    replay_lesson,
    run_epoch,
)
from stealthsim.agent.level_replay import LevelSampler
from stealthsim.agent.qcon import QconModel, read_npz, write_npz
from stealthsim.agent.sensors import window_offsets
from stealthsim.errors import StealthsimError
from stealthsim.world.world import World


def default_time_samples(world: World) -> int:
    """Time samples per epoch for a level: ``clip(8 * (width + height), 500, 2000)``."""
    return int(np.clip(8 * (world.width + world.height), 500, 2000))


# -- the training driver -------------------------------------------------------------------------
@dataclass
class EpochReport:
    """What the progress callback receives after each epoch."""

    epoch: int  # 1-based, epochs completed
    epochs: int
    temperature: float
    rows: list[dict[str, Any]]  # this epoch's rows of training.csv
    success_rate: float  # reached fraction over the last 20 epochs
    collisions: float  # mean failures per agent this epoch
    agent_steps: int  # agent-steps this epoch


@dataclass(eq=False)
class TrainState:
    """A resumable training run: the model, the epochs done, the random generator, the log."""

    model: QconModel
    epoch: int
    rng_state: dict[str, Any]
    history: list[dict[str, Any]] = field(default_factory=list)
    level_replay: dict[str, Any] | None = None
    """The level sampler's state (:meth:`LevelSampler.state`) when level replay is on."""

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the checkpoint atomically (a model file plus the training state)."""
        import json

        arrays = self.model.arrays()
        state = {"epoch": self.epoch, "rng": self.rng_state, "history": self.history}
        if self.level_replay is not None:
            state["level_replay"] = self.level_replay
        arrays["train_state"] = np.array(json.dumps(state, sort_keys=True))
        write_npz(path, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> TrainState:
        """Read a checkpoint written by :meth:`save`; anything else raises StealthsimError."""
        import json

        arrays = read_npz(path)
        model = QconModel.from_arrays(arrays, str(path))
        if "train_state" not in arrays:
            raise StealthsimError(f"{path}: a model, not a training checkpoint (nothing to resume)")
        try:
            state = json.loads(str(arrays["train_state"]))
            if not isinstance(state, dict):
                raise TypeError("the training state is not an object")
            epoch, history = state["epoch"], state["history"]
            if type(epoch) is not int or not 0 <= epoch <= model.config.epochs:
                raise ValueError(f"epoch {str(epoch)[:40]} is not a count of epochs")
            if not isinstance(history, list) or not all(_log_row(r) for r in history):
                raise TypeError("the training log is not a list of epoch rows")
            # the random generator's state, set on a scratch generator as train() will set it
            np.random.default_rng(0).bit_generator.state = state["rng"]
            replay = state.get("level_replay")
            return cls(
                model,
                epoch,
                dict(state["rng"]),
                history,
                None if replay is None else dict(replay),
            )
        except (ValueError, KeyError, TypeError, RecursionError, OverflowError) as exc:
            raise StealthsimError(f"{path}: damaged training checkpoint ({exc})") from exc


def _log_row(row: Any) -> bool:
    """Whether ``row`` is a training log row the learning curve can draw (a checkpoint's log)."""
    import math

    def number(v: Any) -> bool:
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    return (
        isinstance(row, dict)
        and type(row.get("epoch")) is int
        and all(number(row.get(k)) for k in ("reached", "collisions"))
    )


def epoch_rounds(n_agents: int, n_levels: int) -> list[np.ndarray]:
    """Level of each agent in each lock-step round of an epoch.

    An epoch covers every training level: ``ceil(levels / agents)`` rounds of ``agents`` agents,
    agent ``i`` of round ``r`` on level ``(r * agents + i) mod levels``. One agent therefore plays
    the levels one after the other; with ``agents >= levels`` one round holds them all.
    """
    rounds = -(-n_levels // n_agents)
    return [
        ((r * n_agents + np.arange(n_agents)) % n_levels).astype(np.int64) for r in range(rounds)
    ]


def train(
    worlds: list[World],
    config: TrainConfig,
    progress: Callable[[EpochReport], None] | None = None,
    checkpoint: str | os.PathLike[str] | None = None,
    checkpoint_every: int = 100,
    resume: TrainState | None = None,
    curriculum: Any = None,
    initial: QconModel | None = None,
    safe_phases: Sequence[Sequence[int]] | None = None,
    stop: Callable[[int, Callable[[], QconModel]], bool] | None = None,
    stream: tuple[int, ...] = (),
) -> QconModel:
    """Train QCON networks on ``worlds`` (cycled through) and return the model.

    Parameters
    ----------
    worlds
        Training levels.
    config
        The run's configuration; ``resume`` overrides it with the checkpoint's own except for
        ``epochs`` (so a run can be extended).
    progress
        Called after every epoch with an :class:`EpochReport` (the library never prints).
    checkpoint
        Path of a checkpoint written every ``checkpoint_every`` epochs, at the end and when the
        run is interrupted (KeyboardInterrupt is re-raised after writing it).
    resume
        A :class:`TrainState` to continue from.
    curriculum
        A :class:`~stealthsim.agent.practice.ReverseCurriculum` choosing each epoch's start
        state (one level only; practice), or None: every epoch from the level's start.
    initial
        Networks to start from instead of fresh ones (their inputs and hidden units must be
        ``config``'s); ignored with ``resume``.
    safe_phases
        With ``config.level_replay``: per level, the entry phases the exact search gets through
        (:func:`~stealthsim.agent.level_replay.safe_entry_phases`), when the caller has them;
        None: the search runs here.
    stop
        Called after every epoch with the epochs done and a function returning the model at
        that epoch; True ends the training there (practice's early stop).
    stream
        A sub-stream of the seed's random generator (:func:`stealthsim.seeding.rng`): practice
        restarts a seed on another stream; ``()`` is the seed's own.

    Returns
    -------
    QconModel
        The trained model; ``model.history`` holds the rows of ``training.csv``.
    """
    if resume is not None:
        config = TrainConfig(**{**asdict(resume.model.config), "epochs": config.epochs})
        if config.epochs < resume.epoch:
            raise StealthsimError(
                f"epochs = {config.epochs} is fewer than the {resume.epoch} epochs the "
                "checkpoint has already done (a resumed run can only be extended)"
            )
    config.validate()
    if curriculum is not None and len(worlds) != 1:
        raise StealthsimError("a reverse curriculum trains on one level")
    packed = PackedWorlds.from_worlds(worlds, config)
    rng = seeding.rng(config.seed, *stream)
    if resume is not None:
        rng.bit_generator.state = resume.rng_state
        model = resume.model
        model.config = config
        history = list(resume.history)
        first = resume.epoch
    elif initial is not None:
        if (initial.n_inputs, initial.hidden) != (config.inputs, config.hidden):
            raise StealthsimError(
                f"the starting model has {initial.n_inputs} inputs and {initial.hidden} hidden "
                f"units, not the {config.inputs} and {config.hidden} of this training"
            )
        model = QconModel(
            initial.w_in.copy(),
            initial.b_hidden.copy(),
            initial.w_out.copy(),
            initial.b_out.copy(),
            config,
        )
        history = []
        first = 0
    else:
        model = QconModel.initial(config, rng)
        history = []
        first = 0
    # prioritised level replay draws each epoch's levels from a stream of its own
    sampler = None
    if config.level_replay:
        sampler = LevelSampler.for_worlds(worlds, config, safe_phases)
        if resume is not None and resume.level_replay is not None:
            sampler.restore(resume.level_replay)
    sensors = None
    # demonstrations: the exact path of every level an epoch played, as a lesson after it
    demos = None
    if config.demo_passes > 0 and curriculum is None:
        from stealthsim.agent.practice import Demonstrations

        demos = Demonstrations(worlds, config, packed, config.demo_passes, config.demo_phases)
    # the curriculum draws its start states from a stream of its own
    path_rng = seeding.rng(config.seed, 1, *stream) if curriculum is not None else None
    w_in, b_hid, w_out, b_out, mask = model.packed()
    offsets = window_offsets(config.view, config.world_aligned)
    spec = config.spec()
    steps_per_level = np.array(
        [config.time_samples or default_time_samples(w) for w in worlds], dtype=np.int64
    )
    batch_scale = 1.0 / config.agents**config.batch_lr_power
    q_lo, q_span = config.q_range()
    recent: list[float] = []

    # The state at the last epoch boundary; a Ctrl-C may land anywhere (even while the kernel
    # is changing the weights), so this is what a checkpoint written on interrupt holds.
    committed = (
        first,
        rng.bit_generator.state,
        len(history),
        [a.copy() for a in (w_in, b_hid, w_out, b_out)],
        None if sampler is None else sampler.state(),
    )

    def snapshot(
        epoch: int,
        rng_state: dict[str, Any],
        n_rows: int,
        weights: list[np.ndarray],
        replay_state: dict[str, Any] | None,
    ) -> TrainState:
        model.unpack(*weights)
        model.info = _info(packed, epoch, config)
        if replay_state is not None:  # how often each level was played, and its last score
            model.info["level_replay"] = {
                "scores": [round(v, 4) for v in replay_state["scores"]],
                "plays": replay_state["plays"],
            }
        return TrainState(model, epoch, rng_state, list(history[:n_rows]), replay_state)

    try:
        for epoch in range(first, config.epochs):
            temp = config.temperature(epoch)
            lr_eff = config.step_size(epoch) * batch_scale
            levels, parts = [], []
            args = packed.kernel_args()
            on_path = None
            if curriculum is not None:
                on_path = curriculum.start(epoch, config.epochs, path_rng)
                if on_path is not None:  # this epoch starts on the optimal path
                    args = args._replace(start=np.array([on_path[1:4]], dtype=np.int64))
            if sampler is None:
                schedule = epoch_rounds(config.agents, len(worlds))
            else:
                schedule = sampler.rounds(config.agents)
            for level in schedule:
                spread = None
                if on_path is None and curriculum is not None:
                    spread = curriculum.real_phase(packed.period[level], path_rng)
                if on_path is not None:
                    phase = np.full(len(level), on_path[0], dtype=np.int64)
                elif spread is not None:  # practice after its curriculum: spread phases
                    phase = spread
                elif config.start_phase == "random":
                    phase = rng.integers(0, packed.period[level])
                else:
                    phase = np.zeros(len(level), dtype=np.int64)
                seeds = rng.integers(0, 2**63, size=len(level), dtype=np.int64)
                parts.append(
                    run_epoch(
                        EpochState(
                            args,
                            offsets,
                            spec,
                            w_in,
                            b_hid,
                            w_out,
                            b_out,
                            mask,
                            level,
                            phase.astype(np.int64),
                            steps_per_level[level],
                            seeds.astype(np.uint64),
                            temp / q_span,
                            config.alpha,
                            config.gamma,
                            lr_eff,
                            q_lo,
                            q_span,
                            config.max_failures,
                            config.reward == "shaped",
                            config.step_cost,
                            config.gap,
                            config.replay,
                            NO_TRACE,
                        )
                    )
                )
                levels.append(level)
            if curriculum is not None:  # practice: the exact path as a lesson
                curriculum.teach(packed, config, (w_in, b_hid, w_out, b_out, mask), lr_eff)
            level = np.concatenate(levels)
            if demos is not None:  # the exact path of each level played, as a lesson
                demos.teach(level, (w_in, b_hid, w_out, b_out, mask), lr_eff, epoch)
            stats = np.concatenate(parts)
            rows = _rows(epoch, level, stats, packed.names, temp)
            if curriculum is not None:
                curriculum.record(epoch, float(stats[:, STAT_REACHED].mean()))
                for row in rows:
                    row["start"] = "real" if on_path is None else "path"
            history += rows
            recent = (recent + [float(np.mean([row["reached"] for row in rows]))])[-20:]
            if sampler is not None and (epoch + 1) % sampler.score_every == 0:
                sensors = sampler.rescore((w_in, b_hid, w_out, b_out), config, worlds, sensors)
            committed = (
                epoch + 1,
                rng.bit_generator.state,
                len(history),
                [a.copy() for a in (w_in, b_hid, w_out, b_out)],
                None if sampler is None else sampler.state(),
            )
            if checkpoint is not None and (epoch + 1) % checkpoint_every == 0:
                snapshot(*committed).save(checkpoint)
            if progress is not None:
                progress(
                    EpochReport(
                        epoch=epoch + 1,
                        epochs=config.epochs,
                        temperature=temp,
                        rows=rows,
                        success_rate=float(np.mean(recent)),
                        collisions=float(stats[:, STAT_COLLISIONS].mean()),
                        agent_steps=int(stats[:, STAT_STEPS].sum()),
                    )
                )
            if stop is not None and stop(epoch + 1, lambda at=committed: snapshot(*at).model):
                break
    except KeyboardInterrupt:
        if checkpoint is not None:
            snapshot(*committed).save(checkpoint)
        raise
    state = snapshot(*committed)
    if checkpoint is not None:
        state.save(checkpoint)
    model.history = list(history)
    return model


def _info(packed: PackedWorlds, epochs_done: int, config: TrainConfig) -> dict[str, Any]:
    return {
        "levels": list(packed.names),
        "epochs_done": int(epochs_done),
        "inputs": config.inputs,
    }


def _rows(
    epoch: int, level: np.ndarray, stats: np.ndarray, names: list[str], temp: float
) -> list[dict[str, Any]]:
    rows = []
    for lv in np.unique(level):
        sel = stats[level == lv]
        rows.append(
            {
                "epoch": epoch + 1,
                "level": names[lv],
                "agents": int(len(sel)),
                "steps": float(sel[:, STAT_STEPS].mean()),
                "reward": round(float(sel[:, STAT_REWARD].mean()), 6),
                "collisions": float(sel[:, STAT_COLLISIONS].mean()),
                "caught": float(sel[:, STAT_CAUGHT].mean()),
                "restarts": float(sel[:, STAT_RESTARTS].mean()),
                "reached": float(sel[:, STAT_REACHED].mean()),
                "temperature": round(temp, 6),
            }
        )
    return rows


#: Columns of ``training.csv`` (one row per epoch and level; means over that level's agents).
CSV_COLUMNS = (
    "epoch",
    "level",
    "agents",
    "steps",
    "reward",
    "collisions",
    "caught",
    "restarts",
    "reached",
    "temperature",
)
