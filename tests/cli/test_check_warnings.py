"""``stealthsim check`` warnings about design mistakes: each on its line, never a failure.

Each case is a tiny hand-made level; the warning must name the right thing on the most useful
line. ``--strict`` turns warnings (not notes) into errors, exit code 2.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import REPO
from test_compile_warnings import BASE, CASES, WALL


def check(cli, *args: object) -> tuple[int, str]:
    """``stealthsim check ARGS``: exit code, then its findings (stdout) and ok lines (stderr).

    Asserts that the findings are on stdout, as a linter's, and only the ok lines on stderr.
    """
    code, out, err = cli("check", *args)
    assert "Traceback" not in err
    assert all(line.startswith("ok ") for line in err.splitlines()), err
    assert not any(line.startswith("ok ") for line in out.splitlines()), out
    return code, out + err


def warnings_of(cli, path: Path) -> list[str]:
    """The check's lines that are not ``ok`` lines, after asserting that it passed."""
    code, err = check(cli, path)
    assert code == 0, err  # a warning never fails the check
    return [line for line in err.splitlines() if not line.startswith("ok ")]


@pytest.mark.parametrize(("text", "expected"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_each_warning_on_its_line(write_level, cli, text, expected):
    path = write_level(text)
    assert warnings_of(cli, path) == [f"{path}:{line}" for line in expected]


def test_a_path_that_only_grazes_a_wall_corner_is_no_warning(write_level, cli):
    # through the wall's top-right corner (5, 6) diagonally: free cells on both sides of it
    path = write_level(BASE + WALL + "guards:\n  - path: [[3.5, 7.5], [6.5, 4.5]]\n    range: 2\n")
    assert [line for line in warnings_of(cli, path) if "warning" in line] == []
    # one step lower and it cuts through the wall's top
    path = write_level(BASE + WALL + "guards:\n  - path: [[3.5, 6.5], [6.5, 3.5]]\n    range: 2\n")
    assert [line for line in warnings_of(cli, path) if "warning" in line] == [
        f"{path}:10: warning: guards[0] walks through a wall between waypoint 0 [3.5, 6.5] and "
        "waypoint 1 [6.5, 3.5], entering it at [4.00, 6.00]"
    ]


def test_warnings_come_in_line_order(write_level, cli):
    # the camera warning (line 10) and the waypoint warning (line 14), in file order
    path = write_level(
        BASE + WALL + "cameras:\n  - at: [4.5, 2.5]\n    heading: 0\n"
        "guards:\n  - path: [[4.5, 1.5]]\n    heading: 0\n"
    )
    lines = warnings_of(cli, path)
    assert [line.split(":")[-3] for line in lines] == ["10", "13"]


def test_strict_makes_warnings_errors(write_level, cli):
    warned = write_level(CASES[3][1], name="warned.yaml")
    clean = write_level(CASES[-1][1], name="clean.yaml")
    code, err = check(cli, "--strict", warned, clean)
    assert code == 2
    lines = err.splitlines()
    assert f"{warned}:10: warning: cameras[0] at [4.5, 2.5] is inside a wall cell" in lines
    assert not any(line.startswith(f"ok {warned}") for line in lines)  # not ok when strict
    assert any(line.startswith(f"ok {clean}") for line in lines)
    code, err = check(cli, "--strict", "--quiet", clean)
    assert code == 0 and err == ""


def test_strict_counts_the_horizon_warning_too(write_level, cli):
    slow = "guards:\n  - path: [[1.5, 5.5], [8.5, 5.5]]\n    speed: 0.5\n    mode: pingpong\n"
    path = write_level(BASE.replace("24", "20") + slow)
    code, err = check(cli, "--strict", path)
    assert code == 2 and err.splitlines() == [
        f"{path}:4: warning: horizon 20 is shorter than the enemies' common period 28 steps; "
        "compiled to 28 steps so that every step is exact"
    ]


def test_shipped_levels_are_warning_free_even_strict(cli):
    code, err = check(cli, "--strict", "--quiet", REPO / "levels")
    assert code == 0 and err == "", err
