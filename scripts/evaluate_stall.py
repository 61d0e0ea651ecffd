"""Practised models replayed with the route's step after several stall counts, per level set.

Practice decides everything with its networks alone, so the models a ``stealthsim train LEVEL``
folder holds do not depend on the replay's stall rule; this replays them at the report's 10
entry phases with the look-ahead and each stall count (``none``: the look-ahead alone) and counts
the levels where practice meets its target (mean over seeds >= 95 % of the exact-safe phases,
every seed >= 80 %). The table of docs/agent.md, "Not stalling"::

    for f in runs/val/*.yaml runs/val2/*.yaml; do
        stealthsim train $f --out runs/practice/$(basename $f .yaml)
    done
    python scripts/evaluate_stall.py runs/practice runs/val/*.yaml runs/val2/*.yaml

Only for choosing on validation sets.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from stealthsim import load_world
from stealthsim.agent.replay import entry_phases, simulate
from stealthsim.agent.seeds import load_models
from stealthsim.planners.search import entry_safety

STALLS = (None, 8, 16, 32, 48, 64, 96)


def main(argv: list[str], runs: int = 10) -> None:
    """Print one line per stall count: levels met, mean success, levels with every seed >= 80 %."""
    root, levels = Path(argv[0]), argv[1:]
    rates: dict[int | None, list[list[float]]] = {s: [] for s in STALLS}
    for level in levels:
        world = load_world(level)
        safe = np.asarray(entry_safety(world, entry_phases(world, runs)), bool)
        models = [m for _, m in load_models(root / Path(level).stem)]
        for stall in STALLS:
            per_seed = []
            for model in models:
                ok = np.array(
                    [r.success for r in simulate(model, world, runs, lookahead=4, stall=stall or 0)]
                )
                per_seed.append(float(ok[safe].mean() if safe.any() else ok.mean()))
            rates[stall].append(per_seed)
    for stall in STALLS:
        per = np.array(rates[stall])
        met = int(((per.mean(1) >= 0.95) & (per.min(1) >= 0.8)).sum())
        label = "never" if stall is None else f"after {stall} stalled steps"
        print(
            f"route's step {label}: met on {met}/{len(per)} levels, mean {100 * per.mean():.1f} %, "
            f"every seed >= 80 % on {int((per.min(1) >= 0.8).sum())}"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
