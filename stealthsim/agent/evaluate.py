"""An agent judged on sets of levels it never trained on: the figures behind the docs' tables.

:func:`evaluate_models` replays every model of a training (one per seed) greedily at ``runs``
entry phases on every level, and summarises each level and each set over seeds and phases
(:func:`stealthsim.metrics.success_over_seeds`), over all phases and over the phases where the
exact search says the start is safe. A set's mean is the mean of its levels' rates. It also
counts the failure reasons and the successes that wait for a guard (:func:`waits_for_guards`).
``stealthsim reproduce`` is this plus training and a Markdown table.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from stealthsim.agent.qcon import QconModel
from stealthsim.agent.replay import entry_phases, simulate, waits_for_guards
from stealthsim.constants import Reason
from stealthsim.metrics import success_over_seeds
from stealthsim.planners.search import entry_safety
from stealthsim.tables import plural
from stealthsim.world.world import World

#: ``(world) -> (trajectories, facts)``: every model's ``runs`` greedy replays on ``world``, model
#: by model (:func:`~stealthsim.agent.replay.simulate`'s), and what is known of them besides
#: (a ``verdict`` among them is kept: ``stealthsim reproduce`` replays through the methods
#: registry, which judges each level against the exact search and the first-time player).
Replay = Callable[[World], tuple[Sequence[Any], dict[str, Any]]]


def evaluate_level(
    models: Sequence[QconModel], world: World, runs: int = 10, replay: Replay | None = None
) -> dict[str, Any]:
    """One level: each seed's greedy runs, the success summary, reasons and hiding waits.

    ``replay`` plays the models instead of :func:`~stealthsim.agent.replay.simulate` here (the
    same runs); the ``verdict`` of its facts is the level's ``verdict``.
    """
    safe = entry_safety(world, entry_phases(world, runs))
    if replay is None:
        played, facts = [simulate(model, world, runs=runs) for model in models], {}
    else:
        replays, facts = replay(world)
        played = [list(replays[i * runs : (i + 1) * runs]) for i in range(len(models))]
    runs_of_all, reasons, waits, wins = [], {}, 0, 0
    for i, trajectories in enumerate(played):
        for t in trajectories:
            t.extra["seed"] = i  # the model's runs form one seed (its position: seeds may repeat)
        runs_of_all.extend(trajectories)
        for t in trajectories:
            reasons[t.reason] = reasons.get(t.reason, 0) + 1
            if t.success:
                wins += 1
                waits += bool(waits_for_guards(world, t))
    out = {
        "level": world.name,
        "success": success_over_seeds(runs_of_all, [bool(s) for s in safe]),
        "reasons": dict(sorted(reasons.items())),
        "successes": wins,
        "successes_waiting_for_guards": waits,
    }
    if facts.get("verdict") is not None:
        out["verdict"] = facts["verdict"]
    return out


def evaluate_models(
    models: Sequence[QconModel],
    sets: dict[str, Sequence[World]],
    runs: int = 10,
    replay: Replay | None = None,
) -> dict[str, Any]:
    """Every set of levels: per level (:func:`evaluate_level`, with ``replay``), the set's means."""
    out: dict[str, Any] = {}
    for name, worlds in sets.items():
        levels = [evaluate_level(models, w, runs, replay) for w in worlds]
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
    """The result of :func:`evaluate_models` as the Markdown table the docs show.

    When its levels carry a ``verdict``, a ``verdict`` column holds each level's kind and each
    level's sentence follows the table, one line each.
    """
    from stealthsim.tables import markdown_escape as cell

    judged = any("verdict" in lv for block in result.values() for lv in block["levels"])
    lines = [
        f"**{title}**",
        "",
        "| set | level | success (95 % interval) | over safe phases | safe phases "
        "| failures | successes that wait for a guard |" + (" verdict |" if judged else ""),
        "| --- | --- | --- | --- | --- | --- | --- |" + (" --- |" if judged else ""),
    ]
    for set_name, block in result.items():
        name = cell(set_name)  # --eval NAME=...: any text
        for lv in block["levels"]:
            s = lv["success"]
            lo, hi = s["interval"]
            failed = {k: n for k, n in lv["reasons"].items() if k != Reason.GOAL.label}
            fails = ", ".join(f"{n} {k}" for k, n in failed.items()) or "-"
            safe = "-" if s["safe_success_rate"] is None else f"{s['safe_success_rate']:.0%}"
            lines.append(
                f"| {name} | {cell(lv['level'])} "
                f"| {s['success_rate']:.0%} ({lo:.0%}-{hi:.0%}) | {safe} "
                f"| {s['safe_phases']}/{s['runs_per_seed']} | {fails} "
                f"| {lv['successes_waiting_for_guards']}/{lv['successes']} |"
                + (f" {lv['verdict']['kind'] if 'verdict' in lv else '-'} |" if judged else "")
            )
        mean = block["mean_success"]
        safe_mean = block["mean_safe_success"]
        # a set whose levels have no safe phase has a mean success all the same
        safe_cell = "-" if safe_mean is None else f"**{safe_mean:.0%}**"
        lines.append(
            (
                f"| **{name}** | **mean of {plural(len(block['levels']), 'level')}** "
                f"| **{mean:.0%}** "
                f"| {safe_cell} | | | |"
                if mean is not None
                else f"| **{name}** | mean | - | - | | | |"
            )
            + (" |" if judged else "")
        )
    said = verdict_lines(result)
    if said:
        lines += ["", *(f"- {cell(line)}" for line in said)]
    return "\n".join(lines) + "\n"


def verdict_lines(result: dict[str, Any]) -> list[str]:
    """``SET/LEVEL: sentence``: each judged level's verdict in words, in table order."""
    return [
        f"{name}/{lv['level']}: {lv['verdict']['sentence']}"
        for name, block in result.items()
        for lv in block["levels"]
        if lv.get("verdict")
    ]
