"""The shipped first-time QCON model: pinned bytes, one-line errors, the default of compare."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import pytest

from stealthsim.agent import QconModel
from stealthsim.agent import shipped as shipped_mod
from stealthsim.agent.shipped import SHIPPED, SHIPPED_DIR, shipped_files, shipped_model
from stealthsim.errors import StealthsimError

#: The golden sha256 of every shipped file: a new model changes this table and shipped.SHIPPED.
GOLDEN = {
    "firsttime-0.npz": "cd5f3901cafbed5e1a3d213cc826fe27a0e2eed19e0d2e5eb2f04c57154a04b1",
    "firsttime-1.npz": "dfe828e68c0c03d757312b2aa625fae86e0ad7cfd679a44064185026fb22410f",
}


def test_the_shipped_files_are_the_golden_ones_and_small():
    assert SHIPPED == GOLDEN
    for name, digest in GOLDEN.items():
        data = (SHIPPED_DIR / name).read_bytes()
        assert hashlib.sha256(data).hexdigest() == digest
        assert len(data) < 400_000  # package data stays small


def test_shipped_model_is_one_player_model_per_seed():
    models = shipped_model()
    assert len(models) == len(GOLDEN)
    assert [m.config.seed for m in models] == sorted({m.config.seed for m in models})
    assert all(isinstance(m, QconModel) and m.config.preset == "player" for m in models)
    # the same networks as reading the file directly
    direct = QconModel.load(SHIPPED_DIR / "firsttime-0.npz")
    assert (direct.w_in == models[0].w_in).all()


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "models"
    shutil.copytree(SHIPPED_DIR, folder)
    return folder


def test_is_shipped_tells_the_shipped_model_by_content(tmp_path):
    from stealthsim.agent.shipped import is_shipped

    first = shipped_model()[0]
    copy = tmp_path / "model.npz"
    first.save(copy)
    assert is_shipped(first) and is_shipped(QconModel.load(copy))  # a copy is still it
    other = QconModel.load(copy)
    other.info = {**other.info, "epochs_done": 1}  # e.g. practised further: another model
    assert not is_shipped(other)


def test_a_damaged_shipped_model_is_one_line(tmp_path):
    folder = _copy(tmp_path)
    path = folder / "firsttime-1.npz"
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(StealthsimError, match="firsttime-1.npz is damaged") as info:
        shipped_model(folder)
    assert "\n" not in str(info.value)


def test_a_missing_shipped_model_is_one_line(tmp_path):
    folder = _copy(tmp_path)
    (folder / "firsttime-0.npz").unlink()
    with pytest.raises(StealthsimError, match="firsttime-0.npz is missing"):
        shipped_files(folder)


def test_a_shipped_model_of_another_preset_or_version_is_one_line(tmp_path, monkeypatch):
    folder = _copy(tmp_path)
    model = QconModel.load(folder / "firsttime-0.npz")
    model.config = type(model.config)(**{**model.config.__dict__, "preset": "paper"})
    model.save(folder / "firsttime-0.npz")
    digest = hashlib.sha256((folder / "firsttime-0.npz").read_bytes()).hexdigest()
    monkeypatch.setitem(shipped_mod.SHIPPED, "firsttime-0.npz", digest)  # a consistent install
    with pytest.raises(StealthsimError, match="'paper' preset"):
        shipped_model(folder)
    arrays = dict(QconModel.load(folder / "firsttime-1.npz").arrays())
    meta = json.loads(str(arrays["meta"]))
    meta["version"] = 999
    import numpy as np

    from stealthsim.agent.qcon import write_npz

    arrays["meta"] = np.array(json.dumps(meta, sort_keys=True))
    write_npz(folder / "firsttime-1.npz", arrays)
    digest = hashlib.sha256((folder / "firsttime-1.npz").read_bytes()).hexdigest()
    monkeypatch.setitem(shipped_mod.SHIPPED, "firsttime-0.npz", GOLDEN["firsttime-0.npz"])
    monkeypatch.setitem(shipped_mod.SHIPPED, "firsttime-1.npz", digest)
    shutil.copyfile(SHIPPED_DIR / "firsttime-0.npz", folder / "firsttime-0.npz")
    with pytest.raises(StealthsimError, match="format 999 is not supported"):
        shipped_model(folder)


TINY = """
version: 1
name: tiny-room
size: [10, 6]
horizon: 60
start: {at: [1.5, 1.5], heading: east}
goal: {at: [8.5, 4.5], radius: 0.5}
walls:
  - rect: [0, 0, 10, 1]
"""


def test_compare_without_model_replays_the_shipped_model(tmp_path, write_level, cli):
    level = write_level(TINY)
    out = tmp_path / "cmp"
    code, _, stderr = cli("compare", level, "--runs", "2", "--no-plot", "--out", out)
    assert code == 0, stderr
    qcon = json.loads((out / "compare.json").read_text())["methods"]["qcon"]
    assert qcon["model"] == "shipped" and "trained_on" not in qcon
    assert sorted({t["seed"] for t in qcon["trajectories"]}) == [
        m.config.seed for m in shipped_model()
    ]
    assert not (out / "agent").exists()  # nothing was trained


def test_compare_with_a_damaged_shipped_model_exits_2_in_one_line(
    tmp_path, write_level, cli, monkeypatch
):
    folder = _copy(tmp_path)
    (folder / "firsttime-0.npz").write_bytes(b"not a model")
    monkeypatch.setattr(shipped_mod, "SHIPPED_DIR", folder)
    level = write_level(TINY)
    code, stdout, stderr = cli("compare", level, "--no-plot", "--out", tmp_path / "cmp")
    assert code == 2
    assert "Traceback" not in stderr and len(stderr.strip().splitlines()) == 1
    assert "firsttime-0.npz is damaged" in stderr


def test_batch_methods_qcon_without_model_uses_the_shipped_model(tmp_path, write_level, cli):
    level = write_level(TINY)
    out = tmp_path / "b.json"
    code, _, stderr = cli("batch", level, "--methods", "qcon", "--runs", "2", "-o", out)
    assert code == 0, stderr
    assert "qcon" in out.read_text()
