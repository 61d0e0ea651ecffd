"""The first-time player: a planner that knows only what it has seen.

The exact search (:mod:`stealthsim.planners.search`) knows every guard's route before it meets the
guard; this player does not. It knows the map (walls, start, goal: they are on screen) and, each
step, only what lies in its own line of sight:

* **observe** -- its view is every cell whose centre is in line of sight from its own cell's
  centre (the world's wall rule, :func:`~stealthsim.world.visibility.line_of_sight`) within
  :attr:`FirstTimeConfig.view_radius`. It sees every enemy standing in a cell of its view (pose,
  kind, cone range and angle: cones are drawn on screen) and which cells of its view are seen
  right now (the cone on the floor). Nothing else of the world is read: not the frames outside its
  view, not unseen enemies, not the level's name or file, not the routes, not the enemy count.
* **remember** -- each enemy it has seen, with the step it was first and last seen, its last pose,
  a guard's speed and a camera's angular rate, sweep extremes and whether it was seen to reverse.
* **predict** -- a swappable model (:data:`PREDICTORS`) turns the memory into a danger grid
  ``danger[k, y, x]``: cells predicted seen at step ``t + k``. Cones of predicted poses are painted
  with exactly the world's seeing rule (per-position line of sight, cached).
* **plan** -- a receding-horizon space-time breadth-first search over that grid (the exact
  search's dynamics, one step per action) from the current cell and heading; it takes the first
  action of the plan and plans again next step.

:func:`play` runs it from the start at one entry phase, judged by the real world (the agent's own
:func:`~stealthsim.agent.dynamics.step`); :func:`firsttime_runs` plays every entry phase and
tells which enemy caught it and how long before the player had first seen that enemy, the
*unfair moments* (:func:`stealthsim.metrics.fairness.unfair_moments`).
"""

from __future__ import annotations

import copy
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim.constants import (
    CAMERA,
    ENEMY_KIND_NAMES,
    GUARD,
    HEADING_DX,
    HEADING_DY,
    REASON_NAMES,
    REASON_OF_OUTCOME,
    Reason,
)
from stealthsim.errors import StealthsimError
from stealthsim.metrics.fairness import UNFAIR_STEPS, fair_share, unfair_moments
from stealthsim.trajectory import Trajectory
from stealthsim.world.distances import walking_distances
from stealthsim.world.visibility import (
    clip_range,
    map_reach,
    segments_clear,
    stencil,
    wall_counts,
)
from stealthsim.world.world import World

_EPS = 1e-9  # the seeing rule's tolerance (stealthsim.world.visibility)
_KEY = 1e6  # positions are told apart to a millionth of a cell, as enemy_view does


@dataclass(frozen=True)
class FirstTimeConfig:
    """How the first-time player sees, remembers, predicts and plans."""

    view_radius: float | None = None
    """How far the player sees, in cells from its cell's centre (``None``: all in line of sight)."""
    predict: str = "velocity"
    """Prediction model of remembered enemies, a key of :data:`PREDICTORS`."""
    memory: int = 24
    """Steps a guard out of view is still predicted after it was last seen, then forgotten."""
    horizon: int = 32
    """Steps the receding-horizon search looks ahead."""
    assumed_speed: float = 1.0
    """A guard's speed (cells per step) before it has been seen to move: the player's own."""
    guard_turns: bool = False
    """Also fear each guard's cone turned back (a guard may turn round at the end of its walk)."""
    unfair_steps: int = UNFAIR_STEPS
    """A capture is an unfair moment when the player first saw the enemy fewer steps before."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for a value a user could pass."""
        if self.view_radius is not None and not self.view_radius > 0:
            raise StealthsimError(f"view radius must be > 0 cells, got {self.view_radius}")
        if self.predict not in PREDICTORS:
            raise StealthsimError(
                f"unknown prediction {self.predict!r} (choose from {', '.join(PREDICTORS)})"
            )
        for name in ("memory", "unfair_steps"):
            if getattr(self, name) < 0:
                raise StealthsimError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.horizon < 1:
            raise StealthsimError(f"planning horizon must be >= 1 step, got {self.horizon}")
        if not self.assumed_speed >= 0:
            raise StealthsimError(f"assumed speed must be >= 0, got {self.assumed_speed}")


# -- what the player sees --------------------------------------------------------------------------


@dataclass
class Sighting:
    """One enemy as the player saw it at one step."""

    enemy: int
    kind: int
    x: float
    y: float
    heading: float
    range_cells: float
    fov_deg: float


@dataclass
class Observation:
    """Everything the player perceives at world step ``t`` standing in cell ``(x, y)``."""

    t: int
    view: np.ndarray
    """bool [H, W]: the cells in its line of sight."""
    enemies: list[Sighting]
    """The enemies standing in a cell of its view, in index order."""
    seen: np.ndarray
    """bool [H, W]: cells of its view seen by some enemy now (the cones on the floor)."""


