"""Animations: the level over time as a GIF (Pillow) or an MP4 (ffmpeg), one frame per step.

The static level is drawn once; per frame the blitter restores that background and redraws only
the moving parts: the seen cells are tinted straight into the canvas buffer through a precomputed
pixel-to-cell map, view cones are updated with ``set_verts``, agents and trails with ``set_data``
and the time counter with ``set_text``. Frames go to matplotlib's
:class:`~matplotlib.animation.PillowWriter` (GIF: one fixed palette, streamed to disk) or
:class:`~matplotlib.animation.FFMpegWriter` (MP4, when ``ffmpeg`` is on the PATH).
"""

from __future__ import annotations

import math
import os
import shutil
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib import patches
from matplotlib.animation import FFMpegWriter, PillowWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import PolyCollection
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from stealthsim.errors import StealthsimError
from stealthsim.io import atomic_path
from stealthsim.metrics import (
    step_series,
)
from stealthsim.render.files import ANIMATION_FORMATS
from stealthsim.render.kinds import KIND_DRAWINGS, _wedge_polygon, kind_drawing
from stealthsim.render.map import (
    _draw_level,
    _finish,
    _map_axes,
)
from stealthsim.render.style import (
    COLORS,
    _end_marker,
    method_style,
)
from stealthsim.trajectory import Trajectory
from stealthsim.world.world import World

#: Default width of a film's frames, at least (pixels).
MIN_FRAME_WIDTH = 800


@dataclass
class AnimationResult:
    """What :func:`animate` wrote."""

    path: Path
    frames: int
    writer: str
    seconds: float
    """Wall-clock seconds the rendering took (not the film's length: :attr:`duration`)."""
    size: tuple[int, int]
    fps: float = 10.0

    @property
    def duration(self) -> float:
        """The film's length in seconds when played: frames / fps."""
        return self.frames / self.fps


