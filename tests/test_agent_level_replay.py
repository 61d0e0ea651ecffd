"""Prioritised level replay: off it changes nothing; on it trains more on what still fails."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import grid_world, interrupted_training

from stealthsim.agent import QconModel, TrainConfig, train
from stealthsim.agent.level_replay import (
    LevelSampler,
    level_score,
    rank_weights,
    safe_entry_phases,
)
from stealthsim.agent.qcon import read_npz
from stealthsim.errors import StealthsimError

CORRIDOR = ["#########", "#S.....G#", "#########"]
#: A spiral: the goal is in the middle, the way in goes round twice (an untrained agent, and
#: one trained for a few hundred short epochs, does not find it).
SPIRAL = [
    "..............",
    ".############.",
    ".#..........#.",
    ".#.########.#.",
    ".#.#G.....#.#.",
    ".#.######.#.#.",
    ".#........#.#.",
    ".##########.#.",
    "S...........#.",
]


def easy():
    return grid_world(CORRIDOR, horizon=40, name="easy")


def hard():
    return grid_world(SPIRAL, horizon=80, name="hard")


def seen():
    """The corridor with its goal watched at every step: no phase is safe."""
    fov = np.zeros((40, 3, 9), bool)
    fov[:, 1, 7] = True
    return grid_world(CORRIDOR, horizon=40, fov=fov, name="seen")


def replay_config(**kw):
    values = {
        "epochs": 100,
        "time_samples": 150,
        "seed": 3,
        "target_map": "clip",
        "level_replay": True,
        "level_score_every": 10,
        "level_episodes": 4,
    }
    return TrainConfig(**{**values, **kw})


def test_off_is_the_plain_schedule_and_leaves_the_file_as_it_was(tmp_path):
    worlds = [easy(), hard()]
    plain = train(worlds, TrainConfig(seed=3, epochs=20, time_samples=80))
    off = train(worlds, TrainConfig(seed=3, epochs=20, time_samples=80, level_replay=False))
    plain.save(tmp_path / "plain.npz")
    off.save(tmp_path / "off.npz")
    assert (tmp_path / "plain.npz").read_bytes() == (tmp_path / "off.npz").read_bytes()
    meta = json.loads(str(read_npz(tmp_path / "off.npz")["meta"]))
    assert not [k for k in meta["config"] if k.startswith("level_")]
    assert "level_replay" not in meta["info"]
    # every level once per epoch, in order
    assert [r["level"] for r in plain.history[:4]] == ["easy", "hard", "easy", "hard"]


def test_on_the_same_seed_gives_the_same_schedule_and_bytes(tmp_path):
    worlds = [easy(), hard(), seen()]
    a = train(worlds, replay_config(epochs=40))
    b = train(worlds, replay_config(epochs=40))
    a.save(tmp_path / "a.npz")
    b.save(tmp_path / "b.npz")
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    assert a.history == b.history
    other = train(worlds, replay_config(epochs=40, seed=4))
    levels = [(r["epoch"], r["level"], r["agents"]) for r in a.history]
    assert levels != [(r["epoch"], r["level"], r["agents"]) for r in other.history]
    # the options are stored with the model and read back
    loaded = QconModel.load(tmp_path / "a.npz")
    assert loaded.config.level_replay and loaded.config.level_episodes == 4
    assert sum(a.info["level_replay"]["plays"]) == 40 * 4


def test_on_it_plays_the_failed_level_more_and_never_the_unsolvable_one():
    worlds = [easy(), hard(), seen()]
    model = train(worlds, replay_config(epochs=150))
    scores = model.info["level_replay"]["scores"]
    plays = model.info["level_replay"]["plays"]
    assert scores[0] == 0.0 and scores[1] == 1.0  # the corridor is solved, the spiral is not
    assert plays[1] > 2 * plays[0]
    assert plays[2] == 0  # no entry phase of "seen" is safe: never drawn, never scored
    assert not any(r["level"] == "seen" for r in model.history)
    # without level replay every level is played alike
    plain = train(worlds, TrainConfig(seed=3, epochs=20, time_samples=80, target_map="clip"))
    counts = [sum(r["level"] == w.name for r in plain.history) for w in worlds]
    assert counts == [20, 20, 20]


def test_rank_prioritisation_and_staleness():
    # ties share the better rank; a higher beta flattens the distribution
    p = rank_weights(np.array([0.5, 1.0, 1.0, 0.0]), beta=1.0)
    assert p[1] == p[2] > p[0] > p[3]
    assert np.allclose(p * (1 + 1 + 1 / 3 + 1 / 4), [1 / 3, 1, 1, 1 / 4])
    assert rank_weights(np.array([1.0, 0.0]), beta=0.1)[1] < 1e-3
    sampler = LevelSampler.for_worlds(
        [easy(), hard(), seen()], replay_config(level_rho=1.0), safe_phases=[[0], [0], []]
    )
    sampler.scores[:] = [0.0, 1.0, 0.0]
    sampler.last[:] = [0, 9, 0]
    sampler.count = 10
    # staleness only: the level not drawn for 10 episodes against 1
    assert np.allclose(sampler.probabilities(), [10 / 11, 1 / 11, 0.0])
    sampler.rho = 0.0
    drawn = sampler.draw(200)
    # beta 0.3: rank 2 weighs (1/2) ** (1 / 0.3) = 0.1 of rank 1
    assert 0.8 < (drawn == 1).mean() < 0.97 and not (drawn == 2).any()


def test_no_solvable_level_is_one_error():
    with pytest.raises(StealthsimError, match="no training level has an entry phase"):
        train([seen()], replay_config(epochs=2))
    assert len(safe_entry_phases(seen())) == 0 and len(safe_entry_phases(easy())) == 10
    with pytest.raises(StealthsimError, match="level beta"):
        replay_config(level_beta=0.0).validate()


def test_resume_continues_the_schedule_exactly(tmp_path):
    worlds = [easy(), hard()]
    cfg = replay_config(epochs=30)
    full = train(worlds, cfg)
    full.save(tmp_path / "full.npz")

    state = interrupted_training(worlds, cfg, 12, tmp_path / "ckpt.npz", every=5)
    assert state.epoch == 12 and state.level_replay["count"] == 12 * 4
    resumed = train(worlds, cfg, resume=state)
    resumed.save(tmp_path / "resumed.npz")
    assert (tmp_path / "resumed.npz").read_bytes() == (tmp_path / "full.npz").read_bytes()
    assert resumed.history == full.history


def test_fixed_levels_play_every_epoch_and_learnability_skips_the_solved():
    worlds = [easy(), hard(), easy(), seen()]
    worlds[2].meta["name"] = "easy-2"
    model = train(worlds, replay_config(epochs=60, level_fixed=1, level_episodes=3))
    plays = model.info["level_replay"]["plays"]
    assert plays[0] == 0 and sum(plays) == 60 * 3  # the fixed level is never drawn ...
    assert sum(r["level"] == "easy" for r in model.history) == 60  # ... but played every epoch
    sampler = LevelSampler.for_worlds(
        worlds, replay_config(level_score="learnability"), safe_phases=[[0], [0], [0], []]
    )
    # learnability ranks the half-solved above both the solved and the never-solved
    assert level_score(0.5, "learnability") > level_score(1.0, "learnability") == 0.0
    assert level_score(0.0, "learnability") == 0.0 and level_score(0.0) == 1.0
    sampler.scores[:] = [0.0, level_score(0.5, "learnability"), 0.0, 0.0]
    assert sampler.probabilities()[1] > 0.5
    with pytest.raises(StealthsimError, match="leave none"):
        LevelSampler.for_worlds(worlds, replay_config(level_fixed=4), safe_phases=[[0]] * 4)
