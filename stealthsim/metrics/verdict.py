"""The verdict on an agent's number: whether a QCON success measures the level or the agent.

A success rate alone cannot tell "this level is hard" from "this agent never learned it". The
verdict sets the agent's per-phase successes beside two players judged at the same entry
phases: the exact search (it knows every route: where it gets through the level is *possible*)
and the first-time player (:mod:`stealthsim.agent.firsttime`, who knows only what it has seen:
where it gets through the level is *fair*). :func:`agent_verdict` is pure: it takes those facts
per phase and per seed and returns a :class:`Verdict`, one of :data:`KINDS`, with its counts and
one plain sentence about counts of phases, which is what a designer reads.

The kinds, checked in this order (``phases`` is the number of entry phases, ``exact`` and
``fair`` the phases the exact search and the first-time player get through, ``agent over fair``
the agent's success over the fair phases, the mean over its seeds):

* ``impossible`` -- ``exact == 0``: no player gets through; the agent's 0 is the level's.
* ``unfair`` -- ``exact > 0``, ``fair == 0`` and the first-time player's failures include
  unfair moments (a capture by an enemy first seen fewer than 4 steps before, or never;
  :func:`stealthsim.metrics.fairness.unfair_moments`): only foreknowledge gets through; a
  first-time player cannot, so neither number measures the agent. When ``fair == 0`` but every
  capture was fair (or the count is unknown), the level is ``hard-for-players`` instead.
* ``agent-limited`` -- ``agent over fair`` < :data:`AGENT_SHARE` (80 %) *and* the agent gets
  through at fewer exact-safe phases (the mean over its seeds) than the first-time player: the
  agent fails where a careful first-time player gets through, and does not make up for it
  elsewhere; the agent, not the level, is what the number measures. An agent that misses the
  player's phases but gets through at as many others or more falls through to the next kinds.
* ``hard-for-players`` -- ``fair`` < :data:`PLAYER_SHARE` (80 %) of ``exact``, the agent about
  as good as the first-time player: the level is hard for players too. When every seed was
  trained on this level (plain training or practice) and the agent gets through at a phase the
  first-time player does not, the sentence says so instead ("hard for players: ... trained on
  this level, the agent gets through where a first-time player would not, so practice gets
  through and the level is hard for first-time players"): the kind is the same, since the
  level is still hard for a first-time player, but the agent is not what finds it hard.
* ``agrees`` -- otherwise: the agent, the first-time player and the exact search agree; the
  number measures the level.

Each seed also says whether its training converged (``True`` / ``False`` / ``None`` unknown);
a seed that did not converge is named in the sentence, and a model replayed on a level it was
never trained on says so (``trained_here``) instead of a convergence on this level: "first-time
model" for the shipped one (``shipped``), "model trained on other levels" for any other (a
seed whose own training did not converge is still named).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

__all__ = [
    "AGENT_SHARE",
    "KINDS",
    "NOT_TRAINED_HERE",
    "PLAYER_SHARE",
    "NOT_HERE",
    "PRACTICE_HARD",
    "PRACTISED",
    "SeedVerdict",
    "TRAINED_ELSEWHERE",
    "Verdict",
    "agent_verdict",
]

#: The verdict's kinds, in the order they are checked.
KINDS = ("impossible", "unfair", "agent-limited", "hard-for-players", "agrees")
#: Below this share of the fair phases (mean over seeds) the agent is ``agent-limited``.
AGENT_SHARE = 0.8
#: Below this share of the exact search's phases the first-time player finds the level hard.
PLAYER_SHARE = 0.8
#: What the sentence says of the shipped first-time model replayed on a level.
NOT_TRAINED_HERE = "first-time model, not trained on this level"
#: What it says of a model trained on other levels (a ``stealthsim train`` of other levels).
TRAINED_ELSEWHERE = "model trained on other levels, not on this level"
#: What it says when it is not known whether the model is the shipped one (old saved runs).
NOT_HERE = "not trained on this level"
#: What a ``hard-for-players`` sentence says of a model trained on this level (plain training
#: or practice) that gets through at a phase the first-time player does not.
PRACTISED = "trained on this level, the agent gets through where a first-time player would not"
#: And what that means for the level.
PRACTICE_HARD = "practice gets through and the level is hard for first-time players"


@dataclass(frozen=True)
class SeedVerdict:
    """One training seed's part of a verdict."""

    seed: int
    """The model's training seed."""
    successes: int
    """Entry phases it got through."""
    fair_successes: int
    """Of those, the phases the first-time player also got through."""
    converged: bool | None
    """Whether its training converged on its training levels (``None``: unknown)."""
    trained_here: bool | None = None
    """Whether it was trained on this level (``None``: unknown)."""
    shipped: bool | None = None
    """Whether it is the shipped first-time model (``None``: unknown)."""

    def to_dict(self) -> dict[str, Any]:
        """Plain data (JSON)."""
        return {
            "seed": self.seed,
            "successes": self.successes,
            "fair_successes": self.fair_successes,
            "converged": self.converged,
            "trained_here": self.trained_here,
            "shipped": self.shipped,
        }


