"""What every part of the Tiled mapping shares: the contract's constants, problems and sources.

The file suffixes, the tile size and Tiled version of exported maps, the object classes and the
custom properties each takes (:data:`PROPERTIES`, :data:`MAP_PROPERTIES`) are the mapping of
``docs/tiled.md`` as data; :class:`TiledProblem` and :class:`TiledSource` are how a map's
problems and level data are reported, :func:`is_tiled_file` tells a map from other files, and the
small helpers here collect problems in file order, name the layer or object they are about and
check and describe the kind of a custom property.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from stealthsim.errors import LevelError, Problem
from stealthsim.level.loader import MAX_FILE_BYTES, LevelSource, Loc
from stealthsim.level.schema import Expect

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
    #: Where each named thing comes in the file (the map 1, then layers and objects): the "line"
    #: of a :class:`TiledProblem`, so that problems sort in file order.
    order: dict[str, int] = field(default_factory=dict)

    def problem(self, loc: Loc, message: str) -> TiledProblem:
        """A problem about the item at ``loc``, naming the object it came from (or the map)."""
        top = tuple(loc)
        while top and top not in self.objects:
            top = top[:-1]
        where = self.objects.get(top, "map")
        line = self.order.setdefault(where, len(self.order) + 1)
        return TiledProblem(self.path, line, _object_message(message, top), 0, where)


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
            with open(path, "rb") as fh:
                raw = fh.read(MAX_FILE_BYTES + 1)  # bounded: a device has no size
        except OSError:
            return False
        if len(raw) > MAX_FILE_BYTES:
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


_TEMPLATE = (
    "uses an object template; templates are other files and are not read "
    "(detach it in Tiled: right click > Detach Template)"
)


def _layer_where(raw_layer: dict[str, Any], index: int) -> str:
    name = raw_layer.get("name")
    return f"layer {name!r}" if name else f"layer {index}"


def _object_where(obj_id: Any, name: Any, layer_where: str) -> str:
    named = f" {name!r}" if name else ""
    return f"object {obj_id}{named} ({layer_where})"


def _parse_layers(
    problems: _Problems,
    items: Sequence[Any],
    parse: Callable[[Any, str, Any], Any],
    errors: tuple[type[BaseException], ...],
    attrs: Callable[[Any], dict[str, Any]],
) -> list[Any]:
    """Each vetted layer through pytiled-parser's ``parse``; one it refuses is a problem.

    ``errors`` are what ``parse`` raises on a bad layer; ``attrs`` gives a layer's attributes
    (its name) for the problem's place. Raises all the problems at once, if any.
    """
    layers = []
    for i, item in enumerate(items):
        try:
            layers.append(parse(item, "utf-8", None))
        except errors as exc:
            problems.add(_layer_where(attrs(item), i), f"not a valid Tiled layer ({_why(exc)})")
    problems.raise_if_any()
    return layers


def _why(exc: BaseException) -> str:
    if isinstance(exc, KeyError):
        return f"missing {exc.args[0]!r}"
    return str(exc) or type(exc).__name__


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


def _object_message(message: str, loc: Loc) -> str:
    """A level problem's message about the item at ``loc``, worded for the object it came from."""
    return _strip_item(message.replace("no 'name' key", "no 'name' map property"), loc)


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
