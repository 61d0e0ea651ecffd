"""The Gymnasium environments: API conformance, and the same dynamics as the trainer."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import FIG9
from conftest import LEVELS as LEVEL_DIR

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from stealthsim import load_level  # noqa: E402
from stealthsim.agent.dynamics import step_world  # noqa: E402
from stealthsim.agent.sensors import sense  # noqa: E402
from stealthsim.envs import ENV_ID, StealthEnv, StealthVectorEnv  # noqa: E402
from stealthsim.errors import StealthsimError  # noqa: E402

LEVELS = sorted(LEVEL_DIR.rglob("*.yaml"))

CORRIDOR = """
version: 1
name: corridor
size: [8, 3]
horizon: 40
start: {at: [0.5, 1.5], heading: east}
goal: {at: [7.5, 1.5], radius: 0}
walls:
  - rect: [3, 2, 1, 1]
cameras:
  - at: [5.5, 0.5]
    range: 1.2
    fov: 90
    sweep: {from: 90, to: 180, period: 8}
"""


@pytest.mark.parametrize("path", LEVELS, ids=[p.stem for p in LEVELS])
def test_check_env_on_every_shipped_level(path):
    env = StealthEnv(path)
    check_env(env, skip_render_check=True)
    assert env.observation_space.n == 88 and env.action_space.n == 4


def test_make_with_the_module_prefix():
    env = gymnasium.make(f"stealthsim.envs:{ENV_ID}", level=str(FIG9))
    obs, info = env.reset(seed=1)
    assert obs.shape == (88,) and obs.dtype == np.int8
    assert (info["x"], info["y"]) == (1, 5)
    vec = gymnasium.make_vec(
        ENV_ID, num_envs=3, vectorization_mode="vector_entry_point", level=str(FIG9)
    )
    assert isinstance(vec.unwrapped, StealthVectorEnv) and vec.num_envs == 3


def _reference_run(world, actions, max_failures=50):
    """The trainer's protocol written out plainly: step_world, failure spot, 50-failures rule."""
    t, x, y, h = 0, *(int(v) for v in world.start)
    fails = 0
    states, rewards, outcomes = [], [], []
    for a in actions:
        res = step_world(world, t, x, y, h, a)
        t = res.t
        if res.outcome_name in ("collision", "caught"):
            fails += 1
            if fails >= max_failures:
                x, y, h = (int(v) for v in world.start)
                fails = 0
        else:
            x, y, h = res.x, res.y, res.heading
            if res.outcome_name == "ok":
                fails = 0
        states.append((t, x, y, h))
        rewards.append(res.reward)
        outcomes.append(res.outcome_name)
    return states, rewards, outcomes


def test_env_follows_the_trainer_dynamics_on_a_fixed_action_sequence(write_level):
    world = load_level(write_level(CORRIDOR))
    rng = np.random.default_rng(3)
    actions = rng.integers(0, 4, 30).tolist()
    states, rewards, outcomes = _reference_run(world, actions, max_failures=3)
    env = StealthEnv(world, max_failures=3)
    env.reset(seed=0)
    for a, state, r, oc in zip(actions, states, rewards, outcomes, strict=True):
        obs, reward, terminated, truncated, info = env.step(a)
        assert (info["t"], info["x"], info["y"], info["heading"]) == state
        assert reward == pytest.approx(r) and info["outcome"] == oc
        assert np.array_equal(obs, sense(world, *state).astype(np.int8))
        if terminated:
            break
    assert "collision" in outcomes  # the sequence exercises the failure rule


def test_goal_terminates_and_horizon_truncates(write_level):
    world = load_level(write_level(CORRIDOR))
    env = StealthEnv(world, max_steps=5)
    env.reset()
    done = [env.step(0)[3] for _ in range(5)]
    assert done == [False] * 4 + [True]
    env = StealthEnv(world)
    env.reset(options={"phase": 0})
    # a path that reaches the goal: along y = 1, waiting where the camera looks
    res = None
    t, x, y, h = 0, 0, 1, 0
    for _ in range(40):
        nxt = step_world(world, t, x, y, h, 1)
        a = 1 if nxt.outcome_name in ("ok", "goal") else 0
        res = env.step(a)
        t, x, y, h = res[4]["t"], res[4]["x"], res[4]["y"], res[4]["heading"]
        if res[2]:
            break
    assert res is not None and res[2] and res[1] == 1.0 and res[4]["outcome"] == "goal"


def test_terminate_on_failure(write_level):
    world = load_level(write_level(CORRIDOR))
    env = StealthEnv(world, on_failure="terminate")
    env.reset()
    env.step(3)  # face north: a wall (the map border above y = 2 is two cells away)
    env.step(1)
    obs, reward, terminated, truncated, info = env.step(1)
    assert info["outcome"] == "collision" and terminated and reward == -1.0


