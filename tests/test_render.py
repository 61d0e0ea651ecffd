"""Pictures: stills, heatmaps and animations have the artists a designer expects and write files."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

import stealthsim
from stealthsim import metrics, render
from stealthsim.errors import StealthsimError
from stealthsim.render.animate import _Blitter
from stealthsim.trajectory import Trajectory, save_trajectories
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


def test_trajectories_are_coloured_by_time_with_a_colour_bar(yard):
    fig = render.render_level(yard, trajectories=[grid_path(WALK), RRT])
    paths = by_gid(fig, "trajectory-")
    assert len(paths) == 2
    walk = paths[0]
    assert walk.get_array().tolist() == list(range(len(WALK) - 1))  # segment colour = its step
    assert by_gid(fig, "colorbar-time")
    assert len(by_gid(fig, "still")) == 1  # the three-step wait, not every pause
    labels = [t.get_text() for t in fig.axes[0].texts]
    assert any(text.startswith("waits 3") for text in labels)
    assert any(text.startswith("caught t=12") for text in labels)
    legend = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"qcon", "rrt", "ended: caught", "ended: goal"} <= legend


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


def test_same_picture_same_bytes(yard, tmp_path):
    a = render.save_figure(render.render_level(yard, dpi=40), tmp_path / "a.svg")
    b = render.save_figure(render.render_level(yard, dpi=40), tmp_path / "b.svg")
    assert a.read_bytes() == b.read_bytes()


def test_heatmap_counts_runs_and_marks_detections(yard):
    runs = [grid_path(WALK), grid_path(WALK[:5], reason="caught"), RRT]
    counts = metrics.visit_counts(yard, runs)
    assert counts[0, 0] == 3  # every run starts there
    assert counts[6, 3] == 1 and counts[5, 0] == 1  # only the full walk goes there
    assert counts[4, 0] == 2  # the full walk and the caught one, once each despite waiting
    caught = metrics.end_counts(yard, runs, "caught")
    assert caught.sum() == 2 and caught[4, 0] == 1
    fig = render.render_heatmap(yard, runs, overlay=[grid_path(WALK)])
    assert by_gid(fig, "visits") and by_gid(fig, "colorbar-visits")
    assert by_gid(fig, "ends-caught")
    assert len(by_gid(fig, "trajectory-")) == 1
    assert "3 runs, 33% reached the goal" in fig.axes[0].get_title()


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


def test_render_command_writes_picture_and_animation(yard, tmp_path, write_level):
    from stealthsim.cli.app import app

    level = write_level(LEVEL)
    paths = tmp_path / "walk.json"
    save_trajectories(paths, [grid_path(WALK)])
    runner = CliRunner()
    result = runner.invoke(app, ["render", str(level), "-o", str(tmp_path / "out.svg"),
                                 "--trajectory", str(paths), "--animate",
                                 str(tmp_path / "out.gif"), "--dpi", "40"],
                           catch_exceptions=False)  # fmt: skip
    assert result.exit_code == 0, result.output
    assert (tmp_path / "out.svg").read_bytes().startswith(b"<?xml")
    with Image.open(tmp_path / "out.gif") as im:
        assert im.n_frames == len(WALK)
    result = runner.invoke(app, ["render", str(level), "-o", str(tmp_path / "heat"), "--heatmap",
                                 str(paths), "--format", "pdf", "--dpi", "40"],
                           catch_exceptions=False)  # fmt: skip
    assert result.exit_code == 0, result.output
    assert (tmp_path / "heat.pdf").read_bytes().startswith(b"%PDF")


@pytest.mark.parametrize("extra", [["--format", "jpg"], ["--t", "-2"], ["-o", "x.png",
                                                                        "--format", "pdf"],
                                   ["--dpi", "5"], ["--animate", "x.avi"]])  # fmt: skip
def test_render_command_user_errors_exit_2(write_level, tmp_path, capsys, extra):
    from stealthsim.cli import main

    level = write_level(LEVEL)
    with pytest.raises(SystemExit) as exc:
        main(["render", str(level), *[e if e != "x.png" else str(tmp_path / e) for e in extra]])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_render_command_names_a_trajectory_that_cannot_be_drawn(write_level, tmp_path, capsys):
    from stealthsim.cli import main

    level = write_level(LEVEL)
    far = tmp_path / "far.json"
    far.write_text('{"level": "yard", "method": "rrt", "success": false,'
                   ' "points": [[0, 0.5, 0.5], [1e308, 1.5, 0.5]]}')  # fmt: skip
    binary = tmp_path / "world.json"
    binary.write_bytes(b"PK\x03\x04\xd0\xff")
    for path, message in [(far, "trajectory 0: the trajectory spans 1e+308 steps"),
                          (binary, "not a JSON file")]:  # fmt: skip
        with pytest.raises(SystemExit) as exc:  # both were tracebacks
            main(["render", str(level), "-o", str(tmp_path / "x.png"), "--trajectory", str(path)])
        err = capsys.readouterr().err
        assert exc.value.code == 2 and err.count("\n") == 1
        assert err.startswith(f"error: {path}: ") and message in err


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
