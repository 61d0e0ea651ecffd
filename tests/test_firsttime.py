"""The first-time player: legal, never luckier than the exact search, blind to what it cannot see.

The information tests use pairs of tiny levels that differ only in something hidden (a guard's
route, an extra guard, a camera's sweep, the level's name). The step ``t*`` until which the two
levels look the same to the player is computed here, independently of the planner: the union of
the views (line of sight from cell centres) of every cell the player could have walked to by
step ``k`` must show the same enemies and the same seen cells in both levels at every step up
to ``k``. Before ``t*`` the two runs must take the same actions; a planner that peeks at the
world's frames (shown by :func:`test_a_peeking_player_fails_the_pairs`) does not.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import FIG6, FIG7, FIG9, LEVELS

from stealthsim import load_level
from stealthsim.agent import firsttime as ft
from stealthsim.agent.dynamics import step_world
from stealthsim.agent.firsttime import FirstTimeConfig, firsttime_runs, paint_cones, play
from stealthsim.constants import CAUGHT, Action
from stealthsim.errors import StealthsimError
from stealthsim.world.visibility import line_of_sight
from stealthsim.world.world import World

H7 = LEVELS / "heldout" / "h7-office-block.yaml"
T2 = LEVELS / "train" / "t2-alcove-lane.yaml"
H5 = LEVELS / "heldout" / "h5-camera-doorways.yaml"


def _world(write_level, text: str, name: str) -> World:
    return load_level(write_level(text, f"{name}.yaml"))


# -- the seeing rule ---------------------------------------------------------------------------


@pytest.mark.parametrize("path", [FIG6, FIG7, FIG9, H5], ids=lambda p: p.stem)
def test_predicted_cones_paint_exactly_the_worlds_seen_cells(path: Path) -> None:
    """Cones painted from the true poses are the compiled fov, cell for cell, at every step."""
    world = load_level(path)
    views = ft.Views(world.walls, None)
    steps = range(0, world.horizon, max(1, world.horizon // 60))
    grid = np.zeros((len(steps), *world.walls.shape), bool)
    ks, poses, ranges, fovs = [], [], [], []
    for k, t in enumerate(steps):
        for e in range(world.n_enemies):
            ks.append(k)
            poses.append(tuple(float(v) for v in world.enemies[t, e]))
            ranges.append(float(world.enemy_range[e]))
            fovs.append(float(world.enemy_fov[e]))
    paint_cones(views, grid, ks, poses, ranges, fovs)
    np.testing.assert_array_equal(grid, world.fov[list(steps)])


# -- legal paths, and never luckier than the exact search --------------------------------------


def _assert_legal(world: World, traj) -> None:
    headings = traj.extra["headings"]
    pts = traj.points
    t0 = int(pts[0, 0])
    x, y, h = int(pts[0, 1]), int(pts[0, 2]), headings[0]
    assert (x, y, h) == tuple(int(v) for v in world.start)
    for i, action in enumerate(traj.actions):
        r = step_world(world, t0 + i, x, y, h, action)
        assert r.outcome_name != "collision", f"step {i}: {Action(action).name} into a wall"
        x, y, h = r.x, r.y, r.heading
        assert (x + 0.5, y + 0.5, h) == (pts[i + 1, 1], pts[i + 1, 2], headings[i + 1])
        assert int(pts[i + 1, 0]) == t0 + i + 1
        seen = bool(world.fov[world.time_index(t0 + i + 1), y, x])
        last = i == len(traj.actions) - 1
        assert not seen or (last and traj.reason == "caught"), f"in a seen cell at step {i + 1}"
        assert not world.walls[y, x]
    if traj.success:
        assert world.goal[y, x]


@pytest.mark.parametrize("path", [FIG6, FIG9, H5], ids=lambda p: p.stem)
def test_every_step_is_a_legal_move_outside_the_seen_cells(path: Path) -> None:
    world = load_level(path)
    result = firsttime_runs(world, 4)
    assert any(result.fair), "it gets through somewhere (a player that never moves would pass)"
    for traj in result.trajectories:
        _assert_legal(world, traj)
        assert traj.reason in {"goal", "caught", "timeout"}


@pytest.mark.parametrize("path", [FIG9, H7, T2], ids=lambda p: p.stem)
def test_never_through_where_the_exact_search_is_not(path: Path) -> None:
    """With 60 steps to make it, some phases are exactly unsafe; the player fails all of them."""
    world = load_level(path)
    result = firsttime_runs(world, 16, max_steps=60)
    assert not all(result.entry_safe), "the level has exactly-unsafe phases at this time-out"
    assert any(result.fair)
    for fair, safe in zip(result.fair, result.entry_safe, strict=True):
        assert safe or not fair


def test_the_same_options_give_the_same_runs() -> None:
    world = load_level(FIG7)
    a = firsttime_runs(world, 3)
    b = firsttime_runs(world, 3)
    assert [t.to_dict() for t in a.trajectories] == [t.to_dict() for t in b.trajectories]
    assert a.facts() == b.facts()


def test_a_range_beyond_the_map_sees_what_the_map_holds(write_level) -> None:
    """A camera of range 1e308 is the camera of the map's reach (it once asked for 58 TiB)."""
    from test_hardening_data import CAMERA_LEVEL  # the compiler's own case of a huge range

    far = _world(write_level, CAMERA_LEVEL.format(range="1e308"), "far")
    near = _world(write_level, CAMERA_LEVEL.format(range=math.hypot(10, 10)), "near")
    a, b = firsttime_runs(far, 3), firsttime_runs(near, 3)
    assert [t.actions for t in a.trajectories] == [t.actions for t in b.trajectories]
    assert a.fair == b.fair and a.entry_safe == b.entry_safe