class Views:
    """Line of sight computed once per position and shared by every run on one map.

    It holds only what the walls determine: the player's view from each cell, and for each enemy
    position and view range the cells it could see (line of sight) with their unit vectors, as
    :func:`~stealthsim.world.visibility.enemy_view` computes them, so a predicted cone is painted
    with the world's own arithmetic.
    """

    def __init__(self, walls: np.ndarray, view_radius: float | None) -> None:
        self.walls = walls
        self.view_radius = view_radius
        h, w = walls.shape
        ys, xs = np.nonzero(~walls)
        self._open_xy = np.column_stack([xs + 0.5, ys + 0.5])
        self._open_flat = ys * w + xs
        self._padded = np.pad(walls, 1, constant_values=True)
        self._counts = wall_counts(self._padded)
        self._player: dict[int, np.ndarray] = {}
        self._index: dict[tuple[int, int, float], int] = {}
        self.starts = np.zeros(16, np.int64)
        self.ends = np.zeros(16, np.int64)
        self.cells = np.zeros(1024, np.int64)
        self.ux = np.zeros(1024)
        self.uy = np.zeros(1024)
        self.norm = np.zeros(1024)
        self.own = np.zeros(1024, np.bool_)
        self._used = 0

    def player(self, x: int, y: int) -> np.ndarray:
        """The cells whose centres the player in cell (x, y) has line of sight to: bool [H, W]."""
        h, w = self.walls.shape
        key = y * w + x
        view = self._player.get(key)
        if view is None:
            targets = self._open_xy
            flat = self._open_flat
            if self.view_radius is not None:
                d2 = ((targets - [x + 0.5, y + 0.5]) ** 2).sum(axis=1)
                keep = d2 <= self.view_radius**2 + _EPS
                targets, flat = targets[keep], flat[keep]
            here = np.array([[x + 0.5, y + 0.5]])
            clear = segments_clear(self._padded, self._counts, here, targets)
            view = np.zeros(h * w, bool)
            view[flat[clear]] = True
            view = view.reshape(h, w)
            self._player[key] = view
        return view

    def position(self, x: float, y: float, range_cells: float) -> int:
        """Index of the enemy position ``(x, y)`` with view range ``range_cells``, added once."""
        key = (round(x * _KEY), round(y * _KEY), float(range_cells))
        index = self._index.get(key)
        if index is None:
            index = len(self._index)
            self._add(index, x, y, range_cells)
            self._index[key] = index
        return index

    def _add(self, index: int, x: float, y: float, range_cells: float) -> None:
        """The candidate cells of one position, as :func:`enemy_view`'s ``_view_block`` has them."""
        walls = self.walls
        h, w = walls.shape
        # no cell lies beyond the map's far corner: a range of 1e308 sees what that reach sees
        here = np.array([[float(x), float(y)]])
        range_cells = clip_range(range_cells, here, walls.shape)
        dx, dy = stencil(range_cells, map_reach(here, walls.shape))
        cell_x = int(math.floor(x)) + dx
        cell_y = int(math.floor(y)) + dy
        vx = cell_x + 0.5 - x
        vy = cell_y + 0.5 - y
        dist2 = vx * vx + vy * vy
        inside = (cell_x >= 0) & (cell_x < w) & (cell_y >= 0) & (cell_y < h)
        open_ = inside & ~walls[np.clip(cell_y, 0, h - 1), np.clip(cell_x, 0, w - 1)]
        cand = open_ & (dist2 <= range_cells * range_cells + _EPS)
        visible = np.zeros(len(dx), bool)
        (idx,) = np.nonzero(cand)
        targets = np.column_stack([cell_x[idx] + 0.5, cell_y[idx] + 0.5])
        visible[idx] = segments_clear(self._padded, self._counts, here, targets)
        own = (dx == 0) & (dy == 0) & open_
        norm = np.sqrt(dist2)
        with np.errstate(divide="ignore", invalid="ignore"):
            ux = np.where(norm > 0, vx / norm, 0.0)
            uy = np.where(norm > 0, vy / norm, 0.0)
        keep = visible | own
        n = int(keep.sum())
        if index >= len(self.starts):
            self.starts = np.resize(self.starts, 2 * len(self.starts))
            self.ends = np.resize(self.ends, 2 * len(self.ends))
        while self._used + n > len(self.cells):
            size = 2 * len(self.cells)
            self.cells, self.ux, self.uy = (
                np.resize(a, size) for a in (self.cells, self.ux, self.uy)
            )
            self.norm, self.own = np.resize(self.norm, size), np.resize(self.own, size)
        lo, hi = self._used, self._used + n
        self.cells[lo:hi] = (cell_y * w + cell_x)[keep]
        self.ux[lo:hi], self.uy[lo:hi], self.norm[lo:hi] = ux[keep], uy[keep], norm[keep]
        self.own[lo:hi] = own[keep]
        self.starts[index], self.ends[index] = lo, hi
        self._used = hi


@nb.njit(cache=True)
def _paint(danger, ks, positions, cos_t, sin_t, cos_half, starts, ends, cells, ux, uy, norm, own):
    """Mark the cells seen from each pose ``(positions[i], heading)`` in ``danger[ks[i]]``.

    ``danger`` is ``bool [K, H * W]``; the test is :func:`enemy_view`'s, term for term.
    """
    for i in range(ks.shape[0]):
        row = danger[ks[i]]
        c, s, lim = cos_t[i], sin_t[i], cos_half[i] - 1e-9
        for j in range(starts[positions[i]], ends[positions[i]]):
            if own[j] or norm[j] <= 1e-9 or ux[j] * c + uy[j] * s >= lim:
                row[cells[j]] = True


