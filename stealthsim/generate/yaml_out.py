"""From a finished draft to level text: the random symmetry, the wall rectangles and the YAML.

:func:`_level_data` turns the canonical-frame draft by a random symmetry of the rectangle and
returns the level as YAML-keyed data; :func:`_rects` merges wall cells into rectangles; and
:func:`_yaml` writes the data in the shipped levels' layout (flow style for short items).
"""

from __future__ import annotations

import math

import numpy as np

from stealthsim.constants import HEADING_NAMES
from stealthsim.generate.draft import _Camera, _Draft, _Guard
from stealthsim.generate.options import MIN_HORIZON


def _level_data(
    name: str,
    draft: _Draft,
    guards: list[_Guard],
    cameras: list[_Camera],
    transpose: bool,
    rng: np.random.Generator,
) -> dict:
    """The level as YAML-keyed data, after a random symmetry of the rectangle."""
    walls = draft.walls.T if transpose else draft.walls
    h, w = walls.shape
    flip_x, flip_y = bool(rng.random() < 0.5), bool(rng.random() < 0.5)
    if flip_x:
        walls = walls[:, ::-1]
    if flip_y:
        walls = walls[::-1, :]

    def cell(p: tuple[int, int]) -> list[float]:
        x, y = (p[1], p[0]) if transpose else p
        x, y = (w - 1 - x if flip_x else x), (h - 1 - y if flip_y else y)
        return [x + 0.5, y + 0.5]

    def angle(a: int) -> int:
        a = 90 - a if transpose else a
        a = 180 - a if flip_x else a
        return -a if flip_y else a

    data: dict = {
        "version": 1,
        "name": name,
        "size": [w, h],
        "horizon": MIN_HORIZON,
        "start": {
            "at": cell(draft.start),
            "heading": HEADING_NAMES[angle(90 * draft.heading) // 90 % 4],
        },
        "goal": {"at": cell(draft.goal), "radius": 1.0},
        "walls": [{"rect": list(r)} for r in _rects(np.ascontiguousarray(walls))],
    }
    if cameras:
        data["cameras"] = []
        for cam in cameras:
            entry: dict = {"at": cell(cam.cell), "range": cam.range, "fov": cam.fov}
            if cam.sweep is not None:
                a, b = angle(cam.sweep[0]), angle(cam.sweep[1])
                shift = 360 * math.floor(a / 360)  # 'from' in [0, 360), the sweep unchanged
                entry["sweep"] = {"from": a - shift, "to": b - shift, "period": cam.period}
            else:
                entry["heading"] = angle(cam.heading or 0) % 360
            data["cameras"].append(entry)
    if guards:
        data["guards"] = [
            {
                "path": [cell(p) for p in g.path],
                "speed": g.speed,
                "mode": g.route.mode,
                "range": g.range,
                "fov": g.fov,
            }
            for g in guards
        ]
    return data


def _rects(walls: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Wall cells as rectangles ``(x, y, width, height)``: row runs merged upwards."""
    h, w = walls.shape
    open_: dict[tuple[int, int], int] = {}  # (x0, x1) -> first row
    rects = []
    for y in range(h + 1):
        runs: list[tuple[int, int]] = []
        if y < h:
            d = np.diff(np.concatenate([[0], walls[y].astype(np.int8), [0]]))
            starts, ends = np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist()
            runs = list(zip(starts, ends, strict=True))
        for run in list(open_):
            if run not in runs:
                y0 = open_.pop(run)
                rects.append((run[0], y0, run[1] - run[0], y - y0))
        for run in runs:
            open_.setdefault(run, y)
    return sorted(rects, key=lambda r: (r[1], r[0]))


def _num(v: float | int) -> str:
    return repr(float(v)) if isinstance(v, float) else str(int(v))


def _point(p: list[float]) -> str:
    return f"[{_num(p[0])}, {_num(p[1])}]"


def _yaml(data: dict) -> str:
    """The level data as YAML in the shipped levels' layout (flow style for short items)."""
    lines = [
        f"version: {data['version']}",
        f"name: {data['name']}",
        f"size: [{data['size'][0]}, {data['size'][1]}]",
        f"horizon: {data['horizon']}",
        f"start: {{at: {_point(data['start']['at'])}, heading: {data['start']['heading']}}}",
        f"goal: {{at: {_point(data['goal']['at'])}, radius: {_num(data['goal']['radius'])}}}",
        "walls:",
    ]
    lines += [f"  - rect: [{', '.join(str(v) for v in wall['rect'])}]" for wall in data["walls"]]
    if data.get("cameras"):
        lines.append("cameras:")
        for cam in data["cameras"]:
            lines += [
                f"  - at: {_point(cam['at'])}",
                f"    range: {cam['range']}",
                f"    fov: {cam['fov']}",
            ]
            if "sweep" in cam:
                s = cam["sweep"]
                sweep = f"{{from: {s['from']}, to: {s['to']}, period: {s['period']}}}"
                lines.append(f"    sweep: {sweep}")
            else:
                lines.append(f"    heading: {cam['heading']}")
    if data.get("guards"):
        lines.append("guards:")
        for g in data["guards"]:
            flow = f"  - path: [{', '.join(_point(p) for p in g['path'])}]"
            if len(flow) <= 99:
                lines.append(flow)
            else:
                lines.append("  - path:")
                lines += [f"      - {_point(p)}" for p in g["path"]]
            lines += [
                f"    speed: {_num(g['speed'])}",
                f"    mode: {g['mode']}",
                f"    range: {g['range']}",
                f"    fov: {g['fov']}",
            ]
    if data.get("expect"):
        e = data["expect"]
        lines += [
            "expect:",
            f"  solvable: {str(e['solvable']).lower()}",
            f"  safe_phases: {{min: {_num(e['safe_phases']['min'])}}}",
        ]
    return "\n".join(lines) + "\n"
