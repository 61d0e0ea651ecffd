"""Success rates with their uncertainty.

Wilson intervals, a bootstrap over training seeds, and the one summary every command reports for a
trained agent (over seeds and entry phases).

A greedy QCON replay is deterministic, so a trained model's runs differ only by entry phase; what
varies between trainings is the seed. Its success rate is therefore reported over **seeds and
phases**: the mean over every (seed, phase) run, with a 95 % interval that

* bootstraps over seeds (resampling whole seeds, i.e. whole trainings, with replacement) when
  there are two seeds or more: the spread a designer would see by training again;
* is the Wilson score interval over the runs when there is one seed: it only covers which phases
  happened to be sampled, not how another training would do, so it is labelled *single seed*.

Pure numpy, deterministic (the bootstrap has a fixed internal seed).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = [
    "BOOTSTRAP",
    "WILSON",
    "format_success",
    "seed_bootstrap_interval",
    "success_summary",
    "wilson_interval",
]

#: ``interval_method`` values of :func:`success_summary`.
BOOTSTRAP = "bootstrap over seeds"
WILSON = "Wilson"


def wilson_interval(successes: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval of ``successes`` out of ``n`` trials (95 % for ``z = 1.96``).

    ``(0.0, 1.0)`` when ``n == 0`` (nothing measured, nothing excluded).
    """
    if n < 0 or not 0 <= successes <= max(n, 0):
        raise ValueError(f"need 0 <= successes <= n, got {successes} of {n}")
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / denom
    # the ends are exact at 0 and n; clamp the float noise around them
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)
    return float(lo), float(hi)


