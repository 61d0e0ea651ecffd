"""Enemy kinds: one entry per kind in the World's table and in the drawings, looked up by code.

A kind code nobody knows (a third kind added to the enum but not to the tables, or a damaged
world file) must be refused wherever it turns up, never drawn as some other kind.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import TRAIN

from stealthsim.constants import CAMERA, GUARD, EnemyKind
from stealthsim.errors import StealthsimError
from stealthsim.interactive import page_data
from stealthsim.level.schema import Level
from stealthsim.render import animate, render_level
from stealthsim.render.kinds import KIND_DRAWINGS, kind_drawing
from stealthsim.world import load_world
from stealthsim.world.enemies import KINDS, enemy_kind, level_enemies
from stealthsim.world.world import World

UNKNOWN = 7


@pytest.fixture(scope="module")
def world() -> World:
    """A shipped level with a sweeping camera and guards."""
    w = load_world(next(p for p in TRAIN if "t6-" in p.name))
    assert set(w.enemy_kind.tolist()) == {CAMERA, GUARD}
    return w


def _with_unknown_kind(world: World) -> World:
    kinds = world.enemy_kind.copy()
    kinds[-1] = UNKNOWN
    return dataclasses.replace(world, enemy_kind=kinds)


def test_every_kind_code_has_one_world_entry_and_one_drawing():
    codes = sorted(int(k) for k in EnemyKind)
    assert sorted(k.code for k in KINDS) == codes
    assert sorted(d.code for d in KIND_DRAWINGS) == codes
    assert [k.name for k in KINDS] == [k.label for k in EnemyKind]
    assert {k.key for k in KINDS} <= set(Level.model_fields)


def test_the_world_lists_enemies_kind_by_kind_from_the_table(world):
    level = world.level
    assert [(k.code, i) for k, i, _ in level_enemies(level)] == [
        (CAMERA, i) for i in range(len(level.cameras))
    ] + [(GUARD, i) for i in range(len(level.guards))]
    assert world.enemy_kind.tolist() == [k.code for k, _, _ in level_enemies(level)]
    assert enemy_kind(GUARD).key == "guards"


def test_an_unknown_kind_code_is_refused_by_both_tables():
    with pytest.raises(ValueError, match="unknown enemy kind 7: the kinds are 0 .camera., 1"):
        enemy_kind(UNKNOWN)
    with pytest.raises(ValueError, match="enemy kind 7 has no drawing"):
        kind_drawing(UNKNOWN)


@pytest.mark.parametrize("t", [None, 3])
def test_an_unknown_kind_is_never_drawn_as_a_guard_on_the_map(world, t):
    render_level(world, t)  # the real kinds draw
    with pytest.raises(ValueError, match="enemy kind 7 has no drawing"):
        render_level(_with_unknown_kind(world), t)


def test_an_unknown_kind_is_never_animated_as_a_guard(world, tmp_path):
    with pytest.raises(ValueError, match="enemy kind 7 has no drawing"):
        animate(_with_unknown_kind(world), tmp_path / "film.gif", t1=2)
    assert not (tmp_path / "film.gif").exists()


def test_the_viewer_draws_each_kind_from_the_same_table(world):
    data = page_data(world, {})
    looks = {int(code): look for code, look in data["kinds"].items()}
    assert looks == {d.code: {"color": d.color, "marker": d.marker} for d in KIND_DRAWINGS}
    assert looks[CAMERA] != looks[GUARD]
    with pytest.raises(ValueError, match="enemy kind 7 has no drawing"):
        page_data(_with_unknown_kind(world), {})


def test_a_world_file_with_an_unknown_kind_is_a_user_error(world, tmp_path, cli):
    path = tmp_path / "odd.npz"
    _with_unknown_kind(world).save(path)
    with pytest.raises(StealthsimError, match="unknown enemy kind 7"):
        World.load(path)
    code, _, err = cli("render", path, "-o", tmp_path / "odd.png")
    assert code == 2 and "unknown enemy kind 7" in err and "Traceback" not in err
    assert not (tmp_path / "odd.png").exists()


def test_a_world_file_round_trips_its_kinds(world, tmp_path):
    world.save(tmp_path / "w.npz")
    assert np.array_equal(World.load(tmp_path / "w.npz").enemy_kind, world.enemy_kind)
