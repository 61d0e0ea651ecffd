"""Train the shipped first-time QCON model (stealthsim/models/firsttime-<seed>.npz).

    python scripts/train_shipped.py --out runs/shipped

trains the ``player`` preset, one model per seed, on ``--levels`` generated levels of
``stealthsim generate --seed GEN_SEED --style broad`` (every style and motif) plus
the six hand-written training levels, and writes ``OUT/firsttime-<seed>.npz`` with their
sha256. ``--level-replay`` draws each epoch's levels by prioritised level replay
(:mod:`stealthsim.agent.level_replay`) instead of playing every level once. The same
arguments give the same bytes on any x86-64 machine. The validation set
(``stealthsim generate --seed 500``) and the generated held-out set (``--seed 1000``) are
never trained on: those generator seeds are refused.

To ship: copy the files into stealthsim/models/ and paste the printed sha256 into
``stealthsim.agent.shipped.SHIPPED``.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# the defaults of the shipped model (docs/reproduction.md)
GEN_SEED = 1700
LEVELS = 400
EPOCHS = 80
SEEDS = 2


def _generated(job: tuple[int, str, int]) -> object:
    from stealthsim.generate import GenerateOptions, generate_level
    from stealthsim.world import compile_level

    seed, style, index = job
    return compile_level(generate_level(index, GenerateOptions(seed=seed, style=style)).level)


def _train(job: tuple[list, object, str]) -> object:
    from stealthsim.agent.train import train

    worlds, config, checkpoint = job
    return train(worlds, config, checkpoint=checkpoint, checkpoint_every=10)


def main(argv: list[str] | None = None) -> int:
    """Train the models and print their sha256; 0 when done."""
    from stealthsim.api.reproduction import parse_overrides, seed_configs
    from stealthsim.errors import StealthsimError
    from stealthsim.io import make_dirs
    from stealthsim.world import load_world

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True, help="folder for the models")
    ap.add_argument("--levels", type=int, default=LEVELS, help="generated training levels")
    ap.add_argument("--gen-seed", type=int, default=GEN_SEED, help="generator seed (not 500)")
    ap.add_argument("--style", default="broad", help="generator style (broad: all seven)")
    ap.add_argument("--epochs", type=int, default=EPOCHS, help="epochs (each plays every level)")
    ap.add_argument("--seeds", type=int, default=SEEDS, help="training seeds S .. S+K-1")
    ap.add_argument("--first-seed", type=int, default=0, help="the first training seed S")
    ap.add_argument("--workers", type=int, default=2, help="processes (one seed each)")
    ap.add_argument("--no-train-levels", action="store_true", help="leave out levels/train")
    ap.add_argument(
        "--hand-weight", type=int, default=1, help="play each of levels/train K times per epoch"
    )
    ap.add_argument(
        "--level-replay",
        action="store_true",
        help="prioritised level replay (TrainConfig.level_replay; tune with --set level_*=V)",
    )
    ap.add_argument("--set", action="append", default=[], help="TrainConfig FIELD=VALUE")
    args = ap.parse_args(argv)
    if args.gen_seed in (500, 1000):
        raise StealthsimError(f"--gen-seed {args.gen_seed} is a validation or held-out set")
    for flag, value, least in (
        ("--seeds", args.seeds, 1),
        ("--workers", args.workers, 1),
        ("--levels", args.levels, 0),
        ("--hand-weight", args.hand_weight, 0),
    ):
        if value < least:
            raise StealthsimError(f"{flag} must be at least {least}, got {value}")
    # every seed's configuration is checked before any level is made
    overrides: dict[str, object] = {"level_replay": True} if args.level_replay else {}
    overrides.update(parse_overrides(args.set))
    own = {
        "seed": "give it as --first-seed",
        "epochs": "give it as --epochs",
        "preset": "the shipped model is the player preset's",
    }
    configs = seed_configs("player", args.first_seed, args.seeds, args.epochs, overrides, own)

    t0 = time.perf_counter()
    hand = [] if args.no_train_levels else sorted(ROOT.glob("levels/train/*.yaml"))
    worlds = [load_world(p) for p in hand] * args.hand_weight
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        jobs = [(args.gen_seed, args.style, i) for i in range(args.levels)]
        worlds += list(pool.map(_generated, jobs))
    print(f"{len(worlds)} training levels in {time.perf_counter() - t0:.0f} s", flush=True)

    out = make_dirs(args.out)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=min(args.workers, args.seeds)) as pool:
        jobs = [(worlds, c, str(out / f"checkpoint-{c.seed}.npz")) for c in configs]
        models = list(pool.map(_train, jobs))
    print(f"trained in {time.perf_counter() - t0:.0f} s", flush=True)
    for model in models:
        target = out / f"firsttime-{model.config.seed}.npz"
        model.save(target)
        digest = hashlib.sha256(target.read_bytes()).hexdigest()
        print(f'    "{target.name}": "{digest}",')
    return 0


if __name__ == "__main__":
    from stealthsim.errors import StealthsimError

    try:
        sys.exit(main())
    except StealthsimError as exc:  # a bad argument or --set: one line, exit 2
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
