"""``stealthsim batch`` and ``stealthsim sweep``: many levels (or many variants of one) at once.

Both validate everything first, then run their jobs through one executor (this process, local
processes or a Dask cluster) with a progress bar over the jobs on stderr, and print a table.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import typer

from stealthsim.cli.app import app, err, out, print_table
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    method_column,
    out_dir_option,
    output_option,
    resolve_format,
    write_output,
)
from stealthsim.errors import LevelError

if TYPE_CHECKING:
    from stealthsim.batch import Job, MethodOptions

# -- options shared by both commands --------------------------------------------------------------
_METHODS = typer.Option(
    "auto",
    "--methods",
    "-m",
    help="Comma-separated: optimal, rrt, qcon, firsttime. Default: optimal,rrt, plus qcon with "
    "--model.",
)
_MODEL = typer.Option(
    None,
    "--model",
    help="Trained QCON model for qcon: a model.npz, or a training folder from `stealthsim "
    "train` (every seed's model; success is the mean over seeds and entry phases).",
)
_RUNS = typer.Option(10, "--runs", "-n", help="RRT runs (seeds 0..N-1) and QCON replays per level.")
_RRT_ITERATIONS = typer.Option(
    None,
    "--rrt-iterations",
    help="Samples per RRT run. Default 20,000: batch's own budget, smaller than the planner's "
    "100,000 (compare, report), as a batch runs levels x seeds of them.",
    show_default=False,
)
_WORKERS = typer.Option(
    None,
    "--workers",
    "-j",
    help="Local worker processes (default: the CPU count; 1 runs in this process). "
    "With --scheduler local: the local cluster's workers.",
    show_default=False,
)
_SCHEDULER = typer.Option(
    None,
    "--scheduler",
    help="Run on a Dask cluster: a scheduler address (tcp://host:8786), or 'local' for a "
    "LocalCluster on this machine. Needs the dask extra: pip install stealthsim\\[dask].",
    show_default=False,
)
_NO_CACHE = typer.Option(False, "--no-cache", help="Run every job again; store nothing.")
_CACHE_DIR = typer.Option(
    Path(".stealthsim-cache"),
    "--cache-dir",
    envvar="STEALTHSIM_CACHE_DIR",
    help="Where job results are cached (keyed by level content, options and version).",
)


def _prepare(
    methods: str, model: Path | None, runs: int, rrt_iterations: int | None
) -> tuple[tuple[str, ...], MethodOptions, list[bytes] | None]:
    """The methods, their options and the QCON models' bytes (one per training seed)."""
    from stealthsim.api.batches import batch_methods

    return batch_methods(methods, model, runs, rrt_iterations)


def _cache(no_cache: bool, cache_dir: Path) -> Any:
    from stealthsim.batch import ResultCache

    return None if no_cache else ResultCache(cache_dir)


