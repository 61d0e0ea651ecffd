"""Command-line interface: parse, call the library, print. Nothing imports this package.

:func:`main` is the console script. It is the single place where a :class:`StealthsimError`
becomes one line per problem on stderr and exit code 2, and so does a usage error (an unknown
option, a missing argument, a flag value out of range), as one ``error:`` line. Any other
exception is a bug and keeps its traceback (``--debug`` adds locals).
"""

from __future__ import annotations

import sys

import typer

from stealthsim.cli import (  # noqa: F401 (registers the commands)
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
from stealthsim.cli.app import app, state
from stealthsim.errors import LevelError, StealthsimError


def main(argv: list[str] | None = None) -> None:
    """Run the CLI; user errors exit 2 with one line each."""
    try:
        # not standalone: typer's usage errors come here, to be printed as one line too
        code = app(args=argv, prog_name="stealthsim", standalone_mode=False)
    except typer.TyperException as exc:  # a bad flag value, unknown option, missing argument
        if type(exc).__name__ == "NoArgsIsHelpError":  # the help has been printed already
            sys.exit(2)
        ctx = getattr(exc, "ctx", None)
        hint = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
        print(f"error: {exc.format_message()}{hint}", file=sys.stderr)
        sys.exit(2)
    except typer.Abort:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except LevelError as exc:
        for problem in exc.problems:
            print(str(problem), file=sys.stderr)
        sys.exit(2)
    except StealthsimError as exc:
        for line in str(exc).splitlines() or ["error"]:
            print(f"error: {line}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except Exception:
        if state.get("debug"):
            from rich.console import Console

            Console(stderr=True).print_exception(show_locals=True)
            sys.exit(1)
        raise
    if isinstance(code, int) and code:  # typer.Exit(code), returned when not standalone
        sys.exit(code)
