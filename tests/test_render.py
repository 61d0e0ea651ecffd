"""Pictures: stills, heatmaps and animations have the artists a designer expects and write files."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from functools import partial

import matplotlib.text
import numpy as np
import pytest
from PIL import Image

import stealthsim
from stealthsim import metrics, render
from stealthsim.errors import StealthsimError
from stealthsim.render.animate import _Blitter
from stealthsim.trajectory import Trajectory
from stealthsim.world import World

LEVEL = """
version: 1
name: yard
size: [16, 10]
horizon: 24
start: {at: [0.5, 0.5], heading: east}
goal: {at: [14.5, 8.5], radius: 1}
walls:
  - rect: [5, 0, 1, 6]
  - polygon: [[9, 6], [12, 6], [10.5, 8]]
cameras:
  - {at: [8.5, 0.5], range: 4, fov: 60, sweep: {from: 30, to: 150, period: 12}}
  - {at: [15.5, 4.5], range: 3, fov: 90, heading: 180}
guards:
  - {path: [[1.5, 8.5], [6.5, 8.5]], speed: 1, mode: pingpong, range: 3, fov: 90}
  - {path: [[12.5, 1.5], [14.5, 1.5], [14.5, 3.5]], speed: 1, mode: loop, range: 2, fov: 90}
