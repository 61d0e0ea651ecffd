"""Hostile input found by fuzzing the level loaders (issue 17): each is one located line and exit
code 2 from ``stealthsim check``, never a traceback or a hang."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

import stealthsim

ROOT = Path(__file__).resolve().parents[1]
YARD = (ROOT / "levels" / "tiled" / "yard.tmx").read_text(encoding="utf-8")
VAULT = json.loads((ROOT / "levels" / "tiled" / "vault.tmj").read_text(encoding="utf-8"))
FIG6 = (ROOT / "levels" / "paper" / "fig6.yaml").read_text(encoding="utf-8")


def _one_line(result, path: Path, *words: str) -> str:
    """The one problem line of a refused file: exit 2, names the file, no traceback."""
    assert result.code == 2, result
    lines = [line for line in (result.stdout + result.stderr).splitlines() if line.strip()]
    assert len(lines) == 1, lines
    assert lines[0].startswith(str(path)) and "Traceback" not in lines[0]
    for word in words:
        assert word in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("where", ["horizon", "size"])
def test_a_number_of_thousands_of_digits_in_the_size_is_one_line(cli, tmp_path, where):
    huge = "9" * 4000  # under the 4,300 digits Python converts, over any float
    old, new = (
        ("horizon: 1000", f"horizon: {huge}")
        if where == "horizon"
        else ("size: [30, 30]", f"size: [{huge}, 30]")
    )
    assert old in FIG6
    path = tmp_path / "level.yaml"
    path.write_text(FIG6.replace(old, new), encoding="utf-8")
    line = _one_line(cli("check", path), path, "level too large to compile", "more than 10^")
    horizon_line = FIG6[: FIG6.index("horizon:")].count("\n") + 1  # where the size limit says it
    assert line.startswith(f"{path}:{horizon_line}: ")


def test_a_tiled_map_of_thousands_of_digits_wide_is_one_line(cli, tmp_path):
    path = tmp_path / "wide.tmj"
    path.write_text(json.dumps({**VAULT, "width": int("9" * 4000)}))
    _one_line(cli("check", path), path, "level too large to compile")


def test_a_tmx_map_in_an_unknown_encoding_is_one_line(cli, tmp_path):
    path = tmp_path / "enc.tmx"
    path.write_text(YARD.replace('encoding="UTF-8"', 'encoding="bogus-enc"', 1))
    _one_line(cli("check", path), path, "invalid XML", "bogus-enc")


@pytest.mark.parametrize("points", ["0,0 144", "0"])
def test_a_tmx_polyline_point_without_a_y_is_one_line(cli, tmp_path, points):
    path = tmp_path / "points.tmx"
    assert 'points="0,0 144,0"' in YARD
    path.write_text(YARD.replace('points="0,0 144,0"', f'points="{points}"', 1))
    _one_line(cli("check", path), path, "layer 'enemies'", "not a valid Tiled layer")


def test_tmx_layer_groups_nested_too_deeply_are_one_line(cli, tmp_path):
    path = tmp_path / "deep.tmx"
    deep = '<group id="90" name="g">' * 3000 + "</group>" * 3000
    path.write_text(YARD.replace("</map>", deep + "</map>"))
    _one_line(cli("check", path), path, "layer groups nested deeper than 40 levels")


def test_json_layer_groups_nested_too_deeply_are_one_line(cli, tmp_path):
    group: dict = {"type": "group", "name": "g", "id": 99, "layers": []}
    inner = group
    for i in range(400):  # within what json.loads reads, beyond Python's recursion limit
        inner["layers"].append({"type": "group", "name": f"g{i}", "id": 100 + i, "layers": []})
        inner = inner["layers"][0]
    path = tmp_path / "deep.tmj"
    path.write_text(json.dumps({**VAULT, "layers": [*VAULT["layers"], group]}))
    _one_line(cli("check", path), path, "layer groups nested deeper than 40 levels")


@pytest.mark.parametrize("cls", [{"a": 1}, ["guard"], 7])
def test_a_json_object_class_that_is_not_a_string_is_one_line(cli, tmp_path, cls):
    m = json.loads(json.dumps(VAULT))
    obj = next(o for lay in m["layers"] for o in lay.get("objects", []) if o["type"] == "guard")
    obj["type"] = cls
    path = tmp_path / "cls.tmj"
    path.write_text(json.dumps(m))
    _one_line(cli("check", path), path, "the class must be a string")


def test_thousands_of_copies_in_one_cell_are_checked_quickly_and_listed_in_short(cli, tmp_path):
    cams = "".join(
        f"  - {{at: [5.5, 1.5], range: 1, fov: 10, heading: {i % 360}}}\n" for i in range(20_000)
    )
    text = FIG6.split("cameras:")[0].replace("horizon: 1000", "horizon: 10") + "cameras:\n" + cams
    path = tmp_path / "copies.yaml"
    path.write_text(text)
    began = time.perf_counter()
    result = cli("check", path)
    assert time.perf_counter() - began < 30  # all pairs of one cell compared: many minutes
    assert result.code == 0, result
    warnings = result.stdout.splitlines()
    assert len(warnings) == 1000 + 1
    assert all(w.startswith(f"{path}:") and "warning:" in w for w in warnings)
    assert "only the first 1,000 pairs are listed" in warnings[-1]
    # the first pairs in file order: camera 0 with the cameras 360, 720, ... of its heading
    assert "cameras[0] and cameras[360] stand in the same cell" in warnings[0]


def test_a_goal_radius_of_1e308_covers_the_map_instead_of_overflowing(cli, tmp_path):
    path = tmp_path / "radius.yaml"
    path.write_text(FIG6.replace("radius: 1.0}", "radius: 1.0e+308}", 1))
    assert cli("check", path).code == 0
    world = stealthsim.load_level(path)
    assert (world.goal == ~world.walls).all()  # every free cell is a goal cell


@pytest.mark.parametrize(("size", "horizon"), [(10_000, 10), (30_000, 1)])
def test_a_huge_map_of_a_short_horizon_is_refused_up_front(cli, tmp_path, size, horizon):
    from stealthsim.level.limits import size_problem
    from stealthsim.level.loader import read_source, validate_source

    text = (
        f"version: 1\nname: vast\nsize: [{size}, {size}]\nhorizon: {horizon}\n"
        "start: {at: [0.5, 0.5]}\ngoal: {at: [1.5, 0.5], radius: 0.5}\n"
    )
    path = tmp_path / "vast.yaml"
    path.write_text(text)
    source = read_source(path)
    problem = size_problem(validate_source(source), source)  # the seen cells fit in 1 GiB
    assert problem is not None and problem.line == 3  # the size line
    began = time.perf_counter()
    line = _one_line(cli("check", path), path, "cells need", "bytes a cell")  # 3 GB, 30 min
    assert time.perf_counter() - began < 5
    assert line.startswith(f"{path}:3: level too large to compile: its {size} x {size} cells")


@pytest.mark.parametrize(
    ("key", "value", "words"),
    [
        ("rotation", "s", "rotation must be a number, got a string ('s')"),
        ("rotation", [1], "rotation must be a number"),
        ("x", None, "x must be a number"),
        ("y", {"a": 1}, "y must be a number, got a class value"),
        ("polygon", [{"x": "a", "y": 0}] * 3, "polygon must be a list of points"),
    ],
)
def test_a_json_object_whose_geometry_is_not_numbers_is_one_line(cli, tmp_path, key, value, words):
    m = json.loads(json.dumps(VAULT))
    obj = next(o for lay in m["layers"] for o in lay.get("objects", []) if o["type"] == "guard")
    obj[key] = value
    path = tmp_path / "geometry.tmj"
    path.write_text(json.dumps(m))
    _one_line(cli("check", path), path, f"object {obj['id']} 'hall-guard'", words)


def test_a_json_layer_of_an_unknown_type_is_one_line(cli, tmp_path):
    path = tmp_path / "kind.tmj"
    weird = {"type": "weird", "name": "odd", "id": 9}
    path.write_text(json.dumps({**VAULT, "layers": [*VAULT["layers"], weird]}))
    _one_line(cli("check", path), path, "layer 'odd'", "not a valid Tiled layer", "weird")


@pytest.mark.parametrize(
    ("wall", "code"),
    [
        ("rect: [1.0e+308, 0, 1.0e+308, 1]", 0),  # its right edge overflows to infinity
        ("rect: [1.7e+308, 0, 1.7e+308, 1.7e+308]", 0),
        ("rect: [-1.0e+308, -1.0e+308, 1.0e+308, 1.0e+308]", 0),  # ends at 0, 0
        ("polygon: [[-1.0e+308, -1.0e+308], [1.0e+308, -1.0e+308], [0, 1.0e+308]]", 2),
    ],
)
def test_walls_of_1e308_units_check_without_numpys_warnings(cli, tmp_path, wall, code):
    import warnings

    path = tmp_path / "vast-wall.yaml"
    path.write_text(FIG6.replace("walls:\n", f"walls:\n  - {wall}\n", 1))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would print two lines without the file
        result = cli("check", path)
    assert result.code == code, result
    if code:
        assert "start [2.5, 2.5] is inside a wall" in result.stdout  # the triangle covers it all


@pytest.mark.parametrize("name", ["zero.yaml", "zero.tmj", "zero.json"])
def test_a_device_without_end_as_a_level_is_read_with_a_bound(cli, tmp_path, name):
    path = tmp_path / name
    path.symlink_to("/dev/zero")  # its size is 0, and reading it never ends
    _one_line(cli("check", path), path, "file too large", "more than 5,000,000 bytes")


def test_a_fifo_named_json_in_a_folder_is_not_opened(cli, tmp_path):
    import errno
    import os
    import threading

    (tmp_path / "fig6.yaml").write_text(FIG6)
    fifo = tmp_path / "map.json"
    os.mkfifo(fifo)

    def unblock() -> None:  # if check waits for a writer, give it one after 8 s (no hang)
        time.sleep(8)
        try:
            fd = os.open(fifo, os.O_WRONLY | os.O_NONBLOCK)
        except OSError as exc:
            assert exc.errno == errno.ENXIO  # no reader: nobody waits
            return
        os.write(fd, b"{}")
        os.close(fd)

    threading.Thread(target=unblock, daemon=True).start()
    began = time.perf_counter()
    result = cli("check", tmp_path)
    assert time.perf_counter() - began < 5
    assert result.code == 0 and "ok" in result.stderr and "fig6.yaml" in result.stderr


def test_a_json_property_whose_name_is_not_a_string_is_one_line(cli, tmp_path):
    m = json.loads(json.dumps(VAULT))
    start = next(o for lay in m["layers"] for o in lay.get("objects", []) if o["type"] == "start")
    start["properties"] = [{"name": 1, "type": "string", "value": "east"}]
    path = tmp_path / "prop.tmj"
    path.write_text(json.dumps(m))
    _one_line(cli("check", path), path, "'start'", "a property name must be a string, got 1")


def test_a_goal_radius_of_1e308_is_drawn(cli, tmp_path):
    path = tmp_path / "radius.yaml"
    path.write_text(FIG6.replace("radius: 1.0}", "radius: 1.0e+308}", 1))
    picture = tmp_path / "level.png"
    result = cli("render", path, "-o", picture)
    assert result.code == 0, result
    assert picture.stat().st_size > 0


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        (
            '<property name="horizon" type="int" value="300"/>',
            '<property name="horizon" type="int" value="1e400"/>',
            "invalid map properties",
        ),
        (
            '<property name="horizon" type="int" value="300"/>',
            '<property name="horizon" type="int" value="inf"/>',
            "invalid map properties",
        ),
        (
            '<property name="fov" type="float" value="60"/>',
            '<property name="fov" type="int" value="inf"/>',
            "not a valid Tiled layer",
        ),
    ],
)
def test_a_tmx_int_property_of_infinity_is_one_line(cli, tmp_path, old, new, words):
    """pytiled-parser rounds the float: an OverflowError, once a traceback."""
    assert old in YARD
    path = tmp_path / "inf.tmx"
    path.write_text(YARD.replace(old, new, 1))
    _one_line(cli("check", path), path, words)


@pytest.mark.parametrize("value", [True, -1, 1e308, "objects", {"a": 1}])
@pytest.mark.parametrize("key", ["objects", "layers"])
def test_a_json_layer_whose_objects_or_layers_are_no_list_is_one_line(cli, tmp_path, key, value):
    m = json.loads(json.dumps(VAULT))
    if key == "objects":
        layer = next(lay for lay in m["layers"] if lay.get("type") == "objectgroup")
    else:
        layer = {"type": "group", "name": "g", "id": 99}
        m["layers"].append(layer)
    layer[key] = value
    path = tmp_path / "nolist.tmj"
    path.write_text(json.dumps(m))
    _one_line(cli("check", path), path, f"{key} must be a list")


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        ("speed: 0.5", "speed: 1.0e+308", ("guards[0].speed", "must be <=")),  # NaN poses
        ("speed: 0.5", "speed: 1000001", ("guards[0].speed", "must be <=")),
    ],
)
def test_a_guard_faster_than_any_map_is_one_line(cli, tmp_path, old, new, words):
    path = tmp_path / "fast.yaml"
    assert old in FIG6
    path.write_text(FIG6.replace(old, new, 1))
    _one_line(cli("check", path), path, *words)
    path.write_text(FIG6.replace(old, "speed: 1000000", 1))  # the limit itself is a level
    assert cli("check", path).code == 0


@pytest.mark.parametrize(
    ("new", "words"),
    [
        ("sweep: {from: -1.0e+308, to: 0, period: 40}", ("cameras[0].sweep.from", "must be >=")),
        ("sweep: {from: 0, to: 1.0e+308, period: 40}", ("cameras[0].sweep.to", "must be <=")),
        ("heading: 1.0e+308", ("cameras[0].heading", "must be <=")),
    ],
)
def test_a_heading_of_1e308_degrees_is_one_line(cli, tmp_path, new, words):
    path = tmp_path / "sweep.yaml"  # a sweep from -1e308 to 1e308 gave a NaN heading
    path.write_text(FIG6.replace("    heading: 0\n", f"    {new}\n", 1))
    _one_line(cli("check", path), path, *words)


def test_export_of_a_level_too_large_for_pixels_is_one_line(cli, tmp_path):
    path = tmp_path / "radius.yaml"
    path.write_text(FIG6.replace("radius: 1.0}", "radius: 1.0e+308}", 1))
    out = tmp_path / "radius.tmj"
    result = cli("export", path, "-o", out)  # was a traceback: JSON has no infinite pixels
    assert result.code == 2 and "Traceback" not in result.stderr
    assert result.stderr.strip() == (
        f"error: {path}: a coordinate or size of the level is too large for a Tiled map's pixels "
        "(more than about 1e306 world units)"
    )
    assert not out.exists()
