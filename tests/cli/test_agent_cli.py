"""``stealthsim train`` and ``stealthsim simulate`` end to end on a tiny level."""

from __future__ import annotations

import csv
import json

import pytest

TINY = """
version: 1
name: tiny
size: [9, 5]
horizon: 40
start: {at: [0.5, 2.5], heading: east}
goal: {at: [8.5, 2.5], radius: 0.5}
walls:
  - rect: [4, 2, 1, 2]
cameras:
  - at: [6.5, 0.5]
    range: 1.5
    fov: 90
    heading: 90
"""


# A camera sweeps over the start every 8 steps: entering at some phases the player is seen at
# once, so only some entry phases are safe (the exact search says 5 of 10).
BLINK = """
version: 1
name: blink
size: [9, 5]
horizon: 40
start: {at: [0.5, 2.5], heading: east}
goal: {at: [8.5, 2.5], radius: 0.5}
walls:
  - rect: [4, 2, 1, 2]
cameras:
  - at: [2.5, 0.5]
    range: 3
    fov: 40
    sweep: {from: 60, to: 150, period: 8}
"""
FAST = ["--epochs", "20", "--time-samples", "60"]


def test_train_then_simulate(tmp_path, write_level, cli):
    level = write_level(TINY, "tiny.yaml")
    out = tmp_path / "train"
    code, stdout, err = cli(
        "train",
        str(level),
        "--out",
        str(out),
        "--epochs",
        "60",
        "--time-samples",
        "150",
        "--seed",
        "2",
        "--seeds",
        "1",
    )
    assert code == 0, err
    for name in (
        "model.npz",
        "checkpoint.npz",
        "training.csv",
        "summary.json",
        "learning_curve.png",
        "tiny/trajectory.json",
        "tiny/trajectory.png",
    ):
        assert (out / name).is_file(), name
    assert not list(out.glob("seed-*"))  # one seed: the layout of a single training
    rows = list(csv.DictReader((out / "training.csv").open()))
    summary = json.loads((out / "summary.json").read_text())
    # practice stops once every exact-safe phase gets through: the kept attempt's epochs
    kept = summary["practice"]["attempts"][summary["practice"]["attempt"]]
    assert len(rows) == kept["epochs_done"] <= 60 and rows[0]["level"] == "tiny"
    assert {"epoch", "level", "steps", "reward", "collisions", "reached"} <= set(rows[0])
    assert summary["config"]["epochs"] == 60 and summary["config"]["seed"] == 2
    assert summary["config"]["preset"] == summary["preset"] == "player"
    assert summary["greedy"][0]["level"] == "tiny"
    # what training reached (failures forgiven) and what the greedy replay does are two keys
    assert "training_success_rate" not in summary
    assert 0 <= summary["training_reached_rate"] <= 1
    greedy = summary["greedy"][0]
    assert greedy["runs"] == 10 and len(greedy["outcomes"]) == 10
    assert summary["greedy_success_rate"] == greedy["greedy_success_rate"]
    assert greedy["success"]["single_seed"] and greedy["success"]["interval_method"] == "Wilson"
    traj = json.loads((out / "tiny/trajectory.json").read_text())
    assert traj["method"] == "qcon" and traj["points"][0] == [0, 0.5, 2.5]
    assert greedy["phase0_reason"] == traj["reason"]
    ran = summary["epochs_run"][-1]  # the bar ends at the epochs that ran, not the budget of 60
    assert kept["epochs_done"] in summary["epochs_run"] and summary["epochs"] == 60
    assert f"epoch {ran}/{ran}" in err and "reached (failures forgiven)" in err
    # the greedy replay is the result (stdout); the training's progress and notes are stderr
    assert "greedy replay after training" in stdout and "tiny" in stdout
    assert "(single seed)" in stdout and "phase 0" in stdout
    assert "training (failures forgiven)" in err and "(single seed)" not in err

    sim = tmp_path / "sim"
    argv = ["simulate", str(out / "model.npz"), str(level), "--out", str(sim), "--runs", "4"]
    code, stdout, err = cli(*argv, "--json")
    assert code == 0, err
    summary = json.loads((sim / "tiny/summary.json").read_text())
    assert {"level", "method", "runs", "success_rate", "mean_steps_success"} <= set(summary)
    ok = [r["steps"] for r in json.loads((sim / "tiny/trajectories.json").read_text())
          if r["success"]]  # fmt: skip
    assert summary["mean_steps_success"] == (sum(ok) / len(ok) if ok else None)
    printed = json.loads(stdout)
    assert [p["level"] for p in printed] == ["tiny"]
    assert printed[0]["success_rate"] == summary["success_rate"]
    assert summary["runs"] == 4 and summary["method"] == "qcon"
    assert summary["success"]["single_seed"] and summary["success"]["seeds"] == 1
    runs = json.loads((sim / "tiny/trajectories.json").read_text())
    assert len(runs) == 4 and [r["phase"] for r in runs] == summary["phases"]
    assert {r["seed"] for r in runs} == {2}
    first = json.loads((sim / "tiny/trajectory.json").read_text())
    assert first == runs[0]
    assert first["points"] == traj["points"]  # the same greedy run as after training
    code, table, _ = cli(*argv)  # the same replay as a table, on stdout
    assert code == 0 and "over 4 phases (single seed)" in table and "steps (successes)" in table

    # resuming a finished run with more epochs extends it (one seed without --seeds)
    code, _, err = cli(
        "train",
        str(level),
        "--out",
        str(out),
        "--epochs",
        "70",
        "--resume",
        str(out / "checkpoint.npz"),
    )
    assert code == 0, err
    assert len(list(csv.DictReader((out / "training.csv").open()))) == 70


