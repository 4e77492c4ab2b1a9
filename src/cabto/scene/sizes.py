"""How big each movable object is, from its kind, its words and the task set's ``scene`` hints.

Nominal sizes of everyday things (a brick, a book, a cup, a big box), the same whatever simulator
builds them; they decide, for example, which objects only two arms can carry.
"""

from __future__ import annotations

from cabto.core.tasks import TaskSet
from cabto.scene.geometry import declared_geometry
from cabto.scene.kinds import MOVABLE, Kind, words

#: The Franka Panda opens 8 cm (every platform's arm); leave a little room.
GRIPPER_OPENING = 0.075


def item_half(w: set[str], hint: float | None) -> tuple[float, float, float]:
    """Half extents (m) of a graspable item called by the words ``w`` (``hint``: its edge length)."""
    if hint:
        return (hint / 2,) * 3
    if w & {"lego", "brick"}:
        return (0.016, 0.024, 0.012)
    if "book" in w:
        return (0.06, 0.02, 0.04)
    if "pen" in w:
        return (0.07, 0.01, 0.01)
    if "banana" in w:
        return (0.07, 0.018, 0.018)
    if "box" in w:
        return (0.025, 0.025, 0.025)
    return (0.02, 0.02, 0.02)


def movable_size(kind: Kind, w: set[str], size_hint: float | None) -> tuple[tuple[float, float, float], float]:
    """(half extents in m, mass in kg) of a movable object of ``kind`` called by the words ``w``."""
    if kind == Kind.BOX and w & {"big", "large", "heavy", "two", "both"}:
        return (0.075, 0.12, 0.05), 1.5  # wider than the gripper opens: only two arms can lift it
    if kind == Kind.BOX:
        return (0.06, 0.06, 0.035), 0.3
    if kind == Kind.VESSEL:
        # open-topped, square in section (a compound of boxes); bottles are taller than cups
        tall = bool(w & {"bottle", "jug", "milk", "flask"})
        return ((0.027, 0.027, 0.06) if tall else (0.032, 0.032, 0.036)), 0.08
    return item_half(w, size_hint), 0.05


def movable_sizes(ts: TaskSet, kinds: dict[str, Kind]) -> dict[str, tuple[tuple[float, float, float], float]]:
    """:func:`movable_size` of every movable object of ``ts`` (its words: name and description), or
    the size the task set declares for it."""
    scene = ts.scene_dict()
    hint = scene.get("item_size") or scene.get("block_size")
    descs = {o.name: o.description for o in ts.objects}
    declared = declared_geometry(ts)
    out = {}
    for n, k in kinds.items():
        if k in MOVABLE:
            half, mass = movable_size(k, words(n, descs[n]), float(hint) if hint else None)
            g = declared.get(n)
            out[n] = (g.half, mass) if g is not None and g.half is not None else (half, mass)
    return out


def too_big_for_one_gripper(half: tuple[float, float, float]) -> bool:
    """Wider than one parallel gripper opens along both horizontal axes: only two arms carry it."""
    return 2 * min(half[0], half[1]) > GRIPPER_OPENING