def test_the_same_runs_are_played_once_and_handed_out_as_copies(monkeypatch) -> None:
    """A compare of the first-time player and QCON (whose verdict plays it too) plays it once."""
    from stealthsim import api

    monkeypatch.setattr(ft, "_PLAYED", {})
    played = []
    real = ft.play

    def counted(world, phase, *args, **kwargs):
        played.append(phase)
        return real(world, phase, *args, **kwargs)

    monkeypatch.setattr(ft, "play", counted)
    world = load_level(FIG7)
    state = dict(vars(world))
    a = firsttime_runs(world, 3)
    # nothing is cached into the world: practice plays the player in a thread while its process
    # pool pickles the same world (a cached digest once broke that pickling)
    assert vars(world).keys() == state.keys()
    a.trajectories[0].extra["mine"] = True
    b = firsttime_runs(world, 3)
    assert len(played) == 3 and "mine" not in b.trajectories[0].extra
    firsttime_runs(world, 3, FirstTimeConfig(memory=5))  # another config plays again
    firsttime_runs(world, 3, max_steps=40)  # and so does another step limit
    assert len(played) == 9
    played.clear()
    comparison = api.compare(FIG6, ("firsttime", "qcon"), runs=2)
    assert len(played) == 2  # not 4
    first, agent = comparison.methods["firsttime"], comparison.methods["qcon"]
    assert agent["fair"] == first["fair"] and agent["verdict"]["kind"]
    played.clear()
    firsttime_runs(load_level(FIG7), 3)  # the same level read again: another world, played again
    assert len(played) == 3
    for runs in range(1, ft._PLAYED_KEPT + 3):  # the memory stays small
        firsttime_runs(world, runs)
    assert len(ft._PLAYED) == ft._PLAYED_KEPT


# -- information: pairs of levels the player cannot tell apart before t* ------------------------

# A corridor east from the start forks at x = 6 into a northern and a southern branch, which run
# east along the map's top and bottom rows around a solid block and meet again in a column at
# x = 15 holding the goal. From the fork neither branch's east-west part can be seen: it lies
# round a corner. A hidden guard or camera on one branch blocks it for good.
BASE = """
version: 1
name: {name}
size: [16, 12]
horizon: 240
start: {{at: [0.5, 5.5], heading: east}}
goal: {{at: [15.5, 5.5], radius: 0.5}}
walls:
  - rect: [0, 0, 6, 5]
  - rect: [0, 6, 6, 6]
  - rect: [7, 1, 8, 10]
{enemies}
"""
GUARD_A = """
guards:
  - {path: [[9.5, 11.5], [13.5, 11.5]], speed: 0.5, mode: pingpong, range: 3, fov: 90}
"""
GUARD_B = """
guards:
  - {path: [[9.5, 0.5], [13.5, 0.5]], speed: 0.5, mode: pingpong, range: 3, fov: 90}
"""
TWO_GUARDS = """
guards:
  - {path: [[9.5, 11.5], [13.5, 11.5]], speed: 0.5, mode: pingpong, range: 3, fov: 90}
  - {path: [[9.5, 0.5], [12.5, 0.5]], speed: 0.25, mode: pingpong, range: 4, fov: 120}
"""
CAMERA_STILL = """
cameras:
  - {at: [15.5, 11.5], heading: 180, range: 5, fov: 60}
"""
CAMERA_SWEEP = """
cameras:
  - {at: [15.5, 11.5], range: 5, fov: 60, sweep: {from: 180, to: 270, period: 40}}
"""
PAIRS = {
    "guard-route": (GUARD_A, GUARD_B),
    "extra-guard": (GUARD_A, TWO_GUARDS),
    "camera-sweep": (CAMERA_STILL, CAMERA_SWEEP),
}


