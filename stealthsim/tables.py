r"""The one markdown table writer and the one CSV writer: rows of cells as text.

Every markdown table and CSV file a command writes goes through here, so a cell reads the same
in each:

* markdown (GitHub-flavoured tables, :func:`markdown_table`): a backslash is doubled and a ``|``
  escaped (``\|``), so neither can end the cell early; a line break becomes ``<br>`` (a table row
  is one line, and GitHub renders the break); an empty cell stays a cell.
* CSV (:func:`csv_text`, RFC 4180 by :mod:`csv`): a cell holding a comma, a quote or a line break
  is quoted, a quote doubled; ``None`` is empty, a boolean ``true`` / ``false``, a float its
  shortest exact text (``repr``: a file for machines keeps every digit), a list its items joined
  by ``"; "``, a mapping its compact JSON. Lines end in ``\n``.

And the one rule for text from input files shown to people (:func:`visible`): control
characters as escapes, in the terminal and on the pictures alike.
"""

from __future__ import annotations

import csv
import io
import json
import unicodedata
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

__all__ = ["csv_text", "csv_value", "markdown_escape", "markdown_table", "plural", "visible"]

#: The characters :func:`visible` shows as escapes: control and format characters and the line
#: and paragraph separators (what no font draws, or what moves a terminal's cursor).
INVISIBLE = ("Cc", "Cf", "Zl", "Zp")


def plural(n: int, word: str) -> str:
    """A count and its noun, as a sentence or a cell says it: ``1 level``, ``3 levels``."""
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def visible(text: object, kinds: Sequence[str] = INVISIBLE, keep: str = "") -> str:
    r"""``text`` with each character of a Unicode category in ``kinds`` as ``\xNN`` / ``\uNNNN``.

    A name read from a file may hold control characters: the terminal (``stealthsim.cli.text``)
    and the pictures (``stealthsim.render.layout.printable``) show them this one way. Characters
    in ``keep`` (a picture's line break) stay as they are; printable text is returned unchanged.
    """
    s = str(text)
    if s.isprintable():  # the usual case: nothing to do
        return s
    return "".join(_visible(c, kinds) if c not in keep else c for c in s)


def _visible(c: str, kinds: Sequence[str]) -> str:
    if unicodedata.category(c) not in kinds:
        return c
    code = ord(c)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def markdown_escape(text: Any) -> str:
    r"""One cell's text for a markdown table (``\`` and ``|`` escaped, line breaks as ``<br>``)."""
    text = str(text).replace("\\", "\\\\").replace("|", "\\|")
    return text.replace("\r\n", "<br>").replace("\r", "<br>").replace("\n", "<br>")


def markdown_table(
    headers: Sequence[Any],
    rows: Iterable[Sequence[Any]],
    align: Sequence[str] | None = None,
) -> str:
    """A GitHub-flavoured markdown table, one line per row, ending in a newline.

    Parameters
    ----------
    headers
        The column headers.
    rows
        The cells of each row (as many as headers; each shown with ``str``).
    align
        Per column ``"left"`` (default) or ``"right"``.
    """
    rules = ["---:" if a == "right" else "---" for a in (align or ["left"] * len(headers))]
    lines = [_row(headers), "| " + " | ".join(rules) + " |"]
    lines += [_row(r) for r in rows]
    return "\n".join(lines) + "\n"


def _row(cells: Sequence[Any]) -> str:
    shown = (" " if c is None or c == "" else markdown_escape(c) for c in cells)
    return "| " + " | ".join(shown) + " |"


def csv_value(value: Any) -> Any:
    """One CSV cell: empty for ``None``, ``true`` / ``false``, exact floats, lists, dicts."""
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (list, tuple)):
        return "; ".join(str(csv_value(v)) for v in value)
    if isinstance(value, dict):
        return json.dumps(value, allow_nan=False)
    return value


def csv_text(headers: Sequence[Any], rows: Iterable[Sequence[Any]]) -> str:
    """A CSV document: the header line, then one line per row (cells by :func:`csv_value`)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(headers)
    for row in rows:
        writer.writerow([csv_value(c) for c in row])
    return buf.getvalue()
