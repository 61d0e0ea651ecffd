"""The player preset learns to hide: trained on the six training levels (never on the test map),
greedy replays through the paper's Fig. 9 hall wait in an alcove while the guard passes."""

from __future__ import annotations

from stealthsim.agent import simulate, train, waits_for_guards
from stealthsim.agent.presets import DEFAULT_PRESET, preset_config
from stealthsim.agent.replay import entry_phases
from stealthsim.planners.search import entry_safety


def test_the_player_preset_is_the_default_and_differs_from_the_paper():
    player, paper = preset_config(), preset_config("paper")
    assert DEFAULT_PRESET == "player" and player.preset == "player"
    assert paper.inputs == 88 and player.inputs > 88
    assert player.reward == "shaped" and paper.reward == "paper"


def test_three_seeds_learn_to_hide_in_an_alcove(train_levels, fig9):
    hall = fig9
    assert entry_safety(hall, entry_phases(hall, 10)).all()  # every phase can be survived
    runs = []
    for seed in range(3):
        # a short training (600 epochs, a few seconds): the preset's 3000 do better
        model = train(train_levels, preset_config("player", seed=seed, epochs=600))
        runs += simulate(model, hall, runs=10)
    wins = [t for t in runs if t.success]
    assert len(wins) >= 15, [t.reason for t in runs]
    # what the paper shows in Fig. 9 and what a player does: each success lets the guard pass
    assert all(waits_for_guards(hall, t) for t in wins)
    assert any(w["off_line"] for t in wins for w in waits_for_guards(hall, t))


def test_lesson_replay_learns_from_goal_episodes_and_stays_deterministic():
    from conftest import grid_world

    room = grid_world(["........", "...#....", "S..#...G", "........"], horizon=16)
    base = dict(epochs=40, time_samples=400, seed=1)
    plain = train([room], preset_config("player", **base))
    lesson = train([room], preset_config("player", replay=1, **base))
    again = train([room], preset_config("player", replay=1, **base))
    assert any(row["reached"] for row in lesson.history)  # there were lessons to replay
    assert (lesson.w_in != plain.w_in).any()  # the replayed lessons changed the networks
    assert (lesson.w_in == again.w_in).all() and (lesson.b_out == again.b_out).all()
