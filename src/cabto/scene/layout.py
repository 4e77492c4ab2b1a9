"""Where things stand on a two-arm platform, from the task set's words and atoms, for any simulator:
which side a table is on and which table each marked place lies on. The simulator lays the scene out
by these rules and the skill catalogue gives each arm the places on its own tables (``Skill.reach``),
so both agree."""

from __future__ import annotations

from cabto.core.tasks import TaskSet
from cabto.scene.geometry import declared_geometry
from cabto.scene.kinds import words
from cabto.scene.roles import predicate_roles


def side_of(name: str, description: str) -> float:
    """+1 for something its words put on the left, -1 on the right, 0 otherwise."""
    w = words(name, description)
    return 1.0 if "left" in w else -1.0 if "right" in w else 0.0


def table_sides(ts: TaskSet, kinds: dict) -> dict[str, float]:
    """Two-arm platforms: the side of each table (+1 left, -1 right, 0 between the arms): the side its
    words say, else that of the arm standing at it (``On(arm, table)``); arms are on the side their
    words say, else the first named on the left."""
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    roles = predicate_roles(ts)
    descs = {o.name: o.description for o in ts.objects}
    arms = sorted((n for n in kind if kind[n] == "arm"), key=lambda n: -side_of(n, descs[n]) or 0)
    arm_side = {a: 1.0 if i == 0 else -1.0 for i, a in enumerate(arms)}
    support = {a.args[0]: a.args[1] for a in ts.init if roles.get(a.predicate) == "on" and len(a.args) == 2}
    at = {a.args[1]: a.args[0] for a in sorted(ts.init) if roles.get(a.predicate) == "on"
          and len(a.args) == 2 and kind.get(a.args[0]) == "arm"}
    out = {}
    for n, k in kind.items():
        if k != "surface" or n in support and kind.get(support[n]) == "surface":  # a board is not a table
            continue
        side = side_of(n, descs[n])
        if not side and at.get(n) in arm_side:
            side = arm_side[at[n]]
        out[n] = side
    return out


def place_tables(ts: TaskSet, kinds: dict) -> dict[str, str]:
    """Two-arm platforms: the table each place lies on (places without a position of their own): the
    one on the side its words say (left, right, centre), else the first table. Not the tables in
    turn: no atom says which arm reaches a place, so a model learned for one arm's places would
    claim the other's too."""
    kind = {n: getattr(k, "value", k) for n, k in kinds.items()}
    sides = table_sides(ts, kinds)
    tables = list(sides)
    hinted = ts.scene_dict().get("places", {}) or {}
    geo = declared_geometry(ts)
    descs = {o.name: o.description for o in ts.objects}
    out = {}
    for n, k in kind.items():
        if k != "place" or not tables or n in hinted or (n in geo and geo[n].position is not None):
            continue
        side = side_of(n, descs[n]) or (0.0 if words(n, descs[n]) & {"centre", "center", "middle"} else None)
        match = [t for t in tables if sides[t] == side] if side is not None else []
        out[n] = match[0] if match else tables[0]
    return out
