"""Progress of a training on stderr: plain lines with an ETA when stderr is not a terminal."""

from __future__ import annotations

import io
import json
import re

from rich.console import Console

from stealthsim.cli import progress
from stealthsim.cli.progress import FORGIVEN_NOTE, PlainProgress

TINY = """\
version: 1
name: tiny
size: [8, 3]
horizon: 40
start: {at: [0.5, 1.5], heading: east}
goal: {at: [7.5, 1.5], radius: 0.5}
"""


def test_plain_progress_prints_epochs_done_of_total_and_the_time_left(monkeypatch):
    clock = iter([0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    monkeypatch.setattr(progress.time, "monotonic", lambda: next(clock))
    buf = io.StringIO()
    with PlainProgress(Console(file=buf, width=200), every=0.5) as bar:
        task = bar.add_task("seed 0", total=100, completed=0, reached=0.0)
        bar.update(task, completed=10, reached=0.5)  # the first report (after start-up)
        bar.update(task, completed=30, reached=0.75)  # 20 epochs a second: 70 left, 3.5 s
        bar.update(task, completed=100, reached=1.0)
    lines = buf.getvalue().splitlines()
    assert lines[-2] == (
        "seed 0: epoch 30/100, reached 75% (failures forgiven), 0:02 elapsed, about 0:04 left"
    )
    assert lines[-1].startswith("seed 0: epoch 100/100") and lines[-1].endswith("done")


def test_plain_progress_ends_at_the_epochs_that_ran_when_practice_stopped_early():
    buf = io.StringIO()
    with PlainProgress(Console(file=buf, width=200), every=1000.0) as bar:
        task = bar.add_task("seed 0", total=600, completed=0, reached=0.0)
        bar.update(task, completed=10, reached=0.0)
        bar.update(task, total=10, completed=10)  # seed_done: it stopped at its first check
    last = buf.getvalue().splitlines()[-1]
    assert last.startswith("seed 0: epoch 10/10") and last.endswith("done")


def test_train_outside_a_terminal_writes_plain_lines_and_explains_forgiven(tmp_path, cli):
    level = tmp_path / "tiny.yaml"
    level.write_text(TINY)
    out = tmp_path / "run"
    code, _, err = cli("train", level, "--seeds", "1", "--epochs", "20", "--out", out)
    assert code == 0, err
    assert FORGIVEN_NOTE in err.replace("\n", " ")
    # the bar ends at the epochs that ran (practice stops once every safe phase gets through)
    ran = json.loads((out / "summary.json").read_text())["epochs_run"][-1]
    assert ran <= 20
    line = rf"^train: epoch {ran}/{ran}, reached \d+% \(failures forgiven\), .*done$"
    assert re.search(line, err, re.M)
    assert "…" not in err  # nothing squeezed to "0:0…"
