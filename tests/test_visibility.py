"""What enemies see: exact seen-cell sets on tiny maps, and occlusion against a shapely reference.

Every expectation here is worked out by hand from the rule in ``stealthsim.world.visibility``: a
cell is seen when its centre is within range (inclusive), within +-fov/2 of the heading (inclusive)
and the closed segment from the enemy to the centre touches no closed wall-cell square; the
enemy's own cell is always seen; walls never are.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import LineString, box

from stealthsim.level import read_source, validate_source
from stealthsim.world import compile_level, load_world
from stealthsim.world.visibility import line_of_sight


def level_text(size, *, walls=(), cameras=(), guards=(), start=(0.5, 0.5), horizon=8, goal=None):
    """A small level file's text (goal defaults to the top-right cell)."""
    w, h = size
    doc = {
        "version": 1,
        "name": "tiny",
        "size": list(size),
        "horizon": horizon,
        "start": {"at": list(start), "heading": "east"},
        "goal": {"at": list(goal or (w - 0.5, h - 0.5)), "radius": 0},
        "walls": [{"rect": list(r)} for r in walls],
        "cameras": list(cameras),
        "guards": list(guards),
    }
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def compile_text(size, **kw):
    """Compile without the whole-level checks: these tests are about seeing, not playability."""
    return compile_level(validate_source(read_source("tiny.yaml", level_text(size, **kw))))


def seen(fov_t: np.ndarray) -> set[tuple[int, int]]:
    """The seen cells of one step as a set of (x, y)."""
    return {(int(x), int(y)) for y, x in np.argwhere(fov_t)}


# -- static camera and occlusion -----------------------------------------------------------------


def test_static_camera_behind_a_wall_sees_exactly_the_unoccluded_cone(write_level):
    # 6 x 3 map, camera on the west edge of the middle row looking east, wall cell (2, 1) in front:
    #   y=2  . S . x x x        S seen, x hidden by the wall (the ray to (3, 2) grazes its corner)
    #   y=1  C S # x x x
    #   y=0  . S . x x x        column 0 rows 0 and 2 are 90 degrees off the heading: outside fov 90
    path = write_level(
        level_text(
            (6, 3),
            walls=[(2, 1, 1, 1)],
            cameras=[{"at": [0.5, 1.5], "range": 10, "fov": 90, "heading": 0}],
            start=(5.5, 1.5),
        )
    )
    world = load_world(path)
    expected = {(0, 1), (1, 1), (1, 0), (1, 2), (2, 0), (2, 2)}
    for t in range(world.horizon):
        assert seen(world.fov[t]) == expected
    # in front of the wall is seen, straight behind it is not
    assert world.fov[0, 1, 1] and not world.fov[0, 1, 3:].any()


def test_removing_the_wall_reveals_the_cells_behind_it():
    cam = [{"at": [0.5, 1.5], "range": 10, "fov": 90, "heading": 0}]
    world = compile_text((6, 3), cameras=cam)
    # without the wall: the middle row, and the cells of the other rows within 45 degrees
    expected = {(x, 1) for x in range(6)} | {(x, y) for x in range(1, 6) for y in (0, 2)}
    assert seen(world.fov[0]) == expected


def test_sight_never_leaks_through_a_diagonal_gap():
    # walls at (1, 0) and (0, 1) touch at the corner (1, 1): the diagonal ray is blocked there
    cam = [{"at": [0.5, 0.5], "range": 10, "fov": 90, "heading": 45}]
    world = compile_text((3, 3), walls=[(1, 0, 1, 1), (0, 1, 1, 1)], cameras=cam, start=(2.5, 0.5))
    assert seen(world.fov[0]) == {(0, 0)}


# -- sweeping camera -----------------------------------------------------------------------------


def test_sweeping_camera_heading_and_seen_cells_over_one_period():
    # range 1 and fov 90: besides its own cell the camera sees exactly the neighbour it faces
    cam = [{"at": [2.5, 2.5], "range": 1, "fov": 90, "sweep": {"from": 0, "to": 180, "period": 4}}]
    world = compile_text((5, 5), cameras=cam)
    np.testing.assert_allclose(world.enemies[:, 0, 2], [0, 90, 180, 90, 0, 90, 180, 90])
    assert seen(world.fov[0]) == {(2, 2), (3, 2)}  # t = 0: heading `from` = east
    assert seen(world.fov[1]) == {(2, 2), (2, 3)}  # north on the way
    assert seen(world.fov[2]) == {(2, 2), (1, 2)}  # t = period / 2: heading `to` = west
    assert seen(world.fov[3]) == {(2, 2), (2, 3)}  # back through north
    assert seen(world.fov[4]) == seen(world.fov[0])


