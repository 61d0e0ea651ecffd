"""``stealthsim batch --baseline``: the CLI side of comparing two batches."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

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
    code, out, err = cli(
        "batch",
        levels,
        *FAST,
        "--baseline",
        old,
        "--format",
        "json",
        "--fail-on",
        "optimal_steps>50%",
    )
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
