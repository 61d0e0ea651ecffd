"""Which numba kernels a command compiles, in which process, when and for how long.

Runs a stealthsim command in this process with a listener on numba's ``numba:compile`` event
(forked children inherit it), and prints one line per compilation to stderr as it ends: the
process id, the seconds since the start when it ended, its own seconds (a kernel's time
includes the kernels it calls that compiled inside it) and the kernel. Kernels loaded from the
cache do not show. With an empty cache, the whole cold start::

    NUMBA_CACHE_DIR=$(mktemp -d) python scripts/compile_times.py compare LEVEL --out /tmp/cmp
"""

from __future__ import annotations

import os
import sys
import time

from numba.core import event

START = time.perf_counter()


class _Listener(event.Listener):
    def __init__(self) -> None:
        self.started: dict[tuple[int, str], float] = {}

    def on_start(self, ev: event.Event) -> None:
        self.started[id(ev.data["dispatcher"]), str(ev.data["args"])] = time.perf_counter()

    def on_end(self, ev: event.Event) -> None:
        kernel = ev.data["dispatcher"]
        began = self.started.pop((id(kernel), str(ev.data["args"])))
        now = time.perf_counter()
        name = f"{kernel.py_func.__module__}.{kernel.py_func.__qualname__}"
        sys.stderr.write(f"{os.getpid()} {now - START:7.2f} {now - began:6.2f}  {name}\n")


def main() -> None:
    """Run ``stealthsim ARGS`` with the listener on."""
    event.register("numba:compile", _Listener())
    from stealthsim.cli import main as cli

    try:
        cli(sys.argv[1:])
    finally:
        sys.stderr.write(f"{os.getpid()} {time.perf_counter() - START:7.2f} end\n")


if __name__ == "__main__":
    main()
