"""The user-error exceptions of stealthsim.

Every mistake a user can make (a broken level file, a bad flag value, an unreadable model) is raised
as a :class:`StealthsimError`; the CLI turns it into one line per problem on stderr and exit code 2.
Anything else escaping the library is a bug and keeps its traceback.
"""

from __future__ import annotations

from dataclasses import dataclass


class StealthsimError(Exception):
    """Base class of every user error; its ``str`` is what the CLI prints."""


@dataclass(frozen=True)
class Problem:
    """One located problem in a file: ``FILE:LINE: message`` (line and column are 1-based)."""

    path: str
    line: int
    message: str
    column: int = 0

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.message}"


class LevelError(StealthsimError):
    """A level file (or derived level) is invalid; carries every problem found, each with its line.

    Parameters
    ----------
    problems
        The problems, in file order. A single problem may also be given as ``path, line, message``.
    """

    def __init__(self, problems: list[Problem] | str, line: int | None = None, message: str = ""):
        if isinstance(problems, str):
            problems = [Problem(problems, line or 1, message)]
        self.problems: list[Problem] = sorted(problems, key=lambda p: (p.path, p.line, p.column))
        super().__init__("\n".join(str(p) for p in self.problems))

    @property
    def path(self) -> str:
        """The first problem's file."""
        return self.problems[0].path

    @property
    def line(self) -> int:
        """The first problem's line."""
        return self.problems[0].line

    @property
    def message(self) -> str:
        """The first problem's message."""
        return self.problems[0].message
