"""The trajectory record shared by every method (QCON, RRT, exact search) and every reader.

JSON form::

    {"level": "fig9", "method": "qcon", "success": true, "steps": 57,
     "points": [[t, x, y], ...], "actions": ["forward", ...], "reason": "goal"}

``points`` are world coordinates (cell centres for grid methods, continuous for RRT) with the world
time step ``t`` of each point; ``actions`` (grid methods only) has one entry per step between
consecutive points. ``reason`` says why the run ended: ``goal``, ``caught`` (stepped into a seen
cell), ``collision`` (walked into a wall or the border), ``timeout`` or ``no_path``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stealthsim.constants import ACTION_BY_NAME, ACTION_NAMES, REASON_NAMES, Reason
from stealthsim.errors import StealthsimError
from stealthsim.io import read_json, write_json

#: The ``reason`` values (:class:`~stealthsim.constants.Reason`).
REASONS = REASON_NAMES


@dataclass
class Trajectory:
    """One run of one method on one level.

    Attributes
    ----------
    level, method
        Level name and method name (``qcon``, ``rrt`` or ``optimal``).
    success
        Whether the run ended in the goal area.
    points
        ``float`` array ``[n, 3]`` of ``(t, x, y)``, world coordinates.
    actions
        Action indices (:class:`~stealthsim.constants.Action`), ``len(points) - 1`` of them, or
        ``None`` for methods without discrete actions (RRT).
    reason
        Why the run ended (see :data:`REASONS`).
    extra
        Method-specific fields kept verbatim in the JSON (e.g. ``phase``, ``seed``).
    """

    level: str
    method: str
    success: bool
    points: np.ndarray
    actions: list[int] | None = None
    reason: str = Reason.GOAL.label
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def steps(self) -> int:
        """World time steps from the first point to the last."""
        if len(self.points) == 0:
            return 0
        return int(round(float(self.points[-1, 0] - self.points[0, 0])))

    def to_dict(self) -> dict[str, Any]:
        """The trajectory as its JSON object.

        ``level``, ``method``, ``success``, ``steps``, ``reason``, ``points`` (integers where
        whole), ``actions`` by name when there are actions, then the ``extra`` fields.
        """
        out: dict[str, Any] = {
            "level": self.level,
            "method": self.method,
            "success": bool(self.success),
            "steps": self.steps,
            "reason": self.reason,
            "points": [[_num(t), _num(x), _num(y)] for t, x, y in np.asarray(self.points)],
        }
        if self.actions is not None:
            out["actions"] = [ACTION_NAMES[int(a)] for a in self.actions]
        out.update(self.extra)
        return out

    @classmethod
    def from_dict(cls, data: Any, source: str = "<trajectory>") -> Trajectory:
        """Read one trajectory's JSON object (the inverse of :meth:`to_dict`).

        Actions may be given by name or index; a missing ``reason`` is ``goal`` for a success,
        else ``timeout``; unknown keys go to ``extra``.

        Parameters
        ----------
        data
            The parsed JSON.
        source
            Where it came from, for the error messages.

        Raises
        ------
        StealthsimError
            When ``data`` is not a trajectory object: a required key is missing, ``success`` is
            not a bool, ``points`` is not ``[[t, x, y], ...]``, or the actions are unknown or not
            one per step between points.
        """
        if not isinstance(data, dict):
            raise StealthsimError(f"{source}: a trajectory must be a JSON object")
        bad = f"{source}: not a stealthsim trajectory"
        missing = [k for k in ("level", "method", "success", "points") if k not in data]
        if missing:
            raise StealthsimError(f"{bad} (no {', '.join(repr(k) for k in missing)})")
        if not isinstance(data["success"], bool):
            raise StealthsimError(f"{bad} ('success' must be true or false)")
        try:
            points = np.asarray(data["points"], dtype=float)
        except (ValueError, TypeError, OverflowError) as exc:  # Overflow: a 400-digit integer
            raise StealthsimError(f"{bad} ('points' must be [[t, x, y], ...])") from exc
        if points.size == 0:
            points = points.reshape(0, 3)
        if points.ndim != 2 or points.shape[1] != 3:
            raise StealthsimError(f"{bad} ('points' must be [[t, x, y], ...])")
        actions = data.get("actions")
        if actions is not None:
            if not isinstance(actions, list) or not all(
                a in ACTION_BY_NAME if isinstance(a, str) else type(a) is int for a in actions
            ):
                raise StealthsimError(
                    f"{bad} ('actions' must be a list of {', '.join(ACTION_NAMES)})"
                )
            actions = [ACTION_BY_NAME[a] if isinstance(a, str) else a for a in actions]
            if any(not 0 <= a < len(ACTION_NAMES) for a in actions):
                raise StealthsimError(f"{bad} (an action index outside 0..{len(ACTION_NAMES) - 1})")
            if len(actions) != max(len(points) - 1, 0):
                raise StealthsimError(
                    f"{bad} ({len(actions)} actions for {len(points)} points; "
                    "expected one per step between points)"
                )
        default = Reason.GOAL if data["success"] else Reason.TIMEOUT
        reason = data.get("reason", default.label)
        known = {"level", "method", "success", "steps", "points", "actions", "reason"}
        return cls(
            level=str(data["level"]),
            method=str(data["method"]),
            success=data["success"],
            points=points,
            actions=actions,
            reason=str(reason),
            extra={k: v for k, v in data.items() if k not in known},
        )

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write :meth:`to_dict` as a JSON file (atomically)."""
        write_json(path, self.to_dict())


def _num(v: float) -> float | int:
    """Integers stay integers in JSON (time steps, cell centres print as 3 or 2.5)."""
    f = float(v)
    return int(f) if f.is_integer() else round(f, 6)


def load_trajectories(path: str | os.PathLike[str]) -> list[Trajectory]:
    """Read a trajectory file: every reader of trajectories (render, stats, report) uses this.

    Accepted: one trajectory object, a list of them (``trajectories.json`` of ``compare``,
    ``simulate`` and ``batch --out``), ``{"trajectories": [...]}``, or a ``compare.json``, whose
    ``methods`` each hold their runs under ``trajectories`` (read in the file's method order).
    """
    data = read_json(path)
    if isinstance(data, dict) and "trajectories" in data:
        data = data["trajectories"]
    elif _is_compare_report(data):
        data = [run for entry in data["methods"].values() for run in entry["trajectories"]]
    items = data if isinstance(data, list) else [data]
    return [Trajectory.from_dict(d, str(path)) for d in items]


def _is_compare_report(data: Any) -> bool:
    """Whether ``data`` is ``stealthsim compare``'s ``compare.json``."""
    methods = data.get("methods") if isinstance(data, dict) else None
    if not isinstance(methods, dict) or not methods:
        return False
    return all(
        isinstance(m, dict) and isinstance(m.get("trajectories"), list) for m in methods.values()
    )


def save_trajectories(path: str | os.PathLike[str], trajectories: list[Trajectory]) -> None:
    """Write ``trajectories`` as one JSON list (atomically); :func:`load_trajectories` reads it."""
    write_json(path, [t.to_dict() for t in trajectories])
