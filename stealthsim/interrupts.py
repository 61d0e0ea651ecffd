"""Ctrl-C and SIGTERM while jobs run in local worker processes: every worker stops, boundedly.

A Ctrl-C in a terminal reaches every process of the group (this one, the forkserver, the
workers); ``kill PID`` reaches this process only. Either way the same happens:

* worker processes never print a traceback for an interrupt at start-up: the forkserver ignores
  Ctrl-C from its first instruction (:func:`start_forkserver`), and a worker only records an
  interrupt until it runs a job (:func:`worker_init`);
* a worker running a job gets one :class:`KeyboardInterrupt` (a training writes its checkpoint
  then), further signals are ignored, and a job that had not started is refused;
* this process forwards the interrupt to every worker and waits at most :data:`STOP_GRACE`
  seconds before killing the ones left (:func:`stop_workers`), so it never hangs;
* :func:`deferred` holds an interrupt back while a process is being started (a half-started
  forkserver or manager prints tracebacks and can hang) and delivers it afterwards.

A helper process forked for one job while this one goes on (:func:`fork_child`: half the
pictures, numba compiling a group of kernels) ignores Ctrl-C, which this process hears too: this
process kills and reaps it on an interrupt or a failure of its own (:meth:`Child.stop`), so no
process is left behind.

The library installs no handler of its own in this process: SIGTERM becomes an interrupt only
where the caller (the CLI) says so.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import struct
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager, nullcontext
from typing import Any, TypeVar

from stealthsim.errors import StealthsimError

T = TypeVar("T")

__all__ = [
    "STOP_GRACE",
    "Child",
    "can_fork",
    "check_interrupt",
    "deferred",
    "fork_child",
    "run_in_worker",
    "share_work",
    "start_forkserver",
    "stop_workers",
    "worker_context",
    "worker_init",
]

#: Seconds the workers get to finish an interrupted job (write a checkpoint) before being killed.
STOP_GRACE = 15.0

#: Most jobs :func:`share_work` shares between two processes: their tokens (2 bytes each) fit
#: in the smallest pipe Linux makes (one 4 KiB page), so writing them cannot block.
MAX_SHARED = 2048

_SIGNALS = (signal.SIGINT, signal.SIGTERM)
# in a worker process: an interrupt has arrived / a job is running / the job has been told
_stopping = False
_in_job = False
_told = False


@contextmanager
def deferred(deliver: bool = True) -> Iterator[None]:
    """Hold SIGINT and SIGTERM back inside the block; deliver the first one after it.

    Outside the main thread (where handlers cannot be set) this does nothing. With
    ``deliver=False`` a signal that arrived is dropped (an interrupt is already being handled).
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    arrived: list[int] = []

    def hold(signum: int, frame: Any) -> None:
        arrived.append(signum)

    old = {s: signal.signal(s, hold) for s in _SIGNALS}
    try:
        yield
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
        if arrived and deliver:
            signal.raise_signal(arrived[0])


def start_forkserver() -> None:
    """Start multiprocessing's forkserver (if it is not running) with Ctrl-C ignored.

    An ignored signal stays ignored across ``exec``, so the forkserver (and the resource tracker
    it starts) import stealthsim without a traceback for a Ctrl-C; the forkserver ignores it
    afterwards anyway. A Ctrl-C in the few milliseconds of the start itself is lost.
    """
    from multiprocessing import forkserver

    if threading.current_thread() is not threading.main_thread():
        forkserver.ensure_running()
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        forkserver.ensure_running()
    finally:
        signal.signal(signal.SIGINT, old)


def _on_signal(signum: int, frame: Any) -> None:
    global _stopping
    first = not _stopping
    _stopping = True
    if first and _in_job:
        raise KeyboardInterrupt


