"""The shipped first-time QCON model over the first-time player's fair phases, per level set.

Issue 17's first-time targets are over the *fair* phases (those where the first-time player,
``firsttime``, gets through) and over the exact-safe ones. Both are pooled over every shipped
seed, level and entry phase of a set (10 entry phases per level, the phases ``safe_phases`` and
``fair_phases`` use)::

    python scripts/evaluate_fair.py 'held-out=levels/heldout/h*.yaml' \
        'generated=levels/heldout/generated/*.yaml' 'fresh=levels/heldout/fresh/*.yaml'
"""

from __future__ import annotations

import glob
import sys

from stealthsim import load_world, methods


def evaluate(files: list[str], runs: int = 10) -> tuple[int, int, int, int]:
    """Successes and runs over fair phases, then over exact-safe phases, pooled over ``files``."""
    fair_wins = fair_runs = safe_wins = safe_runs = 0
    for path in files:
        world = load_world(path)
        fair = methods.solve("firsttime", world, methods.FirstTimeOptions(runs=runs)).facts["fair"]
        replays = methods.solve("qcon", world, methods.QconOptions(runs=runs))
        safe = replays.facts["entry_safe"]
        for outcomes in replays.facts["outcomes"]:  # one list per shipped seed
            for phase, ok in enumerate(outcomes):
                fair_runs += bool(fair[phase])
                fair_wins += bool(fair[phase] and ok)
                safe_runs += bool(safe[phase])
                safe_wins += bool(safe[phase] and ok)
    return fair_wins, fair_runs, safe_wins, safe_runs


def main(argv: list[str]) -> None:
    """Print one line per ``NAME=GLOB`` set."""
    for spec in argv:
        name, _, pattern = spec.partition("=")
        fw, fn, sw, sn = evaluate(sorted(glob.glob(pattern)))
        print(
            f"{name}: over fair phases {fw}/{fn} = {fw / max(fn, 1):.1%}; "
            f"over exact-safe phases {sw}/{sn} = {sw / max(sn, 1):.1%}"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
