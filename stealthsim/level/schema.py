"""The level format as plain data: pydantic models mirroring the YAML keys one to one.

These models check types and ranges of single values only; everything that needs the whole level
(is the start inside the map, is it in a wall, is it seen at t = 0) lives in
:mod:`stealthsim.world.checks`. Field names follow the code's naming habits (``range_cells``,
``fov_deg``); the YAML keys are their aliases and are what error messages show.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationInfo,
    create_model,
    field_validator,
    model_validator,
)

from stealthsim.level.expectations import EXPECTATIONS, Expectation

FORMAT_VERSION = 1
SLUG_PATTERN = r"^[A-Za-z0-9._-]+$"


def _number(value: Any) -> Any:
    # YAML gives us bools and strings too: refuse them instead of coercing "5" or true to a number.
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"expected a number, got {_kind(value)}")
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError("expected a finite number")
    return value


def _integer(value: Any) -> Any:
    if isinstance(value, bool) or not isinstance(value, int):
        if isinstance(value, float) and value.is_integer():
            return int(value)
        raise ValueError(f"expected a whole number, got {_kind(value)}")
    return value


def _string(value: Any) -> Any:
    if not isinstance(value, str):
        raise ValueError(f"expected a string, got {_kind(value)}")
    return value


def _kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, str):
        return f"a string ({value!r})" if len(value) < 40 else "a string"
    if isinstance(value, (list, tuple)):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


Number = Annotated[float, BeforeValidator(_number)]
PositiveNumber = Annotated[float, Field(gt=0), BeforeValidator(_number)]
NonNegativeNumber = Annotated[float, Field(ge=0), BeforeValidator(_number)]
PositiveInt = Annotated[int, Field(gt=0), BeforeValidator(_integer)]
FovDeg = Annotated[float, Field(gt=0, le=360), BeforeValidator(_number)]
#: The largest guard speed (world units per step) and the largest heading magnitude (degrees) a
#: level may give: far beyond any map (30,000 cells is the memory limit's), and small enough that
#: a pose at step 10**6 stays a finite number (a speed or sweep of 1e308 gave NaN poses).
MAX_SPEED = 1e6
MAX_DEGREES = 1e6
Speed = Annotated[float, Field(gt=0, le=MAX_SPEED), BeforeValidator(_number)]
Degrees = Annotated[float, Field(ge=-MAX_DEGREES, le=MAX_DEGREES), BeforeValidator(_number)]
Point = tuple[Number, Number]
HeadingName = Annotated[Literal["east", "north", "west", "south"], BeforeValidator(_string)]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class Start(_Model):
    """Where the player starts: a world point (its cell is the start cell) and a heading name."""

    at: Point = Field(description="World point [x, y]; the start cell is the cell containing it.")
    heading: HeadingName = Field("east", description="Initial heading: east, north, west or south.")


class Goal(_Model):
    """The success area: cells whose centre lies within ``radius`` of ``at``, plus at's own cell."""

    at: Point = Field(description="Goal point [x, y] in world coordinates.")
    radius: NonNegativeNumber = Field(1.0, description="Success radius in world units.")


class Wall(_Model):
    """One wall shape: exactly one of ``rect`` or ``polygon``."""

    rect: tuple[Number, Number, PositiveNumber, PositiveNumber] | None = Field(
        None, description="[x, y, width, height], lower-left corner."
    )
    polygon: list[Point] | None = Field(
        None, description="Vertices [[x, y], ...], at least 3, not self-intersecting."
    )

    @model_validator(mode="after")
    def _one_shape(self) -> Wall:
        if (self.rect is None) == (self.polygon is None):
            raise ValueError("a wall needs exactly one of 'rect' or 'polygon'")
        if self.polygon is not None and len(self.polygon) < 3:
            raise ValueError(f"a polygon needs at least 3 points, got {len(self.polygon)}")
        return self


class Sweep(_Model):
    """A sweeping camera: heading goes from -> to -> from linearly over ``period`` steps."""

    from_deg: Degrees = Field(alias="from", description="Heading at t = 0, degrees.")
    to_deg: Degrees = Field(alias="to", description="Heading at t = period / 2, degrees.")
    period: PositiveNumber = Field(description="Steps for one full from -> to -> from cycle.")


