"""``check`` warns about two enemies standing in one cell facing the same way at t = 0.

That is what a copied-and-pasted enemy looks like; two guards leaving one cell in different
directions (a guardroom) is a design, and stays silent.
"""

from __future__ import annotations

from stealthsim.level.loader import read_source, validate_source
from stealthsim.world.checks import design_warnings

BASE = """\
version: 1
name: tiny
size: [12, 8]
horizon: 50
start: {at: [0.5, 0.5], heading: east}
goal: {at: [11.5, 7.5], radius: 1.0}
"""


def _warnings(tmp_path, text: str) -> list[str]:
    path = tmp_path / "level.yaml"
    path.write_text(BASE + text)
    source = read_source(path)
    level = validate_source(source)
    return [f"{p.line}: {p.message}" for p in design_warnings(level, source)]


def test_a_copied_guard_is_named_on_its_first_waypoint(tmp_path):
    text = (
        "guards:\n"
        "  - path: [[5.5, 4.5], [9.5, 4.5]]\n"  # line 8
        "  - path: [[5.2, 4.9], [9.5, 4.9]]\n"  # same cell, east as well
    )
    assert _warnings(tmp_path, text) == [
        "8: warning: guards[0] and guards[1] stand in the same cell [5, 4] facing the same way "
        "at t = 0 (one enemy copied twice?)"
    ]


def test_guards_leaving_one_cell_in_different_directions_are_silent(tmp_path):
    text = "guards:\n  - path: [[5.5, 4.5], [9.5, 4.5]]\n  - path: [[5.5, 4.5], [5.5, 7.5]]\n"
    assert _warnings(tmp_path, text) == []


def test_a_camera_on_a_guards_start_facing_its_way(tmp_path):
    text = (
        "cameras:\n"
        "  - at: [5.5, 4.5]\n"  # line 8
        "    sweep: {from: 0, to: 90, period: 20}\n"
        "guards:\n"
        "  - path: [[5.5, 4.5], [9.5, 4.5]]\n"
    )
    (line,) = _warnings(tmp_path, text)
    assert line.startswith("8: warning: cameras[0] and guards[0] stand in the same cell [5, 4]")
    # the same camera looking north instead is another enemy, not a copy
    assert _warnings(tmp_path, text.replace("from: 0, to: 90", "from: 90, to: 180")) == []
