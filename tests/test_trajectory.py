"""The shared trajectory record: what is not one is a one-line StealthsimError when read."""

from __future__ import annotations

import json

import numpy as np
import pytest

from stealthsim.errors import StealthsimError
from stealthsim.trajectory import Trajectory, load_trajectories

GOOD = {
    "level": "tiny",
    "method": "qcon",
    "success": True,
    "points": [[0, 0.5, 0.5], [1, 1.5, 0.5]],
    "actions": ["forward"],
}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"actions": [7]}, "action index outside 0..3"),  # once an IndexError on saving
        ({"actions": ["jump"]}, "'actions' must be a list"),
        ({"actions": "stay"}, "'actions' must be a list"),
        ({"actions": ["stay", "stay"]}, "2 actions for 2 points"),
        ({"success": "no"}, "'success' must be true or false"),  # "no" was read as true
        ({"points": [[[0, 0.5, 0.5]]]}, "'points' must be"),
        ({"points": [[0, 0.5]]}, "'points' must be"),
        ({"points": [[0, "a", 0.5]]}, "'points' must be"),
        ({"points": None}, "'points' must be"),
    ],
)
def test_bad_records_are_user_errors(change, message):
    data = {**GOOD, **change}
    with pytest.raises(StealthsimError, match=message):
        Trajectory.from_dict(data, "runs.json")


def test_missing_keys_are_named(tmp_path):
    path = tmp_path / "runs.json"
    path.write_text(json.dumps([GOOD, {"level": "tiny"}]))
    with pytest.raises(StealthsimError, match="no 'method', 'success', 'points'"):
        load_trajectories(path)


def test_a_record_survives_a_round_trip(tmp_path):
    back = Trajectory.from_dict(GOOD)
    back.save(tmp_path / "t.json")
    assert load_trajectories(tmp_path / "t.json")[0].to_dict() == {
        **GOOD,
        "steps": 1,
        "reason": "goal",
    }


def test_compare_json_is_a_trajectory_file(tmp_path):
    from stealthsim.io import write_json
    from stealthsim.trajectory import load_trajectories

    one = Trajectory("l", "optimal", True, np.array([[0, 0.5, 0.5], [1, 1.5, 0.5]]), [1])
    two = Trajectory("l", "rrt", False, np.array([[0, 0.5, 0.5], [3, 0.9, 0.5]]), None, "timeout")
    report = {
        "level": "l",
        "methods": {
            "optimal": {"runs": 1, "trajectories": [{**one.to_dict(), "metrics": {"steps": 1}}]},
            "rrt": {"runs": 1, "trajectories": [two.to_dict()]},
        },
    }
    write_json(tmp_path / "compare.json", report)
    got = load_trajectories(tmp_path / "compare.json")
    assert [(t.method, t.success, t.reason) for t in got] == [
        ("optimal", True, "goal"),
        ("rrt", False, "timeout"),
    ]
    assert got[1].points.tolist() == two.points.tolist()
    write_json(tmp_path / "other.json", {"methods": {"x": {"runs": 1}}})
    with pytest.raises(StealthsimError, match="not a stealthsim trajectory"):
        load_trajectories(tmp_path / "other.json")
