"""The interval arithmetic behind every reported agent success rate."""

from __future__ import annotations

import pytest

from stealthsim.intervals import (
    BOOTSTRAP,
    WILSON,
    format_success,
    seed_bootstrap_interval,
    success_summary,
    wilson_interval,
)


def test_wilson_by_hand():
    # z^2 / n = 3.8416 / 10 = 0.38416; the denominator 1 + z^2 / n = 1.38416
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and hi == pytest.approx(0.38416 / 1.38416, abs=1e-9)  # 0.277540
    lo, hi = wilson_interval(10, 10)
    assert lo == pytest.approx(1 / 1.38416, abs=1e-9) and hi == 1.0  # 0.722460
    # 5/10: centre 0.5, half-width 1.96 * sqrt(0.025 + 0.009604) / 1.38416 = 0.263410
    lo, hi = wilson_interval(5, 10)
    assert lo == pytest.approx(0.236590, abs=1e-6) and hi == pytest.approx(0.763410, abs=1e-6)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    with pytest.raises(ValueError):
        wilson_interval(11, 10)


def test_bootstrap_is_deterministic_and_within_the_seed_rates():
    wins, runs = [3, 7, 9, 5], [10, 10, 10, 10]
    a = seed_bootstrap_interval(wins, runs)
    assert a == seed_bootstrap_interval(wins, runs)  # fixed internal rng
    lo, hi = a
    assert 0.3 <= lo < 0.6 < hi <= 0.9  # inside [min, max] of the seed rates, around the mean
    # every seed equal: zero width
    assert seed_bootstrap_interval([4, 4, 4], [10, 10, 10]) == (0.4, 0.4)
    # two seeds: the resampled means are 0.2, 0.5 or 0.8; the interval stays within [0.2, 0.8]
    lo, hi = seed_bootstrap_interval([2, 8], [10, 10])
    assert 0.2 <= lo <= hi <= 0.8
    with pytest.raises(ValueError):
        seed_bootstrap_interval([1], [0])


def test_success_summary_over_seeds_and_safe_phases():
    outcomes = [
        [True, True, False, False],
        [True, False, False, True],
        [True, True, True, False],
    ]
    safe = [True, True, False, True]
    s = success_summary(outcomes, safe)
    assert s["success_rate"] == pytest.approx(7 / 12)
    assert s["seeds"] == 3 and s["runs_per_seed"] == 4 and not s["single_seed"]
    assert s["per_seed"] == [0.5, 0.5, 0.75]
    assert s["interval_method"] == BOOTSTRAP
    assert 0.5 <= s["interval"][0] <= s["success_rate"] <= s["interval"][1] <= 0.75
    assert s["interval"] == list(seed_bootstrap_interval([2, 2, 3], [4, 4, 4]))
    # phases 0, 1, 3 are safe: 2/3, 2/3 and 2/3 of them reached
    assert (s["safe_phases"], s["safe_phase_share"]) == (3, 0.75)
    assert s["safe_success_rate"] == pytest.approx(2 / 3)
    assert s["safe_per_seed"] == [pytest.approx(2 / 3)] * 3
    assert s["safe_interval"] == [pytest.approx(2 / 3)] * 2  # all seeds equal: zero width
    text = format_success(s)
    assert text == "success 58% [50–75%] over 3 seeds x 4 phases; 67% of safe phases (3/4 safe)"


def test_single_seed_uses_wilson_and_says_so():
    s = success_summary([[True] * 5 + [False] * 5])
    assert s["single_seed"] and s["interval_method"] == WILSON and s["seeds"] == 1
    assert s["interval"] == [pytest.approx(0.236590, abs=1e-6), pytest.approx(0.763410, abs=1e-6)]
    assert s["safe_phases"] is None and s["safe_success_rate"] is None
    assert format_success(s) == "success 50% [24–76%] over 10 phases (single seed)"
    none_safe = success_summary([[False, True]], [False, False])
    assert none_safe["safe_phases"] == 0 and none_safe["safe_success_rate"] is None
    assert format_success(none_safe).endswith("; no safe phase (0/2 safe)")


def test_success_summary_rejects_ragged_or_mismatched_input():
    with pytest.raises(ValueError):
        success_summary([])
    with pytest.raises(ValueError):
        success_summary([[True, False]], safe=[True])
