"""The interactive view of a level: one HTML fragment that scrubs the world and every run in time.

:func:`page_data` turns a :class:`~stealthsim.world.World` and the runs of each method into a
compact, JSON-ready dict: walls, goal and every compiled fov frame bit-packed
(:func:`numpy.packbits`, row-major ``[t, y, x]``) and base64-encoded, enemy poses as base64
little-endian int16 (x and y in 1/100 cell, heading in 1/10 degree), and each run as a list of
small integers: its position at every whole step in 1/10 cell, sampled by
:func:`stealthsim.metrics.sample_points` (the metrics' own sampling). :func:`viewer_html` embeds
that data with a small plain-JavaScript canvas viewer (``interactive.js`` beside this module): the
level drawn once, a time slider with play/pause showing the seen cells, enemies and cones of step
``t`` (steps past the compiled horizon through the one time rule, :meth:`World.time_index`), runs
with their trails in the method colours, a toggle per method and a hover with each cell's share of
seen steps. No network, no library: the page opens offline.

The viewer honours ``#t=37`` in the address and writes what it drew onto ``<body>``
(``data-t``, ``data-row``, ``data-positions``) so a browser test can read it back.
"""

from __future__ import annotations

import base64
import html
import json
from collections.abc import Mapping, Sequence
from importlib import resources
from typing import Any

import numpy as np

