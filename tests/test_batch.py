"""`stealthsim batch`: validation first, expectations, exit codes, JUnit, JSON, workers, cache."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import REPO

from stealthsim.batch import (
    InProcessExecutor,
    MethodOptions,
    ResultCache,
    evaluate_expect,
    load_levels,
    parse_methods,
    plan_jobs,
    run_batch,
)
from stealthsim.errors import StealthsimError

# A 12 x 5 room: a guard paces the top row and sees one row below it; the middle row is safe, so
# the exact search walks straight east in 9 steps.
ROOM = """\
version: 1
name: {name}
size: [12, 5]
horizon: 80
start: {{at: [1.5, 2.5], heading: east}}
goal: {{at: [{goal_x}, 2.5], radius: 0.5}}
guards:
  - path: [[1.5, 4.5], [10.5, 4.5]]
    speed: 0.5
    mode: pingpong
    range: 1.5
expect:
{expect}
"""
PASSING = {"solvable": "true", "optimal_steps": "{min: 5, max: 30}", "rrt_success": "{min: 0.5}"}
# Line 7 is the unknown key.
INVALID = """\
version: 1
size: [12, 5]
start: {at: [1.5, 2.5]}
goal: {at: [10.5, 2.5]}
guards:
  - path: [[1.5, 4.5], [5.5, 4.5]]
    sped: 2