def test_sweep_is_a_linear_triangle_wave():
    sweep = {"from": 45, "to": 135, "period": 40}
    world = compile_text((5, 5), cameras=[{"at": [2.5, 2.5], "sweep": sweep}], horizon=81)
    heading = world.enemies[:, 0, 2]
    assert heading[0] == 45 and heading[20] == 135 and heading[40] == 45 and heading[80] == 45
    assert heading[10] == pytest.approx(90) and heading[30] == pytest.approx(90)
    assert heading[5] == pytest.approx(67.5) and heading[25] == pytest.approx(112.5)
    np.testing.assert_allclose(world.enemies[:, 0, :2], np.tile([2.5, 2.5], (81, 1)))


# -- guards --------------------------------------------------------------------------------------


def test_pingpong_guard_turns_with_the_heading_of_the_next_step():
    path = [[0.5, 0.5], [2.5, 0.5]]
    guard = {"path": path, "speed": 1, "mode": "pingpong", "range": 1, "fov": 90}
    world = compile_text((4, 1), guards=[guard], start=(3.5, 0.5))
    expected = [(0.5, 0), (1.5, 0), (2.5, 180), (1.5, 180), (0.5, 0), (1.5, 0), (2.5, 180)]
    for t, (x, heading) in enumerate(expected):
        np.testing.assert_allclose(world.enemies[t, 0], [x, 0.5, heading], atol=1e-9)
    # at the far end it already faces back west: it sees where it came from, not the cell ahead
    assert seen(world.fov[2]) == {(2, 0), (1, 0)}
    assert seen(world.fov[1]) == {(1, 0), (2, 0)}
    assert seen(world.fov[4]) == {(0, 0), (1, 0)}


def test_pingpong_guard_faces_the_next_segment_at_a_waypoint_both_ways():
    guard = {"path": [[0.5, 0.5], [2.5, 0.5], [2.5, 2.5]], "speed": 1, "mode": "pingpong"}
    world = compile_text((3, 3), guards=[guard], horizon=10, start=(0.5, 2.5))
    expected = [
        (0.5, 0.5, 0), (1.5, 0.5, 0), (2.5, 0.5, 90), (2.5, 1.5, 90),  # out, turn north at corner
        (2.5, 2.5, 270),  # the end of the path: already facing back (south)
        (2.5, 1.5, 270), (2.5, 0.5, 180),  # back at the corner: faces the way back (west)
        (1.5, 0.5, 180), (0.5, 0.5, 0), (1.5, 0.5, 0),  # the start is the other turn
    ]  # fmt: skip
    np.testing.assert_allclose(world.enemies[:, 0], expected, atol=1e-9)


def test_loop_guard_walks_back_to_its_first_waypoint():
    guard = {"path": [[0.5, 0.5], [2.5, 0.5], [2.5, 1.5], [0.5, 1.5]], "speed": 1, "mode": "loop"}
    world = compile_text((3, 2), guards=[guard], horizon=8, start=(1.5, 1.5))
    expected = [
        (0.5, 0.5, 0), (1.5, 0.5, 0), (2.5, 0.5, 90), (2.5, 1.5, 180),
        (1.5, 1.5, 180), (0.5, 1.5, 270),  # the closing segment, back south to the first waypoint
        (0.5, 0.5, 0), (1.5, 0.5, 0),
    ]  # fmt: skip
    np.testing.assert_allclose(world.enemies[:, 0], expected, atol=1e-9)
    assert world.meta["period"] == 6


def test_loop_guard_at_half_speed_is_between_cell_centres():
    guard = {"path": [[0.5, 0.5], [2.5, 0.5]], "speed": 0.5}  # loop is the default mode
    world = compile_text((3, 1), guards=[guard], horizon=9, start=(2.5, 0.5))
    xs = world.enemies[:, 0, 0]
    np.testing.assert_allclose(xs, [0.5, 1.0, 1.5, 2.0, 2.5, 2.0, 1.5, 1.0, 0.5], atol=1e-9)
    np.testing.assert_allclose(world.enemies[:, 0, 2], [0, 0, 0, 0, 180, 180, 180, 180, 0])
    # standing on the line x = 1 it is in cell 1 (floor), and that cell is seen
    assert world.fov[1, 0, 1]


def test_stationary_guard_keeps_its_heading():
    guard = {"path": [[1.5, 1.5]], "heading": 90, "range": 1, "fov": 90}
    world = compile_text((3, 3), guards=[guard], horizon=3)
    np.testing.assert_allclose(world.enemies[:, 0], [[1.5, 1.5, 90]] * 3)
    for t in range(3):
        assert seen(world.fov[t]) == {(1, 1), (1, 2)}


