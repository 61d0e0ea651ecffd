"""Ctrl-C and SIGTERM on a real ``stealthsim train --seeds 2``: bounded exit, no process left.

These start the console script as a subprocess in its own process group, as a shell would, and
signal it the way a terminal (Ctrl-C: the whole group) or ``kill PID`` (SIGTERM: the main process
only) does.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

psutil = pytest.importorskip("psutil")

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="POSIX signals")

TINY = """\
version: 1
name: tiny
size: [8, 3]
horizon: 40
start: {at: [0.5, 1.5], heading: east}
goal: {at: [7.5, 1.5], radius: 0.5}
cameras:
  - {at: [4.5, 2.5], range: 1, fov: 90, heading: 270}
"""
#: Seconds a signalled training may take to exit (workers get 15 s to write a checkpoint).
EXIT_BOUND = 30


def _start(tmp_path: Path, *extra: str) -> tuple[subprocess.Popen, Path, Path]:
    level = tmp_path / "tiny.yaml"
    level.write_text(TINY, encoding="utf-8")
    out = tmp_path / "run"
    log = tmp_path / "stderr.txt"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    cmd = [sys.executable, "-c", "from stealthsim.cli import main; main()", "train", str(level)]
    cmd += ["--seeds", "2", "--workers", "2", "--epochs", "100000", "--out", str(out), *extra]
    with log.open("w") as err:
        proc = subprocess.Popen(
            cmd, stdout=subprocess.DEVNULL, stderr=err, env=env, start_new_session=True
        )
    return proc, out, log


def _descendants(proc: subprocess.Popen) -> list:
    try:
        return psutil.Process(proc.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def _alive(processes: list) -> list:
    alive = []
    for p in processes:
        try:
            if p.is_running() and p.status() != psutil.STATUS_ZOMBIE:
                alive.append(p)
        except psutil.NoSuchProcess:
            pass
    return alive


def _finish(proc: subprocess.Popen, children: list) -> tuple[int, float]:
    t0 = time.monotonic()
    try:
        code = proc.wait(timeout=EXIT_BOUND)
    except subprocess.TimeoutExpired:
        code = None
    seconds = time.monotonic() - t0
    deadline = time.monotonic() + 5  # the forkserver and resource tracker see the main's exit
    while _alive(children) and time.monotonic() < deadline:
        time.sleep(0.1)
    left = _alive(children)
    for p in left + ([psutil.Process(proc.pid)] if code is None else []):
        p.kill()
    assert code is not None, f"no exit within {EXIT_BOUND} s of the signal (a hang)"
    assert not left, f"processes left behind: {[' '.join(p.cmdline())[:80] for p in left]}"
    return code, seconds


#: 0.3 s lands while the commands are still being imported (about 0.9 s on an idle machine).
@pytest.mark.parametrize(
    ("delay", "group"), [(0.3, True), (0.3, False), (1.0, True), (2.5, True), (1.5, False)]
)
def test_ctrl_c_during_worker_start_up_exits_130_quietly(
    tmp_path: Path, delay: float, group: bool
) -> None:
    proc, _, log = _start(tmp_path)
    time.sleep(delay)
    children = _descendants(proc)
    if group:
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
    else:
        proc.send_signal(signal.SIGINT)  # `kill -INT PID`: the workers hear nothing of it
    code, _ = _finish(proc, children)
    text = log.read_text()
    assert code == 130, text
    assert "Traceback" not in text and "Error" not in text, text
    assert text.strip().splitlines()[-1].startswith("interrupted"), text


def test_sigterm_stops_every_worker_writes_checkpoints_and_exits_143(tmp_path: Path, cli) -> None:
    proc, out, log = _start(tmp_path, "--checkpoint-every", "5")
    checkpoint = out / "seed-0" / "checkpoint.npz"
    deadline = time.monotonic() + 120
    while not checkpoint.exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
    assert checkpoint.exists(), log.read_text()
    children = _descendants(proc)
    assert len(children) >= 3  # the forkserver, the resource tracker, the workers
    proc.send_signal(signal.SIGTERM)  # `kill PID`: the main process only
    code, _ = _finish(proc, children)
    text = log.read_text()
    assert code == 143, text
    assert "Traceback" not in text, text
    assert text.strip().splitlines()[-1].startswith("terminated: each started seed"), text

    from stealthsim.agent import TrainState

    state = TrainState.load(checkpoint)
    assert state.epoch >= 5
    level = tmp_path / "tiny.yaml"
    more = str(state.epoch + 3)
    r = cli("train", level, "--out", out / "seed-0", "--resume", checkpoint, "--epochs", more)
    assert r.code == 0, r.stderr
    assert TrainState.load(checkpoint).epoch == state.epoch + 3


def test_an_interrupt_swallowed_by_a_c_callback_is_sent_again(monkeypatch) -> None:
    """numba's compiler calls back into Python; a KeyboardInterrupt raised there is dropped by
    ctypes ("Exception ignored"). The CLI sends the signal again, so the command still stops."""
    import ctypes

    from stealthsim import cli

    reports: list = []
    monkeypatch.setattr(sys, "unraisablehook", reports.append)
    callback_type = ctypes.CFUNCTYPE(None)

    def inside_c() -> None:  # the signal lands while C code has called back into Python
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.05)  # the handler runs here and its KeyboardInterrupt is dropped

    received: list[int] = []
    dropped: list[int] = []
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        with cli._interrupts(received, dropped):
            callback_type(inside_c)()  # returns normally: the interrupt was swallowed
            deadline = time.monotonic() + 5
            while time.monotonic() < deadline:
                time.sleep(0.01)  # sent again: raised here, in Python code
    assert time.monotonic() - t0 < 5
    assert received == [signal.SIGTERM, signal.SIGTERM]
    assert dropped == []  # delivered again: nothing left for main() to say
    assert reports == []  # no "Exception ignored" traceback
    assert sys.unraisablehook == reports.append  # the hook is restored after the block


def test_a_swallowed_interrupt_is_not_sent_after_its_block_ends(monkeypatch) -> None:
    """A command that ends within the re-send's delay: the signal is not sent after the block
    (it would meet the restored handlers: a traceback, or a kill), and main() is told."""
    import ctypes

    from stealthsim import cli

    reports: list = []
    monkeypatch.setattr(sys, "unraisablehook", reports.append)
    after: list[int] = []
    old = signal.signal(signal.SIGTERM, lambda signum, frame: after.append(signum))
    try:

        def inside_c() -> None:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(0.02)

        received: list[int] = []
        dropped: list[int] = []
        with cli._interrupts(received, dropped):
            ctypes.CFUNCTYPE(None)(inside_c)()  # swallowed; the block ends at once
        time.sleep(0.5)  # past the re-send's delay, with this test's handler back
    finally:
        signal.signal(signal.SIGTERM, old)
    assert received == [signal.SIGTERM] and dropped == [signal.SIGTERM]
    assert after == []  # nothing sent after the block
    assert reports == []
