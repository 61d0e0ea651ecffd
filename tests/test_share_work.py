"""Sharing jobs between this process and a forked one (stealthsim.interrupts.share_work).

The pictures' side of it (the same bytes, the next job to whoever is free, an interrupt, a killed
child) is in tests/test_render.py; here: results coming back, failures, and QCON's replays.
"""

from __future__ import annotations

import os
import signal
import time

import numpy as np
import pytest
from conftest import TINY_HALL

from stealthsim import load_world, methods
from stealthsim.errors import StealthsimError
from stealthsim.interrupts import can_fork, share_work

forks = pytest.mark.skipif(not can_fork(), reason="needs Linux and two CPUs (fork_child)")


def _first_waiting_for(flag):
    """A first job that keeps this process busy until the child has started the second."""

    def first():
        deadline = time.monotonic() + 30
        while not flag.exists():
            assert time.monotonic() < deadline, "the child did not take the second job"
            time.sleep(0.01)
        return os.getpid()

    return first


def _second(flag, then):
    """A second job that says it has started (``flag``), then runs ``then``."""

    def second():
        flag.touch()
        return then()

    return second


@forks
def test_results_come_back_in_the_order_of_the_jobs_whichever_process_ran_them(tmp_path):
    def job(i):
        return lambda: (i, os.getpid(), np.arange(i, dtype=np.float64) / 3.0)

    flag = tmp_path / "started"
    jobs = [_first_waiting_for(flag), _second(flag, job(1))] + [job(i) for i in range(2, 5)]
    results = share_work(jobs, "counting")
    assert results[0] == os.getpid()
    assert [i for i, _, _ in results[1:]] == list(range(1, 5))
    assert results[1][1] != os.getpid()  # the second job: the child's
    for i, _, values in results[1:]:  # pickled back bit for bit
        assert np.array_equal(values, np.arange(i, dtype=np.float64) / 3.0)


def test_one_job_or_one_cpu_runs_here(monkeypatch):
    assert share_work([os.getpid], "asking") == [os.getpid()]
    monkeypatch.setattr("stealthsim.interrupts.can_fork", lambda: False)
    assert share_work([os.getpid, os.getpid], "asking") == [os.getpid()] * 2


@forks
def test_a_job_failing_in_the_child_is_raised_here_saying_which(tmp_path):
    def fails(exc):
        def job():
            raise exc

        return job

    flag = tmp_path / "started"
    with pytest.raises(StealthsimError, match="^no such seed$"):
        jobs = [_first_waiting_for(flag), _second(flag, fails(StealthsimError("no such seed")))]
        share_work(jobs, "replaying")
    flag.unlink()
    with pytest.raises(RuntimeError, match="^replaying seed 7: ValueError: a bug$"):
        jobs = [_first_waiting_for(flag), _second(flag, fails(ValueError("a bug")))]
        share_work(jobs, "replaying", lambda i: f"seed {6 + i}")


@forks
def test_a_child_killed_without_a_word_is_one_line_naming_its_jobs(tmp_path):
    def killed():
        os.kill(os.getpid(), signal.SIGKILL)

    flag = tmp_path / "started"
    with pytest.raises(
        StealthsimError,
        match=r"^replaying seed 1: the process replaying them was killed by signal 9$",
    ):
        jobs = [_first_waiting_for(flag), _second(flag, killed)]
        share_work(jobs, "replaying", lambda i: f"seed {i}")


@forks
def test_qcon_replays_its_seeds_in_two_processes_with_the_same_runs(
    write_level, monkeypatch, tmp_path
):
    """The shipped model's two seeds, on a level new to them (foresight): one seed a process."""
    import stealthsim.agent.replay as replay

    world = load_world(write_level(TINY_HALL))
    simulate = replay.simulate
    flag = tmp_path / "started"

    def recorded(model, *args, **kwargs):
        if model.config.seed == 0 and os.environ.get("SHARED"):
            _first_waiting_for(flag)()  # seed 0 waits here until the child has taken seed 1
        else:
            flag.touch()
        runs = simulate(model, *args, **kwargs)
        for t in runs:
            t.extra["pid"] = os.getpid()
        return runs

    monkeypatch.setattr(replay, "simulate", recorded)
    options = methods.QconOptions(runs=4, player=False)
    monkeypatch.setenv("SHARED", "1")
    shared = methods.solve("qcon", world, options)
    pids = [t.extra.pop("pid") for t in shared.trajectories]
    assert pids[:4] == [os.getpid()] * 4 and os.getpid() not in pids[4:]  # seed 1: the child's
    monkeypatch.delenv("SHARED")
    monkeypatch.setattr("stealthsim.interrupts.can_fork", lambda: False)
    alone = methods.solve("qcon", world, options)
    assert {t.extra.pop("pid") for t in alone.trajectories} == {os.getpid()}
    assert [t.to_dict() for t in shared.trajectories] == [t.to_dict() for t in alone.trajectories]
    assert shared.facts == alone.facts
