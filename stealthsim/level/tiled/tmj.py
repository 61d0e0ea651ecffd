"""Reading a Tiled JSON map (``.tmj``/``.json``): vetted, then parsed into typed layers.

The JSON is decoded with the standard library, its header checked by
:func:`~stealthsim.level.tiled.vet._header`, and every tile layer and object vetted (no object
templates, tile data of the map's size, bounded decompression) before ``pytiled-parser``'s JSON
layer parser sees it; problems name the layer or object, and all of a map's come together.
"""

from __future__ import annotations

import json
import math
from typing import Any

from stealthsim.level.loader import MAX_DEPTH, MAX_DIGITS
from stealthsim.level.tiled.common import (
    _TEMPLATE,
    _fatal,
    _Header,
    _is_map_dict,
    _is_number,
    _layer_where,
    _object_where,
    _parse_layers,
    _Problems,
    _tiled_kind,
    _why,
)
from stealthsim.level.tiled.vet import _header, _vet_tiles


def _read_json(path: str, raw: bytes) -> tuple[_Header, list[Any]]:
    """Vet and parse a Tiled JSON map: its header, then its layers through pytiled-parser."""
    from pytiled_parser.parsers.json import layer as json_layer
    from pytiled_parser.parsers.json import properties as json_properties

    try:
        data = json.loads(
            raw, parse_int=_json_int, parse_float=_json_float, parse_constant=_json_constant
        )
    except UnicodeDecodeError:
        raise _fatal(path, "not UTF-8 text") from None
    except json.JSONDecodeError as exc:
        raise _fatal(path, f"invalid JSON (line {exc.lineno}): {exc.msg}") from None
    except _NumberError as exc:
        raise _fatal(path, f"invalid JSON: {exc}") from None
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
    # RuntimeError: a layer type pytiled-parser does not know ("type": "weird")
    errors = (KeyError, TypeError, ValueError, AttributeError, AssertionError, RuntimeError)
    return header, _parse_layers(problems, raw_layers, json_layer.parse, errors, lambda d: d)


class _NumberError(ValueError):
    """A number in a map that no level can hold (too many digits, infinite, not a number)."""


def _json_int(text: str) -> int:
    if len(text) > MAX_DIGITS:  # Python converts at most 4,300 digits from text
        raise _NumberError(f"a number of more than {MAX_DIGITS:,} digits ({text[:12]}...)")
    return int(text)


def _json_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise _NumberError(f"number {text[:20]} is too large")
    return value


def _json_constant(text: str) -> float:
    raise _NumberError(f"{text} is not a number a map can hold")


def _vet_json_layers(
    problems: _Problems, raw_layers: list[Any], header: _Header, depth: int = 0
) -> None:
    """Refuse what pytiled-parser would follow or inflate: templates, oversized tile data."""
    for i, raw_layer in enumerate(raw_layers):
        if not isinstance(raw_layer, dict):
            problems.add(f"layer {i}", "not a layer (an object was expected)")
            continue
        where = _layer_where(raw_layer, i)
        kind = raw_layer.get("type")
        if kind == "group":
            if depth >= MAX_DEPTH:
                problems.add(where, f"layer groups nested deeper than {MAX_DEPTH} levels")
                continue
            inner = raw_layer.get("layers") or []
            if not isinstance(inner, list):
                problems.add(where, f"layers must be a list, got {_tiled_kind(inner)}")
                continue
            _vet_json_layers(problems, inner, header, depth + 1)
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
            objects = raw_layer.get("objects") or []
            if not isinstance(objects, list):
                problems.add(where, f"objects must be a list, got {_tiled_kind(objects)}")
                continue
            for obj in objects:
                if not isinstance(obj, dict):
                    continue
                if obj.get("template"):
                    problems.add(_object_where(obj.get("id"), obj.get("name"), where), _TEMPLATE)
                message = _object_numbers(obj)
                if message:
                    problems.add(_object_where(obj.get("id"), obj.get("name"), where), message)


def _object_numbers(obj: dict[str, Any]) -> str | None:
    """Why an object's position, size, rotation or points are not numbers (JSON holds anything)."""
    for key in ("x", "y", "width", "height", "rotation"):
        if key in obj and not _is_number(obj[key]):
            return f"{key} must be a number, got {_tiled_kind(obj[key])}"
    for key in ("polygon", "polyline"):
        points = obj.get(key)
        if points is not None and not (
            isinstance(points, list)
            and all(
                isinstance(p, dict) and _is_number(p.get("x")) and _is_number(p.get("y"))
                for p in points
            )
        ):
            return f"{key} must be a list of points, each with a number x and y"
    return None
