"""``stealthsim reproduce``: K seeds trained, judged per level on sets they never trained on."""

from __future__ import annotations

import json

import pytest
from conftest import FIG6, FIG9, LEVELS

from stealthsim.agent.presets import preset_config


def test_reproduce_writes_the_table_and_the_figures_behind_it(tmp_path, cli):
    out = tmp_path / "repro"
    code, stdout, _ = cli(
        "reproduce",
        "--out",
        str(out),
        "--seeds",
        "2",
        "--epochs",
        "3",
        "--runs",
        "4",
        "--train",
        str(LEVELS / "train" / "t3-pillar-hall.yaml"),
        "--eval",
        f"paper={FIG9},{FIG6}",
        "--format",
        "markdown",  # on stdout, the table reproduce.md holds
    )
    assert code == 0
    result = json.loads((out / "reproduce.json").read_text())
    levels = result["sets"]["paper"]["levels"]
    assert [lv["level"] for lv in levels] == ["fig9", "fig6"]
    for lv in levels:
        s = lv["success"]
        assert s["seeds"] == 2 and s["runs_per_seed"] == 4 and len(s["per_seed"]) == 2
        assert sum(lv["reasons"].values()) == 8  # 2 seeds x 4 phases
        assert lv["successes"] == lv["reasons"].get("goal", 0)
    table = (out / "reproduce.md").read_text()
    assert "| paper | fig9 |" in table and "mean of 2 levels" in table and table in stdout
    assert (out / "agent" / "seed-0" / "model.npz").is_file()
    # each map's number has its verdict: the agent beside the exact search and the first-time
    # player at the same phases, the seeds' convergence from their training summaries
    from stealthsim.metrics.verdict import KINDS, TRAINED_ELSEWHERE

    summaries = [
        json.loads((out / "agent" / f"seed-{s}" / "summary.json").read_text()) for s in (0, 1)
    ]
    for lv in levels:
        v = lv["verdict"]
        assert v["kind"] in KINDS and (v["phases"], v["seeds"]) == (4, 2)
        assert v["agent"] == lv["successes"]
        assert v["exact"] == lv["success"]["safe_phases"]
        assert [s["converged"] for s in v["per_seed"]] == [s["converged"] for s in summaries]
        assert [s["trained_here"] for s in v["per_seed"]] == [False, False]  # never trained here
        assert TRAINED_ELSEWHERE in v["sentence"]
        assert f"- paper/{lv['level']}: {v['sentence']}" in table
        assert f"| paper | {lv['level']} |" in table
    rows = [line for line in table.splitlines() if line.startswith("| paper | fig")]
    assert [r.split("|")[-2].strip() for r in rows] == [lv["verdict"]["kind"] for lv in levels]
    assert table.splitlines()[2].endswith("| verdict |")


def test_reproduce_refuses_to_judge_on_its_training_levels(tmp_path, cli):
    level = str(LEVELS / "train" / "t3-pillar-hall.yaml")
    code, _, err = cli(
        "reproduce", "--out", str(tmp_path / "r"), "--train", level, "--eval", f"x={level}"
    )
    assert code == 2 and "holds training levels: t3-pillar-hall" in err


def test_reproduce_sets_options_and_the_first_seed(tmp_path, cli):
    out = tmp_path / "repro"
    code, stdout, _ = cli(
        "reproduce",
        "--out",
        str(out),
        "--seeds",
        "1",
        "--seed",
        "3",
        "--epochs",
        "2",
        "--runs",
        "2",
        "--set",
        "patience=16",
        "--train",
        str(LEVELS / "train" / "t3-pillar-hall.yaml"),
        "--eval",
        f"paper={FIG9}",
    )
    assert code == 0
    assert "patience=16" in (out / "reproduce.md").read_text()
    (fig9,) = json.loads((out / "reproduce.json").read_text())["sets"]["paper"]["levels"]
    said = " ".join(stdout.split())  # the table, then each map's verdict in words
    assert f"paper/fig9: {fig9['verdict']['sentence']}" in said and "verdict" in stdout
    from stealthsim.agent.seeds import load_models

    [(_, model)] = load_models(out / "agent")
    assert model.config.seed == 3 and model.config.patience == 16
    # the levels given: the defaults (levels/train, levels/paper, ...) are relative to the cwd
    levels = ["--train", LEVELS / "train" / "t3-pillar-hall.yaml", "--eval", f"paper={FIG9}"]
    code, _, err = cli("reproduce", "--out", tmp_path / "r", *levels, "--set", "nonsense=1")
    assert code != 0 and "nonsense" in err


def test_evaluating_models_without_the_registry_gives_no_verdict(fig9):
    from stealthsim.agent.evaluate import evaluate_models, markdown_table
    from stealthsim.agent.shipped import shipped_model

    result = evaluate_models(shipped_model(), {"paper": [fig9]}, runs=2)
    (level,) = result["paper"]["levels"]
    assert "verdict" not in level  # scripts/evaluate_shipped.py's table, as it was
    table = markdown_table(result, "shipped")
    assert "verdict" not in table and table.splitlines()[-1].endswith("| | | |")


