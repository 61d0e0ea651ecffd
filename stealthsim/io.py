"""Atomic file output: every file stealthsim writes goes to a temporary sibling, then is renamed.

A crash or Ctrl-C mid-write therefore leaves either the old file or the new one, never half of one.
A target that is no regular file (a FIFO, ``/dev/null``, ``/dev/stdout``) is written directly:
renaming over it would replace the device or pipe with a file. Names read from input files become
file names only through :func:`safe_stem`, and :func:`refuse_inputs_as_outputs` keeps a command
from writing over the files it reads.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import stat
import tempfile
import zipfile
from collections.abc import Callable, Collection, Iterable, Iterator, Sequence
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
    if is_special_file(target):  # a pipe or a device: write into it, never rename over it
        yield target
        return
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


def is_special_file(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is an existing non-regular file (a FIFO, a device, a socket).

    Such targets are written in place. So is a link under ``/dev`` or ``/proc`` to a regular file
    (``/dev/stdout`` redirected to a file): the link must not be replaced by a file.
    """
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    if stat.S_ISDIR(mode):
        return False
    if not stat.S_ISREG(mode):
        return True
    return os.path.islink(path) and os.path.abspath(path).startswith(("/dev/", "/proc/"))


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


def check_output(path: str | os.PathLike[str], folder: bool = False) -> None:
    """Raise now the one line that writing ``path`` would raise only at the end of the work.

    A long command (a batch, a sweep, a benchmark) checks its outputs before it runs, so a typo
    in ``--out`` or ``-o`` costs nothing: a file in the way of a folder (``notes.txt/out``, or
    ``/dev/null`` as ``--out``), a folder given as a file, or a file given as a folder (with
    ``folder=True``) is a :class:`StealthsimError` naming them. Nothing is created.
    """
    target = Path(path)
    for parent in target.parents:  # the nearest existing folder above must be a folder
        if parent.exists():
            if not parent.is_dir():
                raise StealthsimError(
                    f"cannot create folder {target.parent}: {parent} is a file, not a folder"
                )
            break
    if folder and target.exists() and not target.is_dir():
        raise StealthsimError(f"cannot create folder {target}: {target} is a file, not a folder")
    if not folder and target.is_dir():
        raise StealthsimError(f"cannot write {target}: it is a folder (give a file name)")


_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


def safe_stem(name: str, default: str = "unnamed") -> str:
    """``name`` as a file name that stays in its folder: ``x/../../y`` becomes ``x-..-..-y``.

    Names from input files (a trajectory's method, a level's name) become file names only through
    this: every run of characters other than ASCII letters, digits, ``_``, ``.`` and ``-`` becomes
    one ``-``, and leading dots and dashes go (no hidden file, no ``..``, no option-like name). A
    slug comes back unchanged; a name with nothing left is ``default``.
    """
    stem = _UNSAFE.sub("-", str(name)).lstrip(".-")[:100]
    return stem or default


def unique_stems(names: Iterable[str]) -> dict[str, str]:
    """A distinct :func:`safe_stem` per name: the second ``a/b`` (or ``a-b``) becomes ``a-b-2``."""
    stems: dict[str, str] = {}
    used: set[str] = set()
    for name in names:
        if name not in stems:
            stems[name] = fresh_stem(name, used)
    return stems


def fresh_stem(name: str, used: set[str]) -> str:
    """:func:`safe_stem` of ``name``, made distinct from every stem in ``used``, and added to it.

    For outputs named one by one as they are written: two levels both named ``hall`` become
    ``hall`` and ``hall-2``, never one file written twice. ``used`` holds lower-case stems
    (case-insensitive file systems: ``A`` and ``a`` are one file).
    """
    return distinct(safe_stem(name), used)


def distinct(base: str, used: set[str]) -> str:
    """``base``, or ``base-2``, ``base-3`` ...: the first not in ``used`` (lower-case), added to it.

    Compared without regard to case (``A`` and ``a`` are one file on macOS and Windows); a
    suffixed name never meets a later ``base`` of its own (``a``, ``a``, ``a-2``).
    """
    name, n = base, 1
    while name.lower() in used:
        n += 1
        name = f"{base}-{n}"
    used.add(name.lower())
    return name


