"""The first-time player on the command line: compare, solve, batch, render and report.

Every command runs it on the level built to surprise it (tests/test_firsttime.py's SURPRISE: a
guard comes down a passage the player cannot see into, just as the player turns into it), so
each output must show its one unfair moment (at the first entry phase; it gets through at the
other nine), and fig9, where it is caught once, by the guard it has long been watching.
"""

from __future__ import annotations

import json
import textwrap

from conftest import FIG9
from test_firsttime import SURPRISE


def _surprise(tmp_path, expect: str = ""):
    path = tmp_path / "surprise.yaml"
    path.write_text(textwrap.dedent(SURPRISE).lstrip("\n") + expect, encoding="utf-8")
    return path


def test_compare_firsttime_reports_fair_phases_and_the_unfair_moment(tmp_path, cli) -> None:
    out = tmp_path / "cmp"
    result = cli("compare", _surprise(tmp_path), "--firsttime", "--no-qcon", "--runs", "2",
                 "--out", out)  # fmt: skip
    assert result.code == 0, result.stderr
    assert "firsttime: fair phases 1/2 (exact search: 2/2 safe); 1 unfair moment" in result.stdout
    assert "caught by guard 0, never seen before" in result.stdout
    doc = json.loads((out / "compare.json").read_text())
    entry = doc["methods"]["firsttime"]
    assert entry["runs"] == 2 and entry["fair"] == [False, True]
    assert entry["entry_safe"] == [True, True]
    assert entry["unfair_moments"][0]["t"] == 9 and entry["unfair_moments"][0]["kind"] == "guard"
    assert (out / "compare-firsttime.png").is_file()
    saved = json.loads((out / "firsttime" / "trajectories.json").read_text())
    assert saved[0]["unfair"] is True and "unfair" not in saved[1]


def test_compare_needs_some_method(tmp_path, cli) -> None:
    result = cli("compare", FIG9, "--no-qcon", "--out", tmp_path / "x")
    assert result.code == 2 and "--firsttime" in result.stderr


def test_solve_firsttime_puts_fair_phases_beside_safe_phases(tmp_path, cli) -> None:
    result = cli("solve", _surprise(tmp_path), FIG9, "--firsttime", "--format", "csv")
    assert result.code == 0, result.stderr
    header, surprise, fig9 = result.stdout.strip().splitlines()
    assert header.endswith(",safe_phases,fair_phases,unfair")
    assert surprise.endswith("10/10,9/10,1") and fig9.endswith("10/10,9/10,0")
    assert "surprise: unfair: step 9" in result.stderr
    result = cli("solve", FIG9, "--firsttime", "--json")
    row = json.loads(result.stdout)[0]
    assert row["firsttime"]["fair_phases"]["fair"] == 9


def test_batch_checks_expect_fair_phases(tmp_path, cli) -> None:
    folder = tmp_path / "levels"
    folder.mkdir()
    _surprise(folder, "expect:\n  solvable: true\n  fair_phases: {min: 0.95}\n")
    result = cli("batch", folder, "--methods", "optimal,firsttime", "--no-cache",
                 "--workers", "1", "--format", "markdown")  # fmt: skip
    assert result.code == 1, result.stderr
    assert "| safe phases | fair phases | unfair moments |" in result.stdout
    assert "| 10/10 | 9/10 | 1 |" in result.stdout
    assert "fair_phases = 0.9, expected >= 0.95" in result.stdout
    result = cli("batch", folder, "--methods", "optimal,firsttime", "--no-cache",
                 "--workers", "1", "--json")  # fmt: skip
    level = json.loads(result.stdout)["levels"][0]
    assert level["fair_phase_share"] == 0.9
    assert len(level["methods"]["firsttime"]["unfair_moments"]) == 1


def test_render_and_report_list_the_unfair_moments(tmp_path, cli) -> None:
    level = _surprise(tmp_path)
    out = tmp_path / "cmp"
    cli("compare", level, "--firsttime", "--no-qcon", "--runs", "1", "--no-plot", "--out", out)
    runs = out / "firsttime" / "trajectories.json"
    result = cli("render", level, "--trajectory", runs, "-o", tmp_path / "map.png")
    assert result.code == 0, result.stderr
    assert "firsttime: fair phases 0/1 (exact search: 1/1 safe); 1 unfair moment" in result.stderr
    assert "firsttime: unfair: step 9 (run 0, 9 after entry) at (10.5, 1.5)" in result.stderr
    result = cli("report", level, "--out", tmp_path / "rep", "--trajectory", runs,
                 "--rrt-runs", "0", "--no-animation")  # fmt: skip
    assert result.code == 0, result.stderr
    page = (tmp_path / "rep" / "index.html").read_text(encoding="utf-8")
    assert "<section class=method-notes>" in page and "never seen before" in page
    facts = json.loads((tmp_path / "rep" / "stats.json").read_text())["means"]["firsttime"]
    assert facts["fair_phases"] == {"fair": 0, "safe": 1, "phases": 1, "rate": 0.0, "of_safe": 0.0}
