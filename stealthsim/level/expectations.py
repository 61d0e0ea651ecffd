"""The keys of a level's ``expect`` block, as one table: what each means, which method measures it.

:data:`EXPECTATIONS` is the only list of keys. The level schema's ``Expect`` model is built from
it (:mod:`stealthsim.level.schema`), and ``stealthsim batch`` reads it for the checking, the JUnit
test case names, the skip messages and the table of keys in ``docs/batch.md``
(:mod:`stealthsim.batch.expect`). A new key is one entry here. It sits in the level package,
below the batch layer, because the schema that validates level files needs it.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["EXPECTATIONS", "SAFE_PHASE_RUNS", "Expectation"]

#: Entry phases at which the exact search judges whether the start is safe (``safe_phases``).
SAFE_PHASE_RUNS = 10


@dataclass(frozen=True)
class Expectation:
    """One key of a level's ``expect`` block."""

    name: str
    """The key in the level file (and the verdict's and JUnit test case's name)."""
    method: str
    """The method whose results measure it (the key is skipped when that method did not run)."""
    measured: str
    """The figure of the level summary (:func:`~stealthsim.batch.summarize_level`) it checks."""
    comparison: str
    """``"equals"``: the figure equals a boolean; ``"within"``: it lies within ``{min, max}``."""
    doc: str
    """What the figure is, in one line (the docs' table)."""
    share: str = ""
    """What the figure is a share of, as the schema's error names it ("a success rate"); a share
    lies in 0..1, so the schema refuses a bound outside it. Empty: not a share."""
    none_means: str = "no result"
    """Why the figure can be missing although its method ran."""


#: Every expectation key, in the order verdicts are reported.
EXPECTATIONS: tuple[Expectation, ...] = (
    Expectation(
        "solvable", "optimal", "solvable", "equals",
        "the exact search reaches the goal unseen within the horizon",
    ),
    Expectation(
        "optimal_steps", "optimal", "optimal_steps", "within",
        "the exact search's earliest arrival, in steps from t = 0",
        none_means="the level is unsolvable",
    ),
    Expectation(
        "safe_phases", "optimal", "safe_phase_share", "within",
        f"share of {SAFE_PHASE_RUNS} entry phases spread over the enemies' cycle from which the "
        "exact search reaches the goal unseen",
        share="a share of entry phases",
    ),
    Expectation(
        "rrt_success", "rrt", "rrt_success", "within",
        "share of RRT runs (seeds 0 .. runs-1) reaching the goal",
        share="a success rate",
    ),
    Expectation(
        "agent_success", "qcon", "agent_success", "within",
        "share of QCON greedy replays reaching the goal, over model seeds and entry phases",
        share="a success rate",
    ),
    Expectation(
        "fair_phases", "firsttime", "fair_phase_share", "within",
        f"share of {SAFE_PHASE_RUNS} entry phases (those of safe_phases) at which the "
        "first-time player, knowing only what it has seen, reaches the goal",
        share="a share of entry phases",
    ),
)  # fmt: skip