def paint_cones(
    views: Views,
    danger: np.ndarray,
    ks: list[int],
    poses: list[tuple[float, float, float]],
    ranges: list[float],
    fovs: list[float],
) -> None:
    """Mark in ``danger[k]`` (bool ``[K, H, W]``) the cells seen from each pose (the world's rule).

    ``poses[i]`` is ``(x, y, heading_deg)`` at row ``ks[i]``, seen with range ``ranges[i]`` and
    cone ``fovs[i]`` degrees.
    """
    if not ks:
        return
    found: dict[tuple[float, float, float], int] = {}  # a camera's fan: one position, many poses
    positions = np.empty(len(ks), np.int64)
    for i, ((x, y, _), r) in enumerate(zip(poses, ranges, strict=True)):
        index = found.get((x, y, r))
        if index is None:
            index = found[(x, y, r)] = views.position(x, y, r)
        positions[i] = index
    halves = {f: math.cos(math.radians(min(f, 360.0) / 2.0)) for f in set(fovs)}
    cos_half = np.array([halves[f] for f in fovs])
    headings = np.array([p[2] for p in poses], np.float64)
    _paint_at(views, danger, np.asarray(ks, np.int64), positions, headings, cos_half)


def _paint_at(
    views: Views,
    danger: np.ndarray,
    ks: np.ndarray,
    positions: np.ndarray,
    headings: np.ndarray,
    cos_half: np.ndarray,
) -> None:
    """:func:`paint_cones` of poses given as :meth:`Views.position` indices and headings (deg)."""
    heading = np.radians(headings)
    k, h, w = danger.shape
    _paint(
        danger.reshape(k, h * w), ks, positions, np.cos(heading), np.sin(heading), cos_half,
        views.starts, views.ends, views.cells, views.ux, views.uy, views.norm, views.own,
    )  # fmt: skip


def observe(world: World, views: Views, t: int, x: int, y: int) -> Observation:
    """What the player in cell ``(x, y)`` perceives at world step ``t``: its view's contents only.

    This is the player's one sensor: it is the only function that reads the world's enemies and
    seen cells, and it reads them only where the player has line of sight.
    """
    view = views.player(x, y)
    row = world.time_index(t)
    poses = world.enemies[row]
    h, w = view.shape
    enemies = []
    for e in range(poses.shape[0]):
        ex, ey = int(math.floor(poses[e, 0])), int(math.floor(poses[e, 1]))
        if 0 <= ex < w and 0 <= ey < h and view[ey, ex]:
            enemies.append(
                Sighting(
                    e,
                    int(world.enemy_kind[e]),
                    float(poses[e, 0]),
                    float(poses[e, 1]),
                    float(poses[e, 2]),
                    float(world.enemy_range[e]),
                    float(world.enemy_fov[e]),
                )
            )
    return Observation(int(t), view, enemies, world.fov[row] & view)


# -- what the player remembers ---------------------------------------------------------------------


@dataclass
class Memory:
    """What the player remembers of one enemy."""

    kind: int
    range_cells: float
    fov_deg: float
    first_seen: int
    last_seen: int
    x: float
    y: float
    heading: float
    """Last heading seen; a camera's is unwrapped (continuous across 360) from its first."""
    speed: float | None = None
    """A guard's fastest seen step (cells per step); ``None`` until seen on consecutive steps."""
    rate: float | None = None
    """A camera's last angular step (degrees per step); ``None`` until seen on consecutive steps."""
    rate_at: int | None = None
    """The step at which :attr:`rate` was seen (the later of its two consecutive sightings): when
    it is not :attr:`last_seen`, the camera was seen again after a gap, and which way it sweeps
    now is not known."""
    rate_heading: float | None = None
    """The heading seen at :attr:`rate_at`."""
    max_rate: float = 0.0
    """A camera's largest angular step seen (its sweep speed)."""
    turn_low: float | None = None
    turn_high: float | None = None
    """Where a camera was seen to turn back, at the low and the high end of its sweep (unwrapped
    headings); ``None`` until it has been seen to turn there."""


@dataclass
class Belief:
    """The player's memory: the enemies it has seen, by index, and when it first saw each."""

    enemies: dict[int, Memory] = field(default_factory=dict)
    first_seen: dict[int, int] = field(default_factory=dict)
    walks: dict[int, Reckoning] = field(default_factory=dict, repr=False)
    """Each remembered guard's dead reckoning (:func:`reckoning`), kept while its memory holds."""


def _wrap180(a: float) -> float:
    """``a`` in degrees brought into ``(-180, 180]``."""
    a = math.fmod(a, 360.0)
    if a > 180.0:
        a -= 360.0
    elif a <= -180.0:
        a += 360.0
    return a


def remember(belief: Belief, obs: Observation, views: Views, config: FirstTimeConfig) -> None:
    """Fold one observation into the memory; forget guards whose predicted cell is seen empty.

    A guard out of view is forgotten :attr:`FirstTimeConfig.memory` steps after it was last seen
    (in :func:`predict_velocity`), or as soon as the player looks at the cell where it expected
    it and it is not there.
    """
    t = obs.t
    here = {s.enemy for s in obs.enemies}
    for s in obs.enemies:
        belief.first_seen.setdefault(s.enemy, t)
        m = belief.enemies.get(s.enemy)
        if m is None:
            heading = s.heading % 360.0
            belief.enemies[s.enemy] = Memory(
                s.kind, s.range_cells, s.fov_deg, belief.first_seen[s.enemy], t, s.x, s.y,
                heading,
            )  # fmt: skip
            continue
        consecutive = m.last_seen == t - 1
        if s.kind == GUARD:
            if consecutive:
                step = math.hypot(s.x - m.x, s.y - m.y)
                m.speed = step if m.speed is None else max(m.speed, step)
            m.heading = s.heading
        else:
            heading = m.heading + _wrap180(s.heading - m.heading)
            if consecutive:
                rate = heading - m.heading
                m.max_rate = max(m.max_rate, abs(rate))
                if m.rate is not None and abs(rate) > _EPS and abs(m.rate) > _EPS:
                    if (rate > 0) != (m.rate > 0):  # it turned back since its last rate
                        _turned(m, t, heading, rate)
                m.rate, m.rate_at, m.rate_heading = rate, t, heading
            m.heading = heading
        m.x, m.y, m.last_seen = s.x, s.y, t
    for e in [e for e, m in belief.enemies.items() if m.kind == GUARD and e not in here]:
        m = belief.enemies[e]
        px, py = reckoning(belief, e, views.walls, config.assumed_speed).pose(t - m.last_seen)
        h, w = obs.view.shape
        cx, cy = int(math.floor(px)), int(math.floor(py))
        if 0 <= cx < w and 0 <= cy < h and obs.view[cy, cx]:
            del belief.enemies[e]


