"""The training cases: QCON's compiled kernel beside a numpy loop and SB3 DQN, the presets, seeds.

:func:`measure_training` times agent-steps per second (environment + learning) on one World in
three ways, in the same run so that the ratios mean something on any machine:

* ``single``: the faithful online mode, :func:`~stealthsim.agent.epoch.run_epoch` with one agent;
* ``vector``: the same kernel with ``agents`` agents in lock-step;
* ``reference``: :func:`~stealthsim.agent.reference.reference_epoch`, a plain per-step
  Python/numpy loop of the same maths: the tests' cross-check of the kernel, never used for
  training.

Exploration runs at temperature 1 with a fixed episode length, so the figures measure the cost of
a step, not how fast a policy happens to reach the goal. :func:`bench_training` sets them beside
Stable-Baselines3 DQN (:func:`~stealthsim.bench.peers.measure_dqn`); :func:`bench_presets` sets
the player preset beside the paper one, and two seeds in two processes beside one.
"""

from __future__ import annotations

import statistics
from typing import Any

import numpy as np

from stealthsim.agent.config import TrainConfig
from stealthsim.agent.qcon import QconModel
from stealthsim.agent.reference import kernel_epoch, reference_epoch
from stealthsim.agent.sensors import n_inputs
from stealthsim.agent.train import PackedWorlds
from stealthsim.bench.levels import (
    TRAIN_LEVEL,
    WorldCache,
    level_stamp,
    paper_level,
    paper_level_path,
)
from stealthsim.bench.peers import measure_dqn
from stealthsim.bench.timing import FULL, BenchBudget, BenchRow, Stopwatch
from stealthsim.world.world import World


