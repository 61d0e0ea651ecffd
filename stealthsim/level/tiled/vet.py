"""The checks every map passes before pytiled-parser decodes a tile: map header and tile data.

Both formats come through here. :func:`_header` checks the map-wide settings (orthogonal, finite,
a whole number of tiles of positive pixel size) and refuses a declared size beyond the memory
limit of a YAML level before any tile is decoded; :func:`_vet_tiles` checks that a tile layer is
the map's size and inflates compressed tile data with a bound, so a small file cannot expand to
gigabytes later in ``pytiled-parser``.
"""

from __future__ import annotations

import base64
import binascii
import zlib
from typing import Any

from stealthsim.errors import LevelError
from stealthsim.level.limits import size_problem
from stealthsim.level.loader import LevelSource
from stealthsim.level.schema import Level
from stealthsim.level.tiled.common import TiledProblem, _Header, _Problems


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
        if len(unpacked) <= limit:
            # exactly one stream, whole: the map's reader inflates the data again without a
            # bound, and would read on into a second gzip member (a bomb) or fail on junk
            if not inflater.eof:
                return "tile data's compressed stream is cut short"
            if inflater.unused_data:
                return (
                    f"tile data has {len(inflater.unused_data):,} bytes after its compressed "
                    "stream (one zlib or gzip stream, nothing after it)"
                )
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
