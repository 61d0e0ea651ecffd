"""Hostile input and odd outputs (issue 20): names never choose paths, pipes and devices stay
what they are, outputs never overwrite inputs, embedded JSON cannot break its page."""

from __future__ import annotations

import json
import os
import re
import stat
import threading
from html.parser import HTMLParser
from pathlib import Path

import pytest
from test_report import LEVEL, walk

import stealthsim
from stealthsim.errors import LevelError, StealthsimError
from stealthsim.io import (
    refuse_inputs_as_outputs,
    safe_stem,
    unique_stems,
    write_json,
    write_text,
)
from stealthsim.report import write_report
from stealthsim.world.world import World


@pytest.fixture(scope="module")
def hall(tmp_path_factory):
    path = tmp_path_factory.mktemp("level") / "hall.yaml"
    path.write_text(LEVEL.lstrip())
    return stealthsim.load_level(path)


# -- names from input files never choose paths ---------------------------------------------------
@pytest.mark.parametrize(
    ("name", "stem"),
    [
        ("qcon", "qcon"),
        ("gen-rooms-s7.003", "gen-rooms-s7.003"),
        ("x/../../../NAME", "x-..-..-..-NAME"),
        ("../up", "up"),
        ("..", "unnamed"),
        ("/etc/passwd", "etc-passwd"),
        ("C:\\win", "C-win"),
        ("", "unnamed"),
        ("-rf", "rf"),
        ("a\x00b", "a-b"),
    ],
)
def test_safe_stem_keeps_a_file_in_its_folder(name, stem):
    assert safe_stem(name) == stem
    assert "/" not in stem and not stem.startswith(".")


def test_unique_stems_never_give_two_names_one_file():
    stems = unique_stems(["a/b", "a-b", "A-B", "a/b"])
    assert list(stems) == ["a/b", "a-b", "A-B"]
    assert len({s.lower() for s in stems.values()}) == 3


def test_report_method_names_cannot_write_outside_out(hall, tmp_path):
    out = tmp_path / "deep" / "er" / "out"
    runs = [walk("x/../../../NAME"), walk("../../escaped"), walk("qcon")]
    write_report(hall, out, runs, animation=False, dpi=20)
    outside = [p for p in tmp_path.rglob("*") if p.is_file() and out not in p.parents]
    assert outside == []
    names = sorted(p.name for p in out.glob("paths-*.png"))
    assert names == ["paths-escaped.png", "paths-qcon.png", "paths-x-..-..-..-NAME.png"]
    # the page still shows the method as it was named
    assert "x/../../../NAME" in (out / "index.html").read_text(encoding="utf-8")


def test_a_level_named_dotdot_gets_its_own_folder():
    from stealthsim.agent.seeds import level_dirs

    assert level_dirs(["..", ".", "a", "a"]) == ["level", "level-2", "a", "a-2"]


def test_level_folders_differ_without_regard_to_case_and_never_meet_a_suffixed_name():
    from stealthsim.agent.seeds import level_dirs

    assert level_dirs(["hall", "HALL", "Hall"]) == ["hall", "HALL-2", "Hall-3"]
    assert level_dirs(["a", "a", "a-2"]) == ["a", "a-2", "a-2-2"]
    assert level_dirs(["fig6", "fig7"]) == ["fig6", "fig7"]


def test_a_world_file_whose_name_is_a_path_is_refused(hall, tmp_path):
    import numpy as np

    path = tmp_path / "w.npz"
    hall.save(path)
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    meta = json.loads(str(arrays["meta"]))
    meta["name"] = "../../evil"
    arrays["meta"] = np.array(json.dumps(meta))
    np.savez(path, **arrays)
    with pytest.raises(StealthsimError, match="is not a slug") as info:
        World.load(path)
    assert "\n" not in str(info.value)


