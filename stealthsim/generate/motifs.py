"""Motif styles: the situations the first-time agent failed on, as generator styles.

Not part of ``mix`` (so every existing seed's levels stay byte-identical); ``--style broad``
cycles through the three styles and these four (:data:`~stealthsim.generate.options.ALL_STYLES`):

* :func:`_duct` -- a one-cell serpentine duct with side pockets, a guard walking all of it;
* :func:`_gallery` -- an open hall of pillars, guards circling pillars and pacing the aisles;
* :func:`_swept` -- the hall style's corridors, every camera sweeping;
* :func:`_office` -- the rooms style (rooms and doors), with more guards.

Guards of the motifs walk at speed 1.0 twice as often as elsewhere (a fast guard arriving from
behind).
"""

from __future__ import annotations

import numpy as np

from stealthsim.generate.draft import _Draft, _Route
from stealthsim.generate.styles import _BUILDERS as _STYLE_BUILDERS
from stealthsim.generate.styles import _hall, _pingpong, _rooms
from stealthsim.tables import plural

#: Guard speeds of the motif styles (the three styles draw from (0.5, 0.5, 1.0)).
MOTIF_SPEEDS = (0.5, 1.0, 1.0)


def _duct(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """A one-cell duct in runs joined at alternate ends, pockets off its sides."""
    gap = int(rng.integers(3, 5))  # rows from one run to the next
    n = min(int(rng.integers(2, 5)), (h - 2) // gap + 1)
    length = int(rng.integers(12, max(13, min(w - 2, 26))))
    if n < 2 or length + 2 > w:
        return None
    x0 = int(rng.integers(1, w - length))
    walls = np.ones((h, w), bool)
    y0 = int(rng.integers(1, h - (n - 1) * gap))
    ys = [y0 + k * gap for k in range(n)]
    path: list[tuple[int, int]] = []
    for k, y in enumerate(ys):
        a, b = (x0, x0 + length - 1) if k % 2 == 0 else (x0 + length - 1, x0)
        walls[y, x0 : x0 + length] = False
        path += [(a, y), (b, y)]
        if k + 1 < n:
            walls[y : ys[k + 1] + 1, b] = False
    pockets = 0
    for y in ys:
        x = x0 + int(rng.integers(2, 5))
        while x < x0 + length - 2:
            side = 1 if rng.random() < 0.5 else -1
            py = y + side
            depth = 1 + int(rng.random() < 0.4)
            cells = [(x, py + side * d) for d in range(depth)]
            if all(0 < cy < h - 1 and walls[cy, cx] for cx, cy in cells) and all(
                walls[cy + side, cx] for cx, cy in cells[-1:] if 0 <= cy + side < h
            ):
                for cx, cy in cells:
                    walls[cy, cx] = False
                pockets += 1
            x += int(rng.integers(3, 7))
    routes = [_pingpong(path[::-1])]
    if n_guards > 1:  # a second guard on half the duct
        routes.append(_pingpong(path[len(path) // 2 :][::-1]))
    return _Draft(
        walls=walls,
        start=path[0],
        heading=0,
        goal=path[-1],
        routes=routes,
        camera_mask=~walls,
        summary=f"a one-cell duct of {plural(n, 'run')}, {plural(pockets, 'pocket')}",
        sweep_share=0.7,
        speeds=MOTIF_SPEEDS,
    )


def _gallery(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """An open hall with a grid of pillars; guards circle pillars and pace the aisles."""
    walls = np.zeros((h, w), bool)
    pitch = int(rng.integers(3, 6))  # pillar to pillar
    size = int(rng.integers(1, 3))  # pillar side
    ox, oy = int(rng.integers(2, 4)), int(rng.integers(2, 4))
    pillars = []
    for py in range(oy, h - 2, pitch):
        for px in range(ox + 2, w - 4, pitch):
            walls[py : py + size, px : px + size] = True
            pillars.append((px, py))
    if len(pillars) < 4:
        return None
    routes = []
    for _ in range(max(n_guards, 1) * 2):
        px, py = pillars[int(rng.integers(len(pillars)))]
        if rng.random() < 0.6:  # round one pillar (or a block of them)
            k = int(rng.integers(1, 3))
            a = k * pitch - pitch + size + 1
            x, y = px - 1, py - 1
            if x + a < w and y + a < h:
                pts = [(x, y), (x + a, y), (x + a, y + a), (x, y + a)]
                c = int(rng.integers(4))
                pts = pts[c:] + pts[:c]
                routes.append(_Route("loop", {4 * a: pts[::-1] if rng.random() < 0.5 else pts}))
        else:  # along the aisle below the pillar row
            y = py - 1
            if 0 <= y < h:
                routes.append(_pingpong([(w - 2, y), (2, y)]))
    start = (0, int(rng.integers(1, h - 1)))
    goal = (w - 1, int(rng.integers(1, h - 1)))
    return _Draft(
        walls=walls,
        start=start,
        heading=0,
        goal=goal,
        routes=routes,
        camera_mask=~walls,
        summary=f"a gallery of {plural(len(pillars), 'pillar')}",
        sweep_share=0.8,
        speeds=MOTIF_SPEEDS,
    )


def _swept(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """The hall style's corridors with every camera sweeping them."""
    draft = _hall(rng, w, h, n_guards)
    if draft is not None:
        draft.sweep_share = 1.0
        draft.summary = "swept: " + draft.summary
    return draft


def _office(rng: np.random.Generator, w: int, h: int, n_guards: int) -> _Draft | None:
    """The rooms style (offices and doors), its guards faster."""
    draft = _rooms(rng, w, h, n_guards)
    if draft is not None:
        draft.speeds = MOTIF_SPEEDS
        draft.summary = "offices: " + draft.summary
    return draft


#: Every builder, the styles' and the motifs'.
BUILDERS = {
    **_STYLE_BUILDERS,
    "duct": _duct,
    "gallery": _gallery,
    "swept": _swept,
    "office": _office,
}
