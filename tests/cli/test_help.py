"""Every command's --help, as a new user reads it in an 80-column terminal."""

from __future__ import annotations

import subprocess
import sys

import click
import pytest
import typer.main

from stealthsim.cli.app import app


def _commands() -> list[str]:
    import stealthsim.cli  # noqa: F401 (registers the commands)

    group = typer.main.get_command(app)
    return sorted(group.list_commands(click.Context(group, info_name="stealthsim")))


@pytest.mark.parametrize("command", ["", *_commands()])
def test_help_reads_cleanly_at_80_columns(command, cli, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    code, out, err = cli(*([command] if command else []), "--help")
    assert code == 0, err
    assert "Usage: stealthsim" in out
    assert "``" not in out  # reStructuredText quotes are for the API docs, not the help
    assert "…" not in out  # no example or default cut at the column's edge
    assert max(len(line) for line in out.splitlines()) <= 80


def test_help_into_a_closed_pipe_exits_0():
    """``stealthsim --help | head -1``: the reader stops early, which is no failure."""
    code = "from stealthsim.cli import main; main()"
    proc = subprocess.Popen(
        [sys.executable, "-c", code, "--help"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    proc.stdout.close()  # as `head` does once it has its line
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err.decode()
    assert b"Traceback" not in err and b"Error" not in err
