"""A Tiled map to the level's plain data (:func:`read_map`), every problem naming its object.

The typed layers of :mod:`~stealthsim.level.tiled.tmj` or :mod:`~stealthsim.level.tiled.tmx` are
converted one object at a time: pixels (y down) become cells (y up), walls come from a tile layer
or an object layer named ``walls``, and objects of class ``start``, ``goal``, ``camera`` and
``guard`` carry their settings as custom properties of the right kind. The result then goes
through the level schema and the whole-level checks, and each problem they find is moved onto
the object it came from, so a map's problems read ``FILE: OBJECT: message``.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import os
from pathlib import Path
from typing import Any

from stealthsim.errors import LevelError
from stealthsim.level.loader import LevelSource, Loc, read_capped, validate_source
from stealthsim.level.tiled.common import (
    _INTEGER,
    _KIND_CHECK,
    _KIND_TEXT,
    _NUMBER,
    CLASSES,
    MAP_PROPERTIES,
    PROPERTIES,
    TiledSource,
    _fatal,
    _Header,
    _object_message,
    _object_where,
    _Problems,
    _tidy,
    _tiled_kind,
)
from stealthsim.level.tiled.tmj import _read_json
from stealthsim.level.tiled.tmx import _read_tmx


def read_map(path: str | os.PathLike[str], raw: bytes | None = None) -> TiledSource:
    """Read a Tiled map into a :class:`TiledSource` whose data is valid for the level schema.

    Parameters
    ----------
    path
        The map file (``.tmj``/``.json`` or ``.tmx``); its stem is the default level name.
    raw
        The file's bytes, when read already (at most the loader's ``MAX_FILE_BYTES``).

    Raises
    ------
    LevelError
        Every problem of the map and of the level schema at once (see the module docstring),
        each naming its object. The whole-level checks (a start inside a wall, an enemy outside
        the map) are not run here but where a YAML level's are (``check_source``,
        ``compile_level``); :meth:`TiledSource.problem` names the object in theirs too.
    """
    spath = str(path)
    if raw is None:
        raw = read_capped(path, "a map", lambda message: _fatal(spath, message))
    is_tmx = Path(spath).suffix.lower() == ".tmx"
    header, layers = _read_tmx(spath, raw) if is_tmx else _read_json(spath, raw)
    problems = _Problems(spath)
    data, objects = _Converter(problems, header).convert(layers, Path(spath).stem)
    source = TiledSource(
        spath,
        data,
        {},
        hashlib.sha256(raw).hexdigest(),
        objects=objects,
        tiled_format="tmx" if is_tmx else "json",
        order=problems.order,
    )
    _validate(source, problems)
    problems.raise_if_any()
    return source


class _Converter:
    """Typed layers -> the level's plain data, problems collected, one object at a time."""

    def __init__(self, problems: _Problems, header: _Header):
        self.problems = problems
        self.h = header
        self.walls: list[dict[str, Any]] = []
        self.wall_objects: list[str] = []
        self.cameras: list[tuple[str, dict[str, Any]]] = []
        self.guards: list[tuple[str, dict[str, Any]]] = []
        self.starts: list[tuple[str, dict[str, Any]]] = []
        self.goals: list[tuple[str, dict[str, Any]]] = []

    # coordinates: pixels (y down) -> cells (y up), rounded so 0.1 stays 0.1
    def x(self, px: float) -> float:
        return _tidy(px / self.h.tile_w)

    def y(self, py: float) -> float:
        return _tidy(self.h.height - py / self.h.tile_h)

    def point(self, px: float, py: float) -> list[float]:
        return [self.x(px), self.y(py)]

    def convert(self, layers: list[Any], stem: str) -> tuple[dict[str, Any], dict[Loc, str]]:
        data: dict[str, Any] = {"version": 1}
        props = self._properties("map", self.h.properties, MAP_PROPERTIES, "the map")
        data["name"] = props.get("name", stem)
        data["size"] = [self.h.width, self.h.height]
        if "horizon" in props:
            data["horizon"] = props["horizon"]
        for layer in layers:
            self._layer(layer)
        objects: dict[Loc, str] = {(): "map"}
        for key, found in (("start", self.starts), ("goal", self.goals)):
            if not found:
                self.problems.add(
                    "map",
                    f"no {key} object (a point of class {key!r}"
                    + (", or an ellipse)" if key == "goal" else ")"),
                )
            elif len(found) > 1:
                self.problems.add(
                    "map",
                    f"{len(found)} {key} objects ({', '.join(w for w, _ in found)}); one only",
                )
            else:
                objects[(key,)] = found[0][0]
                data[key] = found[0][1]
        if self.walls:
            data["walls"] = self.walls
            objects.update({("walls", i): w for i, w in enumerate(self.wall_objects)})
        for key, items in (("cameras", self.cameras), ("guards", self.guards)):
            if items:
                data[key] = [d for _, d in items]
                objects.update({(key, i): w for i, (w, _) in enumerate(items)})
        expect = _expect_block(props)
        if expect:
            data["expect"] = expect
        return data, objects

    def _layer(self, layer: Any) -> None:
        from pytiled_parser import LayerGroup, ObjectLayer, TileLayer

        where = f"layer {layer.name!r}"
        self.problems.visit(where)
        offset = tuple(layer.offset) if layer.offset is not None else (0, 0)
        if isinstance(layer, LayerGroup):
            if any(offset):
                self.problems.add(where, "a layer offset is not supported (set it to 0, 0)")
            for child in layer.layers or []:
                self._layer(child)
        elif isinstance(layer, TileLayer):
            if layer.name != "walls":
                return  # floor, decoration: not the level's business
            if any(offset):
                self.problems.add(where, "a layer offset is not supported (set it to 0, 0)")
                return
            if layer.data is None:
                return  # an infinite map's chunks: refused with the map's problems
            for rect in _tile_rects(layer.data, self.h.height):
                self.walls.append({"rect": rect})
                self.wall_objects.append(f"{where} (tiles)")
        elif isinstance(layer, ObjectLayer):
            if any(offset) and layer.tiled_objects:
                self.problems.add(where, "a layer offset is not supported (set it to 0, 0)")
                return
            for obj in layer.tiled_objects:
                self._object(obj, where, in_walls=layer.name == "walls")

    def _object(self, obj: Any, layer_where: str, in_walls: bool) -> None:
        from pytiled_parser import tiled_object as to

        where = _object_where(obj.id, obj.name, layer_where)
        self.problems.visit(where)
        cls = obj.class_ or ""
        if not isinstance(cls, str):  # JSON's "type"/"class" may hold any value
            self.problems.add(where, f"the class must be a string, got {_tiled_kind(cls)}")
            return
        if isinstance(obj, to.Text) and not cls:
            return  # a label on the map
        if not cls and in_walls:
            cls = "wall"
        if cls not in CLASSES:
            if not cls:
                msg = (
                    "has no class: give it one of start, goal, camera, guard "
                    "(or put walls in a layer named 'walls')"
                )
            else:
                close = difflib.get_close_matches(cls, CLASSES, n=1, cutoff=0.6)
                hint = f"; did you mean {close[0]!r}?" if close else f" ({', '.join(CLASSES)})"
                msg = f"unknown class {cls!r}{hint}"
            self.problems.add(where, msg)
            return
        if isinstance(obj, to.Tile):
            self.problems.add(where, "a tile object cannot be a level object (use a shape)")
            return
        if obj.rotation:
            self.problems.add(
                where,
                f"rotated by {obj.rotation:g} degrees; rotation is not supported (set it to 0)",
            )
            return
        props = self._properties(where, obj.properties or {}, PROPERTIES[cls], f"a {cls}")
        x0, y0 = obj.coordinates.x, obj.coordinates.y
        shape = type(obj).__name__.lower()
        if cls == "wall":
            if isinstance(obj, to.Rectangle):
                w, h = obj.size.width, obj.size.height
                if not (w > 0 and h > 0):
                    self.problems.add(where, "a wall rectangle needs a width and height > 0")
                    return
                rect = [
                    self.x(x0),
                    self.y(y0 + h),
                    _tidy(w / self.h.tile_w),
                    _tidy(h / self.h.tile_h),
                ]
                self.walls.append({"rect": rect})
            elif isinstance(obj, to.Polygon):
                self.walls.append({"polygon": [self.point(x0 + p.x, y0 + p.y) for p in obj.points]})
            else:
                self.problems.add(where, f"a wall must be a rectangle or a polygon, not a {shape}")
                return
            self.wall_objects.append(where)
        elif cls == "start":
            if not isinstance(obj, to.Point):
                self.problems.add(where, f"the start must be a point, not a {shape}")
                return
            self.starts.append((where, {"at": self.point(x0, y0), **props}))
        elif cls == "goal":
            if isinstance(obj, to.Point):
                self.goals.append((where, {"at": self.point(x0, y0), **props}))
            elif isinstance(obj, to.Ellipse):
                w, h = obj.size.width / self.h.tile_w, obj.size.height / self.h.tile_h
                if not math.isclose(w, h, rel_tol=1e-9, abs_tol=1e-9):
                    self.problems.add(
                        where, f"a goal ellipse must be a circle in cells, got {w:g} x {h:g}"
                    )
                    return
                if "radius" in props:
                    self.problems.add(
                        where, "an ellipse gives the radius: remove the 'radius' property"
                    )
                    return
                centre = self.point(x0 + obj.size.width / 2, y0 + obj.size.height / 2)
                self.goals.append((where, {"at": centre, "radius": _tidy(w / 2)}))
            else:
                self.problems.add(where, f"the goal must be a point or an ellipse, not a {shape}")
        elif cls == "camera":
            if not isinstance(obj, to.Point):
                self.problems.add(where, f"a camera must be a point, not a {shape}")
                return
            camera = {"at": self.point(x0, y0)}
            camera.update({k: props[k] for k in ("range", "fov", "heading") if k in props})
            sweep = {
                k: props[f"sweep_{k}"] for k in ("from", "to", "period") if f"sweep_{k}" in props
            }
            if ("heading" in props) == bool(sweep) or (sweep and len(sweep) < 3):
                self.problems.add(
                    where,
                    "a camera needs either 'heading' (static) or all of 'sweep_from', 'sweep_to' "
                    "and 'sweep_period' (sweeping)",
                )
                return
            if sweep:
                camera["sweep"] = sweep
            self.cameras.append((where, camera))
        elif cls == "guard":
            if isinstance(obj, (to.Polygon, to.Polyline)):
                path = [self.point(x0 + p.x, y0 + p.y) for p in obj.points]
                mode = "loop" if isinstance(obj, to.Polygon) else "pingpong"
            elif isinstance(obj, to.Point):
                path, mode = [self.point(x0, y0)], None  # a stationary guard
            else:
                self.problems.add(
                    where, f"a guard must be a polyline or a polygon (or a point), not a {shape}"
                )
                return
            guard: dict[str, Any] = {"path": path}
            if "mode" in props or mode is not None:
                guard["mode"] = props.get("mode", mode)
            guard.update({k: props[k] for k in ("speed", "range", "fov", "heading") if k in props})
            self.guards.append((where, guard))

    def _properties(
        self, where: str, props: dict[str, Any], allowed: dict[str, str], what: str
    ) -> dict[str, Any]:
        """The known properties of the right kind; a problem for each other one."""
        out: dict[str, Any] = {}
        for name, value in props.items():
            if not isinstance(name, str):  # JSON's property "name" may hold any value
                self.problems.add(where, f"a property name must be a string, got {name!r}")
                continue
            kind = allowed.get(name)
            if kind is None:
                close = difflib.get_close_matches(name, list(allowed), n=1, cutoff=0.6)
                hint = (
                    f"; did you mean {close[0]!r}?"
                    if close
                    else (f" (known: {', '.join(allowed)})" if allowed else " (it takes none)")
                )
                self.problems.add(where, f"unknown property {name!r} for {what}{hint}")
                continue
            ok = _KIND_CHECK[kind](value)
            if not ok:
                self.problems.add(
                    where, f"property {name!r} must be {_KIND_TEXT[kind]}, got {_tiled_kind(value)}"
                )
                continue
            if kind == _INTEGER:
                value = int(value)
            elif kind == _NUMBER:
                value = _tidy(value)
            out[name] = value
        return out


