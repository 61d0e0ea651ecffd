"""Tiled maps (JSON ``.tmj``/``.json`` and TMX ``.tmx``) to levels and back.

A map is read into the same plain data a YAML level file gives (:class:`TiledSource`, a
:class:`~stealthsim.level.loader.LevelSource`), so every command that takes a level takes a map.
The mapping is a contract, documented in ``docs/tiled.md``: 1 tile is 1 cell, Tiled's y axis
(down, in pixels) becomes ``height - y_px / tileheight``, walls come from a tile layer or an object
layer named ``walls``, and objects of class ``start``, ``goal``, ``camera`` and ``guard`` carry
their settings as custom properties.

Maps arrive in pull requests, so they are untrusted: TMX is parsed by :mod:`defusedxml` (no entity
expansion, no external entities), the declared map size is checked against the memory limit before
any tile is decoded, compressed tile data is decompressed with a bound before ``pytiled-parser``
sees it, and neither tilesets nor object templates (other files the map names) are opened.
``pytiled-parser``'s layer and object parsers then turn the vetted JSON or XML into typed layers.
Tiled files have no useful line numbers, so every problem names the file and the object
(``map.tmj: object 12 'guard-east' (layer 'enemies'): speed must be > 0``); all problems of a
file are reported together.

:func:`level_to_map` goes the other way (``stealthsim export``), writing walls as rectangle and
polygon objects so that arbitrary polygons and float coordinates survive; :func:`level_yaml`
writes the commented YAML of ``stealthsim import``.
"""

from __future__ import annotations

import base64
import binascii
import difflib
import hashlib
import json
import math
import os
import re
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from stealthsim.errors import LevelError, Problem
from stealthsim.level.loader import MAX_FILE_BYTES, LevelSource, Loc, validate_source
from stealthsim.level.schema import Expect, Level

#: File suffixes that are always Tiled maps (``.json`` is one only when it looks like a map).
TILED_SUFFIXES = (".tmj", ".tmx")
#: Tile size (pixels) of exported maps: Tiled's default.
DEFAULT_TILE_PX = 32
#: Coordinates are rounded to this many decimals of a cell on import: the y flip
#: ``height - y_px / tileheight`` costs an ulp, and ``0.1`` should come back as ``0.1``.
DECIMALS = 10
#: The Tiled version written into exported maps (the JSON map format of Tiled 1.10).
TILED_VERSION = "1.10.2"

CLASSES = ("start", "goal", "camera", "guard", "wall")
_NUMBER, _STRING, _BOOL, _INTEGER = "number", "string", "bool", "integer"
#: Custom properties of each object class and their kinds.
PROPERTIES: dict[str, dict[str, str]] = {
    "start": {"heading": _STRING},
    "goal": {"radius": _NUMBER},
    "camera": {
        "range": _NUMBER,
        "fov": _NUMBER,
        "heading": _NUMBER,
        "sweep_from": _NUMBER,
        "sweep_to": _NUMBER,
        "sweep_period": _NUMBER,
    },
    "guard": {
        "speed": _NUMBER,
        "range": _NUMBER,
        "fov": _NUMBER,
        "mode": _STRING,
        "heading": _NUMBER,
    },
    "wall": {},
}
#: Map properties: the name, the horizon and the ``expect`` block as dotted names.
MAP_PROPERTIES: dict[str, str] = {
    "name": _STRING,
    "horizon": _INTEGER,
    **{
        name: kind
        for f in Expect.model_fields
        for name, kind in (
            [("expect.solvable", _BOOL)]
            if f == "solvable"
            else [(f"expect.{f}.min", _NUMBER), (f"expect.{f}.max", _NUMBER)]
        )
    },
}
#: Tiled property names of the YAML keys inside an item (for error messages).
_TILED_NAME = {"sweep.from": "sweep_from", "sweep.to": "sweep_to", "sweep.period": "sweep_period"}


@dataclass(frozen=True)
class TiledProblem(Problem):
    """A problem in a Tiled map: ``FILE: OBJECT: message`` (a map has no useful lines).

    ``where`` names the object (``object 12 'guard-east' (layer 'enemies')``), a layer or the
    ``map``; ``line`` is where that comes in the file (1 for the map, then layers and objects in
    order), so problems sort in file order like a YAML file's.
    """

    where: str = ""

    def __str__(self) -> str:
        return (
            f"{self.path}: {self.where}: {self.message}"
            if self.where
            else (f"{self.path}: {self.message}")
        )


