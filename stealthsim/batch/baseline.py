"""Level regressions: compare a batch's figures with an earlier batch's, level by level.

:data:`FIGURES` is the one list of what is compared, read from the methods' registry entries
(:attr:`stealthsim.methods.Method.compared`): each entry names the figure (the name ``--fail-on``
uses), the method that measures it, where a level summary holds it and its noise rule.
:func:`compare_batches` takes two batch documents (what ``BatchReport.to_dict()`` writes,
``stealthsim batch --json``) and returns a :class:`Comparison`: per level, every figure that
changed, by how much and whether beyond noise; the levels added and removed. The rules:

* ``exact``: the exact search is deterministic, so any change of ``solvable``, ``optimal_steps``,
  ``safe_phases`` or the optimal path's risk metrics is beyond noise (floats within 1e-9 are
  equal).
* ``wilson``: ``rrt_success`` is a share of ``runs`` seeded runs. The change is beyond noise when
  the 95 % Wilson score intervals of the two (successes out of runs) do not overlap.
* ``interval``: ``agent_success`` is beyond noise when its two 95 % intervals (``agent_interval``:
  bootstrap over seeds, or Wilson over the runs for one seed) do not overlap.

A figure is compared only when its method ran in both batches. :func:`parse_fail_on` reads the
``--fail-on`` rules (:class:`FailRule`): ``NAME`` fails on any change of that figure beyond noise,
``NAME>X%`` on one beyond noise and by more than X % of the old value, ``NAME>X`` by more than X
in the figure's unit (shares are 0..1: ``rrt_success>0.2`` is 20 points), in either direction.
A figure that appears or disappears (``optimal_steps`` of a level that became unsolvable) exceeds
every threshold.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

from stealthsim import tables
from stealthsim.errors import StealthsimError
from stealthsim.intervals import wilson_interval
from stealthsim.methods import LevelFigure, compared_figures

__all__ = [
    "FIGURES",
    "Comparison",
    "FailRule",
    "FigureChange",
    "LevelFigure",
    "compare_batches",
    "compare_levels",
    "fail_on_markdown",
    "level_figure_rows",
    "markdown_table",
    "parse_fail_on",
    "validate_batch_document",
]

_EPS = 1e-9


#: Every compared figure, in report order (each method's registry entry declares its own).
FIGURES: tuple[LevelFigure, ...] = compared_figures()
_BY_NAME = {f.name: f for f in FIGURES}
_NOISE_RULE = {
    "exact": "any change (deterministic)",
    "wilson": "the 95 % Wilson intervals of successes / runs do not overlap",
    "interval": "the 95 % intervals (agent_interval) do not overlap",
}


# -- one figure, one level -----------------------------------------------------------------------
@dataclass(frozen=True)
class FigureChange:
    """One figure of one level that differs between the old batch and the new one."""

    level: str
    """The level's file inside the batch folder (the batch report's ``file``)."""
    figure: str
    old: Any
    new: Any
    delta: float | None
    """``new - old`` (``None`` for a flag or when one side has no value)."""
    relative: float | None
    """``delta / |old|`` (``None`` when there is no delta, or ``old`` is 0 or too small for one)."""
    beyond_noise: bool
    noise: str
    """Why it is, or is not, beyond noise (the rule and, for shares, both intervals)."""

    def to_dict(self) -> dict[str, Any]:
        """The change as plain data (the JSON)."""
        return asdict(self)

    def describe(self) -> str:
        """``optimal_steps 9 → 11 (+2 (+22%))`` for one-line messages."""
        text = f"{self.figure} {_show(self.old, self.figure)} → {_show(self.new, self.figure)}"
        change = _change_text(self) if self.delta is not None else ""
        return text + (f" ({change})" if change else "")

    @property
    def appeared_or_vanished(self) -> bool:
        """True when the figure exists in one batch only (``old`` or ``new`` is ``None``)."""
        return (self.old is None) != (self.new is None)


def _get(level: dict[str, Any], path: tuple[str, ...]) -> Any:
    value: Any = level
    for key in path:
        if not isinstance(value, dict):
            return None
        value = value.get(key)
    return value


def _ran(level: dict[str, Any], method: str) -> bool:
    return method in (level.get("methods") or {})


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None:
        return a == b
    return math.isclose(float(a), float(b), rel_tol=_EPS, abs_tol=_EPS)


def _overlap(a: Sequence[float], b: Sequence[float]) -> bool:
    return a[0] <= b[1] + _EPS and b[0] <= a[1] + _EPS


def _pct(v: float) -> str:
    return f"{v * 100:.0f}%"


def _interval_text(a: Sequence[float], b: Sequence[float]) -> str:
    return f"[{_pct(a[0])}–{_pct(a[1])}] vs [{_pct(b[0])}–{_pct(b[1])}]"


def _noise(fig: LevelFigure, old: dict[str, Any], new: dict[str, Any]) -> tuple[bool, str]:
    """Whether a change of ``fig`` between two level summaries is beyond noise, and why."""
    if fig.noise == "exact":
        return True, "exact"
    if fig.noise == "wilson":
        a, b = _wilson(old, fig.method), _wilson(new, fig.method)
    else:
        a, b = _interval(old, fig), _interval(new, fig)
    if a is None or b is None:  # one side has no runs to judge by: a change is a change
        return True, "no interval"
    separate = not _overlap(a, b)
    return separate, ("intervals separate " if separate else "intervals overlap ") + _interval_text(
        a, b
    )


def _wilson(level: dict[str, Any], method: str) -> tuple[float, float] | None:
    """The Wilson interval of ``method``'s successes over its runs in a level summary."""
    row = _get(level, ("methods", method)) or {}
    runs, wins = row.get("runs"), row.get("successes")
    if not isinstance(runs, int) or not isinstance(wins, int) or not 0 <= wins <= runs < 1 << 53:
        return None
    return wilson_interval(wins, runs)