from stealthsim.metrics import sample_points
from stealthsim.render.kinds import KIND_DRAWINGS, kind_drawing
from stealthsim.render.style import COLORS, method_style
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: Run positions are stored in 1/RUN_SCALE cell (floored, so the cell of a stored point is the
#: cell of the true one); enemy x, y in 1/POSE_SCALE cell and headings in 1/HEADING_SCALE degree.
RUN_SCALE, POSE_SCALE, HEADING_SCALE = 10, 100, 10

#: matplotlib line styles as canvas dash patterns (in line widths).
_DASHES = {"-": [], "--": [4, 2.5], "-.": [4, 2, 1, 2], ":": [1, 2]}


def pack_bits(mask: np.ndarray) -> str:
    """base64 of a bool array bit-packed in C order, most significant bit first."""
    return base64.b64encode(np.packbits(np.asarray(mask, dtype=bool).ravel())).decode("ascii")


def unpack_bits(data: str, shape: Sequence[int]) -> np.ndarray:
    """The bool array of ``shape`` that :func:`pack_bits` encoded."""
    n = int(np.prod(shape))
    bits = np.unpackbits(np.frombuffer(base64.b64decode(data), dtype=np.uint8), count=n)
    return bits.astype(bool).reshape(tuple(shape))


def _int16(values: np.ndarray) -> str:
    return base64.b64encode(np.asarray(values).astype("<i2").tobytes()).decode("ascii")


def _enemy_poses(world: World) -> str:
    poses = np.asarray(world.enemies, dtype=np.float64)
    scaled = np.stack(
        [
            np.round(poses[..., 0] * POSE_SCALE),
            np.round(poses[..., 1] * POSE_SCALE),
            np.round(np.mod(poses[..., 2], 360.0) * HEADING_SCALE),
        ],
        axis=-1,
    )
    return _int16(scaled)


def _run(world: World, tr: Trajectory) -> dict[str, Any] | None:
    """One run: first step and positions at every whole step, or None when it has no points."""
    if len(tr.points) == 0:
        return None
    t, xy, _ = sample_points(tr.points, world)
    xy = np.clip(xy, 0.0, [world.width - 1e-9, world.height - 1e-9])
    ints = np.floor(xy * RUN_SCALE).astype(np.int64)
    return {
        "t0": int(t[0]),
        "xy": [int(v) for v in ints.ravel()],
        "reason": tr.reason,
        "success": bool(tr.success),
    }


def page_data(world: World, runs: Mapping[str, Sequence[Trajectory]]) -> dict[str, Any]:
    """Everything the viewer draws, JSON-ready and compact.

    Parameters
    ----------
    world
        The compiled level.
    runs
        Each method's runs, in the order the toggles should list them.

    Returns
    -------
    dict
        ``width``, ``height``, ``horizon`` (compiled steps T), ``period``, ``steps`` (slider
        length: the horizon, or longer when a run lasts longer), ``walls``, ``goal`` and ``fov``
        (:func:`pack_bits`), ``enemies`` (kind, range, fov and base64 int16 ``poses``),
        ``methods`` (name, colour, dash pattern and runs) and the drawing ``colors``.
    """
    methods = []
    last = world.horizon - 1
    for name, trs in runs.items():
        color, style = method_style(name)
        encoded = [r for r in (_run(world, tr) for tr in trs) if r is not None]
        for r in encoded:
            last = max(last, r["t0"] + len(r["xy"]) // 2 - 1)
        methods.append(
            {"name": name, "color": color, "dash": _DASHES.get(style, []), "runs": encoded}
        )
    return {
        "name": world.name,
        "width": world.width,
        "height": world.height,
        "horizon": world.horizon,
        "period": world.period,
        "exact_steps": world.exact_steps,
        "steps": last + 1,
        "walls": pack_bits(world.walls),
        "goal": pack_bits(world.goal),
        "fov": pack_bits(world.fov),
        "start": [int(v) for v in world.start],
        "goal_xy": [float(v) for v in world.goal_xy],
        "enemies": {
            "kind": [kind_drawing(k).code for k in world.enemy_kind],
            "range": [float(r) for r in world.enemy_range],
            "fov": [float(f) for f in world.enemy_fov],
            "poses": _enemy_poses(world),
        },
        "scale": {"run": RUN_SCALE, "pose": POSE_SCALE, "heading": HEADING_SCALE},
        "methods": methods,
        "colors": {
            k: COLORS[k] for k in ("floor", "wall", "seen", "goal", "start", "caught", "grid")
        },
        # each enemy kind's look, by code (the same table the pictures draw from)
        "kinds": {str(d.code): {"color": d.color, "marker": d.marker} for d in KIND_DRAWINGS},
    }


def _script() -> str:
    return resources.files("stealthsim").joinpath("interactive.js").read_text(encoding="utf-8")


def viewer_html(world: World, runs: Mapping[str, Sequence[Trajectory]]) -> str:
    """The viewer as an HTML fragment: controls, canvas, embedded data and script.

    Put it inside ``<body>`` together with :data:`VIEWER_CSS`; one viewer per page.
    """
    data = json.dumps(page_data(world, runs), separators=(",", ":"), sort_keys=True)
    # JSON inside <script> must neither close the element ("</script>") nor open a comment
    # ("<!--" would swallow the rest of the page): escape every <, > and & (still the same JSON)
    data = data.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")
    controls = (
        '<div class=ss-controls><button id=ss-play type=button aria-label="play">&#9654;</button>'
        '<input id=ss-slider type=range min=0 value=0 step=1 aria-label="time step">'
        "<output id=ss-time>t = 0</output>"
        "<label>speed <select id=ss-speed><option value=5>5</option>"
        "<option value=10 selected>10</option><option value=25>25</option>"
        "<option value=60>60</option></select> steps/s</label></div>"
    )
    return (
        f"<div class=ss-viewer>{controls}"
        '<div class=ss-stage><canvas id=ss-canvas aria-label="the level at step t"></canvas>'
        "<div id=ss-tip class=ss-tip hidden></div></div>"
        "<div id=ss-methods class=ss-methods></div>"
        f"<p class=note id=ss-note>{html.escape(_legend_note(world))}</p></div>"
        f'<script type="application/json" id="ss-data">{data}</script>'
        f"<script>{_script()}</script>"
    )


def _legend_note(world: World) -> str:
    note = (
        "Orange: cells seen at step t; cones: each enemy's view (walls block it). Lines: each "
        "run's trail up to t, a dot where it is at t. Hover a cell for how often it is seen. "
        "Keys: ← → step, space play/pause."
    )
    if world.exact_steps is not None:
        note += (
            f" Steps from {world.exact_steps} on repeat the last {world.period} compiled steps "
            "(an approximation: the enemies' period is longer than the horizon)."
        )
    return note


VIEWER_CSS = """
.ss-viewer{margin:1rem 0}.ss-controls{display:flex;gap:.6rem;align-items:center;flex-wrap:wrap;
margin-bottom:.5rem}#ss-slider{flex:1;min-width:200px}#ss-play{width:2.4rem;height:2rem;
font-size:1rem;cursor:pointer}#ss-time{font-variant-numeric:tabular-nums;min-width:11rem}
.ss-stage{position:relative;display:inline-block;max-width:100%}#ss-canvas{display:block;
max-width:100%;border:1px solid #e2e2dc;background:white;cursor:crosshair}
.ss-tip{position:absolute;pointer-events:none;background:rgba(34,34,34,.9);color:white;
font-size:.8rem;padding:.2rem .45rem;border-radius:3px;white-space:nowrap}
.ss-methods{display:flex;gap:1.2rem;flex-wrap:wrap;margin:.5rem 0;font-size:.9rem}
.ss-methods label{cursor:pointer}.ss-swatch{display:inline-block;width:1.6rem;height:0;
vertical-align:middle;margin:0 .3rem;border-top:3px solid}
"""

__all__ = ["VIEWER_CSS", "pack_bits", "page_data", "unpack_bits", "viewer_html"]
