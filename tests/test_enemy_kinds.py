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


# -- a third kind: its entries alone, in the four places docs/architecture.md names --------------
TURRET = 2
TURRET_COLOR = "#1f78b4"


def _draw_turret(ax, world, e, pose, enemies_at, cones, markers) -> None:
    ax.plot([pose[0]], [pose[1]], marker="D", color=TURRET_COLOR, ls="", zorder=10)


@pytest.fixture
def turret_level(monkeypatch):
    """A turret (turns on the spot at a constant rate) added the way a newcomer would add it.

    Its model and a Level with a list of it stand for ``level/schema.py``, its name for
    ``constants.py``, and one entry in each table for ``world/enemies.py`` and
    ``render/kinds.py``; nothing else is touched.
    """
    from importlib import import_module

    from pydantic import Field

    from stealthsim.level import schema
    from stealthsim.render import kinds
    from stealthsim.world import enemies

    # the modules that read the drawings' table (``render.animate`` is also a function's name)
    readers = [import_module(f"stealthsim.{m}") for m in ("render.map", "render.animate")]
    readers += [kinds, import_module("stealthsim.interactive")]

    class Turret(schema._Model):
        at: schema.Point
        range_cells: schema.PositiveNumber = Field(4.0, alias="range")
        fov_deg: schema.FovDeg = Field(60.0, alias="fov")
        turn: schema.PositiveNumber = Field(30.0, description="Degrees per step.")

    class TurretLevel(schema.Level):
        turrets: list[Turret] = Field(default_factory=list)

    def poses(turret: Turret, times: np.ndarray) -> np.ndarray:
        out = np.empty((len(times), 3))
        out[:, 0], out[:, 1] = turret.at
        out[:, 2] = np.mod(turret.turn * times, 360.0)
        return out

    spec = enemies.EnemyKindSpec(
        code=TURRET,
        key="turrets",
        poses=poses,
        period=lambda u: enemies._period_of(360.0 / u.turn),
        places=lambda u: [(("at",), u.at, "at")],
        start=lambda u: (("at",), u.at, 0.0),
        sweep=lambda u: None,
        route=lambda u: (np.zeros((0, 2)), ""),
    )
    drawing = kinds.KindDrawing(
        code=TURRET,
        color=TURRET_COLOR,
        marker="D",
        draw=_draw_turret,
        legend=lambda: kinds.Line2D([], [], marker="D", color=TURRET_COLOR, label="turret"),
    )
    monkeypatch.setattr(enemies, "ENEMY_KIND_NAMES", (*enemies.ENEMY_KIND_NAMES, "turret"))
    monkeypatch.setattr(enemies, "KINDS", (*enemies.KINDS, spec))
    monkeypatch.setitem(enemies._BY_CODE, TURRET, spec)
    for module in readers:
        monkeypatch.setattr(module, "KIND_DRAWINGS", (*kinds.KIND_DRAWINGS, drawing))
    monkeypatch.setitem(kinds._BY_CODE, TURRET, drawing)

    def make(**turret: object) -> Level:
        return TurretLevel.model_validate(
            {
                "version": 1,
                "name": "turret",
                "size": [12, 8],
                "horizon": 24,
                "start": {"at": [0.5, 0.5]},
                "goal": {"at": [11.5, 7.5]},
                "cameras": [{"at": [6.5, 7.5], "heading": 270}],
                "guards": [{"path": [[2.5, 4.5], [9.5, 4.5]], "mode": "pingpong"}],
                "turrets": [{"at": [6.5, 2.5], "turn": 30, **turret}],
            }
        )

    return make


def test_a_third_kind_compiles_and_is_checked_from_its_entries_alone(turret_level):
    from stealthsim.level import LevelSource
    from stealthsim.world import compile_level
    from stealthsim.world.checks import check_level

    level = turret_level()
    world = compile_level(level, LevelSource("turret.yaml", None))  # the whole-level checks run
    assert world.enemy_kind.tolist() == [CAMERA, GUARD, TURRET]
    # the common period: the camera 1, the guard there and back 14, the turret 360 / 30 = 12
    assert world.period == 84 and world.horizon == 84
    assert world.enemies[:, 2, 2].tolist() == [30.0 * t % 360.0 for t in range(84)]
    # what it adds to what the others see: east of it at t = 0, west of it at t = 6
    base = compile_level(level.model_copy(update={"turrets": []}))
    added = world.fov[:24] & ~base.fov[:24]
    assert added[0, 2, 8] and added[6, 2, 4] and not added[0, 2, 4] and not added[6, 2, 8]
    assert (world.enemy_range[2], world.enemy_fov[2]) == (4.0, 60.0)
    far = turret_level(at=[20.5, 2.5])
    assert [p.message for p in check_level(far, LevelSource("turret.yaml", None))[0]] == [
        "turrets[0] at [20.5, 2.5] is outside the 12 x 8 map"
    ]


def test_a_third_kind_is_drawn_by_its_own_entry(turret_level, tmp_path):
    from stealthsim.world import compile_level

    world = compile_level(turret_level())
    for t in (None, 5):
        fig = render_level(world, t)
        labels = [text.get_text() for legend in fig.legends for text in legend.get_texts()]
        assert labels[-3:] == ["camera (cone / sweep)", "guard (route, direction)", "turret"]
    animate(world, tmp_path / "film.gif", t1=3)
    assert (tmp_path / "film.gif").stat().st_size > 0
    assert page_data(world, {})["kinds"][str(TURRET)] == {"color": TURRET_COLOR, "marker": "D"}
