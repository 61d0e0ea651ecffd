"""The generator's public constants and its two records: what was asked, what was made.

:class:`GenerateOptions` checks a request (everything ``stealthsim generate`` takes but ``--out``
and ``--count``) and renders it back as the command that reproduces it; :class:`GeneratedLevel` is
one finished level, its YAML text and what was measured on it. The limits and defaults here are
re-exported by :mod:`stealthsim.generate`, which documents the whole pipeline.
"""

from __future__ import annotations

from dataclasses import dataclass

from stealthsim.errors import StealthsimError
from stealthsim.level.schema import Level

#: The styles, in the order ``mix`` cycles through them (level ``i`` gets ``STYLES[i % 3]``).
STYLES: tuple[str, ...] = ("rooms", "hall", "maze")
MIX = "mix"
#: Entry phases the safe share is measured over (as ``stealthsim simulate --runs 10``).
SAFE_RUNS = 10
DEFAULT_MIN_SAFE = 0.5
#: Largest common period of the enemies (and so of the compiled horizon), in steps.
MAX_PERIOD = 2000
#: Smallest horizon written.
MIN_HORIZON = 500
#: Map sides allowed with ``--size``; without it, width and height are drawn from these ranges.
MIN_SIDE, MAX_SIDE = 12, 200
DEFAULT_WIDTH, DEFAULT_HEIGHT = (30, 40), (20, 30)
#: Cameras and guards per style when ``--cameras`` / ``--guards`` are not given (inclusive).
DEFAULT_CAMERAS = {"rooms": (1, 3), "hall": (0, 1), "maze": (2, 4)}
DEFAULT_GUARDS = {"rooms": (2, 3), "hall": (1, 3), "maze": (0, 1)}
#: Most enemies of one kind a range may ask for.
MAX_ENEMIES = 12
#: Drafts tried for one level before giving up with an error.
MAX_ATTEMPTS = 200
#: The editor schema line's target: right for a folder two below the repository root
#: (``levels/generated/``), as for the shipped levels; elsewhere an editor merely finds no schema.
SCHEMA_REF = "../../stealthsim/schema/level-v1.json"


@dataclass(frozen=True)
class GenerateOptions:
    """What ``stealthsim generate`` was asked for (everything but ``--out`` and ``--count``).

    ``style`` is one of :data:`STYLES` or ``"mix"``; ``size`` is ``(width, height)`` or None (drawn
    per level); ``cameras`` / ``guards`` are inclusive ``(low, high)`` ranges or None (the style's
    default); ``min_safe`` is the least share of safe entry phases accepted.
    """

    seed: int = 0
    style: str = MIX
    size: tuple[int, int] | None = None
    cameras: tuple[int, int] | None = None
    guards: tuple[int, int] | None = None
    min_safe: float = DEFAULT_MIN_SAFE

    def __post_init__(self) -> None:
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise StealthsimError(f"--seed must be a whole number >= 0, got {self.seed!r}")
        if self.style not in (*STYLES, MIX):
            raise StealthsimError(
                f"--style must be one of {', '.join((*STYLES, MIX))}, got {self.style!r}"
            )
        if self.size is not None:
            w, h = self.size
            for side, value in (("width", w), ("height", h)):
                if not MIN_SIDE <= value <= MAX_SIDE:
                    raise StealthsimError(
                        f"--size: the {side} must be within {MIN_SIDE}..{MAX_SIDE} cells, "
                        f"got {value}"
                    )
        for option, rng in (("--cameras", self.cameras), ("--guards", self.guards)):
            if rng is not None and not 0 <= rng[0] <= rng[1] <= MAX_ENEMIES:
                raise StealthsimError(
                    f"{option}: expected 0 <= A <= B <= {MAX_ENEMIES}, got {rng[0]}:{rng[1]}"
                )
        if not 0.0 <= self.min_safe <= 1.0:
            raise StealthsimError(f"--min-safe must be within 0..1, got {self.min_safe:g}")

    def command(self) -> str:
        """The ``stealthsim generate`` options that reproduce these levels (no --out, --count)."""
        parts = ["stealthsim generate", f"--seed {self.seed}", f"--style {self.style}"]
        if self.size is not None:
            parts.append(f"--size {self.size[0]} {self.size[1]}")
        if self.cameras is not None:
            parts.append(f"--cameras {self.cameras[0]}:{self.cameras[1]}")
        if self.guards is not None:
            parts.append(f"--guards {self.guards[0]}:{self.guards[1]}")
        if self.min_safe != DEFAULT_MIN_SAFE:
            parts.append(f"--min-safe {self.min_safe:g}")
        return " ".join(parts)


@dataclass(frozen=True)
class GeneratedLevel:
    """One generated level: its YAML text and what was measured on it."""

    index: int
    name: str
    style: str
    text: str
    level: Level
    safe_share: float  # share of the SAFE_RUNS entry phases solvable unseen
    period: int  # the enemies' common period (steps)
    attempts: int  # drafts drawn until this one passed

    @property
    def file_name(self) -> str:
        """The level's file name, ``<name>.yaml``."""
        return f"{self.name}.yaml"