# -- the embedded JSON cannot end its element or open a comment ---------------------------------
class _Scripts(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.scripts: list[tuple[dict, str]] = []
        self._open: dict | None = None
        self.tail: list[str] = []  # tags seen after the data element

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self._open = dict(attrs)
            self.scripts.append((self._open, ""))
        elif self.scripts:
            self.tail.append(tag)

    def handle_endtag(self, tag):
        if tag == "script":
            self._open = None

    def handle_data(self, data):
        if self._open is not None:
            attrs, text = self.scripts[-1]
            self.scripts[-1] = (attrs, text + data)


@pytest.mark.parametrize("method", ["<!--<script>", "</script><b>x</b>", "a&b>c<d"])
def test_report_page_survives_a_method_named_like_markup(hall, tmp_path, method):
    write_report(hall, tmp_path, [walk(method)], animation=False, dpi=20)
    page = (tmp_path / "index.html").read_text(encoding="utf-8")
    parser = _Scripts()
    parser.feed(page)
    data = [text for attrs, text in parser.scripts if attrs.get("id") == "ss-data"]
    assert len(data) == 1
    assert not re.search(r"[<>&]", data[0])
    decoded = json.loads(data[0])
    assert [m["name"] for m in decoded["methods"]] == [method]
    # the viewer's own script still follows the data, as a script
    assert len(parser.scripts) == 2 and parser.scripts[1][1].strip()


# -- pipes and devices are written into, never replaced ------------------------------------------
def test_output_onto_a_fifo_is_written_into_it(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    reader.start()
    write_json(fifo, {"a": 1})
    reader.join(timeout=10)
    assert not reader.is_alive()
    assert json.loads(got[0]) == {"a": 1}
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert [p.name for p in tmp_path.iterdir()] == ["pipe"]  # no temporary file left


def test_output_onto_dev_null_keeps_it_a_device(hall):
    write_text("/dev/null", "nothing\n")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    from stealthsim import render

    render.save_figure(render.render_level(hall, dpi=20), "/dev/null", format="png")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


# -- outputs never overwrite inputs --------------------------------------------------------------
def test_an_output_that_is_an_input_is_refused(tmp_path):
    level = tmp_path / "lv" / "a.yaml"
    level.parent.mkdir()
    level.write_text("x")
    other = tmp_path / "lv" / "b.yaml"
    os.link(level, tmp_path / "hard.yaml")
    os.symlink(level, tmp_path / "soft.yaml")
    for same in (level, tmp_path / "lv" / ".." / "lv" / "a.yaml", "hard.yaml", "soft.yaml"):
        target = same if isinstance(same, Path) else tmp_path / same
        with pytest.raises(StealthsimError, match="that is an input file") as info:
            refuse_inputs_as_outputs([("-o", target)], [level])
        assert "\n" not in str(info.value)
    refuse_inputs_as_outputs([("-o", other), ("--junit", None)], [level])  # a new file: fine
    with pytest.raises(StealthsimError, match="-o writes that file already"):
        refuse_inputs_as_outputs([("-o", other), ("--junit", other)], [level])
    refuse_inputs_as_outputs([("-o", "/dev/null"), ("--junit", "/dev/null")], ["/dev/null"])


# -- bounds: a huge view range costs what the map's diagonal costs -------------------------------
CAMERA_LEVEL = """
version: 1
name: far
size: [10, 10]
horizon: 12
start: {{at: [0.5, 0.5], heading: north}}
goal: {{at: [8.5, 8.5], radius: 1}}
walls: [{{rect: [4, 2, 1, 5]}}]
cameras: [{{at: [2.5, 7.5], range: {range}, fov: 100, sweep: {{from: 0, to: 270, period: 6}}}}]
guards: [{{path: [[6.5, 1.5], [9.5, 9.5]], speed: 1, mode: loop, range: {range}, fov: 60}}]
"""


def test_a_range_beyond_the_map_sees_what_the_diagonal_sees(write_level):
    import math
    import tracemalloc

    diagonal = stealthsim.load_level(write_level(CAMERA_LEVEL.format(range=math.hypot(10, 10))))
    for huge in ("1000.0", "1000000000000.0", "1e12", "1.0e+300"):
        tracemalloc.start()
        world = stealthsim.load_level(write_level(CAMERA_LEVEL.format(range=huge)))
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert (world.fov == diagonal.fov).all()
        assert world.fov.tobytes() == diagonal.fov.tobytes()
        assert peak < 50e6, f"range {huge}: {peak / 1e6:.0f} MB"


@pytest.mark.parametrize("value", [".inf", ".nan", "-.inf"])
def test_an_infinite_or_nan_range_in_a_file_is_one_line(write_level, value):
    text = CAMERA_LEVEL.format(range=5).replace("range: 5, fov: 100", f"range: {value}, fov: 100")
    with pytest.raises(LevelError) as info:
        stealthsim.load_level(write_level(text))
    (problem,) = info.value.problems
    assert problem.line == 8 and "finite number" in problem.message


@pytest.mark.parametrize("huge", [float("inf"), float("nan"), 1e12])
def test_enemy_view_takes_any_range(huge):
    import numpy as np

    from stealthsim.world.visibility import enemy_view

    walls = np.zeros((6, 8), dtype=bool)
    poses = np.array([[3.5, 2.5, 0.0], [3.5, 2.5, 180.0]])
    t, y, x = enemy_view(walls, poses, huge, 360.0)
    if np.isnan(huge):  # no range: the own cell only
        seen = sorted(zip(t.tolist(), y.tolist(), x.tolist(), strict=True))
        assert seen == [(0, 2, 3), (1, 2, 3)]
    else:
        assert len(t) == 2 * walls.size


# -- numbers: YAML 1.2 floats are numbers, numbers nobody can hold are one located line ----------
@pytest.mark.parametrize(
    ("text", "value"),
    [("1e1", 10.0), ("1E1", 10.0), ("1.5e1", 15.0), (".5e1", 5.0), ("+2e0", 2.0), ("25e-1", 2.5)],
)
def test_exponent_floats_read_as_the_number_meant(write_level, text, value):
    from stealthsim.level.loader import read_source, validate_source

    level_text = LEVEL.lstrip().replace("range: 3,", f"range: {text},")
    level = validate_source(read_source(write_level(level_text)))
    assert level.cameras[0].range_cells == value
    assert isinstance(level.cameras[0].range_cells, float)


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("horizon: 30", "horizon: " + "9" * 5000, "more than 4,300 digits"),
        ("range: 3,", "range: 1e400,", "finite number"),
        ("range: 3,", "range: " + "7" * 4400 + ",", "more than 4,300 digits"),
    ],
)
def test_numbers_no_level_can_hold_are_one_line_at_their_line(write_level, old, new, message):
    text = LEVEL.lstrip()
    line = next(i for i, row in enumerate(text.splitlines(), 1) if old in row)
    path = write_level(text.replace(old, new))
    with pytest.raises(LevelError) as info:
        stealthsim.load_level(path)
    assert [(p.line, message in p.message) for p in info.value.problems] == [(line, True)]


