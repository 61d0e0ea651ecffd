"""The shipped first-time QCON model: the default player of compare, batch, report, simulate.

A designer's first question, "would players get through this level?", should not wait for a
training. The package carries one ``player``-preset model per training seed
(``stealthsim/models/firsttime-<seed>.npz``), trained once on a broad generated distribution by
``scripts/train_shipped.py`` (docs/reproduction.md, "The shipped first-time model"). Every
command that replays QCON without ``--model`` or ``--train`` replays these.

Each file's sha256 is pinned here (:data:`SHIPPED`): a damaged, truncated, missing or replaced
file, or one of another preset or model version, is a one-line :class:`StealthsimError`, never
a traceback and never a silently different answer.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path
from typing import Any

from stealthsim.errors import StealthsimError

#: Where the shipped models live (package data).
SHIPPED_DIR = Path(__file__).resolve().parent.parent / "models"
#: The shipped files, in seed order, with the sha256 of their bytes.
SHIPPED: dict[str, str] = {
    "firsttime-0.npz": "cd5f3901cafbed5e1a3d213cc826fe27a0e2eed19e0d2e5eb2f04c57154a04b1",
    "firsttime-1.npz": "dfe828e68c0c03d757312b2aa625fae86e0ad7cfd679a44064185026fb22410f",
}
#: The preset the shipped models were trained with.
SHIPPED_PRESET = "player"


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def shipped_files(folder: str | Path | None = None) -> list[Path]:
    """The shipped model files in seed order, each checked against its pinned sha256.

    Parameters
    ----------
    folder
        Where to look (default :data:`SHIPPED_DIR`); tests point it at a damaged copy.

    Raises
    ------
    StealthsimError
        When a file is missing, unreadable or not the file this version shipped.
    """
    root = Path(folder) if folder is not None else SHIPPED_DIR
    files = []
    for name, digest in SHIPPED.items():
        path = root / name
        try:
            data = path.read_bytes()
        except OSError as exc:
            why = "missing" if not path.exists() else (exc.strerror or "unreadable")
            raise StealthsimError(
                f"the shipped first-time model {path} is {why.lower()}: reinstall stealthsim, "
                "or give --model / --train"
            ) from None
        if _sha256(data) != digest:
            raise StealthsimError(
                f"the shipped first-time model {path} is damaged (its sha256 is not the one "
                "this version shipped): reinstall stealthsim, or give --model / --train"
            )
        files.append(path)
    return files


def shipped_blobs(folder: str | Path | None = None) -> list[bytes]:
    """The bytes of each shipped model (what ``batch`` hashes and sends to its jobs)."""
    return [p.read_bytes() for p in shipped_files(folder)]


def shipped_model(folder: str | Path | None = None) -> list[Any]:
    """The shipped first-time models: one :class:`~stealthsim.agent.QconModel` per seed.

    Always a list (in seed order), like :func:`~stealthsim.agent.seeds.load_models` without
    the paths; results over them are results over seeds.

    Raises
    ------
    StealthsimError
        When a file is missing or damaged (:func:`shipped_files`), unreadable as a model, or
        of another preset than :data:`SHIPPED_PRESET`.
    """
    from stealthsim.agent.seeds import load_models

    models = []
    for path in shipped_files(folder):
        ((_, model),) = load_models(path)
        if model.config.preset != SHIPPED_PRESET:
            raise StealthsimError(
                f"the shipped first-time model {path} is of the {model.config.preset!r} "
                f"preset, not {SHIPPED_PRESET!r}: reinstall stealthsim"
            )
        models.append(model)
    seeds = [m.config.seed for m in models]
    if len(set(seeds)) != len(seeds):
        raise StealthsimError(f"the shipped first-time models share a seed {seeds}")
    return models


@functools.cache
def _shipped_arrays() -> tuple[dict[str, Any], ...]:
    try:
        return tuple(m.arrays() for m in shipped_model())
    except StealthsimError:  # no (valid) shipped model here: no model is it
        return ()


def is_shipped(model: Any) -> bool:
    """Whether ``model`` is one of the shipped first-time models (by its weights and meta).

    Content, not file names: a model that travelled as bytes (a batch job) or was loaded from
    a copy of a shipped file is still the shipped model.
    """
    import numpy as np

    arrays = model.arrays()
    for shipped in _shipped_arrays():
        if shipped.keys() == arrays.keys() and all(
            np.array_equal(shipped[k], arrays[k]) for k in arrays
        ):
            return True
    return False


def shipped_source() -> dict[str, Any]:
    """What a result replayed with the shipped models records as its source."""
    return {"model": "shipped", "shipped": [str(p.name) for p in shipped_files()]}


def models_or_shipped(path: str | Path | None) -> list[tuple[Path, Any]]:
    """``(file, QconModel)`` of every model at ``path``, or the shipped ones when it is None.

    The one place a command's "no ``--model``" becomes the shipped first-time model: compare,
    batch, simulate and watch call it.
    """
    if path is not None:
        from stealthsim.agent.seeds import load_models

        return load_models(path)
    return list(zip(shipped_files(), shipped_model(), strict=True))


def model_blobs_or_shipped(path: str | Path | None) -> list[bytes]:
    """The bytes of each model :func:`models_or_shipped` gives (what ``batch`` sends its jobs)."""
    return [f.read_bytes() for f, _ in models_or_shipped(path)]
