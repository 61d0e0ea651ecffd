"""The output options mean one thing in every command: a walk over every command's parameters,
and what --format prints."""

from __future__ import annotations

import csv
import io
import json
from enum import Enum
from typing import Any

import pytest
import typer.main

from stealthsim.cli.app import app
from stealthsim.cli.options import Column, Format, emit, resolve_format
from stealthsim.errors import StealthsimError

#: The commands that print a results table.
TABLE_COMMANDS = {
    "solve",
    "compare",
    "stats",
    "batch",
    "sweep",
    "bench",
    "reproduce",
    "simulate",
    "train",
}


def _commands() -> dict[str, Any]:
    return dict(typer.main.get_command(app).commands)


def _params() -> list[tuple[str, Any]]:
    """Every option of every command (arguments have no ``--`` names)."""
    return [
        (name, p)
        for name, command in _commands().items()
        for p in command.params
        if any(o.startswith("-") for o in p.opts)
    ]


def _annotation(p: Any) -> Any:
    return p.type_descriptor.annotation


def _info(p: Any) -> Any:
    return p.type_descriptor.parameter_info


def _is_file(p: Any) -> bool:
    return _annotation(p).__name__ == "Path" and not _info(p).dir_okay


def _is_folder(p: Any) -> bool:
    return _annotation(p).__name__ == "Path" and not _info(p).file_okay


def test_the_table_commands_exist():
    assert TABLE_COMMANDS <= set(_commands())


@pytest.mark.parametrize("name", sorted(TABLE_COMMANDS))
def test_every_table_command_has_format_and_json(name):
    options = {o: p for p in _commands()[name].params for o in p.opts}
    choices = _annotation(options["--format"])
    assert issubclass(choices, Enum)
    assert [c.value for c in choices] == ["table", "csv", "json", "markdown"]
    assert options["--json"].is_flag


def test_json_is_a_flag_wherever_it_is():
    found = [(name, p) for name, p in _params() if "--json" in p.opts]
    assert {name for name, _ in found} >= TABLE_COMMANDS
    for name, p in found:
        assert p.is_flag and p.is_bool_flag and _annotation(p) is bool, name
        assert p.opts == ["--json"] and not p.secondary_opts, name


def test_short_o_is_only_ever_output_and_a_file():
    found = [(name, p) for name, p in _params() if "-o" in p.opts]
    assert found  # render, compile, schema, batch, bench at least
    for name, p in found:
        assert sorted(p.opts) == ["--output", "-o"], name
        assert _is_file(p), name
    for name, p in _params():
        if "--output" in p.opts:
            assert "-o" in p.opts, name


def test_out_is_a_folder_without_a_short_form():
    found = [(name, p) for name, p in _params() if "--out" in p.opts]
    assert {"compare", "train", "simulate", "generate", "sweep", "report"} <= {n for n, _ in found}
    for name, p in found:
        assert p.opts == ["--out"] and not p.secondary_opts, name
        assert _is_folder(p), name


def test_json_is_shorthand_for_format_json():
    assert resolve_format(None, False) is Format.table
    assert resolve_format(None, True) is Format.json
    assert resolve_format("json", True) is Format.json
    assert resolve_format(Format.markdown, False) is Format.markdown
    with pytest.raises(StealthsimError, match="--json means --format json"):
        resolve_format("csv", True)


ROWS = [
    {"name": "a|b", "n": 1, "x": 0.123456, "ok": True, "note": None},
    {"name": "c", "n": 2, "x": None, "ok": False, "note": "two\nlines"},
]
COLUMNS = [
    Column("name", "name", justify="left"),
    Column("n", "count"),
    Column("x", "x (all)"),
    Column("ok", "ok"),
    Column("note", "note", justify="left"),
]


