"""The ``expect`` block checked: verdicts read from the one table of expectation keys.

:data:`~stealthsim.level.expectations.EXPECTATIONS` is the only list of keys: each entry names the
key a level file writes, the method that measures it, the level-summary figure it is checked
against, how (``equals`` a boolean, or ``within`` a ``{min, max}`` bound) and a one-line meaning.
The checking (:func:`evaluate_expect`), the JUnit test case names, the skip messages, the table
of keys in ``docs/batch.md`` (:func:`expectations_markdown`) and the level schema's ``Expect``
model are all read from it. A new key is one entry there.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from stealthsim import methods as registry
from stealthsim.level.expectations import EXPECTATIONS, SAFE_PHASE_RUNS, Expectation

__all__ = [
    "EXPECTATIONS",
    "EXPECT_METHOD",
    "SAFE_PHASE_RUNS",
    "Expectation",
    "Verdict",
    "evaluate_expect",
    "expectations_markdown",
]

_EPS = 1e-9


#: Which method measures each key (read from :data:`EXPECTATIONS`).
EXPECT_METHOD: dict[str, str] = {e.name: e.method for e in EXPECTATIONS}


@dataclass(frozen=True)
class Verdict:
    """One ``expect`` entry of one level, checked.

    ``status`` is ``pass``, ``fail`` or ``skip`` (the method that measures it was not run).
    """

    level: str
    file: str
    name: str
    expected: str
    measured: Any
    status: str
    message: str
    source: str = ""
    line: int = 0

    def to_dict(self) -> dict[str, Any]:
        """The verdict as plain data (the JSON reports)."""
        return asdict(self)

    def __str__(self) -> str:
        """``FILE:LINE: message``, pointing at the ``expect`` entry."""
        where = f"{self.source or self.file}:{self.line}" if self.line else self.source or self.file
        return f"{where}: {self.message}"


def evaluate_expect(
    expect: dict[str, Any] | None,
    result: dict[str, Any],
    lines: dict[str, int] | None = None,
) -> list[Verdict]:
    """Check a level's ``expect`` block against its results (see ``summarize_level``).

    Parameters
    ----------
    expect
        The ``expect`` block as plain data (``None``: nothing to check).
    result
        The level summary: ``level``, ``file``, ``methods`` and each expectation's figure.
    lines
        The file's line of each entry, so that every verdict prints as ``FILE:LINE: message``.

    Returns
    -------
    list of Verdict
        One per entry given, in :data:`EXPECTATIONS` order.
    """
    verdicts: list[Verdict] = []
    level, file = result["level"], result["file"]
    source = result.get("source", file)
    lines = lines or {}
    for e in EXPECTATIONS:
        if not expect or expect.get(e.name) is None:
            continue
        want = expect[e.name]
        line = lines.get(e.name, 0)
        expected = str(want).lower() if e.comparison == "equals" else _bound_text(want)
        if e.method not in result["methods"]:
            hint = ": pass --model" if registry.needs_model([e.method]) else ""
            message = f"{e.name}: not measured ({e.method} was not run{hint})"
            verdicts.append(
                Verdict(level, file, e.name, expected, None, "skip", message, source, line)
            )
            continue
        got = result.get(e.measured)
        if e.comparison == "equals":
            ok = got == want
            text = f"{e.name} = {str(got).lower()}, expected {expected}"
        elif got is None:
            ok = False
            text = f"{e.name}: not measured ({e.none_means}), expected {expected}"
        else:
            lo, hi = want.get("min"), want.get("max")
            ok = (lo is None or got >= lo - _EPS) and (hi is None or got <= hi + _EPS)
            text = f"{e.name} = {_fmt(got)}, expected {expected}"
        status = "pass" if ok else "fail"
        verdicts.append(Verdict(level, file, e.name, expected, got, status, text, source, line))
    return verdicts


def expectations_markdown() -> str:
    """The table of ``expect`` keys in ``docs/batch.md`` (a test keeps the doc equal to it)."""
    rows = [
        "| key | value | measured by | level figure in the JSON | meaning |",
        "| --- | --- | --- | --- | --- |",
    ]
    for e in EXPECTATIONS:
        value = "`true` / `false`" if e.comparison == "equals" else "`{min: A, max: B}`"
        if e.share:
            value += " within 0..1"
        rows.append(f"| `{e.name}` | {value} | `{e.method}` | `{e.measured}` | {e.doc} |")
    return "\n".join(rows) + "\n"


def _bound_text(bound: dict[str, Any]) -> str:
    lo, hi = bound.get("min"), bound.get("max")
    if lo is not None and hi is not None:
        return f"within [{_fmt(lo)}, {_fmt(hi)}]"
    return f">= {_fmt(lo)}" if lo is not None else f"<= {_fmt(hi)}"


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)
