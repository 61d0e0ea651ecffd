"""``stealthsim watch``: one save handled (a good one, then a broken one), and the real watcher
loop over two saves, stopped by its ``stop_event``."""

from __future__ import annotations

import json
import os
import queue
import signal
import threading
import time
from pathlib import Path

from stealthsim.api.watching import BuildResult, rebuild
from stealthsim.cli.watch import watch_level

GOOD = """\
version: 1
name: room
size: [8, 5]
horizon: 40
start: {at: [0.5, 0.5], heading: east}
goal: {at: [7.5, 4.5], radius: 0.5}
walls:
  - rect: [3, 0, 1, 3]
"""
# the same room with a wall across it: the goal cannot be reached
CLOSED = GOOD + "  - rect: [5, 0, 1, 5]\n"
BROKEN = GOOD.replace("radius: 0.5", "radius: -1")


def test_a_save_rewrites_the_picture_and_a_broken_save_prints_its_problems(tmp_path):
    level, picture = tmp_path / "room.yaml", tmp_path / "room.png"
    level.write_text(GOOD)
    first = rebuild(level, picture=picture)
    assert first.ok and first.solvable and first.optimal_steps is not None
    assert first.written == [picture] and picture.read_bytes().startswith(b"\x89PNG")
    assert first.lines[-1].startswith(f"ok {level}: solvable, optimal {first.optimal_steps} steps")
    drawn = picture.stat().st_mtime_ns

    level.write_text(BROKEN)
    second = rebuild(level, picture=picture)
    assert not second.ok and second.solvable is None and not second.written
    assert second.lines == [f"{level}:6: goal.radius: must be >= 0, got -1"]
    assert picture.stat().st_mtime_ns == drawn  # the last good picture stays
    assert {p.name for p in tmp_path.iterdir()} == {"room.yaml", "room.png"}  # no temporary file


def test_an_unsolvable_save_says_so_and_the_report_carries_the_verdict(tmp_path):
    level, report = tmp_path / "room.yaml", tmp_path / "report"
    level.write_text(CLOSED)
    result = rebuild(level, report_dir=report)
    assert result.ok and result.solvable is False and result.optimal_steps is None
    assert "unsolvable within 40 steps" in result.lines[-1]
    page = (report / "index.html").read_text()
    assert "Exact search: unsolvable within 40 steps" in page


def test_a_tiled_map_is_watched_like_a_level(tmp_path, cli):
    level = tmp_path / "room.yaml"
    level.write_text(GOOD)
    assert cli("export", level, "-o", tmp_path / "room.tmj").code == 0
    result = rebuild(tmp_path / "room.tmj")
    assert result.ok and result.optimal_steps == rebuild(level).optimal_steps
    m = json.loads((tmp_path / "room.tmj").read_text())
    m["layers"][2]["objects"][0]["type"] = "strat"  # a typo in the start's class
    (tmp_path / "room.tmj").write_text(json.dumps(m))
    broken = rebuild(tmp_path / "room.tmj")
    assert not broken.ok
    assert any("unknown class 'strat'; did you mean 'start'?" in line for line in broken.lines)


def test_the_watcher_loop_handles_two_saves_then_stops(tmp_path):
    level, picture = tmp_path / "room.yaml", tmp_path / "room.png"
    level.write_text(GOOD)
    results: queue.Queue[BuildResult] = queue.Queue()
    stop = threading.Event()
    handled: list[int] = []

    def on_save() -> None:
        results.put(rebuild(level, picture=picture))

    thread = threading.Thread(
        target=lambda: handled.append(watch_level(level, on_save, stop_event=stop, step_ms=20))
    )
    thread.start()
    try:
        # the watcher starts asynchronously: save until it has seen one, then save once more
        first = _save_until_seen(level, GOOD, results)
        assert first.ok and picture.exists()
        second = _save_until_seen(level, BROKEN, results, want_ok=False)
        assert second.lines == [f"{level}:6: goal.radius: must be >= 0, got -1"]
    finally:
        stop.set()
        thread.join(timeout=10)
    assert not thread.is_alive()
    assert handled and handled[0] >= 2


def _save_until_seen(
    path: Path, text: str, results: queue.Queue, want_ok: bool = True, timeout: float = 10
) -> BuildResult:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        path.write_text(text)
        try:
            while True:
                result = results.get(timeout=0.5)
                if result.ok == want_ok:
                    return result
        except queue.Empty:
            continue
    raise AssertionError(f"no {'good' if want_ok else 'broken'} result within {timeout} s")


def test_ctrl_c_exits_0_without_half_written_files(tmp_path, monkeypatch, cli):
    from stealthsim.cli import watch as watch_cli

    level, picture = tmp_path / "room.yaml", tmp_path / "room.png"
    level.write_text(GOOD)

    def interrupted(*args, **kwargs):  # a real Ctrl-C, through the CLI's signal handler
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)
        raise AssertionError("the Ctrl-C did not interrupt")

    monkeypatch.setattr(watch_cli, "watch_level", interrupted)
    code, _, err = cli("watch", level, "-o", picture)
    assert code == 0
    assert f"ok {level}: solvable" in err and "stopped watching" in err
    assert {p.name for p in tmp_path.iterdir()} == {"room.yaml", "room.png"}