# -- what the player expects -----------------------------------------------------------------------


class Reckoning:
    """Dead reckoning: where a guard is expected ``i`` steps after it was last seen (``i >= 0``).

    It walks on from where it was last seen along its last heading at its speed, and stops for
    good at the first wall cell (or the map's edge) in its way. Before it has been seen on two
    consecutive steps its speed is ``assumed_speed``. The walk is extended step by step as far as
    it is asked for, and so is ``where``, the :meth:`Views.position` index of each of its
    positions (for one :class:`Views`): a guard out of view keeps its memory, so every later
    step reads the walk it already has (:func:`reckoning`).
    """

    __slots__ = ("key", "walls", "vx", "vy", "xs", "ys", "stopped", "where")

    def __init__(self, m: Memory, walls: np.ndarray, assumed_speed: float) -> None:
        self.key = key = self.memory_key(m, assumed_speed)
        speed = key[3]
        rad = math.radians(m.heading)
        self.walls = walls
        self.vx, self.vy = speed * math.cos(rad), speed * math.sin(rad)
        self.xs, self.ys = [m.x], [m.y]
        self.stopped = speed <= 0
        self.where: list[int] = []

    @staticmethod
    def memory_key(m: Memory, assumed_speed: float) -> tuple[float, ...]:
        """What the walk follows from: where and when it was seen, its heading, speed and range."""
        speed = assumed_speed if m.speed is None else m.speed
        return (m.x, m.y, m.heading, speed, m.last_seen, m.range_cells)

    def walk(self, steps: int) -> None:
        """Extend the walk to ``steps`` steps after the guard was last seen."""
        h, w = self.walls.shape
        x, y = self.xs[-1], self.ys[-1]
        for _ in range(steps + 1 - len(self.xs)):
            if not self.stopped:
                nx, ny = x + self.vx, y + self.vy
                cx, cy = int(math.floor(nx)), int(math.floor(ny))
                if not (0 <= cx < w and 0 <= cy < h) or self.walls[cy, cx]:
                    self.stopped = True
                else:
                    x, y = nx, ny
            self.xs.append(x)
            self.ys.append(y)

    def pose(self, steps: int) -> tuple[float, float]:
        """Where it is expected ``steps`` after it was last seen."""
        self.walk(steps)
        return self.xs[steps], self.ys[steps]

    def positions(self, views: Views, lo: int, hi: int) -> np.ndarray:
        """:meth:`Views.position` indices of its positions ``lo .. hi`` steps on: int64."""
        self.walk(hi)
        range_cells = self.key[-1]
        for i in range(len(self.where), hi + 1):
            self.where.append(views.position(self.xs[i], self.ys[i], range_cells))
        return np.array(self.where[lo : hi + 1], np.int64)


def reckoning(belief: Belief, e: int, walls: np.ndarray, assumed_speed: float) -> Reckoning:
    """The dead reckoning of remembered guard ``e``: kept in ``belief`` while its memory holds."""
    m = belief.enemies[e]
    walk = belief.walks.get(e)
    if walk is None or walk.key != Reckoning.memory_key(m, assumed_speed):
        walk = belief.walks[e] = Reckoning(m, walls, assumed_speed)
    return walk


def _turned(m: Memory, t: int, heading: float, rate: float) -> None:
    """Record the end of a camera's sweep where it turned since its last rate was seen.

    Its last rate (:attr:`Memory.rate`, the other way) was seen at step ``t0 =``
    :attr:`~Memory.rate_at` with heading ``h0``; it is now at ``heading`` ``h1`` at step ``t``,
    sweeping at ``rate``. Sweeping at ``max_rate`` degrees a step, from ``h0`` to the end ``E``
    and back to ``h1`` in ``n = t - t0`` steps means ``|h0 - E| + |E - h1| = n * max_rate``, so
    ``E = (h0 + h1 -+ n * max_rate) / 2``: the end itself even when no step fell on it. With
    ``n = 1`` it turned within the last step; after a gap in sight (``n > 1``) it is taken to have
    turned once (a gap that held two more turns would show the end too near: it is corrected when
    the camera is next seen turning there).
    """
    r = m.max_rate * (t - m.rate_at)
    if rate > 0:  # it was going down: the low end
        m.turn_low = 0.5 * (m.rate_heading + heading - r)
    else:
        m.turn_high = 0.5 * (m.rate_heading + heading + r)


