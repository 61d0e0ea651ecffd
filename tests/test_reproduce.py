"""``stealthsim reproduce``: K seeds trained, judged per level on sets they never trained on."""

from __future__ import annotations

import json
from pathlib import Path

from stealthsim.cli import main

LEVELS = Path(__file__).resolve().parent.parent / "levels"


def run(argv, capsys):
    try:
        main(argv)
        code = 0
    except SystemExit as exc:
        code = exc.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_reproduce_writes_the_table_and_the_figures_behind_it(tmp_path, capsys):
    out = tmp_path / "repro"
    code, stdout, _ = run(
        [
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
            f"paper={LEVELS / 'paper' / 'fig9.yaml'},{LEVELS / 'paper' / 'fig6.yaml'}",
            "--format",
            "markdown",  # on stdout, the table reproduce.md holds
        ],
        capsys,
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


def test_reproduce_refuses_to_judge_on_its_training_levels(tmp_path, capsys):
    level = str(LEVELS / "train" / "t3-pillar-hall.yaml")
    code, _, err = run(
        ["reproduce", "--out", str(tmp_path / "r"), "--train", level, "--eval", f"x={level}"],
        capsys,
    )
    assert code == 2 and "holds training levels: t3-pillar-hall" in err


def test_reproduce_sets_options_and_the_first_seed(tmp_path, capsys):
    out = tmp_path / "repro"
    code, stdout, _ = run(
        [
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
            f"paper={LEVELS / 'paper' / 'fig9.yaml'}",
        ],
        capsys,
    )
    assert code == 0
    assert "patience=16" in (out / "reproduce.md").read_text()
    from stealthsim.agent.seeds import load_models

    [(_, model)] = load_models(out / "agent")
    assert model.config.seed == 3 and model.config.patience == 16
    code, _, err = run(["reproduce", "--out", str(tmp_path / "r"), "--set", "nonsense=1"], capsys)
    assert code != 0 and "nonsense" in err
