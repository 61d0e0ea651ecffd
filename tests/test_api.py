"""The Python library under the CLI (issue 19): the calls, the model cache, what save() writes."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import FIG6, REPO, TINY_HALL

import stealthsim
from stealthsim.api import training

#: The smallest training that still trains: one seed, a few epochs.
TINY = {"seeds": 1, "epochs": 5}


@pytest.fixture
def hall(write_level) -> Path:
    return write_level(TINY_HALL, "tiny-hall.yaml")


def test_the_calls_are_re_exported_from_stealthsim() -> None:
    from stealthsim import batch, compare, load_world, reproduce, simulate, solve, train
    from stealthsim import write_report as report

    assert callable(batch) and batch is stealthsim.batch  # the batch package is the call
    assert stealthsim.batch.run_batch is not None  # ... and still the package
    for call in (compare, load_world, reproduce, simulate, solve, train, report):
        assert call.__module__.startswith("stealthsim.")
        assert "Parameters" in (call.__doc__ or ""), call.__name__
    with pytest.raises(AttributeError):
        stealthsim.no_such_call  # noqa: B018


def test_import_stealthsim_stays_light() -> None:
    code = "import sys, stealthsim; print(sorted(m for m in sys.modules if 'numba' in m))"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
    )
    assert done.stdout.strip() == "[]"


def test_compare_refuses_contradicting_options() -> None:
    with pytest.raises(stealthsim.StealthsimError, match="either --model or --train"):
        stealthsim.compare(FIG6, ["qcon"], model="m.npz", train=[FIG6])
    with pytest.raises(stealthsim.StealthsimError, match="unknown method"):
        stealthsim.compare(FIG6, ["nope"])
    world = stealthsim.load_world(FIG6)
    with pytest.raises(stealthsim.StealthsimError, match="needs out=DIR"):
        stealthsim.compare(world, ["qcon"], runs=1, **TINY)


def _entries(cache: Path) -> list[Path]:
    return sorted(p for p in cache.iterdir() if not p.name.startswith("."))


def test_a_damaged_cached_model_is_a_miss_and_is_trained_again(hall: Path, tmp_path) -> None:
    cache = tmp_path / "cache"
    assert training.train_cached([hall], tmp_path / "a", cache=cache, **TINY) is False
    (entry,) = _entries(cache)
    good = (entry / "model.npz").read_bytes()
    assert training.train_cached([hall], tmp_path / "b", cache=cache, **TINY) is True
    (entry / "model.npz").write_bytes(good[: len(good) // 2])  # a truncated file
    assert training.train_cached([hall], tmp_path / "c", cache=cache, **TINY) is False
    assert (entry / "model.npz").read_bytes() == good  # rebuilt: the same seed, the same model
    assert (tmp_path / "c" / "model.npz").read_bytes() == good
    assert training.train_cached([hall], tmp_path / "d", cache=cache, **TINY) is True


def test_leftovers_of_a_killed_training_are_removed(hall: Path, tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)  # fmt: skip
    killed = cache / f".training-{int(dead.stdout)}-abc"
    older = cache / ".training-xyz"  # no pid in the name
    running = cache / f".training-{os.getpid()}-def"  # this process: still training
    for folder in (killed, older, running):
        (folder / "seed-0").mkdir(parents=True)
    training.train_cached([hall], tmp_path / "a", cache=cache, **TINY)
    assert not killed.exists() and not older.exists()
    assert running.exists()
    assert len(_entries(cache)) == 1


def test_the_cache_key_covers_the_training_code() -> None:
    from stealthsim.batch.cache import code_fingerprint

    # the fingerprint skips cli/ only: the code that trains and caches lives outside it
    for fn in (training.train, training.train_cached, stealthsim.compare):
        assert "/cli/" not in fn.__code__.co_filename.replace(os.sep, "/")
    assert len(code_fingerprint()) == 64


def test_train_checks_a_resume_before_training(hall: Path, tmp_path: Path) -> None:
    messages: list[dict] = []
    stealthsim.train([hall], tmp_path / "run", seeds=1, epochs=3, progress=messages.append)
    assert messages[0]["event"] == "start" and messages[-1]["event"] == "seed_done"
    checkpoint = tmp_path / "run" / "checkpoint.npz"
    with pytest.raises(stealthsim.StealthsimError, match="cannot shorten it"):
        stealthsim.train([hall], tmp_path / "run", resume=checkpoint, epochs=2)
    with pytest.raises(stealthsim.StealthsimError, match="trained with hidden 59, not 7"):
        stealthsim.train([hall], tmp_path / "run", resume=checkpoint, hidden=7)
    summaries = stealthsim.simulate(tmp_path / "run", [hall], tmp_path / "sim", runs=2)
    assert summaries[0]["runs"] == 2
    assert (Path(summaries[0]["folder"]) / "summary.json").is_file()


def test_simulate_without_a_model_replays_the_shipped_model(hall: Path, tmp_path: Path) -> None:
    from stealthsim.agent.shipped import shipped_files
    from stealthsim.api.simulation import split_model_and_levels

    messages: list[dict] = []
    (summary,) = stealthsim.simulate(levels=[hall], runs=2, progress=messages.append)
    assert summary["model"] == "shipped" and summary["success"]["seeds"] == 2
    assert messages[0] == {"event": "models", "model": None, "models": shipped_files()}
    per_file = [stealthsim.simulate(f, [hall], runs=2)[0] for f in shipped_files()]
    assert summary["success"]["per_seed"] == [s["success_rate"] for s in per_file]
    with pytest.raises(stealthsim.StealthsimError, match="at least one level"):
        stealthsim.simulate(None, [])
    # the command line's [MODEL] LEVEL...: a level first means no model
    assert split_model_and_levels([hall, hall]) == (None, [hall, hall])
    first = shipped_files()[0]
    assert split_model_and_levels([first, hall]) == (first, [hall])
    assert split_model_and_levels([hall], model=first) == (first, [hall])


def test_every_public_call_has_a_numpydoc_docstring() -> None:
    import inspect

    import stealthsim.api as api

    modules = {getattr(api, n).__module__ for n in api.__all__} - {"stealthsim.report"}
    checked = 0
    for module in map(sys.modules.get, sorted(modules)):
        for name in module.__all__:
            fn = getattr(module, name)
            if not inspect.isfunction(fn):
                continue
            doc = inspect.getdoc(fn) or ""
            takes = [p for p in inspect.signature(fn).parameters if p not in ("self",)]
            assert not takes or "Parameters\n----------" in doc, f"{module.__name__}.{name}"
            assert "Returns\n-------" in doc, f"{module.__name__}.{name}"
            checked += 1
    assert checked >= 15


def test_load_world_reads_every_level_format(tmp_path: Path) -> None:
    from conftest import LEVELS

    fig6 = stealthsim.load_world(FIG6)
    fig6.save(tmp_path / "fig6.npz")
    assert stealthsim.load_world(tmp_path / "fig6.npz").name == "fig6"
    assert stealthsim.load_world(LEVELS / "tiled" / "vault.tmj").name == "vault"
    assert stealthsim.load_world(str(LEVELS / "tiled" / "yard.tmx")).name == "yard"
    with pytest.raises(stealthsim.LevelError):
        stealthsim.load_world(LEVELS / "tiled" / "walls.tsx")
    assert (
        stealthsim.solve(tmp_path / "fig6.npz").optimal_steps
        == stealthsim.solve(fig6).optimal_steps
    )