class _Blitter:
    """A figure whose static part is drawn once; :meth:`frame` draws the moving part of step t."""

    def __init__(
        self,
        world: World,
        trajectories: Sequence[Trajectory],
        dpi: float | None,
        trail: int,
        t0: int,
        t1: int,
    ) -> None:
        self.world = world
        self.trajectories = list(trajectories)
        self.t0, self.t1 = t0, t1
        self.trail = trail
        long_side = 6.0
        scale = long_side / max(world.width, world.height)
        w_in = max(world.width * scale, 3.0) + 2.6
        h_in = max(world.height * scale, 3.0) + 0.9
        if dpi is None:  # frames at least MIN_FRAME_WIDTH pixels wide
            dpi = max(80.0, math.ceil(MIN_FRAME_WIDTH / w_in))
        # even pixel sizes (H.264 needs them), and a size that dpi times inches reproduces exactly
        self.px = (int(round(w_in * dpi / 2)) * 2, int(round(h_in * dpi / 2)) * 2)
        fig = Figure(figsize=(self.px[0] / dpi, self.px[1] / dpi), dpi=dpi, layout="constrained")
        self.canvas = FigureCanvasAgg(fig)
        self.fig = fig
        ax = _map_axes(fig, world, ticks=True)
        self.ax = ax
        handles = _draw_level(ax, world, t=None, seen="none", cones=False, markers=False)
        handles.insert(0, patches.Patch(color=to_rgba(COLORS["seen"], 0.55), label="seen now"))
        kinds = world.enemy_kind
        drawings = [kind_drawing(k) for k in kinds]
        face = [to_rgba(d.color, 0.12) for d in drawings]
        edge = [d.color for d in drawings]
        self.cones = PolyCollection(
            [], facecolors=face, edgecolors=edge, linewidths=0.8, zorder=4, animated=True
        )
        ax.add_collection(self.cones)
        #: one marker artist per kind, in code order, each showing that kind's positions
        self.markers = {
            d.code: Line2D(
                [],
                [],
                marker=d.marker,
                ms=6,
                color=d.color,
                mec="white",
                ls="",
                zorder=10,
                animated=True,
            )
            for d in KIND_DRAWINGS
        }
        for line in self.markers.values():
            ax.add_line(line)
        self.series = [step_series(tr, world, risk=False) for tr in self.trajectories]
        self.trails: list[Line2D] = []
        self.heads: list[Line2D] = []
        counts: dict[str, int] = {}
        for tr in self.trajectories:
            color, ls = method_style(tr.method)
            k = counts.get(tr.method, 0)
            counts[tr.method] = k + 1
            trail_line = Line2D(
                [],
                [],
                color=color,
                lw=2.0,
                ls=ls,
                alpha=0.8,
                zorder=12,
                animated=True,
                solid_capstyle="round",
            )
            head = Line2D(
                [],
                [],
                marker="o",
                ms=7,
                color=color,
                mec="black",
                mew=0.8,
                ls="",
                zorder=14,
                animated=True,
            )
            ax.add_line(trail_line)
            ax.add_line(head)
            self.trails.append(trail_line)
            self.heads.append(head)
            if k == 0:
                handles.append(Line2D([], [], marker="o", color=color, ls=ls, label=tr.method))
        # the counter's box is static (drawn once); only its text changes per frame
        width = len(f"t = {t1} / {t1}")
        ax.text(
            1.0,
            1.01,
            "t = " + "0" * (width - 4),
            transform=ax.transAxes,
            va="bottom",
            ha="right",
            fontsize=9,
            family="monospace",
            zorder=29,
            color=(0, 0, 0, 0),
            bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "#888888", "alpha": 0.9},
        )
        self.clock = ax.text(
            1.0,
            1.01,
            "",
            transform=ax.transAxes,
            va="bottom",
            ha="right",
            fontsize=9,
            family="monospace",
            zorder=30,
            animated=True,
        )
        points = [s.xy for s in self.series] if trajectories else []
        _finish(fig, ax, world, handles, world.name, True, points=points, title_loc="left")
        self.animated = [self.cones, *self.markers.values(), *self.trails, *self.heads, self.clock]
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)
        self._map_pixels()
        self._of_kind = {code: kinds == code for code in self.markers}

    def _map_pixels(self) -> None:
        """Which cell each pixel of the map area shows (the axes transform is affine)."""
        buf = np.asarray(self.canvas.buffer_rgba())
        h_px, w_px = buf.shape[:2]
        (x0, y0), (x1, y1) = self.ax.transData.transform(
            [(0.0, 0.0), (self.world.width, self.world.height)]
        )
        c0, c1 = max(0, int(math.floor(x0))), min(w_px, int(math.ceil(x1)))
        d0, d1 = max(0, int(math.floor(y0))), min(h_px, int(math.ceil(y1)))  # display rows, up
        fx = (np.arange(c0, c1) + 0.5 - x0) / (x1 - x0) * self.world.width
        fy = (np.arange(d0, d1) + 0.5 - y0) / (y1 - y0) * self.world.height
        inside_x = (fx >= 0) & (fx < self.world.width)
        inside_y = (fy >= 0) & (fy < self.world.height)
        self._cols = slice(c0, c1)
        self._rows = slice(h_px - d1, h_px - d0)  # buffer rows run top-down
        self._cell_x = np.clip(np.floor(fx), 0, self.world.width - 1).astype(np.intp)
        self._cell_y = np.clip(np.floor(fy), 0, self.world.height - 1).astype(np.intp)[::-1]
        self._inside = inside_y[::-1, None] & inside_x[None, :]
        self._tint = np.array(to_rgba(COLORS["seen"])[:3]) * 255.0
        self._alpha = 0.55

    def _draw_seen(self, row: int) -> None:
        """Tint the pixels of the cells seen at ``row`` straight in the canvas buffer."""
        seen = self.world.fov[row]
        mask = seen[self._cell_y[:, None], self._cell_x[None, :]] & self._inside
        if not mask.any():
            return
        block = np.asarray(self.canvas.buffer_rgba())[self._rows, self._cols, :3]
        px = block[mask].astype(np.float32)
        block[mask] = (px * (1.0 - self._alpha) + self._tint * self._alpha + 0.5).astype(np.uint8)

    def frame(self, t: int) -> np.ndarray:
        """The picture at world step ``t``: uint8 [h, w, 4], a view of the canvas buffer."""
        world = self.world
        row = int(world.time_index(t))
        self.canvas.restore_region(self.background)
        self._draw_seen(row)
        poses = world.enemies[row]
        self.cones.set_verts(
            [
                _wedge_polygon(
                    float(x),
                    float(y),
                    float(world.enemy_range[e]),
                    float(h),
                    float(world.enemy_fov[e]),
                )
                for e, (x, y, h) in enumerate(poses)
            ]
        )
        for code, line in self.markers.items():
            line.set_data(poses[self._of_kind[code], 0], poses[self._of_kind[code], 1])
        for tr, s, trail_line, head in zip(
            self.trajectories, self.series, self.trails, self.heads, strict=True
        ):
            i = int(np.searchsorted(s.t, t, side="right")) - 1
            if i < 0:  # not started yet
                trail_line.set_data([], [])
                head.set_data([], [])
                continue
            lo = max(0, i - self.trail)
            trail_line.set_data(s.xy[lo : i + 1, 0], s.xy[lo : i + 1, 1])
            head.set_data([s.xy[i, 0]], [s.xy[i, 1]])
            if i == len(s.t) - 1 and t >= s.t[-1]:
                marker, color, ms = _end_marker(tr.reason)
                head.set_marker(marker)
                head.set_markerfacecolor(color)
                head.set_markersize(ms)
            else:
                color, _ = method_style(tr.method)
                head.set_marker("o")
                head.set_markerfacecolor(color)
                head.set_markersize(7)
        self.clock.set_text(f"t = {t:>{len(str(self.t1))}d} / {self.t1}")
        for artist in self.animated:
            self.ax.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())


