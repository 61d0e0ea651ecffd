"""An agent judged on sets of levels it never trained on: the figures behind the docs' tables.

:func:`evaluate_models` replays every model of a training (one per seed) greedily at ``runs``
entry phases on every level, and summarises each level and each set over seeds and phases
(:func:`stealthsim.metrics.success_over_seeds`), over all phases and over the phases where the
exact search says the start is safe. A set's mean is the mean of its levels' rates. It also
counts the failure reasons and the successes that wait for a guard (:func:`waits_for_guards`).
``stealthsim reproduce`` is this plus training and a Markdown table.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from stealthsim.agent.qcon import QconModel
from stealthsim.agent.replay import entry_phases, simulate, waits_for_guards
from stealthsim.constants import Reason
from stealthsim.metrics import success_over_seeds
from stealthsim.planners.search import entry_safety
from stealthsim.world.world import World


def evaluate_level(models: Sequence[QconModel], world: World, runs: int = 10) -> dict[str, Any]:
    """One level: each seed's greedy runs, the success summary, reasons and hiding waits."""
    safe = entry_safety(world, entry_phases(world, runs))
    runs_of_all, reasons, waits, wins = [], {}, 0, 0
    for i, model in enumerate(models):
        trajectories = simulate(model, world, runs=runs)
        for t in trajectories:
            t.extra["seed"] = i  # the model's runs form one seed (its position: seeds may repeat)
        runs_of_all.extend(trajectories)
        for t in trajectories:
            reasons[t.reason] = reasons.get(t.reason, 0) + 1
            if t.success:
                wins += 1
                waits += bool(waits_for_guards(world, t))
    return {
        "level": world.name,
        "success": success_over_seeds(runs_of_all, [bool(s) for s in safe]),
        "reasons": dict(sorted(reasons.items())),
        "successes": wins,
        "successes_waiting_for_guards": waits,
    }


def evaluate_models(
    models: Sequence[QconModel], sets: dict[str, Sequence[World]], runs: int = 10
) -> dict[str, Any]:
    """Every set of levels: per level (:func:`evaluate_level`) and the set's means."""
    out: dict[str, Any] = {}
    for name, worlds in sets.items():
        levels = [evaluate_level(models, w, runs) for w in worlds]
        rates = [lv["success"]["success_rate"] for lv in levels]
        safe_rates = [
            lv["success"]["safe_success_rate"]
            for lv in levels
            if lv["success"]["safe_success_rate"] is not None
        ]
        per_seed = np.mean([lv["success"]["per_seed"] for lv in levels], axis=0)
        out[name] = {
            "levels": levels,
            "mean_success": float(np.mean(rates)) if rates else None,
            "mean_safe_success": float(np.mean(safe_rates)) if safe_rates else None,
            "per_seed_mean": [round(float(v), 4) for v in per_seed],
        }
    return out


def markdown_table(result: dict[str, Any], title: str) -> str:
    """The result of :func:`evaluate_models` as the Markdown table the docs show."""
    lines = [
        f"**{title}**",
        "",
        "| set | level | success (95 % interval) | over safe phases | safe phases "
        "| failures | successes that wait for a guard |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, block in result.items():
        for lv in block["levels"]:
            s = lv["success"]
            lo, hi = s["interval"]
            failed = {k: n for k, n in lv["reasons"].items() if k != Reason.GOAL.label}
            fails = ", ".join(f"{n} {k}" for k, n in failed.items()) or "-"
            safe = "-" if s["safe_success_rate"] is None else f"{s['safe_success_rate']:.0%}"
            lines.append(
                f"| {name} | {lv['level']} | {s['success_rate']:.0%} ({lo:.0%}-{hi:.0%}) | {safe} "
                f"| {s['safe_phases']}/{s['runs_per_seed']} | {fails} "
                f"| {lv['successes_waiting_for_guards']}/{lv['successes']} |"
            )
        mean = block["mean_success"]
        safe_mean = block["mean_safe_success"]
        lines.append(
            f"| **{name}** | **mean of {len(block['levels'])} levels** | **{mean:.0%}** "
            f"| **{safe_mean:.0%}** | | | |"
            if mean is not None and safe_mean is not None
            else f"| **{name}** | mean | - | - | | | |"
        )
    return "\n".join(lines) + "\n"