def worker_init() -> None:
    """In a new worker process: an interrupt is recorded, and stops the job that is running.

    An interrupt raised inside a C callback (numba compiling) is swallowed there with an
    "Exception ignored" traceback: that report is left out, and :func:`check_interrupt` raises it
    again where the job can act on it.
    """
    import sys

    global _stopping
    _stopping = False
    for s in _SIGNALS:
        signal.signal(s, _on_signal)
    default = sys.unraisablehook

    def quiet(report: Any) -> None:
        if not isinstance(report.exc_value, KeyboardInterrupt):
            default(report)

    sys.unraisablehook = quiet


def check_interrupt() -> None:
    """In a job: raise KeyboardInterrupt once if an interrupt arrived and the job went on.

    A long job calls this between its steps (a training after each epoch), so an interrupt
    that was swallowed still stops it, at a point where it can write its checkpoint.
    """
    global _told
    if _stopping and _in_job and not _told:
        _told = True
        raise KeyboardInterrupt


def run_in_worker(fn: Callable[[Any], Any], item: Any) -> Any:
    """``fn(item)`` in a worker, unless an interrupt has arrived (then KeyboardInterrupt)."""
    global _in_job
    if _stopping:
        raise KeyboardInterrupt
    _in_job = True
    try:
        return fn(item)
    finally:
        _in_job = False


def stop_workers(processes: list[Any], grace: float = STOP_GRACE) -> None:
    """Forward an interrupt to every live worker, wait up to ``grace`` s, kill the rest.

    ``processes`` are ``multiprocessing.Process`` objects; a worker exits once its pool sends it
    the end of work (the caller shuts the pool down without waiting first).
    """
    with deferred(deliver=False):  # a second Ctrl-C must not cut the clean-up short
        deadline = time.monotonic() + grace
        for _ in range(2):  # twice: a worker that was still starting may have missed the first
            for p in processes:
                _signal(p, signal.SIGINT)
            for p in processes:
                p.join(timeout=min(0.5, max(0.0, deadline - time.monotonic())))
        for p in processes:
            p.join(timeout=max(0.0, deadline - time.monotonic()))
        for p in processes:
            if p.is_alive():
                p.kill()
                p.join(timeout=5)


def _signal(process: Any, signum: int) -> None:
    if process.pid is None or not process.is_alive():
        return
    try:
        os.kill(process.pid, signum)
    except (ProcessLookupError, PermissionError):
        pass


#: Imported once by the forkserver, so every local worker starts with them (a missing one is
#: skipped by multiprocessing).
_PRELOAD = (
    "stealthsim.batch",
    "stealthsim.world",
    "stealthsim.planners",
    "stealthsim.metrics",
    "stealthsim.agent",
)


def worker_context() -> Any:
    """The multiprocessing context of local workers: a quiet forkserver that preloaded stealthsim.

    On platforms without a forkserver, ``spawn``.
    """
    import multiprocessing

    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
    if ctx.get_start_method() == "forkserver":
        ctx.set_forkserver_preload(list(_PRELOAD))
        start_forkserver()
    return ctx


def can_fork() -> bool:
    """Whether a forked helper process can run beside this one: Linux, two CPUs or more."""
    return sys.platform.startswith("linux") and len(os.sched_getaffinity(0)) >= 2


def _reap(pid: int) -> int:
    """Wait for child ``pid`` and return its wait status (0 if it was reaped already)."""
    while True:
        try:
            return os.waitpid(pid, 0)[1]
        except ChildProcessError:
            return 0
        except InterruptedError:  # pragma: no cover - Python retries these itself (PEP 475)
            continue


