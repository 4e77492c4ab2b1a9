"""Geometry a task set declares for its objects (``size``, ``colour``, ``position``), independent of
any simulator.

Declared next to an object's ``kind`` in the task-set file and kept with the scene hints
(``scene: geometry:``), like declared kinds. A simulator builds a declared object at that size,
colour and position instead of the nominal ones it infers from the object's words; anything not
declared stays inferred. Positions are in the simulator's world frame, in metres: the (first)
arm's base at the origin, x pointing away from it over the table, z up; only x and y are given,
the height follows from what the object stands on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cabto.core.tasks import TaskSet

#: Colour names a task set may use (RGBA, 0..1).
COLOURS: dict[str, tuple[float, float, float, float]] = {
    "red": (0.85, 0.15, 0.15, 1), "green": (0.2, 0.7, 0.25, 1), "blue": (0.2, 0.35, 0.85, 1),
    "yellow": (0.9, 0.8, 0.15, 1), "orange": (0.95, 0.55, 0.1, 1), "purple": (0.55, 0.25, 0.7, 1),
    "white": (0.95, 0.95, 0.95, 1), "black": (0.1, 0.1, 0.1, 1), "brown": (0.55, 0.35, 0.2, 1),
}
#: The names the file format accepts (``grey``/``gray`` and ``pink`` only there: no object's words
#: pick them up as a nominal colour).
COLOUR_NAMES: dict[str, tuple[float, float, float, float]] = {
    **COLOURS, "grey": (0.5, 0.5, 0.5, 1), "gray": (0.5, 0.5, 0.5, 1), "pink": (0.95, 0.55, 0.7, 1),
}
#: Largest extent (m) a declared size may have: the platforms' workspaces are about a metre.
MAX_EXTENT = 2.0


@dataclass(frozen=True)
class Geometry:
    """What a task set declares of one object's geometry; ``None`` where it declares nothing."""

    size: tuple[float, float, float] | None = None       # full extents x, y, z (m)
    rgba: tuple[float, float, float, float] | None = None
    position: tuple[float, float] | None = None          # x, y (m, world frame)

    @property
    def half(self) -> tuple[float, float, float] | None:
        return None if self.size is None else (self.size[0] / 2, self.size[1] / 2, self.size[2] / 2)



def parse_size(value: Any) -> tuple[float, float, float]:
    """``0.05`` (a cube) or ``[x, y, z]``: positive extents in metres, at most ``MAX_EXTENT``."""
    vals = [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else value
    if not isinstance(vals, (list, tuple)) or len(vals) not in (1, 3) or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
        raise ValueError("a size is a number (a cube's edge) or [x, y, z], in metres")
    if not all(0 < v <= MAX_EXTENT for v in vals):
        raise ValueError(f"a size's extents must be more than 0 and at most {MAX_EXTENT} m, got {list(vals)}")
    x = [float(v) for v in vals]
    return (x[0], x[0], x[0]) if len(x) == 1 else (x[0], x[1], x[2])


def parse_colour(value: Any) -> tuple[float, float, float, float]:
    """A colour name (``red``, ``grey``...) or ``[r, g, b]`` / ``[r, g, b, a]`` in 0..1."""
    if isinstance(value, str):
        if value.lower() not in COLOUR_NAMES:
            raise ValueError(f"unknown colour {value!r}; use one of {', '.join(sorted(COLOUR_NAMES))} "
                             "or [r, g, b] in 0..1")
        return COLOUR_NAMES[value.lower()]
    if not isinstance(value, (list, tuple)) or len(value) not in (3, 4) or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v <= 1 for v in value):
        raise ValueError("a colour is a name or [r, g, b] (optionally a) with each value in 0..1")
    c = [float(v) for v in value]
    return (c[0], c[1], c[2], c[3] if len(c) == 4 else 1.0)


def parse_position(value: Any) -> tuple[float, float]:
    """``[x, y]`` in metres (world frame; the height follows from what the object stands on)."""
    if not isinstance(value, (list, tuple)) or len(value) != 2 or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) <= 10 for v in value):
        raise ValueError("a position is [x, y] in metres (the height follows from what the object "
                         "stands on), each within 10 m of the origin")
    return (float(value[0]), float(value[1]))


def declared_geometry(ts: TaskSet) -> dict[str, Geometry]:
    """Each object's declared geometry (objects that declare none are left out)."""
    raw = ts.scene_dict().get("geometry") or {}
    out = {}
    for name, g in raw.items():
        if not isinstance(g, dict):
            continue
        out[str(name)] = Geometry(
            parse_size(g["size"]) if g.get("size") is not None else None,
            parse_colour(g["colour"]) if g.get("colour") is not None else None,
            parse_position(g["position"]) if g.get("position") is not None else None,
        )
    return out