def test_train_two_seeds_then_simulate_the_folder(tmp_path, write_level, cli):
    from stealthsim import load_level
    from stealthsim.agent import entry_phases
    from stealthsim.planners.search import entry_safety

    level = write_level(BLINK, "blink.yaml")
    out = tmp_path / "train"
    code, stdout, err = cli("train", str(level), "--out", str(out), *FAST, "--seeds", "2")
    assert code == 0, err
    for s in (0, 1):
        for name in (
            "model.npz",
            "checkpoint.npz",
            "training.csv",
            "summary.json",
            "learning_curve.png",
            "blink/trajectory.json",
            "blink/trajectory.png",
        ):
            assert (out / f"seed-{s}" / name).is_file(), (s, name)
        assert json.loads((out / f"seed-{s}/summary.json").read_text())["seed"] == s
    assert not (out / "model.npz").exists()
    assert (out / "seed-0/model.npz").read_bytes() != (out / "seed-1/model.npz").read_bytes()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["seeds"] == [0, 1] and [p["seed"] for p in summary["per_seed"]] == [0, 1]
    assert summary["models"] == ["seed-0/model.npz", "seed-1/model.npz"]
    reached = [p["training_reached_rate"] for p in summary["per_seed"]]
    assert summary["training_reached_rate"] == pytest.approx(sum(reached) / 2)
    (greedy,) = summary["greedy"]
    success = greedy["success"]
    assert success["seeds"] == 2 and not success["single_seed"]
    assert success["interval_method"] == "bootstrap over seeds"
    rates = [p["greedy_success_rate"] for p in summary["per_seed"]]
    assert success["per_seed"] == pytest.approx(rates, abs=1e-9)  # rounded to 9 digits
    assert summary["greedy_success_rate"] == success["success_rate"]
    world = load_level(level)
    safe = entry_safety(world, entry_phases(world, 10))
    assert 0 < safe.sum() < 10  # the level has safe and unsafe entry phases
    assert success["safe_phases"] == int(safe.sum())
    assert "seed 0" in err and "seed 1" in err and "over 2 seeds x 10 phases" in stdout
    assert "blink" in stdout

    sim = tmp_path / "sim"
    code, stdout, err = cli("simulate", str(out), str(level), "--out", str(sim), "--runs", "6")
    assert code == 0, err
    summary = json.loads((sim / "blink/summary.json").read_text())
    s = summary["success"]
    assert s["seeds"] == 2 and s["runs_per_seed"] == 6 and not s["single_seed"]
    lo, hi = s["interval"]
    assert min(s["per_seed"]) <= lo <= s["success_rate"] <= hi <= max(s["per_seed"])
    assert s["safe_phases"] == int(entry_safety(world, entry_phases(world, 6)).sum())
    assert [m["seed"] for m in summary["models"]] == [0, 1]
    runs = json.loads((sim / "blink/trajectories.json").read_text())
    assert [r["seed"] for r in runs] == [0] * 6 + [1] * 6
    assert [r["phase"] for r in runs[:6]] == summary["phases"] == [r["phase"] for r in runs[6:]]
    per_seed = [sum(r["success"] for r in runs[k * 6 : k * 6 + 6]) / 6 for k in (0, 1)]
    assert s["per_seed"] == pytest.approx(per_seed, abs=1e-9)  # rounded to 9 digits
    assert "over 2 seeds x 6 phases; " in stdout and f"({s['safe_phases']}/6 safe)" in stdout


