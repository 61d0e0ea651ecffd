"""Fair phases and unfair moments: what the first-time player's runs say about a level's fairness.

The first-time player (:mod:`stealthsim.agent.firsttime`) records in each trajectory's extra
fields which enemy caught it (``caught_by``, ``caught_by_kind``: the world's verdict), the step
it had first seen that enemy (``first_seen``, ``None`` if never) and whether that makes the
capture *unfair* (``unfair``: first seen fewer than ``unfair_steps`` steps before, or never).
Everything here reads those fields only, so the pictures, the report and the tables can list the
moments from a saved ``trajectories.json`` without the player.

* :func:`fair_share` -- the fair phases beside the exact search's safe phases;
* :func:`unfair_moments` -- each unfair capture: where, when, which enemy;
* :func:`describe_moment`, :func:`fairness_lines` -- the same in words, one line each.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from stealthsim.trajectory import Trajectory

__all__ = [
    "UNFAIR_STEPS",
    "batch_summary",
    "describe_moment",
    "fair_share",
    "fairness_lines",
    "fairness_row",
    "unfair_moments",
]

#: Default ``k``: a capture by an enemy first seen fewer than this many steps before is unfair.
#: Four steps are what a player needs to see a threat and get out of its way: turn round (two
#: steps), then step back twice, as far as a guard walking at the player's own speed comes.
UNFAIR_STEPS = 4


def fair_share(fair: Sequence[bool], entry_safe: Sequence[bool]) -> dict[str, Any]:
    """The fair phases beside the exact ones.

    Returns
    -------
    dict
        ``fair`` (phases the first-time player got through), ``safe`` (phases the exact search
        gets through), ``phases``, ``rate`` (``fair / phases``) and ``of_safe`` (the share of
        the safe phases it got through; ``None`` without any).
    """
    safe = sum(bool(s) for s in entry_safe)
    through = sum(1 for f, s in zip(fair, entry_safe, strict=True) if f and s)
    n = len(fair)
    return {
        "fair": int(sum(bool(f) for f in fair)),
        "safe": int(safe),
        "phases": n,
        "rate": round(sum(bool(f) for f in fair) / n, 9) if n else None,
        "of_safe": round(through / safe, 9) if safe else None,
    }


def unfair_moments(trajectories: Sequence[Trajectory]) -> list[dict[str, Any]]:
    """Every capture its run marked unfair, in run order.

    Each is ``{run, phase, t, x, y, enemy, kind, first_seen, seen_for}``: the run's index, its
    entry step, the world step and cell centre of the capture, the enemy (index in the world,
    and ``camera`` / ``guard``), the step the player first saw it and how many steps before the
    capture that was (both ``None`` when it never saw it).
    """
    out = []
    for i, traj in enumerate(trajectories):
        extra = traj.extra
        if traj.reason != "caught" or not extra.get("unfair") or extra.get("caught_by") is None:
            continue
        t, x, y = (float(v) for v in traj.points[-1])
        first = extra.get("first_seen")
        out.append(
            {
                "run": int(extra.get("run", i)),
                "phase": int(extra.get("phase", 0)),
                "t": int(t),
                "x": x,
                "y": y,
                "enemy": int(extra["caught_by"]),
                "kind": str(extra.get("caught_by_kind") or "enemy"),
                "first_seen": None if first is None else int(first),
                "seen_for": None if first is None else int(t) - int(first),
            }
        )
    return out


def describe_moment(moment: dict[str, Any]) -> str:
    """One unfair moment in words: ``step 9 (run 0, 9 after entry) at (10.5, 1.5): ...``."""
    seen = (
        "never seen before"
        if moment["seen_for"] is None
        else f"first seen {moment['seen_for']} step{'s' if moment['seen_for'] != 1 else ''} before"
    )
    return (
        f"step {moment['t']} (run {moment['run']}, {moment['t'] - moment['phase']} after entry) "
        f"at ({moment['x']:g}, {moment['y']:g}): caught by {moment['kind']} {moment['enemy']}, "
        f"{seen}"
    )


def fairness_lines(facts: dict[str, Any]) -> list[str]:
    """The first-time player's facts (``MethodResult.facts``) as lines for people.

    The fair phases beside the safe ones, then one line per unfair moment.
    """
    share = facts.get("fair_phases") or fair_share(facts["fair"], facts["entry_safe"])
    moments = facts.get("unfair_moments", [])
    lines = [
        f"fair phases {share['fair']}/{share['phases']} (exact search: {share['safe']}/"
        f"{share['phases']} safe); {len(moments)} unfair moment{'s' if len(moments) != 1 else ''}"
    ]
    lines += [f"  unfair: {describe_moment(m)}" for m in moments]
    return lines


def fairness_row(facts: dict[str, Any]) -> dict[str, Any]:
    """Table cells of the facts: ``safe_phases``, ``fair_phases`` (``"8/10"``) and ``unfair``."""
    share = facts.get("fair_phases") or fair_share(facts["fair"], facts["entry_safe"])
    return {
        "safe_phases": f"{share['safe']}/{share['phases']}",
        "fair_phases": f"{share['fair']}/{share['phases']}",
        "unfair": len(facts.get("unfair_moments", [])),
    }


def batch_summary(result: dict[str, Any]) -> dict[str, Any]:
    """What a batch keeps of a first-time job's result (its facts as plain data).

    ``fair``, ``entry_safe``, ``fair_phases`` (:func:`fair_share`), ``unfair_moments`` and
    ``fair_phase_share``, the figure the ``fair_phases`` expectation checks.
    """
    share = fair_share(result["fair"], result["entry_safe"])
    return {
        "fair": list(result["fair"]),
        "entry_safe": list(result["entry_safe"]),
        "fair_phases": share,
        "fair_phase_share": share["rate"],
        "unfair_moments": list(result.get("unfair_moments", [])),
    }
