"""The risk measures and path statistics, each against a value worked out by hand on a corridor."""

from __future__ import annotations

import json

import numpy as np
import pytest

import stealthsim
from stealthsim import metrics
from stealthsim.errors import StealthsimError
from stealthsim.trajectory import Trajectory

# A one-cell-high corridor, 12 cells long. A camera at its east end (cell 11) sweeps its heading
# 0 -> 180 -> 0 degrees over 20 steps (18 degrees per step) with a 10-degree cone and range 4.
# Facing east it looks into the map's border and sees only its own cell; its cone covers the
# corridor only when the heading is exactly 180, at t = 10 (and 30): then it sees cells 7..11.
CORRIDOR = """
version: 1
name: corridor
size: [12, 1]
horizon: 40
start: {at: [0.5, 0.5], heading: east}
goal: {at: [10.5, 0.5], radius: 0}
cameras:
  - at: [11.5, 0.5]
    range: 4
    fov: 10
    sweep: {from: 0, to: 180, period: 20}
"""

# The player walks east to cell 6 (t = 0..6), waits there while the camera looks down the
# corridor (t = 6..10), then walks on to the goal cell 10 (t = 10..14).
CELLS = [0, 1, 2, 3, 4, 5, 6, 6, 6, 6, 6, 7, 8, 9, 10]
ACTIONS = [1] * 6 + [0] * 4 + [1] * 4  # FORWARD x6, STAY x4, FORWARD x4
# space-time length: 14 steps + 10 cells walked
L = 24.0
# steps counted in the per-step sums: t = 0 .. 13 (the last point, t = 14, is not)
COUNTED = CELLS[:-1]


@pytest.fixture
def corridor(write_level):
    return stealthsim.load_level(write_level(CORRIDOR))


def grid_run(cells=CELLS, actions=ACTIONS, method="qcon", reason="goal") -> Trajectory:
    pts = np.array([[t, x + 0.5, 0.5] for t, x in enumerate(cells)], dtype=float)
    return Trajectory("corridor", method, reason == "goal", pts, list(actions), reason)


def test_the_corridor_is_what_the_comments_say(corridor):
    seen = {t: np.nonzero(corridor.fov[t, 0])[0].tolist() for t in range(40)}
    assert seen[10] == seen[30] == [7, 8, 9, 10, 11]
    assert all(seen[t] == [11] for t in range(40) if t not in (10, 30))


def test_danger_is_the_sum_of_inverse_squared_walking_distances(corridor):
    s = metrics.summarize(grid_run(), corridor)
    dist = [11 - x for x in COUNTED]  # walking distance to the camera's cell
    assert dist == [11, 10, 9, 8, 7, 6, 5, 5, 5, 5, 5, 4, 3, 2]
    assert s["danger"] == pytest.approx(sum(1 / d**2 for d in dist) / L)
    assert s["danger3"] == pytest.approx(sum(1 / d**3 for d in dist) / L)


def test_danger_seen_weights_by_how_often_the_cell_is_seen(corridor):
    s = metrics.summarize(grid_run(), corridor)
    # cell 11 is seen at all 40 steps (the maximum); cells 7..10 at 2; cells 0..6 never.
    # counted steps on cells 7, 8, 9 are t = 11, 12, 13 at distances 4, 3, 2
    expected = sum((1 / d**3) * (2 / 40) for d in (4, 3, 2)) / L
    assert s["danger_seen"] == pytest.approx(expected)


def test_line_of_sight_uses_the_facing_and_the_nearest_seen_cell(corridor):
    s = metrics.summarize(grid_run(), corridor)
    # The camera always has a clear line to the player (nothing in between). theta is the angle
    # between its heading h(t) (18 t up to t = 10, then 360 - 18 t) and the direction to the
    # player (west, 180): 180 - 18 t, then 18 t - 180. a = 1 inside the 5-degree half cone, else
    # (355 - theta) / 350. d: to the nearest seen cell, cell 11 except at t = 10 (cell 7).
    rows = [  # (t, theta, d)
        (0, 180, 11), (1, 162, 10), (2, 144, 9), (3, 126, 8), (4, 108, 7), (5, 90, 6),
        (6, 72, 5), (7, 54, 5), (8, 36, 5), (9, 18, 5), (10, 0, 1), (11, 18, 4),
        (12, 36, 3), (13, 54, 2),
    ]  # fmt: skip
    total = 0.0
    for _, theta, d in rows:
        a = 1.0 if theta <= 5 else (355 - theta) / 350
        total += a / d**2
    assert s["line_of_sight"] == pytest.approx(total / L)
    # directly behind the camera (t = 0) the weight is one half
    assert metrics.cone_weight(np.array([180.0]), 10.0)[0] == pytest.approx(0.5)