# -- cone, range and special cells ---------------------------------------------------------------


def test_fov_360_sees_all_around_and_359_misses_straight_behind():
    def at(fov: float) -> set[tuple[int, int]]:
        cam = {"at": [2.5, 2.5], "range": 1.5, "fov": fov, "heading": 0}
        return seen(compile_text((5, 5), cameras=[cam]).fov[0])

    block = {(x, y) for x in (1, 2, 3) for y in (1, 2, 3)}  # diagonals at sqrt(2) <= 1.5
    assert at(360) == block
    assert at(359) == block - {(1, 2)}  # the cell due west is 180 degrees off


def test_cone_edges_are_inclusive():
    # heading 45, fov 90: the cells due east and due north are exactly on the cone's edges
    cam = {"at": [0.5, 0.5], "range": 1, "fov": 90, "heading": 45}
    world = compile_text((3, 3), cameras=[cam], start=(2.5, 2.5))
    assert seen(world.fov[0]) == {(0, 0), (1, 0), (0, 1)}


def test_range_boundary_is_inclusive():
    # cell (4, 3) is exactly 5 from the camera (3-4-5), cell (5, 0) is 5 away along the row
    cam = {"at": [0.5, 0.5], "range": 5, "fov": 360, "heading": 0}
    world = compile_text((7, 5), cameras=[cam], start=(6.5, 4.5))
    cells = seen(world.fov[0])
    assert {(4, 3), (3, 4), (5, 0), (0, 4)} <= cells
    assert not {(6, 0), (4, 4), (5, 1)} & cells
    xs, ys = np.meshgrid(np.arange(7) + 0.5, np.arange(5) + 0.5)
    assert seen(world.fov[0]) == seen((xs - 0.5) ** 2 + (ys - 0.5) ** 2 <= 25)


def test_enemys_own_cell_is_seen_even_outside_its_range_and_cone():
    # the camera sits near the top-right corner of its cell looking east: the cell's centre is
    # behind it and farther than its range
    cam = {"at": [2.9, 2.9], "range": 0.2, "fov": 10, "heading": 0}
    world = compile_text((5, 5), cameras=[cam])
    assert seen(world.fov[0]) == {(2, 2)}


def test_walls_are_never_seen_even_with_the_enemy_inside_one():
    cams = [
        {"at": [2.5, 2.5], "range": 10, "fov": 360, "heading": 0},
        {"at": [0.5, 4.5], "range": 10, "fov": 360, "heading": 0},  # inside wall cell (0, 4)
    ]
    world = compile_text((5, 5), walls=[(0, 4, 2, 1), (3, 1, 1, 1)], cameras=cams, start=(4.5, 0.5))
    assert world.walls[4, 0] and world.walls[1, 3]
    assert not (world.fov & world.walls[None]).any()
    assert world.fov[0].sum() > 0


def test_the_map_border_blocks_like_a_wall():
    walls = np.zeros((3, 3), dtype=bool)
    inside = np.array([[1.5, 1.5]])
    assert line_of_sight(walls, inside, np.array([[2.5, 2.5]]))[0]
    assert not line_of_sight(walls, inside, np.array([[4.5, 1.5]]))[0]
    assert not line_of_sight(walls, inside, np.array([[1.5, -0.5]]))[0]


# -- line_of_sight against shapely ---------------------------------------------------------------