def _interval(level: dict[str, Any], fig: LevelFigure) -> tuple[float, float] | None:
    """The figure's own 95 % interval (``fig.interval``), else its method's Wilson interval."""
    interval = _get(level, fig.interval) if fig.interval else None
    if isinstance(interval, (list, tuple)) and len(interval) == 2:
        return float(interval[0]), float(interval[1])
    return _wilson(level, fig.method)


def compare_levels(
    old: dict[str, Any], new: dict[str, Any]
) -> tuple[list[FigureChange], list[str]]:
    """Every figure of :data:`FIGURES` that differs between two summaries of one level.

    Parameters
    ----------
    old, new
        Level summaries as a batch document holds them (``levels[i]``).

    Returns
    -------
    changes, not_compared
        The changed figures in :data:`FIGURES` order, and the names of the figures whose method
        ran in only one of the two.
    """
    label = str(new.get("file") or old.get("file") or new.get("level", "?"))
    changes: list[FigureChange] = []
    skipped: list[str] = []
    for fig in FIGURES:
        ran_old, ran_new = _ran(old, fig.method), _ran(new, fig.method)
        if not (ran_old and ran_new):
            if ran_old or ran_new:
                skipped.append(fig.name)
            continue
        a, b = _get(old, fig.path), _get(new, fig.path)
        if _equal(a, b):
            continue
        delta = relative = None
        if fig.kind != "flag" and a is not None and b is not None:
            delta = round(float(b) - float(a), 9)
            ratio = delta / abs(float(a)) if float(a) != 0 else math.nan
            # a figure of 5e-324 gives an infinite ratio: no relative change, as for 0
            relative = round(ratio, 9) if math.isfinite(ratio) else None
        beyond, why = _noise(fig, old, new)
        changes.append(FigureChange(label, fig.name, a, b, delta, relative, beyond, why))
    return changes, skipped


