r"""Text from input files, made safe to print: names become plain, visible text.

A method, a level or a file name read from a file may hold Rich markup (``[/]`` gives a
``MarkupError`` traceback, ``[bold]`` restyles the line) or terminal control characters (an ANSI
escape that clears the screen or recolours the prompt). :func:`plain` shows such characters as
visible escapes (``\x1b``); :func:`markup` also escapes Rich markup, for text printed with
markup on.
"""

from __future__ import annotations

from rich.markup import escape

from stealthsim.tables import visible

__all__ = ["markup", "plain"]


def plain(text: object) -> str:
    r"""``text`` with every control or format character shown as ``\xNN`` / ``\uNNNN``.

    Tab stays a tab's escape too: a name is one line of visible characters. Other text is
    returned unchanged (:func:`stealthsim.tables.visible`).
    """
    return visible(text)


def markup(text: object) -> str:
    """:func:`plain` text with Rich markup escaped, for ``console.print`` with markup on."""
    return escape(plain(text))
