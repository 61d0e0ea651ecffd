"""Hostile input at the command line (issue 20): one line, exit 2, no file lost or escaped."""

from __future__ import annotations

import json

import pytest
from test_report import LEVEL


def one_line(result, code: int = 2) -> str:
    """The one line of stderr of a refused command (exit ``code``, no traceback)."""
    assert result.code == code, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.fixture
def levels(tmp_path):
    folder = tmp_path / "lv"
    folder.mkdir()
    for name in ("a", "b"):
        (folder / f"{name}.yaml").write_text(LEVEL.lstrip().replace("name: hall", f"name: {name}"))
    return folder


@pytest.mark.parametrize("option", ["-o", "--junit"])
def test_batch_refuses_to_write_over_a_level(cli, levels, option):
    target = levels / "b.yaml"
    before = target.read_bytes()
    line = one_line(cli("batch", levels, "--methods", "optimal", option, target))
    assert "input file" in line and option in line
    assert target.read_bytes() == before


def test_batch_refuses_one_file_for_two_outputs(cli, levels, tmp_path):
    out = tmp_path / "r.json"
    line = one_line(cli("batch", levels, "--methods", "optimal", "-o", out, "--junit", out))
    assert "writes that file already" in line
    assert not out.exists()


def test_export_refuses_to_write_over_its_map(cli, tmp_path, levels):
    tmj = tmp_path / "a.tmj"
    assert cli("export", levels / "a.yaml", "-o", tmj).code == 0
    before = tmj.read_bytes()
    line = one_line(cli("export", tmj, "-o", tmj))
    assert "input file" in line
    assert tmj.read_bytes() == before


def test_tiled_import_refuses_a_map_name_that_is_a_path(cli, tmp_path, levels, monkeypatch):
    tmj = tmp_path / "a.tmj"
    assert cli("export", levels / "a.yaml", "-o", tmj).code == 0
    doc = json.loads(tmj.read_text())
    for prop in doc["properties"]:
        if prop["name"] == "name":
            prop["value"] = "../../escaped"
    tmj.write_text(json.dumps(doc))
    work = tmp_path / "deep" / "work"
    work.mkdir(parents=True)
    monkeypatch.chdir(work)
    assert "must be a slug" in one_line(cli("import", tmj))
    assert not [p for p in tmp_path.rglob("*escaped*")]


# -- names from files are printed as plain, visible text -----------------------------------------
@pytest.fixture
def hostile_runs(tmp_path):
    from test_report import walk

    from stealthsim.trajectory import Trajectory, save_trajectories

    a = walk("[/]x\x1b[31mRED\x07")
    b = walk("[bold]b")
    other = Trajectory("[/]lv\x1b[2J", "qcon", a.success, a.points, a.actions, a.reason)
    path = tmp_path / "runs.json"
    save_trajectories(path, [a, b, other])
    return path


def _shows_plain(text: str) -> None:
    assert "\x1b" not in text and "\x07" not in text and "Traceback" not in text
    assert "\\x1b" in text


@pytest.mark.parametrize("many", [False, True])
def test_stats_prints_markup_and_escapes_in_names_as_text(cli, levels, hostile_runs, many):
    files = [hostile_runs] * (3 if many else 1)  # > 6 runs: one column per method
    result = cli("stats", *files, "-l", levels / "a.yaml")
    assert result.code == 0, result.stderr
    _shows_plain(result.stdout)
    assert "[/]x\\x1b[31mRED\\x07" in result.stdout and "[bold]b" in result.stdout
    _shows_plain(result.stderr)  # the warning names the other level
    assert "[/]lv\\x1b[2J" in result.stderr


def test_report_prints_markup_and_escapes_in_names_as_text(cli, levels, hostile_runs, tmp_path):
    out = tmp_path / "r[/]"
    result = cli(
        "report", levels / "a.yaml", "--trajectory", hostile_runs, "--out", out,
        "--no-planners", "--no-animation",
    )  # fmt: skip
    assert result.code == 0, result.stderr
    _shows_plain(result.stderr)
    assert "r[/]/index.html" in result.stderr  # the folder's name as given


# -- -o onto a pipe or a device writes into it ---------------------------------------------------
def test_schema_onto_a_fifo_is_read_from_the_fifo(cli, tmp_path):
    import os
    import stat
    import threading

    fifo = tmp_path / "schema.fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    reader.start()
    result = cli("schema", "-o", fifo)
    reader.join(timeout=10)
    assert result.code == 0, result.stderr
    assert json.loads(got[0])["title"]
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and len(list(tmp_path.iterdir())) == 1


def test_batch_onto_dev_null_keeps_it_a_device(cli, levels):
    import os
    import stat

    result = cli("batch", levels, "--methods", "optimal", "-o", "/dev/null", "--junit", "/dev/null")
    assert result.code == 0, result.stderr
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_markdown_tables_show_escapes_in_names_as_text(cli, levels, hostile_runs):
    result = cli("stats", hostile_runs, "-l", levels / "a.yaml", "--format", "markdown")
    assert result.code == 0, result.stderr
    _shows_plain(result.stdout)
