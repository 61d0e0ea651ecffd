"""Command-line interface: parse, call the library, print. Nothing imports this package.

:func:`main` is the console script. It is the single place where a :class:`StealthsimError`
becomes one line per problem on stderr and exit code 2, and so does a usage error (an unknown
option, a missing argument, a flag value out of range), as one ``error:`` line. Any other
exception is a bug and keeps its traceback (``--debug`` adds locals).

Ctrl-C exits 130 and SIGTERM 143, both after the same clean-up (a training writes its checkpoint,
every worker process stops) and with one line on stderr: ``interrupted``, or the command's own
note (:func:`stealthsim.cli.app.note_interrupt`).
"""

from __future__ import annotations

import os
import signal
import sys
import threading


def _quit_while_loading(signum: int, frame: object) -> None:
    """Ctrl-C or SIGTERM while the commands are still being imported: one line, no traceback.

    Nothing has started yet, so there is nothing to clean up; the exit code is the usual one.
    """
    os.write(2, b"interrupted\n" if signum == signal.SIGINT else b"terminated\n")
    os._exit(130 if signum == signal.SIGINT else 143)


def _while_loading() -> dict[int, object]:
    """Install :func:`_quit_while_loading` for the import of the commands (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        return {}
    return {s: signal.signal(s, _quit_while_loading) for s in (signal.SIGINT, signal.SIGTERM)}


_LOADING = _while_loading()

import inspect  # noqa: E402 (after the start-up handler)
from collections.abc import Iterator  # noqa: E402
from contextlib import contextmanager  # noqa: E402
from typing import Any  # noqa: E402

import typer  # noqa: E402

from stealthsim.cli import (  # noqa: F401, E402 (registers the commands)
    agent,
    batch,
    bench,
    diff,
    level,
    planners,
    render,
    reproduce,
    tiled,
    watch,
)
from stealthsim.cli.app import app, state  # noqa: E402
from stealthsim.errors import LevelError, StealthsimError  # noqa: E402

for _signum, _handler in _LOADING.items():  # the commands are loaded: main() takes over
    signal.signal(_signum, _handler)  # type: ignore[arg-type]

_EXIT_CODE = {signal.SIGINT: 130, signal.SIGTERM: 143}


def _reflow_help() -> None:
    """Each command's help paragraphs as running text, wrapped to the terminal by rich.

    Rich help keeps a docstring's own line breaks, which broke sentences in two at 80 columns.
    """
    for command in app.registered_commands:
        doc = command.help or inspect.getdoc(command.callback) or ""
        command.help = "\n\n".join(" ".join(p.split("\n")) for p in doc.split("\n\n"))


_reflow_help()


@contextmanager
def _interrupts(received: list[int], dropped: list[int]) -> Iterator[None]:
    """SIGINT and SIGTERM raise KeyboardInterrupt (one clean-up for both), noted in ``received``.

    An interrupt dropped inside a C callback is sent again; one the block ends before that
    could happen is left in ``dropped`` (the command has to say it was interrupted).
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame: object) -> None:
        received.append(signum)
        dropped.clear()  # a dropped one, sent again, arrived: the command handles it
        raise KeyboardInterrupt

    hook = sys.unraisablehook
    lock = threading.Lock()
    live = [True]  # the block runs: a re-send may still land in its handler
    timers: list[threading.Timer] = []

    def resend(signum: int) -> None:
        with lock:
            if live[0]:
                os.kill(os.getpid(), signum)

    def swallowed(report: Any) -> None:
        # The KeyboardInterrupt was raised inside a C callback (numba's compiler calls back into
        # Python) and dropped there: send the signal again a moment later, when this thread is
        # likely back in Python code, instead of printing a traceback and running on.
        if isinstance(report.exc_value, KeyboardInterrupt) and received:
            dropped.append(received[-1])
            again = threading.Timer(0.1, resend, (received[-1],))
            again.daemon = True
            timers.append(again)
            again.start()
            return
        hook(report)

    old = {s: signal.signal(s, interrupt) for s in _EXIT_CODE}
    sys.unraisablehook = swallowed
    try:
        yield
    finally:
        with lock:  # no re-send after this: it would meet the restored handlers
            live[0] = False
        for timer in timers:
            timer.cancel()
        sys.unraisablehook = hook
        for s, handler in old.items():
            signal.signal(s, handler)


def _interrupted(received: list[int]) -> None:
    """One line on stderr, then exit 130 (Ctrl-C) or 143 (SIGTERM)."""
    term = signal.SIGTERM in received
    note = str(state.pop("interrupted", None) or "interrupted")
    if term and note.startswith("interrupted"):
        note = "terminated" + note[len("interrupted") :]
    print(note, file=sys.stderr)
    sys.exit(_EXIT_CODE[signal.SIGTERM] if term else _EXIT_CODE[signal.SIGINT])


def main(argv: list[str] | None = None) -> None:
    """Run the CLI; user errors exit 2 with one line each."""
    received: list[int] = []
    dropped: list[int] = []  # an interrupt swallowed in a C callback and not delivered again
    state.pop("interrupted", None)
    try:
        # not standalone: typer's usage errors come here, to be printed as one line too; typer
        # turns a KeyboardInterrupt into the code 130 (no command returns 130 itself)
        with _interrupts(received, dropped):
            code = app(args=argv, prog_name="stealthsim", standalone_mode=False)
    except typer.TyperException as exc:  # a bad flag value, unknown option, missing argument
        if type(exc).__name__ == "NoArgsIsHelpError":  # the help has been printed already
            sys.exit(2)
        ctx = getattr(exc, "ctx", None)
        hint = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
        print(f"error: {exc.format_message()}{hint}", file=sys.stderr)
        sys.exit(2)
    except typer.Abort:
        _interrupted(received)
    except LevelError as exc:
        for problem in exc.problems:
            print(str(problem), file=sys.stderr)
        sys.exit(2)
    except StealthsimError as exc:
        for line in str(exc).splitlines() or ["error"]:
            print(f"error: {line}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        _interrupted(received)
    except SystemExit as exc:  # rich and typer exit 1 when stdout is closed early (`| head`)
        if isinstance(exc.__context__, BrokenPipeError):
            sys.exit(0)  # the reader has what it wanted: not a failure
        raise
    except Exception:
        if state.get("debug"):
            from rich.console import Console

            Console(stderr=True).print_exception(show_locals=True)
            sys.exit(1)
        raise
    if code == _EXIT_CODE[signal.SIGINT] or dropped:  # a signal whose interrupt was swallowed
        _interrupted(received)
    if isinstance(code, int) and code:  # typer.Exit(code), returned when not standalone
        sys.exit(code)