def reference_los(walls: np.ndarray, origins: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """True when the segment misses the union of closed wall-cell squares (shapely)."""
    ys, xs = np.nonzero(walls)
    union = shapely.union_all([box(x, y, x + 1, y + 1) for x, y in zip(xs, ys, strict=True)])
    return np.array(
        [not LineString([o, t]).intersects(union) for o, t in zip(origins, targets, strict=True)]
    )


def random_segments(rng: np.random.Generator, w: int, h: int, n: int) -> tuple:
    """Half between cell centres, half between random points strictly inside the map."""
    half = n // 2
    cells_o = rng.integers(0, [w, h], size=(half, 2)) + 0.5
    cells_t = rng.integers(0, [w, h], size=(half, 2)) + 0.5
    pts_o = rng.uniform(0.01, 1.0, size=(n - half, 2)) * [w - 0.02, h - 0.02] + 0.01
    pts_t = rng.uniform(0.01, 1.0, size=(n - half, 2)) * [w - 0.02, h - 0.02] + 0.01
    o, t = np.vstack([cells_o, pts_o]), np.vstack([cells_t, pts_t])
    keep = np.any(o != t, axis=1)  # no zero-length segments
    return o[keep], t[keep]


@pytest.mark.parametrize("seed", range(12))
def test_line_of_sight_agrees_with_shapely_on_random_grids(seed):
    rng = np.random.default_rng(seed)
    w, h = rng.integers(2, 9, size=2)
    walls = rng.random((h, w)) < rng.uniform(0.1, 0.4)
    if not walls.any():
        walls[rng.integers(h), rng.integers(w)] = True
    origins, targets = random_segments(rng, w, h, 400)
    got = line_of_sight(walls, origins, targets)
    want = reference_los(walls, origins, targets)
    bad = np.nonzero(got != want)[0]
    assert bad.size == 0, [(origins[i].tolist(), targets[i].tolist(), want[i]) for i in bad[:5]]
    assert want.any() and not want.all()  # the sample has both outcomes


def off_grid(v: float) -> bool:
    return abs(v - round(v)) > 1e-6


@st.composite
def grid_and_segment(draw):
    w, h = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    cells = draw(st.lists(st.booleans(), min_size=w * h, max_size=w * h))
    walls = np.array(cells, dtype=bool).reshape(h, w)
    if draw(st.booleans()):  # cell centres: exact corner grazes are common
        xs = st.integers(0, w - 1).map(lambda v: v + 0.5)
        ys = st.integers(0, h - 1).map(lambda v: v + 0.5)
    else:  # random points, off the grid lines (an endpoint exactly on one is a convention)
        xs = st.floats(0.01, w - 0.01).filter(off_grid)
        ys = st.floats(0.01, h - 0.01).filter(off_grid)
    o = (draw(xs), draw(ys))
    t = draw(st.tuples(xs, ys).filter(lambda p: p != o))
    return walls, np.array([o]), np.array([t])


@settings(max_examples=200, deadline=None)
@given(grid_and_segment())
def test_line_of_sight_agrees_with_shapely_property(case):
    walls, o, t = case
    if not walls.any():
        assert line_of_sight(walls, o, t)[0]
    else:
        assert line_of_sight(walls, o, t)[0] == reference_los(walls, o, t)[0]


# -- the segment kernel's shortcut ---------------------------------------------------------------


@pytest.mark.parametrize("seed", range(6))
def test_the_open_box_shortcut_changes_no_answer(seed):
    """A segment whose bounding box holds no wall is clear: the same answers as the full test.

    The full test alone is the kernel given a count table that sees a wall in every box.
    """
    from stealthsim.world.visibility import segments_clear, wall_counts

    rng = np.random.default_rng(seed)
    w, h = rng.integers(8, 40, size=2)
    walls = rng.random((h, w)) < rng.uniform(0.02, 0.2)  # sparse: many boxes without a wall
    padded = np.pad(walls, 1, constant_values=True)
    origins, targets = random_segments(rng, w, h, 4000)
    on_lines = rng.integers(0, [w, h], size=(500, 2)).astype(float)  # grid corners and lines
    origins = np.vstack([origins, on_lines, on_lines[:, ::-1] % [w, h] + [0.5, 0.0]])
    targets = np.vstack([targets, on_lines[::-1], on_lines % [w, h] + [0.0, 0.5]])
    fast = segments_clear(padded, wall_counts(padded), origins, targets)
    full = segments_clear(padded, wall_counts(np.ones_like(padded)), origins, targets)
    np.testing.assert_array_equal(fast, full)
    assert 0.05 < fast.mean() < 0.95  # both outcomes, often


def test_a_long_open_view_is_fast_and_clear():
    """Across an open floor 100,000 cells long every centre is in sight (the shortcut's case)."""
    walls = np.zeros((1, 100_000), bool)
    centres = np.column_stack([np.arange(100_000) + 0.5, np.full(100_000, 0.5)])
    assert line_of_sight(walls, centres[:1], centres).all()
    walls[0, 50_000] = True
    seen = line_of_sight(walls, centres[:1], centres)
    assert seen[:50_000].all() and not seen[50_000:].any()


def test_a_long_range_on_a_long_thin_map_keeps_a_thin_stencil():
    """200,000 x 1 cells, range 1e5: the stencil is cut to the map (it asked for 596 GiB)."""
    from stealthsim.world.visibility import enemy_view, map_reach, stencil

    walls = np.zeros((1, 200_000), bool)
    poses = np.array([[100_000.5, 0.5, 0.0]])
    dx, dy = stencil(1e5, map_reach(poses, walls.shape))
    assert set(np.unique(dy).tolist()) <= {-2, -1, 0, 1, 2} and len(dx) < 5 * 200_010
    t, y, x = enemy_view(walls, poses, 1e5, 90.0)
    assert (y == 0).all() and x.min() == 100_000 and x.max() == 199_999  # its cone, to the end