@dataclass(frozen=True)
class Verdict:
    """Whether an agent's success on one level measures the level or the agent."""

    kind: str
    """One of :data:`KINDS`."""
    sentence: str
    """The verdict in one plain sentence, about counts of phases."""
    phases: int
    """Entry phases (per seed)."""
    exact: int
    """Phases the exact search gets through unseen."""
    fair: int
    """Phases the first-time player gets through."""
    agent: int
    """The agent's successes over every seed and phase (of ``seeds * phases`` runs)."""
    agent_fair: int
    """The agent's successes over the fair phases (of ``seeds * fair`` runs)."""
    per_seed: tuple[SeedVerdict, ...]
    """Each seed's counts and convergence, in seed order."""

    @property
    def seeds(self) -> int:
        """Training seeds."""
        return len(self.per_seed)

    @property
    def agent_fair_share(self) -> float | None:
        """The agent's success over the fair phases, the mean over seeds (``None``: none)."""
        runs = self.fair * self.seeds
        return self.agent_fair / runs if runs else None

    def to_dict(self) -> dict[str, Any]:
        """The ``verdict`` object of the JSON: kind, sentence, counts, per seed."""
        return {
            "kind": self.kind,
            "sentence": self.sentence,
            "phases": self.phases,
            "exact": self.exact,
            "fair": self.fair,
            "seeds": self.seeds,
            "agent": self.agent,
            "agent_runs": self.phases * self.seeds,
            "agent_fair": self.agent_fair,
            "agent_fair_runs": self.fair * self.seeds,
            "per_seed": [s.to_dict() for s in self.per_seed],
        }


def _count(n: int, of: int) -> str:
    return f"{n}/{of}"


