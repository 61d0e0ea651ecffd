"""The HTML report: two self-contained pages; a real browser renders the static one's images."""

from __future__ import annotations

import base64
import io
import json
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import stealthsim
from stealthsim.report import write_report
from stealthsim.trajectory import Trajectory

LEVEL = """
version: 1
name: hall
size: [12, 8]
horizon: 30
start: {at: [0.5, 0.5], heading: north}
goal: {at: [10.5, 6.5], radius: 1}
walls: [{rect: [4, 0, 1, 5]}]
cameras: [{at: [7.5, 0.5], range: 3, fov: 60, sweep: {from: 45, to: 135, period: 10}}]
guards: [{path: [[6.5, 6.5], [9.5, 6.5]], speed: 1, mode: pingpong, range: 2, fov: 90}]
"""

BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def walk(method: str = "qcon", reason: str = "goal") -> Trajectory:
    cells = [(0, y) for y in range(7)] + [(x, 6) for x in range(1, 4)] + [(3, 6)] * 3
    pts = np.array([[t, x + 0.5, y + 0.5] for t, (x, y) in enumerate(cells)], dtype=float)
    actions = [0 if a == b else 1 for a, b in zip(cells[:-1], cells[1:], strict=True)]
    return Trajectory("hall", method, reason == "goal", pts, actions, reason)


RRT = Trajectory("hall", "rrt", False, np.array([[0, 0.5, 0.5], [5, 3.5, 5.5], [9, 6.1, 7.2]]),
                 None, "caught")  # fmt: skip


class _Resources(HTMLParser):
    """Every resource reference on a page: (tag, attribute, value)."""

    def __init__(self) -> None:
        super().__init__()
        self.refs: list[tuple[str, str, str]] = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("src", "href", "srcset", "poster", "data") and value is not None:
                self.refs.append((tag, name, value))


