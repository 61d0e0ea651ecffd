"""The verdict on an agent's number: every kind, its counts and its sentence."""

from __future__ import annotations

import pytest

from stealthsim.metrics.verdict import (
    KINDS,
    NOT_HERE,
    NOT_TRAINED_HERE,
    PRACTICE_HARD,
    PRACTISED,
    TRAINED_ELSEWHERE,
    agent_verdict,
)

ALL = [True] * 10
NONE = [False] * 10


def _first(k: int) -> list[bool]:
    return [i < k for i in range(10)]


def test_impossible_when_the_exact_search_never_gets_through():
    v = agent_verdict(NONE, NONE, [NONE, NONE], [False, False])
    assert v.kind == "impossible"
    assert (v.phases, v.exact, v.fair, v.agent, v.seeds) == (10, 0, 0, 0, 2)
    assert v.sentence.startswith("impossible: the exact search gets through at 0/10 phases")
    assert "seeds 0 and 1 did not converge" in v.sentence


def test_unfair_when_only_foreknowledge_gets_through():
    v = agent_verdict(ALL, NONE, [_first(3)], [True], unfair_moments=2)
    assert v.kind == "unfair"
    assert "a careful first-time player at 0/10" in v.sentence
    assert "the agent at 3/10" in v.sentence
    assert "foreknowledge" in v.sentence
    assert v.agent_fair_share is None


def test_no_unfair_capture_is_not_unfair_but_hard_for_players():
    # the first-time player gets through at no phase, yet every capture of it was fair
    v = agent_verdict(ALL, NONE, [NONE, NONE], [True, True], unfair_moments=0)
    assert v.kind == "hard-for-players"
    assert v.sentence.startswith(
        "hard for players too: the exact search gets through at 10/10 phases, a careful "
        "first-time player at 0/10, the agent at 0/10 and 0/10 (seeds 0 and 1): none of the "
        "first-time player's captures was unfair"
    )
    assert "foreknowledge" not in v.sentence
    # an unknown count claims no unfairness either
    unknown = agent_verdict(ALL, NONE, [NONE])
    assert unknown.kind == "hard-for-players"
    assert "captures" not in unknown.sentence


def test_agent_limited_when_the_agent_fails_where_a_first_time_player_gets_through():
    v = agent_verdict(ALL, _first(8), [_first(4)], [True], seeds=[3])
    assert v.kind == "agent-limited"
    assert v.sentence == (
        "agent-limited: the exact search gets through at 10/10 phases, a careful first-time "
        "player at 8/10, the agent at 4/10 (4/8 of the first-time player's phases), so the "
        "agent, not the level, fails here"
    )
    assert (v.agent, v.agent_fair) == (4, 4)
    assert v.per_seed[0].seed == 3


def test_agent_limited_counts_the_agent_at_the_players_own_phases():
    # fewer successes than the player, and at other phases: it misses the fair ones
    players = _first(4)
    agent = [i >= 4 and i < 6 for i in range(10)]
    v = agent_verdict(ALL, players, [agent, _first(3)])
    assert v.kind == "agent-limited"  # 0 + 3 of the 8 fair runs; 2.5 phases against 4
    assert "the agent at 2/10 and 3/10 (seeds 0 and 1; 0/4 and 3/4 of the first-time " in (
        v.sentence
    )
    assert [s.fair_successes for s in v.per_seed] == [0, 3]


def test_an_agent_through_at_more_phases_than_the_player_is_not_agent_limited():
    # exact 10/10, the first-time player 1/10, the agent 9/10 per seed missing the player's one
    players = _first(1)
    agent = [i >= 1 for i in range(10)]
    v = agent_verdict(ALL, players, [agent, agent], [True, True])
    assert v.kind == "hard-for-players"
    assert "so the agent, not the level, fails here" not in v.sentence
    assert "the agent at 9/10 and 9/10" in v.sentence
    assert "as many phases as a first-time player or more" in v.sentence
    # the same counts at the player's phases, but fewer phases in all: agent-limited
    assert agent_verdict(ALL, _first(3), [_first(2)]).kind == "agent-limited"


def test_a_seed_that_did_not_converge_is_named():
    v = agent_verdict(ALL, ALL, [ALL, NONE], [True, False], seeds=[0, 1])
    assert v.kind == "agent-limited"  # 10 of 20 fair runs: below 80 %
    assert "the agent at 10/10 and 0/10 (seeds 0 and 1)" in v.sentence
    assert v.sentence.endswith("(seed 1 did not converge)")
    assert [s.converged for s in v.per_seed] == [True, False]


def test_hard_for_players_when_the_first_time_player_and_the_agent_both_struggle():
    v = agent_verdict(ALL, _first(5), [_first(5)], [True])
    assert v.kind == "hard-for-players"
    assert v.sentence.startswith("hard for players too: the exact search gets through at 10/10")
    assert "a careful first-time player at 5/10, the agent at 5/10" in v.sentence
    assert v.agent_fair_share == 1.0


def test_a_model_trained_here_through_where_the_first_time_player_is_not_says_practice():
    # practice (or training on this level) gets through; a first-time player would not
    v = agent_verdict(ALL, NONE, [ALL], [True], trained_here=[True], unfair_moments=0)
    assert v.kind == "hard-for-players"  # still hard for a first-time player
    assert v.sentence == (
        "hard for players: the exact search gets through at 10/10 phases, a careful first-time "
        "player at 0/10, the agent at 10/10: none of the first-time player's captures was "
        f"unfair; {PRACTISED}, so {PRACTICE_HARD}"
    )
    assert "the level, not the agent, is hard" not in v.sentence
    # the first-time player through at some phases, the trained agent at more of them
    more = agent_verdict(ALL, _first(3), [ALL, ALL], [True, False], trained_here=[True, True])
    assert more.kind == "hard-for-players"
    assert more.sentence.startswith("hard for players: ")
    assert f"the agent at 10/10 and 10/10 (seeds 0 and 1): {PRACTISED}, so " in more.sentence
    assert more.sentence.endswith(f"{PRACTICE_HARD} (seed 1 did not converge)")
    # ... and missing some of the player's phases: it says that too
    other = [i >= 2 for i in range(10)]
    missed = agent_verdict(ALL, _first(3), [other], trained_here=[True])
    assert missed.kind == "hard-for-players"
    assert f"{PRACTISED}, though not at every phase the first-time player gets through" in (
        missed.sentence
    )


