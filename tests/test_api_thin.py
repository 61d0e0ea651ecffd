"""What the thin commands hand to the library (issue 19): the picture's name, compare's rows."""

from __future__ import annotations

from pathlib import Path

import pytest

from stealthsim.api.comparison import table_rows
from stealthsim.api.pictures import check_picture_options, picture_target
from stealthsim.errors import StealthsimError


def test_picture_options_are_normalised_or_refused_in_one_line() -> None:
    assert check_picture_options(".SVG", None, 150) == "svg"
    assert check_picture_options(None, 0, 20) is None
    with pytest.raises(StealthsimError, match=r"--format must be png, svg or pdf, not 'gif'"):
        check_picture_options("gif", None, 150)
    with pytest.raises(StealthsimError, match=r"--t must be a step >= 0, got -1"):
        check_picture_options(None, -1, 150)
    with pytest.raises(StealthsimError, match=r"--dpi must be within 20..1200, got 19"):
        check_picture_options(None, None, 19)


def test_the_picture_is_named_from_the_level_the_option_or_not_at_all() -> None:
    assert picture_target(None, None, "vault", None) == Path("vault.png")
    assert picture_target(None, None, "vault", "pdf") == Path("vault.pdf")
    assert picture_target(None, Path("film.gif"), "vault", None) is None  # only the film
    assert picture_target(Path("out/plan"), None, "vault", "svg") == Path("out/plan.svg")
    assert picture_target(Path("plan.PNG"), None, "vault", None) == Path("plan.PNG")
    with pytest.raises(StealthsimError, match=r"plan.png: the name says .png but --format is svg"):
        picture_target(Path("plan.png"), None, "vault", "svg")
    with pytest.raises(StealthsimError, match=r"plan.jpg: pictures are .png, .svg or .pdf"):
        picture_target(Path("plan.jpg"), None, "vault", None)


def test_compare_rows_keep_the_method_order_and_show_intervals_over_seeds() -> None:
    methods = {
        "optimal": {"runs": 1, "success_rate": 1.0, "mean_steps_success": 12.0},
        "rrt": {"runs": 10, "success_rate": 0.5, "steps_are": "arrival time: ...", "seconds": 2.5},
        "qcon": {
            "runs": 20,
            "success_rate": 0.75,
            "success": {
                "success_rate": 0.75,
                "interval": [0.5, 0.9],
                "single_seed": False,
                "seeds": 2,
            },
        },
    }
    rows = table_rows(methods)
    assert [r["method"] for r in rows] == ["optimal", "rrt", "qcon"]
    assert [r["success"] for r in rows] == ["100%", "50%", "75% [50–90%] 2 seeds"]
    assert [r["steps_are"] for r in rows] == ["steps walked", "arrival time", "steps walked"]
    assert rows[1]["seconds"] == 2.5 and rows[0]["seconds"] == 0.0
    assert rows[0]["mean_steps_success"] == 12.0 and rows[1]["mean_steps_success"] is None
