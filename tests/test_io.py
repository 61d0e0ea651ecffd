"""Atomic output and the file readers: every failure a user can cause is one StealthsimError."""

from __future__ import annotations

import json

import numpy as np
import pytest

import stealthsim
from stealthsim.errors import StealthsimError
from stealthsim.io import (
    make_dirs,
    pack_polylines,
    read_json,
    read_npz,
    unpack_polylines,
    write_json,
    write_text,
)
from stealthsim.world import World


def test_writing_onto_a_folder_is_a_user_error_and_leaves_no_temporary(tmp_path):
    (tmp_path / "out.json").mkdir()
    with pytest.raises(StealthsimError, match="out.json: it is a folder"):
        write_json(tmp_path / "out.json", {"a": 1})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]


def test_a_file_in_the_way_of_the_output_folder_is_named(tmp_path):
    (tmp_path / "runs").write_text("a file")
    with pytest.raises(StealthsimError, match="runs is a file, not a folder"):
        write_text(tmp_path / "runs" / "sub" / "x.txt", "hello")
    with pytest.raises(StealthsimError, match="runs is a file, not a folder"):
        make_dirs(tmp_path / "runs")
    assert make_dirs(tmp_path / "a" / "b").is_dir()


def test_read_json_reads_a_file_without_an_end_only_up_to_its_bound(tmp_path, monkeypatch):
    from stealthsim import io

    monkeypatch.setattr(io, "MAX_JSON_BYTES", 64)
    with pytest.raises(StealthsimError, match=r"^/dev/zero: larger than .*not a stealthsim JSON"):
        read_json("/dev/zero")  # else read until the memory runs out
    fits = tmp_path / "fits.json"
    fits.write_text(json.dumps(list(range(15))))  # 64 bytes or fewer
    assert read_json(fits) == list(range(15))
    fits.write_text(json.dumps(list(range(30))))
    with pytest.raises(StealthsimError, match="larger than"):
        read_json(fits)


def test_read_json_refuses_binary_files(tmp_path):
    path = tmp_path / "world.json"
    path.write_bytes(b"PK\x03\x04\xff\xfe binary")
    with pytest.raises(StealthsimError, match="not a JSON file"):
        read_json(path)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"version: 1\n", r"not an \.npz archive\)$"),  # never numpy's "allow_pickle" advice
        (b"\x93NUMPY", "a single array"),
        (b"PK\x03\x04 cut short", "damaged"),
    ],
)
def test_read_npz_refuses_other_files_in_one_line(tmp_path, content, message):
    path = tmp_path / "thing.npz"
    path.write_bytes(content)
    with pytest.raises(StealthsimError, match=message) as exc:
        read_npz(path, "a test file")
    assert str(exc.value).startswith(f"{path}: not a test file") and "\n" not in str(exc.value)
    assert "pickle" not in str(exc.value)
    np.savez(path, a=np.arange(3))
    assert read_npz(path, "a test file")["a"].tolist() == [0, 1, 2]


def test_polylines_pack_and_unpack_with_empty_ones():
    lines = [np.array([[0.0, 1.0], [2.0, 3.0]]), np.zeros((0, 2)), np.array([[5.0, 5.0]])]
    xy, lengths = pack_polylines(lines)
    assert xy.shape == (3, 2) and lengths.tolist() == [2, 0, 1]
    back = unpack_polylines(xy, lengths, "bad")
    assert [b.tolist() for b in back] == [line.tolist() for line in lines]
    assert unpack_polylines(*pack_polylines([]), "bad") == ()
    with pytest.raises(StealthsimError, match="^bad .*3 polyline points, 4 counted"):
        unpack_polylines(xy, np.array([2, 0, 2]), "bad")


DRAWN = """
version: 1
name: drawn
size: [12, 8]
horizon: 12
start: {at: [0.5, 0.5], heading: east}
goal: {at: [10.5, 6.5], radius: 1.5}
walls:
  - rect: [4, 0, 1, 5]
  - polygon: [[7, 4], [10, 4], [8.5, 6]]
cameras:
  - {at: [6.5, 0.5], range: 4, fov: 60, sweep: {from: 30, to: 150, period: 12}}
  - {at: [11.5, 3.5], range: 3, fov: 90, heading: 180}
guards:
  - {path: [[1.5, 6.5], [3.5, 6.5], [3.5, 7.5]], speed: 1, mode: loop, range: 2, fov: 90}
"""


