"""Hostile input in the files that are not levels (issue 17): runs files, models, checkpoints
and compiled worlds. Each bad one is a one-line StealthsimError naming the file, never a
traceback."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from test_report import LEVEL

import stealthsim
from stealthsim.batch import MethodOptions
from stealthsim.errors import StealthsimError
from stealthsim.methods import FirstTimeOptions, QconOptions, RrtOptions
from stealthsim.planners.rrt import RrtConfig
from stealthsim.trajectory import Trajectory, load_trajectories
from stealthsim.world.world import World


@pytest.fixture(scope="module")
def hall(tmp_path_factory):
    path = tmp_path_factory.mktemp("level") / "hall.yaml"
    path.write_text(LEVEL.lstrip())
    return stealthsim.load_level(path)


def _one_line_naming(info: pytest.ExceptionInfo, path: Path) -> str:
    message = str(info.value)
    assert "\n" not in message and str(path) in message, message
    return message


def _arrays(path: Path) -> dict[str, np.ndarray]:
    with np.load(path) as data:
        return {k: data[k] for k in data.files}


# -- runs files ----------------------------------------------------------------------------------
RUN = {"level": "hall", "method": "rrt", "success": True, "points": [[0, 0.5, 0.5], [1, 1.5, 0.5]]}


def test_a_point_of_400_digits_is_one_line(tmp_path):
    path = tmp_path / "runs.json"
    path.write_text(json.dumps([dict(RUN, points=[[0, 10**400, 0.5]])]))
    with pytest.raises(StealthsimError, match="'points' must be") as info:
        load_trajectories(path)
    _one_line_naming(info, path)


# -- models and checkpoints ----------------------------------------------------------------------
def _model(tmp_path: Path, checkpoint: bool = False) -> Path:
    from stealthsim.agent.config import TrainConfig
    from stealthsim.agent.qcon import QconModel
    from stealthsim.agent.train import TrainState

    model = QconModel.initial(TrainConfig(hidden=3, epochs=5), np.random.default_rng(1))
    model.info = {"levels": ["hall"]}
    path = tmp_path / ("checkpoint.npz" if checkpoint else "model.npz")
    if checkpoint:
        rng = np.random.default_rng(0).bit_generator.state
        TrainState(model, 2, rng, [{"epoch": 1, "reached": 0.0, "collisions": 0.0}]).save(path)
    else:
        model.save(path)
    return path


def _rewrite(path: Path, **members: np.ndarray) -> Path:
    out = path.with_name("bad-" + path.name)
    np.savez(out, **{**_arrays(path), **members})
    return out


def _meta(path: Path) -> dict:
    return json.loads(str(_arrays(path)["meta"]))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"hidden": "x"}, "hidden must be a whole number"),  # once without the file's name
        ({"reward": None}, "reward must be a string"),
        ({"lr": 10**400}, "bad configuration"),  # once an OverflowError
    ],
)
def test_a_model_with_a_bad_configuration_names_the_file(tmp_path, change, message):
    from stealthsim.agent.qcon import QconModel

    good = _model(tmp_path)
    meta = _meta(good)
    meta["config"].update(change)
    path = _rewrite(good, meta=np.array(json.dumps(meta)))
    with pytest.raises(StealthsimError, match=message) as info:
        QconModel.load(path)
    _one_line_naming(info, path)


@pytest.mark.parametrize("info_value", ["abc", 5, None, [1]])
def test_a_model_whose_info_is_no_object_is_one_line(tmp_path, info_value):
    from stealthsim.agent.qcon import QconModel

    good = _model(tmp_path)
    path = _rewrite(good, meta=np.array(json.dumps({**_meta(good), "info": info_value})))
    with pytest.raises(StealthsimError, match="'info' is not an object") as info:
        QconModel.load(path)
    _one_line_naming(info, path)


@pytest.mark.parametrize(
    "make", [lambda a: np.full(a.shape, "a"), lambda a: np.zeros(a.shape, "V4"), complex]
)
@pytest.mark.parametrize("member", ["w_in", "b_out"])
def test_weights_that_are_not_numbers_are_one_line(tmp_path, make, member):
    from stealthsim.agent.qcon import QconModel

    good = _model(tmp_path)
    value = _arrays(good)[member]
    value = value.astype(complex) if make is complex else make(value)
    path = _rewrite(good, **{member: value})
    with pytest.raises(StealthsimError, match=f"{member} holds .*, not numbers") as info:
        QconModel.load(path)
    _one_line_naming(info, path)


def test_weights_beyond_float32_are_one_line_and_no_warning(tmp_path):
    """float64 weights of 1e300 overflow float32: the error says so, numpy prints nothing."""
    import warnings

    from stealthsim.agent.qcon import QconModel

    good = _model(tmp_path)
    path = _rewrite(good, w_in=np.full(_arrays(good)["w_in"].shape, 1e300))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would be two more lines on stderr
        with pytest.raises(StealthsimError, match="w_in holds non-finite values") as info:
            QconModel.load(path)
    _one_line_naming(info, path)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ([1, 2], "not an object"),  # once an AttributeError
        ({"epoch": float("inf")}, "not a count of epochs"),  # once an OverflowError
        ({"epoch": -3}, "not a count of epochs"),
        ({"epoch": 10**400}, "not a count of epochs"),  # more than its configuration's 5
        ({"epoch": True}, "not a count of epochs"),
        ({"epoch": 2.5}, "not a count of epochs"),
        ({"history": [5]}, "training log"),
        ({"history": [{}]}, "training log"),  # once a KeyError after the whole training
        ({"history": [{"epoch": 1, "reached": "x", "collisions": 0}]}, "training log"),
        ({"history": [{"epoch": 1, "reached": 0.5, "collisions": float("nan")}]}, "training log"),
        ({"history": "abc"}, "training log"),
        ({"rng": {"bit_generator": "PCG64", "state": "x"}}, "damaged training checkpoint"),
        ({"rng": {}}, "damaged training checkpoint"),
        ({"rng": {"bit_generator": "MT19937"}}, "damaged training checkpoint"),
    ],
)
def test_a_checkpoint_with_a_nonsense_state_is_one_line(tmp_path, change, message):
    from stealthsim.agent.train import TrainState

    good = _model(tmp_path, checkpoint=True)
    state = json.loads(str(_arrays(good)["train_state"]))
    state = {**state, **change} if isinstance(change, dict) else change
    text = json.dumps(state, allow_nan=True)
    path = _rewrite(good, train_state=np.array(text))
    with pytest.raises(StealthsimError, match=message) as info:
        TrainState.load(path)
    _one_line_naming(info, path)


def test_a_good_checkpoint_still_loads(tmp_path):
    from stealthsim.agent.train import TrainState

    state = TrainState.load(_model(tmp_path, checkpoint=True))
    assert state.epoch == 2 and state.history == [{"epoch": 1, "reached": 0.0, "collisions": 0.0}]
    assert state.rng_state == np.random.default_rng(0).bit_generator.state


# -- compiled worlds -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("member", "make", "message"),
    [
        ("start", lambda a: np.full(a.shape, np.nan), "start holds float64"),
        ("start", lambda a: np.full(a.shape, "a"), "start holds <U1, not numbers"),
        ("goal_radius", lambda a: np.array("a"), "goal_radius holds <U1"),
        ("goal_radius", lambda a: np.ones(3), r"goal_radius has shape \(3,\)"),
        ("wall_outline_xy", lambda a: np.full(a.shape, "a"), "wall_outline_xy holds"),
        ("enemy_sweep", lambda a: np.full(a.shape, "a"), "enemy_sweep holds"),
        ("route_xy", lambda a: np.full(a.shape, "a"), "route_xy holds"),
        ("enemies", lambda a: np.full(a.shape, "a"), "enemies holds"),
        ("walls", lambda a: np.zeros(a.shape, "M8[s]"), "walls holds"),
        ("fov", lambda a: np.zeros(a.shape, complex), "fov holds complex128"),
        ("goal_xy", lambda a: np.full(a.shape, np.nan), "goal_xy holds non-finite"),  # render
        ("goal_xy", lambda a: np.full(a.shape, 1e308), "outside the 12 x 8 map"),  # crashed
        ("enemies", lambda a: np.full(a.shape, np.nan), "enemies holds non-finite"),
        ("enemy_range", lambda a: np.full(a.shape, np.inf), "enemy_range holds non-finite"),
        ("enemy_fov", lambda a: np.full(a.shape, np.nan), "enemy_fov holds non-finite"),
        ("enemy_range", lambda a: -a, "enemy_range holds negative"),  # first-time: a traceback
        ("enemy_fov", lambda a: -a, "enemy_fov holds negative"),
        ("goal_radius", lambda a: np.array(np.nan), "goal_radius nan is not a radius"),
        ("goal_radius", lambda a: np.array(-1.0), "goal_radius -1.0 is not a radius"),
        ("wall_outline_xy", lambda a: np.full(a.shape, np.inf), "wall_outline_xy holds non-f"),
        ("route_xy", lambda a: np.full(a.shape, np.nan), "route_xy holds non-finite"),
    ],
)
def test_a_world_member_of_the_wrong_kind_is_one_line(hall, tmp_path, member, make, message):
    good = tmp_path / "w.npz"
    hall.save(good)
    path = _rewrite(good, **{member: make(_arrays(good)[member])})
    with pytest.raises(StealthsimError, match=message) as info:
        World.load(path)
    _one_line_naming(info, path)


def test_a_good_world_still_loads(hall, tmp_path):
    path = tmp_path / "w.npz"
    hall.save(path)
    back = World.load(path)
    assert back.fov.tobytes() == hall.fov.tobytes() and back.goal_radius == hall.goal_radius


def test_trajectory_from_dict_unchanged_for_good_records():
    run = Trajectory.from_dict(RUN)
    assert run.points.tolist() == RUN["points"]


# -- what a runs file claims bounds no search ----------------------------------------------------
SHUT = """
version: 1
name: shut
size: [12, 8]
horizon: 30
start: {at: [0.5, 0.5], heading: north}
goal: {at: [10.5, 6.5], radius: 1}
walls: [{rect: [4, 0, 1, 8]}]
"""


def _qcon_runs(phases, **extra):
    return [
        Trajectory(
            "shut", "qcon", False, np.array([[p, 0.5, 0.5], [p + 1, 0.5, 0.5]]), None, "timeout",
            {"seed": 0, "phase": p, **extra},
        )
        for p in phases
    ]  # fmt: skip


@pytest.mark.parametrize(
    ("phases", "extra"),
    [
        ([0, 3], {"max_steps": 10**10}),  # once a search of 10**10 steps per phase: a hang
        ([10**400], {}),  # once an OverflowError
        ([-5], {}),
    ],
)
def test_saved_runs_never_search_beyond_what_a_replay_can_claim(
    write_level, monkeypatch, phases, extra
):
    import stealthsim.planners.search as search
    from stealthsim import methods

    world = stealthsim.load_level(write_level(SHUT))
    asked = []
    real = search.entry_safety

    def spy(world, phases, max_steps=None):
        asked.append((list(phases), max_steps))
        return real(world, phases, max_steps=max_steps)

    monkeypatch.setattr(search, "entry_safety", spy)
    row = methods._qcon_report_row(world, _qcon_runs(phases, **extra))
    assert asked == [] and "verdict" not in row
    assert row["success"]["success_rate"] == 0.0


def test_saved_runs_within_the_bound_are_still_searched(write_level):
    from stealthsim import methods

    world = stealthsim.load_level(write_level(SHUT))
    row = methods._qcon_report_row(world, _qcon_runs([0], max_steps=40))
    assert row["success"]["safe_phases"] == 0 and row["verdict"]["kind"] == "impossible"


# -- training folders: summary.json names no path outside its folder and is read with a bound ----
@pytest.mark.parametrize("name", ["../elsewhere/model.npz", "/tmp/model.npz", "seed-0/../../m.npz"])
def test_a_summary_naming_a_model_outside_its_folder_is_refused(tmp_path, name):
    from stealthsim.agent.seeds import find_models

    folder = tmp_path / "training"
    folder.mkdir()
    (tmp_path / "elsewhere").mkdir()
    _model(tmp_path / "elsewhere")  # a real model there: once it was read
    (folder / "summary.json").write_text(json.dumps({"models": [name]}))
    with pytest.raises(StealthsimError, match="not a file of its folder") as info:
        find_models(folder)
    _one_line_naming(info, folder / "summary.json")


def test_a_summary_without_an_end_is_not_read(tmp_path):
    import os

    from stealthsim.agent.seeds import training_converged, training_digests

    folder = tmp_path / "training"
    folder.mkdir()
    path = _model(folder)
    os.symlink("/dev/zero", folder / "summary.json")  # once read until the memory ran out
    assert training_converged([path]) == (None,) and training_digests([path]) == (None,)
    (folder / "summary.json").unlink()
    (folder / "summary.json").write_text(json.dumps({"converged": True, "models": ["model.npz"]}))
    assert training_converged([path]) == (True,)


# -- option values the library is given (issue 17) -----------------------------------------------
@pytest.mark.parametrize(
    ("options", "message"),
    [
        (RrtOptions(runs=10**30), "RRT runs must be within 1..100000"),
        (QconOptions(runs=10**30), "QCON runs must be within 1..100000"),
        (FirstTimeOptions(runs=10**6), "first-time runs must be within 1..100000"),
        (MethodOptions(runs=10**30), "--runs must be within 1..100000"),
        (MethodOptions(rrt_iterations=10**30), "--rrt-iterations must be within 1..10000000"),
    ],
)
def test_runs_beyond_what_can_finish_are_refused(options, message):
    with pytest.raises(StealthsimError, match=message):
        options.validate()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"max_speed": math.inf}, "maximum speed must be a positive number"),
        ({"max_speed": math.nan}, "maximum speed must be a positive number"),
        ({"max_edge_steps": math.inf}, "RRT edge length must be a positive number"),
        ({"iterations": 10**30}, "RRT iterations must be within 1..10000000"),
    ],
)
def test_an_rrt_configuration_that_cannot_run_or_be_saved_is_refused(change, message):
    with pytest.raises(StealthsimError, match=message):
        RrtConfig(**change).validate()


def test_a_replay_longer_than_can_be_kept_is_one_line(hall):
    from stealthsim.agent.replay import simulate
    from stealthsim.agent.shipped import shipped_model

    with pytest.raises(StealthsimError, match="max steps must be within 1..1000000"):
        simulate(shipped_model()[0], hall, max_steps=10**30)


def test_more_time_samples_than_can_be_counted_are_refused():
    from stealthsim.agent.config import TrainConfig

    with pytest.raises(StealthsimError, match="time samples must be in 1..1000000"):
        TrainConfig(time_samples=10**30).validate()


@pytest.mark.parametrize("fps", [0.0, math.nan, math.inf, 1e-300])
def test_a_film_frame_rate_out_of_range_is_one_line(hall, tmp_path, fps):
    from stealthsim.render import animate

    with pytest.raises(StealthsimError, match="frames per second must be within"):
        animate(hall, tmp_path / "a.gif", fps=fps)
    assert not list(tmp_path.iterdir())
