"""The compiled world: the one data structure the agent, planners, metrics and plots read.

A :class:`World` is built by :func:`stealthsim.world.compile_level` from a validated level and can
be saved to / loaded from a numpy ``.npz`` (``stealthsim compile``). Nothing downstream re-derives
geometry or visibility: they index these arrays.
"""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np

from stealthsim.constants import CAMERA as CAMERA  # re-exported: the kinds live in constants
from stealthsim.constants import GUARD as GUARD
from stealthsim.constants import EnemyKind
from stealthsim.errors import StealthsimError
from stealthsim.io import pack_polylines, read_npz, unpack_polylines, write_atomic

if TYPE_CHECKING:
    from stealthsim.level.schema import Level


@dataclass(eq=False)
class World:
    """A level compiled to a time-stepped occupancy grid.

    Attributes
    ----------
    walls : bool ndarray [H, W]
        Wall cells, indexed ``[y, x]`` (y up). Outside the map counts as wall everywhere.
    goal : bool ndarray [H, W]
        The success area (free cells only).
    fov : bool ndarray [T, H, W]
        Cells seen by any enemy at each step ``t = 0 .. T-1`` (walls are never seen).
    start : int ndarray [3]
        Start cell x, y and heading index (0 east, 1 north, 2 west, 3 south).
    goal_xy : float ndarray [2]
        The goal point in world coordinates (the target of the agent's direction sensors).
    enemies : float ndarray [T, n, 3]
        x, y (world) and heading (degrees, counter-clockwise from east) of each enemy at each step;
        cameras first, then guards, in file order.
    enemy_kind : int ndarray [n]
        :data:`CAMERA` or :data:`GUARD` per enemy.
    enemy_range, enemy_fov : float ndarray [n]
        View distance (world units) and full cone angle (degrees) per enemy.
    meta : dict
        Level name, format version, stealthsim version, ``source_sha256``, and time:
        ``period`` (the enemies' common period P in steps, or None), ``horizon_requested`` (the
        file's horizon; T is larger when P is) and ``exact_steps`` (None when every step is exact,
        else T: steps from T on wrap at T and are an approximation). See :meth:`time_index`.
    level : Level or None
        The validated level it came from (``None`` when loaded from ``.npz``). Nothing downstream
        reads it: what the pictures draw is in the fields below, which the ``.npz`` keeps.
    wall_outlines : tuple of float ndarray [k, 2], or None
        The wall shapes' outlines in world units (closed rings, in file order), as drawn over
        the wall cells; ``None`` when unknown (a world file from before they were saved).
    enemy_sweep : float ndarray [n, 2], or None
        From and to heading (degrees) of each sweeping camera; NaN for static cameras and guards.
    enemy_route : tuple of float ndarray [k, 2], or None
        Each enemy's waypoints in world units (empty for cameras), the guard route as written.
    enemy_route_mode : tuple of str, or None
        Each enemy's route mode (``"loop"`` or ``"pingpong"``; ``""`` for cameras).
    goal_radius : float
        The goal area's radius in world units (0 when unknown).
    """

    walls: np.ndarray
    goal: np.ndarray
    fov: np.ndarray
    start: np.ndarray
    goal_xy: np.ndarray
    enemies: np.ndarray
    enemy_kind: np.ndarray
    enemy_range: np.ndarray
    enemy_fov: np.ndarray
    meta: dict[str, Any] = field(default_factory=dict)
    level: Level | None = None
    wall_outlines: tuple[np.ndarray, ...] | None = None
    enemy_sweep: np.ndarray | None = None
    enemy_route: tuple[np.ndarray, ...] | None = None
    enemy_route_mode: tuple[str, ...] | None = None
    goal_radius: float = 0.0

    @property
    def name(self) -> str:
        """The level's name (``meta["name"]``; ``"level"`` when unknown)."""
        return str(self.meta.get("name", "level"))

    @property
    def width(self) -> int:
        """Map width W in cells."""
        return int(self.walls.shape[1])

    @property
    def height(self) -> int:
        """Map height H in cells."""
        return int(self.walls.shape[0])

    @property
    def horizon(self) -> int:
        """Compiled steps T (the rows of ``fov`` and ``enemies``)."""
        return int(self.fov.shape[0])

    @property
    def period(self) -> int:
        """The cycle used beyond the horizon.

        ``meta["period"]`` when it is an integer in 1..T, else T (then steps from T on wrap at T,
        an approximation: :attr:`exact_steps`).
        """
        period = self.meta.get("period")
        if isinstance(period, (int, np.integer)) and not isinstance(period, bool):
            if 1 <= int(period) <= self.horizon:
                return int(period)
        return self.horizon

    @property
    def horizon_requested(self) -> int:
        """The level file's horizon (``meta.horizon_requested``); the horizon when unknown.

        It may be shorter than the compiled :attr:`horizon` (compiled to a whole enemy period).
        It is what bounds a greedy replay's time-out and the exact verdict per entry phase by
        default: the designer's horizon, not the length of the enemies' cycle.
        """
        h = self.meta.get("horizon_requested")
        if isinstance(h, (int, np.integer)) and not isinstance(h, bool) and 1 <= int(h):
            return min(int(h), self.horizon)
        return self.horizon

    @property
    def exact_steps(self) -> int | None:
        """None when :meth:`time_index` is exact at every step; else the number of exact steps.

        ``meta["exact_steps"]`` as the compiler recorded it; for world files written before it
        was recorded, derived from ``meta["period"]`` (exact when the period fits the horizon).
        """
        if "exact_steps" in self.meta:
            n = self.meta["exact_steps"]
            return None if n is None else int(n)
        if "period" not in self.meta:  # built by hand: nothing known beyond the arrays
            return None
        return None if self.period == self.meta["period"] else self.horizon

    def time_index(self, t: Any) -> Any:
        """Row of ``fov`` / ``enemies`` that shows world step ``t >= 0`` (int or int array).

        Steps before the horizon T are their own row; step ``t >= T`` is row
        ``T - P + (t - T) mod P`` with ``P =`` :attr:`period`, which is exact because the enemies
        repeat with period P (the compiler compiles at least P steps when it can). The one time
        rule, :func:`stealthsim.world.timing.frame_index`, which the numba kernels call as
        ``frame_index(t, horizon, period)``; everything else calls this. An int gives an int, an
        array (or list) an int64 array of the same shape.
        """
        from stealthsim.world.timing import frame_index, frame_indices  # numba, on first use

        if isinstance(t, (np.ndarray, list, tuple)):
            t = np.asarray(t, dtype=np.int64)
            return frame_indices(t.ravel(), self.horizon, self.period).reshape(t.shape)
        return int(frame_index(int(t), self.horizon, self.period))

    @property
    def n_enemies(self) -> int:
        """Number of enemies n (cameras and guards)."""
        return int(self.enemies.shape[1])

    @cached_property
    def seen_count(self) -> np.ndarray:
        """At how many steps each cell is seen over the horizon: int32 [H, W]."""
        return self.fov.sum(axis=0, dtype=np.int32)

    def free_at(self, t: int, x: int, y: int) -> bool:
        """True when cell (x, y) is inside the map, not a wall and not seen at step ``t``."""
        if not (0 <= x < self.width and 0 <= y < self.height):
            return False
        return not (self.walls[y, x] or self.fov[t, y, x])

    @cached_property
    def digest(self) -> str:
        """SHA-256 of what an agent plays: the compiled arrays and timing, not the name or file.

        Two levels with the same digest are the same level to every method (a renamed copy, a
        reformatted file); a guard's changed speed or a moved wall changes it. A training
        records its levels' digests, so "trained on this level" compares content, not names.
        """
        import hashlib

        h = hashlib.sha256()
        for name, a in (
            ("walls", self.walls.astype(np.bool_)),
            ("goal", self.goal.astype(np.bool_)),
            ("fov", self.fov.astype(np.bool_)),
            ("start", self.start.astype(np.int64)),
            ("goal_xy", self.goal_xy.astype(np.float64)),
            ("enemies", self.enemies.astype(np.float64)),
            ("enemy_kind", self.enemy_kind.astype(np.int8)),
            ("enemy_range", self.enemy_range.astype(np.float64)),
            ("enemy_fov", self.enemy_fov.astype(np.float64)),
        ):
            a = np.ascontiguousarray(a)
            h.update(f"{name}{a.shape}{a.dtype.str}\0".encode())
            h.update(a.tobytes())
        timing = {
            "period": self.meta.get("period"),
            "horizon_requested": self.meta.get("horizon_requested"),
        }
        h.update(json.dumps(timing, sort_keys=True).encode())
        return h.hexdigest()

    # -- persistence ---------------------------------------------------------------------------
    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the world as a compressed ``.npz`` (atomically)."""
        arrays = {
            "walls": self.walls,
            "goal": self.goal,
            "fov": self.fov,
            "start": self.start.astype(np.int64),
            "goal_xy": self.goal_xy.astype(np.float64),
            "enemies": self.enemies.astype(np.float64),
            "enemy_kind": self.enemy_kind.astype(np.int8),
            "enemy_range": self.enemy_range.astype(np.float64),
            "enemy_fov": self.enemy_fov.astype(np.float64),
            "meta": np.array(json.dumps(self.meta, sort_keys=True)),
            **self._drawing_arrays(),
        }
        write_atomic(path, lambda fh: np.savez_compressed(fh, **arrays))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> World:
        """Read a world written by :meth:`save`; any other or damaged file is a StealthsimError."""
        # only the members save() writes are read: an extra one costs nothing, however large
        arrays = read_npz(path, "a stealthsim world file", WORLD_MEMBERS)
        bad = f"{path}: not a stealthsim world file"
        missing = {"walls", "goal", "fov", "start", "enemies", "meta"} - set(arrays)
        if missing:
            raise StealthsimError(f"{bad} (missing {sorted(missing)})")
        try:
            meta = json.loads(str(arrays.pop("meta")))
        except (ValueError, RecursionError) as exc:  # RecursionError: nested thousands deep
            raise StealthsimError(f"{bad} (unreadable metadata)") from exc
        if not isinstance(meta, dict):
            raise StealthsimError(f"{bad} (unreadable metadata)")
        name = meta.get("name", "level")
        # it names output files: a slug, as a level file's name must be
        if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9._-]{1,100}", name):
            raise StealthsimError(f"{bad} (level name {str(name)[:60]!r} is not a slug)")
        for key, arr in arrays.items():  # text, complex, dates, records: no world's arrays
            if arr.dtype.kind not in ("U" if key == "route_mode" else "biuf"):
                raise StealthsimError(f"{bad} ({key} holds {arr.dtype}, not numbers)")
        fov = arrays["fov"]
        if fov.ndim != 3 or min(fov.shape) < 1:
            raise StealthsimError(f"{bad} (fov has shape {fov.shape}, expected [T, H, W])")
        t, h, w = fov.shape
        if arrays["enemies"].ndim != 3:
            raise StealthsimError(f"{bad} (enemies has shape {arrays['enemies'].shape})")
        n = arrays["enemies"].shape[1]
        goal_cells = np.argwhere(arrays["goal"]) if arrays["goal"].ndim == 2 else []
        if len(goal_cells):  # files from before goal_xy was stored: the first goal cell
            arrays.setdefault("goal_xy", goal_cells[0][::-1] + 0.5)
        arrays.setdefault("enemy_kind", np.zeros(n, np.int8))
        arrays.setdefault("enemy_range", np.full(n, 5.0))
        arrays.setdefault("enemy_fov", np.full(n, 90.0))
        shapes = {
            "walls": (h, w),
            "goal": (h, w),
            "start": (3,),
            "goal_xy": (2,),
            "enemies": (t, n, 3),
            "enemy_kind": (n,),
            "enemy_range": (n,),
            "enemy_fov": (n,),
        }
        for key, shape in shapes.items():
            if key not in arrays:
                raise StealthsimError(f"{bad} (missing {key!r})")
            if arrays[key].shape != shape:
                raise StealthsimError(
                    f"{bad} ({key} has shape {arrays[key].shape}, expected {shape} "
                    f"for a {w} x {h} map with horizon {t})"
                )
        for key in ("goal_xy", "enemies", "enemy_range", "enemy_fov"):
            if not np.isfinite(arrays[key]).all():
                raise StealthsimError(f"{bad} ({key} holds non-finite values)")
        for key in ("enemy_range", "enemy_fov"):  # a level's are > 0; 0 sees the own cell only
            if (arrays[key] < 0).any():
                raise StealthsimError(f"{bad} ({key} holds negative values)")
        gx, gy = (float(v) for v in arrays["goal_xy"])
        if not (0 <= gx <= w and 0 <= gy <= h):
            raise StealthsimError(f"{bad} (goal {[gx, gy]} is outside the {w} x {h} map)")
        unknown = sorted(set(arrays["enemy_kind"].tolist()) - {int(k) for k in EnemyKind})
        if unknown:
            raise StealthsimError(f"{bad} (unknown enemy kind {unknown[0]})")
        for key in ("walls", "goal", "fov"):
            arrays[key] = arrays[key].astype(bool, copy=False)
        if arrays["start"].dtype.kind not in "iu":
            raise StealthsimError(f"{bad} (start holds {arrays['start'].dtype}, not cell numbers)")
        x, y, heading = (int(v) for v in arrays["start"])
        if not (0 <= x < w and 0 <= y < h and 0 <= heading < 4):
            raise StealthsimError(f"{bad} (start {[x, y, heading]} is not a cell and heading)")
        drawing = _drawing_fields(arrays, n, bad)
        return cls(meta=meta, fov=arrays["fov"], **{k: arrays[k] for k in shapes}, **drawing)

    def _drawing_arrays(self) -> dict[str, np.ndarray]:
        """The outlines, routes and sweeps as ``.npz`` arrays (only those that are known)."""
        arrays: dict[str, np.ndarray] = {"goal_radius": np.array(float(self.goal_radius))}
        if self.wall_outlines is not None:
            arrays["wall_outline_xy"], arrays["wall_outline_len"] = pack_polylines(
                self.wall_outlines
            )
        if self.enemy_sweep is not None:
            arrays["enemy_sweep"] = np.asarray(self.enemy_sweep, dtype=np.float64)
        if self.enemy_route is not None and self.enemy_route_mode is not None:
            arrays["route_xy"], arrays["route_len"] = pack_polylines(self.enemy_route)
            arrays["route_mode"] = np.array(self.enemy_route_mode, dtype=str)
        return arrays


#: Every member :meth:`World.save` may write; :meth:`World.load` reads these and no other.
WORLD_MEMBERS = frozenset(
    {
        *("walls", "goal", "fov", "start", "goal_xy", "enemies", "meta"),
        *("enemy_kind", "enemy_range", "enemy_fov", "goal_radius", "enemy_sweep"),
        *("wall_outline_xy", "wall_outline_len", "route_xy", "route_len", "route_mode"),
    }
)


def _drawing_fields(arrays: dict[str, np.ndarray], n: int, bad: str) -> dict[str, Any]:
    """The drawing fields of a loaded world; world files from before they were saved lack some."""
    out: dict[str, Any] = {}
    if "goal_radius" in arrays:
        if arrays["goal_radius"].shape != ():
            raise StealthsimError(f"{bad} (goal_radius has shape {arrays['goal_radius'].shape})")
        out["goal_radius"] = float(arrays["goal_radius"])
        if not 0 <= out["goal_radius"] < math.inf:
            raise StealthsimError(f"{bad} (goal_radius {out['goal_radius']} is not a radius)")
    for key in ("wall_outline_xy", "route_xy"):
        if key in arrays and not np.isfinite(arrays[key]).all():
            raise StealthsimError(f"{bad} ({key} holds non-finite values)")
    if "wall_outline_xy" in arrays and "wall_outline_len" in arrays:
        out["wall_outlines"] = unpack_polylines(
            arrays["wall_outline_xy"], arrays["wall_outline_len"], bad
        )
    if "enemy_sweep" in arrays:
        if arrays["enemy_sweep"].shape != (n, 2):
            raise StealthsimError(f"{bad} (enemy_sweep has shape {arrays['enemy_sweep'].shape})")
        out["enemy_sweep"] = arrays["enemy_sweep"].astype(np.float64)
    if {"route_xy", "route_len", "route_mode"} <= set(arrays):
        routes = unpack_polylines(arrays["route_xy"], arrays["route_len"], bad)
        modes = tuple(str(m) for m in arrays["route_mode"].reshape(-1))
        if len(routes) != n or len(modes) != n:
            raise StealthsimError(f"{bad} ({len(routes)} routes for {n} enemies)")
        out["enemy_route"], out["enemy_route_mode"] = routes, modes
    return out
