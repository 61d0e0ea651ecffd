"""Wall shapes -> wall cells, and the goal area, with shapely (vectorised over cell centres).

A cell is a wall when its centre lies inside or on the boundary of any wall shape; the map border
is solid (outside the map counts as wall for every reader).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import Polygon, box

from stealthsim.level.schema import Level, Wall


def wall_shape(wall: Wall) -> shapely.Geometry:
    """The shapely polygon of one wall entry."""
    if wall.rect is not None:
        x, y, w, h = wall.rect
        return box(x, y, x + w, y + h)
    return Polygon(wall.polygon)


def cell_centres(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """x, y of every cell centre as [H, W] arrays."""
    ys, xs = np.mgrid[0:height, 0:width]
    return xs + 0.5, ys + 0.5


def rasterize_walls(level: Level) -> np.ndarray:
    """Wall cells of ``level``: those whose centre is inside or on a wall shape.

    Returns
    -------
    np.ndarray
        bool [H, W], ``[y, x]``.
    """
    walls = np.zeros((level.height, level.width), dtype=bool)
    if not level.walls:
        return walls
    # a wall of 1e308 units overflows inside GEOS (numpy's warning, printed without the file's
    # name); the cells it covers come out right all the same
    with np.errstate(over="ignore", invalid="ignore"):
        geom = shapely.union_all([wall_shape(w) for w in level.walls])
        # Only test the centres inside the shapes' bounding box.
        # (clipped to the map, so that infinite bounds after an overflow stay numbers; NaN
        # bounds mean the whole map)
        hi = level.width + level.height + 1.0
        b = geom.bounds
        x0, y0 = (-1.0 if v != v else min(max(v, -1.0), hi) for v in b[:2])
        x1, y1 = (hi if v != v else min(max(v, -1.0), hi) for v in b[2:])
        ix0, iy0 = max(int(np.floor(x0 - 0.5)), 0), max(int(np.floor(y0 - 0.5)), 0)
        ix1 = min(int(np.ceil(x1 + 0.5)), level.width)
        iy1 = min(int(np.ceil(y1 + 0.5)), level.height)
        if ix0 >= ix1 or iy0 >= iy1:
            return walls
        ys, xs = np.mgrid[iy0:iy1, ix0:ix1]
        shapely.prepare(geom)
        walls[iy0:iy1, ix0:ix1] = shapely.intersects_xy(geom, xs + 0.5, ys + 0.5)
    return walls


def goal_area(level: Level, walls: np.ndarray) -> np.ndarray:
    """Goal cells: free cells whose centre is within the goal radius, plus the goal's own cell.

    Returns
    -------
    np.ndarray
        bool [H, W], ``[y, x]``; never true on a cell of ``walls``.
    """
    gx, gy = level.goal.at
    cx, cy = cell_centres(level.width, level.height)
    # a radius past the map's extent covers it all; squared as it is, 1e308 would overflow
    radius = min(level.goal.radius, level.width + level.height)
    area = (cx - gx) ** 2 + (cy - gy) ** 2 <= radius**2 + 1e-9
    ix, iy = int(np.floor(gx)), int(np.floor(gy))
    if 0 <= ix < level.width and 0 <= iy < level.height:
        area[iy, ix] = True
    return area & ~walls