@dataclass
class TiledSource(LevelSource):
    """A level read from a Tiled map: the level's plain data and the object behind each item.

    ``objects`` maps a top-level location (``("guards", 0)``, ``("start",)``) to the object it came
    from, as problems name it: ``object 12 'guard-east' (layer 'enemies')``.
    """

    objects: dict[Loc, str] = field(default_factory=dict)
    tiled_format: str = "json"


# -- recognising maps ------------------------------------------------------------------------------
def is_tiled_file(path: str | os.PathLike[str], raw: bytes | None = None) -> bool:
    """Whether ``path`` is a Tiled map: ``.tmj``/``.tmx``, or ``.json`` with a map's keys.

    Other JSON keeps its meaning (a ``.json`` level is YAML's subset; a batch result is no level).
    ``raw`` is the file's content when it has been read already.
    """
    suffix = Path(path).suffix.lower()
    if suffix in TILED_SUFFIXES:
        return True
    if suffix != ".json":
        return False
    if raw is None:
        try:
            if os.path.getsize(path) > MAX_FILE_BYTES:
                return False
            raw = Path(path).read_bytes()
        except OSError:
            return False
    # cheap first: a map names its layers and its orientation or Tiled version
    if b'"layers"' not in raw or (b'"orientation"' not in raw and b'"tiledversion"' not in raw):
        return False
    try:
        data = json.loads(raw)
    except (ValueError, RecursionError):
        return False
    return _is_map_dict(data)


def _is_map_dict(data: Any) -> bool:
    return (
        isinstance(data, dict)
        and "layers" in data
        and ("orientation" in data or "tiledversion" in data)
    )


# -- reading ---------------------------------------------------------------------------------------
class _Problems:
    """Problems of one map, in file order, each naming the map or an object."""

    def __init__(self, path: str):
        self.path = path
        self.items: list[TiledProblem] = []
        #: Where each named thing comes in the file: its "line" (the map 1, then layers, objects).
        self.order: dict[str, int] = {"map": 1}

    def visit(self, where: str) -> None:
        self.order.setdefault(where, len(self.order) + 1)

    def add(self, where: str, message: str) -> None:
        self.visit(where)
        self.items.append(TiledProblem(self.path, self.order[where], message, 0, where))

    def raise_if_any(self) -> None:
        if self.items:
            raise LevelError(list(self.items))


def _fatal(path: str, message: str) -> LevelError:
    return LevelError([TiledProblem(path, 1, message)])


