"""Tiled maps in and out: the mapping contract of docs/tiled.md, its errors, untrusted TMX, and
``import(export(L))`` compiling to the same world as ``L`` for every shipped level."""

from __future__ import annotations

import base64
import json
import zlib
from pathlib import Path

import numpy as np
import pytest
from conftest import FIG9

from stealthsim.errors import LevelError
from stealthsim.level import read_source, validate_source
from stealthsim.level.files import find_level_files
from stealthsim.level.tiled import TiledSource, is_tiled_file, level_to_map
from stealthsim.world.compile import compile_level

WORLD_ARRAYS = (
    "walls",
    "goal",
    "fov",
    "start",
    "goal_xy",
    "enemies",
    "enemy_kind",
    "enemy_range",
    "enemy_fov",
)


# -- a hand-made map, in JSON and in TMX -----------------------------------------------------------
# 8 x 6 tiles of 16 x 8 pixels (x and y scale differently, to catch a swapped tile size).
# Pixels -> cells: x = x_px / 16, y = 6 - y_px / 8.
W, H, TW, TH = 8, 6, 16, 8
WALL_ROWS = [  # top row first, as Tiled stores it: row r is y = 5 - r
    [1, 1, 1, 1, 1, 1, 1, 1],
    [1, 0, 0, 0, 0, 0, 0, 0],
    [1, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 0, 0],
]


def jobj(oid: int, name: str, cls: str, x: float, y: float, props=(), **shape) -> dict:
    """A Tiled JSON object; ``props`` are ``(name, type, value)``."""
    o = {
        "id": oid,
        "name": name,
        "type": cls,
        "x": x,
        "y": y,
        "width": shape.pop("width", 0),
        "height": shape.pop("height", 0),
        "rotation": shape.pop("rotation", 0),
        "visible": True,
        **shape,
    }
    if props:
        o["properties"] = [{"name": n, "type": t, "value": v} for n, t, v in props]
    return o


def jlayer(name: str, objects: list, **extra) -> dict:
    return {
        "id": 1,
        "name": name,
        "type": "objectgroup",
        "draworder": "topdown",
        "objects": objects,
        "opacity": 1,
        "visible": True,
        "x": 0,
        "y": 0,
        **extra,
    }


def jtiles(name: str, rows: list[list[int]], **extra) -> dict:
    return {
        "id": 9,
        "name": name,
        "type": "tilelayer",
        "data": [v for r in rows for v in r],
        "width": len(rows[0]),
        "height": len(rows),
        "opacity": 1,
        "visible": True,
        "x": 0,
        "y": 0,
        **extra,
    }


def jmap(layers: list, props=(), **header) -> dict:
    return {
        "compressionlevel": -1,
        "width": W,
        "height": H,
        "tilewidth": TW,
        "tileheight": TH,
        "infinite": False,
        "orientation": "orthogonal",
        "renderorder": "right-down",
        "tiledversion": "1.10.2",
        "type": "map",
        "version": "1.10",
        "nextlayerid": 10,
        "nextobjectid": 99,
        "tilesets": [],
        "properties": [{"name": n, "type": t, "value": v} for n, t, v in props],
        "layers": layers,
        **header,
    }


def start_goal(start=(24, 44), goal=(112, 16, 16, 8)) -> list:
    """A start point at cells (1.5, 0.5) heading north; a goal circle at (7.5, 3.5), r 0.5."""
    gx, gy, gw, gh = goal
    return [
        jobj(20, "start", "start", *start, point=True, props=[("heading", "string", "north")]),
        jobj(21, "exit", "goal", gx, gy, width=gw, height=gh, ellipse=True),
    ]


