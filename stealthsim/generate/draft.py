"""The generator's working parts: a draft level in the canonical frame and the paths on it.

A style builder (:mod:`~stealthsim.generate.styles`) returns a :class:`_Draft` (walls,
start, goal, candidate guard :class:`_Route` s, where cameras may go); the enemies
(:mod:`~stealthsim.generate.enemies`) turn it into :class:`_Guard` s and :class:`_Camera` s;
a draft that passes every test becomes a :class:`_Candidate`. The path helpers at the end simplify,
measure and trim the axis-aligned cell paths the routes are made of.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from stealthsim.level.schema import Level


@dataclass
class _Camera:
    cell: tuple[int, int]
    range: int
    fov: int
    heading: int | None = None
    sweep: tuple[int, int] | None = None  # (from, to); the period is set with the common period
    period: int = 0


@dataclass
class _Route:
    """A guard route on cell centres: every trimmed variant, keyed by its length (cells)."""

    mode: str  # pingpong | loop
    variants: dict[int, list[tuple[int, int]]]

    @property
    def length(self) -> int:
        return max(self.variants)


@dataclass
class _Guard:
    route: _Route
    speed: float
    range: int
    fov: int
    path: list[tuple[int, int]] = field(default_factory=list)

    @property
    def factor(self) -> int:
        """Steps of one cycle per cell of route length."""
        return (2 if self.route.mode == "pingpong" else 1) * round(1 / self.speed)


@dataclass
class _Draft:
    """A level in the canonical frame, cells ``[y, x]`` with y up."""

    walls: np.ndarray
    start: tuple[int, int]
    heading: int  # index into HEADING_NAMES
    goal: tuple[int, int]
    routes: list[_Route]
    camera_mask: np.ndarray  # cells where cameras may go
    summary: str  # "{grid}" stands for "nx x ny", "{runs}" for the corridors' direction
    sweep_share: float = 0.5  # chance that a camera sweeps
    grid: tuple[int, int] = (1, 1)  # rooms or maze cells across and up
    # cells near some short path from the start to the goal (set by _attempt): enemies are
    # drawn there more often, so that they matter
    near_path: np.ndarray | None = None
    speeds: tuple[float, ...] | None = None  # guard speeds to draw from (None: the usual)


@dataclass
class _Candidate:
    data: dict
    level: Level
    safe_share: float
    period: int
    summary: str


# -- paths ----------------------------------------------------------------------------------------


def _simplify(points: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Drop repeated points and the middle of straight runs."""
    out: list[tuple[int, int]] = []
    for p in points:
        if out and p == out[-1]:
            continue
        if len(out) >= 2:
            (ax, ay), (bx, by) = out[-2], out[-1]
            if (bx - ax) * (p[1] - by) == (by - ay) * (p[0] - bx):  # collinear
                if (bx - ax) * (p[0] - bx) >= 0 and (by - ay) * (p[1] - by) >= 0:
                    out[-1] = p
                    continue
        out.append(p)
    return out


def _path_length(points: list[tuple[int, int]]) -> int:
    return sum(
        abs(bx - ax) + abs(by - ay) for (ax, ay), (bx, by) in zip(points, points[1:], strict=False)
    )


def _trim(points: list[tuple[int, int]], n: int) -> list[tuple[int, int]]:
    """The first ``n`` cells of the axis-aligned path ``points``."""
    out = [points[0]]
    left = n
    for (ax, ay), (bx, by) in zip(points, points[1:], strict=False):
        seg = abs(bx - ax) + abs(by - ay)
        if seg >= left:
            dx, dy = np.sign(bx - ax), np.sign(by - ay)
            out.append((ax + int(dx) * left, ay + int(dy) * left))
            break
        out.append((bx, by))
        left -= seg
    return _simplify(out)