def _and(items: Sequence[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _agent_text(per_seed: Sequence[SeedVerdict], phases: int, fair: int | None = None) -> str:
    """``the agent at 4/10 and 6/10 (seeds 0 and 1)``; with ``fair``, its part of those too."""
    counts = _and([_count(s.successes, phases) for s in per_seed])
    notes = [] if len(per_seed) == 1 else [f"seeds {_and([str(s.seed) for s in per_seed])}"]
    if fair is not None:
        at_fair = _and([_count(s.fair_successes, fair) for s in per_seed])
        notes.append(f"{at_fair} of the first-time player's phases")
    return f"the agent at {counts}" + (f" ({'; '.join(notes)})" if notes else "")


def _training_text(per_seed: Sequence[SeedVerdict], applicable: bool = True) -> str:
    """What the sentence says of the seeds' trainings ("" when every seed converged).

    Where the exact search gets through at no phase (``applicable`` false) there is nothing to
    converge to: a seed whose convergence is unknown is "not applicable", as its training says.

    A model never trained on this level says so: :data:`NOT_TRAINED_HERE` for the shipped
    first-time model, :data:`TRAINED_ELSEWHERE` for a model trained on other levels,
    :data:`NOT_HERE` when which is unknown; its own training's convergence (on its training
    levels), when known and not reached, is still named.
    """
    stalled = [str(s.seed) for s in per_seed if s.converged is False]
    many = "s" if len(stalled) > 1 else ""
    if per_seed and all(s.trained_here is False for s in per_seed):
        if all(s.shipped is True for s in per_seed):
            where = NOT_TRAINED_HERE
        elif all(s.shipped is False for s in per_seed):
            where = TRAINED_ELSEWHERE
        else:
            where = NOT_HERE
        if not stalled:
            return where
        said = f"seed{many} {_and(stalled)} did not converge on its training levels"
        return f"{where}; {said}"
    parts = []
    if stalled:
        parts.append(f"seed{many} {_and(stalled)} did not converge")
    unknown = [str(s.seed) for s in per_seed if s.converged is None]
    state = "unknown" if applicable else "not applicable"
    if unknown and len(unknown) == len(per_seed):
        parts.append(f"convergence {state}")
    elif unknown:
        parts.append(
            f"convergence of seed{'s' if len(unknown) > 1 else ''} {_and(unknown)} {state}"
        )
    return "; ".join(parts)


def agent_verdict(
    entry_safe: Sequence[bool],
    fair: Sequence[bool],
    outcomes: Sequence[Sequence[bool]],
    converged: Sequence[bool | None] | None = None,
    *,
    seeds: Sequence[int] | None = None,
    trained_here: Sequence[bool | None] | None = None,
    unfair_moments: int | None = None,
    shipped: Sequence[bool | None] | None = None,
) -> Verdict:
    """The verdict of one level from its per-phase facts (see the module docstring).

    Parameters
    ----------
    entry_safe
        Per entry phase, whether the exact search gets through unseen.
    fair
        Per entry phase, whether the first-time player gets through.
    outcomes
        Per seed, per entry phase, whether the agent got through.
    converged
        Per seed, whether its training converged on its own training levels, as its training
        summary says (``None``: unknown; default all unknown).
    seeds
        The seeds' numbers, for the sentence (default ``0 .. K-1``).
    trained_here
        Per seed, whether it was trained on this level (``None``: unknown); when no seed was,
        the sentence says so (see ``shipped``).
    unfair_moments
        How many of the first-time player's captures were unfair moments
        (:func:`~stealthsim.metrics.fairness.unfair_moments`; ``None``: unknown). Only with at
        least one is a level the player never gets through ``unfair``.
    shipped
        Per seed, whether it is the shipped first-time model (``None``: unknown). A model not
        trained here is called the "first-time model" only when it is the shipped one
        (:data:`NOT_TRAINED_HERE`), else "model trained on other levels"
        (:data:`TRAINED_ELSEWHERE`), or just :data:`NOT_HERE` when unknown.

    Returns
    -------
    Verdict

    Raises
    ------
    ValueError
        When the per-phase lists differ in length or there is no seed or no phase.
    """
    n = len(entry_safe)
    if n == 0 or not outcomes:
        raise ValueError("a verdict needs at least one entry phase and one seed")
    if len(fair) != n or any(len(o) != n for o in outcomes):
        raise ValueError("entry_safe, fair and every seed's outcomes need one value per phase")
    k = len(outcomes)
    seeds = list(range(k)) if seeds is None else [int(s) for s in seeds]
    converged = [None] * k if converged is None else list(converged)
    trained_here = [None] * k if trained_here is None else list(trained_here)
    shipped = [None] * k if shipped is None else list(shipped)
    if len(seeds) != k or len(converged) != k or len(trained_here) != k or len(shipped) != k:
        raise ValueError("seeds, converged, trained_here and shipped need one value per seed")
    exact = sum(bool(s) for s in entry_safe)
    n_fair = sum(bool(f) for f in fair)
    per_seed = tuple(
        SeedVerdict(
            seed=seeds[i],
            successes=sum(bool(o) for o in outcomes[i]),
            fair_successes=sum(1 for o, f in zip(outcomes[i], fair, strict=True) if o and f),
            converged=None if converged[i] is None else bool(converged[i]),
            trained_here=None if trained_here[i] is None else bool(trained_here[i]),
            shipped=None if shipped[i] is None else bool(shipped[i]),
        )
        for i in range(k)
    )
    agent = sum(s.successes for s in per_seed)
    agent_fair = sum(s.fair_successes for s in per_seed)
    share = agent_fair / (n_fair * k) if n_fair else None
    # at the exact-safe phases: the player's count, and the agent's mean over its seeds
    player_safe = sum(1 for f, e in zip(fair, entry_safe, strict=True) if f and e)
    agent_safe = sum(1 for o in outcomes for x, e in zip(o, entry_safe, strict=True) if x and e) / k
    fewer = agent_safe < player_safe
    # trained here (plain training or practice) and through where the first-time player is not
    practised = all(s.trained_here is True for s in per_seed) and any(
        s.successes > s.fair_successes for s in per_seed
    )
    exact_text = f"the exact search gets through at {_count(exact, n)} phases"
    fair_text = f"a careful first-time player at {_count(n_fair, n)}"
    agent_text = _agent_text(per_seed, n)
    if exact == 0:
        kind = "impossible"
        why = "no player gets through, so the agent's number is the level's"
        sentence = f"impossible: the exact search gets through at 0/{n} phases, {agent_text}: {why}"
    elif n_fair == 0 and unfair_moments:
        kind = "unfair"
        sentence = (
            f"unfair: {exact_text}, a careful first-time player at 0/{n}, {agent_text}: only "
            "foreknowledge of the enemies gets through, which no first-time player has"
        )
    elif share is not None and share < AGENT_SHARE and fewer:
        kind = "agent-limited"
        # which phases it misses: those the first-time player gets through
        agent_text = _agent_text(per_seed, n, n_fair if n_fair < n else None)
        sentence = (
            f"agent-limited: {exact_text}, {fair_text}, {agent_text}, so the agent, not the "
            "level, fails here"
        )
    elif n_fair == 0:
        kind = "hard-for-players"
        fair_captures = "none of the first-time player's captures was unfair"
        if practised:
            said = f"{fair_captures}; " if unfair_moments == 0 else ""
            sentence = (
                f"hard for players: {exact_text}, a careful first-time player at 0/{n}, "
                f"{agent_text}: {said}{PRACTISED}, so {PRACTICE_HARD}"
            )
        else:
            said = f"{fair_captures}, " if unfair_moments == 0 else ""
            sentence = (
                f"hard for players too: {exact_text}, a careful first-time player at 0/{n}, "
                f"{agent_text}: {said}so the level, not the agent, is hard"
            )
    elif n_fair < PLAYER_SHARE * exact:
        kind = "hard-for-players"
        if practised:
            missed = (
                ""
                if share is None or share >= AGENT_SHARE
                else ", though not at every phase the first-time player gets through"
            )
            sentence = (
                f"hard for players: {exact_text}, {fair_text}, {agent_text}: {PRACTISED}"
                f"{missed}, so {PRACTICE_HARD}"
            )
        else:
            where = (
                "the agent gets through where a first-time player does"
                if share is None or share >= AGENT_SHARE
                else "the agent gets through at as many phases as a first-time player or "
                "more, if not the same ones"
            )
            sentence = (
                f"hard for players too: {exact_text}, {fair_text}, {agent_text}: {where}, so "
                "the level, not the agent, is hard"
            )
    else:
        kind = "agrees"
        sentence = f"agrees: {exact_text}, {fair_text}, {agent_text}: the number measures the level"
    training = _training_text(per_seed, applicable=exact > 0)
    if training:
        sentence += f" ({training})"
    return Verdict(kind, sentence, n, exact, n_fair, agent, agent_fair, per_seed)
