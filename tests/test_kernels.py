"""Compiling a group of kernels in a forked process on a cold start (stealthsim.kernels).

Each test writes a one-line numba kernel into its own folder, so it starts cold whatever the
numba cache of the session holds; compiling it takes a fraction of a second.
"""

from __future__ import annotations

import importlib.util
import os
import sys
import time

import numpy as np
import pytest
from conftest import TINY_HALL

from stealthsim import kernels
from stealthsim.interrupts import can_fork

forks = pytest.mark.skipif(not can_fork(), reason="needs Linux and two CPUs (fork_child)")

KERNEL = """
import numba as nb


@nb.njit(cache=True)
def twice(x):
    return 2 * x
"""


@pytest.fixture
def kernel(tmp_path, monkeypatch):
    """A fresh ``njit(cache=True)`` kernel whose cache lives in ``tmp_path`` (cold)."""
    # numba's cache folder: NUMBA_CACHE_DIR as numba read it at import, else __pycache__ beside
    # the source; a unique module name keeps its index apart from every other test's either way
    name = f"cold_kernel_{tmp_path.name.replace('-', '_')}"
    path = tmp_path / f"{name}.py"
    path.write_text(KERNEL)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, name, module)
    spec.loader.exec_module(module)
    return module.twice


def _gone(pid: int) -> bool:
    """Whether process ``pid`` has been reaped (no zombie left either)."""
    try:
        os.waitpid(pid, os.WNOHANG)
    except ChildProcessError:
        return True
    return False


def test_cached_tells_a_cold_kernel_from_a_warm_one(kernel):
    assert not kernels.cached(kernel)  # no index file yet
    assert kernel(21) == 42  # compiles and writes the cache
    assert kernels.cached(kernel)
    assert kernels.cached(np.sum)  # not a numba kernel: cannot tell, so nothing is done ahead


@forks
def test_the_child_compiles_and_this_process_loads_it_from_the_cache(kernel):
    with kernels.compiled_ahead("toy", [kernel], lambda: kernel(1)) as child:
        assert child is not None
        kernels.ready("toy")
        assert child.wait() == ("", 0)
        assert kernel(21) == 42
    assert kernel.stats.cache_hits  # loaded: nothing compiled twice
    assert not kernel.stats.cache_misses
    assert _gone(child.pid)


@forks
def test_meanwhile_runs_here_while_the_child_compiles(kernel, tmp_path):
    started = tmp_path / "started"

    def slow() -> None:  # the child: says it runs, then takes its time
        started.write_text("")
        time.sleep(1.0)
        kernel(1)

    done = []
    with kernels.compiled_ahead("toy", [kernel], slow, meanwhile=lambda: done.append(1)) as c:
        while not started.exists():
            time.sleep(0.01)
        kernels.ready("toy")  # the child is still asleep: meanwhile runs, then the wait
        assert done == [1] and c.wait() == ("", 0)
    assert "toy" not in kernels._meanwhile


@forks
def test_first_runs_here_before_the_fork_so_the_child_inherits_it(kernel):
    done = []

    def child_job() -> None:  # fails in the child unless first ran before the fork
        if done != [1]:
            raise RuntimeError("first did not run before the fork")

    with kernels.compiled_ahead("toy", [kernel], child_job, first=lambda: done.append(1)) as c:
        assert c.wait() == ("", 0)
    assert done == [1]
    kernel(1)  # warm now: no fork, and first is not run
    with kernels.compiled_ahead("toy", [kernel], child_job, first=lambda: done.append(2)) as c:
        assert c is None
    assert done == [1]


@forks
def test_a_failing_first_still_forks_the_child(kernel):
    def broken() -> None:
        raise ValueError("first fails")

    with kernels.compiled_ahead("toy", [kernel], lambda: kernel(1), first=broken) as c:
        assert c is not None and c.wait() == ("", 0)


