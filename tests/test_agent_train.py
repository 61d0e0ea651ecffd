"""QCON training: the failure-spot rule, determinism, resuming, and a tiny level it solves."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import grid_world, interrupted_training

from stealthsim.agent import QconModel, TrainConfig, TrainState, simulate, step_world, train
from stealthsim.agent.dynamics import GOAL, OK
from stealthsim.agent.reference import kernel_epoch
from stealthsim.agent.train import CSV_COLUMNS, epoch_rounds
from stealthsim.bench import measure_training
from stealthsim.errors import StealthsimError

#: A small room: the wall ahead of the start must be walked round, and a watched patch on the
#: lower route blinks (seen 4 steps of every 8).
ROOM = [
    ".........",
    "....#....",
    "S...#...G",
    ".........",
    ".........",
]


def room_world(name="room"):
    fov = np.zeros((16, 5, 9), bool)
    for t in range(16):
        if t % 8 < 4:
            fov[t, 0:2, 6] = True
    world = grid_world(ROOM, fov=fov, horizon=16, name=name)
    world.meta["period"] = 8
    return world


#: Settings that solve the room in well under a second.
QUICK = {"epochs": 300, "time_samples": 200, "target_map": "clip", "lr_end": 0.1}


def test_failure_spot_and_restart_after_max_failures():
    # a world where failing is easy: a seen cell blinks around the agent, walls and borders
    fov = np.zeros((7, 3, 4), bool)
    fov[1::2, 1, 1] = True
    fov[::3, 0, 2] = True
    fov[2::3, 2, 2] = True
    world = grid_world(["....", "S#..", "...G"], fov=fov, horizon=7)
    cfg = TrainConfig(hidden=4, max_failures=3)
    model = QconModel.initial(cfg, np.random.default_rng(0))
    start = tuple(int(v) for v in world.start)
    spots = restarts = 0
    for seed in range(6):
        trace = np.zeros((1, 400, 6), np.int64)
        stats = kernel_epoch(
            world, model, np.array([seed]), np.array([seed]), 100.0, 400, trace=trace
        )
        n = int(stats[0, 0])
        t, state, fails = seed, start, 0
        for a, outcome, t2, x, y, h in trace[0, :n]:
            moved = step_world(world, t, *state, int(a))
            assert t2 == t + 1 == moved.t and moved.outcome == outcome
            if outcome in (OK, GOAL):
                assert (x, y, h) == (moved.x, moved.y, moved.heading)
                fails = 0
            else:
                fails += 1
                if fails == cfg.max_failures:  # the 3rd failure in a row: back to the start
                    assert (x, y, h) == start
                    fails = 0
                    restarts += 1
                else:  # back to the failure spot: the cell and heading before the action
                    assert (x, y, h) == state
                    spots += state != start
            t, state = t2, (int(x), int(y), int(h))
    assert spots > 0 and restarts > 0
    assert TrainConfig().max_failures == 50


def test_restart_counter_with_the_default_50():
    # every action fails in a world that is always seen: restarts every 50 failures
    world = grid_world(["SG"], fov=np.ones((3, 1, 2), bool), horizon=3)
    model = QconModel.initial(TrainConfig(hidden=2), np.random.default_rng(0))
    stats = kernel_epoch(world, model, np.array([0]), np.array([1]), 1.0, 120)
    assert stats[0, 0] == 120 and stats[0, 2] == 120  # every step a failure
    assert stats[0, 4] == 2  # 120 failures in a row: restarts after the 50th and the 100th


def test_tiny_level_is_solved_in_seconds():
    world = room_world()
    for seed in (0, 1, 2):
        model = train([world], TrainConfig(seed=seed, **QUICK))
        runs = simulate(model, world, runs=8)
        assert all(r.success for r in runs), (seed, [r.reason for r in runs])
        assert all(r.steps <= 20 for r in runs)
    rows = model.history
    assert len(rows) == QUICK["epochs"] and set(rows[0]) == set(CSV_COLUMNS)
    assert np.mean([r["reached"] for r in rows[-50:]]) > 0.9


def test_same_seed_same_bytes(tmp_path):
    world = room_world()
    for run in range(2):
        model = train([world], TrainConfig(seed=7, epochs=40, time_samples=100))
        model.save(tmp_path / f"m{run}.npz")
        simulate(model, world, runs=3)[1].save(tmp_path / f"t{run}.json")
    assert (tmp_path / "m0.npz").read_bytes() == (tmp_path / "m1.npz").read_bytes()
    assert (tmp_path / "t0.json").read_bytes() == (tmp_path / "t1.json").read_bytes()
    other = train([world], TrainConfig(seed=8, epochs=40, time_samples=100))
    other.save(tmp_path / "m2.npz")
    assert (tmp_path / "m2.npz").read_bytes() != (tmp_path / "m0.npz").read_bytes()


def test_interrupt_writes_a_checkpoint_and_resume_continues_exactly(tmp_path):
    world = room_world()
    cfg = TrainConfig(seed=3, epochs=30, time_samples=100)
    full = train([world], cfg)
    full.save(tmp_path / "full.npz")

    ckpt = tmp_path / "ckpt.npz"
    state = interrupted_training([world], cfg, 12, ckpt, every=5)
    assert state.epoch == 12 and len(state.history) == 12
    QconModel.load(ckpt)  # a checkpoint is also a usable model
    resumed = train([world], cfg, resume=state)
    resumed.save(tmp_path / "resumed.npz")
    assert (tmp_path / "resumed.npz").read_bytes() == (tmp_path / "full.npz").read_bytes()
    assert resumed.history == full.history
    with pytest.raises(StealthsimError, match="not a training checkpoint"):
        TrainState.load(tmp_path / "full.npz")
    # fewer epochs than done cannot be honoured (it returned the model, labelled with 10 epochs)
    with pytest.raises(StealthsimError, match="fewer than the 12 epochs"):
        train([world], TrainConfig(seed=3, epochs=10, time_samples=100), resume=state)


def test_levels_are_cycled_and_the_vectorised_mode_learns():
    a, b = room_world("a"), room_world("b")
    assert [list(r) for r in epoch_rounds(1, 3)] == [[0], [1], [2]]
    assert [list(r) for r in epoch_rounds(4, 2)] == [[0, 1, 0, 1]]
    assert [list(r) for r in epoch_rounds(2, 3)] == [[0, 1], [2, 0]]
    model = train([a, b], TrainConfig(seed=1, epochs=3, time_samples=50))
    assert [(r["epoch"], r["level"]) for r in model.history] == [
        (1, "a"),
        (1, "b"),
        (2, "a"),
        (2, "b"),
        (3, "a"),
        (3, "b"),
    ]
    vec = train([a, b], TrainConfig(seed=1, agents=16, **{**QUICK, "epochs": 150}))
    assert {r["agents"] for r in vec.history} == {8}
    assert np.mean([r.success for r in simulate(vec, a, runs=8)]) >= 0.75


def test_configuration_is_documented_and_checked():
    docs = TrainConfig.field_docs()
    assert set(docs) == set(TrainConfig.__dataclass_fields__)
    assert all(docs.values())
    cfg = TrainConfig(epochs=11, temp_start=1.0, temp_end=0.05)
    assert cfg.temperature(0) == 1.0 and cfg.temperature(10) == pytest.approx(0.05)
    assert cfg.temperature(5) == pytest.approx(0.525)
    for bad in (
        {"epochs": 0},
        {"view": 4},
        {"alpha": 0},
        {"start_phase": "noon"},
        {"target_map": "wrap"},
        {"agents": 0},
        {"lr": -1.0},
    ):
        with pytest.raises(StealthsimError):
            TrainConfig(**bad).validate()
    with pytest.raises(StealthsimError):
        train([], TrainConfig())


def test_measure_training_reports_three_rates():
    out = measure_training(
        room_world(), TrainConfig(hidden=8), agents=8, steps=3000, reference_steps=200, repeats=1
    )
    for key in ("single_steps_per_s", "vector_steps_per_s", "reference_steps_per_s"):
        assert out[key] > 0
    assert out["inputs"] == 88 and out["agents"] == 8


def test_train_seeds_judges_fair_phases_while_the_seeds_train(tmp_path, monkeypatch):
    """The first-time player's verdicts are worked out beside the training, not after it."""
    import threading

    from stealthsim.agent import seeds
    from stealthsim.batch import InProcessExecutor

    started = threading.Event()
    real_fair, real_seed = seeds._fair_phases, seeds.train_seed
    waited = []

    def fair(worlds, runs):
        started.set()
        return real_fair(worlds, runs)

    def seed(job):
        waited.append(started.wait(timeout=20))  # the old order set it only after training
        return real_seed(job)

    monkeypatch.setattr(seeds, "_fair_phases", fair)
    monkeypatch.setattr(seeds, "train_seed", seed)
    world = room_world()
    summary = seeds.train_seeds(
        [world],
        [TrainConfig(seed=1, epochs=5, time_samples=100)],
        tmp_path,
        InProcessExecutor(),
        runs=2,
    )
    assert waited == [True]
    assert summary["greedy"][0]["fair"] == real_fair([world], 2)[0][0]


def test_train_seeds_raises_what_the_fair_phases_raised(tmp_path, monkeypatch):
    from stealthsim.agent import seeds
    from stealthsim.batch import InProcessExecutor

    def fair(worlds, runs):
        raise StealthsimError("the first-time player failed")

    monkeypatch.setattr(seeds, "_fair_phases", fair)
    with pytest.raises(StealthsimError, match="first-time player failed"):
        seeds.train_seeds(
            [room_world()],
            [TrainConfig(seed=1, epochs=2, time_samples=100)],
            tmp_path,
            InProcessExecutor(),
            runs=2,
        )
