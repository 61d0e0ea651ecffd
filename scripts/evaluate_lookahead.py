"""The shipped first-time model's greedy replay at several look-ahead depths and stall steps.

The tables of docs/agent.md, "Looking ahead": success pooled over both shipped seeds, every
level and 10 entry phases, over the exact-safe phases and over the first-time player's fair
phases, with the failures' reasons, for each depth (``none``: the networks alone) without the
stall rule, then at the shipped depth with the route's step after 8 to 96 stalled steps::

    stealthsim generate --seed 500 --count 20 --out runs/val
    stealthsim generate --seed 510 --count 20 --style broad --out runs/val2
    python scripts/evaluate_lookahead.py 'val=runs/val/*.yaml' 'val2=runs/val2/*.yaml'

Only for choosing on validation sets: the held-out sets are measured by evaluate_shipped.py and
evaluate_fair.py with the replay as it ships.
"""

from __future__ import annotations

import glob
import sys
from collections import Counter

from stealthsim import load_world, methods
from stealthsim.agent.replay import LOOKAHEAD_MAX, entry_phases, simulate
from stealthsim.agent.shipped import shipped_model
from stealthsim.planners.search import entry_safety

DEPTHS = (0, 2, 4, 6, LOOKAHEAD_MAX)
STALLS = (8, 16, 32, 48, 64, 96)


def main(argv: list[str], runs: int = 10) -> None:
    """Print one line per ``NAME=GLOB`` set and depth."""
    models = shipped_model()
    for spec in argv:
        name, _, pattern = spec.partition("=")
        worlds = [load_world(p) for p in sorted(glob.glob(pattern))]
        safe = [entry_safety(w, entry_phases(w, runs)) for w in worlds]
        fair = [
            methods.solve("firsttime", w, methods.FirstTimeOptions(runs=runs)).facts["fair"]
            for w in worlds
        ]
        for depth, stall in [(d, 0) for d in DEPTHS] + [(4, s) for s in STALLS]:
            wins = Counter()
            failures = Counter()
            for world, safe_w, fair_w in zip(worlds, safe, fair, strict=True):
                for model in models:
                    replays = simulate(model, world, runs, lookahead=depth, stall=stall)
                    for r, run in enumerate(replays):
                        wins["safe_runs"] += bool(safe_w[r])
                        wins["fair_runs"] += bool(fair_w[r])
                        wins["safe"] += bool(safe_w[r] and run.success)
                        wins["fair"] += bool(fair_w[r] and run.success)
                        if safe_w[r] and not run.success:
                            failures[run.reason] += 1
            label = "none" if depth == 0 else f"{depth} steps"
            label += f", route's step after {stall} stalled steps" if stall else ""
            print(
                f"{name}, look-ahead {label}: exact-safe {wins['safe']}/{wins['safe_runs']} = "
                f"{100 * wins['safe'] / max(1, wins['safe_runs']):.1f} %, fair {wins['fair']}/"
                f"{wins['fair_runs']} = {100 * wins['fair'] / max(1, wins['fair_runs']):.1f} %; "
                f"failures {failures['caught']} caught / {failures['timeout']} timeout / "
                f"{failures['collision']} collision",
                flush=True,
            )


if __name__ == "__main__":
    main(sys.argv[1:])
