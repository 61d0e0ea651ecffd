"""`stealthsim batch --baseline`: what changed between two batches, noise rules, --fail-on."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest

from stealthsim.batch.baseline import (
    FIGURES,
    compare_batches,
    compare_levels,
    fail_on_markdown,
    parse_fail_on,
)
from stealthsim.errors import StealthsimError

# A wall at x = 5 with one gap in the top row: the only route from the start to the goal.
GAP = """\
version: 1
name: gap
size: [10, 5]
horizon: 40
start: {at: [1.5, 0.5], heading: east}
goal: {at: [8.5, 0.5], radius: 0.5}
walls:
  - rect: [5, 0, 1, 4]
"""
CLOSED = GAP + "  - rect: [5, 4, 1, 1]\n"  # the gap walled up
# A static camera over the middle of a corridor: the player has to wait or go round it.
CAMERA = """\
version: 1
name: cam
size: [10, 3]
horizon: 40
start: {{at: [0.5, 1.5], heading: east}}
goal: {{at: [9.5, 1.5], radius: 0.5}}
cameras:
  - at: {at}
    heading: {heading}
    range: 1.5
    fov: 90
"""
FAST = ["--methods", "optimal", "-j", "1", "--no-cache"]


@pytest.fixture
def levels(tmp_path: Path) -> Path:
    root = tmp_path / "levels"
    root.mkdir()
    (root / "gap.yaml").write_text(GAP)
    (root / "cam.yaml").write_text(CAMERA.format(at="[5.5, 2.5]", heading=270))
    return root


def _baseline(cli, levels: Path, tmp_path: Path) -> Path:
    old = tmp_path / "old.json"
    code, _, _ = cli("batch", levels, *FAST, "-o", old)
    assert code == 0
    return old


def _markdown_table(text: str) -> list[list[str]]:
    """The cells of the one markdown table in ``text``, checking its shape on the way."""
    lines = [ln for ln in text.splitlines() if ln.startswith("|")]
    assert len(lines) >= 3, text
    rows = [[c.strip() for c in ln.strip().strip("|").split(" | ")] for ln in lines]
    assert all(ln.endswith(" |") for ln in lines)
    assert all(len(r) == len(rows[0]) for r in rows), rows
    assert all(set(c) == {"-"} for c in rows[1])  # the separator row
    return [rows[0], *rows[2:]]


def test_unchanged_folder_reports_no_change(levels, tmp_path, cli):
    old = _baseline(cli, levels, tmp_path)
    code, out, err = cli(
        "batch", levels, *FAST, "--baseline", old, "--fail-on", "solvable,optimal_steps"
    )
    assert code == 0, err
    assert "2 levels compared: 0 changed (0 beyond noise), 0 added, 0 removed" in out
    assert "no --fail-on change" in err
    code, out, _ = cli("batch", levels, *FAST, "--baseline", old, "--format", "json")
    doc = json.loads(out)
    assert (doc["compared"], doc["changes"], doc["added"], doc["removed"]) == (2, [], [], [])


def test_closing_the_only_route_fails_on_solvable(levels, tmp_path, cli):
    old = _baseline(cli, levels, tmp_path)
    (levels / "gap.yaml").write_text(CLOSED)
    args = ["batch", levels, *FAST, "--baseline", old]
    code, out, err = cli(*args, "--fail-on", "solvable", "--format", "markdown")
    assert code == 1
    assert "gap.yaml: --fail-on solvable: solvable true → false" in err
    table = _markdown_table(out)
    assert table[0] == ["level", "figure", "old", "new", "change", "beyond noise", "fails"]
    by_figure = {row[1]: row for row in table[1:] if row[0] == "gap.yaml"}
    assert by_figure["solvable"][2:5] == ["true", "false", "true → false"]
    assert by_figure["solvable"][6] == "solvable"
    assert by_figure["optimal_steps"][2:4] == ["18", "–"]  # no arrival any more
    assert not any(row[0] == "cam.yaml" for row in table[1:])
    # the same change without --fail-on is reported, and passes
    code, out, _ = cli(*args)
    assert code == 0
    assert "1 changed (1 beyond noise)" in out


def test_a_moved_camera_changes_the_optimal_steps(levels, tmp_path, cli):
    old = _baseline(cli, levels, tmp_path)
    (levels / "cam.yaml").write_text(CAMERA.format(at="[0.5, 0.5]", heading=180))
    code, out, err = cli("batch", levels, *FAST, "--baseline", old, "--format", "json",
        "--fail-on", "optimal_steps>50%")  # fmt: skip
    assert code == 0, err  # 14 -> 9 is 36 %, under the 50 % threshold
    doc = json.loads(out)
    steps = next(c for c in doc["changes"] if c["figure"] == "optimal_steps")
    assert (steps["level"], steps["old"], steps["new"], steps["delta"]) == ("cam.yaml", 14, 9, -5)
    assert steps["beyond_noise"] is True
    assert doc["changed"] == ["cam.yaml"]
    code, _, err = cli("batch", levels, *FAST, "--baseline", old, "--fail-on", "optimal_steps>30%")
    assert code == 1
    assert "cam.yaml: --fail-on optimal_steps>30%: optimal_steps 14 → 9 (-5 (-36%))" in err
    code, _, _ = cli("batch", levels, *FAST, "--baseline", old, "--fail-on", "optimal_steps>5")
    assert code == 0  # 5 steps is not more than 5


def test_added_and_removed_levels_are_reported(levels, tmp_path, cli):
    old = _baseline(cli, levels, tmp_path)
    (levels / "cam.yaml").rename(levels / "cam2.yaml")
    code, out, _ = cli("batch", levels, *FAST, "--baseline", old, "--format", "csv")
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == "level,figure,old,new,change,beyond noise"
    assert "cam2.yaml,(level),–,added,," in lines
    assert "cam.yaml,(level),removed,–,," in lines


def test_fail_on_grammar():
    rules = parse_fail_on(["solvable", "optimal_steps>10%, rrt_success>0.2", "agent_success"])
    assert [str(r) for r in rules] == [
        "solvable", "optimal_steps>10%", "rrt_success>0.2", "agent_success",
    ]  # fmt: skip
    assert (rules[1].threshold, rules[1].percent, rules[2].percent) == (10.0, True, False)
    with pytest.raises(StealthsimError, match="unknown figure 'steps'; known: solvable, "):
        parse_fail_on(["steps>3"])
    with pytest.raises(StealthsimError, match="expected NAME, NAME>X% or NAME>X"):
        parse_fail_on(["optimal_steps<3"])
    with pytest.raises(StealthsimError, match="takes no threshold"):
        parse_fail_on(["solvable>1"])


def _level(**figures):
    """A level summary with the given figures and the methods that measure them."""
    methods = {"optimal": {}, "rrt": {}, "qcon": {}} | figures.pop("methods", {})
    return {"file": "a.yaml", "level": "a", "methods": methods, **figures}


def test_noise_rules_for_shares():
    # RRT: 6/10 against 4/10 overlaps (noise); 10/10 against 1/10 separates
    def rrt(wins, runs=10):
        return _level(rrt_success=wins / runs, methods={"rrt": {"runs": runs, "successes": wins}})

    (change,), _ = compare_levels(rrt(6), rrt(4))
    assert change.beyond_noise is False and "intervals overlap" in change.noise
    assert not parse_fail_on(["rrt_success"])[0].matches(change)
    (change,), _ = compare_levels(rrt(10), rrt(1))
    assert change.beyond_noise is True and "intervals separate" in change.noise
    assert parse_fail_on(["rrt_success>0.5"])[0].matches(change)  # 90 points
    assert not parse_fail_on(["rrt_success>0.95"])[0].matches(change)

    # the agent: its own intervals decide
    def agent(rate, lo, hi):
        return _level(agent_success=rate, agent_interval=[lo, hi])

    (change,), _ = compare_levels(agent(0.7, 0.5, 0.85), agent(0.6, 0.4, 0.75))
    assert change.beyond_noise is False
    (change,), _ = compare_levels(agent(0.9, 0.8, 1.0), agent(0.3, 0.1, 0.5))
    assert change.beyond_noise is True and parse_fail_on(["agent_success"])[0].matches(change)


def test_a_figure_is_compared_only_when_both_batches_measured_it():
    old = _level(agent_success=0.5, agent_interval=[0.3, 0.7])
    new = _level(methods={"qcon": None})
    del new["methods"]["qcon"]
    changes, skipped = compare_levels(old, new)
    assert changes == [] and skipped == ["agent_success"]
    doc = compare_batches({"levels": [old], "methods": ["qcon"]}, {"levels": [new]})
    assert doc.not_compared == {"a.yaml": ["agent_success"]}
    assert doc.notes and "differ in methods" in doc.notes[0]


def test_bad_baseline_and_fail_on_without_baseline_are_user_errors(levels, tmp_path, cli):
    code, _, err = cli("batch", levels, *FAST, "--fail-on", "solvable")
    assert code == 2 and "--fail-on needs --baseline" in err
    bogus = tmp_path / "bogus.json"
    bogus.write_text('{"rows": []}')
    code, _, err = cli("batch", levels, *FAST, "--baseline", bogus)
    assert code == 2 and "not a stealthsim batch JSON" in err
    code, _, err = cli("batch", levels, *FAST, "--format", "html")
    assert code == 2 and "'html' is not one of 'table', 'csv', 'json', 'markdown'" in err
    assert len(err.strip().splitlines()) == 1


def test_the_figures_table_is_in_the_docs():
    doc = (Path(__file__).parents[1] / "docs" / "batch.md").read_text(encoding="utf-8")
    start = "<!-- figures: generated from stealthsim.batch.FIGURES -->\n"
    body = doc.split(start, 1)[1].split("<!-- /figures -->", 1)[0]
    assert body == fail_on_markdown()
    assert len(FIGURES) == len(body.strip().splitlines()) - 2


def test_markdown_escapes_pipes():
    from stealthsim.batch.baseline import markdown_table

    text = markdown_table(["a", "b"], [["x|y", ""]])
    assert text == textwrap.dedent(
        """\
        | a | b |
        | --- | --- |
        | x\\|y |   |
        """
    )
