"""The QCON networks: forward pass, one update against a hand-computed gradient, model files."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import grid_world

from stealthsim.agent import QconModel, TrainConfig
from stealthsim.agent.qcon import apply_update, forward_one, td_delta
from stealthsim.agent.reference import SplitMix64, kernel_epoch, reference_epoch
from stealthsim.agent.train import _next_uniform, boltzmann
from stealthsim.errors import StealthsimError


def _sig(z):
    return 1.0 / (1.0 + np.exp(-z))


def small_model(hidden=3, seed=1, scale=0.8):
    cfg = TrainConfig(hidden=hidden, init_scale=scale, lr=0.7, alpha=0.5, gamma=0.6)
    model = QconModel.initial(cfg, np.random.default_rng(seed))
    rng = np.random.default_rng(seed + 1)
    model.b_hidden = rng.uniform(-0.5, 0.5, model.b_hidden.shape).astype(np.float32)
    model.b_out = rng.uniform(-0.5, 0.5, 4).astype(np.float32)
    return model


def numpy_q(model, x, a):
    """Float64 forward pass of network ``a`` on the dense input ``x``."""
    w_in = model.w_in.astype(np.float64)
    h = _sig(x @ w_in[:, a, :] + model.b_hidden[a])
    return h, _sig(h @ model.w_out[a].astype(np.float64) + model.b_out[a])


def test_forward_matches_numpy():
    model = small_model(hidden=20)
    idx = np.array([0, 7, 30, 51, 77, 79, 83, 85], dtype=np.int32)
    x = np.zeros(88)
    x[idx] = 1
    q = model.q_values(idx)
    for a in range(4):
        assert q[a] == pytest.approx(numpy_q(model, x, a)[1], abs=1e-6)
    w_in, b_hid, w_out, b_out, _ = model.packed()
    hid = np.zeros(w_out.shape[0] // 4, np.float32)
    assert forward_one(w_in, b_hid, w_out, b_out, 2, idx, len(idx), hid) == pytest.approx(q[2])
    assert np.allclose(hid[:20], numpy_q(model, x, 2)[0], atol=1e-6)
    assert np.all(hid[20:] == 0.5)  # the padding units: sigmoid(0), inert


@pytest.mark.parametrize("target", [0.9, 1.4, -1.0])
def test_one_update_against_a_hand_computed_gradient(target):
    model = small_model()
    cfg = model.config
    a = 1
    idx = np.array([1, 5, 87], dtype=np.int32)
    x = np.zeros(88)
    x[idx] = 1
    h, q = numpy_q(model, x, a)
    # eq. (1) gives the new value, clipped into [0, 1]; one SGD step on (y - q)^2 / 2
    y = np.clip(q + cfg.alpha * (target - q), 0, 1)
    d_out = (y - q) * q * (1 - q)
    d_hid = d_out * model.w_out[a] * h * (1 - h)
    expect_w_out = model.w_out[a] + cfg.lr * d_out * h
    expect_b_out = model.b_out[a] + cfg.lr * d_out
    expect_b_hid = model.b_hidden[a] + cfg.lr * d_hid
    expect_w_in = model.w_in[:, a, :] + cfg.lr * np.outer(x, d_hid)

    # the same gradient by finite differences of the loss with y held fixed
    def loss(m):
        return 0.5 * (y - numpy_q(m, x, a)[1]) ** 2

    eps = 1e-3
    bumped = small_model()
    bumped.w_in = bumped.w_in.astype(np.float64)
    bumped.w_in[5, a, 2] += eps
    down = small_model()
    down.w_in = down.w_in.astype(np.float64)
    down.w_in[5, a, 2] -= eps
    numeric = (loss(bumped) - loss(down)) / (2 * eps)
    assert -numeric * cfg.lr == pytest.approx(
        expect_w_in[5, 2] - model.w_in[5, a, 2], rel=1e-3, abs=1e-9
    )

    before = small_model()
    w_in, b_hid, w_out, b_out, mask = model.packed()
    hid = np.zeros(w_out.shape[0] // 4, np.float32)
    q_k = forward_one(w_in, b_hid, w_out, b_out, a, idx, len(idx), hid)
    delta = td_delta(q_k, target, cfg.alpha, cfg.lr, 0.0, 1.0)
    assert delta == pytest.approx(cfg.lr * d_out, rel=1e-4, abs=1e-8)
    apply_update(w_in, b_hid, w_out, b_out, w_out.copy(), mask, a, idx, len(idx), hid, delta)
    model.unpack(w_in, b_hid, w_out, b_out)
    assert np.allclose(model.w_out[a], expect_w_out, atol=1e-6)
    assert model.b_out[a] == pytest.approx(expect_b_out, abs=1e-6)
    assert np.allclose(model.b_hidden[a], expect_b_hid, atol=1e-6)
    assert np.allclose(model.w_in[:, a, :], expect_w_in, atol=1e-6)
    # only network a and only the active input rows change; padding stays inert
    others = [b for b in range(4) if b != a]
    assert np.array_equal(model.w_in[:, others], before.w_in[:, others])
    assert np.array_equal(model.w_out[others], before.w_out[others])
    inactive = np.setdiff1d(np.arange(88), idx)
    assert np.array_equal(model.w_in[inactive], before.w_in[inactive])
    assert np.all(w_out.reshape(4, -1)[:, 3:] == 0)


def test_targets_outside_the_sigmoid_range_are_clipped():
    q = np.float32(0.3)
    assert td_delta(q, -1.0, 0.5, 1.0, 0.0, 1.0) == pytest.approx((0.0 - 0.3) * 0.3 * 0.7)
    assert td_delta(q, 5.0, 0.5, 1.0, 0.0, 1.0) == pytest.approx((1.0 - 0.3) * 0.3 * 0.7)
    assert td_delta(q, 0.5, 0.5, 2.0, 0.0, 1.0) == pytest.approx(2.0 * (0.4 - 0.3) * 0.3 * 0.7)


def test_boltzmann_selection_follows_eq_2():
    q = np.array([0.2, 0.9, 0.5, 0.4], dtype=np.float32)
    for temp in (1.0, 0.1):
        p = np.exp(q / temp) / np.exp(q / temp).sum()
        us = (np.arange(20000) + 0.5) / 20000
        counts = np.bincount([boltzmann(q, temp, u) for u in us], minlength=4) / len(us)
        assert np.allclose(counts, p, atol=1e-3)
    assert {boltzmann(q, 0.0, u) for u in (0.0, 0.5, 0.999)} == {1}  # eq. 3, greedy
    # the kernel's random stream and its Python twin agree
    state = np.array([12345], dtype=np.uint64)
    twin = SplitMix64(12345)
    assert [_next_uniform(state, 0) for _ in range(5)] == [twin.uniform() for _ in range(5)]


def test_kernel_and_numpy_reference_do_the_same_maths():
    fov = np.zeros((30, 4, 6), dtype=bool)
    fov[::3, 2, 3] = True  # a blinking watched cell
    world = grid_world(["......", "..#...", "S..#.G", "......"], fov=fov, horizon=30)
    cfg = TrainConfig(hidden=8, init_scale=0.5, max_failures=5)
    m_kernel = QconModel.initial(cfg, np.random.default_rng(3))
    m_ref = QconModel.initial(cfg, np.random.default_rng(3))
    for epoch, (phase, seed) in enumerate([(0, 11), (7, 12), (13, 99)]):
        trace = np.zeros((1, 60, 6), np.int64)
        stats = kernel_epoch(
            world, m_kernel, np.array([phase]), np.array([seed]), 0.5, 60, trace=trace
        )
        out = reference_epoch(world, m_ref, phase, seed, 0.5, 60)
        n = int(stats[0, 0])
        assert n == out["steps"], epoch
        assert list(trace[0, :n, 0]) == out["actions"]
        assert stats[0, 2] == out["collisions"] and stats[0, 4] == out["restarts"]
        assert stats[0, 1] == pytest.approx(out["reward"])
    for name in ("w_in", "b_hidden", "w_out", "b_out"):
        assert np.allclose(getattr(m_kernel, name), getattr(m_ref, name), atol=2e-5), name


def test_model_file_round_trip_and_reproducible_bytes(tmp_path):
    model = small_model(hidden=7)
    model.info = {"levels": ["a"], "epochs_done": 3}
    model.save(tmp_path / "m.npz")
    model.save(tmp_path / "m2.npz")
    assert (tmp_path / "m.npz").read_bytes() == (tmp_path / "m2.npz").read_bytes()
    back = QconModel.load(tmp_path / "m.npz")
    assert back.config == model.config
    assert back.info == model.info
    for name in ("w_in", "b_hidden", "w_out", "b_out"):
        assert np.array_equal(getattr(back, name), getattr(model, name))


def test_bad_model_files_raise_one_line_errors(tmp_path):
    text = tmp_path / "level.yaml"
    text.write_text("version: 1\n")
    with pytest.raises(StealthsimError, match=r"not a stealthsim QCON model \(not an \.npz") as exc:
        QconModel.load(text)
    assert "pickle" not in str(exc.value)  # numpy's advice to unpickle an untrusted file
    with pytest.raises(StealthsimError, match="no such file"):
        QconModel.load(tmp_path / "missing.npz")
    other = tmp_path / "other.npz"
    np.savez(other, a=np.zeros(3))
    with pytest.raises(StealthsimError, match="no metadata"):
        QconModel.load(other)
    good = tmp_path / "good.npz"
    small_model().save(good)
    cut = tmp_path / "cut.npz"
    cut.write_bytes(good.read_bytes()[:-40])
    with pytest.raises(StealthsimError):
        QconModel.load(cut)
    arrays = dict(np.load(good))
    arrays["w_out"] = np.zeros((4, 2), np.float32)
    wrong = tmp_path / "wrong.npz"
    np.savez(wrong, **arrays)
    with pytest.raises(StealthsimError, match="w_out has shape"):
        QconModel.load(wrong)
    np.save(tmp_path / "single.npy", np.zeros(2))
    with pytest.raises(StealthsimError, match="single array"):
        QconModel.load(tmp_path / "single.npy")
