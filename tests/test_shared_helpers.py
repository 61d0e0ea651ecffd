"""The helpers two places share since the clone clean-up (issue 11), through both callers."""

from __future__ import annotations

import json

import pytest

from stealthsim.errors import LevelError
from stealthsim.level.loader import MAX_FILE_BYTES, read_capped, read_source
from stealthsim.level.tiled import read_map


def test_read_capped_messages(tmp_path):
    def error(message):
        return LevelError(str(tmp_path), 1, message)

    big = tmp_path / "big.yaml"
    big.write_bytes(b"#" * (MAX_FILE_BYTES + 1))
    with pytest.raises(LevelError, match="file too large for a map"):
        read_capped(big, "a map", error)
    with pytest.raises(LevelError, match="no such file"):
        read_capped(tmp_path / "missing.tmj", "a map", error)
    with pytest.raises(LevelError, match="cannot read: Is a directory"):
        read_capped(tmp_path, "a map", error)
    with pytest.raises(LevelError, match="is a folder, not a level file"):
        read_capped(tmp_path, "a level", error, folder="is a folder, not a level file")


def test_level_and_map_readers_keep_their_words(tmp_path):
    with pytest.raises(LevelError, match="is a folder, not a level file"):
        read_source(tmp_path)
    with pytest.raises(LevelError, match="cannot read: Is a directory"):
        read_map(tmp_path)


_HEADER = 'orientation="orthogonal" width="4" height="4" tilewidth="32" tileheight="32"'


def test_parse_layers_names_the_refused_layer(tmp_path):
    tmj = tmp_path / "m.tmj"
    tmj.write_text(
        json.dumps(
            {
                "type": "map",
                "orientation": "orthogonal",
                "width": 4,
                "height": 4,
                "tilewidth": 32,
                "tileheight": 32,
                "infinite": False,
                "layers": [{"type": "objectgroup", "name": "things", "objects": [{"id": 1}]}],
            }
        )
    )
    with pytest.raises(
        LevelError, match=r"layer 'things': not a valid Tiled layer \(missing 'x'\)"
    ):
        read_map(tmj)
    tmx = tmp_path / "m.tmx"
    tmx.write_text(
        f'<?xml version="1.0"?><map {_HEADER}>'
        '<objectgroup name="g"><object id="1" x="zz"/></objectgroup></map>'
    )
    with pytest.raises(LevelError, match="layer 'g': not a valid Tiled layer"):
        read_map(tmx)
