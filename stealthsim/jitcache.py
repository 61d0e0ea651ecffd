"""numba's cache for this package's kernels, keyed by the whole package's source.

numba keys a cached kernel by the content of the file it is defined in (and its bytecode, the
argument types, the CPU, numba's version). It does not see the other files the compiled code
came from: a kernel inlines the kernels it calls from other modules and freezes the module-level
arrays and numbers it reads (``dynamics._DX`` is ``constants.HEADING_DX``) at compile time. So
after a change to ``qcon.apply_update`` alone, ``epoch``'s training kernel went on loading its
old machine code from the cache: a stale kernel, another model from the same seed, and
benchmarks that measured the old code. A package upgrade that leaves a kernel's own file alone
does the same with the cache beside the installed files.

Importing this module (every module that declares a ``cache=True`` kernel does, before its
first one) puts :class:`PackageLocator` first among numba's cache locators. For a kernel in
this package it finds the cache directory numba would have used, and adds :data:`FINGERPRINT`,
a hash of every Python file of the package, to the file's own stamp: a change anywhere in the
package makes every kernel's cache entry stale, so each kernel is compiled again once and
cached again. Kernels outside the package, and a process where ``NUMBA_CACHE_LOCATOR_CLASSES``
chooses the locators, are left to numba.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any

from numba.core import caching

__all__ = ["FINGERPRINT", "PackageLocator", "fingerprint", "install"]

_PACKAGE = Path(__file__).resolve().parent


def fingerprint(package: Path = _PACKAGE) -> str:
    """SHA-256 of the relative paths and bytes of every ``*.py`` file under ``package``.

    A file that cannot be read counts by its path alone (the kernels' own imports say what is
    wrong with it); a folder named ``*.py`` is no file.
    """
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        try:
            data = path.read_bytes() if path.is_file() else None
        except OSError:
            data = b""
        if data is None:
            continue
        digest.update(os.fsencode(path.relative_to(package).as_posix()))  # any file name
        digest.update(b"\0")
        digest.update(hashlib.sha256(data).digest())
    return digest.hexdigest()


#: The package's source fingerprint, computed once per process (about 5 ms).
FINGERPRINT = fingerprint()


def _inside_package(py_file: str) -> bool:
    try:
        return Path(py_file).resolve().is_relative_to(_PACKAGE)
    except (OSError, ValueError):
        return False


class PackageLocator(caching._CacheLocator):
    """The locator numba would choose for a kernel of this package, stamped with the package."""

    def __init__(self, inner: Any) -> None:
        self._inner = inner

    def __getattr__(self, name: str) -> Any:
        """Anything else numba reads of its locator (``_py_file`` when a kernel is uncachable)."""
        if name == "_inner":  # not set yet (unpickling): no recursion
            raise AttributeError(name)
        return getattr(self._inner, name)

    def ensure_cache_path(self) -> None:
        """Make the inner locator's directory (numba's hook)."""
        self._inner.ensure_cache_path()

    def get_cache_path(self) -> str:
        """The directory numba would have used for this kernel."""
        return self._inner.get_cache_path()

    def get_source_stamp(self) -> Any:
        """The kernel's file's own stamp and the package's :data:`FINGERPRINT`."""
        return (self._inner.get_source_stamp(), FINGERPRINT)

    def get_disambiguator(self) -> str:
        """The inner locator's (the kernel's line number)."""
        return self._inner.get_disambiguator()

    @classmethod
    def from_function(cls, py_func: Any, py_file: str) -> PackageLocator | None:
        """Wrap the first other locator that takes ``py_file``; ``None`` outside the package."""
        if not _inside_package(py_file):
            return None
        for other in caching.CacheImpl._locator_classes:
            if other is cls:
                continue
            inner = other.from_function(py_func, py_file)
            if inner is not None:
                return cls(inner)
        return None


def install() -> None:
    """Put :class:`PackageLocator` first among numba's locators (once; idempotent)."""
    classes = caching.CacheImpl._locator_classes
    if PackageLocator not in classes:
        classes.insert(0, PackageLocator)


install()
