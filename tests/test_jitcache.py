"""numba's cache of the package's kernels is keyed by the whole package (stealthsim.jitcache)."""

from __future__ import annotations

import importlib
import os
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import numba
from conftest import REPO
from numba.core.caching import NullCache

import stealthsim
from stealthsim import jitcache


def _package_kernels():
    """Every numba dispatcher defined at module level in the package, by qualified name."""
    found = {}
    for info in pkgutil.walk_packages(stealthsim.__path__, "stealthsim."):
        if info.name.endswith("__main__"):
            continue
        try:
            module = importlib.import_module(info.name)
        except ImportError:  # an optional extra that is not installed
            continue
        for name, value in vars(module).items():
            if isinstance(value, numba.core.registry.CPUDispatcher):
                if value.py_func.__module__ == module.__name__ or name.startswith("_"):
                    found[f"{info.name}.{name}"] = value
    return found


def test_every_cached_kernel_of_the_package_is_stamped_with_the_package():
    kernels = _package_kernels()
    assert len(kernels) > 30  # the trainer, the sensors, the planners, the world's time rule
    cached = {n: k for n, k in kernels.items() if not isinstance(k._cache, NullCache)}
    assert set(cached) == set(kernels), "every kernel is declared cache=True"
    wrong = [
        n
        for n, k in cached.items()
        if not isinstance(k._cache._impl.locator, jitcache.PackageLocator)
    ]
    assert wrong == [], f"import stealthsim.jitcache before declaring these: {wrong}"
    stamp = kernels["stealthsim.world.timing.frame_index"]._cache._impl.locator.get_source_stamp()
    assert stamp[1] == jitcache.FINGERPRINT


def test_the_fingerprint_follows_every_python_file(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("X = 1\n")
    (pkg / "sub" / "b.py").write_text("Y = 2\n")
    (pkg / "notes.txt").write_text("not source\n")
    first = jitcache.fingerprint(pkg)
    assert jitcache.fingerprint(pkg) == first
    (pkg / "notes.txt").write_text("changed, but not source\n")
    assert jitcache.fingerprint(pkg) == first
    (pkg / "sub" / "b.py").write_text("Y = 3\n")
    assert jitcache.fingerprint(pkg) != first
    (pkg / "sub" / "b.py").write_text("Y = 2\n")
    assert jitcache.fingerprint(pkg) == first
    (pkg / "sub" / "b.py").rename(pkg / "b.py")  # same bytes, another module
    assert jitcache.fingerprint(pkg) != first
    moved = jitcache.fingerprint(pkg)
    (pkg / "odd.py").mkdir()  # a folder named like a module is no source, and no crash
    (pkg / "dangling.py").symlink_to(pkg / "missing")
    assert jitcache.fingerprint(pkg) == moved
    Path(os.fsdecode(bytes(pkg) + b"/\xffold.py")).write_text("Z = 1\n")  # not UTF-8
    assert jitcache.fingerprint(pkg) != moved


def test_outside_the_package_numba_chooses_the_locator(tmp_path):
    source = tmp_path / "elsewhere.py"
    source.write_text("def f():\n    return 1\n")
    namespace: dict = {}
    exec(compile(source.read_text(), str(source), "exec"), namespace)
    assert jitcache.PackageLocator.from_function(namespace["f"], str(source)) is None


def _run(root: Path, cache: Path, code: str) -> str:
    env = {**os.environ, "PYTHONPATH": str(root), "NUMBA_CACHE_DIR": str(cache)}
    env.pop("NUMBA_DISABLE_JIT", None)
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True, cwd=root
    )
    return out.stdout.strip()


def test_a_kernel_is_compiled_again_when_code_it_uses_from_another_file_changes(tmp_path):
    """``dynamics.step`` inlines ``constants.turn_left``: numba alone keys step's cache by
    dynamics.py, so after an edit of constants.py it went on loading the old machine code."""
    root = tmp_path / "copy"
    shutil.copytree(
        REPO / "stealthsim", root / "stealthsim", ignore=shutil.ignore_patterns("__pycache__")
    )
    cache = tmp_path / "numba-cache"
    code = (
        "import numpy as np; from stealthsim.agent import dynamics as d; "
        "z = np.zeros((3, 3), bool); f = np.zeros((2, 3, 3), bool); "
        "print(d.step(z, z, f, 2, 1, 0, 1, 1, 0, int(d.Action.LEFT))[2], "
        "len(d.step.stats.cache_hits))"
    )
    assert _run(root, cache, code) == "1 0"  # heading 0 turned left: compiled
    assert _run(root, cache, code) == "1 1"  # loaded from the cache
    constants = root / "stealthsim" / "constants.py"
    text = constants.read_text()
    assert "    return (heading + 1) % 4\n" in text
    constants.write_text(
        text.replace("    return (heading + 1) % 4\n", "    return (heading + 2) % 4\n")
    )
    assert _run(root, cache, code) == "2 0"  # compiled again from the new code
    assert _run(root, cache, code) == "2 1"


def test_a_kernel_numba_cannot_cache_still_runs_with_numbas_warning(tmp_path):
    """numba reads its locator's ``_py_file`` to warn about an uncachable kernel (one reading a
    non-contiguous global array): the package's locator answers for the one it wraps."""
    root = tmp_path / "copy"
    shutil.copytree(
        REPO / "stealthsim", root / "stealthsim", ignore=shutil.ignore_patterns("__pycache__")
    )
    (root / "stealthsim" / "zz_probe.py").write_text(
        "import numba as nb\n"
        "import numpy as np\n\n"
        "import stealthsim.jitcache  # noqa: F401\n\n"
        "_TABLE = np.arange(12.0).reshape(3, 4)[:, ::2]\n\n\n"
        "@nb.njit(cache=True)\n"
        "def probe(i):\n"
        "    return _TABLE[i, 1]\n"
    )
    env = {**os.environ, "PYTHONPATH": str(root), "NUMBA_CACHE_DIR": str(tmp_path / "nc")}
    code = "from stealthsim.zz_probe import probe; print(probe(1))"
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=root
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "6.0"
    assert "Cannot cache compiled function" in out.stderr
