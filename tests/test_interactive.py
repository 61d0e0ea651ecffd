"""The interactive page: its embedded data decodes to the World, and a real browser draws it."""

from __future__ import annotations

import base64
import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import LEVELS, REPO
from test_report import _browser, _run_browser

import stealthsim
from stealthsim.interactive import pack_bits, page_data, unpack_bits, viewer_html
from stealthsim.metrics import sample_points
from stealthsim.report import write_report
from stealthsim.trajectory import Trajectory

# horizon 40 with a 30-step enemy period: step 47 is row 40 - 30 + 7 = 17, not 47 % 40
LEVEL = """
version: 1
name: lobby
size: [12, 8]
horizon: 40
start: {at: [0.5, 0.5], heading: north}
goal: {at: [10.5, 6.5], radius: 1}
walls: [{rect: [4, 0, 1, 5]}]
cameras: [{at: [7.5, 0.5], range: 4, fov: 60, sweep: {from: 30, to: 150, period: 10}}]
guards: [{path: [[6.5, 6.5], [9.5, 6.5]], speed: 1, mode: pingpong, range: 2, fov: 90}]
"""
STEP = 47


def walk(method: str, until: int = 50) -> Trajectory:
    """Up the left edge, along the top, then waiting (a grid run, one point per step)."""
    cells = [(0, y) for y in range(8)] + [(x, 7) for x in range(1, 4)]
    cells += [cells[-1]] * (until + 1 - len(cells))
    pts = np.array([[t, x + 0.5, y + 0.5] for t, (x, y) in enumerate(cells)], dtype=float)
    actions = [0 if a == b else 1 for a, b in zip(cells[:-1], cells[1:], strict=True)]
    return Trajectory("lobby", method, False, pts, actions, "timeout")


# a continuous run with sparse points, caught before STEP, and one entering late
RRT = [
    Trajectory("lobby", "rrt", False, np.array([[0, 0.5, 0.5], [5, 3.5, 5.5], [9, 6.1, 7.2]]),
               None, "caught"),
    Trajectory("lobby", "rrt", True, np.array([[20, 0.5, 0.5], [35, 3.96, 6.5], [60, 10.4, 6.7]]),
               None, "goal"),
]  # fmt: skip


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    path = tmp_path_factory.mktemp("level") / "lobby.yaml"
    path.write_text(LEVEL.lstrip())
    w = stealthsim.load_level(path)
    assert w.horizon == 40 and w.period == 30
    return w


@pytest.fixture(scope="module")
def runs():
    return {"qcon": [walk("qcon")], "rrt": RRT}


