"""``stealthsim sweep``: files written and user errors."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import test_sweep

level = test_sweep.level  # the fixture, shared with the library tests


def test_sweep_writes_csv_json_and_plots(level, tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = cli(
        "sweep",
        level,
        "--set",
        "guards[0].speed=0.5,1",
        "--set",
        "cameras[0].range=1:3:3",
        "--runs",
        "3",
        "--rrt-iterations",
        "300",
        "-j",
        "1",
        "--out",
        "out",
    )
    assert code == 0, err
    assert "6 points x optimal, rrt" in err
    rows = list(csv.DictReader(open("out/sweep.csv")))
    assert len(rows) == 6
    assert [(r["guards[0].speed"], r["cameras[0].range"]) for r in rows][:3] == [
        ("0.5", "1"), ("0.5", "2"), ("0.5", "3"),
    ]  # fmt: skip
    assert {
        "solvable",
        "optimal_steps",
        "rrt_success",
        "agent_success",
        "rrt_mean_danger_success",
        "rrt_mean_steps_success",
    } <= set(rows[0])
    doc = json.loads(Path("out/sweep.json").read_text())
    assert [p["path"] for p in doc["parameters"]] == ["guards[0].speed", "cameras[0].range"]
    assert len(doc["points"]) == 6
    assert doc["points"][0]["methods"]["rrt"]["runs"] == 3
    for point, row in zip(doc["points"], rows, strict=True):
        assert row["optimal_steps"] == (
            "" if point["optimal_steps"] is None else str(point["optimal_steps"])
        )
    plots = {p.name for p in Path("out/plots").iterdir()}
    assert {
        "success_rate-vs-guards-0-speed.png",
        "success_rate-vs-cameras-0-range.png",
        "success_rate-heatmap.png",
        "mean_steps_success-heatmap.png",
    } <= plots
    assert all(p.stat().st_size > 1000 for p in Path("out/plots").iterdir())


def test_cli_bad_set_is_one_line_exit_2(level, cli):
    code, _, err = cli("sweep", level, "--set", "guards[2].speed=1,2", "--out", "o")
    assert code == 2
    assert len(err.strip().splitlines()) == 1
    assert err.strip().endswith(
        "error: --set guards[2].speed=1,2: no guards[2] (guards has 1 item)"
    )
    code, _, err = cli("sweep", level, "--set", "guards[0].speed=1:2:100000", "--out", "o")
    assert code == 2 and len(err.strip().splitlines()) == 1


def test_sweep_with_qcon_says_each_points_verdict(level, tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = ["sweep", level, "--set", "guards[0].speed=0.5,2", "--methods", "optimal,qcon"]
    argv += ["--runs", "2", "-j", "1", "--no-cache", "--out", "out"]
    code, table, err = cli(*argv)
    assert code == 0, err
    doc = json.loads(Path("out/sweep.json").read_text())
    verdicts = [p["verdicts"]["qcon"] for p in doc["points"]]
    said = " ".join(table.split())
    assert "QCON verdict" in table and all(v["kind"] in table for v in verdicts)
    for point, v in zip(doc["points"], verdicts, strict=True):
        speed = point["params"]["guards[0].speed"]
        assert f"point {point['point']} (guards[0].speed={speed}): qcon: {v['sentence']}" in said
    with open("out/sweep.csv", newline="") as f:
        assert [r["qcon_verdict"] for r in csv.DictReader(f)] == [v["kind"] for v in verdicts]
    code, md, err = cli(*argv, "--format", "markdown")
    assert code == 0, err
    assert md.splitlines()[2].endswith("| QCON verdict |")
    assert f"- point 0 (guards[0].speed=0.5): qcon: {verdicts[0]['sentence']}" in md
