"""The shipped levels say what they test; the shipped schema is current."""

from __future__ import annotations

import json

from conftest import REPO, SHIPPED

from stealthsim.level import level_json_schema


def test_shipped_levels_say_what_they_test():
    assert len(list((REPO / "levels" / "paper").glob("*.yaml"))) == 3
    assert len(list((REPO / "levels" / "train").glob("*.yaml"))) == 6
    for path in SHIPPED:
        head = path.read_text().splitlines()[:8]
        comments = [line for line in head if line.startswith("#") and "$schema" not in line]
        assert len(comments) >= 2, f"{path}: no comment block at the top"


def test_schema_uses_the_yaml_key_names():
    text = json.dumps(level_json_schema())
    for key in ('"range"', '"fov"', '"from"', '"to"', '"heading"'):
        assert key in text
    for field in ("range_cells", "fov_deg", "from_deg", "heading_deg"):
        assert field not in text


def test_shipped_schema_file_is_current():
    shipped = REPO / "stealthsim" / "schema" / "level-v1.json"
    assert json.loads(shipped.read_text()) == level_json_schema()