def test_train_takes_a_folder_and_refuses_agents(tmp_path, cli):
    folder = tmp_path / "levels"
    (folder / "sub").mkdir(parents=True)
    (folder / "sub" / "blink.yaml").write_text(BLINK.lstrip())
    (folder / "tiny.yaml").write_text(TINY.lstrip())
    out = tmp_path / "train"
    code, _, err = cli(
        "train", str(folder), "--out", str(out), *FAST, "--seeds", "1", "--runs", "2"
    )
    assert code == 0, err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["levels"] == ["blink", "tiny"]  # sorted paths: sub/blink.yaml, tiny.yaml
    assert (out / "blink/trajectory.json").is_file() and (out / "tiny/trajectory.json").is_file()
    # lock-step agents are a library option only now
    code, _, err = cli("train", str(folder), "--out", str(out), "--agents", "4")
    assert code == 2 and "--agents" in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize(
    "argv, message",
    [
        (["simulate", "{tmp}/junk.npz", "{level}", "--out", "{tmp}/s"], "not a stealthsim QCON"),
        (["simulate", "{tmp}/missing.npz", "{level}", "--out", "{tmp}/s"], "no such file"),
        (["simulate", "{shipped}", "--out", "{tmp}/s"], "needs at least one LEVEL after"),
        (
            ["simulate", "{shipped}", "{level}", "--model", "{shipped}", "--out", "{tmp}/s"],
            "give one model",
        ),  # fmt: skip
        (["simulate", "--out", "{tmp}/s"], "Missing argument '[MODEL] LEVEL...'"),
        (["simulate", "{tmp}/nothing", "--out", "{tmp}/s"], "no level files"),
        (["train", "{tmp}/missing.yaml", "--out", "{tmp}/t"], "missing.yaml"),
        (["train", "{level}", "--out", "{tmp}/t", "--epochs", "0"], "epochs"),
        (["train", "{level}", "--out", "{tmp}/t", "--resume", "{level}"], "QCON model"),
        (["train", "{level}", "--out", "{tmp}/file", "--epochs", "1"], "file' is a file"),
        (["train", "{level}", "--out", "{tmp}/file/sub", "--epochs", "1"], "file is a file"),
        (["train", "{level}", "--out", "{tmp}/t", "--epochs", "-3"], "'--epochs'"),
        (["simulate", "{tmp}/file.npz", "{level}", "--out", "{tmp}/s"], "not an .npz archive"),
        (["simulate", "{tmp}/sums", "{level}", "--out", "{tmp}/s"], "which is missing"),
        (["train", "{level}", "--out", "{tmp}/t", "--preset", "fast"], "unknown preset 'fast'"),
        (
            ["train", "{level}", "--out", "{tmp}/t", "--seeds", "2", "--resume", "{tmp}/c.npz"],
            "--resume continues one seed",
        ),
    ],
)
def test_bad_input_exits_2_without_traceback(tmp_path, write_level, cli, argv, message):
    import numpy as np

    from stealthsim.agent.shipped import shipped_files

    level = write_level(TINY, "tiny.yaml")
    (tmp_path / "file").write_text("not a folder")
    (tmp_path / "file.npz").write_text("not an archive")
    np.savez(tmp_path / "junk.npz", weights=np.zeros(3))
    (tmp_path / "nothing").mkdir()  # neither levels nor models
    (tmp_path / "sums").mkdir()  # a training folder whose summary lists a model that is gone
    (tmp_path / "sums" / "summary.json").write_text('{"models": ["seed-0/model.npz"]}')
    shipped = shipped_files()[0]
    argv = [a.format(level=level, tmp=tmp_path, shipped=shipped) for a in argv]
    code, out, err = cli(*argv)
    assert code == 2
    assert message in err
    assert "Traceback" not in err + out
    assert len(err.strip().splitlines()) == 1  # one line, a usage error too


