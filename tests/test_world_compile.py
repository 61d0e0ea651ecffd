"""Level -> World: walls and goal rasterised, enemy layout, start, meta, npz, period, size limit."""

from __future__ import annotations

import hashlib
import json
import time
import tracemalloc

import numpy as np
import pytest
import yaml

import stealthsim
from stealthsim.errors import LevelError, StealthsimError
from stealthsim.level import Level, read_source, validate_source
from stealthsim.world import CAMERA, GUARD, World, check_file, compile_level, load_world
from stealthsim.world.enemies import common_period
from stealthsim.world.geometry import goal_area, rasterize_walls


def make_level(size=(6, 5), **fields) -> Level:
    doc = {
        "version": 1,
        "name": "tiny",
        "size": list(size),
        "horizon": 4,
        "start": {"at": [0.5, 0.5]},
        "goal": {"at": [size[0] - 0.5, size[1] - 0.5]},
    }
    doc.update(fields)
    return Level.model_validate(doc)


def wall_cells(walls: np.ndarray) -> set[tuple[int, int]]:
    return {(int(x), int(y)) for y, x in np.argwhere(walls)}


# -- walls ---------------------------------------------------------------------------------------


def test_rect_covers_the_cells_whose_centres_it_contains():
    walls = rasterize_walls(make_level(walls=[{"rect": [1, 1, 2, 1]}]))
    assert walls.shape == (5, 6) and walls.dtype == bool
    assert wall_cells(walls) == {(1, 1), (2, 1)}


def test_a_centre_on_the_boundary_is_a_wall():
    # the rect's edges run through the centres of cells 0 and 1 in both axes
    walls = rasterize_walls(make_level(walls=[{"rect": [0.5, 0.5, 1, 1]}]))
    assert wall_cells(walls) == {(0, 0), (1, 0), (0, 1), (1, 1)}


def test_a_rect_containing_no_centre_makes_no_wall():
    assert not rasterize_walls(make_level(walls=[{"rect": [0.6, 0.6, 0.8, 0.8]}])).any()


def test_polygon_cells_include_centres_on_the_slanted_edge():
    # triangle x + y <= 4: centre (x + .5, y + .5) inside or on it  <=>  x + y <= 3
    walls = rasterize_walls(make_level(walls=[{"polygon": [[0, 0], [4, 0], [0, 4]]}]))
    assert wall_cells(walls) == {(x, y) for x in range(6) for y in range(5) if x + y <= 3}


def test_shapes_are_clipped_to_the_map_and_overlaps_unite():
    walls = rasterize_walls(
        make_level(walls=[{"rect": [-2, -2, 3, 3]}, {"rect": [4, 3, 9, 9]}, {"rect": [4, 4, 1, 1]}])
    )
    assert wall_cells(walls) == {(0, 0), (4, 3), (5, 3), (4, 4), (5, 4)}


# -- goal ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("at", "radius", "cells"),
    [
        ((2.5, 2.5), 1.0, {(2, 2), (1, 2), (3, 2), (2, 1), (2, 3)}),  # centres at distance 1 count
        ((2.5, 2.5), 1.5, {(x, y) for x in (1, 2, 3) for y in (1, 2, 3)}),
        ((2.5, 2.5), 0.0, {(2, 2)}),
        ((3.0, 2.0), 0.2, {(3, 2)}),  # no centre within 0.2: the goal point's own cell
        ((3.0, 2.0), 0.75, {(2, 1), (3, 1), (2, 2), (3, 2)}),  # the four centres 0.707 away
    ],
)
def test_goal_area(at, radius, cells):
    level = make_level(goal={"at": list(at), "radius": radius})
    area = goal_area(level, np.zeros((5, 6), dtype=bool))
    assert wall_cells(area) == cells


def test_goal_area_leaves_out_wall_cells():
    level = make_level(goal={"at": [2.5, 2.5]}, walls=[{"rect": [3, 0, 1, 5]}])
    area = goal_area(level, rasterize_walls(level))
    assert wall_cells(area) == {(2, 2), (1, 2), (2, 1), (2, 3)}


