"""Where a user's seed becomes randomness: the one place that makes a ``numpy.random.Generator``.

Every random draw in stealthsim comes from a :class:`numpy.random.Generator` passed in as an
argument (no global state); the generator is made here from the seed the user gave (``--seed``,
``TrainConfig.seed``, an RRT run's seed). ``rng(seed)`` is exactly
``numpy.random.default_rng(seed)``, so the numbers drawn for a seed are those of numpy's PCG64 for
that seed; ``rng(seed, *stream)`` gives independent, reproducible streams of one seed (for example
one per generated level: ``rng(seed, index)``), exactly
``numpy.random.default_rng(numpy.random.SeedSequence([seed, *stream]))``.
"""

from __future__ import annotations

import numpy as np


def rng(seed: int, *stream: int) -> np.random.Generator:
    """The random generator of ``seed`` (and of the sub-stream ``stream``, when given).

    Parameters
    ----------
    seed
        The user's seed, an integer >= 0.
    *stream
        Integers naming an independent stream of the same seed (e.g. a level's index).

    Returns
    -------
    numpy.random.Generator
        ``numpy.random.default_rng(seed)``, or with ``stream`` the generator of
        ``numpy.random.SeedSequence([seed, *stream])``.
    """
    if stream:
        return np.random.default_rng(np.random.SeedSequence([int(seed), *map(int, stream)]))
    return np.random.default_rng(seed)