def _runs(folder):
    return json.loads((folder / "tiny" / "trajectories.json").read_text())


def test_simulate_without_a_model_replays_the_shipped_model(tmp_path, write_level, cli):
    from stealthsim.agent.shipped import shipped_files

    level = write_level(TINY, "tiny.yaml")
    world = tmp_path / "tiny.npz"
    assert cli("compile", str(level), "-o", str(world))[0] == 0
    code, stdout, err = cli("simulate", level, "--out", tmp_path / "a", "--runs", "3")
    assert code == 0, err
    assert "replaying the shipped first-time model (firsttime-0.npz, firsttime-1.npz)" in err
    assert "greedy replay of the shipped first-time model" in stdout
    summary = json.loads((tmp_path / "a/tiny/summary.json").read_text())
    assert summary["model"] == "shipped" and summary["success"]["seeds"] == 2
    assert summary["shipped"] == ["firsttime-0.npz", "firsttime-1.npz"]
    # the same runs as naming the shipped files one by one, or with --model
    named = []
    for k, path in enumerate(shipped_files()):
        code, _, err = cli("simulate", path, level, "--out", tmp_path / f"f{k}", "--runs", "3")
        assert code == 0 and f"replaying {path} " in err
        named += _runs(tmp_path / f"f{k}")
    assert _runs(tmp_path / "a") == named and len(named) == 6
    assert {r["seed"] for r in named} == {0, 1}
    argv = ["simulate", "--model", shipped_files()[1], level, "--out", tmp_path / "m"]
    assert cli(*argv, "--runs", "3")[0] == 0
    assert _runs(tmp_path / "m") == named[3:]
    # a compiled world first is a level, not a model
    code, _, err = cli("simulate", world, "--out", tmp_path / "w", "--runs", "3")
    assert code == 0 and "the shipped first-time model" in err, err
    assert _runs(tmp_path / "w") == named


def test_simulate_help_says_the_model_is_optional(cli):
    code, out, _ = cli("simulate", "--help")
    text = " ".join(out.replace("│", " ").split())
    assert code == 0 and "[MODEL] LEVEL..." in text and "--model" in text
    assert "without one (nor --model), the shipped first-time model replays" in text


