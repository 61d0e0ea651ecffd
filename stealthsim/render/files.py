"""Pictures as files and bytes: formats, reproducible ``savefig``, atomic writing."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from stealthsim.errors import StealthsimError
from stealthsim.interrupts import share_work
from stealthsim.io import atomic_path
from stealthsim.render.layout import lay_out, printable

#: Still-picture file formats.
FORMATS: tuple[str, ...] = ("png", "svg", "pdf")
#: Animation file formats (MP4 needs ffmpeg).
ANIMATION_FORMATS: tuple[str, ...] = ("gif", "mp4")


_PAD_INCHES = 0.08


@contextmanager
def _no_layout_engine(fig: Figure) -> Iterator[None]:
    """The figure without its layout engine (the layout stays as it was last run), then with it."""
    engine = fig.get_layout_engine()
    no_default = {"figure.autolayout": False, "figure.constrained_layout.use": False}
    with matplotlib.rc_context(no_default):  # so that None is no engine, not the rc's default
        fig.set_layout_engine(None)
    try:
        yield
    finally:
        fig.set_layout_engine(engine)


def _write(fig: Figure, target: Any, fmt: str, dpi: float | None) -> None:
    """``savefig`` without dates, versions or random ids: the same picture gives the same bytes.

    "Tight": the saved canvas grows to hold every artist, so a long title or the legend beside
    a tall, narrow map is never cut off at the figure's edge. ``bbox_inches="tight"`` makes
    savefig draw twice: once with drawing switched off, for the layout and the tight box, then
    the picture. A PNG at the figure's own dpi is laid out by the canvas's Agg renderer, so
    here it is laid out without going through the artists at all
    (:func:`~stealthsim.render.layout.lay_out`) and savefig, given that tight box and no
    layout engine (it turns the engine off to draw the picture anyway), draws once: the same
    bytes, a layout pass's drawing less.
    """
    metadata = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
    printable(fig)
    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    bbox: Any = "tight"
    laid_out = nullcontext()
    if (
        fmt == "png"
        and type(fig.canvas) is FigureCanvasAgg  # not a screen's canvas, whose dpi may differ
        and fig.get_layout_engine() is not None
        and (dpi is None or dpi == fig.dpi)
    ):
        bbox = fig.get_tightbbox(lay_out(fig)).padded(_PAD_INCHES)
        laid_out = _no_layout_engine(fig)
    with matplotlib.rc_context({"svg.hashsalt": "stealthsim"}), laid_out:
        fig.savefig(
            target,
            format=fmt,
            dpi=dpi if dpi is not None else "figure",
            metadata=metadata[fmt],
            bbox_inches=bbox,
            pad_inches=_PAD_INCHES,
        )


def _format(fmt: str | None, target: Path | None = None) -> str:
    name = (fmt or (target.suffix.lstrip(".") if target is not None else "") or "png").lower()
    if name not in FORMATS:
        where = f"{target}: " if target is not None else ""
        raise StealthsimError(f"{where}unknown picture format {name!r} (png, svg or pdf)")
    return name


def figure_bytes(fig: Figure, format: str = "png", dpi: float | None = None) -> bytes:
    """The figure encoded as PNG, SVG or PDF, in memory (for embedding in reports)."""
    import io

    buf = io.BytesIO()
    _write(fig, buf, _format(format), dpi)
    return buf.getvalue()


def figure_rgb(fig: Figure) -> np.ndarray:
    """The figure rasterised as an RGB array ``uint8 [height, width, 3]`` (Gymnasium frames)."""
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def save_figure(
    fig: Figure,
    path: str | os.PathLike[str],
    format: str | None = None,  # matplotlib's own name for it
    dpi: float | None = None,
) -> Path:
    """Write a figure atomically as PNG, SVG or PDF (format from ``format`` or the suffix).

    Parameters
    ----------
    fig
        A figure from this module (or any matplotlib figure).
    path
        Target file.
    format
        ``png``, ``svg`` or ``pdf``; default: the file's suffix.
    dpi
        Resolution for PNG (and the raster parts of the others); default: the figure's.

    Returns
    -------
    Path
        ``path``.
    """
    target = Path(path)
    fmt = _format(format, target)
    with atomic_path(target, suffix=f".{fmt}") as tmp:
        try:
            _write(fig, tmp, fmt, dpi)
        except OSError as exc:  # a full disk, a quota: the old picture stays as it was
            raise StealthsimError(f"cannot write {target}: {exc.strerror or exc}") from exc
    return target


def save_figures(
    jobs: Sequence[tuple[str | os.PathLike[str], Callable[[], Figure]]],
) -> list[Path]:
    """Draw and write several pictures: ``(path, draw)`` pairs, ``draw()`` making the figure.

    Drawing (the layout and the rendering, in matplotlib's Python) is most of a picture's time.
    On Linux with two or more CPUs a forked process draws pictures while this one does
    (:func:`stealthsim.interrupts.share_work`: this process draws the first, the child the
    second, then each the next nobody has taken whenever it is free, so give the costliest
    first: ``compare``'s picture of twenty runs before its pictures of one). The same code on
    the same data, so the same bytes, in about half the time. When this process is interrupted
    or one of its pictures fails, it kills and reaps the child before the exception goes on, so
    no process is left behind. A child that dies without a word (``kill -9``, the OOM killer)
    is a :class:`StealthsimError` naming the pictures this process did not draw.

    Returns
    -------
    list of Path
        The paths, in the order of ``jobs``.

    Raises
    ------
    StealthsimError
        When a picture cannot be written (in either process).
    """
    jobs = list(jobs)

    def drawing(path: str | os.PathLike[str], make: Callable[[], Figure]) -> Callable[[], Path]:
        return lambda: save_figure(make(), path)

    share_work([drawing(path, make) for path, make in jobs], "drawing", lambda i: str(jobs[i][0]))
    return [Path(path) for path, _ in jobs]
