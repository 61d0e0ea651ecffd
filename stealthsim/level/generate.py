"""Random levels on demand (``stealthsim generate``): rooms, halls and mazes, solvable by design.

Every level is drawn from its own random stream, ``numpy.random.default_rng(SeedSequence([seed,
index]))``, so level ``index`` of seed ``seed`` is the same whatever ``--count`` is and whichever
other levels are generated, and two seeds give independent sets. A draft is built on a cell grid in
a canonical frame (corridors run east-west, the start is near the south-west corner), the enemies
are placed on free cells, the whole thing is turned by a random symmetry of the rectangle, and the
result is judged on the compiled world exactly as every other tool sees it:

* the start is not seen at t = 0 and the exact search solves the level from phase 0
  (:func:`~stealthsim.planners.search.plan_optimal`), so ``expect: {solvable: true}`` holds;
* the share of :data:`SAFE_RUNS` entry phases spread over the enemies' cycle
  (:func:`~stealthsim.agent.replay.entry_phases`) from which the goal can be reached unseen
  (:func:`~stealthsim.planners.search.entry_safety`) is at least ``min_safe``; it is recorded,
  rounded down to a tenth, as ``expect: {safe_phases: {min: ...}}``.

A draft that fails is thrown away and the next one is drawn from the same stream, so the outcome
is still a function of ``(seed, index, options)`` alone. The YAML text is finally read back through
the real loader and checks (what ``stealthsim check`` runs) and must give the same level.

Guard speeds are 0.5 or 1 and paths join cell centres along the grid, so every guard's cycle is a
whole number of steps; route lengths are trimmed (by at most a few cells) so that every cycle and
every camera's sweep period divide one common period of at most :data:`MAX_PERIOD` steps, and the
horizon is ``max(MIN_HORIZON, period)``.

This module never prints; :func:`write_levels` writes through :mod:`stealthsim.io`'s atomic
writers.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import stealthsim
from stealthsim.constants import HEADING_NAMES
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

_GUARD_SPEEDS = (0.5, 0.5, 1.0)
_CAMERA_FOVS = (45, 60, 75, 90)
_GUARD_FOVS = (60, 90, 90, 120)
_MIN_KEEP = 0.6  # a guard route may be trimmed to this share of its length, no shorter
_QUADRANT = (45, 135, 225, 315)  # the open quadrant of a corner cell: NE, NW, SW, SE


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
        return f"{self.name}.yaml"


def parse_range(text: str, option: str) -> tuple[int, int]:
    """``"A:B"`` (or ``"N"`` for ``N:N``) as an inclusive ``(A, B)``; one-line error otherwise."""
    parts = text.strip().split(":")
    try:
        if len(parts) not in (1, 2) or not all(p.strip().isdigit() for p in parts):
            raise ValueError
        low, high = int(parts[0]), int(parts[-1])
    except ValueError:
        raise StealthsimError(
            f"{option}: expected a range A:B of two whole numbers >= 0 (or one number), "
            f"got {text!r}"
        ) from None
    if low > high:
        raise StealthsimError(
            f"{option} {text}: the low end {low} is larger than the high end {high}"
        )
    if high > MAX_ENEMIES:
        raise StealthsimError(f"{option} {text}: at most {MAX_ENEMIES} per level")
    return low, high


def style_of(index: int, style: str) -> str:
    """The style of level ``index``: ``style`` itself, or for ``mix`` rooms, hall, maze in turn."""
    return STYLES[index % len(STYLES)] if style == MIX else style


def level_name(seed: int, index: int, style: str) -> str:
    """The slug of level ``index`` (``gen-rooms-s7-003``); files are named after it."""
    return f"gen-{style}-s{seed}-{index:03d}"


def generate_level(index: int, options: GenerateOptions | None = None) -> GeneratedLevel:
    """Generate level ``index`` of ``options.seed``; the same arguments give the same text.

    Raises
    ------
    StealthsimError
        When :data:`MAX_ATTEMPTS` drafts in a row fail (too many enemies for the map, or a
        ``min_safe`` that the style cannot reach).
    """
    options = options or GenerateOptions()
    if index < 0:
        raise StealthsimError(f"level index must be >= 0, got {index}")
    style = style_of(index, options.style)
    rng = np.random.default_rng(np.random.SeedSequence([options.seed, index]))
    name = level_name(options.seed, index, style)
    for attempt in range(1, MAX_ATTEMPTS + 1):
        result = _attempt(rng, name, style, options)
        if result is not None:
            return _finish(result, index, name, style, options, attempt)
    size = f"{options.size[0]}x{options.size[1]}" if options.size else "default-size"
    raise StealthsimError(
        f"{name}: no {size} {style} level with a safe share >= {options.min_safe:g} in "
        f"{MAX_ATTEMPTS} attempts; ask for fewer enemies, a larger --size or a lower --min-safe"
    )


def generate_levels(count: int, options: GenerateOptions | None = None) -> Iterator[GeneratedLevel]:
    """Levels ``0 .. count-1`` of ``options.seed``, one at a time."""
    for index in range(count):
        yield generate_level(index, options)


def write_levels(
    out: str | os.PathLike[str],
    count: int,
    options: GenerateOptions | None = None,
    on_level: Callable[[GeneratedLevel, Path], None] | None = None,
) -> list[Path]:
    """Write ``count`` levels as ``OUT/NAME.yaml`` (atomically), overwriting only those files.

    ``on_level(level, path)`` is called after each file is written (for progress output).
    """
    from stealthsim.io import make_dirs, write_text

    if count < 1:
        raise StealthsimError(f"--count must be >= 1, got {count}")
    folder = make_dirs(out)
    paths = []
    for generated in generate_levels(count, options):
        path = write_text(folder / generated.file_name, generated.text)
        paths.append(path)
        if on_level is not None:
            on_level(generated, path)
    return paths


# -- one draft ------------------------------------------------------------------------------------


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


@dataclass
class _Candidate:
    data: dict
    level: Level
    safe_share: float
    period: int
    summary: str


def _attempt(
    rng: np.random.Generator, name: str, style: str, options: GenerateOptions
) -> _Candidate | None:
    """Draw one draft from ``rng``; the candidate when it passes every test, else None."""
    from stealthsim.agent.replay import entry_phases
    from stealthsim.planners.search import entry_safety, plan_optimal
    from stealthsim.world import compile_level
    from stealthsim.world.enemies import common_period

    if options.size is not None:
        width, height = options.size
    else:
        width = int(rng.integers(DEFAULT_WIDTH[0], DEFAULT_WIDTH[1] + 1))
        height = int(rng.integers(DEFAULT_HEIGHT[0], DEFAULT_HEIGHT[1] + 1))
    lo, hi = options.cameras or DEFAULT_CAMERAS[style]
    n_cameras = int(rng.integers(lo, hi + 1))
    lo, hi = options.guards or DEFAULT_GUARDS[style]
    n_guards = int(rng.integers(lo, hi + 1))
    # halls run along the longer side more often than not; rooms and mazes either way
    long_side = 0.75 if style == "hall" else 0.5
    transpose = bool(rng.random() < (long_side if height > width else 1 - long_side))
    w, h = (height, width) if transpose else (width, height)

    draft = _BUILDERS[style](rng, w, h, n_guards)
    if draft is None:
        return None
    draft.near_path = _near_path(draft.walls, draft.start, draft.goal)
    if draft.near_path is None:  # the goal cannot be reached at all
        return None
    guards = _pick_guards(rng, draft, n_guards)
    if guards is None:
        return None
    cameras = _place_cameras(rng, draft, n_cameras)
    if cameras is None:
        return None
    period = _fit_period(rng, guards, cameras)
    if period is None:
        return None

    data = _level_data(name, draft, guards, cameras, transpose, rng)
    level = Level.model_validate(data)
    cycle = common_period(level)
    if cycle is None or cycle > MAX_PERIOD:  # pragma: no cover - _fit_period makes it divide
        return None
    data["horizon"] = max(MIN_HORIZON, cycle)
    level = Level.model_validate(data)
    world = compile_level(level)
    sx, sy = int(world.start[0]), int(world.start[1])
    if world.fov[0, sy, sx]:
        return None
    # phase 0 within the horizon (as `batch` checks `solvable`); a phase solvable there is safe
    # for entry_safety too, which allows as many steps or more
    if not plan_optimal(world).solvable:
        return None
    phases = entry_phases(world, SAFE_RUNS)
    share = float((1 + entry_safety(world, phases[1:]).sum()) / len(phases))
    if share < options.min_safe - 1e-9:
        return None
    nx, ny = draft.grid[::-1] if transpose else draft.grid
    summary = draft.summary.format(
        grid=f"{nx} x {ny}", runs="north-south" if transpose else "east-west"
    )
    return _Candidate(data, level, share, cycle, summary)


def _finish(
    cand: _Candidate, index: int, name: str, style: str, options: GenerateOptions, attempts: int
) -> GeneratedLevel:
    """Render the text, and read it back through the real loader and checks."""
    from stealthsim.level.loader import read_source
    from stealthsim.world import check_source

    share_floor = math.floor(cand.safe_share * 10 + 1e-9) / 10
    cand.data["expect"] = {"solvable": True, "safe_phases": {"min": share_floor}}
    n_cam, n_guard = len(cand.data.get("cameras", [])), len(cand.data.get("guards", []))
    safe = round(cand.safe_share * SAFE_RUNS)
    header = [
        f"# yaml-language-server: $schema={SCHEMA_REF}",
        f"# Generated by stealthsim {stealthsim.__version__}, level {index} of:",
        f"#   {options.command()}",
        "# (the same command and version write the same bytes; see docs/generate.md).",
        f"# Style {style}: {cand.summary};",
        f"# {_plural(n_cam, 'camera')} and {_plural(n_guard, 'guard')}, repeating every "
        f"{cand.period} steps. The exact search reaches",
        f"# the goal unseen from {safe} of {SAFE_RUNS} entry phases spread over that cycle "
        f"(safe share {cand.safe_share:.1f}).",
    ]
    text = "\n".join(header) + "\n" + _yaml(cand.data)
    source = read_source(f"{name}.yaml", text)
    level = check_source(source)
    if level != Level.model_validate(cand.data):  # pragma: no cover - the writer is exact
        raise AssertionError(f"{name}: the written YAML does not read back as the generated level")
    return GeneratedLevel(index, name, style, text, level, cand.safe_share, cand.period, attempts)


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


# -- styles ---------------------------------------------------------------------------------------


def _split(rng: np.random.Generator, total: int, lo: int, hi: int) -> list[tuple[int, int]] | None:
    """Cut ``total`` cells into parts of ``lo``..~``hi`` cells with one wall cell between them.

    Returns the ``[start, end)`` interval of every part; None when not even one part fits.
    """
    k_lo = max(1, math.ceil((total + 1) / (hi + 1)))
    k_hi = (total + 1) // (lo + 1)
    if k_hi < 1:
        return None
    k = int(rng.integers(k_lo, max(k_lo, k_hi) + 1)) if k_lo <= k_hi else k_hi
    inner = total - (k - 1)
    sizes = lo + rng.multinomial(inner - k * lo, np.full(k, 1.0 / k))
    out, x = [], 0
    for s in sizes:
        out.append((x, x + int(s)))
        x += int(s) + 1
    return out


def _pingpong(points: list[tuple[int, int]]) -> _Route:
    """A pingpong route along ``points`` and its variants trimmed at the far end."""
    points = _simplify(points)
    total = _path_length(points)
    shortest = max(3, math.ceil(_MIN_KEEP * total))
    return _Route("pingpong", {n: _trim(points, n) for n in range(total, shortest - 1, -1)})


def _line(a: tuple[int, int], b: tuple[int, int], at: float, toward_b: bool) -> _Route:
    """Back and forth between ``a`` and ``b``, setting out from the share ``at`` of the way.

    Written as a ``loop`` through the far end and back (``[m, b, a]``: m to b, b to a, a to m),
    which moves exactly like a pingpong guard that started at m. Variants trim the ``a`` end.
    """
    total = _path_length([a, b])
    dx, dy = int(np.sign(b[0] - a[0])), int(np.sign(b[1] - a[1]))
    variants: dict[int, list[tuple[int, int]]] = {}
    for n in range(total, max(3, math.ceil(_MIN_KEEP * total)) - 1, -1):
        a2 = (b[0] - dx * n, b[1] - dy * n)
        k = min(round(at * n), n - 1)
        m = (a2[0] + dx * k, a2[1] + dy * k)
        pts = [m, b, a2] if toward_b else [m, a2, b]
        variants[2 * n] = _simplify(pts) if m != a2 else [a2, b]
    return _Route("loop", variants)


def _loop_rect(x0: int, y0: int, a: int, b: int, corner: int, reverse: bool) -> _Route:
    """A rectangular loop of ``a x b`` cells (corner to corner) and smaller centred variants."""
    variants: dict[int, list[tuple[int, int]]] = {}
    for aa in range(a, max(2, math.ceil(_MIN_KEEP * a)) - 1, -1):
        for bb in range(b, max(2, math.ceil(_MIN_KEEP * b)) - 1, -1):
            n = 2 * (aa + bb)
            if n in variants:
                continue
            ox, oy = x0 + (a - aa) // 2, y0 + (b - bb) // 2
            pts = [(ox, oy), (ox + aa, oy), (ox + aa, oy + bb), (ox, oy + bb)]
            pts = pts[corner:] + pts[:corner]
            variants[n] = pts[::-1] if reverse else pts
    return _Route("loop", variants)


def _rooms(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """A grid of rooms joined by doors (a random spanning tree plus a few extra doors)."""
    xs, ys = _split(rng, w, 5, 13), _split(rng, h, 5, 13)
    if xs is None or ys is None or len(xs) * len(ys) < 2:
        return None
    nx, ny = len(xs), len(ys)
    walls = np.ones((h, w), bool)
    for x0, x1 in xs:
        for y0, y1 in ys:
            walls[y0:y1, x0:x1] = False
    room_of = np.full((h, w), -1, np.int64)
    for i, (x0, x1) in enumerate(xs):
        for j, (y0, y1) in enumerate(ys):
            room_of[y0:y1, x0:x1] = i * ny + j

    edges = [((i, j), (i + 1, j)) for i in range(nx - 1) for j in range(ny)]
    edges += [((i, j), (i, j + 1)) for i in range(nx) for j in range(ny - 1)]
    parent = list(range(nx * ny))

    def root(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    doors = []
    for e in rng.permutation(len(edges)):
        (i, j), (k, m) = edges[int(e)]
        a, b = root(i * ny + j), root(k * ny + m)
        if a != b or rng.random() < 0.3:
            parent[a] = b
            doors.append(edges[int(e)])
    doors.sort()
    centres = {
        (i, j): (
            x0 + int(rng.integers(1, x1 - x0 - 1)),
            y0 + int(rng.integers(1, y1 - y0 - 1)),
        )
        for i, (x0, x1) in enumerate(xs)
        for j, (y0, y1) in enumerate(ys)
    }
    start_room = (0, 0)
    routes: list[_Route] = []
    fallback: list[_Route] = []
    for (i, j), (k, m) in doors:
        if k == i + 1:  # a door in the wall column between rooms (i, j) and (i + 1, j)
            lo, hi = ys[j]
            width = min(int(rng.choice([1, 2, 2, 3])), hi - lo)
            d0 = lo + int(rng.integers(0, hi - lo - width + 1))
            walls[d0 : d0 + width, xs[i][1]] = False
            yd = d0 + int(rng.integers(0, width))
            (ax, ay), (bx, by) = centres[(i, j)], centres[(k, m)]
            pts = [(ax, ay), (ax, yd), (bx, yd), (bx, by)]
        else:  # a door in the wall row between rooms (i, j) and (i, j + 1)
            lo, hi = xs[i]
            width = min(int(rng.choice([1, 2, 2, 3])), hi - lo)
            d0 = lo + int(rng.integers(0, hi - lo - width + 1))
            walls[ys[j][1], d0 : d0 + width] = False
            xd = d0 + int(rng.integers(0, width))
            (ax, ay), (bx, by) = centres[(i, j)], centres[(k, m)]
            pts = [(ax, ay), (xd, ay), (xd, by), (bx, by)]
        if start_room in ((i, j), (k, m)):
            # never start in the start room; walk out of the other one
            fallback.append(_pingpong(pts if (i, j) != start_room else pts[::-1]))
        else:
            routes.append(_pingpong(pts if rng.random() < 0.5 else pts[::-1]))
    for i, (x0, x1) in enumerate(xs):
        for j, (y0, y1) in enumerate(ys):
            a, b = x1 - x0 - 3, y1 - y0 - 3
            if (i, j) != start_room and a >= 2 and b >= 2 and rng.random() < 0.5:
                corner = int(rng.integers(4))
                routes.append(_loop_rect(x0 + 1, y0 + 1, a, b, corner, bool(rng.random() < 0.5)))
    if not routes:
        routes = fallback

    sx0, sy0 = xs[0][0], ys[0][0]
    gx0, gx1 = xs[-1]
    gy0, gy1 = ys[-1]
    goal = (int(rng.integers(gx0 + 1, gx1)), int(rng.integers(gy0 + 1, gy1)))
    return _Draft(
        walls=walls,
        start=(sx0, sy0),
        heading=0 if rng.random() < 0.5 else 1,
        goal=goal,
        routes=routes,
        camera_mask=room_of != 0,  # not in the start room (room (0, 0) is number 0)
        summary=f"{{grid}} rooms joined by {len(doors)} doors",
        grid=(nx, ny),
    )


def _hall(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """Long corridors joined end to end (a serpentine), with alcoves to hide in along them."""
    cw = int(rng.choice([2, 3, 3, 4]))  # corridor width
    tb = int(rng.integers(3, 5))  # wall between two corridors
    n_max = min(4, (h + tb) // (cw + tb))
    if n_max < 1:
        return None
    n = int(rng.integers(max(1, n_max - 1), n_max + 1))
    extra = rng.multinomial(h - (n * cw + (n - 1) * tb), np.full(n + 1, 1.0 / (n + 1)))
    xl, xr = int(rng.integers(0, 3)), w - int(rng.integers(0, 3))
    if xr - xl < 10:
        return None
    walls = np.ones((h, w), bool)
    corridors = []  # (y0, y1)
    y = int(extra[0])
    for k in range(n):
        corridors.append((y, y + cw))
        y += cw + (tb + int(extra[k + 1]) if k < n - 1 else 0)
    allowed = np.zeros((h, w), bool)
    for y0, y1 in corridors:
        walls[y0:y1, xl:xr] = False
    # band k lies between corridor k and k + 1; its occupied x (connectors, alcoves)
    taken: dict[int, list[tuple[int, int]]] = {k: [] for k in range(-1, n)}
    for k in range(n - 1):
        top, bottom = corridors[k][1], corridors[k + 1][0]
        x0 = xr - cw if k % 2 == 0 else xl
        walls[top:bottom, x0 : x0 + cw] = False
        taken[k].append((x0 - 1, x0 + cw + 1))
        if rng.random() < 0.35 and xr - xl > 2 * cw + 12:  # a shortcut
            xs = int(rng.integers(xl + cw + 3, xr - cw - 4))
            walls[top:bottom, xs : xs + 2] = False
            taken[k].append((xs - 1, xs + 3))
    allowed |= ~walls
    alcoves = 0
    for k, (y0, y1) in enumerate(corridors):
        for side in (-1, 1):  # below, above
            band = k - 1 if side < 0 else k  # band -1 is the bottom margin, band n-1 the top
            if side < 0:
                room = y0 if k == 0 else y0 - corridors[k - 1][1] - 1
            else:
                room = h - y1 if k == n - 1 else corridors[k + 1][0] - y1 - 1
            depth = min(2, room)
            if depth < 1:
                continue
            x = xl + int(rng.integers(2, 6))
            while x + 2 <= xr - 2:
                aw = int(rng.choice([2, 2, 3]))
                span = (x - 1, x + aw + 1)
                if x + aw <= xr - 2 and all(span[1] <= a or b <= span[0] for a, b in taken[band]):
                    taken[band].append(span)
                    if side < 0:
                        walls[y0 - depth : y0, x : x + aw] = False
                    else:
                        walls[y1 : y1 + depth, x : x + aw] = False
                    alcoves += 1
                x += aw + int(rng.integers(3, 9))

    routes = []
    order = rng.permutation(n)
    for g in range(max(n_guards, 1)):
        k = int(order[g % n])
        y0, _ = corridors[k]
        yc = y0 + (cw // 2 if rng.random() < 0.7 else int(rng.integers(cw)))
        # in the start's corridor the guard turns back well before the start (as in Fig. 9)
        a = (xl + int(rng.integers(5, 8) if k == 0 else rng.integers(1, 5)), yc)
        b = (xr - 1 - int(rng.integers(1, 5)), yc)
        if k == 0 and g < n:
            # the first guard of the start's corridor sets out from the far end
            routes.append(_pingpong([b, a]))
        else:  # back and forth along the corridor, setting out from anywhere on it
            routes.append(_line(a, b, float(rng.uniform(0.0, 1.0)), bool(rng.random() < 0.5)))
    start = (xl, corridors[0][0] + int(rng.integers(cw)))
    last = corridors[-1]
    gx = xr - 1 if (n - 1) % 2 == 0 else xl
    goal = (gx, last[0] + cw // 2)
    return _Draft(
        walls=walls,
        start=start,
        heading=0,
        goal=goal,
        routes=routes,
        camera_mask=allowed,
        summary=f"{_plural(n, 'corridor')} {cw} cells wide running {{runs}}, {alcoves} alcoves",
        sweep_share=0.4,
    )


def _maze(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """A corridor maze (random depth-first tree, some walls knocked out for loops)."""
    c = int(rng.choice([2, 2, 3]))
    nx, ny = (w + 1) // (c + 1), (h + 1) // (c + 1)
    if nx < 2 or ny < 2:
        return None
    widths = c + rng.multinomial(w - (nx * (c + 1) - 1), np.full(nx, 1.0 / nx))
    heights = c + rng.multinomial(h - (ny * (c + 1) - 1), np.full(ny, 1.0 / ny))
    x0s = np.concatenate([[0], np.cumsum(widths + 1)[:-1]]).astype(int)
    y0s = np.concatenate([[0], np.cumsum(heights + 1)[:-1]]).astype(int)

    open_: set[tuple[tuple[int, int], tuple[int, int]]] = set()
    seen = np.zeros((nx, ny), bool)
    stack = [(0, 0)]
    seen[0, 0] = True
    while stack:
        i, j = stack[-1]
        nbrs = [
            (i + di, j + dj)
            for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= i + di < nx and 0 <= j + dj < ny and not seen[i + di, j + dj]
        ]
        if not nbrs:
            stack.pop()
            continue
        nb = nbrs[int(rng.integers(len(nbrs)))]
        seen[nb] = True
        open_.add((min((i, j), nb), max((i, j), nb)))
        stack.append(nb)
    braid = float(rng.uniform(0.08, 0.25))
    for i in range(nx):
        for j in range(ny):
            for nb in ((i + 1, j), (i, j + 1)):
                if nb[0] < nx and nb[1] < ny and rng.random() < braid:
                    open_.add(((i, j), nb))
    walls = np.ones((h, w), bool)
    halls = 0
    if rng.random() < 0.5 and nx > 2 and ny > 2:  # a small open hall: a 2 x 2 block of cells
        i, j = int(rng.integers(nx - 1)), int(rng.integers(ny - 1))
        for e in (((i, j), (i + 1, j)), ((i, j + 1), (i + 1, j + 1))):
            open_.add(e)
        for e in (((i, j), (i, j + 1)), ((i + 1, j), (i + 1, j + 1))):
            open_.add(e)
        walls[y0s[j + 1] - 1, x0s[i + 1] - 1] = False
        halls = 1
    for i in range(nx):
        for j in range(ny):
            walls[y0s[j] : y0s[j] + heights[j], x0s[i] : x0s[i] + widths[i]] = False
    for (i, j), (k, m) in sorted(open_):
        if k == i + 1:
            walls[y0s[j] : y0s[j] + heights[j], x0s[k] - 1] = False
        else:
            walls[y0s[m] - 1, x0s[i] : x0s[i] + widths[i]] = False

    rep = {
        (i, j): (int(x0s[i] + (widths[i] - 1) // 2), int(y0s[j] + (heights[j] - 1) // 2))
        for i in range(nx)
        for j in range(ny)
    }
    adj: dict[tuple[int, int], list[tuple[int, int]]] = {k: [] for k in rep}
    for a, b in sorted(open_):
        adj[a].append(b)
        adj[b].append(a)
    dist_start, _ = _bfs(adj, (0, 0))
    cells = sorted(rep)
    far = [cell for cell in cells if dist_start[cell] >= 4]
    routes = []
    for _ in range(max(n_guards, 1) * 3):
        if not far:
            break
        a = far[int(rng.integers(len(far)))]
        dist_a, prev = _bfs(adj, a)
        ends = [cell for cell in cells if 3 <= dist_a[cell] <= 10]
        if not ends:
            continue
        b = ends[int(rng.integers(len(ends)))]
        chain = [b]
        while chain[-1] != a:
            chain.append(prev[chain[-1]])
        routes.append(_pingpong([rep[cell] for cell in chain[::-1]]))
    if rng.random() < 0.5:
        goal = (w - 1, h - 1)
    else:
        goal = rep[max(cells, key=lambda cell: (dist_start[cell], cell))]
    heading = 0 if ((0, 0), (1, 0)) in open_ else 1
    return _Draft(
        walls=walls,
        start=(0, 0),
        heading=heading,
        goal=goal,
        routes=routes,
        camera_mask=~walls,
        summary=f"a maze of {{grid}} cells, corridors {c} or more cells wide"
        + (", one small hall" if halls else ""),
        sweep_share=0.85,
        grid=(nx, ny),
    )


_BUILDERS = {"rooms": _rooms, "hall": _hall, "maze": _maze}


Cell = tuple[int, int]


def _bfs(adj: dict[Cell, list[Cell]], src: Cell) -> tuple[dict[Cell, int], dict[Cell, Cell]]:
    """Steps from ``src`` to every maze cell (unreached: 2**30) and each one's predecessor."""
    dist = {src: 0}
    prev: dict[tuple[int, int], tuple[int, int]] = {}
    queue = [src]
    for cell in queue:
        for nb in adj[cell]:
            if nb not in dist:
                dist[nb] = dist[cell] + 1
                prev[nb] = cell
                queue.append(nb)
    for cell in adj:
        dist.setdefault(cell, 1 << 30)
    return dist, prev


