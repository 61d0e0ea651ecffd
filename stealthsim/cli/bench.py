"""``stealthsim bench``: every performance figure next to its baseline, in one run."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import typer

from stealthsim.cli.app import app, err
from stealthsim.cli.options import (
    Column,
    Format,
    emit,
    format_option,
    json_option,
    output_option,
    resolve_format,
    write_output,
)


def _number(value: float) -> str:
    """Three significant digits, thousands separated: 0.0425, 2.04, 984, 493,561."""
    return f"{value:,.0f}" if abs(value) >= 100 else f"{value:#.3g}"


def _shown_target(target: str, verdict: str) -> str:
    """The target with its verdict: a missed one stands out, a met one gets a tick."""
    if verdict == "missed":
        return f"{target}: MISSED"
    if verdict == "met":
        return f"{target} ✓"
    return f"{target} ({verdict})" if verdict else target


_OUTPUT = output_option("Write every row and the ratios as JSON to this file.")
_QUICK = typer.Option(
    False,
    "--quick",
    help="Small budgets, one repeat: about a minute on two cores, more under load.",
)


def _bench_rows(report: Any, quick: bool) -> list[dict[str, Any]]:
    """One display row per measured case: the figures as shown beside the raw ones."""
    rows = []
    for r in report.rows:
        base = f"{_number(r.baseline)} " if r.baseline is not None else ""
        base += f"({r.baseline_name})" if r.baseline_name else ""
        rows.append(
            {
                **r.to_dict(),
                "shown_value": "n/a" if r.value is None else f"{_number(r.value)} {r.unit}",
                "shown_baseline": base,
                "shown_ratio": "" if r.ratio is None else f"{r.ratio:,.1f}x",
                "verdict": r.verdict(quick),
                "shown_target": _shown_target(r.target, r.verdict(quick)),
            }
        )
    return rows


@app.command()
def bench(
    output: Path = _OUTPUT,
    fmt: Format = format_option(),
    as_json: bool = json_option(),
    quick: bool = _QUICK,
) -> None:
    """Measure compile, search, training, RRT and rendering speed beside their baselines.

    Baselines: a numpy loop of the QCON maths, SB3 DQN and OMPL's RRT (when installed).

    --quick takes about a minute on two busy cores (63 s and 105 s measured), much of it process
    start-up and JIT compilation; docs/performance.md has the full run's times. Each run prints
    its own duration last. A target is marked met or MISSED; a --quick figure that cannot stand
    for the full one is marked "not comparable at --quick" instead. See docs/performance.md.
    """
    from rich.markup import escape

    from stealthsim import bench as b
    from stealthsim.io import check_output

    fmt = resolve_format(fmt, as_json)
    if output is not None:  # a folder or a file in the way fails now, not after a minute's work
        check_output(output)
    with err.status("benchmarking...") as status:
        report = b.run_bench(quick, progress=lambda text: status.update(f"benchmarking: {text}"))
    rows = _bench_rows(report, quick)
    if fmt is Format.csv:
        keys = ("case", "value", "unit", "baseline", "baseline_name", "ratio", "target", "verdict")
        columns = [Column(k, k) for k in keys]
    else:
        columns = [
            Column("case", "case", justify="left"),
            Column("shown_value", "value"),
            Column("shown_baseline", "baseline", justify="left"),
            Column("shown_ratio", "ratio"),
            Column("shown_target", "target", justify="left"),
        ]
    title = "stealthsim bench" + (" (quick)" if quick else "")
    emit(rows, columns, fmt, document=report.to_dict(), title=title)
    for r in report.rows:
        if r.note:
            err.print(f"[dim]{escape(r.case)}: {escape(r.note)}[/dim]", highlight=False)
    info = report.machine
    err.print(
        f"{info['processor']}, {info['cpus']} cpus, {info['system']}, Python {info['python']}, "
        f"load {info['load_average']} -> {info['load_average_end']}, {report.seconds:.0f} s"
    )
    write_output(output, report.to_dict())
