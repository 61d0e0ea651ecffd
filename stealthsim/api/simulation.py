"""Greedy replays of trained QCON models on levels: what ``stealthsim simulate`` computes.

Every replay goes through :mod:`stealthsim.methods` (the ``qcon`` method), as ``compare`` and
``batch`` do, so a level's runs are the same wherever they are replayed.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from stealthsim.api.levels import load_worlds

__all__ = ["level_summary", "simulate"]

#: What a level's summary keeps of the replays' facts: the per-phase facts and the verdict
#: (:func:`stealthsim.methods.qcon_verdict`) they give.
_VERDICT_FACTS = ("outcomes", "entry_safe", "fair", "converged", "trained_here", "verdict")


def level_summary(
    trajectories: Sequence[Any], level: str, model_path: str | None, safe: Any = None
) -> dict[str, Any]:
    """The per-level summary of greedy runs (``summary.json`` of ``simulate``).

    Parameters
    ----------
    trajectories
        Every seed's runs (``extra["seed"]``, the same entry phases per seed).
    level
        The level's name.
    model_path
        The model file or training folder replayed (``None``: not recorded).
    safe
        Per phase, whether the exact search reaches the goal unseen from there.

    Returns
    -------
    dict
        ``runs`` and ``phases`` are per seed, ``success_rate`` is the mean over seeds and phases
        and ``success`` its :func:`~stealthsim.intervals.success_summary`.
    """
    from stealthsim.intervals import success_summary
    from stealthsim.metrics import summarize_runs

    by_seed: dict[Any, list[Any]] = {}
    for t in trajectories:
        by_seed.setdefault(t.extra.get("seed"), []).append(t)
    runs = next(iter(by_seed.values()))
    summary = success_summary([[t.success for t in ts] for ts in by_seed.values()], safe)
    means = summarize_runs(
        [t.success for t in trajectories],
        [{"steps": t.steps} for t in trajectories],
        "success",
        keys=["steps"],
    )
    reasons: dict[str, int] = {}
    for t in trajectories:
        reasons[t.reason] = reasons.get(t.reason, 0) + 1
    out: dict[str, Any] = {
        "level": level,
        "method": "qcon",
        "runs": len(runs),
        "success_rate": summary["success_rate"],
        "mean_steps_success": means["mean_steps_success"],
        "reasons": dict(sorted(reasons.items())),
        "phases": [t.extra.get("phase") for t in runs],
        "success": summary,
    }
    if model_path is not None:
        out["model"] = model_path
    return out


def simulate(
    model: str | os.PathLike[str],
    levels: Sequence[Any],
    out: str | os.PathLike[str] | None = None,
    *,
    runs: int = 10,
    max_steps: int | None = None,
    progress: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Replay every seed's trained model greedily on ``levels``, at ``runs`` entry phases.

    Parameters
    ----------
    model
        A trained ``model.npz``, or a training folder (every seed's model is replayed).
    levels
        Level files, compiled worlds, folders of levels, or ``World`` objects.
    out
        With a folder, write per level ``<level>/trajectory.json`` (run 0 of the first seed),
        ``trajectories.json`` (every run), ``summary.json`` and ``trajectories.png``.
    runs
        Runs per level and seed, entering at phases spread over the enemies' cycle.
    max_steps
        Steps before a run times out (default: the level file's horizon).
    progress
        Called with ``{"event": "level_done", "level", "folder"}`` as each level's files are
        written.

    Returns
    -------
    list of dict
        Per level, :func:`level_summary` with ``models`` (each seed's file), the per-phase facts
        (``outcomes[seed][phase]``, ``entry_safe``, ``fair``: the first-time player at the same
        phases), per seed ``converged`` (from its training summary) and ``trained_here``, and
        ``verdict`` (:func:`stealthsim.methods.qcon_verdict`); with ``out``, ``folder`` (added
        after ``summary.json`` is written).
    """
    from stealthsim import methods as registry
    from stealthsim.agent.seeds import level_dirs, load_models, training_converged
    from stealthsim.io import write_json
    from stealthsim.trajectory import save_trajectories

    models = load_models(model)
    worlds = load_worlds(levels)
    options = registry.QconOptions(
        models=tuple(m for _, m in models),
        runs=runs,
        max_steps=max_steps,
        converged=training_converged([f for f, _ in models]),
    )
    summaries = []
    for world, sub in zip(worlds, level_dirs([w.name for w in worlds]), strict=True):
        result = registry.solve("qcon", world, options)
        trs = result.trajectories
        summary = level_summary(trs, world.name, str(model), result.facts["entry_safe"])
        summary["models"] = [{"seed": int(m.config.seed), "model": str(f)} for f, m in models]
        summary.update({k: result.facts[k] for k in _VERDICT_FACTS})
        if out is not None:
            folder = Path(out) / sub
            trs[0].save(folder / "trajectory.json")
            save_trajectories(folder / "trajectories.json", trs)
            write_json(folder / "summary.json", summary)
            _picture(world, trs, summary, runs, folder / "trajectories.png")
            summary["folder"] = str(folder)
            if progress is not None:
                progress({"event": "level_done", "level": world.name, "folder": folder})
        summaries.append(summary)
    return summaries


def _picture(world: Any, trs: list[Any], summary: dict[str, Any], runs: int, path: Path) -> None:
    from stealthsim import render

    s = summary["success"]
    runs_text = f"{runs} runs" if s["single_seed"] else f"{s['seeds']} seeds x {runs} runs"
    fig = render.render_level(
        world, None, trs, title=f"{world.name}: {summary['success_rate']:.0%} of {runs_text}"
    )
    render.save_figure(fig, path)