# -- enemies --------------------------------------------------------------------------------------


def _pick_guards(rng: np.random.Generator, draft: _Draft, n: int) -> list[_Guard] | None:
    """``n`` guards on the draft's routes (reused, reversed, when there are fewer routes).

    None when a guard would set out within its view range of the start (a pingpong route is
    walked the other way instead, when that helps).
    """
    if n == 0:
        return []
    routes = [r for r in draft.routes if r.variants]  # a route too short has no variant
    if not routes:
        return None
    near = draft.near_path if draft.near_path is not None else ~draft.walls
    weights = [1.0 + 4.0 * _on(near, r.variants[r.length]) for r in routes]
    order = _weighted_order(rng, weights)
    guards = []
    for g in range(n):
        route = routes[order[g % len(order)]]
        if g >= len(order):  # a second guard on a route walks it the other way round
            route = _reversed(route)
        view = int(rng.integers(3, 6))
        if _near(route, draft.start, view):
            if route.mode == "loop" or _near(_reversed(route), draft.start, view):
                return None
            route = _reversed(route)
        guards.append(
            _Guard(route, float(rng.choice(_GUARD_SPEEDS)), view, int(rng.choice(_GUARD_FOVS)))
        )
    return guards


def _reversed(route: _Route) -> _Route:
    return _Route(route.mode, {k: v[::-1] for k, v in route.variants.items()})


