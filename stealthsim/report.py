"""Two self-contained HTML pages of one level: the level over time, and pictures with a film.

:func:`write_report` writes ``DIR/index.html``, the page a designer opens: the interactive viewer
of :mod:`stealthsim.interactive` (the level, a time slider over the seen cells, enemies and every
run, a toggle per method, each cell's share of seen steps on hover), then the metrics table. Beside
it, ``DIR/static.html`` (:data:`STATIC_PAGE`) holds the stills (level, paths per method, heatmap)
and the GIF film as ``data:`` URIs, with no script. Both pages use no network, so they can be
mailed or archived as single files; the same pictures go beside them as files, with
``stats.json`` (every metric of every path and the per-method means) and ``trajectories.json``
(the paths shown). The pages hold no date or host name: the same inputs give the same bytes.

QCON runs (``stealthsim simulate``'s trajectories, tagged with their training ``seed`` and entry
``phase``) get their success over seeds and phases with its 95 % interval, labelled *single seed*
for one model, and the success over the phases where the exact search says the start is safe
(:func:`agent_success`).
"""

from __future__ import annotations

import base64
import html
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import stealthsim
from stealthsim.io import unique_stems, write_bytes, write_json, write_text
from stealthsim.methods import REGISTRY
from stealthsim.metrics import METRIC_HELP, METRIC_KEYS, run_metrics, summarize_runs, summary_key
from stealthsim.trajectory import Trajectory, save_trajectories
from stealthsim.world.enemies import KINDS
from stealthsim.world.world import World

#: Frames at most in the report's animation (the page embeds it; longer runs are cut).
REPORT_FRAMES = 400
#: The page with the pictures and the film, beside the interactive ``index.html``.
STATIC_PAGE = "static.html"


def _png(fig: Any, dpi: float) -> bytes:
    from stealthsim.render import figure_bytes

    return figure_bytes(fig, "png", dpi)


def _data_uri(data: bytes, mime: str) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _fmt(value: Any) -> str:
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        if value == 0:
            return "0"
        if abs(value) >= 1000 or abs(value) < 1e-3:
            return f"{value:.3g}"
        return f"{value:.4g}"
    return html.escape(str(value))


def _pick_for_animation(trajectories: Sequence[Trajectory]) -> list[Trajectory]:
    """One run per method: the first successful one, else the first."""
    chosen: dict[str, Trajectory] = {}
    for tr in trajectories:
        best = chosen.get(tr.method)
        if best is None or (tr.success and not best.success):
            chosen[tr.method] = tr
    return list(chosen.values())


def agent_success(world: World, trajectories: Sequence[Trajectory]) -> dict[str, Any] | None:
    """The success of QCON runs over seeds and entry phases, with its 95 % interval.

    Runs are grouped by their ``seed`` (runs without one form one seed). Every seed must have the
    same number of runs (else ``None``: no interval can be given). When every seed entered at the
    same ``phase`` values, the figures over safe phases use
    :func:`~stealthsim.planners.search.entry_safety` at those phases
    (:func:`stealthsim.methods.success_over_seeds`).
    """
    from stealthsim.methods import success_over_seeds

    return success_over_seeds(world, trajectories)


