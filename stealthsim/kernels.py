"""Compiling numba's kernels on a cold start: one group in a forked process, the rest here.

Every kernel is declared ``cache=True``: the first process that calls one compiles it (seconds)
and writes it to numba's cache, every later one loads it (milliseconds); docs/reproduction.md
says where the cache lives. A command's first run on a fresh install compiles every kernel it
uses, one after another, on one CPU. :func:`compiled_ahead` gives that first run the second
CPU: when the kernels of one group are not in the cache yet, a forked process compiles them
(``job``, e.g. one one-step replay, which writes them to the cache) while this process goes on
with its own work, compiling what that needs; :func:`ready` (called where the group is first
used) waits for the child, and the group's first call here then loads it from the cache, so
nothing is compiled twice. Warm (:func:`cached`), this costs one read of a small index file per
kernel and forks nothing.

A failed child (an exception, killed, a cache it cannot write, stuck past :data:`READY_TIMEOUT`)
changes nothing but the time: this process then compiles the group itself on its first call, as
without a child. An interrupt or an exception here kills and reaps the child
(:class:`stealthsim.interrupts.Child`), and the child dies with this process.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any

from stealthsim.interrupts import Child, can_fork, fork_child

__all__ = ["READY_TIMEOUT", "cached", "compiled_ahead", "ready"]

#: Seconds :func:`ready` waits for a child before it kills it and compiles here instead: a
#: replay compiles in about 7 s on a quiet 2-core machine and 30 s at a load of 10.
READY_TIMEOUT = 120.0

#: The groups being compiled by a child now, by name.
_pending: dict[str, Child] = {}

#: What :func:`ready` does here while it would otherwise wait for a group's child, by name.
_meanwhile: dict[str, Callable[[], Any]] = {}


def cached(kernel: Any) -> bool:
    """Whether numba's cache holds ``kernel`` compiled from its current code for this CPU.

    ``kernel`` is a ``numba.njit(cache=True)`` function. True when its index file (beside the
    source's ``__pycache__`` or under ``NUMBA_CACHE_DIR``) is fresh (the same source file, by a
    hash of its content since numba 0.68; the same numba) and holds an entry for this bytecode
    and this CPU, for any argument types. Also True when that cannot be told (a kernel without
    a cache, another numba): then nothing is done ahead, as before.
    """
    try:
        cache = kernel._cache
        index = cache._cache_file._load_index()
        magic = kernel.targetctx.codegen().magic_tuple()
        code = hashlib.sha256(kernel.py_func.__code__.co_code).hexdigest()
    except Exception:
        return True
    return any(key[1] == magic and key[2][0] == code for key in index)


def _ahead(work: Callable[[], Any] | None) -> None:
    """Run ``work`` (done ahead of its time), if any; a failure is left to the real call.

    That later call does the work again, or says what is wrong.
    """
    if work is None:
        return
    try:
        work()
    except Exception:
        pass


@contextmanager
def compiled_ahead(
    name: str,
    kernels: Sequence[Any],
    job: Callable[[], Any],
    here: Callable[[], Any] | None = None,
    meanwhile: Callable[[], Any] | None = None,
    first: Callable[[], Any] | None = None,
) -> Iterator[Child | None]:
    """While the block runs, a forked process runs ``job`` when ``kernels`` are not cached.

    Parameters
    ----------
    name
        The group's name, for :func:`ready`.
    kernels
        The group's entry kernels (the ones ``job`` calls from Python): a child is forked only
        when one of them is not :func:`cached`, on Linux with two CPUs or more
        (:func:`~stealthsim.interrupts.can_fork`), and when no child of that name runs yet.
    job
        Compiles the group (calls its kernels with the argument types the block will use; their
        results are thrown away) in the child.
    here
        Run here right after the fork (only then): compiles some kernels the group calls, the
        ones the child reaches last, so that the child loads them from the cache instead (when
        it reaches one before this process wrote it, it compiles it too: the same entry, only
        time lost). A failure here is left to the kernel's first real call.
    meanwhile
        Run here by :func:`ready` when the child is still compiling (only then), before it
        waits: work this process would do after the group anyway (compare: loading the picture
        code), done while it would otherwise sit idle. A failure is left to that later work.
    first
        Run here just before the fork (only when there is one): a kernel both processes need
        at once (compare: the walking distances), compiled once and inherited by the child, not
        compiled by both side by side. A failure is left to the kernel's first real call.

    Yields
    ------
    Child or None
        The child, or ``None`` when none was forked. Leaving the block waits for it (if
        :func:`ready` did not); an exception kills and reaps it.
    """
    if name in _pending or not can_fork() or all(cached(k) for k in kernels):
        yield None
        return
    _ahead(first)
    child: Child | None = None
    try:
        child = _pending[name] = fork_child(job)
        if meanwhile is not None:
            _meanwhile[name] = meanwhile
        _ahead(here)
        yield child
    except BaseException:
        if child is not None:
            child.stop()
        raise
    finally:
        _pending.pop(name, None)
        _meanwhile.pop(name, None)
        if child is not None:
            child.wait(READY_TIMEOUT)


def ready(name: str) -> None:
    """Wait for the child compiling group ``name``, if one does; call before the group's first use.

    While the child is still compiling, the group's ``meanwhile`` runs here first. Whatever
    became of the child, the group's kernels are then loaded from the cache, or, when it
    failed, compiled here. A child still compiling after :data:`READY_TIMEOUT` seconds is killed
    (stuck, or far slower than compiling here would be) and the group compiled here.
    """
    child = _pending.pop(name, None)
    meanwhile = _meanwhile.pop(name, None)
    if child is None:
        return
    if meanwhile is not None and child.running():
        _ahead(meanwhile)
    child.wait(READY_TIMEOUT)