def seed_bootstrap_interval(
    per_seed_successes: Sequence[int],
    per_seed_runs: Sequence[int],
    resamples: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> tuple[float, float]:
    """Percentile bootstrap interval of the pooled success rate, resampling whole seeds.

    Each resample draws as many seeds as there are, with replacement, and takes the pooled rate
    ``sum(successes) / sum(runs)`` of the drawn seeds (the mean over seeds and phases when every
    seed has the same runs). The interval lies within the smallest and largest per-seed rate; with
    every seed equal it has zero width. Deterministic: the resampling uses its own
    ``numpy.random.default_rng(seed)``.
    """
    s = np.asarray(per_seed_successes, dtype=np.float64)
    n = np.asarray(per_seed_runs, dtype=np.float64)
    if s.ndim != 1 or s.shape != n.shape or len(s) == 0:
        raise ValueError("need one success count and one run count per seed (at least one seed)")
    if np.any(n <= 0) or np.any(s < 0) or np.any(s > n):
        raise ValueError("every seed needs runs > 0 and 0 <= successes <= runs")
    if resamples < 1:
        raise ValueError(f"resamples must be >= 1, got {resamples}")
    rates = s / n
    if np.all(rates == rates[0]):
        return float(rates[0]), float(rates[0])
    rng = np.random.default_rng(seed)
    pick = rng.integers(0, len(s), size=(resamples, len(s)))
    pooled = s[pick].sum(axis=1) / n[pick].sum(axis=1)
    tail = (1.0 - level) / 2.0 * 100.0
    lo, hi = np.percentile(pooled, [tail, 100.0 - tail])
    # percentiles of weighted means of the seed rates stay within them; clamp rounding only
    lo = min(max(float(lo), float(rates.min())), float(rates.max()))
    hi = min(max(float(hi), float(rates.min())), float(rates.max()))
    return lo, hi


def _rates(block: np.ndarray) -> tuple[float, list[float], list[float], str]:
    """Mean, 95 % interval, per-seed rates and the interval's method of ``block [seeds, runs]``."""
    k, r = block.shape
    wins = block.sum(axis=1).astype(int)
    mean = float(block.mean())
    if k >= 2:
        lo, hi = seed_bootstrap_interval(wins, [r] * k)
        method = BOOTSTRAP
    else:
        lo, hi = wilson_interval(int(wins[0]), r)
        method = WILSON
    return mean, [_round(lo), _round(hi)], [_round(w / r) for w in wins], method


def success_summary(
    outcomes: Sequence[Sequence[bool]], safe: Sequence[bool] | None = None
) -> dict[str, Any]:
    """An agent's success over training seeds and entry phases.

    Parameters
    ----------
    outcomes
        ``outcomes[seed][run]``: whether the greedy run of that seed's model at that entry phase
        reached the goal. Every seed has the same runs (the same entry phases).
    safe
        ``safe[run]``: whether the exact search can reach the goal unseen when entering at that
        run's phase (:func:`stealthsim.planners.search.entry_safety`), or ``None``.

    Returns
    -------
    dict
        ``success_rate`` (mean over seeds and phases), ``interval`` ``[lo, hi]`` (95 %),
        ``interval_method`` (``"bootstrap over seeds"`` with two seeds or more, else
        ``"Wilson"``, over the runs), ``seeds``, ``runs_per_seed``, ``per_seed`` (each seed's
        rate), ``single_seed``; and over the phases where the start is safe: ``safe_phases``
        (how many), ``safe_phase_share``, ``safe_success_rate``, ``safe_interval``,
        ``safe_per_seed`` (``None`` when ``safe`` is not given or no phase is safe; the counts
        are ``None`` only without ``safe``).
    """
    block = np.array([[bool(x) for x in row] for row in outcomes], dtype=bool)
    if block.ndim != 2 or block.shape[0] == 0 or block.shape[1] == 0:
        raise ValueError("need outcomes[seed][run] with at least one seed and one run per seed")
    k, r = block.shape
    mean, interval, per_seed, method = _rates(block)
    out: dict[str, Any] = {
        "success_rate": _round(mean),
        "interval": interval,
        "interval_method": method,
        "seeds": int(k),
        "runs_per_seed": int(r),
        "per_seed": per_seed,
        "single_seed": k == 1,
        "safe_phases": None,
        "safe_phase_share": None,
        "safe_success_rate": None,
        "safe_interval": None,
        "safe_per_seed": None,
    }
    if safe is not None:
        mask = np.array([bool(x) for x in safe], dtype=bool)
        if mask.shape != (r,):
            raise ValueError(f"safe has {mask.size} entries for {r} runs per seed")
        out["safe_phases"] = int(mask.sum())
        out["safe_phase_share"] = _round(mask.mean())
        if mask.any():
            s_mean, s_interval, s_per_seed, _ = _rates(block[:, mask])
            out["safe_success_rate"] = _round(s_mean)
            out["safe_interval"] = s_interval
            out["safe_per_seed"] = s_per_seed
    return out


def _pct(v: float) -> str:
    return f"{v * 100:.0f}%"


def format_success(summary: dict[str, Any]) -> str:
    """One line for people.

    E.g. ``success 72% [61–81%] over 4 seeds x 10 phases; 72% of safe phases (10/10 safe)``, or
    ``... over 10 phases (single seed)`` with one seed.
    """
    lo, hi = summary["interval"]
    runs = summary["runs_per_seed"]
    phases = f"{runs} phase{'s' if runs != 1 else ''}"
    over = (
        f"over {phases} (single seed)"
        if summary["single_seed"]
        else f"over {summary['seeds']} seeds x {phases}"
    )
    text = f"success {_pct(summary['success_rate'])} [{lo * 100:.0f}–{hi * 100:.0f}%] {over}"
    n_safe = summary.get("safe_phases")
    if n_safe is not None:
        tally = f"({n_safe}/{runs} safe)"
        if summary.get("safe_success_rate") is None:
            text += f"; no safe phase {tally}"
        else:
            text += f"; {_pct(summary['safe_success_rate'])} of safe phases {tally}"
    return text


def _round(v: float) -> float:
    # rates are rounded so JSON output carries no float noise
    return round(float(v), 9)
