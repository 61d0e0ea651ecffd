"""The Dask executor: a LocalCluster gives the in-process results, and survives a killed worker."""

from __future__ import annotations

import logging
import os
import signal
import time
from pathlib import Path

import pytest

pytest.importorskip("dask.distributed")

from stealthsim.batch import (
    DaskExecutor,
    InProcessExecutor,
    MethodOptions,
    load_levels,
    run_batch,
)
from stealthsim.errors import StealthsimError

LEVEL = """\
version: 1
name: {name}
size: [14, 5]
horizon: 90
start: {{at: [1.5, 2.5], heading: east}}
goal: {{at: [{goal_x}, 2.5], radius: 0.5}}
guards:
  - path: [[1.5, 4.5], [12.5, 4.5]]
    speed: 0.5
    mode: pingpong
    range: 1.5
expect:
  solvable: true
  rrt_success: {{min: 0.25}}
"""
METHODS = ("optimal", "rrt")
OPTIONS = MethodOptions(runs=8, rrt_iterations=1500)


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",
        silence_logs=logging.CRITICAL,
    )
    client = Client(cluster)
    yield client
    client.close()
    cluster.close()


@pytest.fixture
def levels(tmp_path: Path) -> Path:
    root = tmp_path / "levels"
    root.mkdir()
    for name, goal_x in (("near", 9.5), ("far", 12.5)):
        (root / f"{name}.yaml").write_text(LEVEL.format(name=name, goal_x=goal_x))
    return root


def test_local_cluster_gives_the_in_process_results(client, levels):
    specs, problems, _ = load_levels([levels])
    assert not problems
    expected = run_batch(specs, METHODS, OPTIONS, InProcessExecutor()).to_dict()
    executor = DaskExecutor(client=client)
    assert "2 workers" in executor.description
    got = run_batch(specs, METHODS, OPTIONS, executor)
    assert got.to_dict() == expected
    assert len(got.stats.run) == 2 * (1 + OPTIONS.runs)


def test_a_worker_killed_mid_batch_costs_only_a_rerun(client, levels):
    specs, _, _ = load_levels([levels])
    options = MethodOptions(runs=12, rrt_iterations=1500)
    expected = run_batch(specs, METHODS, options, InProcessExecutor()).to_dict()
    pids = client.run(os.getpid)  # worker address -> process id
    killed: list[int] = []

    def kill_a_busy_worker(job, cached):
        if killed:
            return
        # the worker that holds or runs the most of our tasks: its results are lost with it
        busy = {w: len(keys) for w, keys in client.processing().items()}
        for w, keys in client.has_what().items():
            busy[w] = busy.get(w, 0) + len(keys)
        victim = max(busy, key=busy.get)
        assert busy[victim] > 0, "nothing left to lose: the batch finished too fast"
        os.kill(pids[victim], signal.SIGKILL)
        killed.append(pids[victim])

    report = run_batch(
        specs, METHODS, options, DaskExecutor(client=client), progress=kill_a_busy_worker
    )
    assert killed, "no worker was killed"
    assert report.to_dict() == expected  # every result, and the same results
    # and it did cost reruns: the scheduler took tasks back from the dead worker
    taken_back = client.run_on_scheduler(_tasks_taken_back)
    assert taken_back >= 1
    assert report.stats.total == 2 * (1 + options.runs)
    # the killed process is gone (the nanny starts a fresh worker in its place)
    deadline = time.monotonic() + 20
    while killed[0] in client.run(os.getpid).values() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert killed[0] not in client.run(os.getpid).values()


def _tasks_taken_back(dask_scheduler) -> int:
    """Our tasks that were scheduled more than once: taken back from the dead worker, whether
    they were still running there or had finished and their result died with it."""
    runs: dict[str, int] = {}
    for entry in dask_scheduler.transition_log:
        key = str(entry[0])
        if key.startswith("stealthsim-") and entry[2] == "processing":
            runs[key] = runs.get(key, 0) + 1
    return sum(1 for n in runs.values() if n > 1)


def test_unreachable_scheduler_is_one_line():
    with pytest.raises(StealthsimError, match=r"^--scheduler tcp://127\.0\.0\.1:9: cannot reach"):
        DaskExecutor("tcp://127.0.0.1:9", timeout="1s")