def _evaluate_shipped_script():
    import importlib.util

    path = LEVELS.parent / "scripts" / "evaluate_shipped.py"
    spec = importlib.util.spec_from_file_location("evaluate_shipped", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module, path


def test_evaluate_shipped_totals_a_sets_failures_by_reason_and_leaves_out_successes():
    module, _ = _evaluate_shipped_script()
    block = {
        "levels": [
            {"reasons": {"goal": 15, "timeout": 3, "caught": 2}},
            {"reasons": {"goal": 20}},
            {"reasons": {"caught": 4, "collision": 1}},
        ]
    }
    assert module.failure_totals(block) == {"caught": 6, "collision": 1, "timeout": 3}
    assert module.failure_totals({"levels": [{"reasons": {"goal": 20}}]}) == {}


def test_evaluate_shipped_says_a_set_that_matches_nothing_in_one_line(tmp_path):
    import subprocess
    import sys

    _, path = _evaluate_shipped_script()
    args = [sys.executable, str(path), "--out", str(tmp_path / "e"), "--set", "none=nowhere/*.y"]
    done = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert done.stderr.strip() == "error: --set none: no level matches nowhere/*.y"
    assert not (tmp_path / "e").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--first-seed", "-1"],
            "error: training configuration: seed must be in 0..2**63-1, got -1",
        ),
        (
            ["--first-seed", str(2**63 - 1), "--seeds", "2"],
            f"error: training configuration: seed must be in 0..2**63-1, got {2**63}",
        ),
        (["--seeds", "0"], "error: --seeds must be at least 1, got 0"),
        (["--workers", "0"], "error: --workers must be at least 1, got 0"),
        (["--levels", "-1"], "error: --levels must be at least 0, got -1"),
        (["--epochs", "0"], "error: training configuration: epochs must be >= 1"),
        (["--hand-weight", "-2"], "error: --hand-weight must be at least 0, got -2"),
        (["--gen-seed", "500"], "error: --gen-seed 500 is a validation or held-out set"),
        (
            ["--set", "demo_passes=abc"],
            "error: training configuration: demo_passes must be a whole number, got 'abc'",
        ),
        (
            ["--set", "demo_phases=0"],
            "error: training configuration: demo phases must be in 1..1000",
        ),
        (["--set", "nosuch=1"], "error: unknown training option(s): nosuch"),
        (["--set", "seed=3"], "error: --set seed: give it as --first-seed"),
        (["--set", "epochs=3"], "error: --set epochs: give it as --epochs"),
        (
            ["--set", "preset=paper"],
            "error: --set preset: the shipped model is the player preset's",
        ),
        (["--set", "demo_passes"], "error: --set 'demo_passes': expected FIELD=VALUE"),
    ],
)
def test_train_shipped_says_a_bad_argument_in_one_line_before_any_work(tmp_path, args, message):
    import subprocess
    import sys

    path = LEVELS.parent / "scripts" / "train_shipped.py"
    out = tmp_path / "m"
    done = subprocess.run(
        # small, so that without the checks a bad value costs seconds (later flags win)
        [sys.executable, str(path), "--out", str(out), "--levels", "2", "--epochs", "1", *args],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert (done.returncode, done.stderr.strip()) == (2, message)
    assert done.stdout == ""  # not even the training levels were made
    assert not out.exists()


@pytest.mark.parametrize(
    ("option", "message"),
    [
        ("seed=5", "error: --set seed: give it as --seed"),
        ("epochs=2", "error: --set epochs: give it as --epochs"),
        ("preset=paper", "error: --set preset: give it as --preset"),
        # null is None, which preset_config reads as "not given": it was silently the preset's
        (
            "demo_passes=null",
            "error: training configuration: demo_passes must be a whole number, got None",
        ),
    ],
)
def test_reproduce_refuses_a_set_that_its_own_options_or_the_preset_would_silently_override(
    tmp_path, cli, option, message
):
    out = tmp_path / "repro"
    code, stdout, stderr = cli(
        "reproduce",
        *("--out", out, "--seeds", 1, "--epochs", 1, "--runs", 1),
        *("--train", LEVELS / "train" / "t3-pillar-hall.yaml", "--eval", f"paper={FIG9}"),
        *("--set", option),
    )
    assert (code, stderr.strip(), stdout) == (2, message, "")
    assert not out.exists()


def test_reproduce_set_null_gives_a_field_that_may_be_none_none(tmp_path):
    from stealthsim.api.reproduction import seed_configs

    (config,) = seed_configs("player", 0, 1, 3, {"lr_end": None, "patience": 16})
    assert (config.lr_end, config.patience, config.epochs, config.seed) == (None, 16, 3, 0)
    assert seed_configs("player", 4, 2, None, {}) == [
        preset_config("player", seed=s) for s in (4, 5)
    ]


def test_the_markdown_table_stays_a_table_for_any_set_name_and_a_set_with_no_safe_phase():
    from conftest import grid_world

    from stealthsim.agent.evaluate import evaluate_models, markdown_table
    from stealthsim.agent.shipped import shipped_model

    walled = grid_world(["#########", "#S....#G#", "#########"], horizon=20, name="walled")
    result = evaluate_models(shipped_model(), {"a|b": [walled]}, runs=1)
    (level,) = result["a|b"]["levels"]
    level["verdict"] = {"kind": "impossible", "sentence": "impossible: x | y"}
    assert result["a|b"]["mean_success"] == 0 and result["a|b"]["mean_safe_success"] is None
    lines = markdown_table(result, "t").splitlines()
    rows = [line for line in lines if line.startswith("|")]
    cells = [len(row.replace("\\|", "").split("|")) for row in rows]
    assert cells == [cells[0]] * len(rows)  # every row has the header's cells
    # the mean success is known (0 %) with no safe phase to average over: said, not "-"
    assert rows[-1] == "| **a\\|b** | **mean of 1 level** | **0%** | - | | | | |"
    assert lines[-1] == "- a\\|b/walled: impossible: x \\| y"
