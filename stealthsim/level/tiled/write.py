"""A level to a Tiled JSON map (``stealthsim export``), and a map's level to commented YAML.

:func:`level_to_map` writes walls as rectangle and polygon objects, so arbitrary polygons and
float coordinates survive, cameras and guards in the level's order, and only the settings the
level file gives as properties, so defaults stay defaults; :func:`map_json` is its text.
:func:`level_yaml` goes the other way for ``stealthsim import``: the YAML level of a read map,
each item under a comment naming the object it came from.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import yaml

from stealthsim.errors import StealthsimError
from stealthsim.level.schema import Expect, Level
from stealthsim.level.tiled.common import DEFAULT_TILE_PX, TILED_VERSION, TiledSource


def level_to_map(level: Level, tile_px: int = DEFAULT_TILE_PX) -> dict[str, Any]:
    """A Tiled JSON map (as a dict) of ``level``, the inverse of :func:`read_map`.

    Walls become rectangle and polygon objects in an object layer ``walls`` (a tile layer could
    not keep a polygon or a coordinate between cell edges); cameras and guards go to a layer
    ``enemies``, in the level's order, and the start and goal to a layer ``markers``. Only the
    settings the level file gives are written as properties, so defaults stay defaults.
    """
    h = level.height
    ids = iter(range(1, 1 << 31))

    def px(x: float) -> float:
        return _px(x * tile_px)

    def py(y: float) -> float:
        return _px((h - y) * tile_px)

    def obj(name: str, cls: str, x: float, y: float, **extra: Any) -> dict[str, Any]:
        base = {
            "id": next(ids),
            "name": name,
            "type": cls,
            "x": x,
            "y": y,
            "width": 0,
            "height": 0,
            "rotation": 0,
            "visible": True,
        }
        base.update(extra)
        if not base.get("properties"):
            base.pop("properties", None)
        return base

    walls = []
    for i, wall in enumerate(level.walls):
        if wall.rect is not None:
            x, y, w, wh = wall.rect
            walls.append(
                obj(f"wall-{i}", "", px(x), py(y + wh), width=px(w), height=_px(wh * tile_px))
            )
        else:
            pts = wall.polygon or []
            x0, y0 = px(pts[0][0]), py(pts[0][1])
            rel = [{"x": _px(px(x) - x0), "y": _px(py(y) - y0)} for x, y in pts]
            walls.append(obj(f"wall-{i}", "", x0, y0, polygon=rel))
    enemies = []
    for i, cam in enumerate(level.cameras):
        props = _set_props(
            cam, {"range_cells": "range", "fov_deg": "fov", "heading_deg": "heading"}
        )
        if cam.sweep is not None:
            props += [
                _prop("sweep_from", cam.sweep.from_deg),
                _prop("sweep_to", cam.sweep.to_deg),
                _prop("sweep_period", cam.sweep.period),
            ]
        enemies.append(
            obj(f"camera-{i}", "camera", px(cam.at[0]), py(cam.at[1]), point=True, properties=props)
        )
    for i, guard in enumerate(level.guards):
        names = {
            "speed": "speed",
            "range_cells": "range",
            "fov_deg": "fov",
            "heading_deg": "heading",
        }
        props = _set_props(guard, names)
        x0, y0 = px(guard.path[0][0]), py(guard.path[0][1])
        if len(guard.path) == 1:
            shape: dict[str, Any] = {"point": True}
            if "mode" in guard.model_fields_set:
                props.append(_prop("mode", guard.mode))
        else:
            as_polygon = guard.mode == "loop" and len(guard.path) >= 3
            rel = [{"x": _px(px(x) - x0), "y": _px(py(y) - y0)} for x, y in guard.path]
            shape = {"polygon": rel} if as_polygon else {"polyline": rel}
            if not as_polygon and guard.mode != "pingpong":
                props.append(_prop("mode", guard.mode))
        enemies.append(obj(f"guard-{i}", "guard", x0, y0, properties=props, **shape))
    start_props = _set_props(level.start, {"heading": "heading"})
    markers = [
        obj(
            "start",
            "start",
            px(level.start.at[0]),
            py(level.start.at[1]),
            point=True,
            properties=start_props,
        )
    ]
    goal = level.goal
    if "radius" in goal.model_fields_set and goal.radius > 0:
        r = goal.radius
        markers.append(
            obj(
                "goal",
                "goal",
                px(goal.at[0] - r),
                py(goal.at[1] + r),
                width=_px(2 * r * tile_px),
                height=_px(2 * r * tile_px),
                ellipse=True,
            )
        )
    else:
        markers.append(
            obj(
                "goal",
                "goal",
                px(goal.at[0]),
                py(goal.at[1]),
                point=True,
                properties=_set_props(goal, {"radius": "radius"}),
            )
        )
    layers = []
    for layer_id, (name, objects) in enumerate(
        (("walls", walls), ("enemies", enemies), ("markers", markers)), start=1
    ):
        layers.append(
            {
                "draworder": "index",
                "id": layer_id,
                "name": name,
                "objects": objects,
                "opacity": 1,
                "type": "objectgroup",
                "visible": True,
                "x": 0,
                "y": 0,
            }
        )
    map_props = [_prop("name", level.name, "string")]
    if "horizon" in level.model_fields_set:
        map_props.append(_prop("horizon", level.horizon, "int"))
    if level.expect is not None:
        for key in Expect.model_fields:
            value = getattr(level.expect, key)
            if value is None:
                continue
            if key == "solvable":
                map_props.append(_prop("expect.solvable", value, "bool"))
            else:
                for end in ("min", "max"):
                    if getattr(value, end) is not None:
                        map_props.append(_prop(f"expect.{key}.{end}", getattr(value, end)))
    return {
        "compressionlevel": -1,
        "height": h,
        "infinite": False,
        "layers": layers,
        "nextlayerid": len(layers) + 1,
        "nextobjectid": next(ids),
        "orientation": "orthogonal",
        "properties": map_props,
        "renderorder": "right-down",
        "tiledversion": TILED_VERSION,
        "tileheight": tile_px,
        "tilesets": [],
        "tilewidth": tile_px,
        "type": "map",
        "version": "1.10",
        "width": level.width,
    }


def _px(v: float) -> float:
    v = float(v) + 0.0
    if not math.isfinite(v):  # 1e308 world units are finite, their pixels are not: no JSON
        raise StealthsimError(
            "a coordinate or size of the level is too large for a Tiled map's pixels "
            "(more than about 1e306 world units)"
        )
    return int(v) if v.is_integer() and abs(v) < 2**53 else v


def _prop(name: str, value: Any, kind: str | None = None) -> dict[str, Any]:
    if kind is None:
        kind = (
            "bool" if isinstance(value, bool) else "string" if isinstance(value, str) else "float"
        )
    if kind == "float":
        value = _px(value)
    return {"name": name, "type": kind, "value": value}


def _set_props(model: Any, names: dict[str, str]) -> list[dict[str, Any]]:
    """Properties for the fields the level file set (not the defaults)."""
    return [
        _prop(tiled, getattr(model, attr))
        for attr, tiled in names.items()
        if attr in model.model_fields_set and getattr(model, attr) is not None
    ]


def map_json(level: Level, tile_px: int = DEFAULT_TILE_PX) -> str:
    """The text of a Tiled JSON map of ``level`` (see :func:`level_to_map`)."""
    return json.dumps(level_to_map(level, tile_px), indent=1, allow_nan=False) + "\n"


def level_yaml(source: TiledSource) -> str:
    """Commented YAML of a map's level (``stealthsim import``): loads to the same level.

    Each wall, camera and guard is one flow-style line under a comment naming its object, so a
    reviewer can find it in the editor.
    """

    def flow(value: Any) -> str:
        text = yaml.safe_dump(value, default_flow_style=True, width=1 << 20, sort_keys=False)
        return text.strip().removesuffix("\n...")  # a plain scalar ends its document

    data = source.data
    lines = [
        "# yaml-language-server: $schema=https://stealthsim.dev/schema/level-v1.json",
        f"# Imported from the Tiled map {Path(source.path).name} by `stealthsim import`.",
        "# Coordinates are cells, y up (Tiled's y is flipped: y = height - y_px / tileheight).",
    ]
    for key in ("version", "name", "size", "horizon"):
        if key in data:
            lines.append(f"{key}: {flow(data[key])}")
    for key in ("start", "goal"):
        lines.append(f"{key}: {flow(data[key])}  # {source.objects[(key,)]}")
    for key in ("walls", "cameras", "guards"):
        items = data.get(key) or []
        if items:
            lines.append(f"{key}:")
            for i, item in enumerate(items):
                lines.append(f"  - {flow(item)}  # {source.objects.get((key, i), '')}")
    if "expect" in data:
        lines.append("# from the map properties expect.*")
        lines.append(f"expect: {flow(data['expect'])}")
    return "\n".join(lines) + "\n"
