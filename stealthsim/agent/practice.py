"""Practice on one level: a reverse curriculum along the exact path, a starting model, a verdict.

``stealthsim train LEVEL`` on a single level with the player preset is *practice*
(:func:`practice_enabled`). These things make it converge where plain training stalls:

1. **A reverse curriculum** (Florensa et al. 2017; Salimans & Chen 2018, who learned Montezuma's
   Revenge from one demonstration this way). :class:`ReverseCurriculum` cuts the exact search's
   optimal path (:func:`~stealthsim.planners.search.plan_optimal`) into :data:`BANDS` bands of
   start states. An episode starts at a state of the current band: the path's cell and heading,
   entered at the world step at which the path is there (so it lies inside the
   :func:`~stealthsim.planners.search.safe_region` at that step). The first band is next to the
   goal; once the episodes from the band reach the goal in at least :data:`THRESHOLD` of the last
   :data:`WINDOW` of them, the band moves one step back toward the real start. After the last
   band (the real start itself, entered at step 0) is passed, or at :data:`SHARE` of the epochs
   at the latest, the rest of the epochs start from the real start at entry phases spread
   evenly over the enemies' cycle (:data:`SPREAD`, :meth:`ReverseCurriculum.real_phase`).
2. **The starting model** (:func:`starting_model`): the shipped first-time model when the
   installation has one (``stealthsim.agent.shipped.shipped_model``), else a model or checkpoint
   given by the caller, else fresh networks.
3. **Never worse than first time** (:func:`keep_better`): after practice both the starting model
   and the practised one are judged at the check phases as each would be reported (the practised
   one by :func:`check_rate`: the worse of the networks alone and the replay as reported; the
   first-time one by :func:`first_time_rate`, as a first-time answer replays it, with the
   first-time player's foresight); the better one over the phases the exact search gets through
   is kept (a tie keeps the practised one), and a kept first-time model replays with foresight.
4. **The exact path as a demonstration** (:class:`Demonstration`): after every epoch its
   transitions from the epoch's start row (from the real start once the curriculum is over) are
   replayed backwards as a lesson, :data:`DEMO_PASSES` times.
5. **Greedy checks, early stop and restarts** (:class:`GreedyWatch`, :func:`practise`): every
   :data:`CHECK_EVERY` epochs the model is replayed greedily from the real start at
   :data:`CHECK_RUNS` entry phases none of which the report uses (:func:`check_phases`), with
   its networks alone and as the report replays it (:func:`check_rate`: the worse counts); the
   best weights seen are kept, practice stops once every exact-safe phase succeeds, and a seed
   that has not got there within its epochs is restarted (from the other shipped model, or on
   another random stream), :data:`ATTEMPTS` attempts in all.

Each practised seed says whether it *converged*: whether the model it keeps gets through at
least :data:`CONVERGED_RATE` of the exact-safe entry phases (plain training keeps
:func:`converged`, over its training episodes). A seed that did not converge after its restarts
is reported (``converged: false`` in the summary and a line from ``train``). On a level where no
check phase is exact-safe there is nothing to converge to: practice stops at its first check,
does not restart, and says ``converged: null`` (not applicable) and why.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from stealthsim.errors import StealthsimError

__all__ = [
    "BANDS",
    "CONVERGE_WINDOW",
    "ATTEMPTS",
    "CHECK_EVERY",
    "CHECK_RUNS",
    "CONVERGED_RATE",
    "FINETUNE_TEMP",
    "GOLDEN",
    "REPORT_RUNS",
    "SHARE",
    "SPREAD",
    "THRESHOLD",
    "WINDOW",
    "Demonstration",
    "Demonstrations",
    "GreedyWatch",
    "ReverseCurriculum",
    "converged",
    "check_phases",
    "check_rate",
    "first_time_rate",
    "greedy_successes",
    "keep_better",
    "optimal_path",
    "practice_config",
    "practice_epochs",
    "practice_enabled",
    "practise",
    "restart_starts",
    "starting_model",
]

#: Bands of start states along the optimal path (the last band holds the real start).
BANDS = 8
#: Episodes from a band over which its success is measured.
WINDOW = 10
#: Success from the current band (over its last WINDOW episodes) that moves the band back.
THRESHOLD = 0.8
#: At most this share of the epochs starts on the path; the rest start from the real start.
SHARE = 0.5
#: ``converged`` looks at the last this many epochs from the real start.
CONVERGE_WINDOW = 20
#: Epochs of practice when none are asked for (the player preset's 3000 are for many levels).
PRACTICE_EPOCHS = 600
#: Lesson-replay passes over each episode that reached the goal, in practice (Lin 1992): with
#: the curriculum's short episodes near the goal this carries the goal's value down the path.
PRACTICE_REPLAY = 2
#: Boltzmann temperature at the first epoch when practice starts from a trained model (fresh
#: networks keep the preset's 1.0): a trained model explored at 1.0 forgets what it knew.
FINETUNE_TEMP = 0.3
#: Epochs between practice's greedy checks (:class:`GreedyWatch`; a check is a few ms).
CHECK_EVERY = 10
#: Entry phases of a greedy check (:func:`check_phases`): spread over the cycle's steps that are
#: not the report's :data:`REPORT_RUNS`, so that nothing practice chooses (when to stop, which
#: weights, which model is kept) is chosen on the phases its success is reported at. 40, not 20,
#: since checks judge the replay as reported too (:func:`check_rate`; measured on validation
#: levels, docs/agent.md "Practice judged as it is reported").
CHECK_RUNS = 40
#: The golden ratio's fractional part, the step of practice's phase sequences (check phases,
#: :func:`check_phases`; entry phases after the curriculum, :meth:`ReverseCurriculum.real_phase`):
#: ``k * GOLDEN mod 1`` is spread evenly over [0, 1) after any number of steps, and unlike a grid
#: it does not meet a sub-cycle of the enemies' cycle at a few of its steps only.
GOLDEN = 0.6180339887498949
#: The entry phases the report replays at (``train``'s default ``--runs``), which the checks avoid.
REPORT_RUNS = 10
#: Attempts per seed: the first from the starting model, the others restarts of a seed that has
#: not converged (:func:`restart_starts`), each with the run's epochs.
ATTEMPTS = 2
#: Lesson-replay passes of the exact path (the demonstration, :class:`Demonstration`) after each
#: epoch of practice: from the epoch's start row while the curriculum runs, from the real start
#: after it. 0 turns the demonstration off.
DEMO_PASSES = 2
#: A band is also passed as soon as the greedy replay from its farthest row (at the path's step)
#: reaches the goal unseen, without waiting for :data:`WINDOW` episodes.
GREEDY_PASS = True
#: A practised seed has converged when the kept model's greedy success over the exact-safe entry
#: phases is at least this (the issue's per-seed target).
CONVERGED_RATE = 0.8
#: After the curriculum, the epochs from the real start enter at phases spread evenly over the
#: enemies' cycle (:meth:`ReverseCurriculum.real_phase`) instead of at random ones.
SPREAD = True


@dataclass
class ReverseCurriculum:
    """Start states along the optimal path, moved back toward the start as the agent succeeds.

    ``path`` holds rows ``(t, x, y, heading)`` of the optimal path from the real start (row 0,
    step 0) to the goal. Call :meth:`start` before an epoch and :meth:`record` after it.
    """

    path: np.ndarray
    bands: int = BANDS
    window: int = WINDOW
    threshold: float = THRESHOLD
    share: float = SHARE
    band: int = 0
    """The current band: 0 is next to the goal, ``bands - 1`` ends at the real start."""
    done_at: int | None = None
    """The epoch at which the curriculum ended (None while it runs)."""
    passed: int = 0
    """Bands the agent has passed."""
    safe_times: list[np.ndarray] | None = None
    """Per path row, the steps in ``[0, period)`` at which its cell is in the safe region; an
    episode from a row enters at one of them drawn at random half of the time (else at the
    path's own step), so the curriculum also teaches other timings than the path's."""
    world: Any = None
    """The level (for the demonstration); None: no demonstration."""
    demo_passes: int = DEMO_PASSES
    """Passes of the exact path's lesson after each epoch (:class:`Demonstration`)."""
    greedy_pass: bool = GREEDY_PASS
    """Pass a band once the greedy replay from its farthest row gets through (:meth:`teach`)."""
    spread: bool = SPREAD
    """After the curriculum, enter the real start at evenly spread phases (:meth:`real_phase`)."""
    _recent: list[float] = field(default_factory=list)
    _real: int = 0
    _offset: float | None = None
    _on_path: bool = False
    _row: int = 0
    _demo: Any = None
    _greedy_ok: bool = False

    @classmethod
    def for_world(cls, world: Any, **options: Any) -> ReverseCurriculum | None:
        """The curriculum of ``world``, or None when the exact search finds no path."""
        from stealthsim.planners.search import safe_region

        path = optimal_path(world)
        if path is None:
            return None
        safe = safe_region(world)
        inside = safe[path[:, 0] % safe.shape[0], path[:, 2], path[:, 1]]
        if not inside.all():  # pragma: no cover - an optimal path lies in the safe region
            path = path[inside]
        if len(path) == 0:  # pragma: no cover
            return None
        period = max(1, min(int(world.period), safe.shape[0]))
        times = [np.flatnonzero(safe[:period, y, x]) for _, x, y, _ in path]
        return cls(path=path, safe_times=times, world=world, **options)

    def band_rows(self, band: int) -> range:
        """Rows of ``path`` in ``band`` (band 0 next to the goal)."""
        n = len(self.path)
        k = self.bands - band
        lo = n * (k - 1) // self.bands
        hi = max(lo + 1, n * k // self.bands)
        return range(lo, hi)

    def start(self, epoch: int, epochs: int, rng: np.random.Generator) -> np.ndarray | None:
        """``(t, x, y, heading)`` to start this epoch from, or None for the real start."""
        if self.done_at is None and epoch >= int(self.share * epochs):
            self.done_at = epoch
        if self.done_at is not None:
            self._on_path = False
            return None
        rows = self.band_rows(self.band)
        self._on_path = True
        k = rows.start + int(rng.integers(0, len(rows)))
        self._row = k
        row = self.path[k].copy()
        times = self.safe_times[k] if self.safe_times is not None else None
        if times is not None and len(times) and rng.random() < 0.5:
            row[0] = times[int(rng.integers(0, len(times)))]
        return row

    def real_phase(self, period: np.ndarray, rng: np.random.Generator) -> np.ndarray | None:
        """The entry phase of an epoch from the real start (``period``: per agent), or None.

        With :attr:`spread`, the k-th such epoch enters at ``floor(period * ((u + k * GOLDEN)
        mod 1))``, ``u`` drawn once from ``rng``: spread evenly over the cycle however many
        epochs there are. Without it None: the training draws a random phase.
        """
        if not self.spread:
            return None
        if self._offset is None:
            self._offset = float(rng.random())
        frac = (self._offset + self._real * GOLDEN) % 1.0
        self._real += 1
        return (np.asarray(period, dtype=np.int64) * frac).astype(np.int64)

    def teach(self, packed: Any, config: Any, weights: tuple[np.ndarray, ...], lr: float) -> None:
        """After an epoch: replay the exact path as a lesson into the kernel's ``weights``.

        From the epoch's start row while the curriculum runs, from the real start after it
        (:class:`Demonstration`, :attr:`demo_passes` passes at step size ``lr``).
        """
        self._greedy_ok = False
        if self.world is None:
            return
        if self._demo is None:
            self._demo = Demonstration(self.world, self.path, config, packed)
        if self.demo_passes > 0:
            self._demo.replay(self._row if self._on_path else 0, weights, lr, self.demo_passes)
        if self.greedy_pass and self._on_path:
            self._greedy_ok = self.greedy_from(self.band_rows(self.band).start, weights)

    def greedy_from(self, row: int, weights: tuple[np.ndarray, ...]) -> bool:
        """Whether the greedy replay from path row ``row``, at the path's step, gets through."""
        from stealthsim.agent.replay import level_state, run_greedy
        from stealthsim.constants import GOAL

        t, x, y, h = (int(v) for v in self.path[row])
        steps = self.world.horizon_requested
        state = level_state(self.world, self._demo.sensors, weights, [t], steps, (x, y, h))
        outcome = run_greedy(state).outcome
        return bool(outcome[0] == GOAL)

    def record(self, epoch: int, reached: float) -> None:
        """The epoch's success; moves the band back when the agent succeeds from it."""
        if not self._on_path:
            return
        self._recent = (self._recent + [reached])[-self.window :]
        episodes = len(self._recent) >= self.window and np.mean(self._recent) >= self.threshold
        if episodes or self._greedy_ok:
            self.passed += 1
            self._recent = []
            if self.band + 1 >= self.bands:
                self.done_at = epoch + 1
            else:
                self.band += 1

    def summary(self) -> dict[str, Any]:
        """What the curriculum did, for the training summary."""
        return {
            "path_steps": int(len(self.path)),
            "bands": self.bands,
            "bands_passed": self.passed,
            "curriculum_epochs": self.done_at,
            "window": self.window,
            "threshold": self.threshold,
            "share": self.share,
            "demo_passes": self.demo_passes if self.world is not None else 0,
            "greedy_pass": self.greedy_pass and self.world is not None,
        }


@dataclass
class GreedyWatch:
    """Practice's convergence check: the greedy replay every :data:`CHECK_EVERY` epochs.

    Called by :func:`~stealthsim.agent.train.train` after every epoch (its ``stop``). Every
    ``every`` epochs the current model is replayed greedily from the real start at ``runs``
    entry phases; its :func:`check_rate` over the phases where the exact search gets through
    (``safe``) is the check's rate. The best weights seen are kept (a tie keeps the later ones),
    and the training stops once every safe phase succeeds: the time saved pays for restarts. When no
    check phase is exact-safe (``safe`` all False) there is nothing to converge to: the training
    stops at the first check.
    """

    world: Any
    safe: tuple[bool, ...] | None
    runs: int = CHECK_RUNS
    every: int = CHECK_EVERY
    best_rate: float = -1.0
    best_epoch: int | None = None
    stopped_at: int | None = None
    checks: list[tuple[int, float]] = field(default_factory=list)
    _best: tuple[np.ndarray, ...] | None = None

    def rate(self, model: Any, floor: float = -1.0) -> float:
        """:func:`check_rate` of ``model`` over the safe check phases (``floor`` as it takes it)."""
        return check_rate(model, self.world, check_phases(self.world, self.runs), self.safe, floor)

    def _note(self, epoch: int, model: Any) -> float:
        # a check below the best so far decides nothing: it need not replay twice (its entry in
        # ``checks`` is then the networks alone's rate, above the lower of the two)
        rate = self.rate(model, self.best_rate)
        self.checks.append((epoch, rate))
        if rate >= self.best_rate:
            self.best_rate, self.best_epoch = rate, epoch
            self._best = tuple(
                a.copy() for a in (model.w_in, model.b_hidden, model.w_out, model.b_out)
            )
        return rate

    def __call__(self, epoch: int, model_at: Any) -> bool:
        """After epoch ``epoch``: check every ``every`` epochs; True stops the training."""
        if epoch % self.every:
            return False
        rate = self._note(epoch, model_at())
        if rate >= 1.0 or not self.any_safe:
            self.stopped_at = epoch
            return True
        return False

    @property
    def any_safe(self) -> bool:
        """Whether some check phase is exact-safe (``safe`` unknown: assumed so)."""
        return self.safe is None or any(self.safe)

    def settle(self, model: Any, epochs_done: int) -> None:
        """Check the final model too, and put the best weights seen into ``model``."""
        if not self.checks or self.checks[-1][0] != epochs_done:
            self._note(epochs_done, model)
        if self._best is not None and self.best_epoch != epochs_done:
            model.w_in, model.b_hidden, model.w_out, model.b_out = (a.copy() for a in self._best)

    def summary(self) -> dict[str, Any]:
        """What the checks saw, for the training summary."""
        return {
            "check_runs": self.runs,
            "check_every": self.every,
            "best_check_rate": self.best_rate,
            "best_epoch": self.best_epoch,
            "stopped_early_at": self.stopped_at,
        }


def practise(
    world: Any,
    config: Any,
    starts: list[tuple[Any, str]],
    attempts: int = ATTEMPTS,
    **train_options: Any,
) -> tuple[Any, dict[str, Any]]:
    """Practise one level: an attempt from ``starts[0]``, then restarts while it has not converged.

    Each attempt trains ``config.epochs`` epochs at most with the reverse curriculum and a
    :class:`GreedyWatch` (early stop, best weights). An attempt whose check has not reached every
    safe phase is followed by a restart from the next starting model of ``starts`` (the last
    one repeats) on another random stream of the seed (``stream=(1, attempt)``), up to
    ``attempts`` attempts. The attempt with the best check rate is returned (a tie keeps the
    earlier); ``train_options`` go to :func:`~stealthsim.agent.train.train`. When no check phase
    is exact-safe, there is no convergence to reach: one attempt, stopped at its first check, and
    no restart.

    Returns
    -------
    tuple
        The practised model (its ``history`` is its own attempt's) and ``{"attempt", "attempts":
        [per attempt: start_model, epochs_done, curriculum, check], "safe_check_phases"}`` (how
        many of the :data:`CHECK_RUNS` check phases are exact-safe).
    """
    from stealthsim.agent.train import train
    from stealthsim.planners.search import entry_safety

    safe = tuple(bool(s) for s in entry_safety(world, check_phases(world)))
    best, best_rate, best_attempt = None, -1.0, 0
    tried = []
    for attempt in range(max(1, attempts)):
        start_model, start_name = starts[min(attempt, len(starts) - 1)]
        curriculum = ReverseCurriculum.for_world(world)
        watch = GreedyWatch(world, safe)
        model = train(
            [world],
            config,
            curriculum=curriculum,
            initial=start_model,
            stop=watch,
            stream=() if attempt == 0 else (1, attempt),
            **train_options,
        )
        done = int(model.info.get("epochs_done", config.epochs))
        watch.settle(model, done)
        tried.append(
            {
                "start_model": start_name,
                "epochs_done": done,
                "curriculum": curriculum.summary() if curriculum is not None else None,
                "check": watch.summary(),
            }
        )
        if watch.best_rate > best_rate:
            best, best_rate, best_attempt = model, watch.best_rate, attempt
        if watch.best_rate >= 1.0 or not any(safe):  # converged, or nothing to converge to
            break
    assert best is not None
    return best, {
        "attempt": best_attempt,
        "attempts": tried,
        "safe_check_phases": sum(safe),
        "check_safe": safe,
    }


def restart_starts(start_model: Any, start_name: str | None) -> list[tuple[Any, str]]:
    """The starting models of a seed's attempts: ``start_model``, then what a restart uses.

    From the shipped model (seed 0) a restart starts from the other shipped seed
    (``firsttime-1``); from any other start it starts again from the same model (or fresh
    networks) on another random stream.
    """
    starts = [(start_model, start_name or "scratch")]
    if start_name == "shipped":
        from stealthsim.agent.shipped import shipped_model

        try:
            models = shipped_model()
        except StealthsimError:  # pragma: no cover - the first one loaded a moment ago
            models = []
        if len(models) > 1:
            starts.append((models[1], "shipped-1"))
    return starts


def optimal_path(world: Any, phase: int = 0) -> np.ndarray | None:
    """The exact search's optimal path from the real start, entered at step ``phase``.

    int64 rows ``(t, x, y, heading)`` (:func:`~stealthsim.planners.search.plan_optimal`), row 0
    the real start at world step ``phase``, the goal row left out; None when the search finds no
    path (or the start is the goal).
    """
    from stealthsim.planners.search import plan_optimal

    result = plan_optimal(world) if phase == 0 else plan_optimal(world, phase)
    if not result.solvable or result.states is None or len(result.states) < 2:
        return None
    return np.asarray(result.states, dtype=np.int64)[:-1]  # the last row is the goal


class Demonstration:
    """The exact search's optimal path as a lesson: its transitions replayed like an episode.

    Salimans & Chen (2018) learn from one demonstration by starting episodes on it; this also
    replays it. The path from row ``k`` to the goal is turned into the transitions the agent
    would have made walking it (the kernel's sensors, with a sighting memory that starts empty
    at row ``k``, the kernel's rewards), and :func:`~stealthsim.agent.epoch.replay_lesson`
    replays them backwards, last first, with the current networks, as it does after an episode
    that reached the goal. Lessons are built once per row and cached.

    ``world`` is level ``level`` of ``packed`` (the levels as the kernel reads them): practice
    has one level (0); multi-level training (``TrainConfig.demo_passes``,
    :class:`Demonstrations`) one demonstration per level.
    """

    def __init__(
        self, world: Any, path: np.ndarray, config: Any, packed: Any, level: int = 0
    ) -> None:
        from stealthsim.agent.sensors.encode import level_sensors

        self.world, self.path, self.config, self.packed = world, path, config, packed
        self.level = int(level)
        self.sensors = level_sensors(world, config)
        self._lessons: dict[int, tuple[np.ndarray, ...] | None] = {}

    def lesson(self, row: int) -> tuple[np.ndarray, ...] | None:
        """``(states, counts, actions, rewards, terminal)`` from path row ``row`` to the goal."""
        if row not in self._lessons:
            self._lessons[row] = self._build(row)
        return self._lessons[row]

    def _build(self, row: int) -> tuple[np.ndarray, ...] | None:
        from stealthsim.agent.lockstep import advance
        from stealthsim.agent.sensors.encode import encode_state
        from stealthsim.agent.sensors.spec import new_memory
        from stealthsim.constants import GOAL, OK

        pk, cfg, i = self.packed, self.config, self.level
        rows = self.path[row:]
        n = len(rows)
        n_in = cfg.inputs
        states = np.zeros((n + 1, n_in), np.int32)
        counts = np.zeros(n + 1, np.int64)
        actions = np.zeros(n, np.int64)
        rewards = np.zeros(n, np.float64)
        terminal = np.zeros(n, np.bool_)
        mem = new_memory(self.world.n_enemies)
        t0, x0, y0, h0 = (int(v) for v in rows[0])
        counts[0] = encode_state(self.sensors, t0, x0, y0, h0, mem, states[0])
        for k in range(n):
            t, x, y, h = (int(v) for v in rows[k])
            want = None if k + 1 == n else tuple(int(v) for v in rows[k + 1][1:])
            found = None
            for a in range(4):
                nx, ny, nh, _, outcome, r, _ = advance(
                    pk.walls[i], pk.goal[i], pk.fov[i], pk.horizon[i], pk.period[i],
                    pk.start[i], pk.goal_xy[i], t, x, y, h, 0, a, cfg.max_failures,
                    pk.phi[i], cfg.reward == "shaped", cfg.step_cost, cfg.gamma,
                )  # fmt: skip
                if (want is None and outcome == GOAL) or (
                    want is not None and outcome == OK and (nx, ny, nh) == want
                ):
                    found = (a, r, outcome, nx, ny, nh)
                    break
            if found is None:  # pragma: no cover - the search's moves are the agent's
                return None
            a, r, outcome, nx, ny, nh = found
            actions[k], rewards[k], terminal[k] = a, r, outcome != OK
            if outcome == OK:
                counts[k + 1] = encode_state(self.sensors, t + 1, nx, ny, nh, mem, states[k + 1])
        return states, counts, actions, rewards, terminal

    def replay(self, row: int, weights: tuple[np.ndarray, ...], lr: float, passes: int) -> None:
        """Replay the lesson from ``row`` ``passes`` times into the kernel's ``weights``."""
        from stealthsim.agent.epoch import replay_lesson

        lesson = self.lesson(row)
        if lesson is None or passes <= 0:
            return
        w_in, b_hid, w_out, b_out, mask = weights
        cfg = self.config
        q_lo, q_span = cfg.q_range()
        width = b_hid.shape[0]
        hid4 = np.empty(width, np.float32)
        hid = np.empty(width // 4, np.float32)
        w_out_old = np.empty(width, np.float32)
        states, counts, actions, rewards, terminal = lesson
        for _ in range(passes):
            replay_lesson(
                w_in, b_hid, w_out, b_out, mask, states, counts, actions, rewards, terminal,
                len(actions), hid4, hid, w_out_old, cfg.alpha, cfg.gamma, lr, q_lo, q_span,
                cfg.gap,
            )  # fmt: skip


class Demonstrations:
    """Demonstrations for multi-level training (``TrainConfig.demo_passes``, ``demo_phases``).

    After each epoch :meth:`teach` replays, for every level the epoch played, the exact
    search's optimal path from the level's real start (:func:`optimal_path`) as a lesson,
    ``passes`` times, exactly as practice's :class:`Demonstration` does from its real start.
    The entry phase rotates with the epoch over ``phases`` phases spread over the level's cycle
    (:func:`~stealthsim.agent.replay.entry_phases`; 1: step 0 only). A level with no exact path
    at that phase gets no lesson. Each (level, phase) lesson is built the first time it is
    needed and cached; nothing here is random or carried over from one epoch to the next but
    that cache, which a resumed run rebuilds alike.
    """

    def __init__(self, worlds: Any, config: Any, packed: Any, passes: int, phases: int = 1) -> None:
        self.worlds, self.config, self.packed, self.passes = worlds, config, packed, int(passes)
        self.phases = max(1, int(phases))
        self._demos: dict[tuple[int, int], Demonstration | None] = {}

    def phase(self, level: int, epoch: int) -> int:
        """The entry phase of level ``level``'s lesson after epoch ``epoch`` (0-based)."""
        if self.phases == 1:
            return 0
        period = int(self.worlds[level].period)
        return (epoch % self.phases) * period // self.phases

    def demonstration(self, level: int, phase: int = 0) -> Demonstration | None:
        """Level ``level``'s demonstration entered at ``phase``, or None when it has no path."""
        key = (int(level), int(phase))
        if key not in self._demos:
            path = optimal_path(self.worlds[level], phase)
            self._demos[key] = (
                None
                if path is None
                else Demonstration(self.worlds[level], path, self.config, self.packed, level)
            )
        return self._demos[key]

    def teach(self, levels: Any, weights: tuple[np.ndarray, ...], lr: float, epoch: int = 0) -> int:
        """Replay the lesson of every level in ``levels`` (each once, in ascending order).

        Returns how many levels had a lesson.
        """
        taught = 0
        for level in np.unique(np.asarray(levels, dtype=np.int64)):
            demo = self.demonstration(int(level), self.phase(int(level), epoch))
            if demo is not None and self.passes > 0:
                demo.replay(0, weights, lr, self.passes)
                taught += 1
        return taught


def practice_enabled(worlds: Any, config: Any, resume: Any = None) -> bool:
    """Whether a training run is practice: one level, the player preset, not a resumed run."""
    return len(worlds) == 1 and getattr(config, "preset", None) == "player" and resume is None


def _shipped() -> Any:
    """The shipped first-time model, or None when this installation has none.

    The shipped models are one per training seed; practice starts every seed from the first
    (seed 0), so that two practice seeds differ only by their own training draws.
    """
    from stealthsim.agent.shipped import shipped_model

    try:
        models = shipped_model()
    except StealthsimError:
        return None
    return models[0] if models else None


def starting_model(start: str | None) -> tuple[Any, str]:
    """The model practice starts from and how it is named in the summary.

    ``start`` is ``None`` or ``"auto"`` (the shipped model if available, else fresh networks),
    ``"scratch"``, ``"shipped"`` (an error when there is none), or the path of a ``model.npz`` or
    ``checkpoint.npz``. Returns ``(model or None, name)``.
    """
    from stealthsim.agent.qcon import QconModel

    if start in (None, "auto"):
        model = _shipped()
        return (model, "shipped") if model is not None else (None, "scratch")
    if start == "scratch":
        return None, "scratch"
    if start == "shipped":
        model = _shipped()
        if model is None:
            raise StealthsimError("no shipped first-time model in this installation")
        return model, "shipped"
    path = Path(start)
    if not path.is_file():
        raise StealthsimError(f"{path}: no such model file (--start takes a model.npz)")
    return QconModel.load(path), str(path)


def practice_epochs(worlds: Any, preset: str | None, epochs: int | None, resume: Any) -> int | None:
    """The epochs of a ``train`` command: :data:`PRACTICE_EPOCHS` for practice unless asked."""
    from stealthsim.agent.presets import DEFAULT_PRESET

    if epochs is None and resume is None and len(worlds) == 1:
        if (preset or DEFAULT_PRESET) == "player":
            return PRACTICE_EPOCHS
    return epochs


def practice_config(config: Any, model: Any, practice: bool = True) -> Any:
    """The configuration of a practice run (or of a run from a starting ``model``).

    The starting model's network settings (inputs, hidden units) with the run's own epochs,
    seed and time samples; in practice, lesson replay :data:`PRACTICE_REPLAY` when it is off,
    and from a trained model the first temperature :data:`FINETUNE_TEMP` (at most).
    """
    from stealthsim.agent.config import TrainConfig

    values = asdict(config if model is None else model.config)
    for name in ("epochs", "seed", "time_samples"):
        values[name] = getattr(config, name)
    if practice and values["replay"] == 0:
        values["replay"] = PRACTICE_REPLAY
    if practice and model is not None:
        values["temp_start"] = min(values["temp_start"], FINETUNE_TEMP)
    return TrainConfig(**values)


def converged(
    history: list[dict[str, Any]], greedy_rate: float, window: int = CONVERGE_WINDOW
) -> bool:
    """Whether a seed learned the level(s).

    True when its training episodes from the real start reached the goal in at least half of
    the last ``window`` epochs *and* its greedy replay reaches the goal at some entry phase
    (``greedy_rate > 0``): exploring its way there is not enough.
    """
    rows = [r for r in history if r.get("start", "real") == "real"][-window:]
    if not rows or greedy_rate <= 0:
        return False
    return float(np.mean([float(r["reached"]) for r in rows])) >= 0.5


def check_phases(world: Any, runs: int = CHECK_RUNS) -> np.ndarray:
    """The ``runs`` entry phases practice checks at (sorted), none of them the report's.

    Drawn from the steps of the enemies' cycle that are not among
    :func:`~stealthsim.agent.replay.entry_phases` (the report's :data:`REPORT_RUNS`) by the
    golden-ratio sequence: the k-th is at the fraction ``(0.5 + k * GOLDEN) mod 1`` of them. Not a
    regular grid: a grid of phases meets a camera whose sweep divides the cycle at a few of its
    sweep's steps only (the report's 10 phases of a 720-step cycle meet a 48-step sweep at steps
    0 and 24 of it), while this sequence spreads over every sub-cycle too. They are distinct
    when the cycle has enough such steps (else some repeat); a cycle of at most
    :data:`REPORT_RUNS` steps, which the report's phases cover, gives the steps halfway between
    them.
    """
    from stealthsim.agent.replay import entry_phases

    period = int(world.period)
    others = np.setdiff1d(np.arange(period, dtype=np.int64), entry_phases(world, REPORT_RUNS))
    if len(others) == 0:
        return ((2 * np.arange(runs, dtype=np.int64) + 1) * period) // (2 * runs)
    frac = (0.5 + np.arange(runs) * GOLDEN) % 1.0
    return np.sort(others[(frac * len(others)).astype(np.int64)])


def greedy_successes(
    model: Any,
    world: Any,
    phases: np.ndarray,
    lookahead: int = 0,
    stall: int = 0,
    foresight: bool = False,
) -> list[bool]:
    """Whether the greedy replay of ``model`` from the level's start gets through at each phase.

    ``lookahead``, ``stall`` and ``foresight`` as :func:`~stealthsim.agent.replay.simulate`
    takes them; the defaults (0, 0, off) replay the networks alone.
    """
    from stealthsim.agent.replay import level_state, run_replay
    from stealthsim.agent.sensors import level_sensors
    from stealthsim.constants import GOAL

    sensors = level_sensors(world, model.config)
    state = level_state(
        world,
        sensors,
        model.packed(),
        phases,
        world.horizon_requested,
        lookahead=lookahead,
        stall=stall,
    )
    return [bool(o == GOAL) for o in run_replay(state, world, foresight).outcome]


def first_time_rate(
    model: Any, world: Any, phases: np.ndarray, safe: tuple[bool, ...] | None
) -> float:
    """Success of a model replayed as a first-time answer at ``phases`` (over the ``safe`` ones).

    The replay of :func:`~stealthsim.agent.replay.simulate` on a level the model was not trained
    on: for the player preset, the look-ahead, the stall rule and foresight.
    """
    from stealthsim.agent.replay import replay_foresight, replay_lookahead, replay_stall

    cfg = model.config
    ahead, stall, wary = replay_lookahead(cfg), replay_stall(cfg), replay_foresight(cfg)
    return _rate(greedy_successes(model, world, phases, ahead, stall, wary), safe)


def check_rate(
    model: Any,
    world: Any,
    phases: np.ndarray,
    safe: tuple[bool, ...] | None,
    floor: float = -1.0,
) -> float:
    """How practice judges ``model`` at ``phases``: the worse of two greedy replays' success.

    Success over the ``safe`` phases (all when none is) of the networks alone *and* of the replay
    as the report plays it (with the model's look-ahead and stall rule,
    :func:`~stealthsim.agent.replay.replay_lookahead`; the same replay when it has none), the
    lower of the two. Practice decides everything by it (its early stop, the weights kept, a
    restart, the better of two models, convergence). The networks alone keep "converged" meaning
    that they learnt the level (a look-ahead gets untrained networks through an easy level); the
    replay as reported keeps practice from stopping at weights its report then fails with (a
    practised model that waits on purpose, moved on by the stall rule).

    The second replay is skipped when it cannot matter: when the networks alone get through at
    no phase (the lower of the two is 0 either way), and when they already do worse than
    ``floor`` (the best check so far: the lower of the two is below it either way, so no decision
    made against it changes). On a level practice does not learn this saves most of a check's
    time: the replay as reported, looking ahead at every step, is the dearer one.
    """
    from stealthsim.agent.replay import replay_lookahead, replay_stall

    alone = _rate(greedy_successes(model, world, phases), safe)
    ahead = replay_lookahead(model.config)
    if ahead == 0 or alone == 0.0 or alone < floor:
        return alone
    reported = greedy_successes(model, world, phases, ahead, replay_stall(model.config))
    return min(alone, _rate(reported, safe))


def _rate(outcomes: list[bool], safe: tuple[bool, ...] | None) -> float:
    pick = [o for o, s in zip(outcomes, safe, strict=True) if s] if safe and any(safe) else outcomes
    return sum(pick) / len(pick) if pick else 0.0


def keep_better(
    practised: Any, first_time: Any, world: Any, runs: int, safe: tuple[bool, ...] | None
) -> dict[str, Any]:
    """Keep the better of the practised and the first-time model (in ``practised``, in place).

    Each is judged at the ``runs`` check phases (:func:`check_phases`, not the report's) as it
    would be reported: the practised model by :func:`check_rate`, the first-time model as a
    first-time answer replays it (:func:`first_time_rate`: for the player preset, with the
    first-time player's foresight, :mod:`~stealthsim.agent.foresight`); success is over the
    phases where the exact search gets through (``safe``, at those phases; all phases when none
    is). When the first-time model does strictly better its weights replace the practised ones
    (the configuration and training log stay, so the seeds of one training folder still agree),
    and ``info["kept"]`` says so, so that its replays have foresight again
    (:func:`~stealthsim.agent.replay.foresight_for`). Returns ``kept`` (``"practised"`` or
    ``"first-time"``) and both rates.
    """
    phases = check_phases(world, runs)
    mine = check_rate(practised, world, phases, safe)
    if first_time is None:
        return {"kept": "practised", "practised_rate": mine, "first_time_rate": None}
    theirs = first_time_rate(first_time, world, phases, safe)
    kept = "first-time" if theirs > mine else "practised"
    if kept == "first-time":
        practised.w_in = first_time.w_in.copy()
        practised.b_hidden = first_time.b_hidden.copy()
        practised.w_out = first_time.w_out.copy()
        practised.b_out = first_time.b_out.copy()
    practised.info["kept"] = kept
    return {"kept": kept, "practised_rate": mine, "first_time_rate": theirs}


def seed_lines(summary: dict[str, Any]) -> list[str]:
    """One line per seed of a training summary: converged or not, and which model was kept."""
    seeds = summary.get("per_seed") or [summary]
    lines = []
    for s in seeds:
        if "converged" not in s:
            continue
        p = s.get("practice")
        if s["converged"]:
            verdict = "converged"
        elif s["converged"] is None and p is not None:
            stopped = (p.get("attempts") or [{}])[p.get("attempt", 0)].get("epochs_done")
            verdict = (
                "convergence not applicable (the exact search gets through at none of the "
                f"{CHECK_RUNS} check phases, so there is nothing to converge to; practice "
                + (f"stopped at its first check, epoch {stopped}, " if stopped else "stopped ")
                + "with no restart)"
            )
        elif s["converged"] is None:
            verdict = (
                "convergence not applicable (the exact search gets through at none of the "
                "entry phases of the greedy replays, so there is nothing to converge to)"
            )
        elif p is not None:
            verdict = (
                f"did NOT converge (the kept model gets through less than {CONVERGED_RATE:.0%} "
                "of the exact-safe phases)"
            )
        else:
            verdict = (
                "did NOT converge (never reliably reached the goal "
                f"from the start in its last {CONVERGE_WINDOW} epochs)"
            )
        line = f"seed {s['seed']}: {verdict}"
        if p is not None:
            mine = f"{p['practised_rate']:.0%}"
            if p["first_time_rate"] is None:
                line += f"; practised from scratch: {mine} over exact-safe phases"
            else:
                line += (
                    f"; kept the {p['kept']} model (practised {mine}, first time "
                    f"{p['first_time_rate']:.0%} over exact-safe phases)"
                )
            restarts = p.get("restarts", 0)
            if restarts:
                tried = p["attempts"][p["attempt"]]
                line += (
                    f"; restarted {restarts}x, the practised model is attempt "
                    f"{p['attempt'] + 1} (from {tried['start_model']})"
                )
        lines.append(line)
    return lines
