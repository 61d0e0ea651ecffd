"""``stealthsim bench`` as a console script."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from stealthsim import bench

STEALTHSIM = Path(sys.executable).with_name("stealthsim")


def test_quick_bench_writes_every_row_and_the_headline_ratios(tmp_path):
    out = tmp_path / "bench.json"
    proc = subprocess.run(
        [str(STEALTHSIM), "bench", "--quick", "-o", str(out)],
        capture_output=True,
        text=True,
        timeout=600,  # about a minute idle; several under load
    )
    assert proc.returncode == 0, proc.stderr
    # the table is the result (stdout, full width outside a terminal); progress goes to stderr
    assert "stealthsim bench" in proc.stdout and "…" not in proc.stdout
    assert "leaked" not in proc.stderr  # OMPL's Python subclasses are freed before exit
    report = json.loads(out.read_text())
    assert report["quick"] is True
    assert {"machine", "rows", "ratios"} <= report.keys()
    cases = [row["case"] for row in report["rows"]]
    for expected in (
        "compile 200x200",
        "exact search",
        "QCON single agent,",
        "QCON 256 agents lock-step",
        "QCON single agent vs DQN",
        "QCON 256 agents vs DQN",
        "RRT iterations",
        "RRT first solution",
        "render still",
        "render 300-frame",
    ):
        assert any(case.startswith(expected) for case in cases), (expected, cases)
    for row in report["rows"]:
        assert {"value", "unit", "baseline", "ratio", "target", "note", "verdict"} <= row.keys()
    seeds = next(r for r in report["rows"] if "2 seeds in 2 processes" in r["case"])
    assert seeds["verdict"] == "not comparable at --quick"  # never held against its target
    missed = [r["case"] for r in report["rows"] if r["verdict"] == "missed"]
    assert report["missed"] == missed
    assert all(f"{case}" in proc.stdout for case in missed) and proc.stdout.count("MISSED") == len(
        missed
    )
    for key in bench.HEADLINE_RATIOS:
        assert key in report["ratios"]
        assert report["ratios"][key] is None or report["ratios"][key] > 0
