"""Prioritised level replay (Jiang, Grefenstette & Rocktäschel 2021): train on what still fails.

Without it an epoch plays every training level once, in order (:func:`~stealthsim.agent.train.
epoch_rounds`). With ``TrainConfig.level_replay`` an epoch plays the ``level_fixed`` first
levels, then ``level_episodes`` episodes (default: one per other level) on levels drawn by a
:class:`LevelSampler`; the epoch kernel is unchanged, it plays the schedule it is given.

* **Solvable levels only.** The exact search (:func:`~stealthsim.planners.search.entry_safety`)
  judges each level at :data:`SCORE_PHASES` entry phases once, before training. A level with no
  safe phase is never drawn: nobody can get through it, so failing it says nothing of the agent.
* **Score** ``S_i``, from ``p``, the share of a level's safe entry phases at which the greedy
  policy (the replay of ``simulate``) gets through, re-measured every ``level_score_every``
  epochs with the current weights: ``"failure"``, ``S = 1 - p`` (what the agent still fails);
  or ``"learnability"``, ``S = p (1 - p)`` (what it gets through sometimes: neither solved nor
  out of reach; Tzannetos et al. 2023, Rutherford et al. 2024). Before the first scoring every
  level scores 1, above any measured score, so it is tried early.
* **Fixed levels.** The first ``level_fixed`` levels are played every epoch, in order, as
  without level replay; the draws come from the others.
* **Draw** each episode's level from ``P = (1 - rho) P_score + rho P_stale``:
  ``P_score ~ (1 / rank(S_i)) ** (1 / beta)`` (rank 1 the highest score; equal scores share the
  better rank, so levels failed alike are drawn alike), and ``P_stale ~ c - C_i``, episodes since
  the level was last drawn (``c`` episodes so far), which brings every solvable level back in
  time. The draws are sequential, so a level drawn once is less stale for the next draw.

The sampler's random numbers come from ``seeding.rng(seed, LEVEL_REPLAY_STREAM)``, a stream of
the training seed of its own (the main stream draws the same numbers as without it), and the
greedy scoring is deterministic, so the same seed gives the same schedule and the same bytes.
Its state (scores, staleness, generator) travels in the training checkpoint.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from stealthsim import seeding
from stealthsim.constants import GOAL
from stealthsim.errors import StealthsimError
from stealthsim.world.world import World

#: Entry phases per level at which the exact search and the greedy scoring judge it
#: (the same phases as ``simulate --runs 10`` and the validation tables).
SCORE_PHASES = 10
#: The sub-stream of the training seed the sampler draws from (1 is the reverse curriculum's).
LEVEL_REPLAY_STREAM = 2


def safe_entry_phases(world: World, runs: int = SCORE_PHASES) -> np.ndarray:
    """The entry phases (of ``runs`` spread over the cycle) the exact search gets through."""
    from stealthsim.agent.replay import entry_phases
    from stealthsim.planners.search import entry_safety

    phases = entry_phases(world, runs)
    return phases[np.asarray(entry_safety(world, phases), dtype=bool)].astype(np.int64)


def level_score(success: float, kind: str = "failure") -> float:
    """A level's score from its greedy success share ``p``: ``1 - p``, or ``p (1 - p)``."""
    return success * (1.0 - success) if kind == "learnability" else 1.0 - success


def rank_weights(scores: np.ndarray, beta: float) -> np.ndarray:
    """``(1 / rank) ** (1 / beta)``, normalised; rank 1 is the highest score, ties share a rank."""
    scores = np.asarray(scores, dtype=np.float64)
    if scores.size == 0:
        return scores
    rank = 1 + (scores[None, :] > scores[:, None]).sum(axis=1)
    h = (1.0 / rank) ** (1.0 / beta)
    return h / h.sum()