"""


@pytest.fixture
def yard(write_level):
    return stealthsim.load_level(write_level(LEVEL))


def grid_path(
    cells: list[tuple[int, int]],
    method: str = "qcon",
    reason: str = "goal",
    actions: list[int] | None = None,
) -> Trajectory:
    pts = np.array([[t, x + 0.5, y + 0.5] for t, (x, y) in enumerate(cells)], dtype=float)
    if actions is None:
        actions = [0 if a == b else 1 for a, b in zip(cells[:-1], cells[1:], strict=True)]
    return Trajectory("yard", method, reason == "goal", pts, actions, reason)


# up the left side, wait three steps, then along the top
WALK = [(0, y) for y in range(0, 7)] + [(0, 6)] * 3 + [(x, 6) for x in range(1, 5)]
RRT = Trajectory("yard", "rrt", False,
                 np.array([[0, 0.5, 0.5], [4, 3.2, 2.1], [9, 4.4, 6.6], [12, 7.9, 7.2]]), None,
                 "caught")  # fmt: skip


def by_gid(fig, prefix: str) -> list:
    return [a for a in fig.findobj() if (a.get_gid() or "").startswith(prefix)]


def test_level_picture_has_the_layers(yard):
    fig = render.render_level(yard)
    assert by_gid(fig, "colorbar-seen")  # how often each cell is seen
    assert by_gid(fig, "scale-bar")
    assert fig.legends and {t.get_text() for t in fig.legends[0].get_texts()} >= {
        "wall",
        "goal area",
        "start",
        "camera (cone / sweep)",
        "guard (route, direction)",
    }
    assert not by_gid(fig, "trajectory")
    ax = fig.axes[0]
    assert ax.get_xlim() == (0.0, 16.0) and ax.get_ylim() == (0.0, 10.0)  # y up, whole map
    assert ax.get_aspect() == 1.0  # square cells


def label_boxes(fig) -> list:
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    return [
        (a.get_text(), a.get_bbox_patch().get_window_extent(renderer))
        for ax in fig.axes
        for a in ax.texts
        if a.get_gid() == "label"
    ]


def disjoint(boxes) -> bool:
    return all(
        not (a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1)
        for i, (_, a) in enumerate(boxes)
        for _, b in boxes[i + 1 :]
    )


def shifted(tr: Trajectory, dt: float) -> Trajectory:
    pts = tr.points.copy()
    pts[:, 0] += dt
    return Trajectory(tr.level, tr.method, tr.success, pts, tr.actions, tr.reason)


def test_one_methods_runs_are_coloured_by_steps_since_entry(yard):
    late = shifted(grid_path(WALK), 7)  # entered at t = 7, as QCON enters at its phase
    short = grid_path(WALK[:5], reason="caught")
    fig = render.render_level(yard, trajectories=[late, short])
    paths = by_gid(fig, "trajectory-")
    assert len(paths) == 2
    assert paths[0].get_array().tolist() == list(range(len(WALK) - 1))  # steps since entry
    (cbar,) = by_gid(fig, "colorbar-time")
    assert cbar.get_xlim() == (0.0, len(WALK) - 1.0)  # 0 .. the longest run of the method
    assert len(by_gid(fig, "still")) == 1  # the three-step wait, not every pause
    labels = [text for text, _ in label_boxes(fig)]
    assert "waits 3" in labels
    assert "caught after 4 steps" in labels
    assert any(text.startswith("reached the goal after 13 steps (entered t=7)") for text in labels)
    legend = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"qcon: 1 run reached the goal", "qcon: 1 run did not reach it"} <= legend
    assert {"ended: caught", "ended: reached the goal"} <= legend


def test_methods_compared_each_in_their_own_colour_and_line_style(yard):
    fig = render.render_level(yard, trajectories=[grid_path(WALK), RRT])
    assert not by_gid(fig, "colorbar-time")  # time is dots along each path, not one shared colour
    for i, method in enumerate(("qcon", "rrt")):
        (line,) = by_gid(fig, f"trajectory-{i}")
        color, ls = render.method_style(method)
        assert line.get_color() == color and line.get_linestyle() == ls
        (entry,) = [h for h in fig.legends[0].legend_handles if h.get_label().startswith(method)]
        assert entry.get_color() == color and entry.get_linestyle() == ls
    # dots every k steps since entry, k per method: 13 grid steps -> every 2, 12 RRT steps -> 2
    dots = by_gid(fig, "time-dots-trajectory-0")[0]
    assert len(dots.get_xdata()) == len(range(2, len(WALK), 2))


def test_a_method_panel_draws_every_run_and_says_which_is_bold(yard):
    wins = [grid_path(WALK), shifted(grid_path(WALK[:-2] + [(4, 6), (4, 6)]), 3)]
    losses = [grid_path(WALK[:5], reason="caught"), grid_path(WALK[:8], reason="timeout")]
    fig = render.render_method_runs(yard, "qcon", [*losses, *wins])
    assert len(by_gid(fig, "trajectory-")) == 4
    assert len(by_gid(fig, "end-caught")) == 1 and len(by_gid(fig, "end-timeout")) == 1
    title = fig.axes[0].get_title()
    assert "2 of 4 runs reached the goal (50 %)" in title
    assert "median-length success" in title
    assert render.pick_run([*losses, *wins]) == (2, "median-length success")
    assert render.pick_run(losses)[1].startswith("median-length failure")
    (cbar,) = by_gid(fig, "colorbar-time")
    assert cbar.get_xlim() == (0.0, float(max(tr.steps for tr in [*losses, *wins])))


VERDICT = (
    "QCON verdict: hard for players too: the exact search gets through at 10/10 phases, a "
    "careful first-time player at 0/10, the agent at 0/10 and 0/10 (seeds 0 and 1): none of the "
    "first-time player's captures was unfair, so the level, not the agent, is hard"
)


@pytest.mark.parametrize("picture", ["method", "comparison"])
def test_a_verdict_subtitle_reads_over_the_map_and_leaves_it_its_size(yard, picture):
    runs = [grid_path(WALK), grid_path(WALK[:5], reason="caught")]

    def draw(**kwargs):
        if picture == "method":  # compare-qcon.png: the legend beside the map
            return render.render_method_runs(yard, "qcon", runs, **kwargs)
        return render.render_comparison(yard, {"qcon": runs}, **kwargs)  # compare.png

    plain, fig = draw(), draw(subtitle=VERDICT)
    title = plain.axes[0].get_title()
    assert fig._suptitle.get_text() == title  # the title, now above the verdict
    said = fig.axes[0].get_title(loc="left")
    assert " ".join(said.split()) == VERDICT and "\n" in said  # all of it, wrapped
    plain.draw_without_rendering()
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0].get_window_extent(renderer)
    text = fig.axes[0]._left_title
    box = text.get_window_extent(renderer)
    assert ax.x0 - 1 <= box.x0 and box.x1 <= ax.x1 + 1  # within the map's width: no legend
    heading = fig._suptitle.get_window_extent(renderer)
    assert heading.y0 >= box.y1 - 2 and box.y0 >= ax.y1 - 2  # title, verdict, map: no overlap
    assert abs((heading.x0 + heading.x1) / 2 - (ax.x0 + ax.x1) / 2) < 2  # centred on the map
    for legend in fig.legends:  # nothing runs into the legend beside (or under) the map
        other = legend.get_window_extent(renderer)
        for b in (box, heading):
            assert not (b.x0 < other.x1 and other.x0 < b.x1 and b.y0 < other.y1 and other.y0 < b.y1)
    fig_box = fig.bbox
    assert heading.y1 <= fig_box.y1 and heading.x0 >= 0 and heading.x1 <= fig_box.x1  # no clip
    # the map keeps its size: the figure grows by the verdict's lines
    before = plain.axes[0].get_window_extent(plain.canvas.get_renderer())
    assert abs(ax.width - before.width) < 0.02 * before.width
    assert fig.get_figheight() > plain.get_figheight()


def test_compare_labels_never_collide(yard):
    # three methods ending in the same cell at different times: fig9's "goal t=86" pile-up
    ends = [grid_path(WALK, "optimal"), shifted(grid_path(WALK, "qcon"), 30),
            Trajectory("yard", "rrt", True, np.array([[0, 0.5, 0.5], [600, 4.5, 6.5]]), None,
                       "goal")]  # fmt: skip
    fig = render.render_comparison(yard, {tr.method: [tr] for tr in ends})
    boxes = label_boxes(fig)
    assert len(boxes) >= 3 and disjoint(boxes)
    axes_box = fig.axes[0].get_window_extent()
    assert all(axes_box.x0 <= b.x0 and b.x1 <= axes_box.x1 for _, b in boxes)


def test_a_long_wait_before_a_timeout_reads_sanely(yard):
    cells = [(0, 0)] * 200 + [(0, y) for y in range(1, 5)]
    run = grid_path(cells, reason="timeout")
    fig = render.render_level(yard, trajectories=[run])
    texts = [t for t, _ in label_boxes(fig)]
    assert "waits 199" in texts and "timed out after 203 steps" in texts
    assert disjoint(label_boxes(fig))
    (ring,) = by_gid(fig, "still")
    assert ring.get_markersize() <= 6.0  # a 200-step wait does not cover the corridor


def test_one_step_pauses_get_no_rings(yard):
    cells, actions = [], []
    for y in range(7):  # the optimal path's habit: a one-step STAY at every cell
        cells += [(0, y), (0, y)]
        actions += [0, 1]
    fig = render.render_level(yard, trajectories=[grid_path(cells, actions=actions[:-1])])
    assert not by_gid(fig, "still")


def test_a_step_shows_what_is_seen_then(yard):
    fig = render.render_level(yard, t=5, trajectories=[grid_path(WALK)])
    assert not by_gid(fig, "colorbar-seen")
    assert fig.axes[0].get_title() == "yard at t = 5"
    legend = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "seen at t=5" in legend
    with pytest.raises(StealthsimError):
        render.render_level(yard, t=-1)


@pytest.mark.parametrize("t", [None, 5])
def test_a_world_file_draws_exactly_like_the_compiled_level(yard, tmp_path, t):
    yard.save(tmp_path / "yard.npz")
    world = World.load(tmp_path / "yard.npz")
    assert world.level is None
    compiled = render.render_level(yard, t=t, trajectories=[grid_path(WALK)], dpi=40)
    loaded = render.render_level(world, t=t, trajectories=[grid_path(WALK)], dpi=40)
    assert render.figure_bytes(loaded) == render.figure_bytes(compiled)
    assert not by_gid(loaded, "wall-edges")  # the shapes' outlines, not the cells' edges


def test_an_old_world_file_draws_its_walls_from_the_grid(yard, tmp_path):
    yard.save(tmp_path / "yard.npz")
    with np.load(tmp_path / "yard.npz") as data:  # as written before outlines and routes were kept
        old = {k: data[k] for k in ("walls", "goal", "fov", "start", "enemies", "meta")}
    np.savez_compressed(tmp_path / "old.npz", **old)
    world = World.load(tmp_path / "old.npz")
    fig = render.render_level(world, trajectories=[grid_path(WALK)])
    (edges,) = by_gid(fig, "wall-edges")
    segments = np.array(edges.get_segments())
    # the rect [5, 0, 1, 6] is the cells x = 5, y = 0..5: two sides of 6 edges, a top and a bottom
    column = segments[(segments[:, :, 0] >= 5).all(axis=1) & (segments[:, :, 0] <= 6).all(axis=1)]
    assert len(column) == 14
    assert render.save_figure(fig, tmp_path / "old.png", dpi=40).stat().st_size > 0


@pytest.mark.parametrize(("fmt", "magic"), [("png", b"\x89PNG"), ("svg", b"<?xml"),
                                            ("pdf", b"%PDF")])  # fmt: skip
def test_save_figure_writes_each_format_atomically(yard, tmp_path, fmt, magic):
    tmp_path = tmp_path / "out"
    fig = render.render_level(yard, dpi=40)
    target = render.save_figure(fig, tmp_path / f"level.{fmt}", dpi=40)
    assert target.read_bytes().startswith(magic)
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"level.{fmt}"]  # no temp files left
    forced = render.save_figure(fig, tmp_path / "named", format=fmt, dpi=40)  # no suffix
    assert forced.read_bytes().startswith(magic)
    with pytest.raises(StealthsimError, match="picture format"):
        render.save_figure(fig, tmp_path / "level.jpg")


@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_control_characters_in_names_are_drawn_as_escapes_without_a_warning(yard, tmp_path, fmt):
    """A method's name from a runs file may hold them (a level's name is a slug)."""
    import warnings

    name = "q\x1b[31m\x07"
    fig = render.render_method_runs(yard, name, [grid_path(WALK, method=name)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # matplotlib warns for each glyph it lacks
        render.save_figure(fig, tmp_path / f"named.{fmt}")
    texts = [t.get_text() for t in fig.findobj(matplotlib.text.Text)]
    assert any("q\\x1b[31m\\x07" in t for t in texts)
    assert not any(c in t for t in texts for c in "\x1b\x07")


def test_same_picture_same_bytes(yard, tmp_path):
    a = render.save_figure(render.render_level(yard, dpi=40), tmp_path / "a.svg")
    b = render.save_figure(render.render_level(yard, dpi=40), tmp_path / "b.svg")
    assert a.read_bytes() == b.read_bytes()


def _old_layout_pass(fig):
    """The layout pass as matplotlib draws it: every artist drawn with drawing switched off."""
    fig.draw_without_rendering()
    return fig.canvas.get_renderer()


_PICTURES = {
    "level": lambda w: render.render_level(w, trajectories=[grid_path(WALK)]),
    "step": lambda w: render.render_level(w, t=5, trajectories=[grid_path(WALK), RRT]),
    "method": lambda w: render.render_method_runs(
        w,
        "qcon",
        [grid_path(WALK), grid_path(WALK[:9], reason="caught"), grid_path(WALK[:4])],
        subtitle="QCON verdict: a long sentence that has to wrap under the title " * 3,
    ),
    "comparison": lambda w: render.render_comparison(
        w, {"qcon": [grid_path(WALK)], "rrt": [RRT]}, subtitle="QCON verdict: it waits."
    ),
    "heatmap": lambda w: render.render_heatmap(w, [grid_path(WALK), RRT], overlay=[RRT]),
}


@pytest.mark.parametrize("picture", sorted(_PICTURES))
def test_a_png_is_laid_out_without_drawing_and_drawn_once(yard, monkeypatch, picture):
    """The same bytes as matplotlib's layout passes and its tight savefig, one draw instead of 5."""
    from matplotlib.figure import Figure

    import stealthsim.render.layout as layout_module
    import stealthsim.render.runs as runs_module

    make = partial(_PICTURES[picture], yard)
    with monkeypatch.context() as old:  # the picture as it was made before lay_out
        for module in (layout_module, runs_module):
            old.setattr(module, "lay_out", _old_layout_pass)
        fig = make()
        buf = __import__("io").BytesIO()
        fig.savefig(buf, format="png", dpi="figure", metadata={"Software": None},
                    bbox_inches="tight", pad_inches=0.08)  # fmt: skip
    draws = []
    draw = Figure.draw
    monkeypatch.setattr(Figure, "draw", lambda self, r: (draws.append(r), draw(self, r))[1])
    fig = make()
    assert draws == []  # laid out to place the furniture, never drawn
    png = render.figure_bytes(fig)
    assert len(draws) == 1  # the tight box comes from the layout: savefig draws the picture only
    assert png == buf.getvalue()


