"""The library's calls write what the commands write (issue 19)."""

from __future__ import annotations

import json
from pathlib import Path

from conftest import FIG6

import stealthsim


def test_compare_without_training_is_what_the_command_writes(tmp_path: Path, cli) -> None:
    result = stealthsim.compare(FIG6, ["optimal", "rrt"], runs=2, rrt={"iterations": 3000})
    assert set(result.summary) == {"optimal", "rrt"}
    assert result.summary["optimal"]["success_rate"] == 1.0
    assert "trajectories" not in result.summary["rrt"]
    assert [t.method for t in result.trajectories["rrt"]] == ["rrt", "rrt"]
    document = result.save(tmp_path / "api", pictures=False)
    code, _, stderr = cli(
        "compare", str(FIG6), "--rrt", "--no-qcon", "--runs", "2", "--iterations", "3000",
        "--no-plot", "--out", str(tmp_path / "cli"),
    )  # fmt: skip
    assert code == 0, stderr
    written = json.loads((tmp_path / "cli" / "compare.json").read_text())
    for doc in (document, written):
        for entry in doc["methods"].values():
            entry.pop("seconds")
    assert document == written
    for method in ("optimal", "rrt"):
        name = f"{method}/trajectories.json"
        assert (tmp_path / "api" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