def _camera_fan(m: Memory, steps: int, lo: float, hi: float) -> list[float]:
    """The fan of headings a camera in view may have ``steps`` after it was last seen.

    Before both ends of its sweep are known it may turn back at any moment at the end it has not
    yet been seen to reach, so every heading within ``max_rate * steps`` of the last one (and
    between the ends ``lo``, ``hi`` it has been seen to turn at) is possible; that fan is
    returned as headings half a cone apart, whose cones cover it.
    """
    a = max(lo, m.heading - m.max_rate * steps)
    b = min(hi, m.heading + m.max_rate * steps)
    if b - a >= 360.0:
        a, b = m.heading - 180.0, m.heading + 180.0
    spacing = max(min(m.fov_deg, 360.0) / 2.0, 1.0)
    n = int(math.ceil((b - a) / spacing))
    return [a + (b - a) * i / n for i in range(n)] + [b] if n > 0 else [a]


def _camera_track(m: Memory, t: int, horizon: int, watched: bool) -> tuple[np.ndarray, np.ndarray]:
    """A camera's predicted headings over steps ``t + 1 .. t + horizon``: (rows k, headings).

    Still when seen still (or seen once). Once both ends of its sweep have been seen (where it
    turned back), one heading a step: the sweep continued as a triangle wave between them.
    Before that, a camera in view (``watched``) gives a fan a step (:func:`_camera_fan`, one row
    per heading); a camera out of view sweeps on, turning back at the ends it has been seen to
    turn at (a fan that grew for ever would wall off its room for good). A camera seen again
    after a gap (its rate is older than its heading: :attr:`Memory.rate_at`) may sweep either
    way: both sweeps, two headings a step, until it is seen on two consecutive steps again.
    Every step at once.
    """
    k = np.arange(1, horizon + 1, dtype=np.int64)
    if m.rate is None or m.max_rate <= _EPS or abs(m.rate) <= _EPS:
        return k, np.full(horizon, m.heading)
    lo = -math.inf if m.turn_low is None else m.turn_low
    hi = math.inf if m.turn_high is None else m.turn_high
    wave = math.isfinite(lo) and math.isfinite(hi) and hi - lo > _EPS
    if watched and not wave:  # a fan of its own size at each step
        fans = [_camera_fan(m, t + j - m.last_seen, lo, hi) for j in range(1, horizon + 1)]
        rows = np.array([j for j, fan in enumerate(fans, start=1) for _ in fan], np.int64)
        return rows, np.array([h for fan in fans for h in fan], np.float64)
    rates = [math.copysign(m.max_rate, m.rate)]
    if m.rate_at != m.last_seen:  # seen again after a gap: it may now sweep the other way
        rates.append(-rates[0])
    tracks = []
    for rate in rates:
        h = m.heading + rate * (t + k - m.last_seen)
        if wave:
            span = hi - lo
            u = np.fmod(h - lo, 2.0 * span)
            u = np.where(u < 0, u + 2.0 * span, u)
            tracks.append(lo + np.where(u <= span, u, 2.0 * span - u))
        else:
            with np.errstate(invalid="ignore"):  # the end not known is infinite, never chosen
                tracks.append(np.where(h < lo, 2.0 * lo - h, np.where(h > hi, 2.0 * hi - h, h)))
    return np.tile(k, len(rates)), np.concatenate(tracks)


def _cones(
    belief: Belief, obs: Observation, views: Views, config: FirstTimeConfig, lost_guards: bool
) -> np.ndarray:
    """Danger from cameras and dead-reckoned guards (``lost_guards``: also guards out of view)."""
    t = obs.t
    h, w = views.walls.shape
    here = {s.enemy for s in obs.enemies}
    danger = np.zeros((config.horizon + 1, h, w), bool)
    danger[1] |= obs.seen
    ks: list[np.ndarray] = []  # per enemy, in order: rows, positions, headings, cone widths
    positions: list[np.ndarray] = []
    headings: list[np.ndarray] = []
    fovs: list[float] = []
    counts: list[int] = []
    for e in sorted(belief.enemies):
        m = belief.enemies[e]
        if m.kind == GUARD and not lost_guards and e not in here:
            continue
        if m.kind == CAMERA:
            rows, heads = _camera_track(m, t, config.horizon, e in here)
            where = np.full(len(rows), views.position(m.x, m.y, m.range_cells), np.int64)
            tracks = [(rows, where, heads)]
        else:  # remembered until ``memory`` steps after it was last seen
            last = min(t + config.horizon, m.last_seen + config.memory)
            rows = np.arange(1, last - t + 1, dtype=np.int64)
            walk = reckoning(belief, e, views.walls, config.assumed_speed)
            where = walk.positions(views, t + 1 - m.last_seen, last - m.last_seen)
            heads = np.full(len(rows), m.heading)
            tracks = [(rows, where, heads)]
            if config.guard_turns:  # it may turn round: its cone facing back, too
                tracks.insert(0, (rows, where, heads + 180.0))
        for rows, where, heads in tracks:
            ks.append(rows)
            positions.append(where)
            headings.append(heads)
            fovs.append(m.fov_deg)
            counts.append(len(rows))
    if ks:
        cos_half = np.repeat([math.cos(math.radians(min(f, 360.0) / 2.0)) for f in fovs], counts)
        _paint_at(
            views, danger, np.concatenate(ks), np.concatenate(positions),
            np.concatenate(headings), cos_half,
        )  # fmt: skip
    return danger


def predict_velocity(
    belief: Belief, obs: Observation, views: Views, config: FirstTimeConfig
) -> np.ndarray:
    """Danger ``bool [horizon + 1, H, W]``: row ``k`` holds the cells expected seen at ``t + k``.

    Cameras keep their observed sweep (reflecting at the ends seen once seen to turn back; still
    if seen still or seen once) and are never forgotten. Guards walk on at their observed speed
    along their heading (dead reckoning, stopping at walls) until ``memory`` steps after they were
    last seen. Cells seen now stay dangerous for the next step, whoever sees them.
    """
    return _cones(belief, obs, views, config, lost_guards=True)


