"""The compiled world: geometry, enemy motion, visibility, and the :class:`World` container."""

from __future__ import annotations

from stealthsim.constants import CAMERA, GUARD
from stealthsim.world.compile import check_file, check_source, compile_level, load_world
from stealthsim.world.world import World

__all__ = ["CAMERA", "GUARD", "World", "check_file", "check_source", "compile_level", "load_world"]
