"""The batch result cache: one JSON file per job, keyed by what the job's result depends on.

A job's key (:attr:`~stealthsim.batch.Job.key`) hashes the level's canonical data (without
``expect``, so editing a difficulty band re-checks without re-running), the method, its options,
the seed, the stealthsim version and :func:`code_fingerprint`, so re-running a batch after editing
one level runs only that level's jobs and results of other code are never reused.
"""

from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path
from typing import Any

import stealthsim
from stealthsim.errors import StealthsimError
from stealthsim.io import read_json, write_json

__all__ = ["DEFAULT_CACHE_DIR", "ResultCache", "code_fingerprint"]

#: Default cache folder (relative to the current directory).
DEFAULT_CACHE_DIR = ".stealthsim-cache"


@functools.cache
def code_fingerprint() -> str:
    """SHA-256 over stealthsim's own source files (the command-line layer excepted).

    Part of every cache key, so results computed by other code are never reused, even between
    development builds that share a version number. Workers report theirs with each result; a
    result computed by other code than the batch was planned with is used but not cached, and
    counted (:attr:`JobStats.foreign`) so the command line can say so.
    """
    root = Path(stealthsim.__file__).parent
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(root).as_posix()
        if rel.startswith("cli/"):
            continue
        digest.update(rel.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


class ResultCache:
    """Job results on disk, one JSON file per cache key (written atomically).

    A missing, unreadable or mismatched entry is a miss, never an error: the job just runs again.
    """

    def __init__(self, root: str | os.PathLike[str] = DEFAULT_CACHE_DIR) -> None:
        self.root = Path(root)

    def path(self, key: str) -> Path:
        """The file of ``key``'s entry."""
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        """The stored result of ``key``, or ``None`` (missing, damaged or another key's)."""
        path = self.path(key)
        if not path.is_file():
            return None
        try:
            entry = read_json(path)
        except StealthsimError:
            return None
        if not isinstance(entry, dict) or entry.get("key") != key:
            return None
        result = entry.get("result")
        return result if isinstance(result, dict) else None

    def put(self, key: str, result: dict[str, Any]) -> None:
        """Store ``result`` under ``key`` (atomically)."""
        write_json(self.path(key), {"key": key, "result": result}, indent=None)