def test_emit_csv_is_one_header_and_one_row_per_result(capsys):
    emit(ROWS, COLUMNS, Format.csv)
    got = list(csv.reader(io.StringIO(capsys.readouterr().out)))
    assert got == [
        ["name", "n", "x", "ok", "note"],
        ["a|b", "1", "0.123456", "true", ""],
        ["c", "2", "", "false", "two\nlines"],
    ]


def test_emit_markdown_is_a_github_table(capsys):
    emit(ROWS, COLUMNS, Format.markdown, title="T", caption="means over every run")
    lines = capsys.readouterr().out.splitlines()
    assert lines[:4] == [
        "**T**",
        "",
        "| name | count | x (all) | ok | note |",
        "| --- | ---: | ---: | ---: | --- |",  # the one markdown writer, stealthsim.tables
    ]
    assert lines[4] == "| a\\|b | 1 | 0.123 | yes | - |"
    assert lines[5] == "| c | 2 | - | no | two<br>lines |"
    assert lines[-1] == "_means over every run_"


def test_emit_json_prints_the_document(capsys):
    emit(ROWS, COLUMNS, Format.json, document={"rows": 2})
    assert json.loads(capsys.readouterr().out) == {"rows": 2}
    emit([{"a": 1}, {"a": 2}], [], Format.json, json_lines=True)
    assert [json.loads(line) for line in capsys.readouterr().out.splitlines()] == [
        {"a": 1},
        {"a": 2},
    ]


def test_emit_table_goes_to_stdout_at_full_width(capsys):
    long = {"name": "x" * 300, "n": 3, "x": 0.00212345, "ok": True, "note": None}
    emit([long], COLUMNS, Format.table)
    out, err = capsys.readouterr()
    assert "x" * 300 in out and "0.00212" in out and "…" not in out
    assert err == ""


@pytest.fixture
def two_levels(write_level):
    text = """
    version: 1
    name: {name}
    size: [6, 1]
    horizon: 20
    start: {{at: [0.5, 0.5], heading: east}}
    goal: {{at: [5.5, 0.5], radius: 0}}
    """
    return [write_level(text.format(name=n), f"{n}.yaml") for n in ("one", "two")]


@pytest.mark.parametrize("fmt", ["table", "csv", "json", "markdown"])
def test_solve_prints_every_format_on_stdout(two_levels, fmt, cli):
    code, out, _ = cli("solve", *two_levels, "--format", fmt)
    assert code == 0
    if fmt == "csv":
        rows = list(csv.DictReader(io.StringIO(out)))
        assert [r["level"] for r in rows] == ["one", "two"]
        assert rows[0]["optimal_steps"] == "5" and rows[0]["turns"] == "0"
    elif fmt == "json":
        docs = json.loads(out)  # one document
        assert [d["level"] for d in docs] == ["one", "two"] and docs[0]["optimal_steps"] == 5
    elif fmt == "markdown":
        assert out.splitlines()[2].startswith("| level | solvable | optimal steps |")
        assert "| one | yes | 5 |" in out
    else:
        assert "optimal steps" in out and "one" in out and "two" in out


def test_json_with_another_format_is_one_line_exit_2(two_levels, cli):
    code, _, err = cli("solve", two_levels[0], "--json", "--format", "csv")
    assert code == 2
    assert err.strip().count("\n") == 0


def test_solve_over_a_folder_names_every_broken_file_and_writes_nothing(two_levels, cli, tmp_path):
    folder = two_levels[0].parent
    (folder / "m.yaml").write_text("version: 1\nname: m\nsize: ['10', 8]\n")
    (folder / "z.yaml").write_text(two_levels[0].read_text().replace("horizon: 20", "horizon: -5"))
    out = tmp_path / "solved"
    code, _, err = cli("solve", folder, "--out", out)
    assert code == 2 and "Traceback" not in err
    named = {line.split(":")[0] for line in err.strip().splitlines()}
    assert named == {str(folder / "m.yaml"), str(folder / "z.yaml")}  # both, not the first only
    assert not out.exists()  # one.yaml and two.yaml were not solved into it
