"""Property tests: random well-formed tiny levels compile to what the seeing rule says; random
malformations of them give a LevelError, and only that, with every problem on a real line.

The seeing rule is checked against an independent brute force: distance and angle per cell, and
shapely for occlusion (the segment against the union of closed wall-cell squares).
"""

from __future__ import annotations

import math

import numpy as np
import shapely
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, box

from stealthsim.errors import LevelError
from stealthsim.level import read_source, validate_source
from stealthsim.world import check_source, compile_level
from stealthsim.world.checks import time_plan

SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


# -- strategies ----------------------------------------------------------------------------------


@st.composite
def levels(draw) -> dict:
    """A schema-valid level as plain data (not necessarily playable: the start may be seen)."""
    w, h = draw(st.integers(3, 8)), draw(st.integers(3, 8))

    def point():  # quarter-unit grid strictly inside the map
        return [draw(st.integers(1, 4 * w - 1)) / 4, draw(st.integers(1, 4 * h - 1)) / 4]

    def centre():
        return [draw(st.integers(0, w - 1)) + 0.5, draw(st.integers(0, h - 1)) + 0.5]

    doc: dict = {
        "version": 1,
        "name": "prop",
        "size": [w, h],
        "horizon": draw(st.integers(1, 6)),
        "start": {"at": centre(), "heading": draw(st.sampled_from(["east", "north", "west"]))},
        "goal": {"at": centre(), "radius": draw(st.sampled_from([0, 0.5, 1, 1.5]))},
    }
    walls = []
    for _ in range(draw(st.integers(0, 3))):
        x, y = draw(st.integers(-1, w)), draw(st.integers(-1, h))
        walls.append({"rect": [x, y, draw(st.integers(1, 3)), draw(st.integers(1, 2))]})
    if draw(st.booleans()):
        x, y = draw(st.integers(0, w - 2)), draw(st.integers(0, h - 2))
        walls.append({"polygon": [[x, y], [x + 2, y], [x, y + draw(st.integers(1, 2))]]})
    doc["walls"] = walls
    angles = st.integers(-24, 24).map(lambda k: 15 * k)
    fovs = st.integers(1, 24).map(lambda k: 15 * k)
    ranges = st.integers(1, 8).map(lambda k: k / 2)
    cameras = []
    for _ in range(draw(st.integers(0, 2))):
        cam = {"at": point(), "range": draw(ranges), "fov": draw(fovs)}
        if draw(st.booleans()):
            cam["heading"] = draw(angles)
        else:
            period = draw(st.integers(1, 8))
            cam["sweep"] = {"from": draw(angles), "to": draw(angles), "period": period}
        cameras.append(cam)
    doc["cameras"] = cameras
    guards = []
    for _ in range(draw(st.integers(0, 2))):
        path = [centre() for _ in range(draw(st.integers(1, 3)))]
        guard = {
            "path": path,
            "speed": draw(st.sampled_from([0.25, 0.5, 1, 1.5])),
            "mode": draw(st.sampled_from(["loop", "pingpong"])),
            "range": draw(ranges),
            "fov": draw(fovs),
        }
        if len({tuple(p) for p in path}) == 1 or draw(st.booleans()):
            guard["heading"] = draw(angles)
        guards.append(guard)
    doc["guards"] = guards
    if draw(st.booleans()):
        doc["expect"] = {"solvable": draw(st.booleans())}
    return doc


def dump(doc: dict) -> str:
    return "# a generated level\n" + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


# -- the independent reference -------------------------------------------------------------------


def reference_fov(walls: np.ndarray, enemies: np.ndarray, ranges, fovs) -> tuple[np.ndarray, ...]:
    """bool [T, H, W] seen by the rule, and bool [T, H, W] of cells the rule leaves to convention.

    Not compared: views of an enemy standing exactly on the edge of a wall cell (a corner case of
    "the closed segment touches a wall" that the implementation resolves by direction), and rays
    passing a wall within float noise (a guard walking through a corner point computes its
    position with rounding error; the implementation then counts the ray as grazing).
    """
    n_t, h, w = enemies.shape[0], *walls.shape
    ys, xs = np.nonzero(walls)
    union = shapely.union_all([box(x, y, x + 1, y + 1) for x, y in zip(xs, ys, strict=True)])
    seen = np.zeros((n_t, h, w), dtype=bool)
    skip = np.zeros((n_t, h, w), dtype=bool)
    for t in range(n_t):
        for e in range(enemies.shape[1]):
            ex, ey, heading = enemies[t, e]
            own = (int(math.floor(ey)), int(math.floor(ex)))
            touching = union.intersects(Point(ex, ey))
            for cy in range(h):
                for cx in range(w):
                    if walls[cy, cx]:
                        continue
                    if (cy, cx) == own:
                        seen[t, cy, cx] = True
                        continue
                    vx, vy = cx + 0.5 - ex, cy + 0.5 - ey
                    if math.hypot(vx, vy) > ranges[e] + 1e-9:
                        continue
                    off = abs((math.degrees(math.atan2(vy, vx)) - heading + 180) % 360 - 180)
                    if off > fovs[e] / 2 + 1e-6:
                        continue
                    if touching:
                        skip[t, cy, cx] = True
                        continue
                    if not walls.any():
                        seen[t, cy, cx] = True
                        continue
                    gap = union.distance(LineString([(ex, ey), (cx + 0.5, cy + 0.5)]))
                    if 0 < gap < 1e-7:  # grazing a corner up to float noise: either is right
                        skip[t, cy, cx] = True
                    seen[t, cy, cx] |= gap > 0
    return seen, skip