def full_map() -> dict:
    """Every class and both kinds of walls (see EXPECTED for the cells, computed by hand)."""
    return jmap(
        [
            jtiles("floor", [[7] * W] * H),  # not named walls: ignored
            jtiles("walls", WALL_ROWS),
            jlayer(
                "walls",
                [
                    jobj(1, "block", "", 96, 24, width=16, height=16),  # cells x 6, y 1..2
                    jobj(
                        2,
                        "wedge",
                        "",
                        32,
                        46,
                        polygon=[{"x": 0, "y": 0}, {"x": 32, "y": 0}, {"x": 32, "y": -18}],
                    ),
                ],
            ),
            jlayer(
                "enemies",
                [
                    jobj(
                        3,
                        "fixed",
                        "camera",
                        120,
                        44,
                        point=True,
                        props=[
                            ("heading", "float", 180),
                            ("range", "float", 2),
                            ("fov", "int", 60),
                        ],
                    ),
                    jobj(
                        4,
                        "sweeper",
                        "camera",
                        72,
                        12,
                        point=True,
                        props=[
                            ("sweep_from", "float", 180),
                            ("sweep_to", "float", 270),
                            ("sweep_period", "int", 20),
                            ("range", "float", 1.5),
                        ],
                    ),
                    jobj(
                        5,
                        "round",
                        "guard",
                        24,
                        28,
                        polygon=[{"x": 0, "y": 0}, {"x": 48, "y": 0}, {"x": 48, "y": -8}],
                        props=[("speed", "float", 0.5)],
                    ),
                    jobj(
                        6,
                        "back-forth",
                        "guard",
                        88,
                        44,
                        polyline=[{"x": 0, "y": 0}, {"x": 0, "y": -24}],
                        props=[("range", "float", 1), ("fov", "float", 45)],
                    ),
                    jobj(
                        7,
                        "post",
                        "guard",
                        40,
                        12,
                        point=True,
                        props=[("heading", "float", 0), ("range", "float", 1)],
                    ),
                    jobj(8, "", "", 0, 0, width=40, height=8, text={"text": "a label"}),
                ],
            ),
            jlayer("markers", start_goal()),
        ],
        props=[("name", "string", "hand-made"), ("horizon", "int", 60)],
    )


EXPECTED = {
    "version": 1,
    "name": "hand-made",
    "size": [8, 6],
    "horizon": 60,
    "start": {"at": [1.5, 0.5], "heading": "north"},
    "goal": {"at": [7.5, 3.5], "radius": 0.5},
    "walls": [
        {"rect": [0, 5, 8, 1]},  # the top tile row
        {"rect": [0, 3, 1, 2]},  # the two tiles under its left end, grown into one rectangle
        {"rect": [6, 1, 1, 2]},  # x 96/16, y 6 - (24 + 16)/8, 16/16 wide, 16/8 high
        {"polygon": [[2, 0.25], [4, 0.25], [4, 2.5]]},  # (32, 46) + points, y = 6 - 46/8 ...
    ],
    "cameras": [
        {"at": [7.5, 0.5], "range": 2, "fov": 60, "heading": 180},
        {"at": [4.5, 4.5], "range": 1.5, "sweep": {"from": 180, "to": 270, "period": 20}},
    ],
    "guards": [
        {"path": [[1.5, 2.5], [4.5, 2.5], [4.5, 3.5]], "mode": "loop", "speed": 0.5},
        {"path": [[5.5, 0.5], [5.5, 3.5]], "mode": "pingpong", "range": 1, "fov": 45},
        {"path": [[2.5, 4.5]], "heading": 0, "range": 1},
    ],
}


def to_tmx(m: dict, data_format: str = "csv") -> str:
    """The same map as TMX, written the way Tiled writes it (for the test only)."""
    from xml.etree import ElementTree as ET

    root = ET.Element(
        "map",
        version="1.10",
        tiledversion="1.10.2",
        orientation=m["orientation"],
        renderorder="right-down",
        width=str(m["width"]),
        height=str(m["height"]),
        tilewidth=str(m["tilewidth"]),
        tileheight=str(m["tileheight"]),
        infinite="1" if m["infinite"] else "0",
        nextlayerid="10",
        nextobjectid="99",
    )

    def props(parent, items):
        if items:
            el = ET.SubElement(parent, "properties")
            for p in items:
                attrs = {"name": p["name"], "value": str(p["value"]).lower()}
                if p["type"] != "string":
                    attrs["type"] = p["type"]
                ET.SubElement(el, "property", attrs)

    props(root, m["properties"])
    for lay in m["layers"]:
        if lay["type"] == "tilelayer":
            el = ET.SubElement(
                root,
                "layer",
                id=str(lay["id"]),
                name=lay["name"],
                width=str(lay["width"]),
                height=str(lay["height"]),
            )
            if data_format == "csv":
                data = ET.SubElement(el, "data", encoding="csv")
                data.text = ",".join(str(v) for v in lay["data"])
            else:
                packed = np.asarray(lay["data"], dtype="<u4").tobytes()
                data = ET.SubElement(el, "data", encoding="base64", compression="zlib")
                data.text = base64.b64encode(zlib.compress(packed)).decode()
            continue
        el = ET.SubElement(root, "objectgroup", id=str(lay["id"]), name=lay["name"])
        for key in ("offsetx", "offsety"):
            if key in lay:
                el.set(key, str(lay[key]))
        for o in lay["objects"]:
            attrs = {k: str(o[k]) for k in ("id", "name", "x", "y")}
            if o["type"]:
                attrs["type"] = o["type"]
            if o["width"] or o["height"]:
                attrs.update(width=str(o["width"]), height=str(o["height"]))
            if o["rotation"]:
                attrs["rotation"] = str(o["rotation"])
            if o.get("template"):
                attrs["template"] = o["template"]
            oe = ET.SubElement(el, "object", attrs)
            props(oe, o.get("properties"))
            for shape in ("polygon", "polyline"):
                if shape in o:
                    pts = " ".join(f"{p['x']},{p['y']}" for p in o[shape])
                    ET.SubElement(oe, shape, points=pts)
            if o.get("point"):
                ET.SubElement(oe, "point")
            if o.get("ellipse"):
                ET.SubElement(oe, "ellipse")
            if "text" in o:
                ET.SubElement(oe, "text").text = o["text"]["text"]
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode")


