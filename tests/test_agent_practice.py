"""Practice on one level: the reverse curriculum, the starting model, keeping the better model."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import grid_world

from stealthsim.agent import QconModel, train
from stealthsim.agent.practice import (
    CHECK_RUNS,
    PRACTICE_EPOCHS,
    ReverseCurriculum,
    check_rate,
    converged,
    keep_better,
    practice_enabled,
    practice_epochs,
    starting_model,
)
from stealthsim.agent.presets import preset_config
from stealthsim.constants import Action
from stealthsim.errors import StealthsimError
from stealthsim.planners.search import plan_optimal, safe_region

TINY = """
version: 1
name: tiny
size: [9, 5]
horizon: 40
start: {at: [0.5, 2.5], heading: east}
goal: {at: [8.5, 2.5], radius: 0.5}
walls:
  - rect: [4, 2, 1, 2]
"""

#: A corridor with a blinking patch half way: the optimal path must wait for it.
CORRIDOR = ["S..........G"]


def corridor_world():
    fov = np.zeros((24, 1, 12), bool)
    for t in range(24):
        if t % 6 < 3:
            fov[t, 0, 6] = True
    world = grid_world(CORRIDOR, fov=fov, horizon=24, name="corridor")
    world.meta["period"] = 6
    return world


def test_curriculum_starts_on_the_optimal_path_inside_the_safe_region_near_the_goal_first():
    world = corridor_world()
    cur = ReverseCurriculum.for_world(world, bands=4, window=3, threshold=0.6, share=0.9)
    path = plan_optimal(world).states
    safe = safe_region(world)
    assert len(cur.path) == len(path) - 1  # every state before the goal
    rng = np.random.default_rng(0)
    first = [cur.start(0, 100, rng) for _ in range(40)]
    on_time = 0
    for t, x, y, h in first:
        assert safe[t, y, x]  # inside the safe region at the step it is entered
        rows = [r for r in path if tuple(r[1:]) == (x, y, h)]
        assert rows  # a state of the optimal path ...
        # ... in band 0, the last quarter of the path, next to the goal
        assert max(int(r[0]) for r in rows) >= len(cur.path) * 3 // 4
        on_time += any(int(r[0]) == t for r in rows)
    assert 5 < on_time < 40  # entered at the path's own step about half of the time
    # failures keep the band; successes from it move it back
    for e in range(5):
        cur.start(e, 100, rng)
        cur.record(e, 0.0)
    assert cur.band == 0
    for e in range(5, 8):
        cur.start(e, 100, rng)
        cur.record(e, 1.0)
    assert cur.band == 1 and cur.passed == 1
    # passing the last band (which holds the real start) ends the curriculum
    e = 8
    while cur.done_at is None:
        cur.start(e, 100, rng)
        cur.record(e, 1.0)
        e += 1
    assert cur.passed == 4 and cur.band_rows(3).start == 0
    assert cur.start(e, 100, rng) is None  # from now on: the real start


def test_curriculum_ends_at_its_share_of_the_epochs_even_without_success():
    cur = ReverseCurriculum.for_world(corridor_world(), share=0.5)
    rng = np.random.default_rng(1)
    assert cur.start(49, 100, rng) is not None
    assert cur.start(50, 100, rng) is None and cur.done_at == 50


def test_an_unsolvable_level_has_no_curriculum():
    fov = np.ones((10, 1, 5), bool)
    fov[:, 0, 0] = False
    world = grid_world(["S...G"], fov=fov, horizon=10)
    assert ReverseCurriculum.for_world(world) is None


def test_training_with_the_curriculum_logs_where_episodes_started_and_is_reproducible():
    world = corridor_world()
    cfg = preset_config("player", epochs=60, time_samples=60, seed=3)

    def run():
        cur = ReverseCurriculum.for_world(world, window=4, share=0.5)
        return train([world], cfg, curriculum=cur), cur

    m1, cur = run()
    m2, _ = run()
    assert np.array_equal(m1.w_in, m2.w_in)
    starts = [r["start"] for r in m1.history]
    assert starts[: cur.done_at] == ["path"] * cur.done_at
    assert set(starts[cur.done_at :]) == {"real"} and cur.done_at <= 30
    # episodes from near the goal are short
    assert m1.history[0]["steps"] < m1.history[-1]["steps"] or m1.history[0]["reached"] == 1.0
    plain = train([world], cfg)
    assert "start" not in plain.history[0]  # without a curriculum: today's rows
    with pytest.raises(StealthsimError, match="one level"):
        train([world, world], cfg, curriculum=cur)


def _biased(config, action: int) -> QconModel:
    """A model whose greedy choice is always ``action``."""
    model = QconModel.initial(config, np.random.default_rng(0))
    model.w_in[:] = 0
    model.w_out[:] = 0
    model.b_out[:] = 0
    model.b_out[action] = 1.0
    return model


def test_keep_better_keeps_the_first_time_model_when_practice_did_worse():
    world = grid_world(["S...G"], horizon=20)
    cfg = preset_config("player", epochs=1)
    walker, idler = _biased(cfg, Action.FORWARD), _biased(cfg, Action.STAY)
    practised = _biased(cfg, Action.STAY)
    verdict = keep_better(practised, walker, world, 4, (True,) * 4)
    assert verdict == {"kept": "first-time", "practised_rate": 0.0, "first_time_rate": 1.0}
    assert np.array_equal(practised.b_out, walker.b_out) and practised.info["kept"] == "first-time"
    practised = _biased(cfg, Action.FORWARD)
    verdict = keep_better(practised, idler, world, 4, (True,) * 4)
    assert verdict["kept"] == "practised" and verdict["practised_rate"] == 1.0
    assert keep_better(practised, None, world, 4, None)["first_time_rate"] is None


def test_the_first_time_model_is_judged_as_its_first_time_answer_replays_it():
    from stealthsim.agent.replay import STALL_STEPS, foresight_for, simulate

    # an idler: its networks never leave the start, but as a first-time answer (with foresight)
    # it is planned on to the goal after STALL_STEPS steps; practice's own check says 0 %
    world = grid_world(["S...G"], horizon=8 * STALL_STEPS)
    cfg = preset_config("player", epochs=1)
    idler = _biased(cfg, Action.STAY)
    assert all(t.success for t in simulate(idler, world, 4))
    practised = _biased(cfg, Action.STAY)
    verdict = keep_better(practised, idler, world, 4, (True,) * 4)
    assert verdict == {"kept": "first-time", "practised_rate": 0.0, "first_time_rate": 1.0}
    # the kept first-time model replays as its first-time answer did, though trained here
    assert foresight_for(practised, world, trained_here=True)
    assert not foresight_for(_biased(cfg, Action.STAY), world, trained_here=True)


def _counted(fn, calls):
    def counted(model, world, phases, lookahead=0, stall=0, foresight=False):
        calls.append((lookahead, stall))
        return fn(model, world, phases, lookahead, stall, foresight)

    return counted


def test_practice_judges_a_model_by_the_worse_of_its_networks_and_its_reported_replay(
    monkeypatch,
):
    from stealthsim.agent import practice
    from stealthsim.agent.replay import STALL_STEPS, simulate

    # a model that only stands still: its networks alone never leave the start, but the replay
    # as reported moves it on after STALL_STEPS steps, one cell at a time, to the goal
    world = grid_world(["S...G"], horizon=8 * STALL_STEPS)
    idler = _biased(preset_config("player", epochs=1), Action.STAY)
    phases = np.arange(3)
    assert all(t.success for t in simulate(idler, world, 3))  # what the report would say
    assert not any(practice.greedy_successes(idler, world, phases))
    assert check_rate(idler, world, phases, None) == 0.0  # untrained networks: not converged
    # the other way round: networks through, the reported replay not (stubbed), counts as not
    calls = []

    def stub(model, world, phases, lookahead=0, stall=0, foresight=False):
        calls.append((lookahead, stall))
        return [lookahead == 0] * len(phases)

    monkeypatch.setattr(practice, "greedy_successes", stub)
    assert check_rate(idler, world, phases, (True, True, False)) == 0.0
    assert calls == [(0, 0), (4, STALL_STEPS)]
    calls.clear()  # below the best check so far: the second replay could not change a decision
    assert check_rate(idler, world, phases, None, floor=1.5) == 1.0 and calls == [(0, 0)]
    paper = _biased(preset_config("paper", epochs=1), Action.STAY)
    calls.clear()
    assert check_rate(paper, world, phases, None) == 1.0 and calls == [(0, 0)]  # no look-ahead
    calls.clear()  # nor when the networks alone get through nowhere (the idler, unstubbed)
    monkeypatch.undo()
    monkeypatch.setattr(practice, "greedy_successes", _counted(practice.greedy_successes, calls))
    assert check_rate(idler, world, phases, None) == 0.0 and calls == [(0, 0)]


def test_train_starts_from_a_given_model_and_refuses_another_layout():
    world = corridor_world()
    cfg = preset_config("player", epochs=1, time_samples=5)
    start = _biased(cfg, Action.FORWARD)
    model = train([world], cfg, initial=start)
    assert not np.array_equal(model.w_in, QconModel.initial(cfg, np.random.default_rng(0)).w_in)
    assert model.b_out[Action.FORWARD] > 0.5  # it went on from the given networks
    other = preset_config("player", epochs=1, hidden=7)
    with pytest.raises(StealthsimError, match="hidden"):
        train([world], other, initial=start)


def test_converged_needs_the_real_start_and_a_greedy_success():
    rows = [{"reached": 1.0, "start": "path"}] * 30 + [{"reached": 0.0, "start": "real"}] * 20
    assert not converged(rows, 1.0)  # only ever reached from the path
    rows += [{"reached": 1.0}] * 20
    assert converged(rows, 0.5) and not converged(rows, 0.0)


def test_practice_is_one_level_with_the_player_preset_and_not_a_resumed_run(tmp_path):
    one, two = [corridor_world()], [corridor_world(), corridor_world()]
    player, paper = preset_config("player"), preset_config("paper")
    assert practice_enabled(one, player) and not practice_enabled(two, player)
    assert not practice_enabled(one, paper) and not practice_enabled(one, player, resume=object())
    assert practice_epochs(one, None, None, None) == PRACTICE_EPOCHS
    assert practice_epochs(one, "player", 77, None) == 77
    assert practice_epochs(one, "paper", None, None) is None
    assert practice_epochs(two, None, None, None) is None
    assert starting_model("scratch") == (None, "scratch")
    with pytest.raises(StealthsimError, match="no such model"):
        starting_model(str(tmp_path / "missing.npz"))


def test_train_command_practises_one_level_and_reports_every_seed(tmp_path, write_level, cli):
    level = write_level(TINY, "tiny.yaml")
    out = tmp_path / "practice"
    code, _, err = cli(
        "train", str(level), "--out", str(out), "--epochs", "40", "--time-samples", "80", "-j", "1"
    )
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["config"]["replay"] == 2  # practice's lesson replay
    for seed in summary["per_seed"]:
        assert isinstance(seed["converged"], bool)
        # the shipped first-time model is the default start; the better of the two is kept
        assert seed["practice"]["start_model"] == "shipped"
        assert seed["kept"] in ("practised", "first-time")
        assert seed["practice"]["curriculum"]["bands"] == 8
    assert "seed 0: " in err and "seed 1: " in err
    # the paper preset is not practice: no curriculum, its own settings
    paper = tmp_path / "paper"
    code, _, err = cli(
        "train", str(level), "--out", str(paper), "--preset", "paper", "--epochs", "5",
        "--seeds", "1",
    )  # fmt: skip
    assert code == 0, err
    summary = json.loads((paper / "summary.json").read_text())
    assert "practice" not in summary and summary["config"]["replay"] == 0
    code, _, err = cli("train", str(level), "--out", str(paper), "--start", "nope.npz")
    assert code == 2 and "no such model" in err and "Traceback" not in err


def test_practice_config_keeps_the_starting_networks_and_cools_a_trained_model():
    from stealthsim.agent.practice import FINETUNE_TEMP, practice_config

    run = preset_config("player", epochs=123, seed=4, time_samples=77)
    start = _biased(preset_config("player", hidden=9, epochs=3000, seed=0), Action.FORWARD)
    cfg = practice_config(run, start)
    assert (cfg.hidden, cfg.epochs, cfg.seed, cfg.time_samples) == (9, 123, 4, 77)
    assert cfg.replay == 2 and cfg.temp_start == FINETUNE_TEMP
    fresh = practice_config(run, None)
    assert fresh.temp_start == run.temp_start and fresh.hidden == run.hidden
    assert practice_config(run, start, practice=False).replay == run.replay


def test_practice_stops_once_every_safe_phase_succeeds_and_keeps_the_best_weights():
    from stealthsim.agent.practice import CHECK_EVERY, GreedyWatch, practise

    world = grid_world(["S...G"], horizon=20)
    cfg = preset_config("player", epochs=200, time_samples=20, seed=1)
    walker = _biased(cfg, Action.FORWARD)
    model, info = practise(world, cfg, [(walker, "walker")])
    # the walker gets through at a check long before the 200 epochs: stopped, no restart
    done = model.info["epochs_done"]
    assert done < 200 and done % CHECK_EVERY == 0 and len(info["attempts"]) == 1
    assert info["attempts"][0]["check"] == {
        "check_runs": CHECK_RUNS,
        "check_every": CHECK_EVERY,
        "best_check_rate": 1.0,
        "best_epoch": done,
        "stopped_early_at": done,
    }
    # a later, worse model does not replace the best one seen
    watch = GreedyWatch(world, (True,) * 4, runs=4, every=1)
    assert watch(1, lambda: _biased(cfg, Action.FORWARD)) is True
    idler = _biased(cfg, Action.STAY)
    watch.settle(idler, 2)
    assert watch.checks == [(1, 1.0), (2, 0.0)] and watch.best_epoch == 1
    assert np.array_equal(idler.b_out, walker.b_out)


def test_practice_with_no_exact_safe_phase_stops_at_the_first_check_without_a_restart():
    from stealthsim.agent.practice import CHECK_EVERY, practise

    fov = np.zeros((20, 1, 5), bool)
    fov[:, 0, 2] = True  # the one way to the goal is seen at every step: no phase is safe
    world = grid_world(["S...G"], horizon=20, fov=fov)
    cfg = preset_config("player", epochs=200, time_samples=20, seed=1)
    model, info = practise(world, cfg, [(_biased(cfg, Action.FORWARD), "walker"), (None, "x")])
    assert info["safe_check_phases"] == 0
    assert len(info["attempts"]) == 1  # no restart: there is nothing to converge to
    assert model.info["epochs_done"] == CHECK_EVERY
    assert info["attempts"][0]["check"]["stopped_early_at"] == CHECK_EVERY


CAUGHT = """
version: 1
name: caught
size: [9, 3]
horizon: 40
start: {at: [0.5, 1.5], heading: east}
goal: {at: [8.5, 1.5], radius: 0.5}
cameras:
  - at: [4.5, 1.5]
    range: 6
    fov: 359
    heading: 0
