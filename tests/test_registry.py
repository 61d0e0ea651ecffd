"""The methods registry: a new method is one entry plus its own module, and nothing else.

A toy method, registered here only, flows through batch's jobs, the level summary, the table
columns, the sweep CSV, the JSON and the per-level files without any other module knowing it;
and no module outside the registry (and cli/) dispatches on a method's name.
"""

from __future__ import annotations

import ast
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

from stealthsim import methods
from stealthsim.batch import (
    InProcessExecutor,
    MethodOptions,
    load_levels,
    parse_methods,
    plan_jobs,
    run_batch,
    write_level_outputs,
)
from stealthsim.errors import StealthsimError
from stealthsim.methods import Figure, Method, MethodResult
from stealthsim.trajectory import Trajectory

LEVEL = """\
version: 1
name: hall
size: [12, 5]
horizon: 80
start: {at: [1.5, 2.5], heading: east}
goal: {at: [10.5, 2.5], radius: 0.5}
guards:
  - path: [[1.5, 4.5], [10.5, 4.5]]
    speed: 0.5
    mode: pingpong
    range: 1.5
"""


@dataclass(frozen=True)
class ToyOptions:
    """A toy method's one option."""

    seed: int = 0
    """Even seeds walk to the goal, odd seeds give up at the start."""

    def validate(self) -> None:
        """Nothing to check."""


def _solve_toy(world, options: ToyOptions, rng) -> MethodResult:
    """Walk straight east along the start row, one cell a step (or stand still, odd seeds)."""
    x0, y0 = float(world.start[0]) + 0.5, float(world.start[1]) + 0.5
    reached = options.seed % 2 == 0
    steps = int(world.goal_xy[0] - x0) if reached else 1
    points = np.array([[t, x0 + (t if reached else 0), y0] for t in range(steps + 1)], float)
    trajectory = Trajectory(
        world.name, "toy", reached, points, None, reason="goal" if reached else "timeout"
    )
    trajectory.extra["seed"] = options.seed
    return MethodResult("toy", [trajectory], {"walked": steps})


TOY = Method(
    "toy",
    ToyOptions,
    _solve_toy,
    "walks straight east",
    label="Toy",
    jobs="seeds",
    batch_options=lambda batch, seed, model: ToyOptions(seed=int(seed or 0)),
    job_facts=lambda world, result: {"walked": result.facts["walked"]},
    summary=lambda results, row: {**row, "walked": [r["walked"] for r in results]},
    figures=(Figure("toy_success", ("success_rate",), "Toy success", "share"),),
)


@pytest.fixture
def toy(monkeypatch: pytest.MonkeyPatch) -> Method:
    """The toy method, registered for one test (after the shipped ones, in report order)."""
    monkeypatch.setitem(methods.REGISTRY, "toy", TOY)
    return TOY


@pytest.fixture
def hall(tmp_path: Path) -> Path:
    path = tmp_path / "levels" / "hall.yaml"
    path.parent.mkdir()
    path.write_text(LEVEL)
    return path


def test_a_registered_method_flows_through_batch_summary_columns_and_json(toy, hall, tmp_path):
    assert parse_methods("toy,optimal") == ("optimal", "toy")
    assert "toy" not in parse_methods("auto")  # a new method runs when asked for
    specs, problems, _ = load_levels([hall.parent])
    assert not problems
    options = MethodOptions(runs=3)

    jobs = plan_jobs(specs, ("optimal", "toy"), options)
    assert [(j.method, j.seed) for j in jobs] == [
        ("optimal", None), ("toy", 0), ("toy", 1), ("toy", 2)
    ]  # fmt: skip
    assert jobs[2].describe() == "hall.yaml toy seed 1"
    assert jobs[1].key != jobs[2].key  # each seed its own cache entry

    report = run_batch(specs, ("optimal", "toy"), options, InProcessExecutor())
    level = report.levels[0]
    row = level["methods"]["toy"]
    assert (row["runs"], row["successes"]) == (3, 2)  # seeds 0 and 2 reach the goal
    assert row["success_rate"] == pytest.approx(2 / 3)
    assert row["mean_steps_success"] == 9.0  # the means are over the successful runs
    assert row["reasons"] == {"goal": 2, "timeout": 1}
    assert row["walked"] == [9, 1, 9]  # the entry's own facts and summary
    assert level["toy_success"] == row["success_rate"]  # its level figure, beside the others
    assert level["solvable"] is True and level["rrt_success"] is None

    doc = json.loads(json.dumps(report.to_dict(), allow_nan=False))
    assert doc["methods"] == ["optimal", "toy"]
    assert doc["levels"][0]["toy_success"] == pytest.approx(2 / 3)
    assert "model_sha256" not in doc["options"]  # no method here replays a model

    columns = [(m.name, f.key, f.header) for m, f in methods.table_figures(["optimal", "toy"])]
    assert columns == [
        ("optimal", "solvable", "solvable"),
        ("optimal", "optimal_steps", "optimal steps"),
        ("toy", "toy_success", "Toy success"),
    ]

    written = write_level_outputs(report, tmp_path / "out", pictures=False)
    toy_file = tmp_path / "out" / "hall" / "toy.json"
    assert toy_file in written
    saved = json.loads(toy_file.read_text())
    runs = saved["trajectories"] if isinstance(saved, dict) else saved
    assert [t["seed"] for t in runs] == [0, 1, 2]


