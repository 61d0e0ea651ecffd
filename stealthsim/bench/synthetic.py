"""The synthetic level of the compile and search cases: big, reproducible, built from a seed.

:func:`synthetic_level` writes a plain level model (rooms with doorways, cameras, patrolling
guards), so the compile case times the real level compiler on it and the search case plans on
what the compiler made.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stealthsim.level.schema import Level


def synthetic_level(
    size: int = 200, n_cameras: int = 4, n_guards: int = 6, horizon: int = 2000, seed: int = 0
) -> Level:
    """A reproducible big level: a grid of rooms with doorways, cameras and patrolling guards."""
    rng = np.random.default_rng(seed)
    walls: list[dict[str, Any]] = []
    step = 25
    for k in range(step, size, step):
        # a vertical and a horizontal wall with a door every room
        for a in range(0, size, step):
            door = a + int(rng.integers(3, step - 5))
            walls.append({"rect": [k, a, 1, door - a]})
            walls.append({"rect": [k, door + 3, 1, max(a + step - door - 3, 1)]})
            walls.append({"rect": [a, k, door - a, 1]})
            walls.append({"rect": [door + 3, k, max(a + step - door - 3, 1), 1]})
    cameras = []
    for i in range(n_cameras):
        at = [float(rng.integers(5, size - 5)) + 0.5, float(rng.integers(5, size - 5)) + 0.5]
        if i % 2:
            cameras.append(
                {"at": at, "range": 9, "fov": 60, "sweep": {"from": 0, "to": 180, "period": 50}}
            )
        else:
            cameras.append({"at": at, "range": 8, "fov": 90, "heading": float(90 * i)})
    guards = []
    for i in range(n_guards):
        x0 = float(rng.integers(10, size - 40)) + 0.5
        y0 = float(rng.integers(10, size - 40)) + 0.5
        guards.append(
            {
                "path": [[x0, y0], [x0 + 20, y0], [x0 + 20, y0 + 20], [x0, y0 + 20]],
                "speed": 0.5 if i % 2 else 1.0,
                "mode": "loop" if i % 3 else "pingpong",
                "range": 10,
                "fov": 90,
            }
        )
    data = {
        "version": 1,
        "name": f"bench-{size}",
        "size": [size, size],
        "horizon": horizon,
        "start": {"at": [1.5, 1.5], "heading": "east"},
        "goal": {"at": [size - 1.5, size - 1.5], "radius": 1.0},
        "walls": walls,
        "cameras": cameras,
        "guards": guards,
    }
    return Level.model_validate(data)