@SETTINGS
@given(levels())
def test_well_formed_levels_compile_to_the_seeing_rule(doc):
    text = dump(doc)
    level = validate_source(read_source("prop.yaml", text))
    world = compile_level(level)
    w, h = doc["size"]
    n = len(doc["cameras"]) + len(doc["guards"])
    # the compiled horizon covers the file's and, when it fits, a whole enemy period
    steps = world.horizon
    assert steps == time_plan(level).steps >= doc["horizon"]
    assert world.fov.shape == (steps, h, w) and world.fov.dtype == np.bool_
    assert world.walls.shape == (h, w) and world.enemies.shape == (steps, n, 3)
    assert not (world.fov & world.walls[None]).any()  # walls are never seen
    k = doc["horizon"]  # the brute-force reference is a Python loop: check the file's steps
    fov, enemies = world.fov[:k], world.enemies[:k]
    for t in range(k):  # each enemy's own free cell is seen
        for e in range(n):
            x, y = (int(v) for v in np.floor(enemies[t, e, :2]))
            assert 0 <= x < w and 0 <= y < h
            assert world.walls[y, x] or fov[t, y, x]
    want, skip = reference_fov(world.walls, enemies, world.enemy_range, world.enemy_fov)
    diff = (fov != want) & ~skip
    assert not diff.any(), np.argwhere(diff)[:5]
    assert not (fov & ~want & ~skip).any()
    # and the whole-level check either passes or names whole-level problems on real lines
    try:
        check_source(read_source("prop.yaml", text))
    except LevelError as exc:
        assert all(1 <= p.line <= len(text.splitlines()) for p in exc.problems)
        assert all(
            any(word in p.message for word in ("seen by an enemy", "inside a wall", "no free cell"))
            for p in exc.problems
        ), str(exc)


# -- malformations -------------------------------------------------------------------------------


def key_line(text: str, loc: tuple) -> int:
    """The line a problem at ``loc`` belongs on: its key's line, or its list item's first line."""
    node = yaml.compose(text)
    line = node.start_mark.line + 1
    for part in loc:
        if isinstance(part, int):
            node = node.value[part]
            line = node.start_mark.line + 1
        else:
            key, node = next((k, v) for k, v in node.value if k.value == part)
            line = key.start_mark.line + 1
    return line


def get(doc, loc):
    for part in loc:
        doc = doc[part]
    return doc


def numeric_leaves(doc, loc=()) -> list[tuple]:
    if isinstance(doc, dict):
        return [x for k, v in doc.items() for x in numeric_leaves(v, loc + (k,))]
    if isinstance(doc, list):
        return [x for i, v in enumerate(doc) for x in numeric_leaves(v, loc + (i,))]
    if isinstance(doc, (int, float)) and not isinstance(doc, bool) and loc[0] != "version":
        return [loc]
    return []


REQUIRED = {(): ["version", "size", "start", "goal"], ("start",): ["at"], ("goal",): ["at"]}


@st.composite
def malformed(draw) -> tuple[str, tuple, str]:
    """A level broken in one way: its text, where the problem is, what the message must say."""
    doc = draw(levels())
    kind = draw(st.sampled_from(["delete", "unknown", "string", "negative"]))
    if kind == "delete":
        parents = dict(REQUIRED)
        for group in ("cameras", "guards"):
            for i in range(len(doc[group])):
                parents[(group, i)] = ["at" if group == "cameras" else "path"]
        parent = draw(st.sampled_from(sorted(parents, key=str)))
        key = draw(st.sampled_from(parents[parent]))
        del get(doc, parent)[key]
        return dump(doc), parent, f"missing required key '{key}'"
    if kind == "unknown":
        mappings = [(), ("start",), ("goal",)]
        mappings += [(g, i) for g in ("cameras", "guards", "walls") for i in range(len(doc[g]))]
        parent = draw(st.sampled_from(mappings))
        get(doc, parent)["zq_unknown"] = 1
        return dump(doc), parent + ("zq_unknown",), "unknown key 'zq_unknown'"
    if kind == "string":
        loc = draw(st.sampled_from(numeric_leaves(doc)))
        get(doc, loc[:-1])[loc[-1]] = "notanumber"
        return dump(doc), loc, "got a string ('notanumber')"
    if not doc["cameras"] and not doc["guards"]:
        doc["cameras"].append({"at": [1.5, 1.5], "heading": 0})
    group = draw(st.sampled_from([g for g in ("cameras", "guards") if doc[g]]))
    i = draw(st.integers(0, len(doc[group]) - 1))
    doc[group][i]["range"] = -draw(st.sampled_from([0.5, 3, 7.25]))
    return dump(doc), (group, i, "range"), "must be > 0"


@SETTINGS
@given(malformed())
def test_malformed_levels_give_one_located_level_error(case):
    text, loc, fragment = case
    try:
        check_source(read_source("bad.yaml", text))
    except LevelError as exc:
        error = exc
    except Exception as exc:  # the property: nothing but LevelError escapes
        raise AssertionError(f"{type(exc).__name__} instead of LevelError: {exc}") from exc
    else:
        raise AssertionError("a malformed level was accepted")
    assert type(error) is LevelError
    n_lines = len(text.splitlines())
    assert all(1 <= p.line <= n_lines for p in error.problems)
    assert all(str(p).startswith(f"bad.yaml:{p.line}: ") for p in error.problems)
    (problem,) = error.problems  # one mistake, one line
    assert fragment in problem.message
    assert problem.line == key_line(text, loc)