def predict_reachable(
    belief: Belief, obs: Observation, views: Views, config: FirstTimeConfig
) -> np.ndarray:
    """A reachable-set model after Zhang & Verbrugge (2018): where a lost guard may be by now.

    Cameras and guards in view as in :func:`predict_velocity`. A guard out of view may be in any
    cell within walking distance ``speed * (t - last_seen)`` of the cell it was last seen in
    (walls block), looking in any direction (a full circle of its range), until ``memory`` steps
    after it was last seen.
    """
    danger = _cones(belief, obs, views, config, lost_guards=False)
    t = obs.t
    here = {s.enemy for s in obs.enemies}
    ks: list[int] = []
    poses: list[tuple[float, float, float]] = []
    ranges: list[float] = []
    for e in sorted(belief.enemies):
        m = belief.enemies[e]
        if m.kind != GUARD or e in here:
            continue
        speed = config.assumed_speed if m.speed is None else m.speed
        dist = _walk_distances(views.walls, int(math.floor(m.x)), int(math.floor(m.y)))
        for k in range(1, config.horizon + 1):
            since = t + k - m.last_seen
            if since > config.memory:
                break
            ys, xs = np.nonzero((dist >= 0) & (dist <= speed * since + _EPS))
            for cy, cx in zip(ys.tolist(), xs.tolist(), strict=True):
                ks.append(k)
                poses.append((cx + 0.5, cy + 0.5, 0.0))
                ranges.append(m.range_cells)
    paint_cones(views, danger, ks, poses, ranges, [360.0] * len(ks))
    return danger


def _walk_distances(walls: np.ndarray, x: int, y: int) -> np.ndarray:
    """4-connected walking distance from cell (x, y) over free cells (int32 [H, W], -1: none).

    The world's one BFS (:func:`~stealthsim.world.distances.walking_distances`); a cell off the
    map or in a wall reaches nothing.
    """
    h, w = walls.shape
    if not (0 <= x < w and 0 <= y < h) or walls[y, x]:
        return np.full((h, w), -1, np.int32)
    front = np.zeros((h, w), bool)
    front[y, x] = True
    return walking_distances(walls, front)


#: Prediction models by name: ``(belief, observation, views, config) -> danger [K + 1, H, W]``.
PREDICTORS: dict[str, Callable[[Belief, Observation, Views, FirstTimeConfig], np.ndarray]] = {
    "velocity": predict_velocity,
    "reachable": predict_reachable,
}


# -- how the player acts ---------------------------------------------------------------------------


@nb.njit(cache=True)
def plan(walls, goal, dist, danger, x0, y0, h0, k0):
    """The first action of the best plan against ``danger`` from ``(x0, y0, h0)``.

    A space-time breadth-first search over ``danger`` (``bool [K + 1, H, W]``, row ``k`` = step
    ``t + k``; the search starts at row ``k0``, 0 for the player, 1 for the replay's foresight,
    which plans from the state after an action) under the agent's dynamics. The plan ends at the
    earliest goal arrival within ``K`` steps; else at the state safe for all ``K`` steps nearest
    the goal by ``dist`` (walking distance over the known walls); else, when nothing stays safe
    that long, at the state nearest the goal among those that stay safe longest (hiding). Ties go
    to the lower row, then column, then heading; the backtrack prefers STAY, FORWARD, RIGHT, LEFT
    (every move as early as it can).

    Returns
    -------
    (action, steps, reached_goal)
        The action to take now (STAY when no state is safe even one step ahead), the plan's length
        (steps after row ``k0``) and whether it ends in the goal.
    """
    n_k, h, w = danger.shape
    frames = np.zeros((n_k, h, w), np.uint8)
    frames[k0, y0, x0] = 1 << h0
    last = k0
    arrived = goal[y0, x0]
    # the states of row k lie within k - k0 cells of the start: scan only that box
    ylo, yhi, xlo, xhi = y0, y0 + 1, x0, x0 + 1
    for k in range(k0, n_k - 1):
        if arrived:
            break
        alive = False
        for y in range(ylo, yhi):
            for x in range(xlo, xhi):
                b = int(frames[k, y, x])
                if b == 0:
                    continue
                # STAY and the two turns keep the cell
                turned = b | ((b << 1) & 15) | (b >> 3) | (b >> 1) | ((b << 3) & 15)
                if not danger[k + 1, y, x]:
                    frames[k + 1, y, x] |= turned
                    alive = True
                for hd in range(4):
                    if b & (1 << hd):
                        nx, ny = x + HEADING_DX[hd], y + HEADING_DY[hd]
                        if 0 <= nx < w and 0 <= ny < h and not walls[ny, nx]:
                            if not danger[k + 1, ny, nx]:
                                frames[k + 1, ny, nx] |= 1 << hd
                                alive = True
        if not alive:
            break
        last = k + 1
        ylo, yhi, xlo, xhi = max(ylo - 1, 0), min(yhi + 1, h), max(xlo - 1, 0), min(xhi + 1, w)
        for y in range(ylo, yhi):
            for x in range(xlo, xhi):
                if frames[last, y, x] != 0 and goal[y, x]:
                    arrived = True
    if last == k0:
        return 0, 0, bool(arrived)
    # the end of the plan
    best = 1 << 30
    bx, by, bh = -1, -1, -1
    for y in range(ylo, yhi):
        for x in range(xlo, xhi):
            b = frames[last, y, x]
            if b == 0:
                continue
            if arrived and not goal[y, x]:
                continue
            d = dist[y, x] if dist[y, x] >= 0 else 1 << 29
            if d < best:
                best, bx, by = d, x, y
                for hd in range(4):
                    if b & (1 << hd):
                        bh = hd
                        break
    # backtrack: STAY, FORWARD, RIGHT (heading = previous - 1), LEFT (previous + 1)
    x, y, hd = bx, by, bh
    action = 0
    for k in range(last, k0, -1):
        prev = frames[k - 1]
        if prev[y, x] & (1 << hd):
            action = 0
            continue
        px, py = x - HEADING_DX[hd], y - HEADING_DY[hd]
        if 0 <= px < w and 0 <= py < h and prev[py, px] & (1 << hd):
            x, y, action = px, py, 1
            continue
        left = (hd + 1) % 4  # RIGHT from left-of-here
        if prev[y, x] & (1 << left):
            hd, action = left, 2
            continue
        hd, action = (hd + 3) % 4, 3
    return action, last - k0, bool(arrived)


