"""Tiled maps in and out: the mapping contract of docs/tiled.md, its errors, untrusted TMX, and
``import(export(L))`` compiling to the same world as ``L`` for every shipped level."""

from __future__ import annotations

import base64
import json
import re
import time
import zlib
from pathlib import Path

import numpy as np
import pytest

from stealthsim.errors import LevelError
from stealthsim.level import read_source, validate_source
from stealthsim.level.files import find_level_files
from stealthsim.level.tiled import TiledSource, is_tiled_file, level_to_map
from stealthsim.world.compile import check_file, compile_level

REPO = Path(__file__).resolve().parents[1]
SHIPPED = sorted(
    p
    for p in (REPO / "levels").rglob("*")
    if p.suffix in (".yaml", ".yml", ".tmj", ".tmx") and p.is_file()
)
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


# -- errors ----------------------------------------------------------------------------------------
def _with(layer_objects: list, **header) -> dict:
    return jmap([jlayer("enemies", layer_objects), jlayer("markers", start_goal())], **header)


def _guard(oid=12, name="guard-east", **props) -> dict:
    return jobj(
        oid,
        name,
        "guard",
        24,
        28,
        polyline=[{"x": 0, "y": 0}, {"x": 32, "y": 0}],
        props=[(k, t, v) for k, (t, v) in props.items()],
    )


ERROR_CASES = {
    "value out of range": (
        _with([_guard(speed=("float", -1))]),
        "object 12 'guard-east' (layer 'enemies'): speed must be > 0",
    ),
    "wrong property type": (
        _with([_guard(speed=("string", "fast"))]),
        "object 12 'guard-east' (layer 'enemies'): property 'speed' must be a number",
    ),
    "bool for a number": (
        _with([_guard(fov=("bool", True))]),
        "property 'fov' must be a number (an int or float property), got a bool (true)",
    ),
    "number for a string": (
        _with([_guard(mode=("int", 3))]),
        "property 'mode' must be a string property, got the number 3",
    ),
    "bad mode": (_with([_guard(mode=("string", "circle"))]), "mode must be one of 'loop'"),
    "unknown property": (
        _with([_guard(sped=("float", 1))]),
        "unknown property 'sped' for a guard; did you mean 'speed'?",
    ),
    "unknown class": (
        _with([jobj(5, "x", "gaurd", 8, 8, point=True)]),
        "object 5 'x' (layer 'enemies'): unknown class 'gaurd'; did you mean 'guard'?",
    ),
    "no class outside walls": (
        _with([jobj(5, "", "", 8, 8, width=8, height=8)]),
        "object 5 (layer 'enemies'): has no class",
    ),
    "rotation": (
        _with([jobj(5, "cam", "camera", 8, 8, point=True, rotation=30)]),
        "object 5 'cam' (layer 'enemies'): rotated by 30 degrees; rotation is not supported",
    ),
    "isometric": (_with([], orientation="isometric"), "map: orientation 'isometric'"),
    "infinite": (_with([], infinite=True), "map: an infinite map is not supported"),
    "camera heading and sweep": (
        _with(
            [
                jobj(
                    5,
                    "cam",
                    "camera",
                    8,
                    8,
                    point=True,
                    props=[("heading", "float", 0), ("sweep_from", "float", 0)],
                )
            ]
        ),
        "a camera needs either 'heading' (static) or all of 'sweep_from'",
    ),
    "camera shape": (
        _with([jobj(5, "cam", "camera", 8, 8, width=8, height=8)]),
        "a camera must be a point, not a rectangle",
    ),
    "guard shape": (
        _with([jobj(5, "g", "guard", 8, 8, width=8, height=8, ellipse=True)]),
        "a guard must be a polyline or a polygon (or a point), not a ellipse",
    ),
    "wall shape": (
        jmap([jlayer("walls", [jobj(5, "w", "", 8, 8, point=True)]), jlayer("m", start_goal())]),
        "object 5 'w' (layer 'walls'): a wall must be a rectangle or a polygon, not a point",
    ),
    "goal ellipse not a circle": (
        jmap([jlayer("m", start_goal(goal=(112, 16, 16, 16)))]),
        "a goal ellipse must be a circle in cells, got 1 x 2",
    ),
    "no start": (
        jmap([jlayer("m", start_goal()[1:])]),
        "map: no start object (a point of class 'start')",
    ),
    "two goals": (
        jmap([jlayer("m", [*start_goal(), jobj(30, "g2", "goal", 8, 8, point=True)])]),
        "map: 2 goal objects",
    ),
    "bad map property": (
        _with([], props=[("horizon", "float", 2.5)]),
        "map: property 'horizon' must be a whole number",
    ),
    "horizon out of range": (
        _with([], props=[("horizon", "int", 0)]),
        "map: horizon must be > 0",
    ),
    "outside the map (a whole-level check)": (
        _with([jobj(5, "far", "camera", 800, 8, point=True, props=[("heading", "int", 0)])]),
        "object 5 'far' (layer 'enemies'): cameras[0] at [50.0, 5.0] is outside the 8 x 6 map",
    ),
    "template": (
        _with([{**jobj(5, "t", "guard", 8, 8, point=True), "template": "../../secret.tx"}]),
        "object 5 't' (layer 'enemies'): uses an object template",
    ),
    "layer offset": (
        jmap([jlayer("m", start_goal(), offsetx=4, offsety=0)]),
        "layer 'm': a layer offset is not supported",
    ),
}


