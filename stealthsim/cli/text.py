r"""Text from input files, made safe to print: names become plain, visible text.

A method, a level or a file name read from a file may hold Rich markup (``[/]`` gives a
``MarkupError`` traceback, ``[bold]`` restyles the line) or terminal control characters (an ANSI
escape that clears the screen or recolours the prompt). :func:`plain` shows such characters as
visible escapes (``\x1b``); :func:`markup` also escapes Rich markup, for text printed with
markup on.
"""

from __future__ import annotations

import unicodedata

from rich.markup import escape

__all__ = ["markup", "plain"]


def plain(text: object) -> str:
    r"""``text`` with every control or format character shown as ``\xNN`` / ``\uNNNN``.

    Tab stays a tab's escape too: a name is one line of visible characters. Other text is
    returned unchanged.
    """
    s = str(text)
    if s.isprintable():  # the usual case: nothing to do
        return s
    return "".join(_visible(c) for c in s)


def markup(text: object) -> str:
    """:func:`plain` text with Rich markup escaped, for ``console.print`` with markup on."""
    return escape(plain(text))


def _visible(c: str) -> str:
    if unicodedata.category(c) not in ("Cc", "Cf", "Zl", "Zp"):
        return c
    code = ord(c)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"