class Camera(_Model):
    """A fixed security camera, static (``heading``) or sweeping (``sweep``)."""

    at: Point = Field(description="Camera position [x, y].")
    range_cells: PositiveNumber = Field(5.0, alias="range", description="View distance.")
    fov_deg: FovDeg = Field(90.0, alias="fov", description="Full cone angle, degrees (0, 360].")
    heading_deg: Degrees | None = Field(
        None, alias="heading", description="Static heading, degrees, 0 = east, counter-clockwise."
    )
    sweep: Sweep | None = None

    @model_validator(mode="after")
    def _one_heading(self) -> Camera:
        if (self.heading_deg is None) == (self.sweep is None):
            raise ValueError("a camera needs exactly one of 'heading' (static) or 'sweep'")
        return self


class Guard(_Model):
    """A guard walking a waypoint path at constant speed, looking where it walks."""

    path: list[Point] = Field(min_length=1, description="Waypoints [[x, y], ...].")
    speed: Speed = Field(1.0, description="World units per step along the path.")
    mode: Annotated[Literal["loop", "pingpong"], BeforeValidator(_string)] = Field(
        "loop", description="loop: back to the first waypoint; pingpong: back and forth."
    )
    range_cells: PositiveNumber = Field(5.0, alias="range", description="View distance.")
    fov_deg: FovDeg = Field(90.0, alias="fov", description="Full cone angle, degrees (0, 360].")
    heading_deg: Degrees | None = Field(
        None, alias="heading", description="Heading of a stationary (one-point) guard, degrees."
    )

    @model_validator(mode="after")
    def _stationary_heading(self) -> Guard:
        if len(set(self.path)) == 1 and self.heading_deg is None:
            raise ValueError("a stationary guard (one-point path) needs 'heading'")
        return self


class Bound(_Model):
    """A closed interval; either end may be omitted."""

    min: Number | None = None
    max: Number | None = None

    @model_validator(mode="after")
    def _ordered(self) -> Bound:
        if self.min is None and self.max is None:
            raise ValueError("a bound needs 'min', 'max' or both")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError(f"min ({self.min:g}) is larger than max ({self.max:g})")
        return self


def _check_share(bound: Bound | None, info: ValidationInfo) -> Bound | None:
    # a share (a success rate, a share of phases) lies in [0, 1]: a bound outside it could never
    # hold (or never fail)
    what = _SHARES[info.field_name]
    for end in (bound.min, bound.max) if bound is not None else ():
        if end is not None and not 0 <= end <= 1:
            raise ValueError(f"{what} is within 0..1, got {end:g}")
    return bound


def _expect_field(e: Expectation) -> tuple[Any, Any]:
    kind: Any = (
        Annotated[bool, BeforeValidator(lambda v: _bool(v))] if e.comparison == "equals" else Bound
    )
    return (kind | None, Field(None, description=e.doc[0].upper() + e.doc[1:] + "."))


_SHARES = {e.name: e.share for e in EXPECTATIONS if e.share}

#: The ``expect`` block, one field per entry of :data:`~stealthsim.level.expectations.EXPECTATIONS`
#: (the table that the batch checks and documents them from): a bool for "equals", a
#: :class:`Bound` for "within", refused outside 0..1 for a share.
Expect = create_model(
    "Expect",
    __base__=_Model,
    __doc__="Expectations checked by ``stealthsim batch`` in CI.",
    __validators__={
        "_share": field_validator(*_SHARES)(_check_share),
    },
    **{e.name: _expect_field(e) for e in EXPECTATIONS},
)


def _bool(value: Any) -> Any:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {_kind(value)}")
    return value


class Level(_Model):
    """A whole level file (format version 1)."""

    version: Annotated[Literal[1], BeforeValidator(_integer)] = Field(
        description="Level format version; must be 1."
    )
    name: Annotated[str, BeforeValidator(_string)] = Field(
        pattern=SLUG_PATTERN,
        max_length=100,
        description="Slug (ASCII letters, digits, '-', '_', '.'); output files are named after it.",
    )
    size: tuple[PositiveInt, PositiveInt] = Field(description="[width, height] in cells.")
    horizon: PositiveInt = Field(1000, description="Compiled time steps.")
    start: Start
    goal: Goal
    walls: list[Wall] = Field(default_factory=list)
    cameras: list[Camera] = Field(default_factory=list)
    guards: list[Guard] = Field(default_factory=list)
    expect: Expect | None = None

    @property
    def width(self) -> int:
        """Map width in cells (``size[0]``)."""
        return self.size[0]

    @property
    def height(self) -> int:
        """Map height in cells (``size[1]``)."""
        return self.size[1]


def level_json_schema() -> dict[str, Any]:
    """The JSON Schema of the level format (for editors with the YAML language server)."""
    schema = Level.model_json_schema(by_alias=True)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = "https://stealthsim.dev/schema/level-v1.json"
    schema["title"] = "stealthsim level (format version 1)"
    return schema