def test_a_registered_method_is_a_sweep_column(toy, hall, tmp_path):
    from stealthsim.level.loader import read_source
    from stealthsim.sweep import parse_set, run_sweep, sweep_csv

    source = read_source(hall)
    sets = [parse_set("guards[0].speed=0.5,1.0")]
    result = run_sweep(source, sets, ["toy"], MethodOptions(runs=2), InProcessExecutor())
    header, *rows = sweep_csv(result).splitlines()
    cols = header.split(",")
    assert "toy_success" in cols and "toy_mean_steps_success" in cols
    assert [r.split(",")[cols.index("toy_success")] for r in rows] == ["0.5", "0.5"]
    assert result.rows[0]["toy_success"] == 0.5
    assert json.loads(json.dumps(result.to_dict()))["methods"] == ["toy"]


def test_a_registered_method_adds_to_the_report_and_draws_on_its_picture(
    monkeypatch, hall, tmp_path
):
    import stealthsim
    from stealthsim.report import write_report

    drawn = []
    entry = Method(
        "toy",
        ToyOptions,
        _solve_toy,
        report_row=lambda world, runs: {"walked": sum(r.steps for r in runs)},
        draw_paths=lambda fig, world, row: drawn.append((world.name, row["walked"])),
    )
    monkeypatch.setitem(methods.REGISTRY, "toy", entry)
    world = stealthsim.load_level(hall)
    runs = [t for seed in (0, 1) for t in methods.run("toy", world, ToyOptions(seed=seed))]
    write_report(world, tmp_path / "report", runs, animation=False, dpi=30)
    stats = json.loads((tmp_path / "report" / "stats.json").read_text())
    assert stats["means"]["toy"]["walked"] == 10  # 9 steps to the goal, 1 standing still
    assert stats["means"]["toy"]["runs"] == 2
    assert drawn == [("hall", 10)]  # over the toy's own paths picture, once


def test_a_method_that_needs_a_model_is_refused_without_one(monkeypatch):
    needy = Method("toy", ToyOptions, _solve_toy, needs_model=True, jobs="models")
    monkeypatch.setitem(methods.REGISTRY, "toy", needy)
    with pytest.raises(StealthsimError, match="--methods toy needs --model"):
        parse_methods("toy")
    with pytest.raises(ValueError, match="jobs must be one of level, seeds, models"):
        Method("bad", ToyOptions, _solve_toy, jobs="twice")


def test_the_shipped_entries_declare_what_the_commands_read():
    assert methods.auto_methods(has_model=False) == ("optimal", "rrt")
    assert methods.auto_methods(has_model=True) == ("optimal", "rrt", "qcon")
    assert [m.jobs for m in methods.REGISTRY.values()] == ["level", "seeds", "models", "level"]
    assert methods.get_method("optimal").expects == ("solvable", "optimal_steps", "safe_phases")
    assert methods.get_method("qcon").expects == ("agent_success",)
    assert methods.get_method("firsttime").expects == ("fair_phases",)
    # every expect key checks a figure its method puts in the level summary
    from stealthsim.level.expectations import EXPECTATIONS

    for e in EXPECTATIONS:
        assert e.measured in {f.key for f in methods.get_method(e.method).figures}, e.name
    from stealthsim.batch.baseline import FIGURES

    assert [f.name for f in FIGURES[:6]] == [
        "solvable", "optimal_steps", "safe_phases", "rrt_success", "agent_success", "fair_phases"
    ]  # fmt: skip
    assert FIGURES[6].path == ("methods", "optimal", "mean_danger_success")


#: The method names, and the modules that must never compare them (cli/ moves to the library
#: API and asks the registry; methods.py is the registry).
_NAMES = set(methods.NAMES)


def _name_comparisons(path: Path) -> list[str]:
    """``x == "qcon"``, ``"rrt" in chosen``, ``m.get("qcon")``, ``d["optimal"]`` in one file."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        consts: list[ast.expr] = []
        if isinstance(node, ast.Compare):
            consts = [node.left, *node.comparators]
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", "") in ("get", "index"):
            consts = list(node.args[:1])
        elif isinstance(node, ast.Subscript):
            consts = [node.slice]
        for c in consts:
            if isinstance(c, ast.Constant) and c.value in _NAMES:
                found.append(f"{path.relative_to(REPO)}:{node.lineno}: {c.value!r}")
    return found


def test_no_module_outside_the_registry_dispatches_on_a_method_name():
    package = REPO / "stealthsim"
    files = [
        p
        for p in sorted(package.rglob("*.py"))
        if p != package / "methods.py" and package / "cli" not in p.parents
    ]
    found = [hit for p in files for hit in _name_comparisons(p)]
    assert found == []


def test_a_methods_shared_facts_are_one_job_per_level_merged_into_each_of_its_jobs(
    monkeypatch, hall
):
    computed = []

    def shared(world, batch):
        computed.append(world.name)
        return {"width": int(world.walls.shape[1])}

    entry = Method(
        "toy",
        ToyOptions,
        _solve_toy,
        jobs="seeds",
        batch_options=lambda batch, seed, model: ToyOptions(seed=int(seed or 0)),
        shared=shared,
        shared_doc="the room's width",
        summary=lambda results, row: {**row, "widths": [r["width"] for r in results]},
    )
    monkeypatch.setitem(methods.REGISTRY, "toy", entry)
    specs, _, _ = load_levels([hall.parent])
    options = MethodOptions(runs=3)
    jobs = plan_jobs(specs, ("toy",), options)
    assert [(j.seed, j.shared) for j in jobs] == [(None, True), (0, False), (1, False), (2, False)]
    assert jobs[0].describe() == "hall.yaml toy: the room's width"
    assert len({j.key for j in jobs}) == 4
    report = run_batch(specs, ("toy",), options, InProcessExecutor())
    assert computed == ["hall"]  # once for the level's three jobs
    row = report.levels[0]["methods"]["toy"]
    assert row["widths"] == [12, 12, 12] and row["runs"] == 3  # the shared job runs nothing