def test_goal_radius_defaults_to_one(write_level):
    path = write_level(
        """
        version: 1
        name: tiny
        size: [5, 5]
        horizon: 2
        start: {at: [0.5, 0.5]}
        goal: {at: [2.5, 2.5]}
        """
    )
    world = load_world(path)
    assert wall_cells(world.goal) == {(2, 2), (1, 2), (3, 2), (2, 1), (2, 3)}
    np.testing.assert_array_equal(world.goal_xy, [2.5, 2.5])


# -- start, enemies, meta ------------------------------------------------------------------------

LAYOUT = """\
version: 1
name: layout
size: [12, 6]
horizon: 5
start: {at: [0.5, 5.5], heading: west}
goal: {at: [11.5, 5.5]}
guards:                      # guards come first in the file; cameras still come first in arrays
  - path: [[1.5, 0.5], [4.5, 0.5]]
    speed: 0.5
    range: 2
    fov: 60
  - path: [[8.5, 0.5]]
    heading: 180
cameras:
  - at: [10.5, 2.5]
    heading: 90
    range: 1
  - at: [6.5, 2.5]
    sweep: {from: 0, to: 90, period: 4}
"""


@pytest.mark.parametrize(("name", "index"), [("east", 0), ("north", 1), ("west", 2), ("south", 3)])
def test_start_is_the_cell_of_the_point_and_the_heading_index(write_level, name, index):
    path = write_level(LAYOUT.replace("heading: west", f"heading: {name}"))
    world = load_world(path)
    np.testing.assert_array_equal(world.start, [0, 5, index])
    assert np.issubdtype(world.start.dtype, np.integer)


def test_start_cell_of_a_point_off_the_centre(write_level):
    world = load_world(write_level(LAYOUT.replace("[0.5, 5.5]", "[2.2, 4.9]")))
    np.testing.assert_array_equal(world.start, [2, 4, 2])


def test_enemies_are_cameras_first_then_guards_in_file_order(write_level):
    world = load_world(write_level(LAYOUT))
    # horizon 5 is compiled to the enemies' common period, 12 steps (tests/test_time.py)
    assert world.enemies.shape == (12, 4, 3) and world.enemies.dtype == np.float64
    e = world.enemies[:5]
    np.testing.assert_allclose(e[:, 0], [[10.5, 2.5, 90]] * 5)  # cameras[0]
    np.testing.assert_allclose(e[:, 1, 2], [0, 45, 90, 45, 0])  # cameras[1] sweeping
    np.testing.assert_allclose(e[:, 1, :2], [[6.5, 2.5]] * 5)
    np.testing.assert_allclose(e[:, 2, 0], [1.5, 2.0, 2.5, 3.0, 3.5])  # guards[0]
    np.testing.assert_allclose(e[:, 3], [[8.5, 0.5, 180]] * 5)  # guards[1] stationary
    np.testing.assert_array_equal(world.enemy_kind, [CAMERA, CAMERA, GUARD, GUARD])
    np.testing.assert_array_equal(world.enemy_range, [1, 5, 2, 5])  # 5 is the default range
    np.testing.assert_array_equal(world.enemy_fov, [90, 90, 60, 90])  # 90 the default fov


def test_compiled_shapes_and_dtypes(write_level):
    world = load_world(write_level(LAYOUT))
    assert world.walls.shape == world.goal.shape == (6, 12)
    assert world.fov.shape == (12, 6, 12)  # horizon 5 compiled to the common period 12
    assert world.walls.dtype == world.goal.dtype == world.fov.dtype == np.bool_
    assert (world.width, world.height, world.horizon, world.n_enemies) == (12, 6, 12, 4)
    assert world.meta["horizon_requested"] == 5 and world.meta["exact_steps"] is None


