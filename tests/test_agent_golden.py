"""Golden hashes: a tiny training run per preset gives the same model.npz bytes on every machine.

The kernels avoid fastmath (no machine-dependent reassociation), sum with a fixed lane layout and
store model.npz members without compression, so the bytes depend only on the seed, the levels and
the options. These hashes are checked on every developer machine and in CI: a mismatch means a
change of the numbers (then update the hash in the same commit and say why) or a machine that
computes differently (a bug to report).
"""

from __future__ import annotations

import hashlib
import textwrap

import pytest

import stealthsim
from stealthsim.agent import QconModel, simulate, train
from stealthsim.agent.presets import PRESETS, preset_config

#: A small room with a sweeping camera, a patrolling guard and a static camera: every input group
#: of the player preset is exercised.
LEVEL = """
version: 1
name: golden
size: [14, 10]
horizon: 48
start: {at: [0.5, 0.5], heading: east}
goal: {at: [12.5, 8.5], radius: 1.0}
walls:
  - rect: [4, 3, 2, 5]
  - rect: [9, 0, 1, 6]
cameras:
  - at: [7.5, 9.5]
    range: 3
    fov: 60
    sweep: {from: 200, to: 340, period: 24}
  - at: [13.5, 4.5]
    range: 2
    fov: 60
    heading: 180
guards:
  - path: [[1.5, 8.5], [7.5, 8.5], [7.5, 1.5]]
    speed: 0.5
    mode: pingpong
    range: 3
    fov: 90
"""

GOLDEN = {
    "paper": "3c1eca1ce6ca6514f71ae293ba57ad4dad9139cb7ed68c22f2f8be432adb6fff",
    "player": "e4ddb28a4849cfd48dfd358f62f722360ca2c1c0facf607b667118d588b46739",
}


def tiny_run(preset: str, tmp_path) -> tuple[str, QconModel, object]:
    path = tmp_path / "golden.yaml"
    path.write_text(textwrap.dedent(LEVEL).lstrip(), encoding="utf-8")
    world = stealthsim.load_level(path)
    model = train([world], preset_config(preset, epochs=25, time_samples=120, seed=7))
    out = tmp_path / f"{preset}.npz"
    model.save(out)
    return hashlib.sha256(out.read_bytes()).hexdigest(), model, world


@pytest.mark.parametrize("preset", PRESETS)
def test_tiny_training_run_has_its_golden_hash(preset, tmp_path):
    digest, model, world = tiny_run(preset, tmp_path)
    assert model.config.preset == preset
    assert digest == GOLDEN[preset], (
        f"model.npz of the tiny {preset} run changed: {digest} (was {GOLDEN[preset]})"
    )


def test_the_same_seed_gives_the_same_trajectory(tmp_path):
    _, model, world = tiny_run("player", tmp_path)
    _, again, _ = tiny_run("player", tmp_path)
    a = simulate(model, world, runs=4)
    b = simulate(again, world, runs=4)
    for ta, tb in zip(a, b, strict=True):
        assert ta.actions == tb.actions and (ta.points == tb.points).all()


def test_another_instruction_set_gives_the_same_bytes(tmp_path):
    # The machine check the golden hashes stand for, in one process: recompile every kernel
    # for generic x86-64 (no AVX, another vector width and no FMA) and train again.
    import os
    import subprocess
    import sys
    from pathlib import Path

    if os.uname().machine not in ("x86_64", "AMD64"):
        pytest.skip("the golden hashes are for x86-64")
    here = Path(__file__).parent
    code = (
        "import sys, pathlib; sys.path.insert(0, sys.argv[1]);"
        "import test_agent_golden as g;"
        "print(' '.join(g.tiny_run(p, pathlib.Path(sys.argv[2]))[0] for p in ('paper', 'player')))"
    )
    env = dict(os.environ, NUMBA_CPU_NAME="generic", NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    done = subprocess.run(
        [sys.executable, "-c", code, str(here), str(tmp_path)],
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == [GOLDEN["paper"], GOLDEN["player"]]