class _JobsBar:
    """A rich progress bar over a batch's jobs on stderr, fed by the library's messages."""

    def __init__(self, what: str) -> None:
        self.what = what
        self.bar: Any = None
        self.task: Any = None
        self.description = ""

    def __enter__(self) -> _JobsBar:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.stop()

    def start(self, total: int) -> None:
        """Show the bar, of ``total`` jobs."""
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        columns = (
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("jobs"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            TextColumn("{task.fields[last]}", style="dim"),
        )
        self.bar = Progress(*columns, console=err, transient=False)
        self.bar.start()
        self.task = self.bar.add_task(self.what, total=total, last="")

    def job(self, job: Job, cached: bool) -> None:
        """One job finished."""
        self.bar.update(self.task, advance=1, last=job.describe() + (" (cached)" if cached else ""))

    def __call__(self, message: dict[str, Any]) -> None:
        event = message["event"]
        if event == "warnings":  # check's design warnings: worth a look, never a failure
            for line in message["lines"]:
                err.print(line, style="yellow", highlight=False, soft_wrap=True)
        elif event == "planned":
            err.print(
                f"{message['points']} points x {', '.join(message['methods'])}: "
                + " x ".join(f"{s.path} ({len(s.values)})" for s in message["sets"]),
                highlight=False,
            )
        elif event == "start":
            self.description = message["executor"]
            self.start(message["jobs"])
        elif event == "job":
            self.job(message["job"], message["cached"])


def _pct(v: float | None) -> str:
    return "–" if v is None else f"{v * 100:.0f}%"


def _success_cell(row: dict[str, Any] | None, value: float | None) -> str:
    """A seeded method's success with its 95 % interval over seeds and phases ("1 seed")."""
    success = (row or {}).get("success")
    if success is None:
        return _pct(value)
    lo, hi = success["interval"]
    label = "1 seed" if success["single_seed"] else f"{success['seeds']} seeds"
    return f"{_pct(success['success_rate'])} [{lo * 100:.0f}–{hi * 100:.0f}%] {label}"


def _yes_no(v: Any) -> str:
    return "–" if v is None else ("yes" if v else "no")


def _figure_column(method: Any, figure: Any, fmt: Format) -> Column:
    """A method's level figure as a column: flags as yes / no, counts, shares as percentages.

    A seeded method's share, outside CSV, shows its interval (the cell keyed by its name).
    """
    key = figure.column or figure.key
    if figure.kind == "flag":
        rich = lambda v: "–" if v is None else ("yes" if v else "[red]no[/]")  # noqa: E731
        return Column(key, figure.header, show=_yes_no, rich=rich, justify="left")
    if figure.kind == "count":
        return Column(key, figure.header, show=lambda v: "–" if v is None else str(v))
    if method.seeded and fmt is not Format.csv:
        return Column(method.name, figure.header)
    return Column(key, figure.header, show=_pct)


def _figure_cells(level: dict[str, Any], chosen: Sequence[str]) -> dict[str, Any]:
    """A level's cells of every method's figures and of its own columns (when it ran)."""
    from stealthsim import methods as registry

    cells: dict[str, Any] = {}
    for method, figure in registry.table_figures():
        cells[figure.column or figure.key] = level[figure.key]
        if method.seeded:
            cells[method.name] = _success_cell(level["methods"].get(method.name), level[figure.key])
    for method in (registry.get_method(m) for m in chosen):
        found = level["methods"].get(method.name)
        if method.cells is not None:
            dashes = {k: "–" for k, _ in method.columns}
            cells.update(method.cells(found) if found else dashes)
    return cells


def _jobs_line(stats: Any, description: str) -> str:
    line = (
        f"{stats.total} jobs: {len(stats.run)} run on {description}, {stats.cached} from the cache"
    )
    if stats.foreign:
        line += (
            f"\n[yellow]warning:[/] {stats.foreign} jobs ran on workers with other stealthsim "
            "code than this one (their results were not cached)"
        )
    return line


# -- batch ----------------------------------------------------------------------------------------
_FOLDERS = typer.Argument(
    ..., help="Level folders (searched recursively) or files.", show_default=False
)
_OUT_DIR = out_dir_option("Keep per-level trajectories, summaries and path pictures here.")
_JUNIT = typer.Option(
    None,
    "--junit",
    dir_okay=False,
    help="Write JUnit XML (one testcase per level x expectation) for CI.",
)
_OUTPUT = output_option("Write the full results as JSON to this file.")
_BASELINE = typer.Option(
    None,
    "--baseline",
    help="Compare every level's figures with an earlier batch's JSON (e.g. the pull "
    "request's base); prints what changed, by how much, and whether beyond noise.",
)
_FAIL_ON = typer.Option(
    None,
    "--fail-on",
    help="With --baseline: exit 1 when this change happens. NAME (any change beyond noise), "
    "NAME>X% (by more than X % of the old value) or NAME>X (by more than X); repeat or "
    "comma-separate, e.g. --fail-on solvable --fail-on 'optimal_steps>10%'.",
    show_default=False,
)


@app.command()
def batch(
    folders: list[Path] = _FOLDERS,
    methods: str = _METHODS,
    model: Path = _MODEL,
    runs: int = _RUNS,
    rrt_iterations: int = _RRT_ITERATIONS,
    out_dir: Path = _OUT_DIR,
    junit: Path = _JUNIT,
    output: Path = _OUTPUT,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
    workers: int = _WORKERS,
    scheduler: str = _SCHEDULER,
    no_cache: bool = _NO_CACHE,
    cache_dir: Path = _CACHE_DIR,
    baseline: Path = _BASELINE,
    fail_on: list[str] = _FAIL_ON,
) -> None:
    """Check every level under FOLDERS: solvable, difficulty band, simulated success (expect).

    Exit code 0 when every expectation holds (and, with --baseline, no --fail-on change
    happens), 1 when any fails, 2 for invalid input (every invalid file is reported as
    FILE:LINE: message and nothing runs).
    """
    from stealthsim.api import batch as run_batch

    fmt = resolve_format(fmt, as_json)
    old_doc, rules = _baseline_inputs(baseline, fail_on or [], fmt.value)
    with _JobsBar("batch") as bar:
        report = run_batch(
            folders,
            methods,
            model=model,
            runs=runs,
            rrt_iterations=rrt_iterations,
            workers=workers,
            scheduler=scheduler,
            cache=None if no_cache else cache_dir,
            progress=bar,
            outputs=[("--junit", junit), ("-o", output)],
            keep=[baseline] if baseline else [],
            out_dir=out_dir,
        )
    if report.problems:
        _refuse_invalid(report, junit, output, fmt)
    if old_doc is None or fmt is Format.table:  # with --baseline, csv/json/markdown: the comparison
        _print_batch_table(report, fmt)
    for v in report.failures:  # FILE:LINE: lines, for CI logs and problem matchers
        err.print(str(v), style="red", highlight=False, soft_wrap=True)
    _print_internal_errors(report)
    err.print(_jobs_line(report.stats, bar.description), highlight=False)
    _write_outputs(report, out_dir, junit, output)
    err.print(_verdict(report), highlight=False)
    if old_doc is not None and _report_baseline(old_doc, report.to_dict(), rules, fmt.value):
        raise SystemExit(max(report.exit_code, 1))
    if report.exit_code:
        # SystemExit, not typer.Exit: it keeps its code however the app is invoked (click in
        # standalone_mode=False returns an Exit's code instead of exiting with it).
        raise SystemExit(report.exit_code)


def _write_outputs(
    report: Any, out_dir: Path | None, junit: Path | None, output: Path | None
) -> None:
    """The files asked for: per-level results, JUnit XML and the JSON document."""
    from stealthsim.batch import write_junit, write_level_outputs

    if out_dir:
        write_level_outputs(report, out_dir)
        err.print(f"wrote per-level results to {out_dir}/", highlight=False)
    if junit:
        write_junit(junit, report)
    write_output(output, report.to_dict())


def _print_internal_errors(report: Any) -> None:
    """Bugs, one red line each: the level is an error case, the others still ran."""
    for file, e in report.errors:
        what = f"{e['method']}" + ("" if e["seed"] is None else f" seed {e['seed']}")
        err.print(
            f"{file}: internal error in {what}: {e['type']}: {e['message']}",
            style="red",
            highlight=False,
            soft_wrap=True,
        )


def _verdict(report: Any) -> str:
    """The closing line: how many expectations failed or hold, and which were not measured."""
    failed, skipped = report.failures, report.skipped
    verdict = (
        f"[red]{len(failed)} of {len(report.verdicts)} expectations failed[/]"
        if failed
        else f"[green]all {len(report.verdicts) - len(skipped)} expectations hold[/]"
    )
    if skipped:
        verdict += f" ({len(skipped)} not measured: {_skip_reasons(skipped)})"
    return verdict


def _refuse_invalid(report: Any, junit: Path | None, output: Path | None, fmt: Format) -> None:
    """Invalid level files: the reports say so, then every problem as FILE:LINE (exit 2)."""
    from stealthsim.batch import write_junit

    bad = len({p.path for p in report.problems})
    if junit:
        write_junit(junit, report)
    write_output(output, report.to_dict())
    if fmt is Format.json:
        emit([], [], fmt, document=report.to_dict())
    err.print(
        f"[red]{bad} of {len(report.labels)} level files invalid[/]; nothing was run:",
        highlight=False,
    )
    raise LevelError(report.problems)


def _baseline_inputs(
    baseline: Path | None, fail_on: list[str], fmt: str
) -> tuple[dict[str, Any] | None, tuple[Any, ...]]:
    """The baseline document and the --fail-on rules, checked before anything runs."""
    from stealthsim.batch.baseline import parse_fail_on, validate_batch_document
    from stealthsim.errors import StealthsimError
    from stealthsim.io import read_json

    rules = parse_fail_on(fail_on)
    if rules and baseline is None:
        raise StealthsimError("--fail-on needs --baseline OLD.json (the batch to compare with)")
    if baseline is None:
        return None, rules
    return validate_batch_document(read_json(baseline), str(baseline)), rules


def _report_baseline(
    old: dict[str, Any], new: dict[str, Any], rules: tuple[Any, ...], fmt: str
) -> bool:
    """Print the comparison with the baseline on stdout; True when a --fail-on rule fails."""
    from stealthsim.batch.baseline import compare_batches

    comparison = compare_batches(old, new)
    headers, rows = comparison.rows(rules)
    if fmt == "markdown":
        sys.stdout.write(comparison.to_markdown(rules))
    elif fmt == "table":
        from rich.markup import escape
        from rich.table import Table

        sys.stdout.write(f"against the baseline: {comparison.summary_line()}\n")
        if rows:
            table = Table()
            for h in headers:
                table.add_column(h, overflow="fold")
            for row in rows:
                table.add_row(*(escape(c) for c in row))
            print_table(table)
    else:
        _print_rows(headers, rows, fmt=fmt, document=comparison.to_dict(rules))
    for note in comparison.notes:
        err.print(f"[yellow]note:[/] {note}", highlight=False)
    failing = comparison.failing(rules)
    for rule, change in failing:
        err.print(
            f"{change.level}: --fail-on {rule}: {change.describe()}",
            style="red",
            highlight=False,
            soft_wrap=True,
        )
    if rules:
        err.print(
            f"[red]{len(failing)} --fail-on changes[/]" if failing else "no --fail-on change",
            highlight=False,
        )
    return bool(failing)


def _print_rows(headers: list[str], rows: list[list[str]], fmt: str, document: Any) -> None:
    """Rows on stdout as csv or markdown, or ``document`` as JSON."""
    if fmt == "json":
        sys.stdout.write(json.dumps(document, indent=2) + "\n")
    elif fmt == "csv":
        from stealthsim.tables import csv_text

        sys.stdout.write(csv_text(headers, rows))
    else:
        from stealthsim.tables import markdown_table

        sys.stdout.write(markdown_table(headers, rows))


def _skip_reasons(skipped: list[Any]) -> str:
    names = sorted({v.name for v in skipped})
    return ", ".join(names)


def _print_batch_table(report: Any, fmt: Format) -> None:
    """One row per level: solvable, optimal steps, success per method, the expectations."""
    from rich.markup import escape

    from stealthsim import methods as registry

    rows = []
    for level in report.levels:
        verdicts = [v for v in report.verdicts if v.file == level["file"]]
        passed = [v for v in verdicts if v.status == "pass"]
        cells = [f"✗ {v.message}" for v in verdicts if v.status == "fail"]
        cells += [f"- {v.name} not measured" for v in verdicts if v.status == "skip"]
        if passed:
            n = len(passed)
            cells.insert(0, f"✓ {'all ' if n == len(verdicts) else ''}{n} hold")
        rows.append(
            {
                "file": level["file"],
                **_figure_cells(level, report.methods),
                "expect": "\n".join(cells) or "(no expect)",
                "failed": sum(v.status == "fail" for v in verdicts),
            }
        )

    def expect_cell(text: str) -> str:
        styles = {"✗": "red", "✓": "green", "-": "dim", "(": "dim"}
        lines = text.split("\n")
        return "\n".join(f"[{styles.get(t[:1], 'dim')}]{escape(t)}[/]" for t in lines)

    columns = [
        Column("file", "level", justify="left"),
        *(_figure_column(m, f, fmt) for m, f in registry.table_figures()),
        *(
            method_column(k, h)
            for m in map(registry.get_method, report.methods)
            for k, h in m.columns
        ),
        Column("expect", "expect", rich=expect_cell, justify="left"),
    ]
    if fmt is Format.csv:  # numbers for machines
        columns.append(Column("failed", "failed"))
    emit(rows, columns, fmt, document=report.to_dict(), title="stealthsim batch")
    _print_verdicts(report.levels, report.methods, fmt)


def _print_verdicts(levels: list[dict[str, Any]], chosen: Sequence[str], fmt: Format) -> None:
    """Under the table (and the markdown), each level's verdicts in words (QCON's)."""
    from stealthsim import methods as registry
    from stealthsim.tables import markdown_escape

    if fmt not in (Format.table, Format.markdown):
        return
    lines = [
        (level["file"], method.name, verdict["sentence"])
        for level in levels
        for method in map(registry.get_method, chosen)
        if method.verdict is not None and level["methods"].get(method.name)
        for verdict in [method.verdict(level["methods"][method.name])]
        if verdict is not None
    ]
    if fmt is Format.markdown and lines:
        text = "".join(f"- {markdown_escape(f'{f}: {m}: {v}')}\n" for f, m, v in lines)
        out.file.write("\n" + text)
        out.file.flush()
        return
    for f, m, v in lines:
        out.print(f"{f}: {m}: {v}", soft_wrap=True, markup=False, highlight=False)


def _print_lines(lines: list[str], fmt: Format) -> None:
    """Under the table (and the markdown), what the rows' verdicts say in words."""
    from stealthsim.tables import markdown_escape

    if fmt is Format.markdown and lines:
        out.file.write("\n" + "".join(f"- {markdown_escape(line)}\n" for line in lines))
        out.file.flush()
    elif fmt is Format.table:
        for line in lines:
            out.print(line, soft_wrap=True, markup=False, highlight=False)


# -- sweep ----------------------------------------------------------------------------------------
@app.command()
def sweep(
    level: Path = typer.Argument(..., help="The level file to vary.", show_default=False),
    sets: list[str] = typer.Option(
        ...,
        "--set",
        help="PATH=start:stop:count or PATH=a,b,c (an example above); several --set give "
        "their grid product.",
        show_default=False,
    ),
    methods: str = _METHODS,
    model: Path = _MODEL,
    runs: int = _RUNS,
    rrt_iterations: int = _RRT_ITERATIONS,
    out_dir: Path = out_dir_option("Folder for sweep.csv, sweep.json and plots/.", required=True),
    workers: int = _WORKERS,
    scheduler: str = _SCHEDULER,
    no_cache: bool = _NO_CACHE,
    cache_dir: Path = _CACHE_DIR,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
) -> None:
    """Run a level's variants over a grid of parameter values; table, CSV, JSON and plots.

    For example, --set guards[0].speed=0.25:1.5:6 runs six variants, the first guard's speed
    from 0.25 to 1.5. With qcon each point, a level of its own, has its own verdict.
    """
    from stealthsim.api import sweep as run_sweep
    from stealthsim.io import check_output
    from stealthsim.sweep import write_sweep

    fmt = resolve_format(fmt, as_json)
    check_output(out_dir, folder=True)  # a file in the way fails now, not after every job ran
    with _JobsBar("sweep") as bar:
        result = run_sweep(
            level,
            sets,
            methods,
            model=model,
            runs=runs,
            rrt_iterations=rrt_iterations,
            workers=workers,
            scheduler=scheduler,
            cache=None if no_cache else cache_dir,
            progress=bar,
        )
    if result.report is not None:
        err.print(_jobs_line(result.report.stats, bar.description), highlight=False)
    written = write_sweep(result, out_dir)
    _print_sweep_table(result, fmt)
    err.print(f"wrote {len(written)} files to {out_dir}/ (sweep.csv, sweep.json, plots/)")


def _print_sweep_table(result: Any, fmt: Format) -> None:
    """One row per grid point: its values, solvable, success and danger per method."""
    from stealthsim import methods as registry

    # every method's flags and counts (the exact search's), the success of those that ran
    figures = [
        (m, f) for m, f in registry.table_figures() if f.kind != "share" or m.name in result.methods
    ]
    rows = []
    for row in result.rows:
        shown: dict[str, Any] = {"point": row["point"]}
        shown.update({s.path: row["params"][s.path] for s in result.sets})
        shown.update({f.column or f.key: row[f.key] for _, f in figures})
        for method in result.methods:
            danger = result.value(row, method, "mean_danger_success")
            shown[f"{method}_mean_danger_success"] = danger
        shown.update({f"{m}_verdict": result.verdict_kind(row, m) for m in result.judged()})
        rows.append(shown)
    dash = "–"
    columns = [
        Column("point", "point"),
        *(Column(s.path, s.path, show=_show) for s in result.sets),
        *(_figure_column(m, f, Format.csv) for m, f in figures),  # plain shares, no intervals
    ]
    for method in result.methods:
        columns.append(
            Column(
                f"{method}_mean_danger_success",
                f"{method} danger (successes)",
                show=lambda v: dash if v is None else f"{v:.3g}",
            )
        )
    for method in map(registry.get_method, result.judged()):
        columns.append(Column(f"{method.name}_verdict", f"{method.title} verdict", justify="left"))
    emit(
        rows,
        columns,
        fmt,
        document=result.to_dict(),
        title=f"stealthsim sweep: {result.level}",
        caption="danger: the mean over each method's successful runs",
    )
    _print_lines(result.verdict_lines(), fmt)


def _show(v: Any) -> str:
    return str(v).lower() if isinstance(v, bool) else str(v)
