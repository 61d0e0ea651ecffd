"""Parameter sweeps: the ``--set`` grammar, the grid of derived levels, the table and the plots.

``--set PATH=VALUES`` names one value of the level file by its YAML keys and list indices
(``guards[0].speed``, ``cameras[1].range``, ``start.at[0]``) and the values it takes, either
``start:stop:count`` (``count`` evenly spaced numbers, both ends included) or a comma list
``a,b,c`` (each item read as a YAML scalar, so ``4``, ``4.5``, ``true`` and ``pingpong`` all
work). Several ``--set`` give their grid product, the first varying slowest. Each point of the grid
is a *derived level*: a deep copy of the file's data with the values put in, validated exactly as
a file is (schema and whole-level checks) with the file's own line map, so a problem still points
at the file's line; every point is validated before anything runs, and a bad path or value is one
line naming the ``--set``. Derived levels keep the file's ``name`` (their trajectories are the
level's), so a point that equals another level, or the file itself, shares its cache entries.

The points run through :func:`stealthsim.batch.run_batch` (same jobs, executors and cache as
``stealthsim batch``); :func:`write_sweep` writes ``sweep.csv``, ``sweep.json`` and, under
``plots/``, each metric against each swept parameter (a line per method, averaged over the other
parameters when there are several) and, for two parameters, a heatmap per metric (a panel per
method). This module computes what the plots show; :mod:`stealthsim.render` draws them
(:func:`~stealthsim.render.render_sweep_lines`, :func:`~stealthsim.render.render_sweep_heatmap`)
and saves them (:func:`~stealthsim.render.save_figure`: atomic, reproducible bytes).
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
import os
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

import stealthsim
from stealthsim import methods as registry
from stealthsim.batch import (
    BatchReport,
    Executor,
    Job,
    LevelSpec,
    MethodOptions,
    ResultCache,
    level_spec,
    run_batch,
)
from stealthsim.errors import LevelError, StealthsimError
from stealthsim.io import write_json, write_text
from stealthsim.level.loader import LevelSource
from stealthsim.tables import csv_text

__all__ = [
    "MAX_POINTS",
    "SWEEP_METRICS",
    "SetSpec",
    "SweepPoint",
    "SweepResult",
    "apply_values",
    "parse_path",
    "parse_set",
    "plan_sweep",
    "plot_sweep",
    "run_sweep",
    "write_sweep",
]

#: Most points one sweep may have (a typo in a count should not queue a million levels).
MAX_POINTS = 10_000
#: What the table, the CSV and the plots show per method, in this order: the success rate and
#: the means over the successful runs (:func:`stealthsim.metrics.summarize_runs`, named so).
SWEEP_METRICS = (
    "success_rate",
    "mean_steps_success",
    "mean_danger_success",
    "mean_danger3_success",
    "mean_danger_seen_success",
    "mean_line_of_sight_success",
    "mean_near_miss_success",
)
_METRIC_LABEL = {
    "success_rate": "success rate (optimal: solvable)",
    "mean_steps_success": "steps to goal (mean over successful runs)",
    "mean_danger_success": "danger (mean over successful runs)",
    "mean_danger3_success": "danger (1/l^3, mean over successful runs)",
    "mean_danger_seen_success": "danger weighted by exposure (mean over successful runs)",
    "mean_line_of_sight_success": "line of sight (mean over successful runs)",
    "mean_near_miss_success": "near miss (mean over successful runs)",
}
_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_-]*")
_INDEX = re.compile(r"\[(\d+)\]")

Loc = tuple[str | int, ...]


# -- the --set grammar ---------------------------------------------------------------------------
@dataclass(frozen=True)
class SetSpec:
    """One ``--set``: the text as given, the path into the level data, the values it takes."""

    text: str
    path: str
    loc: Loc
    values: tuple[Any, ...]


def parse_path(path: str, text: str | None = None) -> Loc:
    """``"guards[0].speed"`` -> ``("guards", 0, "speed")``.

    ``text`` is the whole ``--set`` (for the error message).
    """
    where = f"--set {text or path}"
    loc: list[str | int] = []
    pos = 0
    if not path:
        raise StealthsimError(f"{where}: empty path (expected e.g. guards[0].speed)")
    while pos < len(path):
        if loc and path[pos] == ".":
            pos += 1
        m = _KEY.match(path, pos)
        if m is None:
            raise StealthsimError(
                f"{where}: bad path {path!r} at {path[pos:]!r} "
                "(expected keys and [index]es, e.g. guards[0].speed)"
            )
        loc.append(m.group())
        pos = m.end()
        while (m := _INDEX.match(path, pos)) is not None:
            loc.append(int(m.group(1)))
            pos = m.end()
        if pos < len(path) and path[pos] != ".":
            raise StealthsimError(
                f"{where}: bad path {path!r} at {path[pos:]!r} "
                "(expected keys and [index]es, e.g. guards[0].speed)"
            )
    if loc[0] in ("name", "version", "expect"):
        raise StealthsimError(f"{where}: {loc[0]!r} cannot be swept")
    return tuple(loc)


def parse_set(text: str) -> SetSpec:
    """Parse one ``--set PATH=start:stop:count`` or ``--set PATH=a,b,c``."""
    path, eq, values = text.partition("=")
    path, values = path.strip(), values.strip()
    shown = text if len(text) <= 100 else text[:97] + "..."  # in messages: one readable line
    if not eq or not values:
        raise StealthsimError(
            f"--set {shown}: expected PATH=VALUES, e.g. guards[0].speed=0.25:1.5:6 "
            "or cameras[1].range=4,6,8"
        )
    loc = parse_path(path, shown)
    if ":" in values and "," not in values:
        parsed = _parse_range(values, shown)
    else:
        parsed = tuple(_parse_scalar(item.strip(), shown) for item in values.split(","))
    return SetSpec(text=text, path=path, loc=loc, values=parsed)


def _parse_range(values: str, text: str) -> tuple[Any, ...]:
    parts = [p.strip() for p in values.split(":")]
    if len(parts) != 3:
        raise StealthsimError(f"--set {text}: a range is start:stop:count (three numbers)")
    start = _parse_number(parts[0], text, "start")
    stop = _parse_number(parts[1], text, "stop")
    count = _parse_scalar(parts[2], text)  # a level file's integers: 0x3 is 3, 1_0 is no number
    if isinstance(count, bool) or not isinstance(count, int):
        raise StealthsimError(f"--set {text}: the count must be a whole number, got {parts[2]!r}")
    if not 1 <= count <= MAX_POINTS:
        raise StealthsimError(f"--set {text}: the count must be in 1..{MAX_POINTS}, got {count}")
    if count == 1:
        return (start,)
    step = (stop - start) / (count - 1)
    out = [start + i * step for i in range(count - 1)] + [stop]
    whole = isinstance(start, int) and isinstance(stop, int)
    if whole and all(float(v).is_integer() for v in out):
        return tuple(int(v) for v in out)
    # 12 significant digits: 0.25:1.5:6 gives 0.5, not 0.49999999999999994
    return tuple(float(f"{v:.12g}") for v in out)


def _parse_number(item: str, text: str, what: str) -> int | float:
    value = _parse_scalar(item, text)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StealthsimError(f"--set {text}: the range {what} must be a number, got {item!r}")
    return value


def _parse_scalar(item: str, text: str) -> Any:
    if not item:
        raise StealthsimError(f"--set {text}: empty value in the list")
    from stealthsim.level.loader import yaml_loader

    try:
        value = yaml.load(item, Loader=yaml_loader())  # a level file's numbers (YAML 1.2)
    except (yaml.YAMLError, ValueError, KeyError):  # KeyError: "!!bool maybe"
        value = None
    if value is None or not isinstance(value, (str, int, float, bool)):
        raise StealthsimError(
            f"--set {text}: {item[:40]!r} is not a plain value (a number, true/false or a word)"
        )
    if isinstance(value, int) and abs(value) >= 10**300:  # past printing, and past a float
        raise StealthsimError(f"--set {text}: {item[:40]!r} is too large a number")
    return value


# -- derived levels ------------------------------------------------------------------------------
def apply_values(data: Any, assignments: Sequence[tuple[SetSpec, Any]]) -> Any:
    """A deep copy of level ``data`` with each ``(set, value)`` put at its path.

    A missing mapping key on the way is created (``cameras[0].sweep.period`` on a static camera
    then fails validation with the schema's own message); a list index must exist.
    """
    out = copy.deepcopy(data)
    for spec, value in assignments:
        _put(out, spec, value)
    return out


def _put(data: Any, spec: SetSpec, value: Any) -> None:
    node = data
    loc = spec.loc
    for i, part in enumerate(loc):
        last = i == len(loc) - 1
        here = _describe(loc[:i]) or "the level"
        if isinstance(part, int):
            if not isinstance(node, list):
                raise StealthsimError(f"--set {spec.text}: {here} is not a list")
            if part >= len(node):
                n = len(node)
                raise StealthsimError(
                    f"--set {spec.text}: no {_describe(loc[: i + 1])} "
                    f"({here} has {n} item{'s' if n != 1 else ''})"
                )
        else:
            if not isinstance(node, dict):
                raise StealthsimError(f"--set {spec.text}: {here} is not a mapping")
            if part not in node and not last:
                if isinstance(loc[i + 1], int):
                    raise StealthsimError(
                        f"--set {spec.text}: the level has no {_describe(loc[: i + 1])}"
                    )
                node[part] = {}
        if last:
            node[part] = value
        else:
            node = node[part]


def _describe(loc: Loc) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


@dataclass(frozen=True)
class SweepPoint:
    """One point of the grid: its index, the swept values (by path) and the derived level."""

    index: int
    params: dict[str, Any]
    spec: LevelSpec


def plan_sweep(source: LevelSource, sets: Sequence[SetSpec]) -> list[SweepPoint]:
    """Validate every point of the grid of ``sets`` on ``source``; nothing is compiled or run.

    Each ``--set`` is first checked alone (the other values as in the file), so that a bad value
    is reported against its own ``--set``; then every combination, since values valid one by one
    can still clash (a start moved into a guard's view).

    Raises
    ------
    StealthsimError
        One line naming the ``--set`` (and the point) and the file's problem.
    """
    from stealthsim.world import check_source

    if not sets:
        raise StealthsimError("sweep needs at least one --set PATH=VALUES")
    seen: dict[Loc, SetSpec] = {}
    for s in sets:
        if s.loc in seen:
            raise StealthsimError(f"--set {s.text}: {s.path} is already swept by --set "
                                  f"{seen[s.loc].text}")  # fmt: skip
        seen[s.loc] = s
    n_points = math.prod(len(s.values) for s in sets)
    if n_points > MAX_POINTS:
        raise StealthsimError(
            f"the sweep has {n_points:,} points, more than {MAX_POINTS:,}: use fewer values"
        )

    def derive(assignments: Sequence[tuple[SetSpec, Any]], blame: str) -> Any:
        data = apply_values(source.data, assignments)
        derived = LevelSource(source.path, data, source.lines, _sha(data))
        try:
            return check_source(derived)
        except LevelError as exc:
            more = len(exc.problems) - 1
            extra = f" (and {more} more problem{'s' if more > 1 else ''})" if more else ""
            raise StealthsimError(
                f"{blame} gives an invalid level: {exc.problems[0]}{extra}"
            ) from None

    singles = [
        [derive([(s, v)], f"--set {s.text}: {s.path}={_show(v)}") for v in s.values] for s in sets
    ]
    points: list[SweepPoint] = []
    for i, combo in enumerate(itertools.product(*(s.values for s in sets))):
        assignments = list(zip(sets, combo, strict=True))
        blame = (
            " ".join(f"--set {s.text}" for s in sets)
            + ": the point "
            + ", ".join(f"{s.path}={_show(v)}" for s, v in assignments)
        )
        # with one --set the points are the single values, already validated
        level = singles[0][i] if len(sets) == 1 else derive(assignments, blame)
        spec = level_spec(level, source.path, f"p{i:03d}")
        points.append(SweepPoint(i, {s.path: v for s, v in assignments}, _without_expect(spec)))
    return points


def _without_expect(spec: LevelSpec) -> LevelSpec:
    # a sweep explores; the file's difficulty band is for `stealthsim batch`
    return LevelSpec(spec.file, spec.label, spec.name, spec.data, None)


def _show(v: Any) -> str:
    return str(v).lower() if isinstance(v, bool) else str(v)


def _sha(data: Any) -> str:
    text = json.dumps(data, sort_keys=True, default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


# -- running and results -------------------------------------------------------------------------
@dataclass
class SweepResult:
    """The rows of a sweep (one per point) and what produced them."""

    level: str
    file: str
    sets: list[SetSpec]
    methods: tuple[str, ...]
    options: MethodOptions
    rows: list[dict[str, Any]] = field(default_factory=list)
    report: BatchReport | None = None

    def to_dict(self) -> dict[str, Any]:
        """The ``sweep.json`` document."""
        opts = {
            k: v
            for k, v in self.options.__dict__.items()
            if k != "model_sha256" or registry.needs_model(self.methods)
        }
        return {
            "stealthsim_version": stealthsim.__version__,
            "level": self.level,
            "file": self.file,
            "parameters": [
                {"set": s.text, "path": s.path, "values": list(s.values)} for s in self.sets
            ],
            "methods": list(self.methods),
            "options": opts,
            "points": self.rows,
        }

    def columns(self) -> list[str]:
        """The ``sweep.csv`` header."""
        cols = ["point", *(s.path for s in self.sets)]
        cols += _figure_keys()
        cols += [f"{method}_verdict" for method in self.judged()]
        for method in self.methods:
            cols += [f"{method}_{m}" for m in SWEEP_METRICS if m != "success_rate"]
        return cols

    def judged(self) -> list[str]:
        """The methods that ran whose number has a verdict (:attr:`Method.verdict`, QCON's)."""
        return [m for m in self.methods if registry.get_method(m).verdict is not None]

    def verdict_kind(self, row: dict[str, Any], method: str) -> str | None:
        """One method's verdict kind at one point (``None`` when it has none there)."""
        verdict = row.get("verdicts", {}).get(method)
        return None if verdict is None else verdict["kind"]

    def verdict_lines(self) -> list[str]:
        """``point 0 (guards[0].speed=0.5): qcon: sentence``: every point's verdicts in words."""
        lines = []
        for row in self.rows:
            values = ", ".join(f"{s.path}={_show(row['params'][s.path])}" for s in self.sets)
            for method, verdict in row.get("verdicts", {}).items():
                lines.append(f"point {row['point']} ({values}): {method}: {verdict['sentence']}")
        return lines

    def value(self, row: dict[str, Any], method: str, metric: str) -> float | None:
        """One method's value of one metric at one point (``None`` when not measured)."""
        v = row["methods"].get(method, {}).get(metric)
        return None if v is None else float(v)


def run_sweep(
    source: LevelSource,
    sets: Sequence[SetSpec],
    methods: Sequence[str],
    options: MethodOptions,
    executor: Executor,
    *,
    cache: ResultCache | None = None,
    model: bytes | None = None,
    progress: Callable[[Job, bool], None] | None = None,
    points: Sequence[SweepPoint] | None = None,
) -> SweepResult:
    """Run every point of the sweep through ``methods`` (see :func:`stealthsim.batch.run_batch`).

    ``points`` may be given when :func:`plan_sweep` already ran (the CLI validates first, then
    shows progress); otherwise the grid is planned here.
    """
    points = list(points) if points is not None else plan_sweep(source, sets)
    methods = registry.in_order(methods)
    report = run_batch(
        [p.spec for p in points],
        methods,
        options,
        executor,
        cache=cache,
        model=model,
        progress=progress,
    )
    result = SweepResult(
        level=points[0].spec.name if points else "",
        file=source.path,
        sets=list(sets),
        methods=methods,
        options=options,
        report=report,
    )
    for point, summary in zip(points, report.levels, strict=True):
        per_method: dict[str, dict[str, Any]] = {}
        for method, s in summary["methods"].items():
            # every figure of the method's summary: runs, success rate, means over successes
            per_method[method] = {k: v for k, v in s.items() if not isinstance(v, (dict, list))}
        row = {
            "point": point.index,
            "params": point.params,
            **{k: summary[k] for k in _figure_keys()},
            "methods": per_method,
        }
        verdicts = _verdicts(summary)
        if verdicts:  # each point is its own level: its verdict is the point's own facts'
            row["verdicts"] = verdicts
        result.rows.append(row)
    return result


def _verdicts(summary: dict[str, Any]) -> dict[str, Any]:
    """Each method's verdict on one point (:attr:`~stealthsim.methods.Method.verdict`)."""
    out = {}
    for method in registry.REGISTRY.values():
        row = summary["methods"].get(method.name)
        verdict = None if method.verdict is None or row is None else method.verdict(row)
        if verdict is not None:
            out[method.name] = verdict
    return out


def sweep_csv(result: SweepResult) -> str:
    """``sweep.csv``: one row per point (parameters, figures, verdicts, per-method means).

    ``<method>_verdict`` is the kind of a method's verdict at the point (QCON's: each point is
    a level of its own, judged against the exact search and the first-time player there).

    Written by :func:`stealthsim.tables.csv_text` (floats with every digit, ``true`` / ``false``).
    """
    rows = []
    for row in result.rows:
        cells: list[Any] = [row["point"], *(row["params"][s.path] for s in result.sets)]
        cells += [row[k] for k in _figure_keys()]
        cells += [result.verdict_kind(row, method) for method in result.judged()]
        for method in result.methods:
            cells += [result.value(row, method, m) for m in SWEEP_METRICS if m != "success_rate"]
        rows.append(cells)
    return csv_text(result.columns(), rows)


def _figure_keys() -> list[str]:
    """The level figures a sweep shows per point: every method's table columns."""
    return [f.key for _, f in registry.table_figures()]


def write_sweep(
    result: SweepResult, out_dir: str | os.PathLike[str], plots: bool = True
) -> list[Path]:
    """Write ``sweep.csv``, ``sweep.json`` and (with ``plots``) ``plots/*.png``; return them."""
    root = Path(out_dir)
    written = [
        write_text(root / "sweep.csv", sweep_csv(result)),
        write_json(root / "sweep.json", result.to_dict()),
    ]
    if plots:
        written += plot_sweep(result, root / "plots")
    return written


# -- plots ---------------------------------------------------------------------------------------
def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_-]+", "-", text).strip("-")


def _axis_values(values: Sequence[Any]) -> tuple[list[float], list[str] | None]:
    """Positions on an axis: the numbers themselves, or 0, 1, ... with labels for words."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return [float(v) for v in values], None
    return list(range(len(values))), [_show(v) for v in values]


def _mean(values: list[float | None]) -> float:
    vals = [v for v in values if v is not None]
    return sum(vals) / len(vals) if vals else math.nan


def plot_sweep(result: SweepResult, out_dir: str | os.PathLike[str]) -> list[Path]:
    """Each metric against each swept parameter (a line per method), and heatmaps for two.

    With several parameters a line shows the mean over the other parameters' values. Metrics no
    method measured (say the risk metrics of a level that is never solved) are left out.
    """
    from stealthsim import render
    from stealthsim.io import remove_stale_temp_files

    root = Path(out_dir)
    remove_stale_temp_files(root)  # left by a run killed mid-write
    written: list[Path] = []
    for metric in SWEEP_METRICS:
        methods = [
            m
            for m in result.methods
            if any(result.value(r, m, metric) is not None for r in result.rows)
        ]
        if not methods:
            continue
        for s in result.sets:
            xs, labels = _axis_values(s.values)
            lines = {
                method: [
                    _mean(
                        [
                            result.value(r, method, metric)
                            for r in result.rows
                            if r["params"][s.path] == v
                        ]
                    )
                    for v in s.values
                ]
                for method in methods
            }
            others = " (mean over the other parameters)" if len(result.sets) > 1 else ""
            fig = render.render_sweep_lines(
                xs,
                lines,
                xlabel=s.path,
                ylabel=_METRIC_LABEL[metric],
                title=f"{result.level}: {metric} vs {s.path}{others}",
                xticklabels=labels,
                ylim=(-0.05, 1.05) if metric == "success_rate" else None,
            )
            path = root / f"{metric}-vs-{_slug(s.path)}.png"
            written.append(render.save_figure(fig, path))
        if len(result.sets) == 2:
            fig = render.render_sweep_heatmap(
                _grids(result, metric, methods),
                [_show(v) for v in result.sets[0].values],
                [_show(v) for v in result.sets[1].values],
                xlabel=result.sets[0].path,
                ylabel=result.sets[1].path,
                colorbar_label=metric,
                title=f"{result.level}: {_METRIC_LABEL[metric]}",
                **({"vmin": 0.0, "vmax": 1.0} if metric == "success_rate" else {}),
            )
            written.append(render.save_figure(fig, root / f"{metric}-heatmap.png"))
    return written


def _grids(result: SweepResult, metric: str, methods: list[str]) -> dict[str, Any]:
    """Method -> float [len(second values), len(first values)] of ``metric`` (NaN: not measured)."""
    import numpy as np

    sx, sy = result.sets
    grids = {}
    for method in methods:
        grid = np.full((len(sy.values), len(sx.values)), np.nan)
        for r in result.rows:
            i = sy.values.index(r["params"][sy.path])
            j = sx.values.index(r["params"][sx.path])
            v = result.value(r, method, metric)
            grid[i, j] = np.nan if v is None else v
        grids[method] = grid
    return grids