def test_heatmap_counts_runs_and_marks_detections(yard):
    runs = [grid_path(WALK), grid_path(WALK[:5], reason="caught"), RRT]
    counts = metrics.visit_counts(yard, runs)
    assert counts[0, 0] == 3  # every run starts there
    assert counts[6, 3] == 1 and counts[5, 0] == 1  # only the full walk goes there
    assert counts[4, 0] == 2  # the full walk and the caught one, once each despite waiting
    caught = metrics.end_counts(yard, runs, "caught")
    assert caught.sum() == 2 and caught[4, 0] == 1
    fig = render.render_heatmap(yard, runs[:2], overlay=[grid_path(WALK)])
    assert by_gid(fig, "visits") and by_gid(fig, "colorbar-visits")
    assert by_gid(fig, "ends-caught")
    assert len(by_gid(fig, "trajectory-")) == 1
    assert "2 runs, 50 % reached the goal" in fig.axes[0].get_title()


def test_heatmaps_never_pool_methods(yard):
    runs = [grid_path(WALK), grid_path(WALK[:5], reason="caught"), RRT]  # 2 qcon, 1 rrt
    fig = render.render_heatmap(yard, runs)
    assert by_gid(fig, "visits-qcon") and by_gid(fig, "visits-rrt")
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert "qcon: 2 runs, 50 % reached the goal" in titles
    assert "rrt: 1 run, 0 % reached the goal" in titles
    assert not any("3 runs" in t for t in titles)