def write_report(
    world: World,
    out_dir: str | os.PathLike[str],
    trajectories: Sequence[Trajectory] = (),
    *,
    title: str | None = None,
    notes: Sequence[str] = (),
    animation: bool = True,
    max_frames: int = REPORT_FRAMES,
    dpi: float = 100,
    progress: Callable[[str, int, int], None] | None = None,
) -> Path:
    """Write ``out_dir/index.html`` (interactive), ``out_dir/static.html`` and their files.

    Parameters
    ----------
    world
        The compiled level.
    out_dir
        Folder to write into (created if needed).
    trajectories
        Paths of any methods; each method gets its own picture and rows in the metrics table.
    title
        Page title (default: the level name).
    notes
        Extra lines shown under the title (e.g. how the paths were produced).
    animation
        Embed a GIF of one run per method (at most ``max_frames`` steps) in ``static.html``.
    dpi
        Resolution of the stills.
    progress
        Called as ``progress(stage, done, total)`` while rendering the animation and the pictures.

    Returns
    -------
    Path
        The ``index.html`` written (the interactive page).
    """
    from stealthsim import render

    out = Path(out_dir)
    trajectories = list(trajectories)

    def step(stage: str, done: int, total: int) -> None:
        if progress is not None:
            progress(stage, done, total)

    methods: dict[str, list[Trajectory]] = {}
    for tr in trajectories:
        methods.setdefault(tr.method, []).append(tr)
    rows = []
    for method, runs in methods.items():
        for i, tr in enumerate(runs):
            rows.append({"method": method, "run": i, **run_metrics(tr, world)})
    means = {  # over every run of the method: the table's mean row says so
        m: summarize_runs(
            [r["success"] for r in rows if r["method"] == m],
            [r for r in rows if r["method"] == m],
            "all",
        )
        for m in methods
    }
    for m in methods:  # what the method's entry adds (QCON: its success over seeds and phases)
        entry = REGISTRY.get(m)
        if entry is not None and entry.report_row is not None:
            means[m].update(entry.report_row(world, methods[m]))

    pictures: list[tuple[str, str, bytes]] = []  # (section id, caption, png)
    total = 1 + len(methods) + (1 if trajectories else 0)
    done = 0
    fig = render.render_level(world, dpi=dpi)
    pictures.append(
        (
            "level",
            "The level: how often each cell is seen over the horizon, camera sweeps, guard routes.",
            _png(fig, dpi),
        )
    )
    done += 1
    step("pictures", done, total)
    stems = unique_stems(methods)  # a method name from a file never chooses the path
    for method, runs in methods.items():
        fig = render.render_level(
            world,
            trajectories=runs,
            dpi=dpi,
            title=f"{world.name}: {method} ({len(runs)} run{'s' if len(runs) != 1 else ''})",
        )
        entry = REGISTRY.get(method)
        if entry is not None and entry.draw_paths is not None:
            entry.draw_paths(fig, world, means[method])
        pictures.append(
            (
                f"paths-{stems[method]}",
                f"{method}: paths coloured by time; circles where the player stood still.",
                _png(fig, dpi),
            )
        )
        done += 1
        step("pictures", done, total)
    if trajectories:
        fig = render.render_heatmap(world, trajectories, dpi=dpi)
        pictures.append(
            (
                "heatmap",
                "Risk heatmap, one panel per method (methods are never pooled): share of the "
                "method's runs through each cell, and where its runs were caught.",
                _png(fig, dpi),
            )
        )
        done += 1
        step("pictures", done, total)

    gif: bytes | None = None
    if animation:
        shown = _pick_for_animation(trajectories)
        ends = [int(tr.points[-1, 0]) for tr in shown if len(tr.points)]
        t1 = min(max(ends) if ends else world.horizon - 1, max_frames - 1)
        result = render.animate(
            world,
            out / "animation.gif",
            shown,
            t0=0,
            t1=t1,
            dpi=64,
            progress=lambda d, n: step("animation", d, n),
        )
        gif = result.path.read_bytes()

    for key, _, data in pictures:
        write_bytes(out / f"{key}.png", data)
    write_json(
        out / "stats.json",
        {"level": world.name, "keys": list(METRIC_KEYS), "rows": rows, "means": means},
    )
    if trajectories:
        save_trajectories(out / "trajectories.json", trajectories)
    name = title or world.name
    write_text(out / STATIC_PAGE, _page(world, name, notes, pictures, rows, means, gif))
    page = _interactive_page(world, name, notes, methods, rows, means)
    return write_text(out / "index.html", page)


def _head(world: World, title: str, notes: Sequence[str], css: str) -> list[str]:
    """The start of either page: document head, title, the level's facts and the notes."""
    esc = html.escape
    counts = [(k.name, int((world.enemy_kind == k.code).sum())) for k in KINDS]
    enemies = ", ".join(f"{n} {name}{'s' if n != 1 else ''}" for name, n in counts)
    facts = (
        f"{world.width} × {world.height} cells, horizon {world.horizon} steps, "
        f"{enemies}; {100.0 * world.fov.mean():.1f}% of cell-steps seen"
    )
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{esc(title)} – stealthsim report</title>",
        f"<style>{css}</style></head><body>",
        f"<header><h1>{esc(title)}</h1><p class=facts>{esc(facts)}</p>",
    ]
    parts += [f"<p class=note>{esc(n)}</p>" for n in notes]
    return parts