def test_near_miss_counts_seen_steps_around_each_step(corridor):
    s = metrics.summarize(grid_run(), corridor)
    # cells 7, 8, 9 were seen at t = 10; the player is there at t = 11, 12, 13: k = 1, 2, 3
    # with W = 10 gives (10 - 1)^2 + (10 - 2)^2 + (10 - 3)^2 = 81 + 64 + 49
    assert s["near_miss"] == pytest.approx(194 / L)
    narrow = metrics.summarize(grid_run(), corridor, near_miss_window=3)
    assert narrow["near_miss"] == pytest.approx((2**2 + 1**2) / L)  # k = 3 is outside W = 3


def test_path_statistics(corridor):
    s = metrics.summarize(grid_run(), corridor)
    assert s["steps"] == 14
    assert s["path_length"] == pytest.approx(10.0)
    assert s["heading_changes"] == 0.0
    assert s["waits"] == 4  # t = 6 -> 7 -> 8 -> 9 -> 10
    assert s["turns"] == 0  # FORWARD and STAY only
    assert s["min_enemy_distance"] == pytest.approx(1.0)  # cell 10 next to the camera
    # within 2 cells of a seen cell: t = 10 (cell 7 seen next door) and t = 13 (cell 11)
    assert s["near_seen_steps"] == 2
    # the wait at cell 6 (4 still steps) had the camera's view within 2 cells at t = 10
    assert s["hides"] == 1


def test_summary_keys_are_stable_and_json_ready(corridor):
    s = metrics.summarize(grid_run(), corridor)
    assert list(s) == [
        "danger", "danger3", "danger_seen", "line_of_sight", "near_miss", "steps",
        "path_length", "heading_changes", "turns", "waits",
        "min_enemy_distance", "near_seen_steps", "hides",
    ]  # fmt: skip
    assert list(s) == list(metrics.METRIC_KEYS) == list(metrics.METRIC_HELP)
    assert [f for f in metrics.TrajectoryStats.__dataclass_fields__] == list(metrics.METRIC_KEYS)
    json.dumps(s, allow_nan=False)


def test_a_continuous_path_is_sampled_at_whole_steps(corridor):
    # the same motion as the grid run, given as an RRT would: straight segments, no actions
    pts = np.array([[0, 0.5, 0.5], [6, 6.5, 0.5], [10, 6.5, 0.5], [14, 10.5, 0.5]])
    rrt = Trajectory("corridor", "rrt", True, pts, None, "goal")
    got, want = metrics.summarize(rrt, corridor), metrics.summarize(grid_run(), corridor)
    assert got["turns"] is None
    for key in metrics.METRIC_KEYS:
        if key != "turns":
            assert got[key] == pytest.approx(want[key]), key


def test_sampling_interpolates_between_points(corridor, make_grid_world):
    world = make_grid_world(["...G", "....", "S..."])
    t, xy, cell = metrics.sample_points(np.array([[0, 0.5, 0.5], [2, 2.5, 2.5]]), world)
    assert t.tolist() == [0, 1, 2]
    assert xy[1].tolist() == [1.5, 1.5]
    assert cell.tolist() == [[0, 0], [1, 1], [2, 2]]


def test_walls_block_sight_and_walking(write_level):
    # a wall at cell 5 splits the corridor; the camera at cell 8 looks west at it
    world = stealthsim.load_level(
        write_level("""
        version: 1
        name: split
        size: [10, 1]
        horizon: 20
        start: {at: [0.5, 0.5], heading: east}
        goal: {at: [2.5, 0.5], radius: 0}
        walls: [{rect: [5, 0, 1, 1]}]
        cameras: [{at: [8.5, 0.5], range: 6, fov: 90, heading: 180}]
    """)
    )
    run = grid_run(cells=[0, 1, 2, 2, 2, 2], actions=[1, 1, 0, 0, 0])
    s = metrics.summarize(run, world)
    assert s["danger"] == 0.0  # no walk reaches the camera
    assert s["line_of_sight"] == 0.0  # the wall hides the player
    assert s["near_miss"] == 0.0
    assert s["min_enemy_distance"] == pytest.approx(6.0)  # straight-line, through the wall
    assert s["waits"] == 3
    assert s["hides"] == 0  # waited, but far from any view


