"""``stealthsim render``: pictures, animations and user errors."""

from __future__ import annotations

import pytest
import test_render
from PIL import Image
from test_render import (
    LEVEL,
    WALK,
    grid_path,
)

from stealthsim import render
from stealthsim.trajectory import save_trajectories

yard = test_render.yard  # the fixture, shared with the library tests


def test_render_command_writes_picture_and_animation(yard, tmp_path, write_level, cli):

    level = write_level(LEVEL)
    paths = tmp_path / "walk.json"
    save_trajectories(paths, [grid_path(WALK)])
    result = cli(
        "render",
        level,
        "-o",
        tmp_path / "out.svg",
        "--trajectory",
        paths,
        "--animate",
        tmp_path / "out.gif",
        "--dpi",
        "40",
    )
    assert result.code == 0, result.stdout + result.stderr
    assert (tmp_path / "out.svg").read_bytes().startswith(b"<?xml")
    with Image.open(tmp_path / "out.gif") as im:
        assert im.n_frames == len(WALK)
    result = cli(
        "render",
        level,
        "-o",
        tmp_path / "heat",
        "--heatmap",
        paths,
        "--format",
        "pdf",
        "--dpi",
        "40",
    )
    assert result.code == 0, result.stdout + result.stderr
    assert (tmp_path / "heat.pdf").read_bytes().startswith(b"%PDF")


@pytest.mark.parametrize("extra", [["--format", "jpg"], ["--t", "-2"], ["-o", "x.png",
                                                                        "--format", "pdf"],
                                   ["--dpi", "5"], ["--animate", "x.avi"]])  # fmt: skip
def test_render_command_user_errors_exit_2(write_level, tmp_path, cli, extra):
    level = write_level(LEVEL)
    code, _, err = cli("render", level, *[e if e != "x.png" else tmp_path / e for e in extra])
    assert code == 2
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_render_command_names_a_trajectory_that_cannot_be_drawn(write_level, tmp_path, cli):
    level = write_level(LEVEL)
    far = tmp_path / "far.json"
    far.write_text('{"level": "yard", "method": "rrt", "success": false,'
                   ' "points": [[0, 0.5, 0.5], [1e308, 1.5, 0.5]]}')  # fmt: skip
    binary = tmp_path / "world.json"
    binary.write_bytes(b"PK\x03\x04\xd0\xff")
    for path, message in [(far, "trajectory 0: the trajectory spans 1e+308 steps"),
                          (binary, "not a JSON file")]:  # fmt: skip
        # both were tracebacks
        code, _, err = cli("render", level, "-o", tmp_path / "x.png", "--trajectory", path)
        assert code == 2 and err.count("\n") == 1
        assert err.startswith(f"error: {path}: ") and message in err


def test_films_are_800_pixels_wide_and_say_how_long_they_play(yard, tmp_path, write_level, cli):
    result = render.animate(yard, tmp_path / "film.gif", [grid_path(WALK)], fps=5)
    assert result.size[0] >= 800
    assert result.duration == pytest.approx(len(WALK) / 5)

    out = cli("render", write_level(LEVEL), "--animate", tmp_path / "cli.gif", "--fps", "5")
    output = out.stdout + out.stderr
    assert out.code == 0, output
    assert f"a {24 / 5:.1f} s film, 24 frames at 5 fps" in " ".join(output.split())