@pytest.fixture(scope="module")
def page(world, runs, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("report")
    return write_report(world, out, [tr for trs in runs.values() for tr in trs], animation=False,
                        dpi=40)  # fmt: skip


def embedded(page: Path) -> dict:
    text = page.read_text(encoding="utf-8")
    found = re.search(r'<script type="application/json" id="ss-data">(.*?)</script>', text, re.S)
    assert found, "no embedded data"
    return json.loads(found.group(1))


def test_bits_round_trip():
    rng = np.random.default_rng(0)
    for shape in ((1, 1, 1), (3, 5, 7), (13, 8, 12)):
        mask = rng.random(shape) < 0.3
        assert np.array_equal(unpack_bits(pack_bits(mask), shape), mask)


def test_page_data_decodes_to_the_world(world, runs, page):
    data = embedded(page)
    assert data == json.loads(json.dumps(page_data(world, runs)))
    T, H, W = world.fov.shape
    assert (data["horizon"], data["height"], data["width"], data["period"]) == (T, H, W, 30)
    assert np.array_equal(unpack_bits(data["fov"], (T, H, W)), world.fov)
    assert np.array_equal(unpack_bits(data["walls"], (H, W)), world.walls)
    assert np.array_equal(unpack_bits(data["goal"], (H, W)), world.goal)
    poses = np.frombuffer(base64.b64decode(data["enemies"]["poses"]), "<i2")
    poses = poses.reshape(T, world.n_enemies, 3).astype(float)
    scale = data["scale"]
    assert np.allclose(poses[..., 0] / scale["pose"], world.enemies[..., 0], atol=0.006)
    assert np.allclose(poses[..., 1] / scale["pose"], world.enemies[..., 1], atol=0.006)
    heading = np.mod(world.enemies[..., 2], 360.0)
    diff = np.abs((poses[..., 2] / scale["heading"] - heading + 180.0) % 360.0 - 180.0)
    assert diff.max() <= 0.06
    # every run: one position per whole step, in the cell the metrics sample
    by_name = {m["name"]: m for m in data["methods"]}
    assert list(by_name) == ["qcon", "rrt"]
    for name, trs in runs.items():
        for tr, enc in zip(trs, by_name[name]["runs"], strict=True):
            t, _, cell = sample_points(tr.points, world)
            xy = np.array(enc["xy"]).reshape(-1, 2)
            assert enc["t0"] == t[0] and len(xy) == len(t)
            assert np.array_equal(xy // scale["run"], cell)
    assert data["steps"] == 61  # the late RRT run ends at step 60, past the horizon


def test_viewer_loads_nothing_and_is_small(world, runs, page):
    text = page.read_text(encoding="utf-8")
    assert "<canvas" in text and "id=ss-slider" in text
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", text)
    assert "http://" not in text and "https://" not in text
    assert "fetch(" not in text and "XMLHttpRequest" not in text
    assert len(viewer_html(world, runs)) < 40_000
    assert (page.parent / "static.html").exists()


# read back what the page drew at #t=STEP: positions from data-*, then with the runs toggled off,
# the share of "seen-coloured" pixels (low blue: seen #ffae00 over floor #f6f5f0) inside each cell,
# and the hover text of one cell
_PROBE = """<script>window.addEventListener('load', function () {
  var b = document.body, c = document.getElementById('ss-canvas');
  b.setAttribute('data-drawn', b.getAttribute('data-positions'));
  b.setAttribute('data-drawn-t', b.getAttribute('data-t') + ',' + b.getAttribute('data-row'));
  document.querySelectorAll('input[data-method]').forEach(function (i) { i.click(); });
  var cs = Number(c.getAttribute('data-cell')), dpr = Number(c.getAttribute('data-dpr'));
  var W = Math.round(c.width / (cs * dpr)), H = Math.round(c.height / (cs * dpr));
  var img = c.getContext('2d').getImageData(0, 0, c.width, c.height).data, share = [];
  for (var y = 0; y < H; y++) for (var x = 0; x < W; x++) {
    var low = 0, n = 0, pad = Math.ceil(3 * dpr), s = Math.round(cs * dpr);
    for (var j = pad; j < s - pad; j++) for (var i = pad; i < s - pad; i++) {
      var X = x * s + i, Y = (H - 1 - y) * s + j, k = (Y * c.width + X) * 4;
      n++; if (img[k + 2] < 175) low++;
    }
    share.push(low / n);
  }
  b.setAttribute('data-seen-share', JSON.stringify(share));
  var r = c.getBoundingClientRect(), hx = 2, hy = 6;
  c.dispatchEvent(new MouseEvent('mousemove', {clientX: r.left + (hx + 0.5) * r.width / W,
    clientY: r.top + (H - hy - 0.5) * r.height / H}));
  b.setAttribute('data-hover', document.getElementById('ss-tip').textContent);
  b.setAttribute('data-probed', 'yes');
});</script>"""


def _attr(dom: str, name: str) -> str:
    found = re.search(rf'{name}="([^"]*)"', dom)
    assert found, f"no {name} on the page"
    return found.group(1).replace("&quot;", '"').replace("&amp;", "&")


@pytest.mark.skipif(_browser() is None, reason="Chromium is not installed")
def test_a_browser_draws_step_t_as_the_world_says(world, runs, page, tmp_path):
    T = world.horizon
    row = world.time_index(STEP)
    assert row == 17 and (world.fov[row] != world.fov[STEP % T]).any()  # the rule matters here
    probe = page.parent / "probe.html"
    probe.write_text(
        page.read_text(encoding="utf-8").replace("</body>", _PROBE + "</body>"), encoding="utf-8"
    )
    dom = _run_browser(
        _browser(),
        tmp_path / "profile",
        "--virtual-time-budget=10000",
        "--window-size=1200,1000",
        "--dump-dom",
        f"{probe.as_uri()}#t={STEP}",
    )
    # fmt: skip
    assert dom.returncode == 0, dom.stderr[-2000:]
    out = dom.stdout
    assert 'data-viewer="ready"' in out and 'data-probed="yes"' in out, out[-3000:]
    assert _attr(out, "data-drawn-t") == f"{STEP},{row}"

    # every run that has started is drawn where the trajectory is at STEP (or where it ended)
    drawn = json.loads(_attr(out, "data-drawn"))
    expected = []
    for name, trs in runs.items():
        for i, tr in enumerate(trs):
            t, _, cell = sample_points(tr.points, world)
            k = min(STEP, int(t[-1])) - int(t[0])
            expected.append((name, i, [int(v) for v in cell[k]], STEP >= t[-1]))
    assert sorted((d["method"], d["run"], d["cell"], d["ended"]) for d in drawn) == sorted(expected)
    qcon = next(d for d in drawn if d["method"] == "qcon")
    at = runs["qcon"][0].points[runs["qcon"][0].points[:, 0] == STEP][0]
    assert qcon["cell"] == [int(at[1]), int(at[2])]  # the grid run's own point at STEP

    # seen cells look seen and unseen free cells do not, at row time_index(STEP)
    share = np.array(json.loads(_attr(out, "data-seen-share"))).reshape(world.height, world.width)
    free = ~world.walls & ~world.goal
    free[world.start[1], world.start[0]] = False
    for x, y, _ in world.enemies[row]:  # the enemy markers
        yy, xx = np.mgrid[0 : world.height, 0 : world.width]
        free &= np.hypot(xx + 0.5 - x, yy + 0.5 - y) > 1.0
    seen = world.fov[row] & free
    unseen = ~world.fov[row] & free
    assert seen.sum() >= 3 and unseen.sum() >= 10
    assert share[seen].min() > 0.8, share[seen]
    assert share[unseen].max() < 0.3, share[unseen]

    # the hover tells how often the cell is seen over the compiled horizon
    k = 100 * world.seen_count[6, 2] / T
    shown = f"{k:.1f}" if 0 < k < 1 else f"{round(k)}"
    assert _attr(out, "data-hover").startswith(f"cell (2, 6): seen {shown} % of the time")
    assert f"({world.seen_count[6, 2]} of {T} steps)" in _attr(out, "data-hover")


def test_shipped_levels_fit_in_two_megabytes(tmp_path):
    # the viewer of the biggest shipped level with a long run per method stays small
    root = LEVELS
    sizes = {}
    for path in sorted([*root.glob("paper/*.yaml"), *root.glob("train/*.yaml")]):
        w = stealthsim.load_level(path)
        sx, sy = (float(v) + 0.5 for v in w.start[:2])
        long_run = np.array([[t, sx, sy] for t in range(w.horizon)], dtype=float)
        runs = {m: [Trajectory(w.name, m, False, long_run, None, "timeout")] * 10
                for m in ("optimal", "qcon", "rrt")}  # fmt: skip
        sizes[path.stem] = len(viewer_html(w, runs).encode())
    assert sizes and max(sizes.values()) < 2_000_000, sizes
    print(json.dumps(sizes), file=sys.stderr)


def test_interactive_module_is_packaged():
    # interactive.js is package data: a wheel without it would give a page without its viewer
    text = (REPO / "pyproject.toml").read_text()
    assert re.search(r'stealthsim = \[[^\]]*"interactive\.js"', text)