def _interactive_page(
    world: World,
    title: str,
    notes: Sequence[str],
    methods: dict[str, list[Trajectory]],
    rows: list[dict[str, Any]],
    means: dict[str, dict[str, Any]],
) -> str:
    """``index.html``: the time-scrubbing viewer of every run, then the metrics."""
    from stealthsim.interactive import VIEWER_CSS, viewer_html

    parts = _head(world, title, notes, _CSS + VIEWER_CSS)
    parts.append(
        '<nav><a href="#viewer">over time</a> · <a href="#metrics">metrics</a> · '
        f'<a href="{STATIC_PAGE}">pictures and film</a></nav></header><main>'
    )
    parts.append(
        '<section id="viewer"><h2>The level over time</h2>'
        + viewer_html(world, methods)
        + "</section>"
    )
    parts.append(_table(rows, means))
    parts.append(_notes(means))
    parts.append(_help())
    parts.append(_footer(world))
    return "\n".join(parts) + "\n"


def _page(
    world: World,
    title: str,
    notes: Sequence[str],
    pictures: list[tuple[str, str, bytes]],
    rows: list[dict[str, Any]],
    means: dict[str, dict[str, Any]],
    gif: bytes | None,
) -> str:
    """``static.html``: the pictures (level, paths per method, heatmap), metrics and the film."""
    esc = html.escape
    parts = _head(world, title, notes, _CSS)
    parts.append(
        '<nav><a href="index.html">over time</a> · '
        '<a href="#level">level</a> · <a href="#metrics">metrics</a>'
        + (' · <a href="#heatmap">heatmap</a>' if any(p[0] == "heatmap" for p in pictures) else "")
        + (' · <a href="#animation">animation</a>' if gif else "")
        + "</nav></header><main>"
    )

    def figure(key: str, caption: str, data: bytes) -> str:
        return (
            f'<figure id="{esc(key)}"><img src="{_data_uri(data, "image/png")}" '
            f'alt="{esc(caption)}"><figcaption>{esc(caption)}</figcaption></figure>'
        )

    level = [p for p in pictures if p[0] == "level"]
    paths = [p for p in pictures if p[0].startswith("paths-")]
    heat = [p for p in pictures if p[0] == "heatmap"]
    parts.append("<section><h2>Level</h2>" + "".join(figure(*p) for p in level) + "</section>")
    if paths:
        parts.append(
            "<section><h2>Paths by method</h2>" + "".join(figure(*p) for p in paths) + "</section>"
        )
    parts.append(_table(rows, means))
    parts.append(_notes(means))
    if heat:
        parts.append(
            "<section><h2>Risk heatmap</h2>" + "".join(figure(*p) for p in heat) + "</section>"
        )
    if gif:
        parts.append(
            '<section><h2>Animation</h2><figure id="animation">'
            f'<img src="{_data_uri(gif, "image/gif")}" alt="the level over time">'
            "<figcaption>Seen cells, enemies and one run per method over time."
            "</figcaption></figure></section>"
        )
    parts.append(_help())
    parts.append(_footer(world))
    return "\n".join(parts) + "\n"


def _help() -> str:
    esc = html.escape
    parts = ["<section><h2>What the numbers mean</h2><dl>"]
    for key in METRIC_KEYS:
        parts.append(f"<dt>{esc(key)}</dt><dd>{esc(METRIC_HELP[key])}</dd>")
    parts.append(
        "</dl><p class=note>Risk measures of Tremblay, Torres &amp; Verbrugge, "
        "“Measuring Risk in Stealth Games” (FDG 2014), normalised by the path's "
        "space-time length; formulas and choices in docs/metrics.md.</p></section>"
    )
    return "\n".join(parts)


def _footer(world: World) -> str:
    sha = str(world.meta.get("source_sha256") or "")
    footer = f"stealthsim {stealthsim.__version__}" + (f" · level sha256 {sha[:12]}" if sha else "")
    return f"</main><footer>{html.escape(footer)}</footer></body></html>"


def _notes(means: dict[str, dict[str, Any]]) -> str:
    """What each method says in words of its row (its entry's ``notes``), a section each.

    The first line is a paragraph, the rest a numbered list (the first-time player: its fair
    phases, then each unfair moment, numbered as on its picture).
    """
    esc = html.escape
    parts = []
    for method, row in means.items():
        entry = REGISTRY.get(method)
        lines = entry.notes(row) if entry is not None and entry.notes is not None else []
        if not lines:
            continue
        items = "".join(f"<li>{esc(line.strip())}</li>" for line in lines[1:])
        parts.append(
            f"<section class=method-notes><h2>{esc(entry.doc[:1].upper() + entry.doc[1:])} "
            f"({esc(method)})</h2><p>{esc(lines[0])}.</p>"
            + (f"<ol>{items}</ol>" if items else "")
            + "</section>"
        )
    return "".join(parts)


