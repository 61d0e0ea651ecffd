"""A space-time RRT: the omniscient baseline of Tremblay et al.'s exploration tool (AIIDE 2013).

The tree's nodes are ``(x, y, t)`` points with continuous ``x, y`` (world units, one cell = one
unit) and continuous ``t`` (steps); it grows from the start cell's centre at ``t = 0``. Each
iteration:

1. **sample** a point uniformly in the map × ``[0, T)``; with probability ``goal_bias`` the point
   is drawn in the goal area instead (uniform over its cells, uniform time);
2. **nearest**: among the nodes *earlier in time* from which the sample is reachable at the maximum
   speed (``|Δxy| <= max_speed * Δt``, the sample's backward cone), take the one closest in
   space-time (Euclidean over ``(x, y, max_speed * t)``); samples no node can reach are dropped;
3. **steer**: by default the edge goes straight to the sample (*connect*, as Tremblay's tool does,
   which is why its paths are a few long straight segments); with ``max_edge_steps`` set it stops
   after that many steps along the way (*extend*, the textbook RRT);
4. **collides**: the edge is valid when no point of it lies outside the map, in a wall, or in a cell
   seen at that point's time; ``fov[t]`` holds over ``[t, t + 1)``. The check is exact rather than
   sampled: the edge is walked through every cell × step voxel it enters (a 3-D
   Amanatides-Woo traversal over x, y and t), so no sub-step grazing of a view cone or corner of a
   wall can slip between check points;
5. success when the new node lies in a goal cell; **backtrack** its parents to the root.

"No path" is a result (``success=False``), not an exception. All randomness comes from the
``numpy.random.Generator`` passed in: samples are drawn from it in chunks, in order, and the loop
(nearest neighbour, steer, edge walk, insertion) runs compiled with numba. The nearest-neighbour
search uses an incremental k-d tree over ``(x, y, max_speed * t)`` that prunes whole boxes by the
time and cone constraints as well as by distance; a linear scan made long runs quadratic (12 s for
100,000 iterations on an open 100×100 map, against 0.2 s with the tree).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numba
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)
from stealthsim import seeding
from stealthsim.constants import Reason
from stealthsim.errors import StealthsimError
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

__all__ = [
    "RrtConfig",
    "RrtResult",
    "ValidityChecker",
    "plan_rrt",
    "rrt_trajectories",
    "warm_up",
]


#: The most samples one RRT run may draw: its tree keeps a node per sample (about 100 bytes each),
#: so ten million is a gigabyte; beyond it the arrays could not be allocated.
MAX_ITERATIONS = 10_000_000


@dataclass(frozen=True)
class RrtConfig:
    """Parameters of :func:`plan_rrt`."""

    iterations: int = 100_000
    """Samples drawn (one tree extension attempt each) before giving up."""
    goal_bias: float = 0.05
    """Probability that a sample is drawn in the goal area rather than the whole map."""
    max_speed: float = 1.0
    """The player's maximum speed, cells per step (the grid agent moves at most one cell a step)."""
    max_edge_steps: float | None = None
    """``None``: connect straight to the sample (Tremblay); a number: extend at most that far."""
    stop_at_goal: bool = True
    """Stop at the first node in the goal area (``False`` runs every iteration, for benchmarks)."""

    def validate(self) -> None:
        """Raise :class:`StealthsimError` for values a user could pass on the command line."""
        if not 1 <= self.iterations <= MAX_ITERATIONS:
            raise StealthsimError(
                f"RRT iterations must be within 1..{MAX_ITERATIONS}, got {self.iterations}"
            )
        if not 0.0 <= self.goal_bias <= 1.0:
            raise StealthsimError(f"RRT goal bias must be within [0, 1], got {self.goal_bias}")
        if not (self.max_speed > 0 and math.isfinite(self.max_speed)):
            raise StealthsimError(f"maximum speed must be a positive number, got {self.max_speed}")
        edge = self.max_edge_steps
        if edge is not None and not (edge > 0 and math.isfinite(edge)):
            raise StealthsimError(f"RRT edge length must be a positive number, got {edge}")