def level_figure_rows(
    old: dict[str, Any], new: dict[str, Any]
) -> tuple[list[str], list[list[str]]]:
    """Every figure of two summaries of one level, changed or not (``stealthsim diff``'s table).

    A figure whose method ran in neither is left out; one that ran in only one shows ``not run``
    on the other side.
    """
    changes, _ = compare_levels(old, new)
    by_name = {c.figure: c for c in changes}
    headers = ["figure", "old", "new", "change", "beyond noise"]
    rows: list[list[str]] = []
    for fig in FIGURES:
        ran_old, ran_new = _ran(old, fig.method), _ran(new, fig.method)
        if not (ran_old or ran_new):
            continue
        a = _show(_get(old, fig.path), fig.name) if ran_old else "not run"
        b = _show(_get(new, fig.path), fig.name) if ran_new else "not run"
        c = by_name.get(fig.name)
        if c is not None:
            rows.append([fig.name, a, b, _change_text(c), _noise_text(c)])
        else:
            rows.append([fig.name, a, b, "" if ran_old and ran_new else "not compared", ""])
    return headers, rows


# -- --fail-on -----------------------------------------------------------------------------------
_RULE = re.compile(r"^([a-z_0-9]+)(?:\s*>\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*(%)?)?$")


@dataclass(frozen=True)
class FailRule:
    """One ``--fail-on`` rule: a figure, and optionally how much it must change."""

    figure: str
    threshold: float | None = None
    """``None``: any change beyond noise fails."""
    percent: bool = False
    """The threshold is a percentage of the old value (else in the figure's own unit)."""

    def __str__(self) -> str:
        if self.threshold is None:
            return self.figure
        return f"{self.figure}>{self.threshold:g}{'%' if self.percent else ''}"

    def matches(self, change: FigureChange) -> bool:
        """Whether ``change`` makes this rule fail the job."""
        if change.figure != self.figure or not change.beyond_noise:
            return False
        if self.threshold is None or change.appeared_or_vanished:
            return True
        if self.percent:
            if change.relative is None:  # from 0: any change is infinitely many per cent
                return change.delta is not None and abs(change.delta) > _EPS
            return abs(change.relative) * 100 > self.threshold + _EPS
        return change.delta is not None and abs(change.delta) > self.threshold + _EPS


def parse_fail_on(items: Sequence[str]) -> tuple[FailRule, ...]:
    """``["solvable", "optimal_steps>10%,rrt_success>0.2"]`` -> the rules (commas split too).

    Raises
    ------
    StealthsimError
        A rule that does not parse, an unknown figure (the message lists the known ones), or a
        threshold on a true / false figure.
    """
    rules: list[FailRule] = []
    known = ", ".join(f.name for f in FIGURES)
    for item in items:
        for text in (t.strip() for t in item.split(",")):
            if not text:
                continue
            m = _RULE.match(text.lower())
            if m is None:
                raise StealthsimError(
                    f"--fail-on {text!r}: expected NAME, NAME>X% or NAME>X (e.g. solvable, "
                    "optimal_steps>10%, rrt_success>0.2)"
                )
            name, number, percent = m.groups()
            fig = _BY_NAME.get(name)
            if fig is None:
                raise StealthsimError(
                    f"--fail-on {text!r}: unknown figure {name!r}; known: {known}"
                )
            if number is not None and fig.kind == "flag":
                raise StealthsimError(
                    f"--fail-on {text!r}: {name} is true or false, so it takes no threshold"
                )
            threshold = None if number is None else float(number)
            rules.append(FailRule(name, threshold, bool(percent)))
    return tuple(rules)


def fail_on_markdown() -> str:
    """The table of compared figures and their noise rules in ``docs/batch.md``."""
    rows = ["| figure | measured by | beyond noise when | meaning |", "| --- | --- | --- | --- |"]
    for f in FIGURES:
        rows.append(f"| `{f.name}` | `{f.method}` | {_NOISE_RULE[f.noise]} | {f.doc} |")
    return "\n".join(rows) + "\n"


