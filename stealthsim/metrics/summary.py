"""Run summaries: the one place a table or JSON averages a metric over several runs.

:func:`summarize_runs` gives the success rate and the mean of each metric over every run, the
successful runs or the runs entering at a safe phase (:data:`AVERAGES`), under a key that says
which (:func:`summary_key`, e.g. ``mean_steps_success``); every number is rounded to 9 decimals so
the JSON carries no summation-order noise. :func:`success_over_seeds` is the one success summary of
runs from several trained models: over seeds and entry phases, with its 95 % interval.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from stealthsim.metrics.stats import METRIC_KEYS

#: What :func:`summarize_runs` can average over, and how tables say it.
AVERAGES: dict[str, str] = {
    "all": "every run",
    "success": "the successful runs",
    "safe": "the runs entering at a safe phase",
}


def summary_key(key: str, over: str) -> str:
    """The name of the mean of ``key`` over ``over`` runs.

    ``summary_key("steps", "success")`` is ``"mean_steps_success"``.
    """
    if over not in AVERAGES:
        raise ValueError(f"over must be one of {', '.join(AVERAGES)}, got {over!r}")
    return f"mean_{key}_{over}"


def summarize_runs(
    successes: Sequence[bool],
    rows: Sequence[Mapping[str, Any]],
    over: str = "all",
    *,
    safe: Sequence[bool] | None = None,
    keys: Sequence[str] | None = None,
) -> dict[str, Any]:
    """Success rate and metric means of several runs, named by what they average over.

    Parameters
    ----------
    successes
        ``successes[i]``: whether run ``i`` reached the goal.
    rows
        ``rows[i]``: run ``i``'s metrics (:func:`summarize`, or any mapping of numbers).
    over
        ``"all"`` averages every run, ``"success"`` the successful ones (steps to the goal mean
        something only there), ``"safe"`` the runs whose ``safe[i]`` is true.
    safe
        Per run, whether it entered at a phase from which the exact search reaches the goal
        unseen (required for ``over="safe"``).
    keys
        The metrics to average (default :data:`METRIC_KEYS`).

    Returns
    -------
    dict
        ``runs``, ``successes``, ``success_rate`` (``None`` without runs), ``averaged_runs``
        (how many runs the means are over) and, for each key ``k``, ``mean_<k>_<over>``: the mean
        over those runs where ``k`` is a finite number (``None`` where it is for none). Every
        number is rounded to 9 decimals, so the JSON carries no summation-order noise.
    """
    n = len(rows)
    ok = np.array([bool(s) for s in successes], dtype=bool).reshape(-1)
    if len(ok) != n:
        raise ValueError(f"{len(ok)} successes for {n} rows")
    if over == "all":
        take = np.ones(n, dtype=bool)
    elif over == "success":
        take = ok
    elif over == "safe":
        if safe is None:
            raise ValueError("over='safe' needs safe, one flag per run")
        take = np.array([bool(s) for s in safe], dtype=bool).reshape(-1)
        if len(take) != n:
            raise ValueError(f"{len(take)} safe flags for {n} rows")
    else:
        raise ValueError(f"over must be one of {', '.join(AVERAGES)}, got {over!r}")
    names = list(METRIC_KEYS if keys is None else keys)
    values = np.full((n, len(names)), np.nan)
    for i, row in enumerate(rows):
        for j, key in enumerate(names):
            v = row.get(key)
            if v is not None and not isinstance(v, bool):
                values[i, j] = float(v)
    chosen = values[take]
    finite = np.isfinite(chosen)
    counts = finite.sum(axis=0)
    sums = np.where(finite, chosen, 0.0)
    out: dict[str, Any] = {
        "runs": n,
        "successes": int(ok.sum()),
        "success_rate": _round9(ok.sum() / n) if n else None,
        "averaged_runs": int(take.sum()),
    }
    for j, key in enumerate(names):
        mean = math.fsum(sums[:, j]) / counts[j] if counts[j] else None
        out[summary_key(key, over)] = None if mean is None else _round9(mean)
    return out


def success_over_seeds(
    runs: Sequence[Any], safe: Sequence[bool] | None = None
) -> dict[str, Any] | None:
    """:func:`~stealthsim.intervals.success_summary` of runs grouped by their training seed.

    Parameters
    ----------
    runs
        Trajectories (or their JSON objects), each tagged with the ``seed`` of the model that ran
        it; runs without one form one seed. Seeds come in the order they first appear.
    safe
        Per entry phase (a seed's run ``i`` entered at phase ``i``), whether the exact search
        reaches the goal unseen from there, or ``None``.

    Returns
    -------
    dict or None
        The success over seeds and entry phases with its interval, and over the safe phases;
        ``None`` without runs or when the seeds have different numbers of runs (no interval can
        be given).
    """
    from stealthsim.intervals import success_summary

    by_seed: dict[Any, list[bool]] = {}
    for run in runs:
        if isinstance(run, Mapping):
            seed, success = run.get("seed"), run["success"]
        else:
            seed, success = run.extra.get("seed"), run.success
        by_seed.setdefault(seed, []).append(bool(success))
    outcomes = list(by_seed.values())
    if not outcomes or len({len(o) for o in outcomes}) != 1:
        return None
    return success_summary(outcomes, None if safe is None else list(safe))


def _round9(v: float) -> float:
    return round(float(v), 9)