def _walk_distance(world: World) -> np.ndarray:
    """Steps from the start to every cell, over free cells (a lower bound on the player's)."""
    h, w = world.walls.shape
    dist = np.full((h, w), -1)
    sx, sy = int(world.start[0]), int(world.start[1])
    dist[sy, sx] = 0
    frontier = [(sx, sy)]
    while frontier:
        nxt = []
        for x, y in frontier:
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                nx, ny = x + dx, y + dy
                if 0 <= nx < w and 0 <= ny < h and not world.walls[ny, nx] and dist[ny, nx] < 0:
                    dist[ny, nx] = dist[y, x] + 1
                    nxt.append((nx, ny))
        frontier = nxt
    return dist


def _view(world: World, x: int, y: int) -> np.ndarray:
    h, w = world.walls.shape
    ys, xs = np.nonzero(~world.walls)
    targets = np.column_stack([xs + 0.5, ys + 0.5])
    clear = line_of_sight(world.walls, np.tile([x + 0.5, y + 0.5], (len(xs), 1)), targets)
    view = np.zeros((h, w), bool)
    view[ys[clear], xs[clear]] = True
    return view


def _visible_enemies(world: World, t: int, region: np.ndarray) -> set:
    out = set()
    for e in range(world.n_enemies):
        x, y, heading = world.enemies[world.time_index(t), e]
        if region[int(math.floor(y)), int(math.floor(x))]:
            out.add((round(x, 6), round(y, 6), round(heading % 360, 6)))
    return out


def blind_until(a: World, b: World) -> int:
    """The first step ``t*`` at which the player could tell ``a`` from ``b`` (an upper bound).

    Up to step ``k`` the player can only have stood in cells within walking distance ``k`` of the
    start; if the union of their views shows the same things in both levels at every step up to
    ``k``, its observations up to ``k`` are the same.
    """
    dist = _walk_distance(a)
    region = np.zeros(a.walls.shape, bool)
    for k in range(a.horizon):
        for y, x in zip(*np.nonzero(dist == k), strict=True):
            region |= _view(a, int(x), int(y))
        for t in range(k + 1):
            same_cells = np.array_equal(a.fov[t] & region, b.fov[t] & region)
            if not same_cells or _visible_enemies(a, t, region) != _visible_enemies(b, t, region):
                return k
    return a.horizon


def _actions(world: World, phase: int = 0) -> list[int]:
    return play(world, phase).trajectory.actions


@pytest.mark.parametrize("pair", sorted(PAIRS))
def test_levels_alike_until_t_star_give_the_same_actions_until_t_star(write_level, pair) -> None:
    one, two = PAIRS[pair]
    a = _world(write_level, BASE.format(name="alike", enemies=one), "a")
    b = _world(write_level, BASE.format(name="alike", enemies=two), "b")
    assert not np.array_equal(
        a.fov[: min(a.horizon, b.horizon)], b.fov[: min(a.horizon, b.horizon)]
    )
    t_star = blind_until(a, b)
    assert t_star >= 8, "the pair is alike for a while"
    run_a, run_b = _actions(a), _actions(b)
    assert run_a[:t_star] == run_b[:t_star]


def test_the_levels_name_and_file_do_not_matter(write_level) -> None:
    a = _world(write_level, BASE.format(name="alpha", enemies=GUARD_A), "alpha")
    b = _world(write_level, BASE.format(name="omega", enemies=GUARD_A), "omega-other-file")
    assert _actions(a) == _actions(b)


def test_a_peeking_player_fails_the_pairs(write_level, monkeypatch) -> None:
    """The pair test can fail: a player that sees through walls acts on hidden differences."""

    class XRay(ft.Views):
        def player(self, x: int, y: int) -> np.ndarray:
            return ~self.walls  # every cell, walls or not in the way

    monkeypatch.setattr(ft, "Views", XRay)
    differs = 0
    for one, two in PAIRS.values():
        a = _world(write_level, BASE.format(name="alike", enemies=one), "a")
        b = _world(write_level, BASE.format(name="alike", enemies=two), "b")
        t_star = blind_until(a, b)
        differs += _actions(a)[:t_star] != _actions(b)[:t_star]
    assert differs >= 1


# -- unfair moments ------------------------------------------------------------------------------

