"""Pictures of levels, paths and risk: stills, heatmaps and films (the only matplotlib package).

Every function builds its own :class:`~matplotlib.figure.Figure` on an Agg canvas and returns it
(or writes a file); nothing here touches pyplot's global figure list or calls ``show()``, so
rendering is headless whatever backend the process uses, and figures are freed like any object.
When nothing else chose a backend, importing this package selects Agg before pyplot can be
imported, so other code in a headless run stays headless too.

Everything is drawn from the :class:`~stealthsim.world.World` alone (never the level file), so a
world loaded from ``.npz`` draws exactly like one compiled from YAML. One module per job:

- :mod:`~stealthsim.render.style`: colours, colour maps, method styles, end markers;
- :mod:`~stealthsim.render.map`: figure and axes, the level (walls, seen cells, cones, sweep arcs,
  guard routes, goal, start, scale bar);
- :mod:`~stealthsim.render.paths`: trajectories on the map, and :func:`render_level`;
- :mod:`~stealthsim.render.runs`: one method's runs (:func:`render_method_runs`) and one run of
  each method (:func:`render_comparison`);
- :mod:`~stealthsim.render.layout`: the scale bar and labels placed where they hide nothing;
- :mod:`~stealthsim.render.charts`: :func:`render_heatmap` (many runs), the learning curve of
  ``stealthsim train`` and the plots of ``stealthsim sweep``;
- :mod:`~stealthsim.render.animate`: GIF and MP4 films (:func:`animate`);
- :mod:`~stealthsim.render.files`: formats, reproducible bytes, atomic files.

What the heatmaps count (:func:`~stealthsim.metrics.visit_counts`,
:func:`~stealthsim.metrics.end_counts`) is in :mod:`stealthsim.metrics`.

Conventions: y points up and cells are square (``aspect="equal"``, extent ``0..W`` x ``0..H`` in
world units, so a cell ``(x, y)`` covers ``[x, x+1] x [y, y+1]``); time is shown with one colour
map (``viridis``, steps since each run's entry) for one method's runs, and methods with their own
colour and line style (time as dots) when several are compared; files are written atomically
(:func:`stealthsim.io.atomic_path`).
"""

from __future__ import annotations

import os
import sys

import matplotlib

from stealthsim.render.animate import (
    AnimationResult,
    animate,
    check_animation,
    ffmpeg_available,
)
from stealthsim.render.charts import (
    render_heatmap,
    render_learning_curve,
    render_sweep_heatmap,
    render_sweep_lines,
)
from stealthsim.render.diff import render_diff as render_diff
from stealthsim.render.files import (
    ANIMATION_FORMATS,
    FORMATS,
    figure_bytes,
    figure_rgb,
    save_figure,
    save_figures,
)
from stealthsim.render.paths import no_path_reason, render_level
from stealthsim.render.runs import pick_run, render_comparison, render_method_runs
from stealthsim.render.style import COLORS, METHOD_STYLE, method_style

# None of the imports above loads pyplot. Choose Agg before anything can, unless a backend was
# asked for (MPLBACKEND, as Jupyter sets it) or pyplot is already in use.
if "matplotlib.pyplot" not in sys.modules and not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")

__all__ = [
    "ANIMATION_FORMATS",
    "AnimationResult",
    "COLORS",
    "FORMATS",
    "METHOD_STYLE",
    "animate",
    "check_animation",
    "ffmpeg_available",
    "figure_bytes",
    "figure_rgb",
    "method_style",
    "no_path_reason",
    "pick_run",
    "render_comparison",
    "render_heatmap",
    "render_learning_curve",
    "render_level",
    "render_method_runs",
    "render_sweep_heatmap",
    "render_sweep_lines",
    "save_figure",
    "save_figures",
]