@pytest.mark.parametrize("fmt", ["json", "tmx"])
@pytest.mark.parametrize("number", ["9" * 5000, "1e400"])
def test_tiled_map_numbers_no_level_can_hold_are_one_line(tmp_path, fmt, number):
    from test_tiled import full_map, write_map

    path = write_map(tmp_path, full_map(), fmt)
    text = path.read_text(encoding="utf-8")
    old = '"width": 8' if fmt == "json" else 'width="8"'
    assert old in text
    path.write_text(text.replace(old, old.replace("8", number), 1), encoding="utf-8")
    with pytest.raises(LevelError) as info:
        stealthsim.load_level(path)
    assert len(info.value.problems) == 1
    assert "number" in info.value.problems[0].message


@pytest.mark.parametrize(("speed", "steps"), [("1.0e-6", 6_000_000), ("1.0e-300", 30)])
def test_a_crawling_guard_compiles(write_level, speed, steps):
    from stealthsim.level.loader import read_source, validate_source
    from stealthsim.world.checks import time_plan

    path = write_level(LEVEL.lstrip().replace("speed: 1,", f"speed: {speed},"))
    plan = time_plan(validate_source(read_source(path)))
    assert plan.steps == steps  # 6 units there and back at 1e-6 a step; 1e-300: no period
    assert len(plan.reason) < 200


# -- model and world files: only the members needed, each under a cap; deep JSON is one line -----
HUGE = 3 << 30  # 3 GiB