# A corridor east (y 1) to a one-cell passage north (x 10), with the goal in a pocket off its
# side (x 11..13, y 7). A guard walks up and down the passage at one cell a step: its cone
# reaches the corner cell (10, 1) at step 9, just as the player steps into it, and the player can
# never see up the passage from the corridor. The level is fair to an omniscient player, who
# waits for the guard to turn back up and follows it to the pocket.
SURPRISE = """
version: 1
name: surprise
size: [13, 15]
horizon: 100
start: {at: [1.5, 1.5], heading: east}
goal: {at: [12.5, 7.5], radius: 0.5}
walls:
  - rect: [0, 0, 13, 1]
  - rect: [0, 2, 10, 13]
  - rect: [11, 1, 2, 6]
  - rect: [11, 8, 2, 7]
guards:
  - {path: [[10.5, 13.5], [10.5, 1.5]], speed: 1, mode: pingpong, range: 3, fov: 90}
"""


def test_a_guard_from_nowhere_is_an_unfair_moment(write_level) -> None:
    world = _world(write_level, SURPRISE, "surprise")
    result = firsttime_runs(world, 1)
    assert result.entry_safe == [True]
    traj = result.trajectories[0]
    assert traj.reason == "caught"
    assert traj.extra["caught_by"] == 0 and traj.extra["first_seen"] is None
    assert result.unfair == [
        {
            "run": 0,
            "phase": 0,
            "t": 9,
            "x": 10.5,
            "y": 1.5,
            "enemy": 0,
            "kind": "guard",
            "first_seen": None,
            "seen_for": None,
        }
    ]
    # the world agrees: that cell is seen at that step, by that guard
    assert world.fov[9, 1, 10]
    assert step_world(world, 8, 9, 1, 0, int(Action.FORWARD)).outcome == CAUGHT


def test_a_capture_by_a_long_known_guard_is_not_unfair() -> None:
    """fig9's player is caught, if at all, by the one guard it has watched for many steps."""
    world = load_level(FIG9)
    result = firsttime_runs(world, 10, FirstTimeConfig(guard_turns=False))
    caught = [t for t in result.trajectories if t.reason == "caught"]
    assert caught, "this configuration follows the guard too closely somewhere"
    for t in caught:
        assert t.points[-1, 0] - t.extra["first_seen"] >= 4
    assert result.unfair == []


def test_options_are_checked() -> None:
    for bad in (
        {"predict": "psychic"},
        {"horizon": 0},
        {"view_radius": 0.0},
        {"memory": -1},
    ):
        with pytest.raises(StealthsimError):
            FirstTimeConfig(**bad).validate()


def test_every_option_is_documented() -> None:
    import ast
    import inspect

    src = inspect.getsource(FirstTimeConfig)
    body = ast.parse(src).body[0].body
    for i, node in enumerate(body):
        if isinstance(node, ast.AnnAssign):
            doc = body[i + 1]
            assert isinstance(doc, ast.Expr) and isinstance(doc.value, ast.Constant), node.target.id


def test_the_reachable_model_runs_legally() -> None:
    world = load_level(FIG9)
    result = firsttime_runs(world, 2, FirstTimeConfig(predict="reachable"))
    for traj in result.trajectories:
        _assert_legal(world, traj)


def test_the_registry_runs_it_with_its_facts(write_level) -> None:
    from stealthsim import methods

    world = _world(write_level, SURPRISE, "surprise")
    result = methods.solve("firsttime", world, methods.FirstTimeOptions(runs=2))
    assert result.method == "firsttime" and len(result.trajectories) == 2
    facts = result.facts
    assert facts["fair"] == [t.success for t in result.trajectories]
    assert len(facts["entry_safe"]) == 2 and facts["fair_phases"]["phases"] == 2
    assert [m["run"] for m in facts["unfair_moments"]] == [
        i for i, t in enumerate(result.trajectories) if t.extra.get("unfair")
    ]
    assert facts["unfair_moments"][0]["t"] == 9
    with pytest.raises(StealthsimError):
        methods.solve("firsttime", world, methods.FirstTimeOptions(runs=0))


