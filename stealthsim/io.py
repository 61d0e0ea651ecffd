"""Atomic file output: every file stealthsim writes goes to a temporary sibling, then is renamed.

A crash or Ctrl-C mid-write therefore leaves either the old file or the new one, never half of one.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
import zipfile
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import IO, Any

from stealthsim.errors import StealthsimError

#: Every temporary file starts with this, then the writer's process id: ``.stealthsim-tmp-PID-``
#: + the target's name + a random part (:func:`remove_stale_temp_files` finds them).
TEMP_PREFIX = ".stealthsim-tmp-"


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str], suffix: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it over ``path``.

    ``suffix`` defaults to the target's own suffix, so writers that choose a format by extension
    (numpy, matplotlib, Pillow) see the right one.
    """
    target = Path(path)
    if target.is_dir():
        raise StealthsimError(f"cannot write {target}: it is a folder (give a file name)")
    make_dirs(target.parent)
    try:
        fd, tmp = tempfile.mkstemp(
            prefix=f"{TEMP_PREFIX}{os.getpid()}-{target.name}.",
            suffix=suffix if suffix is not None else target.suffix,
            dir=target.parent,
        )
    except OSError as exc:
        raise StealthsimError(f"cannot write {target}: {exc.strerror}") from exc
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        # mkstemp makes 0600 files; give the result the mode a plain open() would have
        os.chmod(tmp_path, 0o666 & ~_umask())
        try:
            os.replace(tmp_path, target)
        except OSError as exc:  # e.g. the name became a folder meanwhile
            raise StealthsimError(f"cannot write {target}: {exc.strerror}") from exc
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()


def make_dirs(folder: str | os.PathLike[str]) -> Path:
    """Create ``folder`` and its parents; a file in the way is a one-line StealthsimError."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError) as exc:
        blocker = next((p for p in (folder, *folder.parents) if p.is_file()), folder)
        raise StealthsimError(
            f"cannot create folder {folder}: {blocker} is a file, not a folder"
        ) from exc
    except OSError as exc:
        raise StealthsimError(f"cannot create folder {folder}: {exc.strerror}") from exc
    return folder


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike[str], write: Callable[[IO[bytes]], Any]) -> Path:
    """Call ``write(fileobj)`` on a temporary file, fsync it and rename it to ``path``."""
    with atomic_path(path) as tmp:
        try:
            with open(tmp, "wb") as fh:
                write(fh)
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:  # a full disk, a quota: the old file stays as it was
            raise StealthsimError(f"cannot write {path}: {exc.strerror or exc}") from exc
    return Path(path)


def write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically."""
    return write_atomic(path, lambda fh: fh.write(data))


def write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return write_bytes(path, text.encode("utf-8"))


def write_json(path: str | os.PathLike[str], obj: Any, indent: int | None = 2) -> Path:
    """Write ``obj`` as JSON to ``path`` atomically (keys in insertion order, trailing newline)."""
    return write_text(path, json.dumps(obj, indent=indent, allow_nan=False) + "\n")


def read_json(path: str | os.PathLike[str]) -> Any:
    """Read a JSON file; a missing or malformed file is a one-line :class:`StealthsimError`."""
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except FileNotFoundError as exc:
        raise StealthsimError(f"{path}: no such file") from exc
    except json.JSONDecodeError as exc:
        raise StealthsimError(f"{path}:{exc.lineno}: invalid JSON: {exc.msg}") from exc
    except UnicodeDecodeError as exc:
        raise StealthsimError(f"{path}: not a JSON file (not UTF-8 text)") from exc
    except OSError as exc:
        raise StealthsimError(f"{path}: cannot read: {exc.strerror}") from exc


def read_npz(path: str | os.PathLike[str], what: str) -> dict[str, Any]:
    """Every array of an ``.npz`` archive; ``what`` names the expected file in error messages.

    A missing file, a folder, a file that is no ``.npz`` (text, a single ``.npy``) and a damaged
    archive each raise a one-line :class:`StealthsimError` (``PATH: not WHAT (...)``).
    """
    import zlib

    import numpy as np

    bad = f"{path}: not {what}"
    try:
        with open(path, "rb") as fh:
            head = fh.read(4)
    except FileNotFoundError as exc:
        raise StealthsimError(f"{path}: no such file") from exc
    except IsADirectoryError as exc:
        raise StealthsimError(f"{path}: is a folder, not {what}") from exc
    except OSError as exc:
        raise StealthsimError(f"{path}: cannot read: {exc.strerror}") from exc
    if head == b"\x93NUM":
        raise StealthsimError(f"{bad} (a single array, not an .npz archive)")
    if head != b"PK\x03\x04":  # numpy would try to unpickle it, and say so
        raise StealthsimError(f"{bad} (not an .npz archive)")
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as exc:
        raise StealthsimError(f"{bad} (damaged: {exc})") from exc


def pack_polylines(lines: Sequence[Any]) -> tuple[Any, Any]:
    """Ragged polylines as two arrays an ``.npz`` can hold (it holds no ragged arrays).

    Parameters
    ----------
    lines
        Polylines, each a float ``[k, 2]`` array of points (``k`` may be 0).

    Returns
    -------
    xy : float64 ndarray [N, 2]
        Every point, the polylines one after the other.
    lengths : int64 ndarray [len(lines)]
        Points per polyline.
    """
    import numpy as np

    parts = [np.asarray(line, dtype=np.float64).reshape(-1, 2) for line in lines]
    lengths = np.array([len(p) for p in parts], dtype=np.int64)
    xy = np.concatenate(parts) if parts else np.zeros((0, 2), dtype=np.float64)
    return xy, lengths


def unpack_polylines(xy: Any, lengths: Any, bad: str) -> tuple[Any, ...]:
    """The polylines :func:`pack_polylines` packed; inconsistent arrays are a StealthsimError.

    ``bad`` starts the error message (``PATH: not a ... file``).
    """
    import numpy as np

    xy, lengths = np.asarray(xy), np.asarray(lengths)
    if xy.ndim != 2 or xy.shape[1] != 2 or lengths.ndim != 1:
        raise StealthsimError(f"{bad} (polylines of shape {xy.shape} / {lengths.shape})")
    if not np.issubdtype(lengths.dtype, np.integer) or (lengths < 0).any():
        raise StealthsimError(f"{bad} (polyline lengths are not counts)")
    if int(lengths.sum()) != len(xy):
        raise StealthsimError(f"{bad} ({len(xy)} polyline points, {int(lengths.sum())} counted)")
    ends = np.cumsum(lengths)
    return tuple(xy[e - n : e].astype(np.float64) for n, e in zip(lengths, ends, strict=True))


def remove_stale_temp_files(folder: str | os.PathLike[str]) -> list[Path]:
    """Remove the temporary files in ``folder`` whose writer is gone (killed mid-write).

    Files of a process still running on this machine are kept (it may be writing them);
    ``.NAME.XXXXXXXX.SUFFIX`` files of older versions are removed too. Returns the removed files.
    """
    import re

    legacy = re.compile(r"^\.(.+)(\.[^.]+)\.[a-z0-9_]{8}\2$")
    removed = []
    root = Path(folder)
    if not root.is_dir():
        return removed
    for path in root.iterdir():
        name = path.name
        if name.startswith(TEMP_PREFIX):
            pid = name[len(TEMP_PREFIX) :].split("-", 1)[0]
            if pid.isdigit() and _running(int(pid)):
                continue
        elif not legacy.match(name):
            continue
        with contextlib.suppress(OSError):
            path.unlink()
            removed.append(path)
    return removed


def _running(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # it exists, under another user
    return True
