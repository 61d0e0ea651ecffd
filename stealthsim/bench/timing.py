"""How ``stealthsim bench`` measures and records: rows, budgets, the clock and the machine.

Every wall-clock figure of the bench goes through :class:`Stopwatch` (``time.perf_counter``
around a block) or its two shortcuts, :func:`timed` and :func:`median_time` (the median over
repeats), so that a second is measured the same way in every case. :class:`BenchRow` is one
measured figure next to its baseline, :class:`BenchBudget` says how long each case runs, and
:func:`machine_info` records where the run happened.
"""

from __future__ import annotations

import os
import platform
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from types import TracebackType
from typing import Any

import numpy as np


@dataclass
class BenchRow:
    """One measured figure: ``value`` in ``unit``; ``baseline`` (same unit) when there is one."""

    case: str
    value: float | None
    unit: str
    baseline: float | None = None
    baseline_name: str = ""
    target: str = ""
    note: str = ""
    extra: dict[str, Any] = field(default_factory=dict)
    full_only: bool = False
    """The ``--quick`` figure cannot stand for the full one: it is not held against the target."""

    def verdict(self, quick: bool = False) -> str:
        """``met``, ``missed``, ``not comparable at --quick``, or ``""`` (no target, no figure).

        Targets read ``< 2 s`` (the value), ``>= 300,000 steps/s`` (the value), ``>= 70x DQN``
        or ``>= 1.8x`` (the ratio to the baseline) and ``~1x`` (the ratio within 1.5x of 1).
        """
        import re

        if not self.target:
            return ""
        if quick and self.full_only:
            return "not comparable at --quick"
        m = re.fullmatch(r"\s*(<|<=|>=|>|~)\s*([\d,.]+)\s*(x)?.*", self.target)
        if m is None:
            return ""
        op, number, times = m.group(1), float(m.group(2).replace(",", "")), m.group(3)
        got = self.ratio if times else self.value
        if got is None:
            return ""
        ok = {
            "<": got < number,
            "<=": got <= number,
            ">": got > number,
            ">=": got >= number,
            "~": number / 1.5 <= got <= number * 1.5,
        }[op]
        return "met" if ok else "missed"

    @property
    def ratio(self) -> float | None:
        """How many times better than the baseline (higher is better, whatever the unit)."""
        if self.value is None or self.baseline is None or self.value == 0 or self.baseline == 0:
            return None
        lower_is_better = self.unit in ("s", "ms")
        return self.baseline / self.value if lower_is_better else self.value / self.baseline

    def to_dict(self) -> dict[str, Any]:
        """The row as JSON: its fields, its ratio, and the keys of ``extra`` at the top level."""
        return {
            "case": self.case,
            "value": self.value,
            "unit": self.unit,
            "baseline": self.baseline,
            "baseline_name": self.baseline_name,
            "ratio": self.ratio,
            "target": self.target,
            "note": self.note,
            **self.extra,
        }


@dataclass(frozen=True)
class BenchBudget:
    """How long each case runs. :data:`FULL` is ``stealthsim bench``, :data:`QUICK` ``--quick``."""

    repeats: int = 3
    """Repeats of each timed figure; the median is reported."""
    horizon: int = 2000
    """Horizon of the synthetic compile and search level."""
    train_steps: int = 400_000
    """Agent-steps per repeat of the compiled QCON modes."""
    reference_steps: int = 4_000
    """Agent-steps per repeat of the numpy reference loop."""
    agents: int = 256
    """Agents in lock-step in the vectorised QCON mode."""
    dqn_steps: int = 5_000
    """Environment steps per timed ``DQN.learn`` call."""
    dqn_warmup: int = 500
    """Steps of an untimed first ``learn`` call (past ``learning_starts``, torch warmed up)."""
    rrt_iterations: int = 100_000
    """Iterations of the fixed-budget RRT run behind the iterations-per-second figure."""
    rrt_runs: int = 9
    """Seeded runs behind each planner's median time to first solution."""
    ompl_timeout: float = 60.0
    """Seconds after which one OMPL run counts as unsolved."""
    frames: int = 300
    """Frames of the benchmarked animation."""
    seed_epochs: int = 1000
    """Epochs per seed of the multi-seed training case (on the six training levels)."""


FULL = BenchBudget()
QUICK = BenchBudget(
    repeats=1,
    train_steps=20_000,
    reference_steps=1_000,
    dqn_steps=300,
    dqn_warmup=200,
    rrt_iterations=20_000,
    rrt_runs=3,
    ompl_timeout=10.0,
    seed_epochs=100,
)


class Stopwatch:
    """Wall-clock seconds of a ``with`` block (``time.perf_counter``), in ``seconds`` after it.

    Examples
    --------
    >>> with Stopwatch() as clock:
    ...     _ = sum(range(10))
    >>> clock.seconds >= 0
    True
    """

    seconds: float = 0.0

    def __enter__(self) -> Stopwatch:
        self._start = time.perf_counter()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.seconds = time.perf_counter() - self._start


def timed(fn: Callable[[], Any], repeats: int = 3) -> tuple[float, Any]:
    """Median wall-clock seconds of ``fn()`` over ``repeats`` calls, and the last call's result."""
    times, result = [], None
    for _ in range(repeats):
        with Stopwatch() as clock:
            result = fn()
        times.append(clock.seconds)
    return statistics.median(times), result


def median_time(fn: Callable[[], Any], repeats: int = 3) -> float:
    """Median wall-clock seconds of ``fn()`` over ``repeats`` calls."""
    return timed(fn, repeats)[0]


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def load_average() -> list[float] | None:
    """The 1-, 5- and 15-minute load averages (``None`` where the system has none)."""
    try:
        return [round(v, 2) for v in os.getloadavg()]
    except (AttributeError, OSError):
        return None


def _version(dist: str) -> str | None:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(dist)
    except PackageNotFoundError:
        return None


def machine_info() -> dict[str, Any]:
    """Python, numpy, CPU, core count, load average and the versions of the optional peers."""
    return {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "machine": platform.machine(),
        "processor": _cpu_model(),
        "cpus": os.cpu_count(),
        "system": f"{platform.system()} {platform.release()}",
        "load_average": load_average(),
        "peers": {
            name: _version(name)
            for name in ("numba", "gymnasium", "stable-baselines3", "torch", "ompl", "matplotlib")
        },
    }
