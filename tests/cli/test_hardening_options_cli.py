"""Hostile option values at the command line (issue 17): zero, negative, huge, NaN and inf are
one line and exit 2 before anything runs, never a traceback, a hang or a half-done output."""

from __future__ import annotations

import pytest
from test_hardening_data_cli import one_line
from test_report import LEVEL

HUGE = str(10**30)


@pytest.fixture
def hall(tmp_path):
    path = tmp_path / "hall.yaml"
    path.write_text(LEVEL.lstrip())
    return path


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["batch", "{dir}", "-m", "rrt", "--runs", HUGE, "--no-cache"], "--runs must be within"),
        (["sweep", "{level}", "-m", "rrt", "--set", "horizon=20", "--runs", HUGE], "--runs must"),
        (["diff", "{level}", "{level}", "-m", "rrt", "--runs", HUGE], "--runs must be within"),
        (["compare", "{level}", "--no-qcon", "--rrt", "--runs", HUGE], "RRT runs must be within"),
        (["report", "{level}", "--rrt-runs", HUGE], "RRT runs must be within 1..100000"),
    ],
    ids=["batch", "sweep", "diff", "compare", "report"],
)
def test_a_huge_number_of_runs_is_one_line_not_a_hang(cli, hall, tmp_path, args, message):
    args = [a.format(dir=hall.parent, level=hall) for a in args]
    if args[0] != "batch":
        args += ["--out", str(tmp_path / "out")]
    result = cli(*args)
    assert message in one_line(result)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--max-speed", "inf"], "maximum speed must be a positive number, got inf"),
        (["--extend", "inf"], "RRT edge length must be a positive number, got inf"),
        (["--iterations", HUGE], "RRT iterations must be within 1..10000000"),
    ],
)
def test_compare_refuses_rrt_values_it_cannot_run_or_save(cli, hall, tmp_path, args, message):
    result = cli("compare", hall, "--out", tmp_path / "out", "--no-qcon", "--rrt", *args)
    assert message in one_line(result)
    assert not (tmp_path / "out").exists()


def test_batch_refuses_more_rrt_iterations_than_it_can_hold(cli, hall):
    result = cli("batch", hall.parent, "-m", "rrt", "--runs", "1", "--rrt-iterations", HUGE,
                 "--no-cache", "-j", "1")  # fmt: skip
    assert "--rrt-iterations must be within 1..10000000" in one_line(result)


@pytest.mark.parametrize("fps", ["0", "nan", "inf", "1e-300"])
def test_render_checks_the_film_before_the_picture(cli, hall, tmp_path, fps):
    still, film = tmp_path / "r.png", tmp_path / "a.gif"
    result = cli("render", hall, "-o", still, "--animate", film, "--fps", fps)
    assert "frames per second must be within 0.01..1000" in one_line(result)
    assert not still.exists() and not film.exists()


def test_render_a_film_of_no_known_kind_writes_no_picture(cli, hall, tmp_path):
    still = tmp_path / "r.png"
    result = cli("render", hall, "-o", still, "--animate", tmp_path / "a.xyz")
    assert "animations are .gif or .mp4" in one_line(result)
    assert not still.exists()


def test_render_a_step_beyond_64_bits_isone_line(cli, hall, tmp_path):
    result = cli("render", hall, "-o", tmp_path / "r.png", "--t", HUGE)
    assert "--t must be a step within 0..1000000000000" in one_line(result)


def test_train_refuses_more_time_samples_than_it_can_count(cli, hall, tmp_path):
    result = cli("train", hall, "--out", tmp_path / "tr", "--seeds", "1", "--epochs", "1",
                 "--start", "scratch", "--time-samples", HUGE)  # fmt: skip
    assert "time samples must be in 1..1000000" in one_line(result)


def test_simulate_refuses_more_steps_than_it_can_keep(cli, hall, tmp_path):
    result = cli("simulate", hall, "--out", tmp_path / "sim", "--max-steps", HUGE)
    assert "--max-steps" in one_line(result)