def write_map(tmp_path: Path, m: dict, fmt: str, name: str = "map") -> Path:
    if fmt == "json":
        path = tmp_path / f"{name}.tmj"
        path.write_text(json.dumps(m), encoding="utf-8")
    else:
        path = tmp_path / f"{name}.tmx"
        path.write_text(to_tmx(m, "base64" if fmt == "tmx-zlib" else "csv"), encoding="utf-8")
    return path


FORMATS = ["json", "tmx", "tmx-zlib"]


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_class_and_both_wall_kinds_map_to_hand_computed_values(tmp_path, fmt):
    path = write_map(tmp_path, full_map(), fmt)
    source = read_source(path)
    assert isinstance(source, TiledSource)
    assert source.data == EXPECTED
    level = validate_source(source)
    assert level.guards[0].mode == "loop" and level.guards[1].mode == "pingpong"
    assert source.objects[("guards", 1)] == "object 6 'back-forth' (layer 'enemies')"


@pytest.mark.parametrize("fmt", FORMATS)
def test_y_flip_puts_the_top_tile_row_at_the_top_of_the_level(tmp_path, fmt):
    world = compile_level(*_level_and_source(write_map(tmp_path, full_map(), fmt)))
    walls = world.walls  # [y, x], y up
    assert walls[5].all()  # Tiled's row 0
    assert walls[4, 0] and walls[3, 0] and not walls[2, 0]  # rows 1 and 2, left column
    assert walls[1, 6] and walls[2, 6] and not walls[3, 6] and not walls[0, 6]  # the block
    # the wedge holds the centres (2.5, 0.5), (3.5, 0.5) and (3.5, 1.5), not (2.5, 1.5)
    assert walls[0, 2] and walls[0, 3] and walls[1, 3] and not walls[1, 2] and not walls[2, 3]
    assert world.walls.sum() == 8 + 2 + 2 + 3
    assert tuple(world.start[:2]) == (1, 0)  # the start's cell, bottom row
    assert world.goal[3, 7] and not world.goal[3, 5]


def _level_and_source(path: Path):
    source = read_source(path)
    return validate_source(source), source


def test_tmx_and_json_maps_of_one_level_compile_to_the_same_world(tmp_path):
    a = compile_level(*_level_and_source(write_map(tmp_path, full_map(), "json", "a")))
    b = compile_level(*_level_and_source(write_map(tmp_path, full_map(), "tmx", "b")))
    for key in WORLD_ARRAYS:
        assert np.array_equal(getattr(a, key), getattr(b, key)), key


