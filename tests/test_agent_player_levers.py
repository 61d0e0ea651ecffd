"""Two measured levers of the player preset that are off in both presets (docs/agent.md).

* Patience: steps since the agent last got closer to the goal than ever before. A plain-Python
  reference of the documented bins (0, 1 .. P/4 - 1, P/4 .. P - 1, >= P) against
  :func:`stealthsim.agent.sensors.encode_state` along hand-made walks, and the memory row's reset.
* The enemy's position soon: each slot's extra sector x band of the enemy ``ahead`` steps later,
  against the documented meaning.
* A model with both off stores no trace of them (the golden bytes are unchanged).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stealthsim.agent.presets import preset_config
from stealthsim.agent.qcon import QconModel
from stealthsim.agent.sensors import (
    BAND_EDGES,
    NEVER_SEEN,
    encode_state,
    level_sensors,
    new_memory,
    spec_names,
)
from stealthsim.world.timing import frame_index as time_index


def reference_bins(dists: list[int], patience: int) -> list[int]:
    """The bin at each step of a walk with walking distances ``dists`` (entered at step 0)."""
    out, best, since = [], None, 0
    for t, d in enumerate(dists):
        if best is None or (d >= 0 and d < best):
            best, since = d, t
        wait = t - since
        quarter = max(2, patience // 4)
        out.append(0 if wait == 0 else 1 if wait < quarter else 2 if wait < patience else 3)
    return out


def walk_bins(world, config, cells):
    sensors = level_sensors(world, config)
    names = spec_names(config.view, config.spec())
    first = names.index("patience_0")
    mem = new_memory(world.n_enemies)
    idx = np.zeros(config.inputs, np.int32)
    bins = []
    for t, (x, y) in enumerate(cells):
        n = encode_state(sensors, t, x, y, 0, mem, idx)
        hits = [int(i) - first for i in idx[:n] if first <= i < first + 4]
        assert len(hits) == 1, hits
        bins.append(hits[0])
    return bins, sensors[7], mem


@pytest.mark.parametrize("patience", [4, 16])
def test_patience_bins_follow_the_reference(fig9, patience):
    cfg = preset_config("player", patience=patience)
    assert cfg.inputs == preset_config("player").inputs + 4
    sx, sy = int(fig9.start[0]), int(fig9.start[1])
    dist = level_sensors(fig9, cfg).dist
    # wait 20 steps, one step closer, back off, wait, come back, then closer again
    closer = min(
        ((sx + dx, sy + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))),
        key=lambda c: dist[c[1], c[0]] if dist[c[1], c[0]] >= 0 else 10**9,
    )
    assert dist[closer[1], closer[0]] < dist[sy, sx]
    cells = [(sx, sy)] * 20 + [closer] + [(sx, sy)] * 6 + [closer] * 14
    bins, dist, _ = walk_bins(fig9, cfg, cells)
    assert bins == reference_bins([int(dist[y, x]) for x, y in cells], patience)
    assert bins[0] == 0 and bins[19] == 3 and bins[20] == 0


def test_a_memory_row_marked_never_seen_starts_again(fig9):
    cfg = preset_config("player", patience=16)
    sx, sy = int(fig9.start[0]), int(fig9.start[1])
    bins, _, mem = walk_bins(fig9, cfg, [(sx, sy)] * 20)
    assert bins[-1] == 3
    mem[-1, 3] = NEVER_SEEN  # what the trainer does on a restart
    idx = np.zeros(cfg.inputs, np.int32)
    n = encode_state(level_sensors(fig9, cfg), 20, sx, sy, 0, mem, idx)
    assert spec_names(cfg.view, cfg.spec())[idx[n - 1]] == "patience_0"


def test_the_soon_position_is_where_the_enemy_will_be(fig9):
    cfg = preset_config("player", soon_position=True)
    assert cfg.inputs == preset_config("player").inputs + 2 * 32
    sensors = level_sensors(fig9, cfg)
    names = spec_names(cfg.view, cfg.spec())
    idx = np.zeros(cfg.inputs, np.int32)
    checked = 0
    for t in range(0, 200, 5):
        ex, ey, _ = fig9.enemies[time_index(t, fig9.horizon, fig9.period), 0]
        for dx in (-5, -2, 2, 5):
            x, y = int(ex) + dx, int(ey)
            if not (0 <= x < fig9.walls.shape[1]) or fig9.walls[y, x]:
                continue
            n = encode_state(sensors, t, x, y, 0, new_memory(fig9.n_enemies), idx)
            got = [names[i] for i in idx[:n] if names[i].startswith("enemy0_")]
            assert np.all(np.diff(idx[:n]) > 0)
            if "enemy0_none" in got:
                continue
            slot = [g for g in got if "_dir" in g and "soon" not in g][0]
            soon = [g for g in got if g.startswith("enemy0_soon_dir")]
            # the nearest enemy in sight is slot 0: find it among the enemies by its sector/band
            for e in range(fig9.n_enemies):
                px, py = x + 0.5, y + 0.5
                ex, ey, _ = fig9.enemies[time_index(t, fig9.horizon, fig9.period), e]
                sx, sy, _ = fig9.enemies[time_index(t + cfg.ahead, fig9.horizon, fig9.period), e]
                want = f"enemy0_soon_{sector_band(px, py, sx, sy)}"
                if f"enemy0_{sector_band(px, py, ex, ey)}" == slot and soon == [want]:
                    checked += 1
                    break
            else:
                raise AssertionError(f"t {t} cell {x, y}: {got}")
    assert checked >= 5


def sector_band(px, py, ex, ey):
    """``dir<sector>_band<band>`` of a point seen from (px, py) facing east (heading 0)."""
    d = math.hypot(ex - px, ey - py)
    band = sum(d >= edge for edge in BAND_EDGES)
    bearing = math.degrees(math.atan2(ey - py, ex - px))
    return f"dir{int(((bearing + 22.5) % 360) // 45) % 8}_band{band}"


def test_levers_off_are_not_stored_and_load_back(tmp_path):
    for preset in ("paper", "player"):
        cfg = preset_config(preset)
        model = QconModel.initial(cfg, np.random.default_rng(0))
        assert '"patience"' not in str(model.arrays()["meta"])
        assert '"soon_position"' not in str(model.arrays()["meta"])
        model.save(tmp_path / "m.npz")
        assert QconModel.load(tmp_path / "m.npz").config.patience == 0
    cfg = preset_config("player", patience=16)
    model = QconModel.initial(cfg, np.random.default_rng(0))
    model.save(tmp_path / "p.npz")
    assert QconModel.load(tmp_path / "p.npz").config.patience == 16
