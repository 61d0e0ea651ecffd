"""``stealthsim check/import/export`` on Tiled maps."""

from __future__ import annotations

import json
import re
import time

import numpy as np
import pytest
from conftest import FIG9, REPO
from test_tiled import (
    WORLD_ARRAYS,
    _level_and_source,
    full_map,
    jlayer,
    jmap,
    jobj,
    jtiles,
    start_goal,
    to_tmx,
    write_map,
)

from stealthsim.errors import LevelError
from stealthsim.level import read_source, validate_source
from stealthsim.world.compile import check_file, compile_level

SHIPPED = sorted(
    p
    for p in (REPO / "levels").rglob("*")
    if p.suffix in (".yaml", ".yml", ".tmj", ".tmx") and p.is_file()
)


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
        check_file(path)  # reading, the schema and the whole-level checks
    lines = [str(p) for p in info.value.problems]
    assert any(line.startswith(f"{path}: ") and expected in line for line in lines), lines
    code, out, err = cli("check", path)
    assert code == 2 and "Traceback" not in err
    assert any(expected in line for line in out.splitlines()), out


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
    lines = out.strip().splitlines()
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
    code, out, err = cli("check", path)
    assert code == 2 and "Traceback" not in err
    assert out.strip().splitlines() == [out.strip()] and message in out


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
    assert out.strip().splitlines() == [out.strip()]
    assert out.startswith(f"{path}: ") and message in out
    assert "root:" not in out  # nothing of the file it names was read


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
        code, out, err = cli("check", path)
        assert time.perf_counter() - began < 2
        assert code == 2 and "Traceback" not in err
        assert f"{path}: map: level too large to compile" in out
        assert "(1000 steps x 10000 x 10000 cells)" in out


def test_a_folder_may_mix_yaml_and_both_tiled_formats(tmp_path, cli):
    (tmp_path / "a.yaml").write_text((FIG9).read_text())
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
    code, _, err = cli("import", FIG9, "-o", tmp_path / "x.yaml")
    assert code == 2 and "not a Tiled map" in err
    code, _, err = cli("export", FIG9, "-o", tmp_path / "x.tmx")
    assert code == 2 and "must end in .tmj or .json" in err