@dataclass(eq=False)
class LevelSampler:
    """Which training levels an epoch plays, drawn by how the agent fails them.

    Build it with :meth:`for_worlds`; the training driver calls :meth:`rounds` before each epoch
    and :meth:`rescore` every ``score_every`` epochs.
    """

    safe_phases: list[np.ndarray]
    """Per level, the entry phases where the exact search gets through (empty: unsolvable)."""
    beta: float
    """Temperature of the rank prioritisation."""
    rho: float
    """Share of staleness in each draw."""
    episodes: int
    """Episodes per epoch."""
    score_every: int
    """Epochs between greedy re-scorings."""
    score: str
    """How a greedy success share ``p`` becomes a score: "failure" or "learnability"."""
    fixed: int
    """The first ``fixed`` levels are played every epoch and never drawn."""
    rng: np.random.Generator
    """The sampler's own random stream."""
    scores: np.ndarray
    """float64 [L]: share of safe phases the greedy policy fails (1 before the first scoring,
    0 for a level with no safe phase)."""
    last: np.ndarray
    """int64 [L]: episode count when the level was last drawn (0: not yet)."""
    plays: np.ndarray
    """int64 [L]: episodes drawn on each level so far."""
    count: int = 0
    """Episodes drawn so far."""

    @classmethod
    def for_worlds(
        cls,
        worlds: Sequence[World],
        config: Any,
        safe_phases: Sequence[Sequence[int]] | None = None,
    ) -> LevelSampler:
        """The sampler of ``config`` (its ``level_*`` fields and seed) over ``worlds``.

        ``safe_phases`` (per level, the safe entry phases) skips the exact search when the
        caller has it already; otherwise :func:`safe_entry_phases` runs on every level.

        Raises
        ------
        StealthsimError
            When no level has a safe entry phase (nothing could be prioritised).
        """
        if safe_phases is None:
            safe = [safe_entry_phases(w) for w in worlds]
        else:
            if len(safe_phases) != len(worlds):
                raise StealthsimError(
                    f"level replay: {len(safe_phases)} lists of safe phases for "
                    f"{len(worlds)} levels"
                )
            safe = [np.asarray(p, dtype=np.int64).reshape(-1) for p in safe_phases]
        n = len(worlds)
        fixed = int(config.level_fixed)
        if fixed >= n:
            raise StealthsimError(
                f"level replay: {fixed} fixed levels leave none of the {n} levels to draw"
            )
        if not any(len(p) for p in safe[fixed:]):
            raise StealthsimError(
                "level replay: no training level has an entry phase the exact search gets "
                "through, so none can be prioritised"
            )
        return cls(
            safe_phases=safe,
            beta=float(config.level_beta),
            rho=float(config.level_rho),
            episodes=int(config.level_episodes) or n - fixed,
            score_every=int(config.level_score_every),
            score=str(config.level_score),
            fixed=fixed,
            rng=seeding.rng(config.seed, LEVEL_REPLAY_STREAM),
            # unknown counts as failed; an unsolvable level scores 0 and is never drawn
            scores=np.array([1.0 if len(p) else 0.0 for p in safe], dtype=np.float64),
            last=np.zeros(n, dtype=np.int64),
            plays=np.zeros(n, dtype=np.int64),
        )

    @property
    def solvable(self) -> np.ndarray:
        """Levels (bool [L]) with at least one safe entry phase."""
        return np.array([len(p) > 0 for p in self.safe_phases], dtype=bool)

    @property
    def drawable(self) -> np.ndarray:
        """Levels (bool [L]) that may be drawn: solvable and not fixed."""
        ok = self.solvable
        ok[: self.fixed] = False
        return ok

    def probabilities(self) -> np.ndarray:
        """float64 [L]: the chance of each level at the next draw (0 for unsolvable ones)."""
        ok = self.drawable
        p = np.zeros(len(self.safe_phases), dtype=np.float64)
        p_score = rank_weights(self.scores[ok], self.beta)
        stale = (self.count - self.last[ok]).astype(np.float64)
        total = stale.sum()
        p_stale = stale / total if total > 0 else np.full(ok.sum(), 1.0 / ok.sum())
        p[ok] = (1.0 - self.rho) * p_score + self.rho * p_stale
        return p / p.sum()

    def draw(self, n: int) -> np.ndarray:
        """Draw the levels of ``n`` episodes, one after the other (int64 [n])."""
        out = np.empty(n, dtype=np.int64)
        for k in range(n):
            p = self.probabilities()
            # inverse CDF with one uniform: the same numbers on every machine and numpy version
            i = int(np.searchsorted(np.cumsum(p), self.rng.random() * p.sum(), side="right"))
            i = min(i, len(p) - 1)
            while p[i] == 0.0:  # never land on a level of probability 0 (rounding at the edge)
                i -= 1
            out[k] = i
            self.count += 1
            self.last[i] = self.count
            self.plays[i] += 1
        return out

    def rounds(self, n_agents: int) -> list[np.ndarray]:
        """Draw the next epoch: ``episodes`` levels in lock-step rounds of at most ``n_agents``."""
        levels = np.concatenate([np.arange(self.fixed, dtype=np.int64), self.draw(self.episodes)])
        return [levels[i : i + n_agents] for i in range(0, len(levels), n_agents)]

    def rescore(
        self,
        weights: Sequence[np.ndarray],
        config: Any,
        worlds: Sequence[World],
        sensors: list[Any] | None = None,
    ) -> list[Any]:
        """Re-measure every solvable level's score with the greedy policy of ``weights``.

        ``weights`` are the kernel's packed ``(w_in, b_hid, w_out, b_out)``
        (:meth:`~stealthsim.agent.qcon.QconModel.packed`); ``sensors`` caches
        :func:`~stealthsim.agent.sensors.level_sensors` per level (filled on the first call;
        pass the returned list back).
        """
        from stealthsim.agent.replay import level_state, run_greedy
        from stealthsim.agent.sensors import level_sensors

        if sensors is None:
            sensors = [None] * len(worlds)
        for i, world in enumerate(worlds):
            phases = self.safe_phases[i]
            if len(phases) == 0:
                continue
            if sensors[i] is None:
                sensors[i] = level_sensors(world, config)
            state = level_state(world, sensors[i], weights, phases, world.horizon_requested)
            outcome = run_greedy(state).outcome
            self.scores[i] = level_score(float(np.mean(outcome == GOAL)), self.score)
        return sensors

    # -- checkpoints ---------------------------------------------------------------------------
    def state(self) -> dict[str, Any]:
        """What a checkpoint stores (JSON-ready)."""
        return {
            "scores": [float(s) for s in self.scores],
            "last": [int(v) for v in self.last],
            "plays": [int(v) for v in self.plays],
            "count": int(self.count),
            "rng": self.rng.bit_generator.state,
        }

    def restore(self, state: dict[str, Any]) -> None:
        """Continue from :meth:`state` (a checkpoint's)."""
        try:
            scores = np.array(state["scores"], dtype=np.float64)
            last = np.array(state["last"], dtype=np.int64)
            plays = np.array(state["plays"], dtype=np.int64)
            if not scores.shape == last.shape == plays.shape == self.scores.shape:
                raise ValueError("another number of levels")
            self.scores, self.last, self.plays = scores, last, plays
            self.count = int(state["count"])
            self.rng.bit_generator.state = state["rng"]
        except (KeyError, TypeError, ValueError) as exc:
            raise StealthsimError(f"level replay state of the checkpoint: {exc}") from exc

    def summary(self) -> dict[str, Any]:
        """The levels' scores and how often each was drawn (for logs and the docs' tables)."""
        return {
            "episodes": int(self.count),
            "solvable": int(self.solvable.sum()),
            "scores": [round(float(s), 4) for s in self.scores],
            "plays": [int(v) for v in self.plays],
        }