def test_world_file_keeps_what_the_pictures_draw(write_level, tmp_path):
    world = stealthsim.load_level(write_level(DRAWN))
    assert len(world.wall_outlines) == 2 and world.wall_outlines[0].shape == (5, 2)  # closed box
    assert world.enemy_route_mode == ("", "", "loop")
    assert world.enemy_route[2].tolist() == [[1.5, 6.5], [3.5, 6.5], [3.5, 7.5]]
    assert world.enemy_sweep[0].tolist() == [30.0, 150.0] and np.isnan(world.enemy_sweep[1:]).all()
    world.save(tmp_path / "drawn.npz")
    loaded = World.load(tmp_path / "drawn.npz")
    assert loaded.level is None and loaded.goal_radius == 1.5
    for a, b in zip(world.wall_outlines, loaded.wall_outlines, strict=True):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(world.enemy_route, loaded.enemy_route, strict=True):
        np.testing.assert_array_equal(a, b)
    assert loaded.enemy_route_mode == world.enemy_route_mode
    np.testing.assert_array_equal(loaded.enemy_sweep, world.enemy_sweep)


NEW_KEYS = ("wall_outline_xy", "wall_outline_len", "enemy_sweep", "route_xy", "route_len",
            "route_mode", "goal_radius")  # fmt: skip


def test_a_world_file_from_before_the_drawing_arrays_still_loads(write_level, tmp_path):
    world = stealthsim.load_level(write_level(DRAWN))
    world.save(tmp_path / "new.npz")
    arrays = read_npz(tmp_path / "new.npz", "a world")
    assert set(NEW_KEYS) <= set(arrays)
    np.savez_compressed(
        tmp_path / "old.npz", **{k: v for k, v in arrays.items() if k not in NEW_KEYS}
    )
    old = World.load(tmp_path / "old.npz")
    assert old.wall_outlines is None and old.enemy_route is None and old.enemy_sweep is None
    assert old.goal_radius == 0.0
    np.testing.assert_array_equal(old.walls, world.walls)
    np.testing.assert_array_equal(old.fov, world.fov)


def test_a_world_file_with_broken_routes_is_refused(write_level, tmp_path):
    world = stealthsim.load_level(write_level(DRAWN))
    world.save(tmp_path / "new.npz")
    arrays = read_npz(tmp_path / "new.npz", "a world")
    arrays["route_mode"] = arrays["route_mode"][:2]
    np.savez_compressed(tmp_path / "bad.npz", **arrays)
    with pytest.raises(StealthsimError, match="not a stealthsim world file .*3 routes"):
        World.load(tmp_path / "bad.npz")


def test_temporary_files_carry_a_recognisable_prefix_and_the_writers_pid(tmp_path):
    import os

    from stealthsim.io import TEMP_PREFIX, atomic_path, remove_stale_temp_files

    with atomic_path(tmp_path / "a.png") as tmp:
        assert tmp.name.startswith(f"{TEMP_PREFIX}{os.getpid()}-a.png.")
        tmp.write_bytes(b"x")
        # a live writer's temporary file is never removed
        assert remove_stale_temp_files(tmp_path) == []
    keep = tmp_path / ".hidden-config"
    keep.write_text("mine")
    assert remove_stale_temp_files(tmp_path) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == [".hidden-config", "a.png"]


# -- check_output (issue 17) ---------------------------------------------------------------------
def test_check_output_refuses_a_file_in_the_way_and_creates_nothing(tmp_path):
    from stealthsim.io import check_output

    blocker = tmp_path / "notes.txt"
    blocker.write_text("x")
    for path, folder in [(blocker / "out", True), (blocker / "a" / "b.json", False)]:
        with pytest.raises(StealthsimError, match=f"{blocker} is a file, not a folder"):
            check_output(path, folder=folder)
    with pytest.raises(StealthsimError, match="is a file, not a folder"):
        check_output(blocker, folder=True)
    with pytest.raises(StealthsimError, match="it is a folder"):
        check_output(tmp_path, folder=False)
    check_output(tmp_path / "new" / "deeper" / "x.json")  # missing folders are fine
    check_output("/dev/null")  # a device is written in place
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]