def measure_training(
    world: World,
    config: TrainConfig | None = None,
    agents: int = 256,
    steps: int = 400_000,
    reference_steps: int = 4_000,
    repeats: int = 3,
    seed: int = 0,
) -> dict[str, Any]:
    """Agent-steps per second of training on ``world``: single, vectorised and numpy reference.

    Parameters
    ----------
    world
        The level to train on.
    config
        Network and learning settings (default :class:`TrainConfig`); ``agents`` overrides its
        lock-step width.
    agents
        Agents in the vectorised measurement.
    steps
        Agent-steps timed per repeat in the compiled modes (``reference_steps`` for numpy).
    repeats
        Repeats per mode; the median is reported.
    seed
        Seed of weights, phases and exploration.

    Returns
    -------
    dict
        ``single_steps_per_s``, ``vector_steps_per_s``, ``reference_steps_per_s``, the ratios
        ``single_vs_reference`` and ``vector_vs_reference`` and the settings used. The reference
        exists for the paper's sensors and reward only; for other settings its figures are None.
    """
    cfg = config or TrainConfig()
    rng = np.random.default_rng(seed)
    model = QconModel.initial(cfg, rng)
    weights = model.packed()
    packed = PackedWorlds.from_worlds([world], cfg)
    period = world.period
    episode = 2000

    def compiled(n_agents: int, total: int) -> float:
        done = 0
        with Stopwatch() as clock:
            while done < total:
                phases = rng.integers(0, period, size=n_agents)
                seeds = rng.integers(0, 2**63, size=n_agents)
                length = max(1, min(episode, -(-(total - done) // n_agents)))
                stats = kernel_epoch(
                    packed,
                    model,
                    phases,
                    seeds,
                    1.0,
                    length,
                    1.0 / n_agents**cfg.batch_lr_power,
                    weights=weights,
                )
                done += int(stats[:, 0].sum())
        return done / clock.seconds

    def reference(total: int) -> float:
        model.unpack(*weights[:4])
        done = 0
        with Stopwatch() as clock:
            while done < total:
                out = reference_epoch(
                    world,
                    model,
                    int(rng.integers(0, period)),
                    int(rng.integers(0, 2**63)),
                    1.0,
                    min(episode, total - done),
                )
                done += out["steps"]
        return done / clock.seconds

    compiled(1, 2000)  # compile / load the kernels before timing
    compiled(agents, agents * 4)
    single = statistics.median(compiled(1, steps) for _ in range(repeats))
    vector = statistics.median(compiled(agents, steps) for _ in range(repeats))
    # the numpy reference implements the paper's 88 sensors only (it is the kernel's test oracle)
    paper_inputs = cfg.inputs == n_inputs(cfg.view) and cfg.reward == "paper"
    ref = (
        statistics.median(reference(reference_steps) for _ in range(repeats))
        if paper_inputs and reference_steps > 0
        else None
    )
    return {
        "single_steps_per_s": single,
        "vector_steps_per_s": vector,
        "reference_steps_per_s": ref,
        "single_vs_reference": single / ref if ref else None,
        "vector_vs_reference": vector / ref if ref else None,
        "agents": agents,
        "hidden": cfg.hidden,
        "inputs": cfg.inputs,
        "level": world.name,
    }


def training_rows(qcon: dict[str, Any], dqn: dict[str, Any], level: str) -> list[BenchRow]:
    """The four training rows: each QCON mode beside the numpy loop and beside SB3 DQN."""
    single, vector, ref = (
        qcon["single_steps_per_s"],
        qcon["vector_steps_per_s"],
        qcon["reference_steps_per_s"],
    )
    agents = qcon["agents"]
    dqn_rate = dqn.get("steps_per_s")
    if dqn_rate is None:
        dqn_note = dqn.get("missing", "not measured")
    else:
        dqn_note = f"torch threads = {dqn['torch_threads']}"
    dqn_name = "SB3 DQN"
    dqn_extra = {k: v for k, v in dqn.items() if k != "steps_per_s"}
    return [
        BenchRow(
            f"QCON single agent, {level}",
            single,
            "steps/s",
            ref,
            "numpy loop",
            extra={"ratio_key": "qcon_single_over_reference"},
        ),
        BenchRow(
            f"QCON {agents} agents lock-step, {level}",
            vector,
            "steps/s",
            ref,
            "numpy loop",
            extra={"ratio_key": "qcon_vector_over_reference"},
        ),
        BenchRow(
            f"QCON single agent vs DQN, {level}",
            single,
            "steps/s",
            dqn_rate,
            dqn_name,
            target=">= 70x DQN",
            note=dqn_note,
            extra={"ratio_key": "qcon_single_over_dqn", "dqn": dqn_extra},
        ),
        BenchRow(
            f"QCON {agents} agents vs DQN, {level}",
            vector,
            "steps/s",
            dqn_rate,
            dqn_name,
            target=">= 700x DQN",
            note=dqn_note,
            extra={"ratio_key": "qcon_vector_over_dqn", "dqn": dqn_extra},
        ),
    ]


def bench_training(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """QCON training (single, lock-step) beside a numpy loop and SB3 DQN, on a paper level."""
    world = paper_level(TRAIN_LEVEL)
    qcon = measure_training(
        world,
        agents=budget.agents,
        steps=budget.train_steps,
        reference_steps=budget.reference_steps,
        repeats=budget.repeats,
    )
    dqn = measure_dqn(
        world, steps=budget.dqn_steps, warmup=budget.dqn_warmup, repeats=budget.repeats
    )
    rows = training_rows(qcon, dqn, world.name)
    if "steps_per_s" in dqn and dqn["torch_threads"] > 1:
        # Torch's thread pool collapses when other processes hold the cores (up to 8x slower
        # here, against equal speeds when idle): this row shows whether that happened.
        one = measure_dqn(
            world,
            steps=budget.dqn_steps,
            warmup=budget.dqn_warmup,
            repeats=budget.repeats,
            threads=1,
        )
        speedup = one["steps_per_s"] / dqn["steps_per_s"]
        rows.append(
            BenchRow(
                f"SB3 DQN at 1 torch thread, {world.name}",
                one["steps_per_s"],
                "steps/s",
                dqn["steps_per_s"],
                f"{dqn['torch_threads']} threads",
                target="~1x",
                note="the DQN rows above ran under CPU contention: read them with care"
                if speedup > 1.5
                else "no sign of CPU contention in the DQN rows",
                extra={"ratio_key": "dqn_1thread_over_dqn"},
            )
        )
    for row in rows:
        row.extra |= level_stamp(TRAIN_LEVEL)
    return rows


def bench_presets(budget: BenchBudget = FULL, worlds: WorldCache | None = None) -> list[BenchRow]:
    """The player preset beside the paper preset, and two seeds in parallel beside one."""
    from stealthsim.agent.presets import preset_config

    world = paper_level(TRAIN_LEVEL)
    rates = {}
    for preset in ("paper", "player"):
        rates[preset] = measure_training(
            world,
            config=preset_config(preset),
            agents=1,
            steps=budget.train_steps,
            reference_steps=0,
            repeats=budget.repeats,
        )["single_steps_per_s"]
    one, two = measure_seeds(budget.seed_epochs)
    rows = [
        BenchRow(
            f"QCON player preset, single agent, {world.name}",
            rates["player"],
            "steps/s",
            rates["paper"],
            "paper preset",
            target=">= 300,000 steps/s",
            note=f"{preset_config('player').inputs} inputs against 88",
            extra={"ratio_key": "player_over_paper"} | level_stamp(TRAIN_LEVEL),
        ),
        BenchRow(
            "QCON player preset, 2 seeds in 2 processes (train --seeds 2), levels/train",
            two,
            "steps/s",
            one,
            "2 seeds in 1 process",
            target=">= 1.8x",
            note=f"{budget.seed_epochs} epochs per seed, whole train_seeds runs incl. replays",
            extra={"ratio_key": "seeds2_over_seeds1"},
            # at the quick budget process start-up outweighs the training: 1.0x for the 1.9x
            full_only=True,
        ),
    ]
    return rows


def measure_seeds(epochs: int) -> tuple[float, float]:
    """Agent-steps per wall second of ``train_seeds`` for two seeds, serial and parallel.

    One after the other in this process, and in two processes at once: the same two trainings
    both ways (they are deterministic), through the whole multi-seed path of ``stealthsim train
    --seeds 2``: process start, training, the greedy replays and the files, timed from outside.
    The ratio is what the second core buys.
    """
    import tempfile

    import stealthsim
    from stealthsim.agent.presets import preset_config
    from stealthsim.agent.seeds import train_seeds
    from stealthsim.batch import InProcessExecutor, ProcessExecutor

    train_dir = paper_level_path("fig6").parent.parent / "train"
    worlds = [stealthsim.load_level(p) for p in sorted(train_dir.glob("*.yaml"))]
    configs = [preset_config("player", epochs=epochs, seed=s) for s in range(2)]
    out = []
    for executor in (InProcessExecutor(), ProcessExecutor(2)):
        with tempfile.TemporaryDirectory() as tmp, Stopwatch() as clock:
            summary = train_seeds(worlds, configs, tmp, executor)
        out.append(summary["agent_steps"] / clock.seconds)
    return out[0], out[1]