def test_meta_names_the_level_versions_and_source_hash(write_level):
    path = write_level(LAYOUT)
    world = load_world(path)
    assert world.meta["name"] == "layout" == world.name
    assert world.meta["format_version"] == 1
    assert world.meta["stealthsim_version"] == stealthsim.__version__
    assert world.meta["source_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    json.dumps(world.meta)  # plain JSON data
    # the hash follows the text, not the parsed data: a comment changes it
    other = load_world(write_level(LAYOUT + "# one more comment\n", name="other.yaml"))
    assert other.meta["source_sha256"] != world.meta["source_sha256"]
    np.testing.assert_array_equal(other.fov, world.fov)


def test_public_api_returns_the_same_world(write_level):
    path = write_level(LAYOUT)
    via_path = stealthsim.load_level(path)
    via_level = stealthsim.compile_level(validate_source(read_source(path)))
    assert isinstance(via_path, World) and isinstance(via_level, World)
    for key in ("walls", "goal", "fov", "start", "enemies"):
        np.testing.assert_array_equal(getattr(via_path, key), getattr(via_level, key))
    assert via_path.level == via_level.level


# -- npz -----------------------------------------------------------------------------------------


def test_save_load_round_trip(write_level, tmp_path):
    world = load_world(write_level(LAYOUT))
    target = tmp_path / "out" / "layout.npz"
    world.save(target)
    back = World.load(target)
    arrays = ("walls", "goal", "fov", "start", "goal_xy", "enemies", "enemy_kind")
    for key in (*arrays, "enemy_range", "enemy_fov"):
        got, want = getattr(back, key), getattr(world, key)
        np.testing.assert_array_equal(got, want, err_msg=key)
        assert got.dtype.kind == want.dtype.kind, key
    assert back.meta == world.meta
    assert back.level is None
    with np.load(target, allow_pickle=False) as data:  # plain arrays, no pickles
        assert json.loads(str(data["meta"]))["name"] == "layout"


def test_load_refuses_missing_and_foreign_files(tmp_path):
    with pytest.raises(StealthsimError, match="no such file"):
        World.load(tmp_path / "nope.npz")
    (tmp_path / "junk.npz").write_text("not a zip")
    with pytest.raises(StealthsimError, match="not a stealthsim world"):
        World.load(tmp_path / "junk.npz")
    np.savez(tmp_path / "other.npz", walls=np.zeros((2, 2), bool))
    with pytest.raises(StealthsimError, match="missing"):
        World.load(tmp_path / "other.npz")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"meta": np.array("not json")}, "unreadable metadata"),
        ({"meta": np.array("[1, 2]")}, "unreadable metadata"),
        ({"fov": np.zeros((4, 3), bool)}, "fov has shape"),
        ({"walls": np.zeros((1, 1), bool)}, "walls has shape"),
        ({"enemies": np.zeros(3)}, "enemies has shape"),
        ({"start": np.array([99, 0, 0])}, "start"),
        ({"extra": np.zeros(2)}, None),  # an unknown array is ignored, not a TypeError
    ],
)
def test_load_refuses_damaged_world_files(tmp_path, write_level, change, message):
    world = load_world(write_level(LAYOUT))
    world.save(tmp_path / "good.npz")
    arrays = dict(np.load(tmp_path / "good.npz"))
    np.savez(tmp_path / "bad.npz", **{**arrays, **change})
    if message is None:
        assert World.load(tmp_path / "bad.npz").name == "layout"
        return
    with pytest.raises(StealthsimError, match=message):
        World.load(tmp_path / "bad.npz")


def test_load_refuses_a_truncated_or_text_world_in_one_line(tmp_path, write_level):
    world = load_world(write_level(LAYOUT))
    world.save(tmp_path / "good.npz")
    flipped = bytearray((tmp_path / "good.npz").read_bytes())
    flipped[200:300] = bytes(b ^ 0xFF for b in flipped[200:300])
    (tmp_path / "flipped.npz").write_bytes(bytes(flipped))
    with pytest.raises(StealthsimError, match="damaged"):  # was a zlib.error traceback
        World.load(tmp_path / "flipped.npz")
    (tmp_path / "level.npz").write_text(LAYOUT)
    with pytest.raises(StealthsimError, match=r"not an \.npz archive") as exc:
        World.load(tmp_path / "level.npz")
    assert "pickle" not in str(exc.value)


def test_a_compiled_world_given_as_a_level_is_named(tmp_path, write_level):
    world = load_world(write_level(LAYOUT))
    world.save(tmp_path / "layout.npz")
    with pytest.raises(LevelError, match="a compiled world"):  # was "not UTF-8 text"
        check_file(tmp_path / "layout.npz")


