"""Progress of long work on stderr: bars with an ETA in a terminal, plain lines elsewhere.

In a terminal, :func:`training_progress` shows one rich bar per seed: epochs done/total, the
share of episodes that reached the goal, the time spent and the time left. When stderr is a file
or a pipe (CI logs, ``2> log``), bars would print only at the end, so it writes a plain line per
seed every :data:`PLAIN_EVERY` seconds instead, and one at the end.
"""

from __future__ import annotations

import time
from typing import Any

from rich.console import Console

__all__ = ["FORGIVEN_NOTE", "PLAIN_EVERY", "PlainProgress", "training_progress"]

#: Seconds between plain progress lines when stderr is not a terminal.
PLAIN_EVERY = 5.0
#: What "failures forgiven" means, printed once beside the first use of the words.
FORGIVEN_NOTE = (
    "reached (failures forgiven): the share of training episodes that got to the goal; a "
    "sighting does not end a training episode, so one seen on the way still counts. The greedy "
    "replays after training count a sighting as a failure."
)


def _clock(seconds: float) -> str:
    seconds = max(0, int(round(seconds)))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


class PlainProgress:
    """The rich ``Progress`` calls the training uses, written as plain lines now and then."""

    def __init__(self, console: Console, every: float = PLAIN_EVERY) -> None:
        self.console = console
        self.every = every
        self.tasks: dict[int, dict[str, Any]] = {}
        self._last = 0.0
        self._dirty = False

    def add_task(self, description: str, total: float, completed: float = 0, **fields: Any) -> int:
        """A seed's bar: ``description``, ``completed`` of ``total`` epochs, its fields."""
        task = len(self.tasks)
        now = time.monotonic()
        self.tasks[task] = {
            "description": description,
            "total": total,
            "completed": completed,
            "t0": now,
            "first": None,  # (time, epochs) of the first report: the rate leaves start-up out
            "fields": dict(fields),
        }
        return task

    def update(
        self,
        task: int,
        completed: float | None = None,
        total: float | None = None,
        **fields: Any,
    ) -> None:
        """Record a seed's progress; print every seed's line if :attr:`every` s have passed.

        ``total`` changes its epochs (practice that stopped early ends at the epochs it ran).
        """
        t = self.tasks[task]
        now = time.monotonic()
        changed = (
            (completed is not None and completed != t["completed"])
            or (total is not None and total != t["total"])
            or any(t["fields"].get(k) != v for k, v in fields.items())
        )
        if completed is not None:
            t["completed"] = completed
        if total is not None:
            t["total"] = total
        t["fields"].update(fields)
        if t["first"] is None:
            t["first"] = (now, t["completed"])
        self._dirty = self._dirty or changed
        if now - self._last >= self.every:
            self._print(now)

    def _line(self, t: dict[str, Any], now: float) -> str:
        done, total = t["completed"], t["total"]
        elapsed = now - t["t0"]
        parts = [f"{t['description']}: epoch {done:.0f}/{total:.0f}"]
        if "reached" in t["fields"]:
            parts.append(f"reached {t['fields']['reached']:.0%} (failures forgiven)")
        parts.append(f"{_clock(elapsed)} elapsed")
        if done >= total:
            parts.append("done")
        elif t["first"] is not None and done > t["first"][1] and now > t["first"][0]:
            rate = (done - t["first"][1]) / (now - t["first"][0])
            parts.append(f"about {_clock((total - done) / rate)} left")
        return ", ".join(parts)

    def _print(self, now: float) -> None:
        self._last = now
        self._dirty = False
        for t in self.tasks.values():
            self.console.print(self._line(t, now), markup=False, highlight=False, soft_wrap=True)

    def start(self) -> None:
        """Begin: the first line comes ``every`` seconds from now (rich's ``Progress.start``)."""
        self._last = time.monotonic()

    def stop(self) -> None:
        """End: print the last state if it has not been printed (rich's ``Progress.stop``)."""
        if self._dirty:
            self._print(time.monotonic())

    def __enter__(self) -> PlainProgress:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()


def training_progress(
    console: Console, labels: list[tuple[str, int, int]], every: float | None = None
) -> tuple[Any, list[int]]:
    """A progress display and a task per ``(label, total epochs, epochs done)``.

    Rich bars with an ETA when ``console`` is a terminal, else :class:`PlainProgress`. Both take
    ``update(task, completed=..., reached=..., failures=...)`` and are context managers.
    """
    if not console.is_terminal:
        plain = PlainProgress(console, PLAIN_EVERY if every is None else every)
        tasks = [plain.add_task(d, total=n, completed=k, reached=0.0) for d, n, k in labels]
        return plain, tasks
    from rich.progress import (
        BarColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    progress = Progress(
        TextColumn("[bold]{task.description}[/]"),
        BarColumn(bar_width=8),
        TextColumn("epoch {task.completed:.0f}/{task.total:.0f}"),
        TextColumn("reached {task.fields[reached]:.0%}"),
        TextColumn("failures {task.fields[failures]:.1f}"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=console,
        transient=False,
    )
    tasks = [
        progress.add_task(d, total=n, completed=k, reached=0.0, failures=0.0) for d, n, k in labels
    ]
    return progress, tasks
