"""What ``stealthsim render`` decides before it draws: checked options and the picture's name."""

from __future__ import annotations

from pathlib import Path

from stealthsim.errors import StealthsimError
from stealthsim.io import safe_stem

__all__ = ["MAX_STEP", "check_picture_options", "picture_target"]

#: The latest step a picture can show: beyond the horizon the enemies' cycle repeats, and a step
#: must stay a 64-bit integer for the kernels that find its frame.
MAX_STEP = 10**12


def check_picture_options(fmt: str | None, t: int | None, dpi: int) -> str | None:
    """Check a picture's format, step and resolution; return the format, normalised.

    Parameters
    ----------
    fmt
        ``png``, ``svg`` or ``pdf`` in any case, with or without a leading dot (``None``: from the
        file name).
    t
        The step to show (``None``: how often each cell is seen over the horizon); within
        ``0 ..`` :data:`MAX_STEP`.
    dpi
        Resolution, 20..1200.

    Returns
    -------
    str or None
        ``fmt`` lower-cased without its dot.

    Raises
    ------
    StealthsimError
        One line naming the option when a value is out of range.
    """
    from stealthsim.render.files import FORMATS

    if fmt is not None:
        fmt = fmt.lower().lstrip(".")
        if fmt not in FORMATS:
            raise StealthsimError(f"--format must be png, svg or pdf, not {fmt!r}")
    if t is not None and t < 0:
        raise StealthsimError(f"--t must be a step >= 0, got {t}")
    if t is not None and t > MAX_STEP:
        raise StealthsimError(f"--t must be a step within 0..{MAX_STEP}, got {t}")
    if not 20 <= dpi <= 1200:
        raise StealthsimError(f"--dpi must be within 20..1200, got {dpi}")
    return fmt


def picture_target(
    output: Path | None, animate: Path | None, name: str, fmt: str | None
) -> Path | None:
    """The picture to write: ``output``, or ``NAME.FORMAT`` when neither it nor a film is asked.

    Parameters
    ----------
    output
        The picture asked for (``None``: none, or the default name without ``animate``).
    animate
        The animation asked for (``None``: none).
    name
        The level's name, for the default picture ``NAME.png``.
    fmt
        The checked format (:func:`check_picture_options`), or ``None``.

    Returns
    -------
    Path or None
        The picture's path with its suffix (added from ``fmt`` or ``.png`` when missing), or
        ``None`` when only an animation is written.

    Raises
    ------
    StealthsimError
        The name's suffix is not a picture format, or disagrees with ``fmt``.
    """
    from stealthsim.render.files import FORMATS

    target = output
    if target is None and animate is None:
        target = Path(f"{safe_stem(name)}.{fmt or 'png'}")  # a level named -rf: no option
    if target is None:
        return None
    suffix = target.suffix.lstrip(".").lower()
    if fmt and suffix and suffix != fmt:
        raise StealthsimError(f"{target}: the name says .{suffix} but --format is {fmt}")
    if not suffix:
        return target.with_suffix(f".{fmt or 'png'}")
    if suffix not in FORMATS:
        raise StealthsimError(f"{target}: pictures are .png, .svg or .pdf")
    return target
