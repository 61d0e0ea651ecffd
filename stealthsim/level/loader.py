"""Safe YAML loading with line numbers: level file -> plain data + marks -> :class:`Level`.

Level files arrive from repositories and pull requests, so loading never constructs Python objects:
the document is *composed* into YAML nodes (which carry their line marks) and converted here by
hand, refusing any tag outside YAML's core schema. Aliases are allowed but expansion is counted, so
an alias bomb ("billion laughs") stops with an error after :data:`MAX_NODES` nodes instead of
exhausting memory. Every problem becomes a :class:`~stealthsim.errors.Problem` with the line of the
offending key or item; all problems found in one file are reported together.
"""

from __future__ import annotations

import difflib
import hashlib
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from stealthsim.errors import LevelError, Problem
from stealthsim.level.schema import Level

#: Largest level file read (bytes); level files are small, this stops accidents early.
MAX_FILE_BYTES = 5_000_000
#: Most YAML nodes produced by one document, counting every alias expansion.
MAX_NODES = 200_000
#: Deepest nesting of YAML collections.
MAX_DEPTH = 40
#: Longest integer read (Python refuses to convert longer ones from text: 4,300 digits).
MAX_DIGITS = 4_300

_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_CORE_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
    "tag:yaml.org,2002:seq",
    "tag:yaml.org,2002:map",
}

Loc = tuple[str | int, ...]


@dataclass
class LevelSource:
    """A parsed level document: its plain data and where each key and item came from.

    ``lines`` maps a location (tuple of keys and list indices) to its 1-based line, so that
    derived levels (``stealthsim sweep``) can be validated again and still point at the file.
    """

    path: str
    data: Any
    lines: dict[Loc, int] = field(default_factory=dict)
    sha256: str = ""

    def line_of(self, loc: Loc) -> int:
        """The line of the deepest known prefix of ``loc`` (1 when nothing is known)."""
        loc = tuple(loc)
        while loc:
            if loc in self.lines:
                return self.lines[loc]
            loc = loc[:-1]
        return self.lines.get((), 1)

    def problem(self, loc: Loc, message: str) -> Problem:
        """A problem about the item at ``loc``, placed on its line (``FILE:LINE: message``).

        The whole-level checks locate what they find through this, so that a source can say
        where its items came from (a Tiled map names the object instead of a line).
        """
        return Problem(self.path, self.line_of(loc), message)


class _Converter:
    """Turn a composed node tree into plain Python data, recording lines and problems."""

    def __init__(self, path: str, loader: Any):
        self.path = path
        self.loader = loader
        self.lines: dict[Loc, int] = {}
        self.problems: list[Problem] = []
        self.count = 0

    def problem(self, node: yaml.Node, message: str) -> None:
        self.problems.append(
            Problem(self.path, node.start_mark.line + 1, message, node.start_mark.column + 1)
        )

    def convert(self, node: yaml.Node, loc: Loc, depth: int = 0) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise LevelError(
                [
                    Problem(
                        self.path,
                        node.start_mark.line + 1,
                        f"document too large: more than {MAX_NODES:,} YAML nodes "
                        "(an alias expanding too often?)",
                    )
                ]
            )
        if depth > MAX_DEPTH:
            raise LevelError(
                [
                    Problem(
                        self.path,
                        node.start_mark.line + 1,
                        f"nesting deeper than {MAX_DEPTH} levels",
                    )
                ]
            )
        self.lines.setdefault(loc, node.start_mark.line + 1)
        if node.tag not in _CORE_TAGS:
            self.problem(
                node,
                f"tag {node.tag!r} is not allowed in a level file "
                "(only plain YAML values: no Python objects)",
            )
            return None
        if isinstance(node, yaml.MappingNode):
            out: dict[str, Any] = {}
            explicit = sum(1 for k, _ in node.value if k.tag != "tag:yaml.org,2002:merge")
            try:
                self.loader.flatten_mapping(node)  # resolve '<<' merge keys the standard way
            except yaml.MarkedYAMLError as exc:
                self.problem(node, f"bad merge key '<<': {exc.problem}")
                return None
            # merged pairs come first; they give way to later merges and to explicit keys
            n_merged = len(node.value) - explicit
            from_merge: set[str] = set()
            for index, (key_node, value_node) in enumerate(node.value):
                if (
                    not isinstance(key_node, yaml.ScalarNode)
                    or key_node.tag != "tag:yaml.org,2002:str"
                ):
                    self.problem(key_node, "keys must be plain strings")
                    continue
                key = key_node.value
                if index < n_merged:
                    from_merge.add(key)
                elif key in from_merge:
                    from_merge.discard(key)
                elif key in out:
                    self.problem(key_node, f"duplicate key {key!r}")
                    continue
                self.lines[loc + (key,)] = key_node.start_mark.line + 1
                out[key] = self.convert(value_node, loc + (key,), depth + 1)
            return out
        if isinstance(node, yaml.SequenceNode):
            return [self.convert(item, loc + (i,), depth + 1) for i, item in enumerate(node.value)]
        if node.tag == "tag:yaml.org,2002:int" and len(node.value) > MAX_DIGITS:
            self.problem(node, f"a number of more than {MAX_DIGITS:,} digits")
            return None
        try:
            return self.loader.construct_scalar_value(node)
        except ValueError as exc:  # e.g. an integer Python will not convert (over 4,300 digits)
            self.problem(node, f"not a number YAML can read ({str(exc)[:80]})")
            return None
        except KeyError:  # !!bool with a value that is no boolean: "!!bool maybe"
            kind = node.tag.rsplit(":", 1)[-1]
            self.problem(node, f"{node.value[:40]!r} is not a value of {kind}")
            return None