class Child:
    """A process forked by :func:`fork_child`: wait for its end, or stop it.

    Attributes
    ----------
    pid
        Its process id.
    """

    def __init__(self, pid: int, read: int) -> None:
        self.pid = pid
        self._read = read
        self._result: tuple[str, int] | None = None

    def wait(self, timeout: float | None = None) -> tuple[str, int]:
        """Wait for the job to end; return what went wrong in it and its exit code.

        The first part is the name of the exception that ended the job, a NUL byte and its
        message (``""`` when the job ran through), the second its exit code (0, 1 after an
        exception, minus the signal that killed it). A second call returns the same at once.
        After ``timeout`` seconds (``None``: no limit) the job is killed (:meth:`stop`): its
        exit code is then ``-9``.
        """
        if self._result is None:
            read, self._read = self._read, -1  # closed here, whatever happens
            deadline = None if timeout is None else time.monotonic() + timeout
            chunks: list[bytes] = []
            ended = False  # the pipe's end: the child has exited (or closed it to exit)
            try:
                while not ended:
                    if deadline is not None:
                        left = deadline - time.monotonic()
                        if left <= 0 or not select.select([read], [], [], left)[0]:
                            break  # too long: stopped below
                    chunk = os.read(read, 65536)
                    ended = not chunk
                    chunks.append(chunk)
            except BaseException:  # an interrupt while waiting: the job is not wanted
                os.close(read)
                self.stop()
                raise
            os.close(read)
            if not ended:
                self.stop()
                return self._result  # type: ignore[return-value]
            failed = b"".join(chunks).decode(errors="replace")
            self._result = (failed, os.waitstatus_to_exitcode(_reap(self.pid)))
        return self._result

    def running(self) -> bool:
        """Whether the job is still running: not waited for, nothing (not even its end) to read."""
        return self._result is None and not select.select([self._read], [], [], 0)[0]

    def stop(self) -> None:
        """Kill the process and reap it (nothing when it has been waited for already)."""
        if self._result is not None:
            return
        try:
            os.kill(self.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        code = os.waitstatus_to_exitcode(_reap(self.pid))
        if self._read != -1:
            os.close(self._read)
            self._read = -1
        self._result = ("", code)


def _fresh_streams() -> None:
    """In a forked child: new ``sys.stdout``/``sys.stderr`` objects on the same descriptors.

    Another thread of the parent (a progress spinner) may have held a stream's lock at the
    fork; in the child, where that thread does not exist, a warning written to the inherited
    stream would wait for that lock forever. Line-buffered, so nothing is left unwritten at
    ``os._exit``.
    """
    for name in ("stdout", "stderr"):
        try:
            fd = getattr(sys, name).fileno()
            setattr(sys, name, open(fd, "w", buffering=1, closefd=False))
        except (AttributeError, OSError, ValueError):  # no such stream, or not a file
            pass


def _compiler_lock() -> Any:
    """The compiler lock of numba when numba is loaded (else nothing to hold).

    Held across a fork, so the child never starts with a copy another thread holds (a compile
    in that thread at the fork would leave the child's copy locked for good).
    """
    module = sys.modules.get("numba.core.compiler_lock")
    return nullcontext() if module is None else module.global_compiler_lock


def _die_with_parent(parent: int) -> None:
    """In a forked child: be killed when the parent dies (Linux ``PR_SET_PDEATHSIG``).

    So that a parent killed with SIGKILL, or interrupted before it could stop the child, never
    leaves it running; when the parent is gone already, exit at once.
    """
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1: PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - not Linux, or no prctl
        pass
    if os.getppid() != parent:
        os._exit(1)


def fork_child(job: Callable[[], Any]) -> Child:
    """Run ``job()`` in a forked process while this one goes on; see :class:`Child`.

    The child ignores Ctrl-C (it reaches the whole process group: this process hears it and
    stops the child), dies of SIGTERM and of this process's death; it reports an exception
    that ends the job through a pipe and leaves with ``os._exit`` (no buffers flushed twice, no
    handlers run), so another thread of this process (a progress spinner) is never in its way.
    The fork holds numba's compiler lock (a compile in another thread is waited for) and holds
    Ctrl-C and SIGTERM back until the :class:`Child` exists. Only where :func:`can_fork` says
    so.
    """
    parent = os.getpid()
    child: Child | None = None
    try:
        with deferred(), _compiler_lock():
            child = _fork(job, parent)
    except BaseException:  # an interrupt held back during the fork: the job is not wanted
        if child is not None:
            child.stop()
        raise
    assert child is not None  # _fork returned it, or raised
    return child


def _fork(job: Callable[[], Any], parent: int) -> Child:
    """:func:`fork_child`'s fork: the child runs ``job`` and exits; this process gets a Child."""
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: run the job, say what went wrong, and never return
        code = 1
        try:
            os.close(read)
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            _die_with_parent(parent)
            _fresh_streams()
            job()
            code = 0
        except BaseException as exc:
            try:
                os.write(write, f"{type(exc).__name__}\0{exc}".encode()[:60000])
            except BaseException:
                pass
        finally:
            os._exit(code)
    os.close(write)
    return Child(pid, read)


def share_work(
    jobs: Sequence[Callable[[], T]], doing: str, name: Callable[[int], str] = str
) -> list[T]:
    """Run ``jobs`` (calls without arguments) in this process and one forked process: results.

    On Linux with two or more CPUs (:func:`can_fork`) this process runs the first job and the
    child the second, then each takes the next job nobody has taken whenever it is free (a pipe
    holds one token per job; a read takes one), so give the costliest first. The child sends
    its results back pickled (through a temporary file with no name), so a job's result must
    pickle. The same code on the same data, so the same results, in about half the time.

    When this process is interrupted or one of its jobs fails, it kills and reaps the child
    before the exception goes on, so no process is left behind. A job failing in the child is
    raised here: a :class:`StealthsimError` as it was, anything else as a ``RuntimeError``
    saying ``"{doing} {name(i)}: {type}: {message}"``. A child that dies without a word (``kill
    -9``, the OOM killer) is a :class:`StealthsimError` naming the jobs this process did not
    run. With one job or one CPU, where processes cannot fork safely, or for more than
    :data:`MAX_SHARED` jobs, they run here one after another.
    """
    jobs = list(jobs)
    if not 2 <= len(jobs) <= MAX_SHARED or not can_fork():
        return [job() for job in jobs]

    tokens, put = os.pipe()
    try:  # every job after the first, written before the fork: nobody reads yet
        _write_all(put, struct.pack(f"<{len(jobs) - 1}H", *range(1, len(jobs))))
    finally:
        os.close(put)  # so that an empty pipe reads as its end

    def taken() -> Iterator[int]:
        while token := os.read(tokens, 2):  # 2 bytes, never split: reads of a pipe are atomic
            yield struct.unpack("<H", token)[0]

    results: dict[int, T] = {}
    with tempfile.TemporaryFile() as sent:

        def other_process() -> None:
            done: dict[int, T] = {}
            for i in taken():
                try:
                    done[i] = jobs[i]()
                except StealthsimError:
                    raise
                except Exception as exc:  # a bug: say which job, for this process to raise
                    raise RuntimeError(f"{doing} {name(i)}: {type(exc).__name__}: {exc}") from exc
            pickle.dump(done, sent, protocol=pickle.HIGHEST_PROTOCOL)
            sent.flush()

        child = None
        try:
            child = fork_child(other_process)
            results[0] = jobs[0]()
            for i in taken():
                results[i] = jobs[i]()
            failed, code = child.wait()
        except BaseException:  # an interrupt, or a job here failed: the others are not wanted
            if child is not None:
                child.stop()
            raise
        finally:
            os.close(tokens)
        if failed:
            kind, _, message = failed.partition("\0")
            if kind == StealthsimError.__name__:
                raise StealthsimError(message)
            raise RuntimeError(message)  # a bug: keep it loud
        if code != 0:  # killed before it could say why (the OOM killer, `kill -9`)
            names = ", ".join(name(i) for i in range(len(jobs)) if i not in results)
            how = f"was killed by signal {-code}" if code < 0 else f"exited with code {code}"
            raise StealthsimError(f"{doing} {names}: the process {doing} them {how}")
        sent.seek(0)
        results.update(pickle.load(sent))
    return [results[i] for i in range(len(jobs))]


def _write_all(fd: int, data: bytes) -> None:
    """Write all of ``data`` to ``fd`` (a pipe's write may take less than it is given)."""
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]
