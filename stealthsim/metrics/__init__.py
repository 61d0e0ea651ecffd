"""Risk and shape statistics of one trajectory in a World: pure functions, no I/O, no randomness.

The three risk measures are those of Tremblay, Torres & Verbrugge, "Measuring Risk in Stealth
Games" (FDG 2014), computed the way their public Unity tool (``Analyzer.ComputePathsDangerValues``,
``ComputePathsLoSValues``, ``ComputeCrazyness``) computes them, with that tool's known bugs fixed;
the full list of formulas and every choice is in ``docs/metrics.md``. In short, with ``p_t`` the
player's position at world step ``t``, ``e`` an enemy, and ``L`` the path's space-time length
``sum |dxy| + |dt|`` over consecutive points:

* ``danger      = (1/L) sum_t sum_e 1 / l(p_t, e_t)^2``, ``l`` the walkable grid distance
  (breadth-first, 4-connected, through free cells) between the two cells; ``danger3`` uses
  ``l^3``; ``danger_seen`` is ``danger3`` weighted by ``seen_count[p_t] / max(seen_count)``.
* ``line_of_sight = (1/L) sum_t sum_{e sees p_t} a / d^2``: ``d`` the distance from the player
  to the nearest cell ``e`` sees at ``t``, ``a`` 1 inside ``e``'s cone and falling off linearly
  outside it (towards 1/2 directly behind).
* ``near_miss   = (1/L) sum_t sum_{0<k<W} (W - k)^2 ([p_t seen at t - k] + [p_t seen at t + k])``.

Per-step sums run over the whole steps ``t0 <= t < t_end`` (each segment contributes its start,
as in the tool); positions between a trajectory's points are interpolated linearly, so continuous
RRT paths and cell-centre grid paths are measured alike. World time beyond the compiled horizon
repeats the enemies' cycle exactly as the agent's dynamics do (:meth:`World.time_index`).

Visibility is never re-derived here: seen cells come from ``World.fov`` and the per-enemy views
and sight lines from :mod:`stealthsim.world.visibility`.

The package, by job:

* :mod:`~stealthsim.metrics.series` -- sampling at whole steps, the walking distances and each
  measure's per-step term (:class:`StepSeries`, :func:`step_series`);
* :mod:`~stealthsim.metrics.stats` -- the metric names and meanings (:data:`METRIC_KEYS`,
  :data:`METRIC_HELP`) and one trajectory's summary (:func:`compute_stats`, :func:`summarize`)
  and its row (:func:`run_metrics`);
* :mod:`~stealthsim.metrics.counting` -- counts over many runs, what the heatmaps draw;
* :mod:`~stealthsim.metrics.summary` -- means over runs (:func:`summarize_runs`) and the success
  over training seeds (:func:`success_over_seeds`).

Everything is importable from ``stealthsim.metrics`` itself.
"""

from __future__ import annotations

from stealthsim.metrics.counting import end_counts, visit_counts
from stealthsim.metrics.series import (
    _FIELDS,  # noqa: F401  (tests read the distance-field cache)
    MAX_SAMPLED_STEPS,  # noqa: F401
    NEAR_MISS_WINDOW,
    NEAR_SEEN_CELLS,
    StepSeries,
    cone_weight,
    grid_distances,
    sample_points,
    step_series,
)
from stealthsim.metrics.stats import (
    HIDE_MIN_STEPS,
    METRIC_HELP,
    METRIC_KEYS,
    TrajectoryStats,
    compute_stats,
    heading_changes,
    run_metrics,
    stats_from_series,
    still_runs,
    summarize,
)
from stealthsim.metrics.summary import AVERAGES, success_over_seeds, summarize_runs, summary_key

__all__ = [
    "HIDE_MIN_STEPS",
    "METRIC_HELP",
    "METRIC_KEYS",
    "NEAR_MISS_WINDOW",
    "NEAR_SEEN_CELLS",
    "StepSeries",
    "TrajectoryStats",
    "compute_stats",
    "cone_weight",
    "grid_distances",
    "heading_changes",
    "sample_points",
    "step_series",
    "still_runs",
    "stats_from_series",
    "summarize",
    "run_metrics",
    "end_counts",
    "visit_counts",
    "AVERAGES",
    "success_over_seeds",
    "summarize_runs",
    "summary_key",
]
