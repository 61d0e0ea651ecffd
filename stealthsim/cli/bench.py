"""``stealthsim bench``: every performance figure next to its baseline, in one run."""

from __future__ import annotations

from pathlib import Path

import typer

from stealthsim.cli.app import app, err, print_table


def _number(value: float) -> str:
    """Three significant digits, thousands separated: 0.0425, 2.04, 984, 493,561."""
    return f"{value:,.0f}" if abs(value) >= 100 else f"{value:#.3g}"


@app.command()
def bench(
    json_path: Path = typer.Option(None, "--json", help="Write every row and the ratios as JSON."),
    quick: bool = typer.Option(
        False, "--quick", help="Small budgets, one repeat (under a minute)."
    ),
) -> None:
    """Measure compile, search, training, RRT and rendering speed beside their baselines.

    Baselines: a numpy loop of the QCON maths, SB3 DQN and OMPL's RRT (when installed).

    About a minute on two cores; --quick 10-20 seconds. See docs/performance.md.
    """
    from rich.markup import escape
    from rich.table import Table

    from stealthsim import bench as b
    from stealthsim.io import write_json

    with err.status("benchmarking...") as status:
        report = b.run_bench(quick, progress=lambda text: status.update(f"benchmarking: {text}"))
    table = Table(title="stealthsim bench" + (" (quick)" if quick else ""))
    for col in ("case", "value", "baseline", "ratio", "target"):
        table.add_column(col, justify="right" if col in ("value", "ratio") else "left")
    for r in report.rows:
        base = f"{_number(r.baseline)} " if r.baseline is not None else ""
        base += f"({r.baseline_name})" if r.baseline_name else ""
        value = "n/a" if r.value is None else f"{_number(r.value)} {r.unit}"
        ratio = "" if r.ratio is None else f"{r.ratio:,.1f}x"
        table.add_row(r.case, value, base, ratio, r.target)
    print_table(table)
    for r in report.rows:
        if r.note:
            err.print(f"[dim]{escape(r.case)}: {escape(r.note)}[/dim]", highlight=False)
    info = report.machine
    err.print(
        f"{info['processor']}, {info['cpus']} cpus, {info['system']}, Python {info['python']}, "
        f"load {info['load_average']} -> {info['load_average_end']}, {report.seconds:.0f} s"
    )
    if json_path:
        write_json(json_path, report.to_dict())
        err.print(f"wrote {json_path}")