def _near(route: _Route, cell: tuple[int, int], view: int) -> bool:
    """Whether the route's longest variant sets out within ``view + 1.5`` cells of ``cell``."""
    x, y = route.variants[route.length][0]
    return math.hypot(x - cell[0], y - cell[1]) <= view + 1.5


def _weighted_order(rng: np.random.Generator, weights: list[float]) -> list[int]:
    """All indices of ``weights`` in a random order, heavier ones earlier (no replacement)."""
    if not weights:
        return []
    p = np.asarray(weights, float)
    return [int(i) for i in rng.choice(len(p), size=len(p), replace=False, p=p / p.sum())]


def _on(mask: np.ndarray, points: list[tuple[int, int]]) -> float:
    """Share of the cells along the axis-aligned path ``points`` that ``mask`` marks."""
    cells = [points[0]]
    for (ax, ay), (bx, by) in zip(points, points[1:], strict=False):
        n = abs(bx - ax) + abs(by - ay)
        dx, dy = int(np.sign(bx - ax)), int(np.sign(by - ay))
        cells += [(ax + dx * k, ay + dy * k) for k in range(1, n + 1)]
    return float(np.mean([mask[y, x] for x, y in cells]))


def _dilate(mask: np.ndarray, steps: int) -> np.ndarray:
    """``mask`` grown by ``steps`` cells (4-neighbourhood)."""
    out = mask.copy()
    for _ in range(steps):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