def test_the_practice_wording_is_only_for_a_model_trained_here_that_beats_the_player():
    shipped = agent_verdict(
        ALL, NONE, [ALL, ALL], trained_here=[False, False], unfair_moments=0, shipped=[1, 1]
    )
    assert shipped.kind == "hard-for-players"
    assert shipped.sentence.startswith("hard for players too: ")
    assert "so the level, not the agent, is hard" in shipped.sentence
    assert PRACTISED not in shipped.sentence
    assert shipped.sentence.endswith(f"({NOT_TRAINED_HERE})")
    # unknown or elsewhere: no claim of practice on this level
    for here in ([None], [False]):
        v = agent_verdict(ALL, _first(3), [ALL], trained_here=here)
        assert v.kind == "hard-for-players" and PRACTISED not in v.sentence
    # trained here but through only where the player is too: as before
    same = agent_verdict(ALL, _first(5), [_first(5)], [True], trained_here=[True])
    assert same.sentence.startswith("hard for players too: ") and PRACTISED not in same.sentence
    assert "the agent gets through where a first-time player does" in same.sentence


def test_agrees_when_agent_player_and_exact_search_agree():
    v = agent_verdict(_first(9), _first(9), [_first(9), _first(8)], [True, True])
    assert v.kind == "agrees"
    assert v.sentence.endswith("the number measures the level")  # nothing to say of training
    assert (v.agent, v.agent_fair) == (17, 17)


def test_the_boundaries_are_the_documented_shares():
    # 8 of 10 fair phases is 80 %: not below, so not agent-limited
    assert agent_verdict(ALL, ALL, [_first(8)]).kind == "agrees"
    assert agent_verdict(ALL, ALL, [_first(7)]).kind == "agent-limited"
    # the first-time player at 8 of 10 exact phases is not "well below" the exact search
    assert agent_verdict(ALL, _first(8), [_first(8)]).kind == "agrees"
    assert agent_verdict(ALL, _first(7), [_first(7)]).kind == "hard-for-players"


def test_a_model_not_trained_on_the_level_says_so_rather_than_a_convergence():
    v = agent_verdict(ALL, ALL, [NONE, NONE], trained_here=[False, False], shipped=[1, 1])
    assert v.sentence.endswith(f"({NOT_TRAINED_HERE})")
    assert [s.converged for s in v.per_seed] == [None, None]
    trained_elsewhere = agent_verdict(
        ALL, ALL, [ALL, ALL], [True, False], trained_here=[0, 0], shipped=[0, 0]
    )
    assert trained_elsewhere.sentence.endswith(
        f"({TRAINED_ELSEWHERE}; seed 1 did not converge on its training levels)"
    )
    assert not_shipped_text_is_not_first_time(trained_elsewhere.sentence)
    unknown_whose = agent_verdict(ALL, ALL, [ALL], trained_here=[False])
    assert unknown_whose.sentence.endswith(f"({NOT_HERE})")
    unknown = agent_verdict(ALL, ALL, [ALL])
    assert unknown.sentence.endswith("(convergence unknown)")


def not_shipped_text_is_not_first_time(sentence: str) -> bool:
    return "first-time model" not in sentence and "model trained on other levels" in sentence


def test_only_the_shipped_model_is_called_the_first_time_model():
    # a model practised on another level is not a first-time model
    v = agent_verdict(ALL, ALL, [ALL], [True], trained_here=[False], shipped=[False])
    assert v.sentence.endswith("(model trained on other levels, not on this level)")
    assert v.per_seed[0].to_dict()["shipped"] is False


def test_to_dict_has_the_counts_and_every_seed():
    d = agent_verdict(ALL, _first(8), [_first(4), _first(6)], [True, None]).to_dict()
    assert d["kind"] in KINDS
    assert {k: d[k] for k in ("phases", "exact", "fair", "seeds", "agent", "agent_runs")} == {
        "phases": 10, "exact": 10, "fair": 8, "seeds": 2, "agent": 10, "agent_runs": 20
    }  # fmt: skip
    assert (d["agent_fair"], d["agent_fair_runs"]) == (10, 16)
    assert [s["successes"] for s in d["per_seed"]] == [4, 6]
    assert [s["converged"] for s in d["per_seed"]] == [True, None]


def test_mismatched_facts_are_refused():
    with pytest.raises(ValueError, match="one value per phase"):
        agent_verdict(ALL, ALL[:9], [ALL])
    with pytest.raises(ValueError, match="at least one"):
        agent_verdict([], [], [[]])


def test_convergence_is_not_applicable_where_the_exact_search_gets_through_nowhere():
    """No exact-safe phase: practice says "convergence not applicable"; so does the verdict."""
    impossible = agent_verdict(NONE, NONE, [NONE])
    assert impossible.kind == "impossible"
    assert impossible.sentence.endswith("(convergence not applicable)")
    stalled = agent_verdict(NONE, NONE, [NONE, NONE], [False, None])
    assert stalled.sentence.endswith(
        "(seed 0 did not converge; convergence of seed 1 not applicable)"
    )