# -- two batches ---------------------------------------------------------------------------------
@dataclass
class Comparison:
    """What changed between an old batch and a new one."""

    changes: list[FigureChange] = field(default_factory=list)
    added: list[str] = field(default_factory=list)
    """Levels in the new batch only."""
    removed: list[str] = field(default_factory=list)
    """Levels in the old batch only."""
    compared: int = 0
    """Levels in both."""
    not_compared: dict[str, list[str]] = field(default_factory=dict)
    """Per level, the figures whose method ran in one batch only."""
    notes: list[str] = field(default_factory=list)
    """Differences between the two batches' methods or options."""

    @property
    def changed_levels(self) -> list[str]:
        """The levels with at least one changed figure, sorted."""
        return sorted({c.level for c in self.changes})

    def failing(self, rules: Sequence[FailRule]) -> list[tuple[FailRule, FigureChange]]:
        """Every (rule, change) pair where the rule fails the job on the change."""
        return [(r, c) for c in self.changes for r in rules if r.matches(c)]

    def summary_line(self) -> str:
        """``12 levels compared: 2 changed (1 beyond noise), 1 added, 0 removed``."""
        beyond = len({c.level for c in self.changes if c.beyond_noise})
        return (
            f"{self.compared} level{'' if self.compared == 1 else 's'} compared: "
            f"{len(self.changed_levels)} changed "
            f"({beyond} beyond noise), {len(self.added)} added, {len(self.removed)} removed"
        )

    def to_dict(self, rules: Sequence[FailRule] = ()) -> dict[str, Any]:
        """The comparison as plain data, with the ``--fail-on`` verdicts."""
        failing = self.failing(rules)
        return {
            "compared": self.compared,
            "changed": self.changed_levels,
            "added": self.added,
            "removed": self.removed,
            "changes": [c.to_dict() for c in self.changes],
            "not_compared": self.not_compared,
            "notes": self.notes,
            "fail_on": [str(r) for r in rules],
            "failed": [{"rule": str(r), "level": c.level, "figure": c.figure} for r, c in failing],
            "ok": not failing,
        }

    def rows(self, rules: Sequence[FailRule] = ()) -> tuple[list[str], list[list[str]]]:
        """The table: headers and one row per changed figure, added or removed level.

        With ``rules``, a ``fails`` column names the rules each change fails.
        """
        headers = ["level", "figure", "old", "new", "change", "beyond noise"]
        rows: list[list[str]] = []
        for c in self.changes:
            rows.append(
                [
                    c.level,
                    c.figure,
                    _show(c.old, c.figure),
                    _show(c.new, c.figure),
                    _change_text(c),
                    _noise_text(c),
                ]
            )
        rows += [[label, "(level)", "–", "added", "", ""] for label in self.added]
        rows += [[label, "(level)", "removed", "–", "", ""] for label in self.removed]
        if rules:
            headers.append("fails")
            fails = [", ".join(str(r) for r in rules if r.matches(c)) for c in self.changes]
            rows = [[*row, f] for row, f in zip(rows, fails + [""] * len(rows), strict=False)]
        return headers, rows

    def to_markdown(self, rules: Sequence[FailRule] = ()) -> str:
        """A markdown report a CI job posts on the pull request: a summary line and the table."""
        failing = self.failing(rules)
        lines = ["### stealthsim: level changes", "", self.summary_line() + "."]
        if rules:
            verdict = (
                f"**{len(failing)} change{'s' if len(failing) != 1 else ''} fail the check** "
                if failing
                else "**No change fails the check** "
            )
            lines.append("")
            lines.append(verdict + f"(`--fail-on {' '.join(str(r) for r in rules)}`).")
        headers, rows = self.rows(rules)
        if rows:
            lines += ["", markdown_table(headers, rows).rstrip("\n")]
        for note in self.notes:
            lines += ["", f"_Note: {tables.markdown_escape(note)}_"]
        return "\n".join(lines) + "\n"


