"""`stealthsim diff OLD NEW --out DIR`: the changed cells, the picture and the figure table."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import stealthsim
from stealthsim.diff import changed_cells

BEFORE = """\
version: 1
name: gap
size: [10, 5]
horizon: 40
start: {at: [1.5, 0.5], heading: east}
goal: {at: [8.5, 0.5], radius: 0.5}
walls:
  - rect: [5, 0, 1, 4]
cameras:
  - at: [8.5, 4.5]
    heading: 270
    range: 2.5
    fov: 60
"""
# The wall at x = 5 opens at the bottom (cell (5, 0) removed), a block appears at (2..3, 2), and
# the camera turns south-west.
AFTER = (
    BEFORE.replace("rect: [5, 0, 1, 4]", "rect: [5, 1, 1, 3]\n  - rect: [2, 2, 2, 1]")
    .replace("heading: 270", "heading: 225")
)  # fmt: skip


@pytest.fixture
def versions(tmp_path: Path) -> tuple[Path, Path]:
    (tmp_path / "old").mkdir()
    (tmp_path / "new").mkdir()
    old, new = tmp_path / "old" / "gap.yaml", tmp_path / "new" / "gap.yaml"
    old.write_text(BEFORE)
    new.write_text(AFTER)
    return old, new


def test_changed_cells(versions):
    old, new = (stealthsim.load_level(p) for p in versions)
    cells = changed_cells(old, new)
    xy = {k: sorted(map(tuple, np.argwhere(m)[:, ::-1].tolist())) for k, m in cells.items()}
    assert xy["walls_added"] == [(2, 2), (3, 2)]
    assert xy["walls_removed"] == [(5, 0)]
    assert xy["seen_more"] and xy["seen_less"]  # the camera looks elsewhere
    assert not (cells["seen_more"] & cells["seen_less"]).any()
    assert not any(m.any() for m in changed_cells(old, old).values())


def test_the_picture_says_so_on_the_panel_of_an_unsolvable_version(versions):
    from stealthsim.render import figure_rgb, render_diff

    old, new = (stealthsim.load_level(p) for p in versions)
    cells = changed_cells(old, new)
    plain = figure_rgb(render_diff(old, new, cells, dpi=50))
    lost = figure_rgb(render_diff(old, new, cells, new_solvable=False, dpi=50))
    assert plain.shape == lost.shape
    changed = np.argwhere((plain != lost).any(axis=2))
    half = plain.shape[1] // 2
    assert len(changed) > 100 and changed[:, 1].min() > half  # on the new side only
    red = (lost[..., 0] > 180) & (lost[..., 1] < 80) & (lost[..., 2] < 80)  # the note's colour
    assert red[:, half:].sum() > red[:, :half].sum() + 50
