"""``stealthsim diff``: the picture, the table, the JSON and broken versions."""

from __future__ import annotations

import json

import numpy as np
import test_diff
from PIL import Image
from test_diff import (
    AFTER,
)

versions = test_diff.versions  # the fixture, shared with the library tests


def test_diff_writes_its_picture_and_its_table(versions, tmp_path, cli):
    out = tmp_path / "diff-out"
    code, stdout, err = cli(
        "diff",
        *versions,
        "--out",
        out,
        "--methods",
        "optimal",
        "--no-cache",
        "--format",
        "markdown",
    )
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["diff.json", "diff.md", "diff.png"]
    assert stdout == (out / "diff.md").read_text()
    assert "Changed cells: walls added: 2, walls removed: 1, seen more:" in stdout
    table = [ln for ln in stdout.splitlines() if ln.startswith("|")]
    assert table[0] == "| figure | old | new | change | beyond noise |"
    rows = {ln.split(" | ")[0].lstrip("| "): ln for ln in table[2:]}
    assert rows["optimal_steps"] == "| optimal_steps | 19 | 7 | -12 (-63%) | yes |"
    assert rows["solvable"].startswith("| solvable | true | true |")
    assert "rrt_success" not in rows  # not run

    doc = json.loads((out / "diff.json").read_text())
    steps = next(c for c in doc["comparison"]["changes"] if c["figure"] == "optimal_steps")
    assert (steps["old"], steps["new"]) == (19, 7)
    assert sorted(doc["cells"]["walls_added"]) == [[2, 2], [3, 2]]
    assert doc["cells"]["walls_removed"] == [[5, 0]]
    assert doc["sizes"] == {"old": [10, 5], "new": [10, 5]}

    with Image.open(out / "diff.png") as picture:
        width, height = picture.size
        pixels = np.asarray(picture.convert("RGB"))
    assert width > 2 * height  # side by side
    magenta = np.all(np.abs(pixels.astype(int) - [0xE6, 0x00, 0x7E]) < 40, axis=-1)
    left, right = magenta[:, : width // 2], magenta[:, width // 2 :]
    assert left.sum() > 100 and right.sum() > 100  # the added walls are marked on both sides


def test_diff_json_flag_and_a_broken_version(versions, tmp_path, cli):
    old, new = versions
    code, stdout, _ = cli(
        "diff", old, old, "--out", tmp_path / "same", "--methods", "optimal", "--no-cache", "--json"
    )
    assert code == 0
    doc = json.loads(stdout)
    assert doc["comparison"]["changes"] == [] and doc["cells"]["walls_added"] == []
    new.write_text(AFTER.replace("range: 2.5", "range: -1"))
    code, _, err = cli("diff", old, new, "--out", tmp_path / "x", "--methods", "optimal")
    assert code == 2
    assert f"{new}:" in err and "range" in err
    assert not (tmp_path / "x").exists()