# -- outputs that cannot be written fail before the work, not after it ---------------------------
@pytest.fixture
def blocker(tmp_path):
    path = tmp_path / "notes.txt"
    path.write_text("keep me\n")
    return path


@pytest.mark.parametrize(
    "args",
    [
        ["batch", "{dir}", "-m", "optimal", "--no-cache", "-j", "1", "--out", "{out}"],
        ["batch", "{dir}", "-m", "optimal", "--no-cache", "-j", "1", "-o", "{out}/b.json"],
        ["batch", "{dir}", "-m", "optimal", "--no-cache", "-j", "1", "--junit", "{out}/j.xml"],
        [
            "sweep",
            "{level}",
            "-m",
            "optimal",
            "--no-cache",
            "--set",
            "horizon=20",
            "--out",
            "{out}",
        ],
        ["simulate", "{level}", "--runs", "1", "--out", "{out}"],
        ["bench", "--quick", "-o", "{out}/bench.json"],
        ["watch", "{level}", "-o", "{out}/w.png"],
    ],
    ids=["batch-out", "batch-o", "batch-junit", "sweep", "simulate", "bench", "watch"],
)
def test_an_output_inside_a_file_is_refused_before_anything_runs(cli, hall, blocker, args):
    args = [a.format(dir=hall.parent, level=hall, out=blocker / "out") for a in args]
    line = one_line(cli(*args))  # one line: no progress bar, no jobs line, no watching
    assert f"{blocker} is a file, not a folder" in line
    assert blocker.read_text() == "keep me\n"


@pytest.mark.parametrize("command", ["batch", "sweep", "simulate"])
def test_dev_null_as_an_output_folder_is_refused_before_anything_runs(cli, hall, command):
    args = {
        "batch": ["batch", hall.parent, "-m", "optimal", "--no-cache", "-j", "1"],
        "sweep": ["sweep", hall, "-m", "optimal", "--no-cache", "--set", "horizon=20"],
        "simulate": ["simulate", hall, "--runs", "1"],
    }[command]
    assert "/dev/null is a file, not a folder" in one_line(cli(*args, "--out", "/dev/null"))


# -- names from level files choose no output they should not -------------------------------------
def test_solve_out_keeps_both_levels_of_one_name(cli, hall, tmp_path):
    folder = tmp_path / "two"
    folder.mkdir()
    (folder / "a.yaml").write_text(hall.read_text())
    (folder / "b.yaml").write_text(hall.read_text().replace("horizon: 30", "horizon: 40"))
    out = tmp_path / "out"
    assert cli("solve", folder, "--out", out).code == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "hall-2.optimal.json", "hall-2.safe.npz", "hall.optimal.json", "hall.safe.npz",
    ]  # fmt: skip


@pytest.mark.parametrize("name", [".hidden", "-rf", ".."])
@pytest.mark.parametrize(
    ("command", "suffix"), [("render", ".png"), ("compile", ".npz"), ("export", ".tmj")]
)
def test_a_default_output_name_is_never_hidden_nor_an_option(
    cli, hall, tmp_path, monkeypatch, name, command, suffix
):
    level = tmp_path / "odd.yaml"
    level.write_text(hall.read_text().replace("name: hall", f'name: "{name}"'))
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    result = cli(command, level)
    assert result.code == 0, result.stderr
    written = [p.name for p in work.iterdir()]
    assert len(written) == 1 and written[0].endswith(suffix), written
    assert not written[0].startswith((".", "-")), written


def test_solve_out_names_no_hidden_file(cli, hall, tmp_path):
    level = tmp_path / "odd.yaml"
    level.write_text(hall.read_text().replace("name: hall", 'name: ".hidden"'))
    assert cli("solve", level, "--out", tmp_path / "out").code == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "hidden.optimal.json", "hidden.safe.npz",
    ]  # fmt: skip


def test_diff_refuses_json_with_another_format_as_every_command_does(cli, hall, tmp_path):
    result = cli("diff", hall, hall, "--out", tmp_path / "d", "--format", "csv", "--json")
    assert "--json means --format json; it cannot go with --format csv" in one_line(result)
    assert not (tmp_path / "d").exists()
