"""``stealthsim batch --scheduler``: the Dask executor from the command line."""

from __future__ import annotations

import json
from pathlib import Path

import test_dask

levels = test_dask.levels  # the fixture, shared with the library tests


def test_cli_scheduler_local(levels, tmp_path, cli, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = [
        "batch", str(levels), "--runs", "2", "--rrt-iterations", "400", "--no-cache",
        "--scheduler", "local", "--workers", "1", "-o", "r.json",
    ]  # fmt: skip
    code, _, err = cli(*argv)
    assert code == 0, err
    assert "Dask local cluster, 1 workers" in err
    doc = json.loads(Path("r.json").read_text())
    assert [lv["level"] for lv in doc["levels"]] == ["far", "near"]
    assert all(lv["methods"]["rrt"]["runs"] == 2 for lv in doc["levels"])
