"""Demonstrations in multi-level training (``TrainConfig.demo_passes``): off it changes nothing;
on, the exact path of every level an epoch played is replayed as a lesson after it."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import TINY_HALL, grid_world, interrupted_training

from stealthsim.agent import QconModel, train
from stealthsim.agent.epoch import PackedWorlds
from stealthsim.agent.practice import Demonstration, Demonstrations, optimal_path
from stealthsim.agent.presets import preset_config
from stealthsim.agent.qcon import read_npz
from stealthsim.errors import StealthsimError

CORRIDOR = ["#########", "#S.....G#", "#########"]


def corridor():
    return grid_world(CORRIDOR, horizon=40, name="corridor")


def walled():
    """The corridor with a wall before the goal: the exact search finds no path."""
    return grid_world(["#########", "#S....#G#", "#########"], horizon=40, name="walled")


@pytest.fixture
def hall(write_level):
    from stealthsim.world import load_world

    return load_world(write_level(TINY_HALL, "tiny-hall.yaml"))


def config(**kw):
    return preset_config("player", **{"epochs": 12, "time_samples": 120, "seed": 5, **kw})


def saved(model, path):
    model.save(path)
    return path.read_bytes()


def test_off_changes_nothing_and_leaves_the_field_out_of_the_file(tmp_path, hall):
    worlds = [corridor(), hall]
    plain = train(worlds, config())
    off = train(worlds, config(demo_passes=0))
    assert saved(plain, tmp_path / "plain.npz") == saved(off, tmp_path / "off.npz")
    meta = json.loads(str(read_npz(tmp_path / "off.npz")["meta"]))
    assert not [k for k in meta["config"] if k.startswith("demo_")]
    saved(train(worlds, config(demo_passes=1)), tmp_path / "on.npz")
    meta = json.loads(str(read_npz(tmp_path / "on.npz")["meta"]))
    assert meta["config"]["demo_passes"] == 1
    assert QconModel.load(tmp_path / "on.npz").config.demo_passes == 1
    assert QconModel.load(tmp_path / "off.npz").config.demo_passes == 0
    with pytest.raises(StealthsimError, match="demo passes"):
        config(demo_passes=-1).validate()


def test_on_the_lessons_change_the_weights_and_the_same_seed_gives_the_same_bytes(tmp_path, hall):
    worlds = [corridor(), hall, walled()]
    plain = train(worlds, config())
    a = train(worlds, config(demo_passes=1))
    b = train(worlds, config(demo_passes=1))
    two = train(worlds, config(demo_passes=2))
    assert saved(a, tmp_path / "a.npz") == saved(b, tmp_path / "b.npz")
    assert a.history == b.history
    assert not np.array_equal(a.w_in, plain.w_in)
    assert not np.array_equal(two.w_in, a.w_in)
    # the episodes themselves see the changed weights: the log differs from the plain run's
    assert a.history != plain.history


def test_a_lesson_is_the_levels_exact_path_from_its_real_start_and_none_without_one(hall):
    cfg = config()
    worlds = [corridor(), hall, walled()]
    packed = PackedWorlds.from_worlds(worlds, cfg)  # levels of different sizes, padded
    demos = Demonstrations(worlds, cfg, packed, passes=1)
    assert demos.demonstration(2) is None and optimal_path(walled()) is None
    demo = demos.demonstration(1)
    assert demo is demos.demonstration(1)  # built once, cached
    # level 1 of the padded pack teaches what the hall alone would (practice's demonstration)
    alone = Demonstration(hall, optimal_path(hall), cfg, PackedWorlds.from_worlds([hall], cfg))
    for got, want in zip(demo.lesson(0), alone.lesson(0), strict=True):
        assert np.array_equal(got, want)
    states, counts, actions, rewards, terminal = demo.lesson(0)
    assert len(actions) == len(optimal_path(hall)) and terminal[-1] and not terminal[:-1].any()
    assert optimal_path(hall)[0].tolist() == [0, *(int(v) for v in hall.start[:3])]
    # teach: each level played once, the one with no path gets no lesson
    weights = QconModel.initial(cfg, np.random.default_rng(0)).packed()
    before = [w.copy() for w in weights[:4]]
    assert demos.teach(np.array([2, 1, 1, 0, 2]), weights, 0.1) == 2
    assert any(not np.array_equal(x, y) for x, y in zip(before, weights[:4], strict=True))
    untouched = QconModel.initial(cfg, np.random.default_rng(0)).packed()
    assert demos.teach(np.array([2]), untouched, 0.1) == 0
    assert all(np.array_equal(x, y) for x, y in zip(before, untouched[:4], strict=True))


def test_resume_gives_the_bytes_of_an_uninterrupted_run(tmp_path, hall):
    worlds = [corridor(), hall]
    cfg = config(demo_passes=1)
    full = train(worlds, cfg)

    state = interrupted_training(worlds, cfg, 7, tmp_path / "ckpt.npz", every=5)
    assert state.epoch == 7 and state.model.config.demo_passes == 1
    # the checkpoint's configuration wins: the resumed run keeps its demonstrations
    resumed = train(worlds, config(), resume=state)
    assert saved(resumed, tmp_path / "resumed.npz") == saved(full, tmp_path / "full.npz")
    assert resumed.history == full.history


def test_the_lessons_rotate_over_entry_phases_each_walking_unseen_from_its_phase(hall):
    from stealthsim.agent.dynamics import step_world
    from stealthsim.constants import GOAL, OK
    from stealthsim.planners.search import plan_optimal

    cfg = config(demo_phases=4)
    worlds = [corridor(), hall]
    demos = Demonstrations(worlds, cfg, PackedWorlds.from_worlds(worlds, cfg), 1, phases=4)
    period = int(hall.period)
    assert [demos.phase(1, e) for e in range(5)] == [
        0,
        period // 4,
        period // 2,
        3 * period // 4,
        0,
    ]
    assert Demonstrations(worlds, cfg, None, 1).phase(1, 3) == 0  # one phase: step 0 always
    # phase 0 is the plain search; another phase enters later and walks unseen from there
    assert np.array_equal(plan_optimal(hall, 0).states, plan_optimal(hall).states)
    paths = {}
    for e in range(4):
        p = demos.phase(1, e)
        demo = demos.demonstration(1, p)
        paths[p] = demo.path
        assert demo.path[0].tolist() == [p, *(int(v) for v in hall.start[:3])]
        states, counts, actions, rewards, terminal = demo.lesson(0)
        t, x, y, h = (int(v) for v in demo.path[0])
        for k, a in enumerate(actions):
            r = step_world(hall, t, x, y, h, int(a))
            assert r.outcome == (GOAL if k + 1 == len(actions) else OK)
            t, x, y, h = r.t, r.x, r.y, r.heading
    # the guard's timing makes some phase's path differ from step 0's (a wait, another length)
    assert any(not np.array_equal(v[:, 1:], paths[0][:, 1:]) for v in paths.values())


def test_rotated_lessons_are_deterministic_and_resume_exactly(tmp_path, hall):
    worlds = [corridor(), hall]
    cfg = config(demo_passes=1, demo_phases=3)
    full = train(worlds, cfg)
    again = train(worlds, cfg)
    one = train(worlds, config(demo_passes=1))
    assert saved(full, tmp_path / "full.npz") == saved(again, tmp_path / "again.npz")
    assert not np.array_equal(full.w_in, one.w_in)

    state = interrupted_training(worlds, cfg, 4, tmp_path / "ckpt.npz", every=3)
    resumed = train(worlds, config(), resume=state)
    assert resumed.config.demo_phases == 3
    assert saved(resumed, tmp_path / "resumed.npz") == tmp_path.joinpath("full.npz").read_bytes()
    meta = json.loads(str(read_npz(tmp_path / "full.npz")["meta"]))
    assert meta["config"]["demo_phases"] == 3


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("demo_passes", "3", "demo_passes must be a whole number, got '3'"),
        ("demo_passes", "abc", "demo_passes must be a whole number, got 'abc'"),
        ("demo_passes", 1.5, "demo_passes must be a whole number, got 1.5"),
        ("demo_passes", True, "demo_passes must be a whole number, got True"),
        ("demo_phases", [2], "demo_phases must be a whole number, got [2]"),
        ("demo_phases", 2.0, "demo_phases must be a whole number, got 2.0"),
        ("lr", "fast", "lr must be a number, got 'fast'"),
        ("level_replay", 1, "level_replay must be true or false, got 1"),
        ("reward", 3, "reward must be a string, got 3"),
    ],
)
def test_a_value_of_the_wrong_type_is_a_one_line_error_not_a_type_error(field, value, message):
    # a --set demo_passes=abc (reproduce, train_shipped) reached validate()'s comparisons
    with pytest.raises(StealthsimError) as info:
        config(**{field: value}).validate()
    assert str(info.value) == f"training configuration: {message}"


def test_numpy_numbers_and_the_presets_still_validate():
    config(demo_passes=np.int64(2), demo_phases=np.int32(3), lr=np.float32(0.5)).validate()
    config(lr=2, lr_end=None, time_samples=None).validate()  # an int where a float goes: fine
    preset_config("paper").validate()
    preset_config("player").validate()