def refuse_inputs_as_outputs(
    outputs: Iterable[tuple[str, str | os.PathLike[str] | None]],
    inputs: Iterable[str | os.PathLike[str]],
) -> None:
    """Raise a one-line :class:`StealthsimError` when an output would write over an input.

    Parameters
    ----------
    outputs
        ``(option, path)`` pairs (``("-o", "lv/a.yaml")``); ``None`` paths are skipped.
    inputs
        The files the command reads (level files, models, trajectories).

    The same file reached by another name (``./a.yaml``, a symlink, a hard link) counts too. Two
    outputs onto one file are refused as well: the second would replace the first. A FIFO or a
    device (``/dev/null``, ``/dev/stdout``) is no file to lose, and never refused. An output that
    cannot be written at all (a folder, or a file in its way: :func:`check_output`) is refused
    here too, before the work that would end in writing it.
    """
    seen: list[tuple[str, Path]] = []
    input_paths = [Path(p) for p in inputs]
    for option, path in outputs:
        if path is None:
            continue
        target = Path(path)
        if is_special_file(target):
            continue
        check_output(target)
        for source in input_paths:
            if _same_file(target, source):
                raise StealthsimError(
                    f"{option} {target}: that is an input file ({source}); "
                    "write the output to another file"
                )
        for other, earlier in seen:
            if _same_file(target, earlier):
                raise StealthsimError(f"{option} {target}: {other} writes that file already")
        seen.append((option, target))


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist (yet): compare the names
        return os.path.realpath(a) == os.path.realpath(b)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike[str], write: Callable[[IO[bytes]], Any]) -> Path:
    """Call ``write(fileobj)`` on a temporary file, fsync it and rename it to ``path``."""
    special = is_special_file(path)
    with atomic_path(path) as tmp:
        try:
            with open(tmp, "wb") as fh:
                write(fh)
                fh.flush()
                if not special:  # a pipe or a device cannot be fsynced (EINVAL)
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


#: Largest JSON file :func:`read_json` reads: a runs file of millions of points is a few hundred
#: MB at most; a file without an end (a link to ``/dev/zero``) would otherwise fill the memory.
MAX_JSON_BYTES = 256 << 20


def read_json(path: str | os.PathLike[str]) -> Any:
    """Read a JSON file; a missing, malformed or too large file is a one-line StealthsimError.

    At most :data:`MAX_JSON_BYTES` are read, so a device or a pipe without an end is refused
    rather than read until the memory runs out.
    """
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_JSON_BYTES + 1)
        if len(raw) > MAX_JSON_BYTES:
            raise StealthsimError(
                f"{path}: larger than {MAX_JSON_BYTES >> 20} MB: not a stealthsim JSON file"
            )
        return json.loads(raw.decode("utf-8"))
    except FileNotFoundError as exc:
        raise StealthsimError(f"{path}: no such file") from exc
    except json.JSONDecodeError as exc:
        raise StealthsimError(f"{path}:{exc.lineno}: invalid JSON: {exc.msg}") from exc
    except RecursionError as exc:  # thousands of nested brackets
        raise StealthsimError(f"{path}: invalid JSON: nested too deeply") from exc
    except UnicodeDecodeError as exc:
        raise StealthsimError(f"{path}: not a JSON file (not UTF-8 text)") from exc
    except OSError as exc:
        raise StealthsimError(f"{path}: cannot read: {exc.strerror}") from exc


#: Largest member :func:`read_npz` reads (bytes, as the archive's directory and the array's header
#: say): a world's seen-cell grid is at most 1 GiB (its size limit); more is no stealthsim file.
MAX_NPZ_MEMBER_BYTES = 4 << 30


def read_npz(
    path: str | os.PathLike[str],
    what: str,
    members: Collection[str] | None = None,
    max_bytes: int | None = None,
) -> dict[str, Any]:
    """The arrays of an ``.npz`` archive; ``what`` names the expected file in error messages.

    Parameters
    ----------
    path
        The archive.
    what
        What it should be (``"a stealthsim world file"``), for the messages.
    members
        The arrays to read (default: every one); any other member is never read, however large.
    max_bytes
        Largest array read (default :data:`MAX_NPZ_MEMBER_BYTES`). Its size is taken from the
        zip directory and from the array's header before anything is read.

    A missing file, a folder, a file that is no ``.npz`` (text, a single ``.npy``), a damaged
    archive and a member over ``max_bytes`` each raise a one-line :class:`StealthsimError`
    (``PATH: not WHAT (...)``).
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
    cap = MAX_NPZ_MEMBER_BYTES if max_bytes is None else max_bytes
    try:
        with np.load(path, allow_pickle=False) as data:
            names = set(data.zip.namelist())
            out = {}
            for key in data.files:
                if members is not None and key not in members:
                    continue
                name = f"{key}.npy" if f"{key}.npy" in names else key
                size = max(data.zip.getinfo(name).file_size, _npy_bytes(data.zip, name))
                if size > cap:
                    raise StealthsimError(
                        f"{bad} (member {key!r} holds {size:,} bytes; at most {cap:,} are read)"
                    )
                out[key] = data[key]
            return out
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as exc:
        raise StealthsimError(f"{bad} (damaged: {exc})") from exc


def _npy_bytes(zf: zipfile.ZipFile, name: str) -> int:
    """The bytes the array in member ``name`` says it holds (0 when no header says so)."""
    import numpy as np

    fmt = np.lib.format
    with zf.open(name) as fh:
        if fh.read(6) != b"\x93NUMPY":
            return 0  # numpy reads it as bytes, as large as the directory says
        version = tuple(fh.read(2))
        read_header = {(1, 0): fmt.read_array_header_1_0, (2, 0): fmt.read_array_header_2_0}
        if version not in read_header:
            return 0
        shape, _, dtype = read_header[version](fh)
    return math.prod(shape) * dtype.itemsize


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