def _distances(walls: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
    """Walking distance (4-neighbourhood, free cells) from ``cell`` to every cell; -1 unreached."""
    free = ~walls
    dist = np.full(walls.shape, -1, np.int64)
    front = np.zeros(walls.shape, bool)
    front[cell[1], cell[0]] = True
    d = 0
    while front.any():
        dist[front] = d
        d += 1
        front = _dilate(front, 1) & free & (dist < 0)
    return dist


def _near_path(
    walls: np.ndarray, start: tuple[int, int], goal: tuple[int, int]
) -> np.ndarray | None:
    """Cells on a path from start to goal at most ~30 % longer than the shortest; None if none."""
    ds, dg = _distances(walls, start), _distances(walls, goal)
    shortest = ds[goal[1], goal[0]]
    if shortest < 0:
        return None
    slack = max(4, int(0.3 * shortest))
    return (ds >= 0) & (dg >= 0) & (ds + dg <= shortest + slack)


def _corners(walls: np.ndarray) -> np.ndarray:
    """int [H, W]: the open quadrant (index into _QUADRANT) of each free corner cell, else -1."""
    pad = np.pad(walls, 1, constant_values=True)
    left, right = pad[1:-1, :-2], pad[1:-1, 2:]
    down, up = pad[:-2, 1:-1], pad[2:, 1:-1]
    free = ~walls
    out = np.full(walls.shape, -1, np.int64)
    for q, (a, b, c, d) in enumerate(
        ((left, down, right, up), (right, down, left, up), (right, up, left, down),
         (left, up, right, down))
    ):  # fmt: skip
        out[free & a & b & ~c & ~d & (out < 0)] = q
    return out


def _place_cameras(rng: np.random.Generator, draft: _Draft, n: int) -> list[_Camera] | None:
    """``n`` cameras in free corners (else beside a wall), away from the start and each other."""
    if n == 0:
        return []
    walls = draft.walls
    h, w = walls.shape
    ys, xs = np.mgrid[0:h, 0:w]
    sx, sy = draft.start
    gx, gy = draft.goal
    away = (np.hypot(xs - sx, ys - sy) > 7) & ~((xs == gx) & (ys == gy)) & draft.camera_mask
    corners = _corners(walls)
    pad = np.pad(walls, 1, constant_values=True)
    # beside a wall: look away from it (east when the wall is west of the cell, ...)
    beside = np.full(walls.shape, -1, np.int64)
    for heading, blocked in ((0, pad[1:-1, :-2]), (90, pad[:-2, 1:-1]), (180, pad[1:-1, 2:]),
                             (270, pad[2:, 1:-1])):  # fmt: skip
        beside[~walls & blocked & (beside < 0)] = heading
    chosen: list[tuple[int, int, int]] = []  # x, y, central heading
    for cells, heading_of in (
        (np.argwhere(away & (corners >= 0)), lambda y, x: _QUADRANT[corners[y, x]]),
        (np.argwhere(away & (beside >= 0)), lambda y, x: int(beside[y, x])),
    ):
        near = draft.near_path if draft.near_path is not None else ~walls
        reach = _dilate(near, 2)
        for k in _weighted_order(rng, [6.0 if reach[y, x] else 1.0 for y, x in cells]):
            if len(chosen) == n:
                break
            y, x = (int(v) for v in cells[int(k)])
            if all(math.hypot(x - cx, y - cy) >= 4 for cx, cy, _ in chosen):
                chosen.append((x, y, heading_of(y, x)))
    if len(chosen) < n:
        return None
    cameras = []
    for x, y, centre in chosen:
        cam = _Camera((x, y), int(rng.integers(3, 7)), int(rng.choice(_CAMERA_FOVS)))
        if rng.random() < draft.sweep_share:
            half = int(rng.choice([30, 45]))
            ends = (centre - half, centre + half)
            cam.sweep = ends if rng.random() < 0.5 else ends[::-1]
        else:
            cam.heading = centre + int(rng.choice([-15, 0, 15]))
        cameras.append(cam)
    return cameras


def _fit_period(
    rng: np.random.Generator, guards: list[_Guard], cameras: list[_Camera]
) -> int | None:
    """Choose the common period P and trim every guard route so that its cycle divides P.

    P is the smallest multiple of 12 up to :data:`MAX_PERIOD` that keeps (nearly) the most route
    length; sweeping cameras get periods of 24..120 steps dividing P.
    """
    sweeping = [c for c in cameras if c.sweep is not None]
    if guards:
        best: list[tuple[float, int, list[int]]] = []
        for p in range(12, MAX_PERIOD + 1, 12):
            if sweeping and not _divisors(p):
                continue
            keep = []
            for g in guards:
                fits = [n for n in g.route.variants if p % (g.factor * n) == 0]
                if not fits:
                    break
                keep.append(max(fits))
            else:
                score = sum(k / g.route.length for k, g in zip(keep, guards, strict=True))
                best.append((score, p, keep))
        if not best:
            return None
        top = max(s for s, _, _ in best)
        score, period, keep = next(b for b in best if b[0] >= top * 0.97 - 1e-9)
        for g, n in zip(guards, keep, strict=True):
            g.path = g.route.variants[n]
    else:
        period = int(rng.choice([240, 360, 480, 720]))
    for cam in sweeping:
        cam.period = int(rng.choice(_divisors(period)))
    return period


def _divisors(p: int) -> list[int]:
    return [d for d in range(24, 121) if p % d == 0]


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


# -- the symmetry and the YAML --------------------------------------------------------------------


def _level_data(
    name: str,
    draft: _Draft,
    guards: list[_Guard],
    cameras: list[_Camera],
    transpose: bool,
    rng: np.random.Generator,
) -> dict:
    """The level as YAML-keyed data, after a random symmetry of the rectangle."""
    walls = draft.walls.T if transpose else draft.walls
    h, w = walls.shape
    flip_x, flip_y = bool(rng.random() < 0.5), bool(rng.random() < 0.5)
    if flip_x:
        walls = walls[:, ::-1]
    if flip_y:
        walls = walls[::-1, :]

    def cell(p: tuple[int, int]) -> list[float]:
        x, y = (p[1], p[0]) if transpose else p
        x, y = (w - 1 - x if flip_x else x), (h - 1 - y if flip_y else y)
        return [x + 0.5, y + 0.5]

    def angle(a: int) -> int:
        a = 90 - a if transpose else a
        a = 180 - a if flip_x else a
        return -a if flip_y else a

    data: dict = {
        "version": 1,
        "name": name,
        "size": [w, h],
        "horizon": MIN_HORIZON,
        "start": {
            "at": cell(draft.start),
            "heading": HEADING_NAMES[angle(90 * draft.heading) // 90 % 4],
        },
        "goal": {"at": cell(draft.goal), "radius": 1.0},
        "walls": [{"rect": list(r)} for r in _rects(np.ascontiguousarray(walls))],
    }
    if cameras:
        data["cameras"] = []
        for cam in cameras:
            entry: dict = {"at": cell(cam.cell), "range": cam.range, "fov": cam.fov}
            if cam.sweep is not None:
                a, b = angle(cam.sweep[0]), angle(cam.sweep[1])
                shift = 360 * math.floor(a / 360)  # 'from' in [0, 360), the sweep unchanged
                entry["sweep"] = {"from": a - shift, "to": b - shift, "period": cam.period}
            else:
                entry["heading"] = angle(cam.heading or 0) % 360
            data["cameras"].append(entry)
    if guards:
        data["guards"] = [
            {
                "path": [cell(p) for p in g.path],
                "speed": g.speed,
                "mode": g.route.mode,
                "range": g.range,
                "fov": g.fov,
            }
            for g in guards
        ]
    return data


def _rects(walls: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Wall cells as rectangles ``(x, y, width, height)``: row runs merged upwards."""
    h, w = walls.shape
    open_: dict[tuple[int, int], int] = {}  # (x0, x1) -> first row
    rects = []
    for y in range(h + 1):
        runs: list[tuple[int, int]] = []
        if y < h:
            d = np.diff(np.concatenate([[0], walls[y].astype(np.int8), [0]]))
            starts, ends = np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist()
            runs = list(zip(starts, ends, strict=True))
        for run in list(open_):
            if run not in runs:
                y0 = open_.pop(run)
                rects.append((run[0], y0, run[1] - run[0], y - y0))
        for run in runs:
            open_.setdefault(run, y)
    return sorted(rects, key=lambda r: (r[1], r[0]))


def _num(v: float | int) -> str:
    return repr(float(v)) if isinstance(v, float) else str(int(v))


def _point(p: list[float]) -> str:
    return f"[{_num(p[0])}, {_num(p[1])}]"


def _yaml(data: dict) -> str:
    """The level data as YAML in the shipped levels' layout (flow style for short items)."""
    lines = [
        f"version: {data['version']}",
        f"name: {data['name']}",
        f"size: [{data['size'][0]}, {data['size'][1]}]",
        f"horizon: {data['horizon']}",
        f"start: {{at: {_point(data['start']['at'])}, heading: {data['start']['heading']}}}",
        f"goal: {{at: {_point(data['goal']['at'])}, radius: {_num(data['goal']['radius'])}}}",
        "walls:",
    ]
    lines += [f"  - rect: [{', '.join(str(v) for v in wall['rect'])}]" for wall in data["walls"]]
    if data.get("cameras"):
        lines.append("cameras:")
        for cam in data["cameras"]:
            lines += [
                f"  - at: {_point(cam['at'])}",
                f"    range: {cam['range']}",
                f"    fov: {cam['fov']}",
            ]
            if "sweep" in cam:
                s = cam["sweep"]
                sweep = f"{{from: {s['from']}, to: {s['to']}, period: {s['period']}}}"
                lines.append(f"    sweep: {sweep}")
            else:
                lines.append(f"    heading: {cam['heading']}")
    if data.get("guards"):
        lines.append("guards:")
        for g in data["guards"]:
            flow = f"  - path: [{', '.join(_point(p) for p in g['path'])}]"
            if len(flow) <= 99:
                lines.append(flow)
            else:
                lines.append("  - path:")
                lines += [f"      - {_point(p)}" for p in g["path"]]
            lines += [
                f"    speed: {_num(g['speed'])}",
                f"    mode: {g['mode']}",
                f"    range: {g['range']}",
                f"    fov: {g['fov']}",
            ]
    if data.get("expect"):
        e = data["expect"]
        lines += [
            "expect:",
            f"  solvable: {str(e['solvable']).lower()}",
            f"  safe_phases: {{min: {_num(e['safe_phases']['min'])}}}",
        ]
    return "\n".join(lines) + "\n"