@pytest.fixture(scope="module")
def page(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("report")
    level = tmp / "hall.yaml"
    level.write_text(LEVEL.lstrip())
    world = stealthsim.load_level(level)
    return write_report(world, tmp / "out", [walk(), walk("optimal"), RRT], notes=["a test"],
                        dpi=50)  # fmt: skip


@pytest.fixture(scope="module")
def static(page) -> Path:
    return page.parent / "static.html"


def _refs(path: Path) -> list[tuple[str, str, str]]:
    """A page's references; each is embedded, an anchor, or a link to the other page."""
    parser = _Resources()
    parser.feed(path.read_text(encoding="utf-8"))
    for tag, name, value in parser.refs:
        sibling = tag == "a" and value in ("index.html", "static.html")
        assert value.startswith(("data:", "#")) or sibling, f"<{tag} {name}> loads {value[:60]}"
    return parser.refs


def test_page_is_self_contained(page, static):
    # index.html draws on a canvas from embedded data; it loads no image
    assert [v for tag, _, v in _refs(page) if tag in ("img", "script")] == []
    assert "<canvas" in page.read_text(encoding="utf-8")
    images = [v for tag, name, v in _refs(static) if tag == "img"]
    # the level, one picture per method (qcon, optimal, rrt), the heatmap, the animation
    assert len(images) == 6
    for uri in images:
        head, data = uri.split(",", 1)
        mime = head[len("data:") : -len(";base64")]
        with Image.open(io.BytesIO(base64.b64decode(data))) as im:
            assert im.format.lower() == mime.split("/")[1]
            im.load()  # the whole image decodes


def test_page_holds_the_metrics_table(page, static):
    for path in (page, static):
        text = path.read_text(encoding="utf-8")
        assert "<table>" in text and "mean of 1" in text
        for key in ("danger", "line_of_sight", "near_miss", "min_enemy_distance", "hides"):
            assert f">{key}</th>" in text
    stats = json.loads((page.parent / "stats.json").read_text())
    assert [r["method"] for r in stats["rows"]] == ["qcon", "optimal", "rrt"]
    assert set(stats["means"]) == {"qcon", "optimal", "rrt"}
    assert (page.parent / "animation.gif").stat().st_size > 0
    assert (page.parent / "heatmap.png").stat().st_size > 0


def test_same_inputs_same_page(page, static, tmp_path):
    world = stealthsim.load_level(page.parent.parent / "hall.yaml")
    again = write_report(world, tmp_path, [walk(), walk("optimal"), RRT], notes=["a test"], dpi=50)
    assert again.read_bytes() == page.read_bytes()
    assert (tmp_path / "static.html").read_bytes() == static.read_bytes()


def _browser() -> str | None:
    for name in BROWSERS:
        found = shutil.which(name)
        if found:
            return found
    return None


def _run_browser(browser: str, profile: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={profile}", *args],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip


_CHECK = """<script>window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var broken = imgs.filter(function (i) { return !i.complete || i.naturalWidth === 0; });
  document.body.setAttribute('data-images', String(imgs.length));
  document.body.setAttribute('data-broken', String(broken.length));
  document.body.setAttribute('data-checked', 'yes');
});</script>"""


@pytest.mark.skipif(_browser() is None, reason="Chromium is not installed")
def test_a_browser_renders_every_image(static, tmp_path):
    browser = _browser()
    page = static
    # a copy with a check that runs after every image has loaded (the page itself has no script)
    check = page.parent / "check.html"
    check.write_text(
        page.read_text(encoding="utf-8").replace("</body>", _CHECK + "</body>"), encoding="utf-8"
    )
    try:
        dom = _run_browser(
            browser,
            tmp_path / "profile-dom",
            "--virtual-time-budget=10000",
            "--dump-dom",
            check.as_uri(),
        )
    finally:
        check.unlink()
    assert dom.returncode == 0, dom.stderr[-2000:]
    assert 'data-checked="yes"' in dom.stdout
    assert 'data-images="6"' in dom.stdout
    assert 'data-broken="0"' in dom.stdout

    shot = tmp_path / "page.png"
    run = _run_browser(
        browser,
        tmp_path / "profile-shot",
        "--window-size=1200,2000",
        f"--screenshot={shot}",
        page.as_uri(),
    )
    assert run.returncode == 0, run.stderr[-2000:]
    with Image.open(shot) as im:
        assert im.size == (1200, 2000)
        colours = im.convert("RGB").getcolors(maxcolors=1 << 20)
        assert colours is None or len(colours) > 50  # pictures, not a blank page


def test_agent_success_over_seeds_with_interval(tmp_path):
    from stealthsim.intervals import success_summary
    from stealthsim.planners.search import entry_safety

    level = tmp_path / "hall.yaml"
    level.write_text(LEVEL.lstrip())
    world = stealthsim.load_level(level)
    runs = []
    for seed, outcomes in ((0, ("goal", "caught")), (1, ("goal", "goal"))):
        for phase, reason in zip((0, 5), outcomes, strict=True):
            tr = walk(reason=reason)
            tr.extra.update(seed=seed, phase=phase)
            runs.append(tr)
    page = write_report(world, tmp_path / "out", [*runs, RRT], animation=False, dpi=40)
    stats = json.loads((page.parent / "stats.json").read_text())
    success = stats["means"]["qcon"]["success"]
    expected = success_summary([[True, False], [True, True]], entry_safety(world, [0, 5]))
    assert success == expected and success["seeds"] == 2 and not success["single_seed"]
    assert "success" not in stats["means"]["rrt"]  # the interval is the agent's
    text = page.read_text(encoding="utf-8")
    lo, hi = success["interval"]
    assert f"75% [{lo * 100:.0f}–{hi * 100:.0f}%] 2 seeds" in text
    assert "over 2 seeds x 2 phases" in text and "bootstrap over seeds" in text

    # one model's runs (no seed recorded): Wilson, labelled single seed
    page = write_report(world, tmp_path / "one", [walk()], animation=False, dpi=40)
    text = page.read_text(encoding="utf-8")
    assert "100% [21–100%] single seed" in text and "(single seed)" in text