class _StreamingGifWriter(PillowWriter):
    """PillowWriter fed by the blitter that streams the GIF to disk as frames arrive.

    Each frame is quantised at once to one fixed palette (no colour flicker, no per-frame palette
    search) and written with Pillow's GIF encoder as the rectangle that changed since the frame
    before (drawn over it: disposal 1). Memory therefore stays at two frames whatever the length;
    the stock writer keeps every frame until the end (about a gigabyte for 1,000 frames).
    """

    def __init__(self, source: Callable[[], np.ndarray], palette: Any, fps: float) -> None:
        super().__init__(fps=fps)
        self._source = source
        self._palette = palette
        self._fh: Any = None
        self._prev: np.ndarray | None = None
        self._duration = max(20, int(round(1000 / fps)))

    def setup(self, fig: Figure, outfile: Any, dpi: float | None = None) -> None:
        super().setup(fig, outfile, dpi)
        self._fh = open(outfile, "wb")  # closed in finish()
        self._prev = None

    def grab_frame(self, **savefig_kwargs: Any) -> None:
        from PIL import GifImagePlugin, Image

        rgba = self._source()
        h, w = rgba.shape[:2]
        im = Image.frombuffer("RGBA", (w, h), rgba, "raw", "RGBA", 0, 1).convert("RGB")
        frame = im.quantize(palette=self._palette, dither=Image.Dither.NONE)
        index = np.asarray(frame)
        params = {"duration": self._duration, "disposal": 1}
        if self._prev is None:
            header, _ = GifImagePlugin.getheader(frame, None, {"loop": 0, **params})
            self._fh.write(b"".join(header))
            box = (0, 0, w, h)
        else:
            changed = index != self._prev
            rows, cols = np.nonzero(changed.any(axis=1))[0], np.nonzero(changed.any(axis=0))[0]
            if len(rows):
                box = (int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1)
            else:  # nothing moved: still one (1-pixel) frame, so every step keeps its frame
                box = (0, 0, 1, 1)
        part = frame if box == (0, 0, w, h) else frame.crop(box)
        self._fh.write(b"".join(GifImagePlugin.getdata(part, offset=box[:2], **params)))
        self._prev = index

    def finish(self) -> None:
        if self._fh is not None:
            self._fh.write(b";")  # GIF trailer
            self._fh.close()
            self._fh = None


class _BlitFFMpegWriter(FFMpegWriter):
    """FFMpegWriter fed raw RGBA frames from the blitter (no per-frame ``savefig``)."""

    def __init__(self, source: Callable[[], np.ndarray], size: tuple[int, int], fps: float) -> None:
        super().__init__(fps=fps, codec="h264", extra_args=["-pix_fmt", "yuv420p"])
        self.frame_format = "rgba"
        self._source = source
        self._size = size

    @property
    def frame_size(self) -> tuple[int, int]:
        return self._size

    def grab_frame(self, **savefig_kwargs: Any) -> None:
        self._proc.stdin.write(np.ascontiguousarray(self._source()).tobytes())


def ffmpeg_available() -> bool:
    """Whether MP4 animations can be written (``ffmpeg`` on the PATH)."""
    return shutil.which(matplotlib.rcParams["animation.ffmpeg_path"]) is not None