def test_grid_distances_walk_around_walls(make_grid_world):
    world = make_grid_world(["...G.", ".###.", "S...."])  # top row first: y = 0 is "S...."
    d = metrics.grid_distances(world.walls, np.array([[2, 0]]))[0]
    assert d[0, 2] == 0
    assert d[2, 2] == 6  # around either end of the wall, not 2 straight up
    assert d[1, 2] == -1  # a wall
    assert d[2, 0] == 4  # (2,0) -> (0,0) -> (0,2)
    # a source standing in a wall starts into its free neighbours
    d = metrics.grid_distances(world.walls, np.array([[2, 1]]))[0]
    assert d[1, 2] == 0 and d[0, 2] == 1 and d[2, 2] == 1
    assert d[1, 0] == 4  # (2,1) -> (2,0) -> (1,0) -> (0,0) -> (0,1)


def test_time_beyond_the_horizon_repeats_like_the_dynamics(corridor):
    from stealthsim.world.timing import frame_index

    period = corridor.period
    assert period == 20
    ts = np.arange(0, 130)
    want = [frame_index(int(t), corridor.horizon, period) for t in ts]
    assert corridor.time_index(ts).tolist() == want


def test_heading_changes_are_quarter_turns_per_cell():
    assert metrics.heading_changes(np.array([[0, 0, 0], [1, 2, 0], [2, 2, 2]])) == 1.0
    u_turn = np.array([[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0, 0]])  # wait, then walk back
    assert metrics.heading_changes(u_turn) == 2.0


def test_turns_are_on_the_spot_and_waits_stand_still(corridor):
    # FORWARD, LEFT, RIGHT (two turns on the spot), STAY twice, FORWARD: 4 still steps
    run = grid_run(cells=[0, 1, 1, 1, 1, 1, 2], actions=[1, 3, 2, 0, 0, 1], reason="timeout")
    s = metrics.summarize(run, corridor)
    assert s["turns"] == 2 and s["waits"] == 2


def test_summarize_runs_says_what_it_averages(corridor):
    runs = [grid_run(), grid_run(cells=CELLS[:8], actions=ACTIONS[:7], reason="timeout")]
    rows = [metrics.summarize(r, corridor) for r in runs]
    ok = [r.success for r in runs]
    every = metrics.summarize_runs(ok, rows, "all")
    assert every["runs"] == 2 and every["successes"] == 1 and every["success_rate"] == 0.5
    assert every["mean_danger_all"] == pytest.approx((rows[0]["danger"] + rows[1]["danger"]) / 2)
    assert metrics.summarize_runs(ok, rows, "success")["mean_steps_success"] == rows[0]["steps"]
    assert not hasattr(metrics, "mean_rows") and not hasattr(metrics, "summarize_many")


@pytest.mark.parametrize(
    ("points", "message"),
    [
        ([[0, 0.5, 0.5], [1, 12.5, 0.5]], "leaves the 12x1 map"),
        ([[3, 0.5, 0.5], [1, 1.5, 0.5]], "backwards"),
        ([], "no points"),
        ([[0, 0.5, 0.5], [1e308, 1.5, 0.5]], "spans 1e\\+308 steps"),  # was a ValueError
    ],
)
def test_impossible_trajectories_are_user_errors(corridor, points, message):
    run = Trajectory("corridor", "qcon", False, np.array(points, dtype=float).reshape(-1, 3))
    with pytest.raises(StealthsimError, match=message):
        metrics.summarize(run, corridor)


def test_one_point_trajectory_measures_zero(corridor):
    run = Trajectory("corridor", "optimal", False, np.array([[0.0, 0.5, 0.5]]), [], "no_path")
    s = metrics.summarize(run, corridor)
    assert s["danger"] == s["near_miss"] == 0.0 and s["steps"] == 0 and s["hides"] == 0
    assert s["min_enemy_distance"] == pytest.approx(11.0)


def test_metrics_module_needs_no_matplotlib():
    import subprocess
    import sys

    code = "import sys, stealthsim.metrics; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_distance_fields_are_reused_between_runs(corridor):
    metrics.summarize(grid_run(), corridor)
    field = metrics._FIELDS[corridor][(11, 0)]  # the camera's cell, walked once for every run
    assert field[0].tolist() == list(range(11, -1, -1))