@dataclass
class RrtResult:
    """The tree and the path of one RRT run.

    Attributes
    ----------
    success
        Whether a node reached the goal area.
    path
        ``float [k, 3]`` rows ``(t, x, y)`` from the root to the first goal node (``None`` on
        failure).
    nodes
        ``float [n, 3]`` rows ``(t, x, y)`` of every tree node, root first.
    parents
        ``int [n]`` index of each node's parent (``-1`` for the root).
    iterations
        Samples drawn before the run stopped.
    first_solution_iteration
        0-based iteration at which the first goal node was added (``None`` on failure).
    """

    success: bool
    path: np.ndarray | None
    nodes: np.ndarray
    parents: np.ndarray
    iterations: int
    first_solution_iteration: int | None
    extra: dict[str, object] = field(default_factory=dict)

    @property
    def n_nodes(self) -> int:
        """Number of nodes in the tree (the root included)."""
        return int(len(self.nodes))

    def to_trajectory(self, level: str) -> Trajectory:
        """The path as the shared trajectory record (``method: "rrt"``, no actions).

        A failed run gives the root alone with ``reason: "no_path"``.
        """
        points = self.path if self.success and self.path is not None else self.nodes[:1]
        extra = {"iterations": self.iterations, "nodes": self.n_nodes, **self.extra}
        return Trajectory(
            level,
            "rrt",
            self.success,
            np.asarray(points, float),
            None,
            reason=(Reason.GOAL if self.success else Reason.NO_PATH).label,
            extra=extra,
        )


# -- compiled kernels ---------------------------------------------------------------------------


@numba.njit(cache=True)
def _point_free(walls, fov, x, y, t):  # numba kernel (untyped)
    """Inside the map and horizon, not a wall, not seen at step floor(t)."""
    h, w = walls.shape
    if not (x >= 0.0 and y >= 0.0 and t >= 0.0 and x < w and y < h and t < fov.shape[0]):
        return False
    ix, iy, it = int(math.floor(x)), int(math.floor(y)), int(math.floor(t))
    return not (walls[iy, ix] or fov[it, iy, ix])


@numba.njit(cache=True)
def _next_crossing(p0, d, c):
    """Parameter s in [0, inf) at which p0 + s*d leaves voxel index c along one axis."""
    if d > 0.0:
        return (c + 1.0 - p0) / d
    if d < 0.0:
        return (c - p0) / d
    return math.inf


@numba.njit(cache=True)
def _segment_free(walls, fov, x0, y0, t0, x1, y1, t1):
    """True when every point of the segment is free (exact voxel walk, floor semantics).

    A point exactly on a boundary belongs to the voxel above it (floor), so a positive-going axis
    enters the next voxel at its crossing even when that is the segment's end (s = 1), and a
    negative-going one leaves its voxel only strictly before the end (s < 1).
    """
    if not _point_free(walls, fov, x0, y0, t0):
        return False
    h, w = walls.shape
    horizon = fov.shape[0]
    cx, cy, ct = int(math.floor(x0)), int(math.floor(y0)), int(math.floor(t0))
    dx, dy, dt = x1 - x0, y1 - y0, t1 - t0
    sx = 1 if dx > 0 else (-1 if dx < 0 else 0)
    sy = 1 if dy > 0 else (-1 if dy < 0 else 0)
    st = 1 if dt > 0 else (-1 if dt < 0 else 0)
    while True:
        nx = _next_crossing(x0, dx, cx)
        ny = _next_crossing(y0, dy, cy)
        nt = _next_crossing(t0, dt, ct)
        s = min(nx, min(ny, nt))
        take_x = nx == s and ((sx > 0 and s <= 1.0) or (sx < 0 and s < 1.0))
        take_y = ny == s and ((sy > 0 and s <= 1.0) or (sy < 0 and s < 1.0))
        take_t = nt == s and ((st > 0 and s <= 1.0) or (st < 0 and s < 1.0))
        if not (take_x or take_y or take_t):
            return True
        if take_x:
            cx += sx
        if take_y:
            cy += sy
        if take_t:
            ct += st
        if cx < 0 or cy < 0 or ct < 0 or cx >= w or cy >= h or ct >= horizon:
            return False
        if walls[cy, cx] or fov[ct, cy, cx]:
            return False


@numba.njit(cache=True)
def _motion_valid(walls, fov, x0, y0, t0, x1, y1, t1, max_speed):
    """Forward in time, no faster than ``max_speed``, and every point free."""
    dt = t1 - t0
    if not dt > 0.0:
        return False
    if (x1 - x0) ** 2 + (y1 - y0) ** 2 > (max_speed * dt) ** 2:
        return False
    return _segment_free(walls, fov, x0, y0, t0, x1, y1, t1)