def _table(rows: list[dict[str, Any]], means: dict[str, dict[str, Any]]) -> str:
    esc = html.escape
    if not rows:
        return (
            '<section id="metrics"><h2>Metrics</h2><p>No paths were given or found.</p></section>'
        )
    head = "".join(f'<th title="{esc(METRIC_HELP[k])}">{esc(k)}</th>' for k in METRIC_KEYS)
    out = [
        '<section id="metrics"><h2>Metrics</h2>',
        "<p>Means per method over all its runs first, then every run. Hover a column for its "
        "meaning.</p>",
        "<div class=scroll><table><thead><tr><th>method</th><th>run</th><th>success</th>"
        f"<th>reason</th>{head}</tr></thead><tbody>",
    ]
    notes = []
    for method, m in means.items():
        rate = m["success_rate"]
        cells = "".join(f"<td>{_fmt(m[summary_key(k, 'all')])}</td>" for k in METRIC_KEYS)
        shown = f"{_fmt(100.0 * rate if rate is not None else None)}%"
        summary = m.get("success")
        if summary is not None:  # the agent: over seeds and phases, with its interval
            from stealthsim.intervals import format_success

            lo, hi = summary["interval"]
            label = "single seed" if summary["single_seed"] else f"{summary['seeds']} seeds"
            shown = f"{summary['success_rate'] * 100:.0f}% [{lo * 100:.0f}–{hi * 100:.0f}%] {label}"
            how = (
                "bootstrap over seeds"
                if summary["interval_method"] != "Wilson"
                else "Wilson interval over the runs of one seed"
            )
            notes.append(f"{method}: {format_success(summary)} (95 % interval: {how}).")
        entry = REGISTRY.get(method)
        verdict = entry.verdict(m) if entry is not None and entry.verdict is not None else None
        if verdict is not None:  # whether the number measures the level or the method
            shown += f" · {verdict['kind']}"
            notes.append(f"{method} verdict: {verdict['sentence']}.")
        out.append(
            f"<tr class=mean><td>{esc(method)}</td><td>mean of {m['runs']}</td>"
            f"<td>{esc(shown)}</td><td></td>"
            f"{cells}</tr>"
        )
    for r in rows:
        cells = "".join(f"<td>{_fmt(r[k])}</td>" for k in METRIC_KEYS)
        out.append(
            f"<tr><td>{esc(r['method'])}</td><td>{r['run']}</td>"
            f"<td>{_fmt(r['success'])}</td><td>{esc(r['reason'])}</td>{cells}</tr>"
        )
    out.append("</tbody></table></div>")
    out += [f"<p class=note>{esc(n)}</p>" for n in notes]
    out.append("</section>")
    return "".join(out)


_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:0;color:#222;
background:#fafaf7}
header,main,footer{max-width:1100px;margin:0 auto;padding:0 1.2rem}
header{padding-top:1rem}h1{margin:.3rem 0;font-size:1.6rem}h2{font-size:1.2rem;
border-bottom:1px solid #ddd;padding-bottom:.2rem;margin-top:2rem}
.facts{color:#555;margin:.2rem 0}.note{color:#666;font-size:.9rem}
nav a{color:#1f5fbf;text-decoration:none}
figure{margin:1rem 0}figure img{max-width:100%;height:auto;border:1px solid #e2e2dc;
background:white}figcaption{color:#555;font-size:.9rem}
.scroll{overflow-x:auto}table{border-collapse:collapse;font-size:.8rem;white-space:nowrap}
th,td{border:1px solid #ddd;padding:.25rem .45rem;text-align:right}
th{background:#f0efe9;cursor:help}td:nth-child(-n+4),th:nth-child(-n+4){text-align:left}
tr.mean td{background:#eef4fb;font-weight:600}
dl{display:grid;grid-template-columns:max-content 1fr;gap:.2rem 1rem}dt{font-family:monospace}
dd{margin:0;color:#444}footer{color:#888;font-size:.8rem;padding:2rem 1.2rem}
"""

__all__ = ["REPORT_FRAMES", "STATIC_PAGE", "agent_success", "write_report"]
