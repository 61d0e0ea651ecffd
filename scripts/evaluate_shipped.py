"""Measure the shipped first-time model (or candidate models) on sets of levels.

    python scripts/evaluate_shipped.py --out runs/shipped-eval
        --set 'held-out=levels/heldout/h*.yaml' --set 'paper=levels/paper/*.yaml'

(one command line; every set is NAME=GLOB)
replays every shipped seed greedily at 10 entry phases per level (the same replays as
``stealthsim simulate``) and writes ``OUT/evaluation.md`` (the table of docs/reproduction.md)
and ``OUT/evaluation.json``: per level and set, success over all phases and over the phases the
exact search says are safe; it prints each set's means and its failed runs by reason.
``--models DIR`` measures the ``firsttime-*.npz`` of DIR instead (candidates, on the validation
set only). A bad ``--set`` or ``--models`` is one line on stderr, exit 2.
"""

from __future__ import annotations

import argparse
import glob
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def failure_totals(block: dict) -> dict[str, int]:
    """A set's failed runs by reason (``caught``, ``timeout``, ...), over levels and seeds."""
    from stealthsim.constants import Reason

    failed: dict[str, int] = {}
    for level in block["levels"]:
        for reason, n in level["reasons"].items():
            if reason != Reason.GOAL.label:
                failed[reason] = failed.get(reason, 0) + n
    return dict(sorted(failed.items()))


def main(argv: list[str] | None = None) -> int:
    """Evaluate and write the tables; 0 when done."""
    from stealthsim.agent import QconModel
    from stealthsim.agent.evaluate import evaluate_models, markdown_table
    from stealthsim.agent.shipped import shipped_model
    from stealthsim.errors import StealthsimError
    from stealthsim.io import make_dirs, write_json, write_text
    from stealthsim.world import load_world

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--set", action="append", required=True, help="NAME=GLOB (repeatable)")
    ap.add_argument("--models", type=Path, help="folder of firsttime-*.npz (default: shipped)")
    ap.add_argument("--runs", type=int, default=10, help="entry phases per level and seed")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if args.models is None:
        models = shipped_model()
        title = "the shipped first-time model"
    else:
        files = sorted(args.models.glob("firsttime-*.npz"))
        if not files:
            raise StealthsimError(f"{args.models}: no firsttime-*.npz")
        models = [QconModel.load(f) for f in files]
        title = f"candidate {args.models.name}"
    sets = {}
    for spec in args.set:
        name, _, pattern = spec.partition("=")
        paths = sorted(glob.glob(pattern))
        if not paths:
            raise StealthsimError(f"--set {name}: no level matches {pattern}")
        sets[name] = [load_world(p) for p in paths]
    result = evaluate_models(models, sets, runs=args.runs)
    seeds = ", ".join(str(m.config.seed) for m in models)
    table = markdown_table(result, f"{title}, seeds {seeds} x {args.runs} entry phases")
    out = make_dirs(args.out)
    write_json(out / "evaluation.json", result)
    write_text(out / "evaluation.md", table)
    for name, block in result.items():
        failures = ", ".join(f"{n} {why}" for why, n in failure_totals(block).items()) or "none"
        print(
            f"{name}: {block['mean_success']:.1%} over all phases, "
            f"{block['mean_safe_success']:.1%} over safe phases, "
            f"per seed {block['per_seed_mean']}; failed runs: {failures}"
        )
    return 0


if __name__ == "__main__":
    from stealthsim.errors import StealthsimError

    try:
        sys.exit(main())
    except StealthsimError as exc:  # a bad --set or --models: one line, exit 2
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
