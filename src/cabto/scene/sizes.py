"""How big each movable object is, from its kind, what its description says, and the task set's hints.

Nominal sizes the same whatever simulator builds them: a graspable item is a 4 cm cube unless its
description gives its dimensions ("a 3 cm cube", "12 x 4 x 8 cm") or calls it tiny; a box is one
arm's box unless its words call it big or heavy (then only two arms carry it); a vessel is a cup,
or a bottle where its words call it tall. They never come from what a thing is (a book, a pen,
a bottle): a declared ``size:`` gives any other.
"""

from __future__ import annotations

import re

from cabto.core.tasks import TaskSet
from cabto.scene import lexicon as L
from cabto.scene.geometry import declared_geometry
from cabto.scene.kind import MOVABLE, Kind
from cabto.scene.kinds import plain_words
from cabto.scene.reading import read

#: The Franka Panda opens 8 cm (every platform's arm); leave a little room.
GRIPPER_OPENING = 0.075
#: An item's nominal half extent (m): a 4 cm cube; a tiny one 2.5 cm.
ITEM_HALF = 0.02
TINY_HALF = 0.0125

_UNIT = {"mm": 0.001, "cm": 0.01, "m": 1.0}
_DIMS = re.compile(r"(\d+(?:\.\d+)?)\s*(?:(mm|cm|m)\b\s*)?(?:[x×by]+\s*(\d+(?:\.\d+)?)\s*(?:(mm|cm|m)\b\s*)?"
                   r"(?:[x×by]+\s*(\d+(?:\.\d+)?)\s*)?)?(mm|cm|m)\b")


def described_extents(description: str) -> tuple[float, float, float] | None:
    """Full extents (m) a description gives: "a 3 cm cube" -> (0.03,) * 3, "12 x 4 x 8 cm" -> (0.12,
    0.04, 0.08), "a 40 mm disc" -> (0.04,) * 3 (a flat thing is as thick as a third of its width)."""
    m = _DIMS.search(description.lower())
    if m is None:
        return None
    unit = _UNIT[m.group(6)]
    vals = [float(v) * unit for v in (m.group(1), m.group(3), m.group(5)) if v is not None]
    if not vals or not all(0 < v <= 2.0 for v in vals):
        return None
    if len(vals) == 1:
        flat = bool(plain_words(description) & {"disc", "disk", "coin", "card", "plate", "sheet", "wafer", "chip"})
        return (vals[0], vals[0], vals[0] / 3 if flat else vals[0])
    if len(vals) == 2:
        return (vals[0], vals[1], min(vals))
    return (vals[0], vals[1], vals[2])


def item_half(size: str | None, hint: float | None, description: str = "") -> tuple[float, float, float]:
    """Half extents (m) of a graspable item of size class ``size`` (``hint``: the task set's edge length)."""
    if hint:
        return (hint / 2,) * 3
    ext = described_extents(description)
    if ext is not None:
        return (ext[0] / 2, ext[1] / 2, ext[2] / 2)
    if size == "tiny":
        return (TINY_HALF,) * 3
    return (ITEM_HALF,) * 3


def movable_size(kind: Kind, w: set[str], size_hint: float | None, description: str = "",
                 size: str | None = None) -> tuple[tuple[float, float, float], float]:
    """(half extents in m, mass in kg) of a movable object of ``kind``, of size class ``size``
    (:attr:`ObjectReading.size`), whose words are ``w``."""
    if kind == Kind.BOX and size == "large":
        return (0.075, 0.12, 0.05), 1.5  # wider than the gripper opens: only two arms can lift it
    if kind == Kind.BOX:
        return (0.06, 0.06, 0.035), 0.3
    if kind == Kind.VESSEL:
        # open-topped, square in section (a compound of boxes): bottle-sized where its words call it
        # tall, else cup-sized
        tall = bool(w & L.TALL_WORDS) and not w & L.SQUAT_WORDS
        return ((0.027, 0.027, 0.06) if tall else (0.032, 0.032, 0.036)), 0.08
    return item_half(size, size_hint, description), 0.05


def movable_sizes(ts: TaskSet, kinds: dict[str, Kind]) -> dict[str, tuple[tuple[float, float, float], float]]:
    """:func:`movable_size` of every movable object of ``ts`` (its words: name and description), or
    the size the task set declares for it."""
    reading = read(ts)
    scene = ts.scene_dict()
    hint = scene.get("item_size") or scene.get("block_size")
    descs = {o.name: o.description for o in ts.objects}
    declared = declared_geometry(ts)
    out = {}
    for n, k in kinds.items():
        if k in MOVABLE:
            half, mass = movable_size(k, plain_words(n, descs[n]), float(hint) if hint else None, descs[n],
                                      reading.objects[n].size)
            g = declared.get(n)
            out[n] = (g.half, mass) if g is not None and g.half is not None else (half, mass)
    return out


def too_big_for_one_gripper(half: tuple[float, float, float]) -> bool:
    """Wider than one parallel gripper opens along both horizontal axes: only two arms carry it."""
    return 2 * min(half[0], half[1]) > GRIPPER_OPENING