def _npy_claiming(nbytes: int) -> bytes:
    """A .npy member whose header claims ``nbytes`` of float64 but that holds 8 bytes of data."""
    import io

    import numpy as np

    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        buf, {"descr": "<f8", "fortran_order": False, "shape": (nbytes // 8,)}
    )
    return buf.getvalue() + b"\x00" * 8


def _add_member(path: Path, name: str, data: bytes) -> None:
    import zipfile

    with zipfile.ZipFile(path, "a") as zf:
        zf.writestr(name, data)


def _model(tmp_path: Path) -> Path:
    import numpy as np

    from stealthsim.agent.config import TrainConfig
    from stealthsim.agent.qcon import QconModel

    model = QconModel.initial(TrainConfig(hidden=3), np.random.default_rng(1))
    path = tmp_path / "model.npz"
    model.save(path)
    return path


def test_a_model_with_a_huge_extra_member_loads_without_reading_it(tmp_path):
    import tracemalloc

    from stealthsim.agent.qcon import QconModel

    path = _model(tmp_path)
    _add_member(
        path,
        "junk.npy",
        _npy_claiming(HUGE),
    )  # 3 GiB, says its header
    tracemalloc.start()
    model = QconModel.load(path)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert model.config.hidden == 3 and peak < 20e6


def test_a_model_member_over_the_cap_is_one_line(tmp_path, monkeypatch):
    import stealthsim.agent.qcon as qcon

    path = _model(tmp_path)
    qcon.QconModel.load(path)
    monkeypatch.setattr(
        qcon, "MAX_MODEL_MEMBER_BYTES", 100
    )  # w_in: 88 x 4 x 3 float32 and its header
    with pytest.raises(
        StealthsimError, match=r"member 'w_in' holds 4,352 bytes; at most 100 are read"
    ) as info:
        qcon.QconModel.load(path)
    assert "\n" not in str(info.value)


def test_a_needed_member_whose_header_lies_is_refused_before_reading(tmp_path):
    import zipfile

    import numpy as np

    from stealthsim.agent.qcon import QconModel

    good = _model(tmp_path)
    with np.load(good) as data:
        arrays = {k: data[k] for k in data.files}
    path = tmp_path / "liar.npz"
    with zipfile.ZipFile(path, "w") as zf:
        for key, value in arrays.items():
            if key == "w_in":
                zf.writestr(
                    "w_in.npy",
                    _npy_claiming(HUGE),
                )
            else:
                np.lib.format.write_array(zf.open(f"{key}.npy", "w"), value)
    with pytest.raises(StealthsimError, match=r"member 'w_in' holds 3,221,225,472 bytes"):
        QconModel.load(path)


def test_a_world_with_a_huge_extra_member_loads(hall, tmp_path):
    path = tmp_path / "w.npz"
    hall.save(path)
    _add_member(
        path,
        "junk.npy",
        _npy_claiming(HUGE),
    )
    assert World.load(path).fov.tobytes() == hall.fov.tobytes()


def test_world_save_writes_only_members_load_reads(fig9, tmp_path):
    import zipfile

    from stealthsim.world.world import WORLD_MEMBERS

    path = tmp_path / "fig9.npz"
    fig9.save(path)
    with zipfile.ZipFile(path) as zf:
        written = {n.removesuffix(".npy") for n in zf.namelist()}
    assert written <= WORLD_MEMBERS
    assert {"wall_outline_xy", "route_xy", "enemy_sweep"} <= written  # drawing members too


DEEP = "[" * 100_000 + "]" * 100_000


def test_deeply_nested_model_metadata_is_one_line(tmp_path):
    import numpy as np

    from stealthsim.agent.qcon import QconModel
    from stealthsim.agent.train import TrainState

    path = _model(tmp_path)
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files}
    for key, load in (("meta", QconModel.load), ("train_state", TrainState.load)):
        bad = dict(arrays, **{key: np.array(DEEP)})
        np.savez(tmp_path / f"{key}.npz", **bad)
        with pytest.raises(StealthsimError) as info:
            load(tmp_path / f"{key}.npz")
        assert "\n" not in str(info.value)


def test_deeply_nested_world_metadata_and_json_are_one_line(hall, tmp_path):
    import numpy as np

    from stealthsim.io import read_json

    path = tmp_path / "w.npz"
    hall.save(path)
    with np.load(path) as data:
        arrays = dict({k: data[k] for k in data.files}, meta=np.array(DEEP))
    np.savez(path, **arrays)
    with pytest.raises(StealthsimError, match="unreadable metadata"):
        World.load(path)
    (tmp_path / "deep.json").write_text(DEEP)
    with pytest.raises(StealthsimError, match="nested too deeply"):
        read_json(tmp_path / "deep.json")