"""
OPTIONS = MethodOptions(runs=4, rrt_iterations=400)


def room(name: str, goal_x: float = 10.5, **expect: str) -> str:
    lines = "\n".join(f"  {k}: {v}" for k, v in expect.items())
    return ROOM.format(name=name, goal_x=goal_x, expect=lines)


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    """levels/: a passing level, a level whose difficulty band fails, an invalid file."""
    root = tmp_path / "levels"
    (root / "sub").mkdir(parents=True)
    (root / "easy.yaml").write_text(room("easy", **PASSING))
    (root / "sub" / "hard.yaml").write_text(
        room("hard", solvable="true", optimal_steps="{min: 20, max: 40}")
    )
    (root / "broken.yaml").write_text(INVALID)
    return root


def test_expect_evaluation_bounds_and_skips():
    result = {
        "level": "x",
        "file": "x.yaml",
        "solvable": False,
        "optimal_steps": None,
        "rrt_success": 0.5,
        "agent_success": None,
        "methods": {"optimal": {}, "rrt": {}},
    }
    expect = {
        "solvable": True,
        "optimal_steps": {"max": 10},
        "rrt_success": {"min": 0.5},
        "agent_success": {"min": 0.6},
    }
    v = {x.name: x for x in evaluate_expect(expect, result)}
    assert v["solvable"].status == "fail" and v["solvable"].message == (
        "solvable = false, expected true"
    )
    assert v["optimal_steps"].status == "fail" and "unsolvable" in v["optimal_steps"].message
    assert v["rrt_success"].status == "pass"  # the bound is inclusive
    assert v["agent_success"].status == "skip" and "--model" in v["agent_success"].message


def test_methods_and_options_are_checked():
    assert parse_methods("auto") == ("optimal", "rrt")
    assert parse_methods("auto", has_model=True) == ("optimal", "rrt", "qcon")
    assert parse_methods("rrt,optimal") == ("optimal", "rrt")
    with pytest.raises(StealthsimError, match="unknown method 'rr'"):
        parse_methods("optimal,rr")
    with pytest.raises(StealthsimError, match="needs --model"):
        parse_methods("qcon")
    with pytest.raises(StealthsimError, match="--runs"):
        MethodOptions(runs=0).validate()


def test_cache_recomputes_only_the_edited_level(folder, tmp_path):
    (folder / "broken.yaml").unlink()
    cache = ResultCache(tmp_path / "cache")
    methods = ("optimal", "rrt")

    def batch():
        specs, _, _ = load_levels([folder])
        return run_batch(specs, methods, OPTIONS, InProcessExecutor(), cache=cache)

    first = batch()
    assert first.stats.total == 10 and len(first.stats.run) == 10 and first.stats.cached == 0

    # only the expectation changes: nothing runs again, the verdict does
    easy = folder / "easy.yaml"
    easy.write_text(easy.read_text().replace("{min: 5, max: 30}", "{min: 5, max: 8}"))
    again = batch()
    assert again.stats.cached == 10 and not again.stats.run
    assert [v.status for v in again.failures] == ["fail", "fail"]

    # the level itself changes: only its jobs run
    hard = folder / "sub" / "hard.yaml"
    hard.write_text(room("hard", goal_x=8.5, solvable="true", optimal_steps="{min: 5, max: 9}"))
    third = batch()
    assert {job.level.label for job in third.stats.run} == {"sub/hard.yaml"}
    assert len(third.stats.run) == 5 and third.stats.cached == 5
    assert third.levels[1]["optimal_steps"] == 7
    assert third.levels[0] == again.levels[0]

    # the same options with another RRT budget are other jobs
    specs, _, _ = load_levels([folder])
    more = MethodOptions(runs=4, rrt_iterations=401)
    assert {j.key for j in plan_jobs(specs, methods, more)} != {
        j.key for j in plan_jobs(specs, methods, OPTIONS)
    }


def test_corrupt_cache_entry_is_a_miss(tmp_path):
    cache = ResultCache(tmp_path)
    key = "ab" * 32
    cache.path(key).parent.mkdir(parents=True)
    cache.path(key).write_text("{not json")
    assert cache.get(key) is None
    cache.put(key, {"method": "optimal"})
    assert cache.get(key) == {"method": "optimal"}


def test_safe_phases_expectation():
    result = {
        "level": "x",
        "file": "x.yaml",
        "solvable": True,
        "optimal_steps": 9,
        "safe_phase_share": 0.3,
        "rrt_success": None,
        "agent_success": None,
        "methods": {"optimal": {}},
    }
    (v,) = evaluate_expect({"safe_phases": {"min": 0.5}}, result, {"safe_phases": 12})
    assert (v.status, v.measured, v.line) == ("fail", 0.3, 12)
    assert v.message == "safe_phases = 0.3, expected >= 0.5"
    (v,) = evaluate_expect({"safe_phases": {"max": 0.3}}, result)
    assert v.status == "pass"  # bounds are inclusive
    (v,) = evaluate_expect({"safe_phases": {"min": 0.5}}, {**result, "methods": {}})
    assert v.status == "skip"


def test_results_from_other_stealthsim_code_are_used_but_not_cached(tmp_path):
    from stealthsim.batch import run_job, run_jobs

    class OtherCode(InProcessExecutor):
        def imap(self, fn, items):
            for i, item in enumerate(items):
                yield i, {**run_job(item), "code": "another build"}

    (tmp_path / "easy.yaml").write_text(room("easy", **PASSING))
    specs, _, _ = load_levels([tmp_path / "easy.yaml"])
    jobs = plan_jobs(specs, ("optimal",), OPTIONS)
    cache = ResultCache(tmp_path / "cache")
    results, stats = run_jobs(jobs, OtherCode(), cache)
    assert results[0]["optimal_steps"] == 9 and "code" not in results[0]
    assert stats.foreign == 1 and cache.get(jobs[0].key) is None
    results, stats = run_jobs(jobs, InProcessExecutor(), cache)
    assert stats.foreign == 0 and cache.get(jobs[0].key) == results[0]


def test_the_expectations_table_is_the_schema_and_the_docs():
    from pydantic import ValidationError

    from stealthsim.batch import EXPECTATIONS, expectations_markdown
    from stealthsim.level.schema import Expect

    assert {e.name for e in EXPECTATIONS} == set(Expect.model_fields)
    for e in EXPECTATIONS:
        if e.comparison == "equals":
            assert Expect.model_validate({e.name: True}).model_dump()[e.name] is True
            with pytest.raises(ValidationError):
                Expect.model_validate({e.name: {"min": 1}})
        else:
            assert e.comparison == "within"
            Expect.model_validate({e.name: {"min": 0.5}})
            with pytest.raises(ValidationError):
                Expect.model_validate({e.name: True})
            # a share's bound outside 0..1 is refused, any other bound is not
            if e.share:
                with pytest.raises(ValidationError, match="within 0..1"):
                    Expect.model_validate({e.name: {"min": 1.5}})
            else:
                Expect.model_validate({e.name: {"min": 1.5}})
    doc = (REPO / "docs" / "batch.md").read_text(encoding="utf-8")
    start = "<!-- expectations: generated from stealthsim.batch.EXPECTATIONS -->\n"
    body = doc.split(start, 1)[1].split("<!-- /expectations -->", 1)[0]
    assert body == expectations_markdown(), (
        "docs/batch.md's table of expect keys is stale; paste stealthsim.batch."
        "expectations_markdown() between its markers"
    )


def test_every_expectation_key_is_checked_against_its_figure():
    from stealthsim.batch import EXPECTATIONS

    result = {
        "level": "x",
        "file": "x.yaml",
        "methods": {e.method: {} for e in EXPECTATIONS},
        **{e.measured: (True if e.comparison == "equals" else 0.5) for e in EXPECTATIONS},
    }
    expect = {e.name: True if e.comparison == "equals" else {"min": 0.6} for e in EXPECTATIONS}
    verdicts = evaluate_expect(expect, result)
    assert [v.name for v in verdicts] == [e.name for e in EXPECTATIONS]
    assert [v.status for v in verdicts] == [
        "pass" if e.comparison == "equals" else "fail" for e in EXPECTATIONS
    ]
    assert [v.measured for v in verdicts] == [result[e.measured] for e in EXPECTATIONS]


def test_the_first_time_player_plays_once_per_level_for_every_qcon_model(tmp_path, monkeypatch):
    from dataclasses import replace

    from conftest import TINY_HALL

    import stealthsim
    from stealthsim import methods
    from stealthsim.agent import firsttime
    from stealthsim.api.batches import batch_methods

    root = tmp_path / "levels"
    root.mkdir()
    (root / "a.yaml").write_text(TINY_HALL)
    (root / "b.yaml").write_text(TINY_HALL.replace("tiny-hall", "b").replace("0.25", "0.5"))
    specs, problems, _ = load_levels([root])
    assert not problems
    chosen, options, blobs = batch_methods("optimal,qcon", None, 4, None)
    assert len(blobs) == 2  # the shipped model's two seeds: two jobs per level
    played = []
    real = firsttime.firsttime_runs

    def counted(world, *args, **kwargs):
        played.append(world.name)
        return real(world, *args, **kwargs)

    monkeypatch.setattr(firsttime, "firsttime_runs", counted)
    jobs = plan_jobs(specs, chosen, options, blobs)
    assert [(j.method, j.seed, j.shared) for j in jobs[:4]] == [
        ("optimal", None, False), ("qcon", None, True), ("qcon", 0, False), ("qcon", 1, False)
    ]  # fmt: skip
    assert jobs[1].describe() == "a.yaml qcon: first-time player"
    cache = ResultCache(tmp_path / "cache")
    report = run_batch(specs, chosen, options, InProcessExecutor(), cache=cache, model=blobs)
    assert sorted(played) == ["b", "tiny-hall"]  # once per level, not once per model
    # the verdict is the one a single QCON run (the player at the same phases) gives
    for spec, level in zip(specs, report.levels, strict=True):
        world = stealthsim.load_level(spec.file)
        alone = methods.solve("qcon", world, methods.QconOptions(runs=4)).facts
        row = level["methods"]["qcon"]
        assert row["verdict"] == alone["verdict"]
        assert [row[k] for k in ("entry_safe", "fair", "player_unfair")] == [
            alone[k] for k in ("entry_safe", "fair", "player_unfair")
        ]
    # the shared job is cached too, and does not depend on what only the models' jobs read
    played.clear()
    again = run_batch(
        specs, chosen, replace(options, converged=(True, False)), InProcessExecutor(),
        cache=cache, model=blobs,
    )  # fmt: skip
    assert played == [] and {j.method for j in again.stats.run} == {"qcon"}
    assert not any(j.shared for j in again.stats.run)  # only the model jobs ran again
    assert again.levels[0]["methods"]["qcon"]["converged"] == [True, False]
