"""stealthsim as a Python library: the calls every command makes, for notebooks and scripts.

Each command of the CLI parses its options, makes one of these calls and prints the result; the
same calls are re-exported from :mod:`stealthsim` (``from stealthsim import compare``).
docs/api.md shows them at work.

* :func:`load_world` -- a level file (YAML, Tiled) or compiled ``.npz`` as a ``World``;
* :func:`solve` -- the exact search on one level (:func:`solve_levels` on many);
* :func:`compare` -- methods side by side on one level, a :class:`Comparison` with
  ``.summary[method]``, ``.trajectories[method]`` and ``.save(dir)``;
* :func:`train` -- the QCON agent over seeds (resume checks included); :func:`train_cached` the
  same through the model cache that ``compare --train`` uses;
* :func:`simulate` -- greedy replays of trained models on levels;
* :func:`batch` -- every level of some folders, with its ``expect`` verdicts (a ``BatchReport``);
  :func:`sweep` -- a level's variants over a grid of parameter values;
* :func:`write_report` -- the self-contained HTML report of a level and its runs
  (:func:`report_level`: with the planners' paths, as ``stealthsim report`` writes it);
* :func:`reproduce` -- the paper reproduction (train K seeds, judge on unseen level sets).

The library never prints or exits: progress arrives as plain dicts through each call's
``progress`` callable, user errors are :class:`~stealthsim.errors.StealthsimError`.
"""

from __future__ import annotations

from stealthsim.api.batches import batch, sweep
from stealthsim.api.comparison import Comparison, compare, method_entry
from stealthsim.api.levels import load_world
from stealthsim.api.reporting import report_level
from stealthsim.api.reproduction import reproduce
from stealthsim.api.search import solve, solve_levels
from stealthsim.api.simulation import simulate
from stealthsim.api.training import train, train_cached
from stealthsim.report import write_report

__all__ = [
    "Comparison",
    "batch",
    "compare",
    "load_world",
    "method_entry",
    "report_level",
    "reproduce",
    "simulate",
    "solve",
    "solve_levels",
    "sweep",
    "train",
    "train_cached",
    "write_report",
]