@pytest.mark.parametrize("fmt", ["json", "tmx"])
@pytest.mark.parametrize("case", list(ERROR_CASES))
def test_each_error_names_the_file_and_the_object(tmp_path, fmt, case, cli):
    m, expected = ERROR_CASES[case]
    path = write_map(tmp_path, m, fmt)
    with pytest.raises(LevelError) as info:
        read_source(path)
    lines = [str(p) for p in info.value.problems]
    assert any(line.startswith(f"{path}: ") and expected in line for line in lines), lines
    code, out, err = cli("check", path)
    assert code == 2 and "Traceback" not in err
    assert any(expected in line for line in err.splitlines()), err


def test_all_problems_of_a_map_come_at_once(tmp_path, cli):
    m = _with(
        [
            _guard(12, "guard-east", speed=("float", -1)),
            _guard(13, "guard-west", range=("string", "far")),
            jobj(14, "box", "crate", 8, 8, point=True),
        ]
    )
    path = write_map(tmp_path, m, "json")
    code, out, err = cli("check", path)
    assert code == 2 and "Traceback" not in err
    lines = err.strip().splitlines()
    assert (
        lines[0] == f"{path}: object 12 'guard-east' (layer 'enemies'): speed must be > 0, got -1"
    )
    assert "object 13 'guard-west'" in lines[1] and "property 'range' must be a number" in lines[1]
    assert "object 14 'box'" in lines[2] and "unknown class 'crate'" in lines[2]
    assert len(lines) == 3


@pytest.mark.parametrize(
    "text, message",
    [
        ("{", "invalid JSON"),
        (
            '{"layers": 3, "orientation": "orthogonal", "width": 2, "height": 2, '
            '"tilewidth": 8, "tileheight": 8}',
            "'layers' is not a list",
        ),
        ('{"width": 2}', "not a Tiled map"),
    ],
)
def test_a_broken_json_map_is_one_line(tmp_path, cli, text, message):
    path = tmp_path / "broken.tmj"
    path.write_text(text)
    code, _, err = cli("check", path)
    assert code == 2 and "Traceback" not in err
    assert err.strip().splitlines() == [err.strip()] and message in err