@dataclass
class _Header:
    """What the map element or object declares about the whole map."""

    orientation: str
    infinite: bool
    width: int
    height: int
    tile_w: float
    tile_h: float
    properties: dict[str, Any]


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
        Every problem of the map at once (see the module docstring), including the whole-level
        checks (a start inside a wall, an enemy outside the map), each naming its object.
    """
    spath = str(path)
    if raw is None:
        try:
            size = os.path.getsize(path)
            if size > MAX_FILE_BYTES:
                raise _fatal(
                    spath,
                    f"file too large for a map ({size:,} bytes; the limit is {MAX_FILE_BYTES:,})",
                )
            raw = Path(path).read_bytes()
        except FileNotFoundError:
            raise _fatal(spath, "no such file") from None
        except OSError as exc:
            raise _fatal(spath, f"cannot read: {exc.strerror}") from None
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
    )
    _validate(source, problems)
    problems.raise_if_any()
    return source


def _read_json(path: str, raw: bytes) -> tuple[_Header, list[Any]]:
    """Vet and parse a Tiled JSON map: its header, then its layers through pytiled-parser."""
    from pytiled_parser.parsers.json import layer as json_layer
    from pytiled_parser.parsers.json import properties as json_properties

    try:
        data = json.loads(raw)
    except UnicodeDecodeError:
        raise _fatal(path, "not UTF-8 text") from None
    except json.JSONDecodeError as exc:
        raise _fatal(path, f"invalid JSON (line {exc.lineno}): {exc.msg}") from None
    except RecursionError:
        raise _fatal(path, "invalid JSON: nested too deeply") from None
    if not _is_map_dict(data):
        raise _fatal(path, "not a Tiled map (no 'layers' and 'orientation' keys)")
    try:
        props = json_properties.parse(data.get("properties") or [])
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise _fatal(path, f"invalid map properties ({_why(exc)})") from None
    header = _header(
        path,
        data.get("orientation"),
        data.get("infinite", False),
        data.get("width"),
        data.get("height"),
        data.get("tilewidth"),
        data.get("tileheight"),
        props,
    )
    raw_layers = data["layers"]
    if not isinstance(raw_layers, list):
        raise _fatal(path, "invalid map: 'layers' is not a list")
    problems = _Problems(path)
    _vet_json_layers(problems, raw_layers, header)
    problems.raise_if_any()
    layers = []
    for i, raw_layer in enumerate(raw_layers):
        try:
            layers.append(json_layer.parse(raw_layer, "utf-8", None))
        except (KeyError, TypeError, ValueError, AttributeError, AssertionError) as exc:
            problems.add(_layer_where(raw_layer, i), f"not a valid Tiled layer ({_why(exc)})")
    problems.raise_if_any()
    return header, layers


def _vet_json_layers(problems: _Problems, raw_layers: list[Any], header: _Header) -> None:
    """Refuse what pytiled-parser would follow or inflate: templates, oversized tile data."""
    for i, raw_layer in enumerate(raw_layers):
        if not isinstance(raw_layer, dict):
            problems.add(f"layer {i}", "not a layer (an object was expected)")
            continue
        where = _layer_where(raw_layer, i)
        kind = raw_layer.get("type")
        if kind == "group":
            _vet_json_layers(problems, raw_layer.get("layers") or [], header)
        elif kind == "tilelayer":
            if "chunks" in raw_layer:
                continue  # an infinite map: refused with the header's problems
            message = _vet_tiles(
                raw_layer.get("data"),
                raw_layer.get("encoding"),
                raw_layer.get("compression", ""),
                raw_layer.get("width"),
                raw_layer.get("height"),
                header,
            )
            if message:
                problems.add(where, message)
        elif kind == "objectgroup":
            for obj in raw_layer.get("objects") or []:
                if isinstance(obj, dict) and obj.get("template"):
                    problems.add(_object_where(obj.get("id"), obj.get("name"), where), _TEMPLATE)


_TEMPLATE = (
    "uses an object template; templates are other files and are not read "
    "(detach it in Tiled: right click > Detach Template)"
)


def _read_tmx(path: str, raw: bytes) -> tuple[_Header, list[Any]]:
    """Vet and parse a TMX map with defusedxml, then its layers through pytiled-parser."""
    import defusedxml
    import defusedxml.ElementTree as SafeET
    from pytiled_parser.parsers.tmx import layer as tmx_layer
    from pytiled_parser.parsers.tmx import properties as tmx_properties

    try:
        root = SafeET.fromstring(raw)
    except defusedxml.EntitiesForbidden as exc:
        what = (
            f"external entity {exc.name!r} ({exc.sysid})" if exc.sysid else f"entity {exc.name!r}"
        )
        raise _fatal(
            path,
            f"XML declares an {what}: entities are refused in maps, unexpanded "
            "(Tiled never writes them)",
        ) from None
    except defusedxml.DefusedXmlException as exc:
        raise _fatal(path, f"unsafe XML refused: {exc}") from None
    except SafeET.ParseError as exc:
        raise _fatal(path, f"invalid XML: {exc}") from None
    if root.tag != "map":
        raise _fatal(path, f"not a Tiled map (the root element is <{root.tag}>, not <map>)")
    props_element = root.find("./properties")
    try:
        props = tmx_properties.parse(props_element) if props_element is not None else {}
    except (KeyError, ValueError) as exc:
        raise _fatal(path, f"invalid map properties ({_why(exc)})") from None
    attrs = root.attrib
    header = _header(
        path,
        attrs.get("orientation"),
        attrs.get("infinite", "0") not in ("0", ""),
        _tmx_number(path, attrs, "width"),
        _tmx_number(path, attrs, "height"),
        _tmx_number(path, attrs, "tilewidth"),
        _tmx_number(path, attrs, "tileheight"),
        props,
    )
    problems = _Problems(path)
    elements = [e for e in root if e.tag in ("layer", "objectgroup", "imagelayer", "group")]
    _vet_tmx_layers(problems, elements, header)
    problems.raise_if_any()
    layers = []
    for i, element in enumerate(elements):
        try:
            layers.append(tmx_layer.parse(element, "utf-8", None))
        except (KeyError, TypeError, ValueError, AttributeError, RuntimeError) as exc:
            where = _layer_where(dict(element.attrib), i)
            problems.add(where, f"not a valid Tiled layer ({_why(exc)})")
    problems.raise_if_any()
    return header, layers


def _tmx_number(path: str, attrs: Any, key: str) -> float | None:
    value = attrs.get(key)
    if value is None:
        return None
    try:
        number = float(value)
    except ValueError:
        raise _fatal(path, f"invalid map: {key}={value!r} is not a number") from None
    return int(number) if number.is_integer() else number


def _vet_tmx_layers(problems: _Problems, elements: list[Any], header: _Header) -> None:
    for i, element in enumerate(elements):
        where = _layer_where(dict(element.attrib), i)
        if element.tag == "group":
            children = [e for e in element if e.tag in ("layer", "objectgroup", "group")]
            _vet_tmx_layers(problems, children, header)
        elif element.tag == "layer":
            data = element.find("data")
            if data is None or data.find("chunk") is not None:
                continue
            encoding = data.attrib.get("encoding")
            if encoding is None:
                problems.add(
                    where,
                    "tile data as XML <tile> elements is not supported "
                    "(save the map with CSV or Base64 tile layer format)",
                )
                continue
            raw_text = data.text or ""
            tiles: Any = (
                raw_text
                if encoding != "csv"
                else [v for v in raw_text.replace("\n", "").split(",") if v.strip()]
            )
            message = _vet_tiles(
                tiles,
                "base64" if encoding == "base64" else None,
                data.attrib.get("compression", ""),
                _int_or_none(element.attrib.get("width")),
                _int_or_none(element.attrib.get("height")),
                header,
            )
            if message:
                problems.add(where, message)
        elif element.tag == "objectgroup":
            for obj in element.findall("object"):
                if obj.attrib.get("template"):
                    problems.add(
                        _object_where(obj.attrib.get("id"), obj.attrib.get("name"), where),
                        _TEMPLATE,
                    )


def _int_or_none(value: Any) -> int | None:
    try:
        return int(value)
    except (TypeError, ValueError):
        return None


def _vet_tiles(
    data: Any,
    encoding: str | None,
    compression: str | None,
    width: Any,
    height: Any,
    header: _Header,
) -> str | None:
    """Why a tile layer's data cannot be decoded safely (``None`` when it can).

    The layer must be the map's size, and its data exactly ``width * height`` tiles: compressed
    data is inflated here with a bound, so a small file cannot expand to gigabytes later.
    """
    if width != header.width or height != header.height:
        return (
            f"the tile layer is {width} x {height} tiles, the map {header.width} x {header.height}"
        )
    n_tiles = header.width * header.height
    if encoding is None:
        if not isinstance(data, list):
            return "tile data must be a list of tile ids"
        if len(data) != n_tiles:
            return f"tile data has {len(data):,} tiles, the layer {n_tiles:,}"
        return None
    if encoding != "base64" or not isinstance(data, str):
        return f"unknown tile data encoding {encoding!r} (csv or base64)"
    try:
        packed = base64.b64decode(data.strip(), validate=False)
    except (binascii.Error, ValueError):
        return "tile data is not valid base64"
    limit = 4 * n_tiles
    if compression in ("zlib", "gzip"):
        inflater = zlib.decompressobj(wbits=47)  # zlib or gzip header, detected
        try:
            unpacked = inflater.decompress(packed, limit + 1)
        except zlib.error as exc:
            return f"tile data does not decompress ({exc})"
    elif compression in ("", None):
        unpacked = packed
    else:
        return f"tile data compression {compression!r} is not supported (use zlib, gzip or none)"
    if len(unpacked) != limit:
        more = "more" if len(unpacked) > limit else f"{len(unpacked) // 4:,}"
        return f"tile data holds {more} tiles, the layer {n_tiles:,}"
    return None


def _header(
    path: str,
    orientation: Any,
    infinite: Any,
    width: Any,
    height: Any,
    tile_w: Any,
    tile_h: Any,
    props: dict[str, Any],
) -> _Header:
    """Check the map-wide settings, and the declared size against the memory limit."""
    from stealthsim.world.checks import size_problem

    problems = _Problems(path)
    if orientation != "orthogonal":
        problems.add("map", f"orientation {orientation!r} is not supported (only orthogonal maps)")
    if infinite:
        problems.add(
            "map", "an infinite map is not supported (Map > Map Properties > Infinite off)"
        )
    for key, value in (("width", width), ("height", height)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            problems.add("map", f"{key} must be a whole number of tiles >= 1, got {value!r}")
    for key, value in (("tilewidth", tile_w), ("tileheight", tile_h)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
            problems.add("map", f"{key} must be a number of pixels > 0, got {value!r}")
    problems.raise_if_any()
    horizon = props.get("horizon")
    horizon = horizon if isinstance(horizon, int) and not isinstance(horizon, bool) else 1000
    # refused before a single tile is decoded, by the same limit as a YAML level's
    declared = Level.model_construct(size=(width, height), horizon=max(horizon, 1))
    too_large = size_problem(declared, LevelSource(path, None))
    if too_large is not None:
        raise LevelError([TiledProblem(path, 1, too_large.message, 0, "map")])
    return _Header(orientation, bool(infinite), width, height, tile_w, tile_h, props)


def _layer_where(raw_layer: dict[str, Any], index: int) -> str:
    name = raw_layer.get("name")
    return f"layer {name!r}" if name else f"layer {index}"


def _object_where(obj_id: Any, name: Any, layer_where: str) -> str:
    named = f" {name!r}" if name else ""
    return f"object {obj_id}{named} ({layer_where})"


def _why(exc: BaseException) -> str:
    if isinstance(exc, KeyError):
        return f"missing {exc.args[0]!r}"
    return str(exc) or type(exc).__name__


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


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


_KIND_CHECK = {
    _NUMBER: _is_number,
    _INTEGER: lambda v: _is_number(v) and float(v).is_integer(),
    _STRING: lambda v: isinstance(v, str),
    _BOOL: lambda v: isinstance(v, bool),
}
_KIND_TEXT = {
    _NUMBER: "a number (an int or float property)",
    _INTEGER: "a whole number (an int property)",
    _STRING: "a string property",
    _BOOL: "a bool property",
}


def _tiled_kind(value: Any) -> str:
    from pytiled_parser.common_types import Color

    if isinstance(value, bool):
        return f"a bool ({str(value).lower()})"
    if isinstance(value, Color):
        return "a color"
    if isinstance(value, Path):
        return "a file"
    if isinstance(value, str):
        return f"a string ({value!r})" if len(value) < 40 else "a string"
    if isinstance(value, dict):
        return "a class value"
    if _is_number(value):
        return f"the number {value:g}"
    return type(value).__name__


def _tidy(v: float) -> float:
    """Round away the ulp the pixel scaling leaves; whole numbers become ints (YAML ``3``)."""
    if not math.isfinite(v):
        return v
    r = round(float(v), DECIMALS) + 0.0  # no -0.0
    return int(r) if r.is_integer() and abs(r) < 2**53 else r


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
    """Schema and whole-level checks, each problem moved onto the object it came from.

    The checks locate problems by line; here every top-level item gets a line of its own, so a
    problem's line says which object it is about. After problems in the conversion (objects left
    out, a missing start) only the schema is checked, and not again for what was reported.
    """
    from stealthsim.world.checks import check_level

    converted = not problems.items
    reported = {p.where for p in problems.items}
    keys = list(source.objects)
    lines: dict[Loc, int] = {loc: i + 1 for i, loc in enumerate(keys)}
    probe = LevelSource(source.path, source.data, lines, source.sha256)
    try:
        level = validate_source(probe)
        found = check_level(level, probe)[0] if converted else []
    except LevelError as exc:
        found = exc.problems
    for p in found:
        loc = keys[p.line - 1] if 1 <= p.line <= len(keys) else ()
        where = source.objects[loc]
        if not converted and (where in reported or p.message.startswith("missing required key")):
            continue
        message = p.message.replace("no 'name' key", "no 'name' map property")
        problems.add(where, _strip_item(message, loc))


def _strip_item(message: str, loc: Loc) -> str:
    """``guards[0].speed: must be > 0`` -> ``speed must be > 0`` (the object is named already)."""
    if not loc:
        prefix = ""
    elif len(loc) == 1:
        prefix = str(loc[0])
    else:
        prefix = f"{loc[0]}[{loc[1]}]"
    if prefix and message.startswith(prefix + ": "):
        return message[len(prefix) + 2 :]
    if prefix and message.startswith(prefix + "."):
        message = message[len(prefix) + 1 :]
    elif prefix:
        return message
    match = re.match(r"([\w.\[\]]+): (.*)$", message)
    if not match:
        return message
    key, rest = match.groups()
    key = _TILED_NAME.get(key, key)
    key = re.sub(r"^path\[(\d+)\](\[\d\])?$", r"point \1", key)
    key = "position" if key.startswith("at") else key
    return f"{key} {rest}" if rest.startswith("must") else f"{key}: {rest}"


# -- writing ---------------------------------------------------------------------------------------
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