#: The frame rates a film may play at: a GIF frame shows for at most 655 s (a 16-bit delay).
FPS_RANGE = (0.01, 1000.0)


def check_animation(path: str | os.PathLike[str], fps: float) -> str:
    """Check a film's name and frame rate before anything is drawn; return its format.

    Raises
    ------
    StealthsimError
        One line when the name is no ``.gif`` or ``.mp4`` (or MP4 without ffmpeg), or ``fps`` is
        no number within :data:`FPS_RANGE`.
    """
    target = Path(path)
    fmt = target.suffix.lstrip(".").lower()
    if fmt not in ANIMATION_FORMATS:
        raise StealthsimError(f"{target}: animations are .gif or .mp4, not {target.suffix!r}")
    if fmt == "mp4" and not ffmpeg_available():
        raise StealthsimError(f"{target}: writing MP4 needs ffmpeg on the PATH (or use .gif)")
    low, high = FPS_RANGE
    if not low <= fps <= high:  # NaN fails too
        raise StealthsimError(f"frames per second must be within {low:g}..{high:g}, got {fps:g}")
    return fmt


def animate(
    world: World,
    path: str | os.PathLike[str],
    trajectories: Sequence[Trajectory] = (),
    *,
    t0: int = 0,
    t1: int | None = None,
    fps: float = 10.0,
    dpi: float | None = None,
    trail: int = 15,
    progress: Callable[[int, int], None] | None = None,
) -> AnimationResult:
    """Play the level over time into a GIF (Pillow) or MP4 (ffmpeg): one frame per world step.

    Each frame shows the cells seen at that step, the enemies and their view cones, every agent
    with a trail of its last ``trail`` steps (and how it ended, once it has), and a time counter.

    Parameters
    ----------
    world
        The compiled level.
    path
        ``.gif`` or ``.mp4`` file, written atomically.
    trajectories
        Agents to show.
    t0, t1
        First and last step (inclusive); ``t1`` defaults to the last step of the trajectories, or
        the horizon's last step without any. Steps beyond the horizon repeat the enemies' cycle.
    fps, dpi
        Playback speed and resolution; the default resolution makes frames at least
        :data:`MIN_FRAME_WIDTH` (800) pixels wide.
    trail
        Steps of trail behind each agent.
    progress
        Called as ``progress(frames_done, frames_total)`` after each frame.

    Returns
    -------
    AnimationResult
    """
    target = Path(path)
    fmt = check_animation(target, fps)
    if t1 is None:
        ends = [
            int(math.floor(float(tr.points[-1, 0]) + 1e-6)) for tr in trajectories if len(tr.points)
        ]
        t1 = max(ends) if ends else world.horizon - 1
    if t0 < 0 or t1 < t0:
        raise StealthsimError(f"bad animation range t = {t0} .. {t1}")
    start = time.perf_counter()
    blit = _Blitter(world, trajectories, dpi, trail, t0, t1)
    steps = range(t0, t1 + 1)
    state = {"t": t0}

    def source() -> np.ndarray:
        return blit.frame(state["t"])

    height, width = blit.frame(t0).shape[:2]
    if fmt == "gif":
        writer: Any = _StreamingGifWriter(source, _palette(blit, steps), fps)
        name = "pillow"
    else:
        writer = _BlitFFMpegWriter(source, (width, height), fps)
        name = "ffmpeg"
    total = len(steps)
    with atomic_path(target) as tmp:
        with writer.saving(blit.fig, str(tmp), dpi):
            for done, t in enumerate(steps, start=1):
                state["t"] = t
                writer.grab_frame()
                if progress is not None:
                    progress(done, total)
    return AnimationResult(
        target, total, name, time.perf_counter() - start, (width, height), float(fps)
    )


def _palette(blit: _Blitter, steps: range) -> Any:
    """A 255-colour palette from a few frames spread over the film (plus pure black and white)."""
    from PIL import Image

    picks = sorted({steps[0], steps[len(steps) // 3], steps[(2 * len(steps)) // 3], steps[-1]})
    rgb = np.concatenate([np.array(blit.frame(t)[..., :3]) for t in picks], axis=0)
    sample = Image.fromarray(np.ascontiguousarray(rgb), "RGB")
    return sample.quantize(colors=255, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
