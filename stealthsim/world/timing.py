"""The one time rule: which compiled frame shows world step ``t``, as a numba function.

A :class:`~stealthsim.world.world.World` holds ``T`` compiled frames (``fov[t]``,
``enemies[t]``); world time goes on beyond them. Step ``t < T`` is its own frame; step ``t >= T``
is frame ``T - P + (t - T) mod P``, with ``P`` the cycle :attr:`World.period
<stealthsim.world.world.World.period>`, which is exact because the enemies repeat with period
``P`` (and an approximation, the whole horizon taken as the cycle, when they do not). The formula
is written here once: :func:`frame_index` is called by the numba kernels of the agent and by
:meth:`World.time_index <stealthsim.world.world.World.time_index>`, which everything else calls.

This module imports numba, so :mod:`stealthsim.world.world` imports it only when a frame is first
asked for (checking and compiling levels never load numba).
"""

from __future__ import annotations

import numba as nb
import numpy as np

import stealthsim.jitcache  # noqa: F401  (the package-wide cache key, before any kernel here)


@nb.njit(cache=True)
def frame_index(t, horizon, period):
    """Frame of world step ``t >= 0`` among ``horizon`` compiled frames with cycle ``period``.

    Parameters
    ----------
    t : int
        World step.
    horizon : int
        Number of compiled frames ``T``.
    period : int
        The cycle ``P`` repeated beyond the horizon, ``1 <= P <= T``.

    Returns
    -------
    int
        ``t`` when ``t < T``, else ``T - P + (t - T) mod P``.
    """
    if t < horizon:
        return t
    return horizon - period + (t - horizon) % period


def frame_indices(t: np.ndarray, horizon: int, period: int) -> np.ndarray:
    """:func:`frame_index` of every step of the int64 array ``t`` (1-D), as an int64 array."""
    out = np.empty(t.shape[0], np.int64)  # allocated here: the kernel compiles no np.empty
    _frame_indices(t, horizon, period, out)
    return out


@nb.njit(cache=True)
def _frame_indices(t, horizon, period, out):
    for i in range(t.shape[0]):
        out[i] = frame_index(t[i], horizon, period)
