"""Planners over a compiled :class:`~stealthsim.world.World`.

The exact space-time search and the space-time RRT baseline.

:func:`plan_optimal` answers "is the level solvable, and how fast" under the agent's own dynamics,
:func:`safe_region` says from where the goal is still reachable at each step, and :func:`plan_rrt`
is the omniscient sampling planner of Tremblay et al. that the reference paper compares against.
Both return results (never raise) when there is no path, and both give the shared
:class:`~stealthsim.trajectory.Trajectory` record.
"""

from __future__ import annotations

from stealthsim.planners.rrt import (
    RrtConfig,
    RrtResult,
    ValidityChecker,
    plan_rrt,
    rrt_trajectories,
)
from stealthsim.planners.search import SearchResult, plan_optimal, safe_region

__all__ = [
    "RrtConfig",
    "RrtResult",
    "SearchResult",
    "ValidityChecker",
    "plan_optimal",
    "plan_rrt",
    "rrt_trajectories",
    "safe_region",
]
