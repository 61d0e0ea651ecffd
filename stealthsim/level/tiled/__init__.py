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

The package splits by job: :mod:`~stealthsim.level.tiled.common` (the contract's constants,
problems and sources), :mod:`~stealthsim.level.tiled.vet` (header and tile-data checks),
:mod:`~stealthsim.level.tiled.tmj` and :mod:`~stealthsim.level.tiled.tmx` (the two file formats),
:mod:`~stealthsim.level.tiled.read` (map to level data) and :mod:`~stealthsim.level.tiled.write`
(level to map, and the YAML of an import).
"""

from __future__ import annotations

from stealthsim.level.tiled.common import (
    CLASSES,
    DECIMALS,
    DEFAULT_TILE_PX,
    MAP_PROPERTIES,
    PROPERTIES,
    TILED_SUFFIXES,
    TILED_VERSION,
    TiledProblem,
    TiledSource,
    is_tiled_file,
)
from stealthsim.level.tiled.read import read_map
from stealthsim.level.tiled.write import level_to_map, level_yaml, map_json

__all__ = [
    "CLASSES",
    "DECIMALS",
    "DEFAULT_TILE_PX",
    "MAP_PROPERTIES",
    "PROPERTIES",
    "TILED_SUFFIXES",
    "TILED_VERSION",
    "TiledProblem",
    "TiledSource",
    "is_tiled_file",
    "level_to_map",
    "level_yaml",
    "map_json",
    "read_map",
]