@pytest.mark.parametrize("path", [FIG7, H5, LEVELS / "heldout" / "h8-warehouse-yard.yaml"])
def test_the_players_view_is_line_of_sight_to_every_open_cell(path: Path) -> None:
    """The player's view from a cell is the world's wall rule towards every open cell's centre."""
    world = load_level(path)
    views = ft.Views(world.walls, None)
    rng = np.random.default_rng(0)
    ys, xs = np.nonzero(~world.walls)
    centres = np.column_stack([xs + 0.5, ys + 0.5])
    for j in rng.integers(len(xs), size=6):
        view = views.player(int(xs[j]), int(ys[j]))
        expected = np.zeros_like(world.walls)
        expected[ys, xs] = line_of_sight(world.walls, np.tile(centres[j], (len(xs), 1)), centres)
        np.testing.assert_array_equal(view, expected)
        assert 0 < view.sum() < len(xs)  # some cells in view, some hidden


def test_the_bench_case_times_whole_runs_on_a_60x40_level() -> None:
    from stealthsim.bench.cases import CASES, bench_firsttime
    from stealthsim.bench.timing import QUICK

    assert bench_firsttime in CASES
    (row,) = bench_firsttime(QUICK)
    assert row.case == "first-time player, one run, 60x40" and row.unit == "s"
    assert row.extra["runs"] == 3 and max(row.extra["steps"]) > 100
    assert 0 < row.value < 10  # the target is 1 s; a loaded test machine gets slack


def test_dead_reckoning_walks_on_stops_at_the_first_wall_for_good_and_is_kept_while_memory_holds():
    """A guard seen at (1.5, 2.5) facing east at 1.5 cells a step, a wall at x = 6."""
    walls = np.zeros((5, 10), bool)
    walls[:, 6] = True
    walls[2, 8] = True  # beyond the wall: never reached, the walk has stopped for good
    m = ft.Memory(ft.GUARD, 4.0, 90.0, 0, 10, 1.5, 2.5, 0.0, speed=1.5)
    belief = ft.Belief(enemies={3: m})
    walk = ft.reckoning(belief, 3, walls, 1.0)
    # 6.0 is in the wall: it stops at 4.5 and stays
    xs = [4.5 if k >= 2 else 1.5 + 1.5 * k for k in range(6)]
    assert [walk.pose(k) for k in range(6)] == [(x, 2.5) for x in xs]
    assert ft.reckoning(belief, 3, walls, 1.0) is walk  # the same memory: the same walk
    m.last_seen, m.x = 12, 2.0  # seen again: a new walk from there
    again = ft.reckoning(belief, 3, walls, 1.0)
    assert again is not walk and again.pose(1) == (3.5, 2.5)
    m.speed = None  # not yet seen on consecutive steps: the assumed speed
    assert ft.reckoning(belief, 3, walls, 0.5).pose(2) == (3.0, 2.5)
    views = ft.Views(walls, None)
    where = ft.reckoning(belief, 3, walls, 0.5).positions(views, 1, 3)
    assert where.tolist() == [views.position(x, 2.5, 4.0) for x in (2.5, 3.0, 3.5)]


def test_a_camera_seen_again_after_a_gap_may_sweep_either_way_and_its_turn_is_where_it_fits():
    """A camera sweeping at 3 degrees a step, seen at steps 0-1 going up and 10-11 going down."""
    walls = np.zeros((9, 9), bool)
    views = ft.Views(walls, None)
    config = FirstTimeConfig()
    belief = ft.Belief()

    def seen(t, heading):
        obs = ft.Observation(t, np.ones((9, 9), bool), [], np.zeros((9, 9), bool))
        obs.enemies.append(ft.Sighting(0, ft.CAMERA, 4.5, 4.5, heading, 4.0, 40.0))
        ft.remember(belief, obs, views, config)

    seen(0, 90.0)
    seen(1, 93.0)
    m = belief.enemies[0]
    assert (m.rate, m.rate_at, m.rate_heading, m.max_rate) == (3.0, 1, 93.0, 3.0)
    seen(10, 99.0)  # not seen for 8 steps: which way it sweeps now is not known
    assert m.turn_low is None and m.turn_high is None and m.rate_at == 1
    _, heads = ft._camera_track(m, 10, 2, watched=False)
    assert heads.tolist() == [102.0, 105.0, 96.0, 93.0]  # both ways
    # seen going down: it turned once since step 1, where 10 steps of 3 degrees fit from 93 to
    # 96 (not between steps 10 and 11, where the rate of step 1 and the one of 11 meet)
    seen(11, 96.0)
    assert (m.rate, m.rate_at) == (-3.0, 11) and m.turn_high == 109.5 and m.turn_low is None
    _, heads = ft._camera_track(m, 11, 2, watched=False)
    assert heads.tolist() == [93.0, 90.0]
    seen(12, 93.0)
    seen(13, 94.0)  # turned back within the last step: down 1 to 92, up 2
    assert m.turn_low == 92.0 and m.turn_high == 109.5