@forks
def test_meanwhile_is_skipped_when_the_child_has_ended_and_its_failure_is_harmless(kernel):
    done = []
    with kernels.compiled_ahead("toy", [kernel], lambda: None, meanwhile=lambda: done.append(1)):
        pass  # never ready(): nothing to do meanwhile
    assert done == [] and "toy" not in kernels._meanwhile
    with kernels.compiled_ahead("toy", [kernel], lambda: None, meanwhile=lambda: done.append(1)):
        deadline = time.monotonic() + 10
        while kernels._pending["toy"].running() and time.monotonic() < deadline:
            time.sleep(0.01)
        kernels.ready("toy")  # the child has ended: no work to fill a wait
    assert done == []

    def broken() -> None:
        raise ValueError("meanwhile fails")

    with kernels.compiled_ahead("toy", [kernel], lambda: time.sleep(0.5), meanwhile=broken) as c:
        kernels.ready("toy")  # says nothing of the failure, waits for the child
        assert c.wait() == ("", 0)


@forks
def test_nothing_is_forked_when_warm(kernel):
    kernel(1)
    with kernels.compiled_ahead("toy", [kernel], lambda: kernel(1)) as child:
        assert child is None
    kernels.ready("toy")  # nothing to wait for


@forks
def test_a_failing_child_leaves_the_compiling_to_this_process(kernel):
    def broken() -> None:
        raise ValueError("no cache here")

    with kernels.compiled_ahead("toy", [kernel], broken) as child:
        assert child is not None
        kernels.ready("toy")  # says nothing of the failure
        assert kernel(21) == 42  # compiled here, as without a child
    assert child.wait()[0].startswith("ValueError")
    assert kernel.stats.cache_misses
    assert _gone(child.pid)


@forks
def test_an_interrupt_kills_and_reaps_the_child(kernel):
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        with kernels.compiled_ahead("toy", [kernel], lambda: time.sleep(60)) as child:
            raise KeyboardInterrupt
    assert time.monotonic() - t0 < 10
    assert _gone(child.pid)
    assert child.wait()[1] == -9  # killed, not waited for
    assert "toy" not in kernels._pending


@forks
def test_a_compile_in_another_thread_does_not_leave_the_child_stuck(kernel):
    """numba's compiler lock held by another thread at the fork: the fork waits for it, so the
    child's copy is not locked for good and its compile ends."""
    import threading

    from numba.core.compiler_lock import global_compiler_lock

    held = threading.Event()

    def compiling() -> None:  # another thread in the middle of a compile
        with global_compiler_lock:
            held.set()
            time.sleep(1.0)

    other = threading.Thread(target=compiling)
    other.start()
    held.wait(5)
    t0 = time.monotonic()
    with kernels.compiled_ahead("toy", [kernel], lambda: kernel(1)) as child:
        assert child is not None
        assert time.monotonic() - t0 > 0.5  # the fork waited for the other thread's compile
        assert child.wait(30) == ("", 0)  # not stuck on a copy of a held lock (-9 after 30 s)
    other.join()
    assert kernel(21) == 42 and kernel.stats.cache_hits


@forks
def test_a_stuck_child_is_killed_after_the_timeout_and_this_process_compiles(kernel, monkeypatch):
    monkeypatch.setattr(kernels, "READY_TIMEOUT", 0.5)
    t0 = time.monotonic()
    with kernels.compiled_ahead("toy", [kernel], lambda: time.sleep(60)) as child:
        kernels.ready("toy")
        assert time.monotonic() - t0 < 10
        assert child.wait() == ("", -9)  # killed
        assert kernel(21) == 42  # compiled here
    assert _gone(child.pid)
    assert kernel.stats.cache_misses