def goal_walk(walls: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Walking distance from every cell to the goal area over the known walls (-1: unreachable)."""
    from stealthsim.world.distances import goal_distances  # the one grid BFS

    return goal_distances(walls, goal)


# -- one run ---------------------------------------------------------------------------------------


@dataclass
class Play:
    """One first-time run: the trajectory, what the player saw, and the judge's verdict."""

    trajectory: Trajectory
    observations: list[Observation]
    first_seen: dict[int, int]
    caught_by: int | None = None
    """The enemy that saw the capture cell (the one the player had known longest), or ``None``."""


def play(
    world: World,
    phase: int,
    config: FirstTimeConfig | None = None,
    views: Views | None = None,
    max_steps: int | None = None,
    keep_observations: bool = False,
) -> Play:
    """Play the level once, entering at world step ``phase``.

    Parameters
    ----------
    world
        The compiled level; the player reads it only through :func:`observe`, and the real
        dynamics (:func:`~stealthsim.agent.dynamics.step`) judge every move.
    phase
        Entry step.
    config
        Options (default :class:`FirstTimeConfig`).
    views
        A :class:`Views` cache to share between runs on the same map.
    max_steps
        Steps before a time-out (default: the level file's horizon).
    keep_observations
        Keep every :class:`Observation` in the result (for tests).
    """
    from stealthsim.agent.dynamics import step  # lazy: numba compiles it on first use

    config = config or FirstTimeConfig()
    config.validate()
    views = views or Views(world.walls, config.view_radius)
    steps = world.horizon_requested if max_steps is None else int(max_steps)
    predict = PREDICTORS[config.predict]
    dist = goal_walk(world.walls, world.goal).astype(np.int64)
    x, y, hd = (int(v) for v in world.start)
    t = int(phase)
    belief = Belief()
    cells = [(x, y, hd)]
    actions: list[int] = []
    observations: list[Observation] = []
    outcome = None
    if world.fov[world.time_index(t), y, x]:
        outcome = Reason.CAUGHT  # seen where it enters: caught before its first step
    elif world.goal[y, x]:
        outcome = Reason.GOAL
    while outcome is None and len(actions) < steps:
        obs = observe(world, views, t, x, y)
        if keep_observations:
            observations.append(obs)
        remember(belief, obs, views, config)
        danger = predict(belief, obs, views, config)
        action, _, _ = plan(world.walls, world.goal, dist, danger, x, y, hd, 0)
        x, y, hd, oc = step(
            world.walls, world.goal, world.fov, world.horizon, world.period, t, x, y, hd,
            int(action),
        )  # fmt: skip
        t += 1
        actions.append(int(action))
        cells.append((int(x), int(y), int(hd)))
        if oc != 0:
            outcome = REASON_OF_OUTCOME[int(oc)]
    reason = Reason.TIMEOUT if outcome is None else outcome
    caught_by = None
    extra: dict[str, Any] = {"phase": int(phase), "headings": [c[2] for c in cells]}
    if reason == Reason.CAUGHT:
        caught_by = judge_capture(world, t, x, y, belief.first_seen)
        extra["caught_by"] = caught_by
        extra["caught_by_kind"] = None if caught_by is None else _kind(world, caught_by)
        first = None if caught_by is None else belief.first_seen.get(caught_by)
        extra["first_seen"] = first
        extra["unfair"] = caught_by is not None and (
            first is None or t - first < config.unfair_steps
        )
    extra["enemies_seen"] = {str(e): int(s) for e, s in sorted(belief.first_seen.items())}
    times = int(phase) + np.arange(len(cells))
    points = np.column_stack(
        [times, [c[0] + 0.5 for c in cells], [c[1] + 0.5 for c in cells]]
    ).astype(float)
    trajectory = Trajectory(
        level=world.name,
        method="firsttime",
        success=reason == Reason.GOAL,
        points=points,
        actions=actions,
        reason=REASON_NAMES[int(reason)],
        extra=extra,
    )
    return Play(trajectory, observations, dict(belief.first_seen), caught_by)


def _kind(world: World, e: int) -> str:
    return ENEMY_KIND_NAMES[int(world.enemy_kind[e])]


def judge_capture(world: World, t: int, x: int, y: int, first_seen: dict[int, int]) -> int | None:
    """The enemy whose view holds cell ``(x, y)`` at step ``t`` (the world's verdict, not belief).

    When several do, the one the player first saw earliest (never-seen ones last, then by index):
    the capture is only as unfair as the best-known enemy that made it.
    """
    views = Views(world.walls, None)
    row = world.time_index(int(t))
    h, w = world.walls.shape
    seers = []
    for e in range(world.n_enemies):
        grid = np.zeros((1, h, w), bool)
        pose = tuple(float(v) for v in world.enemies[row, e])
        paint_cones(
            views, grid, [0], [pose], [float(world.enemy_range[e])], [float(world.enemy_fov[e])]
        )
        if grid[0, y, x]:
            seers.append(e)
    if not seers:
        return None
    return min(seers, key=lambda e: (first_seen.get(e, 1 << 62), e))


# -- every entry phase -----------------------------------------------------------------------------


@dataclass
class FirstTimeResult:
    """Every run of the first-time player on one world, with its judgement."""

    trajectories: list[Trajectory]
    phases: list[int]
    fair: list[bool]
    """Whether the player got through at each entry phase."""
    entry_safe: list[bool]
    """Whether the exact search gets through at each entry phase (:func:`entry_safety`)."""
    unfair: list[dict[str, Any]]
    """The unfair moments (:func:`stealthsim.metrics.fairness.unfair_moments`)."""

    def facts(self) -> dict[str, Any]:
        """The method's facts as plain data (``MethodResult.facts``)."""
        return {
            "phases": list(self.phases),
            "fair": list(self.fair),
            "entry_safe": list(self.entry_safe),
            "fair_phases": fair_share(self.fair, self.entry_safe),
            "unfair_moments": list(self.unfair),
        }


def firsttime_runs(
    world: World,
    runs: int,
    config: FirstTimeConfig | None = None,
    max_steps: int | None = None,
) -> FirstTimeResult:
    """Play ``runs`` entry phases (as QCON's replays enter, :func:`entry_phases`) and judge them.

    ``max_steps`` (default: the level file's horizon) bounds both each run and the exact verdict
    per phase (:func:`~stealthsim.planners.search.entry_safety`) it is set beside.
    """
    if runs < 1:
        raise StealthsimError(f"first-time runs must be at least 1, got {runs}")
    config = config or FirstTimeConfig()
    config.validate()
    # by the world object itself: reading nothing new of it (a cached digest would be written
    # into it while practice, in a thread, plays the player and its pool pickles the world)
    key = (id(world), int(runs), config, max_steps)
    with _PLAYED_LOCK:
        seen = _PLAYED.get(key)
    played = seen[1] if seen is not None and seen[0] is world else None
    if played is None:
        played = _play_runs(world, runs, config, max_steps)
        with _PLAYED_LOCK:  # practice plays the player in a thread beside its training
            _PLAYED[key] = (world, played)
            while len(_PLAYED) > _PLAYED_KEPT:
                del _PLAYED[next(iter(_PLAYED))]
    return copy.deepcopy(played)


#: The last :data:`_PLAYED_KEPT` results of :func:`firsttime_runs`, by (the world object, runs,
#: config, max steps), each with its world (so that a new world at a freed ``id`` is not taken
#: for it). A compare that asks for both the first-time player and QCON (whose verdict plays the
#: same phases) plays them once. The play is deterministic, so the copy handed out is what
#: playing again would give.
_PLAYED: dict[tuple[Any, ...], tuple[World, FirstTimeResult]] = {}
_PLAYED_KEPT = 4
_PLAYED_LOCK = threading.Lock()


def _play_runs(
    world: World, runs: int, config: FirstTimeConfig, max_steps: int | None
) -> FirstTimeResult:
    """:func:`firsttime_runs` without its memory: play every entry phase and judge it."""
    from stealthsim.agent.replay import entry_phases
    from stealthsim.planners.search import entry_safety

    views = Views(world.walls, config.view_radius)
    phases = entry_phases(world, runs)
    trajectories = []
    for r, p in enumerate(phases):
        traj = play(world, int(p), config, views, max_steps=max_steps).trajectory
        traj.extra = {"run": r, **traj.extra}
        trajectories.append(traj)
    safe = entry_safety(world, phases, max_steps=max_steps)
    return FirstTimeResult(
        trajectories,
        [int(p) for p in phases],
        [bool(t.success) for t in trajectories],
        [bool(s) for s in safe],
        unfair_moments(trajectories),
    )


__all__ = [
    "PREDICTORS",
    "Belief",
    "FirstTimeConfig",
    "FirstTimeResult",
    "Memory",
    "Observation",
    "Play",
    "Views",
    "facts_of_runs",
    "firsttime_runs",
    "judge_capture",
    "observe",
    "paint_cones",
    "plan",
    "play",
    "predict_reachable",
    "predict_velocity",
    "remember",
]


def facts_of_runs(world: World, trajectories: list[Trajectory]) -> dict[str, Any] | None:
    """The first-time facts of saved runs of the player (e.g. a ``trajectories.json``), or ``None``.

    The runs' own ``phase`` values are judged again by the exact search
    (:func:`~stealthsim.planners.search.entry_safety`), so a report shows fair phases beside safe
    ones for runs it did not play itself. ``None`` when a run has no whole ``phase``.
    """
    from stealthsim.planners.search import entry_safety

    runs = list(trajectories)
    phases = [t.extra.get("phase") for t in runs]
    if not runs or not all(isinstance(p, int) for p in phases):
        return None
    safe = [bool(s) for s in entry_safety(world, np.asarray(phases, np.int64))]
    fair = [bool(t.success) for t in runs]
    return {
        "phases": phases,
        "fair": fair,
        "entry_safe": safe,
        "fair_phases": fair_share(fair, safe),
        "unfair_moments": unfair_moments(runs),
    }