def test_defaults_are_the_yaml_defaults(tmp_path):
    m = jmap(
        [
            jlayer(
                "things",
                [
                    jobj(1, "s", "start", 8, 44, point=True),
                    jobj(2, "g", "goal", 120, 4, point=True),
                    jobj(3, "c", "camera", 120, 44, point=True, props=[("heading", "int", 90)]),
                    jobj(4, "p", "guard", 8, 4, polyline=[{"x": 0, "y": 0}, {"x": 32, "y": 0}]),
                ],
            )
        ]
    )
    path = write_map(tmp_path, m, "json", "plain-map")
    level = validate_source(read_source(path))
    assert level.name == "plain-map" and level.horizon == 1000  # file stem, YAML default
    assert level.start.heading == "east" and level.goal.radius == 1.0
    assert (level.cameras[0].range_cells, level.cameras[0].fov_deg) == (5.0, 90.0)
    assert (level.guards[0].speed, level.guards[0].range_cells) == (1.0, 5.0)


def test_compressed_tile_data_cannot_inflate_past_the_layer(tmp_path):
    bomb = base64.b64encode(zlib.compress(bytes(4 * 1_000_000))).decode()  # 1 M tiles, 4 KB
    layer = {**jtiles("walls", WALL_ROWS), "data": bomb, "encoding": "base64"}
    layer["compression"] = "zlib"
    path = write_map(tmp_path, jmap([layer, jlayer("m", start_goal())]), "json")
    with pytest.raises(LevelError, match="layer 'walls': tile data holds more tiles"):
        read_source(path)


@pytest.mark.parametrize(
    "tail, message",
    [
        ("member", "tile data has [0-9,]+ bytes after its compressed stream"),  # a gzip bomb
        ("junk", "tile data has 8 bytes after its compressed stream"),
        ("cut", "tile data's compressed stream is cut short"),
    ],
)
def test_compressed_tile_data_is_one_whole_stream(tmp_path, tail, message):
    import gzip

    tiles = np.asarray([v for r in WALL_ROWS for v in r], dtype="<u4").tobytes()
    one = gzip.compress(tiles)
    data = {
        "member": one + gzip.compress(bytes(4 * 1_000_000)),  # inflated whole by the reader
        "junk": one + b"junk1234",
        "cut": one[: len(one) // 2],
    }[tail]
    layer = {**jtiles("walls", WALL_ROWS), "data": base64.b64encode(data).decode()}
    layer.update(encoding="base64", compression="gzip")
    path = write_map(tmp_path, jmap([layer, jlayer("m", start_goal())]), "json")
    with pytest.raises(LevelError, match=f"layer 'walls': {message}"):
        read_source(path)
    layer["data"] = base64.b64encode(one).decode()  # the one stream alone reads
    path = write_map(tmp_path, jmap([layer, jlayer("m", start_goal())]), "json", "whole")
    assert validate_source(read_source(path)).name == "whole"


def test_external_tilesets_are_not_opened(tmp_path):
    m = full_map()
    m["tilesets"] = [{"firstgid": 1, "source": "/nonexistent/tiles.tsx"}]
    assert validate_source(read_source(write_map(tmp_path, m, "json"))).name == "hand-made"


# -- recognising maps, folders of mixed formats ----------------------------------------------------
def test_json_is_a_map_only_with_tiled_keys(tmp_path, capsys):
    level_json = tmp_path / "lvl.json"  # a level written as JSON (YAML's subset) keeps working
    level_json.write_text(
        json.dumps(
            {
                "version": 1,
                "size": [5, 5],
                "start": {"at": [0.5, 0.5]},
                "goal": {"at": [4.5, 4.5]},
            }
        )
    )
    tiled_json = write_map(tmp_path, full_map(), "json").rename(tmp_path / "map.json")
    results = tmp_path / "results.json"
    results.write_text(json.dumps({"levels": [], "layers": "not a map"}))
    assert not is_tiled_file(level_json) and is_tiled_file(tiled_json)
    assert not is_tiled_file(results)
    assert validate_source(read_source(level_json)).name == "lvl"
    assert isinstance(read_source(tiled_json), TiledSource)
    assert find_level_files([tmp_path]) == [tiled_json]  # no results.json, no plain JSON


def test_export_writes_only_the_settings_the_level_gives():
    level = validate_source(read_source(FIG9))
    m = level_to_map(level)
    assert [lay["name"] for lay in m["layers"]] == ["walls", "enemies", "markers"]
    (guard,) = m["layers"][1]["objects"]
    props = {p["name"]: p["value"] for p in guard["properties"]}
    assert props == {"speed": 0.5, "range": 4, "fov": 90}  # pingpong: the polyline says it
    assert "polyline" in guard and guard["type"] == "guard"
    assert {p["name"] for p in m["properties"]} == {"name", "horizon", "expect.solvable"}