class _Loader(_SafeLoader):  # type: ignore[misc, valid-type]
    def construct_scalar_value(self, node: yaml.ScalarNode) -> Any:
        # Only core-schema scalars reach here; SafeConstructor builds them without side effects.
        return self.construct_object(node, deep=False)


# Numbers are read by YAML 1.2's core schema, not PyYAML's YAML 1.1 rules, which read "3:20" as
# 200 (base 60), "010" as 8 (octal), "0b11" as 3 and "1_000" as 1000, and made 1e12 a string:
# here 3:20, 0b11 and 1_000 are strings (which the schema then refuses where a number belongs),
# 010 is ten, and 1e12, 1E3 and 1.0e12 are numbers. Also for an explicit ``!!int`` or ``!!float``.
_INT, _FLOAT = "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"
_CORE_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_CORE_FLOAT = re.compile(
    r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_Loader.yaml_implicit_resolvers = {
    first: [(tag, rule) for tag, rule in rules if tag not in (_INT, _FLOAT)]
    for first, rules in _SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(_INT, _CORE_INT, list("-+0123456789"))  # before floats: 1 is int
_Loader.add_implicit_resolver(_FLOAT, _CORE_FLOAT, list("-+0123456789."))


def _core_int(loader: Any, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node)
    if not _CORE_INT.match(text):
        raise ValueError(f"{text[:40]!r} is not an integer")
    if text.startswith(("0x", "0o")):
        return int(text[2:], 16 if text[1] == "x" else 8)
    return int(text, 10)


def _core_float(loader: Any, node: yaml.ScalarNode) -> float:
    text = loader.construct_scalar(node)
    if not _CORE_FLOAT.match(text):
        raise ValueError(f"{text[:40]!r} is not a number")
    special = text.lstrip("+-")[1:].lower()  # .inf, .nan: what float() does not read
    if special in ("inf", "nan"):
        value = math.inf if special == "inf" else math.nan
        return -value if text.startswith("-") else value
    return float(text)


_Loader.add_constructor(_INT, _core_int)
_Loader.add_constructor(_FLOAT, _core_float)


def yaml_loader() -> type:
    """The YAML loader class of level files: safe, numbers by YAML 1.2 (``--set`` values too)."""
    return _Loader


def read_capped(
    path: str | os.PathLike[str],
    kind: str,
    error: Callable[[str], Exception],
    *,
    folder: str | None = None,
) -> bytes:
    """The bytes of a file of at most :data:`MAX_FILE_BYTES`, read for a level or a map.

    Parameters
    ----------
    path
        The file to read.
    kind
        What the file is meant to be, for the too-large message (``"a level"``, ``"a map"``).
    error
        Builds the exception raised from a one-line message.
    folder
        The message when ``path`` is a folder (default: the ``cannot read: ...`` of any other
        failure to read).

    Raises
    ------
    Exception
        ``error(message)`` when the file is too large, missing, a folder or unreadable.
    """
    try:
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise error(
                f"file too large for {kind} ({size:,} bytes; the limit is {MAX_FILE_BYTES:,})"
            )
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:  # a device or a pipe has no size: /dev/zero never ends
            raise error(f"file too large for {kind} (more than {MAX_FILE_BYTES:,} bytes)")
        return raw
    except FileNotFoundError:
        raise error("no such file") from None
    except IsADirectoryError as exc:
        raise error(folder or f"cannot read: {exc.strerror}") from None
    except OSError as exc:
        raise error(f"cannot read: {exc.strerror}") from None


def read_source(path: str | os.PathLike[str], text: str | None = None) -> LevelSource:
    """Read and safely parse a level file into a :class:`LevelSource` (no validation yet).

    A Tiled map (``.tmj``, ``.tmx``, or ``.json`` with a map's keys) is read by
    :func:`stealthsim.level.tiled.read_map` instead, which validates it too (to name the objects
    in its problems). ``text`` is always YAML.
    """
    spath = str(path)
    if text is None:
        raw = read_capped(
            path,
            "a level",
            lambda message: LevelError(spath, 1, message),
            folder="is a folder, not a level file",
        )
        if raw.startswith(b"PK\x03\x04"):  # what `stealthsim compile` writes, or another zip
            raise LevelError(spath, 1, "a compiled world (.npz) or other archive, not a level file")
        from stealthsim.level import tiled  # a Tiled map is read into the same level data

        if tiled.is_tiled_file(spath, raw):
            return tiled.read_map(spath, raw)
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = raw[: exc.start].count(b"\n") + 1
            raise LevelError(spath, line, "not UTF-8 text (a binary file?)") from None
    nul = text.find("\x00")
    if nul >= 0:  # YAML's reader would say so in two lines, placed at line 1
        line = text.count("\n", 0, nul) + 1
        raise LevelError(spath, line, "a NUL byte: binary data, not level text")
    sha = hashlib.sha256(text.encode("utf-8")).hexdigest()
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        n_lines = max(len(text.splitlines()), 1)
        if mark is not None and mark.line >= n_lines and exc.context_mark is not None:
            mark = exc.context_mark  # hit the end of the file: point at what was left open
        line = min(mark.line + 1, n_lines) if mark is not None else 1
        msg = " ".join(p for p in (exc.context, exc.problem) if p) or "invalid YAML"
        if mark is not None and _char_at(text, mark.line, mark.column) == "\t":
            msg = "a tab character; YAML indents with spaces only"
        raise LevelError(spath, line, f"YAML syntax error: {msg}") from None
    except yaml.reader.ReaderError as exc:  # a control character: one line, at its own line
        line = text.count("\n", 0, max(exc.position, 0)) + 1
        raise LevelError(
            spath, line, f"character #x{exc.character:04x}: control characters are not allowed"
        ) from None
    except yaml.YAMLError as exc:
        raise LevelError(spath, 1, f"YAML syntax error: {exc}") from None
    except RecursionError:  # the pure-Python composer (no libyaml) recurses once per level
        raise LevelError(spath, 1, f"nesting deeper than {MAX_DEPTH} levels") from None
    finally:
        loader.dispose()
    if node is None or node.tag == "tag:yaml.org,2002:null":  # nothing, or '---' / '~' alone
        raise LevelError(spath, 1, "empty level file (expected a mapping with version, size, ...)")
    if not isinstance(node, yaml.MappingNode):
        raise LevelError(
            spath,
            node.start_mark.line + 1,
            "a level file must be a mapping (key: value pairs) at the top",
        )
    conv = _Converter(spath, loader)
    data = conv.convert(node, ())
    if conv.problems:
        raise LevelError(conv.problems)
    return LevelSource(spath, data, conv.lines, sha)


def _char_at(text: str, line: int, column: int) -> str:
    """The character at a 0-based YAML mark, or '' past the end."""
    lines = text.splitlines()
    return lines[line][column] if line < len(lines) and column < len(lines[line]) else ""


def validate_source(source: LevelSource) -> Level:
    """Validate parsed data against the schema; every problem located on its line."""
    data = source.data
    named_by_file = isinstance(data, dict) and "name" not in data
    if named_by_file:
        # The name defaults to the file name, when that is a valid slug.
        data = {**data, "name": Path(source.path).stem}
    try:
        return Level.model_validate(data)
    except ValidationError as exc:
        problems = [_problem(source, err, data) for err in exc.errors()]
        if named_by_file:
            hint = f" (no 'name' key, so the file name {data['name']!r} is used)"
            problems = [
                Problem(p.path, p.line, p.message + hint, p.column)
                if p.message.startswith("name:")
                else p
                for p in problems
            ]
        raise LevelError(problems) from None


def _problem(source: LevelSource, err: Any, data: Any) -> Problem:
    loc = tuple(err["loc"])
    # pydantic inserts union member names ('float', 'Sweep', ...) into locations: drop them
    clean: list[str | int] = []
    node: Any = data
    for part in loc:
        if isinstance(node, dict) and part in node:
            clean.append(part)
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            clean.append(part)
            node = node[part]
        elif err["type"] == "extra_forbidden" or err["type"] == "missing":
            clean.append(part)
            break
    where = _describe(clean)
    typ, msg = err["type"], err["msg"]
    if typ == "extra_forbidden":
        key = str(clean[-1])
        allowed = _allowed_keys(clean[:-1])
        close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
        hint = (
            f"; did you mean {close[0]!r}?"
            if close
            else (f" (allowed: {', '.join(sorted(allowed))})" if allowed else "")
        )
        message = f"unknown key {key!r}{_in(clean[:-1])}{hint}"
    elif typ == "missing" and isinstance(clean[-1], int):
        message = f"{_describe(clean[:-1])}: too few values (no item {clean[-1]})"
    elif typ == "missing":
        message = f"missing required key {str(clean[-1])!r}{_in(clean[:-1])}"
    else:
        msg = msg.removeprefix("Value error, ")
        if typ == "literal_error" and "expected" in err.get("ctx", {}):
            msg = f"must be one of {err['ctx']['expected']}"
        elif typ == "string_pattern_mismatch" and clean and clean[-1] == "name":
            msg = "must be a slug: ASCII letters, digits, '-', '_' and '.' only"
        elif typ in _BOUNDS and "ctx" in err:
            bound = next(iter(err["ctx"].values()))
            msg = f"must be {_BOUNDS[typ]} {bound:g}, got {err.get('input')!r}"
        elif typ in ("tuple_type", "list_type", "too_short", "too_long"):
            msg = msg.replace("Tuple", "a list").replace("tuple", "list")
        message = f"{where}: {msg}" if where else msg
    line = source.line_of(tuple(clean)) if typ != "missing" else source.line_of(tuple(clean[:-1]))
    return Problem(source.path, line, message)


_BOUNDS = {
    "greater_than": ">",
    "greater_than_equal": ">=",
    "less_than": "<",
    "less_than_equal": "<=",
}


def _describe(loc: list[str | int]) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _in(loc: list[str | int]) -> str:
    return f" in {_describe(loc)}" if loc else ""


def _allowed_keys(loc: list[str | int]) -> list[str]:
    """The YAML keys accepted at ``loc`` (walking the schema models)."""
    model: Any = Level
    for part in loc:
        if isinstance(part, int):
            continue
        info = model.model_fields.get(part) or next(
            (f for f in model.model_fields.values() if f.alias == part), None
        )
        if info is None:
            return []
        model = _model_in(info.annotation)
        if model is None:
            return []
    return [f.alias or name for name, f in model.model_fields.items()]


def _model_in(annotation: Any) -> Any:
    from typing import get_args

    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in get_args(annotation):
        found = _model_in(arg)
        if found is not None:
            return found
    return None