def _tile_rects(rows: list[list[int]], height: int) -> list[list[int]]:
    """Rectangles ``[x, y, w, h]`` (y up) covering the non-empty tiles; rows are top first.

    Runs of walls in a row are joined, and a run repeated on the rows below grows downwards, so
    a solid block is one rectangle and an imported level stays readable.
    """
    open_runs: dict[tuple[int, int], list[int]] = {}  # (x0, x1) -> rect being grown
    rects: list[list[int]] = []
    for r, row in enumerate(rows):
        y = height - 1 - r
        runs, x = [], 0
        while x < len(row):
            if row[x]:
                x0 = x
                while x < len(row) and row[x]:
                    x += 1
                runs.append((x0, x))
            else:
                x += 1
        grown: dict[tuple[int, int], list[int]] = {}
        for run in runs:
            rect = open_runs.pop(run, None)
            if rect is None:
                rect = [run[0], y, run[1] - run[0], 1]
                rects.append(rect)
            else:
                rect[1], rect[3] = y, rect[3] + 1
            grown[run] = rect
        open_runs = grown
    return rects


def _expect_block(props: dict[str, Any]) -> dict[str, Any]:
    expect: dict[str, Any] = {}
    for name, value in props.items():
        if not name.startswith("expect."):
            continue
        parts = name.split(".")[1:]
        if len(parts) == 1:
            expect[parts[0]] = value
        else:
            expect.setdefault(parts[0], {})[parts[1]] = value
    return expect


def _validate(source: TiledSource, problems: _Problems) -> None:
    """The schema's problems, each moved onto the object it came from.

    The schema locates problems by line; here every top-level item gets a line of its own, so a
    problem's line says which object it is about. After problems in the conversion (objects left
    out, a missing start) the schema's are reported only for what was not reported already. The
    whole-level checks (a start inside a wall, an enemy outside the map) run later, where a YAML
    level's run (``check_source``, ``compile_level``): they place their problems through
    :meth:`TiledSource.problem`, which names the object too.
    """
    converted = not problems.items
    reported = {p.where for p in problems.items}
    keys = list(source.objects)
    lines: dict[Loc, int] = {loc: i + 1 for i, loc in enumerate(keys)}
    probe = LevelSource(source.path, source.data, lines, source.sha256)
    try:
        validate_source(probe)
    except LevelError as exc:
        for p in exc.problems:
            loc = keys[p.line - 1] if 1 <= p.line <= len(keys) else ()
            where = source.objects[loc]
            if not converted and (
                where in reported or p.message.startswith("missing required key")
            ):
                continue
            problems.add(where, _object_message(p.message, loc))