def test_train_and_simulate_take_compiled_worlds(tmp_path, write_level, cli):
    level = write_level(TINY, "tiny.yaml")
    world = tmp_path / "tiny.npz"
    assert cli("compile", str(level), "-o", str(world))[0] == 0
    out = tmp_path / "train"
    argv = ["train", str(world), "--out", str(out), "--epochs", "2", "--time-samples", "20",
            "--seeds", "1"]  # fmt: skip
    code, _, err = cli(*argv)
    assert code == 0, err  # was "tiny.npz:1: not UTF-8 text"
    code, _, err = cli(
        "simulate", str(out / "model.npz"), str(world), "--out", str(out / "s"), "--runs", "2"
    )
    assert code == 0, err
    assert json.loads((out / "s/tiny/summary.json").read_text())["runs"] == 2
    # a resumed run can be extended, never shortened (that wrote a model claiming 1 epoch)
    code, _, err = cli(*argv[:4], "--epochs", "1", "--resume", str(out / "checkpoint.npz"))
    assert code == 2 and "has done 2 epochs; --epochs 1 cannot shorten it" in err


def test_help_states_the_default_number_of_seeds(cli):
    from stealthsim.agent.presets import DEFAULT_SEEDS

    for command in ("train", "compare"):
        code, out, _ = cli(command, "--help")
        assert code == 0 and f"(default {DEFAULT_SEEDS}" in " ".join(out.replace("│", " ").split())
        assert "--agents" not in out


def test_a_training_folder_must_be_one_training_over_seeds(tmp_path, write_level, cli):
    import shutil

    level = write_level(TINY, "tiny.yaml")
    base = ["--epochs", "3", "--runs", "2", "--seeds", "2"]
    assert cli("train", str(level), "--out", str(tmp_path / "a"), *base)[0] == 0
    paper = ["train", str(level), "--out", str(tmp_path / "p"), "--preset", "paper", "--seed", "5"]
    assert cli(*paper, *base)[0] == 0
    # a seed listed in the folder's summary but gone: damaged, not silently fewer seeds
    shutil.copytree(tmp_path / "a", tmp_path / "miss")
    (tmp_path / "miss" / "seed-1" / "model.npz").unlink()
    code, _, err = cli(
        "simulate", str(tmp_path / "miss"), str(level), "--out", str(tmp_path / "s1")
    )
    assert code == 2 and "seed-1/model.npz, which is missing" in err
    # two presets in one folder are two trainings, not two seeds of one
    (tmp_path / "mixed").mkdir()
    shutil.copytree(tmp_path / "a" / "seed-0", tmp_path / "mixed" / "seed-0")
    shutil.copytree(tmp_path / "p" / "seed-6", tmp_path / "mixed" / "seed-6")
    code, _, err = cli(
        "simulate", str(tmp_path / "mixed"), str(level), "--out", str(tmp_path / "s2")
    )
    assert code == 2 and "differ in more than the seed" in err and "preset" in err


def test_resume_refuses_settings_it_would_drop_and_negative_seeds(tmp_path, write_level, cli):
    level = write_level(TINY, "tiny.yaml")
    out = tmp_path / "one"
    assert cli("train", str(level), "--out", str(out), "--epochs", "3", "--seeds", "1")[0] == 0
    resume = [
        "train",
        str(level),
        "--out",
        str(out),
        "--epochs",
        "5",
        "--resume",
        str(out / "checkpoint.npz"),
    ]
    code, _, err = cli(*resume, "--hidden", "8")
    assert code == 2 and "hidden 59, not 8" in err
    code, _, err = cli("train", str(level), "--out", str(tmp_path / "n"), "--seed", "-1")
    assert code == 2 and "--seed" in err and "Traceback" not in err


def test_a_short_training_says_the_epochs_its_reached_share_is_over(tmp_path, write_level, cli):
    # the share is over the last 20 epochs at most: a 3-epoch run's is over its 3, not "20"
    level = write_level(TINY, "tiny.yaml")
    for seeds in ("1", "2"):
        out = tmp_path / f"train-{seeds}"
        args = ("--out", out, "--epochs", 3, "--time-samples", 50, "--runs", 1, "--seeds", seeds)
        code, _, err = cli("train", level, *args)
        assert code == 0, err
        said = " ".join(err.split())
        assert "of the episodes of the last 3 epochs" in said, said