# The nearest-neighbour index: an incremental k-d tree over the nodes' (x, y, max_speed * t), with
# leaves of up to _LEAF nodes split at their median along the widest axis when full. Queries prune
# by each subtree's bounding box only (never by split planes), so routing an insertion to the
# "wrong" side of a split can cost speed but never correctness. Besides the usual distance bound, a
# box is skipped when it holds no node earlier than the sample, or when even its earliest node
# could not reach the sample at the maximum speed (the cone test on the box). Ties are broken by
# the lower node index, so the answer is exactly the linear scan's.
_LEAF = 16


@numba.njit(cache=True)
def _kd_new(n_points):
    """Empty tree for up to ``n_points`` points: (lo, hi, child, axis, split, items, fill, size)."""
    m = 2 * (n_points // (_LEAF // 2) + 2)
    lo = np.full((m, 3), np.inf)
    hi = np.full((m, 3), -np.inf)
    child = np.full((m, 2), -1, np.int64)
    axis = np.zeros(m, np.int64)
    split = np.zeros(m)
    items = np.empty((m, _LEAF), np.int64)
    fill = np.zeros(m, np.int64)
    size = np.ones(1, np.int64)  # tree node 0 is the root leaf
    return lo, hi, child, axis, split, items, fill, size


@numba.njit(cache=True)
def _kd_grow_box(lo, hi, k, pts, i):
    for d in range(3):
        lo[k, d] = min(lo[k, d], pts[i, d])
        hi[k, d] = max(hi[k, d], pts[i, d])


@numba.njit(cache=True)
def _kd_insert(tree, pts, i):
    """Add point ``pts[i]`` (rows x, y, tau) to the tree."""
    lo, hi, child, axis, split, items, fill, size = tree
    k = 0
    while child[k, 0] >= 0:
        _kd_grow_box(lo, hi, k, pts, i)
        k = child[k, 0] if pts[i, axis[k]] < split[k] else child[k, 1]
    _kd_grow_box(lo, hi, k, pts, i)
    items[k, fill[k]] = i
    fill[k] += 1
    if fill[k] < _LEAF:
        return
    ax = int(np.argmax(hi[k] - lo[k]))
    vals = np.empty(_LEAF)
    for r in range(_LEAF):
        vals[r] = pts[items[k, r], ax]
    order = np.argsort(vals)
    left, right = size[0], size[0] + 1
    size[0] += 2
    for r in range(_LEAF):
        j = items[k, order[r]]
        c = left if r < _LEAF // 2 else right
        items[c, fill[c]] = j
        fill[c] += 1
        _kd_grow_box(lo, hi, c, pts, j)
    axis[k] = ax
    split[k] = vals[order[_LEAF // 2]]
    child[k, 0], child[k, 1] = left, right
    fill[k] = 0


@numba.njit(cache=True)
def _kd_nearest(tree, pts, qx, qy, qtau, stack):
    """Index of the point closest to (qx, qy, qtau) in the sample's backward cone.

    The cone holds the points with tau < qtau and |xy - q_xy| <= qtau - tau; -1 when it is empty.
    """
    lo, hi, child, axis, split, items, fill, size = tree
    best, best_j = math.inf, -1
    sp = 1
    stack[0] = 0
    while sp > 0:
        sp -= 1
        k = stack[sp]
        if lo[k, 2] >= qtau:
            continue  # no point of this box is earlier than the sample
        gx = max(lo[k, 0] - qx, 0.0, qx - hi[k, 0])
        gy = max(lo[k, 1] - qy, 0.0, qy - hi[k, 1])
        gxy = gx * gx + gy * gy
        reach = qtau - lo[k, 2]
        if gxy > reach * reach:
            continue  # even the box's earliest time cannot reach the sample
        gt = max(qtau - hi[k, 2], 0.0)
        if gxy + gt * gt > best:
            continue
        if child[k, 0] < 0:
            for r in range(fill[k]):
                j = items[k, r]
                dt = qtau - pts[j, 2]
                if dt <= 0.0:
                    continue
                dx = qx - pts[j, 0]
                dy = qy - pts[j, 1]
                d2 = dx * dx + dy * dy
                if d2 > dt * dt:
                    continue
                m = d2 + dt * dt
                if m < best or (m == best and j < best_j):
                    best, best_j = m, j
            continue
        q = qx if axis[k] == 0 else (qy if axis[k] == 1 else qtau)
        near, far = (child[k, 0], child[k, 1]) if q < split[k] else (child[k, 1], child[k, 0])
        stack[sp] = far
        stack[sp + 1] = near  # popped first
        sp += 2
    return best_j


@numba.njit(cache=True)
def _grow(walls, goal, fov, samples, tree_state, state, max_speed, max_edge_steps, stop_at_goal):
    """Run the RRT loop over one chunk of pre-drawn samples ``[k, 3]`` of (x, y, t).

    ``tree_state`` is ``(nodes, pts, parents, kd, stack)``, grown in place; ``state`` holds
    ``[count, goal_node, first_solution_iteration, iterations_done]`` across chunks.
    """
    nodes, pts, parents, kd, stack = tree_state
    count, goal_node, first, done = state[0], state[1], state[2], state[3]
    for i in range(samples.shape[0]):
        it = done
        done += 1
        qx, qy, qt = samples[i, 0], samples[i, 1], samples[i, 2]
        if max_edge_steps <= 0.0 and not _point_free(walls, fov, qx, qy, qt):
            continue  # connect mode ends the edge on the sample itself
        best = _kd_nearest(kd, pts, qx, qy, max_speed * qt, stack)
        if best < 0:
            continue
        pt, px, py = nodes[best, 0], nodes[best, 1], nodes[best, 2]
        if max_edge_steps > 0.0 and qt - pt > max_edge_steps:
            f = max_edge_steps / (qt - pt)
            qx, qy, qt = px + f * (qx - px), py + f * (qy - py), pt + max_edge_steps
        if not _segment_free(walls, fov, px, py, pt, qx, qy, qt):
            continue
        nodes[count, 0], nodes[count, 1], nodes[count, 2] = qt, qx, qy
        pts[count, 0], pts[count, 1], pts[count, 2] = qx, qy, max_speed * qt
        parents[count] = best
        _kd_insert(kd, pts, count)
        count += 1
        if goal_node < 0 and goal[int(math.floor(qy)), int(math.floor(qx))]:
            goal_node, first = count - 1, it
            if stop_at_goal:
                break
    state[0], state[1], state[2], state[3] = count, goal_node, first, done


# -- the planner --------------------------------------------------------------------------------


def _arrays(world: World) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """C-contiguous bool walls, goal and fov (one compiled specialisation for all worlds)."""
    return (
        np.ascontiguousarray(world.walls, dtype=np.bool_),
        np.ascontiguousarray(world.goal, dtype=np.bool_),
        np.ascontiguousarray(world.fov, dtype=np.bool_),
    )


def _root(world: World) -> np.ndarray:
    sx, sy, _ = (int(v) for v in world.start)
    return np.array([sx + 0.5, sy + 0.5, 0.0])


def draw_samples(world: World, n: int, goal_bias: float, rng: np.random.Generator) -> np.ndarray:
    """``float [n, 3]`` samples ``(x, y, t)``: uniform over map × ``[0, T)``, or in the goal area.

    Every sample comes from its own row of one ``rng.random((n, 7))`` draw, so the first ``k``
    samples do not depend on ``n``: a longer run with the same seed extends a shorter one.

    Parameters
    ----------
    world
        The world to sample in.
    n
        Number of samples.
    goal_bias
        Probability of each sample being drawn in the goal area (uniform over its cells).
    rng
        The only source of randomness.
    """
    u = rng.random((n, 7))
    samples = u[:, :3] * np.array([world.width, world.height, world.horizon])
    goal_cells = np.argwhere(world.goal)  # rows (y, x)
    use_goal = u[:, 3] < goal_bias
    if len(goal_cells) and use_goal.any():
        pick = np.minimum((u[use_goal, 4] * len(goal_cells)).astype(np.int64), len(goal_cells) - 1)
        cells = goal_cells[pick]
        samples[use_goal, 0] = cells[:, 1] + u[use_goal, 5]
        samples[use_goal, 1] = cells[:, 0] + u[use_goal, 6]
    return samples


def plan_rrt(
    world: World, config: RrtConfig | None = None, *, rng: np.random.Generator
) -> RrtResult:
    """Grow a space-time RRT from the start at ``t = 0`` until a node lies in the goal area.

    Parameters
    ----------
    world
        The compiled world.
    config
        Iterations, goal bias, maximum speed, connect or extend (default :class:`RrtConfig`).
    rng
        The only source of randomness; the same generator state gives the same tree.

    Returns
    -------
    RrtResult
        ``success=False`` when the iterations ran out first.
    """
    config = config or RrtConfig()
    config.validate()
    walls, goal, fov = _arrays(world)
    n = config.iterations
    speed = float(config.max_speed)
    edge = -1.0 if config.max_edge_steps is None else float(config.max_edge_steps)
    nodes = np.empty((n + 1, 3))  # rows (t, x, y)
    pts = np.empty((n + 1, 3))  # rows (x, y, max_speed * t): the metric space of "nearest"
    parents = np.empty(n + 1, np.int64)
    kd = _kd_new(n + 1)
    tree_state = (nodes, pts, parents, kd, np.empty(kd[0].shape[0] + 2, np.int64))
    x, y, _ = _root(world)
    nodes[0], pts[0], parents[0] = (0.0, x, y), (x, y, 0.0), -1
    _kd_insert(kd, pts, 0)
    in_goal = bool(world.goal[int(y), int(x)])
    state = np.array([1, 0 if in_goal else -1, 0 if in_goal else -1, 0], np.int64)
    # Samples are drawn in growing chunks, so an early success does not pay for drawing all of
    # them; the chunks come from the generator in order, so the samples do not depend on it.
    chunk = 1024
    while state[3] < n and not (config.stop_at_goal and state[1] >= 0):
        k = min(chunk, n - int(state[3]))
        samples = draw_samples(world, k, config.goal_bias, rng)
        _grow(walls, goal, fov, samples, tree_state, state, speed, edge, config.stop_at_goal)
        chunk = min(2 * chunk, 65536)
    count, goal_node, first, done = (int(v) for v in state)
    nodes, parents = nodes[:count].copy(), parents[:count].copy()
    path = None
    if goal_node >= 0:
        chain = [int(goal_node)]
        while parents[chain[-1]] >= 0:
            chain.append(int(parents[chain[-1]]))
        path = nodes[chain[::-1]]
    return RrtResult(
        success=goal_node >= 0,
        path=path,
        nodes=nodes,
        parents=parents,
        iterations=int(done),
        first_solution_iteration=int(first) if first >= 0 else None,
    )


def rrt_trajectories(
    world: World, runs: int, seed: int = 0, config: RrtConfig | None = None
) -> list[Trajectory]:
    """Run the RRT ``runs`` times with seeds ``seed .. seed + runs - 1`` (one generator each).

    Each trajectory records its ``seed``; the share of successful ones is the ``success_rate``.
    """
    out = []
    for s in range(seed, seed + runs):
        result = plan_rrt(world, config, rng=seeding.rng(s))
        result.extra["seed"] = s
        out.append(result.to_trajectory(world.name))
    return out


class ValidityChecker:
    """The RRT's own validity test on one world, for other planners (e.g. OMPL) to plan with.

    States are ``(x, y, t)`` in world units and steps. The checks are the compiled kernels that
    :func:`plan_rrt` uses, so a comparison solves exactly the same problem.

    Parameters
    ----------
    world
        The compiled world.
    max_speed
        Maximum speed in cells per step.
    """

    def __init__(self, world: World, max_speed: float = 1.0) -> None:
        self.walls, self.goal, self.fov = _arrays(world)
        self.max_speed = float(max_speed)
        self.root = _root(world)

    def state_valid(self, x: float, y: float, t: float) -> bool:
        """Inside the map and horizon, not a wall, not seen at step ``floor(t)``."""
        return bool(_point_free(self.walls, self.fov, float(x), float(y), float(t)))

    def motion_valid(self, a: Sequence[float], b: Sequence[float]) -> bool:
        """Whether the straight motion from ``a = (x, y, t)`` to ``b`` is a valid RRT edge.

        Time must increase, the speed must not exceed ``max_speed`` and no point of the segment
        may be in a wall or a seen cell at its time (the exact voxel walk of :func:`plan_rrt`).
        """
        return bool(
            _motion_valid(
                self.walls,
                self.fov,
                float(a[0]),
                float(a[1]),
                float(a[2]),
                float(b[0]),
                float(b[1]),
                float(b[2]),
                self.max_speed,
            )
        )

    def in_goal(self, x: float, y: float) -> bool:
        """Whether the point lies in a goal cell."""
        h, w = self.goal.shape
        return 0 <= x < w and 0 <= y < h and bool(self.goal[int(y), int(x)])


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels, so the first timed run is not charged."""
    world = World(
        walls=np.zeros((2, 2), bool),
        goal=np.array([[False, False], [False, True]]),
        fov=np.zeros((4, 2, 2), bool),
        start=np.array([0, 0, 0]),
        goal_xy=np.array([1.5, 1.5]),
        enemies=np.zeros((4, 0, 3)),
        enemy_kind=np.zeros(0, np.int8),
        enemy_range=np.zeros(0),
        enemy_fov=np.zeros(0),
    )
    plan_rrt(world, RrtConfig(iterations=8), rng=seeding.rng(0))
    ValidityChecker(world).motion_valid((0.5, 0.5, 0.0), (1.0, 1.0, 1.0))
