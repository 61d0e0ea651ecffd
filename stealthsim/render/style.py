"""Colours, colour maps and line styles: how pictures show walls, enemies, methods and ends."""

from __future__ import annotations

#: Colours of the level's parts (walls, seen cells, goal, start, enemies, ends, cell grid).
COLORS: dict[str, str] = {
    "floor": "#f6f5f0",
    "wall": "#3a3a3a",
    "wall_edge": "#111111",
    "seen": "#ffae00",
    "goal": "#2ca02c",
    "start": "#1f5fbf",
    "camera": "#6a3d9a",
    "guard": "#c0262d",
    "caught": "#d62728",
    "timeout": "#7f7f7f",
    "grid": "#cbc8bb",
}
#: Colour and line style of each method; other methods cycle through :data:`_EXTRA_COLORS`.
METHOD_STYLE: dict[str, tuple[str, str]] = {
    "optimal": ("#111111", "-"),
    "qcon": ("#1f77b4", "-"),
    "rrt": ("#ff7f0e", "--"),
}
_EXTRA_COLORS = ("#17becf", "#e377c2", "#8c564b", "#bcbd22", "#7f7f7f")
TIME_CMAP = "viridis"
SEEN_CMAP = "YlOrRd"
VISITS_CMAP = "Blues"
SWEEP_CMAP = "viridis"
_HEADING_MARKER = (">", "^", "<", "v")
_CONE_POINTS = 24


def method_style(method: str) -> tuple[str, str]:
    """Colour and line style used for a method's paths."""
    if method in METHOD_STYLE:
        return METHOD_STYLE[method]
    i = sum(map(ord, method)) % len(_EXTRA_COLORS)
    return _EXTRA_COLORS[i], "-."


def _end_marker(reason: str) -> tuple[str, str, float]:
    """Marker, colour and size of where a run ended."""
    return {
        # a hexagon, not the goal area's star ("reached it" must not read as "the goal is here")
        # nor a diamond (the closest approach to an enemy)
        "goal": ("h", COLORS["goal"], 9.0),
        "caught": ("X", COLORS["caught"], 10.0),
        "collision": ("x", "black", 9.0),
        "timeout": ("s", COLORS["timeout"], 7.0),
        "no_path": ("o", "white", 9.0),
    }.get(reason, ("o", "#7f7f7f", 6.0))


#: How a run's end reads in a label and a legend.
END_WORDS: dict[str, str] = {
    "goal": "reached the goal",
    "caught": "caught",
    "collision": "hit a wall",
    "timeout": "timed out",
    "no_path": "no path",
}
