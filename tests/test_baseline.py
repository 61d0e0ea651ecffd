"""`stealthsim batch --baseline`: what changed between two batches, noise rules, --fail-on."""

from __future__ import annotations

import textwrap

import pytest
from conftest import REPO

from stealthsim.batch.baseline import (
    FIGURES,
    compare_batches,
    compare_levels,
    fail_on_markdown,
    parse_fail_on,
)
from stealthsim.errors import StealthsimError


def test_fail_on_grammar():
    rules = parse_fail_on(["solvable", "optimal_steps>10%, rrt_success>0.2", "agent_success"])
    assert [str(r) for r in rules] == [
        "solvable", "optimal_steps>10%", "rrt_success>0.2", "agent_success",
    ]  # fmt: skip
    assert (rules[1].threshold, rules[1].percent, rules[2].percent) == (10.0, True, False)
    with pytest.raises(StealthsimError, match="unknown figure 'steps'; known: solvable, "):
        parse_fail_on(["steps>3"])
    with pytest.raises(StealthsimError, match="expected NAME, NAME>X% or NAME>X"):
        parse_fail_on(["optimal_steps<3"])
    with pytest.raises(StealthsimError, match="takes no threshold"):
        parse_fail_on(["solvable>1"])


def _level(**figures):
    """A level summary with the given figures and the methods that measure them."""
    methods = {"optimal": {}, "rrt": {}, "qcon": {}} | figures.pop("methods", {})
    return {"file": "a.yaml", "level": "a", "methods": methods, **figures}


def test_noise_rules_for_shares():
    # RRT: 6/10 against 4/10 overlaps (noise); 10/10 against 1/10 separates
    def rrt(wins, runs=10):
        return _level(rrt_success=wins / runs, methods={"rrt": {"runs": runs, "successes": wins}})

    (change,), _ = compare_levels(rrt(6), rrt(4))
    assert change.beyond_noise is False and "intervals overlap" in change.noise
    assert not parse_fail_on(["rrt_success"])[0].matches(change)
    (change,), _ = compare_levels(rrt(10), rrt(1))
    assert change.beyond_noise is True and "intervals separate" in change.noise
    assert parse_fail_on(["rrt_success>0.5"])[0].matches(change)  # 90 points
    assert not parse_fail_on(["rrt_success>0.95"])[0].matches(change)

    # the agent: its own intervals decide
    def agent(rate, lo, hi):
        return _level(agent_success=rate, agent_interval=[lo, hi])

    (change,), _ = compare_levels(agent(0.7, 0.5, 0.85), agent(0.6, 0.4, 0.75))
    assert change.beyond_noise is False
    (change,), _ = compare_levels(agent(0.9, 0.8, 1.0), agent(0.3, 0.1, 0.5))
    assert change.beyond_noise is True and parse_fail_on(["agent_success"])[0].matches(change)


def test_a_figure_is_compared_only_when_both_batches_measured_it():
    old = _level(agent_success=0.5, agent_interval=[0.3, 0.7])
    new = _level(methods={"qcon": None})
    del new["methods"]["qcon"]
    changes, skipped = compare_levels(old, new)
    assert changes == [] and skipped == ["agent_success"]
    doc = compare_batches({"levels": [old], "methods": ["qcon"]}, {"levels": [new]})
    assert doc.not_compared == {"a.yaml": ["agent_success"]}
    assert doc.notes and "differ in methods" in doc.notes[0]


def test_the_figures_table_is_in_the_docs():
    doc = (REPO / "docs" / "batch.md").read_text(encoding="utf-8")
    start = "<!-- figures: generated from stealthsim.batch.FIGURES -->\n"
    body = doc.split(start, 1)[1].split("<!-- /figures -->", 1)[0]
    assert body == fail_on_markdown()
    assert len(FIGURES) == len(body.strip().splitlines()) - 2


def test_markdown_escapes_pipes():
    from stealthsim.batch.baseline import markdown_table

    text = markdown_table(["a", "b"], [["x|y", ""]])
    assert text == textwrap.dedent(
        """\
        | a | b |
        | --- | --- |
        | x\\|y |   |
        """
    )


@pytest.mark.parametrize(
    ("level", "why"),
    [
        ({"file": "a.yaml", "methods": 5}, "levels[0].methods is 5"),
        ({"file": "a.yaml", "methods": {"optimal": "x"}}, "levels[0].methods.optimal is 'x'"),
        ({"file": "a.yaml", "methods": {}, "solvable": "yes"}, "levels[0].solvable is 'yes'"),
        (
            {"file": "a.yaml", "methods": {"qcon": {}}, "agent_interval": "wide"},
            "levels[0].agent_interval is 'wide'",
        ),
        # NaN, infinity and 400 digits: once a traceback, or "nan%" in the table
        ({"file": "a.yaml", "methods": {}, "optimal_steps": float("nan")}, "optimal_steps is nan"),
        ({"file": "a.yaml", "methods": {}, "rrt_success": float("inf")}, "[0].rrt_success is inf"),
        ({"file": "a.yaml", "methods": {}, "solvable": 10**400}, "levels[0].solvable is 1000"),
        (
            {"file": "a.yaml", "methods": {"qcon": {}}, "agent_interval": [0, float("nan")]},
            "levels[0].agent_interval is [0, nan]",
        ),
    ],
)
def test_a_baseline_of_the_wrong_shape_is_one_line_not_a_type_error_later(level, why):
    from stealthsim.batch.baseline import validate_batch_document

    good = {"file": "a.yaml", "methods": {"optimal": {}}, "solvable": True}
    validate_batch_document({"levels": [good]}, "old.json")
    with pytest.raises(StealthsimError) as info:
        validate_batch_document({"levels": [level]}, "old.json")
    assert str(info.value).startswith("old.json: not a stealthsim batch JSON (")
    assert why in str(info.value)
    assert str(info.value).endswith("; write one with: stealthsim batch LEVELS --json)")


@pytest.mark.parametrize("problems", [5, 1.5, "x", {"a": 1}])
def test_a_baseline_whose_problems_are_no_list_is_one_line(problems):
    from stealthsim.batch.baseline import validate_batch_document

    good = {"file": "a.yaml", "methods": {"optimal": {}}, "solvable": True}
    validate_batch_document({"levels": [good], "problems": []}, "old.json")
    with pytest.raises(StealthsimError, match=r"old.json: .*\(problems is ") as info:
        validate_batch_document({"levels": [good], "problems": problems}, "old.json")  # TypeError
    assert "\n" not in str(info.value)


def test_a_baseline_with_nonsense_run_counts_has_no_interval():
    from stealthsim.batch.baseline import _wilson

    for runs, wins in ((10**400, 1), (3, 5), (3, -1)):  # once an OverflowError, or a bad interval
        assert _wilson({"methods": {"rrt": {"runs": runs, "successes": wins}}}, "rrt") is None
    assert _wilson({"methods": {"rrt": {"runs": 4, "successes": 2}}}, "rrt") is not None


def test_a_change_from_a_figure_too_small_to_divide_by_has_no_relative_change():
    """5e-324 steps before: the ratio is infinite, which JSON cannot hold (--json wrote it)."""
    import json

    (change,), _ = compare_levels(_level(optimal_steps=5e-324), _level(optimal_steps=51))
    assert change.delta == 51.0 and change.relative is None
    json.dumps(change.to_dict(), allow_nan=False)
    assert "inf" not in change.describe()
    (change,), _ = compare_levels(_level(optimal_steps=40), _level(optimal_steps=50))
    assert change.relative == 0.25
