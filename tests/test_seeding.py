"""A seed becomes a Generator in one place, drawing exactly numpy's numbers for that seed."""

from __future__ import annotations

import numpy as np
import pytest

from stealthsim import seeding


@pytest.mark.parametrize("seed", [0, 1, 7, 2**40])
def test_rng_draws_numpys_numbers_for_the_seed(seed):
    got = seeding.rng(seed).random(5)
    np.testing.assert_array_equal(got, np.random.default_rng(seed).random(5))
    assert not np.array_equal(got, seeding.rng(seed + 1).random(5))


def test_streams_of_one_seed_are_the_seed_sequence_streams():
    want = np.random.default_rng(np.random.SeedSequence([3, 4])).integers(0, 1000, 8)
    np.testing.assert_array_equal(seeding.rng(3, 4).integers(0, 1000, 8), want)
    assert not np.array_equal(seeding.rng(3, 5).integers(0, 1000, 8), want)
    assert not np.array_equal(seeding.rng(3).integers(0, 1000, 8), want)