def test_learning_curve_averages_levels_per_epoch(tmp_path):
    history = [
        {"epoch": e, "level": lv, "reached": int(e > 2 and lv == "a"), "collisions": 1.0}
        for e in range(1, 6)
        for lv in ("a", "b")
    ]
    fig = render.render_learning_curve(history)
    ax = fig.axes[0]
    per_epoch, smooth = ax.get_lines()
    assert per_epoch.get_ydata().tolist() == [0, 0, 0.5, 0.5, 0.5]  # mean over the two levels
    assert len(smooth.get_xdata()) == 1  # five epochs: one 5-epoch mean
    assert fig.axes[1].get_lines()[0].get_ydata().tolist() == [1.0] * 5
    assert render.save_figure(fig, tmp_path / "curve.png").stat().st_size > 1000
    assert render.render_learning_curve([]).axes  # no epochs yet: empty axes, no error


def test_sweep_lines_one_per_method_in_its_style():
    fig = render.render_sweep_lines(
        [0, 1, 2],
        {"optimal": [1.0, 1.0, 0.0], "rrt": [0.5, float("nan"), 0.0]},
        xlabel="guards[0].mode",
        ylabel="success rate",
        xticklabels=["loop", "pingpong", "trace"],
        ylim=(-0.05, 1.05),
    )
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    assert set(lines) == {"optimal", "rrt"}
    assert lines["rrt"].get_color() == render.method_style("rrt")[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["loop", "pingpong", "trace"]
    assert ax.get_ylim() == (-0.05, 1.05)


def test_sweep_heatmap_a_panel_per_method():
    grid = np.array([[0.0, 1.0, np.nan], [0.5, 0.5, 1.0]])  # [y values, x values]
    fig = render.render_sweep_heatmap(
        {"optimal": grid, "rrt": grid / 2}, ["1", "2", "3"], ["a", "b"],
        xlabel="x", ylabel="y", colorbar_label="success_rate", vmin=0.0, vmax=1.0,
    )  # fmt: skip
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["optimal", "rrt"]
    image = panels[0].get_images()[0]
    assert image.get_array().shape == (2, 3) and image.get_clim() == (0.0, 1.0)
    with pytest.raises(StealthsimError):
        render.render_sweep_heatmap({}, [], [], xlabel="x", ylabel="y")


def test_animation_has_one_frame_per_step(yard, tmp_path):
    tmp_path = tmp_path / "out"
    calls = []
    result = render.animate(
        yard,
        tmp_path / "film.gif",
        [grid_path(WALK), RRT],
        dpi=30,
        progress=lambda done, total: calls.append((done, total)),
    )
    steps = len(WALK)  # t = 0 .. 13
    assert result.frames == steps and calls[-1] == (steps, steps)
    with Image.open(result.path) as im:
        assert im.n_frames == steps
        assert im.size == result.size and im.size[0] % 2 == 0 and im.size[1] % 2 == 0
        assert im.info["duration"] == 100
    assert sorted(p.name for p in tmp_path.iterdir()) == ["film.gif"]


def test_animation_runs_past_the_horizon(yard, tmp_path):
    result = render.animate(yard, tmp_path / "long.gif", t0=20, t1=29, dpi=30)
    with Image.open(result.path) as im:
        assert im.n_frames == 10


def test_animation_frames_show_the_seen_cells_move(yard):
    blit = _Blitter(yard, [], 30, 5, 0, 11)
    a = np.array(blit.frame(0))
    b = np.array(blit.frame(3))
    assert a.shape == b.shape and not np.array_equal(a, b)
    assert np.array_equal(a, np.array(blit.frame(0)))  # the background is restored each time


@pytest.mark.skipif(not render.ffmpeg_available(), reason="ffmpeg is not installed")
def test_mp4_animation(yard, tmp_path):
    result = render.animate(yard, tmp_path / "film.mp4", [grid_path(WALK)], dpi=30)
    assert result.writer == "ffmpeg" and result.path.stat().st_size > 0
    probe = shutil.which("ffprobe")
    if probe:
        out = subprocess.run(
            [probe, "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=nb_read_frames", "-of", "csv=p=0", str(result.path)],
            capture_output=True, text=True, check=True,
        )  # fmt: skip
        assert int(out.stdout.strip()) == len(WALK)


def test_animation_rejects_bad_requests(yard, tmp_path):
    with pytest.raises(StealthsimError, match=".gif or .mp4"):
        render.animate(yard, tmp_path / "film.avi")
    with pytest.raises(StealthsimError, match="range"):
        render.animate(yard, tmp_path / "film.gif", t0=5, t1=2)


def test_render_draws_from_the_world_alone():
    import ast
    from pathlib import Path

    files = sorted(Path(render.__file__).parent.glob("*.py"))
    assert {p.stem for p in files} >= {"map", "paths", "charts", "animate", "files", "style"}
    for path in files:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        modules = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        modules |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        assert not {m for m in modules if m.split(".")[0] == "shapely"}, path
        assert "stealthsim.world.geometry" not in modules, path  # the shapely geometry
        assert "stealthsim.level" not in {m.rsplit(".", 1)[0] for m in modules}, path
        reads_level = [
            n.lineno
            for n in ast.walk(tree)
            if isinstance(n, ast.Attribute) and n.attr == "level"
            and isinstance(n.value, ast.Name) and n.value.id in ("world", "w")
        ]  # fmt: skip
        assert not reads_level, f"{path}:{reads_level}: world.level"
        assert len(path.read_text(encoding="utf-8").splitlines()) < 600, path


BIG = """
version: 1
name: big
size: [60, 40]
horizon: 20
start: {at: [1.5, 38.5], heading: east}
goal: {at: [58.5, 1.5], radius: 1.5}
walls:
  - rect: [0, 0, 20, 6]
guards:
  - {path: [[10.5, 20.5], [40.5, 20.5]], speed: 1, mode: pingpong, range: 3, fov: 90}
"""


def bar_cells(fig, ax):
    """The data box of the scale bar on ``ax``."""
    fig.draw_without_rendering()
    (bar,) = [a for a in ax.get_children() if a.get_gid() == "scale-bar"]
    box = bar.get_window_extent(fig.canvas.get_renderer())
    return ax.transData.inverted().transform([(box.x0, box.y0), (box.x1, box.y1)])


@pytest.mark.parametrize("picture", ["still", "step", "heatmap", "compare"])
def test_the_scale_bar_never_covers_the_goal(write_level, picture):
    world = stealthsim.load_level(write_level(BIG))
    run = Trajectory("big", "qcon", True, np.array([[0, 1.5, 38.5], [80, 58.5, 1.5]]), None)
    fig = {
        "still": lambda: render.render_level(world),
        "step": lambda: render.render_level(world, t=5),
        "heatmap": lambda: render.render_heatmap(world, [run]),
        "compare": lambda: render.render_comparison(world, {"qcon": [run]}),
    }[picture]()
    ax = fig.axes[0]
    (x0, y0), (x1, y1) = bar_cells(fig, ax)
    gy, gx = np.nonzero(world.goal)
    assert not ((gx + 1 > x0) & (gx < x1) & (gy + 1 > y0) & (gy < y1)).any()
    # and it covers only solid wall, or stays outside the map
    inside = slice(max(0, int(y0)), max(0, int(np.ceil(y1)))), slice(int(x0), int(np.ceil(x1)))
    assert y1 <= 0 or world.walls[inside].all()
    boxes = label_boxes(fig)
    renderer = fig.canvas.get_renderer()
    (bar,) = [a for a in ax.get_children() if a.get_gid() == "scale-bar"]
    assert disjoint([*boxes, ("bar", bar.get_window_extent(renderer))])


def test_the_bar_sits_on_solid_wall_when_a_corner_has_it(write_level):
    world = stealthsim.load_level(write_level(BIG))
    fig = render.render_level(world)
    (x0, y0), (x1, y1) = bar_cells(fig, fig.axes[0])
    assert 0 <= x0 and x1 <= 20 and 0 <= y0 and y1 <= 6  # the lower-left wall block


def test_no_text_is_clipped_at_the_figure_edge(write_level):
    world = stealthsim.load_level(write_level(BIG))
    fig = render.render_level(world, t=40)
    fig.draw_without_rendering()
    renderer = fig.canvas.get_renderer()
    ax = fig.axes[0]
    for text in (ax.yaxis.label, ax.xaxis.label, ax.title):
        box = text.get_window_extent(renderer)
        assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= fig.bbox.x1 and box.y1 <= fig.bbox.y1


def test_an_unsolvable_level_says_why(write_level):
    sealed = BIG.replace("walls:\n", "walls:\n  - rect: [50, 0, 1, 10]\n  - rect: [50, 9, 10, 1]\n")
    world = stealthsim.load_level(write_level(sealed))
    none = Trajectory("big", "optimal", False, np.array([[0.0, 1.5, 38.5]]), [], "no_path")
    fig = render.render_level(world, trajectories=[none])
    texts = [t for t, _ in label_boxes(fig)]
    assert texts == ["no path: walls seal the goal off from the start"]
    assert render.no_path_reason(stealthsim.load_level(write_level(BIG))).startswith(
        "no path: enemies see every way"
    )


def test_a_planner_that_gave_up_says_so_and_not_why_the_level_is_unsolvable(write_level):
    """RRT's "no path" is its budget running out, not the level's: the exact search may well
    get through, so its label must not claim that enemies see every way to the goal."""
    world = stealthsim.load_level(write_level(BIG))
    point = np.array([[0.0, 1.5, 38.5]])
    gave_up = Trajectory("big", "rrt", False, point, [], "no_path", extra={"iterations": 100000})
    texts = [t for t, _ in label_boxes(render.render_level(world, trajectories=[gave_up]))]
    assert texts == ["no path found in 100,000 iterations"]
    exact = Trajectory("big", "optimal", False, point, [], "no_path")
    texts = [t for t, _ in label_boxes(render.render_level(world, trajectories=[exact]))]
    assert texts == [render.no_path_reason(world)]


def test_heatmap_marks_timeouts_and_the_time_scale_leaves_them_out(yard):
    long_wait = grid_path([(0, 0)] * 3 + [(1, 0), (2, 0), (2, 1)] + [(2, 1)] * 17, reason="timeout")
    runs = [grid_path(WALK), long_wait]  # 14 steps to the goal, 23 waiting for the horizon
    fig = render.render_heatmap(yard, runs)
    assert by_gid(fig, "ends-timeout")
    texts = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "timed out here (size: how many runs)" in texts
    fig = render.render_level(yard, None, runs)
    (bar,) = by_gid(fig, "colorbar-time")
    assert bar.get_xlim() == (0, len(WALK) - 1)  # scaled to the walk, not the horizon
    label = bar.get_xlabel()
    assert "scale: runs that did not time out" in label


def test_reached_the_goal_is_not_drawn_as_the_goal_area(yard):
    fig = render.render_level(yard, None, [grid_path(WALK)])
    legend = fig.legends[0]
    markers = {
        t.get_text(): h.get_marker()
        for t, h in zip(legend.get_texts(), legend.legend_handles, strict=True)
        if hasattr(h, "get_marker")
    }
    assert markers["goal area"] != markers["ended: reached the goal"], markers


def test_compare_ends_at_one_goal_share_one_label_and_the_legend_fits_under_the_map(yard):
    ends = [grid_path(WALK, "optimal"), shifted(grid_path(WALK, "qcon"), 30)]
    fig = render.render_comparison(yard, {tr.method: [tr] for tr in ends})
    texts = [t for t, _ in label_boxes(fig)]
    (end,) = [t for t in texts if "reached the goal" in t]  # one box, a line per method
    assert end.splitlines() == [
        "optimal: reached the goal after 13 steps",
        "qcon: reached the goal after 13 steps (entered t=30)",
    ]
    (legend,) = fig.legends
    renderer = fig.canvas.get_renderer()
    map_box = fig.axes[0].get_window_extent(renderer)
    assert legend.get_window_extent(renderer).width <= map_box.width
    assert legend.get_window_extent(renderer).y1 <= map_box.y0  # under the map


def test_one_step_waits_the_metrics_count_are_drawn(yard):
    cells, actions = [], []
    for y in range(7):  # creeping: a one-step STAY at every cell
        cells += [(0, y), (0, y)]
        actions += [0, 1]
    run = grid_path(cells, actions=actions[:-1])
    assert metrics.summarize(run, yard)["waits"] == 7
    fig = render.render_level(yard, trajectories=[run])
    (ticks,) = by_gid(fig, "pause")
    assert len(ticks.get_xdata()) == 7
    assert "7 one-step waits" in [t for t, _ in label_boxes(fig)]
    texts = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "waited one step" in texts


def test_the_legend_promises_wait_labels_only_when_they_are_drawn(yard):
    runs = [grid_path(WALK) for _ in range(4)]  # four runs: no labels
    fig = render.render_level(yard, trajectories=runs)
    assert not label_boxes(fig)
    texts = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "stood still >= 2 steps" in texts and not any("label:" in t for t in texts)


def test_the_reached_marker_is_neither_the_goal_star_nor_the_closest_diamond():
    from stealthsim.render.style import _end_marker

    assert _end_marker("goal")[0] not in ("*", "D")


#: The tests of two drawing processes: they need Linux and two CPUs.
_TWO_CPUS = pytest.mark.skipif(
    not sys.platform.startswith("linux") or len(os.sched_getaffinity(0)) < 2,
    reason="two processes draw only on Linux with two CPUs",
)


def _drawn_by(folder, name: str, draw):
    """``draw`` that first notes which process runs it."""

    def job():
        (folder / f"{name}.pid").write_text(str(os.getpid()))
        return draw()

    return job


def test_save_figures_draws_the_same_bytes_in_two_processes(yard, tmp_path):
    import sys

    steps = (0, 3, 7)
    jobs = [
        (
            tmp_path / f"two/t{t}.png",
            _drawn_by(tmp_path, f"t{t}", partial(render.render_level, yard, t)),
        )
        for t in steps
    ]
    assert render.save_figures(jobs) == [tmp_path / f"two/t{t}.png" for t in steps]
    for t in steps:  # drawn one after another, in this process
        render.save_figure(render.render_level(yard, t), tmp_path / f"one/t{t}.png")
        assert (tmp_path / f"two/t{t}.png").read_bytes() == (
            tmp_path / f"one/t{t}.png"
        ).read_bytes()
    pids = [int((tmp_path / f"t{t}.pid").read_text()) for t in steps]
    assert pids[0] == os.getpid()
    if sys.platform.startswith("linux") and len(os.sched_getaffinity(0)) >= 2:
        assert pids[1] != os.getpid()  # the second job: the forked process
        assert pids[2] in (pids[0], pids[1])  # the third: whichever was free first
    assert not list((tmp_path / "two").glob(".*"))  # no temporary file left


@_TWO_CPUS
def test_save_figures_gives_the_next_job_to_the_process_that_is_free(yard, tmp_path):
    """While this process is busy with the first picture, the other draws all the rest."""

    def waits_for_the_others():
        deadline = time.monotonic() + 30
        while not all((tmp_path / f"{n}.png").exists() for n in "bcd"):
            assert time.monotonic() < deadline, "the other process did not draw b, c and d"
            time.sleep(0.02)
        return render.render_level(yard)

    jobs = [(tmp_path / "a.png", _drawn_by(tmp_path, "a", waits_for_the_others))]
    jobs += [
        (tmp_path / f"{n}.png", _drawn_by(tmp_path, n, partial(render.render_level, yard)))
        for n in "bcd"
    ]
    assert render.save_figures(jobs) == [path for path, _ in jobs]
    pids = {n: int((tmp_path / f"{n}.pid").read_text()) for n in "abcd"}
    assert pids["a"] == os.getpid()
    assert pids["b"] == pids["c"] == pids["d"] != os.getpid()  # halves would have given b here


def test_save_figures_reports_the_other_process_failing(yard, tmp_path):
    def broken(exc):
        def draw():
            raise exc

        return draw

    first = (tmp_path / "a.png", partial(render.render_level, yard))
    with pytest.raises(StealthsimError, match="cannot write here"):
        render.save_figures(
            [first, (tmp_path / "b.png", broken(StealthsimError("cannot write here")))]
        )
    with pytest.raises(RuntimeError, match="b.png: ValueError: a bug"):
        render.save_figures([first, (tmp_path / "b.png", broken(ValueError("a bug")))])
    assert (tmp_path / "a.png").is_file() and not (tmp_path / "b.png").exists()


def _slow(tmp_path, name):
    """A draw that records its process and then sleeps (a picture still being drawn)."""

    def draw():
        # written whole, then renamed: a reader that sees the file sees the pid
        (tmp_path / f"{name}.pid.tmp").write_text(str(os.getpid()))
        os.replace(tmp_path / f"{name}.pid.tmp", tmp_path / f"{name}.pid")
        time.sleep(60)

    return draw


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


@_TWO_CPUS
def test_save_figures_stops_the_other_process_when_interrupted(yard, tmp_path):
    def interrupted():
        deadline = time.monotonic() + 30
        while not (tmp_path / "child.pid").exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        raise KeyboardInterrupt  # Ctrl-C while this process draws its half

    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        render.save_figures(
            [(tmp_path / "a.png", interrupted), (tmp_path / "b.png", _slow(tmp_path, "child"))]
        )
    assert time.monotonic() - t0 < 30  # it did not wait for the child's 60 s
    assert _gone(int((tmp_path / "child.pid").read_text()))  # killed and reaped: nothing left


@_TWO_CPUS
def test_save_figures_says_in_one_line_when_the_other_process_is_killed(yard, tmp_path):
    def killed():
        os.kill(os.getpid(), signal.SIGKILL)  # what the OOM killer or `kill -9` does

    first = (tmp_path / "a.png", partial(render.render_level, yard))
    with pytest.raises(
        StealthsimError, match=r"b\.png: the process drawing them was killed by signal 9"
    ):
        render.save_figures([first, (tmp_path / "b.png", killed)])
    assert (tmp_path / "a.png").is_file() and not (tmp_path / "b.png").exists()
