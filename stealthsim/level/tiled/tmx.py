"""Reading a Tiled TMX map (``.tmx``) safely: defusedxml, vetting, then typed layers.

TMX is XML from an untrusted pull request, so it is parsed by :mod:`defusedxml` (entities and
external entities are refused, not expanded); the ``<map>`` element's header is checked by
:func:`~stealthsim.level.tiled.vet._header`, and every layer's CSV or Base64 tile data and every
object are vetted (no templates, no XML ``<tile>`` data, bounded decompression) before
``pytiled-parser``'s TMX layer parser turns the elements into the same typed layers as JSON.
"""

from __future__ import annotations

import math
from typing import Any

from stealthsim.level.loader import MAX_DEPTH
from stealthsim.level.tiled.common import (
    _TEMPLATE,
    _fatal,
    _Header,
    _layer_where,
    _object_where,
    _parse_layers,
    _Problems,
    _why,
)
from stealthsim.level.tiled.vet import _header, _vet_tiles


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
    except LookupError as exc:  # <?xml encoding="..."?> names an encoding Python does not know
        raise _fatal(path, f"invalid XML: {exc}") from None
    if root.tag != "map":
        raise _fatal(path, f"not a Tiled map (the root element is <{root.tag}>, not <map>)")
    props_element = root.find("./properties")
    try:
        props = tmx_properties.parse(props_element) if props_element is not None else {}
    except (KeyError, ValueError, OverflowError) as exc:  # type="int" value="inf"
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
    # IndexError: a polygon's or polyline's point without a y ("0,0 16"); OverflowError: an
    # int property of value "inf" or "1e400"
    errors = (
        KeyError,
        TypeError,
        ValueError,
        AttributeError,
        RuntimeError,
        IndexError,
        OverflowError,
    )
    return header, _parse_layers(
        problems, elements, tmx_layer.parse, errors, lambda e: dict(e.attrib)
    )


def _tmx_number(path: str, attrs: Any, key: str) -> float | None:
    value = attrs.get(key)
    if value is None:
        return None
    try:
        number = float(value)
    except ValueError:
        raise _fatal(path, f"invalid map: {key}={value!r} is not a number") from None
    if not math.isfinite(number):  # "inf", or thousands of digits
        raise _fatal(path, f"invalid map: {key}={value[:20]!r} is not a finite number") from None
    return int(number) if number.is_integer() else number


def _vet_tmx_layers(
    problems: _Problems, elements: list[Any], header: _Header, depth: int = 0
) -> None:
    for i, element in enumerate(elements):
        where = _layer_where(dict(element.attrib), i)
        if element.tag == "group":
            if depth >= MAX_DEPTH:
                problems.add(where, f"layer groups nested deeper than {MAX_DEPTH} levels")
                continue
            children = [e for e in element if e.tag in ("layer", "objectgroup", "group")]
            _vet_tmx_layers(problems, children, header, depth + 1)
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