def markdown_table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub-flavoured markdown table (:func:`stealthsim.tables.markdown_table`)."""
    return tables.markdown_table(headers, rows)


def _show(v: Any, figure: str) -> str:
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "true" if v else "false"
    kind = _BY_NAME[figure].kind
    if kind == "share":
        return _pct(float(v))
    if kind == "count":
        return str(int(v))
    return f"{float(v):.4g}"


def _noise_text(c: FigureChange) -> str:
    verdict = "yes" if c.beyond_noise else "no"
    return verdict if c.noise == "exact" else f"{verdict}: {c.noise}"


def _change_text(c: FigureChange) -> str:
    if c.delta is None:
        return "true → false" if c.old is True else ("false → true" if c.old is False else "")
    kind = _BY_NAME[c.figure].kind
    if kind == "share":
        text = f"{c.delta * 100:+.0f} points"
    elif kind == "count":
        text = f"{int(round(c.delta)):+d}"
    else:
        text = f"{c.delta:+.4g}"
    if c.relative is not None:
        text += f" ({c.relative * 100:+.0f}%)"
    return text


def validate_batch_document(doc: Any, what: str) -> dict[str, Any]:
    """``doc`` if it looks like a batch JSON document (``levels`` with a ``file`` each).

    Raises
    ------
    StealthsimError
        Naming ``what`` (the file) when it is not one.
    """
    levels = doc.get("levels") if isinstance(doc, dict) else None
    why = None
    if not isinstance(levels, list) or not all(
        isinstance(lv, dict) and isinstance(lv.get("file"), str) for lv in levels
    ):
        why = ""
    elif doc.get("problems") is not None and not isinstance(doc["problems"], list):
        why = f"problems is {_shown(doc['problems'])}"
    else:  # what the comparison reads: a hand-edited file fails here, not with a TypeError
        why = next((w for i, lv in enumerate(levels) if (w := _bad_level(lv, i))), None)
    if why is not None:
        raise StealthsimError(
            f"{what}: not a stealthsim batch JSON ({why + '; ' if why else ''}write one with: "
            "stealthsim batch LEVELS --json)"
        )
    return doc


def _bad_level(level: dict[str, Any], i: int) -> str | None:
    """What in one level summary the comparison cannot read (``None``: nothing)."""
    methods = level.get("methods")
    if methods is not None and not isinstance(methods, dict):
        return f"levels[{i}].methods is {_shown(methods)}"
    for name, row in (methods or {}).items():
        if not isinstance(row, dict):
            return f"levels[{i}].methods.{name} is {_shown(row)}"
    for fig in FIGURES:
        value = _get(level, fig.path)
        if value is not None and not _finite(value):
            return f"levels[{i}].{'.'.join(fig.path)} is {_shown(value)}"
        interval = _get(level, fig.interval) if fig.interval else None
        if interval is not None and not (
            isinstance(interval, list)
            and len(interval) == 2
            and all(_finite(x) and not isinstance(x, bool) for x in interval)
        ):
            return f"levels[{i}].{'.'.join(fig.interval)} is {_shown(interval)}"
    return None


def _finite(value: Any) -> bool:
    """Whether ``value`` is a figure a comparison can read: a bool or a finite number.

    NaN and infinity (JSON's ``NaN``, ``Infinity``) and integers beyond float's range are not.
    """
    if isinstance(value, bool):
        return True
    if isinstance(value, int):
        return abs(value) < 1 << 63
    return isinstance(value, float) and math.isfinite(value)


def _shown(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def compare_batches(old: dict[str, Any], new: dict[str, Any]) -> Comparison:
    """Compare two batch documents level by level (levels matched by ``file``).

    Parameters
    ----------
    old, new
        What :meth:`~stealthsim.batch.BatchReport.to_dict` returns (``stealthsim batch --json``).

    Returns
    -------
    Comparison
        Changes in the new batch's level order, then added and removed levels.
    """
    old_levels = {lv["file"]: lv for lv in old.get("levels", [])}
    new_levels = {lv["file"]: lv for lv in new.get("levels", [])}
    result = Comparison()
    for label, level in new_levels.items():
        before = old_levels.get(label)
        if before is None:
            result.added.append(label)
            continue
        result.compared += 1
        changes, skipped = compare_levels(before, level)
        result.changes.extend(changes)
        if skipped:
            result.not_compared[label] = skipped
    result.removed = [label for label in old_levels if label not in new_levels]
    for key in ("methods", "options"):
        if old.get(key) != new.get(key):
            result.notes.append(
                f"the batches differ in {key}: {_short(old.get(key))} then {_short(new.get(key))}"
            )
    if old.get("problems"):
        result.notes.append(f"the old batch had {len(old['problems'])} problems in invalid files")
    return result


def _short(v: Any) -> str:
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {v[k]}" for k in v) + "}"
    if isinstance(v, list):
        return ",".join(map(str, v))
    return str(v)