# -- period --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("fields", "period"),
    [
        ({}, 1),
        ({"cameras": [{"at": [1.5, 1.5], "heading": 0}]}, 1),
        ({"cameras": [{"at": [1.5, 1.5], "sweep": {"from": 0, "to": 90, "period": 40}}]}, 40),
        ({"cameras": [{"at": [1.5, 1.5], "sweep": {"from": 0, "to": 90, "period": 2.5}}]}, None),
        ({"guards": [{"path": [[0.5, 0.5], [4.5, 0.5]], "speed": 0.5, "mode": "pingpong"}]}, 16),
        (
            {"guards": [{"path": [[0.5, 0.5], [3.5, 0.5]], "speed": 0.3}]},
            20,
        ),  # 6 / 0.3, float noise
        ({"guards": [{"path": [[0.5, 0.5], [2.5, 0.5], [2.5, 2.5]]}]}, None),  # loop 4 + 2 sqrt 2
        ({"guards": [{"path": [[0.5, 0.5], [2.5, 0.5], [2.5, 2.5]], "mode": "pingpong"}]}, 8),
        ({"guards": [{"path": [[1.5, 1.5]], "heading": 0}]}, 1),
        (
            {
                "cameras": [{"at": [1.5, 1.5], "sweep": {"from": 0, "to": 90, "period": 40}}],
                "guards": [{"path": [[0.5, 0.5], [4.5, 0.5]], "speed": 0.25, "mode": "pingpong"}],
            },
            160,  # lcm(40, 32)
        ),
    ],
)
def test_common_period(fields, period):
    assert common_period(make_level(**fields)) == period


def test_fov_repeats_with_the_common_period(write_level):
    world = load_world(write_level(LAYOUT.replace("horizon: 5", "horizon: 40")))
    assert world.meta["period"] == 12  # lcm(sweep 4, guard 2 * 3 / 0.5 = 12, static 1)
    np.testing.assert_array_equal(world.fov[12:], world.fov[:-12])
    np.testing.assert_array_equal(world.enemies[12:], world.enemies[:-12])
    assert not np.array_equal(world.fov[1], world.fov[0])


# -- size limit ----------------------------------------------------------------------------------

HUGE = """\
version: 1
name: huge
size: [5000, 5000]
horizon: 100000
start: {at: [0.5, 0.5]}
goal: {at: [4999.5, 4999.5]}
"""


def _fails_fast(call) -> LevelError:
    tracemalloc.start()
    began = time.perf_counter()
    try:
        with pytest.raises(LevelError) as info:
            call()
        elapsed = time.perf_counter() - began
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert elapsed < 1.0
    assert peak < 50 * 2**20  # refused from the estimate: nothing of the 2.3 TiB grid allocated
    return info.value


def test_too_large_level_is_refused_from_an_estimate(write_level):
    path = write_level(HUGE)
    for call in (lambda: check_file(path), lambda: load_world(path)):
        err = _fails_fast(call)
        assert len(err.problems) == 1
        assert err.line == 4  # the horizon
        assert "too large" in err.message and "horizon <= 42" in err.message


def test_too_large_level_is_refused_by_compile_level_without_a_source():
    level = validate_source(read_source("huge.yaml", HUGE))
    err = _fails_fast(lambda: compile_level(level))
    assert "too large" in err.message


def test_the_memory_limit_can_be_lowered(write_level, monkeypatch):
    monkeypatch.setenv("STEALTHSIM_MAX_FOV_MB", "1")
    text = HUGE.replace("[5000, 5000]", "[100, 100]").replace("4999.5", "99.5")
    with pytest.raises(LevelError, match=r"horizon <= 104\b"):
        check_file(write_level(text.replace("horizon: 100000", "horizon: 105")))
    assert check_file(write_level(text.replace("horizon: 100000", "horizon: 104"))).horizon == 104


def test_a_level_within_the_limit_compiles(write_level):
    world = load_world(write_level(yaml.safe_dump(yaml.safe_load(LAYOUT))))
    assert world.fov.any()