"""


def test_train_on_a_level_with_no_exact_safe_phase_says_convergence_does_not_apply(
    tmp_path, write_level, cli
):
    from stealthsim.agent.practice import CHECK_EVERY

    level = write_level(CAUGHT, "caught.yaml")
    out = tmp_path / "caught"
    args = ["train", str(level), "--out", str(out), "--epochs", "200", "--time-samples", "6"]
    code, _, err = cli(*args, "--start", "scratch", "--seeds", "1")
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    p = summary["practice"]
    assert summary["converged"] is None and p["converged"] is None
    assert p["restarts"] == 0 and p["attempts"][0]["epochs_done"] == CHECK_EVERY
    assert summary["epochs"] == 200 and summary["epochs_run"] == [CHECK_EVERY]  # what ran
    assert "did NOT converge" not in err
    assert "convergence not applicable" in " ".join(err.split())


def test_plain_training_where_the_exact_search_never_gets_through_does_not_claim_a_failure(
    tmp_path, write_level, cli
):
    """Not practice (the paper preset): no exact-safe phase also means not applicable."""
    level = write_level(CAUGHT, "caught.yaml")
    out = tmp_path / "caught"
    args = ["train", str(level), "--out", str(out), "--epochs", "5", "--time-samples", "6"]
    code, _, err = cli(*args, "--preset", "paper", "--seeds", "1")
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert "practice" not in summary and summary["converged"] is None
    assert "did NOT converge" not in err
    assert "convergence not applicable" in " ".join(err.split())


def test_a_seed_that_does_not_converge_is_restarted_reproducibly():
    from stealthsim.agent.practice import ATTEMPTS, practise

    world = corridor_world()
    cfg = preset_config("player", epochs=3, time_samples=8, seed=2)

    def run():
        return practise(world, cfg, [(_biased(cfg, Action.STAY), "idler"), (None, "scratch")])

    model, info = run()
    tried = info["attempts"]
    assert len(tried) == ATTEMPTS >= 2  # 3 epochs of an idler get nowhere: restarted
    assert [t["start_model"] for t in tried] == ["idler", "scratch"]
    assert all(t["check"]["best_check_rate"] < 1.0 for t in tried)
    again, info2 = run()
    assert info2 == info and np.array_equal(model.w_in, again.w_in)  # the same seed, the same model
    assert model.arrays()["w_in"].tobytes() == again.arrays()["w_in"].tobytes()


def test_train_command_restarts_a_seed_that_did_not_converge_and_says_so(
    tmp_path, write_level, cli
):
    level = write_level(TINY, "tiny.yaml")
    out = tmp_path / "restarted"
    args = ["train", str(level), "--out", str(out), "--epochs", "2", "--time-samples", "6"]
    code, _, err = cli(*args, "--start", "scratch", "--seeds", "1")
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    p = summary["practice"]
    assert p["restarts"] == 1 and len(p["attempts"]) == 2 and summary["converged"] is False
    assert "did NOT converge" in err and "restarted 1x" in err
    # never worse than the first-time model: what is kept is the better of the two
    code, _, err = cli(*args, "--seeds", "1", "--out", str(tmp_path / "shipped"))
    assert code == 0, err
    s = json.loads((tmp_path / "shipped" / "summary.json").read_text())
    rate = s["greedy"][0]["success"]["safe_success_rate"]
    p = s["practice"]
    assert rate == max(p["practised_rate"], p["first_time_rate"])
    better = "first-time" if p["first_time_rate"] > p["practised_rate"] else "practised"
    assert s["kept"] == better


def test_the_demonstration_walks_the_exact_path_to_the_goal_and_teaches_it():
    from stealthsim.agent.dynamics import step_world
    from stealthsim.agent.epoch import PackedWorlds
    from stealthsim.agent.practice import Demonstration
    from stealthsim.agent.replay import simulate
    from stealthsim.constants import GOAL, OK

    world = corridor_world()
    cfg = preset_config("player", epochs=1, seed=0)
    cur = ReverseCurriculum.for_world(world)
    demo = Demonstration(world, cur.path, cfg, PackedWorlds.from_worlds([world], cfg))
    states, counts, actions, rewards, terminal = demo.lesson(0)
    assert len(actions) == len(cur.path) and terminal[-1] and not terminal[:-1].any()
    t, x, y, h = (int(v) for v in cur.path[0])
    for k, a in enumerate(actions):  # the lesson's actions walk the exact path, unseen
        r = step_world(world, t, x, y, h, int(a))
        assert r.outcome == (GOAL if k + 1 == len(actions) else OK)
        t, x, y, h = r.t, r.x, r.y, r.heading
    assert (counts > 0).sum() == len(actions)  # every state but the goal has its inputs
    # a model that stands still, taught by the demonstration alone, walks to the goal (it
    # shows only what works, so it is a lesson beside the episodes, not instead of them)
    open_world = grid_world(["S......G"], horizon=30)
    path = ReverseCurriculum.for_world(open_world).path
    demo = Demonstration(open_world, path, cfg, PackedWorlds.from_worlds([open_world], cfg))
    model = _biased(cfg, Action.STAY)
    assert not simulate(model, open_world, runs=1)[0].success
    weights = model.packed()
    for _ in range(50):
        demo.replay(0, weights, 0.05, 1)
    model.unpack(*weights[:4])
    assert simulate(model, open_world, runs=1)[0].success


def test_a_band_is_passed_once_the_greedy_replay_from_it_gets_through():
    from stealthsim.agent.epoch import PackedWorlds

    world = grid_world(["S......G"], horizon=30)
    cfg = preset_config("player", epochs=10)
    packed = PackedWorlds.from_worlds([world], cfg)
    walker, idler = _biased(cfg, Action.FORWARD), _biased(cfg, Action.STAY)
    rng = np.random.default_rng(0)

    def epoch(cur, model, e):
        cur.start(e, 100, rng)
        cur.teach(packed, cfg, model.packed(), 0.0)
        cur.record(e, 0.0)  # the exploring episode failed every time

    cur = ReverseCurriculum.for_world(world, bands=3, demo_passes=0)
    epoch(cur, idler, 0)
    assert (cur.band, cur.passed) == (0, 0)  # the idler's greedy replay stays put
    epoch(cur, walker, 1)
    assert (cur.band, cur.passed) == (1, 1)  # the walker's gets through: passed at once
    plain = ReverseCurriculum.for_world(world, bands=3, demo_passes=0, greedy_pass=False)
    epoch(plain, walker, 0)
    assert plain.passed == 0 and plain.summary()["greedy_pass"] is False


def test_practice_checks_at_phases_the_report_does_not_use():
    from stealthsim.agent.practice import REPORT_RUNS, check_phases
    from stealthsim.agent.replay import entry_phases

    for period in (96, 192, 400, 720):
        w = type("W", (), {"period": period})()  # the phases depend on the cycle alone
        checks, report = check_phases(w), entry_phases(w, REPORT_RUNS)
        assert len(checks) == CHECK_RUNS and len(set(checks.tolist())) == CHECK_RUNS
        assert not set(checks.tolist()) & set(report.tolist())  # never the reported phases
        assert checks.min() >= 0 and checks.max() < period
        assert np.all(np.diff(checks) > 0)  # sorted
        # spread over the cycle: every tenth of it holds at least one check
        assert len(set((checks * 10 // period).tolist())) == 10
    # not a grid: a 48-step camera sweep in a 720-step cycle is met at many of its steps (the
    # report's 10 phases meet it at 2, a grid of 20 halfway between them would at 4)
    w = type("W", (), {"period": 720})()
    assert sorted(set((entry_phases(w, REPORT_RUNS) % 48).tolist())) == [0, 24]
    assert len(set((check_phases(w) % 48).tolist())) >= 15
    # a short cycle with few free steps: most of them, some repeated, never a reported one
    for period, distinct in ((24, 12), (37, 25)):
        w = type("W", (), {"period": period})()
        free = set(range(period)) - set(entry_phases(w, REPORT_RUNS).tolist())
        checks = check_phases(w)
        assert len(checks) == CHECK_RUNS and set(checks.tolist()) <= free
        assert len(set(checks.tolist())) >= distinct
    # a cycle the report's phases cover: halfway between them (the only choice left)
    w = type("W", (), {"period": 10})()
    assert len(check_phases(w)) == CHECK_RUNS


def test_after_the_curriculum_the_real_start_is_entered_at_evenly_spread_phases(monkeypatch):
    import importlib

    from stealthsim import seeding
    from stealthsim.agent.practice import GOLDEN

    train_mod = importlib.import_module("stealthsim.agent.train")

    cur = ReverseCurriculum.for_world(corridor_world())
    rng = np.random.default_rng(3)
    period = np.array([200])
    phases = [int(cur.real_phase(period, rng)[0]) for _ in range(40)]
    u = phases[0] / 200
    assert phases[1] == int(200 * ((u + GOLDEN) % 1.0))  # the golden-ratio sequence
    for n in (5, 10, 20, 40):  # spread however many epochs there are: no gap over 2 shares
        p = np.sort(phases[:n])
        gaps = np.diff(np.r_[p, p[0] + 200])
        assert gaps.max() <= 2 * 200 / n + 1
    assert (
        ReverseCurriculum.for_world(corridor_world(), spread=False).real_phase(period, rng) is None
    )

    # the training enters the real start at them once the curriculum is over (share 0)
    seen = []
    real_run = train_mod.run_epoch

    def spy(state):
        seen.append(int(state.phase[0]))
        return real_run(state)

    monkeypatch.setattr(train_mod, "run_epoch", spy)
    world = corridor_world()
    cfg = preset_config("player", epochs=12, time_samples=8, seed=5)
    train([world], cfg, curriculum=ReverseCurriculum.for_world(world, share=0.0))
    u = seeding.rng(cfg.seed, 1).random()  # the curriculum's stream draws the offset
    want = [int(world.period * ((u + k * GOLDEN) % 1.0)) for k in range(12)]
    assert seen == want and set(seen) == set(range(world.period))  # the whole 6-step cycle
