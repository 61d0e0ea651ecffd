"""The three styles of map, each drawn in the canonical frame: rooms, hall and maze.

:func:`_rooms` (a grid of rooms joined by doors), :func:`_hall` (a serpentine of corridors with
alcoves) and :func:`_maze` (a braided depth-first maze) each return a
:class:`~stealthsim.generate.draft._Draft` with the walls, start, goal and candidate guard
routes, or None when the size does not fit; the helpers above them cut a side into parts and build
pingpong, line and rectangular-loop routes with their trimmed variants.
"""

from __future__ import annotations

import math

import numpy as np

from stealthsim.generate.draft import (
    _Draft,
    _path_length,
    _Route,
    _simplify,
    _trim,
)
from stealthsim.tables import plural

_MIN_KEEP = 0.6  # a guard route may be trimmed to this share of its length, no shorter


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
        summary=f"{plural(n, 'corridor')} {cw} cells wide running {{runs}}, {alcoves} alcoves",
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