def test_a_picture_on_a_full_disk_is_one_line_naming_the_file(hall, tmp_path, monkeypatch):
    import errno

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from stealthsim import render

    target = tmp_path / "level.png"
    target.write_bytes(b"the old picture")

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    fig = render.render_level(hall, dpi=20)
    monkeypatch.setattr(FigureCanvasAgg, "print_png", full)
    with pytest.raises(StealthsimError) as info:
        render.save_figure(fig, target)
    assert str(info.value) == f"cannot write {target}: No space left on device"
    assert target.read_bytes() == b"the old picture"
    assert [p.name for p in tmp_path.iterdir()] == ["level.png"]  # no temporary file left


# -- many enemies: fast checks, and the enemies' poses count against the size limit --------------
def _cameras_level(n: int, size: int, seed: int, horizon: int = 20) -> str:
    import numpy as np

    rng = np.random.default_rng(seed)
    cams = []
    for i in range(n):
        x, y = rng.integers(0, size, 2) + 0.5
        y = max(y, 3.5)  # the start corner stays unseen
        heading = int(rng.integers(0, 4)) * 90
        rng_cells = [2, 3.5][i % 2]
        if i % 3:
            cams.append(f"  - {{at: [{x}, {y}], range: {rng_cells}, fov: 70, heading: {heading}}}")
        else:
            sweep = f"{{from: {heading}, to: {heading + 90}, period: 8}}"
            cams.append(f"  - {{at: [{x}, {y}], range: {rng_cells}, fov: 70, sweep: {sweep}}}")
    return (
        f"version: 1\nname: many\nsize: [{size}, {size}]\nhorizon: {horizon}\n"
        "start: {at: [0.5, 0.5], heading: north}\n"
        f"goal: {{at: [{size - 0.5}, 0.5], radius: 0.5}}\n"
        "walls: [{rect: [3, 4, 1, 3]}]\n"
        "guards: [{path: [[1.5, 5.5], [6.5, 5.5]], speed: 0.5, range: 2, fov: 90}]\n"
        "cameras:\n" + "\n".join(cams) + "\n"
    )


def test_field_of_view_of_many_enemies_is_the_union_of_each_enemys_view(write_level):
    import numpy as np

    from stealthsim.world.visibility import enemy_view

    world = stealthsim.load_level(write_level(_cameras_level(300, 12, seed=3)))
    h, w = world.walls.shape
    union = np.zeros_like(world.fov)
    for e in range(world.n_enemies):
        t, y, x = enemy_view(
            world.walls,
            world.enemies[:, e],
            float(world.enemy_range[e]),
            float(world.enemy_fov[e]),
        )
        union[t, y, x] = True
    assert union.tobytes() == world.fov.tobytes()


def test_copied_enemies_are_found_by_cell_in_file_order(write_level):
    import time

    from stealthsim.level.loader import read_source, validate_source
    from stealthsim.world.checks import _start_poses, copied_enemies

    level = validate_source(read_source(write_level(_cameras_level(400, 8, seed=5))))
    poses = _start_poses(level)
    brute = [
        ((na, la, ca), (nb, lb, cb))
        for a, (na, la, ca, ha) in enumerate(poses)
        for nb, lb, cb, hb in poses[a + 1 :]
        if ca == cb and abs((ha - hb + 180.0) % 360.0 - 180.0) < 1.0
    ]
    assert brute and copied_enemies(level) == brute
    many = validate_source(read_source(write_level(_cameras_level(6000, 200, seed=7), "big.yaml")))
    began = time.perf_counter()
    copied_enemies(many)
    assert time.perf_counter() - began < 2.0  # 18 million pairs took ~6 s compared one by one


def test_enemy_poses_count_against_the_size_limit(write_level):
    import time

    text = (
        "version: 1\nname: tiny\nsize: [2, 2]\nhorizon: 100000000\n"
        "start: {at: [0.5, 0.5]}\ngoal: {at: [1.5, 1.5], radius: 0.5}\n"
        "cameras: [{at: [1.5, 0.5], heading: 0, range: 1}]\n"
    )
    began = time.perf_counter()
    with pytest.raises(LevelError) as info:
        stealthsim.load_level(write_level(text))  # 400 MB of grid, but 2.4 GB of poses
    assert time.perf_counter() - began < 5.0
    (problem,) = info.value.problems
    assert problem.line == 4 and "poses of its 1 enemy need 2.2 GiB" in problem.message
    assert "horizon <= 44739242" in problem.message