def test_vector_env_equals_single_envs(write_level):
    world = load_level(write_level(CORRIDOR))
    n = 4
    vec = StealthVectorEnv(world, num_envs=n, max_steps=12)
    obs, _ = vec.reset(seed=0)
    singles = [StealthEnv(world, max_steps=12) for _ in range(n)]
    phases = np.arange(n) * 8 // n  # the level's period is 8
    firsts = [e.reset(options={"phase": int(p)})[0] for e, p in zip(singles, phases, strict=True)]
    assert np.array_equal(obs, np.stack(firsts))
    rng = np.random.default_rng(0)
    pending = [False] * n
    for _ in range(30):
        actions = rng.integers(0, 4, n)
        vobs, vrew, vterm, vtrunc, _ = vec.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:
                o, r, te, tr = env.reset(options={"phase": int(phases[i])})[0], 0.0, False, False
            else:
                o, r, te, tr, _ = env.step(int(actions[i]))
            pending[i] = te or tr
            assert np.array_equal(vobs[i], o)
            assert vrew[i] == pytest.approx(r) and vterm[i] == te and vtrunc[i] == tr


def test_rgb_array_frames(write_level):
    world = load_level(write_level(CORRIDOR))
    env = StealthEnv(world, render_mode="rgb_array")
    env.reset()
    env.step(1)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    assert frame.std() > 0  # not a blank image


# T = 10 > P = 3: a guard walking 1.5 cells and back at 1 per step (period 3)
ENV_TIME_LEVEL = """
version: 1
name: env-time
size: [10, 8]
horizon: 10
start: {at: [0.5, 6.5], heading: east}
goal: {at: [9.5, 7.5], radius: 1.0}
guards:
  - path: [[1.5, 1.5], [3.0, 1.5]]
    speed: 1.0
    mode: pingpong
    range: 2
"""


def test_env_renders_the_frame_the_agent_sees_beyond_the_horizon(write_level, monkeypatch):
    from stealthsim.render import map as render_map

    world = load_level(write_level(ENV_TIME_LEVEL))
    assert (world.horizon, world.period) == (10, 3)
    t = 10
    row = world.time_index(t)  # the time rule: T - P + (t - T) mod P
    assert row == 10 - 3 + (10 - 10) % 3 == 7
    assert not np.array_equal(world.fov[row], world.fov[t % world.horizon])

    # the agent's enemy sensors at t = 10 read frame 7, not frame 0
    enemy_bits = slice(26, 52)
    free = [(int(x), int(y)) for y, x in np.argwhere(~world.walls)]
    at_t = {c: sense(world, t, *c, 0)[enemy_bits] for c in free}
    assert all(np.array_equal(at_t[c], sense(world, row, *c, 0)[enemy_bits]) for c in free)
    assert any(not np.array_equal(at_t[c], sense(world, 0, *c, 0)[enemy_bits]) for c in free)

    drawn: list[np.ndarray] = []
    original = render_map._mask_image

    def record(ax, w, mask, *args, **kwargs):
        drawn.append(np.array(mask, dtype=bool))
        return original(ax, w, mask, *args, **kwargs)

    monkeypatch.setattr(render_map, "_mask_image", record)
    env = StealthEnv(world, render_mode="rgb_array")
    env.reset(options={"phase": t})
    frame = env.render()
    assert frame is not None and frame.ndim == 3
    assert any(np.array_equal(m, world.fov[row]) for m in drawn)
    assert not any(np.array_equal(m, world.fov[t % world.horizon]) for m in drawn)
    env.close()


def test_bad_arguments_are_user_errors(write_level):
    world = load_level(write_level(CORRIDOR))
    with pytest.raises(StealthsimError):
        StealthEnv(world, on_failure="explode")
    with pytest.raises(StealthsimError):
        StealthEnv(world, render_mode="human")
    with pytest.raises(StealthsimError):
        StealthVectorEnv(world, num_envs=0)


@pytest.mark.slow
def test_stable_baselines3_dqn_trains_on_a_paper_level():
    sb3 = pytest.importorskip("stable_baselines3")
    env = StealthEnv(FIG9, max_steps=300)
    model = sb3.DQN(
        "MlpPolicy", env, policy_kwargs={"net_arch": [32]}, learning_starts=200, seed=0, verbose=0
    )
    model.learn(total_timesteps=3000)
    obs, _ = env.reset()
    action, _ = model.predict(obs, deterministic=True)
    assert env.action_space.contains(int(action))