# -- untrusted files -------------------------------------------------------------------------------
BILLION_LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE map [
 <!ENTITY lol "lol">
 <!ENTITY lol1 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
 <!ENTITY lol2 "&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;&lol1;">
 <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
 <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
 <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
 <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
 <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
 <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
 <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
<map version="1.10" orientation="orthogonal" width="4" height="4" tilewidth="8" tileheight="8"
 infinite="0" nextlayerid="2" nextobjectid="1">
 <properties><property name="name" value="&lol9;"/></properties>
</map>
"""

EXTERNAL_ENTITY = """<?xml version="1.0"?>
<!DOCTYPE map [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<map version="1.10" orientation="orthogonal" width="4" height="4" tilewidth="8" tileheight="8"
 infinite="0" nextlayerid="2" nextobjectid="1">
 <properties><property name="name" value="&secret;"/></properties>
</map>
"""


@pytest.mark.parametrize(
    "text, message",
    [
        (BILLION_LAUGHS, "XML declares an entity 'lol'"),
        (EXTERNAL_ENTITY, "XML declares an external entity 'secret' (file:///etc/passwd)"),
    ],
    ids=["billion-laughs", "external-entity"],
)
def test_hostile_tmx_is_refused_quickly_in_one_line(tmp_path, cli, text, message):
    path = tmp_path / "hostile.tmx"
    path.write_text(text)
    began = time.perf_counter()
    code, out, err = cli("check", path)
    assert time.perf_counter() - began < 2
    assert code == 2 and "Traceback" not in err
    assert err.strip().splitlines() == [err.strip()]
    assert err.startswith(f"{path}: ") and message in err
    assert "root:" not in err  # nothing of the file it names was read


def test_a_huge_declared_map_is_refused_before_its_tiles_are_decoded(tmp_path, cli):
    n = 10_000
    m = jmap(
        [{**jtiles("walls", [[0]]), "width": n, "height": n, "data": "AAAA", "encoding": "base64"}],
        width=n,
        height=n,
    )
    for fmt in ("json", "tmx"):
        path = tmp_path / f"huge.{'tmj' if fmt == 'json' else 'tmx'}"
        path.write_text(json.dumps(m) if fmt == "json" else to_tmx({**m, "layers": []}))
        began = time.perf_counter()
        code, _, err = cli("check", path)
        assert time.perf_counter() - began < 2
        assert code == 2 and "Traceback" not in err
        assert f"{path}: map: level too large to compile" in err
        assert "(1000 steps x 10000 x 10000 cells)" in err


def test_compressed_tile_data_cannot_inflate_past_the_layer(tmp_path):
    bomb = base64.b64encode(zlib.compress(bytes(4 * 1_000_000))).decode()  # 1 M tiles, 4 KB
    layer = {**jtiles("walls", WALL_ROWS), "data": bomb, "encoding": "base64"}
    layer["compression"] = "zlib"
    path = write_map(tmp_path, jmap([layer, jlayer("m", start_goal())]), "json")
    with pytest.raises(LevelError, match="layer 'walls': tile data holds more tiles"):
        read_source(path)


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


def test_a_folder_may_mix_yaml_and_both_tiled_formats(tmp_path, cli):
    (tmp_path / "a.yaml").write_text((REPO / "levels/paper/fig9.yaml").read_text())
    write_map(tmp_path, full_map(), "json", "b")
    write_map(tmp_path, full_map(), "tmx", "c")
    code, _, err = cli("check", tmp_path)
    assert code == 0, err
    assert [line.split()[1] for line in err.splitlines() if line.startswith("ok")] == [
        str(tmp_path / f) for f in ("a.yaml", "b.tmj", "c.tmx")
    ]
    code, out, err = cli("solve", tmp_path)
    assert code == 0 and out.count("yes") + out.count("no") >= 3


def test_the_shipped_sample_maps_pass_check_and_are_solvable(cli):
    maps = sorted((REPO / "levels/tiled").glob("*.tm[jx]"))
    assert {p.suffix for p in maps} == {".tmj", ".tmx"}
    code, _, err = cli("check", "--strict", *maps)
    assert code == 0, err
    from stealthsim.planners.search import plan_optimal

    for path in maps:
        assert plan_optimal(compile_level(*_level_and_source(path))).solvable, path


# -- out and back ----------------------------------------------------------------------------------
@pytest.mark.parametrize("level", SHIPPED, ids=lambda p: str(p.relative_to(REPO / "levels")))
def test_import_of_export_compiles_to_the_same_world(tmp_path, cli, level):
    tmj, yaml_path = tmp_path / "out.tmj", tmp_path / "back.yaml"
    assert cli("export", level, "-o", tmj)[0] == 0
    code, _, err = cli("import", tmj, "-o", yaml_path)
    assert code == 0, err
    original, back = compile_level(*_level_and_source(level)), None
    back = compile_level(*_level_and_source(yaml_path))
    for key in WORLD_ARRAYS:
        assert np.array_equal(getattr(original, key), getattr(back, key)), key
    assert back.name == original.name
    check_file(yaml_path)  # what `check` runs


def test_polygons_and_float_coordinates_survive_the_round_trip(tmp_path, cli):
    src = tmp_path / "floats.yaml"
    src.write_text(
        "version: 1\nname: floats\nsize: [13, 7]\n"
        "start: {at: [0.1, 0.3], heading: south}\n"
        "goal: {at: [12.7, 6.9], radius: 0.35}\n"
        "walls:\n"
        "  - polygon: [[3.1, 0.2], [5.77, 0.2], [4.123456789, 4.9]]\n"
        "  - rect: [7.25, 1.1, 0.6, 3.3]\n"
        "cameras:\n"
        "  - {at: [12.2, 0.4], heading: 91.5, range: 2.2, fov: 33.3}\n"
        "guards:\n"
        "  - {path: [[1.1, 6.2], [9.9, 6.2], [9.9, 5.3]], mode: pingpong, speed: 0.3}\n"
        "  - {path: [[6.6, 6.6], [6.6, 5.5]], mode: loop}\n"
        "  - {path: [[2.2, 2.2]], heading: 270.5}\n"
    )
    tmj, back = tmp_path / "floats.tmj", tmp_path / "back.yaml"
    assert cli("export", src, "-o", tmj, "--tile-size", "24")[0] == 0
    assert cli("import", tmj, "-o", back)[0] == 0
    assert validate_source(read_source(back)) == validate_source(read_source(src))
    kinds = {
        o["name"]: next(k for k in ("point", "polygon", "polyline", "ellipse") if k in o)
        for lay in json.loads(tmj.read_text())["layers"]
        for o in lay["objects"]
        if o["type"] != ""
    }
    assert kinds == {
        "camera-0": "point",
        "guard-0": "polyline",
        "guard-1": "polyline",  # a two-point loop cannot be a polygon: mode says loop
        "guard-2": "point",
        "start": "point",
        "goal": "ellipse",
    }


def test_export_writes_only_the_settings_the_level_gives():
    level = validate_source(read_source(REPO / "levels/paper/fig9.yaml"))
    m = level_to_map(level)
    assert [lay["name"] for lay in m["layers"]] == ["walls", "enemies", "markers"]
    (guard,) = m["layers"][1]["objects"]
    props = {p["name"]: p["value"] for p in guard["properties"]}
    assert props == {"speed": 0.5, "range": 4, "fov": 90}  # pingpong: the polyline says it
    assert "polyline" in guard and guard["type"] == "guard"
    assert {p["name"] for p in m["properties"]} == {"name", "horizon", "expect.solvable"}


def test_import_writes_commented_yaml_naming_each_object(tmp_path, cli):
    out = tmp_path / "yard.yaml"
    code, _, err = cli("import", REPO / "levels/tiled/yard.tmx", "-o", out)
    assert code == 0, err
    text = out.read_text()
    assert re.search(r"- \{path: .*\}  # object 3 'yard-guard' \(layer 'enemies'\)", text)
    assert text.startswith("# yaml-language-server")
    code, _, err = cli("check", out)
    assert code == 0, err


def test_import_refuses_a_yaml_level_and_export_a_wrong_suffix(tmp_path, cli):
    code, _, err = cli("import", REPO / "levels/paper/fig9.yaml", "-o", tmp_path / "x.yaml")
    assert code == 2 and "not a Tiled map" in err
    code, _, err = cli("export", REPO / "levels/paper/fig9.yaml", "-o", tmp_path / "x.tmx")
    assert code == 2 and "must end in .tmj or .json" in err