@forks
def test_the_child_dies_with_its_parent(tmp_path):
    """A parent killed with SIGKILL (no clean-up runs) leaves no child running."""
    import signal
    import subprocess

    script = (
        "import time\n"
        "from stealthsim.interrupts import fork_child\n"
        "child = fork_child(lambda: time.sleep(60))\n"
        "print(child.pid, flush=True)\n"
        "time.sleep(60)\n"
    )
    parent = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        pid = int(parent.stdout.readline())
        assert _running(pid)
        parent.send_signal(signal.SIGKILL)
        parent.wait(10)
        deadline = time.monotonic() + 10
        while _running(pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _running(pid)
    finally:
        parent.kill()
        parent.wait()


def _running(pid: int) -> bool:
    """Whether process ``pid`` exists and is not a zombie (another process's child)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_the_replay_warm_up_compiles_what_the_replay_runs(write_level):
    """One one-step run gives the kernel the types of every replay on that world."""
    from stealthsim.agent.replay import replay_greedy, simulate, warm_up
    from stealthsim.agent.shipped import shipped_model
    from stealthsim.api.levels import load_world

    world = load_world(write_level(TINY_HALL, "tiny-hall.yaml"))
    model = shipped_model()[0]
    warm_up(model, world)
    before = set(replay_greedy.signatures)
    simulate(model, world, runs=4)
    assert set(replay_greedy.signatures) == before


def test_this_process_compiles_the_replays_steps_with_the_replays_types(write_level, monkeypatch):
    """warm_up_steps calls forward_all, greedy and step with the types replay_greedy calls them.

    Else the child would not find them in the cache and compile them a second time.
    """
    from numba.core import compiler, ir, typed_passes
    from numba.core.registry import cpu_target

    from stealthsim.agent import replay
    from stealthsim.agent.shipped import shipped_model
    from stealthsim.api.levels import load_world

    world = load_world(write_level(TINY_HALL, "tiny-hall.yaml"))
    model = shipped_model()[0]
    kernels_called = {"forward_all": replay.forward_all, "greedy": replay.greedy}
    kernels_called["step"] = replay.step
    called: dict[str, set] = {name: set() for name in kernels_called}

    def recording(name, kernel):
        def call(*args):
            called[name].add(tuple(kernel.typeof_pyval(a) for a in args))
            return kernel(*args)

        return call

    with monkeypatch.context() as patch:
        for name, kernel in kernels_called.items():
            patch.setattr(replay, name, recording(name, kernel))
        replay.warm_up_steps(model, world)

    # the types replay_greedy calls them with: numba's type inference of the kernel
    state = replay.level_state(
        world, replay.level_sensors(world, model.config), model.packed(), np.zeros(1, np.int64), 1
    )
    buffers = replay.replay_buffers(state)
    args = tuple(replay.replay_greedy.typeof_pyval(a) for a in (state, buffers))
    typed = typed_passes.type_inference_stage(
        cpu_target.typing_context,
        cpu_target.target_context,
        compiler.run_frontend(replay.replay_greedy.py_func),
        args,
        None,
    )
    inside: dict[str, set] = {name: set() for name in kernels_called}
    for expr, signature in typed.calltypes.items():
        if isinstance(expr, ir.Expr) and expr.op == "call":
            callee = typed.typemap[expr.func.name]
            for name, kernel in kernels_called.items():
                if getattr(callee, "dispatcher", None) is kernel:
                    inside[name].add(tuple(signature.args))
    assert all(inside.values())
    assert inside == called


def test_compare_loads_the_picture_code_meanwhile_only_when_pictures_come_next(
    write_level, monkeypatch
):
    from contextlib import nullcontext

    from stealthsim import api
    from stealthsim.api import comparison

    level = write_level(TINY_HALL, "tiny-hall.yaml")
    asked = []

    def recording(name, kernels_, job, here=None, meanwhile=None, first=None):
        asked.append(meanwhile)
        assert first is comparison._distances_kernel  # compiled before the fork, either way
        return nullcontext()

    monkeypatch.setattr(kernels, "compiled_ahead", recording)
    for pictures in (True, False):
        api.compare(level, ["optimal", "qcon"], runs=1, pictures=pictures)
    later, never = asked
    assert never is None and later is comparison._picture_code
