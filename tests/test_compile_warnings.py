"""Compile warnings: the cases `stealthsim check` reports; a warning never stops a compile."""

from __future__ import annotations

import stealthsim

# Six lines every case starts from; what a case appends starts on line 7.
BASE = """\
version: 1
name: tiny
size: [10, 8]
horizon: 24
start: {at: [0.5, 0.5], heading: east}
goal: {at: [9.5, 7.5], radius: 1.0}
"""


# a wall across x = 4 from y = 0 to 6 (lines 7-8): the way round is over the top, y = 6..7
WALL = "walls:\n  - rect: [4, 0, 1, 6]\n"


CASES = [
    (
        "segment-crosses-wall",
        BASE + WALL + "guards:\n  - path:\n      - [1.5, 3.5]\n      - [7.5, 3.5]\n    range: 2\n",
        # lines 9 guards, 10 path, 11 waypoint 0, 12 waypoint 1
        [
            "11: warning: guards[0] walks through a wall between waypoint 0 [1.5, 3.5] and "
            "waypoint 1 [7.5, 3.5], entering it at [4.00, 3.50]"
        ],
    ),
    (
        "loop-closing-segment-crosses-wall",
        BASE + WALL + "guards:\n  - path:\n      - [6.5, 2.5]\n      - [6.5, 6.5]\n"
        "      - [3.5, 6.5]\n    range: 2\n",
        # waypoints on lines 11-13; the loop walks 2 -> 0 straight through the wall
        [
            "13: warning: guards[0] walks through a wall between waypoint 2 [3.5, 6.5] and "
            "waypoint 0 [6.5, 2.5] (the loop walks back to its first waypoint), entering it at "
            "[4.00, 5.83]"
        ],
    ),
    (
        "pingpong-has-no-closing-segment",
        BASE + WALL + "guards:\n  - path:\n      - [6.5, 2.5]\n      - [6.5, 6.5]\n"
        "      - [3.5, 6.5]\n    mode: pingpong\n    range: 2\n",
        [],
    ),
    (
        "camera-in-a-wall",
        BASE + WALL + "cameras:\n  - at: [4.5, 2.5]\n    heading: 0\n",
        ["10: warning: cameras[0] at [4.5, 2.5] is inside a wall cell"],
    ),
    (
        "waypoint-in-a-wall",
        # a waypoint in a wall is said once: not again for the two segments that reach it
        BASE + WALL + "guards:\n  - path:\n      - [1.5, 3.5]\n      - [4.5, 3.5]\n"
        "      - [1.5, 7.5]\n    range: 2\n  - path: [[4.5, 1.5]]\n    heading: 0\n",
        [
            "12: warning: guards[0] waypoint 1 [4.5, 3.5] is inside a wall cell",
            "15: warning: guards[1] waypoint 0 [4.5, 1.5] is inside a wall cell",
        ],
    ),
    (
        "start-walled-in",
        BASE + "walls:\n  - rect: [1, 0, 1, 2]\n  - rect: [0, 1, 1, 1]\n",
        [
            "5: warning: the start [0.5, 0.5] cannot reach the goal area even with no enemies: "
            "walls shut it in with 1 free cell"
        ],
    ),
    (
        "goal-walled-off",
        BASE + "walls:\n  - rect: [7, 5, 3, 1]\n  - rect: [7, 6, 1, 2]\n",
        [
            "6: warning: no free path reaches the goal area from the start, even with no "
            "enemies: walls shut the goal in with 4 free cells"
        ],
    ),
    (
        "clean",
        BASE + WALL + "cameras:\n  - at: [6.5, 1.5]\n    range: 2\n"
        "    sweep: {from: 0, to: 180, period: 20}\n"
        "guards:\n  - path: [[1.5, 6.5], [8.5, 6.5], [8.5, 3.5]]\n    mode: pingpong\n"
        "    range: 2\n",
        [],
    ),
]


def test_a_warning_never_stops_a_compile(write_level):
    path = write_level(CASES[0][1])
    world = stealthsim.load_level(path)
    assert world.walls[3, 4] and world.n_enemies == 1
